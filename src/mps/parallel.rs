//! Deterministic parallel reductions.
//!
//! rayon's `sum()` splits work adaptively, so the order of floating-point additions (and hence the
//! last bits of the result) can change from run to run. The solver promises bit-identical results,
//! so every reduction here sums fixed-size blocks in parallel and then the block sums in order.

use rayon::prelude::*;

/// Block length of the reductions: large enough to amortise scheduling, small enough to balance.
const BLOCK: usize = 2048;

/// Deterministic dot product.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    debug_assert_eq!(a.len(), b.len());
    if a.len() <= 8 * BLOCK {
        // Same block order as the parallel path, one thread.
        return a
            .chunks(BLOCK)
            .zip(b.chunks(BLOCK))
            .map(|(x, y)| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>())
            .sum();
    }
    let partial: Vec<f64> = a
        .par_chunks(BLOCK)
        .zip(b.par_chunks(BLOCK))
        .map(|(x, y)| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>())
        .collect();
    partial.iter().sum()
}

/// sum_i f(i) over `rows` in the blocks of [`dot`] (from the range's start), so that the whole
/// range gives the bits of `dot` and a team's members, each summing its rows, a fixed order.
pub fn sum_rows(rows: std::ops::Range<usize>, f: impl Fn(usize) -> f64) -> f64 {
    let end = rows.end;
    rows.step_by(BLOCK)
        .map(|s| (s..(s + BLOCK).min(end)).map(&f).sum::<f64>())
        .sum()
}
