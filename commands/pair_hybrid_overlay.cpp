// pair_style hybrid/overlay STYLE [N] STYLE ...: LAMMPS's SPH styles together, mapped onto one
// pair_style sph.
#include "commands/commands.h"
#include "commands/lammps_pair_styles.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  selectLammpsParts(session, args, true);
}
bool coeff(Session& session, const Args& args) {
  return coeffLammpsParts(session, args);
}
}  // namespace

Entry pairHybridOverlayEntry() {
  return {EntryKind::PairStyle,
          "hybrid/overlay",
          "LAMMPS's SPH pair styles together",
          "pair_style hybrid/overlay STYLE [N] STYLE ..., then pair_coeff I J STYLE COEFFS",
          R"help(LAMMPS's SPH pair styles applied together to every pair of types, as one
pair_style sph: each adds its terms (help pair_style STYLE). The styles are sph/rhosum N,
sph/idealgas, sph/taitwater and sph/heatconduction; each takes its coefficients from
pair_coeff I J STYLE COEFFICIENTS, and all share one kernel support h. A run needs a
pair_coeff for each style. Other LAMMPS pair styles are not sph's.

Example (LAMMPS's examples/PACKAGES/sph/shock_tube):
  pair_style hybrid/overlay sph/rhosum 1 sph/idealgas
  pair_coeff * * sph/rhosum 4.0
  pair_coeff * * sph/idealgas 0.75 4.0)help",
          run,
          coeff};
}

}  // namespace sph::commands
