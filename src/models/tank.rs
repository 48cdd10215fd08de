//! MpsTank: FMU parameters -> scene, inputs -> tank kinematics, measurements -> outputs.
//!
//! Walls move smoothly within a communication step: the pose follows a cubic Hermite curve from
//! the walls' actual pose and velocity at the step start to a target at the step end. The target
//! comes from the input and its derivatives (fmi2SetRealInputDerivatives, orders 1 and 2) when
//! the master gives them, else from a quadratic extrapolation of the last three input samples.
//! The walls are therefore C1 in time: no jump at a step boundary, so no fake impact pressure.

use crate::fmi2::instance::standard_log_categories;
use crate::fmi2::model::{CoSimModel, LogMessage};
use crate::fmi2::variables::{
    Enumeration, ModelInfo, OspPort, OspPortKind, Unit, VarType, Variable,
};
use crate::modal::{self, ModalSettings, ModalTank};
use crate::mps::kinematics::{HermiteMotion, TankKinematics, TankPose};
use crate::mps::physics::ParticleTank;
use crate::mps::scene::default_probes::{self, GAUGE_X_FRACTION, SENSOR_Z_FRACTION};
use crate::mps::scheme::{IMPACT_KERNEL_RADIUS, SMOOTH_KERNEL_RADIUS, SchemeChoice};
use crate::mps::{PressureScheme, SceneConfig, Solver, SolverSettings, Vec2};
use crate::physics::{Quantity, STEEPNESS_LIMIT, TankPhysics};

pub const GUID: &str = "{6d3c1f0e-5b1a-4c7e-9a52-8f3e2b7d4a10}";
pub const N_SENSORS: usize = default_probes::SENSORS;
pub const N_GAUGES: usize = default_probes::GAUGE_X_FRACTION.len();

// Value references.
const VR_TANK_LENGTH: u32 = 1;
const VR_TANK_HEIGHT: u32 = 2;
const VR_TANK_BREADTH: u32 = 3;
const VR_DEPTH: u32 = 4;
const VR_COLUMN: u32 = 5;
const VR_DENSITY: u32 = 6;
const VR_VISCOSITY: u32 = 7;
const VR_GRAVITY: u32 = 8;
const VR_PIVOT_X: u32 = 9;
const VR_PIVOT_Z: u32 = 10;
const VR_SPACING: u32 = 11;
const VR_COURANT: u32 = 12;
const VR_SCHEME: u32 = 13;
const VR_THREADS: u32 = 14;
const VR_SOUND_SPEED: u32 = 18;
const VR_PAIR_COLLISION: u32 = 19;
const VR_KERNEL_RADIUS: u32 = 20;
const VR_DENSITY_FEEDBACK_TIME: u32 = 21;
/// Most worker threads an instance may ask for.
const MAX_THREADS: i32 = 256;
const VR_SENSOR_POS: u32 = 100; // sensor[k].x = 100 + 2(k-1), .z = 101 + 2(k-1)
const VR_GAUGE_POS: u32 = 120; // gauge[k].x = 120 + k - 1
const VR_SENSOR_SIZE: u32 = 130; // sensor[k].size = 130 + k - 1
const VR_MOTION: u32 = 200; // x, z, theta
const VR_SENSOR_OUT: u32 = 300; // p, p_max, p_mean = 300 + 3(k-1) + {0,1,2}
const VR_FORCE_X: u32 = 330;
const VR_FORCE_Z: u32 = 331;
const VR_MOMENT: u32 = 332;
const VR_GAUGE_OUT: u32 = 340;
const VR_MAX_COURANT: u32 = 350;
const VR_MIN_PAIR: u32 = 351;
const VR_FLUID_PARTICLES: u32 = 400;
const VR_SUBSTEPS: u32 = 401;
const VR_PPE_ITERATIONS: u32 = 402;
const VR_WALL_CONTACTS: u32 = 403;
const VR_HEALTHY: u32 = 410;

const VR_FLUID_MASS: u32 = 360;
const VR_STEEPNESS: u32 = 361;
const VR_MODEL: u32 = 15;
const VR_MODES: u32 = 16;
const VR_DAMPING: u32 = 17;

/// The variable table of MpsTank.
pub fn model_info() -> ModelInfo {
    let d = SceneConfig::default();
    let mut v = vec![
        Variable::real_parameter(
            "tank.length",
            VR_TANK_LENGTH,
            "m",
            d.tank_length,
            "Inner tank length along x",
        ),
        Variable::real_parameter(
            "tank.height",
            VR_TANK_HEIGHT,
            "m",
            d.tank_height,
            "Inner tank height along z (closed roof)",
        ),
        Variable::real_parameter(
            "tank.breadth",
            VR_TANK_BREADTH,
            "m",
            d.tank_breadth,
            "Out-of-plane breadth: forces and moments are for this breadth",
        ),
        Variable::real_parameter("fluid.depth", VR_DEPTH, "m", d.fluid_depth, "Fill depth"),
        Variable::real_parameter(
            "fluid.column_length",
            VR_COLUMN,
            "m",
            0.0,
            "Fluid column length from the left wall (0 = whole tank; otherwise a dam break)",
        ),
        Variable::real_parameter(
            "fluid.density",
            VR_DENSITY,
            "kg/m3",
            d.density,
            "Liquid density",
        ),
        Variable::real_parameter(
            "fluid.viscosity",
            VR_VISCOSITY,
            "m2/s",
            d.viscosity,
            "Kinematic viscosity",
        ),
        Variable::real_parameter(
            "gravity",
            VR_GRAVITY,
            "m/s2",
            d.gravity,
            "Gravitational acceleration, along inertial -z",
        ),
        Variable::real_parameter(
            "pivot.x",
            VR_PIVOT_X,
            "m",
            d.pivot.x,
            "Rotation pivot, tank frame x",
        ),
        Variable::real_parameter(
            "pivot.z",
            VR_PIVOT_Z,
            "m",
            d.pivot.y,
            "Rotation pivot, tank frame z",
        ),
        Variable::real_parameter(
            "particle.spacing",
            VR_SPACING,
            "m",
            d.spacing,
            "Initial particle spacing l0",
        ),
        Variable::integer_parameter(
            "solver.scheme",
            VR_SCHEME,
            PressureScheme::default().index(),
            "Pressure scheme: 0 standard (Koshizuka & Oka), 1 improved (the compact kernel, 1.3-1.4 times faster; the scheme for impact peaks, with solver.kernel_radius 2.4, solver.pair_collision 1 and solver.sound_speed), 2 smooth (improved with kernel radius 2.6, pair collision 1 and density feedback time 0.02 s: pressure noise of smooth sloshing 3.6 % against 15 % at 0.01 m; docs/validation.md#the-smooth-scheme)",
        )
        .with_type("PressureScheme"),
        Variable::real_parameter(
            "solver.courant",
            VR_COURANT,
            "1",
            0.2,
            "Courant number of the sub-step",
        )
        .with_range(0.01, 2.0),
        Variable::real_parameter(
            "solver.sound_speed",
            VR_SOUND_SPEED,
            "m/s",
            0.0,
            "Artificial sound speed of the particle model's liquid (0: water's own compressibility); for impact loads about 8.4 sqrt(g h) for a fill of depth h (8 m/s for 93 mm), the weakly compressible rule, in solver.scheme 1 (improved; in the smooth scheme it logs a warning) with solver.kernel_radius 2.4 and solver.pair_collision 1: SPHERIC 10's four impacts then come out within 0.71 experimental sd of the experiment's mean at depth / 14 and / 20 (16 members each; docs/validation.md#the-impact-setting). The liquid then rings acoustically (pressure noise of smooth sloshing at 0.01 m 9.4 % at 8 m/s, against 3.6 % in the smooth scheme), and a lower value than the rule compresses a deep fill (calm-tank error 4.6 % at 10 m/s in a 0.4 m fill with the compact kernel)",
        ),
        Variable::real_parameter(
            "solver.pair_collision",
            VR_PAIR_COLLISION,
            "1",
            0.0,
            "Dynamic particle collision (Jandaghian et al. 2021): onset distance in spacings below which approaching particle pairs share their approach, 1 as published (0: the scheme's own, 1 in smooth, none in standard and improved; -1: none). Part of the impact setting (see solver.sound_speed); alone it lowers the pressure noise of smooth sloshing from 15 % to 10 % but shortens the first sloshing period by 3.4 % (docs/validation.md#impact-pressures)",
        ),
        Variable::real_parameter(
            "solver.kernel_radius",
            VR_KERNEL_RADIUS,
            "1",
            0.0,
            "Effective radius of the particle interactions in spacings, 2.1 to 3.1 (0: the scheme's own, 2.6 in smooth, 2.1 in standard and improved). With solver.pair_collision 1, 2.6 (20 neighbours instead of 12) lowers the pressure noise of smooth sloshing from 15 % to 3.7 % for about 1.3 times the cost of a sub-step, and 3.1 (28 neighbours) to 3.3 % for 1.7-1.9 times. For impact peaks 2.4 (the same 20 neighbours, the outer ring weighted less; see solver.sound_speed): at 2.6 SPHERIC 10's first impact comes out 1.6-2.1 sd high, at 3.1 its second 2.7 times the experiment's mean at depth / 20 (docs/validation.md#impact-pressures)",
        ),
        Variable::real_parameter(
            "solver.density_feedback_time",
            VR_DENSITY_FEEDBACK_TIME,
            "s",
            0.0,
            "Time over which the density feedback returns the liquid to its rest density (0: the scheme's own, 0.02 s in smooth; in improved and standard a fixed share of the deviation per sub-step, 0.05 and 0.2, so that its time follows the sub-step). With solver.kernel_radius 2.6 and solver.pair_collision 1, 0.02 s makes the 0.1 s mean pressures of 1 ms and 10 ms communication steps agree within 2.8 % of hydrostatic (3.7 % with the fixed share); not for impact peaks (with the impact settings SPHERIC 10's first impact comes out 1.9 sd high at depth / 20, against 0.6 sd with the fixed share; docs/validation.md#a-density-feedback-with-a-fixed-time-constant)",
        ),
        Variable::integer_parameter(
            "solver.threads",
            VR_THREADS,
            0,
            "Worker threads of this instance (0 = one per core); results are bit-identical for a given count",
        ),
        Variable::integer_parameter(
            "solver.model",
            VR_MODEL,
            0,
            "Fidelity: 0 particles (MPS, violent flow), 1 linear (modal potential flow, smooth sloshing, thousands of times faster)",
        )
        .with_type("TankModel"),
        Variable::integer_parameter(
            "linear.modes",
            VR_MODES,
            modal::DEFAULT_MODES as i32,
            "Natural sloshing modes of the linear model",
        ),
        Variable::real_parameter(
            "linear.damping",
            VR_DAMPING,
            "1",
            -1.0,
            "Modal damping ratio of the linear model; negative: the laminar boundary-layer estimate for this tank (Keulegan 1959), walls and bottom",
        ),
    ];
    for k in 0..N_SENSORS {
        let at = default_probes::sensor(k, d.tank_length, d.tank_height);
        let wall = if k < N_SENSORS / 2 { "left" } else { "right" };
        let vr = VR_SENSOR_POS + 2 * k as u32;
        v.push(Variable::real_parameter(
            format!("sensor[{}].x", k + 1),
            vr,
            "m",
            at.x,
            format!(
                "Sensor position on a wall, tank frame x (until set: on the {wall} wall of the tank)"
            ),
        ));
        v.push(Variable::real_parameter(
            format!("sensor[{}].z", k + 1),
            vr + 1,
            "m",
            at.y,
            format!(
                "Sensor position on a wall, tank frame z (until set: {:.4} tank.height)",
                SENSOR_Z_FRACTION[k % 4]
            ),
        ));
    }
    for k in 0..N_SENSORS {
        v.push(Variable::real_parameter(
            format!("sensor[{}].size", k + 1),
            VR_SENSOR_SIZE + k as u32,
            "m",
            0.0,
            "Sensing face along the wall, centred on the point (a transducer's diameter); the wall pressure is averaged over it. 0: one particle spacing",
        ));
    }
    for (k, fraction) in GAUGE_X_FRACTION.iter().enumerate() {
        v.push(Variable::real_parameter(
            format!("gauge[{}].x", k + 1),
            VR_GAUGE_POS + k as u32,
            "m",
            default_probes::gauge(k, d.tank_length),
            format!("Wave gauge position, tank frame x (until set: {fraction:.2} tank.length)"),
        ));
    }
    v.push(Variable::real_input(
        "motion.x",
        VR_MOTION,
        "m",
        "Displacement of the tank origin along inertial x (sway/surge)",
    ));
    v.push(Variable::real_input(
        "motion.z",
        VR_MOTION + 1,
        "m",
        "Displacement of the tank origin along inertial z (heave)",
    ));
    v.push(Variable::real_input(
        "motion.theta",
        VR_MOTION + 2,
        "rad",
        "Rotation about the pivot (roll/pitch), positive turns +x toward +z",
    ));
    for k in 0..N_SENSORS {
        let vr = VR_SENSOR_OUT + 3 * k as u32;
        let n = k + 1;
        v.push(Variable::real_output(
            format!("sensor[{n}].p"),
            vr,
            "Pa",
            "Gauge pressure at the end of the step",
        ));
        v.push(Variable::real_output(
            format!("sensor[{n}].p_max"),
            vr + 1,
            "Pa",
            "Maximum pressure over the last communication step",
        ));
        v.push(Variable::real_output(
            format!("sensor[{n}].p_mean"),
            vr + 2,
            "Pa",
            "Mean pressure over the last communication step",
        ));
    }
    v.push(Variable::real_output(
        "force.x",
        VR_FORCE_X,
        "N",
        "Force of the fluid on the tank, tank frame x (mean over the step)",
    ));
    v.push(Variable::real_output(
        "force.z",
        VR_FORCE_Z,
        "N",
        "Force of the fluid on the tank, tank frame z (mean over the step)",
    ));
    v.push(Variable::real_output(
        "moment.y",
        VR_MOMENT,
        "N.m",
        "Moment of the fluid on the tank about the pivot, positive as theta (mean over the step)",
    ));
    for k in 0..N_GAUGES {
        v.push(Variable::real_output(
            format!("gauge[{}].elevation", k + 1),
            VR_GAUGE_OUT + k as u32,
            "m",
            "Free-surface elevation above the tank bottom",
        ));
    }
    v.push(Variable::real_output(
        "fluid.mass",
        VR_FLUID_MASS,
        "kg",
        "Fluid mass the model carries, for tank.breadth (density x filled area x breadth, the fill as the particles hold it)",
    ));
    v.push(Variable::real_output(
        "wave.steepness",
        VR_STEEPNESS,
        "1",
        format!(
            "Run-up at the end walls times max(pi / tank.length, 1 / fluid.depth), largest over the last step (linear model; end of step for particles): linear theory holds below {STEEPNESS_LIMIT}"
        ),
    ));
    v.push(Variable::output(
        "solver.fluid_particles",
        VR_FLUID_PARTICLES,
        VarType::Integer,
        "Fluid particles inside the tank",
    ));
    v.push(Variable::output(
        "solver.substeps",
        VR_SUBSTEPS,
        VarType::Integer,
        "Sub-steps taken in the last communication step",
    ));
    v.push(Variable::output(
        "solver.ppe_iterations",
        VR_PPE_ITERATIONS,
        VarType::Integer,
        "PCG iterations in the last communication step",
    ));
    v.push(Variable::output(
        "solver.wall_contacts",
        VR_WALL_CONTACTS,
        VarType::Integer,
        "Fluid particles put back inside the tank by the wall guard in the last communication step (0 in calm flow; many: impacts too violent for the sub-step, lower solver.courant)",
    ));
    v.push(Variable::real_output(
        "solver.max_courant",
        VR_MAX_COURANT,
        "1",
        "Largest Courant number in the last communication step",
    ));
    v.push(Variable::real_output(
        "solver.min_pair_distance",
        VR_MIN_PAIR,
        "1",
        "Smallest fluid pair distance over l0 in the last communication step (clustering if far below 1)",
    ));
    v.push(Variable::output(
        "solver.healthy",
        VR_HEALTHY,
        VarType::Boolean,
        "False once a step failed",
    ));
    let unit = |name, kg, m, s, rad| Unit {
        name,
        kg,
        m,
        s,
        rad,
    };
    ModelInfo {
        model_name: "MpsTank",
        model_identifier: "MpsTank",
        guid: GUID,
        description: "2D MPS sloshing tank: tank displacement in, wall pressures, force and moment out",
        version: env!("CARGO_PKG_VERSION"),
        units: vec![
            unit("m", 0, 1, 0, 0),
            unit("rad", 0, 0, 0, 1),
            unit("kg", 1, 0, 0, 0),
            unit("kg/m3", 1, -3, 0, 0),
            unit("m/s", 0, 1, -1, 0),
            unit("s", 0, 0, 1, 0),
            unit("m2/s", 0, 2, -1, 0),
            unit("m/s2", 0, 1, -2, 0),
            unit("Pa", 1, -1, -2, 0),
            unit("N", 1, 1, -2, 0),
            unit("N.m", 1, 2, -2, 0),
            unit("1", 0, 0, 0, 0),
        ],
        enumerations: vec![
            Enumeration {
                name: "PressureScheme",
                items: PressureScheme::ALL
                    .iter()
                    .map(|s| (s.name(), s.index(), s.summary()))
                    .collect(),
            },
            Enumeration {
                name: "TankModel",
                items: vec![
                    ("particles", 0, "MPS particle model"),
                    ("linear", 1, "Linear modal potential-flow model"),
                ],
            },
        ],
        log_categories: standard_log_categories(),
        default_step: 0.01,
        default_stop: 10.0,
        // The ship-motion side of the coupling: displacement in, effort out. The force is in
        // the tank frame (the inertial frame when theta = 0); the moment is frame-independent.
        osp_ports: vec![
            OspPort {
                kind: OspPortKind::AngularMechanicalQuasi,
                name: "tank.roll",
                effort: vec!["moment.y"],
                displacement: vec!["motion.theta"],
            },
            OspPort {
                kind: OspPortKind::LinearMechanicalQuasi,
                name: "tank.translation",
                effort: vec!["force.x", "force.z"],
                displacement: vec!["motion.x", "motion.z"],
            },
        ],
        variables: v,
    }
}

pub fn create() -> Box<dyn CoSimModel> {
    Box::new(MpsTank::new())
}

/// Input samples kept for extrapolation.
const HISTORY: usize = 3;

pub struct MpsTank {
    /// The scene as set; unplaced probes are filled in from the tank's size (`placed_scene`).
    scene: SceneConfig,
    /// Which sensors (x or z) and gauges the master placed.
    sensor_placed: [bool; N_SENSORS],
    gauge_placed: [bool; N_GAUGES],
    scheme: PressureScheme,
    courant: f64,
    /// Artificial sound speed \[m/s\]; 0: none.
    sound_speed: f64,
    /// Onset of the dynamic particle collision in spacings; 0: the scheme's own, -1: none.
    pair_collision: f64,
    kernel_radius: f64,
    /// Time constant of the density feedback \[s\]; 0: the scheme's own.
    density_feedback_time: f64,
    threads: i32,
    input: [f64; 3],
    /// First and second derivatives set for the next step (None = not given).
    derivative: [[Option<f64>; 2]; 3],
    /// (time, input) at past step starts, newest last.
    history: Vec<(f64, [f64; 3])>,
    /// 0 particles, 1 linear.
    model: i32,
    modes: i32,
    damping: f64,
    /// The physics once initialised.
    physics: Option<Box<dyn TankPhysics>>,
    /// Whether the last step's steepness was past the linear limit (warned once per crossing).
    beyond_linear: bool,
    healthy: bool,
}

impl MpsTank {
    fn new() -> Self {
        let d = SceneConfig::default();
        let mut scene = d.clone();
        scene.sensors = default_probes::sensors(d.tank_length, d.tank_height);
        scene.gauges = default_probes::gauges(d.tank_length);
        scene.sensor_sizes = vec![0.0; N_SENSORS];
        Self {
            scene,
            sensor_placed: [false; N_SENSORS],
            gauge_placed: [false; N_GAUGES],
            scheme: PressureScheme::default(),
            courant: 0.2,
            sound_speed: 0.0,
            pair_collision: 0.0,
            kernel_radius: 0.0,
            density_feedback_time: 0.0,
            threads: 0,
            input: [0.0; 3],
            derivative: [[None; 2]; 3],
            history: Vec::new(),
            model: 0,
            modes: modal::DEFAULT_MODES as i32,
            damping: -1.0,
            physics: None,
            beyond_linear: false,
            healthy: true,
        }
    }

    /// Where sensor k is: as placed, or at its default for this tank.
    fn sensor_position(&self, k: usize) -> Vec2 {
        let sc = &self.scene;
        if self.sensor_placed[k] {
            sc.sensors[k]
        } else {
            default_probes::sensor(k, sc.tank_length, sc.tank_height)
        }
    }

    /// Where gauge k is: as placed, or at its default for this tank.
    fn gauge_position(&self, k: usize) -> f64 {
        if self.gauge_placed[k] {
            self.scene.gauges[k]
        } else {
            default_probes::gauge(k, self.scene.tank_length)
        }
    }

    /// The scene with every probe the master did not place put at its default for this tank.
    fn placed_scene(&self) -> SceneConfig {
        SceneConfig {
            sensors: (0..N_SENSORS).map(|k| self.sensor_position(k)).collect(),
            gauges: (0..N_GAUGES).map(|k| self.gauge_position(k)).collect(),
            ..self.scene.clone()
        }
    }

    /// The physics the parameters ask for, at rest at t = 0.
    fn build_physics(&self) -> Result<Box<dyn TankPhysics>, String> {
        let scene = self.placed_scene();
        if self.model == 1 {
            let settings = ModalSettings {
                modes: self.modes.max(0) as usize,
                damping_ratio: (self.damping >= 0.0).then_some(self.damping),
            };
            let tank = ModalTank::new(scene, settings).map_err(|e| e.to_string())?;
            return Ok(Box::new(tank));
        }
        let solver = Solver::new(scene, self.settings()).map_err(|e| e.to_string())?;
        Ok(Box::new(ParticleTank::new(solver)))
    }

    fn settings(&self) -> SolverSettings {
        SolverSettings {
            scheme: SchemeChoice {
                scheme: self.scheme,
                kernel_radius: self.kernel_radius,
                pair_collision: self.pair_collision,
                sound_speed: self.sound_speed,
                density_feedback_time: self.density_feedback_time,
            }
            .options(self.scene.gravity, self.scene.fluid_depth),
            courant: self.courant,
            threads: self.threads.max(0) as usize,
            ..Default::default()
        }
    }

    /// Settings that run but are likely not what was meant: the impact settings belong to the
    /// improved scheme, and the smooth scheme's wider kernel spikes impact peaks.
    fn setup_warnings(&self) -> Vec<LogMessage> {
        let mut warnings = Vec::new();
        let (smooth, improved) = (PressureScheme::Smooth, PressureScheme::Improved);
        if self.model == 0 && self.scheme == smooth && self.sound_speed > 0.0 {
            warnings.push(LogMessage::Warning(format!(
                "solver.sound_speed = {} m/s in solver.scheme {} ({}): this is not the impact \
                 setting (its kernel of {SMOOTH_KERNEL_RADIUS} spacings puts SPHERIC 10's first \
                 impact 1.6-2.1 sd high); for impact peaks set solver.scheme {} ({}) with \
                 solver.kernel_radius {IMPACT_KERNEL_RADIUS} and solver.pair_collision 1",
                self.sound_speed,
                smooth.index(),
                smooth.name(),
                improved.index(),
                improved.name(),
            )));
        }
        warnings
    }

    /// Target pose and velocity at time `t1` from derivatives or the history.
    fn target(&self, t0: f64, t1: f64) -> ([f64; 3], [f64; 3]) {
        let h = t1 - t0;
        // The quadratic (or lower) polynomial through the last samples: the same times for
        // every coordinate, so its weights are computed once.
        let mut times = [t0; HISTORY];
        let mut samples = [self.input; HISTORY];
        let past = self.history.iter().filter(|(t, _)| *t < t0 - 1e-12);
        let available = past.clone().count();
        let kept = available.min(HISTORY - 1);
        for (slot, (t, x)) in past.skip(available - kept).enumerate() {
            (times[slot], samples[slot]) = (*t, *x);
        }
        (times[kept], samples[kept]) = (t0, self.input);
        let weights = lagrange_weights(&times[..=kept], t1);
        let mut pos = [0.0; 3];
        let mut vel = [0.0; 3];
        for d in 0..3 {
            let derivs = self.derivative[d];
            if derivs[0].is_some() || derivs[1].is_some() {
                let (v, a) = (derivs[0].unwrap_or(0.0), derivs[1].unwrap_or(0.0));
                pos[d] = self.input[d] + v * h + 0.5 * a * h * h;
                vel[d] = v + a * h;
                continue;
            }
            for (x, (w, dw)) in samples.iter().zip(&weights[..=kept]) {
                pos[d] += w * x[d];
                vel[d] += dw * x[d];
            }
        }
        (pos, vel)
    }
}

/// Weights of the Lagrange polynomial through samples at `times` (at most HISTORY), for its
/// value and its derivative at `t`.
fn lagrange_weights(times: &[f64], t: f64) -> [(f64, f64); HISTORY] {
    let mut weights = [(0.0, 0.0); HISTORY];
    for (i, &ti) in times.iter().enumerate() {
        // prod_(j != i) (t - t_j) and its derivative by the product rule, over the one
        // denominator prod_(j != i) (t_i - t_j): a division per sample, not per pair.
        let (mut num, mut dnum, mut den) = (1.0, 0.0, 1.0);
        for (j, &tj) in times.iter().enumerate() {
            if j != i {
                dnum = dnum * (t - tj) + num;
                num *= t - tj;
                den *= ti - tj;
            }
        }
        let inv = 1.0 / den;
        weights[i] = (num * inv, dnum * inv);
    }
    weights
}

impl CoSimModel for MpsTank {
    fn get_real(&self, vr: u32) -> f64 {
        // Every value reference from the sensors' outputs on is an output: the reads a master
        // makes every step skip the parameters' comparisons.
        if vr >= VR_SENSOR_OUT {
            return self.output(vr);
        }
        let sc = &self.scene;
        match vr {
            VR_TANK_LENGTH => sc.tank_length,
            VR_TANK_HEIGHT => sc.tank_height,
            VR_TANK_BREADTH => sc.tank_breadth,
            VR_DEPTH => sc.fluid_depth,
            VR_COLUMN => sc.column_length,
            VR_DENSITY => sc.density,
            VR_VISCOSITY => sc.viscosity,
            VR_GRAVITY => sc.gravity,
            VR_PIVOT_X => sc.pivot.x,
            VR_PIVOT_Z => sc.pivot.y,
            VR_SPACING => sc.spacing,
            VR_COURANT => self.courant,
            VR_SOUND_SPEED => self.sound_speed,
            VR_PAIR_COLLISION => self.pair_collision,
            VR_KERNEL_RADIUS => self.kernel_radius,
            VR_DENSITY_FEEDBACK_TIME => self.density_feedback_time,
            VR_DAMPING => self.damping,
            r if (VR_SENSOR_POS..VR_SENSOR_POS + 2 * N_SENSORS as u32).contains(&r) => {
                let at = self.sensor_position(((r - VR_SENSOR_POS) / 2) as usize);
                if (r - VR_SENSOR_POS).is_multiple_of(2) {
                    at.x
                } else {
                    at.y
                }
            }
            r if (VR_GAUGE_POS..VR_GAUGE_POS + N_GAUGES as u32).contains(&r) => {
                self.gauge_position((r - VR_GAUGE_POS) as usize)
            }
            r if (VR_SENSOR_SIZE..VR_SENSOR_SIZE + N_SENSORS as u32).contains(&r) => {
                sc.sensor_sizes[(r - VR_SENSOR_SIZE) as usize]
            }
            r if (VR_MOTION..VR_MOTION + 3).contains(&r) => self.input[(r - VR_MOTION) as usize],
            _ => 0.0,
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        // The inputs first: a master sets them every step.
        if (VR_MOTION..VR_MOTION + 3).contains(&vr) {
            let d = (vr - VR_MOTION) as usize;
            self.input[d] = value;
            // A new value without derivatives in the same instant: extrapolate.
            self.derivative[d] = [None; 2];
            return Ok(());
        }
        let sc = &mut self.scene;
        match vr {
            VR_TANK_LENGTH => sc.tank_length = value,
            VR_TANK_HEIGHT => sc.tank_height = value,
            VR_TANK_BREADTH => sc.tank_breadth = value,
            VR_DEPTH => sc.fluid_depth = value,
            VR_COLUMN => sc.column_length = value,
            VR_DENSITY => sc.density = value,
            VR_VISCOSITY => sc.viscosity = value,
            VR_GRAVITY => sc.gravity = value,
            VR_PIVOT_X => sc.pivot.x = value,
            VR_PIVOT_Z => sc.pivot.y = value,
            VR_SPACING => sc.spacing = value,
            VR_COURANT => self.courant = value,
            VR_SOUND_SPEED => self.sound_speed = value,
            VR_PAIR_COLLISION => self.pair_collision = value,
            VR_KERNEL_RADIUS => self.kernel_radius = value,
            VR_DENSITY_FEEDBACK_TIME => self.density_feedback_time = value,
            VR_DAMPING => self.damping = value,
            r if (VR_SENSOR_POS..VR_SENSOR_POS + 2 * N_SENSORS as u32).contains(&r) => {
                let k = ((r - VR_SENSOR_POS) / 2) as usize;
                // Placing one coordinate places the sensor: the other keeps its current value
                // (its default for this tank until set).
                if !self.sensor_placed[k] {
                    sc.sensors[k] = default_probes::sensor(k, sc.tank_length, sc.tank_height);
                    self.sensor_placed[k] = true;
                }
                if (r - VR_SENSOR_POS).is_multiple_of(2) {
                    sc.sensors[k].x = value
                } else {
                    sc.sensors[k].y = value
                }
            }
            r if (VR_GAUGE_POS..VR_GAUGE_POS + N_GAUGES as u32).contains(&r) => {
                let k = (r - VR_GAUGE_POS) as usize;
                self.gauge_placed[k] = true;
                sc.gauges[k] = value
            }
            r if (VR_SENSOR_SIZE..VR_SENSOR_SIZE + N_SENSORS as u32).contains(&r) => {
                sc.sensor_sizes[(r - VR_SENSOR_SIZE) as usize] = value
            }
            _ => return Err(format!("value reference {vr} cannot be set")),
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> i32 {
        let read = |q| {
            self.physics
                .as_ref()
                .map_or(0, |p| p.read(q).min(i32::MAX as f64) as i32)
        };
        match vr {
            VR_SCHEME => self.scheme.index(),
            VR_THREADS => self.threads,
            VR_MODEL => self.model,
            VR_MODES => self.modes,
            VR_FLUID_PARTICLES => read(Quantity::FluidParticles),
            VR_SUBSTEPS => read(Quantity::Substeps),
            VR_PPE_ITERATIONS => read(Quantity::PpeIterations),
            VR_WALL_CONTACTS => read(Quantity::WallContacts),
            _ => 0,
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        match vr {
            VR_SCHEME => {
                self.scheme = PressureScheme::from_index(value).ok_or_else(|| {
                    format!(
                        "solver.scheme must be {}, got {value}",
                        PressureScheme::index_list()
                    )
                })?;
                Ok(())
            }
            VR_THREADS if (0..=MAX_THREADS).contains(&value) => {
                self.threads = value;
                Ok(())
            }
            VR_THREADS => Err(format!(
                "solver.threads must be 0 (one per core) to {MAX_THREADS}, got {value}"
            )),
            VR_MODEL if value == 0 || value == 1 => {
                self.model = value;
                Ok(())
            }
            VR_MODEL => Err(format!(
                "solver.model must be 0 (particles) or 1 (linear), got {value}"
            )),
            VR_MODES if (1..=modal::MAX_MODES as i32).contains(&value) => {
                self.modes = value;
                Ok(())
            }
            VR_MODES => Err(format!(
                "linear.modes must be 1 to {}, got {value}",
                modal::MAX_MODES
            )),
            _ => Err(format!("value reference {vr} cannot be set")),
        }
    }

    fn get_boolean(&self, vr: u32) -> bool {
        vr == VR_HEALTHY && self.healthy
    }

    fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), String> {
        if !(1..=2).contains(&order) {
            return Err(format!("derivative order {order} not supported (1 or 2)"));
        }
        self.derivative[(vr - VR_MOTION) as usize][(order - 1) as usize] = Some(value);
        Ok(())
    }

    fn initialize(&mut self, start_time: f64) -> Result<Vec<LogMessage>, String> {
        let mut physics = self.build_physics()?;
        physics.set_start_time(start_time);
        let d = |k: usize, o: usize| self.derivative[k][o].unwrap_or(0.0);
        let kin = TankKinematics {
            pose: TankPose::new(self.input[0], self.input[1], self.input[2]),
            velocity: TankPose::new(d(0, 0), d(1, 0), d(2, 0)),
            acceleration: TankPose::new(d(0, 1), d(1, 1), d(2, 1)),
        };
        physics.place_rigidly(kin).map_err(|e| e.to_string())?;
        self.history.clear();
        self.physics = Some(physics);
        self.healthy = true;
        self.beyond_linear = false;
        Ok(self.setup_warnings())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<Vec<LogMessage>, String> {
        let (p1, v1) = self.target(t, t + h);
        let Some(physics) = self.physics.as_mut() else {
            return Err("not initialised".into());
        };
        let k = physics.kinematics();
        let motion = HermiteMotion {
            t0: t,
            h,
            p0: [k.pose.x, k.pose.z, k.pose.theta],
            v0: [k.velocity.x, k.velocity.z, k.velocity.theta],
            p1,
            v1,
        };
        match physics.advance_to(t + h, &motion) {
            Ok(()) => {
                let mut messages = Vec::new();
                // The linear model's steps take nanoseconds: no line unless asked for.
                if self.model == 0 {
                    messages.push(LogMessage::Info(physics.summary()));
                }
                let steepness = physics.read(Quantity::Steepness);
                let beyond = self.model == 1 && steepness > STEEPNESS_LIMIT;
                if beyond && !self.beyond_linear {
                    messages.push(LogMessage::Warning(format!(
                        "t = {:.4} s: wave.steepness {steepness:.3} passed {STEEPNESS_LIMIT}: the flow \
                         is leaving the range of the linear model; solver.model = 0 (particles) \
                         resolves it",
                        t + h
                    )));
                }
                self.beyond_linear = beyond;
                self.history.push((t, self.input));
                if self.history.len() > HISTORY {
                    self.history.remove(0);
                }
                self.derivative = [[None; 2]; 3];
                Ok(messages)
            }
            Err(e) => {
                self.healthy = false;
                Err(e.to_string())
            }
        }
    }

    fn save_state(&self) -> Vec<u8> {
        let mut b = Vec::new();
        let put = |b: &mut Vec<u8>, x: f64| b.extend_from_slice(&x.to_le_bytes());
        b.push(self.healthy as u8);
        for x in self.input {
            put(&mut b, x);
        }
        for d in self.derivative {
            for o in d {
                b.push(o.is_some() as u8);
                put(&mut b, o.unwrap_or(0.0));
            }
        }
        b.push(self.history.len() as u8);
        for (t, x) in &self.history {
            put(&mut b, *t);
            x.iter().for_each(|v| put(&mut b, *v));
        }
        b.push(self.beyond_linear as u8);
        match &self.physics {
            Some(p) => {
                b.push(1);
                b.extend_from_slice(&p.to_bytes());
            }
            None => b.push(0),
        }
        b
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let bad = || "corrupt MpsTank state".to_string();
        let mut at = 0usize;
        let byte = |at: &mut usize| -> Result<u8, String> {
            let v = *bytes.get(*at).ok_or_else(bad)?;
            *at += 1;
            Ok(v)
        };
        let real = |at: &mut usize| -> Result<f64, String> {
            let s = bytes.get(*at..*at + 8).ok_or_else(bad)?;
            *at += 8;
            Ok(f64::from_le_bytes(s.try_into().map_err(|_| bad())?))
        };
        let healthy = byte(&mut at)? != 0;
        let mut input = [0.0; 3];
        for x in &mut input {
            *x = real(&mut at)?;
        }
        let mut derivative = [[None; 2]; 3];
        for d in &mut derivative {
            for o in d.iter_mut() {
                let some = byte(&mut at)? != 0;
                let v = real(&mut at)?;
                *o = some.then_some(v);
            }
        }
        let n = byte(&mut at)? as usize;
        let mut history = Vec::with_capacity(n);
        for _ in 0..n {
            let t = real(&mut at)?;
            history.push((t, [real(&mut at)?, real(&mut at)?, real(&mut at)?]));
        }
        let beyond_linear = byte(&mut at)? != 0;
        let has_physics = byte(&mut at)? != 0;
        if has_physics {
            if self.physics.is_none() {
                self.physics = Some(self.build_physics()?);
            }
            if let Some(p) = self.physics.as_mut() {
                p.restore_bytes(&bytes[at..]).map_err(|e| e.to_string())?;
            }
        } else {
            self.physics = None;
        }
        self.beyond_linear = beyond_linear;
        self.healthy = healthy;
        self.input = input;
        self.derivative = derivative;
        self.history = history;
        Ok(())
    }
}

impl MpsTank {
    fn output(&self, vr: u32) -> f64 {
        let Some(p) = &self.physics else {
            return 0.0;
        };
        let q = match vr {
            r if (VR_SENSOR_OUT..VR_SENSOR_OUT + 3 * N_SENSORS as u32).contains(&r) => {
                let k = ((r - VR_SENSOR_OUT) / 3) as usize;
                match (r - VR_SENSOR_OUT) % 3 {
                    0 => Quantity::SensorPressure(k),
                    1 => Quantity::SensorMax(k),
                    _ => Quantity::SensorMean(k),
                }
            }
            VR_FORCE_X => Quantity::ForceX,
            VR_FORCE_Z => Quantity::ForceZ,
            VR_MOMENT => Quantity::Moment,
            g if (VR_GAUGE_OUT..VR_GAUGE_OUT + N_GAUGES as u32).contains(&g) => {
                Quantity::GaugeElevation((g - VR_GAUGE_OUT) as usize)
            }
            VR_MAX_COURANT => Quantity::MaxCourant,
            VR_MIN_PAIR => Quantity::MinPairDistance,
            VR_STEEPNESS => Quantity::Steepness,
            VR_FLUID_MASS => return p.scene().fluid_mass(),
            _ => return 0.0,
        };
        p.read(q)
    }
}
