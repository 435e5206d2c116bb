#include "io/output/dump_file.hpp"

#include "core/error.hpp"
#include "core/hash.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>

namespace crumple::io {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[16] = {'C', 'R', 'U', 'M', 'P',  'L', 'E', '-',
                             'D', 'U', 'M', 'P', '\n', 0,   0,   0};

/// The fixed header; its size is part of the format.
struct Header {
  char magic[16];
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t deck_hash;
  std::int64_t cycle;
  double time;
  std::uint64_t state_size;
  std::uint64_t outputs_size;
};
static_assert(sizeof(Header) == 64);

/// The checksum the file ends with: of the header and both sections.
std::uint64_t checksum(const Header& h, const std::vector<char>& state,
                       const std::vector<char>& outputs) {
  std::uint64_t sum = hash64(&h, sizeof h);
  sum = hash64(state.data(), state.size(), sum);
  return hash64(outputs.data(), outputs.size(), sum);
}

[[noreturn]] void fail(const fs::path& path, const char* action, int err) {
  throw RunError(
      fmt::format("cannot {} restart dump {}: {}", action, path.string(), std::strerror(err)));
}

void write_all(int fd, const fs::path& path, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail(path, "write", err);
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

} // namespace

void write_dump(const fs::path& path, const Dump& dump) {
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = Dump::kVersion;
  h.deck_hash = dump.deck_hash;
  h.cycle = dump.cycle;
  h.time = dump.time;
  h.state_size = dump.state.size();
  h.outputs_size = dump.outputs.size();
  const std::uint64_t sum = checksum(h, dump.state, dump.outputs);

  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(tmp, "create", errno);
  write_all(fd, tmp, &h, sizeof h);
  write_all(fd, tmp, dump.state.data(), dump.state.size());
  write_all(fd, tmp, dump.outputs.data(), dump.outputs.size());
  write_all(fd, tmp, &sum, sizeof sum);
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail(tmp, "sync", err);
  }
  if (::close(fd) != 0) fail(tmp, "close", errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail(path, "rename the temporary file to", errno);
}

Dump read_dump(const fs::path& path) {
  const auto bad = [&](const std::string& why) {
    return InputError(fmt::format("restart dump {}: {}", path.string(), why));
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw bad(std::string("cannot open it: ") + std::strerror(errno));
  Header h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h))
    throw bad("too short to be a restart dump (truncated?)");
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) throw bad("not a Crumple restart dump");
  if (h.version != Dump::kVersion)
    throw bad(
        fmt::format("format version {}, this Crumple reads version {}", h.version, Dump::kVersion));
  std::error_code ec;
  const std::uintmax_t file_size = fs::file_size(path, ec);
  const std::uint64_t expected = sizeof h + h.state_size + h.outputs_size + sizeof(std::uint64_t);
  if (ec || h.state_size > file_size || h.outputs_size > file_size || file_size != expected)
    throw bad(fmt::format("{} bytes where its header promises {}: the file is truncated or "
                          "damaged",
                          ec ? 0 : file_size, expected));
  Dump d;
  d.deck_hash = h.deck_hash;
  d.cycle = h.cycle;
  d.time = h.time;
  d.state.resize(h.state_size);
  d.outputs.resize(h.outputs_size);
  std::uint64_t stored = 0;
  in.read(d.state.data(), static_cast<std::streamsize>(d.state.size()));
  in.read(d.outputs.data(), static_cast<std::streamsize>(d.outputs.size()));
  in.read(reinterpret_cast<char*>(&stored), sizeof stored);
  if (!in) throw bad("cannot read it to the end (truncated?)");
  if (checksum(h, d.state, d.outputs) != stored)
    throw bad("checksum mismatch: the file is damaged");
  return d;
}

} // namespace crumple::io
