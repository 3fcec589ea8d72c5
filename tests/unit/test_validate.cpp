// granref validate's scoring: a check passes only with a finite deviation
// within a finite tolerance; a case that did not run, or ran no check, fails;
// a code whose results are wrong fails its case.
#include <catch2/catch.hpp>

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
  CHECK_FALSE(CaseResult{"c", {}, ""}.pass());  // no check: nothing shown
  CHECK_FALSE(CaseResult{"c", {Check{"q", 1.0, 1.0, 0.1, ""}}, "it crashed"}.pass());
  CHECK(CaseResult{"c", {Check{"q", 1.0, 1.0, 0.1, ""}}, ""}.pass());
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
