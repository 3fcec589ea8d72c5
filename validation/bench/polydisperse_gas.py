#!/usr/bin/python3
"""A gas of grains of many sizes as LAMMPS data files, for the cost of a
size ratio (docs/performance.md "The law owns its pair: its cost").

    /usr/bin/python3 validation/bench/polydisperse_gas.py OUT_DIR [--n 2000] [--phi 0.3]

Writes OUT_DIR/gas-<r>.data for the size ratios r = 1, 2, 5, 10: N grains of
radii uniform in [R0/sqrt(r), R0 sqrt(r)] (R0 = 1/2, one density: masses as
R^3), placed by random sequential addition (the largest first) in a cubic box
periodic in x, y and z at solid fraction phi, with Gaussian velocities of rms
0.3 per component and no spin (seed 7). Then, for each:

    granref import-lammps OUT_DIR/gas-<r>.data CASE --periodic-z -o gas-<r>.ckpt
    granref bench gas-<r>.ckpt --steps 1000
"""
import argparse
import math
import os
import random


def gas(n, phi, ratio, rnd):
    lo, hi = 0.5 / math.sqrt(ratio), 0.5 * math.sqrt(ratio)
    radii = sorted((rnd.uniform(lo, hi) for _ in range(n)), reverse=True)
    L = (sum(4.0 / 3.0 * math.pi * r ** 3 for r in radii) / phi) ** (1.0 / 3.0)
    nc = max(1, int(L // (2.0 * hi)))
    buckets, placed = {}, []

    def cell(x, y, z):
        return tuple(int(c / L * nc) % nc for c in (x, y, z))

    for r in radii:
        while True:
            x, y, z = (rnd.uniform(0.0, L) for _ in range(3))
            cx, cy, cz = cell(x, y, z)
            free = True
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for dz in (-1, 0, 1):
                        for a, b, c, s in buckets.get(((cx + dx) % nc, (cy + dy) % nc, (cz + dz) % nc), ()):
                            ex, ey, ez = (u - L * round(u / L) for u in (a - x, b - y, c - z))
                            free = free and ex * ex + ey * ey + ez * ez >= (r + s) ** 2
            if free:
                buckets.setdefault((cx, cy, cz), []).append((x, y, z, r))
                placed.append((x, y, z, r))
                break
    return L, placed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--phi", type=float, default=0.3)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for ratio in (1, 2, 5, 10):
        rnd = random.Random(7)
        L, placed = gas(a.n, a.phi, float(ratio), rnd)
        with open(os.path.join(a.out, f"gas-{ratio}.data"), "w") as f:
            f.write(f"polydisperse gas, size ratio {ratio}\n\n{a.n} atoms\n1 atom types\n")
            f.write(f"0 {L} xlo xhi\n0 {L} ylo yhi\n0 {L} zlo zhi\n\nAtoms # sphere\n\n")
            for i, (x, y, z, r) in enumerate(placed):
                f.write(f"{i + 1} 1 {2 * r} 1.909859317102744 {x} {y} {z}\n")
            f.write("\nVelocities\n\n")
            for i in range(a.n):
                f.write(f"{i + 1} {rnd.gauss(0, 0.3)} {rnd.gauss(0, 0.3)} {rnd.gauss(0, 0.3)} 0 0 0\n")
        print(f"size ratio {ratio}: box {L:.3f}")


if __name__ == "__main__":
    main()
