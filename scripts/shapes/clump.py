"""Multisphere clump fitting: a voxel template -> sphere centres and radii for LIGGGHTS' particletemplate/multisphere.

Greedy coverage on the Euclidean distance transform (EDT):
  1. D(v) = distance from solid voxel centre v to the nearest fluid voxel centre (scipy EDT, voxel units). A sphere
     centred at v with radius D(v) - 1/2 is inscribed: the surface of the digitised solid lies half a voxel inside
     the first fluid centre.
  2. Candidates are the local maxima of D (3x3x3), i.e. points near the medial axis, and a regular sub-lattice of
     all voxels, with an inscribed radius of at least min_radius voxels.
  3. Each step takes the candidate that covers the most still-uncovered solid voxels (lazy greedy: a gain can only
     shrink as spheres are added, so stale gains in the heap are upper bounds and are re-evaluated when popped).
     Overlap rule: a candidate whose centre lies within `separation` x r_i of an accepted sphere i (default 0.7) is
     dropped: it would stack on that sphere and add contacts but little shape. 1.0 keeps every centre outside the
     other spheres; 0.7 lets elongated shapes be covered by a denser chain (cylinder L/D = 3 with 12 spheres: IoU
     0.90 against 0.81 at 1.0; the sand grain is unchanged).
  4. The accepted sphere's centre (within a voxel) and radius (within half a voxel of the inscribed one) are then refined to maximise
     (solid - fluid) voxels it covers, which puts its surface where the digitised surface is (candidates sit on
     voxel centres, and an inscribed radius is biased small by up to half a voxel: the union would lose volume).
Stops at n_max spheres, or when the covered fraction of solid voxels reaches `coverage`, or when no candidate
covers at least min_gain new voxels.

Quality (fit_quality): the union of spheres is digitised on the template's grid and compared with the template:
volume error (union vs template), IoU = |T n U| / |T u U|, symmetric-difference fraction |T xor U| / |T|, and the
surface-area error with the same estimator as factors.py.
"""
import heapq

import numpy as np

from .factors import sphericity, surface_area_voxels


def _ball_offsets(r):
    """Integer offsets (dz, dy, dx) within distance r of a voxel centre, and their distances."""
    k = int(np.floor(r))
    o = np.arange(-k, k + 1)
    dz, dy, dx = np.meshgrid(o, o, o, indexing="ij")
    d = np.sqrt(dz * dz + dy * dy + dx * dx)
    sel = d <= r
    return np.stack([dz[sel], dy[sel], dx[sel]], axis=1), d[sel]


def _covered_index(centre, r, shape):
    """Flat indices of grid voxels whose centres are within r of centre (voxel units, (z, y, x))."""
    off, _ = _ball_offsets(r + 1.0)
    pts = np.round(centre).astype(int)[None, :] + off
    d2 = ((pts - centre[None, :]) ** 2).sum(axis=1)
    ok = (d2 <= r * r) & np.all(pts >= 0, axis=1) & np.all(pts < np.array(shape)[None, :], axis=1)
    p = pts[ok]
    return np.ravel_multi_index((p[:, 0], p[:, 1], p[:, 2]), shape)


def _best_radius(mask_flat, centre, r_in, shape):
    """(score, radius) of the best sphere at centre (voxel units): score = solid - fluid voxels covered, radius on
    [d_f - 1, d_f], d_f the distance from centre to the nearest fluid voxel centre (d_f - 1/2 is the inscribed
    radius at this exact point; the digitised surface lies between the last solid and the first fluid centre, so
    at most half a voxel either side). r_in, the inscribed radius at the candidate voxel, only sizes the search."""
    off, _ = _ball_offsets(r_in + 3.5)
    pts = np.round(centre).astype(int)[None, :] + off
    inside_grid = np.all(pts >= 0, axis=1) & np.all(pts < np.array(shape)[None, :], axis=1)
    d = np.sqrt(((pts - centre[None, :]) ** 2).sum(axis=1))
    w = -np.ones(len(pts))
    p = pts[inside_grid]
    w[inside_grid] = np.where(mask_flat[np.ravel_multi_index((p[:, 0], p[:, 1], p[:, 2]), shape)], 1.0, -1.0)
    d_fluid = d[w < 0].min() if np.any(w < 0) else d.max()
    order = np.argsort(d)
    d, cum = d[order], np.cumsum(w[order])
    radii = np.arange(max(d_fluid - 1.0, 0.5), d_fluid + 1e-9, 0.05)
    k = np.searchsorted(d, radii, side="right")
    score = np.where(k > 0, cum[np.maximum(k - 1, 0)], 0.0)
    j = int(np.argmax(score))
    return float(score[j]), float(radii[j])


def _refine(mask_flat, centre, r_in, shape):
    """Sub-voxel centre and radius: pattern search on the (solid - fluid) score over centre shifts along each axis
    (steps 1/2, 1/4, 1/8 voxel; at most one voxel in all), the radius re-optimised at each trial. Needed because
    candidates sit on voxel centres while a grain's features do not."""
    c = np.array(centre, dtype=float)
    best, r = _best_radius(mask_flat, c, r_in, shape)
    step = 0.5
    while step >= 0.125:
        improved = False
        for axis in range(3):
            for delta in (-step, step):
                trial = c.copy()
                trial[axis] += delta
                if abs(trial[axis] - centre[axis]) > 1.0:
                    continue
                sc, rr = _best_radius(mask_flat, trial, r_in, shape)
                if sc > best:
                    best, r, c, improved = sc, rr, trial, True
        if not improved:
            step /= 2.0
    return c, r


MAX_CANDIDATES = 3000


def fit_clump(tmpl, n_max=10, coverage=None, min_radius=1.0, min_gain=None, separation=0.7):
    """Returns (centres [m, x y z, relative to the template's centre of mass], radii [m], info dict)."""
    from scipy import ndimage
    mask = np.asarray(tmpl.mask, dtype=bool)
    dx = tmpl.voxel_size
    nsolid = int(mask.sum())
    if nsolid == 0:
        raise ValueError("clump: template has no solid voxel")
    if n_max < 1:
        raise ValueError(f"clump: --spheres must be at least 1, got {n_max}")
    if coverage is not None and not 0.0 < coverage <= 1.0:
        raise ValueError(f"clump: --coverage must be in (0, 1], got {coverage}")
    if not 0.0 <= separation <= 2.0:
        raise ValueError(f"clump: --separation must be in [0, 2] (units of the accepted sphere's radius), "
                         f"got {separation}")
    if min_gain is None:
        min_gain = max(1, int(0.001 * nsolid))
    shape = mask.shape
    dist = ndimage.distance_transform_edt(np.pad(mask, 1))[1:-1, 1:-1, 1:-1]
    r_in = dist - 0.5
    deep = mask & (r_in >= min_radius)
    if not deep.any():    # thin shapes: fall back to the deepest voxels
        deep = mask & (dist == dist.max())
    # Candidates: the EDT's local maxima (medial-axis points) plus a regular sub-lattice of all deep voxels, strided
    # so that there are at most about MAX_CANDIDATES (gains are evaluated per candidate).
    peaks = (dist == ndimage.maximum_filter(dist, size=3)) & deep
    stride = max(1, int(np.ceil((deep.sum() / MAX_CANDIDATES) ** (1.0 / 3.0))))
    lattice = np.zeros_like(deep)
    lattice[::stride, ::stride, ::stride] = True
    peaks |= lattice & deep
    cand = np.argwhere(peaks).astype(float)
    cand_r = r_in[peaks]
    uncovered = mask.ravel().copy()
    mask_flat = mask.ravel()

    def gain(i):
        return int(uncovered[_covered_index(cand[i], cand_r[i], shape)].sum())

    heap = [(-gain(i), i) for i in range(len(cand))]
    heapq.heapify(heap)
    centres, radii = [], []
    covered = 0
    while heap and len(centres) < n_max:
        neg, i = heapq.heappop(heap)
        if any(np.sum((cand[i] - c) ** 2) < (separation * r) ** 2 for c, r in zip(centres, radii)):
            continue                        # overlap rule (see the module doc)
        g = gain(i)
        if g != -neg:                       # stale upper bound: re-queue with the current gain
            if g >= min_gain:
                heapq.heappush(heap, (-g, i))
            continue
        if g < min_gain:
            break
        c, r = _refine(mask_flat, cand[i], cand_r[i], shape)
        centres.append(c)
        radii.append(r)
        idx = _covered_index(c, r, shape)
        uncovered[idx] = False
        covered = nsolid - int(uncovered.sum())
        if coverage is not None and covered >= coverage * nsolid:
            break
    z, y, x = np.nonzero(mask)
    com = np.array([x.mean(), y.mean(), z.mean()])              # voxel-index units, x y z
    cz = np.array(centres)
    centres_m = (cz[:, ::-1] - com[None, :]) * dx                # (z, y, x) -> (x, y, z), relative to the COM
    info = {"candidates": len(cand), "covered_fraction": covered / nsolid, "com_grid": (com + 0.5) * dx}
    return centres_m, np.array(radii) * dx, info


def union_mask(centres, radii, tmpl):
    """The union of spheres (centres relative to the template's centre of mass) digitised on tmpl's grid."""
    mask = np.asarray(tmpl.mask, dtype=bool)
    dx = tmpl.voxel_size
    z, y, x = np.nonzero(mask)
    com = np.array([z.mean(), y.mean(), x.mean()])
    out = np.zeros(mask.size, dtype=bool)
    for c, r in zip(np.asarray(centres), np.asarray(radii)):
        cg = com + c[::-1] / dx
        out[_covered_index(cg, r / dx, mask.shape)] = True
    return out.reshape(mask.shape)


def match_volume(centres, radii, tmpl, max_iter=30):
    """Radii scaled by one common factor so that the digitised union has the template's volume (inscribed fits are
    small: the clump's mass, which LIGGGHTS computes from the union, would be too). Returns the scaled radii."""
    target = int(np.asarray(tmpl.mask).sum())
    lo, hi = 1.0, 1.0
    while union_mask(centres, radii * hi, tmpl).sum() < target and hi < 2.0:
        lo, hi = hi, hi * 1.1
    for _ in range(max_iter):
        mid = 0.5 * (lo + hi)
        n = union_mask(centres, radii * mid, tmpl).sum()
        if n == target:
            lo = hi = mid
            break
        lo, hi = (mid, hi) if n < target else (lo, mid)
    return radii * 0.5 * (lo + hi)


def fit_quality(centres, radii, tmpl):
    mask = np.asarray(tmpl.mask, dtype=bool)
    dx = tmpl.voxel_size
    u = union_mask(centres, radii, tmpl)
    nt, nu = int(mask.sum()), int(u.sum())
    inter, union = int((mask & u).sum()), int((mask | u).sum())
    at, au = surface_area_voxels(mask), surface_area_voxels(u)
    return {
        "template_volume": nt * dx ** 3,
        "clump_volume": nu * dx ** 3,
        "volume_error": (nu - nt) / nt,
        "iou": inter / union,
        "symmetric_difference": (union - inter) / nt,
        "template_area": at * dx ** 2,
        "clump_area": au * dx ** 2,
        "surface_error": (au - at) / at,
        "template_sphericity": sphericity(nt, at),
        "clump_sphericity": sphericity(nu, au) if nu else 0.0,
    }
