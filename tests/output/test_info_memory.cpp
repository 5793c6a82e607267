// info memory: the bytes a particle of the store's fields and of what the last run kept.
#include <catch2/catch.hpp>
#include <regex>
#include <string>

#include "../commands/test_session.h"
#include "particles/particles.h"

using sph::test::TestSession;

namespace {
// A 2D patch of 16 x 16 particles of one mass, without the energy equation.
const std::string kScene =
    "dimension 2\nunits si\natom_style sph\nboundary f f p\n"
    "lattice sq 0.001 origin 0.5 0.5 0\nregion box block -10 30 -10 30 -0.5 0.5\n"
    "create_box 1 box\nregion fluid block 0 16 0 16 INF INF\ncreate_atoms 1 region fluid\n"
    "pair_style sph wendland 0.0013 artVisc 0.1 0 20 1.69e-8\npair_coeff * *\n"
    "fix eos all sph/pressure Tait 5.7e4 1000 7\nfix rho all sph/density/continuity\n"
    "fix nve all nve/sph\nset group all mass auto 1000\ntimestep 1e-5\nthermo 0\n";
}  // namespace

TEST_CASE("info memory gives each field's bytes a particle and what the last run kept",
          "[output][info]") {
  TestSession t;
  REQUIRE_FALSE(t.run(kScene + "info memory\n"));
  const std::string before = t.output();
  // 2D: two components of each vector field, 8 bytes for a double.
  CHECK(before.find("memory: 256 owned particles;") != std::string::npos);
  CHECK(before.find("x 16, v 16, mass 8, rho 8") != std::string::npos);
  CHECK(before.find("the last run") == std::string::npos);  // none yet
  REQUIRE_FALSE(t.run("run 5\ninfo memory\n"));
  const std::string after = t.output();
  // The rollback copy holds x, v, rho and P of each particle, 48 bytes in 2D (no energy).
  CHECK(after.find("the last run (256 particles) kept") != std::string::npos);
  CHECK(after.find("rollback copy 48,") != std::string::npos);
  CHECK(std::regex_search(after, std::regex("neighbour structures [1-9][0-9]*, pair arrays "
                                            "[1-9][0-9]*\n")));
  CHECK(after.find("positions at the last neighbour build 16\n") != std::string::npos);
  CHECK(after.find("peak resident set of the process") != std::string::npos);
  CHECK(std::regex_search(after,
                          std::regex("  in 2 MiB pages now: [0-9]+ [kMG]B \\(transparent "
                                     "huge pages: (always|madvise|never|unknown); large "
                                     "arrays (asked for them|not marked in this build)\\)\n")));
}

TEST_CASE("the memory report names every field of the particle store", "[output][info]") {
  // The report's list of fields and forEachField (which reorders, copies and writes them) hold
  // the same bytes.
  for (int dimension : {2, 3}) {
    sph::Particles P;
    P.setDimension(dimension);
    P.reserve(100);
    for (int i = 0; i < 37; ++i) P.addOwned(i + 1, 1, sph::Vec3(i, 0.0, 0.0), 1.0, 1000.0);
    size_t listed = 0, all = 0, fields = 0;
    P.forEachFieldBytes([&](const char*, size_t bytes) { listed += bytes, ++fields; });
    P.forEachField([&](const auto& field) { all += field.capacity() * sizeof(field[0]); });
    INFO(dimension << "D");
    CHECK(listed == all);
    CHECK(listed > 0);
    CHECK(fields == 18);
  }
}
