#pragma once
/// Restart dump files (d3dumpNN, runrsf): a run's complete state at one cycle, from which
/// `crumple run DECK --restart FILE` continues with bit-identical results.
///
/// Layout (little-endian, as the machines Crumple builds for): a 64-byte header (magic
/// "CRUMPLE-DUMP\n\0\0\0", format version, the hash of the deck, cycle, time and the sizes of
/// the two sections), the solver's State, the output files' positions, then a 64-bit checksum
/// (FNV-1a) of everything before it. The file is written under a temporary name, synced and
/// renamed, so that a dump is either complete or absent, even when the process is killed.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace crumple::io {

struct Dump {
  static constexpr std::uint32_t kVersion = 4;
  std::uint64_t deck_hash = 0; ///< model::Model::source_hash of the deck that made it
  std::int64_t cycle = 0;
  double time = 0.0;
  std::vector<char> state;   ///< solver::serialize of the State
  std::vector<char> outputs; ///< the recorder's checkpoint (file positions and schedules)
};

/// Writes `dump` to `path` atomically (temporary file, fsync, rename). Throws crumple::RunError
/// naming the file and the system's reason.
void write_dump(const std::filesystem::path& path, const Dump& dump);

/// Reads a dump. A missing, truncated or corrupt file, a file that is not a dump or one of
/// another format version throws crumple::InputError naming the file and what is wrong.
Dump read_dump(const std::filesystem::path& path);

} // namespace crumple::io
