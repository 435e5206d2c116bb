// The same model on 1 and 2 threads gives bitwise identical states (fixed chunks, reductions
// combined in chunk order, nodal sums through the node-to-corner list).
#include "io/keyword/reader.hpp"
#include "model/structured_block.hpp"
#include "solver/explicit_solver.hpp"

#include <gtest/gtest.h>

using namespace crumple;

namespace {

model::Model block_on_wall(int n) {
  model::Model m;
  m.deck_file = "determinism";
  // A slightly skewed block so that every element differs.
  model::add_structured_block(m, 1, n, n, n, [](int i, int j, int k) {
    return std::array<double, 3>{i + 0.05 * j, j + 0.03 * k, k + 0.02 * i};
  });
  m.parts[1] = {1, "block", 1, 1, 0, 0, {}};
  m.sections[1] = {1, 1, {}};
  m.materials[1] = model::plastic_kinematic_material(1, 7.85e-9, 2.1e5, 0.3, 250.0, 1000.0, 1.0);
  m.control_hourglass.ihq = 4;
  m.control_hourglass.qh = 0.05;
  m.termination.endtim = 1.0;
  m.termination.endcyc = 60;
  m.termination.given = true;
  model::InitialVelocity iv;
  iv.v = {1000.0, 0, -50000.0};
  iv.omega = 200.0;
  iv.axis = {0, 1, 0};
  m.initial_velocities.push_back(iv);
  model::RigidWallPlanar w;
  w.id = 1;
  w.tail = {0, 0, -0.01};
  w.head = {0, 0, 1};
  w.fric = 0.3;
  m.rigid_walls.push_back(w);
  return m;
}

/// The nodal states of two runs, bitwise.
void expect_same_nodes(const solver::NodalState& a, const solver::NodalState& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.vz, b.vz);
}

} // namespace

TEST(Determinism, OneAndTwoThreadsAreBitwiseEqual) {
  const model::Model m = block_on_wall(17); // 4913 elements, 5832 nodes: several chunks
  solver::State states[2];
  for (int t = 0; t < 2; ++t) {
    solver::RunOptions o;
    o.threads = t + 1;
    solver::Solver s(m, o);
    ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
        << s.error_message();
    EXPECT_GT(s.walls()[0].active_count(), 0u);
    states[t] = s.state();
  }
  expect_same_nodes(states[0].nodes, states[1].nodes);
  EXPECT_EQ(states[0].blocks[0], states[1].blocks[0]);
  EXPECT_EQ(states[0].energy.internal, states[1].energy.internal);
  EXPECT_EQ(states[0].energy.hourglass, states[1].energy.hourglass);
  EXPECT_EQ(states[0].energy.contact, states[1].energy.contact);
}

TEST(Determinism, ContactOnOneAndTwoThreadsIsBitwiseEqual) {
  // The tube crush deck (self contact, and the tube on a rigid plate with friction) for its first
  // 4000 cycles: the plate presses on the tube's end and the self contact tests its 722 slave
  // nodes for onset every cycle. The contact pairs are updated in fixed chunks of slaves on any
  // thread, and their forces scattered in slave order.
  model::Model m =
      io::read_deck(std::string(CRUMPLE_SOURCE_DIR) + "/tests/verification/decks/tube_crush.k");
  m.termination.endcyc = 4000;
  solver::State states[2];
  std::size_t active[2] = {0, 0};
  for (int t = 0; t < 2; ++t) {
    solver::RunOptions o;
    o.threads = t + 1;
    solver::Solver s(m, o);
    ASSERT_EQ(s.run([&](const solver::Solver& sv, bool) {
      active[t] = std::max(active[t], sv.contacts()[1].active_count());
    }),
              solver::Termination::Normal)
        << s.error_message();
    states[t] = s.state();
  }
  EXPECT_GT(active[0], 0u) << "the plate pressed on the tube";
  EXPECT_EQ(active[0], active[1]);
  expect_same_nodes(states[0].nodes, states[1].nodes);
  EXPECT_EQ(states[0].energy.contact, states[1].energy.contact);
  EXPECT_EQ(states[0].energy.internal, states[1].energy.internal);
}
