#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "state/thermo_settings.h"

namespace sph {

struct System;
class ExpressionHost;

class Variables;

// The thermo keywords: step time dt atoms ke rhomin rhomax pmin pmax vmax neigh cpu tps temp pe
// etotal vol press.
const std::vector<std::string_view>& thermoKeywordNames();
bool isThermoKeyword(std::string_view name);
// step, atoms and neigh are counts, printed with the integer format.
bool isIntegerThermoKeyword(std::string_view name);

// The value of a thermo keyword over the owned particles (ke = sum 1/2 m v^2; rhomin, rhomax,
// pmin, pmax, vmax = max |v|: 0 without particles; cpu, tps, neigh from `stats`); nullopt for
// a name that is not a keyword.
std::optional<double> thermoKeyword(const System& system, const RunStats& stats,
                                    const std::string& name);

// Whether thermo output asks for press (the pair forces' virial), as a column or in an
// equal-style variable a v_NAME column names: the run then computes the virial at the steps
// that print thermo.
bool thermoUsesPress(const ThermoSettings& settings, const Variables& variables);

// A printf conversion thermo_modify accepts: one %[flags][width][.precision] conversion,
// integer (d i) or real (e E f F g G), with any text around it ("%%" for a percent sign).
struct ThermoFormat {
  enum class Kind { Integer, Real } kind = Kind::Real;
  int width = 0;             // the field width given (0: none)
  bool leftAligned = false;  // '-' flag
};
std::optional<ThermoFormat> parseThermoFormat(std::string_view format);

// The formats used without thermo_modify: integers %10d, reals %14.8g (one-line style);
// YAML rows print integers and reals in full (shortest exact text) unless a format is set.
inline constexpr const char* kThermoIntFormat = "%10d";
inline constexpr const char* kThermoFloatFormat = "%14.8g";

// Thermo output for ThermoSettings::columns: keywords, v_NAME (an equal-style variable,
// evaluated through `host`) and c_ID (a global compute's scalar). One-line style: a header of
// column names right-aligned over columns of the formats' width, one space apart. YAML style
// (thermo_modify line yaml), as LAMMPS writes it:
//   ---
//   keywords: ['step', 'time', ...]
//   data:
//     - [0, 0, ...]
//   ...
// The strings have no trailing newline; footer() is "" for the one-line style.
class ThermoOutput {
 public:
  ThermoOutput(const System& system, const ThermoSettings& settings, const RunStats& stats,
               ExpressionHost& host);
  std::string header() const;
  // Throws RunError "thermo: ..." when a column cannot be evaluated (an undefined variable,
  // a compute that no longer exists, an expression error).
  std::string line() const;
  std::string footer() const;

 private:
  double value(const std::string& column) const;  // normalised where thermo_modify norm says
  double rawValue(const std::string& column) const;
  bool extensive(const std::string& column) const;
  bool isInteger(const std::string& column) const;
  // The format for a column (thermo_modify format COLUMN, then int/float, then default).
  std::string formatOf(const std::string& column) const;
  size_t widthOf(const std::string& column) const;

  const System& system_;
  const ThermoSettings& settings_;
  const RunStats& stats_;
  ExpressionHost& host_;
};

// What the run loop prints: the header before the first line of a run, a line at every thermo
// step, the footer after the last line ("" unless YAML: then "...").
std::string thermoHeader(const System& system, const ThermoSettings& settings,
                         const RunStats& stats, ExpressionHost& host);
std::string thermoLine(const System& system, const ThermoSettings& settings, const RunStats& stats,
                       ExpressionHost& host);
std::string thermoFooter(const ThermoSettings& settings);

}  // namespace sph
