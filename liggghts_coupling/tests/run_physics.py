#!/usr/bin/env python3
"""Physics tests of fix lbm_couple: the real liggghts-lbm on small scenes made from physics.in.

    run_physics.py CASE LIGGGHTS_LBM WORKDIR -- MPIRUN [MPIRUN ARGS...]

Lattice: dx = 1e-4 m, rho = 1000 kg/m^3, tau = 0.8. Without contacts: nu = 1e-6 m^2/s, dt_LB = timestep = 1e-3 s
(1 lattice velocity = 0.1 m/s, 1 lattice force = rho dx^4/dt^2 = 1e-7 N). With contacts and gravity (WALLED):
nu = 1e-4 m^2/s, dt_LB = 1e-5 s = 4 DEM steps of 2.5e-6 s (a fifth of the Hertz contacts' Rayleigh time).
Each case prints reference, measured value and error.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_e2e import Failure, Run, check, run_cases  # noqa: E402
# The drag references shared with the validation cases (Hasimoto's array correction, Schiller-Naumann): the
# package validation/ at the repository root.
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from validation.drag_references import hasimoto_k, periodic_array_drag, terminal_velocity  # noqa: E402
from array_drag import sphere_array_k  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
MU = 1e-3  # dynamic viscosity rho nu [Pa s]
BOX = "region          box block 0 @LX@ 0 @LY@ 0 @LZ@ units box\ncreate_box      1 box"
DEFAULTS = dict(BOX=BOX, BOUNDARY="p p p", PROCESSORS="* * *", LX="3e-3", LY="3e-3", LZ="3e-3", DT="1e-3", NU="1e-6", DTLB="1e-3", EVERY="1", ATOMS="",
                EXTRA="", FIX="", INTEGRATE="", THERMO="100", THERMO_MODIFY="", STEPS="1000")
COLS = ["step", "atoms", "lbm_steps", "drift", "fx", "fy", "fz", "tx", "ty", "tz", "Px", "Py", "Pz", "px", "py",
        "pz"]


def scene(**fields):
    text = open(os.path.join(HERE, "physics.in")).read()
    for key, value in {**DEFAULTS, **fields}.items():
        text = text.replace("@%s@" % key, value)
    for key, value in {**DEFAULTS, **fields}.items():  # fields inside BOX
        text = text.replace("@%s@" % key, value)
    return text


def atom(i, x, y, z, d, density=2500, v=None, omega=None):
    """A sphere of diameter d [m] at (x, y, z) [m], optionally with velocity / angular velocity."""
    s = "create_atoms    1 single %.12g %.12g %.12g units box\n" % (x, y, z)
    s += "set             atom %d diameter %.12g density %.12g\n" % (i, d, density)
    if v:
        s += "set             atom %d vx %.12g vy %.12g vz %.12g\n" % (i, v[0], v[1], v[2])
    if omega:
        s += "set             atom %d omega %.12g %.12g %.12g\n" % (i, omega[0], omega[1], omega[2])
    return s


def thermo(run):
    """The thermo rows (dicts by COLS) of the last run."""
    rows, on = [], False
    for line in run.out.splitlines():
        f = line.split()
        if f[:2] == ["Step", "Atoms"]:
            on = True
            continue
        if on and len(f) == len(COLS) and re.match(r"^\d+$", f[0]):
            rows.append(dict(zip(COLS, map(float, f))))
        elif on and f[:2] == ["Loop", "time"]:
            on = False
    check(rows, "no thermo rows" + run.tail())
    for r in rows:
        check(all(math.isfinite(v) for v in r.values()), "non-finite thermo row %s" % r)
    return rows


def dump_positions(run):
    """{step: {id: (x, y, z, vx, vy, vz)}} from dump.physics."""
    out, lines, i = {}, run.read("dump.physics").splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            atoms = {}
            for l in lines[i + 9:i + 9 + n]:
                f = l.split()
                atoms[int(f[0])] = tuple(map(float, f[1:7]))
            out[step] = atoms
            i += 9 + n
        else:
            i += 1
    return out


def report(name, reference, measured, tol):
    err = abs(measured - reference) / abs(reference)
    print("%-40s reference %.6g measured %.6g error %.3g %% (tolerance %.3g %%)" % (name, reference, measured,
                                                                                    100 * err, 100 * tol))
    check(err <= tol, "%s: error %.3g %% above %.3g %%" % (name, 100 * err, 100 * tol))


CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


# --- a fixed sphere (no integration) in a periodic box, flow driven by a body force along x ----------------------
# 30^3 cells, d = 10 cells (a simple cubic array, phi = 0.019), Stokes flow (Re 1e-4), 3000 steps. The fluid starts
# at the superficial velocity U_s of the steady state the reference predicts, so the mean flow, which relaxes on
# M / (6 pi mu a K) = 1600 steps, is near it from the start; only the no-slip start dips it (by ~5 %).
#
# Reference: Hasimoto's array drag (array_drag.py) at the measured U, F = (1 - phi) 6 pi mu a U K(phi). The fluid
# sees a PSM sphere smaller than its geometric radius a: lbm/coupling/psm/psm_radius.h measures a_h - a = -0.137 cells at
# d = 10, tau 0.8, L = 3 d (this lattice, the same at 4 sub-cell positions to 0.003 cells), in the steady state
# of lbm-sphere-array-drag. So the drag must be the reference with a_h = a - 0.137 +- 0.003 cells, 4.7 % below the
# geometric one (d(a K)/(a K) = 1.76 da/a here). Tolerance: the calibration's spread, plus the unsteady part of the
# drag at 3000 steps, bounded by the mean flow's distance from steady, delta = |U / U_s - 1| (measured 1.4 %; the
# history drag it leaves is a fraction of it, measured +0.34 %). A wrong force scale or a 2x drag is far outside.
# The method mem cases start from rest and check no absolute drag (radius None): the staircase sphere's radius
# depends on its place in the lattice and has no calibration.
SPHERE_D, SPHERE_BOX, BODY_FORCE = 10, 30, 7e-4  # cells, cells, N/m^3
PSM_RADIUS = (-0.140, -0.134)  # a_h - a [cells] at d = 10, tau 0.8 (lbm/coupling/psm/psm_radius.h)


def array_drag(a, U):
    """Hasimoto's drag [N] on a sphere of radius a [cells] in the array of period SPHERE_BOX at superficial velocity
    U [m/s], 6 pi mu a U K(phi(a)) (array_drag.py)."""
    return 6 * math.pi * MU * a * 1e-4 * U * sphere_array_k(4 / 3. * math.pi * a ** 3 / SPHERE_BOX ** 3)


def reported_drag(a, U):
    """The force [N] the fix reports for that drag: without the share phi of the mean gradient on the sphere
    (phi of the geometric sphere; array_drag.py)."""
    return (1 - math.pi / 6 * (SPHERE_D / SPHERE_BOX) ** 3) * array_drag(a, U)


def steady_velocity(a):
    """U_s [m/s] of the body-force-driven array with a sphere of hydrodynamic radius a [cells]: g L^3 = array drag."""
    return BODY_FORCE * (SPHERE_BOX * 1e-4) ** 3 / array_drag(a, 1.0)


def fixed_sphere_drag(ctx, offset, np=2, extra_fix="", radius=PSM_RADIUS):
    """The last thermo row of the fixed sphere at offset [cells]. With a radius range (cells), the fluid starts at
    the steady velocity of its middle and the drag is checked against the array drag with a hydrodynamic radius
    a + radius[0] to a + radius[1]; without (None), the fluid starts at rest."""
    c, a = 1.5e-3, SPHERE_D / 2.
    start = "" if radius is None else "init_velocity %.6g 0 0 " % steady_velocity(a + sum(radius) / 2)
    r = Run(ctx, np, scene(ATOMS=atom(1, c + offset[0] * 1e-4, c + offset[1] * 1e-4, c + offset[2] * 1e-4, 1e-3),
                           FIX="body_force %g 0 0 %s%s" % (BODY_FORCE, start, extra_fix), STEPS="3000",
                           THERMO="1000"), name="in.drag_%g_%g_%g" % tuple(offset))
    r.expect_success()
    last = thermo(r)[-1]
    if radius is None:
        return last
    a_mid = a + sum(radius) / 2
    U = last["Px"] / (1000.0 * (SPHERE_BOX * 1e-4) ** 3)
    delta = abs(U / steady_velocity(a_mid) - 1)
    lo, hi = (reported_drag(a + da, U) for da in radius)
    geometric = reported_drag(a, U)
    print("offset %s: F = %.6g N, array drag at U = %.5g m/s: %.6g N (geometric radius), %.6g to %.6g N (radius "
          "a %+.3f to %+.3f cells); measured / geometric %.4f; mean flow %.2f %% from steady" %
          (offset, last["fx"], U, geometric, lo, hi, radius[0], radius[1], last["fx"] / geometric, 100 * delta))
    check(delta < 0.03, "mean flow %.3g %% from the steady state it started in: the drag is far off" % (100 * delta))
    check(lo * (1 - delta) <= last["fx"] <= hi * (1 + delta),
          "drag %g N outside the array drag %g to %g N (hydrodynamic radius a %+.3f to %+.3f cells, widened by the "
          "unsteady %.2f %%)" % (last["fx"], lo, hi, radius[0], radius[1], 100 * delta))
    return last


@case
def drag_symmetry_np2(ctx):
    # Sphere centred on a cell face plane in y and z: the set-up is mirror-symmetric in y and z, so the force
    # across the flow is round-off only. 1e-10 relative leaves room for summation-order round-off (~1e-15 per cell).
    for off in ([0, 0, 0], [0.25, 0, 0], [0.5, 0, 0]):
        last = fixed_sphere_drag(ctx, off)
        print("offset %s: F = (%.6g, %.3g, %.3g) N" % (off, last["fx"], last["fy"], last["fz"]))
        check(last["fx"] > 0, "drag along the flow (+x) expected, got %g" % last["fx"])
        for k in ("fy", "fz"):
            check(abs(last[k]) <= 1e-10 * last["fx"], "force across the flow %s = %g (Fx %g)" % (k, last[k], last["fx"]))


def resistance(row):
    """Drag per superficial velocity F / U [N s/m] of a fixed-sphere run, the resistance of the array."""
    return row["fx"] / (row["Px"] / 1000.0 / (SPHERE_BOX * 1e-4) ** 3)


@case
def drag_subcell_position_np2(ctx):
    # The same sphere at 4 sub-cell positions: the drag per superficial velocity F / U (the array's resistance,
    # which the unsteady part shared by all positions leaves unchanged to first order) differs by the change of
    # the hydrodynamic radius with the position, 0.003 cells (lbm/coupling/psm/psm_radius.h), i.e. 1.76 x 0.003 / 5 = 0.11 %,
    # plus the sampling error of the solid volume (8^3 samples per cell: ~1e-4 of it, 0.01 % in radius). Tolerance
    # 0.2 % (the thesis: 2 %); measured 0.09 %. The drag F itself at equal time: same bound (measured 0.012 %).
    drags, resist = [], []
    for off in ([0, 0, 0], [0.25, 0, 0], [0.5, 0.5, 0], [0.3, 0.15, 0.4]):
        last = fixed_sphere_drag(ctx, off)
        drags.append(last["fx"])
        resist.append(resistance(last))
    spread = lambda v: (max(v) - min(v)) / (sum(v) / len(v))
    print("drag at 4 sub-cell positions: %s N, spread %.3g %%; F/U spread %.3g %% (tolerance 0.2 %%)"
          % (drags, 100 * spread(drags), 100 * spread(resist)))
    check(spread(resist) < 2e-3, "drag per velocity depends on the sub-cell position by %.3g %%" % (100 * spread(resist)))
    check(spread(drags) < 2e-3, "drag depends on the sub-cell position by %.3g %%" % (100 * spread(drags)))


@case
def drag_symmetry_mem_np2(ctx):
    # As drag_symmetry_np2 with momentum exchange: the solid cells and links are mirror-symmetric too.
    for off in ([0, 0, 0], [0.25, 0, 0], [0.5, 0, 0]):
        last = fixed_sphere_drag(ctx, off, extra_fix="method mem", radius=None)
        print("mem offset %s: F = (%.6g, %.3g, %.3g) N" % (off, last["fx"], last["fy"], last["fz"]))
        check(last["fx"] > 0, "drag along the flow (+x) expected, got %g" % last["fx"])
        for k in ("fy", "fz"):
            check(abs(last[k]) <= 1e-10 * last["fx"], "force across the flow %s = %g (Fx %g)" % (k, last[k], last["fx"]))


@case
def drag_subcell_position_mem_np2(ctx):
    # Momentum exchange at the 4 sub-cell positions of drag_subcell_position_np2. The staircase sphere changes its
    # shape with the position, so MEM is known to be noisier than PSM. Compared: the drag F at the same time and
    # the drag per superficial velocity F / U (U = fluid momentum / (rho L^3)), the resistance of the array.
    # Measured: F spread 1.6 %, F / U spread 5.6 % (lbm-sphere-array-drag near the steady state: K 1.776 to 1.877,
    # hydrodynamic radius a - 0.087 to a + 0.070 cells); PSM at the same positions: 0.1 % (F / U). Tolerance 8 %.
    drags, resist = [], []
    for off in ([0, 0, 0], [0.25, 0, 0], [0.5, 0.5, 0], [0.3, 0.15, 0.4]):
        last = fixed_sphere_drag(ctx, off, extra_fix="method mem", radius=None)
        drags.append(last["fx"])
        resist.append(resistance(last))
    spread = lambda v: (max(v) - min(v)) / (sum(v) / len(v))
    print("mem drag at 4 sub-cell positions: %s N, spread %.3g %%; F/U spread %.3g %% (tolerance 8 %%)"
          % (drags, 100 * spread(drags), 100 * spread(resist)))
    check(spread(resist) < 0.08, "drag per velocity depends on the sub-cell position by %.3g %%" % (100 * spread(resist)))


# --- a sphere rotating at fixed omega in a periodic box: torque -8 pi mu a^3 Omega -------------------------------
# d = 16 cells in a 64^3 box (volume fraction 0.008: the periodic images change the torque by O(phi), < 1 %).
# Omega a = 0.05 lattice velocity; 1500 steps = 2.3 a^2/nu, the rotlet near field is steady by then.
def rotating_sphere(ctx, extra_fix="", np=2, steps=1500):
    a, omega, c, L = 8e-4, 6.25, 3.2e-3, 6.4e-3
    # LIGGGHTS' set command has no omega: a data file with a Velocities section gives it.
    os.makedirs(ctx.workdir, exist_ok=True)
    with open(os.path.join(ctx.workdir, "rotating.data"), "w") as f:
        f.write("rotating sphere\n\n1 atoms\n1 atom types\n\n0 %g xlo xhi\n0 %g ylo yhi\n0 %g zlo zhi\n\n"
                "Atoms\n\n1 1 %.12g 2500 %.12g %.12g %.12g\n\nVelocities\n\n1 0 0 0 0 0 %.12g\n"
                % (L, L, L, 2 * a, c, c, c, omega))
    r = Run(ctx, np, scene(BOX="read_data       rotating.data", FIX=extra_fix, STEPS=str(steps), THERMO="500"),
            name="in.rotating")
    r.expect_success()
    last = thermo(r)[-1]
    return last, -8 * math.pi * MU * a ** 3 * omega


@case
def rotating_torque_np2(ctx):
    last, ref = rotating_sphere(ctx)
    report("torque 8 pi mu a^3 Omega (noble, B2)", ref, last["tz"], 0.05)
    check(abs(last["tx"]) < 1e-6 * abs(last["tz"]) and abs(last["ty"]) < 1e-6 * abs(last["tz"]),
          "torque off the rotation axis: %s" % last)


@case
def rotating_torque_mem_np2(ctx):
    # Measured +6.6 %: the staircase sphere's rough surface shears more fluid than the sphere (its hydrodynamic
    # radius for rotation is 0.17 cells larger, for the drag in the array -0.09 to +0.07 cells). Tolerance 8 %: the
    # 5 % of psm at d = 16 (measured -1.4 %) is not met by the staircase of mem.
    last, ref = rotating_sphere(ctx, extra_fix="method mem")
    report("torque 8 pi mu a^3 Omega (mem)", ref, last["tz"], 0.08)
    check(abs(last["tx"]) < 1e-6 * abs(last["tz"]) and abs(last["ty"]) < 1e-6 * abs(last["tz"]),
          "torque off the rotation axis: %s" % last)


def rotating_torque_on_the_surface(ctx, walls, tolerance):
    # The wall rules that put the wall on the sphere's surface, 3000 steps: the torque and the fluid's mass, which
    # their links' mass correction returns (without it 1.5e-4 after 3000 steps with interpolated walls); mass
    # measured 2e-13 (interpolated) and 4e-13 (central), tolerance 1e-10.
    last, ref = rotating_sphere(ctx, extra_fix="method mem mem_walls " + walls, steps=3000)
    report("torque 8 pi mu a^3 Omega (mem, %s)" % walls, ref, last["tz"], tolerance)
    check(abs(last["tx"]) < 1e-6 * abs(last["tz"]) and abs(last["ty"]) < 1e-6 * abs(last["tz"]),
          "torque off the rotation axis: %s" % last)
    print("mass drift %.3g after 3000 steps (tolerance 1e-10)" % last["drift"])
    check(abs(last["drift"]) < 1e-10, "mass drift %g" % last["drift"])


@case
def rotating_torque_mem_interpolated_np2(ctx):
    # Interpolated bounce-back puts the wall on the sphere's surface, not on the staircase. At 1500 steps the
    # torque is still 0.7 % above its value at 3000 (halfway walls alike: +6.6 % and +5.9 %), so this case runs
    # 3000 steps: measured +1.6 % (+2.3 % at 1500), tolerance 2 %.
    rotating_torque_on_the_surface(ctx, "interpolated", 0.02)


@case
def rotating_torque_mem_central_np2(ctx):
    # Central linear interpolation (Ginzburg & d'Humieres 2003) puts the wall on the surface too. Its torque falls
    # more slowly toward the steady value: measured +2.13 % at 3000 steps, +1.99 % at 6000. Tolerance 2.5 %: the
    # 2 % wanted of the steady torque, plus what is left to decay at 3000 steps (0.14 % to step 6000, less than
    # that again after it).
    rotating_torque_on_the_surface(ctx, "central", 0.025)


# --- momentum of fluid + particles in a periodic box without gravity ---------------------------------------------
@case
def momentum_periodic_np2(ctx):
    atoms = atom(1, 1.0e-3, 1.5e-3, 1.5e-3, 8e-4, v=[0.003, 0.001, 0]) + \
        atom(2, 2.1e-3, 1.4e-3, 1.7e-3, 8e-4, v=[-0.001, 0.002, 0.001]) + \
        atom(3, 1.6e-3, 2.5e-3, 0.6e-3, 6e-4, v=[0.0, -0.002, 0.003])
    r = Run(ctx, 2, scene(ATOMS=atoms, FIX="diagnostics 1", INTEGRATE="fix integr all nve/sphere", STEPS="600",
                          THERMO="100"), name="in.momentum")
    r.expect_success()
    rows = thermo(r)
    # Particles + fluid keep the particles' initial momentum to round-off (1e-9 of it: thermo prints 15 digits,
    # the fluid momentum is a sum over 27000 cells).
    worst = momentum_balance(rows, 1e-3)
    p0 = [rows[0]["p" + k] for k in "xyz"]
    scale = math.sqrt(sum(v * v for v in p0))
    print("momentum of fluid + particles: largest change %.3g of the initial momentum (tolerance 1e-9)" % worst)
    check(worst < 1e-9, "momentum not conserved: change %.3g of the initial" % worst)
    moved = abs(rows[-1]["px"] - rows[0]["px"]) / scale
    check(moved > 0.05, "the particles should lose momentum to the fluid (lost %.3g)" % moved)


def momentum_balance(rows, dt):
    """Largest change of particles + fluid momentum over the run, relative to the initial momentum. The fluid takes
    -F_n dt at every step n = 0..N (step 0 at set-up); velocity Verlet gives the particles F_n dt in two halves, so
    at step N they miss 1/2 (F_0 + F_N) dt."""
    p0 = [rows[0]["p" + k] for k in "xyz"]
    scale = math.sqrt(sum(v * v for v in p0))
    worst = 0
    for row in rows:
        for k, ref in zip("xyz", p0):
            total = row["p" + k] + row["P" + k] + 0.5 * (rows[0]["f" + k] + row["f" + k]) * dt
            worst = max(worst, abs(total - ref) / scale)
    return worst


# --- a fast sphere across the periodic face and the rank cut, 8 spheres on one rank and none on the other -----------
@case
def crossing_np2(ctx):
    # 2 ranks along x: the periodic face x = 0 is also the cut between rank 1 and rank 0. Sphere 1 (6 cells,
    # 0.15 lattice velocity = Mach 0.26, tau 0.53, Re_p 90) crosses both in one step, twice, while 8 spheres rest
    # in rank 0's half (none in rank 1's) and feel its wake. Heavy (rho_p 2e4), it keeps most of its speed: its
    # Stokes relaxation time rho_p d^2 / (18 mu) is 4000 steps (at Re_p 90 the drag is ~3x Stokes'). PSM conserves the fluid mass to round-off; fluid + particles keep their momentum
    # to round-off (the bookkeeping of momentum_balance).
    atoms = atom(1, 2.95e-3, 2.3e-3, 1.5e-3, 6e-4, density=2e4, v=[0.015, 0, 0])
    k = 2
    for x in (0.4e-3, 1.1e-3):
        for y in (0.5e-3, 1.2e-3):
            for z in (0.8e-3, 1.8e-3):
                atoms += atom(k, x, y, z, 6e-4)
                k += 1
    r = Run(ctx, 2, scene(ATOMS=atoms, PROCESSORS="2 1 1", NU="1e-7", FIX="diagnostics 1",
                          INTEGRATE="fix integr all nve/sphere", STEPS="400", THERMO="20"), name="in.crossing")
    r.expect_success()
    rows = thermo(r)
    worst = momentum_balance(rows, 1e-3)
    drift = max(abs(row["drift"]) for row in rows)
    pos = dump_positions(r)
    xs = [pos[step][1][0] for step in sorted(pos)]
    wraps = sum(1 for a, b in zip(xs, xs[1:]) if b < a)
    print("crossing: momentum change %.3g of the initial (tolerance 1e-9), mass drift %.3g (tolerance 1e-12), "
          "sphere 1 crossed the periodic face %d times, final vx %.4g m/s" % (worst, drift, wraps, pos[max(pos)][1][3]))
    check(wraps >= 2, "sphere 1 should cross the periodic face x = 0 twice (crossed %d times)" % wraps)
    check(worst < 1e-9, "momentum not conserved across the face and the cut: change %.3g of the initial" % worst)
    check(drift < 1e-12, "fluid mass drift %g" % drift)
    rest = max(math.dist(pos[max(pos)][i][:3], pos[0][i][:3]) for i in range(2, 10))
    check(rest > 0, "the resting spheres should feel the fluid set moving by sphere 1")


# --- a sphere leaving through an open (f) boundary: LIGGGHTS deletes it, the fix carries on -----------------------
@case
def leaving_np2(ctx):
    # Sphere 1 (heavy: its relaxation time is 40 times the flight) flies up through zhi (boundary f; thermo_modify lost ignore deletes it), sphere 2 settles on the
    # floor. The fix must drop sphere 1 from the fluid, keep the fluid mass to
    # round-off, and go on with one atom.
    atoms = atom(1, 1.5e-3, 1.5e-3, 2.5e-3, 6e-4, density=1e5, v=[0, 0, 0.5]) + atom(2, 0.8e-3, 0.8e-3, 1.0e-3, 6e-4)
    r = Run(ctx, 2, scene(ATOMS=atoms, PROCESSORS="1 1 2", FIX="diagnostics 10", STEPS="1200", THERMO="200",
                          THERMO_MODIFY="lost ignore", **dict(WALLED, EXTRA=GRAVITY_FLOOR)), name="in.leaving")
    r.expect_success()
    rows = thermo(r)
    drift = max(abs(row["drift"]) for row in rows)
    print("leaving: atoms %d -> %d, mass drift %.3g (tolerance 1e-12)" % (rows[0]["atoms"], rows[-1]["atoms"], drift))
    check(rows[0]["atoms"] == 2 and rows[-1]["atoms"] == 1, "sphere 1 should leave the box (atoms %d -> %d)" %
          (rows[0]["atoms"], rows[-1]["atoms"]))
    check(drift < 1e-12, "fluid mass drift %g after a sphere left" % drift)
    last = dump_positions(r)
    last = last[max(last)]
    check(set(last) == {2} and 0 < last[2][2] < 1.0e-3, "sphere 2 should settle towards the floor: %s" % last)


WALLED = dict(BOUNDARY="p p f", NU="1e-4", DTLB="1e-5", DT="2.5e-6", EVERY="4",
              INTEGRATE="fix integr all nve/sphere")
GRAVITY_FLOOR = ("fix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n"
                 "fix floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0\n")


# --- np 1, 2 and 4 give the same trajectories --------------------------------------------------------------------
def trajectories_on_1_2_4_ranks(ctx, fix=""):
    # Three spheres (6 cells) straddling the cuts (x = 1.5e-3 m on 2 ranks; and z = 1.5e-3 m on 4) and thrown
    # across them at 0.05 m/s (0.005 lattice), under gravity, above the floor.
    atoms = atom(1, 1.3e-3, 1.5e-3, 2.2e-3, 6e-4, v=[0.05, 0, 0]) + \
        atom(2, 1.6e-3, 0.8e-3, 1.6e-3, 6e-4, v=[-0.03, 0.01, -0.04]) + \
        atom(3, 0.2e-3, 2.4e-3, 1.0e-3, 6e-4, v=[-0.04, 0, 0.05])  # crosses the periodic face x = 0
    # nu = 1e-5 m^2/s, dt_LB = 1e-4 s = 40 DEM steps: the particles keep their speed for ~5e-3 s (in the WALLED
    # fluid, 10 times more viscous, they would stop within 3e-5 m).
    base = dict(WALLED, NU="1e-5", DTLB="1e-4", EVERY="40", ATOMS=atoms, EXTRA=GRAVITY_FLOOR, STEPS="4000",
                THERMO="800", FIX=fix)
    runs = {}
    for np, procs in ((1, "1 1 1"), (2, "2 1 1"), (4, "2 1 2")):
        r = Run(ctx, np, scene(PROCESSORS=procs, **base), name="in.np%d" % np)
        r.expect_success()
        runs[np] = dump_positions(r)
    ref = runs[1]
    worst, travelled = 0, 0
    for np in (2, 4):
        for step, atoms_ in ref.items():
            for i, a in atoms_.items():
                worst = max(worst, max(abs(p - q) for p, q in zip(a[:3], runs[np][step][i][:3])))
                travelled = max(travelled, math.dist(a[:3], ref[0][i][:3]))
    # Ranks sum a particle's cell forces in another order (partial sums, then reverse comm): round-off 1e-16
    # relative per force; over 4000 steps it stays far below 1e-12 m (the particles move ~4e-4 m).
    print("%s np 1/2/4: largest position difference %.3g m, particles moved up to %.3g m" %
          (fix or "psm", worst, travelled))
    check(travelled > 1e-4, "the particles should move (moved %g m)" % travelled)
    check(worst < 1e-12, "trajectories depend on the rank count: %g m" % worst)


@case
def rank_independence(ctx):
    trajectories_on_1_2_4_ranks(ctx)


@case
def rank_independence_mem(ctx):
    # mem's links are found and summed per rank, its wall rule's mass correction reduced over the ranks, and the
    # covered and fresh cells' momentum exchanged (mem_cells, the default) by the rank that holds the cell, a fresh
    # cell with the nearest image of its particle (sphere 3 crosses the periodic face): the same round-off bound as
    # psm's (measured 1e-17 m; 5.9e-10 m when a fresh cell went to the first image found).
    trajectories_on_1_2_4_ranks(ctx, "method mem mem_walls central")


# --- balance: a bed in the lower part, the subdomains cut where the cost is even ---------------------------------
BED_LAYERS = ("lattice         sc 7.5e-4 origin 0.5 0.5 0.5\n"
              "region          low block 0 3e-3 0 3e-3 0 2.2e-3 units box\n"
              "create_atoms    1 region low\n"
              "set             group all diameter 6e-4 density 2500\n")


def expected_balanced_cut(planes=60, plane_cells=900, covered_cost=5.0, r=3.0):
    """The z cut of keyword balance auto for BED_LAYERS, from the cost model the fix documents
    (core/load_balance.h): a plane costs its cells plus covered_cost per covered cell, a sphere covering
    pi (r^2 - dz^2) cells of each plane it crosses; the cut where the cumulative cost is nearest half."""
    layers = [3.75 + 7.5 * k for k in range(3)]  # sphere centres along z [cells], 16 spheres per layer
    cost = [plane_cells + covered_cost * sum(16 * math.pi * max(0.0, r * r - (k + 0.5 - c) ** 2) for c in layers)
            for k in range(planes)]
    half, acc = sum(cost) / 2, [0.0]
    for c in cost:
        acc.append(acc[-1] + c)
    return min(range(1, planes), key=lambda k: abs(acc[k] - half))


@case
def balanced_cuts_np2(ctx):
    # 48 spheres (6 cells) in 3 layers at the bottom of a 30 x 30 x 60 column, settling onto the floor, on 2 ranks
    # cut along z. Even cuts give the lower rank all the covered cells; balance z auto moves the cut down to where
    # the estimated cost is even, balance z 0.25 to plane 15. The trajectories are those of 1 rank either way.
    base = dict(WALLED, LZ="6e-3", ATOMS=BED_LAYERS, EXTRA=GRAVITY_FLOOR, STEPS="2000", THERMO="400")
    ref = Run(ctx, 1, scene(**base), name="in.np1")
    ref.expect_success()
    positions = dump_positions(ref)
    cuts = {}
    for label, keyword in (("auto", "balance z auto"), ("fraction", "balance z 0.25")):
        r = Run(ctx, 2, scene(PROCESSORS="1 1 2", FIX=keyword, **base), name="in.%s" % label)
        r.expect_success()
        m = re.search(r"cell cuts z 0 (\d+) 60", r.out)
        check(m, "no z cut in the set-up summary" + r.tail())
        cuts[label] = int(m.group(1))
        est = re.search(r"estimated cost ([\d.]+) of the mean \(even cuts ([\d.]+)", r.out)
        check(est, "no balance line in the set-up summary" + r.tail())
        got = dump_positions(r)
        worst = max(abs(p - q) for step, atoms_ in positions.items() for i, a in atoms_.items()
                    for p, q in zip(a[:3], got[step][i][:3]))
        print("%s: cut at plane %d, estimated busiest rank %s of the mean (even cuts %s), %d atoms, "
              "largest position difference from np 1 %.3g m" % (keyword, cuts[label], est.group(1), est.group(2),
                                                                  len(got[max(got)]), worst))
        check(len(got[max(got)]) == 48, "atoms lost: %d of 48" % len(got[max(got)]))
        check(worst < 1e-12, "trajectories with %s differ from np 1 by %g m" % (keyword, worst))
    check(cuts["auto"] == expected_balanced_cut(), "balance z auto cut at plane %d, the cost model gives %d" %
          (cuts["auto"], expected_balanced_cut()))
    check(cuts["fraction"] == 15, "balance z 0.25 cut at plane %d, expected 15" % cuts["fraction"])
    Run(ctx, 2, scene(PROCESSORS="1 1 2", FIX="balance z 0.3 0.6", **base), name="in.bad").expect_error(
        "keyword 'balance': 2 fraction(s) given for 2 processors along the axis; give 1 (or auto)")


# --- hard cases: no NaN, no spurious repulsion, mass conserved ----------------------------------------------------
def hard_cases(ctx, fix_extra, name, drift_tolerance):
    # 1: hits the floor at 0.5 m/s (0.05 lattice, Mach 0.087); 2-3: in contact; 4: touching the top wall.
    atoms = atom(1, 1.5e-3, 1.5e-3, 0.6e-3, 6e-4, v=[0, 0, -0.5]) + \
        atom(2, 0.8e-3, 0.8e-3, 1.5e-3, 6e-4) + atom(3, 0.8e-3, 1.4e-3, 1.5e-3, 6e-4) + \
        atom(4, 2.2e-3, 2.2e-3, 2.7e-3, 6e-4)
    r = Run(ctx, 2, scene(ATOMS=atoms, FIX="diagnostics 10 " + fix_extra, STEPS="1600", THERMO="200", **dict(
        WALLED, EXTRA=GRAVITY_FLOOR +
        "fix top all wall/gran model hertz tangential history primitive type 1 zplane 3e-3")), name=name)
    r.expect_success()
    rows = thermo(r)
    drift = max(abs(row["drift"]) for row in rows)
    print("hard cases (%s): largest mass drift %.3g (tolerance %g)" % (fix_extra or "psm", drift, drift_tolerance))
    check(drift < drift_tolerance, "mass drift %g" % drift)
    pos = dump_positions(r)
    last = pos[max(pos)]
    check(all(0 < a[2] < 3e-3 for a in last.values()), "a particle left the box: %s" % last)
    check(last[4][2] < 2.7e-3 + 1e-5, "particle at the top pushed up (spurious repulsion): z = %g" % last[4][2])


@case
def hard_cases_np2(ctx):
    # PSM conserves the fluid mass to round-off.
    hard_cases(ctx, "", "in.hard", 1e-12)


@case
def hard_cases_mem_np2(ctx):
    # With momentum exchange the fluid mean density changes with the refill (README: Momentum exchange): measured
    # 1.5e-5, tolerance 1e-4.
    hard_cases(ctx, "method mem", "in.hard_mem", 1e-4)


@case
def hard_cases_mem_interpolated_np2(ctx):
    # Interpolated walls return the mass that left on their links as a whole and do not change the refill:
    # measured 1.8e-5 (halfway 1.5e-5), the tolerance of halfway, 1e-4.
    hard_cases(ctx, "method mem mem_walls interpolated", "in.hard_mem_interpolated", 1e-4)


@case
def hard_cases_mem_central_np2(ctx):
    # Central walls return the mass as interpolated ones do, and their least wall fraction (0.05) keeps a link whose
    # wall sits on a node from flipping momentum without loss: the same tolerance.
    hard_cases(ctx, "method mem mem_walls central", "in.hard_mem_central", 1e-4)


# --- two spheres one cell apart in an up-flow: neither pushed apart nor pulled together ---------------------------
@case
def one_cell_gap_in_upflow_np2(ctx):
    # Periodic 30^3, a body force drives the fluid along +z (it reaches ~0.01 lattice); two free spheres of 6 cells
    # side by side across the flow with a 1-cell gap (centres 7 cells apart) are carried along. Stokes flow is
    # reversible: two equal spheres side by side feel no force along their line of centres; at Re_p ~0.1 any
    # inertial one moves them by far less than a cell over the run. The gap must stay at 1 cell to 0.05 cell (a
    # coupling artefact between the partially covered cells of the gap would push or pull them), and the spheres
    # must move with the flow.
    atoms = atom(1, 1.15e-3, 1.5e-3, 1.5e-3, 6e-4, density=1000) + atom(2, 1.85e-3, 1.5e-3, 1.5e-3, 6e-4,
                                                                          density=1000)
    r = Run(ctx, 2, scene(ATOMS=atoms, FIX="body_force 0 0 1 diagnostics 10", INTEGRATE="fix integr all nve/sphere",
                          STEPS="1000", THERMO="100"), name="in.gap")
    r.expect_success()
    pos = dump_positions(r)
    gaps = [(pos[s][2][0] - pos[s][1][0] - 6e-4) / 1e-4 for s in sorted(pos)]
    rise = pos[max(pos)][1][2] - pos[0][1][2]
    print("one-cell gap in up-flow: gap %.4f ... %.4f cells, the spheres rose %.3g m" % (min(gaps), max(gaps), rise))
    check(max(abs(g - 1) for g in gaps) < 0.05, "the gap left 1 +- 0.05 cells: %s" % ["%.3f" % g for g in gaps])
    check(rise > 1e-4, "the spheres should rise with the flow (rose %g m)" % rise)


# --- tau 0.51 with density ratios 1.05 and 2000 -------------------------------------------------------------------
@case
def density_ratios_tau051_np2(ctx):
    # tau 0.51 (nu 1e-6 m^2/s, dt_LB 3.33e-5 s), walls in z. Sphere 1 (6 cells, rho_p/rho_f 1.05: the explicit
    # coupling's added-mass limit is near 1) settles; its Stokes velocity dRho g d^2 / (18 mu) is 9.8 mm/s
    # (Re 5.9: it settles slower). Sphere 2 (rho_p/rho_f 2000) falls nearly freely 0.7 mm and hits the floor at
    # ~0.12 m/s (Mach 0.07), bounces (restitution 0.5) and rests by 0.04 s. PSM keeps the mass to round-off; nothing blows up, nobody is launched.
    u_stokes = 50 * 9.81 * 6e-4 ** 2 / (18 * 1e-3)
    atoms = atom(1, 0.8e-3, 0.8e-3, 2.0e-3, 6e-4, density=1050) + atom(2, 2.2e-3, 2.2e-3, 1.0e-3, 6e-4, density=2e6)
    r = Run(ctx, 2, scene(ATOMS=atoms, FIX="diagnostics 10", STEPS="4800", THERMO="400",
                          **dict(WALLED, NU="1e-6", DTLB="3.3333333333333e-5", DT="8.33333333333325e-6",
                                 EXTRA=GRAVITY_FLOOR)), name="in.ratios")
    r.expect_success()
    rows = thermo(r)
    drift = max(abs(row["drift"]) for row in rows)
    pos = dump_positions(r)
    light = [pos[s][1] for s in sorted(pos)]
    heavy = pos[max(pos)][2]
    fastest = max(abs(a[5]) for a in light)
    print("tau 0.51: mass drift %.3g; sphere 1 (1.05) fastest |vz| %.3g m/s (Stokes %.3g), fell %.3g m; sphere 2 "
          "(2000) at z %.4g m, vz %.3g m/s" % (drift, fastest, u_stokes, light[0][2] - light[-1][2], heavy[2],
                                              heavy[5]))
    check(drift < 1e-12, "mass drift %g" % drift)
    check(fastest < 1.5 * u_stokes, "sphere 1 (density ratio 1.05) reached %g m/s, above 1.5 x its Stokes velocity"
          " %g: the coupling feeds energy into it" % (fastest, u_stokes))
    check(light[-1][2] < light[0][2], "sphere 1 should settle")
    check(2.7e-4 < heavy[2] < 3.1e-4 and abs(heavy[5]) < 0.01,
          "sphere 2 should rest on the floor (z = r = 3e-4 m): z %g, vz %g" % (heavy[2], heavy[5]))


# --- init_velocity: a column with a velocity inlet and an open outlet starts at the inlet velocity ----------------
# 20 x 20 x 40 cells, periodic in x and y, velocity inlet U (0.05 lattice) at zlo, outflow at zhi, no particle. A
# uniform stream at the rest density is an exact steady state of this column, so starting from it the fluid must
# stay there: momentum rho V U and Mach U / c_s at every diagnostics step to 1e-6 (round-off over 400 steps is
# ~1e-13). Started from rest instead, the inlet launches a pressure wave rho c_s U that rings between inlet and
# outlet (the quarter-wave mode): the momentum starts at 0 and the Mach number overshoots U / c_s.
@case
def init_velocity_column_np2(ctx):
    u, lx, lz = 0.005, 2e-3, 4e-3
    fix = "bc zlo velocity 0 0 %g bc zhi outflow init_velocity 0 0 %g diagnostics 100" % (u, u)
    # LIGGGHTS' granular properties need an atom: a held sphere of 0.01 cells on cell faces, which covers none of
    # the 8^3 sub-cell samples (1/16 cell off the faces) and so no fluid.
    r = Run(ctx, 2, scene(BOUNDARY="p p f", LX="%g" % lx, LY="%g" % lx, LZ="%g" % lz, FIX=fix, STEPS="400",
                          ATOMS=atom(1, lx / 2, lx / 2, lz / 2, 1e-6)), name="in.init_velocity")
    r.expect_success()
    p_ref = 1000.0 * lx * lx * lz * u
    for row in thermo(r):
        print("step %d: fluid momentum %.12g kg m/s (reference rho V U = %.12g), across %.3g %.3g"
              % (row["step"], row["Pz"], p_ref, row["Px"], row["Py"]))
        check(abs(row["Pz"] / p_ref - 1) < 1e-6, "fluid momentum %g at step %d, reference %g: the fluid did not "
              "start as (or leave) the inlet's uniform stream" % (row["Pz"], row["step"], p_ref))
        check(abs(row["Px"]) + abs(row["Py"]) < 1e-9 * p_ref, "momentum across the column: %g %g" %
              (row["Px"], row["Py"]))


# --- a sphere settling from rest in a periodic box: Schiller-Naumann terminal velocity, box-corrected -------------
#
#      +-----------------+   periodic in x, y, z; L = 4 d (solid fraction phi = pi/6 (d/L)^3 = 0.0082)
#      |        ^ f_b    |   gravity -z on the sphere; with the fix's buoyancy -rho_f V g its net weight is
#      |       ( )       |   W = (rho_p - rho_f) V g; body force f_b (+z) on the fluid
#      |        | W      |
#      +-----------------+
#
# Momentum balance: the sphere passes W to the fluid through the drag; without an opposing force the whole
# periodic system would accelerate at W / M. The fix's body_force acts on the fluid with the weight (1 - B) of
# each cell (collision_psm.h: (1 - B) Omega^f carries the Guo forcing), i.e. on the volume V_box - V outside the
# sphere (to O(B - eps) in the surface cells), so f_b = W / (V_box - V) makes the net force on fluid + sphere zero:
# the periodic-array set-up of Hasimoto 1959, a mean pressure gradient G = f_b balancing the weight. Checked: the
# total momentum stays below 1 % of the impulse W t an unbalanced box would gain (measured 0.2 %: the B - eps part).
# In Hasimoto's array the mean gradient also pushes on the sphere (G V); here the sphere gets W alone and the fluid
# f_b, the same flow, so the array drag that corresponds is G V_box = W / (1 - phi) (0.8 % more than W at L = 4 d).
#
# Reference: a sphere in a simple cubic array sedimenting at U relative to the zero-volume-flux frame feels the
# Stokes drag 3 pi mu d U K(phi) (Hasimoto 1959 / Sangani & Acrivos 1982: validation/drag_references.py). The box
# correction is applied to the Stokes part of Schiller-Naumann (1933), c_D = 24/Re (K + 0.15 Re^0.687), and the
# terminal velocity
# solves W = 3 pi mu d U (K + 0.15 Re^0.687). U is measured as (1 - phi)(U_p - u_fluid), u_fluid the mean velocity
# of the fluid outside the sphere (the fix's fluid momentum minus the fluid inside the sphere, moving with it).
#
# Re = 0.1, not 1-10: Hasimoto's correction is a Stokes result and holds while the box is inside the Oseen length
# nu/U, i.e. Re L/d < 1. Measured at d = 8 cells (tau 0.8): velocity error +8.5 % at Re 0.05, +11.7 % at Re 0.3,
# +17 % at Re 1 - the excess over the Stokes-limit error is the reference failing (inertia screens the periodic
# images), not the fluid. The Stokes-limit error itself (+8.5 % at d = 8, +4.9 % at d = 12, tau 1.0: +10 % at d = 8)
# fits a hydrodynamic radius 0.2 cells smaller than the geometric one (drag ~ a K(a): 1.54 % per % of radius).
def settling_sphere(ctx, d_cells, steps, re_target=0.1, rho_p=2000.0, np=2, tau=0.8, extra_fix=""):
    dx, rho_f, dt = 1e-4, 1000.0, 1e-3
    nu = (tau - 0.5) * dx ** 2 / (3 * dt)
    mu = rho_f * nu
    d, L = d_cells * dx, 4 * d_cells * dx
    V, Vbox = math.pi / 6 * d ** 3, L ** 3
    phi = V / Vbox
    K = hasimoto_k(phi)
    re = lambda U: U * d / nu
    drag = lambda U: periodic_array_drag(U, d, nu, rho_f, phi)  # the reference
    drag_whole = lambda U: 3 * math.pi * mu * d * U * K * (1 + 0.15 * re(U) ** 0.687)  # K on the whole, for comparison
    U_target = re_target * nu / d
    W = drag(U_target)
    g = W / ((rho_p - rho_f) * V)
    f_b = W / (Vbox - V)

    def terminal(drag_of):  # the array drag that corresponds to W is f_b V_box = W / (1 - phi)
        return terminal_velocity(f_b * Vbox, drag_of, 10 * U_target)
    U_ref, U_mult = terminal(drag), terminal(drag_whole)
    c = L / 2
    r = Run(ctx, np, scene(LX="%g" % L, LY="%g" % L, LZ="%g" % L, ATOMS=atom(1, c, c, c, d, density=rho_p),
                           EXTRA="fix gravi all gravity %.12g vector 0.0 0.0 -1.0\n" % g,
                           NU="%.12g" % nu, FIX="body_force 0 0 %.12g diagnostics %d %s" % (f_b, steps // 10, extra_fix), INTEGRATE="fix integr all nve/sphere",
                           STEPS=str(steps), THERMO=str(steps // 10)), name="in.settling_%d%s" % (d_cells, extra_fix.replace(" ", "_")))
    r.expect_success()
    rows = thermo(r)
    m_p = rho_p * V

    def slip(row):
        # Sphere velocity relative to the fluid outside it: the fluid momentum of the fix (entries 10-12) includes
        # the fluid inside the sphere, which moves with it; superficial velocity = (1 - phi) x interstitial.
        # With method mem the cells inside the sphere are solid and not in the fluid momentum.
        Up = row["pz"] / m_p
        inside = 0.0 if "mem" in extra_fix else rho_f * V * Up
        u_out = (row["Pz"] - inside) / (rho_f * (Vbox - V))
        return (1 - phi) * (u_out - Up)  # the fluid's mean velocity in the sphere's frame, +z for a falling sphere
    U = [slip(row) for row in rows]
    P = rows[-1]["pz"] + rows[-1]["Pz"]
    print("settling d = %d cells, L = %d cells: phi %.4g, K %.4f, g %.4g m/s^2, f_b %.4g N/m^3, Re %.3g, "
          "Mach %.3g" % (d_cells, 4 * d_cells, phi, K, g, f_b, re(U_ref), U_ref / 0.1 / math.sqrt(1 / 3.)))
    print("slip velocity by time: %s m/s" % " ".join("%.5g" % u for u in U))
    print("total momentum fluid + sphere %.3g kg m/s (sphere momentum %.3g); K on the whole correlation would give "
          "U = %.5g m/s" % (P, rows[-1]["pz"], U_mult))
    t = steps * 1e-3
    print("net momentum fluid + sphere: %.3g of the impulse W t = %.3g kg m/s of an unbalanced box" % (P / (W * t), W * t))
    check(abs(U[-1] - U[-2]) < 0.005 * abs(U[-1]), "not terminal yet: %s" % U[-3:])
    check(abs(P) < 0.01 * W * t, "net momentum of fluid + sphere %g, W t = %g: body force unbalanced" % (P, W * t))
    return U[-1], U_ref


@case
def settling_sphere_d8_np2(ctx):
    # The quick variant: d = 8 cells, 32^3 box, 1800 steps = 6.9 L^2 / (4 pi^2 nu) (the e-folding time of the
    # slowest periodic mode). Tolerance 12 % (measured +8.4 %): a wrong force scale (lattice to SI), a missing
    # buoyancy or an unbalanced box is off by far more.
    U, U_ref = settling_sphere(ctx, 8, 1800)
    report("terminal velocity Schiller-Naumann + Hasimoto (d 8)", U_ref, U, 0.12)


@case
def settling_sphere_d12_np2(ctx):
    # d = 12 cells, 48^3 box, 4000 steps (6.9 e-folding times as above), ~10 s on 2 cores, with the calibrated
    # hydrodynamic radius (hydrodynamic_radius auto: -0.116 cells at tau 0.8 from the fixed-sphere drag in a
    # periodic array, lbm/coupling/psm/psm_radius.h; not fitted to this case). Tolerance 5 %; measured +1.8 %, without the
    # calibration +4.9 %.
    U, U_ref = settling_sphere(ctx, 12, 4000, extra_fix="hydrodynamic_radius auto")
    report("terminal velocity Schiller-Naumann + Hasimoto (d 12, auto radius)", U_ref, U, 0.05)


@case
def settling_sphere_d16_np2(ctx):
    # d = 16 cells, 64^3 box, 7200 steps (6.9 e-folding times), tolerance 5 %; 1-2 minutes on 2 cores:
    # ctest label "long".
    U, U_ref = settling_sphere(ctx, 16, 7200)
    report("terminal velocity Schiller-Naumann + Hasimoto (d 16)", U_ref, U, 0.05)


@case
def settling_sphere_mem_d12_np2(ctx):
    # The d = 12 case with momentum exchange (staircase sphere, moving bounce-back, refilled cells).
    U, U_ref = settling_sphere(ctx, 12, 4000, extra_fix="method mem")
    report("terminal velocity Schiller-Naumann + Hasimoto (d 12, mem)", U_ref, U, 0.05)


@case
def settling_sphere_mem_interpolated_d12_np2(ctx):
    # The same with interpolated walls: a moving sphere, covered and refilled cells, the wall at the surface.
    U, U_ref = settling_sphere(ctx, 12, 4000, extra_fix="method mem mem_walls interpolated")
    report("terminal velocity Schiller-Naumann + Hasimoto (d 12, mem interpolated)", U_ref, U, 0.05)


if __name__ == "__main__":
    sys.exit(run_cases(CASES, __doc__))
