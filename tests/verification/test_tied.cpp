// Tied contact (*CONTACT_TIED_*): a non-matching mesh joined by a tie must carry load as one
// body. An elastic wave crosses a tied interface between a 3 x 3 and a 2 x 2 cross-section
// mesh without reflection (stress rho c v on both sides, 1-D wave theory); a tied pair of
// blocks pushed by a force keeps momentum equal to the impulse; a strip of shells tied edge to
// surface carries a tip moment as the continuous cantilever does (M L^2 / 2 E I).
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/state.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace crumple;
using crumple::InputError;

namespace {

/// A box of nx x ny x nz hex8 from (0, 0, z0) to (a, a, z1), node ids from n0, element ids from
/// e0; `top` and `bottom` collect the ids of the nodes at z1 and z0.
struct HexBox {
  int n0, e0, part, nx, nz;
  double a, z0, z1;
  int node(int i, int j, int k) const { return n0 + i + (nx + 1) * (j + (nx + 1) * k); }
  std::string nodes() const {
    std::string d = "*NODE\n";
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= nx; ++j)
        for (int i = 0; i <= nx; ++i)
          d += fmt::format("{},{:.12g},{:.12g},{:.12g}\n", node(i, j, k), a * i / nx, a * j / nx,
                           z0 + (z1 - z0) * k / nz);
    return d;
  }
  std::string elements() const {
    std::string d = "*ELEMENT_SOLID\n";
    int e = e0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < nx; ++j)
        for (int i = 0; i < nx; ++i)
          d += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", e++, part, node(i, j, k),
                           node(i + 1, j, k), node(i + 1, j + 1, k), node(i, j + 1, k),
                           node(i, j, k + 1), node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                           node(i, j + 1, k + 1));
    return d;
  }
  std::string face_set(int sid, int k) const {
    std::string d = fmt::format("*SET_NODE_LIST\n{}\n", sid);
    int c = 0;
    for (int j = 0; j <= nx; ++j)
      for (int i = 0; i <= nx; ++i) d += fmt::format("{}{}", node(i, j, k), ++c % 8 ? "," : "\n");
    return d + (c % 8 ? "\n" : "");
  }
};

const double kE = 2.1e11, kRho = 7850.0;

/// Lower box (part 1, 2 x 2 x 10) on z in [0, 0.1], upper box (part 2, 3 x 3 x 15) on
/// [0.1 + gap, 0.2 + gap]; nu = 0, so the bar carries plane waves at c = sqrt(E / rho).
std::string bar_deck(const std::string& tie, double endtim, const std::string& extra) {
  HexBox lo{1, 1, 1, 2, 10, 0.02, 0.0, 0.1}, hi{1001, 1001, 2, 3, 15, 0.02, 0.1, 0.2};
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", endtim);
  d += "*PART\nlower\n1,1,1\n*PART\nupper\n2,1,1\n*SECTION_SOLID\n1,1\n";
  d += fmt::format("*MAT_ELASTIC\n1,{},{},0.0\n", kRho, kE);
  d += lo.nodes() + hi.nodes() + lo.elements() + hi.elements();
  d += lo.face_set(1, 0) + hi.face_set(2, hi.nz) + hi.face_set(3, 0);
  d += tie + extra + "*END\n";
  return d;
}

std::string gap_bar_deck(const std::string& tie, double endtim, const std::string& extra,
                         double gap) {
  std::string d = bar_deck(tie, endtim, extra);
  if (gap == 0.0) return d;
  // Shift the upper box up by the gap: rewrite its node lines.
  HexBox hi{1001, 1001, 2, 3, 15, 0.02, 0.1, 0.2},
      hi_g{1001, 1001, 2, 3, 15, 0.02, 0.1 + gap, 0.2 + gap};
  d.replace(d.find(hi.nodes()), hi.nodes().size(), hi_g.nodes());
  return d;
}

/// Mean sigma_zz of the elements of block b whose centre z lies in [z_lo, z_hi].
double mean_szz(const solver::Solver& s, std::size_t b, double z_lo, double z_hi) {
  const auto& blk = s.setup().mesh.blocks[b];
  const auto& n = s.state().nodes;
  double sum = 0.0;
  int count = 0;
  for (std::size_t e = 0; e < blk.size(); ++e) {
    double zc = 0.0;
    for (const auto i : blk.nodes(e)) zc += n.z[i] / 8.0;
    if (zc < z_lo || zc > z_hi) continue;
    sum += s.state().blocks[b].stress.at(e, 2);
    ++count;
  }
  return count ? sum / count : 0.0;
}

/// The wave run: the upper end pushed down at V (ramped over 2 us), the lower end held in z.
/// With `penalty`, the front is taken 8 cm into the lower box and only the transmitted stress
/// is checked: the springs' compliance makes a transient reflection, which is physics.
void wave_across_tie(const std::string& tie, double gap, double tol, const char* name,
                     bool penalty = false) {
  const double c = std::sqrt(kE / kRho), V = 1.0, ramp = 2e-6;
  // The front (ramp mid-point) 6 cm into the lower box: its upper 2.5 cm are well behind it.
  const double endtim = (0.1 + (penalty ? 0.08 : 0.06) + gap) / c + 0.5 * ramp;
  const std::string bc = fmt::format("*BOUNDARY_SPC_SET\n1,0,0,0,1\n*DEFINE_CURVE\n1\n0,0\n"
                                     "{:.6g},{}\n1,{}\n*BOUNDARY_PRESCRIBED_MOTION_SET\n2,3,0,1,"
                                     "-1.0\n",
                                     ramp, V, V);
  solver::Solver s(io::read_deck_string(gap_bar_deck(tie, endtim, bc, gap), "tied_bar.k"), {});
  ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  const double sigma = -kRho * c * V;
  const double lower = mean_szz(s, 0, penalty ? 0.06 : 0.075, 0.1),
               upper = mean_szz(s, 1, 0.12 + gap, 0.16 + gap);
  EXPECT_NEAR(lower / sigma, 1.0, tol) << name;
  if (!penalty) {
    EXPECT_NEAR(upper / sigma, 1.0, tol) << name;
  }
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 0.01) << name;
  std::printf("%s: sigma_zz / (rho c v) lower %.4f, upper %.4f; energy ratio %.5f\n", name,
              lower / sigma, upper / sigma, s.state().energy.ratio());
}

} // namespace

TEST(TiedContact, WaveCrossesANonMatchingInterface) {
  // Constraint tie of the upper box's bottom nodes to the lower box's top faces (the 3 x 3
  // nodes on 2 x 2 segments); transmission without reflection gives rho c v on both sides.
  wave_across_tie("*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n", 0.0, 0.02, "tied nodes to surface");
}

TEST(TiedContact, SurfaceToSurfaceOfParts) {
  // The same from parts (SSTYP = MSTYP = 3): the slave part's other exterior nodes project
  // onto no master segment and stay free.
  const std::string tie = "*CONTACT_TIED_SURFACE_TO_SURFACE\n2,1,3,3\n";
  wave_across_tie(tie, 0.0, 0.02, "tied surface to surface (parts)");
  solver::Solver s(io::read_deck_string(bar_deck(tie, 1e-6, ""), "tied_parts.k"), {});
  ASSERT_EQ(s.setup().ties.size(), 1u);
  EXPECT_EQ(s.setup().ties[0].nodes.size(), 16u); // the upper box's bottom nodes
}

TEST(TiedContact, OffsetPenaltyTieAcrossAGap) {
  // _OFFSET: penalty springs across a gap of 0.5 mm (a twentieth of an element), kept. The
  // springs' compliance delays the transmitted wave by about rho c / (2 kappa), kappa the
  // interface stiffness per area: 7 us with the default stiffness (SLSFAC 0.1), 1.8 us with
  // SFM 4 (still below the springs' own stability limit at the slave masses).
  wave_across_tie("*CONTACT_TIED_NODES_TO_SURFACE_OFFSET\n3,1,4,3\n0\n1,4\n", 5e-4, 0.03,
                  "tied offset (penalty) across a gap", true);
}

TEST(TiedContact, ProjectedTieMovesNodesOntoTheSurface) {
  // Without _OFFSET, slave nodes within the tolerance are moved onto the surface at t = 0;
  // with _CONSTRAINED_OFFSET they stay where they are.
  for (const bool offset : {false, true}) {
    const std::string tie = offset ? "*CONTACT_TIED_NODES_TO_SURFACE_CONSTRAINED_OFFSET\n3,1,4,3\n"
                                   : "*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n";
    solver::Solver s(io::read_deck_string(gap_bar_deck(tie, 1e-6, "", 2e-4), "tied_gap.k"), {});
    const auto& t = s.setup().ties.at(0);
    EXPECT_EQ(t.nodes.size(), 16u);
    EXPECT_NEAR(t.largest_gap, 2e-4, 1e-12);
    const auto i = s.setup().mesh.find_node(1001 + 5); // an interior bottom node of the upper box
    EXPECT_NEAR(s.state().nodes.z[i], offset ? 0.1002 : 0.1, 1e-12);
    EXPECT_EQ(t.moved, offset ? 0u : 16u);
  }
  // A gap beyond the tolerance (5 % of the segment's diagonal, 0.707 mm here) ties nothing.
  solver::Solver s(
      io::read_deck_string(
          gap_bar_deck("*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n", 1e-6, "", 1e-3), "tied_far.k"),
      {});
  EXPECT_TRUE(s.setup().ties.at(0).nodes.empty());
  EXPECT_EQ(s.setup().ties.at(0).untied.size(), 16u);
  // A negative SST is the tolerance.
  solver::Solver s2(
      io::read_deck_string(
          gap_bar_deck("*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n\n0,0,-2e-3\n", 1e-6, "", 1e-3),
          "tied_sst.k"),
      {});
  EXPECT_EQ(s2.setup().ties.at(0).nodes.size(), 16u);
}

TEST(TiedContact, MomentumIsTheImpulse) {
  // A free tied bar pushed on its upper end by a ramped force (F_max / 16 on each of its 16
  // nodes) while the wave crosses the tie: the constraint ties carry the slaves' forces and
  // masses to the master nodes, so the momentum of all nodes is the impulse F_max t / 2 to
  // round-off, and the energy balance holds.
  const std::string load = "*DEFINE_CURVE\n1\n0,0\n4e-5,62.5\n*LOAD_NODE_SET\n2,3,1\n";
  solver::Solver s(io::read_deck_string(
                       bar_deck("*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n", 4e-5, load), "f.k"),
                   {});
  ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  const auto& n = s.state().nodes;
  double pz = 0.0;
  for (std::size_t i = 0; i < n.vz.size(); ++i) pz += n.mass[i] * n.vz[i];
  const double impulse = 0.5 * 1000.0 * s.state().time;
  EXPECT_NEAR(pz / impulse, 1.0, 1e-9);
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 0.01);
  std::printf("tied bar under a force: momentum / impulse %.12f, energy ratio %.5f\n", pz / impulse,
              s.state().energy.ratio());
}

TEST(TiedContact, ShellEdgeTieCarriesATipMoment) {
  // A clamped strip of two shell parts: x in [0, L/2] with 2 shells across, [L/2, L] with 3;
  // the second part's first column of nodes is tied by *CONTACT_TIED_SHELL_EDGE_TO_SURFACE to
  // the first part (translations and rotations). Tip moment M about y (consistent shares),
  // settled with 30 % critical damping: tip deflection -M L^2 / (2 E I) within 2 %, as for the
  // continuous strip. Tied translations alone would leave a hinge at L/2.
  const double L = 0.2, b = 0.02, h = 0.002, M = 0.14;
  const int n1 = 10, n2 = 10;
  const double EI = kE * b * h * h * h / 12.0;
  const double omega = 1.8751 * 1.8751 * std::sqrt(kE * h * h / (12 * kRho * std::pow(L, 4)));
  const double endtim = 12.0 / (0.3 * omega);
  auto id1 = [&](int i, int j) { return 1 + i + (n1 + 1) * j; };
  auto id2 = [&](int i, int j) { return 1001 + i + (n2 + 1) * j; };
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", endtim);
  d += "*PART\nroot\n1,1,1\n*PART\ntip\n2,1,1\n*SECTION_SHELL\n1,2,1.0,3\n";
  d += fmt::format("{0},{0},{0},{0}\n", h);
  d += fmt::format("*MAT_ELASTIC\n1,{},{},0.0\n*NODE\n", kRho, kE);
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= n1; ++i)
      d += fmt::format("{},{:.12g},{:.12g},0,{},{}\n", id1(i, j), 0.5 * L * i / n1, b * j / 2,
                       i == 0 ? 7 : 0, i == 0 ? 7 : 0);
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= n2; ++i)
      d += fmt::format("{},{:.12g},{:.12g},0\n", id2(i, j), 0.5 * L + 0.5 * L * i / n2, b * j / 3);
  d += "*ELEMENT_SHELL\n";
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < n1; ++i)
      d += fmt::format("{},1,{},{},{},{}\n", id1(i, j), id1(i, j), id1(i + 1, j), id1(i + 1, j + 1),
                       id1(i, j + 1));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < n2; ++i)
      d += fmt::format("{},2,{},{},{},{}\n", id2(i, j), id2(i, j), id2(i + 1, j), id2(i + 1, j + 1),
                       id2(i, j + 1));
  d += fmt::format("*SET_NODE_LIST\n5\n{},{},{},{}\n", id2(0, 0), id2(0, 1), id2(0, 2), id2(0, 3));
  d += "*CONTACT_TIED_SHELL_EDGE_TO_SURFACE\n5,1,4,3\n";
  d += fmt::format("*DAMPING_GLOBAL\n0,{:.10g}\n*DEFINE_CURVE\n1\n0,1\n1,1\n", 2.0 * 0.3 * omega);
  d += fmt::format("*LOAD_NODE_POINT\n{0},6,1,{1:.10g}\n{2},6,1,{3:.10g}\n{4},6,1,{3:.10g}\n"
                   "{5},6,1,{1:.10g}\n*END\n",
                   id2(n2, 0), M / 6, id2(n2, 1), M / 3, id2(n2, 2), id2(n2, 3));
  solver::Solver s(io::read_deck_string(d, "tied_strip.k"), {});
  ASSERT_EQ(s.setup().ties.at(0).nodes.size(), 4u);
  ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  const double w = s.state().nodes.z[s.setup().mesh.find_node(id2(n2, 0))];
  const double w_ref = -M * L * L / (2.0 * EI);
  EXPECT_NEAR(w / w_ref, 1.0, 0.02);
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 0.01);
  std::printf("shell edge tie, tip moment: w / w_beam %.4f, energy ratio %.5f\n", w / w_ref,
              s.state().energy.ratio());
}

TEST(TiedContact, RigidMasterMakesTheSlavesNodesOfTheBody) {
  // A constraint tie to a rigid part's surface: the slave nodes move with the body (LS-DYNA
  // refuses rigid bodies in constraint ties; this is the motion the tie means). Slave nodes on
  // a rigid body cannot be moved by a constraint tie: an error naming the node.
  std::string d = bar_deck("*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n", 1e-6, "");
  d.replace(d.find("lower\n1,1,1"), 11, "lower\n1,1,2");
  d.replace(d.find("*END"), 4, fmt::format("*MAT_RIGID\n2,{},{},0.0\n*END", kRho, kE));
  solver::Solver s(io::read_deck_string(d, "tied_rigid.k"), {});
  const auto& t = s.setup().ties.at(0);
  EXPECT_TRUE(t.nodes.empty());
  EXPECT_EQ(t.to_rigid, 16u);
  const auto& body = s.setup().rigid_bodies.at(0).nodes;
  EXPECT_TRUE(std::binary_search(body.begin(), body.end(), s.setup().mesh.find_node(1001)));

  std::string r = bar_deck("*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n", 1e-6, "");
  r.replace(r.find("upper\n2,1,1"), 11, "upper\n2,1,2");
  r.replace(r.find("*END"), 4, fmt::format("*MAT_RIGID\n2,{},{},0.0\n*END", kRho, kE));
  try {
    solver::Solver bad(io::read_deck_string(r, "tied_rigid_slave.k"), {});
    ADD_FAILURE() << "a rigid slave node was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node 1001 of the slave side is on a rigid body"),
              std::string::npos)
        << e.what();
  }
}

TEST(TiedContact, UnsupportedFormsAreRefused) {
  for (const char* card : {"*CONTACT_TIED_SHELL_EDGE_TO_SURFACE_BEAM_OFFSET\n3,1,4,3\n",
                           "*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n0,0,0,0,0,0,1e-6\n",
                           "*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n0,0,0,0,0,0,0,1e-3\n"}) {
    EXPECT_THROW(io::read_deck_string(bar_deck(card, 1e-6, ""), "tied_bad.k"), InputError) << card;
  }
}

TEST(TiedContact, ThreadCountDoesNotChangeTheBits) {
  // The ties are applied in one fixed order, after the canonical element assembly: 1 and 2
  // threads give the same state bit for bit (constraint and penalty ties).
  for (const char* tie : {"*CONTACT_TIED_NODES_TO_SURFACE\n3,1,4,3\n",
                          "*CONTACT_TIED_NODES_TO_SURFACE_OFFSET\n3,1,4,3\n"}) {
    const std::string bc = "*BOUNDARY_SPC_SET\n1,0,0,0,1\n*DEFINE_CURVE\n1\n0,0\n2e-6,1\n1,1\n"
                           "*BOUNDARY_PRESCRIBED_MOTION_SET\n2,3,0,1,-1.0\n";
    const model::Model m = io::read_deck_string(bar_deck(tie, 2e-5, bc), "threads.k");
    solver::RunOptions one, two;
    one.threads = 1;
    two.threads = 2;
    solver::Solver a(m, one), b(m, two);
    ASSERT_EQ(a.run([](const solver::Solver&, bool) {}), solver::Termination::Normal);
    ASSERT_EQ(b.run([](const solver::Solver&, bool) {}), solver::Termination::Normal);
    EXPECT_TRUE(a.state() == b.state()) << tie;
  }
}
