"""Helpers shared by the validation cases' evaluate(), derived() and derived_runs() (the thermo rows of a
liggghts-lbm log are read by validation/liggghts_log.py):

  acoustic_period     the period of a channel's slowest acoustic mode (velocity inlet, pressure outlet)
  last_periods_mean   block averages averaged over whole periods of the last fifth of a run (and the span before)
  unbounded           a quantity extrapolated to an unbounded box from two box widths
  pseudo_run          a derived result in the form of a run record (a case's derived_runs())
"""
import math


def acoustic_period(lx):
    """Steps of the slowest acoustic mode of the channel, a quarter wave between the velocity inlet (a velocity node)
    and the pressure outlet (a pressure node): T = 4 L / c_s, c_s = 1/sqrt(3). The start from rest excites it with
    the full inlet velocity, and it decays only slowly (an e-fold in ~5 periods at Re 20, d = 8: measured)."""
    return 4.0 * lx * math.sqrt(3.0)


def window_mean(steps, values, start, end):
    """Mean of the values (block averages, each over the output interval ending at its step) in (start, end]."""
    sel = [v for s, v in zip(steps, values) if start < s <= end]
    return sum(sel) / len(sel)


def last_periods_mean(steps, values, period):
    """(mean, mean before, span): the block averages averaged over as many whole periods as fit in the last fifth
    of the run, which cancels the acoustic mode's ringing, and over the same span just before (for the drift)."""
    end = steps[-1]
    span = max(1, int(0.2 * end / period)) * period
    return window_mean(steps, values, end - span, end), window_mean(steps, values, end - 2 * span, end - span), span


def unbounded(w1, v1, w2, v2):
    """The value at H -> infinity of a quantity measured at widths H/d = w1 < w2 (values v1, v2), extrapolated
    linearly in (d/H)^2 (the blockage of a periodic array / a column: Hasimoto-like leading order at finite Re)."""
    return (v2 * w2 ** 2 - v1 * w1 ** 2) / (w2 ** 2 - w1 ** 2)


def pseudo_run(base, value, used, name, series, quantity, settings):
    """A derived record in the form of a run (the summary table and scripts/lbm-plan read it as one): base's
    settings updated by `settings`, its reference, the error of `value`, and the cost of the runs `used`."""
    return {"name": name, "series": series, "quantity": quantity, "settings": {**base["settings"], **settings},
            "value": value, "reference": base["reference"], "error": value / base["reference"] - 1,
            "cell_updates": sum(r["cell_updates"] for r in used),
            "wall_seconds": round(sum(r["wall_seconds"] for r in used), 2), "ranks": base["ranks"],
            "from_runs": [r["name"] for r in used]}


def parity_row_interval(steps):
    """Steps between the thermo rows (and the fix's diagnostics) of a run of `steps` steps read by
    parity_averaged_flow: about a twentieth of the run, odd, so that successive rows alternate between even and
    odd steps."""
    return steps // 20 // 2 * 2 + 1


def steady_mean(values):
    """The mean of the last fifth of a series, and its drift: that mean over the mean of the fifth before, - 1."""
    m = len(values)
    last = sum(values[4 * m // 5:]) / len(values[4 * m // 5:])
    before = values[3 * m // 5:4 * m // 5]
    return last, last / (sum(before) / len(before)) - 1


def parity_averaged_flow(rows, every, mass):
    """Superficial velocity U per thermo row pair of a body-force-driven run whose thermo rows are (step, lbm steps,
    Mach, drag, fluid momentum) every `every` (odd) steps: the fluid momentum over `mass` (rho V_box), averaged
    over two successive rows; and the drag, averaged over the last two rows.

    The momentum sums rho u = j + F/2 over the cells it counts. MEM counts the fluid cells, and there that sum is
    the mass flux through the lattice planes. PSM counts every cell, and a covered cell's collision adds less than
    F (it is blended with the solid operator), so the sum is high by F/2 per cell after an even step and low by
    F/2 after an odd one (the AA pattern's swapped state holds the post-collision values): relative to U that is
    nu / (2 k) in lattice units, +49 % of Kozeny-Carman's k at eps 0.446, d = 8, tau 0.8 in the packed bed. The
    bounce_back operator's covered cells also swing between two states, step by step (the drag with them). Rows
    at alternating parity, averaged in pairs, cancel both.
    """
    fresh = [r for r in rows if int(round(r[0])) % every == 0]  # the last row of the run repeats the one before
    U = [r[4] / mass for r in fresh]
    n = len(fresh) // 2 * 2
    first = len(fresh) - n
    return ([0.5 * (U[i] + U[i + 1]) for i in range(first, len(fresh), 2)],
            0.5 * (fresh[-1][3] + fresh[-2][3]))
