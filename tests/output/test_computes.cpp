// compute reduce, sph/rho/atom, sph/p/atom and sph/integrity/atom.
#include <catch2/catch.hpp>
#include <cmath>

#include "commands/test_session.h"
#include "core/error.h"
#include "output/compute_ke.h"
#include "output/compute_particle_value.h"
#include "output/compute_reduce.h"
#include "output/compute_sph_integrity_atom.h"
#include "output/neighbor_sum.h"
#include "output_fixture.h"
#include "sph/kernels.h"

using namespace sph;

namespace {
// A pair style with no optional terms.
PairSphParams pairOf(KernelKind kernel, double h) {
  PairSphParams pair;
  pair.kernel = kernel, pair.h = h;
  return pair;
}

// Four particles; the first and third are in group bit 2.
void fourParticles(System& s) {
  test::addParticle(s, {1, 1, Vec3(1, 2, 3), Vec3(-1, 0.5, 0), Vec3(2, 0, 0), 1.0, 1000, 5, 1});
  test::addParticle(s, {2, 2, Vec3(4, -5, 6), Vec3(2, 1, 0), Vec3(0, 3, 0), 2.0, 1010, -5, 2});
  test::addParticle(s, {3, 1, Vec3(-7, 8, 9), Vec3(0.25, 0, 1), Vec3(0, 0, -1), 3.0, 990, 15, 3});
  test::addParticle(s, {4, 2, Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 1), 4.0, 1005, 0, 4});
  for (size_t i : {0, 2}) s.particles.groupMask[i] |= 2u;
}

double reduceOf(const System& s, std::uint32_t bit, ReduceMode mode, const std::string& input) {
  ComputeReduceParams params;
  params.mode = mode;
  params.input = input.rfind("c_", 0) == 0 ? computeOutputField(input.substr(2))
                                           : particleOutputField(*findParticleField(input));
  return ComputeReduce("r", "g", bit, params).scalar(s);
}
}  // namespace

TEST_CASE("compute reduce gives sum, min, max and ave over its group", "[output]") {
  System s;
  fourParticles(s);
  CHECK(reduceOf(s, 1u, ReduceMode::Sum, "mass") == 10.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Ave, "mass") == 2.5);
  CHECK(reduceOf(s, 1u, ReduceMode::Max, "rho") == 1010.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Min, "rho") == 990.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Min, "y") == -5.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Max, "z") == 9.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Sum, "vx") == 1.25);
  CHECK(reduceOf(s, 1u, ReduceMode::Max, "vy") == 1.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Max, "vz") == 1.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Sum, "fx") == 3.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Sum, "fy") == 4.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Min, "fz") == -1.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Min, "p") == -5.0);
  CHECK(reduceOf(s, 1u, ReduceMode::Ave, "e") == 2.5);
  CHECK(reduceOf(s, 1u, ReduceMode::Max, "x") == 4.0);
  // Group bit 2: particles 1 and 3 only.
  CHECK(reduceOf(s, 2u, ReduceMode::Sum, "mass") == 4.0);
  CHECK(reduceOf(s, 2u, ReduceMode::Max, "p") == 15.0);
  CHECK(reduceOf(s, 2u, ReduceMode::Min, "x") == -7.0);
  CHECK(reduceOf(s, 2u, ReduceMode::Ave, "rho") == 995.0);
  // An empty group gives 0.
  CHECK(reduceOf(s, 4u, ReduceMode::Max, "rho") == 0.0);
  CHECK(reduceOf(s, 4u, ReduceMode::Sum, "rho") == 0.0);
}

TEST_CASE("sph/rho/atom and sph/p/atom copy rho and p, 0 outside the group", "[output]") {
  System s;
  fourParticles(s);
  const ComputeParticleValue rho("r", "g", 2u, kDensityAtom);
  const ComputeParticleValue p("p", "g", 2u, kPressureAtom);
  CHECK(rho.perParticle());
  CHECK(p.perParticle());
  CHECK(rho.values(s) == std::vector<double>{1000, 0, 990, 0});
  CHECK(p.values(s) == std::vector<double>{5, 0, 15, 0});
  CHECK(ComputeParticleValue("r", "all", 1u, kDensityAtom).values(s) ==
        std::vector<double>{1000, 1010, 990, 1005});
  CHECK_THROWS_AS(rho.scalar(s), RunError);
  CHECK(rho.describe() == "sph/rho/atom: per-particle density rho (kg/m^3) of group g");
}

TEST_CASE("sph/e/atom is m e (LAMMPS's esph), ke/atom m v^2 / 2, ke their group's sum",
          "[output]") {
  System s;
  fourParticles(s);
  Particles& P = s.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    P.e[i] = 10.0 * static_cast<double>(i + 1);
    P.v[i] = Vec3(static_cast<double>(i), 1.0, 0.0);
  }
  std::vector<double> energy, kinetic;
  double groupKe = 0.0;
  for (size_t i = 0; i < P.owned(); ++i) {
    const bool in = P.groupMask[i] & 2u;
    energy.push_back(in ? P.mass[i] * P.e[i] : 0.0);
    kinetic.push_back(in ? 0.5 * P.mass[i] * (i * i + 1.0) : 0.0);
    groupKe += kinetic.back();
  }
  CHECK(ComputeParticleValue("e", "g", 2u, kEnergyAtom).values(s) == energy);
  CHECK(ComputeParticleValue("k", "g", 2u, kKineticEnergyAtom).values(s) == kinetic);
  const ComputeKe ke("ke", "g", 2u);
  REQUIRE(groupKe > 0.0);
  CHECK(ke.scalar(s) == groupKe);
  CHECK(ke.extensive());
  CHECK_FALSE(ke.perParticle());
  CHECK_THROWS_AS(ke.values(s), RunError);
}

TEST_CASE("compute reduce of a per-particle compute", "[output]") {
  test::TestSession t;
  System& s = t.session().system();
  fourParticles(s);
  REQUIRE_FALSE(
      t.run("compute pp all sph/p/atom\n"
            "compute pmax all reduce max c_pp\n"
            "compute psum all reduce sum c_pp\n"));
  CHECK(s.findCompute("pmax")->scalar(s) == 15.0);
  CHECK(s.findCompute("psum")->scalar(s) == 15.0);
  CHECK_FALSE(s.findCompute("pmax")->perParticle());
  s.computes.erase(s.computes.begin());  // pp gone
  CHECK_THROWS_WITH(s.findCompute("pmax")->scalar(s),
                    "compute pmax: c_pp: compute 'pp' no longer exists");
}

namespace {
// A square lattice of nx by ny particles of spacing dx in 2D, mass = rho dx^2, filling the box
// [0, nx dx) x [0, ny dx) (periodic in x; periodic in y unless `surfaces`).
void squareLattice(System& s, int nx, int ny, double dx, bool surfaces) {
  s.setDimension(2);
  const double rho = 1000.0;
  test::setBox(s, Vec3(0, 0, -0.5 * dx), Vec3(nx * dx, ny * dx, 0.5 * dx), BoundaryKind::Periodic,
               surfaces ? BoundaryKind::Fixed : BoundaryKind::Periodic);
  std::int64_t id = 1;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      test::addParticle(s, {id++, 1, Vec3((i + 0.5) * dx, (j + 0.5) * dx, 0), Vec3::Zero(),
                            Vec3::Zero(), rho * dx * dx, rho});
    }
  }
}

std::vector<double> integrity(const System& s) {
  return ComputeSphIntegrityAtom("i", "all", 1u).values(s);
}
}  // namespace

TEST_CASE("sph/integrity/atom is 1 in the bulk of a lattice, both kernels", "[output]") {
  for (KernelKind kernel : {KernelKind::CubicSpline, KernelKind::Wendland}) {
    for (double ratio : {1.5, 4.0}) {
      INFO((kernel == KernelKind::Wendland ? "wendland" : "cubicspline") << " h/dx " << ratio);
      System s;
      const double dx = 0.001;
      squareLattice(s, 24, 40, dx, false);  // fully periodic: every particle is bulk
      s.pair = pairOf(kernel, ratio * dx);
      const auto values = integrity(s);
      REQUIRE(values.size() == 24u * 40u);
      for (double v : values) CHECK(v == Approx(1.0).margin(1e-2));
      // The same everywhere: the periodic images are found across every side.
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      CHECK(*hi - *lo < 1e-9);
    }
  }
}

TEST_CASE("sph/integrity/atom is about 0.5 at a flat free surface, both kernels", "[output]") {
  for (KernelKind kernel : {KernelKind::CubicSpline, KernelKind::Wendland}) {
    INFO((kernel == KernelKind::Wendland ? "wendland" : "cubicspline"));
    const double dx = 0.001;
    const int nx = 40, ny = 30;
    // Well resolved (h = 4 dx), the top and bottom rows read 1/2 within 0.1, the middle 1.
    {
      System s;
      squareLattice(s, nx, ny, dx, true);
      s.pair = pairOf(kernel, 4.0 * dx);
      const auto values = integrity(s);
      for (int i = 0; i < nx; ++i) {
        CHECK(values[static_cast<size_t>((ny - 1) * nx + i)] == Approx(0.5).margin(0.1));
        CHECK(values[static_cast<size_t>(i)] == Approx(0.5).margin(0.1));
        CHECK(values[static_cast<size_t>((ny / 2) * nx + i)] == Approx(1.0).margin(1e-2));
      }
    }
    // At the usual h = 1.5 dx the surface row keeps its own row's share: by symmetry it reads
    // (bulk + own row) / 2 with the own row sum_i dx^2 W(i dx), about 0.73-0.75.
    {
      System s;
      squareLattice(s, nx, ny, dx, true);
      const double h = 1.5 * dx;
      s.pair = pairOf(kernel, h);
      const auto values = integrity(s);
      double row = 0.0;
      for (int i = -10; i <= 10; ++i) row += dx * dx * kernelValue(kernel, 2, h, std::abs(i) * dx);
      const double bulk = values[static_cast<size_t>((ny / 2) * nx)];
      CHECK(bulk == Approx(1.0).margin(1e-2));
      CHECK(values[static_cast<size_t>((ny - 1) * nx + 3)] ==
            Approx((bulk + row) / 2).epsilon(1e-12));
      CHECK(values[static_cast<size_t>((ny - 1) * nx + 3)] < 0.8);
    }
  }
}

TEST_CASE("sph/integrity/atom: a lone particle sees only itself, groups give 0", "[output]") {
  System s;
  s.setDimension(2);
  test::addParticle(s, {1, 1, Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero(), 2.0, 1000});
  test::addParticle(s, {2, 1, Vec3(1, 0, 0), Vec3::Zero(), Vec3::Zero(), 3.0, 1000});
  s.particles.groupMask[1] |= 2u;
  s.pair = pairOf(KernelKind::CubicSpline, 0.01);
  const double w0 = CubicSplineKernel<2>(0.01).W(0.0);
  auto values = integrity(s);
  CHECK(values[0] == Approx(2.0 / 1000 * w0));
  CHECK(values[1] == Approx(3.0 / 1000 * w0));
  CHECK(ComputeSphIntegrityAtom("i", "g", 2u).values(s) == std::vector<double>{0.0, values[1]});
  // Without a pair style there is no kernel.
  s.pair.reset();
  CHECK_THROWS_WITH(integrity(s),
                    "compute i: sph/integrity/atom needs a pair_style sph (for the kernel and H)");
}

TEST_CASE("neighborKernelSum agrees with the sum over all pairs", "[output]") {
  // Scattered particles in a 3D box periodic in x only, against a direct O(N^2) sum with the
  // minimum image.
  System s;
  test::setBox(s, Vec3(0, 0, 0), Vec3(0.02, 0.01, 0.01), BoundaryKind::Periodic,
               BoundaryKind::Fixed, BoundaryKind::Shrink);
  std::uint32_t seed = 12345;
  const auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) / double(1u << 24);
  };
  for (int k = 0; k < 300; ++k) {
    test::addParticle(s, {k + 1, 1, Vec3(0.02 * next(), 0.01 * next(), 0.01 * next())});
  }
  std::vector<double> weight(300);
  for (auto& w : weight) w = 1e-6 * (1.0 + next());
  const double h = 0.0012;
  for (KernelKind kernel : {KernelKind::CubicSpline, KernelKind::Wendland}) {
    const auto sum = neighborKernelSum(s.particles, s.box, 3, kernel, h, weight);
    for (size_t a = 0; a < 300; ++a) {
      double direct = 0.0;
      for (size_t b = 0; b < 300; ++b) {
        Vec3 d = s.particles.x[a] - s.particles.x[b];
        d.x() -= 0.02 * std::round(d.x() / 0.02);
        direct += weight[b] * kernelValue(kernel, 3, h, d.norm());
      }
      CHECK(sum[a] == Approx(direct).epsilon(1e-12));
    }
  }
}
