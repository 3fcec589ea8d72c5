#pragma once
// Every model parameter of granref, with the defaults of docs/model.md.
// Units: m = 1 (grain mass), d = 1 (grain diameter), k_m = 1 (drive spring);
// time in sqrt(m/k_m), energy in k_m d^2. A parameter marked "decision" in
// docs/model.md is ours, not the paper's; docs/model.md says why each default holds.
#include <cstdint>
#include <string>
#include <vector>

namespace granref {

// The cell-list engine's Verlet skin, in d (tuned: docs/performance.md; results
// do not depend on it, bit for bit).
inline constexpr double default_skin = 0.05;

struct SceneParams {
  int N = 1000;                    // mobile grains (paper)
  double Lx = 20.0;                // periodic box length in x (paper)
  double Ly = 5.0;                 // periodic box length in y (paper)
  double d = 1.0;                  // grain diameter (unit of length)
  double m = 1.0;                  // grain mass (unit of mass)
  double plate_density = 1.0;      // plate grains per d^2: Lx*Ly/d^2 grains per plate (paper)
  double plate_roughness = 0.5;    // plate grain z shift uniform in [0, roughness] (decision)
  double plate_block_overlap = 0.1;// tightness: crossing a plate needs an overlap >= this (decision)
  double top_plate_mass = 100.0;   // M, one m per plate grain (decision)
  double pressure = 1.0;           // p along -z on the top plate, force p*Lx*Ly (paper)
  std::uint64_t seed = 1;          // Random123 key for every random choice of the scene
};

// The contact model's slots (core/contact_model.hpp): normal, damping,
// tangential (by mu: none at 0, history above) and rolling.
struct ContactParams {
  std::string normal = "hooke";    // "hooke" or "hertz" (Silbert's model H: spring and dashpot times sqrt(delta/d))
  double k_n = 1000.0;             // normal stiffness (decision, docs/model.md)
  double e = 0.88;                 // restitution (paper)
  bool clamp = false;              // forbid attractive normal force (then e_realised > e)
  std::string damping = "restitution";  // eta per pair from e ("restitution") or one gamma_n ("mass_velocity",
                                   // LAMMPS gran/hooke's convention): core/contact_model.hpp
  double gamma_n = 0.0;            // with damping = "mass_velocity": gamma_n itself (LAMMPS' value for hooke;
                                   // eta = m_eff gamma_n); 0: the grain-grain gamma_n of e
  double mu = 0.5;                 // Coulomb coefficient (Silbert; chosen from the mu sweep, docs/model.md
                                   // "Friction"); 0 is the frictionless model
  double kt_over_kn = 2.0 / 7.0;   // shear stiffness k_t / k_n (Silbert)
  double gamma_t = 0.0;            // tangential damping per unit reduced mass (Silbert: 0)
  std::string rolling = "none";    // "none" or "sds" (spring, dashpot, slider on the rolling displacement)
  double mu_r = 0.0;               // rolling slider: the rolling torque is at most mu_r (d/4) |f_n|
  double k_r = 0.0;                // rolling stiffness (0: k_t)
  double gamma_r = 0.0;            // rolling damping (absolute, as LAMMPS' gamma_roll)
  std::string tangential = "history";  // with mu > 0: "history" (Silbert's, k_t = kt_over_kn k_n) or "mindlin"
                                   // (k_t = 8 G* a, with hertz_material)
  double gamma_t_ratio = 0.0;      // mindlin: the tangential dashpot as a multiple of the normal one's eta
                                   // (LAMMPS pair granular's x_gamma_t)
  bool lammps_coefficients = false;  // hertz: k_n, gamma_n and gamma_t are gran/hertz/history's (granref's are
                                   // these times d/2: its factor sqrt(delta/d) against LAMMPS' sqrt(delta d/4))
};

// A material (hertz_material, [[material]] tables): Young's modulus and
// Poisson's ratio. Material k (1-based, in the order given) is that of a
// LAMMPS atom type k, or of every particle when only one is given.
struct MaterialParams {
  double E = 0.0, nu = 0.0;
};

struct DriveParams {
  double k_m = 1.0;                // drive spring (unit of stiffness)
  double V_d = 0.01;               // velocity of the spring end (paper)
};

// The accepted values of integrate.method, in the order of the integrators'
// table (integrate/integrator.hpp methods(), which holds each one's order and
// assumptions; a test keeps the two in step).
inline const std::vector<std::string>& integrator_method_names() {
  static const std::vector<std::string> names = {"velocity_verlet", "velocity_verlet_predicted", "position_verlet",
                                                 "symplectic_euler", "rk4", "dopri5", "rkn_sb3a"};
  return names;
}

struct IntegrateParams {
  double dt = 5e-3;                // time step (paper)
  std::string engine = "cell_list";// "reference" (all pairs) or "cell_list"
  std::string method = "velocity_verlet";  // integrate/integrator.hpp: methods() (decision, docs/accuracy.md)
  double tolerance = 1e-6;         // error tolerance of method = "dopri5" (absolute and relative)
  double skin = default_skin;      // Verlet skin of the cell-list engine
  int threads = 1;                 // OpenMP threads of the cell-list force loop (results identical for any count)
  double max_overlap = 0.1;        // instability guard: any overlap above this (in d) stops the run
  bool allow_coarse_step = false;  // run a dt of fewer than kMinStepsPerContact steps per grain-grain
                                   // contact (stability charts); refused otherwise (io/case_file.hpp)
};

struct PrepareParams {
  double spacing = 1.1;            // initial lattice spacing of the grains (> d: no overlap)
  double drag = 1.0;               // background drag rate (1/time) used only while preparing
  double t_max = 1000.0;           // give up preparing after this time (error)
  double rest_ke = 1e-8;           // at rest when grain kinetic energy per grain is below this
  double rest_plate_speed = 1e-5;  // ... and the top plate's speed is below this
  bool frictionless = false;       // compress with mu = 0 (no tangential or rolling law), the model's
                                   // friction switched on once at rest, every contact then new
};

struct RunParams {
  double t_max = 5000.0;           // drive duration
  int stop_after_slips = 1;        // stop when this many slips ended (0: never)
  double sample_every = 1.0;       // time between rows of the TSV series
  double dump_every = 0.0;         // time between LAMMPS-dump snapshots (0: none)
  double slip_threshold = 1e-2;    // plate speed marking slip start/end (paper)
  double slip_min_duration = 1.0;  // shorter excursions above the threshold are noise (decision)
  double checkpoint_every = 100.0; // time between rolling checkpoints <prefix>.latest.ckpt (0: none);
                                   // a checkpoint is also written at every slip end
};

// Rattlers and backbone (docs/protocol.md "Rattlers and backbone", decision): a contact is
// persistent if present in >= persistence of the samples over a window of
// length window; the backbone survives iterative removal of grains with fewer
// than min_contacts persistent contacts (plate grains anchor it); the rest rattle.
struct RattlerParams {
  double window = 10.0;            // W
  double persistence = 0.9;        // share of samples a persistent contact must be present in
  int min_contacts = 0;            // z_min; 0: by the contact law, d + 1 = 4 frictionless and 2 with
                                   // friction (docs/model.md "Decisions from data"); use rattler_min_contacts()
  double sample_every = 0.1;       // contact samples within a window (100 per W)
};

// One replica (docs/protocol.md "Replicas"): from the checkpoint at the end
// t_s of a slip, keep driving for delta, then freeze the spring end (V_d = 0),
// rescale rattler velocities by Q and evolve to tau = t - t_s = tau_max.
struct ReplicaParams {
  double delta = 10.0;             // t_c = t_s + delta
  double Q = 1.0;                  // rattler velocity factor at t_c (paper: [0.25, 10])
  double tau_max = 1e4;            // end of the replica, in tau = t - t_s
  int bins_per_decade = 10;        // logarithmic bins of tau, edges at 10^(k/bins_per_decade)
  double sample_every = 0.05;      // time between samples of K, U, plate state
  double dtau = 1.0;               // interval of the loss Delta K = K(tau + dtau) - K(tau) (Fig. 4)
  double t_ave = 10.0;             // window of the fluctuation sigma of U (Fig. 7)
  double collision_sample_every = 0.03;  // contact samples for counting rattler collisions (0: none);
                                   // below t_c/2 so that every contact is seen twice (t_c = 0.070 at the defaults)
  bool snapshots = false;          // VTU (+ .pvd) and LAMMPS dump at t_c and every decade of tau
  double checkpoint_every = 1000.0; // time between rolling checkpoints <prefix>.latest.ckpt during the
                                   // evolution (0: none); a killed replica resumes from the last one
  double dt = 0.0;                 // the replica's time step from the slip end on (0: the driven run's
                                   // integrate.dt): a stiff scene driven at a coarser step, its replica at a finer one
};

// Which replicas a campaign makes: for each listed slip (or each slip of size
// S in [min_slip_size, max_slip_size) of index >= first_slip, followed by at
// least min_quiet_after of stick before the next slip, the first max_slips of
// them in time or in size order), one replica per (delta, Q).
struct ReplicaSet {
  std::vector<int> slips;          // explicit slip indices (empty: select by size)
  double min_slip_size = 0.0;
  double max_slip_size = 0.0;      // 0: no upper limit; else only slips with S < this
  double min_quiet_after = 0.0;    // 0: any; else only slips whose next slip (in the driven run) starts at
                                   // least this long after their end: not a foreshock of the next
  int first_slip = 0;              // only slips of index >= this (a driven run's start-up left out)
  std::string order = "time";      // "time": the first max_slips slips; "size": the largest max_slips
  int max_slips = 0;               // 0: no limit
  std::vector<double> deltas = {10.0};
  std::vector<double> qs = {1.0};
  double tau_max = 0.0;            // this set's replicas run to it (0: replica.tau_max); a replica two
                                   // sets ask for runs to the larger of their tau_max
};

struct CampaignParams {
  int n_slips = 2;                 // the driven run stops after this many slips
  int workers = 0;                 // parallel replicas (0: one per hardware thread)
  std::vector<ReplicaSet> sets = {ReplicaSet{}};
};

struct OutputParams {
  std::string dir = "granref-out"; // folder for every output of a run
  std::string prefix = "run";      // file stem
};

// Gravity, the grains' acceleration (0: none). For imported states and the
// field's benchmarks; the paper's scene has none.
struct GravityParams {
  double x = 0.0, y = 0.0, z = 0.0;
};

// A flat wall normal to z ([[wall]] tables): at height z, a "floor" (grains
// above it) or a "ceiling" (grains below). For imported states and the
// field's benchmarks; the paper's plates are its walls.
struct WallParams {
  double z = 0.0;
  std::string side = "floor";
  int material = 1;  // hertz_material: the wall's material, 1-based
};

struct Params;
int rattler_min_contacts(const Params& P);

struct Params {
  SceneParams scene;
  ContactParams contact;
  DriveParams drive;
  IntegrateParams integrate;
  PrepareParams prepare;
  RunParams run;
  RattlerParams rattler;
  ReplicaParams replica;
  CampaignParams campaign;
  OutputParams output;
  GravityParams gravity;
  std::vector<WallParams> walls;
  std::vector<MaterialParams> materials;
};

// The rattler threshold z_min in use: rattler.min_contacts, or when it is 0
// the least number of contacts that can hold a grain under this contact law.
// A frictionless sphere needs d + 1 = 4 (normal forces only, all repulsive);
// a frictional one is held by 2 (each contact fixes 3 of its 6 degrees of
// freedom; two nearly opposite contacts balance force and torque within the
// Coulomb cones). docs/model.md "Decisions from data" has the measurement behind it.
inline int rattler_min_contacts(const Params& P) {
  if (P.rattler.min_contacts > 0) return P.rattler.min_contacts;
  return P.contact.mu > 0 ? 2 : 4;
}

}  // namespace granref
