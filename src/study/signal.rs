//! Time-series statistics shared by the physics tests and the accuracy study.

/// Arithmetic mean.
pub fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Least-squares fit of a damped oscillation y = exp(-d t) (A cos wt + B sin wt) + C: grid
/// search over the period and decay rate, linear least squares for A, B, C. Returns the period.
pub fn fit_damped_period(t: &[f64], y: &[f64], period_guess: f64) -> f64 {
    let t0 = t[0];
    let mut best = (f64::INFINITY, period_guess);
    for pk in 0..=400 {
        let period = period_guess * (0.6 + 0.8 * pk as f64 / 400.0);
        let w = 2.0 * std::f64::consts::PI / period;
        for dk in 0..=30 {
            let d = 0.1 * dk as f64;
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
            let Some(c) = solve3(m, r) else { continue };
            let res: f64 = t
                .iter()
                .zip(y)
                .map(|(&tt, &yy)| {
                    let b = basis(tt);
                    (yy - c[0] * b[0] - c[1] * b[1] - c[2] * b[2]).powi(2)
                })
                .sum();
            if res < best.0 {
                best = (res, period);
            }
        }
    }
    best.1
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
