//! The tank filled with particles at a spacing ([`ParticleScene`]): validation, then particles.
//!
//! Layout ([`ParticleLayout`]): the spacing is adjusted per direction so that whole numbers of
//! particles fill the tank and the fluid exactly. Fluid particles sit at ((i + 1/2) dx,
//! (k + 1/2) dz) with dx = tank.length / round(tank.length / l0) and dz = fluid.depth /
//! round(fluid.depth / l0); each represents dx dz of liquid, so the fluid's area is the fill's
//! (a column is honoured to within dx / 2). Walls lie exactly on the tank's inner surfaces, half
//! a spacing inside the first boundary layer: the bottom and the roof have the fluid's spacings,
//! the side walls dx across and tank.height / round(tank.height / dz) along. The kernel's
//! spacing l0 is sqrt(dx dz): the particle volume is honest and, as the lattice's anisotropy
//! enters the number density only at second order, n0 of the square lattice holds. The first
//! layer outside the walls carries pressure (wall layer); two dummy layers beyond it complete
//! the particle number density of every fluid particle for a kernel radius up to 3.1 l0 (the
//! wall layer's own lacks 0.2 % at 3.1 l0, see `scheme::KERNEL_RADIUS_RANGE`).

use super::Vec2;
use super::particles::{Particles, WallPatch};
use super::section;
use crate::tank::err;
pub use crate::tank::{SceneConfig, SceneError, Wall, default_probes};

/// Layers of boundary particles: one wall layer and `DUMMY_LAYERS` dummy layers outside it.
pub const DUMMY_LAYERS: i64 = 2;

/// Largest particle count a scene may have (memory and time guard, ~1 GB of state).
pub const MAX_PARTICLES: usize = 2_000_000;

/// How the particles fill a scene: spacings per direction and particle counts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleLayout {
    /// Horizontal spacing: tank.length / `columns` \[m\].
    pub dx: f64,
    /// Vertical spacing of the fluid, the bottom and the roof: fluid.depth / `layers` \[m\].
    pub dz: f64,
    /// Spacing of the side walls along z: tank.height / `wall_rows` \[m\].
    pub wall_dz: f64,
    /// The kernel's spacing sqrt(dx dz) \[m\]: each fluid particle carries l0^2 of liquid.
    pub l0: f64,
    /// Columns along the tank length (boundary and full-length fluid).
    pub columns: i64,
    /// Side-wall particles along the tank height.
    pub wall_rows: i64,
    /// Fluid columns (the whole length, or the dam-break column).
    pub fluid_columns: i64,
    /// Fluid layers.
    pub layers: i64,
}

impl ParticleLayout {
    /// Spacing of a wall's particles along it: dx on the bottom and the roof, wall_dz on the
    /// sides.
    pub fn along(&self, wall: Wall) -> f64 {
        match wall {
            Wall::Bottom | Wall::Top => self.dx,
            Wall::Left | Wall::Right => self.wall_dz,
        }
    }

    /// Spacing across a wall: distance from the wall surface to its first layer is half of it.
    pub fn across(&self, wall: Wall) -> f64 {
        match wall {
            Wall::Bottom | Wall::Top => self.dz,
            Wall::Left | Wall::Right => self.dx,
        }
    }
}

/// Whole particles along a length at about `spacing` apart (at least one).
pub(super) fn count_along(length: f64, spacing: f64) -> i64 {
    ((length / spacing).round() as i64).max(1)
}

/// Largest relative adjustment of the spacing per direction that a scene may need; the fill
/// and tank sizes below guarantee it (1 / (2 N) for N particles along a direction).
pub const MAX_SPACING_ADJUSTMENT: f64 = 0.1;

/// Fewest spacings along the tank length and height.
pub const MIN_TANK_SPACINGS: f64 = 5.0;

/// Fewest spacings across the fluid (depth and column): a thinner layer has no interior.
pub const MIN_FLUID_SPACINGS: f64 = 5.0;

/// The tank of a scene and the particle spacing that fills it: what the particle model builds.
#[derive(Clone, Copy, Debug)]
pub struct ParticleScene<'a> {
    pub tank: &'a SceneConfig,
    /// Initial particle spacing l0 \[m\] asked for (the layout adjusts it per direction).
    pub spacing: f64,
}

impl<'a> ParticleScene<'a> {
    pub fn new(tank: &'a SceneConfig, spacing: f64) -> Self {
        Self { tank, spacing }
    }

    /// The particle layout of this scene (meaningful once `validate` passes).
    pub fn layout(&self) -> ParticleLayout {
        let tank = self.tank;
        let columns = count_along(tank.tank_length, self.spacing);
        let dx = tank.tank_length / columns as f64;
        let layers = count_along(tank.fluid_depth, self.spacing);
        let dz = tank.fluid_depth / layers as f64;
        let wall_rows = count_along(tank.tank_height, dz);
        let column = tank.fill_length();
        ParticleLayout {
            dx,
            dz,
            wall_dz: tank.tank_height / wall_rows as f64,
            l0: (dx * dz).sqrt(),
            columns,
            wall_rows,
            fluid_columns: count_along(column, dx).min(columns),
            layers,
        }
    }

    /// The fluid's length along the bottom as the lattice carries it \[m\].
    pub fn effective_column(&self) -> f64 {
        let l = self.layout();
        l.fluid_columns as f64 * l.dx
    }

    /// Fluid mass \[kg\] for the tank breadth: what the particles carry.
    pub fn fluid_mass(&self) -> f64 {
        let tank = self.tank;
        if let Some(Ok(outline)) = tank.outline() {
            let lay = self.layout();
            let count = section::fluid_count(tank, &outline, &lay) as f64;
            return count * lay.dx * lay.dz * tank.tank_breadth * tank.density;
        }
        self.effective_column() * tank.fluid_depth * tank.tank_breadth * tank.density
    }

    /// Checks every number and says which one is wrong and what is allowed: the geometry
    /// ([`SceneConfig::validate_geometry`]), then the particle spacing against it.
    pub fn validate(&self) -> Result<(), SceneError> {
        if !(self.spacing.is_finite() && self.spacing > 0.0) {
            return Err(err(
                "particle.spacing",
                format!("must be a finite number > 0, got {}", self.spacing),
            ));
        }
        let tank = self.tank;
        tank.validate_geometry()?;
        for (name, len) in [
            ("tank.length", tank.tank_length),
            ("tank.height", tank.tank_height),
        ] {
            let cells = len / self.spacing;
            if cells < MIN_TANK_SPACINGS {
                return Err(err(
                    name,
                    format!(
                        "must be at least {MIN_TANK_SPACINGS} particle spacings ({} m at spacing {}), \
                         got {cells:.2} spacings",
                        MIN_TANK_SPACINGS * self.spacing,
                        self.spacing
                    ),
                ));
            }
        }
        for (name, len) in [
            ("fluid.depth", tank.fluid_depth),
            ("fluid.column_length", tank.column_length),
        ] {
            let spacings = len / self.spacing;
            if len > 0.0 && spacings < MIN_FLUID_SPACINGS - 1e-9 {
                return Err(err(
                    name,
                    format!(
                        "must be at least {MIN_FLUID_SPACINGS} particle spacings ({} m at spacing {}), \
                         got {spacings:.2} spacings: lower particle.spacing",
                        MIN_FLUID_SPACINGS * self.spacing,
                        self.spacing
                    ),
                ));
            }
        }
        let count = self.box_particle_count();
        if count > MAX_PARTICLES {
            return Err(err(
                "particle.spacing",
                format!(
                    "{} gives {count} particles, more than the limit {MAX_PARTICLES}: use a larger spacing",
                    self.spacing
                ),
            ));
        }
        Ok(())
    }

    /// Total particle count the scene builds (fluid, wall and dummy).
    pub fn particle_count(&self) -> usize {
        if let Some(Ok(_)) = self.tank.outline() {
            return self.build_particles().len();
        }
        self.box_particle_count()
    }

    /// The particle count of the tank's box: the rectangle's, and at most that of any section
    /// in the box.
    fn box_particle_count(&self) -> usize {
        let lay = self.layout();
        let (nx, nz) = (lay.columns as f64, lay.wall_rows as f64);
        let fluid = (lay.fluid_columns * lay.layers) as f64;
        let layers = (1 + DUMMY_LAYERS) as f64;
        let boundary = (nx + 2.0 * layers) * (nz + 2.0 * layers) - nx * nz;
        (fluid + boundary).clamp(0.0, 1e18) as usize
    }

    /// Builds the particles at rest in the tank frame (the solver then places them by the pose).
    pub fn build_particles(&self) -> Particles {
        match self.tank.outline() {
            Some(Ok(outline)) => section::build(self.tank, &outline, &self.layout()),
            _ => self.build_rectangle(),
        }
    }

    /// The rectangle's particles: fluid on the lattice, walls on a tensor grid.
    fn build_rectangle(&self) -> Particles {
        let lat = self.layout();
        let (nx, nz) = (lat.columns, lat.wall_rows);
        let h = self.tank.tank_height;
        let mut position = Vec::with_capacity(self.particle_count());
        for k in 0..lat.layers {
            for i in 0..lat.fluid_columns {
                position.push(Vec2::new(
                    (i as f64 + 0.5) * lat.dx,
                    (k as f64 + 0.5) * lat.dz,
                ));
            }
        }

        // Boundary particles on a tensor grid: columns dx apart everywhere; rows wall_dz apart
        // beside the side walls, dz apart below the bottom and above the roof.
        let x_of = |i: i64| (i as f64 + 0.5) * lat.dx;
        let z_of = |k: i64| {
            if k < 0 {
                (k as f64 + 0.5) * lat.dz
            } else if k >= nz {
                h + ((k - nz) as f64 + 0.5) * lat.dz
            } else {
                (k as f64 + 0.5) * lat.wall_dz
            }
        };
        // Depth of a grid point outside the tank: 1 is the wall layer, deeper ones are dummies.
        let depth = |i: i64, k: i64| {
            let dx = if i < 0 {
                -i
            } else if i >= nx {
                i - nx + 1
            } else {
                0
            };
            let dz = if k < 0 {
                -k
            } else if k >= nz {
                k - nz + 1
            } else {
                0
            };
            (dx.max(dz), dx, dz)
        };
        let mut boundary_home = Vec::new();
        let mut wall_normal = Vec::new();
        let mut wall_patch = Vec::new();
        let reach = 1 + DUMMY_LAYERS;
        for layer in 1..=reach {
            for k in -reach..nz + reach {
                for i in -reach..nx + reach {
                    let (d, dx, dz) = depth(i, k);
                    if d != layer {
                        continue;
                    }
                    boundary_home.push(Vec2::new(x_of(i), z_of(k)));
                    if layer == 1 {
                        let n = match (dx > 0, dz > 0) {
                            (true, false) => Vec2::new(if i < 0 { -1.0 } else { 1.0 }, 0.0),
                            (false, true) => Vec2::new(0.0, if k < 0 { -1.0 } else { 1.0 }),
                            _ => Vec2::zeros(),
                        };
                        wall_normal.push(n);
                        wall_patch.push(match Wall::of_normal(n) {
                            Some(w) => WallPatch {
                                edge: w as u32,
                                length: lat.along(w),
                                depth: 0.5 * lat.across(w),
                            },
                            None => WallPatch::default(),
                        });
                    }
                }
            }
        }
        Particles::at_rest(position, boundary_home, wall_normal, wall_patch)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scene_is_valid_and_counts_match() {
        let tank = SceneConfig::default();
        let s = ParticleScene::new(&tank, 0.02);
        s.validate().unwrap();
        let p = s.build_particles();
        assert_eq!(p.len(), s.particle_count());
        assert_eq!(p.n_fluid, 50 * 15);
        assert!((s.fluid_mass() - 0.3 * 1.0 * 0.1 * 1000.0).abs() < 1e-9);
    }

    #[test]
    fn any_tank_is_filled_exactly_with_walls_on_its_surfaces() {
        // SPHERIC Test 10 (0.900 m x 0.508 m, 93 mm) at 5 mm and a 0.92 m x 0.62 m tank filled
        // to 0.465 m at 10 mm: neither size is a multiple of the spacing.
        for (l, h, d, l0) in [(0.9, 0.508, 0.093, 0.005), (0.92, 0.62, 0.465, 0.01)] {
            let tank = SceneConfig {
                tank_length: l,
                tank_height: h,
                fluid_depth: d,
                pivot: Vec2::new(0.5 * l, 0.0),
                sensors: vec![],
                gauges: vec![],
                ..Default::default()
            };
            let s = ParticleScene::new(&tank, l0);
            s.validate().unwrap();
            let lay = s.layout();
            for spacing in [lay.dx, lay.dz, lay.wall_dz] {
                assert!(
                    (spacing / l0 - 1.0).abs() <= MAX_SPACING_ADJUSTMENT,
                    "{lay:?}"
                );
            }
            let p = s.build_particles();
            assert_eq!(p.len(), s.particle_count());
            // Each fluid particle carries l0^2; together they carry the fill.
            let area = p.n_fluid as f64 * lay.l0 * lay.l0;
            assert!((area - l * d).abs() < 1e-9 * l * d, "{area} vs {}", l * d);
            assert!((s.fluid_mass() - 1000.0 * 0.1 * l * d).abs() < 1e-9);
            // The fluid touches the walls half a spacing inside them; the wall layer sits half
            // a spacing outside each surface.
            let fluid = &p.position[..p.n_fluid];
            let (mut lo, mut hi) = (Vec2::repeat(f64::MAX), Vec2::repeat(f64::MIN));
            for q in fluid {
                lo = lo.inf(q);
                hi = hi.sup(q);
            }
            assert!((lo - Vec2::new(0.5 * lay.dx, 0.5 * lay.dz)).norm() < 1e-12);
            assert!((hi - Vec2::new(l - 0.5 * lay.dx, d - 0.5 * lay.dz)).norm() < 1e-12);
            for (k, n) in p.wall_normal.iter().enumerate() {
                let q = p.boundary_home[k];
                let surface = match (n.x, n.y) {
                    (x, _) if x < -0.5 => q.x + 0.5 * lay.dx,
                    (x, _) if x > 0.5 => q.x - 0.5 * lay.dx - l,
                    (_, y) if y < -0.5 => q.y + 0.5 * lay.dz,
                    (_, y) if y > 0.5 => q.y - 0.5 * lay.dz - h,
                    _ => 0.0,
                };
                assert!(surface.abs() < 1e-12, "wall particle {q:?} off its surface");
            }
        }
    }

    #[test]
    fn bad_numbers_name_the_parameter() {
        let check = |s: &SceneConfig, spacing: f64| ParticleScene::new(s, spacing).validate();
        let mut s = SceneConfig {
            fluid_depth: 0.7,
            ..Default::default()
        };
        assert_eq!(check(&s, 0.02).unwrap_err().parameter, "fluid.depth");
        s.fluid_depth = 0.3;
        s.sensors.push(Vec2::new(0.5, 0.3));
        assert_eq!(check(&s, 0.02).unwrap_err().parameter, "sensor[3]");
        s.sensors.pop();
        // A spacing that divides neither size is fine: the lattice adapts.
        check(&s, 0.03).unwrap();
        // A spacing larger than a fifth of the fill, or of a dam-break column.
        let e = check(&s, 0.07).unwrap_err();
        assert_eq!(e.parameter, "fluid.depth", "{e}");
        assert!(e.message.contains("at least 5 particle spacings"), "{e}");
        s.column_length = 0.05;
        assert_eq!(
            check(&s, 0.02).unwrap_err().parameter,
            "fluid.column_length"
        );
        s.column_length = 1.2;
        assert_eq!(
            check(&s, 0.02).unwrap_err().parameter,
            "fluid.column_length"
        );
        s.column_length = 0.0;
        s.tank_length = 0.08;
        s.sensors.clear();
        s.gauges.clear();
        assert_eq!(check(&s, 0.02).unwrap_err().parameter, "tank.length");
        s.tank_length = 1.0;
        assert_eq!(check(&s, 1e-5).unwrap_err().parameter, "particle.spacing");
        assert_eq!(check(&s, -1.0).unwrap_err().parameter, "particle.spacing");
    }
}
