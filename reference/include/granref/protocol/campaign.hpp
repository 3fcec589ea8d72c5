#pragma once
// The campaign (docs/protocol.md end to end): from one case file, the
// driven run to campaign.n_slips slips, then every replica the
// [[campaign.set]] tables ask for, in parallel over campaign.workers threads.
// Everything goes under output.dir:
//   manifest.json          every run, its parameters, status and files
//   case.toml              the full case (every parameter, defaults included)
//   driven/run.*           the driven run (series, slip catalogue, checkpoints)
//   replicas/<id>.*        one replica per (slip, delta, Q); id = s0003-d10-q1
//   entries/<id>.json      a replica's record (the manifest's entry),
//                          written after its outputs, with their sizes
//   locks/<id>.lock        a replica's lock (flock), manifest.lock the manifest's
//   plan.json, tasks.txt   with --plan: every replica as a numbered task
// Resumable: a second invocation on the same folder and case skips finished
// runs, resumes the driven run and every replica that had not finished from
// their rolling checkpoints (a replica without one starts again). A set may
// give its own tau_max. Each replica is serial and deterministic,
// so results do not depend on the number of workers or on scheduling.
//
// Several processes on one folder (docs/protocol.md "Campaigns on a
// cluster"): a replica runs only in the process holding its lock
// (locks/<id>.lock, flock: released when the process ends, however it
// ends); the manifest is written only by the process holding manifest.lock.
// With mode.plan the driven run is done and plan.json lists every replica as
// task 0..n-1, tasks.txt one command per task; mode.task = K runs task K and
// writes its entry only. A later plain invocation verifies each entry (its
// files there, at their sizes), gathers it, and runs again what is broken.
#include <functional>
#include <ostream>
#include <string>

#include <vector>

#include "granref/core/params.hpp"
#include "granref/observe/slip_detector.hpp"

namespace granref {

struct CampaignReport {
  std::string manifest;
  std::string plan;  // with mode.plan: plan.json
  int slips_found = 0;
  int replicas_total = 0, replicas_run = 0, replicas_skipped = 0, replicas_failed = 0;
  int replicas_elsewhere = 0;  // their lock held by another process: left to it
  int replicas_pending = 0;    // with mode.plan: not done yet
  int replicas_interrupted = 0;  // stopped by a stop request at their rolling checkpoints
  std::vector<std::string> redone;  // entries that did not verify, run again
  bool driven_ran = false;
  double wall_seconds = 0.0;
};

struct CampaignMode {
  bool plan = false;  // the driven run and plan.json, no replica
  int task = -1;      // >= 0: only this task of plan.json
  // share_size > 0: every task of plan.json not taken by another process,
  // tasks share_rank, share_rank + share_size, ... first (one MPI rank's
  // share), over campaign.workers threads; like --task, no manifest.
  int share_rank = -1, share_size = 0;
  std::string program = "granref";  // the command tasks.txt names
  std::string log_prefix;           // before every log line (an MPI rank's "rank 2: ")
};

// log receives one line per finished step (thread-safe); may be null. A stop
// request (SIGINT, SIGTERM) stops every running replica at a rolling
// checkpoint and starts no other; run_campaign then throws, saying to run
// the same command again, which resumes them.
CampaignReport run_campaign(const Params& P, std::ostream* log = nullptr, const CampaignMode& mode = {});

std::string replica_id(int slip, double delta, double Q);

// The slips a set names, from the driven run's catalogue: its explicit
// indices (those that occurred), or the slips of index >= first_slip with S
// in [min_slip_size, max_slip_size) (no upper limit at 0) whose next slip starts at least
// min_quiet_after after their end (the last slip, with no next, only when
// min_quiet_after is 0), in time order or, with order = "size", the largest
// first (equal sizes in time order), at most max_slips of them (0: all).
std::vector<int> select_slips(const ReplicaSet& set, const std::vector<Slip>& slips);

}  // namespace granref
