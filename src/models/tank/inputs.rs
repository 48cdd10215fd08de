//! The motion inputs and how the walls follow them within a communication step: the pose runs
//! along a cubic Hermite curve from the walls' pose and velocity at the step start to a target
//! at the step end. The target comes from the input and its derivatives
//! (fmi2SetRealInputDerivatives, orders 1 and 2) when the master gives them, else from the
//! polynomial through the last input samples (up to quadratic). The walls are therefore C1 in
//! time: no jump at a step boundary, so no fake impact pressure.

use crate::mps::kinematics::{TankKinematics, TankPose};
use crate::state_bytes::{Reader, StateError, Writer};

/// Input samples kept for extrapolation (the newest is the current input).
const HISTORY: usize = 3;

/// Largest roll angle a ship's tank plausibly reaches \[rad\] (57 degrees): beyond, likely an
/// angle in degrees.
pub const PLAUSIBLE_ROLL: f64 = 1.0;
/// Largest plausible roll rate \[rad/s\] (170 degrees per second).
pub const PLAUSIBLE_ROLL_RATE: f64 = 3.0;
/// Largest plausible speed of sway or heave \[m/s\]: beyond, likely millimetres as metres.
pub const PLAUSIBLE_SPEED: f64 = 20.0;

/// The inputs' names, in axis order.
pub const NAMES: [&str; 3] = ["motion.x", "motion.z", "motion.theta"];

/// The inputs `motion.x`, `motion.z`, `motion.theta`, their derivatives for the next step and
/// the samples of past steps.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MotionInput {
    value: [f64; 3],
    /// First and second derivatives set for the next step (None = not given).
    derivative: [[Option<f64>; 2]; 3],
    /// (time, input) at past step starts, newest last.
    history: Vec<(f64, [f64; 3])>,
}

impl MotionInput {
    pub fn value(&self, axis: usize) -> f64 {
        self.value[axis]
    }

    /// A new value; without derivatives in the same instant the step extrapolates.
    pub fn set(&mut self, axis: usize, value: f64) {
        self.value[axis] = value;
        self.derivative[axis] = [None; 2];
    }

    /// The n-th derivative (1 or 2) of an input at the start of the next step.
    pub fn set_derivative(&mut self, axis: usize, order: i32, value: f64) -> Result<(), String> {
        if !(1..=2).contains(&order) {
            return Err(format!("derivative order {order} not supported (1 or 2)"));
        }
        self.derivative[axis][(order - 1) as usize] = Some(value);
        Ok(())
    }

    /// The kinematics to start from: the inputs with their derivatives (0 where not given).
    pub fn start_kinematics(&self) -> TankKinematics {
        let d = |k: usize, o: usize| self.derivative[k][o].unwrap_or(0.0);
        TankKinematics {
            pose: TankPose::new(self.value[0], self.value[1], self.value[2]),
            velocity: TankPose::new(d(0, 0), d(1, 0), d(2, 0)),
            acceleration: TankPose::new(d(0, 1), d(1, 1), d(2, 1)),
        }
    }

    /// Forgets past samples (at initialisation).
    pub fn clear_history(&mut self) {
        self.history.clear();
    }

    /// Records the step from `t` as taken: its input becomes a sample, its derivatives are used.
    pub fn step_taken(&mut self, t: f64) {
        self.history.push((t, self.value));
        if self.history.len() > HISTORY {
            self.history.remove(0);
        }
        self.derivative = [[None; 2]; 3];
    }

    /// Target pose and velocity at time `t1` for a step from `t0`: from the derivatives where
    /// given, else from the polynomial through the samples before `t0` and the current input.
    pub fn target(&self, t0: f64, t1: f64) -> ([f64; 3], [f64; 3]) {
        let h = t1 - t0;
        // The same times for every coordinate, so the polynomial's weights are computed once.
        let mut times = [t0; HISTORY];
        let mut samples = [self.value; HISTORY];
        let past = self.history.iter().filter(|(t, _)| *t < t0 - 1e-12);
        let available = past.clone().count();
        let kept = available.min(HISTORY - 1);
        for (slot, (t, x)) in past.skip(available - kept).enumerate() {
            (times[slot], samples[slot]) = (*t, *x);
        }
        (times[kept], samples[kept]) = (t0, self.value);
        let weights = lagrange_weights(&times[..=kept], t1);
        let mut pos = [0.0; 3];
        let mut vel = [0.0; 3];
        for d in 0..3 {
            let derivs = self.derivative[d];
            if derivs[0].is_some() || derivs[1].is_some() {
                let (v, a) = (derivs[0].unwrap_or(0.0), derivs[1].unwrap_or(0.0));
                pos[d] = self.value[d] + v * h + 0.5 * a * h * h;
                vel[d] = v + a * h;
                continue;
            }
            for (x, (w, dw)) in samples.iter().zip(&weights[..=kept]) {
                pos[d] += w * x[d];
                vel[d] += dw * x[d];
            }
        }
        (pos, vel)
    }

    /// Per input, what makes the step from `t0` implausible for a ship (a roll angle or a rate
    /// beyond the limits above, from the derivative if given, else from the last sample), as
    /// a message naming the input and the likely unit mistake.
    pub fn implausible(&self, t0: f64) -> [Option<String>; 3] {
        let last = self.history.iter().rev().find(|(t, _)| *t < t0 - 1e-12);
        std::array::from_fn(|axis| {
            let value = self.value[axis];
            let rate = self.derivative[axis][0]
                .or_else(|| last.map(|(t, x)| (value - x[axis]) / (t0 - t)));
            let name = NAMES[axis];
            if axis == 2 {
                if value.abs() > PLAUSIBLE_ROLL {
                    return Some(format!(
                        "{name} = {value} rad ({:.0} degrees) is beyond any ship's roll: an angle \
                         in degrees? It takes radians",
                        value.to_degrees()
                    ));
                }
                if let Some(r) = rate.filter(|r| r.abs() > PLAUSIBLE_ROLL_RATE) {
                    return Some(format!(
                        "{name} changes at {r:.3} rad/s ({:.0} degrees/s), beyond any ship's roll \
                         rate ({PLAUSIBLE_ROLL_RATE} rad/s): an angle in degrees? It takes radians",
                        r.to_degrees()
                    ));
                }
            } else if let Some(r) = rate.filter(|r| r.abs() > PLAUSIBLE_SPEED) {
                return Some(format!(
                    "{name} changes at {r:.3} m/s, beyond any ship's speed of sway or heave \
                     ({PLAUSIBLE_SPEED} m/s): millimetres given as metres? It takes metres"
                ));
            }
            None
        })
    }

    pub fn write(&self, w: &mut Writer) {
        for x in self.value {
            w.f64(x);
        }
        for d in self.derivative {
            for o in d {
                w.u8(o.is_some() as u8);
                w.f64(o.unwrap_or(0.0));
            }
        }
        w.u8(self.history.len() as u8);
        for (t, x) in &self.history {
            w.f64(*t);
            x.iter().for_each(|v| w.f64(*v));
        }
    }

    pub fn read(r: &mut Reader) -> Result<Self, StateError> {
        let mut input = Self::default();
        for x in &mut input.value {
            *x = r.f64()?;
        }
        for d in &mut input.derivative {
            for o in d.iter_mut() {
                let some = r.u8()? != 0;
                let v = r.f64()?;
                *o = some.then_some(v);
            }
        }
        let n = r.u8()? as usize;
        if n > HISTORY {
            return Err(StateError(format!("{n} input samples, at most {HISTORY}")));
        }
        for _ in 0..n {
            let t = r.f64()?;
            input.history.push((t, [r.f64()?, r.f64()?, r.f64()?]));
        }
        Ok(input)
    }
}

/// Weights of the Lagrange polynomial through samples at `times` (at most HISTORY), for its
/// value and its derivative at `t`.
fn lagrange_weights(times: &[f64], t: f64) -> [(f64, f64); HISTORY] {
    let mut weights = [(0.0, 0.0); HISTORY];
    for (i, &ti) in times.iter().enumerate() {
        // prod_(j != i) (t - t_j) and its derivative by the product rule, over the one
        // denominator prod_(j != i) (t_i - t_j): a division per sample, not per pair.
        let (mut num, mut dnum, mut den) = (1.0, 0.0, 1.0);
        for (j, &tj) in times.iter().enumerate() {
            if j != i {
                dnum = dnum * (t - tj) + num;
                num *= t - tj;
                den *= ti - tj;
            }
        }
        let inv = 1.0 / den;
        weights[i] = (num * inv, dnum * inv);
    }
    weights
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Steps of `h` from 0 with each input following `f`, as a master without derivatives
    /// sets them; returns the input as it stands before the step from `t`.
    fn sampled(f: impl Fn(f64) -> f64, h: f64, t: f64) -> MotionInput {
        let mut input = MotionInput::default();
        let n = (t / h).round() as usize;
        for k in 0..n {
            let tk = k as f64 * h;
            for axis in 0..3 {
                input.set(axis, f(tk) * (axis + 1) as f64);
            }
            input.step_taken(tk);
        }
        for axis in 0..3 {
            input.set(axis, f(t) * (axis + 1) as f64);
        }
        input
    }

    #[test]
    fn the_first_step_holds_the_input_and_then_the_samples_extrapolate_a_quadratic_exactly() {
        let f = |t: f64| 0.3 - 0.5 * t + 2.0 * t * t;
        let df = |t: f64| -0.5 + 4.0 * t;
        let first = sampled(f, 0.1, 0.0);
        assert_eq!(
            first.target(0.0, 0.1),
            ([f(0.0), 2.0 * f(0.0), 3.0 * f(0.0)], [0.0; 3])
        );
        let (h, t) = (0.05, 0.4);
        let input = sampled(f, h, t);
        let (pos, vel) = input.target(t, t + h);
        for axis in 0..3 {
            let s = (axis + 1) as f64;
            assert!((pos[axis] - s * f(t + h)).abs() < 1e-12, "{pos:?}");
            assert!((vel[axis] - s * df(t + h)).abs() < 1e-11, "{vel:?}");
        }
        // Two samples: the line through them.
        let two = sampled(|t| 1.0 + 3.0 * t, 0.1, 0.1);
        let (pos, vel) = two.target(0.1, 0.2);
        assert!((pos[0] - 1.6).abs() < 1e-12 && (vel[0] - 3.0).abs() < 1e-12);
    }

    #[test]
    fn derivatives_replace_the_extrapolation_for_one_step_and_a_new_value_clears_them() {
        let mut input = sampled(|t| t * t, 0.1, 0.3);
        input.set_derivative(0, 1, 2.0).unwrap();
        input.set_derivative(0, 2, -4.0).unwrap();
        let (pos, vel) = input.target(0.3, 0.4);
        let x = 0.09;
        assert!((pos[0] - (x + 2.0 * 0.1 - 2.0 * 0.01)).abs() < 1e-12);
        assert!((vel[0] - (2.0 - 0.4)).abs() < 1e-12);
        // The other inputs still extrapolate their samples.
        assert!((pos[1] - 2.0 * 0.16).abs() < 1e-12);
        assert_eq!(
            input.start_kinematics().acceleration,
            TankPose::new(-4.0, 0.0, 0.0)
        );
        assert!(input.set_derivative(0, 3, 1.0).is_err());
        input.set(0, 0.09);
        assert_eq!(
            input.target(0.3, 0.4),
            sampled(|t| t * t, 0.1, 0.3).target(0.3, 0.4)
        );
        input.set_derivative(0, 1, 2.0).unwrap();
        input.step_taken(0.3);
        assert_eq!(input.derivative, [[None; 2]; 3], "used for one step only");
    }

    #[test]
    fn degrees_or_millimetres_are_named_as_likely_unit_mistakes_and_ship_motion_is_not() {
        // A ship rolling 20 degrees at 10 s and swaying 2 m at 10 s, sampled every 10 ms.
        let roll = |t: f64| 20f64.to_radians() * (0.2 * std::f64::consts::PI * t).sin();
        let ship = sampled(roll, 0.01, 2.0);
        assert_eq!(ship.implausible(2.0), [None, None, None]);
        // 5 typed for 5 degrees.
        let mut input = ship.clone();
        input.set(2, 5.0);
        let [_, _, theta] = input.implausible(2.0);
        let theta = theta.expect("a warning");
        assert!(
            theta.contains("motion.theta") && theta.contains("degrees"),
            "{theta}"
        );
        // A roll that jumps 2 degrees in 10 ms, as a master's degrees-per-step would.
        let mut fast = ship.clone();
        fast.set(2, roll(2.0) + 0.035);
        assert!(fast.implausible(2.0)[2].as_ref().unwrap().contains("rad/s"));
        // 30 mm typed as 30 m within a step.
        let mut sway = ship.clone();
        sway.set(0, sway.value(0) + 30.0);
        let x = sway.implausible(2.0)[0].clone().expect("a warning");
        assert!(x.contains("motion.x") && x.contains("millimetres"), "{x}");
        // A derivative speaks for itself.
        let mut said = ship.clone();
        said.set_derivative(1, 1, 25.0).unwrap();
        assert!(said.implausible(2.0)[1].is_some());
    }

    #[test]
    fn the_input_state_round_trips_and_bad_bytes_are_refused() {
        let mut input = sampled(|t| t.sin(), 0.01, 0.05);
        input.set_derivative(2, 2, 0.5).unwrap();
        let mut w = Writer::default();
        input.write(&mut w);
        let bytes = w.into_bytes();
        let back = MotionInput::read(&mut Reader::new(&bytes)).unwrap();
        assert_eq!(back, input);
        assert!(MotionInput::read(&mut Reader::new(&bytes[..bytes.len() - 3])).is_err());
    }
}
