#!/usr/bin/python3
"""The rattlers' K from their cages, predicted with no free parameter and
checked against the committed replicas (docs/validation.md "The rattlers' K
from their cages").

    /usr/bin/python3 validation/campaign/cage_model.py GRANREF OUT_DIR [--seed 1]

The model. A rattler of mass m in a rigid cage, restitution e at every
collision (frictionless), its direction randomised by the cage's curved
walls (a dispersing billiard): between collisions it flies the mean free
path l = 4 V / S (Cauchy's formula, V and S the free region's volume and
surface), at every collision it loses the share (1 - e^2) <cos^2 theta> =
(1 - e^2) / 2 of K (theta the angle to the wall's normal, flux-weighted).
So dK/dt = -(1 - e^2) K v / (2 l), v = sqrt(2 K / m), and

    K(t) = K0 / (1 + t / t0)^2,  t0 = 4 l / ((1 - e^2) v0),  K t^2 -> 8 m l^2 / (1 - e^2)^2

(in 1D, one wall at each end, the share is (1 - e^2) and the flight l:
t0 = 2 l / ((1 - e^2) v0), docs/analysis.md's e l / ((1 - e) v0) to first
order in 1 - e). The tail K t^2 does not depend on where the rattler
started. A cage's V is measured (cages.free_volumes of a replica's JSON,
the free volume of each closed cage of its last classification, at the
replica's end: the late cages, which set the tail); its l is taken
as l = lambda V^(1/3) with lambda the rigid FCC toy cage's, computed here
by Monte Carlo (V, S, hence 4 V / S) and checked against `granref toy`
runs of that cage (their late K t^2). The prediction for a replica:
K_r(tau) = sum over its closed cages of K0_i / (1 + tau / t0_i)^2, each
rattler starting with the same share of the rattlers' first-bin K (the
replica's JSON gives no per-grain speeds), at tau of that bin taken as 0, and its tail
P = sum_i 8 m lambda^2 V_i^(2/3) / (1 - e^2)^2.

What it writes: OUT_DIR/cage_model.tsv (per replica: the measured tail
K_rattlers tau^2 over tau >= 3000, P, their ratio, the counts) and
OUT_DIR/fig_cage_model.png (measured against predicted tail, and the ratio
bin by bin); it prints the toy's numbers and the ratio's spread per group.
"""
import glob
import json
import math
import os
import random
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TAIL_FROM = 3000.0  # the tail's bins begin here, or at 3 t0 of the replica's slowest rattler if later
CREEP_JAMMED = 0.01  # d: a plate that creeps more over a replica's second half is no jammed pile


def fcc_sites(gap):
    """The 12 FCC neighbours at centre distance 1 + gap (d = 1), as protocol/toy.hpp places them."""
    a = (1.0 + gap) / math.sqrt(2.0)
    out = []
    for i, j in ((0, 1), (0, 2), (1, 2)):
        for si in (-1, 1):
            for sj in (-1, 1):
                p = [0.0, 0.0, 0.0]
                p[i], p[j] = si * a, sj * a
                out.append(p)
    return out


def fcc_cage(gap, n=400000, seed=1):
    """V and S of the free region of a centre among the 12 FCC neighbours (centre distance >= 1 from each),
    by Monte Carlo: V from points in the box |x_i| < 2 gap (the region reaches 1.45 gap towards the
    octahedral holes), S from points on each neighbour's sphere of radius 1 that lie >= 1 from the others and
    within the box (the patch that faces the centre). Returns (V, S, l = 4 V / S, standard errors of V and S)."""
    rng = random.Random(seed)
    sites = fcc_sites(gap)
    b = 2.0 * gap
    inside = 0
    for _ in range(n):
        x = [rng.uniform(-b, b) for _ in range(3)]
        if all(sum((x[k] - s[k]) ** 2 for k in range(3)) >= 1.0 for s in sites):
            inside += 1
    box = (2 * b) ** 3
    V = box * inside / n
    V_se = box * math.sqrt(inside * (1 - inside / n)) / n
    # Surface: on the sphere around site 0, the cap within the box's reach; sample its solid angle.
    s0 = sites[0]
    r0 = math.sqrt(sum(c * c for c in s0))
    u0 = [-c / r0 for c in s0]  # from the site towards the centre
    cos_max = 1.0 - 2.0 * (3.0 * b) ** 2  # a cap of angular radius ~ 3 b (radius 1): wide enough
    hits = 0
    for _ in range(n):
        # uniform on the cap cos(angle to u0) >= cos_max
        c = rng.uniform(cos_max, 1.0)
        phi = rng.uniform(0.0, 2.0 * math.pi)
        sn = math.sqrt(max(0.0, 1.0 - c * c))
        # an orthonormal frame around u0
        t1 = [u0[1], -u0[0], 0.0] if abs(u0[2]) < 0.9 else [0.0, u0[2], -u0[1]]
        t1n = math.sqrt(sum(v * v for v in t1))
        t1 = [v / t1n for v in t1]
        t2 = [u0[1] * t1[2] - u0[2] * t1[1], u0[2] * t1[0] - u0[0] * t1[2], u0[0] * t1[1] - u0[1] * t1[0]]
        dirn = [c * u0[k] + sn * (math.cos(phi) * t1[k] + math.sin(phi) * t2[k]) for k in range(3)]
        x = [s0[k] + dirn[k] for k in range(3)]
        if all(abs(v) < b for v in x) and all(sum((x[k] - s[k]) ** 2 for k in range(3)) >= 1.0 - 1e-12
                                             for s in sites[1:]):
            hits += 1
    cap = 2.0 * math.pi * (1.0 - cos_max)
    S = 12 * cap * hits / n
    S_se = 12 * cap * math.sqrt(hits * (1 - hits / n)) / n
    return V, S, 4.0 * V / S, V_se, S_se


def toy_tail(granref, gap, seed, e=0.88, t_max=20000.0, soft=()):
    """The late K t^2 of `granref toy` (the FCC cage, rigid or with `soft` flags): the median over the bins of
    t >= 50 t0 of its fit."""
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([granref, "toy", "--gap", repr(gap), "--seed", str(seed), "--e", repr(e), "--t-max",
                        repr(t_max), "--steps-per-contact", "20", *soft, "-o", d], check=True, capture_output=True)
        fit = json.load(open(os.path.join(d, "toy.json")))["decay"]
        rows = []
        for line in open(os.path.join(d, "toy.bins.tsv")):
            if line.startswith("#") or not line.strip():
                continue
            w = line.split()
            rows.append((float(w[2]), float(w[3])))  # t_mean, K
    late = sorted(K * t * t for t, K in rows if t >= 50.0 * fit["t0"] and K > 0)
    return late[len(late) // 2], len(late)


def bins(path):
    cols, rows = None, []
    for line in open(path):
        if line.startswith("# tau_lo"):
            cols = line[2:].split()
        elif not line.startswith("#") and line.strip():
            rows.append(dict(zip(cols, map(float, line.split()))))
    return rows


def replicas():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    for j in sorted(glob.glob(os.path.join(root, "campaign", "*", "replicas", "*.json")) +
                    glob.glob(os.path.join(root, "screen", "*", "replicas", "*.json"))):
        b = j[:-5] + ".bins.tsv"
        if os.path.exists(b):
            group = os.path.relpath(j, root).split(os.sep)
            yield group[0] + "/" + group[1], os.path.basename(j)[:-5], json.load(open(j)), bins(b)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    granref, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    e = 0.88
    print("rigid FCC cage (Monte Carlo, 4e5 points each):")
    lam, mean_path = [], {}
    for gap in (0.02, 0.05):
        V, S, l, V_se, S_se = fcc_cage(gap)
        mean_path[gap] = l
        lam.append(l / V ** (1.0 / 3.0))
        theory = 8.0 * l * l / (1 - e * e) ** 2
        tails = [toy_tail(granref, gap, seed)[0] for seed in range(1, 9)]
        mean = sum(tails) / len(tails)
        sd = math.sqrt(sum((t - mean) ** 2 for t in tails) / (len(tails) - 1))
        print(f"  gap {gap}: V = {V:.4g} +- {V_se:.2g}, S = {S:.4g} +- {S_se:.2g}, l = 4V/S = {l:.4g}, "
              f"l / V^(1/3) = {lam[-1]:.4f}; K t^2 -> 8 m l^2 / (1 - e^2)^2 = {theory:.4g}; granref toy, 8 seeds: "
              f"{mean:.4g} +- {sd / math.sqrt(len(tails)):.2g} (ratio {mean / theory:.3f})")
    lam_fcc = sum(lam) / len(lam)
    print(f"  lambda = l / V^(1/3) = {lam_fcc:.4f} (the FCC cage's shape, the same at both gaps)")
    # Cages that are not rigid: their grains tethered to their sites (docs/analysis.md
    # "The toy model: one rattler in a cage", its soft cage), the tether's stiffness
    # against the contact's (k_n = 1000) and its damping ratio eta / (2 sqrt(k m)).
    theory = 8.0 * mean_path[0.05] ** 2 / (1 - e * e) ** 2
    soft_means = {}
    for k, eta in ((50, 1), (50, 14), (5000, 2), (5000, 140)):
        flags = ("--soft", "--k-tether", str(k), "--eta-tether", str(eta))
        soft = [toy_tail(granref, 0.05, seed, soft=flags)[0] / theory for seed in range(1, 5)]
        mean = soft_means[(k, eta)] = sum(soft) / len(soft)
        print(f"  soft cage, tethers k = {k}, eta = {eta} (damping ratio {eta / (2 * math.sqrt(k)):.2f}), gap 0.05, "
              f"4 seeds: K t^2 / rigid prediction = {mean:.3f} ({min(soft):.3f} - {max(soft):.3f})")
    # The limit of a cage grain free during the contact (equal mass, at rest): the rattler keeps (1 - e)/2 of its
    # normal velocity, so it loses the share (1 - ((1 - e)/2)^2) / 2 of K per collision instead of (1 - e^2)/2.
    free = ((1 - e * e) / (1 - ((1 - e) / 2) ** 2)) ** 2
    print(f"  a free cage grain, its energy lost: K t^2 / rigid prediction = {free:.4f}")
    rows = []
    curves = {}
    jaccards = []  # each replica's mean Jaccard index of its rattler set between classification windows
    for group, name, rep, b in replicas():
        cages = rep.get("cages", {})
        vols = cages.get("free_volumes", [])
        if not vols or abs(rep["plate"]["dX_second_half"]) >= CREEP_JAMMED:
            continue  # no cages measured, or a pile that is not jammed (validation/screen/report.py's rule)
        p = rep["parameters"]
        e_r = p["contact"]["e"]
        m = p["scene"]["m"]
        P = sum(8.0 * m * (lam_fcc * v ** (1.0 / 3.0)) ** 2 / (1 - e_r * e_r) ** 2 for v in vols)
        # the whole curve: the first bin's rattler K (the first with rattlers) shared equally among the closed cages
        first = next((r for r in b if r["K_rattlers"] > 0), None)
        if first is None:
            continue
        K0 = first["K_rattlers"] / len(vols)
        v0 = math.sqrt(2.0 * K0 / m)
        t0 = [4.0 * lam_fcc * v ** (1.0 / 3.0) / ((1 - e_r * e_r) * v0) for v in vols]
        # the tail: bins past every rattler's t0 (3 t0: within 1/16 of the tail law) and TAIL_FROM
        late = sorted(r["K_rattlers"] * r["tau_mean"] ** 2 for r in b
                      if r["tau_mean"] >= max(TAIL_FROM, 3.0 * max(t0)) and r["n"] > 0)
        if not late:
            continue
        M = late[len(late) // 2]
        curve = [(r["tau_mean"], r["K_rattlers"] / sum(K0 / (1.0 + r["tau_mean"] / t) ** 2 for t in t0)) for r in b
                 if r["K_rattlers"] > 0]
        curves[(group, name)] = curve

        def psi_model(tau):  # -d ln K_r / d ln tau of the model's sum (its own early regime)
            K = sum(K0 / (1.0 + tau / t) ** 2 for t in t0)
            return sum(2.0 * K0 * (tau / t) / (1.0 + tau / t) ** 3 for t in t0) / K
        psis = (psi_model(100.0), psi_model(1000.0))
        mu = p["contact"].get("mu", 0.0)
        jaccards.append(rep["rattlers"].get("mean_jaccard", float("nan")))
        rows.append((group, name, p["contact"]["k_n"], mu, len(vols), cages.get("n_open", 0), M, P, M / P,
                     max(t0), sorted(t0)[len(t0) // 2], psis[0], psis[1]))
    with open(os.path.join(out, "cage_model.tsv"), "w") as f:
        f.write("# validation/campaign/cage_model.py: per replica, the measured tail (median of K_rattlers tau^2 over "
                f"tau >= {TAIL_FROM:g}) against the rigid-cage prediction P = sum 8 m (lambda V^(1/3))^2 / (1 - e^2)^2, "
                f"lambda = {lam_fcc:.4f}\n")
        f.write("# t0: each closed cage's 4 l / ((1 - e^2) v0), v0 from the equal share of the first K_rattlers; psi_model: "
                "-d ln K / d ln tau of the model's sum at tau = 100 and 1000\n")
        f.write("# group\treplica\tk_n\tmu\tn_closed\tn_open\tmeasured\tpredicted\tratio\tt0_max\tt0_median\t"
                "psi_model_100\tpsi_model_1000\n")
        for r in rows:
            f.write("\t".join(str(v) if not isinstance(v, float) else f"{v:.6g}" for v in r) + "\n")
    groups = {}
    for r in rows:
        groups.setdefault((r[0]), []).append(r[8])
    print("measured / predicted tail, per group: median (min - max, n)")
    for g, ratios in sorted(groups.items()):
        s = sorted(ratios)
        print(f"  {g}: {s[len(s) // 2]:.3g} ({s[0]:.3g} - {s[-1]:.3g}, {len(s)})")
    allr = sorted(math.log10(r[8]) for r in rows)
    mean = sum(allr) / len(allr)
    sd = math.sqrt(sum((x - mean) ** 2 for x in allr) / (len(allr) - 1))
    print(f"all {len(allr)} replicas: log10 ratio {mean:.3f} +- {sd:.3f} (sd); median ratio {10 ** allr[len(allr) // 2]:.3g}")
    pm = sorted(r[11] for r in rows)
    pm2 = sorted(r[12] for r in rows)
    t0m = sorted(r[9] for r in rows)
    print(f"the model's own exponent: at tau = 100 median {pm[len(pm) // 2]:.2f} ({pm[0]:.2f} - {pm[-1]:.2f}), at 1000 "
          f"{pm2[len(pm2) // 2]:.2f} ({pm2[0]:.2f} - {pm2[-1]:.2f}); the slowest rattler's t0: median "
          f"{t0m[len(t0m) // 2]:.3g} ({t0m[0]:.3g} - {t0m[-1]:.3g})")
    jac = sorted(j for j in jaccards if j == j)
    print(f"the rattler set between windows (Jaccard index, each replica's mean): median {jac[len(jac) // 2]:.5f}, "
          f"lowest {jac[0]:.4f} ({len(jac)} replicas): rattlers keep their identity")
    xs, ys = [math.log(r[7]) for r in rows], [math.log(r[6]) for r in rows]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    sxx, syy = sum((x - mx) ** 2 for x in xs), sum((y - my) ** 2 for y in ys)
    print(f"ln measured against ln predicted: r = {sxy / math.sqrt(sxx * syy):.3f}, slope {sxy / sxx:.3f} "
          f"+- {math.sqrt((syy / sxx - (sxy / sxx) ** 2) / (len(xs) - 2)):.3f}")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for g in sorted(groups):
        xs = [r[7] for r in rows if r[0] == g]
        ys = [r[6] for r in rows if r[0] == g]
        ax[0].loglog(xs, ys, "o", ms=4, label=g)
    lo = min(min(r[6], r[7]) for r in rows) / 2
    hi = max(max(r[6], r[7]) for r in rows) * 2
    ax[0].loglog([lo, hi], [lo, hi], "k-", lw=0.8, label="measured = predicted")
    ax[0].set_xlabel("predicted tail: sum 8 m l_i^2 / (1 - e^2)^2 (rigid cages)")
    ax[0].set_ylabel(f"measured: median K_rattlers tau^2, tau >= {TAIL_FROM:g}")
    ax[0].legend(fontsize=6)
    for (g, name), c in sorted(curves.items()):
        if g.startswith("campaign/paper") or g in ("screen/kn-63", "screen/baseline"):
            ax[1].loglog([t for t, _ in c], [r for _, r in c], lw=0.7, label=f"{g} {name}")
    ax[1].axhline(1.0, color="k", lw=0.8)
    ax[1].axhline(soft_means[(50, 1)], color="k", lw=0.8, ls="--")
    ax[1].text(12, soft_means[(50, 1)] * 1.1, "toy: soft cage (k 50, eta 1)", fontsize=6)
    ax[1].axhline(free, color="k", lw=0.8, ls=":")
    ax[1].text(12, free * 1.1, "a free cage grain", fontsize=6)
    ax[0].loglog([lo, hi], [lo * free, hi * free], "k:", lw=0.8, label="a free cage grain")
    ax[1].set_xlabel("tau")
    ax[1].set_ylabel("K_rattlers measured / predicted (bin by bin)")
    ax[1].legend(fontsize=4, ncol=2)
    fig.tight_layout()
    tmp = os.path.join(out, "fig_cage_model.png.partial")
    fig.savefig(tmp, dpi=130, format="png")
    os.replace(tmp, os.path.join(out, "fig_cage_model.png"))
    print(f"wrote {out}/cage_model.tsv, {out}/fig_cage_model.png")


if __name__ == "__main__":
    main()
