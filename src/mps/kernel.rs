//! The MPS weight function and the lattice constants n0 and lambda derived from it.

/// Koshizuka & Oka (1996) weight: w(r) = re/r - 1 for 0 < r < re, else 0.
#[inline]
pub fn weight(r: f64, re: f64) -> f64 {
    if r > 0.0 && r < re { re / r - 1.0 } else { 0.0 }
}

/// Constants of the kernel on the perfect initial lattice, computed (never tabulated) so that
/// every operator is exact on it. Tested against the published table in `tests/data/lattice_constants.csv`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LatticeConstants {
    /// Effective radius \[m\].
    pub re: f64,
    /// Particle number density of a full neighbourhood.
    pub n0: f64,
    /// lambda = sum r^2 w / sum w [m^2], the Laplacian normalisation.
    pub lambda: f64,
    /// Number of neighbours inside re.
    pub neighbours: usize,
    /// d(n / n0) / d(volumetric strain) of the lattice under a small affine compression: the
    /// kernel sum's response to a true compression. The continuum integral gives 1; the
    /// discrete lattice sum with the singular kernel gives 1.42 at re = 2.1 l0 (2D), so a
    /// fluid compressed by e reads (n - n0) / n0 = 1.42 e.
    pub compression_response: f64,
}

impl LatticeConstants {
    /// Constants of a square (dim = 2) or cubic (dim = 3) lattice of spacing `l0`.
    pub fn for_lattice(dim: usize, l0: f64, re_over_l0: f64) -> Self {
        let re = re_over_l0 * l0;
        let reach = re_over_l0.ceil() as i64;
        let (mut n0, mut r2w, mut count, mut response) = (0.0, 0.0, 0usize, 0.0);
        let kz = if dim == 3 { reach } else { 0 };
        for i in -reach..=reach {
            for j in -reach..=reach {
                for k in -kz..=kz {
                    if i == 0 && j == 0 && k == 0 {
                        continue;
                    }
                    let r2 = ((i * i + j * j + k * k) as f64) * l0 * l0;
                    let w = weight(r2.sqrt(), re);
                    if w > 0.0 {
                        n0 += w;
                        r2w += r2 * w;
                        count += 1;
                        // Distances shrink by e / dim under a volumetric strain e, and
                        // -r dw/dr = re / r.
                        response += re / (r2.sqrt() * dim as f64);
                    }
                }
            }
        }
        Self {
            re,
            n0,
            lambda: r2w / n0,
            neighbours: count,
            compression_response: response / n0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The response is the derivative of the lattice sum: compress a lattice by a small
    /// volumetric strain, once isotropically and once along one axis only, and sum again.
    #[test]
    fn compression_response_is_the_lattice_sums_derivative() {
        let (l0, ratio) = (0.01, 2.1);
        let c = LatticeConstants::for_lattice(2, l0, ratio);
        let strain = 1e-6;
        let sum = |sx: f64, sz: f64| {
            let mut n = 0.0;
            for i in -3i64..=3 {
                for j in -3i64..=3 {
                    let r =
                        (((i as f64) * l0 * sx).powi(2) + ((j as f64) * l0 * sz).powi(2)).sqrt();
                    if r > 0.0 {
                        n += weight(r, c.re);
                    }
                }
            }
            n
        };
        let isotropic = (sum(1.0 - strain / 2.0, 1.0 - strain / 2.0) / c.n0 - 1.0) / strain;
        let uniaxial = (sum(1.0, 1.0 - strain) / c.n0 - 1.0) / strain;
        for fd in [isotropic, uniaxial] {
            assert!(
                (fd - c.compression_response).abs() < 1e-4,
                "finite difference {fd}, constant {}",
                c.compression_response
            );
        }
        assert!((c.compression_response - 1.4175).abs() < 1e-3);
    }
}
