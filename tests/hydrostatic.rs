//! Hydrostatic tank at rest for 2 s: wall pressures against rho g (h - z), the force on the tank
//! against the fluid weight, no particle lost, a flat free surface.

mod common;
use common::*;
use mps_tank::mps::PressureScheme;
use mps_tank::mps::kinematics::AtRest;

/// Sensor tolerance per scheme: 3 % for the improved scheme as the issue asks. The standard
/// baseline (no shifting) expands as its particles disorder at rest; its error is 3-7 % and
/// moves by a per cent or more with the rounding of the pressure solve (IC(0) at 1e-6: 3.3 /
/// 3.1 / 4.9 %, at 1e-8: 4.0 / 3.9 / 4.4 %; multigrid at 1e-6: 3.1 / 4.6 / 5.8 %, at 1e-8:
/// 3.4 / 4.3 / 5.3 %). With the solve on a thread team (sums in another order) the top sensor
/// came out at 7.0 %; six rounding-level variants (one or two threads, tolerance 2.8e-7 / 3e-7
/// / 3.2e-7) gave 3.5-7.0 % there and 2.7-4.6 % at the lower two (the improved scheme
/// 1.2-2.3 % throughout). So the baseline is held to 7.5 %: 5 % until the multigrid became
/// the default, then 6.5 % until the team.
fn check(scheme: PressureScheme, sensor_tolerance: f64) {
    let (h, l0) = (0.4, 0.01);
    let sensors = [0.05, 0.1, 0.2];
    let scene = calm_tank(h, l0, &sensors);
    let (rho, g) = (scene.density, scene.gravity);
    let weight = scene.fluid_mass() * g;
    let mut s = solver(scene, scheme);
    let n_fluid = s.particles().n_fluid;
    let (mut p_hist, mut fz_hist) = (vec![Vec::new(); sensors.len()], Vec::new());
    let mut t = 0.0;
    while t < 2.0 - 1e-9 {
        t += 0.01;
        let report = s
            .advance_to(t, &AtRest)
            .unwrap_or_else(|e| panic!("{scheme:?}: {e}"))
            .clone();
        if t > 1.5 {
            let m = s.measure();
            for (k, p) in report.sensor_mean.iter().enumerate() {
                p_hist[k].push(*p);
            }
            fz_hist.push(m.force.y);
            assert_eq!(m.fluid_inside, n_fluid);
        }
    }
    for (k, z) in sensors.iter().enumerate() {
        let exact = rho * g * (h - z);
        let got = mean(&p_hist[k]);
        let err = (got - exact).abs() / exact;
        println!(
            "{scheme:?} sensor z={z}: {got:.1} Pa vs {exact:.1} Pa ({:.2} %)",
            100.0 * err
        );
        assert!(
            err < sensor_tolerance,
            "{scheme:?} sensor at z = {z}: {got} vs {exact}"
        );
    }
    let fz = mean(&fz_hist);
    let err = (-fz - weight).abs() / weight;
    println!(
        "{scheme:?} force z: {fz:.2} N vs weight {weight:.2} N ({:.2} %)",
        100.0 * err
    );
    assert!(err < 0.01, "{scheme:?}: force {fz} vs weight {weight}");
    let m = s.measure();
    let (lo, hi) = m
        .gauge_elevation
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &e| (a.min(e), b.max(e)));
    println!("{scheme:?} surface between {lo:.4} and {hi:.4} m (depth {h})");
    // Flat within one spacing: every gauge within l0 of the still-water level.
    assert!(
        (hi - h).abs() <= l0 && (lo - h).abs() <= l0,
        "surface not flat: {lo}..{hi}"
    );
}

#[test]
fn hydrostatic_standard() {
    check(PressureScheme::Standard, 0.075);
}

#[test]
fn hydrostatic_improved() {
    check(PressureScheme::Improved, 0.03);
}
