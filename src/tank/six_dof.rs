//! Six-degree-of-freedom kinematics of a 3D tank, in the convention ship-motion tools use.
//!
//! Tank frame: origin at the inner bottom corner, x along the length, y along the breadth, z up.
//! A pose is the displacement (x, y, z) of that origin (surge, sway, heave when the tank's x is
//! the ship's) and three rotations about the pivot: roll phi about x, pitch theta about y, yaw
//! psi about z, each right-handed, composed as R = Rz(psi) Ry(theta) Rx(phi) (the z-y-x Euler
//! angles of SNAME and Fossen: yaw first, then pitch, then roll, each about the axis as already
//! turned). A 2D tank's section is the 3D tank's x-z plane, and its rotation theta (turning +x
//! toward +z) is a pitch of -theta ([`SixDofKinematics::from_section`]).

use super::kinematics::TankKinematics;
use super::placement::{MatD, Placement, VecD, skew};

/// Generalised coordinates of the tank (or their first or second time derivatives).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SixDofPose {
    /// Displacement of the tank-frame origin along inertial x, y, z \[m\].
    pub x: f64,
    pub y: f64,
    pub z: f64,
    /// Rotation about x \[rad\], positive turns +y toward +z.
    pub roll: f64,
    /// Rotation about y \[rad\], positive turns +z toward +x.
    pub pitch: f64,
    /// Rotation about z \[rad\], positive turns +x toward +y.
    pub yaw: f64,
}

impl SixDofPose {
    pub const ZERO: SixDofPose = SixDofPose::new([0.0; 6]);

    /// From [x, y, z, roll, pitch, yaw].
    pub const fn new(c: [f64; 6]) -> Self {
        Self {
            x: c[0],
            y: c[1],
            z: c[2],
            roll: c[3],
            pitch: c[4],
            yaw: c[5],
        }
    }

    /// [x, y, z, roll, pitch, yaw].
    pub fn coordinates(&self) -> [f64; 6] {
        [self.x, self.y, self.z, self.roll, self.pitch, self.yaw]
    }

    pub fn is_finite(&self) -> bool {
        self.coordinates().iter().all(|c| c.is_finite())
    }

    fn translation(&self) -> VecD<3> {
        VecD::<3>::new(self.x, self.y, self.z)
    }
}

/// Pose and its first two time derivatives at one instant (the derivatives of the coordinates,
/// not angular velocities: those follow from them).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SixDofKinematics {
    pub pose: SixDofPose,
    pub velocity: SixDofPose,
    pub acceleration: SixDofPose,
}

/// Rotation about one axis (0 = x, 1 = y, 2 = z) by `angle`, right-handed.
fn about(axis: usize, angle: f64) -> MatD<3> {
    let (s, c) = angle.sin_cos();
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut r = MatD::<3>::identity();
    r[(i, i)] = c;
    r[(j, j)] = c;
    r[(j, i)] = s;
    r[(i, j)] = -s;
    r
}

impl SixDofKinematics {
    pub const AT_REST: SixDofKinematics = SixDofKinematics {
        pose: SixDofPose::ZERO,
        velocity: SixDofPose::ZERO,
        acceleration: SixDofPose::ZERO,
    };

    pub fn is_finite(&self) -> bool {
        self.pose.is_finite() && self.velocity.is_finite() && self.acceleration.is_finite()
    }

    /// A 2D tank's motion in its section, the x-z plane: theta is a pitch of -theta.
    pub fn from_section(k: &TankKinematics) -> Self {
        let lift =
            |p: &super::kinematics::TankPose| SixDofPose::new([p.x, 0.0, p.z, 0.0, -p.theta, 0.0]);
        Self {
            pose: lift(&k.pose),
            velocity: lift(&k.velocity),
            acceleration: lift(&k.acceleration),
        }
    }

    /// Tank-frame axes in inertial coordinates: Rz(yaw) Ry(pitch) Rx(roll).
    pub fn rotation(&self) -> MatD<3> {
        let p = &self.pose;
        about(2, p.yaw) * about(1, p.pitch) * about(0, p.roll)
    }

    /// Angular velocity and acceleration, inertial frame. With a = Rz e_y (the pitch axis) and
    /// b = Rz Ry e_x (the roll axis): omega = psi' e_z + theta' a + phi' b; a turns with
    /// psi' e_z and b with psi' e_z + theta' a, which gives the last two terms of omega'.
    pub fn angular_velocity_and_acceleration(&self) -> (VecD<3>, VecD<3>) {
        let (p, v, a) = (&self.pose, &self.velocity, &self.acceleration);
        let rz = about(2, p.yaw);
        let ez = VecD::<3>::z();
        let pitch_axis = rz * VecD::<3>::y();
        let roll_axis = rz * about(1, p.pitch) * VecD::<3>::x();
        let omega = ez * v.yaw + pitch_axis * v.pitch + roll_axis * v.roll;
        let yaw_rate = ez * v.yaw;
        let omega_dot = ez * a.yaw
            + pitch_axis * a.pitch
            + roll_axis * a.roll
            + yaw_rate.cross(&pitch_axis) * v.pitch
            + (yaw_rate + pitch_axis * v.pitch).cross(&roll_axis) * v.roll;
        (omega, omega_dot)
    }

    /// This motion as a placement of the tank about `pivot`.
    pub fn placement(&self, pivot: VecD<3>) -> Placement<3> {
        let (omega, omega_dot) = self.angular_velocity_and_acceleration();
        Placement {
            origin: self.pose.translation(),
            pivot,
            rotation: self.rotation(),
            velocity: self.velocity.translation(),
            acceleration: self.acceleration.translation(),
            spin: skew(omega),
            spin_rate: skew(omega_dot),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tank::kinematics::{Harmonic, TankMotion, TankPose};

    /// Each coordinate a_k sin(w_k t + f_k), with its exact derivatives.
    fn swaying(t: f64) -> SixDofKinematics {
        let amp = [0.05, -0.03, 0.02, 0.3, -0.2, 0.25];
        let w = [3.0, 2.2, 4.1, 1.7, 2.9, 1.3];
        let f = [0.1, 0.7, -0.4, 1.2, 0.3, -0.9];
        let c = |k: usize, d: u32| {
            let ph = w[k] * t + f[k];
            let s = if d.is_multiple_of(2) {
                ph.sin()
            } else {
                ph.cos()
            };
            let sign = if d >= 2 { -1.0 } else { 1.0 };
            sign * amp[k] * w[k].powi(d as i32) * s
        };
        let pose = |d: u32| SixDofPose::new(std::array::from_fn(|k| c(k, d)));
        SixDofKinematics {
            pose: pose(0),
            velocity: pose(1),
            acceleration: pose(2),
        }
    }

    #[test]
    fn each_rotation_is_right_handed_and_the_composition_a_rotation() {
        let turn = |c: [f64; 6]| {
            SixDofKinematics {
                pose: SixDofPose::new(c),
                ..Default::default()
            }
            .rotation()
        };
        let (ex, ey, ez) = (VecD::<3>::x(), VecD::<3>::y(), VecD::<3>::z());
        let small = 0.1;
        assert!(
            (turn([0.0, 0.0, 0.0, small, 0.0, 0.0]) * ey).z > 0.0,
            "roll: +y to +z"
        );
        assert!(
            (turn([0.0, 0.0, 0.0, 0.0, small, 0.0]) * ez).x > 0.0,
            "pitch: +z to +x"
        );
        assert!(
            (turn([0.0, 0.0, 0.0, 0.0, 0.0, small]) * ex).y > 0.0,
            "yaw: +x to +y"
        );
        let r = swaying(0.8).rotation();
        assert!((r.transpose() * r - MatD::<3>::identity()).norm() < 1e-14);
        assert!((r.determinant() - 1.0).abs() < 1e-14);
        // Yaw is applied last: it turns the already pitched and rolled tank about inertial z.
        let (roll, pitch, yaw) = (0.2, -0.3, 0.4);
        let composed = turn([0.0, 0.0, 0.0, roll, pitch, yaw]);
        let rolled = turn([0.0, 0.0, 0.0, roll, 0.0, 0.0]);
        let pitched = turn([0.0, 0.0, 0.0, 0.0, pitch, 0.0]);
        let yawed = turn([0.0, 0.0, 0.0, 0.0, 0.0, yaw]);
        assert!((composed - yawed * pitched * rolled).norm() < 1e-15);
    }

    #[test]
    fn velocities_and_accelerations_are_the_derivatives_of_the_placement() {
        let (pivot, q, h) = (
            VecD::<3>::new(0.5, 0.2, 0.1),
            VecD::<3>::new(0.9, -0.1, 0.4),
            1e-5,
        );
        for t in [0.1, 0.45, 1.3] {
            let at = |t: f64| swaying(t).placement(pivot);
            let p = at(t);
            let v_numeric = (at(t + h).to_inertial(q) - at(t - h).to_inertial(q)) / (2.0 * h);
            assert!((v_numeric - p.velocity_of(q)).norm() < 1e-8, "at {t}");
            let a_numeric = (at(t + h).velocity_of(q) - at(t - h).velocity_of(q)) / (2.0 * h);
            assert!((a_numeric - p.acceleration_of(q)).norm() < 1e-7, "at {t}");
            let w_numeric = (at(t + h).spin - at(t - h).spin) / (2.0 * h);
            assert!((w_numeric - p.spin_rate).norm() < 1e-7, "at {t}");
            let x = p.to_inertial(q);
            assert!((p.to_tank(x) - q).norm() < 1e-15);
        }
    }

    #[test]
    fn a_2d_motion_lifted_into_3d_moves_the_section_as_in_2d() {
        let m = Harmonic {
            amplitude: TankPose::new(0.05, -0.02, 0.3),
            omega: 4.0,
            ramp: 0.0,
        };
        let (pivot2, q2) = (VecD::<2>::new(0.5, 0.1), VecD::<2>::new(0.9, 0.4));
        let lift = |v: VecD<2>, y: f64| VecD::<3>::new(v.x, y, v.y);
        for t in [0.1, 0.45, 1.3] {
            let (k2, y) = (m.kinematics(t), 0.37);
            let p2 = k2.placement(pivot2);
            let p3 = SixDofKinematics::from_section(&k2).placement(lift(pivot2, 0.0));
            let q3 = lift(q2, y);
            assert!((p3.to_inertial(q3) - lift(p2.to_inertial(q2), y)).norm() < 1e-15);
            assert!((p3.velocity_of(q3) - lift(p2.velocity_of(q2), 0.0)).norm() < 1e-14);
            let a2 = lift(p2.acceleration_of(q2), 0.0);
            assert!((p3.acceleration_of(q3) - a2).norm() < 1e-13);
        }
    }
}
