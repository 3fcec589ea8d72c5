#include "granref/io/lammps_import.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "granref/integrate/velocity_verlet.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/numbers.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {

namespace {

struct Atom {
  int type = 0;
  double d = 0, density = 0, x = 0, y = 0, z = 0, v[3] = {0, 0, 0}, w[3] = {0, 0, 0};
  bool has_velocity = false;
};

[[noreturn]] void fail(const std::string& path, int line, const std::string& why) {
  throw std::runtime_error(fmt::format("{}:{}: {}", path, line, why));
}

std::vector<double> numbers(const std::string& path, int line, const std::string& text) {
  std::istringstream in(text.substr(0, text.find('#')));
  std::vector<double> out;
  for (std::string tok; in >> tok;) {
    const auto v = parse_number(tok);
    if (!v || !std::isfinite(*v)) fail(path, line, "'" + tok + "' is not a finite number");
    out.push_back(*v);
  }
  return out;
}

}  // namespace

ImportedState import_lammps_data(const std::string& path, const Params& P0) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  long long n_atoms = -1;
  double xlo = NAN, xhi = NAN, ylo = NAN, yhi = NAN;
  std::map<long long, Atom> atoms;
  std::string section;
  for (std::size_t k = 1; k < lines.size(); ++k) {  // line 1 is the title
    const int no = int(k) + 1;
    std::string l = lines[k];
    const std::string bare = l.substr(0, l.find('#'));
    if (bare.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream words(bare);
    std::string first;
    words >> first;
    if (std::isalpha((unsigned char)first[0])) {
      section = first;
      if (section != "Atoms" && section != "Velocities")
        fail(path, no, "section '" + section + "' is not read (accepted: Atoms, Velocities)");
      if (section == "Atoms" && l.find('#') != std::string::npos) {
        const std::string style = l.substr(l.find('#') + 1);
        if (style.find("sphere") == std::string::npos && style.find("granular") == std::string::npos)
          fail(path, no, "Atoms of style '" + style + "': accepted sphere or granular (id type diameter density x y z)");
      }
      continue;
    }
    if (section.empty()) {  // header
      const auto v = numbers(path, no, bare.substr(0, bare.find_first_of("abcdefghijklmnopqrstuvwxyz")));
      if (bare.find("atom types") != std::string::npos) {
        if (v.size() != 1 || v[0] < 1 || v[0] > 3) fail(path, no, "atom types must be 1 to 3 (grain, fixed, top plate)");
      } else if (bare.find("atoms") != std::string::npos) {
        if (v.size() != 1 || v[0] < 1) fail(path, no, "the atom count must be a positive integer");
        n_atoms = (long long)v[0];
      } else if (bare.find("xlo xhi") != std::string::npos && v.size() == 2) { xlo = v[0]; xhi = v[1]; }
      else if (bare.find("ylo yhi") != std::string::npos && v.size() == 2) { ylo = v[0]; yhi = v[1]; }
      else if (bare.find("zlo zhi") != std::string::npos && v.size() == 2) {}
      else fail(path, no, "header line not understood: " + l);
      continue;
    }
    const auto v = numbers(path, no, bare);
    const long long id = (long long)v[0];
    if (section == "Atoms") {
      if (v.size() != 7 && v.size() != 10) fail(path, no, fmt::format("an Atoms row has {} values: id type diameter density x y z [ix iy iz]", v.size()));
      Atom a;
      a.type = int(v[1]);
      if (a.type < 1 || a.type > 3) fail(path, no, fmt::format("type {}: accepted 1 (grain), 2 (fixed), 3 (top plate)", v[1]));
      a.d = v[2]; a.density = v[3];
      if (!(a.d > 0) || !(a.density > 0)) fail(path, no, "diameter and density must be positive");
      const double Lx = xhi - xlo, Ly = yhi - ylo;
      a.x = v[4] + (v.size() == 10 ? v[7] * Lx : 0.0);
      a.y = v[5] + (v.size() == 10 ? v[8] * Ly : 0.0);
      a.z = v[6];
      if (!atoms.emplace(id, a).second) fail(path, no, fmt::format("atom {} twice", id));
    } else {
      if (v.size() != 7) fail(path, no, "a Velocities row needs id vx vy vz wx wy wz");
      const auto it = atoms.find(id);
      if (it == atoms.end()) fail(path, no, fmt::format("velocity of atom {}, which Atoms does not list", id));
      for (int c = 0; c < 3; ++c) { it->second.v[c] = v[1 + c]; it->second.w[c] = v[4 + c]; }
      it->second.has_velocity = true;
    }
  }
  if (!(xhi > xlo) || !(yhi > ylo)) throw std::runtime_error(path + ": no box (xlo xhi, ylo yhi) before the atoms");
  if (n_atoms < 0 || (long long)atoms.size() != n_atoms)
    throw std::runtime_error(fmt::format("{}: the header says {} atoms, the Atoms section has {}", path, n_atoms, atoms.size()));

  // Monodisperse, one grain mass.
  const double d = atoms.begin()->second.d, vol = M_PI * d * d * d / 6.0;
  double m = NAN, M = 0.0;
  for (const auto& [id, a] : atoms) {
    if (std::abs(a.d - d) > 1e-12 * d)
      throw std::runtime_error(fmt::format("{}: atom {} has diameter {}, atom {} has {}: granref's grains are one size",
                                           path, id, a.d, atoms.begin()->first, d));
    if (a.type == 1) {
      if (std::isnan(m)) m = a.density * vol;
      else if (std::abs(a.density * vol - m) > 1e-12 * m)
        throw std::runtime_error(fmt::format("{}: atom {} has mass {}, another grain {}: granref's grains have one mass",
                                             path, id, a.density * vol, m));
    }
    if (a.type == 3) M += a.density * vol;
  }
  if (std::isnan(m)) throw std::runtime_error(path + ": no atom of type 1 (a mobile grain)");

  ImportedState out;
  Params& P = out.params;
  P = P0;
  P.scene.d = d;
  P.scene.m = m;
  P.scene.Lx = xhi - xlo;
  P.scene.Ly = yhi - ylo;
  P.scene.N = int(std::count_if(atoms.begin(), atoms.end(), [](const auto& e) { return e.second.type == 1; }));
  if (M > 0) P.scene.top_plate_mass = M;
  validate(P, path);
  System& s = out.system;
  s.box = box_for(P);
  s.m = m;
  s.contact = contact_model_for(P);
  s.scene = SceneKind::imported;
  // granref's order: grains, fixed spheres, top plate.
  for (int type = 1; type <= 3; ++type) {
    if (type == 2) s.bottom_begin = s.p.size();
    if (type == 3) { s.bottom_end = s.p.size(); s.top.begin = s.p.size(); }
    for (const auto& [id, a] : atoms) {
      if (a.type != type) continue;
      const std::size_t i = s.p.size();
      s.p.add(a.x, a.y, a.z, type == 1 ? Body::grain : type == 2 ? Body::fixed : Body::top_plate);
      s.p.vx[i] = a.v[0]; s.p.vy[i] = a.v[1]; s.p.vz[i] = a.v[2];
      if (type == 1) { s.p.wx[i] = a.w[0]; s.p.wy[i] = a.w[1]; s.p.wz[i] = a.w[2]; }
    }
    if (type == 1) s.n_grains = s.p.size();
  }
  TopPlate& T = s.top;
  T.end = s.p.size();
  const std::size_t n_top = T.end - T.begin;
  if (n_top > 0) {
    T.present = true;
    T.M = M;
    double X = 0, Z = 0, VX = 0, VZ = 0;
    for (std::size_t i = T.begin; i < T.end; ++i) { X += s.p.x[i]; Z += s.p.z[i]; VX += s.p.vx[i]; VZ += s.p.vz[i]; }
    X /= double(n_top); Z /= double(n_top); VX /= double(n_top); VZ /= double(n_top);
    for (std::size_t i = T.begin; i < T.end; ++i) {
      if (std::abs(s.p.vx[i] - VX) > 1e-12 * (1 + std::abs(VX)) || std::abs(s.p.vz[i] - VZ) > 1e-12 * (1 + std::abs(VZ)) ||
          std::abs(s.p.vy[i]) > 1e-12)
        throw std::runtime_error(fmt::format("{}: the top plate's atoms (type 3) do not move as one body translating in x "
                                             "and z", path));
      T.ox.push_back(s.p.x[i] - X);
      T.oy.push_back(s.p.y[i]);
      T.oz.push_back(s.p.z[i] - Z);
    }
    T.X = X; T.Z = Z;
    T.VX = s.p.vx[T.begin]; T.VZ = s.p.vz[T.begin];  // all equal (checked): exactly the members' value
    s.pressure_force = P.scene.pressure * P.scene.Lx * P.scene.Ly;
    s.k_m = P.drive.k_m;
    s.V_d = P.drive.V_d;
    s.X_end = X;  // the spring at rest length
    sync_top_plate(s);
  }
  return out;
}

}  // namespace granref
