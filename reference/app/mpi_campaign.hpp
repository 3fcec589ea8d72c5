#pragma once
// A campaign over the ranks of an MPI launcher (docs/protocol.md "Campaigns
// on a cluster"): `mpirun -np N granref campaign CASE -o DIR`, or `srun`
// under Slurm.
//   1. rank 0 does the driven run (or resumes it) and writes the plan, as
//      `--plan` does; the other ranks wait without spinning a core;
//   2. every rank runs the plan's tasks, its share first (tasks r, r + N, ...)
//      and then any task no rank has taken, each replica under its lock
//      (locks/<id>.lock), so every replica runs once, in any start order;
//      campaign.workers threads inside each rank;
//   3. once every rank is through, rank 0 verifies and gathers, as the plain
//      command does, and writes the manifest: the folder's one writer.
// A rank that dies takes the job down with it (mpirun's rule); the same
// command then resumes: finished replicas verify, a killed one goes on from
// its rolling checkpoint.
#include <string>

#include "granref/core/params.hpp"

namespace granref::app {

// The world size an MPI launcher announces in this process's environment
// (Open MPI's mpirun, MPICH's hydra, srun with PMI2 or PMIx: its step's
// task count); 0 when no launcher started this process, and -1 when one did
// without saying how many ranks (the size then comes from MPI itself).
int launcher_world_size();

// Whether this granref was built with MPI (libopenmpi-dev found by CMake).
bool built_with_mpi();

// The campaign of P over the launcher's ranks, its exit code; P is valid.
// Built without MPI: a bad-input error saying how to build it or to use
// --plan/--task instead.
int campaign_over_ranks(const Params& P);

}  // namespace granref::app
