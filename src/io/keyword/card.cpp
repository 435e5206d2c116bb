#include "io/keyword/card.hpp"

#include "io/keyword/parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace crumple::io::keyword {
namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/// The comma-separated tokens of a free-format line, trimmed; `,,` gives an empty token.
std::vector<std::string_view> split_free(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    tokens.push_back(
        trim_view(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  // A trailing comma ends the last field; it does not open a new one.
  if (tokens.size() > 1 && tokens.back().empty()) tokens.pop_back();
  return tokens;
}

} // namespace

std::string_view trim_view(std::string_view text) {
  std::size_t b = 0, e = text.size();
  while (b < e && is_blank(text[b])) ++b;
  while (e > b && is_blank(text[e - 1])) --e;
  return text.substr(b, e - b);
}

std::string trim(std::string_view text) {
  return std::string(trim_view(text));
}

std::string format_value(double value) {
  return fmt::format("{}", value);
}

int widen(int width, Format format) {
  switch (format) {
  case Format::Standard:
    return width;
  case Format::I10:
    return std::max(width, 10);
  case Format::Long:
    return std::max(width, 20);
  }
  return width;
}

std::optional<double> parse_real(std::string_view text) {
  const std::string_view s = trim_view(text);
  // Grammar: [sign] (digits [. [digits]] | . digits) [(E|D) [sign] digits | sign digits]
  std::size_t i = 0;
  const std::size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && is_digit(s[i])) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && is_digit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return std::nullopt;
  const std::size_t mantissa_end = i;
  std::size_t exponent_begin = n; // the exponent's sign or first digit
  bool negative_exponent = false;
  if (i < n) {
    const char c = s[i];
    if (c == 'E' || c == 'e' || c == 'D' || c == 'd')
      ++i;
    else if (c != '+' && c != '-')
      return std::nullopt;
    exponent_begin = i;
    if (i < n && (s[i] == '+' || s[i] == '-')) negative_exponent = s[i++] == '-';
    std::size_t exp_digits = 0;
    while (i < n && is_digit(s[i])) ++i, ++exp_digits;
    if (exp_digits == 0 || i != n) return std::nullopt;
  }
  // from_chars takes neither a leading '+' nor a D or bare-sign exponent: the number in its
  // form, `mantissa e exponent`, short ones on the stack.
  const std::size_t skip = s[0] == '+' ? 1 : 0;
  const std::string_view mantissa = s.substr(skip, mantissa_end - skip);
  const std::string_view exponent = s.substr(exponent_begin);
  char buffer[64];
  std::string long_form;
  const char* first = buffer;
  std::size_t size = mantissa.size() + (exponent.empty() ? 0 : 1 + exponent.size());
  if (size > sizeof buffer) {
    long_form.resize(size);
    first = long_form.data();
  }
  char* out = const_cast<char*>(first);
  out = std::copy(mantissa.begin(), mantissa.end(), out);
  if (!exponent.empty()) {
    *out++ = 'e';
    out = std::copy(exponent.begin(), exponent.end(), out);
  }
  double value = 0;
  const auto [end, ec] = std::from_chars(first, first + size, value);
  if (ec == std::errc::result_out_of_range) {
    // Underflow is harmless (the value is 0 to machine precision); overflow is not a number.
    if (!negative_exponent) return std::nullopt;
    return 0.0;
  }
  if (ec != std::errc() || end != first + size) return std::nullopt;
  return value;
}

std::optional<Id> parse_integer(std::string_view text) {
  const std::string_view s = trim_view(text);
  Id value = 0;
  const char* first = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(first, s.data() + s.size(), value);
  if (ec == std::errc() && end == s.data() + s.size() && first != end) return value;
  const std::optional<double> r = parse_real(s);
  constexpr double limit = 9.007199254740992e15; // 2^53: every integer below is exact
  if (!r || *r != std::floor(*r) || std::abs(*r) > limit) return std::nullopt;
  return static_cast<Id>(*r);
}

bool Line::blank() const {
  return std::all_of(text.begin(), text.end(), [](char c) { return is_blank(c); });
}

Card::Card(const Line& line, std::string_view keyword, Layout layout, Format format,
           const Parameters* parameters)
    : line_(&line), keyword_(keyword), layout_(layout), values_(layout.size()) {
  const std::string_view text = line.text;
  if (text.find(',') != std::string_view::npos) {
    const std::vector<std::string_view> tokens = split_free(text);
    if (tokens.size() > layout.size())
      throw InputError(pos(), "",
                       "free-format card of " + std::string(keyword_) + " has " +
                           std::to_string(tokens.size()) + " fields, at most " +
                           std::to_string(layout.size()) + " allowed");
    std::copy(tokens.begin(), tokens.end(), values_.begin());
  } else {
    std::size_t column = 0;
    for (std::size_t f = 0; f < layout.size(); ++f) {
      const auto width = static_cast<std::size_t>(widen(layout[f].width, format));
      if (column < text.size()) values_[f] = trim_view(text.substr(column, width));
      column += width;
    }
  }
  if (parameters)
    for (std::size_t f = 0; f < layout.size(); ++f) {
      const std::string_view v = values_[f];
      const bool reference = !v.empty() && (v[0] == '&' || (v.size() > 1 && v[1] == '&'));
      if (!reference) continue;
      if (auto value = parameters->substitute(v, pos(), field(layout[f].name))) {
        if (!substituted_) substituted_ = std::make_unique<std::string[]>(layout.size());
        substituted_[f] = std::move(*value);
        values_[f] = substituted_[f];
      }
    }
}

std::size_t Card::index(std::string_view name) const {
  // Field names are a few characters: compared inline (a call to memcmp per field would cost
  // more than the rest of reading a node card).
  const auto same = [](std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a[k] != b[k]) return false;
    return true;
  };
  for (std::size_t i = 0; i < layout_.size(); ++i)
    if (same(layout_[i].name, name)) return i;
  throw std::logic_error("keyword reader: field " + std::string(name) +
                         " is not in the layout of " + std::string(keyword_));
}

bool Card::blank(std::string_view name) const {
  return values_[index(name)].empty();
}

std::string Card::text(std::string_view name) const {
  return std::string(values_[index(name)]);
}

double Card::real(std::string_view name, double fallback) const {
  const std::string_view v = values_[index(name)];
  if (v.empty()) return fallback;
  const std::optional<double> r = parse_real(v);
  if (!r) throw error(name, "'" + std::string(v) + "' is not a number");
  return *r;
}

Id Card::id(std::string_view name, Id fallback) const {
  const std::string_view v = values_[index(name)];
  if (v.empty()) return fallback;
  const std::optional<Id> r = parse_integer(v);
  if (!r) {
    if (parse_real(v)) throw error(name, "'" + std::string(v) + "' is not an integer");
    throw error(name, "'" + std::string(v) + "' is not a number");
  }
  return *r;
}

int Card::integer(std::string_view name, int fallback) const {
  const Id v = id(name, fallback);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw error(name, "'" + text(name) + "' is out of range");
  return static_cast<int>(v);
}

Id Card::positive_id(std::string_view name) const {
  const Id v = id(name);
  if (v <= 0) throw error(name, "id must be positive, got '" + text(name) + "'");
  // Ids are 64-bit throughout; the histories write them as exact integers up to 2^53.
  constexpr Id largest = Id{1} << 53;
  if (v > largest)
    throw error(name,
                "id must be at most " + std::to_string(largest) + ", got '" + text(name) + "'");
  return v;
}

void Card::require_zero(std::string_view name, std::string_view feature) const {
  if (real(name) != 0) throw unsupported(name, text(name) + " (" + std::string(feature) + ")");
}

void Card::require_default(std::string_view name, double default_value,
                           std::string_view feature) const {
  const double v = real(name);
  if (v != 0 && v != default_value)
    throw unsupported(name, text(name) + " (" + std::string(feature) + ")");
}

void Card::require_defaults(std::string_view feature,
                            std::initializer_list<std::pair<std::string_view, double>> defaults,
                            std::initializer_list<std::string_view> read) const {
  for (const FieldDef& f : layout_) {
    if (std::find(read.begin(), read.end(), f.name) != read.end()) continue;
    double default_value = 0;
    for (const auto& [name, value] : defaults)
      if (name == f.name) default_value = value;
    require_default(f.name, default_value, feature);
  }
}

std::string Card::field(std::string_view name) const {
  return std::string(name) + " of " + std::string(keyword_);
}

InputError Card::error(std::string_view name, const std::string& message) const {
  return InputError(pos(), field(name), message);
}

InputError Card::unsupported(std::string_view name, const std::string& value_text) const {
  return error(name, "unsupported value " + value_text + " (not implemented in Crumple)");
}

bool Block::has_option(std::string_view option) const {
  return std::find(options.begin(), options.end(), option) != options.end();
}

bool CardStream::more() const {
  for (std::size_t i = next_; i < block_.cards.size(); ++i)
    if (!block_.cards[i].blank()) return true;
  return false;
}

Card CardStream::next(Layout layout) {
  if (done())
    throw InputError(block_.pos, "",
                     block_.name + " ends before its card " + std::to_string(next_ + 1) +
                         " (first field " + std::string(layout[0].name) + ")");
  return Card(block_.cards[next_++], block_.name, layout, block_.format, block_.parameters);
}

std::optional<Card> CardStream::next_optional(Layout layout) {
  if (done()) return std::nullopt;
  return Card(block_.cards[next_++], block_.name, layout, block_.format, block_.parameters);
}

std::string CardStream::next_title() {
  if (done())
    throw InputError(block_.pos, "",
                     block_.name + " ends before its title card " + std::to_string(next_ + 1));
  return trim(block_.cards[next_++].text);
}

std::optional<Card> CardStream::next_id_card() {
  static constexpr FieldDef layout[] = {{"ID"}, {"HEADING", 70}};
  if (!block_.has_option("ID")) return std::nullopt;
  return next(layout);
}

void CardStream::expect_end() const {
  for (std::size_t i = next_; i < block_.cards.size(); ++i)
    if (!block_.cards[i].blank())
      throw InputError(block_.cards[i].pos(), "",
                       "unexpected card " + std::to_string(i + 1) + " of " + block_.name);
}

} // namespace crumple::io::keyword
