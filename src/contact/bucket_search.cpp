#include "contact/bucket_search.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace crumple::contact {

namespace {

/// The axis-aligned box of a segment's nodes, grown by `margin` on every side. The search and
/// the brute-force reference both use this, so that their lists agree exactly.
inline void inflated_box(const NodalPositions& p, const Segment& s, double margin, double lo[3],
                         double hi[3]) {
  const std::span<const double> c[3] = {p.x, p.y, p.z};
  for (int d = 0; d < 3; ++d) {
    double a = c[d][s.n[0]], b = a;
    for (int i = 1; i < 4; ++i) {
      const double v = c[d][s.n[i]];
      a = std::min(a, v);
      b = std::max(b, v);
    }
    lo[d] = a - margin;
    hi[d] = b + margin;
  }
}

inline bool box_contains(const double lo[3], const double hi[3], double x, double y, double z) {
  return lo[0] <= x && x <= hi[0] && lo[1] <= y && y <= hi[1] && lo[2] <= z && z <= hi[2];
}

inline bool has_node(const std::array<std::int32_t, 4>& n, std::int32_t q) {
  return n[0] == q || n[1] == q || n[2] == q || n[3] == q;
}

/// Budgets per segment: blocks in the dense index (the bounding box of a sparse scene is mostly
/// empty), (cell, segment) entries (a few segments much larger than the cell would otherwise
/// fill the grid) and cells in the occupied blocks (scattered small segments would otherwise each
/// open blocks of their own).
constexpr double max_blocks_per_segment = 2.0;
constexpr double max_dense_cells_per_segment = 2.0;
constexpr std::int64_t max_entries_per_segment = 16;
constexpr std::size_t max_cells_per_segment = 32;
/// Cell edge over the mean largest edge of the inflated boxes: balances the entries per segment
/// against the segments tested per query (on a plate, (1 + e/h)^2 against (h + e)^2 / s^2).
constexpr double cell_size_factor = 0.75;

} // namespace

BucketSearch::BucketSearch(double margin) : margin_(margin) {
  if (!(margin >= 0.0)) throw std::invalid_argument("BucketSearch: margin must be >= 0");
}

int BucketSearch::cell_of(double v, int d) const {
  // v >= lo_[d] for every value asked for, so truncation is floor; both steps are monotone in v,
  // hence a point inside a box always falls in one of the box's cells, also on cell boundaries.
  const int c = static_cast<int>((v - lo_[d]) * inv_h_);
  return std::min(c, dims_[d] - 1);
}

std::size_t BucketSearch::local_cell(int i, int j, int k) const {
  const int bx = block_bits_[0], by = block_bits_[1], bz = block_bits_[2];
  return static_cast<std::size_t>((i & ((1 << bx) - 1)) | (j & ((1 << by) - 1)) << bx |
                                  (k & ((1 << bz) - 1)) << (bx + by));
}

void BucketSearch::set_cell_size(double h) {
  const double n = static_cast<double>(boxes_.size());
  double ext[3], ext_max = 0.0;
  for (int d = 0; d < 3; ++d) {
    ext[d] = hi_[d] - lo_[d];
    ext_max = std::max(ext_max, ext[d]);
  }
  if (!(h > 0.0)) h = ext_max;
  if (!(h > 0.0)) h = 1.0;
  // Blocks in the dense index for cell size h (up to 4 cells per direction and block).
  const auto blocks = [&](double hh) {
    double b = 1.0;
    for (int d = 0; d < 3; ++d) b *= std::floor(std::floor(ext[d] / hh) / 4.0) + 1.0;
    return b;
  };
  // Every retry grows h by at least 1 %; h >= ext_max gives one block.
  const double max_blocks = std::max(max_blocks_per_segment * n, 1.0);
  for (int it = 0; blocks(h) > max_blocks; ++it)
    h = it < 100 ? h * std::max(1.01, std::cbrt(blocks(h) / max_blocks)) : ext_max;
  h_ = h;
  inv_h_ = 1.0 / h;
  double cells = 1.0;
  for (int d = 0; d < 3; ++d) {
    dims_[d] = static_cast<int>(ext[d] * inv_h_) + 1;
    cells *= dims_[d];
  }
  // All cells stored (blocks of one cell, no indirection) when that is cheap, as for a plate or
  // a solid; otherwise only the occupied blocks.
  dense_ = cells <= std::max(max_dense_cells_per_segment * n, 64.0);
  cells_per_block_ = 1;
  for (int d = 0; d < 3; ++d) {
    block_bits_[d] = dense_ || dims_[d] == 1 ? 0 : dims_[d] == 2 ? 1 : 2;
    block_dims_[d] = ((dims_[d] - 1) >> block_bits_[d]) + 1;
    cells_per_block_ <<= block_bits_[d];
  }
}

template <class F, class G>
void BucketSearch::for_each_cell(const SegmentBox& b, F&& f, G&& g) const {
  int c0[3], c1[3];
  for (int d = 0; d < 3; ++d) {
    c0[d] = cell_of(b.lo[d], d);
    c1[d] = cell_of(b.hi[d], d);
  }
  const int* bb = block_bits_;
  for (int k = c0[2]; k <= c1[2]; ++k)
    for (int j = c0[1]; j <= c1[1]; ++j) {
      const std::size_t row =
          (std::size_t(k >> bb[2]) * block_dims_[1] + (j >> bb[1])) * block_dims_[0];
      if constexpr (std::is_same_v<std::remove_cvref_t<F>, std::identity>)
        for (int i = c0[0]; i <= c1[0]; ++i) g(row + i); // dense: blocks are cells
      else
        for (int i = c0[0]; i <= c1[0]; ++i) g(f(row + (i >> bb[0])) + local_cell(i, j, k));
    }
}

bool BucketSearch::count_entries(double h) {
  set_cell_size(h);
  const std::size_t n = boxes_.size();
  const std::int64_t max_entries = max_entries_per_segment * static_cast<std::int64_t>(n);
  const std::size_t max_cells = std::max<std::size_t>(max_cells_per_segment * n, 64);
  const std::size_t num_blocks = std::size_t(block_dims_[0]) * block_dims_[1] * block_dims_[2];
  if (dense_) {
    cell_offset_.assign(num_blocks, 0);
  } else {
    block_index_.assign(num_blocks, -1);
    cell_offset_.clear();
  }
  std::int64_t total = 0;
  // Blocks are numbered in order of first touch, walking the segments in order.
  const auto open_block = [&](std::size_t block) {
    std::int32_t& id = block_index_[block];
    if (id < 0) {
      id = static_cast<std::int32_t>(cell_offset_.size() / cells_per_block_);
      cell_offset_.resize(cell_offset_.size() + cells_per_block_, 0);
    }
    return std::size_t(id) * cells_per_block_;
  };
  for (const SegmentBox& b : boxes_) {
    std::int64_t e = 1;
    for (int d = 0; d < 3; ++d) e *= cell_of(b.hi[d], d) - cell_of(b.lo[d], d) + 1;
    if ((total += e) > max_entries) return false;
    const auto count = [&](std::size_t c) { ++cell_offset_[c]; };
    if (dense_)
      for_each_cell(b, std::identity{}, count);
    else
      for_each_cell(b, open_block, count);
    if (cell_offset_.size() > max_cells) return false;
  }
  return true;
}

std::vector<double> BucketSearch::reference() const {
  std::vector<double> r(3 * tracked_.size());
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    r[3 * i] = x0_[i];
    r[3 * i + 1] = y0_[i];
    r[3 * i + 2] = z0_[i];
  }
  return r;
}

void BucketSearch::resort(std::span<const double> reference, std::span<const Segment> segs,
                          std::span<const std::int32_t> query_nodes, std::size_t sorts) {
  if (sorts_ == 0 || reference.size() != 3 * tracked_.size())
    throw std::logic_error("BucketSearch::resort: not the reference of this search");
  std::int32_t max_node = -1;
  for (const std::int32_t v : tracked_) max_node = std::max(max_node, v);
  std::vector<double> x(max_node + 1, 0.0), y(max_node + 1, 0.0), z(max_node + 1, 0.0);
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    x[tracked_[i]] = reference[3 * i];
    y[tracked_[i]] = reference[3 * i + 1];
    z[tracked_[i]] = reference[3 * i + 2];
  }
  sort(NodalPositions{x, y, z}, segs, query_nodes);
  sorts_ = sorts;
}

void BucketSearch::sort(const NodalPositions& p, std::span<const Segment> segs,
                        std::span<const std::int32_t> query_nodes) {
  ++sorts_;
  // Nodes to watch for needs_sort(), in order of first appearance, with their positions now.
  std::int32_t min_node = 0, max_node = -1;
  const auto extend = [&](std::int32_t v) {
    min_node = std::min(min_node, v);
    max_node = std::max(max_node, v);
  };
  for (const Segment& s : segs)
    for (const std::int32_t v : s.n) extend(v);
  for (const std::int32_t q : query_nodes) extend(q);
  if (min_node < 0 ||
      static_cast<std::size_t>(max_node + 1) > std::min({p.x.size(), p.y.size(), p.z.size()}))
    throw std::out_of_range("BucketSearch: node index " +
                            std::to_string(min_node < 0 ? min_node : max_node) +
                            " outside the nodal positions");
  if (mark_.size() < static_cast<std::size_t>(max_node) + 1) mark_.resize(max_node + 1, 0);
  tracked_.clear();
  const auto track = [&](std::int32_t v) {
    if (!mark_[v]) {
      mark_[v] = 1;
      tracked_.push_back(v);
    }
  };
  for (const Segment& s : segs)
    for (const std::int32_t v : s.n) track(v);
  for (const std::int32_t q : query_nodes) track(q);
  x0_.resize(tracked_.size());
  y0_.resize(tracked_.size());
  z0_.resize(tracked_.size());
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    const std::int32_t v = tracked_[i];
    mark_[v] = 0;
    x0_[i] = p.x[v];
    y0_[i] = p.y[v];
    z0_[i] = p.z[v];
  }

  cand_offset_.assign(query_nodes.size() + 1, 0);
  cand_list_.clear();
  cell_list_.clear();
  boxes_.resize(segs.size());
  if (segs.empty()) {
    cell_offset_.clear();
    h_ = inv_h_ = 0.0;
    return;
  }
  if (segs.size() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) / 16)
    throw std::length_error("BucketSearch: too many segments");

  for (int d = 0; d < 3; ++d) {
    lo_[d] = std::numeric_limits<double>::infinity();
    hi_[d] = -std::numeric_limits<double>::infinity();
  }
  double extent_sum = 0.0;
  for (std::size_t s = 0; s < segs.size(); ++s) {
    SegmentBox& b = boxes_[s];
    inflated_box(p, segs[s], margin_, b.lo, b.hi);
    b.n = segs[s].n;
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(b.lo[d]) || !std::isfinite(b.hi[d]))
        throw RunError("contact search: segment " + std::to_string(s) +
                       " has a node with a non-finite coordinate");
      lo_[d] = std::min(lo_[d], b.lo[d]);
      hi_[d] = std::max(hi_[d], b.hi[d]);
    }
    extent_sum += std::max({b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]});
  }

  // Counting sort of the (cell, segment) entries: count (growing the cells while over budget;
  // h >= the grid's extent gives one block and at most 8 entries per segment), running sum to
  // the end of each cell, then fill each cell from its end while walking the segments backwards,
  // so that every cell lists its segments in ascending order and cell_offset_[c] ends at the
  // start of cell c.
  double h = cell_size_factor * extent_sum / static_cast<double>(segs.size());
  while (!count_entries(h)) h = 1.5 * h_;
  const std::size_t num_cells = cell_offset_.size();
  std::int32_t end = 0;
  for (std::size_t c = 0; c < num_cells; ++c) cell_offset_[c] = end += cell_offset_[c];
  cell_offset_.push_back(end);
  cell_list_.resize(end);
  const auto block_base = [&](std::size_t block) {
    return std::size_t(block_index_[block]) * cells_per_block_;
  };
  for (std::size_t s = segs.size(); s-- > 0;) {
    const auto fill = [&](std::size_t c) {
      cell_list_[--cell_offset_[c]] = static_cast<std::int32_t>(s);
    };
    if (dense_)
      for_each_cell(boxes_[s], std::identity{}, fill);
    else
      for_each_cell(boxes_[s], block_base, fill);
  }

  // Each query node tests the segments of its own cell.
  for (std::size_t k = 0; k < query_nodes.size(); ++k) {
    cand_offset_[k] = static_cast<std::int32_t>(cand_list_.size());
    const std::int32_t q = query_nodes[k];
    const double x = p.x[q], y = p.y[q], z = p.z[q];
    if (!box_contains(lo_, hi_, x, y, z)) continue;
    const int i = cell_of(x, 0), j = cell_of(y, 1), l = cell_of(z, 2);
    const std::size_t block =
        (std::size_t(l >> block_bits_[2]) * block_dims_[1] + (j >> block_bits_[1])) *
            block_dims_[0] +
        (i >> block_bits_[0]);
    std::size_t c = block;
    if (!dense_) {
      const std::int32_t id = block_index_[block];
      if (id < 0) continue;
      c = std::size_t(id) * cells_per_block_ + local_cell(i, j, l);
    }
    for (std::int32_t t = cell_offset_[c]; t < cell_offset_[c + 1]; ++t) {
      const std::int32_t s = cell_list_[t];
      const SegmentBox& b = boxes_[s];
      if (box_contains(b.lo, b.hi, x, y, z) && !has_node(b.n, q)) cand_list_.push_back(s);
    }
  }
  if (cand_list_.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::length_error("BucketSearch: too many candidates");
  cand_offset_[query_nodes.size()] = static_cast<std::int32_t>(cand_list_.size());
}

bool BucketSearch::needs_sort(const NodalPositions& p) const {
  if (sorts_ == 0) return true;
  const double limit = 0.25 * margin_ * margin_; // (margin/2)^2
  const std::size_t n = tracked_.size();
  // Blocks of nodes without an early exit inside, so that the inner loop vectorizes.
  constexpr std::size_t block = 256;
  for (std::size_t i0 = 0; i0 < n; i0 += block) {
    const std::size_t i1 = std::min(n, i0 + block);
    double d2max = 0.0;
    for (std::size_t i = i0; i < i1; ++i) {
      const std::int32_t v = tracked_[i];
      const double dx = p.x[v] - x0_[i], dy = p.y[v] - y0_[i], dz = p.z[v] - z0_[i];
      d2max = std::max(d2max, dx * dx + dy * dy + dz * dz);
    }
    if (d2max > limit) return true;
  }
  return false;
}

std::vector<std::vector<std::int32_t>>
brute_force_candidates(const NodalPositions& p, std::span<const Segment> segs,
                       std::span<const std::int32_t> query_nodes, double margin) {
  std::vector<std::vector<std::int32_t>> out(query_nodes.size());
  std::vector<std::array<double, 6>> boxes(segs.size());
  for (std::size_t s = 0; s < segs.size(); ++s)
    inflated_box(p, segs[s], margin, boxes[s].data(), boxes[s].data() + 3);
  for (std::size_t k = 0; k < query_nodes.size(); ++k) {
    const std::int32_t q = query_nodes[k];
    for (std::size_t s = 0; s < segs.size(); ++s)
      if (box_contains(boxes[s].data(), boxes[s].data() + 3, p.x[q], p.y[q], p.z[q]) &&
          !has_node(segs[s].n, q))
        out[k].push_back(static_cast<std::int32_t>(s));
  }
  return out;
}

} // namespace crumple::contact
