//! Right-preconditioned BiCGSTAB (van der Vorst 1992) for the pressure matrix of the
//! least-squares Laplacian, which is not symmetric: row i holds i's fitted coefficients and
//! row j j's, so the conjugate gradient does not apply. Same warm start, tolerance and report
//! as [`super::pcg`]. The incomplete Cholesky factor and the multigrid hierarchy of
//! [`super::pcg`] assume a symmetric matrix (the multigrid's coarse Cholesky breaks down on a
//! non-symmetric one), so [`solve_with`] takes any preconditioner and [`solve`], the solver's,
//! is Jacobi's. (A V-cycle of the multigrid of the symmetric part (A + A^T) / 2, rebuilt every
//! sub-step, cost more than it saved and stalled where that part is not definite.)

use super::pcg::{SolveReport, inverse_diagonal, multiply, precondition_jacobi};
use sprs::CsMat;

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Solves A x = b from the initial guess in `x`, Jacobi-preconditioned.
pub fn solve(
    a: &CsMat<f64>,
    b: &[f64],
    x: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
) -> SolveReport {
    let inverse_diagonal = inverse_diagonal(a);
    solve_with(a, b, x, tolerance, max_iterations, |r, z| {
        precondition_jacobi(&inverse_diagonal, r, z)
    })
}

/// Solves A x = b from the initial guess in `x` with the preconditioner z = M^-1 r given as a
/// function (a fixed linear map; it need not be symmetric).
pub fn solve_with(
    a: &CsMat<f64>,
    b: &[f64],
    x: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
    mut precondition: impl FnMut(&[f64], &mut [f64]),
) -> SolveReport {
    let n = b.len();
    let b_norm = dot(b, b).sqrt();
    let mut r = vec![0.0; n];
    multiply(a, x, &mut r);
    r.iter_mut().zip(b).for_each(|(r, b)| *r = b - *r);
    let report = |iterations: usize, r: &[f64]| {
        let relative_residual = if b_norm > 0.0 {
            dot(r, r).sqrt() / b_norm
        } else {
            0.0
        };
        SolveReport {
            iterations,
            relative_residual,
            converged: relative_residual <= tolerance || b_norm == 0.0,
        }
    };
    let first = report(0, &r);
    if first.converged {
        return first;
    }
    let r_hat = r.clone();
    let (mut rho, mut alpha, mut omega) = (1.0, 1.0, 1.0);
    let mut v = vec![0.0; n];
    let mut p = vec![0.0; n];
    let (mut p_hat, mut s_hat, mut t) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for it in 1..=max_iterations {
        let rho_next = dot(&r_hat, &r);
        if rho_next == 0.0 || omega == 0.0 {
            return report(it - 1, &r); // breakdown: the caller sees it unconverged
        }
        let beta = (rho_next / rho) * (alpha / omega);
        rho = rho_next;
        for k in 0..n {
            p[k] = r[k] + beta * (p[k] - omega * v[k]);
        }
        precondition(&p, &mut p_hat);
        multiply(a, &p_hat, &mut v);
        alpha = rho / dot(&r_hat, &v);
        // s = r - alpha v, kept in r.
        for k in 0..n {
            x[k] += alpha * p_hat[k];
            r[k] -= alpha * v[k];
        }
        let half = report(it, &r);
        if half.converged {
            return half;
        }
        precondition(&r, &mut s_hat);
        multiply(a, &s_hat, &mut t);
        let tt = dot(&t, &t);
        omega = if tt > 0.0 { dot(&t, &r) / tt } else { 0.0 };
        for k in 0..n {
            x[k] += omega * s_hat[k];
            r[k] -= omega * t[k];
        }
        let full = report(it, &r);
        if full.converged {
            return full;
        }
    }
    report(max_iterations, &r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::pressure::pcg::tests::{max_error, poisson};
    use sprs::TriMat;

    /// The 5-point Laplacian with an upwind convection term: not symmetric.
    fn convection_diffusion(n: usize, peclet: f64) -> CsMat<f64> {
        let a = poisson(n);
        let mut t = TriMat::new((n * n, n * n));
        for (i, row) in a.outer_iterator().enumerate() {
            for (j, &v) in row.iter() {
                let skew = if j + 1 == i { -peclet } else { 0.0 };
                let diag = if j == i { peclet } else { 0.0 };
                t.add_triplet(i, j, v + skew + diag);
            }
        }
        t.to_csr()
    }

    #[test]
    fn solves_a_non_symmetric_system() {
        let a = convection_diffusion(30, 0.8);
        let exact: Vec<f64> = (0..900).map(|i| ((i * 37) % 101) as f64 / 101.0).collect();
        let mut b = vec![0.0; 900];
        multiply(&a, &exact, &mut b);
        let mut x = vec![0.0; 900];
        let rep = solve(&a, &b, &mut x, 1e-10, 500);
        assert!(rep.converged, "{rep:?}");
        let err = max_error(&x, &exact);
        assert!(err < 1e-7, "error {err}");
    }

    #[test]
    fn warm_start_from_the_solution_needs_no_iteration() {
        let a = convection_diffusion(10, 0.5);
        let exact = vec![1.0; 100];
        let mut b = vec![0.0; 100];
        multiply(&a, &exact, &mut b);
        let mut x = exact.clone();
        assert_eq!(solve(&a, &b, &mut x, 1e-8, 100).iterations, 0);
    }

    #[test]
    fn an_iteration_limit_is_reported_unconverged() {
        let a = poisson(30);
        let b = vec![1.0; 900];
        let mut x = vec![0.0; 900];
        let rep = solve(&a, &b, &mut x, 1e-12, 2);
        assert!(!rep.converged && rep.iterations == 2, "{rep:?}");
    }
}
