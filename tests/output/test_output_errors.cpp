// Exact error texts of the output commands: thermo, thermo_style, thermo_modify, dump and its
// styles, dump_modify, undump, write_dump, compute and its styles, uncompute.
#include <catch2/catch.hpp>

#include "commands/test_session.h"

using sph::test::TestSession;

namespace {
struct BadLine {
  std::string setup;  // run first, must succeed
  std::string line;
  std::string expected;
};

const char* kVtuFields =
    "a field (id type mass x y z position vx vy vz velocity fx fy fz force rho p e cv drho "
    "soundSpeed c density q ix iy iz xs ys zs xu yu zu) or c_ID";
const char* kScalarFields =
    "a field (id type mass x y z vx vy vz fx fy fz rho p e cv drho soundSpeed c density q ix iy "
    "iz xs ys zs xu yu zu) or c_ID";
}  // namespace

TEST_CASE("output commands give one exact ERROR line each", "[output]") {
  const std::string vtuFields = kVtuFields, scalarFields = kScalarFields;
  const std::vector<BadLine> table = {
      // thermo
      {"", "thermo", "thermo: expected N, got 0 arguments"},
      {"", "thermo -1",
       "thermo: expected N, the steps between thermo lines (an integer >= 0), got '-1'"},
      {"", "thermo 1.5",
       "thermo: expected N, the steps between thermo lines (an integer >= 0), got '1.5'"},
      {"", "thermo 3000000000",
       "thermo: expected N, the steps between thermo lines (an integer >= 0), got '3000000000'"},
      {"", "thermo 1 2", "thermo: expected N, got 2 arguments (unexpected '2')"},
      // thermo_style
      {"", "thermo_style", "thermo_style: expected one or custom KEYWORDS..., got 0 arguments"},
      {"", "thermo_style multi", "thermo_style: expected one or custom, got 'multi'"},
      {"", "thermo_style one step",
       "thermo_style: expected nothing after one, got 1 argument (unexpected 'step')"},
      {"", "thermo_style custom",
       "thermo_style: expected at least one keyword after custom, got 0 arguments"},
      {"", "thermo_style custom step enthalpy",
       "thermo_style: expected a thermo keyword (step time dt atoms ke rhomin rhomax pmin pmax "
       "vmax neigh cpu tps temp pe etotal vol press), v_NAME, c_ID or f_ID, got 'enthalpy'"},
      {"", "thermo_style custom v_a-b",
       "thermo_style: expected v_NAME with a variable name of letters, digits and _, got 'v_a-b'"},
      {"", "thermo_style custom step v_",
       "thermo_style: expected v_NAME with a variable name of letters, digits and _, got 'v_'"},
      {"", "thermo_style custom c_nope",
       "thermo_style: no compute 'nope' (c_nope); define it first"},
      {"compute prho all sph/rho/atom", "thermo_style custom step c_prho",
       "thermo_style: compute 'prho' (c_prho) is per-particle; reduce it to one number first "
       "(compute ID GROUP reduce max c_prho)"},
      // thermo_modify
      {"", "thermo_modify",
       "thermo_modify: expected format ..., line one|yaml, lost error|ignore or norm yes|no, got "
       "0 arguments"},
      {"", "thermo_modify flush yes",
       "thermo_modify: expected format, line, lost or norm, got 'flush'"},
      {"", "thermo_modify norm maybe", "thermo_modify: expected yes or no after norm, got 'maybe'"},
      // compute_modify
      {"", "compute_modify thermo_temp",
       "compute_modify: expected thermo_temp KEYWORD VALUE ..., got 1 argument"},
      {"compute prho all sph/rho/atom", "compute_modify prho dynamic yes",
       "compute_modify: expected thermo_temp (the temperature that thermo's temp prints; sph's "
       "own computes take no compute_modify keywords), got 'prho'"},
      {"", "compute_modify thermo_temp extra/dof -1",
       "compute_modify: expected N, a non-negative number, after extra/dof, got '-1'"},
      {"", "compute_modify thermo_temp dynamic maybe",
       "compute_modify: expected yes or no after dynamic, got 'maybe'"},
      {"", "compute_modify thermo_temp dynamic",
       "compute_modify: expected thermo_temp KEYWORD VALUE ..., got 2 arguments"},
      {"", "compute_modify thermo_temp extra/dof 1 dynamic",
       "compute_modify: expected yes or no after dynamic, got nothing"},
      {"", "thermo_modify line multi",
       "thermo_modify: expected one or yaml after line, got 'multi'"},
      {"", "thermo_modify lost ignore line",
       "thermo_modify: expected one or yaml after line, got nothing"},
      {"", "thermo_modify lost warn",
       "thermo_modify: expected error or ignore after lost, got 'warn'"},
      {"", "thermo_modify format",
       "thermo_modify: expected int, float, none, or a thermo_style column (its name or its "
       "number) after format, got nothing"},
      {"", "thermo_modify format float",
       "thermo_modify: expected a printf format such as %10d or %14.8g, got nothing"},
      {"", "thermo_modify format int %8.3f",
       "thermo_modify: expected an integer format with one %d conversion, such as %8d, got "
       "'%8.3f'"},
      {"", "thermo_modify format float %d",
       "thermo_modify: expected a real-number format with one %e, %f or %g conversion, such as "
       "%12.6g, got '%d'"},
      {"", "thermo_modify format float %g%g",
       "thermo_modify: expected a real-number format with one %e, %f or %g conversion, such as "
       "%12.6g, got '%g%g'"},
      {"", "thermo_modify format temp %8d",
       "thermo_modify: expected int, float, none or a thermo_style column (step time dt atoms ke "
       "rhomin rhomax pmax), got 'temp'"},
      {"", "thermo_modify format 9 %8d",
       "thermo_modify: expected a column number from 1 to 8, got '9'"},
      {"", "thermo_modify format 0 %8d",
       "thermo_modify: expected a column number from 1 to 8, got '0'"},
      {"", "thermo_modify format step %s",
       "thermo_modify: expected a printf format with one %d, %e, %f or %g conversion, such as "
       "%14.8g, got '%s'"},
      // dump
      {"", "dump", "dump: expected ID GROUP STYLE N FILE [FIELDS...], got 0 arguments"},
      {"", "dump d all vtu 10",
       "dump: expected ID GROUP STYLE N FILE [FIELDS...], got 4 arguments"},
      {"", "dump d-1 all vtu 10 x_*.vtu",
       "dump: expected a dump ID of letters, digits and _, got 'd-1'"},
      {"", "dump d fluid vtu 10 x_*.vtu",
       "dump: expected an existing group (see group), got 'fluid'"},
      {"", "dump d all vtk 10 x_*.vtu", "dump: unknown dump style 'vtk' (did you mean 'vtu'?)"},
      {"", "dump d all atom 10 x.txt", "dump: unknown dump style 'atom'"},
      {"", "dump d all vtu 0 x_*.vtu",
       "dump: expected N, the steps between snapshots (a positive integer), got '0'"},
      {"", "dump d all custom 1e3 x.txt id",
       "dump: expected N, the steps between snapshots (a positive integer), got '1e3'"},
      {"", "dump d all vtu 3000000000 x_*.vtu",
       "dump: expected N, the steps between snapshots (a positive integer), got '3000000000'"},
      {"dump d all vtu 10 a_*.vtu", "dump d all custom 10 b.txt id",
       "dump: dump ID 'd' is already in use; undump it first"},
      // dump vtu
      {"", "dump d all vtu 10 x.vtu",
       "dump vtu: expected FILE ending in .vtu with one * for the step in its name (e.g. "
       "out/col_*.vtu), got 'x.vtu'"},
      {"", "dump d all vtu 10 x_*.vtk",
       "dump vtu: expected FILE ending in .vtu with one * for the step in its name (e.g. "
       "out/col_*.vtu), got 'x_*.vtk'"},
      {"", "dump d all vtu 10 out_*/x.vtu",
       "dump vtu: expected FILE ending in .vtu with one * for the step in its name (e.g. "
       "out/col_*.vtu), got 'out_*/x.vtu'"},
      {"", "dump d all vtu 10 x_*_*.vtu",
       "dump vtu: expected FILE ending in .vtu with one * for the step in its name (e.g. "
       "out/col_*.vtu), got 'x_*_*.vtu'"},
      {"", "dump d all vtu 10 x_*.vtu speed", "dump vtu: expected " + vtuFields + ", got 'speed'"},
      {"", "dump d all vtu 10 x_*.vtu c_nope",
       "dump vtu: no compute 'nope' (c_nope); define it first"},
      {"compute r all reduce max rho", "dump d all vtu 10 x_*.vtu c_r",
       "dump vtu: compute 'r' (c_r) gives one number, not one per particle"},
      // dump custom
      {"", "dump d all custom 10 d.txt",
       "dump custom: expected at least one field (id type x y z vx vy vz fx fy fz rho p e mass "
       "...), got nothing"},
      {"", "dump d all custom 10 d.txt id velocity",
       "dump custom: expected " + scalarFields + ", got 'velocity'"},
      {"", "dump d all custom 10 d_*_*.txt id",
       "dump custom: expected FILE, with at most one * (the step) in its name, got 'd_*_*.txt'"},
      {"", "dump d all custom 10 out*/d.txt id",
       "dump custom: expected FILE, with at most one * (the step) in its name, got 'out*/d.txt'"},
      // dump_modify
      {"", "dump_modify", "dump_modify: expected ID every N | first yes|no ..., got 0 arguments"},
      {"", "dump_modify nope every 10", "dump_modify: expected an existing dump ID, got 'nope'"},
      {"dump d all vtu 10 a_*.vtu", "dump_modify d",
       "dump_modify: expected ID every N | first yes|no ..., got 1 argument"},
      {"dump d all vtu 10 a_*.vtu", "dump_modify d every 0",
       "dump_modify: expected N, the steps between snapshots (a positive integer), got '0'"},
      {"dump d all vtu 10 a_*.vtu", "dump_modify d every",
       "dump_modify: expected N, the steps between snapshots (a positive integer), got nothing"},
      {"dump d all vtu 10 a_*.vtu", "dump_modify d sort id",
       "dump_modify: expected every or first, got 'sort'"},
      {"dump d all vtu 10 a_*.vtu", "dump_modify d first 1",
       "dump_modify: expected yes or no after first, got '1'"},
      // undump
      {"", "undump", "undump: expected ID, got 0 arguments"},
      {"", "undump nope", "undump: expected an existing dump ID, got 'nope'"},
      {"", "undump a b", "undump: expected ID, got 2 arguments (unexpected 'b')"},
      // write_dump
      {"", "write_dump all",
       "write_dump: expected GROUP vtu|custom FILE [FIELDS...], got 1 argument"},
      {"", "write_dump fluid vtu x.vtu",
       "write_dump: expected an existing group (see group), got 'fluid'"},
      {"", "write_dump all xyz x.xyz",
       "write_dump: expected a dump style (vtu or custom), got 'xyz'"},
      {"", "write_dump all vtu x.txt",
       "write_dump: expected FILE ending in .vtu, with at most one * (the step) in its name, got "
       "'x.txt'"},
      {"", "write_dump all vtu x_*_*.vtu",
       "write_dump: expected FILE ending in .vtu, with at most one * (the step) in its name, got "
       "'x_*_*.vtu'"},
      {"", "write_dump all vtu x.vtu temp", "write_dump: expected " + vtuFields + ", got 'temp'"},
      {"", "write_dump all custom x.txt",
       "write_dump: expected at least one field (id type x y z vx vy vz fx fy fz rho p e mass "
       "...), got nothing"},
      // compute
      {"", "compute", "compute: expected ID GROUP STYLE [ARGS...], got 0 arguments"},
      {"", "compute r all", "compute: expected ID GROUP STYLE [ARGS...], got 2 arguments"},
      {"", "compute r-1 all reduce max rho",
       "compute: expected a compute ID of letters, digits and _, got 'r-1'"},
      {"", "compute r fluid reduce max rho",
       "compute: expected an existing group (see group), got 'fluid'"},
      {"", "compute r all reduc max rho",
       "compute: unknown compute style 'reduc' (did you mean 'reduce'?)"},
      {"", "compute r all temp", "compute: unknown compute style 'temp'"},
      {"compute r all reduce max rho", "compute r all reduce min rho",
       "compute: compute ID 'r' is already in use; uncompute it first"},
      // compute reduce
      {"", "compute r all reduce max",
       "compute reduce: expected MODE INPUT (one input), got 1 argument"},
      {"", "compute r all reduce max rho p",
       "compute reduce: expected MODE INPUT (one input), got 3 arguments (unexpected 'p')"},
      {"", "compute r all reduce mean rho",
       "compute reduce: expected a mode (sum, min, max or ave), got 'mean'"},
      {"", "compute r all reduce max velocity",
       "compute reduce: expected " + scalarFields + ", got 'velocity'"},
      {"", "compute r all reduce max c_r", "compute reduce: no compute 'r' (c_r); define it first"},
      {"compute m all reduce max rho", "compute r all reduce max c_m",
       "compute reduce: compute 'm' (c_m) gives one number, not one per particle"},
      // per-particle computes
      {"", "compute p all sph/p/atom extra",
       "compute sph/p/atom: expected no arguments after sph/p/atom, got 1 argument (unexpected "
       "'extra')"},
      {"", "compute p all sph/rho/atom 1",
       "compute sph/rho/atom: expected no arguments after sph/rho/atom, got 1 argument "
       "(unexpected '1')"},
      {"", "compute p all sph/integrity/atom wendland",
       "compute sph/integrity/atom: expected no arguments after sph/integrity/atom, got 1 "
       "argument (unexpected 'wendland')"},
      {"", "compute e all sph/e/atom 1",
       "compute sph/e/atom: expected no arguments after sph/e/atom, got 1 argument "
       "(unexpected '1')"},
      {"", "compute k all ke/atom x",
       "compute ke/atom: expected no arguments after ke/atom, got 1 argument (unexpected 'x')"},
      {"", "compute k all ke x",
       "compute ke: expected no arguments after ke, got 1 argument (unexpected 'x')"},
      {"compute k all ke/atom", "thermo_style custom step c_k",
       "thermo_style: compute 'k' (c_k) is per-particle; reduce it to one number first "
       "(compute ID GROUP reduce max c_k)"},
      // uncompute
      {"", "uncompute", "uncompute: expected ID, got 0 arguments"},
      {"", "uncompute nope", "uncompute: expected an existing compute ID, got 'nope'"},
  };
  for (const auto& [setup, line, expected] : table) {
    TestSession t;
    INFO(line);
    if (!setup.empty()) REQUIRE_FALSE(t.run(setup + "\n"));
    CHECK(t.errorOf(line) == "ERROR: " + expected + " (in.test:1)");
  }
}

TEST_CASE("an output error points at the offending word", "[output]") {
  TestSession t;
  const auto error = t.run("dump movie all vtu 100 out/f_*.vtu velocity speed rho\n");
  REQUIRE(error);
  CHECK(error->substr(error->find('\n') + 1) ==
        "  dump movie all vtu 100 out/f_*.vtu velocity speed rho\n"
        "                                              ^^^^^");
}
