"""<results>/fluidised_bed_curve.png: per run, the pressure drop against the inlet velocity (ascending and descending
levels, the bed's buoyant weight per area, Kozeny-Carman for the packed bed at its voidage, Ergun's u_mf)
and the voidage of the bed's interior planes against the velocity with Richardson & Zaki's expansion (the whole
bed's, from its median height, dotted)."""

from validation.fluidised_bed import case as C
from validation.fluidised_bed.fluidisation import ergun_u_mf, kozeny_carman_gradient
from validation.harness.plots import save_figure


def _curve_runs(records):
    return [r for r in records if r["quantity"] == C.PLATEAU and "_levels" in r["extra"]]


def _onset(up):
    """The last ascending level before the first whose dP carries 0.8 of the weight (analysis.py's packed levels)."""
    onset = up[0]
    for x in up:
        if x["dpA_W"] >= 0.8:
            break
        onset = x
    return onset


def figure(records, out_dir):
    runs = _curve_runs(records)
    if not runs:
        return None
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    u_t, re_t = C.terminal()
    from validation.hindered_settling.hindrance import richardson_zaki_n
    n = richardson_zaki_n(re_t)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5))
    # one colour pair (up, down) and one line style of the references per run (column width)
    styles = [("C0", "C3", "-"), ("C2", "C1", "-."), ("C4", "C5", "--")]
    u_mfs, u_tops = [], []  # per run: Ergun's u_mf and the top velocity, for the one Richardson-Zaki curve
    for i, r in enumerate(runs):
        c_up, c_down, ls = styles[i % len(styles)]
        lv = r["extra"]["_levels"]
        w_a = lv[0]["dp"] / lv[0]["dpA_W"]  # the buoyant weight per area
        up = [x for x in lv if x["up"]]
        down = up[-1:] + [x for x in lv if not x["up"]]  # from the top level
        label = r["name"]
        ax.plot([x["u"] * 1e3 for x in up], [x["dp"] for x in up], "o-", color=c_up, label=f"{label}: U up")
        ax.plot([x["u"] * 1e3 for x in down], [x["dp"] for x in down], "s--", mfc="none", color=c_down,
                label=f"{label}: U down")
        bx.plot([x["u"] * 1e3 for x in up], [x["eps_in"] for x in up], "o-", color=c_up, label=f"{label}: U up")
        bx.plot([x["u"] * 1e3 for x in down], [x["eps_in"] for x in down], "s--", mfc="none", color=c_down,
                label=f"{label}: U down")
        bx.plot([x["u"] * 1e3 for x in up], [x["eps_bed"] for x in up], ":", color=c_up, alpha=0.6,
                label=f"{label}: U up, whole bed (height 2 (z50 - z_d))")
        onset = _onset(up)
        eps, h = onset["eps_bed"], 2 * (onset["z50"] - C.Z_D)
        umax = max(x["u"] for x in lv)
        us = [umax * i / 100 for i in range(101)]
        args = (eps, C.D, C.NU, C.RHO_F)
        ax.plot([u * 1e3 for u in us], [min(kozeny_carman_gradient(u, *args) * h, 2 * w_a) for u in us], "k",
                ls=ls, lw=1, label=f"{label}: Kozeny-Carman, eps {eps:.3f}, H {h * 1e3:.1f} mm")
        ax.axhline(w_a, color="g", ls=ls, lw=1.5, label=f"{label}: buoyant weight / area (reference)")
        u_mf = ergun_u_mf(eps, C.D, C.NU, C.RHO_F, C.RHO_P, C.G)
        ax.axvline(u_mf * 1e3, color="0.4", ls=ls, lw=0.8, label=f"{label}: Ergun u_mf {u_mf * 1e3:.3f} mm/s")
        ax.set_ylim(0, 1.3 * w_a)
        u_mfs.append(u_mf)
        u_tops.append(umax)
    u_lo, u_hi = 0.8 * min(u_mfs), max(u_tops)
    ue = [u_lo + (u_hi - u_lo) * i / 100 for i in range(101)]
    bx.plot([u * 1e3 for u in ue], [(u / u_t) ** (1 / n) for u in ue], "k-", lw=1,
            label=f"Richardson-Zaki U = u_t eps^n (n {n:.2f}, u_t {u_t * 1e3:.1f} mm/s)")
    ax.set_xlabel("inlet (superficial) velocity U [mm/s]")
    ax.set_ylabel("pressure drop over the column [Pa]")
    ax.set_title("pressure drop")
    ax.legend(fontsize=6.5, loc="lower right")
    bx.set_xlabel("inlet (superficial) velocity U [mm/s]")
    bx.set_ylabel("voidage of the bed's interior planes")
    bx.set_title("bed expansion")
    bx.legend(fontsize=6.5, loc="upper left")
    for a in (ax, bx):
        a.grid(alpha=0.3)
    return save_figure(fig, out_dir, "fluidised_bed_curve.png")
