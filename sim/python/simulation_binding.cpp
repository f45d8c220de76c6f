// pushbelt.Simulation: the Model and Data of a scenario, assembled, stepped from Python, its state
// read as numpy arrays that alias Data's arrays (no copy). A view's base is the Simulation, so a
// view keeps it alive; Data allocates every array once (make_data), so the views stay valid.
#include <pybind11/stl.h>

#include <omp.h>

#include <cmath>
#include <memory>

#include "sim/engine/belt_assembly.hpp"
#include "sim/engine/health.hpp"
#include "sim/engine/step.hpp"
#include "sim/python/binding_common.hpp"
#include "sim/run/run.hpp"
#include "sim/scenario/build_model.hpp"

namespace pushbelt::python {
namespace {

// Vec3 and Quat stored one after another in a std::vector: what the views rely on.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles");

class Simulation {
 public:
  Simulation(ScenarioSource src) : src_(std::move(src)), m_(std::make_unique<const Model>(build_model(src_.scenario))) {
    // A step that is not a positive finite number is refused as a run refuses it; the run's
    // length (simulation.end_time) does not matter here, the caller steps.
    if (!(m_->opt.dt > 0) || !std::isfinite(m_->opt.dt)) check_run_plan(*m_);
    d_ = std::make_unique<Data>(make_data(*m_));
    py::gil_scoped_release nogil;
    assemble_belt(*m_, *d_);  // the energy books start there too
  }

  // n steps without the GIL; Ctrl-C stops after the current step and raises KeyboardInterrupt.
  // A state that is no longer healthy (sim/engine/health.hpp) raises RuntimeError with the reason.
  void step(long n) {
    if (n < 0) bad_argument("Simulation.step", "n", std::to_string(n) + " is negative", "n >= 0");
    SignalWatch watch;
    std::string why;
    {
      py::gil_scoped_release nogil;
      // simulation.threads, as run_simulation applies it (0: OpenMP's default, one per core).
      if (m_->opt.threads > 0) omp_set_num_threads(m_->opt.threads);
      for (long k = 0; k < n; ++k) {
        pushbelt::step(*m_, *d_);
        if ((k + 1) % 100 == 0 || k + 1 == n) {
          if (why = check_health(*m_, *d_); !why.empty()) break;
        }
        if (watch.poll()) break;
      }
    }
    if (!why.empty()) throw std::runtime_error("pushbelt.Simulation.step: the state diverged at step " + std::to_string(d_->step) + ": " + why);
    if (watch.raised()) watch.rethrow();
  }

  py::dict measure() const { return sample_dict(pushbelt::measure(*m_, *d_)); }

  const Model& model() const { return *m_; }
  const Data& data() const { return *d_; }
  Data& data() { return *d_; }
  const ScenarioSource& source() const { return src_; }

 private:
  ScenarioSource src_;
  std::unique_ptr<const Model> m_;
  std::unique_ptr<Data> d_;
};

// A read-only (rows, width) view of packed doubles owned by the Simulation `self`.
py::array view(const py::object& self, const double* data, std::vector<py::ssize_t> shape) {
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t stride = sizeof(double);
  for (std::size_t i = shape.size(); i-- > 0;) {
    strides[i] = stride;
    stride *= shape[i];
  }
  py::array a(py::dtype::of<double>(), shape, strides, data, self);
  // Writing would bypass the step's caches (rotations, contact hints): the state is read, not set.
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array block_vec3(const py::object& self, const std::vector<Vec3> BlockState::*field) {
  const Simulation& s = self.cast<const Simulation&>();
  const std::vector<Vec3>& v = s.data().blocks.*field;
  return view(self, v.empty() ? nullptr : v.front().data(), {py::ssize_t(v.size()), 3});
}

// Ring nodes as (layers, nodes, 3): node i of layer l is element l * nodes + i of RingState.
py::array ring_vec3(const py::object& self, const std::vector<Vec3> RingState::*field) {
  const Simulation& s = self.cast<const Simulation&>();
  const std::vector<Vec3>& v = s.data().rings.*field;
  if (v.size() != std::size_t(s.model().ring.layer_count()) * std::size_t(s.model().ring.nodes)) {
    throw std::logic_error("pushbelt.Simulation: the ring state is not layers x nodes");
  }
  return view(self, v.empty() ? nullptr : v.front().data(), {py::ssize_t(s.model().ring.layer_count()), py::ssize_t(s.model().ring.nodes), 3});
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation",
                         "The element-level model of a scenario, assembled at its operating point and stepped from Python.\n"
                         "State arrays are read-only numpy views of the simulator's own memory (no copy): they change in place\n"
                         "when the simulation steps, and keep the Simulation alive. SI units.")
      .def(py::init([](const py::object& scenario, const py::object& overrides) {
             return std::make_unique<Simulation>(scenario_from(scenario, overrides));
           }),
           py::arg("scenario") = py::none(), py::arg("overrides") = py::none(),
           "scenario: None (embedded reference), a YAML path or a pushbelt.Scenario; overrides: dict of scenario keys to values.")
      .def("step", &Simulation::step, py::arg("n") = 1, "Advances n time steps of dt (without the GIL; Ctrl-C stops between steps).")
      .def("measure", &Simulation::measure,
           "The measurement of the current state (sim/engine/measurement.hpp Sample) as a dict: torques [N m], forces [N],\n"
           "speeds [rad/s], ratios, slip, traction, psi, efficiency, works and energies [J], energy_balance_error [-].")
      .def_property_readonly("time", [](const Simulation& s) { return s.data().time; }, "Simulated time [s].")
      .def_property_readonly("steps", [](const Simulation& s) { return s.data().step; }, "Steps taken.")
      .def_property_readonly("dt", [](const Simulation& s) { return s.model().opt.dt; }, "Time step [s].")
      .def_property_readonly("block_count", [](const Simulation& s) { return s.model().block.count; }, "Blocks in the belt.")
      .def_property_readonly("ring_layers", [](const Simulation& s) { return s.model().ring.layer_count(); },
                             "Ring layers of both packs together (pack-major: layer l of pack p is p * layers_per_pack + l).")
      .def_property_readonly("ring_nodes", [](const Simulation& s) { return s.model().ring.nodes; }, "Nodes of each ring layer.")
      .def_property_readonly("scenario", [](const Simulation& s) { return s.source(); }, "The pushbelt.Scenario simulated.")
      .def_property_readonly(
          "block_positions", [](const py::object& self) { return block_vec3(self, &BlockState::pos); },
          "(block_count, 3) view: each block's centre of mass, world frame [m].")
      .def_property_readonly(
          "block_velocities", [](const py::object& self) { return block_vec3(self, &BlockState::vel); },
          "(block_count, 3) view: each block's centre-of-mass velocity [m/s].")
      .def_property_readonly(
          "block_angular_velocities", [](const py::object& self) { return block_vec3(self, &BlockState::omega_body); },
          "(block_count, 3) view: each block's angular velocity in its body (principal) frame [rad/s].")
      .def_property_readonly(
          "block_quaternions",
          [](const py::object& self) {
            const Simulation& s = self.cast<const Simulation&>();
            const std::vector<Quat>& q = s.data().blocks.q;
            return view(self, q.empty() ? nullptr : q.front().coeffs().data(), {py::ssize_t(q.size()), 4});
          },
          "(block_count, 4) view: each block's orientation (body to world) as unit quaternions in Eigen's storage order\n"
          "(x, y, z, w): the scalar part is the LAST column.")
      .def_property_readonly(
          "ring_positions", [](const py::object& self) { return ring_vec3(self, &RingState::pos); },
          "(ring_layers, ring_nodes, 3) view: every ring node [m].")
      .def_property_readonly(
          "ring_velocities", [](const py::object& self) { return ring_vec3(self, &RingState::vel); },
          "(ring_layers, ring_nodes, 3) view: every ring node's velocity [m/s].")
      .def("__repr__", [](const Simulation& s) {
        return "<pushbelt.Simulation " + s.model().source + ", " + std::to_string(s.model().block.count) + " blocks, t=" +
               std::to_string(s.data().time) + " s>";
      });
}

}  // namespace pushbelt::python
