"""Hindered settling of a random suspension of equal spheres in a triply periodic box (thesis 6, sedimentation
of 45 spheres against Richardson & Zaki): the mean settling velocity against Yin & Koch's lattice-Boltzmann fit,
phi = 0.1 ... 0.3 at Re_t = 10. liggghts-lbm runs suspension.in: N LIGGGHTS spheres (rho_p = 2 rho_f), placed by
random sequential addition (placement.py, seeded, no overlaps), free under gravity, coupled by fix lbm_couple.

    +-----------------------+   periodic x, y, z; cube of L cells, N spheres of d cells, phi = N pi d^3 / (6 L^3)
    |  o    o  ^ f_b   o    |   particles: gravity with the fix's buoyancy, (rho_p - rho_f) V g down, and the
    |    o   o   |  o     o |   push phi (rho_p - rho_f) V g up; fluid: the body force f_b ~ phi (rho_p - rho_f) g
    |  o   v  o     o   o   |   up (on its fluid part)
    +-----------------------+

Forcing. In a real suspension settling above a floor, a mean pressure gradient carries the whole weight,
-dp/dz = (rho_f + phi (rho_p - rho_f)) g. It pushes a sphere up by V (-dp/dz): its buoyancy rho_f V g plus
phi (rho_p - rho_f) V g, so the drag of the disturbance flow balances (1 - phi) (rho_p - rho_f) V g (the mixture's
buoyancy), and it drives the fluid with phi (rho_p - rho_f) g per unit volume beyond its own weight. The periodic
lattice has no mean gradient and the fluid no gravity: the fix gives each sphere its buoyancy (rho_f V g, keyword
buoyancy), a fix addforce gives it the rest of the gradient's push, phi (rho_p - rho_f) V g, and the fluid gets the
body force f_b that puts N (1 - phi) (rho_p - rho_f) V g on the fluid the lattice forces: the coupling applies it
to the fluid part of each cell only, so f_b = that weight over V_box - N V_w, V_w the volume a sphere withholds
(withheld_volume.py; psm at tau 0.64: V_w = 0.83 V, f_b = 0.96 phi (rho_p - rho_f) g; mem: the staircase volume).
The box's momentum then stays constant (the notes give it against the weight's impulse: ~1e-4); with
f_b = phi (rho_p - rho_f) g on the geometric fluid volume it grew by 4 % of that impulse. Without the push (the
spheres' weight balanced by a fluid force phi/(1 - phi) (rho_p - rho_f) g, as often done) the drag would balance
(rho_p - rho_f) V g, 1/(1 - phi) too much.

Measurement. The fix's fluid momentum P_f (psm: the fluid inside the spheres included, which moves with them;
mem: fluid cells only) gives the fluid's phase average u_f = (P_f - rho_f N V u_p) / (rho_f (V_box - N V)); u_p is
the spheres' mean velocity (block averages over every DEM step). The settling velocity in the zero-volume-flux
frame is V_c = (1 - phi) (u_p - u_f) (independent of the frame the lattice holds: its total momentum, not its
volume flux, is what stays 0); quantity V_c/u_t = -V_c / u_t averaged over time after TRANSIENT convective times
d/u_t. u_t is the UNBOUNDED single sphere's terminal velocity from Schiller & Naumann at the same Galileo number
(g is set from it: Re_t = 10, Ga = 17.6, below Ga ~ 120 where Uhlmann & Doychev 2014 find clustering), not that
of one sphere in the same box (at L = 6 d ~24 % slower in Stokes flow, Hasimoto 1959). The notes give the standard error
from 8 block means, the drift (the second half of the window against the first), the volume flux
(1 - phi) u_f + phi u_p and the box's momentum against the impulse of the spheres' weight, Richardson & Zaki, the
mean lateral velocity and Re of the suspension.
Checks: the spheres' mean hydrodynamic force over their net weight, F/W = 1 at a steady settling velocity.

Finite size: a periodic box of N spheres settles slower than an unbounded suspension (the images' backflow); the
velocity is expected to converge as N^-1/3, so derived_runs() extrapolates two boxes at the same phi linearly in
N^-1/3 (recorded: that law is not established at Re_t 10). Method: psm (hydrodynamic_radius auto) is the main
series; one mem run at phi 0.2 in the same box and seed (derived()).
"""
import functools
import math
import os
import re
import statistics

from validation.case_helpers import pseudo_run
from validation.drag_references import schiller_naumann, sphere_drag
from validation.liggghts_log import thermo_rows
from validation.psm_radius import auto_radius_shift

from validation.hindered_settling.hindrance import richardson_zaki, richardson_zaki_n, yin_koch, yin_koch_fit
from validation.hindered_settling.withheld_volume import withheld_volume
from validation.hindered_settling.placement import random_sequential_addition, solid_fraction, sphere_count

TITLE = "hindered settling of a random suspension of spheres, periodic box, phi 0.1-0.3, Re_t 10 (liggghts-lbm)"
DESCRIPTION = ("N LIGGGHTS spheres of d cells (rho_p = 2 rho_f) placed by random sequential addition (seeded, gap "
               "0.25 cells) in a triply periodic cube of L cells, free under gravity with the fix's buoyancy plus "
               "the mean pressure gradient's push phi (rho_p - rho_f) V g (fix addforce), the fluid driven up by "
               "the body force phi (rho_p - rho_f) g; TRT, PSM noble/B2 with hydrodynamic_radius auto (one mem "
               "run), lubrication yes, Hertz contacts (10 DEM steps per LBM step). V_c = (1 - phi)(u_p - u_f), "
               "u_f the fluid's phase average, averaged after the transient; normalised by the unbounded "
               "single-sphere u_t (Schiller-Naumann, Re_t 10, Ga 17.6).")
REFERENCE = ("Yin & Koch 2007 (Phys. Fluids 19, 093302), V_c/u_t = k (1 - phi)^n fitted to their lattice-Boltzmann "
             "suspensions, k and n interpolated in log Re_t between their Re_t = 5 and 9.98 values; Richardson & "
             "Zaki 1954 (n = 4.45 Re_t^-0.1) in the notes; u_t from Schiller & Naumann 1933")
THESIS = {f"phi{p:g}": "qualitative: a regular array of 45 spheres in a walled box, Re ~ 0.5: its two lowest "
          "concentrations on Richardson & Zaki's (1 - C)^4.65, the two higher ones slower (Fig 6-4, no numbers)"
          for p in (0.1, 0.2, 0.3)}
DERIVED_TITLE = "Box size, seeds, psm against mem"
ADVICE = ("At Re_t 10 (Ga 17.6, d = 8, L = 6 d, 41-124 spheres) the PSM suspension (hydrodynamic_radius auto, "
          "lubrication yes) settles within Yin & Koch's fit: V_c/u_t = 0.579 / 0.398 and 0.366 (two seeds) / "
          "0.215 at phi 0.1 / 0.2 / 0.3, i.e. +0.2 / +8.6 and -0.2 / -2.6 %; L = 8 d (196 spheres) at phi 0.2: "
          "+2.7 %. Richardson & Zaki's n(Re_t) lies 12-24 % above (their k = 1). The seed-to-seed spread (8 % at "
          "phi 0.2, 82 spheres, 30 d/u_t averaged) is larger than the block-mean standard error (1-2 %) and than "
          "the box effect between L = 6 d and 8 d, so the N^-1/3 extrapolation (-14 %) is noise: more seeds or "
          "longer windows before reading a finite-size trend. Use psm: the box keeps its momentum to < 2e-3 of "
          "the weight's impulse and shows no leak growing with phi; mem (same box, seed 1) settles 20 % slower "
          "than psm (staircase sphere ~0.1 cell larger, lubrication cut-offs calibrated for psm); with the covered "
          "and fresh cells' momentum exchanged (mem_cells, the default) it keeps the box's momentum to 1.7e-4 of "
          "the impulse (without: 1.6 % lost, the sphere 13 % slower than psm). Balance the body force on "
          "the fluid the lattice forces (withheld_volume.py: psm's B2 withholds only 0.83 V per sphere at tau "
          "0.64) and give the spheres the mean gradient's push (fix addforce), or the drag balances 1/(1 - phi) "
          "too much. Cost: ~200 s per 48^3 run of 5320 steps on 2 quiet cores (2-3 MLUPS; the 2556 s of the "
          "whole medium set ran at load 6-12).")

RHO_F, RHO_P = 1000.0, 2000.0
DX = 1e-3  # m; dt_LB = 1 ms: a lattice velocity is 1 m/s, a lattice viscosity 1e-3 m^2/s
U_T = 0.06  # lattice terminal velocity of the single sphere (Mach 0.10)
RE_T = 10.0
EVERY = 10  # DEM steps per LBM step: a Hertz contact (E 5e6 Pa) of these spheres lasts ~2 LBM steps
SAMPLE = 20  # LBM steps between outputs
GAP = 0.25  # cells: the smallest gap of the placement (no two spheres start in contact)
# Convective times d/u_t discarded, then averaged. Measured at phi 0.2, L = 4 d: V_c reaches its level after ~3
# d/u_t, then wanders by +-5 % over ~15 d/u_t (the suspension's microstructure), which the 8 block means resolve.
TRANSIENT, AVERAGE = 10, 30

# (phi, d, L/d, seed[, method]); the cube's side is L = (L/d) d cells
PLAN = {
    "quick": [(0.2, 8, 4, 1)],
    "medium": [(0.1, 8, 6, 1), (0.2, 8, 6, 1), (0.3, 8, 6, 1), (0.2, 8, 6, 2), (0.2, 8, 6, 1, "mem"),
               (0.2, 8, 8, 1)],
    "full": [(p, 8, w, s) for p in (0.1, 0.2, 0.3) for w in (6, 8) for s in (1, 2, 3)] +
            [(p, 10, 8, 1) for p in (0.1, 0.2, 0.3)] + [(p, 8, 6, 1, "mem") for p in (0.1, 0.2, 0.3)],
}


@functools.lru_cache(maxsize=None)
def _placement(count, d, box, seed):
    return random_sequential_addition(count, d, box, seed, gap=GAP)


def _atoms(centres):
    return "\n".join(f"create_atoms    1 single {x * DX:.9g} {y * DX:.9g} {z * DX:.9g} units box"
                     for x, y, z in centres)


def _run(phi_target, d, width, seed, method="psm"):
    box = width * d
    count = sphere_count(phi_target, d, box)
    phi = solid_fraction(count, d, box)
    centres = _placement(count, d, box, seed)
    nu = U_T * d / RE_T  # lattice
    d_m, nu_si = d * DX, nu * 1e-3
    vol = math.pi / 6 * d_m ** 3
    weight = sphere_drag(U_T, d_m, nu_si, RHO_F, schiller_naumann)  # (rho_p - rho_f) V g = the drag at u_t
    g = weight / ((RHO_P - RHO_F) * vol)
    steps = int((TRANSIENT + AVERAGE) * d / U_T) // SAMPLE * SAMPLE
    tau = 0.5 + 3 * nu
    shift = auto_radius_shift(tau) if method == "psm" else 0.0  # what hydrodynamic_radius auto adds
    coupling = "hydrodynamic_radius auto lubrication yes" if method == "psm" else "lubrication yes"
    # the body force that balances the spheres' net weight on the fluid the lattice forces (withheld_volume.py)
    fluid = box ** 3 - count * withheld_volume(d / 2, tau, method, shift)
    f_b = count * (1 - phi) * weight / (fluid * DX ** 3)
    params = dict(count=count, d=d, box=box, length=f"{box * DX:.9g}", phi=f"{phi:.4f}", rho_p=RHO_P,
                  re_t=RE_T, method=method, coupling=coupling, tau=f"{tau:.6f}", nu=f"{nu_si:.9g}",
                  every=EVERY, dt_dem=f"{1e-3 / EVERY:.9g}", atoms=_atoms(centres), diameter=f"{d_m:.9g}",
                  g=f"{g:.12g}", push=f"{phi * weight:.12g}", f_b=f"{f_b:.12g}",
                  u_max=f"{1.6 * U_T:.6g}", sample=SAMPLE, every_out=SAMPLE * EVERY, steps=steps,
                  dem_steps=steps * EVERY)
    # Numbers the evaluation needs, at full precision
    params.update(phi_exact=phi, weight_exact=weight, nu_exact=nu, volume_exact=vol, shift=shift,
                  f_b_over_mixture=f_b / (phi * (RHO_P - RHO_F) * g))
    name = f"phi{phi_target:g}_d{d}_L{width}d_s{seed}" + ("_mem" if method == "mem" else "")
    settings = dict(phi_target=phi_target, phi=round(phi, 4), d=d, L_over_d=width, N=count, seed=seed, method=method, Re=RE_T,
                    tau=params["tau"])
    return dict(name=name, series=f"phi{phi_target:g}" + (" mem" if method == "mem" else ""),
                program="liggghts-lbm", template="suspension.in", params=params, size=(box, box, box), ranks=2,
                settings=settings)


def runs(mode):
    return [_run(*p) for p in PLAN[mode]]


VC = "V_c/u_t"
VC_INF = "V_c/u_t (N -> infinity)"
FLUX = "volume flux/u_t"


def tolerance(run, mode, quantity):
    st = run["settings"]
    if quantity == "F/W":
        # At a steady settling velocity the spheres' mean hydrodynamic force balances their net weight
        # N (1 - phi)(rho_p - rho_f) V g; the spheres' momentum changes over the window by N m_p delta u_p, at
        # delta u_p = 0.05 u_t 0.1-0.3 % of the weight's impulse over AVERAGE convective times: 0.02 leaves room for
        # the fluctuations of the hydrodynamic force (block means) and fails a suspension still accelerating.
        return 0.02, "0.02: force balance at a steady settling velocity"
    if quantity in (FLUX, VC_INF):
        return None, ("recorded: the lattice keeps its momentum, not its volume flux, at 0" if quantity == FLUX else
                      "not asserted: the N^-1/3 convergence of a periodic suspension is not established at Re_t 10")
    if st["method"] == "mem":
        return None, "not asserted: the comparison run of method mem (derived notes)"
    # Yin & Koch's own uncertainty in k (0.04-0.06, i.e. 5-7 %) and in n (0.2-0.3: 2-3 % at phi 0.1, 7-10 % at 0.3)
    # about their fit; the sphere's radius, uncertain by 0.2 cells after the PSM calibration: at a fixed weight the
    # drag F ~ (a u)^n with n ~ 1.3 at Re 10 holds a u fixed, the velocity moves by 0.4/d (5 % at d = 8). Together
    # ~10 %; the band is not centred on a finite-size bias (the box effect at Re_t 10 is measured, derived_runs()).
    if st["L_over_d"] >= 6:
        return 0.10, "0.10: Yin & Koch's scatter in k and n (5-10 %) + 0.4/d (radius +-0.2 cells)"
    # The quick box (L = 4 d, 24 spheres): the periodic images slow the suspension, by up to 1.76 (phi/N)^1/3
    # (the Stokes estimate, 0.36 at phi 0.2, N 24; inertia at Re_t 10 screens part of it), never speed it up; the
    # band fails no settling (0), the wrong sign (< 0), single spheres unhindered (~1) and a drag balance without
    # the mean gradient's push (the spheres' drag 1/(1 - phi) = 1.25 too large: ~+18 %).
    return (-0.45, 0.10), "-0.45 ... +0.10: the small box's images (0 ... -0.36, Stokes bound) widened by 0.10 " \
        "(Yin & Koch scatter, radius)"


def evaluate(run, work):
    p, st = run["params"], run["settings"]
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        rows = thermo_rows(f.read(), 9)
    # columns: step, lbm steps, Mach, <vx>, <vy>, <vz>, <F_z>, vz (now), P_z (fluid momentum, now)
    phi, vol, weight, count = p["phi_exact"], p["volume_exact"], p["weight_exact"], p["count"]
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        seen = re.search(r"fluid sees geometric ([-+0-9.e]+) cells", f.read())
    if st["method"] == "psm" and (seen is None or abs(float(seen.group(1)) - p["shift"]) > 1e-4):
        raise ValueError(f"the fix's hydrodynamic radius shift ({seen and seen.group(1)}) is not auto_radius_shift "
                         f"{p['shift']:.5f}: the body force no longer balances the weight")
    d = st["d"]
    vbox = (p["box"] * DX) ** 3
    inside = RHO_F * count * vol if st["method"] == "psm" else 0.0  # fluid inside the spheres, moving with them
    start = TRANSIENT * d / U_T
    win = [r for r in rows if r[1] > start]
    if len(win) < 16:
        raise ValueError(f"only {len(win)} outputs after the transient")

    def u_fluid(r):
        return (r[8] - inside * r[7]) / (RHO_F * (vbox - count * vol))
    vc = [-(1 - phi) * (r[5] - u_fluid(r)) / U_T for r in win]  # block-mean u_p against the fluid now
    value = statistics.fmean(vc)
    blocks = [statistics.fmean(vc[i * len(vc) // 8:(i + 1) * len(vc) // 8]) for i in range(8)]
    sem = statistics.stdev(blocks) / math.sqrt(8)
    half = len(vc) // 2
    drift = statistics.fmean(vc[half:]) - statistics.fmean(vc[:half])
    flux = statistics.fmean((1 - phi) * u_fluid(r) + phi * r[7] for r in win) / U_T
    net = count * (1 - phi) * weight
    f_over_w = statistics.fmean(r[6] for r in win) / net
    end = rows[-1]
    momentum = end[8] + RHO_P * vol * count * end[7]
    impulse = net * end[1] * 1e-3
    lateral = max(abs(statistics.fmean(r[3] for r in win)), abs(statistics.fmean(r[4] for r in win))) / U_T
    k, n = yin_koch_fit(RE_T)
    ref = yin_koch(phi, RE_T)
    rz = richardson_zaki(phi, RE_T)
    extra = {"sem": f"{sem:.4f} (8 block means)", "drift": f"{drift:+.4f} (second half against the first)",
             "Yin & Koch": f"k {k:.3f}, n {n:.3f}: {ref:.4f}",
             "Richardson & Zaki": f"n {richardson_zaki_n(RE_T):.3f}: {rz:.4f} (ours {100 * (value / rz - 1):+.1f} %)",
             "box momentum": f"{momentum / impulse:+.2e} of the weight's impulse",
             "lateral": f"{lateral:.4f} u_t (largest mean)", "Re": f"{value * U_T * d / p['nu_exact']:.3g}",
             "max Mach": f"{max(r[2] for r in rows):.3f}", "N": str(count),
             "f_b": f"{p['f_b_over_mixture']:.4f} phi (rho_p - rho_f) g (balances the weight on the forced fluid)"}
    return [dict(quantity=VC, value=value, reference=ref, error=value / ref - 1, extra=extra),
            dict(quantity=FLUX, value=flux, reference=None, error=None, extra=extra),
            dict(quantity="F/W", value=f_over_w, reference=1.0, error=f_over_w - 1, extra=extra, check=True)]


def _by_setting(records):
    return {(r["settings"]["phi_target"], r["settings"]["L_over_d"], r["settings"]["seed"], r["settings"]["method"]): r
            for r in records if r["quantity"] == VC}


def derived_runs(records):
    """V_c/u_t extrapolated to N -> infinity, linearly in N^-1/3, from the two boxes at the same phi, seed and
    method (recorded, not asserted). The cost is that of the runs used."""
    out = []
    vc = _by_setting(records)
    for (phi, width, seed, method), r2 in vc.items():
        smaller = [r for (p, w, s, m), r in vc.items() if (p, s, m) == (phi, seed, method) and w < width]
        if not smaller:
            continue
        r1 = max(smaller, key=lambda r: r["settings"]["L_over_d"])
        x1, x2 = r1["settings"]["N"] ** (-1 / 3), r2["settings"]["N"] ** (-1 / 3)
        v_inf = (r2["value"] * x1 - r1["value"] * x2) / (x1 - x2)
        out.append(pseudo_run(r2, v_inf, [r1, r2], r2["name"].replace(f"_L{width}d", "_Linf"), r2["series"],
                              VC_INF, {"L_over_d": "inf"}))
    return out


def derived(records):
    out = []
    vc = _by_setting(records)
    for (phi, width, seed, method), r in sorted(vc.items()):
        if method == "mem":
            psm = vc.get((phi, width, seed, "psm"))
            if psm:
                out.append(f"phi {phi}, L = {width} d, seed {seed}: mem V_c/u_t {r['value']:.4f} "
                           f"({100 * r['error']:+.1f} % from Yin & Koch), psm {psm['value']:.4f} "
                           f"({100 * psm['error']:+.1f} %); mem/psm {r['value'] / psm['value']:.3f}; box momentum "
                           f"{r['extra']['box momentum']} (psm {psm['extra']['box momentum']})")
    seeds = {}
    for (phi, width, seed, method), r in vc.items():
        if method == "psm":
            seeds.setdefault((phi, width), []).append(r["value"])
    for (phi, width), values in sorted(seeds.items()):
        if len(values) > 1:
            out.append(f"phi {phi}, L = {width} d: {len(values)} seeds, V_c/u_t " +
                       ", ".join(f"{v:.4f}" for v in values) + f", mean {statistics.fmean(values):.4f}, spread "
                       f"{max(values) - min(values):.4f}")
    for r in derived_runs(records):
        used = " and ".join(r["from_runs"])
        out.append(f"phi {r['settings']['phi_target']}: {used} extrapolated linearly in N^-1/3: {r['value']:.4f} "
                   f"({100 * r['error']:+.1f} % from Yin & Koch; recorded)")
    return out
