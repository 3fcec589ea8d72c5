#!/usr/bin/python3
"""docs/model.md's parameter tables must say what `granref defaults` says.

    check_parameter_table.py DOC.md GRANREF

`granref defaults` prints every case-file key as `key = value    # range`
under its [section] (and the keys of a [[campaign.set]] table). Fails unless
every key has a row `| `section.key` | `value` | range | ...` in DOC.md
with the program's default and, for the [section] keys, its range;
and unless every row of the tables names a key the program knows.
"""
import re
import subprocess
import sys


def program_keys(granref):
    out = subprocess.run([granref, "defaults"], check=True, capture_output=True, text=True).stdout
    keys, section = {}, None
    for line in out.splitlines():
        # the tables a case has none of by default are printed commented: "# [[wall]]", "# key = value    # range"
        if line.startswith("# [[") or (section in ("wall", "material") and line.startswith("# ")):
            line = line[2:]
        m = re.match(r"^\[\[?([a-z_.]+)\]\]?", line)
        if m:
            section = m.group(1)
            continue
        m = re.match(r"^([a-z_A-Z0-9]+) = (.*?)(?:\s{4}# (.*))?$", line)
        if m and section:
            keys[f"{section}.{m.group(1)}"] = (m.group(2).strip(), m.group(3))
    return keys


def doc_rows(path):
    rows = {}
    for n, line in enumerate(open(path), 1):
        m = re.match(r"^\| `([a-z_]+\.[a-z_.A-Z0-9]+)` \| `([^`]*)`[^|]* \| ([^|]*) \|", line)
        if m:
            rows[m.group(1)] = (m.group(2), m.group(3).strip(), n)
    return rows


def main(doc, granref):
    keys, rows = program_keys(granref), doc_rows(doc)
    bad = []
    for key, (value, rng) in keys.items():
        if key not in rows:
            bad.append(f"{key}: no row in {doc} (default {value}, range {rng})")
            continue
        dv, dr, n = rows[key]
        if dv != value:
            bad.append(f"{doc}:{n}: {key} default `{dv}`, the program's is `{value}`")
        # a [[campaign.set]] key's comment is a note, not a range
        if rng is not None and not key.startswith("campaign.set.") and dr != rng.split("    #")[0]:
            bad.append(f"{doc}:{n}: {key} range '{dr}', the program's is '{rng}'")
    optional = {"campaign.set.tau_max"}  # printed only when set
    for key, (_, _, n) in rows.items():
        if key not in keys and key not in optional:
            bad.append(f"{doc}:{n}: {key} is not a key of `granref defaults`")
    for b in bad:
        print(b)
    print(f"{len(keys)} keys, {len(rows)} rows, {len(bad)} differences")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
