//! A scene from a few numbers: tank, fluid, sensors, gauges. Validation, then particles.
//!
//! Lattice: fluid particles sit at ((i + 1/2) l0, (k + 1/2) l0) inside the tank, so the tank walls
//! lie half a spacing outside the outermost fluid particles and each fluid particle represents
//! exactly l0^2 of liquid. The first layer outside the walls carries pressure (wall layer); two
//! dummy layers beyond it complete the particle number density for re = 2.1 l0.

use super::Vec2;
use super::particles::Particles;
use std::fmt;

/// Layers of boundary particles: one wall layer and `DUMMY_LAYERS` dummy layers outside it.
pub const DUMMY_LAYERS: i64 = 2;

/// Largest particle count a scene may have (memory and time guard, ~1 GB of state).
pub const MAX_PARTICLES: usize = 2_000_000;

/// The physical scene. All lengths in metres, tank frame.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneConfig {
    pub tank_length: f64,
    pub tank_height: f64,
    /// Out-of-plane breadth [m]: forces and moments are for this breadth.
    pub tank_breadth: f64,
    /// Fill depth [m].
    pub fluid_depth: f64,
    /// Length of the fluid column from the left wall [m]; 0 means the whole tank length.
    pub column_length: f64,
    /// Density [kg/m3].
    pub density: f64,
    /// Kinematic viscosity [m2/s].
    pub viscosity: f64,
    /// Gravitational acceleration [m/s2], acting along inertial -z.
    pub gravity: f64,
    /// Pivot of the rotation, tank frame [m].
    pub pivot: Vec2,
    /// Initial particle spacing l0 [m].
    pub spacing: f64,
    /// Wall pressure sensors, tank frame, each on a wall.
    pub sensors: Vec<Vec2>,
    /// Free-surface gauges: x positions in the tank frame.
    pub gauges: Vec<f64>,
}

impl Default for SceneConfig {
    /// A 1 m x 0.6 m tank filled to 0.3 m with water, 0.02 m particles.
    fn default() -> Self {
        Self {
            tank_length: 1.0,
            tank_height: 0.6,
            tank_breadth: 0.1,
            fluid_depth: 0.3,
            column_length: 0.0,
            density: 1000.0,
            viscosity: 1.0e-6,
            gravity: 9.81,
            pivot: Vec2::new(0.5, 0.0),
            spacing: 0.02,
            sensors: vec![Vec2::new(0.0, 0.1), Vec2::new(1.0, 0.1)],
            gauges: vec![0.05, 0.5, 0.95],
        }
    }
}

/// A scene parameter outside its allowed range.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    /// Name of the offending parameter.
    pub parameter: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.parameter, self.message)
    }
}

impl std::error::Error for SceneError {}

fn err(parameter: impl Into<String>, message: impl Into<String>) -> SceneError {
    SceneError {
        parameter: parameter.into(),
        message: message.into(),
    }
}

/// Which tank wall a sensor sits on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wall {
    Left,
    Right,
    Bottom,
    Top,
}

impl SceneConfig {
    /// Lattice cells along the tank length and height.
    pub fn cells(&self) -> (i64, i64) {
        (
            (self.tank_length / self.spacing).round() as i64,
            (self.tank_height / self.spacing).round() as i64,
        )
    }

    /// Fluid lattice cells: columns and layers actually filled.
    pub fn fluid_cells(&self) -> (i64, i64) {
        let col = if self.column_length > 0.0 {
            self.column_length
        } else {
            self.tank_length
        };
        (
            (col / self.spacing).round() as i64,
            (self.fluid_depth / self.spacing).round() as i64,
        )
    }

    /// The fill depth the lattice represents (a whole number of layers) [m].
    pub fn effective_depth(&self) -> f64 {
        self.fluid_cells().1 as f64 * self.spacing
    }

    /// Fluid mass [kg] for the tank breadth.
    pub fn fluid_mass(&self) -> f64 {
        let (cx, cz) = self.fluid_cells();
        (cx * cz) as f64 * self.spacing * self.spacing * self.tank_breadth * self.density
    }

    /// Checks every number and says which one is wrong and what is allowed.
    pub fn validate(&self) -> Result<(), SceneError> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(err(name, format!("must be a finite number > 0, got {v}")))
            }
        };
        positive("particle.spacing", self.spacing)?;
        positive("tank.length", self.tank_length)?;
        positive("tank.height", self.tank_height)?;
        positive("tank.breadth", self.tank_breadth)?;
        positive("fluid.density", self.density)?;
        positive("gravity", self.gravity)?;
        if !(self.viscosity.is_finite() && self.viscosity >= 0.0) {
            return Err(err(
                "fluid.viscosity",
                format!("must be >= 0, got {}", self.viscosity),
            ));
        }
        for (name, len) in [
            ("tank.length", self.tank_length),
            ("tank.height", self.tank_height),
        ] {
            let cells = len / self.spacing;
            if cells < 4.0 {
                return Err(err(
                    name,
                    format!("must be at least 4 particle spacings, got {cells:.2} spacings"),
                ));
            }
            if (cells - cells.round()).abs() > 1e-6 * cells.max(1.0) {
                return Err(err(
                    name,
                    format!(
                        "must be a whole multiple of particle.spacing = {} (it is {cells:.4} spacings; \
                         try spacing {:.6})",
                        self.spacing,
                        len / cells.round().max(1.0)
                    ),
                ));
            }
        }
        if !(self.fluid_depth.is_finite() && self.fluid_depth >= 0.0) {
            return Err(err(
                "fluid.depth",
                format!("must be >= 0, got {}", self.fluid_depth),
            ));
        }
        if self.fluid_depth > self.tank_height + 1e-12 {
            return Err(err(
                "fluid.depth",
                format!(
                    "must be in [0, tank.height = {}], got {}",
                    self.tank_height, self.fluid_depth
                ),
            ));
        }
        if !(self.column_length.is_finite()
            && self.column_length >= 0.0
            && self.column_length <= self.tank_length + 1e-12)
        {
            return Err(err(
                "fluid.column_length",
                format!(
                    "must be in [0, tank.length = {}] (0 = whole length), got {}",
                    self.tank_length, self.column_length
                ),
            ));
        }
        if !(self.pivot.x.is_finite() && self.pivot.y.is_finite()) {
            return Err(err("pivot.x", "pivot coordinates must be finite"));
        }
        for (k, s) in self.sensors.iter().enumerate() {
            if self.wall_of(*s).is_none() {
                return Err(err(
                    format!("sensor[{}]", k + 1),
                    format!(
                        "({}, {}) is not on a wall: need x = 0 or x = {} with 0 <= z <= {}, \
                         or z = 0 or z = {} with 0 <= x <= {}",
                        s.x,
                        s.y,
                        self.tank_length,
                        self.tank_height,
                        self.tank_height,
                        self.tank_length
                    ),
                ));
            }
        }
        for (k, g) in self.gauges.iter().enumerate() {
            if !(g.is_finite() && *g > 0.0 && *g < self.tank_length) {
                return Err(err(
                    format!("gauge[{}].x", k + 1),
                    format!(
                        "must lie inside the tank, 0 < x < {}, got {g}",
                        self.tank_length
                    ),
                ));
            }
        }
        let count = self.particle_count();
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
        let (nx, nz) = (
            self.tank_length / self.spacing,
            self.tank_height / self.spacing,
        );
        let (cx, cz) = (
            (self.column_length.max(0.0) / self.spacing).min(nx),
            (self.fluid_depth.max(0.0) / self.spacing).min(nz),
        );
        let fluid = if self.column_length > 0.0 {
            cx * cz
        } else {
            nx * cz
        };
        let layers = (1 + DUMMY_LAYERS) as f64;
        let boundary = (nx + 2.0 * layers) * (nz + 2.0 * layers) - nx * nz;
        (fluid + boundary).clamp(0.0, 1e18) as usize
    }

    /// The wall a tank-frame point lies on, if any.
    pub fn wall_of(&self, p: Vec2) -> Option<Wall> {
        let tol = 1e-9 + 1e-6 * self.spacing;
        if !(p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        let on_z = p.y >= -tol && p.y <= self.tank_height + tol;
        let on_x = p.x >= -tol && p.x <= self.tank_length + tol;
        if p.x.abs() <= tol && on_z {
            Some(Wall::Left)
        } else if (p.x - self.tank_length).abs() <= tol && on_z {
            Some(Wall::Right)
        } else if p.y.abs() <= tol && on_x {
            Some(Wall::Bottom)
        } else if (p.y - self.tank_height).abs() <= tol && on_x {
            Some(Wall::Top)
        } else {
            None
        }
    }

    /// Builds the particles at rest in the tank frame (the solver then places them by the pose).
    pub fn build_particles(&self) -> Particles {
        let l0 = self.spacing;
        let (nx, nz) = self.cells();
        let (fx, fz) = self.fluid_cells();
        let at = |i: i64, k: i64| Vec2::new((i as f64 + 0.5) * l0, (k as f64 + 0.5) * l0);

        let mut position = Vec::with_capacity(self.particle_count());
        for k in 0..fz.min(nz) {
            for i in 0..fx.min(nx) {
                position.push(at(i, k));
            }
        }
        let n_fluid = position.len();

        // Boundary particles by layer: depth 1 is the wall layer, deeper ones are dummies.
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
        let reach = 1 + DUMMY_LAYERS;
        for layer in 1..=reach {
            for k in -reach..nz + reach {
                for i in -reach..nx + reach {
                    let (d, dx, dz) = depth(i, k);
                    if d != layer {
                        continue;
                    }
                    boundary_home.push(at(i, k));
                    if layer == 1 {
                        let n = match (dx > 0, dz > 0) {
                            (true, false) => Vec2::new(if i < 0 { -1.0 } else { 1.0 }, 0.0),
                            (false, true) => Vec2::new(0.0, if k < 0 { -1.0 } else { 1.0 }),
                            _ => Vec2::zeros(),
                        };
                        wall_normal.push(n);
                    }
                }
            }
        }
        let n_wall = wall_normal.len();
        position.extend_from_slice(&boundary_home);
        let n = position.len();
        Particles {
            velocity: vec![Vec2::zeros(); n],
            pressure: vec![0.0; n],
            position,
            id: (0..n as u32).collect(),
            n_fluid,
            n_wall,
            boundary_home,
            wall_normal,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scene_is_valid_and_counts_match() {
        let s = SceneConfig::default();
        s.validate().unwrap();
        let p = s.build_particles();
        assert_eq!(p.len(), s.particle_count());
        assert_eq!(p.n_fluid, 50 * 15);
        assert!((s.fluid_mass() - 0.3 * 1.0 * 0.1 * 1000.0).abs() < 1e-9);
    }

    #[test]
    fn bad_numbers_name_the_parameter() {
        let mut s = SceneConfig {
            fluid_depth: 0.7,
            ..Default::default()
        };
        assert_eq!(s.validate().unwrap_err().parameter, "fluid.depth");
        s.fluid_depth = 0.3;
        s.sensors.push(Vec2::new(0.5, 0.3));
        assert_eq!(s.validate().unwrap_err().parameter, "sensor[3]");
        s.sensors.pop();
        s.spacing = 0.03;
        assert_eq!(s.validate().unwrap_err().parameter, "tank.length");
        s.spacing = 1e-5;
        assert_eq!(s.validate().unwrap_err().parameter, "particle.spacing");
        s.spacing = -1.0;
        assert_eq!(s.validate().unwrap_err().parameter, "particle.spacing");
    }
}
