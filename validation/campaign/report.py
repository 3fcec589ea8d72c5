#!/usr/bin/python3
"""The paper-against-granref table of docs/validation.md, from an analysed
campaign folder (manifest.json, analysis.json, replicas/<id>.json).

    /usr/bin/python3 validation/campaign/report.py [--friction FRICTIONAL] FOLDER [SIDE_FOLDER ...]

FOLDER is the frictionless campaign; with --friction, the frictional one is a
third column (paper | frictionless | frictional), and with --closest as well,
the early-regime screen's closest variant's campaign a fourth, headed by the
model parameters in which it differs from the frictional one. Side folders
(sensitivity campaigns) get one summary row each.

    /usr/bin/python3 validation/campaign/report.py --friction FRICTIONAL [--closest CLOSEST] FOLDER [SIDE_FOLDER ...]
"""
import json
import math
import os
import statistics
import sys

PAPER = {"psi1": "1.3 +- 0.1", "psi2": "1.8 +- 0.1", "tau_c": "~7000", "rattlers": "< 10% of grains",
         "eps_before": "~0.3", "eps_after": "~0", "K_share": "most of K"}


def ms(values):
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return "-"
    if len(v) == 1:
        return f"{v[0]:.3g} (1 replica)"
    return f"{statistics.mean(v):.3g} +- {statistics.stdev(v) / math.sqrt(len(v)):.2g} (sd {statistics.stdev(v):.2g}, n = {len(v)})"


def replica_info(folder, rid):
    with open(os.path.join(folder, "replicas", rid + ".json")) as f:
        return json.load(f)


def eps(r, reading, window, key="epsilon"):
    d = r.get("dissipation", {}).get(reading, {}).get(window)
    return None if d is None else d.get(key)


def q_dependence(entry, reps):
    """tau_c and the amplitude of each curve of a Q sweep: from the joint Eq. 1
    fit where tau_c is determined, else the amplitude B of the power law the
    curves share (K = B tau^-psi) with the standard error of ln B."""
    Q = {r["id"]: r["Q"] for r in reps}
    where = f"slip {entry['slip']}: " if "slip" in entry else ""
    if "error" in entry:
        return where + "not computed"
    order = sorted(range(len(entry["replicas"])), key=lambda k: Q[entry["replicas"][k]])
    if "tau_c_not_determined" in entry:
        pl = entry["power_law"]
        return where + "tau_c not determined; amplitude B of the shared power law (se of ln B): " + ", ".join(
            f"Q = {Q[entry['replicas'][k]]:g}: {pl['B'][k]:.3g} ({pl['se_ln_B'][k]:.2g})" for k in order)
    j = entry.get("joint")
    if not j:
        return where + "-"
    return where + "joint Eq. 1 fit, tau_c and A: " + ", ".join(
        f"Q = {Q[entry['replicas'][k]]:g}: {j['tau_c'][k]:.3g} +- {j['se_tau_c'][k]:.2g}, {j['A'][k]:.3g} +- {j['se_A'][k]:.2g}"
        for k in order)


def rows(folder):
    """(quantity, paper, granref) rows of one analysed campaign folder."""
    A = json.load(open(os.path.join(folder, "analysis.json")))
    reps = A["replicas"]
    main_set = [r for r in reps if r["Q"] == 1.0 and r["delta"] == 10.0]
    fitted = [r for r in main_set if r.get("used")]
    fr = [replica_info(folder, r["id"]) for r in main_set]
    out = [("replicas analysed (Delta = 10, Q = 1: one per slip; converged Eq. 1 fits)", "-",
            f"{len(reps)} ({len(main_set)}; {len(fitted)})")]
    out.append(("psi1 (mean over slips, se)", PAPER["psi1"], ms([r["eq1"]["psi1"] for r in fitted])))
    out.append(("psi2 (mean over slips, se)", PAPER["psi2"], ms([r["eq1"]["psi2"] for r in fitted])))
    j = A.get("joint", {})
    out.append(("psi1, psi2 (joint fit over Q = 1)", "-",
                f"{j['psi1']:.3f} +- {j['se_psi1']:.3f}, {j['psi2']:.3f} +- {j['se_psi2']:.3f} ({j['n_curves']} curves)"
                if j.get("converged") else "-"))
    jt = dict(zip(j.get("replicas", []), zip(j.get("tau_c", []), j.get("se_tau_c", []))))
    vals = [jt[r["id"]][0] for r in main_set if r["id"] in jt]
    out.append(("tau_c per slip (joint fit)", PAPER["tau_c"],
                ", ".join(f"{r['slip']}: {jt[r['id']][0]:.3g} +- {jt[r['id']][1]:.2g}" for r in main_set if r["id"] in jt)
                + f"; range {min(vals):.3g} - {max(vals):.3g}" if vals else "-"))
    out.append(("one power law over the fitted range (each replica)", "-",
                ms([r["power_law"]["psi"] for r in main_set if "power_law" in r])))
    tcs = [r["eq1"]["tau_c"] for r in fitted]
    out.append(("tau_c per slip (own fits)", PAPER["tau_c"],
                ", ".join(f"{r['slip']}: {r['eq1']['tau_c']:.3g} +- {r['eq1']['se_tau_c']:.2g}" for r in fitted)
                + f"; range {min(tcs):.3g} - {max(tcs):.3g}" if tcs else "-"))
    for key, label, paper in [("backbone_crossover", "backbone's crossover tau_b, faster to slower decay (mean psi over Q = 1 replicas)", "at tau_c ~ 7000"),
                              ("sigma_U_crossover", "sigma_U's crossover (the same estimator)", "at tau_c (Fig. 6)")]:
        b = A.get(key)
        if not b:
            out.append((label, paper, "-"))
            continue
        w = b["windows"]
        fmt = lambda x, se: "-" if x is None else f"{x:.2f} +- {se:.2f}" if se is not None else f"{x:.2f}"
        if b["tau_x"] is None:
            at = f"none ({b['why_not']})"
        elif b.get("tau_x_upper_bound"):  # psi past midway at the first centre: a bound, not a crossing
            at = f"<= {b['tau_x']:.3g} (psi past midway from the window's start)"
        else:
            at = f"{b['tau_x']:.3g}" + (f" (ln +- {b['se_ln_tau_x']:.2g})" if b["se_ln_tau_x"] is not None else "")
        out.append((label, paper, f"{at}; psi on [{w['early'][0]:g}, {w['early'][1]:g}] = {fmt(b['psi_early'], b['se_psi_early'])}, "
                                  f"on [{w['late'][0]:g}, {w['late'][1]:g}] = {fmt(b['psi_late'], b['se_psi_late'])}"))
    for key, label in [("across_slips", "Eq. 2 without fits across slips (Delta = 10): tau_x // tau_b"),
                       ("across_Q", "Eq. 2 without fits across Q: tau_x // tau_b")]:
        texts = []
        for e in A.get("collapse_fit_free", {}).get(key, []):
            if key == "across_slips" and e["delta"] != 10.0:
                continue
            where = f"slip {e['slip']}: " if "slip" in e else ""
            parts = []
            for t in ("tau_x", "tau_b"):
                x = e[t]
                left = f" ({len(x['left_out'])} of {len(e['replicas'])} left out: no measured {t})" if x.get("left_out") else ""
                parts.append(x["error"] if "error" in x else
                             f"{t}{left}: spread {x['raw_spread']:.3g} -> {x['rescaled_spread']:.3g}, noise bound "
                             f"{x['noise_bound']:.3g}, shuffled as good p = {x['p_shuffled']:.2g}: {x['verdict_with_control']}")
            texts.append(where + " // ".join(parts))
        out.append((label, "collapse", " // ".join(texts) if texts else "-"))
    c = A.get("collapse", {}).get("across_slips")
    out.append(("alpha fitted / derived (psi1 + psi1/(1+psi1))", "-",
                f"{c['alpha_fitted']:.3f} / {c['alpha_derived']:.3f}" if c and "alpha_fitted" in c else "-"))
    out.append(("rattler fraction at tau_end (%)", PAPER["rattlers"], ms([100 * x["rattlers"]["end_fraction"] for x in fr])))
    out.append(("rattler fraction, mean over the replica (%)", "-", ms([100 * x["rattlers"]["mean_fraction"] for x in fr])))
    out.append(("share of K carried by rattlers at tau_end (%)", PAPER["K_share"], ms([100 * x["rattlers"]["end_K_share"] for x in fr])))
    out.append(("median cage free volume of a rattler at tau_end (d^3)", "~1e-3 (cage ~ (1 + 1e-3) d^3)",
                ms([x["cages"]["free_volume_median"] for x in fr if "cages" in x and x["cages"]["free_volume_median"] is not None])))
    dis = [r for r in main_set if "dissipation" in r]
    for reading, label in [("per_interval", "per interval dtau (3/2 + eps)"), ("per_collision", "per collision (1 + eps)")]:
        for window, pk in [("before_tau_c", "eps_before"), ("after_tau_c", "eps_after")]:
            out.append((f"eps {window.replace('_', ' ')}, {label}", PAPER[pk], ms([eps(r, reading, window) for r in dis])))
    out.append(("eps before / after, paper's reading of Fig. 4 (1 + eps per interval)", "0.3 / 0",
                f"{ms([eps(r, 'per_interval', 'before_tau_c', 'epsilon_paper_reading') for r in dis])} / "
                f"{ms([eps(r, 'per_interval', 'after_tau_c', 'epsilon_paper_reading') for r in dis])}"))
    for name, key in [("across slips", "across_slips"), ("across Q", "across_Q"), ("across Delta", "across_delta")]:
        cc = A.get("collapse", {}).get(key)
        entries = cc if isinstance(cc, list) else [cc] if cc else []
        texts = []
        for entry in entries:
            if "error" in entry:  # not computed: say why, without the verdict words
                texts.append("not computed (" + entry["error"].removeprefix("collapse: ") + ")")
            elif "tau_c_not_determined" in entry:  # Eq. 2 not testable: the raw curves against one shared power law
                where = f"slip {entry['slip']}: " if "slip" in entry else ""
                pl = entry["power_law"]
                texts.append(f"{where}Eq. 2 not tested, tau_c not determined ({entry['tau_c_not_determined']}); "
                             f"one power law shared: psi = {pl['psi']:.3f} +- {pl['se_psi']:.3f}; raw spread "
                             f"{entry['raw_spread']:.3g}, noise bound {entry['noise_bound']:.3g} "
                             f"({entry['verdict'].removeprefix('tau_c not determined: ')})")
            elif "quality_alpha_derived" in entry:  # Eq. 2: quality and verdict against the noise bound
                where = f"slip {entry['slip']}: " if "slip" in entry else ""
                texts.append(f"{where}quality {entry['quality_alpha_derived']:.3g} with alpha derived "
                             f"({entry['verdict_alpha_derived']}), {entry['quality_alpha_fitted']:.3g} with alpha "
                             f"fitted ({entry['verdict_alpha_fitted']}); raw spread {entry['raw_spread']:.3g}, "
                             f"noise bound {entry['noise_bound']:.3g}")
            else:  # across Delta: the spread in t - t_s against t - t_c
                texts.append(f"slip {entry['slip']}: spread {entry['spread_in_t_minus_t_s']:.3g} in t - t_s, "
                             f"{entry['spread_in_t_minus_t_c']:.3g} in t - t_c")
        out.append((f"collapse {name}", "collapse", " // ".join(texts) if texts else "-"))
        if key == "across_Q":
            out.append(("tau_c and amplitude against Q (one slip, Delta fixed)", "tau_c falls as Q grows",
                        " // ".join(q_dependence(entry, reps) for entry in entries) if entries else "-"))
    out.append(("top plate: mean speed, first / last quarter of the replica", "damped oscillations that come to rest",
                f"{ms([x['plate']['mean_speed_first_quarter'] for x in fr if x.get('plate')])} / "
                f"{ms([x['plate']['mean_speed_last_quarter'] for x in fr if x.get('plate')])}"))
    out.append(("top plate: displacement over the second half of the replica (d)", "none (no creep)",
                ms([x['plate']['dX_second_half'] for x in fr if x.get('plate')])))
    out.append(("slips of the plate during a replica", "none (no creep)",
                f"{ms([x['plate'] and len(x['plate']['slips_during_replica']) for x in fr])}; last ends at tau = "
                f"{ms([max([s['t_s'] for s in x['plate']['slips_during_replica']] or [x['replica']['t_s']]) - x['replica']['t_s'] for x in fr])}"))
    return out


MODEL_SECTIONS = ("contact", "scene", "drive", "integrate", "prepare", "rattler")  # not the protocol's own


# Parameters a later granref records in a manifest, with the value an older
# one (whose manifest lacks them) ran with: Hooke's normal law, no rolling
# sub-model, gamma_n from e.
ADDED_LATER = {"contact": {"gamma_n": 0.0, "gamma_r": 0.0, "k_r": 0.0, "mu_r": 0.0, "normal": "hooke",
                           "rolling": "none"},
               "prepare": {"frictionless": False}}


def model_difference(base, other):
    """The model parameters in which campaign folder `other` differs from
    `base` (their manifests' parameters), as "section.key = value, ...". A
    parameter one manifest lacks counts at the value of ADDED_LATER; one
    lacking there too is an error, not a silent match."""
    pa, pb = (json.load(open(os.path.join(f, "manifest.json")))["parameters"] for f in (base, other))

    def value(p, sec, k, folder):
        if k in p.get(sec, {}):
            return p[sec][k]
        if k in ADDED_LATER.get(sec, {}):
            return ADDED_LATER[sec][k]
        raise SystemExit(f"report.py: {folder}/manifest.json has no parameter {sec}.{k}")

    keys = [(sec, k) for sec in MODEL_SECTIONS for k in sorted(set(pa.get(sec, {})) | set(pb.get(sec, {})))]
    diff = []
    for sec, k in keys:
        va, vb = value(pa, sec, k, base), value(pb, sec, k, other)
        if va != vb:
            diff.append(f"{sec}.{k} = {vb:g}" if isinstance(vb, float) else f"{sec}.{k} = {vb}")
    return ", ".join(diff) if diff else "the same model"


def main(folder, sides, friction=None, closest=None):
    a = rows(folder)
    if friction is None:
        print("| quantity | paper | granref |")
        print("|---|---|---|")
        for q, p, v in a:
            print(f"| {q} | {p} | {v} |")
    else:
        b = dict((q, v) for q, p, v in rows(friction))
        c = dict((q, v) for q, p, v in rows(closest)) if closest else None
        head = "| quantity | paper | granref, frictionless (mu = 0) | granref, frictional (mu = 0.5) |"
        if c is not None:
            head += f" granref, the screen's closest variant ({model_difference(friction, closest)}) |"
        print(head)
        print("|---|---|---|---|" + ("---|" if c is not None else ""))
        for q, p, v in a:
            print(f"| {q} | {p} | {v} | {b.get(q, '-')} |" + (f" {c.get(q, '-')} |" if c is not None else ""))
    if sides:
        print("\n| side campaign | replicas | psi1 | psi2 | tau_c | one power law psi | joint psi1, psi2 | rattler fraction at tau_end (%) | rattlers' K share (%) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for s in sides:
            B = json.load(open(os.path.join(s, "analysis.json")))
            rs = B["replicas"]
            fit = [r for r in rs if r.get("used")]
            info = [replica_info(s, r["id"]) for r in rs]
            print(f"| {os.path.basename(s.rstrip('/'))} | {len(rs)} ({len(fit)} fitted) | {ms([r['eq1']['psi1'] for r in fit])} | "
                  f"{ms([r['eq1']['psi2'] for r in fit])} | {ms([r['eq1']['tau_c'] for r in fit])} | "
                  f"{ms([r['power_law']['psi'] for r in rs if 'power_law' in r])} | "
                  + (f"{B['joint']['psi1']:.2f} +- {B['joint']['se_psi1']:.2f}, {B['joint']['psi2']:.2f} +- {B['joint']['se_psi2']:.2f} | "
                     if B.get('joint', {}).get('converged') else "- | ") +
                  f"{ms([100 * x['rattlers']['end_fraction'] for x in info])} | {ms([100 * x['rattlers']['end_K_share'] for x in info])} |")


def rattler_rows(path, lo, hi):
    rows = []
    header = None
    for line in open(path):
        if line.startswith("#"):
            header = line.lstrip("# ").rstrip("\n").split("\t")
            continue
        r = dict(zip(header, map(float, line.split("\t"))))
        if lo <= r["tau"] <= hi:
            rows.append(r)
    return rows


def rattler_sensitivity(folders, rid="s0003-d10-q1", lo=500.0, hi=2000.0):
    """The rattler criterion's effect on one replica (same dynamics at Q = 1):
    fraction and K share averaged over the classifications with tau in [lo, hi]."""
    print(f"\n| campaign ({rid}, tau in [{lo:g}, {hi:g}]) | W | persistence | rattler fraction (%) | rattlers' K share (%) | mean Jaccard between windows |")
    print("|---|---|---|---|---|---|")
    for f in folders:
        path = os.path.join(f, "replicas", rid + ".rattlers.tsv")
        if not os.path.exists(path):
            continue
        info = replica_info(f, rid)["parameters"]["rattler"]
        rows = rattler_rows(path, lo, hi)
        if not rows:
            continue
        mean = lambda k: statistics.mean(r[k] for r in rows)
        print(f"| {os.path.basename(f.rstrip('/'))} | {info['window']:g} | {info['persistence']:g} | {100 * mean('fraction'):.2f} | "
              f"{100 * mean('K_share'):.1f} | {mean('jaccard'):.3f} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    friction = closest = None
    if args[:1] == ["--friction"]:
        friction, args = args[1], args[2:]
    if args[:1] == ["--closest"]:
        if friction is None:
            raise SystemExit("report.py: --closest needs --friction first (its column is read against the frictional one)")
        closest, args = args[1], args[2:]
    main(args[0], [s for s in args[1:] if "rattler" not in os.path.basename(s.rstrip("/"))], friction, closest)
    rattler_sensitivity([args[0]] + [s for s in args[1:] if "rattler" in os.path.basename(s.rstrip("/"))])
