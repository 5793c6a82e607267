#include "app/restart_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "app/session.h"
#include "app/version.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/path_policy.h"
#include "core/run_agreement.h"
#include "io/binary_stream.h"
#include "run/run_state_digest.h"
#include "shell/args.h"

namespace sph {

namespace {
constexpr std::string_view kMagic = "SPHRSTRT";
constexpr size_t kHeaderBytes = 8 + 4 + 8 + 8;
// The state digest of a file written on several ranks whose forces are those the next step
// needs: the run continues from them, with its neighbours built anew (NeighborManager::start).
constexpr std::uint64_t kForcesCurrent = 1;

// ---- particles: every field, owned particles only, in memory order ----

template <typename T>
constexpr size_t encodedBytes() {
  return sizeof(T) <= 4 ? 4 : 8;
}

template <typename T>
void writeValue(BinaryWriter& w, const T& v) {
  if constexpr (std::is_same_v<T, double>) {
    w.f64(v);
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    w.i64(v);
  } else {
    static_assert(sizeof(T) == 4);
    w.u32(static_cast<std::uint32_t>(v));
  }
}

template <typename T>
void readValue(BinaryReader& r, T& v) {
  if constexpr (std::is_same_v<T, double>) {
    v = r.f64();
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    v = r.i64();
  } else {
    v = static_cast<T>(r.u32());
  }
}

// On several MPI ranks (collective) rank 0 writes every rank's particles, in rank order: a
// file that reads back on any number of ranks.
void writeParticles(BinaryWriter& w, const Particles& P) {
  const Communicator& comm = world();
  const size_t n = P.owned();
  w.u32(static_cast<std::uint32_t>(P.dimension()));  // vector fields have as many components
  w.u64(static_cast<std::uint64_t>(comm.sum(static_cast<std::int64_t>(n))));
  P.forEachField([&](const auto& field) {
    if (!comm.parallel()) {
      for (size_t i = 0; i < n; ++i) writeValue(w, field[i]);
      return;
    }
    BinaryWriter local;
    for (size_t i = 0; i < n; ++i) writeValue(local, field[i]);
    const std::vector<char> all =
        comm.gather(std::vector<char>(local.bytes().begin(), local.bytes().end()));
    w.append(std::string_view(all.data(), all.size()));
  });
}

void readParticles(BinaryReader& r, Particles& P) {
  const std::uint32_t dimension = r.u32();
  if (dimension != 2 && dimension != 3) {
    throw BinaryFormatError(fmt::format("the particles have dimension {}", dimension));
  }
  P.setDimension(static_cast<int>(dimension));
  size_t bytesPerParticle = 0;
  P.forEachField([&](const auto& field) {
    bytesPerParticle += encodedBytes<typename std::decay_t<decltype(field)>::value_type>();
  });
  P.resizeOwned(r.count(bytesPerParticle));
  P.forEachField([&](auto& field) {
    for (auto& value : field) readValue(r, value);
  });
}

// ---- the parts of the payload ----

// What read_restart loads where the journal's create_box or read_data stood.
struct Scene {
  Box box;
  int ntypes = 0;
  std::vector<double> typeMass;
  Groups groups;
  Particles particles;
};

struct ObjectState {
  std::string id, style, state;
  std::int64_t lastWrittenStep = -1;  // dumps
};

struct RestartImage {
  std::string writtenBy;
  std::vector<std::vector<std::string>> journal;
  Scene scene;
  std::int64_t step = 0;
  double time = 0.0, dt = 0.0;
  std::int64_t lostParticles = 0;
  NeighborBuildRecord lastBuild;
  std::uint64_t restartNext = 0;
  std::vector<ObjectState> fixes, dumps;
  std::vector<std::pair<std::string, Variable>> variables;
};

void writeScene(BinaryWriter& w, const System& s) {
  w.boolean(s.box.defined);
  w.vec3(s.box.lo), w.vec3(s.box.hi);
  for (BoundaryKind b : s.box.boundary) w.u8(static_cast<std::uint8_t>(b));
  w.i64(s.ntypes);
  w.f64s(s.typeMass);
  w.strings(s.groups.slots());
  writeParticles(w, s.particles);
}

void readScene(BinaryReader& r, Scene& scene) {
  scene.box.defined = r.boolean();
  scene.box.lo = r.vec3(), scene.box.hi = r.vec3();
  for (BoundaryKind& b : scene.box.boundary) {
    const std::uint8_t k = r.u8();
    if (k > static_cast<std::uint8_t>(BoundaryKind::Shrink)) {
      throw BinaryFormatError(fmt::format("a boundary kind is {}", k));
    }
    b = static_cast<BoundaryKind>(k);
  }
  const std::int64_t ntypes = r.i64();
  if (!scene.box.defined || ntypes < 1 || ntypes > 1000) {
    throw BinaryFormatError(fmt::format("the scene has {} types", ntypes));
  }
  scene.ntypes = static_cast<int>(ntypes);
  scene.typeMass = r.f64s();
  if (scene.typeMass.size() != static_cast<size_t>(ntypes) + 1) {
    throw BinaryFormatError("the type masses do not match the number of types");
  }
  auto groups = Groups::fromSlots(r.strings());
  if (!groups) throw BinaryFormatError("the group names are not a valid set of groups");
  scene.groups = *groups;
  readParticles(r, scene.particles);
  std::uint32_t defined = 0;
  for (size_t g = 0; g < scene.groups.slots().size(); ++g) {
    if (!scene.groups.slots()[g].empty()) defined |= 1u << g;
  }
  const Particles& P = scene.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (P.type[i] < 1 || P.type[i] > scene.ntypes || (P.groupMask[i] & ~defined) != 0 ||
        (P.groupMask[i] & 1u) == 0) {
      throw BinaryFormatError(fmt::format("particle {} (id {}) has type {} and group mask {:#x}", i,
                                          P.id[i], P.type[i], P.groupMask[i]));
    }
  }
}

void writeVariables(BinaryWriter& w, const Variables& variables) {
  w.u64(variables.all().size());
  for (const auto& [name, v] : variables.all()) {
    w.str(name);
    w.u8(static_cast<std::uint8_t>(v.style));
    w.strings(v.values);
    w.u64(v.current);
    w.i64(v.loopFirst), w.i64(v.loopLast);
    w.boolean(v.pad);
    w.str(v.definition);
    w.str(v.expression ? v.expression->text() : "");
  }
}

std::vector<std::pair<std::string, Variable>> readVariables(BinaryReader& r) {
  std::vector<std::pair<std::string, Variable>> out(r.count(8));
  for (auto& [name, v] : out) {
    name = r.str();
    const std::uint8_t style = r.u8();
    if (!isVariableName(name) || style > static_cast<std::uint8_t>(VariableStyle::Atom)) {
      throw BinaryFormatError(fmt::format("variable '{}' has style {}", name, style));
    }
    v.style = static_cast<VariableStyle>(style);
    v.values = r.strings();
    v.current = static_cast<size_t>(r.u64());
    v.loopFirst = r.i64(), v.loopLast = r.i64();
    v.pad = r.boolean();
    v.definition = r.str();
    const std::string expression = r.str();
    const bool listed = v.style == VariableStyle::Index || v.style == VariableStyle::String;
    if ((listed && v.current >= v.values.size()) ||
        (v.style == VariableStyle::Loop &&
         static_cast<std::int64_t>(v.current) > v.loopLast - v.loopFirst)) {
      throw BinaryFormatError(fmt::format("variable '{}' is past its last value", name));
    }
    if (v.style == VariableStyle::Equal || v.style == VariableStyle::Atom) {
      try {
        v.expression = Expression::parse(expression);
      } catch (const ExpressionError& e) {
        throw BinaryFormatError(fmt::format("variable '{}': {}", name, e.what()));
      }
    }
  }
  return out;
}

template <typename Object>
void writeStates(BinaryWriter& w, const std::vector<std::unique_ptr<Object>>& objects) {
  w.u64(objects.size());
  for (const auto& object : objects) {
    w.str(object->id()), w.str(object->style());
    BinaryWriter state;
    object->writeState(state);
    w.str(state.bytes());
  }
}

std::vector<ObjectState> readStates(BinaryReader& r) {
  std::vector<ObjectState> out(r.count(24));
  for (ObjectState& o : out) o.id = r.str(), o.style = r.str(), o.state = r.str();
  return out;
}

std::string encode(const Session& session) {
  const System& s = session.system();
  BinaryWriter w;
  w.str(kVersion);
  w.u64(s.journal.entries().size());
  for (const auto& entry : s.journal.entries()) w.strings(entry);
  writeScene(w, s);
  w.i64(s.step), w.f64(s.time), w.f64(s.dt), w.i64(world().sum(s.lostParticles));
  if (!world().parallel()) {
    w.vectors(s.lastBuild.positions);
    w.i64(s.lastBuild.step), w.f64(s.lastBuild.cutoff), w.u64(s.lastBuild.stateDigest);
  } else {
    // The ranks' own neighbour builds do not carry over to another decomposition: no
    // positions, and whether the forces held are those the next step needs (on every rank).
    const bool current = !world().any(
        !(s.lastBuild.stateDigest != 0 && s.lastBuild.stateDigest == runStateDigest(s)));
    w.vectors(VectorField(s.dimension));
    w.i64(s.lastBuild.step), w.f64(s.lastBuild.cutoff);
    w.u64(current ? kForcesCurrent : 0);
  }
  w.u64(s.restart.next);
  writeStates(w, s.fixes);
  writeStates(w, s.dumps);
  for (const auto& dump : s.dumps) w.i64(dump->lastWrittenStep);
  writeVariables(w, session.variables());
  return w.bytes();
}

RestartImage decode(std::string_view payload) {
  BinaryReader r(payload);
  RestartImage image;
  image.writtenBy = r.str();
  image.journal.resize(r.count(8));
  for (auto& entry : image.journal) entry = r.strings();
  readScene(r, image.scene);
  image.step = r.i64(), image.time = r.f64(), image.dt = r.f64(), image.lostParticles = r.i64();
  image.lastBuild.positions = r.vectors();
  image.lastBuild.step = r.i64(), image.lastBuild.cutoff = r.f64();
  image.lastBuild.stateDigest = r.u64();
  image.restartNext = r.u64();
  image.fixes = readStates(r);
  image.dumps = readStates(r);
  for (ObjectState& dump : image.dumps) dump.lastWrittenStep = r.i64();
  image.variables = readVariables(r);
  if (!r.atEnd()) throw BinaryFormatError(fmt::format("{} bytes follow the state", r.left()));
  if (image.step < 0 || !(image.dt > 0.0)) {
    throw BinaryFormatError(fmt::format("step {} and time step {}", image.step, image.dt));
  }
  return image;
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
void restoreStates(const std::vector<ObjectState>& states,
                   const std::vector<std::unique_ptr<Object>>& objects, const char* kind) {
  if (states.size() != objects.size()) {
    throw BinaryFormatError(fmt::format("it holds the state of {} {}s, its commands made {}",
                                        states.size(), kind, objects.size()));
  }
  for (size_t k = 0; k < states.size(); ++k) {
    const ObjectState& s = states[k];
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

// The payload of a restart file, after its header and checksum are checked.
std::string_view checkedPayload(const std::string& file, const std::string& path) {
  auto refuse = [&](const std::string& why) {
    return InputError(fmt::format("read_restart: '{}' {}", path, why), 1);
  };
  if (file.size() < kMagic.size() || std::string_view(file).substr(0, kMagic.size()) != kMagic) {
    throw refuse(fmt::format("is not an sph restart file (expected it to start with {})", kMagic));
  }
  if (file.size() < kHeaderBytes) {
    throw refuse(fmt::format("is truncated: {} bytes, shorter than the {}-byte header", file.size(),
                             kHeaderBytes));
  }
  BinaryReader header(std::string_view(file).substr(kMagic.size(), kHeaderBytes - kMagic.size()));
  const std::uint32_t version = header.u32();
  const std::uint64_t size = header.u64(), checksum = header.u64();
  if (version != kRestartFormatVersion) {
    throw refuse(fmt::format("has restart format version {}; this sph ({}) reads version {}",
                             version, kVersion, kRestartFormatVersion));
  }
  const size_t held = file.size() - kHeaderBytes;
  if (held < size) {
    throw refuse(fmt::format("is truncated: its header announces {} bytes of state, it holds {}",
                             size, held));
  }
  if (held > size) {
    throw refuse(fmt::format("is corrupt: {} {} the {} bytes of state its header announces",
                             held - size, held - size == 1 ? "byte follows" : "bytes follow",
                             size));
  }
  const std::string_view payload = std::string_view(file).substr(kHeaderBytes);
  if (byteChecksum(payload) != checksum) {
    throw refuse("is corrupt: its checksum does not match its contents");
  }
  return payload;
}
}  // namespace

void writeRestartFile(const Session& session, const std::string& path) {
  const std::string payload = encode(session);
  BinaryWriter header;
  header.u32(kRestartFormatVersion);
  header.u64(payload.size());
  header.u64(byteChecksum(payload));
  std::string file(kMagic);
  file += header.bytes();
  file += payload;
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
  const std::string_view payload = checkedPayload(file, path);
  RestartImage image;
  try {
    image = decode(payload);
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
