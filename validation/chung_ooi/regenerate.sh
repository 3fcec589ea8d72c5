#!/usr/bin/env bash
# The Chung-Ooi tests' figures (docs/figures/chung-ooi/test1-8.png,
# docs/validation-of-other-codes.md "The Chung-Ooi tests"): the eight cases
# run by `granref validate` on granref, LAMMPS (Debian's lmp), LIGGGHTS and
# Yade (--code yade: validation/adapters/yade.py), then validation/chung_ooi/plot.py
# over their points (about 4 minutes, Yade's start-up most of it).
#   bash validation/chung_ooi/regenerate.sh [GRANREF]
set -euo pipefail
cd "$(dirname "$0")/../.."
granref="${1:-./build/release/reference/granref}"
work=build/validation-chung-ooi
only=()
for k in 1 2 3 4 5 6 7 8; do only+=(--only "chung_ooi_$k"); done
rm -rf "$work"
"$granref" validate --code granref "${only[@]}" -o "$work/granref"
"$granref" validate --code lammps "${only[@]}" -o "$work/lammps"
# LIGGGHTS and Yade fail some checks (their findings): exit 1 is expected, a report is not optional
"$granref" validate --code liggghts "${only[@]}" -o "$work/liggghts" || [ -f "$work/liggghts/validate.json" ]
"$granref" validate --code yade "${only[@]}" -o "$work/yade" || [ -f "$work/yade/validate.json" ]
/usr/bin/python3 validation/chung_ooi/plot.py docs/figures/chung-ooi granref="$work/granref" lammps="$work/lammps" \
  liggghts="$work/liggghts" yade="$work/yade"
