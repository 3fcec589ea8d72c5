#!/usr/bin/python3
"""Yade as a code behind granref's adapter protocol (docs/validation-of-other-
codes.md, "Bringing your own code" and "Yade"): the protocol's second adapter.

    granref validate --code yade
    (the same: granref validate --code cmd --run '/usr/bin/python3 /path/to/yade.py {case_dir}')

Run by python3 with a case's folder: reads CASE_DIR/case.json (protocol
granref-adapter/1). A case Yade's laws cannot express gets
CASE_DIR/not_run.txt with the reason, and exit 0. Otherwise it runs itself
inside Yade (`yade -n -x yade.py CASE_DIR`; the program in $YADE, else yade
on PATH), which reads scene.data, advances it and writes dump.forces.

What it writes, and why (Yade 2023.02a, pkg/dem/HertzMindlin.cpp and
pkg/dem/ViscoelasticPM.cpp):
  hertz_material: Law2_ScGeom_MindlinPhys_Mindlin with
  Ip2_FrictMat_FrictMat_MindlinPhys, one FrictMat per material (E, nu,
  friction angle atan(mu)).
  - Its normal dashpot with betan: c_n = 2 betan sqrt(m* k_n), k_n = (3/2)
    kno delta^(1/2), is Tsuji's eta = alpha sqrt(m* kno) delta^(1/4) at
    betan = alpha / sqrt(6) (alpha the polynomial of LAMMPS and granref);
    betas = 0: no tangential dashpot (granref's gamma_t_ratio = 0).
  - kno = (4/3) E* sqrt(R*) and kso = 8 G* sqrt(R*) set on every contact at
    every step to the pair's own: Yade's Ip2 takes a wall's R* as R/2 (the
    wall a sphere of the grain's radius) and mixes G as the mean of the two,
    where granref (and LAMMPS) take R and G*; Yade's own runs of the Chung-Ooi
    tests set kno and kso the same way. A contact's first step runs on Ip2's
    values (the law is read before a Python hook can reach it).
  hooke: Law2_ScGeom_ViscElPhys_Basic with Ip2_ViscElMat_ViscElMat_ViscElPhys,
  one ViscElMat for the grains and one for the fixed spheres (dynamic =
  False). Ip2 mixes two materials' kn, ks, cn harmonically (1/k = 1/k_1 +
  1/k_2, a 0 counting as absent), so each material has kn = 2 k_n and ks =
  2 k_t, and the dashpots are solved from the case's eta_n (linear_dashpots).
  Both: NewtonIntegrator is leapfrog: velocities at half steps. The initial
    velocities are set half a step back (v_0 - a_0 dt/2, a_0 from a force
    evaluation without motion), and the dump's are brought to the step
    (v_{N-1/2} + a_N dt/2, a_N from another such evaluation), so that the
    protocol's states are velocity Verlet's. (Each such evaluation runs the
    law once more, which also adds one increment to the shear histories: a
    case dumped only at its end, as every case granref runs here is, is not
    changed by it; one with dumps inside a contact would be, by one step's
    increment.)
What it cannot express (NOT RUN): model H (Yade has no Silbert law); a
damped unclamped normal force (both laws set the normal force to 0 where
the dashpot would pull); a tangential dashpot (both add it only while
sticking); rolling resistance; plates; walls with hooke, fixed spheres with
hertz_material; dashpots harmonic mixing cannot give, and grains of their
own sizes with a dashpot (one cn per pair of materials). What it runs as
Yade has it, for the validation to show (docs: the findings): the Mindlin
shear force is incremental, F_t <- F_t - k_t(delta) du with the stiffness of
the moment, where granref's and LAMMPS' mindlin is k_t(delta) xi on the
whole displacement; and Yade takes a contact's point at the middle of the
overlap (the lever R - delta/2 between spheres, R - delta on a plane). The
box's periodic x and y are not set up: the scene runs in an open box, and
the run fails if a particle comes within a diameter of a periodic face.
"""
import json
import math
import os
import shutil
import subprocess
import sys


def not_run(case_dir, why):
    with open(os.path.join(case_dir, "not_run.txt"), "w") as f:
        f.write(why + "\n")
    sys.exit(0)


def what_yade_cannot(c):
    """The reason Yade's laws cannot express case.json c, or None."""
    law = c["law"]
    if law["normal"] == "hertz_material":
        return what_mindlin_cannot(c)
    if law["normal"] == "hooke":
        return what_linear_cannot(c)
    return (f"Yade has no {law['normal']} law (Silbert's model H scales spring and dashpot by sqrt(delta/d)); this "
            "adapter writes Law2_ScGeom_MindlinPhys_Mindlin for hertz_material and Law2_ScGeom_ViscElPhys_Basic for "
            "hooke")


def what_mindlin_cannot(c):
    law = c["law"]
    if not law["limit_damping"]:
        return ("Yade's Mindlin law always clamps the normal force at 0 where its dashpot would pull: an unclamped "
                "law (contact.clamp = false) is not Yade's")
    if law["tangential"]["mu"] > 0 and law["gamma_t_ratio"] != 0:
        return "Yade's Mindlin law adds a tangential dashpot only while the contact sticks: gamma_t_ratio must be 0"
    if law["rolling"]["model"] != "none":
        return "rolling resistance is not written by this adapter"
    if c["plate"] or c["fixed_spheres"]:
        return "plates and fixed spheres are not written by this adapter for hertz_material"
    return None


def what_linear_cannot(c):
    law = c["law"]
    damped = any(eta != 0 for row in law["eta_n"] for eta in row)
    if damped and not law["limit_damping"]:
        return ("Yade's linear law (Law2_ScGeom_ViscElPhys_Basic) sets the normal force to 0 where its dashpot would "
                "pull: a damped unclamped law (contact.clamp = false) is not Yade's")
    if damped and law["own_sizes"]:
        return ("Yade's linear law takes one normal dashpot per pair of materials: grains of their own sizes give "
                "every pair its own eta_n")
    tangential = law["tangential"]
    if tangential["model"] not in ("none", "history"):
        return f"the tangential model {tangential['model']} is not written by this adapter"
    if tangential["mu"] > 0 and tangential["gamma_t"] != 0:
        return ("Yade's linear law adds its tangential dashpot only while the contact sticks, outside the Coulomb "
                "limit: gamma_t must be 0")
    if law["rolling"]["model"] != "none":
        return "rolling resistance is not written by this adapter"
    if c["plate"]:
        return "plates are not written by this adapter"
    if c["walls"]:
        return "walls with the hooke law are not written by this adapter"
    if linear_dashpots(law) is None:
        return ("Yade's linear law mixes two materials' dashpots harmonically, 1/c = 1/c_1 + 1/c_2: no pair of "
                f"materials gives this case's eta_n (grain-grain, grain-fixed) = {law['eta_n'][0][0]!r}, "
                f"{law['eta_n'][0][1]!r}")
    return None


def linear_dashpots(law):
    """cn of the grains' and the fixed spheres' ViscElMat that Yade's harmonic mixing (contactParameterCalculation:
    1/c = 1/c_1 + 1/c_2, a 0 counting as absent) turns into the case's eta_n, or None where none does."""
    eta_gg, eta_gf = abs(law["eta_n"][0][0]), abs(law["eta_n"][0][1])
    c_grain = 2.0 * eta_gg  # grain-grain: c / 2
    if eta_gf == 0.0 and c_grain == 0.0:
        return 0.0, 0.0
    if not law["interacts"][0][1]:
        return c_grain, 0.0
    if c_grain == 0.0:
        return None  # a grain-grain pair without dashpot cannot mix into a damped grain-fixed pair
    if abs(eta_gf - c_grain) <= 1e-15 * c_grain:
        return c_grain, 0.0  # one c alone: the fixed spheres' material without dashpot
    if eta_gf < c_grain:
        return c_grain, 1.0 / (1.0 / eta_gf - 1.0 / c_grain)
    return None


def tsuji_alpha(e):
    """Tsuji's fit as LAMMPS' pair granular and granref take it (contact/hertz_material.hpp)."""
    e2 = e * e
    e3, e4, e5, e6 = e2 * e, e2 * e2, e2 * e2 * e, e2 * e2 * e2
    return 1.2728 - 4.2783 * e + 11.087 * e2 - 22.348 * e3 + 27.467 * e4 - 18.022 * e5 + 4.8218 * e6


def pair_moduli(law, a, b):
    """(4/3) E* and 8 G* of materials a and b (0-based), granref's formulas."""
    A, B = law["materials"][a], law["materials"][b]
    e_star = 1.0 / ((1.0 - A["nu"] * A["nu"]) / A["E"] + (1.0 - B["nu"] * B["nu"]) / B["E"])
    g_star = 1.0 / (2.0 * (2.0 - A["nu"]) * (1.0 + A["nu"]) / A["E"] + 2.0 * (2.0 - B["nu"]) * (1.0 + B["nu"]) / B["E"])
    return 4.0 / 3.0 * e_star, 8.0 * g_star


def read_data(path):
    """scene.data (atom_style sphere): atoms {id: (type, diameter, density, x, y, z)}, velocities
    {id: (vx, vy, vz, wx, wy, wz)}, the box's bounds."""
    atoms, vel, box, section = {}, {}, {}, None
    with open(path) as f:
        for line in f:
            words = line.split("#")[0].split()
            if not words:
                continue
            if len(words) == 4 and words[2].endswith("lo") and words[3].endswith("hi"):
                box[words[2][0]] = (float(words[0]), float(words[1]))
            elif words[0] in ("Atoms", "Velocities"):
                section = words[0]
            elif section == "Atoms" and len(words) >= 7:
                atoms[int(words[0])] = (int(words[1]), *map(float, words[2:7]))
            elif section == "Velocities" and len(words) >= 7:
                vel[int(words[0])] = tuple(map(float, words[1:7]))
    return atoms, vel, box


def write_frame(out, step, box, rows):
    out.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\nITEM: BOX BOUNDS pp pp mm\n")
    for k in "xyz":
        out.write(f"{box[k][0]!r} {box[k][1]!r}\n")
    out.write("ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz\n")
    for r in rows:
        out.write(" ".join(repr(float(v)) if i > 1 else str(v) for i, v in enumerate(r)) + "\n")


def inside_yade(case_dir):  # pragma: no cover - runs in Yade's interpreter
    import builtins
    from yade.utils import sphere, wall
    from yade.wrapper import (FrictMat, ViscElMat, ForceResetter, InsertionSortCollider, Bo1_Sphere_Aabb,
                              Bo1_Wall_Aabb, InteractionLoop, Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom,
                              Ip2_FrictMat_FrictMat_MindlinPhys, Law2_ScGeom_MindlinPhys_Mindlin,
                              Ip2_ViscElMat_ViscElMat_ViscElPhys, Law2_ScGeom_ViscElPhys_Basic, NewtonIntegrator,
                              PyRunner)
    O = builtins.O  # Yade's simulation, which its interpreter puts among the builtins
    c = json.load(open(os.path.join(case_dir, "case.json")))
    law, run = c["law"], c["run"]
    mu = law["tangential"]["mu"]
    linear = law["normal"] == "hooke"
    if linear:
        # Per body kind (grain, fixed sphere), mixed harmonically into each pair's kn, ks, cn: 2 k_n and 2 k_t
        # give k_n and k_t to every pair; the dashpots as linear_dashpots() solves them.
        c_grain, c_fixed = linear_dashpots(law)
        k_t = law["tangential"]["k_t"] if mu > 0 else 0.0
        mats = [O.materials.append(ViscElMat(kn=2.0 * law["k_n"], ks=2.0 * k_t, cn=cn, cs=0.0, density=1.0,
                                             frictionAngle=math.atan(mu)))
                for cn in (c_grain, c_fixed)]
        material_of_type = {1: mats[0], 2: mats[1]}
    else:
        mats = [O.materials.append(FrictMat(young=m["E"], poisson=m["nu"], density=1.0, frictionAngle=math.atan(mu)))
                for m in law["materials"]]
        material_of_type = {t + 1: mats[t] for t in range(len(mats))}
    atoms, vel, box = read_data(os.path.join(case_dir, c["data_file"]))
    ids = sorted(atoms)
    body_of, material_of, radius_of = {}, {}, {}
    for i in ids:
        t, d, rho, x, y, z = atoms[i]
        fixed = linear and t == 2
        b = sphere((x, y, z), 0.5 * d, material=material_of_type[t], fixed=fixed)
        if not fixed:
            m = rho * math.pi * d ** 3 / 6.0
            b.state.mass = m
            I = 0.4 * m * (0.5 * d) ** 2
            b.state.inertia = (I, I, I)
        k = O.bodies.append(b)
        body_of[i], material_of[k], radius_of[k] = k, t - 1, 0.5 * d
        v = vel.get(i, (0.0,) * 6)
        b.state.vel, b.state.angVel = v[0:3], v[3:6]
    wall_material = {}
    for w in c["walls"]:
        k = O.bodies.append(wall(position=w["z"], axis=2, sense=1 if w["side"] == "floor" else -1,
                                 material=mats[w["material"]]))
        wall_material[k] = w["material"]
    alpha = tsuji_alpha(law["tsuji_e"]) if not linear else 0.0
    betan = alpha / math.sqrt(6.0)
    constants = {}

    def own_constants():
        """The pair's own kno and kso (granref's R* and G*), on every real contact."""
        for I in O.interactions:
            if not I.isReal:
                continue
            a, b = I.id1, I.id2
            if a in wall_material or b in wall_material:
                g, w = (b, a) if a in wall_material else (a, b)
                key, R = (material_of[g], wall_material[w]), radius_of[g]
            else:
                key, R = (material_of[a], material_of[b]), radius_of[a] * radius_of[b] / (radius_of[a] + radius_of[b])
            if key not in constants:
                constants[key] = pair_moduli(law, *key)
            k_hertz, k_mindlin = constants[key]
            I.phys.kno = k_hertz * math.sqrt(R)
            I.phys.kso = k_mindlin * math.sqrt(R)
            I.phys.betan, I.phys.betas = betan, 0.0

    newton = NewtonIntegrator(damping=0.0, gravity=tuple(c["gravity"]))
    if linear:
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                                     [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
                     newton]
    else:
        O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
                     InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                                     [Ip2_FrictMat_FrictMat_MindlinPhys(betan=betan, betas=0.0)],
                                     [Law2_ScGeom_MindlinPhys_Mindlin()]),
                     PyRunner(command="own_constants()", iterPeriod=1), newton]
        builtins.own_constants = own_constants  # PyRunner's command runs in Yade's namespace
    O.dt = run["dt"]

    def forces_here():
        """The forces and torques at the present positions, nothing moved."""
        newton.dead = True
        O.step()
        newton.dead = False
        return {k: (O.forces.f(k), O.forces.t(k)) for k in body_of.values()}

    def half_step(sign):
        """Velocities moved by sign * a dt / 2 (a from forces_here)."""
        f = forces_here()
        g = c["gravity"]
        for k, (F, T) in f.items():
            if not O.bodies[k].dynamic:
                continue  # a fixed sphere never moves
            s = O.bodies[k].state
            s.vel = tuple(s.vel[j] + sign * 0.5 * O.dt * (F[j] / s.mass + g[j]) for j in range(3))
            s.angVel = tuple(s.angVel[j] + sign * 0.5 * O.dt * T[j] / s.inertia[j] for j in range(3))
        return f

    def frame(f):
        rows = []
        for i in ids:
            k = body_of[i]
            s = O.bodies[k].state
            F, T = f[k]
            rows.append([i, atoms[i][0], *s.pos, *s.vel, *s.angVel, *F, *T])
            for j, axis in enumerate("xy"):
                lo, hi = box[axis]
                if not (lo + 2 * radius_of[k] <= s.pos[j] <= hi - 2 * radius_of[k]):
                    sys.exit(f"yade adapter: atom {i} came within a diameter of the periodic {axis} face, which "
                             "this adapter does not set up (an open box)")
        return rows

    with open(os.path.join(case_dir, "dump.forces.partial"), "w") as out:
        f0 = half_step(-1.0)  # leapfrog's v_{-1/2}: velocity Verlet's first half step taken back
        # the frame at step 0: the state as given, with its forces
        write_frame(out, 0, box, [[i, atoms[i][0], *O.bodies[body_of[i]].state.pos, *vel.get(i, (0.0,) * 6),
                                   *f0[body_of[i]][0], *f0[body_of[i]][1]] for i in ids])
        done, every = 0, run["dump_every"]
        while done < run["steps"]:
            n = min(every, run["steps"] - done) if every > 0 else run["steps"] - done
            O.run(n, True)
            done += n
            if every > 0 and (done % every == 0 or done == run["steps"]):
                f = half_step(+1.0)  # to the step's velocities
                rows = frame(f)
                write_frame(out, done, box, rows)
                half_step(-1.0)  # and back to leapfrog's (same positions: the same forces)
    os.replace(os.path.join(case_dir, "dump.forces.partial"), os.path.join(case_dir, "dump.forces"))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    case_dir = sys.argv[1]
    if "yade" in sys.modules or os.environ.get("GRANREF_YADE_INNER"):
        inside_yade(case_dir)
        return
    c = json.load(open(os.path.join(case_dir, "case.json")))
    if c.get("protocol") != "granref-adapter/1":
        sys.exit(f"{case_dir}/case.json: protocol {c.get('protocol')!r}, this adapter reads granref-adapter/1")
    why = what_yade_cannot(c)
    if why:
        not_run(case_dir, why)
    if c["run"]["series_every"] > 0:
        not_run(case_dir, "plate series are not written by this adapter")
    program = os.environ.get("YADE") or shutil.which("yade")
    if not program:
        sys.exit("yade adapter: no yade on PATH (apt-get install yade, or set $YADE)")
    env = dict(os.environ, GRANREF_YADE_INNER="1")
    with open(os.path.join(case_dir, "yade.out"), "w") as log:
        rc = subprocess.call([program, "-n", "-x", os.path.abspath(__file__), case_dir], cwd=case_dir, env=env,
                             stdout=log, stderr=subprocess.STDOUT)
    if rc != 0 or not os.path.exists(os.path.join(case_dir, "dump.forces")):
        sys.exit(f"yade adapter: yade exited {rc} without a dump (see {case_dir}/yade.out)")


if __name__ == "__main__":
    main()
