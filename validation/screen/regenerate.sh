#!/usr/bin/env bash
# The early-regime screen's table and figure (docs/validation.md "What gives
# the early regime") from the committed variants (validation/screen/<variant>/):
# each analysed by `granref analyze` in a scratch copy, the baseline also with
# K = K + K_rot (--with-rotation: what K is, on the same runs), then
# report.py, and passage.py for the steep passage. The tables are rewritten in docs/validation.md (ctest
# docs_screen_table checks it); the figure goes to docs/figures/screen/.
# With --check (ctest docs_screen_table) nothing is written: the doc's table
# must be the one the committed outputs give now.
#   bash validation/screen/regenerate.sh [--check GRANREF WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
check=0
granref=./build/release/reference/granref
work=build/validation-screen
if [ "${1:-}" = "--check" ]; then
  check=1
  granref="${2:?usage: regenerate.sh --check GRANREF WORK_DIR}"
  work="${3:?usage: regenerate.sh --check GRANREF WORK_DIR}"
fi
rm -rf "$work" && mkdir -p "$work"
for d in validation/screen/*/; do
  [ -f "$d/manifest.json" ] || continue
  name=$(basename "$d")
  cp -r "$d" "$work/$name"
  "$granref" analyze "$work/$name" --no-plots > "$work/$name.table.txt"
  if [ "$name" = baseline ]; then
    cp -r "$d" "$work/$name+rotation"
    "$granref" analyze "$work/$name+rotation" --no-plots --with-rotation > "$work/$name+rotation.table.txt"
  fi
done
# the steep passage of the variants run to tau = 1e5 (passage.py leaves out the others)
variants=()
for d in "$work"/*/; do [ -f "$d/analysis.json" ] && variants+=("${d%/}"); done
if [ "$check" = 1 ]; then
  /usr/bin/python3 tests/docs/check_doc_table.py docs/validation.md -- /usr/bin/python3 validation/screen/report.py "$work"
  /usr/bin/python3 tests/docs/check_doc_table.py docs/validation.md --block 1 -- /usr/bin/python3 validation/screen/passage.py "${variants[@]}"
  exec /usr/bin/python3 tests/docs/check_doc_table.py docs/validation.md --block 2 -- /usr/bin/python3 validation/screen/passage.py "${variants[@]}"
fi
/usr/bin/python3 validation/screen/report.py "$work" docs/figures/screen/fig_running_exponent.png
/usr/bin/python3 tests/docs/check_doc_table.py docs/validation.md --write -- \
  /usr/bin/python3 validation/screen/report.py "$work"
for block in 1 2; do
  /usr/bin/python3 tests/docs/check_doc_table.py docs/validation.md --block $block --write -- \
    /usr/bin/python3 validation/screen/passage.py "${variants[@]}"
done
