#!/usr/bin/python3
"""The tau_c collapse of Eq. 2 as a test (docs/analysis.md "The collapse test").

    check_collapse.py FOLDER EXPECTED.json --expect VERDICT

FOLDER is a campaign folder on which `granref analyze` has run (its
analysis.json and replicas/*.bins.tsv); EXPECTED.json the committed analysis
of the same data. VERDICT is what the data are recorded to show for the
curves of different slips with alpha derived from the joint psi1:
"collapse", "no collapse" or "raw curves agree within noise"; or, where the
joint fit does not determine the curves' tau_c (it did not converge, or a
tau_c's standard error exceeds it) and Eq. 2 cannot be tested,
"tau_c not determined: raw curves agree within noise" or
"tau_c not determined: raw curves differ beyond noise".

The test recomputes, independently of the C++ analysis and from the bins
alone plus the joint fit's parameters, the curves' spreads before and after
Eq. 2's rescaling, alpha = psi1 + psi1/(1 + psi1), and the noise floor the
joint fit leaves; it fails unless
  1. those agree with analysis.json to 1e-9 relative (two implementations of
     one definition: only round-off may differ);
  2. the verdict they give is VERDICT; for "collapse" that is: the rescaled
     curves' spread is within the 3-sigma noise bound while the raw curves'
     is beyond it (so the rescaled spread is also below the raw one);
  3. the joint fit's psi1 and psi2 are those recorded in EXPECTED.json within
     the recorded standard errors.
Where tau_c is not determined the model of each curve is one power law
shared by the curves (psi common, B_k each; linear least squares in
ln tau, ln K), the raw curves' spread is judged against the noise floor it
leaves, and 3. holds the shared psi instead of psi1, psi2.
"""
import argparse
import json
import math
import os
import sys

N_GRID = 64  # as reference/src/analysis/collapse.cpp


def read_bins(path):
    header, rows = None, []
    for line in open(path):
        if line.startswith("#"):
            cols = line[1:].split()
            if "tau_mean" in cols:
                header = cols
            continue
        if line.strip():
            rows.append([float(v) for v in line.split("\t")])
    if header is None:
        raise SystemExit(f"{path}: no column header")
    return {name: [r[i] for r in rows] for i, name in enumerate(header)}


def curve(folder, replica):
    """(tau, K) from the replica's tau_fit_from on, bins with n >= 2 and K > 0: the analysis' curve."""
    b = read_bins(os.path.join(folder, "replicas", replica["id"] + ".bins.tsv"))
    lo = replica["tau_fit_from"]
    pts = [(t, k) for t, k, n in zip(b["tau_mean"], b["K"], b["n"]) if t >= lo and k > 0 and n >= 2]
    return [p[0] for p in pts], [p[1] for p in pts]


def eq1(tau, A, psi1, psi2, tau_c):
    return A * tau ** -psi1 * (tau / tau_c + 1.0) ** (psi1 - psi2)


def interp(lx, ly, u):
    if u <= lx[0]:
        return ly[0]
    if u >= lx[-1]:
        return ly[-1]
    k = next(i for i, v in enumerate(lx) if v > u)
    w = (u - lx[k - 1]) / (lx[k] - lx[k - 1])
    return (1 - w) * ly[k - 1] + w * ly[k]


def logs(xs, ys):
    out = []
    for x, y in zip(xs, ys):
        pts = sorted((math.log(a), math.log(b)) for a, b in zip(x, y) if a > 0 and b > 0)
        out.append(([p[0] for p in pts], [p[1] for p in pts]))
    return out


def spread(xs, ys):
    c = logs(xs, ys)
    lo, hi = max(lx[0] for lx, _ in c), min(lx[-1] for lx, _ in c)
    total = 0.0
    for g in range(N_GRID):
        u = lo + (hi - lo) * (g + 0.5) / N_GRID
        v = [interp(lx, ly, u) for lx, ly in c]
        mean = sum(v) / len(v)
        total += sum((a - mean) ** 2 for a in v) / (len(v) - 1)
    return total / N_GRID, lo, hi


def report(summary, fails):
    """Print what was found and every failure; the exit status."""
    print(summary)
    for f in fails:
        print("FAIL", f)
    return 1 if fails else 0


def joint_power_law(curves):
    """psi, se_psi, B_k of ln K = ln B_k - psi ln tau (psi shared), as fits.hpp fit_power_law_joint."""
    lx = [[math.log(t) for t in tau] for tau, _ in curves]
    ly = [[math.log(k) for k in K] for _, K in curves]
    mx = [sum(x) / len(x) for x in lx]
    my = [sum(y) / len(y) for y in ly]
    sxx = sum((x - mx[k]) ** 2 for k in range(len(lx)) for x in lx[k])
    sxy = sum((x - mx[k]) * (y - my[k]) for k in range(len(lx)) for x, y in zip(lx[k], ly[k]))
    slope = sxy / sxx
    rss = sum((y - my[k] - slope * (x - mx[k])) ** 2 for k in range(len(lx)) for x, y in zip(lx[k], ly[k]))
    n = sum(len(x) for x in lx)
    return -slope, math.sqrt(rss / (n - len(lx) - 1) / sxx), [math.exp(my[k] - slope * mx[k]) for k in range(len(lx))]


def raw_only(a, c, reps, ids, exp):
    """tau_c not determined: the raw curves against the noise floor of one shared power law."""
    fails = []
    if "tau_c_not_determined" not in c:
        fails.append("the joint fit leaves tau_c undetermined, but analysis.json tested Eq. 2")
    curves = [curve(a.folder, reps[rid]) for rid in ids]
    psi, se_psi, B = joint_power_law(curves)
    m = len(ids)
    p = 1.0 + 1.0 / m  # per curve: B_k and its share of psi
    floor = sum(sum((math.log(k) - math.log(b * t ** -psi)) ** 2 for t, k in zip(tau, K)) / (len(tau) - p)
                for (tau, K), b in zip(curves, B)) / m
    raw, lo, hi = spread([t for t, _ in curves], [k for _, k in curves])
    n_points = min(sum(1 for x in tau if lo <= math.log(x) <= hi) for tau, _ in curves)
    bound = floor * (1.0 + 3.0 * math.sqrt(2.0 / ((m - 1) * n_points)))
    verdict = "tau_c not determined: raw curves " + ("agree within noise" if raw <= bound else "differ beyond noise")
    pl = c.get("power_law", {})
    for name, mine, theirs in [("psi", psi, pl.get("psi")), ("se_psi", se_psi, pl.get("se_psi")),
                               ("raw_spread", raw, c.get("raw_spread")), ("noise_floor", floor, c.get("noise_floor")),
                               ("noise_bound", bound, c.get("noise_bound")), ("noise_points", n_points, c.get("noise_points"))]:
        if theirs is None or not abs(mine - theirs) <= 1e-9 * abs(mine):
            fails.append(f"{name}: recomputed {mine!r}, analysis.json says {theirs!r}")
    if c.get("verdict") != verdict:
        fails.append(f"verdict: recomputed {verdict!r}, analysis.json says {c.get('verdict')!r}")
    if verdict != a.expect:
        fails.append(f"verdict {verdict!r}, recorded {a.expect!r}")
    e = exp["collapse"]["across_slips"].get("power_law")
    if e is None:
        fails.append("EXPECTED.json records no shared power law across slips")
    elif not abs(psi - e["psi"]) <= e["se_psi"]:
        fails.append(f"shared psi = {psi!r}, recorded {e['psi']!r} +- {e['se_psi']!r}")
    return report(f"{m} slips, tau_c not determined ({c.get('tau_c_not_determined')}): one power law psi = "
                  f"{psi:.4f} +- {se_psi:.4f}; raw spread {raw:.4g}; noise floor {floor:.4g}, bound {bound:.4g} "
                  f"({n_points} bins): {verdict}", fails)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("folder")
    ap.add_argument("expected")
    ap.add_argument("--expect", required=True, choices=["collapse", "no collapse", "raw curves agree within noise",
                                                        "tau_c not determined: raw curves agree within noise",
                                                        "tau_c not determined: raw curves differ beyond noise"])
    a = ap.parse_args()
    got = json.load(open(os.path.join(a.folder, "analysis.json")))
    exp = json.load(open(a.expected))
    fails = []

    c, joint = got["collapse"]["across_slips"], got["joint"]
    if "error" in c:
        raise SystemExit(f"collapse across slips not computed: {c['error']}")
    reps = {r["id"]: r for r in got["replicas"]}
    ids = c["replicas"]
    index = {rid: k for k, rid in enumerate(joint["replicas"])}
    undetermined = not joint["converged"] or any(
        not (joint["se_tau_c"][index[rid]] < joint["tau_c"][index[rid]]) for rid in ids)
    if undetermined:
        return raw_only(a, c, reps, ids, exp)
    psi1, psi2 = joint["psi1"], joint["psi2"]
    alpha = psi1 + psi1 / (1.0 + psi1)
    m = len(ids)
    p = 2.0 + 2.0 / len(joint["replicas"])  # per curve: A_k, tau_c,k and its share of psi1, psi2
    raw_x, raw_y, sc_x, sc_y, floor = [], [], [], [], 0.0
    for rid in ids:
        tau, K = curve(a.folder, reps[rid])
        A, tc = joint["A"][index[rid]], joint["tau_c"][index[rid]]
        raw_x.append(tau)
        raw_y.append(K)
        sc_x.append([t / tc for t in tau])
        sc_y.append([tc ** alpha * k for k in K])
        floor += sum((math.log(k) - math.log(eq1(t, A, psi1, psi2, tc))) ** 2 for t, k in zip(tau, K)) / (len(tau) - p) / m
    raw, _, _ = spread(raw_x, raw_y)
    rescaled, lo, hi = spread(sc_x, sc_y)
    n_points = min(sum(1 for x in xs if lo <= math.log(x) <= hi) for xs in sc_x)
    bound = floor * (1.0 + 3.0 * math.sqrt(2.0 / ((m - 1) * n_points)))
    verdict = "no collapse" if rescaled > bound else ("raw curves agree within noise" if raw <= bound else "collapse")

    for name, mine in [("alpha_derived", alpha), ("raw_spread", raw), ("rescaled_spread_alpha_derived", rescaled),
                       ("noise_floor", floor), ("noise_bound", bound), ("noise_points", n_points)]:
        if not abs(mine - c[name]) <= 1e-9 * abs(mine):
            fails.append(f"{name}: recomputed {mine!r}, analysis.json says {c[name]!r}")
    if c["verdict_alpha_derived"] != verdict:
        fails.append(f"verdict: recomputed {verdict!r}, analysis.json says {c['verdict_alpha_derived']!r}")
    if verdict != a.expect:
        fails.append(f"verdict {verdict!r}, recorded {a.expect!r}")
    for k in ("psi1", "psi2"):
        e, se = exp["joint"][k], exp["joint"]["se_" + k]
        if not abs(joint[k] - e) <= se:
            fails.append(f"joint {k} = {joint[k]!r}, recorded {e!r} +- {se!r}")

    return report(f"{m} slips, alpha = {alpha:.4f} (psi1 = {psi1:.4f}): spreads raw {raw:.4g}, rescaled "
                  f"{rescaled:.4g}, quality {rescaled / raw:.4g}; noise floor {floor:.4g}, bound {bound:.4g} "
                  f"({n_points} bins): {verdict}", fails)


if __name__ == "__main__":
    sys.exit(main())
