// The files of a run directory (docs/element_model.md): each file's name, its columns and the
// summary.json keys readers use. Writers (sim/run/run.cpp) build their headers from these lists and
// readers (render/simulated_scene.cpp, sim/validation/io.cpp) look columns up by these constants,
// so a renamed column is renamed in one place. wrap.csv is written in sim/engine/measurement.cpp,
// below this room: its header is checked against wrap_columns() by a test.
#pragma once

#include <string>
#include <vector>

namespace pushbelt::run_files {

// File names inside a run directory.
inline constexpr const char* summary = "summary.json";
inline constexpr const char* timeseries = "timeseries.csv";
inline constexpr const char* blocks = "blocks.csv";
inline constexpr const char* rings = "rings.csv";
inline constexpr const char* wrap = "wrap.csv";
inline constexpr const char* scenario = "scenario.yaml";
// The HDF5 superset of the files above (sim/run/results_file.hpp) and its XDMF description for
// ParaView (sim/run/xdmf.hpp).
inline constexpr const char* results = "results.h5";
inline constexpr const char* xdmf = "results.xmf";
// The state to go on from (sim/run/checkpoint_file.hpp): written by --checkpoint-every and when a
// signal interrupts the run; not among written_files (a run that ends without one has none).
inline constexpr const char* checkpoint = "checkpoint.bin";
// Written beside the run by others: `pushbelt validate` logs each run into it, `--render-every`
// writes its pictures into the folder. A run neither removes nor counts them as foreign.
inline constexpr const char* log = "run.log";
inline constexpr const char* frames = "frames";

// The files a run writes, summary.json last (its presence means the run ended).
const std::vector<std::string>& written_files();

// timeseries.csv: one row per sample interval.
namespace ts {
inline constexpr const char *time = "time", *Tp = "Tp", *Ts = "Ts", *Fp = "Fp", *Fs = "Fs", *omega_p = "omega_p",
                            *omega_s = "omega_s", *ratio_geometric = "ratio_geometric", *ratio_speed = "ratio_speed",
                            *ratio_reference = "ratio_reference",
                            *slip = "slip", *traction = "traction", *psi = "psi", *efficiency = "efficiency",
                            *band_tension = "band_tension", *compression_lower = "compression_lower",
                            *compression_upper = "compression_upper", *drive_torque_p = "drive_torque_p",
                            *drive_torque_s = "drive_torque_s", *input_work = "input_work", *output_work = "output_work",
                            *dissipated = "dissipated", *stored = "stored", *energy_balance_error = "energy_balance_error",
                            *Rp_sheave = "Rp_sheave", *Rs_sheave = "Rs_sheave",
                            *clamping_force_s = "clamping_force_s", *control_slip = "control_slip";
// The dissipation of one contact type: "dissipated_" + type (block_pulley, block_block, ...).
inline constexpr const char* dissipated_prefix = "dissipated_";
}  // namespace ts
const std::vector<std::string>& timeseries_columns();
// The contact types of the dissipated_* columns, in column order.
const std::vector<std::string>& dissipation_types();

// blocks.csv: every block at the end of the run.
namespace block {
inline constexpr const char *index = "index", *x = "x", *y = "y", *z = "z", *segment = "segment", *s = "s",
                            *wrap_angle = "wrap_angle", *radial_position = "radial_position", *compression = "compression",
                            *gap = "gap", *flank_normal_force = "flank_normal_force", *friction_tangential = "friction_tangential",
                            *friction_radial = "friction_radial", *slip_speed = "slip_speed", *speed = "speed", *qw = "qw",
                            *qx = "qx", *qy = "qy", *qz = "qz", *sliding_angle = "sliding_angle";
}  // namespace block
const std::vector<std::string>& blocks_columns();

// rings.csv: every ring node at the end, with the tension of the segment that starts there.
namespace ring {
inline constexpr const char *layer = "layer", *pack = "pack", *layer_in_pack = "layer_in_pack", *node = "node", *x = "x",
                            *y = "y", *z = "z", *tension = "tension";
}  // namespace ring
const std::vector<std::string>& rings_columns();

// wrap.csv: distributions along the belt, one row per bin of each segment; then one tension column
// per ring layer of a pack (tension_layer_0, ...).
namespace wrapc {
inline constexpr const char *segment = "segment", *bin = "bin", *coordinate = "coordinate", *s = "s",
                            *block_samples = "block_samples", *compression = "compression",
                            *flank_normal_force = "flank_normal_force", *friction_tangential = "friction_tangential",
                            *friction_radial = "friction_radial", *radial_position = "radial_position", *gap = "gap",
                            *slip_speed = "slip_speed", *sliding_angle = "sliding_angle", *running_speed = "running_speed",
                            *groove_width = "groove_width", *deflection_fixed = "deflection_fixed",
                            *deflection_moveable = "deflection_moveable", *band_tension = "band_tension";
inline constexpr const char* tension_layer_prefix = "tension_layer_";
}  // namespace wrapc
std::vector<std::string> wrap_columns(int ring_layers_per_pack);

// summary.json keys that readers use.
namespace key {
inline constexpr const char *status = "status", *diagnosis = "diagnosis", *sim_time = "sim_time", *wall_time = "wall_time",
                            *steady_since = "steady_since", *blocks = "blocks", *play = "play", *block_mass = "block_mass",
                            *energy_balance_error = "energy_balance_error", *Fs = "Fs", *stage_seconds = "stage_seconds",
                            *averages_left_out = "averages_left_out";
}  // namespace key

// The statuses of summary.json.
namespace status {
inline constexpr const char *steady = "steady", *end_time = "end_time", *diverged = "diverged", *runaway = "runaway",
                            *interrupted = "interrupted";
}  // namespace status

// A header line: the columns joined by commas, with the newline.
std::string header_line(const std::vector<std::string>& columns);

}  // namespace pushbelt::run_files
