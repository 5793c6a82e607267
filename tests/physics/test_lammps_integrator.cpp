// fix sph and sph/stationary (LAMMPS's FixSPH) against nve/sph: the same kick-drift-kick, but
// the forces see rho and e advanced half a step instead of a whole one.
#include <catch2/catch.hpp>

#include "fixes/fix_nve_sph.h"
#include "output/output_fixture.h"
#include "state/run_context.h"

using namespace sph;

namespace {
struct Stepped {
  Vec3 xForces, vForces, xEnd, vEnd;  // after initialIntegrate, and after finalIntegrate
  double rhoForces, eForces, rhoEnd, eEnd;
};

// One particle with known rates: f, drho/dt and de/dt before the forces, other rates after.
Stepped step(bool stationary, FixNveSph::Scheme scheme) {
  System s;
  s.dimension = 2;
  test::setBox(s, Vec3(-1, -1, -0.5), Vec3(1, 1, 0.5));
  test::addParticle(s, {1, 1, Vec3(0.1, 0.2, 0), Vec3(0.5, -0.25, 0), Vec3::Zero(), 2.0, 1000, 0});
  Particles& P = s.particles;
  P.e[0] = 3.0;
  P.f[0] = Vec3(4.0, 2.0, 0.0), P.drho[0] = 10.0, P.de[0] = -1.0;
  s.dt = 0.01;
  Log log;
  NeighborList none;
  RunContext context{s, log, none, PhysicsConfig{}};
  context.config.continuity = true, context.config.evolveEnergy = true;
  FixNveSph fix("i", "all", 1u, stationary, scheme);
  fix.initialIntegrate(context);
  Stepped out;
  out.xForces = P.x[0], out.vForces = P.v[0], out.rhoForces = P.rho[0], out.eForces = P.e[0];
  P.f[0] = Vec3(-2.0, 6.0, 0.0), P.drho[0] = -4.0, P.de[0] = 0.5;  // the new forces
  fix.finalIntegrate(context);
  out.xEnd = P.x[0], out.vEnd = P.v[0], out.rhoEnd = P.rho[0], out.eEnd = P.e[0];
  return out;
}
}  // namespace

TEST_CASE("fix sph is LAMMPS's FixSPH: rho and e half a step ahead for the forces",
          "[physics][lammps]") {
  const double dt = 0.01, m = 2.0;
  const Stepped lammps = step(false, FixNveSph::Scheme::Lammps);
  const Stepped own = step(false, FixNveSph::Scheme::Predicted);
  // LAMMPS: rho += dt/2 drho; e += dt/2 de; vest = v + dt f/m; v += dt/2 f/m; x += dt v.
  const Vec3 vHalf = Vec3(0.5, -0.25, 0) + 0.5 * dt * Vec3(4.0, 2.0, 0) / m;
  CHECK(lammps.rhoForces == Approx(1000 + 0.5 * dt * 10.0).epsilon(1e-15));
  CHECK(lammps.eForces == Approx(3.0 - 0.5 * dt).epsilon(1e-15));
  CHECK((lammps.vForces - (Vec3(0.5, -0.25, 0) + dt * Vec3(4.0, 2.0, 0) / m)).norm() < 1e-15);
  CHECK((lammps.xForces - (Vec3(0.1, 0.2, 0) + dt * vHalf)).norm() < 1e-15);
  // nve/sph advances rho and e a whole step for the forces; x and v alike.
  CHECK(own.rhoForces == Approx(1000 + dt * 10.0).epsilon(1e-15));
  CHECK(own.eForces == Approx(3.0 - dt).epsilon(1e-15));
  CHECK(own.xForces == lammps.xForces);
  CHECK(own.vForces == lammps.vForces);
  // The second half is the same in both: v += dt/2 f/m, rho += dt/2 drho, e += dt/2 de.
  for (const Stepped* s : {&lammps, &own}) {
    CHECK((s->vEnd - (vHalf + 0.5 * dt * Vec3(-2.0, 6.0, 0) / m)).norm() < 1e-15);
    CHECK(s->rhoEnd == Approx(1000 + 0.5 * dt * (10.0 - 4.0)).epsilon(1e-15));
    CHECK(s->eEnd == Approx(3.0 + 0.5 * dt * (-1.0 + 0.5)).epsilon(1e-15));
    CHECK(s->xEnd == lammps.xForces);
  }
}

TEST_CASE("fix sph/stationary keeps x and v and advances rho and e by halves",
          "[physics][lammps]") {
  const double dt = 0.01;
  const Stepped wall = step(true, FixNveSph::Scheme::Lammps);
  CHECK(wall.xEnd == Vec3(0.1, 0.2, 0));
  CHECK(wall.vEnd == Vec3(0.5, -0.25, 0));
  CHECK(wall.rhoForces == Approx(1000 + 0.5 * dt * 10.0).epsilon(1e-15));
  CHECK(wall.rhoEnd == Approx(1000 + 0.5 * dt * (10.0 - 4.0)).epsilon(1e-15));
  CHECK(wall.eEnd == Approx(3.0 + 0.5 * dt * (-1.0 + 0.5)).epsilon(1e-15));
  CHECK(step(true, FixNveSph::Scheme::Predicted).rhoForces == Approx(1000 + dt * 10.0));
}
