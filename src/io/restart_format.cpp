#include "io/restart_format.h"

#include <fmt/format.h>

#include <type_traits>

#include "core/communicator.h"
#include "core/version.h"

namespace sph {

namespace {
constexpr std::string_view kMagic = "SPHRSTRT";
constexpr size_t kHeaderBytes = 8 + 4 + 8 + 8;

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

void writeScene(BinaryWriter& w, const RestartContents& s) {
  w.boolean(s.box.defined);
  w.vec3(s.box.lo), w.vec3(s.box.hi);
  for (BoundaryKind b : s.box.boundary) w.u8(static_cast<std::uint8_t>(b));
  w.i64(s.ntypes);
  w.f64s(s.typeMass);
  w.strings(s.groups.slots());
  writeParticles(w, s.particles);
}

void readScene(BinaryReader& r, RestartScene& scene) {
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

std::vector<RestartObjectState> readStates(BinaryReader& r) {
  std::vector<RestartObjectState> out(r.count(24));
  for (RestartObjectState& o : out) o.id = r.str(), o.style = r.str(), o.state = r.str();
  return out;
}

}  // namespace

std::string encodeRestart(const RestartContents& s) {
  BinaryWriter w;
  w.str(kVersion);
  w.u64(s.journal.size());
  for (const auto& entry : s.journal) w.strings(entry);
  writeScene(w, s);
  w.i64(s.step), w.f64(s.time), w.f64(s.dt), w.i64(s.lostParticles);
  w.vectors(s.lastBuild.positions);
  w.i64(s.lastBuild.step), w.f64(s.lastBuild.cutoff), w.u64(s.lastBuild.stateDigest);
  w.u64(s.restartNext);
  for (const auto* states : {&s.fixes, &s.dumps}) {
    w.u64(states->size());
    for (const RestartObjectState& o : *states) w.str(o.id), w.str(o.style), w.str(o.state);
  }
  for (const RestartObjectState& dump : s.dumps) w.i64(dump.lastWrittenStep);
  writeVariables(w, s.variables);
  const std::string payload = w.bytes();
  BinaryWriter header;
  header.u32(kRestartFormatVersion);
  header.u64(payload.size());
  header.u64(byteChecksum(payload));
  std::string file(kMagic);
  file += header.bytes();
  file += payload;
  return file;
}

std::string_view restartPayload(std::string_view file) {
  auto refuse = [](const std::string& why) { return RestartFileError(why); };
  if (file.size() < kMagic.size() || file.substr(0, kMagic.size()) != kMagic) {
    throw refuse(fmt::format("is not an sph restart file (expected it to start with {})", kMagic));
  }
  if (file.size() < kHeaderBytes) {
    throw refuse(fmt::format("is truncated: {} bytes, shorter than the {}-byte header", file.size(),
                             kHeaderBytes));
  }
  BinaryReader header(file.substr(kMagic.size(), kHeaderBytes - kMagic.size()));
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
  const std::string_view payload = file.substr(kHeaderBytes);
  if (byteChecksum(payload) != checksum) {
    throw refuse("is corrupt: its checksum does not match its contents");
  }
  return payload;
}
RestartImage decodeRestart(std::string_view payload) {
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
  for (RestartObjectState& dump : image.dumps) dump.lastWrittenStep = r.i64();
  image.variables = readVariables(r);
  if (!r.atEnd()) throw BinaryFormatError(fmt::format("{} bytes follow the state", r.left()));
  if (image.step < 0 || !(image.dt > 0.0)) {
    throw BinaryFormatError(fmt::format("step {} and time step {}", image.step, image.dt));
  }
  return image;
}

}  // namespace sph
