#pragma once
// The campaign (docs/protocol.md end to end): from one case file, the
// driven run to campaign.n_slips slips, then every replica the
// [[campaign.set]] tables ask for, in parallel over campaign.workers threads.
// Everything goes under output.dir:
//   manifest.json          every run, its parameters, status and files
//   case.toml              the full case (every parameter, defaults included)
//   driven/run.*           the driven run (series, slip catalogue, checkpoints)
//   replicas/<id>.*        one replica per (slip, delta, Q); id = s0003-d10-q1
// Resumable: a second invocation on the same folder and case skips finished
// runs, resumes the driven run and every replica that had not finished from
// their rolling checkpoints (a replica without one starts again). A set may
// give its own tau_max. Each replica is serial and deterministic,
// so results do not depend on the number of workers or on scheduling.
#include <functional>
#include <ostream>
#include <string>

#include <vector>

#include "granref/core/params.hpp"
#include "granref/observe/slip_detector.hpp"

namespace granref {

struct CampaignReport {
  std::string manifest;
  int slips_found = 0;
  int replicas_total = 0, replicas_run = 0, replicas_skipped = 0, replicas_failed = 0;
  bool driven_ran = false;
  double wall_seconds = 0.0;
};

// log receives one line per finished step (thread-safe); may be null.
CampaignReport run_campaign(const Params& P, std::ostream* log = nullptr);

std::string replica_id(int slip, double delta, double Q);

// The slips a set names, from the driven run's catalogue: its explicit
// indices (those that occurred), or the slips with S in [min_slip_size,
// max_slip_size) (no upper limit at 0), in time order or, with order =
// "size", the largest first (equal sizes in time order), at most max_slips
// of them (0: all).
std::vector<int> select_slips(const ReplicaSet& set, const std::vector<Slip>& slips);

}  // namespace granref
