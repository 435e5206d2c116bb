#pragma once
/// Where a card of a deck is: the file (a 4-byte handle to its interned name, so that a million
/// positions do not hold a million copies of a path), the line, and for messages the card.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace crumple {

/// A deck file's name, interned once per process, from which the text of one of its lines can
/// be had again: an error about an element found after reading echoes its card. A file on disk
/// is read again; a deck given as text in memory (tests, the fuzzer) keeps its text, the last
/// one given under its name.
class SourceFile {
public:
  SourceFile() = default; ///< no file: the name is empty
  /// The file at `path` on disk.
  static SourceFile on_disk(std::string_view path);
  /// A deck given as `text` and named `name`.
  static SourceFile in_memory(std::string_view name, std::shared_ptr<const std::string> text);

  const std::string& name() const;
  /// The text of line `line` (1-based), trailing blanks and carriage return removed; empty if
  /// the file cannot be read or is shorter.
  std::string line_text(int line) const;
  bool operator==(const SourceFile&) const = default;

private:
  explicit SourceFile(std::uint32_t index) : index_(index) {}
  std::uint32_t index_ = 0; ///< into the process's table of names; 0 is "no file"
};

/// A deck line as positions hold it: without its trailing blanks and carriage return (the
/// splitter cuts cards so, and a card read back for a message is cut the same way).
inline std::string_view card_text(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
  return line;
}

/// The position of a line: what the model keeps for each node and element.
struct SourceLine {
  SourceFile file;
  int line = 0;
  bool operator==(const SourceLine&) const = default;
};

/// A position with the card's text, echoed in error messages.
struct SourcePos {
  SourceFile file;
  int line = 0;
  std::string card; ///< the card's text (trailing blanks and carriage return removed)

  SourcePos() = default;
  SourcePos(SourceFile f, int l, std::string c = {}) : file(f), line(l), card(std::move(c)) {}
  /// The position of `where`, its card read back from the file (empty if it cannot be).
  explicit SourcePos(const SourceLine& where);

  SourceLine where() const { return {file, line}; }
};

} // namespace crumple
