#!/usr/bin/python3
"""The Chung-Ooi tests' figures (docs/validation-of-other-codes.md "The
Chung-Ooi tests"), one per test, from the points each case writes.

    plot.py OUT_DIR CODE=VALIDATE_DIR [CODE=VALIDATE_DIR ...]

VALIDATE_DIR is a `granref validate -o` folder; its work/chung_ooi_N/points.tsv
(material, x_name, x, quantity, reference, closed_form, measured) give, per
test, the quantity against the incident angle, the tangential speed or the
spin as the paper draws them: the law's answer in continuous time (granref's
reference engine at dt/16, a line), rigid-body sliding's closed form where
the contact slides throughout (dashed), and each code's points. Tests 1 and
2 (Hertz's closed forms) are drawn as each code's measured / expected; test 3
as the restitution realised against the one asked for.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TITLES = {
    1: "Test 1: two identical spheres head-on, 10 m/s each (elastic)",
    2: "Test 2: a sphere on a rigid plane, 0.2 m/s (elastic)",
    3: "Test 3: a sphere on a plane, 3.9 m/s, Tsuji's dashpot",
    4: "Test 4: oblique impacts on a plane, |v| = 3.9 m/s",
    5: "Test 5: oblique impacts on a plane, v_n = 5 m/s",
    6: "Test 6: a spinning sphere on a plane, v_n = 0.2 m/s",
    7: "Test 7: two identical spheres with the same spin, 0.2 m/s each",
    8: "Test 8: a spinning sphere onto a larger one at rest, 0.2 m/s",
}
X_LABEL = {"angle_deg": "incident angle from the normal (degrees)", "v_t": "incident tangential speed v_t (m/s)",
           "w": "initial spin w (rad/s)", "e_input": "restitution asked for (Tsuji's e)", "v": "impact speed"}
SCALE = {4: 3.9, 5: 5.0, 6: 0.2, 7: 0.2, 8: 0.2}  # the checks' speed scale: quantities are drawn over it
MARKERS = ["o", "s", "^", "D", "v"]


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader((l for l in f if not l.startswith("#")), delimiter="\t")]
    return [dict(material=r[0], x_name=r[1], x=float(r[2]), quantity=r[3], reference=float(r[4]),
                 closed=float(r[5]), measured=float(r[6])) for r in rows]


def normal_ratios(test, codes, out):
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    labels = []
    for k, (code, rows) in enumerate(codes):
        xs, ys = [], []
        for r in rows:
            label = f"{r['quantity']}\n{r['material']}"
            if label not in labels:
                labels.append(label)
            xs.append(labels.index(label) + 0.15 * (k - (len(codes) - 1) / 2))
            ys.append(r["measured"] / r["reference"] - 1.0)
        ax.plot(xs, ys, MARKERS[k % len(MARKERS)], label=code, ms=6, mfc="none")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("measured / expected - 1")
    ax.set_title(TITLES[test] + "\nexpected: Hertz's closed forms (corrected for e = 1's residual dashpot)",
                 fontsize=9)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(0, 0))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def restitution(test, codes, out):
    fig, ax = plt.subplots(figsize=(5.2, 4.0))
    ref = sorted({(r["x"], r["reference"]) for _, rows in codes for r in rows})
    ax.plot([x for x, _ in ref], [y for _, y in ref], "-", color="0.4", label="the law (damped Hertzian collision)")
    ax.plot([0, 1], [0, 1], ":", color="k", lw=0.8, label="e asked for")
    for k, (code, rows) in enumerate(codes):
        for m, mat in enumerate(sorted({r["material"] for r in rows})):
            pts = [(r["x"], r["measured"]) for r in rows if r["material"] == mat]
            ax.plot(*zip(*pts), MARKERS[(2 * k + m) % len(MARKERS)], mfc="none", label=f"{code}, {mat}")
    ax.set_xlabel(X_LABEL["e_input"])
    ax.set_ylabel("restitution realised")
    ax.set_title(TITLES[test], fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def oblique(test, codes, out):
    quantities = ["v_t", "R w"]
    materials = sorted({r["material"] for _, rows in codes for r in rows})
    fig, axes = plt.subplots(len(quantities), len(materials), figsize=(4.2 * len(materials), 3.3 * len(quantities)),
                             squeeze=False)
    scale = SCALE[test]
    for i, q in enumerate(quantities):
        for j, mat in enumerate(materials):
            ax = axes[i][j]
            rows0 = sorted((r for r in codes[0][1] if r["quantity"] == q and r["material"] == mat), key=lambda r: r["x"])
            xs = [r["x"] for r in rows0]
            ax.plot(xs, [r["reference"] / scale for r in rows0], "-", color="0.4", label="the law (reference engine, dt/16)")
            sl = [(r["x"], r["closed"] / scale) for r in rows0 if math.isfinite(r["closed"])]
            if sl:
                ax.plot(*zip(*sl), "--", color="tab:red", lw=1, label="rigid-body sliding")
            for k, (code, rows) in enumerate(codes):
                pts = sorted((r["x"], r["measured"] / scale) for r in rows if r["quantity"] == q and r["material"] == mat)
                ax.plot(*zip(*pts), MARKERS[k % len(MARKERS)], mfc="none", label=code)
            ax.set_xlabel(X_LABEL[rows0[0]["x_name"]])
            ax.set_ylabel(f"{q} after / {scale} m/s")
            if rows0[0]["x_name"] in ("v_t", "w"):
                ax.set_xscale("log")
            ax.set_title(mat, fontsize=9)
            if i == 0 and j == 0:
                ax.legend(fontsize=7)
    fig.suptitle(TITLES[test], fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out_dir = argv[1]
    os.makedirs(out_dir, exist_ok=True)
    runs = [a.split("=", 1) for a in argv[2:]]
    for test in range(1, 9):
        codes = []
        for code, folder in runs:
            path = os.path.join(folder, "work", f"chung_ooi_{test}", "points.tsv")
            if not os.path.exists(path):
                sys.exit(f"{path}: no points (run granref validate --code {code} -o {folder})")
            codes.append((code, read(path)))
        out = os.path.join(out_dir, f"test{test}.png")
        if test in (1, 2):
            normal_ratios(test, codes, out)
        elif test == 3:
            restitution(test, codes, out)
        else:
            oblique(test, codes, out)
        print("wrote", out)


if __name__ == "__main__":
    main(sys.argv)
