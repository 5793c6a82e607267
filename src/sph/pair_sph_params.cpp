#include "sph/pair_sph_params.h"

#include <fmt/format.h>

namespace sph {

const char* kernelName(KernelKind kernel) {
  return kernel == KernelKind::Wendland ? "wendland" : "cubicspline";
}

std::string ArtificialViscosity::describe() const {
  return fmt::format("artVisc {} {} {} {}", alpha, beta, soundSpeed, eta2);
}

std::string TensileCorrection::describe() const {
  return deltaP ? fmt::format("tensCorr {} {}", epsilon, *deltaP)
                : fmt::format("tensCorr {}", epsilon);
}

std::string LaminarViscosity::describe() const {
  return fmt::format("laminarVisc {}", nu);
}

std::string PairSphParams::describe() const {
  std::string out = fmt::format("{} {}", kernelName(kernel), h);
  if (artVisc) out += " " + artVisc->describe();
  if (tensCorr) out += " " + tensCorr->describe();
  if (laminarVisc) out += " " + laminarVisc->describe();
  return out;
}

}  // namespace sph
