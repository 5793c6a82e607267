// thermo_modify format int|float|COLUMN F | format none | line one|yaml | lost error|ignore ...
#include <fmt/format.h>

#include <algorithm>

#include "app/session.h"
#include "commands/commands.h"
#include "core/parse_number.h"
#include "output/thermo.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
// `format ...` starting at word i; returns the index after it.
size_t parseFormat(const Args& args, size_t i, ThermoSettings& t) {
  const std::string& what = args.word(
      i + 1, "int, float, none, or a thermo_style column (its name or its number) after format");
  if (what == "none") {
    t.formatInt.clear(), t.formatFloat.clear(), t.formatColumn.clear();
    return i + 2;
  }
  const std::string& format = args.word(i + 2, "a printf format such as %10d or %14.8g");
  const auto parsed = parseThermoFormat(format);
  if (what == "int") {
    if (!parsed || parsed->kind != ThermoFormat::Kind::Integer) {
      args.fail(i + 2, "an integer format with one %d conversion, such as %8d");
    }
    t.formatInt = format;
  } else if (what == "float") {
    if (!parsed || parsed->kind != ThermoFormat::Kind::Real) {
      args.fail(i + 2, "a real-number format with one %e, %f or %g conversion, such as %12.6g");
    }
    t.formatFloat = format;
  } else {
    std::string column = what;
    if (const auto n = parseInteger(what)) {
      if (*n < 1 || *n > static_cast<std::int64_t>(t.columns.size())) {
        args.fail(i + 1, fmt::format("a column number from 1 to {}", t.columns.size()));
      }
      column = t.columns[static_cast<size_t>(*n - 1)];
    } else if (std::find(t.columns.begin(), t.columns.end(), what) == t.columns.end()) {
      std::string names;
      for (const auto& c : t.columns) names += " " + c;
      args.fail(i + 1,
                fmt::format("int, float, none or a thermo_style column ({})", names.substr(1)));
    }
    if (!parsed) {
      args.fail(i + 2, "a printf format with one %d, %e, %f or %g conversion, such as %14.8g");
    }
    t.formatColumn[column] = format;
  }
  return i + 3;
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "format ..., line one|yaml, lost error|ignore or norm yes|no");
  ThermoSettings t = session.system().thermo;  // changed only when every word is valid
  for (size_t i = 1; i < args.size();) {
    const size_t keyword =
        args.choice(i, {"format", "line", "lost", "norm"}, "format, line, lost or norm");
    if (keyword == 0) {
      i = parseFormat(args, i, t);
    } else if (keyword == 3) {
      t.normalize = args.choice(i + 1, {"no", "yes"}, "yes or no after norm") == 1;
      i += 2;
    } else if (keyword == 1) {
      t.yaml = args.choice(i + 1, {"one", "yaml"}, "one or yaml after line") == 1;
      i += 2;
    } else {
      t.lostIgnore = args.choice(i + 1, {"error", "ignore"}, "error or ignore after lost") == 1;
      i += 2;
    }
  }
  session.system().thermo = std::move(t);
}
}  // namespace

Entry thermoModifyEntry() {
  return {EntryKind::Command,
          "thermo_modify",
          "change thermo formats, line style, lost particles, normalisation",
          "thermo_modify format int|float|COLUMN F | format none | line one|yaml | "
          "lost error|ignore | norm yes|no ...",
          R"help(Changes how thermo lines are printed; several keywords may follow each other.
A later thermo_style resets all of them.

Keywords:
  format int F      printf format of the integer columns (step atoms neigh); default %10d
  format float F    printf format of the other columns; default %14.8g
  format COLUMN F   the format of one column of thermo_style, named (pmax, v_h, c_rmax) or
                    numbered from 1; F may then be an integer or a real conversion
  format none       back to the default formats
                    F: one conversion %[flags][width][.precision] with d or i (integers) or
                    e f g E G (reals); other text is copied, %% prints a %. Columns are as
                    wide as the format's width or the column name, whichever is wider.
  line one          one line per thermo step under a header of column names (the default)
  line yaml         YAML, as LAMMPS writes it: `---`, `keywords: [...]`, `data:`, one
                    `  - [values]` row per thermo step, `...` at the end of a run; values in
                    full precision unless a format is set
  lost error        a particle leaving through a fixed boundary stops the run (default)
  lost ignore       such particles are dropped and counted
  norm yes          the extensive columns (ke, pe, etotal, and c_ID of a compute reduce
                    sum) divided by the number of particles, as LAMMPS's norm yes
  norm no           as they are (the default, as in LAMMPS's units si)

Examples:
  thermo_modify format float %12.6g format step %8d
  thermo_modify line yaml lost ignore
  thermo_modify norm no)help",
          run};
}

}  // namespace sph::commands
