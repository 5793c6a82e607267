// thermo_style one | custom KEYWORDS...
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "core/variables.h"
#include "output/thermo.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
std::string keywordList() {
  std::string out;
  for (auto k : thermoKeywordNames()) out += (out.empty() ? "" : " ") + std::string(k);
  return out;
}

// One column: a thermo keyword, v_NAME (an equal-style variable, looked up when printed, as
// in LAMMPS) or c_ID (a compute that gives one number, which must exist now).
std::string parseColumn(const Session& session, const Args& args, size_t i) {
  const std::string& word = args[i];
  if (isThermoKeyword(word)) return word;
  if (word.rfind("v_", 0) == 0) {
    if (!isVariableName(word.substr(2)) || word.size() == 2) {
      args.fail(i, "v_NAME with a variable name of letters, digits and _");
    }
    return word;
  }
  if (word.rfind("c_", 0) == 0) {
    const std::string id = word.substr(2);
    const Compute* compute = session.system().findCompute(id);
    if (!compute) args.failWith(i, fmt::format("no compute '{}' ({}); define it first", id, word));
    if (compute->perParticle()) {
      args.failWith(i, fmt::format("compute '{}' ({}) is per-particle; reduce it to one number "
                                   "first (compute ID GROUP reduce max {})",
                                   id, word, word));
    }
    return word;
  }
  if (word.rfind("f_", 0) == 0) {
    const std::string id = word.substr(2);
    const System& s = session.system();
    const Fix* fix = s.findFix(id);
    if (!fix) args.failWith(i, fmt::format("no fix '{}' ({}); define it first", id, word));
    if (!fix->scalar(s)) {
      args.failWith(
          i, fmt::format("fix '{}' ({}, {}) gives no number for f_ID", id, word, fix->style()));
    }
    return word;
  }
  args.fail(i, fmt::format("a thermo keyword ({}), v_NAME, c_ID or f_ID", keywordList()));
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 1, -1, "one or custom KEYWORDS...");
  const size_t style = args.choice(1, {"one", "custom"}, "one or custom");
  std::vector<std::string> columns;
  if (style == 0) {
    args.expectCount(2, 0, 0, "nothing after one");
    columns = ThermoSettings().columns;
  } else {
    args.expectCount(2, 1, -1, "at least one keyword after custom");
    for (size_t i = 2; i < args.size(); ++i) columns.push_back(parseColumn(session, args, i));
  }
  // As in LAMMPS, a new thermo_style drops the thermo_modify settings, back to the defaults
  // of the units (norm yes under units lj).
  ThermoSettings& thermo = session.system().thermo;
  ThermoSettings fresh;
  fresh.every = thermo.every;
  fresh.normalize = session.system().units == "lj";
  fresh.columns = std::move(columns);
  thermo = std::move(fresh);
}
}  // namespace

Entry thermoStyleEntry() {
  return {EntryKind::Command,
          "thermo_style",
          "choose the thermo columns",
          "thermo_style one | custom KEYWORDS...",
          R"help(Chooses the columns of the thermo output. As in LAMMPS, it resets everything
thermo_modify set (formats, line style, lost, norm) and compute_modify thermo_temp, to the
defaults of the units (norm yes under units lj, no otherwise).

Styles:
  one               step time dt atoms ke rhomin rhomax pmax (the default)
  custom KEYWORDS   any of:
    step    the step number            time    the simulated time (s)
    dt      the time step (s)          atoms   the number of particles
    ke      kinetic energy sum 1/2 m v^2 (J)
    rhomin, rhomax   smallest and largest density (kg/m^3)
    pmin, pmax       smallest and largest pressure (Pa)
    vmax    the largest speed (m/s)
    neigh   candidate pairs the pair loop visits (its tiles' lanes)
    cpu     seconds since the run began
    tps     steps per second of wall time
    temp    the kinetic temperature 2 KE / (dof k_B) in K, dof = dimension x particles - the
            dimension, as LAMMPS's (compute_modify thermo_temp extra/dof changes the latter)
    pe      potential energy (J): 0, since SPH forces have no potential, as in LAMMPS's SPH
            styles
    etotal  ke + pe (J)
    vol     the box's volume (m^3), its area in 2D (m^2)
    press   the pressure (Pa) as LAMMPS's compute pressure: (sum m v^2 + W)/(d vol), with
            W = sum over pairs of x_ab . f_ab, the pair forces' virial (fixes add none). The
            run computes W, one more pass over the pairs, at the steps that print thermo
            when a column or a v_NAME column's variable names press; elsewhere press is an
            error
    v_NAME  an equal-style variable, evaluated when printed (an undefined variable is an
            error then)
    c_ID    a compute that gives one number (compute ID G reduce ...); it must exist now
    f_ID    a fix's number, as LAMMPS's: fix gravity's potential energy -sum m g.x (extensive),
            fix dt/reset's last step that changed the time step

Examples:
  thermo_style one
  compute rmax all reduce max rho
  thermo_style custom step time atoms ke rhomax pmax vmax c_rmax v_surge)help",
          run};
}

}  // namespace sph::commands
