#!/usr/bin/python3
"""Which tangential force LIGGGHTS holds to the Coulomb limit, isolated on two
grains (docs/validation-of-other-codes.md, "What LIGGGHTS gets right and wrong").

    liggghts_coulomb.py GRANREF WORKDIR [LIGGGHTS]

(lmp, LAMMPS, is found on PATH as `granref validate --code lammps` finds it.)

Two equal grains (d = 1, m = 1) touch along x with overlap delta and slide
past each other along y at v_t, with no normal velocity and no spin; the
contact is new (no history). The law is hooke with k_n = 1000, k_t = 2/7 k_n,
gamma_t = 5 per unit m_eff, mu = 0.5. So |f_n| = k_n delta, and the tangential
force of a new contact is the dashpot's alone, D = m_eff gamma_t v_t.

At a state (no step taken) the contact has no tangential displacement yet.
granref and LAMMPS' gran/hooke/history (pair_gran_hooke_history.cpp: "if
(shrmag != 0.0) ... else fs1 = fs2 = fs3 = 0.0") bound the whole tangential
force, spring and dashpot, by mu |f_n|, and where there is no displacement to
cut back they set it to zero. LIGGGHTS 3.8 (tangential_model_history.h)
compares only the spring part k_t |xi| with mu |f_n| (|f_n| with its dashpot,
as granref's); below it, it adds the dashpot unbounded; above it, it rescales
the spring part and drops the dashpot. With xi = 0 the spring part is never
above, so LIGGGHTS' force is D whatever mu says. Two states, run through
`granref import-lammps` and `granref validate --code liggghts --state ...
--only state_forces`:

- below the limit (v_t = 0.1: D = 0.25 < mu k_n delta = 0.5): the forces
  agree to round-off; the torques differ by exactly the lever arm,
  delta / d = 1e-3 of the largest (LIGGGHTS applies the force at R - delta/2,
  granref at R);
- above it (v_t = 1: D = 2.5): granref's tangential force and torque are
  zero, LIGGGHTS' are D and (R - delta/2) D: the force deviates by
  D / (k_n delta) = 2.5 of the largest force (k_n delta), and the torque, whose
  expected value is zero, by (R - delta/2) D = 1.24875 (absolute).

Each measured deviation must equal its prediction to 1e-9 relative (the dump's
17 digits and a few roundings of terms of size 1; far below the 1e-3 the
lever arm alone would leave). The same above-limit state run by LAMMPS
(`--code lammps`) must agree with granref to validate's round-off bound
(1e-11). Exits 1, naming the state and quantity, if any differs. Without LIGGGHTS (no such program) it exits 1 too: a finding it
cannot check is not held.
"""
import json
import os
import subprocess
import sys

K_N, GAMMA_T, MU, DELTA, M_EFF = 1000.0, 5.0, 0.5, 1e-3, 0.5

CASE = f"""# two grains, hooke with history (see liggghts_coulomb.py)
[contact]
normal = "hooke"
k_n = {K_N!r}
damping = "mass_velocity"
gamma_n = 10.0
mu = {MU!r}
kt_over_kn = 0.2857142857142857
gamma_t = {GAMMA_T!r}
"""


def data_file(v_t):
    rho = 6.0 / 3.141592653589793  # mass 1 for diameter 1
    return f"""two grains at a new contact, sliding along y (liggghts_coulomb.py)

2 atoms
1 atom types
-5 5 xlo xhi
-5 5 ylo yhi
-5 5 zlo zhi

Atoms # sphere

1 1 1.0 {rho!r} 0.0 0.0 0.0
2 1 1.0 {rho!r} {1.0 - DELTA!r} 0.0 0.0

Velocities

1 0.0 0.0 0.0 0.0 0.0 0.0
2 0.0 {v_t!r} 0.0 0.0 0.0 0.0
"""


def measured(granref, work, name, v_t, code, binary=None):
    d = os.path.join(work, f"{code}-{name}")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "two.data"), "w") as f:
        f.write(data_file(v_t))
    with open(os.path.join(d, "case.toml"), "w") as f:
        f.write(CASE)
    subprocess.run([granref, "import-lammps", "two.data", "case.toml", "-o", "two.ckpt"], cwd=d, check=True,
                   stdout=subprocess.DEVNULL)
    cmd = [granref, "validate", "--code", code, "--state", "two.ckpt", "--only", "state_forces", "-o", "out"]
    if binary:
        cmd += ["--bin", binary]
    rc = subprocess.run(cmd, cwd=d, stdout=subprocess.DEVNULL).returncode
    if rc not in (0, 1):  # 1: a check failed, as it must above the limit
        sys.exit(f"{name}: granref validate exited {rc}")
    with open(os.path.join(d, "out", "validate.json")) as f:
        report = json.load(f)
    (case,) = report["cases"]
    if case.get("error"):
        sys.exit(f"{name}: {case['error']}")
    return {c["quantity"].split(",")[0]: c["measured"] for c in case["checks"]}


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    granref, work = os.path.abspath(sys.argv[1]), sys.argv[2]
    liggghts = sys.argv[3] if len(sys.argv) == 4 else None
    f_n = K_N * DELTA
    states = {
        "below-limit": (0.1, {"force": 0.0, "torque": DELTA}),
        "above-limit": (1.0, {"force": M_EFF * GAMMA_T * 1.0 / f_n,
                              "torque": (0.5 - DELTA / 2) * M_EFF * GAMMA_T * 1.0}),
    }
    bad = []
    for name, (v_t, predicted) in states.items():
        got = measured(granref, work, name, v_t, "liggghts", liggghts)
        for q, want in predicted.items():
            # 1e-9 relative to the quantities' size 1 (see the docstring); a
            # prediction of 0 is held to the same absolute bound.
            ok = abs(got[q] - want) <= 1e-9 * max(1.0, abs(want))
            print(f"{name}: {q} deviation {got[q]:.10g}, predicted {want:.10g}: {'as predicted' if ok else 'DIFFERS'}")
            if not ok:
                bad.append(f"{name} {q}")
    # LAMMPS' gran/hooke/history holds granref's rule: zero above the limit.
    got = measured(granref, work, "above-limit", 1.0, "lammps")
    for q in ("force", "torque"):
        ok = got[q] <= 1e-11  # validate's own round-off bound at a state
        print(f"above-limit, LAMMPS: {q} deviation {got[q]:.3g}: {'agrees' if ok else 'DIFFERS'}")
        if not ok:
            bad.append(f"LAMMPS above-limit {q}")
    if bad:
        sys.exit("LIGGGHTS' Coulomb finding does not hold: " + ", ".join(bad))


if __name__ == "__main__":
    main()
