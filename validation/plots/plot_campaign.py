#!/usr/bin/python3
"""Figures of a granref campaign folder: the analogues of the paper's Figs. 1-7.

    /usr/bin/python3 validation/plots/plot_campaign.py RESULTS_DIR

Reads RESULTS_DIR/manifest.json, RESULTS_DIR/analysis.json (written by
`granref analyze RESULTS_DIR`) and RESULTS_DIR/replicas/<id>.bins.tsv; writes
RESULTS_DIR/figures/fig1..fig7*.png. A figure whose data the campaign lacks
(e.g. no Q sweep) is skipped with a message.
"""
import json
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_bins(path):
    with open(path) as f:
        lines = f.read().splitlines()
    header = [l for l in lines if l.startswith("#")][-1].lstrip("# ").split("\t")
    rows = [[float(x) for x in l.split("\t")] for l in lines if l and not l.startswith("#")]
    a = np.array(rows) if rows else np.zeros((0, len(header)))
    return {name: a[:, k] for k, name in enumerate(header)}


def eq1(tau, A, psi1, psi2, tau_c):
    return A * tau ** -psi1 * (tau / tau_c + 1) ** (psi1 - psi2)


def main(root):
    manifest = json.load(open(os.path.join(root, "manifest.json")))
    summary = json.load(open(os.path.join(root, "analysis.json")))
    out = os.path.join(root, "figures")
    os.makedirs(out, exist_ok=True)
    fits = {r["id"]: r for r in summary.get("replicas", [])}
    bins = {}
    for rid, m in manifest["replicas"].items():
        if m.get("status") == "done":
            bins[rid] = read_bins(os.path.join(root, "replicas", rid + ".bins.tsv"))
    written = []

    def save(fig, name):
        path = os.path.join(out, name)
        fig.savefig(path + ".partial.png", dpi=120, bbox_inches="tight")
        os.replace(path + ".partial.png", path)  # atomic
        plt.close(fig)
        written.append(path)

    def value(name, v, se):
        """name=v, or 'name not determined' when its standard error exceeds it."""
        return "%s not determined" % name if se is not None and abs(se) > abs(v) else "%s=%.3g" % (name, v)

    def label(rid):
        f = fits.get(rid, {})
        if "eq1" not in f:
            return rid + " (not fitted)"
        e = f["eq1"]
        return "%s: %s %s %s" % (rid, value("psi1", e["psi1"], e.get("se_psi1")), value("psi2", e["psi2"], e.get("se_psi2")),
                                 value("tau_c", e["tau_c"], e.get("se_tau_c")))

    def fitted_line(ax, rid, tau, color):
        f = fits.get(rid, {})
        if "eq1" in f:
            e = f["eq1"]
            ax.plot(tau, eq1(tau, e["A"], e["psi1"], e["psi2"], e["tau_c"]), "-", color=color, lw=0.8)

    # Figs. 1-2: replicas of one slip at several delta, against t - t_c and against tau.
    by_slip = {}
    for rid, m in manifest["replicas"].items():
        if rid in bins and m["Q"] == 1.0:
            by_slip.setdefault(m["slip"], []).append(rid)
    multi = [s for s, ids in by_slip.items() if len(ids) >= 2]
    if multi:
        slip = multi[0]
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for k, rid in enumerate(sorted(by_slip[slip], key=lambda r: manifest["replicas"][r]["delta"])):
            b, d = bins[rid], manifest["replicas"][rid]["delta"]
            c = "C%d" % k
            axes[0].loglog(b["tau_mean"] - d, b["K"], ".", color=c, label="delta = %g" % d)
            axes[1].loglog(b["tau_mean"], b["K"], ".", color=c, label=label(rid))
            fitted_line(axes[1], rid, b["tau_mean"], c)
        axes[0].set_xlabel("t - t_c"); axes[1].set_xlabel("tau = t - t_s")
        for ax in axes:
            ax.set_ylabel("K"); ax.legend(fontsize=7)
        axes[0].set_title("Fig. 1: replicas of slip %d against t - t_c" % slip)
        axes[1].set_title("Fig. 2: ... and against tau")
        save(fig, "fig1_fig2_delta.png")
    else:
        print("figs. 1-2 skipped: no slip with replicas at two or more delta")

    # Fig. 3: rattlers against backbone for the first fitted replica.
    first = next((r for r in bins if fits.get(r, {}).get("used")), next(iter(bins), None))
    if first:
        b = bins[first]
        if "n_coll" not in b:  # bins written before collisions were counted
            b["n_coll"] = np.full_like(b["K"], np.nan)
        fig, ax = plt.subplots(figsize=(6, 4.2))
        ax.loglog(b["tau_mean"], b["K"], "k.", label="all grains")
        ax.loglog(b["tau_mean"], b["K_rattlers"], "r.", label="rattlers")
        ax.loglog(b["tau_mean"], b["K_backbone"], "b.", label="backbone")
        fitted_line(ax, first, b["tau_mean"], "k")
        ax.set_xlabel("tau"); ax.set_ylabel("K"); ax.legend(fontsize=8)
        ax.set_title("Fig. 3: %s" % label(first), fontsize=8)
        save(fig, "fig3_rattlers_backbone.png")

        # Fig. 4: loss over dtau against K, and per collision, before/after tau_c.
        f = fits.get(first, {})
        joint_tc = dict(zip(summary.get("joint", {}).get("replicas", []), summary.get("joint", {}).get("tau_c", [])))
        tc = f.get("eq1", {}).get("tau_c", joint_tc.get(first, np.inf))
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        ok = (b["dK"] < 0) & (b["K_dK"] > 0)
        for ax, per_coll in ((axes[0], False), (axes[1], True)):
            loss = -b["dK"] / (b["n_coll"] if per_coll else 1.0)
            sel = ok & (b["n_coll"] > 0) if per_coll else ok
            for before, c in ((True, "C0"), (False, "C3")):
                s = sel & ((b["tau_mean"] < tc) if before else (b["tau_mean"] >= tc))
                key = "per_collision" if per_coll else "per_interval"
                d = f.get("dissipation", {}).get(key, {}).get("before_tau_c" if before else "after_tau_c")
                lab = ("tau < tau_c" if before else "tau > tau_c") + (
                    ": slope %.2f, eps %.2f" % (d["slope"], d["epsilon"]) if d else "")
                ax.loglog(b["K_dK"][s], loss[s], "o", color=c, ms=3, label=lab)
            ax.set_xlabel("K(tau)")
            ax.set_ylabel("-Delta K per collision" if per_coll else "-Delta K over dtau")
            ax.legend(fontsize=8)
        axes[0].set_title("Fig. 4: loss over a fixed dtau (~K^(3/2+eps))", fontsize=9)
        axes[1].set_title("per collision (~K^(1+eps))", fontsize=9)
        save(fig, "fig4_loss.png")

    # Fig. 5: across slips, raw and collapsed with alpha derived.
    coll = summary.get("collapse", {}).get("across_slips")
    if coll and "error" not in coll and "tau_c_not_determined" not in coll:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        a = coll["alpha_derived"]
        j = summary["joint"]
        # tau_c and A of each curve from the joint fit (as the collapse used them).
        joint = {rid: (A, tc) for rid, A, tc in zip(j["replicas"], j["A"], j["tau_c"])}
        for k, rid in enumerate(coll["replicas"]):
            b, (A, tc) = bins[rid], joint[rid]
            c = "C%d" % (k % 10)
            axes[0].loglog(b["tau_mean"], b["K"], ".", color=c, ms=3, label=label(rid))
            axes[1].loglog(b["tau_mean"] / tc, tc ** a * b["K"], ".", color=c, ms=3)
        x = np.logspace(-3, 2, 100)
        axes[1].loglog(x, x ** -j["psi1"] * (x + 1) ** (j["psi1"] - j["psi2"]) * np.median(
            [joint[r][0] * joint[r][1] ** (a - j["psi1"]) for r in coll["replicas"]]), "k-",
            label="G(x), joint %s %s%s" % (value("psi1", j["psi1"], j.get("se_psi1")), value("psi2", j["psi2"], j.get("se_psi2")),
                                           "" if j.get("converged", True) else " (fit did not converge)"))
        axes[0].set_xlabel("tau"); axes[0].set_ylabel("K"); axes[0].legend(fontsize=6)
        axes[1].set_xlabel("tau / tau_c"); axes[1].set_ylabel("tau_c^alpha K"); axes[1].legend(fontsize=7)
        axes[1].set_title("Fig. 5: alpha = %.3f, quality %.3g (fitted alpha %.3f: %.3g)" % (
            a, coll["quality_alpha_derived"], coll["alpha_fitted"], coll["quality_alpha_fitted"]), fontsize=8)
        save(fig, "fig5_collapse_slips.png")
    elif coll and "tau_c_not_determined" in coll and "error" not in coll:
        # Eq. 2 not testable (no tau_c set by the data): the raw curves and the power law they share.
        fig, ax = plt.subplots(figsize=(6, 4.2))
        pl = coll["power_law"]
        for k, (rid, B) in enumerate(zip(coll["replicas"], pl["B"])):
            b, c = bins[rid], "C%d" % (k % 10)
            ax.loglog(b["tau_mean"], b["K"], ".", color=c, ms=3, label=label(rid))
            t = np.logspace(np.log10(max(fits[rid]["tau_fit_from"], b["tau_mean"][b["tau_mean"] > 0].min())),
                            np.log10(b["tau_mean"].max()), 50)  # over the fitted bins
            ax.loglog(t, B * t ** -pl["psi"], "-", color=c, lw=0.8)
        ax.set_xlabel("tau"); ax.set_ylabel("K"); ax.legend(fontsize=6)
        ax.set_title("Fig. 5: tau_c not determined, Eq. 2 not tested; shared K ~ tau^-%.3f +- %.3f" % (
            pl["psi"], pl["se_psi"]), fontsize=8)
        save(fig, "fig5_collapse_slips.png")
    else:
        print("fig. 5 skipped: no collapse across slips in analysis.json")

    # Figs. 6-7: a Q sweep: K and sigma(U) against tau.
    sweeps = summary.get("collapse", {}).get("across_Q", [])
    if sweeps:
        sw = sweeps[0]
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for k, rid in enumerate(sorted(sw["replicas"], key=lambda r: manifest["replicas"][r]["Q"])):
            b, c = bins[rid], "C%d" % (k % 10)
            q = manifest["replicas"][rid]["Q"]
            axes[0].loglog(b["tau_mean"], b["K"], ".", color=c, ms=3, label="Q = %g; %s" % (q, label(rid).split(": ")[-1]))
            fitted_line(axes[0], rid, b["tau_mean"], c)
            s = np.isfinite(b["sigma_U"]) & (b["sigma_U"] > 0)
            axes[1].loglog(b["tau_mean"][s], b["sigma_U"][s], ".", color=c, ms=3, label="Q = %g" % q)
        axes[0].set_xlabel("tau"); axes[0].set_ylabel("K"); axes[0].legend(fontsize=6)
        axes[1].set_xlabel("tau"); axes[1].set_ylabel("sigma(U), t_ave = 10"); axes[1].legend(fontsize=7)
        axes[0].set_title("Fig. 6: slip %d, delta %g, rescaled by Q" % (sw["slip"], sw["delta"]), fontsize=9)
        axes[1].set_title("Fig. 7: backbone energy fluctuations", fontsize=9)
        save(fig, "fig6_fig7_Q.png")
    else:
        print("figs. 6-7 skipped: no replicas of one slip and delta at two or more Q")

    # The running exponents psi = -d ln X / d ln tau over the Q = 1 replicas
    # (analysis.json): the total K, the rattlers' and the backbone's K, and
    # sigma_U; the backbone's and sigma_U's crossovers marked.
    curves = [("running_exponent", "K (total)", "k"), ("rattlers_running_exponent", "K rattlers", "tab:blue"),
              ("backbone_crossover", "K backbone", "tab:red"), ("sigma_U_crossover", "sigma_U", "tab:green")]
    have = [(summary[k], lab, c) for k, lab, c in curves if k in summary and summary[k]["running_exponent"]["tau"]]
    if have:
        fig, ax = plt.subplots(figsize=(6, 4))
        for entry, lab, c in have:
            r = entry["running_exponent"]
            tau, psi, se = (np.array(r[k], dtype=float) for k in ("tau", "psi", "se"))
            ax.plot(tau, psi, "-o", ms=3, color=c, label=lab)
            ax.fill_between(tau, psi - se, psi + se, color=c, alpha=0.15)
            if lab in ("K backbone", "sigma_U") and entry["tau_x"] is not None:
                ax.axvline(entry["tau_x"], color=c, ls=":", lw=1)
        ax.axhline(1.3, color="gray", ls="--", lw=0.8)
        ax.axhline(1.8, color="gray", ls="--", lw=0.8)
        ax.axvline(7000, color="gray", ls="-.", lw=0.8, label="paper's tau_c ~ 7000")
        ax.set_xscale("log"); ax.set_xlabel("tau"); ax.set_ylabel("psi = -d ln X / d ln tau (half a decade)")
        ax.set_title("running exponents over %d Q = 1 replicas (delta %g); dotted: tau_b, tau_sigma"
                     % (len(summary["running_exponent"].get("replicas", [])), summary["running_exponent"].get("delta", 0)),
                     fontsize=8)
        ax.set_ylim(-1, 5); ax.legend(fontsize=7)
        save(fig, "fig3b_running_exponents.png")
    else:
        print("running exponents skipped: no Q = 1 replicas covering the windows")

    for p in written:
        print("wrote", p)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
