"""The helpers of the hindered_settling case: the random sequential addition (no overlaps across the periodic faces,
the solid fraction asked for, reproducible by seed), the Yin & Koch and Richardson & Zaki laws against their
published values, the withheld volume of the body force against its limits, and the body force that balances the
spheres' weight."""
import itertools
import math

import pytest

from validation.hindered_settling import case
from validation.hindered_settling.hindrance import (YIN_KOCH, richardson_zaki, richardson_zaki_n, yin_koch,
                                                    yin_koch_fit)
from validation.hindered_settling.placement import (periodic_distance, random_sequential_addition, solid_fraction,
                                                    sphere_count)
from validation.hindered_settling.withheld_volume import withheld_volume
from validation.psm_radius import auto_radius_shift


@pytest.mark.parametrize("phi, d, box", [(0.1, 8, 48), (0.2, 8, 32), (0.3, 8, 48)])
def test_rsa_places_every_sphere_without_overlap(phi, d, box):
    n = sphere_count(phi, d, box)
    centres = random_sequential_addition(n, d, box, seed=3, gap=0.25)
    assert len(centres) == n
    assert all(0 <= c < box for p in centres for c in p)
    closest = min(periodic_distance(a, b, box) for a, b in itertools.combinations(centres, 2))
    assert closest >= d + 0.25
    # the count rounds phi to whole spheres: within half a sphere's volume
    assert abs(solid_fraction(n, d, box) - phi) <= 0.5 * math.pi / 6 * d ** 3 / box ** 3


def test_rsa_sees_the_periodic_images():
    # a centre near a face and one near the opposite face are close through the face
    assert periodic_distance((0.5, 5, 5), (31.5, 5, 5), 32) == pytest.approx(1.0)
    centres = random_sequential_addition(10, 8, 24, seed=1, gap=0.0)
    assert min(periodic_distance(a, b, 24) for a, b in itertools.combinations(centres, 2)) >= 8


def test_rsa_is_reproducible_by_seed_and_refuses_too_dense():
    assert random_sequential_addition(20, 8, 32, seed=5) == random_sequential_addition(20, 8, 32, seed=5)
    assert random_sequential_addition(20, 8, 32, seed=5) != random_sequential_addition(20, 8, 32, seed=6)
    with pytest.raises(RuntimeError):  # phi 0.5, above the RSA jamming limit 0.38
        random_sequential_addition(sphere_count(0.5, 8, 32), 8, 32, seed=1, max_tries=20000)


def test_yin_koch_at_their_table_values():
    for re_t, (k, _, n, _) in YIN_KOCH.items():
        assert yin_koch_fit(re_t) == pytest.approx((k, n))
    # k (1 - phi)^n at Re_t 5 and 9.98 (hand evaluation of their fit)
    assert [round(yin_koch(p, 5.0), 3) for p in (0.1, 0.2, 0.3)] == [0.564, 0.352, 0.206]
    assert [round(yin_koch(p, 9.98), 3) for p in (0.1, 0.2, 0.3)] == [0.576, 0.368, 0.222]


def test_yin_koch_interpolates_in_log_re_and_holds_outside():
    k, n = yin_koch_fit(math.sqrt(5.0 * 9.98))  # half-way in log Re_t between 5 and 9.98
    assert (k, n) == pytest.approx((0.86, 3.9))
    assert yin_koch_fit(0.1) == pytest.approx((0.92, 4.2))
    assert yin_koch_fit(100.0) == pytest.approx((0.88, 3.6))


def test_richardson_zaki_printed_exponents():
    assert richardson_zaki_n(0.01) == 4.65
    assert richardson_zaki_n(0.5) == pytest.approx(4.35 * 0.5 ** -0.03)
    # n(d/D = 0) = 4.45 Re^-0.1: 4.45 / 4.15 / 3.79 / 3.53 / 3.30 at Re 1 / 2 / 5 / 10 / 20
    for re_t, n in ((1, 4.45), (2, 4.15), (5, 3.79), (10, 3.53), (20, 3.30)):
        assert richardson_zaki_n(re_t) == pytest.approx(n, abs=0.005)
    assert richardson_zaki_n(1000) == 2.39
    assert richardson_zaki(0.2, 10) == pytest.approx(0.8 ** (4.45 * 10 ** -0.1))


def test_withheld_volume_limits():
    v = math.pi / 6 * 8 ** 3
    # mem: the staircase sphere, its volume to ~1 %
    assert withheld_volume(4, 0.62, "mem") == pytest.approx(v, rel=0.02)
    # psm: B2 < eps in the cut cells, so less than the sphere (with the radius enlarged by 0.1 cells still less)
    assert withheld_volume(4, 0.62, "psm") < 0.9 * v
    assert withheld_volume(4, 0.62, "psm") < withheld_volume(4, 0.62, "psm", shift=0.1) < v
    # B2 -> eps as tau grows: the withheld volume tends to the sampled volume of the sphere
    assert withheld_volume(4, 50.0, "psm") == pytest.approx(v, rel=0.01)


def test_body_force_balances_the_weight():
    for r in case.runs("medium"):
        p = r["params"]
        tau = float(p["tau"])
        fluid = p["box"] ** 3 - p["count"] * withheld_volume(p["d"] / 2, tau, r["settings"]["method"], p["shift"])
        force_on_fluid = float(p["f_b"]) * fluid * case.DX ** 3
        weight_of_spheres = p["count"] * (float(p["g"]) * (case.RHO_P - case.RHO_F) * p["volume_exact"] -
                                          float(p["push"]))
        assert force_on_fluid == pytest.approx(weight_of_spheres, rel=1e-9)
        assert float(p["push"]) == pytest.approx(p["phi_exact"] * p["weight_exact"], rel=1e-9)


def test_auto_radius_shift_as_the_calibration():
    # the d = 12 column of lbm/include/lbm/coupling/psm/psm_radius.h: 0.089 / 0.116 / 0.141 cells at tau 0.6 / 0.8 / 1
    # (validation/psm_radius.py), linear between them, held outside
    assert [auto_radius_shift(t) for t in (0.5, 0.6, 0.7, 0.8, 1.0, 1.2)] == \
        pytest.approx([0.089, 0.089, 0.1025, 0.116, 0.141, 0.141])
