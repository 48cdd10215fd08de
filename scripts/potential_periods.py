"""First natural sloshing periods of linear potential flow in shaped tanks, by finite elements:
the independent reference of the particle model's periods in tests/shaped_periods.rs.

    .venv/bin/python scripts/potential_periods.py     # -> tests/data/potential_periods.csv

The potential phi solves Laplace's equation in the still liquid, dphi/dn = 0 on the walls and
on internals, and dphi/dz = (omega^2 / g) phi on the mean free surface (the sloshing
eigenproblem, Faltinsen & Timokha, Sloshing, 2009, ch. 4). Linear triangles on a structured
mesh give K phi = lambda M phi with M the free surface's mass matrix; the interior is condensed
onto the surface (a Schur complement through a sparse LU) and the dense surface problem solved.
Each period is extrapolated from three meshes (h, h / 2, h / 4, the finest 320 x 96 cells, in Richardson's manner with the
observed order), so its error is that of the extrapolation, reported beside it.

Cases: a rectangle (checked against omega^2 = g k tanh(k h)); the octagonal LNG-type section of
tests/shaped_tank.rs (1.0 m x 0.7 m, 0.15 m and 0.2 m chamfers, 30 % fill); the 1 m tank filled
to 0.3 m with a vertical baffle at its middle, standing on the bottom to half the fill's height
or hanging from above the surface down to half the fill's depth, thin (a slit) and 0.04 m thick
(the plate the particle model represents at l0 = 0.01 m).
"""
import math
import os
import sys

import numpy as np
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla

G = 9.81
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "tests", "data", "potential_periods.csv")


class Mesh:
    """Nodes, triangles and the free surface's nodes in order along x."""

    def __init__(self, nodes, triangles, surface):
        self.nodes = np.asarray(nodes, float)
        self.triangles = np.asarray(triangles, int)
        self.surface = list(surface)


def grid_mesh(xs, zs, solid=lambda x, z: False, slit=None):
    """A structured mesh on the lines xs x zs. A cell whose centre is `solid` is left out; `slit`
    = (x, z_lo, z_hi) cuts the liquid along the vertical line x between z_lo and z_hi: nodes on
    it (and at its ends where they touch a boundary) are doubled, one for each side. The free
    surface is the top line zs[-1]."""
    xs, zs = np.asarray(xs), np.asarray(zs)
    ids = {}
    nodes = []

    def node(i, k, side):
        x, z = xs[i], zs[k]
        on_slit = slit is not None and abs(x - slit[0]) < 1e-12 and slit[1] - 1e-12 <= z <= slit[2] + 1e-12
        # The slit's lower tip (inside the liquid) stays one node unless it lies on the bottom.
        if on_slit and abs(z - slit[1]) < 1e-12 and z > zs[0] + 1e-12:
            on_slit = False
        key = (i, k, side if on_slit else 0)
        if key not in ids:
            ids[key] = len(nodes)
            nodes.append((x, z))
        return ids[key]

    triangles = []
    for k in range(len(zs) - 1):
        for i in range(len(xs) - 1):
            xc, zc = 0.5 * (xs[i] + xs[i + 1]), 0.5 * (zs[k] + zs[k + 1])
            if solid(xc, zc):
                continue
            side = -1 if slit is not None and xc < slit[0] else 1
            a, b = node(i, k, side), node(i + 1, k, side)
            c, d = node(i + 1, k + 1, side), node(i, k + 1, side)
            triangles += [(a, b, c), (a, c, d)]
    top = len(zs) - 1
    surface = sorted({ids[key] for key in ids if key[1] == top}, key=lambda n: (nodes[n][0], n))
    return Mesh(nodes, triangles, surface)


def section_mesh(x_left, x_right, depth, nx, nz):
    """A mesh of the liquid below z = depth between x_left(z) and x_right(z) (rows mapped
    between the walls: a section whose walls are single-valued in z)."""
    nodes, triangles = [], []
    for k in range(nz + 1):
        z = depth * k / nz
        a, b = x_left(z), x_right(z)
        nodes += [(a + (b - a) * i / nx, z) for i in range(nx + 1)]
    row = nx + 1
    for k in range(nz):
        for i in range(nx):
            p, q = k * row + i, k * row + i + 1
            r, s = q + row, p + row
            triangles += [(p, q, r), (p, r, s)]
    surface = [nz * row + i for i in range(nx + 1)]
    return Mesh(nodes, triangles, surface)


def first_omega(mesh):
    """The first nonzero sloshing frequency of a mesh [rad/s]."""
    x, z = mesh.nodes[:, 0], mesh.nodes[:, 1]
    t = mesh.triangles
    rows, cols, vals = [], [], []
    for tri in t:
        px, pz = x[tri], z[tri]
        area2 = (px[1] - px[0]) * (pz[2] - pz[0]) - (px[2] - px[0]) * (pz[1] - pz[0])
        # Gradients of the three hat functions.
        bx = np.array([pz[1] - pz[2], pz[2] - pz[0], pz[0] - pz[1]]) / area2
        bz = np.array([px[2] - px[1], px[0] - px[2], px[1] - px[0]]) / area2
        ke = 0.5 * abs(area2) * (np.outer(bx, bx) + np.outer(bz, bz))
        for a in range(3):
            for b in range(3):
                rows.append(tri[a])
                cols.append(tri[b])
                vals.append(ke[a, b])
    n = len(x)
    stiffness = sp.csr_matrix((vals, (rows, cols)), shape=(n, n))
    s = mesh.surface
    m = np.zeros((len(s), len(s)))
    for j in range(len(s) - 1):
        length = abs(x[s[j + 1]] - x[s[j]])
        if length == 0.0:
            continue  # the two sides of a surface-piercing slit
        m[j:j + 2, j:j + 2] += length / 6.0 * np.array([[2.0, 1.0], [1.0, 2.0]])
    interior = np.setdiff1d(np.arange(n), s)
    kii = stiffness[interior][:, interior].tocsc()
    kis = stiffness[interior][:, s].toarray()
    kss = stiffness[s][:, s].toarray()
    schur = kss - kis.T @ spla.splu(kii).solve(kis)
    schur = 0.5 * (schur + schur.T)
    lam = scipy.linalg.eigh(schur, m, eigvals_only=True)
    return math.sqrt(G * sorted(lam)[1])


def extrapolated_period(build, levels=(2, 4, 8)):
    """The period from meshes `build(refinement)` extrapolated to zero mesh size, and the size
    of that extrapolation's last correction (its error estimate)."""
    periods = [2 * math.pi / first_omega(build(r)) for r in levels]
    d1, d2 = periods[0] - periods[1], periods[1] - periods[2]
    if d1 * d2 > 0 and abs(d2) < abs(d1):
        ratio = d1 / d2  # 2^order
        correction = d2 / (ratio - 1.0)
    else:
        correction = abs(d2)
    return periods[-1] - correction, abs(correction), periods


def lines(a, b, n, through=()):
    """n + 1 equally spaced values from a to b plus the given ones, sorted."""
    return np.unique(np.concatenate([np.linspace(a, b, n + 1), np.asarray(through, float)]))


def rectangle(length, depth, base=(40, 12)):
    return lambda r: grid_mesh(lines(0, length, base[0] * r), lines(0, depth, base[1] * r))


def octagon(length, lower, depth, base=(40, 12)):
    left = lambda z: max(0.0, lower - z)
    right = lambda z: min(length, length - lower + z)
    # Rows through the chamfer's top keep its corner on a mesh line.
    def build(r):
        nz = base[1] * r
        return section_mesh(left, right, depth, base[0] * r, nz)
    return build


def baffled(length, depth, x_b, z_lo, z_hi, thickness, base=(40, 12)):
    """A vertical plate at x_b spanning z_lo..z_hi (above the surface: surface-piercing)."""
    half = 0.5 * thickness
    z_top = min(z_hi, depth)
    def build(r):
        xs = lines(0, length, base[0] * r, (x_b - half, x_b + half))
        zs = lines(0, depth, base[1] * r, (z_lo, z_top))
        if thickness == 0.0:
            return grid_mesh(xs, zs, slit=(x_b, z_lo, z_top))
        solid = lambda x, z: abs(x - x_b) < half and z_lo < z < z_hi
        return grid_mesh(xs, zs, solid=solid)
    return build


CASES = {
    "rectangle": ("the 1 m tank filled to 0.3 m", rectangle(1.0, 0.3)),
    "octagon": ("1.0 m x 0.7 m, 0.15 m and 0.2 m chamfers, filled to 0.21 m", octagon(1.0, 0.15, 0.21)),
    "bottom_baffle_thin": ("the 1 m tank filled to 0.3 m, a slit at x = 0.5 m from the bottom to 0.15 m",
                           baffled(1.0, 0.3, 0.5, 0.0, 0.15, 0.0)),
    "bottom_baffle_thick": ("the same, the plate 0.04 m thick", baffled(1.0, 0.3, 0.5, 0.0, 0.15, 0.04)),
    "piercing_baffle_thin": ("the 1 m tank filled to 0.3 m, a slit at x = 0.5 m from 0.15 m through the surface",
                             baffled(1.0, 0.3, 0.5, 0.15, 0.6, 0.0)),
    "piercing_baffle_thick": ("the same, the plate 0.04 m thick", baffled(1.0, 0.3, 0.5, 0.15, 0.6, 0.04)),
}


def main():
    rows = []
    for key, (description, build) in CASES.items():
        period, error, periods = extrapolated_period(build)
        rows.append((key, description, period, error))
        meshes = ", ".join(f"{p:.5f}" for p in periods)
        print(f"{key} ({description}): T1 = {period:.5f} s (+- {error:.1e}; meshes {meshes})")
    exact = 2 * math.pi / math.sqrt(G * math.pi * math.tanh(math.pi * 0.3))
    print(f"rectangle, theory: {exact:.5f} s")
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        f.write("# First natural sloshing periods of linear potential flow (g = 9.81 m/s2) by finite\n")
        f.write("# elements, extrapolated over three meshes: scripts/potential_periods.py. Cases:\n")
        for key, description, _, _ in rows:
            f.write(f"#   {key}: {description}\n")
        f.write("# case period_s extrapolation_error_s\n")
        for key, _, period, error in rows:
            f.write(f"{key} {period:.6f} {error:.1e}\n")
    print(f"wrote {os.path.relpath(OUT)}")


if __name__ == "__main__":
    sys.exit(main())
