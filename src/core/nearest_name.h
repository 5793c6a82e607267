#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

// The candidate closest to `name` by edit distance, when it is close enough to be a likely
// typo (at most a third of the name's length, at least 1, and at most 3 edits), or that
// starts with `name`. Used for "did you mean ...?" in errors.
std::optional<std::string> nearestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

}  // namespace sph
