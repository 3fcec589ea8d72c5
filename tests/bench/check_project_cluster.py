#!/usr/bin/env python3
"""project_cluster.py's schedule against the two cases it must meet exactly:
one core runs all the work back to back (the makespan is the sum of every
recorded time), and as many cores as jobs reach the floor (the longest
driven run + replica). Also that the docs' table is what the script gives
for the committed manifests each row names.

    /usr/bin/python3 tests/bench/check_project_cluster.py SOURCE_DIR
"""
import glob
import importlib.util
import os
import re
import sys

src = sys.argv[1]
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
spec = importlib.util.spec_from_file_location("pc", os.path.join(src, "validation/bench/project_cluster.py"))
pc = importlib.util.module_from_spec(spec)
spec.loader.exec_module(pc)

manifest = os.path.join(src, "validation/campaign/paper-friction/manifest.json")
campaigns = [pc.jobs_of(manifest)]
work = sum(d + sum(r) for d, r in campaigns)
floor = max(d + max(r) for d, r in campaigns)
n_jobs = sum(1 + len(r) for _, r in campaigns)
# Sums of ~20 doubles of ~1e4 s: exact to well under 1e-9 relative.
assert abs(pc.makespan(campaigns, 1) - work) <= 1e-9 * work, (pc.makespan(campaigns, 1), work)
assert abs(pc.makespan(campaigns, n_jobs) - floor) <= 1e-9 * floor, (pc.makespan(campaigns, n_jobs), floor)
# Two campaigns, one core each at most useful: the second's replicas wait for its own driven run only.
two = [(10.0, [5.0, 5.0]), (1.0, [20.0])]
assert pc.makespan(two, 1) == 41.0
assert pc.makespan(two, 10) == 21.0  # 1 + 20, beside 10 + 5
for cores in (2, 3, 4):
    w = pc.makespan(campaigns, cores)
    assert floor <= w + 1e-9 and w <= work / cores + floor + 1e-9, (cores, w)  # Graham's bound for list schedules

doc = open(os.path.join(src, "docs/performance.md")).read()
# Each row of the docs' table against the script on the committed manifests it names.
rows = {"paper friction": [manifest],
        "the screen's": sorted(glob.glob(os.path.join(src, "validation/screen/*/manifest.json")))}
for start, manifests in rows.items():
    cs = [pc.jobs_of(m) for m in manifests]
    w = sum(d + sum(r) for d, r in cs)
    fl = max(d + max(r) for d, r in cs)
    row = re.search(r"^\| " + re.escape(start) + r".*$", doc, re.M).group(0)
    cells = [c.strip() for c in row.strip("|").split("|")]
    expect = [f"{w / 3600:.1f} h", f"{fl / 3600:.2f} h"] + [f"{pc.makespan(cs, 2 * n) / 3600:.2f} h" for n in (1, 10, 100)]
    assert cells[1:] == expect, (start, cells[1:], expect)
print("project_cluster: one core = all the work, enough cores = the floor, Graham's bound, the docs' rows")
