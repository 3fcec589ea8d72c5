#include "granref/contact/dispatch.hpp"
#include "granref/contact/hertz_material.hpp"
#include "granref/contact/spring_dashpot.hpp"
#include "granref/scene/stick_slip.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "granref/core/errors.hpp"
#include "granref/core/random.hpp"
#include "granref/scene/plate.hpp"

namespace granref {

contact::ContactModel contact_model_for(const SceneParams& sc, const ContactParams& c,
                                        const std::vector<MaterialParams>& materials) {
  // gran/hertz/history's coefficients given: granref's are these times d/2 (contact/hertz.hpp)
  const double f = c.lammps_coefficients ? 0.5 * sc.d : 1.0;
  // inverse masses by body kind: grain 1/m, bottom plate 0 (fixed), top plate 1/M
  contact::ContactModel m = contact::make_model(sc.d, f * c.k_n, c.e, c.clamp, {1.0 / sc.m, 0.0, 1.0 / sc.top_plate_mass},
                                                contact::parse_damping(c.damping), f * c.gamma_n);
  m.normal = contact::parse_normal(c.normal);
  m.with_friction(c.mu, c.kt_over_kn, f * c.gamma_t);
  if (m.normal == contact::Normal::hertz_material) {
    // pairs of materials (hertz_material.hpp); the particles' own sizes
    // replace the reach (a state of equal spheres: each of diameter d)
    m.sizes = contact::Sizes::per_particle;
    m.reach = sc.d;
    m.n_materials = int(materials.size());
    for (std::size_t a = 0; a < materials.size() && a < std::size_t(contact::kMaxMaterials); ++a) {
      m.materials[a] = {materials[a].E, materials[a].nu};
      for (std::size_t b = 0; b < materials.size() && b < std::size_t(contact::kMaxMaterials); ++b) {
        const auto &A = materials[a], &B = materials[b];
        m.material_pairs[a][b] = {4.0 / 3.0 * contact::effective_modulus(A.E, A.nu, B.E, B.nu),
                                  8.0 * contact::effective_shear_modulus(A.E, A.nu, B.E, B.nu)};
      }
    }
    m.tsuji_e = c.e;
    m.tsuji_alpha = contact::tsuji_alpha(c.e);
    m.gamma_t_ratio = c.gamma_t_ratio;
    m.mindlin = c.tangential == "mindlin";
  }
  if (contact::parse_rolling(c.rolling) == contact::Rolling::sds) m.with_rolling(c.mu_r, c.k_r, c.gamma_r);
  m.check();
  return m;
}

Box box_for(const SceneParams& sc) { return Box{sc.Lx, sc.Ly}; }

double shortest_contact_time(const Params& P) {
  Params equal = P;  // the scene's law (its eta, m_eff and k_n as the engines get them)
  equal.contact.normal = "hooke";
  const contact::ContactModel m = contact_model_for(equal);
  const double eta = m.eta_grain_grain(), m_eff = m.m_eff_grain_grain();
  if (P.contact.normal == "hooke") return contact::contact_time(m.k_n, eta, m_eff);
  const double s = std::sqrt(P.integrate.max_overlap);
  return contact::contact_time(1.5 * m.k_n * s, eta * s, m_eff);
}

void check_steps_per_contact(const Params& P) {
  // (material constants: no stick-slip scene, refused by stick_slip_spec)
  if (P.integrate.allow_coarse_step || P.contact.normal == "hertz_material") return;
  const double t_c = shortest_contact_time(P);
  const std::pair<const char*, double> steps[2] = {{"integrate.dt", P.integrate.dt}, {"replica.dt", P.replica.dt}};
  for (const auto& [key, dt] : steps)
    if (dt > 0 && t_c / dt < kMinStepsPerContact)
      throw InputError(fmt::format(
          "{} = {} resolves the grain-grain contact (t_c = {:.6g} at contact.k_n = {}) in {:.3g} steps: accepted "
          "dt <= t_c / {} = {:.6g}; integrate.allow_coarse_step = true runs it anyway (a stability chart)",
          key, dt, t_c, P.contact.k_n, t_c / dt, kMinStepsPerContact, t_c / kMinStepsPerContact));
}

StickSlipSpec stick_slip_spec(const Params& P) {
  if (!P.walls.empty() || P.gravity.x != 0.0 || P.gravity.y != 0.0 || P.gravity.z != 0.0)
    throw InputError("[gravity] and [[wall]]: the stick-slip scene has neither (its plates are its walls, the pressure "
                     "its load); they are for imported states (granref import-lammps)");
  // (a state of the stick-slip scene only: an imported one has no plates to cross)
  if (P.integrate.max_overlap > P.scene.plate_block_overlap)
    throw InputError(fmt::format("integrate.max_overlap = {} must not exceed scene.plate_block_overlap = {}: in the "
                                 "stick-slip scene the guard is what keeps grains from crossing a plate",
                                 P.integrate.max_overlap, P.scene.plate_block_overlap));
  if (P.contact.normal == "hertz_material")
    throw InputError("contact.normal = \"hertz_material\": the stick-slip scene is of the paper's spheres, one size and "
                     "k_n; material constants are for imported states (granref import-lammps) and validate's cases");
  check_steps_per_contact(P);
  return StickSlipSpec{P.scene, P.contact, P.prepare.spacing};
}

System build(const StickSlipSpec& ss) {
  const SceneParams& sc = ss.scene;
  System s;
  s.box = box_for(sc);
  s.m = sc.m;
  s.contact = contact_model_for(sc, ss.contact);
  s.pressure_force = sc.pressure * sc.Lx * sc.Ly;

  PlateSpec spec{sc.Lx, sc.Ly, sc.d, sc.plate_density, sc.plate_roughness, sc.plate_block_overlap,
                 sc.seed, 0};
  const PlateLayout bottom = make_tight_plate(spec);
  spec.stream = 1;
  const PlateLayout top = make_tight_plate(spec);

  // Grains: jittered lattice above the bottom plate.
  const double a = ss.spacing;
  const int nx = int(std::floor(sc.Lx / a)), ny = int(std::floor(sc.Ly / a));
  if (nx < 1 || ny < 1) throw std::invalid_argument("prepare.spacing exceeds the box");
  const double ax = sc.Lx / nx, ay = sc.Ly / ny;
  const double jitter = 0.49 * (a - sc.d);  // keeps every pair at distance > d
  Rng rng(sc.seed, rng_stream::grain_placement);
  const double z_first = sc.plate_roughness + a;
  double z_last = z_first;
  for (int k = 0; k < sc.N; ++k) {
    const int i = k % nx, j = (k / nx) % ny, l = k / (nx * ny);
    const double z = z_first + l * a;
    z_last = std::max(z_last, z);
    s.p.add((i + 0.5) * ax + rng.uniform(-jitter, jitter), (j + 0.5) * ay + rng.uniform(-jitter, jitter),
            z + rng.uniform(-jitter, jitter), Body::grain);
  }
  s.n_grains = s.p.size();

  s.bottom_begin = s.p.size();
  for (std::size_t k = 0; k < bottom.x.size(); ++k) s.p.add(bottom.x[k], bottom.y[k], bottom.s[k], Body::fixed);
  s.bottom_end = s.p.size();

  // Top plate: members at z = Z_ref - s; Z is their mean (the centre of mass).
  TopPlate& T = s.top;
  T.present = true;
  T.M = sc.top_plate_mass;
  const double Z_ref = z_last + a + sc.plate_roughness;
  const double s_mean = std::accumulate(top.s.begin(), top.s.end(), 0.0) / double(top.s.size());
  const double x_mean = std::accumulate(top.x.begin(), top.x.end(), 0.0) / double(top.x.size());
  T.X = x_mean;
  T.Z = Z_ref - s_mean;
  T.begin = s.p.size();
  for (std::size_t k = 0; k < top.x.size(); ++k) {
    T.ox.push_back(top.x[k] - x_mean);
    T.oy.push_back(top.y[k]);
    T.oz.push_back(s_mean - top.s[k]);
    s.p.add(top.x[k], top.y[k], Z_ref - top.s[k], Body::top_plate);
  }
  T.end = s.p.size();
  sync_top_plate(s);
  return s;
}

}  // namespace granref
