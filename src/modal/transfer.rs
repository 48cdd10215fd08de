//! The linear model's transfer functions: the steady complex amplitude of the force (tank frame)
//! and moment about the pivot per unit amplitude of a harmonic sway, heave or roll, from the same
//! modes, damping and pressure fields the time-domain model steps, without a time-domain run.
//!
//! Under a motion of amplitude 1 at omega the drivers of the pressure fields (see the module's
//! equations) are harmonic: -g_eff,z = g + a_z, g_eff,x = -(a_x + g theta), theta''; each mode
//! answers its forcing -kappa_n (X_n (a_x + g theta) + Omega_n theta'') through
//! 1 / (sigma_n^2 - omega^2 + 2 i zeta_n sigma_n omega), and its pressure coefficient is
//! R_n' = beta_n'' / kappa_n = -omega^2 beta_n / kappa_n.

use super::{FIXED_FIELDS, ModalTank};
use nalgebra::Complex;

/// A degree of freedom of the tank's motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dof {
    /// `motion.x` \[m\].
    Sway,
    /// `motion.z` \[m\].
    Heave,
    /// `motion.theta` \[rad\].
    Roll,
}

impl Dof {
    pub const ALL: [Dof; 3] = [Dof::Sway, Dof::Heave, Dof::Roll];

    pub fn name(self) -> &'static str {
        match self {
            Dof::Sway => "sway",
            Dof::Heave => "heave",
            Dof::Roll => "roll",
        }
    }
}

/// Complex amplitudes of the loads per unit motion amplitude: force along the tank's x and z
/// \[N per m or rad\] and moment about the pivot \[N m per m or rad\].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transfer {
    pub force_x: Complex<f64>,
    pub force_z: Complex<f64>,
    pub moment: Complex<f64>,
}

impl ModalTank {
    /// The loads' steady response to `dof` moving as e^(i omega t) with unit amplitude.
    pub fn transfer(&self, dof: Dof, omega: f64) -> Transfer {
        let g = self.scene.gravity;
        let w2 = omega * omega;
        // The motion's accelerations: sway and heave -omega^2, roll theta'' = -omega^2.
        let (ax, az, theta, alpha) = match dof {
            Dof::Sway => (-w2, 0.0, 0.0, 0.0),
            Dof::Heave => (0.0, -w2, 0.0, 0.0),
            Dof::Roll => (0.0, 0.0, 1.0, -w2),
        };
        let tilt = ax + g * theta;
        let fixed: [f64; FIXED_FIELDS] = [az, -tilt, alpha];
        let t = &self.table;
        let mut coefficients = Vec::with_capacity(self.modes.len());
        for (n, m) in self.modes.iter().enumerate() {
            let forcing = t.by_tilt[n] * tilt + t.by_rotation[n] * alpha;
            let response = Complex::new(t.sigma2[n] - w2, t.zs[n] * omega);
            let beta = Complex::new(forcing, 0.0) / response;
            coefficients.push(-beta * w2 / m.kappa);
        }
        let scale = self.scene.density * self.scene.tank_breadth;
        let load = |field: &[f64]| -> Complex<f64> {
            let (f, modal) = field.split_at(FIXED_FIELDS);
            let steady: f64 = f.iter().zip(&fixed).map(|(a, b)| a * b).sum();
            let waves: Complex<f64> = modal.iter().zip(&coefficients).map(|(a, c)| c * *a).sum();
            (waves + steady) * scale
        };
        let l = &self.field_loads;
        Transfer {
            force_x: load(&l.fx),
            force_z: load(&l.fz),
            moment: load(&l.moment),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modal::ModalSettings;
    use crate::tank::kinematics::TankPose;
    use crate::tank::kinematics::{Harmonic, TankMotion};
    use crate::tank::{SceneConfig, Vec2};

    /// The steady amplitude and phase at omega of `signal` sampled at `times`, by least squares
    /// on sin and cos.
    fn harmonic_fit(times: &[f64], signal: &[f64], omega: f64) -> Complex<f64> {
        let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (t, y) in times.iter().zip(signal) {
            let (s, c) = (omega * t).sin_cos();
            ss += s * s;
            sc += s * c;
            cc += c * c;
            ys += y * s;
            yc += y * c;
        }
        let det = ss * cc - sc * sc;
        let (a, b) = ((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det);
        // y = a sin + b cos = Re((b - i a) e^(i w t)).
        Complex::new(b, -a)
    }

    #[test]
    fn the_transfer_function_is_what_the_time_domain_model_settles_to() {
        // 1 m x 0.6 m, 0.3 m of water, pivot at the bottom centre, damped enough (5 %) that a
        // forced run settles in a few tens of periods.
        let scene = SceneConfig {
            pivot: Vec2::new(0.5, 0.0),
            ..Default::default()
        };
        let settings = ModalSettings {
            damping_ratio: Some(0.05),
            ..Default::default()
        };
        let model = ModalTank::new(scene, settings).unwrap();
        let sigma1 = model.modes()[0].sigma;
        let mut largest = 0.0f64;
        for (dof, amplitude) in [(Dof::Roll, 0.01), (Dof::Sway, 0.005), (Dof::Heave, 0.005)] {
            for ratio in [0.6, 1.0, 1.5] {
                let omega = ratio * sigma1;
                let mut tank = model.clone();
                let pose = match dof {
                    Dof::Sway => TankPose::new(amplitude, 0.0, 0.0),
                    Dof::Heave => TankPose::new(0.0, amplitude, 0.0),
                    Dof::Roll => TankPose::new(0.0, 0.0, amplitude),
                };
                let motion = Harmonic {
                    amplitude: pose,
                    omega,
                    ramp: 0.0,
                };
                let period = 2.0 * std::f64::consts::PI / omega;
                let (h, settle, record) = (period / 64.0, 40.0 * period, 4.0 * period);
                let start = motion.kinematics(0.0);
                tank.place_rigidly(start).unwrap();
                let (mut times, mut fx, mut m) = (Vec::new(), Vec::new(), Vec::new());
                let steps = ((settle + record) / h).round() as usize;
                for k in 1..=steps {
                    let t = k as f64 * h;
                    tank.advance_to(t, &motion).unwrap();
                    if t > settle {
                        let (f, moment) = tank.force_and_moment();
                        // A step mean belongs to the step's middle.
                        times.push(t - 0.5 * h);
                        fx.push(f.x);
                        m.push(moment);
                    }
                }
                let want = model.transfer(dof, omega);
                // The motion is sin(w t) = Re(-i e^(i w t)), and a step mean of e^(i w t) is
                // sinc(w h / 2) times its value at the step's middle.
                let sinc = (0.5 * omega * h).sin() / (0.5 * omega * h);
                let phase = Complex::new(0.0, -1.0);
                for (name, got, want) in [
                    ("force.x", harmonic_fit(&times, &fx, omega), want.force_x),
                    ("moment.y", harmonic_fit(&times, &m, omega), want.moment),
                ] {
                    let want = want * phase * amplitude * sinc;
                    if want.norm() < 1e-6 {
                        continue;
                    }
                    let off = (got - want).norm() / want.norm();
                    largest = largest.max(off);
                    assert!(
                        off < 0.01,
                        "{dof:?} at {ratio} sigma_1, {name}: time domain {got:.5}, transfer \
                         function {want:.5} ({:.2} %)",
                        100.0 * off
                    );
                }
            }
        }
        println!("transfer function against the settled time domain: within {largest:.2e}");
    }
}
