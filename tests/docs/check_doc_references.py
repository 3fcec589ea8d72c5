#!/usr/bin/python3
"""Every pointer in the repository leads somewhere inside it.

    check_doc_references.py REPO_ROOT

Scans the sources, tests, validation scripts and docs (reference/, tests/,
validation/, docs/, README.md) with whitespace normalised, so a citation
broken across lines counts. Fails on:
  - `docs/NAME.md "SECTION"` where docs/NAME.md has no heading that starts
    with SECTION;
  - `docs/NAME.md` that does not exist;
  - pointers outside the repository or to issue numbers: a folder "shared"
    beside it, a file "MODEL" in capitals, "issue" followed by a number (the
    patterns below are written so that this file does not match them).
"""
import os
import re
import sys

SCANNED = ("reference", "tests", "validation", "docs", "README.md")
SUFFIXES = (".cpp", ".hpp", ".h", ".md", ".py", ".sh", ".txt", ".cmake", ".toml")
FORBIDDEN = [re.compile(p) for p in (r"share[d]/", r"MODE[L]\.md", r"[Ii]ssue [0-9]")]


def files(root):
    for top in SCANNED:
        path = os.path.join(root, top)
        if os.path.isfile(path):
            yield path
        for d, _, names in os.walk(path):
            for n in names:
                if n.endswith(SUFFIXES) or n == "CMakeLists.txt":
                    yield os.path.join(d, n)


def headings(path):
    return [re.sub(r"^#+\s*", "", line).strip() for line in open(path) if line.startswith("#")]


def main(root):
    me = os.path.abspath(__file__)
    bad, cited = [], 0
    cache = {}
    for path in files(root):
        if os.path.abspath(path) == me:
            continue
        try:
            text = open(path, errors="replace").read()
        except FileNotFoundError:  # a scratch file another test removed while this one walked the tree
            continue
        flat = re.sub(r"\s+", " ", re.sub(r"\n\s*(//|#)\s*", " ", text))  # join comment lines
        rel = os.path.relpath(path, root)
        for pat in FORBIDDEN:
            for m in pat.finditer(text):
                line = text.count("\n", 0, m.start()) + 1
                bad.append(f"{rel}:{line}: points outside the repository: '{m.group(0)}'")
        for m in re.finditer(r"docs/([a-z0-9-]+)\.md(?: \"([^\"]+)\")?", flat):
            doc = os.path.join(root, "docs", m.group(1) + ".md")
            if not os.path.isfile(doc):
                bad.append(f"{rel}: cites docs/{m.group(1)}.md, which does not exist")
                continue
            if m.group(2):
                cited += 1
                hs = cache.setdefault(doc, headings(doc))
                if not any(h.startswith(m.group(2)) for h in hs):
                    bad.append(f"{rel}: cites docs/{m.group(1)}.md \"{m.group(2)}\", which has no such heading")
    for b in bad:
        print(b)
    print(f"{cited} section citations checked, {len(bad)} problems")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
