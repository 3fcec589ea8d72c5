#!/usr/bin/python3
"""The paper's scene against the Coulomb coefficient mu: one driven run per mu.

    /usr/bin/python3 validation/mu-sweep/summarize.py RUNS_DIR OUT.json [FIGURE.png]

RUNS_DIR holds mu-<mu>/ folders written by
`granref run validation/cases/mu-sweep/mu-<mu>.toml -o RUNS_DIR/mu-<mu>`
(or their compact copies: run.json, run.slips.tsv, run.gap.tsv). For each mu:
- macroscopic friction at slip onset: the spring force just before each slip
  over p Lx Ly (mean, standard deviation, count), over the slips after the
  first (the first one starts from the frictionless-like prepared pile);
- gap between the plates: top plate height Z minus the bottom plate's mean
  surface, averaged over the series after the first slip (mean, std);
- solid fraction N (pi d^3 / 6) / (Lx Ly gap);
- slips per unit time after the first slip, and slip sizes S (median, 10%
  and 90% quantiles, largest, share below 0.1 d).
"""
import json
import math
import os
import statistics
import sys


def read_tsv(path):
    cols, rows = None, []
    for line in open(path):
        if line.startswith("# ") and "\t" in line:
            cols = line[2:].rstrip("\n").split("\t")
        elif line.startswith("#") or not line.strip():
            continue
        else:
            rows.append(dict(zip(cols, (float(x) for x in line.split("\t")))))
    return rows


def quantile(xs, q):
    xs = sorted(xs)
    if not xs:
        return float("nan")
    k = q * (len(xs) - 1)
    lo, hi = math.floor(k), math.ceil(k)
    return xs[lo] + (xs[hi] - xs[lo]) * (k - lo)


def summarize(folder):
    run = json.load(open(os.path.join(folder, "run.json")))
    P = run["parameters"]
    sc = P["scene"]
    pLxLy = sc["pressure"] * sc["Lx"] * sc["Ly"]
    slips = read_tsv(os.path.join(folder, "run.slips.tsv"))
    gap_file = os.path.join(folder, "run.gap.tsv")
    if os.path.exists(gap_file):
        series = read_tsv(gap_file)
    else:
        series = [{"t": r["t"], "Z": r["Z"]} for r in read_tsv(os.path.join(folder, "run.series.tsv"))]
    bottom = run["prepare"]["Z_top"] - run["prepare"]["gap"]
    t_end = run["outcome"]["t_end"]
    if not slips:
        return {"mu": P["contact"]["mu"], "slips": 0, "t_end": t_end}
    t0 = slips[0]["t_s"]
    later = slips[1:]
    mu_macro = [s["F_before"] / pLxLy for s in later]
    gaps = [r["Z"] - bottom for r in series if r["t"] > t0]
    S = [s["S"] for s in slips]
    gap = statistics.mean(gaps)
    return {
        "mu": P["contact"]["mu"], "t_end": t_end, "slips": len(slips), "first_slip_t_s": t0,
        "first_slip_friction": slips[0]["F_before"] / pLxLy,
        "friction_mean": statistics.mean(mu_macro) if mu_macro else float("nan"),
        "friction_std": statistics.stdev(mu_macro) if len(mu_macro) > 1 else float("nan"),
        "friction_n": len(mu_macro),
        "gap_mean": gap, "gap_std": statistics.stdev(gaps) if len(gaps) > 1 else float("nan"),
        "solid_fraction": sc["N"] * math.pi * sc["d"] ** 3 / 6 / (sc["Lx"] * sc["Ly"] * gap),
        "slip_rate": len(later) / (t_end - t0) if t_end > t0 else float("nan"),
        "S_median": statistics.median(S), "S_q10": quantile(S, 0.1), "S_q90": quantile(S, 0.9), "S_max": max(S),
        "S_share_below_0.1": sum(s < 0.1 for s in S) / len(S),
        "sizes": S,
    }


def main(runs, out, figure=None):
    rows = []
    for name in sorted(os.listdir(runs)):
        f = os.path.join(runs, name)
        if name.startswith("mu-") and os.path.exists(os.path.join(f, "run.json")):
            rows.append(summarize(f))
    rows.sort(key=lambda r: r["mu"])
    print("| mu | slips | friction at onset (after the 1st) | 1st slip | gap | solid fraction | slips / time | S median (10-90%) | S max | S < 0.1 d |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if r["slips"] == 0:
            print(f"| {r['mu']} | 0 in t <= {r['t_end']:.0f} | | | | | | | | |")
            continue
        print(f"| {r['mu']} | {r['slips']} | {r['friction_mean']:.3f} +- {r['friction_std']:.3f} (n = {r['friction_n']}) "
              f"| {r['first_slip_friction']:.3f} | {r['gap_mean']:.2f} +- {r['gap_std']:.2f} | {r['solid_fraction']:.3f} "
              f"| {r['slip_rate']:.2e} | {r['S_median']:.3g} ({r['S_q10']:.2g}-{r['S_q90']:.2g}) | {r['S_max']:.3g} "
              f"| {r['S_share_below_0.1']:.2f} |")
    tmp = out + ".partial"
    with open(tmp, "w") as f:
        json.dump(rows, f, indent=1)
    os.replace(tmp, out)
    if figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
        mus = [r["mu"] for r in rows if r["slips"]]
        ax[0].errorbar(mus, [r["friction_mean"] for r in rows if r["slips"]],
                       yerr=[r["friction_std"] for r in rows if r["slips"]], fmt="o-")
        ax[0].set_xlabel("grain friction mu")
        ax[0].set_ylabel("F_spring / (p Lx Ly) at slip onset")
        ax[1].errorbar(mus, [r["gap_mean"] for r in rows if r["slips"]],
                       yerr=[r["gap_std"] for r in rows if r["slips"]], fmt="o-")
        ax[1].axhline(10, ls=":", c="k", label="paper: Lz ~ 10")
        ax[1].set_xlabel("grain friction mu")
        ax[1].set_ylabel("gap between the plates (d)")
        ax[1].legend()
        for r in rows:
            if r["slips"]:
                s = sorted(r["sizes"], reverse=True)
                ax[2].loglog(s, [(k + 1) / len(s) for k in range(len(s))], ".-", label=f"mu = {r['mu']}")
        ax[2].set_xlabel("slip size S (d)")
        ax[2].set_ylabel("share of slips of size >= S")
        ax[2].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(figure, dpi=110)
        print("wrote", figure)
    print("wrote", out)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
