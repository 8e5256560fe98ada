#!/usr/bin/env python3
"""Pressure drop against inlet velocity of the fluidised-bed demo (in.fluidised_bed):

    python3 inputs/fluidised_bed/plot_dp.py out/fluidised_bed/log.liggghts out/fluidised_bed/dp_vs_u.png

reads the lines "fluidised_bed level i: U ... m/s, dP ... Pa, median bed height ... m" of the log and the fix's
"bed load" line (the bed's buoyant weight per area, the pressure drop of a fluidised bed) and draws dP(U), the
levels in order (up, then down), with the buoyant weight per area as the reference line."""
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(log, png):
    text = open(log).read()
    levels = [(float(u), float(dp)) for u, dp in
              re.findall(r"fluidised_bed level \d+: U (\S+) m/s, dP (\S+) Pa", text)]
    load = re.search(r"bed load .*?: ([0-9.eE+-]+) Pa", text)
    if not levels:
        sys.exit(f"no 'fluidised_bed level' lines in {log}")
    turn = max(range(len(levels)), key=lambda k: levels[k][0])
    fig, ax = plt.subplots(figsize=(6, 4.2))
    up, down = levels[:turn + 1], levels[turn:]
    ax.plot([u * 1e3 for u, _ in up], [dp for _, dp in up], "o-", label="velocity stepped up")
    ax.plot([u * 1e3 for u, _ in down], [dp for _, dp in down], "s--", mfc="none", label="velocity stepped down")
    if load:
        ax.axhline(float(load.group(1)), color="g", label="buoyant weight / area (fluidised bed)")
    ax.set_xlabel("inlet (superficial) velocity U [mm/s]")
    ax.set_ylabel("pressure drop over the column [Pa]")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    for u, dp in levels:
        print(f"U {u:g} m/s  dP {dp:.4g} Pa")
    print(f"wrote {png}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
