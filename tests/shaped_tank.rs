//! Tanks of other shapes at rest: an octagonal LNG-type section (1.0 m x 0.7 m, 0.15 m lower
//! and 0.2 m upper chamfers at 45 degrees, filled to 30 % of its height) and a rectangle with a
//! bottom-mounted vertical baffle of half the fill's height. At two spacings each: wall
//! pressures on the sloped chamfers, on both faces of the baffle and on the bottom against
//! hydrostatics within 3 %, the force on the tank against the weight of the fluid within 1 %,
//! the weight the particles carry against the fill's exact area within 1 %, and no particle
//! lost, the gauges (also over a chamfer and over the baffle) at the fill level within a
//! spacing; at rest the baffle's net horizontal load below 1 % of the hydrostatic load on one face
//! and its vertical load within 3 % of the liquid's weight on its top. Moving: the mean force
//! under a 0.1 g sway acceleration within 2 % of -m a with the baffle in the tank, and the
//! octagon's moment rolled to 5 degrees and held within 5 % of hydrostatics (the tilted level
//! found in the exact section).

mod common;
use common::*;
use mps_tank::mps::kinematics::AtRest;
use mps_tank::mps::{PressureScheme, SceneConfig, Solver, Vec2};
use mps_tank::tank::Internal;

/// The octagonal section with sensors halfway down each lower chamfer and on the bottom. (The
/// side walls are wet only 6 cm up, where 3 cm below the surface the scheme reads 5.7 % low,
/// as in the rectangle at the same depth: the free surface's, not the shape's.)
fn lng() -> SceneConfig {
    SceneConfig {
        sensors: vec![
            Vec2::new(0.075, 0.075),
            Vec2::new(0.925, 0.075),
            Vec2::new(0.3, 0.0),
            Vec2::new(0.5, 0.0),
        ],
        gauges: vec![0.05, 0.3, 0.5, 0.95],
        ..octagon_tank()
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
        gauges: vec![0.25, 0.5, 0.75],
        ..box_with(vec![Internal::Baffle {
            from: Vec2::new(0.5, 0.0),
            to: Vec2::new(0.5, 0.15),
            thickness: BAFFLE_THICKNESS,
        }])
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
    let baffle = scene.geometry.internals.first().cloned();
    let breadth = scene.tank_breadth;
    let fill_centroid = {
        let o = scene.outline().expect("shaped").expect("valid");
        o.area_below(Vec2::new(0.0, 1.0), h).1
    };
    let mut s = Solver::new(scene, options).expect("valid scene");
    // The liquid as a rigid body (the frozen.* outputs): the lattice's centroid is the fill's.
    let centroid = s.carried_fluid().centroid;
    println!("{name} l0 {l0}: carried centroid {centroid:?} vs the fill's {fill_centroid:?}");
    assert!(
        (centroid - fill_centroid).norm() < 0.2 * l0,
        "{name}: centroid"
    );
    let n_fluid = s.particles().n_fluid;
    let (mut p_hist, mut fz_hist) = (vec![Vec::new(); sensors.len()], Vec::new());
    let mut loads = Vec::new();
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
            loads.extend(report.internal_loads.first().copied());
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
    // Gauges over a chamfer or the baffle read the level, not the liquid's thickness there.
    for (x, e) in s.scene().gauges.iter().zip(s.measure().gauge_elevation) {
        println!("{name} l0 {l0}: gauge at x = {x}: {e:.4} m (fill {h})");
        assert!((e - h).abs() <= l0, "{name}: gauge at {x} reads {e}");
    }
    let weight = carried * g;
    let err = -mean(&fz_hist) / weight - 1.0;
    println!("{name} l0 {l0}: force z vs weight {:+.3} %", 100.0 * err);
    assert!(err.abs() < 0.01, "{name}: force");
    if let Some(Internal::Baffle {
        from,
        to,
        thickness,
    }) = baffle
    {
        let height = to.y - from.y;
        let one_face = rho * g * breadth * (h * height - 0.5 * height * height);
        let on_top = rho * g * breadth * thickness * (h - height);
        let fx = mean(&loads.iter().map(|l| l[0]).collect::<Vec<_>>());
        let fz = mean(&loads.iter().map(|l| l[1]).collect::<Vec<_>>());
        println!(
            "{name} l0 {l0}: baffle x {fx:.3} N ({:+.3} % of one face's {one_face:.1} N), \
             z {fz:.2} N vs {:.2} N on its top ({:+.2} %)",
            100.0 * fx / one_face,
            -on_top,
            100.0 * (-fz / on_top - 1.0)
        );
        assert!(fx.abs() < 0.01 * one_face, "{name}: baffle net x");
        assert!((-fz / on_top - 1.0).abs() < 0.03, "{name}: baffle z");
    }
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

#[test]
fn a_baffled_tank_under_a_steady_sway_acceleration_carries_minus_m_a() {
    let l0 = 0.01;
    let scene = baffled();
    let (m, g) = (fluid_mass(&scene, l0), scene.gravity);
    let a0 = 0.1 * g;
    let motion = uniform_acceleration(a0, 2.0);
    let mut s = solver(scene, PressureScheme::Smooth, l0);
    let (mut fx, mut fz, mut baffle) = (Vec::new(), Vec::new(), Vec::new());
    for step in 1..=500 {
        let t = step as f64 * 0.01;
        let r = s.advance_to(t, &motion).expect("runs").clone();
        if t > 3.0 {
            fx.push(r.force.x);
            fz.push(r.force.y);
            baffle.push(r.internal_loads[0][0]);
        }
    }
    let (fx, fz, fb) = (mean(&fx), mean(&fz), mean(&baffle));
    println!(
        "baffle, 0.1 g: Fx {fx:.2} N vs {:.2} ({:+.2} %), Fz {fz:.2} N vs {:.2}; baffle x {fb:.2} N",
        -m * a0,
        100.0 * (-fx / (m * a0) - 1.0),
        -m * g
    );
    assert!((fx + m * a0).abs() <= 0.02 * m * a0, "Fx {fx}");
    assert!((fz + m * g).abs() <= 0.02 * m * g, "Fz {fz}");
}

#[test]
fn an_octagonal_section_rolled_to_five_degrees_carries_the_hydrostatic_moment() {
    let l0 = 0.01;
    let scene = lng();
    let outline = scene.outline().expect("shaped").expect("valid");
    let (m, g, pivot) = (fluid_mass(&scene, l0), scene.gravity, scene.pivot);
    let theta0 = 5f64.to_radians();
    // The level in the tilted tank: the line across the section, normal to gravity, below which
    // the section holds the fill's area (bisection on its height).
    let up = Vec2::new(theta0.sin(), theta0.cos());
    let area = outline.area_below(Vec2::new(0.0, 1.0), scene.fluid_depth).0;
    let (mut lo, mut hi) = (-1.0, 2.0);
    for _ in 0..100 {
        let c = 0.5 * (lo + hi);
        if outline.area_below(up, c).0 < area {
            lo = c;
        } else {
            hi = c;
        }
    }
    let (_, centroid) = outline.area_below(up, 0.5 * (lo + hi));
    let f = -up * (m * g);
    let arm = centroid - pivot;
    let exact = arm.x * f.y - arm.y * f.x;
    let mut s = solver(scene, PressureScheme::Smooth, l0);
    let motion = roll_and_hold(theta0, 2.0);
    let mut moment = Vec::new();
    for step in 1..=400 {
        let t = step as f64 * 0.01;
        let r = s.advance_to(t, &motion).expect("runs").clone();
        if t > 3.0 {
            moment.push(r.planar_moment());
        }
    }
    let got = mean(&moment);
    println!(
        "octagon at 5 deg: moment {got:.3} N m vs hydrostatic {exact:.3} N m ({:+.2} %)",
        100.0 * (got / exact - 1.0)
    );
    assert!((got / exact - 1.0).abs() <= 0.05, "moment {got} vs {exact}");
}
