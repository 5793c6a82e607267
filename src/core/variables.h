#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/expression.h"

namespace sph {

enum class VariableStyle { Index, Loop, Equal, String, Atom };
std::string_view variableStyleName(VariableStyle style);

// One LAMMPS-style variable. Index and loop variables hold a list of values and a cursor that
// `next` advances; equal and atom variables hold a parsed expression, evaluated when used.
struct Variable {
  VariableStyle style = VariableStyle::String;
  std::vector<std::string> values;  // index: the values; string: the one text
  size_t current = 0;               // index/loop: position of the current value
  std::int64_t loopFirst = 1, loopLast = 1;
  bool pad = false;                      // loop: zero-pad to the width of loopLast
  std::optional<Expression> expression;  // equal/atom
  std::string definition;                // the words as the user gave them, for `info`

  // The current value as text (index, loop, string); the expression text otherwise.
  std::string text() const;
};

// The named variables of a session.
class Variables {
 public:
  // Adds or replaces `name`. Following LAMMPS, an existing index or loop variable is left as
  // it is (so `-var` on the command line wins over the script): then returns false.
  // Throws InputError when an existing variable has a different style.
  bool define(const std::string& name, Variable variable);
  bool remove(const std::string& name);
  const Variable* find(const std::string& name) const;
  // `next`: moves to the next value; false (and the variable is deleted) when exhausted.
  bool advance(const std::string& name);
  std::vector<std::string> names() const;
  const std::map<std::string, Variable>& all() const { return variables_; }

 private:
  std::map<std::string, Variable> variables_;
};

// True for a valid variable name: letters, digits and underscores.
bool isVariableName(std::string_view name);

}  // namespace sph
