#!/usr/bin/python3
"""docs/protocol.md "Output files" must list exactly the columns and keys the
program writes.

    check_output_columns.py DOC.md CAMPAIGN_DIR [CAMPAIGN_DIR ...]

Reads the table `| file | column or key | unit | meaning |`, then every
campaign folder's driven/run.series.tsv, driven/run.slips.tsv and
replicas/<id>.{bins.tsv,rattlers.tsv,json}; fails, naming them, on a column
or key written but not documented, or documented but written by none of the
folders (the frictional bins' columns need a frictional campaign among them).
"""
import glob
import json
import os
import re
import sys

FILES = {"<prefix>.series.tsv": "driven/run.series.tsv", "<prefix>.slips.tsv": "driven/run.slips.tsv",
         "<id>.bins.tsv": "replicas/*.bins.tsv", "<id>.rattlers.tsv": "replicas/*.rattlers.tsv",
         "<id>.json": "replicas/*.json"}


def documented(doc):
    out = {f: set() for f in FILES}
    for line in open(doc):
        m = re.match(r"^\| `([^`]+)` \| `([^`]+)` \|", line)
        if m and m.group(1) in out:
            out[m.group(1)].add(m.group(2))
    return out


def keys(j, prefix=""):
    out = set()
    for k, v in j.items():
        if not prefix and k in ("parameters", "derived"):
            out.add(k)
        elif isinstance(v, dict):
            out |= keys(v, prefix + k + ".")
        else:
            out.add(prefix + k)
    return out


def written(folders):
    out = {f: set() for f in FILES}
    for d in folders:
        for f, pattern in FILES.items():
            for path in glob.glob(os.path.join(d, pattern)):
                if f.endswith(".json"):
                    out[f] |= keys(json.load(open(path)))
                else:
                    header = [l for l in open(path) if l.startswith("#")][-1]
                    out[f] |= set(header.lstrip("# ").rstrip("\n").split("\t"))
    return out


def main(doc, *folders):
    doc_cols, got = documented(doc), written(folders)
    bad = []
    for f in FILES:
        if not got[f]:
            bad.append(f"{f}: no such file in {folders}")
        for c in sorted(got[f] - doc_cols[f]):
            bad.append(f"{f}: `{c}` is written but not in the table of {doc}")
        for c in sorted(doc_cols[f] - got[f]):
            bad.append(f"{f}: `{c}` is in the table of {doc} but written by none of {folders}")
    for b in bad:
        print(b)
    print(f"{sum(len(v) for v in doc_cols.values())} documented columns and keys, {len(bad)} differences")
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    sys.exit(main(*sys.argv[1:]))
