#pragma once
/// Entities by their deck id: built once from the ids in deck order, 12 bytes per entity, for
/// finding an id and the repeated ones (a hash map of a million ids takes four times the
/// memory and time).
#include "model/model.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace crumple::model {

/// The position of `id` in the ascending ids `sorted` (the first of equal ones' run need not
/// be the one found), or -1. Ids without gaps (1..n, or from an offset), as decks mostly number
/// them, are found at once at the place they would have; others by binary search.
std::ptrdiff_t find_sorted(std::span<const Id> sorted, Id id);

class IdIndex {
public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  IdIndex() = default;
  explicit IdIndex(std::span<const Id> ids);

  /// The position in deck order of (one entity with) `id`, or npos.
  std::size_t find(Id id) const;
  bool contains(Id id) const { return find(id) != npos; }
  std::size_t size() const { return sorted_.size(); }

  /// The first repetition in deck order: the positions of the first entity with a repeated id
  /// and of the earliest later one with that id, the later one as early as any repetition's.
  std::optional<std::pair<std::size_t, std::size_t>> first_repeat() const;

private:
  std::vector<Id> sorted_;           ///< the ids, ascending (a repeated id in deck order)
  std::vector<std::uint32_t> where_; ///< sorted_[k]'s position in deck order
};

} // namespace crumple::model
