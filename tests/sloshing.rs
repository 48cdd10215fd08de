//! Linear sloshing: small free oscillations of the first mode after gentle resonant sway bursts;
//! the ensemble-mean period against linear theory, omega^2 = g k tanh(k h), k = pi / L. The
//! measurement (signal, fit, ensemble) is `study::validation::sloshing_periods`, shared with
//! the accuracy chart.

mod common;
use common::*;
use mps_tank::mps::PressureScheme;
use mps_tank::study::validation::{self, SloshingPeriods, sloshing_periods_in};

fn run(scheme: PressureScheme) -> SloshingPeriods {
    run_in(validation::tank(0.5, 0.25), scheme)
}

/// At l0 = 0.01 m.
fn run_in(scene: mps_tank::mps::SceneConfig, scheme: PressureScheme) -> SloshingPeriods {
    let settings = settings(scheme, &scene, 0.01);
    let r = sloshing_periods_in(scene, settings).unwrap_or_else(|e| panic!("{scheme:?}: {e}"));
    let each: Vec<String> = r
        .periods
        .iter()
        .map(|p| format!("{:+.2} %", 100.0 * (p - r.exact) / r.exact))
        .collect();
    println!(
        "{scheme:?}: mean period {:.4} s vs linear theory {:.4} s ({:+.2} %); runs {}",
        r.mean(),
        r.exact,
        100.0 * r.mean_error(),
        each.join(", ")
    );
    r
}

#[test]
fn first_mode_period_improved() {
    let r = run(PressureScheme::Improved);
    assert!(r.mean_error().abs() < 0.03);
}

#[test]
fn first_mode_period_smooth() {
    let r = run(PressureScheme::Smooth);
    assert!(r.mean_error().abs() < 0.03);
}

#[test]
fn first_mode_period_standard() {
    // The standard baseline (-0.5 %) is held to 6 % so that a regression shows; the 3 % target
    // applies to the improved and smooth schemes.
    let r = run(PressureScheme::Standard);
    assert!(r.mean_error().abs() < 0.06);
}

#[test]
fn first_mode_period_in_a_tank_that_is_no_multiple_of_the_spacing() {
    // 0.537 m x 0.494 m filled to 0.247 m at 0.01 m: the lattice adapts (dx = 0.537 / 54,
    // dz = 0.247 / 25); the period is held to the same 3 % as in the 0.5 m tank.
    for scheme in [PressureScheme::Improved, PressureScheme::Smooth] {
        let r = run_in(validation::tank(0.537, 0.247), scheme);
        assert!(r.mean_error().abs() < 0.03, "{scheme:?}");
    }
}

/// The first mode's numerical damping in the default scheme and the FMU's default tank (1 m,
/// 0.3 m deep; `validation::sloshing_damping`, the chart's `sloshing-damping` case) falls as
/// the spacing halves from depth / 15 to depth / 30 (issue 48). It stays an order above the
/// laminar estimate the linear model takes (docs/validation.md#the-first-modes-damping).
#[test]
fn first_mode_damping_falls_with_resolution_in_the_default_scheme() {
    let scheme = PressureScheme::Smooth;
    let zeta: Vec<f64> = [0.02, 0.01]
        .into_iter()
        .map(|l0| {
            let settings = settings(scheme, &validation::tank(1.0, 0.3), l0);
            let d = validation::sloshing_damping(settings).unwrap_or_else(|e| panic!("{e}"));
            println!(
                "{scheme:?} at l0 = {l0}: damping ratio {:.4} (runs {:?}), {:.1} times the \
                 laminar {:.4} with the default side walls, {:.0} times {:.5} without",
                d.mean(),
                d.runs.damping_ratios,
                d.mean() / d.laminar,
                d.laminar,
                d.mean() / d.laminar_2d,
                d.laminar_2d
            );
            d.mean()
        })
        .collect();
    assert!(
        zeta[1] < zeta[0],
        "damping ratio {:.4} at 0.01 m, {:.4} at 0.02 m",
        zeta[1],
        zeta[0]
    );
}
