/// Tied contacts in the time loop (*CONTACT_TIED_*, *CONTACT_SPOTWELD).
///
/// Constraint ties: a slave node s moves with its point of a master segment, v_s = sum_i w_i v_i
/// (and, with rotations, w_s = sum_i w_i w_i, v_s += w_s x r for a kept offset r). Its force
/// and mass are carried by the segment's nodes, f_i += w_i f_s, m_i += w_i m_s (LS-DYNA's
/// constraint ties), which keeps the linear momentum exactly: sum_i (m_i + w_i m_s) dv_i =
/// h (sum_i f_i + f_s).
/// Penalty ties (_OFFSET): a spring k (the master segment's contact stiffness) pulls the slave
/// to its point, offset by the initial gap along the segment's current normal.
#include "contact/tied.hpp"
#include "solver/explicit_solver.hpp"

#include <algorithm>
#include <cmath>

namespace crumple::solver {
namespace {

bool constraint(const TieSetup& t) {
  return t.kind != model::ContactInterface::Tie::Offset;
}

Vec3 at(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z,
        std::size_t i) {
  return {x[i], y[i], z[i]};
}

/// The slave's offset from its master point, x_s - sum_i w_i x_i (now).
Vec3 tie_offset(const NodalState& n, const contact::TiedNode& tn) {
  Vec3 r = at(n.x, n.y, n.z, tn.slave);
  for (int c = 0; c < 4; ++c) r = r - tn.weight[c] * at(n.x, n.y, n.z, tn.master[c]);
  return r;
}

} // namespace

bool Solver::tie_rotates(const TieSetup& t, const contact::TiedNode& tn) const {
  const auto& n = state_.nodes;
  if (!t.rotations || !n.has_rotations() || n.inertia[tn.slave] <= 0.0) return false;
  for (const auto m : tn.master)
    if (n.inertia[m] <= 0.0) return false;
  return true;
}

void Solver::setup_ties() {
  auto& n = state_.nodes;
  const std::size_t nn = n.x.size();
  tied_slave_.assign(nn, 0);
  bool any = false;
  for (const auto& t : setup_.ties)
    if (constraint(t) && !t.nodes.empty()) any = true;
  if (!any) return;
  tie_mass_.assign(nn, 0.0);
  if (n.has_rotations()) tie_inertia_.assign(nn, 0.0);
  std::vector<char> master(nn, 0);
  for (const auto& t : setup_.ties) {
    if (!constraint(t)) continue;
    for (const auto& tn : t.nodes) {
      tied_slave_[tn.slave] = 1;
      const bool rot = tie_rotates(t, tn);
      const Vec3 r = rot ? tie_offset(n, tn) : Vec3{};
      for (int c = 0; c < 4; ++c) {
        const auto m = tn.master[c];
        master[m] = 1;
        tie_mass_[m] += tn.weight[c] * n.mass[tn.slave];
        if (rot)
          tie_inertia_[m] += tn.weight[c] * (n.inertia[tn.slave] + n.mass[tn.slave] * dot(r, r));
      }
    }
  }
  for (std::size_t i = 0; i < nn; ++i)
    if (master[i]) tie_masters_.push_back(static_cast<Index>(i));
  tie_load_.assign(6 * tie_masters_.size(), 0.0);
  tie_slot_of_.assign(nn, -1);
  for (std::size_t j = 0; j < tie_masters_.size(); ++j)
    tie_slot_of_[tie_masters_[j]] = static_cast<std::int32_t>(j);
  // Per tied node: whether its rotations are tied, and its masters' places in tie_masters_.
  for (const auto& t : setup_.ties)
    if (constraint(t))
      for (const auto& tn : t.nodes) {
        tie_rotates_.push_back(tie_rotates(t, tn) ? 1 : 0);
        for (const auto m : tn.master) tie_slot_.push_back(tie_slot_of_[m]);
      }
  // Per master and component: 1 / (m + m_tied) and 1 / m (0 for no mass).
  tie_master_inverse_.assign(12 * tie_masters_.size(), 0.0);
  for (std::size_t k = 0; k < tie_masters_.size(); ++k)
    for (int c = 0; c < (n.has_rotations() ? 6 : 3); ++c) {
      const Index i = tie_masters_[k];
      const double m = inertia_component(n, c, i), extra = tie_extra_inertia(i, c);
      if (m + extra <= 0.0) continue;
      tie_master_inverse_[12 * k + 2 * c] = 1.0 / (m + extra);
      tie_master_inverse_[12 * k + 2 * c + 1] = m > 0.0 ? 1.0 / m : 0.0;
    }
}

double Solver::tie_extra_inertia(std::size_t i, int c) const {
  if (tie_mass_.empty()) return 0.0;
  if (c < 3) return tie_mass_[i];
  return tie_inertia_.empty() ? 0.0 : tie_inertia_[i];
}

void Solver::carry_tied_loads(double h) {
  if (tie_masters_.empty() || h == 0.0) return;
  auto& n = state_.nodes;
  const bool rotations = n.has_rotations();
  std::fill(tie_load_.begin(), tie_load_.end(), 0.0);
  std::size_t k = 0; // the tied nodes of all constraint ties, in order
  for (const auto& t : setup_.ties) {
    if (!constraint(t)) continue;
    for (const auto& tn : t.nodes) {
      const std::size_t s = tn.slave;
      const Vec3 f{n.fix[s] + n.fex[s] + n.fcx[s], n.fiy[s] + n.fey[s] + n.fcy[s],
                   n.fiz[s] + n.fez[s] + n.fcz[s]};
      const bool rot = tie_rotates_[k] != 0;
      Vec3 mo{};
      if (rot)
        mo = Vec3{n.mix[s] + n.mex[s], n.miy[s] + n.mey[s], n.miz[s] + n.mez[s]} +
             cross(tie_offset(n, tn), f);
      for (int c = 0; c < 4; ++c) {
        double* l = &tie_load_[6 * static_cast<std::size_t>(tie_slot_[4 * k + c])];
        for (int d = 0; d < 3; ++d) l[d] += tn.weight[c] * f[d];
        if (rot)
          for (int d = 0; d < 3; ++d) l[3 + d] += tn.weight[c] * mo[d];
      }
      ++k;
    }
  }
  // kick_free gave each master v += h f / m: make it v += h (f + f_tied) / (m + m_tied), with
  // the inverses of both masses kept from the start (they do not change).
  const double* fi[6] = {n.fix.data(), n.fiy.data(), n.fiz.data(),
                         n.mix.data(), n.miy.data(), n.miz.data()};
  const double* fo[6] = {n.fex.data(), n.fey.data(), n.fez.data(),
                         n.mex.data(), n.mey.data(), n.mez.data()};
  const double* fc[3] = {n.fcx.data(), n.fcy.data(), n.fcz.data()};
  double* v[6] = {n.vx.data(), n.vy.data(), n.vz.data(), n.wx.data(), n.wy.data(), n.wz.data()};
  const int components = rotations ? 6 : 3;
  for (std::size_t j = 0; j < tie_masters_.size(); ++j) {
    const Index i = tie_masters_[j];
    const double* l = &tie_load_[6 * j];
    const double* inv = &tie_master_inverse_[12 * j];
    for (int c = 0; c < components; ++c) {
      if (inv[2 * c] == 0.0) continue; // no mass at all
      const double f = fi[c][i] + fo[c][i] + (c < 3 ? fc[c][i] : 0.0);
      v[c][i] += h * ((f + l[c]) * inv[2 * c] - f * inv[2 * c + 1]);
    }
  }
}

double Solver::tied_load(std::size_t i, int c) const {
  if (tie_slot_of_.empty() || tie_slot_of_[i] < 0) return 0.0;
  return tie_load_[6 * static_cast<std::size_t>(tie_slot_of_[i]) + c];
}

void Solver::move_tied_slaves() {
  if (tie_masters_.empty()) return;
  auto& n = state_.nodes;
  for (const auto& t : setup_.ties) {
    if (!constraint(t)) continue;
    for (const auto& tn : t.nodes) {
      const std::size_t s = tn.slave;
      Vec3 v{}, w{};
      for (int c = 0; c < 4; ++c) v = v + tn.weight[c] * at(n.vx, n.vy, n.vz, tn.master[c]);
      if (tie_rotates(t, tn)) {
        for (int c = 0; c < 4; ++c) w = w + tn.weight[c] * at(n.wx, n.wy, n.wz, tn.master[c]);
        const Vec3 r = tie_offset(n, tn);
        v = v + cross(w, r);
        n.wx[s] = w[0];
        n.wy[s] = w[1];
        n.wz[s] = w[2];
      }
      n.vx[s] = v[0];
      n.vy[s] = v[1];
      n.vz[s] = v[2];
    }
  }
}

double Solver::apply_penalty_ties() {
  auto& n = state_.nodes;
  double stored = 0.0;
  using TB = model::ContactInterface::Tiebreak;
  for (std::size_t ti = 0; ti < setup_.ties.size(); ++ti) {
    const auto& t = setup_.ties[ti];
    if (constraint(t)) continue;
    const TB& tb = t.tiebreak;
    auto& failed = state_.tie_failed[ti];
    for (std::size_t k = 0; k < t.nodes.size(); ++k) {
      if (!failed.empty() && failed[k]) continue;
      const auto& tn = t.nodes[k];
      std::array<Vec3, 4> p;
      Vec3 xm{};
      for (int c = 0; c < 4; ++c) {
        p[c] = at(n.x, n.y, n.z, tn.master[c]);
        xm = xm + tn.weight[c] * p[c];
      }
      const Vec3 normal = contact::segment_normal_at(p, tn.xi, tn.eta);
      const Vec3 d = at(n.x, n.y, n.z, tn.slave) - xm - tn.gap * normal;
      const double kk = t.stiffness[k];
      if (tb.kind != TB::Kind::None) {
        // The tie's force split into its opening along the segment's normal (towards the side
        // the node started on; the normal's side at no gap) and across it.
        const double dn = dot(d, normal);
        const double open = tn.gap < 0.0 ? -dn : dn;
        const double fn = kk * std::max(open, 0.0), fs = kk * norm(d - dn * normal);
        const double a = tb.kind == TB::Kind::Stress ? t.area[k] : 1.0;
        double g = 0.0;
        if (tb.normal > 0.0) g += std::pow(fn / (a * tb.normal), tb.n_exp);
        if (tb.shear > 0.0) g += std::pow(fs / (a * tb.shear), tb.s_exp);
        if (g >= 1.0) {
          // It lets go: its spring's energy is spent, and the node takes part in the contact.
          failed[k] = 1;
          state_.tie_released += 0.5 * kk * dot(d, d);
          state_.contacts[t.contact][0].removed_slave[t.contact_slot[k]] = 0;
          continue;
        }
      }
      const Vec3 f = -kk * d;
      stored += 0.5 * kk * dot(d, d);
      n.fcx[tn.slave] += f[0];
      n.fcy[tn.slave] += f[1];
      n.fcz[tn.slave] += f[2];
      for (int c = 0; c < 4; ++c) {
        n.fcx[tn.master[c]] -= tn.weight[c] * f[0];
        n.fcy[tn.master[c]] -= tn.weight[c] * f[1];
        n.fcz[tn.master[c]] -= tn.weight[c] * f[2];
      }
    }
  }
  return stored;
}

} // namespace crumple::solver
