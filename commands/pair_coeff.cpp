// pair_coeff I J
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "commands/scene_args.h"
#include "shell/args.h"

namespace sph::commands {

namespace {
void run(Session& session, const Args& args) {
  System& s = session.system();
  if (!s.pair) args.failWith(0, "no pair style yet; use pair_style sph ... first");
  requireBox(session, args);
  const Entry* style = session.registry().find(EntryKind::PairStyle, s.pairStyle);
  const bool coefficients = style && style->coeff;
  if (coefficients) {
    // The style checks its coefficients' count itself.
    args.expectCount(1, 2, -1,
                     fmt::format("I J and the coefficients of pair_style {}", style->name));
  } else {
    if (args.size() > 3) {
      args.failWith(3,
                    "pair_style sph takes no coefficients after I J (its parameters are given "
                    "to pair_style)");
    }
    args.expectCount(1, 2, 2, "I J");
  }
  const IntRange a = typeRange(args, 1, s.ntypes), b = typeRange(args, 2, s.ntypes);
  const bool interacts = !coefficients || style->coeff(session, args);
  const size_t n = static_cast<size_t>(s.ntypes) + 1;
  if (s.interacts.size() != n * n) s.interacts.assign(n * n, false);
  for (std::int64_t i = a.lo; i <= a.hi; ++i) {
    for (std::int64_t j = b.lo; j <= b.hi; ++j) {
      s.interacts[static_cast<size_t>(i) * n + static_cast<size_t>(j)] = interacts;
      s.interacts[static_cast<size_t>(j) * n + static_cast<size_t>(i)] = interacts;
    }
  }
}
}  // namespace

Entry pairCoeffEntry() {
  return {EntryKind::Command,
          "pair_coeff",
          "which particle types interact",
          "pair_coeff I J [COEFFICIENTS...]",
          R"help(Switches on the pair interaction between the particles of types I and J (and J
and I). I and J are each a type, * (all types) or a range (2*3, *2, 2*). Pairs of types
never named do not interact. pair_style sph takes no coefficients here: its kernel, H and
terms are given to pair_style. LAMMPS's SPH styles (sph/heatconduction) take theirs here,
as in LAMMPS: see `help pair_style STYLE`. It needs pair_style and the box first.

Examples:
  pair_coeff * *
  pair_coeff 1 1
  pair_coeff 1 2*3)help",
          run};
}

}  // namespace sph::commands
