// *MAT_MOONEY-RIVLIN_RUBBER (MAT_027): a cube stretched slowly to twice its length in uniaxial
// tension, against the Mooney-Rivlin closed form (the nominal stress of incompressible uniaxial
// tension 2 (l - l^-2) (A + B / l), Treloar, The Physics of Rubber Elasticity, 1975), and the
// constants fitted from a force-extension curve as LS-DYNA fits them.
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/state.hpp"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

using namespace crumple;

namespace {

/// The unit cube of `material`, its x = 1 face pulled at 100 mm/s (ramped in over the first
/// 5 %) to a stretch of 2 at t = 0.01025 s, symmetry planes x, y, z = 0, one element of `elform`.
std::string tension_deck(const std::string& material, int elform) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n0.01025,0\n*PART\ncube\n1,1,1\n";
  d += fmt::format("*SECTION_SOLID\n1,{}\n", elform) + material;
  d += "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,0,0,1\n6,1,0,1\n7,1,1,1\n8,0,1,1\n";
  d += "*ELEMENT_SOLID\n1,1,1,2,3,4,5,6,7,8\n";
  d += "*BOUNDARY_SPC_NODE\n1,0,1,1,1\n2,0,0,1,1\n3,0,0,0,1\n4,0,1,0,1\n5,0,1,1,0\n6,0,0,1,0\n"
       "8,0,1,0,0\n";
  d += "*DEFINE_CURVE\n1\n0,0\n0.0005,100\n1,100\n*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
  for (int n : {2, 3, 6, 7}) d += fmt::format("{},1,0,1,1.0\n", n);
  return d + "*END\n";
}

} // namespace

TEST(Rubber, MooneyRivlinUniaxialTension) {
  // A = 0.4, B = 0.1 MPa (G = 1 MPa), nu = 0.495; the stretch l = 2 (the ramp costs 0.025 mm,
  // made up by the end time; l is taken from the positions).
  const double A = 0.4, B = 0.1;
  const std::string mat = fmt::format("*MAT_MOONEY-RIVLIN_RUBBER\n1,1e-9,0.495,{},{}\n", A, B);
  for (int elform : {1, 2}) {
    solver::Solver s(io::read_deck_string(tension_deck(mat, elform), "rubber.k"), {});
    ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
        << s.error_message();
    const auto& n = s.state().nodes;
    const auto at = [&](int id) { return s.setup().mesh.find_node(id); };
    const double l = n.x[at(7)], mu = n.y[at(7)];
    const auto& bs = s.state().blocks.at(0);
    const int points = elform == 2 ? 8 : 1;
    double sxx = 0.0, syy = 0.0;
    for (int p = 0; p < points; ++p) {
      sxx += bs.stress.at(0, 6 * p) / points;
      syy += bs.stress.at(0, 6 * p + 1) / points;
    }
    const double nominal = sxx * mu * mu;
    const double closed = 2.0 * (l - 1.0 / (l * l)) * (A + B / l);
    EXPECT_NEAR(l, 2.0, 0.01);
    EXPECT_NEAR(nominal / closed, 1.0, 0.02) << "ELFORM " << elform;
    EXPECT_LT(std::abs(syy), 0.01 * sxx); // the lateral faces are free
    EXPECT_NEAR(l * mu * mu, 1.0, 0.02);  // nearly incompressible
    EXPECT_NEAR(s.state().energy.ratio(), 1.0, 0.01);
    std::printf("Mooney-Rivlin tension (ELFORM %d): stretch %.4f, nominal stress %.5f against "
                "2 (l - l^-2)(A + B/l) = %.5f (%.4f); J %.4f; energy ratio %.5f\n",
                elform, l, nominal, closed, nominal / closed, l * mu * mu,
                s.state().energy.ratio());
  }
}

TEST(Rubber, MooneyRivlinConstantsFittedFromACurve) {
  // A = B = 0 with LCID1: the force-extension curve of a specimen (gauge length 50, width 10,
  // thickness 2) made from A = 0.4, B = 0.1 by the same closed form gives back A and B.
  const double A = 0.4, B = 0.1, sgl = 50.0, sw = 10.0, st = 2.0;
  std::string curve = "*DEFINE_CURVE\n2\n";
  for (double l : {0.6, 0.8, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0})
    curve += fmt::format("{:.12g},{:.12g}\n", (l - 1.0) * sgl,
                         sw * st * 2.0 * (l - 1.0 / (l * l)) * (A + B / l));
  const std::string mat = fmt::format("*MAT_MOONEY-RIVLIN_RUBBER\n1,1e-9,0.495,0,0\n{},{},{},2\n{}",
                                      sgl, sw, st, curve);
  const model::Model m = io::read_deck_string(tension_deck(mat, 1), "fit.k");
  EXPECT_NEAR(m.materials.at(1).mr_a, A, 1e-12);
  EXPECT_NEAR(m.materials.at(1).mr_b, B, 1e-12);
  // Without the curve's specimen the constants cannot be fitted: an input error naming A.
  EXPECT_THROW(io::read_deck_string(
                   tension_deck("*MAT_MOONEY-RIVLIN_RUBBER\n1,1e-9,0.495,0,0\n", 1), "bad.k"),
               InputError);
}

TEST(Rubber, MooneyRivlinShellInUniaxialTension) {
  // The same stretch of one Belytschko-Tsay shell (its edge x = 1 pulled, y free): plane stress
  // at each point through the thickness, the law's thickness strain found by the plane-stress
  // iteration; nominal stress sigma_xx (b_yy b_zz)^(1/2) against the closed form.
  const double A = 0.4, B = 0.1;
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n0.01025,0\n*PART\nsheet\n1,1,1\n";
  d += "*SECTION_SHELL\n1,2,1.0,3\n0.1,0.1,0.1,0.1\n";
  d += fmt::format("*MAT_MOONEY-RIVLIN_RUBBER\n1,1e-9,0.495,{},{}\n", A, B);
  d += "*NODE\n1,0,0,0,7,7\n2,1,0,0,0,7\n3,1,1,0,0,7\n4,0,1,0,1,7\n";
  d += "*ELEMENT_SHELL\n1,1,1,2,3,4\n*BOUNDARY_SPC_NODE\n2,0,0,1,1\n3,0,0,0,1\n";
  d += "*DEFINE_CURVE\n1\n0,0\n0.0005,100\n1,100\n*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
  d += "2,1,0,1,1.0\n3,1,0,1,1.0\n*END\n";
  solver::Solver s(io::read_deck_string(d, "rubber_shell.k"), {});
  ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  const double l = s.state().nodes.x[s.setup().mesh.find_node(3)];
  const auto& bs = s.state().blocks.at(0);
  const int nsv = 6;
  for (int p = 0; p < 3; ++p) {
    const double sxx = bs.stress.at(0, 6 * p), syy = bs.stress.at(0, 6 * p + 1);
    const double byy = bs.material.at(0, p * nsv + 1), bzz = bs.material.at(0, p * nsv + 2);
    const double nominal = sxx * std::sqrt(byy * bzz);
    const double closed = 2.0 * (l - 1.0 / (l * l)) * (A + B / l);
    EXPECT_NEAR(nominal / closed, 1.0, 0.02) << "point " << p;
    EXPECT_LT(std::abs(syy), 0.01 * sxx);
    EXPECT_NEAR(bs.stress.at(0, 6 * p + 2), 0.0, 1e-9 * sxx);
    if (p == 1)
      std::printf("Mooney-Rivlin shell tension: stretch %.4f, nominal %.5f against %.5f "
                  "(%.4f)\n",
                  l, nominal, closed, nominal / closed);
  }
  EXPECT_NEAR(l, 2.0, 0.01);
}
