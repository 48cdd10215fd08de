//! Tanks of other shapes at rest: an octagonal LNG-type section (1.0 m x 0.7 m, 0.15 m lower
//! and 0.2 m upper chamfers at 45 degrees, filled to 30 % of its height) and a rectangle with a
//! bottom-mounted vertical baffle of half the fill's height. At two spacings each: wall
//! pressures on the sloped chamfers, on both faces of the baffle and on the bottom against
//! hydrostatics within 3 %, the force on the tank against the weight of the fluid within 1 %,
//! the weight the particles carry against the fill's exact area within 1 %, and no particle
//! lost.

mod common;
use common::*;
use mps_tank::mps::kinematics::AtRest;
use mps_tank::mps::{PressureScheme, SceneConfig, Solver, Vec2};
use mps_tank::tank::{Internal, SectionShape, TankGeometry};

/// The octagonal section with sensors halfway down each lower chamfer and on the bottom. (The
/// side walls are wet only 6 cm up, where 3 cm below the surface the scheme reads 5.7 % low,
/// as in the rectangle at the same depth: the free surface's, not the shape's.)
fn lng() -> SceneConfig {
    SceneConfig {
        tank_length: 1.0,
        tank_height: 0.7,
        tank_breadth: 1.0,
        fluid_depth: 0.21,
        pivot: Vec2::new(0.5, 0.0),
        sensors: vec![
            Vec2::new(0.075, 0.075),
            Vec2::new(0.925, 0.075),
            Vec2::new(0.3, 0.0),
            Vec2::new(0.5, 0.0),
        ],
        gauges: vec![0.3, 0.5, 0.7],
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

/// Thickness of the test baffle: four spacings at the coarser spacing, the least the smooth
/// scheme's 2.6-spacing kernel needs there.
const BAFFLE_THICKNESS: f64 = 0.04;

/// The 1 m x 0.6 m tank filled to 0.3 m with a 0.15 m baffle standing on the bottom at its
/// middle; sensors on both faces of the baffle at two heights, on the bottom each side, and on
/// the side walls.
fn baffled() -> SceneConfig {
    let t = 0.5 * BAFFLE_THICKNESS;
    SceneConfig {
        tank_length: 1.0,
        tank_height: 0.6,
        tank_breadth: 1.0,
        fluid_depth: 0.3,
        pivot: Vec2::new(0.5, 0.0),
        sensors: vec![
            Vec2::new(0.5 - t, 0.05),
            Vec2::new(0.5 + t, 0.05),
            Vec2::new(0.5 - t, 0.1),
            Vec2::new(0.5 + t, 0.1),
            Vec2::new(0.25, 0.0),
            Vec2::new(0.75, 0.0),
            Vec2::new(0.0, 0.1),
            Vec2::new(1.0, 0.1),
        ],
        gauges: vec![0.25, 0.75],
        geometry: TankGeometry {
            shape: SectionShape::Rectangle,
            internals: vec![Internal::Baffle {
                from: Vec2::new(0.5, 0.0),
                to: Vec2::new(0.5, 0.15),
                thickness: BAFFLE_THICKNESS,
            }],
        },
        ..Default::default()
    }
}

/// Runs `scene` at rest for 2 s and checks it (module docs); the means are over the second
/// second.
fn check_at_rest(name: &str, scene: SceneConfig, l0: f64) {
    let (rho, g, h) = (scene.density, scene.gravity, scene.fluid_depth);
    let exact_mass = scene.fill_mass();
    let carried = fluid_mass(&scene, l0);
    let mass_error = carried / exact_mass - 1.0;
    println!(
        "{name} l0 {l0}: carries {carried:.3} kg, fill {exact_mass:.3} kg ({:+.2} %)",
        100.0 * mass_error
    );
    assert!(mass_error.abs() < 0.01, "{name}: carried mass");
    let scheme = PressureScheme::Smooth;
    let options = settings(scheme, &scene, l0);
    let alpha = options.scheme.effective_compressibility(rho);
    let sensors = scene.sensors.clone();
    let mut s = Solver::new(scene, options).expect("valid scene");
    let n_fluid = s.particles().n_fluid;
    let (mut p_hist, mut fz_hist) = (vec![Vec::new(); sensors.len()], Vec::new());
    for step in 1..=200 {
        let t = step as f64 * 0.01;
        let report = s
            .advance_to(t, &AtRest)
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .clone();
        if t > 1.0 {
            for (k, p) in report.sensor_mean.iter().enumerate() {
                p_hist[k].push(*p);
            }
            fz_hist.push(report.force.y);
            assert_eq!(s.measure().fluid_inside, n_fluid, "{name}: lost particles");
        }
    }
    for (k, at) in sensors.iter().enumerate() {
        // The liquid's weight above the point, less the column a compressible liquid sinks by.
        let sunk = alpha * rho * g * (h * at.y - 0.5 * at.y * at.y);
        let exact = rho * g * (h - at.y - sunk);
        let got = mean(&p_hist[k]);
        let err = got / exact - 1.0;
        println!(
            "{name} l0 {l0} sensor ({}, {}): {got:.1} Pa vs {exact:.1} Pa ({:+.2} %)",
            at.x,
            at.y,
            100.0 * err
        );
        assert!(err.abs() < 0.03, "{name} l0 {l0} sensor {at:?}");
    }
    let weight = carried * g;
    let err = -mean(&fz_hist) / weight - 1.0;
    println!("{name} l0 {l0}: force z vs weight {:+.3} %", 100.0 * err);
    assert!(err.abs() < 0.01, "{name}: force");
}

#[test]
fn an_octagonal_section_holds_its_hydrostatic_pressure() {
    for l0 in [0.01, 0.005] {
        check_at_rest("octagon", lng(), l0);
    }
}

#[test]
fn a_baffled_tank_holds_its_hydrostatic_pressure() {
    for l0 in [0.01, 0.005] {
        check_at_rest("baffle", baffled(), l0);
    }
}
