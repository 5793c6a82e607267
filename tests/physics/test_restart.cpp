// Restart files: a run of 2N steps equals N steps, write_restart, read_restart in a fresh
// session (or a new process) and N more, bit for bit, with every pair term, δ-SPH, dt/sph,
// kernel-sum densities and periodic boxes; restart N FILE during a run likewise; outputs
// continue their files; damaged files are refused and change nothing.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>

#include "../commands/test_session.h"
#include "../shell/run_binary.h"
#include "app/restart_file.h"
#include "app/state_description.h"
#include "io/binary_stream.h"
#include "io/restart_format.h"
#include "run/run_state_digest.h"
#include "state/config_journal.h"

using namespace sph;
using sph::test::TestSession;
using sphtest::TempDir;

namespace {
// A 20 x 20 patch of water in 2D, made with commands only (restart files replay the commands
// that built the scene); sceneScript adds a swirling velocity field and internal energy.
std::string patch(bool periodic) {
  return fmt::format(
      "dimension 2\nunits si\natom_style sph\nboundary {0} {0} p\nlattice sq 0.001 origin 0.5 "
      "0.5 0\nregion box block {1} -0.5 0.5\ncreate_box 1 box\n"
      "region fluid block 0 20 0 20 INF INF\ncreate_atoms 1 region fluid\n",
      periodic ? "p" : "f", periodic ? "0 20 0 20" : "-40 60 -40 60");
}

struct Scene {
  const char* name;
  bool periodic;
  const char* commands;
};

const Scene kScenes[] = {
    {"all pair terms, delta-SPH, gravity", false,
     "pair_style sph wendland 0.0013 artVisc 0.1 0.2 20 1.69e-8 tensCorr 0.2 0.001 "
     "laminarVisc 1e-4\nfix eos all sph/pressure Tait 5.7e4 1000 7 -100\n"
     "fix rho all sph/density/continuity\nfix d all sph/density/diffusion 0.1\n"
     "fix nve all nve/sph\nfix g all gravity 9.81 vector 0 -1 0\ntimestep 1e-5\n"},
    {"periodic box, dt/sph, cubic spline", true,
     "pair_style sph cubicspline 0.0013 artVisc 0.1 0 20 1.69e-8\n"
     "fix eos all sph/pressure Tait 5.7e4 1000 7\nfix rho all sph/density/continuity\n"
     "fix nve all nve/sph\nfix dt all dt/sph 0.2\ntimestep 1e-5\n"},
    {"summation density every 3 steps (the index list)", false,
     "pair_style sph wendland 0.0013 artVisc 0.1 0 20 1.69e-8\n"
     "fix eos all sph/pressure Tait 5.7e4 1000 7\nfix sum all sph/density/summation every 3\n"
     "fix nve all nve/sph\nfix g all gravity 9.81 vector 0 -1 0\ntimestep 1e-5\n"},
    {"Shepard's filter every 4 steps, ideal gas energy", false,
     "pair_style sph cubicspline 0.0013 artVisc 1 1 20 1.69e-8\n"
     "fix eos all sph/pressure idealgas 1.4\nfix rho all sph/density/continuity\n"
     "fix shep all sph/density/corr shepard every 4\nfix nve all nve/sph\ntimestep 1e-6\n"},
};

std::string sceneScript(const Scene& scene) {
  return patch(scene.periodic) + scene.commands +
         "pair_coeff * *\nset group all mass auto 1000\nset group all e 2.5e5\n"
         "variable u atom \"0.5*sin(2*PI*y/0.02)\"\nvariable w atom \"0.5*cos(2*PI*x/0.02)\"\n"
         "velocity all set v_u v_w 0\nthermo 10\n";
}

// What must come out equal: the digest of everything the next step reads (particles in
// memory order with every persistent field, box, step, dt, styles, fixes) and the time.
struct Outcome {
  std::uint64_t digest = 0;
  std::int64_t step = 0;
  double time = 0.0;
  bool operator==(const Outcome&) const = default;
};

Outcome outcome(const System& s) {
  return {runStateDigest(s), s.step, s.time};
}

Outcome runScript(TestSession& t, const std::string& script, std::string* output = nullptr) {
  const auto error = t.run(script);
  const std::string text = t.output();
  INFO(text);
  REQUIRE_FALSE(error);
  if (output) *output = text;
  return outcome(t.session().system());
}

std::string stateOf(TestSession& t) {
  return describeState(t.session().system(), t.session().variables());
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Runs script in a fresh session, ends it with write_restart dir/name and returns the file.
std::string restartAfter(const std::string& script, const TempDir& dir, const std::string& name) {
  TestSession writer;
  runScript(writer, script + "write_restart " + dir.file(name) + "\n");
  return dir.read(name);
}

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}
}  // namespace

TEST_CASE("restart: run 2N equals run N, write_restart, read_restart in a new session, run N",
          "[restart]") {
  TempDir dir;
  for (const Scene& scene : kScenes) {
    INFO(scene.name);
    TestSession once;
    const Outcome whole = runScript(once, sceneScript(scene) + "run 40\n");
    REQUIRE(whole.step == 40);

    const std::string file = dir.file("state.restart");
    TestSession first;
    const Outcome half =
        runScript(first, sceneScript(scene) + "run 20\nwrite_restart " + file + "\n");
    REQUIRE(half.step == 20);
    TestSession second;
    std::string output;
    const Outcome restarted = runScript(second, "read_restart " + file + "\n", &output);
    CHECK(restarted == half);  // the state read back is the state written
    CHECK(count(output, "Read restart file") == 1);
    CHECK(runScript(second, "run 20\n", &output) == whole);
    CHECK(count(output, "continues the last run") == 1);
  }
}

TEST_CASE("restart: restart N FILE during a run continues from any of its files", "[restart]") {
  TempDir dir;
  for (const Scene& scene : kScenes) {
    INFO(scene.name);
    TestSession once;
    const Outcome whole = runScript(once, sceneScript(scene) + "run 40\n");
    TestSession writer;
    runScript(writer, sceneScript(scene) + "restart 15 " + dir.file("s.*.restart") + "\nrun 40\n");
    CHECK(outcome(writer.session().system()) == whole);  // writing them changes nothing
    for (int step : {15, 30}) {
      INFO("from step " << step);
      REQUIRE(std::filesystem::exists(dir.file(fmt::format("s.{}.restart", step))));
      TestSession reader;
      runScript(reader,
                fmt::format("read_restart {}\n", dir.file(fmt::format("s.{}.restart", step))));
      CHECK(runScript(reader, fmt::format("run {}\n", 40 - step)) == whole);
    }
    // '*' reads the newest.
    TestSession newest;
    std::string output;
    runScript(newest, "read_restart " + dir.file("s.*.restart") + "\n", &output);
    CHECK(newest.session().system().step == 30);
    CHECK(count(output, "s.30.restart") == 1);
  }
}

TEST_CASE("restart: two files are written in turn", "[restart]") {
  TempDir dir;
  const std::string a = dir.file("a.restart"), b = dir.file("b.restart");
  TestSession writer;
  runScript(writer, sceneScript(kScenes[0]) + "restart 10 " + a + " " + b + "\nrun 30\n");
  TestSession fromA, fromB;
  runScript(fromA, "read_restart " + a + "\n");
  runScript(fromB, "read_restart " + b + "\n");
  CHECK(fromA.session().system().step == 30);
  CHECK(fromB.session().system().step == 20);
  // The file read from A writes B next, so A's state survives the next write.
  runScript(fromA, "run 10\n");
  TestSession again;
  runScript(again, "read_restart " + b + "\n");
  CHECK(again.session().system().step == 40);
  CHECK(dir.read("a.restart").size() > 0);
}

TEST_CASE("restart: outputs continue their files as one run would have written them", "[restart]") {
  TempDir whole, split;
  const std::string outputs =
      "fix p all print 10 \"step $(step) rhomax $(rhomax:%.12g)\" file print.txt\n"
      "dump d all vtu 10 snap_*.vtu\ndump c all custom 20 frames.txt id x y vx vy rho\n";
  const std::string script = sceneScript(kScenes[0]) + outputs;
  // Files are named relative to the folder sph runs in: run each part in its own folder.
  for (const auto& [folder, parts] :
       std::vector<std::pair<const TempDir*, std::vector<std::string>>>{
           {&whole, {script + "run 40\n"}},
           {&split,
            {script + "run 20\nwrite_restart state.restart\n",
             "read_restart state.restart\nrun 20\n"}}}) {
    for (const std::string& part : parts) {
      const auto r = sphtest::runSph({}, part, folder->path());
      INFO(r.out << r.err);
      REQUIRE(r.status == 0);
    }
  }
  for (const char* name : {"print.txt", "snap.pvd", "snap.vtu.series", "frames.txt"}) {
    INFO(name);
    CHECK(split.read(name) == whole.read(name));
  }
  CHECK(count(split.read("print.txt"), "step ") == 5);  // 0 10 20 30 40, each once
  CHECK(count(split.read("snap.pvd"), "<DataSet") == 5);
}

TEST_CASE("restart: a new process continues the run bit for bit", "[restart]") {
  TempDir dir;
  const std::string script = sceneScript(kScenes[1]);
  const std::string finish = "write_dump all custom final.txt id x y vx vy rho e\n";
  const auto run = [&](const std::string& input) {
    const auto r = sphtest::runSph({}, input, dir.path());
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    return r.out;
  };
  run(script + "run 30\n" + finish);
  const std::string whole = dir.read("final.txt");
  run(script + "run 12\nwrite_restart state.restart\n");
  const std::string out = run("read_restart state.restart\nrun 18\n" + finish);
  CHECK(count(out, "continues the last run") == 1);
  CHECK(dir.read("final.txt") == whole);
}

TEST_CASE("restart: variables come back unless defined already", "[restart]") {
  TempDir dir;
  const std::string file = dir.file("v.restart");
  restartAfter(sceneScript(kScenes[0]) +
                   "variable n index 7\nvariable k loop 3\nnext k\nvariable half equal "
                   "step/2\nvariable name string water\nrun 4\n",
               dir, "v.restart");
  TestSession reader;
  std::string output;
  runScript(reader, "variable n index 99\nread_restart " + file + "\n", &output);
  CHECK(count(output, "kept their values: n") == 1);
  runScript(reader, "print \"${n} ${k} ${half} ${name}\"\n", &output);
  CHECK(output.find("99 2 2 water") != std::string::npos);
}

TEST_CASE("restart: read_restart refuses damaged and foreign files and changes nothing",
          "[restart]") {
  TempDir dir;
  const std::string good = dir.file("good.restart");
  const std::string bytes = restartAfter(sceneScript(kScenes[0]) + "run 3\n", dir, "good.restart");
  REQUIRE(bytes.size() > 1000);
  const std::string bad = dir.file("bad.restart");

  const auto errorReading = [&](const std::string& content) {
    writeFile(bad, content);
    TestSession t;
    const auto before = stateOf(t);
    std::string error = t.errorOf("read_restart " + bad);
    const std::string where = " (in.test:1)";
    CHECK(error.ends_with(where));
    if (error.ends_with(where)) error.resize(error.size() - where.size());
    CHECK(stateOf(t) == before);
    return error;
  };
  const std::string prefix = "ERROR: read_restart: '" + bad + "' ";
  CHECK(errorReading("units si\n") ==
        prefix + "is not an sph restart file (expected it to start with SPHRSTRT)");
  CHECK(errorReading(bytes.substr(0, 20)) ==
        prefix + "is truncated: 20 bytes, shorter than the 28-byte header");
  CHECK(errorReading(bytes.substr(0, bytes.size() - 1))
            .starts_with(prefix + "is truncated: its header announces"));
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  CHECK(errorReading(flipped) == prefix + "is corrupt: its checksum does not match its contents");
  std::string version = bytes;
  version[8] = 2;
  CHECK(errorReading(version).starts_with(prefix + "has restart format version 2; this sph"));
  CHECK(errorReading(bytes + "x") ==
        prefix + fmt::format("is corrupt: 1 byte follows the {} bytes of state its header "
                             "announces",
                             bytes.size() - 28));
  TestSession t;
  CHECK(t.errorOf("read_restart " + dir.file("missing.restart")) ==
        "ERROR: read_restart: cannot open '" + dir.file("missing.restart") +
            "': No such file or directory (in.test:1)");
  // A box exists already.
  TestSession withBox;
  runScript(withBox, sceneScript(kScenes[0]));
  const auto before = stateOf(withBox);
  CHECK(
      withBox.errorOf("read_restart " + good)
          .starts_with(
              "ERROR: read_restart: expected no box yet (read_restart starts the scene), got one"));
  CHECK(stateOf(withBox) == before);
}

TEST_CASE("restart: damage behind a valid checksum is an error, never a crash", "[restart]") {
  // Byte flips and cuts with the checksum recomputed reach the decoder and the replay: each
  // either reads (a changed number) or fails with one read_restart error, leaving the state.
  TempDir dir;
  const std::string bytes = restartAfter(
      sceneScript(kScenes[1]) + "variable x equal 2*step\ndump d all vtu 2 snap_*.vtu\nrun 2\n",
      dir, "good.restart");
  const std::string payload = bytes.substr(28);
  const auto withPayload = [&](const std::string& p) {
    BinaryWriter header;
    header.u32(kRestartFormatVersion), header.u64(p.size()), header.u64(byteChecksum(p));
    return std::string("SPHRSTRT") + header.bytes() + p;
  };
  std::mt19937 random(12345);
  size_t refused = 0, read = 0;
  const std::string bad = dir.file("bad.restart");
  for (int trial = 0; trial < 300; ++trial) {
    std::string p = payload;
    if (trial % 3 == 0) {
      p.resize(random() % p.size());
    } else {
      for (int k = 0; k < 1 + trial % 4; ++k) {
        // Most of the payload is particles; aim half the flips at the first 2 kB (journal,
        // scene header).
        const size_t at =
            (k % 2 == 0 ? random() % std::min<size_t>(2048, p.size()) : random() % p.size());
        p[at] = static_cast<char>(p[at] ^ (1u << (random() % 8)));
      }
    }
    writeFile(bad, withPayload(p));
    TestSession t;
    const auto before = stateOf(t);
    const auto error = t.run("read_restart " + bad + "\n");
    if (error) {
      ++refused;
      INFO(*error);
      CHECK(error->starts_with("ERROR: read_restart: '" + bad + "' "));
      CHECK(stateOf(t) == before);
    } else {
      ++read;
    }
  }
  CHECK(refused > 100);
  CHECK(read + refused == 300);
}

TEST_CASE("restart: every command has a restart role", "[restart]") {
  for (const Entry* e : commandRegistry().entries(EntryKind::Command)) {
    INFO(e->name);
    CHECK(e->restart.has_value());
  }
}

TEST_CASE("restart: the journal keeps only the definitions still in force", "[restart]") {
  ConfigJournal j;
  j.record({"fix", "1", "all", "nve/sph"}, RestartRole::Replayed);
  j.record({"compute", "c", "all", "sph/rho/atom"}, RestartRole::Replayed);
  j.record({"dump", "d", "all", "vtu", "10", "a_*.vtu"}, RestartRole::Replayed);
  j.record({"dump_modify", "d", "every", "5"}, RestartRole::Replayed);
  j.record({"create_atoms", "1", "box"}, RestartRole::InScene);  // the scene holds its particles
  j.record({"unfix", "1"}, RestartRole::Replayed);
  j.record({"undump", "d"}, RestartRole::Replayed);
  REQUIRE(j.entries().size() == 1);
  CHECK(j.entries()[0][0] == "compute");
  j.record({"uncompute", "c"}, RestartRole::Replayed);
  CHECK(j.entries().empty());
}
