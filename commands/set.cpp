// set atom|type|group|region ID KEYWORD VALUE [KEYWORD VALUE ...]
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "core/run_agreement.h"
#include "shell/args.h"
#include "sph/mass_auto.h"

namespace sph::commands {

namespace {
// ParticleEnergy: LAMMPS's sph/e, the internal energy of the particle (J), m e; likewise
// ParticleHeatCapacity, LAMMPS's sph/cv, m cv.
enum class Field {
  Mass,
  Density,
  Vx,
  Vy,
  Vz,
  Type,
  Energy,
  ParticleEnergy,
  HeatCapacity,
  ParticleHeatCapacity
};

// One KEYWORD VALUE pair, validated.
struct Setting {
  Field field = Field::Mass;
  std::string keyword;
  ParticleValue value;
  bool autoMass = false;  // mass auto RHO0: value is the mass, rho0 the density too
  double rho0 = 0.0;
};

// What a value of this field must be: the words for "expected ...".
std::string requirement(Field f, int ntypes) {
  switch (f) {
    case Field::Mass:
      return "a mass in kg (> 0)";
    case Field::Density:
      return "a density in kg/m^3 (> 0)";
    case Field::Energy:
      return "a specific internal energy in J/kg (>= 0)";
    case Field::ParticleEnergy:
      return "a particle's internal energy in J (>= 0)";
    case Field::HeatCapacity:
      return "a specific heat capacity in J/(kg K) (> 0)";
    case Field::ParticleHeatCapacity:
      return "a particle's heat capacity in J/K (> 0)";
    case Field::Type:
      return fmt::format("a type from 1 to {}", ntypes);
    default:
      return "a velocity in m/s";
  }
}

bool valid(Field f, double v, int ntypes, int dimension) {
  switch (f) {
    case Field::Mass:
    case Field::Density:
    case Field::HeatCapacity:
    case Field::ParticleHeatCapacity:
      return std::isfinite(v) && v > 0.0;
    case Field::Energy:
    case Field::ParticleEnergy:
      return std::isfinite(v) && v >= 0.0;
    case Field::Type:
      return v == std::floor(v) && v >= 1.0 && v <= ntypes;
    case Field::Vz:
      return std::isfinite(v) && (dimension == 3 || v == 0.0);
    default:
      return std::isfinite(v);
  }
}

std::vector<Setting> parseSettings(const Session& session, const Args& args) {
  const System& s = session.system();
  std::vector<Setting> settings;
  for (size_t i = 3; i < args.size(); i += 2) {
    Setting st;
    st.keyword = args[i];
    static const std::vector<std::string_view> names{
        "mass", "density", "meso_rho", "sph/rho", "vx", "vy",    "vz",
        "type", "e",       "meso_e",   "sph/e",   "cv", "sph/cv"};
    static const Field fields[] = {Field::Mass,
                                   Field::Density,
                                   Field::Density,
                                   Field::Density,
                                   Field::Vx,
                                   Field::Vy,
                                   Field::Vz,
                                   Field::Type,
                                   Field::Energy,
                                   Field::ParticleEnergy,
                                   Field::ParticleEnergy,
                                   Field::HeatCapacity,
                                   Field::ParticleHeatCapacity};
    st.field = fields[args.choice(
        i, names, "mass, density, meso_rho, vx, vy, vz, type, e, sph/e, cv or sph/cv")];
    const std::string what = requirement(st.field, s.ntypes) + " or v_NAME";
    if (st.field == Field::Mass && i + 1 < args.size() && args[i + 1] == "auto") {
      const double rho0 =
          args.positiveReal(i + 2, "RHO0 after mass auto, a density in kg/m^3 (> 0)");
      if (!s.pair) {
        args.failWith(i + 1,
                      "mass auto needs the kernel and H of pair_style sph: give pair_style "
                      "first");
      }
      if (!s.lattice) args.failWith(i + 1, "mass auto needs a lattice: give lattice first");
      // An H of thousands of lattice spacings (a typo, or a lattice in the wrong units) would
      // sum over billions of points.
      const double points = latticeKernelSumPoints(*s.lattice, s.dimension, s.pair->h);
      if (points > 1e7) {
        args.failWith(i + 1, fmt::format("mass auto sums the kernel over the lattice points "
                                         "within 2H = {:g} m: {:.3g} of them for spacing {:g} "
                                         "m; expected H of a few lattice spacings (at most 1e7 "
                                         "points)",
                                         2.0 * s.pair->h, points, s.lattice->cellSize()[0]));
      }
      st.autoMass = true;
      st.rho0 = rho0;
      st.value.constant = massForDensity(*s.lattice, s.pair->kernel, s.dimension, s.pair->h, rho0);
      settings.push_back(st);
      ++i;  // the pair is three words long
      continue;
    }
    st.value = particleValue(session, args, i + 1, what);
    if (!st.value.isVariable() && !valid(st.field, st.value.constant, s.ntypes, s.dimension)) {
      args.fail(i + 1,
                st.field == Field::Vz && s.dimension == 2 ? std::string("vz = 0 in 2D") : what);
    }
    settings.push_back(st);
  }
  return settings;
}

// The owned particles the style and ID pick.
std::vector<size_t> select(const Session& session, const Args& args) {
  const Particles& P = session.system().particles;
  const size_t style =
      args.choice(1, {"atom", "type", "group", "region"}, "atom, type, group or region");
  std::vector<size_t> picked;
  IntRange range;
  std::uint32_t bit = 0;
  RegionPtr region;
  if (style == 0) {
    range = intRange(args, 2, 1, std::numeric_limits<std::int64_t>::max(),
                     "a particle id or range of ids (*, 2*, *3, 1*2)");
  } else if (style == 1) {
    range = typeRange(args, 2, session.system().ntypes);
  } else if (style == 2) {
    bit = findGroup(session, args, 2);
  } else {
    region = findRegion(session, args, 2);
  }
  for (size_t i = 0; i < P.owned(); ++i) {
    const bool in = style == 0   ? range.contains(P.id[i])
                    : style == 1 ? range.contains(P.type[i])
                    : style == 2 ? (P.groupMask[i] & bit) != 0
                                 : region->contains(P.x[i]);
    if (in) picked.push_back(i);
  }
  return picked;
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 4, -1, "atom|type|group|region ID KEYWORD VALUE ...");
  requireBox(session, args);
  const std::vector<size_t> picked = select(session, args);
  const std::vector<Setting> settings = parseSettings(session, args);
  System& s = session.system();
  // Every value of every particle first, against the state before the command, so that a
  // bad value changes nothing.
  std::vector<std::vector<double>> values(settings.size());
  // (A bad value on one rank's particles is every rank's error.)
  agreeOnFailure(world(), [&] {
    // Each picked particle's mass as the keywords before the current one leave it (sph/e
    // divides by it).
    std::vector<double> massNow;
    for (size_t i : picked) massNow.push_back(s.particles.mass[i]);
    for (size_t k = 0; k < settings.size(); ++k) {
      const Setting& st = settings[k];
      values[k].reserve(picked.size());
      for (size_t n = 0; n < picked.size(); ++n) {
        const size_t i = picked[n];
        double v = st.value.at(session, args, i);
        if (!valid(st.field, v, s.ntypes, s.dimension)) {
          args.failWith(st.value.word, fmt::format("expected {}, got {} from v_{} for particle {}",
                                                   requirement(st.field, s.ntypes), v,
                                                   st.value.variable, s.particles.id[i]));
        }
        if (st.field == Field::Mass) massNow[n] = v;
        // LAMMPS's sph/e and sph/cv are the particle's; sph keeps e and cv per kilogram.
        if (st.field == Field::ParticleEnergy || st.field == Field::ParticleHeatCapacity) {
          if (!(massNow[n] > 0.0)) {
            args.failWith(st.value.word,
                          fmt::format("{} is a particle's {}: particle {} needs its "
                                      "mass first (mass or set ... mass)",
                                      st.keyword,
                                      st.field == Field::ParticleEnergy ? "energy, e m"
                                                                        : "heat capacity, cv m",
                                      s.particles.id[i]));
          }
          v /= massNow[n];
        }
        values[k].push_back(v);
      }
    }
  });
  Particles& P = s.particles;
  for (size_t k = 0; k < settings.size(); ++k) {
    for (size_t n = 0; n < picked.size(); ++n) {
      const size_t i = picked[n];
      const double v = values[k][n];
      switch (settings[k].field) {
        case Field::Mass:
          P.mass[i] = v;
          if (settings[k].autoMass) P.rho[i] = P.rhoHalf[i] = settings[k].rho0;
          break;
        case Field::Density:
          P.rho[i] = P.rhoHalf[i] = v;
          break;
        case Field::Vx:
        case Field::Vy:
        case Field::Vz: {
          const int d = static_cast<int>(settings[k].field) - static_cast<int>(Field::Vx);
          P.v[i][d] = P.vHalf[i][d] = v;
          break;
        }
        case Field::Type:
          P.type[i] = static_cast<int>(v);
          break;
        case Field::Energy:
        case Field::ParticleEnergy:  // divided by the mass above
          P.e[i] = P.eHalf[i] = v;
          break;
        case Field::HeatCapacity:
        case Field::ParticleHeatCapacity:  // divided by the mass above
          P.cv[i] = v;
          break;
      }
    }
    std::string note;
    if (settings[k].autoMass) {
      note = fmt::format(" (auto: m = {} kg for rho0 = {} kg/m^3)", settings[k].value.constant,
                         settings[k].rho0);
    }
    session.log().message(fmt::format("  {} settings made for {}{}",
                                      world().sum(static_cast<std::int64_t>(picked.size())),
                                      settings[k].keyword, note));
  }
  P.clearGhosts();
}
}  // namespace

Entry setEntry() {
  return {EntryKind::Command,
          "set",
          "set particle properties",
          "set atom|type|group|region ID KEYWORD VALUE [KEYWORD VALUE ...]",
          R"help(Sets properties of the particles picked by
  atom ID       a particle id or a range of ids (5, 2*10, *10, 10*, *)
  type T        a type or a range of types (1, 2*3, *)
  group G       the members of group G
  region R      the particles inside region R

Keywords (any number, applied in order):
  mass M            mass in kg (> 0)
  mass auto RHO0    the mass that makes the kernel sum give RHO0 (kg/m^3) in the bulk of the
                    lattice: m = RHO0 / sum_b W(x_0 - x_b) over the lattice points within 2H
                    of one lattice point (itself included); it also sets the density to RHO0.
                    Needs pair_style sph (kernel and H) and the lattice.
  density RHO       density in kg/m^3 (> 0); meso_rho and sph/rho are the same keyword
  vx|vy|vz V        a velocity component in m/s (vz = 0 in 2D)
  type T            a type from 1 to NTYPES
  e E               specific internal energy in J/kg (>= 0)
  sph/e E           LAMMPS's internal energy of the particle in J (>= 0): sets e = E / m,
                    so the mass must be set first; meso_e is the same keyword
  cv CV             specific heat capacity in J/(kg K) (> 0; 1 unless set): the temperature
                    is e/cv (compute sph/t/atom, the Lennard-Jones fluid of pair_style sph/lj)
  sph/cv CV         LAMMPS's heat capacity of the particle in J/K (> 0): sets cv = CV / m,
                    so the mass must be set first
Any VALUE may be v_NAME: an atom-style variable is evaluated for each particle, an equal-
style one as it is. All values are computed from the state before the command and checked
before anything changes.

Examples:
  set group all density 1000
  set type 1 mass auto 1000
  set region top vx 0.1 e 2.5e5
  variable rho atom 1000*(1+9.81*(0.01-y)/1484^2)
  set type 1 density v_rho)help",
          run};
}

}  // namespace sph::commands
