//! Couples ShipRoll.fmu and MpsTank.fmu with the Rust `fmi` crate, a sequential master under the
//! FMI convention (a value set before `doStep(t, h)` is the input at t): each step the tank takes
//! the ship's roll at t and steps, then the ship takes the tank's moment over [t, t + h] and
//! steps. (The crate has no fmi2SetRealInputDerivatives, so the tank extrapolates the angle from
//! its history; the fmpy master in examples/ship_roll.py passes the rate and acceleration as
//! derivatives.)
//!
//! `scripts/build-fmu && cargo run --release --example ship_roll -- [stop s] [depth m] [wave moment N m]`

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use std::path::Path;

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    use fmi::traits::FmiImport;
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

fn start(inst: &mut InstanceCS, values: &[(u32, f64)]) {
    inst.setup_experiment(None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(inst).expect("enter initialization");
    for &(r, v) in values {
        inst.set_real(&[r], &[v]).expect("start value");
    }
    Common::exit_initialization_mode(inst).expect("exit initialization");
}

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let (stop, depth, h) = (
        args.first().copied().unwrap_or(10.0),
        args.get(1).copied().unwrap_or(0.1),
        0.01,
    );
    // Optional third argument: the wave moment amplitude [N m] (default: the ship model's).
    let wave_moment = args.get(2).copied();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu");
    let ship_fmu: Fmi2Import = fmi::import::from_path(dir.join("ShipRoll.fmu"))
        .expect("ShipRoll.fmu (run scripts/build-fmu)");
    let tank_fmu: Fmi2Import = fmi::import::from_path(dir.join("MpsTank.fmu"))
        .expect("MpsTank.fmu (run scripts/build-fmu)");
    let mut ship = ship_fmu.instantiate_cs("ship", false, true).expect("ship");
    let mut tank = tank_fmu.instantiate_cs("tank", false, true).expect("tank");
    let (s_moment, s_theta, s_omega, s_alpha) = (
        vr(&ship_fmu, "tank.moment"),
        vr(&ship_fmu, "roll.theta"),
        vr(&ship_fmu, "roll.omega"),
        vr(&ship_fmu, "roll.alpha"),
    );
    let (t_theta, t_moment) = (vr(&tank_fmu, "motion.theta"), vr(&tank_fmu, "moment.y"));
    let ship_start: Vec<_> = wave_moment
        .map(|m| (vr(&ship_fmu, "wave.moment_amplitude"), m))
        .into_iter()
        .collect();
    start(&mut ship, &ship_start);
    start(&mut tank, &[(vr(&tank_fmu, "fluid.depth"), depth)]);
    let steps = (stop / h).round() as usize;
    let mut late = Vec::new();
    // The ship's roll at the start of each step (after initialisation: at t = 0).
    let mut roll = [0.0; 3];
    ship.get_real(&[s_theta, s_omega, s_alpha], &mut roll)
        .expect("roll");
    for k in 0..steps {
        let t = k as f64 * h;
        tank.set_real(&[t_theta], &[roll[0]]).expect("set theta");
        tank.do_step(t, h, true).expect("tank step");
        let mut moment = [0.0];
        tank.get_real(&[t_moment], &mut moment).expect("moment");
        ship.set_real(&[s_moment], &moment).expect("set moment");
        ship.do_step(t, h, true).expect("ship step");
        ship.get_real(&[s_theta, s_omega, s_alpha], &mut roll)
            .expect("roll");
        if k >= 3 * steps / 4 {
            late.push(roll[0]);
        }
    }
    let (lo, hi) = late
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    println!(
        "roll amplitude over the last quarter of {stop} s with {depth} m of water: {:.5} rad",
        0.5 * (hi - lo)
    );
}
