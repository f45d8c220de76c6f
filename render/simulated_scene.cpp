#include "render/simulated_scene.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "render/belt_scene.hpp"
#include "sim/engine/measurement.hpp"
#include "sim/core/input_error.hpp"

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

// A CSV file as rows of named columns, checked for the columns needed.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& path, const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return int(i);
    }
    throw InputError(path, 1, "", "no column '" + name + "': not a file written by this version of `pushbelt run`",
                     "the run directory of `pushbelt run`");
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "missing or not readable", "the run directory of `pushbelt run`");
  Csv csv;
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  if (!std::getline(in, line)) throw InputError(path, 1, "", "empty file", "the run directory of `pushbelt run`");
  csv.header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    csv.rows.push_back(split(line));
    if (csv.rows.back().size() != csv.header.size()) {
      throw InputError(path, int(csv.rows.size()) + 1, "", "row has a different number of fields than the header",
                       "the run directory of `pushbelt run`");
    }
  }
  return csv;
}

double number(const std::string& path, int row, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v)) {
    throw InputError(path, row + 2, "", "'" + text + "' is not a finite number", "the run directory of `pushbelt run`");
  }
  return v;
}

}  // namespace

Scene build_simulated_scene(const Scenario& sc, const Model& m, const Data& d, Field field, CameraPreset camera) {
  return scene_of(sc, state_of(m, d), field, camera, d.time, "simulated");
}

Scene build_run_directory_scene(const std::string& dir, Field field, CameraPreset camera) {
  namespace fs = std::filesystem;
  const std::string scenario_path = (fs::path(dir) / "scenario.yaml").string();
  if (!fs::exists(scenario_path)) {
    throw InputError(dir, 0, "", "not a run directory: no scenario.yaml", "a directory written by `pushbelt run --out`");
  }
  const Scenario sc = load_scenario(scenario_path);

  BeltState s;
  const std::string blocks_path = (fs::path(dir) / "blocks.csv").string();
  const Csv blocks = read_csv(blocks_path);
  const int cx = blocks.column(blocks_path, "x"), cy = blocks.column(blocks_path, "y"), cz = blocks.column(blocks_path, "z");
  const int cw = blocks.column(blocks_path, "qw"), cqx = blocks.column(blocks_path, "qx"), cqy = blocks.column(blocks_path, "qy"),
            cqz = blocks.column(blocks_path, "qz");
  const int cr = blocks.column(blocks_path, "radial_position"), cq = blocks.column(blocks_path, "compression"),
            cf = blocks.column(blocks_path, "flank_normal_force"), cs = blocks.column(blocks_path, "slip_speed");
  for (std::size_t i = 0; i < blocks.rows.size(); ++i) {
    const auto& r = blocks.rows[i];
    auto num = [&](int c) { return number(blocks_path, int(i), r[c]); };
    const Eigen::Vector3d origin(num(cx), num(cy), num(cz));
    s.block_origin.push_back(origin);
    s.block_frame.push_back(Eigen::Quaterniond(num(cw), num(cqx), num(cqy), num(cqz)).normalized());
    const double radial = num(cr);
    s.radial_position.push_back(radial > 0 ? radial : nearer_axis_distance(origin, sc.variator.center_distance));
    s.compression.push_back(num(cq));
    s.flank_normal_force.push_back(num(cf));
    s.slip_speed.push_back(num(cs));
  }

  const std::string rings_path = (fs::path(dir) / "rings.csv").string();
  const Csv rings = read_csv(rings_path);
  const int cl = rings.column(rings_path, "layer"), rx = rings.column(rings_path, "x"), ry = rings.column(rings_path, "y"),
            rz = rings.column(rings_path, "z"), rt = rings.column(rings_path, "tension");
  std::map<int, std::size_t> layer_slot;
  for (std::size_t i = 0; i < rings.rows.size(); ++i) {
    const auto& r = rings.rows[i];
    const int layer = int(number(rings_path, int(i), r[cl]));
    auto [it, fresh] = layer_slot.emplace(layer, s.ring_nodes.size());
    if (fresh) {
      s.ring_nodes.emplace_back();
      s.ring_tension.emplace_back();
    }
    s.ring_nodes[it->second].emplace_back(number(rings_path, int(i), r[rx]), number(rings_path, int(i), r[ry]), number(rings_path, int(i), r[rz]));
    s.ring_tension[it->second].push_back(number(rings_path, int(i), r[rt]));
  }
  if (s.block_origin.empty()) throw InputError(blocks_path, 0, "", "no blocks", "the run directory of `pushbelt run`");

  // The simulated time from summary.json ("sim_time": value), when the run wrote one.
  double time = 0.0;
  std::ifstream summary(fs::path(dir) / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  const std::string js = text.str();
  if (const auto at = js.find("\"sim_time\": "); at != std::string::npos) time = std::strtod(js.c_str() + at + 12, nullptr);
  return scene_of(sc, s, field, camera, time, "end of run");
}

}  // namespace pushbelt
