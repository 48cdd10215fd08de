//! A 3D dam break: a water column 0.2 m long, 0.4 m high across the whole 0.2 m breadth, at the
//! end of a 0.8 m x 0.2 m x 0.4 m box (Martin & Moyce's a = 0.2 m, extruded), 0.5 s simulated
//! in the default scheme at two spacings. Prints particles, wall seconds per simulated second,
//! sub-steps, mean PCG iterations per sub-step, microseconds per particle-step, where the
//! sub-step's time goes, and the process's peak resident memory; the slope of the peak between
//! the two spacings is the memory of one more particle, free of the fixed costs.
//!
//! `cargo bench --bench dam_break_3d`; MPS_BENCH_SECONDS shortens the simulated time,
//! MPS_BENCH_SPACINGS picks the spacings (comma-separated, coarsest first).

use mps_tank::mps::{SceneConfig, Solver3d, SolverSettings, StepProfile, Vec2};
use mps_tank::tank::six_dof::SixDofKinematics;
use std::time::Instant;

/// The process's peak resident set \[bytes\] (VmHWM), or 0 where /proc does not tell.
fn peak_resident() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map_or(0.0, |kb| kb * 1024.0)
}

fn main() {
    let seconds: f64 = std::env::var("MPS_BENCH_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.5);
    let spacings: Vec<f64> = std::env::var("MPS_BENCH_SPACINGS")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![0.02, 0.0125]);
    let scene = SceneConfig {
        tank_length: 0.8,
        tank_breadth: 0.2,
        tank_height: 0.4,
        fluid_depth: 0.4,
        column_length: 0.2,
        pivot: Vec2::new(0.4, 0.0),
        sensors: vec![],
        gauges: vec![],
        ..Default::default()
    };
    println!(
        "3D dam break, 0.2 x 0.2 x 0.4 m column in a 0.8 x 0.2 x 0.4 m box, {seconds} s simulated, \
         smooth scheme, {} threads",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "{:>7} {:>7} {:>9} {:>12} {:>9} {:>10} {:>14} {:>13}",
        "l0 [m]",
        "fluid",
        "particles",
        "wall s/sim s",
        "substeps",
        "PCG it/st",
        "us/particle-st",
        "peak RSS [MB]"
    );
    let mut peaks = Vec::new();
    let mut profiles = Vec::new();
    for &spacing in &spacings {
        let settings = SolverSettings {
            spacing,
            ..Default::default()
        };
        let mut s = Solver3d::new_3d(scene.clone(), settings).expect("scene");
        let (fluid, n) = (s.particles().n_fluid, s.particles().n_active());
        let (mut substeps, mut iterations) = (0usize, 0usize);
        let mut profile = StepProfile::default();
        let start = Instant::now();
        let mut t = 0.0;
        while t < seconds - 1e-9 {
            t = (t + 0.01).min(seconds);
            match s.advance_to(t, &|_| SixDofKinematics::AT_REST) {
                Ok(r) => {
                    substeps += r.substeps;
                    iterations += r.ppe_iterations;
                    profile.add(&r.profile);
                }
                Err(e) => {
                    println!("{spacing:>7} FAILED at {t} s: {e}");
                    return;
                }
            }
        }
        let wall = start.elapsed().as_secs_f64();
        let peak = peak_resident();
        println!(
            "{spacing:>7} {fluid:>7} {n:>9} {:>12.1} {substeps:>9} {:>10.1} {:>14.2} {:>13.1}",
            wall / seconds,
            iterations as f64 / substeps as f64,
            1e6 * wall / (substeps * n) as f64,
            peak / 1e6
        );
        peaks.push((n as f64, peak));
        profiles.push((spacing, substeps, profile));
    }
    println!("where a sub-step's time goes [ms]");
    println!(
        "{:>7} {:>8} {:>8} {:>8} {:>9} {:>8} {:>11}",
        "l0 [m]", "search", "predict", "density", "assembly", "solve", "correction"
    );
    for (spacing, substeps, p) in profiles {
        let ms = |x: f64| 1e3 * x / substeps as f64;
        println!(
            "{spacing:>7} {:>8.2} {:>8.2} {:>8.2} {:>9.2} {:>8.2} {:>11.2}",
            ms(p.search),
            ms(p.predict),
            ms(p.density),
            ms(p.assembly),
            ms(p.solve),
            ms(p.correction)
        );
    }
    if let [(n0, m0), (n1, m1)] = peaks[..] {
        println!(
            "peak memory per particle more: {:.2} KB (peak RSS slope between the spacings)",
            (m1 - m0) / (n1 - n0) / 1e3
        );
    }
}
