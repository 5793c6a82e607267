#include "io/data_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/interrupt.h"
#include "core/memory_budget.h"
#include "core/output_file.h"
#include "core/parse_number.h"
#include "core/path_policy.h"

namespace sph {

namespace {
std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// One line of the file: its words before any '#', and the words of the comment after it.
struct Line {
  int number = 0;
  std::vector<std::string> words, comment;
};

const char* const kSections[] = {
    "Atoms",        "Masses",          "Velocities",  "Bonds",           "Angles",
    "Dihedrals",    "Impropers",       "Pair Coeffs", "PairIJ Coeffs",   "Bond Coeffs",
    "Angle Coeffs", "Dihedral Coeffs", "Ellipsoids",  "Improper Coeffs", "Atom Type Labels"};

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

bool isSection(const Line& line) {
  const std::string name = joined(line.words);
  for (const char* s : kSections) {
    if (name == s) return true;
  }
  return false;
}

// Parses the lines of one data file into DataFileContents; every error names the line.
class Reader {
 public:
  Reader(std::string path, std::vector<Line> lines)
      : path_(std::move(path)), lines_(std::move(lines)) {}

  DataFileContents read(std::string title);

 private:
  [[noreturn]] void fail(const Line& line, const std::string& message) const {
    throw DataFileError(fmt::format("{}:{}: {}", path_, line.number, message));
  }
  double real(const Line& line, size_t i, const char* what) const {
    const auto value = parseReal(line.words[i]);
    if (!value) fail(line, fmt::format("expected {}, got '{}'", what, line.words[i]));
    return *value;
  }
  std::int64_t integer(const Line& line, size_t i, const char* what) const {
    const auto value = parseInteger(line.words[i]);
    if (!value) fail(line, fmt::format("expected {}, got '{}'", what, line.words[i]));
    return *value;
  }
  int type(const Line& line, size_t i) const {
    const std::int64_t t = integer(line, i, "an atom type");
    if (t < 1 || t > contents_.ntypes) {
      fail(line, fmt::format("expected an atom type from 1 to {}, got '{}'", contents_.ntypes,
                             line.words[i]));
    }
    return static_cast<int>(t);
  }

  void header(const Line& line);
  // The next `count` entry lines after the section keyword at lines_[pos_ - 1].
  std::vector<const Line*> entries(const Line& section, std::int64_t count);
  void masses(const Line& section);
  void atoms(const Line& section);
  void velocities(const Line& section);

  std::string path_;
  std::vector<Line> lines_;
  size_t pos_ = 0;
  DataFileContents contents_;
  std::optional<std::int64_t> atoms_;
  // Per particle: the line, the mass of a "# mass M" comment (< 0: none), LAMMPS's ESPH and CV
  // (per particle) and sph's own e and cv where a "# ... e E cv C" comment gives them exactly.
  struct AtomLine {
    const Line* line;
    double mass, E, CV;
    std::optional<double> e, cv;
  };
  std::vector<AtomLine> atomLines_;
  std::map<std::int64_t, size_t> index_;
};

void Reader::header(const Line& line) {
  const auto& w = line.words;
  const auto count = [&](const char* what) {
    const std::int64_t n = integer(line, 0, what);
    if (n < 0) fail(line, fmt::format("expected {}, got '{}'", what, w[0]));
    return n;
  };
  static const char* const axes[] = {"x", "y", "z"};
  if (w.size() == 2 && w[1] == "atoms") {
    atoms_ = count("a number of atoms (>= 0)");
  } else if (w.size() == 3 && w[1] == "atom" && w[2] == "types") {
    const std::int64_t n = count("a number of atom types (>= 1)");
    if (n < 1 || n > 1000000)
      fail(line, fmt::format("expected 1 to 1000000 atom types, got {}", n));
    contents_.ntypes = static_cast<int>(n);
  } else if (w.size() == 4 && w[2].size() == 3 && w[3].size() == 3 && w[2].substr(1) == "lo" &&
             w[3].substr(1) == "hi" && w[2][0] == w[3][0] && w[2][0] >= 'x' && w[2][0] <= 'z') {
    const int d = w[2][0] - 'x';
    contents_.lo[d] = real(line, 0, "a number (the lower box bound)");
    contents_.hi[d] = real(line, 1, "a number (the upper box bound)");
    if (!(contents_.lo[d] < contents_.hi[d])) {
      fail(line, fmt::format("expected {}lo < {}hi, got {} {}", axes[d], axes[d], w[0], w[1]));
    }
  } else if (w.size() == 6 && w[3] == "xy" && w[4] == "xz" && w[5] == "yz") {
    for (size_t i = 0; i < 3; ++i) {
      if (real(line, i, "a tilt factor") != 0.0) {
        fail(line, "triclinic boxes (non-zero xy xz yz) are not supported");
      }
    }
  } else if ((w.size() == 2 && (w[1] == "bonds" || w[1] == "angles" || w[1] == "dihedrals" ||
                                w[1] == "impropers")) ||
             (w.size() == 3 && w[2] == "types" &&
              (w[1] == "bond" || w[1] == "angle" || w[1] == "dihedral" || w[1] == "improper"))) {
    if (count("a count") != 0) {
      fail(line, fmt::format("'{}' is not supported by atom_style sph (only 0 is)", joined(w)));
    }
  } else {
    fail(line, fmt::format("unknown header line '{}'", joined(w)));
  }
}

std::vector<const Line*> Reader::entries(const Line& section, std::int64_t count) {
  std::vector<const Line*> out;
  while (static_cast<std::int64_t>(out.size()) < count) {
    if (pos_ >= lines_.size() || isSection(lines_[pos_])) {
      fail(section, fmt::format("expected {} entries in the {} section, found {}", count,
                                joined(section.words), out.size()));
    }
    out.push_back(&lines_[pos_++]);
  }
  return out;
}

void Reader::masses(const Line& section) {
  std::vector<bool> seen(static_cast<size_t>(contents_.ntypes) + 1, false);
  for (const Line* line : entries(section, contents_.ntypes)) {
    if (line->words.size() != 2) {
      fail(*line,
           fmt::format("expected TYPE MASS in the Masses section, got '{}'", joined(line->words)));
    }
    const int t = type(*line, 0);
    const double m = real(*line, 1, "a positive mass");
    if (!(m > 0.0)) fail(*line, fmt::format("expected a positive mass, got '{}'", line->words[1]));
    if (seen[t]) fail(*line, fmt::format("type {} given twice in the Masses section", t));
    seen[t] = true;
    contents_.typeMass[t] = m;
  }
}

void Reader::atoms(const Line& section) {
  if (!section.comment.empty() && section.comment[0] != "sph") {
    fail(section,
         fmt::format("expected 'Atoms # sph', got the atom style '{}'", section.comment[0]));
  }
  Particles& P = contents_.particles;
  for (const Line* line : entries(section, *atoms_)) {
    const auto& w = line->words;
    if (w.size() != 8 && w.size() != 11) {
      fail(*line, fmt::format("expected ID TYPE RHO ESPH CV X Y Z [IX IY IZ] (8 or 11 values), "
                              "got {} values",
                              w.size()));
    }
    const std::int64_t id = integer(*line, 0, "a positive atom ID");
    if (id < 1) fail(*line, fmt::format("expected a positive atom ID, got '{}'", w[0]));
    const int t = type(*line, 1);
    const double rho = real(*line, 2, "a number (rho)");
    const double e = real(*line, 3, "a number (esph)");
    const double cv = real(*line, 4, "a number (cv)");
    const Vec3 x(real(*line, 5, "a number (x)"), real(*line, 6, "a number (y)"),
                 real(*line, 7, "a number (z)"));
    std::int64_t image[3] = {0, 0, 0};
    for (size_t i = 8; i < w.size(); ++i) image[i - 8] = integer(*line, i, "an integer image flag");
    AtomLine entry{line, -1.0, e, cv, std::nullopt, std::nullopt};
    // sph's own trailing comment (write_data): "# mass M e E cv C", any of them, in any order.
    const auto& c = line->comment;
    const auto isKey = [](const std::string& k) { return k == "mass" || k == "e" || k == "cv"; };
    for (size_t k = 0; !c.empty() && isKey(c[0]) && k < c.size(); k += 2) {
      if (!isKey(c[k]) || k + 1 >= c.size()) {
        fail(*line, fmt::format("expected '# mass M', 'e E' or 'cv C' pairs after the values, "
                                "got '{}'",
                                joined(c)));
      }
      const auto v = parseReal(c[k + 1]);
      if (c[k] == "mass") {
        if (!v || !(*v >= 0.0)) {
          fail(*line, fmt::format("expected a mass >= 0 after '# mass', got '{}'", c[k + 1]));
        }
        entry.mass = *v;
      } else {
        if (!v || !std::isfinite(*v)) {
          fail(*line, fmt::format("expected a number after '{}', got '{}'", c[k], c[k + 1]));
        }
        (c[k] == "e" ? entry.e : entry.cv) = *v;
      }
    }
    if (!index_.emplace(id, P.owned()).second) {
      fail(*line, fmt::format("atom ID {} given twice", id));
    }
    const size_t i = P.addOwned(id, t, x, 0.0, rho);
    for (size_t d = 0; d < 3; ++d) P.image[d][i] = static_cast<std::int32_t>(image[d]);
    atomLines_.push_back(entry);
  }
}

void Reader::velocities(const Line& section) {
  Particles& P = contents_.particles;
  for (const Line* line : entries(section, *atoms_)) {
    if (line->words.size() != 4) {
      fail(*line, fmt::format("expected ID VX VY VZ in the Velocities section, got '{}'",
                              joined(line->words)));
    }
    const std::int64_t id = integer(*line, 0, "an atom ID");
    const auto it = index_.find(id);
    if (it == index_.end()) fail(*line, fmt::format("no atom with ID {} in Atoms", id));
    P.v[it->second] = Vec3(real(*line, 1, "a number (vx)"), real(*line, 2, "a number (vy)"),
                           real(*line, 3, "a number (vz)"));
    P.vHalf[it->second] = P.v[it->second];
  }
}

DataFileContents Reader::read(std::string title) {
  contents_.title = std::move(title);
  contents_.lo = Vec3::Constant(-0.5), contents_.hi = Vec3::Constant(0.5);  // LAMMPS's default
  while (pos_ < lines_.size() && !isSection(lines_[pos_])) header(lines_[pos_++]);
  const Line end{lines_.empty() ? 1 : lines_.back().number, {}, {}};
  if (!atoms_) fail(pos_ < lines_.size() ? lines_[pos_] : end, "expected 'N atoms' in the header");
  if (contents_.ntypes < 1) {
    fail(pos_ < lines_.size() ? lines_[pos_] : end, "expected 'T atom types' in the header");
  }
  contents_.typeMass.assign(static_cast<size_t>(contents_.ntypes) + 1, 0.0);
  std::map<std::string, bool> done;
  while (pos_ < lines_.size()) {
    const Line& section = lines_[pos_++];
    const std::string name = joined(section.words);
    if (done[name]) fail(section, fmt::format("a second {} section", name));
    done[name] = true;
    if (name == "Masses") {
      masses(section);
    } else if (name == "Atoms") {
      atoms(section);
    } else if (name == "Velocities") {
      if (!done["Atoms"]) fail(section, "the Velocities section must come after Atoms");
      velocities(section);
    } else {
      fail(section, fmt::format("unsupported section '{}' (atom_style sph reads Masses, Atoms "
                                "and Velocities)",
                                name));
    }
    if (pos_ < lines_.size() && !isSection(lines_[pos_])) {
      fail(lines_[pos_], fmt::format("expected a section keyword after {} entries in {}, got '{}'",
                                     name == "Masses" ? contents_.ntypes : *atoms_, name,
                                     joined(lines_[pos_].words)));
    }
  }
  if (*atoms_ > 0 && !done["Atoms"])
    fail(end, fmt::format("no Atoms section for {} atoms", *atoms_));
  Particles& P = contents_.particles;
  // LAMMPS's ESPH and CV are the particle's (E = m e, CV = m cv); sph keeps them per kilogram.
  for (size_t i = 0; i < P.owned(); ++i) {
    const AtomLine& a = atomLines_[i];
    const double m = a.mass >= 0.0 ? a.mass : contents_.typeMass[P.type[i]];
    P.mass[i] = m;
    if (!(m > 0.0) && a.E != 0.0 && !a.e) {
      fail(*a.line, fmt::format("atom {} has ESPH {} but no mass (Masses or '# mass M'): sph "
                                "keeps e = ESPH/m",
                                P.id[i], a.E));
    }
    P.e[i] = P.eHalf[i] = a.e ? *a.e : (m > 0.0 ? a.E / m : 0.0);
    P.cv[i] = a.cv ? *a.cv : (m > 0.0 ? a.CV / m : a.CV);
  }
  return std::move(contents_);
}

std::string number(double value) {
  return fmt::format("{}", value);
}

// The per-type masses of the Masses section: typeMass where set, else the type's first
// particle's mass; empty when some type still has none.
std::vector<double> sectionMasses(int ntypes, const std::vector<double>& typeMass,
                                  const Particles& P) {
  std::vector<double> m(static_cast<size_t>(ntypes) + 1, 0.0);
  for (int t = 1; t <= ntypes; ++t) {
    if (static_cast<size_t>(t) < typeMass.size()) m[t] = typeMass[t];
  }
  for (size_t i = 0; i < P.owned(); ++i) {
    if (!(m[P.type[i]] > 0.0)) m[P.type[i]] = P.mass[i];
  }
  for (int t = 1; t <= ntypes; ++t) {
    if (!(m[t] > 0.0)) return {};
  }
  return m;
}
// The "N atoms" of the header, read before the rest of the file; nullopt where the header
// has none (the reader then names the problem).
std::optional<std::int64_t> headerAtoms(std::istream& in) {
  std::string text;
  std::getline(in, text);  // the title
  while (std::getline(in, text)) {
    const std::vector<std::string> w = splitWords(text.substr(0, text.find('#')));
    if (w.empty()) continue;
    if (w.size() == 2 && w[1] == "atoms") return parseInteger(w[0]);
    for (const char* section : kSections) {
      if (w[0] == section) return std::nullopt;
    }
  }
  return std::nullopt;
}

// Refuses a file whose particles would not fit in memory before its lines are read: each
// particle is an Atoms and a Velocities line held as words while the file is read (Line, up
// to 11 words, most longer than a string keeps inline), then its place in the store (3D, the
// larger). A header that claims more atoms than the file has room for (16 bytes an Atoms
// line at least) is left to the reader to refuse.
void refuseBeyondMemory(const std::string& path, std::ifstream& in) {
  const std::optional<std::int64_t> atoms = headerAtoms(in);
  in.clear();
  in.seekg(0);
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (!atoms || *atoms <= 0 || error) return;
  const double count = std::min(static_cast<double>(*atoms), static_cast<double>(size) / 16.0);
  const double lineBytes = sizeof(Line) + 11.0 * (sizeof(std::string) + 32.0);
  const double perParticle = 2.0 * lineBytes + static_cast<double>(Particles::bytesPerParticle(3));
  if (const auto why = memoryRefusal(count * perParticle, fmt::format("{} atoms need", *atoms))) {
    throw DataFileError(fmt::format("{}: {}", path, *why));
  }
}
}  // namespace

DataFileContents readDataFile(const std::string& path) {
  if (const auto why = pathRefusal(path)) {
    throw DataFileError(fmt::format("cannot read '{}': {}", path, *why));
  }
  std::ifstream in(path);
  if (!in) throw DataFileError(fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
  refuseBeyondMemory(path, in);
  std::string title, text;
  std::getline(in, title);  // the first line is always the title, as in LAMMPS
  std::vector<Line> lines;
  for (int number = 2; std::getline(in, text); ++number) {
    if (number % 65536 == 0) stopIfInterrupted();
    Line line;
    line.number = number;
    const size_t hash = text.find('#');
    line.words = splitWords(text.substr(0, hash));
    if (hash != std::string::npos) line.comment = splitWords(text.substr(hash + 1));
    if (!line.words.empty()) lines.push_back(std::move(line));
  }
  if (in.bad()) throw DataFileError(fmt::format("{}: read error", path));
  while (!title.empty() && (title.back() == '\r' || title.back() == '\n')) title.pop_back();
  return Reader(path, std::move(lines)).read(title);
}

void writeDataFile(const std::string& path, const std::string& title, const Box& box, int ntypes,
                   const std::vector<double>& typeMass, const Particles& P) {
  const std::vector<double> masses = sectionMasses(ntypes, typeMass, P);
  std::string text = title + "\n\n";
  text += fmt::format("{} atoms\n{} atom types\n\n", P.owned(), ntypes);
  static const char* const axes[] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    text +=
        fmt::format("{} {} {}lo {}hi\n", number(box.lo[d]), number(box.hi[d]), axes[d], axes[d]);
  }
  if (!masses.empty()) {
    text += "\nMasses\n\n";
    for (int t = 1; t <= ntypes; ++t) text += fmt::format("{} {}\n", t, number(masses[t]));
  }
  text += "\nAtoms # sph\n\n";
  for (size_t i = 0; i < P.owned(); ++i) {
    // ESPH and CV as LAMMPS's, per particle; sph's own e and cv in the comment where reading
    // them back (divided by m) would not give them exactly.
    const double m = P.mass[i];
    const double E = m > 0.0 ? P.e[i] * m : 0.0, CV = m > 0.0 ? P.cv[i] * m : P.cv[i];
    text += fmt::format("{} {} {} {} {} {} {} {} {} {} {}", P.id[i], P.type[i], number(P.rho[i]),
                        number(E), number(CV), number(P.x[i].x()), number(P.x[i].y()),
                        number(P.x[i].z()), P.image[0][i], P.image[1][i], P.image[2][i]);
    std::string exact;
    if (masses.empty() || m != masses[P.type[i]]) exact += fmt::format(" mass {}", number(m));
    if ((m > 0.0 ? E / m : 0.0) != P.e[i]) exact += fmt::format(" e {}", number(P.e[i]));
    if ((m > 0.0 ? CV / m : CV) != P.cv[i]) exact += fmt::format(" cv {}", number(P.cv[i]));
    if (!exact.empty()) text += " #" + exact;
    text += '\n';
  }
  text += "\nVelocities\n\n";
  for (size_t i = 0; i < P.owned(); ++i) {
    text += fmt::format("{} {} {} {}\n", P.id[i], number(P.v[i].x()), number(P.v[i].y()),
                        number(P.v[i].z()));
  }
  try {
    writeOutputFile(path, text);
  } catch (const RunError& e) {
    throw DataFileError(e.what());
  }
}

}  // namespace sph
