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
  const auto x = P.x.pointers(), v = P.v.pointers();  // the scene's `dimension` components
  const double* rho = P.rho.data();
  const double* mass = P.mass.data();
  // The sums in plain doubles over the components: Eigen's small temporaries in this loop cost
  // little at -O3 but make it 20 times slower under AddressSanitizer (each one's stack slot
  // poisoned and unpoisoned per neighbour), which the test suite runs too.
#pragma omp parallel for schedule(dynamic, 128)
  for (std::int64_t a = 0; a < n; ++a) {
    if (!(P.groupMask[a] & groupBit)) continue;
    const double rhoa = rho[a], Va = mass[a] / rhoa;
    double C = Va * w0;
    double gradC[3] = {}, gradRho[3] = {};
    double gradV[3][3] = {};  // (∂v_i/∂x_j)
    for (const std::uint32_t* it = list.begin(a); it != list.end(a); ++it) {
      const std::uint32_t b = *it;
      double xab[3] = {}, r2 = 0.0;
      for (int j = 0; j < dimension; ++j) {
        xab[j] = x[j][a] - x[j][b];
        r2 += xab[j] * xab[j];
      }
      if (r2 >= cut2) continue;
      const double r = std::sqrt(r2);
      const double Vb = mass[b] / rho[b];
      const double VbF = Vb * kernel.gradFactor(r);  // V_b ∇_a W_ab = VbF x_ab
      C += Vb * kernel.W(r);
      for (int j = 0; j < dimension; ++j) gradC[j] += VbF * xab[j];
      if (correct) {
        const double drho = rho[b] - rhoa;
        for (int i = 0; i < dimension; ++i) {
          const double dv = v[i][b] - v[i][a];
          for (int j = 0; j < dimension; ++j) gradV[i][j] += dv * VbF * xab[j];
          gradRho[i] += drho * VbF * xab[i];
        }
      }
    }
    Shift& s = shifts[static_cast<size_t>(a)];
    if (C < FixSphShift::kSurfaceKernelSum) continue;
    Vec3 dr = -D * Vec3(gradC[0], gradC[1], gradC[2]);
    const double limit = maxFraction * std::pow(Va, 1.0 / dimension), length = dr.norm();
    if (length > limit) dr *= limit / length;
    s.dr = dr;
    if (correct) {
      for (int i = 0; i < 3; ++i) {
        s.dv[i] = gradV[i][0] * dr.x() + gradV[i][1] * dr.y() + gradV[i][2] * dr.z();
      }
      s.drho = gradRho[0] * dr.x() + gradRho[1] * dr.y() + gradRho[2] * dr.z();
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
