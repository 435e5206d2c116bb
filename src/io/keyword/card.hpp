#pragma once
/// Card tokenizer of the keyword reader (internal to io/keyword): Fortran-style numbers, fixed
/// width and comma-separated (free format) fields, and a stream over one keyword's cards.
#include "core/error.hpp"
#include "model/model.hpp"

#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace crumple::io::keyword {

using model::Id;
class Parameters;

/// Field width rule of a keyword: standard, `%` / I10=Y (fields narrower than 10 become 10) or
/// `+` / LONG=Y (fields narrower than 20 become 20).
enum class Format { Standard, I10, Long };

/// Width of a standard-format field in the given format.
int widen(int width, Format format);

/// A real in Fortran list-input style: `1.`, `.5`, `1.e-3`, `1.0D+4`, `1.5-3` (= 1.5e-3), `1+4`.
/// Leading and trailing blanks are ignored; anything else is not a number (nullopt).
std::optional<double> parse_real(std::string_view text);

/// An integer, also written as an integral real (`2.0`, `2.`, `1e3`).
std::optional<Id> parse_integer(std::string_view text);

/// One data line of a deck: a view of the deck's text (which outlives every block read from it)
/// and its position.
struct Line {
  std::string_view text; ///< without trailing blanks and carriage return
  SourceLine where;
  bool blank() const;
  /// The position with the card's text, for messages and for entities that keep their card.
  SourcePos pos() const { return {where.file, where.line, std::string(text)}; }
};

/// One field of a card layout: its name as in the manual and its standard width.
struct FieldDef {
  std::string_view name;
  int width = 10;
};
using Layout = std::span<const FieldDef>;

/// A data card split into the fields of a layout. Field accessors take the field name; a blank
/// field returns the default. Errors name the field as "NAME of *KEYWORD".
class Card {
public:
  /// Fields written `&NAME` or `-&NAME` take the value of the parameter (`parameters`).
  Card(const Line& line, std::string_view keyword, Layout layout, Format format,
       const Parameters* parameters = nullptr);
  Card(Line&&, std::string_view, Layout, Format,
       const Parameters* = nullptr) = delete; // the card refers to its line
  Card(Card&&) = default; // the views of `substituted_` stay valid: its strings do not move
  Card& operator=(Card&&) = default;
  Card(const Card&) = delete;
  Card& operator=(const Card&) = delete;

  SourcePos pos() const { return line_->pos(); }
  SourceLine where() const { return line_->where; }
  bool blank(std::string_view name) const;
  std::string text(std::string_view name) const;
  double real(std::string_view name, double fallback = 0.0) const;
  Id id(std::string_view name, Id fallback = 0) const;
  int integer(std::string_view name, int fallback = 0) const;

  /// An id field that must be positive.
  Id positive_id(std::string_view name) const;
  /// Error unless the field is blank or 0: the feature it selects is not implemented.
  void require_zero(std::string_view name, std::string_view feature) const;
  /// Error unless the field is blank, 0 or `default_value` (its documented default written out).
  void require_default(std::string_view name, double default_value, std::string_view feature) const;
  /// Every field through require_default: default 0, or the value listed in `defaults`, but the
  /// fields in `read` (the ones the caller takes from the card). For an optional card of
  /// settings the solver does not implement, read only to be ignored.
  void require_defaults(std::string_view feature,
                        std::initializer_list<std::pair<std::string_view, double>> defaults = {},
                        std::initializer_list<std::string_view> read = {}) const;

  /// "NAME of *KEYWORD", the field label used in error messages.
  std::string field(std::string_view name) const;
  /// An error about one field of this card.
  InputError error(std::string_view name, const std::string& message) const;
  /// The error for a field value the solver cannot honour.
  InputError unsupported(std::string_view name, const std::string& value_text) const;

private:
  std::size_t index(std::string_view name) const;

  const Line* line_;         ///< outlives the card
  std::string_view keyword_; ///< the block's name, which outlives the card
  Layout layout_;
  /// Trimmed text of each field: a view of the line, or of `substituted_` for a field that
  /// takes a parameter's value (allocated only then; its strings never move).
  std::vector<std::string_view> values_;
  std::unique_ptr<std::string[]> substituted_;
};

/// A keyword with its data cards (comment lines removed).
struct Block {
  std::string name; ///< upper case, without the format suffix: "*MAT_ELASTIC_TITLE"
  Format format = Format::Standard;
  SourcePos pos;               ///< the keyword line
  std::span<const Line> cards; ///< views of the split deck's lines
  /// The handler's keyword ("*SET_NODE_LIST" for "*SET_NODE_LIST_TITLE"), set by the dispatcher.
  std::string base;
  /// Option words after the handler's base name ("TITLE", "ID", "FINITE"), set by the dispatcher.
  std::vector<std::string> options;
  /// The deck's *PARAMETER values, which `&NAME` fields take (nullptr: none).
  const Parameters* parameters = nullptr;
  /// *CASE: the case section the block belongs to (between *CASE_BEGIN_n and *CASE_END_n, or
  /// `CID=n` after its name); 0: every case.
  int case_section = 0;
  bool has_option(std::string_view option) const;
};

/// Reads a block's cards in order.
class CardStream {
public:
  explicit CardStream(const Block& block) : block_(block) {}

  bool done() const { return next_ >= block_.cards.size(); }
  /// Whether a non-blank card remains: the loop condition of repeating cards, so that stray
  /// blank lines at the end of a list are not read as (empty) cards.
  bool more() const;
  const Line& peek() const { return block_.cards[next_]; }
  /// Next card, required: a missing card is an error at the keyword line.
  Card next(Layout layout);
  /// Next card if the block has one.
  std::optional<Card> next_optional(Layout layout);
  /// A text card (title, heading, file name): the line with blanks trimmed.
  std::string next_title();
  /// Optional `_ID` card (ID I10, HEADING A70) when the block has the ID option.
  std::optional<Card> next_id_card();
  /// Error if non-blank cards remain (for keywords with a fixed number of cards).
  void expect_end() const;
  /// Skips the remaining cards (keywords read and ignored).
  void skip_rest() { next_ = block_.cards.size(); }
  const Block& block() const { return block_; }

private:
  const Block& block_;
  std::size_t next_ = 0;
};

/// Text with leading and trailing blanks removed.
std::string trim(std::string_view text);
/// The same, as a view of `text`.
std::string_view trim_view(std::string_view text);

/// A number for a message: shortest form that reads back to the same value.
std::string format_value(double value);

} // namespace crumple::io::keyword
