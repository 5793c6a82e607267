#include "app/state_description.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace sph {

namespace {
std::string vec(const Vec3& v) {
  return fmt::format("({} {} {})", v.x(), v.y(), v.z());
}

void describeSystem(const System& s, std::string& out) {
  out += fmt::format("units {} dimension {} atom_style {}\n", s.units, s.dimension, s.atomStyleSet);
  out += fmt::format("box {} {} {} boundary", s.box.defined, vec(s.box.lo), vec(s.box.hi));
  for (BoundaryKind b : s.box.boundary) out += fmt::format(" {}", static_cast<int>(b));
  out += "\n";
  if (s.lattice) {
    out += fmt::format("lattice {} {} {}\n", static_cast<int>(s.lattice->style), s.lattice->spacing,
                       vec(s.lattice->origin));
  }
  for (const auto& [id, region] : s.regions) {
    Vec3 lo, hi;
    region->bounds(lo, hi);
    out += fmt::format("region {} {} {} {}\n", id, region->style(), vec(lo), vec(hi));
  }
  out += fmt::format("types {} masses {}\n", s.ntypes, fmt::join(s.typeMass, " "));
  out += fmt::format("groups {}\n", fmt::join(s.groups.names(), " "));
  if (s.pair) out += "pair " + s.pair->describe() + "\n";
  out += "interacts ";
  for (bool b : s.interacts) out += b ? '1' : '0';
  out += "\n";
  for (const auto& f : s.fixes) {
    out += fmt::format("fix {} {} {} {}\n", f->id(), f->group(), f->style(), f->describe());
  }
  for (const auto& c : s.computes) {
    out += fmt::format("compute {} {} {} {}\n", c->id(), c->group(), c->style(), c->describe());
  }
  for (const auto& d : s.dumps) {
    out += fmt::format("dump {} {} {} every {} {}\n", d->id(), d->group(), d->style(), d->every(),
                       d->describe());
  }
  const ThermoSettings& t = s.thermo;
  out += fmt::format("thermo {} [{}] yaml {} format '{}' '{}' lost {}", t.every,
                     fmt::join(t.columns, " "), t.yaml, t.formatInt, t.formatFloat, t.lostIgnore);
  for (const auto& [column, format] : t.formatColumn)
    out += fmt::format(" {}='{}'", column, format);
  out += fmt::format(" norm {} extra/dof {}\n", t.normalize,
                     t.extraDof ? fmt::format("{}", *t.extraDof) : std::string("default"));
  const NeighborSettings& n = s.neighbor;
  out += fmt::format("neighbor {} every {} delay {} check {}\n", n.skin.value_or(-1), n.every,
                     n.delay, n.check);
  out += fmt::format("restart every {} [{}] next {}\n", s.restart.every,
                     fmt::join(s.restart.files, " "), s.restart.next);
  out += fmt::format("journal {}\n", s.journal.entries().size());
  out += fmt::format("step {} time {} dt {} lost {}\n", s.step, s.time, s.dt, s.lostParticles);
  const Particles& P = s.particles;
  out += fmt::format("particles {} ghosts {}\n", P.owned(), P.ghosts());
  for (size_t i = 0; i < P.owned(); ++i) {
    out += fmt::format("{} {} {} x{} v{} m {} rho {} e {}\n", P.id[i], P.type[i], P.groupMask[i],
                       vec(P.x[i]), vec(P.v[i]), P.mass[i], P.rho[i], P.e[i]);
  }
}
}  // namespace

std::string describeState(const System& system, const Variables& variables) {
  std::string out;
  describeSystem(system, out);
  for (const auto& [name, v] : variables.all()) {
    out += fmt::format("variable {} {} [{}] at {} loop {}..{} pad {} '{}'\n", name,
                       variableStyleName(v.style), fmt::join(v.values, "|"), v.current, v.loopFirst,
                       v.loopLast, v.pad, v.definition);
  }
  return out;
}

}  // namespace sph
