//! Least-squares MPS operators (LSMPS type A, Tamai & Koshizuka 2014, Comput. Part. Mech. 1).
//!
//! At a particle i the field is fitted by a quadratic in the neighbours' offsets, weighted by
//! (1 - r / re)^2: with the scaled offset s = r_ij / l and the basis
//! q(s) = (s_x, s_z, s_x^2, s_x s_z, s_z^2), the moment matrix M = sum_j w_j q_j q_j^T and
//! a = M^-1 sum_j w_j q_j (phi_j - phi_i) holds l grad phi in its first two entries and
//! l^2 / 2 d2phi/dx2, l^2 d2phi/dxdz, l^2 / 2 d2phi/dz2 in the last three. So each neighbour
//! gets a gradient and a Laplacian coefficient, and both operators are exact for any quadratic
//! field on any arrangement whose M is well-conditioned, a truncated one at a wall or at the
//! surface included; the kernel-sum operators of Koshizuka & Oka are exact only on the full
//! lattice.

use super::Vec2;
use nalgebra::{Matrix5, Vector5};

/// Smallest pivot of M's Cholesky factor, squared, relative to M's largest diagonal entry, below
/// which a neighbourhood is refused (neighbours nearly on one line, or too few of them).
pub const SMALLEST_PIVOT_RATIO: f64 = 1e-6;

/// One particle's operator coefficients, in the order of the offsets they were built from.
#[derive(Clone, Debug, Default)]
pub struct Stencil {
    /// grad phi_i = sum_j `gradient[j]` (phi_j - phi_i).
    pub gradient: Vec<Vec2>,
    /// lap phi_i = sum_j `laplacian[j]` (phi_j - phi_i).
    pub laplacian: Vec<f64>,
}

/// The fitting weight (1 - r / re)^2 inside re, 0 outside.
#[inline]
pub fn weight(r: f64, re: f64) -> f64 {
    if r < re {
        let t = 1.0 - r / re;
        t * t
    } else {
        0.0
    }
}

#[inline]
fn basis(s: Vec2) -> Vector5<f64> {
    Vector5::new(s.x, s.y, s.x * s.x, s.x * s.y, s.y * s.y)
}

impl Stencil {
    /// The coefficients of the neighbours at `offsets` (r_ij = x_j - x_i) inside `re`, with
    /// offsets scaled by `scale` (the spacing, so that M is of order one). None where the
    /// neighbourhood cannot carry a quadratic fit (see [`SMALLEST_PIVOT_RATIO`]).
    pub fn build(offsets: &[Vec2], re: f64, scale: f64) -> Option<Self> {
        let mut m = Matrix5::zeros();
        for r_ij in offsets {
            let w = weight(r_ij.norm(), re);
            if w > 0.0 {
                let q = basis(r_ij / scale);
                m += q * q.transpose() * w;
            }
        }
        let largest = (0..5).map(|k| m[(k, k)]).fold(0.0, f64::max);
        let cholesky = m.cholesky()?;
        let l = cholesky.l_dirty();
        let smallest = (0..5)
            .map(|k| l[(k, k)] * l[(k, k)])
            .fold(f64::MAX, f64::min);
        if !(largest > 0.0 && smallest >= SMALLEST_PIVOT_RATIO * largest) {
            return None;
        }
        let (mut gradient, mut laplacian) = (Vec::new(), Vec::new());
        for r_ij in offsets {
            let w = weight(r_ij.norm(), re);
            let c = cholesky.solve(&(basis(r_ij / scale) * w));
            gradient.push(Vec2::new(c[0], c[1]) / scale);
            laplacian.push(2.0 * (c[2] + c[4]) / (scale * scale));
        }
        Some(Self {
            gradient,
            laplacian,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lattice neighbours of the origin within `re` (in spacings), jittered by up to
    /// `jitter` spacings with a fixed pseudo-random sequence, keeping those with z >= `z_min`.
    fn neighbourhood(re: f64, jitter: f64, z_min: f64) -> Vec<Vec2> {
        let mut seed = 12345u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let n = re.ceil() as i32 + 1;
        let mut out = Vec::new();
        for i in -n..=n {
            for k in -n..=n {
                if i == 0 && k == 0 {
                    continue;
                }
                let s = Vec2::new(i as f64 + jitter * next(), k as f64 + jitter * next());
                if s.norm() < re && s.y >= z_min {
                    out.push(s);
                }
            }
        }
        out
    }

    /// phi = 3 + 2x - z + 1.5x^2 - 0.7xz + 0.4z^2 around a centre c: grad (2 + 3 cx - 0.7 cz,
    /// -1 - 0.7 cx + 0.8 cz), Laplacian 3.8.
    fn quadratic(x: Vec2) -> f64 {
        3.0 + 2.0 * x.x - x.y + 1.5 * x.x * x.x - 0.7 * x.x * x.y + 0.4 * x.y * x.y
    }

    fn check_exact(offsets: &[Vec2], l0: f64) {
        let centre = Vec2::new(0.3, -0.2);
        let scaled: Vec<Vec2> = offsets.iter().map(|s| s * l0).collect();
        let st = Stencil::build(&scaled, 2.4 * l0, l0).expect("well-conditioned");
        let phi_i = quadratic(centre);
        let mut grad = Vec2::zeros();
        let mut lap = 0.0;
        for (k, r) in scaled.iter().enumerate() {
            let d = quadratic(centre + r) - phi_i;
            grad += st.gradient[k] * d;
            lap += st.laplacian[k] * d;
        }
        let want = Vec2::new(
            2.0 + 3.0 * centre.x - 0.7 * centre.y,
            -1.0 - 0.7 * centre.x + 0.8 * centre.y,
        );
        assert!(
            (grad - want).norm() < 1e-9 * want.norm(),
            "gradient {grad} against {want}"
        );
        assert!(
            (lap - 3.8).abs() < 1e-7 * 3.8,
            "Laplacian {lap} against 3.8"
        );
    }

    #[test]
    fn exact_for_a_quadratic_field_on_the_lattice() {
        check_exact(&neighbourhood(2.4, 0.0, f64::MIN), 0.01);
    }

    #[test]
    fn exact_for_a_quadratic_field_on_a_disordered_arrangement() {
        check_exact(&neighbourhood(2.4, 0.25, f64::MIN), 0.005);
    }

    #[test]
    fn exact_for_a_quadratic_field_in_a_half_neighbourhood() {
        // A particle on a wall or at the surface: neighbours on one side only.
        check_exact(&neighbourhood(2.4, 0.1, 0.0), 0.01);
    }

    #[test]
    fn the_lattice_gives_each_ring_one_laplacian_coefficient() {
        // The full lattice is symmetric, so neighbours at the same distance weigh alike.
        let offsets: Vec<Vec2> = neighbourhood(2.4, 0.0, f64::MIN);
        let st = Stencil::build(&offsets, 2.4, 1.0).unwrap();
        for (k, s) in offsets.iter().enumerate() {
            for (m, t) in offsets.iter().enumerate() {
                if (s.norm() - t.norm()).abs() < 1e-12 {
                    assert!((st.laplacian[k] - st.laplacian[m]).abs() < 1e-12);
                }
            }
        }
        // And r^2 has the Laplacian 4 in 2D.
        let lap: f64 = offsets
            .iter()
            .zip(&st.laplacian)
            .map(|(s, c)| c * s.norm_squared())
            .sum();
        assert!((lap - 4.0).abs() < 1e-10);
    }

    #[test]
    fn a_half_neighbourhood_has_negative_laplacian_coefficients() {
        // Why the fitted pressure equation overshoots at the surface: in a particle's half
        // neighbourhood some coefficients are negative and their sum, the row's diagonal, is a
        // fifth of a full neighbourhood's, so the matrix is no M-matrix there.
        let sum = |offsets: &[Vec2]| -> (f64, f64) {
            let st = Stencil::build(offsets, 2.4, 1.0).unwrap();
            let min = st.laplacian.iter().copied().fold(f64::MAX, f64::min);
            (st.laplacian.iter().sum(), min)
        };
        let (full, full_min) = sum(&neighbourhood(2.4, 0.0, f64::MIN));
        let (half, half_min) = sum(&neighbourhood(2.4, 0.0, 0.0));
        assert!(
            full_min > 0.0,
            "full lattice: smallest coefficient {full_min}"
        );
        assert!(half_min < -1.0, "half: smallest coefficient {half_min}");
        assert!(half < 0.2 * full, "diagonal {half} against {full}");
    }

    #[test]
    fn neighbours_on_one_line_are_refused() {
        let line: Vec<Vec2> = (-2..=2)
            .filter(|&i| i != 0)
            .map(|i| Vec2::new(i as f64, 0.0))
            .collect();
        assert!(Stencil::build(&line, 2.4, 1.0).is_none());
        assert!(Stencil::build(&[], 2.4, 1.0).is_none());
    }
}
