#pragma once
/// Errors that reach the user. Two tiers: InputError (bad deck: exit 2) and RunError
/// (error termination during the run: exit 3). Both carry a message that is complete on its own.
#include "core/source.hpp"

#include <stdexcept>
#include <string>

namespace crumple {

/// A deck that cannot be run: names file, line and field.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  InputError(const SourcePos& pos, const std::string& field, const std::string& message)
      : std::runtime_error(format(pos, field, message)) {}
  /// At a line the model kept (a node, an element): the card is read back from its file.
  InputError(const SourceLine& where, const std::string& field, const std::string& message)
      : InputError(SourcePos(where), field, message) {}

  static std::string format(const SourcePos& pos, const std::string& field,
                            const std::string& message) {
    std::string s = pos.file.name() + ":" + std::to_string(pos.line) + ": error";
    if (!field.empty()) s += " in field " + field;
    s += ": " + message;
    if (!pos.card.empty()) s += "\n    " + pos.card;
    return s;
  }
};

/// Error termination during the run (negative volume, NaN, time step collapse).
class RunError : public std::runtime_error {
public:
  explicit RunError(const std::string& what) : std::runtime_error(what) {}
};

} // namespace crumple
