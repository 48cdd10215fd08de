//! The pressure Poisson equation: assembly as a sparse SPD matrix, trapped-cluster
//! regularisation and a preconditioned conjugate-gradient solve.
//!
//! Row i (a pressure-carrying particle that is not on the free surface):
//!   sum_j (a w_ij / rho) (p_i - p_j) + (alpha / dt^2) p_i = s_i,   a = 2D / (n0 lambda),
//! with Dirichlet p = 0 at surface particles (their columns drop out). Symmetric positive definite.

pub mod amg;
pub mod csr;
pub mod pcg;
pub mod reuse;
pub mod team;

use super::operators::Operators;
use rayon::prelude::*;
use sprs::CsMat;
use std::collections::VecDeque;

/// Marker for "not an unknown".
pub const NOT_UNKNOWN: u32 = u32::MAX;

/// Relative diagonal added to clusters without a Dirichlet particle (trapped water, a full
/// tank): an artificial compressibility that makes the block non-singular.
pub const TRAPPED_REGULARISATION: f64 = 1e-3;

/// Rows of one parallel chunk: lengths, columns, values, and whether each touches the surface.
type RowChunk = (Vec<u32>, Vec<u32>, Vec<f64>, Vec<bool>);

/// An assembled system.
pub struct PressureSystem {
    /// Unknown number of each particle (NOT_UNKNOWN for surface, dummy).
    pub unknown_of: Vec<u32>,
    /// Particle of each unknown.
    pub particle_of: Vec<u32>,
    pub matrix: CsMat<f64>,
    /// Unknowns in clusters that had no surface particle and were regularised.
    pub trapped: usize,
}

/// Assembles the matrix for pressure-carrying particles that are not `surface`.
pub fn assemble(
    ops: &Operators,
    surface: &[bool],
    density: f64,
    alpha_over_dt2: f64,
) -> PressureSystem {
    let n_p = ops.n_pressure;
    let mut unknown_of = vec![NOT_UNKNOWN; n_p];
    let mut particle_of = Vec::with_capacity(n_p);
    for i in 0..n_p {
        if !surface[i] {
            unknown_of[i] = particle_of.len() as u32;
            particle_of.push(i as u32);
        }
    }
    let n = particle_of.len();
    let coef = ops.laplacian_coefficient() / density;

    // Rows in parallel chunks, then concatenated in order (deterministic).
    const CHUNK: usize = 1024;
    let rows: Vec<RowChunk> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let range = c * CHUNK..((c + 1) * CHUNK).min(n);
            let mut lens = Vec::with_capacity(range.len());
            let mut cols = Vec::with_capacity(range.len() * 13);
            let mut vals = Vec::with_capacity(range.len() * 13);
            let mut grounded = Vec::with_capacity(range.len());
            let mut row: Vec<(u32, f64)> = Vec::with_capacity(32);
            for u in range {
                let i = particle_of[u] as usize;
                let mut diag = alpha_over_dt2;
                let mut touches_surface = false;
                row.clear();
                for (j, _, _, w) in ops.pairs(i) {
                    if j >= n_p {
                        continue;
                    }
                    if w <= 0.0 {
                        continue;
                    }
                    diag += coef * w;
                    if unknown_of[j] == NOT_UNKNOWN {
                        touches_surface = true;
                    } else {
                        row.push((unknown_of[j], -coef * w));
                    }
                }
                row.push((u as u32, diag));
                row.sort_unstable_by_key(|e| e.0);
                lens.push(row.len() as u32);
                cols.extend(row.iter().map(|e| e.0));
                vals.extend(row.iter().map(|e| e.1));
                grounded.push(touches_surface);
            }
            (lens, cols, vals, grounded)
        })
        .collect();
    let mut indptr = Vec::with_capacity(n + 1);
    indptr.push(0usize);
    let nnz: usize = rows.iter().map(|r| r.1.len()).sum();
    let mut indices = Vec::with_capacity(nnz);
    let mut data = Vec::with_capacity(nnz);
    let mut grounded = Vec::with_capacity(n);
    for (lens, cols, vals, g) in rows {
        for l in lens {
            indptr.push(indptr.last().copied().unwrap_or(0) + l as usize);
        }
        indices.extend(cols.iter().map(|&c| c as usize));
        data.extend(vals);
        grounded.extend(g);
    }

    let trapped = regularise_trapped_clusters(&indptr, &indices, &mut data, &grounded);
    let matrix = CsMat::new((n, n), indptr, indices, data);
    PressureSystem {
        unknown_of,
        particle_of,
        matrix,
        trapped,
    }
}

/// Flood fill from unknowns that touch a Dirichlet particle; every unknown not reached belongs
/// to a cluster whose block would be (nearly) singular, and gets a relative diagonal shift.
fn regularise_trapped_clusters(
    indptr: &[usize],
    indices: &[usize],
    data: &mut [f64],
    grounded: &[bool],
) -> usize {
    let n = grounded.len();
    let mut reached = grounded.to_vec();
    let mut queue: VecDeque<usize> = (0..n).filter(|&u| grounded[u]).collect();
    while let Some(u) = queue.pop_front() {
        for &v in &indices[indptr[u]..indptr[u + 1]] {
            if !reached[v] {
                reached[v] = true;
                queue.push_back(v);
            }
        }
    }
    let mut trapped = 0;
    for u in 0..n {
        if !reached[u] {
            trapped += 1;
            for k in indptr[u]..indptr[u + 1] {
                if indices[k] == u {
                    data[k] *= 1.0 + TRAPPED_REGULARISATION;
                }
            }
        }
    }
    trapped
}
