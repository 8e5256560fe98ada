"""Fixed sphere in a uniform stream, Re = 20...100 (thesis 5.1, Tables 5-3, 5-4, 5-6), with the coupled code:
liggghts-lbm runs sphere.in, one LIGGGHTS sphere without integrator (held in place) coupled by fix lbm_couple.

    inlet u -> |   4 d    ( o )     6 d      | outflow     periodic in y and z, H apart (a square array across
                                                          the stream; blockage (d/H)^2)

The drag is the fix's total hydrodynamic force on the group (thermo f_lb[4], block-averaged by fix ave/time),
averaged over whole periods of the channel's quarter-wave acoustic mode (excited by the start from rest) in the
last fifth of the run; c_D = F / (1/2 rho u^2 pi d^2 / 4), Re = u d / nu, u the inlet (= superficial) velocity, d
the geometric diameter of the LIGGGHTS sphere.

References (unbounded flow; the functions in validation/drag_references.py):
  Schiller & Naumann 1933, c_D = 24/Re (1 + 0.15 Re^0.687): the primary reference.
  Mikhailov & Freire 2013 (the thesis' reference; it quotes 2.712 at Re 20 and 1.016 at Re 100 from it), recorded
    beside each run (notes: "vs M&F").
Confinement: the periodic array raises c_D by the blockage (validation/blockage.py: the tolerance band is centred
on it); Re 20 and 50 have a width study at d = 8 in --medium (H = 4 d ... 8 d; Re 100's width study at d = 18 in
--full), and derived_runs() extrapolates c_D linearly in (d/H)^2 to H -> infinity (pseudo-runs stored in the JSON
as `derived_runs`, asserted without the blockage, which the summary table and scripts/lbm-plan use).
Sub-cell position (thesis Table 5-3): the same sphere shifted along the stream by 0.1-cell steps.
PSM variants (fix keywords solid_operator noble|superposition x weighting B1|B2) and collision trt|mrt are single-
setting variants at Re 20, and so is `method mem` (momentum exchange).
"""
import math
import os

from validation.blockage import drag_band, drag_exponent, sphere_array, widened
from validation.case_helpers import acoustic_period, last_periods_mean, pseudo_run, unbounded
from validation.couplings import couplings
from validation.drag_references import mikhailov_freire, schiller_naumann
from validation.liggghts_log import thermo_rows

TITLE = "fixed sphere in a uniform stream, Re = 20, 50, 100 (coupled: liggghts-lbm, fix lbm_couple PSM)"
DESCRIPTION = ("One LIGGGHTS sphere held fixed (no integrator), d cells across; velocity inlet u = 0.05 (lattice) "
               "4 d upstream, outflow 6 d downstream, periodic sides H apart; TRT (Lambda 3/16), PSM noble "
               "operator, B2 weighting, 8^3 sub-cell samples unless the run's settings say otherwise. Drag = mean "
               "of the fix's total force over whole periods of the channel's acoustic mode in the last fifth (notes: "
               "drift against as many periods before, c_D error against Mikhailov & Freire 2013).")
REFERENCE = ("Schiller & Naumann 1933, c_D = 24/Re (1 + 0.15 Re^0.687) (a few per cent from the standard drag curve); "
             "Mikhailov & Freire 2013 in the notes")
THESIS = {
    "Re20": "c_D 3.73 at d = 18 (+38 % vs its 2.712, Table 5-4); 2.96 at Re 22.3 in a 270^3 box (+14 %, Table 5-6)",
    "Re50": "2.10 at Re 48.2, d = 18, 270^3 box (+34 %, Table 5-6)",
    "Re100": "1.98 at d = 18 (+95 %, Table 5-4); 1.80 at Re 97.7, 270^3 box (+73 %, Table 5-6)",
    "Re20 position": "c_D 3.82-3.89 over 11 positions 0.1 cell apart: 2 % swing (Table 5-3)",
}
for _v in ("mrt", "noble_B1", "superposition_B2", "superposition_B1"):
    THESIS[f"Re20 {_v}"] = "— (one operator only)"
DERIVED_TITLE = "Box size, sub-cell position and variants"
ADVICE = ("The box dominates, not the resolution: at Re 20 and d = 8 the periodic array H = 4 d apart adds 9 % "
          "to c_D, 6 d 3 %, 8 d 2 %; extrapolated to H -> infinity (linear in (d/H)^2) the d = 8 sphere is +1.1 % "
          "(Re 20) and -0.2 % (Re 50) from Schiller-Naumann (which itself differs from Mikhailov & Freire by 8 % at "
          "Re 20); d 8 -> 12 -> 18 moves c_D by +2.0 / +1.0 % at Re 20, +1.2 / +0.3 % at Re 50, and d 12 -> 18 by "
          "-1.0 % at Re 100: at the thesis' d = 18 ours is +13.6 / +10.1 / +7.7 % (Re 20 / 50 / 100) in the H = 4 d "
          "array (box-free +4.0 % at Re 20, scaled by d = 12's box factor, and +1.3 % at Re 50 by d = 8's), the "
          "thesis' +38 / +34 / +95 %. Box-free at Re 20 the error rises with d, +1.1 / +3.0 / +4.0 % at d 8 / 12 / 18 "
          "(d = 12 from its own H = 6 / 8 d runs: not the scaling): the d = 8 sphere's leak offsets part of the "
          "drag, and the converged value lies between Schiller-Naumann and Mikhailov & Freire. "
          "Choose d = 8 up to Re ~50 and d >= 12 from Re 100 (d = 8, tau 0.512, blew up), and spend cells on the "
          "width (H >= 8 d). TRT and MRT agree to 0.3 % (MRT 2-4x slower); keep the default PSM pair noble/B2 "
          "(superposition/B2 -4.7 %; both B1 pairings +12-17 %, too solid partial cells at tau 0.56). The sub-cell "
          "position is immaterial: 0.04 % spread over 0-0.5 cells (thesis 2 %).")

U = 0.05  # inlet velocity, lattice units (Mach 0.087)
DEFAULTS = dict(collision="trt", method="psm", solid_operator="noble", weighting="B2", subcells=8)
# The couplings by their names in validation/couplings.py, and the collision and the sub-cell sampling.
VARIANTS = {"mrt": {"collision": "mrt"},
            **couplings("noble_B1", "superposition_B2", "superposition_B1", "mem", "bounce_back_B3"),
            "subcells0": {"subcells": 0}}
PLOT_SPLIT = ("H_over_d",)  # the error-against-cost plot: a line per box width, along the resolution
CONVECTIVE_TIMES = 30  # run length in d/u; evaluate() reports the drift of the last fifth
BLOCK = 16  # steps per thermo output, the drag averaged over them (fix ave/time)

# (Re, d, H/d[, variant or x offset in cells]) per mode. Re 100 needs d >= 12: at d = 8 (tau 0.512, cell Reynolds
# number 12.5) TRT blew up after 3360 steps (--medium), as the cylinder at Re 100 did.
PLAN = {
    "quick": [(20, 8, 4)],
    "medium": [(20, 8, 4), (20, 12, 4), (20, 8, 6), (20, 8, 8), (20, 12, 6), (20, 12, 8),
               (50, 8, 4), (50, 12, 4), (50, 8, 6),
               (100, 12, 4), (20, 18, 4), (50, 18, 4), (100, 18, 4)] +
              [(20, 8, 4, v) for v in VARIANTS] +
              [(20, 8, w, v) for v in ("mem", "bounce_back_B3", "subcells0") for w in (6, 8)] +
              [(20, 8, 4, x) for x in (0.1, 0.2, 0.3, 0.4, 0.5)],
    "full": [(re, d, 4) for re in (20, 50, 100) for d in (8, 12, 18, 24, 36) if re < 100 or d >= 12] +
            [(re, 18, w) for re in (20, 50, 100) for w in (6, 8)] +
            [(re, d, 4, v) for re, d in ((20, 8), (20, 18), (100, 18)) for v in VARIANTS] +
            [(20, 8, 4, x / 10) for x in range(1, 10)],
}


def _run(re, d, width, extra=None):
    variant = extra if isinstance(extra, str) else None
    offset = extra if isinstance(extra, float) else 0.0
    s = dict(DEFAULTS, **(VARIANTS[variant] if variant else {}))
    nu = U * d / re
    tau = 0.5 + 3 * nu
    lx, h = 10 * d, width * d
    steps = int(CONVECTIVE_TIMES * d / U) // 10 * 10
    cx, cy = 4 * d + offset, h / 2  # y, z: centred on a cell face plane (mirror-symmetric lattice)
    atoms = ("create_atoms    1 single %.6g %.6g %.6g units box\nset             atom 1 diameter %.6g density 2500"
             % (cx * 1e-3, cy * 1e-3, cy * 1e-3, d * 1e-3))
    params = dict(s, d=d, width=width, blockage=f"{1 / width ** 2:.4f}", re=re, u=U, u_max=2 * U, nu=f"{nu * 1e-3:.9g}",
                  tau=f"{tau:.6f}", lx=lx * 1e-3, ly=h * 1e-3, lz=h * 1e-3, atoms=atoms, steps=steps,
                  every=BLOCK, diag=steps // 10, dump="")
    series = f"Re{re}" + (f" {variant}" if variant else "") + (" position" if offset else "")
    name = f"Re{re}_d{d}_H{width}d" + (f"_{variant}" if variant else "") + (f"_x{offset:g}" if offset else "")
    settings = dict(Re=re, d=d, H_over_d=width, tau=params["tau"], collision=s["collision"], method=s["method"],
                    solid_operator=s["solid_operator"], weighting=s["weighting"], x_offset=offset,
                    **({"subcells": s["subcells"]} if s["subcells"] != DEFAULTS["subcells"] else {}))
    return dict(name=name, series=series, program="liggghts-lbm", template="sphere.in", params=params,
                size=(lx, h, h), ranks=2, settings=settings)


def runs(mode):
    return [_run(*p) for p in PLAN[mode]]


def tolerance(run, mode, quantity):
    st = run["settings"]
    d, re = st["d"], st["Re"]
    # Allowed on either side: the reference (Schiller-Naumann vs the standard drag curve, a few %: 0.03) and the
    # sphere's radius, uncertain by 0.2 cells (the calibrations in liggghts_coupling/README.md: a PSM sphere acts
    # 0.13-0.20 cells smaller at tau 0.6-1.0, a MEM staircase 0.12 +- 0.08 larger), which moves the drag by
    # n x 0.2 / (d/2), n = d ln F / d ln u of the drag law (F ~ (a u)^n: 1.37 at Re 20).
    if st.get("weighting") == "B1":
        # B1 makes the partial cells too solid (more so as tau -> 1/2): the radius calibration behind the allowance
        # below is B2's, and no other is derived. A variant row, shown beside the default.
        return None, "recorded: weighting B1 (the radius allowance is B2's calibration)"
    n = drag_exponent(schiller_naumann, re)
    allowance = 0.03 + 0.4 * n / d
    if quantity == "c_D (H -> infinity)":
        # the blockage extrapolated away; the (d/H)^2 extrapolation leaves of the solid blockage 0.56 (d/H)^3
        # n 0.56 / (w1 w2 (w1 + w2)) < 0.4 % from H = 4 d and 6 d on: 0.005
        return round(allowance + 0.005, 4), "0.03 (reference) + 0.4 n/d (radius +-0.2 cells) + 0.005 (the " \
            "solid blockage's (d/H)^3 left by the extrapolation)"
    # The band is centred on the blockage of the periodic array (validation/blockage.py): the stream past the
    # sphere is faster by eps = the images' doublets 0.56 (d/H)^3 + the wake blockage c_D S / (4 H^2), up to twice
    # that for a separated wake; the drag by (1 + eps)^n - 1 (Re 20, H = 4 d: +5.6 ... +10.1 %).
    bias = drag_band(sphere_array(1 / st["H_over_d"], schiller_naumann(re)), n)
    return widened(bias, allowance), "blockage (1 + eps)^n - 1 (eps: solid + wake, validation/blockage.py)" \
        " widened by 0.03 (reference) + 0.4 n/d (radius +-0.2 cells)"


def derived_runs(records):
    """Box-free estimates of c_D per series and d (pseudo-runs for the planner, scripts/plan/accuracy.py, and the
    report): where a d has runs at two or more widths, c_D extrapolated linearly in (d/H)^2 through the two widest
    to H -> infinity; at another d of the series with a run at one of those widths H/d, that run scaled by the
    same box factor c_inf / c_D(H) of the nearest d (in log d) that has its own widths, one of them that H/d (the
    blockage depends on d/H and, less, on d), marked `scaled_from`. The cost is that of the runs used."""
    out = []
    by = {}
    for r in records:
        if r["quantity"] == "c_D":
            by.setdefault(r["series"], []).append(r)
    for series, runs_ in by.items():
        by_d = {}
        for r in runs_:
            by_d.setdefault(r["settings"]["d"], {})[r["settings"]["H_over_d"]] = r
        ladders = {d: by_w for d, by_w in by_d.items() if len(by_w) >= 2}
        # each single-width d is scaled by the nearest ladder that shares its width
        source = {d_other: min((d for d in ladders if set(ladders[d]) & set(by_w_other)),
                               key=lambda d: abs(math.log(d / d_other)), default=None)
                  for d_other, by_w_other in by_d.items() if d_other not in ladders}
        for d, by_w in sorted(ladders.items()):
            (w1, r1), (w2, r2) = sorted(by_w.items())[-2:]
            c_inf = unbounded(w1, r1["value"], w2, r2["value"])
            out.append(_box_free_run(r2, c_inf, [r1, r2], {"H_over_d": "inf"}))
            for d_other in sorted(d_other for d_other, d_src in source.items() if d_src == d):
                by_w_other = by_d[d_other]
                w = sorted(set(by_w_other) & set(by_w))[-1]
                factor = c_inf / by_w[w]["value"]
                rr = by_w_other[w]
                used = [rr] + [q for q in (by_w[w], r1, r2) if q is not rr]
                out.append(_box_free_run(rr, rr["value"] * factor, list({q["name"]: q for q in used}.values()),
                                         {"H_over_d": "inf", "scaled_from": f"d = {d}, H = {w} d"}))
    return out


def _box_free_run(base, value, used, settings):
    name = base["name"].split("_H")[0] + "_Hinf" + base["name"].split("_H", 1)[1].partition("d")[2]
    return pseudo_run(base, value, used, name, base["series"], "c_D (H -> infinity)", settings)


def derived(records):
    out = []
    by = {}
    for r in records:
        by.setdefault(r["series"], []).append(r)
    for b in derived_runs(records):
        widths = ", ".join(f"{n}: {next(r['value'] for r in records if r['name'] == n):.4g}" for n in b["from_runs"])
        how = (f"scaled by the box factor of {b['settings']['scaled_from']}" if "scaled_from" in b["settings"]
               else "extrapolated to H -> infinity (linear in (d/H)^2 through the two widest)")
        out.append(f"{b['series']}, d = {b['settings']['d']} ({widths}): {how}: {b['value']:.4g}, "
                   f"{100 * b['error']:+.1f} % from Schiller-Naumann {b['reference']:.4g}")
    pos = [r for r in by.get("Re20", []) if r["name"] == "Re20_d8_H4d"] + by.get("Re20 position", [])
    if len(pos) > 1:  # the unshifted sphere (Re20_d8_H4d) and the shifted ones
        vals = [r["value"] for r in pos]
        spread = (max(vals) - min(vals)) / (sum(vals) / len(vals))
        out.append("Re20, d = 8, sphere shifted along the stream by " +
                   ", ".join(f"{r['settings']['x_offset']:g}" for r in pos) +
                   f" cells: c_D {min(vals):.4g} ... {max(vals):.4g}, spread {100 * spread:.2f} % of the mean "
                   "(thesis Table 5-3: 2 % at d = 18)")
    for v in VARIANTS:
        for r in by.get(f"Re20 {v}", []) + by.get(f"Re100 {v}", []):
            b = next((q for q in by.get(r["series"].split()[0], []) if q["settings"]["d"] == r["settings"]["d"]
                      and q["settings"]["H_over_d"] == r["settings"]["H_over_d"]), None)
            if b:
                out.append(f"{r['series']}, d = {r['settings']['d']}, H = {r['settings']['H_over_d']} d: "
                           f"c_D {r['value']:.4g}, "
                           f"{100 * (r['value'] / b['value'] - 1):+.2f} % against the default (trt, noble, B2) "
                           f"{b['value']:.4g}")
    return out


def evaluate(run, work):
    p = run["params"]
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        rows = thermo_rows(f.read(), 6)  # step, lbm steps, Mach, block-averaged Fx, Fy, Fz
    steps = [r[0] for r in rows]
    fx = [r[3] for r in rows]
    period = acoustic_period(run["size"][0])
    force, before, span = last_periods_mean(steps, fx, period)
    d_m, u = p["d"] * 1e-3, p["u"]  # SI: dx = 1 mm, 1 lattice velocity = 1 m/s
    cd = force / (0.5 * 1000.0 * u * u * math.pi * d_m ** 2 / 4)
    re = p["re"]
    ref = schiller_naumann(re)
    mf = mikhailov_freire(re)
    tail = [r for r in rows if r[0] > steps[-1] - span]
    extra = {"drift": f"{100 * (force / before - 1):+.3f} %",
             "vs M&F": f"{100 * (cd / mf - 1):+.1f} % ({mf:.4g})",
             "|F_y|/F_x": f"{max(abs(r[4]) for r in tail) / abs(force):.1e}",
             "max Mach": f"{max(r[2] for r in rows):.3f}",
             "averaged": f"{span / period:.0f} acoustic periods of {period:.0f} steps"}
    return [dict(quantity="c_D", value=cd, reference=ref, error=cd / ref - 1, extra=extra)]
