//! The particle model's energy budget (src/mps/energy.rs). For every scheme, a tank at rest and
//! its twin swayed by one resonant burst and then held: over each step the change of the
//! fluid's kinetic plus potential energy is the sum of what the ingredients did to it, and the
//! viscous term dissipates the sloshing. Prints each ingredient's work in both.

mod common;

use mps_tank::mps::energy::{self, EnergyBudget};
use mps_tank::mps::kinematics::{AtRest, TankKinematics};
use mps_tank::mps::{PressureScheme, Solver, TankMotion};
use mps_tank::study::validation::ResonantBurst;
use std::f64::consts::PI;

fn fluid_energy(s: &Solver) -> f64 {
    let p = s.particles();
    let n = p.n_fluid;
    energy::mechanical(
        s.particle_mass(),
        s.scene().gravity,
        &p.position[..n],
        &p.velocity[..n],
    )
}

/// Advances `s` by `step` under `motion` and checks that the budget closes to `tolerance` \[J\];
/// returns the step's budget.
fn step(s: &mut Solver, motion: &dyn TankMotion, step: f64, tolerance: f64) -> EnergyBudget {
    let before = fluid_energy(s);
    s.advance_to(s.time() + step, motion).unwrap();
    let budget = s.last_report().energy;
    let change = fluid_energy(s) - before;
    assert!(
        (change - budget.total()).abs() < tolerance,
        "t = {}: the energy changed by {change} J, the budget says {}",
        s.time(),
        budget.total()
    );
    budget
}

#[test]
fn the_budget_closes_and_viscosity_dissipates_the_sloshing() {
    let (depth, l0, dt) = (0.3, 0.02, 0.01);
    let k = PI / 1.0;
    let omega = (9.81 * k * (k * depth).tanh()).sqrt();
    let period = 2.0 * PI / omega;
    let (settle, held) = (0.5, 0.5 + period + 0.5);
    let end = held + 2.0;
    // One resonant period of sway, 20 mm, from `settle`.
    let burst = ResonantBurst {
        amplitude: 0.02,
        omega,
        duration: period,
    };
    let sway = |t: f64| {
        if t <= settle {
            TankKinematics::AT_REST
        } else {
            burst.kinematics(t - settle)
        }
    };
    for scheme in PressureScheme::ALL {
        let scene = common::calm_tank(depth, &[]);
        let (mut swayed, mut calm) = (
            common::solver(scene.clone(), scheme, l0),
            common::solver(scene, scheme, l0),
        );
        // Rounding of a sum over some 750 particles against the potential energy (~130 J).
        let tolerance = 1e-9 * fluid_energy(&calm).abs();
        let (mut moving, mut still) = (EnergyBudget::default(), EnergyBudget::default());
        while calm.time() < end - 1e-9 {
            let a = step(&mut swayed, &sway, dt, tolerance);
            let b = step(&mut calm, &AtRest, dt, tolerance);
            if calm.time() > held {
                moving.add(&a);
                still.add(&b);
            }
        }
        let show = |b: &EnergyBudget| {
            let terms: Vec<String> = EnergyBudget::NAMES
                .iter()
                .zip(b.terms())
                .map(|(name, x)| format!("{name} {x:+.4}"))
                .collect();
            terms.join(", ")
        };
        let p = swayed.particles();
        let kinetic = energy::kinetic(swayed.particle_mass(), &p.velocity[..p.n_fluid]);
        println!(
            "{scheme:?}, 2 s of free sloshing after a resonant burst (kinetic energy at the end \
             {kinetic:.4} J), per ingredient [J]: {}\n  its calm twin: {}",
            show(&moving),
            show(&still)
        );
        assert!(
            moving.viscosity < 0.0 && moving.viscosity < still.viscosity,
            "{scheme:?}: viscosity gave {} J sloshing, {} J calm",
            moving.viscosity,
            still.viscosity
        );
    }
}
