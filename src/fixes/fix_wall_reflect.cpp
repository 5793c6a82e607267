#include "fixes/fix_wall_reflect.h"

#include <fmt/format.h>

#include "state/run_context.h"

namespace sph {

std::string FixWallReflect::describe() const {
  std::string out = "wall/reflect";
  for (const ReflectingWall& w : walls_) {
    out += fmt::format(" {}{} {} m", "xyz"[w.axis], w.upper ? "hi" : "lo", w.position);
  }
  return out;
}

void FixWallReflect::postIntegrate(RunContext& context) {
  Particles& P = context.system.particles;
  for (const ReflectingWall& w : walls_) {
    const int d = w.axis;
    for (size_t i = 0; i < P.owned(); ++i) {
      if (!(P.groupMask[i] & groupBit())) continue;
      const double x = P.x[i][d];
      if (w.upper ? x <= w.position : x >= w.position) continue;
      P.x[i][d] = 2.0 * w.position - x;
      P.v[i][d] = -P.v[i][d];
      P.vHalf[i][d] = -P.vHalf[i][d];
    }
  }
}

}  // namespace sph
