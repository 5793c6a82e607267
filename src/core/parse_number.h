#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace sph {

// Strict number parsing for input words: the whole word must be one finite number.
// "1e-3", "1484.", "+2" and ".5" are numbers; "1e-3x", "nan", "inf", "1e400", "" are not.
std::optional<double> parseReal(std::string_view word);

// A whole word that is an integer in range: "12", "-3", "+4"; not "1.0", "1e3" or "12a".
std::optional<std::int64_t> parseInteger(std::string_view word);

}  // namespace sph
