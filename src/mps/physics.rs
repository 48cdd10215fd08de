//! The particle model behind [`TankPhysics`]: the solver plus the measurements of its current
//! state, taken once per advance (a gauge scans every particle), so each read is a lookup.

use super::energy;
use super::measure::Measurements;
use super::solver::Solver;
use crate::mps::SceneConfig;
use crate::mps::kinematics::{TankKinematics, TankMotion};
use crate::physics::{EnergyTerm, PhysicsError, Quantity, TankPhysics, run_up_steepness};
use crate::tank::CarriedFluid;

/// A particle solver with the measurements of its state.
pub struct ParticleTank {
    solver: Solver,
    measured: Measurements,
    steepness: f64,
}

impl ParticleTank {
    pub fn new(solver: Solver) -> Self {
        let measured = solver.measure();
        let mut tank = Self {
            solver,
            measured,
            steepness: 0.0,
        };
        tank.remeasure();
        tank
    }

    pub fn solver(&self) -> &Solver {
        &self.solver
    }

    fn remeasure(&mut self) {
        let s = &self.solver;
        self.measured = s.measure();
        // The surface against the end walls, read like a gauge two spacings inside each wall
        // (where its hat, two spacings either side, lies wholly in the fluid).
        let (l0, sc) = (s.spacing(), s.scene());
        let at = s.surface_elevations(&[2.0 * l0, sc.tank_length - 2.0 * l0]);
        let depth = sc.fluid_depth;
        self.steepness = run_up_steepness(at[0] - depth, at[1] - depth, sc.tank_length, depth);
    }
}

impl TankPhysics for ParticleTank {
    /// The fill as the lattice carries it.
    fn carried_fluid(&self) -> CarriedFluid {
        *self.solver.carried_fluid()
    }

    fn scene(&self) -> &SceneConfig {
        self.solver.scene()
    }

    fn kinematics(&self) -> TankKinematics {
        *self.solver.kinematics()
    }

    fn set_start_time(&mut self, t0: f64) {
        self.solver.set_start_time(t0);
        self.remeasure();
    }

    fn place_rigidly(&mut self, kin: TankKinematics) -> Result<(), PhysicsError> {
        self.solver.place_rigidly(kin)?;
        self.remeasure();
        Ok(())
    }

    fn advance_to(&mut self, t_end: f64, motion: &dyn TankMotion) -> Result<(), PhysicsError> {
        self.solver.advance_to(t_end, motion)?;
        self.remeasure();
        Ok(())
    }

    fn read(&self, q: Quantity) -> f64 {
        let (m, r) = (&self.measured, self.solver.last_report());
        match q {
            Quantity::SensorPressure(k) => m.sensor_pressure[k],
            Quantity::SensorMax(k) => r.sensor_max[k],
            Quantity::SensorMean(k) => r.sensor_mean[k],
            Quantity::ForceX => m.force.x,
            Quantity::ForceZ => m.force.y,
            Quantity::Moment => m.moment,
            Quantity::InternalLoad(k, c) => r.internal_loads.get(k).map_or(0.0, |l| l[c]),
            Quantity::GaugeElevation(k) => m.gauge_elevation[k],
            Quantity::Steepness => self.steepness,
            Quantity::Substeps => r.substeps as f64,
            Quantity::FirstModeDamping => 0.0,
            Quantity::FluidParticles => m.fluid_inside as f64,
            Quantity::PpeIterations => r.ppe_iterations as f64,
            Quantity::WallContacts => r.wall_contacts as f64,
            Quantity::MaxCourant => r.max_courant,
            Quantity::MinPairDistance => r.min_pair_distance,
            Quantity::Energy(term) => self.energy(term),
        }
    }

    fn summary(&self) -> String {
        let r = self.solver.last_report();
        format!(
            "t = {:.4} s: {} sub-steps, {} PCG iterations (residual {:.1e}), max Courant {:.3}, min pair {:.2} l0",
            self.solver.time(),
            r.substeps,
            r.ppe_iterations,
            r.ppe_residual,
            r.max_courant,
            r.min_pair_distance
        )
    }

    fn to_bytes(&self) -> Vec<u8> {
        self.solver.to_bytes()
    }

    fn restore_bytes(&mut self, bytes: &[u8]) -> Result<(), PhysicsError> {
        self.solver.restore_bytes(bytes)?;
        self.remeasure();
        Ok(())
    }
}

impl ParticleTank {
    /// The fluid's energy at the end of the last advance, or what an ingredient did to it.
    fn energy(&self, term: EnergyTerm) -> f64 {
        let (s, e) = (&self.solver, &self.solver.last_report().energy);
        let p = s.particles();
        let (n_f, mass, g) = (p.n_fluid, s.particle_mass(), s.scene().gravity);
        match term {
            EnergyTerm::Kinetic => energy::kinetic(mass, &p.velocity[..n_f]),
            EnergyTerm::Potential => energy::potential(mass, g, &p.position[..n_f]),
            EnergyTerm::Work(k) => e.terms().get(k).copied().unwrap_or(0.0),
        }
    }
}
