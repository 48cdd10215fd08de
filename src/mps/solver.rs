//! The solver: its state, the sub-step's limits and the sub-stepping that advances exactly to a
//! requested time (one sub-step is [`super::step`]).
//!
//! Every failure is a [`SolverError`]; `advance_to` restores the state it started from.
//!
//! Every 20 sub-steps the fluid particles are re-stored in cell order (memory locality); a
//! particle keeps its `id`. All parallel loops run in the solver's own thread pool.

use super::Vec2;
use super::energy::EnergyBudget;
use super::error::SolverError;
use super::kernel::LatticeConstants;
use super::kinematics::{TankKinematics, TankMotion};
use super::neighbours;
use super::particles::{self, Particles};
use super::pressure::pcg::Preconditioner;
use super::pressure::reuse::FrozenMultigrid;
use super::prism::{self, BreadthLattice};
use super::scene::{ParticleLayout, ParticleScene, SceneConfig, SceneError};
use super::scheme::{self, Relaxation, SchemeOptions};
use super::sensor::Sensor;
use super::step::SubstepFailure;
use crate::tank::placement::{Kinematics, MatD, VecD, axial, down, from_section, in_section};
use crate::tank::six_dof::SixDofKinematics;
use crate::tank::{CarriedFluid, Outline};
use std::sync::{Arc, Mutex};

/// Numerical settings, separate from the physical scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverSettings {
    /// Initial particle spacing l0 \[m\] asked for: the model's resolution (the layout adjusts
    /// it per direction, `ParticleLayout`).
    pub spacing: f64,
    pub scheme: SchemeOptions,
    /// Courant number C = |u_rel|max dt / l0 that sets the sub-step.
    pub courant: f64,
    /// Upper bound of the sub-step \[s\].
    pub max_dt: f64,
    /// PCG tolerance relative to the right-hand side norm.
    pub ppe_tolerance: f64,
    pub ppe_max_iterations: usize,
    pub preconditioner: Preconditioner,
    /// Worker threads of the solver's own pool; 0 = one per core. Results are bit-identical
    /// for a given thread count.
    pub threads: usize,
}

impl SolverSettings {
    /// Neighbour-list skin over l0: pairs may close in by this much within a sub-step.
    pub fn skin(&self) -> f64 {
        (2.5 * self.courant).max(0.5)
    }
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            spacing: 0.02,
            scheme: SchemeOptions::smooth(),
            courant: 0.2,
            max_dt: 5e-3,
            // The first sloshing period is sensitive to the PPE's residual: a looser tolerance
            // shortens it by per cents.
            ppe_tolerance: 3e-7,
            ppe_max_iterations: 3000,
            preconditioner: Preconditioner::Auto,
            threads: 0,
        }
    }
}

/// What one `advance_to` did, and the sensor statistics over its interval, in D dimensions.
#[derive(Clone, Debug, PartialEq)]
pub struct AdvanceReport<const D: usize = 2> {
    pub substeps: usize,
    /// PCG iterations summed over the sub-steps.
    pub ppe_iterations: usize,
    /// Largest PCG relative residual of the sub-steps.
    pub ppe_residual: f64,
    /// Largest Courant number (velocity relative to the tank) of the sub-steps.
    pub max_courant: f64,
    /// Smallest fluid pair distance over l0 seen in the sub-steps.
    pub min_pair_distance: f64,
    /// Free-surface particles in the last sub-step.
    pub surface_particles: usize,
    /// Unknowns in trapped (regularised) clusters in the last sub-step.
    pub trapped_unknowns: usize,
    /// Fluid particles put back inside the tank by the wall guard, summed over the sub-steps
    /// (0 in calm flow; many mean impacts too violent for the sub-step).
    pub wall_contacts: usize,
    /// Per sensor: maximum over the interval \[Pa\].
    pub sensor_max: Vec<f64>,
    /// Per sensor: time mean over the interval \[Pa\].
    pub sensor_mean: Vec<f64>,
    /// Force of the fluid on the tank, tank frame, mean over the interval \[N\].
    pub force: VecD<D>,
    /// Moment of the fluid on the tank about the pivot, inertial frame, mean over the interval,
    /// as the skew matrix f r^T - r f^T [N m] (`placement::moment_bivector`): read it with
    /// `planar_moment` in 2D and `moment_vector` in 3D.
    pub moment: MatD<D>,
    /// Per internal (baffle or obstacle): the fluid's force on it in the section plane, tank
    /// frame \[N\], and its moment about the pivot in that plane [N m], as [x, z, moment], mean
    /// over the interval.
    pub internal_loads: Vec<[f64; 3]>,
    /// Wall-clock seconds spent in each phase of the sub-steps.
    pub profile: StepProfile,
    /// What each phase of the sub-steps did to the fluid's mechanical energy, summed \[J\].
    pub energy: EnergyBudget,
}

impl<const D: usize> Default for AdvanceReport<D> {
    fn default() -> Self {
        Self {
            substeps: 0,
            ppe_iterations: 0,
            ppe_residual: 0.0,
            max_courant: 0.0,
            min_pair_distance: 0.0,
            surface_particles: 0,
            trapped_unknowns: 0,
            wall_contacts: 0,
            sensor_max: Vec::new(),
            sensor_mean: Vec::new(),
            force: VecD::zeros(),
            moment: MatD::zeros(),
            internal_loads: Vec::new(),
            profile: StepProfile::default(),
            energy: EnergyBudget::default(),
        }
    }
}

impl AdvanceReport<2> {
    /// The moment about the pivot [N m], positive turning +x toward +z (positive theta).
    pub fn planar_moment(&self) -> f64 {
        self.moment[(1, 0)]
    }
}

impl AdvanceReport<3> {
    /// The moment about the pivot as a vector (r x f), inertial frame [N m].
    pub fn moment_vector(&self) -> VecD<3> {
        axial(&self.moment)
    }
}

/// Wall-clock seconds per phase of a sub-step, summed over sub-steps: where the time goes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepProfile {
    /// Neighbour search.
    pub search: f64,
    /// Explicit prediction and collision guard.
    pub predict: f64,
    /// Pairs at the predicted positions, number density, free surface, source term.
    pub density: f64,
    /// PPE assembly.
    pub assembly: f64,
    /// PPE solve (including multigrid set-up).
    pub solve: f64,
    /// Pressure-gradient correction, shifting, health checks, force and moment.
    pub correction: f64,
}

impl StepProfile {
    pub fn total(&self) -> f64 {
        self.search + self.predict + self.density + self.assembly + self.solve + self.correction
    }

    /// Adds another profile field by field.
    pub fn add(&mut self, o: &StepProfile) {
        self.search += o.search;
        self.predict += o.predict;
        self.density += o.density;
        self.assembly += o.assembly;
        self.solve += o.solve;
        self.correction += o.correction;
    }
}

/// A running simulation: scene, settings and the complete mutable state, in D dimensions with
/// the tank's kinematics K: the 2D section under `TankKinematics` (the default) or the section
/// extruded across the breadth under six degrees of freedom ([`Solver3d`]).
#[derive(Clone, Debug)]
pub struct Solver<const D: usize = 2, K = TankKinematics> {
    pub(crate) scene: SceneConfig,
    pub(crate) settings: SolverSettings,
    /// How the particles fill the scene (derived from it: spacings and counts).
    pub(crate) layout: ParticleLayout,
    pub(crate) lattice: LatticeConstants,
    pub(crate) particles: Particles<D>,
    /// Particle number density of active particles at the end of the last sub-step.
    pub(crate) density_number: Vec<f64>,
    pub(crate) time: f64,
    pub(crate) substeps_total: u64,
    /// Tank kinematics at `time`.
    pub(crate) kinematics: K,
    pub(crate) last: AdvanceReport<D>,
    /// The sensors: the wall-layer particles each reads (a flush transducer).
    pub(crate) sensors: Vec<Sensor<D>>,
    /// The section and internals of a shaped tank (None for the rectangle).
    pub(crate) outline: Option<Outline>,
    /// The fluid the particles carry, as a rigid body at rest (derived from the scene once; in
    /// 3D its section-plane part, `Solver::carried_fluid`).
    pub(crate) carried: CarriedFluid,
    /// The multigrid hierarchy kept across sub-steps (part of the state: it shapes the PCG
    /// iterates, so a restored state needs it to continue bit for bit).
    pub(crate) ppe_multigrid: Option<FrozenMultigrid>,
    /// The solver's own worker threads (not state: a clone shares them). Every parallel loop
    /// runs inside it, started from one of its workers: handing each loop from an outside
    /// thread to a pool costs more than most loops' work.
    pub(crate) pool: Arc<rayon::ThreadPool>,
    /// Held for an advance, so clones that share the pool take turns: the PPE team
    /// (`pressure::team`) needs every worker of the pool at once.
    pub(crate) pool_turn: Arc<Mutex<()>>,
}

/// Sub-steps between two re-sorts of the fluid particles by cell. Sorting costs about one pair
/// loop; in between, particles drift a few spacings at most, so the order stays local.
const SORT_INTERVAL: u64 = 20;

impl Solver {
    /// Builds the 2D scene at rest at t = 0 with hydrostatic initial pressure.
    pub fn new(scene: SceneConfig, settings: SolverSettings) -> Result<Self, SceneError> {
        let filled = ParticleScene::new(&scene, settings.spacing);
        validate(&scene, &filled, &settings)?;
        let layout = filled.layout();
        let particles = filled.build_particles();
        let outline = scene.outline().transpose()?;
        let carried = match outline {
            None => CarriedFluid::block(
                filled.effective_column(),
                scene.fluid_depth,
                filled.fluid_mass(),
            ),
            Some(_) => {
                let cell_mass = scene.density * layout.dx * layout.dz * scene.tank_breadth;
                lattice_fluid(&particles.position[..particles.n_fluid], &layout, cell_mass)
            }
        };
        let sensors = Sensor::place_all(&scene, &layout, &particles, outline.as_ref());
        Self::at_rest(
            scene,
            settings,
            (layout, particles),
            (outline, carried),
            sensors,
        )
    }
}

/// The 3D tank: its section extruded across the breadth, under six degrees of freedom.
pub type Solver3d = Solver<3, SixDofKinematics>;

impl Solver3d {
    /// Builds the 3D scene at rest at t = 0 with hydrostatic initial pressure: the section
    /// (any shape, with its internals) extruded across `tank_breadth` and closed by two end
    /// walls ([`prism`]); the kernel's spacing l0 = (dx dy dz)^(1/3). The pivot lies on the
    /// breadth's centre line, (pivot.x, B / 2, pivot.z). Sensors sit on any wetted face
    /// (`Sensor::place_all_3d`), gauges at (x, y) (`Solver::gauge_elevations`).
    pub fn new_3d(scene: SceneConfig, settings: SolverSettings) -> Result<Self, SceneError> {
        // The section's checks; the sensors' are the faces' (an end wall's lie inside it).
        let section_only = SceneConfig {
            sensors: Vec::new(),
            ..scene.clone()
        };
        let filled = ParticleScene::new(&section_only, settings.spacing);
        validate(&section_only, &filled, &settings)?;
        let across = |&y: &f64| y.is_finite() && (0.0..=scene.tank_breadth).contains(&y);
        if let Some(k) = scene.gauge_breadth.iter().position(|y| !across(y)) {
            return Err(SceneError {
                parameter: format!("gauge[{}].y", k + 1),
                message: format!(
                    "must lie across the breadth, 0 to {} m, got {}",
                    scene.tank_breadth, scene.gauge_breadth[k]
                ),
            });
        }
        let mut layout = filled.layout();
        let section = scene
            .geometry
            .outline(scene.tank_length, scene.tank_height)?;
        let particles = prism::build(&scene, &section, &layout);
        let dy = BreadthLattice::of(scene.tank_breadth, layout.l0).dy;
        layout.l0 = (layout.dx * dy * layout.dz).cbrt();
        let outline = (!scene.geometry.is_rectangle()).then_some(section);
        let section_points: Vec<Vec2> = particles.position[..particles.n_fluid]
            .iter()
            .map(|q| in_section(*q))
            .collect();
        let cell_mass = scene.density * layout.dx * dy * layout.dz;
        let carried = lattice_fluid(&section_points, &layout, cell_mass);
        let sensors = Sensor::place_all_3d(&scene, &layout, dy, &particles)?;
        Self::at_rest(
            scene,
            settings,
            (layout, particles),
            (outline, carried),
            sensors,
        )
    }
}

impl<const D: usize, K: Kinematics<D>> Solver<D, K> {
    /// The solver at rest at t = 0 on built particles: the hydrostatic start, the thread pool,
    /// the first readings.
    fn at_rest(
        scene: SceneConfig,
        settings: SolverSettings,
        (layout, mut particles): (ParticleLayout, Particles<D>),
        (outline, carried): (Option<Outline>, CarriedFluid),
        sensors: Vec<Sensor<D>>,
    ) -> Result<Self, SceneError> {
        let lattice = LatticeConstants::for_lattice(D, layout.l0, settings.scheme.kernel_radius);
        let fluid_mass = carried.mass;
        // Hydrostatic start: the first solve then only corrects, and outputs at t = 0 make sense.
        let top = scene.fluid_depth - 0.5 * layout.dz;
        let rho_g = scene.density * scene.gravity;
        hydrostatic_start(&mut particles, &scene, top);
        // ... in a column compressed as a compressible liquid under that pressure is (the
        // pressure is the lattice's: the mass above a particle does not change), so that
        // the start is the scheme's equilibrium: from the lattice, the column would fall by
        // alpha rho g h^2 / 2 and ring at its acoustic period (1.1 mm and 0.06 s in a 0.3 m fill
        // at c = 20 m/s; below a nanometre at water's own compressibility).
        let alpha = settings.scheme.effective_compressibility(scene.density);
        for q in &mut particles.position[..particles.n_fluid] {
            let z = q[D - 1].clamp(0.0, top);
            q[D - 1] -= alpha * rho_g * (top * z - 0.5 * z * z);
        }
        let n_active = particles.n_active();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(settings.threads)
            .thread_name(|i| format!("mps-tank-{i}"))
            .build()
            .map_err(|e| SceneError {
                parameter: "solver.threads".into(),
                message: format!("cannot start {} worker threads: {e}", settings.threads),
            })?;
        let mut solver = Self {
            scene,
            settings,
            layout,
            lattice,
            particles,
            density_number: vec![lattice.n0; n_active],
            time: 0.0,
            substeps_total: 0,
            kinematics: K::AT_REST,
            last: AdvanceReport::default(),
            sensors,
            outline,
            carried,
            ppe_multigrid: None,
            pool: Arc::new(pool),
            pool_turn: Arc::new(Mutex::new(())),
        };
        let p = solver.sensor_pressures();
        solver.last.sensor_max = p.clone();
        solver.last.sensor_mean = p;
        solver.last.min_pair_distance = 1.0;
        solver.last.internal_loads = solver.internal_loads();
        // At rest the tank carries the fluid's weight.
        solver.last.force = down(fluid_mass * solver.scene.gravity);
        Ok(solver)
    }

    /// The pivot, tank frame: the scene's (x, z), on the breadth's centre line in 3D.
    pub fn pivot(&self) -> VecD<D> {
        from_section(self.scene.pivot, 0.5 * self.scene.tank_breadth)
    }

    /// The extent a 2D particle or wall patch stands for out of its plane: the tank's breadth
    /// in 2D, 1 in 3D (a particle there is a volume, a patch an area).
    pub(crate) fn out_of_plane(&self) -> f64 {
        if D == 2 { self.scene.tank_breadth } else { 1.0 }
    }

    pub fn scene(&self) -> &SceneConfig {
        &self.scene
    }

    pub fn settings(&self) -> &SolverSettings {
        &self.settings
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn particles(&self) -> &Particles<D> {
        &self.particles
    }

    /// The sensors: the wall-layer particles each reads and how.
    pub fn sensors(&self) -> &[Sensor<D>] {
        &self.sensors
    }

    pub fn kinematics(&self) -> &K {
        &self.kinematics
    }

    pub fn lattice(&self) -> &LatticeConstants {
        &self.lattice
    }

    /// How the particles fill the scene: spacings per direction and counts.
    pub fn layout(&self) -> &ParticleLayout {
        &self.layout
    }

    /// The kernel's particle spacing l0 \[m\] (`ParticleLayout::l0`).
    pub fn spacing(&self) -> f64 {
        self.layout.l0
    }

    /// The fluid's mass \[kg\] for the tank's breadth: what the particles carry (a dam-break
    /// column rounded to whole particles).
    pub fn fluid_mass(&self) -> f64 {
        self.carried.mass
    }

    /// The fluid the particles carry as a rigid body: mass, centroid and inertia at rest (in
    /// 3D: the whole mass, the (x, z) centroid and the inertia about the breadth's axis).
    pub fn carried_fluid(&self) -> &CarriedFluid {
        &self.carried
    }

    /// Mass of one fluid particle \[kg\]: l0^2 of liquid for the tank's breadth in 2D, l0^3 in
    /// 3D.
    pub fn particle_mass(&self) -> f64 {
        let l0 = self.spacing();
        (0..D).fold(self.scene.density, |m, _| m * l0) * self.out_of_plane()
    }

    /// Total sub-steps since the start.
    pub fn substeps_total(&self) -> u64 {
        self.substeps_total
    }

    /// Worker threads of the solver's pool (what `settings().threads` = 0 resolved to).
    pub fn worker_threads(&self) -> usize {
        self.pool.current_num_threads()
    }

    pub fn last_report(&self) -> &AdvanceReport<D> {
        &self.last
    }

    /// Chooses the PCG preconditioner (benchmarks compare them on the same state).
    pub fn set_preconditioner(&mut self, kind: Preconditioner) {
        self.settings.preconditioner = kind;
    }

    /// Resets the clock (before the first advance) to `t0`.
    pub fn set_start_time(&mut self, t0: f64) {
        self.time = t0;
    }

    /// Places the whole scene rigidly at the given kinematics (fluid moves with the tank), for a
    /// run that starts away from the zero pose. Only meaningful before the first advance.
    pub fn place_rigidly(&mut self, kin: K) -> Result<(), SolverError> {
        if !kin.is_finite() {
            return Err(SolverError::InvalidMotion { time: self.time });
        }
        let pivot = self.pivot();
        let old = self.kinematics;
        let p = &mut self.particles;
        for i in 0..p.len() {
            let q = old.to_tank(p.position[i], pivot);
            p.position[i] = kin.to_inertial(q, pivot);
            p.velocity[i] = kin.velocity_of(q, pivot);
        }
        self.kinematics = kin;
        Ok(())
    }

    /// Advances to exactly `t_end` under the prescribed motion. On error the state is as before.
    pub fn advance_to(
        &mut self,
        t_end: f64,
        motion: &dyn TankMotion<K>,
    ) -> Result<&AdvanceReport<D>, SolverError> {
        if !t_end.is_finite() || t_end < self.time - 1e-12 * self.time.abs().max(1.0) {
            return Err(SolverError::TimeInPast {
                now: self.time,
                requested: t_end,
            });
        }
        let backup = (
            self.particles.clone(),
            self.density_number.clone(),
            self.time,
            self.substeps_total,
            self.kinematics,
            self.last.clone(),
            self.ppe_multigrid.clone(),
        );
        let (pool, turn) = (Arc::clone(&self.pool), Arc::clone(&self.pool_turn));
        // A clone that panicked inside its advance left nothing behind that needs the lock.
        let _turn = turn.lock().unwrap_or_else(|e| e.into_inner());
        match pool.install(|| self.advance_inner(t_end, motion)) {
            Ok(()) => Ok(&self.last),
            Err(e) => {
                let (p, d, t, s, k, l, m) = backup;
                self.particles = p;
                self.density_number = d;
                self.time = t;
                self.substeps_total = s;
                self.kinematics = k;
                self.last = l;
                self.ppe_multigrid = m;
                Err(e)
            }
        }
    }

    fn advance_inner(&mut self, t_end: f64, motion: &dyn TankMotion<K>) -> Result<(), SolverError> {
        let n_sensors = self.sensors.len();
        let mut report = AdvanceReport {
            sensor_max: vec![f64::NEG_INFINITY; n_sensors],
            sensor_mean: vec![0.0; n_sensors],
            internal_loads: vec![[0.0; 3]; self.scene.geometry.internals.len()],
            min_pair_distance: f64::INFINITY,
            ..Default::default()
        };
        let start = self.time;
        let l0 = self.spacing();
        while self.time < t_end {
            let remaining = t_end - self.time;
            if remaining <= 1e-12 * t_end.abs().max(1.0) {
                break;
            }
            if self.substeps_total.is_multiple_of(SORT_INTERVAL) {
                self.sort_fluid_by_cell();
            }
            let dt_limit = self.stable_dt();
            let pieces = (remaining / dt_limit).ceil().max(1.0);
            let mut dt = remaining / pieces;
            let last_piece = pieces <= 1.0;
            let mut attempt = 0;
            let result = loop {
                match self.substep(dt, motion) {
                    Ok(r) => break r,
                    Err(SubstepFailure::TooFar(courant)) => {
                        attempt += 1;
                        if attempt > 6 || dt < 1e-9 {
                            return Err(SolverError::CourantExceeded {
                                courant,
                                limit: self.settings.courant,
                                time: self.time,
                            });
                        }
                        dt *= 0.5;
                    }
                    Err(SubstepFailure::Fatal(e)) => return Err(e),
                }
            };
            if dt < self.min_dt() {
                return Err(SolverError::TimeStepCollapsed {
                    dt,
                    time: self.time,
                });
            }
            let t_new = if last_piece && attempt == 0 {
                t_end
            } else {
                self.time + dt
            };
            let kin = motion.kinematics(t_new);
            self.particles.position = result.position;
            self.particles.velocity = result.velocity;
            self.particles.pressure = result.pressure;
            self.density_number = result.density_number;
            self.ppe_multigrid = result.ppe_multigrid;
            self.time = t_new;
            self.kinematics = kin;
            self.substeps_total += 1;
            report.substeps += 1;
            report.ppe_iterations += result.iterations;
            report.ppe_residual = report.ppe_residual.max(result.residual);
            report.max_courant = report.max_courant.max(result.courant);
            report.min_pair_distance = report.min_pair_distance.min(result.min_pair / l0);
            report.surface_particles = result.surface;
            report.trapped_unknowns = result.trapped;
            report.wall_contacts += result.wall_contacts;
            report.force += kin.rotate_to_tank(result.force) * dt;
            report.moment += result.moment * dt;
            report.profile.add(&result.profile);
            report.energy.add(&result.energy);
            let p = self.sensor_pressures();
            for (k, pk) in p.iter().enumerate() {
                report.sensor_max[k] = report.sensor_max[k].max(*pk);
                report.sensor_mean[k] += pk * dt;
            }
            for (sum, load) in report.internal_loads.iter_mut().zip(self.internal_loads()) {
                for (s, l) in sum.iter_mut().zip(load) {
                    *s += l * dt;
                }
            }
        }
        let span = self.time - start;
        if report.substeps == 0 || span <= 0.0 {
            let p = self.sensor_pressures();
            report.sensor_max = p.clone();
            report.sensor_mean = p;
            report.min_pair_distance = self.last.min_pair_distance;
            report.force = self.last.force;
            report.moment = self.last.moment;
            report.internal_loads = self.internal_loads();
        } else {
            // A time mean never exceeds the maximum it averages; the clamp removes the rounding
            // of the weighted sum and of span against the sum of the sub-steps.
            for (m, max) in report.sensor_mean.iter_mut().zip(&report.sensor_max) {
                *m = (*m / span).min(*max);
            }
            report.force /= span;
            report.moment /= span;
            for load in report.internal_loads.iter_mut().flatten() {
                *load /= span;
            }
        }
        self.last = report;
        Ok(())
    }

    /// Sub-step limit: the Courant number (velocity relative to the tank), the acceleration
    /// limit (gravity, the tank's acceleration and its angular acceleration times its length,
    /// scaled by the Courant number against its reference value), viscosity, the compression
    /// limit of density-source schemes, and max_dt.
    pub fn stable_dt(&self) -> f64 {
        self.step_context().stable_dt()
    }

    /// The smallest sub-step an advance accepts: a thousandth of the scene's sub-step at rest.
    /// Below it the motion or the flow asks for absurd rates, and grinding through millions of
    /// sub-steps would hang the caller.
    pub fn min_dt(&self) -> f64 {
        self.step_context().min_dt()
    }

    /// Largest fluid speed relative to the tank material point at the particle.
    pub fn max_relative_speed(&self) -> f64 {
        self.step_context().max_relative_speed()
    }

    /// Stores the fluid particles in cell order (the neighbour search's cells): neighbours in
    /// space become neighbours in memory, for every pair loop and the pressure matrix.
    fn sort_fluid_by_cell(&mut self) {
        let n_f = self.particles.n_fluid;
        let order = neighbours::cell_order(
            &self.particles.position[..n_f],
            self.step_context().search_radius(),
        );
        if order.iter().enumerate().all(|(k, &o)| k == o as usize) {
            return;
        }
        self.permute_fluid(&order);
    }

    /// Puts fluid particle `order[k]` at index k, with everything stored per particle: the
    /// particles, their number densities and the kept hierarchy's map.
    fn permute_fluid(&mut self, order: &[u32]) {
        self.particles.permute_fluid(order);
        particles::permute_prefix(&mut self.density_number, order);
        if let Some(mg) = &self.ppe_multigrid {
            let mut new_index: Vec<u32> = (0..self.density_number.len() as u32).collect();
            for (k, &o) in order.iter().enumerate() {
                new_index[o as usize] = k as u32;
            }
            self.ppe_multigrid = Some(mg.renumbered(&new_index));
        }
    }

    /// Current gauge pressure of each sensor at the wall surface \[Pa\] (see [`Sensor`]).
    pub fn sensor_pressures(&self) -> Vec<f64> {
        let sc = &self.scene;
        self.sensors
            .iter()
            .map(|s| {
                s.pressure(
                    &self.particles.pressure,
                    &self.kinematics,
                    self.pivot(),
                    sc.density,
                    sc.gravity,
                )
            })
            .collect()
    }
}

/// The hydrostatic start's pressures, in 2D or 3D (z the last axis): rho g (top - z) at every
/// fluid particle and at every wall-layer particle within the dam-break column, `top` the
/// height of the fill's top row.
fn hydrostatic_start<const D: usize>(particles: &mut Particles<D>, scene: &SceneConfig, top: f64) {
    let rho_g = scene.density * scene.gravity;
    for i in 0..particles.n_active() {
        let q = if i < particles.n_fluid {
            particles.position[i]
        } else {
            particles.home(i)
        };
        let column =
            i < particles.n_fluid || scene.column_length <= 0.0 || q[0] < scene.column_length;
        particles.pressure[i] = if column {
            (rho_g * (top - q[D - 1])).max(0.0)
        } else {
            0.0
        };
    }
}

/// The liquid of fluid particles on the lattice as a rigid body in the section plane: each
/// carries `cell_mass` of it, with the inertia of its own dx x dz cell about its centre.
fn lattice_fluid(fluid: &[Vec2], lay: &ParticleLayout, cell_mass: f64) -> CarriedFluid {
    let n = fluid.len().max(1) as f64;
    let centroid = fluid.iter().sum::<Vec2>() / n;
    let spread: f64 = fluid.iter().map(|q| (q - centroid).norm_squared()).sum();
    let own = (lay.dx * lay.dx + lay.dz * lay.dz) / 12.0;
    CarriedFluid {
        mass: cell_mass * fluid.len() as f64,
        centroid,
        inertia: cell_mass * (spread + own * fluid.len() as f64),
    }
}

/// Refuses a scene the particles cannot represent or settings outside their ranges.
fn validate(
    scene: &SceneConfig,
    filled: &ParticleScene,
    settings: &SolverSettings,
) -> Result<(), SceneError> {
    filled.validate()?;
    validate_settings(settings)?;
    if let Some(Ok(outline)) = scene.outline() {
        let radius = settings.scheme.kernel_radius;
        if let Some((k, what, least)) =
            crate::mps::section::thinnest_feature(scene, &outline, settings.spacing, radius)
        {
            return Err(SceneError {
                parameter: format!("tank.internals (item {k})"),
                message: format!(
                    "its {what} is below the {least} m that particles at particle.spacing = {} \
                     with a kernel of {radius} spacings represent: lower the spacing or widen it",
                    settings.spacing
                ),
            });
        }
    }
    Ok(())
}

fn validate_settings(s: &SolverSettings) -> Result<(), SceneError> {
    let bad = |p: &str, m: String| {
        Err(SceneError {
            parameter: p.into(),
            message: m,
        })
    };
    if !(s.courant.is_finite() && s.courant > 0.0 && s.courant <= 2.0) {
        return bad(
            "solver.courant",
            format!("must be in (0, 2], got {}", s.courant),
        );
    }
    if !(s.max_dt.is_finite() && s.max_dt > 0.0) {
        return bad("solver.max_dt", format!("must be > 0, got {}", s.max_dt));
    }
    if !(s.ppe_tolerance > 0.0 && s.ppe_tolerance < 1.0) {
        return bad(
            "solver.ppe_tolerance",
            format!("must be in (0, 1), got {}", s.ppe_tolerance),
        );
    }
    if let Some(c) = s.scheme.sound_speed
        && !(c.is_finite() && c >= 1.0)
    {
        return bad(
            "solver.sound_speed",
            format!("must be at least 1 m/s (0 = water's own compressibility), got {c}"),
        );
    }
    if let Some(c) = s.scheme.pair_collision
        && !(c.onset > 0.5 && c.onset <= 1.0)
    {
        return bad(
            "solver.pair_collision",
            format!(
                "onset must be in (0.5, 1] spacings (0 = the scheme's own, -1 = none): below \
                 half a spacing the weight is undefined, above one it acts on the lattice's own \
                 pairs; got {}",
                c.onset
            ),
        );
    }
    if let Relaxation::TimeConstant(tau) = s.scheme.relaxation()
        && !(tau.is_finite() && tau > 0.0)
    {
        return bad(
            "solver.density_feedback_time",
            format!("must be a positive time in s (0 = the scheme's own), got {tau}"),
        );
    }
    let (lo, hi) = scheme::KERNEL_RADIUS_RANGE;
    let radius = s.scheme.kernel_radius;
    if !(radius >= lo && radius <= hi) {
        return bad(
            "solver.kernel_radius",
            format!(
                "must be in [{lo}, {hi}] spacings (0 = the scheme's own, {}): the wall's \
                 dummy layers reach that far; got {radius}",
                SchemeOptions::standard().kernel_radius
            ),
        );
    }
    if s.ppe_max_iterations == 0 {
        return bad("solver.ppe_max_iterations", "must be > 0".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::kinematics::Harmonic;
    use crate::mps::kinematics::TankPose;

    #[test]
    fn sorting_by_cell_only_relabels_the_particles() {
        let scene = SceneConfig::default();
        let l0 = 0.02;
        let settings = SolverSettings {
            spacing: l0,
            ..Default::default()
        };
        let mut s = Solver::new(scene, settings).unwrap();
        let sway = Harmonic {
            amplitude: TankPose::new(0.03, 0.0, 0.0),
            omega: 6.0,
            ramp: 0.2,
        };
        s.advance_to(0.5, &sway).unwrap();
        // Scramble the order so that the sort has work to do.
        let n_f = s.particles.n_fluid;
        let reversed: Vec<u32> = (0..n_f as u32).rev().collect();
        let mut before = s.clone();
        before.permute_fluid(&reversed);
        let mut after = before.clone();
        after.sort_fluid_by_cell();
        let by_id = |s: &Solver| {
            let p = &s.particles;
            let mut v: Vec<(u32, [u64; 5], u64)> = (0..p.len())
                .map(|i| {
                    let d = s.density_number.get(i).map_or(0, |d| d.to_bits());
                    (
                        p.id[i],
                        [
                            p.position[i].x.to_bits(),
                            p.position[i].y.to_bits(),
                            p.velocity[i].x.to_bits(),
                            p.velocity[i].y.to_bits(),
                            p.pressure[i].to_bits(),
                        ],
                        d,
                    )
                })
                .collect();
            v.sort();
            v
        };
        assert_eq!(by_id(&before), by_id(&after));
        assert_ne!(
            before.particles.id, after.particles.id,
            "the sort moved nothing"
        );
        // Cell order: consecutive fluid particles are mostly close in space.
        let p = &after.particles;
        let near = (1..n_f)
            .filter(|&k| (p.position[k] - p.position[k - 1]).norm() < 3.0 * l0)
            .count();
        assert!(
            near as f64 > 0.8 * n_f as f64,
            "{near} of {n_f} close to their predecessor"
        );
        // The kept hierarchy follows its particles.
        // Particle ids of the unknowns the kept hierarchy was built on.
        let kept_ids = |s: &Solver| -> Vec<u32> {
            let kept = s.ppe_multigrid.as_ref().expect("a kept hierarchy");
            let of = &kept.source().particle_of;
            of.iter().map(|&i| s.particles.id[i as usize]).collect()
        };
        s.advance_to(0.52, &sway).unwrap();
        let ids_before = kept_ids(&s);
        s.sort_fluid_by_cell();
        assert_eq!(ids_before, kept_ids(&s));
        // And the run goes on.
        s.advance_to(0.6, &sway).unwrap();
    }
}
