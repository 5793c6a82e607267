#include "output/particle_fields.h"

#include <fmt/format.h>

#include "core/error.h"
#include "state/system.h"

namespace sph {

namespace {
using P = Particles;

// A scalar field stored in the member array `Member`.
template <auto Member>
ParticleFieldInfo scalarField(std::string_view name, bool canonical, std::string_view note = {}) {
  return {name,
          1,
          false,
          canonical,
          [](const P& p, size_t i, int) { return (p.*Member)[i]; },
          [](P& p, size_t i, int, double v) { (p.*Member)[i] = v; },
          note};
}

// Component C of the vector member array `Member`.
template <auto Member, int C>
ParticleFieldInfo componentField(std::string_view name) {
  return {name,
          1,
          false,
          false,
          [](const P& p, size_t i, int) { return (p.*Member)[i][C]; },
          [](P& p, size_t i, int, double v) { (p.*Member)[i][C] = v; }};
}

// The whole vector member array `Member`, 3 components.
template <auto Member>
ParticleFieldInfo vectorField(std::string_view name) {
  return {name,
          3,
          false,
          true,
          [](const P& p, size_t i, int c) { return (p.*Member)[i][c]; },
          [](P& p, size_t i, int c, double v) { (p.*Member)[i][c] = v; }};
}

// The image count along axis C (an integer).
template <int C>
ParticleFieldInfo imageField(std::string_view name) {
  return {name,
          1,
          true,
          false,
          [](const P& p, size_t i, int) { return static_cast<double>(p.image[C][i]); },
          [](P& p, size_t i, int, double v) { p.image[C][i] = static_cast<std::int32_t>(v); },
          "image counts: how often a particle has wrapped through each periodic face, + for "
          "the upper one"};
}

const std::vector<ParticleFieldInfo> kFields = {
    {"id", 1, true, true, [](const P& p, size_t i, int) { return static_cast<double>(p.id[i]); },
     [](P& p, size_t i, int, double v) { p.id[i] = static_cast<std::int64_t>(v); }},
    {"type", 1, true, true,
     [](const P& p, size_t i, int) { return static_cast<double>(p.type[i]); },
     [](P& p, size_t i, int, double v) { p.type[i] = static_cast<int>(v); }},
    scalarField<&P::mass>("mass", true),
    componentField<&P::x, 0>("x"),
    componentField<&P::x, 1>("y"),
    componentField<&P::x, 2>("z"),
    vectorField<&P::x>("position"),
    componentField<&P::v, 0>("vx"),
    componentField<&P::v, 1>("vy"),
    componentField<&P::v, 2>("vz"),
    vectorField<&P::v>("velocity"),
    componentField<&P::f, 0>("fx"),
    componentField<&P::f, 1>("fy"),
    componentField<&P::f, 2>("fz"),
    vectorField<&P::f>("force"),
    scalarField<&P::rho>("rho", true),
    scalarField<&P::p>("p", true),
    scalarField<&P::e>("e", true),
    scalarField<&P::cv>("cv", true, "heat capacity per unit mass, T = e/cv"),
    scalarField<&P::drho>("drho", true),
    scalarField<&P::soundSpeed>("soundSpeed", true, "sound speed"),
    scalarField<&P::soundSpeed>("c", false, "the same as soundSpeed"),
    scalarField<&P::rho>("density", false, "LIGGGHTS's name for rho"),
    // LIGGGHTS's atom_style sph keeps the pressure in q.
    scalarField<&P::p>("q", false, "LIGGGHTS's name for p"),
    imageField<0>("ix"),
    imageField<1>("iy"),
    imageField<2>("iz"),
};
}  // namespace

const std::vector<ParticleFieldInfo>& particleFields() {
  return kFields;
}

const ParticleFieldInfo* findParticleField(std::string_view name) {
  for (const auto& f : kFields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::string scalarParticleFieldNames() {
  std::string out;
  for (const auto& f : kFields) {
    if (f.components == 1) out += (out.empty() ? "" : " ") + std::string(f.name);
  }
  return out;
}

std::string particleFieldHelp(bool vectors, size_t indent, size_t width) {
  std::vector<std::string> words;
  const auto listed = [vectors](const ParticleFieldInfo& f) {
    return f.components == 1 || vectors;
  };
  for (size_t k = 0; k < kFields.size(); ++k) {
    const auto& f = kFields[k];
    if (!listed(f)) continue;
    words.emplace_back(f.name);
    size_t next = k + 1;
    while (next < kFields.size() && !listed(kFields[next])) ++next;
    const bool lastOfRun = next == kFields.size() || kFields[next].note != f.note;
    if (!f.note.empty() && lastOfRun) {
      // The note's words, the first with "(" and the last with "),".
      std::string note = "(" + std::string(f.note) + "),";
      size_t start = 0;
      while (start < note.size()) {
        const size_t space = note.find(' ', start);
        const size_t end = space == std::string::npos ? note.size() : space;
        words.push_back(note.substr(start, end - start));
        start = end + 1;
      }
    }
  }
  if (!words.empty() && words.back().back() == ',') words.back().pop_back();
  std::string out, line(indent, ' ');
  for (const auto& w : words) {
    if (line.size() > indent && line.size() + 1 + w.size() > width) {
      out += line + "\n";
      line = std::string(indent, ' ');
    }
    line += (line.size() > indent ? " " : "") + w;
  }
  return out + line;
}

OutputField particleOutputField(const ParticleFieldInfo& field) {
  return OutputField{std::string(field.name), &field, ""};
}

OutputField computeOutputField(const std::string& computeId) {
  return OutputField{"c_" + computeId, nullptr, computeId};
}

const std::vector<std::string_view>& coordinateFieldNames() {
  static const std::vector<std::string_view> names = {"xs", "ys", "zs", "xu", "yu", "zu"};
  return names;
}

std::optional<OutputField> coordinateField(std::string_view name) {
  const auto& names = coordinateFieldNames();  // the scaled ones, then the unwrapped ones
  for (int axis = 0; axis < 3; ++axis) {
    for (const bool scaled : {true, false}) {
      if (name != names[static_cast<size_t>(axis + (scaled ? 0 : 3))]) continue;
      OutputField out{std::string(name), findParticleField(std::string_view("xyz").substr(axis, 1)),
                      ""};
      (scaled ? out.scaledAxis : out.unwrappedAxis) = axis;
      return out;
    }
  }
  return std::nullopt;
}

std::vector<double> outputValues(const System& system, const OutputField& field) {
  const Particles& particles = system.particles;
  const size_t n = particles.owned();
  if (field.scaledAxis >= 0) {
    const int axis = field.scaledAxis;
    const double lo = system.box.lo[axis], length = system.box.hi[axis] - lo;
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = (particles.x[i][axis] - lo) / length;
    return out;
  }
  if (field.unwrappedAxis >= 0) {
    const int axis = field.unwrappedAxis;
    const double length = system.box.hi[axis] - system.box.lo[axis];
    const std::vector<std::int32_t>& image = particles.image[static_cast<size_t>(axis)];
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = particles.x[i][axis] + image[i] * length;
    return out;
  }
  if (field.field) {
    const int nc = field.field->components;
    std::vector<double> out(n * static_cast<size_t>(nc));
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < nc; ++c) out[i * nc + c] = field.field->get(particles, i, c);
    }
    return out;
  }
  const Compute* compute = system.findCompute(field.computeId);
  if (!compute) {
    throw RunError(fmt::format("{}: compute '{}' no longer exists", field.name, field.computeId));
  }
  if (!compute->perParticle()) {
    throw RunError(fmt::format("{}: compute '{}' gives one number, not one per particle",
                               field.name, field.computeId));
  }
  std::vector<double> out = compute->values(system);
  if (out.size() != n) {
    throw RunError(fmt::format("{}: compute '{}' gave {} values for {} particles", field.name,
                               field.computeId, out.size(), n));
  }
  return out;
}

}  // namespace sph
