#!/usr/bin/env bash
# A campaign run as a job array (docs/protocol.md "Campaigns on a cluster"),
# against the same campaign in one process:
#   1. --plan, the tasks in a shuffled order on 2 slots (GNU parallel), then the
#      plain command gathers: every replica's files byte for byte those of
#      `granref campaign -j 1` (its JSON summary up to its wall times);
#   2. two processes started on the same task at once: the replica runs once;
#   3. a task killed by SIGKILL mid-replica, then run again: it resumes and
#      ends with the same bytes;
#   4. a replica's output truncated before the gather: the gather names it,
#      runs it again, and the bytes are the same;
#   5. --task without a plan, and a task beyond the plan: exit 2.
#   bash campaign_tasks.sh GRANREF DIR
set -euo pipefail
G="$1"
D="$2"
source "$(dirname "$0")/campaign_common.sh"

# Every campaign runs in $D/run and is moved aside after: checkpoints record
# their folder, so campaigns compared byte for byte must have run in the same one.
R="$D/run"
"$G" campaign "$D/case.toml" -o "$R" > "$D/one.log"
mv "$R" "$D/one"

# 1. the job array
"$G" campaign "$D/case.toml" -o "$R" --plan > "$D/plan.log"
[ "$(wc -l < "$R/tasks.txt")" = 3 ] || fail "tasks.txt: $(wc -l < "$R/tasks.txt") lines, expected 3"
ls "$R"/replicas/*.bins.tsv > /dev/null 2>&1 && fail "--plan ran a replica"
command -v parallel > /dev/null || fail "GNU parallel is not installed (ci/install-deps installs it)"
parallel --will-cite --shuf -j 2 < "$R/tasks.txt" > "$D/tasks.log"
"$G" campaign "$D/case.toml" -o "$R" > "$D/gather.log"
grep -q "3 replicas already done" "$D/gather.log" || fail "the gather did not find the 3 tasks' replicas done: $(cat "$D/gather.log")"
grep -q "0 run now" "$D/gather.log" || fail "the gather ran a replica again"
same_replicas "$D/one" "$R"
same_runs "$D/one/manifest.json" "$R/manifest.json"
mv "$R" "$D/array"

# 2. one task, two processes at once: the replica runs once (its tau_max long
# enough, ~1 s, that the second process starts while the first runs it)
sed 's/^tau_max = 40.0$/tau_max = 400.0/' "$D/case.toml" > "$D/long.toml"
"$G" campaign "$D/long.toml" -o "$D/twice" --plan > /dev/null
"$G" campaign "$D/long.toml" -o "$D/twice" --task 1 > "$D/twice.a.log" &
"$G" campaign "$D/long.toml" -o "$D/twice" --task 1 > "$D/twice.b.log"
wait
# exactly one process ran it, and it finished; the other left it or found it done
ran=$(cat "$D"/twice.?.log | grep -c "^replica s0000-d2-q1 \(done in\|FAILED\)" || true)
done_ok=$(cat "$D"/twice.?.log | grep -c "^replica s0000-d2-q1 done in" || true)
other=$(cat "$D"/twice.?.log | grep -c "running in another process\|already done" || true)
[ "$ran" = 1 ] && [ "$done_ok" = 1 ] && [ "$other" = 1 ] ||
  fail "task 1 in two processes: run $ran times, done $done_ok, left or found done $other: $(cat "$D"/twice.?.log)"

# 3. a task killed mid-replica (SIGKILL when its first rolling checkpoint exists), then resumed
"$G" campaign "$D/case.toml" -o "$R" --plan > /dev/null
"$G" campaign "$D/case.toml" -o "$R" --task 2 > /dev/null &
pid=$!
for _ in $(seq 6000); do [ -e "$R/replicas/s0000-d4-q1.latest.ckpt" ] && break; kill -0 $pid 2>/dev/null || break; sleep 0.01; done
kill -KILL $pid 2>/dev/null || fail "task 2 ended before its first checkpoint: no kill to test"
wait $pid || true
"$G" campaign "$D/case.toml" -o "$R" --task 2 > "$D/killed.log"
grep -q "resuming from" "$D/killed.log" || fail "the killed task did not resume: $(cat "$D/killed.log")"
for f in bins.tsv rattlers.tsv end.ckpt; do
  cmp -s "$D/one/replicas/s0000-d4-q1.$f" "$R/replicas/s0000-d4-q1.$f" || fail "resumed s0000-d4-q1.$f differs"
done
mv "$R" "$D/killed"

# 4. a truncated output: the gather names it and runs it again
mv "$D/array" "$R"
truncate -s -100 "$R/replicas/s0000-d1-q1.bins.tsv"
"$G" campaign "$D/case.toml" -o "$R" > "$D/regather.log"
grep -q "replica s0000-d1-q1: replicas/s0000-d1-q1.bins.tsv has .* bytes where the replica wrote .*; running it again" \
  "$D/regather.log" || fail "the gather did not name the truncated file: $(cat "$D/regather.log")"
same_replicas "$D/one" "$R"

# 5. usage errors
set +e
"$G" campaign "$D/case.toml" -o "$D/noplan" --task 0 > /dev/null 2> "$D/noplan.err"; rc=$?
[ $rc = 2 ] && grep -q "plan.json does not exist" "$D/noplan.err" || fail "--task without a plan: exit $rc, $(cat "$D/noplan.err")"
"$G" campaign "$D/case.toml" -o "$R" --task 3 > /dev/null 2> "$D/beyond.err"; rc=$?
[ $rc = 2 ] && grep -q "has 3 tasks, 0 to 2" "$D/beyond.err" || fail "--task 3 of 3: exit $rc, $(cat "$D/beyond.err")"
set -e
echo "campaign as a job array: the same bytes as one process; one run per task; resumed after SIGKILL; truncation redone"
