#include "sim/run/run_files.hpp"

namespace pushbelt::run_files {

const std::vector<std::string>& written_files() {
  static const std::vector<std::string> f = {scenario, timeseries, results, xdmf, blocks, rings, wrap, summary};
  return f;
}

const std::vector<std::string>& dissipation_types() {
  static const std::vector<std::string> t = {"block_pulley", "block_block",    "block_ring",          "ring_ring",
                                             "ring_damping", "sheave_damping", "sheave_deflection"};
  return t;
}

// The order is the order of the cells write_timeseries_row writes (sim/run/run.cpp).
const std::vector<std::string>& timeseries_columns() {
  static const std::vector<std::string> c = [] {
    using namespace ts;
    std::vector<std::string> v = {time,       Tp,          Ts,           Fp,          Fs,          omega_p,
                                  omega_s,    ratio_geometric, ratio_speed, ratio_reference, slip,     traction,    psi,
                                  efficiency, band_tension, compression_lower, compression_upper, drive_torque_p,
                                  drive_torque_s, input_work, output_work, dissipated, stored, energy_balance_error,
                                  Rp_sheave,  Rs_sheave, clamping_force_s, control_slip};
    for (const std::string& t : dissipation_types()) v.push_back(dissipated_prefix + t);
    return v;
  }();
  return c;
}

const std::vector<std::string>& blocks_columns() {
  using namespace block;
  static const std::vector<std::string> c = {index, x, y, z, segment, s, wrap_angle, radial_position, compression, gap,
                                             flank_normal_force, friction_tangential, friction_radial, slip_speed, speed,
                                             qw, qx, qy, qz, sliding_angle};
  return c;
}

const std::vector<std::string>& rings_columns() {
  using namespace ring;
  static const std::vector<std::string> c = {layer, pack, layer_in_pack, node, x, y, z, tension};
  return c;
}

std::vector<std::string> wrap_columns(int ring_layers_per_pack) {
  using namespace wrapc;
  std::vector<std::string> c = {segment,     bin,        coordinate,     s,          block_samples,
                                compression, flank_normal_force, friction_tangential, friction_radial,
                                radial_position, gap,    slip_speed,     sliding_angle, running_speed,
                                groove_width, deflection_fixed, deflection_moveable, band_tension};
  for (int k = 0; k < ring_layers_per_pack; ++k) c.push_back(tension_layer_prefix + std::to_string(k));
  return c;
}

std::string header_line(const std::vector<std::string>& columns) {
  std::string out;
  for (const std::string& c : columns) out += (out.empty() ? "" : ",") + c;
  return out + "\n";
}

}  // namespace pushbelt::run_files
