#include "granref/protocol/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granref/io/case_file.hpp"
#include "granref/io/checkpoint.hpp"
#include "granref/io/output.hpp"
#include "granref/protocol/drive.hpp"
#include "granref/protocol/replica.hpp"
#include "granref/protocol/stop.hpp"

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

// An advisory lock (flock) on a file: held while this object lives, released
// by the kernel when the process ends, however it ends (a SIGKILL leaves no
// stale lock). Two processes on one folder never hold the same one.
class FileLock {
 public:
  explicit FileLock(const fs::path& path) {
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot open the lock file: " + std::strerror(errno));
    held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
    if (!held_ && errno != EWOULDBLOCK) {
      const std::string why = std::strerror(errno);
      ::close(fd_);
      throw std::runtime_error(path.string() + ": cannot lock: " + why);
    }
  }
  ~FileLock() { ::close(fd_); }  // closing the descriptor releases the lock
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_ = -1;
  bool held_ = false;
};

// What identifies a campaign: every parameter but where it runs, how many
// workers and threads it uses, the cell list's skin and how often replicas
// checkpoint (none changes a result: the skin changes which candidates the
// list holds, never the forces, tests/unit/test_threads.cpp).
nlohmann::json identity(nlohmann::json p) {
  p["campaign"].erase("workers");
  p["integrate"].erase("threads");
  p["integrate"].erase("skin");
  p["replica"].erase("checkpoint_every");
  p["output"].erase("dir");
  return p;
}

// Refuses a folder whose stored case (case.toml, read back through the case
// parser so that keys a newer granref added take their defaults) is another
// case than P's.
void check_same_case(const fs::path& root, const Params& P, const nlohmann::json* manifest) {
  const fs::path stored_case = root / "case.toml";
  if (!fs::exists(stored_case) && !manifest) return;
  const nlohmann::json stored =
      fs::exists(stored_case) ? params_to_json(load_case(stored_case.string(), true)) : manifest->at("parameters");
  if (identity(stored) != identity(params_to_json(P)))
    throw CaseError((root / "manifest.json").string() + ": this folder holds a campaign of a different case; "
                    "use another output folder or the same case file");
}

Params driven_params(const Params& P0, const fs::path& root) {
  Params driven = P0;
  driven.output.dir = (root / "driven").string();
  driven.output.prefix = "run";
  driven.run.stop_after_slips = P0.campaign.n_slips;
  return driven;
}

// (Beside replicas/, not in it: whatever reads replicas/*.json reads replica summaries only.)
fs::path entry_path(const fs::path& root, const std::string& id) { return root / "entries" / (id + ".json"); }
fs::path lock_path(const fs::path& root, const std::string& id) { return root / "locks" / (id + ".lock"); }

// A job's parameters, as its plan task, its entry and its manifest record all begin.
nlohmann::json job_fields(const Job& j) {
  return {{"slip", j.slip}, {"delta", j.delta}, {"Q", j.Q}, {"tau_max", j.tau_max}};
}

// Why a replica's recorded result cannot be trusted, or "" when it can: its
// entry (entries/<id>.json, written after the replica's outputs) says
// done, and every file it lists is there with the size it recorded.
std::string broken(const fs::path& root, const std::string& id) {
  nlohmann::json e;
  try {
    e = read_json(entry_path(root, id).string());
  } catch (const std::exception&) {
    return "its entry " + fs::relative(entry_path(root, id), root).string() + " does not parse";
  }
  if (e.value("status", "") != "done") return "it had not finished (" + e.value("status", std::string("no status")) + ")";
  const auto files = e.value("files", std::vector<std::string>{});
  const auto sizes = e.value("sizes", std::vector<std::uintmax_t>{});
  if (files.empty() || files.size() != sizes.size()) return "its entry lists no files with their sizes";
  for (std::size_t k = 0; k < files.size(); ++k) {
    const fs::path f = root / files[k];
    if (!fs::exists(f)) return files[k] + " is missing";
    if (fs::file_size(f) != sizes[k])
      return fmt::format("{} has {} bytes where the replica wrote {}", files[k], fs::file_size(f), sizes[k]);
  }
  return "";
}

// One replica of the campaign, run (or resumed from its rolling checkpoint)
// by whichever process holds its lock; its entry, the manifest's record of
// it, is written beside its outputs, after them.
nlohmann::json run_job(const Params& P0, const fs::path& root, const Job& j,
                       const std::function<void(const std::string&)>& say) {
  Params R = P0;
  R.output.dir = (root / "replicas").string();
  R.output.prefix = j.id;
  R.replica.delta = j.delta;
  R.replica.Q = j.Q;
  R.replica.tau_max = j.tau_max;
  nlohmann::json entry = job_fields(j);
  fs::remove(entry_path(root, j.id));  // a redo: the old entry no longer describes the files
  try {
    // A replica killed mid-way goes on from its rolling checkpoint (its
    // outputs are still .partial files; a finished one removed it).
    const fs::path latest = root / "replicas" / (j.id + ".latest.ckpt");
    const bool resume = fs::exists(latest) && fs::exists(root / "replicas" / (j.id + ".rattlers.tsv.partial"));
    if (resume) say("replica " + j.id + ": resuming from " + fs::relative(latest, root).string());
    const ReplicaReport r = run_replica(resume ? latest.string() : slip_checkpoint_path(driven_params(P0, root), j.slip), R);
    if (r.interrupted) {  // no entry: the next invocation resumes it from its rolling checkpoint
      say(fmt::format("replica {} interrupted at tau = {:.4g}; it resumes from {} when the campaign runs again", j.id,
                      r.tau_end, fs::relative(latest, root).string()));
      entry["status"] = "interrupted";
      return entry;
    }
    std::vector<std::string> files;
    std::vector<std::uintmax_t> sizes;
    for (const auto& f : r.files) {
      files.push_back(fs::relative(f, root).string());
      sizes.push_back(fs::file_size(f));
    }
    entry.update({{"status", r.error.empty() ? "done" : "failed"}, {"error", r.error}, {"t_s", r.t_s},
                  {"t_c", r.t_c}, {"tau_end", r.tau_end}, {"rattler_fraction_start", r.at_start.fraction},
                  {"rattler_fraction_mean", r.mean_rattler_fraction},
                  {"rattler_fraction_end", r.end_rattler_fraction}, {"slips_during", r.slips_during.size()}, {"rattler_K_share_end", r.end_K_share},
                  {"cages_closed", r.cages_closed}, {"cages_open", r.cages_open},
                  {"cage_free_volume_median", r.cage_free_volume_median},
                  {"wall_seconds", r.wall_seconds}, {"wall_seconds_per_decade", r.wall_seconds_per_decade},
                  {"files", files}, {"sizes", sizes}});
    say(fmt::format("replica {} {} in {:.1f} s (rattlers at tau_end: {:.1f}% of grains, {:.0f}% of K){}", j.id,
                    r.error.empty() ? "done" : "FAILED: " + r.error, r.wall_seconds,
                    100 * r.end_rattler_fraction, 100 * r.end_K_share,
                    r.slips_during.empty() ? "" : fmt::format("; the plate slipped {} time(s) during it",
                                                              r.slips_during.size())));
  } catch (const std::exception& e) {
    entry.update({{"status", "failed"}, {"error", e.what()}});
    say("replica " + j.id + " FAILED: " + e.what());
  }
  write_json_atomic(entry_path(root, j.id).string(), entry);
  return entry;
}

// Job j in this process, if it can take the replica's lock and the replica
// is not done already (a task or another worker may have finished it since it
// was chosen): ran (its new entry), elsewhere (the lock is another
// process's), or done (the entry that verified).
enum class Taken { ran, elsewhere, done };
std::pair<Taken, nlohmann::json> take_job(const Params& P0, const fs::path& root, const Job& j,
                                          const std::function<void(const std::string&)>& say) {
  auto done = [&] { return fs::exists(entry_path(root, j.id)) && broken(root, j.id).empty(); };
  // Done is checked before the lock too: a process that holds a finished
  // replica's lock only to look at it must not read as running it.
  if (done()) return {Taken::done, read_json(entry_path(root, j.id).string())};
  FileLock lock(lock_path(root, j.id));
  if (!lock.held()) return {Taken::elsewhere, nullptr};
  if (done()) return {Taken::done, read_json(entry_path(root, j.id).string())};  // finished meanwhile
  return {Taken::ran, run_job(P0, root, j, say)};
}

// What became of the jobs a process took, counted by its workers together.
struct Tally {
  std::atomic<int> run{0}, failed{0}, elsewhere{0}, done{0}, interrupted{0};
  void add(Taken taken, const nlohmann::json& entry) {
    if (taken == Taken::elsewhere) ++elsewhere;
    else if (taken == Taken::done) ++done;
    else if (entry.value("status", "") == "done") ++run;
    else if (entry.value("status", "") == "interrupted") ++interrupted;
    else ++failed;
  }
  // Into rep; the jobs found done go to replicas_skipped on top of those skipped before.
  void report(CampaignReport& rep) const {
    rep.replicas_run = run;
    rep.replicas_failed = failed;
    rep.replicas_elsewhere = elsewhere;
    rep.replicas_skipped += done;
    rep.replicas_interrupted = interrupted;
  }
};

[[noreturn]] void throw_interrupted(int replicas) {
  throw Interrupted(fmt::format("interrupted by a signal: {} replica(s) stopped at their rolling checkpoints; run "
                                "the same command again to resume", replicas));
}

// campaign.workers threads (0: every core), no more than there are jobs.
int worker_count(const Params& P0, std::size_t jobs) {
  const int hw = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(int(jobs), P0.campaign.workers > 0 ? P0.campaign.workers : hw));
}

// worker() on this thread and workers - 1 others, until every one returns.
void on_workers(int workers, const std::function<void()>& worker) {
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

nlohmann::json job_to_json(const Job& j) {
  nlohmann::json t = job_fields(j);
  t["id"] = j.id;
  return t;
}
Job job_from_json(const nlohmann::json& t) {
  return {t.at("id").get<std::string>(), t.at("slip").get<int>(), t.at("delta").get<double>(), t.at("Q").get<double>(),
          t.at("tau_max").get<double>()};
}

// Tasks of the folder's plan, and nothing else: `--task K` (task K), or a
// share of them (mode.share_size > 0: the tasks share_rank, share_rank +
// share_size, ... first, then every other task that no process has taken, so
// that the work of a slow process goes to the others). Never writes the
// manifest (the folder's one writer is `granref campaign` without --task);
// a task's record is its replica's entry, which the next plain invocation
// verifies and gathers.
CampaignReport run_tasks(const Params& P0, std::ostream* log, const CampaignMode& mode) {
  const auto wall0 = std::chrono::steady_clock::now();
  CampaignReport rep;
  const fs::path root(P0.output.dir);
  rep.manifest = (root / "manifest.json").string();
  const fs::path plan_path = root / "plan.json";
  const std::string what = mode.task >= 0 ? "--task " + std::to_string(mode.task) : "a share of the tasks";
  if (!fs::exists(plan_path))
    throw UsageError(what + ": " + plan_path.string() + " does not exist; write it first with `granref campaign CASE -o " +
                     root.string() + " --plan`");
  check_same_case(root, P0, nullptr);
  const nlohmann::json plan = read_json(plan_path.string());
  const auto& tasks = plan.at("tasks");
  const int n = int(tasks.size());
  std::vector<int> order;
  if (mode.task >= 0) {
    if (mode.task >= n)
      throw UsageError(fmt::format("--task {}: the plan {} has {} tasks, 0 to {}", mode.task, plan_path.string(), n, n - 1));
    order.push_back(mode.task);
  } else {
    if (mode.share_rank < 0 || mode.share_rank >= mode.share_size)
      throw UsageError(fmt::format("share {} of {}: accepted 0 to {}", mode.share_rank, mode.share_size, mode.share_size - 1));
    for (int k = mode.share_rank; k < n; k += mode.share_size) order.push_back(k);
    for (int k = 0; k < n; ++k)
      if (k % mode.share_size != mode.share_rank) order.push_back(k);
  }
  rep.slips_found = plan.value("slips_found", 0);
  rep.replicas_total = int(order.size());
  std::mutex log_lock;
  auto say = [&](const std::string& line) {
    if (!log) return;
    std::lock_guard<std::mutex> lock(log_lock);
    *log << mode.log_prefix << line << std::endl;
  };
  const int workers = mode.task >= 0 ? 1 : worker_count(P0, std::size_t(n));
  std::atomic<std::size_t> next{0};
  Tally tally;
  auto worker = [&] {
    for (std::size_t i = next++; i < order.size() && !stop_requested(); i = next++) {
      const int k = order[i];
      const Job j = job_from_json(tasks[std::size_t(k)]);
      const auto [taken, entry] = take_job(P0, root, j, say);
      tally.add(taken, entry);
      // Another process's: in a share, the tasks after this process's own
      // are the others' to begin with, and their running needs no word.
      if (taken == Taken::elsewhere && (mode.task >= 0 || k % mode.share_size == mode.share_rank))
        say(fmt::format("task {} (replica {}): running in another process; left to it", k, j.id));
      if (taken == Taken::done && mode.task >= 0) say(fmt::format("task {} (replica {}): already done", k, j.id));
    }
  };
  on_workers(workers, worker);
  tally.report(rep);
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (stop_requested()) throw_interrupted(rep.replicas_interrupted);
  return rep;
}

}  // namespace

std::vector<int> select_slips(const ReplicaSet& set, const std::vector<Slip>& slips) {
  std::vector<int> chosen;
  if (!set.slips.empty()) {
    for (int k : set.slips)
      if (k < int(slips.size())) chosen.push_back(k);
    return chosen;
  }
  // The stick after slip k: until slip k + 1 starts. The last slip's is
  // unknown (the driven run stopped at its end), so a quiet-time bound excludes it.
  auto quiet_enough = [&](std::size_t k) {
    if (set.min_quiet_after <= 0) return true;
    return k + 1 < slips.size() && slips[k + 1].t_start - slips[k].t_s >= set.min_quiet_after;
  };
  std::vector<Slip> eligible;
  for (std::size_t k = std::size_t(set.first_slip); k < slips.size(); ++k) {
    const Slip& sl = slips[k];
    if (sl.S >= set.min_slip_size && (set.max_slip_size == 0 || sl.S < set.max_slip_size) && quiet_enough(k))
      eligible.push_back(sl);
  }
  if (set.order == "size")
    std::stable_sort(eligible.begin(), eligible.end(), [](const Slip& a, const Slip& b) { return a.S > b.S; });
  for (const auto& sl : eligible)
    if (set.max_slips == 0 || int(chosen.size()) < set.max_slips) chosen.push_back(sl.index);
  return chosen;
}

namespace {

// The folder's one writer (the process holding manifest.lock): the manifest
// and the log, which the campaign's workers share under `lock`.
struct Gatherer {
  fs::path root;
  std::string path;  // manifest.json
  nlohmann::json manifest;
  std::ostream* log = nullptr;
  std::mutex lock;
  void say(const std::string& line) {  // takes the lock
    if (!log) return;
    std::lock_guard<std::mutex> guard(lock);
    *log << line << std::endl;
  }
  void save() { write_json_atomic(path, manifest); }  // callers hold the lock, or run single-threaded
};

// The manifest there, or a new one; refuses a folder that holds another
// case's campaign. Writes the full case beside it.
void open_manifest(const Params& P0, Gatherer& g) {
  if (fs::exists(g.path)) {
    g.manifest = read_json(g.path);
    check_same_case(g.root, P0, &g.manifest);
  } else {
    g.manifest = {{"granref_version", GRANREF_VERSION}, {"parameters", params_to_json(P0)},
                  {"driven", {{"status", "pending"}}}, {"replicas", nlohmann::json::object()}};
  }
  write_file_atomic((g.root / "case.toml").string(), params_to_toml(P0));
  g.save();
}

// 1. The driven run: done already, resumed from its rolling checkpoint, or
// run from the start. Its slip catalogue.
std::vector<Slip> driven_phase(const Params& P0, Gatherer& g, CampaignReport& rep) {
  const Params driven = driven_params(P0, g.root);
  const std::string driven_json = driven.output.dir + "/run.json";
  if (g.manifest["driven"]["status"] != "done" || !fs::exists(driven_json)) {
    rep.driven_ran = true;
    g.manifest["driven"]["status"] = "running";
    g.save();
    const std::string latest = driven.output.dir + "/run.latest.ckpt";
    DriveReport dr;
    if (fs::exists(latest) && fs::exists(driven.output.dir + "/run.series.tsv.partial")) {
      g.say("driven run: resuming from " + latest);
      dr = resume_driven(latest, {}, driven.output.dir);
    } else {
      g.say("driven run: preparing and driving to " + std::to_string(P0.campaign.n_slips) + " slips");
      dr = run_driven(driven);
    }
    const bool interrupted = dr.stop_reason == "signal";
    g.manifest["driven"] = {{"status", !dr.error.empty() ? "failed" : interrupted ? "interrupted" : "done"},
                            {"error", dr.error}, {"dir", "driven"}, {"t_end", dr.t_end},
                            {"wall_seconds", dr.wall_seconds}, {"slips_found", dr.slips.size()},
                            {"slips_requested", P0.campaign.n_slips}};
    g.save();
    if (!dr.error.empty()) throw std::runtime_error("driven run failed: " + dr.error);
    if (interrupted) throw Interrupted("interrupted during the driven run: run the same command again to resume");
    g.say(fmt::format("driven run: {} slips by t = {:.1f} ({:.1f} s)", dr.slips.size(), dr.t_end, dr.wall_seconds));
  } else {
    g.say("driven run: already done");
  }
  return read_json(driven_json).at("slips").get<std::vector<Slip>>();
}

// 2. The replicas every set asks for, in the sets' order; one asked for by
// two sets runs once, to the longer tau_max.
std::vector<Job> jobs_asked(const Params& P0, const std::vector<Slip>& slips, Gatherer& g) {
  std::vector<Job> jobs;
  for (const auto& set : P0.campaign.sets) {
    for (int k : set.slips)
      if (k >= int(slips.size()))
        g.say(fmt::format("slip {} did not occur (only {} found): its replicas are skipped", k, slips.size()));
    const double tau_max = set.tau_max > 0 ? set.tau_max : P0.replica.tau_max;
    for (int k : select_slips(set, slips))
      for (double delta : set.deltas)
        for (double Q : set.qs) {
          const std::string id = replica_id(k, delta, Q);
          const auto it = std::find_if(jobs.begin(), jobs.end(), [&](const Job& j) { return j.id == id; });
          if (it == jobs.end()) jobs.push_back({id, k, delta, Q, tau_max});
          else it->tau_max = std::max(it->tau_max, tau_max);
        }
  }
  return jobs;
}

// The jobs not done. A replica with an entry is done when the entry and its
// files verify; else it runs again, and the log says why. (A campaign
// written before entries existed: its manifest's word and the replica's
// summary.)
std::vector<Job> jobs_to_run(const std::vector<Job>& jobs, Gatherer& g, CampaignReport& rep) {
  std::vector<Job> todo;
  for (const auto& j : jobs) {
    auto& m = g.manifest["replicas"][j.id];
    if (fs::exists(entry_path(g.root, j.id))) {
      const std::string why = broken(g.root, j.id);
      if (why.empty()) {
        m = read_json(entry_path(g.root, j.id).string());
        ++rep.replicas_skipped;
        continue;
      }
      g.say("replica " + j.id + ": " + why + "; running it again");
      rep.redone.push_back(j.id);
    } else if (m.is_object() && m.value("status", "") == "done" && fs::exists(g.root / "replicas" / (j.id + ".json"))) {
      ++rep.replicas_skipped;
      continue;
    }
    m = job_fields(j);
    m["status"] = "pending";
    todo.push_back(j);
  }
  g.save();
  if (rep.replicas_skipped) g.say(fmt::format("{} replicas already done", rep.replicas_skipped));
  return todo;
}

// --plan: every job in a fixed order (task K is the same replica at every
// invocation), in plan.json, and each as one self-contained command in
// tasks.txt.
void write_plan(const std::vector<Job>& jobs, std::size_t slips_found, const std::string& program, Gatherer& g,
                CampaignReport& rep) {
  nlohmann::json tasks = nlohmann::json::array();
  std::string lines;
  const fs::path abs_root = fs::absolute(g.root);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    tasks.push_back(job_to_json(jobs[k]));
    lines += fmt::format("{} campaign {} -o {} --task {}\n", program, (abs_root / "case.toml").string(), abs_root.string(), k);
  }
  write_json_atomic((g.root / "plan.json").string(),
                    {{"granref_version", GRANREF_VERSION}, {"slips_found", slips_found}, {"tasks", tasks}});
  write_file_atomic((g.root / "tasks.txt").string(), lines);
  rep.plan = (g.root / "plan.json").string();
}

// 3. The jobs on campaign.workers threads, the manifest updated as each
// starts and ends. Returns the number of workers.
int run_jobs(const Params& P0, const std::vector<Job>& todo, Gatherer& g, CampaignReport& rep) {
  const int workers = worker_count(P0, todo.size());
  std::atomic<std::size_t> next{0};
  Tally tally;
  auto say = [&](const std::string& line) { g.say(line); };
  auto worker = [&] {
    for (std::size_t k = next++; k < todo.size() && !stop_requested(); k = next++) {
      const Job& j = todo[k];
      {
        std::lock_guard<std::mutex> guard(g.lock);
        g.manifest["replicas"][j.id]["status"] = "running";
        g.save();
      }
      const auto [taken, entry] = take_job(P0, g.root, j, say);
      // (say takes the lock itself: before the guard)
      if (taken == Taken::elsewhere) g.say("replica " + j.id + ": running in another process; left to it");
      if (taken == Taken::done) g.say("replica " + j.id + ": done by another process meanwhile");
      tally.add(taken, entry);
      std::lock_guard<std::mutex> guard(g.lock);
      if (taken == Taken::elsewhere)  // a --task process has it: its entry is gathered by the next invocation
        g.manifest["replicas"][j.id]["status"] = "running elsewhere";
      else
        g.manifest["replicas"][j.id] = entry;
      g.save();
    }
  };
  g.say(fmt::format("{} replicas to run on {} worker(s)", todo.size(), workers));
  on_workers(workers, worker);
  tally.report(rep);
  return workers;
}

}  // namespace

CampaignReport run_campaign(const Params& P0, std::ostream* log, const CampaignMode& mode) {
  if (mode.task >= 0 && mode.plan) throw UsageError("--plan and --task: one or the other");
  if (mode.share_size > 0 && (mode.plan || mode.task >= 0)) throw UsageError("a share of the tasks: not with --plan or --task");
  const fs::path root(P0.output.dir);
  for (const char* sub : {"driven", "replicas", "entries", "locks"}) fs::create_directories(root / sub);
  if (mode.task >= 0 || mode.share_size > 0) return run_tasks(P0, log, mode);
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  CampaignReport rep;
  Gatherer g;
  g.root = root;
  g.path = rep.manifest = (root / "manifest.json").string();
  g.log = log;
  // The manifest has one writer: the process that holds manifest.lock.
  FileLock folder_lock(root / "manifest.lock");
  if (!folder_lock.held())
    throw std::runtime_error(root.string() + ": another granref campaign is running on this folder (it holds " +
                             (root / "manifest.lock").string() + "); wait for it to end");
  open_manifest(P0, g);
  const std::vector<Slip> slips = driven_phase(P0, g, rep);
  rep.slips_found = int(slips.size());
  const std::vector<Job> jobs = jobs_asked(P0, slips, g);
  rep.replicas_total = int(jobs.size());
  const std::vector<Job> todo = jobs_to_run(jobs, g, rep);
  if (mode.plan) {
    write_plan(jobs, slips.size(), mode.program, g, rep);
    rep.replicas_pending = int(todo.size());
    rep.wall_seconds = wall();
    g.say(fmt::format("plan: {} tasks ({} not done) in {}; one command per task in {}", jobs.size(), todo.size(), rep.plan,
                      (root / "tasks.txt").string()));
    return rep;
  }
  const int workers = run_jobs(P0, todo, g, rep);
  rep.wall_seconds = wall();
  g.manifest["last_invocation"] = {{"replicas_run", rep.replicas_run}, {"replicas_skipped", rep.replicas_skipped},
                                   {"replicas_failed", rep.replicas_failed}, {"replicas_elsewhere", rep.replicas_elsewhere},
                                   {"replicas_redone", rep.redone}, {"workers", workers}, {"wall_seconds", rep.wall_seconds},
                                   {"replicas_interrupted", rep.replicas_interrupted}};
  g.save();
  if (stop_requested()) throw_interrupted(rep.replicas_interrupted);
  return rep;
}

}  // namespace granref
