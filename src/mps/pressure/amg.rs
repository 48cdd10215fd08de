//! Smoothed-aggregation algebraic multigrid (Vanek, Mandel & Brezina 1996) as a PCG
//! preconditioner: one symmetric V-cycle (forward Gauss-Seidel before, backward after, dense
//! Cholesky on the coarsest level), so the preconditioner is SPD.
//!
//! The PPE changes every sub-step, so the set-up has to be cheap: flat strength lists, a
//! one-pass smoothed prolongator and the Galerkin product R (A P) by [`Csr::mul`]. The
//! hierarchy is immutable once built; the cycle's vectors live in an [`AmgWork`] of the caller,
//! so one hierarchy can serve several solves (see `super::reuse`).
//!
//! The cycle runs in single precision (the set-up in double): a preconditioner only has to be
//! a fixed SPD approximation of A^-1, the PCG around it stays in double and meets the same
//! tolerance. Fewer bytes per entry matter where the cycle streams its matrices from beyond L2
//! (the 0.01 m dam break's finest one is 3.2 MB in double, 2.1 MB now): one cycle there took
//! 1.10-1.38 ms against 1.27-1.53 ms in double (best deciles of interleaved runs); at 0.02 m,
//! where everything fits, the same time.

use super::csr::{BLOCK, Csr, PARALLEL_MIN_NNZ, sparse_dot};
use rayon::prelude::*;
use sprs::CsMat;

/// Strength threshold: |a_ij| >= THETA sqrt(a_ii a_jj).
const THETA: f64 = 0.08;
/// Stop coarsening below this size and factor densely (a dense solve costs n^2 per cycle).
const COARSEST: usize = 200;
const MAX_LEVELS: usize = 12;
/// Jacobi weight of the prolongator smoothing.
const OMEGA: f64 = 2.0 / 3.0;

struct Level {
    a: Matrix32,
    inv_diag: Vec<f32>,
    /// Prolongator (fine x coarse) and restriction R = P^T.
    p: Matrix32,
    r: Matrix32,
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

    fn nnz(&self) -> usize {
        self.val.len()
    }

    #[inline]
    fn row(&self, i: usize) -> (&[u32], &[f32]) {
        let (s, e) = (self.ptr[i] as usize, self.ptr[i + 1] as usize);
        (&self.col[s..e], &self.val[s..e])
    }

    #[inline]
    fn row_dot(&self, i: usize, x: &[f32]) -> f32 {
        let (c, v) = self.row(i);
        sparse_dot(c, v, x)
    }

    /// y = f(i, row i . x) for every row, in parallel blocks once the matrix is large enough.
    fn rows_into(&self, x: &[f32], y: &mut [f32], f: impl Fn(usize, f32) -> f32 + Sync) {
        if self.nnz() < PARALLEL_MIN_NNZ {
            for (i, yi) in y.iter_mut().enumerate() {
                *yi = f(i, self.row_dot(i, x));
            }
        } else {
            y.par_chunks_mut(BLOCK).enumerate().for_each(|(b, ys)| {
                for (k, yi) in ys.iter_mut().enumerate() {
                    let i = b * BLOCK + k;
                    *yi = f(i, self.row_dot(i, x));
                }
            });
        }
    }

    fn mul_vec(&self, x: &[f32], y: &mut [f32]) {
        self.rows_into(x, y, |_, ax| ax);
    }

    /// y = b - A x.
    fn residual(&self, b: &[f32], x: &[f32], y: &mut [f32]) {
        self.rows_into(x, y, |i, ax| b[i] - ax);
    }
}

pub struct Amg {
    levels: Vec<Level>,
    /// Size of the coarsest matrix and its dense Cholesky factor (row-major lower triangle;
    /// double precision, it is small).
    coarse_n: usize,
    coarse_l: Vec<f64>,
}

/// Right-hand side, iterate and residual of every level of one hierarchy (index = level; the
/// coarsest last).
pub struct AmgWork {
    b: Vec<Vec<f32>>,
    x: Vec<Vec<f32>>,
    res: Vec<Vec<f32>>,
    /// Values before a hybrid smoothing sweep.
    old: Vec<f32>,
    /// The coarsest level's solve in double.
    coarse: Vec<f64>,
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
                a: Matrix32::from(&current),
                inv_diag: inv_diag.iter().map(|&d| d as f32).collect(),
                p: Matrix32::from(&p),
                r: Matrix32::from(&r),
            });
            current = coarse;
        }
        let coarse_l = dense_cholesky(&current);
        Self {
            levels,
            coarse_n: current.rows,
            coarse_l,
        }
    }

    /// Unknowns of the finest level.
    pub fn size(&self) -> usize {
        self.levels.first().map_or(self.coarse_n, |l| l.a.rows)
    }

    /// Work vectors for [`Amg::apply`].
    pub fn workspace(&self) -> AmgWork {
        let sizes: Vec<usize> = self
            .levels
            .iter()
            .map(|l| l.a.rows)
            .chain(std::iter::once(self.coarse_n))
            .collect();
        AmgWork {
            b: sizes.iter().map(|&n| vec![0.0; n]).collect(),
            x: sizes.iter().map(|&n| vec![0.0; n]).collect(),
            res: sizes.iter().map(|&n| vec![0.0; n]).collect(),
            old: Vec::with_capacity(sizes[0]),
            coarse: vec![0.0; self.coarse_n],
        }
    }

    /// z = M^-1 r by one V-cycle.
    pub fn apply(&self, w: &mut AmgWork, r: &[f64], z: &mut [f64]) {
        let depth = self.levels.len();
        w.b[0].iter_mut().zip(r).for_each(|(b, r)| *b = *r as f32);
        // Down: pre-smooth from zero, restrict the residual.
        for l in 0..depth {
            let lv = &self.levels[l];
            let (x, b, res) = (&mut w.x[l], &w.b[l], &mut w.res[l]);
            x.iter_mut().for_each(|v| *v = 0.0);
            gauss_seidel(&lv.a, &lv.inv_diag, b, x, false, true, &mut w.old);
            lv.a.residual(b, x, res);
            let next = &mut w.b[l + 1];
            lv.r.mul_vec(&w.res[l], next);
        }
        self.coarse_solve(w);
        // Up: prolongate the correction, post-smooth backward (the adjoint of the pre-smoother).
        for l in (0..depth).rev() {
            let lv = &self.levels[l];
            let (fine, coarse) = w.x.split_at_mut(l + 1);
            let corr = &mut w.res[l];
            lv.p.mul_vec(&coarse[0], corr);
            let x = &mut fine[l];
            x.iter_mut().zip(corr.iter()).for_each(|(x, c)| *x += c);
            gauss_seidel(&lv.a, &lv.inv_diag, &w.b[l], x, true, false, &mut w.old);
        }
        z.iter_mut()
            .zip(&w.x[0])
            .for_each(|(z, x)| *z = f64::from(*x));
    }

    fn coarse_solve(&self, w: &mut AmgWork) {
        let n = self.coarse_n;
        let l = &self.coarse_l;
        let (b, x) = (&w.b[self.levels.len()], &mut w.coarse);
        for i in 0..n {
            let s: f64 = l[i * n..i * n + i]
                .iter()
                .zip(&x[..i])
                .map(|(a, x)| a * x)
                .sum();
            x[i] = (f64::from(b[i]) - s) / l[i * n + i];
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
        let out = &mut w.x[self.levels.len()];
        out.iter_mut()
            .zip(x.iter())
            .for_each(|(o, x)| *o = *x as f32);
    }
}

/// Rows per block of the hybrid Gauss-Seidel sweep, at least. Measured on the 0.02 m dam break
/// (4.7k unknowns): two blocks of 2.4k made the solve 20 % slower than one serial sweep (the
/// fork costs more than half a sweep, and the blocks weaken the smoother).
const GS_BLOCK_MIN: usize = 8192;

/// Row blocks for a smoothing sweep: one per worker thread (fewer for small levels). The blocks
/// depend only on the size and the thread count, so results do too.
fn sweep_blocks(rows: usize) -> usize {
    rayon::current_num_threads().min(rows / GS_BLOCK_MIN).max(1)
}

/// One Gauss-Seidel sweep, forward or backward (the pair makes the V-cycle symmetric).
///
/// With several blocks it is the hybrid ("processor-block") Gauss-Seidel of parallel AMG codes:
/// inside a block rows see their block's new values, across blocks the values from before the
/// sweep. The backward hybrid sweep is still the adjoint of the forward one, so the V-cycle stays
/// symmetric. `x_was_zero` skips the copy of the old values when the sweep starts from zero.
fn gauss_seidel(
    a: &Matrix32,
    inv_diag: &[f32],
    b: &[f32],
    x: &mut [f32],
    backward: bool,
    x_was_zero: bool,
    old: &mut Vec<f32>,
) {
    let blocks = sweep_blocks(a.rows);
    if blocks == 1 {
        let mut sweep = |i: usize| {
            let (c, v) = a.row(i);
            let ax = sparse_dot(c, v, x);
            x[i] += (b[i] - ax) * inv_diag[i];
        };
        if backward {
            (0..a.rows).rev().for_each(&mut sweep);
        } else {
            (0..a.rows).for_each(&mut sweep);
        }
        return;
    }
    old.clear();
    if x_was_zero {
        old.resize(a.rows, 0.0);
    } else {
        old.extend_from_slice(x);
    }
    let len = a.rows.div_ceil(blocks);
    let old = &old[..];
    x.par_chunks_mut(len).enumerate().for_each(|(blk, xb)| {
        let lo = blk * len;
        let hi = lo + xb.len();
        let mut sweep = |i: usize| {
            let (c, v) = a.row(i);
            let mut ax = 0.0;
            for (&j, a) in c.iter().zip(v) {
                let j = j as usize;
                let xj = if j >= lo && j < hi {
                    xb[j - lo]
                } else {
                    old[j]
                };
                ax += a * xj;
            }
            xb[i - lo] += (b[i] - ax) * inv_diag[i];
        };
        if backward {
            (lo..hi).rev().for_each(&mut sweep);
        } else {
            (lo..hi).for_each(&mut sweep);
        }
    });
}
