#include "model/id_index.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace crumple::model {

IdIndex::IdIndex(std::span<const Id> ids) {
  if (ids.size() >= std::size_t{1} << 32)
    throw std::length_error("more than 2^32 entities of one kind");
  if (std::is_sorted(ids.begin(), ids.end())) { // as decks mostly number them
    sorted_.assign(ids.begin(), ids.end());
    where_.resize(ids.size());
    std::iota(where_.begin(), where_.end(), std::uint32_t{0});
    return;
  }
  std::vector<std::pair<Id, std::uint32_t>> pairs(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) pairs[k] = {ids[k], static_cast<std::uint32_t>(k)};
  std::sort(pairs.begin(), pairs.end()); // by id, then deck order
  sorted_.resize(ids.size());
  where_.resize(ids.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    sorted_[k] = pairs[k].first;
    where_[k] = pairs[k].second;
  }
}

std::ptrdiff_t find_sorted(std::span<const Id> sorted, Id id) {
  if (sorted.empty()) return -1;
  const Id guess = id - sorted.front();
  if (guess >= 0 && guess < static_cast<Id>(sorted.size()) &&
      sorted[static_cast<std::size_t>(guess)] == id)
    return static_cast<std::ptrdiff_t>(guess);
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), id);
  return it != sorted.end() && *it == id ? it - sorted.begin() : -1;
}

std::size_t IdIndex::find(Id id) const {
  const std::ptrdiff_t k = find_sorted(sorted_, id);
  return k < 0 ? npos : where_[static_cast<std::size_t>(k)];
}

std::optional<std::pair<std::size_t, std::size_t>> IdIndex::first_repeat() const {
  std::optional<std::pair<std::size_t, std::size_t>> best;
  for (std::size_t k = 1; k < sorted_.size(); ++k)
    if (sorted_[k] == sorted_[k - 1] && (!best || where_[k] < best->second)) {
      // The run of this id starts at its first definition (pairs sort by deck order).
      std::size_t first = k - 1;
      while (first > 0 && sorted_[first - 1] == sorted_[k]) --first;
      best = std::pair<std::size_t, std::size_t>{where_[first], where_[k]};
    }
  return best;
}

} // namespace crumple::model
