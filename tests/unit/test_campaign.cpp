// The campaign end to end on a small cell ([e2e], its own ctest label): the
// driven run to its slips, replicas at two Delta, outputs well formed with
// the rattler fraction reported; interrupted (driven run killed, a replica
// lost, a replica killed) and resumed, it redoes only what was unfinished and produces the
// same bytes, whatever the number of workers.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "granref/io/case_file.hpp"
#include "granref/protocol/campaign.hpp"
#include "granref/protocol/drive.hpp"
#include "granref/protocol/replica.hpp"
#include "support/files.hpp"
#include "support/scenes.hpp"

using namespace granref;
namespace fs = std::filesystem;
using test::slurp;

namespace {
Params small_campaign(const fs::path& dir) {
  Params P = test::small_cell(160);
  P.run.t_max = 2000.0;
  P.run.checkpoint_every = 20.0;
  P.campaign.n_slips = 2;
  P.campaign.workers = 2;
  ReplicaSet set;
  set.slips = {1};
  set.deltas = {1.0, 10.0};
  P.campaign.sets = {set};
  P.replica.tau_max = 120.0;
  P.replica.checkpoint_every = 30.0;
  P.output.dir = dir.string();
  return P;
}
}  // namespace

TEST_CASE("a reduced campaign runs end to end and resumes without redoing finished work", "[e2e]") {
  const fs::path root = test::scratch_dir("campaign");
  fs::remove_all(root);
  const Params P = small_campaign(root / "straight");
  const CampaignReport a = run_campaign(P);
  CHECK(a.slips_found == 2);
  CHECK(a.replicas_total == 2);
  CHECK(a.replicas_run == 2);
  CHECK(a.replicas_failed == 0);

  const auto manifest = nlohmann::json::parse(slurp(a.manifest));
  CHECK(manifest["parameters"] == params_to_json(P));
  CHECK(manifest["driven"]["status"] == "done");
  for (const char* id : {"s0001-d1-q1", "s0001-d10-q1"}) {
    INFO(id);
    const auto& m = manifest["replicas"][id];
    CHECK(m["status"] == "done");
    const double f = m["rattler_fraction_mean"];
    CHECK(f > 0.0);  // the cell is jammed but rattlers remain
    CHECK(f < 0.5);
    const auto j = nlohmann::json::parse(slurp(root / "straight" / "replicas" / (std::string(id) + ".json")));
    CHECK(j["parameters"]["replica"]["tau_max"] == 120.0);
    CHECK(j["rattlers"]["n_classifications"] > 0);
    const std::string bins = slurp(root / "straight" / "replicas" / (std::string(id) + ".bins.tsv"));
    CHECK(bins.find("# tau_lo\ttau_hi\ttau_mean\tn\tK\t") != std::string::npos);
    CHECK(std::count(bins.begin(), bins.end(), '\n') > 10);
  }
  // Different Delta after the same slip share t_s.
  CHECK(manifest["replicas"]["s0001-d1-q1"]["t_s"] == manifest["replicas"]["s0001-d10-q1"]["t_s"]);

  SECTION("a second invocation does nothing") {
    const CampaignReport again = run_campaign(P);
    CHECK(!again.driven_ran);
    CHECK(again.replicas_run == 0);
    CHECK(again.replicas_skipped == 2);
  }
  SECTION("a lost replica is redone alone, on one worker, with the same bytes") {
    nlohmann::json m = nlohmann::json::parse(slurp(a.manifest));
    m["replicas"]["s0001-d10-q1"]["status"] = "running";  // as if killed mid-way
    std::ofstream(a.manifest) << m.dump();
    const fs::path bins = root / "straight" / "replicas" / "s0001-d10-q1.bins.tsv";
    const std::string before = slurp(bins);
    fs::remove(bins);
    fs::remove(root / "straight" / "replicas" / "s0001-d10-q1.json");
    Params P1 = P;
    P1.campaign.workers = 1;  // not part of the campaign's identity
    const CampaignReport r = run_campaign(P1);
    CHECK(!r.driven_ran);
    CHECK(r.replicas_run == 1);
    CHECK(r.replicas_skipped == 1);
    CHECK(slurp(bins) == before);
  }
  SECTION("a replica killed mid-way is resumed from its rolling checkpoint, with the same bytes") {
    const fs::path dir = root / "straight" / "replicas";
    const std::string id = "s0001-d10-q1";
    const std::string before = slurp(dir / (id + ".bins.tsv"));
    for (const char* ext : {".bins.tsv", ".json", ".rattlers.tsv"}) fs::remove(dir / (id + ext));
    Params R = P;  // the replica as the campaign sets it up
    R.output.dir = dir.string();
    R.output.prefix = id;
    R.replica.delta = 10.0;
    struct Killed {};
    CHECK_THROWS_AS(run_replica((root / "straight" / "driven" / "run.slip-0001.ckpt").string(), R,
                                [](double tau, double) { if (tau >= 80.0) throw Killed{}; }),
                    Killed);
    REQUIRE(fs::exists(dir / (id + ".latest.ckpt")));
    nlohmann::json m = nlohmann::json::parse(slurp(a.manifest));
    m["replicas"][id]["status"] = "running";
    std::ofstream(a.manifest) << m.dump();
    std::ostringstream log;
    const CampaignReport r = run_campaign(P, &log);
    CHECK(r.replicas_run == 1);
    CHECK_THAT(log.str(), Catch::Contains("replica " + id + ": resuming from replicas/" + id + ".latest.ckpt"));
    CHECK(slurp(dir / (id + ".bins.tsv")) == before);
    CHECK(!fs::exists(dir / (id + ".latest.ckpt")));
  }
  SECTION("a killed driven run is resumed from its rolling checkpoint") {
    Params K = small_campaign(root / "killed");
    Params D = K;  // the driven run exactly as the campaign sets it up
    D.output.dir = (root / "killed" / "driven").string();
    D.output.prefix = "run";
    D.run.stop_after_slips = K.campaign.n_slips;
    fs::create_directories(D.output.dir);
    struct Killed {};
    CHECK_THROWS_AS(run_driven(D, [](const char* phase, double t, double) {
                      if (std::string(phase) == "drive" && t >= 50.0) throw Killed{};
                    }),
                    Killed);
    REQUIRE(fs::exists(root / "killed" / "driven" / "run.latest.ckpt"));
    const CampaignReport k = run_campaign(K);
    CHECK(k.driven_ran);
    CHECK(k.replicas_run == 2);
    for (const char* f : {"driven/run.slips.tsv", "driven/run.series.tsv", "replicas/s0001-d10-q1.rattlers.tsv"}) {
      INFO(f);
      CHECK(slurp(root / "killed" / f) == slurp(root / "straight" / f));
    }
  }
}

TEST_CASE("a campaign refuses a results folder that holds another case", "[e2e]") {
  const fs::path root = test::scratch_dir("campaign-other");
  fs::remove_all(root);
  Params P = small_campaign(root);
  P.campaign.sets[0].deltas = {1.0};
  P.replica.tau_max = 20.0;
  run_campaign(P);
  P.contact.e = 0.5;
  CHECK_THROWS_WITH(run_campaign(P), Catch::Contains("holds a campaign of a different case"));
}

TEST_CASE("a replica set selects slips by size range and order", "[campaign]") {
  std::vector<Slip> slips;
  const double sizes[] = {0.05, 3.0, 0.02, 7.0, 1.0, 7.0, 0.5};
  for (int k = 0; k < 7; ++k) {
    Slip s;
    s.index = k;
    s.S = sizes[k];
    s.t_start = 100.0 * k;  // each slip lasts 10; the stick after slip k lasts 90, but 5 after slip 2
    s.t_s = k == 2 ? 295.0 : 100.0 * k + 10.0;
    slips.push_back(s);
  }
  ReplicaSet set;
  SECTION("explicit indices, those that occurred") {
    set.slips = {3, 9, 0};
    CHECK(select_slips(set, slips) == std::vector<int>{3, 0});
  }
  SECTION("S >= min in time order, at most max_slips") {
    set.min_slip_size = 1.0;
    set.max_slips = 2;
    CHECK(select_slips(set, slips) == std::vector<int>{1, 3});
  }
  SECTION("the largest first, equal sizes in time order") {
    set.min_slip_size = 1.0;
    set.order = "size";
    set.max_slips = 2;
    CHECK(select_slips(set, slips) == std::vector<int>{3, 5});
    set.max_slips = 0;
    CHECK(select_slips(set, slips) == std::vector<int>{3, 5, 1, 4});
  }
  SECTION("an upper bound is exclusive: the small slips") {
    set.max_slip_size = 0.1;
    CHECK(select_slips(set, slips) == std::vector<int>{0, 2});
    set.max_slip_size = 1.0;
    set.min_slip_size = 0.5;
    CHECK(select_slips(set, slips) == std::vector<int>{6});
  }
  SECTION("a quiet-time bound drops a foreshock and the last slip, whose stick is unknown") {
    set.min_quiet_after = 50.0;
    CHECK(select_slips(set, slips) == std::vector<int>{0, 1, 3, 4, 5});
    set.min_quiet_after = 5.0;  // inclusive
    CHECK(select_slips(set, slips) == std::vector<int>{0, 1, 2, 3, 4, 5});
    set.min_quiet_after = 0.0;
    CHECK(select_slips(set, slips) == std::vector<int>{0, 1, 2, 3, 4, 5, 6});
  }
  SECTION("the start-up left out: slips from first_slip on, in time or size order") {
    set.first_slip = 3;
    CHECK(select_slips(set, slips) == std::vector<int>{3, 4, 5, 6});
    set.order = "size";
    set.max_slips = 2;
    CHECK(select_slips(set, slips) == std::vector<int>{3, 5});
    set.first_slip = 7;
    CHECK(select_slips(set, slips).empty());
  }
}
