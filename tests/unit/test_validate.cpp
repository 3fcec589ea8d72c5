// granref validate's scoring: a check passes only with a finite deviation
// within a finite tolerance; a case that did not run, or ran no check, fails;
// a code whose results are wrong fails its case.
#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "granref/io/lammps_export.hpp"
#include "granref/scene/binary_collision.hpp"
#include "granref/validate/stick_slip_case.hpp"
#include "granref/validate/validate.hpp"
#include "support/files.hpp"

using namespace granref;
using namespace granref::validation;

TEST_CASE("a validate check passes only within a finite tolerance", "[validate]") {
  CHECK(Check{"q", 1.0, 1.1, 0.2, ""}.pass());
  CHECK_FALSE(Check{"q", 1.0, 1.3, 0.2, ""}.pass());
  CHECK_FALSE(Check{"q", 1.0, NAN, 0.2, ""}.pass());
  CHECK_FALSE(Check{"q", 1.0, 1.0, NAN, ""}.pass());
  CHECK_FALSE(Check{"q", 1.0, INFINITY, INFINITY, ""}.pass());
  CHECK_FALSE(CaseResult{"c", {}, "", ""}.pass());  // no check: nothing shown
  CHECK_FALSE(CaseResult{"c", {Check{"q", 1.0, 1.0, 0.1, ""}}, "it crashed", ""}.pass());
  CHECK(CaseResult{"c", {Check{"q", 1.0, 1.0, 0.1, ""}}, "", ""}.pass());
}

namespace {
// A code that returns the state it was given: nothing moves, so no collision happens.
class Frozen : public Code {
 public:
  std::string name() const override { return "frozen"; }
  System advance(const System& s, const Params&, long long, const std::string&) override { return s; }
};
// A code that throws, as a crashed external program does.
class Broken : public Code {
 public:
  std::string name() const override { return "broken"; }
  System advance(const System&, const Params&, long long, const std::string&) override {
    throw std::runtime_error("no output");
  }
};
}  // namespace

TEST_CASE("a code with wrong results or none fails its case, naming it", "[validate]") {
  const std::string dir = granref::test::scratch_dir("validate").string();
  Frozen frozen;
  const CaseResult f = run_case("normal_impact_grain_grain", frozen, dir);
  CHECK_FALSE(f.pass());  // the spheres keep approaching: e = -1
  Broken broken;
  const CaseResult b = run_case("packing_forces", broken, dir);
  CHECK_FALSE(b.pass());
  CHECK(b.error == "broken: no output");
  CHECK(table({b}).find("packing_forces") != std::string::npos);
  CHECK_THROWS_AS(run_case("no_such_case", frozen, dir), std::invalid_argument);
  CHECK_THROWS_AS(make_code("no_such_code"), std::invalid_argument);
  CHECK_THROWS_AS(make_code("lammps", "/nonexistent/lmp"), std::invalid_argument);
  const auto j = to_json({b}, "broken");
  CHECK(j["pass"] == false);
  CHECK(j["cases"][0]["error"] == "broken: no output");
}

namespace {
// A code whose deck cannot express the law, as export-liggghts for model H.
class NoHertz : public Code {
 public:
  std::string name() const override { return "nohertz"; }
  System advance(const System& s, const Params&, long long, const std::string&) override {
    if (s.contact.normal == contact::Normal::hertz) throw LawNotExported("nohertz: hooke only");
    return s;
  }
};
}  // namespace

TEST_CASE("a case whose law the code's deck cannot express is not run: neither a pass nor a failure", "[validate]") {
  const std::string dir = granref::test::scratch_dir("validate-not-run").string();
  NoHertz code;
  const CaseResult r = run_case("hertz_normal_impact", code, dir);
  CHECK(r.not_run == "nohertz: hooke only");
  CHECK(r.error.empty());
  CHECK(r.checks.empty());
  CHECK_FALSE(r.pass());
  const CaseResult f = run_case("normal_impact_grain_grain", code, dir);  // hooke: runs, and fails (frozen)
  CHECK(f.not_run.empty());
  CHECK(table({r}).find("NOT RUN: nohertz: hooke only") != std::string::npos);
  CHECK(table({r}).find("not run (law not exported to this code): hertz_normal_impact") != std::string::npos);
  CHECK(to_json({r}, "nohertz")["pass"] == true);  // the verdict of the other cases stands
  CHECK(to_json({r}, "nohertz")["cases"][0]["not_run"] == "nohertz: hooke only");
  CHECK(to_json({r, f}, "nohertz")["pass"] == false);
  // The LIGGGHTS deck writer refuses model H with this exception.
  Params P;
  System s = binary_collision([] {
    BinaryCollisionSpec spec;
    spec.normal = contact::Normal::hertz;
    return spec;
  }());
  CHECK_THROWS_AS(export_liggghts(s, P, dir + "/liggghts", 1), LawNotExported);
}

TEST_CASE("the adapter protocol's input carries the law as granref has it and an adapter's not_run.txt is NOT RUN",
          "[validate][adapter]") {
  const std::string dir = granref::test::scratch_dir("validate-adapter").string();
  Params P;
  BinaryCollisionSpec spec;
  spec.mu = 0.5;
  spec.gamma_t = 2.0;
  spec.against_plate = true;  // a grain and a fixed sphere: two body kinds, two etas
  const System s = binary_collision(spec);
  export_adapter_input(s, P, dir + "/in", 40, 5, 0);
  export_lammps(s, P, dir + "/lammps", 40, 5, 0);
  // the state: the very data file export-lammps writes
  CHECK(granref::test::slurp(dir + "/in/scene.data") == granref::test::slurp(dir + "/lammps/scene.data"));
  const nlohmann::json c = nlohmann::json::parse(granref::test::slurp(dir + "/in/case.json"));
  CHECK(c["protocol"] == "granref-adapter/1");
  const auto& law = c["law"];
  CHECK(law["normal"] == "hooke");
  CHECK(law["k_n"].get<double>() == s.contact.k_n);
  for (int a = 0; a < 2; ++a)  // grain and fixed: granref's own eta and m_eff per pair, to the bit
    for (int b = 0; b < 2; ++b) {
      CHECK(law["eta_n"][a][b].get<double>() == s.contact.eta[a][b]);
      CHECK(law["m_eff"][a][b].get<double>() == s.contact.m_eff[a][b]);
    }
  CHECK(law["eta_n"][0][1].get<double>() != law["eta_n"][0][0].get<double>());
  CHECK(law["tangential"]["model"] == "history");
  CHECK(law["tangential"]["k_t"].get<double>() == s.contact.tangential.k_t);
  CHECK(law["tangential"]["gamma_t"].get<double>() == 2.0);
  CHECK(law["tangential"]["mu"].get<double>() == 0.5);
  CHECK(c["types_present"] == nlohmann::json::array({1, 2}));
  CHECK(c["fixed_spheres"] == true);
  CHECK(c["plate"].is_null());
  CHECK(c["run"]["dt"].get<double>() == P.integrate.dt);
  CHECK(c["run"]["steps"] == 40);
  CHECK(c["run"]["dump_every"] == 5);

  // An adapter that declines: the case is NOT RUN with its reason, neither pass nor failure.
  auto declines = make_code("cmd", "echo 'no such law here' > {case_dir}/not_run.txt");
  const CaseResult r = run_case("normal_impact_grain_grain", *declines, dir + "/declines");
  CHECK(r.not_run == "adapter: no such law here");
  CHECK(r.error.empty());
  // A failing adapter is the code's failure, named; a command without {case_dir} is refused.
  auto fails = make_code("cmd", "exit 3 # {case_dir}");
  const CaseResult f = run_case("normal_impact_grain_grain", *fails, dir + "/fails");
  CHECK(f.error.find("failed (exit status 3)") != std::string::npos);
  CHECK_THROWS_AS(make_code("cmd", "my-code"), std::invalid_argument);

  // --code yade: the adapter script run by Debian's python3, $YADE the program when one is named.
  CHECK(yade_command("/opt/g/yade.py", "") == "/usr/bin/python3 '/opt/g/yade.py' {case_dir}");
  CHECK(yade_command("/opt/g/yade.py", "/bin/sh") == "YADE='/bin/sh' /usr/bin/python3 '/opt/g/yade.py' {case_dir}");
  CHECK(yade_command("/opt/g/yade.py", "sh").rfind("YADE='/", 0) == 0);  // a name is found on PATH
  CHECK_THROWS_AS(yade_command("/opt/g/yade.py", "/nonexistent/yade"), std::invalid_argument);
  CHECK_THROWS_AS(yade_command("/opt/it's/yade.py", ""), std::invalid_argument);  // cannot be quoted
  CHECK(make_code("yade", "echo 'not here' > {case_dir}/not_run.txt")->name() == "yade");
}

TEST_CASE("the stick-slip statistics count the slips of S >= 1 d and their onset friction", "[validate]") {
  const Params P = stick_slip_case_params();
  System start;
  start.t = 100.0;
  start.pressure_force = 32.0;  // p Lx Ly
  // A plate path sampled every 0.1: sticks at rest, then slips at VX = 1 for
  // 3 time units (S = 3 d, the spring force before it 16), then a slip of
  // 0.5 d (not counted), then one of 2 d with the force before it 8.
  std::vector<PlateSample> path;
  double X = 0.0;
  auto run = [&](double duration, double VX, double F) {
    for (int k = 0; k < int(std::lround(duration / 0.1)); ++k) {
      X += VX * 0.1;
      path.push_back({start.t + 0.1 * double(path.size() + 1), X, VX, F});
    }
  };
  run(50.0, 0.0, 16.0);
  run(3.0, 1.0, 16.0);
  run(50.0, 0.0, 4.0);
  run(1.0, 0.5, 4.0);
  run(50.0, 0.0, 8.0);
  run(2.0, 1.0, 8.0);
  run(44.0, 0.0, 2.0);
  const StickSlipStatistics st = stick_slip_statistics(path, start, P);
  CHECK(st.n_slips == 2);
  CHECK(st.duration == Approx(200.0).epsilon(1e-12));
  CHECK(st.rate == Approx(2.0 / 200.0).epsilon(1e-12));
  // F_before is the force at the slip's first sample above the threshold: 16 and 8, over 32.
  CHECK(st.mu_mean == Approx(0.375).epsilon(1e-12));
  CHECK(st.mu_spread == Approx(std::sqrt(2.0) * 0.125).epsilon(1e-12));
  CHECK_THROWS_WITH(stick_slip_statistics({}, start, P), Catch::Contains("no plate path"));
  Frozen frozen;  // a code that cannot drive a state fails the case, naming why
  const CaseResult r = run_case("stick_slip_short", frozen, granref::test::scratch_dir("validate-drive").string());
  CHECK_FALSE(r.pass());
  CHECK(r.error == "frozen: this code runs no driven state (Code::drive)");
}
