// The power of granref validate's checks: each case run on a deliberately
// wrong code (granref's own engine with one fault injected), asserting which
// of its checks fail, so that a check that cannot fail a wrong code is seen.
// The faults and what they show (docs/validation-of-other-codes.md "The power
// of the checks" has the table):
//  - restitution low by 0.08 (twice the impacts' tolerance): every "e at v_n"
//    check of both normal-impact cases, and every "vs velocity Verlet" one;
//  - the clamped impacts: a code that does not clamp (e 0.5 for 0.550), and
//    e 0.04 low, fail every check;
//  - the Coulomb coefficient 10% high: the sliding impact's impulse ratio
//    (clamped too);
//  - the torque on the grain of the wrong sign: the sliding impact's spin ratio
//    (clamped too);
//  - k_t 1% high: the packing's trajectory checks; not its forces at the
//    state (every contact new: k_t enters no force there); gamma_t 1% high:
//    the forces and torques at the state;
//  - restitution 0.86 instead of 0.88 in the cooling gas (a cooling rate 15%
//    high): T / T_Haff at both times;
//  - the hooke law in place of model H: every check of hertz_normal_impact;
//    k_n 1% high: the Hertz packing's forces and its trajectory;
//  - no friction at all in the driven cell (the onset friction a third
//    lower): the stick-slip case's friction check.
//  - the Chung-Ooi tests: E* 1% high (delta_max, F_max, t_c of tests 1, 2;
//    not e), Tsuji's alpha 5% high (test 3's damped restitutions), mu 1% high
//    (test 5's sliding impacts), G* 10% high (test 4's sticking angles, not
//    its sliding ones), the pair's torques of the wrong sign (tests 7, 8).
// And every check whose tolerance is round-off against a fault at its own
// scale, which every analytic check of the same case passes (so that only
// the round-off check shows that its precision is needed):
//  - the dashpot on the full-step velocity (velocity Verlet with the
//    predicted v(t + dt), not the half-step v(t + dt/2)): a change of e by
//    O(dt^2), inside the impacts' analytic tolerances, beyond 1e-9;
//  - mu relatively 1e-6 high (sliding), k_t relatively 1e-6 high (sticking),
//    k_n and gamma_t relatively 1e-9 high (the packings' forces at the
//    state, 1e-11; the trajectories' bound grows with (1 + omega dt)^(2K)
//    to 1e-4 at K = 40 and is no longer round-off).
#include <catch2/catch.hpp>

#include <functional>
#include <set>

#include "granref/integrate/integrator.hpp"
#include "granref/integrate/velocity_verlet.hpp"
#include "granref/protocol/prepare.hpp"
#include "granref/validate/validate.hpp"
#include "support/files.hpp"

using namespace granref;
using namespace granref::validation;

namespace {

// granref's cell-list engine, the state's law changed by `fault` before it
// runs, and optionally the grains' torques negated after every evaluation.
class FaultyCode : public Code {
 public:
  FaultyCode(std::function<void(System&, Params&)> fault, bool flip_torque = false)
      : fault_(std::move(fault)), flip_(flip_torque) {}
  std::string name() const override { return "faulty"; }
  System advance(const System& s0, const Params& P0, long long steps, const std::string&) override {
    System s = s0;
    Params P = P0;
    fault_(s, P);
    if (!flip_) return advance_on_engine("cell_list", s, P, steps);
    auto inner = make_engine("cell_list", engine_config_for(s, P.integrate));
    Flipper engine(*inner, s.n_grains);
    const StepConfig cfg{P.integrate.dt, P.integrate.max_overlap};
    evaluate_forces(s, engine);
    for (long long k = 0; k < steps; ++k) velocity_verlet_step(s, engine, cfg);
    return s;
  }
  std::vector<PlateSample> drive(const System& s0, const Params& P0, long long steps, long long every,
                                 const std::string&) override {
    System s = s0;
    Params P = P0;
    fault_(s, P);
    return drive_on_engine("cell_list", s, P, steps, every);
  }

 private:
  // An engine whose torques on the grains have the wrong sign.
  struct Flipper : Engine {
    Flipper(Engine& e, std::size_t n) : inner(e), n_grains(n) {}
    const char* name() const override { return "flipper"; }
    ForceSummary compute_forces(Particles& p, const ContactHistory& h, ContactHistory& next, double dt) override {
      const ForceSummary s = inner.compute_forces(p, h, next, dt);
      for (std::size_t i = 0; i < n_grains; ++i) { p.tx[i] = -p.tx[i]; p.ty[i] = -p.ty[i]; p.tz[i] = -p.tz[i]; }
      return s;
    }
    std::vector<std::pair<int, int>> contact_pairs(const Particles& p) override { return inner.contact_pairs(p); }
    Engine& inner;
    std::size_t n_grains;
  };
  std::function<void(System&, Params&)> fault_;
  bool flip_;
};

// granref's cell-list engine under another integrator: velocity Verlet with
// the dashpot on the predicted full-step velocity is a fault of O(dt^2).
class MethodCode : public Code {
 public:
  explicit MethodCode(Method m) : method_(m) {}
  std::string name() const override { return "method"; }
  System advance(const System& s0, const Params& P, long long steps, const std::string&) override {
    System s = s0;
    auto engine = make_engine("cell_list", engine_config_for(s, P.integrate));
    auto integ = make_integrator(method_, StepConfig{P.integrate.dt, P.integrate.max_overlap});
    for (long long k = 0; k < steps; ++k) integ->step(s, *engine);
    return s;
  }
  std::vector<PlateSample> drive(const System&, const Params&, long long, long long, const std::string&) override {
    throw std::logic_error("MethodCode runs no driven case");
  }

 private:
  Method method_;
};

// The quantities of `c`'s checks that fail (every check must have run).
std::set<std::string> failing(const CaseResult& c) {
  INFO(c.name << ": " << c.error);
  REQUIRE(c.error.empty());
  std::set<std::string> out;
  for (const auto& k : c.checks)
    if (!k.pass()) out.insert(k.quantity);
  return out;
}

// Rebuilds the state's contact model with another restitution (its own damping convention kept).
void set_e(System& s, double e) {
  const auto& m = s.contact;
  const std::array<double, n_body_kinds> inv = {1.0 / s.m, 0.0, s.top.present ? 1.0 / s.top.M : 0.0};
  contact::ContactModel t = contact::make_model(m.d, m.k_n, e, m.clamp, inv, m.damping);
  t.tangential = m.tangential;
  s.contact = t;
}

std::string dir(const std::string& name) { return test::scratch_dir("validate-power-" + name).string(); }

}  // namespace

TEST_CASE("validate's normal impacts fail a restitution low by twice their tolerance", "[validate][power]") {
  FaultyCode code([](System& s, Params&) { set_e(s, 0.80); });
  for (const char* name : {"normal_impact_grain_grain", "normal_impact_grain_wall"}) {
    const auto bad = failing(run_case(name, code, dir(name)));
    INFO(name);
    CHECK(bad.size() == 6);  // e and e vs velocity Verlet at each of the three speeds
  }
}

TEST_CASE("validate's clamped impacts fail a code that does not clamp, and a restitution low by twice their tolerance",
          "[validate][power]") {
  SECTION("unclamped: e = 0.5 instead of e_c = 0.550, every check") {
    FaultyCode code([](System& s, Params&) { s.contact.clamp = false; });
    CHECK(failing(run_case("normal_impact_clamped", code, dir("unclamped"))).size() == 12);
  }
  SECTION("e 0.04 low (clamped)") {
    FaultyCode code([](System& s, Params&) { set_e(s, 0.46); });
    CHECK(failing(run_case("normal_impact_clamped", code, dir("clamped-e"))).size() == 12);
  }
}

TEST_CASE("validate's sliding impact fails a Coulomb limit 10% high, and a torque of the wrong sign",
          "[validate][power]") {
  SECTION("mu 10% high: the impulse ratio and the trajectory") {
    FaultyCode code([](System& s, Params&) { s.contact.tangential.mu *= 1.10; });
    const auto bad = failing(run_case("oblique_impact_sliding", code, dir("mu")));
    CHECK(bad.count("|dv_t| / (mu |dv_n|) at v_n = 0.01"));
    CHECK(bad.count("|dv_t| / (mu |dv_n|) at v_n = 0.1"));
    CHECK(bad.count("dv_n, dv_t, dw vs velocity Verlet at v_n = 0.01"));
    CHECK(!bad.count("dw d / (5 |dv_t|) at v_n = 0.01"));  // the spin follows the impulse: that check cannot see mu
  }
  SECTION("clamped: mu 10% high fails the impulse ratio, the torque's sign the spin ratio") {
    FaultyCode mu([](System& s, Params&) { s.contact.tangential.mu *= 1.10; });
    const auto bad = failing(run_case("oblique_impact_sliding_clamped", mu, dir("mu-clamped")));
    CHECK(bad.count("|dv_t| / (mu |dv_n|) at v_n = 0.01"));
    CHECK(bad.count("|dv_t| / (mu |dv_n|) at v_n = 0.1"));
    FaultyCode flip([](System&, Params&) {}, true);
    CHECK(failing(run_case("oblique_impact_sliding_clamped", flip, dir("torque-clamped"))).count(
        "dw d / (5 |dv_t|) at v_n = 0.1"));
  }
  SECTION("the grain's torque of the wrong sign: the spin ratio") {
    FaultyCode code([](System&, Params&) {}, true);
    const auto bad = failing(run_case("oblique_impact_sliding", code, dir("torque")));
    CHECK(bad.count("dw d / (5 |dv_t|) at v_n = 0.01"));
    CHECK(bad.count("dw d / (5 |dv_t|) at v_n = 0.1"));
  }
}

TEST_CASE("validate's packing cases: k_t 1% high fails the trajectory but not the forces at the state, gamma_t 1% "
          "high fails both", "[validate][power]") {
  // At the state every contact is new (its history zero), so k_t contributes
  // nothing to its forces: packing_forces cannot see k_t, packing_trajectory can.
  FaultyCode kt([](System& s, Params&) { s.contact.tangential.k_t *= 1.01; });
  CHECK(failing(run_case("packing_forces", kt, dir("kt-forces"))).empty());
  const auto path = failing(run_case("packing_trajectory", kt, dir("kt-path")));
  CHECK(path.count("position, max deviation / d"));
  CHECK(path.count("velocity, max deviation / max |value|"));
  CHECK(path.count("torque, max deviation / max |value|"));
  FaultyCode gt([](System& s, Params&) { s.contact.tangential.gamma_t *= 1.01; });
  const auto forces = failing(run_case("packing_forces", gt, dir("gt-forces")));
  CHECK(forces.count("force, max deviation / max |value|"));
  CHECK(forces.count("torque, max deviation / max |value|"));
}

TEST_CASE("validate's Hertz cases fail a code that runs the hooke law, and a k_n 1% high", "[validate][power]") {
  // hooke with the same eta rebounds at e = 0.88 whatever the speed; model H
  // at 0.96-0.98, more than 4 times the widest tolerance (0.020 at v_n = 1) away.
  FaultyCode hooke([](System& s, Params&) { s.contact.normal = contact::Normal::hooke; });
  CHECK(failing(run_case("hertz_normal_impact", hooke, dir("hertz-hooke"))).size() == 6);
  FaultyCode kn([](System& s, Params&) { s.contact.k_n *= 1.01; });
  const auto forces = failing(run_case("hertz_packing_forces", kn, dir("hertz-kn")));
  CHECK(forces.count("force, max deviation / max |value|"));
  const auto path = failing(run_case("hertz_packing_trajectory", kn, dir("hertz-kn-path")));
  CHECK(path.count("position, max deviation / d"));
  CHECK(path.count("velocity, max deviation / max |value|"));
}

TEST_CASE("validate's cooling gas fails a cooling rate 15% high", "[validate][power][slow]") {
  FaultyCode code([](System& s, Params&) { set_e(s, 0.86); });  // 1 - e^2: 0.2256 -> 0.2604
  const auto bad = failing(run_case("homogeneous_cooling", code, dir("cooling")));
  CHECK(bad.count("T / T_Haff at t = 1 t0"));
  CHECK(bad.count("T / T_Haff at t = 2 t0"));
}

TEST_CASE("validate's stick-slip case fails a frictionless code", "[validate][power][slow]") {
  FaultyCode code([](System& s, Params&) { s.contact.tangential.mu = 0.0; });
  const CaseResult c = run_case("stick_slip_short", code, dir("stick-slip"));
  const auto bad = failing(c);
  CHECK(bad.size() >= 1);
  bool friction = false;
  for (const auto& q : bad) friction |= q.rfind("F_before / (p Lx Ly)", 0) == 0;
  CHECK(friction);
}

TEST_CASE("validate's round-off checks fail a fault at their own scale that the analytic checks pass",
          "[validate][power]") {
  auto vs_verlet = [](const std::set<std::string>& bad) {
    std::size_t n = 0;
    for (const auto& q : bad) n += q.find("vs velocity Verlet") != std::string::npos;
    return n;
  };
  SECTION("the dashpot on the full-step velocity: e vs velocity Verlet fails, e passes") {
    MethodCode code(Method::velocity_verlet_predicted);
    for (const char* name :
         {"normal_impact_grain_grain", "normal_impact_grain_wall", "normal_impact_clamped", "hertz_normal_impact"}) {
      const auto bad = failing(run_case(name, code, dir(std::string("predicted-") + name)));
      INFO(name);
      const std::size_t speeds = std::string(name) == "normal_impact_clamped" ? 6 : 3;  // grain and wall
      CHECK(bad.size() == speeds);       // only ...
      CHECK(vs_verlet(bad) == speeds);   // ... each speed's "e at v_n = ..., vs velocity Verlet"
    }
  }
  SECTION("mu relatively 1e-6 high: the sliding impact's round-off check fails, its ratios pass") {
    FaultyCode code([](System& s, Params&) { s.contact.tangential.mu *= 1.0 + 1e-6; });
    const auto bad = failing(run_case("oblique_impact_sliding", code, dir("mu-1e-6")));
    CHECK(bad.size() == 2);
    CHECK(vs_verlet(bad) == 2);
  }
  SECTION("k_t relatively 1e-6 high: the sticking impact's round-off check fails, beta passes") {
    FaultyCode code([](System& s, Params&) { s.contact.tangential.k_t *= 1.0 + 1e-6; });
    const auto bad = failing(run_case("oblique_impact_sticking", code, dir("kt-1e-6")));
    CHECK(bad.size() == 2);
    CHECK(vs_verlet(bad) == 2);
  }
  SECTION("k_n or gamma_t relatively 1e-9 high: the packings' forces at the state (1e-11) fail") {
    FaultyCode kn([](System& s, Params&) { s.contact.k_n *= 1.0 + 1e-9; });
    CHECK(failing(run_case("packing_forces", kn, dir("kn-1e-9"))).count("force, max deviation / max |value|"));
    FaultyCode gt([](System& s, Params&) { s.contact.tangential.gamma_t *= 1.0 + 1e-9; });
    CHECK(failing(run_case("packing_forces", gt, dir("gt-1e-9"))).count("torque, max deviation / max |value|"));
    FaultyCode hkn([](System& s, Params&) { s.contact.k_n *= 1.0 + 1e-9; });
    CHECK(failing(run_case("hertz_packing_forces", hkn, dir("hertz-kn-1e-9"))).count("force, max deviation / max |value|"));
  }
}

namespace {
// Every pair of materials' constant scaled: (4/3) E* (k_hertz) or 8 G* (k_mindlin).
void scale_materials(System& s, double k_hertz, double k_mindlin) {
  for (auto& row : s.contact.material_pairs)
    for (auto& pair : row) { pair.k_hertz *= k_hertz; pair.k_mindlin *= k_mindlin; }
}
}  // namespace

TEST_CASE("validate's Chung-Ooi tests fail a wrong E*, Tsuji alpha, mu, G* and torque", "[validate][power]") {
  SECTION("E* 1% high: delta_max, F_max and t_c of tests 1 and 2 (delta and t_c ~ E*^(-2/5)), not e") {
    FaultyCode code([](System& s, Params&) { scale_materials(s, 1.01, 1.0); });
    for (int t : {1, 2}) {
      const auto bad = failing(run_case("chung_ooi_" + std::to_string(t), code, dir("co-E" + std::to_string(t))));
      CHECK(bad.size() == 6);  // delta_max, F at delta_max and t_c for each material
      for (const auto& q : bad) CHECK(q.rfind("e, ", 0) != 0);
    }
  }
  SECTION("Tsuji's alpha 5% high: every damped restitution of test 3") {
    FaultyCode code([](System& s, Params&) { s.contact.tsuji_alpha *= 1.05; });
    const auto bad = failing(run_case("chung_ooi_3", code, dir("co-alpha")));
    CHECK(bad.size() == 8);  // e = 0.2 to 0.8 for both materials (e = 1 has alpha 0.0036: 5% of it is too little)
  }
  SECTION("mu 1% high: the sliding impacts of test 5 against rigid-body sliding") {
    FaultyCode code([](System& s, Params&) { s.contact.tangential.mu *= 1.01; });
    const auto bad = failing(run_case("chung_ooi_5", code, dir("co-mu")));
    CHECK(bad.count("v_t after / 5 m/s vs sliding, steel, v_t = 20"));
    CHECK(bad.count("R w after / 5 m/s vs sliding, polyethylene, v_t = 20"));
    CHECK(bad.count("v_t after / 5 m/s, steel, v_t = 20"));
  }
  SECTION("G* 10% high: the sticking impacts of test 4 at small angles") {
    FaultyCode code([](System& s, Params&) { scale_materials(s, 1.0, 1.10); });
    const auto bad = failing(run_case("chung_ooi_4", code, dir("co-G")));
    CHECK(bad.count("R w after / 3.9 m/s, aluminium oxide, angle_deg = 15"));
    CHECK(bad.count("R w after / 3.9 m/s, aluminium alloy, angle_deg = 5"));
    CHECK(!bad.count("v_t after / 3.9 m/s vs sliding, aluminium oxide, angle_deg = 80"));  // sliding: G* does not enter
  }
  SECTION("the pair's torques of the wrong sign: the spins of tests 7 and 8") {
    FaultyCode code([](System&, Params&) {}, true);  // (the flip is the pair loop's: a wall's torque is not flipped)
    CHECK(failing(run_case("chung_ooi_7", code, dir("co-torque7"))).count("R w after / 0.2 m/s, copper, w = 22"));
    CHECK(failing(run_case("chung_ooi_8", code, dir("co-torque8"))).count("R w after / 0.2 m/s, nylon, w = 22"));
  }
}
