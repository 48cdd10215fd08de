//! Smoothed-aggregation algebraic multigrid (Vanek, Mandel & Brezina 1996) as a PCG
//! preconditioner: one symmetric V-cycle (forward Gauss-Seidel before, backward after, dense
//! Cholesky on a small coarsest level), so the preconditioner is SPD.
//!
//! A strongly diagonal matrix does not coarsen: no off-diagonal passes the strength test. The
//! PPE is one when the fluid is compressible and the sub-step short (the term alpha / dt^2 of
//! an artificial sound speed of 10 m/s at an impact's sub-step outweighs the Laplacian), and
//! then the level where coarsening stops is too large to factor densely (a dense factor is
//! n^3 / 3 to build and n^2 per cycle: the whole 1000-unknown PPE at 0.0093 m). Such a level
//! takes a symmetric Gauss-Seidel sweep pair instead, which is what a diagonally dominant
//! matrix needs.
//!
//! The PPE changes every sub-step, so the set-up has to be cheap: flat strength lists, a
//! one-pass smoothed prolongator and the Galerkin product R (A P) by [`Csr::mul`]. The
//! hierarchy is immutable once built; the cycle's vectors live in an [`AmgWork`] of the caller,
//! so one hierarchy can serve several solves (see `super::reuse`).
//!
//! The cycle runs in single precision (the set-up in double): a preconditioner only has to be
//! a fixed SPD approximation of A^-1, the PCG around it stays in double and meets the same
//! tolerance. Fewer bytes per entry matter where the cycle streams its matrices from beyond L2
//! (docs/performance.md).

use super::csr::{Csr, sparse_dot};
use super::team::{Gather, Member, SharedVec};
use sprs::CsMat;
use std::sync::Mutex;

/// Strength threshold: |a_ij| >= THETA sqrt(a_ii a_jj).
const THETA: f64 = 0.08;
/// Stop coarsening below this size and factor densely (a dense solve costs n^2 per cycle).
const COARSEST: usize = 200;
const MAX_LEVELS: usize = 12;
/// Jacobi weight of the prolongator smoothing.
const OMEGA: f64 = 2.0 / 3.0;

struct Level {
    smoother: Smoother,
    /// Prolongator (fine x coarse) and restriction R = P^T.
    p: Matrix32,
    r: Matrix32,
}

/// A level's matrix with its inverse diagonal, in single precision: what a Gauss-Seidel sweep
/// needs.
struct Smoother {
    a: Matrix32,
    inv_diag: Vec<f32>,
}

impl Smoother {
    fn of(a: &Csr, inv_diag: &[f64]) -> Self {
        Self {
            a: Matrix32::from(a),
            inv_diag: inv_diag.iter().map(|&d| d as f32).collect(),
        }
    }

    /// One sweep of [`gauss_seidel`] on this member's rows.
    fn sweep(
        &self,
        m: &Member,
        b: &SharedVec<f32>,
        x: &SharedVec<f32>,
        backward: bool,
        view: &mut Vec<f32>,
    ) {
        gauss_seidel(m, &self.a, &self.inv_diag, b, x, backward, view);
    }
}

/// A CSR matrix in single precision, for the cycle.
struct Matrix32 {
    rows: usize,
    ptr: Vec<u32>,
    col: Vec<u32>,
    val: Vec<f32>,
}

impl Matrix32 {
    fn from(a: &Csr) -> Self {
        assert!(a.nnz() < u32::MAX as usize);
        Self {
            rows: a.rows,
            ptr: a.ptr.iter().map(|&k| k as u32).collect(),
            col: a.col.clone(),
            val: a.val.iter().map(|&v| v as f32).collect(),
        }
    }

    #[inline]
    fn row(&self, i: usize) -> (&[u32], &[f32]) {
        let (s, e) = (self.ptr[i] as usize, self.ptr[i + 1] as usize);
        (&self.col[s..e], &self.val[s..e])
    }

    #[inline]
    fn row_dot<X: Gather<f32> + ?Sized>(&self, i: usize, x: &X) -> f32 {
        let (c, v) = self.row(i);
        sparse_dot(c, v, x)
    }

    /// This member's rows of the matrix (balanced by entries).
    fn own(&self, m: &Member) -> std::ops::Range<usize> {
        m.rows_by_entries(&self.ptr)
    }

    /// y_i = f(i, row i . x) for this member's rows.
    fn rows_into(
        &self,
        m: &Member,
        x: &SharedVec<f32>,
        y: &SharedVec<f32>,
        f: impl Fn(usize, f32) -> f32,
    ) {
        for i in self.own(m) {
            y.set(i, f(i, self.row_dot(i, x)));
        }
    }

    fn mul_vec(&self, m: &Member, x: &SharedVec<f32>, y: &SharedVec<f32>) {
        self.rows_into(m, x, y, |_, ax| ax);
    }

    /// y = b - A x.
    fn residual(&self, m: &Member, b: &SharedVec<f32>, x: &SharedVec<f32>, y: &SharedVec<f32>) {
        self.rows_into(m, x, y, |i, ax| b.get(i) - ax);
    }
}

pub struct Amg {
    levels: Vec<Level>,
    coarsest: Coarsest,
}

/// How the cycle solves on its coarsest level.
enum Coarsest {
    /// At most `COARSEST` unknowns: its dense Cholesky factor (row-major lower triangle;
    /// double precision, it is small), applied by the team's leader.
    Factored { n: usize, l: Vec<f64> },
    /// Coarsening stopped above `COARSEST` (a diagonally dominant matrix): a forward and a
    /// backward Gauss-Seidel sweep by the whole team, SPD like the rest of the cycle.
    Smoothed(Smoother),
}

impl Coarsest {
    fn of(a: &Csr) -> Self {
        if a.rows <= COARSEST {
            Coarsest::Factored {
                n: a.rows,
                l: dense_cholesky(a),
            }
        } else {
            let inv_diag: Vec<f64> = a.diagonal().iter().map(|d| 1.0 / d).collect();
            Coarsest::Smoothed(Smoother::of(a, &inv_diag))
        }
    }

    fn size(&self) -> usize {
        match self {
            Coarsest::Factored { n, .. } => *n,
            Coarsest::Smoothed(s) => s.a.rows,
        }
    }
}

/// Right-hand side, iterate and residual of every level of one hierarchy (index = level; the
/// coarsest last), shared by the members of a team (see `super::team`).
pub struct AmgWork {
    b: Vec<SharedVec<f32>>,
    x: Vec<SharedVec<f32>>,
    res: Vec<SharedVec<f32>>,
    /// The coarsest level's solve in double (the leader's alone).
    coarse: Mutex<Vec<f64>>,
}

impl AmgWork {
    /// The finest level's right-hand side: the cycle's input.
    pub fn rhs(&self) -> &SharedVec<f32> {
        &self.b[0]
    }

    /// The finest level's iterate: the cycle's output.
    pub fn solution(&self) -> &SharedVec<f32> {
        &self.x[0]
    }
}

/// Aggregates of strongly connected nodes; returns the aggregate of each node and the count.
fn aggregate(a: &Csr, diag: &[f64]) -> (Vec<u32>, usize) {
    const NONE: u32 = u32::MAX;
    let n = a.rows;
    // Strong neighbours of every node, as a flat list.
    let mut s_ptr = Vec::with_capacity(n + 1);
    let mut s_col: Vec<u32> = Vec::with_capacity(a.nnz());
    s_ptr.push(0usize);
    for i in 0..n {
        let (c, v) = a.row(i);
        for (&j, &x) in c.iter().zip(v) {
            let j = j as usize;
            if j != i && x * x >= THETA * THETA * (diag[i] * diag[j]).abs() {
                s_col.push(j as u32);
            }
        }
        s_ptr.push(s_col.len());
    }
    let strong = |i: usize| &s_col[s_ptr[i]..s_ptr[i + 1]];
    let mut agg = vec![NONE; n];
    let mut count = 0u32;
    // 1: a node whose strong neighbours are all free seeds an aggregate with them.
    for i in 0..n {
        if agg[i] == NONE && strong(i).iter().all(|&j| agg[j as usize] == NONE) {
            agg[i] = count;
            for &j in strong(i) {
                agg[j as usize] = count;
            }
            count += 1;
        }
    }
    // 2: free nodes join a neighbouring aggregate of phase 1.
    let phase1 = agg.clone();
    for (i, slot) in agg.iter_mut().enumerate() {
        if *slot == NONE
            && let Some(&j) = strong(i).iter().find(|&&j| phase1[j as usize] != NONE)
        {
            *slot = phase1[j as usize];
        }
    }
    // 3: what is left forms aggregates of its own.
    for i in 0..n {
        if agg[i] == NONE {
            agg[i] = count;
            for &j in strong(i) {
                if agg[j as usize] == NONE {
                    agg[j as usize] = count;
                }
            }
            count += 1;
        }
    }
    (agg, count as usize)
}

/// Smoothed prolongator P = (I - omega D^-1 A) P0 with P0 the piecewise-constant aggregates.
fn prolongator(a: &Csr, inv_diag: &[f64], agg: &[u32], n_coarse: usize) -> Csr {
    let n = a.rows;
    let mut ptr = Vec::with_capacity(n + 1);
    let mut col: Vec<u32> = Vec::with_capacity(a.nnz() / 2);
    let mut val: Vec<f64> = Vec::with_capacity(a.nnz() / 2);
    ptr.push(0);
    // Position of each coarse column in the current row (dense marker).
    let mut marker = vec![usize::MAX; n_coarse];
    for i in 0..n {
        let start = col.len();
        let (c, v) = a.row(i);
        let entries = std::iter::once((agg[i], 1.0)).chain(
            c.iter()
                .zip(v)
                .map(|(&j, &x)| (agg[j as usize], -OMEGA * x * inv_diag[i])),
        );
        for (k, w) in entries {
            let m = marker[k as usize];
            if m == usize::MAX || m < start {
                marker[k as usize] = col.len();
                col.push(k);
                val.push(w);
            } else {
                val[m] += w;
            }
        }
        ptr.push(col.len());
    }
    Csr {
        rows: n,
        cols: n_coarse,
        ptr,
        col,
        val,
    }
}

fn dense_cholesky(a: &Csr) -> Vec<f64> {
    let n = a.rows;
    let mut m = vec![0.0; n * n];
    for i in 0..n {
        let (c, v) = a.row(i);
        for (&j, &x) in c.iter().zip(v) {
            m[i * n + j as usize] += x;
        }
    }
    for j in 0..n {
        let s = m[j * n + j] - m[j * n..j * n + j].iter().map(|v| v * v).sum::<f64>();
        let d = if s > 0.0 {
            s.sqrt()
        } else {
            m[j * n + j].abs().sqrt().max(1e-300)
        };
        m[j * n + j] = d;
        for i in j + 1..n {
            let (row_i, row_j) = (&m[i * n..i * n + j], &m[j * n..j * n + j]);
            let s: f64 = row_i.iter().zip(row_j).map(|(a, b)| a * b).sum();
            m[i * n + j] = (m[i * n + j] - s) / d;
        }
    }
    m
}

impl Amg {
    pub fn new(a: &CsMat<f64>) -> Self {
        let mut levels = Vec::new();
        let mut current = Csr::from_sprs(a);
        while current.rows > COARSEST && levels.len() < MAX_LEVELS {
            let diag = current.diagonal();
            let (agg, nc) = aggregate(&current, &diag);
            if nc * 10 > current.rows * 9 {
                break; // not coarsening any more
            }
            let inv_diag: Vec<f64> = diag.iter().map(|d| 1.0 / d).collect();
            let p = prolongator(&current, &inv_diag, &agg, nc);
            let r = p.transpose();
            let coarse = r.mul(&current.mul(&p));
            levels.push(Level {
                smoother: Smoother::of(&current, &inv_diag),
                p: Matrix32::from(&p),
                r: Matrix32::from(&r),
            });
            current = coarse;
        }
        Self {
            levels,
            coarsest: Coarsest::of(&current),
        }
    }

    /// Unknowns of the finest level.
    pub fn size(&self) -> usize {
        self.levels
            .first()
            .map_or(self.coarsest.size(), |l| l.smoother.a.rows)
    }

    /// Work vectors for [`Amg::apply`].
    pub fn workspace(&self) -> AmgWork {
        let sizes: Vec<usize> = self
            .levels
            .iter()
            .map(|l| l.smoother.a.rows)
            .chain(std::iter::once(self.coarsest.size()))
            .collect();
        AmgWork {
            b: sizes.iter().map(|&n| SharedVec::zeros(n)).collect(),
            x: sizes.iter().map(|&n| SharedVec::zeros(n)).collect(),
            res: sizes.iter().map(|&n| SharedVec::zeros(n)).collect(),
            coarse: Mutex::new(match self.coarsest {
                Coarsest::Factored { n, .. } => vec![0.0; n],
                Coarsest::Smoothed(_) => Vec::new(),
            }),
        }
    }

    /// z = M^-1 r by one V-cycle, on the calling thread.
    pub fn apply(&self, w: &AmgWork, r: &[f64], z: &mut [f64]) {
        let b = w.rhs();
        r.iter().enumerate().for_each(|(i, r)| b.set(i, *r as f32));
        self.cycle(&Member::solo(), w);
        let x = w.solution();
        z.iter_mut()
            .enumerate()
            .for_each(|(i, z)| *z = f64::from(x.get(i)));
    }

    /// One V-cycle from `w.rhs()` into `w.solution()`, by every member of a team on its rows.
    /// The members must have synchronised since they last read `w.solution()` and after they
    /// wrote `w.rhs()`; the cycle ends synchronised.
    pub fn cycle(&self, m: &Member, w: &AmgWork) {
        let depth = self.levels.len();
        let mut view = Vec::new();
        // Down: pre-smooth from zero, restrict the residual.
        for l in 0..depth {
            let lv = &self.levels[l];
            let (x, b, res) = (&w.x[l], &w.b[l], &w.res[l]);
            // From zero: the sweep starts from a zeroed copy and writes every row it owns.
            lv.smoother.sweep(m, b, x, false, &mut view);
            m.sync();
            lv.smoother.a.residual(m, b, x, res);
            m.sync();
            lv.r.mul_vec(m, res, &w.b[l + 1]);
            m.sync();
        }
        match &self.coarsest {
            Coarsest::Factored { n, l } => {
                if m.is_leader() {
                    Self::coarse_solve(*n, l, w, depth);
                }
            }
            Coarsest::Smoothed(s) => {
                let (b, x) = (&w.b[depth], &w.x[depth]);
                s.sweep(m, b, x, false, &mut view);
                m.sync();
                s.sweep(m, b, x, true, &mut view);
            }
        }
        m.sync();
        // Up: prolongate the correction, post-smooth backward (the adjoint of the pre-smoother).
        for l in (0..depth).rev() {
            let lv = &self.levels[l];
            let (x, coarse) = (&w.x[l], &w.x[l + 1]);
            for i in lv.smoother.a.own(m) {
                x.set(i, x.get(i) + lv.p.row_dot(i, coarse));
            }
            m.sync();
            lv.smoother.sweep(m, &w.b[l], x, true, &mut view);
            m.sync();
        }
    }

    /// x = A^-1 b on the coarsest level (`depth`) from A's dense factor `l` (n x n).
    fn coarse_solve(n: usize, l: &[f64], w: &AmgWork, depth: usize) {
        let b = &w.b[depth];
        let mut x = w.coarse.lock().unwrap_or_else(|e| e.into_inner());
        for i in 0..n {
            let s: f64 = l[i * n..i * n + i]
                .iter()
                .zip(&x[..i])
                .map(|(a, x)| a * x)
                .sum();
            x[i] = (f64::from(b.get(i)) - s) / l[i * n + i];
        }
        // L^T x = y by rows of L (column sweeps of L^T): contiguous, where reading L^T's rows
        // would stride through the factor.
        for i in (0..n).rev() {
            x[i] /= l[i * n + i];
            let xi = x[i];
            for (xk, lik) in x[..i].iter_mut().zip(&l[i * n..i * n + i]) {
                *xk -= lik * xi;
            }
        }
        let out = &w.x[depth];
        x.iter()
            .enumerate()
            .for_each(|(i, x)| out.set(i, *x as f32));
    }
}

/// One Gauss-Seidel sweep over this member's rows, forward from zero or backward from the
/// current x (the pair makes the V-cycle symmetric).
///
/// In a team it is the hybrid ("processor-block") Gauss-Seidel of parallel AMG codes: inside
/// its rows a member sees its own new values, in the other members' rows their values from
/// before the sweep. The backward hybrid sweep is still the adjoint of the forward one, so the
/// V-cycle stays symmetric. A member sweeps a private copy of x (`view`: zeros forward, x
/// backward) and then writes its rows of x, so the inner loop reads plain memory, not the
/// shared atomics, and has no branch per entry.
fn gauss_seidel(
    m: &Member,
    a: &Matrix32,
    inv_diag: &[f32],
    b: &SharedVec<f32>,
    x: &SharedVec<f32>,
    backward: bool,
    view: &mut Vec<f32>,
) {
    let own = a.own(m);
    view.clear();
    if backward {
        view.extend((0..a.rows).map(|i| x.get(i)));
    } else {
        view.resize(a.rows, 0.0);
    }
    let mut sweep = |i: usize| {
        let ax = a.row_dot(i, &view[..]);
        view[i] += (b.get(i) - ax) * inv_diag[i];
    };
    if backward {
        own.clone().rev().for_each(&mut sweep);
    } else {
        own.clone().for_each(&mut sweep);
    }
    if backward {
        // Everyone has copied x before anyone overwrites its rows of it.
        m.sync();
    }
    own.for_each(|i| x.set(i, view[i]));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::pressure::pcg::tests::{max_error, poisson};
    use crate::mps::pressure::pcg::{Preconditioner, multiply, solve};

    /// A diagonally dominant matrix (the PPE of a compressible fluid at a short sub-step) does
    /// not coarsen: the cycle sweeps it instead of factoring 1600 unknowns densely, and it
    /// still preconditions the PCG to the exact solution in a few iterations.
    #[test]
    fn a_matrix_that_does_not_coarsen_is_swept_not_factored() {
        let mut a = poisson(40);
        // Off-diagonals of -1 fail the strength test against a diagonal of 44.
        for i in 0..a.rows() {
            *a.get_mut(i, i).expect("diagonal entry") += 40.0;
        }
        let amg = Amg::new(&a);
        assert!(amg.levels.is_empty(), "{} levels", amg.levels.len());
        assert!(matches!(amg.coarsest, Coarsest::Smoothed(_)));
        let exact: Vec<f64> = (0..a.rows())
            .map(|i| ((i * 37) % 101) as f64 / 101.0)
            .collect();
        let mut b = vec![0.0; a.rows()];
        multiply(&a, &exact, &mut b);
        let mut x = vec![0.0; a.rows()];
        let report = solve(&a, &b, &mut x, 1e-10, 100, Preconditioner::Multigrid);
        assert!(report.converged, "{report:?}");
        assert!(report.iterations <= 10, "{} iterations", report.iterations);
        assert!(max_error(&x, &exact) < 1e-8);
    }

    /// The Poisson matrix coarsens down to a factored level of at most `COARSEST` unknowns.
    #[test]
    fn a_laplacian_coarsens_to_a_factored_level() {
        let amg = Amg::new(&poisson(40));
        assert!(!amg.levels.is_empty());
        assert!(matches!(amg.coarsest, Coarsest::Factored { n, .. } if n <= COARSEST));
    }
}
