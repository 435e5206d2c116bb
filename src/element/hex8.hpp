#pragma once
/// Eight-node hexahedron with one-point integration (Flanagan & Belytschko, IJNME 17, 1981).
/// Node order as LS-DYNA *ELEMENT_SOLID: 1-2-3-4 bottom face, 5-6-7-8 above them.
/// Kernels work on fixed-size stack arrays; nothing here allocates.
#include <cmath>

namespace crumple::element {

/// Natural coordinates of the eight nodes.
inline constexpr double hex8_xi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                         {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

/// Hourglass base vectors Gamma_a (a = 1..4): eta*zeta, zeta*xi, xi*eta, xi*eta*zeta.
inline constexpr double hex8_gamma[4][8] = {{1, 1, -1, -1, -1, -1, 1, 1},
                                            {1, -1, -1, 1, -1, 1, 1, -1},
                                            {1, -1, 1, -1, 1, -1, 1, -1},
                                            {-1, 1, -1, 1, 1, -1, 1, -1}};

/// Volume derivatives b_iI = dV/dx_iI in closed form (F&B 1981, eq. 79) and the exact volume
/// V = (1/3) sum_I x_iI b_iI of the trilinear hexahedron. Returns V.
double hex8_volume_derivatives(const double x[8][3], double b[8][3]);

/// Exact volume of the trilinear hexahedron.
double hex8_volume(const double x[8][3]);

/// det J of the trilinear map at the eight 2x2x2 Gauss points; the smallest is returned.
/// A value <= 0 means the element is inverted or degenerate.
double hex8_min_gauss_jacobian(const double x[8][3]);

/// Largest face area (for the characteristic length L = V / A_max).
double hex8_max_face_area(const double x[8][3]);

/// Centre-point gradient operator B_ai = dN_a/dx_i at (0,0,0) (LS-DYNA ELFORM 1); returns
/// 8 det J(0). Like b / V it reproduces every linear field exactly (sum_a x_ja B_ai = delta_ij,
/// sum_a B_ai = 0), so strain rates of linear fields and of rigid rotation increments on the
/// mid-step configuration are exact, at a third of the cost of the volume derivatives. The
/// internal force uses b = dV/dx instead, which also balances constant stress at every node.
inline double hex8_center_gradient(const double x[8][3], double bm[8][3]) {
  // J_ik = dx_i/dxi_k = sum_a x_ai xi_ak / 8
  double j[3][3];
  for (int i = 0; i < 3; ++i) {
    const double x0 = x[0][i], x1 = x[1][i], x2 = x[2][i], x3 = x[3][i];
    const double x4 = x[4][i], x5 = x[5][i], x6 = x[6][i], x7 = x[7][i];
    j[i][0] = (x1 - x0) + (x2 - x3) + (x5 - x4) + (x6 - x7);
    j[i][1] = (x2 - x1) + (x3 - x0) + (x6 - x5) + (x7 - x4);
    j[i][2] = (x4 - x0) + (x5 - x1) + (x6 - x2) + (x7 - x3);
  }
  const double c00 = j[1][1] * j[2][2] - j[1][2] * j[2][1];
  const double c01 = j[1][2] * j[2][0] - j[1][0] * j[2][2];
  const double c02 = j[1][0] * j[2][1] - j[1][1] * j[2][0];
  const double det = j[0][0] * c00 + j[0][1] * c01 + j[0][2] * c02; // 512 det J(0)
  const double inv = 1.0 / det;
  // (J^-1)_ki scaled by 8: cofactors over det of the unscaled sums.
  const double ji[3][3] = {{c00 * inv, (j[0][2] * j[2][1] - j[0][1] * j[2][2]) * inv,
                            (j[0][1] * j[1][2] - j[0][2] * j[1][1]) * inv},
                           {c01 * inv, (j[0][0] * j[2][2] - j[0][2] * j[2][0]) * inv,
                            (j[0][2] * j[1][0] - j[0][0] * j[1][2]) * inv},
                           {c02 * inv, (j[0][1] * j[2][0] - j[0][0] * j[2][1]) * inv,
                            (j[0][0] * j[1][1] - j[0][1] * j[1][0]) * inv}};
  // B_ai = sum_k (xi_ak / 8) (J^-1)_ki with J = sums / 8: the eighths cancel.
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i)
      bm[a][i] = std::fma(hex8_xi[a][0], ji[0][i],
                          std::fma(hex8_xi[a][1], ji[1][i], hex8_xi[a][2] * ji[2][i]));
  return det / 64.0;
}

/// Velocity gradient L_ij = sum_I v_iI B_jI with B = b / V (uniform gradient).
inline void hex8_velocity_gradient(const double v[8][3], const double b[8][3], double inv_vol,
                                   double l[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = v[0][i] * b[0][j];
      for (int a = 1; a < 8; ++a) s = std::fma(v[a][i], b[a][j], s);
      l[i][j] = s * inv_vol;
    }
}

/// F&B orthogonalized hourglass vectors gamma_aI = Gamma_aI - (sum_J Gamma_aJ x_iJ) B_iI,
/// orthogonal to every linear field, so rigid motion makes no hourglass force. With
/// `orthogonal` false the raw base vectors Gamma are returned (LS-DYNA IHQ 1).
inline void hex8_hourglass_vectors(const double x[8][3], const double b[8][3], double inv_vol,
                                   bool orthogonal, double g[4][8]) {
  for (int m = 0; m < 4; ++m) {
    if (!orthogonal) {
      for (int a = 0; a < 8; ++a) g[m][a] = hex8_gamma[m][a];
      continue;
    }
    // h_i = sum_a Gamma_ma x_ai, the Gamma entries being +-1: signed sums.
    double h[3];
    for (int i = 0; i < 3; ++i) {
      const double x0 = x[0][i], x1 = x[1][i], x2 = x[2][i], x3 = x[3][i];
      const double x4 = x[4][i], x5 = x[5][i], x6 = x[6][i], x7 = x[7][i];
      switch (m) {
      case 0:
        h[i] = (x0 + x1 + x6 + x7) - (x2 + x3 + x4 + x5);
        break;
      case 1:
        h[i] = (x0 + x3 + x5 + x6) - (x1 + x2 + x4 + x7);
        break;
      case 2:
        h[i] = (x0 + x2 + x4 + x6) - (x1 + x3 + x5 + x7);
        break;
      default:
        h[i] = (x1 + x3 + x4 + x6) - (x0 + x2 + x5 + x7);
        break;
      }
    }
    const double hx = h[0], hy = h[1], hz = h[2];
    for (int a = 0; a < 8; ++a)
      g[m][a] =
          hex8_gamma[m][a] - inv_vol * std::fma(hx, b[a][0], std::fma(hy, b[a][1], hz * b[a][2]));
  }
}

} // namespace crumple::element
