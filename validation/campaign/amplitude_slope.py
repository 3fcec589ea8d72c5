#!/usr/bin/python3
"""Does the crossover follow the amplitude as Eq. 2 says? The slope of
ln tau_x against ln K(20) over the replicas of one slip (docs/validation.md
"The driven run in its steady state").

    /usr/bin/python3 validation/campaign/amplitude_slope.py FOLDER SLIP

FOLDER is an analysed campaign folder (analysis.json, replicas/); SLIP the
slip whose replicas (every Delta and Q) form the amplitude set: Delta and Q
lower K at the start while the cages stay those of that slip. Eq. 2,
K = tau_c^-alpha G(tau / tau_c) with G ~ x^-psi1 early, gives K(20) ~
tau_c^(psi1 - alpha), so ln tau_c = -ln K(20) / (alpha - psi1) + const:
slope -1/(alpha - psi1) = -(1 + psi1) / psi1 = -1.77 for psi1 = 1.3.

K(20) is the replica's K in its log bin holding tau = 20; tau_x its
fit-free crossover (analysis.json, replicas[].crossover.tau_x; a replica
at Delta > 10 has no bin at tau = 20 and its fitted range, from 2 Delta,
misses the early window [20, 300], so it has neither). Prints each
replica's pair, and the least-squares slope with its standard error (n - 2
degrees of freedom); a replica without tau_x is listed and left out.
"""
import json
import math
import os
import sys


def k_at(folder, rid, tau=20.0):
    path = os.path.join(folder, "replicas", rid + ".bins.tsv")
    with open(path) as f:
        lines = f.read().splitlines()
    head = [l for l in lines if l.startswith("# tau_lo")][0].lstrip("# ").split("\t")
    for l in lines:
        if l.startswith("#") or not l:
            continue
        row = dict(zip(head, map(float, l.split("\t"))))
        if row["tau_lo"] <= tau < row["tau_hi"]:
            return row["K"]
    return None


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    folder, slip = sys.argv[1], int(sys.argv[2])
    A = json.load(open(os.path.join(folder, "analysis.json")))
    xs, ys = [], []
    print("| replica | Delta | Q | K(20) | tau_x |")
    print("|---|---|---|---|---|")
    for r in A["replicas"]:
        if r["slip"] != slip:
            continue
        tx = r.get("crossover", {}).get("tau_x")
        k20 = k_at(folder, r["id"])
        k20_text = "- (starts after tau = 20)" if k20 is None else f"{k20:.3g}"
        print(f"| {r['id']} | {r['delta']:g} | {r['Q']:g} | {k20_text} | {'-' if tx is None else f'{tx:.3g}'} |")
        if tx is not None and k20 and k20 > 0:
            xs.append(math.log(k20))
            ys.append(math.log(tx))
    n = len(xs)
    if n < 3:
        sys.exit(f"slip {slip}: {n} replicas with tau_x and K(20); a slope with an error needs 3")
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    res = sum((y - my - b * (x - mx)) ** 2 for x, y in zip(xs, ys))
    se = math.sqrt(res / (n - 2) / sxx)
    print(f"\nslope of ln tau_x on ln K(20): {b:.2f} +- {se:.2f} ({n} replicas); Eq. 2 with psi1 = 1.3: -1.77")


if __name__ == "__main__":
    main()
