#!/usr/bin/python3
"""A table in the docs that a program computes must be the one it prints now.

    check_doc_table.py DOC.md [--block K] [--write] -- COMMAND [ARGS...]

Runs COMMAND, takes the lines of its output that start with "|" (a markdown
table; with --block K only the K-th run of consecutive such lines, from 1)
and fails unless DOC.md holds exactly those lines, in order, as one block. With --write it instead replaces the doc's table that has the same header
row by the program's (the way to update the doc; review the diff). A
difference means the doc and the code disagree (the code changed the
numbers, or the doc was edited by hand).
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
    block, write = None, False
    if len(argv) > 3 and argv[2] == "--block":
        block = int(argv[3])
        argv = argv[:2] + argv[4:]
    if len(argv) > 2 and argv[2] == "--write":
        write = True
        argv = argv[:2] + argv[3:]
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
    if write:
        starts = [i for i, line in enumerate(lines) if line == table[0]]
        if len(starts) != 1:
            print(f"{doc}: {len(starts)} tables with the header {table[0]} (need exactly one to replace)")
            return 1
        end = starts[0]
        while end < len(lines) and lines[end].startswith("|"):
            end += 1
        lines[starts[0]:end] = table
        with open(doc, "w") as f:
            f.write("\n".join(lines) + "\n")
        print(f"{doc}: table at line {starts[0] + 1} replaced ({len(table)} lines)")
        return 0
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
