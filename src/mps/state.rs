//! The complete solver state as bytes: enough to continue a run bit-for-bit in another process.
//! Format: magic, version, then the scene, settings and state fields in a fixed order, all
//! little-endian. The scene is checked against the receiving solver's scene on restore.

use super::energy::EnergyBudget;
use super::pressure::reuse::{FrozenMultigrid, Source};
use super::solver::{AdvanceReport, Solver};
use crate::state_bytes::{Reader, StateError, Writer};
use crate::tank::placement::{Kinematics, VecD, below_diagonal, skew_from_below_diagonal};
use sprs::CsMat;

const MAGIC: &[u8; 8] = b"MPSTANK1";
/// 2: the kept multigrid hierarchy's source matrix and counters follow the report.
/// 3: particle ids follow the pressures (fluid particles are re-sorted by cell).
/// 4: the report counts the wall guard's contacts.
/// 7: the report's energy budget follows the internals' loads.
const VERSION: u32 = 7;

fn write_vecs<const D: usize>(w: &mut Writer, v: &[VecD<D>]) {
    w.u64(v.len() as u64);
    v.iter().for_each(|x| x.iter().for_each(|c| w.f64(*c)));
}

fn write_multigrid(w: &mut Writer, m: Option<&FrozenMultigrid>) {
    let Some(m) = m else {
        w.u64(0);
        return;
    };
    w.u64(1);
    w.u64(m.uses as u64);
    w.u64(m.first_iterations as u64);
    w.u64(m.last_iterations as u64);
    let src = m.source();
    w.u64(src.n_pressure as u64);
    w.u32s(&src.particle_of);
    let a = &src.matrix;
    w.usizes(a.indptr().raw_storage());
    w.usizes(a.indices());
    w.f64s(a.data());
}

fn read_vecs<const D: usize>(
    r: &mut Reader,
    expected: usize,
    what: &str,
) -> Result<Vec<VecD<D>>, StateError> {
    let n = r.len(expected, what)?;
    (0..n).map(|_| read_vector(r)).collect()
}

/// `n` numbers written without a length.
fn raw_f64s(r: &mut Reader, n: usize) -> Result<Vec<f64>, StateError> {
    (0..n).map(|_| r.f64()).collect()
}

fn read_multigrid(
    r: &mut Reader,
    n_pressure: usize,
) -> Result<Option<FrozenMultigrid>, StateError> {
    if r.u64()? == 0 {
        return Ok(None);
    }
    let bad = |what: &str| StateError(format!("multigrid {what}"));
    let uses = u32::try_from(r.u64()?).map_err(|_| bad("use count"))?;
    let first = r.u64()? as usize;
    let last = r.u64()? as usize;
    if r.u64()? as usize != n_pressure {
        return Err(bad("belongs to another particle count"));
    }
    let n = r.len_at_most(n_pressure, "multigrid unknowns")?;
    let particle_of = (0..n)
        .map(|_| {
            let i = r.u32()?;
            if i as usize >= n_pressure {
                return Err(bad("particle index out of range"));
            }
            Ok(i)
        })
        .collect::<Result<Vec<u32>, StateError>>()?;
    let index = |r: &mut Reader| Ok(r.u64()? as usize);
    let indptr = r.eight_byte_values("multigrid row pointers", index)?;
    let indices = r.eight_byte_values("multigrid columns", index)?;
    let data = r.eight_byte_values("multigrid values", Reader::f64)?;
    let matrix = CsMat::try_new((n, n), indptr, indices, data)
        .map_err(|e| StateError(format!("multigrid matrix: {}", e.3)))?;
    let source = Source {
        matrix,
        particle_of,
        n_pressure,
    };
    Ok(Some(FrozenMultigrid::from_source(
        source, uses, first, last,
    )))
}

fn read_vector<const D: usize>(r: &mut Reader) -> Result<VecD<D>, StateError> {
    let mut v = VecD::<D>::zeros();
    for c in v.iter_mut() {
        *c = r.f64()?;
    }
    Ok(v)
}

/// Particle ids: fluid ids a permutation of 0..n_fluid, boundary ids their own index.
fn read_ids(r: &mut Reader, n: usize, n_fluid: usize) -> Result<Vec<u32>, StateError> {
    r.len(n, "particle ids")?;
    let mut seen = vec![false; n_fluid];
    (0..n)
        .map(|k| {
            let id = r.u32()?;
            let fine = if k < n_fluid {
                (id as usize) < n_fluid && !std::mem::replace(&mut seen[id as usize], true)
            } else {
                id as usize == k
            };
            if !fine {
                return Err(StateError(format!(
                    "particle ids: {id} at {k} is not a permutation"
                )));
            }
            Ok(id)
        })
        .collect()
}

/// Numbers that identify a scene: a state only restores into a solver built from the same one
/// (in 3D the dimension follows).
fn fingerprint<const D: usize, K>(s: &Solver<D, K>) -> Vec<f64> {
    let mut v = s.scene.identity();
    v.extend([s.settings.spacing, s.particles.len() as f64]);
    if D != 2 {
        v.push(D as f64);
    }
    v
}

impl<const D: usize, K: Kinematics<D>> Solver<D, K> {
    /// Serialises the complete mutable state.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.bytes(MAGIC);
        w.u32(VERSION);
        w.f64s(&fingerprint(self));
        w.f64(self.time);
        w.u64(self.substeps_total);
        self.kinematics.coordinates().iter().for_each(|c| w.f64(*c));
        let p = &self.particles;
        write_vecs(&mut w, &p.position);
        write_vecs(&mut w, &p.velocity);
        w.f64s(&p.pressure);
        w.u32s(&p.id);
        w.f64s(&self.density_number);
        let l = &self.last;
        w.u64(l.substeps as u64);
        w.u64(l.ppe_iterations as u64);
        w.u64(l.surface_particles as u64);
        w.u64(l.trapped_unknowns as u64);
        w.u64(l.wall_contacts as u64);
        w.f64(l.ppe_residual);
        w.f64(l.max_courant);
        w.f64(l.min_pair_distance);
        l.force.iter().for_each(|c| w.f64(*c));
        below_diagonal(&l.moment).for_each(|c| w.f64(*c));
        w.f64s(&l.sensor_max);
        w.f64s(&l.sensor_mean);
        w.f64s(&l.internal_loads.concat());
        w.f64s(&l.energy.terms());
        write_multigrid(&mut w, self.ppe_multigrid.as_ref());
        w.into_bytes()
    }

    /// Restores a state written by [`Solver::to_bytes`] for the same scene. On error nothing
    /// changes.
    pub fn restore_bytes(&mut self, bytes: &[u8]) -> Result<(), StateError> {
        let mut r = Reader::new(bytes);
        if r.take(8)? != MAGIC {
            return Err(StateError("not an mps-tank state".into()));
        }
        let version = r.u32()?;
        if version != VERSION {
            return Err(StateError(format!(
                "state version {version}, expected {VERSION}"
            )));
        }
        let mine = fingerprint(self);
        let theirs = r.f64s(mine.len(), "scene")?;
        if theirs
            .iter()
            .zip(&mine)
            .any(|(a, b)| a.to_bits() != b.to_bits())
        {
            return Err(StateError("the state belongs to a different scene".into()));
        }
        let time = r.f64()?;
        let substeps_total = r.u64()?;
        let n_coordinates = K::AT_REST.coordinates().len();
        let kinematics = K::from_coordinates(&raw_f64s(&mut r, n_coordinates)?);
        let n = self.particles.len();
        let position = read_vecs(&mut r, n, "positions")?;
        let velocity = read_vecs(&mut r, n, "velocities")?;
        let pressure = r.f64s(n, "pressures")?;
        let id = read_ids(&mut r, n, self.particles.n_fluid)?;
        let density_number = r.f64s(self.density_number.len(), "number densities")?;
        let ns = self.sensors.len();
        let mut last = AdvanceReport {
            substeps: r.u64()? as usize,
            ppe_iterations: r.u64()? as usize,
            surface_particles: r.u64()? as usize,
            trapped_unknowns: r.u64()? as usize,
            wall_contacts: r.u64()? as usize,
            ppe_residual: r.f64()?,
            max_courant: r.f64()?,
            min_pair_distance: r.f64()?,
            force: read_vector(&mut r)?,
            ..Default::default()
        };
        last.moment = skew_from_below_diagonal(&raw_f64s(&mut r, D * (D - 1) / 2)?);
        last.sensor_max = r.f64s(ns, "sensor maxima")?;
        last.sensor_mean = r.f64s(ns, "sensor means")?;
        let n_internals = self.scene.geometry.internals.len();
        last.internal_loads = r
            .f64s(3 * n_internals, "internal loads")?
            .chunks(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect();
        let terms = r.f64s(6, "energy budget")?;
        last.energy = EnergyBudget::from_terms(std::array::from_fn(|k| terms[k]));
        let multigrid = read_multigrid(&mut r, self.density_number.len())?;
        r.finish()?;
        self.time = time;
        self.substeps_total = substeps_total;
        self.kinematics = kinematics;
        self.particles.position = position;
        self.particles.velocity = velocity;
        self.particles.pressure = pressure;
        self.particles.id = id;
        self.density_number = density_number;
        self.last = last;
        self.ppe_multigrid = multigrid;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mps::{SceneConfig, SolverSettings};

    #[test]
    fn particle_ids_that_are_not_a_permutation_are_refused() {
        let settings = SolverSettings {
            spacing: 0.05,
            ..Default::default()
        };
        let s = Solver::new(SceneConfig::default(), settings).unwrap();
        let good = s.to_bytes();
        let n = s.particles.len();
        // magic, version, scene, time and step count, three poses, positions, velocities,
        // pressures, then the ids' length prefix.
        let at =
            8 + 4 + (8 + 8 * fingerprint(&s).len()) + 16 + 72 + 2 * (8 + 16 * n) + (8 + 8 * n) + 8;
        assert_eq!(good[at..at + 4], 0u32.to_le_bytes(), "layout");
        let mut bad = good.clone();
        bad.copy_within(at + 4..at + 8, at); // first fluid id duplicates the second
        let mut t = s.clone();
        let err = t.restore_bytes(&bad).unwrap_err();
        assert!(err.0.contains("particle ids"), "{err}");
        t.restore_bytes(&good).unwrap();
    }
}
