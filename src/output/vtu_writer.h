#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "particles/particles.h"

namespace sph {

// One named point-data array of a VTU file: `components` values per point, interleaved.
struct VtuArray {
  std::string name;
  int components = 1;
  bool integer = false;  // written as Int64 (ids, types), else Float64
  std::vector<double> values;
};

// What one VTU file holds: the points (one VTK_VERTEX cell each), their arrays, and the
// simulation time as the field-data array "TimeValue".
struct VtuSnapshot {
  double time = 0.0;
  std::vector<Vec3> points;
  std::vector<VtuArray> arrays;
};

// Writes `snapshot` to `path` as a VTK XML unstructured grid (vtkXMLUnstructuredGridWriter):
// appended raw binary data compressed with zlib, Float64 points. Missing parent folders are
// created; the file is written under a temporary name and renamed, so a reader never sees a
// half-written file. Throws RunError "cannot write 'PATH': REASON".
void writeVtu(const std::string& path, const VtuSnapshot& snapshot);

// A decomposed run's VTU snapshot: each rank writes its own particles as one piece,
// FILE_pRANK.vtu beside FILE (FILE's ".vtu" dropped), and rank 0 writes FILE's .pvtu, which
// lists the pieces and the arrays they hold (`snapshot`'s, any rank's: all have the same
// arrays), for ParaView to read as one data set.
std::string vtuPieceFile(const std::string& file, int rank);
std::string pvtuFile(const std::string& file);
void writePvtu(const std::string& file, const VtuSnapshot& snapshot, int pieces);

// The file a VTU pattern gives at `step`: the first '*' replaced by the step number
// ("out/col_*.vtu" -> "out/col_100.vtu"); a pattern without '*' is returned unchanged.
std::string vtuStepFile(const std::string& pattern, std::int64_t step);

// The collection name beside a pattern's files, without extension: the '*' and the extension
// (a '.' after the '*') dropped, then a trailing '_', '-' or '.' trimmed:
// "out/col_*.vtu" -> "out/col", "a-*.vtu" -> "a", "snap.*.vtu" -> "snap", "x*.vtu" -> "x".
// A name that ends up empty ("*.vtu") becomes "series".
std::string vtuCollectionBase(const std::string& pattern);

// The ParaView collections of a VTU time series: BASE.pvd (a VTKFile of type Collection with
// one DataSet timestep="t" file="name" per file) and BASE.vtu.series (JSON
// {"file-series-version": "1.0", "files": [{"name": ..., "time": ...}]}). Both are rewritten
// (temporary file, then rename) after every add(), so ParaView can open the series during a
// run. File names are stored relative to the collection's folder (the files lie beside it).
class VtuCollection {
 public:
  struct Item {
    std::string name;  // relative to the collection's folder
    double time = 0.0;
  };

  explicit VtuCollection(std::string base);
  // Adds a written file (a path as written; it must lie in the collection's folder) at
  // `time`; a file already listed has its time replaced. Throws RunError.
  void add(const std::string& file, double time);

  std::string pvdPath() const { return base_ + ".pvd"; }
  std::string seriesPath() const { return base_ + ".vtu.series"; }
  const std::vector<Item>& items() const { return items_; }
  // Takes over the files listed by an earlier writer (read_restart) without writing.
  void restoreItems(std::vector<Item> items) { items_ = std::move(items); }

 private:
  void writeFiles() const;
  std::string base_;
  std::vector<Item> items_;
};

}  // namespace sph
