#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sph {

// `thermo`, `thermo_style`, `thermo_modify`: what the run loop prints every `every` steps.
struct ThermoSettings {
  int every = 0;  // 0: only the first and last step of a run
  std::vector<std::string> columns{"step", "time", "dt", "atoms", "ke", "rhomin", "rhomax", "pmax"};
  bool yaml = false;                                // thermo_modify line yaml
  std::string formatInt, formatFloat;               // thermo_modify format int|float F
  std::map<std::string, std::string> formatColumn;  // thermo_modify format COLUMN F
  bool lostIgnore = false;                          // thermo_modify lost ignore
  // thermo_modify norm yes: the extensive columns (ke pe etotal, c_ID of a sum) per particle.
  bool normalize = false;
  // compute_modify thermo_temp extra/dof N: the degrees of freedom temp takes off (default:
  // the dimension).
  std::optional<double> extraDof;
};

// Run-time figures thermo can print: cpu (s since the run began), tps (steps/s), neigh
// (pairs in the neighbour list).
struct RunStats {
  double cpuSeconds = 0.0;
  double stepsPerSecond = 0.0;
  double neighborPairs = 0.0;
};

}  // namespace sph
