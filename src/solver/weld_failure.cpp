// Failure of spot welds made rigid bodies (*CONSTRAINED_SPOTWELD, *CONSTRAINED_GENERALIZED_
// WELD_SPOT): checked once per cycle at the forces of t^{n+1}, before the velocities are
// synchronized. A failed weld lets its nodes go with the velocities they had with it: no jump
// of momentum or kinetic energy.
#include "material/material.hpp"
#include "solver/explicit_solver.hpp"

#include <algorithm>
#include <cmath>

namespace crumple::solver {

void Solver::setup_weld_failure() {
  for (std::size_t b = 0; b < rigid_.size(); ++b)
    if (rigid_[b].weld && rigid_[b].failure.any()) failing_welds_.push_back(b);
  // The elements around each node of the welds that fail by plastic strain, for the nodal value.
  const Mesh& mesh = setup_.mesh;
  std::vector<std::int32_t> slot_of(mesh.num_nodes(), -1);
  std::int32_t slots = 0;
  for (const std::size_t b : failing_welds_)
    if (rigid_[b].failure.ep < 1e20)
      for (const auto i : rigid_[b].nodes) slot_of[i] = slots++;
  if (slots == 0) return;
  weld_element_offset_.assign(static_cast<std::size_t>(slots) + 1, 0);
  for (const auto& blk : mesh.blocks)
    block_plastic_.push_back({material::state_index(blk.law, "plastic_strain"),
                              static_cast<int>(material::state_variables(blk.law).size()),
                              element::is_beam(blk.type) ? blk.beam.section.points()
                                                         : element::integration_points(
                                                               blk.type, blk.controls, blk.shell)});
  auto each = [&](auto&& fn) {
    for (std::size_t bi = 0; bi < mesh.blocks.size(); ++bi) {
      const auto& blk = mesh.blocks[bi];
      if (block_plastic_[bi][0] < 0) continue;
      const auto npe = static_cast<std::size_t>(blk.nodes_per_element());
      for (std::size_t k = 0; k < blk.conn.size(); ++k)
        if (const auto s = slot_of[blk.conn[k]]; s >= 0)
          fn(s, (static_cast<std::int64_t>(bi) << 32) | static_cast<std::int64_t>(k / npe));
    }
  };
  each([&](std::int32_t s, std::int64_t) { ++weld_element_offset_[s + 1]; });
  for (std::int32_t s = 0; s < slots; ++s) weld_element_offset_[s + 1] += weld_element_offset_[s];
  weld_elements_.resize(static_cast<std::size_t>(weld_element_offset_.back()));
  std::vector<std::int32_t> fill(weld_element_offset_.begin(), weld_element_offset_.end() - 1);
  each([&](std::int32_t s, std::int64_t owner) { weld_elements_[fill[s]++] = owner; });
}

double Solver::nodal_plastic_strain(std::size_t slot) const {
  double sum = 0.0;
  int count = 0;
  for (auto k = weld_element_offset_[slot]; k < weld_element_offset_[slot + 1]; ++k) {
    const auto bi = static_cast<std::size_t>(weld_elements_[k] >> 32);
    const auto e = static_cast<std::size_t>(weld_elements_[k] & 0xffffffff);
    if (element_failed(bi, e)) continue;
    const auto& bs = state_.blocks[bi];
    const auto [eps, nsv, np] = block_plastic_[bi];
    double mean = 0.0;
    for (int p = 0; p < np; ++p) mean += bs.material.at(e, p * nsv + eps);
    sum += mean / np;
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

void Solver::check_welds() {
  if (failing_welds_.empty()) return;
  const auto& n = state_.nodes;
  bool any = false;
  std::size_t slot = 0;
  for (const std::size_t b : failing_welds_) {
    const RigidBody& body = rigid_[b];
    RigidBody::State& st = state_.rigid_bodies[b];
    const auto& f = body.failure;
    const std::size_t first = slot;
    if (f.ep < 1e20) slot += body.nodes.size();
    if (st.failed()) continue;
    bool fail = state_.time >= f.tf;
    if (!fail && f.by_force()) {
      const auto [fn, fs] = body.weld_force(st, n);
      double g = 0.0;
      if (f.sn > 0.0) g += std::pow(std::max(fn, 0.0) / f.sn, f.n);
      if (f.ss > 0.0) g += std::pow(fs / f.ss, f.m);
      fail = g >= 1.0;
    }
    for (std::size_t k = first; k < slot && !fail; ++k) fail = nodal_plastic_strain(k) >= f.ep;
    if (fail) {
      st.failed_at = state_.time;
      any = true;
    }
  }
  if (any) mark_rigid_nodes();
}

void Solver::mark_rigid_nodes() {
  rigid_node_.assign(state_.nodes.x.size(), 0);
  for (std::size_t b = 0; b < rigid_.size(); ++b)
    if (!state_.rigid_bodies[b].failed())
      for (const auto i : rigid_[b].nodes) rigid_node_[i] = 1;
}

} // namespace crumple::solver
