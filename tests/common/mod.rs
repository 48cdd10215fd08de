//! Helpers shared by the physics tests: scenes and time series statistics.
#![allow(dead_code, unused_imports)]

use mps_tank::mps::{PressureScheme, SceneConfig, SchemeOptions, Solver, SolverSettings, Vec2};
use mps_tank::study::validation;

/// The settings of `scheme` in `scene` (the impact scheme's sound speed follows its fill).
pub fn settings(scheme: PressureScheme, scene: &SceneConfig) -> SolverSettings {
    SolverSettings {
        scheme: SchemeOptions::of(scheme, scene.gravity, scene.fluid_depth),
        ..Default::default()
    }
}

pub fn solver(scene: SceneConfig, scheme: PressureScheme) -> Solver {
    let settings = settings(scheme, &scene);
    Solver::new(scene, settings).expect("valid scene")
}

/// A closed tank of length l filled to depth h (height 2h, breadth 1 m, pivot at the bottom
/// centre) with spacing l0, the given gauges and no sensors.
pub fn tank(l: f64, h: f64, l0: f64, gauges: Vec<f64>) -> SceneConfig {
    SceneConfig {
        gauges,
        ..validation::tank(l, h, l0)
    }
}

/// A calm tank: length 1 m, depth h, spacing l0, sensors on the left wall at the given heights.
pub fn calm_tank(depth: f64, l0: f64, sensor_z: &[f64]) -> SceneConfig {
    SceneConfig {
        sensors: sensor_z.iter().map(|&z| Vec2::new(0.0, z)).collect(),
        ..tank(1.0, depth, l0, vec![0.1, 0.3, 0.5, 0.7, 0.9])
    }
}

pub use mps_tank::study::signal::{fit_damped_period, mean};
