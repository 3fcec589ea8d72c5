#!/bin/bash
# A granref campaign over MPI ranks under Slurm (docs/protocol.md "Campaigns
# on a cluster"), with a granref built with MPI (libopenmpi-dev found by CMake):
#   sbatch --ntasks=16 validation/cluster/campaign-mpi.sbatch CASE DIR
# Rank 0 does the driven run and the plan, every rank runs its share of the
# replicas and then whatever is left, rank 0 gathers and writes the manifest.
# A job that ends early (time limit, a node lost) resumes when submitted
# again: finished replicas verify, killed ones go on from their rolling
# checkpoints. One replica is serial: one CPU per rank; threads inside a rank
# (campaign.workers > 1) need --cpus-per-task to match.
#SBATCH --job-name=granref-campaign
#SBATCH --ntasks=8
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
set -euo pipefail
case_file="${1:?usage: sbatch campaign-mpi.sbatch CASE DIR}"
dir="${2:?usage: sbatch campaign-mpi.sbatch CASE DIR}"
# srun starts the ranks; Open MPI and Slurm meet through PMIx (`srun
# --mpi=list` names what a site has). `mpirun granref campaign ...` inside
# the allocation works as well.
exec srun --mpi=pmix granref campaign "$case_file" -o "$dir" -j 1
