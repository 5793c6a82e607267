// fix ID GROUP wall/reflect FACE ARG [FACE ARG ...] [units box|lattice]
#include "fixes/fix_wall_reflect.h"

#include <fmt/format.h>

#include "commands/commands.h"
#include "commands/fix_support.h"
#include "commands/scene_args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  args.expectCount(4, 2, -1, "FACE ARG [FACE ARG ...] [units lattice|box] after wall/reflect");
  const System& s = session.system();
  // The faces and their words first, the units after them (they scale every number).
  struct Face {
    ReflectingWall wall;
    size_t word = 0;  // ARG
    bool edge = false;
  };
  std::vector<Face> faces;
  bool latticeUnits = true;
  size_t unitsWord = 0;
  static constexpr const char* kFaces[] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
  for (size_t i = 4; i < args.size(); i += 2) {
    if (args[i] == "units") {
      unitsWord = i + 1;
      latticeUnits = args.choice(i + 1, {"lattice", "box"}, "lattice or box after units") == 0;
      continue;
    }
    const size_t k = args.choice(i, {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"},
                                 "a face (xlo, xhi, ylo, yhi, zlo or zhi) or units");
    Face face;
    face.wall.axis = static_cast<int>(k / 2);
    face.wall.upper = k % 2 == 1;
    face.word = i + 1;
    if (face.wall.axis >= s.dimension) args.fail(i, "a face in x or y in a 2D scene");
    if (s.box.periodic(face.wall.axis)) {
      args.failWith(i, fmt::format("the box is periodic in {}: a wall there would cut it",
                                   "xyz"[face.wall.axis]));
    }
    for (const Face& other : faces) {
      if (other.wall.axis == face.wall.axis && other.wall.upper == face.wall.upper) {
        args.failWith(i, fmt::format("{} given twice", kFaces[k]));
      }
    }
    const std::string& position =
        args.word(i + 1, fmt::format("EDGE or a position after {}", kFaces[k]));
    face.edge = position == "EDGE";
    if (face.edge) requireBox(session, args);
    if (!face.edge) {
      if (position.rfind("v_", 0) == 0) {
        args.failWith(i + 1,
                      "a wall that moves with a variable is not supported; give EDGE or "
                      "a number");
      }
      face.wall.position = args.real(i + 1, fmt::format("EDGE or a position after {}", kFaces[k]));
    }
    faces.push_back(face);
  }
  if (faces.empty()) args.failWith(4, "expected at least one FACE ARG before units");
  bool numbers = false;
  for (const Face& f : faces) numbers = numbers || !f.edge;
  const Vec3 scale = numbers ? unitScale(session, args, latticeUnits, unitsWord) : Vec3::Ones();
  std::vector<ReflectingWall> walls;
  for (Face& f : faces) {
    const int d = f.wall.axis;
    if (f.edge) {
      f.wall.position = f.wall.upper ? s.box.hi[d] : s.box.lo[d];
    } else {
      f.wall.position *= scale[d];
    }
    walls.push_back(f.wall);
  }
  for (const ReflectingWall& lo : walls) {
    for (const ReflectingWall& hi : walls) {
      if (lo.axis == hi.axis && !lo.upper && hi.upper && hi.position <= lo.position) {
        args.failWith(4, fmt::format("the {0}hi wall ({1} m) must be above the {0}lo wall ({2} m)",
                                     "xyz"[lo.axis], hi.position, lo.position));
      }
    }
  }
  const FixTarget t = fixTarget(session, args);
  installFix(session,
             std::make_unique<FixWallReflect>(t.id, t.group, t.groupBit, std::move(walls)));
}
}  // namespace

Entry fixWallReflectEntry() {
  return {EntryKind::FixStyle,
          "wall/reflect",
          "flat walls that mirror the particles that cross them (LAMMPS's)",
          "fix ID GROUP wall/reflect FACE ARG [FACE ARG ...] [units lattice|box]",
          R"help(LAMMPS's fix wall/reflect. After the positions are updated each step, a particle
of the group that has crossed a wall is put back at its mirror image, x -> 2 w - x, and its
velocity normal to the wall (also the half-step velocity of nve/sph's final kick) changes
sign. The wall exerts no force and no pressure on the fluid: it keeps particles in the box
(as a last resort behind wall particles, say); for a boundary with pressure use wall
particles (fix nve/sph/stationary) or fix wall/sph.

Arguments:
  FACE    xlo, xhi, ylo, yhi, zlo or zhi (not z in 2D, not in a periodic direction),
          each at most once; xlo keeps particles above it, xhi below it
  ARG     EDGE, the box's face when the fix is defined, or a position (lattice units by
          default, as in LAMMPS; metres with units box). Unlike LAMMPS, no v_ variable: a
          moving wall is not supported.
  units   lattice (the default) or box

Example:
  fix keep all wall/reflect xlo EDGE xhi EDGE ylo EDGE)help",
          run};
}

}  // namespace sph::commands
