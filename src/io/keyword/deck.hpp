#pragma once
/// Splitting a deck into keyword blocks (internal to io/keyword): comments, *KEYWORD, *END,
/// format suffixes, and *INCLUDE expanded in place.
#include "io/keyword/card.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace crumple::io::keyword {

/// A deck split into keyword blocks. The blocks' cards are views of `texts` (the deck's and its
/// included files' text) through `lines`: the blocks are valid while the SplitDeck lives.
struct SplitDeck {
  std::vector<Block> blocks;
  std::vector<std::shared_ptr<const std::string>> texts;
  std::vector<std::unique_ptr<std::vector<Line>>> lines; ///< each file's data lines
};

/// The blocks of the deck text `text` read from `file`, with *INCLUDE files (resolved against
/// `base_dir`, then the working directory) expanded in place. `file_is_path`: `file` names the
/// file on disk (an include of it is then a cycle, and its lines can be read again for
/// messages).
SplitDeck split_deck(std::string text, const std::string& file, const std::string& base_dir,
                     bool file_is_path);

/// The largest deck file (main or included) Crumple reads: 8 GiB.
inline constexpr std::uintmax_t kMaxDeckFileBytes = std::uintmax_t{8} << 30;

/// The whole text of the deck file `path`. A missing or unreadable file, one that is not a
/// regular file (a folder, a device, a pipe) or one over kMaxDeckFileBytes throws InputError:
/// at `include` (the *INCLUDE card) if given, else naming the file.
std::string read_deck_file(const std::string& path, const SourcePos* include = nullptr);

} // namespace crumple::io::keyword
