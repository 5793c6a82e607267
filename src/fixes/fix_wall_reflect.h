#pragma once
#include <vector>

#include "state/fix.h"

namespace sph {

// One flat wall of fix wall/reflect: the face `axis` (0, 1, 2) at `position` (metres); `upper`
// keeps particles below it (xhi), otherwise above it (xlo).
struct ReflectingWall {
  int axis = 0;
  bool upper = false;
  double position = 0.0;
};

// LAMMPS's fix wall/reflect: after the positions are updated, a particle of the group that
// has crossed a wall is put back at its mirror image, x -> 2 w - x, and its velocity normal to
// the wall (v and the half-step velocity the final kick starts from) changes sign. Nothing
// acts on particles that have not crossed, so the wall adds no force and no pressure: it keeps
// particles in the box, it does not model a boundary layer.
class FixWallReflect : public Fix {
 public:
  FixWallReflect(std::string id, std::string group, std::uint32_t bit,
                 std::vector<ReflectingWall> walls)
      : Fix(std::move(id), std::move(group), bit), walls_(std::move(walls)) {}
  std::string style() const override { return "wall/reflect"; }
  std::string describe() const override;
  void postIntegrate(RunContext& context) override;

 private:
  std::vector<ReflectingWall> walls_;
};

}  // namespace sph
