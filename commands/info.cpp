// info [system|particles|fixes|pairs|variables ...]
#include <fmt/format.h>

#include "app/session.h"
#include "commands/commands.h"
#include "core/communicator.h"
#include "core/large_pages.h"
#include "core/memory_budget.h"
#include "run/one_mass.h"
#include "run/pair_style_fixes.h"
#include "shell/args.h"
#include "sph/force_loop.h"

namespace sph::commands {

namespace {
std::string pairText(const System& s) {
  if (!s.pair) return "pair style: none\n";
  const PairSphParams& p = *s.pair;
  // A LAMMPS style says what it maps onto.
  const std::string style =
      s.pairStyle.empty() || s.pairStyle == "sph" ? "sph" : s.pairStyle + " as sph";
  std::string out = fmt::format("pair style: {}, kernel {}, h = {} m (support {} m)\n", style,
                                kernelName(p.kernel), p.h, 2 * p.h);
  for (const std::string& line : p.explainTerms()) out += "  " + line + "\n";
  // The loop a run would take, with the terms the fixes switch on as a run gathers them.
  PhysicsConfig config;
  for (const auto& fix : pairStyleFixes(p)) fix->contribute(config);
  for (const auto& fix : s.fixes) fix->contribute(config);
  config.oneMass = oneMassEverywhere(s.particles, world());
  return out + fmt::format("  pair loop: {}\n", describePairLoop(p, config, s.dimension));
}

// The box, lattice and regions of the scene, one line each.
std::string boxText(const System& s) {
  std::string out = "box: none\n";
  if (s.box.defined) {
    std::string kinds;
    for (auto b : s.box.boundary) {
      kinds += b == BoundaryKind::Periodic ? " p" : b == BoundaryKind::Fixed ? " f" : " s";
    }
    out = fmt::format("box: ({} {} {}) to ({} {} {}) m, boundary{}\n", s.box.lo.x(), s.box.lo.y(),
                      s.box.lo.z(), s.box.hi.x(), s.box.hi.y(), s.box.hi.z(), kinds);
  }
  if (s.lattice) {
    static const char* const names[] = {"sq", "sq2", "hex", "sc", "bcc", "fcc"};
    const Lattice& l = *s.lattice;
    out += fmt::format("lattice: {} {} m, origin {} {} {}, nearest spacing {} m\n",
                       names[static_cast<int>(l.style)], l.spacing, l.origin.x(), l.origin.y(),
                       l.origin.z(), l.nearestSpacing());
  } else {
    out += "lattice: none\n";
  }
  std::string regions;
  for (const auto& [id, r] : s.regions) regions += fmt::format(" {} ({})", id, r->style());
  return out + "regions:" + (regions.empty() ? " none" : regions) + "\n";
}

// Fixes in the order they act, then computes and dumps.
std::string fixesText(const System& s) {
  std::string out = s.fixes.empty() ? "fixes: none\n" : "fixes:\n";
  for (const auto& f : s.fixes)
    out += fmt::format("  {} {} {}\n", f->id(), f->group(), f->describe());
  for (const auto& c : s.computes)
    out += fmt::format("compute {} {} {}\n", c->id(), c->group(), c->describe());
  for (const auto& d : s.dumps) {
    out += fmt::format("dump {} {} every {}: {}\n", d->id(), d->group(), d->every(), d->describe());
  }
  return out;
}

// Bytes a particle: the particle store field by field, the positions the neighbour check
// compares with, what the last run kept besides, and the process's peak (this rank's).
std::string memoryText(const System& s) {
  const Particles& P = s.particles;
  const double n = static_cast<double>(P.owned());
  const auto perParticle = [](double bytes, double particles) {
    return particles > 0 ? fmt::format("{:.0f}", bytes / particles) : std::string("-");
  };
  double store = 0.0;
  std::string fields;
  P.forEachFieldBytes([&](const char* name, size_t bytes) {
    store += static_cast<double>(bytes);
    fields += fmt::format("{}{} {}", fields.empty() ? "" : ", ", name, perParticle(bytes, n));
  });
  std::string out = fmt::format(
      "memory: {} owned particles{}; bytes a particle (capacity held over owned particles):\n"
      "  particle store {} ({}): {}\n"
      "  positions at the last neighbour build {}\n",
      P.owned(), world().parallel() ? " on this rank" : "", perParticle(store, n), bytesText(store),
      fields, perParticle(static_cast<double>(s.lastBuild.positions.capacityBytes()), n));
  const RunMemory& run = s.lastRunMemory;
  if (!run.parts.empty()) {
    const double particles = static_cast<double>(run.particles);
    std::string parts;
    double total = 0.0;
    for (const RunMemory::Part& part : run.parts) {
      total += static_cast<double>(part.bytes);
      parts += fmt::format("{}{} {}", parts.empty() ? "" : ", ", part.name,
                           perParticle(static_cast<double>(part.bytes), particles));
    }
    out += fmt::format("  the last run ({} particles) kept {} ({}): {}\n", run.particles,
                       perParticle(total, particles), bytesText(total), parts);
  }
  if (const auto peak = peakResidentBytes()) {
    out += fmt::format("  peak resident set of the process {} ({} a particle)\n", bytesText(*peak),
                       perParticle(*peak, n));
  }
  if (const auto huge = hugePageResidentBytes()) {
    const std::string mode = transparentHugePageMode();
    out += fmt::format("  in 2 MiB pages now: {} (transparent huge pages: {}; large arrays {})\n",
                       bytesText(*huge), mode.empty() ? "unknown" : mode,
                       largePagesAdvised() ? "asked for them" : "not marked in this build");
  }
  return out;
}

std::string variablesText(const Session& session) {
  const auto& all = session.variables().all();
  if (all.empty()) return "variables: none\n";
  std::string out = "variables:\n";
  for (const auto& [name, v] : all) {
    out += fmt::format("  {} {}\n", name, v.definition);
  }
  return out;
}

void run(Session& session, const Args& args) {
  std::vector<size_t> topics;
  const std::vector<std::string_view> names{"system", "particles", "fixes",
                                            "pairs",  "variables", "memory"};
  for (size_t i = 1; i < args.size(); ++i) {
    topics.push_back(args.choice(i, names, "system, particles, fixes, pairs, variables or memory"));
  }
  if (topics.empty()) topics = {0, 1, 2, 3, 4};
  const System& s = session.system();
  std::string out;
  for (size_t topic : topics) {
    switch (topic) {
      case 0:
        out += fmt::format("system: units {}, dimension {}, step {}, time {} s, timestep {} s\n",
                           s.units, s.dimension, s.step, s.time, s.dt);
        out += boxText(s);
        break;
      case 1: {
        out += fmt::format("particles: {} owned, {} ghost\n", s.particles.owned(),
                           s.particles.size() - s.particles.owned());
        std::string groups;
        for (const auto& g : s.groups.names()) groups += " " + g;
        out += "groups:" + groups + "\n";
        std::string masses;
        for (int t = 1; t <= s.ntypes; ++t) masses += fmt::format(" {}", s.typeMass[t]);
        out += fmt::format("types: {}{}\n", s.ntypes, s.ntypes ? ", masses" + masses + " kg" : "");
        break;
      }
      case 2:
        out += fixesText(s);
        break;
      case 3:
        out += pairText(s);
        break;
      case 4:
        out += variablesText(session);
        break;
      case 5:
        out += memoryText(s);
        break;
    }
  }
  out.pop_back();
  session.log().message(out);
}
}  // namespace

Entry infoEntry() {
  return {EntryKind::Command,
          "info",
          "show what is configured now",
          "info [system|particles|fixes|pairs|variables|memory ...]",
          R"help(Prints the current state: the system (units, dimension, step, time, timestep), the
particles and groups, the fixes, the pair style with all its parameters, and the variables.
Without a topic it prints these five. Under the pair style, "pair loop" names the loop a run
would take: kernel, dimension, over cluster pairs (without the pairs of types that
pair_coeff leaves out), and whether the scene's terms have a compiled loop of their own or
take the slower generic one. "one particle mass" says that every particle has the same mass,
so that the compiled loop leaves the masses out of its sums, which makes it faster. Some
combinations are compiled for one particle mass only: a scene of several masses with them
takes the generic loop, and the line says "compiled for one particle mass only".

"memory" (only when asked for) gives the bytes a particle of each field of the particle
store (the capacity its array holds over the owned particles), of the positions the
neighbour check compares with, of what the last run kept besides (its rollback copy, its
neighbour structures and the pair loop's arrays, at the run's end) and the process's peak
resident set, and how much of the resident set is in 2 MiB pages (transparent huge pages,
which sph asks for its large arrays: set /sys/kernel/mm/transparent_hugepage/enabled to
"madvise" or "always" for them). On several MPI ranks, rank 0's.

LAMMPS's info takes other categories (computes, dumps, groups, regions,
communication, ...); sph takes these six and refuses the others with an error.

Examples:
  info
  info pairs variables
  info memory)help",
          run};
}

}  // namespace sph::commands
