#include "output/thermo.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/communicator.h"
#include "core/error.h"
#include "core/expression.h"
#include "core/variables.h"
#include "state/system.h"

namespace sph {

namespace {
const std::vector<std::string_view> kKeywords = {
    "step", "time",  "dt",  "atoms", "ke",   "rhomin", "rhomax", "pmin", "pmax",
    "vmax", "neigh", "cpu", "tps",   "temp", "pe",     "etotal", "vol",  "press"};

// Boltzmann's constant in SI units (J/K), exact since 2019, as LAMMPS's units si.
constexpr double kBoltzmann = 1.380649e-23;

double kineticEnergy(const Particles& P) {
  double ke = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) ke += 0.5 * P.mass[i] * P.v[i].squaredNorm();
  return world().sum(ke);
}

// Minimum and maximum of a per-particle quantity over the owned particles of all ranks (0, 0
// if none).
template <typename F>
std::pair<double, double> range(const Particles& P, F&& value) {
  const Communicator& comm = world();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < P.owned(); ++i) {
    const double v = value(i);
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (comm.sum(static_cast<std::int64_t>(P.owned())) == 0) return {0.0, 0.0};
  return {comm.min(lo), comm.max(hi)};
}

// Where the one conversion of a valid format is (the conversion character's index).
std::optional<std::pair<ThermoFormat, size_t>> scanFormat(std::string_view f) {
  std::optional<std::pair<ThermoFormat, size_t>> found;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] != '%') continue;
    if (i + 1 < f.size() && f[i + 1] == '%') {
      ++i;
      continue;
    }
    if (found) return std::nullopt;  // a second conversion
    ThermoFormat format;
    size_t k = i + 1;
    while (k < f.size() && std::string_view("-+ #0").find(f[k]) != std::string_view::npos) {
      if (f[k] == '-') format.leftAligned = true;
      ++k;
    }
    while (k < f.size() && std::isdigit(static_cast<unsigned char>(f[k]))) {
      format.width = format.width * 10 + (f[k] - '0');
      if (format.width > 100) return std::nullopt;
      ++k;
    }
    if (k < f.size() && f[k] == '.') {
      ++k;
      int precision = 0;
      while (k < f.size() && std::isdigit(static_cast<unsigned char>(f[k]))) {
        precision = precision * 10 + (f[k] - '0');
        if (precision > 100) return std::nullopt;
        ++k;
      }
    }
    if (k >= f.size()) return std::nullopt;
    if (f[k] == 'd' || f[k] == 'i') {
      format.kind = ThermoFormat::Kind::Integer;
    } else if (std::string_view("eEfFgG").find(f[k]) != std::string_view::npos) {
      format.kind = ThermoFormat::Kind::Real;
    } else {
      return std::nullopt;
    }
    found = std::make_pair(format, k);
    i = k;
  }
  return found;
}

// printf with a format parseThermoFormat accepted.
std::string printfValue(const std::string& format, double value) {
  const auto scanned = scanFormat(format);
  if (!scanned) return fmt::format("{}", value);
  char buffer[256];
  int n;
  if (scanned->first.kind == ThermoFormat::Kind::Integer) {
    std::string f = format;
    f.insert(scanned->second, "ll");
    const double clamped = std::isfinite(value) ? value : 0.0;
    n = std::snprintf(buffer, sizeof buffer, f.c_str(),
                      static_cast<long long>(std::llround(clamped)));
  } else {
    n = std::snprintf(buffer, sizeof buffer, format.c_str(), value);
  }
  if (n < 0) return fmt::format("{}", value);
  return std::string(buffer, std::min(static_cast<size_t>(n), sizeof buffer - 1));
}

std::string trim(const std::string& text) {
  const size_t first = text.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(' ') - first + 1);
}

// A real number as YAML reads it: shortest exact text, .nan and .inf for the others.
std::string yamlReal(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", v);
}
}  // namespace

const std::vector<std::string_view>& thermoKeywordNames() {
  return kKeywords;
}

bool isThermoKeyword(std::string_view name) {
  return std::find(kKeywords.begin(), kKeywords.end(), name) != kKeywords.end();
}

bool isIntegerThermoKeyword(std::string_view name) {
  return name == "step" || name == "atoms" || name == "neigh";
}

std::optional<double> thermoKeyword(const System& system, const RunStats& stats,
                                    const std::string& name) {
  const Particles& P = system.particles;
  if (name == "step") return static_cast<double>(system.step);
  if (name == "time") return system.time;
  if (name == "dt") return system.dt;
  if (name == "atoms")
    return static_cast<double>(world().sum(static_cast<std::int64_t>(P.owned())));
  if (name == "ke") return kineticEnergy(P);
  // SPH forces come from pressure and viscosity, not from a potential: LAMMPS's SPH pair
  // styles tally no potential energy, and its fixes add theirs only with fix_modify energy
  // yes, which sph does not have. So pe is 0 and etotal is ke, as there.
  if (name == "pe") return 0.0;
  if (name == "etotal") return kineticEnergy(P);
  if (name == "temp") {
    // LAMMPS's compute temp: T = 2 KE / (dof k_B), dof = dimension N - extra (default the
    // dimension, for the momentum of the whole).
    const double n = static_cast<double>(world().sum(static_cast<std::int64_t>(P.owned())));
    const double extra = system.thermo.extraDof.value_or(system.dimension);
    const double dof = system.dimension * n - extra;
    const double kB = system.units == "lj" ? 1.0 : kBoltzmann;  // LAMMPS's lj: k_B = 1
    return dof > 0.0 ? 2.0 * kineticEnergy(P) / (dof * kB) : 0.0;
  }
  if (name == "press") {
    // LAMMPS's compute pressure: P = (Σ m v² + Σ_pairs x_ab·f_ab)/(d V), the kinetic part
    // and the pair forces' virial (sph's fixes, as LAMMPS's by default, add none).
    if (system.pairVirial.step != system.step || !system.box.defined) {
      throw RunError(
          fmt::format("the pair forces' virial, which press needs, is computed only at the "
                      "steps whose thermo output asks for press; step {} has none",
                      system.step));
    }
    const double volume = *thermoKeyword(system, stats, "vol");
    return (2.0 * kineticEnergy(P) + system.pairVirial.value) / (system.dimension * volume);
  }
  if (name == "vol") {
    // The box's volume, its area in 2D (as LAMMPS's vol).
    if (!system.box.defined) return 0.0;
    const Vec3 size = system.box.hi - system.box.lo;
    return system.dimension == 2 ? size.x() * size.y() : size.x() * size.y() * size.z();
  }
  if (name == "rhomin") return range(P, [&](size_t i) { return P.rho[i]; }).first;
  if (name == "rhomax") return range(P, [&](size_t i) { return P.rho[i]; }).second;
  if (name == "pmin") return range(P, [&](size_t i) { return P.p[i]; }).first;
  if (name == "pmax") return range(P, [&](size_t i) { return P.p[i]; }).second;
  if (name == "vmax") return range(P, [&](size_t i) { return P.v[i].norm(); }).second;
  if (name == "neigh") return stats.neighborPairs;
  if (name == "cpu") return stats.cpuSeconds;
  if (name == "tps") return stats.stepsPerSecond;
  return std::nullopt;
}

bool thermoUsesPress(const ThermoSettings& settings, const Variables& variables) {
  const auto mentions = [](const std::string& text) {
    for (size_t at = text.find("press"); at != std::string::npos; at = text.find("press", at + 1)) {
      const auto word = [&](size_t i) {
        return i < text.size() &&
               (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_');
      };
      if ((at == 0 || !word(at - 1)) && !word(at + 5)) return true;
    }
    return false;
  };
  for (const std::string& column : settings.columns) {
    if (column == "press") return true;
    if (column.rfind("v_", 0) == 0) {
      const Variable* v = variables.find(column.substr(2));
      if (v && v->expression && mentions(v->text())) return true;
    }
  }
  return false;
}

std::optional<ThermoFormat> parseThermoFormat(std::string_view format) {
  const auto scanned = scanFormat(format);
  if (!scanned) return std::nullopt;
  return scanned->first;
}

ThermoOutput::ThermoOutput(const System& system, const ThermoSettings& settings,
                           const RunStats& stats, ExpressionHost& host)
    : system_(system), settings_(settings), stats_(stats), host_(host) {}

bool ThermoOutput::isInteger(const std::string& column) const {
  return isIntegerThermoKeyword(column);
}

std::string ThermoOutput::formatOf(const std::string& column) const {
  if (auto it = settings_.formatColumn.find(column); it != settings_.formatColumn.end()) {
    return it->second;
  }
  if (isInteger(column))
    return settings_.formatInt.empty() ? kThermoIntFormat : settings_.formatInt;
  return settings_.formatFloat.empty() ? kThermoFloatFormat : settings_.formatFloat;
}

size_t ThermoOutput::widthOf(const std::string& column) const {
  const auto format = parseThermoFormat(formatOf(column));
  return std::max(column.size(), static_cast<size_t>(format ? format->width : 0));
}

double ThermoOutput::value(const std::string& column) const {
  const double v = rawValue(column);
  if (!settings_.normalize || !extensive(column)) return v;
  const auto n = world().sum(static_cast<std::int64_t>(system_.particles.owned()));
  return n > 0 ? v / static_cast<double>(n) : v;
}

bool ThermoOutput::extensive(const std::string& column) const {
  if (column == "ke" || column == "pe" || column == "etotal") return true;
  if (column.rfind("c_", 0) == 0) {
    const Compute* compute = system_.findCompute(column.substr(2));
    return compute && compute->extensive();
  }
  if (column.rfind("f_", 0) == 0) {
    const Fix* fix = system_.findFix(column.substr(2));
    return fix && fix->scalarIsExtensive();
  }
  return false;
}

double ThermoOutput::rawValue(const std::string& column) const {
  try {
    if (auto v = thermoKeyword(system_, stats_, column)) return *v;
  } catch (const RunError& e) {
    throw RunError(fmt::format("thermo: {}: {}", column, e.what()));
  }
  if (column.rfind("v_", 0) == 0) {
    try {
      return host_.variable(column.substr(2));
    } catch (const ExpressionError& e) {
      throw RunError(fmt::format("thermo: {}: {}", column, e.what()));
    }
  }
  if (column.rfind("c_", 0) == 0) {
    const std::string id = column.substr(2);
    const Compute* compute = system_.findCompute(id);
    if (!compute)
      throw RunError(fmt::format("thermo: compute '{}' ({}) no longer exists", id, column));
    if (compute->perParticle()) {
      throw RunError(
          fmt::format("thermo: compute '{}' ({}) is per-particle, not one number", id, column));
    }
    return compute->scalar(system_);
  }
  if (column.rfind("f_", 0) == 0) {
    const std::string id = column.substr(2);
    const Fix* fix = system_.findFix(id);
    if (!fix) throw RunError(fmt::format("thermo: fix '{}' ({}) no longer exists", id, column));
    if (const auto value = fix->scalar(system_)) return *value;
    throw RunError(fmt::format("thermo: fix '{}' ({}) gives no number", id, column));
  }
  throw RunError(fmt::format("thermo: unknown column '{}'", column));
}

std::string ThermoOutput::header() const {
  if (settings_.yaml) {
    std::string names;
    for (const auto& c : settings_.columns) names += (names.empty() ? "'" : ", '") + c + "'";
    return "---\nkeywords: [" + names + "]\ndata:";
  }
  std::string out;
  for (const auto& c : settings_.columns) {
    const size_t width = widthOf(c);
    const auto format = parseThermoFormat(formatOf(c));
    const bool left = format && format->leftAligned;
    const std::string pad(width - c.size(), ' ');
    out += (out.empty() ? "" : " ") + (left ? c + pad : pad + c);
  }
  return out;
}

std::string ThermoOutput::line() const {
  std::string out;
  for (const auto& c : settings_.columns) {
    const double v = value(c);
    std::string text;
    if (settings_.yaml) {
      const bool formatted = settings_.formatColumn.count(c) != 0 ||
                             !(isInteger(c) ? settings_.formatInt : settings_.formatFloat).empty();
      if (formatted) {
        text = trim(printfValue(formatOf(c), v));
      } else if (isInteger(c)) {
        text = fmt::format("{}", static_cast<long long>(std::llround(v)));
      } else {
        text = yamlReal(v);
      }
      out += (out.empty() ? "" : ", ") + text;
      continue;
    }
    text = printfValue(formatOf(c), v);
    const size_t width = widthOf(c);
    if (text.size() < width) {
      const auto format = parseThermoFormat(formatOf(c));
      const std::string pad(width - text.size(), ' ');
      text = format && format->leftAligned ? text + pad : pad + text;
    }
    out += (out.empty() ? "" : " ") + text;
  }
  return settings_.yaml ? "  - [" + out + "]" : out;
}

std::string ThermoOutput::footer() const {
  return settings_.yaml ? "..." : "";
}

std::string thermoHeader(const System& system, const ThermoSettings& settings,
                         const RunStats& stats, ExpressionHost& host) {
  return ThermoOutput(system, settings, stats, host).header();
}

std::string thermoLine(const System& system, const ThermoSettings& settings, const RunStats& stats,
                       ExpressionHost& host) {
  return ThermoOutput(system, settings, stats, host).line();
}

std::string thermoFooter(const ThermoSettings& settings) {
  return settings.yaml ? "..." : "";
}

}  // namespace sph
