#!/usr/bin/python3
"""The early-regime screen's table and running-exponent figure
(docs/validation.md "What gives the early regime"), from analysed copies of
the committed variants (validation/screen/regenerate.sh makes them).

    /usr/bin/python3 validation/screen/report.py WORK_DIR [FIGURE.png]

(With FIGURE.png also FIGURE_short.png: the replicas of the variants run
to tau = 3000 only, each curve on its own.)

WORK_DIR holds one folder per variant (a campaign folder after `granref
analyze`: manifest.json, analysis.json, driven/, replicas/). A folder named
<variant>+rotation is that variant analysed with K = K + K_rot (`granref
analyze --with-rotation`). Prints the markdown table (one row per variant)
and a JSON summary (WORK_DIR/screen.json); draws psi(tau) per variant.

Per variant, from its three long replicas (tau to 3e4: after its two largest
slips and its first small one) unless said otherwise. A variant run to tau =
3000 only (kn-2e5, kn-2e5-dt14) stands in all its replicas for the long
ones, with psi early from the early window alone
(analysis.json's psi_early_window); it has no late window, so psi late,
tau_x, Eq. 1, the criterion and the distance are "-".
- psi early, late: the mean over those replicas of the power-law exponent on
  [20, 300] and on [3000, 3e4], +- the standard error of that mean;
- tau_x: where the replicas' mean running exponent first crosses midway
  (analysis/running_exponent.hpp), with its error as a factor exp(se ln tau_x);
  "<= 35.5" where psi is past midway already at the first centre (no
  crossing seen: a bound);
- rattlers' psi: the rattlers' K alone on [20, 300] (analysis.json
  rattlers_running_exponent: the mean over the replicas, +- its standard
  error);
- tau_b: the same as tau_x for the backbone's K (analysis.json backbone_crossover:
  faster to slower between its windows [1000, 3000] and [1e4, 3e4]), or "-"
  when the analysis cannot locate it;
- R: how the early K stands to its own tail, K tau^1.8 in the log bin holding
  tau = 20 over the median of K tau^1.8 on the bins from tau = 1000 on (tau
  each bin's mean); Eq. 1 with the paper's exponents gives R = (20 /
  tau_c)^0.5, 0.05 at tau_c = 7000; the median over the long replicas and
  their range;
- cage: the median over the long replicas of their rattlers' median cage free
  volume at the replica's end (d^3; the paper's ~1e-3);
- Eq. 1: how many of the replicas' own fits determine tau_c (converged and
  se(tau_c) < tau_c);
- criterion: how many replicas meet the early-regime criterion (a plateau of
  psi within 1.3 +- 0.15 over half a decade before 3000, a crossover with
  tau_x in [2000, 2e4], psi past 1.6 after it); the variant reproduces the
  early regime when at least 2 do;
- contacts: the share of contacts sliding and near the Coulomb limit
  (|F_t| > 0.9 mu f_n) at tau ~ 30, 300 and 3000 (the log bin holding it,
  mean over replicas);
- K_b / K: the backbone's share of the translational K at tau ~ 300 and 3000;
  K_rot / K at 3000 (rotational over translational kinetic energy);
- slips (driven run): their median size, the share below 0.1 d, the friction
  at onset (spring force before a slip over p Lx Ly, after the first slip)
  and the gap between the plates (validation/mu-sweep/summarize.py);
- jammed: of the small slips (S < 0.1 d), the share whose replica (to tau =
  3000) has no aftershock and whose plate creeps less than CREEP_JAMMED =
  0.01 d over the replica's second half (a tenth of the small-slip size: a
  plate that moves more, with the spring frozen, is flowing however slowly);
  aftershocks in the long replicas, and how many of them creep;
- distance from the criterion: how far the variant is from the early regime,
  in the criterion's own tolerances, over its long replicas that stay
  jammed (no aftershock: an aftershock's K steps up and is no decay):
  |psi early - 1.3| / 0.15, plus the decades from tau_x to [2000, 2e4] (0
  inside), plus (1.6 - psi late) / 0.15 where psi late is below the 1.6 it
  must rise past (0 above); ">=" where tau_x is a bound. "-" with fewer than 2 such replicas (the
  criterion needs 2). The closest variant has the smallest;
- rattlers: the fraction of grains and their share of K at the replicas' end;
- cost: the campaign's measured wall time in core-minutes (the driven run and
  every replica; one worker each, the machine shared with other work).
"""
import json
import math
import os
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "mu-sweep"))
from summarize import read_tsv, summarize  # noqa: E402

LONG_TAU = 30000.0
CREEP_JAMMED = 0.01  # d, over a replica's second half (see "jammed" above)
PROBES = (30.0, 300.0, 3000.0)
PSI1, PSI1_TOLERANCE, TAU_X_RANGE, PSI_LATE_MIN = 1.3, 0.15, (2000.0, 2e4), 1.6  # the criterion (docs/validation.md)
WHAT = {  # the axis each variant moves, as the table's second column
    "baseline": "today's defaults (mu = 0.5, k_n = 1e3, gamma_t = 0, M = 100, roughness 0.5)",
    "kn-4e3": "k_n = 4e3 (dt / 2)", "kn-1.6e4": "k_n = 1.6e4 (dt / 4)",
    "kn-2e5": "k_n = 2e5, Silbert's: driven at dt = 3.5e-4 (t_c/dt = 14), the replica at dt = 5e-5 (t_c/dt = 99); to tau = 3000 only",
    "kn-2e5-dt14": "k_n = 2e5, every step at dt = 3.5e-4 (t_c/dt = 14); to tau = 3000 only",
    "gammat-half": "gamma_t = gamma_n / 2", "gammat-full": "gamma_t = gamma_n",
    "rolling-0.01": "rolling sds, mu_r = 0.01", "rolling-0.1": "rolling sds, mu_r = 0.1",
    "hertz": "Hertzian contacts (model H)", "plate-M10": "top plate M = 10", "plate-M1000": "top plate M = 1000",
    "plate-M10-rough-0.2": "combined: top plate M = 10 and roughness 0.2",
    "rough-0.2": "plate roughness 0.2", "rough-0.95": "plate roughness 0.95", "mu-0.1": "mu = 0.1", "mu-0.3": "mu = 0.3",
    "kn-40": "k_n = 40, softer (overlaps to 0.2 d allowed)", "kn-63": "k_n = 63, softer (overlaps to 0.2 d allowed)",
    "kn-100": "k_n = 100, softer", "kn-160": "k_n = 160, softer", "kn-250": "k_n = 250, softer",
    "kn-400": "k_n = 400, softer", "kn-630": "k_n = 630, softer", "mu-1.0": "mu = 1.0",
    "prep-frictionless": "prepared frictionless, then mu = 0.5",
}


def mean_se(values):
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return None, None
    if len(v) == 1:
        return v[0], None
    return statistics.mean(v), statistics.stdev(v) / math.sqrt(len(v))


def fmt_mse(values, digits=2, kind="f"):
    m, se = mean_se(values)
    if m is None:
        return "-"
    return f"{m:.{digits}{kind}}" if se is None else f"{m:.{digits}{kind}} +- {se:.{digits}{kind}}"


def bin_at(rows, tau):
    for r in rows:
        if r["tau_lo"] <= tau < r["tau_hi"]:
            return r
    return None


def tail_ratio(bins_path, tau_early=20.0, tau_tail=1000.0, psi=1.8):
    """R = K tau^psi in the bin holding tau_early over its median on the bins
    from tau_tail on (see R above); None without both."""
    rows = [r for r in read_tsv(bins_path) if r["K"] > 0]
    early = bin_at(rows, tau_early)
    tail = [r["K"] * r["tau_mean"] ** psi for r in rows if r["tau_lo"] >= tau_tail]
    if early is None or not tail:
        return None
    return early["K"] * early["tau_mean"] ** psi / statistics.median(tail)


def fmt_median_range(values, spec):
    if not values:
        return "-"
    if len(values) == 1:
        return format(values[0], spec)
    return f"{statistics.median(values):{spec}} ({min(values):{spec}}-{max(values):{spec}})"


def variant(folder):
    name = os.path.basename(folder.rstrip("/"))
    manifest = json.load(open(os.path.join(folder, "manifest.json")))
    analysis = json.load(open(os.path.join(folder, "analysis.json")))
    by_id = {r["id"]: r for r in analysis.get("replicas", [])}
    reps = manifest["replicas"]
    long_ids = sorted(k for k, r in reps.items() if (r.get("tau_max") or 0.0) >= LONG_TAU and r.get("status") == "done")
    small = {int(s["index"]): s["S"] for s in read_tsv(os.path.join(folder, "driven", "run.slips.tsv"))}
    short_only = not long_ids  # run to tau = 3000 only: all its replicas stand in
    if short_only:
        long_ids = sorted(k for k, r in reps.items() if r.get("status") == "done")
    out = {"variant": name, "long": long_ids, "short_only": short_only}
    early_key = "psi_early_window" if short_only else "psi_early"  # the early window alone: no late one to pair
    early = [by_id[i]["crossover"][early_key] for i in long_ids if "crossover" in by_id.get(i, {})]
    late = [by_id[i]["crossover"]["psi_late"] for i in long_ids if "crossover" in by_id.get(i, {})]
    out["psi_early"], out["psi_late"] = early, late
    group = analysis.get("running_exponent", {})
    out["tau_x"], out["se_ln_tau_x"] = group.get("tau_x"), group.get("se_ln_tau_x")
    out["tau_x_bound"] = group.get("tau_x_upper_bound", False)
    out["tau_x_why_not"] = group.get("why_not", "no replica covers both windows")
    out["running"] = group.get("running_exponent")
    rattlers = analysis.get("rattlers_running_exponent", {})
    out["rattlers_psi_early"] = (rattlers.get("psi_early"), rattlers.get("se_psi_early"))
    backbone = analysis.get("backbone_crossover", {})
    out["tau_b"], out["se_ln_tau_b"] = backbone.get("tau_x"), backbone.get("se_ln_tau_x")
    out["tau_b_bound"] = backbone.get("tau_x_upper_bound", False)
    out["R"] = [r for r in (tail_ratio(os.path.join(folder, "replicas", i + ".bins.tsv")) for i in long_ids)
                if r is not None]
    out["cage"] = [reps[i]["cage_free_volume_median"] for i in long_ids
                   if reps[i].get("cage_free_volume_median") is not None]
    # each replica's own curve (drawn for the variants run to tau = 3000 only)
    out["replica_curves"] = {i: by_id[i]["crossover"]["running_exponent"] for i in long_ids
                             if "crossover" in by_id.get(i, {})}
    determined = 0
    for i in long_ids:
        f = by_id.get(i, {}).get("eq1")
        if f and f["converged"] and f["se_tau_c"] < f["tau_c"]:
            determined += 1
    out["eq1_determined"] = determined
    out["criterion"] = sum(1 for i in long_ids if by_id.get(i, {}).get("early_regime", {}).get("meets"))
    jammed = [by_id[i]["crossover"] for i in long_ids
              if "crossover" in by_id.get(i, {}) and reps[i].get("slips_during", 0) == 0]
    out["distance"] = None
    if len(jammed) >= 2 and out["tau_x"] is not None:
        early = statistics.mean(c["psi_early"] for c in jammed)
        late = statistics.mean(c["psi_late"] for c in jammed)
        decades = max(0.0, math.log10(TAU_X_RANGE[0] / out["tau_x"]), math.log10(out["tau_x"] / TAU_X_RANGE[1]))
        out["distance"] = (abs(early - PSI1) / PSI1_TOLERANCE + decades +
                           max(0.0, PSI_LATE_MIN - late) / PSI1_TOLERANCE)
    # contacts and energies per log bin
    probes = {t: {"sliding": [], "near": [], "Kb": [], "rot": []} for t in PROBES}
    for i in long_ids:
        rows = read_tsv(os.path.join(folder, "replicas", i + ".bins.tsv"))
        for t in PROBES:
            b = bin_at(rows, t)
            if b is None:
                continue
            if b.get("n_contacts", 0) > 0:
                probes[t]["sliding"].append(b["n_sliding"] / b["n_contacts"])
                probes[t]["near"].append(b["n_near_limit"] / b["n_contacts"])
            if b["K"] > 0:
                probes[t]["Kb"].append(b["K_backbone"] / b["K"])
                if "K_rot" in b:
                    probes[t]["rot"].append(b["K_rot"] / b["K"])
    out["probes"] = probes
    # slips of the driven run, and aftershocks
    out["slips"] = summarize(os.path.join(folder, "driven"))
    small_ids = [k for k, r in reps.items() if small.get(int(r["slip"]), 1.0) < 0.1 and r.get("status") == "done"]
    creep = {k: json.load(open(os.path.join(folder, "replicas", k + ".json")))["plate"]["dX_second_half"]
             for k in small_ids + long_ids}
    jammed = [reps[k].get("slips_during", 0) == 0 and abs(creep[k]) < CREEP_JAMMED for k in small_ids]
    out["long_creeping"] = sum(1 for k in long_ids if abs(creep[k]) >= CREEP_JAMMED)
    out["small_slips"] = len(small_ids)
    out["small_jammed"] = sum(jammed)
    out["long_aftershocks"] = sum(reps[k].get("slips_during", 0) for k in long_ids)
    out["rattler_fraction"] = [reps[k].get("rattler_fraction_end") for k in long_ids]
    out["rattler_K_share"] = [reps[k].get("rattler_K_share_end") for k in long_ids]
    secs = manifest["driven"].get("wall_seconds", 0.0) + sum(r.get("wall_seconds", 0.0) for r in reps.values())
    out["core_minutes"] = secs / 60.0
    return out


def time_scale(tau, se_ln, upper_bound):
    """A crossover time with its error factor; "<= tau" where the mean psi is
    past midway already at the first centre (analysis.json's
    tau_x_upper_bound: a bound, not a crossing)."""
    if tau is None:
        return "-"
    if upper_bound:
        return f"<= {tau:.3g}"
    return f"{tau:.3g}" + ("" if se_ln is None else f" (x/ {math.exp(se_ln):.2g})")


def row(v):
    name = v["variant"]
    base = name.replace("+rotation", "")
    what = WHAT.get(base, base) + (" with K = K + K_rot (same runs)" if name.endswith("+rotation") else "")
    tx = time_scale(v["tau_x"], v["se_ln_tau_x"], v["tau_x_bound"])
    p = v["probes"]
    share = lambda key: " / ".join(fmt_mse(p[t][key], 3) if p[t][key] else "-" for t in PROBES)
    s = v["slips"]
    jam = f"{v['small_jammed']} of {v['small_slips']}" if v["small_slips"] else "no small slip"
    eq1, crit = ("-", "-") if v["short_only"] else (f"{v['eq1_determined']} of {len(v['long'])}",
                                                     f"{v['criterion']} of {len(v['long'])}")
    tb = time_scale(v["tau_b"], v["se_ln_tau_b"], v["tau_b_bound"])
    rp, rse = v["rattlers_psi_early"]
    rattlers = "-" if rp is None else (f"{rp:.2f}" if rse is None else f"{rp:.2f} +- {rse:.2f}")
    return (f"| {name} | {what} | {fmt_mse(v['psi_early'])} | {fmt_mse(v['psi_late'])} | {rattlers} | {tx} | {tb} | "
            f"{fmt_median_range(v['R'], '.2g')} | {fmt_median_range(v['cage'], '.2g')} | "
            f"{eq1} | {crit} | "
            f"{'-' if v['distance'] is None else ('>= ' if v['tau_x_bound'] else '') + format(v['distance'], '.2f')} | "
            f"{share('sliding')} | {share('near')} | {fmt_mse(p[300.0]['Kb'], 2)} / {fmt_mse(p[3000.0]['Kb'], 2)} | "
            f"{fmt_mse(p[3000.0]['rot'], 2, 'g')} | "
            f"{s.get('S_median', float('nan')):.2g} d, {100 * s.get('S_share_below_0.1', float('nan')):.0f}% | "
            f"{s.get('friction_mean', float('nan')):.3f} | {s.get('gap_mean', float('nan')):.2f} | {jam}; "
            f"{v['long_aftershocks']}, {v['long_creeping']} of {len(v['long'])} creep | {fmt_mse([100 * x for x in v['rattler_fraction']], 1)}%, "
            f"{fmt_mse([100 * x for x in v['rattler_K_share']], 0)}% | {v['core_minutes']:.0f} |")


HEADER = ("| variant | what moves | psi [20, 300] | psi [3000, 3e4] | rattlers' psi [20, 300] | tau_x | tau_b | R | "
          "median cage (d^3) | "
          "Eq. 1 tau_c determined | "
          "criterion met | distance from the criterion | sliding share, tau ~ 30 / 300 / 3000 | near-limit share, tau ~ 30 / 300 / 3000 | "
          "K_b / K, tau ~ 300 / 3000 | K_rot / K, tau ~ 3000 | slips: median S, S < 0.1 d | friction at onset | "
          "gap (d) | small slips jammed; long replicas: aftershocks, creeping | rattlers, their share of K | "
          "cost (core-min) |\n|" + "---|" * 22)


def figure(variants, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plain = [v for v in variants if not v["variant"].endswith("+rotation") and v["running"]]
    half = (len(plain) + 1) // 2
    fig, axes = plt.subplots(1, 2, figsize=(13, 5), sharey=True)
    for ax, group in zip(axes, (plain[:half], plain[half:])):
        for v in group:
            r = v["running"]
            tau, psi, se = r["tau"], r["psi"], [x if x is not None else 0.0 for x in r["se"]]
            line, = ax.plot(tau, psi, label=v["variant"])
            ax.fill_between(tau, [p - e for p, e in zip(psi, se)], [p + e for p, e in zip(psi, se)],
                            color=line.get_color(), alpha=0.15)
        ax.axhspan(1.15, 1.45, color="0.6", alpha=0.3, zorder=0)
        ax.axvspan(2000, 2e4, color="0.6", alpha=0.15, zorder=0)
        ax.axhline(1.8, color="0.5", lw=0.8, ls="--")
        ax.set_xscale("log")
        ax.set_xlabel("tau = t - t_s")
        ax.set_ylim(0, 3.5)
        if group:
            ax.legend(fontsize=8)
    axes[0].set_ylabel("running exponent -d ln K / d ln tau (mean of the replicas +- se)")
    fig.suptitle("Early-regime screen: grey band psi = 1.3 +- 0.15, light band tau_x in [2000, 2e4], dashed psi2 = 1.8")
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, dpi=110)


def figure_short(variants, path):
    """The variants run to tau = 3000 only: each replica's own running
    exponent (one replica each: no error band), over the band of the
    criterion's early plateau."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for v in (v for v in variants if v.get("short_only")):
        for rid, r in sorted(v["replica_curves"].items()):
            if r["tau"]:
                ax.plot(r["tau"], r["psi"], marker=".", label=f"{v['variant']} {rid}")
    ax.axhspan(1.15, 1.45, color="0.6", alpha=0.3, zorder=0)
    ax.axhline(1.8, color="0.5", lw=0.8, ls="--")
    ax.set_xscale("log")
    ax.set_xlim(10, 3000)
    ax.set_ylim(0, 3.5)
    ax.set_xlabel("tau = t - t_s (each curve from its fit start: after an aftershock, twice its end)")
    ax.set_ylabel("running exponent -d ln K / d ln tau")
    ax.set_title("k_n = 2e5, replicas to tau = 3000: grey band psi = 1.3 +- 0.15, dashed 1.8", fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(work, fig_path=None):
    folders = sorted(os.path.join(work, d) for d in os.listdir(work)
                     if os.path.isfile(os.path.join(work, d, "analysis.json")))
    variants = [variant(f) for f in folders]
    print(HEADER)
    for v in variants:
        print(row(v))
    with open(os.path.join(work, "screen.json"), "w") as f:
        json.dump(variants, f, indent=1)
    if fig_path:
        figure(variants, fig_path)
        if any(v.get("short_only") for v in variants):
            figure_short(variants, fig_path.replace(".png", "_short.png"))
    return 0


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        raise SystemExit(__doc__)
    sys.exit(main(*sys.argv[1:]))
