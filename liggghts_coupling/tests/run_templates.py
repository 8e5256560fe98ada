#!/usr/bin/env python3
"""Multisphere bodies seen as voxel templates (fix lbm_couple `shape template`): the real liggghts-lbm with the
real fix multisphere, on the scenes of run_bodies.py.

    run_templates.py CASE LIGGGHTS_LBM WORKDIR -- MPIRUN [MPIRUN ARGS...]

Each template is the union of a clump's spheres digitised by scripts/lbm-shapes (shapes.generators, voxio) at
4 voxels per cell, with the clump file (shapes.liggghts) written in the voxel grid's frame: the fluid then sees
the same shape as with `shape union`, up to the digitisation, so the two must give the same forces and motions.
Lattice and units as in run_bodies.py (dx = 1e-4 m, 1 lattice force = 1e-7 N). Each case prints reference,
measured value and error.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from run_bodies import (A, COUETTE_BODY, HYDRO_DUMP, R, body, body_torque, check_couette_rate,  # noqa: E402
                        check_rank_independence, couette_rates)
from run_e2e import Run, check, run_cases  # noqa: E402
from run_physics import atom, dump_positions, report, scene, thermo  # noqa: E402

import numpy as np  # noqa: E402
from shapes import generators, liggghts, voxio  # noqa: E402

DX = 1e-4
VOXEL = DX / 4


def write_template(ctx, name, spheres, solid=None):
    """Writes name.vox (the union of the spheres `solid` [(x, y, z, r)] [m], default `spheres`, at VOXEL) and
    name.in (the clump file of `spheres`, in the frame of the grid's centre, template_origin = half the grid)
    into the work directory; returns the fix keywords and the template's voxel volume [m^3]."""
    os.makedirs(ctx.workdir, exist_ok=True)
    centres = np.array([s[:3] for s in spheres])
    radii = np.array([s[3] for s in spheres])
    shape = spheres if solid is None else solid
    t = generators.union_of_spheres(np.array([s[:3] for s in shape]), np.array([s[3] for s in shape]), VOXEL)
    voxio.write(os.path.join(ctx.workdir, name + ".vox"), t)
    nz, ny, nx = t.mask.shape
    liggghts.write_template(os.path.join(ctx.workdir, name + ".in"), centres, radii, ["test template " + name],
                            origin=np.array([nx, ny, nz]) * VOXEL / 2, fix_id="t_" + name)
    return "shape template %s.vox %s.in " % (name, name), float(t.mask.sum()) * VOXEL ** 3


CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


# The flow of the fixed bodies: periodic 40 x 30 x 30 cells, body force 7e-4 N/m^3 along x, from rest; union and
# template compared after STEPS steps, the body centred on cell faces in y and z and on the rank cut x = 20 cells
# with 2 ranks.
STEPS = 800
CENTRE = (2e-3, 1.5e-3, 1.5e-3)


def fixed_force(ctx, spheres, name, fix=""):
    """Last thermo row, body torque about its centre and solid volume [m^3] of a fixed clump in the flow above
    (np 2, the body on the rank cut) after STEPS steps."""
    r = Run(ctx, 2, scene(LX="4e-3", EXTRA=body("c", spheres, CENTRE, fixed=True),
                          FIX="buoyancy no body_force 7e-4 0 0 output %d %s " % (STEPS, name) + fix,
                          INTEGRATE="fix ms all multisphere\n" + HYDRO_DUMP.replace("1500", str(STEPS)),
                          STEPS=str(STEPS), THERMO="400"), name="in." + name)
    r.expect_success()
    import h5py
    with h5py.File(r.path("%s_%08d.h5" % (name, STEPS)), "r") as f:
        volume = float(f["solid_fraction"][...].sum()) * DX ** 3
    last = thermo(r)[-1]
    T = body_torque(r, STEPS)
    print("%-22s F = (%.6g, %.3g, %.3g) N, body torque (%.3g, %.3g, %.3g) N m, solid volume %.6g m^3" %
          (name, last["fx"], last["fy"], last["fz"], T[0], T[1], T[2], volume))
    return last, T, volume


# --- a fixed two-sphere clump: union vs the same shape as a voxel template ---------------------------------------
#
# The clump of run_bodies.clump_drag_np2 (spheres r = 4 cells at +-3 cells, lens overlap), fixed in the periodic
# flow above, axis along x and at 45 degrees. The template is the voxelised union with the clump file along x; the
# 45-degree body is inserted from a clump rotated by 45 degrees about z, so the template's pose has R != 1 (the
# fit turns the clump file's frame onto the atoms).
# Tolerances: the fluid sees the template's voxels: its solid volume is their volume within the sampling error of
# test_template_coverage (1e-3; 1.5e-3 here). The digitised union is not the union: voxels whose centre is inside
# make it +0.54 % larger in volume at 4 voxels per cell (lattice-point count of a ball of radius 16 voxels). A
# body's drag scales with its size, dF/F = da/a = dV/(3V) (Stokes), so the template's drag should be the union's
# times (V_vox/V_union)^(1/3) (+0.18 %); the rest is how the two spread the same volume over the surface cells,
# which moves the drag by a fraction of the same order: 0.2 % about that prediction, 0.5 % raw.
def dumbbell_template(ctx):
    """The fix keywords of the aligned dumbbell's template and the factor (V_vox/V_union)^(1/3)."""
    kw, vol_vox = write_template(ctx, "dumbbell", [(-A, 0, 0, R), (A, 0, 0, R)])
    lens = math.pi * (2 * R - 2 * A) ** 2 * (4 * A * A + 8 * A * R) / (24 * A)
    vol_union = 2 * 4 / 3. * math.pi * R ** 3 - lens
    print("voxel volume of the template %.6g m^3, union %.6g m^3 (%+.3f %%)" %
          (vol_vox, vol_union, 100 * (vol_vox / vol_union - 1)))
    return kw, vol_vox, (vol_vox / vol_union) ** (1 / 3.)


@case
def template_vs_union_drag_np2(ctx):
    aligned = [(-A, 0, 0, R), (A, 0, 0, R)]
    kw, vol_vox, scale = dumbbell_template(ctx)
    u, _, vol_u = fixed_force(ctx, aligned, "union")
    t, _, vol_t = fixed_force(ctx, aligned, "template", fix=kw)
    report("solid volume of the template body", vol_vox, vol_t, 1.5e-3)
    report("drag, template vs union (axis along the flow)", u["fx"], t["fx"], 5e-3)
    report("drag, template vs union x (V_vox/V_union)^1/3", u["fx"] * scale, t["fx"], 2e-3)
    for k in ("fy", "fz"):
        check(abs(t[k]) <= 1e-3 * t["fx"], "aligned template: force across the flow %s = %g (F_x %g)" % (k, t[k], t["fx"]))


@case
def template_vs_union_45deg_np2(ctx):
    kw, _, scale = dumbbell_template(ctx)
    c = A / math.sqrt(2)
    oblique = [(-c, -c, 0, R), (c, c, 0, R)]
    uo, _, _ = fixed_force(ctx, oblique, "union45")
    to, torque, _ = fixed_force(ctx, oblique, "template45", fix=kw)
    report("drag, template vs union (45 degrees)", uo["fx"], to["fx"], 5e-3)
    report("drag, template vs union x (V_vox/V_union)^1/3 (45 degrees)", uo["fx"] * scale, to["fx"], 2e-3)
    # The lateral force is a few % of the drag: the same 0.5 % of F_x bounds its change.
    print("45 degrees: F_y / F_x union %.5g, template %.5g" % (uo["fy"] / uo["fx"], to["fy"] / to["fx"]))
    check(abs(to["fy"] - uo["fy"]) <= 5e-3 * uo["fx"], "45 degrees: lateral force template %g vs union %g" %
          (to["fy"], uo["fy"]))
    tr = math.sqrt(sum(x * x for x in torque)) / (to["fx"] * A)
    print("45 degrees, template: body |T| / (F_x a) = %.3g (tolerance 3e-3, as the union)" % tr)
    check(tr <= 3e-3, "45 degrees: torque on a centrosymmetric template %.3g F_x a" % tr)


# --- method mem: the fixed dumbbell's template makes solid the cells the union does, up to the digitisation ------
# A cell is solid when its centre lies in a solid voxel, a voxel when its centre lies in the union: a cell that
# the template and the union see differently has its centre and its voxel's centre (at most half a voxel's
# diagonal apart, sqrt(3)/8 cell) on either side of the surface, so within sqrt(3)/8 cell of it. That is checked
# cell by cell on the solid fields. Halfway walls: the drag follows the solid cells, the staircase's drag scaling
# with its size (Stokes, dF/F = dV/(3V), as above): the union's times (V_t/V_u)^(1/3), within 1 % for how the few
# cells that differ lie. Interpolated walls: the wall follows the surface, found from the template's signed
# distance field, which is at most 0.37 voxel (0.09 cell) too large in magnitude (lbm/geometry/template_shape.h):
# the union's times (V_vox/V_union)^(1/3) within 0.09 / 4 cells of the radius, 2.3 % (halfway walls on the
# template would be 3.4 % off).
def solid_cells(ctx, name):
    import h5py
    with h5py.File(os.path.join(ctx.workdir, "%s_%08d.h5" % (name, STEPS)), "r") as f:
        return f["solid"][...] > 0.5  # (z, y, x)


def union_distance(shape, spheres):
    """min over the spheres of |c - x_k| - r_k at the cell centres c [cells]: a lower bound of the distance to
    the union's surface, exact outside the union (the spheres [(x, y, z, r)] [m] about CENTRE)."""
    z, y, x = np.indices(shape) + 0.5
    d = np.full(shape, np.inf)
    for sx, sy, sz, r in spheres:
        cx, cy, cz = (CENTRE[0] + sx) / DX, (CENTRE[1] + sy) / DX, (CENTRE[2] + sz) / DX
        d = np.minimum(d, np.sqrt((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) - r / DX)
    return d


@case
def template_vs_union_mem_np2(ctx):
    aligned = [(-A, 0, 0, R), (A, 0, 0, R)]
    kw, _, scale = dumbbell_template(ctx)
    for walls in ("halfway", "interpolated"):
        fix = "method mem mem_walls %s " % walls
        u, _, vol_u = fixed_force(ctx, aligned, "union_mem_" + walls, fix=fix)
        t, _, vol_t = fixed_force(ctx, aligned, "template_mem_" + walls, fix=kw + fix)
        su, st = solid_cells(ctx, "union_mem_" + walls), solid_cells(ctx, "template_mem_" + walls)
        differ = su != st
        far = np.abs(union_distance(su.shape, aligned))[differ].max() if differ.any() else 0.0
        print("%s walls: %d solid cells (union), %d (template), %d differ, the farthest %.3f cells from the "
              "surface" % (walls, su.sum(), st.sum(), differ.sum(), far))
        check(far <= math.sqrt(3) / 8 + 1e-9, "mem template: a cell %.3f cells from the surface differs" % far)
        print("drag, mem template / union (%s walls): %.5f" % (walls, t["fx"] / u["fx"]))
        if walls == "halfway":
            report("drag, mem template vs union x (V_t/V_u)^1/3 (halfway walls)", u["fx"] * (vol_t / vol_u) ** (1 / 3.),
                   t["fx"], 1e-2)
        else:
            report("drag, mem template vs union x (V_vox/V_union)^1/3 (interpolated walls)", u["fx"] * scale, t["fx"],
                   0.023)


# --- the same fixed template body with the closed-form fraction (subcells 0) --------------------------------------
# subcells 0 gives a template's cells eps = clamp(1/2 - s) from the signed distance s of their centres
# (lbm/geometry/template_shape.h). Summed, that counts the volume too large by (A'(0+) + A'(0-)) / 48, A(s) the area of the
# level set s. For the dumbbell (two spheres R = 4 cells at +-a = 3 cells; crease circle of length
# L = 2 pi sqrt(R^2 - a^2) where the normals differ by phi = arccos((R^2 - 2 a^2) / R^2)): outside each sphere part
# grows as 2 pi (R + s)(R + s + a), A'(0+) = 4 pi (2R + a); inside it shrinks over the fixed solid angle
# 2 pi (1 + a/R) and the crease rounds off, A'(0-) = 8 pi R (1 + a/R) - phi L; +1.16 % of the volume. lbm's
# test_template_closed_form finds the ball's term within 0.5 % over poses (the pose of the body about its axis is
# LIGGGHTS' choice here): tolerance 0.5 % (measured -0.27 %, +0.15 % at 45 degrees; sampled instead: -1.1 %).
# The drag should then be the sampled template's times (V_0/V_8)^(1/3) (Stokes, dF/F = dV/(3V), as above); how
# the two rules spread the same volume over the cut cells (mean |eps_0 - eps_8| 0.035 per cut cell in
# test_template_closed_form) moves it by a fraction of the same order as the volume's own effect (0.3 %): 0.5 %
# about that prediction, axis along the flow and at 45 degrees (measured 0.02 % and 0.13 %; raw +0.26 % and
# +0.57 %). Against the union at subcells 0 (the largest of the spheres' closed forms): 0.5 % as at subcells 8
# (measured 0.10 %).
@case
def template_closed_form_drag_np2(ctx):
    aligned = [(-A, 0, 0, R), (A, 0, 0, R)]
    kw, vol_vox, _ = dumbbell_template(ctx)
    t8, _, vol8 = fixed_force(ctx, aligned, "template8", fix=kw)
    t0, _, vol0 = fixed_force(ctx, aligned, "template0", fix=kw + "subcells 0 ")
    u0, _, _ = fixed_force(ctx, aligned, "union0", fix="subcells 0 ")
    c = A / math.sqrt(2)
    oblique = [(-c, -c, 0, R), (c, c, 0, R)]
    o8, _, vol8o = fixed_force(ctx, oblique, "template8_45", fix=kw)
    o0, _, vol0o = fixed_force(ctx, oblique, "template0_45", fix=kw + "subcells 0 ")
    rho = math.sqrt(R * R - A * A)
    phi = math.acos((R * R - 2 * A * A) / (R * R))
    slope_out = 4 * math.pi * (2 * R + A)
    slope_in = 8 * math.pi * R * (1 + A / R) - phi * 2 * math.pi * rho
    curvature = (slope_out + slope_in) / 48 * DX ** 2 / vol_vox  # slopes [m] over the band of one cell
    report("solid volume at subcells 0 vs V_vox (1 + %.4f)" % curvature, vol_vox * (1 + curvature), vol0, 5e-3)
    report("solid volume at subcells 0 vs V_vox (1 + %.4f), 45 degrees" % curvature, vol_vox * (1 + curvature),
           vol0o, 5e-3)
    report("drag, template subcells 0 vs 8 x (V0/V8)^1/3", t8["fx"] * (vol0 / vol8) ** (1 / 3.), t0["fx"], 5e-3)
    report("drag, template subcells 0 vs 8 x (V0/V8)^1/3 (45 degrees)", o8["fx"] * (vol0o / vol8o) ** (1 / 3.),
           o0["fx"], 5e-3)
    report("drag, template vs union at subcells 0", u0["fx"], t0["fx"], 5e-3)
    print("raw drag subcells 0 / 8: template %.5f, 45 degrees %.5f" % (t0["fx"] / t8["fx"], o0["fx"] / o8["fx"]))


# --- a free template body in Couette flow rotates at half the shear rate, as its union does -------------------
# run_bodies.couette_rotation_np2 with the body's 7-sphere union as a voxel template: the digitised union has
# cubic symmetry too, so the same reference (gamma/2) and band, derived there (-4.5 % to +0.4 %). That band is
# wide (the walls and the inertia, 4.5 % between them, are bounded, not known), so the template is also held to
# the union's rate in the same flow, where they cancel: what differs is the surface, which the digitisation at
# 4 voxels per cell (a voxel is solid if its centre is) moves by at most half a voxel's diagonal, sqrt(3)/8 =
# 0.22 cell, zero on average. That changes
#  - the body's a^3, on which the walls' and the inertia's slowing (<= 3.8 % together, run_bodies) depend, by at
#    most 3 x 0.22 / 4.2 cells (its volume's radius) = 16 %: 0.6 % of the rate;
#  - the staircase's swing (+-0.4 %, run_bodies), which both bodies show at the same orientations, as the
#    coverage steps over one cell: a surface moved by 0.22 cell shifts it by at most 0.22 of its amplitude, 0.1 %.
# In a free linear flow the rate is gamma/2 whatever the shape's fine detail (cubic symmetry), so nothing else
# differs: the template within 0.7 % of the union; a template spinning 3 % too slow is 4x outside.
TEMPLATE_VS_UNION = 0.007


@case
def template_couette_rotation_np2(ctx):
    kw, _ = write_template(ctx, "cubic", COUETTE_BODY)
    gamma, rates, _ = couette_rates(ctx, kw)
    check_couette_rate("template body rotation rate", gamma, rates[-1])
    _, union_rates, _ = couette_rates(ctx)
    report("template body rotation rate vs union", union_rates[-1], rates[-1], TEMPLATE_VS_UNION)


# --- np 1, 2 and 4 give the same template-body trajectories --------------------------------------------------------
# The spinning dumbbell of run_bodies.body_rank_independence (two spheres r = 4 cells along (1, 1, 1)), on the
# cut z = 15 cells (np 4) and moving across the periodic face x = 30 cells, a rank boundary with np 2 and 4 (the
# template straddles it by the end): a two-sphere clump does not fix the spin about its axis, which the body's
# quaternion carries (template_poses.h). Tolerance 1e-10 m as for unions (LIGGGHTS' own multisphere differs by
# ~2e-12 m; a round-off-driven spin about the axis gave 4e-9 m).
def spinning_dumbbell(ctx):
    """The template's fix keywords and the body of the rank-independence runs."""
    c = A / math.sqrt(3)
    spheres = [(-c, -c, -c, R), (c, c, c, R)]
    kw, _ = write_template(ctx, "dumbbell", spheres)
    return kw, body("a", spheres, (2.2e-3, 1.6e-3, 1.2e-3), vel=(0.006, 0.001, 0.004), omega=(2.0, -1.0, 3.0))


@case
def template_rank_independence(ctx):
    kw, extra = spinning_dumbbell(ctx)
    check_rank_independence(ctx, extra, "buoyancy no " + kw)


# The same with method mem (interpolated walls: the links' wall points from the template's distance field): the
# solid cells, the links and the fresh cells' refill and momentum, across the cuts and the periodic face.
@case
def template_rank_independence_mem(ctx):
    kw, extra = spinning_dumbbell(ctx)
    check_rank_independence(ctx, extra, "buoyancy no method mem mem_walls interpolated " + kw)


# --- a collinear clump's template spins with the body ---------------------------------------------------------
#
#        ___ ___           clump: the aligned dumbbell (2 spheres on the x axis); template: their union and a bump
#       /   X   \          (r = 2.5 cells, 3.5 cells off the axis along +y at x = 0), so it is not axisymmetric.
#       \___X___/          The centres cannot show a spin about the axis: the template's spin comes from the
#          (o)             body's quaternion alone (template_poses.h), and so does its starting angle about the
#                          axis (LIGGGHTS' body frame), which is therefore not tested, only the turn.
# The body (density 20000, to spin long) is held in place (fflag off, tflag on off off) and spins about its axis,
# omega_x = 5 rad/s at the start, in fluid at rest. The y-z centroid of the solid fraction about the axis (the
# bump's share: 65 of 580 cells^3, 0.3 cells off the axis) must turn from step 20 to 200 by the angle the body
# turned, theta = sum omega_x dt (per-atom omega dumped each step; the trapezoidal sum is exact to
# O(dt^2 domega/dt) ~ 1e-5 rad). Tolerance 1 degree: the centroid of the sampled, digitised bump changes with its
# place in the lattice by a fraction of the sampling error (1e-3 of its volume) times its 0.3-cell arm; a template
# that did not spin would not turn at all.
@case
def template_spin_follows_body_np2(ctx):
    aligned = [(-A, 0, 0, R), (A, 0, 0, R)]
    kw, _ = write_template(ctx, "finned", aligned, solid=aligned + [(0, 3.5 * DX, 0, 2.5 * DX)])
    spin = body("c", aligned, CENTRE, density=20000, omega=(5.0, 0, 0)) \
        .replace(" type 1\n", " type 1 fflag off off off tflag on off off\n")
    steps, every = 200, 20
    r = Run(ctx, 2, scene(LX="4e-3", EXTRA=spin, FIX="buoyancy no output %d spin %s" % (every, kw),
                          INTEGRATE="fix ms all multisphere\ndump w all custom 1 dump.omega id x y z omegax\n"
                                    "dump_modify w sort id format \"%d %.15g %.15g %.15g %.15g\"",
                          STEPS=str(steps), THERMO="100"), name="in.spin")
    r.expect_success()
    rows, lines, i = {}, r.read("dump.omega").splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step, n = int(lines[i + 1]), int(lines[i + 3])
            if n:  # the body is inserted at step 1
                rows[step] = [list(map(float, l.split()[1:])) for l in lines[i + 9:i + 9 + n]]
            i += 9 + n
        else:
            i += 1
    import h5py

    def bump_angle(step):
        axis = [sum(a[k] for a in rows[step]) / len(rows[step]) for k in range(3)]
        with h5py.File(r.path("spin_%08d.h5" % step), "r") as f:
            eps = np.asarray(f["solid_fraction"][...])  # (z, y, x)
        z = (np.arange(eps.shape[0]) + 0.5) * DX - axis[2]
        y = (np.arange(eps.shape[1]) + 0.5) * DX - axis[1]
        return math.atan2((eps.sum(axis=(1, 2)) * z).sum(), (eps.sum(axis=(0, 2)) * y).sum())

    w = {k: rows[k][0][3] for k in rows}
    dt = 1e-3
    theta = sum(0.5 * (w[k] + w[k + 1]) * dt for k in range(every, steps))
    turn = bump_angle(steps) - bump_angle(every)
    print("omega_x %.4g -> %.4g rad/s; from step %d to %d the body turned %.5f rad, the template's bump %.5f rad" %
          (w[every], w[steps], every, steps, theta, turn))
    check(theta > 0.3, "the body should turn (theta %g rad)" % theta)
    check(abs(turn - theta) < math.radians(1), "template turned %.4f rad, body %.4f rad" % (turn, theta))


# --- sphere k of the clump file is the body's atom with the k-th tag ----------------------------------------------
# What template_poses.h relies on, on this LIGGGHTS: a body with no symmetry (4 spheres of different radii, not
# in a plane) inserted next to where 4 ranks meet (cuts x = 15 and z = 15 cells of a 2 x 1 x 2 grid), so its
# spheres are created on different ranks; it moves and spins for 100 steps. Any other tag order than the clump
# file's would not fit it rigidly (test_rigid_fit: a swap shows as a misfit of the body's size) and the fix would
# stop with "do not sit where the clump file puts its spheres". (Found with this check: with the body's centre
# exactly on both cuts, LIGGGHTS 3.8 never moves the sphere on the rank diagonal to the body's owner: the misfit
# grows by v dt per step and the fix stops at step 2; `shape union` would run on with that broken body.)
LUMP = [(-2.5e-4, 0, 0, 3e-4), (2e-4, 1e-4, 0, 2.5e-4), (0, -1.5e-4, 2e-4, 2e-4), (0, 1.5e-4, -2e-4, 1.5e-4)]


@case
def template_tag_order_np4(ctx):
    kw, _ = write_template(ctx, "lump", LUMP)
    r = Run(ctx, 4, scene(PROCESSORS="2 1 2", EXTRA=body("a", LUMP, (1.52e-3, 1.3e-3, 1.52e-3), vel=(0.004, 0, 0.002),
                                                          omega=(3.0, 1.0, -2.0)),
                          FIX="buoyancy no " + kw, INTEGRATE="fix ms all multisphere", STEPS="100", THERMO="50"),
            name="in.tags")
    r.expect_success()
    check(thermo(r)[-1]["fx"] != 0, "the template body should feel the fluid")


# --- two templates in one fix: each body is seen as its own -----------------------------------------------------
# The aligned dumbbell and the lump of template_tag_order_np4 (4 spheres of radii 1.5-3 cells), fixed, side by
# side in fluid at rest under gravity, the lump across the rank cut x = 20 cells, with `shape template` naming both
# templates. Each body's buoyancy is rho_f g times the solid volume the fluid sees for it (solid_moments), so it
# must be its own template's voxel volume within the sampling error (1.5e-3 of the volume, as above); the lump's
# template is 23 % of the dumbbell's volume, so a body seen as the other template is off by a factor ~4.
@case
def two_templates_np2(ctx):
    dumbbell = [(-A, 0, 0, R), (A, 0, 0, R)]
    kw_d, vol_d = write_template(ctx, "dumbbell", dumbbell)
    kw_l, vol_l = write_template(ctx, "lump", LUMP)
    g = 9.81
    dump = ("dump b all custom 2 dump.buoyancy id x f_lb[7] f_lb[8] f_lb[9]\n"
            "dump_modify b sort id format \"%d %.15g %.15g %.15g %.15g\"\n")
    extra = body("d", dumbbell, (0.9e-3, 1.5e-3, 1.5e-3), fixed=True, mstype=1) + \
        body("l", LUMP, (2.4e-3, 1.5e-3, 1.5e-3), fixed=True, mstype=2) + "fix gr all gravity %g vector 0 0 -1\n" % g
    r = Run(ctx, 2, scene(LX="4e-3", PROCESSORS="2 1 1", EXTRA=extra,
                          FIX="buoyancy yes " + kw_d + kw_l.replace("shape template ", ""),
                          INTEGRATE="fix ms all multisphere\n" + dump, STEPS="2", THERMO="2"), name="in.two")
    r.expect_success()
    lines = r.read("dump.buoyancy").splitlines()
    i = lines.index("ITEM: TIMESTEP", lines.index("2") - 1)
    atoms = [list(map(float, l.split()[1:])) for l in lines[i + 9:i + 9 + int(lines[i + 3])]]
    check(len(atoms) == 6, "six atoms expected, got %d" % len(atoms))
    for name, left, vol in (("dumbbell", True, vol_d), ("lump", False, vol_l)):
        Fz = sum(a[3] for a in atoms if (a[0] < 1.6e-3) == left)
        report("buoyancy of the %s body = rho g V_voxels of its template" % name, 1000 * vol * g, Fz, 1.5e-3)


# --- bad input ----------------------------------------------------------------------------------------------------
@case
def error_template_input(ctx):
    spheres = [(-A, 0, 0, R), (A, 0, 0, R)]
    kw, _ = write_template(ctx, "dumbbell", spheres)
    free = atom(1, 1.5e-3, 1.5e-3, 1.5e-3, 6e-4)
    Run(ctx, 1, scene(ATOMS=free, FIX="buoyancy no " + kw, STEPS="1"), name="in.no_ms").expect_error(
        "keyword 'shape': template needs fix multisphere: the voxel template is the shape of multisphere bodies")
    with open(os.path.join(ctx.workdir, "dumbbell.in")) as f:
        text = f.read()
    with open(os.path.join(ctx.workdir, "no_origin.in"), "w") as f:
        f.write("".join(l for l in text.splitlines(True) if "template_origin" not in l))
    Run(ctx, 1, scene(ATOMS=free, FIX="buoyancy no shape template dumbbell.vox no_origin.in", STEPS="1"),
        name="in.no_origin") \
        .expect_error("keyword 'shape': clump file 'no_origin.in': no '# template_origin X Y Z' line")
    # A non-finite origin (it once crashed LIGGGHTS' binning) and one that puts the voxels beside the spheres.
    for name, origin, message in (
            ("nan_origin", "nan 0 0", "keyword 'shape': clump file 'nan_origin.in': expected three finite numbers "
                                      "after template_origin (m), got 'nan'"),
            ("far_origin", "1 0 0", "keyword 'shape': voxel template 'dumbbell.vox' (clump file 'far_origin.in'): "
                                    "no solid voxel lies in any of the clump's 2 spheres")):
        with open(os.path.join(ctx.workdir, name + ".in"), "w") as f:
            f.write("".join("# template_origin %s\n" % origin if "template_origin" in l else l
                            for l in text.splitlines(True)))
        Run(ctx, 1, scene(ATOMS=free, FIX="buoyancy no shape template dumbbell.vox %s.in" % name, STEPS="1"),
            name="in." + name).expect_error(message)
    Run(ctx, 1, scene(ATOMS=free, FIX="buoyancy no shape template missing.vox dumbbell.in", STEPS="1"),
        name="in.no_vox") \
        .expect_error("keyword 'shape': ")
    # Bodies from another clump (the spheres 1 cell farther apart) do not fit the clump file.
    other = [(-A - DX, 0, 0, R), (A + DX, 0, 0, R)]
    Run(ctx, 1, scene(EXTRA=body("c", other, (1.5e-3, 1.5e-3, 1.5e-3)), FIX="buoyancy no " + kw,
                      INTEGRATE="fix ms all multisphere", STEPS="1"), name="in.misfit") \
        .expect_error("keyword 'shape': body 1 (2 spheres) matches no clump file of shape template (spheres: 2 in "
                      "dumbbell.in)")
    # Two templates one body could fit: the body could not tell which it is.
    Run(ctx, 1, scene(ATOMS=free, FIX="buoyancy no " + kw + "dumbbell.vox dumbbell.in", STEPS="1"), name="in.twice") \
        .expect_error("keyword 'shape': the clump files dumbbell.in and dumbbell.in describe the same clump")
    Run(ctx, 1, scene(EXTRA=body("c", spheres, (1.5e-3, 1.5e-3, 1.5e-3)), FIX="buoyancy no " + kw,
                      INTEGRATE="fix ms all multisphere", STEPS="1"), name="in.valid").expect_success()


if __name__ == "__main__":
    sys.exit(run_cases(CASES, __doc__))
