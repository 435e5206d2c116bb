// Failure of *CONSTRAINED_SPOTWELD rigid links (LS-DYNA Keyword Manual, *CONSTRAINED_SPOTWELD):
// two steel plates, one 2 mm above the other, held together by one weld between their centre
// nodes, B loaded at its edge nodes while A is held at its own.
// - Before failure the weld carries the load: the force it puts on A equals the load on B
//   within 1 %, the load slowly ramped and the plates damped (quasi-static).
// - The weld fails at its force criterion (max(fn, 0) / SN)^N + (|fs| / SS)^M = 1: in tension,
//   in shear and both at 45 degrees, the load at failure is the criterion's within 2 %; after
//   it the plates part and the energy balance holds (the load's work is B's motion).
// - At time TF, and once the nodal effective plastic strain (the mean over a node's elements
//   of their mean over their points) at a weld node reaches EP.
#include "io/keyword/reader.hpp"
#include "material/material.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/state.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>
#include <tuple>

using namespace crumple;

namespace {

constexpr double kE = 2.1e11, kNu = 0.3, kRho = 7850.0;

/// Plates A (z 0) and B (z 2 mm above it), each 20 x 20 mm, 2 mm thick, 2 x 2 fully integrated
/// shells (ELFORM 16: the edge nodes' loads take no hourglass mode), centred on the z axis; A held
/// at its edge nodes; one weld from A's centre node 5 to B's, 15, with `weld` as the fields after
/// N1 N2; `material` is MID 1; `extra` loads or moves B's edge nodes (set 9).
std::string two_plates(const std::string& weld, const std::string& material, double endtim,
                       const std::string& extra) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", endtim);
  d += "*PART\nA\n1,1,1\n*PART\nB\n2,1,1\n*SECTION_SHELL\n1,16,1,3\n0.002,0.002,0.002,0.002\n";
  d += material + "*NODE\n";
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      d += fmt::format("{},{},{},0\n", 1 + i + 3 * j, 0.01 * (i - 1), 0.01 * (j - 1));
      d += fmt::format("{},{},{},0.002\n", 11 + i + 3 * j, 0.01 * (i - 1), 0.01 * (j - 1));
    }
  d += "*ELEMENT_SHELL\n";
  int e = 1;
  for (const int base : {1, 11})
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const int a = base + i + 3 * j;
        d += fmt::format("{},{},{},{},{},{}\n", e++, base == 1 ? 1 : 2, a, a + 1, a + 4, a + 3);
      }
  d += "*SET_NODE_LIST\n8\n1,2,3,4,6,7,8,9\n*BOUNDARY_SPC_SET\n8,0,1,1,1,1,1,1\n";
  d += "*SET_NODE_LIST\n9\n11,12,13,14,16,17,18,19\n*CONSTRAINED_SPOTWELD\n5,15," + weld + "\n";
  return d + extra + "*END\n";
}

std::string elastic() {
  return fmt::format("*MAT_ELASTIC\n1,{},{},{}\n", kRho, kE, kNu);
}

struct Pull {
  double load_at_failure = -1;    ///< the load on B's edge when the weld failed
  double weld_over_load = 0;      ///< |weld force| / load, the last cycle before failure
  double energy_ratio = 0;        ///< at the end, after failure
  double gap_after = 0, gap0 = 0; ///< weld node distance at the end and at t = 0
};

/// B's edge loaded along `dir` by a total force rising as F_max t / T (an eighth on each node),
/// damped; runs to 1.5 T.
Pull pull(const Vec3& dir, const std::string& weld, double f_max, double t_ramp) {
  std::string load = fmt::format("*DEFINE_CURVE\n1\n0,0\n{:.10g},{:.10g}\n", t_ramp, f_max / 8.0) +
                     fmt::format("{:.10g},{:.10g}\n", 10 * t_ramp, 10 * f_max / 8.0) +
                     "*DAMPING_GLOBAL\n0,1e4\n";
  for (int k = 0; k < 3; ++k)
    if (dir[k] != 0.0) load += fmt::format("*LOAD_NODE_SET\n9,{},1,{:.12g}\n", k + 1, dir[k]);
  solver::Solver s(io::read_deck_string(two_plates(weld, elastic(), 1.5 * t_ramp, load), "lap.k"),
                   {});
  const auto& mesh = s.setup().mesh;
  const std::size_t a = mesh.find_node(5), b = mesh.find_node(15);
  auto gap = [&](const solver::Solver& sv) {
    const auto& n = sv.state().nodes;
    return std::hypot(n.x[a] - n.x[b], n.y[a] - n.y[b], n.z[a] - n.z[b]);
  };
  Pull p;
  p.gap0 = gap(s);
  EXPECT_EQ(s.run([&](const solver::Solver& sv, bool) {
    const auto body = sv.rigid_bodies().at(0);
    const double f = f_max * sv.state().time / t_ramp;
    if (body.failed_at() < 0.0) {
      const auto w = body.body.weld_force(body.st, sv.state().nodes);
      if (f > 0.0) p.weld_over_load = std::hypot(w[0], w[1]) / f;
    } else if (p.load_at_failure < 0.0) {
      p.load_at_failure = f_max * body.failed_at() / t_ramp;
    }
  }),
            solver::Termination::Normal)
      << s.error_message();
  p.energy_ratio = s.state().energy.ratio();
  p.gap_after = gap(s);
  return p;
}

/// The load along `dir` at which (F dn / SN)^N + (F ds / SS)^M = 1 (bisection).
double criterion_load(const Vec3& dir, double sn, double ss, double n, double m) {
  const double dn = std::max(dir[2], 0.0), ds = std::hypot(dir[0], dir[1]);
  auto g = [&](double f) {
    return (sn > 0 ? std::pow(f * dn / sn, n) : 0.0) + (ss > 0 ? std::pow(f * ds / ss, m) : 0.0);
  };
  double lo = 0.0, hi = 1.0;
  while (g(hi) < 1.0) hi *= 2.0;
  for (int k = 0; k < 200; ++k) (g(0.5 * (lo + hi)) < 1.0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

} // namespace

TEST(WeldFailure, WeldCarriesTheLoadAndFailsAtItsForceCriterion) {
  const double sn = 400.0, ss = 300.0;
  const std::string fields = fmt::format("{},{},2,2", sn, ss);
  struct Case {
    const char* name;
    Vec3 dir;
    double t_ramp;
  };
  for (const Case& c : {Case{"tension", {0, 0, 1}, 0.02}, Case{"shear", {1, 0, 0}, 0.01},
                        Case{"45 degrees", {M_SQRT1_2, 0, M_SQRT1_2}, 0.02}}) {
    const double f_star = criterion_load(c.dir, sn, ss, 2, 2);
    // The ramp reaches the criterion's load two thirds of the way through T.
    const Pull p = pull(c.dir, fields, 1.5 * f_star, c.t_ramp);
    std::printf("weld %s: weld force / load %.5f before failure; load at failure / criterion "
                "%.5f (%.5g N); energy ratio %.6f; gap %.4g -> %.4g mm\n",
                c.name, p.weld_over_load, p.load_at_failure / f_star, f_star, p.energy_ratio,
                1e3 * p.gap0, 1e3 * p.gap_after);
    EXPECT_NEAR(p.weld_over_load, 1.0, 0.01) << c.name;
    EXPECT_NEAR(p.load_at_failure / f_star, 1.0, 0.02) << c.name;
    EXPECT_NEAR(p.energy_ratio, 1.0, 0.01) << c.name;
    EXPECT_GT(p.gap_after, 2.0 * p.gap0) << c.name; // the plates parted
  }
}

TEST(WeldFailure, WeldFailsAtItsTimeAndAtItsPlasticStrain) {
  // TF: the weld lets go at the first cycle at or past TF; up to then the run is the one of a
  // weld that does not fail, bit for bit.
  const std::string pulled = "*DEFINE_CURVE\n1\n0,0\n1e-3,1\n1,1\n"
                             "*BOUNDARY_PRESCRIBED_MOTION_SET\n9,3,0,1,1.0\n";
  {
    auto run = [&](const std::string& weld, std::int64_t keep_cycle, solver::NodalState& kept) {
      solver::Solver s(io::read_deck_string(two_plates(weld, elastic(), 3e-3, pulled), "tf.k"), {});
      double t_before = 0.0, failed_at = -1.0;
      std::int64_t c_before = 0;
      EXPECT_EQ(s.run([&](const solver::Solver& sv, bool) {
        const auto body = sv.rigid_bodies().at(0);
        if (body.failed_at() < 0.0) {
          t_before = sv.state().time;
          c_before = sv.state().cycle;
        } else if (failed_at < 0.0) {
          failed_at = body.failed_at();
        }
        if (sv.state().cycle == keep_cycle) kept = sv.state().nodes;
      }),
                solver::Termination::Normal)
          << s.error_message();
      return std::tuple{t_before, c_before, failed_at};
    };
    solver::NodalState with, without;
    const auto [t_before, c_before, failed_at] = run("0,0,0,0,2e-3", -1, with);
    run("0,0,0,0,2e-3", c_before, with);
    run("0,0,0,0,0", c_before, without);
    std::printf("weld TF 2e-3: failed at t = %.9g, the cycle before at %.9g (cycle %lld)\n",
                failed_at, t_before, static_cast<long long>(c_before));
    EXPECT_GE(failed_at, 2e-3);
    EXPECT_LT(t_before, 2e-3);
    EXPECT_TRUE(with == without); // bit for bit, up to the failure
  }
  // EP: plastic plates (bilinear, 250 MPa), B's edge pulled up at 1 m/s until the nodal
  // plastic strain at a weld node, computed here from the element states, reaches EP.
  const double ep = 0.01;
  const std::string plastic =
      fmt::format("*MAT_PLASTIC_KINEMATIC\n1,{},{},{},2.5e8,1e9,1\n", kRho, kE, kNu);
  solver::Solver s(io::read_deck_string(
                       two_plates(fmt::format("0,0,0,0,0,{}", ep), plastic, 2e-2, pulled), "ep.k"),
                   {});
  const auto& mesh = s.setup().mesh;
  // The nodal plastic strain at node id: the mean over its shells of their points' mean.
  auto nodal = [&](const solver::Solver& sv, model::Id id) {
    const auto i = mesh.find_node(id);
    double sum = 0.0;
    int count = 0;
    for (std::size_t bi = 0; bi < mesh.blocks.size(); ++bi) {
      const auto& blk = mesh.blocks[bi];
      const auto& bs = sv.state().blocks[bi];
      const int np = blk.shell.nip * blk.shell.in_plane_points(); // ELFORM 16: 4 x NIP
      const int nsv = static_cast<int>(material::state_variables(blk.law).size());
      const int eps = material::state_index(blk.law, "plastic_strain");
      for (std::size_t e = 0; e < blk.size(); ++e) {
        const auto nd = blk.nodes(e);
        if (std::find(nd.begin(), nd.end(), i) == nd.end()) continue;
        double mean = 0.0;
        for (int p = 0; p < np; ++p) mean += bs.material.at(e, p * nsv + eps) / np;
        sum += mean;
        ++count;
      }
    }
    return sum / count;
  };
  double before = 0.0, at = -1.0;
  ASSERT_EQ(s.run([&](const solver::Solver& sv, bool) {
    const double strain = std::max(nodal(sv, 5), nodal(sv, 15));
    if (sv.rigid_bodies().at(0).failed_at() < 0.0)
      before = strain;
    else if (at < 0.0)
      at = strain;
  }),
            solver::Termination::Normal)
      << s.error_message();
  std::printf("weld EP %g: nodal plastic strain %.6g the cycle before failure, %.6g at it\n", ep,
              before, at);
  EXPECT_LT(before, ep);
  EXPECT_GE(at, ep);
  EXPECT_LT(at, 1.1 * ep);
}

TEST(WeldFailure, BadFailureFieldsAreRefused) {
  auto error = [](const std::string& weld) {
    try {
      io::read_deck_string(two_plates(weld, elastic(), 1e-3, ""), "bad.k");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("100").find("N of *CONSTRAINED_SPOTWELD"), std::string::npos) << error("100");
  EXPECT_NE(error("0,100,2").find("M of *CONSTRAINED_SPOTWELD"), std::string::npos);
  EXPECT_NE(error("-1").find("SN of *CONSTRAINED_SPOTWELD"), std::string::npos);
  // A weld that can fail may not share a node with another weld; a force criterion needs two
  // distinct positions.
  auto setup_error = [](const std::string& deck) {
    try {
      solver::Solver s(io::read_deck_string(deck, "bad.k"), {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string shared = two_plates("100,0,2", elastic(), 1e-3, "*CONSTRAINED_SPOTWELD\n15,16\n");
  EXPECT_NE(setup_error(shared).find("share a node"), std::string::npos) << setup_error(shared);
  std::string coincident = two_plates("100,0,2", elastic(), 1e-3, "");
  coincident.replace(coincident.find("15,0,0,0.002"), 12, "15,0,0,0");
  EXPECT_NE(setup_error(coincident).find("coincide"), std::string::npos) << setup_error(coincident);
}

TEST(WeldFailure, RestartAfterFailureStepsOnBitwiseEqual) {
  // A weld that failed stays failed across a restart: save the State after the failure, restore
  // it into a fresh solver and step on, bit for bit the run straight through.
  const std::string pulled = "*DEFINE_CURVE\n1\n0,0\n1e-3,1\n1,1\n"
                             "*BOUNDARY_PRESCRIBED_MOTION_SET\n9,3,0,1,1.0\n";
  const model::Model m =
      io::read_deck_string(two_plates("0,0,0,0,1e-3", elastic(), 2e-3, pulled), "tf.k");
  solver::Solver straight(m, {});
  ASSERT_EQ(straight.run([](const solver::Solver&, bool) {}), solver::Termination::Normal);
  std::vector<char> bytes;
  {
    solver::Solver s(m, {});
    s.initialize();
    while (s.state().time < 1.5e-3) s.step();
    ASSERT_GE(s.rigid_bodies().at(0).failed_at(), 1e-3);
    bytes = solver::serialize(s.state(), s.state_ids());
  }
  solver::Solver fresh(m, {});
  fresh.restore(solver::deserialize(bytes, fresh.state_ids()));
  while (!fresh.finished()) fresh.step();
  EXPECT_TRUE(straight.state() == fresh.state());
}
