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
  if (p.lammps && !p.lammps->empty()) f(*p.lammps);
}
}  // namespace

std::string ArtificialViscosity::describe() const {
  if (localSoundSpeed) return fmt::format("artVisc {} {} (c_a + c_b)/2 {}", alpha, beta, eta2);
  return fmt::format("artVisc {} {} {} {}", alpha, beta, soundSpeed, eta2);
}

std::string ArtificialViscosity::explain() const {
  return fmt::format("artVisc: alpha = {}, beta = {}, c_ab = {}, eta^2 = {} m^2", alpha, beta,
                     localSoundSpeed ? std::string("(c_a + c_b)/2 of the particles")
                                     : fmt::format("{} m/s", soundSpeed),
                     eta2);
}

namespace {
std::string eosWords(const EosParams& eos) {
  if (eos.kind == EosKind::IdealGas) return fmt::format("idealgas gamma {}", eos.gamma);
  return fmt::format("Tait B {} rho0 {} gamma {}", eos.B, eos.rho0, eos.gamma);
}

// The extras as words, joined by `separator`.
std::string extrasWords(const LammpsPairExtras& x, const char* separator) {
  std::string out;
  const auto add = [&](const std::string& word) { out += (out.empty() ? "" : separator) + word; };
  if (x.eos) add("pressure " + eosWords(*x.eos));
  if (x.continuity) add("continuity");
  if (x.averagedEnergy) add("averaged energy");
  if (x.summationEvery) add(fmt::format("quadric summation density every {}", *x.summationEvery));
  return out;
}
}  // namespace

std::string LammpsPairExtras::describe() const {
  return "lammps " + extrasWords(*this, " ");
}

std::string LammpsPairExtras::explain() const {
  return "LAMMPS's pair styles also compute: " + extrasWords(*this, ", ");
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
  return lammpsForm ? fmt::format("laminarVisc {} (LAMMPS sph/taitwater/morris: mu in Pa s)", nu)
                    : fmt::format("laminarVisc {}", nu);
}

std::string LaminarViscosity::explain() const {
  return lammpsForm ? fmt::format(
                          "laminarVisc: mu = {} Pa s, LAMMPS's sph/taitwater/morris form "
                          "2 mu/(rho_a rho_b) F v_ab",
                          nu)
                    : fmt::format("laminarVisc: nu = {} m^2/s", nu);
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
