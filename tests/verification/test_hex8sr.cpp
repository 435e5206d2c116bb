// The selectively reduced hexahedron (solid ELFORM 2) in bending: a cantilever of solids under
// a tip shear force, damped to rest, against Timoshenko beam theory. The fully integrated
// hexahedron locks in shear on coarse meshes (a known property of the element, the reason for
// LS-DYNA's ELFORM -1 and -2) and converges as the mesh is refined; its mean volumetric strain
// keeps it free of volumetric locking, shown in plane strain at nu = 0.49.
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/state.hpp"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

using namespace crumple;

namespace {

/// Tip deflection over the Timoshenko value P L^3 / (3 E' I) + P L / (5/6 G A) of a clamped
/// bar L 10 x h 1 x b 1 (nx x ny x 1 hexahedra of ELFORM `elform`), unit tip force along y
/// shared on the end face's nodes; plane strain (z held at every node, E' = E / (1 - nu^2))
/// or free (E' = E). `ratio`: the energy ratio at the end.
double cantilever(int elform, int nx, int ny, double nu, bool plane_strain, double& ratio) {
  const double L = 10.0, h = 1.0, b = 1.0, E = 2.1e5, rho = 7.8e-9, P = 1.0;
  const double I = b * h * h * h / 12.0, A = b * h;
  const double omega = 3.516 * std::sqrt(E * I / (rho * A * std::pow(L, 4)));
  const double endtim = 8.0 / (0.3 * omega);
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", endtim);
  d += fmt::format("*PART\nbar\n1,1,1\n*SECTION_SOLID\n1,{}\n*MAT_ELASTIC\n1,{},{},{}\n", elform,
                   rho, E, nu);
  d += fmt::format("*DAMPING_GLOBAL\n0,{:.10g}\n*DEFINE_CURVE\n1\n0,1\n1,1\n*NODE\n",
                   2.0 * 0.3 * omega);
  auto id = [&](int i, int j, int k) { return 1 + i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        d += fmt::format("{},{:.12g},{:.12g},{:.12g},{}\n", id(i, j, k), L * i / nx, h * j / ny,
                         b * k,
                         i == 0         ? 7
                         : plane_strain ? 3
                                        : 0);
  d += "*ELEMENT_SOLID\n";
  int e = 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      d += fmt::format("{},1,{},{},{},{},{},{},{},{}\n", e++, id(i, j, 0), id(i + 1, j, 0),
                       id(i + 1, j + 1, 0), id(i, j + 1, 0), id(i, j, 1), id(i + 1, j, 1),
                       id(i + 1, j + 1, 1), id(i, j + 1, 1));
  d += "*LOAD_NODE_POINT\n";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j <= ny; ++j)
      d += fmt::format("{},2,1,{:.12g}\n", id(nx, j, k),
                       P * 0.5 * (j == 0 || j == ny ? 0.5 : 1.0) / ny);
  solver::Solver s(io::read_deck_string(d + "*END\n", "cantilever.k"), {});
  EXPECT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  ratio = s.state().energy.ratio();
  const auto tip = s.setup().mesh.find_node(id(nx, ny / 2, 0));
  const double w = s.state().nodes.y[tip] - h * (ny / 2) / ny;
  const double Ep = plane_strain ? E / (1.0 - nu * nu) : E, G = E / (2.0 * (1.0 + nu));
  return w / (P * L * L * L / (3.0 * Ep * I) + P * L / (5.0 / 6.0 * G * A));
}

} // namespace

TEST(SolidSelectivelyReduced, CantileverConvergesWithoutVolumetricLocking) {
  double r1, r2, r3;
  const double coarse = cantilever(2, 10, 2, 0.3, false, r1);
  const double fine = cantilever(2, 20, 4, 0.3, false, r2);
  const double incompressible = cantilever(2, 10, 2, 0.49, true, r3);
  // Shear locking: stiff on the coarse mesh, the error at least halved by one refinement, and
  // within 10 % on 20 x 4.
  EXPECT_LT(coarse, 1.0);
  EXPECT_LT(1.0 - fine, 0.5 * (1.0 - coarse));
  EXPECT_NEAR(fine, 1.0, 0.10);
  // No volumetric locking: in plane strain at nu = 0.49 the coarse mesh is no stiffer than at
  // nu = 0.3 (a fully integrated hexahedron without the mean dilatation would lock here).
  EXPECT_GE(incompressible, coarse);
  for (double r : {r1, r2, r3}) EXPECT_NEAR(r, 1.0, 0.01);
  std::printf("ELFORM 2 cantilever, tip deflection / Timoshenko: 10 x 2 %.4f, 20 x 4 %.4f; plane "
              "strain nu 0.49, 10 x 2 %.4f; energy ratios %.5f %.5f %.5f\n",
              coarse, fine, incompressible, r1, r2, r3);
}
