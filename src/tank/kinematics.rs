//! Rigid-body kinematics of the tank: pose, velocity and acceleration at any instant.
//!
//! Tank frame: origin at the inner bottom-left corner, x along the bottom, z up the left wall.
//! A pose (x, z, theta) places the tank frame in the inertial frame: the tank-frame point q maps to
//! `(x, z) + pivot + R(theta) (q - pivot)`, with positive theta turning the tank's +x axis toward
//! +z. Wall particles are always placed from this transform (never integrated).

use super::Vec2;
use super::six_dof::{SixDofKinematics, SixDofPose};

/// Generalised coordinates of the tank (or their first or second time derivatives).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TankPose {
    /// Displacement of the tank-frame origin along inertial x \[m\] (sway/surge).
    pub x: f64,
    /// Displacement along inertial z \[m\] (heave).
    pub z: f64,
    /// Rotation about the pivot \[rad\] (roll/pitch), positive turns +x toward +z.
    pub theta: f64,
}

impl TankPose {
    pub const ZERO: TankPose = TankPose {
        x: 0.0,
        z: 0.0,
        theta: 0.0,
    };

    pub fn new(x: f64, z: f64, theta: f64) -> Self {
        Self { x, z, theta }
    }

    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.z.is_finite() && self.theta.is_finite()
    }
}

/// Pose and its first two time derivatives at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TankKinematics {
    pub pose: TankPose,
    pub velocity: TankPose,
    pub acceleration: TankPose,
}

impl TankKinematics {
    pub const AT_REST: TankKinematics = TankKinematics {
        pose: TankPose::ZERO,
        velocity: TankPose::ZERO,
        acceleration: TankPose::ZERO,
    };

    pub fn is_finite(&self) -> bool {
        self.pose.is_finite() && self.velocity.is_finite() && self.acceleration.is_finite()
    }

    /// Rotates a tank-frame vector into the inertial frame.
    #[inline]
    pub fn rotate_to_inertial(&self, v: Vec2) -> Vec2 {
        let (s, c) = self.pose.theta.sin_cos();
        Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
    }

    /// Rotates an inertial vector into the tank frame.
    #[inline]
    pub fn rotate_to_tank(&self, v: Vec2) -> Vec2 {
        let (s, c) = self.pose.theta.sin_cos();
        Vec2::new(c * v.x + s * v.y, -s * v.x + c * v.y)
    }

    /// Inertial position of the tank-frame point `q`.
    #[inline]
    pub fn to_inertial(&self, q: Vec2, pivot: Vec2) -> Vec2 {
        Vec2::new(self.pose.x, self.pose.z) + pivot + self.rotate_to_inertial(q - pivot)
    }

    /// Tank-frame coordinates of the inertial point `p`.
    #[inline]
    pub fn to_tank(&self, p: Vec2, pivot: Vec2) -> Vec2 {
        pivot + self.rotate_to_tank(p - Vec2::new(self.pose.x, self.pose.z) - pivot)
    }

    /// Inertial velocity of the material point of the tank at tank-frame position `q`.
    #[inline]
    pub fn velocity_of(&self, q: Vec2, pivot: Vec2) -> Vec2 {
        let arm = self.rotate_to_inertial(q - pivot);
        let omega = self.velocity.theta;
        Vec2::new(
            self.velocity.x - omega * arm.y,
            self.velocity.z + omega * arm.x,
        )
    }

    /// Inertial acceleration of the material point of the tank at tank-frame position `q`:
    /// the origin's, plus the angular acceleration's and the centripetal terms about the pivot.
    #[inline]
    pub fn acceleration_of(&self, q: Vec2, pivot: Vec2) -> Vec2 {
        let arm = self.rotate_to_inertial(q - pivot);
        let (omega, alpha) = (self.velocity.theta, self.acceleration.theta);
        Vec2::new(
            self.acceleration.x - alpha * arm.y - omega * omega * arm.x,
            self.acceleration.z + alpha * arm.x - omega * omega * arm.y,
        )
    }

    /// Inertial velocity of the tank's material point that sits at inertial position `p`.
    #[inline]
    pub fn velocity_at_inertial(&self, p: Vec2, pivot: Vec2) -> Vec2 {
        self.velocity_of(self.to_tank(p, pivot), pivot)
    }
}

/// A prescribed tank motion: kinematics at any time, in the plane (`TankKinematics`, the
/// default) or in six degrees of freedom (`SixDofKinematics`). Implementations must be exact
/// (analytic or polynomial), so that walls move smoothly within a step.
pub trait TankMotion<K = TankKinematics>: Sync {
    fn kinematics(&self, t: f64) -> K;

    /// The kinematics at the start, the middle and the end of `[t0, t1]`, what a step of the
    /// linear model samples; a motion may give them more cheaply than three `kinematics` calls.
    fn start_middle_end(&self, t0: f64, t1: f64) -> [K; 3] {
        sampled_start_middle_end(self, t0, t1)
    }
}

/// `TankMotion::start_middle_end` by three `kinematics` calls: the default, and what a motion
/// that answers some intervals more cheaply falls back to for the others.
fn sampled_start_middle_end<K, M: TankMotion<K> + ?Sized>(motion: &M, t0: f64, t1: f64) -> [K; 3] {
    [
        motion.kinematics(t0),
        motion.kinematics(0.5 * (t0 + t1)),
        motion.kinematics(t1),
    ]
}

/// The tank never moves.
#[derive(Clone, Copy, Debug, Default)]
pub struct AtRest;

impl TankMotion for AtRest {
    fn kinematics(&self, _t: f64) -> TankKinematics {
        TankKinematics::AT_REST
    }
}

impl TankMotion<SixDofKinematics> for AtRest {
    fn kinematics(&self, _t: f64) -> SixDofKinematics {
        SixDofKinematics::AT_REST
    }
}

/// Any closure `t -> kinematics` is a motion.
impl<K, F: Fn(f64) -> K + Sync> TankMotion<K> for F {
    fn kinematics(&self, t: f64) -> K {
        self(t)
    }
}

/// Generalised coordinates that scale (a pose, or its rates), and the kinematics they make.
pub trait Coordinates: Copy + Sync {
    type Kinematics;
    fn scaled(&self, k: f64) -> Self;
    fn with_rates(self, velocity: Self, acceleration: Self) -> Self::Kinematics;
}

impl Coordinates for TankPose {
    type Kinematics = TankKinematics;
    fn scaled(&self, k: f64) -> Self {
        TankPose::new(self.x * k, self.z * k, self.theta * k)
    }
    fn with_rates(self, velocity: Self, acceleration: Self) -> TankKinematics {
        TankKinematics {
            pose: self,
            velocity,
            acceleration,
        }
    }
}

impl Coordinates for SixDofPose {
    type Kinematics = SixDofKinematics;
    fn scaled(&self, k: f64) -> Self {
        SixDofPose::new(self.coordinates().map(|c| c * k))
    }
    fn with_rates(self, velocity: Self, acceleration: Self) -> SixDofKinematics {
        SixDofKinematics {
            pose: self,
            velocity,
            acceleration,
        }
    }
}

/// A harmonic motion, amplitude * sin(omega t) in every coordinate at once (a plane pose by
/// default, or six degrees of freedom), switched on smoothly over `ramp` seconds (a half-cosine
/// ramp) so that the walls do not jerk at t = 0.
#[derive(Clone, Copy, Debug)]
pub struct Harmonic<P = TankPose> {
    pub amplitude: P,
    pub omega: f64,
    pub ramp: f64,
}

impl<P: Coordinates> TankMotion<P::Kinematics> for Harmonic<P> {
    fn kinematics(&self, t: f64) -> P::Kinematics {
        let (s, c) = (self.omega * t).sin_cos();
        let w = self.omega;
        // Envelope e(t) and its derivatives.
        let (e, de, dde) = smooth_ramp(t, self.ramp);
        let f = e * s;
        let df = de * s + e * w * c;
        let ddf = dde * s + 2.0 * de * w * c - e * w * w * s;
        let a = &self.amplitude;
        a.scaled(f).with_rates(a.scaled(df), a.scaled(ddf))
    }
}

/// Cubic Hermite pose from (p0, v0) at t0 to (p1, v1) at t0 + h: how a co-simulation step
/// interpolates its inputs (C1 across steps).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HermiteMotion {
    pub t0: f64,
    pub h: f64,
    /// Pose [x, z, theta] and its rate at the start.
    pub p0: [f64; 3],
    pub v0: [f64; 3],
    /// Pose and rate at the end.
    pub p1: [f64; 3],
    pub v1: [f64; 3],
}

impl TankMotion for HermiteMotion {
    fn kinematics(&self, t: f64) -> TankKinematics {
        let h = self.h;
        let inv_h = 1.0 / h;
        let s = ((t - self.t0) * inv_h).clamp(0.0, 1.0);
        let (s2, s3) = (s * s, s * s * s);
        let (h00, h10, h01, h11) = (
            2.0 * s3 - 3.0 * s2 + 1.0,
            s3 - 2.0 * s2 + s,
            -2.0 * s3 + 3.0 * s2,
            s3 - s2,
        );
        let (d00, d10, d01, d11) = (
            6.0 * s2 - 6.0 * s,
            3.0 * s2 - 4.0 * s + 1.0,
            -6.0 * s2 + 6.0 * s,
            3.0 * s2 - 2.0 * s,
        );
        let (a00, a10, a01, a11) = (
            12.0 * s - 6.0,
            6.0 * s - 4.0,
            -12.0 * s + 6.0,
            6.0 * s - 2.0,
        );
        let f = |d: usize| {
            let (p0, v0, p1, v1) = (self.p0[d], self.v0[d] * h, self.p1[d], self.v1[d] * h);
            (
                h00 * p0 + h10 * v0 + h01 * p1 + h11 * v1,
                (d00 * p0 + d10 * v0 + d01 * p1 + d11 * v1) * inv_h,
                (a00 * p0 + a10 * v0 + a01 * p1 + a11 * v1) * (inv_h * inv_h),
            )
        };
        let (x, z, th) = (f(0), f(1), f(2));
        TankKinematics {
            pose: TankPose::new(x.0, z.0, th.0),
            velocity: TankPose::new(x.1, z.1, th.1),
            acceleration: TankPose::new(x.2, z.2, th.2),
        }
    }

    /// Over the whole interval (its ends to 1e-9 of its length: a master's times differ in
    /// their last bits), the cubic's closed forms at s = 0, 1/2 and 1, one division instead of
    /// three Hermite evaluations; a part of it falls back to `kinematics`.
    fn start_middle_end(&self, t0: f64, t1: f64) -> [TankKinematics; 3] {
        let near = |a: f64, b: f64| (a - b).abs() <= 1e-9 * self.h;
        if !near(t0, self.t0) || !near(t1, self.t0 + self.h) {
            return sampled_start_middle_end(self, t0, t1);
        }
        let inv_h = 1.0 / self.h;
        // Per coordinate, [position, rate, acceleration] at the start, the middle and the end.
        let coordinate = |d: usize| {
            let (p0, v0, p1, v1) = (self.p0[d], self.v0[d], self.p1[d], self.v1[d]);
            let slope = (p1 - p0) * inv_h;
            [
                [p0, v0, (6.0 * slope - 4.0 * v0 - 2.0 * v1) * inv_h],
                [
                    0.5 * (p0 + p1) + 0.125 * self.h * (v0 - v1),
                    1.5 * slope - 0.25 * (v0 + v1),
                    (v1 - v0) * inv_h,
                ],
                [p1, v1, (-6.0 * slope + 2.0 * v0 + 4.0 * v1) * inv_h],
            ]
        };
        let c = [coordinate(0), coordinate(1), coordinate(2)];
        let at = |i: usize, q: usize| TankPose::new(c[0][i][q], c[1][i][q], c[2][i][q]);
        std::array::from_fn(|i| TankKinematics {
            pose: at(i, 0),
            velocity: at(i, 1),
            acceleration: at(i, 2),
        })
    }
}

/// Half-cosine ramp from 0 (t <= 0) to 1 (t >= duration) and its first two derivatives.
pub fn smooth_ramp(t: f64, duration: f64) -> (f64, f64, f64) {
    if duration <= 0.0 || t >= duration {
        return (1.0, 0.0, 0.0);
    }
    if t <= 0.0 {
        return (0.0, 0.0, 0.0);
    }
    let k = std::f64::consts::PI / duration;
    (
        0.5 * (1.0 - (k * t).cos()),
        0.5 * k * (k * t).sin(),
        0.5 * k * k * (k * t).cos(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transform_round_trip_and_sign_convention() {
        let k = TankKinematics {
            pose: TankPose::new(0.3, -0.1, 0.2),
            velocity: TankPose::new(1.0, 0.5, 0.7),
            acceleration: TankPose::ZERO,
        };
        let pivot = Vec2::new(0.5, 0.25);
        let q = Vec2::new(0.9, 0.1);
        let back = k.to_tank(k.to_inertial(q, pivot), pivot);
        assert!((back - q).norm() < 1e-14);
        // Positive theta turns +x toward +z.
        let rest = TankKinematics {
            pose: TankPose::new(0.0, 0.0, 0.1),
            ..Default::default()
        };
        let ex = rest.rotate_to_inertial(Vec2::new(1.0, 0.0));
        assert!(ex.y > 0.0);
        // Velocity equals the numerical derivative of the position.
        let h = 1e-6;
        let moved = TankKinematics {
            pose: TankPose::new(0.3 + h * 1.0, -0.1 + h * 0.5, 0.2 + h * 0.7),
            ..k
        };
        let numeric = (moved.to_inertial(q, pivot) - k.to_inertial(q, pivot)) / h;
        assert!((numeric - k.velocity_of(q, pivot)).norm() < 1e-5);
    }

    #[test]
    fn acceleration_is_the_derivative_of_the_velocity() {
        let m = Harmonic {
            amplitude: TankPose::new(0.05, -0.02, 0.3),
            omega: 4.0,
            ramp: 0.0,
        };
        let (pivot, q, h) = (Vec2::new(0.5, 0.1), Vec2::new(0.9, 0.4), 1e-5);
        for t in [0.1, 0.45, 1.3] {
            let numeric = (m.kinematics(t + h).velocity_of(q, pivot)
                - m.kinematics(t - h).velocity_of(q, pivot))
                / (2.0 * h);
            let exact = m.kinematics(t).acceleration_of(q, pivot);
            assert!((numeric - exact).norm() < 1e-6, "{numeric} vs {exact}");
        }
    }

    #[test]
    fn harmonic_derivatives_are_consistent() {
        let m = Harmonic {
            amplitude: TankPose::new(0.05, 0.0, 0.1),
            omega: 3.0,
            ramp: 1.0,
        };
        for &t in &[0.2, 0.7, 1.5] {
            let h = 1e-5;
            let a = m.kinematics(t - h);
            let b = m.kinematics(t + h);
            let k = m.kinematics(t);
            let dv = (b.pose.theta - a.pose.theta) / (2.0 * h);
            let da = (b.velocity.theta - a.velocity.theta) / (2.0 * h);
            assert!((dv - k.velocity.theta).abs() < 1e-6);
            assert!((da - k.acceleration.theta).abs() < 1e-5);
        }
    }

    #[test]
    fn a_six_dof_harmonic_moves_every_coordinate_with_consistent_rates() {
        let m = Harmonic {
            amplitude: SixDofPose::new([0.05, -0.02, 0.01, 0.1, -0.2, 0.3]),
            omega: 3.0,
            ramp: 1.0,
        };
        let h = 1e-5;
        for t in [0.2, 0.7, 1.5] {
            let (a, b, k) = (m.kinematics(t - h), m.kinematics(t + h), m.kinematics(t));
            let rate = |p: &SixDofPose, q: &SixDofPose| {
                let (p, q) = (p.coordinates(), q.coordinates());
                std::array::from_fn::<f64, 6, _>(|c| (q[c] - p[c]) / (2.0 * h))
            };
            let (dv, da) = (rate(&a.pose, &b.pose), rate(&a.velocity, &b.velocity));
            for c in 0..6 {
                assert!((dv[c] - k.velocity.coordinates()[c]).abs() < 1e-6);
                assert!((da[c] - k.acceleration.coordinates()[c]).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn hermite_closed_forms_match_its_evaluation() {
        let m = HermiteMotion {
            t0: 0.25,
            h: 1e-3,
            p0: [0.01, -0.02, 0.05],
            v0: [0.3, 0.1, -0.2],
            p1: [0.0103, -0.0199, 0.0498],
            v1: [0.31, 0.12, -0.21],
        };
        let (t0, t1) = (m.t0, m.t0 + m.h);
        let fast = m.start_middle_end(t0, t1);
        let slow = [
            m.kinematics(t0),
            m.kinematics(0.5 * (t0 + t1)),
            m.kinematics(t1),
        ];
        let pose = |p: TankPose| [p.x, p.z, p.theta];
        for (f, s) in fast.iter().zip(&slow) {
            for (q, scale) in [(0, 1.0), (1, 1e2), (2, 1e5)] {
                let of = |k: &TankKinematics| pose([k.pose, k.velocity, k.acceleration][q]);
                for (a, b) in of(f).iter().zip(of(s)) {
                    assert!((a - b).abs() <= 1e-12 * scale, "{a} against {b}");
                }
            }
        }
        // A part of the interval is sampled by evaluation.
        let part = m.start_middle_end(t0, t0 + 0.5 * m.h);
        assert_eq!(part[2], m.kinematics(t0 + 0.5 * m.h));
    }
}
