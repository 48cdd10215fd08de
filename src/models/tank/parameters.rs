//! MpsTank's parameters: the scene, the model and its settings as a master sets them, and the
//! physics they build at initialisation.

use crate::fmi2::model::LogMessage;
use crate::modal::{self, ModalSettings, ModalTank};
use crate::mps::physics::ParticleTank;
use crate::mps::scene::default_probes;
use crate::mps::scheme::{IMPACT_KERNEL_RADIUS, SMOOTH_KERNEL_RADIUS, SchemeChoice};
use crate::mps::{PressureScheme, SceneConfig, Solver, SolverSettings, Vec2};
use crate::physics::TankPhysics;
use crate::shallow::{self, ShallowSettings, ShallowTank};

pub const N_SENSORS: usize = default_probes::SENSORS;
pub const N_GAUGES: usize = default_probes::GAUGE_X_FRACTION.len();
/// Internals whose loads are outputs (`internal[k].*`); more may stand in the tank.
pub const N_INTERNALS: usize = 4;
/// Points of the surface profile output, equally spaced along the tank.
pub const N_PROFILE: usize = 16;

/// A probe coordinate that is not set: the probe takes its default place for the tank's size.
/// No probe lies at a negative coordinate of the tank frame, so the value cannot mean a place.
pub const FOLLOWS_TANK: f64 = -1.0;

/// The shallow-water model's dispersion error beyond which it warns (fill / length 0.18
/// hydrostatic, 0.6 with the dispersive correction).
pub const SHALLOW_DISPERSION_LIMIT: f64 = 0.05;

/// Most worker threads an instance may ask for.
pub const MAX_THREADS: i32 = 256;

/// Which model stands behind the FMU (`solver.model`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TankModel {
    /// MPS particles: violent flow.
    #[default]
    Particles,
    /// The linear modal tank: smooth sloshing.
    Linear,
    /// Shallow-water equations: shallow fills, bores.
    Shallow,
}

impl TankModel {
    pub const ALL: [TankModel; 3] = [TankModel::Particles, TankModel::Linear, TankModel::Shallow];

    pub fn name(self) -> &'static str {
        match self {
            TankModel::Particles => "particles",
            TankModel::Linear => "linear",
            TankModel::Shallow => "shallow",
        }
    }

    /// One line for the FMU's enumeration.
    pub fn summary(self) -> &'static str {
        match self {
            TankModel::Particles => "MPS particle model",
            TankModel::Linear => "Linear modal potential-flow model",
            TankModel::Shallow => "Nonlinear shallow-water model with bores",
        }
    }

    pub fn index(self) -> i32 {
        self as i32
    }

    pub fn from_index(index: i32) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.index() == index)
    }
}

/// Everything the parameters set, before initialisation.
#[derive(Clone, Debug, PartialEq)]
pub struct TankParameters {
    /// The scene as set: probe coordinates of [`FOLLOWS_TANK`] are filled in from the tank's
    /// size, and the pivot from its offset, by `placed_scene`.
    pub scene: SceneConfig,
    /// The pivot's x from the tank's centre line \[m\] (`pivot.x_from_centre`).
    pub pivot_from_centre: f64,
    /// The particle model's spacing \[m\].
    pub spacing: f64,
    pub scheme: SchemeChoice,
    pub courant: f64,
    pub threads: i32,
    pub model: TankModel,
    pub modes: i32,
    /// Modal damping ratio of the linear model; negative: the laminar estimate.
    pub damping: f64,
    /// Cells of the shallow-water model.
    pub cells: i32,
    /// Friction coefficient of the shallow-water model \[m/s\]; negative: the laminar estimate.
    pub friction: f64,
    /// The shallow-water model's dispersive correction: 1 on, 0 off.
    pub dispersion: i32,
}

impl Default for TankParameters {
    fn default() -> Self {
        let scene = SceneConfig {
            sensors: vec![Vec2::new(FOLLOWS_TANK, FOLLOWS_TANK); N_SENSORS],
            sensor_sizes: vec![0.0; N_SENSORS],
            gauges: vec![FOLLOWS_TANK; N_GAUGES],
            ..SceneConfig::default()
        };
        Self {
            scene,
            pivot_from_centre: 0.0,
            spacing: SolverSettings::default().spacing,
            scheme: SchemeChoice::default(),
            courant: SolverSettings::default().courant,
            threads: 0,
            model: TankModel::default(),
            modes: modal::DEFAULT_MODES as i32,
            damping: -1.0,
            cells: shallow::DEFAULT_CELLS as i32,
            friction: -1.0,
            dispersion: 0,
        }
    }
}

impl TankParameters {
    /// Where sensor k is: each coordinate as set, or its default for this tank.
    pub fn sensor_position(&self, k: usize) -> Vec2 {
        let sc = &self.scene;
        let set = sc.sensors[k];
        let default = default_probes::sensor(k, sc.tank_length, sc.tank_height);
        // Both coordinates left to the tank: on the nearest wall of a shaped section.
        if set == Vec2::new(FOLLOWS_TANK, FOLLOWS_TANK) {
            return sc.onto_wall(default);
        }
        Vec2::new(
            if set.x == FOLLOWS_TANK {
                default.x
            } else {
                set.x
            },
            if set.y == FOLLOWS_TANK {
                default.y
            } else {
                set.y
            },
        )
    }

    /// Where gauge k is: as set, or at its default for this tank.
    pub fn gauge_position(&self, k: usize) -> f64 {
        match self.scene.gauges[k] {
            FOLLOWS_TANK => default_probes::gauge(k, self.scene.tank_length),
            x => x,
        }
    }

    /// Where profile point k is: the middle of the k-th of `N_PROFILE` equal lengths.
    pub fn profile_position(&self, k: usize) -> f64 {
        (k as f64 + 0.5) / N_PROFILE as f64 * self.scene.tank_length
    }

    /// The pivot in the tank frame.
    pub fn pivot(&self) -> Vec2 {
        Vec2::new(
            0.5 * self.scene.tank_length + self.pivot_from_centre,
            self.scene.pivot.y,
        )
    }

    /// The scene the physics gets: every probe at its place for this tank, the gauges followed
    /// by the profile points, the pivot from its offset.
    pub fn placed_scene(&self) -> SceneConfig {
        let gauges = (0..N_GAUGES).map(|k| self.gauge_position(k));
        let profile = (0..N_PROFILE).map(|k| self.profile_position(k));
        SceneConfig {
            sensors: (0..N_SENSORS).map(|k| self.sensor_position(k)).collect(),
            gauges: gauges.chain(profile).collect(),
            pivot: self.pivot(),
            ..self.scene.clone()
        }
    }

    /// What the log says about the setup: where the probes and the pivot are.
    pub fn setup_summary(&self) -> LogMessage {
        let scene = self.placed_scene();
        let sensors: Vec<String> = scene
            .sensors
            .iter()
            .map(|s| format!("({:.4}, {:.4})", s.x, s.y))
            .collect();
        let gauges: Vec<String> = scene.gauges[..N_GAUGES]
            .iter()
            .map(|x| format!("{x:.4}"))
            .collect();
        LogMessage::Info(format!(
            "tank frame: pivot at ({:.4}, {:.4}) m; sensors at {} m; gauges at x = {} m",
            scene.pivot.x,
            scene.pivot.y,
            sensors.join(", "),
            gauges.join(", ")
        ))
    }

    /// The particle model's settings.
    pub fn settings(&self) -> SolverSettings {
        SolverSettings {
            spacing: self.spacing,
            scheme: self
                .scheme
                .options(self.scene.gravity, self.scene.fluid_depth),
            courant: self.courant,
            threads: self.threads.max(0) as usize,
            ..Default::default()
        }
    }

    /// The physics the parameters ask for, at rest at t = 0; the error names the parameter.
    pub fn build_physics(&self) -> Result<Box<dyn TankPhysics>, String> {
        let scene = self.placed_scene();
        match self.model {
            TankModel::Linear => {
                let settings = ModalSettings {
                    modes: self.modes.max(0) as usize,
                    damping_ratio: (self.damping >= 0.0).then_some(self.damping),
                };
                let tank = ModalTank::new(scene, settings).map_err(|e| e.to_string())?;
                Ok(Box::new(tank))
            }
            TankModel::Particles => {
                let solver = Solver::new(scene, self.settings()).map_err(|e| e.to_string())?;
                Ok(Box::new(ParticleTank::new(solver)))
            }
            TankModel::Shallow => {
                let settings = ShallowSettings {
                    cells: self.cells.max(0) as usize,
                    friction: (self.friction >= 0.0).then_some(self.friction),
                    dispersive: self.dispersion == 1,
                    ..Default::default()
                };
                let tank = ShallowTank::new(scene, settings).map_err(|e| e.to_string())?;
                Ok(Box::new(tank))
            }
        }
    }

    /// Settings that run but are likely not what was meant: a sound speed on the smooth
    /// scheme's wide kernel spikes impact peaks, which the impact scheme is for.
    pub fn setup_warnings(&self) -> Vec<LogMessage> {
        let mut warnings = Vec::new();
        let c = &self.scheme;
        let (smooth, impact) = (PressureScheme::Smooth, PressureScheme::Impact);
        if self.model == TankModel::Particles && c.scheme == smooth && c.sound_speed > 0.0 {
            warnings.push(LogMessage::Warning(format!(
                "solver.sound_speed = {} m/s in solver.scheme {} ({}): its kernel of \
                 {SMOOTH_KERNEL_RADIUS} spacings makes impact peaks spiky; for impact peaks set \
                 solver.scheme {} ({}: kernel {IMPACT_KERNEL_RADIUS}, the pair collision and a \
                 sound speed from the fill)",
                c.sound_speed,
                smooth.index(),
                smooth.name(),
                impact.index(),
                impact.name(),
            )));
        }
        let error = shallow::dispersion_error(&self.scene, self.dispersion == 1);
        if self.model == TankModel::Shallow && error.abs() > SHALLOW_DISPERSION_LIMIT {
            warnings.push(LogMessage::Warning(format!(
                "fluid.depth / tank.length = {:.3}: the fill is deep for the shallow-water \
                 model, whose first mode rings {:+.1} % off linear theory here \
                 (shallow.dispersion_error); solver.model = 1 (linear) or 0 (particles) holds it",
                self.scene.fluid_depth / self.scene.tank_length,
                100.0 * error
            )));
        }
        warnings
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unset_probes_and_the_pivot_follow_the_tank_and_each_coordinate_is_set_alone() {
        let mut p = TankParameters::default();
        p.scene.tank_length = 0.8;
        p.scene.tank_height = 0.45;
        let scene = p.placed_scene();
        assert_eq!(scene.sensors[5], Vec2::new(0.8, 0.25 * 0.45));
        assert_eq!(scene.gauges[3], 0.95 * 0.8);
        assert_eq!(scene.pivot, Vec2::new(0.4, 0.0));
        assert_eq!(scene.gauges.len(), N_GAUGES + N_PROFILE);
        assert_eq!(scene.gauges[N_GAUGES], 0.8 / 32.0);
        // Setting z keeps the default x of this tank (the right wall), whatever its length.
        p.scene.sensors[5].y = 0.2;
        p.scene.tank_length = 0.9;
        assert_eq!(p.placed_scene().sensors[5], Vec2::new(0.9, 0.2));
        assert_eq!(p.placed_scene().sensors[4], Vec2::new(0.9, 0.45 / 12.0));
        p.scene.gauges[0] = 0.3;
        assert_eq!(p.placed_scene().gauges[0], 0.3);
        assert_eq!(p.placed_scene().gauges[1], 0.35 * 0.9);
        // A pivot 0.35 m below the bottom and 0.1 m right of the centre line.
        p.pivot_from_centre = 0.1;
        p.scene.pivot.y = -0.35;
        assert_eq!(p.placed_scene().pivot, Vec2::new(0.55, -0.35));
        let LogMessage::Info(summary) = p.setup_summary() else {
            panic!("an info line")
        };
        assert!(summary.contains("pivot at (0.5500, -0.3500)"), "{summary}");
    }

    #[test]
    fn the_scheme_choice_reaches_the_solver_settings() {
        let mut p = TankParameters::default();
        assert_eq!(p.settings().scheme, crate::mps::SchemeOptions::smooth());
        p.scheme = SchemeChoice {
            scheme: PressureScheme::Impact,
            kernel_radius: 2.1,
            ..Default::default()
        };
        p.courant = 0.3;
        p.threads = 2;
        let s = p.settings();
        let rule = crate::mps::scheme::impact_sound_speed(9.81, 0.3);
        assert_eq!(s.scheme.sound_speed, Some(rule));
        assert_eq!(s.scheme.kernel_radius, 2.1);
        assert_eq!((s.courant, s.threads), (0.3, 2));
    }

    #[test]
    fn bad_parameters_are_refused_by_name_when_the_physics_is_built() {
        for (model, what) in [
            (TankModel::Particles, "fluid.depth"),
            (TankModel::Linear, "fluid.depth"),
        ] {
            let mut p = TankParameters {
                model,
                ..Default::default()
            };
            p.scene.fluid_depth = 0.7;
            let e = p
                .build_physics()
                .err()
                .expect("a fill above the roof is refused");
            assert!(e.contains(what), "{model:?}: {e}");
        }
        let p = TankParameters {
            courant: 0.0,
            ..Default::default()
        };
        let e = p
            .build_physics()
            .err()
            .expect("a Courant number of 0 is refused");
        assert!(e.contains("solver.courant"), "{e}");
    }

    #[test]
    fn a_sound_speed_in_the_smooth_scheme_is_warned_about() {
        let mut p = TankParameters::default();
        assert!(p.setup_warnings().is_empty());
        p.scheme.sound_speed = 8.0;
        let w = p.setup_warnings();
        assert!(matches!(&w[..], [LogMessage::Warning(m)] if m.contains("solver.scheme 3")));
        p.scheme.scheme = PressureScheme::Impact;
        assert!(p.setup_warnings().is_empty());
    }
}
