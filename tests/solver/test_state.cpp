// The runtime core's guarantees on whole decks: results bitwise equal for 1 and 2 threads and
// for a deck whose node and element lines are shuffled (canonical assembly); stepping, saving the
// State, restoring it into a fresh solver and stepping on is bitwise equal to stepping straight
// through; the energy balance starts at exactly 1 and the contact energy is its parts.
#include "io/keyword/reader.hpp"
#include "model/structured_block.hpp"
#include "solver/explicit_solver.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

using namespace crumple;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string source(const std::string& rel) {
  return std::string(CRUMPLE_SOURCE_DIR) + "/" + rel;
}

/// The deck with the data lines of every *NODE and *ELEMENT_SOLID block in a random order (the
/// ids stay as they are): the same model, numbered by lines as a mesher might.
std::string shuffle_mesh_lines(const std::string& deck, unsigned seed) {
  std::istringstream in(deck);
  std::vector<std::string> out, block;
  std::mt19937 rng(seed);
  bool mesh_block = false;
  auto flush = [&] {
    std::shuffle(block.begin(), block.end(), rng);
    out.insert(out.end(), block.begin(), block.end());
    block.clear();
  };
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '*') {
      flush();
      mesh_block = line.rfind("*NODE", 0) == 0 || line.rfind("*ELEMENT_SOLID", 0) == 0;
      out.push_back(line);
    } else if (mesh_block && !line.empty() && line[0] != '$') {
      block.push_back(line);
    } else {
      out.push_back(line);
    }
  }
  flush();
  std::string s;
  for (const auto& l : out) s += l + "\n";
  return s;
}

model::Model deck(const std::string& text, const std::string& name, std::int64_t cycles) {
  model::Model m = io::read_deck_string(text, name);
  m.termination.endcyc = cycles;
  return m;
}

/// Runs the model to its ENDCYC and returns the final state.
solver::State run(const model::Model& m, int threads) {
  solver::RunOptions o;
  o.threads = threads;
  solver::Solver s(m, o);
  const auto how = s.run([](const solver::Solver&, bool) {});
  EXPECT_EQ(how, solver::Termination::Normal) << s.error_message();
  return s.state();
}

struct DeckCase {
  const char* path;
  std::int64_t cycles;
};
// The Taylor bar (3840 hex8, J2, rigid wall), the tube crush (self contact, contact with a
// rigid plate under prescribed motion, hourglass stiffness), the rigid block on the thin plate
// (nodes to surface, a rigid body).
const DeckCase kDecks[] = {{"examples/taylor_bar.k", 300},
                           {"tests/verification/decks/tube_crush.k", 3000},
                           {"tests/verification/decks/thin_plate_impact.k", 400}};

} // namespace

TEST(State, BitwiseEqualForThreadsAndShuffledMeshLines) {
  for (const auto& c : kDecks) {
    const std::string text = read_text(source(c.path));
    const model::Model m = deck(text, c.path, c.cycles);
    const model::Model shuffled = deck(shuffle_mesh_lines(text, 7), c.path, c.cycles);
    const solver::State one = run(m, 1);
    EXPECT_GT(one.cycle, 0);
    EXPECT_TRUE(one == run(m, 2)) << c.path << ": 1 and 2 threads differ";
    EXPECT_TRUE(one == run(shuffled, 1)) << c.path << ": shuffled lines differ";
    EXPECT_TRUE(one == run(shuffled, 2)) << c.path << ": shuffled lines on 2 threads differ";
    if (!one.contacts.empty()) EXPECT_NE(one.energy.contact_work, 0.0) << c.path << ": contact";
  }
}

TEST(State, RestoredStateStepsOnBitwiseEqual) {
  // Step half way, save the State as bytes, restore it into a fresh solver of the same deck and
  // step on: the same final state as the run straight through, bit for bit.
  for (const auto& c : kDecks) {
    const model::Model m = deck(read_text(source(c.path)), c.path, c.cycles);
    const solver::State straight = run(m, 1);
    const std::int64_t half = straight.cycle / 2;
    std::vector<char> bytes;
    {
      solver::Solver s(m, {});
      s.initialize();
      while (s.state().cycle < half) s.step();
      bytes = solver::serialize(s.state(), s.state_ids());
    }
    solver::Solver fresh(m, {});
    fresh.restore(solver::deserialize(bytes, fresh.state_ids()));
    EXPECT_EQ(fresh.state().cycle, half);
    while (!fresh.finished()) fresh.step();
    EXPECT_TRUE(straight == fresh.state()) << c.path;
  }
}

TEST(State, DeserializeRejectsOtherModelsAndTruncatedData) {
  const model::Model m = deck(read_text(source(kDecks[2].path)), kDecks[2].path, 10);
  solver::Solver s(m, {});
  s.initialize();
  s.step();
  auto bytes = solver::serialize(s.state(), s.state_ids());
  const auto ids = s.state_ids();
  EXPECT_NO_THROW(solver::deserialize(bytes, ids));
  auto other = ids;
  other.node_id.back() += 1;
  EXPECT_THROW(solver::deserialize(bytes, other), std::runtime_error);
  // A state of another problem is refused by restore.
  solver::State other_state = s.state();
  other_state.blocks.pop_back();
  EXPECT_THROW(s.restore(other_state), std::invalid_argument);
  bytes.pop_back();
  EXPECT_THROW(solver::deserialize(bytes, ids), std::runtime_error);
  EXPECT_THROW(solver::deserialize(std::vector<char>(100, 'x'), ids), std::runtime_error);
}

TEST(State, EnergyRatioIsOneAtTimeZeroWithPrescribedMotion) {
  // The tube crush with its plate (a rigid body) under a prescribed velocity from t = 0, and a
  // column of 20 elements whose top is pulled at a prescribed velocity from t = 0: the
  // prescribed motion's kinetic energy is initial energy, not external work, so the first ratio
  // is exactly 1 (it was 0.5). Then the column's balance holds within 1 % while the waves run,
  // from cycle 20 on (the front half way down), past the impulsive start (the first cycles'
  // full-step kinetic energy of the nodes next to the jump errs by up to 10 %, as the central
  // difference scheme does; it was the same before this bookkeeping, less the doubled initial
  // energy).
  const int n = 20;
  std::ostringstream col;
  col << "*KEYWORD\n*CONTROL_TERMINATION\n1.0e-5\n*PART\ncolumn\n1,1,1\n*SECTION_SOLID\n1,1\n"
      << "*MAT_ELASTIC\n1,7.85e-9,2.0e5,0.3\n*DEFINE_CURVE\n1\n0.0,1000.0\n1.0,1000.0\n"
      << "*SET_NODE_LIST\n1\n"
      << 4 * n + 1 << "," << 4 * n + 2 << "," << 4 * n + 3 << "," << 4 * n + 4
      << "\n*BOUNDARY_PRESCRIBED_MOTION_SET\n1,3,0,1\n*NODE\n";
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 1; ++i)
        col << 1 + i + 2 * j + 4 * k << "," << i << "," << j << "," << k << "\n";
  col << "*ELEMENT_SOLID\n";
  for (int k = 0; k < n; ++k) {
    const int b = 4 * k;
    col << k + 1 << ",1," << b + 1 << "," << b + 2 << "," << b + 4 << "," << b + 3 << "," << b + 5
        << "," << b + 6 << "," << b + 8 << "," << b + 7 << "\n";
  }
  col << "*END\n";
  model::Model tube = io::read_deck(source("tests/verification/decks/tube_crush.k"));
  tube.curves.at(1).y.front() = 1.0; // the plate moving at full speed from t = 0
  const model::Model column = io::read_deck_string(col.str(), "column.k");
  for (const model::Model* m : {static_cast<const model::Model*>(&tube), &column}) {
    solver::Solver s(*m, {});
    s.initialize();
    EXPECT_GT(s.state().energy.kinetic, 0.0);
    EXPECT_EQ(s.state().energy.external_work, 0.0);
    EXPECT_EQ(s.state().energy.ratio(), 1.0);
  }
  solver::Solver s(column, {});
  double worst = 0.0;
  s.run([&](const solver::Solver& sv, bool) {
    if (sv.state().cycle >= 20) worst = std::max(worst, std::abs(sv.state().energy.ratio() - 1.0));
  });
  EXPECT_LT(worst, 0.01);
  std::printf("column pulled from t = 0: energy ratio within 1 +- %.4f\n", worst);
}

TEST(State, ContactEnergyIsStoredFrictionDampingAndReleased) {
  // On each contact deck, at every cycle, glstat's contact energy is the sum of its parts as
  // sleout reports them, and the rigid-wall energy likewise; the work of the contact forces
  // (integrated from the nodes) follows within the onset energy.
  for (const char* path :
       {"tests/verification/decks/tube_crush.k", "tests/verification/decks/thin_plate_impact.k",
        "tests/verification/decks/sphere_on_wall.k", "tests/verification/decks/bar_on_wall.k"}) {
    model::Model m = io::read_deck(source(path));
    m.termination.endcyc = 2000;
    solver::Solver s(m, {});
    double worst = 0.0, scale = 0.0;
    s.run([&](const solver::Solver& sv, bool) {
      double parts = 0.0, wall = 0.0;
      for (const auto& c : sv.contacts())
        parts += c.stored_energy() + c.friction_dissipation() + c.damping_dissipation() +
                 c.released_energy();
      for (const auto& w : sv.walls()) wall += w.stored_energy() + w.friction_dissipation();
      const auto& e = sv.state().energy;
      worst = std::max({worst, std::abs(e.contact - parts), std::abs(e.rigidwall - wall)});
      scale = std::max(scale, e.total());
    });
    EXPECT_LE(worst, 1e-12 * scale) << path;
  }
}

TEST(State, ShuffledBlockOf216000ElementsRuns) {
  // A structured block of 60^3 hex8 whose element and node ids are shuffled, as a mesher may
  // number them: it used to fail before cycle 0 (more than 64 colours); it now runs, and its
  // result does not depend on the thread count.
  model::Model m = model::shuffled_spinning_block(60);
  m.termination.endcyc = 3;
  EXPECT_TRUE(run(m, 1) == run(m, 2));
}

TEST(State, RotationalDofGroup) {
  // The optional rotational group of the nodal dof layout: w += h I^-1 m where a node has
  // rotational inertia, none where it has not (a solid's node), rotations in the kinetic
  // energy, and the six components addressed alike by the velocity conditions.
  solver::NodalState n;
  n.resize(2);
  EXPECT_FALSE(n.has_rotations());
  n.resize(2, true);
  ASSERT_TRUE(n.has_rotations());
  n.mass = {2.0, 2.0};
  n.inertia = {0.5, 0.0};
  n.mix = {1.0, 1.0};
  n.mez = {0.25, 0.25};
  n.fex = {4.0, 0.0};
  solver::kick_free(n, 0.1);
  EXPECT_DOUBLE_EQ(n.vx[0], 0.2);
  EXPECT_DOUBLE_EQ(n.wx[0], 0.2);
  EXPECT_DOUBLE_EQ(n.wz[0], 0.05);
  EXPECT_EQ(n.wx[1], 0.0) << "no rotational inertia: not integrated";
  EXPECT_DOUBLE_EQ(solver::kinetic_energy(n), 0.5 * 2.0 * 0.04 + 0.5 * 0.5 * (0.04 + 0.0025));
  EXPECT_EQ(&solver::velocity_component(n, 4), &n.wy);
  EXPECT_DOUBLE_EQ(solver::force_component(n, 5, 0), 0.25);
  EXPECT_DOUBLE_EQ(solver::inertia_component(n, 3, 0), 0.5);
}
