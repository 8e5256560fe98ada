"""scripts/lbm-plan: for candidate resolutions of a scene, the lattice parameters, memory, expected error (from the
validation results) and predicted wall time (from measured throughput), with warnings outside the validated range.

Example (the settling demo inputs/settling/in.settling: 60 beads of 2 mm, density 2500, in a fluid of
nu 5e-5 m^2/s, box 1 x 1 x 3 cm, 1.25 s, DEM step at most 1.25e-5 s):
    scripts/lbm-plan --diameter 2e-3 --particle-density 2500 --nu 5e-5 --domain 0.01 0.01 0.03 --particles 60 \\
                     --time 1.25 --dem-dt 1.25e-5
"""
import argparse
import math
import os
import sys

from . import accuracy, cost, lattice, scene

MIN_CELLS_PER_D = 6     # the fix warns below this (liggghts_coupling/core/setup_summary.cpp)
MAX_CELL_REYNOLDS = 10  # u dx / nu: beyond it TRT near tau = 1/2 blew up in validation (validation/cylinder)
MIN_TAU = 0.51


def positive(text):
    v = float(text)
    if not v > 0:
        raise argparse.ArgumentTypeError("expected a positive number, got %s" % text)
    return v


def parse(argv):
    ap = argparse.ArgumentParser(prog="lbm-plan", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--diameter", type=positive, required=True, help="particle diameter [m]")
    ap.add_argument("--particle-density", type=positive, default=2500.0, help="[kg/m^3] (default 2500)")
    ap.add_argument("--fluid-density", type=positive, default=1000.0, help="[kg/m^3] (default 1000)")
    ap.add_argument("--nu", type=positive, default=1e-6, help="kinematic viscosity [m^2/s] (default 1e-6, water)")
    ap.add_argument("--velocity", type=positive, help="largest expected velocity [m/s] (default: the terminal "
                    "velocity of one particle, Schiller-Naumann)")
    ap.add_argument("--re", type=positive, help="particle Reynolds number, instead of --velocity")
    ap.add_argument("--domain", type=positive, nargs=3, required=True, metavar=("LX", "LY", "LZ"), help="[m]")
    ap.add_argument("--particles", type=int, default=1, help="number of particles (default 1)")
    ap.add_argument("--ranks", type=int, default=os.cpu_count() or 1, help="MPI ranks (default: the cores here)")
    ap.add_argument("--time", type=positive, help="physical time to simulate [s]")
    ap.add_argument("--dem-dt", type=positive, help="largest stable DEM time step [s]: gives every/substeps")
    ap.add_argument("--cells", type=positive, nargs="+", default=[6, 8, 10, 12, 16, 20, 24, 32],
                    help="candidate cells per diameter (default 6 8 10 12 16 20 24 32)")
    ap.add_argument("--kernel", default="trt", help="collision kernel of the throughput figures: bgk, trt, "
                    "mrt, trt+guo (body force), trt+les (default trt)")
    ap.add_argument("--precision", choices=("double", "float"), default="double", help="fix lbm_couple's storage "
                    "of the populations: float halves their memory and, for trt, doubles the sweep's speed (not with "
                    "method mem; default double)")
    ap.add_argument("--max-mach", type=positive, default=0.1, help="Mach number of --velocity (default 0.1)")
    ap.add_argument("--tau-max", type=positive, default=1.0, help="largest tau chosen (default 1)")
    ap.add_argument("--tau", type=positive, help="fix tau instead (then the Mach number follows)")
    ap.add_argument("--bed", action="store_true", help="the fluid carries the particles' buoyant weight (a packed "
                    "or fluidised bed, a closed column; gravity along z): tau is lowered until the bed's pressure "
                    "drop on the lattice is at most %g (fix lbm_couple's warning level)" % lattice.BED_LOAD_WARN)
    ap.add_argument("--method", choices=("psm", "mem"), help="fix lbm_couple method whose measured cost is used "
                    "(default psm; mem with --bed, the coupling for beds of free particles)")
    ap.add_argument("--target", type=positive, default=0.05, help="target error for the recommendation (0.05)")
    ap.add_argument("--case", help="validation case for the expected error (default: a sphere case)")
    ap.add_argument("--throughput", help="measured throughput JSON (default: scripts/plan/throughput.json, this "
                    "project's machine); the format is documented in scripts/plan/README.md")
    ap.add_argument("--results", default=accuracy.RESULTS, help="validation results directory")
    a = ap.parse_args(argv)
    if a.velocity is not None and a.re is not None:
        ap.error("give --velocity or --re, not both")
    if a.particles < 0 or a.ranks < 1:
        ap.error("--particles must be >= 0 and --ranks >= 1")
    if a.method is None:
        a.method = "mem" if a.bed else "psm"
    if a.precision == "float" and a.method == "mem":
        ap.error("--precision float needs --method psm (fix lbm_couple keeps method mem in double)")
    if a.tau is not None and a.tau <= 0.5:
        ap.error("--tau must be above 1/2 (the viscosity is c_s^2 (tau - 1/2))")
    return a


def human_bytes(b):
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if b < 1024 or unit == "TiB":
            return "%.0f %s" % (b, unit) if unit == "B" else "%.1f %s" % (b, unit)
        b /= 1024


def human_seconds(s):
    if s < 120:
        return "%.0f s" % s
    if s < 7200:
        return "%.0f min" % (s / 60)
    return "%.1f h" % (s / 3600) if s < 172800 else "%.1f d" % (s / 86400)


def bed_pressure(a):
    """(buoyant weight of the particles over the box cross-section normal to z [Pa], fluid density)."""
    volume = math.pi / 6 * a.diameter ** 3
    weight = a.particles * (a.particle_density - a.fluid_density) * volume * scene.G
    return weight / (a.domain[0] * a.domain[1]), a.fluid_density


def plan_row(a, d_cells, u, model, rates):
    lat = lattice.lattice_for(d_cells, a.diameter, a.nu, u, a.domain, a.max_mach, a.tau_max, a.tau,
                              bed_pressure(a) if a.bed else None)
    cells = math.prod(lat.shape)
    covered = a.particles * cost.covered_cells_per_sphere(d_cells, method=a.method)
    procs = cost.best_procs(lat.shape, a.ranks)
    row = dict(d=d_cells, lat=lat, cells=cells, procs=procs,
               memory=cost.memory_bytes(lat.shape, procs, covered, a.precision))
    row["cell_re"] = u * lat.dx / a.nu
    row["coupling"] = lattice.dem_ratio(lat.dt, a.dem_dt) if a.dem_dt else None
    row["steps"] = math.ceil(a.time / lat.dt) if a.time else None
    row["seconds"] = cost.wall_seconds(cells, covered, a.particles, row["steps"], *rates[:3]) if row["steps"] else None
    row["error"], inside = model.error(d_cells) if model else (None, False)
    warn = []
    if d_cells < MIN_CELLS_PER_D:
        warn.append("below %d cells per diameter" % MIN_CELLS_PER_D)
    if lat.tau < MIN_TAU:
        warn.append("tau %.4f near 1/2: refine (tau - 1/2 grows as 1/dx at fixed Mach) or add les" % lat.tau)
    elif model and model.tau_range and lat.tau < model.tau_range[0]:
        warn.append("tau below the validated %.3g" % model.tau_range[0])
    if lat.bed_load > lattice.BED_LOAD_REFUSE * (1 + 1e-9):
        warn.append("bed pressure drop %.3g on the lattice: fix lbm_couple refuses above %g; lower tau" %
                    (lat.bed_load, lattice.BED_LOAD_REFUSE))
    elif lat.bed_load > lattice.BED_LOAD_WARN * (1 + 1e-9):
        warn.append("bed pressure drop %.3g on the lattice: compressible column above %g; lower tau" %
                    (lat.bed_load, lattice.BED_LOAD_WARN))
    if lat.mach > 0.3:
        warn.append("Ma %.2f: compressibility errors; lower tau or refine" % lat.mach)
    elif lat.mach > a.max_mach * (1 + 1e-9):
        warn.append("Ma %.2f above %.2g" % (lat.mach, a.max_mach))
    if row["cell_re"] > MAX_CELL_REYNOLDS:
        warn.append("cell Reynolds %.1f > %d: unstable near tau 1/2, refine" % (row["cell_re"], MAX_CELL_REYNOLDS))
    if model and not inside:
        warn.append("d outside the validated %g-%g cells" % model.d_range)
    row["warnings"] = warn
    return row


def main(argv=None):
    a = parse(sys.argv[1:] if argv is None else argv)
    try:
        u, re, source = scene.expected_velocity(a)
        cases = accuracy.load_cases(a.results)
        model = None
        try:
            name = accuracy.pick_case(cases, a.case)
            model = accuracy.ErrorModel(cases[name], re)
        except ValueError as e:
            if a.case:
                raise
            print("lbm-plan: no expected error: %s" % e)
        throughput = cost.load_throughput(a.throughput)
        a.kernel = cost.kernel_name(a.kernel, a.precision, throughput)
        rates = cost.rates(throughput, a.ranks, a.kernel, a.method)
    except (OSError, ValueError, KeyError) as e:
        print("lbm-plan: error: %s" % e, file=sys.stderr)
        return 2

    print("scene: d %.4g m, velocity %.4g m/s (%s), Re_p %.3g, %d particle(s), %d rank(s)" %
          (a.diameter, u, source, re, a.particles, a.ranks))
    if model:
        print("expected error: |error| of validation case '%s', quantity '%s', series at Re %g (measured at d = %s)"
              % (name, model.quantity, model.re, ", ".join("%g" % p[0] for p in model.points)))
    if a.bed:
        print("bed: the particles' buoyant weight over the box cross-section normal to z needs %.4g Pa; tau is "
              "chosen so that it is at most %g on the lattice" % (bed_pressure(a)[0], lattice.BED_LOAD_WARN))
        print("bed coupling: 'method mem' for free particles (-2 ... +14 % from Kozeny-Carman at d = 8; the "
              "wall time below is mem's), or 'solid_operator bounce_back weighting B3' for held ones (PSM: +12 ... "
              "+21 % at d = 8, -8 ... +7 % at d = 12, within 3 % over tau 0.6-1.0; unstable with free particles "
              "whose cells it covers mostly, at any density ratio); the default noble/B2 makes a bed 2-3x too "
              "permeable (random arrays at phi 0.4-0.6: drag 36-66 % low). For held or slow particles 'mem_walls "
              "central' puts mem's wall on the surface independently of tau (random arrays at phi 0.1-0.6, d = 8: "
              "within 10 % of Beetstra et al.); 'mem_walls interpolated' moves with tau in a dense bed (-18 % at "
              "phi 0.5, tau 0.8). With mem below tau 0.6 give 'mem_walls interpolated' where particles move fast "
              "(halfway and central walls slowed a settling sphere by 5-46 % at tau 0.57-0.51; the slow liquid bed "
              "at tau 0.55 did not care)")
        if a.ranks > 1:
            print("bed ranks: cut the column along z ('processors 1 1 %d') and give fix lbm_couple 'balance z auto', "
                  "which moves the cuts to where the bed's covered cells and the fluid above cost the same; the wall "
                  "time below assumes an even load" % a.ranks)
    per_particle = ", particles at %.3g k/s" % (rates[2] / 1e3) if math.isfinite(rates[2]) else ""
    print("wall time: %s kernel at %.1f M cell updates/s, method %s: covered cells at %.1f M/s%s%s" %
          (a.kernel, rates[0] / 1e6, a.method, rates[1] / 1e6, per_particle, " (%s)" % rates[3] if rates[3] else ""))
    head = ["d/dx", "dx [m]", "tau", "dt_LB [s]", "Ma", "DEM coupling", "lattice", "memory", "error", "LBM steps",
            "wall time"]
    rows = [plan_row(a, d, u, model, rates) for d in a.cells]
    table = []
    for r in rows:
        lat, cpl = r["lat"], r["coupling"]
        table.append(["%g" % r["d"], "%.3g" % lat.dx, "%.4f" % lat.tau, "%.4g" % lat.dt, "%.3f" % lat.mach,
                      ("%s %d (dt_DEM %.4g)" % (cpl[0], cpl[1], cpl[2])) if cpl else "-",
                      "x".join(str(n) for n in lat.shape), human_bytes(r["memory"]),
                      ("%.1f %%" % (100 * r["error"])) if r["error"] is not None else "-",
                      str(r["steps"]) if r["steps"] else "-",
                      human_seconds(r["seconds"]) if r["seconds"] is not None else "-"])
    widths = [max(len(h), *(len(t[i]) for t in table)) for i, h in enumerate(head)]
    print("  ".join(h.rjust(w) for h, w in zip(head, widths)))
    for t, r in zip(table, rows):
        print("  ".join(c.rjust(w) for c, w in zip(t, widths)))
        for w in r["warnings"]:
            print("      ! %s" % w)
    ok = [r for r in rows if r["error"] is not None and r["error"] <= a.target and not r["warnings"]]
    if ok:
        best = min(ok, key=lambda r: (r["seconds"] or 0, r["cells"]))
        lat = best["lat"]
        cpl = best["coupling"]
        print("\nrecommended (cheapest within %.3g %% and inside the validated range): %g cells per diameter" %
              (100 * a.target, best["d"]))
        line = "fix ID group lbm_couple dx %.6g nu %.6g rho %.6g tau %.6g" % (lat.dx, a.nu, a.fluid_density, lat.tau)
        if cpl:
            line += " %s %d" % cpl[:2]
            print("timestep %.6g" % cpl[2])
        print(line)
    else:
        print("\nno candidate reaches %.3g %% inside the validated range without warnings" % (100 * a.target))
    return 0
