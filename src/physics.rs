//! What the FMU asks of a tank model, whichever fidelity it is: advance under the tank's
//! kinematics, then read sensors, force, moment, gauges and diagnostics; save and restore the
//! complete state. The particle model ([`crate::mps`]) and the linear modal model
//! ([`crate::modal`]) both take the same scene and kinematics, so a master switches fidelity by
//! one parameter and everything above this trait is shared.

use crate::tank::kinematics::{TankKinematics, TankMotion};
use crate::tank::{CarriedFluid, SceneConfig, Vec2};
use std::error::Error;

/// A failure of a model, with the model's own diagnosis as its text.
pub type PhysicsError = Box<dyn Error + Send + Sync>;

/// A number a model gives after an advance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Sensor k's pressure at the end of the advance \[Pa\].
    SensorPressure(usize),
    /// Its largest value over the advance \[Pa\].
    SensorMax(usize),
    /// Its mean over the advance \[Pa\].
    SensorMean(usize),
    /// Force of the fluid on the tank, tank frame, mean over the advance \[N\].
    ForceX,
    ForceZ,
    /// Its moment about the pivot, positive as theta, mean over the advance [N m].
    Moment,
    /// The fluid's load on internal k (0-based), mean over the advance: component 0 and 1
    /// the force along x and z in the tank frame \[N\], 2 its moment about the pivot [N m] (0
    /// for a model without internals).
    InternalLoad(usize, usize),
    /// Free-surface elevation above the bottom at gauge k \[m\].
    GaugeElevation(usize),
    /// Run-up steepness at the end walls: how far the flow is outside linear theory.
    Steepness,
    /// Sub-steps of the advance.
    Substeps,
    /// The damping ratio of the first sloshing mode the model takes (0 for a model that damps
    /// by its own dynamics, as the particles do).
    FirstModeDamping,
    /// Particle-model diagnostics (0 for a model without particles).
    FluidParticles,
    PpeIterations,
    WallContacts,
    MaxCourant,
    MinPairDistance,
    /// The particle model's energy budget (0 for the other models).
    Energy(EnergyTerm),
}

/// The fluid's mechanical energy (inertial frame, for the tank's breadth) and what each
/// ingredient of the particle model did to it over the advance \[J\].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnergyTerm {
    /// Kinetic energy at the end of the advance.
    Kinetic,
    /// Potential energy above the inertial z = 0 at the end of the advance.
    Potential,
    /// What ingredient k did to it over the advance, in the particle model's order (viscosity,
    /// pressure, collision guard, shifting, pair collision, wall guard).
    Work(usize),
}

/// A tank model behind the FMU.
pub trait TankPhysics: Send {
    fn scene(&self) -> &SceneConfig;
    /// The fluid the model carries: its fill's length and its mass.
    fn carried_fluid(&self) -> CarriedFluid;
    fn kinematics(&self) -> TankKinematics;
    /// Resets the clock (before the first advance).
    fn set_start_time(&mut self, t0: f64);
    /// Starts from the given kinematics with the fluid at rest relative to the tank.
    fn place_rigidly(&mut self, kin: TankKinematics) -> Result<(), PhysicsError>;
    /// Advances to exactly `t_end`; on error the state is as before.
    fn advance_to(&mut self, t_end: f64, motion: &dyn TankMotion) -> Result<(), PhysicsError>;
    fn read(&self, q: Quantity) -> f64;
    /// One line on the last advance, for the log.
    fn summary(&self) -> String;
    /// What the last advances did that the master should be warned of (each once).
    fn take_warnings(&mut self) -> Vec<String> {
        Vec::new()
    }
    fn to_bytes(&self) -> Vec<u8>;
    fn restore_bytes(&mut self, bytes: &[u8]) -> Result<(), PhysicsError>;
}

/// The run-up steepness of a surface that stands `left` and `right` above the still level at
/// the end walls of a tank of `length` filled to `depth`: the larger run-up times the larger of
/// the first mode's wave number pi / L and 1 / depth (k1 a in deep fills, a / h in shallow
/// ones). Linear theory is trusted below [`STEEPNESS_LIMIT`].
pub fn run_up_steepness(left: f64, right: f64, length: f64, depth: f64) -> f64 {
    left.abs().max(right.abs()) * (std::f64::consts::PI / length).max(1.0 / depth)
}

/// The run-up steepness up to which linear theory is trusted (see docs/fidelity.md).
pub const STEEPNESS_LIMIT: f64 = 0.1;

/// Force of the liquid on the tank (tank frame) and its moment about the pivot (positive as
/// theta) if the `fluid` were frozen in the tank as it was filled, a rigid body moving with the
/// tank at `kin`: -m (a_G - g) and -(m r_G x (a_G - g) + I_G alpha), with G the fill's centroid,
/// r_G its arm from the pivot and I_G its moment of inertia, all for the tank's breadth. What a
/// ship model that carries the liquid as a rigid mass already counts: the rest of the totals
/// is the sloshing's.
pub fn frozen_liquid_loads(
    scene: &SceneConfig,
    fluid: CarriedFluid,
    kin: &TankKinematics,
) -> (Vec2, f64) {
    let (centroid, inertia, mass) = (fluid.centroid, fluid.inertia, fluid.mass);
    let arm = kin.rotate_to_inertial(centroid - scene.pivot);
    let accelerated = kin.acceleration_of(centroid, scene.pivot) + Vec2::new(0.0, scene.gravity);
    let force = -accelerated * mass;
    let moment = arm.x * force.y - arm.y * force.x - inertia * kin.acceleration.theta;
    (kin.rotate_to_tank(force), moment)
}

/// [`frozen_liquid_loads`] averaged over `[t0, t1]` under `motion` (composite Simpson over four
/// intervals), as the models' force and moment are; at `t0` alone for an empty interval.
pub fn frozen_liquid_mean(
    scene: &SceneConfig,
    fluid: CarriedFluid,
    motion: &dyn TankMotion,
    t0: f64,
    t1: f64,
) -> (Vec2, f64) {
    if t1 <= t0 {
        return frozen_liquid_loads(scene, fluid, &motion.kinematics(t0));
    }
    let weights = [1.0, 4.0, 2.0, 4.0, 1.0];
    let (mut force, mut moment) = (Vec2::zeros(), 0.0);
    for (i, w) in weights.iter().enumerate() {
        let t = t0 + (t1 - t0) * i as f64 / 4.0;
        let (f, m) = frozen_liquid_loads(scene, fluid, &motion.kinematics(t));
        force += f * *w;
        moment += m * w;
    }
    (force / 12.0, moment / 12.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tank::kinematics::TankPose;

    #[test]
    fn a_frozen_fill_tilted_and_held_weighs_on_its_pivot_by_its_centroids_arm() {
        // 1 m x 0.6 m, 0.3 m fill, pivot at the bottom centre, tilted 5 degrees and held.
        let scene = SceneConfig {
            pivot: Vec2::new(0.5, 0.0),
            ..Default::default()
        };
        let theta = 5f64.to_radians();
        let held = TankKinematics {
            pose: TankPose::new(0.0, 0.0, theta),
            ..Default::default()
        };
        let fluid = CarriedFluid::block(1.0, scene.fluid_depth, 1000.0 * 0.3 * 0.1);
        let weight = fluid.mass * scene.gravity;
        let (f, m) = frozen_liquid_loads(&scene, fluid, &held);
        // The centroid 0.15 m above the pivot swings to x = -0.15 sin(theta): the weight there
        // turns the tank the way theta does.
        assert!((m - weight * 0.15 * theta.sin()).abs() < 1e-9 * weight);
        // In the tank frame the weight leans toward the left wall, which is now the lower.
        let leaning = Vec2::new(-weight * theta.sin(), -weight * theta.cos());
        assert!((f - leaning).norm() < 1e-9 * weight);
        // Accelerated along x at 0.1 g, untilted: -m a along x.
        let pushed = TankKinematics {
            acceleration: TankPose::new(0.981, 0.0, 0.0),
            ..Default::default()
        };
        let (f, m) = frozen_liquid_loads(&scene, fluid, &pushed);
        assert!((f.x + 0.1 * weight).abs() < 1e-9 * weight && (f.y + weight).abs() < 1e-9 * weight);
        assert!((m - 0.1 * weight * 0.15).abs() < 1e-9 * weight, "{m}");
        // Spun up about the centroid's own height: the inertia resists.
        let centred = SceneConfig {
            pivot: Vec2::new(0.5, 0.15),
            ..scene.clone()
        };
        let spun = TankKinematics {
            acceleration: TankPose::new(0.0, 0.0, 2.0),
            ..Default::default()
        };
        let (_, m) = frozen_liquid_loads(&centred, fluid, &spun);
        let inertia = fluid.mass * (1.0 + 0.09) / 12.0;
        assert!((m + 2.0 * inertia).abs() < 1e-9 * inertia);
    }

    #[test]
    fn the_step_mean_of_a_held_pose_is_its_value() {
        let scene = SceneConfig::default();
        let fluid = CarriedFluid::block(1.0, scene.fluid_depth, 30.0);
        let tilt = |_t: f64| TankKinematics {
            pose: TankPose::new(0.0, 0.0, 0.1),
            ..Default::default()
        };
        let held = frozen_liquid_loads(&scene, fluid, &tilt(0.0));
        let mean = frozen_liquid_mean(&scene, fluid, &tilt, 0.0, 0.05);
        assert!((mean.0 - held.0).norm() < 1e-12 && (mean.1 - held.1).abs() < 1e-12);
    }
}
