//! MpsTank's parameters: the scene, the model and its settings as a master sets them, and the
//! physics they build at initialisation.

use crate::fmi2::model::LogMessage;
use crate::modal::{self, ModalSettings, ModalTank};
use crate::mps::physics::ParticleTank;
use crate::mps::scene::default_probes;
use crate::mps::scheme::{IMPACT_KERNEL_RADIUS, SMOOTH_KERNEL_RADIUS, SchemeChoice};
use crate::mps::{PressureScheme, SceneConfig, Solver, SolverSettings, Vec2};
use crate::physics::TankPhysics;

pub const N_SENSORS: usize = default_probes::SENSORS;
pub const N_GAUGES: usize = default_probes::GAUGE_X_FRACTION.len();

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
}

impl TankModel {
    pub const ALL: [TankModel; 2] = [TankModel::Particles, TankModel::Linear];

    pub fn name(self) -> &'static str {
        match self {
            TankModel::Particles => "particles",
            TankModel::Linear => "linear",
        }
    }

    /// One line for the FMU's enumeration.
    pub fn summary(self) -> &'static str {
        match self {
            TankModel::Particles => "MPS particle model",
            TankModel::Linear => "Linear modal potential-flow model",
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
    /// The scene as set; unplaced probes are filled in from the tank's size (`placed_scene`).
    pub scene: SceneConfig,
    /// Which sensors (x or z) and gauges the master placed.
    pub sensor_placed: [bool; N_SENSORS],
    pub gauge_placed: [bool; N_GAUGES],
    pub scheme: SchemeChoice,
    pub courant: f64,
    pub threads: i32,
    pub model: TankModel,
    pub modes: i32,
    /// Modal damping ratio of the linear model; negative: the laminar estimate.
    pub damping: f64,
}

impl Default for TankParameters {
    fn default() -> Self {
        let d = SceneConfig::default();
        let mut scene = d.clone();
        scene.sensors = default_probes::sensors(d.tank_length, d.tank_height);
        scene.gauges = default_probes::gauges(d.tank_length);
        scene.sensor_sizes = vec![0.0; N_SENSORS];
        Self {
            scene,
            sensor_placed: [false; N_SENSORS],
            gauge_placed: [false; N_GAUGES],
            scheme: SchemeChoice::default(),
            courant: SolverSettings::default().courant,
            threads: 0,
            model: TankModel::default(),
            modes: modal::DEFAULT_MODES as i32,
            damping: -1.0,
        }
    }
}

impl TankParameters {
    /// Where sensor k is: as placed, or at its default for this tank.
    pub fn sensor_position(&self, k: usize) -> Vec2 {
        let sc = &self.scene;
        if self.sensor_placed[k] {
            sc.sensors[k]
        } else {
            default_probes::sensor(k, sc.tank_length, sc.tank_height)
        }
    }

    /// Places one coordinate of sensor k (`axis` 0: x, 1: z); the other keeps its current
    /// value (its default for this tank until set).
    pub fn place_sensor(&mut self, k: usize, axis: usize, value: f64) {
        if !self.sensor_placed[k] {
            self.scene.sensors[k] = self.sensor_position(k);
            self.sensor_placed[k] = true;
        }
        self.scene.sensors[k][axis] = value;
    }

    /// Where gauge k is: as placed, or at its default for this tank.
    pub fn gauge_position(&self, k: usize) -> f64 {
        if self.gauge_placed[k] {
            self.scene.gauges[k]
        } else {
            default_probes::gauge(k, self.scene.tank_length)
        }
    }

    pub fn place_gauge(&mut self, k: usize, x: f64) {
        self.gauge_placed[k] = true;
        self.scene.gauges[k] = x;
    }

    /// The scene with every probe the master did not place put at its default for this tank.
    pub fn placed_scene(&self) -> SceneConfig {
        SceneConfig {
            sensors: (0..N_SENSORS).map(|k| self.sensor_position(k)).collect(),
            gauges: (0..N_GAUGES).map(|k| self.gauge_position(k)).collect(),
            ..self.scene.clone()
        }
    }

    /// The particle model's settings.
    pub fn settings(&self) -> SolverSettings {
        SolverSettings {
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
        warnings
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unplaced_probes_follow_the_tank_and_one_coordinate_places_a_sensor() {
        let mut p = TankParameters::default();
        p.scene.tank_length = 0.8;
        p.scene.tank_height = 0.45;
        let scene = p.placed_scene();
        assert_eq!(scene.sensors[5], Vec2::new(0.8, 0.25 * 0.45));
        assert_eq!(scene.gauges[3], 0.95 * 0.8);
        // Setting z keeps the default x of this tank (the right wall) and pins the sensor.
        p.place_sensor(5, 1, 0.2);
        p.scene.tank_length = 0.9;
        assert_eq!(p.placed_scene().sensors[5], Vec2::new(0.8, 0.2));
        assert_eq!(p.placed_scene().sensors[4], Vec2::new(0.9, 0.45 / 12.0));
        p.place_gauge(0, 0.3);
        assert_eq!(p.placed_scene().gauges[0], 0.3);
        assert_eq!(p.placed_scene().gauges[1], 0.35 * 0.9);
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
