// Initial penetrations kept where they are (LS-DYNA IGNORE 1 and 2): a node that starts behind a
// segment is not moved; its contact surface is offset to its depth, so it meets force only
// when it goes deeper, and the offset follows it out until the surface is back where it
// belongs. Reference: with the surface offset by the initial depth d0, the penalty spring k
// against a node of mass m arriving at v0: no force at rest, the deepest point d0 + v0
// sqrt(m / k), an elastic rebound; and once the node has left, contact again on the segment
// itself.
#include "contact/node_to_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace crumple;
using namespace crumple::contact;

namespace {

/// Node 4 (mass 1) behind the 2 x 2 segment of nodes 0-3 (heavy, held) by d0 at t = 0.
struct Scene {
  std::vector<double> x = {-1, 1, 1, -1, 0.1}, y = {-1, -1, 1, 1, 0.2}, z = {0, 0, 0, 0, -0.5};
  std::vector<double> vx = std::vector<double>(5, 0.0), vy = std::vector<double>(5, 0.0),
                      vz = std::vector<double>(5, 0.0);
  std::vector<double> mass = {1e6, 1e6, 1e6, 1e6, 1.0};
  std::vector<double> fx = std::vector<double>(5), fy = std::vector<double>(5),
                      fz = std::vector<double>(5);
  NodeToSurface nts{{4}, {Segment{{0, 1, 2, 3}}}, {1e4}, 0.0, FrictionLaw{}, 0.0, 1e20, 0.5};
  NodeToSurface::State st = nts.initial_state();
  double t = 0;
  static constexpr double dt = 1e-4;
  /// One cycle; returns the contact force on the node.
  double cycle(ContactForm form) {
    z[4] += dt * vz[4];
    std::fill(fz.begin(), fz.end(), 0.0);
    t += dt;
    nts.apply(st, {x, y, z, vx, vy, vz, mass, fx, fy, fz}, t, dt, form);
    vz[4] += dt * fz[4] / mass[4];
    return fz[4];
  }
};

} // namespace

TEST(InitialPenetration, KeptDepthIsTheNodesSurface) {
  for (const auto form : {ContactForm::Velocity, ContactForm::Geometric}) {
    Scene s;
    // 0.5 behind, a quarter of the segment's size: by default left out of contact.
    const InitialPenetrations ip = s.nts.check_initial(
        s.st, {s.x, s.y, s.z}, [](std::int32_t) { return true; }, true);
    EXPECT_EQ(ip.count, 1u);
    EXPECT_EQ(ip.kept, 1u);
    EXPECT_EQ(ip.moved, 0u);
    EXPECT_DOUBLE_EQ(s.z[4], -0.5) << "not moved";
    // At rest: no force, it stays.
    for (int c = 0; c < 1000; ++c) ASSERT_EQ(s.cycle(form), 0.0);
    // Pushed deeper at 1: held by the spring from the kept depth, deepest 0.5 + sqrt(1 / k),
    // then sent back at 1.
    s.vz[4] = -1.0;
    double lowest = 0.0;
    while (s.vz[4] < 0.0 || NodeToSurface::active_count(s.st) > 0) {
      s.cycle(form);
      lowest = std::min(lowest, s.z[4]);
      ASSERT_LT(s.t, 1.0);
    }
    EXPECT_NEAR((-lowest - 0.5) / 0.01, 1.0, 0.01);
    EXPECT_NEAR(s.vz[4], 1.0, 0.01);
    // It rises out through the segment (no force on the way: the offset follows it) ...
    while (s.z[4] < 0.05) ASSERT_EQ(s.cycle(form), 0.0);
    // ... and, thrown back, meets the segment itself: the first force within a step of z = 0.
    s.vz[4] = -1.0;
    double first = 1.0;
    while (first > 0.5) {
      if (s.cycle(form) > 0.0) first = s.z[4];
      ASSERT_GT(s.z[4], -0.1) << "passed the segment";
    }
    EXPECT_LE(first, 0.0);
    EXPECT_GT(first, -1.5 * Scene::dt);
  }
}
