//! Where the tank frame is at one instant and how it moves, in 2 or 3 dimensions: the rigid
//! transform a particle model places its walls by and measures relative motion in.
//!
//! A tank-frame point q sits at `origin + pivot + R (q - pivot)` in the inertial frame; the
//! tank's material point there moves at `v + W R (q - pivot)` and accelerates at
//! `a + (dW/dt + W W) R (q - pivot)`, with v and a the pivot's velocity and acceleration and
//! W = (dR/dt) R^T the angular velocity as a skew matrix (W r = omega x r in 3D). One form for
//! both dimensions: 2D kinematics ([`TankKinematics`]) and six-degree-of-freedom kinematics
//! ([`SixDofKinematics`]) each give one.

use super::Vec2;
use super::kinematics::{TankKinematics, TankPose};
use super::six_dof::{SixDofKinematics, SixDofPose};
use nalgebra::{SMatrix, SVector};

/// A D-dimensional vector.
pub type VecD<const D: usize> = SVector<f64, D>;
/// A D x D matrix.
pub type MatD<const D: usize> = SMatrix<f64, D, D>;

/// The tank frame's placement and rates at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement<const D: usize> {
    /// Inertial displacement of the tank-frame origin \[m\].
    pub origin: VecD<D>,
    /// The point the tank rotates about, tank frame \[m\].
    pub pivot: VecD<D>,
    /// Tank-frame axes in inertial coordinates (columns).
    pub rotation: MatD<D>,
    /// Velocity of the pivot \[m/s\].
    pub velocity: VecD<D>,
    /// Acceleration of the pivot \[m/s2\].
    pub acceleration: VecD<D>,
    /// Angular velocity as a skew matrix, inertial frame \[1/s\].
    pub spin: MatD<D>,
    /// Its time derivative \[1/s2\].
    pub spin_rate: MatD<D>,
}

impl<const D: usize> Placement<D> {
    /// Rotates a tank-frame vector into the inertial frame.
    #[inline]
    pub fn rotate_to_inertial(&self, v: VecD<D>) -> VecD<D> {
        self.rotation * v
    }

    /// Rotates an inertial vector into the tank frame.
    #[inline]
    pub fn rotate_to_tank(&self, v: VecD<D>) -> VecD<D> {
        self.rotation.tr_mul(&v)
    }

    /// Inertial position of the tank-frame point `q`.
    #[inline]
    pub fn to_inertial(&self, q: VecD<D>) -> VecD<D> {
        self.origin + self.pivot + self.rotate_to_inertial(q - self.pivot)
    }

    /// Tank-frame coordinates of the inertial point `p`.
    #[inline]
    pub fn to_tank(&self, p: VecD<D>) -> VecD<D> {
        self.pivot + self.rotate_to_tank(p - self.origin - self.pivot)
    }

    /// Inertial velocity of the tank's material point at tank-frame position `q`.
    #[inline]
    pub fn velocity_of(&self, q: VecD<D>) -> VecD<D> {
        self.velocity + self.spin * self.rotate_to_inertial(q - self.pivot)
    }

    /// Inertial acceleration of the tank's material point at tank-frame position `q`: the
    /// pivot's, plus the angular acceleration's and the centripetal terms.
    #[inline]
    pub fn acceleration_of(&self, q: VecD<D>) -> VecD<D> {
        let arm = self.rotate_to_inertial(q - self.pivot);
        self.acceleration + (self.spin_rate + self.spin * self.spin) * arm
    }

    /// Inertial velocity of the tank's material point that sits at inertial position `p`.
    #[inline]
    pub fn velocity_at_inertial(&self, p: VecD<D>) -> VecD<D> {
        self.velocity_of(self.to_tank(p))
    }
}

/// The moment of force `f` acting at lever arm `arm` as the skew matrix f arm^T - arm f^T, laid
/// out as the spin is: in 2D its (1, 0) entry is the moment turning +x toward +z, in 3D its axial
/// vector is arm x f.
#[inline]
pub fn moment_bivector<const D: usize>(arm: VecD<D>, f: VecD<D>) -> MatD<D> {
    f * arm.transpose() - arm * f.transpose()
}

/// The axial vector (x, y, z) of a 3D skew matrix: the moment or angular velocity it stands for.
#[inline]
pub fn axial(m: &MatD<3>) -> VecD<3> {
    VecD::<3>::new(m[(2, 1)], m[(0, 2)], m[(1, 0)])
}

/// The skew matrix of a 3D vector w: skew(w) r = w x r.
#[inline]
pub fn skew(w: VecD<3>) -> MatD<3> {
    MatD::<3>::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

/// The entries below the diagonal of a skew matrix, column by column: the 2D rate or moment
/// alone in 2D, the 3D axial vector's components (up to sign and order) in 3D.
pub fn below_diagonal<const D: usize>(m: &MatD<D>) -> impl Iterator<Item = &f64> {
    (0..D).flat_map(move |j| (j + 1..D).map(move |i| &m[(i, j)]))
}

/// The skew matrix whose entries below the diagonal are `entries`, in `below_diagonal`'s
/// order.
pub fn skew_from_below_diagonal<const D: usize>(entries: &[f64]) -> MatD<D> {
    let mut m = MatD::<D>::zeros();
    let mut k = 0;
    for j in 0..D {
        for i in j + 1..D {
            m[(i, j)] = entries[k];
            m[(j, i)] = -entries[k];
            k += 1;
        }
    }
    m
}

/// Gravity's acceleration `g` along -z, the last axis.
pub fn down<const D: usize>(g: f64) -> VecD<D> {
    let mut v = VecD::<D>::zeros();
    v[D - 1] = -g;
    v
}

/// A section-plane point (x, z) in D dimensions: (x, z) in 2D, (x, y, z) in 3D.
pub fn from_section<const D: usize>(q: Vec2, y: f64) -> VecD<D> {
    let mut v = VecD::<D>::zeros();
    v[0] = q.x;
    v[D - 1] = q.y;
    if D == 3 {
        v[1] = y;
    }
    v
}

/// The section-plane coordinates (x, z) of a D-dimensional point.
pub fn in_section<const D: usize>(q: VecD<D>) -> Vec2 {
    Vec2::new(q[0], q[D - 1])
}

/// The tank's kinematics at one instant in D dimensions, as a solver reads it: the 2D section's
/// ([`TankKinematics`]) or six degrees of freedom's ([`SixDofKinematics`]). Points are
/// tank-frame positions, `pivot` the point the tank rotates about (tank frame).
pub trait Kinematics<const D: usize>: Copy + std::fmt::Debug + PartialEq + Send + Sync {
    /// The tank at rest at its zero pose.
    const AT_REST: Self;

    fn is_finite(&self) -> bool;

    /// Where the tank frame is and how it moves.
    fn placement(&self, pivot: VecD<D>) -> Placement<D>;

    /// Inertial position of the tank-frame point `q`.
    fn to_inertial(&self, q: VecD<D>, pivot: VecD<D>) -> VecD<D>;

    /// Tank-frame position of the inertial point `p`.
    fn to_tank(&self, p: VecD<D>, pivot: VecD<D>) -> VecD<D>;

    /// Inertial velocity of the tank's material point at tank-frame `q`.
    fn velocity_of(&self, q: VecD<D>, pivot: VecD<D>) -> VecD<D>;

    /// Inertial acceleration of the tank's material point at tank-frame `q`.
    fn acceleration_of(&self, q: VecD<D>, pivot: VecD<D>) -> VecD<D>;

    /// Rotates an inertial vector into the tank frame.
    fn rotate_to_tank(&self, v: VecD<D>) -> VecD<D>;

    /// The pose's coordinates, then their rates, then their accelerations (a saved state's).
    fn coordinates(&self) -> Vec<f64>;

    /// The kinematics of `coordinates` (as many as `coordinates` gives).
    fn from_coordinates(c: &[f64]) -> Self;
}

/// The 2D kinematics' own arithmetic (the placement's gives the same points to rounding).
impl Kinematics<2> for TankKinematics {
    const AT_REST: Self = TankKinematics::AT_REST;

    fn is_finite(&self) -> bool {
        TankKinematics::is_finite(self)
    }

    fn placement(&self, pivot: VecD<2>) -> Placement<2> {
        TankKinematics::placement(self, pivot)
    }

    fn to_inertial(&self, q: VecD<2>, pivot: VecD<2>) -> VecD<2> {
        TankKinematics::to_inertial(self, q, pivot)
    }

    fn to_tank(&self, p: VecD<2>, pivot: VecD<2>) -> VecD<2> {
        TankKinematics::to_tank(self, p, pivot)
    }

    fn velocity_of(&self, q: VecD<2>, pivot: VecD<2>) -> VecD<2> {
        TankKinematics::velocity_of(self, q, pivot)
    }

    fn acceleration_of(&self, q: VecD<2>, pivot: VecD<2>) -> VecD<2> {
        TankKinematics::acceleration_of(self, q, pivot)
    }

    fn rotate_to_tank(&self, v: VecD<2>) -> VecD<2> {
        TankKinematics::rotate_to_tank(self, v)
    }

    fn coordinates(&self) -> Vec<f64> {
        [self.pose, self.velocity, self.acceleration]
            .iter()
            .flat_map(|p| [p.x, p.z, p.theta])
            .collect()
    }

    fn from_coordinates(c: &[f64]) -> Self {
        let pose = |k: usize| TankPose::new(c[3 * k], c[3 * k + 1], c[3 * k + 2]);
        TankKinematics {
            pose: pose(0),
            velocity: pose(1),
            acceleration: pose(2),
        }
    }
}

impl Kinematics<3> for SixDofKinematics {
    const AT_REST: Self = SixDofKinematics::AT_REST;

    fn is_finite(&self) -> bool {
        SixDofKinematics::is_finite(self)
    }

    fn placement(&self, pivot: VecD<3>) -> Placement<3> {
        SixDofKinematics::placement(self, pivot)
    }

    fn to_inertial(&self, q: VecD<3>, pivot: VecD<3>) -> VecD<3> {
        self.placement(pivot).to_inertial(q)
    }

    fn to_tank(&self, p: VecD<3>, pivot: VecD<3>) -> VecD<3> {
        self.placement(pivot).to_tank(p)
    }

    fn velocity_of(&self, q: VecD<3>, pivot: VecD<3>) -> VecD<3> {
        self.placement(pivot).velocity_of(q)
    }

    fn acceleration_of(&self, q: VecD<3>, pivot: VecD<3>) -> VecD<3> {
        self.placement(pivot).acceleration_of(q)
    }

    fn rotate_to_tank(&self, v: VecD<3>) -> VecD<3> {
        self.rotation().transpose() * v
    }

    fn coordinates(&self) -> Vec<f64> {
        [self.pose, self.velocity, self.acceleration]
            .iter()
            .flat_map(|p| p.coordinates())
            .collect()
    }

    fn from_coordinates(c: &[f64]) -> Self {
        let pose = |k: usize| SixDofPose::new(std::array::from_fn(|i| c[6 * k + i]));
        SixDofKinematics {
            pose: pose(0),
            velocity: pose(1),
            acceleration: pose(2),
        }
    }
}

impl TankKinematics {
    /// This 2D motion as a placement of the (x, z) plane about `pivot`.
    pub fn placement(&self, pivot: VecD<2>) -> Placement<2> {
        let (s, c) = self.pose.theta.sin_cos();
        let (omega, alpha) = (self.velocity.theta, self.acceleration.theta);
        let turn = |w: f64| MatD::<2>::new(0.0, -w, w, 0.0);
        Placement {
            origin: VecD::<2>::new(self.pose.x, self.pose.z),
            pivot,
            rotation: MatD::<2>::new(c, -s, s, c),
            velocity: VecD::<2>::new(self.velocity.x, self.velocity.z),
            acceleration: VecD::<2>::new(self.acceleration.x, self.acceleration.z),
            spin: turn(omega),
            spin_rate: turn(alpha),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tank::kinematics::{Harmonic, TankMotion, TankPose};

    #[test]
    fn a_2d_placement_moves_points_as_the_2d_kinematics_do() {
        let m = Harmonic {
            amplitude: TankPose::new(0.05, -0.02, 0.3),
            omega: 4.0,
            ramp: 0.0,
        };
        let (pivot, q) = (VecD::<2>::new(0.5, 0.1), VecD::<2>::new(0.9, 0.4));
        for t in [0.1, 0.45, 1.3] {
            let k = m.kinematics(t);
            let p = k.placement(pivot);
            let x = k.to_inertial(q, pivot);
            assert!((p.to_inertial(q) - x).norm() < 1e-15);
            assert!((p.to_tank(x) - q).norm() < 1e-15);
            assert!((p.velocity_of(q) - k.velocity_of(q, pivot)).norm() < 1e-14);
            assert!((p.acceleration_of(q) - k.acceleration_of(q, pivot)).norm() < 1e-13);
            assert!((p.velocity_at_inertial(x) - k.velocity_at_inertial(x, pivot)).norm() < 1e-14);
            let v = VecD::<2>::new(0.3, -0.7);
            assert!((p.rotate_to_tank(v) - k.rotate_to_tank(v)).norm() < 1e-15);
        }
    }

    #[test]
    fn the_2d_moment_is_the_bivectors_upper_entry_and_the_3d_one_its_axial_vector() {
        let (arm, f) = (VecD::<2>::new(0.4, -0.2), VecD::<2>::new(3.0, 5.0));
        let m = moment_bivector(arm, f);
        assert_eq!(m[(1, 0)], arm.x * f.y - arm.y * f.x);
        assert_eq!(m[(0, 1)], -m[(1, 0)]);
        let (arm, f) = (
            VecD::<3>::new(0.4, -0.2, 0.7),
            VecD::<3>::new(3.0, 5.0, -1.0),
        );
        let m = moment_bivector(arm, f);
        assert!((axial(&m) - arm.cross(&f)).norm() < 1e-14);
        let w = VecD::<3>::new(0.2, -1.1, 0.6);
        assert!((skew(w) * arm - w.cross(&arm)).norm() < 1e-15);
        assert_eq!(axial(&skew(w)), w);
    }
}
