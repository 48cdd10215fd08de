//! mps-tank: run a sloshing study from a scene file, without an FMU host.
//!
//! `cargo run --release --bin mps-tank -- examples/sway_resonance.toml` writes the CSV time
//! series and particle frames (VTK .vtp + .pvd for ParaView, or CSV) to the output directory of
//! the file.
//!
//! `cargo run --release --bin mps-tank -- rao examples/anti_roll_tank.toml [--damping Z]
//! [--modes N]` prints, as CSV, the linear model's transfer functions for the scene's tank: the
//! force and moment amplitude and phase per unit sway, heave and roll against frequency, from
//! 0.2 to 3 times the first natural frequency, with the damping it uses.

use mps_tank::modal::transfer::Dof;
use mps_tank::modal::{ModalSettings, ModalTank};
use mps_tank::mps::Solver;
use mps_tank::study::{Study, output};
use std::io::Write;
use std::path::Path;
use std::time::Instant;

const USAGE: &str = "usage: mps-tank <scene.toml>\n       mps-tank rao <scene.toml> [--damping Z] [--modes N]\n\n\
The first runs the study the scene file describes (see examples/*.toml); the second prints the\n\
linear model's transfer functions for its tank (CSV).";

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.as_slice() {
        [flag] if flag == "--help" || flag == "-h" => {
            println!("{USAGE}");
            return;
        }
        [scene] => run(Path::new(scene)),
        [rao, scene, options @ ..] if rao == "rao" => transfer_functions(Path::new(scene), options),
        _ => {
            eprintln!("{USAGE}");
            std::process::exit(2);
        }
    };
    if let Err(e) = result {
        eprintln!("mps-tank: {e}");
        std::process::exit(1);
    }
}

/// `mps-tank rao`: the linear model of the scene's tank, its first mode and damping, then one
/// CSV row per motion and frequency.
fn transfer_functions(path: &Path, options: &[String]) -> Result<(), Box<dyn std::error::Error>> {
    let option = |name: &str| -> Result<Option<f64>, String> {
        match options.iter().position(|a| a == name) {
            None => Ok(None),
            Some(i) => options
                .get(i + 1)
                .and_then(|v| v.parse().ok())
                .map(Some)
                .ok_or_else(|| format!("{name} takes a number")),
        }
    };
    let settings = ModalSettings {
        damping_ratio: option("--damping")?,
        modes: option("--modes")?.map_or(ModalSettings::default().modes, |n| n as usize),
    };
    let study = Study::load(path)?;
    let tank = ModalTank::new(study.scene.clone(), settings)?;
    let (sigma, zeta) = (tank.modes()[0].sigma, tank.damping()[0]);
    let source = if settings.damping_ratio.is_some() {
        "as set"
    } else {
        "the laminar boundary-layer estimate"
    };
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "# {}: first sloshing mode {:.4} rad/s (period {:.4} s), damping ratio {zeta:.5} ({source}), {} modes",
        path.display(),
        sigma,
        2.0 * std::f64::consts::PI / sigma,
        tank.modes().len()
    )?;
    writeln!(
        out,
        "# amplitudes per unit motion (m or rad) in N, N m; phases in degrees, of the load against the motion; force in the tank frame, moment about the pivot"
    )?;
    writeln!(
        out,
        "dof,omega_rad_s,period_s,force_x_amp,force_x_phase_deg,force_z_amp,force_z_phase_deg,moment_amp,moment_phase_deg"
    )?;
    let count = 140;
    for dof in Dof::ALL {
        for k in 0..=count {
            let omega = sigma * (0.2 + 2.8 * k as f64 / count as f64);
            let r = tank.transfer(dof, omega);
            let polar = |c: nalgebra::Complex<f64>| (c.norm(), c.arg().to_degrees());
            let ((fx, px), (fz, pz), (m, pm)) =
                (polar(r.force_x), polar(r.force_z), polar(r.moment));
            writeln!(
                out,
                "{},{omega:.5},{:.5},{fx:.6e},{px:.3},{fz:.6e},{pz:.3},{m:.6e},{pm:.3}",
                dof.name(),
                2.0 * std::f64::consts::PI / omega
            )?;
        }
    }
    Ok(())
}

fn run(path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let study = Study::load(path)?;
    std::fs::create_dir_all(study.directory.join("frames"))?;
    let mut solver = Solver::new(study.scene.clone(), study.settings)?;
    let series_path = study.directory.join("timeseries.csv");
    let mut series = std::io::BufWriter::new(std::fs::File::create(&series_path)?);
    writeln!(
        series,
        "{}",
        output::timeseries_header(
            study.scene.sensors.len(),
            study.scene.gauges.len(),
            study.scene.geometry.internals.len(),
        )
    )?;
    writeln!(series, "{}", output::timeseries_row(&solver))?;
    let mut frames = Vec::new();
    let write_frame = |s: &Solver, frames: &mut Vec<(f64, String)>| -> std::io::Result<()> {
        let k = frames.len();
        if study.vtk {
            output::write_vtp(
                &study.directory.join(format!("frames/particles_{k:05}.vtp")),
                s,
            )?;
        }
        if study.csv_frames {
            output::write_particle_csv(
                &study.directory.join(format!("frames/particles_{k:05}.csv")),
                s,
            )?;
        }
        frames.push((s.time(), format!("frames/particles_{k:05}.vtp")));
        Ok(())
    };
    if study.frame_interval > 0.0 {
        write_frame(&solver, &mut frames)?;
    }
    let lay = solver.layout();
    println!(
        "{}: {} fluid particles ({:.3} kg), {} s at l0 = {:.5} m (dx {:.5}, dz {:.5}) -> {}",
        path.display(),
        solver.particles().n_fluid,
        solver.fluid_mass(),
        study.duration,
        lay.l0,
        lay.dx,
        lay.dz,
        study.directory.display()
    );
    let steps = (study.duration / study.interval).round() as usize;
    let frame_every = if study.frame_interval > 0.0 {
        (study.frame_interval / study.interval).round().max(1.0) as usize
    } else {
        0
    };
    let start = Instant::now();
    for k in 1..=steps {
        let t = k as f64 * study.interval;
        solver
            .advance_to(t, study.motion.as_ref())
            .map_err(|e| format!("simulation stopped: {e}"))?;
        writeln!(series, "{}", output::timeseries_row(&solver))?;
        if frame_every > 0 && k % frame_every == 0 {
            write_frame(&solver, &mut frames)?;
        }
        if k % 20 == 0 || k == steps {
            progress(k, steps, t, start.elapsed().as_secs_f64());
        }
    }
    eprintln!();
    series.flush()?;
    if study.vtk && !frames.is_empty() {
        output::write_pvd(&study.directory.join("particles.pvd"), &frames)?;
    }
    let wall = start.elapsed().as_secs_f64();
    println!(
        "done: {:.1} s wall for {} s simulated ({:.2} s per simulated s); {}",
        wall,
        study.duration,
        wall / study.duration,
        series_path.display()
    );
    Ok(())
}

/// A one-line progress bar on stderr.
fn progress(k: usize, n: usize, t: f64, wall: f64) {
    let width = 30;
    let done = width * k / n.max(1);
    let eta = if k > 0 {
        wall * (n - k) as f64 / k as f64
    } else {
        0.0
    };
    eprint!(
        "\r[{}{}] t = {t:.2} s, {wall:.0} s elapsed, ~{eta:.0} s left ",
        "#".repeat(done),
        " ".repeat(width - done)
    );
    let _ = std::io::stderr().flush();
}
