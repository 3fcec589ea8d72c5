#include "mpi_campaign.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "exit_policy.hpp"
#include "granref/protocol/campaign.hpp"

#ifdef GRANREF_HAVE_MPI
#include <mpi.h>
#endif

namespace granref::app {

int launcher_world_size() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(var)) return std::atoi(v);
  if (!std::getenv("PMIX_RANK")) return 0;
  // PMIx (srun --mpi=pmix) does not put the size in the environment; srun
  // does, as the step's task count.
  const char* tasks = std::getenv("SLURM_STEP_NUM_TASKS");
  return tasks ? std::atoi(tasks) : -1;
}

#ifndef GRANREF_HAVE_MPI

bool built_with_mpi() { return false; }

int campaign_over_ranks(const Params&) {
  throw UsageError(
      "started by an MPI launcher, but this granref was built without MPI: install libopenmpi-dev and build again "
      "(CMake finds it), or run the campaign as a job array (`granref campaign CASE -o DIR --plan`, then one "
      "`--task K` per task)");
}

#else

bool built_with_mpi() { return true; }

namespace {

// Waits for a non-blocking collective by polling: a blocking one busy-waits
// in Open MPI, and the ranks waiting for rank 0's driven run (hours in a
// paper-size campaign) would each burn a core for nothing.
void wait_for(MPI_Request& request) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int from_rank0(int value) {  // rank 0's value, on every rank
  MPI_Request request;
  MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
  wait_for(request);
  return value;
}

struct Session {  // MPI_Init ... MPI_Finalize, however the campaign ends
  Session() {
    int provided = 0;
    // Only the main thread calls MPI; the workers of a rank never do.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  }
  ~Session() { MPI_Finalize(); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

}  // namespace

int campaign_over_ranks(const Params& P) {
  Session mpi;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string prefix = fmt::format("rank {}: ", rank);

  // 1. The driven run and the plan, on rank 0.
  int rc = kDone;
  if (rank == 0) {
    rc = guarded([&] {
      CampaignMode plan;
      plan.plan = true;
      run_campaign(P, &std::cout, plan);
      return int(kDone);
    });
  }
  rc = from_rank0(rc);
  if (rc != kDone) {
    if (rank != 0) std::cerr << prefix << "rank 0 could not do the driven run or the plan (exit " << rc << "); see its message\n";
    return rc;
  }

  // 2. Every rank: its share of the tasks, then what is left, on its share
  // of its node's cores: campaign.workers = 0 means the node's cores over the
  // ranks on it (not every core in every rank), and more ranks (or ranks
  // times workers) than cores is said, since they then compete for them.
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  int on_node = 1, node_rank = 0;
  MPI_Comm_size(node, &on_node);
  MPI_Comm_rank(node, &node_rank);
  MPI_Comm_free(&node);
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  Params R = P;
  if (R.campaign.workers == 0) R.campaign.workers = std::max(1, cores / on_node);
  if (node_rank == 0 && on_node * R.campaign.workers > cores)
    std::cerr << prefix << fmt::format("warning: {} ranks on this node of {} cores, {} worker(s) each: {} threads "
                                       "oversubscribe its cores (fewer ranks, or campaign.workers, fix it)\n",
                                       on_node, cores, R.campaign.workers, on_node * R.campaign.workers);
  CampaignReport mine;
  rc = guarded([&] {
    CampaignMode share;
    share.share_rank = rank;
    share.share_size = size;
    share.log_prefix = prefix;
    mine = run_campaign(R, &std::cout, share);
    return int(kDone);
  });
  if (rc != kDone) {
    // Not a replica that failed (that is recorded in its entry) but this
    // rank's own error: the others cannot finish the collective without it.
    std::cerr << prefix << "stopping the campaign on every rank; run the same command again to resume\n";
    MPI_Abort(MPI_COMM_WORLD, rc);
  }
  int counts[2] = {mine.replicas_run, mine.replicas_failed}, total[2] = {0, 0};
  MPI_Request request;  // on rank 0 also: every rank is through its tasks
  MPI_Ireduce(counts, total, 2, MPI_INT, MPI_SUM, 0, MPI_COMM_WORLD, &request);
  wait_for(request);

  // 3. Rank 0 verifies and gathers; it runs again whatever does not verify.
  if (rank == 0) {
    rc = guarded([&] {
      const CampaignReport rep = run_campaign(P, &std::cout, CampaignMode{});
      if (!rep.redone.empty())
        std::cout << fmt::format("campaign: {} replicas run again by the gather (their files did not verify)\n",
                                 rep.redone.size());
      std::cout << fmt::format("campaign over {} ranks: {} slips, {} replicas ({} run now on the ranks, {} by the gather, "
                               "{} failed); manifest {}\n",
                               size, rep.slips_found, rep.replicas_total, total[0], rep.replicas_run,
                               total[1] + rep.replicas_failed, rep.manifest);
      return int(total[1] + rep.replicas_failed > 0 ? kUnstable : kDone);
    });
  }
  return from_rank0(rc);
}

#endif

}  // namespace granref::app
