"""One PNG per case, <results>/<case>.png: |error| of each series against its cost (cell updates, wall seconds),
with the target errors of the report's summary as lines. Recorded quantities (no reference) and checks (a balance
or a bound, not an accuracy) are not plotted."""
import os

TARGETS = [0.05, 0.02, 0.01]  # the target errors of the report's summary table


def save_figure(fig, out_dir, name, rect=None):
    """Lays fig out (within rect, when given), writes it to out_dir/name at 110 dpi, closes it; returns the path."""
    import matplotlib.pyplot as plt
    fig.tight_layout(**({"rect": rect} if rect else {}))
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_case(c, out_dir, split_by=()):
    """The PNG's path, or None when the case has no runs or matplotlib is missing. split_by: settings (a case's
    PLOT_SPLIT) that part a series into lines, so that a line follows one study axis (e.g. the resolution at one
    box width) instead of zig-zagging through two."""
    if not c["runs"]:
        return None
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    from matplotlib.ticker import NullFormatter
    by_q = {}
    for r in c["runs"]:
        if r["error"] is not None and not r.get("check"):
            part = "".join(f" {k} {r['settings'][k]}" for k in split_by if k in r["settings"])
            by_q.setdefault(f"{r['series']}{part}: {r['quantity']}", []).append(r)
    # One colour and marker per series (20 colours x 5 markers), the legend beside the axes, and each series
    # numbered at its cheapest point instead of every point named: names overlap where runs cost about the same.
    colours, markers = plt.get_cmap("tab20").colors, "osD^v"
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.2 + 0.12 * max(0, len(by_q) - 12)))
    for k, (label, runs) in enumerate(by_q.items(), start=1):
        runs = sorted(runs, key=lambda r: r["cell_updates"])
        err = [max(abs(r["error"]), 1e-6) for r in runs]
        style = dict(color=colours[(k - 1) % 20], marker=markers[(k - 1) // 20 % 5], ms=5)
        for ax, key in zip(axes, ("cell_updates", "wall_seconds")):
            ax.loglog([r[key] for r in runs], err, "-", label=f"{k}  {label}", **style)
            ax.annotate(str(k), (runs[0][key], err[0]), fontsize=7, xytext=(-4, 4), textcoords="offset points",
                        ha="right", color=style["color"])
    for ax, xl in zip(axes, ("cell updates (cells x steps)", "wall seconds")):
        for t in TARGETS:
            ax.axhline(t, color="grey", lw=0.6, ls=":")
        ax.set_xlabel(xl)
        ax.set_ylabel("|error|")
        ax.xaxis.set_minor_formatter(NullFormatter())  # minor tick labels of a log axis overlap
        ax.grid(True, which="both", lw=0.3)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="center left", bbox_to_anchor=(0.78, 0.5), fontsize=7,
               frameon=False)
    fig.suptitle(f"{c['case']}: error against cost")
    return save_figure(fig, out_dir, f"{c['case']}.png", rect=(0, 0, 0.78, 1))
