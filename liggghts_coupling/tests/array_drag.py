"""Stokes drag references for a fixed body in a periodic box, i.e. in a simple cubic array of such bodies: the
absolute drag of the fixed sphere (run_physics.py) and of the fixed clump (run_bodies.py).

The array of Hasimoto 1959 (J. Fluid Mech. 5, 317) is driven by a mean pressure gradient G; a body of volume V in a
box of side L then feels F = G L^3. The harness drives the fluid by a body force g instead: the same flow for g = G
(the pressure is then periodic), but the body misses the share G V of the mean gradient, so the force the fix
reports is F (1 - phi), phi = V / L^3. U is the superficial velocity, fluid momentum / (rho L^3).
"""
import math

# The O(a/L) term of the array: a force F on a body of Stokes radius a (isolated drag 6 pi mu a U) makes it move
# at F / (6 pi mu a) - 2.8373 F / (6 pi mu L) (Hasimoto 1959; 1.7601 phi^1/3 below is 2.8373 a / L for a sphere).
HASIMOTO_C = 2.8373

# Two touching equal spheres of radius a translating together as one rigid body (no rotation) in Stokes flow: the
# drag on each over 6 pi mu a U, along their line of centres and across it. At contact the pair's resistance
# functions X^A_11 + X^A_12 and Y^A_11 + Y^A_12 keep only the constants of Jeffrey & Onishi's near-field forms
# (J. Fluid Mech. 139, 261, 1984, eqs. 3.17 and 4.15-4.16; the lubrication terms in 1/xi and ln(1/xi) of the two
# spheres cancel), with the corrected formulae of Townsend 2018 (arXiv:1802.08226) evaluated at lambda = 1 by its
# script (Pecnut/stokesian-dynamics, find_resistance_scalars/functions_nearfield.py): A^X_11 = 0.99542,
# A^X_12 = -0.35015, A^Y_11 = 0.99832, A^Y_12 = -0.27365. Along: 0.6453, Stimson & Jeffery's 0.645 (1926, Proc. R.
# Soc. A 111, 110; validation/drag_references.py). Across: 0.7247. An independent check, the same repository's
# mid-field scalars from Wilson's Lamb-solution code (2013, J. Comput. Phys. 245, 302;
# scalars_general_resistance_midfield.txt) at a gap of 0.025 a: 0.6466 along, 0.7268 across. (0.716, carried here before as Goldman, Cox &
# Brenner's, is not the rigid pair's: spheres each free to turn reach 0.71-0.72 at gaps of 1e-3 ... 1e-5 a and
# tend to 0.7247 only as 1 / ln(1/gap), their counter-rotation being resisted logarithmically at contact.)
TOUCHING_PAIR_ALONG = 0.6453
TOUCHING_PAIR_ACROSS = 0.7247


def sphere_array_k(phi):
    """K = F / (6 pi mu a U) of a sphere in a simple cubic array of solid fraction phi (Hasimoto 1959; the higher
    terms Sangani & Acrivos 1982, Int. J. Multiphase Flow 8, 343)."""
    c = phi ** (1.0 / 3.0)
    return 1.0 / (1 - 1.7601 * c + phi - 1.5593 * phi ** 2 + 3.9799 * phi ** (8 / 3.) - 3.0734 * phi ** (10 / 3.))


def prolate_spheroid_axial(c, b):
    """Stokes radius F / (6 pi mu U) of a prolate spheroid, semi-axis c along its axis of symmetry > b across,
    moving along that axis (Oberbeck 1876; Happel & Brenner 1965, "Low Reynolds number hydrodynamics", sec. 4-30)."""
    e = math.sqrt(1 - (b / c) ** 2)
    return 8.0 / 3.0 * c * e ** 3 / ((1 + e * e) * math.log((1 + e) / (1 - e)) - 2 * e)
