"""Clump fitting (clump.py) on shapes whose best clump is known.

    sphere            ->  exactly one sphere, radius and centre within half a voxel, union = template
    two spheres       ->  both recovered, centres within a voxel, radii within half a voxel,
      ( r7 )( r6 )        union volume within 1 % of the template's
    sand grain        ->  quality improves with the number of spheres; --match-volume gives the template's volume
"""
import numpy as np
import pytest

from shapes import clump, generators


def _grid_com(t):
    """Centre of mass of the template in the generators' grid-centred coordinates (voxel units)."""
    nz, ny, nx = t.mask.shape
    z, y, x = np.nonzero(t.mask)
    return np.array([x.mean() - (nx - 1) / 2.0, y.mean() - (ny - 1) / 2.0, z.mean() - (nz - 1) / 2.0])


@pytest.mark.parametrize("diameter", [20.0, 14.4])   # centre on a voxel corner (20) and off-grid radius (7.2)
def test_sphere_is_one_sphere(diameter):
    t = generators.sphere(diameter, 1.0)
    centres, radii, _ = clump.fit_clump(t, n_max=5)
    assert len(radii) == 1, f"one sphere, got {len(radii)}"
    assert abs(radii[0] - diameter / 2.0) < 0.5, f"radius {radii[0]:.3f} vs {diameter / 2}"
    assert np.linalg.norm(centres[0]) < 0.5, "at the centre of mass"
    q = clump.fit_quality(centres, radii, t)
    assert q["iou"] > 0.99 and abs(q["volume_error"]) < 0.01, q


def test_two_overlapping_spheres():
    truth_c = np.array([[-4.0, 0.0, 0.0], [5.0, 1.0, 0.0]])
    truth_r = np.array([7.0, 6.0])
    t = generators.union_of_spheres(truth_c, truth_r, 1.0)
    centres, radii, _ = clump.fit_clump(t, n_max=4)
    assert len(radii) == 2, f"two spheres, got {len(radii)}"
    expected = truth_c - _grid_com(t)[None, :]           # fit centres are relative to the centre of mass
    order = np.argsort(-radii)
    for k in range(2):
        err = np.linalg.norm(centres[order[k]] - expected[k])
        assert err < 1.0, f"sphere {k}: centre off by {err:.2f} voxels"
        assert abs(radii[order[k]] - truth_r[k]) < 0.5, f"sphere {k}: radius {radii[order[k]]:.2f}"
    q = clump.fit_quality(centres, radii, t)
    assert abs(q["volume_error"]) < 0.01, f"union volume error {q['volume_error']:.4f}"
    assert q["iou"] > 0.98 and abs(q["surface_error"]) < 0.02, q


def test_sand_grain_quality_improves_with_spheres():
    t, _, _ = generators.sand_grain(2.4e-3, 1e-4, sphericity=0.8, seed=1)
    sym = []
    for n in (2, 5, 10):
        centres, radii, _ = clump.fit_clump(t, n_max=n)
        q = clump.fit_quality(centres, radii, t)
        assert q["volume_error"] < 0.0, "inscribed spheres: the clump is smaller than the grain"
        sym.append(q["symmetric_difference"])
    assert sym[0] > sym[1] > sym[2], f"symmetric difference falls with N: {sym}"
    matched = clump.match_volume(centres, radii, t)
    q = clump.fit_quality(centres, matched, t)
    assert abs(q["volume_error"]) < 0.01, f"--match-volume: volume error {q['volume_error']:.4f}"
    assert np.allclose(matched / radii, matched[0] / radii[0]), "one common scale factor"


def test_rejects_bad_arguments():
    t = generators.sphere(10.0, 1.0)
    with pytest.raises(ValueError, match="--spheres must be at least 1"):
        clump.fit_clump(t, n_max=0)
    with pytest.raises(ValueError, match=r"--coverage must be in \(0, 1\]"):
        clump.fit_clump(t, n_max=3, coverage=1.5)


def test_cylinder_chain():
    """Cylinder L/D = 3, D = 20 voxels, 12 spheres: the overlap rule at 0.7 radii lets a chain cover the axis
    (measured IoU 0.90, volume error -9 %); at 1.0 it was 0.81 / -19 %."""
    t = generators.cylinder(60.0, 20.0, 1.0)
    centres, radii, _ = clump.fit_clump(t, n_max=12)
    q = clump.fit_quality(centres, radii, t)
    assert q["iou"] > 0.85 and q["volume_error"] > -0.15, q
    reach = np.linalg.norm(centres[:, :2], axis=1) + radii
    # a fitted radius reaches at most the nearest fluid voxel centre: less than one voxel beyond R = 10
    assert reach.max() < 11.0, f"no sphere sticks out of the cylinder by a voxel: {reach.max():.2f}"
    with pytest.raises(ValueError, match=r"--separation must be in \[0, 2\]"):
        clump.fit_clump(t, n_max=3, separation=-1.0)
