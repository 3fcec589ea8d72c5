#include "granref/io/lammps_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "granref/io/numbers.hpp"

namespace granref {
namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& why) {
  throw DataFileError(fmt::format("{}:{}: {}", path, line, why));
}

std::vector<double> numbers(const std::string& path, std::size_t line, const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  for (std::string tok; in >> tok;) {
    const auto v = parse_number(tok);
    if (!v || !std::isfinite(*v)) fail(path, line, "'" + tok + "' is not a finite number");
    out.push_back(*v);
  }
  return out;
}

bool is_integer(double v) { return v == std::floor(v) && std::abs(v) < 9.0e15; }

// The smallest Atoms row: 7 one-character numbers, 6 separators and a newline.
constexpr std::uintmax_t kMinRowBytes = 14;

}  // namespace

LammpsData read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataFileError(path + ": cannot read the data file");
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  return parse_lammps_data(in, path, ec ? std::uintmax_t(-1) : bytes);
}

LammpsData parse_lammps_data(std::istream& in, const std::string& path, std::uintmax_t bytes) {
  LammpsData d;
  d.path = path;
  bool have[3] = {false, false, false}, have_count = false, have_types = false;
  std::map<std::uint64_t, LammpsAtom> atoms;
  std::map<std::uint64_t, bool> moved;  // atoms with a Velocities row
  std::string section;
  std::size_t no = 0, velocity_rows = 0;
  bool atoms_seen = false;
  for (std::string line; std::getline(in, line);) {
    ++no;
    if (no == 1) continue;  // the title
    const std::string bare = line.substr(0, line.find('#'));
    // A line is blank when the stream finds no word on it: the test is the
    // stream's own idea of white space (\v and \f included), so every line
    // read below has at least one word and v[0] exists.
    std::istringstream words(bare);
    std::string first;
    if (!(words >> first)) continue;
    if (std::isalpha((unsigned char)first[0])) {  // a section keyword
      std::string rest;
      std::getline(words, rest);
      const std::string name = first + (rest.find_first_not_of(" \t\r") == std::string::npos ? "" : " " + rest.substr(rest.find_first_not_of(" \t")));
      const std::string key = name.substr(0, name.find_last_not_of(" \t\r") + 1);
      if (key == "Atoms") {
        if (!have_count || !have_types || !have[0] || !have[1] || !have[2])
          fail(path, no, "the header (atoms, atom types, xlo xhi, ylo yhi, zlo zhi) must come before the Atoms section");
        const std::string style = line.find('#') == std::string::npos ? "" : line.substr(line.find('#') + 1);
        if (!style.empty() && style.find("sphere") == std::string::npos && style.find("granular") == std::string::npos)
          fail(path, no, "Atoms of style '" + style + "': accepted sphere or granular (id type diameter density x y z)");
        atoms_seen = true;
      } else if (key == "Velocities") {
        if (!atoms_seen) fail(path, no, "a Velocities section before the Atoms section");
        d.has_velocities = true;
      } else if (key == "Pair Coeffs" || key == "PairIJ Coeffs") {
        d.skipped_sections.push_back(key);
      } else {
        fail(path, no, "section '" + key + "' is not read (accepted: Atoms, Velocities; Pair Coeffs and PairIJ Coeffs are "
                       "skipped)");
      }
      section = key;
      continue;
    }
    if (section.empty()) {  // the header
      const std::size_t word = bare.find_first_of("abcdefghijklmnopqrstuvwxyz");
      const auto v = numbers(path, no, bare.substr(0, word));
      const std::string what = word == std::string::npos ? "" : bare.substr(word);
      auto keyword = [&](const char* k) { return what.rfind(k, 0) == 0; };
      if (keyword("atom types")) {
        if (v.size() != 1 || !is_integer(v[0]) || v[0] < 1 || v[0] > 1000)
          fail(path, no, "atom types must be an integer in [1, 1000]");
        d.n_types = int(v[0]);
        have_types = true;
      } else if (keyword("atoms")) {
        if (v.size() != 1 || !is_integer(v[0]) || v[0] < 1) fail(path, no, "the atom count must be an integer >= 1");
        if (double(bytes) < v[0] * double(kMinRowBytes))
          fail(path, no, fmt::format("the header claims {} atoms; a file of {} bytes holds at most {} (a truncated or "
                                     "damaged file)", (long long)v[0], bytes, bytes / kMinRowBytes));
        d.n_atoms = (long long)v[0];
        have_count = true;
      } else if (keyword("xlo xhi") || keyword("ylo yhi") || keyword("zlo zhi")) {
        const int axis = what[0] - 'x';
        if (v.size() != 2 || !(v[1] > v[0])) fail(path, no, what.substr(0, 7) + " must be two numbers, lo < hi");
        d.lo[std::size_t(axis)] = v[0];
        d.hi[std::size_t(axis)] = v[1];
        have[axis] = true;
      } else if (keyword("xy xz yz")) {
        if (v.size() != 3 || v[0] != 0 || v[1] != 0 || v[2] != 0) fail(path, no, "a tilted (triclinic) box: granref's is orthogonal");
      } else if (keyword("bonds") || keyword("angles") || keyword("dihedrals") || keyword("impropers") ||
                 keyword("bond types") || keyword("angle types") || keyword("dihedral types") || keyword("improper types")) {
        if (v.size() != 1 || v[0] != 0) fail(path, no, "molecular topology (" + what + ") is not granular matter");
      } else if (keyword("extra")) {
        // per-atom extras of molecular styles: no effect on sphere atoms
      } else {
        fail(path, no, "header line not understood: " + line);
      }
      continue;
    }
    const auto v = numbers(path, no, bare);
    if (!is_integer(v[0]) || v[0] < 1) fail(path, no, "an atom id must be an integer >= 1");
    const auto id = std::uint64_t(v[0]);
    if (section == "Atoms") {
      if (v.size() != 7 && v.size() != 10)
        fail(path, no, fmt::format("an Atoms row has {} values: id type diameter density x y z [ix iy iz]", v.size()));
      if (!is_integer(v[1]) || v[1] < 1 || v[1] > d.n_types)
        fail(path, no, fmt::format("type {}: accepted [1, {}] (the header's atom types)", v[1], d.n_types));
      if (!(v[2] > 0) || !(v[3] > 0)) fail(path, no, "diameter and density must be > 0");
      if ((long long)atoms.size() >= d.n_atoms)
        fail(path, no, fmt::format("more Atoms rows than the header's {} atoms", d.n_atoms));
      LammpsAtom a;
      a.id = id;
      a.type = int(v[1]);
      a.diameter = v[2];
      a.density = v[3];
      a.x = {v[4], v[5], v[6]};
      if (v.size() == 10) {
        for (int k = 0; k < 3; ++k) {
          if (!is_integer(v[7 + std::size_t(k)])) fail(path, no, "image flags must be integers");
          a.image[std::size_t(k)] = (long long)v[7 + std::size_t(k)];
        }
      }
      if (!atoms.emplace(id, a).second) fail(path, no, fmt::format("atom {} is listed twice in Atoms", id));
    } else if (section == "Velocities") {
      if (v.size() != 7) fail(path, no, "a Velocities row needs id vx vy vz wx wy wz");
      const auto it = atoms.find(id);
      if (it == atoms.end()) fail(path, no, fmt::format("velocity of atom {}, which Atoms does not list", id));
      if (!moved.emplace(id, true).second) fail(path, no, fmt::format("atom {} is listed twice in Velocities", id));
      for (std::size_t c = 0; c < 3; ++c) { it->second.v[c] = v[1 + c]; it->second.w[c] = v[4 + c]; }
      ++velocity_rows;
    }  // rows of a skipped section are not read
  }
  if (!atoms_seen) throw DataFileError(path + ": no Atoms section (the atoms' positions)");
  if ((long long)atoms.size() != d.n_atoms)
    throw DataFileError(fmt::format("{}: the header says {} atoms, the Atoms section holds {} (a file cut short?)", path,
                                    d.n_atoms, atoms.size()));
  if (d.has_velocities && (long long)velocity_rows != d.n_atoms)
    throw DataFileError(fmt::format("{}: the Velocities section lists {} of the {} atoms (a file cut short?); "
                                    "LAMMPS refuses such a file too", path, velocity_rows, d.n_atoms));
  for (auto& [id, a] : atoms) d.atoms.push_back(a);
  return d;
}

}  // namespace granref
