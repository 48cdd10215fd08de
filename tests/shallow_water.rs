//! The shallow-water model beside the linear model: in a shallow fill (fill / length 0.05)
//! rolled by a small angle, both linear theories of the same tank, the forced roll moment's
//! first harmonic must agree within 5 %. (The shallow-water model's own checks, rest, dam
//! breaks, the first period and an accelerated tank, are its unit tests.)

use mps_tank::modal::transfer::Dof;
use mps_tank::modal::{ModalSettings, ModalTank};
use mps_tank::shallow::{ShallowSettings, ShallowTank};
use mps_tank::tank::SceneConfig;
use mps_tank::tank::Vec2;
use mps_tank::tank::kinematics::{Harmonic, TankMotion, TankPose};
use std::f64::consts::PI;

/// The amplitude at omega of `signal` at `times`, by least squares on sin and cos at omega and
/// at `free` (the free mode the start leaves) and a constant.
fn amplitude(times: &[f64], signal: &[f64], omega: f64, free: f64) -> f64 {
    let basis = |t: f64| {
        [
            (omega * t).sin(),
            (omega * t).cos(),
            (free * t).sin(),
            (free * t).cos(),
            1.0,
        ]
    };
    let mut a = nalgebra::SMatrix::<f64, 5, 5>::zeros();
    let mut b = nalgebra::SVector::<f64, 5>::zeros();
    for (t, y) in times.iter().zip(signal) {
        let f = nalgebra::SVector::<f64, 5>::from(basis(*t));
        a += f * f.transpose();
        b += f * *y;
    }
    let c = a.lu().solve(&b).expect("a well-posed fit");
    c[0].hypot(c[1])
}

/// The worst relative difference between the shallow-water model's roll moment and the linear
/// model's, for a 0.1 degree roll at each of `ratios` times the first mode, in a 1 m tank
/// filled to `d`, pivot at the bottom centre.
fn gentle_roll_worst(d: f64, dispersive: bool, ratios: &[f64]) -> f64 {
    let l = 1.0;
    let scene = SceneConfig {
        tank_length: l,
        tank_height: 0.3f64.max(3.0 * d),
        tank_breadth: 0.3,
        fluid_depth: d,
        pivot: Vec2::new(0.5 * l, 0.0),
        sensors: vec![],
        gauges: vec![],
        ..Default::default()
    };
    let linear = ModalTank::new(scene.clone(), ModalSettings::default()).unwrap();
    let sigma = linear.modes()[0].sigma;
    // The free sloshing the start leaves ringing, at the model's own first mode.
    let free = if dispersive {
        sigma
    } else {
        PI / l * (scene.gravity * d).sqrt()
    };
    let mut worst = 0.0f64;
    for &ratio in ratios {
        let omega = ratio * sigma;
        // 0.1 degrees, ramped in over five periods.
        let roll = Harmonic {
            amplitude: TankPose::new(0.0, 0.0, 0.1f64.to_radians()),
            omega,
            ramp: 10.0 * PI / omega,
        };
        let settings = ShallowSettings {
            dispersive,
            ..Default::default()
        };
        let mut shallow = ShallowTank::new(scene.clone(), settings).unwrap();
        shallow.place_rigidly(roll.kinematics(0.0)).unwrap();
        let period = 2.0 * PI / omega;
        let (h, end) = (period / 50.0, 30.0 * period);
        let (mut times, mut moments) = (Vec::new(), Vec::new());
        let steps = (end / h).round() as usize;
        for k in 1..=steps {
            let t = k as f64 * h;
            shallow.advance_to(t, &roll).unwrap();
            if t > 10.0 * period {
                times.push(t - 0.5 * h);
                moments.push(shallow.force_and_moment().1);
            }
        }
        let got = amplitude(&times, &moments, omega, free);
        // A step mean of the harmonic is sinc(omega h / 2) of its amplitude.
        let sinc = (0.5 * omega * h).sin() / (0.5 * omega * h);
        let want = linear.transfer(Dof::Roll, omega).moment.norm() * 0.1f64.to_radians() * sinc;
        let off = got / want - 1.0;
        worst = worst.max(off.abs());
        println!(
            "fill / length {d}, dispersive {dispersive}, {ratio} sigma_1: shallow-water moment \
             {got:.5} N m, linear model {want:.5} ({:+.2} %)",
            100.0 * off
        );
    }
    worst
}

#[test]
fn a_shallow_tank_rolled_gently_gives_the_linear_models_moment() {
    let worst = gentle_roll_worst(0.05, false, &[0.5, 0.7, 1.4]);
    assert!(worst < 0.05, "worst {:.2} %", 100.0 * worst);
}

#[test]
fn with_the_dispersive_correction_a_deeper_fill_rolled_gently_gives_the_linear_models_moment() {
    // The anti-roll tank's fill / length, 0.15, and the default tank's, 0.3, either side of the
    // resonance where the moment is not near its change of sign (docs/fidelity.md).
    let worst = gentle_roll_worst(0.05, true, &[0.5, 0.7, 1.4])
        .max(gentle_roll_worst(0.15, true, &[0.5, 0.8, 1.2]))
        .max(gentle_roll_worst(0.3, true, &[0.5, 0.8]));
    assert!(worst < 0.05, "worst {:.2} %", 100.0 * worst);
}

/// The wall's depth swing (largest less smallest) over periods 30-40 of a roll of `degrees`
/// at the shallow-water resonance pi sqrt(g h) / L, inviscid.
fn resonant_swing(scene: &SceneConfig, degrees: f64) -> f64 {
    let omega = PI / scene.tank_length * (scene.gravity * scene.fluid_depth).sqrt();
    let roll = Harmonic {
        amplitude: TankPose::new(0.0, 0.0, degrees.to_radians()),
        omega,
        ramp: 6.0 * PI / omega,
    };
    let settings = ShallowSettings {
        friction: Some(0.0),
        ..Default::default()
    };
    let mut tank = ShallowTank::new(scene.clone(), settings).unwrap();
    let period = 2.0 * PI / omega;
    let (mut low, mut high) = (f64::MAX, f64::MIN);
    for k in 1..=40 * 100 {
        let t = k as f64 * period / 100.0;
        tank.advance_to(t, &roll).unwrap();
        if t > 30.0 * period {
            let depth = tank.surface_elevation(0.0);
            low = low.min(depth);
            high = high.max(depth);
        }
    }
    high - low
}

#[test]
fn at_resonance_the_bore_grows_as_the_square_root_of_the_roll() {
    // Verhagen & van Wijngaarden (1965, J. Fluid Mech. 22): at the first resonance of shallow
    // water in a rolled container, linear theory's response is unbounded, and a bore forms
    // whose strength grows as the square root of the roll amplitude (the resonant gas-column
    // analogy, Chester 1964). The anti-roll tank's fill, rolled 1 and 4 degrees.
    let scene = SceneConfig {
        tank_length: 0.8,
        tank_height: 0.45,
        tank_breadth: 0.3,
        fluid_depth: 0.12,
        pivot: Vec2::new(0.4, -0.35),
        sensors: vec![],
        gauges: vec![],
        ..Default::default()
    };
    let (small, large) = (resonant_swing(&scene, 1.0), resonant_swing(&scene, 4.0));
    let exponent = (large / small).ln() / 4f64.ln();
    println!(
        "wall depth swing at resonance: 1 degree {small:.4} m, 4 degrees {large:.4} m: \
         exponent {exponent:.3} (theory 0.5)"
    );
    assert!((exponent - 0.5).abs() < 0.1, "{exponent}");
}
