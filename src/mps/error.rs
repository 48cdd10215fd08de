//! Typed failures of a solver step: what happened, where and when.

use std::fmt;

/// Why an advance failed. The solver state before the failed call is left intact.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError {
    /// A NaN or infinity appeared in a particle quantity.
    NonFinite {
        quantity: &'static str,
        /// The particle's id (its number when the scene was built).
        particle: usize,
        time: f64,
    },
    /// The pressure Poisson equation did not reach its tolerance.
    PressureNotConverged {
        iterations: usize,
        relative_residual: f64,
        time: f64,
    },
    /// A fluid particle left the tank through a wall.
    ParticleEscaped {
        /// The particle's id (its number when the scene was built).
        particle: usize,
        tank_x: f64,
        tank_z: f64,
        time: f64,
    },
    /// Particles moved much further in one sub-step than the Courant limit allows.
    CourantExceeded { courant: f64, limit: f64, time: f64 },
    /// The tank motion gave a non-finite pose, velocity or acceleration.
    InvalidMotion { time: f64 },
    /// The requested end time lies before the current time.
    TimeInPast { now: f64, requested: f64 },
    /// The sub-step fell below `Solver::min_dt` (velocities exploded, or an absurd tank motion).
    TimeStepCollapsed { dt: f64, time: f64 },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::NonFinite {
                quantity,
                particle,
                time,
            } => write!(
                f,
                "non-finite {quantity} at particle {particle}, t = {time:.6} s: the simulation went unstable"
            ),
            SolverError::PressureNotConverged {
                iterations,
                relative_residual,
                time,
            } => write!(
                f,
                "pressure Poisson equation did not converge at t = {time:.6} s: relative residual \
                 {relative_residual:.3e} after {iterations} iterations"
            ),
            SolverError::ParticleEscaped {
                particle,
                tank_x,
                tank_z,
                time,
            } => write!(
                f,
                "fluid particle {particle} left the tank at t = {time:.6} s (tank frame x = {tank_x:.4} m, z = {tank_z:.4} m)"
            ),
            SolverError::CourantExceeded {
                courant,
                limit,
                time,
            } => write!(
                f,
                "Courant number {courant:.2} far above the limit {limit:.2} at t = {time:.6} s: \
                 particles moved too far in one sub-step"
            ),
            SolverError::InvalidMotion { time } => {
                write!(f, "tank motion is not finite at t = {time:.6} s")
            }
            SolverError::TimeInPast { now, requested } => {
                write!(
                    f,
                    "cannot advance from t = {now} s back to t = {requested} s"
                )
            }
            SolverError::TimeStepCollapsed { dt, time } => write!(
                f,
                "time step collapsed to {dt:.3e} s at t = {time:.6} s: the flow or the tank motion \
                 asks for absurd rates (exploding velocities, or a tank motion no sub-step can follow)"
            ),
        }
    }
}

impl std::error::Error for SolverError {}
