// scripts/dump2vtu: LAMMPS text dumps (here sph's dump custom, with the duplicated columns of
// LIGGGHTS's SPH tutorial) into .vtu files and a .pvd series, read back with VTK's own reader,
// which is ParaView's.
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>

#include "../shell/run_binary.h"
#include "commands/test_session.h"

using sph::test::TestSession;

TEST_CASE("scripts/dump2vtu turns LAMMPS text dumps into a series ParaView reads",
          "[output][lammps]") {
  sphtest::TempDir dir;
  TestSession t;
  REQUIRE_FALSE(t.run(
      "dimension 2\nboundary p f p\nregion box block 0 4 0 4 -0.5 0.5 units box\n"
      "create_box 2 box\ncreate_atoms 1 single 0.5 0.5 0 units box\n"
      "create_atoms 2 single 1.25 0.75 0 units box\ncreate_atoms 1 single 3.9 2.5 0 units box\n"
      "mass * 0.25\nset atom 1 density 1000.5 vx 0.5 vy -0.25\nset atom 2 density 999.25 vx 0.1\n"
      "set atom 3 density 1000 vx 1.5\n"
      "pair_style sph wendland 0.3\npair_coeff * *\nfix 1 all nve/sph\n"
      "fix p all sph/pressure Tait 1e5 1000 7\ntimestep 0.1\n"
      "dump d all custom 1 " +
      dir.file("dump*.sph") + " id type type x y z ix iy iz vx vy vz q q density\nrun 2\n"));
  const sphtest::RunResult r =
      sphtest::runProgram("python3", {SPH_SOURCE_DIR "/scripts/dump2vtu", dir.file("dump0.sph"),
                                      dir.file("dump1.sph"), dir.file("dump2.sph")});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  // The series lists the snapshots by step.
  const std::string pvd = dir.read("dump.pvd");
  for (int step : {0, 1, 2}) {
    CHECK(pvd.find("timestep=\"" + std::to_string(step) + "\" part=\"0\" file=\"dump" +
                   std::to_string(step) + ".vtu\"") != std::string::npos);
  }
  // The last snapshot is the state at the end of the run.
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(dir.file("dump2.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  const sph::Particles& P = t.session().system().particles;
  REQUIRE(grid->GetNumberOfPoints() == static_cast<vtkIdType>(P.owned()));
  CHECK(grid->GetNumberOfCells() == grid->GetNumberOfPoints());
  vtkPointData* data = grid->GetPointData();
  // One array per quantity: the repeated columns once, v and image as vectors.
  CHECK(data->GetNumberOfArrays() == 6);
  vtkDataArray* id = data->GetArray("id");
  vtkDataArray* type = data->GetArray("type");
  vtkDataArray* v = data->GetArray("v");
  vtkDataArray* image = data->GetArray("image");
  vtkDataArray* q = data->GetArray("q");
  vtkDataArray* density = data->GetArray("density");
  REQUIRE((id && type && v && image && q && density));
  CHECK(v->GetNumberOfComponents() == 3);
  CHECK(image->GetNumberOfComponents() == 3);
  for (vtkIdType k = 0; k < grid->GetNumberOfPoints(); ++k) {
    size_t i = 0;
    while (i < P.owned() && P.id[i] != static_cast<std::int64_t>(id->GetTuple1(k))) ++i;
    REQUIRE(i < P.owned());
    double x[3];
    grid->GetPoint(k, x);
    CHECK(x[0] == P.x[i][0]);
    CHECK(x[1] == P.x[i][1]);
    CHECK(type->GetTuple1(k) == P.type[i]);
    CHECK(v->GetComponent(k, 0) == P.v[i][0]);
    CHECK(v->GetComponent(k, 1) == P.v[i][1]);
    CHECK(image->GetComponent(k, 0) == P.image[0][i]);
    CHECK(q->GetTuple1(k) == P.p[i]);
    CHECK(density->GetTuple1(k) == P.rho[i]);
  }
  // The particle at x = 3.9 moved through the periodic x face: x wrapped, image 1.
  bool wrapped = false;
  for (size_t i = 0; i < P.owned(); ++i) wrapped |= P.image[0][i] == 1;
  CHECK(wrapped);
}
