#pragma once
// Shared by the output tests: particles put straight into a session's System, and a fresh
// temporary folder removed afterwards.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "state/system.h"

namespace sph::test {

struct ParticleSpec {
  std::int64_t id = 1;
  int type = 1;
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), f = Vec3::Zero();
  double mass = 1.0, rho = 1000.0, p = 0.0, e = 0.0, drho = 0.0, c = 0.0;
};

// Appends an owned particle with every field set.
inline size_t addParticle(System& s, const ParticleSpec& q) {
  const size_t i = s.particles.addOwned(q.id, q.type, q.x, q.mass, q.rho);
  Particles& P = s.particles;
  P.v[i] = q.v, P.f[i] = q.f, P.p[i] = q.p, P.e[i] = q.e, P.drho[i] = q.drho;
  P.soundSpeed[i] = q.c;
  return i;
}

// A box from lo to hi with the given boundary kinds.
inline void setBox(System& s, const Vec3& lo, const Vec3& hi,
                   BoundaryKind bx = BoundaryKind::Periodic,
                   BoundaryKind by = BoundaryKind::Periodic,
                   BoundaryKind bz = BoundaryKind::Periodic) {
  s.box.defined = true;
  s.box.lo = lo, s.box.hi = hi;
  s.box.boundary = {bx, by, bz};
}

// A folder under the system's temporary directory, removed when this goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("sph_output_test_" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace sph::test
