#include "granref/validate/lammps_state.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "granref/engine/walls.hpp"
#include "granref/io/case_file.hpp"
#include "granref/scene/stick_slip.hpp"

namespace granref {
namespace {

Body role_of(int type, const ImportRoles& r) {
  if (std::find(r.fixed_types.begin(), r.fixed_types.end(), type) != r.fixed_types.end()) return Body::fixed;
  if (std::find(r.plate_types.begin(), r.plate_types.end(), type) != r.plate_types.end()) return Body::top_plate;
  return Body::grain;
}

std::string law_line(const Params& P) {
  const auto& c = P.contact;
  if (c.normal == "hertz_material") {
    std::string m;
    for (std::size_t k = 0; k < P.materials.size(); ++k)
      m += fmt::format("{}material {}: E = {}, nu = {}", k ? "; " : "", k + 1, P.materials[k].E, P.materials[k].nu);
    std::string s = fmt::format("normal hertz_material, damping tsuji of e = {}, clamp {} ({})", c.e, c.clamp, m);
    if (c.mu > 0) s += fmt::format("; tangential mindlin (k_t = 8 G* a), mu = {}, gamma_t = {} x eta", c.mu, c.gamma_t_ratio);
    else s += "; frictionless (mu = 0)";
    return s;
  }
  std::string damping = c.damping == "mass_velocity" && c.gamma_n > 0 ? fmt::format("mass_velocity, gamma_n = {}", c.gamma_n)
                                                                     : fmt::format("{}, e = {}", c.damping, c.e);
  std::string s = fmt::format("normal {}, k_n = {}, damping {}, clamp {}", c.normal, c.k_n, damping, c.clamp);
  if (c.mu > 0) s += fmt::format("; tangential history, mu = {}, k_t/k_n = {}, gamma_t = {}", c.mu, c.kt_over_kn, c.gamma_t);
  else s += "; frictionless (mu = 0)";
  if (c.rolling == "sds") s += fmt::format("; rolling sds, mu_r = {}, k_r = {}, gamma_r = {}", c.mu_r, c.k_r, c.gamma_r);
  return s;
}

}  // namespace

ImportedState state_from_lammps(const LammpsData& data, const Params& P0, const ImportRoles& roles,
                                const std::string& law_source) {
  const std::string& path = data.path;
  for (const auto* list : {&roles.fixed_types, &roles.plate_types})
    for (int t : *list)
      if (t < 1 || t > data.n_types)
        throw UsageError(fmt::format("--fixed-types/--plate-types: type {} is not one of the file's atom types [1, {}]", t,
                                     data.n_types));
  for (int t : roles.fixed_types)
    if (std::find(roles.plate_types.begin(), roles.plate_types.end(), t) != roles.plate_types.end())
      throw UsageError(fmt::format("--fixed-types/--plate-types: type {} is named both fixed and top plate", t));

  // One diameter and one grain mass: the paper's equal spheres, bit for bit
  // as before. Mixed sizes or masses: every particle its own radius and mass
  // (docs/model.md "Grains of many sizes").
  const LammpsAtom& a0 = data.atoms.front();
  const double d0 = a0.diameter;
  bool one_size = true;
  double m = NAN, M = 0.0, d_max = 0.0, m_sum = 0.0;
  long long n_grains = 0;
  std::map<int, long long> per_type;
  auto mass_of_atom = [](const LammpsAtom& a) { return a.density * M_PI * a.diameter * a.diameter * a.diameter / 6.0; };
  for (const auto& a : data.atoms) {
    ++per_type[a.type];
    if (!(a.diameter > 0.0) || !(a.density > 0.0))
      throw DataFileError(fmt::format("{}: atom {} has diameter {} and density {}: both must be > 0", path, a.id,
                                      a.diameter, a.density));
    d_max = std::max(d_max, a.diameter);
    if (std::abs(a.diameter - d0) > 1e-12 * d0) one_size = false;
    const Body b = role_of(a.type, roles);
    if (b == Body::grain) {
      const double ma = mass_of_atom(a);
      if (std::isnan(m)) m = ma;
      else if (std::abs(ma - m) > 1e-12 * m) one_size = false;
      m_sum += ma;
      ++n_grains;
    }
    if (b == Body::top_plate) M += mass_of_atom(a);
  }
  if (std::isnan(m)) throw DataFileError(path + ": no mobile grain (every type is fixed or top plate)");
  if (M > 0 && roles.periodic_z)
    throw UsageError("--plate-types with --periodic-z: the plate bounds the pile in z, which is then open");
  const double d = one_size ? d0 : P0.scene.d;  // own sizes: the case's d stays model H's unit (contact/hertz.hpp)
  if (!one_size) m = m_sum / double(n_grains);  // the scene's m: the mean grain (each grain has its own)

  ImportedState out;
  Params& P = out.params;
  P = P0;
  P.scene.d = d;
  P.scene.m = m;
  P.scene.Lx = data.hi[0] - data.lo[0];
  P.scene.Ly = data.hi[1] - data.lo[1];
  P.scene.N = int(n_grains);
  if (M > 0) P.scene.top_plate_mass = M;
  validate(P, path);
  if (P.materials.size() > 1 && int(P.materials.size()) != data.n_types)
    throw UsageError(fmt::format("{}: {} [[material]] tables for {} atom types: give one for all, or one per type (type k "
                                 "is material k)", path, P.materials.size(), data.n_types));
  if (!one_size && (P.scene.Lx <= 2 * (d_max + P.integrate.skin) || P.scene.Ly <= 2 * (d_max + P.integrate.skin)))
    throw DataFileError(fmt::format("{}: the box ({} by {}) must exceed twice the largest diameter {} plus the skin {} "
                                    "in x and y", path, P.scene.Lx, P.scene.Ly, d_max, P.integrate.skin));
  System& s = out.system;
  s.box = box_for(P);
  s.box.xlo = data.lo[0];
  s.box.ylo = data.lo[1];
  if (roles.periodic_z) {
    s.box.Lz = data.hi[2] - data.lo[2];
    s.box.zlo = data.lo[2];
  }
  s.m = m;
  s.contact = contact_model_for(P);
  s.scene = SceneKind::imported;
  // granref's order: grains, fixed spheres, top plate; each atom keeps its id.
  std::vector<double> radius, mass;
  for (const Body body : {Body::grain, Body::fixed, Body::top_plate}) {
    if (body == Body::fixed) s.bottom_begin = s.p.size();
    if (body == Body::top_plate) { s.bottom_end = s.p.size(); s.top.begin = s.p.size(); }
    for (const auto& a : data.atoms) {
      if (role_of(a.type, roles) != body) continue;
      const std::size_t i = s.p.size();
      const double x = a.x[0] + double(a.image[0]) * P.scene.Lx, y = a.x[1] + double(a.image[1]) * P.scene.Ly;
      const double z = a.x[2] + (roles.periodic_z ? double(a.image[2]) * s.box.Lz : 0.0);
      s.p.add(x, y, z, body);
      s.ids.push_back(a.id);
      radius.push_back(0.5 * a.diameter);
      mass.push_back(mass_of_atom(a));
      if (P.materials.size() > 1) s.p.material.push_back(std::uint8_t(a.type - 1));  // type k: [[material]] k
      s.p.vx[i] = a.v[0]; s.p.vy[i] = a.v[1]; s.p.vz[i] = a.v[2];
      if (body == Body::grain) { s.p.wx[i] = a.w[0]; s.p.wy[i] = a.w[1]; s.p.wz[i] = a.w[2]; }
    }
    if (body == Body::grain) s.n_grains = s.p.size();
  }
  // Own sizes, or with hertz_material (its R* per pair) equal ones given as own.
  if (!one_size || s.contact.sizes == contact::Sizes::per_particle) give_own_sizes(s, std::move(radius), std::move(mass));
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
        throw DataFileError(fmt::format("{}: the top plate's atoms do not move as one body translating in x and z", path));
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

  give_walls_and_gravity(s, P);
  auto& sum = out.summary;
  std::string types;
  for (const auto& [t, n] : per_type)
    types += fmt::format("{}type {}: {} {}", types.empty() ? "" : ", ", t, n, body_name(role_of(t, roles)));
  if (one_size)
    sum.push_back(fmt::format("read {}: {} atoms of {} types ({}); diameter {}, grain mass {}{}", path, data.n_atoms,
                              data.n_types, types, d, m, n_top ? fmt::format(", top plate mass {}", M) : ""));
  else
    sum.push_back(fmt::format("read {}: {} atoms of {} types ({}); grains of their own sizes: diameters {} to {}, "
                              "grain masses from each atom's diameter and density{}", path, data.n_atoms, data.n_types,
                              types, *std::min_element(s.p.radius.begin(), s.p.radius.end()) * 2, d_max,
                              n_top ? fmt::format(", top plate mass {}", M) : ""));
  if (P.contact.normal == "hertz")
    sum.push_back(fmt::format("model H: gran/hertz/history's kn, kt, gamma_n and gamma_t are granref's times 2/d = {} "
                              "(its factor sqrt(delta R_i R_j/(R_i + R_j)), granref's 2 sqrt(delta R_eff)/d, d = {}); "
                              "contact.lammps_coefficients = true takes LAMMPS' values as they are", 2.0 / d, d));
  sum.push_back(fmt::format("box: x [{}, {}) and y [{}, {}) periodic, z {}", data.lo[0], data.hi[0], data.lo[1],
                            data.hi[1],
                            roles.periodic_z ? fmt::format("[{}, {}) periodic (--periodic-z)", data.lo[2], data.hi[2])
                                             : std::string("open (a 'boundary p p p' deck needs --periodic-z)")));
  sum.push_back("contact law from " + law_source + ": " + law_line(P));
  if (n_top)
    sum.push_back(fmt::format("top plate: pressure {} and drive spring k_m = {} at V_d = {} from the case, spring at rest "
                              "length", P.scene.pressure, P.drive.k_m, P.drive.V_d));
  sum.push_back(std::string("velocities: ") + (data.has_velocities ? "from the Velocities section" : "zero (no Velocities section)"));
  for (const auto& sec : data.skipped_sections) sum.push_back("skipped: the " + sec + " section (the law is the case's)");
  sum.push_back("contact histories start at zero: a data file holds none");
  if (!s.walls.empty() || gravity_on(s)) {
    std::string w;
    for (const Wall& wall : s.walls) w += fmt::format("{}{} at z = {}", w.empty() ? "" : ", ", wall.side > 0 ? "floor" : "ceiling", wall.z);
    sum.push_back(fmt::format("from {}: {}{}{}", law_source, w.empty() ? "no walls" : "walls: " + w, ", gravity ",
                              gravity_on(s) ? fmt::format("({}, {}, {})", s.gravity[0], s.gravity[1], s.gravity[2]) : "none"));
  }
  sum.push_back("a data file carries no gravity, walls or fixes (the deck's fixes, or the case's [gravity] and [[wall]], "
                "give them): compare with LAMMPS replaying this data file, not with the live run that wrote it");
  return out;
}

std::vector<std::string> replay_commands_of_deck(const std::string& ckpt, const std::string& deck, const std::string& data) {
  return {fmt::format("granref replay-deck {} {} -o replay --steps 40 --dump-every 20", deck, data),
          "(cd replay && lmp -in in.replay -screen none)",
          fmt::format("granref forces {} -o replay/granref.forces --steps 40 --every 20", ckpt),
          "/usr/bin/python3 validation/lammps/compare_forces.py replay"};
}

std::vector<std::string> replay_commands(const std::string& ckpt) {
  return {fmt::format("granref export-lammps --from {} -o replay --steps 40 --dump-every 20", ckpt),
          "(cd replay && lmp -in in.granref -screen none)",
          fmt::format("granref forces {} -o replay/granref.forces --steps 40 --every 20", ckpt),
          "/usr/bin/python3 validation/lammps/compare_forces.py replay"};
}

}  // namespace granref
