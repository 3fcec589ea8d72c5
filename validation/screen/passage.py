#!/usr/bin/python3
"""The steep passage between the two regimes (docs/validation.md "What gives
the early regime", its "The steep passage"), from analysed campaign folders
whose long replicas run to tau = 1e5.

    /usr/bin/python3 validation/screen/passage.py FOLDER...

Each FOLDER is a campaign folder after `granref analyze` (analysis.json,
replicas/). Prints two markdown tables.

The first, one row per folder with a replica that covers [3e4, 1e5] (the
others are left out), over the replicas of analysis.json's running_exponent
group (Q = 1, Delta = 10, both windows covered):

- late psi: the regime after the passage, on its own window [3e4, 1e5] (the
  runs' last half decade): per replica
  the least-squares slope of ln K on ln tau over the bins inside it, mean +-
  standard error over the replicas;
- passage: the centres where the mean running exponent exceeds the late psi
  by more than twice their joint error, sqrt(se(tau)^2 + se_late^2) (a
  decay faster than the late law, by more than the replicas' scatter). The
  run of consecutive such centres that holds the largest psi: its first and
  last centre, and that largest psi with its tau. Eq. 1 has none: its psi
  rises monotonically to psi2 and never exceeds it;
- early plateau: from the curve's first centre on, the run of consecutive
  centres before the passage whose psi stays within a band of width 2 x
  0.15 (the criterion's tolerance, with the band's middle free): its span
  and the mean of its psi;
- K_b / K: the backbone's share of K at the passage's first and last centre
  (the log bin holding it, mean over the replicas): who carries K through it;
- tau_c ~ 7000 inside: whether the paper's crossover lies between the
  passage's first and last centre;
- R: K tau^1.8 in the bin holding tau = 20 over its median from tau = 1000
  on (report.py's R), median over the replicas: Eq. 1 with the paper's
  exponents gives (20 / 7000)^0.5 = 0.05, a tail approached from below; R >>
  1 is an early K above its own tail, drained by the passage;
- t_c: the grain-grain contact duration (the replica's derived t_c), the
  passage's largest psi placed in units of it.

The second, one row per folder: where the backbone's K decays fastest, the
largest mean running exponent of K_backbone (analysis.json
backbone_crossover's curve) and its tau, in time units and in t_c; "end"
where it lies at the curve's last centre (then a bound: the decay may
steepen further). Left out: a folder analysed --with-rotation (the same runs
as its plain twin) and Hertzian contacts (t_c depends on the impact speed).
"""
import json
import math
import os
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "mu-sweep"))
from summarize import read_tsv  # noqa: E402
from report import bin_at, tail_ratio, WHAT  # noqa: E402

LATE = (3e4, 1e5)
BAND = 2 * 0.15     # the criterion's tolerance, both sides
SIGNIFICANT = 2.0   # standard errors
TAU_C_PAPER = 7000.0


def slope(rows, lo, hi):
    pts = [(math.log(r["tau_mean"]), math.log(r["K"])) for r in rows
           if r["tau_lo"] >= lo * (1 - 1e-9) and r["tau_hi"] <= hi * (1 + 1e-9) and r["K"] > 0]
    if len(pts) < 3:
        return None
    mx = statistics.mean(x for x, _ in pts)
    my = statistics.mean(y for _, y in pts)
    return -sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)


def runs(flags):
    """(start, end) index pairs of the runs of True in flags, end inclusive."""
    out, start = [], None
    for i, f in enumerate(flags + [False]):
        if f and start is None:
            start = i
        elif not f and start is not None:
            out.append((start, i - 1))
            start = None
    return out


def first_plateau(psi):
    """The last index j such that psi[0..j] lies within a band of width BAND."""
    lo = hi = psi[0]
    j = 0
    while j + 1 < len(psi) and max(hi, psi[j + 1]) - min(lo, psi[j + 1]) <= BAND:
        j += 1
        lo, hi = min(lo, psi[j]), max(hi, psi[j])
    return j


def detect(tau, psi, se, late, se_late):
    """The passage and the early plateau before it (see the header) on a
    mean running exponent psi(tau) +- se, against the late exponent late +-
    se_late; {"passage": None, "early": None} without a passage."""
    fast = [p - late > SIGNIFICANT * math.hypot(s, se_late) and t < LATE[0] for t, p, s in zip(tau, psi, se)]
    spans = runs(fast)
    if not spans:
        return {"passage": None, "early": None}
    a, b = max(spans, key=lambda s: max(psi[s[0]:s[1] + 1]))
    k = max(range(a, b + 1), key=lambda i: psi[i])
    found = {"passage": {"from": tau[a], "to": tau[b], "peak": psi[k], "peak_at": tau[k]}, "early": None}
    before = psi[:a]
    if before:
        j = first_plateau(before)
        found["early"] = {"from": tau[0], "to": tau[j], "psi": statistics.mean(before[:j + 1])}
    return found


def replica_json(folder, rid):
    return json.load(open(os.path.join(folder, "replicas", rid + ".json")))


def contact_time(replica):
    return replica["derived"]["contacts"]["grain-grain"]["t_c"]


def backbone_peak(folder):
    if folder.rstrip("/").endswith("+rotation"):
        return None
    analysis = json.load(open(os.path.join(folder, "analysis.json")))
    curve = analysis.get("backbone_crossover", {}).get("running_exponent", {})
    ids = analysis.get("running_exponent", {}).get("replicas", [])
    if not curve.get("tau") or not ids:
        return None
    replica = replica_json(folder, ids[0])
    if replica["parameters"]["contact"].get("normal", "hooke") != "hooke":  # written before model H: always hooke
        return None
    k = max(range(len(curve["psi"])), key=lambda i: curve["psi"][i])
    t_c = contact_time(replica)
    return {"variant": os.path.basename(folder.rstrip("/")), "n": len(ids), "psi": curve["psi"][k],
            "se": curve["se"][k], "tau": curve["tau"][k], "t_c": t_c, "at_end": k == len(curve["tau"]) - 1}


def passage(folder):
    analysis = json.load(open(os.path.join(folder, "analysis.json")))
    group = analysis.get("running_exponent", {})
    ids = group.get("replicas", [])
    rows = {i: read_tsv(os.path.join(folder, "replicas", i + ".bins.tsv")) for i in ids}
    late = {i: slope(rows[i], *LATE) for i in ids}
    ids = [i for i in ids if late[i] is not None]
    if not ids:
        return None
    out = {"variant": os.path.basename(folder.rstrip("/")), "n": len(ids), "t_c": contact_time(replica_json(folder, ids[0]))}
    lates = [late[i] for i in ids]
    out["late"] = statistics.mean(lates)
    out["se_late"] = statistics.stdev(lates) / math.sqrt(len(lates)) if len(lates) > 1 else 0.0
    curve = group["running_exponent"]
    tau, psi = curve["tau"], curve["psi"]
    se = [x if x is not None else 0.0 for x in curve["se"]]
    out["R"] = statistics.median(r for r in (tail_ratio(os.path.join(folder, "replicas", i + ".bins.tsv")) for i in ids)
                                 if r is not None)
    found = detect(tau, psi, se, out["late"], out["se_late"])
    out["passage"], out["early"] = found["passage"], found["early"]
    if out["passage"] is None:
        return out
    a, b = out["passage"]["from"], out["passage"]["to"]
    share = lambda t: statistics.mean(bin_at(rows[i], t)["K_backbone"] / bin_at(rows[i], t)["K"] for i in ids)
    out["Kb_share"] = (share(a), share(b))
    out["tau_c_inside"] = a <= TAU_C_PAPER <= b
    return out


HEADER = ("| variant | what moves | replicas | early plateau: tau, mean psi | passage: tau from - to | "
          "largest psi in it (at tau; in t_c) | K_b / K at its start / end | late psi on [3e4, 1e5] | "
          "tau_c ~ 7000 inside | R |\n|" + "---|" * 10)
BACKBONE_HEADER = ("| campaign | what moves | replicas | t_c | backbone's largest psi (+- se) | at tau | at tau / t_c |\n|"
                   + "---|" * 7)


def row(v):
    what = WHAT.get(v["variant"], v["variant"])
    late = f"{v['late']:.2f} +- {v['se_late']:.2f}"
    if v["passage"] is None:
        return f"| {v['variant']} | {what} | {v['n']} | - | none | - | - | {late} | - | {v['R']:.2g} |"
    p, e = v["passage"], v["early"]
    early = "-" if e is None else f"{e['from']:.3g} - {e['to']:.3g}, {e['psi']:.2f}"
    return (f"| {v['variant']} | {what} | {v['n']} | {early} | {p['from']:.3g} - {p['to']:.3g} | "
            f"{p['peak']:.2f} ({p['peak_at']:.3g}; {p['peak_at'] / v['t_c']:.2g}) | "
            f"{v['Kb_share'][0]:.2f} / {v['Kb_share'][1]:.2f} | {late} | "
            f"{'yes' if v['tau_c_inside'] else 'no'} | {v['R']:.2g} |")


def backbone_row(b):
    end = " (end)" if b["at_end"] else ""
    se = "" if b["se"] is None else f" +- {b['se']:.2f}"
    return (f"| {b['variant']} | {WHAT.get(b['variant'], b['variant'])} | {b['n']} | {b['t_c']:.3g} | "
            f"{b['psi']:.2f}{se} | {b['tau']:.3g}{end} | {b['tau'] / b['t_c']:.2g} |")


def main(folders):
    print(HEADER)
    for f in folders:
        v = passage(f)
        if v is not None:
            print(row(v))
    print()
    print(BACKBONE_HEADER)
    for f in folders:
        b = backbone_peak(f)
        if b is not None:
            print(backbone_row(b))
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    sys.exit(main(sys.argv[1:]))
