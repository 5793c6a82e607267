// The particle store's vector fields hold as many components as the scene has dimensions.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "../commands/test_session.h"
#include "particles/particles.h"

using sph::Particles;
using sph::Vec3;
using sph::VectorField;

TEST_CASE("vector field: a 2D field stores and writes no z", "[unit]") {
  VectorField f(2);
  f.push_back(Vec3(1.0, 2.0, 5.0));
  CHECK(f[0] == Vec3(1.0, 2.0, 0.0));  // z = 0 by definition in 2D
  f[0] += Vec3(0.5, 0.25, 7.0);
  CHECK(f[0] == Vec3(1.5, 2.25, 0.0));
  CHECK(f.component(1)[0] == 2.25);
  CHECK_THROWS_AS(f.component(2), std::logic_error);
  CHECK_THROWS_AS(f[0][2], std::logic_error);
  CHECK(f[0].z() == 0.0);
  VectorField g(3);
  g.push_back(Vec3(1.0, 2.0, 3.0));
  CHECK(g[0] == Vec3(1.0, 2.0, 3.0));
  CHECK(g.prefix(1) == g);
}

TEST_CASE("particles: the store takes the scene's dimension and keeps it when cleared", "[unit]") {
  Particles P;
  CHECK(P.dimension() == 3);
  P.setDimension(2);
  P.addOwned(1, 1, Vec3(0.1, 0.2, 0.0), 1.0, 1000.0);
  CHECK(P.v.dimension() == 2);
  CHECK(P.f.dimension() == 2);
  CHECK(P.vHalf.dimension() == 2);
  P.clear();
  CHECK(P.dimension() == 2);
  // 3 to 2 drops z only where it is 0 everywhere.
  Particles Q;
  Q.addOwned(1, 1, Vec3(0.1, 0.2, 0.3), 1.0, 1000.0);
  CHECK_THROWS_AS(Q.setDimension(2), std::logic_error);
  Q.x[0] = Vec3(0.1, 0.2, 0.0);
  Q.setDimension(2);
  CHECK(Q.x[0] == Vec3(0.1, 0.2, 0.0));
}

TEST_CASE("particles: a 2D scene's store has two components", "[unit]") {
  sph::test::TestSession t;
  REQUIRE_FALSE(
      t.run("dimension 2\nboundary f f p\nlattice sq 0.001\n"
            "region box block 0 10 0 10 -0.5 0.5\ncreate_box 1 box\n"
            "create_atoms 1 box\n"));
  const Particles& P = t.session().system().particles;
  CHECK(P.owned() == 100);
  CHECK(P.x.dimension() == 2);
  CHECK(P.v.dimension() == 2);
}
