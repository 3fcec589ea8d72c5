#!/usr/bin/python3
"""Engine-drift guard (docs/validation.md): a replica re-simulated from its committed
start checkpoint must reproduce the committed log bins of tau, digit for
digit (17 significant digits), for every bin that ends by tau_max.

    check_replica_prefix.py COMMITTED.bins.tsv NEW.bins.tsv TAU_MAX

Columns are matched by name: every column of the committed file must be in
the new one with the same digits; columns a newer granref adds beside them
(observables the committed run did not record) are not compared.

Exact equality is the right tolerance: the engines are deterministic and the
pile is chaotic, so any change to the arithmetic of a step (an operation
reordered, a flag, a contraction) shows within a few time units as O(1)
differences, while an unchanged engine reproduces every bit.
"""
import sys


def rows(path, tau_max):
    out = {}
    header = None
    for line in open(path):
        if line.startswith("#"):
            header = line.lstrip("# ").rstrip("\n").split("\t")
            continue
        cells = line.rstrip("\n").split("\t")
        if float(cells[1]) <= tau_max * (1 + 1e-12):
            out[cells[0]] = cells
    return header, out


def main(committed, new, tau_max):
    hc, rc = rows(committed, tau_max)
    hn, rn = rows(new, tau_max)
    missing = [c for c in hc if c not in hn]
    if missing:
        print(f"columns of the committed file missing from the new one: {missing}")
        return 1
    at = [hn.index(c) for c in hc]
    if not rc:
        print(f"no committed bin ends by tau = {tau_max}")
        return 1
    bad = 0
    for key, cells in rc.items():
        if key not in rn:
            print(f"bin tau_lo = {key}: missing from the new run")
            bad += 1
            continue
        new_cells = rn[key]
        for name, a, b in zip(hc, cells, [new_cells[k] for k in at]):
            if a != b:
                print(f"bin tau_lo = {key}, {name}: committed {a}, new {b}")
                bad += 1
    print(f"{len(rc)} bins up to tau = {tau_max}: {'identical' if bad == 0 else f'{bad} differences'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], float(sys.argv[3])))
