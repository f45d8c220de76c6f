#include "sim/engine/belt_assembly.hpp"

#include <cmath>
#include <limits>

#include "contact/ring_spline.hpp"
#include "sim/engine/stages.hpp"
#include "sim/engine/step.hpp"
#include "sim/engine/warm_start.hpp"

namespace pushbelt {
namespace {

// Angular velocity of something moving at `speed` along the path point: about +z on the arcs
// (counter-clockwise), zero on the strands.
Vec3 path_angular_velocity(const BeltPath& path, const PathPoint& p, double speed, double offset) {
  if (p.segment == PathSegment::primary_arc) return Vec3(0, 0, speed / (path.Rp + offset));
  if (p.segment == PathSegment::secondary_arc) return Vec3(0, 0, speed / (path.Rs + offset));
  return Vec3::Zero();
}

// Nearest node of a layer to a point: used once at assembly to seed the walking searches.
int nearest_node(const Vec3* nodes, int n, const Vec3& p) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double dd = (nodes[i] - p).squaredNorm();
    if (dd < best_d) {
      best_d = dd;
      best = i;
    }
  }
  return best;
}

SplineHint seed_hint(const Vec3* nodes, int n, const Vec3& p) {
  const int i = nearest_node(nodes, n, p);
  const SplinePoint sp = closest_on_spline({nodes, nullptr, n}, p, i, 0.0, 20);
  return {sp.segment, sp.u};
}

}  // namespace

BeltCurve pitch_curve(const Model& m) {
  const double zp = m.pulley[primary].belt_plane_z(m.pulley[primary].c_target);
  const double zs = m.pulley[secondary].belt_plane_z(m.pulley[secondary].c_target);
  return BeltCurve(m.path, m.dims.center_distance, 0.0, zp, zs);
}

Mat3 block_geometry_frame(const PathPoint& p) {
  Mat3 r;
  r.col(0) = p.tangent;
  r.col(1) = p.normal;
  r.col(2) = p.tangent.cross(p.normal);
  return r;
}

void assemble_belt(const Model& m, Data& d) {
  // A warm start assembles on its own radii with the secondary sheave where they put it.
  const BeltPath& path = m.warm.on ? m.warm.path : m.path;
  const double secondary_c = m.warm.on ? warm_secondary_face(m) : m.pulley[secondary].c_target;
  const double zp = m.pulley[primary].belt_plane_z(m.pulley[primary].c_target);
  const double zs = m.pulley[secondary].belt_plane_z(secondary_c);
  const BeltCurve pitch(path, m.dims.center_distance, 0.0, zp, zs);
  const double belt_speed = m.pulley[primary].speed_target * path.Rp;
  const int nb = m.block.count;
  // The blocks sit along the loop of their rocking edges (the pitch line itself for the parametric
  // block): evenly, or touching where the warm start's model has compression.
  const BeltCurve edges(path, m.dims.center_distance, m.block.edge_height, zp, zs);
  const std::vector<double> stations = block_stations(m, edges);
  const Vec3 edge_to_com = m.block.com_geom - Vec3(0.0, m.block.edge_height, 0.0);

  for (int b = 0; b < nb; ++b) {
    const PathPoint p = edges.at(stations[std::size_t(b)]);
    const Mat3 R_wg = block_geometry_frame(p);
    const Mat3 R_wb = R_wg * m.block.R_gb;
    d.blocks.q[b] = Quat(R_wb).normalized();
    d.blocks.pos[b] = p.position + R_wg * edge_to_com;
    d.blocks.vel[b] = belt_speed * p.tangent;
    const Vec3 omega = path_angular_velocity(path, p, belt_speed, 0.0);
    d.blocks.omega_body[b] = R_wb.transpose() * omega;
    // The centre of mass is off the rocking edge, so it moves with omega x offset on the arcs.
    d.blocks.vel[b] += omega.cross(R_wg * m.block.com_geom);
    d.block_rot[b] = R_wb;
  }

  // Ring layers: nodes on the offset curve (evenly, or stretched by the warm start's tension),
  // each layer as fast as needed to go round in the blocks' time (L + 2 pi h over L), shifted
  // across the belt to its pack.
  const int n = m.ring.nodes;
  for (int k = 0; k < m.ring.layers; ++k) {
    const BeltCurve curve(path, m.dims.center_distance, m.ring.offset[k], zp, zs);
    const LayerStations at = ring_layer_stations(m, curve);
    const double speed = belt_speed * curve.length() / pitch.length();
    for (int pack = 0; pack < m.ring.packs; ++pack) {
      const std::size_t base = std::size_t(m.ring.layer_index(pack, k)) * n;
      for (int i = 0; i < n; ++i) {
        const PathPoint p = curve.at(at.s[std::size_t(i)]);
        const Vec3 across = p.tangent.cross(p.normal) * m.ring.pack_z[pack];
        d.rings.pos[base + i] = p.position + across;
        d.rings.vel[base + i] = speed * at.speed_factor[std::size_t(i)] * p.tangent;
      }
    }
  }

  // Shafts at speed, moveable sheaves at the ratio; a force-controlled sheave starts closed by
  // the flank compression that carries its force (half the clamping force per flank side over
  // the blocks in its wrap), so the start is not a hammer blow. A warm start has placed the
  // secondary sheave on its flank forces already, and turns the secondary at the model's slip.
  for (int pi = 0; pi < 2; ++pi) {
    const PulleyModel& pm = m.pulley[pi];
    PulleyState& ps = d.pulley[pi];
    ps.angle = 0;
    const double slip = m.warm.on ? m.warm.slip : 0.0;
    ps.omega = pi == primary ? pm.speed_target : (1.0 - slip) * m.pulley[primary].speed_target * path.Rp / path.Rs;
    ps.c = pi == secondary ? secondary_c : pm.c_target;
    ps.mean_speed = ps.omega;
    if (pm.sheave_control == SheaveControl::force && m.warm.on) {
      ps.clamping_force_applied = pi == secondary && zero_load_at_second_force(m, d) ? m.opt.zero_load_second_force : pm.clamping_force;
    } else if (pm.sheave_control == SheaveControl::force) {
      const double R = pi == primary ? m.path.Rp : m.path.Rs;
      const double wrap = pi == primary ? m.path.wrap_primary : m.path.wrap_secondary;
      const double blocks_in_wrap = nb * R * wrap / pitch.length();
      // The force the actuator gives first: a zero-load phase with a second force starts there.
      const double F = pi == secondary && zero_load_at_second_force(m, d) ? m.opt.zero_load_second_force : pm.clamping_force;
      const double flank_force = F / (blocks_in_wrap * pm.cos_beta);
      // The per-point stiffness is the level's split over the rows, so this holds for any layout.
      const double per_point = 2.0 * flank_force / m.block.flank_points.size();
      const double penetration = per_point / m.block_pulley.stiffness;
      ps.c += -pm.moveable_side() * 2.0 * penetration / pm.cos_beta;
      ps.clamping_force_applied = F;
    }
  }

  // Deformable sheaves of a warm start begin deflected by its loads.
  if (m.warm.on && m.warm.sheaves_deflected) {
    for (int face = 0; face < 4; ++face) {
      if (m.pulley[face / 2].deformable) d.sheave_face[face] = m.warm.sheave_face[face];
    }
  }

  // Seed the walking searches: every saddle and head finds its layer once here.
  for (int b = 0; b < nb; ++b) {
    for (int pack = 0; pack < 2; ++pack) {
      const Vec3 head = d.blocks.pos[b] + d.block_rot[b] * m.block.head_points[pack];
      const Vec3* inner = &d.rings.pos[std::size_t(m.ring.layer_index(pack, 0)) * n];
      const Vec3* outer = &d.rings.pos[std::size_t(m.ring.layer_index(pack, m.ring.layers - 1)) * n];
      const int sp = m.block.saddle_per_pack;
      for (int i = 0; i < sp; ++i) {
        const Vec3 saddle = d.blocks.pos[b] + d.block_rot[b] * m.block.saddle_point(pack, i);
        d.saddle_hint[std::size_t(b * 2 + pack) * sp + i] = seed_hint(inner, n, saddle);
      }
      d.head_hint[b * 2 + pack] = seed_hint(outer, n, head);
      if (m.ring_pillar_on) {
        // The walls look across the middle saddle point (sim/engine/stage_ring_contacts.cpp).
        const Vec3 saddle = d.blocks.pos[b] + d.block_rot[b] * m.block.middle_saddle_point(pack);
        const Vec3 up = d.block_rot[b] * m.block.radial_axis;
        for (int k = 0; k < m.ring.layers; ++k) {
          const Vec3* layer = &d.rings.pos[std::size_t(m.ring.layer_index(pack, k)) * n];
          d.pillar_hint[(b * 2 + pack) * m.ring.layers + k] = seed_hint(layer, n, saddle + ((k + 0.5) * m.ring.thickness) * up);
        }
      }
    }
  }
  for (int pack = 0; pack < m.ring.packs; ++pack) {
    for (int k = 1; k < m.ring.layers; ++k) {
      const std::size_t base = std::size_t(m.ring.layer_index(pack, k)) * n;
      const Vec3* below = &d.rings.pos[std::size_t(m.ring.layer_index(pack, k - 1)) * n];
      SplineHint h = seed_hint(below, n, d.rings.pos[base]);
      for (int i = 0; i < n; ++i) {
        const SplinePoint sp = closest_on_spline({below, nullptr, n}, d.rings.pos[base + i], h.segment, h.u, 20);
        h = {sp.segment, sp.u};
        d.ring_hint[base + i] = h;
      }
    }
  }
  // Every ring node's nearest block, once by search; the step walks from it.
  if (m.ring_ring_normal_from_blocks) {
    for (std::size_t i = 0; i < d.node_block.size(); ++i) {
      int best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (int b = 0; b < nb; ++b) {
        const double dd = (d.blocks.pos[b] - d.rings.pos[i]).squaredNorm();
        if (dd < best_d) {
          best_d = dd;
          best = b;
        }
      }
      d.node_block[i] = best;
    }
  }
  d.time = 0;
  d.step = 0;
  // The energy books start here, from the assembled state's forces (sim/engine/step.hpp).
  start_energy_books(m, d);
}

}  // namespace pushbelt
