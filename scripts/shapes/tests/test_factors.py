"""Shape factors of digitised solids against analytic values.

Discretisation: a voxel is solid when its centre is inside. The surface voxels are a fraction ~3/R of a sphere's
voxels (R in voxels), so volume and area errors scale as 1/R at worst; misclassifications of either sign largely
cancel, and the measured volume errors (R = 5: +5.4 %, 10: +0.8 %, 20: +0.1 %) sit well inside the 0.5/R bound
tested here. Sphericity uses the Taubin-smoothed marching-cubes area (factors.py); its measured error for spheres is
-0.8 % at R = 5, -0.7 % at R = 10, -0.6 % at R = 20: tested within 2 %.

    psi of a cylinder of length L and diameter D:  V = pi D^2 L / 4,  A = pi D^2 / 2 + pi D L
    L = 3D: psi = 4.5^(2/3) / 3.5 = 0.7788     L = 2D: psi = 3^(2/3) / 2.5 = 0.8320
"""
import numpy as np
import pytest

from shapes import factors, generators


def psi_cylinder(l_over_d):
    d = 1.0
    v = np.pi * d * d * l_over_d / 4.0
    a = np.pi * d * d / 2.0 + np.pi * d * d * l_over_d
    return factors.sphericity(v, a)


def test_analytic_cylinder_formula():
    assert psi_cylinder(3.0) == pytest.approx(4.5 ** (2 / 3) / 3.5, rel=1e-12)
    assert psi_cylinder(3.0) == pytest.approx(0.7788, abs=1e-4)
    assert psi_cylinder(2.0) == pytest.approx(0.8320, abs=1e-4)


@pytest.mark.parametrize("radius", [5, 10, 20])
def test_sphere_volume_and_sphericity(radius):
    dx = 1e-4
    f = factors.shape_factors(generators.sphere(2 * radius * dx, dx))
    v_exact = 4.0 / 3.0 * np.pi * (radius * dx) ** 3
    assert abs(f["volume"] / v_exact - 1.0) < 0.5 / radius, "volume within the 0.5/R discretisation bound"
    assert abs(f["ved"] / (2 * radius * dx) - 1.0) < 0.5 / radius / 3.0, "VED = (6V/pi)^(1/3)"
    assert abs(f["sphericity"] - 1.0) < 0.02, f"sphericity {f['sphericity']:.4f} within 2 % of 1"
    assert np.allclose(f["aspect_ratios"], 1.0, atol=0.01), "a sphere has no preferred axis"


def test_face_count_estimator_is_biased():
    """The thesis' estimator (exposed voxel faces) gives ~0.67 for a digitised sphere (its Fig 5-5): the reason the
    smooth estimate exists. Kept as a regression check on face_count_area."""
    f = factors.shape_factors(generators.sphere(20.0, 1.0))
    assert f["sphericity_face_count"] == pytest.approx(0.667, abs=0.01)


def test_ellipsoid_aspect_ratios_and_axes():
    f = factors.shape_factors(generators.ellipsoid(20.0, 10.0, 5.0, 1.0))   # semi-axes along x, y, z
    assert np.allclose(f["ellipsoid_semi_axes"], [20.0, 10.0, 5.0], rtol=0.02), "equivalent-ellipsoid semi-axes"
    b_a, c_a = f["aspect_ratios"]
    assert b_a == pytest.approx(0.5, rel=0.02) and c_a == pytest.approx(0.25, rel=0.02), "aspect ratios"
    axes = np.abs(f["principal_axes"])
    assert np.allclose(axes, np.eye(3), atol=1e-6), "longest axis x, then y, then z"


@pytest.mark.parametrize("l_over_d", [3.0, 2.0])
def test_cylinder_sphericity(l_over_d):
    d = 20.0   # voxels across
    f = factors.shape_factors(generators.cylinder(l_over_d * d, d, 1.0))
    assert f["sphericity"] == pytest.approx(psi_cylinder(l_over_d), rel=0.02), \
        f"L/D = {l_over_d}: measured {f['sphericity']:.4f}, analytic {psi_cylinder(l_over_d):.4f}"


def test_centre_of_mass_and_inertia_of_a_box():
    t = generators.box(10.0, 6.0, 4.0, 1.0)
    f = factors.shape_factors(t)
    nz, ny, nx = t.mask.shape
    assert np.allclose(f["centre_of_mass"], [nx / 2.0, ny / 2.0, nz / 2.0]), "centre of the grid"
    lx, ly, lz = 10.0, 6.0, 4.0   # even sizes: voxel centres at half-integers, exactly 10 x 6 x 4 voxels
    v = lx * ly * lz
    expected = np.diag([v * (ly ** 2 + lz ** 2), v * (lx ** 2 + lz ** 2), v * (lx ** 2 + ly ** 2)]) / 12.0
    assert np.allclose(f["inertia_per_density"], expected), "exact for a voxel box (voxels' own inertia included)"
