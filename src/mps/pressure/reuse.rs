//! A multigrid hierarchy kept across sub-steps (a "frozen" preconditioner).
//!
//! Particles move at most a fraction of a spacing per sub-step, so the PPE of the next sub-steps
//! differs little from the one a hierarchy was built on, and building it costs as much as
//! solving with it. The hierarchy is kept and mapped onto each new system through particle
//! numbers: an unknown whose particle was an unknown at build time uses the cycle, one that was
//! not (it was on the surface) falls back to Jacobi. With S the selection of mapped unknowns and
//! E of the others, M^-1 = S^T B S + E^T D^-1 E with B the SPD V-cycle, which is SPD, so the
//! PCG stays a PCG and the answer is as accurate as before; only the iteration count can grow.
//! It is rebuilt after `MAX_USES` solves or as soon as a solve needs clearly more iterations
//! than the first one did. In a run the solver builds the next one on another worker during
//! every `BUILD_EVERY`-th solve (`solve_building_next`), so a solve uses a hierarchy one to
//! `BUILD_EVERY` sub-steps old.
//!
//! The rebuild schedule depends only on the solver's state, and the hierarchy is a
//! deterministic function of the matrix it was built from, which the state keeps: a restored
//! state therefore continues bit for bit.

use super::amg::{Amg, AmgWork};
use super::pcg::{self, SolveReport, TeamPreconditioner};
use super::team::{Member, SharedVec};
use super::{NOT_UNKNOWN, PressureSystem};
use sprs::CsMat;
use std::sync::Arc;

/// Solves with one hierarchy at most (chosen on the dam break, `scripts/bench`).
pub const MAX_USES: u32 = 10;
/// `solve_building_next` builds the next hierarchy during every BUILD_EVERY-th solve with one.
/// A build costs about as much as a solve, and a solve that waits for it is bounded by it;
/// building more rarely saves builds but lets the hierarchy age (docs/performance.md).
pub const BUILD_EVERY: u32 = 3;
/// Fewest unknowns per member of a solve's team (`super::team`); smaller systems are solved
/// on the calling thread: a member's pass over this many rows takes some twenty times a
/// barrier.
const TEAM_MIN_ROWS: usize = 1500;
/// Rebuild once a solve needs more than GROWTH x the first solve's iterations + SLACK.
const GROWTH: f64 = 1.5;
const SLACK: usize = 2;

/// Members of the team that solves a system of `n` unknowns with at most `threads` threads.
fn team_size(n: usize, threads: usize) -> usize {
    threads.min(n / TEAM_MIN_ROWS).max(1)
}

/// What a hierarchy was built from; enough to rebuild it exactly.
#[derive(Clone, Debug, PartialEq)]
pub struct Source {
    pub matrix: CsMat<f64>,
    /// Particle of each unknown at build time.
    pub particle_of: Vec<u32>,
    /// Pressure-carrying particles at build time.
    pub n_pressure: usize,
}

impl Source {
    /// Unknown at build time of each pressure-carrying particle (NOT_UNKNOWN for none).
    fn unknown_of(&self) -> Vec<u32> {
        let mut unknown_of = vec![NOT_UNKNOWN; self.n_pressure];
        for (u, &i) in self.particle_of.iter().enumerate() {
            unknown_of[i as usize] = u as u32;
        }
        unknown_of
    }
}

#[derive(Clone)]
pub struct FrozenMultigrid {
    amg: Arc<Amg>,
    /// Unknown at build time of each pressure-carrying particle (NOT_UNKNOWN for none).
    unknown_of: Arc<Vec<u32>>,
    source: Arc<Source>,
    /// Solves done with it, iterations of the first and of the latest.
    pub uses: u32,
    pub first_iterations: usize,
    pub last_iterations: usize,
}

impl std::fmt::Debug for FrozenMultigrid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FrozenMultigrid")
            .field("unknowns", &self.source.particle_of.len())
            .field("uses", &self.uses)
            .field("first_iterations", &self.first_iterations)
            .field("last_iterations", &self.last_iterations)
            .finish()
    }
}

impl FrozenMultigrid {
    /// A fresh hierarchy for `system`.
    pub fn build(system: &PressureSystem) -> Self {
        Self::from_source(
            Source {
                matrix: system.matrix.clone(),
                particle_of: system.particle_of.clone(),
                n_pressure: system.unknown_of.len(),
            },
            0,
            0,
            0,
        )
    }

    /// Rebuilds a hierarchy with its counters (a restored state).
    pub fn from_source(source: Source, uses: u32, first: usize, last: usize) -> Self {
        Self {
            amg: Arc::new(Amg::new(&source.matrix)),
            unknown_of: Arc::new(source.unknown_of()),
            source: Arc::new(source),
            uses,
            first_iterations: first,
            last_iterations: last,
        }
    }

    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The same hierarchy after the particles were renumbered: particle `i` is now
    /// `new_index[i]` (a permutation of the pressure-carrying particles).
    pub fn renumbered(&self, new_index: &[u32]) -> Self {
        debug_assert_eq!(new_index.len(), self.source.n_pressure);
        let source = Source {
            matrix: self.source.matrix.clone(),
            particle_of: self
                .source
                .particle_of
                .iter()
                .map(|&i| new_index[i as usize])
                .collect(),
            n_pressure: self.source.n_pressure,
        };
        Self {
            amg: Arc::clone(&self.amg),
            unknown_of: Arc::new(source.unknown_of()),
            source: Arc::new(source),
            ..*self
        }
    }

    /// Whether the next solve should build a new hierarchy instead.
    pub fn is_stale(&self, n_pressure: usize) -> bool {
        self.uses >= MAX_USES
            || n_pressure != self.source.n_pressure
            || (self.uses > 0
                && self.last_iterations as f64
                    > GROWTH * self.first_iterations as f64 + SLACK as f64)
    }

    /// Counts a solve done with this hierarchy.
    pub fn record(&mut self, iterations: usize) {
        if self.uses == 0 {
            self.first_iterations = iterations;
        }
        self.last_iterations = iterations;
        self.uses += 1;
    }

    /// Solves `system` from the guess in `x` with the `kept` hierarchy, or a fresh one when
    /// there is none, on a team of at most `threads` threads; a kept one that fails to converge
    /// (it may have drifted too far) gets one retry with a fresh hierarchy. Returns the report
    /// and the hierarchy to keep, with this solve counted.
    pub fn solve(
        kept: Option<&Self>,
        system: &PressureSystem,
        rhs: &[f64],
        x: &mut [f64],
        tolerance: f64,
        max_iterations: usize,
        threads: usize,
    ) -> (SolveReport, Self) {
        let run = |mg: &Self, x: &mut [f64]| {
            let m = mg.preconditioner(system);
            let team = team_size(system.particle_of.len(), threads);
            pcg::solve_team(team, &system.matrix, rhs, x, tolerance, max_iterations, &m)
        };
        let mut mg = kept.cloned().unwrap_or_else(|| Self::build(system));
        let start = (mg.uses > 0).then(|| x.to_vec());
        let mut report = run(&mg, x);
        if let (false, Some(start)) = (report.converged, start) {
            mg = Self::build(system);
            x.copy_from_slice(&start);
            report = run(&mg, x);
        }
        mg.record(report.iterations);
        (report, mg)
    }

    /// [`FrozenMultigrid::solve`] with a kept hierarchy; in its `BUILD_EVERY`-th solve also,
    /// on another worker, a fresh hierarchy built from this system for the next solves, which
    /// is returned to keep. That solve runs on the calling thread alone, so the set-up costs
    /// no wall time beyond the solve's; the others run on a team of every worker
    /// (`super::team`) once the system has `TEAM_MIN_ROWS` unknowns per worker. A hierarchy built
    /// from a recent system costs few extra iterations (at 0.02 m in the 1 s dam break, 9-10
    /// PCG iterations a sub-step). Deterministic: what is built depends only on the system,
    /// when it is built only on the use count.
    pub fn solve_building_next(
        kept: Option<&Self>,
        system: &PressureSystem,
        rhs: &[f64],
        x: &mut [f64],
        tolerance: f64,
        max_iterations: usize,
    ) -> (SolveReport, Self) {
        let (tol, max_it) = (tolerance, max_iterations);
        match kept {
            // The build takes the other worker, so this solve runs on the calling thread alone.
            Some(kept) if kept.uses + 1 >= BUILD_EVERY => {
                let ((report, _), next) = rayon::join(
                    || Self::solve(Some(kept), system, rhs, x, tol, max_it, 1),
                    || Self::build(system),
                );
                (report, next)
            }
            _ => {
                let threads = rayon::current_num_threads();
                Self::solve(kept, system, rhs, x, tol, max_it, threads)
            }
        }
    }

    /// A preconditioner z = M^-1 r for `system` (which may differ from the source).
    pub fn preconditioner<'a>(&'a self, system: &'a PressureSystem) -> Mapped<'a> {
        // Old unknown of each new unknown, and the Jacobi fallback for unmapped ones.
        let map: Vec<u32> = system
            .particle_of
            .iter()
            .map(|&i| {
                self.unknown_of
                    .get(i as usize)
                    .copied()
                    .unwrap_or(NOT_UNKNOWN)
            })
            .collect();
        let fallback: Vec<f64> = system
            .matrix
            .outer_iterator()
            .enumerate()
            .map(|(u, row)| {
                if map[u] == NOT_UNKNOWN {
                    row.get(u).map_or(1.0, |d| 1.0 / d)
                } else {
                    0.0
                }
            })
            .collect();
        Mapped {
            amg: &self.amg,
            map,
            fallback,
            work: self.amg.workspace(),
        }
    }
}

/// A kept hierarchy mapped onto a new system: S^T B S + E^T D^-1 E (see the module comment).
pub struct Mapped<'a> {
    amg: &'a Amg,
    map: Vec<u32>,
    fallback: Vec<f64>,
    work: AmgWork,
}

impl TeamPreconditioner for Mapped<'_> {
    fn apply(&self, m: &Member, r: &SharedVec<f64>, z: &SharedVec<f64>) {
        let b = self.work.rhs();
        m.rows(b.len()).for_each(|o| b.set(o, 0.0));
        m.sync();
        let own = m.rows(self.map.len());
        for u in own.clone() {
            let o = self.map[u];
            if o != NOT_UNKNOWN {
                b.set(o as usize, r.get(u) as f32);
            }
        }
        m.sync();
        self.amg.cycle(m, &self.work);
        let x = self.work.solution();
        for u in own {
            let o = self.map[u];
            z.set(
                u,
                if o != NOT_UNKNOWN {
                    f64::from(x.get(o as usize))
                } else {
                    r.get(u) * self.fallback[u]
                },
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::pressure::pcg::tests::{max_error, poisson};

    /// A two-member team (hybrid Gauss-Seidel, sums in another order) and one thread both
    /// reach the exact solution of a 3600-unknown Poisson problem, in about as many iterations.
    #[test]
    fn a_team_solves_like_one_thread() {
        let matrix = poisson(60);
        let n = matrix.rows();
        let exact: Vec<f64> = (0..n).map(|i| ((i * 37) % 101) as f64 / 101.0).collect();
        let mut b = vec![0.0; n];
        pcg::multiply(&matrix, &exact, &mut b);
        let system = PressureSystem {
            unknown_of: (0..n as u32).collect(),
            particle_of: (0..n as u32).collect(),
            matrix,
            trapped: 0,
        };
        let kept = FrozenMultigrid::build(&system);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .expect("test pool");
        let mut results = Vec::new();
        for threads in [1, 2] {
            assert_eq!(team_size(n, threads), threads);
            let mut x = vec![0.0; n];
            let (report, _) = pool.install(|| {
                FrozenMultigrid::solve(Some(&kept), &system, &b, &mut x, 1e-10, 200, threads)
            });
            assert!(report.converged, "{threads} threads: {report:?}");
            let err = max_error(&x, &exact);
            assert!(err < 1e-7, "{threads} threads: error {err}");
            results.push((report.iterations, x));
        }
        let (solo, team) = (results[0].0, results[1].0);
        assert!(
            team <= solo + 2,
            "team {team} vs one thread {solo} iterations"
        );
        assert_ne!(results[0].1, results[1].1, "the team did not run as a team");
    }
}
