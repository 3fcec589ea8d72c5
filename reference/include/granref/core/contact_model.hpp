#pragma once
// The contact model of a scene as data: which sub-model fills each slot (the
// slots of LAMMPS GRANULAR's pair granular), their constants, and the per
// body-pair constants (whether the pair interacts, its reduced mass m_eff, its
// normal damping eta). It is part of the state (System holds it; checkpoints
// record it); the laws that use it are contact/'s, one evaluator per
// sub-model, composed by contact::pair_force (contact/contact_law.hpp) and
// chosen by contact::dispatch (contact/dispatch.hpp), which also builds a
// model from the parameters (make_model).
//
//   normal      hooke: f_n = k_n delta - eta v_n (contact/spring_dashpot.hpp)
//               hertz: the same times sqrt(delta/d) (contact/hertz.hpp)
//   damping     restitution: eta = 2 zeta(e) sqrt(m_eff k_n) per pair, so that every
//               hooke pair rebounds with e (granref's default);
//               mass_velocity: eta = m_eff gamma_n with one gamma_n, the grain-grain
//               one (LAMMPS gran/*'s convention);
//               power: eta (|v_n|/v_ref)^(2 eps) (contact/power_dashpot.hpp; the toy
//               model, hooke only)
//   tangential  none (mu = 0) or history (mu > 0; contact/tangential_history.hpp)
//   rolling     none or sds (contact/rolling_sds.hpp; needs the tangential
//               history: only then do spins exist)
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "granref/core/particles.hpp"

namespace granref::contact {

// The spheres' sizes: one diameter d for all (the paper's scenes), or each
// particle's own radius and (grains) mass (Particles::radius, ::mass).
enum class Sizes { uniform, per_particle };
enum class Normal { hooke, hertz, hertz_material };
enum class Damping { restitution, mass_velocity, power, tsuji };
enum class Tangential { none, history, mindlin };
enum class Rolling { none, sds };

// Names as in case files and checkpoints.
inline const char* name_of(Normal n) {
  return n == Normal::hooke ? "hooke" : n == Normal::hertz ? "hertz" : "hertz_material";
}
inline const char* name_of(Damping d) {
  return d == Damping::restitution ? "restitution" : d == Damping::mass_velocity ? "mass_velocity"
                                                   : d == Damping::power         ? "power"
                                                                                 : "tsuji";
}
inline const char* name_of(Tangential t) {
  return t == Tangential::none ? "none" : t == Tangential::history ? "history" : "mindlin";
}
inline const char* name_of(Rolling r) { return r == Rolling::none ? "none" : "sds"; }
inline Normal parse_normal(const std::string& s) {
  if (s == "hooke") return Normal::hooke;
  if (s == "hertz") return Normal::hertz;
  if (s == "hertz_material") return Normal::hertz_material;
  throw std::invalid_argument("unknown normal model '" + s + "' (accepted: hooke, hertz, hertz_material)");
}
// The damping a case file may choose (power is set by the toy model's scene).
inline Damping parse_damping(const std::string& s) {
  if (s == "restitution") return Damping::restitution;
  if (s == "mass_velocity") return Damping::mass_velocity;
  if (s == "power") return Damping::power;
  if (s == "tsuji") return Damping::tsuji;
  throw std::invalid_argument("unknown damping '" + s + "' (accepted: restitution, mass_velocity, tsuji)");
}

// Materials (hertz_material, tangential mindlin): each its Young's modulus E
// and Poisson's ratio nu; a particle's material is Particles::material (0
// when empty), a wall's its own. Per pair of materials the constants the
// laws take: (4/3) E* and 8 G* (contact/hertz_material.hpp).
inline constexpr int kMaxMaterials = 4;
struct Material {
  double E = 0.0, nu = 0.0;
};
struct MaterialPair {
  double k_hertz = 0.0;    // (4/3) E*
  double k_mindlin = 0.0;  // 8 G*
};
inline Rolling parse_rolling(const std::string& s) {
  if (s == "none") return Rolling::none;
  if (s == "sds") return Rolling::sds;
  throw std::invalid_argument("unknown rolling model '" + s + "' (accepted: none, sds)");
}

// The tangential sub-model's constants (contact/tangential_history.hpp).
struct TangentialParams {
  double mu = 0.0;       // Coulomb coefficient; 0: no tangential force (sub-model `none`)
  double k_t = 0.0;      // shear stiffness
  double gamma_t = 0.0;  // shear damping per unit reduced mass
};

// The rolling sub-model's constants (contact/rolling_sds.hpp).
struct RollingParams {
  double mu_r = 0.0;     // slider: the rolling torque is at most mu_r R_eff |f_n|
  double k_r = 0.0;      // rolling stiffness
  double gamma_r = 0.0;  // rolling damping (absolute)
};

// A pair's constants beside its geometry: its reduced mass and its normal
// dashpot's eta.
struct PairConstants {
  double eta, m_eff;
};

struct ContactModel {
  Sizes sizes = Sizes::uniform;
  bool mindlin = false;  // with mu > 0, the tangential slot is mindlin (hertz_material) instead of history
  Normal normal = Normal::hooke;
  Damping damping = Damping::restitution;
  Rolling rolling = Rolling::none;
  double d = 1.0;        // uniform: every sphere's diameter, the contact distance; per-particle
                         // sizes: the unit diameter of model H's factor (hertz.hpp)
  double reach = 0.0;    // per-particle sizes: the largest contact distance of any pair (2 R_max)
  double k_n = 1000.0;
  bool clamp = false;
  // damping = power: eta (|v_n|/v_ref)^dashpot_exponent, dashpot_exponent = 2 eps
  double dashpot_exponent = 0.0;
  double v_ref = 1.0;
  TangentialParams tangential;  // mu = 0: the tangential slot is none
  RollingParams roll;           // used when rolling = sds
  std::array<std::array<double, n_body_kinds>, n_body_kinds> eta{};
  std::array<std::array<double, n_body_kinds>, n_body_kinds> m_eff{};
  std::array<std::array<bool, n_body_kinds>, n_body_kinds> interacts{};
  // Per-particle sizes: a particle's inverse mass by body kind where it has no
  // own mass (0 for fixed spheres, 1/M for the top plate's), and eta's rule:
  // restitution 2 zeta sqrt(m_eff k_n) with zeta of e, mass_velocity m_eff gamma_n.
  std::array<double, n_body_kinds> inv_mass_kind{};
  double zeta = 0.0;
  double gamma_n = 0.0;
  // hertz_material: the materials, their pairs' constants, Tsuji's alpha of
  // contact.e and the tangential dashpot as a multiple of the normal one's eta.
  int n_materials = 0;
  std::array<Material, kMaxMaterials> materials{};
  std::array<std::array<MaterialPair, kMaxMaterials>, kMaxMaterials> material_pairs{};
  double tsuji_e = 0.0;      // the restitution tsuji_alpha is Tsuji's fit of (for LAMMPS, which takes e)
  double tsuji_alpha = 0.0;
  double gamma_t_ratio = 0.0;

  // The largest contact distance: the cell list's list radius less its skin.
  double max_contact_distance() const { return sizes == Sizes::per_particle ? reach : d; }
  // Pair (i, j)'s constants: uniform, by their body kinds; per-particle, from
  // their masses (a grain's own, the others' by kind).
  PairConstants pair_constants(const Particles& p, std::size_t i, std::size_t j) const {
    const Body a = p.body[i], b = p.body[j];
    if (sizes == Sizes::uniform) return {eta_of(a, b), m_eff_of(a, b)};
    const double inv_a = a == Body::grain ? 1.0 / p.mass[i] : inv_mass_kind[int(a)];
    const double inv_b = b == Body::grain ? 1.0 / p.mass[j] : inv_mass_kind[int(b)];
    const double m = 1.0 / (inv_a + inv_b);
    return {eta_of_mass(m), m};
  }
  // eta for a pair of reduced mass m (per-particle sizes): restitution, mass
  // velocity; tsuji's depends on the overlap (the law computes it: 0 here).
  double eta_of_mass(double m) const {
    return damping == Damping::mass_velocity ? m * gamma_n
           : damping == Damping::tsuji       ? 0.0
                                             : 2.0 * zeta * std::sqrt(m * k_n);
  }
  // Grain i against a wall of infinite mass (engine/walls.hpp): the
  // constants of a pair whose other sphere is immovable, m_eff = m_i.
  PairConstants wall_constants(const Particles& p, std::size_t i) const {
    if (sizes == Sizes::uniform) return {eta_of(Body::grain, Body::fixed), m_eff_of(Body::grain, Body::fixed)};
    const double m = 1.0 / (1.0 / p.mass[i] + 0.0);
    return {eta_of_mass(m), m};
  }
  // Particle i's radius: its own, or d/2.
  double radius_of(const Particles& p, std::size_t i) const { return sizes == Sizes::per_particle ? p.radius[i] : 0.5 * d; }
  double eta_of(Body a, Body b) const { return eta[int(a)][int(b)]; }
  double m_eff_of(Body a, Body b) const { return m_eff[int(a)][int(b)]; }
  bool interacts_of(Body a, Body b) const { return interacts[int(a)][int(b)]; }
  Tangential tangential_slot() const {
    return tangential.mu > 0.0 ? (mindlin ? Tangential::mindlin : Tangential::history) : Tangential::none;
  }
  // The materials' pair constants of particles i and j (hertz_material).
  const MaterialPair& material_pair(const Particles& p, std::size_t i, std::size_t j) const {
    const int a = p.material.empty() ? 0 : p.material[i], b = p.material.empty() ? 0 : p.material[j];
    return material_pairs[std::size_t(a)][std::size_t(b)];
  }
  // Spins, torques and histories exist: the tangential history is on.
  bool friction() const { return tangential.mu > 0.0; }
  bool rolling_on() const { return rolling == Rolling::sds; }
  // R_eff = R_i R_j / (R_i + R_j) of every pair (equal spheres): the rolling lever arm.
  double R_eff() const { return 0.25 * d; }
  // The grain-grain pair: the one whose contact time and restitution a run is tuned for.
  double eta_grain_grain() const { return eta_of(Body::grain, Body::grain); }
  double m_eff_grain_grain() const { return m_eff_of(Body::grain, Body::grain); }

  // The tangential sub-model `history` (mu > 0) with k_t = kt_over_kn k_n.
  ContactModel& with_friction(double mu, double kt_over_kn, double gamma_t) {
    tangential = TangentialParams{mu, kt_over_kn * k_n, gamma_t};
    return *this;
  }
  // The rolling sub-model `sds` (k_r = 0: k_r = k_t).
  ContactModel& with_rolling(double mu_r, double k_r, double gamma_r) {
    rolling = Rolling::sds;
    roll = RollingParams{mu_r, k_r > 0.0 ? k_r : tangential.k_t, gamma_r};
    return *this;
  }
  // The toy model's power dashpot, eta (|v_n|/v_ref)^(2 eps).
  // An exponent of 0 is the linear dashpot: the damping slot stays as it is.
  ContactModel& with_power_dashpot(double two_eps, double v_ref_ = 1.0) {
    if (two_eps != 0.0) damping = Damping::power;
    dashpot_exponent = two_eps;
    v_ref = v_ref_;
    return *this;
  }
  // Throws std::invalid_argument for a combination no law implements.
  void check() const {
    if ((damping == Damping::power) != (dashpot_exponent != 0.0))
      throw std::invalid_argument("contact model: a dashpot exponent without the power damping slot, or the reverse "
                                  "(set both with with_power_dashpot)");
    if (damping == Damping::power && normal != Normal::hooke)
      throw std::invalid_argument("contact model: the power dashpot composes with the hooke normal model only");
    if (rolling_on() && !friction())
      throw std::invalid_argument("contact model: rolling = sds needs the tangential history (contact.mu > 0): "
                                  "without it grains do not spin");
    if (rolling_on() && !(roll.k_r > 0.0))
      throw std::invalid_argument("contact model: rolling = sds needs k_r > 0");
    if (sizes == Sizes::per_particle && damping == Damping::power)
      throw std::invalid_argument("contact model: the power dashpot is the toy model's, of equal spheres only");
    if (sizes == Sizes::per_particle && !(reach > 0.0))
      throw std::invalid_argument("contact model: per-particle sizes need their largest contact distance (reach > 0)");
    if ((normal == Normal::hertz_material) != (damping == Damping::tsuji))
      throw std::invalid_argument("contact model: the hertz_material normal model takes the tsuji damping, and only it");
    if (normal == Normal::hertz_material && sizes != Sizes::per_particle)
      throw std::invalid_argument("contact model: hertz_material needs the particles' own sizes (R* per pair)");
    if (normal == Normal::hertz_material && !(n_materials >= 1 && n_materials <= kMaxMaterials))
      throw std::invalid_argument("contact model: hertz_material needs 1 to 4 materials");
    if (mindlin && normal != Normal::hertz_material)
      throw std::invalid_argument("contact model: the tangential mindlin composes with hertz_material only");
    if (normal == Normal::hertz_material && friction() && !mindlin)
      throw std::invalid_argument("contact model: hertz_material with friction takes the tangential mindlin");
  }
};

}  // namespace granref::contact
