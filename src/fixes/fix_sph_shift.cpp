#include "fixes/fix_sph_shift.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "parallel/domain_exchange.h"
#include "sph/kernels.h"
#include "sph/physics_config.h"
#include "state/run_context.h"

namespace sph {

void FixSphShift::contribute(PhysicsConfig& config) const {
  config.neighborList = true;
}

std::string FixSphShift::describe() const {
  return fmt::format("sph/shift A = {} max = {} dx correct {}", A_, max_, correct_ ? "yes" : "no");
}

namespace {
struct Shift {
  Vec3 dr = Vec3::Zero(), dv = Vec3::Zero();
  double drho = 0.0;
};

template <typename Kernel>
void computeShifts(const Particles& P, const NeighborList& list, const Kernel& kernel,
                   std::uint32_t groupBit, int dimension, double D, double maxFraction,
                   bool correct, std::vector<Shift>& shifts) {
  const double cut2 = 4.0 * kernel.h * kernel.h;
  const double w0 = kernel.W(0.0);
  const std::int64_t n = static_cast<std::int64_t>(P.owned());
#pragma omp parallel for schedule(dynamic, 128)
  for (std::int64_t a = 0; a < n; ++a) {
    if (!(P.groupMask[a] & groupBit)) continue;
    const Vec3 xa = P.x[a], va = P.v[a];
    const double rhoa = P.rho[a], Va = P.mass[a] / rhoa;
    double C = Va * w0;
    Vec3 gradC = Vec3::Zero(), gradRho = Vec3::Zero();
    Eigen::Matrix3d gradV = Eigen::Matrix3d::Zero();  // (∂v_i/∂x_j)
    for (const std::uint32_t* it = list.begin(a); it != list.end(a); ++it) {
      const std::uint32_t b = *it;
      const Vec3 xab = xa - P.x[b];
      const double r2 = xab.squaredNorm();
      if (r2 >= cut2) continue;
      const double r = std::sqrt(r2);
      const double Vb = P.mass[b] / P.rho[b];
      const Vec3 gradW = kernel.gradFactor(r) * xab;
      C += Vb * kernel.W(r);
      gradC += Vb * gradW;
      if (correct) {
        gradV += (Vb * (P.v[b] - va)) * gradW.transpose();
        gradRho += (Vb * (P.rho[b] - rhoa)) * gradW;
      }
    }
    Shift& s = shifts[static_cast<size_t>(a)];
    if (C < FixSphShift::kSurfaceKernelSum) continue;
    Vec3 dr = -D * gradC;
    const double limit = maxFraction * std::pow(Va, 1.0 / dimension), length = dr.norm();
    if (length > limit) dr *= limit / length;
    s.dr = dr;
    if (correct) {
      s.dv = gradV * dr;
      s.drho = gradRho.dot(dr);
    }
  }
}
}  // namespace

void FixSphShift::endOfStep(RunContext& context) {
  Particles& P = context.system.particles;
  const size_t n = P.owned();
  // finalIntegrate changed the owned velocities (and densities): the ghosts follow.
  refreshGhosts(P);
  double speed2 = 0.0;
  for (size_t a = 0; a < n; ++a) {
    if (P.groupMask[a] & groupBit()) speed2 = std::max(speed2, P.v[a].squaredNorm());
  }
  const PairSphParams& pair = context.pair();
  const double D = A_ * pair.h * std::sqrt(speed2) * context.dt();
  if (D <= 0.0) return;
  std::vector<Shift> shifts(n);
  withKernel(pair.kernel, context.dimension(), pair.h, [&](const auto& kernel) {
    computeShifts(P, context.neighbors, kernel, groupBit(), context.dimension(), D, max_, correct_,
                  shifts);
  });
  for (size_t a = 0; a < n; ++a) {
    P.x[a] += shifts[a].dr;
    if (correct_) {
      P.v[a] += shifts[a].dv;
      P.rho[a] += shifts[a].drho;
    }
  }
  // A particle shifted across a periodic boundary is wrapped at the next list build, as one
  // moved there by the integrator is; the ghosts take the new positions now.
  refreshGhosts(P);
}

}  // namespace sph
