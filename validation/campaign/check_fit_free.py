#!/usr/bin/python3
"""Eq. 2 without fits as a test (docs/validation.md "The frictional campaign
(mu = 0.5)", its "Eq. 2 without fits").

    check_fit_free.py FOLDER GROUP INDEX SCALE --expect VERDICT --control better|not-better [--rotate K]

FOLDER is a campaign folder on which `granref analyze` has run; GROUP
across_slips or across_Q, INDEX the entry of analysis.json's
collapse_fit_free[GROUP] (0-based), SCALE tau_x or tau_b: the curves
rescaled as Eq. 2 says, tau / tau_s and K tau_s^alpha, with each curve's own
fit-free time scale tau_s and alpha = psi1 + psi1/(1 + psi1) from the
group's mean early exponent.

It recomputes, independently of the C++ analysis, from the bins, the
recorded time scales and alpha, and each curve's own power law (its noise
model): the raw and rescaled spreads of ln K, the noise bound, the verdict
("collapse", "no collapse", "raw curves agree within noise"), and the
shuffle control: p, the share of the other assignments of the time scales
to the curves (every permutation for m <= 7, else 2000 drawn) whose
rescaled spread is at most the assignment's. It fails unless
  1. those agree with analysis.json (1e-9 relative; p exactly for m <= 7,
     else within 3 standard errors of the two samples);
  2. the verdict is VERDICT;
  3. with --control better, p < 0.05: the curves' own time scales bring
     them closer than shuffled ones do; with not-better, p >= 0.05.
Only the curves with a measured time scale join (a replica whose crossover
is missing or only an upper bound is left out, as analysis.json's left_out
must say). --rotate K assigns each curve the time scale of the curve K places on (a
wrong assignment) and checks 2 and 3 on it (1 is skipped: analysis.json
holds the true assignment's numbers): a claim of "better" that such a
test also passes is no claim, so the ctest that runs it must fail.
"""
import argparse
import itertools
import json
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_collapse import curve, report, spread  # noqa: E402

DRAWS = 2000  # random assignments for m > 7 curves

def rescaled_spread(curves, scale, alpha):
    xs = [[t / s for t in tau] for (tau, _), s in zip(curves, scale)]
    ys = [[s ** alpha * k for k in K] for (_, K), s in zip(curves, scale)]
    return spread(xs, ys)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("folder")
    ap.add_argument("group", choices=["across_slips", "across_Q"])
    ap.add_argument("index", type=int)
    ap.add_argument("scale", choices=["tau_x", "tau_b"])
    ap.add_argument("--expect", required=True, choices=["collapse", "no collapse", "raw curves agree within noise"])
    ap.add_argument("--control", required=True, choices=["better", "not-better"])
    ap.add_argument("--rotate", type=int, default=0)
    a = ap.parse_args()
    got = json.load(open(os.path.join(a.folder, "analysis.json")))
    entry = got["collapse_fit_free"][a.group][a.index]
    e = entry[a.scale]
    if "error" in e:
        raise SystemExit(f"{a.group}[{a.index}] {a.scale}: {e['error']}")
    reps = {r["id"]: r for r in got["replicas"]}
    ids = e["replicas"]  # the curves with a measured time scale (e["left_out"] names the others)
    m = len(ids)
    curves = [curve(a.folder, reps[rid]) for rid in ids]
    alpha = e["alpha"]
    true_scale = e["scale"]
    scale = true_scale[a.rotate % m:] + true_scale[:a.rotate % m]
    # the noise floor: each curve against its own power law B tau^-psi (2 parameters), the bound's bins those
    # the rescaled curves share
    floor = 0.0
    for (tau, K), rid in zip(curves, ids):
        pl = reps[rid]["power_law"]
        floor += sum((math.log(k) - math.log(pl["B"] * t ** -pl["psi"])) ** 2 for t, k in zip(tau, K)) / (len(tau) - 2) / m
    raw, _, _ = spread([t for t, _ in curves], [k for _, k in curves])
    resc, lo, hi = rescaled_spread(curves, scale, alpha)
    n_points = min(sum(1 for t in tau if lo <= math.log(t / s) <= hi) for (tau, _), s in zip(curves, scale))
    bound = floor * (1.0 + 3.0 * math.sqrt(2.0 / ((m - 1) * n_points)))
    verdict = "no collapse" if resc > bound else ("raw curves agree within noise" if raw <= bound else "collapse")
    if m <= 7:
        others = [p for p in itertools.permutations(range(m)) if any(scale[p[k]] != scale[k] for k in range(m))]
    else:  # as analysis.json, random permutations (2000 here, 5000 there: p is compared within its sampling error)
        rng = random.Random(20261225)
        others = []
        while len(others) < DRAWS:
            p = list(range(m))
            rng.shuffle(p)
            if any(scale[p[k]] != scale[k] for k in range(m)):
                others.append(p)
    as_good = sum(1 for p in others if rescaled_spread(curves, [scale[k] for k in p], alpha)[0] <= resc)
    p_shuffled = as_good / len(others)
    fails = []
    # the curves left out are exactly those without a measured time scale (no
    # crossing, or only a bound), and the rest are all the group's
    key = "crossover" if a.scale == "tau_x" else "backbone_crossover"
    unmeasured = [rid for rid in entry["replicas"]
                  if reps[rid][key]["tau_x"] is None or reps[rid][key].get("tau_x_upper_bound")]
    if sorted(x["id"] for x in e.get("left_out", [])) != sorted(unmeasured) or \
            sorted(ids + unmeasured) != sorted(entry["replicas"]):
        fails.append(f"left out {[x['id'] for x in e.get('left_out', [])]}, without a measured {a.scale}: {unmeasured}")
    if a.rotate % m == 0:
        for name, mine in [("raw_spread", raw), ("rescaled_spread", resc), ("noise_bound", bound),
                           ("noise_points", n_points)]:
            if not abs(mine - e[name]) <= 1e-9 * abs(mine):
                fails.append(f"{name}: recomputed {mine!r}, analysis.json says {e[name]!r}")
        exact = m <= 7
        sampling = 0.0 if exact else 3.0 * math.sqrt(
            e["p_shuffled"] * (1 - e["p_shuffled"]) * (1.0 / len(others) + 1.0 / e["n_shuffled"]))
        if (exact and len(others) != e["n_shuffled"]) or abs(p_shuffled - e["p_shuffled"]) > sampling + 1e-12:
            fails.append(f"p_shuffled: recomputed {p_shuffled!r} over {len(others)}, analysis.json says "
                         f"{e['p_shuffled']!r} over {e['n_shuffled']} (allowed {sampling:.3g})")
        if e["verdict"] != verdict:
            fails.append(f"verdict: recomputed {verdict!r}, analysis.json says {e['verdict']!r}")
    if verdict != a.expect:
        fails.append(f"verdict {verdict!r}, recorded {a.expect!r}")
    if (p_shuffled < 0.05) != (a.control == "better"):
        fails.append(f"p_shuffled = {p_shuffled:.4g}: the assignment is {'' if p_shuffled < 0.05 else 'not '}better "
                     f"than shuffled ones, recorded {a.control}")
    what = "the curves' own time scales" if a.rotate % m == 0 else f"time scales rotated by {a.rotate}"
    return report(f"{a.group}[{a.index}] by {a.scale}, {m} curves, {what}: spread {raw:.4g} -> {resc:.4g}, noise "
                  f"bound {bound:.4g} ({n_points} bins): {verdict}; shuffled as good p = {p_shuffled:.4g} "
                  f"({len(others)} assignments)", fails)


if __name__ == "__main__":
    sys.exit(main())
