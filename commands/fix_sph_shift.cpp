// fix ID GROUP sph/shift A [max F] [correct yes|no]
#include "fixes/fix_sph_shift.h"

#include "commands/commands.h"
#include "commands/fix_support.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 1, 5, "A [max F] [correct yes|no] after sph/shift");
  const double A = args.positiveReal(4, "A, the shifting coefficient (> 0, about 2)");
  double maxFraction = 0.2;
  bool correct = true;
  for (size_t i = 5; i < args.size(); i += 2) {
    const size_t key = args.choice(i, {"max", "correct"}, "max or correct");
    if (key == 0) {
      maxFraction =
          args.positiveReal(i + 1, "F, the largest shift per step in particle spacings (> 0)");
    } else {
      correct = args.choice(i + 1, {"no", "yes"}, "yes or no after correct") == 1;
    }
  }
  const FixTarget t = fixTarget(session, args);
  installFix(session,
             std::make_unique<FixSphShift>(t.id, t.group, t.groupBit, A, maxFraction, correct));
}
}  // namespace

Entry fixSphShiftEntry() {
  return {EntryKind::FixStyle,
          "sph/shift",
          "particle shifting (no free surface)",
          "fix ID GROUP sph/shift A [max F] [correct yes|no]",
          R"help(Shifts the group's particles at the end of every step towards a uniform
distribution (Fickian shifting: Lind et al. 2012; Skillen et al. 2013; Xu et al. 2009):
  dr_a = -D grad C_a,  grad C_a = sum_b (m_b/rho_b) grad_a W_ab,  D = A h U dt
with U the largest speed in the group, capped at |dr_a| <= F dx_a (dx_a = (m_a/rho_a)^(1/dim);
default F = 0.2). It keeps a flow that strains the particle lattice (vortices, stagnation
points) from breaking it up into rows and voids. With correct yes (the default) the particle's
velocity and density are carried to the new position to first order, v_a += (dr_a . grad) v_a,
rho_a += dr_a . grad rho_a. For flows WITHOUT a free surface: a particle whose kernel sum
sum_b (m_b/rho_b) W_ab is below 0.9 (at a surface or beside a void) is not shifted, but no
surface treatment is done. D grows with dt, so A depends on the time step: Skillen et al.
use A = 1 .. 6 with dt near the CFL limit; Lind et al.'s D = 0.5 h^2 is A = 0.5 h / (U dt)
(50 at dt = 0.01 h/U). share/validation/taylor_green (c0 = 10 U, dt = 0.01 h/U) uses A = 25.

sph's own: neither LAMMPS's nor LIGGGHTS's SPH has particle shifting.

Example:
  fix shift all sph/shift 25 max 0.2)help",
          run};
}

}  // namespace sph::commands
