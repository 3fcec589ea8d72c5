#!/usr/bin/python3
"""A table in the docs that a program computes must be the one it prints now.

    check_doc_table.py DOC.md [--block K] -- COMMAND [ARGS...]

Runs COMMAND, takes the lines of its output that start with "|" (a markdown
table; with --block K only the K-th run of consecutive such lines, from 1)
and fails unless DOC.md holds exactly those lines, in order, as one block. The way to update the doc is to paste the program's output: a
difference means the doc and the code disagree (the code changed the numbers,
or the doc was edited by hand).
"""
import subprocess
import sys


def blocks(text):
    out, cur = [], []
    for line in text.splitlines():
        if line.startswith("|"):
            cur.append(line.rstrip())
        elif cur:
            out.append(cur)
            cur = []
    if cur:
        out.append(cur)
    return out


def main(argv):
    block = None
    if len(argv) > 3 and argv[2] == "--block":
        block = int(argv[3])
        argv = argv[:2] + argv[4:]
    if len(argv) < 4 or argv[2] != "--":
        print(__doc__)
        return 2
    doc, cmd = argv[1], argv[3:]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    if block is None:
        table = [line.rstrip() for line in out.splitlines() if line.startswith("|")]
    else:
        found = blocks(out)
        if not 1 <= block <= len(found):
            print(f"{' '.join(cmd)} printed {len(found)} tables, not a table {block}")
            return 1
        table = found[block - 1]
    if not table:
        print(f"{' '.join(cmd)} printed no table")
        return 1
    lines = [line.rstrip() for line in open(doc)]
    for i in range(len(lines) - len(table) + 1):
        if lines[i:i + len(table)] == table:
            print(f"{doc} holds the {len(table)}-line table of {' '.join(cmd)} at line {i + 1}")
            return 0
    # Report the first differing row against the best-matching block (same header).
    starts = [i for i, line in enumerate(lines) if line == table[0]]
    for i in starts:
        for k, row in enumerate(table):
            have = lines[i + k] if i + k < len(lines) else "<end of file>"
            if have != row:
                print(f"{doc}:{i + k + 1}: {have}\n  the program prints: {row}")
                break
    if not starts:
        print(f"{doc} has no table with the header {table[0]}")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
