// The processor grid, the subdomains and the halo exchange, on the one rank a unit test has
// (where every periodic neighbour is this rank itself, so the halo must be the periodic
// images), and the processors command.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "commands/test_session.h"
#include "neighbor/periodic_ghosts.h"
#include "parallel/domain_exchange.h"

using namespace sph;

TEST_CASE("decomposition: the automatic grid has the least subdomain surface", "[parallel]") {
  const ProcessorRequest any;
  // A long 2D tube cuts along its length; a square into a square grid.
  CHECK(Decomposition::chooseGrid(any, Vec3(10, 1, 1), 2, 4) == std::array<int, 3>{4, 1, 1});
  CHECK(Decomposition::chooseGrid(any, Vec3(1, 1, 1), 2, 4) == std::array<int, 3>{2, 2, 1});
  CHECK(Decomposition::chooseGrid(any, Vec3(1, 1, 1), 3, 8) == std::array<int, 3>{2, 2, 2});
  CHECK(Decomposition::chooseGrid(any, Vec3(1, 1, 1), 2, 3) == std::array<int, 3>{1, 3, 1});
  ProcessorRequest fixed;
  fixed.grid = {0, 4, 0};
  CHECK(Decomposition::chooseGrid(fixed, Vec3(10, 1, 1), 2, 4) == std::array<int, 3>{1, 4, 1});
  fixed.grid = {3, 0, 0};
  CHECK_THROWS_WITH(Decomposition::chooseGrid(fixed, Vec3(1, 1, 1), 2, 4),
                    "processors: a 3 x * x * grid cannot hold 4 ranks");
}

TEST_CASE("decomposition: subdomains tile the box and each position has one owner", "[parallel]") {
  Box box;
  box.defined = true;
  box.lo = Vec3(-1, 0, 0), box.hi = Vec3(3, 2, 1);
  box.boundary = {BoundaryKind::Periodic, BoundaryKind::Fixed, BoundaryKind::Periodic};
  const std::array<int, 3> grid{4, 2, 1};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int rank = 0; rank < 8; ++rank) {
    Decomposition D;
    D.setup(grid, rank);
    CHECK(D.rank() == rank);
    CHECK(D.hi(box, 0) - D.lo(box, 0) == Approx(1.0));
    CHECK(D.narrowest(box, 1) == Approx(1.0));
    // Periodic in x: the neighbours wrap; fixed in y: none beyond the box.
    CHECK(D.neighbor(box, 0, +1) == D.rankAt({(D.coords()[0] + 1) % 4, D.coords()[1], 0}));
    CHECK(D.neighbor(box, 1, -1) == (D.coords()[1] == 0 ? -1 : rank - 4));
    for (int k = 0; k < 200; ++k) {
      const Vec3 x(-1 + 4 * u(random), 2 * u(random), u(random));
      const bool inside = x.x() >= D.lo(box, 0) && x.x() < D.hi(box, 0) && x.y() >= D.lo(box, 1) &&
                          x.y() < D.hi(box, 1);
      CHECK((D.rankOf(x, box) == rank) == inside);
    }
  }
  Decomposition D;
  D.setup(grid, 0);
  D.setCuts(0, {0.0, 0.1, 0.5, 0.6, 1.0});
  CHECK(D.rankOf(Vec3(-0.7, 0.5, 0), box) == 0);     // x fraction 0.075 < 0.1
  CHECK(D.rankOf(Vec3(-0.5, 0.5, 0), box) == 1);     // 0.125
  CHECK(D.rankOf(Vec3(1.2, 1.5, 0), box) == 4 + 2);  // 0.55, upper row
  CHECK(D.narrowest(box, 0) == Approx(0.4));
}

TEST_CASE(
    "halo: on one rank the halo is the periodic images, and refreshing follows the "
    "sources",
    "[parallel]") {
  for (int dimension : {2, 3}) {
    Box box;
    box.defined = true;
    box.lo = Vec3::Zero(), box.hi = Vec3(1.0, 0.8, dimension == 3 ? 0.6 : 1.0);
    box.boundary = {BoundaryKind::Periodic, BoundaryKind::Periodic,
                    dimension == 3 ? BoundaryKind::Fixed : BoundaryKind::Periodic};
    std::mt19937 random(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Particles P;
    P.setDimension(dimension);
    for (int k = 0; k < 400; ++k) {
      const Vec3 x(u(random), 0.8 * u(random), dimension == 3 ? 0.6 * u(random) : 0.0);
      const size_t a = P.addOwned(k + 1, 1, x, 1.0, 1000.0 + k);
      P.v[a] = Vec3(u(random), u(random), 0.0);
    }
    const double cutoff = 0.15;
    Particles images = P;
    createPeriodicGhosts(images, box, dimension, cutoff);
    Decomposition D;
    D.setup({1, 1, 1}, 0);
    createHaloGhosts(P, D, box, dimension, cutoff, world());
    REQUIRE(P.ghosts() == images.ghosts());
    REQUIRE(P.ghosts() > 100);
    const auto ghostSet = [](const Particles& Q) {
      std::vector<std::array<double, 4>> out;
      for (size_t g = Q.owned(); g < Q.size(); ++g)
        out.push_back({static_cast<double>(Q.id[g]), Q.x[g].x(), Q.x[g].y(), Q.x[g].z()});
      std::sort(out.begin(), out.end());
      return out;
    };
    CHECK(ghostSet(P) == ghostSet(images));
    // The sources move and change: the ghosts follow on refresh.
    for (size_t i = 0; i < P.owned(); ++i) {
      P.rho[i] += 1.0, P.v[i] = Vec3(0.5, -0.25, 0.0), images.rho[i] += 1.0;
      images.v[i] = P.v[i];
    }
    refreshGhosts(P), refreshGhosts(images);
    CHECK(ghostSet(P) == ghostSet(images));
    for (size_t g = P.owned(); g < P.size(); ++g) {
      CHECK(P.rho[g] == 1001.0 + static_cast<double>(P.id[g] - 1));
      CHECK(P.v[g].x() == 0.5);
    }
  }
}

TEST_CASE("processors: the grid must hold the ranks and come before the box", "[parallel]") {
  sph::test::TestSession t;
  CHECK(!t.run("processors * * *\n"));
  CHECK(t.errorOf("processors 2 * *") ==
        "ERROR: processors: expected a grid that can hold the 1 MPI rank of this run, got 2 x * "
        "x * (in.test:1)");
  CHECK(t.errorOf("processors 0 1 1") ==
        "ERROR: processors: expected PX, a positive integer or *, got '0' (in.test:1)");
  CHECK(!t.run("dimension 2\n"));
  CHECK(t.errorOf("processors 1 1 2") ==
        "ERROR: processors: expected PZ 1 or * in a 2D scene, got 2 (in.test:1)");
  CHECK(!t.run("region box block 0 1 0 1 -0.5 0.5 units box\ncreate_box 1 box\n"));
  CHECK(t.errorOf("processors 1 1 1") ==
        "ERROR: processors: the box exists already; processors must come before create_box or "
        "read_data (in.test:1)");
}
