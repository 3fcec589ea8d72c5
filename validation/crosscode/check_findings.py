#!/usr/bin/python3
"""granref's recorded findings about another DEM code, held against a fresh
`granref validate --code CODE` (docs/validation-of-other-codes.md).

    check_findings.py VALIDATE.json [GRANREF.json]
    check_findings.py --as-yade VALIDATE.json validation/adapters/yade_findings.txt

GRANREF.json (`granref validate --code granref`) gives granref's own values
where a finding is stated relative to them (LIGGGHTS' spin ratio).

The report names its code. For each code the findings say which checks fail
(every other must pass) and, where a deviation is understood, what value it
must have. Fails, naming the check, if the code or granref changes any of it:
a finding that disappears fails too.

LAMMPS (Debian's lmp, pair gran/hooke, gran/hooke/history and, for the
hertz_ cases, gran/hertz/history):
  every check passes (homogeneous cooling, Silbert's model H and the clamped impacts, limit_damping,
  included). It is scored in its own
  damping convention: against a fixed sphere gran/hooke rebounds with the
  restitution of its one gamma_n, the deck's gamma_n = eta_gg / m_eff,gg, so
  with m_eff = m the damping ratio is sqrt(2) zeta and the expected e' =
  exp(-pi sqrt(2) zeta / sqrt(1 - 2 zeta^2)) = 0.8345 for e = 0.88: the
  normal_impact_grain_wall checks must expect exactly that.
LAMMPS, the Chung-Ooi tests (pair granular hertz/material, damping tsuji,
tangential mindlin, limit_damping; fix wall/gran granular for the plane):
  every check passes (and every measured value is granref's to 3e-13).
LIGGGHTS (Debian's liggghts 3.8, pair gran model hooke/stiffness tangential
history, absolute damping per type pair):
  the hertz_ cases are not run (export-liggghts writes the hooke law only,
  and says so); the Chung-Ooi tests (pair gran model hertz tangential
  history with material constants, fix wall/gran primitive for the plane)
  pass but for test 5's spins, which its lever R - delta/2 on the plane
  shortens: in gross sliding by half the force-weighted mean overlap over R
  (within 30%); the normal impacts, the homogeneous cooling and the driven stick-slip
  case pass (per-type damping: granref's law for every pair; the deck takes
  the plate's unwrapped position from fix rigid, since LIGGGHTS' group xcm
  of the rigid plate wraps at the periodic x face);
  oblique_impact_sliding (and its clamped twin) fails only against velocity Verlet, and its spin
  ratio is below granref's by the lever arm R - delta/2 LIGGGHTS applies the
  tangential force at: the relative difference of the spin ratios must lie
  within a factor 2 of delta_w / (2R) = (pi/4) v_n sqrt(m/k_n) / d, the
  force-weighted mean overlap of a half-sine contact over d; the packing's
  forces and torques and its trajectory differ, through the Coulomb limit of
  contacts at it (packing_forces: force and torque fail, velocities and
  positions of the state itself pass); oblique_impact_sticking passes its
  beta and fails only against velocity Verlet, by the same lever arm: the
  deviation must lie within a factor 3 of delta_w / (2R) (the arm also
  changes the sticking contact point's inertia, so no closer prediction).
"""
import json
import math
import sys

E, K_N, DT = 0.88, 1000.0, 5e-3
ZETA = -math.log(E) / math.sqrt(math.pi ** 2 + math.log(E) ** 2)
GAMMA_N = 2 * ZETA * math.sqrt(0.5 * K_N) / 0.5  # the deck's gamma_n: eta_gg / m_eff,gg
E_LAMMPS = math.exp(-math.pi * math.sqrt(2) * ZETA / math.sqrt(1 - 2 * ZETA ** 2))  # against a fixed sphere
TOL_LAMMPS = 2 * GAMMA_N * DT


SLIDING = ("oblique_impact_sliding", "oblique_impact_sliding_clamped")  # the sliding impact, unclamped and clamped


def lever_deviation(c):
    """None if an impact's deviation from velocity Verlet lies within 3x of the lever arm R - delta/2's
    prediction (lever_arm), else what differs (the arm also changes the contact point's inertia: no
    closer prediction)."""
    lever = lever_arm(c["quantity"])
    if lever / 3 <= c["measured"] <= 3 * lever:
        return None
    return f"deviation {c['measured']:.3g}; the lever arm R - delta/2 predicts {lever:.3g} (within 3x)"


def lever_arm(quantity):
    """delta_w / d = delta_w / (2R) at the check's impact speed ('... at v_n = V'): the
    force-weighted mean overlap of a half-sine contact, (pi/4) v_n sqrt(m/k_n), over d."""
    return (math.pi / 4) * float(quantity.split("= ")[1]) * math.sqrt(1.0 / K_N)


def lammps(case, c):
    """None if as recorded, else what differs."""
    if not c["pass"]:
        return "fails"
    if case["name"] == "normal_impact_grain_wall" and "vs velocity Verlet" not in c["quantity"]:
        if not abs(c["expected"] - E_LAMMPS) <= 1e-12:
            return f"expects {c['expected']:.6f}, gran/hooke's one gamma_n gives {E_LAMMPS:.6f}"
        if not abs(c["measured"] - E_LAMMPS) <= TOL_LAMMPS:
            return f"{c['measured']:.6f}, gran/hooke's one gamma_n predicts {E_LAMMPS:.6f} +- {TOL_LAMMPS:.4f}"
    return None


# Chung-Ooi test 5's spheres (R = 10 mm, v_n = 5 m/s, the plane 1000 times
# stiffer): delta_max / R by Hertz's closed form, and the force-weighted mean
# overlap of a Hertzian impact, 0.8176 delta_max (its scaled equation).
TEST5 = {"steel": (2.08e11, 0.30, 7850.0), "polyethylene": (1.0e9, 0.40, 1400.0)}
MEAN_OVERLAP = 0.8176


def test5_overlap(material):
    E, nu, rho = TEST5[material]
    R, v = 0.010, 5.0
    m = rho * 4.0 / 3.0 * math.pi * R ** 3
    e_star = 1.0 / ((1 - nu * nu) / E + (1 - nu * nu) / (1000 * E))
    return (15 * m * v * v / (16 * e_star * math.sqrt(R))) ** 0.4 / R


# LIGGGHTS' failing Chung-Ooi checks: test 5's spins, where its lever on the
# plane, R - delta/2, shortens the torque (gross sliding at v_t = 10 and 20
# m/s; and polyethylene's micro-slip point at 1 m/s, whose overlap is largest).
LIGGGHTS_CHUNG_OOI = {f"R w after / 5 m/s, {m}, v_t = 10" for m in TEST5} | \
                     {f"R w after / 5 m/s, {m}, v_t = 20" for m in TEST5} | \
                     {f"R w after / 5 m/s vs sliding, {m}, v_t = 20" for m in TEST5} | \
                     {"R w after / 5 m/s, polyethylene, v_t = 1"}


def liggghts(case, c, granref_spin):
    name, q = case["name"], c["quantity"]
    if name.startswith("chung_ooi_"):
        fails = name == "chung_ooi_5" and q in LIGGGHTS_CHUNG_OOI
        if fails == c["pass"]:
            return "passes now; the recorded deviation is gone" if fails else "fails"
        if fails and not c.get("known_difference"):
            return "fails without naming its documented reason (known_difference)"
        if fails and (q.endswith("v_t = 10") or q.endswith("v_t = 20")):
            material = q.split(", ")[1]
            rel, lever = 1.0 - c["measured"] / c["expected"], 0.5 * MEAN_OVERLAP * test5_overlap(material)
            if not (0.7 * lever <= rel <= 1.3 * lever):
                return f"spin short by {rel:.3g}; the lever R - delta/2 predicts {lever:.3g} (within 30%)"
        return None
    fails = (name in SLIDING + ("oblique_impact_sticking",) and "vs velocity Verlet" in q) or (
        name == "packing_trajectory") or (
        name == "packing_forces" and (q.startswith("force") or q.startswith("torque")))
    if fails and c["pass"]:
        return "passes now; the recorded deviation is gone"
    if fails and not c.get("known_difference"):
        return "fails without naming its documented reason (known_difference)"
    if not fails and not c["pass"]:
        return "fails"
    if name == "oblique_impact_sticking" and "vs velocity Verlet" in q and lever_deviation(c):
        return lever_deviation(c)
    if name in SLIDING and q.startswith("dw d / (5 |dv_t|) at v_n = "):
        lever = lever_arm(q)
        if (name, q) not in granref_spin:
            return "granref's own value of this check is missing (give its report)"
        rel = 1.0 - c["measured"] / granref_spin[(name, q)]
        if not (0.5 * lever <= rel <= 2.0 * lever):
            return f"spin ratio below granref's by {rel:.3g}; the lever arm R - delta/2 predicts {lever:.3g} (within 2x)"
    return None


# The cases Yade runs (validation/adapters/yade.py): the Chung-Ooi tests on its
# Hertz-Mindlin law, and on its linear law the hooke cases it can express (a
# clamped or undamped normal force, no tangential dashpot, no plate).
YADE_RUNS = {"normal_impact_clamped", "oblique_impact_sliding_clamped", "oblique_impact_sticking"} | \
    {f"chung_ooi_{k}" for k in range(1, 9)}


def yade(path, findings_path):
    """Yade behind validation/adapters/yade.py (`granref validate --code yade`,
    or --code cmd with the adapter): the checks that fail are exactly those
    recorded in findings_path, over the cases run, each naming its reason;
    tests 1-3 and the clamped impacts pass whole; against rigid-body sliding
    every v_t passes and every R w falls short (Yade's spin changes less: its
    lever on the plane is shorter than R); oblique_impact_sticking and
    oblique_impact_sliding_clamped fail only against velocity Verlet, by the
    contact point at R - delta/2 (within 3x of delta_w / (2R), as LIGGGHTS');
    every other case is NOT RUN with the adapter's reason."""
    doc = json.load(open(path))
    recorded = {l.strip() for l in open(findings_path) if l.strip() and not l.startswith("#")}
    ran = {c["name"] for c in doc["cases"] if "checks" in c and c["checks"]}
    bad = []
    for case in doc["cases"]:
        if "error" in case:
            bad.append(f"{case['name']}: did not run: {case['error']}")
            continue
        if case["name"] not in YADE_RUNS:
            if "not_run" not in case or not case["not_run"].startswith("adapter: "):
                bad.append(f"{case['name']}: ran on Yade; the finding is that the adapter cannot express it")
            continue
        if "not_run" in case:
            bad.append(f"{case['name']}: not run ({case['not_run']}); the adapter runs it")
            continue
        for c in case["checks"]:
            key = f"{case['name']} / {c['quantity']}"
            if c["pass"] and key in recorded:
                bad.append(f"{key}: passes now; the recorded deviation is gone")
            if not c["pass"] and key not in recorded:
                bad.append(f"{key}: fails ({c['measured']!r} against {c['expected']!r} +- {c['tolerance']:.3g})")
            if not c["pass"] and doc.get("code") == "yade" and not c.get("known_difference"):
                bad.append(f"{key}: fails without naming its documented reason (known_difference)")
            if case["name"] in ("chung_ooi_1", "chung_ooi_2", "chung_ooi_3", "normal_impact_clamped") and \
                    not c["pass"]:
                bad.append(f"{key}: a normal impact fails (Yade's normal law is granref's)")
            if case["name"] in ("oblique_impact_sticking", "oblique_impact_sliding_clamped") and \
                    "vs velocity Verlet" in c["quantity"] and lever_deviation(c):
                bad.append(f"{key}: {lever_deviation(c)}")
            if "vs sliding" in c["quantity"]:
                if c["quantity"].startswith("v_t") and not c["pass"]:
                    bad.append(f"{key}: the sliding impulse differs")
                if c["quantity"].startswith("R w") and not (c["measured"] - c["expected"]) * c["expected"] < 0:
                    bad.append(f"{key}: the spin change is not short of rigid-body sliding's")
    missing = {k for k in recorded if k.split(" / ")[0] in ran} - {
        f"{c['name']} / {k['quantity']}" for c in doc["cases"] for k in c.get("checks", [])}
    bad += [f"{k}: recorded, not in the report" for k in sorted(missing)]
    for b in bad:
        print("FAIL", b)
    print(f"yade findings: {len(bad)} differences")
    return 1 if bad else 0


def main(path, granref_path=None):
    doc = json.load(open(path))
    code = doc.get("code")
    if code == "yade":
        print(f"FAIL {path}: a Yade report is held to its findings file: check_findings.py --as-yade {path} "
              "validation/adapters/yade_findings.txt")
        return 1
    need = ["normal_impact_grain_grain", "normal_impact_grain_wall", "normal_impact_clamped", "oblique_impact_sliding",
            "oblique_impact_sliding_clamped", "oblique_impact_sticking",
            "packing_forces", "packing_trajectory", "hertz_normal_impact", "hertz_packing_forces",
            "hertz_packing_trajectory", "homogeneous_cooling", "stick_slip_short"] + \
        [f"chung_ooi_{k}" for k in range(1, 9)]
    bad = [f"case {n} is not in the report (run every case)" for n in need
           if n not in {c["name"] for c in doc["cases"]}]
    granref_spin = {}  # granref's own values of the spin checks (torque at R), (case, quantity) -> measured
    granref_chung_ooi = {}  # and of the Chung-Ooi tests, (case, quantity) -> measured
    if granref_path:
        for case in json.load(open(granref_path))["cases"]:
            if case["name"] in SLIDING:
                granref_spin.update({(case["name"], c["quantity"]): c["measured"] for c in case["checks"]})
            if case["name"].startswith("chung_ooi_"):
                granref_chung_ooi.update({(case["name"], c["quantity"]): c["measured"] for c in case["checks"]})
    for case in doc["cases"]:
        if "error" in case:
            bad.append(f"{case['name']}: did not run: {case['error']}")
            continue
        hertz = case["name"].startswith("hertz_")
        if code == "liggghts" and hertz:  # export-liggghts writes the hooke law only
            if "not_run" not in case or "only the hooke normal model" not in case["not_run"]:
                bad.append(f"{case['name']}: ran on LIGGGHTS; the finding is that its deck cannot carry model H "
                           "(update the findings)")
            continue
        chung_ooi = case["name"].startswith("chung_ooi_")
        if "not_run" in case:
            bad.append(f"{case['name']}: not run: {case['not_run']}")
            continue
        for c in case["checks"]:
            if code == "lammps" and chung_ooi:
                # pair granular and fix wall/gran run granref's law in granref's
                # order of operations: round-off, 1e-12 (the engines' own bound)
                g = granref_chung_ooi.get((case["name"], c["quantity"]))
                why = lammps(case, c)
                if why is None and g is None:
                    why = "granref's own value of this check is missing (give its report)"
                elif why is None and abs(c["measured"] - g) > 1e-12 * max(1.0, abs(g)):
                    why = f"measured {c['measured']!r}, granref {g!r}: not the same to round-off (1e-12)"
            elif code == "lammps":
                why = lammps(case, c)
            elif code == "liggghts":
                why = liggghts(case, c, granref_spin)
            else:
                why = None if c["pass"] else "fails (granref's own engines must pass every check)"
            if why:
                bad.append(f"{case['name']}: {c['quantity']}: {why}")
    for b in bad:
        print("FAIL", b)
    print(f"{code} findings: {len(bad)} differences")
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--as-yade":  # check_findings.py --as-yade VALIDATE.json FINDINGS.txt
        sys.exit(yade(sys.argv[2], sys.argv[3]))
    sys.exit(main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None))
