//! Preconditioned conjugate gradient for the SPD pressure matrix, with a warm start and a
//! tolerance relative to the right-hand side.
//!
//! Preconditioners: Jacobi (cheap, parallel, but the PPE diagonal is nearly uniform so it gains
//! little), incomplete Cholesky IC(0) (about 3x fewer iterations; its triangular solves are
//! sequential) and smoothed-aggregation multigrid (another 5-10x fewer). The solver keeps a
//! multigrid hierarchy across sub-steps (`super::reuse`), which makes it the cheapest at every
//! size (docs/performance.md). The sparse matrix-vector product runs in parallel, row by row
//! (deterministic); with the kept hierarchy the whole iteration does, on a team of the pool's
//! workers ([`solve_team`]).

use super::csr::sparse_dot;
use super::team::{self, Gather, Member, SharedVec};
use crate::mps::parallel;
use sprs::CsMat;
use std::sync::Mutex;

/// Which preconditioner the PCG uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preconditioner {
    Jacobi,
    IncompleteCholesky,
    /// Smoothed-aggregation algebraic multigrid, one V-cycle.
    Multigrid,
    /// The default: in 2D multigrid, kept across sub-steps by the solver; faster than IC(0)
    /// from a few hundred to tens of thousands of unknowns (`scripts/bench`,
    /// docs/performance.md). In 3D Jacobi: there a smoothed-aggregation set-up (dense coarse
    /// operators at about 80 entries a row) costs over a hundred Jacobi-preconditioned solves.
    Auto,
}

/// Outcome of one solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveReport {
    pub iterations: usize,
    /// ||b - A x|| / ||b|| at exit (0 when b = 0).
    pub relative_residual: f64,
    pub converged: bool,
}

/// The raw CSR arrays of a matrix, for its row products.
struct Rows<'a> {
    ptr: &'a [usize],
    col: &'a [usize],
    val: &'a [f64],
}

impl<'a> Rows<'a> {
    fn of(a: &'a CsMat<f64>) -> Self {
        Self {
            ptr: a.indptr().into_raw_storage(),
            col: a.indices(),
            val: a.data(),
        }
    }

    /// Row i times x, in the fixed order of `sparse_dot`.
    #[inline]
    fn dot<X: Gather<f64> + ?Sized>(&self, i: usize, x: &X) -> f64 {
        let (s, e) = (self.ptr[i], self.ptr[i + 1]);
        sparse_dot(&self.col[s..e], &self.val[s..e], x)
    }
}

/// y = A x on the calling thread (the solves' own products run on their team).
pub fn multiply(a: &CsMat<f64>, x: &[f64], y: &mut [f64]) {
    let rows = Rows::of(a);
    y.iter_mut()
        .enumerate()
        .for_each(|(i, yi)| *yi = rows.dot(i, x));
}

/// IC(0) factor L (lower triangle, same pattern as A's lower triangle), stored by rows with the
/// diagonal last in each row.
struct IncompleteCholesky {
    indptr: Vec<usize>,
    indices: Vec<usize>,
    values: Vec<f64>,
}

impl IncompleteCholesky {
    fn factor(a: &CsMat<f64>) -> Self {
        let n = a.rows();
        let (ap, ai, ax) = (a.indptr(), a.indices(), a.data());
        let ap = ap.raw_storage();
        let mut indptr = Vec::with_capacity(n + 1);
        let mut indices = Vec::with_capacity(ax.len() / 2 + n);
        let mut values: Vec<f64> = Vec::with_capacity(ax.len() / 2 + n);
        indptr.push(0);
        for i in 0..n {
            let row_start = indices.len();
            let mut a_ii = 0.0;
            for k in ap[i]..ap[i + 1] {
                let j = ai[k];
                if j < i {
                    indices.push(j);
                    values.push(ax[k]);
                } else if j == i {
                    a_ii = ax[k];
                }
            }
            // L_ij = (A_ij - sum_{m<j} L_im L_jm) / L_jj, merging the sorted rows i and j.
            for p in row_start..indices.len() {
                let j = indices[p];
                let (js, je) = (indptr[j], indptr[j + 1] - 1); // row j without its diagonal
                let (mut q, mut r) = (row_start, js);
                let mut s = 0.0;
                while q < p && r < je {
                    match indices[q].cmp(&indices[r]) {
                        std::cmp::Ordering::Less => q += 1,
                        std::cmp::Ordering::Greater => r += 1,
                        std::cmp::Ordering::Equal => {
                            s += values[q] * values[r];
                            q += 1;
                            r += 1;
                        }
                    }
                }
                values[p] = (values[p] - s) / values[je];
            }
            let sum_sq: f64 = values[row_start..].iter().map(|v| v * v).sum();
            let pivot = a_ii - sum_sq;
            // Breakdown guard: keep the factor positive definite.
            let d = if pivot > 1e-3 * a_ii {
                pivot.sqrt()
            } else {
                a_ii.sqrt()
            };
            indices.push(i);
            values.push(d);
            indptr.push(indices.len());
        }
        Self {
            indptr,
            indices,
            values,
        }
    }

    /// z = (L L^T)^-1 r.
    fn apply(&self, r: &[f64], z: &mut [f64]) {
        let n = r.len();
        // Forward: L y = r.
        for i in 0..n {
            let (s, e) = (self.indptr[i], self.indptr[i + 1] - 1);
            let mut acc = r[i];
            for k in s..e {
                acc -= self.values[k] * z[self.indices[k]];
            }
            z[i] = acc / self.values[e];
        }
        // Backward: L^T x = y, column-oriented over the rows of L.
        for i in (0..n).rev() {
            let (s, e) = (self.indptr[i], self.indptr[i + 1] - 1);
            z[i] /= self.values[e];
            let zi = z[i];
            for k in s..e {
                z[self.indices[k]] -= self.values[k] * zi;
            }
        }
    }
}

/// 1 / a_ii of every row (1 where a row has no diagonal or a zero one): Jacobi's preconditioner.
pub fn inverse_diagonal(a: &CsMat<f64>) -> Vec<f64> {
    let mut inv = vec![1.0; a.rows()];
    for (i, row) in a.outer_iterator().enumerate() {
        if let Some(&d) = row.get(i).filter(|d| **d != 0.0) {
            inv[i] = 1.0 / d;
        }
    }
    inv
}

/// z = D^-1 r with `inverse_diagonal` = D^-1 (see [`inverse_diagonal`]).
pub fn precondition_jacobi(inverse_diagonal: &[f64], r: &[f64], z: &mut [f64]) {
    z.iter_mut()
        .zip(r)
        .zip(inverse_diagonal)
        .for_each(|((z, r), d)| *z = r * d)
}

enum Precond {
    Jacobi(Vec<f64>),
    Ic(IncompleteCholesky),
    Amg(super::amg::Amg, super::amg::AmgWork),
}

impl Precond {
    fn new(a: &CsMat<f64>, kind: Preconditioner) -> Self {
        match kind {
            Preconditioner::Jacobi => Precond::Jacobi(inverse_diagonal(a)),
            Preconditioner::IncompleteCholesky => Precond::Ic(IncompleteCholesky::factor(a)),
            Preconditioner::Multigrid | Preconditioner::Auto => Self::multigrid(a),
        }
    }

    fn multigrid(a: &CsMat<f64>) -> Self {
        let amg = super::amg::Amg::new(a);
        let work = amg.workspace();
        Precond::Amg(amg, work)
    }

    fn apply(&mut self, r: &[f64], z: &mut [f64]) {
        match self {
            Precond::Jacobi(inv) => precondition_jacobi(inv, r, z),
            Precond::Ic(ic) => ic.apply(r, z),
            Precond::Amg(amg, work) => amg.apply(work, r, z),
        }
    }
}

/// Solves A x = b from the initial guess in `x`, building the preconditioner `kind` (only if
/// the initial guess does not already meet the tolerance).
pub fn solve(
    a: &CsMat<f64>,
    b: &[f64],
    x: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
    kind: Preconditioner,
) -> SolveReport {
    let mut m: Option<Precond> = None;
    solve_with(a, b, x, tolerance, max_iterations, |r, z| {
        m.get_or_insert_with(|| Precond::new(a, kind)).apply(r, z)
    })
}

/// Solves A x = b from the initial guess in `x` with the SPD preconditioner z = M^-1 r given
/// as a function, on the calling thread ([`solve_team`] with a team of one).
pub fn solve_with(
    a: &CsMat<f64>,
    b: &[f64],
    x: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
    precondition: impl FnMut(&[f64], &mut [f64]) + Send,
) -> SolveReport {
    let serial = Serial {
        precondition: Mutex::new(precondition),
    };
    solve_team(1, a, b, x, tolerance, max_iterations, &serial)
}

/// A preconditioner on plain slices, for a team of one.
struct Serial<F> {
    precondition: Mutex<F>,
}

impl<F: FnMut(&[f64], &mut [f64]) + Send> TeamPreconditioner for Serial<F> {
    fn apply(&self, _: &Member, r: &SharedVec<f64>, z: &SharedVec<f64>) {
        let mut r_plain = vec![0.0; r.len()];
        r.copy_to(&mut r_plain);
        let mut z_plain = vec![0.0; z.len()];
        let mut f = self.precondition.lock().unwrap_or_else(|e| e.into_inner());
        f(&r_plain, &mut z_plain);
        z_plain.iter().enumerate().for_each(|(i, v)| z.set(i, *v));
    }
}

/// A preconditioner that a team applies together (see `super::team`).
pub trait TeamPreconditioner: Sync {
    /// z = M^-1 r. Every member calls it, synchronised, with all of r written; on return this
    /// member's rows of z are written (the others' after the next barrier).
    fn apply(&self, m: &Member, r: &SharedVec<f64>, z: &SharedVec<f64>);
}

/// The PCG by a team of `size` threads (`super::team`), each member on its rows of every
/// vector; a team of one is the serial algorithm, a larger one adds its sums in another order.
pub fn solve_team(
    size: usize,
    a: &CsMat<f64>,
    b: &[f64],
    x: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
    precondition: &impl TeamPreconditioner,
) -> SolveReport {
    let n = b.len();
    let rows = Rows::of(a);
    let xs = SharedVec::from_slice(x);
    let [r, z, p, q] = [(); 4].map(|_| SharedVec::<f64>::zeros(n));
    let report = team::run(size, |m| {
        let own = m.rows(n);
        let own_entries = m.rows_by_entries(rows.ptr);
        let dot = |u: &SharedVec<f64>, v: &SharedVec<f64>| {
            m.sum(parallel::sum_rows(own.clone(), |i| u.get(i) * v.get(i)))
        };
        let done = |iterations, r_norm: f64, b_norm: f64, converged| SolveReport {
            iterations,
            relative_residual: r_norm / b_norm,
            converged,
        };
        let b_norm = m
            .sum(parallel::sum_rows(own.clone(), |i| b[i] * b[i]))
            .sqrt();
        if b_norm == 0.0 {
            own.clone().for_each(|i| xs.set(i, 0.0));
            return SolveReport {
                iterations: 0,
                relative_residual: 0.0,
                converged: true,
            };
        }
        let target = tolerance * b_norm;
        for i in own_entries.clone() {
            r.set(i, b[i] - rows.dot(i, &xs));
        }
        m.sync(); // r complete before members read it by other rows
        let mut r_norm = dot(&r, &r).sqrt();
        if r_norm <= target {
            return done(0, r_norm, b_norm, true);
        }
        precondition.apply(m, &r, &z);
        own.clone().for_each(|i| p.set(i, z.get(i)));
        let mut rz = dot(&r, &z);
        for it in 1..=max_iterations {
            m.sync(); // p complete
            for i in own_entries.clone() {
                q.set(i, rows.dot(i, &p));
            }
            m.sync(); // q complete
            let pq = dot(&p, &q);
            if pq.is_nan() || pq <= 0.0 || !pq.is_finite() {
                return done(it, r_norm, b_norm, false);
            }
            let step = rz / pq;
            for i in own.clone() {
                xs.set(i, xs.get(i) + step * p.get(i));
                r.set(i, r.get(i) + -step * q.get(i));
            }
            r_norm = dot(&r, &r).sqrt();
            if r_norm <= target {
                return done(it, r_norm, b_norm, true);
            }
            precondition.apply(m, &r, &z);
            let rz_new = dot(&r, &z);
            let beta = rz_new / rz;
            rz = rz_new;
            for i in own.clone() {
                p.set(i, z.get(i) + beta * p.get(i));
            }
        }
        done(max_iterations, r_norm, b_norm, false)
    });
    xs.copy_to(x);
    report
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use sprs::TriMat;

    /// Largest |x_i - exact_i|.
    pub(crate) fn max_error(x: &[f64], exact: &[f64]) -> f64 {
        x.iter()
            .zip(exact)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }

    /// 2D 5-point Laplacian with a Dirichlet boundary: SPD, with a known solution.
    pub(crate) fn poisson(n: usize) -> CsMat<f64> {
        let mut t = TriMat::new((n * n, n * n));
        for y in 0..n {
            for x in 0..n {
                let i = y * n + x;
                t.add_triplet(i, i, 4.0);
                if x > 0 {
                    t.add_triplet(i, i - 1, -1.0);
                }
                if x + 1 < n {
                    t.add_triplet(i, i + 1, -1.0);
                }
                if y > 0 {
                    t.add_triplet(i, i - n, -1.0);
                }
                if y + 1 < n {
                    t.add_triplet(i, i + n, -1.0);
                }
            }
        }
        t.to_csr()
    }

    #[test]
    fn both_preconditioners_solve_and_ic_needs_fewer_iterations() {
        let a = poisson(40);
        let exact: Vec<f64> = (0..1600).map(|i| ((i * 37) % 101) as f64 / 101.0).collect();
        let mut b = vec![0.0; 1600];
        multiply(&a, &exact, &mut b);
        let mut its = Vec::new();
        for kind in [
            Preconditioner::Jacobi,
            Preconditioner::IncompleteCholesky,
            Preconditioner::Multigrid,
        ] {
            let mut x = vec![0.0; 1600];
            let rep = solve(&a, &b, &mut x, 1e-10, 2000, kind);
            assert!(rep.converged);
            let err = max_error(&x, &exact);
            assert!(err < 1e-7, "{kind:?} error {err}");
            its.push(rep.iterations);
        }
        assert!(its[1] * 2 < its[0], "IC(0) {} vs Jacobi {}", its[1], its[0]);
        assert!(
            its[2] * 2 < its[1],
            "multigrid {} vs IC(0) {}",
            its[2],
            its[1]
        );
        println!(
            "iterations: Jacobi {}, IC(0) {}, multigrid {}",
            its[0], its[1], its[2]
        );
    }

    #[test]
    fn warm_start_from_the_solution_needs_no_iteration() {
        let a = poisson(10);
        let exact = vec![1.0; 100];
        let mut b = vec![0.0; 100];
        multiply(&a, &exact, &mut b);
        let mut x = exact.clone();
        let rep = solve(
            &a,
            &b,
            &mut x,
            1e-8,
            100,
            Preconditioner::IncompleteCholesky,
        );
        assert_eq!(rep.iterations, 0);
    }
}
