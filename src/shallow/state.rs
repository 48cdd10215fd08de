//! The shallow-water model's state as bytes: magic, the numbers of the scene and settings it
//! belongs to, then the state, little-endian.

use super::{Readings, ShallowTank};
use crate::state_bytes::{Reader, StateError, Writer};
use crate::tank::Vec2;
use crate::tank::kinematics::{TankKinematics, TankPose};

const MAGIC: &[u8; 8] = b"MPSTSWE2";

impl ShallowTank {
    /// Numbers that identify the scene and settings a state belongs to.
    fn fingerprint(&self) -> Vec<f64> {
        let mut v = self.scene.identity();
        v.extend([
            self.h.len() as f64,
            self.friction,
            self.settings.cfl,
            self.settings.dispersive as u8 as f64,
        ]);
        v
    }

    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.bytes(MAGIC);
        w.f64s(&self.fingerprint());
        w.f64(self.time);
        let k = &self.kinematics;
        for p in [&k.pose, &k.velocity, &k.acceleration] {
            [p.x, p.z, p.theta].iter().for_each(|x| w.f64(*x));
        }
        w.f64s(&self.h);
        w.f64s(&self.q);
        w.u64(self.substeps as u64);
        [
            self.mean_force.x,
            self.mean_force.y,
            self.mean_moment,
            self.steepness,
        ]
        .iter()
        .for_each(|x| w.f64(*x));
        w.f64s(&self.sensor_max);
        w.f64s(&self.sensor_mean);
        let e = &self.end;
        [
            e.force.x,
            e.force.y,
            e.moment,
            e.wall_depth[0],
            e.wall_depth[1],
        ]
        .iter()
        .for_each(|x| w.f64(*x));
        w.f64s(&e.sensors);
        w.u8(self.roof_reached as u8);
        w.into_bytes()
    }

    /// Restores bytes from `to_bytes` of a model built from the same scene and settings. On
    /// error nothing changes.
    pub fn restore_bytes(&mut self, bytes: &[u8]) -> Result<(), StateError> {
        let mut r = Reader::new(bytes);
        if r.take(8)? != MAGIC {
            return Err(StateError("not a shallow-water state".into()));
        }
        let mine = self.fingerprint();
        let theirs = r.f64s(mine.len(), "shallow-water scene")?;
        if theirs
            .iter()
            .zip(&mine)
            .any(|(a, b)| a.to_bits() != b.to_bits())
        {
            return Err(StateError(
                "the state belongs to another scene or settings".into(),
            ));
        }
        let time = r.f64()?;
        let mut pose =
            || -> Result<TankPose, StateError> { Ok(TankPose::new(r.f64()?, r.f64()?, r.f64()?)) };
        let kinematics = TankKinematics {
            pose: pose()?,
            velocity: pose()?,
            acceleration: pose()?,
        };
        let (n, ns) = (self.h.len(), self.scene.sensors.len());
        let h = r.f64s(n, "depths")?;
        let q = r.f64s(n, "discharges")?;
        let substeps = r.u64()? as usize;
        let mean_force = Vec2::new(r.f64()?, r.f64()?);
        let (mean_moment, steepness) = (r.f64()?, r.f64()?);
        let sensor_max = r.f64s(ns, "sensor maxima")?;
        let sensor_mean = r.f64s(ns, "sensor means")?;
        let end_force = Vec2::new(r.f64()?, r.f64()?);
        let end_moment = r.f64()?;
        let wall_depth = [r.f64()?, r.f64()?];
        let sensors = r.f64s(ns, "sensor pressures")?;
        let roof_reached = r.u8()? != 0;
        r.finish()?;
        if h.iter().chain(&q).any(|v| !v.is_finite()) || h.iter().any(|v| *v < 0.0) {
            return Err(StateError("depths or discharges out of range".into()));
        }
        self.time = time;
        self.kinematics = kinematics;
        self.h = h;
        self.q = q;
        self.substeps = substeps;
        self.mean_force = mean_force;
        self.mean_moment = mean_moment;
        self.steepness = steepness;
        self.sensor_max = sensor_max;
        self.sensor_mean = sensor_mean;
        self.end = Readings {
            force: end_force,
            moment: end_moment,
            sensors,
            wall_depth,
        };
        self.roof_reached = roof_reached;
        Ok(())
    }
}
