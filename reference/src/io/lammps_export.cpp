#include "granref/io/lammps_export.hpp"

#include <cmath>
#include <array>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granref/io/output.hpp"

namespace granref {

namespace {

// scene.data for atom_style sphere (LAMMPS) and granular (LIGGGHTS): the same columns.
std::string data_file(const System& s) {
  const Particles& p = s.p;
  const double d = s.contact.d;
  const double density = s.m / (M_PI * d * d * d / 6.0);  // equal spheres: every particle has mass m
  const bool own = own_sizes(s);
  // Own sizes: each particle's diameter; a grain's own mass; a top-plate
  // member its share of M (fix rigid sums them); a fixed sphere (frozen, its
  // mass unused) the grains' unit density.
  const std::size_t n_top = s.top.end - s.top.begin;
  auto diameter_of = [&](std::size_t i) { return own ? 2.0 * p.radius[i] : d; };
  auto density_of = [&](std::size_t i) {
    if (!own) return density;
    const double di = 2.0 * p.radius[i], vol = M_PI * di * di * di / 6.0;
    if (p.body[i] == Body::grain) return p.mass[i] / vol;
    if (p.body[i] == Body::top_plate) return s.top.M / double(n_top) / vol;
    return s.m / (M_PI * d * d * d / 6.0);
  };
  const bool pz = s.box.periodic_z();
  double zlo = 1e300, zhi = -1e300;
  for (double z : p.z) { zlo = std::min(zlo, z); zhi = std::max(zhi, z); }
  const Box& b = s.box;
  const double reach = s.contact.max_contact_distance();
  if (pz) { zlo = b.zlo; zhi = b.zlo + b.Lz; } else { zlo -= 2 * reach; zhi += 2 * reach; }
  std::string data = "LAMMPS data file written by granref " GRANREF_VERSION "\n\n";
  // atom types: granref's body kinds (1 grain, 2 fixed, 3 top plate), or
  // with materials (hertz_material, grains only) material k as type k + 1
  const bool by_material = s.contact.normal == contact::Normal::hertz_material;
  const int n_types = by_material ? s.contact.n_materials : 3;
  auto type_of = [&](std::size_t i) { return by_material ? (p.material.empty() ? 0 : int(p.material[i])) + 1 : int(p.body[i]) + 1; };
  data += fmt::format("{} atoms\n{} atom types\n\n", p.size(), n_types);
  data += fmt::format("{} {} xlo xhi\n{} {} ylo yhi\n{} {} zlo zhi\n\nAtoms # sphere\n\n", b.xlo, b.xlo + b.Lx, b.ylo,
                      b.ylo + b.Ly, zlo, zhi);
  // Image flags: the unwrapped positions, so that xcm(top,x) (the spring's
  // anchor) and fix rigid see the plate whole after members crossed a face.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ix = b.image(p.x[i], 0), iy = b.image(p.y[i], 1), iz = b.image(p.z[i], 2);
    data += fmt::format("{} {} {} {} {} {} {} {} {} {}\n", particle_id(s, i), type_of(i), diameter_of(i), density_of(i),
                        b.wrap(p.x[i], 0), b.wrap(p.y[i], 1), b.wrap(p.z[i], 2), (long long)ix, (long long)iy,
                        (long long)iz);
  }
  data += "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {  // the top plate's members: the plate's velocity
    const Velocity v = state_velocity(s, i);
    data += fmt::format("{} {} {} {} {} {} {}\n", particle_id(s, i), v.x, v.y, v.z, p.wx[i], p.wy[i], p.wz[i]);
  }
  return data;
}

// Both codes' boundary line: periodic in x and y; z periodic as the box's, else open (m).
std::string boundary(const System& s) { return fmt::format("boundary p p {}\n", s.box.periodic_z() ? "p" : "m"); }

// Both codes' decks read the data file and name the groups by granref's
// body kinds; with materials (grains only) grains are every type, and
// grains_k those of material k.
constexpr const char* read_and_group =
    "read_data scene.data\ngroup grains type 1\ngroup bottom type 2\ngroup top type 3\n";
std::string read_and_group_of(const System& s) {
  if (s.contact.normal != contact::Normal::hertz_material) return read_and_group;
  std::string out = "read_data scene.data\ngroup grains type 1:" + std::to_string(s.contact.n_materials) + "\n";
  for (int k = 0; k < s.contact.n_materials; ++k) out += fmt::format("group grains_{} type {}\n", k, k + 1);
  return out + "group bottom empty\ngroup top empty\n";
}

// What follows the pair style in both codes' decks: neighbours, the step, the
// plate, the integration, the dump and the run.
// liggghts: LIGGGHTS' older dialect (one dump format for the whole row, no thermo keyword time).
std::string deck_tail(const System& s, const Params& P, long long steps, long long dump_every, long long series_every,
                      bool liggghts, const std::string& walls_and_gravity = "") {
  const std::size_t n_top = s.top.end - s.top.begin;
  // The spring end starts at X_end; X there is the top plate's centre of mass,
  // granref's X is its reference point: the offset is the members' mean offset.
  double ox = 0.0;
  for (double o : s.top.ox) ox += o / double(n_top);
  const bool has_top = n_top > 0, has_fixed = s.bottom_end > s.bottom_begin;  // a collision scene: no top plate
  std::string deck;
  // (the plates' own pairs excluded; with materials the types are materials, and there are no plates)
  if (s.contact.normal == contact::Normal::hertz_material)
    deck += fmt::format("neighbor {} bin\nneigh_modify delay 0 every 1 check yes\n", P.integrate.skin);
  else
    deck += fmt::format("neighbor {} bin\nneigh_modify delay 0 every 1 check yes exclude type 2 2 exclude type 3 3\n",
                        P.integrate.skin);
  deck += fmt::format("timestep {}\n", P.integrate.dt);
  if (has_top) {
    // The plate's unwrapped centre of mass. LAMMPS' fix rigid keeps its
    // members' image flags, so the group's xcm is whole; LIGGGHTS' does not,
    // and its xcm jumps by Lx when the plate crosses the periodic x face (the
    // spring then pulls by k_m Lx and the plate runs away): there the rigid
    // body's own position (column 1 of fix rigid's array) and image count
    // (column 13) give it.
    const std::string X = liggghts ? "(f_plate[1][1]+f_plate[1][13]*lx)" : "xcm(top,x)";
    deck += fmt::format("variable Xend equal {}+{}*time\n", s.X_end + ox, s.V_d);
    deck += fmt::format("variable fx equal {}*(v_Xend-{})/{}\n", s.k_m, X, n_top);
    deck += fmt::format("variable fz equal {}\n", -s.pressure_force / double(n_top));
    deck += "fix drive top addforce v_fx 0.0 v_fz\n";
    deck += "fix plate top rigid single force * on off on torque * off off off\n";
    if (series_every > 0) {
      deck += fmt::format("variable pstep equal step\nvariable pX equal {0}\nvariable pVX equal vcm(top,x)\n"
                          "variable pF equal {1}*(v_Xend-{0})\n", X, s.k_m);
      deck += fmt::format("fix series all print {} \"${{pstep}} ${{pX}} ${{pVX}} ${{pF}}\" file plate.series screen no "
                          "title \"# step X VX F_spring\"\n", series_every);
    }
  }
  deck += "fix move grains nve/sphere\n";
  deck += walls_and_gravity;
  // Frozen: the pair style then takes m_eff = m against these, as granref's immovable spheres.
  if (has_fixed) deck += "fix still bottom freeze\n";
  if (dump_every > 0) {
    deck += fmt::format("dump forces all custom {} dump.forces id type x y z vx vy vz omegax omegay omegaz fx fy fz "
                        "tqx tqy tqz\n", dump_every);
    if (liggghts) {
      std::string f = "%d %d";
      for (int k = 0; k < 15; ++k) f += " %.17g";
      deck += "dump_modify forces sort id format \"" + f + "\"\n";
    } else {
      deck += "dump_modify forces sort id format float %.17g\n";
    }
  }
  deck += liggghts ? "thermo 1000\n" : "thermo 1000\nthermo_style custom step time ke pe\n";  // LIGGGHTS: its default columns
  deck += fmt::format("run {}\n", steps);
  return deck;
}

// Writes <dir>/scene.data and <dir>/in.granref (atomically).
LammpsExport write_scene(const System& s, const std::string& dir, const std::string& deck) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  LammpsExport out;
  out.data = (fs::path(dir) / "scene.data").string();
  write_file_atomic(out.data, data_file(s));
  out.deck = (fs::path(dir) / "in.granref").string();
  write_file_atomic(out.deck, deck);
  return out;
}

// The pair style of granref's contact model in LAMMPS. gran/hooke(/history)
// and gran/hertz/history take one gamma_n (granref's mass_velocity damping);
// gran/hertz/history writes the Hertzian factor as sqrt(delta R_i R_j /
// (R_i + R_j)) = sqrt(delta d / 4), granref as sqrt(delta / d), so every
// coefficient is granref's times 2/d (contact/hertz.hpp). A rolling model
// needs pair granular: hooke with mass_velocity damping, the tangential
// linear_history (its damping as a multiple of the normal one:
// gamma_t / gamma_n) and rolling sds (k_r, gamma_r, mu_r); it rotates the
// histories and puts the tangential torque's lever at R - delta/2 where
// granref projects and uses R (docs/model.md "Rolling resistance").
// The walls (fix wall/gran, the pair style's law: wall_style and its
// arguments) and gravity (fix gravity), in granref's order: the walls'
// forces after the pairs', gravity last.
std::string material_law(const contact::ContactModel& c, int a, int b, bool explicit_pair);
// fix gravity on the grains, in both codes' dialect (empty without gravity).
std::string gravity_fix(const System& s) {
  if (!gravity_on(s)) return "";
  const double g = std::sqrt(s.gravity[0] * s.gravity[0] + s.gravity[1] * s.gravity[1] + s.gravity[2] * s.gravity[2]);
  return fmt::format("fix gravity grains gravity {} vector {} {} {}\n", g, s.gravity[0], s.gravity[1], s.gravity[2]);
}
// (With materials one fix per wall and material: LAMMPS' fix wall/gran has
// one law for every atom of its group.)
std::string walls_and_gravity(const System& s, const std::string& wall_law) {
  std::string out;
  const bool by_material = s.contact.normal == contact::Normal::hertz_material;
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const Wall& wall = s.walls[w];
    const std::string plane = fmt::format("zplane {} {}", wall.side > 0 ? fmt::format("{}", wall.z) : "NULL",
                                          wall.side > 0 ? "NULL" : fmt::format("{}", wall.z));
    if (!by_material) {
      out += fmt::format("fix wall{} grains wall/gran {} {}\n", w, wall_law, plane);
      continue;
    }
    for (int k = 0; k < s.contact.n_materials; ++k)
      out += fmt::format("fix wall{}_{} grains_{} wall/gran granular {} {}\n", w, k, k,
                         material_law(s.contact, k, wall.material, true), plane);
  }
  return out + gravity_fix(s);
}

// pair granular's arguments for the materials a and b of hertz_material
// (the damping's coefficient: tsuji takes the restitution e itself).
// explicit: E and 8 G* given as E = 2 E*, nu = 0 and k_t (a wall's fix, and
// a pair of two materials: LAMMPS mixes neither as granref does).
std::string material_law(const contact::ContactModel& c, int a, int b, bool explicit_pair) {
  const contact::MaterialPair& mp = c.material_pairs[std::size_t(a)][std::size_t(b)];
  const contact::Material& A = c.materials[std::size_t(a)];
  const bool own = a == b && !explicit_pair;
  const std::string normal = own ? fmt::format("hertz/material {} {} {}", A.E, c.tsuji_e, A.nu)
                                 : fmt::format("hertz/material {} {} 0.0", 2.0 * (0.75 * mp.k_hertz), c.tsuji_e);
  const std::string tangential =
      c.friction() ? fmt::format("tangential mindlin {} {} {}", own ? std::string("NULL") : fmt::format("{}", mp.k_mindlin),
                                 c.gamma_t_ratio, c.tangential.mu)
                   : std::string("tangential linear_nohistory 0.0 0.0");
  return normal + " damping tsuji " + tangential + (c.clamp ? " limit_damping" : "");
}

// The pair style's deck lines and, for fix wall/gran, the same law's
// wall style and arguments.
struct PairStyle {
  std::string lines, wall;
};
PairStyle pair_style(const contact::ContactModel& c, double gamma_n) {
  const auto& tan = c.tangential;
  // gran/* and pair granular's mass_velocity take one gamma_n for every pair;
  // granref's restitution damping of grains of their own sizes gives each
  // pair its own (eta = 2 zeta sqrt(m_eff k_n)).
  if (c.sizes == contact::Sizes::per_particle && c.damping == contact::Damping::restitution)
    throw LawNotExported("export-lammps: grains of their own sizes with contact.damping = \"restitution\" give every "
                         "pair its own gamma_n = 2 zeta sqrt(k_n / m_eff), which LAMMPS' one gamma_n cannot express; "
                         "set contact.damping = \"mass_velocity\"");
  if (c.normal == contact::Normal::hertz_material) {
    if (c.rolling_on())
      throw LawNotExported("export-lammps: hertz_material with rolling is not exported (pair granular turns psi keeping "
                           "its length, granref projects it)");
    // One pair_coeff per pair of materials (types k + 1). For k == l, LAMMPS
    // mixes (4/3) E* and 8 G* from the material's own E and nu as granref
    // does; for k != l its mixing differs (no 4/3, geometric means of 8 G*),
    // so the pair is given as a material of E = 2 E*, nu = 0 (whose own E* is
    // E*) and the tangential stiffness 8 G* explicitly.
    std::string lines = "pair_style granular\n";
    for (int a = 0; a < c.n_materials; ++a)
      for (int b = a; b < c.n_materials; ++b)
        lines += fmt::format("pair_coeff {} {} {}\n", a + 1, b + 1, material_law(c, a, b, a != b));
    return {lines, ""};
  }
  // contact.clamp: LAMMPS' limit_damping (the normal force set to 0 where it
  // would pull), the same keyword after the law in pair_style, pair granular's
  // pair_coeff and fix wall/gran.
  const std::string limit = c.clamp ? " limit_damping" : "";
  if (c.rolling_on()) {
    if (c.normal != contact::Normal::hooke)
      throw LawNotExported("export-lammps: a rolling model is exported with pair granular's hooke only");
    const std::string law = fmt::format("hooke {} {} tangential linear_history {} {} {} damping mass_velocity rolling sds "
                                        "{} {} {}{}", c.k_n, gamma_n, tan.k_t, tan.gamma_t / gamma_n, tan.mu, c.roll.k_r,
                                        c.roll.gamma_r, c.roll.mu_r, limit);
    return {"pair_style granular\npair_coeff * * " + law + "\n", "granular " + law};
  }
  if (c.normal == contact::Normal::hertz) {
    const double f = 2.0 / c.d;
    const std::string law =
        fmt::format("{} {} {} {} {} 1{}", f * c.k_n, f * tan.k_t, f * gamma_n, f * tan.gamma_t, tan.mu, limit);
    return {"pair_style gran/hertz/history " + law + "\npair_coeff * *\n", "hertz/history " + law};
  }
  if (c.friction()) {  // Silbert's law: shear history, k_t, gamma_t per unit m_eff, Coulomb mu (dampflag 1)
    const std::string law = fmt::format("{} {} {} {} {} 1{}", c.k_n, tan.k_t, gamma_n, tan.gamma_t, tan.mu, limit);
    return {"pair_style gran/hooke/history " + law + "\npair_coeff * *\n", "hooke/history " + law};
  }
  const std::string law = fmt::format("{} 0.0 {} 0.0 0.0 0{}", c.k_n, gamma_n, limit);
  return {"pair_style gran/hooke " + law + "\npair_coeff * *\n", "hooke " + law};
}

}  // namespace

LammpsExport export_lammps(const System& s, const Params& P, const std::string& dir, long long steps,
                           long long dump_every, long long series_every) {
  if (s.contact.normal == contact::Normal::hertz_material && (s.bottom_end > s.bottom_begin || s.top.present))
    throw LawNotExported("export-lammps: hertz_material is exported for grains and walls only (its atom types are "
                         "its materials): this state has fixed spheres or a top plate");
  // the grain-grain gamma_n of the tables; with own sizes the one mass_velocity gamma_n
  const double gamma_n = own_sizes(s) ? s.contact.gamma_n : s.contact.eta_grain_grain() / s.contact.m_eff_grain_grain();
  std::string deck;
  deck += fmt::format("# granref {}: a granref state, for LAMMPS (docs/validation-of-other-codes.md)\n", GRANREF_VERSION);
  deck += "units lj\natom_style sphere\ndimension 3\n" + boundary(s) + "newton on\ncomm_modify vel yes\n";
  deck += read_and_group_of(s);
  const PairStyle style = pair_style(s.contact, gamma_n);
  deck += style.lines;
  deck += deck_tail(s, P, steps, dump_every, series_every, false, walls_and_gravity(s, style.wall));
  LammpsExport out = write_scene(s, dir, deck);
  out.gamma_n = gamma_n;
  return out;
}

void export_adapter_input(const System& s, const Params& P, const std::string& dir, long long steps,
                          long long dump_every, long long series_every) {
  namespace fs = std::filesystem;
  const auto& c = s.contact;
  using nlohmann::json;
  auto table = [&](auto value) {
    json t = json::array();
    for (int a = 0; a < n_body_kinds; ++a) {
      json row = json::array();
      for (int b = 0; b < n_body_kinds; ++b) row.push_back(value(a, b));
      t.push_back(row);
    }
    return t;
  };
  const bool materials = c.normal == contact::Normal::hertz_material;
  json law = {{"normal", contact::name_of(c.normal)},
              {"damping", contact::name_of(c.damping)},
              {"own_sizes", own_sizes(s)},
              {"d", c.d},
              {"k_n", c.k_n},
              // the mass_velocity convention's one gamma_n (eta = m_eff gamma_n), as export_lammps writes it
              {"gamma_n", own_sizes(s) ? c.gamma_n : c.eta_grain_grain() / c.m_eff_grain_grain()},
              {"limit_damping", c.clamp}};
  if (!materials) {
    law["eta_n"] = table([&](int a, int b) { return c.eta[a][b]; });
    law["m_eff"] = table([&](int a, int b) { return c.m_eff[a][b]; });
    law["interacts"] = table([&](int a, int b) { return bool(c.interacts[a][b]); });
  } else {
    json mats = json::array();
    for (int k = 0; k < c.n_materials; ++k)
      mats.push_back({{"E", c.materials[std::size_t(k)].E}, {"nu", c.materials[std::size_t(k)].nu}});
    law["materials"] = mats;
    law["tsuji_e"] = c.tsuji_e;
    law["gamma_t_ratio"] = c.gamma_t_ratio;
  }
  law["tangential"] = {{"model", contact::name_of(c.tangential_slot())},
                       {"k_t", c.friction() ? c.tangential.k_t : 0.0},
                       {"gamma_t", c.friction() ? c.tangential.gamma_t : 0.0},
                       {"mu", c.friction() ? c.tangential.mu : 0.0},
                       {"lever", "R: the force acts at each sphere's radius from its centre"}};
  law["rolling"] = {{"model", contact::name_of(c.rolling_on() ? contact::Rolling::sds : contact::Rolling::none)}, {"k_r", c.roll.k_r}, {"gamma_r", c.roll.gamma_r},
                    {"mu_r", c.roll.mu_r}};
  json walls = json::array();
  for (const Wall& w : s.walls) walls.push_back({{"z", w.z}, {"side", w.side > 0 ? "floor" : "ceiling"}, {"material", w.material}});
  json top = nullptr;
  const std::size_t n_top = s.top.end - s.top.begin;
  if (s.top.present && n_top > 0) {
    double ox = 0.0;
    for (double o : s.top.ox) ox += o / double(n_top);
    top = {{"type", 3}, {"members", n_top}, {"mass", s.top.M},
           {"rigid", "one rigid body, translating in x and z, not rotating"},
           {"spring", {{"k_m", s.k_m}, {"end_at_t0", s.X_end + ox}, {"V_d", s.V_d},
                       {"force_x", "k_m (end_at_t0 + V_d t - X), X the plate's centre of mass in x, unwrapped"}}},
           {"force_z", -s.pressure_force}};
  }
  json j = {
      {"protocol", "granref-adapter/1"},
      {"units", "those of the data file and of this file's numbers: any consistent set (granref's reduced units d, m, k_m for its own scenes; SI, m kg s Pa, for the Chung-Ooi tests)"},
      {"data_file", "scene.data"},
      {"atom_style", "sphere: id type diameter density x y z ix iy iz; Velocities: id vx vy vz wx wy wz"},
      {"types", materials ? json("type k: material k (grains only)")
                          : json({{"1", "grain (time-integrated)"}, {"2", "fixed sphere (never moves; infinite mass)"},
                                  {"3", "top-plate sphere (one rigid body, see plate)"}})},
      {"types_present", [&] {
         std::array<bool, 64> seen{};
         for (std::size_t i = 0; i < s.p.size(); ++i)
           seen[std::size_t(materials ? (s.p.material.empty() ? 0 : int(s.p.material[i])) : int(s.p.body[i]))] = true;
         json t = json::array();
         for (int k = 0; k < 64; ++k)
           if (seen[std::size_t(k)]) t.push_back(k + 1);
         return t;
       }()},
      {"periodic", {true, true, s.box.periodic_z()}},
      {"law", law},
      {"walls", walls},
      {"gravity", {s.gravity[0], s.gravity[1], s.gravity[2]}},
      {"fixed_spheres", s.bottom_end > s.bottom_begin},
      {"plate", top},
      {"run", {{"dt", P.integrate.dt}, {"steps", steps}, {"dump_every", dump_every}, {"series_every", series_every},
               {"skin", P.integrate.skin}}},
      {"outputs",
       {{"dump.forces", "a LAMMPS custom dump, columns id type x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz, "
                        "sorted by id, 17 significant digits, at step 0 and every dump_every steps (none if 0)"},
        {"plate.series", "series_every > 0: '# step X VX F_spring' then one row every series_every steps"},
        {"not_run.txt", "one line, the reason, when the code cannot express this case (exit 0)"}}}};
  fs::create_directories(dir);
  write_file_atomic((fs::path(dir) / "scene.data").string(), data_file(s));
  write_file_atomic((fs::path(dir) / "case.json").string(), j.dump(2) + "\n");
}

// hertz_material for LIGGGHTS: `pair_style gran model hertz tangential
// history`, its atom types granref's materials, Young's modulus and Poisson's
// ratio per type (LIGGGHTS mixes Y* and G* as granref does). Its normal
// dashpot, 2 sqrt(5/6) |beta| sqrt(S_n m*) with S_n = 2 Y* a and beta =
// ln e / sqrt(ln^2 e + pi^2) of a restitution per type pair, is sqrt(5) |beta|
// sqrt(m* k) with k = (4/3) Y* a: Tsuji's form, so granref's alpha is written
// as the restitution of |beta| = alpha / sqrt(5). No tangential dashpot (off),
// limitForce as contact.clamp; one fix wall/gran per wall over every grain,
// its material the primitive wall's atom type (LIGGGHTS looks the pair up by
// type, where LAMMPS' fix needs one per material).
LammpsExport export_liggghts_material(const System& s, const Params& P, const std::string& dir, long long steps,
                                      long long dump_every, long long series_every) {
  const auto& t = s.contact;
  if (s.bottom_end > s.bottom_begin || s.top.present)
    throw LawNotExported("export-liggghts: hertz_material is exported for grains and walls only (its atom types are "
                         "its materials): this state has fixed spheres or a top plate");
  if (t.rolling_on() || (t.friction() && t.gamma_t_ratio != 0.0))
    throw LawNotExported("export-liggghts: LIGGGHTS' hertz model has its own tangential dashpot (2 sqrt(5/6) |beta| "
                         "sqrt(S_t m*)), not a multiple of the normal one's, and no rolling: gamma_t_ratio must be 0");
  const double beta = t.tsuji_alpha / std::sqrt(5.0);
  const double e_liggghts = beta < 1.0 ? std::exp(-M_PI * beta / std::sqrt(1.0 - beta * beta)) : 0.0;
  if (!(e_liggghts > 0.05))
    throw LawNotExported(fmt::format("export-liggghts: Tsuji's alpha {} needs LIGGGHTS' coefficientRestitution {}, "
                                     "outside the (0.05, 1] it accepts", t.tsuji_alpha, e_liggghts));
  const int n = t.n_materials;
  std::string deck;
  deck += fmt::format("# granref {}: a granref state, for LIGGGHTS (docs/validation-of-other-codes.md)\n", GRANREF_VERSION);
  deck += "units lj\natom_style granular\natom_modify map array\ndimension 3\n" + boundary(s) +
          "newton off\ncommunicate single vel yes\n";
  std::string groups = read_and_group_of(s);  // (LIGGGHTS has no empty groups: no plates here to need them)
  groups.erase(groups.find("group bottom empty"));
  deck += groups;
  std::string E = "fix m1 all property/global youngsModulus peratomtype", nu = "fix m2 all property/global poissonsRatio peratomtype";
  for (int a = 0; a < n; ++a) {
    E += fmt::format(" {}", t.materials[std::size_t(a)].E);
    nu += fmt::format(" {}", t.materials[std::size_t(a)].nu);
  }
  std::string e = fmt::format("fix m3 all property/global coefficientRestitution peratomtypepair {}", n);
  std::string mu = fmt::format("fix m4 all property/global coefficientFriction peratomtypepair {}", n);
  for (int k = 0; k < n * n; ++k) {
    e += fmt::format(" {}", e_liggghts);
    mu += fmt::format(" {}", t.tangential.mu);
  }
  deck += E + "\n" + nu + "\n" + e + "\n" + mu + "\n";
  const std::string settings = fmt::format("tangential_damping off limitForce {}", t.clamp ? "on" : "off");
  deck += "pair_style gran model hertz tangential history " + settings + "\npair_coeff * *\n";
  std::string walls;  // (the model's settings after the wall's geometry, as fix wall/gran parses them)
  for (std::size_t w = 0; w < s.walls.size(); ++w)
    walls += fmt::format("fix wall{} grains wall/gran model hertz tangential history primitive type {} zplane {} {}\n",
                         w, s.walls[w].material + 1, s.walls[w].z, settings);
  deck += deck_tail(s, P, steps, dump_every, series_every, true, walls + gravity_fix(s));
  return write_scene(s, dir, deck);
}

LammpsExport export_liggghts(const System& s, const Params& P, const std::string& dir, long long steps,
                             long long dump_every, long long series_every) {
  const auto& t = s.contact;
  if (t.normal == contact::Normal::hertz_material)
    return export_liggghts_material(s, P, dir, steps, dump_every, series_every);
  if (own_sizes(s) || !s.walls.empty() || gravity_on(s))
    throw LawNotExported("export-liggghts: grains of their own sizes, walls and gravity are exported to LAMMPS only "
                         "(LIGGGHTS' absolute damping is one eta per pair of atom types)");
  // Per pair of atom types (1 grain, 2 fixed, 3 top plate) as granref's table has them.
  auto matrix = [&](const char* name, auto value) {
    std::string m = fmt::format("fix {0} all property/global {0} peratomtypepair {1}", name, n_body_kinds);
    for (int a = 0; a < n_body_kinds; ++a)
      for (int b = 0; b < n_body_kinds; ++b) m += fmt::format(" {}", value(a, b));
    return m + "\n";
  };
  std::string deck;
  deck += fmt::format("# granref {}: a granref state, for LIGGGHTS (docs/validation-of-other-codes.md)\n", GRANREF_VERSION);
  deck += "units lj\natom_style granular\natom_modify map array\ndimension 3\n" + boundary(s) +
          "newton off\ncommunicate single vel yes\n";
  deck += read_and_group;
  deck += matrix("kn", [&](int, int) { return t.k_n; });
  deck += matrix("kt", [&](int, int) { return t.friction() ? t.tangential.k_t : 0.0; });
  deck += matrix("gamman_abs", [&](int a, int b) { return t.eta[a][b]; });
  deck += matrix("gammat_abs", [&](int a, int b) { return t.m_eff[a][b] * t.tangential.gamma_t; });
  deck += matrix("coefficientFriction", [&](int, int) { return t.tangential.mu; });
  // hooke/stiffness with absolute damping: f_n = k_n delta - eta v_n with eta per type
  // pair, granref's restitution damping exactly; the history's tangential spring.
  if (t.normal != contact::Normal::hooke || t.rolling_on())
    throw LawNotExported("export-liggghts: only the hooke normal model without rolling is exported to LIGGGHTS (this "
                         "state's law: " + std::string(contact::name_of(t.normal)) +
                         (t.rolling_on() ? " with rolling" : "") + ")");
  deck += fmt::format("pair_style gran model hooke/stiffness tangential history absolute_damping on "
                      "tangential_damping {} limitForce {}\npair_coeff * *\n",
                      t.tangential.gamma_t > 0.0 ? "on" : "off", t.clamp ? "on" : "off");
  deck += deck_tail(s, P, steps, dump_every, series_every, true);
  return write_scene(s, dir, deck);
}

}  // namespace granref
