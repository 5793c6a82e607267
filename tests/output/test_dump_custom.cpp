// The LAMMPS text dump, character for character.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "output/dump_custom.h"
#include "output_fixture.h"

using namespace sph;
using sph::test::TempDir;

namespace {
void twoParticles(System& s) {
  test::setBox(s, Vec3(0, 0, -0.5), Vec3(1, 2, 0.5), BoundaryKind::Periodic, BoundaryKind::Fixed,
               BoundaryKind::Shrink);
  test::addParticle(
      s, {1, 1, Vec3(0.25, 0.5, 0), Vec3(1.5, -2, 0), Vec3(0.5, 0, 0), 0.001, 1000, 12.5, 0, 0, 0});
  test::addParticle(s, {2, 2, Vec3(0.75, 1.5, 0), Vec3(0, 0.125, 0), Vec3(0, -9.81, 0), 0.002,
                        998.5, -3, 2.5, 0, 0});
  s.step = 100;
}

std::vector<OutputField> fields(const std::vector<std::string>& names) {
  std::vector<OutputField> out;
  for (const auto& n : names) out.push_back(particleOutputField(*findParticleField(n)));
  return out;
}

const char* kSnapshot100 =
    "ITEM: TIMESTEP\n"
    "100\n"
    "ITEM: NUMBER OF ATOMS\n"
    "2\n"
    "ITEM: BOX BOUNDS pp ff ss\n"
    "0.0000000000000000e+00 1.0000000000000000e+00\n"
    "0.0000000000000000e+00 2.0000000000000000e+00\n"
    "-5.0000000000000000e-01 5.0000000000000000e-01\n"
    "ITEM: ATOMS id type x y z vx vy fy rho p e mass\n"
    "1 1 0.25 0.5 0 1.5 -2 0 1000 12.5 0 0.001\n"
    "2 2 0.75 1.5 0 0 0.125 -9.81 998.5 -3 2.5 0.002\n";
}  // namespace

TEST_CASE("dump custom writes the LAMMPS text format exactly", "[output]") {
  System s;
  twoParticles(s);
  const auto f = fields({"id", "type", "x", "y", "z", "vx", "vy", "fy", "rho", "p", "e", "mass"});
  CHECK(dumpCustomSnapshot(s, 1u, f) == kSnapshot100);
}

TEST_CASE("dump custom writes only the group, with every box letter", "[output]") {
  System s;
  twoParticles(s);
  s.box.boundary = {BoundaryKind::Fixed, BoundaryKind::Periodic, BoundaryKind::Periodic};
  s.particles.groupMask[0] = 1u;
  s.particles.groupMask[1] = 3u;
  CHECK(dumpCustomSnapshot(s, 2u, fields({"id", "fx", "fz"})) ==
        "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff pp pp\n"
        "0.0000000000000000e+00 1.0000000000000000e+00\n"
        "0.0000000000000000e+00 2.0000000000000000e+00\n"
        "-5.0000000000000000e-01 5.0000000000000000e-01\n"
        "ITEM: ATOMS id fx fz\n"
        "2 0 0\n");
}

TEST_CASE("dump custom keeps every digit of a real number", "[output]") {
  System s;
  test::addParticle(s, {1, 1, Vec3(0.1 + 0.2, 1.0 / 3.0, 1e-300)});
  const std::string text = dumpCustomSnapshot(s, 1u, fields({"x", "y", "z"}));
  CHECK(text.substr(text.rfind("ITEM: ATOMS")) ==
        "ITEM: ATOMS x y z\n0.30000000000000004 0.3333333333333333 1e-300\n");
}

TEST_CASE("dump custom without * appends every snapshot to one file", "[output]") {
  TempDir dir;
  System s;
  twoParticles(s);
  const auto f = fields({"id", "type", "x", "y", "z", "vx", "vy", "fy", "rho", "p", "e", "mass"});
  // An old file of the same name is emptied by the first snapshot.
  std::filesystem::create_directories(dir.path() / "sub");
  {
    std::ofstream old(dir / "sub/all.txt");
    old << "old contents\n";
  }
  DumpCustom dump("d", "all", 1u, 100, DumpCustomParams{dir / "sub/all.txt", f});
  dump.write(s);
  s.step = 200;
  dump.write(s);
  std::string second = kSnapshot100;
  second.replace(second.find("100\n"), 4, "200\n");
  CHECK(test::readText(dir / "sub/all.txt") == std::string(kSnapshot100) + second);
}

TEST_CASE("dump custom with * writes one file per step, creating folders", "[output]") {
  TempDir dir;
  System s;
  twoParticles(s);
  DumpCustom dump("d", "all", 1u, 100, DumpCustomParams{dir / "a/b/dump.*.txt", fields({"id"})});
  dump.write(s);
  s.step = 300;
  dump.write(s);
  const std::string head = "ITEM: TIMESTEP\n";
  CHECK(test::readText(dir / "a/b/dump.100.txt").rfind(head + "100\n", 0) == 0);
  CHECK(test::readText(dir / "a/b/dump.300.txt").rfind(head + "300\n", 0) == 0);
  CHECK(test::readText(dir / "a/b/dump.300.txt").find("ITEM: TIMESTEP", 1) == std::string::npos);
}

TEST_CASE("dump custom that cannot write names the dump and the file", "[output]") {
  TempDir dir;
  System s;
  twoParticles(s);
  { std::ofstream blocker(dir / "blocker"); }
  DumpCustom dump("text", "all", 1u, 1, DumpCustomParams{dir / "blocker/d.txt", fields({"id"})});
  try {
    dump.write(s);
    FAIL("no error");
  } catch (const RunError& e) {
    CHECK(std::string(e.what()).rfind("dump text: cannot write '" + dir / "blocker/d.txt" + "'",
                                      0) == 0);
  }
}

TEST_CASE("dump custom writes LAMMPS's scaled coordinates xs ys zs", "[output]") {
  System s;
  twoParticles(s);
  std::vector<OutputField> f = fields({"id"});
  for (const char* name : {"xs", "ys", "zs"}) f.push_back(*coordinateField(name));
  CHECK_FALSE(coordinateField("x"));
  const std::string snapshot = dumpCustomSnapshot(s, 1u, f);
  CHECK(snapshot.substr(snapshot.find("ITEM: ATOMS")) ==
        "ITEM: ATOMS id xs ys zs\n"
        "1 0.25 0.25 0.5\n"
        "2 0.75 0.75 0.5\n");
}
