#!/usr/bin/python3
"""docs/design.md "Layers" must say what the build enforces.

    check_design_layers.py docs/design.md reference

Compares the table's rows (layer, depends on, headers) with
reference/CMakeLists.txt (granref_layers, granref_deps_<layer>) and the
headers in reference/include/granref/<layer>/: every layer a row, its
dependencies those of the build, every header on disk named in its row (in
backticks) and every name in backticks there a header on disk.
"""
import os
import re
import sys


def build(ref):
    text = open(os.path.join(ref, "CMakeLists.txt")).read()
    layers = re.search(r"set\(granref_layers ([^)]*)\)", text).group(1).split()
    deps = {l: re.search(rf"set\(granref_deps_{l} ([^)]*)\)", text).group(1).replace('""', "").split() for l in layers}
    return layers, deps


def table(doc):
    text = open(doc).read()
    section = text[text.index("## Layers"):]
    section = section[:section.index("\n## ", 3)]
    rows = {}
    for line in section.splitlines():
        m = re.match(r"^\| (\w+) \| ([^|]*) \| (.*) \|$", line)
        if m and m.group(1) != "layer":
            deps = [] if m.group(2).strip() == "-" else [d.strip() for d in m.group(2).split(",")]
            rows[m.group(1)] = (deps, m.group(3))
    return rows


def main(doc, ref):
    layers, deps = build(ref)
    rows = table(doc)
    bad = []
    for l in layers:
        if l not in rows:
            bad.append(f"layer {l}: no row")
            continue
        d, text = rows[l]
        if sorted(d) != sorted(deps[l]):
            bad.append(f"layer {l}: the doc says it depends on {d}, the build on {deps[l]}")
        on_disk = {f[:-4] for f in os.listdir(os.path.join(ref, "include", "granref", l)) if f.endswith(".hpp")}
        named = set(re.findall(r"`([a-z_0-9]+)`", text))
        for h in sorted(on_disk - named):
            bad.append(f"layer {l}: header {h}.hpp is not in its row")
        for h in sorted(named - on_disk):
            bad.append(f"layer {l}: its row names `{h}`, which is no header of the layer")
    for l in rows:
        if l not in layers:
            bad.append(f"row {l}: no such layer in the build")
    for b in bad:
        print(b)
    print(f"{len(layers)} layers, {len(bad)} differences")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
