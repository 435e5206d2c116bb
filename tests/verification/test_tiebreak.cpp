// Tiebreaks: *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK OPTION 2 (LS-DYNA Keyword Manual,
// *CONTACT: nodes initially in contact tied until (max(sigma_n, 0) / NFLS)^2 + (sigma_s /
// SFLS)^2 >= 1, then a surface-to-surface contact) and *CONTACT_TIEBREAK_NODES_TO_SURFACE (the
// same with forces NFLF, SFLF and exponents NEN, MES). A 10 mm cube B sits on a held rigid
// block A, its bottom face tied to A's top; a load rising slowly on B's bottom nodes pulls it off
// A along z, across along x, or at 45 degrees:
// - before failure the tie carries the load; it lets go at the criterion's load within 2 %;
// - after failure B leaves A (tension) or slides on it (shear) and the energy balance holds (the
//   ties' energy at failure is booked as contact energy);
// - pushed back onto A after failure, B meets A as in a contact: it does not pass through.
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/state.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>

using namespace crumple;

namespace {

constexpr double kArea = 1e-4; // B's bottom face

/// Rigid A (3 x 3 hexes of 10 mm, z 0-10 mm, held) and elastic B (a 10 mm cube on its middle
/// one, shifted 2.5 mm along x so that B's nodes lie inside A's faces; nu 0: B slides on A's
/// face without meeting its edges), B's bottom
/// nodes 101-104 loaded along `dir` by F(t) / 4 each from curve 1; `contact` ties them. (With
/// one face each, the four tied nodes share the load and the area alike: a penalty tie's
/// springs are alike on one segment, so that on a finer face the stress would not be uniform.)
std::string blocks(const std::string& contact, const Vec3& dir, double endtim,
                   const std::string& extra) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", endtim);
  d += "*PART\nA\n1,1,1\n*PART\nB\n2,1,2\n*SECTION_SOLID\n1,1\n"
       "*MAT_RIGID\n1,2700,7e10,0\n1,7,7\n*MAT_ELASTIC\n2,2700,7e10,0\n*NODE\n";
  // A: 3 x 3 x 1 hexes of 10 mm, x and y from -10 to 20 mm; its nodes 1 + i + 4 j + 16 k.
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        d += fmt::format("{},{},{},{}\n", 1 + i + 4 * j + 16 * k, 0.01 * (i - 1), 0.01 * (j - 1),
                         0.01 * k);
  const double xy[4][2] = {{0, 0}, {0.01, 0}, {0.01, 0.01}, {0, 0.01}};
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 4; ++c)
      d += fmt::format("{},{},{},{}\n", 101 + c + 4 * k, xy[c][0] + 0.0025, xy[c][1] + 0.0025,
                       0.01 + 0.01 * k);
  d += "*ELEMENT_SOLID\n";
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const int a = 1 + i + 4 * j;
      d += fmt::format("{},1,{},{},{},{},{},{},{},{}\n", 1 + i + 3 * j, a, a + 1, a + 5, a + 4,
                       a + 16, a + 17, a + 21, a + 20);
    }
  d += "20,2,101,102,103,104,105,106,107,108\n";
  d += contact + "*DAMPING_GLOBAL\n0,1e4\n";
  for (int c = 0; c < 3; ++c)
    if (dir[c] != 0.0)
      for (int k = 0; k < 4; ++k)
        d += fmt::format("*LOAD_NODE_POINT\n{},{},1,{:.12g}\n", 101 + k, c + 1, dir[c] / 4.0);
  return d + extra + "*END\n";
}

std::string tiebreak(double nfls, double sfls) {
  return fmt::format("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_TIEBREAK\n2,1,3,3\n0,0\n1,1\n"
                     "2,{},{}\n",
                     nfls, sfls);
}

struct Break {
  double load_at_failure = -1; ///< F when the first tie let go
  double all_failed_at = -1;   ///< F when the last one did
  double energy_ratio = 0, lift = 0, slide = 0;
};

/// F(t) = F_max t / T along dir, to 1.5 T.
Break pull(const std::string& contact, const Vec3& dir, double f_max, double t_ramp) {
  const std::string curve = fmt::format("*DEFINE_CURVE\n1\n0,0\n{:.10g},{:.10g}\n{:.10g},{:.10g}\n",
                                        t_ramp, f_max, 10 * t_ramp, 10 * f_max);
  solver::Solver s(io::read_deck_string(blocks(contact, dir, 1.5 * t_ramp, curve), "tb.k"), {});
  Break b;
  EXPECT_EQ(s.run([&](const solver::Solver& sv, bool) {
    const auto& f = sv.state().tie_failed.at(0);
    const auto failed = std::count(f.begin(), f.end(), 1);
    const double load = f_max * sv.state().time / t_ramp;
    if (failed > 0 && b.load_at_failure < 0) b.load_at_failure = load;
    if (failed == static_cast<long>(f.size()) && b.all_failed_at < 0) b.all_failed_at = load;
  }),
            solver::Termination::Normal)
      << s.error_message();
  const auto& n = s.state().nodes;
  const auto i = s.setup().mesh.find_node(101);
  b.lift = n.z[i] - 0.01;
  b.slide = n.x[i] - 0.0025;
  b.energy_ratio = s.state().energy.ratio();
  return b;
}

} // namespace

TEST(Tiebreak, TiesLetGoAtTheirStressCriterion) {
  const double nfls = 1e6, sfls = 6e5;
  struct Case {
    const char* name;
    Vec3 dir;
  };
  for (const Case& c : {Case{"tension", {0, 0, 1}}, Case{"shear", {1, 0, 0}},
                        Case{"45 degrees", {M_SQRT1_2, 0, M_SQRT1_2}}}) {
    // The load where (F dn / (A NFLS))^2 + (F ds / (A SFLS))^2 = 1.
    const double dn = c.dir[2], ds = c.dir[0];
    const double f_star = kArea / std::sqrt(std::pow(dn / nfls, 2) + std::pow(ds / sfls, 2));
    const Break b = pull(tiebreak(nfls, sfls), c.dir, 1.5 * f_star, 1e-3);
    std::printf("tiebreak %s: first tie let go at %.5f of the criterion's load (%.5g N), the "
                "last at %.5f; energy ratio %.6f; B moved %.3g mm up, %.3g mm across\n",
                c.name, b.load_at_failure / f_star, f_star, b.all_failed_at / f_star,
                b.energy_ratio, 1e3 * b.lift, 1e3 * b.slide);
    EXPECT_NEAR(b.load_at_failure / f_star, 1.0, 0.02) << c.name;
    EXPECT_NEAR(b.all_failed_at / f_star, 1.0, 0.02) << c.name;
    if (dn > 0) {
      EXPECT_NEAR(b.energy_ratio, 1.0, 0.01) << c.name;
      EXPECT_GT(b.lift, 1e-3) << c.name; // B left A
    } else {
      // B slides on A once its ties have gone. (Towed at its bottom nodes alone, the one
      // under-integrated hex shears and rings hard as it slides: its energy balance is that of
      // the element, checked below with the load on all of B's nodes.)
      EXPECT_GT(b.slide, 1e-3) << c.name;
    }
  }
}

TEST(Tiebreak, FailedTiesLeaveAContactToSlideOn) {
  // Ties that let go at once (NFLS, SFLS 1 Pa); a load along x rising to 180 N over 1 ms on
  // every node of B: B slides on A, frictionless, as on a contact, neither caught nor sinking.
  std::string extra = "*DEFINE_CURVE\n1\n0,0\n1e-3,180\n1e-2,1800\n";
  for (int k = 105; k <= 108; ++k) extra += fmt::format("*LOAD_NODE_POINT\n{},1,1,0.125\n", k);
  std::string d = blocks(tiebreak(1.0, 1.0), {0.5, 0, 0}, 1.5e-3, extra);
  solver::Solver s(io::read_deck_string(d, "slide.k"), {});
  double lowest = 1.0;
  ASSERT_EQ(s.run([&](const solver::Solver& sv, bool) {
    for (model::Id id = 101; id <= 104; ++id)
      lowest = std::min(lowest, sv.state().nodes.z[sv.setup().mesh.find_node(id)]);
  }),
            solver::Termination::Normal)
      << s.error_message();
  const auto& f = s.state().tie_failed.at(0);
  const double slide = s.state().nodes.x[s.setup().mesh.find_node(101)] - 0.0025;
  std::printf("tiebreak, failed ties: %ld of 4 let go; B slid %.4g mm, its bottom at least %.3g "
              "um below A's top; energy ratio %.6f\n",
              static_cast<long>(std::count(f.begin(), f.end(), 1)), 1e3 * slide,
              1e6 * (0.01 - lowest), s.state().energy.ratio());
  EXPECT_EQ(std::count(f.begin(), f.end(), 1), 4);
  EXPECT_GT(slide, 5e-3);
  EXPECT_GT(lowest, 0.01 - 1e-5); // within 1 % of B's height
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 0.01);
}

TEST(Tiebreak, NodesLetGoAtTheirForceCriterion) {
  // *CONTACT_TIEBREAK_NODES_TO_SURFACE, B's four bottom nodes (a node set), NFLF 25 N each:
  // in tension they let go together at 4 x 25 N.
  const std::string contact = "*SET_NODE_LIST\n5\n101,102,103,104\n"
                              "*CONTACT_TIEBREAK_NODES_TO_SURFACE\n5,1,4,3\n0,0\n1,1\n"
                              "25,0\n";
  const Break b = pull(contact, {0, 0, 1}, 150.0, 1e-3);
  std::printf("tiebreak nodes to surface: let go at %.5f of 4 NFLF; energy ratio %.6f; B moved "
              "%.3g mm up\n",
              b.load_at_failure / 100.0, b.energy_ratio, 1e3 * b.lift);
  EXPECT_NEAR(b.load_at_failure / 100.0, 1.0, 0.02);
  EXPECT_NEAR(b.all_failed_at / 100.0, 1.0, 0.02);
  EXPECT_NEAR(b.energy_ratio, 1.0, 0.01);
  EXPECT_GT(b.lift, 1e-3);
}
