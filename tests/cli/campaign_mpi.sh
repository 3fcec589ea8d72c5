#!/usr/bin/env bash
# A campaign over MPI ranks (docs/protocol.md "Campaigns on a cluster"),
# against the same campaign in one process:
#   1. `mpirun -np 3 granref campaign`: every replica's files byte for byte
#      those of `granref campaign -j 1`, the gathered manifest lists the same
#      runs, and the ranks ran every replica once between them;
#   2. a rank killed by SIGKILL mid-replica (mpirun then ends the job), the
#      same command again: the replica resumes from its rolling checkpoint
#      (in the first job, by a rank that took it over, and in the second),
#      ends once, with the same bytes, and nothing done is run again.
#   bash campaign_mpi.sh GRANREF DIR
set -euo pipefail
G="$1"
D="$2"
source "$(dirname "$0")/campaign_common.sh"
mpi=(mpirun --oversubscribe -np 3)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)  # Open MPI refuses root without it (CI runs as root)

# 1. three ranks, against one process (both in $D/run: checkpoints record their folder)
R="$D/run"
"$G" campaign "$D/case.toml" -o "$R" > "$D/one.log"
mv "$R" "$D/one"
"${mpi[@]}" "$G" campaign "$D/case.toml" -o "$R" > "$D/mpi.log" 2> "$D/mpi.err"
# 3 ranks of 1 worker: more threads than cores is said, and only then.
if [ "$(nproc)" -lt 3 ]; then
  grep -q "warning: 3 ranks on this node of $(nproc) cores, 1 worker(s) each" "$D/mpi.err" ||
    fail "3 ranks on $(nproc) cores: no oversubscription warning: $(cat "$D/mpi.err")"
elif grep -q "oversubscribe" "$D/mpi.err"; then
  fail "3 ranks on $(nproc) cores warned of oversubscription: $(cat "$D/mpi.err")"
fi
grep -q "campaign over 3 ranks: 1 slips, 3 replicas (3 run now on the ranks, 0 by the gather, 0 failed)" "$D/mpi.log" ||
  fail "mpirun -np 3: not 3 replicas run by the ranks: $(cat "$D/mpi.log")"
[ "$(grep -c '^rank [0-2]: replica s0000-d[124]-q1 done in' "$D/mpi.log")" = 3 ] ||
  fail "mpirun -np 3: not each replica run once: $(cat "$D/mpi.log")"
[ "$(grep -c '^driven run: preparing' "$D/mpi.log")" = 1 ] || fail "mpirun -np 3: not one driven run: $(cat "$D/mpi.log")"
same_replicas "$D/one" "$R"
same_runs "$D/one/manifest.json" "$R/manifest.json"
rm -rf "$R"

# 2. rank 2 (task 2 first: s0000-d4-q1) killed when the replica's first rolling
# checkpoint exists; its tau_max long enough (~1 s) that the kill lands mid-replica.
sed 's/^tau_max = 40.0$/tau_max = 400.0/' "$D/case.toml" > "$D/long.toml"
"$G" campaign "$D/long.toml" -o "$R" > /dev/null
mv "$R" "$D/one-long"
"${mpi[@]}" "$G" campaign "$D/long.toml" -o "$R" > "$D/killed.log" 2>&1 &
job=$!
rank2=""
for _ in $(seq 6000); do
  if [ -e "$R/replicas/s0000-d4-q1.latest.ckpt" ]; then
    for p in $(pgrep -f "campaign $D/long.toml" || true); do
      tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=2" && rank2=$p
    done
    break
  fi
  kill -0 $job 2>/dev/null || break
  sleep 0.01
done
[ -n "$rank2" ] || fail "no rank 2 running s0000-d4-q1 to kill: $(cat "$D/killed.log")"
kill -KILL "$rank2"
if wait $job; then fail "mpirun ended well although rank 2 was killed: $(cat "$D/killed.log")"; fi
# Before mpirun ends the job, another rank may take the killed replica over
# (its lock went with rank 2) and resume it.
"${mpi[@]}" "$G" campaign "$D/long.toml" -o "$R" > "$D/resumed.log"
# (A rank that took it over may be ended by mpirun mid-way too: then it resumes again.)
cat "$D/killed.log" "$D/resumed.log" | grep -q "replica s0000-d4-q1: resuming from" ||
  fail "the killed replica did not resume: $(cat "$D/killed.log" "$D/resumed.log")"
[ "$(cat "$D/killed.log" "$D/resumed.log" | grep -c "replica s0000-d4-q1 done in")" = 1 ] ||
  fail "the killed replica did not end once: $(cat "$D/killed.log" "$D/resumed.log")"
grep -q "driven run: already done" "$D/resumed.log" || fail "the driven run ran again: $(cat "$D/resumed.log")"
for id in $(grep -o 'replica s0000-d[124]-q1 done in' "$D/killed.log" | cut -d' ' -f2); do
  if grep -q "replica $id done in" "$D/resumed.log"; then fail "$id, done before the kill, ran again"; fi
done
same_replicas "$D/one-long" "$R"
same_runs "$D/one-long/manifest.json" "$R/manifest.json"
echo "campaign over 3 MPI ranks: the same bytes as one process, each replica once; resumed after a rank's SIGKILL"
