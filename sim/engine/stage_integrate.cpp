// Time integration: symplectic Euler (kick with the forces of the current state, then drift), the
// block rotation by the symmetric splitting of the free rigid body into rotations about its
// principal axes (McLachlan 1993, Reich 1994): each part is exact, the composition is symplectic,
// keeps |L| exactly and the energy within a bounded error, so the gyroscopic term is right
// without a solve.
#include <cmath>

#include "sim/engine/stages.hpp"

namespace pushbelt {
namespace {

// Rotates the body about its principal axis k by the angle its momentum turns it in time h; the
// body-frame momentum turns the opposite way.
inline void rotate_about_axis(int k, double h, const Vec3& inertia, Vec3& L, Quat& q) {
  const double angle = L(k) / inertia(k) * h;
  // One sine and cosine of the half angle give both the quaternion and the momentum rotation; the
  // half angle is tiny in a step (omega dt ~ 1e-4), where the series is exact to 1e-20.
  const double x = 0.5 * angle;
  double hc, hs;
  if (std::fabs(x) < 1e-3) {
    const double x2 = x * x;
    hs = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0));
    hc = 1.0 - 0.5 * x2 * (1.0 - x2 / 12.0);
  } else {
    hc = std::cos(x);
    hs = std::sin(x);
  }
  const double c = 1.0 - 2.0 * hs * hs, s = 2.0 * hs * hc;
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double li = L(i), lj = L(j);
  L(i) = c * li + s * lj;
  L(j) = -s * li + c * lj;
  Quat dq(hc, 0, 0, 0);
  dq.coeffs()(k) = hs;  // coeffs() is (x, y, z, w)
  q = q * dq;
}

}  // namespace

void stage_integrate(const Model& m, Data& d) {
  const double dt = m.opt.dt;
  const double inv_mass = 1.0 / m.block.mass;
  const Vec3& I = m.block.principal_inertia;
  const bool gyroscopic = m.opt.on(Part::gyroscopic);
  const IndexRange blocks = my_blocks(m, d);
  for (int b = blocks.begin; b < blocks.end; ++b) {
    d.blocks.vel[b] += dt * inv_mass * d.acc.block_force[b];
    d.blocks.pos[b] += dt * d.blocks.vel[b];
    if (!gyroscopic) {
      // The ablation: I dw/dt = torque without w x I w, the body turned by the exact rotation
      // of its new angular velocity.
      const Vec3 w = d.blocks.omega_body[b] + dt * (d.block_rot[b].transpose() * d.acc.block_torque[b]).cwiseQuotient(I);
      const double angle = w.norm() * dt;
      Quat q = d.blocks.q[b];
      if (angle > 0) q = q * Quat(Eigen::AngleAxisd(angle, w.normalized()));
      q.normalize();
      d.blocks.q[b] = q;
      d.blocks.omega_body[b] = w;
      d.block_rot[b] = q.toRotationMatrix();
      continue;
    }
    Vec3 L = I.cwiseProduct(d.blocks.omega_body[b]);
    L += dt * (d.block_rot[b].transpose() * d.acc.block_torque[b]);
    Quat q = d.blocks.q[b];
    rotate_about_axis(0, 0.5 * dt, I, L, q);
    rotate_about_axis(1, 0.5 * dt, I, L, q);
    rotate_about_axis(2, dt, I, L, q);
    rotate_about_axis(1, 0.5 * dt, I, L, q);
    rotate_about_axis(0, 0.5 * dt, I, L, q);
    q.normalize();
    d.blocks.q[b] = q;
    d.blocks.omega_body[b] = L.cwiseQuotient(I);
    d.block_rot[b] = q.toRotationMatrix();
  }

  for_each_node(my_nodes(m, d), m.ring.nodes, m.ring.layers, [&](const RingNode& node) {
    const double inv = 1.0 / m.ring.node_mass[node.k];
    d.rings.vel[node.idx] += dt * inv * d.acc.node_force[node.idx];
    d.rings.pos[node.idx] += dt * d.rings.vel[node.idx];
  });

  // The shafts and sheaves; the end of the step's parallel region is the barrier after it.
#pragma omp single nowait
  {
  for (int pi = 0; pi < 2; ++pi) {
    const PulleyModel& pm = m.pulley[pi];
    PulleyState& ps = d.pulley[pi];
    ps.omega += dt * (ps.drive_torque + ps.belt_torque) / pm.shaft_inertia;
    ps.angle += dt * ps.omega;
    if (pm.sheave_control == SheaveControl::force) {
      const double force = -pm.moveable_side() * ps.clamping_force_applied + ps.axial_force_moveable - pm.sheave_damping * ps.c_rate;
      ps.c_rate += dt * force / pm.sheave_mass;
      ps.c += dt * ps.c_rate;
    } else {
      ps.c = pm.c_target;
      ps.c_rate = 0;
    }
  }
  d.time += dt;
  ++d.step;
  }
}

}  // namespace pushbelt
