#!/usr/bin/python3
"""granref's cell-list engine against LAMMPS gran/hooke on the same scene.

    /usr/bin/python3 validation/bench/compare_lammps.py [--granref build/release/reference/granref]
        [--case CASE.toml] [--steps 20000] [--reps 5] [--out DIR]

1. `granref export-lammps` prepares the case's scene (the paper's by default)
   and writes the LAMMPS deck, its data file and the same state as start.ckpt.
2. Alternating the order in each repetition, runs `granref bench start.ckpt`
   (cell-list engine) and `lmp -in in.granref` for the same number of steps,
   single process, single thread, and reads each one's own loop time (granref:
   its JSON; LAMMPS: "Loop time of ... for N steps with M atoms").
3. Prints per-particle-step times, the ratio granref / LAMMPS per pair of runs
   and its median; the reference engine once on steps/100 for the record.
   Writes DIR/compare.json.
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import time


def run_granref(binary, ckpt, steps, engine="cell_list"):
    out = subprocess.run([binary, "bench", ckpt, "--steps", str(steps), "--engine", engine],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["seconds_per_particle_step"]


def run_lammps(workdir, env):
    log = os.path.join(workdir, "log.lammps")
    subprocess.run(["lmp", "-in", "in.granref", "-log", log, "-screen", "none"], cwd=workdir, check=True, env=env)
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
    ap.add_argument("--out", default="build/compare-lammps")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    cmd = [a.granref, "export-lammps"] + ([a.case] if a.case else []) + ["-o", a.out, "--steps", str(a.steps)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    ckpt = os.path.join(a.out, "start.ckpt")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    rows = []
    for rep in range(a.reps):
        order = ("granref", "lammps") if rep % 2 == 0 else ("lammps", "granref")
        t = {}
        for who in order:
            t[who] = run_granref(a.granref, ckpt, a.steps) if who == "granref" else run_lammps(a.out, env)
        rows.append({"rep": rep, "order": "/".join(order), "granref": t["granref"], "lammps": t["lammps"],
                     "ratio": t["granref"] / t["lammps"]})
        print("rep %d (%s first): granref cell_list %.4g us, LAMMPS gran/hooke %.4g us per particle-step, ratio %.3f"
              % (rep, order[0], 1e6 * t["granref"], 1e6 * t["lammps"], rows[-1]["ratio"]), flush=True)
    ref = run_granref(a.granref, ckpt, max(1, a.steps // 100), "reference")
    median = statistics.median(r["ratio"] for r in rows)
    print("median ratio granref / LAMMPS: %.3f (%.2fx faster); reference engine %.4g us per particle-step"
          % (median, 1 / median, 1e6 * ref))
    result = {"date": time.strftime("%Y-%m-%d %H:%M"), "machine": platform.node(), "cpus": os.cpu_count(),
              "processor": platform.processor(), "steps": a.steps, "reps": a.reps, "case": a.case or "built-in default",
              "runs": rows, "median_ratio": median, "reference_engine_s_per_particle_step": ref,
              "lammps_version": subprocess.run(["lmp", "-h"], capture_output=True, text=True).stdout.splitlines()[1:2]}
    with open(os.path.join(a.out, "compare.json.partial"), "w") as f:
        json.dump(result, f, indent=2)
    os.replace(os.path.join(a.out, "compare.json.partial"), os.path.join(a.out, "compare.json"))
    print("wrote", os.path.join(a.out, "compare.json"))


if __name__ == "__main__":
    main()
