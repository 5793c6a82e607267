// pair_style sph/heatconduction: LAMMPS's SPH heat conduction, mapped onto pair_style sph.
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(2, 0, 0, "no arguments (the coefficients go to pair_coeff I J D h)");
  System& s = session.system();
  PairSphParams pair;
  pair.kernel = KernelKind::Lucy;
  pair.heatConduction = HeatConduction{0.0, true};
  s.pair = pair;
  s.pairStyle = "sph/heatconduction";
  s.interacts.clear();  // the new style's pair_coeff lines come next
}

// `value`, the coefficient that word i of this pair_coeff gives, must equal what an earlier
// pair_coeff set (`earlier`, 0 when none has): sph has one kernel and one set of terms.
void requireSame(const Args& args, size_t i, const char* name, double earlier, double value) {
  if (earlier != 0.0 && earlier != value) {
    args.failWith(i, fmt::format("sph keeps one {} for all pairs of types: an earlier pair_coeff "
                                 "gave {}, this one {}",
                                 name, earlier, value));
  }
}

// pair_coeff I J D h: LAMMPS's diffusion coefficient and kernel support h = 2 H.
void coeff(Session& session, const Args& args) {
  args.expectCount(3, 2, 2, "D h after I J (pair_coeff I J D h)");
  const double D = args.positiveReal(3, "D, the heat diffusion coefficient in m^2/s (> 0)");
  const double support =
      args.positiveReal(4, "h, LAMMPS's kernel support (2 H) in m (a positive number)");
  PairSphParams& pair = *session.system().pair;
  requireSame(args, 3, "diffusion coefficient D", pair.heatConduction->diffusivity, D);
  requireSame(args, 4, "kernel support h", 2.0 * pair.h, support);
  pair.heatConduction->diffusivity = D;
  pair.h = 0.5 * support;
}
}  // namespace

Entry pairSphHeatConductionEntry() {
  return {EntryKind::PairStyle,
          "sph/heatconduction",
          "LAMMPS's SPH heat conduction (Lucy kernel)",
          "pair_style sph/heatconduction, then pair_coeff I J D h",
          R"help(LAMMPS's pair style sph/heatconduction (its SPH package, Ganzenmueller et al.),
as sph's own pair loop: the same as
  pair_style sph lucy H heatConduction D
with H = h/2, except that the energy that diffuses is each particle's m e, as in LAMMPS:
  m_a de_a/dt = sum_b 2 m_a m_b/(m_a + m_b) (rho_a + rho_b)/(rho_a rho_b) D
                      (m_a e_a - m_b e_b) F_ab,     grad_a W_ab = F_ab x_ab,
which is sph's heatConduction when all masses are equal. There is no pressure force (P = 0
unless a fix sph/pressure sets it). The particles keep their densities; use fix
sph/stationary (LAMMPS's integrator, which advances e only) or fix sph.

pair_coeff I J D h
  D   the diffusion coefficient in m^2/s (> 0)
  h   LAMMPS's h: the kernel's support in m, twice sph's H
sph keeps one D and one h for all pairs of types: a pair_coeff that gives other values than
the first is an ERROR.

Example (LAMMPS's examples/PACKAGES/sph/heatconduction):
  pair_style sph/heatconduction
  pair_coeff 1 1 1.0e-4 2.0e-2)help",
          run,
          coeff};
}

}  // namespace sph::commands
