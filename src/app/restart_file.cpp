#include "app/restart_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/session.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/path_policy.h"
#include "core/run_agreement.h"
#include "io/binary_stream.h"
#include "io/restart_format.h"
#include "run/run_state_digest.h"
#include "shell/args.h"

namespace sph {

namespace {
// Each fix's or dump's internal state, encoded.
template <typename Object>
std::vector<RestartObjectState> statesOf(const std::vector<std::unique_ptr<Object>>& objects) {
  std::vector<RestartObjectState> out;
  for (const auto& object : objects) {
    BinaryWriter state;
    object->writeState(state);
    out.push_back({object->id(), object->style(), state.bytes()});
  }
  return out;
}

// The file's bytes (collective on several ranks).
std::string encode(const Session& session) {
  const System& s = session.system();
  // The ranks' own neighbour builds do not carry over to another decomposition: no positions,
  // and whether the forces held are those the next step needs (on every rank).
  NeighborBuildRecord decomposed;
  if (world().parallel()) {
    const bool current = !world().any(
        !(s.lastBuild.stateDigest != 0 && s.lastBuild.stateDigest == runStateDigest(s)));
    decomposed = {VectorField(s.dimension), s.lastBuild.step, s.lastBuild.cutoff,
                  current ? kForcesCurrent : 0};
  }
  std::vector<RestartObjectState> dumps = statesOf(s.dumps);
  for (size_t k = 0; k < dumps.size(); ++k) dumps[k].lastWrittenStep = s.dumps[k]->lastWrittenStep;
  return encodeRestart({s.journal.entries(), s.box, s.ntypes, s.typeMass, s.groups, s.particles,
                        s.step, s.time, s.dt, world().sum(s.lostParticles),
                        world().parallel() ? decomposed : s.lastBuild,
                        static_cast<std::uint64_t>(s.restart.next), statesOf(s.fixes),
                        std::move(dumps), session.variables()});
}

// The journal must hold registered configuration commands and exactly one scene command.
void checkJournal(const RestartImage& image, const Registry& registry) {
  size_t scenes = 0;
  for (const auto& entry : image.journal) {
    const Entry* command = entry.empty() ? nullptr : registry.find(EntryKind::Command, entry[0]);
    if (!command) {
      throw BinaryFormatError(fmt::format("its commands include '{}', which is not an sph command",
                                          entry.empty() ? "" : entry[0]));
    }
    const RestartRole role = *command->restart;
    if (role != RestartRole::Replayed && role != RestartRole::Scene) {
      throw BinaryFormatError(fmt::format("its commands include '{}'", entry[0]));
    }
    scenes += role == RestartRole::Scene;
  }
  if (scenes != 1) {
    throw BinaryFormatError(fmt::format("its commands create the box {} times", scenes));
  }
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// Restores the fixes' or dumps' states into the objects the replay made, which must be the
// same ones in the same order.
template <typename Object>
void restoreStates(const std::vector<RestartObjectState>& states,
                   const std::vector<std::unique_ptr<Object>>& objects, const char* kind) {
  if (states.size() != objects.size()) {
    throw BinaryFormatError(fmt::format("it holds the state of {} {}s, its commands made {}",
                                        states.size(), kind, objects.size()));
  }
  for (size_t k = 0; k < states.size(); ++k) {
    const RestartObjectState& s = states[k];
    if (s.id != objects[k]->id() || s.style != objects[k]->style()) {
      throw BinaryFormatError(fmt::format("{} {} ({}) holds the state of {} {} ({})", kind,
                                          objects[k]->id(), objects[k]->style(), kind, s.id,
                                          s.style));
    }
    BinaryReader r(s.state);
    objects[k]->readState(r);
    if (!r.atEnd())
      throw BinaryFormatError(fmt::format("the state of {} {} is too long", kind, s.id));
  }
}

// Where a run read from the file may continue from the forces it holds: a file written on one
// rank that the replay restored exactly, or one written on several that says so. On one rank
// the first keeps its neighbour positions too; otherwise each rank drops the particles of the
// others and keeps the forces only.
void distribute(System& s) {
  NeighborBuildRecord& record = s.lastBuild;
  const bool current = record.positions.empty()
                           ? record.stateDigest == kForcesCurrent
                           : record.stateDigest != 0 && record.stateDigest == runStateDigest(s);
  if (!world().parallel() && !record.positions.empty()) return;
  s.keepOwnedParticles();
  record.positions = VectorField(s.dimension);
  record.stateDigest = current ? runStateDigest(s) : 0;
}

// Replays the journal into the (empty) system and restores the rest of the image.
void apply(Session& session, RestartImage& image) {
  System& s = session.system();
  for (const auto& entry : image.journal) {
    if (*session.registry().find(EntryKind::Command, entry[0])->restart == RestartRole::Scene) {
      if (image.scene.particles.dimension() != s.dimension ||
          (!image.lastBuild.positions.empty() &&
           image.lastBuild.positions.dimension() != s.dimension)) {
        throw BinaryFormatError(fmt::format("its particles are {}D in a {}D scene",
                                            image.scene.particles.dimension(), s.dimension));
      }
      s.box = image.scene.box;
      s.decompose();
      s.ntypes = image.scene.ntypes;
      s.typeMass = image.scene.typeMass;
      s.groups = image.scene.groups;
      s.particles = std::move(image.scene.particles);
      continue;
    }
    try {
      session.registry().find(EntryKind::Command, entry[0])->run(session, Args(entry));
    } catch (const std::exception& e) {
      throw InputError(fmt::format("its command '{}' failed again: {}", joined(entry), e.what()));
    }
  }
  s.step = image.step, s.time = image.time, s.dt = image.dt;
  s.lostParticles = world().root() ? image.lostParticles : 0;  // summed over the ranks
  s.lastBuild = std::move(image.lastBuild);
  if (image.restartNext >= std::max<size_t>(s.restart.files.size(), 1)) {
    throw BinaryFormatError("the next restart file is not one of the restart command's");
  }
  s.restart.next = static_cast<size_t>(image.restartNext);
  restoreStates(image.fixes, s.fixes, "fix");
  restoreStates(image.dumps, s.dumps, "dump");
  for (size_t k = 0; k < s.dumps.size(); ++k) {
    s.dumps[k]->lastWrittenStep = image.dumps[k].lastWrittenStep;
  }
  s.journal.assign(std::move(image.journal));
  distribute(s);
}

std::string readWholeFile(const std::string& path) {
  if (const auto why = pathRefusal(path)) {
    throw InputError(fmt::format("read_restart: cannot read '{}': {}", path, *why), 1);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("read_restart: cannot open '{}': {}", path, std::strerror(errno)),
                     1);
  }
  // Every rank holds the file whole while its particles are decoded into the stores, which
  // together take about the file's size.
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  const double fileBytes = error ? 0.0 : static_cast<double>(size);
  if (const auto why =
          memoryRefusal(fileBytes * (1.0 + world().size()),
                        fmt::format("reading '{}' ({}) needs", path, bytesText(fileBytes)))) {
    throw InputError("read_restart: " + *why, 1);
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) {
    throw InputError(fmt::format("read_restart: cannot read '{}': {}", path, std::strerror(errno)),
                     1);
  }
  return bytes.str();
}

}  // namespace

void writeRestartFile(const Session& session, const std::string& path) {
  const std::string file = encode(session);
  agreeOnFailure(world(), [&] {
    if (world().root()) writeOutputFile(path, file);
  });
}

RestartSummary readRestartFile(Session& session, const std::string& path) {
  if (session.system().box.defined) {
    throw InputError(
        "read_restart: expected no box yet (read_restart starts the scene), got one; use clear "
        "first",
        0);
  }
  const std::string file = readWholeFile(path);
  std::string_view payload;
  try {
    payload = restartPayload(file);
  } catch (const RestartFileError& e) {
    throw InputError(fmt::format("read_restart: '{}' {}", path, e.what()), 1);
  }
  RestartImage image;
  try {
    image = decodeRestart(payload);
    checkJournal(image, session.registry());
  } catch (const BinaryFormatError& e) {
    throw InputError(fmt::format("read_restart: '{}' is corrupt: {}", path, e.what()), 1);
  }
  if (static_cast<double>(image.scene.particles.owned()) > session.limits.maxParticles) {
    throw InputError(fmt::format("read_restart: '{}' holds {} particles, more than this session's "
                                 "limit of {:.0f}",
                                 path, image.scene.particles.owned(), session.limits.maxParticles),
                     1);
  }
  RestartSummary summary;
  summary.writtenBy = image.writtenBy;
  summary.particles = image.scene.particles.owned();
  summary.step = image.step, summary.time = image.time;
  summary.fixes = image.fixes.size(), summary.dumps = image.dumps.size();

  // Replay into a fresh system; on failure the one before comes back untouched.
  System before = std::move(session.system());
  session.system() = System();
  session.setRestoring(true);
  session.log().setMuted(true);
  try {
    apply(session, image);
  } catch (const std::exception& e) {
    session.system() = std::move(before);
    session.setRestoring(false);
    session.log().setMuted(false);
    throw InputError(fmt::format("read_restart: '{}' cannot be restored: {}", path, e.what()), 1);
  }
  session.setRestoring(false);
  session.log().setMuted(false);
  for (auto& [name, variable] : image.variables) {
    if (session.variables().find(name)) {
      summary.variablesKept.push_back(name);
    } else {
      session.variables().define(name, std::move(variable));
      ++summary.variablesRestored;
    }
  }
  return summary;
}

}  // namespace sph
