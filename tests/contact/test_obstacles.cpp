// Rigid obstacle geometry: signed distance S(x) (positive on the allowed side) and the normal
// grad S for each shape, and a wall moved by a curve.
#include "contact/rigid_wall.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace crumple;
using namespace crumple::contact;

namespace {
void expect_vec(const Vec3& a, const Vec3& b) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12);
}
} // namespace

TEST(Obstacle, PlaneAndFinitePlane) {
  Obstacle o;
  o.point = {0, 0, 1};
  o.normal = {0, 0, 1};
  Vec3 n;
  EXPECT_NEAR(o.distance({3, 4, 2.5}, n), 1.5, 1e-12);
  expect_vec(n, {0, 0, 1});
  EXPECT_NEAR(o.distance({3, 4, 0.5}, n), -0.5, 1e-12);
  o.finite = true;
  o.edge_l = {1, 0, 0};
  o.edge_m = {0, 1, 0};
  o.lenl = 2;
  o.lenm = 3;
  EXPECT_TRUE(o.covers({1, 2, 0}));
  EXPECT_FALSE(o.covers({2.5, 2, 0}));
}

TEST(Obstacle, Sphere) {
  Obstacle o;
  o.shape = Obstacle::Shape::Sphere;
  o.point = {1, 1, 1};
  o.radius = 2;
  Vec3 n;
  EXPECT_NEAR(o.distance({1, 1, 4}, n), 1.0, 1e-12);
  expect_vec(n, {0, 0, 1});
  EXPECT_NEAR(o.distance({1, 0, 1}, n), -1.0, 1e-12);
  expect_vec(n, {0, -1, 0});
}

TEST(Obstacle, FiniteCylinder) {
  Obstacle o;
  o.shape = Obstacle::Shape::Cylinder;
  o.point = {0, 0, 0};
  o.normal = {0, 0, 1};
  o.edge_l = {1, 0, 0};
  o.radius = 1;
  o.length = 4;
  Vec3 n;
  EXPECT_NEAR(o.distance({3, 0, 2}, n), 2.0, 1e-12); // beside the mantle
  expect_vec(n, {1, 0, 0});
  EXPECT_NEAR(o.distance({0, 0.5, 6}, n), 2.0, 1e-12); // above the top cap
  expect_vec(n, {0, 0, 1});
  EXPECT_NEAR(o.distance({2, 0, 5}, n), std::sqrt(2.0), 1e-12); // off the rim
  EXPECT_NEAR(o.distance({0, 0.2, 2}, n), -0.8, 1e-12);         // inside, nearest the mantle
  o.length = 0;                                                 // infinite
  EXPECT_NEAR(o.distance({0, 3, 100}, n), 2.0, 1e-12);
}

TEST(Obstacle, Prism) {
  // Box l in [0, 2], m in [0, 2], depth 1 below the top face (normal +z).
  Obstacle o;
  o.shape = Obstacle::Shape::Prism;
  o.point = {0, 0, 0};
  o.normal = {0, 0, 1};
  o.edge_l = {1, 0, 0};
  o.edge_m = {0, 1, 0};
  o.lenl = o.lenm = 2;
  o.lenp = 1;
  Vec3 n;
  EXPECT_NEAR(o.distance({1, 1, 0.5}, n), 0.5, 1e-12);
  expect_vec(n, {0, 0, 1});
  EXPECT_NEAR(o.distance({1, 1, -0.1}, n), -0.1, 1e-12);
  EXPECT_NEAR(o.distance({3, 1, -0.5}, n), 1.0, 1e-12);
  expect_vec(n, {1, 0, 0});
  EXPECT_NEAR(o.distance({3, 3, 1}, n), std::sqrt(3.0), 1e-12);
}

TEST(Obstacle, WallMovedByVelocityAndDisplacementCurves) {
  Obstacle o;
  ObstacleMotion vel;
  vel.kind = ObstacleMotion::Kind::Velocity;
  vel.direction = {0, 0, -1};
  vel.curve = {{0.0, 1.0}, {2.0, 2.0}}; // v(t) = 2
  RigidWallContact w(o, {}, {}, vel);
  auto ws = w.initial_state();
  for (int k = 1; k <= 10; ++k) w.advance(ws, 0.1 * k, 0.1);
  EXPECT_NEAR(ws.u[2], -2.0, 1e-12);
  expect_vec(ws.v, {0, 0, -2});
  ObstacleMotion disp;
  disp.kind = ObstacleMotion::Kind::Displacement;
  disp.direction = {1, 0, 0};
  disp.curve = {{0.0, 1.0}, {0.0, 3.0}}; // u(t) = 3 t
  RigidWallContact d(o, {}, {}, disp);
  auto ds = d.initial_state();
  d.advance(ds, 0.5, 0.5);
  EXPECT_NEAR(ds.u[0], 1.5, 1e-12);
  EXPECT_NEAR(ds.v[0], 3.0, 1e-12);
}
