"""The packed- and fluidised-bed laws of validation/fluidised_bed/fluidisation.py: Ergun's u_mf balances the bed's
buoyant weight, Kozeny-Carman is Ergun's viscous term with 180 for 150, Richardson & Zaki's voidage inverts
U = u_t eps^n, Wen & Yu's Re_mf at its two limits; and the interior fit of the case's analysis on a made-up profile."""
import math

import pytest

from validation.fluidised_bed.analysis import _interior
from validation.fluidised_bed.fluidisation import (ergun_gradient, ergun_u_mf, kozeny_carman_gradient,
                                                   richardson_zaki_voidage, wen_yu_u_mf)
from validation.hindered_settling.hindrance import richardson_zaki_n

D, NU, RHO, RHO_P, G = 8e-3, 1.6667e-5, 1000.0, 2000.0, 0.36


@pytest.mark.parametrize("eps", [0.36, 0.40, 0.45])
def test_ergun_u_mf_carries_the_buoyant_weight(eps):
    u = ergun_u_mf(eps, D, NU, RHO, RHO_P, G)
    assert ergun_gradient(u, eps, D, NU, RHO) == pytest.approx((1 - eps) * (RHO_P - RHO) * G, rel=1e-12)
    # the viscous limit (Kunii & Levenspiel): d^2 (rho_p - rho) g eps^3 / (150 mu (1 - eps)), here Re_mf < 1
    viscous = D ** 2 * (RHO_P - RHO) * G * eps ** 3 / (150 * RHO * NU * (1 - eps))
    assert 0.97 < u / viscous < 1.0


def test_kozeny_carman_is_ergun_viscous_with_180():
    eps, u = 0.4, 1e-6  # creeping: Ergun's inertial term 1e-5 of the viscous one
    assert kozeny_carman_gradient(u, eps, D, NU, RHO) == pytest.approx(ergun_gradient(u, eps, D, NU, RHO) * 1.2,
                                                                       rel=1e-4)


def test_richardson_zaki_voidage_inverts_the_law():
    u_t, re_t = 0.0369, 17.7
    eps = richardson_zaki_voidage(0.002, u_t, re_t)
    assert u_t * eps ** richardson_zaki_n(re_t) == pytest.approx(0.002, rel=1e-12)


def test_wen_yu_limits():
    # small Ar: Re_mf -> 0.0408 Ar / (2 33.7); large Ar: Re_mf -> sqrt(0.0408 Ar)
    ar = D ** 3 * (RHO_P - RHO) * G / (RHO * NU ** 2)
    assert wen_yu_u_mf(D, NU, RHO, RHO_P, G) * D / NU == pytest.approx(0.0408 * ar / 67.4, rel=0.02)
    g_big = G * 1e8
    ar_big = ar * 1e8
    assert wen_yu_u_mf(D, NU, RHO, RHO_P, g_big) * D / NU == pytest.approx(math.sqrt(0.0408 * ar_big), rel=0.02)


def test_interior_fit_of_a_linear_profile():
    bins = [(z * 1e-3, (z + 1) * 1e-3, 10.0 - 200.0 * (z + 0.5) * 1e-3, 0.6) for z in range(60)]
    grad, eps = _interior(bins, 0.016, 0.040)
    assert grad == pytest.approx(200.0, rel=1e-9) and eps == pytest.approx(0.4, rel=1e-12)
