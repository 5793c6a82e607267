#pragma once
// Regular-expression checks on messages, in ECMAScript syntax. They are compiled once, in
// tests/text_search.cpp: <regex> adds seconds of compile time to each file that uses it.
#include <optional>
#include <string>
#include <vector>

namespace sphtest {

// The first match of `pattern` in `text`: the whole match, then each capture group; none when
// nothing matches.
std::optional<std::vector<std::string>> searchPattern(const std::string& text,
                                                      const std::string& pattern);

// The same, where `pattern` must match the whole of `text`.
std::optional<std::vector<std::string>> matchPattern(const std::string& text,
                                                     const std::string& pattern);

}  // namespace sphtest
