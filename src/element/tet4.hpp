#pragma once
/// Geometry of the four-node tetrahedron (solid ELFORM 10): linear shape functions, so the
/// strain is constant and there are no hourglass modes. Node order as LS-DYNA's: N1-N2-N3
/// counter-clockwise seen from N4 (positive volume).
#include "core/tensor.hpp"

#include <algorithm>
#include <cmath>

namespace crumple::element {

/// Volume and its derivatives b_a = dV/dx_a = V grad N_a (they sum to zero).
inline double tet4_volume_derivatives(const double x[4][3], double b[4][3]) {
  double e1[3], e2[3], e3[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = x[1][i] - x[0][i];
    e2[i] = x[2][i] - x[0][i];
    e3[i] = x[3][i] - x[0][i];
  }
  auto cross6 = [](const double a[3], const double c[3], double out[3]) {
    out[0] = (a[1] * c[2] - a[2] * c[1]) / 6.0;
    out[1] = (a[2] * c[0] - a[0] * c[2]) / 6.0;
    out[2] = (a[0] * c[1] - a[1] * c[0]) / 6.0;
  };
  cross6(e2, e3, b[1]);
  cross6(e3, e1, b[2]);
  cross6(e1, e2, b[3]);
  for (int i = 0; i < 3; ++i) b[0][i] = -(b[1][i] + b[2][i] + b[3][i]);
  return e1[0] * b[1][0] + e1[1] * b[1][1] + e1[2] * b[1][2];
}

inline double tet4_volume(const double x[4][3]) {
  double b[4][3];
  return tet4_volume_derivatives(x, b);
}

/// The length that sets a free tetrahedron's highest frequency under row-sum lumped mass:
/// omega_max^2 = (4 / rho) lambda_max(C) lambda_max(S), S = sum_a grad N_a grad N_a^T, exact
/// for the regular tetrahedron (and an upper bound otherwise), so omega_max = 2 c / L with
/// c = sqrt(lambda_max(C) / rho) and L = 1 / sqrt(lambda_max(S)).
inline double tet4_step_length(const double b[4][3], double vol) {
  double s[6] = {0, 0, 0, 0, 0, 0};
  for (int a = 0; a < 4; ++a) {
    s[0] += b[a][0] * b[a][0];
    s[1] += b[a][1] * b[a][1];
    s[2] += b[a][2] * b[a][2];
    s[3] += b[a][0] * b[a][1];
    s[4] += b[a][1] * b[a][2];
    s[5] += b[a][0] * b[a][2];
  }
  double eig[3];
  symmetric3_eigenvalues(s[0], s[1], s[2], s[3], s[4], s[5], eig);
  const double lmax = eig[2];
  return vol / std::sqrt(lmax); // b = V grad N: lambda(S) = lambda(b b^T) / V^2
}

} // namespace crumple::element
