#!/usr/bin/python3
"""Instructions per contact per step, granref against LAMMPS, on one state.

    /usr/bin/python3 validation/bench/instructions.py [--granref build/release/reference/granref]
        [--lmp lmp] [--case CASE.toml] [--out DIR]

Instruction counts (valgrind's callgrind) do not move with the machine's
speed or its load, so this figure can be compared across commits where a
time cannot (docs/performance.md "Where the step's instructions go").

1. `granref export-lammps` prepares the case's scene (the default case,
   frictional, unless --case) and writes the LAMMPS deck, its data file and
   the same state as start.ckpt.
2. Each code runs N = 200 and N = 400 steps of that state under callgrind;
   the difference of the totals over 200 steps is the cost of one step,
   free of start-up, reading and the first list build.
3. One step's count is divided by granref's contact count of that state
   (`granref bench`'s "contacts", the pairs in contact after 400 steps).
   Prints both codes' instructions per step and per contact, their ratio,
   and granref's five costliest functions; writes DIR/instructions.json.
"""
import argparse
import json
import os
import re
import subprocess


def callgrind(cmd, out, cwd=None):
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"] + cmd,
                   cwd=cwd, check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return annotate(out)


def annotate(out):
    """(total, {function: count}) from callgrind_annotate's summary."""
    text = subprocess.run(["callgrind_annotate", out], check=True, capture_output=True, text=True).stdout
    total, funcs = None, {}
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+) \([^)]*\)\s+(\S.*)", line)
        if not m:
            continue
        count = int(m.group(1).replace(",", ""))
        if "PROGRAM TOTALS" in line:
            total = count
        else:
            funcs[m.group(2).strip()] = count
    if total is None:
        raise SystemExit(f"instructions.py: no PROGRAM TOTALS in callgrind_annotate {out}")
    return total, funcs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--granref", default="build/release/reference/granref")
    ap.add_argument("--lmp", default="lmp")
    ap.add_argument("--case", default=None, help="case file (default: granref's default case)")
    ap.add_argument("--out", default="build/instructions")
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    export = [a.granref, "export-lammps", "-o", out] + ([a.case] if a.case else [])
    subprocess.run(export, check=True, stdout=subprocess.DEVNULL)
    ckpt = os.path.join(out, "start.ckpt")

    result = {"state": ckpt}
    g, lmp = {}, {}
    for n in (200, 400):
        g[n] = callgrind([a.granref, "bench", ckpt, "--steps", str(n)], os.path.join(out, f"cg.granref.{n}"))
        deck = os.path.join(out, f"in.{n}")
        with open(os.path.join(out, "in.granref")) as f:
            text = re.sub(r"(?m)^run .*$", f"run {n}", f.read())
        with open(deck, "w") as f:
            f.write(text)
        lmp[n] = callgrind([a.lmp, "-in", deck, "-screen", "none", "-log", "none"],
                           os.path.join(out, f"cg.lammps.{n}"), cwd=out)
    bench = subprocess.run([a.granref, "bench", ckpt, "--steps", "400"], check=True,
                           capture_output=True, text=True).stdout
    contacts = json.loads(bench.strip().splitlines()[-1])["contacts"]
    per_step = {"granref": (g[400][0] - g[200][0]) / 200, "lammps": (lmp[400][0] - lmp[200][0]) / 200}
    per_contact = {k: v / contacts for k, v in per_step.items()}
    top = sorted(((g[400][1].get(k, 0) - g[200][1].get(k, 0)) / 200, k) for k in g[400][1])[::-1][:5]
    result.update(contacts=contacts, instructions_per_step=per_step, instructions_per_contact=per_contact,
                  ratio=per_step["granref"] / per_step["lammps"],
                  granref_top=[{"function": k, "per_step": v} for v, k in top])
    print(f"contacts {contacts}")
    for k in ("granref", "lammps"):
        print(f"{k:8s} {per_step[k]:12.0f} instructions per step, {per_contact[k]:6.0f} per contact")
    print(f"ratio granref / LAMMPS {result['ratio']:.3f}")
    for v, k in top:
        print(f"  {v:10.0f}  {k[:110]}")
    tmp = os.path.join(out, "instructions.json.partial")
    with open(tmp, "w") as f:
        json.dump(result, f, indent=1)
    os.replace(tmp, os.path.join(out, "instructions.json"))


if __name__ == "__main__":
    main()
