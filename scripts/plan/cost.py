"""Memory and wall time of a coupled run, from the lattice size and measured throughput.

Time per LBM step = cells / R_fluid + covered cells / R_covered + particles / R_particle, all from measurements
on the machine (throughput.json, written by scripts/bench-couple --throughput): R_fluid is the particle-free sweep's
cell-update rate; the coupling's extra time per LBM step, E = cells (1/MLUPS_with - 1/MLUPS_without), is measured
in coupled benchmark scenes that differ in covered cells per particle (a suspension of 8-cell spheres, a bed of
8-cell spheres at solid fraction 0.5, 10 648 spheres of 5 cells) and split by least squares into a part per covered
cell (mapping, solid operator, force sums) and a part per particle (gathering, per-sphere set-up, forces),
E = covered / R_covered + particles / R_particle, per method (psm covers the cells a sphere cuts, mem the cells
whose centre it holds).
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_THROUGHPUT = os.path.join(HERE, "throughput.json")

# Storage per padded cell: 19 populations of 8 B, the solid flag (1 B) and the PSM slot index (4 B); per covered
# cell the coverage entry the sweep reads (lbm::CellCoverage, 80 B), its fractions (32 B) and its padded index
# (4 B). Rows are padded to 8 cells plus 8 cells of
# origin, one ghost layer per side (lbm/include/lbm/core/grid.h).
BYTES_PER_CELL = 19 * 8 + 1 + 4
BYTES_PER_COVERED_CELL = 80 + 32 + 4
# fix lbm_couple precision float: the populations in 4 B each
BYTES_PER_CELL_FLOAT = 19 * 4 + 1 + 4


def covered_cells_per_sphere(d_cells, subcells=8, method="psm"):
    """Cells with at least one of the n^3 sub-cell sample points inside a sphere of d_cells: the sphere grown by
    the cube spanned by the sample points (side a = (n-1)/n), by Steiner's formula
    V = a^3 + 6 a^2 r + 3 pi a r^2 + 4/3 pi r^3. (For d = 8, n = 8: 419.1; the coupled benchmark counted
    419 062 covered cells for 1000 such spheres.) method mem: the cells whose centre lies inside, the sphere's
    volume on average."""
    if method == "mem":
        return math.pi / 6 * d_cells ** 3
    a = (subcells - 1) / subcells if subcells > 0 else 1.0
    r = d_cells / 2
    return a ** 3 + 6 * a * a * r + 3 * math.pi * a * r * r + 4 / 3 * math.pi * r ** 3


def best_procs(shape, ranks):
    """The rank grid (px, py, pz) with px py pz = ranks whose blocks have the least halo surface (LIGGGHTS picks
    its processor grid by the same criterion; the lattice follows LIGGGHTS' grid)."""
    best = None
    for px in range(1, ranks + 1):
        for py in range(1, ranks // px + 1):
            if ranks % (px * py):
                continue
            p = (px, py, ranks // (px * py))
            b = [n / q for n, q in zip(shape, p)]
            area = b[0] * b[1] + b[1] * b[2] + b[0] * b[2]
            if best is None or area < best[0]:
                best = (area, p)
    return best[1]


def padded_cells(shape, procs):
    """Padded cells of the largest rank block for a uniform decomposition procs = (px, py, pz)."""
    nx, ny, nz = (math.ceil(n / p) for n, p in zip(shape, procs))
    return (math.ceil((8 + nx + 1) / 8) * 8) * (ny + 2) * (nz + 2)


def memory_bytes(shape, procs, covered, precision="double"):
    ranks = procs[0] * procs[1] * procs[2]
    per_cell = BYTES_PER_CELL_FLOAT if precision == "float" else BYTES_PER_CELL
    return padded_cells(shape, procs) * per_cell * ranks + covered * BYTES_PER_COVERED_CELL


def kernel_name(kernel, precision, throughput):
    """The throughput file's name of `kernel` in `precision`: float storage is measured as "trt+float" where the
    collision computes in float and as "mrt+float-storage" where it computes in double (lbm-bench's names)."""
    if precision == "double":
        return kernel
    names = {r["kernel"] for r in throughput["fluid"]}
    for name in (kernel + "+float", kernel + "+float-storage"):
        if name in names:
            return name
    raise ValueError("throughput file has no float figure for kernel %s (scripts/bench-couple --throughput "
                     "measures both precisions)" % kernel)


def load_throughput(path=None):
    with open(path or DEFAULT_THROUGHPUT) as f:
        return json.load(f)


def coupled_split(entries):
    """(seconds per covered cell, seconds per particle) per LBM step on the entries' ranks: the least-squares split
    of the extra time E = covered c + particles p over the scenes (p = 0 from a single scene or when the fit gives
    p < 0: all of the extra time is then put on the covered cells)."""
    rows = [(e["covered_cells"], e.get("particles", 0),
             (1 / e["mlups_with_particles"] - 1 / e["mlups_without_particles"]) * e["cells"] * 1e-6) for e in entries]
    n_cc = sum(c * c for c, _, _ in rows)
    n_pp = sum(q * q for _, q, _ in rows)
    n_cp = sum(c * q for c, q, _ in rows)
    det = n_cc * n_pp - n_cp * n_cp
    if len(rows) >= 2 and det > 1e-12 * n_cc * n_pp:
        c = (n_pp * sum(c * e for c, _, e in rows) - n_cp * sum(q * e for _, q, e in rows)) / det
        p = (n_cc * sum(q * e for _, q, e in rows) - n_cp * sum(c * e for c, _, e in rows)) / det
        if c > 0 and p >= 0:
            return c, p
    return sum(c * e for c, _, e in rows) / n_cc, 0.0


def rates(throughput, ranks, kernel="trt", method="psm"):
    """(R_fluid, R_covered, R_particle, note): cell updates, covered-cell updates and particle updates per second
    for `ranks` ranks (R_particle inf when the per-particle cost is not resolved by the measurements), and a note
    when extrapolated or when the method's own figures are missing. Beyond the largest measured rank count the
    per-rank rate of that count is scaled linearly (ideal weak scaling: an upper bound on the speed)."""
    fluid = {r["ranks"]: r["mlups"] for r in throughput["fluid"] if r["kernel"] == kernel}
    if not fluid:
        raise ValueError("throughput file has no fluid figure for kernel %s" % kernel)
    notes = []
    coupled = [r for r in throughput["coupled"] if r.get("method", "psm") == method]
    if not coupled:
        notes.append("no coupled figure for method %s: psm's used" % method)
        coupled = [r for r in throughput["coupled"] if r.get("method", "psm") == "psm"]
    known = sorted(set(fluid) & {r["ranks"] for r in coupled})
    if not known:
        raise ValueError("throughput file needs fluid and coupled figures for the same rank count")
    below = [r for r in known if r <= ranks]
    base = max(below) if below else min(known)
    if base != ranks:
        notes.append("rates extrapolated from %d measured rank(s)" % base)
    per_covered, per_particle = coupled_split([r for r in coupled if r["ranks"] == base])
    scale = ranks / base
    # The fluid sweep of another kernel scales with that kernel's rate; the coupling's share does not depend on it.
    return (fluid[base] * 1e6 * scale, scale / per_covered, scale / per_particle if per_particle > 0 else math.inf,
            "; ".join(notes))


def wall_seconds(cells, covered, particles, steps, rate_fluid, rate_covered, rate_particle=math.inf):
    return steps * (cells / rate_fluid + covered / rate_covered + particles / rate_particle)
