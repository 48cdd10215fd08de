//! Deterministic parallel reductions.
//!
//! rayon's `sum()` splits work adaptively, so the order of floating-point additions (and hence the
//! last bits of the result) can change from run to run. The solver promises bit-identical results,
//! so every reduction here sums fixed-size blocks and then the block sums in order.

/// Block length of the reductions (the bits of a sum depend on it).
const BLOCK: usize = 2048;

/// sum_i f(i) over `rows` in blocks of BLOCK from the range's start, then the block sums in
/// order. A team's members each sum their rows so and add the members' sums in member order
/// (`pressure::team`), so a team of one gives the serial bits.
pub fn sum_rows(rows: std::ops::Range<usize>, f: impl Fn(usize) -> f64) -> f64 {
    let end = rows.end;
    rows.step_by(BLOCK)
        .map(|s| (s..(s + BLOCK).min(end)).map(&f).sum::<f64>())
        .sum()
}
