#!/usr/bin/python3
"""granref against LAMMPS, force by force, on one exported state.

    compare_forces.py DIR

DIR is what `granref export-lammps CASE -o DIR --dump-every K --agitate V`
(its deck in.granref) or `granref replay-deck IN DATA -o DIR` (the user's
own deck made a replay, in.replay) wrote, and then held both codes' frames
of the same trajectory: DIR/dump.forces (lmp on the deck) and
DIR/granref.forces (`granref forces STATE -o DIR/granref.forces --steps N
--every K`). For every step both
hold, every grain's position (modulo the periodic box), velocity, angular
velocity, force and torque must agree within a tolerance derived from
round-off and its growth, relative to each quantity's largest magnitude:

  tol(K) = 1e-12 * (1 + omega dt)^(2K)

1e-12 is the engines' own agreement bound (tests/support/tolerances.hpp:
12 terms, a sphere's kissing number, summed in another order, 200x the
round-off estimate, relative to the largest force); each step can amplify a difference by at most (1 + omega dt)^2,
omega^2 = k_max / m_eff_min a bound of the linearised step's growth: the
stiffest contact the deck's law can have (its pair style, pair_coeff and
fix wall/gran lines, read whatever their spacing) at twice the largest
overlap of the LAMMPS frames, over the smallest reduced mass of two grains
of the data file (a wall's is a grain's own); a factor 10 for the components. Plate atoms are
compared by position and velocity only (LAMMPS adds the drive and pressure to
the top plate's atoms' forces and zeroes the frozen bottom plate's). Exit 1
on any excess, naming the step, the atom, the quantity and both values.

A deck of pair granular (granref's rolling model) differs by design in one
respect that the tolerance then adds: pair granular rotates a history onto
the contact's new tangent plane keeping its length, granref projects it
(docs/model.md "Rolling resistance"). The projection shortens a history of
length h by at most h theta^2 / 2 per step, theta the normal's turn in a step,
theta <= (2 v_max + d w_max) dt / (d - delta_max) (the relative speed of the
two surfaces over the centre distance), so the histories and the torques
they make part by at most K theta^2 / 2 relative after K steps: that is added
to the spins' and torques' tolerance. (pair
granular also puts the tangential torque's lever at R - delta/2 where granref
uses R; the rolling case has mu = 1e-9, so that part is below round-off.)
Such a deck must run without a neighbour-list rebuild (its case sets a large
skin; the log must say "Neighbor list builds = 0"): Debian's LAMMPS (29 Sep
2021) negates every history entry of a pair whose owning atom changes at a
rebuild, and the rolling displacement R_eff (w_i - w_j) x n_ij does not change
sign when i and j swap, so after such a rebuild LAMMPS' rolling torque of that
pair has the wrong sign.
"""
import math
import os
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


def deck_law(deck):
    """The deck's contact laws as (kind, stiffness coefficient) pairs: "hooke"
    kn (dF/d delta = kn), "hertz" kn (gran/hertz/history: 1.5 kn sqrt(R delta)),
    "material" E* ((4/3) E* sqrt(R) delta^(3/2): 2 E* sqrt(R delta)); from the
    pair style and every pair_coeff and fix wall/gran line, tokens split on
    any whitespace."""
    laws = []
    for raw in deck.splitlines():
        tok = raw.split("#")[0].split()
        if not tok:
            continue
        if tok[0] == "pair_style" and len(tok) > 2 and tok[1].startswith("gran/"):
            laws.append(("hertz" if tok[1].startswith("gran/hertz") else "hooke", float(tok[2])))
        args = None
        if tok[0] == "pair_coeff" and len(tok) > 3:
            args = tok[3:]
        if tok[0] == "fix" and len(tok) > 4 and tok[3] == "wall/gran":
            args = tok[4:]
            if args[0] in ("hooke", "hooke/history"):
                laws.append(("hooke", float(args[1])))
                continue
            if args[0] == "hertz/history":
                laws.append(("hertz", float(args[1])))
                continue
            if args[0] == "granular":
                args = args[1:]
        if args:
            if args[0] == "hooke":
                laws.append(("hooke", float(args[1])))
            elif args[0] == "hertz/material":
                E, nu = float(args[1]), float(args[3])
                laws.append(("material", E / (2.0 * (1.0 - nu * nu))))
    if not laws:
        raise SystemExit("the deck names no granular law this script knows (gran/*, granular hooke or hertz/material, "
                         "fix wall/gran)")
    return laws


def atoms_of(data):
    """id -> (radius, mass) from a data file's Atoms section (atom_style sphere)."""
    out, inside = {}, False
    for line in data.splitlines():
        t = line.split("#")[0].split()
        if not t:
            continue
        if t[0] in ("Atoms", "Velocities"):
            inside = t[0] == "Atoms"
            continue
        if inside and len(t) >= 7:
            d, rho = float(t[2]), float(t[3])
            out[int(t[0])] = (0.5 * d, rho * math.pi * d ** 3 / 6.0)
    return out


def largest_overlap(frame, radius, Lx, Ly, walls):
    """The largest overlap of any two atoms (minimum image in x and y), or of
    an atom and a wall (z planes), in one frame; buckets of the largest
    diameter keep it O(N)."""
    r_max = max(radius.values())
    cell = 2.0 * r_max
    buckets = {}
    for i, a in frame.items():
        key = (int(math.floor(a["x"] / cell)), int(math.floor(a["y"] / cell)), int(math.floor(a["z"] / cell)))
        buckets.setdefault(key, []).append(i)
    nx, ny = max(1, int(Lx // cell)), max(1, int(Ly // cell))
    worst = 0.0
    for i, a in frame.items():
        for z, side in walls:
            worst = max(worst, radius[i] - side * (a["z"] - z))
        cx, cy, cz = (int(math.floor(a[c] / cell)) for c in ("x", "y", "z"))
        for ox in (-1, 0, 1):
            for oy in (-1, 0, 1):
                for oz in (-1, 0, 1):
                    for sx in ((0,) if nx > 2 else (-nx, 0, nx)):
                        for sy in ((0,) if ny > 2 else (-ny, 0, ny)):
                            for j in buckets.get((cx + ox + sx, cy + oy + sy, cz + oz), ()):
                                if j <= i:
                                    continue
                                b = frame[j]
                                dx, dy, dz = b["x"] - a["x"], b["y"] - a["y"], b["z"] - a["z"]
                                dx -= Lx * round(dx / Lx)
                                dy -= Ly * round(dy / Ly)
                                worst = max(worst, radius[i] + radius[j] - math.sqrt(dx * dx + dy * dy + dz * dz))
    return worst


def main(d):
    # the user's own deck made a replay (granref replay-deck) or granref's (export-lammps)
    deck_path = f"{d}/in.replay" if os.path.exists(f"{d}/in.replay") else f"{d}/in.granref"
    deck = open(deck_path).read()
    laws = deck_law(deck)
    dt = float(re.search(r"^\s*timestep\s+(\S+)", deck, re.M).group(1))
    data_name = re.search(r"^\s*read_data\s+(\S+)", deck, re.M)
    data = open(os.path.join(d, data_name.group(1) if data_name else "scene.data")).read()
    box = {ax: [float(v) for v in re.search(rf"^\s*(\S+)\s+(\S+)\s+{ax}lo\s+{ax}hi", data, re.M).groups()] for ax in "xy"}
    Lx, Ly = box["x"][1] - box["x"][0], box["y"][1] - box["y"][0]
    atoms = atoms_of(data)
    radius = {i: r for i, (r, _) in atoms.items()}
    walls = []
    for m in re.finditer(r"^\s*fix\s+\S+\s+\S+\s+wall/gran\s.*zplane\s+(\S+)\s+(\S+)", deck, re.M):
        if m.group(1) != "NULL":
            walls.append((float(m.group(1)), 1.0))
        if m.group(2) != "NULL":
            walls.append((float(m.group(2)), -1.0))
    lmp, gr = frames(f"{d}/dump.forces"), frames(f"{d}/granref.forces")
    common = sorted(set(lmp) & set(gr))
    if len(common) < 2:
        raise SystemExit(f"fewer than two common frames (LAMMPS {sorted(lmp)}, granref {sorted(gr)})")
    # The stiffest contact at twice the largest overlap seen, over the lightest pair.
    delta = 2.0 * max(largest_overlap(lmp[step], radius, Lx, Ly, walls) for step in common)
    R = max(radius.values())  # R* <= R_max (a wall's R* is the grain's radius)
    k_max = 0.0
    for kind, c in laws:
        if kind == "hooke":
            k_max = max(k_max, c)
        elif kind == "hertz":
            k_max = max(k_max, 1.5 * c * math.sqrt(R * max(delta, 0.0)))
        else:
            k_max = max(k_max, 2.0 * c * math.sqrt(R * max(delta, 0.0)))
    m_min = min(m for _, m in atoms.values())
    omega = math.sqrt(k_max / (0.5 * m_min))
    granular = re.search(r"^\s*pair_style\s+granular", deck, re.M) is not None
    rolling = granular and re.search(r"\srolling\s+sds", deck) is not None
    theta = 0.0
    if rolling:
        log = open(f"{d}/log.lammps").read()
        builds = re.search(r"Neighbor list builds = (\d+)", log)
        if not builds or int(builds.group(1)) != 0:
            raise SystemExit("pair granular deck: LAMMPS rebuilt its neighbour list (histories of pairs whose owner "
                             "changed are negated there): raise integrate.skin in the case")
        d_diam = float(re.search(r"^1 1 (\S+)", data, re.M).group(1))
        for frame in lmp.values():
            grains = [a for a in frame.values() if a["type"] == 1]
            v_max = max(math.sqrt(a["vx"] ** 2 + a["vy"] ** 2 + a["vz"] ** 2) for a in grains)
            w_max = max(math.sqrt(a["omegax"] ** 2 + a["omegay"] ** 2 + a["omegaz"] ** 2) for a in grains)
            theta = max(theta, (2 * v_max + d_diam * w_max) * dt / (0.9 * d_diam))  # delta_max < 0.1 d: the run's guard
    groups = {"x": ("x", "y", "z"), "v": ("vx", "vy", "vz"), "omega": ("omegax", "omegay", "omegaz"),
              "f": ("fx", "fy", "fz"), "torque": ("tqx", "tqy", "tqz")}
    bad = 0
    for step in common:
        a, b = lmp[step], gr[step]
        if set(a) != set(b):
            raise SystemExit(f"step {step}: the two codes hold different atoms")
        tol_all = 1e-12 * (1.0 + omega * dt) ** (2 * step)
        report = []
        for name, cols in groups.items():
            # the histories' rotation reaches the spins and torques only (mu = 1e-9: no tangential force)
            tol = tol_all + (step * theta ** 2 / 2 if name in ("omega", "torque") else 0.0)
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
        extra = f" (spins and torques {tol_all + step * theta ** 2 / 2:.2e})" if rolling else ""
        print(f"step {step}: largest relative differences: " + ", ".join(report) + f"; tolerance {tol_all:.2e}{extra}")
    if bad:
        return 1
    print(f"granref and LAMMPS agree on {len(common)} frames of {len(lmp[common[0]])} atoms")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    sys.exit(main(sys.argv[1]))
