// Runs that go wrong (a density out of range, non-finite values, lost particles, a step above
// the stability limit), the time-step fixes, run's every/upto, determinism, and the two seed
// pair_style lines on a small water scene built with the scene commands.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <numeric>

#include "../commands/test_session.h"
#include "scene_builder.h"
#include "text_search.h"

using namespace sph;
using sph::test::TestSession;

namespace {
// A 2D patch of n x n particles (spacing dx, density 1000, at rest) filling [0, n dx)^2, in a
// box with two patch widths of room on every side.
size_t patchScene(System& s, int n, double dx, BoundaryKind boundary = BoundaryKind::Fixed) {
  const double L = n * dx;
  test::makeBox(s, 2, Vec3(-2 * L, -2 * L, -1), Vec3(3 * L, 3 * L, 1), boundary);
  return test::fillLattice(s, Vec3::Zero(), Vec3(L, L, 0), dx, 1000.0);
}

// The particle state ordered by id (runs reorder particles by cell).
struct State {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v;
  std::vector<double> rho;
};

State sorted(const System& s) {
  const Particles& P = s.particles;
  std::vector<size_t> order(P.owned());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return P.id[a] < P.id[b]; });
  State out;
  for (size_t i : order) {
    out.id.push_back(P.id[i]);
    out.x.push_back(P.x[i]);
    out.v.push_back(P.v[i]);
    out.rho.push_back(P.rho[i]);
  }
  return out;
}

bool identical(const State& a, const State& b) {
  return a.id == b.id && a.x == b.x && a.v == b.v && a.rho == b.rho;
}

// The largest difference of positions relative to the patch size, of velocities relative to
// the largest speed, of densities relative to the density.
double largestRelativeDifference(const State& a, const State& b, double size) {
  REQUIRE(a.id == b.id);
  double vmax = 0.0;
  for (const Vec3& v : a.v) vmax = std::max(vmax, v.norm());
  double worst = 0.0;
  for (size_t i = 0; i < a.id.size(); ++i) {
    worst = std::max(worst, (a.x[i] - b.x[i]).norm() / size);
    worst = std::max(worst, (a.v[i] - b.v[i]).norm() / vmax);
    worst = std::max(worst, std::abs(a.rho[i] - b.rho[i]) / a.rho[i]);
  }
  return worst;
}

bool allFinite(const System& s) {
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    if (!s.particles.x[i].allFinite() || !s.particles.v[i].allFinite() ||
        !std::isfinite(s.particles.rho[i])) {
      return false;
    }
  }
  return true;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A patch converging on its centre, v = -k (x - xc), with a soft Tait fluid (B = 1 Pa, so
// pressure hardly resists): the density grows until it leaves [0.5, 2] rho0.
void convergingPatch(TestSession& t) {
  System& s = t.session().system();
  const double dx = 0.001, L = 10 * dx;
  patchScene(s, 10, dx);
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    s.particles.v[i] = -1000.0 * (s.particles.x[i] - Vec3(L / 2, L / 2, 0));
  }
  REQUIRE_FALSE(
      t.run("pair_style sph wendland 0.0013\nfix eos all sph/pressure Tait 1 1000 7\n"
            "fix rho all sph/density/continuity\nfix nve all nve/sph\ntimestep 1e-5\n"
            "thermo 0\n"));
}
}  // namespace

TEST_CASE("a Tait density leaving [0.5, 2] rho0 stops the run in the last good state", "[fixes]") {
  TestSession t;
  convergingPatch(t);
  System& s = t.session().system();
  const size_t n = s.particles.owned();
  const auto error = t.run("run 100\nprint AFTER_THE_RUN\n");
  REQUIRE(error);
  const std::string first = error->substr(0, error->find('\n'));
  INFO(*error);
  const auto m = sphtest::matchPattern(
      first,
      R"(ERROR: step (\d+): particle (\d+) has density ([0-9.e+]+) kg/m\^3, outside \[500, 2000\] )"
      R"(\(fix eos sph/pressure Tait B = [^)]*, rho0 = 1000 kg/m\^3, gamma = 7, P0 = 0 Pa\); )"
      R"(reduce the time step or raise the sound speed )"
      R"(\(in.test:1\))");
  REQUIRE(m);
  const std::int64_t failed = std::stoll((*m)[1]);
  const std::int64_t particle = std::stoll((*m)[2]);
  CHECK(std::stod((*m)[3]) > 2000.0);
  CHECK(failed > 5);  // the patch ran for a while first
  CHECK(particle >= 1);
  CHECK(particle <= static_cast<std::int64_t>(n));
  // The script stopped at the run line.
  CHECK(t.output().find("AFTER_THE_RUN") == std::string::npos);
  // The state is that of step failed - 1: the same as a run of failed - 1 steps.
  CHECK(s.step == failed - 1);
  CHECK(s.time == Approx((failed - 1) * 1e-5).epsilon(1e-12));
  CHECK(s.dt == 1e-5);
  CHECK(s.particles.owned() == n);
  CHECK(allFinite(s));
  TestSession reference;
  convergingPatch(reference);
  REQUIRE_FALSE(reference.run(fmt::format("run {}\n", failed - 1)));
  CHECK(reference.session().system().time == s.time);
  CHECK(identical(sorted(s), sorted(reference.session().system())));
  for (double rho : sorted(s).rho) CHECK(rho <= 2000.0);
  // Going on from there fails the same way at the same step.
  const auto again = t.run("run 1\n");
  REQUIRE(again);
  CHECK(again->substr(0, again->find(" (in.test")) == first.substr(0, first.find(" (in.test")));
  CHECK(s.step == failed - 1);
}

// Positions are checked right after they change, before the neighbour-list rebuild bins them.
TEST_CASE("a non-finite position stops the run and names the step, particle and quantity",
          "[fixes]") {
  TestSession t;
  System& s = t.session().system();
  test::makeBox(s, 2, Vec3::Zero(), Vec3(0.03, 0.03, 1), BoundaryKind::Fixed);
  s.particles.addOwned(7, 1, Vec3(0.01, 0.015, 0), 1e-3, 1000.0);
  // After three good steps a force of 1e308 N on 1 g gives an infinite acceleration.
  const auto error = t.run(
      "pair_style sph wendland 0.001\nfix nve all nve/sph\ntimestep 1e-4\nthermo 0\n"
      "run 6 every 3 \"fix push all addforce 1e308 0 0\"\nprint AFTER_THE_RUN\n");
  REQUIRE(error);
  CHECK(error->substr(0, error->find('\n')) ==
        "ERROR: step 4: particle 7 has a non-finite position (inf, 0.015, 0); the run is "
        "unstable: reduce the time step (in.test:5)");
  CHECK(t.output().find("AFTER_THE_RUN") == std::string::npos);
  CHECK(s.step == 3);
  CHECK(s.time == Approx(3e-4).epsilon(1e-12));
  REQUIRE(s.particles.owned() == 1);
  CHECK(s.particles.x[0] == Vec3(0.01, 0.015, 0));
  CHECK(s.particles.v[0] == Vec3::Zero());
}

TEST_CASE("a particle leaving a fixed boundary is an error, or is dropped and counted", "[fixes]") {
  // An isolated particle flying out of the box at 10 m/s, 1 mm per step.
  struct Flight {
    Vec3 x, v;
    std::int64_t step;
    std::string face;
  };
  for (const auto& [x, v, step, face] : std::vector<Flight>{
           {Vec3(0.0455, 0.025, 0), Vec3(10, 0, 0), 5, "xhi"},
           {Vec3(0.025, 0.0025, 0), Vec3(0, -10, 0), 3, "ylo"},
       }) {
    INFO(face);
    const auto scene = [&](TestSession& t) {
      System& s = t.session().system();
      test::makeBox(s, 2, Vec3::Zero(), Vec3(0.05, 0.05, 1), BoundaryKind::Fixed);
      test::fillLattice(s, Vec3(0.0225, 0.0225, 0), Vec3(0.0275, 0.0275, 0), 0.001, 1000.0);
      const size_t i = s.particles.addOwned(100, 1, x, 1e-3, 1000.0);
      s.particles.v[i] = v;
      REQUIRE_FALSE(
          t.run("pair_style sph wendland 0.0013\nfix eos all sph/pressure Tait 1e4 1000 "
                "7\nfix nve all nve/sph\ntimestep 1e-4\nthermo 0\n"));
      return s.particles.owned();
    };
    SECTION("error " + face) {
      TestSession t;
      const size_t n = scene(t);
      const auto error = t.run("run 20\n");
      REQUIRE(error);
      const std::string first = error->substr(0, error->find('\n'));
      INFO(first);
      const std::string prefix = fmt::format(
          "ERROR: step {}: particle 100 left the box through the fixed {} boundary ({} "
          "= ",
          step, face, face[0]);
      CHECK(first.substr(0, prefix.size()) == prefix);
      CHECK(first.find(" m, box 0 .. 0.05 m); use thermo_modify lost ignore to drop such "
                       "particles (in.test:1)") != std::string::npos);
      const System& s = t.session().system();
      CHECK(s.step == step - 1);
      REQUIRE(s.particles.owned() == n);
      CHECK(s.lostParticles == 0);
      const State state = sorted(s);
      REQUIRE(state.id.back() == 100);
      const int d = face[0] - 'x';
      CHECK(state.x.back()[d] > 0.0);
      CHECK(state.x.back()[d] < 0.05);
    }
    SECTION("ignored " + face) {
      TestSession t;
      const size_t n = scene(t);
      REQUIRE_FALSE(t.run("thermo_modify lost ignore\nrun 20\n"));
      const System& s = t.session().system();
      CHECK(s.step == 20);
      CHECK(s.particles.owned() == n - 1);
      CHECK(s.lostParticles == 1);
      CHECK(sorted(s).id.back() == 25);  // the patch is 1..25; 100 is gone
      CHECK(t.output().find("Lost particles so far: 1") != std::string::npos);
      CHECK(allFinite(s));
    }
  }
}

namespace {
// A patch at rest with a Tait fluid of sound speed 10 m/s, h = 1.3 mm: the acoustic condition
// is h/c0 = 1.3e-4 s (no pressure, so no force), and the integrator's limit at rest 0.4 of it.
constexpr double kH = 0.0013;
double restingPatch(TestSession& t, double dtOverLimit, const std::string& extra = "") {
  System& s = t.session().system();
  patchScene(s, 10, 0.001);
  const double B = 100.0 * 1000.0 / 7.0, c0 = std::sqrt(B * 7.0 / 1000.0), limit = kH / c0;
  REQUIRE_FALSE(t.run(fmt::format(
      "pair_style sph wendland {}\nfix eos all sph/pressure Tait {} 1000 7\n"
      "fix rho all sph/density/continuity\nfix nve all nve/sph\ntimestep {}\nthermo 0\n{}",
      kH, B, dtOverLimit * limit, extra)));
  return limit;
}
}  // namespace

TEST_CASE("fix check/timestep/sph warns above FRACTION of the limit, stops above it", "[fixes]") {
  SECTION("below FRACTION: quiet") {
    TestSession t;
    restingPatch(t, 0.16, "fix guard all check/timestep/sph 1 0.5\n");  // 40 % of 0.4 h/c0
    REQUIRE_FALSE(t.run("run 10\n"));
    CHECK(t.errors().find("WARNING:") == std::string::npos);
  }
  SECTION("above FRACTION: one warning") {
    TestSession t;
    const double limit = restingPatch(t, 0.24, "fix guard all check/timestep/sph 1 0.5\n");
    REQUIRE_FALSE(t.run("run 10\n"));
    CHECK(t.session().system().step == 10);
    const std::string errors = t.errors();
    INFO(errors);
    CHECK(count(errors, "WARNING:") == 1);
    CHECK(errors.find(fmt::format("is 60% of the stability limit {:.6g} s set by the integrator's "
                                  "limit 0.4 h/c0 at rest (c0 = 10 m/s)",
                                  0.4 * limit)) != std::string::npos);
    CHECK(errors.find("(fix guard warns above 50%)") != std::string::npos);
  }
  SECTION("above the limit at the start: an error, nothing run") {
    TestSession t;
    const double limit = restingPatch(t, 0.48, "fix guard all check/timestep/sph 1 0.5\n");
    const auto error = t.run("run 10\n");
    REQUIRE(error);
    const std::string first = error->substr(0, error->find('\n'));
    INFO(first);
    CHECK(first.find(fmt::format("ERROR: step 0: time step {:.6g} s is above the stability limit "
                                 "{:.6g} s set by the integrator's limit 0.4 h/c0 at rest (c0 = "
                                 "10 m/s) (fix guard check/timestep/sph) (in.test:1)",
                                 0.48 * limit, 0.4 * limit)) == 0);
    CHECK(t.session().system().step == 0);
  }
  SECTION("crossing the limit during the run: an error at that step, the state before it") {
    // The patch accelerates as a whole (no compression), so c + |v| grows past h/dt.
    TestSession t;
    restingPatch(t, 0.38,
                 "fix guard all check/timestep/sph 1 0.5\nfix g all gravity 2e4 vector 1 0 0\n");
    const auto error = t.run("run 100\n");
    REQUIRE(error);
    const std::string first = error->substr(0, error->find('\n'));
    INFO(first);
    const auto m = sphtest::searchPattern(first, "^ERROR: step (\\d+): time step ");
    REQUIRE(m);
    const std::int64_t failed = std::stoll((*m)[1]);
    CHECK(failed > 2);
    CHECK(first.find("is above the stability limit") != std::string::npos);
    CHECK(first.find("set by the acoustic condition at particle") != std::string::npos);
    const System& s = t.session().system();
    CHECK(s.step == failed - 1);
    // At that state dt is still within the limit h / (c0 + |v|).
    CHECK(s.dt * (10.0 + s.particles.v[0].norm()) <= kH);
    CHECK(count(t.errors(), "WARNING:") == 1);  // 95 % of 0.4 h/c0 at the start
  }
}

TEST_CASE("fix dt/sph sets dt = CFL h / max(c + |v|), capped at DTMAX", "[fixes]") {
  struct Case {
    std::string pair;  // after H
    Vec3 v;            // uniform velocity (no compression)
    std::string fix;
    double expected;  // from c0 = sqrt(B gamma / rho0) = 10 m/s
  };
  const double B = 100.0 * 1000.0 / 7.0, c0 = std::sqrt(B * 7.0 / 1000.0);
  for (const auto& [pair, v, fix, expected] : std::vector<Case>{
           {"", Vec3::Zero(), "dt/sph 0.25", 0.25 * kH / c0},
           {"", Vec3(3, 4, 0), "dt/sph 0.25", 0.25 * kH / (c0 + 5.0)},
           {"", Vec3::Zero(), "dt/sph 0.25 max 1e-6", 1e-6},
           {"", Vec3::Zero(), "dt/sph 0.25 max 1", 0.25 * kH / c0},
           // artVisc's CAB counts where it is above the EOS sound speed, not where it is below.
           {" artVisc 0.1 0 20 1e-8", Vec3(3, 4, 0), "dt/sph 0.3", 0.3 * kH / 25.0},
           {" artVisc 0.1 0 5 1e-8", Vec3::Zero(), "dt/sph 0.3", 0.3 * kH / c0},
       }) {
    INFO(pair << " " << fix);
    TestSession t;
    System& s = t.session().system();
    patchScene(s, 10, 0.001);
    for (size_t i = 0; i < s.particles.owned(); ++i) s.particles.v[i] = v;
    REQUIRE_FALSE(t.run(
        fmt::format("pair_style sph wendland {}{}\nfix eos all sph/pressure Tait {} 1000 7\n"
                    "fix rho all sph/density/continuity\nfix nve all nve/sph\nfix adapt all {}\n"
                    "timestep 1\nthermo 0\nrun 4\n",
                    kH, pair, B, fix)));
    CHECK(s.dt == Approx(expected).epsilon(1e-12));
    CHECK(s.time == Approx(4 * expected).epsilon(1e-12));  // every step used it
  }
}

TEST_CASE("run N every M runs the commands after each chunk; run N upto", "[fixes]") {
  TestSession t;
  System& s = t.session().system();
  patchScene(s, 6, 0.001);
  REQUIRE_FALSE(
      t.run("pair_style sph wendland 0.0013\nfix eos all sph/pressure Tait 1e4 1000 7\n"
            "fix nve all nve/sph\ntimestep 1e-5\nthermo 0\n"
            "run 10 every 3 \"print A_$(step)\" NULL \"print B_$(step)\"\n"));
  CHECK(s.step == 10);
  CHECK(s.time == Approx(1e-4).epsilon(1e-12));
  const std::string out = t.output();
  INFO(out);
  CHECK(count(out, "A_") == 4);
  CHECK(count(out, "B_") == 4);
  std::vector<size_t> at;
  for (const char* mark :
       {"A_3\n", "B_3\n", "A_6\n", "B_6\n", "A_9\n", "B_9\n", "A_10\n", "B_10\n"}) {
    at.push_back(out.find(mark));
    CHECK(at.back() != std::string::npos);
  }
  CHECK(std::is_sorted(at.begin(), at.end()));
  // One summary line for the whole run, not one per chunk.
  CHECK(count(out, "Loop time of") == 1);
  CHECK(out.find("for 10 steps with 36 particles") != std::string::npos);
  REQUIRE_FALSE(t.run("run 25 upto\n"));
  CHECK(s.step == 25);
  CHECK(s.time == Approx(2.5e-4).epsilon(1e-12));
  REQUIRE_FALSE(t.run("run 30 upto every 2 \"print C_$(step)\"\n"));
  CHECK(s.step == 30);
  CHECK(count(t.output(), "C_") == 3);
  REQUIRE_FALSE(t.run("run 0\n"));
  CHECK(s.step == 30);
}

namespace {
// A stirred patch with every pair term and density fix on, run for 40 steps.
State stirredPatch(int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  REQUIRE(omp_get_max_threads() == threads);
  TestSession t;
  System& s = t.session().system();
  patchScene(s, 40, 0.001);  // 1600 particles: enough for two threads (ThreadBudget)
  test::randomVelocities(s, 0.5, 11);
  const auto error = t.run(
      "pair_style sph wendland 0.0013 artVisc 0.1 0.2 20 1.69e-8 tensCorr 0.2 0.001 "
      "laminarVisc 1e-4\nfix eos all sph/pressure Tait 5.7e4 1000 7 -100\n"
      "fix rho all sph/density/continuity\nfix d all sph/density/diffusion 0.1\n"
      "fix nve all nve/sph\nfix g all gravity 9.81 vector 0 -1 0\ntimestep 1e-5\nthermo 0\n"
      "run 40\n");
  omp_set_num_threads(saved);
  REQUIRE_FALSE(error);
  REQUIRE(s.step == 40);
  CHECK(t.output().find(fmt::format(" {} OpenMP threads", threads)) != std::string::npos);
  CHECK(t.output().find("(at most") == std::string::npos);
  return sorted(s);
}
}  // namespace

TEST_CASE("runs are deterministic, and agree across thread counts", "[fixes]") {
  const State one = stirredPatch(1);
  const State again = stirredPatch(1);
  CHECK(identical(one, again));
  const State two = stirredPatch(2);
  const double difference = largestRelativeDifference(one, two, 0.03);
  INFO("1 vs 2 threads: largest relative difference "
       << difference << (identical(one, two) ? " (identical)" : ""));
  CHECK(difference <= 1e-12);
  CHECK(identical(two, stirredPatch(2)));
}

namespace {
struct SeedResult {
  double worstDensity = 0.0;  // max |rho/rho0 - 1|, all particles
  double drop = 0.0;          // how far the fluid's centre of mass went down (m)
  double meanP = 0.0;         // mean fluid pressure (Pa)
  double vmax = 0.0;          // largest fluid speed (m/s)
  double minFluidY = 1.0;     // lowest fluid particle (m)
  size_t fluid = 0, walls = 0;
};

double fluidHeightSum(const System& s) {
  double sum = 0.0;
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    if (s.particles.type[i] == 1) sum += s.particles.x[i].y();
  }
  return sum;
}

// A 2D water column 20 x 10 dx (H = 10 dx) on three layers of stationary wall particles,
// made with the scene commands, at rest with rho = rho0 and then under gravity for 200
// steps of 0.1 h/c: half the period 4H/c of the column's acoustic oscillation, when it is
// most compressed.
SeedResult seedScene(const std::string& pairStyle, double c) {
  TestSession t;
  const double h = 0.001, B = c * c * 1000.0 / 7.0, dt = 0.1 * h / c;
  const std::string scene = fmt::format(
      "dimension 2\nboundary f f p\natom_style sph\nlattice sq 0.001\n"
      "region box block -5.5 25.5 -5.5 20.5 -0.5 0.5\ncreate_box 2 box\n"
      "region water block -0.5 19.5 -0.5 9.5 -0.5 0.5\n"
      "region bottom block -3.5 22.5 -3.5 -0.5 -0.5 0.5\n"
      "region left block -3.5 -0.5 -0.5 14.5 -0.5 0.5\n"
      "region right block 19.5 22.5 -0.5 14.5 -0.5 0.5\n"
      "region walls union 3 bottom left right\n"
      "create_atoms 1 region water\ncreate_atoms 2 region walls\n"
      "group water type 1\ngroup walls type 2\n"
      "mass * 1e-3\nset group all density 1000\n"
      "{}\npair_coeff * *\n"
      "fix eos all sph/pressure Tait {} 1000 7\nfix rho all sph/density/continuity\n"
      "fix move water nve/sph\nfix fixed walls nve/sph/stationary\n"
      "fix g water gravity 9.81 vector 0 -1 0\nfix guard all check/timestep/sph 10 0.5\n"
      "timestep {}\nthermo 50\n",
      pairStyle, B, dt);
  INFO(scene);
  REQUIRE_FALSE(t.run(scene));
  const System& s = t.session().system();
  const double before = fluidHeightSum(s);
  const auto error = t.run("run 200\n");
  INFO(t.errors());
  REQUIRE_FALSE(error);
  REQUIRE(s.step == 200);
  CHECK(t.errors().find("WARNING:") == std::string::npos);
  REQUIRE(allFinite(s));
  SeedResult r;
  for (size_t i = 0; i < s.particles.owned(); ++i) {
    r.worstDensity = std::max(r.worstDensity, std::abs(s.particles.rho[i] / 1000.0 - 1.0));
    if (s.particles.type[i] == 2) {
      ++r.walls;
      continue;
    }
    ++r.fluid;
    r.vmax = std::max(r.vmax, s.particles.v[i].norm());
    r.minFluidY = std::min(r.minFluidY, s.particles.x[i].y());
    r.meanP += s.particles.p[i];
  }
  r.meanP /= static_cast<double>(r.fluid);
  r.drop = (before - fluidHeightSum(s)) / static_cast<double>(r.fluid);
  return r;
}
}  // namespace

TEST_CASE("both seed pair_style lines run a small 2D water scene stably", "[fixes]") {
  // Measured (1 thread): max |rho/rho0 - 1| = 9.3e-8 (wendland, c = 1484) and 8.9e-7
  // (cubicspline, c = 480); mean fluid pressure 95.8 and 93.8 Pa, about twice the hydrostatic
  // mean rho0 g H/2 = 49 Pa, as at the column's greatest compression.
  const double hydrostaticMean = 1000.0 * 9.81 * 0.01 / 2;
  for (const auto& [pair, c] : std::vector<std::pair<std::string, double>>{
           {"pair_style sph wendland 0.001 artVisc 1e-4 0 1484. 1e-8", 1484.0},
           {"pair_style sph cubicspline 0.001 artVisc 1e-4 0 480 1e-8 tensCorr 0.2", 480.0},
       }) {
    INFO(pair);
    const SeedResult r = seedScene(pair, c);
    INFO("max |rho/rho0 - 1| = " << r.worstDensity << ", fluid vmax = " << r.vmax
                                 << " m/s, lowest fluid y = " << r.minFluidY
                                 << " m, centre of mass drop = " << r.drop
                                 << " m, mean p = " << r.meanP << " Pa");
    CHECK(r.fluid == 200);
    CHECK(r.walls == 26 * 3 + 2 * 3 * 15);
    CHECK(r.worstDensity < 0.02);
    // Gravity acted: the water sank onto the floor and pressed on it, and none went through.
    CHECK(r.drop > 0.0);
    CHECK(r.meanP > 0.5 * hydrostaticMean);
    CHECK(r.meanP < 3.0 * hydrostaticMean);
    CHECK(r.vmax > 0.0);
    CHECK(r.vmax < 0.01);
    CHECK(r.minFluidY > -0.5e-3);
  }
}
