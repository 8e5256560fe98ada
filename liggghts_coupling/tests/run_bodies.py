#!/usr/bin/env python3
"""Multisphere bodies in the fluid: the real liggghts-lbm with the real fix multisphere, on scenes from physics.in.

    run_bodies.py CASE LIGGGHTS_LBM WORKDIR -- MPIRUN [MPIRUN ARGS...]

Lattice dx = 1e-4 m, rho = 1000 kg/m^3, dt_LB = timestep = 1e-3 s (1 lattice velocity = 0.1 m/s, 1 lattice force
= 1e-7 N). Bodies come from fix particletemplate/multisphere (template frame, `orientation template`) inserted once
by fix insert/pack in a region of 2e-12 m: LIGGGHTS places the body's Monte-Carlo centre of mass there, which
is off the exact one by up to ~1e-6 m (0.01 cell) for the templates below (ntry 1e6). Each case prints reference,
measured value and error.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from array_drag import HASIMOTO_C, TOUCHING_PAIR_ACROSS, TOUCHING_PAIR_ALONG, prolate_spheroid_axial  # noqa: E402
from run_e2e import Run, check, run_cases  # noqa: E402
from run_physics import dump_positions, report, scene, thermo  # noqa: E402


def body(name, spheres, centre, density=2500.0, vel=(0, 0, 0), omega=(0, 0, 0), fixed=False, seed=49979687, mstype=1):
    """LIGGGHTS commands inserting one multisphere body of spheres [(x, y, z, r)] [m] (template frame) with its
    centre of mass at centre [m], the template's orientation, velocity vel [m/s] and angular velocity omega.
    Each template of a scene needs its own multisphere type mstype."""
    s = " ".join("%.12g %.12g %.12g %.12g" % sp for sp in spheres)
    flags = " fflag off off off tflag off off off" if fixed else ""
    e = 1e-12
    lo = " ".join("%.15g %.15g" % (c - e, c + e) for c in centre)
    return ("fix t_{n} all particletemplate/multisphere 15485863 atom_type 1 density constant {rho} nspheres {k} "
            "ntry 1000000 spheres {s} type {mstype}{flags}\n"
            "fix d_{n} all particledistribution/discrete 67867967 1 t_{n} 1.0\n"
            "region r_{n} block {lo} units box volume_limit 1e-40\n"
            "fix i_{n} all insert/pack seed {seed} distributiontemplate d_{n} insert_every once overlapcheck no "
            "all_in no orientation template vel constant {v} omega constant {w} region r_{n} particles_in_region 1\n"
            ).format(mstype=mstype, n=name, rho=density, k=len(spheres), s=s, flags=flags, lo=lo, seed=seed,
                     v="%.12g %.12g %.12g" % vel, w="%.12g %.12g %.12g" % omega)


CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


# --- a fixed two-sphere clump in a periodic flow -----------------------------------------------------------------
#
#      +----------------------------+   periodic 30^3 cells, flow driven by a body force g along +x
#      |   -->      ___ ___         |   clump: spheres of radius R = 4 cells at +-A = +-3 cells from the centre,
#      |   -->     /   X   \        |   overlapping (lens), fixed (fflag/tflag off); axis along x (mirror-symmetric
#      |   -->     \___X___/        |   in y and z and fore-aft), or at 45 degrees in the xy plane
#      +----------------------------+
#
# A simple cubic array of clumps in Stokes flow (Re ~1e-4). The fluid starts at the steady superficial velocity
# U_s the middle of the drag bounds below predicts, so after 1500 steps the drag per velocity is quasi-steady.
#
# Drag along the axis (array_drag.py for the references). Isolated, the union has a Stokes radius a_s (drag
# 6 pi mu a_s U) between those of a body inside it and one around it (the drag grows with the body, Hill & Power
# 1956): inside, the two touching spheres of radius 3.5 cells at +-3.5 cells (each inside one sphere of the clump:
# 0.5 + 3.5 = 4), 2 x 0.6453 x 3.5 = 4.517 cells; around, the prolate spheroid of least drag containing the union,
# 5.20 cells (semi-axes 7.93 x 4.50 cells). The fluid sees a PSM surface 0.11 to 0.17 cells inside the geometric
# one (lbm/coupling/psm/psm_radius.h, d = 8 to 12 at tau 0.8): the inner body shrunk by 0.17 cells, 4.30 cells. In the array
# the drag is 6 pi mu a_s U / (1 - 2.8373 a_s / L + theta phi): the O(a/L) term holds for any body (Hasimoto), the
# O(phi) term is the sphere's (theta = 1) and depends on the shape: theta from 0 to 2. The force reported is
# (1 - phi) times that. Widened by the mean flow's distance from U_s (the unsteady part, as for the fixed sphere of
# run_physics). Loose: the array amplifies the 20 % between the Stokes radii by 1 / (1 - 2.8373 a_s / L) ~ 1.8, so
# the bounds span a factor 1.5 (measured: 23 % above the lower, 21 % below the upper); a wrong force scale or a 2x
# drag is far outside.
#
# At 45 degrees the body and the cubic box are symmetric under x <-> y, so the array's resistance tensor in the
# xy plane is [[s, d], [d, s]]: xi_along = s + d, xi_across = s - d, found from the measured force and the
# superficial velocity (U_x, U_y): the lateral force pushes the fluid sideways, so F_y alone is transient (zero in
# the steady state). Isolated, xi = xi_array / (1 + 2.8373 xi_array / L) (the O(phi) term cancels in the ratio).
# Bounds on xi_across / xi_along: two spheres resist broadside motion more, more so the farther apart: from 1 (one
# sphere) to 0.7247 / 0.6453 = 1.123 when they touch (the rigid pair, array_drag.py); here, at 1.5 R apart, below
# 1.134 (1 % for the first-order array correction) and above half the touching pair's excess, 1.061 (linear in the
# distance would give 1.092). Halving or doubling the lateral force falls outside.
R, A = 4e-4, 3e-4
CLUMP_CELLS = 30
CENTRE = (1.5e-3, 1.5e-3, 1.5e-3)  # on cell faces; on the rank cut x = 15 cells with 2 ranks
CLUMP_FORCE = 7e-4  # body force on the fluid [N/m^3]
TOUCHING = TOUCHING_PAIR_ACROSS / TOUCHING_PAIR_ALONG  # 1.123
ANISOTROPY = (1 + (TOUCHING - 1) / 2, 1.01 * TOUCHING)


def union_volume(r, a):
    """Volume [m^3] of two spheres of radius r at +-a, the lens counted once."""
    return 2 * 4 / 3. * math.pi * r ** 3 - math.pi * (2 * r - 2 * a) ** 2 * (4 * a * a + 8 * a * r) / (24 * a)


def clump_stokes_radius_bounds():
    """(lower, upper) Stokes radius [cells] of the clump as the fluid sees it: the touching pair inside it, shrunk
    by the PSM shift, and the prolate spheroid of least drag around it."""
    r, a = R / 1e-4, A / 1e-4
    lower = 2 * TOUCHING_PAIR_ALONG * ((r + a) / 2 - 0.17)
    x = np.linspace(-(r + a), r + a, 20001)
    radius = np.sqrt(np.clip(r * r - (np.abs(x) - a) ** 2, 0, None))  # of the union at x
    upper = min(prolate_spheroid_axial(c, np.max(radius / np.sqrt(1 - (x / c) ** 2)))
                for c in np.linspace(r + a + 0.01, 2 * (r + a), 400))
    return lower, upper


def clump_array_drag(a_s, theta, U):
    """Drag [N] reported for a body of Stokes radius a_s [cells] in the array at superficial velocity U [m/s]."""
    phi = union_volume(R, A) / (CLUMP_CELLS * 1e-4) ** 3
    return (1 - phi) * 6 * math.pi * 1e-3 * a_s * 1e-4 * U / (1 - HASIMOTO_C * a_s / CLUMP_CELLS + theta * phi)


def clump_steady_velocity():
    """U_s [m/s] at the middle of the bounds: g (L^3 - V) = reported drag."""
    phi = union_volume(R, A) / (CLUMP_CELLS * 1e-4) ** 3
    return CLUMP_FORCE * (CLUMP_CELLS * 1e-4) ** 3 * (1 - phi) / clump_array_drag(sum(clump_stokes_radius_bounds()) / 2,
                                                                                 1.0, 1.0)


HYDRO_DUMP = "dump h all custom 1500 dump.hydro id x y z f_lb[1] f_lb[2] f_lb[3] f_lb[4] f_lb[5] f_lb[6]\n" \
    "dump_modify h sort id format \"%d %.15g %.15g %.15g %.15g %.15g %.15g %.15g %.15g %.15g\"\n"


def body_torque(run, step):
    """Hydrodynamic torque [N m] of the body about its centre (the mean of its atoms' positions: the bodies here
    are symmetric about it), sum (x_i - x_c) x F_i + T_i, from the per-atom output of dump.hydro at step."""
    lines = run.read("dump.hydro").splitlines()
    i = lines.index("ITEM: TIMESTEP", lines.index(str(step)) - 1)
    n = int(lines[i + 3])
    atoms = [list(map(float, l.split()[1:])) for l in lines[i + 9:i + 9 + n]]
    xc = [sum(a[k] for a in atoms) / n for k in range(3)]
    T = [0.0, 0.0, 0.0]
    for a in atoms:
        r, F = [a[k] - xc[k] for k in range(3)], a[3:6]
        T[0] += r[1] * F[2] - r[2] * F[1] + a[6]
        T[1] += r[2] * F[0] - r[0] * F[2] + a[7]
        T[2] += r[0] * F[1] - r[1] * F[0] + a[8]
    return T


def fixed_clump_force(ctx, spheres, name, np=2, fix=""):
    """The last thermo row, the body torque about its centre and the run of a fixed clump in the flow."""
    r = Run(ctx, np, scene(EXTRA=body("c", spheres, CENTRE, fixed=True),
                           FIX="buoyancy no body_force %g 0 0 init_velocity %.6g 0 0 " % (CLUMP_FORCE,
                                                                                       clump_steady_velocity()) + fix,
                           INTEGRATE="fix ms all multisphere\n" + HYDRO_DUMP, STEPS="1500", THERMO="500"),
            name="in." + name.replace(" ", "_").replace(",", ""))
    r.expect_success()
    last = thermo(r)[-1]
    T = body_torque(r, 1500)
    print("%-28s F = (%.6g, %.3g, %.3g) N, body torque (%.3g, %.3g, %.3g) N m" %
          (name, last["fx"], last["fy"], last["fz"], T[0], T[1], T[2]))
    return last, T, r


def superficial_velocity(row):
    """(U_x, U_y) [m/s] of a fixed-clump run: fluid momentum / (rho L^3)."""
    return [row[k] / (1000.0 * (CLUMP_CELLS * 1e-4) ** 3) for k in ("Px", "Py")]


@case
def clump_drag_np2(ctx):
    aligned, _, run = fixed_clump_force(ctx, [(-A, 0, 0, R), (A, 0, 0, R)], "aligned", fix="output 1500 fluid")
    # The fluid sees the union (lens counted once), also across the rank cut x = 15 cells through the body's
    # centre, where each rank has one sphere as a ghost: the solid fraction written by `output` sums to the union
    # volume within the sampling error (0.2 %; the free, capped pair would give +0.4 %, both spheres +4.5 %).
    import h5py
    with h5py.File(run.path("fluid_00001500.h5"), "r") as f:
        volume = float(f["solid_fraction"][...].sum()) * 1e-12
    report("solid volume of the clump (union)", union_volume(R, A), volume, 2e-3)
    # The same union with a third sphere inside it (on the plane x = 0 its farthest points are sqrt(3^2 + 2.5^2)
    # = 3.9 < 4 cells from both centres) that takes the cells near the middle: the fluid sees the same shape.
    three, _, _ = fixed_clump_force(ctx, [(-A, 0, 0, R), (A, 0, 0, R), (0, 0, 0, 2.5e-4)], "aligned, 3 spheres")
    c = A / math.sqrt(2)
    oblique, torque, _ = fixed_clump_force(ctx, [(-c, -c, 0, R), (c, c, 0, R)], "45 degrees")
    fx = aligned["fx"]
    check(fx > 0, "drag along the flow (+x) expected, got %g" % fx)
    # The drag along the axis against the array drag of the bounds (see the top).
    Ux, _ = superficial_velocity(aligned)
    delta = abs(Ux / clump_steady_velocity() - 1)
    lower, upper = clump_stokes_radius_bounds()
    lo, hi = clump_array_drag(lower, 2.0, Ux) * (1 - delta), clump_array_drag(upper, 0.0, Ux) * (1 + delta)
    print("aligned: F = %.6g N at U = %.5g m/s (%.2f %% from U_s); array drag for Stokes radius %.3f to %.3f cells: "
          "%.6g to %.6g N; F / (6 pi mu U dx) = %.4f" % (fx, Ux, 100 * delta, lower, upper, lo, hi,
                                                         fx / (6 * math.pi * 1e-3 * 1e-4 * Ux)))
    check(lo <= fx <= hi, "aligned clump: drag %g N outside the array drag bounds %g to %g N" % (fx, lo, hi))
    # Symmetric orientation: only LIGGGHTS' Monte-Carlo centre of mass (<= 0.01 cell off the cell faces) breaks
    # the mirror symmetry; the drag of a sphere changes by < 0.03 % over a cell of shift (run_physics
    # drag_subcell_position), so 1e-3 F_x bounds the lateral force with a wide margin.
    for k in ("fy", "fz"):
        check(abs(aligned[k]) <= 1e-3 * fx, "aligned clump: force across the flow %s = %g (F_x %g)" % (k, aligned[k], fx))
    # Same union, other spheres: the same force up to the different Monte-Carlo centre (as above: 2e-3).
    report("drag, same union of 3 spheres", fx, three["fx"], 2e-3)
    # 45 degrees: the resistances along and across the axis (see the top).
    (Ux, Uy), phi = superficial_velocity(oblique), union_volume(R, A) / (CLUMP_CELLS * 1e-4) ** 3
    Fx, Fy = (oblique[k] / (1 - phi) / (6 * math.pi * 1e-3 * 1e-4) for k in ("fx", "fy"))  # [cells m/s]
    s = (Fx * Ux - Fy * Uy) / (Ux * Ux - Uy * Uy)
    d = (Fy * Ux - Fx * Uy) / (Ux * Ux - Uy * Uy)
    isolated = lambda xi: xi / (1 + HASIMOTO_C * xi / CLUMP_CELLS)
    ratio = isolated(s - d) / isolated(s + d)
    print("45 degrees: F_y / F_x = %.4g at U_y / U_x = %.4g; array resistance along / across the axis %.4f / %.4f "
          "cells, isolated across / along %.4f (bounds %.3f to %.3f)" % (oblique["fy"] / oblique["fx"], Uy / Ux,
                                                                        s + d, s - d, ratio, *ANISOTROPY))
    check(ANISOTROPY[0] <= ratio <= ANISOTROPY[1], "45 degrees: resistance across / along the axis %.4f outside "
          "%.3f to %.3f" % (ratio, *ANISOTROPY))
    check(abs(oblique["fz"]) <= 1e-3 * oblique["fx"], "45 degrees: force out of the xy plane %g" % oblique["fz"])
    # A body with a centre of symmetry has no translation-rotation coupling in Stokes flow (Happel & Brenner 1965,
    # sec. 5-5): no torque about that centre. Round-off aside, only the Monte-Carlo centre (<= 0.01 cell off)
    # breaks the symmetry: |T| <= 0.01 dx F_x, i.e. 3e-3 F_x a.
    t = math.sqrt(sum(c * c for c in torque)) / (oblique["fx"] * A)
    print("45 degrees: body |T| / (F_x a) = %.3g (tolerance 3e-3)" % t)
    check(t <= 3e-3, "45 degrees: torque on a centrosymmetric body %.3g F_x a" % t)


# --- a free body in Couette flow rotates at half the shear rate --------------------------------------------------
#
#   zhi  ====>  wall moving at +U       body: 7 spheres (radius 3.5 cells at the centre, 2.5 cells at +-2.5 cells
#        |   /                          on each axis), cubic symmetry: its Stokes resistance is isotropic and strain
#        |  ( )  -> omega_y = gamma/2   does not turn it, so it spins like a sphere at gamma/2 (Jeffery's limit of
#        | /                            a sphere), gamma = 2U/H. Free: fix multisphere integrates it.
#   zlo  <====  wall moving at -U       30^3 cells, H = 30 cells, periodic in x and y; neutrally buoyant.
#
# tau 1.1 (nu = 2e-6 m^2/s): the Couette profile forms in the `init` steps (2500 = 5.5 e-folding times
# H^2/(pi^2 nu)); the body spins up in ~10 steps and the flow around it in a^2/nu ~ 125 steps; 800 coupled steps.
#
# What moves the rate off gamma/2, each bounded with the body's circumscribed radius a = 5 cells (it reaches 5 cells
# along the axes, 4.2 cells is its volume's sphere), all of them slowing it:
#  - inertia: omega = gamma/2 (1 - 0.0385 Re^3/2), Re = gamma a^2 / nu = 0.42 (Lin, Peery & Schowalter 1970):
#    1.0 %;
#  - the walls, h = 15 cells = 3 a away on each side: a free sphere in a linear flow slows by 5/16 (a/h)^3 per
#    wall = 1.2 % (derived below), 2.3 % for both; the reflections between the two walls sit 2 k h away (k >= 2)
#    and change that by at most sum_k>=2 k^-3 = 20 %: 2.8 %;
#  - the periodic images 30 cells apart in x and y: their strain field slows the body by ~5 % in free space, but
#    between the walls (H = 30 cells) the disturbance of a body on the centre plane has no depth-averaged part and
#    decays as exp(-pi r / H): 0.3 %;
#  - the staircase of the turning body: the rate swings by +-0.4 % about its mean (the printed series).
# Summed 4.5 %: gamma/2 (1 - 4.5 %) <= omega <= gamma/2 (1 + 0.4 %), above only by the staircase's swing.
#
# The wall term, by the method of reflections to leading order in a/h. A sphere at rest in a linear flow whose
# velocity vanishes at its centre (the centre plane here) disturbs it, to O(a^3), by the stresslet
# u'_i = -(5/2) a^3 x_i (x.E.x) / r^5 (E the strain rate, E_xz = gamma/2) and, if it turns at Omega relative to
# the fluid, by the rotlet a^3 (Omega x x) / r^3. Each is a force dipole; its reflection in a no-slip plane at
# distance h is Blake's image system of the point force (Blake 1971, Proc. Camb. Phil. Soc. 70, 303) differentiated
# in the source position. The vorticity of the image flow at the sphere's centre (evaluated symbolically), with
# Faxen's torque law T = 8 pi mu a^3 (omega/2 - Omega):
#  - rotlet, axis parallel to the wall: omega = -(5/8) Omega (a/h)^3, so T = -8 pi mu a^3 Omega (1 + 5/16 (a/h)^3):
#    the far-field rotational resistance used by Leach et al. 2009 (Phys. Rev. E 79, 026301; as implemented in the
#    optical tweezers toolbox, ilent2/ott +ott/+drag/FaxenSphere.m: 1 / (1 - 5/16 (a/h)^3 + 15/256 (a/h)^6));
#  - rotlet, axis normal to the wall: 1 + 1/8 (a/h)^3, the leading term of Jeffery's exact series (1915), a check;
#  - stresslet of the shear: omega = gamma - (5/16) gamma (a/h)^3, so the free sphere (T = 0) turns at
#    gamma/2 (1 - 5/16 (a/h)^3). (GCB 1967's table of the torque on a held sphere does not apply here: that sphere
#    sits in the stream gamma h, this body on the plane where the Couette flow is at rest.)
#
# The cubic 7-sphere body (template frame), and its rotation rate omega_y in the Couette flow with fix options
# `shape` (of run_templates too): (gamma, rates by dump step, positions).
COUETTE_U, COUETTE_A, COUETTE_B = 0.005, 3.5e-4, 2.5e-4
COUETTE_BODY = [(0, 0, 0, COUETTE_A)] + [tuple(s * COUETTE_B if i == ax else 0 for i in range(3)) + (COUETTE_B,)
                                         for ax in range(3) for s in (-1, 1)]
COUETTE_BAND = (-0.045, 0.004)  # omega / (gamma/2) - 1, derived above


def check_couette_rate(name, gamma, rate):
    """The rotation rate [rad/s] of the cubic body against gamma/2 and the band COUETTE_BAND derived above."""
    error = rate / (gamma / 2) - 1
    print("%-40s reference gamma/2 = %.6g measured %.6g error %+.3g %% (band %+.3g %% to %+.3g %%)" %
          (name, gamma / 2, rate, 100 * error, 100 * COUETTE_BAND[0], 100 * COUETTE_BAND[1]))
    check(COUETTE_BAND[0] <= error <= COUETTE_BAND[1], "%s: rotation rate %g, gamma/2 %g: %+.3g %% outside %+.3g %% "
          "to %+.3g %%" % (name, rate, gamma / 2, 100 * error, 100 * COUETTE_BAND[0], 100 * COUETTE_BAND[1]))


def couette_rates(ctx, shape=""):
    U, H, b = COUETTE_U, 3e-3, COUETTE_B
    gamma = 2 * U / H
    nu = 2e-6
    r = Run(ctx, 2, scene(BOUNDARY="p p f", NU="%g" % nu,
                          EXTRA=body("c", COUETTE_BODY, (1.5e-3, 1.5e-3, 1.5e-3), density=1000),
                          FIX="buoyancy no init 2500 bc zlo moving_wall %g 0 0 bc zhi moving_wall %g 0 0 %s" % (-U, U, shape),
                          INTEGRATE="fix ms all multisphere", STEPS="800", THERMO="100"), name="in.couette")
    r.expect_success()
    pos = dump_positions(r)
    rates = []
    for step in sorted(pos)[1:]:
        atoms = pos[step]
        ids = sorted(atoms)
        xc = atoms[ids[0]]  # the central sphere: the body's centre
        w = []
        for i in ids[1:]:
            rx, rz = atoms[i][0] - xc[0], atoms[i][2] - xc[2]
            dvx, dvz = atoms[i][3] - xc[3], atoms[i][5] - xc[5]
            if abs(rx) > 0.5 * b:
                w.append(-dvz / rx)   # v_z = -omega_y r_x
            if abs(rz) > 0.5 * b:
                w.append(dvx / rz)    # v_x = omega_y r_z
        rates.append(sum(w) / len(w))
    print("omega_y by time: %s rad/s" % " ".join("%.5g" % w for w in rates))
    check(abs(rates[-1] - rates[-2]) <= 0.01 * abs(rates[-1]), "rotation not steady: %s" % rates[-3:])
    return gamma, rates, pos


@case
def couette_rotation_np2(ctx):
    gamma, rates, pos = couette_rates(ctx)
    check_couette_rate("body rotation rate", gamma, rates[-1])
    vc = pos[max(pos)][sorted(pos[max(pos)])[0]]
    check(math.dist(vc[3:], (0, 0, 0)) < 0.02 * COUETTE_U,
          "body on the centre plane should not translate: v = %s" % (vc[3:],))


def check_rank_independence(ctx, extra, fix):
    """Runs the bodies of `extra` with fix lbm_couple options `fix` on np 1, 2 (2 1 1) and 4 (2 1 2) for 400 steps
    and checks that every atom's position is the same, to 1e-10 m, and that the bodies moved.
    Not round-off level: LIGGGHTS' multisphere alone (`mode none`, the bodies of body_rank_independence) moves a
    body that crosses the periodic face 1.7e-12 m differently on 4 ranks than on 1 (measured). 1e-10 m leaves room
    for that and is 1e-6 of the distance travelled; a rank that saw a straddling body as free spheres (no ghost
    body tags) changes the force of its lens cells by O(1e-3)."""
    runs = {}
    for np, procs in ((1, "1 1 1"), (2, "2 1 1"), (4, "2 1 2")):
        r = Run(ctx, np, scene(PROCESSORS=procs, EXTRA=extra, FIX=fix, INTEGRATE="fix ms all multisphere",
                               STEPS="400", THERMO="100"), name="in.np%d" % np)
        r.expect_success()
        runs[np] = dump_positions(r)
    ref = runs[1]
    first = min(k for k in ref if ref[k])
    worst, travelled = 0, 0
    for np in (2, 4):
        for step, atoms_ in ref.items():
            check(set(atoms_) == set(runs[np][step]), "np %d: other atoms at step %d" % (np, step))
            for i, a in atoms_.items():
                worst = max(worst, max(abs(p - q) for p, q in zip(a[:3], runs[np][step][i][:3])))
                travelled = max(travelled, math.dist(a[:3], ref[first][i][:3]))
    print("np 1/2/4: largest atom position difference %.3g m, atoms moved up to %.3g m" % (worst, travelled))
    check(travelled > 1e-4, "the bodies should move (moved %g m)" % travelled)
    check(worst < 1e-10, "body trajectories depend on the rank count: %g m" % worst)


# --- np 1, 2 and 4 give the same body trajectories ---------------------------------------------------------------
def straddling_bodies():
    """A dumbbell thrown across the cuts, spinning, and a 3-sphere body crossing the periodic face x = 0."""
    c = A / math.sqrt(3)
    return body("a", [(-c, -c, -c, R), (c, c, c, R)], (1.1e-3, 1.6e-3, 1.2e-3), vel=(0.006, 0.001, 0.004),
                omega=(2.0, -1.0, 3.0)) + \
        body("b", [(-2e-4, 0, 0, 2.5e-4), (2e-4, 0, 0, 2.5e-4), (0, 2e-4, 0, 2e-4)], (0.4e-3, 0.6e-3, 2.3e-3),
             vel=(-0.005, 0, 0), omega=(0, 0, 4.0), seed=32452843, mstype=2)


@case
def body_rank_independence(ctx):
    # A dumbbell (two overlapping spheres of radius 4 cells) thrown across the cuts x = 15 cells (np 2, 4) and z = 15 cells (np 4), spinning; a 3-sphere body
    # crossing the periodic face x = 0. Periodic box of 30^3 cells, no gravity, no contacts (the bodies stay apart).
    check_rank_independence(ctx, straddling_bodies(), "buoyancy no")


# --- the same with the subdomains cut unevenly (balance): a body's atoms migrate to their new owners -------------
@case
def body_rank_independence_balanced(ctx):
    # the bodies of body_rank_independence with the x cut of np 2 and 4 moved from cell 15 to cell 9
    check_rank_independence(ctx, straddling_bodies(), "buoyancy no balance x 0.3")


# --- the buoyancy of a body is that of the union, at its centroid ----------------------------------------------
#
#        ___  __            fixed body of two unequal overlapping spheres (radius 4 and 3 cells, centres 5.5 cells
#       /   \/  \           apart along x), straddling the rank cut x = 15 cells of np 2; fluid at rest; gravity
#      |  r1 X r2 |  | g    along -z, buoyancy yes. Per-atom columns 7-12: each sphere's share (the cells it stands
#       \___/\__/   v       for). Summed: -rho_f V_union g (lens once), torque about the union's centroid zero.
@case
def body_buoyancy_np2(ctx):
    r1, r2, dist, g = 4e-4, 3e-4, 5.5e-4, 9.81
    x1, x2 = -dist * r2 ** 3 / (r1 ** 3 + r2 ** 3), dist * r1 ** 3 / (r1 ** 3 + r2 ** 3)  # template frame
    dump = ("dump b all custom 2 dump.buoyancy id radius x y z f_lb[7] f_lb[8] f_lb[9] f_lb[10] f_lb[11] f_lb[12]\n"
            "dump_modify b sort id format \"%d %.15g %.15g %.15g %.15g %.15g %.15g %.15g %.15g %.15g %.15g\"\n")
    extra = body("c", [(x1, 0, 0, r1), (x2, 0, 0, r2)], (1.5e-3, 1.46e-3, 1.53e-3), fixed=True) + \
        "fix gr all gravity %g vector 0 0 -1\n" % g
    r = Run(ctx, 2, scene(PROCESSORS="2 1 1", EXTRA=extra, FIX="buoyancy yes", INTEGRATE="fix ms all multisphere\n" + dump,
                          STEPS="2", THERMO="2"), name="in.buoyancy")
    r.expect_success()
    lines = r.read("dump.buoyancy").splitlines()
    i = lines.index("ITEM: TIMESTEP", lines.index("2") - 1)
    atoms = [list(map(float, l.split()[1:])) for l in lines[i + 9:i + 9 + int(lines[i + 3])]]
    check(len(atoms) == 2, "two atoms expected, got %d" % len(atoms))
    # The union's volume (lens formula) and centroid (a grid of 1/40 cell, independent of the fluid's sampling).
    lens = math.pi * (r1 + r2 - dist) ** 2 * (dist ** 2 + 2 * dist * (r1 + r2) - 3 * (r1 - r2) ** 2) / (12 * dist)
    V = 4 / 3. * math.pi * (r1 ** 3 + r2 ** 3) - lens
    lo, hi = np.min([[a[k] - a[0] for k in (1, 2, 3)] for a in atoms], 0), \
        np.max([[a[k] + a[0] for k in (1, 2, 3)] for a in atoms], 0)
    h = 2.5e-6
    axes = [np.arange(lo[k] + h / 2, hi[k], h) for k in range(3)]
    X, Y, Z = np.meshgrid(*axes, indexing="ij", sparse=True)
    inside = np.zeros((len(axes[0]), len(axes[1]), len(axes[2])), bool)
    for a in atoms:
        inside |= (X - a[1]) ** 2 + (Y - a[2]) ** 2 + (Z - a[3]) ** 2 < a[0] ** 2
    n = inside.sum()
    xc = [float((inside * c).sum() / n) for c in (X, Y, Z)]
    F = [sum(a[4 + k] for a in atoms) for k in range(3)]
    T = [0.0, 0.0, 0.0]
    for a in atoms:
        rr, f = [a[1 + k] - xc[k] for k in range(3)], a[4:7]
        T[0] += rr[1] * f[2] - rr[2] * f[1] + a[7]
        T[1] += rr[2] * f[0] - rr[0] * f[2] + a[8]
        T[2] += rr[0] * f[1] - rr[1] * f[0] + a[9]
    W = 1000 * V * g
    print("buoyancy F = (%.6g, %.3g, %.3g) N, torque about the centroid (%.3g, %.3g, %.3g) N m; "
          "rho V_union g = %.6g N, with the lens twice %.6g N" % (F[0], F[1], F[2], T[0], T[1], T[2], W,
                                                                 W * (V + lens) / V))
    # 8^3 sample points per cut cell: 0.3 % on the volume (test_body_union); the lens is 2.6 % of the union.
    report("body buoyancy = rho V_union g", W, F[2], 3e-3)
    check(abs(F[0]) + abs(F[1]) < 1e-12 * W, "buoyancy across gravity: %s" % F[:2])
    # Sampling moves the centroid by ~0.01 cell: |T| <= 0.01 dx W (measured 0.0014). Each sphere's share taken at
    # its own centre instead of its cells' centroid (no moment M_i) gives 0.044 dx W here (measured by mutation).
    t = math.hypot(*T) / (W * 1e-4)
    print("|torque| / (W dx) = %.3g (tolerance 0.01)" % t)
    check(t < 0.01, "buoyancy torque about the centroid %.3g W dx" % t)


# --- an elongated body settling turns broadside-on ---------------------------------------------------------------
#
#     |      /         |    a rod of 7 spheres (diameter D = 6 cells, centres 2 cells apart: a spherocylinder of
#     |     /  45 deg  |    length L = 3 D) released at rest at 45 degrees, settling in a 40 x 40 x 170 cell box
#     |    /           |    (periodic x, y; walls z), rho_p / rho_f = 1.4, water (nu 1e-6), buoyancy yes.
#     |       ---      |    Terminal Re = U D / nu ~ 20-30: fluid inertia turns an elongated body broadside-on
#     |________________|    (the pressure on its leading end; Khayat & Cox 1989, Saito et al. 1984's cylinders).
#
# Measured (2500 steps, ~1 min): U = 0.041 m/s (Re 24); tilt 44 -> 4 degrees after 1000 steps (5.7 D of fall),
# then a decaying swing about the horizontal (11, 1, 5 degrees). Asserted: the tilt ends below 10 degrees with the
# rod still 5 D above the floor, it never rises above 45 degrees, and Re lies in the inertial range (5-100).
@case
def rod_turns_broadside_np2(ctx):
    D = 6e-4
    n, spacing = 7, 2e-4
    c = math.sqrt(0.5)
    spheres = [((k - (n - 1) / 2) * spacing * c, 0, (k - (n - 1) / 2) * spacing * c, D / 2) for k in range(n)]
    dt = 1.2e-4  # tau = 1/2 + 3 nu dt / dx^2 = 0.536
    r = Run(ctx, 2, scene(BOUNDARY="p p f", LX="4e-3", LY="4e-3", LZ="1.7e-2", PROCESSORS="1 1 2", DT="%g" % dt,
                          DTLB="%g" % dt, EXTRA=body("rod", spheres, (2e-3, 2e-3, 1.45e-2), density=1400) +
                          "fix gr all gravity 9.81 vector 0 0 -1\n", FIX="buoyancy yes u_max 0.1",
                          INTEGRATE="fix ms all multisphere", STEPS="2500", THERMO="250"), name="in.rod")
    r.expect_success()
    pos = dump_positions(r)
    tilt, heights, speeds = [], [], []
    steps = [k for k in sorted(pos) if pos[k]]  # the body is inserted at the first step
    for step in steps:
        a = pos[step]
        ids = sorted(a)
        first, last = a[ids[0]], a[ids[-1]]
        dz, dh = last[2] - first[2], math.hypot(last[0] - first[0], last[1] - first[1])
        tilt.append(math.degrees(math.atan2(abs(dz), dh)))
        heights.append(sum(a[i][2] for i in ids) / len(ids))
        speeds.append(sum(a[i][5] for i in ids) / len(ids))
    print("step  tilt [deg]  height [mm]  vz [m/s]")
    for step, t, h, v in zip(steps, tilt, heights, speeds):
        print("%5d %10.2f %11.3f %10.4f" % (step, t, 1e3 * h, v))
    re = abs(min(speeds)) * D / 1e-6
    print("largest sinking speed %.4g m/s: Re = %.3g" % (abs(min(speeds)), re))
    check(5 < re < 100, "Reynolds number %g outside the inertial range the case is made for" % re)
    check(max(tilt[1:]) <= 45.5, "the rod tilted further up: %s" % tilt)
    check(tilt[-1] < 10, "the rod did not turn broadside-on: tilt %.1f degrees at the end" % tilt[-1])
    check(heights[-1] > 5 * D, "the rod reached the floor (height %.3g m): the turn is not the fluid's" % heights[-1])


if __name__ == "__main__":
    sys.exit(run_cases(CASES, __doc__))
