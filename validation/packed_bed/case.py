"""Permeability of a random bed of spheres vs Kozeny-Carman (thesis 4.2.2), the bed packed by LIGGGHTS itself.

bed.in pours spheres of d = 8 mm into a box periodic in x and y (4 d x 4 d) onto a floor, lets them settle under
gravity, then freezes them: the integration stops, the spheres with centres in a slab 4 d thick (from 1.5 d above
the floor: away from the floor's ordered layers) are kept, that slab becomes the fully periodic box, and fix
lbm_couple drives the fluid through it along z by a body force, the spheres fixed obstacles (mode one-way: u_s = 0).

    +---- periodic x, y, z: 4 d x 4 d x 4 d ----+
    |  o O o  frozen spheres   ^ body force f    |
    +--------------------------------------------+

Every resolution sees the same packing (same seeds and physical sizes; only dx = d / cells changes). Looser beds
are the same packing with a random fraction of the spheres deleted (LIGGGHTS delete_atoms porosity); the densest
is poured without friction.

Measured: superficial velocity U = total fluid momentum along z / (rho V_box) (thermo f_lb[12]); the mean
pressure gradient G is the body force f per unit volume of fluid: the fluid driven by f flows as one driven by a
mean gradient G = f (the pressure then periodic). Not drag / V_box: in the pressure-driven bed the drag is G V_box,
the gradient pushing on the spheres' volume too, here it is only what the fluid received, f V_fluid (recorded as a
check, "drag / (f V_box)" = the fluid's share). The first version of this case took G = drag / V_box and reported
k a factor 1/eps too large (MEM at d = 16: 2.3x KC instead of 1.04x). Permeability k = mu U / G (Darcy); porosity eps = 1 - mean solid fraction of the lattice (the fix's HDF5 output:
what the fluid sees, sub-cell sampled, the overlaps at the periodic seam counted once).
Reference: Kozeny-Carman, k = eps^3 d^2 / (180 (1 - eps)^2) (Carman 1937, Trans. Inst. Chem. Eng. 15, 150-166;
the constant 180 = 36 x 5, Kozeny's constant 5 fitted to random packings near eps 0.4; the thesis' eq. 4-1).
KC is an empirical fit for dense random beds: expected to hold near eps 0.35-0.5 and to lose its footing in loose
beds, where the spheres no longer form capillary channels (the thesis saw 17 % at eps 0.62). Asserted
(tolerance()): a MEM bed within KC's scatter and its staircase's second-order bias (the hydraulic radius is ~1
cell at d = 8), MEM extrapolated in 1/d^2 from two resolutions within KC's scatter, a PSM bed (the default
coupling) above MEM's bed and at least as permeable as the bed of spheres shrunk by a lone PSM sphere's leak
(one-sided: no upper bound is derived); against KC for the poured beds only (the thinned ones are recorded).
Periodic + body force rather than velocity inlet -> outflow: with an inlet the pressure over the bed builds up by
compressibility with a time constant 3 nu L L_up / k (~3000 steps here, independent of the resolution), the
periodic bed is steady within a few hundred steps. The body force acts on the fluid share (1 - B) of each cell
(collision_psm.h; before that was fixed a covered cell kept F/2 of it each step and PSM beds looked ~15 % more
permeable still). A pressure-driven check of the first coupling version (the eps0.40 bed at d = 8 between 2 d
buffers, velocity inlet -> outflow, PSM) gave 4.0x KC from the pressure slope of its middle half.
"""
import glob
import os
import re

import h5py
import numpy as np

from validation.case_helpers import parity_averaged_flow, parity_row_interval, pseudo_run, steady_mean
from validation.couplings import couplings
from validation.liggghts_log import thermo_rows
from validation.psm_radius import lone_sphere_deficit

TITLE = "packed bed of spheres, LIGGGHTS-poured, frozen; permeability vs Kozeny-Carman, eps ~ 0.36-0.64"
DESCRIPTION = ("Spheres d = 8 mm poured under gravity into a 4 d x 4 d periodic box, settled, a 4 d slab cut out "
               "and made periodic; fluid driven along z by a body force through the frozen spheres (mode one-way), "
               "TRT, PSM noble, tau 0.8 and B2 unless the settings say otherwise, Re = U d / nu ~ 0.1. Series: "
               "porosity, named nominally (frictionless pour; friction 0.5; then 15 / 30 / 40 % of the spheres "
               "deleted; measured lattice porosities 0.398 / 0.446 / 0.551 / 0.616 / 0.657). Notes: lattice porosity, "
               "Re (0.4-1.8: the body force was sized for KC's k), drift of U over the last fifth.")
REFERENCE = "Kozeny-Carman k = eps^3 d^2 / (180 (1 - eps)^2) (Carman 1937), eps the lattice porosity of the run"
THESIS = {"eps0.36": "—", "eps0.40": "close to KC (Fig 4-7, d = 64 cells)", "eps0.49": "close to KC (Fig 4-7)",
          "eps0.58": "17 % at eps 0.618 (Fig 4-7)", "eps0.64": "off KC at eps 0.643 (Fig 4-7)"}
ADVICE = ("For beds use method psm with solid_operator bounce_back weighting B3, or method mem. bounce_back/B3 "
          "(d = 8, tau 0.6 / 0.8 / 1.0, python3 -m validation.packed_bed.psm_variants --bed): +13.9 / +12.3 / +11.2 % "
          "and +22.5 / +21.3 / +20.3 % from Kozeny-Carman at lattice eps 0.398 / 0.446, -7.9 / +7.2 % at d = 12; mem "
          "-1.8 / +13.6 % at d = 8, +3.4 % at d = 16 (eps 0.446); mem with mem_walls central (the wall on the "
          "surface, independent of tau) -4.2 / +12.5 % at d = 8, +6.4 % at d = 16. The default noble/B2 leaks: +120 ... +224 % and "
          "+108 ... +184 % at d = 8, growing with tau; the medium PSM rows below: +91 ... +184 % over eps 0.36-0.64 "
          "and tau 0.6-1.0 at d = 8, +69 / +42 % at d = 12 / 16 (eps 0.40). Where KC stops holding (MEM, d = 8): -1.8 % at eps 0.398, +13.6 % "
          "at 0.447, then +67 % at 0.551, +52 % at 0.615 (+47 % at d = 16: not the resolution) and +48 % at 0.657: "
          "KC holds for the dense random beds it was fitted to (eps <~ 0.45) and underpredicts k by ~1.5x in looser "
          "ones (these are made by deleting spheres from a dense bed at random). Found here and fixed: (1) G is the "
          "body force per fluid volume, not drag / V_box (that reported k 1/eps too large); (2) the PSM sweep used "
          "the full Guo half-force shift in covered cells, so a covered cell kept F/2 of the body force each step; "
          "(3) the flux is averaged over two steps of opposite parity. The thesis (d = 64, its own method) was "
          "within 17 %.")

D = 0.008  # sphere diameter, m
NU = 1e-4  # m^2/s
RHO = 1000.0
RE_TARGET = 0.1
# series: (pour friction, fraction deleted after freezing); the nominal porosity names the series.
BEDS = {"eps0.36": (0.0, 0.0), "eps0.40": (0.5, 0.0), "eps0.49": (0.5, 0.15), "eps0.58": (0.5, 0.30),
        "eps0.64": (0.5, 0.40)}
# Single-setting variants: the couplings by their names in validation/couplings.py, and tau and the radius.
VARIANTS = {**couplings("noble_B1"), "tau0.6": {"tau": 0.6}, "tau1.0": {"tau": 1.0},
            "hr_auto": {"hydrodynamic_radius": "auto"}, **couplings("mem", "bounce_back_B3", "mem_central")}
# (bed, cells per d[, variant])
PLAN = {
    # MEM, asserted within KC's scatter and its staircase's second-order bias, and the default coupling (PSM),
    # whose leak is asserted from below against MEM's bed and the lone sphere's leak (tolerance()), and PSM's
    # bounce-back with B3, asserted as MEM; ~20 s
    "quick": [("eps0.40", 8, "mem"), ("eps0.40", 8), ("eps0.40", 8, "bounce_back_B3")],
    "medium": [(b, 8) for b in BEDS] + [("eps0.40", 8, v) for v in VARIANTS] + [("eps0.40", 12), ("eps0.40", 16),
                                                                            ("eps0.40", 16, "mem")] +
              [(b, 8, "mem") for b in BEDS if b != "eps0.40"] + [("eps0.58", 16, "mem")] +
              [("eps0.36", 8, "mem_central"), ("eps0.40", 16, "mem_central")],
    # (the MEM porosity series and d = 32 are in full)
    "full": [(b, n) for b in BEDS for n in (8, 16, 32)] + [(b, n, "mem") for b in BEDS for n in (8, 16)] +
            [(b, 16, v) for b in ("eps0.40", "eps0.58") for v in VARIANTS if v != "mem"],  # mem: above
}

FLOW = """timestep        {dt:.10g}
fix             lb all lbm_couple dx {dx:.10g} nu {nu} rho {rho} dt {dt:.10g} every 1 mode one-way &
                method {method} body_force 0 0 {f:.8g} weighting {weighting} subcells 8 diagnostics {diag} {extra}&
                output {steps} bed
thermo_style    custom step f_lb[1] f_lb[2] f_lb[6] f_lb[12]
thermo_modify   format float %.12g
thermo          {every}
run             {steps}"""


def kozeny_carman(eps, d):
    return eps ** 3 * d ** 2 / (180.0 * (1 - eps) ** 2)


def _run(bed, n, variant=None):
    friction, deleted = BEDS[bed]
    s = {"tau": 0.8, "weighting": "B2", "method": "psm", **(VARIANTS[variant] if variant else {})}
    dx = D / n
    dt = _flow_dt(s["tau"], n)
    steps = int(800 * (n / 8) ** 2) // 10 * 10  # 1.25 viscous times d^2/nu; U is steady after ~0.3 (drift: notes)
    eps_nominal = float(bed[3:])
    G = RHO * NU * RE_TARGET * NU / D / kozeny_carman(eps_nominal, D)  # gives Re ~ 0.1 if KC held
    f = G / eps_nominal  # the body force acts on the fluid's share of the volume
    extra = "".join(f"{k} {v} " for k, v in s.items() if k not in ("tau", "weighting", "method"))
    flow = FLOW.format(dt=dt, dx=dx, nu=NU, rho=RHO, f=f, method=s["method"], weighting=s["weighting"],
                       diag=parity_row_interval(steps), steps=steps, every=parity_row_interval(steps), extra=extra)
    params = dict(d_mm=D * 1e3, radius=D / 2, n_insert=200, friction=friction, delete_fraction=deleted,
                  z_lo=1.5 * D, z_hi=5.5 * D, dx=f"{dx:.10g}", cells_per_d=n, tau=s["tau"], lx=4 * D, lz_pour=0.15,
                  seed=32452867, pour_steps=12000,
                  delete_line=f"delete_atoms    porosity keep {deleted} 15485867" if deleted else "", flow=flow,
                  body_force=f,
                  steps=steps)
    return dict(name=f"{bed}_d{n}" + (f"_{variant}" if variant else ""),
                series=bed + (f" {variant}" if variant else ""), program="liggghts-lbm", template="bed.in",
                params=params, size=(4 * n, 4 * n, 4 * n), ranks=2,
                settings=dict(bed=bed, d=n, friction=friction, deleted=deleted, collision="trt", **s))


def runs(mode):
    return [_run(*p) for p in PLAN[mode]]


def _hydraulic_radius(eps, d):
    """The bed's hydraulic radius eps / (specific surface 6 (1 - eps) / d), in cells (0.89 at eps 0.40, d 8)."""
    return eps * d / (6 * (1 - eps))


def staircase_bias(eps, d):
    """The largest relative excess of a MEM bed's permeability over the smooth spheres' (derivation above)."""
    return 1.5 / (8 * _hydraulic_radius(eps, d) ** 2)


def _shrunk_bed(eps, d, shift):
    """k_KC of the bed whose spheres are shrunk by `shift` cells of radius about the same centres, over k_KC of the
    bed itself: d' = d - 2 shift, eps' = 1 - (1 - eps) (d'/d)^3."""
    shrink = 1 - 2 * shift / d
    return kozeny_carman(1 - (1 - eps) * shrink ** 3, d * shrink) / kozeny_carman(eps, d)


# Kozeny-Carman's own scatter for random dense beds (Kozeny's constant 4.5-5.5 in the literature, Carman's 180
# against Ergun's 150): 15 % in k either way.
# MEM's staircase (cell-centre test, halfway bounce-back): to first order it is the smooth bed. The cells whose
# centres lie inside a sphere enclose its volume on average over the sub-cell positions (the lattice porosity
# holds), and TRT's Lambda = 3/16 puts a straight bounce-back wall exactly halfway along its links (the mean wall
# position holds). What remains is the staircase's zero-mean sawtooth, each wall offset by up to +-1/2 cell
# (variance 1/12), at second order: a throat's conductance, ~ w^3 (slit) or r^4 (tube), is convex in its walls'
# offsets, <(w + x1 + x2)^3> / w^3 = 1 + 3 (2/12) / w^2 = 1 + 1/(8 R_h^2) with R_h = w/2 (the tube gives the
# same), R_h the hydraulic radius in cells: k is higher by 0 ... 1.5 / (8 R_h^2) (the factor 1.5 for pores
# between slits and tubes and offsets correlated along a wall): +24 % at eps 0.40, d = 8 (R_h 0.89 cells),
# +6 % at d = 16. The nominal porosity (the series name, 0.04-0.06 below the lattice's) gives the smaller R_h,
# the larger allowance. A permeability 2x too small or 1.67x too large leaves the band at d = 8.
KC_SCATTER = 0.15
EXTRAPOLATED = "permeability (d -> infinity)"  # the derived runs' quantities
PSM_OVER_MEM = "k_PSM / k_MEM"
THINNED = None, "not asserted: a bed thinned by deleting spheres at random (lattice eps 0.55-0.66) is not the " \
    "dense poured bed KC is fitted to (recorded to show where it stops holding)"


def tolerance(run, mode, quantity):
    st = run["settings"]
    eps, d = float(st["bed"][3:]), st["d"]
    if quantity == PSM_OVER_MEM:
        # PSM leaks: its surface cells follow the solid only with the weight B(eps_s, tau) < eps_s, its effective
        # surface lies inside the geometric one (a lone sphere's by 0.13-0.20 cells at d 8, MEM's 0.06 outside):
        # k_PSM > k_MEM at any porosity. No upper bound (see the PSM band below).
        return (0.0, None), "PSM leaks (B < eps_s): k_PSM > k_MEM (one-sided: how much more a bed leaks has no model)"
    if st["deleted"] > 0:
        return THINNED
    if quantity == EXTRAPOLATED:
        # MEM at d1 < d2 extrapolated in 1/d^2 (the staircase's leading error is second order, above): KC's
        # scatter and what the next order leaves, (1/12)^(3/2) / R_h^3 ~ 0.02 at d = 8
        return round(KC_SCATTER + 0.02, 4), "0.15 (KC's scatter) + 0.02 (third order left by the 1/d^2 " \
            "extrapolation)"
    if st.get("mem_walls") == "central":  # the wall on the surface: no staircase
        return (-KC_SCATTER, KC_SCATTER), "-0.15 ... 0.15 (KC's scatter)"
    if st["method"] == "mem" or st.get("solid_operator") == "bounce_back":
        # PSM's bounce-back with B3 puts the mean wall where the sphere is (simple cubic arrays within 4 % of Zick &
        # Homsy at d = 8 and 12, docs/validation_findings.md); its grey surface cells are held to the staircase's
        # allowance for the walls' scatter about that mean
        return (-KC_SCATTER, round(KC_SCATTER + staircase_bias(eps, d), 4)), "-0.15 ... 0.15 (KC's scatter) " \
            "+ 1.5 / (8 R_h^2) (the staircase's zero-mean wall offsets, second order, R_h in cells)"
    if st["weighting"] != "B2":
        return None, "recorded: weighting %s (the lone-sphere leak below is B2's calibration)" % st["weighting"]
    # PSM (noble, B2) leaks. In a partly covered cell the fluid follows the solid only with the weight
    # B(eps_s, tau) < eps_s, so each sphere's effective no-slip surface lies inside its geometric one: a lone
    # sphere's by lone_sphere_deficit(tau, d) cells (validation/psm_radius.py), none with hydrodynamic_radius auto
    # (the fix grows the spheres by it). A bed adds to that leak (its fully covered cells pass on the momentum of the fluid
    # streaming into them, docs/validation_findings.md) and takes none of it away, so it is at least as permeable as Kozeny-Carman's bed of the same centres with the spheres shrunk by
    # that much, less KC's scatter; the lattice porosity is at most 0.06 above the nominal (the larger porosity,
    # the smaller factor). eps0.40: +33 / +50 / +68 % at tau 0.6 / 0.8 / 1.0 and d 8, +12 % at d 12 (the measured
    # +108 / +147 / +184 % at d 8 inside, half of them outside).
    # No upper bound is derived: how much more than a lone sphere a bed leaks (~0.1 cell of radius more at d 8,
    # measured) has no model, and the only geometric limit, the spheres shrunk to their fully covered cells
    # (sqrt(3)/2 cells), lets k reach 12-19x KC at d 8. One-sided.
    shift = 0.0 if st.get("hydrodynamic_radius") == "auto" else lone_sphere_deficit(st["tau"], d)
    lo = (1 - KC_SCATTER) * _shrunk_bed(eps + 0.06, d, shift) - 1
    return (round(lo, 4), None), "PSM leaks: at least KC's bed of spheres shrunk by the lone sphere's leak " \
        "(psm_radius.h), less KC's scatter; no upper bound derived (the bed's extra leak has no model)"


def derived_runs(records):
    """Pseudo-runs: each bed's MEM permeability (its ratio to KC) extrapolated in 1/d^2 (its leading order,
    tolerance()) through its two finest resolutions, and each default PSM run (tau 0.8, B2) over the MEM run of the same bed and d. The cost
    is that of the runs used."""
    out = []
    by = {r["name"]: r for r in records}
    mem = {}
    for r in records:
        if r["settings"]["method"] == "mem" and "mem_walls" not in r["settings"]:  # halfway walls
            mem.setdefault(r["settings"]["bed"], {})[r["settings"]["d"]] = r
    for bed, by_d in mem.items():
        if len(by_d) < 2:
            continue
        (d1, r1), (d2, r2) = sorted(by_d.items())[-2:]
        ratio = (d2 ** 2 * r2["value"] / r2["reference"] - d1 ** 2 * r1["value"] / r1["reference"]) / \
            (d2 ** 2 - d1 ** 2)
        out.append(pseudo_run(r2, ratio * r2["reference"], [r1, r2], f"{bed}_dinf_mem", r2["series"],
                              EXTRAPOLATED, {"d": "inf"}))
    for bed, by_d in mem.items():
        for d, m in sorted(by_d.items()):
            p = by.get(f"{bed}_d{d}")
            if p:
                out.append(dict(pseudo_run(dict(p, reference=1.0), p["value"] / m["value"], [p, m],
                                           f"{bed}_d{d}_psm_over_mem", f"{bed} psm / mem", PSM_OVER_MEM, {}),
                                check=True))
    return out


def derived(records):
    return [f"{r['name']}: porosity {r['extra']['porosity']}, k / k_KC = {r['value'] / r['reference']:.3f} "
            f"(Kozeny's constant implied: {5 * r['reference'] / r['value']:.2f} instead of 5)" for r in records]


DERIVED_TITLE = "Porosity and Kozeny constant per run"


def _thermo(work):
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        return thermo_rows(f.read(), 5, marker="lb[6]")  # the flow run's block (its header names f_lb[6])


def _flow_dt(tau, n):
    dx = D / n
    return (tau - 0.5) * dx * dx / (3 * NU)


def evaluate(run, work):
    rows = _thermo(work)[1:]  # the first row is the set-up (no flow yet)
    V = (4 * D) ** 3
    U, drag = parity_averaged_flow(rows, parity_row_interval(run["params"]["steps"]), RHO * V)
    u_last, drift = steady_mean(U)
    f_body = run["params"]["body_force"]
    G = f_body  # see the module doc
    k = RHO * NU * u_last / G
    snaps = sorted(glob.glob(os.path.join(work, "bed_*.h5")))
    with h5py.File(snaps[-1], "r") as h5:
        eps = 1.0 - float(np.asarray(h5["solid_fraction"]).mean())
    natoms = None
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        for line in f:
            mm = re.search(r"new total = (\d+)", line)
            if mm:
                natoms = int(mm.group(1))
    extra = {"porosity": f"{eps:.4f}", "Re": f"{u_last * D / NU:.3f}", "drift": f"{100 * drift:+.3f} %",
             "spheres": natoms, "G": f"{G:.4g} Pa/m", "drag / (f V_box)": f"{drag / (f_body * V):.4f}"}
    if natoms:
        extra["porosity from sphere volumes"] = f"{1 - natoms * np.pi / 6 * D ** 3 / V:.4f}"
    if "hydrodynamic_radius" in run["settings"] and natoms:
        # the lattice sees the spheres grown by the radius calibration: KC at the bed's geometric porosity
        eps = 1 - natoms * np.pi / 6 * D ** 3 / V
        extra["porosity"] = f"{eps:.4f} (sphere volumes; lattice {extra['porosity']})"
    return [dict(quantity="permeability", value=float(k), reference=float(kozeny_carman(eps, D)),
                 error=float(k / kozeny_carman(eps, D) - 1), extra=extra)]
