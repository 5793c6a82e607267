#include "output/compute_sph_p_atom.h"

#include <fmt/format.h>

#include "app/system.h"
#include "core/error.h"

namespace sph {

std::string ComputeSphPAtom::describe() const {
  return fmt::format("sph/p/atom: per-particle pressure p (Pa) of group {}", group());
}

double ComputeSphPAtom::scalar(const System&) const {
  throw RunError(fmt::format("compute {}: sph/p/atom gives one value per particle", id()));
}

std::vector<double> ComputeSphPAtom::values(const System& system) const {
  const Particles& P = system.particles;
  std::vector<double> out(P.owned(), 0.0);
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.groupMask[i] & groupBit()) out[i] = P.p[i];
  }
  return out;
}

}  // namespace sph
