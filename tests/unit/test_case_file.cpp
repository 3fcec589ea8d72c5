// Case files: the empty file is the paper's scene; every class of bad input
// is refused with a message naming the key and the accepted range.
#include <catch2/catch.hpp>

#include "granref/contact/spring_dashpot.hpp"
#include "granref/io/case_file.hpp"
#include "granref/scene/stick_slip.hpp"

using namespace granref;

TEST_CASE("an empty case file is the paper's scene", "[case]") {
  const Params P = parse_case("");
  CHECK(P.scene.N == 1000);
  CHECK(P.scene.Lx == 20.0);
  CHECK(P.scene.Ly == 5.0);
  CHECK(P.contact.e == 0.88);
  CHECK(P.contact.k_n == 1000.0);
  CHECK(P.drive.V_d == 0.01);
  CHECK(P.integrate.dt == 5e-3);
  CHECK(P.scene.pressure == 1.0);
  CHECK(P.scene.top_plate_mass == 100.0);
}

TEST_CASE("case file values are read and integers are accepted for reals", "[case]") {
  const Params P = parse_case("[scene]\nN = 20\nLx = 8\n[contact]\ne = 0.5\nclamp = true\n[integrate]\nengine = \"reference\"\n");
  CHECK(P.scene.N == 20);
  CHECK(P.scene.Lx == 8.0);
  CHECK(P.contact.e == 0.5);
  CHECK(P.contact.clamp);
  CHECK(P.integrate.engine == "reference");
}

TEST_CASE("parameters round-trip through TOML", "[case]") {
  // Values of every type set on the struct itself, read back field by field
  // (not compared through the schema that wrote them).
  Params P;
  P.scene.N = 321;
  P.scene.seed = 42;
  P.contact.e = 0.7;
  P.contact.clamp = true;
  P.contact.mu = 0.25;
  P.integrate.engine = "reference";
  P.rattler.min_contacts = 3;
  P.replica.tau_max = 1234.5;
  P.replica.snapshots = true;
  ReplicaSet set;
  set.slips = {2, 5};
  set.qs = {0.5, 2.0};
  set.tau_max = 99.0;
  P.campaign.n_slips = 6;
  P.campaign.sets = {set};
  const std::string text = params_to_toml(P);
  INFO(text);
  for (const char* line : {"N = 321", "seed = 42", "e = 0.7", "clamp = true", "mu = 0.25", "engine = \"reference\"",
                           "min_contacts = 3", "tau_max = 1234.5", "snapshots = true", "slips = [2, 5]",
                           "qs = [0.5, 2.0]", "tau_max = 99.0"})
    CHECK(text.find(line) != std::string::npos);
  const Params Q = parse_case(text);
  CHECK(Q.scene.N == 321);
  CHECK(Q.scene.seed == 42);
  CHECK(Q.contact.e == 0.7);
  CHECK(Q.contact.clamp);
  CHECK(Q.contact.mu == 0.25);
  CHECK(Q.integrate.engine == "reference");
  CHECK(Q.rattler.min_contacts == 3);
  CHECK(Q.replica.tau_max == 1234.5);
  CHECK(Q.replica.snapshots);
  REQUIRE(Q.campaign.sets.size() == 1);
  CHECK(Q.campaign.sets[0].slips == std::vector<int>{2, 5});
  CHECK(Q.campaign.sets[0].qs == std::vector<double>{0.5, 2.0});
  CHECK(Q.campaign.sets[0].tau_max == 99.0);
  CHECK(Q.scene.Lx == Params{}.scene.Lx);  // an untouched key keeps its default
}

namespace {
void check_refused(const std::string& toml, const std::vector<std::string>& must_contain) {
  INFO("case file:\n" << toml);
  try {
    parse_case(toml, "bad.toml");
    FAIL("accepted a bad case file");
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    INFO("message: " << msg);
    for (const auto& s : must_contain) CHECK(msg.find(s) != std::string::npos);
  }
}
}  // namespace

TEST_CASE("bad case files are refused with the key and the accepted range", "[case]") {
  check_refused("[contact]\ne = 1.5\n", {"contact.e", "(0, 1]"});
  check_refused("[contact]\ne = 0.0\n", {"contact.e", "(0, 1]"});
  check_refused("[integrate]\ndt = 0.0\n", {"integrate.dt", "(0, inf)"});
  check_refused("[integrate]\ndt = -1e-3\n", {"integrate.dt", "(0, inf)"});
  check_refused("[scene]\nN = 0\n", {"scene.N", "[1, 10000000]"});
  check_refused("[scene]\nN = 10.5\n", {"scene.N", "integer"});
  check_refused("[scene]\nN = \"many\"\n", {"scene.N", "integer"});
  check_refused("[contact]\ne = \"high\"\n", {"contact.e", "number"});
  check_refused("[contact]\nclamp = 1\n", {"contact.clamp", "boolean"});
  check_refused("[contact]\nee = 0.5\n", {"unknown key", "contact.ee", "k_n, e, clamp"});
  check_refused("[contakt]\ne = 0.5\n", {"unknown section", "contakt"});
  check_refused("[integrate]\nengine = \"gpu\"\n", {"integrate.engine", "cell_list", "reference"});
  check_refused("[contact]\ne = nan\n", {"contact.e"});
  check_refused("[scene]\nLx = 2.0\n", {"scene.Lx", "2 (scene.d + integrate.skin)"});
  // (max_overlap above plate_block_overlap is the stick-slip scene's refusal, test_scene.cpp: a state
  // without plates may take deep overlaps)
  check_refused("[prepare]\nspacing = 0.9\n", {"prepare.spacing", "scene.d"});
  check_refused("[contact\ne = 0.5\n", {"bad.toml", "line 1"});
  check_refused("e = 0.5\n", {"unknown section", "e"});
  check_refused("[[campaign.set]]\ndeltas = [10.0]\ntau_max = 5.0\n", {"campaign.set[0].deltas", "tau_max = 5"});
  check_refused("[[campaign.set]]\ntau_max = -1.0\n", {"campaign.set[0].tau_max", "[0, inf)"});
  check_refused("[replica]\ncheckpoint_every = -1.0\n", {"replica.checkpoint_every", "[0, inf)"});
  check_refused("[[campaign.set]]\nmax_slip_size = -0.1\n", {"campaign.set[0].max_slip_size", "[0, inf)"});
  check_refused("[[campaign.set]]\nmin_quiet_after = -1.0\n", {"campaign.set[0].min_quiet_after", "[0, inf)"});
  check_refused("[[campaign.set]]\nfirst_slip = -1\n", {"campaign.set[0].first_slip", "[0, 1000000]"});
  check_refused("[[campaign.set]]\norder = \"biggest\"\n", {"campaign.set[0].order", "\"time\" \"size\""});
}

TEST_CASE("a campaign set's size range and order round-trip and are written to JSON only when set", "[case]") {
  const Params P = parse_case("[[campaign.set]]\nmax_slip_size = 0.1\norder = \"size\"\nmin_quiet_after = 50.0\nfirst_slip = 4\n[[campaign.set]]\n");
  REQUIRE(P.campaign.sets.size() == 2);
  CHECK(P.campaign.sets[0].max_slip_size == 0.1);
  CHECK(P.campaign.sets[0].order == "size");
  CHECK(P.campaign.sets[1].max_slip_size == 0.0);
  CHECK(P.campaign.sets[1].order == "time");
  const auto j = params_to_json(P);
  CHECK(j["campaign"]["set"][0]["order"] == "size");
  CHECK(!j["campaign"]["set"][1].contains("order"));  // manifests of older campaigns stay as they were
  CHECK(!j["campaign"]["set"][1].contains("max_slip_size"));
  CHECK(j["campaign"]["set"][0]["min_quiet_after"] == 50.0);
  CHECK(!j["campaign"]["set"][1].contains("min_quiet_after"));
  CHECK(j["campaign"]["set"][0]["first_slip"] == 4);
  CHECK(!j["campaign"]["set"][1].contains("first_slip"));
  CHECK(params_to_json(parse_case(params_to_toml(P))) == j);
}

TEST_CASE("a campaign set's own tau_max round-trips and is written only when set", "[case]") {
  const Params P = parse_case("[[campaign.set]]\ndeltas = [2.0]\ntau_max = 500.0\n[[campaign.set]]\n");
  REQUIRE(P.campaign.sets.size() == 2);
  CHECK(P.campaign.sets[0].tau_max == 500.0);
  CHECK(P.campaign.sets[1].tau_max == 0.0);  // replica.tau_max
  const auto j = params_to_json(P);
  CHECK(j["campaign"]["set"][0]["tau_max"] == 500.0);
  CHECK(!j["campaign"]["set"][1].contains("tau_max"));  // manifests of older campaigns stay as they were
  CHECK(params_to_json(parse_case(params_to_toml(P))) == j);
}

TEST_CASE("the defaults are the frictional model and stored parameters from before friction read as frictionless",
          "[case]") {
  const Params P = parse_case("");
  CHECK(P.contact.mu == 0.5);
  CHECK(rattler_min_contacts(P) == 2);  // z_min by the contact law
  Params F = P;
  F.contact.mu = 0.0;
  CHECK(rattler_min_contacts(F) == 4);  // d + 1
  F.rattler.min_contacts = 3;
  CHECK(rattler_min_contacts(F) == 3);  // an explicit threshold wins
  // A full dump written before contact.mu existed: every key but that one.
  std::string old = params_to_toml(P);
  const auto at = old.find("\nmu = ");
  REQUIRE(at != std::string::npos);
  old.erase(at + 1, old.find('\n', at + 1) - at);
  CHECK(parse_stored_case(old, "old checkpoint").contact.mu == 0.0);
  CHECK(parse_case(old).contact.mu == 0.5);  // as a case file, the default
  CHECK(parse_stored_case(params_to_toml(P), "new checkpoint").contact.mu == 0.5);
}

TEST_CASE("contact.gamma_n gives LAMMPS' mass-velocity damping directly, and needs damping = mass_velocity", "[case]") {
  const Params P = parse_case("[contact]\ndamping = \"mass_velocity\"\ngamma_n = 5.0\n");
  const auto m = contact_model_for(P);
  // eta = m_eff gamma_n for every pair: m/2 grain-grain, m grain-fixed
  CHECK(m.eta_of(Body::grain, Body::grain) == 0.5 * 5.0);
  CHECK(m.eta_of(Body::grain, Body::fixed) == 5.0);
  const auto without = contact_model_for(parse_case("[contact]\ndamping = \"mass_velocity\"\n"));
  CHECK(without.eta_of(Body::grain, Body::grain) == Approx(contact::eta_for(0.88, 0.5, 1000.0)).epsilon(1e-15));
  check_refused("[contact]\ngamma_n = 5.0\n", {"contact.gamma_n", "mass_velocity"});
}
