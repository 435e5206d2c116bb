#pragma once
/// The stress update of one-point solids, shared by hex8 and tet4: the objective rotation of
/// sigma^n (and of the law's tensor variables) by the Hughes-Winget increment of W, the law's
/// batched update to sigma^{n+1}, the internal energy increment V dt sigma^{n+1/2} : D, and
/// failure at the point's effective plastic strain.
#include "element/element_state.hpp"
#include "material/material.hpp"

namespace crumple::element {

/// A batch's kinematics as the update needs them: per lane D^{n+1/2} (Voigt), W^{n+1/2}
/// (xy, yz, zx), the mid-step volume, whether the lane has forces to compute (alive, positive
/// volume), and the energy an element deleted in this step gives back.
struct SolidPointBatch {
  const double (*d)[kLanes];
  const double (*w)[kLanes];
  const double* vol_mid;
  bool* ok;
  double* unapplied;
};

/// Updates stress and state of batch bt (lanes in use: `lanes`) over dt > 0; elements whose
/// point reaches `fail` (effective plastic strain variable `plastic`, -1 none) are marked
/// failed and lose their force (ok = false).
template <class Law>
void update_solid_points(const Law& law, int lanes, double dt, const SolidPointBatch& k,
                         ElementState& st, std::size_t bt, double* failed, double fail, int plastic,
                         ElementReduction& red) {
  const auto vars = law.state_variables();
  const int nsv = static_cast<int>(vars.size());
  double* stress = st.stress.batch(bt);
  double* state = nsv > 0 ? st.material.batch(bt) : nullptr;
  double s_n[6][kLanes], s_new[6][kLanes];
  double sv_n[kMaxStateVariables * kLanes];
  for (int q = 0; q < 6; ++q)
    for (int l = 0; l < kLanes; ++l) s_n[q][l] = stress[q * kLanes + l];
  for (int q = 0; q < nsv * kLanes; ++q) sv_n[q] = state[q];
  for (int l = 0; l < lanes; ++l) {
    if (!k.ok[l]) continue;
    const Mat3 rot = material::hughes_winget_rotation({k.w[0][l], k.w[1][l], k.w[2][l]}, dt);
    Sym6 s;
    for (int q = 0; q < 6; ++q) s[q] = s_n[q][l];
    material::rotate(rot, s);
    for (int q = 0; q < 6; ++q) s_n[q][l] = s[q];
    for (int j = 0; j < nsv; ++j) {
      if (!vars[j].tensor) continue;
      for (int q = 0; q < 6; ++q) s[q] = sv_n[(j + q) * kLanes + l];
      material::rotate(rot, s);
      for (int q = 0; q < 6; ++q) sv_n[(j + q) * kLanes + l] = s[q];
      j += 5;
    }
  }
  material::PointBatch pb;
  pb.count = lanes;
  pb.dt = dt;
  pb.d = k.d;
  pb.stress_n = s_n;
  pb.stress = s_new;
  pb.state_n = sv_n;
  pb.state = state;
  law.update(pb);
  for (int l = 0; l < lanes; ++l) {
    if (!k.ok[l]) continue;
    Sym6 mid, d;
    for (int q = 0; q < 6; ++q) {
      mid[q] = 0.5 * (s_n[q][l] + s_new[q][l]);
      d[q] = k.d[q][l];
    }
    red.d_internal += k.vol_mid[l] * dt * ddot(mid, d);
    for (int q = 0; q < 6; ++q) stress[q * kLanes + l] = s_new[q][l];
    if (failed) {
      Sym6 sn;
      for (int q = 0; q < 6; ++q) sn[q] = s_n[q][l];
      k.unapplied[l] = k.vol_mid[l] * dt * (ddot(mid, d) - 0.5 * ddot(sn, d));
    }
  }
  // Failure at the point's effective plastic strain: the element is deleted now, before its
  // force at t^{n+1} acts; the nodes received only its force at t^n over the first half step.
  if (failed && fail > 0.0 && plastic >= 0)
    for (int l = 0; l < lanes; ++l)
      if (k.ok[l] && state[plastic * kLanes + l] >= fail) {
        failed[l] = 1.0;
        ++red.failed;
        k.ok[l] = false;
        red.d_internal -= k.unapplied[l];
      }
}

} // namespace crumple::element
