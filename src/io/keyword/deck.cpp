#include "io/keyword/deck.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace crumple::io::keyword {
namespace {

namespace fs = std::filesystem;

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::vector<std::string> split_words(std::string_view line) {
  std::vector<std::string> words;
  std::istringstream in{std::string(line)};
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

/// A keyword line: `*NAME[suffix] [hint text]`, suffix `+` long, `%` I10, `-` standard.
struct KeywordLine {
  std::string name;
  std::optional<Format> format;
  std::vector<std::string> words; ///< everything after the name
};

std::optional<Format> suffix_format(char c) {
  if (c == '+') return Format::Long;
  if (c == '%') return Format::I10;
  if (c == '-') return Format::Standard;
  return std::nullopt;
}

KeywordLine parse_keyword_line(std::string_view line) {
  std::vector<std::string> words = split_words(line);
  KeywordLine k;
  k.name = upper(words.at(0));
  words.erase(words.begin());
  if (k.name.size() > 1) {
    if (const auto f = suffix_format(k.name.back())) {
      k.format = f;
      k.name.pop_back();
    }
  }
  if (!k.format && !words.empty() && words[0].size() == 1) {
    if (const auto f = suffix_format(words[0][0])) {
      k.format = f;
      words.erase(words.begin());
    }
  }
  k.words = std::move(words);
  return k;
}

/// Words after a keyword's name that change its meaning are read or refused, never dropped:
/// on *KEYWORD a memory size (`100m`, `MEMORY=...`, `NCPU=...`: no effect here) and the format
/// flags; elsewhere `CID=n`, the case section the keyword belongs to (returned; 0 without
/// one). Other text after a name is a hint for people (LS-PrePost's "(ten nodes format)").
int check_keyword_words(const KeywordLine& k, const SourcePos& pos) {
  int section = 0;
  for (const std::string& w : k.words) {
    const std::string u = upper(w);
    if (k.name.starts_with("*KEYWORD")) {
      const bool size = !u.empty() && std::isdigit(static_cast<unsigned char>(u[0])) &&
                        u.find_first_not_of("0123456789.") >= u.size() - 1;
      const bool setting = u.starts_with("MEMORY=") || u.starts_with("MEMORY2=") ||
                           u.starts_with("NCPU=") || u.starts_with("LONG=") ||
                           u.starts_with("I10=");
      if (!size && !setting)
        throw InputError(pos, "", "unsupported option '" + w + "' of *KEYWORD");
      continue;
    }
    if (u.starts_with("CID=")) {
      const std::string n = u.substr(4);
      if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(n) <= 0)
        throw InputError(pos, "", k.name + " " + w + ": CID must be a positive case section id");
      section = std::stoi(n);
    }
  }
  return section;
}

/// Deck-wide format from `*KEYWORD LONG=Y` / `I10=Y` (`LONG=S` is standard).
std::optional<Format> keyword_deck_format(const KeywordLine& k) {
  std::optional<Format> format;
  for (const std::string& w : k.words) {
    const std::string u = upper(w);
    if (u == "LONG=Y")
      format = Format::Long;
    else if (u == "LONG=S")
      format = Format::Standard;
    else if (u == "I10=Y")
      format = Format::I10;
  }
  return format;
}

/// The lines of a text in turn, each without its trailing blanks and carriage return. A last
/// line without its newline counts; an empty last line does not.
class LineCursor {
public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (start_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', start_);
    if (end == std::string_view::npos) end = text_.size();
    line = card_text(text_.substr(start_, end - start_));
    start_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; } ///< of the line last returned (1-based)

private:
  std::string_view text_;
  std::size_t start_ = 0;
  int number_ = 0;
};

bool is_keyword_line(std::string_view line) {
  return !line.empty() && line[0] == '*';
}

class Splitter {
public:
  explicit Splitter(SplitDeck& out) : out_(out) {}

  /// The master file, so that an include of it is reported as a cycle.
  void push_master(const fs::path& path) {
    std::error_code ec;
    stack_.push_back(fs::weakly_canonical(path, ec));
  }

  void split(const std::string& text, const SourceFile& file, const fs::path& dir, Format format) {
    // Lines before *KEYWORD are not keyword data; a file without *KEYWORD starts at its
    // first keyword.
    int first = 1;
    std::string_view line;
    for (LineCursor c(text); c.next(line);)
      if (is_keyword_line(line) && parse_keyword_line(line).name.starts_with("*KEYWORD")) {
        first = c.number();
        break;
      }
    // The file's data lines, in one array the blocks view (sized once: it never moves).
    auto& data = *out_.lines.emplace_back(std::make_unique<std::vector<Line>>());
    data.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
    std::vector<Block> blocks;
    std::vector<std::size_t> begin; // each block's first line in `data`
    const int entry_section = section_;
    LineCursor cursor(text);
    while (cursor.next(line)) {
      const int number = cursor.number();
      if (number < first || (!line.empty() && line[0] == '$')) continue;
      if (is_keyword_line(line)) {
        const KeywordLine k = parse_keyword_line(line);
        if (k.name == "*END") break;
        const SourcePos at{file, number, std::string(line)};
        const int cid = check_keyword_words(k, at);
        if (k.name.starts_with("*KEYWORD"))
          if (const auto f = keyword_deck_format(k)) format = *f;
        begin.push_back(data.size());
        // *CASE_BEGIN_n ... *CASE_END_n: the keywords between belong to case section n.
        if (k.name.starts_with("*CASE_BEGIN_") || k.name.starts_with("*CASE_END_")) {
          const bool begin_section = k.name.starts_with("*CASE_BEGIN_");
          const std::string n = k.name.substr(begin_section ? 12 : 10);
          if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos ||
              std::stoi(n) <= 0)
            throw InputError(at, "", k.name + ": the case section id must be a positive integer");
          if (begin_section && section_ != 0)
            throw InputError(at, "",
                             k.name + " inside case section " + std::to_string(section_) +
                                 " (sections do not nest)");
          if (!begin_section && section_ != std::stoi(n))
            throw InputError(at, "",
                             k.name + " without *CASE_BEGIN_" + n +
                                 (section_ ? " (section " + std::to_string(section_) + " is open)"
                                           : std::string()));
          section_ = begin_section ? std::stoi(n) : 0;
          Block marker; // no name: no cards may follow it
          marker.pos = at;
          blocks.push_back(std::move(marker));
          continue;
        }
        Block b;
        b.name = k.name;
        b.format = k.format.value_or(format);
        b.pos = at;
        b.case_section = cid != 0 ? cid : section_;
        if (cid != 0 && section_ != 0 && cid != section_)
          throw InputError(b.pos, "",
                           k.name + " CID=" + std::to_string(cid) + " inside case section " +
                               std::to_string(section_));
        blocks.push_back(std::move(b));
      } else if (!blocks.empty()) {
        data.push_back(Line{line, SourceLine{file, number}});
      }
    }
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const std::size_t end = k + 1 < blocks.size() ? begin[k + 1] : data.size();
      blocks[k].cards = std::span<const Line>(data).subspan(begin[k], end - begin[k]);
    }
    while (cursor.next(line)) {
    } // to the last line's number
    if (section_ != entry_section)
      throw InputError(SourcePos{file, cursor.number()}, "",
                       "*CASE_BEGIN_" + std::to_string(section_) + " without *CASE_END_" +
                           std::to_string(section_) + " in this file");
    for (Block& b : blocks) {
      if (b.name.empty()) { // a case section marker
        for (const Line& card : b.cards)
          if (!card.blank())
            throw InputError(card.pos(), "", "data line after *CASE_BEGIN_n or *CASE_END_n");
        continue;
      }
      if (b.name == "*INCLUDE") {
        // An included file's keywords belong to the section of its *INCLUDE.
        const int outer = section_;
        section_ = b.case_section;
        include(b, dir);
        section_ = outer;
      } else if (b.name == "*INCLUDE_PATH" || b.name == "*INCLUDE_PATH_RELATIVE") {
        add_paths(b, dir);
      } else {
        out_.blocks.push_back(std::move(b));
      }
    }
  }

private:
  /// *INCLUDE_PATH: one directory per card where later *INCLUDE files are also looked for
  /// (relative ones from the working directory); _RELATIVE: relative to this file's directory.
  void add_paths(const Block& b, const fs::path& dir) {
    for (const Line& card : b.cards) {
      if (card.blank()) continue;
      const fs::path p(trim(card.text));
      paths_.push_back(p.is_absolute() || b.name == "*INCLUDE_PATH" ? p
                                                                    : (dir / p).lexically_normal());
    }
  }

  /// Each card of *INCLUDE names a file; a name ending in " +" continues on the next card.
  void include(const Block& b, const fs::path& dir) {
    if (b.cards.empty()) throw InputError(b.pos, "FILENAME of *INCLUDE", "no file name given");
    std::string name;
    const Line* first = nullptr;
    for (const Line& card : b.cards) {
      if (card.blank() && name.empty()) continue;
      if (!first) first = &card;
      std::string part(card.text);
      const bool continued = part.size() >= 2 && part.ends_with(" +");
      if (continued) part.resize(part.size() - 2);
      name += trim(part);
      if (continued) continue;
      include_file(name, *first, dir, b.format);
      name.clear();
      first = nullptr;
    }
    if (first) include_file(name, *first, dir, b.format);
  }

  void include_file(const std::string& name, const Line& card, const fs::path& dir, Format format) {
    const fs::path given(name);
    std::vector<fs::path> candidates;
    if (given.is_absolute())
      candidates.push_back(given);
    else {
      candidates = {(dir / given).lexically_normal()};
      for (const fs::path& p : paths_) candidates.push_back((p / given).lexically_normal());
      candidates.push_back(given);
    }
    for (const fs::path& path : candidates) {
      std::error_code ec;
      if (!fs::is_regular_file(path, ec)) continue;
      const fs::path canonical = fs::weakly_canonical(path, ec);
      if (std::find(stack_.begin(), stack_.end(), canonical) != stack_.end())
        throw InputError(card.pos(), "FILENAME of *INCLUDE",
                         "file '" + name + "' includes itself (include cycle)");
      // Includes nest through recursion: a bound keeps a chain of thousands of files from
      // overflowing the stack (real decks nest a handful deep).
      if (stack_.size() >= kMaxIncludeDepth)
        throw InputError(card.pos(), "FILENAME of *INCLUDE",
                         "includes nested more than " + std::to_string(kMaxIncludeDepth) +
                             " files deep");
      const SourcePos at = card.pos();
      const std::string& text = *out_.texts.emplace_back(
          std::make_shared<const std::string>(read_deck_file(path.string(), &at)));
      stack_.push_back(canonical);
      split(text, SourceFile::on_disk(path.string()), path.parent_path(), format);
      stack_.pop_back();
      return;
    }
    std::string looked;
    for (const fs::path& p : candidates)
      looked += (looked.empty() ? "'" : ", '") + p.string() + "'";
    throw InputError(card.pos(), "FILENAME of *INCLUDE",
                     "include file '" + name + "' not found (looked for " + looked + ")");
  }

  static constexpr std::size_t kMaxIncludeDepth = 100;
  SplitDeck& out_;
  std::vector<fs::path> stack_;
  std::vector<fs::path> paths_; ///< *INCLUDE_PATH directories, in deck order
  int section_ = 0;             ///< the open *CASE_BEGIN_n section (0: none)
};

} // namespace

SplitDeck split_deck(std::string text, const std::string& file, const std::string& base_dir,
                     bool file_is_path) {
  SplitDeck deck;
  Splitter splitter(deck);
  if (file_is_path) splitter.push_master(file);
  const auto main = deck.texts.emplace_back(std::make_shared<const std::string>(std::move(text)));
  splitter.split(*main,
                 file_is_path ? SourceFile::on_disk(file) : SourceFile::in_memory(file, main),
                 fs::path(base_dir), Format::Standard);
  return deck;
}

std::string read_deck_file(const std::string& path, const SourcePos* include) {
  const auto fail = [&](const std::string& why) {
    return include ? InputError(*include, "FILENAME of *INCLUDE", "'" + path + "' " + why)
                   : InputError("deck file '" + path + "' " + why);
  };
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw fail("cannot be opened: no such file");
  if (!fs::is_regular_file(st)) throw fail("is not a regular file (a folder, device or pipe)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxDeckFileBytes)
    throw fail("is " + std::to_string(size >> 20) + " MiB, over the " +
               std::to_string(kMaxDeckFileBytes >> 30) + " GiB a deck file may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(std::string("cannot be opened: ") + std::strerror(errno));
  std::string text(static_cast<std::size_t>(ec ? 0 : size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (static_cast<std::size_t>(in.gcount()) != text.size()) throw fail("cannot be read to its end");
  return text;
}

} // namespace crumple::io::keyword
