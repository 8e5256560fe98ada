"""Shape factors of a voxel template: volume, volume-equivalent diameter, surface area, Wadell sphericity,
principal axes and aspect ratios, centre of mass.

Surface area. Counting exposed voxel faces does not converge: for a digitised sphere it gives A -> 1.5 x 4 pi R^2
whatever the resolution, hence the sphericity ~0.67 the thesis (Guadarrama Lara 2017, Fig 5-5) reports. Marching
cubes on the binary image (Lorensen & Cline 1987) is still ~8 % too large on curved surfaces because its triangles
follow the staircase. Here the marching-cubes mesh of the binary image is smoothed with Taubin's lambda|mu filter
(Taubin 1995, lambda = 0.5, mu = -0.53, 20 passes), a low-pass filter that removes the one-voxel staircase without
the shrinkage of plain Laplacian smoothing; its area is the surface estimate. Measured on digitised spheres
(README.md): psi = 0.992, 0.993, 0.994 at R = 5, 10, 20 voxels. Sharp edges are rounded over about a voxel, so for
a cube psi is over-estimated by ~4 % at 21 voxels a side and ~2 % at 41 (an error ~ 1/L, as for any estimator: the
image cannot tell a sharp edge from one rounded by half a voxel).

Wadell (1934) sphericity: psi = pi^(1/3) (6 V)^(2/3) / A, V the voxel-count volume, A the smoothed-mesh area.
"""
import numpy as np

TAUBIN_LAMBDA = 0.5
TAUBIN_MU = -0.53
TAUBIN_PASSES = 20


def _taubin(verts, faces, passes=TAUBIN_PASSES, lam=TAUBIN_LAMBDA, mu=TAUBIN_MU):
    from scipy import sparse
    nv = len(verts)
    i = np.concatenate([faces[:, 0], faces[:, 1], faces[:, 2], faces[:, 1], faces[:, 2], faces[:, 0]])
    j = np.concatenate([faces[:, 1], faces[:, 2], faces[:, 0], faces[:, 0], faces[:, 1], faces[:, 2]])
    adj = sparse.coo_matrix((np.ones(len(i)), (i, j)), shape=(nv, nv)).tocsr()
    adj.data[:] = 1.0  # each neighbour once, however many faces share the edge
    avg = sparse.diags(1.0 / np.asarray(adj.sum(axis=1)).ravel()) @ adj
    v = verts.astype(float)
    for _ in range(passes):
        v = v + lam * (avg @ v - v)
        v = v + mu * (avg @ v - v)
    return v


def surface_mesh(mask, smooth=True):
    """Triangle mesh of the solid's surface in voxel units, coordinates (z, y, x) of voxel centres."""
    from skimage import measure
    padded = np.pad(np.asarray(mask, dtype=np.float32), 2)
    verts, faces, _, _ = measure.marching_cubes(padded, 0.5)
    verts = verts - 2.0
    if smooth:
        verts = _taubin(verts, faces)
    return verts, faces


def mesh_area(verts, faces):
    t = verts[faces]
    return 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum()


def surface_area_voxels(mask):
    """Smoothed marching-cubes area in voxel-face units (multiply by dx^2)."""
    if not np.any(mask):
        return 0.0
    return mesh_area(*surface_mesh(mask))


def face_count_area(mask):
    """Number of exposed voxel faces (the digitised-sphere estimator that gives psi ~0.67; for comparison only)."""
    m = np.pad(np.asarray(mask, dtype=np.int8), 1)
    return int(sum(np.abs(np.diff(m, axis=a)).sum() for a in range(3)))


def sphericity(volume, area):
    return np.pi ** (1.0 / 3.0) * (6.0 * volume) ** (2.0 / 3.0) / area


def centre_and_inertia(mask, dx):
    """Centre of mass (x, y, z in metres from the grid's lower corner) and the inertia tensor per unit density
    (m^5, about the centre of mass, x/y/z order); each voxel counts as a cube (its own inertia dx^5/6 included)."""
    z, y, x = np.nonzero(mask)
    p = (np.stack([x, y, z], axis=1) + 0.5) * dx
    n = len(p)
    c = p.mean(axis=0)
    r = p - c
    cov = r.T @ r * dx ** 3                           # second moments, sum of r_i r_j dV
    inertia = np.trace(cov) * np.eye(3) - cov + np.eye(3) * n * dx ** 5 / 6.0
    return c, inertia, cov + np.eye(3) * n * dx ** 5 / 12.0


def shape_factors(tmpl):
    """All factors of a VoxelTemplate as a dict (SI units)."""
    mask, dx = np.asarray(tmpl.mask, dtype=bool), tmpl.voxel_size
    n = int(mask.sum())
    if n == 0:
        raise ValueError("template has no solid voxel")
    volume = n * dx ** 3
    area = surface_area_voxels(mask) * dx ** 2
    c, inertia, second = centre_and_inertia(mask, dx)
    # Equivalent ellipsoid: a solid ellipsoid of semi-axis a has second moment V a^2 / 5 along that axis.
    evals, evecs = np.linalg.eigh(second / volume)
    order = np.argsort(evals)[::-1]
    evals, evecs = evals[order], evecs[:, order]
    semi = np.sqrt(5.0 * np.maximum(evals, 0.0))
    # Extents of the voxel set along the principal axes (voxel centres, plus one voxel).
    z, y, x = np.nonzero(mask)
    r = (np.stack([x, y, z], axis=1) + 0.5) * dx - c
    proj = r @ evecs
    extent = proj.max(axis=0) - proj.min(axis=0) + dx
    psi = sphericity(volume, area)
    return {
        "voxels": n,
        "voxel_size": dx,
        "volume": volume,
        "ved": (6.0 * volume / np.pi) ** (1.0 / 3.0),
        "surface_area": area,
        "sphericity": psi,
        "sphericity_face_count": sphericity(volume, face_count_area(mask) * dx ** 2),
        "centre_of_mass": c,
        "inertia_per_density": inertia,
        "principal_axes": evecs.T,          # rows: unit vectors, longest first
        "ellipsoid_semi_axes": semi,        # a >= b >= c of the ellipsoid with the same second moments
        "aspect_ratios": (semi[1] / semi[0], semi[2] / semi[0]),   # b/a, c/a
        "principal_extents": extent,
    }


def format_report(f, name=""):
    a, b, c = f["ellipsoid_semi_axes"]
    lines = [
        f"template            {name}",
        f"voxels              {f['voxels']}  (voxel size {f['voxel_size']:.6g} m)",
        f"volume              {f['volume']:.6g} m^3",
        f"volume-eq. diameter {f['ved']:.6g} m  ({f['ved'] / f['voxel_size']:.2f} voxels)",
        f"surface area        {f['surface_area']:.6g} m^2  (Taubin-smoothed marching cubes)",
        f"sphericity (Wadell) {f['sphericity']:.4f}",
        f"  face-count psi    {f['sphericity_face_count']:.4f}  (voxel faces; biased, for comparison only)",
        "centre of mass      {:.6g} {:.6g} {:.6g} m".format(*f["centre_of_mass"]),
        f"equiv. ellipsoid    a {a:.6g}  b {b:.6g}  c {c:.6g} m (semi-axes)",
        "aspect ratios       b/a {:.4f}  c/a {:.4f}".format(*f["aspect_ratios"]),
        "principal extents   {:.6g} {:.6g} {:.6g} m".format(*f["principal_extents"]),
    ]
    for k, ax in enumerate(f["principal_axes"]):
        lines.append(f"principal axis {k + 1}    {ax[0]:+.4f} {ax[1]:+.4f} {ax[2]:+.4f}")
    I = f["inertia_per_density"]
    lines.append("inertia / density   Ixx {:.6g} Iyy {:.6g} Izz {:.6g} Ixy {:.6g} Ixz {:.6g} Iyz {:.6g} m^5".format(
        I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]))
    return "\n".join(lines)
