//! What a shaped tank costs: microseconds per particle and sub-step of the default smooth
//! scheme in resonant sway at l0 = 0.01 m, for the 1 m x 0.7 m box filled to 0.21 m, the
//! octagonal section with 0.15 m and 0.2 m chamfers, and the box with a 0.04 m x 0.1 m baffle on
//! its bottom. The three run interleaved, round after round, so that a shared machine's drift
//! falls on each alike; the table gives each one's median and its ratio to the box's.
//!
//! `cargo bench --bench shaped_tank`; MPS_BENCH_ROUNDS sets the rounds (default 3),
//! MPS_BENCH_SECONDS the simulated seconds of each run (default 1).

use mps_tank::mps::kinematics::{TankKinematics, TankMotion, TankPose};
use mps_tank::mps::{PressureScheme, SceneConfig, SchemeOptions, Solver, SolverSettings, Vec2};
use mps_tank::tank::{Internal, SectionShape, TankGeometry};
use std::time::Instant;

mod common;

/// Sway of 5 mm at about the tanks' first period (1.5 s), from rest.
struct Sway;

impl TankMotion for Sway {
    fn kinematics(&self, t: f64) -> TankKinematics {
        let w = 2.0 * std::f64::consts::PI / 1.50;
        let a = 0.005;
        TankKinematics {
            pose: TankPose::new(a * (w * t).sin(), 0.0, 0.0),
            velocity: TankPose::new(a * w * (w * t).cos(), 0.0, 0.0),
            acceleration: TankPose::new(-a * w * w * (w * t).sin(), 0.0, 0.0),
        }
    }
}

fn tank(shape: SectionShape, internals: Vec<Internal>) -> SceneConfig {
    SceneConfig {
        tank_length: 1.0,
        tank_height: 0.7,
        tank_breadth: 1.0,
        fluid_depth: 0.21,
        pivot: Vec2::new(0.5, 0.0),
        sensors: vec![Vec2::new(0.0, 0.18), Vec2::new(1.0, 0.18)],
        gauges: vec![0.5],
        geometry: TankGeometry { shape, internals },
        ..Default::default()
    }
}

/// Microseconds per particle (fluid and wall layer, as in `dam_break`) and sub-step of one run.
fn run(scene: &SceneConfig, seconds: f64) -> f64 {
    let settings = SolverSettings {
        spacing: 0.01,
        scheme: SchemeOptions::of(PressureScheme::Smooth, scene.gravity, scene.fluid_depth),
        ..Default::default()
    };
    let mut s = Solver::new(scene.clone(), settings).expect("valid scene");
    let start = Instant::now();
    let steps = (seconds / 0.01).round() as usize;
    for k in 1..=steps {
        s.advance_to(k as f64 * 0.01, &Sway).expect("runs");
    }
    let wall = start.elapsed().as_secs_f64();
    1e6 * wall / (s.substeps_total() as f64 * s.particles().n_active() as f64)
}

fn main() {
    let env = |name: &str, default: f64| {
        std::env::var(name)
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let (rounds, seconds) = (
        env("MPS_BENCH_ROUNDS", 3.0) as usize,
        env("MPS_BENCH_SECONDS", 1.0),
    );
    let cases = [
        ("box", tank(SectionShape::Rectangle, vec![])),
        (
            "octagon",
            tank(
                SectionShape::Chamfered {
                    lower: (0.15, 0.15),
                    upper: (0.2, 0.2),
                },
                vec![],
            ),
        ),
        (
            "baffle",
            tank(
                SectionShape::Rectangle,
                vec![Internal::Baffle {
                    from: Vec2::new(0.5, 0.0),
                    to: Vec2::new(0.5, 0.1),
                    thickness: 0.04,
                }],
            ),
        ),
    ];
    let mut times = vec![Vec::new(); cases.len()];
    for _ in 0..rounds {
        for (k, (_, scene)) in cases.iter().enumerate() {
            times[k].push(run(scene, seconds));
        }
    }
    println!(
        "# shaped tanks: smooth scheme, l0 = 0.01 m, resonant sway, {rounds} interleaved rounds of {seconds} s"
    );
    println!(
        "{:<9} {:>22} {:>12}",
        "tank", "us/particle-sub-step", "vs box"
    );
    let base = common::median(times[0].clone());
    for (k, (name, _)) in cases.iter().enumerate() {
        let m = common::median(times[k].clone());
        println!("{name:<9} {m:>22.3} {:>12.3}", m / base);
    }
}
