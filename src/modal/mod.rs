//! The linear modal tank: the same 2D rectangular tank, fill, sensors and gauges as the particle
//! model, under the same tank kinematics, in linear potential-flow sloshing (the multimodal
//! method of Faltinsen & Timokha, Sloshing, 2009, ch. 5, with modal damping). It knows nothing
//! of particles: a state of a few numbers per mode, for scenes where the free surface moves
//! smoothly, thousands of times faster than real time.
//!
//! The tank moves with sway and heave of its pivot and roll theta about it. In the tank frame
//! the liquid feels the effective gravity g_eff = R(theta)^T (g - a_pivot); the free surface is
//! eta = sum_n beta_n cos(k_n x), and each mode obeys
//!   beta_n'' + 2 zeta_n sigma_n beta_n' + sigma_n^2 beta_n
//!     = -kappa_n (X_n (-g_eff,x) + Omega_n theta''),
//! X_n and Omega_n the free-surface projections of the tilt (x - xp) and of the Stokes-Joukowski
//! potential (`potential`). Heave enters the pressure only (parametric sloshing is second order).
//! The pressure is
//!   p / rho = -g_eff,z (h - z) + g_eff,x (x - L/2) - theta'' (Omega - mean Omega) - sum R_n' phi_n,
//! with R_n' = beta_n'' / kappa_n; force and moment are its integral over the wetted walls and
//! bottom, for the breadth. Outputs are computed when read, from a handful of coefficients the
//! step leaves behind.

mod kernels;
mod physics;
pub mod potential;
mod state;
pub mod transfer;

#[cfg(doc)]
use crate::physics::STEEPNESS_LIMIT;
use crate::physics::run_up_steepness;
use crate::tank::kinematics::{TankKinematics, TankMotion};
use crate::tank::{SceneConfig, SceneError, Vec2};
use kernels::{Rotation, StepMap, dot, dot3, step_modes, sum_lanes};
use potential::{Basin, Load, Mode};
use std::fmt;

/// Settings of the modal model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModalSettings {
    /// Natural modes kept.
    pub modes: usize,
    /// Damping ratio of every mode; `None`: the laminar boundary-layer estimate per mode
    /// ([`potential::boundary_layer_damping`]).
    pub damping_ratio: Option<f64>,
}

impl Default for ModalSettings {
    fn default() -> Self {
        Self {
            modes: DEFAULT_MODES,
            damping_ratio: None,
        }
    }
}

/// Modes kept by default: the first sixteen put the sensor pressures of a forced roll within a
/// fraction of a per cent of forty modes' below the free surface.
pub const DEFAULT_MODES: usize = 16;
/// Most modes a model may keep.
pub const MAX_MODES: usize = 200;

/// A step the modal model cannot take.
#[derive(Clone, Debug, PartialEq)]
pub enum ModalError {
    TimeInPast { now: f64, requested: f64 },
    InvalidMotion { time: f64 },
}

impl fmt::Display for ModalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModalError::TimeInPast { now, requested } => {
                write!(f, "time {requested} s is before the model time {now} s")
            }
            ModalError::InvalidMotion { time } => {
                write!(f, "the tank motion is not finite at t = {time} s")
            }
        }
    }
}

impl std::error::Error for ModalError {}

/// Longest sub-step over the first natural period: the forcing is sampled at the ends and the
/// middle of each sub-step (exact for forcing quadratic in time), so this resolves the motion.
const SUBSTEPS_PER_PERIOD: f64 = 40.0;

/// The pressure fields the model combines: the hydrostatic head (h - z), the tilt (x - L/2),
/// the rotation -(Omega - mean Omega), and minus each mode's potential. Their coefficients
/// (per unit density) are [-g_eff,z, g_eff,x, theta'', R_1', ..., R_N']: the first three, the
/// drivers, from the motion; the rest from the modes.
const FIXED_FIELDS: usize = 3;

/// Which value of the last advance an output is: its end, or its mean over the advance.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Sample {
    End,
    Mean,
}

/// The modal tank.
#[derive(Clone, Debug)]
pub struct ModalTank {
    scene: SceneConfig,
    settings: ModalSettings,
    basin: Basin,
    modes: Vec<Mode>,
    damping: Vec<f64>,
    /// Per field: force and moment per unit breadth and density.
    field_loads: FieldLoads,
    /// Per sensor: the value of each field at its point; and whether it lies above the mean
    /// free surface (read from the local surface, see `sensor_pressure`).
    sensor_fields: Vec<Vec<f64>>,
    /// cos(k_n x) of each gauge, and of each sensor above the mean surface (read from the
    /// local surface height), so a read needs no cosine.
    gauge_shapes: Vec<Vec<f64>>,
    sensor_surface_shapes: Vec<Option<Vec<f64>>>,
    // State.
    time: f64,
    kinematics: TankKinematics,
    beta: Vec<f64>,
    beta_rate: Vec<f64>,
    /// The drivers at the end of the last advance and their means over it, the modal rates at
    /// its start and its length (0 when it was empty: the means are then the end's). Sensor
    /// and gauge outputs are formed from these when read, so a step pays only for those the
    /// master reads.
    end_drivers: [f64; FIXED_FIELDS],
    mean_drivers: [f64; FIXED_FIELDS],
    rate_start: Vec<f64>,
    span: f64,
    /// Derived from the above by `refresh_means`: the modes' pressure coefficients averaged
    /// over the last advance, and its force and moment [fx, fz, moment], which a master reads
    /// every step.
    mean_coefficients: Vec<f64>,
    loads: [f64; 3],
    /// Largest sensor pressures at the sub-step ends before the last (f64::MIN when the
    /// advance was one sub-step): with the end's, the maximum over the advance.
    sensor_max: Vec<f64>,
    /// Per mode, the constants of its update.
    table: ModeTable,
    /// Derived from the scene: the longest sub-step (see `SUBSTEPS_PER_PERIOD`) and the run-up
    /// steepness per metre of run-up ([`run_up_steepness`]).
    longest_substep: f64,
    steepness_scale: f64,
    substeps: usize,
    steepness: f64,
    /// The sub-step update, cached for the last sub-step length (its length is state: see
    /// `ensure_step_map`).
    step_map: Option<StepMap>,
    /// Not state: the motion's samples of the advance in progress, kept for their capacity.
    samples: Vec<(f64, TankKinematics)>,
}

/// Force and moment of each pressure field per unit breadth and density, one array per
/// component.
#[derive(Clone, Debug, Default)]
struct FieldLoads {
    fx: Vec<f64>,
    fz: Vec<f64>,
    moment: Vec<f64>,
}

impl FieldLoads {
    fn push(&mut self, load: Load) {
        self.fx.push(load.fx);
        self.fz.push(load.fz);
        self.moment.push(load.moment);
    }
}

/// Per mode, one array per constant (so that the loops over the modes vectorise): its
/// forcing per unit tilt and per unit angular acceleration (-kappa X_n, -kappa Omega_n),
/// 2 zeta sigma, sigma^2 and 1 / kappa.
#[derive(Clone, Debug, Default)]
struct ModeTable {
    by_tilt: Vec<f64>,
    by_rotation: Vec<f64>,
    zs: Vec<f64>,
    sigma2: Vec<f64>,
    inv_kappa: Vec<f64>,
}

impl ModalTank {
    /// Builds the model at rest with the fill flat.
    pub fn new(scene: SceneConfig, settings: ModalSettings) -> Result<Self, SceneError> {
        validate(&scene, &settings)?;
        let basin = Basin::of(&scene);
        let modes = basin.modes(settings.modes, scene.gravity);
        let damping = modes
            .iter()
            .map(|m| {
                settings.damping_ratio.unwrap_or_else(|| {
                    potential::boundary_layer_damping(
                        m,
                        &basin,
                        scene.tank_breadth,
                        scene.viscosity,
                    )
                })
            })
            .collect();
        let (l, h) = (basin.length, basin.depth);
        let omega_mean = basin.stokes_joukowski_surface_mean();
        let mode_shape = |m: &Mode, x: f64, z: f64| {
            (m.k * x).cos() * ((m.k * (z - h)).exp() + (-m.k * (z + h)).exp())
                / (1.0 + (-2.0 * m.k * h).exp())
        };
        let mut field_loads = FieldLoads::default();
        field_loads.push(basin.wall_load(|_, z| h - z));
        field_loads.push(basin.wall_load(|x, _| x - 0.5 * l));
        field_loads.push(basin.wall_load(|x, z| -(basin.stokes_joukowski(x, z) - omega_mean)));
        for m in &modes {
            field_loads.push(basin.wall_load(|x, z| -mode_shape(m, x, z)));
        }
        let sensor_fields = scene
            .sensors
            .iter()
            .map(|s| {
                let (x, z) = (s.x, s.y.min(h));
                let mut f = vec![
                    h - z,
                    x - 0.5 * l,
                    -(basin.stokes_joukowski(x, z) - omega_mean),
                ];
                f.extend(modes.iter().map(|m| -mode_shape(m, x, z)));
                f
            })
            .collect();
        let shape = |x: f64| modes.iter().map(|m| (m.k * x).cos()).collect::<Vec<f64>>();
        let gauge_shapes = scene.gauges.iter().map(|&x| shape(x)).collect();
        let sensor_surface_shapes = scene
            .sensors
            .iter()
            .map(|s| (s.y > h).then(|| shape(s.x)))
            .collect();
        let table = ModeTable {
            by_tilt: modes.iter().map(|m| -m.kappa * m.x_projection).collect(),
            by_rotation: modes
                .iter()
                .map(|m| -m.kappa * m.omega_projection)
                .collect(),
            zs: modes
                .iter()
                .zip(&damping)
                .map(|(m, zeta)| 2.0 * zeta * m.sigma)
                .collect(),
            sigma2: modes.iter().map(|m| m.sigma * m.sigma).collect(),
            inv_kappa: modes.iter().map(|m| 1.0 / m.kappa).collect(),
        };
        let n = modes.len();
        let longest_substep = 2.0 * std::f64::consts::PI / (modes[0].sigma * SUBSTEPS_PER_PERIOD);
        let mut tank = Self {
            gauge_shapes,
            sensor_surface_shapes,
            basin,
            damping,
            field_loads,
            sensor_fields,
            time: 0.0,
            kinematics: TankKinematics::AT_REST,
            beta: vec![0.0; n],
            beta_rate: vec![0.0; n],
            end_drivers: [0.0; FIXED_FIELDS],
            mean_drivers: [0.0; FIXED_FIELDS],
            rate_start: vec![0.0; n],
            span: 0.0,
            mean_coefficients: vec![0.0; n],
            loads: [0.0; 3],
            sensor_max: vec![f64::MIN; scene.sensors.len()],
            table,
            longest_substep,
            steepness_scale: run_up_steepness(1.0, 0.0, basin.length, basin.depth),
            substeps: 0,
            steepness: 0.0,
            step_map: None,
            samples: Vec::new(),
            modes,
            scene,
            settings,
        };
        tank.hold(&TankKinematics::AT_REST);
        Ok(tank)
    }

    pub fn scene(&self) -> &SceneConfig {
        &self.scene
    }

    pub fn settings(&self) -> &ModalSettings {
        &self.settings
    }

    pub fn modes(&self) -> &[Mode] {
        &self.modes
    }

    /// Damping ratio of each mode.
    pub fn damping(&self) -> &[f64] {
        &self.damping
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn kinematics(&self) -> &TankKinematics {
        &self.kinematics
    }

    /// Resets the clock (before the first advance) to `t0`.
    pub fn set_start_time(&mut self, t0: f64) {
        self.time = t0;
    }

    /// Starts from the given kinematics with the free surface in its quasi-static position
    /// (level in the effective gravity), the linear analogue of the particle model's rigid start.
    pub fn place_rigidly(&mut self, kin: TankKinematics) -> Result<(), ModalError> {
        if !kin.is_finite() {
            return Err(ModalError::InvalidMotion { time: self.time });
        }
        let u = self.tilt_forcing(&kin);
        for (n, m) in self.modes.iter().enumerate() {
            self.beta[n] = -m.kappa * (m.x_projection * u) / (m.sigma * m.sigma);
            self.beta_rate[n] = 0.0;
        }
        self.kinematics = kin;
        self.hold(&kin);
        Ok(())
    }

    /// Outputs of an empty advance at kinematics `kin`: the means are the end's.
    fn hold(&mut self, kin: &TankKinematics) {
        self.end_drivers = self.drivers(kin);
        self.stand_still();
    }

    /// Makes the last advance an empty one at the present state: the means are the end's.
    fn stand_still(&mut self) {
        self.mean_drivers = self.end_drivers;
        self.rate_start.copy_from_slice(&self.beta_rate);
        self.span = 0.0;
        self.refresh_means();
    }

    /// -g_eff,x: what drives the modes through the tilt, ~ a_x + g theta.
    fn tilt_forcing(&self, kin: &TankKinematics) -> f64 {
        -self.drivers(kin)[1]
    }

    /// The fixed fields' coefficients under `kin`: [-g_eff,z, g_eff,x, theta''], g_eff the
    /// gravity less the pivot's acceleration in the tank frame.
    fn drivers(&self, kin: &TankKinematics) -> [f64; FIXED_FIELDS] {
        let rot = Rotation::of(kin.pose.theta);
        let (ax, az) = (
            -kin.acceleration.x,
            -self.scene.gravity - kin.acceleration.z,
        );
        let g = Vec2::new(rot.cos * ax + rot.sin * az, -rot.sin * ax + rot.cos * az);
        [-g.y, g.x, kin.acceleration.theta]
    }

    /// Advances to exactly `t_end` under `motion`.
    pub fn advance_to(&mut self, t_end: f64, motion: &dyn TankMotion) -> Result<(), ModalError> {
        if !t_end.is_finite() || t_end < self.time - 1e-12 * self.time.abs().max(1.0) {
            return Err(ModalError::TimeInPast {
                now: self.time,
                requested: t_end,
            });
        }
        let span = t_end - self.time;
        if span <= 1e-12 * t_end.abs().max(1.0) {
            self.sensor_max.iter_mut().for_each(|m| *m = f64::MIN);
            self.substeps = 0;
            self.steepness = self.run_up_of(&self.beta) * self.steepness_scale;
            self.stand_still();
            return Ok(());
        }
        let pieces = if span <= self.longest_substep {
            1
        } else {
            (span / self.longest_substep).ceil() as usize
        };
        let dt = if pieces == 1 {
            span
        } else {
            span / pieces as f64
        };
        // Every sample of the motion first (start, then middle and end of each sub-step): a
        // motion that is not finite anywhere in the step leaves the state as it was.
        let mut samples = std::mem::take(&mut self.samples);
        samples.clear();
        let mut t = self.time;
        for piece in 0..pieces {
            let t1 = if piece + 1 == pieces { t_end } else { t + dt };
            let [k0, km, k1] = motion.start_middle_end(t, t1);
            if piece == 0 {
                samples.push((t, k0));
            }
            samples.push((0.5 * (t + t1), km));
            samples.push((t1, k1));
            t = t1;
        }
        if let Some((time, _)) = samples.iter().find(|(_, k)| !k.is_finite()) {
            let time = *time;
            self.samples = samples;
            return Err(ModalError::InvalidMotion { time });
        }
        // The mean of R_n' = beta_n'' / kappa_n over the advance is its rate's change over the
        // span.
        self.rate_start.copy_from_slice(&self.beta_rate);
        let mut sum = [0.0; FIXED_FIELDS];
        self.sensor_max.iter_mut().for_each(|m| *m = f64::MIN);
        let mut run_up = 0.0f64;
        let mut d0 = self.drivers(&samples[0].1);
        for piece in 0..pieces {
            let kin_m = samples[2 * piece + 1].1;
            let (t1, kin1) = samples[2 * piece + 2];
            let h = t1 - samples[2 * piece].0;
            let dm = self.drivers(&kin_m);
            let d1 = self.drivers(&kin1);
            // The modes are driven by the tilt (-g_eff,x) and the angular acceleration, each
            // fitted by a quadratic in s = time since the sub-step's start.
            let inv_h = 1.0 / h;
            let quad = |f0: f64, fm: f64, f1: f64| {
                let c1 = (4.0 * fm - 3.0 * f0 - f1) * inv_h;
                let c2 = 2.0 * (f0 + f1 - 2.0 * fm) * (inv_h * inv_h);
                (f0, c1, c2)
            };
            let (u0, u1, u2) = quad(-d0[1], -dm[1], -d1[1]);
            let (a0, a1, a2) = quad(d0[2], dm[2], d1[2]);
            self.ensure_step_map(h, t1);
            let map = self.step_map.as_ref().expect("step map for h");
            step_modes(
                map,
                [u0, u1, u2, a0, a1, a2],
                &mut self.beta,
                &mut self.beta_rate,
            );
            // Time integrals of the fixed fields' coefficients (Simpson: exact for the cubic
            // Hermite motion's angular acceleration and very nearly so for the rest).
            for j in 0..FIXED_FIELDS {
                sum[j] += h * (1.0 / 6.0) * (d0[j] + 4.0 * dm[j] + d1[j]);
            }
            d0 = d1;
            run_up = run_up.max(self.run_up_of(&self.beta));
            if piece + 1 < pieces {
                for k in 0..self.sensor_max.len() {
                    let p = self
                        .pressure_from(k, &d1, || self.weighted_at(&d1, &self.sensor_fields[k]));
                    self.sensor_max[k] = self.sensor_max[k].max(p);
                }
            }
        }
        self.end_drivers = d0;
        let inv_span = 1.0 / span;
        self.mean_drivers = sum.map(|s| s * inv_span);
        self.span = span;
        self.time = t_end;
        self.kinematics = samples[2 * pieces].1;
        self.samples = samples;
        self.substeps = pieces;
        self.steepness = run_up * self.steepness_scale;
        self.refresh_means();
        Ok(())
    }

    /// Builds the sub-step map for sub-steps of length `h` unless the cached one is for a
    /// length within a relative 1e-9 of it or within the rounding of the times it is the
    /// difference of (a few ulps of `t`): a master's steps t_(k+1) - t_k differ in their last
    /// bits, by more than 1e-9 h after an hour of 1 ms steps, and one build per step size
    /// instead of per step is most of the model's speed. The cached length is part of the
    /// state, so a restored run continues bit for bit.
    fn ensure_step_map(&mut self, h: f64, t: f64) {
        let tolerance = (1e-9 * h).max(8.0 * f64::EPSILON * t.abs());
        if matches!(&self.step_map, Some(map) if (map.h - h).abs() <= tolerance) {
            return;
        }
        self.build_step_map(h);
    }

    fn build_step_map(&mut self, h: f64) {
        self.step_map = Some(StepMap::build(h, &self.modes, &self.damping, &self.table));
    }

    /// The drivers of `sample` (after an empty advance the means are the end's).
    fn drivers_of(&self, sample: Sample) -> &[f64; FIXED_FIELDS] {
        match sample {
            Sample::End => &self.end_drivers,
            Sample::Mean => &self.mean_drivers,
        }
    }

    /// sum_j w_j c_j over the pressure coefficients c of `sample` (see `FIXED_FIELDS`): every
    /// output is one such sum.
    fn weighted(&self, sample: Sample, w: &[f64]) -> f64 {
        match sample {
            Sample::End => self.weighted_at(&self.end_drivers, w),
            Sample::Mean => {
                let (fixed, modal) = w.split_at(FIXED_FIELDS);
                dot3(fixed, &self.mean_drivers) + dot(modal, &self.mean_coefficients)
            }
        }
    }

    /// Sets what the outputs of the last advance are read from: the modes' mean pressure
    /// coefficients (the mean of R_n' = beta_n'' / kappa_n over the advance is its rate's
    /// change over the span; after an empty advance, the end's) and the force and moment,
    /// which a master reads every step.
    fn refresh_means(&mut self) {
        let t = &self.table;
        let modes = self
            .beta_rate
            .iter()
            .zip(&self.rate_start)
            .zip(&t.inv_kappa);
        if self.span > 0.0 {
            let inv_span = 1.0 / self.span;
            for (c, ((r, s), k)) in self.mean_coefficients.iter_mut().zip(modes) {
                *c = (r - s) * k * inv_span;
            }
        } else {
            for (n, c) in self.mean_coefficients.iter_mut().enumerate() {
                *c = t.modal_coefficient(n, &self.end_drivers, self.beta[n], self.beta_rate[n]);
            }
        }
        let scale = self.scene.density * self.scene.tank_breadth;
        let l = &self.field_loads;
        self.loads = [&l.fx, &l.fz, &l.moment].map(|of| self.weighted(Sample::Mean, of) * scale);
    }

    /// As `weighted`, for the present modal state under `drivers`.
    fn weighted_at(&self, drivers: &[f64; FIXED_FIELDS], w: &[f64]) -> f64 {
        let (fixed, modal) = w.split_at(FIXED_FIELDS);
        let t = &self.table;
        let acc = sum_lanes(self.beta.len(), |i| {
            modal[i] * t.modal_coefficient(i, drivers, self.beta[i], self.beta_rate[i])
        });
        dot3(fixed, drivers) + acc
    }

    /// Sensor k's pressure of `sample` \[Pa\].
    fn sensor_pressure_at(&self, k: usize, sample: Sample) -> f64 {
        self.pressure_from(k, self.drivers_of(sample), || {
            self.weighted(sample, &self.sensor_fields[k])
        })
    }

    /// Sensor k's pressure \[Pa\]: below the mean surface the linear field, `field`; above it
    /// (near the waterline, on the roof) the head of the local surface in the effective gravity
    /// -`drivers[0]`. Never below zero (no tension).
    fn pressure_from(
        &self,
        k: usize,
        drivers: &[f64; FIXED_FIELDS],
        field: impl FnOnce() -> f64,
    ) -> f64 {
        let rho = self.scene.density;
        let p = match &self.sensor_surface_shapes[k] {
            Some(shape) => drivers[0] * (self.elevation_with(shape) - self.scene.sensors[k].y),
            None => field(),
        };
        (rho * p).max(0.0)
    }

    /// Sensor pressures \[Pa\] of `sample` (see `pressure_from`).
    fn sensor_pressures(&self, sample: Sample) -> Vec<f64> {
        (0..self.scene.sensors.len())
            .map(|k| self.sensor_pressure_at(k, sample))
            .collect()
    }

    /// Free-surface height above the tank bottom where the modes stand at `shape` = cos(k_n x).
    fn elevation_with(&self, shape: &[f64]) -> f64 {
        self.basin.depth
            + shape
                .iter()
                .zip(&self.beta)
                .map(|(c, b)| c * b)
                .sum::<f64>()
    }

    /// Free-surface height above the tank bottom at tank-frame x \[m\].
    pub fn surface_elevation(&self, x: f64) -> f64 {
        self.basin.depth
            + self
                .modes
                .iter()
                .zip(&self.beta)
                .map(|(m, b)| b * (m.k * x).cos())
                .sum::<f64>()
    }

    /// The larger run-up at the end walls for modal amplitudes `beta`; times
    /// `steepness_scale`, how far the surface is outside the linear range
    /// ([`run_up_steepness`]).
    fn run_up_of(&self, beta: &[f64]) -> f64 {
        // At the end walls every mode stands at +-beta_n: cos(0) = 1, cos(n pi) = (-1)^n. The
        // even and the odd modes are summed apart, two running sums each.
        let (mut even, mut odd) = ([0.0; 2], [0.0; 2]);
        let mut quads = beta.chunks_exact(4);
        for q in &mut quads {
            (even[0], odd[0], even[1], odd[1]) =
                (even[0] + q[0], odd[0] + q[1], even[1] + q[2], odd[1] + q[3]);
        }
        for (n, b) in quads.remainder().iter().enumerate() {
            if n % 2 == 0 {
                even[0] += b;
            } else {
                odd[0] += b;
            }
        }
        let (even, odd) = (even[0] + even[1], odd[0] + odd[1]);
        (even + odd).abs().max((odd - even).abs())
    }

    /// Largest run-up steepness over the last advance (see [`STEEPNESS_LIMIT`]).
    pub fn steepness(&self) -> f64 {
        self.steepness
    }

    /// Sub-steps of the last advance.
    pub fn substeps(&self) -> usize {
        self.substeps
    }

    /// Sensor pressures at the end of the last advance \[Pa\].
    pub fn sensor_pressure(&self) -> Vec<f64> {
        self.sensor_pressures(Sample::End)
    }

    /// Sensor pressures averaged over the last advance \[Pa\] (the field is linear in the
    /// coefficients, so it is the field of their means; the surface term of a sensor above the
    /// mean surface is taken at the end).
    pub fn sensor_mean(&self) -> Vec<f64> {
        self.sensor_pressures(Sample::Mean)
    }

    /// Largest pressure of sensor k at the sub-step ends of the last advance \[Pa\] (as the
    /// particle model's `p_max`).
    pub fn sensor_max(&self, k: usize) -> f64 {
        self.sensor_max[k].max(self.sensor_pressure_at(k, Sample::End))
    }

    /// Force of the fluid on the tank (tank frame) and its moment about the pivot, means over
    /// the last advance [N, N m], for the breadth.
    pub fn force_and_moment(&self) -> (Vec2, f64) {
        let [fx, fz, moment] = self.loads;
        (Vec2::new(fx, fz), moment)
    }

    /// Free-surface elevation at each gauge \[m\].
    pub fn gauge_elevations(&self) -> Vec<f64> {
        self.gauge_shapes
            .iter()
            .map(|shape| self.elevation_with(shape))
            .collect()
    }

    /// Modal amplitudes and rates [m, m/s].
    pub fn modal_state(&self) -> (&[f64], &[f64]) {
        (&self.beta, &self.beta_rate)
    }
}

impl ModeTable {
    /// Mode n's pressure coefficient R_n' = beta_n'' / kappa_n under `drivers`, at amplitude
    /// `beta` and rate `rate`.
    #[inline]
    fn modal_coefficient(
        &self,
        n: usize,
        drivers: &[f64; FIXED_FIELDS],
        beta: f64,
        rate: f64,
    ) -> f64 {
        let forcing = self.by_tilt[n] * -drivers[1] + self.by_rotation[n] * drivers[2];
        (forcing - self.zs[n] * rate - self.sigma2[n] * beta) * self.inv_kappa[n]
    }
}

fn validate(scene: &SceneConfig, s: &ModalSettings) -> Result<(), SceneError> {
    scene.require_rectangle("linear model")?;
    scene.validate_geometry()?;
    let bad = |parameter: &str, message: String| {
        Err(SceneError {
            parameter: parameter.into(),
            message,
        })
    };
    if s.modes == 0 || s.modes > MAX_MODES {
        return bad(
            "linear.modes",
            format!("must be in [1, {MAX_MODES}], got {}", s.modes),
        );
    }
    if let Some(z) = s.damping_ratio
        && !(z.is_finite() && (0.0..1.0).contains(&z))
    {
        return bad(
            "linear.damping",
            format!("must be in [0, 1) (or negative for the boundary-layer estimate), got {z}"),
        );
    }
    if scene.column_length > 0.0 && scene.column_length < scene.tank_length {
        return bad(
            "fluid.column_length",
            "the linear model needs a flat fill across the tank (0 = whole length); a dam break \
             needs solver.model = particles"
                .into(),
        );
    }
    Ok(())
}

impl ModalTank {
    /// Sets the free surface and its rate as modal amplitudes [m, m/s] (an initial condition;
    /// entries beyond the kept modes are ignored).
    pub fn set_modal_state(&mut self, beta: &[f64], rate: &[f64]) {
        for (n, (b, r)) in beta.iter().zip(rate).enumerate().take(self.modes.len()) {
            self.beta[n] = *b;
            self.beta_rate[n] = *r;
        }
        let kin = self.kinematics;
        self.hold(&kin);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tank::kinematics::{AtRest, Harmonic, TankPose};
    use std::f64::consts::PI;

    fn tank(l: f64, h: f64, pivot: Vec2, damping: Option<f64>) -> ModalTank {
        let scene = SceneConfig {
            tank_length: l,
            tank_height: 2.0 * h,
            tank_breadth: 0.1,
            fluid_depth: h,
            pivot,
            sensors: vec![
                Vec2::new(0.0, 0.2 * h),
                Vec2::new(l, 0.5 * h),
                Vec2::new(0.3 * l, 0.0),
            ],
            gauges: vec![0.05 * l, 0.5 * l],
            ..Default::default()
        };
        let settings = ModalSettings {
            modes: 24,
            damping_ratio: damping,
        };
        ModalTank::new(scene, settings).unwrap()
    }

    #[test]
    fn at_rest_the_tank_carries_the_weight_and_its_moment() {
        let t = tank(1.0, 0.3, Vec2::new(0.3, 0.1), None);
        let sc = t.scene().clone();
        let weight = sc.fill_mass() * sc.gravity;
        let (f, m) = t.force_and_moment();
        // The weight acts at the centre of the fill, 0.2 m right of the pivot.
        let weight_moment = -weight * (0.5 * sc.tank_length - sc.pivot.x);
        assert!(f.x.abs() < 1e-9 * weight, "{f}");
        assert!((f.y + weight).abs() < 1e-9 * weight, "{f}");
        assert!(
            (m - weight_moment).abs() < 1e-9 * weight.abs(),
            "{m} {weight_moment}"
        );
        let mut s = t.clone();
        s.advance_to(2.0, &AtRest).unwrap();
        let (f2, m2) = s.force_and_moment();
        assert!((f2 - f).norm() < 1e-9 * weight && (m2 - m).abs() < 1e-9 * weight);
        let p = s.sensor_pressure();
        let rho_g = sc.density * sc.gravity;
        for (k, at) in sc.sensors.iter().enumerate() {
            let exact = rho_g * (sc.fluid_depth - at.y);
            assert!((p[k] - exact).abs() < 1e-9 * exact, "{} vs {exact}", p[k]);
        }
    }

    #[test]
    fn quasi_static_roll_moment_is_the_weight_moment_of_the_tilted_liquid() {
        // rho g b (L^3 / 12 + L h (h / 2 - zp)) per radian (scripts/linear_tank.py,
        // static_moment_coefficient): the fluid's weight at the centroid of the tilted fill.
        for zp in [0.0, 0.2] {
            let mut t = tank(1.0, 0.3, Vec2::new(0.5, zp), None);
            let theta = 1e-4;
            let kin = TankKinematics {
                pose: TankPose::new(0.0, 0.0, theta),
                ..Default::default()
            };
            t.place_rigidly(kin).unwrap();
            let sc = t.scene();
            let (l, h, b) = (sc.tank_length, sc.fluid_depth, sc.tank_breadth);
            let coefficient =
                sc.density * sc.gravity * b * (l.powi(3) / 12.0 + l * h * (h / 2.0 - zp));
            let (_, m) = t.force_and_moment();
            assert!(
                (m / theta - coefficient).abs() < 1e-6 * coefficient,
                "{} vs {coefficient}",
                m / theta
            );
        }
    }

    #[test]
    fn a_uniform_acceleration_gives_minus_m_a_on_average() {
        // A sway at a = 0.1 g from rest (the surface starts flat and sloshes about its tilted
        // equilibrium); the force averaged over 20 first-mode periods.
        let mut t = tank(0.5, 0.2, Vec2::new(0.25, 0.0), Some(0.0));
        let sc = t.scene().clone();
        let a = 0.1 * sc.gravity;
        let push = move |time: f64| TankKinematics {
            pose: TankPose::new(0.5 * a * time * time, 0.0, 0.0),
            velocity: TankPose::new(a * time, 0.0, 0.0),
            acceleration: TankPose::new(a, 0.0, 0.0),
        };
        t.place_rigidly(TankKinematics::AT_REST).unwrap();
        let period = 2.0 * PI / t.modes()[0].sigma;
        let steps = 4000;
        let (mut fx, mut fz) = (0.0, 0.0);
        for k in 1..=steps {
            t.advance_to(20.0 * period * k as f64 / steps as f64, &push)
                .unwrap();
            let (f, _) = t.force_and_moment();
            fx += f.x / steps as f64;
            fz += f.y / steps as f64;
        }
        let m = sc.fill_mass();
        assert!((fx + m * a).abs() < 1e-3 * m * a, "{fx} vs {}", -m * a);
        assert!((fz + m * sc.gravity).abs() < 1e-3 * m * sc.gravity, "{fz}");
    }

    #[test]
    fn free_modes_oscillate_at_their_natural_periods() {
        // Each of the first three modes released alone, undamped: its zero crossings over 20
        // periods against omega^2 = g k tanh(k h).
        let (l, h, g) = (1.0, 0.3, 9.81);
        for n in 1..=3 {
            let mut t = tank(l, h, Vec2::new(0.5, 0.0), Some(0.0));
            let mut beta = vec![0.0; n];
            beta[n - 1] = 1e-3;
            t.set_modal_state(&beta, &vec![0.0; n]);
            let k = n as f64 * PI / l;
            let exact = 2.0 * PI / (g * k * (k * h).tanh()).sqrt();
            let dt = exact / 97.0;
            let (mut crossings, mut prev, mut time) = (Vec::new(), 1e-3, 0.0);
            while crossings.len() < 41 {
                time += dt;
                t.advance_to(time, &AtRest).unwrap();
                let b = t.modal_state().0[n - 1];
                if (b > 0.0) != (prev > 0.0) {
                    crossings.push(time - dt * b / (b - prev));
                }
                prev = b;
            }
            let period = (crossings[40] - crossings[0]) / 20.0;
            assert!(
                (period - exact).abs() < 1e-6 * exact,
                "mode {n}: {period} vs {exact}"
            );
        }
    }

    #[test]
    fn the_steps_do_not_matter() {
        // The same sway and roll reached in 1 ms and in 20 ms steps: the modal update is exact
        // for the forcing's quadratic fit, so only the fit's error remains. (A motion whose
        // acceleration jumps inside a step, such as the end of a half-cosine ramp, costs first
        // order in the step there; the FMU's motion jumps only at step boundaries.)
        let roll = Harmonic {
            amplitude: TankPose::new(0.01, 0.0, 0.02),
            omega: 4.0,
            ramp: 0.0,
        };
        let run = |h: f64| {
            let mut t = tank(1.0, 0.3, Vec2::new(0.5, 0.0), None);
            let steps = (2.0 / h).round() as usize;
            for k in 1..=steps {
                t.advance_to(k as f64 * h, &roll).unwrap();
            }
            (t.modal_state().0.to_vec(), t.gauge_elevations())
        };
        let (fine, coarse) = (run(0.001), run(0.02));
        for (a, b) in fine.0.iter().zip(&coarse.0) {
            assert!((a - b).abs() < 1e-7 * fine.0[0].abs(), "{a} vs {b}");
        }
        for (a, b) in fine.1.iter().zip(&coarse.1) {
            assert!((a - b).abs() < 1e-9, "gauge {a} vs {b}");
        }
    }

    #[test]
    fn state_bytes_restore_bit_for_bit() {
        let roll = Harmonic {
            amplitude: TankPose::new(0.0, 0.0, 0.03),
            omega: 3.0,
            ramp: 0.3,
        };
        let mut a = tank(1.0, 0.3, Vec2::new(0.5, 0.0), None);
        a.advance_to(0.7, &roll).unwrap();
        let bytes = a.to_bytes();
        let mut b = tank(1.0, 0.3, Vec2::new(0.5, 0.0), None);
        b.restore_bytes(&bytes).unwrap();
        for k in 1..=10 {
            a.advance_to(0.7 + 0.01 * k as f64, &roll).unwrap();
            b.advance_to(0.7 + 0.01 * k as f64, &roll).unwrap();
        }
        assert_eq!(a.to_bytes(), b.to_bytes());
        // Another tank's bytes are refused.
        let mut other = tank(0.9, 0.3, Vec2::new(0.45, 0.0), None);
        assert!(other.restore_bytes(&bytes).is_err());
        assert!(b.restore_bytes(&bytes[..bytes.len() - 3]).is_err());
    }

    #[test]
    fn roll_sine_and_cosine_agree_with_libm() {
        for k in -400..=400 {
            let theta = k as f64 * 0.0025 + 1e-7;
            let (r, (sin, cos)) = (Rotation::of(theta), theta.sin_cos());
            assert!((r.sin - sin).abs() <= 2.0 * f64::EPSILON * sin.abs().max(1e-300));
            assert!((r.cos - cos).abs() <= 2.0 * f64::EPSILON);
        }
    }

    #[test]
    fn boundary_layer_damping_of_the_default_tank() {
        // 1 m x 0.3 m, breadth 0.1 m, water: a fraction of a per cent, most of it on the side
        // walls of the narrow tank (by hand from the formula: 3.7e-3).
        let t = tank(1.0, 0.3, Vec2::new(0.5, 0.0), None);
        let z = t.damping()[0];
        assert!((z - 3.7e-3).abs() < 0.1e-3, "{z}");
    }
}
