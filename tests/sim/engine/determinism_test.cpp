// The same bits for any number of threads: every parallel loop writes per-contact results and
// every body gathers its own forces in a fixed order, so there is nothing to reorder.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "sim/engine/step.hpp"
#include "tests/support/dem_fixture.hpp"

namespace pushbelt {
namespace {

Data run_steps(const Model& m, int threads, int steps) {
  omp_set_num_threads(threads);
  Data d = make_data(m);
  assemble_belt(m, d);
  for (int k = 0; k < steps; ++k) step(m, d);
  return d;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// The bodies' states of two runs, bit for bit.
void expect_same_bodies(const Data& one, const Data& two) {
  EXPECT_TRUE(same_bits(one.blocks.pos, two.blocks.pos));
  EXPECT_TRUE(same_bits(one.blocks.vel, two.blocks.vel));
  EXPECT_TRUE(same_bits(one.rings.pos, two.rings.pos));
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalStates) {
  // Loaded, so friction, compression and the ring contacts are all at work.
  const Model m = test::reference_model({{"operation.primary_torque", "120"}, {"simulation.ramp_time", "0"}});
  const int steps = 400;
  const Data one = run_steps(m, 1, steps);
  const Data two = run_steps(m, 2, steps);
  expect_same_bodies(one, two);
  EXPECT_TRUE(same_bits(one.blocks.omega_body, two.blocks.omega_body));
  EXPECT_TRUE(same_bits(one.rings.vel, two.rings.vel));
  EXPECT_EQ(std::memcmp(&one.pulley[0], &two.pulley[0], sizeof(PulleyState)), 0);
  EXPECT_EQ(std::memcmp(&one.pulley[1], &two.pulley[1], sizeof(PulleyState)), 0);
  EXPECT_EQ(one.energy.dissipated_block_pulley, two.energy.dissipated_block_pulley);
  EXPECT_EQ(one.energy.dissipated_ring_ring, two.energy.dissipated_ring_ring);
  EXPECT_EQ(one.energy.input_work, two.energy.input_work);
  // Three threads split the blocks, the nodes and the layers differently from each other (and
  // from two): the stages that skip a barrier must still only read what is theirs.
  const Data three = run_steps(m, 3, steps);
  expect_same_bodies(one, three);
  EXPECT_TRUE(same_bits(one.rings.vel, three.rings.vel));
  EXPECT_EQ(one.energy.dissipated_block_block, three.energy.dissipated_block_block);
  // And the run did something: the belt moved and carried load.
  EXPECT_GT(std::fabs(one.pulley[primary].belt_torque), 1.0);
  omp_set_num_threads(omp_get_num_procs());
}

TEST(Determinism, ImplicitRingsOfOneNodePerBlockGiveIdenticalStates) {
  // The implicit axial solve runs per layer on the thread that gathered it.
  const Model m = test::reference_model({{"operation.primary_torque", "120"},
                                         {"simulation.ramp_time", "0"},
                                         {"belt.rings.node_placement", "per_block"},
                                         {"belt.rings.axial_integration", "implicit"},
                                         {"contact.ring_ring.stiffness", "7.5e6"},
                                         {"contact.ring_ring.tangential_stiffness", "5e6"}});
  ASSERT_EQ(m.ring.nodes, m.block.count);
  const int steps = 200;
  const Data one = run_steps(m, 1, steps);
  const Data two = run_steps(m, 2, steps);
  const Data three = run_steps(m, 3, steps);
  expect_same_bodies(one, two);
  expect_same_bodies(one, three);
  EXPECT_TRUE(same_bits(one.rings.vel, two.rings.vel));
  EXPECT_TRUE(same_bits(one.rings.vel, three.rings.vel));
  EXPECT_TRUE(same_bits(one.segment_tension, three.segment_tension));
  EXPECT_EQ(one.energy.dissipated_ring_damping, two.energy.dissipated_ring_damping);
  EXPECT_EQ(one.energy.dissipated_ring_damping, three.energy.dissipated_ring_damping);
  EXPECT_GT(one.energy.dissipated_ring_damping, 0.0);
  omp_set_num_threads(omp_get_num_procs());
}

TEST(Determinism, DeformableSheavesGiveIdenticalStatesOnOneAndTwoThreads) {
  // Both pulleys deformable, the primary force-controlled too, so the faces' fields, their loads
  // and the sheave motion all take part.
  const Model m = test::reference_model({{"operation.primary_torque", "120"},
                                         {"simulation.ramp_time", "0"},
                                         {"operation.primary_sheave", "force"},
                                         {"operation.primary_clamping_force", "22000"},
                                         {"variator.primary.sheave.model", "plate"},
                                         {"variator.secondary.sheave.model", "plate"}});
  const int steps = 400;
  const Data one = run_steps(m, 1, steps);
  const Data two = run_steps(m, 2, steps);
  expect_same_bodies(one, two);
  for (int face = 0; face < 4; ++face) {
    EXPECT_TRUE(same_bits(one.sheave_face[face].field.table, two.sheave_face[face].field.table)) << "face " << face;
    EXPECT_TRUE(same_bits(one.sheave_face[face].held, two.sheave_face[face].held)) << "face " << face;
  }
  EXPECT_EQ(std::memcmp(&one.pulley[0], &two.pulley[0], sizeof(PulleyState)), 0);
  EXPECT_EQ(one.energy.dissipated_sheave_deflection, two.energy.dissipated_sheave_deflection);
  // Three threads: the faces' loop and the block ranges split differently again.
  const Data three = run_steps(m, 3, steps);
  expect_same_bodies(one, three);
  EXPECT_TRUE(same_bits(one.sheave_face[2].field.table, three.sheave_face[2].field.table));
  // The faces did deflect.
  double largest = 0;
  for (double v : one.sheave_face[0].field.table) largest = std::max(largest, std::fabs(v));
  EXPECT_GT(largest, 1e-7);
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace
}  // namespace pushbelt
