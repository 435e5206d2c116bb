// Discrete elements (*ELEMENT_DISCRETE): a point mass on a spring oscillates at
// omega = sqrt(k / m) with amplitude v0 / omega, on a nonlinear spring of a linear curve just
// the same; on a damper its velocity decays as v0 exp(-c t / m). The energy balance holds
// (spring energy and damper dissipation are internal energy).
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"
#include "solver/state.hpp"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>

using namespace crumple;
using crumple::InputError;

namespace {

/// Node 1 held at the origin, node 2 of mass m at x = 1 moving at v0 along x, joined by one
/// discrete element of material `mat` (part 1).
std::string oscillator(const std::string& mat, double m, double v0, double endtim,
                       const std::string& extra = "") {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + fmt::format("{:.10g},0\n", endtim);
  d += "*PART\nspring\n1,1,1\n*SECTION_DISCRETE\n1,0\n" + mat;
  d += "*NODE\n1,0,0,0,7,7\n2,1,0,0\n*ELEMENT_DISCRETE\n1,1,1,2\n";
  d += fmt::format("*ELEMENT_MASS\n1,1,{0}\n2,2,{0}\n*INITIAL_VELOCITY_NODE\n2,{1},0,0\n", m, v0);
  return d + extra + "*END\n";
}

struct Trace {
  double x_max = 0, first_zero = -1, ratio_lo = 1, ratio_hi = 1;
};

Trace run(const std::string& deck, double* v_end = nullptr) {
  solver::Solver s(io::read_deck_string(deck, "discrete.k"), {});
  Trace t;
  const std::size_t i = s.setup().mesh.find_node(2);
  double u_prev = 0.0, t_prev = 0.0;
  EXPECT_EQ(s.run([&](const solver::Solver& sv, bool) {
    const double u = sv.state().nodes.x[i] - 1.0, time = sv.state().time;
    t.x_max = std::max(t.x_max, std::abs(u));
    if (t.first_zero < 0 && time > 0 && u_prev > 0 && u <= 0)
      t.first_zero = t_prev + (time - t_prev) * u_prev / (u_prev - u);
    u_prev = u;
    t_prev = time;
    t.ratio_lo = std::min(t.ratio_lo, sv.state().energy.ratio());
    t.ratio_hi = std::max(t.ratio_hi, sv.state().energy.ratio());
  }),
            solver::Termination::Normal)
      << s.error_message();
  if (v_end) *v_end = s.state().nodes.vx[i];
  return t;
}

} // namespace

TEST(Discrete, MassOnASpringOscillatesAtItsFrequency) {
  // k = 1e4, m = 1: omega = 100 rad/s, the first return through x = 1 at pi / omega, the
  // amplitude v0 / omega. The spring's own step limit (2 / omega of the free pair, m / 2:
  // 0.014 s) resolves a period in 5 steps; TSSFAC 0.05 gives 90 (in a model the elements'
  // steps are far smaller than a spring's), for a period error of (omega dt)^2 / 24 = 2e-4.
  const double k = 1e4, m = 1.0, v0 = 0.5, omega = std::sqrt(k / m);
  for (const std::string& mat :
       {fmt::format("*MAT_SPRING_ELASTIC\n1,{}\n", k),
        fmt::format("*MAT_SPRING_NONLINEAR_ELASTIC\n1,5\n*DEFINE_CURVE\n5\n-1,{}\n1,{}\n", -k,
                    k)}) {
    const Trace t = run(oscillator(mat, m, v0, 2.0 * M_PI / omega, "*CONTROL_TIMESTEP\n0,0.05\n"));
    EXPECT_NEAR(t.first_zero * omega / M_PI, 1.0, 5e-3) << mat;
    EXPECT_NEAR(t.x_max * omega / v0, 1.0, 5e-3) << mat;
    EXPECT_NEAR(t.ratio_lo, 1.0, 5e-3) << mat;
    EXPECT_NEAR(t.ratio_hi, 1.0, 5e-3) << mat;
    std::printf("spring (%s): half period / (pi / omega) %.5f, amplitude / (v0 / omega) %.5f, "
                "energy ratio %.5f..%.5f\n",
                mat.substr(0, mat.find('\n')).c_str(), t.first_zero * omega / M_PI,
                t.x_max * omega / v0, t.ratio_lo, t.ratio_hi);
  }
}

TEST(Discrete, MassOnADamperSlowsExponentially) {
  // c = 100, m = 1: v(t) = v0 exp(-c t / m); at t = 2 m / c, v0 / e^2. The damper's force
  // takes the mid-step velocity, explicitly: the decay and the balance are first order in
  // c dt / m (5 % and 2.5 % at 40 steps per m / c, TSSFAC 0.05). At TSSFAC 0.005 (400 steps)
  // both are within 1 %, the damper's work booked as internal energy.
  const double c = 100.0, m = 1.0, v0 = 0.5;
  double error[2];
  int k = 0;
  for (const double tssfac : {0.05, 0.005}) {
    double v_end = 0.0;
    const Trace t = run(oscillator(fmt::format("*MAT_DAMPER_VISCOUS\n1,{}\n", c), m, v0,
                                   2.0 * m / c, fmt::format("*CONTROL_TIMESTEP\n0,{}\n", tssfac)),
                        &v_end);
    error[k++] = v_end / (v0 * std::exp(-2.0)) - 1.0;
    std::printf("damper at TSSFAC %g: v / (v0 e^-2) %.5f, energy ratio %.5f..%.5f\n", tssfac,
                v_end / (v0 * std::exp(-2.0)), t.ratio_lo, t.ratio_hi);
    if (tssfac < 0.01) {
      EXPECT_NEAR(v_end / (v0 * std::exp(-2.0)), 1.0, 0.01);
      EXPECT_NEAR(t.ratio_lo, 1.0, 0.01);
      EXPECT_NEAR(t.ratio_hi, 1.0, 0.01);
    }
  }
  // First order: ten times the steps, a tenth of the error.
  EXPECT_NEAR(error[0] / error[1], 10.0, 1.0);
}

TEST(Discrete, InputRules) {
  const std::string spring = "*MAT_SPRING_ELASTIC\n1,1e4\n";
  // A discrete node without mass, a torsional section, a spring law on a solid part.
  std::string massless = oscillator(spring, 1.0, 0.5, 1e-3);
  massless.replace(massless.find("*ELEMENT_MASS\n1,1,1\n"), 19, "*ELEMENT_MASS\n");
  EXPECT_THROW(solver::Solver(io::read_deck_string(massless, "d.k"), {}), InputError);
  std::string torsional = oscillator(spring, 1.0, 0.5, 1e-3);
  torsional.replace(torsional.find("*SECTION_DISCRETE\n1,0\n"), 22, "*SECTION_DISCRETE\n1,1\n");
  EXPECT_THROW(io::read_deck_string(torsional, "d.k"), InputError);
  std::string vid = oscillator(spring, 1.0, 0.5, 1e-3);
  vid.replace(vid.find("*ELEMENT_DISCRETE\n1,1,1,2\n"), 26, "*ELEMENT_DISCRETE\n1,1,1,2,3\n");
  EXPECT_THROW(io::read_deck_string(vid, "d.k"), InputError);
}
