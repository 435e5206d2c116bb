#pragma once
/// *PARAMETER, *PARAMETER_EXPRESSION, *PARAMETER_LOCAL and *PARAMETER_DUPLICATION (internal to
/// io/keyword): named values that any field of the deck takes by reference, `&NAME` (its value)
/// or `-&NAME` (its negative).
#include "core/error.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crumple::io::keyword {

struct Block;

struct Parameter {
  char type = 'R'; ///< R real, I integer, C character
  double value = 0.0;
  std::string text; ///< C: the characters; R, I: the value as a field reads it back exactly
  SourcePos pos;
};

class Parameters {
public:
  /// Reads the *PARAMETER blocks of a deck in order (an expression may use the parameters
  /// defined before it). A name is defined once: a second definition with another value is an
  /// error, unless *PARAMETER_DUPLICATION says to keep the first (DFLAG 1) or the last (2).
  /// _LOCAL parameters hold in their own file only, ahead of global ones of the same name.
  void read(const std::vector<Block>& blocks);
  /// The parameter `name` (case-insensitive) as seen from `file`, or nullptr.
  const Parameter* find(std::string_view name, const std::string& file) const;
  /// For a field's text: the text it stands for when it is a reference (`&NAME`, `-&NAME`,
  /// `+&NAME`), nullopt when it is not one. Throws (naming `field`) for an undefined name or
  /// the negative of a character parameter.
  std::optional<std::string> substitute(std::string_view value, const SourcePos& pos,
                                        const std::string& field) const;
  bool empty() const { return global_.empty() && local_.empty(); }

private:
  void define(const std::string& name, Parameter p, bool local, const std::string& field);
  std::map<std::string, Parameter> global_;
  std::map<std::pair<std::string, std::string>, Parameter> local_; ///< (file, name)
  int duplication_ = 0; ///< *PARAMETER_DUPLICATION DFLAG (0: none given)
};

/// Value of an arithmetic expression of *PARAMETER_EXPRESSION: numbers, parameter names
/// (with or without `&`), + - * / and ** (or ^), parentheses, and the functions abs, sign,
/// min, max, mod, int, nint, aint, sqrt, exp, log, log10, sin, cos, tan, asin, acos, atan,
/// atan2, sinh, cosh, tanh. Throws InputError at `pos` / `field` on a syntax error.
double evaluate_expression(std::string_view text, const Parameters& parameters,
                           const SourcePos& pos, const std::string& field);

} // namespace crumple::io::keyword
