//! Time-series statistics shared by the physics tests and the accuracy study.

/// Arithmetic mean.
pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Least-squares fit of a damped oscillation y = exp(-d t) (A cos wt + B sin wt) + C: grid
/// search over the period and decay rate, linear least squares for A, B, C. Returns the period.
pub fn fit_damped_period(t: &[f64], y: &[f64], period_guess: f64) -> f64 {
    fit_damped_coarse(t, y, period_guess).period
}

/// A fitted damped oscillation exp(-decay t) (A cos 2 pi t / period + B sin ...) + C.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampedFit {
    /// \[s\]
    pub period: f64,
    /// \[1/s\]
    pub decay: f64,
}

impl DampedFit {
    /// The damping ratio decay / omega (light damping).
    pub fn damping_ratio(&self) -> f64 {
        self.decay * self.period / (2.0 * std::f64::consts::PI)
    }
}

/// The fit `coarse` of [`fit_damped_coarse`] (with the same `period_guess`), refined around
/// its optimum to a decay rate within 0.001 /s: the coarse grid's 0.1 /s steps are a damping
/// ratio of about 0.02 at 1 s periods.
pub fn refine_damped(t: &[f64], y: &[f64], coarse: DampedFit, period_guess: f64) -> DampedFit {
    let period_step = 0.8 * period_guess / 400.0;
    let mut best = (f64::INFINITY, coarse);
    for pk in -20..=20 {
        let period = coarse.period + 0.1 * period_step * pk as f64;
        for dk in 0..=200 {
            let decay = (coarse.decay - 0.1).max(0.0) + 0.001 * dk as f64;
            let Some(res) = residual(t, y, period, decay) else {
                continue;
            };
            if res < best.0 {
                best = (res, DampedFit { period, decay });
            }
        }
    }
    best.1
}

/// The grid search of [`fit_damped_period`]: periods 0.6-1.4 times the guess in 400 steps,
/// decay rates 0-3 /s in steps of 0.1 /s.
pub fn fit_damped_coarse(t: &[f64], y: &[f64], period_guess: f64) -> DampedFit {
    let mut best = (
        f64::INFINITY,
        DampedFit {
            period: period_guess,
            decay: 0.0,
        },
    );
    for pk in 0..=400 {
        let period = period_guess * (0.6 + 0.8 * pk as f64 / 400.0);
        for dk in 0..=30 {
            let decay = 0.1 * dk as f64;
            let Some(res) = residual(t, y, period, decay) else {
                continue;
            };
            if res < best.0 {
                best = (res, DampedFit { period, decay });
            }
        }
    }
    best.1
}

/// Sum of squared residuals of the best A, B, C at this period and decay rate.
fn residual(t: &[f64], y: &[f64], period: f64, d: f64) -> Option<f64> {
    let t0 = t[0];
    let w = 2.0 * std::f64::consts::PI / period;
    // Normal equations of the 3-parameter linear fit.
    let mut m = [[0.0f64; 3]; 3];
    let mut r = [0.0f64; 3];
    let basis = |tt: f64| {
        let e = (-d * (tt - t0)).exp();
        [e * (w * (tt - t0)).cos(), e * (w * (tt - t0)).sin(), 1.0]
    };
    for (&tt, &yy) in t.iter().zip(y) {
        let b = basis(tt);
        for i in 0..3 {
            r[i] += b[i] * yy;
            for j in 0..3 {
                m[i][j] += b[i] * b[j];
            }
        }
    }
    let c = solve3(m, r)?;
    Some(
        t.iter()
            .zip(y)
            .map(|(&tt, &yy)| {
                let b = basis(tt);
                (yy - c[0] * b[0] - c[1] * b[1] - c[2] * b[2]).powi(2)
            })
            .sum(),
    )
}

fn solve3(m: [[f64; 3]; 3], r: [f64; 3]) -> Option<[f64; 3]> {
    let det = |a: [[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let d = det(m);
    if d.abs() < 1e-300 {
        return None;
    }
    let mut out = [0.0; 3];
    for (k, o) in out.iter_mut().enumerate() {
        let mut a = m;
        for i in 0..3 {
            a[i][k] = r[i];
        }
        *o = det(a) / d;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lightly_damped_oscillation_gives_back_its_period_and_decay() {
        let (period, decay) = (1.3, 0.143);
        let w = 2.0 * std::f64::consts::PI / period;
        let t: Vec<f64> = (0..400).map(|k| 4.0 + 0.01 * k as f64).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&tt| 0.02 + 0.5 * (-decay * (tt - 4.0)).exp() * (w * tt + 0.4).cos())
            .collect();
        let fit = refine_damped(&t, &y, fit_damped_coarse(&t, &y, 1.2), 1.2);
        assert!((fit.period - period).abs() < 2e-3, "{fit:?}");
        assert!((fit.decay - decay).abs() < 2e-3, "{fit:?}");
        let zeta = decay / w;
        assert!((fit.damping_ratio() - zeta).abs() < 5e-4, "{fit:?}");
    }
}
