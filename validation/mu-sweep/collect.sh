#!/usr/bin/env bash
# Copies the compact outputs of the mu sweep's finished driven runs into the
# repository: run.json and run.slips.tsv as they are, and run.gap.tsv, the
# top plate's height Z every 10 time units (from run.series.tsv), then
# summarizes them (table on stdout, validation/mu-sweep/summary.json, figure).
#   bash validation/mu-sweep/collect.sh results/mu-sweep
set -euo pipefail
runs="${1:?usage: collect.sh RUNS_DIR}"
here="$(cd "$(dirname "$0")" && pwd)"
for d in "$runs"/mu-*/; do
  name=$(basename "$d")
  [ -f "$d/run.json" ] || { echo "collect: $name not finished (no run.json), skipped"; continue; }
  mkdir -p "$here/runs/$name"
  cp "$d/run.json" "$d/run.slips.tsv" "$here/runs/$name/"
  awk -F'\t' '/^# t\t/ {for (i = 1; i <= NF; i++) if ($i == "Z") z = i; print "# t\tZ"; next}
              /^#/ {next}
              z && ($1 % 10 == 0) {print $1 "\t" $z}' "$d/run.series.tsv" > "$here/runs/$name/run.gap.tsv"
done
/usr/bin/python3 "$here/summarize.py" "$here/runs" "$here/summary.json" "$(cd "$here/../.." && pwd)/docs/figures/fig_mu_sweep.png"
