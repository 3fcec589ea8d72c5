// The cell-list engine against the reference engine: forces on random
// configurations (RapidCheck), the contact sets, Newton's third law, and a
// long stick-slip trajectory.
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <cmath>

#include "granref/contact/dispatch.hpp"
#include "granref/core/random.hpp"
#include "granref/engine/cell_list_engine.hpp"
#include "granref/engine/reference_engine.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/observe/ledger.hpp"
#include "support/generators.hpp"
#include "support/polydisperse.hpp"
#include "support/scenes.hpp"
#include "support/tolerances.hpp"

using namespace granref;

using test::in;

namespace {

struct Config {
  Box box;
  double skin;
  Particles p;
};

// Random particles of all three body kinds in a slab (or, one box in three,
// a box periodic in z too), some placed exactly on cell boundaries, some near
// the periodic faces (and beyond them: positions are unwrapped), some exactly touching another particle (plate grains
// included), at moderate density so that contacts abound.
Config random_config() {
  Config c;
  c.box = Box{*in(2.6, 9.0), *in(2.6, 9.0)};
  // One configuration in three periodic in z too (the cooling gas's box).
  const bool periodic_z = *rc::gen::inRange(0, 3) == 0;
  if (periodic_z) c.box.Lz = *in(2.6, 9.0);
  // skin from tiny to the largest the box allows (L > 2 (d + skin))
  const double skin_max = 0.5 * std::min({c.box.Lx, c.box.Ly, periodic_z ? c.box.Lz : 1e300}) - 1.0;
  c.skin = *in(0.01, 0.999) * skin_max;
  const double r_list = 1.0 + c.skin;
  const int ncx = std::max(1, int(std::floor(c.box.Lx / r_list)));
  const double cell = c.box.Lx / ncx;
  const double height = periodic_z ? c.box.Lz : *in(1.0, 4.0);
  const int n = *rc::gen::inRange(2, 120);
  for (int i = 0; i < n; ++i) {
    const int kind = *rc::gen::inRange(0, 10);
    double x = *in(0.0, c.box.Lx), y = *in(0.0, c.box.Ly);
    double z = *in(0.0, height);
    if (periodic_z && kind == 6) z = c.box.Lz * *rc::gen::inRange(-1, 3) + *in(-0.3, 0.3);  // across a z face, unwrapped
    if (kind == 0) x = cell * *rc::gen::inRange(0, ncx + 1);          // exactly on a cell boundary
    if (kind == 1) x = *in(-0.3, 0.3);                                // across the periodic face
    if (kind == 2) y = c.box.Ly * *rc::gen::inRange(-1, 3) + *in(-0.2, 0.2);  // unwrapped images
    const Body b = kind == 3 ? Body::fixed : kind == 4 ? Body::top_plate : Body::grain;
    if (kind == 5 && i > 0) {  // exactly touching the previous particle (often a plate grain): r == d
      c.p.add(c.p.x.back() + 1.0, c.p.y.back(), c.p.z.back(), Body::grain);
    } else {
      c.p.add(x, y, z, b);
    }
    c.p.vx.back() = *in(-1, 1); c.p.vy.back() = *in(-1, 1); c.p.vz.back() = *in(-1, 1);
    if (c.p.body.back() == Body::grain) {  // plates do not spin
      c.p.wx.back() = *in(-2, 2); c.p.wy.back() = *in(-2, 2); c.p.wz.back() = *in(-2, 2);
    }
  }
  return c;
}

// A history for some nearby pairs (in contact or not: the engines must keep
// exactly those of pairs in contact), |xi| up to 0.02 d, ascending keys.
// With rolling, a rolling displacement beside each xi (|psi| up to 0.02 d too).
ContactHistory random_history(std::size_t n, bool rolling) {
  ContactHistory h;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < std::min(n, i + 40); ++j)
      if (*rc::gen::inRange(0, 3) == 0) {
        const double xi[3] = {*in(-0.02, 0.02), *in(-0.02, 0.02), *in(-0.02, 0.02)};
        if (rolling) {
          const double psi[3] = {*in(-0.02, 0.02), *in(-0.02, 0.02), *in(-0.02, 0.02)};
          h.push_back(pair_key(std::uint32_t(i), std::uint32_t(j)), xi, psi);
        } else {
          h.push_back(pair_key(std::uint32_t(i), std::uint32_t(j)), xi[0], xi[1], xi[2]);
        }
      }
  return h;
}

// Both engines on one state: the same contacts, forces, torques, histories
// and every field of the force summary (within round-off: the engines find
// their separations differently), Newton's third law. mu > 0: histories
// kept, one per contact with a normal; rolling: psi beside xi.
void compare_engines(const Config& c, const contact::ContactModel& table, double mu, bool rolling,
                     const ContactHistory& history, double dt) {
  const EngineConfig cfg{c.box, table, c.skin};
  ReferenceEngine ref(cfg);
  CellListEngine cell(cfg);
  Particles a = c.p, b = c.p;
  ContactHistory next_a, next_b;
  const ForceSummary sa = ref.compute_forces(a, history, next_a, dt);
  const ForceSummary sb = cell.compute_forces(b, history, next_b, dt);

  RC_ASSERT(ref.contact_pairs(a) == cell.contact_pairs(b));  // never misses (nor invents) a contact
  RC_ASSERT(cell.n_candidates() >= sb.n_contacts);
  RC_ASSERT(sa.n_contacts == sb.n_contacts);

  // Scale: the largest pair force is at most k_n d + eta v_max.
  double f_max = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    f_max = std::max({f_max, std::abs(a.fx[i]), std::abs(a.fy[i]), std::abs(a.fz[i])});
  const double tol = test::force_rel_tol * std::max(f_max, 1.0);
  double sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < a.size(); ++i) {
    RC_ASSERT(std::abs(a.fx[i] - b.fx[i]) <= tol);
    RC_ASSERT(std::abs(a.fy[i] - b.fy[i]) <= tol);
    RC_ASSERT(std::abs(a.fz[i] - b.fz[i]) <= tol);
    sum[0] += b.fx[i]; sum[1] += b.fy[i]; sum[2] += b.fz[i];
  }
  // Newton's third law: pair forces cancel up to round-off, which grows at
  // most like the number of terms summed (2 per contact) times eps F_max.
  const double third_tol = 4.0 * double(sb.n_contacts + 1) * test::eps * std::max(f_max, 1.0);
  for (double s : sum) RC_ASSERT(std::abs(s) <= third_tol);
  // Torques: sums of the same tangential terms, R |F_t| <= F_max R_max each
  // (R_max <= 1.2 d in every state here).
  for (std::size_t i = 0; i < a.size(); ++i) {
    RC_ASSERT(std::abs(a.tx[i] - b.tx[i]) <= 1.2 * tol);
    RC_ASSERT(std::abs(a.ty[i] - b.ty[i]) <= 1.2 * tol);
    RC_ASSERT(std::abs(a.tz[i] - b.tz[i]) <= 1.2 * tol);
  }
  // The same histories kept, for the same pairs: one per contact with friction, none without.
  RC_ASSERT(next_a.pair == next_b.pair);
  // (a contact at r = 0 has no normal, hence no force and no history)
  std::size_t with_normal = 0;
  for (const auto& [i, j] : ref.contact_pairs(a)) {
    double dx = a.x[j] - a.x[i], dy = a.y[j] - a.y[i], dz = a.z[j] - a.z[i];
    c.box.minimum_image(dx, dy, dz);
    with_normal += (dx * dx + dy * dy + dz * dz) > 0.0;
  }
  RC_ASSERT(next_a.size() == (mu > 0 ? with_normal : 0u));
  for (std::size_t k = 0; k < next_a.xi.size(); ++k) RC_ASSERT(std::abs(next_a.xi[k] - next_b.xi[k]) <= 1e-15);
  // the rolling histories likewise (|psi| <= 0.02 + |v_r| dt: 1e-15 is a few ulps of it)
  RC_ASSERT(next_a.roll.size() == (rolling ? next_a.xi.size() : 0u));
  RC_ASSERT(next_b.roll.size() == next_a.roll.size());
  for (std::size_t k = 0; k < next_a.roll.size(); ++k) RC_ASSERT(std::abs(next_a.roll[k] - next_b.roll[k]) <= 1e-15);
  // Every field of the summary: the counts exactly, the sums of energies and
  // rates to round-off of their size (1e-12 relative: thousands of terms of a
  // few ulps each).
  auto close = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::max({1.0, std::abs(x), std::abs(y)}); };
  RC_ASSERT(close(sa.U_elastic, sb.U_elastic));
  RC_ASSERT(close(sa.P_dissipation, sb.P_dissipation));
  RC_ASSERT(sa.max_overlap == sb.max_overlap);
  RC_ASSERT(close(sa.U_tangential, sb.U_tangential));
  RC_ASSERT(close(sa.P_tangential, sb.P_tangential));
  RC_ASSERT(close(sa.E_slide, sb.E_slide));
  RC_ASSERT(sa.n_sliding == sb.n_sliding);
  RC_ASSERT(sa.n_near_limit == sb.n_near_limit);
  RC_ASSERT(close(sa.U_rolling, sb.U_rolling));
  RC_ASSERT(close(sa.P_rolling, sb.P_rolling));
  RC_ASSERT(close(sa.E_slide_rolling, sb.E_slide_rolling));
}

// A contact model with friction mu (0: none), rolling or not, and a random
// normal law: hooke with the linear dashpot (the paper's) or the toy model's
// power law (eps = 0.3, whose cell-list path no other test runs; equal
// spheres only), or hertz.
contact::ContactModel random_model(double mu, bool rolling, bool power_allowed) {
  auto table = contact::make_model(1.0, 1000.0, 0.88, *rc::gen::arbitrary<bool>(), {1.0, 0.0, 0.01});
  table.with_friction(mu, 2.0 / 7.0, *rc::gen::element(0.0, 5.0));
  const int normal = *rc::gen::inRange(power_allowed ? 0 : 1, 3);
  if (normal == 0) table.with_power_dashpot(0.6);
  if (normal == 2) table.normal = contact::Normal::hertz;
  if (rolling) table.with_rolling(*rc::gen::element(0.01, 0.1, 1.0), 0.0, *rc::gen::element(0.0, 2.0));
  return table;
}

}  // namespace

TEST_CASE("cell list matches reference on random configurations", "[engines]") {
  rc::prop("forces, torques, histories, contacts, third law, every field of the summary", [] {
    Config c = random_config();
    const double mu = *rc::gen::element(0.0, 0.3, 0.5, 1.0);
    const bool rolling = mu > 0 && *rc::gen::arbitrary<bool>();
    const contact::ContactModel table = random_model(mu, rolling, true);
    compare_engines(c, table, mu, rolling, random_history(c.p.size(), rolling), *rc::gen::element(0.0, 5e-3));
  });
}

TEST_CASE("cell list matches reference on random polydisperse configurations", "[engines][polydisperse]") {
  // Grains of size ratios 1:1.2, 1:2 and 1:5 (test::polydisperse_gas, some of
  // them overlapping by up to 10% of their contact distance), with fixed and
  // top-plate spheres of their own radii among them, friction and rolling.
  rc::prop("the same, with every pair's own contact distance, m_eff, R_eff and lever arms", [] {
    test::PolydisperseSpec sp;
    sp.N = *rc::gen::inRange(2, 120);
    sp.ratio = *rc::gen::element(1.2, 2.0, 5.0);
    sp.phi = *in(0.05, 0.3);
    sp.overlap = 0.1;
    sp.seed = *rc::gen::inRange(1, 1000000);
    System s = test::polydisperse_gas(sp);
    for (std::size_t i = 0; i < s.p.size(); ++i) {  // one sphere in ten fixed, one in ten a top-plate member
      const int kind = *rc::gen::inRange(0, 10);
      if (kind == 0) s.p.body[i] = Body::fixed;
      if (kind == 1) s.p.body[i] = Body::top_plate;
      if (s.p.body[i] == Body::grain) {
        s.p.wx[i] = *in(-2, 2); s.p.wy[i] = *in(-2, 2); s.p.wz[i] = *in(-2, 2);
      }
    }
    Config c;
    c.box = s.box;
    c.skin = *in(0.01, 0.999) * (0.5 * s.box.Lx - s.contact.reach);
    const double mu = *rc::gen::element(0.0, 0.3, 0.5, 1.0);
    const bool rolling = mu > 0 && *rc::gen::arbitrary<bool>();
    contact::ContactModel table = random_model(mu, rolling, false);
    if (*rc::gen::inRange(0, 4) == 0) {  // Hertz-Mindlin from material constants, two materials
      Params P;
      P.contact.normal = "hertz_material";
      P.contact.damping = "tsuji";
      P.contact.mu = mu;
      P.contact.tangential = "mindlin";
      P.contact.gamma_t_ratio = *rc::gen::element(0.0, 0.5);
      if (rolling) { P.contact.rolling = "sds"; P.contact.mu_r = 0.1; P.contact.k_r = 100.0; }
      P.materials = {MaterialParams{1e4, 0.3}, MaterialParams{5e3, 0.25}};
      table = contact_model_for(P);
      for (std::size_t i = 0; i < s.p.size(); ++i) s.p.material.push_back(std::uint8_t(*rc::gen::inRange(0, 2)));
    }
    table.sizes = contact::Sizes::per_particle;
    table.reach = s.contact.reach;
    c.p = s.p;
    compare_engines(c, table, mu, rolling, random_history(c.p.size(), rolling), *rc::gen::element(0.0, 5e-3));
  });
}

namespace {
// Largest |x_a - x_b| over grains and plate coordinates.
double max_deviation(const System& a, const System& b) {
  double dev = std::max(std::abs(a.top.X - b.top.X), std::abs(a.top.Z - b.top.Z));
  for (std::size_t i = 0; i < a.n_grains; ++i)
    dev = std::max({dev, std::abs(a.p.x[i] - b.p.x[i]), std::abs(a.p.y[i] - b.p.y[i]), std::abs(a.p.z[i] - b.p.z[i])});
  return dev;
}

// Drives copies of a prepared scene with the two engines, and a third copy with
// the reference engine perturbed by one ulp, of random sign, in every grain's x
// at every step: the chaos baseline. The engines differ by round-off at every
// step (e.g. the reference divides by r where the cell list multiplies by 1/r),
// so the baseline injects round-off at the same rate; both then grow at the
// same Lyapunov rate, and the engines may deviate at most 100 x the baseline
// (the factor absorbs the spread between realisations; measured ratios are in
// the test's INFO), and both must stay far below the grain size.
void compare_trajectories(const Params& P, long long n_steps, double agitation) {
  System s0 = test::prepared<CellListEngine>(P);
  // Stir: random grain velocities of rms `agitation` (and spins of rms 2
  // agitation / d with friction), so that contacts form, slide and break and
  // grains cross cells within the window (a jammed cell barely moves).
  test::stir(s0, P.scene.seed, 77, agitation, P.contact.mu > 0 ? 2.0 * agitation : 0.0);
  Rng rng(P.scene.seed, 79);
  System a = s0, b = s0, c = s0;
  for (std::size_t i = 0; i < c.n_grains; ++i) c.p.x[i] = std::nextafter(c.p.x[i], 1e300);
  ReferenceEngine ra(engine_config_for(P)), rc_(engine_config_for(P));
  CellListEngine cb(engine_config_for(P));
  const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
  evaluate_forces(a, ra); evaluate_forces(b, cb); evaluate_forces(c, rc_);
  std::size_t contacts_changed = 0, prev = a.last.n_contacts;
  double worst_ratio = 0.0;
  for (long long k = 1; k <= n_steps; ++k) {
    velocity_verlet_step(a, ra, cfg);
    velocity_verlet_step(b, cb, cfg);
    velocity_verlet_step(c, rc_, cfg);
    for (std::size_t i = 0; i < c.n_grains; ++i)
      c.p.x[i] = std::nextafter(c.p.x[i], rng.uniform() < 0.5 ? -1e300 : 1e300);
    contacts_changed += a.last.n_contacts != prev;
    prev = a.last.n_contacts;
    if (k % 500 != 0) continue;
    // Along the whole growth curve (from ~1e-15 to ~1e-3 here): engines no
    // further apart than 100 x the chaos baseline, with a floor of 100 ulps of
    // a coordinate ~10 d (2e-13) for the first, round-off-dominated checkpoints.
    const double dev = max_deviation(a, b), base = max_deviation(a, c);
    worst_ratio = std::max(worst_ratio, dev / base);
    INFO("step " << k << ": engine deviation " << dev << ", chaos baseline " << base);
    REQUIRE(dev <= 100.0 * base + 2e-13);
  }
  INFO("contact-count changes " << contacts_changed << ", cell-list builds " << cb.n_builds()
                                << ", worst deviation / baseline " << worst_ratio);
  CHECK(contacts_changed > 100);     // contacts did form and break
  CHECK(cb.n_builds() > 1);          // grains did cross cells (lists were rebuilt)
}
}  // namespace

TEST_CASE("engines agree over 1e4 steps of a small stick-slip cell", "[engines]") {
  Params P = test::small_cell(160);
  P.integrate.skin = 0.02;  // small skin: frequent rebuilds
  compare_trajectories(P, 10000, 0.005);
}

TEST_CASE("engines agree over 1e4 steps of a small frictional stick-slip cell", "[engines]") {
  Params P = test::small_cell(160);
  P.contact.mu = 0.5;
  P.integrate.skin = 0.02;
  compare_trajectories(P, 10000, 0.005);
}

TEST_CASE("engines agree over 1e4 steps of the paper's scene", "[engines][slow]") {
  Params P;
  P.integrate.skin = 0.02;
  compare_trajectories(P, 10000, 0.005);
}
