#!/usr/bin/env python3
"""Coupled restart of fix lbm_couple: the real liggghts-lbm, continued from LIGGGHTS restart files.

    run_restart.py CASE LIGGGHTS_LBM WORKDIR -- MPIRUN [MPIRUN ARGS...]

Run A makes N + M DEM steps; run B makes N, writes a restart file (with the fluid's checkpoint beside it), and a
new process reads it, defines the fix again and makes M more. The dumps of both (positions, velocities, angular
velocities and held hydrodynamic forces at 17 digits) and the fluid at the end (the populations of a checkpoint
written with a last restart file) must agree to the last bit. Then the refusals: other settings, a missing or
truncated checkpoint; and a run killed while it writes a checkpoint continues from the one before.

Scene: a 3 mm box (30^3 cells of 0.1 mm, periodic in x and y, walls in z), four spheres of 6 cells thrown at
0.05 m/s with spin, nu = 1e-5 m^2/s, dt_LB = 1e-4 s = 40 DEM steps; N = 410 DEM steps, so the restart falls
between two fluid updates (the last at step 400) while the spheres are fast: with method mem they uncover cells at
the next update, which the fluid refills from the solid cells of the last one. No sphere touches another or a
wall.
"""
import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_e2e import Failure, Run, check, run_cases  # noqa: E402

N, M = 410, 1610  # DEM steps before and after the restart
FIX = "fix lb all lbm_couple dx 1e-4 nu 1e-5 rho 1000 dt 1e-4 every 40 diagnostics 10"
ERROR = "ERROR: Fix lbm_couple (id lb): "
# Each sphere in its own quadrant of x and y, 4.5 cells from the cuts of 2 and 4 ranks (x, y = 1.5 mm) and from
# the periodic faces: every rank count sums a sphere's force over the same cells in the same order.
SPHERES = [((0.75e-3, 0.75e-3, 1.0e-3), (0.004, -0.002, 0.05), (300, 0, -200)),
           ((2.25e-3, 0.75e-3, 2.0e-3), (-0.003, 0.002, -0.05), (0, 400, 0)),
           ((0.75e-3, 2.25e-3, 2.0e-3), (0.002, 0.003, -0.04), (-300, 100, 0)),
           ((2.25e-3, 2.25e-3, 1.0e-3), (-0.002, -0.004, 0.045), (0, 0, 500))]
# Spheres across the cuts and a periodic face (as in run_physics.py rank_independence): the same rank count only.
SPHERES_ACROSS = [((1.3e-3, 1.5e-3, 2.2e-3), (0.05, 0, 0), (0, 0, 300)),
                  ((1.6e-3, 0.8e-3, 1.2e-3), (-0.03, 0.01, -0.04), (200, 0, 0)),
                  ((0.2e-3, 2.4e-3, 1.0e-3), (-0.04, 0, 0.05), (0, -300, 0))]
PROCESSORS = {1: "1 1 1", 2: "2 1 1", 4: "2 2 1"}
DUMP_COLUMNS = "id x y z vx vy vz omegax omegay omegaz f_lb[1] f_lb[2] f_lb[3] f_lb[4] f_lb[5] f_lb[6]"

NEW = """atom_style      granular
atom_modify     map array
boundary        p p f
newton          off
communicate     single vel yes
units           si
processors      {procs}
region          box block 0 {box} 0 {box} 0 {box} units box
create_box      1 box
{atoms}
"""
CONTINUED = """atom_modify     map array
newton          off
communicate     single vel yes
processors      {procs}
read_restart    {restart}
"""
BODY = """neighbor        0.0002 bin
neigh_modify    delay 0
fix             m1 all property/global youngsModulus peratomtype 5.e6
fix             m2 all property/global poissonsRatio peratomtype 0.45
fix             m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix             m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style      gran model hertz tangential history
pair_coeff      * *
timestep        2.5e-6
fix             gravi all gravity 9.81 vector 0.0 0.0 -1.0
{fix}
fix             integr all nve/sphere
thermo_style    custom step atoms f_lb[1] f_lb[2] f_lb[3] f_lb[4] f_lb[10]
thermo_modify   format float %.17g
thermo          500
dump            d all custom 10 {dump} {columns}
dump_modify     d sort id format "%d{floats}"
{run}
"""


def atoms(spheres):
    s = ""
    for i, (x, v, w) in enumerate(spheres, 1):
        s += "create_atoms    1 single %.12g %.12g %.12g units box\n" % x
        s += "set             atom %d diameter 6e-4 density 2500\n" % i
        s += "set             atom %d vx %.12g vy %.12g vz %.12g\n" % ((i,) + v)
        s += "set             atom %d omegax %.12g omegay %.12g omegaz %.12g\n" % ((i,) + w)
    return s


def script(head, fix, dump, run):
    floats = " %.17g" * (len(DUMP_COLUMNS.split()) - 1)
    body = BODY.format(fix=fix, dump=dump, columns=DUMP_COLUMNS, floats=floats, run=run)
    return head + body.replace("f_lb[", "f_%s[" % fix.split()[1])


def new_script(np, name, spheres, fix, run, box="3e-3"):
    return script(NEW.format(procs=PROCESSORS[np], atoms=atoms(spheres), box=box), fix, "dump." + name, run)


def new_run(ctx, np, name, spheres, fix, run):
    return Run(ctx, np, new_script(np, name, spheres, fix, run), name="in." + name)


def continued_run(ctx, np, name, restart, fix, run):
    text = script(CONTINUED.format(procs=PROCESSORS[np], restart=restart), fix, "dump." + name, run)
    return Run(ctx, np, text, name="in." + name)


def snapshots(text):
    """{step: the dump lines of that step}, from a LIGGGHTS dump."""
    out, lines, i = {}, text.splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step, n = int(lines[i + 1]), int(lines[i + 3])
            out[step] = lines[i + 9:i + 9 + n]
            i += 9 + n
        else:
            i += 1
    return out


def populations(path):
    import h5py
    with h5py.File(path, "r") as f:
        d = f["populations"]
        return d[...].tobytes(), int(d.attrs["step"])


def first_difference(a, b):
    for step in sorted(a):
        if step in b and a[step] != b[step]:
            for la, lb in zip(a[step], b[step]):
                if la != lb:
                    return "step %d:\n  A %s\n  B %s" % (step, la, lb)
    return None


def compare_continuation(ctx, np_first, np_second, spheres, extra="", write="write_restart half.rst"):
    """Run A (N + M steps on np_first ranks) against run B (N steps on np_first, restart, M on np_second)."""
    fix = FIX + extra
    a = new_run(ctx, np_first, "a", spheres, fix, "run %d\nwrite_restart end_a.rst" % (N + M))
    a.expect_success()
    b1 = new_run(ctx, np_first, "b1", spheres, fix, ("%s\nrun %d" % (write, N)) if write.startswith("restart")
                 else "run %d\n%s" % (N, write))
    b1.expect_success()
    restart = "half.rst" if not write.startswith("restart") else "half.%d.rst" % N
    check(os.path.exists(os.path.join(ctx.workdir, restart + ".lbm.h5")),
          "no fluid checkpoint beside the restart file %s" % restart + b1.tail())
    b2 = continued_run(ctx, np_second, "b2", restart, fix, "run %d\nwrite_restart end_b.rst" % M)
    b2.expect_success()
    check("the fluid continues from '%s.lbm.h5' at LBM step %d" % (restart, N // 40 + 1) in b2.out,
          "run B does not say it continues the fluid" + b2.tail())

    da, db = snapshots(a.read("dump.a")), snapshots(b2.read("dump.b2"))
    steps = [s for s in sorted(db) if s in da]
    check(steps and steps[0] == N and steps[-1] == N + M, "dump steps of run B: %s" % steps[:3])
    moved = max(abs(float(la.split()[3]) - float(lb.split()[3]))
                for la, lb in zip(da[0], da[N + M]))
    check(moved > 5e-5, "the spheres should move by half a cell or more in z (moved %g m)" % moved)
    diff = first_difference(da, db)
    check(diff is None, "run B differs from run A at %s" % diff)

    fa, step_a = populations(os.path.join(ctx.workdir, "end_a.rst.lbm.h5"))
    fb, step_b = populations(os.path.join(ctx.workdir, "end_b.rst.lbm.h5"))
    check(step_a == step_b == (N + M) // 40 + 1, "checkpoint steps %d and %d" % (step_a, step_b))
    check(fa == fb, "the fluid of run B differs from run A's at the end")
    left = [n for n in os.listdir(ctx.workdir) if n.endswith(".partial")]
    check(not left, "temporary files left behind: %s" % left)
    print("np %d -> %d%s: %d dump steps x %d spheres and %d populations identical to the last bit"
          % (np_first, np_second, extra, len(steps), len(da[0]), len(fa) // 8))


CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


@case
def psm_np1(ctx):
    compare_continuation(ctx, 1, 1, SPHERES_ACROSS)


@case
def psm_np2(ctx):
    compare_continuation(ctx, 2, 2, SPHERES_ACROSS)


@case
def mem_np2(ctx):
    # Written by `restart N file` during the run, not by write_restart after it.
    compare_continuation(ctx, 2, 2, SPHERES_ACROSS, " method mem", write="restart %d half.*.rst" % N)


@case
def mem_cells_np2(ctx):
    # Interpolated walls with the covered / uncovered cells' momentum exchanged (mem_cells): the mapping rebuilt
    # after the restart exchanges nothing, the next one the same as run A's.
    compare_continuation(ctx, 2, 2, SPHERES_ACROSS, " method mem mem_walls interpolated mem_cells yes",
                         write="restart %d half.*.rst" % N)


@case
def psm_np1_to_np2(ctx):
    compare_continuation(ctx, 1, 2, SPHERES)


@case
def psm_np2_to_np4(ctx):
    compare_continuation(ctx, 2, 4, SPHERES)


@case
def mem_np1_to_np2(ctx):
    compare_continuation(ctx, 1, 2, SPHERES, " method mem")


@case
def mem_np2_to_np4(ctx):
    compare_continuation(ctx, 2, 4, SPHERES, " method mem")


# --- multisphere bodies, as the union of their spheres or as a voxel template -------------------------------------
# The scenes of run_bodies.py (physics.in: periodic 30^3 cells, dt_LB = timestep = 1e-3 s, no gravity): a dumbbell
# thrown towards the cut x = 15 cells and a second body across the periodic face x = 0, both spinning. fix
# multisphere keeps its bodies in the restart file too and is defined again after read_restart (the insertion
# fixes are not). Restart at step 55 of 205. No body's centre of mass crosses a cut after the restart: LIGGGHTS
# 3.8's fix multisphere continues a body whose owner rank changes after a restart differently from the run in one
# go even without the fluid (mode none, this dumbbell thrown across the cut on 2 ranks: 1e-5 m at the change), so
# that is not tested here.
def compare_bodies(ctx, np_first, np_second, extra, fix, n=55, m=150):
    from run_physics import scene
    floats = " %.17g" * (len(DUMP_COLUMNS.split()) - 1)
    dump = ("fix ms all multisphere\ndump d2 all custom 5 dump.{name} %s\ndump_modify d2 sort id format \"%%d%s\"\n"
            % (DUMP_COLUMNS, floats))

    def physics_scene(np, name, atoms, run):
        return scene(PROCESSORS=PROCESSORS[np], EXTRA=atoms, FIX=fix, INTEGRATE=dump.format(name=name), STEPS=run,
                     THERMO="100")

    a = Run(ctx, np_first, physics_scene(np_first, "a", extra, "%d\nwrite_restart end_a.rst" % (n + m)),
            name="in.a")
    a.expect_success()
    b1 = Run(ctx, np_first, physics_scene(np_first, "b1", extra, "%d\nwrite_restart half.rst" % n), name="in.b1")
    b1.expect_success()
    lines = physics_scene(np_second, "b2", "", "%d\nwrite_restart end_b.rst" % m).splitlines()
    box = next(k for k, l in enumerate(lines) if l.startswith("create_box"))
    text = CONTINUED.format(procs=PROCESSORS[np_second], restart="half.rst") + "\n".join(lines[box + 1:]) + "\n"
    b2 = Run(ctx, np_second, text, name="in.b2")
    b2.expect_success()
    check("the fluid continues from 'half.rst.lbm.h5'" in b2.out, "run B does not continue the fluid" + b2.tail())
    da, db = snapshots(a.read("dump.a")), snapshots(b2.read("dump.b2"))
    steps = [t for t in sorted(db) if t in da]
    check(steps and steps[0] == n and steps[-1] == n + m, "dump steps of run B: %s" % steps[:3])
    diff = first_difference(da, db)
    check(diff is None, "run B differs from run A at %s" % diff)
    fa, _ = populations(os.path.join(ctx.workdir, "end_a.rst.lbm.h5"))
    fb, _ = populations(os.path.join(ctx.workdir, "end_b.rst.lbm.h5"))
    check(fa == fb, "the fluid of run B differs from run A's at the end")
    print("bodies, np %d -> %d (%s): %d dump steps x %d atoms and %d populations identical to the last bit"
          % (np_first, np_second, fix, len(steps), len(da[n]), len(fa) // 8))


def dumbbell(centre, slow=1.0):
    import math
    from run_bodies import A, R, body
    c = A / math.sqrt(3)
    spheres = [(-c, -c, -c, R), (c, c, c, R)]
    return spheres, body("a", spheres, centre, vel=(0.006 / slow, 0.001 / slow, 0.004 / slow), omega=(2.0, -1.0, 3.0))


@case
def bodies_np2(ctx):
    # Bodies of two spheres: fix multisphere sums the forces of a body's atoms in their local order, which
    # read_restart changes (measured: 5 before 4), so a body of three or more spheres continues with round-off
    # differences in LIGGGHTS itself; a sum of two terms does not depend on the order.
    from run_bodies import body
    _, a = dumbbell((1.1e-3, 1.6e-3, 1.2e-3))
    b = body("b", [(-2e-4, 0, 0, 2.5e-4), (2e-4, 0, 1e-4, 2e-4)], (0.4e-3, 0.6e-3, 2.3e-3),
             vel=(-0.005, 0, 0), omega=(0, 0, 4.0), seed=32452843, mstype=2)
    compare_bodies(ctx, 2, 2, a + b, "buoyancy no")


@case
def bodies_np1_to_np2(ctx):
    # The dumbbell 1.8 cells from the cut and from the periodic faces of 2 ranks, moving 1.2 cells.
    _, a = dumbbell((0.75e-3, 1.5e-3, 1.5e-3), slow=10)
    compare_bodies(ctx, 1, 2, a, "buoyancy no")


@case
def template_np2(ctx):
    from run_templates import write_template
    spheres, a = dumbbell((2.2e-3, 1.6e-3, 1.2e-3))
    kw, _ = write_template(ctx, "dumbbell", spheres)
    compare_bodies(ctx, 2, 2, a, "buoyancy no " + kw)


@case
def template_mem_np2(ctx):
    # method mem: the template's solid cells of the last mapping restored, the fresh cells after it refilled alike.
    from run_templates import write_template
    spheres, a = dumbbell((2.2e-3, 1.6e-3, 1.2e-3))
    kw, _ = write_template(ctx, "dumbbell", spheres)
    compare_bodies(ctx, 2, 2, a, "buoyancy no method mem mem_walls interpolated " + kw)


def template_np1_to_np2_with(ctx, fix):
    from run_templates import write_template
    spheres, a = dumbbell((0.75e-3, 1.5e-3, 1.5e-3), slow=10)
    kw, _ = write_template(ctx, "dumbbell", spheres)
    compare_bodies(ctx, 1, 2, a, "buoyancy no " + fix + kw)


@case
def template_np1_to_np2(ctx):
    template_np1_to_np2_with(ctx, "")


# Halfway walls: with interpolated ones this case differs by round-off (1e-16 of the velocities), presumably from
# their mass correction, summed over the ranks in another order on 2 ranks than on 1 (not traced further).
@case
def template_mem_np1_to_np2(ctx):
    template_np1_to_np2_with(ctx, "method mem ")


# --- refusals -----------------------------------------------------------------------------------------------------
def half_restart(ctx, run="run %d\nwrite_restart half.rst" % N):
    r = new_run(ctx, 1, "b1", SPHERES, FIX, run)
    r.expect_success()


def expect_refusal(ctx, message, fix=FIX):
    r = continued_run(ctx, 1, "b2", "half.rst", fix, "run 100")
    r.expect_error(message)


@case
def refuses_other_settings(ctx):
    half_restart(ctx)
    head = "restart: the fluid checkpoint 'half.rst.lbm.h5' was written with other settings: "
    tail = (". The fluid continues only with the same dx, box, tau (dt and timestep), collision, les and method; "
            "to start the fluid from rest instead, give the fix another ID")
    # dx 0.15 mm: 20 cells, and tau = 1/2 + 3 nu dt / dx^2 = 0.6333. (The box itself comes from the restart file;
    # LIGGGHTS refuses change_box before the fix has taken its per-atom entry.)
    expect_refusal(ctx, head + "dx 0.00015 m here, 0.0001 m in the checkpoint; lattice 20 x 20 x 20 cells here, "
                   "30 x 30 x 30 in the checkpoint (box / dx); tau 0.633333 here, 0.8 in the checkpoint" + tail,
                   fix=FIX.replace("dx 1e-4", "dx 1.5e-4"))
    expect_refusal(ctx, head + "tau 1.1 here, 0.8 in the checkpoint" + tail, fix=FIX.replace("nu 1e-5", "nu 2e-5"))
    expect_refusal(ctx, head + "collision bgk here, trt in the checkpoint; method mem here, psm in the checkpoint" +
                   tail, fix=FIX + " collision bgk method mem")
    # Another fix ID takes nothing from the restart file: the fluid starts from rest.
    r = continued_run(ctx, 1, "b2", "half.rst", FIX.replace("fix lb ", "fix lb2 "), "run 100")
    r.expect_success()
    check("the fluid continues" not in r.out, "fix lb2 took the fluid of fix lb" + r.tail())


@case
def refuses_damaged_checkpoint(ctx):
    half_restart(ctx, "run %d\nwrite_restart half.rst\nrun 400\nwrite_restart later.rst" % N)
    path = os.path.join(ctx.workdir, "half.rst.lbm.h5")
    kept = open(path, "rb").read()
    os.remove(path)
    expect_refusal(ctx, "restart: the fluid checkpoint 'half.rst.lbm.h5' is missing: it is written beside the "
                   "restart file (the restart file's name + .lbm.h5), and its path is taken relative to the working "
                   "directory of the run that wrote it")
    with open(path, "wb") as f:
        f.write(kept[:len(kept) // 2])
    expect_refusal(ctx, "restart: the fluid checkpoint 'half.rst.lbm.h5' cannot be read (truncated or damaged?): ")
    with open(path, "wb") as f:
        f.write(open(os.path.join(ctx.workdir, "later.rst.lbm.h5"), "rb").read())
    expect_refusal(ctx, "restart: the fluid checkpoint 'half.rst.lbm.h5' holds LBM step 21, but the restart file "
                   "was written at LBM step 11: it belongs to another restart file")


# --- an unstable fluid names the restart file to continue from -----------------------------------------------------
@case
def instability_names_restart(ctx):
    # A body force of 1e6 N/m^3 accelerates the fluid to Mach 0.5 within a few steps (diagnostics every 10).
    blow_up = FIX + " body_force 0 0 1e6"
    r = new_run(ctx, 1, "new", SPHERES, blow_up, "run 2000")
    r.expect_error("fluid unstable at step ")
    check("; no restart file was written or read by this run (write_restart, restart)" in r.out,
          "no word about a restart file" + r.tail())
    half_restart(ctx)
    r = continued_run(ctx, 1, "b2", "half.rst", blow_up, "run 2000")
    r.expect_error("fluid unstable at step ")
    m = re.search(r"the last fluid state is in (lbm_couple_lb_unstable_\d{8}\.h5); continue from the restart file "
                  r"half\.rst \(with its fluid checkpoint\)", r.out)
    check(m, "the message names no last state or restart file" + r.tail())
    check(os.path.exists(os.path.join(ctx.workdir, m.group(1))), "no file " + m.group(1))


# --- a run killed while it writes a checkpoint continues from the one before --------------------------------------
@case
def killed_during_checkpoint_np2(ctx):
    # 64^3 cells: a 40 MB checkpoint with every restart file (`restart 40`, every LBM step). The run is killed
    # (SIGKILL) while a checkpoint is being written (its .partial on disk), after at least two complete ones.
    fix = FIX.replace("diagnostics 10", "diagnostics 100")
    os.makedirs(ctx.workdir, exist_ok=True)
    for _ in range(3):
        for f in os.listdir(ctx.workdir):
            if f.startswith("crash."):
                os.remove(os.path.join(ctx.workdir, f))
        text = new_script(2, "killed", SPHERES, fix, "restart 40 crash.*.rst\nrun 4000", box="6.4e-3")
        with open(os.path.join(ctx.workdir, "in.killed"), "w") as f:
            f.write(text)
        p = subprocess.Popen(ctx.mpirun + ["-np", "2", ctx.exe, "-in", "in.killed", "-echo", "none", "-log",
                                           "log.killed", "-screen", "none"], cwd=ctx.workdir,
                             start_new_session=True)
        partial, t0 = None, time.time()
        while p.poll() is None and time.time() - t0 < 120:
            names = os.listdir(ctx.workdir)
            written = [n for n in names if n.endswith(".rst.lbm.h5")]
            partial = next((n for n in names if n.endswith(".lbm.h5.partial")), None)
            if partial and len(written) >= 2:
                os.killpg(p.pid, signal.SIGKILL)
                break
            time.sleep(0.001)
        p.wait()
        if partial and os.path.exists(os.path.join(ctx.workdir, partial)):
            break
    check(partial and os.path.exists(os.path.join(ctx.workdir, partial)),
          "could not kill the run while it wrote a checkpoint")
    # The newest restart file that is complete (as long as the first one) and has its checkpoint.
    steps = sorted(int(m.group(1)) for m in (re.match(r"crash\.(\d+)\.rst$", n) for n in os.listdir(ctx.workdir))
                   if m)
    size = os.path.getsize(os.path.join(ctx.workdir, "crash.%d.rst" % steps[0]))
    last = max(s for s in steps if os.path.getsize(os.path.join(ctx.workdir, "crash.%d.rst" % s)) == size and
               os.path.exists(os.path.join(ctx.workdir, "crash.%d.rst.lbm.h5" % s)))
    print("killed while writing %s; continuing from crash.%d.rst" % (partial, last))
    end = last + 120
    a = Run(ctx, 2, new_script(2, "a", SPHERES, fix, "run %d\nwrite_restart end_a.rst" % end, box="6.4e-3"),
            name="in.a")
    a.expect_success()
    b = continued_run(ctx, 2, "b2", "crash.%d.rst" % last, fix, "run 120\nwrite_restart end_b.rst")
    b.expect_success()
    da, db = snapshots(a.read("dump.a")), snapshots(b.read("dump.b2"))
    diff = first_difference(da, db)
    check(diff is None, "the continued run differs from run A at %s" % diff)
    fa, _ = populations(os.path.join(ctx.workdir, "end_a.rst.lbm.h5"))
    fb, _ = populations(os.path.join(ctx.workdir, "end_b.rst.lbm.h5"))
    check(fa == fb, "the fluid of the continued run differs from run A's")


if __name__ == "__main__":
    sys.exit(run_cases(CASES, __doc__))
