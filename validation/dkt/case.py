"""Drafting, kissing and tumbling of two spheres settling in a closed column (thesis 6.1.1), and one sphere alone in
the same column. liggghts-lbm runs dkt.in: LIGGGHTS spheres (density ratio 1.14) under fix gravity and the fix's
buoyancy, frictionless Hertz contact, integrated by nve/sphere, coupled by fix lbm_couple
(method mem with interpolated walls and the momentum of the cells a sphere covers and uncovers exchanged with it,
`mem_cells yes`; the same walls without that exchange, psm and mem's halfway walls beside it at d 8).

    +---------+  zhi = 24 d        Closed box 6 d x 6 d x 24 d (walls on every face), fluid at rest.
    |         |                    Trailer at (3.05 d, 3 d, 21.5 d): 1.5 d above the leader, 0.05 d to the side
    |    o    |  trailer           (an exactly axisymmetric start drafts and kisses but never tumbles).
    |    o    |  leader 20 d       Leader at (3 d, 3 d, 20 d).
    |         |                    Ga = sqrt((rho_p/rho_f - 1) g d^3) / nu = 79.7; time unit sqrt(d / g).
    +---------+  zlo

Lattice: d cells per diameter, the velocity unit sqrt(g d) is U0 lattice (the leader settles at ~0.43 U0, the
trailer drafts at ~0.5 U0: Mach 0.1-0.14), so g = U0^2 / d and nu = sqrt(0.14) U0 d / Ga (tau 0.518 at d 8,
0.521 at d 12). The cell Reynolds number Re_t / d is 10.8 at d 8: near the TRT limit (sphere_drag's d 8 at Re 100
blew up at 12.5), so d 8 is the smallest setting.

Measured from the thermo rows (every 0.1 time units): the centre distance r over d, the tilt of the line of centres
from the vertical (0 with the trailer straight above, 90 degrees when the pair lies horizontal), the vertical
velocities. Quantities:
- kissing time: the first time r <= 1.005 (FeatFloWer's threshold; 1.05 / 1.005 / 1.0005 gave 17.55 / 18.04 /
  18.10 there);
- the closest approach r_min: a check that the spheres kiss (<= 1.005) without overlapping by more than 1 % of d;
- the trailer's speed over the leader's while drafting (t 10 ... 16): a check that it is faster;
- the time the pair lies horizontal (tilt 90 degrees), medium runs only;
- one sphere alone in the same column and in one twice as wide: its settling velocity over sqrt(g d) (t 30 ... 40).

Reference: the FeatFloWer benchmark page (rmuenste/ff-redesign, "drafting-kissing-tumbling", D/h = 8 and 16,
frictionless contact; it cites Glowinski, Pan, Hesla, Joseph & Periaux, J. Comput. Phys. 169 (2001) 363-426 for
the case): kissing at t = 18.04 (D/h 8) and 18.34 (D/h 16), pair horizontal at t = 32.92, drafting velocities
0.499 / 0.427 sqrt(g d), one sphere alone 0.4061 sqrt(g d) (Re_t 86.4). A code-to-code cross-check, not an
experiment: the tolerances are wide. The single sphere is recorded against Schiller & Naumann's unbounded
velocity (0.397 sqrt(g d) at Ga 79.7), in the 6 d column and in a 12 d one: the walls' slowing is measured, not
assumed.
"""
import math
import os

from validation.couplings import couplings
from validation.drag_references import schiller_naumann, sphere_drag, terminal_velocity
from validation.liggghts_log import thermo_rows

TITLE = "drafting, kissing and tumbling of two spheres in a closed column, Ga 79.7"
DESCRIPTION = ("Two LIGGGHTS spheres (rho_p/rho_f = 1.14), frictionless contact, in a closed 6 d x 6 d x 24 d "
               "column; the trailer starts 1.5 d above the leader and 0.05 d to the side. Kissing time (centre "
               "distance <= 1.005 d), closest approach, drafting speed ratio, time the pair lies horizontal; one "
               "sphere alone for its settling velocity. Time in sqrt(d/g), velocity in sqrt(g d).")
REFERENCE = ("FeatFloWer DKT benchmark (code-to-code; D/h 8 and 16, frictionless; after Glowinski et al. 2001, "
             "J. Comput. Phys. 169, 363): t_kiss 18.04 (18.34 at D/h 16), horizontal at 32.92, drafting 0.499 / "
             "0.427, single sphere 0.4061; the single sphere recorded against Schiller & Naumann unbounded, 0.397")
THESIS = {"pair": "qualitative only: two 10 mm spheres (1500 kg/m^3) 2 d apart drafted, kissed and tumbled "
                  "(Figure 6-1); no times or velocities reported",
          "single": "—"}
DERIVED_TITLE = "Resolution"
ADVICE = ("Run method mem with mem_walls interpolated and mem_cells yes: the pair kisses at 18.35 / 19.63 (+1.7 / +8.8 "
          "%) and lies horizontal at 32.66 / 35.36 (-0.8 / +7.4 %) at d = 8 / 12. Without mem_cells the momentum of "
          "the cells a sphere covers and uncovers is lost and created in the fluid unseen by the sphere (the covered "
          "fluid moves at 0.94 of the sphere's speed at tau 0.52), an error that does not fall with resolution: one "
          "sphere then settled at 0.391 / 0.397 / 0.430 / 0.440 sqrt(g d) at d = 8 / 10 / 12 / 16 (FeatFloWer 0.406) "
          "and the pair kissed at +9.1 / +15.5 % (d 8 / 12). With mem_cells: 0.359 / 0.392 / 0.408 at d = 8 / 12 / 16 "
          "(d 16 a one-off run, U0 0.16), rising towards the reference from below: d = 8 is under-resolved for the "
          "single sphere (-11.5 % from FeatFloWer) although its pair kisses close to the reference.")

DX = 1e-3  # m; dt_LB = 1 ms: lattice values read directly in SI
RATIO, GA = 1.14, 79.7
EVERY = 20  # DEM steps per LBM step: the Hertz contact's Rayleigh time is ~7 DEM steps at d 8
U0 = {8: 0.16, 12: 0.12}  # lattice sqrt(g d): Mach 0.14 / 0.10 of the drafting trailer
KISS = 1.005  # centre distance over d that counts as kissing
# mem's interpolated walls with the covered and uncovered cells' momentum exchanged with the sphere (mem_cells
# yes). Without the exchange (mem_interpolated, beside it at d 8) the fluid a sphere covers at tau 0.52 moves at
# 0.94 of the sphere's speed, the momentum lost and created at the covered and fresh cells is not seen by the sphere,
# and the sphere settles ever faster with resolution (d 8 / 10 / 12 / 16: 0.391 / 0.397 / 0.430 / 0.440 sqrt(g d),
# FeatFloWer 0.406); with halfway walls (and the exchange, the default) it settled 44 % slower at d 8 (35 % without
# the exchange), with psm 12 % slower (the medium runs single_d8_mem and single_d8_psm)
COUPLING = "mem_interpolated_cells"
# The case's coupling and, beside it at d 8, the same walls without the cells' exchange, the default (psm) and
# mem's halfway walls, by their names in validation/couplings.py
COUPLINGS = {"psm": {}, **couplings(COUPLING, "mem_interpolated", "mem")}
# (series, d, t_end[, column width in d[, coupling]]) per mode
PLAN = {
    "quick": [("pair", 8, 21)],
    "medium": [("single", 8, 40), ("single", 8, 40, 12), ("pair", 8, 50), ("single", 12, 40), ("pair", 12, 50),
               ("single", 8, 40, 6, "psm"), ("pair", 8, 50, 6, "psm"), ("single", 8, 40, 6, "mem"),
               ("single", 8, 40, 6, "mem_interpolated"), ("pair", 8, 50, 6, "mem_interpolated")],
}
PLAN["full"] = PLAN["medium"]


def _run(series, d, t_end, width=6, coupling=COUPLING):
    u0 = U0[d]
    nu = math.sqrt(RATIO - 1) * u0 * d / GA  # lattice
    g = u0 * u0 / d  # lattice
    t_unit = d / u0  # LBM steps per sqrt(d/g)
    lx, lz = width * d, 24 * d
    leader = (width / 2 * d, width / 2 * d, 20 * d)
    spheres = [leader] + ([(leader[0] + 0.05 * d, leader[1], 21.5 * d)] if series == "pair" else [])
    atoms, variables, columns = "", "", []
    for i, c in enumerate(spheres, 1):
        atoms += "create_atoms    1 single %.9g %.9g %.9g units box\n" % tuple(x * DX for x in c)
        for k in ("x", "y", "z", "vz"):
            variables += f"variable        {k}{i} equal {k}[{i}]\n"
            columns.append(f"v_{k}{i}")
    atoms += "set             group all diameter %.9g density %.9g" % (d * DX, RATIO * 1000)
    steps = int(round(t_end * t_unit))
    thermo = max(1, int(round(0.1 * t_unit))) * EVERY
    params = dict(d=d, n=len(spheres), ratio=RATIO, ga=GA, tau=f"{0.5 + 3 * nu:.6f}", lx=f"{lx * DX:.9g}",
                  lz=f"{lz * DX:.9g}", skin=f"{0.2 * d * DX:.6g}", dt_dem=f"{1e-3 / EVERY:.9g}", atoms=atoms,
                  g=f"{g * 1e3:.9g}", nu=f"{nu * 1e-3:.9g}", every=EVERY, u_max=f"{u0:.6g}",
                  variables=variables.rstrip(), columns=" ".join(columns), thermo=thermo, steps=steps, dem_steps=steps * EVERY,
                  t_unit_dem=t_unit * EVERY, u0=u0)
    params["coupling"] = " ".join(f"{k} {v}" for k, v in COUPLINGS[coupling].items())
    settings = dict(d=d, Re=86.4, Ga=GA, tau=params["tau"], t_end=t_end, W_over_d=width, coupling=coupling)
    tag = ("" if width == 6 else f" W{width}d") + ("" if coupling == COUPLING else f" {coupling}")
    name = f"{series}_d{d}" + tag.replace(" ", "_")
    return dict(name=name, series=series + tag, program="liggghts-lbm", template="dkt.in", params=params,
                size=(lx, lx, lz), ranks=2, settings=settings)


def runs(mode):
    return [_run(*p) for p in PLAN[mode]]


T_KISS, T_FLAT, R_MIN, DRAFT, U_SINGLE = ("kissing time", "time the pair lies horizontal", "closest approach r/d",
                                          "drafting speed ratio trailer/leader", "single-sphere velocity / sqrt(g d)")
REF = {T_KISS: 18.04, T_FLAT: 32.92, R_MIN: 1.0, DRAFT: 0.499 / 0.427}
U_FEATFLOWER = 0.4061  # one sphere alone in the 6 d column [code-to-code]


def unbounded_velocity():
    """Settling velocity over sqrt(g d) of one sphere in unbounded fluid at GA (Schiller-Naumann): with d = g = 1
    and nu = sqrt(RATIO - 1) / GA, the net weight (RATIO - 1) pi / 6 against the drag at unit fluid density."""
    nu = math.sqrt(RATIO - 1) / GA
    return terminal_velocity((RATIO - 1) * math.pi / 6, lambda u: sphere_drag(u, 1.0, nu, 1.0, schiller_naumann), 2.0)


def tolerance(run, mode, quantity):
    if run["settings"]["coupling"] != COUPLING:
        return None, f"recorded: the coupling {run['settings']['coupling']} beside the case's {COUPLING}"
    if quantity == T_KISS:
        return 0.10, "0.10: code-to-code (the reference moves by 1.7 % from D/h 8 to 16 and by 2.7 % with its " \
            "threshold), our sphere radius +-0.2 cells and the contact model"
    if quantity == T_FLAT:
        return 0.20, "0.20: code-to-code; the tumbling grows from the 0.05 d offset and depends on the contact " \
            "model (with friction the reference's doublet locks at 4 degrees)"
    if quantity == R_MIN:
        return (-0.01, KISS - 1), "check: the spheres kiss (r <= 1.005 d) without overlapping by more than 1 % of d"
    if quantity == DRAFT:
        return (1 / REF[DRAFT] - 1, 1.5 / REF[DRAFT] - 1), "check: drafting, the trailer faster than the leader " \
            "(ratio 1 ... 1.5; the reference's 1.17 is code-to-code)"
    # single sphere: no reference for the walls' slowing at Re 85 was read in a source here (the common wall
    # factors are fitted to cylinders); two box widths measure it instead
    return None, "recorded: against the unbounded Schiller-Naumann velocity; the walls 3 d / 6 d away slow it"


def _rows(work, n):
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        return thermo_rows(f.read(), 3 + 4 * n)  # step, lbm steps, Mach, (x y z vz) per sphere


def evaluate(run, work):
    p, st = run["params"], run["settings"]
    d = st["d"] * DX
    t_unit, u_unit = p["t_unit_dem"], p["u0"]  # DEM steps per sqrt(d/g); sqrt(g d) in m/s (lattice)
    rows = _rows(work, p["n"])
    mach = max(r[2] for r in rows)
    if p["n"] == 1:
        late = [r for r in rows if r[0] / t_unit >= 30]
        u = -sum(r[6] for r in late) / len(late) / u_unit
        drift = -(sum(r[6] for r in late[len(late) // 2:]) / len(late[len(late) // 2:])) / u_unit - u
        ref = unbounded_velocity()
        return [dict(quantity=U_SINGLE, value=u, reference=ref, error=u / ref - 1,
                     extra={"drift (second half - mean)": f"{100 * drift / u:+.2f} %", "max Mach": f"{mach:.3f}",
                            "fell": f"{(rows[0][5] - rows[-1][5]) / d:.1f} d",
                            "FeatFloWer, 6 d column": f"{U_FEATFLOWER} ({100 * (u / U_FEATFLOWER - 1):+.1f} %)"})]
    t, r, tilt = [], [], []
    for row in rows:
        (x1, y1, z1, _), (x2, y2, z2, _) = row[3:7], row[7:11]
        dist = math.dist((x1, y1, z1), (x2, y2, z2))
        t.append(row[0] / t_unit)
        r.append(dist / d)
        tilt.append(math.degrees(math.acos(max(-1.0, min(1.0, (z2 - z1) / dist)))))
    kiss = next((i for i in range(1, len(r)) if r[i] <= KISS), None)
    if kiss is None:
        raise ValueError(f"the spheres never came within {KISS} d (closest {min(r):.4f} d)")
    # linear interpolation between the rows around the threshold
    t_kiss = t[kiss - 1] + (t[kiss] - t[kiss - 1]) * (r[kiss - 1] - KISS) / (r[kiss - 1] - r[kiss])
    draft = [row for row, tt in zip(rows, t) if 10 <= tt <= 16]
    ratio = sum(row[10] for row in draft) / sum(row[6] for row in draft)
    notes = {"max Mach": f"{mach:.3f}", "tilt at the end": f"{tilt[-1]:.1f} deg at t = {t[-1]:.1f}",
             "leader / trailer speed while drafting": "%.3f / %.3f sqrt(g d)" % (
                 -sum(row[6] for row in draft) / len(draft) / u_unit,
                 -sum(row[10] for row in draft) / len(draft) / u_unit)}
    out = [dict(quantity=T_KISS, value=t_kiss, reference=REF[T_KISS], error=t_kiss / REF[T_KISS] - 1, extra=notes),
           dict(quantity=R_MIN, value=min(r), reference=1.0, error=min(r) - 1, check=True, extra={}),
           dict(quantity=DRAFT, value=ratio, reference=REF[DRAFT], error=ratio / REF[DRAFT] - 1, check=True,
                extra={})]
    if st["t_end"] > REF[T_FLAT]:
        flat = next((i for i in range(1, len(tilt)) if tilt[i] >= 90), None)
        if flat is None:
            out.append(dict(quantity=T_FLAT, value=t[-1], reference=REF[T_FLAT], error=1.0,
                            extra={"tumbling": f"the pair never lay horizontal by the end (tilt {max(tilt):.1f} deg "
                                   "at most): error set to +100 %"}))
        else:
            t_flat = t[flat - 1] + (t[flat] - t[flat - 1]) * (90 - tilt[flat - 1]) / (tilt[flat] - tilt[flat - 1])
            out.append(dict(quantity=T_FLAT, value=t_flat, reference=REF[T_FLAT], error=t_flat / REF[T_FLAT] - 1,
                            extra={}))
    return out


def derived(records):
    kiss = {r["settings"]["d"]: r["value"] for r in records if r["quantity"] == T_KISS and r["series"] == "pair"}
    if len(kiss) < 2:
        return []
    d = sorted(kiss)
    return [f"kissing time at d = {d[0]} / {d[-1]}: {kiss[d[0]]:.2f} / {kiss[d[-1]]:.2f} (the reference: 18.04 at "
            f"D/h 8, 18.34 at 16)"]
