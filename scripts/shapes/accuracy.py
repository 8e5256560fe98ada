"""Accuracy of the shape-factor estimators on digitised shapes with known sphericity (`lbm-shapes accuracy`).

Prints, per shape and resolution, the analytic Wadell sphericity and what three surface estimators give with the
voxel-count volume: the one used (Taubin-smoothed marching cubes, factors.py), raw marching cubes on the binary
image, and the voxel-face count (the thesis' estimator). The figures in README.md come from this table.
"""
import numpy as np

from . import factors, generators


def _ellipsoid_area(a, b, c):
    """Exact surface area of an ellipsoid with semi-axes a > b > c (Legendre's form with incomplete elliptic
    integrals)."""
    from scipy.special import ellipeinc, ellipkinc
    a, b, c = sorted((a, b, c), reverse=True)
    phi = np.arccos(c / a)
    m = a * a * (b * b - c * c) / (b * b * (a * a - c * c))
    s = np.sin(phi)
    return 2 * np.pi * c * c + 2 * np.pi * a * b / s * (ellipeinc(phi, m) * s * s + ellipkinc(phi, m) * np.cos(phi) ** 2)


def cases(resolutions=(5, 10, 20)):
    """(name, R in voxels, template, analytic psi); R is the shape's characteristic radius in voxels."""
    out = []
    for r in resolutions:
        out.append(("sphere", r, generators.sphere(2.0 * r, 1.0), 1.0))
    for r in resolutions:
        d = 2.0 * r
        out.append(("cylinder L/D=3", r, generators.cylinder(3 * d, d, 1.0),
                    factors.sphericity(np.pi * d ** 3 * 3 / 4, np.pi * d * d / 2 + 3 * np.pi * d * d)))
    for r in resolutions:
        a, b, c = 2.0 * r, 1.0 * r, 0.5 * r
        out.append(("ellipsoid 2:1:0.5", r, generators.ellipsoid(a, b, c, 1.0),
                    factors.sphericity(4 / 3 * np.pi * a * b * c, _ellipsoid_area(a, b, c))))
    for r in resolutions:
        s = 2.0 * r
        out.append(("cube", r, generators.cube(s, 1.0), factors.sphericity(s ** 3, 6 * s * s)))
    for r in resolutions:
        big, small = 2.0 * r, 1.0 * r
        out.append(("torus R/r=2", r, generators.torus(big, small, 1.0),
                    factors.sphericity(2 * np.pi ** 2 * big * small ** 2, 4 * np.pi ** 2 * big * small)))
    return out


def table(resolutions=(5, 10, 20)):
    from skimage import measure
    rows = []
    for name, r, t, psi in cases(resolutions):
        v = float(t.mask.sum())
        smooth = factors.sphericity(v, factors.surface_area_voxels(t.mask))
        verts, faces = factors.surface_mesh(t.mask, smooth=False)
        raw = factors.sphericity(v, measure.mesh_surface_area(verts, faces))
        face = factors.sphericity(v, factors.face_count_area(t.mask))
        rows.append((name, r, psi, smooth, raw, face))
    return rows


def print_table(resolutions=(5, 10, 20)):
    print(f"{'shape':18s} {'R/vox':>5s} {'psi exact':>9s} {'smoothed MC':>16s} {'raw MC':>16s} {'face count':>16s}")
    for name, r, psi, smooth, raw, face in table(resolutions):
        cell = lambda x: f"{x:.4f} ({(x / psi - 1) * 100:+5.1f}%)"
        print(f"{name:18s} {r:5d} {psi:9.4f} {cell(smooth):>16s} {cell(raw):>16s} {cell(face):>16s}")
