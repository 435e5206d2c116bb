#include "contact/tied.hpp"

#include "contact/segment_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace crumple::contact {

Vec3 segment_normal_at(const std::array<Vec3, 4>& p, double xi, double eta) {
  const Vec3 dxi = 0.25 * ((1 - eta) * (p[1] - p[0]) + (1 + eta) * (p[2] - p[3]));
  const Vec3 deta = 0.25 * ((1 - xi) * (p[3] - p[0]) + (1 + xi) * (p[2] - p[1]));
  const Vec3 c = cross(dxi, deta);
  const double l = norm(c);
  return l > 0.0 ? (1.0 / l) * c : Vec3{0, 0, 0};
}

TieSearch find_ties(std::span<const std::int32_t> slaves, std::span<const Segment> segments,
                    std::span<const double> x, std::span<const double> y, std::span<const double> z,
                    const std::function<double(std::size_t, std::size_t)>& tolerance,
                    double max_tolerance) {
  TieSearch out;
  if (segments.empty()) {
    for (const auto s : slaves) {
      out.untied.push_back(s);
      out.untied_distance.push_back(-1.0);
    }
    return out;
  }
  auto point = [&](std::int32_t i) { return Vec3{x[i], y[i], z[i]}; };
  // Grid cell: the mean segment size (at least the tolerance), so that a segment's box spans
  // a few cells and a slave looks in one.
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  double size = 0.0;
  std::vector<std::array<Vec3, 2>> box(segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k) {
    Vec3 a = point(segments[k].n[0]), b = a;
    for (int c = 1; c < 4; ++c) {
      const Vec3 q = point(segments[k].n[c]);
      for (int d = 0; d < 3; ++d) {
        a[d] = std::min(a[d], q[d]);
        b[d] = std::max(b[d], q[d]);
      }
    }
    size += norm(b - a);
    for (int d = 0; d < 3; ++d) {
      a[d] -= max_tolerance;
      b[d] += max_tolerance;
      lo[d] = std::min(lo[d], a[d]);
    }
    box[k] = {a, b};
  }
  const double cell = std::max(size / static_cast<double>(segments.size()), 2.0 * max_tolerance);
  auto cell_of = [&](const Vec3& p, int d) {
    return static_cast<std::int64_t>(std::floor((p[d] - lo[d]) / cell));
  };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& [a, b] = box[k];
    for (auto i = cell_of(a, 0); i <= cell_of(b, 0); ++i)
      for (auto j = cell_of(a, 1); j <= cell_of(b, 1); ++j)
        for (auto l = cell_of(a, 2); l <= cell_of(b, 2); ++l) grid[key(i, j, l)].push_back(k);
  }
  std::unordered_set<std::int32_t> master_nodes;
  for (const auto& s : segments)
    for (const auto n : s.n) master_nodes.insert(n);

  for (std::size_t k = 0; k < slaves.size(); ++k) {
    const std::int32_t s = slaves[k];
    if (master_nodes.contains(s)) continue;
    const Vec3 p = point(s);
    TiedNode best;
    double best_abs = std::numeric_limits<double>::max();
    double nearest = -1.0;
    bool found = false;
    const auto it = grid.find(key(cell_of(p, 0), cell_of(p, 1), cell_of(p, 2)));
    if (it != grid.end())
      for (const std::size_t m : it->second) {
        const auto& [a, b] = box[m];
        if (p[0] < a[0] || p[0] > b[0] || p[1] < a[1] || p[1] > b[1] || p[2] < a[2] || p[2] > b[2])
          continue;
        SegmentPoints q;
        for (int c = 0; c < 4; ++c) q[c] = point(segments[m].n[c]);
        const Projection pr = project_on_segment(q, p);
        if (!pr.inside(1e-3)) continue;
        const double g = std::abs(pr.gap);
        if (nearest < 0.0 || g < nearest) nearest = g;
        if (g > tolerance(k, m) || g >= best_abs) continue;
        best_abs = g;
        found = true;
        best.slave = s;
        best.segment = m;
        best.master = segments[m].n;
        const double xi = std::clamp(pr.xi, -1.0, 1.0), eta = std::clamp(pr.eta, -1.0, 1.0);
        best.weight = segment_shape(xi, eta);
        best.xi = xi;
        best.eta = eta;
        best.gap = pr.gap;
      }
    if (found) {
      out.tied.push_back(best);
    } else {
      out.untied.push_back(s);
      out.untied_distance.push_back(nearest);
    }
  }
  return out;
}

} // namespace crumple::contact
