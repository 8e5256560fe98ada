"""Packed- and fluidised-bed laws for equal spheres (diameter d, voidage eps, superficial velocity U, fluid density
rho and kinematic viscosity nu, particle density rho_p, gravity g; SI or lattice units alike):

  kozeny_carman_gradient   dP/L = 180 mu U (1 - eps)^2 / (eps^3 d^2) (Carman 1937, Trans. Inst. Chem. Eng. 15, 150)
  ergun_gradient           dP/L = 150 mu U (1 - eps)^2 / (eps^3 d^2) + 1.75 rho U^2 (1 - eps) / (eps^3 d)
                           (Ergun 1952, Chem. Eng. Prog. 48, 89)
  ergun_u_mf               the U at which Ergun's gradient carries the bed's buoyant weight per volume,
                           (1 - eps)(rho_p - rho) g (Kunii & Levenspiel 1991, ch. 3; sphericity 1)
  wen_yu_u_mf              Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7, Ar = d^3 (rho_p - rho) g / (rho nu^2)
                           (Wen & Yu 1966, Chem. Eng. Prog. Symp. Ser. 62, 100): no eps, shown for context
  richardson_zaki_voidage  the voidage of a bed fluidised at U, U = u_t eps^n (Richardson & Zaki 1954, Trans. Instn
                           Chem. Engrs 32, 35, fluidisation form with d/D = 0: periodic sides, no walls), n(Re_t)
                           as printed (validation/hindered_settling/hindrance.py)
"""
import math

from validation.hindered_settling.hindrance import richardson_zaki_n
from validation.packed_bed.case import kozeny_carman


def kozeny_carman_gradient(u, eps, d, nu, rho):
    return rho * nu * u / kozeny_carman(eps, d)  # Darcy with Kozeny-Carman's permeability


def ergun_gradient(u, eps, d, nu, rho):
    return 150.0 * rho * nu * u * (1 - eps) ** 2 / (eps ** 3 * d ** 2) + 1.75 * rho * u * u * (1 - eps) / \
        (eps ** 3 * d)


def ergun_u_mf(eps, d, nu, rho, rho_p, g):
    """The positive root of ergun_gradient(u) = (1 - eps)(rho_p - rho) g, a quadratic in u."""
    a = 1.75 * rho * (1 - eps) / (eps ** 3 * d)
    b = 150.0 * rho * nu * (1 - eps) ** 2 / (eps ** 3 * d ** 2)
    c = (1 - eps) * (rho_p - rho) * g
    return (-b + math.sqrt(b * b + 4 * a * c)) / (2 * a)


def wen_yu_u_mf(d, nu, rho, rho_p, g):
    ar = d ** 3 * (rho_p - rho) * g / (rho * nu ** 2)
    return (math.sqrt(33.7 ** 2 + 0.0408 * ar) - 33.7) * nu / d


def richardson_zaki_voidage(u, u_t, re_t):
    return (u / u_t) ** (1.0 / richardson_zaki_n(re_t))
