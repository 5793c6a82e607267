// The one list of per-particle output fields: every accessor reads and writes its own member.
#include <catch2/catch.hpp>
#include <functional>
#include <map>
#include <set>

#include "app/registry.h"
#include "output/particle_fields.h"
#include "output_fixture.h"

using namespace sph;

TEST_CASE("every particle field reads and writes the member it names", "[output]") {
  using Member = std::function<double&(Particles&, int)>;
  const std::map<std::string, std::pair<int, Member>> members = {
      {"mass", {1, [](Particles& P, int) -> double& { return P.mass[1]; }}},
      {"x", {1, [](Particles& P, int) -> double& { return P.x[1][0]; }}},
      {"y", {1, [](Particles& P, int) -> double& { return P.x[1][1]; }}},
      {"z", {1, [](Particles& P, int) -> double& { return P.x[1][2]; }}},
      {"position", {3, [](Particles& P, int c) -> double& { return P.x[1][c]; }}},
      {"vx", {1, [](Particles& P, int) -> double& { return P.v[1][0]; }}},
      {"vy", {1, [](Particles& P, int) -> double& { return P.v[1][1]; }}},
      {"vz", {1, [](Particles& P, int) -> double& { return P.v[1][2]; }}},
      {"velocity", {3, [](Particles& P, int c) -> double& { return P.v[1][c]; }}},
      {"fx", {1, [](Particles& P, int) -> double& { return P.f[1][0]; }}},
      {"fy", {1, [](Particles& P, int) -> double& { return P.f[1][1]; }}},
      {"fz", {1, [](Particles& P, int) -> double& { return P.f[1][2]; }}},
      {"force", {3, [](Particles& P, int c) -> double& { return P.f[1][c]; }}},
      {"rho", {1, [](Particles& P, int) -> double& { return P.rho[1]; }}},
      {"density", {1, [](Particles& P, int) -> double& { return P.rho[1]; }}},
      {"p", {1, [](Particles& P, int) -> double& { return P.p[1]; }}},
      {"e", {1, [](Particles& P, int) -> double& { return P.e[1]; }}},
      {"cv", {1, [](Particles& P, int) -> double& { return P.cv[1]; }}},
      {"drho", {1, [](Particles& P, int) -> double& { return P.drho[1]; }}},
      {"soundSpeed", {1, [](Particles& P, int) -> double& { return P.soundSpeed[1]; }}},
      {"c", {1, [](Particles& P, int) -> double& { return P.soundSpeed[1]; }}},
      {"q", {1, [](Particles& P, int) -> double& { return P.p[1]; }}},
  };
  const std::map<std::string, int> images = {{"ix", 0}, {"iy", 1}, {"iz", 2}};
  std::set<std::string> listed;
  for (const ParticleFieldInfo& f : particleFields()) {
    const std::string name(f.name);
    INFO(name);
    listed.insert(name);
    REQUIRE(findParticleField(name) == &f);
    System s;
    test::addParticle(s, {1, 1});
    test::addParticle(s, {2, 1});
    Particles& P = s.particles;
    if (name == "id" || name == "type") {
      CHECK(f.integer);
      f.set(P, 1, 0, 42);
      CHECK((name == "id" ? static_cast<double>(P.id[1]) : P.type[1]) == 42);
      CHECK(f.get(P, 1, 0) == 42);
      CHECK((name == "id" ? P.id[0] : P.type[0]) == 1);  // the other particle is untouched
      continue;
    }
    if (images.count(name)) {
      const size_t axis = static_cast<size_t>(images.at(name));
      CHECK(f.integer);
      f.set(P, 1, 0, -7);
      CHECK(P.image[axis][1] == -7);
      CHECK(f.get(P, 1, 0) == -7);
      CHECK(P.image[axis][0] == 0);
      continue;
    }
    REQUIRE(members.count(name) == 1);
    const auto& [components, member] = members.at(name);
    CHECK_FALSE(f.integer);
    REQUIRE(f.components == components);
    for (int c = 0; c < components; ++c) {
      member(P, c) = 10.5 + c;
      CHECK(f.get(P, 1, c) == 10.5 + c);
      f.set(P, 1, c, -3.25 - c);
      CHECK(member(P, c) == -3.25 - c);
    }
  }
  CHECK(listed.size() == members.size() + 2 + images.size());
  CHECK(findParticleField("velocity2") == nullptr);
  // The canonical fields cover the stored state once each.
  std::set<std::string> canonical;
  for (const auto& f : particleFields()) {
    if (f.canonical) canonical.insert(std::string(f.name));
  }
  CHECK(canonical == std::set<std::string>{"id", "type", "mass", "position", "velocity", "force",
                                           "rho", "p", "e", "cv", "drho", "soundSpeed"});
  CHECK(scalarParticleFieldNames() ==
        "id type mass x y z vx vy vz fx fy fz rho p e cv drho soundSpeed c density q ix iy iz");
}

TEST_CASE("outputValues interleaves components of the owned particles only", "[output]") {
  System s;
  test::addParticle(s, {1, 1, Vec3(1, 2, 3), Vec3(4, 5, 6)});
  test::addParticle(s, {2, 1, Vec3(7, 8, 9), Vec3(10, 11, 12)});
  s.particles.addGhost(0, Vec3(100, 0, 0));
  CHECK(outputValues(s, particleOutputField(*findParticleField("position"))) ==
        std::vector<double>{1, 2, 3, 7, 8, 9});
  CHECK(outputValues(s, particleOutputField(*findParticleField("vy"))) ==
        std::vector<double>{5, 11});
  CHECK_THROWS_WITH(outputValues(s, computeOutputField("x")), "c_x: compute 'x' no longer exists");
}

TEST_CASE("help texts list every particle field, from the one list", "[output][registry]") {
  const std::string scalars = particleFieldHelp(false, 4, 60);
  const std::string all = particleFieldHelp(true, 4, 60);
  for (const auto& f : particleFields()) {
    INFO(f.name);
    const bool inScalars = scalars.find(" " + std::string(f.name) + " ") != std::string::npos ||
                           scalars.find(" " + std::string(f.name) + "\n") != std::string::npos;
    CHECK(inScalars == (f.components == 1));
    CHECK(all.find(" " + std::string(f.name)) != std::string::npos);
  }
  size_t start = 0;
  while (start < all.size()) {
    const size_t end = std::min(all.find('\n', start), all.size());
    CHECK(end - start <= 60);
    CHECK(all.compare(start, 4, "    ") == 0);
    CHECK(all[start + 4] != ' ');
    start = end + 1;
  }
  CHECK(
      particleFieldHelp(false, 0, 1000)
          .rfind(
              "id type mass x y z vx vy vz fx fy fz rho p e cv (heat capacity per unit mass, T = "
              "e/cv), drho soundSpeed (sound speed), c (the "
              "same as soundSpeed), density (LIGGGHTS's name for rho), q (LIGGGHTS's name for p), "
              "ix iy iz (image counts: ",
              0) == 0);
  // The three commands that take a field show the generated list.
  for (const auto& [kind, name] :
       {std::pair{EntryKind::DumpStyle, "custom"}, std::pair{EntryKind::DumpStyle, "vtu"},
        std::pair{EntryKind::ComputeStyle, "reduce"}}) {
    INFO(name);
    const Entry* e = commandRegistry().find(kind, name);
    REQUIRE(e);
    CHECK(e->help.find(particleFieldHelp(std::string(name) == "vtu", 10)) != std::string::npos);
  }
}
