#!/usr/bin/python3
"""Work-precision charts and tables of docs/accuracy.md, from the JSON that
validation/accuracy/work_precision writes.

    /usr/bin/python3 validation/plots/plot_accuracy.py docs/data/accuracy.json docs/figures

fig_accuracy_work_precision.png  error against force evaluations per unit time,
                                 one line per method, one panel per problem
fig_accuracy_dt.png              error against dt with the stated orders drawn
                                 as slopes; the paper's dt marked
Prints the Markdown tables (stability map, single precision, the paper's dt).
"""
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PROBLEMS = [("restitution", "restitution |<e> - e|"),
            ("restitution_clamped", "restitution, clamped"),
            ("packing_energy_drift", "elastic packing: max |dE| / K0 over 10"),
            ("driven_ledger_residual", "driven scene: max |residual| / (D+W) over 50"),
            ("replica_K_deviation", "replica: rms K/K_ref - 1 over 1 after t_c"),
            ("replica_K_chaotic", "replica: max |<K>/<K_ref> - 1|, log bins, t_c+1..t_c+100")]


def points(J, method, prob):
    pts = J["results"][method][prob]
    ok = [p for p in pts if p["error"] is not None and not p["failure"]]
    return ok, [p for p in pts if p["failure"]]


def main(path, outdir):
    J = json.load(open(path))
    names = [m["name"] for m in J["methods"]]
    colors = dict(zip(names, plt.cm.tab10(np.arange(len(names)))))
    os.makedirs(outdir, exist_ok=True)
    fig, axes = plt.subplots(2, 4, figsize=(19, 9))
    for ax, (prob, title) in zip(axes.flat, PROBLEMS):
        for m in names:
            ok, _ = points(J, m, prob)
            if not ok:
                continue
            x = [p["evals_per_time"] for p in ok]
            y = [max(p["error"], 1e-17) for p in ok]
            ax.loglog(x, y, "o-", color=colors[m], label=m, ms=4)
            paper = [p for p in ok if abs(p["dt"] - J["dt_paper"]) < 1e-12 and m != "dopri5"]
            for p in paper:
                ax.loglog([p["evals_per_time"]], [max(p["error"], 1e-17)], "k*", ms=10)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("force evaluations per unit time")
        ax.set_ylabel("error")
    axes.flat[0].legend(fontsize=7)
    ax = axes.flat[6]
    axes.flat[7].axis("off")
    for m in names:
        ok, _ = points(J, m, "driven_ledger_residual")
        if ok:
            ax.loglog([p["wall_per_time"] for p in ok], [p["error"] for p in ok], "o-", color=colors[m], ms=4, label=m)
    ax.set_title("driven scene: error against wall seconds per unit time", fontsize=9)
    ax.set_xlabel("wall s per unit simulated time")
    fig.suptitle("work-precision (star: the paper's dt = 5e-3 = t_c/14)")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "fig_accuracy_work_precision.png"), dpi=90)

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    for ax, prob in zip(axes, ["restitution", "packing_energy_drift", "driven_ledger_residual"]):
        for m in names:
            if m == "dopri5":
                continue
            ok, _ = points(J, m, prob)
            if ok:
                ax.loglog([p["dt"] for p in ok], [max(p["error"], 1e-17) for p in ok], "o-", color=colors[m], ms=4, label=m)
        dts = np.array([1.25e-3, 1e-2])
        for order, ls in [(1, ":"), (2, "--"), (4, "-.")]:
            ax.loglog(dts, 1e-3 * (dts / 5e-3) ** order, "k" + ls, lw=0.8, label=f"slope {order}")
        ax.axvline(J["dt_paper"], color="grey", lw=0.8)
        ax.set_title(dict(PROBLEMS)[prob], fontsize=9)
        ax.set_xlabel("dt (grey: the paper's 5e-3)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "fig_accuracy_dt.png"), dpi=90)

    print("| method | contact | e | stable up to dt/t_c | fails from | first failure | guard fires from dt/t_c |")
    print("|---|---|---|---|---|---|---|")
    for s in J["stability"]:
        fails = "-" if s["fails_from"] is None else f"{s['fails_from']:.3f}"
        if s["contact"] == "dense packing":
            print(f"| {s['method']} | {s['contact']} | {s['e']} | {s['stable_up_to']:.3f} | {fails} | "
                  f"{s['guard_message'][:90]} | {fails} |")
            continue
        guard = "-" if s.get("guard_fires_from") is None else f"{s['guard_fires_from']:.3f}"
        print(f"| {s['method']} | {s['contact']} | {s['e']} | {s['stable_up_to']:.3f} | {fails} | "
              f"{s['failure'][:70]} | {guard} |")
    print()
    print("| x0 (d) | v (d per time) | K(T)/K(0) double | float | path speed / v double | float |")
    print("|---|---|---|---|---|---|")
    for p in J["precision"]:
        print(f"| {p['x0']} | {p['v']:g} | {p['K_ratio_double']:.4f} | {p['K_ratio_float']:.4f} | "
              f"{p['path_speed_double']:.4f} | {p['path_speed_float']:.4f} |")
    print()
    print("| method | knob | " + " | ".join(p for p, _ in PROBLEMS) + " | evals per unit time | wall s per unit time (driven) |")
    print("|---|---|" + "---|" * (len(PROBLEMS) + 2))
    for m in names:
        rows = J["results"][m]
        for k in range(len(rows["restitution"])):
            cells = []
            for prob, _ in PROBLEMS:
                p = rows[prob][k]
                cells.append("FAIL" if p["failure"] else f"{p['error']:.2e}")
            p0 = rows["driven_ledger_residual"][k]
            print(f"| {m} | {p0['knob']:g} | " + " | ".join(cells) + f" | {p0['evals_per_time']:.0f} | {p0['wall_per_time']:.4f} |")
    print(f"\nstudy wall time: {J['wall_seconds']:.0f} s")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
