//! Linear potential flow in a 2D rectangular tank of length L filled to depth h, rolling about a
//! pivot (xp, zp): the natural sloshing modes, the Stokes-Joukowski potential of the roll, their
//! projections on the free surface, and the wall loads and point values of every pressure field
//! the modal model combines (Faltinsen & Timokha, Sloshing, 2009, ch. 5; the same derivation as
//! `scripts/linear_tank.py`, which checks the model in the frequency domain).
//!
//! Tank frame: x from the left wall, z up from the bottom, mean free surface z = h.
//! Modes: phi_n = cos(k_n x) cosh(k_n z) / cosh(k_n h), k_n = n pi / L,
//! sigma_n^2 = g k_n tanh(k_n h).

use std::f64::consts::PI;

/// Odd terms of the Stokes-Joukowski series: its coefficients fall as 1/m^3, so 2000 terms put
/// the truncation below 1e-8 of the potential at the side walls, where it converges slowest.
const OMEGA_TERMS: usize = 2000;

/// Gauss-Legendre nodes per wetted wall for the load integrals: exact for the polynomial fields
/// (hydrostatic and tilt) and converged to rounding for the modes and the potential.
const QUADRATURE: usize = 192;

/// One natural mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    /// Wave number k_n = n pi / L [1/m].
    pub k: f64,
    /// k_n tanh(k_n h): the free surface rises at kappa_n R_n for a modal potential R_n.
    pub kappa: f64,
    /// Natural angular frequency sigma_n [rad/s].
    pub sigma: f64,
    /// Cosine coefficient of (x - xp) on the free surface (zero for even n).
    pub x_projection: f64,
    /// Cosine coefficient of the Stokes-Joukowski potential on the free surface.
    pub omega_projection: f64,
}

/// The geometry of the linear problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Basin {
    pub length: f64,
    pub depth: f64,
    pub pivot_x: f64,
    pub pivot_z: f64,
}

impl Basin {
    /// The rectangle of `scene`: its length, fill and pivot.
    pub fn of(scene: &crate::tank::SceneConfig) -> Self {
        Self {
            length: scene.tank_length,
            depth: scene.fluid_depth,
            pivot_x: scene.pivot.x,
            pivot_z: scene.pivot.y,
        }
    }

    /// The first `n` natural modes under gravity `g`.
    pub fn modes(&self, n: usize, g: f64) -> Vec<Mode> {
        let (l, h, zp) = (self.length, self.depth, self.pivot_z);
        (1..=n)
            .map(|n| {
                let k = n as f64 * PI / l;
                let kappa = k * (k * h).tanh();
                let odd = n % 2 == 1;
                let x_projection = if odd {
                    -4.0 * l / (n as f64 * n as f64 * PI * PI)
                } else {
                    0.0
                };
                // (2/L) int_0^L Omega(x, h) cos(k x) dx in closed form: zp X_n from the linear
                // part, and from the series 32 h / (pi^2 L) sum_{m odd} 1 / (m^2 (mu_m^2 + k^2)).
                let series = if odd {
                    (0..OMEGA_TERMS)
                        .map(|j| {
                            let m = (2 * j + 1) as f64;
                            let mu = m * PI / h;
                            1.0 / (m * m * (mu * mu + k * k))
                        })
                        .sum::<f64>()
                        * 32.0
                        * h
                        / (PI * PI * l)
                } else {
                    0.0
                };
                Mode {
                    k,
                    kappa,
                    sigma: (g * kappa).sqrt(),
                    x_projection,
                    omega_projection: zp * x_projection + series,
                }
            })
            .collect()
    }

    /// The Stokes-Joukowski potential per unit roll rate: harmonic, its normal derivative the
    /// normal velocity of the rigid rotation on the walls, the bottom and the mean free surface
    /// (so the modes carry only the sloshing).
    pub fn stokes_joukowski(&self, x: f64, z: f64) -> f64 {
        let (l, h, xp, zp) = (self.length, self.depth, self.pivot_x, self.pivot_z);
        let s = x - 0.5 * l;
        let series: f64 = (0..OMEGA_TERMS)
            .map(|j| {
                let m = (2 * j + 1) as f64;
                let mu = m * PI / h;
                // sinh(mu s) / cosh(mu L / 2) without overflow.
                let ratio = ((mu * (s - 0.5 * l)).exp() - (-mu * (s + 0.5 * l)).exp())
                    / (1.0 + (-mu * l).exp());
                8.0 * h / (m * m * PI * PI * mu) * ratio * (mu * z).cos()
            })
            .sum();
        (x - xp) * (z - zp) - 2.0 * (0.5 * h - zp) * s + series
    }

    /// Mean of the Stokes-Joukowski potential over the mean free surface.
    pub fn stokes_joukowski_surface_mean(&self) -> f64 {
        let (nodes, weights) = gauss_legendre(QUADRATURE, 0.0, self.length);
        nodes
            .iter()
            .zip(&weights)
            .map(|(&x, &w)| w * self.stokes_joukowski(x, self.depth))
            .sum::<f64>()
            / self.length
    }

    /// Force (x, z) and moment about the pivot that a pressure field `p(x, z)` exerts on the
    /// tank through its wetted walls and bottom, per unit breadth (tank frame, moment positive as
    /// theta).
    pub fn wall_load(&self, p: impl Fn(f64, f64) -> f64) -> Load {
        let (l, h, xp, zp) = (self.length, self.depth, self.pivot_x, self.pivot_z);
        let (zs, wz) = gauss_legendre(QUADRATURE, 0.0, h);
        let (xs, wx) = gauss_legendre(QUADRATURE, 0.0, l);
        let mut load = Load::default();
        for (&z, &w) in zs.iter().zip(&wz) {
            // Left wall: the fluid pushes toward -x; right wall toward +x.
            let (left, right) = (p(0.0, z) * w, p(l, z) * w);
            load.fx += right - left;
            load.moment += (z - zp) * (left - right);
        }
        for (&x, &w) in xs.iter().zip(&wx) {
            let bottom = p(x, 0.0) * w;
            load.fz -= bottom;
            load.moment -= (x - xp) * bottom;
        }
        load
    }
}

/// Force and moment per unit breadth.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Load {
    pub fx: f64,
    pub fz: f64,
    pub moment: f64,
}

/// Damping ratio of mode `mode` from the laminar boundary layers on the bottom, the two end
/// walls and the two side walls of a tank of breadth `breadth` (kinematic viscosity `nu`): the
/// time-mean Stokes-layer dissipation rho U^2 sqrt(nu sigma / 2) / 2 per unit wall area of the
/// mode's tangential velocity amplitude U, over twice sigma times the mode's energy, the
/// estimate of Keulegan (1959, J. Fluid Mech. 6) for standing waves in rectangular basins
/// (clean surface, no contact-line losses).
pub fn boundary_layer_damping(mode: &Mode, basin: &Basin, breadth: f64, nu: f64) -> f64 {
    let (l, h, k, sigma) = (basin.length, basin.depth, mode.k, mode.sigma);
    let sinh2 = (k * h).sinh().powi(2);
    let s2kh = (2.0 * k * h).sinh() / (2.0 * k);
    // Integrals of U^2 over the walls, in units of (sigma beta / sinh(kh))^2 for amplitude beta:
    // bottom b L / 2, end walls 2 b (sinh(2kh) / 4k - h / 2), side walls 2 (L / 2) sinh(2kh) / 2k.
    let walls = breadth * l / 2.0 + breadth * (s2kh - h) + l * s2kh;
    (nu / (2.0 * sigma)).sqrt() * mode.kappa / (breadth * l * sinh2) * walls
}

/// Gauss-Legendre nodes and weights on [a, b] (Newton iteration on the Legendre polynomial).
pub fn gauss_legendre(n: usize, a: f64, b: f64) -> (Vec<f64>, Vec<f64>) {
    let (mut nodes, mut weights) = (vec![0.0; n], vec![0.0; n]);
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    for i in 0..n.div_ceil(2) {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for j in 2..=n {
                let p2 = ((2 * j - 1) as f64 * x * p1 - (j - 1) as f64 * p0) / j as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-15 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        nodes[i] = mid - half * x;
        nodes[n - 1 - i] = mid + half * x;
        weights[i] = half * w;
        weights[n - 1 - i] = half * w;
    }
    (nodes, weights)
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASIN: Basin = Basin {
        length: 1.0,
        depth: 0.3,
        pivot_x: 0.5,
        pivot_z: 0.1,
    };

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let (x, w) = gauss_legendre(7, 0.0, 2.0);
        let integral: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(13)).sum();
        assert!((integral - 2f64.powi(14) / 14.0).abs() < 1e-10 * integral);
    }

    #[test]
    fn stokes_joukowski_meets_the_rigid_rotation_on_the_boundary() {
        let (l, h, xp, zp) = (1.0, 0.3, 0.5, 0.1);
        let d = 1e-6;
        let f = |x: f64, z: f64| BASIN.stokes_joukowski(x, z);
        for z in [0.05, 0.15, 0.25] {
            // Left wall: -d/dx = z - zp; right wall: d/dx = -(z - zp).
            let left = -(f(d, z) - f(0.0, z)) / d;
            let right = (f(l, z) - f(l - d, z)) / d;
            assert!((left - (z - zp)).abs() < 1e-4, "{left}");
            assert!((right + (z - zp)).abs() < 1e-4, "{right}");
        }
        for x in [0.1, 0.45, 0.8] {
            // Bottom: -d/dz = -(x - xp); lid: d/dz = x - xp.
            let bottom = -(f(x, d) - f(x, 0.0)) / d;
            let lid = (f(x, h) - f(x, h - d)) / d;
            assert!((bottom + (x - xp)).abs() < 1e-4, "{bottom}");
            assert!((lid - (x - xp)).abs() < 1e-4, "{lid}");
        }
    }

    #[test]
    fn closed_form_projections_match_quadrature() {
        let (xs, ws) = gauss_legendre(400, 0.0, 1.0);
        for m in BASIN.modes(6, 9.81) {
            let proj = |f: &dyn Fn(f64) -> f64| {
                2.0 * xs
                    .iter()
                    .zip(&ws)
                    .map(|(&x, &w)| w * f(x) * (m.k * x).cos())
                    .sum::<f64>()
            };
            let x_n = proj(&|x| x - 0.5);
            let o_n = proj(&|x| BASIN.stokes_joukowski(x, 0.3));
            assert!(
                (x_n - m.x_projection).abs() < 1e-12,
                "{x_n} {}",
                m.x_projection
            );
            assert!(
                (o_n - m.omega_projection).abs() < 1e-7,
                "{o_n} {}",
                m.omega_projection
            );
        }
    }
}
