#!/usr/bin/python3
"""The packing's LIGGGHTS forces explained contact by contact
(docs/validation-of-other-codes.md, "What LIGGGHTS gets right and wrong").

    liggghts_packing_model.py WORKDIR

WORKDIR is `granref validate --code liggghts`'s work folder of the case
packing_forces (OUT/work/packing_forces): the state (scene.data), the deck
LIGGGHTS ran (in.granref: its per-type-pair kn, kt, gamman_abs, gammat_abs,
coefficientFriction) and the forces LIGGGHTS wrote at it (dump.forces).

Every contact of the state is new (no tangential displacement), so a
contact's tangential force is its dashpot's alone, D = -gamma_t v_t, or what a
Coulomb rule makes of it. This script evaluates the state's grain forces and
torques twice, in plain Python, from the data file:

- LIGGGHTS' rule (tangential_model_history.h with surface_model_default.h):
  the dashpot unbounded (only the spring part, zero here, is compared with
  mu |f_n|), v_t and the torque's lever at the contact radius R - delta/2;
- granref's (and gran/hooke/history's) rule: the whole tangential force
  bounded by mu |f_n|, zero where the dashpot alone is above it (no
  displacement to cut back), the lever at R.

and prints each against LIGGGHTS' dump, as max deviation / max |value| over
the grains (validate's measure). LIGGGHTS' own rule must reproduce its dump
to 1e-10 of the largest value (double-precision sums of a few terms of
size 1; the dump has 17 digits); granref's rule must not (it is what
validate measures). Exits 1 otherwise. It also prints how many contacts are
above the limit and what share of the deviation they carry.
"""
import math
import re
import sys


def read_deck(path):
    """Per-type-pair tables of the deck's fix property/global lines."""
    tables = {}
    for line in open(path):
        w = line.split()
        if len(w) >= 6 and w[0] == "fix" and w[3] == "property/global" and w[5] == "peratomtypepair":
            n = int(w[6])
            vals = [float(x) for x in w[7:7 + n * n]]
            tables[w[4]] = lambda i, j, v=vals, n=n: v[(i - 1) * n + (j - 1)]
    return tables


def read_data(path):
    lines = open(path).read().split("\n")
    box, atoms, vel = {}, {}, {}
    section = None
    for line in lines:
        s = line.split("#")[0].strip() if not line.startswith("Atoms") else line.strip()
        m = re.match(r"(\S+) (\S+) ([xyz])lo \3hi", s)
        if m:
            box[m.group(3)] = (float(m.group(1)), float(m.group(2)))
            continue
        if s.startswith("Atoms"):
            section = "atoms"
            continue
        if s.startswith("Velocities"):
            section = "vel"
            continue
        w = s.split()
        if not w or section is None:
            continue
        if section == "atoms":
            atoms[int(w[0])] = (int(w[1]), float(w[2]), float(w[3]), [float(x) for x in w[4:7]])
        else:
            vel[int(w[0])] = ([float(x) for x in w[1:4]], [float(x) for x in w[4:7]])
    return box, atoms, vel


def read_dump(path):
    lines = open(path).read().split("\n")
    head = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[head].split()[2:]
    out = {}
    for l in lines[head + 1:]:
        w = l.split()
        if len(w) == len(cols):
            row = dict(zip(cols, map(float, w)))
            out[int(row["id"])] = row
    return out


def forces(box, atoms, vel, T, rule):
    """Grain forces and torques at the state under `rule` ('liggghts' or 'granref');
    returns ({id: (f, t)}, contacts above the limit)."""
    ids = sorted(atoms)
    L = {k: box[k][1] - box[k][0] for k in "xy"}
    F = {i: [0.0] * 3 for i in ids}
    Tq = {i: [0.0] * 3 for i in ids}
    above = 0
    for a, i in enumerate(ids):
        ti, di, _, xi = atoms[i]
        for j in ids[a + 1:]:
            tj, dj, _, xj = atoms[j]
            if ti != 1 and tj != 1:
                continue  # the plates' own particles do not touch each other (exclude type 2 2, 3 3)
            d = [xi[k] - xj[k] for k in range(3)]
            for k, ax in ((0, "x"), (1, "y")):  # periodic in x and y
                d[k] -= L[ax] * round(d[k] / L[ax])
            r = math.sqrt(sum(c * c for c in d))
            Ri, Rj = di / 2, dj / 2
            delta = Ri + Rj - r
            if delta <= 0:
                continue
            en = [c / r for c in d]
            vi, wi = vel.get(i, ([0.0] * 3, [0.0] * 3))
            vj, wj = vel.get(j, ([0.0] * 3, [0.0] * 3))
            vr = [vi[k] - vj[k] for k in range(3)]
            vn = sum(vr[k] * en[k] for k in range(3))
            cri, crj = (Ri - delta / 2, Rj - delta / 2) if rule == "liggghts" else (Ri, Rj)
            wr = [(cri * wi[k] + crj * wj[k]) / r for k in range(3)]
            vt = [vr[k] - vn * en[k] for k in range(3)]
            vtr = [vt[0] - (d[2] * wr[1] - d[1] * wr[2]),
                   vt[1] - (d[0] * wr[2] - d[2] * wr[0]),
                   vt[2] - (d[1] * wr[0] - d[0] * wr[1])]
            fn = T["kn"](ti, tj) * delta - T["gamman_abs"](ti, tj) * vn
            gt = T["gammat_abs"](ti, tj)
            ft = [-gt * c for c in vtr]
            limit = T["coefficientFriction"](ti, tj) * abs(fn)
            if math.sqrt(sum(c * c for c in ft)) > limit:
                above += 1
                if rule == "granref":
                    ft = [0.0] * 3  # no displacement to cut back: zero, as gran/hooke/history
            tor = [en[1] * ft[2] - en[2] * ft[1], en[2] * ft[0] - en[0] * ft[2], en[0] * ft[1] - en[1] * ft[0]]
            for k in range(3):
                F[i][k] += fn * en[k] + ft[k]
                F[j][k] -= fn * en[k] + ft[k]
                Tq[i][k] -= cri * tor[k]
                Tq[j][k] -= crj * tor[k]
    grains = [i for i in ids if atoms[i][0] == 1]
    return {i: (F[i], Tq[i]) for i in grains}, above


def deviation(model, dump):
    out = {}
    for q, cols in (("force", ("fx", "fy", "fz")), ("torque", ("tqx", "tqy", "tqz"))):
        idx = 0 if q == "force" else 1
        scale = max(abs(dump[i][c]) for i in model for c in cols)
        worst = max(abs(dump[i][c] - model[i][idx][k]) for i in model for k, c in enumerate(cols))
        out[q] = worst / scale
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    w = sys.argv[1]
    T = read_deck(f"{w}/in.granref")
    box, atoms, vel = read_data(f"{w}/scene.data")
    dump = read_dump(f"{w}/dump.forces")
    own, above = forces(box, atoms, vel, T, "liggghts")
    granref, _ = forces(box, atoms, vel, T, "granref")
    d_own, d_granref = deviation(own, dump), deviation(granref, dump)
    print(f"contacts with the dashpot above mu |f_n|: {above}")
    for q in ("force", "torque"):
        print(f"{q}: LIGGGHTS' dump against LIGGGHTS' rule {d_own[q]:.3g}, against granref's rule {d_granref[q]:.3g}")
    bad = [q for q in d_own if d_own[q] > 1e-10]
    if bad:
        sys.exit("LIGGGHTS' rule does not reproduce its dump: " + ", ".join(bad))
    if above == 0 or d_granref["force"] <= 1e-10:
        sys.exit("no contact above the limit: the state does not show the difference")


if __name__ == "__main__":
    main()
