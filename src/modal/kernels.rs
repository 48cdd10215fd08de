//! The linear model's inner loops: the roll angle's sine and cosine, every mode's exact update
//! over a sub-step (portable and AVX2, bit for bit the same), and the dot products the outputs
//! are read with.

use super::potential::Mode;
use super::{FIXED_FIELDS, ModeTable};

/// sin and cos of a roll angle.
#[derive(Clone, Copy, Debug)]
pub(super) struct Rotation {
    pub sin: f64,
    pub cos: f64,
}

impl Rotation {
    /// Up to a quarter turn (every roll the linear model is meant for) from the Taylor series
    /// to the 17th and 16th power, whose first omitted terms are below 1e-17 there, summed by
    /// Estrin's scheme (a short chain of dependent operations): a few multiplications where
    /// libm's range reduction costs a step's worth of time. Beyond, libm.
    #[inline]
    pub(super) fn of(theta: f64) -> Self {
        if theta.abs() > std::f64::consts::FRAC_PI_4 {
            let (sin, cos) = theta.sin_cos();
            return Self { sin, cos };
        }
        /// (-1)^k / (2k + 1)! and (-1)^k / (2k)!.
        const SIN: [f64; 9] = [
            1.0,
            -1.0 / 6.0,
            1.0 / 120.0,
            -1.0 / 5040.0,
            1.0 / 362880.0,
            -1.0 / 39916800.0,
            1.0 / 6227020800.0,
            -1.0 / 1307674368000.0,
            1.0 / 355687428096000.0,
        ];
        const COS: [f64; 9] = [
            1.0,
            -1.0 / 2.0,
            1.0 / 24.0,
            -1.0 / 720.0,
            1.0 / 40320.0,
            -1.0 / 3628800.0,
            1.0 / 479001600.0,
            -1.0 / 87178291200.0,
            1.0 / 20922789888000.0,
        ];
        let y = theta * theta;
        let (y2, y4) = (y * y, y * y * (y * y));
        let y8 = y4 * y4;
        let estrin = |c: &[f64; 9]| {
            let pair = |k: usize| c[k] + c[k + 1] * y;
            (pair(0) + pair(2) * y2) + (pair(4) + pair(6) * y2) * y4 + c[8] * y8
        };
        Self {
            sin: theta * estrin(&SIN),
            cos: estrin(&COS),
        }
    }
}

/// Inputs of the sub-step update of a mode: its amplitude and rate at the start and the
/// quadratic fits u0 + u1 s + u2 s^2 of the tilt forcing and a0 + a1 s + a2 s^2 of the angular
/// acceleration.
const STEP_INPUTS: usize = 8;

/// Modes updated together: one vector register of f64 with AVX2.
const LANES: usize = 4;

/// Every mode's exact update over a sub-step of length `h` for forcing quadratic in time: the
/// amplitude and rate at the end as linear combinations of the `STEP_INPUTS`. Stored by blocks
/// of `LANES` modes, per block the weights of each input to the amplitudes and then to the
/// rates, a row of `LANES` each, so that one block is one contiguous run of memory (a
/// per-input array each would need more pointers than there are registers). Lanes past the
/// last mode are zero.
#[derive(Clone, Debug)]
pub(super) struct StepMap {
    pub h: f64,
    /// Whether the CPU has AVX2 (see `step_modes`).
    avx2: bool,
    blocks: Vec<[[f64; LANES]; 2 * STEP_INPUTS]>,
}

impl StepMap {
    /// The exact update of every mode over sub-steps of length `h`.
    pub(super) fn build(h: f64, modes: &[Mode], damping: &[f64], t: &ModeTable) -> Self {
        let n = modes.len();
        let mut map = StepMap {
            h,
            #[cfg(target_arch = "x86_64")]
            avx2: std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(not(target_arch = "x86_64"))]
            avx2: false,
            blocks: vec![[[0.0; LANES]; 2 * STEP_INPUTS]; n.div_ceil(LANES)],
        };
        for (i, (m, &zeta)) in modes.iter().zip(damping).enumerate() {
            // The damped oscillator's transition over h, [y, y'] from [y, y'].
            let (w, zw) = (m.sigma, zeta * m.sigma);
            let wd = w * (1.0 - zeta * zeta).sqrt();
            let (e, (sn, cs)) = ((-zw * h).exp(), (wd * h).sin_cos());
            let pm = [
                [e * (cs + zw / wd * sn), e * sn / wd],
                [-e * w * w / wd * sn, e * (cs - zw / wd * sn)],
            ];
            // The particular solution y_p = p0 + p1 s + p2 s^2 of y'' + zs y' + sigma^2 y
            // = f0 + f1 s + f2 s^2, and the end state from the start (y - y_p, y' - y_p').
            let (inv_s2, zs) = (1.0 / t.sigma2[i], t.zs[i]);
            let respond = |f: [f64; 3]| {
                let p2 = f[2] * inv_s2;
                let p1 = (f[1] - 2.0 * zs * p2) * inv_s2;
                let p0 = (f[0] - 2.0 * p2 - zs * p1) * inv_s2;
                (
                    -pm[0][0] * p0 - pm[0][1] * p1 + p0 + (p1 + p2 * h) * h,
                    -pm[1][0] * p0 - pm[1][1] * p1 + p1 + 2.0 * p2 * h,
                )
            };
            let (block, lane) = (&mut map.blocks[i / LANES], i % LANES);
            let (to_beta, to_rate) = block.split_at_mut(STEP_INPUTS);
            [to_beta[0][lane], to_beta[1][lane]] = pm[0];
            [to_rate[0][lane], to_rate[1][lane]] = pm[1];
            for j in 0..3 {
                let mut unit = [0.0; 3];
                unit[j] = 1.0;
                let (b, r) = respond(unit);
                to_beta[2 + j][lane] = t.by_tilt[i] * b;
                to_rate[2 + j][lane] = t.by_tilt[i] * r;
                to_beta[5 + j][lane] = t.by_rotation[i] * b;
                to_rate[5 + j][lane] = t.by_rotation[i] * r;
            }
        }
        map
    }
}

/// Advances every mode over one sub-step: `w` = [u0, u1, u2, a0, a1, a2], the forcing's
/// quadratic fits. With AVX2 (detected when the step map is built) a block of modes is one
/// vector register; both paths add the same products in the same order, so they agree to the
/// bit.
pub(super) fn step_modes(map: &StepMap, w: [f64; 6], beta: &mut [f64], rate: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if map.avx2 {
        // SAFETY: `avx2` is set only where the CPU has AVX2.
        unsafe { step_modes_avx2(map, w, beta, rate) };
        return;
    }
    let full = beta.len() / LANES;
    for ((block, beta), rate) in map
        .blocks
        .iter()
        .zip(beta.chunks_exact_mut(LANES))
        .zip(rate.chunks_exact_mut(LANES))
    {
        let lanes = |s: &[f64]| -> [f64; LANES] { s.try_into().expect("LANES values") };
        let (y1, v1) = step_block(block, w, lanes(beta), lanes(rate));
        beta.copy_from_slice(&y1);
        rate.copy_from_slice(&v1);
    }
    step_partial_block(map, w, &mut beta[full * LANES..], &mut rate[full * LANES..]);
}

/// The modes past the last whole block (their missing lanes have zero weights).
fn step_partial_block(map: &StepMap, w: [f64; 6], beta: &mut [f64], rate: &mut [f64]) {
    if beta.is_empty() {
        return;
    }
    let (mut y, mut v) = ([0.0; LANES], [0.0; LANES]);
    y[..beta.len()].copy_from_slice(beta);
    v[..rate.len()].copy_from_slice(rate);
    let (y1, v1) = step_block(&map.blocks[map.blocks.len() - 1], w, y, v);
    let m = beta.len();
    beta.copy_from_slice(&y1[..m]);
    rate.copy_from_slice(&v1[..m]);
}

/// One block: `LANES` modes from their amplitudes y and rates v, input by input across the
/// lanes: the amplitudes, the rates, then the forcing's coefficients.
fn step_block(
    block: &[[f64; LANES]; 2 * STEP_INPUTS],
    w: [f64; 6],
    y: [f64; LANES],
    v: [f64; LANES],
) -> ([f64; LANES], [f64; LANES]) {
    let mut y1 = std::array::from_fn(|l| block[0][l] * y[l]);
    let mut v1 = std::array::from_fn(|l| block[STEP_INPUTS][l] * y[l]);
    let mut add = |j: usize, x: [f64; LANES]| {
        for l in 0..LANES {
            y1[l] += block[j][l] * x[l];
            v1[l] += block[STEP_INPUTS + j][l] * x[l];
        }
    };
    add(1, v);
    for (j, &c) in w.iter().enumerate() {
        add(2 + j, [c; LANES]);
    }
    (y1, v1)
}

/// `step_modes` with one AVX2 register per block's amplitudes and one per its rates
/// (multiplies and adds, not fused, to agree with the portable path).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn step_modes_avx2(map: &StepMap, w: [f64; 6], beta: &mut [f64], rate: &mut [f64]) {
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_set1_pd, _mm256_storeu_pd,
    };
    let forcing = w.map(|c| _mm256_set1_pd(c));
    let full = beta.len() / LANES;
    for (b, block) in map.blocks[..full].iter().enumerate() {
        let at = b * LANES;
        // SAFETY: rows are LANES f64 each; at + LANES <= beta.len() == rate.len().
        unsafe {
            let row = |j: usize| _mm256_loadu_pd(block[j].as_ptr());
            let (y, v) = (
                _mm256_loadu_pd(beta.as_ptr().add(at)),
                _mm256_loadu_pd(rate.as_ptr().add(at)),
            );
            let combine = |first: usize| -> __m256d {
                let mut acc = _mm256_mul_pd(row(first), y);
                acc = _mm256_add_pd(acc, _mm256_mul_pd(row(first + 1), v));
                for (j, &f) in forcing.iter().enumerate() {
                    acc = _mm256_add_pd(acc, _mm256_mul_pd(row(first + 2 + j), f));
                }
                acc
            };
            let (y1, v1) = (combine(0), combine(STEP_INPUTS));
            _mm256_storeu_pd(beta.as_mut_ptr().add(at), y1);
            _mm256_storeu_pd(rate.as_mut_ptr().add(at), v1);
        }
    }
    step_partial_block(map, w, &mut beta[full * LANES..], &mut rate[full * LANES..]);
}

/// sum of term(i) for i < n, in `LANES` partial sums: one running sum would make every
/// addition wait for the one before.
#[inline(always)]
pub(super) fn sum_lanes(n: usize, term: impl Fn(usize) -> f64) -> f64 {
    let mut acc = [0.0; LANES];
    let full = n - n % LANES;
    for i in (0..full).step_by(LANES) {
        for (l, a) in acc.iter_mut().enumerate() {
            *a += term(i + l);
        }
    }
    for (a, i) in acc.iter_mut().zip(full..n) {
        *a += term(i);
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// sum of a_i b_i in `LANES` partial sums over whole chunks (no bounds checks, one vector
/// operation each) and the remainder.
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let (ca, cb) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut acc = [0.0; LANES];
    for (x, y) in ca.zip(cb) {
        for l in 0..LANES {
            acc[l] += x[l] * y[l];
        }
    }
    ((acc[0] + acc[1]) + (acc[2] + acc[3])) + tail
}

pub(super) fn dot3(a: &[f64], b: &[f64; FIXED_FIELDS]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
