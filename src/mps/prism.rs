//! Particles for a 3D tank: its section ([`super::section`], any shape with its baffles and
//! obstacles) extruded across the breadth, closed by two end walls.
//!
//! The lattice is the section's, ((i + 1/2) dx, (k + 1/2) dz), times the breadth's,
//! (j + 1/2) dy with dy = B / (whole spacings across B). The liquid's space is the section's
//! times [0, B], so a point's Chebyshev distance to it (in lattice steps) is the larger of its
//! section's distance and its breadth's: the wall layer at one step, dummies at two and three, as
//! in 2D, and a fluid particle beside any face, edge or corner has the complete cubic lattice
//! around it (particle number density n0 at rest).
//!
//! A wall-layer particle next to the liquid along a lattice axis stands for a piece of one face:
//! of an extruded section edge (that edge's 2D share times dy) or of an end wall (the section's
//! area over the points across it). One that touches the liquid only across a diagonal (an edge
//! or corner of the box, a staircase corner) stands for none.

use super::particles::{Particles, WallPatch};
use super::scene::{DUMMY_LAYERS, ParticleLayout, count_along};
use super::section::{BEYOND, CORNER, SectionLattice, in_fill};
use crate::tank::placement::VecD;
use crate::tank::{Outline, SceneConfig, Vec2};

/// The breadth's lattice: `columns` points (j + 1/2) dy across the tank.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BreadthLattice {
    pub columns: i64,
    pub dy: f64,
}

impl BreadthLattice {
    /// Whole spacings of about `l0` across `breadth`.
    pub fn of(breadth: f64, l0: f64) -> Self {
        let columns = count_along(breadth, l0);
        Self {
            columns,
            dy: breadth / columns as f64,
        }
    }

    /// Lattice steps outside [0, B] of column j (0 inside).
    fn layer(&self, j: i64) -> u8 {
        let out = if j < 0 {
            -j
        } else {
            (j - self.columns + 1).max(0)
        };
        u8::try_from(out).unwrap_or(BEYOND)
    }

    fn y(&self, j: i64) -> f64 {
        (j as f64 + 0.5) * self.dy
    }
}

/// The patch edge of the end wall at y = 0 (the section's edges are numbered first).
pub fn near_end(outline: &Outline) -> u32 {
    outline.edges.len() as u32
}

/// The patch edge of the end wall at y = B.
pub fn far_end(outline: &Outline) -> u32 {
    near_end(outline) + 1
}

/// Builds the particles of the extruded section at rest in the tank frame (x along the length,
/// y across the breadth, z up): fluid, then the wall layer, then the dummies.
pub fn build(tank: &SceneConfig, outline: &Outline, lay: &ParticleLayout) -> Particles<3> {
    let section = SectionLattice::new(tank, outline, lay);
    let across = BreadthLattice::of(tank.tank_breadth, lay.l0);
    let reach = 1 + DUMMY_LAYERS;
    let layer = |i: i64, j: i64, k: i64| section.layer_at(i, k).max(across.layer(j));
    let lift = |q: Vec2, j: i64| VecD::<3>::new(q.x, across.y(j), q.y);
    let points = |d: u8| {
        let (section, lay) = (&section, *lay);
        (0..section.rows).flat_map(move |k| {
            (-reach..across.columns + reach).flat_map(move |j| {
                (0..section.columns)
                    .filter(move |&i| layer(i, j, k) == d)
                    .map(move |i| (i, j, k, lift(section.point(&lay, i, k), j)))
            })
        })
    };

    let fluid: Vec<VecD<3>> = points(0)
        .filter(|(i, _, k, _)| in_fill(tank, section.point(lay, *i, *k)))
        .map(|(.., q)| q)
        .collect();

    // The 2D share of each section edge: its face points nearest to it in one breadth column.
    let nearest_edge = |i: i64, k: i64| outline.nearest_edge(section.point(lay, i, k)).0;
    let mut share = vec![0usize; outline.edges.len()];
    for k in 0..section.rows {
        for i in 0..section.columns {
            if section.layer_at(i, k) == 1 && section.is_face(i, k) {
                share[nearest_edge(i, k)] += 1;
            }
        }
    }
    let liquid_points = (0..section.rows)
        .flat_map(|k| (0..section.columns).map(move |i| (i, k)))
        .filter(|&(i, k)| section.layer_at(i, k) == 0)
        .count();
    let end_area = outline.area_below(Vec2::new(0.0, 1.0), tank.tank_height).0;
    let end_patch = end_area / liquid_points.max(1) as f64;

    let mut boundary_home = Vec::new();
    let (mut wall_normal, mut wall_patch) = (Vec::new(), Vec::new());
    for (i, j, k, q) in points(1) {
        boundary_home.push(q);
        let (in_section, in_breadth) = (section.layer_at(i, k), across.layer(j));
        let (normal, patch) = if in_breadth == 0 && section.is_face(i, k) {
            let e = nearest_edge(i, k);
            let edge = &outline.edges[e];
            let patch = WallPatch {
                edge: e as u32,
                length: edge.length() / share[e] as f64 * across.dy,
                depth: edge.local(section.point(lay, i, k)).1.max(0.0),
            };
            (VecD::<3>::new(edge.normal.x, 0.0, edge.normal.y), patch)
        } else if in_section == 0 {
            let (edge, side) = if j < 0 {
                (near_end(outline), -1.0)
            } else {
                (far_end(outline), 1.0)
            };
            let patch = WallPatch {
                edge,
                length: end_patch,
                depth: 0.5 * across.dy,
            };
            (VecD::<3>::new(0.0, side, 0.0), patch)
        } else {
            let corner = WallPatch {
                edge: CORNER,
                ..Default::default()
            };
            (VecD::<3>::zeros(), corner)
        };
        wall_normal.push(normal);
        wall_patch.push(patch);
    }
    for d in 2..=reach as u8 {
        boundary_home.extend(points(d).map(|(.., q)| q));
    }
    Particles::at_rest(fluid, boundary_home, wall_normal, wall_patch)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::kernel::LatticeConstants;
    use crate::mps::neighbours::{self, Pairs};
    use crate::mps::operators::Operators;
    use crate::mps::scene::ParticleScene;
    use crate::tank::{Internal, SectionShape, TankGeometry};

    const L0: f64 = 0.02;

    fn built(tank: &SceneConfig) -> (Particles<3>, Outline, ParticleLayout) {
        let outline = tank
            .geometry
            .outline(tank.tank_length, tank.tank_height)
            .unwrap();
        let lay = ParticleScene::new(tank, L0).layout();
        (build(tank, &outline, &lay), outline, lay)
    }

    /// The number density at rest over n0 of the cubic lattice of every fluid particle whose
    /// kernel does not reach the free surface at `depth`.
    fn densities_over_n0(p: &Particles<3>, radius: f64, depth: f64) -> Vec<f64> {
        let lattice = LatticeConstants::for_lattice(3, L0, radius);
        let list = neighbours::build(&p.position, p.n_fluid, lattice.re * 1.05);
        let pairs = Pairs::build(&p.position, &list, lattice.re);
        let ops = Operators {
            pairs: &pairs,
            lattice,
            n_pressure: p.n_fluid,
        };
        let deep: Vec<f64> = (0..p.n_fluid)
            .filter(|&i| p.position[i].z < depth - lattice.re)
            .map(|i| ops.number_density(i) / lattice.n0)
            .collect();
        assert!(deep.len() > p.n_fluid / 2, "most of the fluid is judged");
        deep
    }

    fn a_box() -> SceneConfig {
        SceneConfig {
            tank_length: 0.5,
            tank_breadth: 0.3,
            tank_height: 0.4,
            fluid_depth: 0.2,
            ..Default::default()
        }
    }

    #[test]
    fn a_box_is_filled_on_the_cubic_lattice_and_walled_on_all_six_faces() {
        let tank = a_box();
        let (p, outline, _) = built(&tank);
        let (nx, ny, nz, layers) = (25, 15, 20, 10);
        assert_eq!(p.n_fluid, nx * ny * layers);
        // The wall layer is the shell one step outside the box's lattice.
        assert_eq!(p.n_wall, (nx + 2) * (ny + 2) * (nz + 2) - nx * ny * nz);
        let shell = |d: usize| (nx + 2 * d) * (ny + 2 * d) * (nz + 2 * d);
        assert_eq!(p.len() - p.n_fluid, shell(3) - nx * ny * nz);
        for radius in [2.1, 3.1] {
            for n in densities_over_n0(&p, radius, tank.fluid_depth) {
                assert!((n - 1.0).abs() < 1e-12, "radius {radius}: n / n0 = {n}");
            }
        }
        // Each face's patches add up to its area; each points out of the liquid, one step
        // behind its surface; edges and corners stand for none.
        let (l, b, h) = (tank.tank_length, tank.tank_breadth, tank.tank_height);
        let mut area = vec![0.0; outline.edges.len() + 2];
        for (k, patch) in p.wall_patch.iter().enumerate() {
            let (q, n) = (p.boundary_home[k], p.wall_normal[k]);
            if patch.edge == CORNER {
                assert_eq!((n, patch.length), (VecD::<3>::zeros(), 0.0));
                continue;
            }
            area[patch.edge as usize] += patch.length;
            assert!((patch.depth - 0.5 * L0).abs() < 1e-12);
            let inside = q - n * L0;
            let within = |v: f64, top: f64| v > 0.0 && v < top;
            assert!(within(inside.x, l) && within(inside.y, b) && within(inside.z, h));
        }
        let perimeter: f64 = outline.edges.iter().map(|e| e.length()).sum();
        let section: f64 = area[..outline.edges.len()].iter().sum();
        assert!((section - perimeter * b).abs() < 1e-12, "{section}");
        for end in [near_end(&outline), far_end(&outline)] {
            assert!((area[end as usize] - l * h).abs() < 1e-12);
        }
    }

    #[test]
    fn a_chamfered_section_with_a_baffle_extrudes_with_a_full_neighbourhood_everywhere() {
        let tank = SceneConfig {
            tank_length: 1.0,
            tank_breadth: 0.1,
            tank_height: 0.6,
            fluid_depth: 0.3,
            geometry: TankGeometry {
                shape: SectionShape::Chamfered {
                    lower: (0.1, 0.1),
                    upper: (0.1, 0.1),
                },
                internals: vec![Internal::Baffle {
                    from: Vec2::new(0.5, 0.0),
                    to: Vec2::new(0.5, 0.16),
                    thickness: 0.08,
                }],
            },
            ..Default::default()
        };
        let (p, outline, lay) = built(&tank);
        let section = super::super::section::fluid_count(&tank, &outline, &lay);
        assert_eq!(p.n_fluid, section * 5, "the section's fluid in 5 columns");
        for n in densities_over_n0(&p, 2.1, tank.fluid_depth) {
            assert!((n - 1.0).abs() < 1e-12, "n / n0 = {n}");
        }
        // The baffle's faces and the chamfers carry patches, lifted into the x-z plane.
        let sloped = p
            .wall_normal
            .iter()
            .filter(|n| n.x != 0.0 && n.z != 0.0 && n.y == 0.0)
            .count();
        assert!(sloped > 0);
    }
}
