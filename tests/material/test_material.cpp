// Rate-form material laws: elastic increment, radial return (Simo & Hughes, Computational
// Inelasticity, box 3.1), Hughes-Winget rotation.
#include "material/material.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace crumple;
using namespace crumple::material;

namespace {

J2Plasticity steel(double beta) {
  J2Plasticity j;
  j.elastic = Elastic::make(7.85e-9, 210e3, 0.3); // mm, t, s, MPa
  j.sigy = 250.0;
  const double etan = 2100.0;
  j.hardening = j.elastic.young * etan / (j.elastic.young - etan);
  j.beta = beta;
  return j;
}

/// Drives a strain path: `n` equal steps of rate d1 for total time t1, then of d2 for t2.
Sym6 drive(const J2Plasticity& m, const Sym6& d1, const Sym6& d2, int n, Sym6& back, History& h) {
  Sym6 s{};
  for (int k = 0; k < n; ++k) m.update(d1, 1.0 / n, s, back, h);
  for (int k = 0; k < n; ++k) m.update(d2, 1.0 / n, s, back, h);
  return s;
}

} // namespace

TEST(Elastic, UniaxialStrainIncrement) {
  const auto m = Elastic::make(1.0, 200.0, 0.25);
  Sym6 s{}, back{};
  History h;
  m.update({1e-3, 0, 0, 0, 0, 0}, 1.0, s, back, h);
  EXPECT_NEAR(s[0], (m.lambda + 2 * m.shear) * 1e-3, 1e-15);
  EXPECT_NEAR(s[1], m.lambda * 1e-3, 1e-15);
  EXPECT_NEAR(m.wave_speed(), std::sqrt((m.bulk + 4 * m.shear / 3) / m.rho), 1e-12);
}

TEST(J2Plasticity, RadialReturnLandsOnYieldSurface) {
  for (double beta : {0.0, 0.5, 1.0}) {
    const auto m = steel(beta);
    Sym6 s{}, back{};
    History h;
    // Uniaxial strain to 1 %, in one large step.
    m.update({1e-2, 0, 0, 0, 0, 0}, 1.0, s, back, h);
    ASSERT_GT(h.eps_p, 0.0);
    const Sym6 dev = deviator(s);
    Sym6 xi;
    for (int k = 0; k < 6; ++k) xi[k] = dev[k] - back[k];
    const double q = std::sqrt(1.5 * ddot(xi, xi));
    const double sy = m.sigy + beta * m.hardening * h.eps_p;
    EXPECT_NEAR(q, sy, 1e-9 * sy) << "beta " << beta;
    // Back stress grows by (1 - beta) E_p eps_p along the flow direction.
    const double alpha = std::sqrt(1.5 * ddot(back, back));
    EXPECT_NEAR(alpha, (1.0 - beta) * m.hardening * h.eps_p, 1e-9 * sy) << "beta " << beta;
  }
}

TEST(J2Plasticity, ProportionalLoadingIsStepIndependent) {
  // Radial return is exact for proportional loading: 1 step and 1000 steps agree.
  const auto m = steel(1.0);
  const Sym6 d = {1e-2, -3e-3, -3e-3, 2e-3, 0, 0};
  Sym6 b1{}, b2{};
  History h1, h2;
  Sym6 s1{}, s2{};
  m.update(d, 1.0, s1, b1, h1);
  for (int k = 0; k < 1000; ++k) m.update(d, 1e-3, s2, b2, h2);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(s1[k], s2[k], 1e-9 * 250.0);
  EXPECT_NEAR(h1.eps_p, h2.eps_p, 1e-12);
}

TEST(J2Plasticity, ConsistentUnderStepRefinement) {
  // Non-proportional path (tension, then shear): the error against a fine reference falls
  // with the step size (backward-Euler return: first order or better).
  const auto m = steel(0.5);
  const Sym6 d1 = {1e-2, -5e-3, -5e-3, 0, 0, 0}, d2 = {0, 0, 0, 1e-2, 0, 0};
  Sym6 br{};
  History hr;
  const Sym6 ref = drive(m, d1, d2, 20000, br, hr);
  double prev = 1e300;
  for (int n : {10, 20, 40, 80}) {
    Sym6 b{};
    History h;
    const Sym6 s = drive(m, d1, d2, n, b, h);
    double err = 0;
    for (int k = 0; k < 6; ++k) err = std::max(err, std::abs(s[k] - ref[k]));
    EXPECT_LT(err, prev) << n << " steps";
    if (prev < 1e300) EXPECT_LT(err, 0.7 * prev) << n << " steps";
    prev = err;
  }
  EXPECT_LT(prev, 1e-2 * 250.0);
}

TEST(J2Plasticity, PiecewiseLinearCurve) {
  J2Plasticity m;
  m.elastic = Elastic::make(8.93e-9, 117e3, 0.35);
  m.curve_eps = {0.0, 0.1, 0.5};
  m.curve_sig = {400.0, 420.0, 440.0};
  Sym6 s{}, back{};
  History h;
  for (int k = 0; k < 50; ++k) m.update({4e-3, -2e-3, -2e-3, 0, 0, 0}, 1.0, s, back, h);
  double slope;
  const double sy = m.yield_stress(h.eps_p, slope);
  EXPECT_GT(h.eps_p, 0.1); // on the second segment
  EXPECT_NEAR(von_mises(s), sy, 1e-9 * sy);
  EXPECT_NEAR(slope, 50.0, 1e-12);
}

TEST(HughesWinget, RotationOfStress) {
  // A spin W with w_xy = omega: over n steps of dt the Cayley rotations compose to a rotation by
  // n * 2 atan(omega dt / 2) about z. A uniaxial x stress turns into the rotated tensor.
  const double angle_step = M_PI / 2 / 50;
  const double w = 2.0 * std::tan(angle_step / 2.0); // dt = 1
  Sym6 s = {100.0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 50; ++k) rotate_hughes_winget({w, 0, 0}, 1.0, s);
  EXPECT_NEAR(s[0], 0.0, 1e-10);
  EXPECT_NEAR(s[1], 100.0, 1e-10);
  EXPECT_NEAR(s[3], 0.0, 1e-10);
  EXPECT_NEAR(trace(s), 100.0, 1e-10);
}

TEST(J2Plasticity, CowperSymondsScalesYieldStress) {
  // Perfect plasticity with C = 40.4 /s, P = 5 (mild steel): at an effective strain rate r the
  // flow stress is SIGY (1 + (r/C)^(1/P)).
  J2Plasticity m = steel(1.0);
  m.hardening = 0.0;
  m.cs_c = 40.4;
  m.cs_p = 5.0;
  const double rate = 100.0; // d = rate * (1, -1/2, -1/2): effective rate sqrt(2/3 d':d') = rate
  const Sym6 d = {rate, -0.5 * rate, -0.5 * rate, 0, 0, 0};
  Sym6 s{}, back{};
  History h;
  for (int k = 0; k < 100; ++k) m.update(d, 1e-4, s, back, h); // 10 % strain
  const double factor = 1.0 + std::pow(rate / 40.4, 1.0 / 5.0);
  EXPECT_NEAR(von_mises(s), 250.0 * factor, 1e-9 * 250.0 * factor);
}

namespace {

constexpr int kStateSize = 16; ///< state variables a point may hold here

/// One batch lane driven under plane stress (sigma_zz = 0) for `steps` steps of rate d; returns
/// the stress and (through dzz) the last thickness strain rate.
Sym6 plane_stress_path(const Law& law, const Sym6& d, double dt, int steps, double& dzz) {
  double dd[6][kLanes] = {}, sn[6][kLanes] = {}, s[6][kLanes] = {};
  double state_n[kStateSize * kLanes] = {}, state[kStateSize * kLanes] = {};
  double guess[kLanes] = {};
  for (int c = 0; c < 6; ++c) dd[c][0] = d[c];
  for (int k = 0; k < steps; ++k) {
    PointBatch b;
    b.count = 1;
    b.dt = dt;
    b.d = dd;
    b.stress_n = sn;
    b.stress = s;
    b.state_n = state_n;
    b.state = state;
    std::visit([&](const auto& m) { plane_stress_update(m, elastic_constants(law), b, guess); },
               law);
    for (int c = 0; c < 6; ++c) sn[c][0] = s[c][0];
    for (int q = 0; q < kStateSize * kLanes; ++q) state_n[q] = state[q];
  }
  dzz = guess[0];
  return {s[0][0], s[1][0], s[2][0], s[3][0], s[4][0], s[5][0]};
}

} // namespace

TEST(PlaneStress, ElasticAdapterGivesThePlaneStressModulus) {
  // sigma_zz = 0 with an in-plane rate (D_xx, D_yy): sigma_xx = E/(1 - nu^2) dt (D_xx + nu D_yy),
  // and the thickness rate D_zz = -nu/(1 - nu) (D_xx + D_yy) (Hooke's law in plane stress).
  const Elastic el = Elastic::make(7.85e-9, 210e3, 0.3);
  const Sym6 d = {1e-3, -2e-4, 0, 3e-4, 0, 0};
  double dzz = 0;
  const Sym6 s = plane_stress_path(el, d, 1.0, 1, dzz);
  const double e = el.young / (1 - el.poisson * el.poisson);
  EXPECT_NEAR(s[0], e * (d[0] + el.poisson * d[1]), 1e-9 * std::abs(s[0]));
  EXPECT_NEAR(s[1], e * (d[1] + el.poisson * d[0]), 1e-9 * std::abs(s[0]));
  EXPECT_EQ(s[2], 0.0);
  EXPECT_NEAR(s[3], 2 * el.shear * d[3], 1e-9 * std::abs(s[0]));
  EXPECT_NEAR(dzz, -el.poisson / (1 - el.poisson) * (d[0] + d[1]), 1e-12);
}

TEST(PlaneStress, J2AdapterReachesTheYieldSurfaceInUniaxialTension) {
  // A perfectly plastic J2 sheet (plane stress) stretched with the in-plane rates of uniaxial
  // plastic flow, D_yy = -D_xx / 2, to 1 % strain, far past yield: sigma_zz stays 0, the state
  // lies on the yield surface (von Mises stress SIGY), and the thickness rate is that of
  // incompressible plastic flow (Simo & Hughes, Computational Inelasticity, section 3.4).
  J2Plasticity j;
  j.elastic = Elastic::make(7.85e-9, 210e3, 0.3);
  j.sigy = 250.0;
  const Sym6 d = {1e-3, -5e-4, 0, 0, 0, 0};
  double dzz = 0;
  const Sym6 s = plane_stress_path(j, d, 0.1, 100, dzz); // 1 % strain, far past yield
  EXPECT_NEAR(s[2], 0.0, 1e-9 * j.sigy);
  EXPECT_NEAR(von_mises(s), j.sigy, 1e-6 * j.sigy);
  // Incompressible plastic flow: the thickness rate tends to -(D_xx + D_yy).
  EXPECT_NEAR(dzz, -(d[0] + d[1]), 0.05 * std::abs(d[0] + d[1]));
}

TEST(PointBatch, BatchEqualsPointUpdateLaneByLaneAndLeavesPaddingAlone) {
  // The batched update of 5 live lanes (3 padded) with different rates and histories gives each
  // lane exactly the per-point result, and writes nothing in the padded lanes.
  const J2Plasticity j = steel(0.5); // mixed hardening: back stress as a declared tensor
  ASSERT_EQ(j.state_variables().size(), 7u);
  EXPECT_TRUE(j.state_variables()[1].tensor);
  double d[6][kLanes] = {}, sn[6][kLanes] = {}, s[6][kLanes] = {};
  double state_n[7 * kLanes] = {}, state[7 * kLanes];
  for (double& v : state) v = -99.0;
  for (auto& row : s)
    for (double& v : row) v = -99.0;
  for (int l = 0; l < 5; ++l) {
    for (int c = 0; c < 6; ++c) {
      d[c][l] = 1e-3 * (1 + l) * (c == 0 ? 1.0 : c < 3 ? -0.4 : 0.1 * c);
      sn[c][l] = 20.0 * l * (c == 1 ? 1.0 : 0.0);
    }
    state_n[l] = 1e-3 * l;
  }
  PointBatch b;
  b.count = 5;
  b.dt = 1.0;
  b.d = d;
  b.stress_n = sn;
  b.stress = s;
  b.state_n = state_n;
  b.state = state;
  j.update(b);
  for (int l = 0; l < kLanes; ++l) {
    if (l >= 5) {
      EXPECT_EQ(s[0][l], -99.0) << "padded lane " << l;
      EXPECT_EQ(state[l], -99.0) << "padded lane " << l;
      continue;
    }
    Sym6 dl, sl, back{};
    for (int c = 0; c < 6; ++c) {
      dl[c] = d[c][l];
      sl[c] = sn[c][l];
    }
    History h{state_n[l]};
    j.update(dl, 1.0, sl, back, h);
    for (int c = 0; c < 6; ++c) {
      EXPECT_EQ(s[c][l], sl[c]) << "lane " << l;
      EXPECT_EQ(state[(1 + c) * kLanes + l], back[c]) << "lane " << l;
    }
    EXPECT_EQ(state[l], h.eps_p) << "lane " << l;
    EXPECT_GT(h.eps_p, state_n[l]) << "lane " << l << " yields";
  }
}
