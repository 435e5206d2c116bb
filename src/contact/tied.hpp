#pragma once
/// Tied contact at t = 0: each slave node finds the master segment it lies on (within a
/// tolerance normal to the segment) and keeps that point for the whole run. The solver then
/// moves the node with the point (constraint-based ties) or pulls it there with a penalty
/// spring (_OFFSET). Geometry only; no state.
#include "contact/surface.hpp"
#include "core/tensor.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace crumple::contact {

/// A slave node and the point of a master segment it is tied to.
struct TiedNode {
  std::int32_t slave = 0;
  std::size_t segment = 0;              ///< position in the master segments given to find_ties
  std::array<std::int32_t, 4> master{}; ///< the segment's nodes (a triangle repeats node 3)
  std::array<double, 4> weight{};       ///< shape functions at the tied point (they sum to 1)
  double xi = 0, eta = 0;
  double gap = 0; ///< signed distance from the segment at t = 0, along its normal
};

/// The outcome of the search: the tied nodes in the order of `slaves`, and the slave nodes
/// left free with the distance to their nearest segment (or -1 when none projects onto one).
struct TieSearch {
  std::vector<TiedNode> tied;
  std::vector<std::int32_t> untied;
  std::vector<double> untied_distance;
};

/// Ties each slave node to the segment it projects onto (inside it, up to a small tolerance)
/// with the smallest |gap|, if |gap| <= tolerance(slave position k, segment). Slave nodes that
/// are nodes of a master segment are connected already and are skipped (neither tied nor in
/// `untied`). Candidate segments come from a uniform grid of their inflated bounding boxes.
TieSearch find_ties(std::span<const std::int32_t> slaves, std::span<const Segment> segments,
                    std::span<const double> x, std::span<const double> y, std::span<const double> z,
                    const std::function<double(std::size_t, std::size_t)>& tolerance,
                    double max_tolerance);

/// Unit normal of a segment at (xi, eta): dx/dxi x dx/deta, normalized.
Vec3 segment_normal_at(const std::array<Vec3, 4>& p, double xi, double eta);

} // namespace crumple::contact
