#!/usr/bin/env bash
# Every number and figure of docs/validation.md from the committed campaign
# outputs (validation/campaign/): analysis, figures (docs/figures/validation/),
# the tables (stdout). With --expected it also rewrites the regression
# reference validation/campaign/paper/expected-analysis.json (review the diff
# like code: it moves the numbers ctest holds the analysis to).
#   bash validation/campaign/regenerate.sh [--expected]
set -euo pipefail
cd "$(dirname "$0")/../.."
granref=./build/release/reference/granref
work=build/validation-campaign
rm -rf "$work" && mkdir -p "$work"
sides=()
for d in validation/campaign/*/; do
  name=$(basename "$d")
  cp -r "$d" "$work/$name"
  "$granref" analyze "$work/$name" $([ "$name" = paper ] || echo --no-plots) > "$work/$name.table.txt"
  [ "$name" = paper ] || sides+=("$work/$name")
done
mkdir -p docs/figures/validation
cp "$work"/paper/figures/*.png docs/figures/validation/
if [ "${1:-}" = "--expected" ]; then cp "$work/paper/analysis.json" validation/campaign/paper/expected-analysis.json; fi
cat "$work/paper.table.txt"
echo
/usr/bin/python3 validation/campaign/report.py "$work/paper" "${sides[@]}"
