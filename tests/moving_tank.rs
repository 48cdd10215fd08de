//! A tank accelerated uniformly along x settles to a free surface tilted by atan(a/g), and the
//! mean force on the tank is -m a + weight. A slow roll to 5 degrees and hold gives the
//! analytic hydrostatic moment about the pivot. A tank jerked sideways puts the impulse of
//! linear potential flow (impulsive mass plus sloshing modes) on the tank.

mod common;
use common::*;
use mps_tank::mps::kinematics::{TankKinematics, TankPose};
use mps_tank::mps::{PressureScheme, Vec2};

fn accelerated(scheme: PressureScheme) {
    let (l, h, l0) = (0.5, 0.2, 0.01);
    let scene = tank(l, h, vec![0.1, 0.4]);
    let (m, g) = (fluid_mass(&scene, l0), scene.gravity);
    let a0 = 0.1 * g;
    let motion = uniform_acceleration(a0, 2.0);
    let mut s = solver(scene, scheme, l0);
    let (mut t, mut fx, mut fz, mut tilt) = (0.0, Vec::new(), Vec::new(), Vec::new());
    while t < 5.0 - 1e-9 {
        t += 0.01;
        s.advance_to(t, &motion)
            .unwrap_or_else(|e| panic!("{scheme:?}: {e}"));
        if t > 3.0 {
            let me = s.measure();
            fx.push(me.force.x);
            fz.push(me.force.y);
            tilt.push((me.gauge_elevation[0] - me.gauge_elevation[1]) / 0.3);
        }
    }
    let (fx, fz, slope) = (mean(&fx), mean(&fz), mean(&tilt));
    println!(
        "{scheme:?}: Fx {fx:.2} N vs {:.2}, Fz {fz:.2} N vs {:.2}, surface slope {slope:.4} vs a/g = {:.4}",
        -m * a0,
        -m * g,
        a0 / g
    );
    assert!((fx + m * a0).abs() <= 0.02 * m * a0, "{scheme:?}: Fx {fx}");
    assert!((fz + m * g).abs() <= 0.02 * m * g, "{scheme:?}: Fz {fz}");
    // The tilt is read from two gauges 0.3 m apart: 15 % of a/g is 0.45 l0 of elevation.
    assert!(
        (slope - a0 / g).abs() <= 0.15 * a0 / g,
        "{scheme:?}: slope {slope}"
    );
}

fn rolled(scheme: PressureScheme) {
    let (l, h, l0) = (0.5, 0.2, 0.01);
    let scene = tank(l, h, vec![]);
    let (m, g, pivot) = (fluid_mass(&scene, l0), scene.gravity, scene.pivot);
    let theta0 = 5f64.to_radians();
    let motion = roll_and_hold(theta0, 2.0);
    let mut s = solver(scene, scheme, l0);
    let (mut t, mut moment) = (0.0, Vec::new());
    while t < 4.0 - 1e-9 {
        t += 0.01;
        s.advance_to(t, &motion)
            .unwrap_or_else(|e| panic!("{scheme:?}: {e}"));
        if t > 3.0 {
            moment.push(s.measure().moment);
        }
    }
    // Fluid at rest in the tilted tank: free surface z = h - tan(theta) (x - L/2) in the tank
    // frame; the tank carries the weight through the fluid centroid.
    let tn = theta0.tan();
    let c = Vec2::new(
        l / 2.0 - tn * l * l / (12.0 * h),
        h / 2.0 + tn * tn * l * l / (24.0 * h),
    );
    let f = Vec2::new(-g * theta0.sin(), -g * theta0.cos()) * m;
    let arm = c - pivot;
    let exact = arm.x * f.y - arm.y * f.x;
    let got = mean(&moment);
    println!(
        "{scheme:?}: moment {got:.3} N m vs hydrostatic {exact:.3} N m ({:+.2} %)",
        100.0 * (got - exact) / exact
    );
    assert!(
        (got - exact).abs() <= 0.05 * exact.abs(),
        "{scheme:?}: moment {got} vs {exact}"
    );
}

#[test]
fn accelerated_tank_improved() {
    accelerated(PressureScheme::Improved);
}

#[test]
fn accelerated_tank_smooth() {
    accelerated(PressureScheme::Smooth);
}

#[test]
fn accelerated_tank_standard() {
    accelerated(PressureScheme::Standard);
}

#[test]
fn roll_and_hold_improved() {
    rolled(PressureScheme::Improved);
}

#[test]
fn roll_and_hold_smooth() {
    rolled(PressureScheme::Smooth);
}

#[test]
fn roll_and_hold_standard() {
    rolled(PressureScheme::Standard);
}

/// Impulse the fluid puts on a rectangular tank (length l, depth h, fluid mass m) from rest to
/// time t under a horizontal acceleration a(s) that is zero after `tau`, in 2D linear potential
/// flow: the impulsive mass follows the tank at once, each antisymmetric sloshing mode n (odd,
/// k_n = n pi / l, omega_n^2 = g k_n tanh(k_n h)) as an oscillator of modal mass
/// m_n = m 8 tanh(k_n h) / (k_n^3 l^2 h), and m_imp = m - sum m_n (Ibrahim 2005, Liquid
/// Sloshing Dynamics, ch. 7). The fluid's momentum is m_imp v + sum m_n (v + dq_n/dt) with
/// dq_n/dt = -int a(s) cos(omega_n (t - s)) ds, and the impulse on the tank is minus that:
/// J(t) = -m_imp v(t) - sum m_n int_0^t a(s) (1 - cos(omega_n (t - s))) ds.
fn modal_impulse(
    l: f64,
    h: f64,
    m: f64,
    g: f64,
    accel: impl Fn(f64) -> f64,
    tau: f64,
    t: f64,
) -> f64 {
    let steps = 4000;
    let end = t.min(tau);
    let ds = end / steps as f64;
    // Trapezoidal quadrature of a(s) w(t - s) over [0, end].
    let integral = |w: &dyn Fn(f64) -> f64| -> f64 {
        (0..=steps)
            .map(|i| {
                let s = i as f64 * ds;
                let edge = if i == 0 || i == steps { 0.5 } else { 1.0 };
                edge * accel(s) * w(t - s)
            })
            .sum::<f64>()
            * ds
    };
    let velocity = integral(&|_| 1.0);
    let (mut convective, mut modal_mass) = (0.0, 0.0);
    for n in (1..400).step_by(2) {
        let k = n as f64 * std::f64::consts::PI / l;
        let m_n = m * 8.0 * (k * h).tanh() / (k * k * k * l * l * h);
        let omega = (g * k * (k * h).tanh()).sqrt();
        convective += m_n * integral(&|d| 1.0 - (omega * d).cos());
        modal_mass += m_n;
    }
    -(m - modal_mass) * velocity - convective
}

/// A velocity step dv reached by a half-cosine acceleration pulse over tau; exact x, v, a.
fn velocity_step(dv: f64, tau: f64) -> impl Fn(f64) -> TankKinematics {
    move |t: f64| {
        let k = std::f64::consts::PI / tau;
        let (x, v, a) = if t < tau {
            (
                0.5 * dv * (t - (k * t).sin() / k),
                0.5 * dv * (1.0 - (k * t).cos()),
                0.5 * dv * k * (k * t).sin(),
            )
        } else {
            (0.5 * dv * tau + dv * (t - tau), dv, 0.0)
        };
        TankKinematics {
            pose: TankPose::new(x, 0.0, 0.0),
            velocity: TankPose::new(v, 0.0, 0.0),
            acceleration: TankPose::new(a, 0.0, 0.0),
        }
    }
}

/// A tank jerked sideways to 0.2 m/s within 20 ms, a fifteenth of the first sloshing period:
/// the fluid takes up only its impulsive mass at once (a third of its mass in this shallow tank;
/// the rest follows over the sloshing period), so the impulse on the tank is near -m_imp dv,
/// not the rigid -m dv. Against the modal theory: the impulse over pulse and lag (to 2 tau)
/// within 5 %; at the end of the pulse within 15 %, because the particle fluid lags the wall
/// by a few milliseconds (measured -10 to -14 % there at l0 = 0.01 and 0.005 m, with the
/// total caught up by 30 ms).
fn impulsive_start(scheme: PressureScheme) {
    let (l, h, l0) = (1.0, 0.3, 0.01);
    let scene = tank(l, h, vec![]);
    let (m, g) = (fluid_mass(&scene, l0), scene.gravity);
    let (dv, tau) = (0.2, 0.02);
    let motion = velocity_step(dv, tau);
    let accel = |t: f64| motion(t).acceleration.x;
    let mut s = solver(scene, scheme, l0);
    let mut impulse = 0.0;
    for (t0, t1) in [(0.0, tau), (tau, 2.0 * tau)] {
        let r = s
            .advance_to(t1, &motion)
            .unwrap_or_else(|e| panic!("{scheme:?}: {e}"));
        impulse += r.force.x * (t1 - t0);
        let exact = modal_impulse(l, h, m, g, accel, tau, t1);
        let error = (impulse - exact) / exact;
        println!(
            "{scheme:?}: impulse to {:.0} ms {impulse:.3} N s vs modal theory {exact:.3} N s ({:+.1} %; rigid -m dv {:.1})",
            1e3 * t1,
            100.0 * error,
            -m * dv
        );
        let bound = if t1 > tau { 0.05 } else { 0.15 };
        assert!(
            error.abs() <= bound,
            "{scheme:?}: to {t1} s {impulse} vs {exact}"
        );
    }
}

#[test]
fn impulsive_start_improved() {
    impulsive_start(PressureScheme::Improved);
}

#[test]
fn impulsive_start_smooth() {
    impulsive_start(PressureScheme::Smooth);
}

#[test]
fn impulsive_start_standard() {
    impulsive_start(PressureScheme::Standard);
}
