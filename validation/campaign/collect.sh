#!/usr/bin/env bash
# Copies a campaign folder's compact outputs (what docs/validation.md is made
# from) into a committed folder: manifest, case, slip catalogue and driven
# run summary, every replica's log bins and summary; the rattler series of
# replica s0003-d10-q1, and the start checkpoint of the replica the
# engine-drift test re-runs (folders `paper` and `paper-friction`). Not snapshots, not
# the other checkpoints, not the driven series.
#   bash validation/campaign/collect.sh RESULTS_DIR validation/campaign/NAME
set -euo pipefail
src=$1 dst=$2
mkdir -p "$dst/driven" "$dst/replicas"
cp "$src/manifest.json" "$src/case.toml" "$dst/"
cp "$src/driven/run.slips.tsv" "$src/driven/run.json" "$dst/driven/"
for f in "$src"/replicas/*.bins.tsv; do
  id=$(basename "$f" .bins.tsv)
  cp "$f" "$src/replicas/$id.json" "$dst/replicas/"
done
[ -f "$src/replicas/s0003-d10-q1.rattlers.tsv" ] && cp "$src/replicas/s0003-d10-q1.rattlers.tsv" "$dst/replicas/"
# The engine-drift tests (tests/CMakeLists.txt) re-simulate one replica of each
# paper campaign from its start: s0003-d10-q1 (frictionless), s0013-d2-q1 (frictional),
# s0001-d10-q1 (the screen's closest variant).
# A campaign folder seeded with the committed replicas' summaries (to run only
# the missing ones) does not hold that checkpoint: the committed one is kept.
keep_start() {
  if [ -f "$src/replicas/$1.start.ckpt" ]; then cp "$src/replicas/$1.start.ckpt" "$dst/replicas/"
  elif [ ! -f "$dst/replicas/$1.start.ckpt" ]; then echo "collect.sh: $src/replicas/$1.start.ckpt is missing" >&2; exit 1
  fi
}
case "$(basename "$dst")" in
  paper) keep_start s0003-d10-q1 ;;
  paper-friction) keep_start s0013-d2-q1 ;;
  screen-closest) keep_start s0001-d10-q1 ;;
esac
echo "collected $(ls "$dst"/replicas/*.bins.tsv | wc -l) replicas into $dst"
