//! Measurements a naval architect reads off the tank: wall pressures at sensors, the force and
//! moment of the fluid on the tank, free-surface elevation at gauges, and health numbers.

use super::Vec2;
use super::solver::Solver;
use crate::tank::Outline;
use crate::tank::placement::{Kinematics, VecD, down, from_section, in_section};

/// One snapshot of everything measurable.
#[derive(Clone, Debug, PartialEq)]
pub struct Measurements {
    pub time: f64,
    /// Sensor pressures at this instant \[Pa\].
    pub sensor_pressure: Vec<f64>,
    /// Force of the fluid on the tank in the tank frame \[N\] (x along the bottom, z up the wall),
    /// mean over the last advance (impulse / time: what a momentum-conserving coupling needs).
    pub force: Vec2,
    /// Moment of that force about the pivot [N m], positive in the sense of positive theta,
    /// mean over the last advance.
    pub moment: f64,
    /// Wall pressure integrated over the walls at this instant, tank frame \[N\] (a cross-check
    /// of `force`; it carries the particle-scale pressure noise).
    pub pressure_force: Vec2,
    /// Free-surface elevation above the tank bottom at each gauge \[m\].
    pub gauge_elevation: Vec<f64>,
    /// Fluid particles inside the tank (all of them unless something escaped).
    pub fluid_inside: usize,
}

impl Solver {
    /// Measures the current state.
    pub fn measure(&self) -> Measurements {
        let (pressure_force, _) = self.wall_force_and_moment();
        Measurements {
            time: self.time,
            sensor_pressure: self.sensor_pressures(),
            force: self.last.force,
            moment: self.last.planar_moment(),
            pressure_force,
            gauge_elevation: self.gauge_elevations(),
            fluid_inside: self.fluid_inside(),
        }
    }

    /// Pressure integrated over the wall: each wall-layer particle carries its patch of wall
    /// (`WallPatch::length` x breadth) with outward normal n; the fluid pushes the wall along n.
    /// The moment arm is the point on the wall surface in front of the particle.
    pub fn wall_force_and_moment(&self) -> (Vec2, f64) {
        let p = &self.particles;
        let sc = &self.scene;
        let (mut f, mut m) = (Vec2::zeros(), 0.0);
        for i in p.n_fluid..p.n_active() {
            let patch = p.wall_patch[i - p.n_fluid];
            if patch.length == 0.0 {
                continue;
            }
            let nrm = p.wall_normal[i - p.n_fluid];
            let fi = nrm * (p.pressure[i] * patch.length * sc.tank_breadth);
            let arm = p.home(i) - nrm * patch.depth - sc.pivot;
            f += fi;
            m += arm.x * fi.y - arm.y * fi.x;
        }
        (f, m)
    }

    /// Free-surface elevation at tank-frame positions `xs`, read as the gauges read it.
    pub fn surface_elevations(&self, xs: &[f64]) -> Vec<f64> {
        let at: Vec<(f64, f64)> = xs.iter().map(|&x| (x, 0.0)).collect();
        self.surface_elevations_at(&at)
    }

    /// Kinetic energy of the fluid in the inertial frame, for the tank's breadth \[J\].
    pub fn fluid_kinetic_energy(&self) -> f64 {
        let p = &self.particles;
        let v2: f64 = p.velocity[..p.n_fluid]
            .iter()
            .map(|v| v.norm_squared())
            .sum();
        0.5 * self.particle_mass() * v2
    }

    /// Fluid particles inside the tank (tolerance half a spacing; in a shaped section, inside
    /// its box and no deeper in a wall than the wall layer).
    pub fn fluid_inside(&self) -> usize {
        let p = &self.particles;
        let (kin, pivot, sc) = (&self.kinematics, self.scene.pivot, &self.scene);
        let tol = 0.5 * self.spacing();
        let outline = self.outline.as_ref();
        p.position[..p.n_fluid]
            .iter()
            .map(|x| kin.to_tank(*x, pivot))
            .filter(|q| {
                q.x >= -tol
                    && q.x <= sc.tank_length + tol
                    && q.y >= -tol
                    && q.y <= sc.tank_height + tol
                    && outline.is_none_or(|o| !escaped(o, *q, 3.0 * tol))
            })
            .count()
    }

    /// Tank-frame positions of the fluid particles (for plots and VTK output).
    pub fn fluid_positions_tank_frame(&self) -> Vec<Vec2> {
        let p = &self.particles;
        p.position[..p.n_fluid]
            .iter()
            .map(|x| self.kinematics.to_tank(*x, self.scene.pivot))
            .collect()
    }
}

/// Whether a tank-frame point lies deeper than `depth` inside a wall or an internal of a shaped
/// section: through the wall layer, which a fluid particle does not cross.
pub(crate) fn escaped(outline: &Outline, q: Vec2, depth: f64) -> bool {
    !outline.in_domain(q) && outline.nearest_edge(q).1 > depth
}

impl<const D: usize, K: Kinematics<D>> Solver<D, K> {
    /// The fluid's load on each internal (baffle or obstacle) in the section plane, as
    /// [x, z, moment]: the force in the tank frame \[N\] and its moment about the pivot [N m].
    /// The pressure of each of its wall-layer particles is carried to the surface in front of
    /// it, as a sensor carries it (dp/dn = rho (g - a_wall) . n, on the wetted particles), and
    /// acts on the particle's share of the face.
    pub fn internal_loads(&self) -> Vec<[f64; 3]> {
        let n = self.scene.geometry.internals.len();
        let mut loads = vec![[0.0; 3]; n];
        // Called every sub-step: a section without internals has nothing to sum.
        let (Some(outline), true) = (&self.outline, n > 0) else {
            return loads;
        };
        let p = &self.particles;
        let (sc, kin, pivot) = (&self.scene, &self.kinematics, self.pivot());
        let g = down::<D>(sc.gravity);
        for i in p.n_fluid..p.n_active() {
            let patch = p.wall_patch[i - p.n_fluid];
            let Some(edge) = outline.edges.get(patch.edge as usize) else {
                continue;
            };
            if edge.body == 0 || p.pressure[i] <= 0.0 {
                continue;
            }
            let normal = from_section::<D>(edge.normal, 0.0);
            let surface = p.home(i) - normal * patch.depth;
            let g_rel = kin.rotate_to_tank(g - kin.acceleration_of(surface, pivot));
            let dp_dn = sc.density * g_rel.dot(&normal);
            let pressure = (p.pressure[i] - dp_dn * patch.depth).max(0.0);
            let f = in_section(normal * (pressure * patch.length * self.out_of_plane()));
            let arm = in_section(surface) - sc.pivot;
            let load = &mut loads[edge.body - 1];
            load[0] += f.x;
            load[1] += f.y;
            load[2] += arm.x * f.y - arm.y * f.x;
        }
        loads
    }

    /// Free-surface elevation at each gauge from the liquid column above it: every fluid
    /// particle contributes its l0^2 (in 3D l0^3) spread by a hat of half-width 2 l0 centred on
    /// the gauge (in 3D the product of hats along x and y), so the reading is the local water
    /// height like a capacitance probe's, robust to particle disorder (a single particle moves
    /// it by at most l0 / 2). In a shaped section the column stands on the section's bottom at
    /// the gauge and around the internals it meets. In 3D gauge k stands at y =
    /// `gauge_breadth[k]` (B / 2 where missing).
    pub fn gauge_elevations(&self) -> Vec<f64> {
        let sc = &self.scene;
        let at: Vec<(f64, f64)> = sc
            .gauges
            .iter()
            .enumerate()
            .map(|(k, &x)| {
                (
                    x,
                    sc.gauge_breadth
                        .get(k)
                        .copied()
                        .unwrap_or(0.5 * sc.tank_breadth),
                )
            })
            .collect();
        self.surface_elevations_at(&at)
    }

    /// Free-surface elevation at tank-frame points (x, y), read as the gauges read it (y is
    /// ignored in 2D).
    pub fn surface_elevations_at(&self, points: &[(f64, f64)]) -> Vec<f64> {
        let p = &self.particles;
        let (kin, pivot, l0) = (&self.kinematics, self.pivot(), self.spacing());
        let half = 2.0 * l0;
        let hat = |d: f64| (1.0 - d.abs() / half).max(0.0);
        let tank: Vec<VecD<D>> = p.position[..p.n_fluid]
            .iter()
            .map(|x| kin.to_tank(*x, pivot))
            .collect();
        points
            .iter()
            .map(|&(gx, gy)| {
                let column = if D == 2 {
                    tank.iter().map(|q| hat(q[0] - gx)).sum::<f64>() * l0 * l0 / half
                } else {
                    let weights = tank.iter().map(|q| hat(q[0] - gx) * hat(q[1] - gy));
                    weights.sum::<f64>() * l0 * l0 * l0 / (half * half)
                };
                match &self.outline {
                    Some(o) => o.level_above(gx, column),
                    None => column,
                }
            })
            .collect()
    }
}
