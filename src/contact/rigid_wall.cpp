#include "contact/rigid_wall.hpp"

#include "contact/friction.hpp"

#include <algorithm>
#include <cmath>

namespace crumple::contact {

double Obstacle::distance(const Vec3& x, Vec3& n) const {
  switch (shape) {
  case Shape::Plane:
    n = normal;
    return dot(normal, x - point);
  case Shape::Sphere: {
    const Vec3 r = x - point;
    const double d = norm(r);
    n = d > 0.0 ? (1.0 / d) * r : normal;
    return d - radius;
  }
  case Shape::Cylinder: {
    // Distance to a cylinder of radius R about the axis from `point` along `normal`; with a
    // length, to the finite cylinder including its end caps.
    const Vec3 r = x - point;
    const double s = dot(r, normal);
    const Vec3 radial = r - s * normal;
    const double rho = norm(radial);
    const Vec3 er = rho > 0.0 ? (1.0 / rho) * radial : edge_l;
    const double dr = rho - radius;
    if (length <= 0.0) {
      n = er;
      return dr;
    }
    const double ds = std::max(-s, s - length); // > 0 beyond a cap
    const Vec3 es = s < 0.5 * length ? -1.0 * normal : normal;
    if (dr > 0.0 && ds > 0.0) {
      const double d = std::hypot(dr, ds);
      n = (1.0 / d) * (dr * er + ds * es);
      return d;
    }
    if (dr >= ds) {
      n = er;
      return dr;
    }
    n = es;
    return ds;
  }
  case Shape::Prism: {
    // Box: l in [0, LENL], m in [0, LENM], along the normal in [-LENP, 0].
    const Vec3 r = x - point;
    const double c[3] = {dot(r, edge_l), dot(r, edge_m), dot(r, normal)};
    const double lo[3] = {0.0, 0.0, -lenp}, hi[3] = {lenl, lenm, 0.0};
    const Vec3 axes[3] = {edge_l, edge_m, normal};
    double q[3];
    int imax = 0;
    for (int k = 0; k < 3; ++k) {
      const double mid = 0.5 * (lo[k] + hi[k]), half = 0.5 * (hi[k] - lo[k]);
      q[k] = std::abs(c[k] - mid) - half;
      if (q[k] > q[imax]) imax = k;
    }
    double out2 = 0.0;
    Vec3 g{};
    for (int k = 0; k < 3; ++k) {
      const double mid = 0.5 * (lo[k] + hi[k]);
      const double sgn = c[k] >= mid ? 1.0 : -1.0;
      if (q[k] > 0.0) {
        out2 += q[k] * q[k];
        g = g + (sgn * q[k]) * axes[k];
      }
    }
    if (out2 > 0.0) {
      const double d = std::sqrt(out2);
      n = (1.0 / d) * g;
      return d;
    }
    const double mid = 0.5 * (lo[imax] + hi[imax]);
    n = (c[imax] >= mid ? 1.0 : -1.0) * axes[imax];
    return q[imax];
  }
  }
  n = normal;
  return 0.0;
}

bool Obstacle::covers(const Vec3& x) const {
  if (shape != Shape::Plane || !finite) return true;
  const Vec3 r = x - point;
  const double sl = dot(r, edge_l), sm = dot(r, edge_m);
  return sl >= 0.0 && sl <= lenl && sm >= 0.0 && sm <= lenm;
}

double TimeCurve::eval(double time) const {
  const std::size_t n = t.size();
  if (n == 0) return 0.0;
  if (n == 1) return y[0];
  std::size_t k = 0;
  if (time >= t.back())
    k = n - 2;
  else if (time > t.front())
    k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin()) - 1;
  const double dx = t[k + 1] - t[k];
  return dx > 0.0 ? y[k] + (y[k + 1] - y[k]) * (time - t[k]) / dx : y[k + 1];
}

RigidWallContact::RigidWallContact(Obstacle wall, WallParameters params,
                                   std::vector<std::int32_t> nodes, ObstacleMotion motion)
    : wall_(wall), params_(params), nodes_(std::move(nodes)), motion_(std::move(motion)) {}

RigidWallContact::State RigidWallContact::initial_state() const {
  State st;
  st.pairs.assign(nodes_.size(), Pair{});
  st.wall_speed = st.wall_speed_prev = motion_.v0;
  if (motion_.kind == ObstacleMotion::Kind::Free) st.v = motion_.v0 * wall_.normal;
  return st;
}

void RigidWallContact::advance(State& st, double t_next, double dt) const {
  Vec3& u_ = st.u;
  Vec3& u_old_ = st.u_old;
  Vec3& v_ = st.v;
  u_old_ = u_;
  const double tl = t_next - motion_.birth;
  switch (motion_.kind) {
  case ObstacleMotion::Kind::Fixed:
    return;
  case ObstacleMotion::Kind::Velocity:
    // v at the half step, u^{n+1} = u^n + dt v^{n+1/2}
    v_ = motion_.curve.eval(tl - 0.5 * dt) * motion_.direction;
    u_ = u_ + dt * v_;
    return;
  case ObstacleMotion::Kind::Displacement:
    u_ = motion_.curve.eval(tl) * motion_.direction;
    v_ = dt > 0.0 ? (1.0 / dt) * (u_ - u_old_) : Vec3{};
    return;
  case ObstacleMotion::Kind::Free:
    v_ = st.wall_speed * wall_.normal;
    u_ = u_ + dt * v_;
    return;
  }
}

Vec3 RigidWallContact::apply(State& st, const NodalView& view, double t, double dt,
                             ContactForm form) const {
  auto& pairs_ = st.pairs;
  const Vec3& u_ = st.u;
  const Vec3& u_old_ = st.u_old;
  const Vec3& v_ = st.v;
  Vec3 total{};
  if (t < params_.birth || t > params_.death || dt <= 0.0) {
    for (auto& p : pairs_) p = Pair{};
    return total;
  }
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const std::int32_t i = nodes_[k];
    Pair& p = pairs_[k];
    const Vec3 x = {view.x[i], view.y[i], view.z[i]};
    const Vec3 v = {view.vx[i], view.vy[i], view.vz[i]};
    Vec3 n;
    const double s_new = distance(x, u_, n);
    if (!p.active) {
      // Onset: the node's path x^n -> x^{n+1} crosses the moving obstacle during the step, at a
      // point the obstacle covers. Continuous test, so no fast node skips it.
      if (s_new >= 0.0) continue;
      const Vec3 x_old = x - dt * v;
      Vec3 n_old;
      const double s_old = distance(x_old, u_old_, n_old);
      // Behind at the start too: no crossing, unless by round-off of x^n = x^{n+1} - dt v (a
      // node starting on the wall).
      if (s_old < -1e-6 * norm(x - x_old)) continue;
      const double frac = std::max(0.0, s_old) / (std::max(0.0, s_old) - s_new);
      if (!wall_.covers(x_old + frac * (x - x_old) - (u_old_ + frac * (u_ - u_old_)))) continue;
      p.active = true;
      p.delta = -s_new; // depth at t^{n+1}
      p.ft = {};
      // Stiffness fixed at onset (a stiffness that changed with dt while delta is held would
      // create energy).
      p.k = params_.stiffness_scale * wall_penalty_alpha * view.mass[i] / (dt * dt);
    } else if (form == ContactForm::Velocity) {
      // w = -(v_s - v_m).n, delta^{n+1} = delta^n + dt w
      p.delta += -dt * dot(v - v_, n);
    } else {
      p.delta = -s_new;
    }
    // Release when the penetration returns to zero (p w = 0), or the node leaves a finite wall.
    if (p.delta <= 0.0 || !wall_.covers(x - u_)) {
      p = Pair{};
      continue;
    }
    // Capped so a later, larger step stays stable.
    p.k = std::min(p.k, 2.0 * view.mass[i] / (dt * dt));
    const double fn = p.k * p.delta; // F_N = k delta along +n
    Vec3 f = fn * n;

    if (params_.friction != 0.0) {
      // Coulomb return map (seed eqs. 4, 11-13), relative to the moving obstacle.
      st.friction_work += coulomb_return_map(p.ft, n, v - v_, p.k, dt, params_.friction, fn);
      f = f + p.ft;
    }
    view.fx[i] += f[0];
    view.fy[i] += f[1];
    view.fz[i] += f[2];
    total = total + f;
  }
  if (motion_.kind == ObstacleMotion::Kind::Free && motion_.mass > 0.0) {
    // The wall takes the reaction along its normal: M dv/dt = -F.n (leapfrog, as the nodes).
    // The force works on the interface over the wall's mean velocity of the two half steps.
    const double before = st.wall_speed;
    st.wall_speed -= dt * dot(total, wall_.normal) / motion_.mass;
    st.wall_speed_prev = before;
    st.free_work = dot(total, wall_.normal) * 0.5 * (before + st.wall_speed) * dt;
  }
  return total;
}

double RigidWallContact::kinetic_energy(const State& st) const {
  if (motion_.kind != ObstacleMotion::Kind::Free) return 0.0;
  // At the full step, between the two half-step speeds.
  const double v = 0.5 * (st.wall_speed_prev + st.wall_speed);
  return 0.5 * motion_.mass * v * v;
}

double RigidWallContact::stored_energy(const State& st) {
  double e = 0.0;
  for (const auto& p : st.pairs)
    if (p.active) e += 0.5 * p.k * p.delta * p.delta;
  return e;
}

std::size_t RigidWallContact::active_count(const State& st) {
  std::size_t c = 0;
  for (const auto& p : st.pairs) c += p.active ? 1 : 0;
  return c;
}

} // namespace crumple::contact
