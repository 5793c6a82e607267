#include "shell/substitute.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/error.h"
#include "shell/words.h"

namespace sph {

namespace {
// Finds the `)` closing the `(` at `open`, counting nested parentheses.
size_t matchingParenthesis(std::string_view text, size_t open) {
  int depth = 0;
  for (size_t i = open; i < text.size(); ++i) {
    if (text[i] == '(') ++depth;
    if (text[i] == ')' && --depth == 0) return i;
  }
  return std::string_view::npos;
}
}  // namespace

std::string substituteVariables(std::string_view line, const SubstitutionRules& rules) {
  std::vector<bool> quoted(line.size(), false);
  scanQuotes(line, [&](size_t i, bool q) { quoted[i] = q; });
  std::string out;
  out.reserve(line.size());
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] != '$' || quoted[i]) {
      out.push_back(line[i]);
      continue;
    }
    const size_t dollar = i;
    try {
      if (i + 1 >= line.size() || std::isspace(static_cast<unsigned char>(line[i + 1]))) {
        throw InputError::atColumn("substitution: expected a variable name after '$'", dollar);
      }
      if (line[i + 1] == '{') {
        const size_t close = line.find('}', i + 2);
        if (close == std::string_view::npos) {
          throw InputError::atColumn("substitution: missing '}' after '${'", dollar);
        }
        const std::string name(line.substr(i + 2, close - i - 2));
        if (name.empty()) throw InputError::atColumn("substitution: empty name in '${}'", dollar);
        out += rules.variable(name);
        i = close;
      } else if (line[i + 1] == '(') {
        const size_t close = matchingParenthesis(line, i + 1);
        if (close == std::string_view::npos) {
          throw InputError::atColumn("substitution: missing ')' after '$('", dollar);
        }
        std::string expression(line.substr(i + 2, close - i - 2));
        std::string format;
        // A format follows the last ':' when what follows starts with '%'.
        const size_t colon = expression.rfind(':');
        if (colon != std::string::npos && colon + 1 < expression.size() &&
            expression[colon + 1] == '%') {
          format = expression.substr(colon + 1);
          expression.resize(colon);
        }
        out += rules.immediate(expression, format);
        i = close;
      } else {
        out += rules.variable(std::string(1, line[i + 1]));
        i += 1;
      }
    } catch (const InputError& e) {
      if (e.column() >= 0) throw;
      throw InputError::atColumn(e.what(), dollar);
    }
  }
  return out;
}

std::string formatNumber(double value, const std::string& format) {
  if (format.empty()) {
    // LAMMPS writes an equal-style variable's value with %.15g, so that a count computed in
    // floating point, such as 15/dt = 49999.99999999999, substitutes as the count 50000 that
    // its scripts expect (run ${nrun}). Only such a near-integer is rounded: any other value
    // keeps the shortest text that reads back exactly.
    const double whole = std::nearbyint(value);
    if (whole != value && std::isfinite(value) && std::abs(value) < 1e15) {
      char text[64];
      std::snprintf(text, sizeof text, "%.15g", value);
      if (std::strtod(text, nullptr) == whole) return fmt::format("{}", whole);
    }
    return fmt::format("{}", value);
  }
  // Exactly one conversion: %[flags][width][.precision](e|E|f|F|g|G), nothing else but text.
  size_t i = format.find('%');
  const auto bad = [&] {
    return InputError(
        "format: expected one floating-point conversion such as %.3g or %10.4f, got '" + format +
        "'");
  };
  if (i == std::string::npos || format.find('%', i + 1) != std::string::npos) throw bad();
  ++i;
  while (i < format.size() && std::string_view("-+ #0").find(format[i]) != std::string_view::npos)
    ++i;
  while (i < format.size() && std::isdigit(static_cast<unsigned char>(format[i]))) ++i;
  if (i < format.size() && format[i] == '.') {
    ++i;
    while (i < format.size() && std::isdigit(static_cast<unsigned char>(format[i]))) ++i;
  }
  if (i >= format.size() || std::string_view("eEfFgG").find(format[i]) == std::string_view::npos) {
    throw bad();
  }
  char buffer[512];
  const int n = std::snprintf(buffer, sizeof buffer, format.c_str(), value);
  if (n < 0 || n >= static_cast<int>(sizeof buffer)) throw bad();
  return std::string(buffer, static_cast<size_t>(n));
}

}  // namespace sph
