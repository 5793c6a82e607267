#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sph {

class Session;

// What TAB may complete: candidates for the word `partial`, given the text of the line before
// it. Command names first on a line; style names after `pair_style`, `fix ID GROUP`,
// `region ID`, `dump ID GROUP`, `compute ID GROUP`; group names, variable names after `v_`
// and `${`, keyword choices. `wantsFileName` is set where a file name is expected.
struct Completion {
  std::vector<std::string> candidates;  // sorted, unique, each starting with `partial`
  bool wantsFileName = false;
  char appendAfter = ' ';  // what to put after a unique match ('}' after `${name`)
};

Completion completeWord(const Session& session, std::string_view lineBefore,
                        std::string_view partial);

}  // namespace sph
