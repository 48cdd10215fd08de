//! Linear sloshing: a small free oscillation of the first mode after a gentle sway pulse; its
//! period against linear theory, omega^2 = g k tanh(k h), k = pi / L.

mod common;
use common::*;
use mps_tank::mps::PressureScheme;
use mps_tank::study::validation::ResonantBurst;

fn period(scheme: PressureScheme) -> (f64, f64) {
    let (l, h, l0) = (0.5, 0.25, 0.01);
    let scene = tank(l, h, l0, vec![0.05, l - 0.05]);
    let k = std::f64::consts::PI / l;
    let exact = 2.0 * std::f64::consts::PI / (scene.gravity * k * (k * h).tanh()).sqrt();
    let burst = 3.0 * exact;
    let motion = ResonantBurst {
        amplitude: 0.002,
        omega: 2.0 * std::f64::consts::PI / exact,
        duration: burst,
    };
    let mut s = solver(scene, scheme);
    // Free oscillation after the burst, over three linear periods: the difference of two
    // gauges near the end walls (a clean first-mode signal; the force carries pressure noise).
    let (mut t, mut ts, mut eta) = (0.0, Vec::new(), Vec::new());
    while t < burst + 3.0 * exact {
        t += 0.01;
        s.advance_to(t, &motion)
            .unwrap_or_else(|e| panic!("{scheme:?}: {e}"));
        if t > burst {
            let g = s.measure().gauge_elevation;
            ts.push(t);
            eta.push(g[0] - g[1]);
        }
    }
    let measured = fit_damped_period(&ts, &eta, exact);
    (measured, exact)
}

#[test]
fn first_mode_period_improved() {
    let (m, e) = period(PressureScheme::Improved);
    println!(
        "improved: period {m:.4} s vs linear theory {e:.4} s ({:+.2} %)",
        100.0 * (m - e) / e
    );
    assert!((m - e).abs() / e < 0.03);
}

#[test]
fn first_mode_period_standard() {
    // The standard baseline measured +5.0 % at this resolution (25 layers); it is held to 6 %
    // so that a regression shows, while the 3 % target applies to the improved scheme.
    let (m, e) = period(PressureScheme::Standard);
    println!(
        "standard: period {m:.4} s vs linear theory {e:.4} s ({:+.2} %)",
        100.0 * (m - e) / e
    );
    assert!((m - e).abs() / e < 0.06);
}
