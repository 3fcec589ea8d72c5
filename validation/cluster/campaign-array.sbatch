#!/bin/bash
# A granref campaign as a Slurm job array (docs/protocol.md "Campaigns on a cluster").
#   granref campaign CASE -o DIR --plan                  # once: the driven run and DIR/plan.json
#   n=$(wc -l < DIR/tasks.txt)
#   sbatch --array=0-$((n - 1)) validation/cluster/campaign-array.sbatch DIR
#   granref campaign CASE -o DIR                         # after the array: verify and gather
# Each array element runs one line of DIR/tasks.txt, i.e. one replica
# (`granref campaign DIR/case.toml -o DIR --task K`). An element that is
# killed (time limit, preemption) resumes its replica from its last rolling
# checkpoint when it is run again; two elements given the same task never
# run it twice (each replica has a lock).
#SBATCH --job-name=granref-replica
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --requeue
set -euo pipefail
dir="${1:?usage: sbatch --array=0-(n-1) campaign-array.sbatch DIR}"
k="${SLURM_ARRAY_TASK_ID:?run this script as a Slurm array element}"
line=$(sed -n "$((k + 1))p" "$dir/tasks.txt")
[ -n "$line" ] || { echo "campaign-array: $dir/tasks.txt has no task $k" >&2; exit 2; }
exec sh -c "$line"
