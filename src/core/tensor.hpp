#pragma once
/// Small fixed-size tensors for kernels: 3-vectors, 3x3 matrices, symmetric tensors in Voigt order
/// (xx, yy, zz, xy, yz, zx). Plain aggregates, no heap. Products are summed with explicit fused
/// multiply-adds: the build forbids the compiler's own contraction, so the rounding is the
/// source's on every machine and in every (scalar or vector) path.
#include <algorithm>
#include <array>
#include <cmath>

namespace crumple {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<std::array<double, 3>, 3>;
/// Symmetric tensor, components xx, yy, zz, xy, yz, zx.
using Sym6 = std::array<double, 6>;

inline constexpr int voigt_i[6] = {0, 1, 2, 0, 1, 2};
inline constexpr int voigt_j[6] = {0, 1, 2, 1, 2, 0};

inline double dot(const Vec3& a, const Vec3& b) {
  return std::fma(a[0], b[0], std::fma(a[1], b[1], a[2] * b[2]));
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {std::fma(a[1], b[2], -(a[2] * b[1])), std::fma(a[2], b[0], -(a[0] * b[2])),
          std::fma(a[0], b[1], -(a[1] * b[0]))};
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator*(double s, const Vec3& a) {
  return {s * a[0], s * a[1], s * a[2]};
}

inline double trace(const Sym6& s) {
  return s[0] + s[1] + s[2];
}
/// s : t for symmetric tensors (off-diagonals counted twice).
inline double ddot(const Sym6& s, const Sym6& t) {
  return std::fma(s[0], t[0], std::fma(s[1], t[1], s[2] * t[2])) +
         2.0 * std::fma(s[3], t[3], std::fma(s[4], t[4], s[5] * t[5]));
}
inline Sym6 deviator(const Sym6& s) {
  const double m = trace(s) / 3.0;
  return {s[0] - m, s[1] - m, s[2] - m, s[3], s[4], s[5]};
}
/// von Mises equivalent stress sqrt(3/2 s:s) of the deviator.
inline double von_mises(const Sym6& s) {
  const Sym6 d = deviator(s);
  return std::sqrt(1.5 * ddot(d, d));
}
inline Mat3 to_mat(const Sym6& s) {
  return {{{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}}};
}
inline Sym6 to_sym(const Mat3& m) {
  return {m[0][0],
          m[1][1],
          m[2][2],
          0.5 * (m[0][1] + m[1][0]),
          0.5 * (m[1][2] + m[2][1]),
          0.5 * (m[2][0] + m[0][2])};
}
inline Mat3 matmul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return c;
}
inline Mat3 transpose(const Mat3& a) {
  Mat3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[i][j] = a[j][i];
  return t;
}
inline double det(const Mat3& a) {
  return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
         a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}
inline Mat3 inverse(const Mat3& a) {
  const double d = det(a);
  Mat3 r{};
  r[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) / d;
  r[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / d;
  r[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / d;
  r[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) / d;
  r[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / d;
  r[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / d;
  r[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) / d;
  r[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / d;
  r[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / d;
  return r;
}

/// Eigenvalues of the symmetric 3x3 matrix (a00 a11 a22 a01 a12 a02), ascending, in closed form
/// (the trigonometric solution of the characteristic cubic).
inline void symmetric3_eigenvalues(double a00, double a11, double a22, double a01, double a12,
                                   double a02, double (&out)[3]) {
  const double p1 = a01 * a01 + a12 * a12 + a02 * a02;
  const double q = (a00 + a11 + a22) / 3.0;
  const double p2 = (a00 - q) * (a00 - q) + (a11 - q) * (a11 - q) + (a22 - q) * (a22 - q) + 2 * p1;
  if (p2 <= 1e-30 * q * q || p2 == 0.0) {
    out[0] = out[1] = out[2] = q;
    return;
  }
  const double p = std::sqrt(p2 / 6.0);
  const double b00 = (a00 - q) / p, b11 = (a11 - q) / p, b22 = (a22 - q) / p;
  const double b01 = a01 / p, b12 = a12 / p, b02 = a02 / p;
  const double det =
      b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const double r = std::clamp(0.5 * det, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  out[2] = q + 2.0 * p * std::cos(phi);
  out[0] = q + 2.0 * p * std::cos(phi + 2.0943951023931957);
  out[1] = 3.0 * q - out[0] - out[2];
}

} // namespace crumple
