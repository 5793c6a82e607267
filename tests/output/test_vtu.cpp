// VTU snapshots read back with VTK's own reader, the ParaView collections, the naming rule.
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <catch2/catch.hpp>

#include "commands/test_session.h"
#include "core/error.h"
#include "output/dump_vtu.h"
#include "output/vtu_writer.h"
#include "output_fixture.h"

using namespace sph;
using sph::test::TempDir;

namespace {
vtkSmartPointer<vtkUnstructuredGrid> readVtu(const std::string& path) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

// Three particles with every field distinct; the second is left out of group bit 2.
void threeParticles(System& s) {
  test::setBox(s, Vec3(0, 0, -0.5), Vec3(1, 1, 0.5));
  test::addParticle(s, {7, 1, Vec3(0.125, 0.25, 0.0), Vec3(1.5, -2.25, 0.0), Vec3(3, 4, 0), 0.001,
                        1000.5, 12.25, 3.5, -0.75, 1484.0});
  test::addParticle(s, {9, 2, Vec3(0.5, 0.75, 0.0), Vec3(0.1, 0.2, 0.0), Vec3(-1, 0.5, 0), 0.002,
                        999.25, -3.0, 0.0, 0.5, 1480.0});
  test::addParticle(s, {12, 3, Vec3(0.875, 0.0625, 0.0), Vec3(-0.3, 0.0, 0.0), Vec3(0, 0, 0), 0.003,
                        1001.0, 100.0, 7.0, 0.0, 1490.0});
  for (size_t i = 0; i < 3; ++i) s.particles.groupMask[i] = i == 1 ? 1u : 3u;
}
}  // namespace

TEST_CASE("a vtu snapshot reads back with every number, array and the time", "[output]") {
  TempDir dir;
  test::TestSession t;
  System& s = t.session().system();
  threeParticles(s);
  REQUIRE_FALSE(t.run("compute prho all sph/rho/atom\n"));
  s.step = 20;
  s.time = 0.000125;
  DumpVtuParams params;
  params.file = dir / "out/col_*.vtu";
  params.fields = {particleOutputField(*findParticleField("force")),
                   particleOutputField(*findParticleField("rho")),  // already a default
                   computeOutputField("prho")};
  DumpVtu dump("d", "all", 1u, 10, params);
  dump.write(s);

  const std::string file = dir / "out/col_20.vtu";
  REQUIRE(std::filesystem::exists(file));
  auto grid = readVtu(file);
  REQUIRE(grid->GetNumberOfPoints() == 3);
  REQUIRE(grid->GetNumberOfCells() == 3);
  for (vtkIdType i = 0; i < 3; ++i) {
    CHECK(grid->GetCellType(i) == VTK_VERTEX);
    double x[3];
    grid->GetPoint(i, x);
    for (int d = 0; d < 3; ++d) CHECK(x[d] == s.particles.x[i][d]);
  }
  vtkPointData* pd = grid->GetPointData();
  // The defaults in order, then force and c_prho (rho is not repeated).
  std::vector<std::string> names;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a) names.push_back(pd->GetArrayName(a));
  CHECK(names ==
        std::vector<std::string>{"id", "type", "mass", "velocity", "rho", "p", "force", "c_prho"});
  const Particles& P = s.particles;
  for (vtkIdType i = 0; i < 3; ++i) {
    const auto k = static_cast<size_t>(i);
    CHECK(pd->GetArray("id")->GetTuple1(i) == static_cast<double>(P.id[k]));
    CHECK(pd->GetArray("type")->GetTuple1(i) == P.type[k]);
    CHECK(pd->GetArray("mass")->GetTuple1(i) == P.mass[k]);
    CHECK(pd->GetArray("rho")->GetTuple1(i) == P.rho[k]);
    CHECK(pd->GetArray("p")->GetTuple1(i) == P.p[k]);
    CHECK(pd->GetArray("c_prho")->GetTuple1(i) == P.rho[k]);
    for (int c = 0; c < 3; ++c) {
      CHECK(pd->GetArray("velocity")->GetComponent(i, c) == P.v[k][c]);
      CHECK(pd->GetArray("force")->GetComponent(i, c) == P.f[k][c]);
    }
  }
  CHECK(pd->GetArray("id")->GetDataType() == VTK_TYPE_INT64);
  CHECK(pd->GetArray("velocity")->GetNumberOfComponents() == 3);
  CHECK(pd->GetArray("rho")->GetDataType() == VTK_DOUBLE);
  vtkDataArray* time = grid->GetFieldData()->GetArray("TimeValue");
  REQUIRE(time != nullptr);
  CHECK(time->GetNumberOfTuples() == 1);
  CHECK(time->GetTuple1(0) == 0.000125);

  const std::string text = test::readText(file);
  const std::string header = text.substr(0, text.find("<AppendedData"));
  CHECK(header.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
  CHECK(header.find("format=\"appended\"") != std::string::npos);
  CHECK(header.find("format=\"ascii\"") == std::string::npos);
  CHECK(text.find("<AppendedData encoding=\"raw\">") != std::string::npos);
  CHECK(header.find("type=\"UnstructuredGrid\"") != std::string::npos);
}

TEST_CASE("a vtu dump writes only its group's particles", "[output]") {
  TempDir dir;
  System s;
  threeParticles(s);
  DumpVtu dump("d", "g", 2u, 1, DumpVtuParams{dir / "g_*.vtu", {}, true});
  dump.write(s);
  auto grid = readVtu(dir / "g_0.vtu");
  REQUIRE(grid->GetNumberOfPoints() == 2);
  CHECK(grid->GetPointData()->GetArray("id")->GetTuple1(0) == 7);
  CHECK(grid->GetPointData()->GetArray("id")->GetTuple1(1) == 12);
  double x[3];
  grid->GetPoint(1, x);
  CHECK(x[0] == 0.875);
  CHECK(x[1] == 0.0625);
}

TEST_CASE("an empty group gives a valid vtu without points", "[output]") {
  TempDir dir;
  System s;
  threeParticles(s);
  DumpVtu dump("d", "none", 4u, 1, DumpVtuParams{dir / "e_*.vtu", {}, true});
  dump.write(s);
  auto grid = readVtu(dir / "e_0.vtu");
  CHECK(grid->GetNumberOfPoints() == 0);
  REQUIRE(grid->GetFieldData()->GetArray("TimeValue"));
}

TEST_CASE("the .pvd and .vtu.series list every written step with its time", "[output]") {
  TempDir dir;
  System s;
  threeParticles(s);
  DumpVtu dump("d", "all", 1u, 10, DumpVtuParams{dir / "out/col_*.vtu", {}, true});
  REQUIRE(dump.collection());
  CHECK(dump.collection()->pvdPath() == dir / "out/col.pvd");
  const std::vector<std::pair<std::int64_t, double>> steps = {{0, 0.0}, {10, 1e-05}, {20, 2.5e-05}};
  for (const auto& [step, time] : steps) {
    s.step = step, s.time = time;
    dump.write(s);
  }
  CHECK(test::readText(dir / "out/col.pvd") ==
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n"
        "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"col_0.vtu\"/>\n"
        "    <DataSet timestep=\"1e-05\" group=\"\" part=\"0\" file=\"col_10.vtu\"/>\n"
        "    <DataSet timestep=\"2.5e-05\" group=\"\" part=\"0\" file=\"col_20.vtu\"/>\n"
        "  </Collection>\n"
        "</VTKFile>\n");
  CHECK(test::readText(dir / "out/col.vtu.series") ==
        "{\n"
        "  \"file-series-version\": \"1.0\",\n"
        "  \"files\": [\n"
        "    {\"name\": \"col_0.vtu\", \"time\": 0},\n"
        "    {\"name\": \"col_10.vtu\", \"time\": 1e-05},\n"
        "    {\"name\": \"col_20.vtu\", \"time\": 2.5e-05}\n"
        "  ]\n"
        "}\n");
  // Every listed file exists and holds its time; no temporary files are left behind.
  for (const auto& [step, time] : steps) {
    auto grid = readVtu(dir / ("out/col_" + std::to_string(step) + ".vtu"));
    CHECK(grid->GetFieldData()->GetArray("TimeValue")->GetTuple1(0) == time);
  }
  for (const auto& f : std::filesystem::directory_iterator(dir.path() / "out")) {
    CHECK(f.path().extension() != ".tmp");
  }
  // Writing a step again replaces its entry instead of listing it twice.
  s.step = 10, s.time = 1.5e-05;
  dump.write(s);
  REQUIRE(dump.collection()->items().size() == 3);
  CHECK(dump.collection()->items()[1].name == "col_10.vtu");
  CHECK(dump.collection()->items()[1].time == 1.5e-05);
  CHECK(test::readText(dir / "out/col.vtu.series")
            .find("{\"name\": \"col_10.vtu\", \"time\": 1.5e-05}") != std::string::npos);
}

TEST_CASE("a write without a collection leaves no .pvd", "[output]") {
  TempDir dir;
  System s;
  threeParticles(s);
  DumpVtu dump("d", "all", 1u, 1, DumpVtuParams{dir / "one_*.vtu", {}, false});
  s.step = 5;
  dump.write(s);
  CHECK(std::filesystem::exists(dir / "one_5.vtu"));
  CHECK_FALSE(std::filesystem::exists(dir / "one.pvd"));
  CHECK_FALSE(std::filesystem::exists(dir / "one.vtu.series"));
}

TEST_CASE("collection names follow the naming rule", "[output]") {
  const std::vector<std::pair<std::string, std::string>> table = {
      {"out/col_*.vtu", "out/col"},  {"a-*.vtu", "a"},
      {"snap.*.vtu", "snap"},        {"x*.vtu", "x"},
      {"*.vtu", "series"},           {"out/*.vtu", "out/series"},
      {"run1/p*_t.vtu", "run1/p_t"}, {"data.v1_*", "data.v1"},
      {"a/b.c/d__*.vtu", "a/b.c/d"},
  };
  for (const auto& [pattern, base] : table) {
    INFO(pattern);
    CHECK(vtuCollectionBase(pattern) == base);
  }
  CHECK(vtuStepFile("out/col_*.vtu", 1200) == "out/col_1200.vtu");
  CHECK(vtuStepFile("snap.*.vtu", 0) == "snap.0.vtu");
  CHECK(vtuStepFile("fixed.vtu", 7) == "fixed.vtu");
}

TEST_CASE("missing parent folders are created", "[output]") {
  TempDir dir;
  System s;
  threeParticles(s);
  DumpVtu dump("d", "all", 1u, 1, DumpVtuParams{dir / "a/b/c/x_*.vtu", {}, true});
  dump.write(s);
  CHECK(std::filesystem::exists(dir / "a/b/c/x_0.vtu"));
  CHECK(std::filesystem::exists(dir / "a/b/c/x.pvd"));
  CHECK(std::filesystem::exists(dir / "a/b/c/x.vtu.series"));
}

TEST_CASE("a vtu that cannot be written is a RunError naming the dump and the file", "[output]") {
  TempDir dir;
  System s;
  threeParticles(s);
  {
    std::ofstream blocker(dir / "blocker");
    blocker << "a file, not a folder";
  }
  const std::string pattern = dir / "blocker/x_*.vtu";
  DumpVtu dump("movie", "all", 1u, 1, DumpVtuParams{pattern, {}, true});
  try {
    dump.write(s);
    FAIL("no error");
  } catch (const RunError& e) {
    const std::string message = e.what();
    CHECK(message.rfind("dump movie: cannot write '" + dir / "blocker/x_0.vtu" + "'", 0) == 0);
  }
}

TEST_CASE("a vtu dump of a compute that is gone is a RunError", "[output]") {
  TempDir dir;
  System s;
  threeParticles(s);
  DumpVtu dump("movie", "all", 1u, 1,
               DumpVtuParams{dir / "x_*.vtu", {computeOutputField("gone")}, true});
  CHECK_THROWS_WITH(dump.write(s), "dump movie: c_gone: compute 'gone' no longer exists");
  CHECK_FALSE(std::filesystem::exists(dir / "x_0.vtu"));
}
