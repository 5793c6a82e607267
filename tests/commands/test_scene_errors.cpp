// Exact error texts of the scene commands, and a check that a failing command changes nothing.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "test_session.h"

using sph::test::TestSession;

namespace {
// A 2D scene: 10 x 10 particles of type 1 (of 2 types), no masses.
const std::string k2d =
    "dimension 2\nlattice sq 0.001\nregion box block 0 10 0 10 -0.5 0.5\ncreate_box 2 box\n"
    "create_atoms 1 box\n";
// A box without a lattice.
const std::string kNoLattice = "region box block 0 1 0 1 0 1 units box\ncreate_box 1 box\n";

struct Case {
  std::string setup, line, expected;
};

std::string scratch(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "sph_test_scene_errors";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// Everything the scene commands change, as text, to compare before and after.
std::string fingerprint(const sph::System& s) {
  std::string out = fmt::format("dim {} box {} {} {} {} {} {} {} types {}", s.dimension,
                                s.box.defined, s.box.lo.x(), s.box.lo.y(), s.box.lo.z(),
                                s.box.hi.x(), s.box.hi.y(), s.box.hi.z(), s.ntypes);
  for (auto b : s.box.boundary) out += fmt::format(" {}", static_cast<int>(b));
  for (double m : s.typeMass) out += fmt::format(" m{}", m);
  if (s.lattice) {
    out += fmt::format(" lattice {} {} {} {} {}", static_cast<int>(s.lattice->style),
                       s.lattice->spacing, s.lattice->origin.x(), s.lattice->origin.y(),
                       s.lattice->origin.z());
  }
  for (const auto& [id, r] : s.regions) out += " region " + id;
  for (const auto& g : s.groups.names()) out += " group " + g;
  for (bool b : s.interacts) out += b ? "1" : "0";
  const sph::Particles& P = s.particles;
  for (size_t i = 0; i < P.owned(); ++i) {
    out += fmt::format("\n{} {} {} {} {} {} {} {} {} {} {} {}", P.id[i], P.type[i], P.groupMask[i],
                       P.x[i].x(), P.x[i].y(), P.x[i].z(), P.v[i].x(), P.v[i].y(), P.v[i].z(),
                       P.mass[i], P.rho[i], P.e[i]);
  }
  return out;
}
}  // namespace

TEST_CASE("scene commands give one exact ERROR line each", "[scene]") {
  const std::string badLine = scratch(
      "bad_line.data",
      "title\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms # sph\n\n"
      "1 1 1000 0 1 0.5 0.5 0.5\n2 1 1000 0 1 0.5x 0.5 0.5\n");
  const std::string fewAtoms = scratch(
      "few_atoms.data",
      "title\n\n3 atoms\n1 atom types\n\nAtoms\n\n1 1 1000 0 1 0 0 0\n2 1 1000 0 1 0 0 0\n");
  const std::string columns =
      scratch("columns.data", "title\n1 atoms\n1 atom types\nAtoms # sph\n1 1 0 0 0 0\n");
  const std::string style =
      scratch("style.data", "title\n1 atoms\n1 atom types\nAtoms # atomic\n1 1 0 0 0\n");
  const std::string massless =
      scratch("massless.data", "title\n1 atoms\n1 atom types\nAtoms # sph\n1 1 1000 2 1 0 0 0\n");
  const std::string comment = scratch(
      "comment.data", "title\n1 atoms\n1 atom types\nAtoms # sph\n1 1 1000 2 1 0 0 0 # e\n");
  const std::string bonds =
      scratch("bonds.data", "title\n1 atoms\n2 bonds\n1 atom types\nAtoms\n1 1 0 0 1 0 0 0\n");
  const std::string section = scratch(
      "section.data", "title\n1 atoms\n1 atom types\nAtoms\n1 1 0 0 1 0 0 0\nBonds\n1 1 1 1\n");
  const std::string outside = scratch(
      "outside.data", "title\n1 atoms\n1 atom types\n0 1 xlo xhi\nAtoms\n7 1 0 0 1 1.5 0 0\n");
  const std::string type = scratch("type.data",
                                   "title\n1 atoms\n1 atom types\nAtoms\n"
                                   "1 2 0 0 1 0 0 0\n");
  const std::string velocity = scratch("velocity.data",
                                       "title\n1 atoms\n1 atom types\nAtoms\n1 1 0 0 1 0 0 0\n\n"
                                       "Velocities\n\n2 0 0 0\n");
  const std::string duplicate =
      scratch("duplicate.data",
              "title\n2 atoms\n1 atom types\nAtoms\n1 1 0 0 1 0 0 0\n1 1 0 0 1 0.1 0 0\n");
  const std::string header = scratch("header.data", "title\n1 atoms\n1 atom kinds\n");

  const std::vector<Case> table = {
      // units, dimension, boundary, atom_style
      {"", "units metal",
       "units: expected si or lj (LAMMPS's other unit systems are not sph's), got 'metal'"},
      {"", "units", "units: expected si or lj, got 0 arguments"},
      {"", "dimension 4", "dimension: expected 2 or 3, got '4'"},
      {k2d, "dimension 3",
       "dimension: the box exists already; dimension must come before create_box or read_data"},
      {"boundary p p f\n", "dimension 2",
       "dimension: a 2D scene needs a periodic z boundary, but boundary z is 'f'; use boundary X "
       "Y p first"},
      {"lattice fcc 1\n", "dimension 2",
       "dimension: the lattice defined is 3D; define the lattice after dimension"},
      {"", "boundary p p", "boundary: expected X Y Z, each p, f or s, got 2 arguments"},
      {"", "boundary p x p", "boundary: expected p, f or s for the y boundary, got 'x'"},
      {"", "boundary p p fs", "boundary: expected p, f or s for the z boundary, got 'fs'"},
      {"dimension 2\n", "boundary p p f", "boundary: expected p for z in 2D, got 'f'"},
      {k2d, "boundary f f p",
       "boundary: the box exists already; boundary must come before create_box or read_data"},
      {"", "atom_style atomic", "atom_style: expected sph (the only atom style), got 'atomic'"},
      {k2d, "atom_style sph",
       "atom_style: the box exists already; atom_style must come before create_box or read_data"},
      // lattice
      {"", "lattice sq 0.001",
       "lattice: expected a 3D lattice style (sc, bcc or fcc) for dimension 3, got 'sq'"},
      {"dimension 2\n", "lattice fcc 0.001",
       "lattice: expected a 2D lattice style (sq, sq2 or hex) for dimension 2, got 'fcc'"},
      {"", "lattice diamond 1",
       "lattice: expected a lattice style (sq, sq2, hex, sc, bcc or fcc), got 'diamond'"},
      {"", "lattice sc -1", "lattice: expected SPACING, the lattice constant in m (> 0), got '-1'"},
      {"", "lattice sc 1e-3x",
       "lattice: expected SPACING, the lattice constant in m (> 0), got '1e-3x'"},
      {"", "lattice sc 1 origin 0.5 1 0",
       "lattice: expected Y after origin, a fraction in [0, 1), got '1'"},
      {"dimension 2\n", "lattice sq 1 origin 0.5 0.5 0.5",
       "lattice: expected Z after origin = 0 in 2D, got '0.5'"},
      {"", "lattice sc 1 orient x 1 0 0", "lattice: expected origin, got 'orient'"},
      {"", "lattice sc", "lattice: expected STYLE SPACING [origin X Y Z], got 1 argument"},
      // region
      {"", "region r block 0 1 0 1 0 1",
       "region block: expected a lattice for units lattice (the default): define one with the "
       "lattice command first, or add units box"},
      {"region a block 0 1 0 1 0 1 units box\n", "region a sphere 0 0 0 1 units box",
       "region: region ID 'a' is in use; delete it first (region a delete)"},
      {"", "region a-b block 0 1 0 1 0 1",
       "region: expected a region ID of letters, digits and _, got 'a-b'"},
      {"", "region r blok 0 1 0 1 0 1",
       "region: unknown region style 'blok' (did you mean 'block'?)"},
      {"", "region r", "region: expected ID STYLE ARGS... or ID delete, got 1 argument"},
      {"", "region r block 0 1 0 1 0",
       "region block: expected ZHI, a number, INF or EDGE, got nothing"},
      {"", "region r block 0 1 0 1 0 x units box",
       "region block: expected ZHI, a number, INF or EDGE, got 'x'"},
      {"", "region r block EDGE 1 0 1 0 1 units box",
       "region block: EDGE is the box's face: it needs the box (create_box first)"},
      {"", "region r block 1 0 0 1 0 1 units box", "region block: expected XHI >= XLO, got '0'"},
      {"", "region r block 0 1 0 1 0 1 units metres",
       "region block: expected box or lattice after units, got 'metres'"},
      {"", "region r block 0 1 0 1 0 1 side inside units box",
       "region block: expected in or out after side, got 'inside'"},
      {"", "region r block 0 1 0 1 0 1 move 1 units box",
       "region block: expected units or side, got 'move'"},
      {"", "region s sphere 0 0 0 0 units box",
       "region sphere: expected R, the radius (> 0), got '0'"},
      {"", "region s sphere 0 0 INF 1 units box",
       "region sphere: expected Z, the centre's z (a number), got 'INF'"},
      {"", "region c cylinder w 0 0 1 0 1 units box",
       "region cylinder: expected the axis x, y or z, got 'w'"},
      {"", "region c cylinder z 0 0 1 2 1 units box",
       "region cylinder: expected HI >= LO, got '1'"},
      {"", "region c cone z 0 0 1 2 1 0 units box", "region cone: expected HI > LO, got '0'"},
      {"", "region c cone z 0 0 0 0 0 1 units box",
       "region cone: expected RADLO or RADHI > 0, got '0'"},
      {"", "region c cone z 0 0 -1 1 0 1 units box",
       "region cone: expected RADLO, the radius at LO (>= 0), got '-1'"},
      {"", "region c cone z 0 0 1 1 0 INF units box",
       "region cone: expected HI, where the cone ends along the axis (a number), got 'INF'"},
      {"dimension 2\n", "region c cone z 0 0 1 1 0 1 units box",
       "region cone: expected the axis x or y in 2D (a z cone has no extent in the x-y plane), "
       "got 'z'"},
      {"dimension 2\n", "region c cone x 0 0.5 1 1 0 1 units box",
       "region cone: expected C2 = 0 in 2D (the centre's z), got '0.5'"},
      {"", "region p prism 0 1 0 1 0 1 0.5 0 units box",
       "region prism: expected YZ, the tilt factor (a number), got 'units'"},
      {"", "region p prism 0 1 0 1 1 1 0 0 0 units box",
       "region prism: expected ZHI > ZLO, got '1'"},
      {"", "region p prism 0 1 -INF INF 0 1 0.5 0 0 units box",
       "region prism: a non-zero XY tilt needs finite YLO and YHI"},
      {"dimension 2\n", "region p prism 0 1 0 1 -1 1 0 0.5 0 units box",
       "region prism: expected XZ = 0 in 2D, got '0.5'"},
      {"region a block 0 1 0 1 0 1 units box\n", "region u union 1 a",
       "region union: expected N, the number of regions (>= 2), got '1'"},
      {"region a block 0 1 0 1 0 1 units box\n", "region u union 2 a b",
       "region union: expected an existing region ID, got 'b'"},
      {"region a block 0 1 0 1 0 1 units box\n", "region u intersect 3 a a",
       "region intersect: expected a region ID, got nothing"},
      {"", "region nothere delete", "region: expected an existing region ID, got 'nothere'"},
      // create_box
      {"", "create_box 1 box", "create_box: expected an existing region ID, got 'box'"},
      {k2d, "create_box 1 box", "create_box: the box exists already (use clear to start again)"},
      {"region b block 0 1 0 1 0 1 units box\n", "create_box 0 b",
       "create_box: expected NTYPES, the number of particle types (>= 1), got '0'"},
      {"region b block 0 1 0 1 0 1 units box\n", "create_box 1",
       "create_box: expected NTYPES REGION, got 1 argument"},
      {"region s sphere 0 0 0 1 units box\n", "create_box 1 s",
       "create_box: expected a block region (boxes are axis-aligned), got the sphere region 's'"},
      {"region b block 0 1 0 1 0 1 units box side out\n", "create_box 1 b",
       "create_box: expected a side in block, got 'b' (side out)"},
      {"region b block 0 1 0 1 0 INF units box\n", "create_box 1 b",
       "create_box: expected a block with finite bounds and XLO < XHI, YLO < YHI, ZLO < ZHI, got "
       "'b' from (0 0 0) to (1 1 inf)"},
      {"dimension 2\nregion b block 0 1 0 1 0.5 1 units box\n", "create_box 1 b",
       "create_box: expected z bounds that hold z = 0 in 2D (ZLO <= 0 < ZHI), got 0.5 1"},
      {"dimension 2\nregion b block 0 1 0 1 -1 0 units box\n", "create_box 1 b",
       "create_box: expected z bounds that hold z = 0 in 2D (ZLO <= 0 < ZHI), got -1 0"},
      // create_atoms
      {"", "create_atoms 1 box",
       "create_atoms: no simulation box yet; use create_box or read_data first"},
      {k2d, "create_atoms 3 box", "create_atoms: expected TYPE, from 1 to 2, got '3'"},
      {k2d, "create_atoms 1 lattice",
       "create_atoms: expected box, region, single or random, got 'lattice'"},
      {k2d, "create_atoms 1 region nowhere",
       "create_atoms: expected an existing region ID, got 'nowhere'"},
      {kNoLattice, "create_atoms 1 box",
       "create_atoms: expected a lattice for this style: define one with the lattice command "
       "first"},
      {kNoLattice, "create_atoms 1 single 0.5 0.5 0.5",
       "create_atoms: expected a lattice for units lattice (the default): define one with the "
       "lattice command first, or add units box"},
      {k2d, "create_atoms 1 single 20 0 0",
       "create_atoms: expected a point inside the box with z = 0, got (0.02, 0, 0) m"},
      {k2d, "create_atoms 1 single 1 1 1",
       "create_atoms: expected a point inside the box with z = 0, got (0.001, 0.001, 0.001) m"},
      {k2d, "create_atoms 1 single 1 1", "create_atoms: expected Z (a number), got nothing"},
      {k2d, "create_atoms 1 random 0 1 NULL",
       "create_atoms: expected N, the number of particles (1 to 1e9), got '0'"},
      {k2d, "create_atoms 1 random 2000000000 1 NULL",
       "create_atoms: expected N, the number of particles (1 to 1e9), got '2000000000'"},
      {"lattice sc 1e-7\nregion b block 0 0.01 0 0.01 0 0.01 units box\ncreate_box 1 b\n",
       "create_atoms 1 box",
       "create_atoms: expected at most 1e9 lattice points to look at, got 1e+15 (is the "
       "lattice spacing right?)"},
      {k2d, "create_atoms 1 random 10 -1 NULL",
       "create_atoms: expected SEED, a positive integer, got '-1'"},
      {k2d + "region far block 20 30 20 30 INF INF\n", "create_atoms 1 random 5 1 far",
       "create_atoms: could place only 0 of 5 random particles in 'far' inside the box"},
      {k2d, "create_atoms 1 box units",
       "create_atoms: expected box or lattice after units, got "
       "nothing"},
      {k2d, "create_atoms 1 box overlap 1", "create_atoms: expected units, got 'overlap'"},
      // delete_atoms
      {"", "delete_atoms group all",
       "delete_atoms: no simulation box yet; use create_box or read_data first"},
      {k2d, "delete_atoms region nowhere",
       "delete_atoms: expected an existing region ID, got 'nowhere'"},
      {k2d, "delete_atoms group nobody",
       "delete_atoms: expected an existing group ID, got 'nobody'"},
      {k2d, "delete_atoms type 1", "delete_atoms: expected region or group, got 'type'"},
      {k2d, "delete_atoms group all compress maybe",
       "delete_atoms: expected yes or no after compress, got 'maybe'"},
      // mass
      {"", "mass 1 1", "mass: no simulation box yet; use create_box or read_data first"},
      {k2d, "mass 3 1", "mass: expected a type from 1 to 2 or a range (*, 2*, *3, 1*2), got '3'"},
      {k2d, "mass 2*1 1",
       "mass: expected a type from 1 to 2 or a range (*, 2*, *3, 1*2), got '2*1'"},
      {k2d, "mass 1 -1", "mass: expected VALUE, the particle mass in kg (> 0), got '-1'"},
      {k2d, "mass 1", "mass: expected TYPE VALUE, got 1 argument"},
      // set
      {"", "set type 1 mass 1", "set: no simulation box yet; use create_box or read_data first"},
      {k2d, "set type 1 mass",
       "set: expected atom|type|group|region ID KEYWORD VALUE ..., got 3 arguments"},
      {k2d, "set molecule 1 mass 1", "set: expected atom, type, group or region, got 'molecule'"},
      {k2d, "set type 1 colour 1",
       "set: expected mass, density, meso_rho, vx, vy, vz, type, e, sph/e, cv or sph/cv, got "
       "'colour'"},
      {k2d, "set type 1 mass -1", "set: expected a mass in kg (> 0) or v_NAME, got '-1'"},
      {k2d, "set type 1 density 0", "set: expected a density in kg/m^3 (> 0) or v_NAME, got '0'"},
      {k2d, "set type 1 mass 1 vx", "set: expected a velocity in m/s or v_NAME, got nothing"},
      {k2d, "set type 1 mass v_nothing",
       "set: expected a mass in kg (> 0) or v_NAME, got 'v_nothing' (no variable 'nothing')"},
      {k2d, "set type 1 mass auto 1000",
       "set: mass auto needs the kernel and H of pair_style sph: give pair_style first"},
      // Found by scripts/fuzz: H = 5 m on a 1 mm lattice summed over 4e8 points for minutes.
      {k2d + "pair_style sph cubicspline 5.0013\n", "set type 1 mass auto 1000",
       "set: mass auto sums the kernel over the lattice points within 2H = 10.0026 m: 4e+08 "
       "of them for spacing 0.001 m; expected H of a few lattice spacings (at most 1e7 "
       "points)"},
      {k2d, "set type 1 mass auto -1",
       "set: expected RHO0 after mass auto, a density in kg/m^3 (> 0), got '-1'"},
      {k2d, "set type 1 vz 1", "set: expected vz = 0 in 2D, got '1'"},
      {k2d, "set type 1 type 3", "set: expected a type from 1 to 2 or v_NAME, got '3'"},
      {k2d, "set group nobody mass 1", "set: expected an existing group ID, got 'nobody'"},
      {k2d + "variable m atom x-0.005\n", "set type 1 mass v_m",
       "set: expected a mass in kg (> 0), got -0.005 from v_m for particle 1"},
      {k2d + "variable d atom 1/(x-0.001)\n", "set type 1 vx v_d",
       "set: v_d for particle 2: division by zero"},
      // group
      {"", "group all type 1",
       "group: group 'all' always holds every particle and cannot be changed"},
      {"", "group all delete",
       "group: group 'all' always holds every particle and cannot be changed"},
      {"", "group a-b empty", "group: expected a group ID of letters, digits and _, got 'a-b'"},
      {k2d, "group g type 3",
       "group: expected a type from 1 to 2 or a range (*, 2*, *3, 1*2), got '3'"},
      {k2d, "group g type", "group: expected at least one type, got 0 arguments"},
      {k2d, "group g region nowhere", "group: expected an existing region ID, got 'nowhere'"},
      {k2d, "group g subtract all", "group: expected at least two group IDs, got 1 argument"},
      {k2d, "group g union nobody", "group: expected an existing group ID, got 'nobody'"},
      {k2d, "group g delete", "group: expected an existing group ID, got 'g'"},
      {k2d, "group g molecule 1",
       "group: expected type, id, region, subtract, union, intersect, empty, clear or delete, got "
       "'molecule'"},
      {"", "group g type 1", "group: no simulation box yet; use create_box or read_data first"},
      // velocity
      {"", "velocity all set 0 0 0",
       "velocity: no simulation box yet; use create_box or read_data first"},
      {k2d, "velocity nobody set 0 0 0", "velocity: expected an existing group ID, got 'nobody'"},
      {k2d, "velocity all set 1 0",
       "velocity: expected VZ, a velocity in m/s, v_NAME or NULL, got nothing"},
      {k2d, "velocity all set 1 0 1", "velocity: expected VZ = 0 or NULL in 2D, got '1'"},
      {k2d, "velocity all set x 0 0",
       "velocity: expected VX, a velocity in m/s, v_NAME or NULL, got 'x'"},
      {k2d, "velocity all create 1 2", "velocity: expected set, ramp or zero, got 'create'"},
      {k2d, "velocity all ramp vx 0 1 y 1 1", "velocity: expected CHI different from CLO, got '1'"},
      {k2d, "velocity all ramp vw 0 1 y 0 1", "velocity: expected VDIM, vx, vy or vz, got 'vw'"},
      {k2d, "velocity all set 1 0 0 sum maybe",
       "velocity: expected yes or no after sum, got 'maybe'"},
      {k2d, "velocity all set 1 0 0 loop all", "velocity: expected sum or units, got 'loop'"},
      {k2d, "velocity all zero angular", "velocity: expected linear, got 'angular'"},
      {k2d, "velocity all zero linear",
       "velocity: expected particles with mass (set mass first), got total 0"},
      {kNoLattice + "create_atoms 1 single 0.5 0.5 0.5 units box\n",
       "velocity all set 1 0 0 units lattice",
       "velocity: expected a lattice for units lattice (the default): define one with the "
       "lattice command first, or add units box"},
      // read_data
      {"", "read_data /nonexistent/x.data",
       "read_data: cannot open '/nonexistent/x.data': No such file or directory"},
      {k2d, "read_data " + badLine,
       "read_data: the box exists already; read_data defines it (use clear to start again)"},
      {"", "read_data " + badLine,
       "read_data: " + badLine + ":12: expected a number (x), got '0.5x'"},
      {"", "read_data " + fewAtoms,
       "read_data: " + fewAtoms + ":6: expected 3 entries in the Atoms section, found 2"},
      {"", "read_data " + columns,
       "read_data: " + columns +
           ":5: expected ID TYPE RHO ESPH CV X Y Z [IX IY IZ] (8 or 11 values), got 6 values"},
      {"", "read_data " + style,
       "read_data: " + style + ":4: expected 'Atoms # sph', got the atom style 'atomic'"},
      {"", "read_data " + massless,
       "read_data: " + massless +
           ":5: atom 1 has ESPH 2 but no mass (Masses or '# mass M'): sph keeps e = ESPH/m"},
      {"", "read_data " + comment,
       "read_data: " + comment +
           ":5: expected '# mass M', 'e E' or 'cv C' pairs after the values, got 'e'"},
      {"", "read_data " + bonds,
       "read_data: " + bonds + ":3: '2 bonds' is not supported by atom_style sph (only 0 is)"},
      {"", "read_data " + section,
       "read_data: " + section +
           ":6: unsupported section 'Bonds' (atom_style sph reads Masses, Atoms and Velocities)"},
      {"boundary f p p\n", "read_data " + outside,
       "read_data: " + outside + ": atom 7 at (1.5, 0, 0) is outside the box"},
      {"", "read_data " + type,
       "read_data: " + type + ":5: expected an atom type from 1 to 1, got '2'"},
      {"", "read_data " + velocity, "read_data: " + velocity + ":9: no atom with ID 2 in Atoms"},
      {"", "read_data " + duplicate, "read_data: " + duplicate + ":6: atom ID 1 given twice"},
      {"", "read_data " + header,
       "read_data: " + header + ":3: unknown header line '1 atom kinds'"},
      {"", "read_data", "read_data: expected FILE, got 0 arguments"},
      // write_data
      {"", "write_data x.data",
       "write_data: no simulation box yet; use create_box or read_data first"},
      {k2d, "write_data /proc/nonexistent/x.data",
       "write_data: cannot write '/proc/nonexistent/x.data': cannot create folder "
       "'/proc/nonexistent': No such file or directory"},
      {k2d, "write_data x.data compressed", "write_data: expected nocoeff, got 'compressed'"},
      // pair_coeff
      {"", "pair_coeff * *", "pair_coeff: no pair style yet; use pair_style sph ... first"},
      {"pair_style sph wendland 0.001\n", "pair_coeff * *",
       "pair_coeff: no simulation box yet; use create_box or read_data first"},
      {k2d + "pair_style sph wendland 0.001\n", "pair_coeff 1 3",
       "pair_coeff: expected a type from 1 to 2 or a range (*, 2*, *3, 1*2), got '3'"},
      {k2d + "pair_style sph wendland 0.001\n", "pair_coeff * * 1000 10 0.001",
       "pair_coeff: pair_style sph takes no coefficients after I J (its parameters are given to "
       "pair_style)"},
      {k2d + "pair_style sph wendland 0.001\n", "pair_coeff 1",
       "pair_coeff: expected I J, got 1 "
       "argument"},
  };
  for (const auto& c : table) {
    TestSession t;
    INFO(c.setup + c.line);
    REQUIRE_FALSE(t.run(c.setup));
    CHECK(t.errorOf(c.line) == "ERROR: " + c.expected + " (in.test:1)");
  }
}

TEST_CASE("the caret points at the offending scene word", "[scene]") {
  TestSession t;
  const auto error = t.run("region r block 0 1 0 1 0 1 side inside units box\n");
  REQUIRE(error);
  CHECK(error->substr(error->find('\n') + 1) ==
        "  region r block 0 1 0 1 0 1 side inside units box\n"
        "                                  ^^^^^^");
}

TEST_CASE("at most 32 groups", "[scene]") {
  TestSession t;
  std::string script;
  for (int g = 1; g <= 31; ++g) script += fmt::format("group g{} empty\n", g);
  REQUIRE_FALSE(t.run(script));
  CHECK(t.errorOf("group g32 empty") ==
        "ERROR: group: too many groups (at most 32, counting all) (in.test:1)");
  CHECK(t.session().system().groups.names().size() == 32);
}

TEST_CASE("a failing scene command changes nothing", "[scene]") {
  const std::string setup = k2d +
                            "mass 1 1e-6\nset group all density 1000\ngroup low region box\n"
                            "pair_style sph wendland 0.0013\npair_coeff 1 1\n"
                            "variable d atom 1/(x-0.001)\nvariable bad atom 1-x*1000\n";
  const std::vector<std::string> failing = {
      "set type 1 mass 5 vx 1 type 9",           // the last keyword is bad
      "set type 1 mass 5 e v_d",                 // division by zero at the second particle
      "set type 1 vx 1 density v_bad",           // rho <= 0 from x >= 0.001
      "velocity all set 1 v_d NULL",             // v_d fails part-way
      "velocity all set 1 2 0 sum yes units x",  // a bad keyword after good values
      "group g type 1 7",                        // a bad second type
      "group g2 subtract low nobody",
      "create_atoms 1 random 5 1 far",  // no such region
      "create_atoms 1 single 50 0 0",
      "region r block 0 1 0 1 0 1 side sideways",
      "region box block 0 1 0 1 -1 1",  // duplicate ID
      "lattice sq 0.002 origin 0.5 2 0",
      "mass * -1",
      "delete_atoms group all compress maybe",
      "pair_coeff 1 5",
      "create_box 1 box",
      "dimension 3",
      "boundary f f p",
      "set type 1 mass auto 0",
  };
  for (const auto& line : failing) {
    TestSession t;
    REQUIRE_FALSE(t.run(setup));
    const std::string before = fingerprint(t.session().system());
    INFO(line);
    CHECK_FALSE(t.errorOf(line).empty());
    CHECK(fingerprint(t.session().system()) == before);
  }
  // read_data that fails late leaves no box and no particles.
  const std::string file = scratch(
      "late.data", "title\n2 atoms\n1 atom types\nAtoms\n1 1 0 0 1 0 0 0\n2 1 0 0 1 0 0 zz\n");
  TestSession t;
  const std::string before = fingerprint(t.session().system());
  CHECK_FALSE(t.errorOf("read_data " + file).empty());
  CHECK(fingerprint(t.session().system()) == before);
  // The fingerprint does see a change (so the checks above can fail).
  TestSession u;
  REQUIRE_FALSE(u.run(setup));
  const std::string start = fingerprint(u.session().system());
  REQUIRE_FALSE(u.run("set atom 100 e 1\n"));
  CHECK(fingerprint(u.session().system()) != start);
}
