"""One PNG per case, <results>/<case>.png: |error| of each series against its cost (cell updates, wall seconds),
with the target errors of the report's summary as lines. Recorded quantities (no reference) and checks (a balance
or a bound, not an accuracy) are not plotted."""
import os

TARGETS = [0.05, 0.02, 0.01]  # the target errors of the report's summary table


def plot_case(c, out_dir):
    """The PNG's path, or None when the case has no runs or matplotlib is missing."""
    if not c["runs"]:
        return None
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    by_q = {}
    for r in c["runs"]:
        if r["error"] is not None and not r.get("check"):
            by_q.setdefault(f"{r['series']}: {r['quantity']}", []).append(r)
    for label, runs in by_q.items():
        runs = sorted(runs, key=lambda r: r["cell_updates"])
        err = [max(abs(r["error"]), 1e-6) for r in runs]
        for ax, key in zip(axes, ("cell_updates", "wall_seconds")):
            ax.loglog([r[key] for r in runs], err, "o-", label=label)
            for r, e in zip(runs, err):  # which setting each point is
                ax.annotate(r["name"], (r[key], e), fontsize=6, xytext=(3, 3), textcoords="offset points")
    for ax, xl in zip(axes, ("cell updates (cells x steps)", "wall seconds")):
        for t in TARGETS:
            ax.axhline(t, color="grey", lw=0.6, ls=":")
        ax.set_xlabel(xl)
        ax.set_ylabel("|error|")
        ax.grid(True, which="both", lw=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"{c['case']}: error against cost")
    fig.tight_layout()
    png = os.path.join(out_dir, f"{c['case']}.png")
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png
