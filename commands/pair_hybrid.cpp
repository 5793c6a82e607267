// pair_style hybrid STYLE [N]: LAMMPS's hybrid with one of its SPH styles, mapped onto
// pair_style sph.
#include "commands/commands.h"
#include "commands/lammps_pair_styles.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  selectLammpsParts(session, args, false);
}
bool coeff(Session& session, const Args& args) {
  return coeffLammpsParts(session, args);
}
}  // namespace

Entry pairHybridEntry() {
  return {EntryKind::PairStyle,
          "hybrid",
          "LAMMPS's hybrid pair style, with one SPH style",
          "pair_style hybrid STYLE [N], then pair_coeff I J STYLE COEFFS | none",
          R"help(LAMMPS's pair_style hybrid with one of its SPH styles (help pair_style STYLE):
the same as that style alone, with pair_coeff I J STYLE COEFFICIENTS, and pair_coeff I J
none for types that do not interact. sph applies one set of terms to all pairs of types,
so hybrid with several styles is refused; hybrid/overlay applies several to all.

Example:
  pair_style hybrid sph/taitwater
  pair_coeff * * sph/taitwater 1000.0 10.0 1.0 0.03
  pair_coeff 2 2 none)help",
          run,
          coeff};
}

}  // namespace sph::commands
