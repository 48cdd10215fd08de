//! One MPS sub-step (Koshizuka & Oka 1996, with the options of
//! [`SchemeOptions`](super::SchemeOptions)), phase by phase:
//! 1. neighbour lists at the start positions, with a skin so they hold for the whole sub-step;
//! 2. explicit prediction u* = u + dt (nu lap u + g), r* = r + dt u*; walls placed at t + dt from
//!    the exact tank kinematics; the collision guard;
//! 3. particle number density and free-surface detection;
//! 4. the pressure Poisson equation: assembly, source, preconditioned CG solve;
//! 5. pressure-gradient correction of velocity and position, particle shifting and the dynamic
//!    pair collision;
//! 6. the wall guard and health checks (finite values, particles inside the tank, displacement
//!    within the skin);
//! 7. the force and moment on the tank.
//!
//! A sub-step reads the solver's state and returns a `SubstepResult`; the caller commits it.

use super::Vec2;
use super::energy::{self, EnergyBudget};
use super::error::SolverError;
use super::kernel::LatticeConstants;
use super::kinematics::TankMotion;
use super::measure::escaped;
use super::neighbours::{self, NeighbourList, Pairs};
use super::operators::{self, Operators};
use super::pair_collision;
use super::particles::Particles;
use super::pressure::pcg::{self, Preconditioner};
use super::pressure::reuse::FrozenMultigrid;
use super::pressure::{self, NOT_UNKNOWN, PressureSystem};
use super::scheme::{self, Relaxation, SourceModel};
use super::solver::{Solver, SolverSettings, StepProfile};
use crate::tank::Outline;
use crate::tank::placement::{
    Kinematics, MatD, Placement, VecD, below_diagonal, down, from_section, in_section,
    moment_bivector,
};
use rayon::prelude::*;
use std::time::Instant;

/// Result of a sub-step before it is committed.
pub(super) struct SubstepResult<const D: usize = 2> {
    pub position: Vec<VecD<D>>,
    pub velocity: Vec<VecD<D>>,
    pub pressure: Vec<f64>,
    pub density_number: Vec<f64>,
    pub iterations: usize,
    pub residual: f64,
    pub courant: f64,
    pub min_pair: f64,
    pub surface: usize,
    pub trapped: usize,
    /// Fluid particles the wall guard put back inside the tank.
    pub wall_contacts: usize,
    /// Force of the fluid on the tank in this sub-step, inertial frame \[N\].
    pub force: VecD<D>,
    /// Its moment about the pivot as a skew matrix ([`moment_bivector`]) [N m].
    pub moment: MatD<D>,
    pub ppe_multigrid: Option<FrozenMultigrid>,
    pub profile: StepProfile,
    /// What each phase did to the fluid's mechanical energy.
    pub energy: EnergyBudget,
}

pub(super) enum SubstepFailure {
    /// Moved beyond the neighbour-list skin: retry with a smaller dt.
    TooFar(f64),
    Fatal(SolverError),
}

/// Times consecutive phases: each `lap` adds the time since the previous one to a field.
struct PhaseClock(Instant);

impl PhaseClock {
    fn start() -> Self {
        Self(Instant::now())
    }

    fn lap(&mut self, into: &mut f64) {
        let now = Instant::now();
        *into += (now - self.0).as_secs_f64();
        self.0 = now;
    }
}

/// The particles' predicted state, which the phases after the prediction update in place.
struct Predicted<const D: usize> {
    position: Vec<VecD<D>>,
    velocity: Vec<VecD<D>>,
    /// The viscous term's change of the fluid's kinetic energy in the prediction \[J\].
    viscous_energy: f64,
}

/// The solved pressure and what the solve reports.
struct SolvedPressure {
    pressure: Vec<f64>,
    iterations: usize,
    residual: f64,
    multigrid: Option<FrozenMultigrid>,
}

/// What the health pass found: the largest Courant number and the wall guard's contacts.
struct Health {
    courant: f64,
    wall_contacts: usize,
}

impl<const D: usize, K: Kinematics<D>> Solver<D, K> {
    /// One sub-step of the tank under `motion`.
    pub(super) fn substep(
        &self,
        dt: f64,
        motion: &dyn TankMotion<K>,
    ) -> Result<SubstepResult<D>, SubstepFailure> {
        let t_next = self.time + dt;
        let kin_next = motion.kinematics(t_next);
        if !kin_next.is_finite() {
            return Err(SubstepFailure::Fatal(SolverError::InvalidMotion {
                time: t_next,
            }));
        }
        self.step_context()
            .substep(dt, &kin_next.placement(self.pivot()))
    }

    /// What a sub-step of this solver reads.
    pub(super) fn step_context(&self) -> StepContext<'_, D> {
        let sc = &self.scene;
        StepContext {
            settings: &self.settings,
            lattice: self.lattice,
            particles: &self.particles,
            ppe_multigrid: self.ppe_multigrid.as_ref(),
            time: self.time,
            now: self.kinematics.placement(self.pivot()),
            spacing: self.spacing(),
            particle_mass: self.particle_mass(),
            density: sc.density,
            viscosity: sc.viscosity,
            gravity: sc.gravity,
            bounds: from_section(Vec2::new(sc.tank_length, sc.tank_height), sc.tank_breadth),
            outline: self.outline.as_ref(),
        }
    }
}

/// What a sub-step reads, in D dimensions (z the last axis): the particles and the kept
/// multigrid hierarchy, the scheme, where the tank is, and the scene's constants.
pub(super) struct StepContext<'a, const D: usize> {
    pub settings: &'a SolverSettings,
    pub lattice: LatticeConstants,
    pub particles: &'a Particles<D>,
    pub ppe_multigrid: Option<&'a FrozenMultigrid>,
    pub time: f64,
    /// Where the tank is at `time`.
    pub now: Placement<D>,
    /// The kernel's spacing l0 \[m\].
    pub spacing: f64,
    pub particle_mass: f64,
    pub density: f64,
    pub viscosity: f64,
    pub gravity: f64,
    /// The tank's box: its inner size along each axis, tank frame \[m\].
    pub bounds: VecD<D>,
    /// The section of a shaped tank (in 3D, the x-z plane of the extruded section).
    pub outline: Option<&'a Outline>,
}

/// The Euclidean length of a vector's components, by `hypot` (no overflow; in 2D the same
/// bits as `x.hypot(z)`).
fn magnitude<'v>(components: impl Iterator<Item = &'v f64>) -> f64 {
    components.fold(0.0, |m, c| m.hypot(*c))
}

/// The smallest accepted sub-step over the sub-step at rest (see `StepContext::min_dt`). In the
/// default scene a 20 m jump of the tank within 20 ms (peak acceleration 3e4 g) still runs, in
/// 2300 sub-steps; a 50 m one is refused.
const MIN_DT_FRACTION: f64 = 1e-3;

impl<const D: usize> StepContext<'_, D> {
    /// Sub-step limit (`Solver::stable_dt`), the accelerations read from the placement.
    pub fn stable_dt(&self) -> f64 {
        let at = &self.now;
        let accel = self.gravity
            + magnitude(at.acceleration.iter())
            + magnitude(below_diagonal(&at.spin_rate)) * self.bounds[0];
        self.dt_limit(self.max_relative_speed(), accel)
    }

    /// The smallest sub-step an advance accepts: `MIN_DT_FRACTION` of the scene's sub-step at
    /// rest (the acceleration limit alone gets there at a million g; a violent yank sooner,
    /// through the speeds it causes).
    pub fn min_dt(&self) -> f64 {
        MIN_DT_FRACTION * self.dt_limit(0.0, self.gravity)
    }

    /// The sub-step limits for a largest relative fluid speed and an acceleration.
    fn dt_limit(&self, speed: f64, accel: f64) -> f64 {
        let l0 = self.spacing;
        let u = speed.max((self.gravity * l0).sqrt());
        let mut dt = self.settings.courant * l0 / u;
        if self.viscosity > 0.0 {
            dt = dt.min(0.2 * l0 * l0 / self.viscosity);
        }
        // The bulk compresses by g dt^2 / (share l0) before its pressure holds it: with a share
        // dt / tau that is g dt tau / l0.
        if let SourceModel::Density { relaxation } = self.settings.scheme.source {
            let limit = scheme::MAX_COMPRESSION * l0 / self.gravity;
            dt = dt.min(match relaxation {
                Relaxation::PerSubStep(share) => (limit * share).sqrt(),
                Relaxation::TimeConstant(tau) => limit / tau,
            });
        }
        let scale = self.settings.courant / scheme::REFERENCE_COURANT;
        dt = dt.min(scale * scheme::ACCELERATION_DT * (l0 / accel).sqrt());
        dt.min(self.settings.max_dt)
    }

    /// Largest fluid speed relative to the tank material point at the particle.
    pub fn max_relative_speed(&self) -> f64 {
        let p = self.particles;
        p.position[..p.n_fluid]
            .par_iter()
            .zip(&p.velocity[..p.n_fluid])
            .map(|(x, u)| (u - self.now.velocity_at_inertial(*x)).norm())
            .reduce(|| 0.0, f64::max)
    }

    /// One sub-step of `dt` with the tank where `at_next` puts it at its end.
    pub(super) fn substep(
        &self,
        dt: f64,
        at_next: &Placement<D>,
    ) -> Result<SubstepResult<D>, SubstepFailure> {
        let (mut profile, mut clock) = (StepProfile::default(), PhaseClock::start());
        let n_a = self.particles.n_active();
        let list = neighbours::build(&self.particles.position, n_a, self.search_radius());
        clock.lap(&mut profile.search);

        let n_f = self.particles.n_fluid;
        let (mass, g) = (self.particle_mass, self.gravity);
        let fluid_energy =
            |s: &Predicted<D>| energy::mechanical(mass, g, &s.position[..n_f], &s.velocity[..n_f]);
        let mut budget = EnergyBudget::default();
        let start_energy = {
            let p = &self.particles;
            energy::mechanical(mass, g, &p.position[..n_f], &p.velocity[..n_f])
        };
        let mut state = self.predict(&list, dt, at_next);
        let mut last_energy = fluid_energy(&state);
        budget.viscosity = state.viscous_energy;
        // Gravity's part of the prediction; the pressure correction's is added to it below.
        budget.pressure = last_energy - start_energy - state.viscous_energy;
        // Each phase's change of the fluid's energy, from the last phase's.
        let mut phase = |s: &Predicted<D>| {
            let e = fluid_energy(s);
            let change = e - last_energy;
            last_energy = e;
            change
        };
        let min_pair = self.collision_guard(&list, &mut state, dt);
        budget.collision_guard = phase(&state);
        clock.lap(&mut profile.predict);

        let pairs = Pairs::build(&state.position, &list, self.lattice.re);
        let ops = Operators {
            pairs: &pairs,
            lattice: self.lattice,
            n_pressure: n_a,
        };
        let density_number: Vec<f64> = (0..n_a)
            .into_par_iter()
            .map(|i| ops.number_density(i))
            .collect();
        let l0 = self.spacing;
        let surface: Vec<bool> = (0..n_a)
            .into_par_iter()
            .map(|i| ops.is_surface(i, density_number[i], l0))
            .collect();
        let n_surface = surface.iter().filter(|s| **s).count();
        clock.lap(&mut profile.density);

        let alpha_over_dt2 = self.compressibility() / (dt * dt);
        let system = pressure::assemble(&ops, &surface, self.density, alpha_over_dt2);
        clock.lap(&mut profile.assembly);
        let (rhs, start) = self.pressure_equation(&ops, &system, &density_number, &state, dt);
        clock.lap(&mut profile.density);
        let solved = self
            .solve_pressure(&system, &rhs, start)
            .map_err(SubstepFailure::Fatal)?;
        clock.lap(&mut profile.solve);

        let shift = self.shifts(&ops, &list, &surface, &state, dt, at_next);
        self.correct(&ops, &solved.pressure, &mut state, dt);
        budget.pressure += phase(&state);
        for (x, s) in state.position.iter_mut().zip(&shift) {
            *x += s;
        }
        budget.shifting = phase(&state);
        if let Some(options) = self.settings.scheme.pair_collision {
            self.pair_collision(options, &list, &mut state, dt);
        }
        budget.pair_collision = phase(&state);
        if !shift.is_empty() {
            self.carry_velocity_with_shift(&ops, &shift, &mut state);
        }
        budget.shifting += phase(&state);

        let health = self.guard_and_check(&mut state, &solved.pressure, dt, at_next)?;
        budget.wall_guard = phase(&state);
        let (force, moment) = self.loads_on_tank(&state, dt, at_next);
        clock.lap(&mut profile.correction);
        Ok(SubstepResult {
            position: state.position,
            velocity: state.velocity,
            pressure: solved.pressure,
            density_number,
            iterations: solved.iterations,
            residual: solved.residual,
            courant: health.courant,
            min_pair: if min_pair.is_finite() { min_pair } else { l0 },
            surface: n_surface,
            trapped: system.trapped,
            wall_contacts: health.wall_contacts,
            force,
            moment,
            ppe_multigrid: solved.multigrid,
            profile,
            energy: budget,
        })
    }

    /// Radius of the neighbour lists (and side of the search cells): re plus the skin.
    pub(super) fn search_radius(&self) -> f64 {
        self.lattice.re + self.settings.skin() * self.spacing
    }

    /// The compressibility the pressure equation carries \[1/Pa\].
    fn compressibility(&self) -> f64 {
        self.settings.scheme.effective_compressibility(self.density)
    }

    /// Explicit prediction of the fluid's velocity (viscosity and gravity) at the start
    /// positions and of its positions; walls and dummies placed where the tank puts them at
    /// the sub-step's end.
    fn predict(&self, list: &NeighbourList, dt: f64, at_next: &Placement<D>) -> Predicted<D> {
        let p = &self.particles;
        let (n_f, n) = (p.n_fluid, p.len());
        let gravity = down(self.gravity);
        let nu = self.viscosity;
        let mass = self.particle_mass;
        let (velocity, viscous): (Vec<VecD<D>>, Vec<f64>) = (0..n)
            .into_par_iter()
            .map(|i| {
                if i < n_f {
                    let visc = if nu > 0.0 {
                        operators::laplacian_vector_from_list(
                            &self.lattice,
                            list,
                            &p.position,
                            i,
                            &p.velocity,
                        ) * nu
                    } else {
                        VecD::<D>::zeros()
                    };
                    let u = p.velocity[i];
                    let viscous = (u + visc * dt).norm_squared() - u.norm_squared();
                    (u + (visc + gravity) * dt, viscous)
                } else {
                    (at_next.velocity_of(p.home(i)), 0.0)
                }
            })
            .unzip();
        let position: Vec<VecD<D>> = (0..n)
            .into_par_iter()
            .map(|i| {
                if i < n_f {
                    p.position[i] + velocity[i] * dt
                } else {
                    at_next.to_inertial(p.home(i))
                }
            })
            .collect();
        Predicted {
            position,
            velocity,
            viscous_energy: 0.5 * mass * viscous.iter().sum::<f64>(),
        }
    }

    /// The collision guard on the predicted state (Koshizuka, Shibata & Murotani 2018): pairs
    /// closer than [`scheme::collision::DISTANCE`] l0 that approach exchange an inelastic
    /// impulse, every pair read from the same state (deterministic). Returns the smallest fluid
    /// pair distance.
    fn collision_guard(&self, list: &NeighbourList, state: &mut Predicted<D>, dt: f64) -> f64 {
        let n_f = self.particles.n_fluid;
        let col_dist = scheme::collision::DISTANCE * self.spacing;
        let e = scheme::collision::RESTITUTION;
        let (position, velocity) = (&state.position, &state.velocity);
        let guard: Vec<(VecD<D>, f64)> = (0..n_f)
            .into_par_iter()
            .map(|i| {
                let (xi, ui) = (position[i], velocity[i]);
                let mut du = VecD::<D>::zeros();
                let mut min_r = f64::INFINITY;
                for &j in list.of(i) {
                    let j = j as usize;
                    let r_ij = position[j] - xi;
                    let r = r_ij.norm();
                    if j < n_f {
                        min_r = min_r.min(r);
                    }
                    if r < col_dist && r > 0.0 {
                        let nrm = r_ij / r;
                        let approach = (ui - velocity[j]).dot(&nrm);
                        if approach > 0.0 {
                            let share = if j < n_f { 0.5 } else { 1.0 };
                            du -= nrm * ((1.0 + e) * share * approach);
                        }
                    }
                }
                (du, min_r)
            })
            .collect();
        let mut min_pair = f64::INFINITY;
        for (i, (du, min_r)) in guard.iter().enumerate() {
            state.velocity[i] += du;
            state.position[i] += du * dt;
            min_pair = min_pair.min(*min_r);
        }
        min_pair
    }

    /// The right-hand side of the pressure equation per unknown, and its start value (the
    /// last pressure): the scheme's source plus the compressible continuity equation's memory
    /// (alpha / dt^2) p_old.
    fn pressure_equation(
        &self,
        ops: &Operators<D>,
        system: &PressureSystem,
        density_number: &[f64],
        state: &Predicted<D>,
        dt: f64,
    ) -> (Vec<f64>, Vec<f64>) {
        let p = &self.particles;
        let opts = &self.settings.scheme;
        let n_f = p.n_fluid;
        let n0 = self.lattice.n0;
        let alpha = self.compressibility();
        let alpha_over_dt2 = alpha / (dt * dt);
        let kappa_alpha = self.lattice.compression_response * alpha;
        let compressed = opts.density_follows_compression;
        let share = opts.relaxation().per_sub_step(dt);
        let source = |i: usize| -> f64 {
            // A compressible fluid under pressure p is denser by alpha p, which the lattice
            // sum reads as kappa alpha p (`compression_response`): the density feedback
            // corrects the departure from that, not from n0 (else it reads the compression of
            // the deep fluid as an error and over-pressures it). A wall particle's
            // neighbourhood is partly rigid wall, so its number density rises only by its
            // fluid neighbours' share of that (with `density_follows_compression`).
            let compression = if compressed && i >= n_f && density_number[i] > 0.0 {
                kappa_alpha * ops.fluid_number_density(i, n_f) / density_number[i]
            } else {
                kappa_alpha
            };
            let deviation = (density_number[i] - n0) / n0 - compression * p.pressure[i];
            let feedback = share * deviation / (dt * dt);
            match opts.source {
                SourceModel::Density { .. } => feedback,
                SourceModel::Mixed { .. } => -ops.divergence(i, &state.velocity) / dt + feedback,
            }
        };
        let rhs: Vec<f64> = system
            .particle_of
            .par_iter()
            .map(|&i| source(i as usize) + alpha_over_dt2 * p.pressure[i as usize])
            .collect();
        let start: Vec<f64> = system
            .particle_of
            .iter()
            .map(|&i| p.pressure[i as usize])
            .collect();
        (rhs, start)
    }

    /// Solves the pressure equation from `x` and returns every particle's pressure, negative
    /// values clamped to zero (the usual choice: no tension in the liquid).
    fn solve_pressure(
        &self,
        system: &PressureSystem,
        rhs: &[f64],
        mut x: Vec<f64>,
    ) -> Result<SolvedPressure, SolverError> {
        let (tolerance, max_it) = (
            self.settings.ppe_tolerance,
            self.settings.ppe_max_iterations,
        );
        // Auto: the kept multigrid in 2D, Jacobi in 3D (`Preconditioner::Auto`).
        let kind = match self.settings.preconditioner {
            Preconditioner::Auto if D == 3 => Preconditioner::Jacobi,
            kind => kind,
        };
        let multigrid = matches!(kind, Preconditioner::Multigrid | Preconditioner::Auto);
        let n_a = self.particles.n_active();
        let (solve, kept) = if multigrid {
            let kept = self.ppe_multigrid.filter(|m| !m.is_stale(n_a));
            let (solve, mg) =
                FrozenMultigrid::solve_building_next(kept, system, rhs, &mut x, tolerance, max_it);
            (solve, Some(mg))
        } else {
            let solve = pcg::solve(&system.matrix, rhs, &mut x, tolerance, max_it, kind);
            (solve, None)
        };
        if !solve.converged {
            return Err(SolverError::PressureNotConverged {
                iterations: solve.iterations,
                relative_residual: solve.relative_residual,
                time: self.time,
            });
        }
        let pressure: Vec<f64> = (0..self.particles.len())
            .map(|i| {
                if i < n_a && system.unknown_of[i] != NOT_UNKNOWN {
                    x[system.unknown_of[i] as usize].max(0.0)
                } else {
                    0.0
                }
            })
            .collect();
        Ok(SolvedPressure {
            pressure,
            iterations: solve.iterations,
            residual: solve.relative_residual,
            multigrid: kept,
        })
    }

    /// Particle shifting (Lind et al. 2012 in MPS form, velocity-scaled after Skillen et al.
    /// 2013): interior particles move down the gradient of particle concentration; particles
    /// at or next to the surface do not. Empty when the scheme does not shift.
    fn shifts(
        &self,
        ops: &Operators<D>,
        list: &NeighbourList,
        surface: &[bool],
        state: &Predicted<D>,
        dt: f64,
        at_next: &Placement<D>,
    ) -> Vec<VecD<D>> {
        let opts = &self.settings.scheme;
        if opts.shifting <= 0.0 {
            return Vec::new();
        }
        let (n_f, n_a) = (self.particles.n_fluid, self.particles.n_active());
        let (l0, n0) = (self.spacing, self.lattice.n0);
        (0..n_f)
            .into_par_iter()
            .map(|i| {
                if surface[i]
                    || list
                        .of(i)
                        .iter()
                        .any(|&j| (j as usize) < n_a && surface[j as usize])
                {
                    return VecD::<D>::zeros();
                }
                let mut g = VecD::<D>::zeros();
                for (_, r_ij, r, w) in ops.pairs(i) {
                    g += r_ij * (w / (r * r));
                }
                // The diffusion coefficient scales with the distance the particle travels in
                // the step, so slow flows are hardly shifted; capped so that a fast flow's
                // shift stays within the neighbour-list skin.
                let u_rel = state.velocity[i] - at_next.velocity_at_inertial(state.position[i]);
                let coef = (opts.shifting * l0 * u_rel.norm() * dt)
                    .min(scheme::SHIFTING_MAX_DIFFUSION * l0 * l0);
                let d = g * (-(D as f64) / n0 * coef);
                let cap = 0.1 * l0;
                if d.norm() > cap {
                    d * (cap / d.norm())
                } else {
                    d
                }
            })
            .collect()
    }

    /// The pressure-gradient correction of the fluid's velocity and position.
    /// With `density_follows_compression` a particle compressed by e = alpha p is denser by
    /// (1 + e) and the kernel-sum gradient reads (1 + kappa e) times the true one: both divided
    /// out.
    fn correct(&self, ops: &Operators<D>, pressure: &[f64], state: &mut Predicted<D>, dt: f64) {
        let n_f = self.particles.n_fluid;
        let compressed = self.settings.scheme.density_follows_compression;
        let (alpha, response) = (self.compressibility(), self.lattice.compression_response);
        let density = self.density;
        let correction: Vec<VecD<D>> = (0..n_f)
            .into_par_iter()
            .map(|i| {
                let scale = if compressed {
                    let e = alpha * pressure[i];
                    1.0 / ((1.0 + e) * (1.0 + response * e))
                } else {
                    1.0
                };
                ops.pressure_gradient(i, pressure) * (-dt * scale / density)
            })
            .collect();
        for (i, c) in correction.iter().enumerate() {
            state.velocity[i] += c;
            state.position[i] += c * dt;
        }
    }

    /// Close pairs that still approach after the correction share their approach (Jandaghian
    /// et al. 2021; every pair read from the same state: deterministic).
    fn pair_collision(
        &self,
        options: scheme::PairCollision,
        list: &NeighbourList,
        state: &mut Predicted<D>,
        dt: f64,
    ) {
        let dv = pair_collision::velocity_changes(
            options,
            self.spacing,
            list,
            &state.position,
            &state.velocity,
            self.particles.n_fluid,
        );
        let moving = state.velocity.iter_mut().zip(state.position.iter_mut());
        for ((u, x), d) in moving.zip(&dv) {
            *u += d;
            *x += d * dt;
        }
    }

    /// A shifted particle carries the velocity of the place it moved to, not of the place it
    /// left: u += (dr . grad) u, to first order (Lind et al. 2012, who correct every
    /// hydrodynamic variable after the shift; MPS gradient model).
    fn carry_velocity_with_shift(
        &self,
        ops: &Operators<D>,
        shift: &[VecD<D>],
        state: &mut Predicted<D>,
    ) {
        let (n_f, n0) = (self.particles.n_fluid, self.lattice.n0);
        let velocity = &state.velocity;
        let du: Vec<VecD<D>> = (0..n_f)
            .into_par_iter()
            .map(|i| {
                let d = shift[i];
                if d == VecD::<D>::zeros() {
                    return d;
                }
                let mut acc = VecD::<D>::zeros();
                for (j, r_ij, r, w) in ops.pairs(i) {
                    acc += (velocity[j] - velocity[i]) * (w / (r * r) * r_ij.dot(&d));
                }
                acc * (D as f64 / n0)
            })
            .collect();
        for (u, d) in state.velocity.iter_mut().zip(&du) {
            *u += d;
        }
    }

    /// One pass over the fluid: how far each particle moved relative to the tank, the wall
    /// guard, and the health checks. The wall guard: at an impact the pressure may not stop a
    /// particle within one sub-step; one that crossed a wall surface in an allowed move is put
    /// back on it and its velocity into the wall (relative to the tank) reflected with the
    /// collision guard's restitution. It is the tank pushing the fluid, so the force includes
    /// it; the count is reported.
    fn guard_and_check(
        &self,
        state: &mut Predicted<D>,
        pressure: &[f64],
        dt: f64,
        at_next: &Placement<D>,
    ) -> Result<Health, SubstepFailure> {
        let p = &self.particles;
        let (n_f, l0) = (p.n_fluid, self.spacing);
        let t_next = self.time + dt;
        let e = scheme::collision::RESTITUTION;
        let at_now = &self.now;
        let (skin_move, l_half) = (0.5 * self.settings.skin() * l0, 0.5 * l0);
        let (bounds, outline) = (self.bounds, self.outline);
        let walls = (bounds, skin_move);
        let checks: Vec<(f64, bool, f64, Option<SolverError>)> = state.position[..n_f]
            .par_iter_mut()
            .zip(state.velocity[..n_f].par_iter_mut())
            .enumerate()
            .map(|(i, (x, u))| {
                let moved = (at_next.to_tank(*x) - at_now.to_tank(p.position[i])).norm();
                let contact = keep_inside(at_next, walls, e, x, u);
                let non_finite = |quantity| {
                    Some(SolverError::NonFinite {
                        quantity,
                        particle: p.id[i] as usize,
                        time: t_next,
                    })
                };
                if !x.iter().all(|v| v.is_finite()) {
                    return (moved, contact, 0.0, non_finite("position"));
                }
                if !u.iter().all(|v| v.is_finite()) {
                    return (moved, contact, 0.0, non_finite("velocity"));
                }
                if !pressure[i].is_finite() {
                    return (moved, contact, 0.0, non_finite("pressure"));
                }
                let q_new = at_next.to_tank(*x);
                let outside = (0..D).any(|a| q_new[a] < -l_half || q_new[a] > bounds[a] + l_half)
                    || outline.is_some_and(|o| escaped(o, in_section(q_new), 3.0 * l_half));
                let err = outside.then(|| SolverError::ParticleEscaped {
                    particle: p.id[i] as usize,
                    tank_x: q_new[0],
                    tank_z: q_new[D - 1],
                    time: t_next,
                });
                let u_rel = (*u - at_next.velocity_at_inertial(*x)).norm();
                (moved, contact, u_rel * dt / l0, err)
            })
            .collect();
        // A sub-step that moved a particle further than the neighbour-list skin allows is
        // retried shorter before anything else is judged: a shorter step may avoid what went
        // wrong. (Non-finite moves are reported below as such.)
        let max_move = checks
            .iter()
            .map(|c| c.0)
            .filter(|m| m.is_finite())
            .fold(0.0, f64::max);
        if max_move > skin_move {
            return Err(SubstepFailure::TooFar(max_move / l0));
        }
        let mut health = Health {
            courant: 0.0,
            wall_contacts: 0,
        };
        for (_, contact, c, err) in checks {
            if let Some(e) = err {
                return Err(SubstepFailure::Fatal(e));
            }
            health.wall_contacts += usize::from(contact);
            health.courant = health.courant.max(c);
        }
        Ok(health)
    }

    /// Force and moment of the fluid on the tank (inertial frame, moment about the pivot) from
    /// the fluid's momentum balance: the tank and gravity are the only external forces on the
    /// fluid, so F_tank = -sum m (du/dt - g). Exact in the mean whatever the pressure noise
    /// (Newton's third law), unlike a pressure integral.
    fn loads_on_tank(
        &self,
        state: &Predicted<D>,
        dt: f64,
        at_next: &Placement<D>,
    ) -> (VecD<D>, MatD<D>) {
        let p = &self.particles;
        let gravity = down(self.gravity);
        let mass = self.particle_mass;
        let centre = at_next.origin + at_next.pivot;
        let (f, m) = (0..p.n_fluid)
            .map(|i| {
                let fi = ((state.velocity[i] - p.velocity[i]) / dt - gravity) * mass;
                (fi, moment_bivector(state.position[i] - centre, fi))
            })
            .fold(
                (VecD::<D>::zeros(), MatD::<D>::zeros()),
                |(fa, ma), (fi, mi)| (fa + fi, ma + mi),
            );
        (-f, -m)
    }
}

/// Puts a fluid particle that lies beyond a wall surface of the tank (`bounds` = length,
/// height in the tank frame), by no more than `band`, back onto it and reflects its velocity
/// into that wall, relative to the wall, with restitution `e`. Returns whether it did. One
/// further out has gone through the wall layer: that is left for the escape check to report,
/// not hidden.
pub(super) fn keep_inside<const D: usize>(
    at: &Placement<D>,
    (bounds, band): (VecD<D>, f64),
    e: f64,
    x: &mut VecD<D>,
    u: &mut VecD<D>,
) -> bool {
    let q = at.to_tank(*x);
    let inside = q.sup(&VecD::<D>::zeros()).inf(&bounds);
    if inside == q || (inside - q).amax() > band {
        return false;
    }
    let wall = at.velocity_of(inside);
    let mut rel = at.rotate_to_tank(*u - wall);
    for axis in 0..D {
        if q[axis] < 0.0 {
            rel[axis] = rel[axis].max(-e * rel[axis]);
        } else if q[axis] > bounds[axis] {
            rel[axis] = rel[axis].min(-e * rel[axis]);
        }
    }
    *x = at.to_inertial(inside);
    *u = wall + at.rotate_to_inertial(rel);
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::kinematics::{TankKinematics, TankPose};
    use crate::tank::six_dof::{SixDofKinematics, SixDofPose};

    #[test]
    fn the_wall_guard_puts_a_particle_back_on_the_wall_it_crossed() {
        // A tank rolled by 0.3 rad, moving and spinning, 1 m x 0.5 m, pivot at its bottom centre.
        let kin = TankKinematics {
            pose: TankPose::new(0.2, -0.1, 0.3),
            velocity: TankPose::new(0.5, 0.2, 0.4),
            acceleration: TankPose::ZERO,
        };
        let (pivot, e) = (Vec2::new(0.5, 0.0), 0.2);
        let walls = (Vec2::new(1.0, 0.5), 0.01);
        // Tank-frame velocity relative to the wall (at the point the particle is put back on):
        // into the right wall and the roof.
        let rel_in = Vec2::new(2.0, 0.7);
        let q_out = Vec2::new(1.004, 0.502);
        let mut x = kin.to_inertial(q_out, pivot);
        let mut u = kin.velocity_of(Vec2::new(1.0, 0.5), pivot) + kin.rotate_to_inertial(rel_in);
        assert!(keep_inside(&kin.placement(pivot), walls, e, &mut x, &mut u));
        let q = kin.to_tank(x, pivot);
        assert!((q - Vec2::new(1.0, 0.5)).norm() < 1e-12, "{q:?}");
        let rel = kin.rotate_to_tank(u - kin.velocity_of(q, pivot));
        assert!(
            (rel - Vec2::new(-e * 2.0, -e * 0.7)).norm() < 1e-12,
            "{rel:?}"
        );
        // Crossed the left wall but already moving away from it: placed back, velocity kept.
        let q_out = Vec2::new(-0.003, 0.2);
        let rel_away = Vec2::new(0.3, -0.1);
        let mut x = kin.to_inertial(q_out, pivot);
        let mut u = kin.velocity_of(Vec2::new(0.0, 0.2), pivot) + kin.rotate_to_inertial(rel_away);
        assert!(keep_inside(&kin.placement(pivot), walls, e, &mut x, &mut u));
        let q = kin.to_tank(x, pivot);
        assert!((q - Vec2::new(0.0, 0.2)).norm() < 1e-12, "{q:?}");
        let rel = kin.rotate_to_tank(u - kin.velocity_of(q, pivot));
        assert!((rel - rel_away).norm() < 1e-12, "{rel:?}");
        // Left alone, bit for bit: a particle through the wall layer (further than the band; the
        // escape check reports it, the guard does not hide it) and one inside.
        for q in [Vec2::new(1.02, 0.2), Vec2::new(0.3, 0.1)] {
            let (x0, u0) = (kin.to_inertial(q, pivot), Vec2::new(1.0, -2.0));
            let (mut x, mut u) = (x0, u0);
            assert!(!keep_inside(
                &kin.placement(pivot),
                walls,
                e,
                &mut x,
                &mut u
            ));
            assert_eq!((x, u), (x0, u0));
        }
    }

    #[test]
    fn the_wall_guard_works_on_every_face_of_a_box() {
        // A 1 m x 0.4 m x 0.5 m box rolled, pitched and yawed, moving and spinning.
        let kin = SixDofKinematics {
            pose: SixDofPose::new([0.2, -0.1, 0.05, 0.2, -0.15, 0.3]),
            velocity: SixDofPose::new([0.5, 0.2, -0.1, 0.4, 0.3, -0.2]),
            acceleration: SixDofPose::ZERO,
        };
        let at = kin.placement(VecD::<3>::new(0.5, 0.2, 0.0));
        let (bounds, e) = (VecD::<3>::new(1.0, 0.4, 0.5), 0.2);
        // Beyond the far breadth face and the floor, moving into both.
        let q_out = VecD::<3>::new(0.3, 0.403, -0.002);
        let on_wall = VecD::<3>::new(0.3, 0.4, 0.0);
        let rel_in = VecD::<3>::new(0.1, 1.5, -0.8);
        let mut x = at.to_inertial(q_out);
        let mut u = at.velocity_of(on_wall) + at.rotate_to_inertial(rel_in);
        assert!(keep_inside(&at, (bounds, 0.01), e, &mut x, &mut u));
        assert!((at.to_tank(x) - on_wall).norm() < 1e-12);
        let rel = at.rotate_to_tank(u - at.velocity_of(on_wall));
        let reflected = VecD::<3>::new(0.1, -e * 1.5, e * 0.8);
        assert!((rel - reflected).norm() < 1e-12, "{rel:?}");
    }
}
