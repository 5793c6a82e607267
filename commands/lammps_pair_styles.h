#pragma once
// What LAMMPS's SPH pair styles share as sph maps them onto pair_style sph: each style is a
// part (LammpsPairPart) that adds its terms to the mapped PairSphParams and reads its
// pair_coeff words; alone (pair_style sph/idealgas) or in hybrid/overlay. The part's file
// (pair_sph_*.cpp) defines it next to the style's entry.
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/registry.h"
#include "app/session.h"
#include "commands/scene_args.h"
#include "shell/args.h"
#include "sph/pair_sph_params.h"

namespace sph::commands {

// The pairs of types a pair_coeff line names: I and J.
struct CoeffTypes {
  IntRange i, j;
  int ntypes = 0;
  template <typename F>
  void forEach(F&& f) const {
    for (std::int64_t a = i.lo; a <= i.hi; ++a) {
      for (std::int64_t b = j.lo; b <= j.hi; ++b) f(static_cast<int>(a), static_cast<int>(b));
    }
  }
};

struct LammpsPairPart {
  const char* name;        // as pair_style names it: "sph/rhosum"
  const char* words;       // its pair_style words after the name ("" or "N")
  const char* coeffWords;  // its pair_coeff words after I J (and the name in hybrid): "D h"
  // Adds the part from its pair_style words args[first], args[first + 1], ...
  void (*add)(PairSphParams& pair, const Args& args, size_t first);
  // Reads its pair_coeff words from args[first], for the pairs of `types`; changes `pair` only
  // when all are valid.
  void (*coeff)(PairSphParams& pair, const Args& args, size_t first, const CoeffTypes& types);
};

const LammpsPairPart& rhosumPart();
const LammpsPairPart& idealGasPart();
const LammpsPairPart& taitWaterPart();
const LammpsPairPart& taitWaterMorrisPart();
const LammpsPairPart& heatConductionPart();
const LammpsPairPart& ljPart();
// Every part, for hybrid/overlay.
inline std::vector<const LammpsPairPart*> lammpsPairParts() {
  return {&rhosumPart(),          &idealGasPart(),       &taitWaterPart(),
          &taitWaterMorrisPart(), &heatConductionPart(), &ljPart()};
}

// The pair style before any part: Lucy's kernel, H from the first pair_coeff.
inline PairSphParams lammpsPairBase() {
  PairSphParams pair;
  pair.kernel = KernelKind::Lucy;
  pair.lammps = LammpsPairExtras{};
  return pair;
}

// What LAMMPS's fluid styles (sph/idealgas, sph/taitwater, sph/taitwater/morris) compute
// besides their forces: P from `eos`, dρ/dt, and de/dt in the averaged form.
inline void addLammpsFluid(PairSphParams& pair, const EosParams& eos) {
  pair.lammps->eos = eos;
  pair.lammps->continuity = true;
  pair.lammps->averagedEnergy = true;
}

// Makes `pair` the scene's pair style under the name `style`, with these parts; their
// pair_coeff lines come next.
inline void selectLammpsPairStyle(System& s, const PairSphParams& pair, std::string style,
                                  const std::vector<const LammpsPairPart*>& parts) {
  s.pair = pair;
  s.pairStyle = std::move(style);
  s.pairParts.clear();
  for (const LammpsPairPart* part : parts) s.pairParts.push_back({part->name, false});
  s.interacts.clear();
}

// `value`, the coefficient that word i gives, must equal what an earlier pair_coeff set
// (`earlier`, 0 when none has): sph has one kernel and one set of terms for all type pairs.
// The values are compared as sph keeps them; the message shows them as the script wrote them
// (`shownEarlier`, `shownValue`) where sph keeps them converted.
inline void requireSameCoefficient(const Args& args, size_t i, const char* name, double earlier,
                                   double value, double shownEarlier, double shownValue) {
  if (earlier != 0.0 && earlier != value) {
    args.failWith(i, fmt::format("sph keeps one {} for all pairs of types: an earlier pair_coeff "
                                 "gave {:.15g}, this one {:.15g}",
                                 name, shownEarlier, shownValue));
  }
}
inline void requireSameCoefficient(const Args& args, size_t i, const char* name, double earlier,
                                   double value) {
  requireSameCoefficient(args, i, name, earlier, value, earlier, value);
}

// Words first and first + 1 are Tait's rho0 and c0 (sph/taitwater, sph/taitwater/morris):
// LAMMPS's B = c0^2 rho0/7, with gamma 7.
inline void taitCoefficients(PairSphParams& pair, const Args& args, size_t first) {
  const double rho0 = args.positiveReal(first, "rho0, the reference density in kg/m^3 (> 0)");
  const double c0 = args.positiveReal(first + 1, "c0, the sound speed in m/s (> 0)");
  EosParams& eos = *pair.lammps->eos;
  requireSameCoefficient(args, first, "reference density rho0", eos.rho0, rho0);
  requireSameCoefficient(args, first + 1, "sound speed c0", eos.B, c0 * c0 * rho0 / 7.0,
                         std::sqrt(7.0 * eos.B / rho0), c0);
  eos.rho0 = rho0;
  eos.B = c0 * c0 * rho0 / 7.0;
}

// Word i is LAMMPS's h, the kernel's support (2 H): the same for every part and pair_coeff.
inline double lammpsSupport(const PairSphParams& pair, const Args& args, size_t i) {
  const double support =
      args.positiveReal(i, "h, LAMMPS's kernel support (2 H) in m (a positive number)");
  requireSameCoefficient(args, i, "kernel support h", 2.0 * pair.h, support);
  return support;
}

// Words first and first + 1 are `viscosity h` of a fluid with Monaghan's viscosity on c_a + c_b
// (sph/idealgas, sph/lj): LAMMPS's alpha, mapped to sph's as alpha_sph = 2 alpha / cRatio (2:
// sph's mu has H = h/2; cRatio: sph's sound speed over LAMMPS's), with eta^2 = 0.01 h^2.
// Returns the support h.
inline double localViscosityCoefficients(PairSphParams& pair, const Args& args, size_t first,
                                         double cRatio) {
  const double alpha =
      args.nonNegativeReal(first, "viscosity, LAMMPS's artificial viscosity alpha (>= 0)");
  const double support = lammpsSupport(pair, args, first + 1);
  const double mapped = 2.0 * alpha / cRatio;
  requireSameCoefficient(args, first, "artificial viscosity", pair.artVisc->alpha, mapped,
                         0.5 * cRatio * pair.artVisc->alpha, alpha);
  pair.artVisc->alpha = mapped;
  pair.artVisc->eta2 = 0.01 * support * support;
  pair.h = 0.5 * support;
  return support;
}

// pair_style PART WORDS: the part alone.
inline void runLammpsPart(Session& session, const Args& args, const LammpsPairPart& part) {
  const size_t words = std::string(part.words).empty() ? 0 : 1;
  args.expectCount(2, words, static_cast<long>(words),
                   words ? fmt::format("{} (then pair_coeff I J {})", part.words, part.coeffWords)
                         : fmt::format("no arguments (the coefficients go to pair_coeff I J {})",
                                       part.coeffWords));
  PairSphParams pair = lammpsPairBase();
  part.add(pair, args, 2);
  selectLammpsPairStyle(session.system(), pair, part.name, {&part});
}

// pair_coeff I J COEFFICIENTS for the part alone.
inline CoeffTypes coeffTypes(const System& s, const Args& args) {
  return {typeRange(args, 1, s.ntypes), typeRange(args, 2, s.ntypes), s.ntypes};
}

inline bool coeffLammpsPart(Session& session, const Args& args, const LammpsPairPart& part) {
  System& s = session.system();
  PairSphParams pair = *s.pair;
  part.coeff(pair, args, 3, coeffTypes(s, args));
  s.pair = pair;
  s.pairParts.front().coefficients = true;
  return true;
}

// The entry of pair_style PART alone: its run and its pair_coeff.
template <const LammpsPairPart& (*Part)()>
Entry lammpsPartEntry(const char* summary, const char* usage, const char* help) {
  return {
      EntryKind::PairStyle,
      Part().name,
      summary,
      usage,
      help,
      [](Session& session, const Args& args) { runLammpsPart(session, args, Part()); },
      [](Session& session, const Args& args) { return coeffLammpsPart(session, args, Part()); }};
}

// The words from `first` to the end must be `count` of them, for `part`'s pair_coeff.
inline void expectCoeffCount(const Args& args, size_t first, size_t count,
                             const LammpsPairPart& part) {
  args.expectCount(
      first, count, static_cast<long>(count),
      fmt::format("{} after I J{} (pair_coeff I J {}{})", part.coeffWords,
                  first > 3 ? fmt::format(" {}", part.name) : std::string(),
                  first > 3 ? fmt::format("{} ", part.name) : std::string(), part.coeffWords));
}

inline const LammpsPairPart* findLammpsPart(std::string_view name) {
  for (const LammpsPairPart* part : lammpsPairParts()) {
    if (name == part->name) return part;
  }
  return nullptr;
}

inline std::string lammpsPartNames() {
  std::string names;
  for (const LammpsPairPart* part : lammpsPairParts()) {
    names += (names.empty() ? "" : ", ") + std::string(part->name);
  }
  return names;
}

// pair_style hybrid/overlay or hybrid: the parts named from word 2 on, each with its own
// words, added to one pair style (hybrid: one part only).
inline void selectLammpsParts(Session& session, const Args& args, bool overlay) {
  args.expectCount(2, 1, -1, "STYLE [ARGS] ... (LAMMPS's SPH pair styles)");
  PairSphParams pair = lammpsPairBase();
  std::vector<const LammpsPairPart*> parts;
  const LammpsPairPart* fluid = nullptr;  // the part that gives the pressure
  size_t second = 0;                      // the word of the second style
  for (size_t i = 2; i < args.size();) {
    if (parts.size() == 1) second = i;
    const LammpsPairPart* part = findLammpsPart(args[i]);
    if (!part) args.fail(i, fmt::format("one of LAMMPS's SPH pair styles ({})", lammpsPartNames()));
    for (const LammpsPairPart* seen : parts) {
      if (seen == part) args.failWith(i, fmt::format("{} given twice", part->name));
    }
    const size_t words = std::string(part->words).empty() ? 0 : 1;
    if (words && i + 1 >= args.size()) {
      args.fail(i + 1, fmt::format("{} after {}", part->words, part->name));
    }
    // One fluid: two parts that each give the equation of state would leave the last one's.
    PairSphParams added = pair;
    added.lammps->eos.reset();
    part->add(added, args, i + 1);
    if (added.lammps->eos) {
      if (fluid) {
        args.failWith(i, fmt::format("sph maps one fluid per pair style: {} and {} each give "
                                     "the pressure",
                                     fluid->name, part->name));
      }
      fluid = part;
    } else {
      added.lammps->eos = pair.lammps->eos;
    }
    pair = added;
    parts.push_back(part);
    i += 1 + words;
  }
  if (!overlay && parts.size() > 1) {
    args.failWith(second,
                  "sph maps pair_style hybrid with one style only (each pair of types would "
                  "have its own); hybrid/overlay applies several to every pair of types");
  }
  selectLammpsPairStyle(session.system(), pair, overlay ? "hybrid/overlay" : "hybrid", parts);
}

// Their pair_coeff I J STYLE COEFFICIENTS, or I J none (the types do not interact).
inline bool coeffLammpsParts(Session& session, const Args& args) {
  System& s = session.system();
  std::string styles;
  for (const auto& part : s.pairParts) styles += (styles.empty() ? "" : ", ") + part.name;
  const std::string what = fmt::format("a style of the pair style ({}) or none", styles);
  const std::string& name = args.word(3, what);
  if (name == "none") {
    args.expectCount(4, 0, 0, "nothing after none");
    return false;
  }
  for (auto& part : s.pairParts) {
    if (part.name != name) continue;
    PairSphParams pair = *s.pair;
    findLammpsPart(name)->coeff(pair, args, 4, coeffTypes(s, args));
    s.pair = pair;
    part.coefficients = true;
    return true;
  }
  args.fail(3, what);
}

}  // namespace sph::commands
