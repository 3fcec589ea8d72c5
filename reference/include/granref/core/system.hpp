#pragma once
// The whole dynamical state of a scene: particles, the rigid top plate, the
// drive spring, the clock and the ledger's two path integrals. Builders in
// scene/ fill it (scene/scene.hpp); the integrator advances it; observe/ reads it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "granref/core/box.hpp"
#include "granref/core/contact_history.hpp"
#include "granref/core/contact_model.hpp"
#include "granref/core/particles.hpp"
#include "granref/core/scene_kind.hpp"

namespace granref {

// A velocity's three components.
struct Velocity { double x, y, z; };

// Totals of one force evaluation, returned by every engine.
struct ForceSummary {
  double U_elastic = 0.0;     // sum over contacts of k_n delta^2 / 2
  double P_dissipation = 0.0; // sum over contacts of the normal dashpot's dissipation rate
  double max_overlap = 0.0;   // largest delta (0 if no contact)
  std::size_t n_contacts = 0;
  // Friction (zero without): sum of k_t |xi|^2 / 2, of the tangential
  // dashpot's rate, of the spring energy the Coulomb cut removed in this
  // evaluation, the number of contacts at the Coulomb limit, and of those
  // near it (|F_t| > 0.9 mu f_n, sliding ones included).
  double U_tangential = 0.0;
  double P_tangential = 0.0;
  double E_slide = 0.0;
  std::size_t n_sliding = 0;
  std::size_t n_near_limit = 0;
  // Rolling (zero without): sum of k_r |psi|^2 / 2, of the rolling dashpot's
  // rate, of the spring energy the rolling slider removed in this evaluation.
  double U_rolling = 0.0;
  double P_rolling = 0.0;
  double E_slide_rolling = 0.0;
  // The totals of another evaluation's contacts added (the walls' to the pairs').
  void add(const ForceSummary& o) {
    U_elastic += o.U_elastic; P_dissipation += o.P_dissipation;
    max_overlap = max_overlap > o.max_overlap ? max_overlap : o.max_overlap;
    n_contacts += o.n_contacts;
    U_tangential += o.U_tangential; P_tangential += o.P_tangential; E_slide += o.E_slide;
    n_sliding += o.n_sliding; n_near_limit += o.n_near_limit;
    U_rolling += o.U_rolling; P_rolling += o.P_rolling; E_slide_rolling += o.E_slide_rolling;
  }
};

// The top plate: a rigid body translating in x and z (y held). Its member
// particles sit at (X + ox, oy, Z + oz) and move with (VX, 0, VZ).
struct TopPlate {
  bool present = false;
  double M = 0.0;
  double X = 0.0, Z = 0.0, VX = 0.0, VZ = 0.0;
  double FX = 0.0, FZ = 0.0;  // total force: contacts + spring + pressure
  double FX_contact = 0.0, FZ_contact = 0.0;  // the contacts' part of it
  std::size_t begin = 0, end = 0;  // member particle range
  std::vector<double> ox, oy, oz;
};

// A rigid flat wall normal to z (the box is periodic in x and y): the grains
// stay on its side, above it for a floor (side +1, normal +z), below it for a
// ceiling (side -1, normal -z). A grain touches it when its centre is closer
// than its radius; the contact is the law's own with the wall's radius and
// mass infinite (engine/walls.hpp, docs/model.md "Walls and gravity").
struct Wall {
  double z = 0.0;
  int side = +1;      // +1: a floor (grains above), -1: a ceiling (grains below)
  int material = 0;   // hertz_material: the wall's material
};

struct System {
  SceneKind scene = SceneKind::stick_slip;  // which scene built it (scene/scene.hpp)
  Box box;
  Particles p;
  std::size_t n_grains = 0;                    // particles [0, n_grains) are mobile grains
  std::size_t bottom_begin = 0, bottom_end = 0; // fixed plate members
  TopPlate top;
  double m = 1.0;               // grain mass
  double pressure_force = 0.0;  // p Lx Ly, pushes the top plate along -z
  double k_m = 0.0;             // drive spring (0: no spring)
  double V_d = 0.0;             // speed of the spring end
  double X_end = 0.0;           // position of the spring end (rest length 0, along x)
  contact::ContactModel contact;

  double t = 0.0;
  long long step = 0;
  double t_origin = 0.0;      // t = t_origin + (step - step_origin) dt
  long long step_origin = 0;
  // The contact history (tangential springs) of the state: the histories
  // that produced p.f. Empty without friction.
  ContactHistory history;

  double D = 0.0;        // cumulative dissipation by the contacts (observe/ledger.hpp)
  double D_normal = 0.0;      // ... its parts by mechanism: normal dashpot,
  double D_tangential = 0.0;  // tangential dashpot,
  double D_slide = 0.0;       // Coulomb sliding,
  double D_rolling = 0.0;     // the rolling dashpot and slider
  double W_drive = 0.0;  // cumulative work of the moving spring end
  double E0 = 0.0;       // ledger total at its last reset
  ForceSummary last;     // of the latest force evaluation (positions of time t)
  // Each particle's id as the file it came from numbered it (granref
  // import-lammps keeps LAMMPS' ids through every output); empty: i + 1.
  std::vector<std::uint64_t> ids;
  // Forces beyond the contacts, added to p.f at every evaluation (after the
  // engine's, before the top plate's total): the toy model's tethers. Not part
  // of a checkpoint; the paper's scene has none.
  std::function<void(System&)> external_forces;
  // Flat walls and their contacts' histories (keys pair_key(grain, wall
  // index), ascending), and gravity, the grains' acceleration (0: none). The
  // paper's scene has neither.
  std::vector<Wall> walls;
  ContactHistory wall_history;
  double gravity[3] = {0.0, 0.0, 0.0};
};



// Per-particle sizes or the scene's one: particle i's radius, grain i's mass
// and moment of inertia (a solid sphere's, (2/5) m R^2).
inline bool own_sizes(const System& s) { return !s.p.radius.empty(); }
inline double radius_of(const System& s, std::size_t i) { return own_sizes(s) ? s.p.radius[i] : 0.5 * s.contact.d; }
inline double mass_of(const System& s, std::size_t i) { return own_sizes(s) ? s.p.mass[i] : s.m; }
inline double inertia_of(const System& s, std::size_t i) {
  return own_sizes(s) ? sphere_inertia(s.p.mass[i], 2.0 * s.p.radius[i]) : sphere_inertia(s.m, s.contact.d);
}

inline bool gravity_on(const System& s) { return s.gravity[0] != 0.0 || s.gravity[1] != 0.0 || s.gravity[2] != 0.0; }
// Gravity's potential energy, -sum over grains m g . x (0 without gravity).
inline double gravity_potential(const System& s) {
  if (!gravity_on(s)) return 0.0;
  double U = 0.0;
  for (std::size_t i = 0; i < s.n_grains; ++i)
    U -= mass_of(s, i) * (s.gravity[0] * s.p.x[i] + s.gravity[1] * s.p.y[i] + s.gravity[2] * s.p.z[i]);
  return U;
}

// Gives every particle its own radius and (grains) mass: the contact model's
// sizes become per_particle, its reach the largest diameter. A grain's mass
// is its own; a fixed sphere's and a top-plate member's stay their body
// kind's (ContactModel::inv_mass_kind), whatever `mass` holds for them.
inline void give_own_sizes(System& s, std::vector<double> radius, std::vector<double> mass) {
  double reach = 0.0;
  for (double r : radius) reach = std::max(reach, 2.0 * r);
  s.p.radius = std::move(radius);
  s.p.mass = std::move(mass);
  s.contact.sizes = contact::Sizes::per_particle;
  s.contact.reach = reach;
}

// Particle i's id in outputs (LAMMPS dumps, data files, forces).
inline std::uint64_t particle_id(const System& s, std::size_t i) { return s.ids.empty() ? i + 1 : s.ids[i]; }

// Places the top plate's members at the plate's position and velocity.
inline void sync_top_plate(System& s) {
  TopPlate& T = s.top;
  if (!T.present) return;
  Particles& p = s.p;
  for (std::size_t i = T.begin, k = 0; i < T.end; ++i, ++k) {
    p.x[i] = T.X + T.ox[k];
    p.y[i] = T.oy[k];
    p.z[i] = T.Z + T.oz[k];
    p.vx[i] = T.VX; p.vy[i] = 0.0; p.vz[i] = T.VZ;
  }
}

}  // namespace granref
