#include "sph/pair_sph_params.h"

#include <fmt/format.h>

namespace sph {

const char* kernelName(KernelKind kernel) {
  switch (kernel) {
    case KernelKind::Wendland:
      return "wendland";
    case KernelKind::Lucy:
      return "lucy";
    case KernelKind::CubicSpline:
      break;
  }
  return "cubicspline";
}

namespace {
// f(term) for each optional term the pair style has: the one list of them.
template <typename F>
void forEachTerm(const PairSphParams& p, F&& f) {
  if (p.artVisc) f(*p.artVisc);
  if (p.tensCorr) f(*p.tensCorr);
  if (p.laminarVisc) f(*p.laminarVisc);
  if (p.heatConduction) f(*p.heatConduction);
}
}  // namespace

std::string ArtificialViscosity::describe() const {
  return fmt::format("artVisc {} {} {} {}", alpha, beta, soundSpeed, eta2);
}

std::string ArtificialViscosity::explain() const {
  return fmt::format("artVisc: alpha = {}, beta = {}, c_ab = {} m/s, eta^2 = {} m^2", alpha, beta,
                     soundSpeed, eta2);
}

std::string TensileCorrection::describe() const {
  return deltaP ? fmt::format("tensCorr {} {}", epsilon, *deltaP)
                : fmt::format("tensCorr {}", epsilon);
}

std::string TensileCorrection::explain() const {
  return fmt::format("tensCorr: epsilon = {}, delta_p = {}", epsilon,
                     deltaP ? fmt::format("{} m", *deltaP) : std::string("lattice spacing"));
}

std::string LaminarViscosity::describe() const {
  return fmt::format("laminarVisc {}", nu);
}

std::string LaminarViscosity::explain() const {
  return fmt::format("laminarVisc: nu = {} m^2/s", nu);
}

std::string HeatConduction::describe() const {
  return lammpsForm ? fmt::format("heatConduction {} (LAMMPS sph/heatconduction: m e diffused)",
                                  diffusivity)
                    : fmt::format("heatConduction {}", diffusivity);
}

std::string HeatConduction::explain() const {
  return fmt::format("heatConduction: D = {} m^2/s, {}", diffusivity,
                     lammpsForm ? "LAMMPS's sph/heatconduction form (m e diffused)"
                                : "e diffused (Cleary & Monaghan 1999)");
}

std::string PairSphParams::describe() const {
  std::string out = fmt::format("{} {}", kernelName(kernel), h);
  forEachTerm(*this, [&](const auto& term) { out += " " + term.describe(); });
  return out;
}

std::vector<std::string> PairSphParams::explainTerms() const {
  std::vector<std::string> lines;
  forEachTerm(*this, [&](const auto& term) { lines.push_back(term.explain()); });
  return lines;
}

}  // namespace sph
