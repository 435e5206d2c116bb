#include "core/source.hpp"

#include <fstream>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace crumple {
namespace {

struct Entry {
  std::string name;
  bool on_disk = false;
  std::shared_ptr<const std::string> text; ///< of a deck in memory
};

/// The process's file names, append-only: an entry, once made, never moves or changes.
class Table {
public:
  Table() { entries_.push_back(std::make_unique<Entry>()); }

  std::uint32_t intern(std::string_view name, bool on_disk,
                       std::shared_ptr<const std::string> text = nullptr) {
    std::lock_guard lock(mutex_);
    std::string key(name);
    key += on_disk ? 'd' : 'm';
    const auto [it, inserted] = index_.try_emplace(std::move(key), 0);
    if (inserted) {
      it->second = static_cast<std::uint32_t>(entries_.size());
      entries_.push_back(std::make_unique<Entry>(Entry{std::string(name), on_disk, nullptr}));
    }
    if (text) entries_[it->second]->text = std::move(text);
    return it->second;
  }

  const std::string& name(std::uint32_t i) {
    std::lock_guard lock(mutex_);
    return entries_.at(i)->name;
  }

  /// Whether the entry is on disk, and the text of one in memory.
  std::pair<bool, std::shared_ptr<const std::string>> source(std::uint32_t i) {
    std::lock_guard lock(mutex_);
    return {entries_.at(i)->on_disk, entries_.at(i)->text};
  }

private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<Entry>> entries_;
  std::unordered_map<std::string, std::uint32_t> index_;
};

Table& table() {
  static Table t;
  return t;
}

} // namespace

SourceFile SourceFile::on_disk(std::string_view path) {
  return SourceFile(table().intern(path, true));
}

SourceFile SourceFile::in_memory(std::string_view name, std::shared_ptr<const std::string> text) {
  return SourceFile(table().intern(name, false, std::move(text)));
}

const std::string& SourceFile::name() const {
  return table().name(index_);
}

std::string SourceFile::line_text(int line) const {
  if (index_ == 0 || line <= 0) return {};
  const auto [on_disk, text] = table().source(index_);
  std::string out;
  if (on_disk) {
    std::ifstream in(name(), std::ios::binary);
    for (int i = 0; i < line && std::getline(in, out);) ++i;
    if (!in) return {};
  } else if (text) {
    std::size_t start = 0;
    for (int i = 1; i < line; ++i) {
      start = text->find('\n', start);
      if (start == std::string::npos) return {};
      ++start;
    }
    if (start >= text->size()) return {};
    out = text->substr(start, text->find('\n', start) - start);
  }
  return std::string(card_text(out));
}

SourcePos::SourcePos(const SourceLine& where)
    : file(where.file), line(where.line), card(where.file.line_text(where.line)) {}

} // namespace crumple
