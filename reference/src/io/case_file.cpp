#include "granref/io/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>


namespace granref {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// One key of the schema: where it lives in Params and what it accepts.
struct Field {
  const char* section;
  const char* key;
  std::variant<int*, std::uint64_t*, double*, bool*, std::string*> target;
  double lo = -inf, hi = inf;
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices = {};  // strings: accepted values (empty: any non-empty)

  std::string name() const { return std::string(section) + "." + key; }
  std::string range() const {
    if (std::holds_alternative<bool*>(target)) return "true or false";
    if (std::holds_alternative<std::string*>(target)) {
      if (choices.empty()) return "a non-empty string without '/'";
      std::string s = "one of";
      for (const auto& c : choices) s += " \"" + c + "\"";
      return s;
    }
    if (std::isinf(lo) && std::isinf(hi)) return "any finite number";
    auto num = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{}", v); };
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", num(lo), num(hi), hi_open ? ")" : "]");
  }
  bool in_range(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
};

std::vector<Field> schema(Params& P) {
  auto& sc = P.scene; auto& c = P.contact; auto& dr = P.drive; auto& in = P.integrate;
  auto& pr = P.prepare; auto& r = P.run; auto& o = P.output; auto& ra = P.rattler; auto& re = P.replica;
  return {
      {"scene", "N", &sc.N, 1, 1e7},
      {"scene", "Lx", &sc.Lx, 0, inf, true, true},
      {"scene", "Ly", &sc.Ly, 0, inf, true, true},
      {"scene", "d", &sc.d, 0, inf, true, true},
      {"scene", "m", &sc.m, 0, inf, true, true},
      {"scene", "plate_density", &sc.plate_density, 0, 100, true, false},
      {"scene", "plate_roughness", &sc.plate_roughness, 0, 1},
      {"scene", "plate_block_overlap", &sc.plate_block_overlap, 0, 1, true, true},
      {"scene", "top_plate_mass", &sc.top_plate_mass, 0, inf, true, true},
      {"scene", "pressure", &sc.pressure, 0, inf, true, true},
      {"scene", "seed", &sc.seed, 0, 9.2e18},
      {"contact", "normal", &c.normal, 0, 0, false, false, {"hooke", "hertz", "hertz_material"}},
      {"contact", "k_n", &c.k_n, 0, inf, true, true},
      {"contact", "e", &c.e, 0, 1, true, false},
      {"contact", "clamp", &c.clamp},
      {"contact", "damping", &c.damping, 0, 0, false, false, {"restitution", "mass_velocity", "tsuji"}},
      {"contact", "gamma_n", &c.gamma_n, 0, inf, false, true},
      {"contact", "mu", &c.mu, 0, 10},
      {"contact", "kt_over_kn", &c.kt_over_kn, 0, 10, true, false},
      {"contact", "gamma_t", &c.gamma_t, 0, inf, false, true},
      {"contact", "rolling", &c.rolling, 0, 0, false, false, {"none", "sds"}},
      {"contact", "mu_r", &c.mu_r, 0, 10},
      {"contact", "k_r", &c.k_r, 0, inf, false, true},
      {"contact", "gamma_r", &c.gamma_r, 0, inf, false, true},
      {"contact", "tangential", &c.tangential, 0, 0, false, false, {"history", "mindlin"}},
      {"contact", "gamma_t_ratio", &c.gamma_t_ratio, 0, inf, false, true},
      {"contact", "lammps_coefficients", &c.lammps_coefficients},
      {"drive", "k_m", &dr.k_m, 0, inf, false, true},
      {"drive", "V_d", &dr.V_d, 0, inf, false, true},
      {"integrate", "dt", &in.dt, 0, inf, true, true},
      {"integrate", "engine", &in.engine, 0, 0, false, false, {"cell_list", "reference"}},
      {"integrate", "method", &in.method, 0, 0, false, false, integrator_method_names()},
      {"integrate", "tolerance", &in.tolerance, 0, 1, true, false},
      {"integrate", "skin", &in.skin, 0, inf, true, true},
      {"integrate", "threads", &in.threads, 1, 1024},
      {"integrate", "max_overlap", &in.max_overlap, 0, 1, true, false},
      {"integrate", "allow_coarse_step", &in.allow_coarse_step},
      {"prepare", "spacing", &pr.spacing, 0, inf, true, true},
      {"prepare", "drag", &pr.drag, 0, inf, true, true},
      {"prepare", "t_max", &pr.t_max, 0, inf, true, true},
      {"prepare", "rest_ke", &pr.rest_ke, 0, inf, true, true},
      {"prepare", "rest_plate_speed", &pr.rest_plate_speed, 0, inf, true, true},
      {"prepare", "frictionless", &pr.frictionless},
      {"run", "t_max", &r.t_max, 0, inf, true, true},
      {"run", "stop_after_slips", &r.stop_after_slips, 0, 1e9},
      {"run", "sample_every", &r.sample_every, 0, inf, true, true},
      {"run", "dump_every", &r.dump_every, 0, inf, false, true},
      {"run", "slip_threshold", &r.slip_threshold, 0, inf, true, true},
      {"run", "slip_min_duration", &r.slip_min_duration, 0, inf, false, true},
      {"run", "checkpoint_every", &r.checkpoint_every, 0, inf, false, true},
      {"rattler", "window", &ra.window, 0, inf, true, true},
      {"rattler", "persistence", &ra.persistence, 0, 1, true, false},
      {"rattler", "min_contacts", &ra.min_contacts, 0, 12},
      {"rattler", "sample_every", &ra.sample_every, 0, inf, true, true},
      {"replica", "delta", &re.delta, 0, inf, false, true},
      {"replica", "Q", &re.Q, 0, 1000, false, false},
      {"replica", "tau_max", &re.tau_max, 0, inf, true, true},
      {"replica", "bins_per_decade", &re.bins_per_decade, 1, 1000},
      {"replica", "sample_every", &re.sample_every, 0, inf, true, true},
      {"replica", "dtau", &re.dtau, 0, inf, true, true},
      {"replica", "t_ave", &re.t_ave, 0, inf, true, true},
      {"replica", "snapshots", &re.snapshots},
      {"replica", "collision_sample_every", &re.collision_sample_every, 0, inf, false, true},
      {"replica", "checkpoint_every", &re.checkpoint_every, 0, inf, false, true},
      {"replica", "dt", &re.dt, 0, inf, false, true},
      {"campaign", "n_slips", &P.campaign.n_slips, 1, 1e6},
      {"campaign", "workers", &P.campaign.workers, 0, 1024},
      {"output", "dir", &o.dir},
      {"output", "prefix", &o.prefix},
      {"gravity", "x", &P.gravity.x},
      {"gravity", "y", &P.gravity.y},
      {"gravity", "z", &P.gravity.z},
  };
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw CaseError(source + ": " + what);
}

void assign(const Field& f, const toml::node& v, const std::string& src) {
  const std::string name = "key '" + f.name() + "'";
  std::visit(
      [&](auto* ptr) {
        using T = std::remove_pointer_t<decltype(ptr)>;
        if constexpr (std::is_same_v<T, bool>) {
          if (!v.is_boolean()) fail(src, name + " must be a boolean (" + f.range() + ")");
          *ptr = *v.value<bool>();
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (!v.is_string()) fail(src, name + " must be a string (" + f.range() + ")");
          const std::string s = *v.value<std::string>();
          const bool ok = f.choices.empty() ? (!s.empty() && (f.key == std::string("dir") || s.find('/') == std::string::npos))
                                            : std::find(f.choices.begin(), f.choices.end(), s) != f.choices.end();
          if (!ok) fail(src, name + " = \"" + s + "\" is not accepted: " + f.range());
          *ptr = s;
        } else if constexpr (std::is_same_v<T, double>) {
          if (!v.is_number()) fail(src, name + " must be a number in " + f.range());
          const double x = *v.value<double>();
          if (!f.in_range(x)) fail(src, fmt::format("{} = {} is out of range: accepted {}", name, x, f.range()));
          *ptr = x;
        } else {
          if (!v.is_integer()) fail(src, name + " must be an integer in " + f.range());
          const auto x = *v.value<std::int64_t>();
          if (!f.in_range(double(x))) fail(src, fmt::format("{} = {} is out of range: accepted {}", name, x, f.range()));
          *ptr = T(x);
        }
      },
      f.target);
}

// [[campaign.set]]: an array of tables, each one ReplicaSet.
std::vector<double> number_list(const toml::node& v, const std::string& name, double lo, bool lo_open,
                                const std::string& src) {
  const auto* arr = v.as_array();
  if (!arr || arr->empty()) fail(src, "key '" + name + "' must be a non-empty array of numbers");
  std::vector<double> out;
  for (const auto& x : *arr) {
    if (!x.is_number()) fail(src, "key '" + name + "' must hold numbers only");
    const double d = *x.value<double>();
    if (!std::isfinite(d) || (lo_open ? !(d > lo) : !(d >= lo)))
      fail(src, fmt::format("key '{}' holds {}: accepted {}{}, inf)", name, d, lo_open ? "(" : "[", lo));
    out.push_back(d);
  }
  return out;
}

WallParams parse_wall(const toml::table& t, const std::string& src, std::size_t k) {
  WallParams w;
  const std::string at = fmt::format("wall[{}].", k);
  for (auto&& [key, node] : t) {
    const std::string name = at + std::string(key.str());
    if (key == "z") {
      if (!node.is_number() || !std::isfinite(*node.value<double>()))
        fail(src, "key '" + name + "' must be a finite number (the wall's height)");
      w.z = *node.value<double>();
    } else if (key == "side") {
      const auto v = node.value<std::string>();
      if (!v || (*v != "floor" && *v != "ceiling")) fail(src, "key '" + name + "' must be one of \"floor\" \"ceiling\"");
      w.side = *v;
    } else if (key == "material") {
      if (!node.is_integer() || *node.value<std::int64_t>() < 1 || *node.value<std::int64_t>() > 4)
        fail(src, "key '" + name + "' must be an integer in [1, 4] (a [[material]], 1-based)");
      w.material = int(*node.value<std::int64_t>());
    } else {
      fail(src, "unknown key '" + name + "' (accepted: z, side, material)");
    }
  }
  return w;
}

MaterialParams parse_material(const toml::table& t, const std::string& src, std::size_t k) {
  MaterialParams m;
  const std::string at = fmt::format("material[{}].", k);
  bool has_E = false, has_nu = false;
  for (auto&& [key, node] : t) {
    const std::string name = at + std::string(key.str());
    if (key == "E") {
      if (!node.is_number() || !(*node.value<double>() > 0) || !std::isfinite(*node.value<double>()))
        fail(src, "key '" + name + "' must be a number in (0, inf) (Young's modulus)");
      m.E = *node.value<double>();
      has_E = true;
    } else if (key == "nu") {
      if (!node.is_number() || !(*node.value<double>() > -1.0 && *node.value<double>() < 0.5))
        fail(src, "key '" + name + "' must be a number in (-1, 0.5) (Poisson's ratio)");
      m.nu = *node.value<double>();
      has_nu = true;
    } else {
      fail(src, "unknown key '" + name + "' (accepted: E, nu)");
    }
  }
  if (!has_E || !has_nu) fail(src, "[[material]] " + std::to_string(k) + " needs both E and nu");
  return m;
}

ReplicaSet parse_replica_set(const toml::table& t, const std::string& src, std::size_t k) {
  ReplicaSet r;
  const std::string at = fmt::format("campaign.set[{}].", k);
  for (auto&& [key, node] : t) {
    const std::string name = at + std::string(key.str());
    if (key == "slips") {
      r.slips.clear();
      const auto* arr = node.as_array();
      if (!arr) fail(src, "key '" + name + "' must be an array of slip indices (integers >= 0)");
      for (const auto& x : *arr) {
        if (!x.is_integer() || *x.value<std::int64_t>() < 0)
          fail(src, "key '" + name + "' must hold slip indices: integers in [0, campaign.n_slips)");
        r.slips.push_back(int(*x.value<std::int64_t>()));
      }
    } else if (key == "min_slip_size") {
      if (!node.is_number() || !(*node.value<double>() >= 0))
        fail(src, "key '" + name + "' must be a number in [0, inf)");
      r.min_slip_size = *node.value<double>();
    } else if (key == "max_slip_size") {
      if (!node.is_number() || !(*node.value<double>() >= 0) || !std::isfinite(*node.value<double>()))
        fail(src, "key '" + name + "' must be a number in [0, inf) (0: no upper limit)");
      r.max_slip_size = *node.value<double>();
    } else if (key == "min_quiet_after") {
      if (!node.is_number() || !(*node.value<double>() >= 0) || !std::isfinite(*node.value<double>()))
        fail(src, "key '" + name + "' must be a number in [0, inf) (0: any slip)");
      r.min_quiet_after = *node.value<double>();
    } else if (key == "first_slip") {
      if (!node.is_integer() || *node.value<std::int64_t>() < 0 || *node.value<std::int64_t>() > 1000000)
        fail(src, "key '" + name + "' must be an integer in [0, 1000000]");
      r.first_slip = int(*node.value<std::int64_t>());
    } else if (key == "order") {
      const auto v = node.value<std::string>();
      if (!v || (*v != "time" && *v != "size"))
        fail(src, "key '" + name + "' must be one of \"time\" \"size\"");
      r.order = *v;
    } else if (key == "max_slips") {
      if (!node.is_integer() || *node.value<std::int64_t>() < 0)
        fail(src, "key '" + name + "' must be an integer in [0, 1000000]");
      r.max_slips = int(*node.value<std::int64_t>());
    } else if (key == "deltas") {
      r.deltas = number_list(node, name, 0, false, src);
    } else if (key == "qs") {
      r.qs = number_list(node, name, 0, false, src);
      for (double q : r.qs)
        if (q > 1000) fail(src, fmt::format("key '{}' holds {}: accepted [0, 1000]", name, q));
    } else if (key == "tau_max") {
      if (!node.is_number() || !(*node.value<double>() >= 0) || !std::isfinite(*node.value<double>()))
        fail(src, "key '" + name + "' must be a number in [0, inf) (0: replica.tau_max)");
      r.tau_max = *node.value<double>();
    } else {
      fail(src, "unknown key '" + name + "' (accepted: slips, min_slip_size, max_slip_size, min_quiet_after, first_slip, order, max_slips, deltas, qs, tau_max)");
    }
  }
  return r;
}

}  // namespace

void validate_replica(const Params& P, const std::string& src) {
  // The step the replica runs at: its own, or the driven run's.
  const double dt = P.replica.dt > 0 ? P.replica.dt : P.integrate.dt;
  const std::string step = P.replica.dt > 0 ? "replica.dt" : "integrate.dt";
  if (P.replica.sample_every < dt || P.rattler.sample_every < dt)
    fail(src, fmt::format("replica.sample_every = {} and rattler.sample_every = {} must be at least {} = {}",
                          P.replica.sample_every, P.rattler.sample_every, step, dt));
  if (P.replica.collision_sample_every > 0 && P.replica.collision_sample_every < dt)
    fail(src, fmt::format("replica.collision_sample_every = {} must be 0 (off) or at least {} = {}",
                          P.replica.collision_sample_every, step, dt));
  if (P.replica.dtau < P.replica.sample_every)
    fail(src, fmt::format("replica.dtau = {} must be at least replica.sample_every = {}", P.replica.dtau,
                          P.replica.sample_every));
}

void validate(const Params& P, const std::string& src) {
  const double r_list = P.scene.d + P.integrate.skin;
  if (P.scene.Lx <= 2 * r_list || P.scene.Ly <= 2 * r_list)
    fail(src, fmt::format("scene.Lx = {} and scene.Ly = {} must both exceed 2 (scene.d + integrate.skin) = {}",
                          P.scene.Lx, P.scene.Ly, 2 * r_list));
  if (P.scene.plate_roughness >= P.scene.d)
    fail(src, fmt::format("scene.plate_roughness = {} must be in [0, scene.d = {})", P.scene.plate_roughness, P.scene.d));
  if (P.scene.plate_block_overlap >= P.scene.d)
    fail(src, fmt::format("scene.plate_block_overlap = {} must be below scene.d = {}", P.scene.plate_block_overlap,
                          P.scene.d));
  if (0.5 * P.scene.plate_roughness >= P.scene.d - P.scene.plate_block_overlap)
    fail(src, "scene.plate_roughness / 2 must be below scene.d - scene.plate_block_overlap");
  if (P.contact.gamma_n > 0 && P.contact.damping != "mass_velocity")
    fail(src, fmt::format("contact.gamma_n = {} needs contact.damping = \"mass_velocity\" (with \"restitution\" eta "
                          "comes from contact.e per pair)", P.contact.gamma_n));
  const bool material = P.contact.normal == "hertz_material";
  if (material != (P.contact.damping == "tsuji"))
    fail(src, "contact.normal = \"hertz_material\" takes contact.damping = \"tsuji\", and tsuji only hertz_material");
  if (material && P.materials.empty())
    fail(src, "contact.normal = \"hertz_material\" needs its materials: [[material]] tables with E and nu (1 to 4)");
  if (P.materials.size() > 4) fail(src, fmt::format("{} [[material]] tables: accepted 1 to 4", P.materials.size()));
  if (P.contact.tangential == "mindlin" && !material)
    fail(src, "contact.tangential = \"mindlin\" composes with contact.normal = \"hertz_material\" only");
  if (material && P.contact.mu > 0 && P.contact.tangential != "mindlin")
    fail(src, "contact.normal = \"hertz_material\" with contact.mu > 0 takes contact.tangential = \"mindlin\"");
  for (std::size_t k = 0; k < P.walls.size(); ++k)
    if (material && P.walls[k].material > int(P.materials.size()))
      fail(src, fmt::format("wall[{}].material = {}: accepted [1, {}] (the [[material]] tables)", k, P.walls[k].material,
                            P.materials.size()));
  if (P.contact.lammps_coefficients && P.contact.normal != "hertz")
    fail(src, "contact.lammps_coefficients = true gives gran/hertz/history's coefficients: it needs contact.normal = \"hertz\"");
  if (P.contact.rolling == "sds" && !(P.contact.mu > 0))
    fail(src, "contact.rolling = \"sds\" needs contact.mu > 0: the rolling law acts on spins, and grains spin only "
              "with the tangential history");
  if (P.prepare.spacing <= P.scene.d)
    fail(src, fmt::format("prepare.spacing = {} must exceed scene.d = {} (grains may not start overlapping)",
                          P.prepare.spacing, P.scene.d));
  for (std::size_t n = 0; n < P.campaign.sets.size(); ++n) {
    const auto& set = P.campaign.sets[n];
    for (int k : set.slips)
      if (k >= P.campaign.n_slips)
        fail(src, fmt::format("campaign.set slips holds {}: accepted [0, campaign.n_slips = {})", k, P.campaign.n_slips));
    const double tau_max = set.tau_max > 0 ? set.tau_max : P.replica.tau_max;
    for (double delta : set.deltas)
      if (!(delta < tau_max))
        fail(src, fmt::format("campaign.set[{}].deltas holds {}: accepted [0, tau_max = {}) (the set's tau_max, or "
                              "replica.tau_max)", n, delta, tau_max));
  }
  if (P.rattler.window < P.rattler.sample_every)
    fail(src, fmt::format("rattler.window = {} must be at least rattler.sample_every = {}", P.rattler.window,
                          P.rattler.sample_every));
  if (P.run.sample_every < P.integrate.dt)
    fail(src, fmt::format("run.sample_every = {} must be at least integrate.dt = {}", P.run.sample_every, P.integrate.dt));
  if (P.contact.mu > 0 && P.integrate.method != "velocity_verlet")
    fail(src, fmt::format("integrate.method = \"{}\" cannot run with contact.mu = {} > 0 (contact histories advance "
                          "once per accepted step and rotation is integrated by velocity Verlet only): accepted with "
                          "friction \"velocity_verlet\"", P.integrate.method, P.contact.mu));
}

namespace {
Params parse_case_text(const std::string& text, const std::string& src, bool stored) {
  toml::table tbl;
  try {
    tbl = toml::parse(text, src);
  } catch (const toml::parse_error& e) {
    fail(src, fmt::format("line {}: {}", e.source().begin.line, e.description()));
  }
  Params P;
  const std::vector<Field> fields = schema(P);
  for (auto&& [sec_key, sec_node] : tbl) {
    const std::string sec(sec_key.str());
    if (sec == "material") {
      const auto* arr = sec_node.as_array();
      if (!arr || !arr->is_array_of_tables()) fail(src, "'material' must be an array of tables [[material]]");
      for (std::size_t k = 0; k < arr->size(); ++k) P.materials.push_back(parse_material(*arr->get(k)->as_table(), src, k));
      continue;
    }
    if (sec == "wall") {
      const auto* arr = sec_node.as_array();
      if (!arr || !arr->is_array_of_tables()) fail(src, "'wall' must be an array of tables [[wall]]");
      for (std::size_t k = 0; k < arr->size(); ++k) P.walls.push_back(parse_wall(*arr->get(k)->as_table(), src, k));
      continue;
    }
    std::string known;
    bool section_known = false;
    for (const auto& f : fields)
      if (sec == f.section) { section_known = true; known += (known.empty() ? "" : ", ") + std::string(f.key); }
    if (!section_known)
      fail(src, "unknown section [" + sec + "] (accepted: scene, contact, drive, integrate, prepare, run, rattler, replica, campaign, output, gravity, [[wall]], [[material]])");
    if (!sec_node.is_table()) fail(src, "'" + sec + "' must be a [section] table");
    for (auto&& [key, node] : *sec_node.as_table()) {
      if (sec == "campaign" && key == "set") {
        const auto* arr = node.as_array();
        if (!arr || !arr->is_array_of_tables()) fail(src, "'campaign.set' must be an array of tables [[campaign.set]]");
        P.campaign.sets.clear();
        for (std::size_t k = 0; k < arr->size(); ++k) P.campaign.sets.push_back(parse_replica_set(*arr->get(k)->as_table(), src, k));
        continue;
      }
      const std::string key_name(key.str());  // a structured binding cannot be captured before C++20
      const auto it = std::find_if(fields.begin(), fields.end(),
                                   [&](const Field& f) { return sec == f.section && key_name == f.key; });
      if (it == fields.end())
        fail(src, "unknown key '" + sec + "." + std::string(key.str()) + "' (accepted in [" + sec + "]: " + known + (sec == "campaign" ? ", [[campaign.set]]" : "") + ")");
      assign(*it, node, src);
    }
  }
  // Stored parameters are a complete dump of their writer's; one without
  // contact.mu was written before friction existed, by the frictionless model.
  if (stored && !tbl["contact"]["mu"]) P.contact.mu = 0.0;
  validate(P, src);
  return P;
}
}  // namespace

Params parse_case(const std::string& text, const std::string& src) { return parse_case_text(text, src, false); }
Params parse_stored_case(const std::string& text, const std::string& src) { return parse_case_text(text, src, true); }

Params load_case_or_defaults(const std::string& path) {
  if (path.empty()) return Params{};
  return load_case(path);
}

void apply_overrides(Params& P, const Overrides& o) {
  if (o.out_dir) P.output.dir = *o.out_dir;
  if (o.prefix) P.output.prefix = *o.prefix;
  if (o.delta) P.replica.delta = *o.delta;
  if (o.Q) P.replica.Q = *o.Q;
  if (o.tau_max) P.replica.tau_max = *o.tau_max;
  if (o.bins_per_decade) P.replica.bins_per_decade = *o.bins_per_decade;
  if (o.workers) P.campaign.workers = *o.workers;
  if (o.snapshots) P.replica.snapshots = true;
}

Params load_case(const std::string& path, bool stored) {
  std::ifstream in(path);
  if (!in) throw CaseError(path + ": cannot open the case file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case_text(ss.str(), path, stored);
}

nlohmann::json params_to_json(const Params& P0) {
  Params P = P0;
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : schema(P))
    std::visit([&](auto* ptr) { j[f.section][f.key] = *ptr; }, f.target);
  j["campaign"]["set"] = nlohmann::json::array();
  for (const auto& r : P.campaign.sets)
    j["campaign"]["set"].push_back({{"slips", r.slips}, {"min_slip_size", r.min_slip_size}, {"max_slips", r.max_slips},
                                    {"deltas", r.deltas}, {"qs", r.qs}});
  for (std::size_t n = 0; n < P.campaign.sets.size(); ++n) {  // written only when set: older manifests stay as they were
    const ReplicaSet& r = P.campaign.sets[n];
    if (r.tau_max > 0) j["campaign"]["set"][n]["tau_max"] = r.tau_max;
    if (r.max_slip_size > 0) j["campaign"]["set"][n]["max_slip_size"] = r.max_slip_size;
    if (r.min_quiet_after > 0) j["campaign"]["set"][n]["min_quiet_after"] = r.min_quiet_after;
    if (r.first_slip > 0) j["campaign"]["set"][n]["first_slip"] = r.first_slip;
    if (r.order != "time") j["campaign"]["set"][n]["order"] = r.order;
  }
  if (!P.walls.empty()) {  // written only when set, as the sets' keys
    j["wall"] = nlohmann::json::array();
    for (const auto& w : P.walls) j["wall"].push_back({{"z", w.z}, {"side", w.side}, {"material", w.material}});
  }
  if (!P.materials.empty()) {
    j["material"] = nlohmann::json::array();
    for (const auto& m : P.materials) j["material"].push_back({{"E", m.E}, {"nu", m.nu}});
  }
  return j;
}

std::string params_to_toml(const Params& P0) {
  Params P = P0;
  std::string out, section;
  for (const auto& f : schema(P)) {
    if (section != f.section) {
      section = f.section;
      out += (out.empty() ? "" : "\n") + fmt::format("[{}]\n", section);
    }
    std::visit(
        [&](auto* ptr) {
          using T = std::remove_pointer_t<decltype(ptr)>;
          if constexpr (std::is_same_v<T, std::string>) out += fmt::format("{} = \"{}\"", f.key, *ptr);
          else if constexpr (std::is_same_v<T, bool>) out += fmt::format("{} = {}", f.key, *ptr ? "true" : "false");
          else if constexpr (std::is_same_v<T, double>) {
            std::string v = fmt::format("{}", *ptr);
            if (v.find_first_of(".eEn") == std::string::npos) v += ".0";  // keep it a TOML float
            out += fmt::format("{} = {}", f.key, v);
          } else out += fmt::format("{} = {}", f.key, *ptr);
        },
        f.target);
    out += fmt::format("    # {}\n", f.range());
  }
  auto num = [](double x) {
    std::string v = fmt::format("{}", x);
    return v.find_first_of(".eEn") == std::string::npos ? v + ".0" : v;  // keep it a TOML float
  };
  auto list = [&](const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : ", ") + num(x);
    return "[" + s + "]";
  };
  for (const auto& r : P.campaign.sets) {
    std::string slips;
    for (int k : r.slips) slips += (slips.empty() ? "" : ", ") + std::to_string(k);
    out += "\n[[campaign.set]]    # one replica per (slip, delta, Q); slips empty: every slip of size >= min_slip_size\n";
    out += "slips = [" + slips + "]\n";
    out += "min_slip_size = " + num(r.min_slip_size) + "\n";
    out += "max_slip_size = " + num(r.max_slip_size) + "    # 0: no upper limit; else S < this\n";
    out += "min_quiet_after = " + num(r.min_quiet_after) + "    # 0: any; else the next slip starts at least this long after\n";
    out += fmt::format("first_slip = {}    # only slips of index >= this\n", r.first_slip);
    out += "order = \"" + r.order + "\"    # \"time\": the first max_slips; \"size\": the largest max_slips\n";
    out += fmt::format("max_slips = {}    # 0: no limit\n", r.max_slips);
    out += "deltas = " + list(r.deltas) + "\n";
    out += "qs = " + list(r.qs) + "\n";
    if (r.tau_max > 0) out += "tau_max = " + num(r.tau_max) + "    # this set's replicas (0: replica.tau_max)\n";
  }
  for (const auto& w : P.walls) {
    out += "\n[[wall]]    # a flat wall normal to z\n";
    out += "z = " + num(w.z) + "\n";
    out += "side = \"" + w.side + "\"    # \"floor\": grains above it; \"ceiling\": below\n";
    out += fmt::format("material = {}    # hertz_material: its [[material]], 1-based\n", w.material);
  }
  for (const auto& m : P.materials) {
    out += "\n[[material]]    # hertz_material: Young's modulus and Poisson's ratio\n";
    out += "E = " + num(m.E) + "\n";
    out += "nu = " + num(m.nu) + "\n";
  }
  return out;
}

}  // namespace granref
