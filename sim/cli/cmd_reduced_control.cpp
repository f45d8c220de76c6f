// `pushbelt reduced slip-control`: the slip controller of docs/control.md at the scenario's
// operating point, as the reduced model sees it. For each ratio and setpoint: the plant the gains
// are designed for (the falling branch where it is worse) and the plant of the reduced traction
// curve itself, the scheduled gains and where they put the poles, and the step response the linear
// loop predicts on the curve's plant: what an element-level setpoint step is held against.
#include <memory>

#include "pulleys/slip_control.hpp"
#include "sim/cli/reduced_common.hpp"
#include "sim/scenario/build_model.hpp"
#include "sim/scenario/reduced_scenario.hpp"

namespace pushbelt {
namespace {

struct SlipControlArgs {
  ScenarioArgs scenario;
  OutputArgs output;
  std::string ratios, setpoints;
};

int run_slip_control(const SlipControlArgs& a) {
  Scenario s = a.scenario.load();
  const std::vector<double> ratios = a.ratios.empty() ? std::vector<double>{s.operation.ratio} : parse_number_list("--ratio", a.ratios);
  check_ratios(s, ratios);
  const std::vector<double> setpoints =
      a.setpoints.empty() ? std::vector<double>{s.control.slip_setpoint} : parse_number_list("--setpoint", a.setpoints);
  CsvTable table({"ratio", "setpoint", "mu0", "M_nu_curve", "M_nu_design", "a_curve", "a_design", "b", "kp", "ki", "real_pole",
                  "damping", "rise_time", "overshoot", "settling_time"});
  for (double rg : ratios) {
    s.operation.ratio = rg;
    for (double nu : setpoints) {
      if (!(nu > 0 && nu < 0.2 && traction_curve(s).mu(nu) > 0))
        bad_option("--setpoint", std::to_string(nu) + " carries no torque on the traction curve", "0 < value < 0.2 where mu_eff > 0");
      const SlipControlDesign d = slip_control_design(s, nu);
      const StepResponse& r = d.response;
      table.add({rg, nu, d.mu, d.slope, d.design_slope, d.on_curve.a, d.designed.a, d.designed.b, d.gains.kp, d.gains.ki,
                 d.gains.real_pole, d.gains.damping, r.rise_time, r.overshoot, r.settling_time});
    }
  }
  a.output.write(table, {"setpoint", "rise_time", {"ratio"}, "slip-control step response (reduced model)"});
  return 0;
}

}  // namespace

void add_reduced_control_commands(CLI::App* reduced, std::vector<Command>& subs) {
  auto sc = std::make_shared<SlipControlArgs>();
  CLI::App* c = reduced->add_subcommand("slip-control", "Slip controller gains and the predicted setpoint step response at the scenario's point (thesis ch. 7, docs/control.md)");
  sc->scenario.add_to(c);
  sc->output.add_to(c);
  c->add_option("--ratio", sc->ratios, "Geometric ratio(s) rg, comma-separated (default operation.ratio)");
  c->add_option("--setpoint", sc->setpoints, "Slip setpoint(s), comma-separated (default control.slip.setpoint)");
  subs.push_back({c, [sc] { return run_slip_control(*sc); }});
}

}  // namespace pushbelt
