"""A sphere settling in a liquid onto a horizontal wall and bouncing, or not: the effective coefficient of
restitution against the impact Stokes number (Gondret, Lance & Petit 2002; Joseph, Zenit, Hunt & Rosenwinkel
2001). liggghts-lbm runs wet_collision.in: one LIGGGHTS sphere released from rest under fix gravity and the fix's
buoyancy, frictionless Hertz contact with the wall (fix wall/gran zplane 0, restitution E_DRY), integrated by
nve/sphere, coupled by fix lbm_couple (method mem, halfway walls, tau 0.61) with the sphere-wall lubrication
correction (`lubrication yes`, default cut-offs and minimum gap), or without it.

    +--------+  zhi = 10 d           Closed box 6 d x 6 d x 10 d, walls on every face, fluid at rest.
    |        |                       The sphere starts at rest with its lowest point FALL d above the bottom.
    |   o    |  released at rest     g is chosen so that, in unbounded fluid (Schiller-Naumann drag, added mass
    |   |    |                       1/2), it would reach the target speed U at the wall.
    |   v    |                       The fluid's wall (bc zlo wall, on the face z = 0) and the DEM's wall
    +--------+  z = 0: bc zlo wall   (zplane 0) are one plane.
                + fix wall/gran

Measured from the thermo rows (every THERMO DEM steps: the gap z - r and the vertical velocity v_z):
- v_in, the impact velocity: the largest downward speed before the first contact (gap <= 0), i.e. the settling
  speed before the wall slows the sphere, as the experiments measure it from the trajectory before the impact;
- v_out, the rebound velocity: the upward speed when the sphere is back 0.1 d above the wall after the first
  contact, out of the film where the departure's lubrication brakes it (0 if it never gets there: no rebound).
  The largest upward speed, as the contact ends, is before that braking (St 27: 0.77 e_dry against 0.35 at
  0.1 d): in the notes;
- e_eff = v_out / v_in, given over the contact model's own restitution E_DRY (Gondret et al.'s master curve is
  e / e_max, e_max the dry value; the wet-to-dry ratio does not depend on the material's own e_max);
- St = (rho_p / rho_f) Re / 9 with Re = v_in d / nu, from the measured v_in (the target St sets g only).
Checks: the lift-off speed (the largest upward speed after the first contact, over e_dry v_in) below St_c: no
rebound means the sphere leaves the wall at no more than 0.05 of that, not hopping a fraction of a cell, which
the 0.1 d criterion would miss; the closest gap (the sphere reaches contact and does not pass through the wall:
-0.02 d <= gap_min <= 0) and, where the sphere does not bounce, the final gap (it rests in contact, not held
above the wall by the lubrication). A run without fluid (mode none: the DEM in vacuum) checks the measurement:
e_vac = E_DRY.

Reference (read in the sources' abstracts, quoted in REFERENCE): e = 0 below a critical Stokes number of about 10,
rising monotonically with St above it, towards the dry value above St ~ 500. No value of e at an intermediate St
was read, so the intermediate run is recorded, and the rise is checked as an order between the runs.
"""
import math
import os

from validation.case_helpers import pseudo_run
from validation.drag_references import schiller_naumann, sphere_drag
from validation.harness.plots import save_figure
from validation.liggghts_log import thermo_rows

TITLE = "wet collision: a sphere bouncing on a wall in a liquid, e_eff against the Stokes number 5-600"
DESCRIPTION = ("One LIGGGHTS sphere (d cells across, density ratio 3 ... 550) released from rest 4 d above the "
               "bottom wall of a closed 6 d x 6 d x 10 d box of fluid at rest; frictionless Hertz contact with "
               "restitution e_dry 0.9 (fix wall/gran, the fluid's wall on the same plane), method mem (halfway "
               "walls), tau 0.61, lubrication yes (default cut-offs 2/3 and 1/2 cell, minimum gap 0.001 a) or no. "
               "e_eff = the upward speed when the sphere is back 0.1 d above the wall over the largest downward "
               "speed before the first contact (0 if it does not get back there); "
               "St = (rho_p/rho_f) v_in d / (9 nu) from the measured v_in. Checks: below St 10 the lift-off speed "
               "(largest upward speed after the contact) <= 0.05 e_dry v_in; the closest gap (contact "
               "reached, the wall not passed), the final gap where it does not bounce (rests in contact), the "
               "DEM in vacuum (e_vac = e_dry).")
REFERENCE = ("Joseph, Zenit, Hunt & Rosenwinkel 2001, J. Fluid Mech. 433, 329 (abstract, read on the journal's "
             "page): 'Below a Stokes number of approximately 10, no rebound of the particle occurred. For impact "
             "Stokes number above 500 the coefficient of restitution appears to asymptote to the values for dry "
             "collisions.' Gondret, Lance & Petit 2002, Phys. Fluids 14, 643 (abstract, read in a scribd copy and "
             "a BibTeX record): e is zero at small St, increases monotonically with St above the critical value "
             "St_c and reaches the dry value e_max at high St, on a master curve e/e_max = f(St). Their measured "
             "e(St) and St_c are in figures and text not read here: not used. Asserted: e_eff/e_dry and the "
             "lift-off speed <= 0.05 at St < 10, e_eff/e_dry >= 0.85 at St > 500 (a 15 % band on 'appears to "
             "asymptote'), the rise with St.")
THESIS = {}
ADVICE = ("Use lubrication yes for collisions in a liquid: with it (method mem, halfway walls, tau 0.61) the sphere "
          "at St 4.4 creeps into contact (lift-off 0.010 / 0.008 e_dry v_in at d 8 / 12), touches once and rests, "
          "as below the St ~ 10 of the experiments; e_eff / e_dry rises to 0.35 at St 27, 0.88 / 0.87 at St 145 "
          "and 0.96 / 0.96 at St 594 (d 8 / 12: the resolution moves it by 1 %). Without it the sphere at St 4.4 "
          "hits at speed, lifts off at 0.66 e_dry v_in and hops, and at St 145 e_eff is 0.95. Read a rebound outside the film (here 0.1 d up): the speed as the contact ends comes before the "
          "departure's lubrication (St 27: 0.77 there, 0.35 at 0.1 d). Between St 10 and 500 the values are not "
          "compared with measurements (none read here); the minimum gap (0.001 a, standing for roughness) sets "
          "them: each pass through the film costs about (ln(h_n / h_min) - 1) / St of the speed (4.1 / St at "
          "d 8 with the defaults), integrating m dv = F_n dt = 6 pi mu a^2 (1/h - 1/h_n) dh.")
DERIVED_TITLE = "With and without the lubrication correction"

DX = 1e-3  # m; dt_LB = 1 ms: lattice values read directly in SI
RHO_F = 1000.0
E_DRY = 0.9  # the contact model's restitution (not a material's: e_eff is reported over it)
TAU = 0.61  # mem's halfway walls slow moving particles below 0.6 (liggghts_coupling/README.md)
EVERY = 20  # DEM steps per LBM step
THERMO = 2  # DEM steps between thermo rows: ~20 rows per contact
CONTACT_STEPS = 40  # DEM steps a Hertz contact lasts at the impact speed (sets Young's modulus)
FALL, WIDTH, HEIGHT = 4, 6, 10  # release gap, box width and height, in d
U_TARGET = 0.045  # lattice impact speed: Mach 0.078
ST_C, ST_DRY = 10, 500  # Joseph et al. 2001: no rebound below ~10, dry values above 500
OUT = 0.1  # gap (in d) at which the rebound speed is read
# (St target, d, lubrication, mode) per run; the density ratio follows: St = ratio U d / (9 nu) at U = U_TARGET
PLAN = {
    "quick": [(5, 8, "yes", "two-way")],  # lubrication inert: it lifts off at 0.66 e_dry v_in (St5_d8_nolub)
    "medium": [(150, 8, "no", "none"),
               (5, 8, "yes", "two-way"), (30, 8, "yes", "two-way"), (150, 8, "yes", "two-way"),
               (600, 8, "yes", "two-way"), (5, 8, "no", "two-way"), (150, 8, "no", "two-way"),
               (5, 12, "yes", "two-way"), (150, 12, "yes", "two-way"), (600, 12, "yes", "two-way")],
}
PLAN["full"] = PLAN["medium"]


def _ratio(st, d):
    """Density ratio that gives the Stokes number st at the impact speed U_TARGET: St = ratio U d / (9 nu)."""
    nu = (TAU - 0.5) / 3
    return 9 * st * nu / (U_TARGET * d)


def _speed_at(g, ratio, d, nu, fall, steps=2000):
    """(speed, time) of a sphere (lattice units, rho_f = 1) released from rest in unbounded fluid when it has
    fallen `fall` cells: (ratio + 1/2) V dv/dt = (ratio - 1) V g - F_SN(v) (added mass 1/2; the history force
    left out), integrated by midpoint steps of a 2000th of the free-fall time or a 20th of the Stokes response
    time, whichever is shorter."""
    vol = math.pi / 6 * d ** 3
    mass = (ratio + 0.5) * vol

    def acc(v):
        return ((ratio - 1) * vol * g - sphere_drag(v, d, nu, 1.0, schiller_naumann)) / mass

    dt = min(math.sqrt(2 * fall / ((ratio - 1) * g / (ratio + 0.5))) / steps, (ratio + 0.5) * d * d / (18 * nu) / 20)
    z, v, t = 0.0, 1e-12, 0.0
    while z < fall:
        vh = v + 0.5 * dt * acc(v)
        z, v, t = z + dt * vh, v + dt * acc(vh), t + dt
    return v, t


def _gravity(ratio, d, nu, fall, u):
    """g (lattice) at which the sphere reaches the speed u after falling `fall` cells (bisection, from the g whose
    Stokes settling speed is u / 4 to the one that reaches u in free fall over a tenth of `fall`)."""
    lo, hi = u / 4 * 18 * nu / ((ratio - 1) * d * d), u * u / (2 * fall / 10) * (ratio + 0.5) / (ratio - 1)
    for _ in range(40):
        g = math.sqrt(lo * hi)
        lo, hi = (g, hi) if _speed_at(g, ratio, d, nu, fall)[0] < u else (lo, g)
    return math.sqrt(lo * hi)


def _youngs(ratio, d, u):
    """Young's modulus (Pa) for which a Hertz sphere-wall contact at the speed u (m/s) lasts CONTACT_STEPS DEM
    steps: t_c = 2.94 delta_max / u, delta_max = (15 m u^2 / (16 E* sqrt R))^(2/5) (Hertz's elastic impact,
    e.g. Johnson 1985, Contact Mechanics, ch. 11), E* = E / (2 (1 - 0.3^2)) for sphere and wall of one material,
    as LIGGGHTS combines them. Measured: 40-42 DEM steps for 40."""
    r, m = d * DX / 2, ratio * RHO_F * math.pi / 6 * (d * DX) ** 3
    delta = CONTACT_STEPS * 1e-3 / EVERY * u / 2.94
    e_star = 15 * m * u * u / (16 * math.sqrt(r) * delta ** 2.5)
    return 2 * (1 - 0.3 ** 2) * e_star


def _run(st, d, lubrication, mode):
    nu = (TAU - 0.5) / 3  # lattice
    ratio = _ratio(st, d)
    fall = FALL * d
    g = _gravity(ratio, d, nu, fall, U_TARGET)
    _, t_fall = _speed_at(g, ratio, d, nu, fall)
    # after the impact: the rebound's largest speed comes within ~1 d of travel; a sphere that does not bounce
    # needs the film to drain (~6 pi mu a^2 / W per e-fold of the gap, ~5 e-folds to the minimum gap)
    weight = (ratio - 1) * math.pi / 6 * d ** 3 * g
    drain = 6 * math.pi * nu * (d / 2) ** 2 / weight
    steps = int(1.15 * t_fall + max(2.5 * d / U_TARGET, 12 * drain)) // 10 * 10
    lx, lz = WIDTH * d, HEIGHT * d
    params = dict(d=d, ratio=f"{ratio:.6g}", fall_d=FALL, width_d=WIDTH, height_d=HEIGHT, e_dry=E_DRY,
                  contact_steps=CONTACT_STEPS, tau=TAU, lubrication=lubrication, mode=mode,
                  lx=f"{lx * DX:.9g}", lz=f"{lz * DX:.9g}", skin=f"{0.2 * d * DX:.6g}",
                  youngs=f"{_youngs(ratio, d, U_TARGET):.6g}", dt_dem=f"{1e-3 / EVERY:.9g}",
                  x0=f"{lx / 2 * DX:.9g}", z0=f"{(fall + d / 2) * DX:.9g}", diameter=f"{d * DX:.9g}",
                  radius=f"{d / 2 * DX:.9g}", rho_p=f"{ratio * RHO_F:.9g}", g=f"{g * 1e3:.9g}",
                  nu=f"{nu * 1e-3:.9g}", every=EVERY, u_max=f"{1.25 * U_TARGET:.6g}", coupling="method mem",
                  thermo=THERMO, steps=steps, dem_steps=steps * EVERY, nu_lattice=nu, ratio_exact=ratio)
    dry = mode == "none"
    series = "vacuum" if dry else f"St{st}" + ("" if lubrication == "yes" else " no lubrication")
    name = f"vacuum_d{d}" if dry else f"St{st}_d{d}" + ("" if lubrication == "yes" else "_nolub")
    settings = dict(d=d, St_target=st, ratio=round(ratio, 3), tau=TAU, lubrication=lubrication, mode=mode,
                    coupling="mem")
    return dict(name=name, series=series, program="liggghts-lbm", template="wet_collision.in", params=params,
                size=(lx, lx, lz), ranks=1, settings=settings)


def runs(mode):
    return [_run(*p) for p in PLAN[mode]]


E_REL, GAP_MIN, GAP_END, E_VAC = ("e_eff / e_dry", "closest gap / d", "final gap / d", "e_vacuum / e_dry")
LEAVE = "lift-off speed / (e_dry v_in)"
RISE = "e_eff / e_dry rises with St"


def tolerance(run, mode, quantity):
    st = run["settings"]
    if quantity == E_VAC:
        # thermo every 2 DEM steps: the largest speed after the contact is sampled within 2 steps of gravity's
        # change, < 1e-3 of v; LIGGGHTS' Hertz damping from the restitution is exact only for the linear spring
        return 0.03, "0.03: the DEM's Hertz damping derived from e for a linear spring, and the sampling"
    if quantity == GAP_MIN:
        # contact reached (gap <= 0); the Hertz overlap of CONTACT_STEPS at the impact speed is ~0.03 cell
        # (delta_max = t_c u / 2.94, 0.004 d at d 8), a passage through the wall would give ~ -d
        return (-0.02, 0.0), "check: contact reached (gap <= 0) and the wall not passed (overlap < 0.02 d)"
    if quantity == GAP_END:
        # at rest on the wall the Hertz overlap under the weight is < 1e-3 d; a sphere held by the lubrication
        # stays at a gap > the minimum gap 0.001 a = 5e-4 d
        return (-0.02, 5e-4), "check: at rest in contact (gap <= the minimum gap 0.001 a), not held above"
    if quantity == RISE:
        # the no-rebound runs' e_eff is sampling noise below 0.05: two of them may swap
        return (-0.05, None), "check: e_eff rises monotonically with St (Gondret et al. 2002), to 0.05 (the " \
            "no-rebound allowance)"
    if st["lubrication"] == "no":
        return None, "not asserted: without the lubrication correction (shown to be different, see ADVICE)"
    s = st.get("St_measured", st["St_target"])
    if quantity == LEAVE:
        if s < ST_C:
            # no rebound (Joseph et al.): the sphere must not leave the wall at more than 5 % of e_dry v_in; the
            # 0.1 d criterion of e_eff misses a sphere hopping a fraction of a cell (St 4.4 without the
            # correction: lift-off at 0.66 e_dry v_in, hops up to 0.04 d)
            return (-0.05, 0.05), "no rebound below St ~ 10 (Joseph et al. 2001): lift-off <= 0.05 e_dry v_in"
        return None, "recorded: the largest upward speed, as the contact ends, before the departure's lubrication"
    if quantity == E_REL:
        if s < ST_C:
            # Joseph et al.: no rebound below St ~ 10; 0.05 of the impact speed allows the thermo sampling and
            # the residual motion of a sphere resting on the Hertz contact
            return (-0.05, 0.05), "no rebound below St ~ 10 (Joseph et al. 2001): e_eff / e_dry <= 0.05"
        if s > ST_DRY:
            # Joseph et al. give no figure for how close 'appears to asymptote' is: 15 % below, one-sided; above
            # it only the DEM's own restitution, allowed as in the vacuum check
            return (-0.15, 0.03), "the dry value above St 500 (Joseph et al. 2001, 'appears to asymptote'): " \
                "-0.15 (the approach to the asymptote, no figure read), +0.03 (the DEM's restitution, as in vacuum)"
        return None, "not asserted: no e at this St read in a source; between 0 (St < 10) and dry (St > 500)"
    return None, "recorded"


def _rows(work):
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        return thermo_rows(f.read(), 5)  # step, lbm steps, Mach, gap (m), v_z (m/s)


def evaluate(run, work):
    p, st = run["params"], run["settings"]
    d = st["d"] * DX
    rows = _rows(work)
    gaps, vz = [r[3] for r in rows], [r[4] for r in rows]
    first = next((i for i, gap in enumerate(gaps) if gap <= 0), None)
    before = range(first if first is not None else len(rows))
    i_in = max(before, key=lambda i: -vz[i])
    v_in = -vz[i_in]
    if v_in <= 0:
        raise ValueError("the sphere never moved down")
    after = range(first, len(rows)) if first is not None else range(i_in, len(rows))
    # v_out: the upward speed when the sphere is back OUT gap above the wall, out of the film (the correction
    # acts below 2/3 cell: 0.083 d at d 8); none if it never gets there. The largest upward speed, reached as the
    # contact ends, is before the departure's lubrication: in the notes.
    up = next((i for i in after if gaps[i] >= OUT * d and vz[i] > 0), None)
    v_out = vz[up] if up is not None else 0.0
    v_peak = max(0.0, max(vz[i] for i in after))
    # the first contact's length: rows from the first contact to the first row with gap > 0 again
    end = next((i for i in range(first, len(rows)) if gaps[i] > 0), len(rows)) if first is not None else None
    contact = (end - first) * THERMO if first is not None else 0
    # separate contacts (hops) after the first, and the highest gap reached after it
    hops = sum(1 for i in range(first + 1, len(rows)) if gaps[i] <= 0 < gaps[i - 1]) + 1 if first is not None else 0
    rise = max(gaps[i] for i in after) / d
    e = v_out / v_in
    re_in = v_in * d / (p["nu_lattice"] * 1e-3)
    stokes = p["ratio_exact"] * re_in / 9
    notes = {"St": f"{stokes:.1f}", "Re": f"{re_in:.2f}", "v_in": f"{v_in:.5g} m/s", "v_out": f"{v_out:.5g} m/s",
             "contact": f"{contact} DEM steps" if first is not None else "none", "contacts": hops,
             "highest gap after the first contact": f"{rise:.4f} d",
             "impact at": f"LBM step {rows[first][1]:.0f}" if first is not None else "never",
             "max Mach": f"{max(r[2] for r in rows):.3f}", "_St": stokes}
    gap_min, gap_end = min(gaps) / d, gaps[-1] / d
    if st["mode"] == "none":
        e = v_peak / v_in  # in vacuum the speed after the contact stays (gravity aside): its peak
        notes = {k: notes[k] for k in ("v_in", "contact", "contacts")}
        return [dict(quantity=E_VAC, value=e / E_DRY, reference=1.0, error=e / E_DRY - 1, check=True, extra=notes)]
    # the regime (below St_c, above 500, between) is that of the measured St: kept in the settings, which
    # tolerance() reads (and --report-only finds in the stored records)
    st["St_measured"] = round(stokes, 2)
    # references where one was read (below St_c: none, above 500: the dry value); the runs without the
    # correction are variants shown beside, recorded without a reference
    lub = st["lubrication"] == "yes"
    ref, err = (0.0, e / E_DRY) if stokes < ST_C else (1.0, e / E_DRY - 1) if stokes > ST_DRY else (None, None)
    leave = v_peak / (E_DRY * v_in)
    ref_leave, err_leave = (0.0, leave) if stokes < ST_C else (None, None)
    if not lub:
        ref = err = ref_leave = err_leave = None
    out = [dict(quantity=E_REL, value=e / E_DRY, reference=ref, error=err, extra=notes),
           dict(quantity=LEAVE, value=leave, reference=ref_leave, error=err_leave, check=True, extra={}),
           dict(quantity=GAP_MIN, value=gap_min, reference=0.0, error=gap_min, check=True,
                extra={"final gap / d": f"{gap_end:.5f}"})]
    if stokes < ST_C:
        out.append(dict(quantity=GAP_END, value=gap_end, reference=0.0, error=gap_end, check=True, extra={}))
    return out


def derived_runs(records):
    """The rise of e_eff with St (Gondret et al. 2002: monotonic above St_c): per resolution, for each pair of
    runs with lubrication neighbouring in the measured St, the difference of e_eff / e_dry, higher St minus lower
    (a check: value = error = the difference, reference 0)."""
    out = []
    lub = [r for r in records if r["quantity"] == E_REL and r["settings"]["lubrication"] == "yes"]
    for d in sorted({r["settings"]["d"] for r in lub}):
        by_st = sorted((r for r in lub if r["settings"]["d"] == d), key=lambda r: r["extra"]["_St"])
        for lo, hi in zip(by_st, by_st[1:]):
            diff = hi["value"] - lo["value"]
            rec = pseudo_run(dict(lo, reference=1.0), 1.0, [lo, hi], f"rise_{lo['name']}_{hi['name']}",
                             f"rise with St d{d}", RISE,
                             {"St_target": f"{lo['settings']['St_target']}-{hi['settings']['St_target']}"})
            rec.update(value=diff, reference=0.0, error=diff, check=True)
            out.append(rec)
    return out


def derived(records):
    """e_eff / e_dry, the lift-off speed and the hops with and without the lubrication correction, per St and
    resolution."""
    rows = {}
    for r in records:
        if r["quantity"] in (E_REL, LEAVE):
            rows[(r["settings"]["d"], r["settings"]["St_target"], r["settings"]["lubrication"], r["quantity"])] = r
    lines = []
    for (d, st, lub, q), r in sorted(rows.items()):
        if lub == "no" and q == E_REL and (d, st, "yes", E_REL) in rows:
            y, ly, ln = rows[(d, st, "yes", E_REL)], rows[(d, st, "yes", LEAVE)], rows[(d, st, "no", LEAVE)]
            lines.append(f"d {d}, St {y['extra']['St']} / {r['extra']['St']} (with / without): e_eff / e_dry "
                         f"{y['value']:.3f} / {r['value']:.3f}, lift-off speed / (e_dry v_in) {ly['value']:.3f} / "
                         f"{ln['value']:.3f}, contacts {y['extra']['contacts']} / {r['extra']['contacts']}, highest "
                         f"gap after the first contact {y['extra']['highest gap after the first contact']} / "
                         f"{r['extra']['highest gap after the first contact']}")
    return lines


def figure(records, out_dir):
    """wet_collision_e.png: e_eff / e_dry against the measured St, with and without the lubrication correction,
    per resolution, beside what the references say (no rebound below ~10, the dry value above ~500)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    fig, ax = plt.subplots(figsize=(10, 4.8))
    styles = {("yes", 8): ("o-", "tab:blue"), ("yes", 12): ("s-", "tab:green"), ("no", 8): ("x--", "tab:red"),
              ("no", 12): ("+--", "tab:orange")}
    for (lub, d), (style, colour) in styles.items():
        pts = sorted((r["extra"]["_St"], r["value"]) for r in records if r["quantity"] == E_REL and
                     r["settings"]["lubrication"] == lub and r["settings"]["d"] == d)
        if pts:
            ax.semilogx([p[0] for p in pts], [p[1] for p in pts], style, color=colour,
                        label=f"d = {d}, lubrication {lub}: e_eff (at 0.1 d)")
        lift = sorted((r["settings"]["St_measured"], r["value"]) for r in records if r["quantity"] == LEAVE and
                      r["settings"]["lubrication"] == lub and r["settings"]["d"] == d)
        if lift:
            ax.semilogx([p[0] for p in lift], [p[1] for p in lift], style[0], color=colour, mfc="none", ms=9,
                        label=f"d = {d}, lubrication {lub}: lift-off speed")
    ax.axvspan(1, ST_C, color="grey", alpha=0.15, lw=0, label="no rebound below St ~ 10 (Joseph et al. 2001)")
    ax.hlines(1.0, ST_DRY, 2000, color="black", lw=1.5, label="dry value above St 500 (Joseph et al. 2001)")
    ax.fill_between([ST_DRY, 2000], 0.85, 1.02, color="black", alpha=0.08, lw=0, label="asserted band above St 500")
    ax.set_xlim(1, 2000)
    ax.set_ylim(-0.05, 1.1)
    ax.set_xlabel("St = (rho_p / rho_f) v_in d / (9 nu)")
    ax.set_ylabel("e_eff / e_dry")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title("wet collision: a sphere on a wall in a liquid (method mem, tau 0.61)")
    return save_figure(fig, out_dir, "wet_collision_e.png")
