#!/usr/bin/env bash
# A stop request (SIGINT) during replicas (docs/protocol.md "Campaigns"):
#   1. `granref campaign` interrupted while its first replica runs: exit 5
#      naming the resume, the replica stopped at a rolling checkpoint with its
#      outputs still .partial and no summary, no other replica started; the
#      same command again resumes it, and every replica's files are byte for
#      byte those of an uninterrupted campaign;
#   2. `granref replica` interrupted: exit 5 with the resume command, which
#      then writes the uninterrupted replica's bins and classifications.
#   bash campaign_interrupt.sh GRANREF DIR
set -euo pipefail
G="$1"
D="$2"
source "$(dirname "$0")/campaign_common.sh"
I="$(dirname "$0")/interrupt_when.sh"
# replicas of ~1 s each (tau_max 400), so that the interrupt lands mid-replica
sed 's/^tau_max = 40.0$/tau_max = 400.0/' "$D/case.toml" > "$D/long.toml"
R="$D/run"
"$G" campaign "$D/long.toml" -o "$R" > "$D/one.log"
mv "$R" "$D/one"

# 1. the campaign (one worker: s0000-d1-q1 runs first)
set +e
sh "$I" "$R/replicas/s0000-d1-q1.latest.ckpt" "$G" campaign "$D/long.toml" -o "$R" > "$D/stopped.log" 2> "$D/stopped.err"
rc=$?
set -e
[ $rc = 5 ] || fail "an interrupted campaign exited $rc, expected 5: $(cat "$D/stopped.log" "$D/stopped.err")"
grep -q "interrupted by a signal: 1 replica(s) stopped at their rolling checkpoints; run the same command again to resume" \
  "$D/stopped.err" || fail "the interrupted campaign did not say how to resume: $(cat "$D/stopped.err")"
[ -e "$R/replicas/s0000-d1-q1.rattlers.tsv.partial" ] && [ -e "$R/replicas/s0000-d1-q1.latest.ckpt" ] ||
  fail "the interrupted replica left no rolling checkpoint with its .partial outputs"
[ ! -e "$R/replicas/s0000-d1-q1.json" ] || fail "the interrupted replica wrote a summary"
[ ! -e "$R/replicas/s0000-d2-q1.start.ckpt" ] || fail "a replica started after the interrupt"
"$G" campaign "$D/long.toml" -o "$R" > "$D/resumed.log"
grep -q "replica s0000-d1-q1: resuming from" "$D/resumed.log" || fail "the replica did not resume: $(cat "$D/resumed.log")"
same_replicas "$D/one" "$R"
same_runs "$D/one/manifest.json" "$R/manifest.json"

# 2. one replica
X="$D/replica"
set +e
# (the campaign's case: its [replica] and [rattler] settings, a rolling checkpoint every tau = 2)
sh "$I" "$X/r.latest.ckpt" "$G" replica "$D/one/driven/run.slip-0000.ckpt" "$D/long.toml" --delta 4 -o "$X" --prefix r \
  > "$D/replica.log" 2>&1
rc=$?
set -e
[ $rc = 5 ] || fail "an interrupted replica exited $rc, expected 5: $(cat "$D/replica.log")"
resume=$(grep -o "resume with: .*" "$D/replica.log" | sed 's/^resume with: granref //')
[ -n "$resume" ] || fail "the interrupted replica did not say how to resume: $(cat "$D/replica.log")"
# shellcheck disable=SC2086  # the printed command's words
"$G" $resume > "$D/replica-resumed.log"
for f in bins.tsv rattlers.tsv; do  # (below the first line, which names the file's own prefix)
  cmp -s <(tail -n +2 "$D/one/replicas/s0000-d4-q1.$f") <(tail -n +2 "$X/r.$f") ||
    fail "the resumed replica's $f differs from the campaign's"
done
echo "interrupted campaign and replica: exit 5, stopped at a rolling checkpoint, resumed to the same bytes"
