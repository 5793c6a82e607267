#pragma once
// The restart file's format: the bytes of a session's complete state, and back. What goes in
// and what comes out are plain parts (the journal's words, the scene, the run state, each fix's
// and dump's state already encoded, the variables); app/restart_file.cpp gathers them from the
// session and restores them into it.
//
//   "SPHRSTRT"  u32 format version  u64 payload bytes  u64 checksum of the payload  payload
//
// The payload (little-endian, io/binary_stream.h): the sph version that wrote it; the
// configuration journal (the units, boundary, lattice, region, pair_style, pair_coeff, fix,
// compute, dump, thermo, neighbor ... commands that built the scene, as substituted words);
// the scene (box, types and masses, groups, every field of every particle in memory order);
// step, time, time step, lost particles and the last neighbour build; each fix's and dump's
// internal state; the variables.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/variables.h"
#include "domain/box.h"
#include "io/binary_stream.h"
#include "neighbor/neighbor_build_record.h"
#include "particles/groups.h"
#include "particles/particles.h"

namespace sph {

inline constexpr std::uint32_t kRestartFormatVersion = 4;

// The state digest of a file written on several ranks whose forces are those the next step
// needs: the run continues from them, with its neighbours built anew.
inline constexpr std::uint64_t kForcesCurrent = 1;

// One fix's or dump's internal state (Fix::writeState), with its ID and style.
struct RestartObjectState {
  std::string id, style, state;
  std::int64_t lastWrittenStep = -1;  // dumps
};

// What a restart file is written from, by reference (the particles are not copied).
struct RestartContents {
  const std::vector<std::vector<std::string>>& journal;
  const Box& box;
  int ntypes;
  const std::vector<double>& typeMass;
  const Groups& groups;
  const Particles& particles;  // on several ranks each rank's own: written in rank order
  std::int64_t step;
  double time, dt;
  std::int64_t lostParticles;  // over all ranks
  // On several ranks: no positions, and kForcesCurrent or 0 as the digest.
  const NeighborBuildRecord& lastBuild;
  std::uint64_t restartNext;
  std::vector<RestartObjectState> fixes, dumps;
  const Variables& variables;
};

// What read_restart loads where the journal's create_box or read_data stood.
struct RestartScene {
  Box box;
  int ntypes = 0;
  std::vector<double> typeMass;
  Groups groups;
  Particles particles;
};

// A restart file's contents as read.
struct RestartImage {
  std::string writtenBy;
  std::vector<std::vector<std::string>> journal;
  RestartScene scene;
  std::int64_t step = 0;
  double time = 0.0, dt = 0.0;
  std::int64_t lostParticles = 0;
  NeighborBuildRecord lastBuild;
  std::uint64_t restartNext = 0;
  std::vector<RestartObjectState> fixes, dumps;
  std::vector<std::pair<std::string, Variable>> variables;
};

// A file that is not a whole restart file of this format: the reason, to follow its name
// ("is truncated: ...", "is not an sph restart file ...").
class RestartFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole file: header and payload. On several MPI ranks it is collective (the particles
// are gathered to rank 0, whose result is the file).
std::string encodeRestart(const RestartContents& contents);

// The payload of `file`, after its magic, version, size and checksum are checked; throws
// RestartFileError.
std::string_view restartPayload(std::string_view file);

// The payload decoded and checked for consistency (types, groups, steps); throws
// BinaryFormatError naming what is wrong.
RestartImage decodeRestart(std::string_view payload);

}  // namespace sph
