//! The 3D tank (`Solver3d`: the section extruded across the breadth, six degrees of freedom)
//! against hydrostatics and symmetry: a box at rest holds rho g (h - z) on every wetted face and
//! weighs its fluid; a square tank yawing about its centre feels no horizontal force; a tank held
//! rolled and pitched together carries the moment of its weight at the level liquid's centroid.

use mps_tank::mps::kinematics::{Harmonic, TankMotion, smooth_ramp};
use mps_tank::mps::{SceneConfig, Solver3d, SolverSettings};
use mps_tank::tank::Vec2;
use mps_tank::tank::placement::VecD;
use mps_tank::tank::six_dof::{SixDofKinematics, SixDofPose};
use std::collections::{BTreeMap, BTreeSet};

/// A box tank of `size` (length, breadth, height) filled to `depth`, no sensors or gauges,
/// rotating about the bottom's centre.
fn box_tank([length, breadth, height]: [f64; 3], depth: f64) -> SceneConfig {
    SceneConfig {
        tank_length: length,
        tank_breadth: breadth,
        tank_height: height,
        fluid_depth: depth,
        pivot: Vec2::new(0.5 * length, 0.0),
        sensors: Vec::new(),
        gauges: Vec::new(),
        ..Default::default()
    }
}

fn solver(scene: SceneConfig, spacing: f64) -> Solver3d {
    let settings = SolverSettings {
        spacing,
        threads: 2,
        ..Default::default()
    };
    Solver3d::new_3d(scene, settings).expect("a valid 3D scene")
}

/// The wall layer's time-mean pressure on each of the five wetted faces, row by row up to half
/// the depth, against the compressible liquid's rho g (h - z) at the wall surface (on the floor,
/// extrapolated through the half spacing behind it), and the force on the tank against the
/// fluid's weight, over 0.3-0.6 s from the hydrostatic start.
///
/// Five sensors of 20 mm square faces, one on each wetted face (the floor at mid-length, the end
/// walls x = 0 and L and the side walls y = 0 and B at z = 50 mm), read the same pressure at the
/// wall surface: the sensor's time mean within the same 3 %. Two gauges at (x, y) read the fill
/// depth within half a spacing.
#[test]
fn a_box_at_rest_holds_the_hydrostatic_pressure_on_every_face_and_weighs_its_fluid() {
    let (l, b) = (0.2, 0.1);
    let scene = SceneConfig {
        sensors: vec![
            Vec2::new(0.1, 0.0),
            Vec2::new(0.0, 0.05),
            Vec2::new(l, 0.05),
            Vec2::new(0.1, 0.05),
            Vec2::new(0.1, 0.05),
        ],
        sensor_breadth: vec![0.03, 0.05, 0.05, 0.0, b],
        sensor_sizes: vec![0.02; 5],
        gauges: vec![0.1, 0.05],
        gauge_breadth: vec![0.05, 0.03],
        ..box_tank([l, b, 0.25], 0.15)
    };
    let (rho, g, h) = (scene.density, scene.gravity, scene.fluid_depth);
    let sensor_z: Vec<f64> = scene.sensors.iter().map(|p| p.y).collect();
    let mut s = solver(scene, 0.01);
    let dz = s.layout().dz;
    let weight = s.fluid_mass() * g;
    assert!((s.particle_mass() * s.particles().n_fluid as f64 - s.fluid_mass()).abs() < 1e-9);
    s.advance_to(0.3, &|_| SixDofKinematics::AT_REST).unwrap();
    // Per (face, row of the wall lattice): the pressure summed over samples and particles.
    let mut faces: BTreeMap<(u32, i64), (f64, usize)> = BTreeMap::new();
    let (mut impulse, mut span) = (VecD::<3>::zeros(), 0.0);
    let mut sensor_sum = vec![0.0; sensor_z.len()];
    let step = 0.005;
    for k in 1..=60 {
        let r = s
            .advance_to(0.3 + k as f64 * step, &|_| SixDofKinematics::AT_REST)
            .unwrap();
        impulse += r.force * step;
        span += step;
        for (sum, p) in sensor_sum.iter_mut().zip(&r.sensor_mean) {
            *sum += p * step;
        }
        let p = s.particles();
        for i in p.n_fluid..p.n_active() {
            let patch = p.wall_patch[i - p.n_fluid];
            let z = p.home(i).z;
            if patch.length > 0.0 && z < 0.5 * h {
                let row = (z / dz).floor() as i64;
                let sum = faces.entry((patch.edge, row)).or_default();
                *sum = (sum.0 + p.pressure[i], sum.1 + 1);
            }
        }
    }
    let alpha = s.settings().scheme.effective_compressibility(rho);
    let hydrostatic = |z: f64| rho * g * (h - z - alpha * rho * g * (h * z - 0.5 * z * z));
    let mut wetted = BTreeSet::new();
    for ((face, row), (sum, n)) in faces {
        let z = (row as f64 + 0.5) * dz;
        let (got, exact) = if row < 0 {
            (sum / n as f64 - rho * g * dz * 0.5, hydrostatic(0.0))
        } else {
            (sum / n as f64, hydrostatic(z))
        };
        let err = (got - exact) / exact;
        println!(
            "face {face} at z {z:+.3} m: {got:.1} Pa vs {exact:.1} Pa ({:+.2} %)",
            100.0 * err
        );
        assert!(err.abs() < 0.03, "face {face}, z {z}: {got} vs {exact}");
        wetted.insert(face);
    }
    assert_eq!(
        wetted.len(),
        5,
        "the floor, two side walls and two end walls"
    );
    for (k, (sum, z)) in sensor_sum.iter().zip(&sensor_z).enumerate() {
        let (got, exact) = (sum / span, hydrostatic(*z));
        let err = (got - exact) / exact;
        println!(
            "sensor {k} at z {z:.3} m: {got:.1} Pa vs {exact:.1} Pa ({:+.2} %)",
            100.0 * err
        );
        assert!(err.abs() < 0.03, "sensor {k}: {got} vs {exact}");
    }
    for (k, level) in s.gauge_elevations().into_iter().enumerate() {
        println!("gauge {k}: surface {level:.4} m vs fill {h} m");
        assert!((level - h).abs() < 0.5 * dz, "gauge {k}: {level} m");
    }
    let force = impulse / span;
    println!("force {force:?} N vs weight {weight:.3} N");
    assert!(
        (force.z + weight).abs() < 0.01 * weight,
        "{force:?} vs {weight}"
    );
    assert!(force.xy().norm() < 0.01 * weight, "{force:?}");
}

/// A square tank yawing 0.3 rad at 1 Hz about its vertical centre line: by its symmetry the
/// liquid's centre of mass stays on the axis, so the tank feels no horizontal force; each 50 ms
/// mean (a co-simulation step) stays within 1 % of the weight.
#[test]
fn a_square_tank_yawing_about_its_centre_feels_no_horizontal_force() {
    let mut s = solver(box_tank([0.2, 0.2, 0.2], 0.1), 0.02);
    let weight = s.fluid_mass() * s.scene().gravity;
    let yaw = Harmonic {
        amplitude: SixDofPose::new([0.0, 0.0, 0.0, 0.0, 0.0, 0.3]),
        omega: 2.0 * std::f64::consts::PI,
        ramp: 0.5,
    };
    let (mut horizontal, mut yaw_moment) = (0.0f64, 0.0f64);
    for k in 1..=30 {
        let r = s.advance_to(0.05 * k as f64, &yaw).unwrap();
        horizontal = horizontal.max(r.force.xy().norm());
        yaw_moment = yaw_moment.max(r.moment_vector().z.abs());
    }
    println!(
        "largest 50 ms horizontal force {horizontal:.2e} N ({:.3} % of the weight); largest \
         yaw moment {yaw_moment:.4} N m",
        100.0 * horizontal / weight
    );
    assert!(
        horizontal < 0.01 * weight,
        "{horizontal} N against {weight} N"
    );
    assert!(yaw_moment > 0.0, "the yawing walls push the liquid round");
}

/// A tank rolled 0.1 rad and pitched 0.08 rad together and held: once the liquid has settled,
/// its moment about the pivot is its weight at its centroid, the box's liquid below a level
/// surface (a tank-frame plane of slopes a, b through the fill depth h: the centroid lies
/// a L^2 / 12 h and b B^2 / 12 h off the centre, at (h^2 + a^2 L^2 / 12 + b^2 B^2 / 12) / 2 h).
#[test]
fn a_tank_held_rolled_and_pitched_carries_the_hydrostatic_moment() {
    let (l, b, h) = (0.2, 0.16, 0.1);
    let mut s = solver(box_tank([l, b, 0.2], h), 0.02);
    let (roll, pitch, ramp) = (0.1, 0.08, 1.0);
    let tilt = move |t: f64| {
        let (e, de, dde) = smooth_ramp(t, ramp);
        let at = |k: f64| SixDofPose::new([0.0, 0.0, 0.0, roll * k, pitch * k, 0.0]);
        SixDofKinematics {
            pose: at(e),
            velocity: at(de),
            acceleration: at(dde),
        }
    };
    s.advance_to(1.2, &tilt).unwrap();
    let got = s.advance_to(2.2, &tilt).unwrap().moment_vector();
    let held = tilt.kinematics(2.0);
    let rotation = held.rotation();
    let up = rotation.transpose() * VecD::<3>::z();
    let (sx, sy) = (-up.x / up.z, -up.y / up.z);
    let centroid = VecD::<3>::new(
        0.5 * l + sx * l * l / (12.0 * h),
        0.5 * b + sy * b * b / (12.0 * h),
        (h * h + (sx * l).powi(2) / 12.0 + (sy * b).powi(2) / 12.0) / (2.0 * h),
    );
    let weight = s.fluid_mass() * s.scene().gravity;
    let exact = (rotation * (centroid - s.pivot())).cross(&VecD::<3>::new(0.0, 0.0, -weight));
    let err = (got - exact).norm() / exact.norm();
    println!(
        "moment {got:?} N m vs {exact:?} N m: {:.2} % off",
        100.0 * err
    );
    assert!(err < 0.05, "{got:?} against {exact:?}");
}

/// Round faces read the hydrostatic start as square ones do; a sensor on no face and a gauge
/// outside the breadth are refused by name.
#[test]
fn round_sensor_faces_read_as_square_ones_and_bad_sensors_are_refused() {
    use mps_tank::tank::SensorFace;
    let (l, b) = (0.2, 0.12);
    let square = SceneConfig {
        sensors: vec![Vec2::new(0.0, 0.03), Vec2::new(0.08, 0.04)],
        sensor_breadth: vec![0.06, 0.0],
        sensor_sizes: vec![0.025; 2],
        ..box_tank([l, b, 0.2], 0.1)
    };
    let round = SceneConfig {
        sensor_face: SensorFace::Round,
        ..square.clone()
    };
    let read = |scene: SceneConfig| solver(scene, 0.01).last_report().sensor_mean.clone();
    let (sq, ro) = (read(square.clone()), read(round));
    for (k, (a, b)) in sq.iter().zip(&ro).enumerate() {
        println!("sensor {k}: square {a:.1} Pa, round {b:.1} Pa");
        assert!((a - b).abs() < 0.005 * a, "sensor {k}: {a} vs {b}");
    }
    let floating = SceneConfig {
        sensor_breadth: vec![0.06, 0.05],
        ..square.clone()
    };
    let settings = SolverSettings::default();
    let err = Solver3d::new_3d(floating, settings).unwrap_err();
    assert_eq!(err.parameter, "sensor[2]", "{err:?}");
    let gauged = SceneConfig {
        gauges: vec![0.1],
        gauge_breadth: vec![b + 0.01],
        ..square
    };
    let err = Solver3d::new_3d(gauged, settings).unwrap_err();
    assert_eq!(err.parameter, "gauge[1].y");
}

/// The free oscillations of modes (1, 0) (along the length) and (0, 1) (across the breadth) of
/// a box with L != B after one resonant burst along each axis at once (linear modes do not
/// couple): the period of the liquid's centre of mass along each axis against linear theory,
/// omega^2 = g k tanh(k h), k = pi / L and pi / B; each with its damping ratio.
fn mode_periods(spacing: f64) -> [(f64, f64, f64); 2] {
    use mps_tank::study::signal;
    use mps_tank::study::validation::ResonantBurst;
    let (l, b, h) = (0.4, 0.25, 0.15);
    let mut s = solver(box_tank([l, b, 0.3], h), spacing);
    let g = s.scene().gravity;
    let exact = [l, b].map(|width| {
        let k = std::f64::consts::PI / width;
        2.0 * std::f64::consts::PI / (g * k * (k * h).tanh()).sqrt()
    });
    let duration = 3.0 * exact[0];
    let bursts = exact.map(|period| ResonantBurst {
        amplitude: 0.012,
        omega: 2.0 * std::f64::consts::PI / period,
        duration,
    });
    let sway = move |t: f64| {
        let [x, y] = bursts.map(|burst| burst.kinematics(t));
        let both = |x: f64, y: f64| SixDofPose::new([x, y, 0.0, 0.0, 0.0, 0.0]);
        SixDofKinematics {
            pose: both(x.pose.x, y.pose.x),
            velocity: both(x.velocity.x, y.velocity.x),
            acceleration: both(x.acceleration.x, y.acceleration.x),
        }
    };
    let (mut ts, mut centre) = (Vec::new(), [Vec::new(), Vec::new()]);
    let end = duration + 3.0 * exact[0];
    let mut t = 0.0;
    while t < end - 1e-9 {
        t += 0.01;
        s.advance_to(t, &sway).unwrap();
        if t > duration {
            let p = s.particles();
            let at = s.kinematics().placement(s.pivot());
            let fluid = &p.position[..p.n_fluid];
            let sum = fluid.iter().map(|&q| at.to_tank(q)).sum::<VecD<3>>();
            ts.push(t);
            for (axis, c) in centre.iter_mut().enumerate() {
                c.push(sum[axis] / fluid.len() as f64);
            }
        }
    }
    [0, 1].map(|axis| {
        let coarse = signal::fit_damped_coarse(&ts, &centre[axis], exact[axis]);
        let fit = signal::refine_damped(&ts, &centre[axis], coarse, exact[axis]);
        (fit.period, fit.damping_ratio(), exact[axis])
    })
}

#[test]
fn the_first_modes_along_the_length_and_across_the_breadth_have_linear_theorys_periods() {
    let periods = mode_periods(0.02);
    for ((period, damping, exact), name) in periods.into_iter().zip(["(1, 0)", "(0, 1)"]) {
        let err = (period - exact) / exact;
        println!(
            "mode {name}: {period:.4} s vs linear theory {exact:.4} s ({:+.2} %), damping ratio \
             {damping:.3}",
            100.0 * err
        );
        assert!(err.abs() < 0.03, "mode {name}: {period} s vs {exact} s");
    }
}

/// Martin & Moyce's dam break (a column a wide and 2a high, a = 0.2 m, at a / 20 as in 2D) spanning
/// a breadth of three spacings: the surge front and the residual column height within the 2D
/// test's bounds (front RMS 10 % after a time shift of at most 0.5 T, height 0.05).
#[test]
fn a_column_spanning_the_breadth_breaks_as_martin_and_moyce_measured() {
    use mps_tank::study::martin_moyce;
    let (a, spacing) = (0.2, 0.01);
    let scene = SceneConfig {
        tank_breadth: 3.0 * spacing,
        ..martin_moyce::scene(a)
    };
    let g = scene.gravity;
    let mut s = solver(scene, spacing);
    let (mut front, mut height) = (Vec::new(), Vec::new());
    let mut t = 0.0;
    while t < 0.40 {
        t += 0.004;
        s.advance_to(t, &|_| SixDofKinematics::AT_REST).unwrap();
        let p = s.particles();
        let section: Vec<Vec2> = p.position[..p.n_fluid]
            .iter()
            .map(|q| Vec2::new(q.x, q.z))
            .collect();
        let (f, h) = martin_moyce::front_and_height(&section, t, a, spacing, g);
        front.push(f);
        height.push(h);
    }
    let (rms, shift) =
        martin_moyce::front_rms_best_shift(&front, &martin_moyce::experiment_front());
    let height_error = martin_moyce::height_max_error(&height, &martin_moyce::experiment_height());
    println!(
        "3D column: front RMS error {:.2} % after shift {shift:+.2} in T; residual-height error \
         {height_error:.3}",
        100.0 * rms
    );
    assert!(rms <= 0.10, "front RMS {rms}");
    assert!(height_error <= 0.05, "height error {height_error}");
}

/// A 3D state saved mid-run and restored into a fresh solver of the same scene continues bit
/// for bit; a 2D state does not restore into it.
#[test]
fn a_restored_3d_state_continues_bit_for_bit() {
    let scene = box_tank([0.2, 0.12, 0.2], 0.1);
    let motion = Harmonic {
        amplitude: SixDofPose::new([0.01, 0.01, 0.0, 0.05, 0.04, 0.1]),
        omega: 6.0,
        ramp: 0.1,
    };
    let mut s = solver(scene.clone(), 0.02);
    s.advance_to(0.15, &motion).unwrap();
    let saved = s.to_bytes();
    s.advance_to(0.3, &motion).unwrap();
    let mut restored = solver(scene.clone(), 0.02);
    restored.restore_bytes(&saved).unwrap();
    assert_eq!(restored.to_bytes(), saved);
    restored.advance_to(0.3, &motion).unwrap();
    assert_eq!(
        restored.to_bytes(),
        s.to_bytes(),
        "the continuations differ"
    );
    assert!(restored.last_report().moment_vector().norm() > 0.0);
    let plane = mps_tank::mps::Solver::new(scene, SolverSettings::default()).unwrap();
    assert!(restored.restore_bytes(&plane.to_bytes()).is_err());
}

/// A 3D frame as VTK PolyData: every active particle a point with its three tank-frame
/// coordinates, spanning the tank's length, breadth and height.
#[test]
fn a_3d_frame_is_written_with_three_coordinates_per_particle() {
    let s = solver(box_tank([0.2, 0.12, 0.2], 0.1), 0.02);
    let dir = std::env::temp_dir().join(format!("mps-tank-vtp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("frame.vtp");
    mps_tank::study::output::write_vtp(&path, &s).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let n = s.particles().n_active();
    assert!(text.contains(&format!(r#"NumberOfPoints="{n}""#)));
    let points = text
        .split("<Points>")
        .nth(1)
        .unwrap()
        .split("</Points>")
        .next()
        .unwrap();
    let rows: Vec<[f64; 3]> = points
        .lines()
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|x| x.parse().ok())
                .collect();
            (v.len() == 3).then(|| [v[0], v[1], v[2]])
        })
        .collect();
    assert_eq!(rows.len(), n);
    let span = |k: usize| {
        let (lo, hi) = rows
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
                (lo.min(r[k]), hi.max(r[k]))
            });
        hi - lo
    };
    // The wall layer lies half a spacing outside the faces: the spans exceed the inner sizes.
    for (k, inner) in [0.2, 0.12, 0.2].into_iter().enumerate() {
        assert!(span(k) > inner, "axis {k}: span {} m", span(k));
    }
}
