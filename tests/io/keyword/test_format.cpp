/// Card tokenizer: Fortran numbers, fixed and free format fields.
#include "io/keyword/card.hpp"

#include <gtest/gtest.h>

namespace crumple::io::keyword {
namespace {

TEST(FortranNumber, AcceptsFortranForms) {
  const std::pair<const char*, double> cases[] = {{"1.", 1.0},
                                                  {"1", 1.0},
                                                  {".5", 0.5},
                                                  {"-.5", -0.5},
                                                  {"+2.5", 2.5},
                                                  {"1.e-3", 1e-3},
                                                  {"1.E+5", 1e5},
                                                  {"1.0D+4", 1e4},
                                                  {"1.0d-2", 1e-2},
                                                  {"1.5-3", 1.5e-3},
                                                  {"1+4", 1e4},
                                                  {"-2.5+2", -250.0},
                                                  {"  7.8e-9  ", 7.8e-9},
                                                  {"0.", 0.0},
                                                  {"-0.0", 0.0},
                                                  {"1e-400", 0.0}};
  for (const auto& [text, value] : cases) {
    const std::optional<double> r = parse_real(text);
    ASSERT_TRUE(r.has_value()) << text;
    EXPECT_DOUBLE_EQ(*r, value) << text;
  }
}

TEST(FortranNumber, RejectsMalformed) {
  for (const char* text : {"", "x", "7.8e-9x", "1.2.3", "e5", "1e", "1e+", "--1", "1 2", ".", "-",
                           "inf", "nan", "0x10", "1,0", "1e999", "1.5-"})
    EXPECT_FALSE(parse_real(text).has_value()) << "'" << text << "'";
}

TEST(FortranNumber, IntegersToleratedAsReals) {
  EXPECT_EQ(parse_integer("12"), 12);
  EXPECT_EQ(parse_integer("+12"), 12);
  EXPECT_EQ(parse_integer("-3"), -3);
  EXPECT_EQ(parse_integer("2.0"), 2);
  EXPECT_EQ(parse_integer("2."), 2);
  EXPECT_EQ(parse_integer("1e3"), 1000);
  EXPECT_EQ(parse_integer("123456789012"), 123456789012);
  EXPECT_FALSE(parse_integer("2.5").has_value());
  EXPECT_FALSE(parse_integer("abc").has_value());
}

TEST(Widths, WidenPerFormat) {
  EXPECT_EQ(widen(8, Format::Standard), 8);
  EXPECT_EQ(widen(8, Format::I10), 10);
  EXPECT_EQ(widen(16, Format::I10), 16);
  EXPECT_EQ(widen(10, Format::Long), 20);
  EXPECT_EQ(widen(16, Format::Long), 20);
  EXPECT_EQ(widen(20, Format::Long), 20);
}

constexpr FieldDef layout[] = {{"A"}, {"B"}, {"C"}, {"D"}};

/// A card on line 3 of a deck "t.k"; `text` is a literal, which outlives the line.
Line line(std::string_view text) {
  return Line{text, SourceLine{SourceFile::in_memory("t.k", nullptr), 3}};
}

TEST(CardFields, FixedWidth) {
  const Line c_line = line("         1       2.5               -1.+2");
  const Card c(c_line, "*TEST", layout, Format::Standard);
  EXPECT_EQ(c.id("A"), 1);
  EXPECT_DOUBLE_EQ(c.real("B"), 2.5);
  EXPECT_TRUE(c.blank("C"));
  EXPECT_DOUBLE_EQ(c.real("C", 7.0), 7.0);
  EXPECT_DOUBLE_EQ(c.real("D"), -100.0);
}

TEST(CardFields, ShortLineLeavesTrailingFieldsBlank) {
  const Line c_line = line("         4");
  const Card c(c_line, "*TEST", layout, Format::Standard);
  EXPECT_EQ(c.id("A"), 4);
  EXPECT_TRUE(c.blank("B"));
  EXPECT_TRUE(c.blank("D"));
}

TEST(CardFields, FreeFormat) {
  const Line c_line = line("1,,  3.5 ,4");
  const Card c(c_line, "*TEST", layout, Format::Standard);
  EXPECT_EQ(c.id("A"), 1);
  EXPECT_TRUE(c.blank("B"));
  EXPECT_DOUBLE_EQ(c.real("C"), 3.5);
  EXPECT_EQ(c.integer("D"), 4);
  const Line partial_line = line("9,");
  const Card partial(partial_line, "*TEST", layout, Format::Standard);
  EXPECT_EQ(partial.id("A"), 9);
  EXPECT_TRUE(partial.blank("B"));
}

TEST(CardFields, FreeFormatTooManyFields) {
  try {
    const Line l = line("1,2,3,4,5");
    Card(l, "*TEST", layout, Format::Standard);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.k:3:"), std::string::npos) << e.what();
  }
}

TEST(CardFields, LongFormatIsTwentyWide) {
  const Line c_line = line("                   1                 2.5");
  const Card c(c_line, "*TEST", layout, Format::Long);
  EXPECT_EQ(c.id("A"), 1);
  EXPECT_DOUBLE_EQ(c.real("B"), 2.5);
}

TEST(CardFields, MalformedNumberNamesFieldAndKeyword) {
  const Line c_line = line("         1   7.8e-9x");
  const Card c(c_line, "*MAT_ELASTIC", layout, Format::Standard);
  try {
    c.real("B");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("t.k:3: error in field B of *MAT_ELASTIC: '7.8e-9x' is not a number"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("\n    "), std::string::npos) << msg; // card echoed
  }
}

TEST(CardFields, NonIntegralIntegerField) {
  const Line c_line = line("       2.5");
  const Card c(c_line, "*TEST", layout, Format::Standard);
  EXPECT_THROW(c.id("A"), InputError);
}

} // namespace
} // namespace crumple::io::keyword
