#pragma once
/// Element-batched structure-of-arrays storage: elements in batches of kLanes, so that a kernel
/// can later run one batch per SIMD register. A lane's value depends on that lane's element only;
/// the padded lanes of a block's last batch hold initial values and are never computed.
#include <cstddef>
#include <span>
#include <vector>

namespace crumple {

/// Elements (or integration points) per batch.
inline constexpr int kLanes = 8;

/// Number of batches of kLanes that hold `count` elements.
constexpr std::size_t batch_count(std::size_t count) {
  return (count + kLanes - 1) / kLanes;
}

/// Per-element values of `width` components: component c of element e is stored at
/// data[(e / kLanes) * width * kLanes + c * kLanes + e % kLanes].
class BatchedArray {
public:
  BatchedArray() = default;
  /// `count` elements, component c starting at initial[c] (zero where initial is shorter).
  BatchedArray(std::size_t count, int width, std::span<const double> initial = {})
      : count_(count), width_(width),
        data_(batch_count(count) * static_cast<std::size_t>(width) * kLanes, 0.0) {
    for (std::size_t b = 0; b < batch_count(count); ++b)
      for (int c = 0; c < width && c < static_cast<int>(initial.size()); ++c)
        for (int l = 0; l < kLanes; ++l) batch(b)[c * kLanes + l] = initial[c];
  }

  std::size_t size() const { return count_; }
  int width() const { return width_; }
  bool empty() const { return width_ == 0 || count_ == 0; }
  std::size_t batches() const { return batch_count(count_); }

  double& at(std::size_t e, int c) { return data_[index(e, c)]; }
  double at(std::size_t e, int c) const { return data_[index(e, c)]; }
  /// The width * kLanes values of batch b, component-major.
  double* batch(std::size_t b) {
    return data_.data() + b * static_cast<std::size_t>(width_) * kLanes;
  }
  const double* batch(std::size_t b) const {
    return data_.data() + b * static_cast<std::size_t>(width_) * kLanes;
  }
  const std::vector<double>& data() const { return data_; }
  std::vector<double>& data() { return data_; }
  friend bool operator==(const BatchedArray&, const BatchedArray&) = default;

private:
  std::size_t index(std::size_t e, int c) const {
    return (e / kLanes) * static_cast<std::size_t>(width_) * kLanes +
           static_cast<std::size_t>(c) * kLanes + e % kLanes;
  }
  std::size_t count_ = 0;
  int width_ = 0;
  std::vector<double> data_;
};

} // namespace crumple
