#include "io/keyword/parameters.hpp"

#include "io/keyword/card.hpp"

#include <cctype>
#include <cmath>

namespace crumple::io::keyword {
namespace {

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

/// Splits "R name" (type letter in column 1, the name after it) into type and name.
bool type_and_name(const std::string& field, char& type, std::string& name) {
  const std::string f = trim(field);
  if (f.empty()) return false;
  type = static_cast<char>(std::toupper(static_cast<unsigned char>(f[0])));
  name = upper(trim(f.substr(1)));
  return true;
}

/// Recursive-descent evaluation of an expression.
class Expression {
public:
  Expression(std::string_view text, const Parameters& p, const SourcePos& pos,
             const std::string& field)
      : s_(text), p_(p), pos_(pos), field_(field) {}

  double evaluate() {
    const double v = sum();
    skip();
    if (i_ < s_.size()) fail("unexpected '" + std::string(s_.substr(i_)) + "'");
    return v;
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(pos_, field_, "cannot evaluate the expression '" + trim(s_) + "': " + what);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool take(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool take_power() {
    skip();
    if (s_.substr(i_, 2) == "**") {
      i_ += 2;
      return true;
    }
    return take('^');
  }
  double sum() {
    double v = product();
    for (;;) {
      if (take('+'))
        v += product();
      else if (take('-'))
        v -= product();
      else
        return v;
    }
  }
  double product() {
    double v = unary();
    for (;;) {
      skip();
      if (s_.substr(i_, 2) == "**") return v; // a power, taken by unary()
      if (take('*'))
        v *= unary();
      else if (take('/')) {
        const double d = unary();
        if (d == 0.0) fail("division by zero");
        v /= d;
      } else
        return v;
    }
  }
  double unary() {
    if (take('-')) return -unary();
    if (take('+')) return unary();
    const double base = primary();
    if (take_power()) return std::pow(base, unary()); // right-associative
    return base;
  }
  double primary() {
    skip();
    if (i_ >= s_.size()) fail("it ends too early");
    if (take('(')) {
      const double v = sum();
      if (!take(')')) fail("a ')' is missing");
      return v;
    }
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (c == '&') ++i_;
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
      ++i_;
    if (i_ == start) fail("unexpected '" + std::string(1, s_[i_]) + "'");
    const std::string name = upper(s_.substr(start, i_ - start));
    if (take('(')) return call(name);
    const Parameter* p = p_.find(name, pos_.file.name());
    if (!p) fail("parameter " + name + " is not defined");
    if (p->type == 'C') fail("parameter " + name + " is a character parameter");
    return p->value;
  }
  double number() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '.'))
      ++i_;
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E' || s_[i_] == 'd' || s_[i_] == 'D')) {
      std::size_t j = i_ + 1;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
      if (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) {
        i_ = j;
        while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
      }
    }
    const std::optional<double> v = parse_real(s_.substr(start, i_ - start));
    if (!v) fail("'" + std::string(s_.substr(start, i_ - start)) + "' is not a number");
    return *v;
  }
  double call(const std::string& f) {
    std::vector<double> a{sum()};
    while (take(',')) a.push_back(sum());
    if (!take(')')) fail("a ')' is missing after the arguments of " + f);
    auto args = [&](std::size_t n) {
      if (a.size() != n)
        fail(f + " takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s"));
    };
    if (f == "MIN" || f == "MAX") {
      if (a.size() < 2) fail(f + " takes at least 2 arguments");
      double v = a[0];
      for (double x : a) v = f == "MIN" ? std::min(v, x) : std::max(v, x);
      return v;
    }
    if (f == "ATAN2" || f == "MOD" || f == "SIGN") {
      args(2);
      if (f == "ATAN2") return std::atan2(a[0], a[1]);
      if (f == "MOD") {
        if (a[1] == 0.0) fail("MOD by zero");
        return std::fmod(a[0], a[1]);
      }
      return std::copysign(std::abs(a[0]), a[1]);
    }
    args(1);
    const double x = a[0];
    if (f == "ABS") return std::abs(x);
    if (f == "INT" || f == "AINT") return std::trunc(x);
    if (f == "NINT") return std::round(x);
    if (f == "SQRT") {
      if (x < 0.0) fail("SQRT of a negative number");
      return std::sqrt(x);
    }
    if (f == "EXP") return std::exp(x);
    if (f == "LOG" || f == "LOG10") {
      if (x <= 0.0) fail(f + " of a number that is not positive");
      return f == "LOG" ? std::log(x) : std::log10(x);
    }
    if (f == "SIN") return std::sin(x);
    if (f == "COS") return std::cos(x);
    if (f == "TAN") return std::tan(x);
    if (f == "ASIN" || f == "ACOS") {
      if (std::abs(x) > 1.0) fail(f + " of a number outside [-1, 1]");
      return f == "ASIN" ? std::asin(x) : std::acos(x);
    }
    if (f == "ATAN") return std::atan(x);
    if (f == "SINH") return std::sinh(x);
    if (f == "COSH") return std::cosh(x);
    if (f == "TANH") return std::tanh(x);
    fail("unknown function " + f);
  }

  std::string_view s_;
  const Parameters& p_;
  const SourcePos& pos_;
  const std::string& field_;
  std::size_t i_ = 0;
};

/// A parameter of type `type` from its value text (R, I) or characters (C).
Parameter make(char type, const std::string& value, const SourcePos& pos,
               const std::string& field) {
  Parameter p;
  p.type = type;
  p.pos = pos;
  if (type == 'C') {
    p.text = value;
    return p;
  }
  const std::optional<double> v = parse_real(value);
  if (!v) throw InputError(pos, field, "'" + value + "' is not a number");
  p.value = *v;
  if (type == 'I') {
    if (p.value != std::trunc(p.value) || std::abs(p.value) > 9.2e18)
      throw InputError(pos, field, "integer parameter with the value " + value);
    p.text = std::to_string(static_cast<long long>(p.value));
  } else {
    p.text = format_value(p.value);
  }
  return p;
}

} // namespace

void Parameters::define(const std::string& name, Parameter p, bool local,
                        const std::string& field) {
  if (name.empty()) throw InputError(p.pos, field, "parameter without a name");
  if (p.type != 'R' && p.type != 'I' && p.type != 'C')
    throw InputError(p.pos, field,
                     std::string("parameter type '") + p.type +
                         "' (the first column: R real, I integer, C character)");
  Parameter* old = nullptr;
  if (local) {
    if (const auto it = local_.find({p.pos.file.name(), name}); it != local_.end())
      old = &it->second;
  } else if (const auto it = global_.find(name); it != global_.end()) {
    old = &it->second;
  }
  if (!old) {
    if (local)
      local_.emplace(std::pair{p.pos.file.name(), name}, std::move(p));
    else
      global_.emplace(name, std::move(p));
    return;
  }
  if (old->type == p.type && old->text == p.text) return; // the same value again
  if (duplication_ == 1) return;                          // the first one holds
  if (duplication_ == 2) {
    *old = std::move(p);
    return;
  }
  throw InputError(p.pos, field,
                   "parameter " + name + " defined again with another value (first at " +
                       old->pos.file.name() + ":" + std::to_string(old->pos.line) +
                       "); *PARAMETER_DUPLICATION chooses which one holds");
}

void Parameters::read(const std::vector<Block>& blocks) {
  static constexpr FieldDef dflag[] = {{"DFLAG"}};
  for (const Block& b : blocks) {
    if (!b.name.starts_with("*PARAMETER")) continue;
    const std::string options = b.name.substr(std::string("*PARAMETER").size());
    if (options == "_DUPLICATION") {
      CardStream cards(b);
      const Card c = cards.next(dflag);
      duplication_ = c.integer("DFLAG", 1);
      if (duplication_ < 1 || duplication_ > 3)
        throw c.error("DFLAG", "must be 1 (keep the first), 2 (keep the last) or 3 (error)");
      if (duplication_ == 3) duplication_ = 0;
      continue;
    }
    const bool expression = options == "_EXPRESSION" || options == "_EXPRESSION_LOCAL";
    const bool local = options == "_LOCAL" || options == "_EXPRESSION_LOCAL";
    if (!expression && !local && !options.empty())
      throw InputError(b.pos, "", "unsupported keyword " + b.name);
    const std::string kw = b.name;
    for (const Line& line : b.cards) {
      if (line.blank()) continue;
      const std::string text(line.text);
      const SourcePos at = line.pos();
      if (expression) {
        // PRMR (A10) EXPRESSION (A70); free format: the name, a comma, the expression.
        std::string head = text.substr(0, std::min<std::size_t>(10, text.size()));
        std::string rest = text.size() > 10 ? text.substr(10) : "";
        if (const auto comma = text.find(','); comma != std::string::npos && comma < 10) {
          head = text.substr(0, comma);
          rest = text.substr(comma + 1);
        }
        char type;
        std::string name;
        if (!type_and_name(head, type, name))
          throw InputError(at, "PRMR of " + kw, "parameter without a name");
        const std::string field = "EXPRESSION of " + kw;
        const std::string expr = trim(rest);
        if (type == 'C') {
          define(name, make('C', expr, at, field), local, field);
          continue;
        }
        const double v = evaluate_expression(expr, *this, at, field);
        define(name, make(type, format_value(v), at, field), local, field);
        continue;
      }
      // Up to four pairs per card: "R name" (A10) and the value (A10).
      std::vector<std::string> f;
      if (text.find(',') != std::string::npos) {
        std::size_t start = 0;
        for (;;) {
          const auto comma = text.find(',', start);
          f.push_back(trim(text.substr(start, comma == std::string::npos ? comma : comma - start)));
          if (comma == std::string::npos) break;
          start = comma + 1;
        }
        // "R,name,value": a lone type letter joins the name after it.
        std::vector<std::string> joined;
        for (std::size_t k = 0; k < f.size(); ++k) {
          const bool letter = f[k].size() == 1 && std::isalpha(static_cast<unsigned char>(f[k][0]));
          if (letter && joined.size() % 2 == 0 && k + 1 < f.size()) {
            joined.push_back(f[k] + " " + f[k + 1]);
            ++k;
          } else {
            joined.push_back(f[k]);
          }
        }
        f = std::move(joined);
      } else {
        for (std::size_t c = 0; c < text.size() && f.size() < 8; c += 10)
          f.push_back(trim(text.substr(c, 10)));
      }
      for (std::size_t k = 0; k < f.size(); k += 2) {
        char type;
        std::string name;
        const std::string pf = "PRMR" + std::to_string(k / 2 + 1) + " of " + kw;
        if (!type_and_name(f[k], type, name)) continue;
        const std::string vf = "VAL" + std::to_string(k / 2 + 1) + " of " + kw;
        const std::string value = k + 1 < f.size() ? f[k + 1] : "";
        if (value.empty() && type != 'C')
          throw InputError(at, vf, "parameter " + name + " has no value");
        define(name, make(type, value, at, vf), local, pf);
      }
    }
  }
}

const Parameter* Parameters::find(std::string_view name, const std::string& file) const {
  const std::string key = upper(name);
  if (!local_.empty())
    if (const auto it = local_.find({file, key}); it != local_.end()) return &it->second;
  const auto it = global_.find(key);
  return it == global_.end() ? nullptr : &it->second;
}

std::optional<std::string> Parameters::substitute(std::string_view value, const SourcePos& pos,
                                                  const std::string& field) const {
  std::size_t at = 0;
  bool negative = false;
  if (!value.empty() && (value[0] == '-' || value[0] == '+')) {
    negative = value[0] == '-';
    at = 1;
  }
  if (at >= value.size() || value[at] != '&') return std::nullopt;
  const std::string name = trim(value.substr(at + 1));
  const Parameter* p = find(name, pos.file.name());
  if (!p) throw InputError(pos, field, "parameter " + upper(name) + " is not defined (*PARAMETER)");
  if (!negative) return p->text;
  if (p->type == 'C')
    throw InputError(pos, field, "the negative of character parameter " + upper(name));
  return p->type == 'I' ? std::to_string(-static_cast<long long>(p->value))
                        : format_value(-p->value);
}

double evaluate_expression(std::string_view text, const Parameters& parameters,
                           const SourcePos& pos, const std::string& field) {
  return Expression(text, parameters, pos, field).evaluate();
}

} // namespace crumple::io::keyword
