// Source positions: interned file names (a position costs 8 bytes whatever the path's length)
// and the card of a line read back for messages, from a file on disk or a deck in memory.
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace crumple {
namespace {

TEST(SourceFile, APositionHoldsAHandleNotTheName) {
  static_assert(sizeof(SourceLine) == 8);
  const std::string long_path = "/" + std::string(500, 'p') + "/deck.k";
  const SourceFile a = SourceFile::on_disk(long_path), b = SourceFile::on_disk(long_path);
  EXPECT_EQ(a, b); // interned once
  EXPECT_EQ(a.name(), long_path);
  EXPECT_NE(a, SourceFile::on_disk("other.k"));
  // The same name in memory and on disk are two files.
  EXPECT_NE(SourceFile::on_disk("deck.k"), SourceFile::in_memory("deck.k", nullptr));
  EXPECT_EQ(SourceFile().name(), "");
}

TEST(SourceFile, CardReadBackFromDisk) {
  const auto path = std::filesystem::temp_directory_path() / "crumple_test_source.k";
  {
    std::ofstream out(path, std::ios::binary);
    out << "*KEYWORD\r\n*NODE\r\n       1       0.0   \r\nlast";
  }
  const SourceFile f = SourceFile::on_disk(path.string());
  EXPECT_EQ(f.line_text(3), "       1       0.0"); // trailing blanks and CR removed
  EXPECT_EQ(f.line_text(4), "last");               // a last line without its newline
  EXPECT_EQ(f.line_text(5), "");
  const InputError e(SourceLine{f, 3}, "NID of *NODE", "bad");
  EXPECT_EQ(std::string(e.what()),
            path.string() + ":3: error in field NID of *NODE: bad\n           1       0.0");
  std::filesystem::remove(path);
  EXPECT_EQ(f.line_text(3), ""); // gone: no echo, still a message
  EXPECT_EQ(SourcePos(SourceLine{f, 3}).line, 3);
}

TEST(SourceFile, CardReadBackFromMemory) {
  const auto text = std::make_shared<const std::string>("a\nb  \n\nd");
  const SourceFile f = SourceFile::in_memory("mem.k", text);
  EXPECT_EQ(f.line_text(1), "a");
  EXPECT_EQ(f.line_text(2), "b");
  EXPECT_EQ(f.line_text(3), "");
  EXPECT_EQ(f.line_text(4), "d");
  EXPECT_EQ(f.line_text(5), "");
  EXPECT_EQ(f.line_text(0), "");
}

} // namespace
} // namespace crumple
