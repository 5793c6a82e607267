// The pair loop against the formulas, term by term, for two particles computed by hand.
#include <catch2/catch.hpp>
#include <cmath>

#include "neighbor/neighbor_list.h"
#include "sph/force_loop.h"
#include "sph/kernels.h"

using namespace sph;

namespace {
struct Pair {
  Particles P;
  NeighborList list;
  PairSphParams params;
  PhysicsConfig config;
  double deltaP = 0.0008;

  Pair() {
    P.addOwned(1, 1, Vec3(0.0, 0.0, 0.0), 1.0e-3, 1010.0);
    P.addOwned(2, 1, Vec3(0.0009, 0.0004, 0.0), 1.5e-3, 990.0);
    P.v[0] = Vec3(0.3, 0.1, 0.0);
    P.v[1] = Vec3(-0.2, 0.05, 0.0);  // approaching: v_ab . x_ab < 0
    P.p[0] = 250.0;
    P.p[1] = -120.0;  // negative: tensile correction acts
    P.soundSpeed[0] = 20.0;
    P.soundSpeed[1] = 22.0;
    params.kernel = KernelKind::Wendland;
    params.h = 0.0013;
  }
  void compute() {
    list.build(P, 2, 2 * params.h, {}, 0);
    computePairForces(P, list, params, config, 2, deltaP);
  }
};
}  // namespace

TEST_CASE("the pair loop computes each term as its formula", "[physics][pair]") {
  Pair pair;
  pair.params.artVisc = ArtificialViscosity{0.1, 0.2, 25.0, 1.69e-8};
  pair.params.tensCorr = TensileCorrection{0.2, std::nullopt};
  pair.params.laminarVisc = LaminarViscosity{1e-6};
  pair.config.continuity = pair.config.energy = true;
  pair.config.diffusionDelta = 0.1;
  pair.compute();

  // By hand, for particle a = 0 and b = 1.
  const WendlandKernel<2> W(pair.params.h);
  const Particles& P = pair.P;
  const Vec3 xab = P.x[0] - P.x[1], vab = P.v[0] - P.v[1];
  const double r2 = xab.squaredNorm(), r = std::sqrt(r2), F = W.gradFactor(r);
  const double ra = P.rho[0], rb = P.rho[1], ma = P.mass[0], mb = P.mass[1];
  const double vr = vab.dot(xab);
  REQUIRE(vr < 0.0);
  const double mu = pair.params.h * vr / (r2 + 1.69e-8);
  const double Pi = (-0.1 * 25.0 * mu + 0.2 * mu * mu) / (0.5 * (ra + rb));
  const double pressure = P.p[0] / (ra * ra) + P.p[1] / (rb * rb);
  const double Rab = 0.2 * 120.0 / (rb * rb);  // only b has P < 0
  const double f = W.W(r) / W.W(pair.deltaP);
  const Vec3 momentum = -mb * (pressure + Pi + Rab * f * f * f * f) * F * xab;
  const Vec3 laminar = mb * 1e-6 * (ra + rb) / (ra * rb) * F * r2 /
                       (r2 + 0.01 * pair.params.h * pair.params.h) * vab;
  const double continuity = mb * F * vr;
  const double diffusion = 2 * 0.1 * pair.params.h * 21.0 * (ra - rb) * F * mb / rb;
  const double energy = mb * (P.p[0] / (ra * ra) + 0.5 * Pi) * F * vr;

  for (int d = 0; d < 3; ++d) {
    CHECK(P.f[0][d] == Approx(ma * (momentum + laminar)[d]).epsilon(1e-12).margin(1e-30));
  }
  CHECK(P.drho[0] == Approx(continuity + diffusion).epsilon(1e-12));
  CHECK(P.de[0] == Approx(energy).epsilon(1e-12));
  // Newton's third law: the forces on a and b cancel.
  CHECK((P.f[0] + P.f[1]).norm() < 1e-15 * P.f[0].norm());
}

TEST_CASE("a term that is off contributes nothing", "[physics][pair]") {
  Pair bare;
  bare.compute();
  const Particles& P = bare.P;
  const WendlandKernel<2> W(bare.params.h);
  const Vec3 xab = P.x[0] - P.x[1];
  const double F = W.gradFactor(xab.norm());
  const double pressure = P.p[0] / (P.rho[0] * P.rho[0]) + P.p[1] / (P.rho[1] * P.rho[1]);
  const Vec3 expected = -P.mass[0] * P.mass[1] * pressure * F * xab;
  CHECK((P.f[0] - expected).norm() < 1e-12 * expected.norm());
  CHECK(P.drho[0] == 0.0);
  CHECK(P.de[0] == 0.0);
}
