#include "granref/io/lammps_deck.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "granref/io/case_file.hpp"
#include "granref/io/output.hpp"

namespace granref {
namespace {

struct Line {
  int number;                      // of its first physical line
  std::string text;                // as written (joined, comment cut)
  std::vector<std::string> words;  // split on whitespace
};

std::vector<Line> lines_of(std::istream& in) {
  std::vector<Line> out;
  std::string raw, pending;
  int n = 0, first = 0;
  while (std::getline(in, raw)) {
    ++n;
    const auto hash = raw.find('#');
    if (hash != std::string::npos) raw.erase(hash);
    while (!raw.empty() && std::isspace(static_cast<unsigned char>(raw.back()))) raw.pop_back();
    if (pending.empty()) first = n;
    if (!raw.empty() && raw.back() == '&') {  // continued on the next line
      raw.pop_back();
      pending += raw + " ";
      continue;
    }
    pending += raw;
    std::istringstream ss(pending);
    std::vector<std::string> w;
    for (std::string t; ss >> t;) w.push_back(t);
    if (!w.empty()) out.push_back({first, pending, w});
    pending.clear();
  }
  return out;
}

[[noreturn]] void refuse(const std::string& path, const Line& l, const std::string& why) {
  throw DeckError(fmt::format("{}:{}: '{}': {}", path, l.number, l.text, why));
}

double number(const std::string& path, const Line& l, const std::string& w) {
  if (w.find("${") != std::string::npos || w.rfind("v_", 0) == 0)
    refuse(path, l, "a variable in a law's line (" + w + "): the deck must give the number for granref to read it");
  try {
    std::size_t used = 0;
    const double v = std::stod(w, &used);
    if (used != w.size() || !std::isfinite(v)) throw std::invalid_argument(w);
    return v;
  } catch (const std::exception&) {
    refuse(path, l, "'" + w + "' is not a number");
  }
}

// The six numbers of gran/* (and of fix wall/gran's old styles): Kn Kt gamma_n gamma_t xmu dampflag.
struct GranLaw {
  double kn, kt, gamma_n, gamma_t, xmu;
  int dampflag;
  bool limit = false;
  bool operator==(const GranLaw& o) const {
    return kn == o.kn && kt == o.kt && gamma_n == o.gamma_n && gamma_t == o.gamma_t && xmu == o.xmu &&
           dampflag == o.dampflag && limit == o.limit;
  }
};
GranLaw gran_law(const std::string& path, const Line& l, std::size_t at) {
  if (l.words.size() < at + 6) refuse(path, l, "gran/* takes Kn Kt gamma_n gamma_t xmu dampflag");
  GranLaw g;
  g.kn = number(path, l, l.words[at]);
  g.kt = l.words[at + 1] == "NULL" ? g.kn * 2.0 / 7.0 : number(path, l, l.words[at + 1]);
  g.gamma_n = number(path, l, l.words[at + 2]);
  g.gamma_t = l.words[at + 3] == "NULL" ? 0.5 * g.gamma_n : number(path, l, l.words[at + 3]);
  g.xmu = number(path, l, l.words[at + 4]);
  // LAMMPS reads dampflag as an integer and uses it as a switch: only 0 and 1 have a meaning.
  const double dampflag = number(path, l, l.words[at + 5]);
  if (dampflag != 0.0 && dampflag != 1.0)
    refuse(path, l, "dampflag '" + l.words[at + 5] + "': accepted 0 (no tangential damping) or 1");
  g.dampflag = int(dampflag);
  for (std::size_t k = at + 6; k < l.words.size(); ++k) {
    if (l.words[k] == "limit_damping") g.limit = true;
    else if (l.words[k] == "zplane" || l.words[k] == "xplane" || l.words[k] == "yplane" || l.words[k] == "zcylinder" ||
             l.words[k] == "region")
      break;
    else refuse(path, l, "'" + l.words[k] + "' after gran/*'s six numbers: accepted limit_damping");
  }
  return g;
}

// pair granular's arguments for one pair of types (or a wall): what granref keeps of them.
struct GranularLaw {
  std::string normal;          // hooke or hertz/material
  double kn = 0, damp = 0;     // hooke
  double E = 0, e = 0, nu = 0; // hertz/material
  std::string damping;         // mass_velocity or tsuji
  std::string tangential;      // linear_history, mindlin, linear_nohistory (with x_gamma_t = mu = 0)
  bool kt_null = false;
  double kt = 0, xgt = 0, mu = 0;
  bool rolling = false;
  double kr = 0, gr = 0, mur = 0;
  bool limit = false;
};
GranularLaw granular_law(const std::string& path, const Line& l, std::size_t at) {
  GranularLaw g;
  const auto& w = l.words;
  auto need = [&](std::size_t k, std::size_t n, const char* what) {
    if (k + n >= w.size()) refuse(path, l, std::string("'") + w[k] + "' takes " + what);
  };
  for (std::size_t k = at; k < w.size();) {
    const std::string& key = w[k];
    if (key == "hooke") {
      need(k, 2, "kn damping");
      g.normal = key; g.kn = number(path, l, w[k + 1]); g.damp = number(path, l, w[k + 2]); k += 3;
    } else if (key == "hertz/material") {
      need(k, 3, "E damping nu");
      g.normal = key; g.E = number(path, l, w[k + 1]); g.e = number(path, l, w[k + 2]); g.nu = number(path, l, w[k + 3]);
      k += 4;
    } else if (key == "damping") {
      need(k, 1, "a damping model");
      g.damping = w[k + 1];
      if (g.damping != "mass_velocity" && g.damping != "tsuji")
        refuse(path, l, "damping " + g.damping + ": granref has mass_velocity (with hooke) and tsuji (with hertz/material)");
      k += 2;
    } else if (key == "tangential") {
      need(k, 1, "a tangential model");
      g.tangential = w[k + 1];
      if (g.tangential == "linear_history" || g.tangential == "mindlin") {
        need(k, 4, "kt x_gamma_t mu");
        g.kt_null = w[k + 2] == "NULL";
        if (!g.kt_null) g.kt = number(path, l, w[k + 2]);
        g.xgt = number(path, l, w[k + 3]);
        g.mu = number(path, l, w[k + 4]);
        k += 5;
      } else if (g.tangential == "linear_nohistory") {
        need(k, 2, "x_gamma_t mu");
        g.xgt = number(path, l, w[k + 2]);
        g.mu = number(path, l, w[k + 3]);
        if (g.mu != 0.0 && g.xgt != 0.0)
          refuse(path, l, "tangential linear_nohistory with friction: granref's tangential law keeps a history");
        k += 4;
      } else {
        refuse(path, l, "tangential " + g.tangential + ": granref has linear_history (with hooke) and mindlin (with "
                        "hertz/material)");
      }
    } else if (key == "rolling") {
      need(k, 1, "a rolling model");
      if (w[k + 1] != "sds") refuse(path, l, "rolling " + w[k + 1] + ": granref has sds");
      need(k, 4, "sds kr gamma_r mu_r");
      g.rolling = true; g.kr = number(path, l, w[k + 2]); g.gr = number(path, l, w[k + 3]); g.mur = number(path, l, w[k + 4]);
      k += 5;
    } else if (key == "limit_damping") {
      g.limit = true;
      ++k;
    } else if (key == "zplane" || key == "xplane" || key == "yplane" || key == "region" || key == "zcylinder") {
      break;  // a wall's geometry follows
    } else {
      refuse(path, l, "'" + key + "': granref reads hooke, hertz/material, damping, tangential, rolling, limit_damping");
    }
  }
  if (g.normal.empty()) refuse(path, l, "no normal model (hooke or hertz/material)");
  if (g.normal == "hooke" && g.damping != "mass_velocity")
    refuse(path, l, "hooke takes damping mass_velocity in granref (one gamma_n: contact.damping = \"mass_velocity\")");
  if (g.normal == "hertz/material" && g.damping != "tsuji")
    refuse(path, l, "hertz/material takes damping tsuji in granref");
  if (g.normal == "hooke" && g.tangential == "mindlin") refuse(path, l, "tangential mindlin composes with hertz/material");
  if (g.normal == "hertz/material" && g.tangential == "linear_history")
    refuse(path, l, "hertz/material takes tangential mindlin in granref");
  if (g.normal == "hooke" && g.tangential == "linear_history" && g.kt_null)
    refuse(path, l, "linear_history's kt NULL: give the number");
  return g;
}

// The walls of a fix wall/gran's zplane.
void walls_of(const std::string& path, const Line& l, std::vector<WallParams>& walls) {
  const auto& w = l.words;
  const auto it = std::find(w.begin(), w.end(), "zplane");
  if (it == w.end())
    refuse(path, l, "fix wall/gran: granref's walls are flat walls normal to z (zplane lo hi); xplane, yplane, "
                    "zcylinder and region walls are not");
  if (w.end() - it < 3) refuse(path, l, "zplane takes lo hi");
  if (*(it + 1) != "NULL") walls.push_back(WallParams{number(path, l, *(it + 1)), "floor", 1});
  if (*(it + 2) != "NULL") walls.push_back(WallParams{number(path, l, *(it + 2)), "ceiling", 1});
  for (auto k = it + 3; k != w.end(); ++k)
    refuse(path, l, "'" + *k + "' after zplane: granref's walls do not move (no wiggle, shear or temperature)");
}

const std::set<std::string> set_up_kept = {"units", "atom_style", "atom_modify", "dimension", "boundary", "newton",
                                           "comm_modify", "processors"};
const std::set<std::string> law_kept = {"neighbor", "neigh_modify", "pair_style", "pair_coeff", "timestep", "region",
                                        "group"};
const std::set<std::string> read_past = {"lattice", "create_box", "create_atoms", "set", "velocity", "read_data",
                                         "read_restart", "write_data", "write_restart", "write_dump", "dump",
                                         "dump_modify", "undump", "thermo", "thermo_style", "thermo_modify", "run",
                                         "log", "print", "echo", "variable", "compute", "compute_modify", "reset_timestep",
                                         "info", "delete_atoms", "displace_atoms", "unfix", "restart", "mass",
                                         "special_bonds", "clear", "timer", "shell", "label", "next", "jump", "if",
                                         "partition", "suffix", "package"};

}  // namespace

LammpsDeck read_lammps_deck(const std::string& path, const Params& base) {
  std::ifstream in(path);
  if (!in) throw DeckError(path + ": cannot open the deck");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_lammps_deck(ss.str(), path, base);
}

LammpsDeck parse_lammps_deck(const std::string& text, const std::string& path, const Params& base) {
  std::istringstream in(text);
  LammpsDeck d;
  d.path = path;
  Params& P = d.params;
  P = base;
  P.walls.clear();
  P.gravity = GravityParams{};
  std::string style;          // the pair style
  std::optional<GranLaw> gran;
  std::map<std::pair<std::string, std::string>, GranularLaw> coeffs;
  std::vector<Line> wall_lines;
  bool nve = false;
  auto note = [&](const Line& l, const std::string& what) { d.read.push_back(fmt::format("{}:{}: {}", path, l.number, what)); };
  for (const Line& l : lines_of(in)) {
    const std::string& cmd = l.words[0];
    if (set_up_kept.count(cmd)) {
      if (cmd == "dimension" && l.words.size() > 1 && l.words[1] != "3") refuse(path, l, "granref is three-dimensional");
      if (cmd == "atom_style" && l.words.size() > 1 && l.words[1] != "sphere" && l.words[1] != "granular")
        refuse(path, l, "granref reads atom_style sphere (or LIGGGHTS' granular)");
      if (cmd == "boundary" && l.words.size() == 4) {
        if (l.words[1] != "p" || l.words[2] != "p") refuse(path, l, "granref's box is periodic in x and y");
        d.periodic_z = l.words[3] == "p";
      }
      d.set_up.push_back(l.text);
      continue;
    }
    if (read_past.count(cmd)) continue;
    if (law_kept.count(cmd)) {
      if (cmd == "pair_style") {
        if (l.words.size() < 2) refuse(path, l, "a pair style");
        style = l.words[1];
        if (style == "gran/hooke" || style == "gran/hooke/history" || style == "gran/hertz/history") {
          gran = gran_law(path, l, 2);
          note(l, "pair_style " + style);
        } else if (style == "granular") {
          note(l, "pair_style granular");
        } else {
          refuse(path, l, "pair style " + style + ": granref reads gran/hooke, gran/hooke/history, gran/hertz/history "
                          "and granular");
        }
      } else if (cmd == "pair_coeff") {
        if (l.words.size() < 3) refuse(path, l, "pair_coeff I J ...");
        for (int k : {1, 2}) {  // a type: a positive integer, or * (granref reads no ranges such as 1*3)
          const std::string& t = l.words[std::size_t(k)];
          const bool integer = !t.empty() && t.size() < 4 && std::all_of(t.begin(), t.end(), ::isdigit) && t != "0";
          if (t != "*" && !integer) refuse(path, l, "atom type '" + t + "': granref reads a type number (1 to 999) or *");
        }
        if (style != "granular") {
          if (l.words[1] != "*" || l.words[2] != "*" || l.words.size() > 3)
            refuse(path, l, "gran/*: pair_coeff * * (one law for every pair)");
        } else {
          coeffs[{l.words[1], l.words[2]}] = granular_law(path, l, 3);
          note(l, "pair_coeff " + l.words[1] + " " + l.words[2]);
        }
      } else if (cmd == "timestep") {
        if (l.words.size() != 2) refuse(path, l, "timestep dt");
        P.integrate.dt = number(path, l, l.words[1]);
        note(l, fmt::format("timestep {}", P.integrate.dt));
      }
      d.law.push_back(l.text);
      continue;
    }
    if (cmd == "fix") {
      if (l.words.size() < 4) refuse(path, l, "fix ID group style ...");
      const std::string& fstyle = l.words[3];
      if (fstyle == "nve/sphere") {
        nve = true;
      } else if (fstyle == "wall/gran") {
        wall_lines.push_back(l);
        walls_of(path, l, P.walls);
        note(l, "fix wall/gran (zplane)");
      } else if (fstyle == "gravity") {
        if (l.words.size() != 9 || l.words[5] != "vector")
          refuse(path, l, "fix gravity g vector x y z (granref's gravity is one vector)");
        const double g = number(path, l, l.words[4]);
        const double x = number(path, l, l.words[6]), y = number(path, l, l.words[7]), z = number(path, l, l.words[8]);
        const double n = std::sqrt(x * x + y * y + z * z);
        if (!(n > 0)) refuse(path, l, "a zero direction");
        P.gravity = {g * x / n, g * y / n, g * z / n};
        note(l, fmt::format("gravity ({}, {}, {})", P.gravity.x, P.gravity.y, P.gravity.z));
      } else if (fstyle == "pour" || fstyle == "deposit") {
        continue;  // inserts atoms: the data file holds them
      } else {
        refuse(path, l, "fix " + fstyle + ": granref expresses fix nve/sphere, wall/gran (zplane) and gravity (and reads "
                        "past pour and deposit)");
      }
      d.law.push_back(l.text);
      continue;
    }
    refuse(path, l, "command '" + cmd + "' is not one granref reads or can express");
  }
  if (style.empty()) throw DeckError(path + ": no pair_style: the deck gives no contact law");
  if (!nve) throw DeckError(path + ": no fix nve/sphere: the deck does not integrate the grains as granref does");
  // The law as granref's parameters.
  ContactParams& c = P.contact;
  c = ContactParams{};
  if (gran) {
    c.normal = style == "gran/hertz/history" ? "hertz" : "hooke";
    c.lammps_coefficients = style == "gran/hertz/history";
    c.k_n = gran->kn;
    c.damping = "mass_velocity";
    c.gamma_n = gran->gamma_n;
    const bool friction = style != "gran/hooke" && gran->xmu > 0.0;
    if (style == "gran/hooke" && gran->xmu > 0.0 && gran->gamma_t > 0.0 && gran->dampflag)
      throw DeckError(path + ": gran/hooke's friction has no history (a damping capped at the Coulomb limit): granref's "
                             "tangential law keeps one; use gran/hooke/history");
    c.mu = friction ? gran->xmu : 0.0;
    c.kt_over_kn = gran->kt / gran->kn;
    c.gamma_t = gran->dampflag ? gran->gamma_t : 0.0;
    c.clamp = gran->limit;
    for (const Line& l : wall_lines) {
      const std::size_t at = 4;
      const std::string wstyle = l.words[at];
      const std::string expect = style == "gran/hertz/history" ? "hertz/history" : style == "gran/hooke" ? "hooke" : "hooke/history";
      if (wstyle != expect || !(gran_law(path, l, at + 1) == *gran))
        refuse(path, l, "the wall's law must be the pair style's (" + expect + " with the same six numbers): granref's "
                        "walls take the pairs' law");
    }
  } else {
    if (coeffs.empty()) throw DeckError(path + ": pair_style granular without pair_coeff");
    const GranularLaw& all = coeffs.begin()->second;
    const bool one = coeffs.size() == 1 && coeffs.begin()->first == std::make_pair(std::string("*"), std::string("*"));
    if (!one && all.normal != "hertz/material")
      throw DeckError(path + ": pair granular with hooke: granref reads one law for every pair (pair_coeff * *)");
    if (all.normal == "hooke") {
      c.normal = "hooke";
      c.k_n = all.kn;
      c.damping = "mass_velocity";
      c.gamma_n = all.damp;
      c.mu = all.tangential == "linear_history" ? all.mu : 0.0;
      c.kt_over_kn = all.tangential == "linear_history" ? all.kt / all.kn : c.kt_over_kn;
      c.gamma_t = all.xgt * all.damp;  // pair granular's damping ratio times the normal gamma_n
      c.clamp = all.limit;
      if (all.rolling) { c.rolling = "sds"; c.k_r = all.kr; c.gamma_r = all.gr; c.mu_r = all.mur; }
      d.read.push_back(path + ": pair granular's linear_history turns the history keeping its length where granref "
                              "projects it: the two differ by O(|xi| theta^2) per step (docs/model.md \"Friction\")");
    } else {
      c.normal = "hertz_material";
      c.damping = "tsuji";
      c.e = all.e;
      c.mu = all.tangential == "mindlin" ? all.mu : 0.0;
      c.tangential = all.tangential == "mindlin" ? "mindlin" : "history";
      c.gamma_t_ratio = all.xgt;
      c.clamp = all.limit;
      if (all.rolling) { c.rolling = "sds"; c.k_r = all.kr; c.gamma_r = all.gr; c.mu_r = all.mur; }
      // materials: one (* *), or a type's own (i i), two types' pair only as the physical mixing
      P.materials.clear();
      if (one) {
        P.materials.push_back({all.E, all.nu});
      } else {
        std::map<int, MaterialParams> own;
        for (const auto& [types, g] : coeffs)
          if (types.first == types.second && types.first != "*") own[std::stoi(types.first)] = {g.E, g.nu};
        for (int t = 1; t <= int(own.size()); ++t) {
          if (!own.count(t)) throw DeckError(fmt::format("{}: pair_coeff {} {} missing: granref's material k is type k's", path, t, t));
          P.materials.push_back(own[t]);
        }
      }
      for (const auto& [types, g] : coeffs)
        if (g.normal != all.normal || g.damping != all.damping || g.tangential != all.tangential || g.e != all.e ||
            g.xgt != all.xgt || g.mu != all.mu || g.limit != all.limit)
          throw DeckError(fmt::format("{}: pair_coeff {} {}: granref's materials share the damping, the tangential law, "
                                      "x_gamma_t and mu", path, types.first, types.second));
    }
    if (!wall_lines.empty())
      for (const Line& l : wall_lines) {
        if (l.words[4] != "granular") refuse(path, l, "with pair granular the wall's law is granular's too");
        const GranularLaw g = granular_law(path, l, 5);
        const bool same = g.normal == all.normal && g.kn == all.kn && g.damp == all.damp && g.E == all.E &&
                          g.e == all.e && g.nu == all.nu && g.tangential == all.tangential && g.kt == all.kt &&
                          g.kt_null == all.kt_null && g.xgt == all.xgt && g.mu == all.mu && g.rolling == all.rolling &&
                          g.limit == all.limit;
        if (!same || !one) refuse(path, l, "the wall's law must be the pairs' one law (pair_coeff * *)");
      }
  }
  validate(P, path);
  return d;
}

void write_replay_deck(const LammpsDeck& d, const std::string& data_file, const std::string& dir, long long steps,
                       long long dump_every) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  std::ifstream in(data_file, std::ios::binary);
  if (!in) throw DeckError(data_file + ": cannot open the data file");
  std::ostringstream data;
  data << in.rdbuf();
  write_file_atomic((fs::path(dir) / "scene.data").string(), data.str());
  std::string deck = fmt::format("# granref replay-deck: {}'s own law and fixes on a data file, for a force-by-force "
                                 "comparison (docs/validation-of-other-codes.md)\n", d.path);
  for (const auto& l : d.set_up) deck += l + "\n";
  deck += "read_data scene.data\n";
  for (const auto& l : d.law) deck += l + "\n";
  deck += fmt::format("dump forces all custom {} dump.forces id type x y z vx vy vz omegax omegay omegaz fx fy fz "
                      "tqx tqy tqz\ndump_modify forces sort id format float %.17g\nrun {}\n", dump_every, steps);
  write_file_atomic((fs::path(dir) / "in.replay").string(), deck);
}

}  // namespace granref
