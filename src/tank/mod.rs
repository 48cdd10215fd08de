//! The tank, for every model: its inner geometry, its fluid, the pivot it rolls about, the probes
//! on its walls and in its liquid ([`SceneConfig`]), and how it moves ([`kinematics`]). The
//! particle, linear and shallow-water models each take this description; none of them knows
//! another.

pub mod geometry;
pub mod kinematics;
pub mod placement;
pub mod six_dof;

pub use geometry::{Internal, Outline, SectionShape, TankGeometry};

use std::fmt;

/// 2D vectors in the (x, z) plane: x along the tank bottom, z up.
pub type Vec2 = nalgebra::Vector2<f64>;

/// The probes a tank gets where none are placed: they follow the tank's size, so that a scene
/// that changes only the tank has sensors on its walls and gauges inside it.
pub mod default_probes {
    use super::Vec2;

    /// Sensors: four up each side wall (the first four on the left, the next on the right).
    pub const SENSORS: usize = 8;
    /// Their heights as fractions of the tank height (0.05, 0.15, 0.25, 0.45 m in a 0.6 m
    /// tank).
    pub const SENSOR_Z_FRACTION: [f64; 4] = [1.0 / 12.0, 0.25, 5.0 / 12.0, 0.75];
    /// Gauges, as fractions of the tank length.
    pub const GAUGE_X_FRACTION: [f64; 4] = [0.05, 0.35, 0.65, 0.95];

    /// Default sensor k (0-based) of a tank of the given length and height.
    pub fn sensor(k: usize, length: f64, height: f64) -> Vec2 {
        let x = if k < SENSORS / 2 { 0.0 } else { length };
        Vec2::new(x, SENSOR_Z_FRACTION[k % 4] * height)
    }

    /// Default gauge k (0-based) of a tank of the given length.
    pub fn gauge(k: usize, length: f64) -> f64 {
        GAUGE_X_FRACTION[k] * length
    }

    pub fn sensors(length: f64, height: f64) -> Vec<Vec2> {
        (0..SENSORS).map(|k| sensor(k, length, height)).collect()
    }

    pub fn gauges(length: f64) -> Vec<f64> {
        (0..GAUGE_X_FRACTION.len())
            .map(|k| gauge(k, length))
            .collect()
    }
}

/// The physical scene. All lengths in metres, tank frame.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneConfig {
    pub tank_length: f64,
    pub tank_height: f64,
    /// Out-of-plane breadth \[m\]: forces and moments are for this breadth.
    pub tank_breadth: f64,
    /// Fill depth \[m\].
    pub fluid_depth: f64,
    /// Length of the fluid column from the left wall \[m\]; 0 means the whole tank length.
    pub column_length: f64,
    /// Density [kg/m3].
    pub density: f64,
    /// Kinematic viscosity [m2/s].
    pub viscosity: f64,
    /// Gravitational acceleration [m/s2], acting along inertial -z.
    pub gravity: f64,
    /// Pivot of the rotation, tank frame \[m\].
    pub pivot: Vec2,
    /// Wall pressure sensors, tank frame, each on a wall.
    pub sensors: Vec<Vec2>,
    /// Size of each sensor's face along its wall \[m\] (a transducer's diameter), by sensor
    /// index; a missing entry or 0 means one wall spacing (`mps::sensor`).
    pub sensor_sizes: Vec<f64>,
    /// Each sensor's place across the breadth, y \[m\], by sensor index (the 3D tank only; a
    /// missing entry means the centre line, B / 2). A sensor at y = 0 or B with (x, z) inside
    /// the section sits on an end wall.
    pub sensor_breadth: Vec<f64>,
    /// The shape of a 3D sensor's face, `sensor_sizes` its side or diameter.
    pub sensor_face: SensorFace,
    /// Free-surface gauges: x positions in the tank frame.
    pub gauges: Vec<f64>,
    /// Each gauge's place across the breadth, y \[m\], by gauge index (the 3D tank only; a
    /// missing entry means the centre line, B / 2).
    pub gauge_breadth: Vec<f64>,
    /// The section's shape and its internals (baffles, obstacles); the empty rectangle by
    /// default.
    pub geometry: TankGeometry,
}

/// The sensing area of a transducer on a 3D tank's face (in 2D a sensor's face is a segment).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SensorFace {
    #[default]
    Square,
    Round,
}

impl Default for SceneConfig {
    /// A 1 m x 0.6 m tank filled to 0.3 m with water.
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
            sensors: vec![Vec2::new(0.0, 0.1), Vec2::new(1.0, 0.1)],
            sensor_sizes: vec![],
            sensor_breadth: vec![],
            sensor_face: SensorFace::Square,
            gauges: vec![0.05, 0.5, 0.95],
            gauge_breadth: vec![],
            geometry: TankGeometry::default(),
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

pub(crate) fn err(parameter: impl Into<String>, message: impl Into<String>) -> SceneError {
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

impl Wall {
    /// Its outward unit normal, tank frame.
    pub fn outward_normal(self) -> Vec2 {
        match self {
            Wall::Left => Vec2::new(-1.0, 0.0),
            Wall::Right => Vec2::new(1.0, 0.0),
            Wall::Bottom => Vec2::new(0.0, -1.0),
            Wall::Top => Vec2::new(0.0, 1.0),
        }
    }

    /// The wall whose outward normal (tank frame) is `n`; None for a corner (zero normal).
    pub fn of_normal(n: Vec2) -> Option<Wall> {
        if n.x < -0.5 {
            Some(Wall::Left)
        } else if n.x > 0.5 {
            Some(Wall::Right)
        } else if n.y < -0.5 {
            Some(Wall::Bottom)
        } else if n.y > 0.5 {
            Some(Wall::Top)
        } else {
            None
        }
    }
}

impl SceneConfig {
    /// The fill's length along the bottom \[m\]: the column's, or the whole tank's.
    pub fn fill_length(&self) -> f64 {
        if self.column_length > 0.0 {
            self.column_length
        } else {
            self.tank_length
        }
    }

    /// The fill's mass \[kg\] for the tank's breadth, exactly as set.
    pub fn fill_mass(&self) -> f64 {
        if self.geometry.is_rectangle() {
            self.density * self.fill_length() * self.fluid_depth * self.tank_breadth
        } else {
            self.density * self.fill_area() * self.tank_breadth
        }
    }

    /// The fill's area in the section \[m2\]: the liquid's space below fluid.depth (and left of
    /// a dam-break column's end).
    pub fn fill_area(&self) -> f64 {
        match self.outline() {
            Some(Ok(o)) => {
                let below = |poly: &[Vec2]| {
                    let p = geometry::clip_half_plane(poly, Vec2::new(0.0, 1.0), self.fluid_depth);
                    let p = geometry::clip_half_plane(&p, Vec2::new(1.0, 0.0), self.fill_length());
                    geometry::area_and_centroid(&p).0
                };
                below(&o.section) - o.solids.iter().map(|s| below(s)).sum::<f64>()
            }
            _ => self.fill_length() * self.fluid_depth,
        }
    }

    /// The resolved section and internals, None for the empty rectangle (every model's own
    /// case).
    pub fn outline(&self) -> Option<Result<Outline, SceneError>> {
        (!self.geometry.is_rectangle())
            .then(|| self.geometry.outline(self.tank_length, self.tank_height))
    }

    /// The point of the tank's own wall nearest to `p`: where a default sensor goes in a
    /// section whose walls are not the box's (`p` itself in the rectangle or if the shape is
    /// bad, for validation to report).
    pub fn onto_wall(&self, p: Vec2) -> Vec2 {
        let Some(Ok(o)) = self.outline() else {
            return p;
        };
        o.edges
            .iter()
            .filter(|e| e.body == 0)
            .map(|e| {
                let (t, _) = e.local(p);
                e.a + e.tangent() * t.clamp(0.0, e.length())
            })
            .min_by(|a, b| (a - p).norm().total_cmp(&(b - p).norm()))
            .unwrap_or(p)
    }

    /// Refuses a shape other than the empty rectangle, for a model that has only that.
    pub fn require_rectangle(&self, model: &str) -> Result<(), SceneError> {
        if self.geometry.shape != SectionShape::Rectangle {
            return Err(err(
                "tank.shape",
                format!(
                    "the {model} takes only the rectangle; use solver.model = 0 (particles) for this section"
                ),
            ));
        }
        if !self.geometry.internals.is_empty() {
            return Err(err(
                "tank.internals",
                format!(
                    "the {model} takes no internals; use solver.model = 0 (particles) for baffles and obstacles"
                ),
            ));
        }
        Ok(())
    }

    /// Checks the tank, the fill, the pivot and the probes, whatever model fills the tank.
    pub fn validate_geometry(&self) -> Result<(), SceneError> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(err(name, format!("must be a finite number > 0, got {v}")))
            }
        };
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
        if !(self.fluid_depth.is_finite()
            && self.fluid_depth > 0.0
            && self.fluid_depth <= self.tank_height + 1e-12)
        {
            return Err(err(
                "fluid.depth",
                format!(
                    "must be in (0, tank.height = {}], got {}",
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
        let outline = self.outline().transpose()?;
        for (k, s) in self.sensors.iter().enumerate() {
            let on_wall = match &outline {
                Some(o) => o.edge_at(*s, self.wall_tolerance()).is_some(),
                None => self.wall_of(*s).is_some(),
            };
            if on_wall {
                continue;
            }
            let message = if outline.is_some() {
                format!(
                    "({}, {}) lies on no wall of the section or face of an internal",
                    s.x, s.y
                )
            } else {
                format!(
                    "({}, {}) is not on a wall: need x = 0 or x = {} with 0 <= z <= {}, \
                     or z = 0 or z = {} with 0 <= x <= {}",
                    s.x,
                    s.y,
                    self.tank_length,
                    self.tank_height,
                    self.tank_height,
                    self.tank_length
                )
            };
            return Err(err(format!("sensor[{}]", k + 1), message));
        }
        for (k, size) in self.sensor_sizes.iter().enumerate() {
            let longest = self.tank_length.max(self.tank_height);
            if !(size.is_finite() && *size >= 0.0 && *size <= longest) {
                return Err(err(
                    format!("sensor[{}].size", k + 1),
                    format!("must be in [0, {longest}] m (0 = one particle spacing), got {size}"),
                ));
            }
        }
        for (k, g) in self.gauges.iter().enumerate() {
            let misses = outline.as_ref().is_some_and(|o| o.bottom_at(*g).is_none());
            if !(g.is_finite() && *g > 0.0 && *g < self.tank_length) || misses {
                return Err(err(
                    format!("gauge[{}].x", k + 1),
                    format!(
                        "must lie inside the tank, 0 < x < {}, got {g}",
                        self.tank_length
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The numbers that identify the scene, in a fixed order: a model's saved state carries them
    /// (with its own settings after them) and restores only into the same scene.
    pub fn identity(&self) -> Vec<f64> {
        let mut v = vec![
            self.tank_length,
            self.tank_height,
            self.tank_breadth,
            self.fluid_depth,
            self.column_length,
            self.density,
            self.viscosity,
            self.gravity,
            self.pivot.x,
            self.pivot.y,
        ];
        v.extend(self.sensors.iter().flat_map(|p| [p.x, p.y]));
        v.extend(self.sensor_sizes.iter().copied());
        v.extend(self.gauges.iter().copied());
        if !self.geometry.is_rectangle() {
            v.extend(self.geometry.identity());
        }
        v
    }

    /// How far from a wall a point may be and still lie on it: rounding in the caller's
    /// arithmetic, not a real offset \[m\].
    pub fn wall_tolerance(&self) -> f64 {
        1e-9 + 1e-8 * self.tank_length.max(self.tank_height)
    }

    /// The wall a tank-frame point lies on, if any.
    pub fn wall_of(&self, p: Vec2) -> Option<Wall> {
        let tol = self.wall_tolerance();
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
}

/// The fluid a model carries, as a rigid body: its mass, centroid (tank frame) and moment of
/// inertia about the centroid, for the tank's breadth (the particle model's lattice rounds a
/// dam-break column to whole particles and a shaped section to its lattice).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarriedFluid {
    pub mass: f64,
    pub centroid: Vec2,
    /// \[kg m2\]
    pub inertia: f64,
}

impl CarriedFluid {
    /// A rectangular block of liquid `length` along the bottom from the left wall and `depth`
    /// high.
    pub fn block(length: f64, depth: f64, mass: f64) -> Self {
        Self {
            mass,
            centroid: Vec2::new(0.5 * length, 0.5 * depth),
            inertia: mass * (length * length + depth * depth) / 12.0,
        }
    }
}
