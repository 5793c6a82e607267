#include "domain/region_cone.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace sph {

namespace {
// A point of the half-plane through the axis: r from the axis (>= 0), t along it.
struct HalfPlanePoint {
  double r = 0.0, t = 0.0;
};

// The point of the segment a..b nearest to q.
HalfPlanePoint nearestOnSegment(HalfPlanePoint q, HalfPlanePoint a, HalfPlanePoint b) {
  const double dr = b.r - a.r, dt = b.t - a.t;
  const double length2 = dr * dr + dt * dt;
  const double s =
      length2 > 0.0 ? std::clamp(((q.r - a.r) * dr + (q.t - a.t) * dt) / length2, 0.0, 1.0) : 0.0;
  return {a.r + s * dr, a.t + s * dt};
}

double distance(HalfPlanePoint a, HalfPlanePoint b) {
  return std::hypot(a.r - b.r, a.t - b.t);
}
}  // namespace

ConeRegion::ConeRegion(const ConeParams& params)
    : p_(params), a1_(params.axis == 0 ? 1 : 0), a2_(params.axis == 2 ? 1 : 2) {}

double ConeRegion::radiusAt(double along) const {
  return p_.radLo + (p_.radHi - p_.radLo) * (along - p_.lo) / (p_.hi - p_.lo);
}

bool ConeRegion::insideShape(const Vec3& x) const {
  const double along = x[p_.axis];
  if (along < p_.lo || along > p_.hi) return false;
  const double d1 = x[a1_] - p_.c1, d2 = x[a2_] - p_.c2;
  const double radius = radiusAt(along);
  return d1 * d1 + d2 * d2 <= radius * radius;
}

// The trapezoid's three surfaces in the half-plane: the slanted side from (radLo, lo) to
// (radHi, hi) and the two caps from the axis out to the rim. Inside, each surface nearer than
// cutoff is a contact; outside, the nearest of the three is. A surface point on the axis side
// of x maps back into 3D along the radial direction of x (none on the axis itself, where only
// the caps count).
std::vector<SurfaceContact> ConeRegion::contacts(const Vec3& x, double cutoff) const {
  std::vector<SurfaceContact> out;
  const double d1 = x[a1_] - p_.c1, d2 = x[a2_] - p_.c2;
  const HalfPlanePoint q{std::sqrt(d1 * d1 + d2 * d2), x[p_.axis]};
  Vec3 radial = Vec3::Zero();
  if (q.r > 0.0) radial[a1_] = d1 / q.r, radial[a2_] = d2 / q.r;
  const Vec3 axial = Vec3::Unit(p_.axis);
  const auto contact = [&](HalfPlanePoint surface, HalfPlanePoint inward) {
    // From the surface point towards x; `inward` (a unit vector) where x lies on the surface.
    const double d = distance(q, surface);
    const double nr = d > 0.0 ? (q.r - surface.r) / d : inward.r;
    const double nt = d > 0.0 ? (q.t - surface.t) / d : inward.t;
    return SurfaceContact{d, nr * radial + nt * axial};
  };
  const HalfPlanePoint rimLo{p_.radLo, p_.lo}, rimHi{p_.radHi, p_.hi};
  const HalfPlanePoint axisLo{0.0, p_.lo}, axisHi{0.0, p_.hi};
  const double slant = distance(rimLo, rimHi);
  const HalfPlanePoint sideInward{-(p_.hi - p_.lo) / slant, (p_.radHi - p_.radLo) / slant};
  if (insideShape(x)) {
    if (q.r > 0.0) {
      const SurfaceContact side = contact(nearestOnSegment(q, rimLo, rimHi), sideInward);
      if (side.distance < cutoff) out.push_back(side);
    }
    // A cap of radius 0 is the cone's tip, not a surface.
    if (p_.radLo > 0.0 && q.t - p_.lo < cutoff) out.push_back({q.t - p_.lo, axial});
    if (p_.radHi > 0.0 && p_.hi - q.t < cutoff) out.push_back({p_.hi - q.t, -axial});
    return out;
  }
  SurfaceContact nearest{std::numeric_limits<double>::infinity(), Vec3::Zero()};
  for (const auto& [a, b, inward] :
       {std::tuple{rimLo, rimHi, sideInward}, std::tuple{axisLo, rimLo, HalfPlanePoint{0, 1}},
        std::tuple{axisHi, rimHi, HalfPlanePoint{0, -1}}}) {
    // Outside, the normal points away from the cone: the opposite of the inward one.
    const SurfaceContact c =
        contact(nearestOnSegment(q, a, b), HalfPlanePoint{-inward.r, -inward.t});
    if (c.distance < nearest.distance) nearest = c;
  }
  if (nearest.distance > 0.0 && nearest.distance < cutoff) out.push_back(nearest);
  return out;
}

void ConeRegion::bounds(Vec3& lo, Vec3& hi) const {
  hi = Vec3::Constant(std::numeric_limits<double>::infinity());
  lo = -hi;
  if (!p_.sideIn) return;
  const double radius = std::max(p_.radLo, p_.radHi);
  lo[a1_] = p_.c1 - radius, hi[a1_] = p_.c1 + radius;
  lo[a2_] = p_.c2 - radius, hi[a2_] = p_.c2 + radius;
  lo[p_.axis] = p_.lo, hi[p_.axis] = p_.hi;
}

}  // namespace sph
