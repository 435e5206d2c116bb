// Four-node tetrahedra (solid ELFORM 10): a free element is stable at its step and not beyond
// it (the step bound is exact for the regular tetrahedron); a bar of Kuhn
// tetrahedra carries the 1-D elastic wave (sigma = rho c v); two identical tetrahedral bars
// meeting through surface-to-surface contact on their triangular faces exchange velocities
// (1-D impact of equal impedances), with momentum kept.
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/state.hpp"

#include <array>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <random>
#include <string>

using namespace crumple;
using crumple::InputError;

namespace {

const double kE = 2.1e11, kRho = 7850.0;

/// A box a x a x (z1 - z0) of n x n x nz cells, each split into the six Kuhn tetrahedra
/// (conforming across cells), node ids from n0, element ids from e0, part `part`. Written as
/// N1 N2 N3 N4 N4 N4 N4 N4 with positive volumes.
struct TetBox {
  int n0, e0, part, n, nz;
  double a, z0, z1;
  int node(int i, int j, int k) const { return n0 + i + (n + 1) * (j + (n + 1) * k); }
  std::array<double, 3> at(int i, int j, int k) const {
    return {a * i / n, a * j / n, z0 + (z1 - z0) * k / nz};
  }
  std::string nodes(double vz = 0.0) const {
    std::string d = "*NODE\n";
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          const auto p = at(i, j, k);
          d += fmt::format("{},{:.12g},{:.12g},{:.12g}\n", node(i, j, k), p[0], p[1], p[2]);
        }
    (void)vz;
    return d;
  }
  std::string elements() const {
    std::string d = "*ELEMENT_SOLID\n";
    int e = e0;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          for (const auto& p : perms) {
            int c[3] = {i, j, k};
            std::array<std::array<int, 3>, 4> v;
            v[0] = {c[0], c[1], c[2]};
            for (int s = 0; s < 3; ++s) {
              c[p[s]] += 1;
              v[s + 1] = {c[0], c[1], c[2]};
            }
            std::array<int, 4> id;
            std::array<std::array<double, 3>, 4> x;
            for (int q = 0; q < 4; ++q) {
              id[q] = node(v[q][0], v[q][1], v[q][2]);
              x[q] = at(v[q][0], v[q][1], v[q][2]);
            }
            double e1[3], e2[3], e3[3];
            for (int q = 0; q < 3; ++q) {
              e1[q] = x[1][q] - x[0][q];
              e2[q] = x[2][q] - x[0][q];
              e3[q] = x[3][q] - x[0][q];
            }
            const double vol = e1[0] * (e2[1] * e3[2] - e2[2] * e3[1]) -
                               e1[1] * (e2[0] * e3[2] - e2[2] * e3[0]) +
                               e1[2] * (e2[0] * e3[1] - e2[1] * e3[0]);
            if (vol < 0) std::swap(id[1], id[2]);
            d += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", e++, part, id[0], id[1], id[2],
                             id[3], id[3], id[3], id[3], id[3]);
          }
    return d;
  }
  std::string face_set(int sid, int k) const {
    std::string d = fmt::format("*SET_NODE_LIST\n{}\n", sid);
    int c = 0;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) d += fmt::format("{}{}", node(i, j, k), ++c % 8 ? "," : "\n");
    return d + (c % 8 ? "\n" : "");
  }
};

} // namespace

TEST(Tet4, StableStepIsTheFreeElementsLimit) {
  // A regular tetrahedron with random nodal velocities, without bulk viscosity. The step bound
  // 2 / omega_max is exact for it: at TSSFAC 0.9 its highest mode stays bounded over 900
  // cycles (the energy measured at whole steps swings with that mode, here within 30 %, and
  // does not grow); at TSSFAC 1 (the limit itself) the mode is not held and the energy grows
  // many times over.
  auto run = [](double tssfac, double& lo, double& hi, double& late) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double L = 0.01;
    std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n0.002,0\n";
    d += fmt::format("*CONTROL_TIMESTEP\n0,{}\n*CONTROL_BULK_VISCOSITY\n1e-12,1e-12\n", tssfac);
    d += "*PART\nt\n1,1,1\n*SECTION_SOLID\n1,10\n";
    d += fmt::format("*MAT_ELASTIC\n1,{},{},0.3\n*NODE\n", kRho, kE);
    d += fmt::format("1,{0},{0},{0}\n2,{0},-{0},-{0}\n3,-{0},{0},-{0}\n4,-{0},-{0},{0}\n", L);
    d += "*ELEMENT_SOLID\n1,1,1,2,4,3,3,3,3,3\n*INITIAL_VELOCITY_NODE\n";
    for (int i = 1; i <= 4; ++i) d += fmt::format("{},{},{},{}\n", i, u(rng), u(rng), u(rng));
    d += "*END\n";
    solver::Solver s(io::read_deck_string(d, "free_tet.k"), {});
    lo = 1e9, hi = 0, late = 0;
    s.run([&](const solver::Solver& sv, bool) {
      const double r = sv.state().energy.ratio();
      lo = std::min(lo, r);
      hi = std::max(hi, r);
      if (sv.state().time > 0.001) late = std::max(late, r);
    });
    return s.state().cycle;
  };
  double lo, hi, late;
  const auto cycles = run(0.9, lo, hi, late);
  EXPECT_GT(cycles, 800);
  EXPECT_GT(lo, 0.7);
  EXPECT_LT(hi, 1.5);
  EXPECT_LT(late, hi + 1e-9); // no growth in the second half
  std::printf("free tet4 at TSSFAC 0.9: %lld cycles, energy ratio %.4f .. %.4f\n",
              static_cast<long long>(cycles), lo, hi);
  double lo1, hi1, late1;
  run(1.0, lo1, hi1, late1);
  EXPECT_GT(hi1, 5.0);
  std::printf("free tet4 at TSSFAC 1.0: energy ratio up to %.1f\n", hi1);
}

namespace {

/// A 2 x 2 x 20 cell bar of Kuhn tetrahedra (nu = 0) of solid formulation `elform`, pushed at
/// V on its top end (ramped over 2 us), the bottom held: sigma_zz / (-rho c V) behind the front.
double tet_bar_wave(const std::string& elform, double& energy_ratio, int& count) {
  const double c = std::sqrt(kE / kRho), V = 1.0, ramp = 2e-6;
  TetBox bar{1, 1, 1, 2, 20, 0.02, 0.0, 0.2};
  const double endtim = 0.12 / c + 0.5 * ramp; // front 12 cm down from the top
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", endtim);
  d += "*PART\nbar\n1,1,1\n*SECTION_SOLID\n1," + elform + "\n";
  d += fmt::format("*MAT_ELASTIC\n1,{},{},0.0\n", kRho, kE);
  d += bar.nodes() + bar.elements() + bar.face_set(1, 0) + bar.face_set(2, bar.nz);
  d += fmt::format("*BOUNDARY_SPC_SET\n1,0,0,0,1\n*DEFINE_CURVE\n1\n0,0\n{:.6g},{}\n1,{}\n"
                   "*BOUNDARY_PRESCRIBED_MOTION_SET\n2,3,0,1,-1.0\n*END\n",
                   ramp, V, V);
  solver::Solver s(io::read_deck_string(d, "tet_bar.k"), {});
  EXPECT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  const auto& blk = s.setup().mesh.blocks[0];
  const auto& n = s.state().nodes;
  double sum = 0.0;
  count = 0;
  for (std::size_t e = 0; e < blk.size(); ++e) {
    double zc = 0.0;
    const auto nodes = blk.nodes(e);
    for (const auto i : nodes) zc += n.z[i] / static_cast<double>(nodes.size());
    if (zc < 0.13 || zc > 0.18) continue;
    sum += s.state().blocks[0].stress.at(e, 2);
    ++count;
  }
  energy_ratio = s.state().energy.ratio();
  return sum / count / (-kRho * c * V);
}

} // namespace

TEST(Tet4, BarCarriesThePlaneWave) {
  // ELFORM 10, and the same tetrahedra as degenerate one-point hexahedra (ELFORM 1, N4 = N5 =
  // ... = N8, LS-DYNA's treatment with ESORT 0): within 2 % of the plane wave, energy 1 %.
  double er = 0;
  int count = 0;
  const double ratio = tet_bar_wave("10", er, count);
  EXPECT_NEAR(ratio, 1.0, 0.02);
  EXPECT_NEAR(er, 1.0, 0.01);
  std::printf("tet4 bar: sigma_zz / (rho c v) %.4f over %d elements; energy ratio %.5f\n", ratio,
              count, er);
  const double degenerate = tet_bar_wave("1", er, count);
  EXPECT_NEAR(degenerate, 1.0, 0.02);
  EXPECT_NEAR(er, 1.0, 0.01);
  std::printf("the same as degenerate hex8: sigma_zz / (rho c v) %.4f; energy ratio %.5f\n",
              degenerate, er);
}

TEST(Tet4, TwoBarsExchangeVelocitiesThroughTheirFaces) {
  // Two identical tetrahedral bars (nu = 0) meet end to end at 2 m/s closing speed through
  // *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE on their triangular faces: after the impact (2 L / c)
  // the striker is at rest and the struck bar moves at its speed; momentum kept exactly.
  const double c = std::sqrt(kE / kRho), v = 2.0;
  TetBox lo{1, 1, 1, 2, 10, 0.02, 0.0, 0.1}, hi{1001, 1001, 2, 2, 10, 0.02, 0.1005, 0.2005};
  std::string d =
      "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", 0.0005 / v + 3.0 * 0.1 / c);
  d += "*PART\nstruck\n1,1,1\n*PART\nstriker\n2,1,1\n*SECTION_SOLID\n1,10\n";
  d += fmt::format("*MAT_ELASTIC\n1,{},{},0.0\n", kRho, kE);
  d += lo.nodes() + hi.nodes() + lo.elements() + hi.elements();
  d += fmt::format("*INITIAL_VELOCITY_GENERATION\n2,2,0,0,0,{}\n0,0,0,0,0,0\n", -v);
  d += "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n2,1,3,3\n0\n2,2\n*END\n";
  solver::Solver s(io::read_deck_string(d, "tet_bars.k"), {});
  const double p0 = -v * kRho * 0.02 * 0.02 * 0.1;
  ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  const auto& n = s.state().nodes;
  double p[2] = {0, 0}, m[2] = {0, 0};
  for (std::size_t i = 0; i < n.vz.size(); ++i) {
    const int side = s.setup().mesh.node_id[i] > 1000 ? 1 : 0;
    p[side] += n.mass[i] * n.vz[i];
    m[side] += n.mass[i];
  }
  EXPECT_NEAR((p[0] + p[1]) / p0, 1.0, 1e-9);
  EXPECT_NEAR(p[0] / m[0] / -v, 1.0, 0.03);
  EXPECT_NEAR(p[1] / m[1] / -v, 0.0, 0.03);
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 0.01);
  std::printf("tet4 bars: struck %.4f v, striker %.4f v; momentum %.12f; energy ratio %.5f\n",
              p[0] / m[0] / -v, p[1] / m[1] / -v, (p[0] + p[1]) / p0, s.state().energy.ratio());
}

TEST(Tet4, InputRules) {
  // ELFORM 10 takes tetrahedra only; an inverted one is an error naming it; ESORT 1 makes an
  // ELFORM 1 part of tetrahedra ELFORM 10; without it they are degenerate hexahedra.
  auto deck = [](const std::string& elform, const std::string& conn, const std::string& extra) {
    return "*KEYWORD\n*CONTROL_TERMINATION\n1e-6,0\n*PART\nt\n1,1,1\n*SECTION_SOLID\n1," + elform +
           "\n*MAT_ELASTIC\n1,7850,2.1e11,0.3\n*NODE\n1,0,0,0\n2,1,0,0\n3,0,1,0\n"
           "4,0,0,1\n5,1,1,0\n6,1,0,1\n7,1,1,1\n8,0,1,1\n*ELEMENT_SOLID\n" +
           conn + "\n" + extra + "*END\n";
  };
  auto type_of = [&](const std::string& d) {
    solver::Solver s(io::read_deck_string(d, "t.k"), {});
    return s.setup().mesh.blocks.at(0).type;
  };
  EXPECT_EQ(type_of(deck("10", "1,1,1,2,3,4,4,4,4,4", "")), element::ElementType::Tet4);
  EXPECT_EQ(type_of(deck("10", "1,1,1,2,3,4", "")), element::ElementType::Tet4); // N5-N8 blank
  EXPECT_EQ(type_of(deck("1", "1,1,1,2,3,4,4,4,4,4", "")), element::ElementType::Hex8);
  EXPECT_EQ(type_of(deck("1", "1,1,1,2,3,4,4,4,4,4", "*CONTROL_SOLID\n1\n")),
            element::ElementType::Tet4);
  EXPECT_THROW(type_of(deck("10", "1,1,1,3,2,4,4,4,4,4", "")), InputError); // inverted
  EXPECT_THROW(type_of(deck("10", "1,1,1,2,5,3,4,6,7,8", "")), InputError); // a hexahedron
  EXPECT_THROW(io::read_deck_string(deck("13", "1,1,1,2,3,4,4,4,4,4", ""), "t.k"), InputError);
}
