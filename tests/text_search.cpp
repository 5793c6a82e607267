#include "text_search.h"

#include <regex>

namespace sphtest {

namespace {
std::vector<std::string> groups(const std::smatch& m) {
  std::vector<std::string> out;
  for (const auto& g : m) out.push_back(g.str());
  return out;
}
}  // namespace

std::optional<std::vector<std::string>> searchPattern(const std::string& text,
                                                      const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return std::nullopt;
  return groups(m);
}

std::optional<std::vector<std::string>> matchPattern(const std::string& text,
                                                     const std::string& pattern) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(pattern))) return std::nullopt;
  return groups(m);
}

}  // namespace sphtest
