#pragma once
// Word helpers shared by the scene commands (region and its styles, create_box, create_atoms,
// delete_atoms, mass, set, group, velocity, pair_coeff): type ranges, look-ups of regions and
// groups, the region keywords, lattice scaling and per-particle values (a number or v_NAME).
// Every helper throws the usual InputError pointing at the offending word.
#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "app/session.h"
#include "core/expression.h"
#include "core/parse_number.h"
#include "shell/args.h"

namespace sph::commands {

// An inclusive range of integers lo..hi.
struct IntRange {
  std::int64_t lo = 0, hi = 0;
  bool contains(std::int64_t v) const { return v >= lo && v <= hi; }
};

// An integer or range as LAMMPS writes them: "2", "*", "*3", "2*", "2*3"; an open end is
// `min` or `max`, and the range must lie within min..max.
inline IntRange intRange(const Args& args, size_t i, std::int64_t min, std::int64_t max,
                         std::string_view what) {
  const std::string& w = args.word(i, what);
  const size_t star = w.find('*');
  IntRange r;
  if (star == std::string::npos) {
    const auto v = parseInteger(w);
    if (!v) args.fail(i, what);
    r = {*v, *v};
  } else {
    const std::string lo = w.substr(0, star), hi = w.substr(star + 1);
    const auto l = lo.empty() ? std::optional<std::int64_t>(min) : parseInteger(lo);
    const auto h = hi.empty() ? std::optional<std::int64_t>(max) : parseInteger(hi);
    if (!l || !h || w.find('*', star + 1) != std::string::npos) args.fail(i, what);
    r = {*l, *h};
  }
  if (r.lo < min || r.hi > max || r.lo > r.hi) args.fail(i, what);
  return r;
}

// A type or range of types within 1..ntypes.
inline IntRange typeRange(const Args& args, size_t i, int ntypes) {
  return intRange(args, i, 1, ntypes,
                  fmt::format("a type from 1 to {} or a range (*, 2*, *3, 1*2)", ntypes));
}

// Fails unless the simulation box exists (create_box or read_data).
inline void requireBox(const Session& session, const Args& args) {
  if (!session.system().box.defined) {
    args.failWith(0, "no simulation box yet; use create_box or read_data first");
  }
}

// The region named by word i.
inline RegionPtr findRegion(const Session& session, const Args& args, size_t i) {
  const auto& regions = session.system().regions;
  const auto it = regions.find(args.word(i, "a region ID"));
  if (it == regions.end()) args.fail(i, "an existing region ID");
  return it->second;
}

// The mask bit of the group named by word i.
inline std::uint32_t findGroup(const Session& session, const Args& args, size_t i) {
  const auto bit = session.system().groups.bit(args.word(i, "a group ID"));
  if (!bit) args.fail(i, "an existing group ID");
  return *bit;
}

// True for an ID of letters, digits and underscores (regions, groups).
inline bool isIdentifier(std::string_view id) {
  if (id.empty()) return false;
  for (char c : id) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// Metres per unit along x, y, z for `units box` (1) or `units lattice` (the lattice's unit
// cell); `unitsWord` is the word to blame when lattice units have no lattice (0: the command).
inline Vec3 unitScale(const Session& session, const Args& args, bool latticeUnits,
                      size_t unitsWord) {
  if (!latticeUnits) return Vec3::Ones();
  const auto& lattice = session.system().lattice;
  if (!lattice) {
    args.failWith(unitsWord,
                  "expected a lattice for units lattice (the default): define one with "
                  "the lattice command first, or add units box");
  }
  return lattice->cellSize();
}

// The keywords after a region's arguments: `units box|lattice` and `side in|out`.
struct RegionOptions {
  bool latticeUnits = true;  // LAMMPS's default
  bool sideIn = true;
  size_t unitsWord = 0;  // the word to blame when lattice units have no lattice
};

inline RegionOptions regionOptions(const Args& args, size_t first) {
  RegionOptions o;
  o.unitsWord = first < args.size() ? first : 0;
  for (size_t i = first; i < args.size(); i += 2) {
    const size_t keyword = args.choice(i, {"units", "side"}, "units or side");
    if (keyword == 0) {
      o.latticeUnits = args.choice(i + 1, {"box", "lattice"}, "box or lattice after units") == 1;
      o.unitsWord = i + 1;
    } else {
      o.sideIn = args.choice(i + 1, {"in", "out"}, "in or out after side") == 0;
    }
  }
  return o;
}

// `region ID union|intersect N ID1 ID2 ... [side in|out]`: the member regions and the side.
struct RegionMembers {
  std::vector<RegionPtr> members;
  bool sideIn = true;
};

inline RegionMembers regionMembers(const Session& session, const Args& args) {
  const std::int64_t n = args.integer(3, "N, the number of regions (>= 2)");
  if (n < 2 || n > 1000) args.fail(3, "N, the number of regions (>= 2)");
  RegionMembers m;
  for (std::int64_t k = 0; k < n; ++k) {
    m.members.push_back(findRegion(session, args, 4 + static_cast<size_t>(k)));
  }
  m.sideIn = regionOptions(args, 4 + static_cast<size_t>(n)).sideIn;
  return m;
}

// The axis (word i: x, y or z) and the centre C1 C2 across it (words i+1, i+2) of region
// cylinder and cone, with the two axes across in order: y z for x, x z for y, x y for z.
struct RegionAxis {
  int axis = 2, across1 = 0, across2 = 1;
  double c1 = 0.0, c2 = 0.0;  // as given (the command scales them)
};

inline RegionAxis regionAxis(const Args& args, size_t i) {
  RegionAxis a;
  a.axis = static_cast<int>(args.choice(i, {"x", "y", "z"}, "the axis x, y or z"));
  a.across1 = a.axis == 0 ? 1 : 0;
  a.across2 = a.axis == 2 ? 1 : 2;
  a.c1 = args.real(i + 1, "C1, the centre's first coordinate across the axis (a number)");
  a.c2 = args.real(i + 2, "C2, the centre's second coordinate across the axis (a number)");
  return a;
}

// region ID union|intersect N ID1 ID2 ... [side in|out]: the region CombinedRegion of the
// members as they are now.
template <typename Params, typename CombinedRegion>
void defineCombinedRegion(Session& session, const Args& args) {
  RegionMembers members = regionMembers(session, args);
  Params p;
  p.members = std::move(members.members);
  p.sideIn = members.sideIn;
  session.system().regions[args[1]] = std::make_shared<CombinedRegion>(std::move(p));
}

// A region bound: a number, or INF / -INF for an unbounded side. As in LAMMPS, the sign of
// INF does not matter: it means -infinity for a lower bound and +infinity for an upper one.
inline double bound(const Args& args, size_t i, bool lower, std::string_view what) {
  const std::string& w = args.word(i, what);
  if (w == "INF" || w == "-INF" || w == "+INF") {
    return lower ? -std::numeric_limits<double>::infinity()
                 : std::numeric_limits<double>::infinity();
  }
  return args.real(i, what);
}

// XLO XHI YLO YHI ZLO ZHI as given (block and prism): each a number, INF, or EDGE, the box's
// face there (as in LAMMPS; it needs the box).
struct BlockBounds {
  std::array<double, 6> value{};
  std::array<bool, 6> edge{};
  size_t first = 0;  // the word of XLO

  // In metres: the numbers times `scale` (the region's units), EDGE the box's face in metres
  // whatever the units, as in LAMMPS.
  std::array<double, 6> inMetres(const Session& session, const Args& args,
                                 const Vec3& scale) const {
    const Box& box = session.system().box;
    std::array<double, 6> metres{};
    for (size_t k = 0; k < 6; ++k) {
      const int d = static_cast<int>(k / 2);
      if (!edge[k]) {
        metres[k] = value[k] * scale[d];
        continue;
      }
      if (!box.defined) {
        args.failWith(first + k, "EDGE is the box's face: it needs the box (create_box first)");
      }
      metres[k] = k % 2 == 0 ? box.lo[d] : box.hi[d];
    }
    return metres;
  }

  // Fails unless every LO <= HI (`strict`: LO < HI) in `bounds`, the values as given or in
  // metres; `skipEdges` passes over the pairs with an EDGE, not yet resolved.
  void requireOrdered(const Args& args, const std::array<double, 6>& bounds, bool skipEdges,
                      bool strict) const {
    for (size_t d = 0; d < 3; ++d) {
      if (skipEdges && (edge[2 * d] || edge[2 * d + 1])) continue;
      const double lo = bounds[2 * d], hi = bounds[2 * d + 1];
      if (strict ? !(lo < hi) : lo > hi) {
        args.fail(first + 2 * d + 1,
                  fmt::format("{}HI {} {}LO", "XYZ"[d], strict ? ">" : ">=", "XYZ"[d]));
      }
    }
  }
};

inline BlockBounds blockBounds(const Args& args, size_t first) {
  static const char* const what[] = {"XLO, a number, INF or EDGE", "XHI, a number, INF or EDGE",
                                     "YLO, a number, INF or EDGE", "YHI, a number, INF or EDGE",
                                     "ZLO, a number, INF or EDGE", "ZHI, a number, INF or EDGE"};
  BlockBounds b;
  b.first = first;
  for (size_t k = 0; k < 6; ++k) {
    b.edge[k] = args.word(first + k, what[k]) == "EDGE";
    if (!b.edge[k]) b.value[k] = bound(args, first + k, k % 2 == 0, what[k]);
  }
  return b;
}

// A value given per particle: a number, or v_NAME of a variable (an atom-style one is
// evaluated for each particle, an equal-style one once per particle too).
struct ParticleValue {
  double constant = 0.0;
  std::string variable;  // non-empty: v_NAME
  size_t word = 0;

  bool isVariable() const { return !variable.empty(); }
  // The value for owned particle i; an evaluation error blames the word.
  double at(Session& session, const Args& args, size_t i) const {
    if (!isVariable()) return constant;
    try {
      return session.expressionHost().variableAt(variable, i);
    } catch (const ExpressionError& e) {
      args.failWith(word, fmt::format("v_{} for particle {}: {}", variable,
                                      session.system().particles.id[i], e.what()));
    }
  }
};

inline ParticleValue particleValue(const Session& session, const Args& args, size_t i,
                                   std::string_view what) {
  const std::string& w = args.word(i, what);
  ParticleValue v;
  v.word = i;
  if (w.rfind("v_", 0) == 0) {
    v.variable = w.substr(2);
    if (!session.variables().find(v.variable)) {
      args.failWith(i,
                    fmt::format("expected {}, got '{}' (no variable '{}')", what, w, v.variable));
    }
    return v;
  }
  v.constant = args.real(i, what);
  return v;
}

}  // namespace sph::commands
