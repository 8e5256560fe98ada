"""The lone PSM sphere's hydrodynamic radius deficit (noble, B2, 8^3 sub-cell samples, TRT) as the cases use it:
how far inside its geometric surface the sphere acts [cells], calibrated against Hasimoto's simple-cubic-array drag
(the table of lbm/include/lbm/coupling/psm/psm_radius.h; fix lbm_couple's hydrodynamic_radius auto adds the d = 12
column)."""
import numpy as np

TAUS = (0.6, 0.8, 1.0)
DEFICIT = {8: (0.129, 0.167, 0.203), 12: (0.089, 0.116, 0.141)}


def lone_sphere_deficit(tau, d):
    """The deficit [cells] at tau (linear between the calibrated taus, held outside) and d: d = 8's below d = 12,
    d = 12's at and above it scaled by 12/d (the deficit times d is nearly constant over the calibration: 1.34 /
    1.37 / 1.39 at d = 8 / 10 / 12, tau 0.8)."""
    column = DEFICIT[8 if d < 12 else 12]
    deficit = float(np.interp(tau, TAUS, column))
    return deficit if d < 12 else deficit * 12.0 / d


def auto_radius_shift(tau):
    """The radius shift [cells] that hydrodynamic_radius auto adds at tau: the d = 12 column."""
    return float(np.interp(tau, TAUS, DEFICIT[12]))
