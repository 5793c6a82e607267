#include "core/parse_number.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace sph {

namespace {
// from_chars rejects a leading '+'; users write it, so strip one (but not "+-1").
std::string_view stripPlus(std::string_view word) {
  if (word.size() > 1 && word[0] == '+' && word[1] != '-' && word[1] != '+') word.remove_prefix(1);
  return word;
}
}  // namespace

std::optional<double> parseReal(std::string_view word) {
  word = stripPlus(word);
  if (word.empty()) return std::nullopt;
  // from_chars accepts "inf", "nan" and hex forms; a finite decimal number always starts
  // with a digit, a point or a sign followed by one of those.
  const char lead = word[0] == '-' && word.size() > 1 ? word[1] : word[0];
  if (!(std::isdigit(static_cast<unsigned char>(lead)) || lead == '.')) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] =
      std::from_chars(word.data(), word.data() + word.size(), value, std::chars_format::general);
  if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> parseInteger(std::string_view word) {
  word = stripPlus(word);
  if (word.empty()) return std::nullopt;
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return value;
}

}  // namespace sph
