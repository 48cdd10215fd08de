//! The shallow-water model behind the FMU's model trait.

use super::ShallowTank;
use crate::physics::{PhysicsError, Quantity, TankPhysics};
use crate::tank::kinematics::{TankKinematics, TankMotion};
use crate::tank::{CarriedFluid, SceneConfig};

impl TankPhysics for ShallowTank {
    fn scene(&self) -> &SceneConfig {
        &self.scene
    }

    /// The fill as the cells hold it (a dam-break column to within half a cell).
    fn carried_fluid(&self) -> CarriedFluid {
        let sc = &self.scene;
        let volume = self.volume();
        CarriedFluid::block(
            volume / sc.fluid_depth,
            sc.fluid_depth,
            sc.density * volume * sc.tank_breadth,
        )
    }

    fn kinematics(&self) -> TankKinematics {
        self.kinematics
    }

    fn set_start_time(&mut self, t0: f64) {
        ShallowTank::set_start_time(self, t0);
    }

    fn place_rigidly(&mut self, kin: TankKinematics) -> Result<(), PhysicsError> {
        Ok(ShallowTank::place_rigidly(self, kin)?)
    }

    fn advance_to(&mut self, t_end: f64, motion: &dyn TankMotion) -> Result<(), PhysicsError> {
        Ok(ShallowTank::advance_to(self, t_end, motion)?)
    }

    fn read(&self, q: Quantity) -> f64 {
        match q {
            Quantity::SensorPressure(k) => self.end.sensors[k],
            Quantity::SensorMax(k) => self.sensor_max[k],
            Quantity::SensorMean(k) => self.sensor_mean[k],
            Quantity::ForceX => self.mean_force.x,
            Quantity::ForceZ => self.mean_force.y,
            Quantity::Moment => self.mean_moment,
            Quantity::GaugeElevation(k) => self.surface_elevation(self.scene.gauges[k]),
            Quantity::Steepness => self.steepness,
            Quantity::Substeps => self.substeps as f64,
            Quantity::FirstModeDamping
            | Quantity::FluidParticles
            | Quantity::PpeIterations
            | Quantity::WallContacts
            | Quantity::MaxCourant
            | Quantity::MinPairDistance
            | Quantity::InternalLoad(..)
            | Quantity::Energy(_) => 0.0,
        }
    }

    fn summary(&self) -> String {
        format!(
            "t = {:.4} s: shallow-water model, {} sub-steps, run-up steepness {:.3}",
            self.time, self.substeps, self.steepness
        )
    }

    fn take_warnings(&mut self) -> Vec<String> {
        let mut warnings = Vec::new();
        if let Some((time, gravity)) = self.take_lifted() {
            warnings.push(format!(
                "t = {time:.4} s: the effective gravity normal to the bottom fell to {gravity:.3} \
                 m/s2: the tank's motion lifts the liquid off its bottom, which the shallow-water \
                 model holds at {} g, so its loads there are approximate (a jerk at the start: \
                 ramp the motion in or give its derivatives; solver.model = 0 resolves it)",
                crate::shallow::LIFT_FLOOR
            ));
        }
        if self.take_roof_reached() {
            warnings.push(format!(
                "t = {:.4} s: the surface reached the roof (tank.height {} m), which the \
                 shallow-water model does not hold: its loads leave out the roof's; \
                 solver.model = 0 (particles) resolves it",
                self.time, self.scene.tank_height
            ));
        }
        warnings
    }

    fn to_bytes(&self) -> Vec<u8> {
        ShallowTank::to_bytes(self)
    }

    fn restore_bytes(&mut self, bytes: &[u8]) -> Result<(), PhysicsError> {
        Ok(ShallowTank::restore_bytes(self, bytes)?)
    }
}
