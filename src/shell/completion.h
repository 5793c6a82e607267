#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace sph {

class Session;

// What TAB may complete: candidates for the word `partial`, given the text of the line before
// it. Command names first on a line; style names after `pair_style`, `fix ID GROUP`,
// `region ID`, `dump ID GROUP`, `compute ID GROUP`, `write_dump GROUP`; existing group, region,
// fix, compute and dump IDs wherever a command takes one; variable names after `v_` and `${`,
// compute and fix IDs after `c_` and `f_`, thermo keywords after `thermo_style custom`, the
// fields of dump custom, dump vtu, write_dump and compute reduce, keyword choices. `wantsFileName`
// is set where a file name is expected (include, log, jump, read_data, read_restart, write_data,
// write_restart, write_dump, restart, dump's FILE).
struct Completion {
  std::vector<std::string> candidates;  // sorted, unique, each starting with `partial`
  bool wantsFileName = false;
  char appendAfter = ' ';  // what to put after a unique match ('}' after `${name`)
};

Completion completeWord(const Session& session, std::string_view lineBefore,
                        std::string_view partial);

}  // namespace sph
