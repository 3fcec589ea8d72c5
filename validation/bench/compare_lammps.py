#!/usr/bin/python3
"""granref's cell-list engine against LAMMPS gran/hooke on the same scene.

    /usr/bin/python3 validation/bench/compare_lammps.py [--granref build/release/reference/granref]
        [--case CASE.toml] [--steps 20000] [--reps 5] [--skins 0.05,0.2] [--out DIR]

1. `granref export-lammps` prepares the case's scene (the paper's by default)
   and writes the LAMMPS deck, its data file and the same state as start.ckpt.
2. Alternating the order in each repetition, runs `granref bench start.ckpt`
   (cell-list engine) and `lmp -in in.granref` for the same number of steps,
   single process, single thread, and reads each one's own loop time (granref:
   its JSON; LAMMPS: "Loop time of ... for N steps with M atoms").
   With --skins, every repetition does this for each Verlet skin, both codes
   at the same skin (granref bench --skin; the deck's `neighbor` line edited:
   DIR/in.granref-skin-S). granref's results do not depend on the skin.
3. Prints per-particle-step times, the ratio granref / LAMMPS per pair of runs
   and its median per skin; the reference engine once on steps/100 for the
   record. Writes DIR/compare.json.
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import time


def run_granref(binary, ckpt, steps, engine="cell_list", skin=None):
    cmd = [binary, "bench", ckpt, "--steps", str(steps), "--engine", engine] + (["--skin", skin] if skin else [])
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["seconds_per_particle_step"]


def deck_with_skin(workdir, skin):
    """The exported deck with its neighbour skin set to `skin`; returns its file name."""
    text = open(os.path.join(workdir, "in.granref")).read()
    new, n = re.subn(r"^neighbor [0-9.eE+-]+ bin$", "neighbor %s bin" % skin, text, flags=re.M)
    if n != 1:
        raise SystemExit("in.granref: expected one 'neighbor SKIN bin' line, found %d" % n)
    name = "in.granref-skin-%s" % skin
    with open(os.path.join(workdir, name), "w") as f:
        f.write(new)
    return name


def run_lammps(workdir, env, deck="in.granref"):
    log = os.path.abspath(os.path.join(workdir, "log.lammps"))
    subprocess.run(["lmp", "-in", deck, "-log", log, "-screen", "none"], cwd=workdir, check=True, env=env)
    m = re.search(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps with (\d+) atoms", open(log).read())
    if not m:
        raise SystemExit("no 'Loop time' line in " + log)
    return float(m.group(1)) / (int(m.group(2)) * int(m.group(3)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--granref", default="build/release/reference/granref")
    ap.add_argument("--case", default="")
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--skins", default="", help="comma-separated Verlet skins (default: the case's)")
    ap.add_argument("--out", default="build/compare-lammps")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    cmd = [a.granref, "export-lammps"] + ([a.case] if a.case else []) + ["-o", a.out, "--steps", str(a.steps)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    ckpt = os.path.join(a.out, "start.ckpt")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    skins = [s for s in a.skins.split(",") if s] or [None]
    decks = {s: deck_with_skin(a.out, s) if s else "in.granref" for s in skins}
    rows = []
    for rep in range(a.reps):
        order = ("granref", "lammps") if rep % 2 == 0 else ("lammps", "granref")
        for skin in skins:
            t = {}
            for who in order:
                t[who] = (run_granref(a.granref, ckpt, a.steps, skin=skin) if who == "granref"
                          else run_lammps(a.out, env, decks[skin]))
            rows.append({"rep": rep, "skin": skin or "case", "order": "/".join(order), "granref": t["granref"],
                         "lammps": t["lammps"], "ratio": t["granref"] / t["lammps"]})
            print("rep %d skin %s (%s first): granref cell_list %.4g us, LAMMPS %.4g us per particle-step, "
                  "ratio %.3f" % (rep, skin or "case", order[0], 1e6 * t["granref"], 1e6 * t["lammps"],
                                  rows[-1]["ratio"]), flush=True)
    ref = run_granref(a.granref, ckpt, max(1, a.steps // 100), "reference")
    medians = {}
    for skin in skins:
        key = skin or "case"
        medians[key] = statistics.median(r["ratio"] for r in rows if r["skin"] == key)
        print("skin %s: median ratio granref / LAMMPS %.3f (%.2fx faster)" % (key, medians[key], 1 / medians[key]))
    median = medians[skins[0] or "case"]
    print("reference engine %.4g us per particle-step" % (1e6 * ref))
    result = {"date": time.strftime("%Y-%m-%d %H:%M"), "machine": platform.node(), "cpus": os.cpu_count(),
              "processor": platform.processor(), "steps": a.steps, "reps": a.reps, "case": a.case or "built-in default",
              "runs": rows, "median_ratio": median, "median_ratio_by_skin": medians, "reference_engine_s_per_particle_step": ref,
              "lammps_version": subprocess.run(["lmp", "-h"], capture_output=True, text=True).stdout.splitlines()[1:2]}
    with open(os.path.join(a.out, "compare.json.partial"), "w") as f:
        json.dump(result, f, indent=2)
    os.replace(os.path.join(a.out, "compare.json.partial"), os.path.join(a.out, "compare.json"))
    print("wrote", os.path.join(a.out, "compare.json"))


if __name__ == "__main__":
    main()
