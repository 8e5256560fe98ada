"""How much of the wall central walls place at halfway instead of on the surface, from the geometry alone.

`mem_walls central` interpolates between the link's fluid cell x and the next one, x - c_i; where the wall is
nearer than halfway (q < 0.5) and x - c_i is not fluid (a gap of about a cell between two spheres) it falls back
to halfway bounce-back, the wall 0.5 - q cells too far from x (lbm/src/coupling/mem/mem_coupling.cpp). For the
random arrays of validation/random_arrays (the same arrangements, at d = 8 and scaled to ~12 cells) this prints
the share of the links' weight w_i that falls back, and the mean displacement 0.5 - q there.

    python3 -m validation.random_arrays.fallback_links [--seeds 11 12 13]
"""
import argparse

import numpy as np

from validation.hindered_settling.placement import sphere_count
from validation.random_arrays import case

# D3Q19 velocities and weights, in the library's order (lbm/core/d3q19.h)
C = np.array([[0, 0, 0], [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1], [1, 1, 0],
              [-1, -1, 0], [1, -1, 0], [-1, 1, 0], [1, 0, 1], [-1, 0, -1], [1, 0, -1], [-1, 0, 1], [0, 1, 1],
              [0, -1, -1], [0, 1, -1], [0, -1, 1]])
W = np.array([1 / 3] + [1 / 18] * 6 + [1 / 36] * 12)


def fallback(phi, seed, resolution):
    """(share of the link weight that falls back to halfway, mean 0.5 - q of those links) for one arrangement."""
    L8 = case._box(phi)
    n = sphere_count(phi, case.D_CELLS, L8)
    L = case._box(phi, resolution) if resolution != case.D_CELLS else L8
    scale = L / L8
    radius = case.D_CELLS / 2 * scale
    centres = np.array(case._arrangement(phi, n, L8, seed)) * scale
    g = np.arange(L) + 0.5
    points = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1)
    owner = -np.ones((L, L, L), int)  # a cell centre inside a sphere goes to the first (as MemCoupling::map)
    for k, c in enumerate(centres):
        d = (points - c + L / 2) % L - L / 2
        owner[((d ** 2).sum(-1) < radius ** 2) & (owner < 0)] = k
    fluid = owner < 0
    total = moved = 0.0
    shifts = []
    for i in range(1, 19):
        c = C[i]
        solid_ahead = np.roll(owner, shift=tuple(-c), axis=(0, 1, 2))  # owner of x + c_i
        fluid_behind = np.roll(fluid, shift=tuple(c), axis=(0, 1, 2))  # x - c_i fluid
        x = np.argwhere(fluid & (solid_ahead >= 0))
        d = (points[tuple(x.T)] - centres[solid_ahead[tuple(x.T)]] + L / 2) % L - L / 2
        dc, dd = d @ c, (d ** 2).sum(-1)
        q = np.clip((-dc - np.sqrt(np.maximum(0, dc * dc - (c @ c) * (dd - radius ** 2)))) / (c @ c), 0, 1)
        back = (q < 0.5) & ~fluid_behind[tuple(x.T)]
        total += W[i] * len(q)
        moved += W[i] * back.sum()
        shifts.extend(0.5 - q[back])
    return moved / total, float(np.mean(shifts)) if shifts else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, nargs="+", default=list(case.SEEDS))
    a = ap.parse_args()
    print("| phi | d | halfway fallback, share of the link weight | its mean 0.5 - q [cells] |")
    print("| --- | --- | --- | --- |")
    for phi in (0.4, 0.5, 0.6):
        for resolution in (8, 12):
            r = np.array([fallback(phi, s, resolution) for s in a.seeds])
            print(f"| {phi} | {resolution} | {r[:, 0].mean():.3f} | {r[:, 1].mean():.3f} |")


if __name__ == "__main__":
    main()
