#pragma once
// What the fix command and the fix styles share: the fix's ID and group from words 1 and 2,
// and installing a fully built fix.
#include <array>
#include <memory>
#include <optional>

#include "app/session.h"
#include "shell/args.h"
#include "state/fix.h"

namespace sph::commands {

struct FixTarget {
  std::string id;
  std::string group;
  std::uint32_t groupBit = 0;
};

// Words 1 and 2 of `fix ID GROUP STYLE ...` (the fix command has checked them).
inline FixTarget fixTarget(const Session& session, const Args& args) {
  return {args[1], args[2], *session.system().groups.bit(args[2])};
}

// Adds the fix, or replaces the fix with the same ID (which the fix command has checked is of
// the same style), keeping its place in the order.
inline void installFix(Session& session, std::unique_ptr<Fix> fix) {
  for (auto& existing : session.system().fixes) {
    if (existing->id() == fix->id()) {
      existing = std::move(fix);
      return;
    }
  }
  session.system().fixes.push_back(std::move(fix));
}

// `fix ID GROUP STYLE` for a style that takes no words after its name: FixType built from the
// ID, the group and `extra`.
template <typename FixType, typename... Extra>
void installWordlessFix(Session& session, const Args& args, Extra... extra) {
  args.expectCount(4, 0, 0, "no arguments after " + args[3]);
  const FixTarget t = fixTarget(session, args);
  installFix(session, std::make_unique<FixType>(t.id, t.group, t.groupBit, extra...));
}

// FX FY FZ of setforce and addforce (words 4-6): numbers, or NULL where `allowNull`; FZ is 0
// (or NULL) in a 2D scene.
std::array<std::optional<double>, 3> forceComponents(const Session& session, const Args& args,
                                                     bool allowNull);

}  // namespace sph::commands
