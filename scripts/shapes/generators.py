"""Shape generators: each returns a VoxelTemplate of a solid sampled at voxel centres (a voxel is solid when its
centre is inside), centred in a grid with PAD empty voxels around the bounding box. Sizes are in metres.

Axes: cylinder and cone along z (cone apex at +z), torus in the x-y plane, ellipsoid semi-axes a, b, c along x, y, z.
"""
import numpy as np

from .voxio import VoxelTemplate

PAD = 2


def _grid(half_extent, dx):
    """Voxel-centre coordinates (x, y, z arrays indexed [z, y, x]) of a grid centred on the origin that holds a box
    of half-extents half_extent (metres) plus PAD voxels."""
    n = [int(np.ceil(2.0 * h / dx)) + 2 * PAD for h in half_extent]
    axes = [(np.arange(k) - (k - 1) / 2.0) * dx for k in n]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    return x, y, z


def _check(dx, **sizes):
    if not dx > 0:
        raise ValueError(f"--voxel-size must be positive, got {dx}")
    for k, v in sizes.items():
        if not v > 0:
            raise ValueError(f"{k} must be positive, got {v}")


def sphere(diameter, dx):
    _check(dx, diameter=diameter)
    r = diameter / 2.0
    x, y, z = _grid((r, r, r), dx)
    return VoxelTemplate(x * x + y * y + z * z <= r * r, dx)


def ellipsoid(a, b, c, dx):
    """Semi-axes a, b, c along x, y, z."""
    _check(dx, a=a, b=b, c=c)
    x, y, z = _grid((a, b, c), dx)
    return VoxelTemplate((x / a) ** 2 + (y / b) ** 2 + (z / c) ** 2 <= 1.0, dx)


def cylinder(length, diameter, dx):
    _check(dx, length=length, diameter=diameter)
    r = diameter / 2.0
    x, y, z = _grid((r, r, length / 2.0), dx)
    return VoxelTemplate((x * x + y * y <= r * r) & (np.abs(z) <= length / 2.0), dx)


def box(lx, ly, lz, dx):
    _check(dx, lx=lx, ly=ly, lz=lz)
    x, y, z = _grid((lx / 2.0, ly / 2.0, lz / 2.0), dx)
    return VoxelTemplate((np.abs(x) <= lx / 2.0) & (np.abs(y) <= ly / 2.0) & (np.abs(z) <= lz / 2.0), dx)


def cube(side, dx):
    return box(side, side, side, dx)


def cone(height, diameter, dx):
    """Circular cone, base of the given diameter at z = -height/2, apex at z = +height/2."""
    _check(dx, height=height, diameter=diameter)
    r = diameter / 2.0
    x, y, z = _grid((r, r, height / 2.0), dx)
    local_r = r * (0.5 - z / height)            # radius of the cross-section at height z
    return VoxelTemplate((np.abs(z) <= height / 2.0) & (x * x + y * y <= local_r ** 2), dx)


def torus(major, minor, dx):
    """Ring of tube radius `minor` whose centre line is a circle of radius `major` in the x-y plane."""
    _check(dx, major=major, minor=minor)
    if minor >= major:
        raise ValueError(f"torus: minor radius ({minor}) must be smaller than the major radius ({major})")
    x, y, z = _grid((major + minor, major + minor, minor), dx)
    q = np.sqrt(x * x + y * y) - major
    return VoxelTemplate(q * q + z * z <= minor * minor, dx)


def fibonacci_directions(n):
    """n nearly uniform unit vectors (golden-angle spiral)."""
    k = np.arange(n) + 0.5
    cz = 1.0 - 2.0 * k / n
    s = np.sqrt(1.0 - cz * cz)
    phi = k * np.pi * (3.0 - np.sqrt(5.0))
    return np.stack([s * np.cos(phi), s * np.sin(phi), cz], axis=1)


def sphere_of_spheres_centres(core_diameter, small_diameter, count):
    """(centres, radii) of the thesis' 'sphere covered by spheres' (Guadarrama Lara 2017, Sec 3.5.3, Fig 3-14):
    a core sphere and `count` small spheres centred on its surface."""
    rc, rs = core_diameter / 2.0, small_diameter / 2.0
    centres = np.vstack([np.zeros((1, 3)), rc * fibonacci_directions(count)])
    radii = np.concatenate([[rc], np.full(count, rs)])
    return centres, radii


def union_of_spheres(centres, radii, dx, grid_like=None):
    """Voxel image of the union of spheres (centres in metres, relative to the grid centre)."""
    centres, radii = np.asarray(centres, float), np.asarray(radii, float)
    if grid_like is None:
        lo = (centres - radii[:, None]).min(axis=0)
        hi = (centres + radii[:, None]).max(axis=0)
        half = np.maximum(np.abs(lo), np.abs(hi))
        x, y, z = _grid(half, dx)
    else:
        x, y, z = grid_like
    inside = np.zeros(x.shape, dtype=bool)
    for c, r in zip(centres, radii):
        inside |= (x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2 <= r * r
    return VoxelTemplate(inside, dx)


def sphere_of_spheres(core_diameter, small_diameter, count, dx):
    _check(dx, core_diameter=core_diameter, small_diameter=small_diameter, count=count)
    return union_of_spheres(*sphere_of_spheres_centres(core_diameter, small_diameter, int(count)), dx)


# --- sand-like grain ----------------------------------------------------------------------------------------------

def _random_surface_field(rng, modes=32, max_frequency=1.5):
    """A smooth random function on the unit sphere, f(n) = sum_k w_k cos(2 pi nu_k (q_k . n) + phi_k), with random
    directions q_k, low frequencies nu_k in [0.25, max_frequency] (roughly spherical-harmonic degrees 1..2 pi nu)
    and weights decaying as nu^-1.5 (large-scale form dominates over texture), normalised to unit RMS on the
    sphere."""
    q = rng.normal(size=(modes, 3))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    nu = rng.uniform(0.25, max_frequency, size=modes)
    phase = rng.uniform(0.0, 2.0 * np.pi, size=modes)
    w = nu ** -1.5 * rng.normal(size=modes)

    def f(n):
        return np.cos(2.0 * np.pi * nu[None, :] * (n @ q.T) + phase[None, :]) @ w

    sample = f(fibonacci_directions(4000))
    mean, rms = sample.mean(), sample.std()

    def normalised(n):
        return (f(n) - mean) / rms
    normalised.max = (sample.max() - mean) / rms   # for the bounding box; sampled, so padded in _star_shape
    return normalised


MAX_LOBE = 3.0   # largest r(n)/R the generator accepts: beyond it a grain is a star of spikes, not sand


def _radius_factor(field, amplitude, n):
    return np.maximum(1.0 + amplitude * field(n), 0.2)


def _star_shape(field, radius, amplitude, dx):
    """Star-shaped solid r(n) = radius * max(1 + amplitude * field(n), 0.2) sampled at voxel centres."""
    rmax = radius * (1.0 + amplitude * field.max) * 1.05 + dx
    x, y, z = _grid((rmax, rmax, rmax), dx)
    rho = np.sqrt(x * x + y * y + z * z)
    inside = np.zeros(x.shape, dtype=bool)
    near = rho <= rmax
    p = np.stack([x[near], y[near], z[near]], axis=1)
    rr = rho[near]
    n = p / np.maximum(rr, 1e-300)[:, None]
    inside[near] = rr <= radius * _radius_factor(field, amplitude, n)
    return _crop(VoxelTemplate(inside, dx))


def _crop(t):
    """Crops to the bounding box plus PAD voxels."""
    idx = np.nonzero(t.mask)
    lo = [max(int(i.min()) - PAD, 0) for i in idx]
    hi = [int(i.max()) + PAD + 1 for i in idx]
    m = t.mask[lo[0]:hi[0], lo[1]:hi[1], lo[2]:hi[2]]
    pad = [(max(PAD - (int(i.min()) - l), 0), max(PAD - (h - 1 - int(i.max())), 0)) for i, l, h in zip(idx, lo, hi)]
    return VoxelTemplate(np.pad(m, pad), t.voxel_size)


def sand_grain(ved, dx, sphericity=0.85, seed=1, tol=0.005, tune_voxels=20):
    """An irregular sand-like grain of volume-equivalent diameter `ved` whose Wadell sphericity (as measured by
    factors.shape_factors) is `sphericity` within `tol`.

    The radius in direction n is R max(1 + s f(n), 0.2), f a smooth random field on the sphere (_random_surface_field, fixed
    by `seed`). The amplitude s is found by bisection on psi(s), measured on a grid of `tune_voxels` across the VED
    (psi is scale-free, so tuning at modest resolution keeps it cheap), then R is set so the volume matches `ved`
    at the requested voxel size and psi is re-measured there; returns (template, measured psi, amplitude)."""
    from .factors import shape_factors
    _check(dx, ved=ved)
    if not 0.5 < sphericity <= 1.0:
        raise ValueError(f"sand: --sphericity must be in (0.5, 1], got {sphericity}")
    rng = np.random.default_rng(seed)
    field = _random_surface_field(rng)

    def psi_at(s, radius, step):
        return shape_factors(_star_shape(field, radius, s, step))["sphericity"]

    tdx = min(ved / tune_voxels, dx)
    r0 = ved / 2.0
    p0 = psi_at(0.0, r0, tdx)
    if sphericity >= p0:
        raise ValueError(f"sand: --sphericity {sphericity} is above {p0:.3f}, what a sphere measures at "
                         f"{ved / tdx:.0f} voxels across; ask for less")
    s_max = (MAX_LOBE - 1.0) / field.max
    if psi_at(s_max, r0, tdx) > sphericity:
        raise ValueError(f"sand: sphericity {sphericity} needs lobes longer than {MAX_LOBE} x R with seed "
                         f"{seed}; ask for a higher sphericity or another seed")
    lo, hi = 0.0, s_max
    for _ in range(20):
        s = 0.5 * (lo + hi)
        p = psi_at(s, r0, tdx)
        if abs(p - sphericity) < tol / 2.0:
            break
        lo, hi = (s, hi) if p > sphericity else (lo, s)
    radius = r0
    target_v = np.pi * ved ** 3 / 6.0
    for _ in range(3):  # the perturbation changes the volume: rescale R to match the VED
        t = _star_shape(field, radius, s, dx)
        radius *= (target_v / (t.mask.sum() * dx ** 3)) ** (1.0 / 3.0)
    t = _star_shape(field, radius, s, dx)
    return t, shape_factors(t)["sphericity"], s


KINDS = {
    # name: (function, argument names shown in help)
    "sphere": (sphere, ["diameter"]),
    "ellipsoid": (ellipsoid, ["a", "b", "c"]),
    "cylinder": (cylinder, ["length", "diameter"]),
    "cube": (cube, ["side"]),
    "box": (box, ["lx", "ly", "lz"]),
    "cone": (cone, ["height", "diameter"]),
    "torus": (torus, ["major_radius", "minor_radius"]),
    "sphere-of-spheres": (sphere_of_spheres, ["core_diameter", "small_diameter", "count"]),
    "sand": (sand_grain, ["ved"]),
}
