#!/usr/bin/python3
"""Are a driven run's slips stationary? Its slip catalogue's first half
against its second (docs/validation.md "The driven run in its steady state").

    /usr/bin/python3 validation/campaign/slip_statistics.py SLIPS.tsv [FIGURE.png]

SLIPS.tsv is a driven run's catalogue (`<prefix>.slips.tsv`: index, t_start,
t_s, duration, S, ...; S the plate's displacement in d). The slips are split
by index into a first and a second half; for each, and for all, it prints the
number of slips, the median S, the share below 0.1 d and above 1 d, as a
markdown table, and the two-sample Kolmogorov-Smirnov statistic D of the
halves with its p-value. The p-value is the asymptotic Kolmogorov
distribution's, Q(lambda) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2), at
lambda = (sqrt(n_e) + 0.12 + 0.11 / sqrt(n_e)) D with n_e = n1 n2 / (n1 + n2)
(Stephens' correction; it is an approximation: at 100 slips per half and
D = 0.16 it gives 0.138, scipy's asymptotic value, where the exact p is
0.155). With FIGURE.png it draws P(S) on log bins (5 per decade) for
both halves, as a density per unit ln S.
"""
import math
import os
import sys


def read_slips(path):
    with open(path) as f:
        lines = [l for l in f.read().splitlines() if l and not l.startswith("#")]
    header = None
    with open(path) as f:
        for l in f:
            if l.startswith("# index"):
                header = l.lstrip("# ").rstrip("\n").split("\t")
    if header is None or "S" not in header:
        sys.exit(f"{path}: no '# index ... S ...' header: not a slip catalogue")
    k = header.index("S")
    return [float(l.split("\t")[k]) for l in lines]


def ks_two_sample(a, b):
    """D = max |F_a - F_b| and its asymptotic p-value (see the docstring)."""
    a, b = sorted(a), sorted(b)
    i = j = 0
    d = 0.0
    while i < len(a) and j < len(b):
        x = min(a[i], b[j])
        while i < len(a) and a[i] <= x:
            i += 1
        while j < len(b) and b[j] <= x:
            j += 1
        d = max(d, abs(i / len(a) - j / len(b)))
    ne = len(a) * len(b) / (len(a) + len(b))
    lam = (math.sqrt(ne) + 0.12 + 0.11 / math.sqrt(ne)) * d
    if lam < 1e-3:
        return d, 1.0
    p = 2.0 * sum((-1) ** (k - 1) * math.exp(-2.0 * k * k * lam * lam) for k in range(1, 101))
    return d, min(1.0, max(0.0, p))


def median(v):
    s = sorted(v)
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


def row(name, S):
    n = len(S)
    return (f"| {name} | {n} | {median(S):.3g} | {100 * sum(x < 0.1 for x in S) / n:.0f}% | "
            f"{100 * sum(x >= 1.0 for x in S) / n:.0f}% |")


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    S = read_slips(sys.argv[1])
    if len(S) < 20:
        sys.exit(f"{sys.argv[1]}: {len(S)} slips; the halves need at least 10 each")
    h = len(S) // 2
    first, second = S[:h], S[h:]
    print("| slips | n | median S (d) | S < 0.1 d | S >= 1 d |")
    print("|---|---|---|---|---|")
    print(row(f"first half (0-{h - 1})", first))
    print(row(f"second half ({h}-{len(S) - 1})", second))
    print(row("all", S))
    d, p = ks_two_sample(first, second)
    print(f"\nKolmogorov-Smirnov, first half against second: D = {d:.3f}, p = {p:.3g}")
    if len(sys.argv) == 3:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        lo = math.floor(math.log10(min(S)) * 5) / 5
        hi = math.ceil(math.log10(max(S)) * 5) / 5
        edges = [10 ** (lo + k / 5) for k in range(int(round((hi - lo) * 5)) + 1)]
        fig, ax = plt.subplots(figsize=(5.5, 3.8))
        for name, v, c in (("first half", first, "tab:blue"), ("second half", second, "tab:red")):
            dens = []
            for a, b in zip(edges[:-1], edges[1:]):
                m = sum(a <= x < b or (b == edges[-1] and x == b) for x in v)
                dens.append(m / (len(v) * math.log(b / a)))
            mids = [math.sqrt(a * b) for a, b in zip(edges[:-1], edges[1:])]
            ax.step(mids, dens, where="mid", color=c, label=f"{name} (n = {len(v)}, median {median(v):.2g} d)")
        ax.axvline(1.0, color="gray", ls=":", lw=0.8)
        ax.axvline(0.1, color="gray", ls="--", lw=0.8)
        ax.set_xscale("log")
        ax.set_xlabel("slip size S (d)")
        ax.set_ylabel("P(S) per unit ln S")
        ax.set_title(f"slip sizes, first half against second: KS D = {d:.2f}, p = {p:.2g}", fontsize=8)
        ax.legend(fontsize=7)
        out = sys.argv[2]
        fig.savefig(out + ".partial.png", dpi=120, bbox_inches="tight")
        os.replace(out + ".partial.png", out)  # atomic
        print("wrote", out)


if __name__ == "__main__":
    main()
