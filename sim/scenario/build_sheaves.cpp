// The deformable sheaves of the Model: each face's compliance (plate theory or the user's
// influence table), its tilt spring, and how fast its quasi-static field may follow the loads
// without the explicit coupling to the block contacts going unstable (pulleys/sheave_deflection.hpp).
#include <cmath>
#include <sstream>

#include "sim/scenario/build_model.hpp"
#include "sim/core/csv.hpp"
#include "sim/core/input_error.hpp"

namespace pushbelt {
namespace {

constexpr int max_table_radii = 79;  // with the hub node, the 80 nodes a field may have

SheaveCompliance face_compliance(const PulleySetParams& set, const std::string& prefix) {
  const SheaveParams& sh = set.sheave;
  if (sh.model == "plate") {
    SheavePlate plate;
    plate.hub_radius = sh.hub_radius;
    plate.outer_radius = set.sheave_outer_radius;
    plate.hub_thickness = sh.hub_thickness;
    plate.rim_thickness = sh.rim_thickness;
    plate.youngs_modulus = sh.youngs_modulus;
    plate.poisson_ratio = sh.poisson_ratio;
    plate.density = sh.density;
    return plate_compliance(plate, sh.radial_nodes, sh.fourier_order);
  }
  const std::string key = prefix + ".sheave.table";
  const std::string allowed = "a CSV influence table as docs/sheaves.md describes";
    // Only a regular file below the size limit is read: a FIFO would block the reader, a device
  // would feed it without end.
  constexpr std::size_t max_table_bytes = std::size_t(16) << 20;
  const SheaveTable rows = read_sheave_table(sh.table, key, max_table_bytes);
  SheaveCompliance c;
  try {
    c = table_compliance(rows, sh.fourier_order, sh.hub_radius, set.sheave_outer_radius);
  } catch (const SheaveTableError& e) {
    throw InputError(sh.table, e.line(), key, e.what(), allowed);
  }
  if (c.nodes() > max_table_radii + 1) {
    throw InputError(sh.table, 0, key, "the table has " + std::to_string(c.nodes()) + " radii", "at most " + std::to_string(max_table_radii));
  }
  return c;
}

// Radial positions of the flank contact levels relative to the pitch line (geometry y).
std::vector<double> flank_offsets(const BlockModel& b) {
  std::vector<double> y;
  for (const Vec3& p : b.flank_points) y.push_back((b.R_gb * p + b.com_geom).y());
  return y;
}

}  // namespace

SheaveTable read_sheave_table(const std::string& path, const std::string& key, std::size_t max_bytes) {
  // The file through sim/core's CSV module (its errors name the file, the line and the column);
  // pulleys/ gets the numbers and checks the grid, naming the lines of the rows it refuses.
  const std::string text = read_text_file(path, max_bytes, key);
  const CsvColumns c = CsvColumns::parse(text, path, CsvShortRow::is_error);
  const std::string allowed = "a CSV influence table as docs/sheaves.md describes";
  for (const char* need : {"load_radius", "radius", "angle_deg", "deflection"}) {
    if (!c.has(need)) throw InputError(path, 0, key, std::string("the header has no column '") + need + "'", allowed);
  }
  for (std::size_t i = 0; i < c.header().size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (c.header()[i] == c.header()[j]) throw InputError(path, 0, key, "the header names column '" + c.header()[i] + "' twice", allowed);
    }
  }
  SheaveTable t;
  t.load_radius = c.finite_numbers("load_radius");
  t.radius = c.finite_numbers("radius");
  t.angle_deg = c.finite_numbers("angle_deg");
  t.deflection = c.finite_numbers("deflection");
  for (std::size_t i = 0; i < c.rows(); ++i) t.line.push_back(c.line_of(i));
  return t;
}

void build_sheave_deflection(const Scenario& s, Model& m) {
  for (int pi = 0; pi < 2; ++pi) {
    const PulleySetParams& set = pi == primary ? s.variator.primary : s.variator.secondary;
    const std::string prefix = pi == primary ? "variator.primary" : "variator.secondary";
    const SheaveParams& sh = set.sheave;
    PulleyModel& pm = m.pulley[pi];
    pm.deformable = sh.model != "none";
    if (!pm.deformable) continue;
    const SheaveCompliance compliance = face_compliance(set, prefix);
    const SheaveResponse response = sh.response == "modal" ? SheaveResponse::modal : SheaveResponse::quasi_static;
    // A face is held by every flank point in the groove: the axial part of its normal stiffness.
    const double k_axial = m.block_pulley.stiffness * pm.cos_beta * pm.cos_beta;
    for (int side : {+1, -1}) {
      const bool fixed = side == pm.fixed_side;
      SheaveDeflectionModel dm = make_sheave_deflection(compliance, sh.fourier_order,
                                                        fixed ? sh.fixed_tilt_stiffness : sh.moveable_tilt_stiffness,
                                                        fixed ? sh.fixed_tilt_clearance : sh.moveable_tilt_clearance, response,
                                                        sh.modal_damping_ratio);
      const ContactCoupling cc = contact_coupling(dm, k_axial, m.block.geom.thickness, flank_offsets(m.block),
                                                  set.min_running_radius, set.max_running_radius);
      // One step moves the stiffest pattern the whole way (twice that would diverge).
      dm.relaxation = 1.0 / (1.0 + cc.compliance_ratio);
      dm.static_relaxation = dm.relaxation;
      if (response == SheaveResponse::modal) {
        SheaveDeflectionModel whole = dm;
        whole.response = SheaveResponse::quasi_static;
        const ContactCoupling all = contact_coupling(whole, k_axial, m.block.geom.thickness, flank_offsets(m.block),
                                                     set.min_running_radius, set.max_running_radius);
        dm.static_relaxation = 1.0 / (1.0 + all.compliance_ratio);
      }
      if (response == SheaveResponse::modal && cc.modal_omega_sq > 0) {
        pm.sheave_critical_dt = std::min(pm.sheave_critical_dt, 2.0 / std::sqrt(cc.modal_omega_sq));
      }
      pm.face_deflection[side > 0 ? 0 : 1] = std::move(dm);
    }
  }
}

}  // namespace pushbelt
