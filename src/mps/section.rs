//! Particles for a section of any shape, with baffles and obstacles ([`crate::tank::Outline`]).
//!
//! One lattice serves the liquid and the walls: the fluid lattice of the rectangle,
//! ((i + 1/2) dx, (k + 1/2) dz), continued over the tank's box and beyond it. A lattice point in
//! the liquid's space below the fill is a fluid particle; one outside that space (in the tank's
//! wall or in an internal) within three lattice steps (Chebyshev) of it is a boundary particle:
//! the wall layer at one step, dummies at two and three, as around the rectangle. A fluid
//! particle next to a sloped wall, a corner or a plate therefore has the complete square lattice
//! around it, so its particle number density at rest is n0 and the hydrostatic pressure holds
//! there as it does in the bulk; a sloped wall is the lattice's staircase, its surface the
//! polygon's edge.
//!
//! Each wall-layer particle next to the liquid along a lattice axis stands for a share of its
//! nearest edge (the edge's length over the number of such particles nearest to it), at its
//! own distance behind the surface. One that touches the liquid only across a diagonal (the
//! inner corner of a step, or of the rectangle) stands for none: it lies about a spacing and a
//! half behind the surface and its pressure, with fewer liquid neighbours, is no sample of the
//! wall's.

use super::Vec2;
use super::particles::{Particles, WallPatch};
use super::scene::{DUMMY_LAYERS, ParticleLayout};
use crate::tank::{Outline, SceneConfig};

/// The lattice of a section: where its points are and which is which.
pub(super) struct SectionLattice {
    /// First column and row (negative: outside the box).
    i0: i64,
    k0: i64,
    pub(super) columns: i64,
    pub(super) rows: i64,
    /// 0 in the liquid's space, d for a point d Chebyshev steps outside it (up to the dummy
    /// layers' reach), `u8::MAX` beyond.
    layer: Vec<u8>,
}

pub(super) const BEYOND: u8 = u8::MAX;

impl SectionLattice {
    pub(super) fn new(tank: &SceneConfig, outline: &Outline, lay: &ParticleLayout) -> Self {
        let reach = 1 + DUMMY_LAYERS;
        let rows_in_box = (tank.tank_height / lay.dz).ceil() as i64;
        let (i0, k0) = (-reach, -reach);
        let columns = lay.columns + 2 * reach;
        let rows = rows_in_box + 2 * reach;
        let mut lattice = Self {
            i0,
            k0,
            columns,
            rows,
            layer: vec![BEYOND; (columns * rows) as usize],
        };
        // A point on a wall surface (within rounding) is wall: which side of an edge the
        // crossing test puts it on depends on the edge's direction, and a section symmetric
        // about its centre line must be filled symmetrically.
        let on_surface = tank.wall_tolerance();
        for k in 0..rows {
            for i in 0..columns {
                let q = lattice.point(lay, i, k);
                if outline.in_domain(q) && outline.nearest_edge(q).1 > on_surface {
                    lattice.layer[(k * columns + i) as usize] = 0;
                }
            }
        }
        // Grow the boundary one Chebyshev step at a time.
        for d in 1..=reach as u8 {
            let before = lattice.layer.clone();
            for k in 0..rows {
                for i in 0..columns {
                    let at = (k * columns + i) as usize;
                    if before[at] != BEYOND {
                        continue;
                    }
                    let touches = (-1..=1).any(|dk| {
                        (-1..=1).any(|di| {
                            let (ii, kk) = (i + di, k + dk);
                            (0..columns).contains(&ii)
                                && (0..rows).contains(&kk)
                                && before[(kk * columns + ii) as usize] == d - 1
                        })
                    });
                    if touches {
                        lattice.layer[at] = d;
                    }
                }
            }
        }
        lattice
    }

    /// The tank-frame position of lattice point (i, k), counted from (i0, k0).
    pub(super) fn point(&self, lay: &ParticleLayout, i: i64, k: i64) -> Vec2 {
        Vec2::new(
            ((i + self.i0) as f64 + 0.5) * lay.dx,
            ((k + self.k0) as f64 + 0.5) * lay.dz,
        )
    }

    /// For each wall-layer point in lattice order, whether a liquid point lies next to it along
    /// a lattice axis (a face of the wall); one that touches the liquid only across a diagonal
    /// is a corner of the staircase, as the rectangle's corners are.
    fn faces_in_layer_one(&self) -> impl Iterator<Item = bool> + '_ {
        (0..self.rows).flat_map(move |k| {
            (0..self.columns)
                .filter(move |&i| self.layer_at(i, k) == 1)
                .map(move |i| self.is_face(i, k))
        })
    }

    /// The layer of lattice point (i, k): 0 in the liquid's space, `BEYOND` off the lattice.
    pub(super) fn layer_at(&self, i: i64, k: i64) -> u8 {
        if (0..self.columns).contains(&i) && (0..self.rows).contains(&k) {
            self.layer[(k * self.columns + i) as usize]
        } else {
            BEYOND
        }
    }

    /// Whether a liquid point lies next to point (i, k) along a lattice axis.
    pub(super) fn is_face(&self, i: i64, k: i64) -> bool {
        [(i - 1, k), (i + 1, k), (i, k - 1), (i, k + 1)]
            .iter()
            .any(|&(ii, kk)| self.layer_at(ii, kk) == 0)
    }

    fn points_in_layer(&self, lay: &ParticleLayout, d: u8) -> impl Iterator<Item = Vec2> + '_ {
        let lay = *lay;
        (0..self.rows).flat_map(move |k| {
            (0..self.columns)
                .filter(move |&i| self.layer[(k * self.columns + i) as usize] == d)
                .map(move |i| self.point(&lay, i, k))
        })
    }
}

/// The edge of a wall-layer particle at a corner of the staircase: it stands for no wall.
pub const CORNER: u32 = u32::MAX;

/// Whether a point of the liquid's space starts as liquid: below the fill and within the
/// dam-break column.
pub(super) fn in_fill(tank: &SceneConfig, q: Vec2) -> bool {
    q.y < tank.fluid_depth && q.x < tank.fill_length()
}

/// Fluid particles of the section (the count the particle model carries).
pub fn fluid_count(tank: &SceneConfig, outline: &Outline, lay: &ParticleLayout) -> usize {
    let lattice = SectionLattice::new(tank, outline, lay);
    lattice
        .points_in_layer(lay, 0)
        .filter(|q| in_fill(tank, *q))
        .count()
}

/// Builds the particles of a section at rest in the tank frame: fluid, then the wall layer,
/// then the dummies, each in lattice order.
pub fn build(tank: &SceneConfig, outline: &Outline, lay: &ParticleLayout) -> Particles {
    let lattice = SectionLattice::new(tank, outline, lay);
    let fluid: Vec<Vec2> = lattice
        .points_in_layer(lay, 0)
        .filter(|q| in_fill(tank, *q))
        .collect();
    let wall: Vec<Vec2> = lattice.points_in_layer(lay, 1).collect();
    let faces: Vec<bool> = lattice.faces_in_layer_one().collect();
    let nearest: Vec<usize> = wall.iter().map(|q| outline.nearest_edge(*q).0).collect();
    let mut share = vec![0usize; outline.edges.len()];
    for (&e, _) in nearest.iter().zip(&faces).filter(|f| *f.1) {
        share[e] += 1;
    }
    let mut wall_normal = Vec::with_capacity(wall.len());
    let mut wall_patch = Vec::with_capacity(wall.len());
    for ((q, &e), &face) in wall.iter().zip(&nearest).zip(&faces) {
        let edge = &outline.edges[e];
        if !face {
            wall_normal.push(Vec2::zeros());
            wall_patch.push(WallPatch {
                edge: CORNER,
                ..Default::default()
            });
            continue;
        }
        wall_normal.push(edge.normal);
        wall_patch.push(WallPatch {
            edge: e as u32,
            length: edge.length() / share[e] as f64,
            depth: edge.local(*q).1.max(0.0),
        });
    }
    let mut boundary_home = wall;
    for d in 2..=(1 + DUMMY_LAYERS) as u8 {
        boundary_home.extend(lattice.points_in_layer(lay, d));
    }
    Particles::at_rest(fluid, boundary_home, wall_normal, wall_patch)
}

/// The narrowest internal and the narrowest gap of liquid between solids that particles at
/// `spacing` with a kernel of `kernel_radius` spacings represent: a plate must keep its two
/// faces' wall layers out of each other's kernels (so no pressure passes through it), and a
/// gap must hold two particles across. Returns the internal (1-based), what is too thin and
/// the least size \[m\].
pub fn thinnest_feature(
    tank: &SceneConfig,
    outline: &Outline,
    spacing: f64,
    kernel_radius: f64,
) -> Option<(usize, &'static str, f64)> {
    let plate = (kernel_radius.floor() + 2.0) * spacing;
    let gap = 2.0 * spacing;
    let tol = tank.wall_tolerance();
    for (k, internal) in tank.geometry.internals.iter().enumerate() {
        if internal.thinnest() < plate - tol {
            return Some((k + 1, "thickness", plate));
        }
        let solid = &outline.solids[k];
        let apart = outline
            .edges
            .iter()
            .filter(|e| e.body != k + 1)
            .flat_map(|e| solid.iter().map(move |p| e.distance(*p)))
            .fold(f64::INFINITY, f64::min);
        if apart > tol && apart < gap {
            return Some((k + 1, "gap to the nearest wall or internal", gap));
        }
    }
    None
}
