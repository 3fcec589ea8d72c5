#!/usr/bin/env bash
# Copies a finished screen variant's compact outputs into the repository
# (validation/screen/<variant>/): the campaign's summaries, slip catalogue and
# every replica's log bins and summary (validation/campaign/collect.sh), and
# run.gap.tsv, the top plate's height every 10 time units of the driven run
# (the samples within 0.5 of each multiple of 10, one per multiple at
# run.sample_every = 1: with a step such as 3.5e-4 the sample times are not
# exact multiples).
# Refuses a variant whose campaign has not finished (a replica not done).
#   bash validation/screen/collect.sh results/screen VARIANT
set -euo pipefail
results="${1:?usage: collect.sh RESULTS_DIR VARIANT}"
v="${2:?usage: collect.sh RESULTS_DIR VARIANT}"
here="$(cd "$(dirname "$0")" && pwd)"
src="$results/$v"
/usr/bin/python3 - "$src/manifest.json" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1]))
pending = [k for k, r in m["replicas"].items() if r.get("status") != "done"]
if m["driven"].get("status") != "done" or pending:
    sys.exit(f"{sys.argv[1]}: not finished (driven run {m['driven'].get('status')}, replicas not done: {pending})")
EOF
bash "$here/../campaign/collect.sh" "$src" "$here/$v"
awk -F'\t' '/^# t\t/ {for (i = 1; i <= NF; i++) if ($i == "Z") z = i; print "# t\tZ"; next}
            /^#/ {next}
            z && ($1 % 10 < 0.5 || $1 % 10 > 9.5) {print $1 "\t" $z}' "$src/driven/run.series.tsv" > "$here/$v/driven/run.gap.tsv"
