//! Wall pressure sensors: the wall-layer particles a transducer face covers, and the pressure
//! they give at the wall surface itself.
//!
//! The face is a segment of the wall centred on the sensor point. The wall pressure between two
//! wall particles is interpolated linearly, and the sensor reads its mean over the face; so each
//! wall particle weighs in with the integral of its hat function over the face. The reading is
//! exact for a pressure that varies linearly along the wall wherever the point lies between the
//! particles (an equal-weight mean of the particles near the point is not: off-centre, it reads
//! the pressure of a point up to half a spacing away).
//!
//! The wall layer sits half a spacing behind the wall surface, so its pressure is that of a
//! point inside the wall. The sensor carries it to the surface with the wall-normal pressure
//! gradient that an impermeable wall imposes, dp/dn = rho (g - a_wall) . n (n the outward
//! normal): the momentum balance of the fluid next to a wall that it cannot cross, the same
//! extrapolation as the generalised wall condition of Adami, Hu & Adams (2012, J. Comput.
//! Phys. 231). At rest this removes rho g dz / 2 from a bottom sensor and nothing from a side
//! wall sensor; in a moving tank it follows the wall's acceleration.

use super::Vec2;
use super::particles::Particles;
use super::scene::{ParticleLayout, SceneConfig, SceneError, Wall};
use crate::tank::Outline;
use crate::tank::SensorFace;
use crate::tank::placement::{Kinematics, VecD, down};

/// One sensor: where it is and which wall particles it reads.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensor<const D: usize = 2> {
    /// The point on the wall surface, tank frame \[m\].
    pub point: VecD<D>,
    /// Outward normal of its wall, tank frame.
    pub normal: VecD<D>,
    /// Distance from the wall surface to the wall layer \[m\].
    pub depth: f64,
    /// Wall-layer particles under the face and their weights (summing to 1).
    pub taps: Vec<(u32, f64)>,
    /// Each tap's own distance behind the wall surface \[m\] on a shaped section's staircase
    /// wall; empty where every tap lies at `depth`.
    pub tap_depth: Vec<f64>,
}

/// Integral of the unit hat max(0, 1 - |x|) from -infinity to x.
fn hat_cumulative(x: f64) -> f64 {
    if x <= -1.0 {
        0.0
    } else if x < 0.0 {
        0.5 * (x + 1.0) * (x + 1.0)
    } else if x < 1.0 {
        1.0 - 0.5 * (1.0 - x) * (1.0 - x)
    } else {
        1.0
    }
}

/// Weight of a wall particle at distance `offset` along the wall from the sensor point, with
/// particles `spacing` apart, for a face of `width`: the mean of its hat over the face.
fn face_weight(offset: f64, spacing: f64, width: f64) -> f64 {
    let half = 0.5 * width / spacing;
    let u = offset / spacing;
    if half < 1e-9 {
        (1.0 - u.abs()).max(0.0)
    } else {
        (hat_cumulative(half - u) - hat_cumulative(-half - u)) / (2.0 * half)
    }
}

impl Sensor {
    /// The sensors of a scene, each with the face size the scene gives it (one wall spacing where
    /// it gives none). Points not on a wall read nothing (validation refuses them before).
    pub fn place_all(
        scene: &SceneConfig,
        layout: &ParticleLayout,
        p: &Particles,
        outline: Option<&Outline>,
    ) -> Vec<Sensor> {
        if let Some(o) = outline {
            return (0..scene.sensors.len())
                .map(|k| Self::on_edge(scene, layout, p, o, k))
                .collect();
        }
        scene
            .sensors
            .iter()
            .enumerate()
            .map(|(k, &point)| {
                let wall = scene.wall_of(point);
                let spacing = wall.map_or(0.0, |w| layout.along(w));
                let width = match scene.sensor_sizes.get(k) {
                    Some(&size) if size > 0.0 => size,
                    _ => spacing,
                };
                let mut taps: Vec<(u32, f64)> = (p.n_fluid..p.n_active())
                    .filter_map(|i| {
                        let (h, nrm) = (p.home(i), p.wall_normal[i - p.n_fluid]);
                        if wall.is_none() || Wall::of_normal(nrm) != wall {
                            return None;
                        }
                        let offset = if nrm.x.abs() > 0.5 {
                            h.y - point.y
                        } else {
                            h.x - point.x
                        };
                        let w = face_weight(offset, spacing, width);
                        (w > 0.0).then_some((i as u32, w))
                    })
                    .collect();
                let total: f64 = taps.iter().map(|t| t.1).sum();
                taps.iter_mut().for_each(|t| t.1 /= total);
                let (normal, depth) = match wall {
                    Some(w) => (w.outward_normal(), 0.5 * layout.across(w)),
                    None => (Vec2::zeros(), 0.0),
                };
                Sensor {
                    point,
                    normal,
                    depth,
                    taps,
                    tap_depth: vec![],
                }
            })
            .collect()
    }

    /// Sensor k of a shaped section, on the first edge its point lies on (a point on a corner,
    /// or where a plate's two faces meet at its end, reads the first edge given in the
    /// outline). The wall particles standing for that edge lie in a staircase at different
    /// distances behind it and unevenly along it, so each is first carried to the surface with
    /// its own distance, and the face's pressure is the value at the point of the straight line
    /// fitted through them, weighted by the face's hat weights: exact for a pressure that varies
    /// linearly along the wall, as on the rectangle.
    fn on_edge(
        scene: &SceneConfig,
        layout: &ParticleLayout,
        p: &Particles,
        outline: &Outline,
        k: usize,
    ) -> Sensor {
        let point = scene.sensors[k];
        let Some(e) = outline.edge_at(point, scene.wall_tolerance()) else {
            return Sensor {
                point,
                normal: Vec2::zeros(),
                depth: 0.0,
                taps: vec![],
                tap_depth: vec![],
            };
        };
        let edge = &outline.edges[e];
        let width = match scene.sensor_sizes.get(k) {
            Some(&size) if size > 0.0 => size,
            _ => layout.l0,
        };
        let (t_point, _) = edge.local(point);
        // Taps within the face plus one and a half spacings each side: at least three along a
        // staircase of any slope.
        let spacing = 1.5 * layout.l0;
        let candidates: Vec<(u32, f64, f64)> = (p.n_fluid..p.n_active())
            .filter(|&i| p.wall_patch[i - p.n_fluid].edge as usize == e)
            .filter_map(|i| {
                let (t, _) = edge.local(p.home(i));
                let w = face_weight(t - t_point, spacing, width);
                (w > 0.0).then_some((i as u32, t - t_point, w))
            })
            .collect();
        let weights = linear_fit_weights(&candidates);
        Sensor {
            point,
            normal: edge.normal,
            depth: 0.0,
            tap_depth: candidates
                .iter()
                .map(|c| p.wall_patch[c.0 as usize - p.n_fluid].depth)
                .collect(),
            taps: candidates
                .iter()
                .zip(weights)
                .map(|(c, w)| (c.0, w))
                .collect(),
        }
    }
}

/// Samples per axis of a round face's average (a 24 x 24 grid over its bounding square).
const ROUND_SAMPLES: usize = 24;

impl Sensor<3> {
    /// The sensors of a 3D tank: sensor k at (x, y_k, z), with (x, z) the scene's point and y_k
    /// its `sensor_breadth` entry (B / 2 where there is none), on the wetted face whose surface
    /// passes nearest; it reads the wall-layer particles of that face under a square or round
    /// face of the scene's size (one lattice step along each of the face's axes where none is
    /// given), each weighted by the mean of its bilinear hat over the face. `dy` is the
    /// breadth's spacing. A point no wetted face passes within one spacing of is refused.
    pub fn place_all_3d(
        scene: &SceneConfig,
        layout: &ParticleLayout,
        dy: f64,
        particles: &Particles<3>,
    ) -> Result<Vec<Self>, SceneError> {
        let p = particles;
        let faces: Vec<(usize, VecD<3>)> = (p.n_fluid..p.n_active())
            .filter(|&i| p.wall_patch[i - p.n_fluid].length > 0.0)
            .map(|i| {
                let (patch, normal) = (p.wall_patch[i - p.n_fluid], p.wall_normal[i - p.n_fluid]);
                (i, p.home(i) - normal * patch.depth)
            })
            .collect();
        let mut sensors = Vec::new();
        for (k, at) in scene.sensors.iter().enumerate() {
            let y = scene.sensor_breadth.get(k).copied();
            let y = y.unwrap_or(0.5 * scene.tank_breadth);
            let point = VecD::<3>::new(at.x, y, at.y);
            let nearest = faces.iter().min_by(|a, b| {
                let d = |f: &(usize, VecD<3>)| (f.1 - point).norm();
                d(a).total_cmp(&d(b))
            });
            let on_face = |&&(_, s): &&(usize, VecD<3>)| (s - point).norm() <= layout.l0;
            let Some(&(nearest, surface)) = nearest.filter(on_face).filter(|_| y.is_finite())
            else {
                return Err(SceneError {
                    parameter: format!("sensor[{}]", k + 1),
                    message: format!(
                        "({}, {y}, {}) lies on no wetted face of the 3D tank (y across the \
                         breadth, 0 to {})",
                        at.x, at.y, scene.tank_breadth
                    ),
                });
            };
            let (normal, patch) = (
                p.wall_normal[nearest - p.n_fluid],
                p.wall_patch[nearest - p.n_fluid],
            );
            let point = point - normal * (point - surface).dot(&normal);
            // The face's axes and the wall lattice's steps along them.
            let (axes, steps) = if normal.y.abs() > 0.5 {
                ([VecD::<3>::x(), VecD::<3>::z()], [layout.dx, layout.dz])
            } else {
                let along = normal.cross(&VecD::<3>::y()).normalize();
                let share = patch.length / dy;
                ([VecD::<3>::y(), along], [dy, share])
            };
            let width = match scene.sensor_sizes.get(k) {
                Some(&size) if size > 0.0 => [size; 2],
                _ => steps,
            };
            let weight = |offset: [f64; 2]| match scene.sensor_face {
                SensorFace::Square => {
                    face_weight(offset[0], steps[0], width[0])
                        * face_weight(offset[1], steps[1], width[1])
                }
                SensorFace::Round => round_face_weight(offset, steps, width[0]),
            };
            let mut taps = Vec::new();
            let mut tap_depth = Vec::new();
            for &(i, s) in &faces {
                let on_plane = (s - point).dot(&normal).abs() < 0.5 * layout.l0;
                if p.wall_normal[i - p.n_fluid].dot(&normal) < 0.999 || !on_plane {
                    continue;
                }
                let w = weight(axes.map(|a| (s - point).dot(&a)));
                if w > 0.0 {
                    taps.push((i as u32, w));
                    tap_depth.push((p.home(i) - point).dot(&normal));
                }
            }
            let total: f64 = taps.iter().map(|t| t.1).sum();
            taps.iter_mut().for_each(|t| t.1 /= total);
            let depth = patch.depth;
            if tap_depth
                .iter()
                .all(|d| (d - depth).abs() < 1e-9 * layout.l0)
            {
                tap_depth.clear();
            }
            sensors.push(Sensor {
                point,
                normal,
                depth,
                taps,
                tap_depth,
            });
        }
        Ok(sensors)
    }
}

/// The mean over a round face of `diameter` of the bilinear hat of a wall particle at `offset`
/// from its centre, with lattice `steps` along the face's two axes.
fn round_face_weight(offset: [f64; 2], steps: [f64; 2], diameter: f64) -> f64 {
    let r = 0.5 * diameter;
    let hat = |u: f64, h: f64| (1.0 - u.abs() / h).max(0.0);
    let (mut sum, mut inside) = (0.0, 0usize);
    for a in 0..ROUND_SAMPLES {
        for b in 0..ROUND_SAMPLES {
            let at = |c: usize| r * (2.0 * (c as f64 + 0.5) / ROUND_SAMPLES as f64 - 1.0);
            let (u, v) = (at(a), at(b));
            if u * u + v * v <= r * r {
                inside += 1;
                sum += hat(offset[0] - u, steps[0]) * hat(offset[1] - v, steps[1]);
            }
        }
    }
    sum / inside.max(1) as f64
}

impl<const D: usize> Sensor<D> {
    /// Gauge pressure at the wall surface \[Pa\]: the face mean of the wall-layer pressure,
    /// carried from the layer to the surface by dp/dn = rho (g - a_wall) . n. The correction
    /// applies to the wetted share of the face only (a wall particle with no fluid against it
    /// is a free-surface particle at p = 0), so a dry roof sensor reads 0, not the head of half
    /// a spacing.
    pub fn pressure<K: Kinematics<D>>(
        &self,
        pressure: &[f64],
        kin: &K,
        pivot: VecD<D>,
        density: f64,
        gravity: f64,
    ) -> f64 {
        let g_rel = down::<D>(gravity) - kin.acceleration_of(self.point, pivot);
        let dp_dn = density * kin.rotate_to_tank(g_rel).dot(&self.normal);
        if !self.tap_depth.is_empty() {
            let at_surface = self.taps.iter().zip(&self.tap_depth).map(|(&(i, wi), d)| {
                let p = pressure[i as usize];
                wi * if p > 0.0 { p - dp_dn * d } else { 0.0 }
            });
            return at_surface.sum::<f64>().max(0.0);
        }
        let (layer, wetted) = self.taps.iter().fold((0.0, 0.0), |(s, w), &(i, wi)| {
            let p = pressure[i as usize];
            (s + wi * p, if p > 0.0 { w + wi } else { w })
        });
        (layer - dp_dn * self.depth * wetted).max(0.0)
    }
}

/// Weights that give, from values at offsets `t` along the wall weighted `w` (the candidates'
/// second and third entries), the value at offset 0 of their weighted least-squares line: exact
/// for a linear field, the plain weighted mean where the offsets balance. A single tap, or taps
/// at one offset, get the weighted mean.
fn linear_fit_weights(candidates: &[(u32, f64, f64)]) -> Vec<f64> {
    let (s0, s1, s2) = candidates
        .iter()
        .fold((0.0, 0.0, 0.0), |(a, b, c), &(_, t, w)| {
            (a + w, b + w * t, c + w * t * t)
        });
    let det = s0 * s2 - s1 * s1;
    if det <= 1e-12 * s0 * s2.max(f64::MIN_POSITIVE) {
        return candidates.iter().map(|c| c.2 / s0).collect();
    }
    candidates
        .iter()
        .map(|&(_, t, w)| w * (s2 - t * s1) / det)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_weights_sum_to_one_and_reproduce_a_linear_field() {
        let s = 0.01;
        for width in [0.0, 0.3 * s, s, 2.5 * s] {
            for shift in [0.0, 0.17, 0.5, 0.83] {
                let point = 0.3 + shift * s;
                let taps: Vec<(f64, f64)> = (0..60)
                    .map(|k| (k as f64 + 0.5) * s)
                    .map(|z| (z, face_weight(z - point, s, width)))
                    .filter(|t| t.1 > 0.0)
                    .collect();
                let total: f64 = taps.iter().map(|t| t.1).sum();
                let centroid: f64 = taps.iter().map(|t| t.0 * t.1).sum::<f64>();
                assert!((total - 1.0).abs() < 1e-12, "{width} {shift}: {total}");
                assert!(
                    (centroid - point).abs() < 1e-12,
                    "{width} {shift}: {centroid}"
                );
            }
        }
        // On a particle, a face of one spacing reads 3/4 of it and 1/8 of each neighbour.
        assert!((face_weight(0.0, s, s) - 0.75).abs() < 1e-12);
        assert!((face_weight(s, s, s) - 0.125).abs() < 1e-12);
    }

    #[test]
    fn the_fitted_line_reads_a_linear_field_from_uneven_taps() {
        let taps: Vec<(u32, f64, f64)> = [(-0.013, 0.2), (-0.004, 0.9), (0.011, 0.5), (0.02, 0.1)]
            .iter()
            .enumerate()
            .map(|(k, &(t, w))| (k as u32, t, w))
            .collect();
        let a = linear_fit_weights(&taps);
        let field = |t: f64| 3.0 + 50.0 * t;
        let read: f64 = taps.iter().zip(&a).map(|(c, w)| w * field(c.1)).sum();
        assert!((read - 3.0).abs() < 1e-12, "{read}");
        assert!((a.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }
}
