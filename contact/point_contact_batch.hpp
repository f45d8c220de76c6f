// The contact point law of contact/point_contact.hpp for a batch of contact points at once, in
// structure-of-arrays form and in SIMD lanes. One contact's step is a few hundred instructions
// with little that depends on the step before it, so the scalar law is bound by the count of
// its instructions, not by memory or by its square roots (docs/performance.md); lanes of the
// machine's vector width take that count down for all of them together.
//
// It is the same law: normal penalty with a damper that never pulls, the spring-slider with its
// creep, the books by the trapezoid of the forces. It covers the laws the ring contacts use: the
// spring-slider with the coulomb, static and Stribeck laws, with or without a relaxation time or
// a load-following creep. batchable() says which laws these are; the others (a bounded creep, a
// law without memory, the viscous laws) go through point_contact. Each lane's result does not
// depend on its place in the batch or on the other lanes, so a stage that sends all its contacts
// through the batch gives the same bits whichever thread takes which contacts.
#pragma once

#include "contact/point_contact.hpp"

namespace pushbelt {

// Contacts per batch: a multiple of every SIMD width (2, 4 and 8 doubles).
inline constexpr int contact_batch_size = 32;

// One batch, a contact per index. The caller fills the inputs and the state of every index: an
// index without a contact gets penetration <= 0 (its result is then that of an open contact).
struct ContactBatch {
  static constexpr int N = contact_batch_size;
  // Inputs: unit normal (pushes the first body), penetration (> 0 in contact), velocity of the
  // first body relative to the second, and what the contact carried at the step before (the
  // damper's part of its normal force as a vector, and its friction; contact/point_contact.hpp).
  alignas(64) double nx[N], ny[N], nz[N], penetration[N];
  alignas(64) double vx[N], vy[N], vz[N];
  alignas(64) double damper_x[N], damper_y[N], damper_z[N];
  alignas(64) double friction_before_x[N], friction_before_y[N], friction_before_z[N];
  // State, read and updated: the spring-slider displacement (world frame).
  alignas(64) double xi_x[N], xi_y[N], xi_z[N];
  // Results, as PointContactResult's members.
  alignas(64) double force_x[N], force_y[N], force_z[N];
  alignas(64) double friction_x[N], friction_y[N], friction_z[N];
  alignas(64) double normal_force[N], slip_speed[N], power[N], friction_power[N], elastic[N];
  alignas(64) bool sliding[N];
};

// Whether point_contact_batch takes this law (see above).
bool batchable(const PointContactLaw& c);

// point_contact for every index of the batch, with time step dt. c must be batchable.
void point_contact_batch(const PointContactLaw& c, double dt, ContactBatch& b);

// Index i of a batch's results as point_contact returns them.
inline PointContactResult batch_result(const ContactBatch& b, int i) {
  PointContactResult r;
  r.force = Eigen::Vector3d(b.force_x[i], b.force_y[i], b.force_z[i]);
  r.friction = Eigen::Vector3d(b.friction_x[i], b.friction_y[i], b.friction_z[i]);
  r.normal_force = b.normal_force[i];
  r.slip_speed = b.slip_speed[i];
  r.power = b.power[i];
  r.friction_power = b.friction_power[i];
  r.elastic = b.elastic[i];
  r.sliding = b.sliding[i];
  return r;
}

}  // namespace pushbelt
