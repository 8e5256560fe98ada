"""Flow past a fixed circular cylinder (thesis 5.2), quasi-2D: one periodic cell thick, the cylinder a voxel disc.

The force is the momentum exchange on the solid voxels (lbm-run force_log), c_D = F_x / (1/2 rho0 u^2 d),
c_L = F_y / (1/2 rho0 u^2 d), per unit span (the lattice is one cell thick).

References (unbounded flow):
  Re = 20: c_D = 2.045, Re = 40: c_D = 1.522 (Dennis & Chang 1970, J. Fluid Mech. 42, steady Navier-Stokes;
           Tritton 1959, J. Fluid Mech. 6, measured 2.05 / 1.52 within a few per cent).
  Re = 100: mean c_D = 1.336 (Li et al. 2009 as quoted by the thesis; published values span 1.33-1.36),
           St = f d / u = 0.1645 (Williamson 1996, Annu. Rev. Fluid Mech. 28, St = -3.3265/Re + 0.1816 + 1.6e-4 Re).
The domain is periodic in y (a row of cylinders H apart): the blockage d/H raises c_D; each run records d/H and
the medium/full modes include a width study at fixed d.
"""
import os

import numpy as np

TITLE = "circular cylinder, quasi-2D, Re = 20, 40 (steady c_D) and 100 (mean c_D, Strouhal)"
DESCRIPTION = ("Voxel disc of diameter d cells in a one-cell-thick periodic layer; velocity inlet 10 d upstream, "
               "outflow 20 d downstream (Re 100: 8 d and 12 d), periodic sides H apart; TRT (Lambda = 3/16). Steady c_D: "
               "mean of the last quarter of the run (averages the acoustic ringing of the start). Re 100: mean c_D "
               "over whole shedding periods of the last 40 %, St from the period of the lift.")
REFERENCE = ("Dennis & Chang 1970 (c_D 2.045 at Re 20, 1.522 at Re 40); Li et al. 2009 (c_D 1.336 at Re 100); "
             "Williamson 1996 (St 0.1645 at Re 100)")
THESIS = {"Re20": "— (reference 2.09 quoted, no run)", "Re40": "— (reference 1.56 quoted, no run)",
          "Re100": "c_D 1.226 (8.2 % low) at d = 40, 2000 x 2000, tau 0.6"}
ADVICE = ("Resolution is not the limit at Re 20 (d = 8 and d = 16 agree to 0.2 %), the domain is: the periodic "
          "row at H = 16 d adds ~9 % to c_D, H = 32 d ~6 %; extrapolated in d/H the Re 20 c_D is within 3 % of "
          "Dennis & Chang. Choose d = 8-12 there and spend the cells on width (H >= 32 d). Re 100 needs d >= 12 "
          "for stability; its mean c_D is 8-10 % high, and each change moves it by only 1-2 points: inlet 8 d -> "
          "16 d upstream -1.8 (and St exact), d 12 -> 16 -1.0, H 16 d -> 32 d -1.1, Ma 0.14 -> 0.07 -0.8; the "
          "boundary layer (~d/sqrt(Re), 1.2 cells at d = 12) wants d >= 20-40: the --full ladder.")
REF = {"Re20": {"c_D": 2.045}, "Re40": {"c_D": 1.522}, "Re100": {"c_D": 1.336, "St": 0.1645}}

# (series, d, H/d[, overrides]) per mode; medium and full add a width study at fixed d, and at Re 100 the inlet
# distance (up: cells of d upstream) and the Mach number (u) as single-setting variants.
PLAN = {
    "quick": [("Re20", 8, 16), ("Re40", 8, 16), ("Re100", 12, 16)],
    "medium": [("Re20", 8, 16), ("Re20", 16, 16), ("Re20", 8, 32), ("Re40", 8, 16),
               ("Re100", 12, 16), ("Re100", 16, 16), ("Re100", 12, 32),
               ("Re100", 12, 16, {"up": 16}), ("Re100", 16, 16, {"u": 0.04})],
    "full": [(s, d, 32) for s in ("Re20", "Re40") for d in (10, 20, 40)] + [("Re100", d, 32) for d in (12, 20, 40)] +
            [("Re20", 20, w) for w in (16, 64)] + [("Re100", 20, w) for w in (16, 64)] +
            [("Re100", 20, 32, {"up": 16}), ("Re100", 20, 32, {"u": 0.04})],
}
# Re 100 needs d >= 12: the cell Reynolds number u dx / nu = Re / d must stay below ~10 for TRT near tau = 1/2
# (d = 8, tau 0.519, blew up once the wake reached the outflow, with TRT, TRT Lambda 1/4 and MRT alike).


def _params(series, d, width, over=None):
    over = over or {}
    re = float(series[2:])
    u = over.get("u", 0.05 if re < 100 else 0.08)  # Ma 0.09 / 0.14
    nu = u * d / re
    tau = 0.5 + 3 * nu
    up, down = (10, 20) if re < 100 else (8, 12)  # Re 100: shorter (cost, 2.5 x more steps per d/u at fixed tau)
    up = over.get("up", up)
    nx, ny = (up + down) * d, width * d
    t_conv = d / u  # convective time, steps
    steps = int((60 if re < 100 else 80) * t_conv) // 2 * 2  # Re 100: shedding by ~30 d/u from the offset disc
    # Re 100: the disc sits 0.3 cells off the symmetry line, so shedding starts from the voxel asymmetry, not
    # from round-off (which would take many more periods).
    cy = ny / 2 + (0.3 if re >= 100 else 0.0)
    return dict(nx=nx, ny=ny, d=d, width=width, up=up, blockage=f"{1 / width:.4f}", re=re, collision="trt",
                tau=f"{tau:.6f}", u=u, cx=up * d, cy=cy, radius=d / 2, steps=steps, diag=steps // 10,
                log_every=2 if re >= 100 else 10)


def runs(mode):
    out = []
    for series, d, width, *rest in PLAN[mode]:
        over = rest[0] if rest else {}
        p = _params(series, d, width, over)
        suffix = "".join(f"_{k}{v}" for k, v in over.items())
        out.append(dict(name=f"{series}_d{d}_H{width}d{suffix}", series=series, template="cylinder.scene.in", params=p,
                        size=(p["nx"], p["ny"], 1), ranks=1,  # quasi-2D: 1 rank ran 2-3 x faster than 2 here
                        settings=dict(Re=int(p["re"]), d=d, H_over_d=width, upstream_d=p["up"], tau=p["tau"],
                                      u=p["u"])))
    return out


def tolerance(run, mode, quantity):
    d, width = run["settings"]["d"], run["settings"]["H_over_d"]
    # Two allowances added. The periodic row H apart raises c_D by ~ 2 d/H at these Re (measured, --medium: Re 20,
    # d = 8: +9.6 % at H = 16 d, +6.1 % at H = 32 d; confinement decays slowly at low Re), allowed as 2.5 d/H. The
    # voxel disc's effective diameter is uncertain by a fraction of a cell, allowed as 0.3/d (Re 20 at H = 16 d:
    # d = 8 and d = 16 agree to 0.2 %). The period (St) is about half as sensitive to both.
    if quantity == "St":
        return round(0.15 / d + 1.25 / width, 4), "St: 0.15/d (staircase) + 1.25 d/H (blockage)"
    return round(0.3 / d + 2.5 / width, 4), "c_D: 0.3/d (staircase disc) + 2.5 d/H (blockage of the periodic row)"


def derived(records):
    """Domain-size extrapolation: where a series has two widths at the same d, c_D(H) = c_inf + k d/H fitted
    through both (the confinement of a low-Re wake decays about as d/H, see the tolerance), against the reference."""
    out = []
    for series in REF:
        for q in REF[series]:
            runs = [r for r in records if r["series"] == series and r["quantity"] == q]
            by_d = {}
            for r in runs:
                by_d.setdefault(r["settings"]["d"], {})[r["settings"]["H_over_d"]] = r["value"]
            for d, by_w in sorted(by_d.items()):
                if len(by_w) < 2:
                    continue
                (w1, v1), (w2, v2) = sorted(by_w.items())[-2:]
                c_inf = (v2 * w2 - v1 * w1) / (w2 - w1)  # linear in 1/H through both points
                ref = REF[series][q]
                out.append(f"{series} {q}, d = {d}: H = {w1} d gives {v1:.4g}, H = {w2} d gives {v2:.4g}; "
                           f"extrapolated to H -> infinity (linear in d/H): {c_inf:.4g}, "
                           f"{100 * (c_inf / ref - 1):+.1f} % from the reference {ref}")
    return out


def _forces(work):
    data = np.loadtxt(os.path.join(work, "forces.txt"), comments="#")
    return data[:, 0], data[:, 1], data[:, 2]


def evaluate(run, work):
    p = run["params"]
    t, fx, fy = _forces(work)
    q = 0.5 * 1.0 * p["u"] ** 2 * p["d"]  # dynamic pressure times frontal length, per unit span
    cd, cl = fx / q, fy / q
    extra = {"d/H": p["blockage"]}
    series = run["series"]
    if series != "Re100":
        n = len(t)
        last, prev = cd[3 * n // 4:], cd[n // 2:3 * n // 4]
        value = last.mean()
        extra["drift last quarters"] = f"{100 * (value / prev.mean() - 1):+.3f} %"
        extra["max |c_L|"] = f"{np.abs(cl[3 * n // 4:]).max():.2e}"
        ref = REF[series]["c_D"]
        return [dict(quantity="c_D", value=float(value), reference=ref, error=float(value / ref - 1), extra=extra)]
    n = len(t)
    tail = slice(int(0.6 * n), n)
    tt, ll, dd = t[tail], cl[tail], cd[tail]
    up = np.where((ll[:-1] < 0) & (ll[1:] >= 0))[0]
    if len(up) < 3:
        extra["shedding"] = "not established"
        return [dict(quantity="c_D", value=float(dd.mean()), reference=REF[series]["c_D"],
                     error=float(dd.mean() / REF[series]["c_D"] - 1), extra=extra),
                dict(quantity="St", value=0.0, reference=REF[series]["St"], error=-1.0, extra=extra)]
    # Upward zero crossings, linearly interpolated: the period and whole periods for the mean drag.
    tc = tt[up] - ll[up] * (tt[up + 1] - tt[up]) / (ll[up + 1] - ll[up])
    period = (tc[-1] - tc[0]) / (len(tc) - 1)
    st = p["d"] / (period * p["u"])
    whole = (tt >= tc[0]) & (tt < tc[-1])
    value = dd[whole].mean()
    ref = REF[series]["c_D"]
    extra["c_L amplitude"] = f"{0.5 * (ll[whole].max() - ll[whole].min()):.3f}"
    extra["periods averaged"] = len(tc) - 1
    return [dict(quantity="c_D", value=float(value), reference=ref, error=float(value / ref - 1), extra=extra),
            dict(quantity="St", value=float(st), reference=REF[series]["St"],
                 error=float(st / REF[series]["St"] - 1), extra=extra)]
