#!/usr/bin/python3
"""granref's recorded findings about LAMMPS, held against a fresh
`granref validate --code lammps` (docs/validation-of-other-codes.md).

    check_lammps_findings.py VALIDATE.json

Findings (Debian's lmp, pair gran/hooke and gran/hooke/history, the decks
granref writes):
  1. every check passes except those of normal_impact_grain_wall: grain-grain
     impacts, a sliding oblique impact and a frictional packing agree with
     granref's velocity Verlet to round-off;
  2. against a fixed sphere gran/hooke rebounds with the restitution of its one
     gamma_n, not with e: the deck takes gamma_n = eta_gg / m_eff,gg
     (grain-grain exact), so against a fixed sphere (m_eff = m) the damping
     ratio is sqrt(2) zeta and
        e' = exp(-pi sqrt(2) zeta / sqrt(1 - 2 zeta^2)) = 0.8343 for e = 0.88;
     each impact must lie within 2 gamma_n dt of e' (the dashpot's jump at the
     start and end of a contact, as for e itself), and outside granref's own
     tolerance around e (else the finding is gone).
Fails, naming the check, if LAMMPS or granref changes either.
"""
import json
import math
import sys

E, K_N, DT = 0.88, 1000.0, 5e-3


def main(path):
    doc = json.load(open(path))
    bad = []
    if doc.get("code") != "lammps":
        bad.append(f"{path} is the report of code {doc.get('code')!r}, not lammps")
    zeta = -math.log(E) / math.sqrt(math.pi ** 2 + math.log(E) ** 2)
    eta_gg = 2 * zeta * math.sqrt(0.5 * K_N)
    gamma_n = eta_gg / 0.5
    z = math.sqrt(2) * zeta
    e_lammps = math.exp(-math.pi * z / math.sqrt(1 - z * z))
    tol = 2 * gamma_n * DT
    names = {c["name"] for c in doc["cases"]}
    for need in ("normal_impact_grain_grain", "normal_impact_grain_wall", "oblique_impact_sliding", "packing_forces"):
        if need not in names:
            bad.append(f"case {need} is not in the report (run every case)")
    for case in doc["cases"]:
        if "error" in case:
            bad.append(f"{case['name']}: did not run: {case['error']}")
            continue
        for c in case["checks"]:
            where = f"{case['name']}: {c['quantity']}"
            if case["name"] != "normal_impact_grain_wall":
                if not c["pass"]:
                    bad.append(f"{where}: fails ({c['measured']!r} against {c['expected']!r} +- {c['tolerance']!r})")
            elif not c["pass"] and "vs velocity Verlet" not in c["quantity"]:
                if not abs(c["measured"] - e_lammps) <= tol:
                    bad.append(f"{where}: {c['measured']:.6f}, gran/hooke's one gamma_n predicts {e_lammps:.6f} +- {tol:.4f}")
            elif c["pass"]:
                bad.append(f"{where}: passes now; the recorded finding (e' = {e_lammps:.4f} against a fixed sphere) is gone")
    for b in bad:
        print("FAIL", b)
    print(f"LAMMPS findings: {len(bad)} differences (grain-wall e' = {e_lammps:.4f} +- {tol:.4f})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
