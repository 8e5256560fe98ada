"""Cost model: the covered-cell count against a direct count, the rank grid, the calibration point."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", ".."))
from plan import cost  # noqa: E402


def counted_covered_cells(d, n, rng):
    """Cells with at least one of n^3 sub-cell points inside a sphere of diameter d at a random offset."""
    r = d / 2
    centre = rng.uniform(-0.5, 0.5, 3)
    span = int(math.ceil(r)) + 2
    ax = np.arange(-span, span + 1)
    cx, cy, cz = np.meshgrid(ax, ax, ax, indexing="ij")
    sub = (np.arange(n) + 0.5) / n - 0.5
    covered = np.zeros(cx.shape, bool)
    for sx in sub:
        for sy in sub:
            for sz in sub:
                covered |= (cx + sx - centre[0]) ** 2 + (cy + sy - centre[1]) ** 2 + (cz + sz - centre[2]) ** 2 < r * r
    return covered.sum()


@pytest.mark.parametrize("d", [6, 8, 12])
def test_covered_cells_per_sphere(d):
    rng = np.random.default_rng(d)
    mean = np.mean([counted_covered_cells(d, 8, rng) for _ in range(30)])
    # the Steiner estimate is the mean over positions (single positions scatter by ~2 %; the mean of 30 by ~0.4 %)
    assert cost.covered_cells_per_sphere(d, 8) == pytest.approx(mean, rel=0.01)


def test_rank_grid_splits_the_long_axis():
    assert cost.best_procs((40, 40, 120), 2) == (1, 1, 2)
    assert cost.best_procs((96, 96, 96), 4) in {(1, 2, 2), (2, 1, 2), (2, 2, 1)}
    assert math.prod(cost.best_procs((50, 70, 90), 12)) == 12


def test_model_reproduces_the_benchmarks_it_was_measured_on():
    t = cost.load_throughput()
    for c in t["coupled"]:
        # the calibration uses the benchmark's own particle-free rate; the model's fluid rate is the pure sweep. The
        # split into covered cells and particles is a least-squares fit over the scenes, one rate per covered cell
        # for all. A bed costs less per covered cell than the suspension: with psm its spheres barely move and its
        # mapping reuses the cell cache (94-98 against 129-150 core-ns per covered cell, 2026-12-24 23:01 UTC); with
        # mem its solid cells have fewer fluid links, the spheres nearly touching (links and mapping 209-247 against
        # 281-329 ns). So the fit over-predicts the bed, by up to 22 % (psm, 2 ranks), and under-predicts the
        # suspension by up to 13 %: over-predicting is the safe side of a plan, under-predicting is bounded tighter
        rf = c["mlups_without_particles"] * 1e6
        _, rc, rp, _ = cost.rates(t, c["ranks"], method=c.get("method", "psm"))
        seconds = cost.wall_seconds(c["cells"], c["covered_cells"], c.get("particles", 0), 100, rf, rc, rp)
        measured = 100 * c["cells"] / (c["mlups_with_particles"] * 1e6)
        assert -0.25 < seconds / measured - 1 < 0.35, (c["scene"], c["method"], c["ranks"], seconds / measured)


def _scene(cells, covered, particles, per_cell, per_covered, per_particle, ranks=1, method="psm"):
    """A coupled benchmark entry whose extra time is exactly covered * per_covered + particles * per_particle."""
    without = 1 / per_cell
    extra = covered * per_covered + particles * per_particle
    return dict(ranks=ranks, method=method, cells=cells, covered_cells=covered, particles=particles,
                mlups_without_particles=without / 1e6, mlups_with_particles=cells / (cells / without + extra) / 1e6)


def test_split_recovers_the_cost_per_covered_cell_and_per_particle():
    scenes = [_scene(884736, 419062, 1000, 2e-8, 9e-8, 4e-5), _scene(512000, 408000, 1000, 2e-8, 9e-8, 4e-5),
              _scene(2299968, 1500000, 10648, 2e-8, 9e-8, 4e-5)]
    c, p = cost.coupled_split(scenes)
    assert c == pytest.approx(9e-8, rel=1e-9) and p == pytest.approx(4e-5, rel=1e-9)
    # one scene alone cannot tell the two apart: all of it on the covered cells, nothing lost
    c1, p1 = cost.coupled_split(scenes[:1])
    assert p1 == 0 and c1 * 419062 == pytest.approx(9e-8 * 419062 + 4e-5 * 1000, rel=1e-9)


def test_rates_per_method_and_fallback():
    t = dict(fluid=[dict(kernel="trt", ranks=1, mlups=40.0)],
             coupled=[_scene(10 ** 6, 4 * 10 ** 5, 1000, 2.5e-8, 1e-7, 0, method="psm"),
                      _scene(10 ** 6, 3 * 10 ** 5, 1000, 2.5e-8, 4e-7, 0, method="mem")])
    assert cost.rates(t, 1, method="psm")[1] == pytest.approx(1e7)
    assert cost.rates(t, 1, method="mem")[1] == pytest.approx(2.5e6)
    rf, rc, rp, note = cost.rates(t, 4, method="psm")
    assert rf == pytest.approx(160e6) and rc == pytest.approx(4e7) and "extrapolated" in note
    t["coupled"] = t["coupled"][:1]
    assert "psm's used" in cost.rates(t, 1, method="mem")[3]


def test_memory_counts_every_rank_block():
    one = cost.memory_bytes((64, 64, 64), (1, 1, 1), 0)
    two = cost.memory_bytes((64, 64, 64), (1, 1, 2), 0)
    assert cost.padded_cells((64, 64, 64), (1, 1, 1)) == 80 * 66 * 66  # rows: 8 before x = 0, 64, 1 ghost -> 80
    assert one == 80 * 66 * 66 * cost.BYTES_PER_CELL
    assert two > one  # the extra ghost layers
    assert one > 64 ** 3 * 152


def test_float_storage_memory_and_kernel_names():
    shape = (64, 64, 64)
    cells = cost.padded_cells(shape, (1, 1, 1))
    assert cost.memory_bytes(shape, (1, 1, 1), 0, "float") == cells * (19 * 4 + 1 + 4)  # 4 B per population
    assert cost.memory_bytes(shape, (1, 1, 1), 0) == cells * (19 * 8 + 1 + 4)
    t = {"fluid": [{"kernel": "trt+float", "ranks": 1, "mlups": 90.0},
                   {"kernel": "bgk+float-storage", "ranks": 1, "mlups": 40.0}], "coupled": []}
    assert cost.kernel_name("trt", "float", t) == "trt+float"  # computes in float
    assert cost.kernel_name("bgk", "float", t) == "bgk+float-storage"  # float storage, double arithmetic
    assert cost.kernel_name("mrt", "double", t) == "mrt"
    with pytest.raises(ValueError, match="no float figure for kernel mrt"):
        cost.kernel_name("mrt", "float", t)
