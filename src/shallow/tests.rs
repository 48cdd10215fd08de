//! The shallow-water model against exact answers: rest, the tilted tank held still, the dam
//! breaks of Ritter (dry bed) and Stoker (wet bed), the first mode's period, a steadily
//! accelerated tank.

use super::*;
use crate::tank::kinematics::{AtRest, TankPose};

/// A tank of length `l` filled to `h`, height 3 h, breadth 0.3 m, pivot at the bottom centre.
fn scene(l: f64, h: f64) -> SceneConfig {
    SceneConfig {
        tank_length: l,
        tank_height: 3.0 * h,
        tank_breadth: 0.3,
        fluid_depth: h,
        pivot: Vec2::new(0.5 * l, 0.0),
        sensors: vec![
            Vec2::new(0.0, 0.2 * h),
            Vec2::new(l, 0.0),
            Vec2::new(0.3 * l, 0.0),
        ],
        gauges: vec![0.25 * l],
        ..Default::default()
    }
}

fn model(scene: SceneConfig, cells: usize, friction: Option<f64>) -> ShallowTank {
    let settings = ShallowSettings {
        cells,
        friction,
        ..Default::default()
    };
    ShallowTank::new(scene, settings).unwrap()
}

#[test]
fn a_tank_at_rest_stays_exactly_at_rest_and_carries_the_weight() {
    let sc = scene(0.8, 0.12);
    let weight = sc.fill_mass() * sc.gravity;
    let mut tank = model(sc.clone(), 200, None);
    tank.advance_to(10.0, &AtRest).unwrap();
    let (h, q) = tank.cells();
    assert!(
        q.iter().all(|q| q.abs() < 1e-12),
        "a flow in a tank at rest"
    );
    assert!(h.iter().all(|h| (h - 0.12).abs() < 1e-12));
    let (f, m) = tank.force_and_moment();
    assert!((f.y + weight).abs() < 1e-9 * weight, "{} vs {weight}", f.y);
    assert!(
        f.x.abs() < 1e-9 * weight && m.abs() < 1e-9 * weight * 0.8,
        "{f} {m}"
    );
    // Sensors: the left wall at 0.2 h, the bottom at both ends of the table.
    let rho_g = sc.density * sc.gravity;
    let p = tank.sensor_pressure();
    assert!((p[0] - rho_g * 0.8 * 0.12).abs() < 1e-9 * rho_g);
    assert!((p[1] - rho_g * 0.12).abs() < 1e-9 * rho_g && (p[2] - p[1]).abs() < 1e-9 * rho_g);
}

#[test]
fn a_tilted_tank_held_still_keeps_its_level_surface_and_the_weights_moment() {
    let (l, d) = (0.8, 0.12);
    let sc = scene(l, d);
    let theta = 5f64.to_radians();
    let held = TankKinematics {
        pose: TankPose::new(0.0, 0.0, theta),
        ..Default::default()
    };
    let mut tank = model(sc.clone(), 200, None);
    tank.place_rigidly(held).unwrap();
    let volume = tank.volume();
    tank.advance_to(5.0, &move |_t: f64| held).unwrap();
    let (_, q) = tank.cells();
    let flow = q.iter().fold(0.0f64, |m, q| m.max(q.abs()));
    assert!(flow < 1e-12, "the tilted lake flows: {flow}");
    assert!((tank.volume() - volume).abs() < 1e-12 * volume);
    // The weight in the tank frame, m g (-sin, -cos), at the centroid of the level liquid.
    let weight = sc.fill_mass() * sc.gravity;
    let tn = theta.tan();
    let arm = Vec2::new(
        -tn * l * l / (12.0 * d),
        d / 2.0 + tn * tn * l * l / (24.0 * d),
    );
    let exact = arm.x * (-weight * theta.cos()) - arm.y * (-weight * theta.sin());
    let (f, m) = tank.force_and_moment();
    assert!((m - exact).abs() < 1e-4 * exact.abs(), "{m} vs {exact}");
    assert!(
        (f.x + weight * theta.sin()).abs() < 1e-9 * weight,
        "{}",
        f.x
    );
    assert!(
        (f.y + weight * theta.cos()).abs() < 1e-9 * weight,
        "{}",
        f.y
    );
}

/// The relative L1 error of the depth profile against `exact(x)` over the tank.
fn profile_error(tank: &ShallowTank, exact: impl Fn(f64) -> f64) -> f64 {
    let (h, _) = tank.cells();
    let dx = tank.scene().tank_length / h.len() as f64;
    let (mut err, mut norm) = (0.0, 0.0);
    for (i, h) in h.iter().enumerate() {
        let x = (i as f64 + 0.5) * dx;
        let e = exact(x);
        err += (h - e).abs() * dx;
        norm += e * dx;
    }
    err / norm
}

/// [`dam_break`] from `left` and `right` depths at 200 and 400 cells: the depth profile's L1
/// error against `exact` at `t` within 2 % at both, and falling with the cells.
fn converges(name: &str, left: f64, right: f64, t: f64, exact: &dyn Fn(f64) -> f64) {
    let coarse = dam_break(left, right, 200, t, exact);
    let fine = dam_break(left, right, 400, t, exact);
    println!(
        "{name}: L1 error {:.3} % at 200 cells, {:.3} % at 400",
        100.0 * coarse,
        100.0 * fine
    );
    assert!(
        coarse < 0.02 && fine < 0.02 && fine < coarse,
        "{name}: {coarse} {fine}"
    );
}

/// A dam break in a 2 m tank, the dam at 1 m, `upstream` deep behind it and `downstream`
/// ahead, run to `t` on `cells` cells; the error of the depth profile against `exact`.
fn dam_break(
    upstream: f64,
    downstream: f64,
    cells: usize,
    t: f64,
    exact: &dyn Fn(f64) -> f64,
) -> f64 {
    let sc = SceneConfig {
        column_length: 1.0,
        ..scene(2.0, upstream)
    };
    let mut tank = model(sc, cells, Some(0.0));
    let dx = 2.0 / cells as f64;
    let h: Vec<f64> = (0..cells)
        .map(|i| {
            if (i as f64 + 0.5) * dx < 1.0 {
                upstream
            } else {
                downstream
            }
        })
        .collect();
    tank.set_cells(&h, &vec![0.0; cells]);
    tank.advance_to(t, &AtRest).unwrap();
    profile_error(&tank, exact)
}

#[test]
fn the_dry_bed_dam_break_follows_ritter() {
    let (h0, g) = (0.1f64, 9.81f64);
    let c0 = (g * h0).sqrt();
    let t = 0.4;
    // Ritter (1892): a rarefaction from the dam, h = (2 c0 - (x - x0) / t)^2 / (9 g), between
    // -c0 t and the front at 2 c0 t.
    let ritter = |x: f64| {
        let xi = (x - 1.0) / t;
        if xi <= -c0 {
            h0
        } else if xi >= 2.0 * c0 {
            0.0
        } else {
            (2.0 * c0 - xi).powi(2) / (9.0 * g)
        }
    };
    converges("Ritter", h0, 0.0, t, &ritter);
}

#[test]
fn the_wet_bed_dam_break_follows_stoker() {
    let (hl, hr, g) = (0.1f64, 0.02f64, 9.81f64);
    let cl = (g * hl).sqrt();
    // Stoker (1957): a rarefaction into a middle state (hm, um) behind a bore into the still
    // water: um = 2 (cl - cm) = (hm - hr) sqrt(g (hm + hr) / (2 hm hr)).
    let bore = |hm: f64| (hm - hr) * (g * (hm + hr) / (2.0 * hm * hr)).sqrt();
    let (mut a, mut b) = (hr, hl);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if 2.0 * (cl - (g * m).sqrt()) > bore(m) {
            a = m
        } else {
            b = m
        }
    }
    let hm = 0.5 * (a + b);
    let (um, cm) = (bore(hm), (g * hm).sqrt());
    let speed = hm * um / (hm - hr);
    let t = 0.4;
    let stoker = |x: f64| {
        let xi = (x - 1.0) / t;
        if xi <= -cl {
            hl
        } else if xi <= um - cm {
            (2.0 * cl - xi).powi(2) / (9.0 * g)
        } else if xi <= speed {
            hm
        } else {
            hr
        }
    };
    println!("Stoker: middle depth {hm:.5} m, bore at {speed:.4} m/s");
    converges("Stoker", hl, hr, t, &stoker);
}

/// The first mode's period, free and inviscid, from a cosine surface of amplitude d / 160 on
/// 200 cells, against linear theory's: its relative error.
fn first_mode_period_error(l: f64, d: f64, dispersive: bool) -> f64 {
    let (sc, cells) = (scene(l, d), 200);
    let settings = ShallowSettings {
        cells,
        friction: Some(0.0),
        dispersive,
        ..Default::default()
    };
    let mut tank = ShallowTank::new(sc.clone(), settings).unwrap();
    let dx = l / cells as f64;
    let h: Vec<f64> = (0..cells)
        .map(|i| d + d / 160.0 * (PI * (i as f64 + 0.5) * dx / l).cos())
        .collect();
    tank.set_cells(&h, &vec![0.0; cells]);
    // Upward crossings of the mean level at the left end, over eight periods.
    let k = PI / l;
    let exact = 2.0 * PI / (sc.gravity * k * (k * d).tanh()).sqrt();
    let (step, mut t, mut last) = (exact / 400.0, 0.0, tank.surface_elevation(0.01) - d);
    let mut crossings = Vec::new();
    while t < 8.5 * exact {
        t += step;
        tank.advance_to(t, &AtRest).unwrap();
        let now = tank.surface_elevation(0.01) - d;
        if last < 0.0 && now >= 0.0 {
            crossings.push(t - step * now / (now - last));
        }
        last = now;
    }
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let off = period / exact - 1.0;
    let theory = 1.0 / (1.0 + dispersion_error(&sc, dispersive)) - 1.0;
    println!(
        "first mode at fill / length {:.2}, dispersive {dispersive}: period {period:.5} s \
         against {exact:.5} s ({:+.2} %; the model's dispersion {:+.2} %)",
        d / l,
        100.0 * off,
        100.0 * theory
    );
    off
}

#[test]
fn the_first_mode_rings_at_its_linear_period_in_a_shallow_fill() {
    // fill / length 0.08: shallow-water theory's own dispersion error is 1.0 %.
    let off = first_mode_period_error(1.0, 0.08, false);
    assert!(off.abs() < 0.02, "{off}");
}

#[test]
fn with_the_dispersive_correction_the_first_mode_holds_its_period_in_deeper_fills() {
    // fill / length 0.08 and 0.3 (hydrostatic theory: 1.0 % and 11.5 % short).
    for d in [0.08, 0.3] {
        let off = first_mode_period_error(1.0, d, true);
        assert!(off.abs() < 0.02, "{d}: {off}");
    }
}

#[test]
fn a_steadily_accelerated_tank_pushes_back_minus_m_a() {
    // 0.1 g along x, switched on smoothly over 8 s (five sloshing periods, so that it hardly
    // sloshes); the mean force over the next 20 s.
    let sc = scene(0.8, 0.12);
    let mass = sc.fill_mass();
    let a = 0.1 * sc.gravity;
    // The acceleration a (1 - cos(pi t / T)) / 2 up to T, then a; its velocity and position.
    let ramp = 8.0;
    let push = move |t: f64| {
        let k = PI / ramp;
        let at = |t: f64| {
            let t = t.min(ramp);
            (
                0.5 * a * (1.0 - (k * t).cos()),
                0.5 * a * (t - (k * t).sin() / k),
                0.5 * a * (0.5 * t * t + ((k * t).cos() - 1.0) / (k * k)),
            )
        };
        let (acc, vel, pos) = at(t);
        let late = (t - ramp).max(0.0);
        TankKinematics {
            pose: TankPose::new(pos + vel * late + 0.5 * a * late * late, 0.0, 0.0),
            velocity: TankPose::new(vel + a * late, 0.0, 0.0),
            acceleration: TankPose::new(acc, 0.0, 0.0),
        }
    };
    let mut tank = model(sc.clone(), 200, None);
    tank.advance_to(8.0, &push).unwrap();
    let (mut t, mut sum) = (8.0, Vec2::zeros());
    let steps = 2000;
    for _ in 0..steps {
        t += 0.01;
        tank.advance_to(t, &push).unwrap();
        sum += tank.force_and_moment().0;
    }
    let mean = sum / steps as f64;
    println!(
        "0.1 g: mean force.x {:.4} N against -m a {:.4} N, force.z {:.4} against {:.4}",
        mean.x,
        -mass * a,
        mean.y,
        -mass * sc.gravity
    );
    assert!((mean.x + mass * a).abs() < 1e-3 * mass * a, "{}", mean.x);
    assert!((mean.y + mass * sc.gravity).abs() < 1e-3 * mass * sc.gravity);
}

#[test]
fn a_state_restores_bit_for_bit_and_refuses_another_scene() {
    let sc = scene(0.8, 0.12);
    let roll = crate::tank::kinematics::Harmonic {
        amplitude: TankPose::new(0.0, 0.0, 0.05),
        omega: 4.0,
        ramp: 0.5,
    };
    let mut tank = model(sc.clone(), 100, None);
    tank.advance_to(1.0, &roll).unwrap();
    let saved = tank.to_bytes();
    let mut other = tank.clone();
    tank.advance_to(1.5, &roll).unwrap();
    other.restore_bytes(&saved).unwrap();
    other.advance_to(1.5, &roll).unwrap();
    assert_eq!(other.to_bytes(), tank.to_bytes());
    let mut coarse = model(sc, 50, None);
    assert!(coarse.restore_bytes(&saved).is_err());
    assert!(coarse.restore_bytes(&saved[..20]).is_err());
}

#[test]
fn a_heave_that_lifts_the_liquid_is_held_at_the_floor_and_warned_once() {
    // A downward heave pulse of 1.5 g for 50 ms (a tank dropped faster than free fall), with a
    // 0.5 m/s sway beside it so the liquid moves: the normal gravity would turn negative; the
    // model holds it at the floor, runs on with its volume kept, and says so once.
    let sc = scene(0.8, 0.12);
    let g = sc.gravity;
    let pulse = move |t: f64| {
        let s = ((t - 0.1) / 0.05).clamp(0.0, 1.0);
        let shape = (PI * s).sin().powi(2);
        TankKinematics {
            pose: TankPose::new(0.0, 0.0, 0.0),
            velocity: TankPose::new(0.5 * (t / 0.3).min(1.0), 0.0, 0.0),
            acceleration: TankPose::new(0.0, -1.5 * g * shape, 0.0),
        }
    };
    let mut tank = model(sc.clone(), 64, None);
    let volume = |t: &ShallowTank| t.cells().0.iter().sum::<f64>() * 0.8 / 64.0;
    let before = volume(&tank);
    tank.advance_to(0.2, &pulse).unwrap();
    let (time, lowest) = tank.take_lifted().expect("the lift is noted");
    assert!(
        lowest < 0.0 && (0.1..0.15).contains(&time),
        "{time} {lowest}"
    );
    assert!(tank.take_lifted().is_none(), "noted once");
    tank.advance_to(0.5, &pulse).unwrap();
    assert!(tank.take_lifted().is_none(), "no lift after the pulse");
    assert!((volume(&tank) - before).abs() < 1e-12 * before);
    let (h, q) = tank.cells();
    assert!(h.iter().chain(q).all(|v| v.is_finite()) && h.iter().all(|h| *h >= 0.0));
}
