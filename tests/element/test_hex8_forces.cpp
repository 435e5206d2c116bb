// The hex8 internal-force kernel: patch test on a distorted mesh, objectivity under a large rigid
// rotation (Hughes & Winget, IJNME 15, 1980), and energy of the hourglass forms.
#include "element/hex8_forces.hpp"

#include "element/hex8.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace crumple;
using namespace crumple::element;

namespace {

/// Nodal fields of the patch, structure of arrays.
struct Nodes {
  std::vector<double> x, y, z, vx, vy, vz, fix, fiy, fiz;
  void resize(std::size_t n) {
    for (auto* f : {&x, &y, &z, &vx, &vy, &vz, &fix, &fiy, &fiz}) f->assign(n, 0.0);
  }
};

/// A 2x2x2 block of unit cubes with its interior node and faces perturbed.
struct Patch {
  std::vector<std::int32_t> conn;
  material::Law law;
  SolidControls controls;
  ElementState state;
  Nodes nodes;
  std::size_t count = 8;

  explicit Patch(double distortion, int ihq = 2) {
    const int n = 3;
    nodes.resize(n * n * n);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-distortion, distortion);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const int id = i + n * (j + n * k);
          const bool interior_x = i == 1, interior_y = j == 1, interior_z = k == 1;
          nodes.x[id] = i + (interior_x ? u(gen) : 0.0);
          nodes.y[id] = j + (interior_y ? u(gen) : 0.0);
          nodes.z[id] = k + (interior_z ? u(gen) : 0.0);
        }
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          auto id = [&](int a, int b, int c) { return (i + a) + n * ((j + b) + n * (k + c)); };
          const std::int32_t c[8] = {id(0, 0, 0), id(1, 0, 0), id(1, 1, 0), id(0, 1, 0),
                                     id(0, 0, 1), id(1, 0, 1), id(1, 1, 1), id(0, 1, 1)};
          conn.insert(conn.end(), c, c + 8);
        }
    law = material::Elastic::make(7.8e-9, 2.1e5, 0.3);
    controls.hourglass.ihq = ihq;
    controls.hourglass.qh = 0.1;
    reset_state();
  }
  void reset_state() { state = make_element_state(ElementType::Hex8, law, controls, count); }
  Sym6 stress(std::size_t e) const {
    Sym6 s;
    for (int k = 0; k < 6; ++k) s[k] = state.stress.at(e, k);
    return s;
  }
  void set_stress(std::size_t e, const Sym6& s) {
    for (int k = 0; k < 6; ++k) state.stress.at(e, k) = s[k];
  }
  /// The kernel's corner forces summed per node.
  ElementReduction evaluate(double dt) {
    std::vector<double> corner(24 * count);
    const NodalFields f{nodes.x.data(),  nodes.y.data(),  nodes.z.data(),
                        nodes.vx.data(), nodes.vy.data(), nodes.vz.data()};
    const auto r = hex8_forces(law, controls, std::span(conn).first(8 * count), count, f, dt, 0,
                               batch_count(count), state, corner.data());
    std::fill(nodes.fix.begin(), nodes.fix.end(), 0.0);
    std::fill(nodes.fiy.begin(), nodes.fiy.end(), 0.0);
    std::fill(nodes.fiz.begin(), nodes.fiz.end(), 0.0);
    for (std::size_t k = 0; k < 8 * count; ++k) {
      nodes.fix[conn[k]] += corner[3 * k];
      nodes.fiy[conn[k]] += corner[3 * k + 1];
      nodes.fiz[conn[k]] += corner[3 * k + 2];
    }
    return r;
  }
};

} // namespace

TEST(SolidForces, PatchTestLinearVelocityOnDistortedMesh) {
  // A linear velocity field gives the same constant strain rate in every element, exactly, and
  // no hourglass force (Flanagan & Belytschko 1981: gamma is orthogonal to linear fields).
  for (int ihq : {2, 3, 4, 5}) {
    Patch p(0.3, ihq);
    const double grad[3][3] = {{1e-3, 2e-4, 0.0}, {0.0, -5e-4, 3e-4}, {1e-4, 0.0, 2e-4}};
    const double dt = 1e-3;
    for (std::size_t i = 0; i < p.nodes.x.size(); ++i) {
      // v^{n+1/2} defined on the mid-step geometry; the kernel sees x^{n+1}.
      const double xm[3] = {p.nodes.x[i], p.nodes.y[i], p.nodes.z[i]};
      double v[3];
      for (int a = 0; a < 3; ++a)
        v[a] = grad[a][0] * xm[0] + grad[a][1] * xm[1] + grad[a][2] * xm[2];
      p.nodes.vx[i] = v[0];
      p.nodes.vy[i] = v[1];
      p.nodes.vz[i] = v[2];
      p.nodes.x[i] += 0.5 * dt * v[0];
      p.nodes.y[i] += 0.5 * dt * v[1];
      p.nodes.z[i] += 0.5 * dt * v[2];
    }
    const auto r = p.evaluate(dt);
    EXPECT_EQ(r.bad_element, -1);
    EXPECT_NEAR(r.d_hourglass, 0.0, 1e-18) << "IHQ " << ihq;
    for (std::size_t e = 1; e < 8; ++e)
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(p.stress(e)[k], p.stress(0)[k], 1e-9 * std::abs(p.stress(0)[0]))
            << "IHQ " << ihq << " element " << e;
    // sigma = dt C:D: sigma_xx = dt (lambda trD + 2G D_xx)
    const auto& m = std::get<material::Elastic>(p.law);
    const double trd = 1e-3 - 5e-4 + 2e-4;
    EXPECT_NEAR(p.stress(0)[0], dt * (m.lambda * trd + 2 * m.shear * 1e-3), 1e-9);
    EXPECT_NEAR(p.stress(0)[3], dt * 2 * m.shear * 1e-4, 1e-9);
    // Hourglass forces vanish: the forces are those of the constant stress alone, and at the
    // interior node (shared by all 8 elements) the internal force sums to zero.
    const double f[3] = {p.nodes.fix[13], p.nodes.fiy[13], p.nodes.fiz[13]};
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(f[i], 0.0, 1e-9) << "IHQ " << ihq;
  }
}

TEST(SolidForces, RigidRotationRotatesPrestress) {
  // 90 degrees about z in 200 increments of rigid motion. A prestressed element ends with its
  // stress rotated, not changed; an unstressed one stays stress-free.
  for (double prestress : {100.0, 0.0}) {
    Patch p(0.0, 2);
    for (std::size_t e = 0; e < p.count; ++e)
      p.set_stress(e, {prestress, 0.5 * prestress, 0.0, 0.3 * prestress, 0, 0});
    const int steps = 200;
    const double dt = 1e-4;
    const double dphi = M_PI / 2 / steps;
    for (int k = 0; k < steps; ++k) {
      for (std::size_t i = 0; i < p.nodes.x.size(); ++i) {
        const double x = p.nodes.x[i], y = p.nodes.y[i];
        const double xn = std::cos(dphi) * x - std::sin(dphi) * y;
        const double yn = std::sin(dphi) * x + std::cos(dphi) * y;
        p.nodes.vx[i] = (xn - x) / dt;
        p.nodes.vy[i] = (yn - y) / dt;
        p.nodes.vz[i] = 0.0;
        p.nodes.x[i] = xn;
        p.nodes.y[i] = yn;
      }
      p.evaluate(dt);
    }
    // R(90) [sxx sxy; sxy syy] R^T = [syy -sxy; -sxy sxx]
    for (std::size_t e = 0; e < p.count; ++e) {
      const Sym6 s = p.stress(e);
      EXPECT_NEAR(s[0], 0.5 * prestress, 1e-9 * 100);
      EXPECT_NEAR(s[1], prestress, 1e-9 * 100);
      EXPECT_NEAR(s[2], 0.0, 1e-9 * 100);
      EXPECT_NEAR(s[3], -0.3 * prestress, 1e-9 * 100);
      EXPECT_NEAR(s[4], 0.0, 1e-9 * 100);
      EXPECT_NEAR(s[5], 0.0, 1e-9 * 100);
    }
  }
}

TEST(SolidForces, HourglassModeIsResistedAndDissipatesEnergy) {
  // A pure hourglass velocity (Gamma_1 pattern in x) on an undistorted cube: the viscous form
  // resists it with positive work, a_h qdot^2 dt with qdot = 8 v0.
  Patch p(0.0, 2);
  p.count = 1;
  p.reset_state();
  const double v0 = 1.0;
  for (int a = 0; a < 8; ++a) p.nodes.vx[p.conn[a]] = v0 * crumple::element::hex8_gamma[0][a];
  const double dt = 1e-6;
  const auto r = p.evaluate(dt);
  const auto& m = std::get<material::Elastic>(p.law);
  const double ah = 0.25 * p.controls.hourglass.qh * m.rho * m.wave_speed(); // V = 1
  EXPECT_NEAR(r.d_hourglass, ah * 64.0 * v0 * v0 * dt, 1e-4 * ah * 64.0 * dt);
  // The force opposes the mode: f_xI = -a_h 8 v0 Gamma_1I.
  for (int a = 0; a < 8; ++a)
    EXPECT_NEAR(p.nodes.fix[p.conn[a]], -ah * 8.0 * v0 * crumple::element::hex8_gamma[0][a],
                1e-4 * ah * 8);
}
