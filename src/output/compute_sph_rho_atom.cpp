#include "output/compute_sph_rho_atom.h"

#include <fmt/format.h>

#include "app/system.h"
#include "core/error.h"

namespace sph {

std::string ComputeSphRhoAtom::describe() const {
  return fmt::format("sph/rho/atom: per-particle density rho (kg/m^3) of group {}", group());
}

double ComputeSphRhoAtom::scalar(const System&) const {
  throw RunError(fmt::format("compute {}: sph/rho/atom gives one value per particle", id()));
}

std::vector<double> ComputeSphRhoAtom::values(const System& system) const {
  const Particles& P = system.particles;
  std::vector<double> out(P.owned(), 0.0);
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.groupMask[i] & groupBit()) out[i] = P.rho[i];
  }
  return out;
}

}  // namespace sph
