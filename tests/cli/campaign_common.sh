# The tiny campaign the distributed tests share (campaign_tasks.sh,
# campaign_mpi.sh), and their checks. Sourced with G (the program) and D (a
# scratch folder) set: writes $D/case.toml; defines fail, same_replicas and
# same_runs.
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$D" && mkdir -p "$D"
cat > "$D/case.toml" <<'TOML'
[contact]
mu = 0.0
[scene]
N = 160
Lx = 8.0
Ly = 4.0
top_plate_mass = 32.0
[run]
t_max = 2000.0
[campaign]
n_slips = 1
workers = 1  # recorded in the checkpoints: the same in every mode, so that bytes compare
[[campaign.set]]
slips = [0]
deltas = [1.0, 2.0, 4.0]
[replica]
tau_max = 40.0
checkpoint_every = 2.0
TOML
same_replicas() {  # same_replicas A B: every replica file of A is in B with the same bytes
  local a="$1" b="$2" n=0
  for f in "$a"/replicas/*.bins.tsv "$a"/replicas/*.rattlers.tsv "$a"/replicas/*.end.ckpt; do
    cmp -s "$f" "$b/replicas/$(basename "$f")" || fail "$b/replicas/$(basename "$f") differs from $f"
    n=$((n + 1))
  done
  /usr/bin/python3 - "$a" "$b" <<'PY' || fail "replica summaries of $2 differ from $1 beyond their wall times and sources"
import glob, json, os, sys
def strip(x):
    if isinstance(x, dict):
        # (source_checkpoint is compared on its own, below)
        return {k: strip(v) for k, v in x.items()
                if "wall_seconds" not in k and k not in ("seconds_per_particle_step", "source_checkpoint")}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
a, b = sys.argv[1], sys.argv[2]
for f in glob.glob(os.path.join(a, "replicas", "s*-d*-q*.json")):
    other = os.path.join(b, "replicas", os.path.basename(f))
    ja, jb = json.load(open(f)), json.load(open(other))
    if strip(ja) != strip(jb):
        sys.exit(f"{other} differs from {f}")
    # The same start, or, for a replica resumed, the rolling checkpoint it went on from.
    sa, sb = ja["source_checkpoint"], jb["source_checkpoint"]
    rid = os.path.basename(f)[:-len(".json")]
    if sb != sa and not sb.endswith(f"/replicas/{rid}.latest.ckpt"):
        sys.exit(f"{other} started from {sb}, {f} from {sa}")
PY
  [ "$n" -ge 9 ] || fail "$a has $n replica files, expected 3 replicas x 3"
}

same_runs() {  # same_runs A B: manifests A and B list the same replicas, every one done in B
  /usr/bin/python3 - "$1" "$2" <<'PY' || fail "the gathered manifest $2 lists other runs than $1"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
ka, kb = sorted(a["replicas"]), sorted(b["replicas"])
assert ka == kb, (ka, kb)
assert all(b["replicas"][k]["status"] == "done" for k in kb)
PY
}
