#include "render/simulated_scene.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "render/belt_scene.hpp"
#include "sim/core/csv.hpp"
#include "sim/core/input_error.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/run/run_files.hpp"

namespace pushbelt {
namespace {

// What a picture needs of a belt state, whether it comes from memory or from files.
struct BeltState {
  std::vector<Eigen::Vector3d> block_origin;  // rocking-edge centre (block-frame origin)
  std::vector<Eigen::Quaterniond> block_frame;
  std::vector<double> radial_position, compression, flank_normal_force, slip_speed;
  std::vector<std::vector<Eigen::Vector3d>> ring_nodes;  // per layer
  std::vector<std::vector<double>> ring_tension;
};

double block_value(const BeltState& s, int b, Field f) {
  switch (f) {
    case Field::radial_position: return s.radial_position[b];
    case Field::block_compression: return s.compression[b];
    case Field::flank_normal_force: return s.flank_normal_force[b];
    case Field::slip_speed: return s.slip_speed[b];
    case Field::ring_tension: return no_value;
  }
  return no_value;
}

// Distance from the nearer pulley axis in the belt plane.
double nearer_axis_distance(const Eigen::Vector3d& p, double center_distance) {
  return std::min(p.head<2>().norm(), (p.head<2>() - Eigen::Vector2d(center_distance, 0)).norm());
}

Scene scene_of(const Scenario& sc, const BeltState& s, Field field, CameraPreset camera, double time, const std::string& what) {
  Scene scene;
  set_scene_field(scene, field);
  scene.camera.preset = camera;
  scene.block_meshes.push_back(scenario_block_mesh(sc));
  scene.pulleys = pulley_drawings(sc);
  const FieldSpec& spec = field_spec(field);
  for (std::size_t b = 0; b < s.block_origin.size(); ++b) {
    scene.blocks.push_back(block_at(s.block_origin[b], s.block_frame[b], spec.on_blocks ? block_value(s, int(b), field) : no_value));
  }
  for (std::size_t l = 0; l < s.ring_nodes.size(); ++l) {
    RingLayer ring;
    ring.nodes = s.ring_nodes[l];
    ring.width = sc.belt.rings.width;
    ring.thickness = sc.belt.rings.thickness;
    if (spec.on_rings) {
      for (std::size_t i = 0; i < ring.nodes.size(); ++i) {
        ring.values.push_back(field == Field::ring_tension ? s.ring_tension[l][i]
                                                           : nearer_axis_distance(ring.nodes[i], sc.variator.center_distance));
      }
    }
    scene.rings.push_back(std::move(ring));
  }
  char caption[512];
  std::snprintf(caption, sizeof caption, "pushbelt  |  %s  |  rg = %.3f  |  %zu blocks, %zu ring layers  |  %s at t = %.4f s", sc.source.c_str(),
                sc.operation.ratio, s.block_origin.size(), s.ring_nodes.size(), what.c_str(), time);
  scene.caption = caption;
  return scene;
}

BeltState state_of(const Model& m, const Data& d) {
  BeltState s;
  const auto records = block_records(m, d);
  for (int b = 0; b < m.block.count; ++b) {
    s.block_origin.push_back(records[b].rocking_edge);
    s.block_frame.push_back(Eigen::Quaterniond(d.block_rot[b] * m.block.R_gb.transpose()).normalized());
    s.radial_position.push_back(records[b].radial_position > 0 ? records[b].radial_position
                                                               : nearer_axis_distance(records[b].rocking_edge, m.dims.center_distance));
    s.compression.push_back(records[b].compression);
    s.flank_normal_force.push_back(records[b].flank_normal_force);
    s.slip_speed.push_back(records[b].slip_speed);
  }
  const int n = m.ring.nodes;
  for (int l = 0; l < m.ring.layer_count(); ++l) {
    s.ring_nodes.emplace_back(d.rings.pos.begin() + std::ptrdiff_t(l) * n, d.rings.pos.begin() + std::ptrdiff_t(l + 1) * n);
    s.ring_tension.emplace_back(d.segment_tension.begin() + std::ptrdiff_t(l) * n, d.segment_tension.begin() + std::ptrdiff_t(l + 1) * n);
  }
  return s;
}

}  // namespace

Scene build_simulated_scene(const Scenario& sc, const Model& m, const Data& d, Field field, CameraPreset camera) {
  return scene_of(sc, state_of(m, d), field, camera, d.time, "simulated");
}

Scene build_run_directory_scene(const std::string& dir, Field field, CameraPreset camera) {
  namespace fs = std::filesystem;
  const std::string scenario_path = (fs::path(dir) / run_files::scenario).string();
  if (!fs::exists(scenario_path)) {
    throw InputError(dir, 0, "", "not a run directory: no scenario.yaml", "a directory written by `pushbelt run --out`");
  }
  const Scenario sc = load_scenario(scenario_path);

  // The end state by column name (sim/run/run_files.hpp): a file that is cut short is an error.
  namespace rf = run_files;
  BeltState s;
  const std::string blocks_path = (fs::path(dir) / rf::blocks).string();
  const CsvColumns blocks = CsvColumns::read(blocks_path, CsvShortRow::is_error);
  const std::vector<double> x = blocks.finite_numbers(rf::block::x), y = blocks.finite_numbers(rf::block::y),
                            z = blocks.finite_numbers(rf::block::z), qw = blocks.finite_numbers(rf::block::qw),
                            qx = blocks.finite_numbers(rf::block::qx), qy = blocks.finite_numbers(rf::block::qy),
                            qz = blocks.finite_numbers(rf::block::qz), radial = blocks.finite_numbers(rf::block::radial_position),
                            compression = blocks.finite_numbers(rf::block::compression),
                            flank = blocks.finite_numbers(rf::block::flank_normal_force),
                            slip = blocks.finite_numbers(rf::block::slip_speed);
  for (std::size_t i = 0; i < blocks.rows(); ++i) {
    const Eigen::Vector3d origin(x[i], y[i], z[i]);
    s.block_origin.push_back(origin);
    s.block_frame.push_back(Eigen::Quaterniond(qw[i], qx[i], qy[i], qz[i]).normalized());
    s.radial_position.push_back(radial[i] > 0 ? radial[i] : nearer_axis_distance(origin, sc.variator.center_distance));
    s.compression.push_back(compression[i]);
    s.flank_normal_force.push_back(flank[i]);
    s.slip_speed.push_back(slip[i]);
  }

  const std::string rings_path = (fs::path(dir) / rf::rings).string();
  const CsvColumns rings = CsvColumns::read(rings_path, CsvShortRow::is_error);
  const std::vector<double> layer = rings.finite_numbers(rf::ring::layer), rx = rings.finite_numbers(rf::ring::x),
                            ry = rings.finite_numbers(rf::ring::y), rz = rings.finite_numbers(rf::ring::z),
                            tension = rings.finite_numbers(rf::ring::tension);
  std::map<int, std::size_t> layer_slot;
  for (std::size_t i = 0; i < rings.rows(); ++i) {
    auto [it, fresh] = layer_slot.emplace(int(layer[i]), s.ring_nodes.size());
    if (fresh) {
      s.ring_nodes.emplace_back();
      s.ring_tension.emplace_back();
    }
    s.ring_nodes[it->second].emplace_back(rx[i], ry[i], rz[i]);
    s.ring_tension[it->second].push_back(tension[i]);
  }
  if (s.block_origin.empty()) throw InputError(blocks_path, 0, "", "no blocks", "the run directory of `pushbelt run`");

  // The simulated time from summary.json ("sim_time": value), when the run wrote one.
  double time = 0.0;
  const fs::path summary_path = fs::path(dir) / rf::summary;
  if (fs::is_regular_file(summary_path)) {
    const std::string js = read_text_file(summary_path.string());
    const std::string key = std::string("\"") + rf::key::sim_time + "\": ";
    if (const auto at = js.find(key); at != std::string::npos) time = std::strtod(js.c_str() + at + key.size(), nullptr);
    if (!std::isfinite(time)) time = 0.0;
  }
  return scene_of(sc, s, field, camera, time, "end of run");
}

}  // namespace pushbelt
