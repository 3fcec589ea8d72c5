#!/usr/bin/env bash
# The early-regime screen (docs/validation.md "What gives the early regime"):
# one campaign per variant case in validation/cases/screen/, two variants at a
# time (one worker each) on this 2-core machine. Resumable: every campaign
# skips finished runs and resumes unfinished ones, so re-run the same command
# after an interruption.
#   bash validation/screen/run.sh [GRANREF] [RESULTS] [VARIANT ...]
# GRANREF: the program (default build/release/reference/granref); RESULTS:
# where the campaigns go (default results/screen); VARIANTS: case names
# without .toml (default: every case of validation/cases/screen/).
set -euo pipefail
cd "$(dirname "$0")/../.."
granref="${1:-build/release/reference/granref}"
results="${2:-results/screen}"
shift 2 || true
if [ $# -gt 0 ]; then variants=("$@"); else
  variants=(); for f in validation/cases/screen/*.toml; do variants+=("$(basename "$f" .toml)"); done
fi
mkdir -p "$results"
queue() {  # every other variant, from offset $1
  local i
  for ((i = $1; i < ${#variants[@]}; i += 2)); do
    local v="${variants[$i]}"
    echo "$(date -u +%FT%TZ) $v: start" >> "$results/screen.log"
    if "$granref" campaign "validation/cases/screen/$v.toml" -o "$results/$v" -j 1 >> "$results/$v.log" 2>&1; then
      echo "$(date -u +%FT%TZ) $v: done" >> "$results/screen.log"
    else
      echo "$(date -u +%FT%TZ) $v: FAILED (see $results/$v.log)" >> "$results/screen.log"
    fi
  done
}
queue 0 & queue 1 & wait
