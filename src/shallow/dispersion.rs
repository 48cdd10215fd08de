//! The weakly dispersive correction of the fully nonlinear Green-Naghdi (Serre) equations,
//! added to the shallow-water momentum rate: the shallow-water operator ([`super::flux`]) gives
//! the hydrostatic part, this the non-hydrostatic one, as in the splitting of Bonneton, Chazel,
//! Lannes, Marche & Tissier (2011, J. Comput. Phys. 230).
//!
//! Over the apparent bottom (taken flat in this term; its slope is the effective gravity's
//! tilt, a few degrees) the Green-Naghdi momentum equation reads
//!   (h u)_t + (h u^2 + g h^2 / 2)_x = -g h phi_x + F_x,   F = (h^3 / 3) (A_x - 2 u_x^2),
//! A = u_t + u u_x the columns' acceleration. With A = -g zeta_x + a (zeta = h + phi), the
//! correction D = F_x = h a solves the elliptic equation
//!   h a - (1/3) (h^3 a_x)_x = -(1/3) (h^3 (g zeta_x)_x)_x - (2/3) (h^3 u_x^2)_x,
//! a tridiagonal system on the cells. Its linear waves follow omega^2 = g k^2 h / (1 + (k h)^2
//! / 3), within 0.05 % of linear theory's g k tanh(k h) at k h = 0.5 (the shallow-water
//! equations: 3.6 %).
//!
//! F is a flux, so the correction conserves momentum; its values at the walls are the
//! non-hydrostatic part of the walls' push, and -1.5 F / h the bottom's, the pressure being
//! distributed over the depth as (h^2 - s^2) (centre of pressure 3 h / 8 above the bottom).
//! Near a bore's front (a surface slope within two cells beyond [`BREAKING_SLOPE`]) the
//! correction fades out, smoothly in the slope so that it cannot flicker: the bore breaks and
//! dissipates as the shallow-water equations have it (the slope criterion of Tissier,
//! Bonneton, Marche, Chazel & Lannes 2012, Coastal Eng. 67). Nearly dry cells and their
//! neighbours take none.

use super::flux::{DRY, Fields};

/// The surface slopes |zeta_x| over which the correction fades out at a bore's front: whole
/// below the first (about the 8 degrees at which Tissier et al. end breaking), none above the
/// second.
pub const BREAKING_SLOPE: [f64; 2] = [0.15, 0.3];

/// The correction D to each cell's rate of h u [m^2/s^2], and F at the faces (the
/// non-hydrostatic depth-integrated pressure is -F, per unit density) [m^3/s^2].
#[derive(Clone, Debug, Default)]
pub struct Correction {
    pub d: Vec<f64>,
    /// F at each face k = 0..=n (face k between cells k - 1 and k; 0 and n the walls).
    pub f: Vec<f64>,
    // Scratch: velocity, zeta_x and g zeta_x, the wet flag, the faces, and the tridiagonal system.
    u: Vec<f64>,
    slope: Vec<f64>,
    w: Vec<f64>,
    active: Vec<bool>,
    /// Per face: its share of the correction times h^3 / 3, and F's part known before a.
    share: Vec<f64>,
    known: Vec<f64>,
    lower: Vec<f64>,
    diag: Vec<f64>,
    upper: Vec<f64>,
    a: Vec<f64>,
}

impl Correction {
    /// Computes the correction of the fields `c` into `self`; cells no deeper than
    /// `shallowest` \[m\] and their neighbours take none.
    pub fn compute(&mut self, c: &Fields, shallowest: f64) {
        let n = c.h.len();
        let dx = c.dx;
        self.u.clear();
        self.u
            .extend((0..n).map(|i| if c.h[i] > DRY { c.q[i] / c.h[i] } else { 0.0 }));
        // The surface slope zeta_x at the cells, centred, and g zeta_x; the walls mirror zeta
        // (no slope through them).
        self.slope.clear();
        self.slope.extend((0..n).map(|i| {
            let (l, r) = (i.saturating_sub(1), (i + 1).min(n - 1));
            (c.h[r] + c.phi[r] - c.h[l] - c.phi[l]) / (2.0 * dx)
        }));
        self.w.clear();
        self.w
            .extend(self.slope.iter().zip(c.g).map(|(s, g)| g * s));
        // A cell takes dispersion where it and its neighbours are wet.
        let wet = |i: usize| c.h[i] > shallowest;
        self.active.clear();
        self.active
            .extend((0..n).map(|i| wet(i.saturating_sub(1)) && wet(i) && wet((i + 1).min(n - 1))));
        // Per face k = 0..=n (face k between cells k - 1 and k; the walls' outer cells are the
        // mirror images: h, zeta even; u, g zeta_x and a odd): its share of the correction,
        // fading with the steepest surface slope of the two cells either side so that a bore's
        // front is hydrostatic and breaks, times h^3 / 3 there; and the part of F known
        // before a is.
        let [calm, steep] = BREAKING_SLOPE;
        let face_diff = |v: &[f64], k: usize| {
            if k == 0 {
                2.0 * v[0] / dx
            } else if k == n {
                -2.0 * v[n - 1] / dx
            } else {
                (v[k] - v[k - 1]) / dx
            }
        };
        self.share.clear();
        self.known.clear();
        for k in 0..=n {
            let slope = self.slope[k.saturating_sub(2)..(k + 2).min(n)]
                .iter()
                .fold(0.0f64, |m, s| m.max(s.abs()));
            let share = ((steep - slope) / (steep - calm)).clamp(0.0, 1.0);
            let (l, r) = (k.saturating_sub(1), k.min(n - 1));
            let third_cube = share * (0.5 * (c.h[l] + c.h[r])).powi(3) / 3.0;
            self.share.push(third_cube);
            let ux = face_diff(&self.u, k);
            self.known
                .push(third_cube * (-face_diff(&self.w, k) - 2.0 * ux * ux));
        }
        // h a_i - [H+ (a_{i+1} - a_i) - H- (a_i - a_{i-1})] / dx^2 = rhs_i, H = h^3 / 3 at the
        // face; a wall's mirror gives a_{-1} = -a_0.
        self.lower.clear();
        self.diag.clear();
        self.upper.clear();
        self.a.clear();
        for i in 0..n {
            if !self.active[i] {
                self.lower.push(0.0);
                self.diag.push(1.0);
                self.upper.push(0.0);
                self.a.push(0.0);
                continue;
            }
            let (cl, cr) = (self.share[i] / (dx * dx), self.share[i + 1] / (dx * dx));
            let (wall_l, wall_r) = (i == 0, i + 1 == n);
            self.lower.push(if wall_l { 0.0 } else { -cl });
            self.upper.push(if wall_r { 0.0 } else { -cr });
            self.diag
                .push(c.h[i] + cl * (1.0 + wall_l as u8 as f64) + cr * (1.0 + wall_r as u8 as f64));
            self.a.push((self.known[i + 1] - self.known[i]) / dx);
        }
        solve_tridiagonal(&self.lower, &mut self.diag, &self.upper, &mut self.a);
        // F at each face from a, and D its difference: a conservative correction.
        self.f.clear();
        for k in 0..=n {
            let active = (k > 0 && self.active[k - 1]) || (k < n && self.active[k]);
            self.f.push(if active {
                self.known[k] + self.share[k] * face_diff(&self.a, k)
            } else {
                0.0
            });
        }
        self.d.clear();
        self.d.extend(self.f.windows(2).map(|f| (f[1] - f[0]) / dx));
    }
}

/// Solves the tridiagonal system (lower, diag, upper) x = rhs in place (Thomas; the system is
/// diagonally dominant), leaving x in `rhs`.
fn solve_tridiagonal(lower: &[f64], diag: &mut [f64], upper: &[f64], rhs: &mut [f64]) {
    let n = diag.len();
    for i in 1..n {
        let m = lower[i] / diag[i - 1];
        diag[i] -= m * upper[i - 1];
        rhs[i] -= m * rhs[i - 1];
    }
    rhs[n - 1] /= diag[n - 1];
    for i in (0..n - 1).rev() {
        rhs[i] = (rhs[i] - upper[i] * rhs[i + 1]) / diag[i];
    }
}
