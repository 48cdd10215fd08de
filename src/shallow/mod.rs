//! The shallow-water tank: the nonlinear shallow-water (Saint-Venant) equations across the tank
//! in its moving frame, for shallow fills whose sloshing travels as bores (anti-roll tanks,
//! tuned liquid dampers; Verhagen & van Wijngaarden 1965). The same tank, fill, probes and
//! kinematics as the other models, none of whose code it uses.
//!
//! In the tank frame a fluid column at x, depth h, velocity u along the bottom, feels the
//! effective body force b = R(theta)^T (g - a_pivot) - alpha x r + omega^2 r - 2 omega x v, r
//! from the pivot to the column's mid-height. Its component normal to the bottom,
//! g_n = -b_z, is the gravity of the shallow-water equations (hydrostatic pressure); its
//! component along the bottom, b_x, is carried as the slope of an apparent bottom phi with
//! phi_x = -b_x / g_n, so that a tilted or accelerated tank at rest is a lake at rest over phi
//! and the well-balanced scheme ([`flux`]) keeps it exactly. Second order in space (MUSCL,
//! minmod) and time (SSP Runge-Kutta 2), bores captured by the HLL flux, dry cells at either
//! end handled. The roof is not modelled: a surface that reaches it is warned about.
//!
//! Loads: the walls' momentum fluxes (the pressures the scheme exerts on them), the bottom's
//! hydrostatic pressure and the friction's shear, for the tank's breadth, as step means.

mod dispersion;
pub mod flux;
mod physics;
mod state;

use crate::tank::kinematics::{TankKinematics, TankMotion};
use crate::tank::{SceneConfig, SceneError, Vec2};
use dispersion::Correction;
use flux::{DRY, Fields, Rates, Work};
use std::f64::consts::PI;
use std::fmt;

/// Settings of the shallow-water model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShallowSettings {
    /// Cells along the tank.
    pub cells: usize,
    /// Friction coefficient c_f \[m/s\] of the shear c_f u on the bottom and the front and back
    /// walls; `None`: the laminar boundary layer of the first mode, sqrt(nu omega_1 / 2)
    /// ([`laminar_friction`]).
    pub friction: Option<f64>,
    /// CFL number of the sub-step.
    pub cfl: f64,
    /// Whether the Green-Naghdi dispersive correction is on (src/shallow/dispersion.rs; twice the
    /// cost of a sub-step); off: the hydrostatic shallow-water equations.
    pub dispersive: bool,
}

impl Default for ShallowSettings {
    fn default() -> Self {
        Self {
            cells: DEFAULT_CELLS,
            friction: None,
            cfl: 0.45,
            dispersive: false,
        }
    }
}

/// Cells along the tank by default: in the anti-roll tank of examples/anti_roll_tank.toml
/// (0.8 m, 0.12 m fill) rolled 5 degrees at resonance the moment changes by less than 0.1 %
/// from here to 256 cells (`cargo bench --bench shallow_water`).
pub const DEFAULT_CELLS: usize = 64;
/// Most cells a model may have.
pub const MAX_CELLS: usize = 100_000;
/// The least effective gravity normal to the bottom, as a share of gravity. A motion that
/// presses the liquid less (a sharp heave down, a jerk at the start) lifts it off the bottom,
/// which shallow-water theory cannot hold; the model holds the normal gravity at this floor
/// through it and warns.
pub const LIFT_FLOOR: f64 = 0.05;
/// Cells shallower than this share of the fill take no dispersive correction (its elliptic
/// term has no meaning at a wet-dry front).
const SHALLOWEST_DISPERSIVE: f64 = 0.1;

/// The friction coefficient of a laminar (Stokes) boundary layer at the tank's first
/// shallow-water mode, sqrt(nu omega_1 / 2) \[m/s\]: the shear on a wall under a flow
/// oscillating at omega_1 is rho sqrt(nu omega_1 / 2) times its velocity amplitude (in
/// magnitude; the layer's phase lead is left out).
pub fn laminar_friction(scene: &SceneConfig) -> f64 {
    let omega = PI / scene.tank_length * (scene.gravity * scene.fluid_depth).sqrt();
    (scene.viscosity * omega / 2.0).sqrt()
}

/// The first mode's frequency in the model, against linear dispersion sqrt(g k tanh(k h)),
/// less one, k = pi / L: how far the fill is from the model's range. Hydrostatic shallow water,
/// k sqrt(g h), rings fast: +1.6 % at fill / length 0.1, +6.3 % at 0.2; with the dispersive
/// correction, k sqrt(g h / (1 + (k h)^2 / 3)), -0.03 % at 0.15, -0.6 % at 0.3, -5 % at 0.6.
pub fn dispersion_error(scene: &SceneConfig, dispersive: bool) -> f64 {
    let kh = PI / scene.tank_length * scene.fluid_depth;
    let model = if dispersive {
        1.0 / (1.0 + kh * kh / 3.0)
    } else {
        1.0
    };
    (model * kh / kh.tanh()).sqrt() - 1.0
}

/// A step the shallow-water model cannot take.
#[derive(Clone, Debug, PartialEq)]
pub enum ShallowError {
    TimeInPast { now: f64, requested: f64 },
    InvalidMotion { time: f64 },
    NonFinite { time: f64 },
}

impl fmt::Display for ShallowError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShallowError::TimeInPast { now, requested } => {
                write!(f, "time {requested} s is before the model time {now} s")
            }
            ShallowError::InvalidMotion { time } => {
                write!(f, "the tank motion is not finite at t = {time} s")
            }
            ShallowError::NonFinite { time } => {
                write!(f, "t = {time} s: the shallow-water state became non-finite")
            }
        }
    }
}

impl std::error::Error for ShallowError {}

/// The loads and probe readings of one instant.
#[derive(Clone, Debug, Default, PartialEq)]
struct Readings {
    /// Force of the liquid on the tank (tank frame) [N] and its moment about the pivot [N m].
    force: Vec2,
    moment: f64,
    sensors: Vec<f64>,
    /// Depth at each end wall \[m\].
    wall_depth: [f64; 2],
}

/// The shallow-water tank.
#[derive(Clone, Debug)]
pub struct ShallowTank {
    scene: SceneConfig,
    settings: ShallowSettings,
    dx: f64,
    /// The friction coefficient in use \[m/s\].
    friction: f64,
    // State.
    time: f64,
    kinematics: TankKinematics,
    h: Vec<f64>,
    q: Vec<f64>,
    /// The last advance: its sub-steps, its mean loads and sensor statistics, its largest
    /// run-up, and the readings at its end.
    substeps: usize,
    mean_force: Vec2,
    mean_moment: f64,
    sensor_max: Vec<f64>,
    sensor_mean: Vec<f64>,
    steepness: f64,
    end: Readings,
    /// Whether the surface has reached the roof since the last check (for a warning).
    roof_reached: bool,
    /// The lowest effective gravity normal to the bottom since the last check, where it fell
    /// below the floor (for a warning): its time and value.
    lifted: Option<(f64, f64)>,
}

impl ShallowTank {
    /// The tank at rest, its fill level (a dam-break column where the scene has one).
    pub fn new(scene: SceneConfig, settings: ShallowSettings) -> Result<Self, SceneError> {
        scene.require_rectangle("shallow-water model")?;
        scene.validate_geometry()?;
        let bad = |parameter: &str, message: String| {
            Err(SceneError {
                parameter: parameter.into(),
                message,
            })
        };
        if !(2..=MAX_CELLS).contains(&settings.cells) {
            return bad(
                "shallow.cells",
                format!("must be in [2, {MAX_CELLS}], got {}", settings.cells),
            );
        }
        if let Some(c) = settings.friction
            && !(c.is_finite() && c >= 0.0)
        {
            return bad(
                "shallow.friction",
                format!("must be >= 0 m/s (negative: the laminar estimate), got {c}"),
            );
        }
        if !(settings.cfl > 0.0 && settings.cfl <= 0.5) {
            return bad(
                "shallow.cfl",
                format!("must be in (0, 0.5], got {}", settings.cfl),
            );
        }
        let n = settings.cells;
        let dx = scene.tank_length / n as f64;
        let fill = scene.fill_length();
        // A cell is full where its centre lies inside the column, so that the fill's volume is
        // the column's to within half a cell (exact for the whole tank).
        let h: Vec<f64> = (0..n)
            .map(|i| {
                let x = (i as f64 + 0.5) * dx;
                if x < fill { scene.fluid_depth } else { 0.0 }
            })
            .collect();
        let mut tank = Self {
            friction: settings
                .friction
                .unwrap_or_else(|| laminar_friction(&scene)),
            sensor_max: vec![0.0; scene.sensors.len()],
            sensor_mean: vec![0.0; scene.sensors.len()],
            q: vec![0.0; n],
            h,
            dx,
            scene,
            settings,
            time: 0.0,
            kinematics: TankKinematics::AT_REST,
            substeps: 0,
            mean_force: Vec2::zeros(),
            mean_moment: 0.0,
            steepness: 0.0,
            end: Readings::default(),
            roof_reached: false,
            lifted: None,
        };
        tank.hold();
        Ok(tank)
    }

    pub fn scene(&self) -> &SceneConfig {
        &self.scene
    }

    pub fn settings(&self) -> &ShallowSettings {
        &self.settings
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn kinematics(&self) -> &TankKinematics {
        &self.kinematics
    }

    /// The friction coefficient in use \[m/s\].
    pub fn friction(&self) -> f64 {
        self.friction
    }

    /// Depth and discharge of each cell [m, m^2/s].
    pub fn cells(&self) -> (&[f64], &[f64]) {
        (&self.h, &self.q)
    }

    /// Sets every cell's depth and discharge (an initial condition, as a dam break's).
    pub fn set_cells(&mut self, h: &[f64], q: &[f64]) {
        self.h.copy_from_slice(h);
        self.q.copy_from_slice(q);
        self.hold();
    }

    /// Resets the clock (before the first advance) to `t0`.
    pub fn set_start_time(&mut self, t0: f64) {
        self.time = t0;
    }

    /// Starts from `kin` with the liquid at rest in the tank: its surface level in the effective
    /// gravity, the volume kept.
    pub fn place_rigidly(&mut self, kin: TankKinematics) -> Result<(), ShallowError> {
        if !kin.is_finite() {
            return Err(ShallowError::InvalidMotion { time: self.time });
        }
        self.kinematics = kin;
        let mut forcing = Forcing::default();
        self.forcing(&kin, &self.h, &self.q, &mut forcing);
        let volume: f64 = self.h.iter().sum::<f64>() * self.dx;
        // The level eta over the apparent bottom that holds the volume: bisection.
        let held = |eta: f64| -> f64 {
            forcing.phi.iter().map(|p| (eta - p).max(0.0)).sum::<f64>() * self.dx
        };
        let (lo, hi) = forcing
            .phi
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &p| (a.min(p), b.max(p)));
        let (mut a, mut b) = (lo, hi + volume / self.scene.tank_length + 1.0);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if held(m) < volume { a = m } else { b = m }
        }
        let eta = 0.5 * (a + b);
        for (h, p) in self.h.iter_mut().zip(&forcing.phi) {
            *h = (eta - p).max(0.0);
        }
        self.q.iter_mut().for_each(|q| *q = 0.0);
        self.hold();
        Ok(())
    }

    /// Makes the last advance an empty one at the present state.
    fn hold(&mut self) {
        let kin = self.kinematics;
        let mut b = Buffers::default();
        self.forcing(&kin, &self.h, &self.q, &mut b.forcing);
        self.rates(&b.forcing, &self.h, &self.q, &mut b.stage);
        let readings = self.readings(&b.forcing, &b.stage, &self.h, &self.q);
        self.mean_force = readings.force;
        self.mean_moment = readings.moment;
        self.sensor_max = readings.sensors.clone();
        self.sensor_mean = readings.sensors.clone();
        self.steepness = self.run_up(&readings);
        self.substeps = 0;
        self.end = readings;
    }

    /// Advances to exactly `t_end` under `motion`. On error the state is as before.
    pub fn advance_to(&mut self, t_end: f64, motion: &dyn TankMotion) -> Result<(), ShallowError> {
        if !t_end.is_finite() || t_end < self.time - 1e-12 * self.time.abs().max(1.0) {
            return Err(ShallowError::TimeInPast {
                now: self.time,
                requested: t_end,
            });
        }
        let backup = (self.h.clone(), self.q.clone(), self.time, self.kinematics);
        match self.advance_inner(t_end, motion) {
            Ok(()) => Ok(()),
            Err(e) => {
                (self.h, self.q, self.time, self.kinematics) = backup;
                Err(e)
            }
        }
    }

    fn advance_inner(&mut self, t_end: f64, motion: &dyn TankMotion) -> Result<(), ShallowError> {
        let start = self.time;
        let n_sensors = self.scene.sensors.len();
        let (mut force, mut moment) = (Vec2::zeros(), 0.0);
        let (mut sensor_max, mut sensor_mean) = (vec![f64::MIN; n_sensors], vec![0.0; n_sensors]);
        let mut steepness = 0.0f64;
        let mut substeps = 0;
        // The start's fields (stage 0), the forward step's (stage 1), and their scratch space.
        let (mut s0, mut s1) = (Buffers::default(), Buffers::default());
        let (mut h1, mut q1, mut h2, mut q2) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        self.forcing(&self.kinematics, &self.h, &self.q, &mut s0.forcing);
        self.rates(&s0.forcing, &self.h, &self.q, &mut s0.stage);
        let mut last = self.readings(&s0.forcing, &s0.stage, &self.h, &self.q);
        while t_end - self.time > 1e-12 * t_end.abs().max(1.0) {
            let speed = s0
                .stage
                .rates
                .max_speed
                .max((s0.forcing.g_max * self.max_depth()).sqrt());
            let dt_cfl = self.settings.cfl * self.dx / speed.max(1e-12);
            let remaining = t_end - self.time;
            let dt = remaining / (remaining / dt_cfl).ceil().max(1.0);
            let t1 = if dt >= remaining - 1e-15 {
                t_end
            } else {
                self.time + dt
            };
            let kin1 = motion.kinematics(t1);
            if !kin1.is_finite() {
                return Err(ShallowError::InvalidMotion { time: t1 });
            }
            // SSP Runge-Kutta 2 (Heun): a forward step with the start's fields, a second with
            // the end's, averaged.
            let dt = t1 - self.time;
            self.euler(&self.h, &self.q, &s0.stage.rates, dt, (&mut h1, &mut q1));
            self.forcing(&kin1, &h1, &q1, &mut s1.forcing);
            self.note_lift(&s1.forcing);
            self.rates(&s1.forcing, &h1, &q1, &mut s1.stage);
            self.euler(&h1, &q1, &s1.stage.rates, dt, (&mut h2, &mut q2));
            // The loads of the two stages, as the update averages them.
            let loads1 = self.loads(&s1.forcing, &s1.stage, &h1, &q1);
            for (a, b) in self.h.iter_mut().zip(&h2) {
                *a = 0.5 * (*a + b);
            }
            for (a, b) in self.q.iter_mut().zip(&q2) {
                *a = 0.5 * (*a + b);
            }
            if self.h.iter().chain(&self.q).any(|v| !v.is_finite()) {
                return Err(ShallowError::NonFinite { time: t1 });
            }
            force += (last.force + loads1.0) * (0.5 * dt);
            moment += 0.5 * (last.moment + loads1.1) * dt;
            self.time = t1;
            self.kinematics = kin1;
            self.forcing(&kin1, &self.h, &self.q, &mut s0.forcing);
            self.rates(&s0.forcing, &self.h, &self.q, &mut s0.stage);
            last = self.readings(&s0.forcing, &s0.stage, &self.h, &self.q);
            for (k, p) in last.sensors.iter().enumerate() {
                sensor_max[k] = sensor_max[k].max(*p);
                sensor_mean[k] += p * dt;
            }
            steepness = steepness.max(self.run_up(&last));
            substeps += 1;
        }
        let span = self.time - start;
        if substeps == 0 || span <= 0.0 {
            self.hold();
            return Ok(());
        }
        self.mean_force = force / span;
        self.mean_moment = moment / span;
        for (m, max) in sensor_mean.iter_mut().zip(&sensor_max) {
            *m = (*m / span).min(*max);
        }
        self.sensor_max = sensor_max;
        self.sensor_mean = sensor_mean;
        self.steepness = steepness;
        self.substeps = substeps;
        self.roof_reached |= last.wall_depth.iter().any(|d| *d > self.scene.tank_height);
        self.end = last;
        Ok(())
    }

    fn max_depth(&self) -> f64 {
        self.h.iter().fold(0.0, |m, h| m.max(*h))
    }

    /// Whether the surface reached the roof since the last call (the roof is not modelled).
    pub fn take_roof_reached(&mut self) -> bool {
        std::mem::take(&mut self.roof_reached)
    }

    /// When and how low the effective gravity normal to the bottom fell below the lift floor
    /// since the last call.
    pub fn take_lifted(&mut self) -> Option<(f64, f64)> {
        self.lifted.take()
    }

    /// Notes a forcing whose normal gravity fell below the lift floor.
    fn note_lift(&mut self, forcing: &Forcing) {
        let floor = LIFT_FLOOR * self.scene.gravity;
        let lowest = self.lifted.map_or(f64::INFINITY, |(_, g)| g);
        if forcing.g_min < floor && forcing.g_min < lowest {
            self.lifted = Some((self.time, forcing.g_min));
        }
    }

    /// One forward step of the state by its rates into `out`, with the friction taken
    /// implicitly (so a thin layer's friction never reverses its flow).
    fn euler(
        &self,
        h: &[f64],
        q: &[f64],
        rates: &Rates,
        dt: f64,
        (h_out, q_out): (&mut Vec<f64>, &mut Vec<f64>),
    ) {
        let breadth = self.scene.tank_breadth;
        h_out.clear();
        q_out.clear();
        for i in 0..h.len() {
            let depth = (h[i] + dt * rates.dh[i]).max(0.0);
            h_out.push(depth);
            if depth <= DRY {
                q_out.push(0.0);
                continue;
            }
            // Shear c_f u on the bottom and the front and back walls: per unit breadth of the
            // column, c_f (1 + 2 h / b) u.
            let k = self.friction * (1.0 + 2.0 * depth / breadth) / depth;
            q_out.push((q[i] + dt * rates.dq[i]) / (1.0 + dt * k));
        }
    }

    /// The space operator at the given state and forcing, into `out`.
    fn rates(&self, forcing: &Forcing, h: &[f64], q: &[f64], b: &mut Stage) {
        let fields = Fields {
            h,
            q,
            phi: &forcing.phi,
            g: &forcing.g,
            dx: self.dx,
        };
        flux::rates(&fields, &mut b.work, &mut b.rates);
        b.correction.f.clear();
        if self.settings.dispersive {
            let shallowest = SHALLOWEST_DISPERSIVE * self.scene.fluid_depth;
            b.correction.compute(&fields, shallowest);
            for (dq, d) in b.rates.dq.iter_mut().zip(&b.correction.d) {
                *dq += d;
            }
        }
    }

    /// The effective gravity normal to the bottom and the apparent bottom under `kin`, for the
    /// depths and discharges `h`, `q` (the columns' mid-heights and the Coriolis term), into
    /// `out`.
    fn forcing(&self, kin: &TankKinematics, h: &[f64], q: &[f64], out: &mut Forcing) {
        let sc = &self.scene;
        let (xp, zp) = (sc.pivot.x, sc.pivot.y);
        let a = &kin.acceleration;
        let base = kin.rotate_to_tank(Vec2::new(-a.x, -sc.gravity - a.z));
        let (omega, alpha) = (kin.velocity.theta, kin.acceleration.theta);
        let n = h.len();
        out.g.clear();
        out.phi.clear();
        out.g_max = 0.0;
        out.g_min = f64::INFINITY;
        // phi at the cell centres from its slope -b_x / g_n, integrated across each cell
        // boundary by the two cells' means.
        let mut last_slope = 0.0;
        for i in 0..n {
            let (rx, rz) = ((i as f64 + 0.5) * self.dx - xp, 0.5 * h[i] - zp);
            let u = if h[i] > DRY { q[i] / h[i] } else { 0.0 };
            let bx = base.x + alpha * rz + omega * omega * rx;
            let bz = base.y - alpha * rx + omega * omega * rz - 2.0 * omega * u;
            out.g_min = out.g_min.min(-bz);
            let g_normal = (-bz).max(LIFT_FLOOR * sc.gravity);
            let slope = -bx / g_normal;
            let phi = match out.phi.last() {
                Some(p) => p + 0.5 * (last_slope + slope) * self.dx,
                None => 0.0,
            };
            last_slope = slope;
            out.g.push(g_normal);
            out.phi.push(phi);
            out.g_max = out.g_max.max(g_normal);
        }
    }

    /// Force (tank frame) and moment of the state `h`, `q` whose operator gave `stage`.
    fn loads(&self, forcing: &Forcing, stage: &Stage, h: &[f64], q: &[f64]) -> (Vec2, f64) {
        let r = self.readings_with(forcing, stage, h, q, false);
        (r.force, r.moment)
    }

    /// Loads and sensor pressures of the state `h`, `q` whose operator gave `stage`.
    fn readings(&self, forcing: &Forcing, stage: &Stage, h: &[f64], q: &[f64]) -> Readings {
        self.readings_with(forcing, stage, h, q, true)
    }

    fn readings_with(
        &self,
        forcing: &Forcing,
        stage: &Stage,
        h: &[f64],
        q: &[f64],
        with_sensors: bool,
    ) -> Readings {
        let rates = &stage.rates;
        let sc = &self.scene;
        let (rho, b) = (sc.density, sc.tank_breadth);
        let (xp, zp) = (sc.pivot.x, sc.pivot.y);
        let n = h.len();
        let (l, dx) = (sc.tank_length, self.dx);
        // The walls: the momentum flux the scheme puts into each, distributed over its wetted
        // height as a hydrostatic pressure (centre of pressure at a third of the depth).
        let [hl, hr] = rates.wall_depth;
        let [pl, pr] = rates.wall_flux;
        let mut fz = 0.0;
        let wall_moment = |push: f64, depth: f64| push * (depth / 3.0 - zp);
        let mut fx = rho * b * (pr - pl);
        let mut moment = rho * b * (wall_moment(pl, hl) - wall_moment(pr, hr));
        // The dispersive correction's non-hydrostatic pressure, -F per unit density and
        // breadth integrated over the depth, on the walls (centre of pressure at 3/8 of the
        // depth) and on the bottom (1.5 F / h at each cell, F the mean of its faces').
        let f = &stage.correction.f;
        if let (Some(&fl), Some(&fr)) = (f.first(), f.last()) {
            let nh_moment = |push: f64, depth: f64| push * (0.375 * depth - zp);
            fx += rho * b * (fl - fr);
            moment += rho * b * (nh_moment(fr, hr) - nh_moment(fl, hl));
            for i in 0..n {
                if h[i] > DRY {
                    let x = (i as f64 + 0.5) * dx;
                    let press = -rho * b * 0.75 * (f[i] + f[i + 1]) / h[i] * dx;
                    fz -= press;
                    moment -= (x - xp) * press;
                }
            }
        }
        // The bottom: hydrostatic pressure rho g_n h; and the friction's shear c_f u on the tank
        // along the flow, on the bottom and on the front and back walls (at mid-depth).
        for i in 0..n {
            let x = (i as f64 + 0.5) * dx;
            let press = rho * b * forcing.g[i] * h[i] * dx;
            fz -= press;
            moment -= (x - xp) * press;
            if h[i] > DRY {
                let shear = rho * self.friction * q[i] / h[i] * dx;
                let (bottom, sides) = (shear * b, shear * 2.0 * h[i]);
                fx += bottom + sides;
                moment += zp * bottom - (0.5 * h[i] - zp) * sides;
            }
        }
        let probes = if with_sensors { &sc.sensors[..] } else { &[] };
        let sensors = probes
            .iter()
            .map(|s| {
                let on_left = s.x <= 0.5 * l;
                let on_side = s.x.abs() < 1e-9 || (s.x - l).abs() < 1e-9;
                if on_side {
                    let (depth, cell) = if on_left { (hl, 0) } else { (hr, n - 1) };
                    rho * forcing.g[cell] * (depth - s.y).max(0.0)
                } else if s.y.abs() < 1e-9 {
                    let (depth, g) = interpolate(h, dx, s.x, &forcing.g);
                    rho * g * depth
                } else {
                    0.0 // the roof
                }
            })
            .collect();
        Readings {
            force: Vec2::new(fx, fz),
            moment,
            sensors,
            wall_depth: [hl, hr],
        }
    }

    /// The larger run-up at the end walls times max(pi / L, 1 / h), as the other models read it.
    fn run_up(&self, r: &Readings) -> f64 {
        let sc = &self.scene;
        let depth = sc.fluid_depth;
        let run = (r.wall_depth[0] - depth)
            .abs()
            .max((r.wall_depth[1] - depth).abs());
        run * (PI / sc.tank_length).max(1.0 / depth)
    }

    /// Free-surface elevation above the bottom at tank-frame x \[m\].
    pub fn surface_elevation(&self, x: f64) -> f64 {
        interpolate(&self.h, self.dx, x, &self.h).0
    }

    /// Force (tank frame) and moment about the pivot, means over the last advance.
    pub fn force_and_moment(&self) -> (Vec2, f64) {
        (self.mean_force, self.mean_moment)
    }

    /// Sensor pressures at the end of the last advance \[Pa\].
    pub fn sensor_pressure(&self) -> &[f64] {
        &self.end.sensors
    }

    pub fn substeps(&self) -> usize {
        self.substeps
    }

    /// The largest run-up steepness of the last advance.
    pub fn steepness(&self) -> f64 {
        self.steepness
    }

    /// The volume of liquid per unit breadth \[m^2\] (conserved to rounding).
    pub fn volume(&self) -> f64 {
        self.h.iter().sum::<f64>() * self.dx
    }
}

/// The depth and a field at tank-frame x, linearly between cell centres (constant beyond the
/// outer ones).
fn interpolate(h: &[f64], dx: f64, x: f64, field: &[f64]) -> (f64, f64) {
    let n = h.len();
    let s = (x / dx - 0.5).clamp(0.0, (n - 1) as f64);
    let i = (s.floor() as usize).min(n - 2);
    let w = s - i as f64;
    (
        h[i] * (1.0 - w) + h[i + 1] * w,
        field[i] * (1.0 - w) + field[i + 1] * w,
    )
}

/// One stage's fields and scratch space.
#[derive(Default)]
struct Buffers {
    forcing: Forcing,
    stage: Stage,
}

/// One stage's rates, the dispersive correction in them, and the operator's scratch space.
#[derive(Default)]
struct Stage {
    rates: Rates,
    correction: Correction,
    work: Work,
}

/// The effective gravity normal to the bottom per cell (held at the lift floor), the apparent
/// bottom, the largest gravity (for the sub-step) and the lowest before the floor.
#[derive(Default)]
struct Forcing {
    g: Vec<f64>,
    phi: Vec<f64>,
    g_max: f64,
    g_min: f64,
}

#[cfg(test)]
mod tests;
