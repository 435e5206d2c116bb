#include "element/discrete.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crumple::element {

double DiscreteLaw::force(double delta, double rate) const {
  switch (kind) {
  case Kind::Elastic:
    return k * delta;
  case Kind::Damper:
    return c * rate;
  case Kind::NonlinearElastic: {
    // Linear between the points, extended with the end segments' slopes (as LS-DYNA does).
    const std::size_t n = x.size();
    if (n == 1) return y[0];
    std::size_t i = std::upper_bound(x.begin(), x.end(), delta) - x.begin();
    i = std::clamp<std::size_t>(i, 1, n - 1);
    const double t = (delta - x[i - 1]) / (x[i] - x[i - 1]);
    return y[i - 1] + t * (y[i] - y[i - 1]);
  }
  }
  return 0.0;
}

double DiscreteLaw::max_stiffness() const {
  switch (kind) {
  case Kind::Elastic:
    return k;
  case Kind::Damper:
    return 0.0;
  case Kind::NonlinearElastic: {
    double s = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i)
      if (x[i] > x[i - 1]) s = std::max(s, std::abs((y[i] - y[i - 1]) / (x[i] - x[i - 1])));
    return s;
  }
  }
  return 0.0;
}

double discrete_step(const DiscreteLaw& law, double scale, double m1, double m2) {
  const double inv = 1.0 / m1 + 1.0 / m2;
  const double k = std::abs(scale) * law.max_stiffness();
  const double c = law.kind == DiscreteLaw::Kind::Damper ? std::abs(scale) * law.c : 0.0;
  double dt = std::numeric_limits<double>::infinity();
  if (k > 0.0) dt = std::min(dt, 2.0 / std::sqrt(k * inv));
  if (c > 0.0) dt = std::min(dt, 2.0 / (c * inv));
  return dt;
}

ElementReduction discrete_forces(const DiscreteBlock& block, std::span<const std::int32_t> conn,
                                 std::size_t count, const NodalFields& n, double dt,
                                 std::size_t batch_begin, std::size_t batch_end, ElementState& st,
                                 double* corner) {
  ElementReduction red;
  const std::size_t first = batch_begin * kLanes;
  const std::size_t end = std::min(count, batch_end * kLanes);
  for (std::size_t e = first; e < end; ++e) {
    const std::int32_t a = conn[2 * e], b = conn[2 * e + 1];
    const double d[3] = {n.x[b] - n.x[a], n.y[b] - n.y[a], n.z[b] - n.z[a]};
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    double u[3] = {0, 0, 0};
    if (l > 0.0)
      for (int i = 0; i < 3; ++i) u[i] = d[i] / l;
    const double rate =
        u[0] * (n.vx[b] - n.vx[a]) + u[1] * (n.vy[b] - n.vy[a]) + u[2] * (n.vz[b] - n.vz[a]);
    const double delta = l - block.length0[e] + block.offset[e];
    const double f = block.scale[e] * block.law.force(delta, rate);
    double& f_last = st.material.at(e, 0);
    double& delta_last = st.material.at(e, 1);
    if (dt > 0.0)
      red.d_internal += block.law.kind == DiscreteLaw::Kind::Damper
                            ? f * rate * dt
                            : 0.5 * (f_last + f) * (delta - delta_last);
    f_last = f;
    delta_last = delta;
    if (block.step[e] < red.dt_min) {
      red.dt_min = block.step[e];
      red.dt_element = static_cast<std::int64_t>(e);
    }
    double* out = corner + 6 * (e - first);
    for (int i = 0; i < 3; ++i) {
      out[i] = f * u[i];
      out[3 + i] = -f * u[i];
    }
  }
  return red;
}

} // namespace crumple::element
