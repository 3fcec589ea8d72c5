#!/usr/bin/env bash
# A granref built without MPI, started by mpirun: every rank refuses the
# campaign with exit 2 and says how to build MPI in or run a job array, and no
# rank runs the campaign on its own (which would write the folder N times).
#   bash campaign_mpi_absent.sh MPIRUN GRANREF DIR
set -euo pipefail
M="$1"
G="$2"
D="$3"
rm -rf "$D" && mkdir -p "$D"
mpi=("$M" --oversubscribe -np 2)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
set +e
"${mpi[@]}" "$G" campaign -o "$D/run" > "$D/out.log" 2> "$D/err.log"
rc=$?
set -e
fail() { echo "FAIL: $*" >&2; exit 1; }
[ $rc -ne 0 ] || fail "mpirun of a granref without MPI ended well"
[ "$(grep -c "built without MPI: install libopenmpi-dev" "$D/err.log")" = 2 ] ||
  fail "not both ranks refused: $(cat "$D/err.log")"
[ ! -e "$D/run/manifest.json" ] || fail "a rank ran the campaign"
echo "mpirun of a granref without MPI: refused on every rank, exit $rc"
