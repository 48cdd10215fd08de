//! Helpers shared by the physics tests: scenes and time series statistics.
#![allow(dead_code, unused_imports)]

use mps_tank::mps::kinematics::{TankKinematics, TankPose, smooth_ramp};
use mps_tank::mps::scene::ParticleScene;
use mps_tank::mps::{PressureScheme, SceneConfig, SchemeOptions, Solver, SolverSettings, Vec2};
use mps_tank::study::validation;
use mps_tank::tank::{Internal, SectionShape, TankGeometry};

/// The settings of `scheme` in `scene` at spacing `l0` (the impact scheme's sound speed follows
/// its fill).
pub fn settings(scheme: PressureScheme, scene: &SceneConfig, l0: f64) -> SolverSettings {
    SolverSettings {
        spacing: l0,
        scheme: SchemeOptions::of(scheme, scene.gravity, scene.fluid_depth),
        ..Default::default()
    }
}

pub fn solver(scene: SceneConfig, scheme: PressureScheme, l0: f64) -> Solver {
    let settings = settings(scheme, &scene, l0);
    Solver::new(scene, settings).expect("valid scene")
}

/// The fluid mass \[kg\] the particles carry in `scene` at spacing `l0`.
pub fn fluid_mass(scene: &SceneConfig, l0: f64) -> f64 {
    ParticleScene::new(scene, l0).fluid_mass()
}

/// A closed tank of length l filled to depth h (height 2h, breadth 1 m, pivot at the bottom
/// centre), the given gauges and no sensors.
pub fn tank(l: f64, h: f64, gauges: Vec<f64>) -> SceneConfig {
    SceneConfig {
        gauges,
        ..validation::tank(l, h)
    }
}

/// A calm tank: length 1 m, depth h, sensors on the left wall at the given heights.
pub fn calm_tank(depth: f64, sensor_z: &[f64]) -> SceneConfig {
    SceneConfig {
        sensors: sensor_z.iter().map(|&z| Vec2::new(0.0, z)).collect(),
        ..tank(1.0, depth, vec![0.1, 0.3, 0.5, 0.7, 0.9])
    }
}

pub use mps_tank::study::signal::{fit_damped_period, mean};

/// Acceleration a0 switched on by a half-cosine over tau, then constant; exact x, v, a.
pub fn uniform_acceleration(a0: f64, tau: f64) -> impl Fn(f64) -> TankKinematics {
    move |t: f64| {
        let k = std::f64::consts::PI / tau;
        let (x, v, a) = if t < tau {
            (
                0.5 * a0 * (t * t / 2.0 + ((k * t).cos() - 1.0) / (k * k)),
                0.5 * a0 * (t - (k * t).sin() / k),
                0.5 * a0 * (1.0 - (k * t).cos()),
            )
        } else {
            let (xt, vt) = (0.5 * a0 * (tau * tau / 2.0 - 2.0 / (k * k)), 0.5 * a0 * tau);
            let d = t - tau;
            (xt + vt * d + 0.5 * a0 * d * d, vt + a0 * d, a0)
        };
        TankKinematics {
            pose: TankPose::new(x, 0.0, 0.0),
            velocity: TankPose::new(v, 0.0, 0.0),
            acceleration: TankPose::new(a, 0.0, 0.0),
        }
    }
}

/// A roll to theta0 by a smooth ramp over tau, then held; exact angle, rate and acceleration.
pub fn roll_and_hold(theta0: f64, tau: f64) -> impl Fn(f64) -> TankKinematics {
    move |t: f64| {
        let (e, de, dde) = smooth_ramp(t, tau);
        TankKinematics {
            pose: TankPose::new(0.0, 0.0, theta0 * e),
            velocity: TankPose::new(0.0, 0.0, theta0 * de),
            acceleration: TankPose::new(0.0, 0.0, theta0 * dde),
        }
    }
}

/// The octagonal LNG-type section of the shaped-tank tests: 1.0 m x 0.7 m, 45-degree chamfers of
/// 0.15 m at the bottom and 0.2 m at the top, filled to 30 % of its height, breadth 1 m, pivot
/// at the bottom centre, no probes.
pub fn octagon_tank() -> SceneConfig {
    SceneConfig {
        tank_length: 1.0,
        tank_height: 0.7,
        tank_breadth: 1.0,
        fluid_depth: 0.21,
        pivot: Vec2::new(0.5, 0.0),
        sensors: vec![],
        gauges: vec![],
        geometry: TankGeometry {
            shape: SectionShape::Chamfered {
                lower: (0.15, 0.15),
                upper: (0.2, 0.2),
            },
            internals: vec![],
        },
        ..Default::default()
    }
}

/// The 1 m x 0.6 m tank filled to 0.3 m with the given internals, breadth 1 m, pivot at the
/// bottom centre, no probes.
pub fn box_with(internals: Vec<Internal>) -> SceneConfig {
    SceneConfig {
        tank_length: 1.0,
        tank_height: 0.6,
        tank_breadth: 1.0,
        fluid_depth: 0.3,
        pivot: Vec2::new(0.5, 0.0),
        sensors: vec![],
        gauges: vec![],
        geometry: TankGeometry {
            shape: SectionShape::Rectangle,
            internals,
        },
        ..Default::default()
    }
}
