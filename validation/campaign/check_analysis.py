#!/usr/bin/python3
"""Regression check of the paper campaign's analysis (docs/validation.md): `granref
analyze` re-run on the committed campaign outputs must report what the
committed expected.json (the numbers of docs/validation.md) reports.

    check_analysis.py EXPECTED.json NEW.json

Tolerances: a fitted value that carries a standard error (key k beside se_k)
must agree within that standard error (one sigma, the error bar quoted in
docs/validation.md: a change of the analysis that moves a result by less
than its own uncertainty is not a change of the physics); every other number
(collapse quality, epsilon slopes, counts) to 1e-6 relative, which leaves
room only for the round-off of another libm or GSL build (the analysis is
deterministic; its iterative fits amplify round-off to ~1e-10 at most);
strings and booleans exactly. The key "folder" is where the analysis ran and
is ignored.
"""
import json
import math
import sys

IGNORED = {"folder"}


def compare(exp, new, path, out):
    if isinstance(exp, dict):
        if not isinstance(new, dict):
            out.append(f"{path}: expected an object, got {new!r}")
            return
        for k, v in exp.items():
            if k in IGNORED:
                continue
            if k not in new:
                out.append(f"{path}.{k}: missing")
                continue
            se = exp.get("se_" + k)
            if isinstance(v, (int, float)) and not isinstance(v, bool) and isinstance(se, (int, float)) and math.isfinite(se):
                if not (abs(new[k] - v) <= se):
                    out.append(f"{path}.{k}: {new[k]!r}, expected {v!r} +- {se!r}")
                continue
            compare(v, new[k], f"{path}.{k}", out)
    elif isinstance(exp, list):
        if not isinstance(new, list) or len(new) != len(exp):
            out.append(f"{path}: expected a list of {len(exp)}, got {new!r}"[:300])
            return
        for i, (a, b) in enumerate(zip(exp, new)):
            compare(a, b, f"{path}[{i}]", out)
    elif isinstance(exp, bool) or isinstance(exp, str) or exp is None:
        if exp != new:
            out.append(f"{path}: {new!r}, expected {exp!r}")
    elif isinstance(exp, (int, float)):
        if not isinstance(new, (int, float)) or isinstance(new, bool):
            out.append(f"{path}: {new!r}, expected {exp!r}")
        elif math.isfinite(exp) or math.isfinite(new):
            if not (abs(new - exp) <= 1e-6 * max(abs(exp), 1e-300)):
                out.append(f"{path}: {new!r}, expected {exp!r} (1e-6 relative)")


def main(expected, new):
    exp, got = json.load(open(expected)), json.load(open(new))
    out = []
    compare(exp, got, "analysis", out)
    for line in out:
        print(line)
    print(f"{len(out)} differences from {expected}")
    return 1 if out else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
