#!/usr/bin/env bash
# Every number and figure of docs/validation.md from the committed campaign
# outputs (validation/campaign/: paper = frictionless, paper-friction =
# frictional, the rest side campaigns): analysis, figures
# (docs/figures/validation/ and validation-friction/), the tables (stdout; the
# three-column one also rewritten in docs/validation.md). With --expected it also rewrites the regression
# references validation/campaign/{paper,paper-friction}/expected-analysis.json (review the diff
# like code: it moves the numbers ctest holds the analysis to).
#   bash validation/campaign/regenerate.sh [--expected]
set -euo pipefail
cd "$(dirname "$0")/../.."
granref=./build/release/reference/granref
work=build/validation-campaign
rm -rf "$work" && mkdir -p "$work"
sides=()
main() { [ "$1" = paper ] || [ "$1" = paper-friction ] || [ "$1" = screen-closest ]; }  # the campaigns at the paper's scale
for d in validation/campaign/*/; do
  name=$(basename "$d")
  cp -r "$d" "$work/$name"
  "$granref" analyze "$work/$name" $(main "$name" || echo --no-plots) > "$work/$name.table.txt"
  main "$name" || sides+=("$work/$name")
done
mkdir -p docs/figures/validation docs/figures/validation-friction
cp "$work"/paper/figures/*.png docs/figures/validation/
friction=()
if [ -d "$work/paper-friction" ]; then
  cp "$work"/paper-friction/figures/*.png docs/figures/validation-friction/
  friction=(--friction "$work/paper-friction")
  # the early-regime screen's closest variant (docs/validation.md): the fourth column
  [ -d "$work/screen-closest" ] && friction+=(--closest "$work/screen-closest")
  # the closest variant's running exponents (total, rattlers, backbone, sigma_U)
  [ -d "$work/screen-closest" ] && cp "$work/screen-closest/figures/fig3b_running_exponents.png" \
    docs/figures/screen/fig3b_running_exponents_closest.png
fi
if [ "${1:-}" = "--expected" ]; then
  for name in paper paper-friction screen-closest; do
    [ -d "$work/$name" ] && cp "$work/$name/analysis.json" "validation/campaign/$name/expected-analysis.json"
  done
fi
cat "$work/paper.table.txt"
[ -d "$work/paper-friction" ] && { echo; cat "$work/paper-friction.table.txt"; }
[ -d "$work/screen-closest" ] && { echo; cat "$work/screen-closest.table.txt"; }
echo
/usr/bin/python3 validation/campaign/report.py "${friction[@]}" "$work/paper" "${sides[@]}"
# docs/validation.md's three-column table, rewritten in place (ctest docs_validation_table checks it)
/usr/bin/python3 tests/docs/check_doc_table.py docs/validation.md --block 1 --write -- \
  /usr/bin/python3 validation/campaign/report.py "${friction[@]}" "$work/paper"
