// Rigid bodies of given mass and inertia (*PART_INERTIA, *CONSTRAINED_NODAL_RIGID_BODY_INERTIA):
// - free flight with the given velocity (an asymmetric top, omega dt 1e-3): momentum TM v
//   exact, angular momentum I omega about the given centre to round-off, the nodes moving with
//   v + omega x (x - c), the kinetic energy the body's 1/2 TM v.v + 1/2 omega.I omega (not its
//   nodes') within 1e-3 after 2000 steps, as the energy ratio;
// - gravity on the given mass at the given centre: v = -g t and no rotation, although the
//   centre is off the nodes' centroid; the work of gravity is TM g dz;
// - a body on a spring through its centre: period 2 pi sqrt(TM / k) (Thomson, Theory of
//   Vibration, 1.1);
// - IRCS 1 (principal moments and their axes) and _INERTIA of a nodal rigid body equal to the
//   global tensor; *INITIAL_VELOCITY IRIGID replaces the given velocity.
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/state.hpp"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>

using namespace crumple;

namespace {

Vec3 matvec(const Mat3& a, const Vec3& x) {
  return {a[0][0] * x[0] + a[0][1] * x[1] + a[0][2] * x[2],
          a[1][0] * x[0] + a[1][1] * x[1] + a[1][2] * x[2],
          a[2][0] * x[0] + a[2][1] * x[1] + a[2][2] * x[2]};
}

constexpr double kTm = 50.0;
const Vec3 kCentre{0.07, 0.06, 0.02}; // off the cube's centroid (0.05, 0.05, 0.05)

/// One rigid hex (a 0.1 m cube of 1 kg, part 1) with `inertia` as the cards after *PART's; no
/// deformable element: the step is DTINIT 1e-4.
std::string cube(const std::string& inertia, double endtim, const std::string& extra = "") {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", endtim);
  d += "*CONTROL_TIMESTEP\n1e-4\n*PART_INERTIA\ncube\n1,1,1\n" + inertia;
  d += "*SECTION_SOLID\n1,1\n*MAT_RIGID\n1,1000,2e11,0.3\n*NODE\n";
  int id = 1;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        d += fmt::format("{},{},{},{}\n", id++, 0.1 * i, 0.1 * j, 0.1 * k);
  d += "*ELEMENT_SOLID\n1,1,1,2,4,3,5,6,8,7\n";
  return d + extra + "*END\n";
}

std::string given(const Vec3& vt, const Vec3& vr,
                  const std::string& tensor = "2,0.3,-0.2,3,0.1,4") {
  return fmt::format("{},{},{},{},0\n{}\n{},{},{},{},{},{}\n", kCentre[0], kCentre[1], kCentre[2],
                     kTm, tensor, vt[0], vt[1], vt[2], vr[0], vr[1], vr[2]);
}

} // namespace

TEST(PartInertia, FreeBodyKeepsItsMomentaWithTheGivenMassAndInertia) {
  const Vec3 vt{1, 2, 3}, vr{5, -3, 8};
  solver::Solver s(io::read_deck_string(cube(given(vt, vr), 0.2), "free.k"), {});
  s.initialize();
  const auto body0 = s.rigid_bodies().at(0);
  EXPECT_EQ(body0.mass(), kTm);
  const Mat3 i0 = body0.st.inertia;
  const Vec3 l0 = matvec(i0, body0.omega());
  const double ke0 = 0.5 * kTm * dot(vt, vt) + 0.5 * dot(vr, matvec(i0, vr));
  EXPECT_NEAR(s.state().energy.kinetic / ke0, 1.0, 1e-14);
  ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  const auto body = s.rigid_bodies().at(0);
  const Vec3 l = matvec(body.st.inertia, body.omega());
  const auto& n = s.state().nodes;
  double slip = 0.0; // the nodes against v + omega x (x - c)
  for (std::size_t i = 0; i < n.x.size(); ++i) {
    const Vec3 r = Vec3{n.x[i], n.y[i], n.z[i]} - body.com();
    slip =
        std::max(slip, norm(Vec3{n.vx[i], n.vy[i], n.vz[i]} - body.v() - cross(body.omega(), r)));
  }
  const Vec3 moved = body.com() - (kCentre + 0.2 * vt);
  std::printf("given inertia, free: |v - VT| %.3g, |L - L0| / |L0| %.3g, KE / KE0 %.9f, energy "
              "ratio %.9f, node slip %.3g m/s, centre off %.3g m\n",
              norm(body.v() - vt), norm(l - l0) / norm(l0), s.state().energy.kinetic / ke0,
              s.state().energy.ratio(), slip, norm(moved));
  EXPECT_LT(norm(body.v() - vt), 1e-12);
  EXPECT_LT(norm(moved), 1e-12);
  EXPECT_LT(norm(l - l0) / norm(l0), 1e-12); // the kick is in angular momentum: round-off
  EXPECT_NEAR(s.state().energy.kinetic / ke0, 1.0, 1e-3);
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 1e-3);
  EXPECT_LT(slip, 1e-9);
}

TEST(PartInertia, GravityActsOnTheGivenMassAtTheGivenCentre) {
  const double g = 9.81, t = 0.1;
  solver::Solver s(io::read_deck_string(
                       cube(given({0, 0, 0}, {0, 0, 0}), t,
                            fmt::format("*LOAD_BODY_Z\n1\n*DEFINE_CURVE\n1\n0,{0}\n1,{0}\n", g)),
                       "gravity.k"),
                   {});
  ASSERT_EQ(s.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << s.error_message();
  const auto body = s.rigid_bodies().at(0);
  const auto& e = s.state().energy;
  const double dz = body.com()[2] - kCentre[2];
  std::printf("given inertia, gravity: v_z / (-g t) %.12f, dz / (-g t^2 / 2) %.12f, |omega| %.3g, "
              "external work / (TM g |dz|) %.9f, energy ratio %.9f\n",
              body.v()[2] / (-g * t), dz / (-0.5 * g * t * t), norm(body.omega()),
              e.external_work / (kTm * g * -dz), e.ratio());
  EXPECT_NEAR(body.v()[2] / (-g * t), 1.0, 1e-12);
  EXPECT_NEAR(dz / (-0.5 * g * t * t), 1.0, 1e-9);
  EXPECT_EQ(norm(body.omega()), 0.0);
  EXPECT_NEAR(e.external_work / (kTm * g * -dz), 1.0, 1e-6);
  EXPECT_NEAR(e.ratio(), 1.0, 1e-6);
}

TEST(PartInertia, BodyOnASpringOscillatesWithTheGivenMass) {
  // The body's centre is its node 2 (NODEID), on a spring to the held node 100 along x:
  // omega = sqrt(k / TM); the first return through the rest position at pi / omega.
  const double k = 5e4, omega = std::sqrt(k / kTm), v0 = 0.1;
  const std::string inertia = fmt::format("0,0,0,{},0,2\n2,0,0,3,0,4\n{},0,0,0,0,0\n", kTm, v0);
  const std::string spring = fmt::format(
      "*PART\nspring\n2,2,2\n*SECTION_DISCRETE\n2,0\n*MAT_SPRING_ELASTIC\n2,{}\n"
      "*NODE\n100,-0.9,0,0,7,7\n*ELEMENT_MASS\n100,100,1\n*ELEMENT_DISCRETE\n10,2,100,2\n"
      "*CONTROL_TIMESTEP\n0,0.05\n",
      k);
  std::string d = cube(inertia, 2.0 * M_PI / omega, spring);
  d.replace(d.find("*CONTROL_TIMESTEP\n1e-4\n"), 23, "");
  solver::Solver s(io::read_deck_string(d, "spring.k"), {});
  double first_zero = -1, u_prev = 0, t_prev = 0, lo = 1, hi = 1;
  ASSERT_EQ(s.run([&](const solver::Solver& sv, bool) {
    const double u = sv.rigid_bodies().at(0).com()[0] - 0.1, time = sv.state().time;
    if (first_zero < 0 && time > 0 && u_prev > 0 && u <= 0)
      first_zero = t_prev + (time - t_prev) * u_prev / (u_prev - u);
    u_prev = u;
    t_prev = time;
    lo = std::min(lo, sv.state().energy.ratio());
    hi = std::max(hi, sv.state().energy.ratio());
  }),
            solver::Termination::Normal)
      << s.error_message();
  std::printf("given inertia on a spring: half period / (pi / omega) %.5f, energy ratio "
              "%.5f..%.5f\n",
              first_zero * omega / M_PI, lo, hi);
  EXPECT_NEAR(first_zero * omega / M_PI, 1.0, 5e-3);
  EXPECT_NEAR(lo, 1.0, 5e-3);
  EXPECT_NEAR(hi, 1.0, 5e-3);
}

TEST(PartInertia, PrincipalAxesNodalBodiesAndIrigid) {
  // IRCS 1: moments 1, 2, 3 about axes x' = (1, 1, 0) / sqrt 2, y' = (-1, 1, 0) / sqrt 2, z:
  // the global tensor ((1.5, -0.5, 0), (-0.5, 1.5, 0), (0, 0, 3)).
  const std::string principal =
      fmt::format("{},{},{},{},1\n1,0,0,2,0,3\n0,0,0,0,0,1\n1,1,0,-1,1,0\n", kCentre[0], kCentre[1],
                  kCentre[2], kTm);
  solver::Solver p(io::read_deck_string(cube(principal, 1e-3), "principal.k"), {});
  p.initialize();
  const Mat3 ip = p.rigid_bodies().at(0).st.inertia;
  const Mat3 expected{Vec3{1.5, -0.5, 0}, Vec3{-0.5, 1.5, 0}, Vec3{0, 0, 3}};
  double off = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) off = std::max(off, std::abs(ip[a][b] - expected[a][b]));
  EXPECT_LT(off, 1e-14);
  // The same body as a deformable cube's nodes in a *CONSTRAINED_NODAL_RIGID_BODY_INERTIA: the
  // same motion as the rigid part, to round-off. A free elastic cube of the same size beside
  // both sets the same step in each.
  const Vec3 vt{1, 2, 3}, vr{5, -3, 8};
  std::string beside = "*PART\nbeside\n3,1,2\n*MAT_ELASTIC\n2,1000,2e11,0.3\n*NODE\n";
  for (int k = 0; k < 8; ++k)
    beside +=
        fmt::format("{},{},{},{}\n", 11 + k, 10 + 0.1 * (k % 2), 0.1 * (k / 2 % 2), 0.1 * (k / 4));
  beside += "*ELEMENT_SOLID\n2,3,11,12,14,13,15,16,18,17\n";
  std::string nodal = cube(given(vt, vr), 0.05,
                           beside +
                               "*SET_NODE_LIST\n7\n1,2,3,4,5,6,7,8\n"
                               "*CONSTRAINED_NODAL_RIGID_BODY_INERTIA\n50,0,7\n" +
                               given(vt, vr));
  nodal.replace(nodal.find("*PART_INERTIA\ncube\n1,1,1\n" + given(vt, vr)),
                std::string("*PART_INERTIA\ncube\n1,1,1\n" + given(vt, vr)).size(),
                "*PART\ncube\n1,1,2\n");
  solver::Solver a(io::read_deck_string(cube(given(vt, vr), 0.05, beside), "part.k"), {});
  solver::Solver b(io::read_deck_string(nodal, "nodal.k"), {});
  ASSERT_EQ(a.run([](const solver::Solver&, bool) {}), solver::Termination::Normal);
  ASSERT_EQ(b.run([](const solver::Solver&, bool) {}), solver::Termination::Normal)
      << b.error_message();
  double dx = 0.0;
  for (std::size_t i = 0; i < a.state().nodes.x.size(); ++i)
    dx = std::max(dx, std::abs(a.state().nodes.x[i] - b.state().nodes.x[i]));
  EXPECT_LT(dx, 1e-12);
  // IRIGID -2: the *INITIAL_VELOCITY's velocity replaces every given one.
  solver::Solver r(
      io::read_deck_string(cube(given(vt, vr), 1e-3, "*INITIAL_VELOCITY\n0,0,0,-2\n0,0,-7\n"),
                           "irigid.k"),
      {});
  r.initialize();
  EXPECT_NEAR(r.rigid_bodies().at(0).v()[2], -7.0, 1e-12);
  EXPECT_NEAR(norm(r.rigid_bodies().at(0).omega()), 0.0, 1e-12);
  // Without IRIGID the given velocity wins over the nodes'.
  solver::Solver w(
      io::read_deck_string(cube(given(vt, vr), 1e-3, "*INITIAL_VELOCITY\n0\n0,0,-7\n"), "w.k"), {});
  w.initialize();
  EXPECT_NEAR(w.rigid_bodies().at(0).v()[2], 3.0, 1e-12);
}

TEST(PartInertia, BadInertiaCardsAreRefused) {
  auto error = [](const std::string& deck) {
    try {
      solver::Solver s(io::read_deck_string(deck, "bad.k"), {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string zero_mass = "0,0,0,0,0\n2,0,0,3,0,4\n0,0,0,0,0,0\n";
  EXPECT_NE(error(cube(zero_mass, 1e-3)).find("TM of *PART_INERTIA"), std::string::npos)
      << error(cube(zero_mass, 1e-3));
  const std::string no_ixx = "0,0,0,5,0\n0,0,0,3,0,4\n0,0,0,0,0,0\n";
  EXPECT_NE(error(cube(no_ixx, 1e-3)).find("IXX of *PART_INERTIA"), std::string::npos);
  std::string deformable = cube(given({0, 0, 0}, {0, 0, 0}), 1e-3);
  deformable.replace(deformable.find("*MAT_RIGID\n1,1000,2e11,0.3"), 26,
                     "*MAT_ELASTIC\n1,1000,2e11,0.3");
  EXPECT_NE(error(deformable).find("rigid part"), std::string::npos) << error(deformable);
}
