// velocity G set VX|NULL VY|NULL VZ|NULL [sum yes|no] [units box|lattice]
// velocity G ramp VDIM VLO VHI DIM CLO CHI [sum yes|no] [units box|lattice]
// velocity G zero linear
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
struct Options {
  bool sum = false;
  bool latticeUnits = false;  // sph's default: m/s (LAMMPS's is lattice)
  size_t unitsWord = 0;
};

Options options(const Args& args, size_t first) {
  Options o;
  for (size_t i = first; i < args.size(); i += 2) {
    if (args.choice(i, {"sum", "units"}, "sum or units") == 0) {
      o.sum = args.choice(i + 1, {"yes", "no"}, "yes or no after sum") == 0;
    } else {
      o.latticeUnits = args.choice(i + 1, {"box", "lattice"}, "box or lattice after units") == 1;
      o.unitsWord = i + 1;
    }
  }
  return o;
}

std::vector<size_t> members(const Particles& P, std::uint32_t bit) {
  std::vector<size_t> out;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.groupMask[i] & bit) out.push_back(i);
  }
  return out;
}

// Writes the new velocities (or adds them with sum yes) once all are known.
void apply(Particles& P, const std::vector<size_t>& picked,
           const std::vector<std::array<std::optional<double>, 3>>& v, bool sum) {
  for (size_t n = 0; n < picked.size(); ++n) {
    for (int d = 0; d < P.dimension(); ++d) {  // a 2D scene's vz is 0 (checked) and not stored
      if (!v[n][d]) continue;
      double& target = P.v[picked[n]][d];
      target = sum ? target + *v[n][d] : *v[n][d];
      P.vHalf[picked[n]][d] = target;
    }
  }
}

void setStyle(Session& session, const Args& args, const std::vector<size_t>& picked) {
  const System& s = session.system();
  static const char* const what[] = {"VX, a velocity in m/s, v_NAME or NULL",
                                     "VY, a velocity in m/s, v_NAME or NULL",
                                     "VZ, a velocity in m/s, v_NAME or NULL"};
  std::array<std::optional<ParticleValue>, 3> value;
  for (int d = 0; d < 3; ++d) {
    if (args.word(3 + d, what[d]) != "NULL")
      value[d] = particleValue(session, args, 3 + d, what[d]);
  }
  if (s.dimension == 2 && value[2] && !value[2]->isVariable() && value[2]->constant != 0.0) {
    args.fail(5, "VZ = 0 or NULL in 2D");
  }
  const Options o = options(args, 6);
  const Vec3 scale = unitScale(session, args, o.latticeUnits, o.unitsWord);
  std::vector<std::array<std::optional<double>, 3>> v(picked.size());
  for (size_t n = 0; n < picked.size(); ++n) {
    for (int d = 0; d < 3; ++d) {
      if (!value[d]) continue;
      const double x = value[d]->isVariable() ? value[d]->at(session, args, picked[n])
                                              : value[d]->constant * scale[d];
      if (!std::isfinite(x) || (d == 2 && s.dimension == 2 && x != 0.0)) {
        args.failWith(
            3 + d, fmt::format("expected {}, got {} from v_{} for particle {}",
                               d == 2 && s.dimension == 2 ? "vz = 0 in 2D" : "a finite velocity", x,
                               value[d]->variable, s.particles.id[picked[n]]));
      }
      v[n][d] = x;
    }
  }
  apply(session.system().particles, picked, v, o.sum);
}

// LAMMPS's ramp: VDIM goes linearly from VLO at DIM = CLO to VHI at DIM = CHI, constant
// beyond them.
void rampStyle(Session& session, const Args& args, const std::vector<size_t>& picked) {
  const System& s = session.system();
  const int vdim = static_cast<int>(args.choice(3, {"vx", "vy", "vz"}, "VDIM, vx, vy or vz"));
  const double vlo = args.real(4, "VLO, a velocity (a number)");
  const double vhi = args.real(5, "VHI, a velocity (a number)");
  const int dim = static_cast<int>(args.choice(6, {"x", "y", "z"}, "DIM, x, y or z"));
  const double clo = args.real(7, "CLO, a coordinate (a number)");
  const double chi = args.real(8, "CHI, a coordinate (a number)");
  if (!(chi != clo)) args.fail(8, "CHI different from CLO");
  if (vdim == 2 && s.dimension == 2 && (vlo != 0.0 || vhi != 0.0)) {
    args.fail(3, "vx or vy in 2D (vz must stay 0)");
  }
  const Options o = options(args, 9);
  const Vec3 scale = unitScale(session, args, o.latticeUnits, o.unitsWord);
  const double lo = clo * scale[dim], hi = chi * scale[dim];
  std::vector<std::array<std::optional<double>, 3>> v(picked.size());
  for (size_t n = 0; n < picked.size(); ++n) {
    const double f = std::clamp((s.particles.x[picked[n]][dim] - lo) / (hi - lo), 0.0, 1.0);
    v[n][vdim] = (vlo + f * (vhi - vlo)) * scale[vdim];
  }
  apply(session.system().particles, picked, v, o.sum);
}

// Removes the group's centre-of-mass velocity.
void zeroStyle(Session& session, const Args& args, const std::vector<size_t>& picked) {
  args.expectCount(3, 1, 1, "linear");
  args.choice(3, {"linear"}, "linear");
  Particles& P = session.system().particles;
  double mass = 0.0;
  Vec3 momentum = Vec3::Zero();
  for (size_t i : picked) mass += P.mass[i], momentum += P.mass[i] * P.v[i];
  if (picked.empty()) return;
  if (!(mass > 0.0)) args.failWith(3, "expected particles with mass (set mass first), got total 0");
  const Vec3 vcm = momentum / mass;
  for (size_t i : picked) P.v[i] -= vcm, P.vHalf[i] = P.v[i];
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "G set|ramp|zero ...");
  requireBox(session, args);
  const std::uint32_t bit = findGroup(session, args, 1);
  const size_t style = args.choice(2, {"set", "ramp", "zero"}, "set, ramp or zero");
  const std::vector<size_t> picked = members(session.system().particles, bit);
  if (style == 0) setStyle(session, args, picked);
  if (style == 1) rampStyle(session, args, picked);
  if (style == 2) zeroStyle(session, args, picked);
  session.system().particles.clearGhosts();
}
}  // namespace

Entry velocityEntry() {
  return {EntryKind::Command,
          "velocity",
          "set initial velocities",
          "velocity G set VX|NULL VY|NULL VZ|NULL | ramp VDIM VLO VHI DIM CLO CHI | zero linear "
          "[sum yes|no] [units box|lattice]",
          R"help(Sets the velocities of the particles of group G.

Styles:
  set VX VY VZ      each component a number, v_NAME (an atom-style variable is evaluated
                    per particle, in m/s) or NULL (left as it is); VZ = 0 or NULL in 2D
  ramp VDIM VLO VHI DIM CLO CHI
                    VDIM (vx, vy or vz) goes linearly from VLO where coordinate DIM (x, y
                    or z) is CLO to VHI where it is CHI, and stays VLO / VHI beyond them
  zero linear       removes the group's centre-of-mass velocity
Keywords (set and ramp):
  sum yes|no        yes: add to the current velocities; no (default): replace them
  units box|lattice box (default): velocities in m/s and coordinates in m; lattice:
                    multiplied by the lattice's unit cell along their axes (v_NAME values
                    are always m/s).
NOTE: LAMMPS's default is units lattice; sph's is units box, since SPH scenes give
velocities in m/s.

Examples:
  velocity all set 0.1 0 0
  velocity top set NULL -0.5 NULL
  variable vx0 atom "0.1*sin(2*PI*y/0.01)"
  velocity all set v_vx0 0 0
  velocity all ramp vx 0 0.1 y 0 0.01)help",
          run};
}

}  // namespace sph::commands
