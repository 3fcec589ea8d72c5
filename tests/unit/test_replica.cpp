// Replicas on a small cell: the frozen spring shows no creep, a replica re-run
// from its start checkpoint reproduces its curve bit for bit, the bins hold
// every sample once, and bad starting points are refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "granref/protocol/state.hpp"
#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/tsv_reader.hpp"
#include "granref/protocol/drive.hpp"
#include "granref/protocol/replica.hpp"
#include "support/files.hpp"
#include "support/scenes.hpp"

using namespace granref;
namespace fs = std::filesystem;
using test::slurp;

namespace {
// Each test case has a folder of its own (ctest runs them in parallel).
fs::path folder(const std::string& name) { return test::scratch_dir("replica-" + name); }
// The small cell driven to its first slip (mu: contact.mu).
std::string first_slip_checkpoint(const std::string& name, double mu = 0.0) {
  Params P = test::small_cell(160);
  P.contact.mu = mu;
  P.output.dir = (folder(name) / "driven").string();
  fs::remove_all(folder(name));
  const DriveReport rep = run_driven(P);
  REQUIRE(rep.slips.size() == 1);
  return rep.slip_checkpoints.at(0);
}
Params replica_settings(const std::string& name) {
  Params R = test::small_cell(160);
  R.output.dir = folder(name).string();
  R.output.prefix = name;
  return R;
}
}  // namespace

TEST_CASE("a replica with the spring end frozen shows no creep", "[replica]") {
  const std::string start = first_slip_checkpoint("creep");
  Params R = replica_settings("creep");
  R.replica.delta = 10.0;
  R.replica.tau_max = 810.0;
  const ReplicaReport r = run_replica(start, R);
  REQUIRE(r.error.empty());
  const double T = r.tau_end - r.delta;
  // The plate performs damped oscillations and comes to rest (paper, sec. III):
  // its speed decays (it follows the grains' agitation, K ~ tau^-psi, so by
  // a few times here, not to zero) ...
  CHECK(r.plate_mean_speed_last_quarter < r.plate_mean_speed_first_quarter);
  // ... and no creep: creep at even v_creep = slip_threshold / 100 = 1e-4 d per
  // unit time would move the plate v_creep T / 2 = 0.04 d in the second half;
  // a driven plate would move V_d T / 2 = 4 d. The bound is that creep speed.
  const double v_creep = 1e-2 * R.run.slip_threshold;
  CHECK(r.slips_during.empty());
  CHECK(r.plate_dX_second_half < v_creep * 0.5 * T);
  CHECK(r.plate_mean_speed_last_quarter < v_creep);
  // The kinetic energy decays by orders of magnitude, but does not vanish.
  CHECK(r.K_end < 1e-3 * r.K_after_rescale);
  CHECK(r.K_end > 0.0);
}

TEST_CASE("a replica re-run from its start checkpoint reproduces its curve bitwise", "[replica]") {
  const double mu = GENERATE(0.0, 0.5);  // with friction: spins and histories in the start checkpoint
  INFO("mu = " << mu);
  const std::string start = first_slip_checkpoint("again", mu);
  Params R = replica_settings("again");
  R.replica.delta = 5.0;
  R.replica.tau_max = 60.0;
  R.replica.Q = 2.0;
  R.replica.snapshots = true;
  const ReplicaReport a = run_replica(start, R);
  REQUIRE(a.error.empty());
  // Snapshots at t_c (tau = 5), at tau = 10 and at the end (tau = 60), rattlers flagged.
  const std::string pvd = slurp(R.output.dir + "/again.pvd");
  CHECK(std::count(pvd.begin(), pvd.end(), '\n') == 5 + 3);  // 5 lines of XML around the frames
  CHECK(slurp(R.output.dir + "/again.000000.vtu").find("Name=\"rattler\"") != std::string::npos);
  CHECK(fs::exists(R.output.dir + "/again.dump"));
  Params R2 = R;
  R2.output.prefix = "again-from-start";
  R2.replica.Q = 1.0;  // ignored: the start checkpoint carries delta, Q and the rattlers
  const ReplicaReport b = run_replica(R.output.dir + "/again.start.ckpt", R2);
  CHECK(b.Q == 2.0);
  CHECK(b.at_start.n_rattlers == a.at_start.n_rattlers);
  auto body = [](const std::string& tsv) { return tsv.substr(tsv.find("\n# tau_lo")); };  // skip the comment naming the file
  CHECK(body(slurp(R.output.dir + "/again.bins.tsv")) == body(slurp(R.output.dir + "/again-from-start.bins.tsv")));
  CHECK(slurp(R.output.dir + "/again.rattlers.tsv") == slurp(R.output.dir + "/again-from-start.rattlers.tsv"));
  // Q rescaled the rattlers' kinetic energy only: K grows by at most Q^2.
  CHECK(a.K_after_rescale > a.K_before_rescale);
  CHECK(a.K_after_rescale <= 4.0 * a.K_before_rescale * (1 + 1e-12));
}

TEST_CASE("a killed replica resumed from its rolling checkpoint writes the uninterrupted outputs byte for byte",
          "[replica][checkpoint]") {
  const double mu = GENERATE(0.0, 0.5);
  INFO("mu = " << mu);
  const std::string start = first_slip_checkpoint("resume", mu);
  Params R = replica_settings("resume");
  R.replica.delta = 5.0;
  R.replica.tau_max = 60.0;
  R.replica.snapshots = true;
  R.replica.checkpoint_every = 15.0;
  R.rattler.window = 4.0;  // several classifications, one of them after the resume
  const ReplicaReport a = run_replica(start, R);
  REQUIRE(a.error.empty());
  CHECK(!fs::exists(R.output.dir + "/resume.latest.ckpt"));  // finished: nothing to resume
  CHECK_THROWS_WITH(run_replica(R.output.dir + "/resume.end.ckpt", R), Catch::Contains("nothing to resume"));

  Params K = R;
  K.output.prefix = "killed";
  struct Killed {};
  CHECK_THROWS_AS(run_replica(start, K, [](double tau, double) { if (tau >= 40.0) throw Killed{}; }), Killed);
  const std::string latest = K.output.dir + "/killed.latest.ckpt";
  REQUIRE(fs::exists(latest));
  CHECK(!fs::exists(K.output.dir + "/killed.bins.tsv"));  // nothing committed by the killed run
  CHECK(fs::exists(K.output.dir + "/killed.rattlers.tsv.partial"));
  const Checkpoint c = load_checkpoint(latest);
  CHECK(c.protocol["kind"] == "replica_running");
  CHECK(c.system.t - a.t_s == Approx(35.0));  // the last rolling checkpoint before the kill (t_c + 15 k)

  Params other = K;
  other.replica.tau_max = 1e4;  // ignored: a resumed replica keeps the settings it started with
  other.replica.Q = 3.0;
  const ReplicaReport b = run_replica(latest, other);
  REQUIRE(b.error.empty());
  CHECK(!fs::exists(latest));
  auto body = [](const std::string& tsv) { return tsv.substr(tsv.find("\n# tau_lo")); };
  CHECK(body(slurp(R.output.dir + "/resume.bins.tsv")) == body(slurp(K.output.dir + "/killed.bins.tsv")));
  CHECK(slurp(R.output.dir + "/resume.rattlers.tsv") == slurp(K.output.dir + "/killed.rattlers.tsv"));
  CHECK(slurp(R.output.dir + "/resume.dump") == slurp(K.output.dir + "/killed.dump"));
  CHECK(slurp(R.output.dir + "/resume.000002.vtu") == slurp(K.output.dir + "/killed.000002.vtu"));
  CHECK(b.tau_end == a.tau_end);
  CHECK(b.K_end == a.K_end);
  CHECK(b.Q == a.Q);
  CHECK(b.t_c == a.t_c);
  CHECK(b.n_classifications == a.n_classifications);
  CHECK(b.mean_rattler_fraction == a.mean_rattler_fraction);
  CHECK(b.plate_mean_speed_first_quarter == a.plate_mean_speed_first_quarter);
  CHECK(b.plate_mean_speed_last_quarter == a.plate_mean_speed_last_quarter);
  CHECK(b.plate_dX_second_half == a.plate_dX_second_half);
  CHECK(b.at_start.n_rattlers == a.at_start.n_rattlers);
  CHECK(b.wall_seconds > 0.0);
}

TEST_CASE("replica bins hold every sample once and share their edges across delta", "[replica]") {
  const double mu = GENERATE(0.0, 0.5);
  INFO("mu = " << mu);
  const std::string start = first_slip_checkpoint("bins", mu);
  Params R = replica_settings("bins");
  R.replica.delta = 3.0;
  R.replica.tau_max = 53.0;
  R.replica.bins_per_decade = 8;
  REQUIRE(run_replica(start, R).error.empty());
  const Table t = read_tsv(R.output.dir + "/bins.bins.tsv");  // columns by name
  // with friction: K_rot, K_rot_rattlers, K_rot_backbone, n_contacts, n_sliding, n_near_limit
  CHECK(t.columns.size() == (mu > 0 ? 25u : 19u));
  const auto &lo = t.col("tau_lo"), &hi = t.col("tau_hi"), &tau_mean = t.col("tau_mean");
  const auto &n = t.col("n"), &n_dk = t.col("n_dK"), &K = t.col("K"), &n_coll = t.col("n_coll");
  const auto &K_r = t.col("K_rattlers"), &K_b = t.col("K_backbone");
  long long n_total = 0, n_dK = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    CHECK(std::abs(std::log10(lo[r]) * 8 - std::round(std::log10(lo[r]) * 8)) < 1e-9);  // edges at 10^(k/8)
    CHECK(lo[r] <= tau_mean[r]);
    CHECK(tau_mean[r] < hi[r]);
    if (r > 0) CHECK(lo[r] == Approx(hi[r - 1]).epsilon(1e-15));  // contiguous
    n_total += (long long)n[r];
    n_dK += (long long)n_dk[r];
    CHECK(K[r] > 0);
    CHECK(K_r[r] + K_b[r] == Approx(K[r]).epsilon(1e-12));  // K = K_rattlers + K_backbone
    CHECK(n_coll[r] >= 0);                                  // collisions per interval dtau
    if (mu > 0) {
      const auto &K_rot = t.col("K_rot"), &K_rot_r = t.col("K_rot_rattlers");
      CHECK(K_rot[r] > 0);            // the grains spin: rotational K
      CHECK(K_rot_r[r] >= 0);
      CHECK(K_rot_r[r] <= K_rot[r]);  // the rattlers' share of it
      // the backbone's share is the rest (a sum over the other grains: to round-off)
      CHECK(K_rot_r[r] + t.col("K_rot_backbone")[r] == Approx(K_rot[r]).epsilon(1e-12));
      // sample means of counts: sliding contacts are near their limit, and contacts
      const double n_c = t.col("n_contacts")[r], n_s = t.col("n_sliding")[r], n_near = t.col("n_near_limit")[r];
      CHECK(n_c > 0);
      CHECK(n_s <= n_near);
      CHECK(n_near <= n_c);
    }
  }
  CHECK(n_total == std::llround((53.0 - 3.0) / R.replica.sample_every));
  CHECK(n_dK == std::llround((53.0 - 3.0) / R.replica.dtau));
}

TEST_CASE("replicas refuse a rolling checkpoint and a delta beyond tau_max", "[replica]") {
  // A rolling checkpoint: a driven run's state that is not at a slip end.
  const std::string start = first_slip_checkpoint("bad");
  Checkpoint c = load_checkpoint(start);
  c.protocol.erase("slip");
  const std::string rolling = (folder("bad") / "rolling.ckpt").string();
  write_checkpoint(rolling, c.system, c.params, c.protocol);
  Params R = replica_settings("bad");
  CHECK_THROWS_WITH(run_replica(rolling, R), Catch::Contains("not one at a slip end"));
  R.replica.delta = 2e4;
  CHECK_THROWS_WITH(run_replica(start, R), Catch::Contains("must be below replica.tau_max"));
  R.replica.delta = 1.0;
  R.replica.sample_every = 1e-4;
  CHECK_THROWS_WITH(run_replica(start, R), Catch::Contains("at least integrate.dt"));
}

TEST_CASE("a replica whose plate slips again reports the slip", "[replica]") {
  // The slip checkpoint with its spring end moved 5 d further: the frozen
  // spring then pulls with ~5 k_m d more than the pile held at t_s, far above
  // the yield force of the small cell (its slips start near F = 1).
  Checkpoint c = load_checkpoint(first_slip_checkpoint("slips-again"));
  c.system.X_end += 5.0;
  const std::string loaded = (folder("slips-again") / "loaded.ckpt").string();
  write_checkpoint(loaded, c.system, c.params, c.protocol);
  Params R = replica_settings("slips-again");
  R.replica.delta = 0.0;
  R.replica.tau_max = 200.0;
  const ReplicaReport r = run_replica(loaded, R);
  REQUIRE(!r.slips_during.empty());
  CHECK(r.slips_during.front().S > 1.0);
  CHECK(r.plate_max_displacement > 1.0);
}

TEST_CASE("a replica at its own step replica.dt runs every step from the slip end at it", "[replica]") {
  const std::string start = first_slip_checkpoint("own-dt");
  const double dt_driven = load_checkpoint(start).params.integrate.dt;
  Params R = replica_settings("own-dt");
  R.replica.delta = 2.0;
  R.replica.tau_max = 12.0;
  R.replica.dt = 0.5 * dt_driven;
  const ReplicaReport r = run_replica(start, R);
  REQUIRE(r.error.empty());
  // From t_c to tau_max, (tau_max - tau(t_c)) / dt steps of the replica's own
  // size: twice the driven step's count (rounded to a whole step).
  const fs::path stem = folder("own-dt") / "own-dt";
  const Checkpoint at_t_c = load_checkpoint(stem.string() + ".start.ckpt");
  const Checkpoint at_end = load_checkpoint(stem.string() + ".end.ckpt");
  const long long expected = std::llround((R.replica.tau_max - (r.t_c - r.t_s)) / R.replica.dt);
  CHECK(at_end.system.step - at_t_c.system.step == expected);
  CHECK(r.tau_end == Approx(R.replica.tau_max).margin(R.replica.dt));
  // Its start checkpoint carries the step (a re-run or a resume keeps it) ...
  CHECK(at_t_c.params.integrate.dt == R.replica.dt);
  // ... and its parameters record both.
  const auto j = nlohmann::json::parse(slurp(stem.string() + ".json"));
  CHECK(j.at("parameters").at("integrate").at("dt").get<double>() == R.replica.dt);
  CHECK(j.at("parameters").at("replica").at("dt").get<double>() == R.replica.dt);
  // A sampling interval below the replica's own step is refused by name.
  R.replica.dt = 2 * R.replica.sample_every;
  CHECK_THROWS_WITH(run_replica(start, R), Catch::Contains("at least replica.dt"));
}
