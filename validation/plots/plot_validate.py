#!/usr/bin/python3
"""Figures of `granref validate` reports, one panel per kind of case, every
code side by side (docs/validation-of-other-codes.md).

    /usr/bin/python3 validation/plots/plot_validate.py OUT.png REPORT.json [REPORT.json ...]

Left: the restitution of each normal impact (grain-grain, grain-wall) against
e = 0.88 and its tolerance band. Right: the deviation of each code from
granref's reference engine in the force-by-force cases (packing at one state
and after 40 steps; oblique impacts, sliding and sticking), on a log scale beside the round-off
tolerance. Third: homogeneous cooling, T / T_Haff at one and two Haff times.
Fourth: the short driven stick-slip run, its onset friction and slip rate
over the reference engine's, the bars the case's tolerance.
"""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def short(q):
    return q.replace(", max deviation / max |value|", "").replace(", max deviation / d", "").replace(
        "dv_n, dv_t, dw vs velocity Verlet at ", "").replace("v_n, v_t, R w after vs velocity Verlet at ", "")


def main(out, reports):
    docs = [json.load(open(r)) for r in reports]
    fig, (a, b, c3, c4) = plt.subplots(1, 4, figsize=(19, 4.6), gridspec_kw={"width_ratios": [1.1, 1.4, 0.6, 0.6]})
    markers = {"granref": "o", "lammps": "s", "liggghts": "^"}
    for k, doc in enumerate(docs):
        code = doc["code"]
        for case in doc["cases"]:
            if not case["name"].startswith("normal_impact") or "error" in case:
                continue
            wall = case["name"].endswith("wall")
            pts = [(float(c["quantity"].split("= ")[1]), c["measured"], c["tolerance"]) for c in case["checks"]
                   if "vs velocity Verlet" not in c["quantity"]]
            a.plot([p[0] * (1 + 0.08 * k) for p in pts], [p[1] for p in pts], markers.get(code, "x"),
                   color=f"C{k}", mfc="none" if wall else f"C{k}", ms=8,
                   label=f"{code}, {'grain-wall' if wall else 'grain-grain'}")
    # the band: the grain-grain case's own tolerance (2 eta dt / m_eff), as the report states it
    tol_gg = next(c["tolerance"] for d in docs for case in d["cases"] if case["name"] == "normal_impact_grain_grain"
                  for c in case.get("checks", []) if "vs velocity Verlet" not in c["quantity"])
    a.axhline(0.88, color="k", lw=1)
    a.axhspan(0.88 - tol_gg, 0.88 + tol_gg, color="0.9", zorder=0, label="e +- 2 eta dt / m_eff (grain-grain)")
    a.set_xscale("log")
    a.set_xlabel("impact speed v_n (each at another phase of the step)")
    a.set_ylabel("restitution")
    a.set_title("normal impacts, k_n = 1000, dt = 5e-3")
    a.legend(fontsize=7)

    names, labels = [], []
    for doc in docs:
        for case in doc["cases"]:
            oblique = case["name"].startswith("oblique_impact")
            if (oblique or case["name"].startswith("packing")) and "error" not in case:
                for c in case["checks"]:
                    if not oblique or "vs velocity Verlet" in c["quantity"]:
                        key = (case["name"], short(c["quantity"]))
                        if key not in names:
                            names.append(key)
    width = 0.8 / max(1, len(docs))
    for k, doc in enumerate(docs):
        vals = {}
        for case in doc["cases"]:
            for c in case.get("checks", []):
                vals[(case["name"], short(c["quantity"]))] = (max(c["measured"], 1e-17), c["tolerance"])
        xs = [i + k * width for i in range(len(names))]
        b.bar(xs, [vals.get(n, (float("nan"), 0))[0] for n in names], width, color=f"C{k}", label=doc["code"])
    tols = [max(v["tolerance"] for d in docs for cs in d["cases"] for v in cs.get("checks", [])
                if (cs["name"], short(v["quantity"])) == n) for n in names]
    b.plot([i + 0.4 - width / 2 for i in range(len(names))], tols, "k_", ms=20, mew=2, label="tolerance")
    b.set_yscale("log")
    b.set_xticks([i + 0.4 - width / 2 for i in range(len(names))])
    b.set_xticklabels([f"{n[0].replace('_', ' ')}\n{n[1][:22]}" for n in names], rotation=70, fontsize=6)
    b.set_ylabel("deviation from granref's reference engine (relative)")
    b.set_title("against velocity Verlet on granref's reference engine")
    b.text(0.01, 0.01, "bars at 1e-17: no deviation at all", transform=b.transAxes, fontsize=7)
    b.legend(fontsize=7)
    # Homogeneous cooling: T / T_Haff at t0 and 2 t0 per code, with the case's tolerance.
    for k, doc in enumerate(docs):
        for case in doc["cases"]:
            if case["name"] != "homogeneous_cooling" or "error" in case:
                continue
            pts = [(float(c["quantity"].split("= ")[1].split()[0]), c["measured"], c["tolerance"])
                   for c in case["checks"] if c["quantity"].startswith("T / T_Haff")]
            c3.errorbar([p[0] + 0.06 * (k - 1) for p in pts], [p[1] for p in pts], yerr=[p[2] for p in pts],
                        fmt=markers.get(doc["code"], "x"), color=f"C{k}", capsize=4, label=doc["code"])
    c3.axhline(1.0, color="k", lw=1)
    c3.set_xlabel("t / t0 (Haff time, Enskog)")
    c3.set_ylabel("T / T_Haff (bars: the case's tolerance)")
    c3.set_title("homogeneous cooling, phi = 0.02")
    c3.set_xlim(0.5, 2.5)
    c3.legend(fontsize=7)
    # The driven stick-slip run: each statistic over its expected value, with the tolerance as the bar.
    for k, doc in enumerate(docs):
        for case in doc["cases"]:
            if case["name"] != "stick_slip_short" or "error" in case:
                continue
            pts = [(x, c["measured"] / c["expected"], c["tolerance"] / c["expected"])
                   for x, c in enumerate(case["checks"])]
            c4.errorbar([p[0] + 0.08 * (k - 1) for p in pts], [p[1] for p in pts], yerr=[p[2] for p in pts],
                        fmt=markers.get(doc["code"], "x"), color=f"C{k}", capsize=4, label=doc["code"])
    c4.axhline(1.0, color="k", lw=1)
    c4.set_xticks([0, 1])
    c4.set_xticklabels(["F_before / (p Lx Ly)\nmean over slips", "slips of S >= 1 d\nper unit time"], fontsize=7)
    c4.set_xlim(-0.5, 1.5)
    c4.set_ylabel("over the reference engine's (bars: the case's tolerance)")
    c4.set_title("driven stick-slip, t = 6000")
    c4.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2:])
