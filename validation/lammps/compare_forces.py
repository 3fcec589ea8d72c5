#!/usr/bin/python3
"""granref against LAMMPS, force by force, on one exported state.

    compare_forces.py DIR

DIR is what `granref export-lammps CASE -o DIR --dump-every K --agitate V`
wrote and then held both codes' frames of the same trajectory:
DIR/dump.forces (lmp -in in.granref) and DIR/granref.forces (`granref forces
DIR/start.ckpt -o DIR/granref.forces --steps N --every K`). For every step both
hold, every grain's position (modulo the periodic box), velocity, angular
velocity, force and torque must agree within a tolerance derived from
round-off and its growth, relative to each quantity's largest magnitude:

  tol(K) = 1e-12 * (1 + omega dt)^(2K)

1e-12 is the engines' own agreement bound (tests/support/tolerances.hpp:
12 terms, a sphere's kissing number, summed in another order, 200x the
round-off estimate, relative to the largest force); each step can amplify a difference by at most (1 + omega dt)^2,
omega = sqrt(k_n / m_eff) with the smallest reduced mass (m/2), a bound of
the linearised step's growth; a factor 10 for the components. Plate atoms are
compared by position and velocity only (LAMMPS adds the drive and pressure to
the top plate's atoms' forces and zeroes the frozen bottom plate's). Exit 1
on any excess, naming the step, the atom, the quantity and both values.
"""
import math
import re
import sys

EPS = 2.0 ** -52


def frames(path):
    out, step, cols, atoms, expect = {}, None, None, {}, None
    with open(path) as f:
        lines = f.read().split("\n")
    k = 0
    while k < len(lines):
        line = lines[k]
        if line.startswith("ITEM: TIMESTEP"):
            if step is not None:
                out[step] = atoms
            step, atoms = int(lines[k + 1]), {}
            k += 2
            continue
        if line.startswith("ITEM: NUMBER OF ATOMS"):
            expect = int(lines[k + 1])
            k += 2
            continue
        if line.startswith("ITEM: ATOMS"):
            cols = line.split()[2:]
            for row in lines[k + 1:k + 1 + expect]:
                vals = row.split()
                if len(vals) != len(cols):
                    raise SystemExit(f"{path}: step {step}: a row with {len(vals)} values for {len(cols)} columns")
                d = dict(zip(cols, vals))
                atoms[int(d["id"])] = {c: float(v) for c, v in d.items()}
            k += 1 + expect
            continue
        k += 1
    if step is not None:
        out[step] = atoms
    if not out:
        raise SystemExit(f"{path}: no frames")
    return out


def main(d):
    deck = open(f"{d}/in.granref").read()
    k_n = float(re.search(r"^pair_style gran/hooke\S* (\S+)", deck, re.M).group(1))
    dt = float(re.search(r"^timestep (\S+)", deck, re.M).group(1))
    box = [float(x) for x in re.search(r"^variable L equal (\S+) (\S+)", deck, re.M).groups()] if "variable L" in deck else None
    data = open(f"{d}/scene.data").read()
    Lx = float(re.search(r"^0 (\S+) xlo xhi", data, re.M).group(1))
    Ly = float(re.search(r"^0 (\S+) ylo yhi", data, re.M).group(1))
    lmp, gr = frames(f"{d}/dump.forces"), frames(f"{d}/granref.forces")
    common = sorted(set(lmp) & set(gr))
    if len(common) < 2:
        raise SystemExit(f"fewer than two common frames (LAMMPS {sorted(lmp)}, granref {sorted(gr)})")
    omega = math.sqrt(k_n / 0.5)
    groups = {"x": ("x", "y", "z"), "v": ("vx", "vy", "vz"), "omega": ("omegax", "omegay", "omegaz"),
              "f": ("fx", "fy", "fz"), "torque": ("tqx", "tqy", "tqz")}
    bad = 0
    for step in common:
        a, b = lmp[step], gr[step]
        if set(a) != set(b):
            raise SystemExit(f"step {step}: the two codes hold different atoms")
        tol = 1e-12 * (1.0 + omega * dt) ** (2 * step)
        report = []
        for name, cols in groups.items():
            ids = [i for i in a if a[i]["type"] == 1 or name in ("x", "v")]
            scale = max(max(abs(a[i][c]) for i in ids for c in cols), 1e-300)
            if name == "x":
                scale = max(Lx, Ly)
            worst, where = 0.0, None
            for i in ids:
                for c in cols:
                    diff = a[i][c] - b[i][c]
                    if c == "x":
                        diff -= Lx * round(diff / Lx)
                    if c == "y":
                        diff -= Ly * round(diff / Ly)
                    if abs(diff) > worst:
                        worst, where = abs(diff), (i, c)
            rel = worst / scale
            report.append(f"{name} {rel:.2e}")
            if rel > tol:
                i, c = where
                print(f"step {step}: atom {i} {c}: LAMMPS {a[i][c]!r}, granref {b[i][c]!r} "
                      f"(relative {rel:.3e} > tolerance {tol:.3e})")
                bad += 1
        print(f"step {step}: largest relative differences: " + ", ".join(report) + f"; tolerance {tol:.2e}")
    if bad:
        return 1
    print(f"granref and LAMMPS agree on {len(common)} frames of {len(lmp[common[0]])} atoms")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    sys.exit(main(sys.argv[1]))
