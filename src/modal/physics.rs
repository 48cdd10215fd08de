//! The linear model behind the FMU's model trait.

use super::{ModalTank, Sample};
use crate::physics::{PhysicsError, Quantity, TankPhysics};
use crate::tank::kinematics::{TankKinematics, TankMotion};
use crate::tank::{CarriedFluid, SceneConfig};

impl TankPhysics for ModalTank {
    fn scene(&self) -> &SceneConfig {
        &self.scene
    }

    /// The whole tank's fill, exactly (the linear model takes no dam break).
    fn carried_fluid(&self) -> CarriedFluid {
        let sc = &self.scene;
        CarriedFluid::block(sc.fill_length(), sc.fluid_depth, sc.fill_mass())
    }

    fn kinematics(&self) -> TankKinematics {
        self.kinematics
    }

    fn set_start_time(&mut self, t0: f64) {
        ModalTank::set_start_time(self, t0);
    }

    fn place_rigidly(&mut self, kin: TankKinematics) -> Result<(), PhysicsError> {
        Ok(ModalTank::place_rigidly(self, kin)?)
    }

    fn advance_to(&mut self, t_end: f64, motion: &dyn TankMotion) -> Result<(), PhysicsError> {
        Ok(ModalTank::advance_to(self, t_end, motion)?)
    }

    fn read(&self, q: Quantity) -> f64 {
        match q {
            Quantity::SensorPressure(k) => self.sensor_pressure_at(k, Sample::End),
            Quantity::SensorMax(k) => self.sensor_max(k),
            Quantity::SensorMean(k) => self.sensor_pressure_at(k, Sample::Mean),
            Quantity::ForceX => self.loads[0],
            Quantity::ForceZ => self.loads[1],
            Quantity::Moment => self.loads[2],
            Quantity::GaugeElevation(k) => self.elevation_with(&self.gauge_shapes[k]),
            Quantity::Steepness => self.steepness,
            Quantity::Substeps => self.substeps as f64,
            Quantity::FirstModeDamping => self.damping[0],
            Quantity::FluidParticles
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
            "t = {:.4} s: linear model, {} sub-steps, run-up steepness {:.3}",
            self.time, self.substeps, self.steepness
        )
    }

    fn to_bytes(&self) -> Vec<u8> {
        ModalTank::to_bytes(self)
    }

    fn restore_bytes(&mut self, bytes: &[u8]) -> Result<(), PhysicsError> {
        Ok(ModalTank::restore_bytes(self, bytes)?)
    }
}
