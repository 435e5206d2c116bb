// Normal viscous damping of a contact pair (VDC, % of critical): a node of mass m dropped onto a
// fixed segment of much heavier nodes is a mass on a linear spring and dashpot that only push.
// Reference: Schwager & Poeschel, "Coefficient of restitution and linear-dashpot model
// revisited", Granular Matter 9 (2007) 465-469: for damping ratio zeta < 1/sqrt(2),
// e = exp(-zeta / sqrt(1 - zeta^2) (pi - atan(2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2)))), and
// for zeta > 1/sqrt(2) the same with atan(2 zeta sqrt(1 - zeta^2) / (2 zeta^2 - 1)) alone.
// The damping coefficient is held at mu / dt (mu the reduced mass), so one step's damping
// impulse never reverses the pair's approach.
#include "contact/node_to_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

using namespace crumple;
using namespace crumple::contact;

namespace {

double restitution(double zeta) {
  const double s = std::sqrt(1.0 - zeta * zeta);
  const double phase = zeta < std::sqrt(0.5)
                           ? std::numbers::pi - std::atan(2 * zeta * s / (1 - 2 * zeta * zeta))
                           : std::atan(2 * zeta * s / (2 * zeta * zeta - 1));
  return std::exp(-zeta / s * phase);
}

struct Drop {
  double rebound = 0;     ///< speed after / before
  double least_force = 0; ///< smallest normal force while in contact
};

/// Node 4 (mass 1) falls at 1 onto the unit square of nodes 0-3 (mass 1e6 each, held fixed),
/// with the penalty stiffness k and damping fraction xi, step dt; until it leaves.
Drop drop(double k, double xi, double dt) {
  const double m = 1.0, v0 = 1.0;
  std::vector<double> x = {-1, 1, 1, -1, 0.1}, y = {-1, -1, 1, 1, 0.2}, z = {0, 0, 0, 0, 0.0053};
  std::vector<double> vx(5, 0.0), vy(5, 0.0), vz = {0, 0, 0, 0, -v0};
  std::vector<double> mass = {1e6, 1e6, 1e6, 1e6, m};
  std::vector<double> fx(5), fy(5), fz(5);
  NodeToSurface nts({4}, {Segment{{0, 1, 2, 3}}}, {k}, 0.0, FrictionLaw{}, 0.0, 1e20, 0.5);
  auto st = nts.initial_state();
  nts.set_normal_damping(xi);
  Drop d;
  d.least_force = 1e300;
  bool touched = false;
  for (int cycle = 0; cycle < 200000; ++cycle) {
    z[4] += dt * vz[4]; // x^{n+1} = x^n + dt v^{n+1/2}
    std::fill(fz.begin(), fz.end(), 0.0);
    const NodalView view{x, y, z, vx, vy, vz, mass, fx, fy, fz};
    nts.apply(st, view, dt * (cycle + 1), dt, ContactForm::Velocity);
    if (NodeToSurface::active_count(st) > 0) {
      touched = true;
      d.least_force = std::min(d.least_force, fz[4]);
    }
    vz[4] += dt * fz[4] / m; // v^{n+3/2}
    if (touched && NodeToSurface::active_count(st) == 0 && vz[4] > 0.0) break;
  }
  d.rebound = vz[4] / v0;
  return d;
}

} // namespace

TEST(NormalDamping, RestitutionOfTheLinearDashpotThatOnlyPushes) {
  // omega = sqrt(k / m) = 100 (the segment's nodes are 1e6 times heavier: reduced mass m), and
  // omega dt = 0.01: the contact lasts about 300 steps. Tolerance 1 % of e.
  const double k = 1e4, dt = 1e-4;
  for (const double xi : {0.05, 0.2, 0.5, 0.8}) {
    const Drop d = drop(k, xi, dt);
    EXPECT_NEAR(d.rebound / restitution(xi), 1.0, 0.01) << "VDC " << 100 * xi;
    EXPECT_GE(d.least_force, 0.0) << "the damped contact pulled";
    std::printf("drop, VDC %.0f: rebound %.4f, Schwager & Poeschel %.4f\n", 100 * xi, d.rebound,
                restitution(xi));
  }
  // Without damping the impact is elastic.
  EXPECT_NEAR(drop(k, 0.0, dt).rebound, 1.0, 0.01);
}

TEST(NormalDamping, LargeVdcIsHeldWhereTheExplicitStepStaysStable) {
  // The stiffness cap 0.5 m / dt^2 gives omega dt = 0.71: VDC 100 would be c dt / m = 1.4, far
  // past what the central difference step of a meshed node tolerates (see start()). Held at
  // 0.1 m / dt, every large VDC gives the same pair, which only takes energy out: the node
  // leaves slower than it came, and the pair never pulls.
  const double dt = 1e-3, k = 1e9; // capped to 0.5 m / dt^2
  const double elastic = drop(k, 0.0, dt).rebound;
  const double capped = drop(k, 1.0, dt).rebound;
  EXPECT_LT(capped, elastic);
  EXPECT_GT(capped, 0.0);
  for (const double xi : {2.0, 10.0}) {
    const Drop d = drop(k, xi, dt);
    EXPECT_DOUBLE_EQ(d.rebound, capped) << "VDC " << 100 * xi;
    EXPECT_GE(d.least_force, 0.0);
  }
  // The cap: c = 0.1 m / dt, so the damping ratio of this pair is 0.1 / (2 omega dt) = 0.071.
  EXPECT_NEAR(capped / restitution(0.1 / (2.0 * std::sqrt(0.5))), 1.0, 0.05);
  std::printf("drop at omega dt 0.71: rebound %.4f elastic, %.4f with VDC >= 100 (Schwager & "
              "Poeschel at zeta 0.071: %.4f)\n",
              elastic, capped, restitution(0.1 / (2.0 * std::sqrt(0.5))));
}
