// The engine's layers point one way: a file under src/LAYER/ includes only headers of its own
// layer or of the layers below it, and never commands/ (which sits on top of src/).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {
// Bottom to top; folders on one line are one layer. app/ and shell/ are the top together:
// the session owns its interpreter, and the interpreter runs commands in the session.
const std::vector<std::vector<std::string>> kLayers = {
    {"core"},          // errors, log, expressions, variables, files, MPI communicator
    {"particles"},     // the particle store
    {"domain"},        // box, lattices, regions
    {"neighbor"},      // cell grid, ghosts, cluster pairs, neighbour lists
    {"io"},            // data files, binary streams, the restart format
    {"parallel"},      // decomposition, migration, halo, load balance
    {"sph"},           // kernels, equations of state, the pair loop
    {"state"},         // what fixes, outputs and the run loop share: System
    {"fixes"},         // fixes
    {"output"},        // thermo, dumps, computes
    {"run"},           // the Verlet loop
    {"shell", "app"},  // the interpreter, the session, the program
};

int layerOf(const std::string& folder) {
  for (size_t k = 0; k < kLayers.size(); ++k) {
    for (const auto& name : kLayers[k]) {
      if (name == folder) return static_cast<int>(k);
    }
  }
  return -1;
}

std::string below(int layer) {
  std::string out;
  for (int k = 0; k <= layer; ++k) {
    for (const auto& name : kLayers[static_cast<size_t>(k)]) out += (out.empty() ? "" : " ") + name;
  }
  return out;
}
}  // namespace

TEST_CASE("layers: src/ includes only its own layer and those below, never commands/", "[layers]") {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(SPH_SOURCE_DIR) / "src";
  size_t files = 0, includes = 0;
  std::vector<std::string> violations;
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    const auto ext = entry.path().extension();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
    const std::string relative = fs::relative(entry.path(), src).generic_string();
    const std::string folder = relative.substr(0, relative.find('/'));
    const int layer = layerOf(folder);
    if (layer < 0) {
      violations.push_back("src/" + relative + " is in no layer");
      continue;
    }
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("#include \"", 0) != 0) continue;
      const std::string header = line.substr(10, line.find('"', 10) - 10);
      const size_t slash = header.find('/');
      if (slash == std::string::npos) continue;
      ++includes;
      const std::string target = header.substr(0, slash);
      const int targetLayer = layerOf(target);
      if (targetLayer < 0 || targetLayer > layer) {
        violations.push_back("src/" + relative + " includes " + header + " (" + folder +
                             " may include " + below(layer) + ")");
      }
    }
  }
  std::ostringstream report;
  for (const auto& v : violations) report << v << "\n";
  INFO(report.str());
  CHECK(violations.empty());
  CHECK(files > 100);
  CHECK(includes > 300);
}
