#!/usr/bin/python3
"""LAMMPS as a code behind granref's adapter protocol: the example adapter
(docs/validation-of-other-codes.md, "Bringing your own code").

    granref validate --code cmd --damping-convention mass_velocity \\
        --run "/usr/bin/python3 $PWD/validation/adapters/lammps.py {case_dir}"

For one case: reads CASE_DIR/case.json (protocol granref-adapter/1) and
writes CASE_DIR/in.adapter, a LAMMPS deck of the law it describes that
reads scene.data, dumps dump.forces (and prints plate.series) as the
protocol asks, and runs it with `lmp` (the program in $LMP, else lmp on
PATH). A case LAMMPS' gran styles cannot express gets CASE_DIR/not_run.txt
with the reason, and exit 0. It builds the deck from case.json alone, as
another code's adapter would: that it gives granref's built-in LAMMPS
runner's table (ctest crosscode_adapter_lammps) shows the protocol carries
everything a code needs.
"""
import json
import os
import subprocess
import sys


def not_run(case_dir, why):
    with open(os.path.join(case_dir, "not_run.txt"), "w") as f:
        f.write(why + "\n")
    sys.exit(0)


def one_gamma_n(law, present):
    """LAMMPS' gran styles take one gamma_n, eta = m_eff gamma_n for every pair
    (of the atom types present); None where the pairs' eta / m_eff differ."""
    if law["damping"] == "mass_velocity":
        return law["gamma_n"]
    ratios = {law["eta_n"][a - 1][b - 1] / law["m_eff"][a - 1][b - 1] for a in present for b in present
              if law["interacts"][a - 1][b - 1] and law["m_eff"][a - 1][b - 1] > 0}
    if len(ratios) > 1:
        return None
    return ratios.pop() if ratios else law["gamma_n"]


def pair_style(law, gamma_n):
    """The deck's pair style lines and the same law as fix wall/gran's style."""
    t, r = law["tangential"], law["rolling"]
    # limit_damping (the normal force set to 0 where it would pull) after the law, in every style
    limit = " limit_damping" if law["limit_damping"] else ""
    if r["model"] != "none":
        if law["normal"] != "hooke":
            return None, None
        l = (f"hooke {law['k_n']!r} {gamma_n!r} tangential linear_history {t['k_t']!r} {t['gamma_t'] / gamma_n!r} "
             f"{t['mu']!r} damping mass_velocity rolling sds {r['k_r']!r} {r['gamma_r']!r} {r['mu_r']!r}{limit}")
        return f"pair_style granular\npair_coeff * * {l}\n", "granular " + l
    if law["normal"] == "hertz":  # gran/hertz/history's coefficients are granref's times 2/d
        f = 2.0 / law["d"]
        l = f"{f * law['k_n']!r} {f * t['k_t']!r} {f * gamma_n!r} {f * t['gamma_t']!r} {t['mu']!r} 1{limit}"
        return f"pair_style gran/hertz/history {l}\npair_coeff * *\n", "hertz/history " + l
    if t["model"] == "history":
        l = f"{law['k_n']!r} {t['k_t']!r} {gamma_n!r} {t['gamma_t']!r} {t['mu']!r} 1{limit}"
        return f"pair_style gran/hooke/history {l}\npair_coeff * *\n", "hooke/history " + l
    l = f"{law['k_n']!r} 0.0 {gamma_n!r} 0.0 0.0 0{limit}"
    return f"pair_style gran/hooke {l}\npair_coeff * *\n", "hooke " + l


def material_law(law, a, b, explicit):
    """pair granular's hertz/material arguments for materials a and b (0-based):
    a material with itself as E e nu (LAMMPS derives E* and G*); a pair of two,
    or a wall's, with E* and 8 G* given (E = 2 E*, nu = 0, mindlin's k_t = 8 G*),
    since LAMMPS mixes two materials otherwise (docs/model.md)."""
    A, B = law["materials"][a], law["materials"][b]
    e_star = 1.0 / ((1.0 - A["nu"] * A["nu"]) / A["E"] + (1.0 - B["nu"] * B["nu"]) / B["E"])
    g_star = 1.0 / (2.0 * (2.0 - A["nu"]) * (1.0 + A["nu"]) / A["E"] + 2.0 * (2.0 - B["nu"]) * (1.0 + B["nu"]) / B["E"])
    k_hertz, k_mindlin = 4.0 / 3.0 * e_star, 8.0 * g_star
    own = a == b and not explicit
    t = law["tangential"]
    normal = (f"hertz/material {A['E']!r} {law['tsuji_e']!r} {A['nu']!r}" if own
              else f"hertz/material {2.0 * (0.75 * k_hertz)!r} {law['tsuji_e']!r} 0.0")
    tangential = (f"tangential mindlin {'NULL' if own else repr(k_mindlin)} {law['gamma_t_ratio']!r} {t['mu']!r}"
                  if t["mu"] > 0 else "tangential linear_nohistory 0.0 0.0")
    return normal + " damping tsuji " + tangential + (" limit_damping" if law["limit_damping"] else "")


def material_deck(c):
    """hertz_material (pair granular, tsuji, mindlin): atom type k is material k,
    every atom a grain; a wall's law per material (fix wall/gran has one law per group)."""
    law, n = c["law"], len(c["law"]["materials"])
    if c["plate"] or c["fixed_spheres"]:
        return None
    out = f"group grains type 1:{n}\n" + "".join(f"group grains_{k} type {k + 1}\n" for k in range(n))
    out += "pair_style granular\n"
    out += "".join(f"pair_coeff {a + 1} {b + 1} {material_law(law, a, b, False)}\n" for a in range(n) for b in range(a, n))
    walls = ""
    for k, w in enumerate(c["walls"]):
        plane = f"zplane {w['z']!r} NULL" if w["side"] == "floor" else f"zplane NULL {w['z']!r}"
        walls += "".join(f"fix wall{k}_{m} grains_{m} wall/gran granular {material_law(law, m, w['material'], True)} "
                         f"{plane}\n" for m in range(n))
    return out, walls


def deck(c, case_dir):
    law, run = c["law"], c["run"]
    pz = c["periodic"][2]
    d = ["# LAMMPS deck written by validation/adapters/lammps.py from case.json",
         "units lj", "atom_style sphere", "dimension 3", f"boundary p p {'p' if pz else 'm'}", "newton on",
         "comm_modify vel yes", f"read_data {c['data_file']}"]
    walls = None
    if law["normal"] == "hertz_material":
        lines = material_deck(c)
        if lines is None:
            not_run(case_dir, "this adapter writes hertz_material for grains and walls only (no plates, no fixed spheres)")
        lines, walls = lines
        out = "\n".join(d) + "\n" + lines
        out += f"neighbor {run['skin']!r} bin\nneigh_modify delay 0 every 1 check yes\n"
    else:
        if law["tangential"]["model"] == "mindlin":
            not_run(case_dir, "tangential mindlin composes with hertz_material only")
        gamma_n = one_gamma_n(law, c["types_present"])
        if gamma_n is None:
            not_run(case_dir, "every pair has its own eta (damping restitution): LAMMPS' gran styles take one gamma_n; "
                              "run with --damping-convention mass_velocity")
        lines, wall_law = pair_style(law, gamma_n)
        if lines is None:
            not_run(case_dir, "a rolling model is written with pair granular's hooke only")
        d += ["group grains type 1", "group bottom type 2", "group top type 3"]
        out = "\n".join(d) + "\n" + lines
        out += f"neighbor {run['skin']!r} bin\nneigh_modify delay 0 every 1 check yes exclude type 2 2 exclude type 3 3\n"
    out += f"timestep {run['dt']!r}\n"
    plate = c["plate"]
    if plate:
        n, s = plate["members"], plate["spring"]
        out += f"variable Xend equal {s['end_at_t0']!r}+{s['V_d']!r}*time\n"
        out += f"variable fx equal {s['k_m']!r}*(v_Xend-xcm(top,x))/{n}\n"
        out += f"variable fz equal {plate['force_z'] / n!r}\n"
        out += "fix drive top addforce v_fx 0.0 v_fz\n"
        out += "fix plate top rigid single force * on off on torque * off off off\n"
        if run["series_every"] > 0:
            out += (f"variable pstep equal step\nvariable pX equal xcm(top,x)\nvariable pVX equal vcm(top,x)\n"
                    f"variable pF equal {s['k_m']!r}*(v_Xend-xcm(top,x))\n")
            out += (f"fix series all print {run['series_every']} \"${{pstep}} ${{pX}} ${{pVX}} ${{pF}}\" file plate.series "
                    f"screen no title \"# step X VX F_spring\"\n")
    out += "fix move grains nve/sphere\n"
    if walls is not None:
        out += walls
    else:
        for k, w in enumerate(c["walls"]):
            plane = f"zplane {w['z']!r} NULL" if w["side"] == "floor" else f"zplane NULL {w['z']!r}"
            out += f"fix wall{k} grains wall/gran {wall_law} {plane}\n"
    g = c["gravity"]
    g_mag = sum(x * x for x in g) ** 0.5
    if g_mag > 0:
        out += f"fix gravity grains gravity {g_mag!r} vector {g[0]!r} {g[1]!r} {g[2]!r}\n"
    if c["fixed_spheres"]:
        out += "fix still bottom freeze\n"
    if run["dump_every"] > 0:
        out += (f"dump forces all custom {run['dump_every']} dump.forces id type x y z vx vy vz omegax omegay omegaz "
                f"fx fy fz tqx tqy tqz\ndump_modify forces sort id format float %.17g\n")
    out += f"thermo 1000\nthermo_style custom step time ke pe\nrun {run['steps']}\n"
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    case_dir = sys.argv[1]
    with open(os.path.join(case_dir, "case.json")) as f:
        c = json.load(f)
    if c.get("protocol") != "granref-adapter/1":
        sys.exit(f"{case_dir}/case.json: protocol {c.get('protocol')!r}, this adapter reads granref-adapter/1")
    with open(os.path.join(case_dir, "in.adapter"), "w") as f:
        f.write(deck(c, case_dir))
    lmp = os.environ.get("LMP", "lmp")
    r = subprocess.run([lmp, "-in", "in.adapter", "-log", "log.lammps", "-screen", "none"], cwd=case_dir)
    sys.exit(r.returncode)


if __name__ == "__main__":
    main()
