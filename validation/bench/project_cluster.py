#!/usr/bin/env python3
"""Projected wall time of campaigns on 1, 10 and 100 nodes, from the run
times their manifests recorded (docs/performance.md "Campaigns on nodes").

Each campaign is its driven run (serial) and then its replicas (serial each,
independent): a list schedule on nodes * cores_per_node cores, every job
started as soon as a core is free and the job is ready (a replica once its
campaign's driven run has ended), the longest ready job first. No cost is
counted for the launcher or the shared folder; the times are the recorded
ones, so a manifest of runs that shared their machine projects slower than
an idle machine would run.

    /usr/bin/python3 validation/bench/project_cluster.py MANIFEST... [--cores-per-node 2] [--nodes 1 10 100]
"""
import argparse
import heapq
import json


def jobs_of(path):
    m = json.load(open(path))
    driven = float(m["driven"]["wall_seconds"])
    replicas = [float(r["wall_seconds"]) for r in m["replicas"].values() if r.get("status") == "done"]
    if len(replicas) != len(m["replicas"]):
        raise SystemExit(f"{path}: {len(m['replicas']) - len(replicas)} replicas not done: no time to project from")
    return driven, replicas


def makespan(campaigns, cores):
    free = [0.0] * cores  # when each core is next free
    heapq.heapify(free)
    ready = []  # (-duration, ready_at, duration)
    pending = []  # replicas waiting for their driven run: (ready_at, duration)
    for driven, replicas in campaigns:
        heapq.heappush(ready, (-driven, 0.0, driven, replicas))
    end = 0.0
    while ready or pending:
        t = heapq.heappop(free)
        # jobs that are ready by t, else wait for the earliest to become ready
        pending.sort()
        while pending and pending[0][0] <= t:
            at, d = pending.pop(0)
            heapq.heappush(ready, (-d, at, d, None))
        if not ready:
            at, d = pending.pop(0)
            t = at
            heapq.heappush(ready, (-d, at, d, None))
        _, at, d, replicas = heapq.heappop(ready)
        start = max(t, at)
        finish = start + d
        end = max(end, finish)
        heapq.heappush(free, finish)
        for r in replicas or []:
            pending.append((finish, r))
    return end


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("manifests", nargs="+")
    ap.add_argument("--cores-per-node", type=int, default=2)
    ap.add_argument("--nodes", type=int, nargs="+", default=[1, 10, 100])
    a = ap.parse_args()
    campaigns = [jobs_of(p) for p in a.manifests]
    work = sum(d + sum(r) for d, r in campaigns)
    path = max(d + max(r, default=0.0) for d, r in campaigns)
    n_replicas = sum(len(r) for _, r in campaigns)
    print(f"{len(campaigns)} campaign(s), {n_replicas} replicas: {work / 3600:.2f} h of one core in all; "
          f"the longest driven run + replica {path / 3600:.2f} h (no number of nodes goes below it)")
    print("| nodes | cores | projected wall time | of the floor |")
    print("|---|---|---|---|")
    for n in a.nodes:
        cores = n * a.cores_per_node
        w = makespan(campaigns, cores)
        print(f"| {n} | {cores} | {w / 3600:.2f} h | {w / path:.2f} |")


if __name__ == "__main__":
    main()
