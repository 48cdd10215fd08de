//! The peers' 2D dam break: a 1 m wide, 2 m high water column in a 4 m wide tank, 1 s simulated,
//! at l0 = 0.02 m and 0.01 m. Prints wall seconds per simulated second, sub-steps, mean PCG
//! iterations per sub-step and microseconds per particle-step, for each pressure scheme.
//!
//! `cargo bench --bench dam_break`; MPS_BENCH_SECONDS shortens the simulated time,
//! MPS_BENCH_SPACINGS picks the spacings (comma-separated), MPS_BENCH_SCHEMES one scheme
//! (standard or improved), MPS_BENCH_PRECONDITIONER the PCG preconditioner (ic or amg),
//! MPS_BENCH_COURANT the Courant number (default 0.2, the solver's default), MPS_BENCH_TOLERANCE
//! the PCG tolerance (default the solver's), MPS_BENCH_THREADS the solver's threads (default one
//! per core). A run that fails (the solver's typed error) prints FAILED
//! with the error instead of its timing.

use mps_tank::mps::kinematics::AtRest;
use mps_tank::mps::pressure::pcg::Preconditioner;
use mps_tank::mps::{
    PressureScheme, SceneConfig, SchemeOptions, Solver, SolverSettings, StepProfile, Vec2,
};
use std::time::Instant;

mod common;

/// The scheme's name as the rows print it.
fn label(scheme: PressureScheme) -> String {
    format!("{scheme:?}").to_lowercase()
}

fn main() {
    let seconds: f64 = std::env::var("MPS_BENCH_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    let spacings: Vec<f64> = std::env::var("MPS_BENCH_SPACINGS")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![0.02, 0.01]);
    let schemes: Vec<PressureScheme> = match std::env::var("MPS_BENCH_SCHEMES").as_deref() {
        Ok("standard") => vec![PressureScheme::Standard],
        Ok("improved") => vec![PressureScheme::Improved],
        _ => vec![PressureScheme::Improved, PressureScheme::Standard],
    };
    let courant: f64 = std::env::var("MPS_BENCH_COURANT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(SolverSettings::default().courant);
    println!(
        "dam break 1 m x 2 m column, 4 m tank, {seconds} s simulated, Courant {courant}, {} threads",
        rayon::current_num_threads()
    );
    println!(
        "{:<9} {:>7} {:>8} {:>12} {:>9} {:>10} {:>14} {:>13}",
        "scheme",
        "l0 [m]",
        "fluid",
        "wall s/sim s",
        "substeps",
        "PCG it/st",
        "us/particle-st",
        "wall contacts"
    );
    let mut profiles = Vec::new();
    for &l0 in &spacings {
        for &scheme in &schemes {
            let scene = SceneConfig {
                sensors: vec![Vec2::new(4.0, 0.1)],
                ..common::peers_dam_break(l0)
            };
            let mut settings = SolverSettings {
                scheme: SchemeOptions::of(scheme),
                courant,
                ..Default::default()
            };
            if let Some(threads) = std::env::var("MPS_BENCH_THREADS")
                .ok()
                .and_then(|s| s.parse().ok())
            {
                settings.threads = threads;
            }
            if let Some(tol) = std::env::var("MPS_BENCH_TOLERANCE")
                .ok()
                .and_then(|s| s.parse().ok())
            {
                settings.ppe_tolerance = tol;
            }
            match std::env::var("MPS_BENCH_PRECONDITIONER").as_deref() {
                Ok("ic") => settings.preconditioner = Preconditioner::IncompleteCholesky,
                Ok("amg") => settings.preconditioner = Preconditioner::Multigrid,
                _ => {}
            }
            let mut s = Solver::new(scene, settings).expect("scene");
            let n = s.particles().n_active();
            let (mut substeps, mut iterations, mut contacts) = (0usize, 0usize, 0usize);
            let mut profile = StepProfile::default();
            let start = Instant::now();
            let mut t = 0.0;
            let mut failure = None;
            while t < seconds - 1e-9 {
                t = (t + 0.01).min(seconds);
                match s.advance_to(t, &AtRest) {
                    Ok(r) => {
                        substeps += r.substeps;
                        iterations += r.ppe_iterations;
                        contacts += r.wall_contacts;
                        profile.add(&r.profile);
                    }
                    Err(e) => {
                        failure = Some(e);
                        break;
                    }
                }
            }
            let wall = start.elapsed().as_secs_f64();
            if let Some(e) = failure {
                // A configuration that breaks is a result too: say where, keep benchmarking.
                println!(
                    "{:<9} {:>7} {:>8} FAILED after {substeps} sub-steps: {e}",
                    label(scheme),
                    l0,
                    s.particles().n_fluid,
                );
                continue;
            }
            println!(
                "{:<9} {:>7} {:>8} {:>12.2} {:>9} {:>10.1} {:>14.2} {:>13}",
                label(scheme),
                l0,
                s.particles().n_fluid,
                wall / seconds,
                substeps,
                iterations as f64 / substeps.max(1) as f64,
                1e6 * wall / (substeps.max(1) * n) as f64,
                contacts
            );
            profiles.push((scheme, l0, substeps, profile));
        }
    }
    // Where the time of a sub-step goes (ms per sub-step; the phases of StepProfile).
    if profiles.is_empty() {
        return;
    }
    println!(
        "{:<9} {:>7} {:>8} {:>8} {:>8} {:>8} {:>8} {:>10} {:>8}",
        "ms/substep",
        "l0 [m]",
        "search",
        "predict",
        "density",
        "assembly",
        "solve",
        "correction",
        "sum"
    );
    for (scheme, l0, substeps, p) in profiles {
        let ms = |x: f64| 1e3 * x / substeps.max(1) as f64;
        println!(
            "{:<9} {:>7} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>10.2} {:>8.2}",
            label(scheme),
            l0,
            ms(p.search),
            ms(p.predict),
            ms(p.density),
            ms(p.assembly),
            ms(p.solve),
            ms(p.correction),
            ms(p.total())
        );
    }
}
