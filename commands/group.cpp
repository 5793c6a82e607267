// group ID type T... | id I... | region R | subtract A B... | union A B... | intersect A B... |
//          empty | clear | delete
#include <fmt/format.h>

#include <limits>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "core/communicator.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
// Whether a fix, compute or dump acts on the group (then it cannot be deleted).
std::string userOf(const System& s, const std::string& group) {
  for (const auto& f : s.fixes) {
    if (f->group() == group) return fmt::format("fix {}", f->id());
  }
  for (const auto& c : s.computes) {
    if (c->group() == group) return fmt::format("compute {}", c->id());
  }
  for (const auto& d : s.dumps) {
    if (d->group() == group) return fmt::format("dump {}", d->id());
  }
  return "";
}

void clearBit(Particles& P, std::uint32_t bit) {
  for (auto& mask : P.groupMask) mask &= ~bit;
}

void run(Session& session, const Args& args) {
  args.expectCount(1, 2, -1, "ID STYLE ...");
  System& s = session.system();
  Particles& P = s.particles;
  const std::string& id = args[1];
  if (!isIdentifier(id)) args.fail(1, "a group ID of letters, digits and _");
  if (id == "all")
    args.failWith(1, "group 'all' always holds every particle and cannot be changed");
  const size_t style = args.choice(
      2, {"type", "id", "region", "subtract", "union", "intersect", "empty", "clear", "delete"},
      "type, id, region, subtract, union, intersect, empty, clear or delete");
  const auto existing = s.groups.bit(id);

  if (style == 8 || style == 7) {  // delete, clear
    args.expectCount(3, 0, 0, style == 8 ? "nothing after delete" : "nothing after clear");
    if (!existing) args.fail(1, "an existing group ID");
    if (style == 8) {
      const std::string user = userOf(s, id);
      if (!user.empty()) args.failWith(1, fmt::format("group '{}' is used by {}", id, user));
    }
    clearBit(P, *existing);
    if (style == 8) s.groups.remove(id);
    return;
  }

  // Which owned particles join the group; every word is checked first.
  std::vector<bool> join(P.owned(), false);
  if (style <= 1) {  // type T... | id I...
    args.expectCount(3, 1, -1, style == 0 ? "at least one type" : "at least one particle id");
    if (style == 0) requireBox(session, args);
    std::vector<IntRange> ranges;
    for (size_t i = 3; i < args.size(); ++i) {
      ranges.push_back(style == 0 ? typeRange(args, i, s.ntypes)
                                  : intRange(args, i, 1, std::numeric_limits<std::int64_t>::max(),
                                             "a particle id or range of ids (*, 2*, *3, 1*2)"));
    }
    for (size_t i = 0; i < P.owned(); ++i) {
      for (const IntRange& r : ranges) {
        if (r.contains(style == 0 ? P.type[i] : P.id[i])) join[i] = true;
      }
    }
  } else if (style == 2) {  // region R
    args.expectCount(3, 1, 1, "one region ID");
    const RegionPtr region = findRegion(session, args, 3);
    for (size_t i = 0; i < P.owned(); ++i) join[i] = region->contains(P.x[i]);
  } else if (style <= 5) {  // subtract | union | intersect
    const size_t least = style == 4 ? 1 : 2;
    args.expectCount(3, least, -1, least == 1 ? "at least one group ID" : "at least two group IDs");
    std::vector<std::uint32_t> bits;
    for (size_t i = 3; i < args.size(); ++i) bits.push_back(findGroup(session, args, i));
    for (size_t i = 0; i < P.owned(); ++i) {
      const std::uint32_t m = P.groupMask[i];
      bool in = style == 4 ? false : (m & bits[0]) != 0;
      for (size_t k = style == 4 ? 0 : 1; k < bits.size(); ++k) {
        const bool member = (m & bits[k]) != 0;
        if (style == 3) in = in && !member;  // subtract: in A and in none of B...
        if (style == 4) in = in || member;   // union
        if (style == 5) in = in && member;   // intersect
      }
      join[i] = in;
    }
  } else {  // empty
    args.expectCount(3, 0, 0, "nothing after empty");
  }

  const auto bit = existing ? existing : s.groups.define(id);
  if (!bit) args.failWith(1, "too many groups (at most 32, counting all)");
  size_t count = 0;
  for (size_t i = 0; i < P.owned(); ++i) {
    if (join[i]) P.groupMask[i] |= *bit;
    count += (P.groupMask[i] & *bit) != 0;
  }
  P.clearGhosts();
  session.log().message(
      fmt::format("{} atoms in group {}", world().sum(static_cast<std::int64_t>(count)), id));
}
}  // namespace

Entry groupEntry() {
  return {EntryKind::Command,
          "group",
          "name a set of particles",
          "group ID type T... | id I... | region R | subtract A B... | union A B... | "
          "intersect A B... | empty | clear | delete",
          R"help(Defines or changes the group ID (letters, digits and _). As in LAMMPS, the
particles picked are ADDED to the group (an existing group keeps its members), and the group
is a snapshot: particles created later join only `all`, and a particle that moves out of a
region stays in its group.

Styles:
  type T...          particles of these types (each a type or a range: 1, 2*3, *)
  id I...            particles with these ids (each an id or a range: 5, 2*10, 10*)
  region R           particles inside region R now
  subtract A B...    particles in group A and in none of B... (at least two groups)
  union A B...       particles in any of the groups (at least one)
  intersect A B...   particles in every one of the groups (at least two)
  empty              no particles (makes an empty group)
  clear              removes every particle from the group
  delete             removes the group (not while a fix, compute or dump uses it)
`all` always holds every particle and cannot be changed. At most 32 groups, counting all.
The number of members is count(G) in expressions.

Examples:
  group fluid type 1
  group walls region boundary
  group inner subtract all walls
  group walls delete)help",
          run};
}

}  // namespace sph::commands
