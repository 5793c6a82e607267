#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "particles/particles.h"

namespace sph {

struct System;

// One per-particle quantity as output sees it: VTU arrays, dump custom columns and restart
// files all iterate the same list. A field has 1 or 3 components; vector fields ("position",
// "velocity", "force") also appear component by component ("x", "vx", "fx", ...).
struct ParticleFieldInfo {
  std::string_view name;
  int components = 1;
  bool integer = false;    // id and type: written as integers
  bool canonical = false;  // part of the minimal list that covers all storage once
  // Component c (0-based) of particle i.
  double (*get)(const Particles& particles, size_t i, int c) = nullptr;
  // Sets component c of particle i (for readers such as restart).
  void (*set)(Particles& particles, size_t i, int c, double value) = nullptr;
  // A note for help texts where the name alone does not say it ("LIGGGHTS's name for rho");
  // consecutive fields with the same note share it.
  std::string_view note = {};
};

// Every field, in a fixed order: id type mass x y z position vx vy vz velocity fx fy fz force
// rho p e cv drho soundSpeed c density q ix iy iz.
const std::vector<ParticleFieldInfo>& particleFields();
// The field called `name`, or nullptr.
const ParticleFieldInfo* findParticleField(std::string_view name);
// The names of the one-component fields, space separated (for help and error texts).
std::string scalarParticleFieldNames();

// The fields as help texts list them: the one-component fields (and the 3-vectors where
// `vectors`) in order, each run of fields with a note followed by it in parentheses, wrapped
// to lines of at most `width` characters that start with `indent` spaces (the first too).
std::string particleFieldHelp(bool vectors, size_t indent, size_t width = 90);

// What a dump writes for one name: a particle field, or the per-particle values of compute
// `computeId` (the user wrote c_ID).
struct OutputField {
  std::string name;  // as written in the file: "velocity", "rho", "c_integrity"
  const ParticleFieldInfo* field = nullptr;  // null for a compute
  std::string computeId;
  // xs, ys, zs: component `scaledAxis` of x as a fraction of the box, (x - lo)/(hi - lo);
  // -1 otherwise.
  int scaledAxis = -1;
  // xu, yu, zu: component `unwrappedAxis` of x unwrapped, x + image L; -1 otherwise.
  int unwrappedAxis = -1;
  int components() const { return field ? field->components : 1; }
  bool integer() const { return field && field->integer; }
};

OutputField particleOutputField(const ParticleFieldInfo& field);
OutputField computeOutputField(const std::string& computeId);
// LAMMPS's scaled and unwrapped coordinates that coordinateField takes: xs ys zs xu yu zu.
const std::vector<std::string_view>& coordinateFieldNames();
// The scaled coordinate "xs", "ys" or "zs", or the unwrapped one "xu", "yu" or "zu" (LAMMPS's
// names), or nullopt for another name.
std::optional<OutputField> coordinateField(std::string_view name);

// The values of `field` for every owned particle, components interleaved
// (size owned() * components()). Throws RunError when a compute no longer exists or gives the
// wrong number of values.
std::vector<double> outputValues(const System& system, const OutputField& field);

}  // namespace sph
