//! A fingerprint of every output of MpsTank on a fixed scene: for each model and scheme, the
//! default tank at 0.02 m swayed, heaved and rolled for 2 s in 10 ms steps, every output read
//! after every step and hashed bit for bit. A refactoring that must not change behaviour prints
//! the same lines before and after.
//!
//!     cargo run --release --example output_fingerprint

use mps_tank::fmi2::model::CoSimModel;
use mps_tank::fmi2::variables::{Causality, ModelInfo, VarType};
use mps_tank::models::tank;

/// FNV-1a over 64-bit words: stable across builds and platforms, no dependency.
struct Fnv(u64);

impl Fnv {
    fn add(&mut self, word: u64) {
        for b in word.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x100_0000_01b3);
        }
    }
}

fn vr(info: &ModelInfo, name: &str) -> u32 {
    info.variable_named(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// One configuration: its name, Integer and Real parameters set on top of the defaults.
type Configuration = (
    &'static str,
    &'static [(&'static str, i32)],
    &'static [(&'static str, f64)],
);

fn run(info: &ModelInfo, (_, integers, reals): &Configuration) -> Result<(u64, String), String> {
    let mut fmu: Box<dyn CoSimModel> = tank::create();
    fmu.set_real(vr(info, "particle.spacing"), 0.02)?;
    fmu.set_integer(vr(info, "solver.threads"), 2)?;
    for (name, value) in *integers {
        fmu.set_integer(vr(info, name), *value)?;
    }
    for (name, value) in *reals {
        fmu.set_real(vr(info, name), *value)?;
    }
    fmu.initialize(0.0)?;
    let motion = ["motion.x", "motion.z", "motion.theta"].map(|n| vr(info, n));
    // In the order of (type, value reference), which does not depend on the table's layout; the
    // outputs added since c5b50d2 (profile, frozen liquid, damping, dispersion, internals' loads,
    // energy budget) are left out, so that the same physics prints the same lines there and here.
    let added = [
        "profile[",
        "frozen.",
        "linear.damping_ratio",
        "shallow.dispersion_error",
        "internal[",
        "energy.",
    ];
    let mut outputs: Vec<_> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .filter(|v| !added.iter().any(|a| v.name.starts_with(a)))
        .collect();
    outputs.sort_by_key(|v| (v.var_type, v.value_reference));
    let mut hash = Fnv(0xcbf2_9ce4_8422_2325);
    let h = 0.01;
    let mut last = String::new();
    for k in 0..200 {
        let t = k as f64 * h;
        let w = 2.0 * std::f64::consts::PI / 1.2;
        fmu.set_real(motion[0], 0.02 * (w * t).sin())?;
        fmu.set_real(motion[1], 0.005 * (1.3 * w * t).sin())?;
        fmu.set_real(motion[2], 0.03 * (0.8 * w * t).sin())?;
        if k % 3 == 0 {
            fmu.set_input_derivative(motion[0], 1, 0.02 * w * (w * t).cos())?;
        }
        fmu.do_step(t, h)?;
        for v in &outputs {
            let word = match v.var_type {
                VarType::Real => fmu.get_real(v.value_reference).to_bits(),
                VarType::Integer => fmu.get_integer(v.value_reference) as u64,
                VarType::Boolean => u64::from(fmu.get_boolean(v.value_reference)),
                VarType::String => 0,
            };
            hash.add(word);
        }
        last = format!(
            "force.x {:.6e} moment.y {:.6e}",
            fmu.get_real(vr(info, "force.x")),
            fmu.get_real(vr(info, "moment.y"))
        );
    }
    Ok((hash.0, last))
}

fn main() -> Result<(), String> {
    let info = tank::model_info();
    let configurations: [Configuration; 8] = [
        ("particles, standard", &[("solver.scheme", 0)], &[]),
        ("particles, improved", &[("solver.scheme", 1)], &[]),
        ("particles, smooth", &[("solver.scheme", 2)], &[]),
        ("linear", &[("solver.model", 1)], &[]),
        ("shallow", &[("solver.model", 2)], &[]),
        (
            "particles, improved, 2.4 l0, collision, 8 m/s",
            &[("solver.scheme", 1)],
            &[
                ("solver.kernel_radius", 2.4),
                ("solver.pair_collision", 1.0),
                ("solver.sound_speed", 8.0),
            ],
        ),
        (
            "particles, impact, 8 m/s",
            &[("solver.scheme", 3)],
            &[("solver.sound_speed", 8.0)],
        ),
        ("particles, impact", &[("solver.scheme", 3)], &[]),
    ];
    for c in &configurations {
        let (hash, last) = run(&info, c)?;
        println!("{:<46} {hash:016x}  (at 2 s: {last})", c.0);
    }
    Ok(())
}
