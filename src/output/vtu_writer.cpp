#include "output/vtu_writer.h"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/output_file.h"
#include "core/parent_folders.h"

namespace sph {

namespace fs = std::filesystem;

namespace {
// The VTK array for one VtuArray: Int64 for integer fields, Float64 otherwise.
vtkSmartPointer<vtkDataArray> makeArray(const VtuArray& a, size_t points) {
  const auto tuples = static_cast<vtkIdType>(points);
  if (a.integer) {
    auto array = vtkSmartPointer<vtkTypeInt64Array>::New();
    array->SetName(a.name.c_str());
    array->SetNumberOfComponents(a.components);
    array->SetNumberOfTuples(tuples);
    vtkTypeInt64* out = array->GetPointer(0);
    for (size_t k = 0; k < a.values.size(); ++k) {
      out[k] = static_cast<vtkTypeInt64>(std::llround(a.values[k]));
    }
    return array;
  }
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(a.name.c_str());
  array->SetNumberOfComponents(a.components);
  array->SetNumberOfTuples(tuples);
  std::copy(a.values.begin(), a.values.end(), array->GetPointer(0));
  return array;
}

vtkSmartPointer<vtkUnstructuredGrid> makeGrid(const VtuSnapshot& s) {
  const auto n = static_cast<vtkIdType>(s.points.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto* xyz = static_cast<double*>(points->GetVoidPointer(0));
  for (size_t i = 0; i < s.points.size(); ++i) {
    for (int d = 0; d < 3; ++d) xyz[3 * i + d] = s.points[i][d];
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);

  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  grid->SetCells(VTK_VERTEX, cells);
  for (const VtuArray& a : s.arrays) {
    if (a.components < 1 ||
        a.values.size() != s.points.size() * static_cast<size_t>(a.components)) {
      throw RunError(fmt::format("array '{}' has {} values for {} points", a.name, a.values.size(),
                                 s.points.size()));
    }
    grid->GetPointData()->AddArray(makeArray(a, s.points.size()));
  }
  auto time = vtkSmartPointer<vtkDoubleArray>::New();
  time->SetName("TimeValue");
  time->SetNumberOfTuples(1);
  time->SetValue(0, s.time);
  grid->GetFieldData()->AddArray(time);
  return grid;
}

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string jsonEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\', out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
    } else {
      out += c;
    }
  }
  return out;
}

// A time as the shortest text that reads back as the same double.
std::string timeText(double t) {
  return fmt::format("{}", t);
}
}  // namespace

void writeVtu(const std::string& path, const VtuSnapshot& snapshot) {
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  try {
    grid = makeGrid(snapshot);
  } catch (const RunError& e) {
    throw RunError(fmt::format("cannot write '{}': {}", path, e.what()));
  }
  auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);  // fastest zlib level: float data barely compresses more
  writer->SetHeaderTypeToUInt64();
  writer->SetWriteToOutputString(true);
  if (writer->Write() != 1) {
    throw RunError(fmt::format("cannot write '{}': VTK could not encode the grid", path));
  }
  writeOutputFile(path, writer->GetOutputString());
}

namespace {
std::string withoutVtu(const std::string& file) {
  const std::string extension = ".vtu";
  if (file.size() > extension.size() &&
      file.compare(file.size() - extension.size(), extension.size(), extension) == 0) {
    return file.substr(0, file.size() - extension.size());
  }
  return file;
}
}  // namespace

std::string vtuPieceFile(const std::string& file, int rank) {
  return fmt::format("{}_p{}.vtu", withoutVtu(file), rank);
}

std::string pvtuFile(const std::string& file) {
  return withoutVtu(file) + ".pvtu";
}

void writePvtu(const std::string& file, const VtuSnapshot& snapshot, int pieces) {
  // The layout of vtkXMLPUnstructuredGridWriter's files (VTK's XML formats document), with
  // the types writeVtu gives each array.
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <PUnstructuredGrid GhostLevel=\"0\">\n"
      "    <PPointData>\n";
  for (const VtuArray& a : snapshot.arrays) {
    out += fmt::format("      <PDataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\"/>\n",
                       a.integer ? "Int64" : "Float64", xmlEscape(a.name), a.components);
  }
  out +=
      "    </PPointData>\n"
      "    <PPoints>\n"
      "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
      "    </PPoints>\n";
  for (int r = 0; r < pieces; ++r) {
    const std::string piece = fs::path(vtuPieceFile(file, r)).filename().string();
    out += fmt::format("    <Piece Source=\"{}\"/>\n", xmlEscape(piece));
  }
  out += "  </PUnstructuredGrid>\n</VTKFile>\n";
  writeOutputFile(pvtuFile(file), out);
}

std::string vtuStepFile(const std::string& pattern, std::int64_t step) {
  const size_t star = pattern.find('*');
  if (star == std::string::npos) return pattern;
  return pattern.substr(0, star) + std::to_string(step) + pattern.substr(star + 1);
}

std::string vtuCollectionBase(const std::string& pattern) {
  const fs::path p(pattern);
  std::string name = p.filename().string();
  const size_t star = name.find('*');
  const size_t dot = name.rfind('.');
  if (dot != std::string::npos && (star == std::string::npos || dot > star)) name.resize(dot);
  if (star != std::string::npos && star < name.size()) name.erase(star, 1);
  while (!name.empty() && (name.back() == '_' || name.back() == '-' || name.back() == '.')) {
    name.pop_back();
  }
  if (name.empty()) name = "series";
  return (p.parent_path() / name).string();
}

VtuCollection::VtuCollection(std::string base) : base_(std::move(base)) {}

void VtuCollection::add(const std::string& file, double time) {
  const std::string name = fs::path(file).filename().string();
  bool found = false;
  for (Item& item : items_) {
    if (item.name == name) item.time = time, found = true;
  }
  if (!found) items_.push_back({name, time});
  writeFiles();
}

void VtuCollection::writeFiles() const {
  std::string pvd =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const Item& item : items_) {
    pvd += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                       timeText(item.time), xmlEscape(item.name));
  }
  pvd += "  </Collection>\n</VTKFile>\n";

  std::string series = "{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n";
  for (size_t k = 0; k < items_.size(); ++k) {
    series += fmt::format("    {{\"name\": \"{}\", \"time\": {}}}{}\n", jsonEscape(items_[k].name),
                          timeText(items_[k].time), k + 1 < items_.size() ? "," : "");
  }
  series += "  ]\n}\n";

  writeOutputFile(pvdPath(), pvd);
  writeOutputFile(seriesPath(), series);
}

}  // namespace sph
