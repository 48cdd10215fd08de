//! First natural sloshing periods of shaped tanks against linear potential flow computed
//! independently by finite elements (`tests/data/potential_periods.csv`, from
//! `scripts/potential_periods.py`): the octagonal LNG-type section, and the 1 m tank filled to
//! 0.3 m with a 0.04 m plate at its middle standing on the bottom to 0.15 m, or hanging from the
//! roof to 0.15 m above the bottom (surface-piercing). Each is the mean of a small ensemble of
//! free decays after resonant sway bursts (`study::validation::sloshing_periods_near`), smooth
//! scheme at l0 = 0.01 m, within 3 %.

mod common;
use common::*;
use mps_tank::mps::{PressureScheme, SceneConfig, Vec2};
use mps_tank::study::validation::sloshing_periods_near;
use mps_tank::tank::Internal;

/// Burst amplitudes of the ensemble's members \[m\].
const MEMBERS: [f64; 3] = [0.0090, 0.0098, 0.0106];

/// The potential-flow period of a case of the data file.
fn potential_period(case: &str) -> f64 {
    let text = include_str!("data/potential_periods.csv");
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .find_map(|l| {
            let mut f = l.split_whitespace();
            (f.next() == Some(case)).then(|| f.next().unwrap().parse().unwrap())
        })
        .unwrap_or_else(|| panic!("no case {case} in potential_periods.csv"))
}

fn check(case: &str, scene: SceneConfig) {
    let exact = potential_period(case);
    let settings = settings(PressureScheme::Smooth, &scene, 0.01);
    let r = sloshing_periods_near(scene, settings, exact, &MEMBERS)
        .unwrap_or_else(|e| panic!("{case}: {e}"));
    let each: Vec<String> = r.periods.iter().map(|p| format!("{p:.4}")).collect();
    println!(
        "{case}: mean period {:.4} s vs potential flow {exact:.4} s ({:+.2} %); members {} s",
        r.mean(),
        100.0 * r.mean_error(),
        each.join(", ")
    );
    assert!(r.mean_error().abs() < 0.03, "{case}");
}

fn plate(z_lo: f64, z_hi: f64) -> Internal {
    Internal::Baffle {
        from: Vec2::new(0.5, z_lo),
        to: Vec2::new(0.5, z_hi),
        thickness: 0.04,
    }
}

#[test]
fn the_octagonal_section_sloshes_at_its_potential_flow_period() {
    check("octagon", octagon_tank());
}

#[test]
fn a_bottom_mounted_baffle_lengthens_the_period_as_potential_flow_says() {
    check("bottom_baffle_thick", box_with(vec![plate(0.0, 0.15)]));
}

#[test]
fn a_surface_piercing_baffle_lengthens_the_period_as_potential_flow_says() {
    check("piercing_baffle_thick", box_with(vec![plate(0.15, 0.6)]));
}
