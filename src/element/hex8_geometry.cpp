#include "element/hex8.hpp"

#include "core/tensor.hpp"

#include <algorithm>
#include <cmath>

namespace crumple::element {
namespace {

/// One node's volume derivative from the six neighbouring coordinates, F&B 1981 eq. (79):
/// the hexahedron volume is cubic in the coordinates, and its derivative with respect to
/// node I involves only the three adjacent faces.
inline void volume_derivative(const double* p0, const double* p1, const double* p2,
                              const double* p3, const double* p4, const double* p5, double* d) {
  const double x0 = p0[0], x1 = p1[0], x2 = p2[0], x3 = p3[0], x4 = p4[0], x5 = p5[0];
  const double y0 = p0[1], y1 = p1[1], y2 = p2[1], y3 = p3[1], y4 = p4[1], y5 = p5[1];
  const double z0 = p0[2], z1 = p1[2], z2 = p2[2], z3 = p3[2], z4 = p4[2], z5 = p5[2];
  constexpr double twelfth = 1.0 / 12.0;
  // Explicit fused multiply-adds: the rounding is the source's, on every machine and path
  // (the build forbids the compiler's own contraction).
  auto sum6 = [](double a0, double b0, double a1, double b1, double a2, double b2, double a3,
                 double b3, double a4, double b4, double a5, double b5) {
    return std::fma(a0, b0, std::fma(a1, b1, std::fma(a2, b2, 0.0))) +
           std::fma(a3, b3, std::fma(a4, b4, a5 * b5));
  };
  d[0] = twelfth * sum6(y1 + y2, z0 + z1, -(y0 + y1), z1 + z2, y0 + y4, z3 + z4, -(y3 + y4),
                        z0 + z4, -(y2 + y5), z3 + z5, y3 + y5, z2 + z5);
  d[1] = twelfth * sum6(-(x1 + x2), z0 + z1, x0 + x1, z1 + z2, -(x0 + x4), z3 + z4, x3 + x4,
                        z0 + z4, x2 + x5, z3 + z5, -(x3 + x5), z2 + z5);
  d[2] = twelfth * sum6(-(y1 + y2), x0 + x1, y0 + y1, x1 + x2, -(y0 + y4), x3 + x4, y3 + y4,
                        x0 + x4, y2 + y5, x3 + x5, -(y3 + y5), x2 + x5);
}

} // namespace

double hex8_volume_derivatives(const double x[8][3], double b[8][3]) {
  volume_derivative(x[1], x[2], x[3], x[4], x[5], x[7], b[0]);
  volume_derivative(x[0], x[1], x[2], x[7], x[4], x[6], b[3]);
  volume_derivative(x[3], x[0], x[1], x[6], x[7], x[5], b[2]);
  volume_derivative(x[2], x[3], x[0], x[5], x[6], x[4], b[1]);
  volume_derivative(x[7], x[6], x[5], x[0], x[3], x[1], b[4]);
  volume_derivative(x[4], x[7], x[6], x[1], x[0], x[2], b[5]);
  volume_derivative(x[5], x[4], x[7], x[2], x[1], x[3], b[6]);
  volume_derivative(x[6], x[5], x[4], x[3], x[2], x[0], b[7]);
  double v = 0.0;
  for (int a = 0; a < 8; ++a) v += x[a][0] * b[a][0] + x[a][1] * b[a][1] + x[a][2] * b[a][2];
  return v / 3.0;
}

double hex8_volume(const double x[8][3]) {
  double b[8][3];
  return hex8_volume_derivatives(x, b);
}

double hex8_min_gauss_jacobian(const double x[8][3]) {
  const double g = 1.0 / std::sqrt(3.0);
  double jmin = 1e300;
  for (int q = 0; q < 8; ++q) {
    const double p[3] = {g * hex8_xi[q][0], g * hex8_xi[q][1], g * hex8_xi[q][2]};
    Mat3 j{};
    for (int a = 0; a < 8; ++a) {
      const double* s = hex8_xi[a];
      const double dn[3] = {0.125 * s[0] * (1 + s[1] * p[1]) * (1 + s[2] * p[2]),
                            0.125 * s[1] * (1 + s[0] * p[0]) * (1 + s[2] * p[2]),
                            0.125 * s[2] * (1 + s[0] * p[0]) * (1 + s[1] * p[1])};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) j[i][k] += x[a][i] * dn[k];
    }
    jmin = std::min(jmin, det(j));
  }
  return jmin;
}

double hex8_max_face_area(const double x[8][3]) {
  static constexpr int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                      {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  // Area of a (possibly warped) quad: half the norm of the diagonals' cross product; the
  // largest squared norm is found first, so only one square root is taken.
  double amax2 = 0.0;
  for (const auto& f : faces) {
    const double d1x = x[f[2]][0] - x[f[0]][0], d1y = x[f[2]][1] - x[f[0]][1],
                 d1z = x[f[2]][2] - x[f[0]][2];
    const double d2x = x[f[3]][0] - x[f[1]][0], d2y = x[f[3]][1] - x[f[1]][1],
                 d2z = x[f[3]][2] - x[f[1]][2];
    const double cx = std::fma(d1y, d2z, -d1z * d2y), cy = std::fma(d1z, d2x, -d1x * d2z),
                 cz = std::fma(d1x, d2y, -d1y * d2x);
    amax2 = std::max(amax2, std::fma(cx, cx, std::fma(cy, cy, cz * cz)));
  }
  return 0.5 * std::sqrt(amax2);
}

} // namespace crumple::element
