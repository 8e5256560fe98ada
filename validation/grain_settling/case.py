"""Terminal velocity of single grains, spheres and irregular sand-like clumps (thesis 5.6, Fig 5-13), with the
coupled code: liggghts-lbm runs settling.in, one LIGGGHTS multisphere body settling in a column of liquid.

    |  periodic across, H apart  |   the grain starts at rest 4 VED below the lid and settles; the terminal
    |          <>  grain         |   velocity u_t is the mean grain velocity over the window where it has stopped
    |          |                 |   accelerating (the last 40 % of the run, still > 3 VED above the floor)
    |__________v_________________|

Grains: `sphere` (one free sphere, the control), and two sand-like grains of scripts/lbm-shapes (sphericity
targets 0.806 and 0.671, the thesis' two grains), committed here as voxel templates with their 10-sphere clumps:
    scripts/lbm-shapes make sand 0.01 --voxel-size 5e-4 --sphericity 0.806 --seed 1 --out sand0.81.vox
    scripts/lbm-shapes clump sand0.81.vox --spheres 10 --match-volume --out sand0.81_clump.in
(and 0.671 -> sand0.67). LIGGGHTS moves the clump (a multisphere body); the fluid sees either the clump (the union
of its spheres: `shape union`, runs without suffix) or the voxel template itself (`shape template`, runs
`_template`). The reference takes the VED and Wadell sphericity (lbm-shapes factors, smooth-surface estimate) of
the shape the fluid sees: the union voxelised at 40 voxels per VED, or the template.
Reference: the force balance (rho_p - rho_f) g V = c_D(Re) 1/2 rho_f u_t^2 pi VED^2 / 4 with
  sphere: Schiller & Naumann 1933 (a few % from the standard drag curve);
  grains: Haider & Levenspiel 1989, fitted to the measured drag of isometric non-spherical particles (their own
    scatter is ~10-20 % in c_D at psi ~ 0.7, i.e. ~5-10 % in u_t near Re 30); both in validation/drag_references.py.
The thesis' grains (VED 10-12 mm, rho 2500) settled in water at Re ~ 3000-5000; here the liquid is 100x more
viscous (nu 1e-4 m^2/s: a glycerol-water mix), Re ~ 20-30, which 8 cells per VED resolve (validation/sphere_drag).
Confinement: the periodic column raises the drag by the blockage ~(VED/H)^2; the sphere at H = 5 and 8 VED is
extrapolated linearly in (VED/H)^2, and each grain's u_t is also given normalised by the sphere of the same box
(derived runs: u_t x u_t,ref / u_t,sim of the sphere), which removes the box and the method's sphere error and
leaves the effect of the shape.
"""
import functools
import math
import os

from validation.blockage import slip_band, sphere_array, widened
from validation.case_helpers import pseudo_run, unbounded
from validation.drag_references import haider_levenspiel, mikhailov_freire, schiller_naumann, sphere_drag
from validation.drag_references import terminal_velocity as terminal_velocity_of
from validation.liggghts_log import thermo_rows

TITLE = "terminal velocity of a sphere and of sand-like clumps (coupled: liggghts-lbm, multisphere bodies, PSM and MEM)"
DESCRIPTION = ("One multisphere body (one sphere, or a 10-sphere clump of a sand-like grain) released at rest in a "
               "column periodic across (H apart), walls below and above; rho_p 2500, liquid rho 1000, nu 1e-4 "
               "m^2/s, buoyancy yes; TRT, PSM noble/B2 (runs _mem: method mem, interpolated walls), VED = d cells. u_t = mean vertical velocity of the grain over "
               "the last 40 % of the run (notes: drift between that window's halves, the grain's shape factors).")
REFERENCE = ("force balance with Schiller & Naumann 1933 (sphere) and Haider & Levenspiel 1989 (grains, at the "
             "clump's own VED and Wadell sphericity)")
THESIS = {"sphere": "—",
          "sand0.81": "psi 0.806, VED 12.41 mm in water: 11.3 % (Fig 5-13)",
          "sand0.67": "psi 0.671, VED 10.05 mm in water: 4.2 % (Fig 5-13)"}
DERIVED_TITLE = "Box size and the sphere-normalised grains"
ADVICE = ("A settling grain needs its fall, not just its resolution: u_t is reached after ~14 VED (a sphere still "
          "gains 0.5 % per VED at 12). At d = 8 (Re 24-30) the free sphere settles 6.7 / 4.5 % below Schiller-Naumann "
          "in columns H = 5 / 8 VED wide, 3.0 % extrapolated to H -> infinity. Normalised by the sphere of the same "
          "column (box and the method's sphere error taken out), the sand-like grains seen as their voxel templates "
          "(shape template; psi 0.801 and 0.678) settle within -1.5 and +1.1 % of Haider & Levenspiel, seen as their "
          "10-sphere clumps (psi of the union 0.847 and 0.705) within -4.9 and -5.1 %; for the same LIGGGHTS body the "
          "template settles 1.1 / 3.6 % faster than the clump. Box study of the templates (H = 5 and 8 VED, "
          "extrapolated linearly in (VED/H)^2): -3.8 and -0.5 % from Haider & Levenspiel with no box and no sphere "
          "normalisation (raw -8.1 / -5.5 % and -5.7 / -2.5 % at H = 5 / 8 VED). With subcells 0 (the closed-form "
          "fraction from the template's signed distance: 17x cheaper mapping for 1000 bodies, no gain for one) the "
          "grains settle 1.1 / 1.5 % slower than with 8^3 samples (-9.1 / -7.2 % raw at H = 5 VED). d = 8 -> 12 "
          "(sand0.81, H = 5 VED) moves u_t by -0.7 % (clump) and -1.4 % (template): the column, not the resolution, is what remains. "
          "method mem (interpolated walls; the cells whose centre is in a solid voxel, the wall on each link from the "
          "template's signed distance) at d = 8: the sphere -3.9 / -1.3 % at H = 5 / 8 VED, +0.3 % extrapolated (psm "
          "-3.0 %); the templates -2.2 and -0.8 % box-free (psm -3.8 / -0.5 %), -3.6 / -2.7 % per sphere at H = 5 VED, "
          "at the same cost. The thesis (water, Re ~ "
          "3000) was 11.3 and 4.2 % off. "
          "Choose d = 8, H >= 8 VED and shape template for irregular grains (mapping cost: ~13x a union's per body). "
          "In the thesis' water (Re 3000-6600, tau 0.5001-0.5004, Smagorinsky C_s 0.1) the runs are stable but not "
          "resolved: at H = 5 VED the sphere settles 27 % below Mikhailov & Freire at d = 8 and at d = 12 (the LES "
          "viscosity damps the resolved wake), the grains 15 % (psi 0.80) and 31 % (psi 0.68) above Haider & "
          "Levenspiel at d = 8 and 22 % (psi 0.80) at d = 12: no convergence up to d = 12; the thesis, at about 25 "
          "voxels per VED, was 11.3 / 4.2 % off. Such Reynolds numbers need d >= 24 (1.4e7 cells, 1e4 steps per run "
          "here) and a grid study that this 2-core machine cannot run (in --full: d = 8 ... 24).")

VED = 0.01           # m, volume-equivalent diameter of every grain
RHO_P, RHO_F, NU, G = 2500.0, 1000.0, 1e-4, 9.81
# The liquids: the glycerol-water mix of the main series, and the thesis' water (Re ~ 2000-4000: the grains' boundary
# layer, ~VED Re^-1/2 = 0.13 cells at d = 8, is far below the lattice, so the fluid runs with Smagorinsky LES and
# tau within 0.001 of 1/2: these runs show what the thesis' own case gives and costs, and that it stays stable).
# In water drag grows as u^2 and a grain is at u_t within ~3 VED, but it may settle 20-30 % faster than the reference
# that sets the run's length: it falls 20 VED of reference (u_t over the last 40 %) in the same 40-VED column.
LIQUIDS = {"glycerol": dict(nu=NU, les=None, fall=28), "water": dict(nu=1e-6, les=0.1, fall=20)}
U_LATTICE = 0.04     # target terminal velocity in lattice units (Mach 0.07)
GRAINS = {"sphere": None, "sand0.81": 0.806, "sand0.67": 0.671}
# Fall [VED] of a run: a grain's velocity peaks after ~5 VED, falls by ~5 % over the next 7 as it turns into its
# stable orientation and stays within 0.3 % from ~14 VED on; a sphere still gains 0.5 % per VED at 12 VED (the
# slow approach of the wake, measured), so every run in the glycerol mix falls 28 VED (water: LIQUIDS) and u_t
# is taken over the last 40 %; the column is FALL + 12 VED long either way.
FALL = 28

# The momentum exchange's runs (suffix _mem): interpolated walls, since halfway walls slow a moving particle at
# this tau (0.536 at d = 8; docs/validation_findings.md, the settling sphere of validation/dkt).
MEM = dict(method="mem", mem_walls="interpolated")
PLAN = {
    # The grain's own band is wide (Haider & Levenspiel's scatter, tolerance()): a grain whose c_D were 25 % off
    # would settle ~15-20 % off and could stay inside it. The sphere of the same column, against Schiller-Naumann
    # (3 %), is what catches a drag 25 % off (its band, +-8 % about the blockage, is narrower than the +14 / -20 %
    # that gives in u_t); the grain normalised by it (derived_runs) is judged without the box and the method's sphere
    # error, so a grain-only drag error of 25 % leaves its +-15 % too.
    "quick": [("sphere", 8, 5), ("sand0.81", 8, 5)],
    "medium": [("sphere", 8, 5), ("sphere", 8, 8), ("sand0.81", 8, 5), ("sand0.67", 8, 5),
               ("sand0.81", 8, 5, "template"), ("sand0.67", 8, 5, "template"),
               ("sand0.81", 8, 8, "template"), ("sand0.67", 8, 8, "template"),
               ("sand0.81", 12, 5), ("sand0.81", 12, 5, "template"),
               ("sphere", 8, 5, "union", "water"), ("sand0.81", 8, 5, "template", "water"),
               ("sand0.67", 8, 5, "template", "water"), ("sand0.81", 12, 5, "template", "water"),
               ("sphere", 12, 5, "union", "water"),
               ("sand0.81", 8, 5, "template", "glycerol", 0), ("sand0.67", 8, 5, "template", "glycerol", 0),
               ("sphere", 8, 5, "union", "glycerol", 8, "mem"), ("sand0.81", 8, 5, "template", "glycerol", 8, "mem"),
               ("sand0.67", 8, 5, "template", "glycerol", 8, "mem"), ("sphere", 8, 8, "union", "glycerol", 8, "mem"),
               ("sand0.81", 8, 8, "template", "glycerol", 8, "mem"), ("sand0.67", 8, 8, "template", "glycerol", 8, "mem")],
    "full": [(g, d, w) for g in GRAINS for d in (8, 12, 16) for w in (5, 8)] +
            [(g, d, 5, "template") for g in ("sand0.81", "sand0.67") for d in (8, 12, 16)] +
            [(g, d, 5, "template" if g != "sphere" else "union", "water") for g in GRAINS for d in (8, 12, 16, 24)],
}


def terminal_velocity(ved, psi=None, nu=NU):
    """u_t [m/s] from the force balance; psi None: a sphere (Schiller-Naumann within its range, Re < 800,
    else Mikhailov & Freire 2013)."""
    weight = (RHO_P - RHO_F) * G * math.pi / 6 * ved ** 3
    balance = lambda cd: terminal_velocity_of(weight, lambda u: sphere_drag(u, ved, nu, RHO_F, cd), 100.0)
    if psi is not None:
        return balance(lambda re: haider_levenspiel(re, psi))
    u = balance(schiller_naumann)
    return u if u * ved / nu < 800 else balance(mikhailov_freire)


HERE = os.path.dirname(os.path.abspath(__file__))


@functools.lru_cache(maxsize=None)
def grain(name, shape="union"):
    """(spheres [(x, y, z, r)] in m about the centre of mass, VED [m] and Wadell sphericity (None: a sphere) of the
    shape the fluid sees: the clump's union of spheres (voxelised at 40 voxels per VED for its factors), or with
    shape "template" the grain's voxel template itself (sand*.vox, 20 voxels per VED, with its clump sand*_clump.in
    written by lbm-shapes: see the module docstring)."""
    if GRAINS[name] is None:
        return ((0.0, 0.0, 0.0, VED / 2),), VED, None
    from scripts.shapes import factors, generators, liggghts, voxio
    _, _, spheres = liggghts.read_template(os.path.join(HERE, f"{name}_clump.in"))
    seen = voxio.read(os.path.join(HERE, f"{name}.vox")) if shape == "template" else \
        generators.union_of_spheres(spheres[:, :3], spheres[:, 3], VED / 40)
    f = factors.shape_factors(seen)
    return tuple(tuple(float(v) for v in sp) for sp in spheres), float(f["ved"]), float(f["sphericity"])


def _run(name, d, width, shape="union", liquid="glycerol", subcells=8, method="psm"):
    spheres, ved, psi = grain(name, shape)
    nu, les = LIQUIDS[liquid]["nu"], LIQUIDS[liquid]["les"]
    u_ref = terminal_velocity(ved, psi, nu)
    dx = VED / d
    dt = U_LATTICE * dx / u_ref
    nu_lb = nu * dt / dx ** 2
    tau = 0.5 + 3 * nu_lb
    h, lz = width * d, (FALL + 12) * d  # cells
    steps = int(LIQUIDS[liquid]["fall"] * d / U_LATTICE) // 10 * 10
    top = (lz - 4 * d) * dx
    centre = (h * dx / 2, h * dx / 2, top)
    if psi is None:  # a free sphere (fix particletemplate/multisphere needs 2 spheres or more)
        grain_lines = (f"create_atoms    1 single {centre[0]:.12g} {centre[1]:.12g} {centre[2]:.12g} units box\n"
                       f"set             atom 1 diameter {ved:.9g} density {RHO_P:g}")
        integrate = "fix             nve all nve/sphere"
    else:
        e = 1e-9
        start = " ".join(f"{c - e:.12g} {c + e:.12g}" for c in centre)
        grain_lines = (
            f"fix             grain all particletemplate/multisphere 15485863 atom_type 1 density constant {RHO_P:g} &\n"
            f"                nspheres {len(spheres)} ntry 1000000 spheres "
            + " ".join("%.9g %.9g %.9g %.9g" % s for s in spheres) + " type 1\n"
            "fix             dist all particledistribution/discrete 67867967 1 grain 1.0\n"
            f"region          start block {start} units box volume_limit 1e-40\n"
            "fix             ins all insert/pack seed 49979687 distributiontemplate dist insert_every once "
            "overlapcheck no &\n                all_in no orientation template vel constant 0 0 0 omega constant 0 0 0 "
            "region start &\n                particles_in_region 1")
        integrate = "fix             ms all multisphere"
    params = dict(dx=f"{dx:.9g}", dt=f"{dt:.9g}", nu=f"{nu:g}", les="" if les is None else f"les {les:g}",
                  subcells="" if subcells == 8 else f"subcells {subcells}", tau=f"{tau:.4f}", rho_p=f"{RHO_P:g}",
                  method="" if method == "psm" else " ".join(f"{k} {v}" for k, v in MEM.items()),
                  lx=f"{h * dx:.9g}", ly=f"{h * dx:.9g}", lz=f"{lz * dx:.9g}", skin=f"{0.2 * VED:.6g}",
                  width=h, width_d=width, nspheres=len(spheres), grain=grain_lines, integrate=integrate,
                  shape="" if shape == "union" else "shape template %s %s" % (
                      os.path.join(HERE, f"{name}.vox"), os.path.join(HERE, f"{name}_clump.in")),
                  u_max=f"{1.5 * U_LATTICE * dx / dt:.6g}", diag=steps // 10, every=max(10, steps // 100),
                  steps=steps, d=d, u_ref=u_ref, ved=ved, psi=psi)
    re = u_ref * ved / nu
    settings = dict(grain=name, d=d, H_over_d=width, Re=round(re, 2), psi=None if psi is None else round(psi, 3),
                    tau=f"{tau:.4f}", spheres=len(spheres), shape=shape)
    suffix = "" if shape == "union" else "_" + shape
    if liquid != "glycerol":
        settings.update(liquid=liquid, les=les)
        suffix += "_" + liquid
    if subcells != 8:  # the fix's default; 0: the closed form from the template's signed distance
        settings.update(subcells=subcells)
        suffix += f"_sc{subcells}"
    if method != "psm":
        settings.update(MEM)
        suffix += "_mem"
    return dict(name=f"{name}_d{d}_H{width}d{suffix}", series=name + suffix.replace("_", " "), program="liggghts-lbm",
                template="settling.in",
                params=params, size=(h, h, lz), ranks=2, settings=settings)


def runs(mode):
    return [_run(*p) for p in PLAN[mode]]


def tolerance(run, mode, quantity):
    st = run["settings"]
    d = st["d"]
    if st.get("liquid") == "water":
        return None, "not asserted: the boundary layer (~VED Re^-1/2) is not resolved (see LIQUIDS)"
    # Allowed on either side: the reference (Schiller-Naumann, a few %: 0.03; Haider & Levenspiel's own scatter
    # for a grain, 10 % in u_t) and the grain's radius, uncertain by 0.2 cells (the PSM sphere's calibration,
    # liggghts_coupling/README.md): at a fixed weight the drag F ~ (a u)^n holds a u fixed, u_t moves by 0.4/d.
    psi = st.get("psi")
    allowance = (0.10 if psi is not None else 0.03) + 0.4 / d
    if quantity == QUANTITY:
        if "normalised_by" in st:  # the sphere of the same column takes out the box and the method's sphere error
            return round(allowance, 4), "0.10 (H&L scatter) + 0.4/d (radius +-0.2 cells; the grain's and " \
                "the sphere's errors taken as unrelated)"
        # the blockage extrapolated away; the (d/H)^2 extrapolation leaves of the solid blockage (d/H)^3 < 0.2 %
        return round(allowance + 0.005, 4), "0.03 (sphere) / 0.10 (grain: H&L scatter) + 0.4/d (radius +-0.2 " \
            "cells) + 0.005 (the solid blockage's (d/H)^3 left by the extrapolation)"
    # The band is centred on the blockage of the periodic column (validation/blockage.py, the VED's frontal area):
    # the stream past the grain is faster by eps (solid + wake blockage), so it settles at u_t / (1 + eps)
    # (sphere at H = 5 VED, Re 29: -3.7 ... -2.3 %).
    c_d = schiller_naumann(st["Re"]) if psi is None else haider_levenspiel(st["Re"], psi)
    bias = slip_band(sphere_array(1 / st["H_over_d"], c_d))
    return widened(bias, allowance), "blockage 1 / (1 + eps) - 1 (eps: solid + wake, validation/blockage.py) " \
        "widened by 0.03 (sphere) / 0.10 (grain: H&L scatter) + 0.4/d (radius +-0.2 cells)"


def evaluate(run, work):
    p = run["params"]
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        rows = [r for r in thermo_rows(f.read(), 4) if r[1] > 0]  # step, atoms, z, vz; from the insertion on
    end = rows[-1][0]
    window = [r for r in rows if r[0] > 0.6 * end]
    half = len(window) // 2
    mean = lambda rs: sum(-r[3] for r in rs) / len(rs)
    u = mean(window)
    floor = min(r[2] for r in window) / p["ved"]
    if floor < 3:
        raise ValueError(f"the grain came within {floor:.1f} VED of the floor: lengthen the column")
    extra = {"drift": f"{100 * (mean(window[half:]) / mean(window[:half]) - 1):+.2f} %",
             "VED of the shape": f"{1e3 * p['ved']:.3f} mm",
             "psi of the shape": "1 (sphere)" if p["psi"] is None else f"{p['psi']:.3f}",
             "Re": f"{u * p['ved'] / float(p['nu']):.1f}"}
    return [dict(quantity="u_t", value=u, reference=p["u_ref"], error=u / p["u_ref"] - 1, extra=extra)]


QUANTITY = "u_t (derived)"  # of the derived runs


def derived_runs(records):
    """Each series' u_t extrapolated to H -> infinity where it ran in two or more columns at one d (linear in
    (d/H)^2, the two widest), and each grain's u_t normalised by the sphere of the same d and H
    (u_t,grain x u_t,ref / u_t,sphere)."""
    out = []
    liquid = lambda r: r["settings"].get("liquid", "glycerol")
    method = lambda r: r["settings"].get("method", "psm")
    spheres = {(r["settings"]["d"], r["settings"]["H_over_d"], liquid(r), method(r)): r for r in records
               if r["settings"]["grain"] == "sphere"}
    columns = {}
    for r in records:
        columns.setdefault((r["series"], r["settings"]["d"]), {})[r["settings"]["H_over_d"]] = r
    for (series, d), by_w in columns.items():
        if len(by_w) >= 2:
            (w1, r1), (w2, r2) = sorted(by_w.items())[-2:]
            v = unbounded(w1, r1["value"], w2, r2["value"])
            out.append(pseudo_run(r2, v, [r1, r2], r2["name"].replace(f"_H{w2}d", "_Hinf"), series, QUANTITY,
                                  {"H_over_d": "inf"}))
    for r in records:
        # In water the sphere's error (separation from a smooth surface, damped by the LES) says nothing about a
        # sharp-edged grain's: no normalisation there.
        s = spheres.get((r["settings"]["d"], r["settings"]["H_over_d"], liquid(r), method(r)))
        if r["settings"]["grain"] == "sphere" or s is None or liquid(r) == "water":
            continue
        v = r["value"] * s["reference"] / s["value"]
        out.append(pseudo_run(r, v, [r, s], r["name"] + "_per_sphere", r["series"] + " / sphere", QUANTITY,
                              {"normalised_by": s["name"]}))
    return out


def derived(records):
    return [f"{b['name']} ({', '.join(b['from_runs'])}): u_t {b['value']:.4g} m/s, {100 * b['error']:+.1f} % from "
            f"{b['reference']:.4g}" for b in derived_runs(records)]
