#pragma once
/// A 64-bit hash: the deck's fingerprint in a restart dump and the dump's checksum. It takes
/// eight bytes a step (a multiply and a shift each), so that hashing a deck or a state of
/// hundreds of megabytes costs a small part of reading or writing it.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace crumple {

/// The hash of `size` bytes, continuing from `hash`. Not cryptographic: it tells a damaged or
/// foreign file from the one expected.
inline std::uint64_t hash64(const void* data, std::size_t size,
                            std::uint64_t hash = 0xcbf29ce484222325ull) {
  constexpr std::uint64_t k = 0x9e3779b97f4a7c15ull;
  const auto* p = static_cast<const unsigned char*>(data);
  const auto mix = [&](std::uint64_t w) {
    hash = (hash ^ w) * k;
    hash ^= hash >> 29;
  };
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    mix(w);
  }
  if (i < size) {
    std::uint64_t w = 0;
    std::memcpy(&w, p + i, size - i);
    mix(w ^ (static_cast<std::uint64_t>(size - i) << 56));
  }
  return hash;
}

} // namespace crumple
