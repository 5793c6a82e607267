#pragma once
#include <functional>
#include <string>
#include <string_view>

namespace sph {

// How `$` references are resolved: the text of a named variable (`${name}`, `$x`) and the
// value of an immediate expression (`$(expr)` or `$(expr:%.3g)`, format may be empty).
struct SubstitutionRules {
  std::function<std::string(const std::string& name)> variable;
  std::function<std::string(const std::string& expression, const std::string& format)> immediate;
};

// Replaces every `${name}`, `$x` and `$(expr[:format])` outside quotes. Substituted text is
// not scanned again. Throws InputError (with the column of the `$`) on a malformed reference
// or when a rule throws.
std::string substituteVariables(std::string_view line, const SubstitutionRules& rules);

// Formats a number with a user's printf-style format for one double ("%.3g", "%10.4f",
// "%e"); an empty format gives the shortest text that reads back as the same number, except
// that a value %.15g writes as an integer is that integer (LAMMPS's %.15g for ${name}: 15/dt
// = 49999.99999999999 gives 50000).
// Throws InputError when the format is not exactly one floating-point conversion.
std::string formatNumber(double value, const std::string& format);

}  // namespace sph
