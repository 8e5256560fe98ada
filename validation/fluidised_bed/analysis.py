"""The measurements of a fluidised-bed run (case.py's evaluate()): per velocity level the time averages over its last
WINDOW LBM steps, from the thermo block means (dP entry 15, median bed height entry 16, hydrodynamic force entry 6,
the spheres' mean v_z, the bottom layer's mean height) and from the level's profile (pressure gradient and voidage
of the bed's interior planes); then the quantities of the case from the levels."""
import csv
import math
import os
import statistics

import h5py
import numpy as np
from validation.liggghts_log import thermo_rows

from validation.fluidised_bed import case as C
from validation.fluidised_bed.fluidisation import (ergun_gradient, ergun_u_mf, kozeny_carman_gradient,
                                                   richardson_zaki_voidage, wen_yu_u_mf)
from validation.hindered_settling.hindrance import richardson_zaki_n, yin_koch_fit

# dP A / W below which the ascending levels before the first above it are packed (the Darcy fit); U / u_mf (where
# that fit meets the weight) from which a level, up or down, is fluidised (the plateau)
PACKED, FLUIDISED = 0.8, 1.2


def _profile_means(path, first, last):
    """Per bin (lo, hi): the mean pressure and solid fraction over the profile rows with first < step <= last."""
    sums = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            if first < int(row["step"]) <= last:
                key = (float(row["lo [m]"]), float(row["hi [m]"]))
                s = sums.setdefault(key, [0.0, 0.0, 0])
                s[0] += float(row["pressure [Pa]"])
                s[1] += float(row["solid fraction"])
                s[2] += 1
    if not sums:
        raise ValueError(f"no profile rows in {path} between steps {first} and {last}")
    return [(lo, hi, p / n, sf / n) for (lo, hi), (p, sf, n) in sorted(sums.items())]


def _interior(bins, z_lo, z_hi):
    """(G, eps): the least-squares pressure gradient -dp/dz and the voidage of the bins whose centres lie in
    [z_lo, z_hi]."""
    pts = [((lo + hi) / 2, p, sf) for lo, hi, p, sf in bins if z_lo <= (lo + hi) / 2 <= z_hi]
    if len(pts) < 3:
        raise ValueError(f"only {len(pts)} profile planes inside the bed between {z_lo} and {z_hi} m")
    zm = statistics.fmean(z for z, _, _ in pts)
    pm = statistics.fmean(p for _, p, _ in pts)
    slope = sum((z - zm) * (p - pm) for z, p, _ in pts) / sum((z - zm) ** 2 for z, _, _ in pts)
    return -slope, 1 - statistics.fmean(sf for _, _, sf in pts)


def channel_ratio(checkpoint, z_lo, z_hi):
    """The fastest vertical column's mean u_z over the bed's interior planes [z_lo, z_hi) (cells), over the mean of
    all columns: ~1-2 in a homogeneous bed, large when the flow bypasses the bed through a channel. From the level's
    restart checkpoint (the populations of the AA pattern's stored state, directions swapped on odd steps: the ratio
    to the mean is the same either way)."""
    with h5py.File(checkpoint, "r") as h5:
        f = np.asarray(h5["populations"][:, z_lo:z_hi])
    cz = np.array([0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 1, -1, -1, 1, 1, -1, -1, 1])  # lbm/core/d3q19.h
    column = (np.tensordot(cz, f, 1) / f.sum(0)).mean(axis=0)
    return float(column.max() / column.mean()) if column.mean() > 0 else float(column.min() / column.mean())


def levels(run, work):
    """One dict per level: u, dP, its block scatter and drift, z50, eps_bed, G and eps of the interior, F/W, the
    bottom layer's mean height."""
    p = run["params"]
    with open(os.path.join(work, "liggghts-lbm.log")) as f:
        rows = thermo_rows(f.read(), 9)  # step, lbm steps + 1, Mach, dP, z50, F_z, <v_z>, z_bottom, inlet flow
    count, area, window = p["count"], p["area"], p["window"]
    weight = count * (p["rho_p"] - C.RHO_F) * C.volume() * p["g_level"]
    out, end = [], 0
    for k, (u, steps) in enumerate(p["levels_exact"], start=1):
        start, end = end, end + steps
        # a run's first row (its set-up) has no block mean yet: all zeros, z50 too
        win = [r for r in rows if end + 1 - window < r[1] <= end + 1 and r[4] > 0]
        if len(win) < 4:
            raise ValueError(f"level {k}: only {len(win)} block means in its window")
        dp = [r[3] for r in win]
        half = len(dp) // 2
        z50 = statistics.fmean(r[4] for r in win)
        height = 2 * (z50 - C.Z_D)
        eps_bed = 1 - count * C.volume() / (area * height)
        top = C.Z_D + height
        bins = _profile_means(os.path.join(work, f"profile_{k}.csv"), end - window, end)
        grad, eps_in = _interior(bins, C.Z_D + C.D, top - C.D)
        channel = channel_ratio(os.path.join(work, f"level{k}.rst.lbm.h5"), round((C.Z_D + C.D) / C.DX),
                                round((top - C.D) / C.DX))
        out.append(dict(level=k, u=u, dp=statistics.fmean(dp), dp_sem=statistics.stdev(dp) / math.sqrt(len(dp)),
                        drift=(statistics.fmean(dp[half:]) - statistics.fmean(dp[:half])) / statistics.fmean(dp),
                        dpA_W=statistics.fmean(dp) * area / weight, z50=z50, eps_bed=eps_bed,
                        z50_drift=win[-1][4] - win[0][4], grad=grad, eps_in=eps_in, channel=channel,
                        force_W=statistics.fmean(r[5] for r in win) / weight,
                        z_bottom=statistics.fmean(r[7] for r in win), up=k <= _turn(p["levels_exact"]),
                        mach=max(r[2] for r in rows if start + 1 < r[1] <= end + 1),
                        z_bottom_start=rows[1][7] if k == 1 else None))
    return out, weight


def _turn(levels_exact):
    """The number of the level with the highest velocity (the last ascending one)."""
    us = [u for u, _ in levels_exact]
    return us.index(max(us)) + 1


def evaluate_bed(run, work):
    lv, weight = levels(run, work)
    area = run["params"]["area"]
    nu, rho, d = C.NU, C.RHO_F, C.D
    up_packed = []  # the ascending levels before the first whose dP carries most of the weight
    for x in lv:
        if not x["up"] or x["dpA_W"] >= PACKED:
            break
        up_packed.append(x)
    if not up_packed:
        raise ValueError("no ascending packed level (dP A / W < 0.8)")
    slope = sum(x["u"] * x["dp"] for x in up_packed) / sum(x["u"] ** 2 for x in up_packed)  # Darcy, through 0
    u_mf_w = weight / area / slope
    fluid = [x for x in lv if x["u"] >= FLUIDISED * u_mf_w]
    if not fluid:
        raise ValueError("no fluidised level (U >= 1.2 u_mf)")
    plateau = statistics.fmean(x["dp"] for x in fluid)
    u_mf = u_mf_w  # as Ergun's: where the packed bed's dP reaches the buoyant weight per area
    onset = up_packed[-1]
    eps_mf = onset["eps_bed"]
    u_t, re_t = C.terminal()
    table = [{k: (round(v, 7) if isinstance(v, float) else v) for k, v in x.items() if v is not None} for x in lv]
    notes = {"levels fluidised": ", ".join(f"{x['u']:g}" for x in fluid),
             "per level": "; ".join(f"U {x['u']:g} dP A/W {x['dpA_W']:.4f} channel {x['channel']:.1f}" for x in fluid),
             "drift": f"{max(abs(x['drift']) for x in fluid):.4f} (largest, second half of a window over its first)",
             "_levels": table}
    results = [dict(quantity=C.PLATEAU, value=plateau * area / weight, reference=1.0,
                    error=plateau * area / weight - 1, extra=notes),
               dict(quantity=C.FORCE, value=statistics.fmean(x["force_W"] for x in fluid), reference=1.0,
                    error=statistics.fmean(x["force_W"] for x in fluid) - 1, check=True,
                    extra={"per level": ", ".join(f"{x['force_W']:.4f}" for x in fluid)})]
    k_sim = statistics.fmean(rho * nu * x["u"] / x["grad"] for x in up_packed)
    eps_in = statistics.fmean(x["eps_in"] for x in up_packed)
    k_kc = rho * nu / kozeny_carman_gradient(1.0, eps_in, d, nu, rho)
    k_er = rho * nu * up_packed[0]["u"] / ergun_gradient(up_packed[0]["u"], eps_in, d, nu, rho)
    results.append(dict(quantity=C.PERMEABILITY, value=k_sim, reference=k_kc, error=k_sim / k_kc - 1, extra={
        "eps (interior planes)": f"{eps_in:.4f}", "levels": ", ".join(f"{x['u']:g}" for x in up_packed),
        "per level k / k_KC": ", ".join(f"{rho * nu * x['u'] / x['grad'] / k_kc:.4f}" for x in up_packed),
        "Ergun": f"k / k_Ergun {k_sim / k_er:.4f}", "Re": f"{up_packed[-1]['u'] * d / nu:.3f}"}))
    ref = ergun_u_mf(eps_mf, d, nu, rho, C.RHO_P, C.G)
    results.append(dict(quantity=C.U_MF, value=u_mf, reference=ref, error=u_mf / ref - 1, extra={
        "eps_mf (bed)": f"{eps_mf:.4f}", "Darcy slope": f"{slope:.5g} Pa s/m",
        "at the measured plateau": f"{plateau / slope:.5g} m/s (plateau {plateau:.5g} Pa)",
        "Re_mf": f"{u_mf * d / nu:.3f}",
        "Ergun at the interior eps": f"{ergun_u_mf(onset['eps_in'], d, nu, rho, C.RHO_P, C.G):.5g} m/s",
        "Wen-Yu": f"{wen_yu_u_mf(d, nu, rho, C.RHO_P, C.G):.5g} m/s"}))
    # Richardson & Zaki's form U = u_t eps^n is that of a homogeneous suspension: its voidage is the interior
    # planes' (from one diameter above the distributor to one below the top), not the whole bed's from its height,
    # which also counts the diffuse free surface and any gap below a lifted plug (recorded beside it)
    for x in lv:
        if x["up"] and x in fluid:
            eps_rz = richardson_zaki_voidage(x["u"], u_t, re_t)
            k_yk, n_yk = yin_koch_fit(re_t)
            eps_yk = (x["u"] / (k_yk * u_t)) ** (1 / n_yk)
            results.append(dict(quantity=f"{C.VOIDAGE}{x['u']:g}", value=x["eps_in"], reference=eps_rz,
                                error=x["eps_in"] / eps_rz - 1, extra={
                                    "U/u_mf": f"{x['u'] / u_mf:.2f}", "z50 drift": f"{x['z50_drift'] * 1e3:+.2f} mm "
                                    "over the window",
                                    "eps (whole bed, height from the median)": f"{x['eps_bed']:.4f} "
                                    f"({100 * (x['eps_bed'] / eps_rz - 1):+.1f} % from RZ)",
                                    "RZ": f"u_t {u_t:.5g} m/s, Re_t {re_t:.3g}, n {richardson_zaki_n(re_t):.3f}",
                                    "Yin & Koch": f"U = {k_yk:.3f} u_t eps^{n_yk:.2f}: eps {eps_yk:.4f} (ours "
                                    f"{100 * (x['eps_in'] / eps_yk - 1):+.1f} %)",
                                    "channel": f"{x['channel']:.1f}"}))
    down = {x["u"]: x for x in lv if not x["up"] and x["u"] < u_mf}
    pairs = [(x, down[x["u"]]) for x in up_packed if x["u"] in down]
    if pairs:
        ratio = statistics.fmean(b["dp"] / a["dp"] for a, b in pairs)
        results.append(dict(quantity="hysteresis dP_down / dP_up (packed)", value=ratio, reference=None, error=None,
                            extra={"U": ", ".join(f"{a['u']:g}" for a, _ in pairs),
                                   "eps_bed up / down": ", ".join(f"{a['eps_bed']:.4f}/{b['eps_bed']:.4f}"
                                                                  for a, b in pairs)}))
    z0 = lv[0]["z_bottom_start"]
    rise = max(x["z_bottom"] - z0 for x in lv) / d
    results.append(dict(quantity="bottom layer rise / d", value=rise, reference=None, error=None, extra={
        "per level": ", ".join(f"{(x['z_bottom'] - z0) / d:.3f}" for x in lv)}))
    return results
