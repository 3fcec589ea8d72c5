#include "granref/protocol/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/output.hpp"
#include "granref/protocol/drive.hpp"
#include "granref/protocol/replica.hpp"

namespace granref {
namespace fs = std::filesystem;

std::string replica_id(int slip, double delta, double Q) { return fmt::format("s{:04d}-d{}-q{}", slip, delta, Q); }

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

struct Job {
  std::string id;
  int slip;
  double delta, Q, tau_max;
};

}  // namespace

std::vector<int> select_slips(const ReplicaSet& set, const std::vector<Slip>& slips) {
  std::vector<int> chosen;
  if (!set.slips.empty()) {
    for (int k : set.slips)
      if (k < int(slips.size())) chosen.push_back(k);
    return chosen;
  }
  std::vector<Slip> eligible;
  for (const auto& sl : slips)
    if (sl.S >= set.min_slip_size && (set.max_slip_size == 0 || sl.S < set.max_slip_size)) eligible.push_back(sl);
  if (set.order == "size")
    std::stable_sort(eligible.begin(), eligible.end(), [](const Slip& a, const Slip& b) { return a.S > b.S; });
  for (const auto& sl : eligible)
    if (set.max_slips == 0 || int(chosen.size()) < set.max_slips) chosen.push_back(sl.index);
  return chosen;
}

CampaignReport run_campaign(const Params& P0, std::ostream* log) {
  const auto wall0 = std::chrono::steady_clock::now();
  CampaignReport rep;
  const fs::path root(P0.output.dir);
  fs::create_directories(root / "driven");
  fs::create_directories(root / "replicas");
  rep.manifest = (root / "manifest.json").string();
  std::mutex manifest_lock;  // guards the manifest and the log, which the workers share
  auto say = [&](const std::string& line) {
    if (!log) return;
    std::lock_guard<std::mutex> lock(manifest_lock);
    *log << line << std::endl;
  };

  // The manifest: refuse a folder that holds another case's campaign. What
  // identifies a campaign is every parameter but where it runs, how many
  // workers and threads it uses, the cell list's skin and how often replicas
  // checkpoint (none changes a result: the skin changes which candidates the list holds, never the
  // forces, tests/unit/test_threads.cpp).
  const nlohmann::json params = params_to_json(P0);
  auto identity = [](nlohmann::json p) {
    p["campaign"].erase("workers");
    p["integrate"].erase("threads");
    p["integrate"].erase("skin");
    p["replica"].erase("checkpoint_every");
    p["output"].erase("dir");
    return p;
  };
  nlohmann::json manifest;
  if (fs::exists(rep.manifest)) {
    manifest = read_json(rep.manifest);
    // The folder's case.toml, read back through the case parser, fills keys a
    // newer granref added with their defaults, so that an older campaign of the
    // same case is still recognised (the manifest's JSON alone would not be).
    const fs::path stored_case = root / "case.toml";
    const nlohmann::json stored =
        fs::exists(stored_case) ? params_to_json(load_case(stored_case.string(), true)) : manifest.at("parameters");
    if (identity(stored) != identity(params))
      throw CaseError(rep.manifest + ": this folder holds a campaign of a different case; "
                      "use another output folder or the same case file");
  } else {
    manifest = {{"granref_version", GRANREF_VERSION}, {"parameters", params},
                {"driven", {{"status", "pending"}}}, {"replicas", nlohmann::json::object()}};
  }
  auto save = [&] {  // callers hold manifest_lock (or run single-threaded)
    write_json_atomic(rep.manifest, manifest);
  };
  write_file_atomic((root / "case.toml").string(), params_to_toml(P0));
  save();

  // 1. The driven run.
  Params driven = P0;
  driven.output.dir = (root / "driven").string();
  driven.output.prefix = "run";
  driven.run.stop_after_slips = P0.campaign.n_slips;
  const std::string driven_json = driven.output.dir + "/run.json";
  if (manifest["driven"]["status"] != "done" || !fs::exists(driven_json)) {
    rep.driven_ran = true;
    manifest["driven"]["status"] = "running";
    save();
    const std::string latest = driven.output.dir + "/run.latest.ckpt";
    DriveReport dr;
    if (fs::exists(latest) && fs::exists(driven.output.dir + "/run.series.tsv.partial")) {
      say("driven run: resuming from " + latest);
      dr = resume_driven(latest, {}, driven.output.dir);
    } else {
      say("driven run: preparing and driving to " + std::to_string(P0.campaign.n_slips) + " slips");
      dr = run_driven(driven);
    }
    const bool interrupted = dr.stop_reason == "signal";
    manifest["driven"] = {{"status", !dr.error.empty() ? "failed" : interrupted ? "interrupted" : "done"}, {"error", dr.error},
                          {"dir", "driven"}, {"t_end", dr.t_end}, {"wall_seconds", dr.wall_seconds},
                          {"slips_found", dr.slips.size()}, {"slips_requested", P0.campaign.n_slips}};
    save();
    if (!dr.error.empty()) throw std::runtime_error("driven run failed: " + dr.error);
    if (interrupted) throw std::runtime_error("interrupted during the driven run: run the same command again to resume");
    say(fmt::format("driven run: {} slips by t = {:.1f} ({:.1f} s)", dr.slips.size(), dr.t_end, dr.wall_seconds));
  } else {
    say("driven run: already done");
  }
  const nlohmann::json dj = read_json(driven_json);
  const auto slips = dj.at("slips").get<std::vector<Slip>>();
  rep.slips_found = int(slips.size());

  // 2. The replicas every set asks for.
  std::vector<Job> jobs;
  for (const auto& set : P0.campaign.sets) {
    for (int k : set.slips)
      if (k >= int(slips.size()))
        say(fmt::format("slip {} did not occur (only {} found): its replicas are skipped", k, slips.size()));
    const std::vector<int> chosen = select_slips(set, slips);
    const double tau_max = set.tau_max > 0 ? set.tau_max : P0.replica.tau_max;
    for (int k : chosen)
      for (double delta : set.deltas)
        for (double Q : set.qs) {
          const std::string id = replica_id(k, delta, Q);
          const auto it = std::find_if(jobs.begin(), jobs.end(), [&](const Job& j) { return j.id == id; });
          if (it == jobs.end()) jobs.push_back({id, k, delta, Q, tau_max});
          else it->tau_max = std::max(it->tau_max, tau_max);  // asked for by two sets: the longer
        }
  }
  rep.replicas_total = int(jobs.size());
  std::vector<Job> todo;
  for (const auto& j : jobs) {
    auto& m = manifest["replicas"][j.id];
    const bool done = m.is_object() && m.value("status", "") == "done" &&
                      fs::exists(root / "replicas" / (j.id + ".json"));
    if (done) { ++rep.replicas_skipped; continue; }
    m = {{"status", "pending"}, {"slip", j.slip}, {"delta", j.delta}, {"Q", j.Q}, {"tau_max", j.tau_max}};
    todo.push_back(j);
  }
  save();
  if (rep.replicas_skipped) say(fmt::format("{} replicas already done", rep.replicas_skipped));

  const int hw = int(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = std::max(1, std::min(int(todo.size()), P0.campaign.workers > 0 ? P0.campaign.workers : hw));
  std::atomic<std::size_t> next{0};
  std::atomic<int> n_run{0}, n_failed{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      const Job& j = todo[k];
      {
        std::lock_guard<std::mutex> lock(manifest_lock);
        manifest["replicas"][j.id]["status"] = "running";
        save();
      }
      Params R = P0;
      R.output.dir = (root / "replicas").string();
      R.output.prefix = j.id;
      R.replica.delta = j.delta;
      R.replica.Q = j.Q;
      R.replica.tau_max = j.tau_max;
      nlohmann::json entry = {{"slip", j.slip}, {"delta", j.delta}, {"Q", j.Q}, {"tau_max", j.tau_max}};
      try {
        // A replica killed mid-way goes on from its rolling checkpoint (its
        // outputs are still .partial files; a finished one removed it).
        const fs::path latest = root / "replicas" / (j.id + ".latest.ckpt");
        const bool resume = fs::exists(latest) && fs::exists(root / "replicas" / (j.id + ".rattlers.tsv.partial"));
        if (resume) say("replica " + j.id + ": resuming from " + fs::relative(latest, root).string());
        const ReplicaReport r = run_replica(resume ? latest.string() : slip_checkpoint_path(driven, j.slip), R);
        std::vector<std::string> files;
        for (const auto& f : r.files) files.push_back(fs::relative(f, root).string());
        entry.update({{"status", r.error.empty() ? "done" : "failed"}, {"error", r.error}, {"t_s", r.t_s},
                      {"t_c", r.t_c}, {"tau_end", r.tau_end}, {"rattler_fraction_start", r.at_start.fraction},
                      {"rattler_fraction_mean", r.mean_rattler_fraction},
                      {"rattler_fraction_end", r.end_rattler_fraction}, {"slips_during", r.slips_during.size()}, {"rattler_K_share_end", r.end_K_share},
                      {"cages_closed", r.cages_closed}, {"cages_open", r.cages_open},
                      {"cage_free_volume_median", r.cage_free_volume_median},
                      {"wall_seconds", r.wall_seconds}, {"wall_seconds_per_decade", r.wall_seconds_per_decade},
                      {"files", files}});
        say(fmt::format("replica {} {} in {:.1f} s (rattlers at tau_end: {:.1f}% of grains, {:.0f}% of K){}", j.id,
                        r.error.empty() ? "done" : "FAILED: " + r.error, r.wall_seconds,
                        100 * r.end_rattler_fraction, 100 * r.end_K_share,
                        r.slips_during.empty() ? "" : fmt::format("; the plate slipped {} time(s) during it",
                                                                  r.slips_during.size())));
        (r.error.empty() ? n_run : n_failed)++;
      } catch (const std::exception& e) {
        entry.update({{"status", "failed"}, {"error", e.what()}});
        say("replica " + j.id + " FAILED: " + e.what());
        ++n_failed;
      }
      std::lock_guard<std::mutex> lock(manifest_lock);
      manifest["replicas"][j.id] = entry;
      save();
    }
  };
  say(fmt::format("{} replicas to run on {} worker(s)", todo.size(), workers));
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  rep.replicas_run = n_run;
  rep.replicas_failed = n_failed;
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  manifest["last_invocation"] = {{"replicas_run", rep.replicas_run}, {"replicas_skipped", rep.replicas_skipped},
                                 {"replicas_failed", rep.replicas_failed}, {"workers", workers},
                                 {"wall_seconds", rep.wall_seconds}};
  save();
  return rep;
}

}  // namespace granref
