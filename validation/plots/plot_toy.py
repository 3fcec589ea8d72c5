#!/usr/bin/python3
"""Toy-model figures (docs/analysis.md): runs `granref toy` and plots.

    /usr/bin/python3 validation/plots/plot_toy.py build/release/reference/granref docs/figures

fig_toy_1d.png      1D: the rattler's energy after each collision against the
                    exact K_n = K_0 / (1 + t_n/t_0)^2 (t_n: flight time)
fig_toy_eps.png     3D rigid cage, eps = 0, 0.25, 0.5: K(t) with the fitted
                    decay A (1 + t/t0)^-psi, psi against 2/(1+2 eps) in the legend
fig_toy_soft.png    soft cage (tethered neighbours) against the rigid cage
"""
import json
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def table(path):
    lines = open(path).read().splitlines()
    header = [l for l in lines if l.startswith("#")][-1].lstrip("# ").split("\t")
    a = np.array([[float(x) for x in l.split("\t")] for l in lines if l and not l.startswith("#")])
    return {n: a[:, k] for k, n in enumerate(header)}


def toy(binary, work, name, *args):
    out = os.path.join(work, name)
    subprocess.run([binary, "toy", "-o", out, *args], check=True, stdout=subprocess.DEVNULL)
    return table(os.path.join(out, "toy.bins.tsv")), table(os.path.join(out, "toy.collisions.tsv")), \
        json.load(open(os.path.join(out, "toy.json")))


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.savefig(path + ".partial.png", dpi=110, bbox_inches="tight")
    os.replace(path + ".partial.png", path)
    plt.close(fig)
    print("wrote", path)


def main(binary, out):
    os.makedirs(out, exist_ok=True)
    work = tempfile.mkdtemp(prefix="granref-toy-")
    # 1D.
    _, c, j = toy(binary, work, "1d", "--dimension", "1", "--gap", "0.2", "--t-max", "400",
                  "--steps-per-contact", "1000")
    e, gap, tc = j["spec"]["e"], j["spec"]["gap"], j["t_c"]
    K0, T0 = c["K_after"][0], c["t_end"][0]
    n = np.arange(len(c["K_after"]))
    flight = c["t_end"] - T0 - n * tc
    t0 = e * gap / ((1 - e) * np.sqrt(2 * K0))
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.loglog(flight[1:] + t0, c["K_after"][1:], "o", ms=4, label="granref, 1000 steps per contact")
    x = np.logspace(np.log10(t0), np.log10(flight[-1] + t0), 100)
    ax.loglog(x, K0 / (x / t0) ** 2, "k-", lw=0.8, label="K_0 / (1 + t_n/t_0)^2, t_0 = e l / ((1-e) v_0)")
    ax.set_xlabel("t_0 + t_n (flight time since collision 0)"); ax.set_ylabel("K_n")
    ax.set_title("Toy model, 1D: e = %g, free travel %g" % (e, gap), fontsize=9)
    ax.legend(fontsize=7)
    save(fig, out, "fig_toy_1d.png")
    # 3D, imposed eps.
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k, eps in enumerate(["0", "0.25", "0.5"]):
        b, _, j = toy(binary, work, "eps" + eps, "--eps", eps, "--t-max", "20000", "--steps-per-contact", "20")
        d = j["decay"]
        ax.loglog(b["t_mean"], b["K"], ".", color="C%d" % k, ms=3)
        ax.loglog(b["t_mean"], d["A"] * (1 + b["t_mean"] / d["t0"]) ** -d["psi"], "-", color="C%d" % k, lw=0.8,
                  label="eps = %s: psi = %.3f (2/(1+2 eps) = %.3f); rate ~ K^%.2f" % (
                      eps, j["psi"], j["psi_expected"], j["collision_rate_exponent"]))
    ax.set_xlabel("t"); ax.set_ylabel("K of the rattler"); ax.legend(fontsize=7)
    ax.set_title("Toy model, 3D rigid FCC cage (free travel 0.05, one seed each)", fontsize=9)
    save(fig, out, "fig_toy_eps.png")
    # Soft cage.
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for k, (name, args) in enumerate([("rigid", []), ("soft", ["--soft", "--k-tether", "50", "--eta-tether", "1"])]):
        b, _, j = toy(binary, work, name, "--t-max", "10000", "--steps-per-contact", "20", *args)
        ax.loglog(b["t_mean"], b["K"], ".", color="C%d" % k, ms=3,
                  label="%s cage: psi = %.3f, measured eps = %.3f -> 2/(1+2 eps) = %.3f" % (
                      name, j["psi"], j["epsilon_measured"], 2 / (1 + 2 * j["epsilon_measured"])))
    ax.set_xlabel("t"); ax.set_ylabel("K of the rattler"); ax.legend(fontsize=7)
    ax.set_title("Toy model: rigid and tethered (k = 50, eta = 1) cage", fontsize=9)
    save(fig, out, "fig_toy_soft.png")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
