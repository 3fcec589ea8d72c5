#!/usr/bin/python3
"""Two `granref validate` reports hold the same table: the same cases, each
with the same checks, every measured value equal and every verdict the same.

    same_table.py A/validate.json B/validate.json

Used to hold the LAMMPS adapter (validation/adapters/lammps.py) to granref's
built-in LAMMPS runner: both hand LAMMPS the same numbers, so any difference,
even in the last digit, means the adapter protocol lost or changed
something. Exits 1 naming each difference.
"""
import json
import sys


def checks(path):
    with open(path) as f:
        report = json.load(f)
    out = {}
    for c in report["cases"]:
        out[(c["name"], "(case)")] = (c.get("not_run", ""), bool(c.get("error")))
        for k in c["checks"]:
            out[(c["name"], k["quantity"])] = (k["measured"], k["pass"])
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a, b = checks(sys.argv[1]), checks(sys.argv[2])
    bad = [f"{case} / {q}: only in {sys.argv[1] if (case, q) in a else sys.argv[2]}" for case, q in sorted(set(a) ^ set(b))]
    bad += [f"{case} / {q}: {a[(case, q)]} against {b[(case, q)]}" for case, q in sorted(set(a) & set(b))
            if a[(case, q)] != b[(case, q)]]
    for line in bad:
        print(line)
    if bad:
        sys.exit(f"{len(bad)} differences")
    print(f"the same table: {sum(1 for _, q in a if q != '(case)')} checks, every measured value equal")


if __name__ == "__main__":
    main()
