//! Structure-of-arrays particle store. Fluid particles come first, then the wall layer that
//! carries pressure, then the dummy layers that only complete the particle number density.

use crate::tank::placement::VecD;

/// Role of a particle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Kind {
    Fluid = 0,
    /// Wall layer touching the fluid: takes part in the pressure equation; sensors read it.
    Wall = 1,
    /// Outer layers: complete the particle number density, carry no pressure.
    Dummy = 2,
}

/// All particles of a scene in D dimensions (z the last axis). Wall and dummy indices are
/// stable for the whole run; the solver re-sorts the fluid particles by cell now and then
/// (memory locality), so a fluid particle is known by its `id`, not by its index.
#[derive(Clone, Debug, PartialEq)]
pub struct Particles<const D: usize = 2> {
    /// Inertial positions \[m\].
    pub position: Vec<VecD<D>>,
    /// Inertial velocities [m/s].
    pub velocity: Vec<VecD<D>>,
    /// Gauge pressure \[Pa\] (0 for dummies).
    pub pressure: Vec<f64>,
    /// Number of the particle when the scene was built (a permutation of 0..len).
    pub id: Vec<u32>,
    /// Number of fluid particles (indices 0..n_fluid).
    pub n_fluid: usize,
    /// Number of wall-layer particles (indices n_fluid..n_fluid + n_wall).
    pub n_wall: usize,
    /// Tank-frame positions of wall and dummy particles (fixed), indexed from n_fluid.
    pub boundary_home: Vec<VecD<D>>,
    /// Outward unit normal (tank frame) of each wall-layer particle; zero at corners, which
    /// represent no wall area.
    pub wall_normal: Vec<VecD<D>>,
    /// The piece of wall surface each wall-layer particle stands for.
    pub wall_patch: Vec<WallPatch>,
}

/// The wall surface a wall-layer particle stands for: its pressure acts on `length` of wall
/// (times the breadth; in 3D, `length` is an area), `depth` in front of it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WallPatch {
    /// The wall's edge: the rectangle's wall (`Wall as usize`) or the outline's edge index (in
    /// 3D also the end faces, [`crate::mps::prism`]).
    pub edge: u32,
    /// Length of wall surface \[m\] (in 3D its area \[m2\]); 0 at a corner, which stands for
    /// none.
    pub length: f64,
    /// Distance from the wall surface to the particle, behind the surface \[m\].
    pub depth: f64,
}

impl<const D: usize> Particles<D> {
    /// Particles at rest in the tank frame: the fluid's, then the boundary's (the wall layer,
    /// one entry of `wall_normal` and `wall_patch` each, then the dummies).
    pub fn at_rest(
        fluid: Vec<VecD<D>>,
        boundary_home: Vec<VecD<D>>,
        wall_normal: Vec<VecD<D>>,
        wall_patch: Vec<WallPatch>,
    ) -> Self {
        let (n_fluid, n_wall) = (fluid.len(), wall_normal.len());
        let mut position = fluid;
        position.extend_from_slice(&boundary_home);
        let n = position.len();
        Self {
            velocity: vec![VecD::<D>::zeros(); n],
            pressure: vec![0.0; n],
            position,
            id: (0..n as u32).collect(),
            n_fluid,
            n_wall,
            boundary_home,
            wall_normal,
            wall_patch,
        }
    }

    pub fn len(&self) -> usize {
        self.position.len()
    }

    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }

    /// Fluid plus wall-layer particles: the ones with a pressure unknown and a neighbour list.
    pub fn n_active(&self) -> usize {
        self.n_fluid + self.n_wall
    }

    #[inline]
    pub fn kind(&self, i: usize) -> Kind {
        if i < self.n_fluid {
            Kind::Fluid
        } else if i < self.n_fluid + self.n_wall {
            Kind::Wall
        } else {
            Kind::Dummy
        }
    }

    /// Puts fluid particle `order[k]` at index k (`order` a permutation of 0..n_fluid).
    pub(crate) fn permute_fluid(&mut self, order: &[u32]) {
        debug_assert_eq!(order.len(), self.n_fluid);
        permute_prefix(&mut self.position, order);
        permute_prefix(&mut self.velocity, order);
        permute_prefix(&mut self.pressure, order);
        permute_prefix(&mut self.id, order);
    }

    /// Tank-frame home position of boundary particle `i` (i >= n_fluid).
    #[inline]
    pub fn home(&self, i: usize) -> VecD<D> {
        self.boundary_home[i - self.n_fluid]
    }
}

/// Puts `v[order[k]]` at index k for k < order.len(); the rest of `v` stays.
pub(crate) fn permute_prefix<T: Copy>(v: &mut [T], order: &[u32]) {
    let moved: Vec<T> = order.iter().map(|&o| v[o as usize]).collect();
    v[..moved.len()].copy_from_slice(&moved);
}
