//! MpsTank: FMU parameters -> the tank's physics, inputs -> the walls' motion, the physics'
//! measurements -> outputs. The variables are declared in [`variables`], the parameters'
//! meaning in [`parameters`], the inputs' timing in [`inputs`].

pub mod inputs;
pub mod parameters;
pub mod variables;

use crate::fmi2::instance::standard_log_categories;
use crate::fmi2::model::{CoSimModel, LogMessage};
use crate::fmi2::table::Table;
use crate::fmi2::variables::{Enumeration, ModelInfo, OspPort, OspPortKind, Unit};
use crate::mps::PressureScheme;
use crate::mps::Vec2;
use crate::mps::kinematics::HermiteMotion;
use crate::physics::{
    Quantity, STEEPNESS_LIMIT, TankPhysics, frozen_liquid_loads, frozen_liquid_mean,
};
use crate::shallow;
use crate::state_bytes::{Reader, Writer};
use inputs::MotionInput;
use parameters::{SHALLOW_DISPERSION_LIMIT, TankModel, TankParameters};
use variables::VR_MOTION;

pub use parameters::{N_GAUGES, N_PROFILE, N_SENSORS};

pub const GUID: &str = "{6d3c1f0e-5b1a-4c7e-9a52-8f3e2b7d4a10}";

/// The model description of MpsTank.
pub fn model_info() -> ModelInfo {
    let tank = MpsTank::new();
    let unit = Unit::new;
    ModelInfo {
        model_name: "MpsTank",
        model_identifier: "MpsTank",
        guid: GUID,
        description: "2D MPS sloshing tank: tank displacement in, wall pressures, force and moment out",
        version: env!("CARGO_PKG_VERSION"),
        units: vec![
            unit("m", 0, 1, 0, 0),
            unit("rad", 0, 0, 0, 1),
            unit("kg", 1, 0, 0, 0),
            unit("kg/m3", 1, -3, 0, 0),
            unit("m/s", 0, 1, -1, 0),
            unit("s", 0, 0, 1, 0),
            unit("m2/s", 0, 2, -1, 0),
            unit("m/s2", 0, 1, -2, 0),
            unit("Pa", 1, -1, -2, 0),
            unit("N", 1, 1, -2, 0),
            unit("N.m", 1, 2, -2, 0),
            unit("J", 1, 2, -2, 0),
            unit("1", 0, 0, 0, 0),
        ],
        enumerations: vec![
            Enumeration {
                name: "PressureScheme",
                items: PressureScheme::ALL
                    .iter()
                    .map(|s| (s.name(), s.index(), s.summary()))
                    .collect(),
            },
            Enumeration {
                name: "TankModel",
                items: TankModel::ALL
                    .iter()
                    .map(|m| (m.name(), m.index(), m.summary()))
                    .collect(),
            },
        ],
        log_categories: standard_log_categories(),
        default_step: 0.01,
        default_stop: 10.0,
        // The ship-motion side of the coupling: displacement in, effort out. The force is in
        // the tank frame (the inertial frame when theta = 0); the moment is frame-independent.
        osp_ports: vec![
            OspPort {
                kind: OspPortKind::AngularMechanicalQuasi,
                name: "tank.roll",
                effort: vec!["moment.y"],
                displacement: vec!["motion.theta"],
            },
            OspPort {
                kind: OspPortKind::LinearMechanicalQuasi,
                name: "tank.translation",
                effort: vec!["force.x", "force.z"],
                displacement: vec!["motion.x", "motion.z"],
            },
        ],
        variables: tank.table.variables(&tank),
    }
}

pub fn create() -> Box<dyn CoSimModel> {
    Box::new(MpsTank::new())
}

pub struct MpsTank {
    table: Table<MpsTank>,
    parameters: TankParameters,
    input: MotionInput,
    /// The physics once initialised.
    physics: Option<Box<dyn TankPhysics>>,
    /// The walls' motion over the last step (None before the first): the frozen liquid's
    /// loads are its means, formed when read.
    last_motion: Option<HermiteMotion>,
    /// Whether the last step's steepness was past the linear limit (warned once per crossing).
    beyond_linear: bool,
    /// Per input, whether the last step's was implausible (warned once per crossing).
    implausible: [bool; 3],
    healthy: bool,
}

impl MpsTank {
    fn new() -> Self {
        Self {
            table: Table::new(variables::declarations()),
            parameters: TankParameters::default(),
            input: MotionInput::default(),
            physics: None,
            last_motion: None,
            beyond_linear: false,
            implausible: [false; 3],
            healthy: true,
        }
    }

    /// A quantity of the last step (0 before initialisation).
    fn read(&self, q: Quantity) -> f64 {
        self.physics.as_ref().map_or(0.0, |p| p.read(q))
    }

    /// The frozen liquid's force (tank frame) and moment, means over the last step; at the
    /// start pose before the first step, zero before initialisation.
    fn frozen_liquid(&self) -> (Vec2, f64) {
        let Some(physics) = &self.physics else {
            return (Vec2::zeros(), 0.0);
        };
        let (scene, fluid) = (physics.scene(), physics.carried_fluid());
        match &self.last_motion {
            Some(m) => frozen_liquid_mean(scene, fluid, m, m.t0, m.t0 + m.h),
            None => frozen_liquid_loads(scene, fluid, &physics.kinematics()),
        }
    }

    /// Warnings for inputs no ship gives, once each time an input becomes implausible.
    fn check_plausible(&mut self, t: f64, messages: &mut Vec<LogMessage>) {
        for (axis, finding) in self.input.implausible(t).into_iter().enumerate() {
            if let Some(text) = &finding
                && !self.implausible[axis]
            {
                messages.push(LogMessage::Warning(format!("t = {t:.4} s: {text}")));
            }
            self.implausible[axis] = finding.is_some();
        }
    }
}

impl CoSimModel for MpsTank {
    fn get_real(&self, vr: u32) -> f64 {
        self.table.get(self, vr)
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let (set, k) = self.table.setter(vr)?;
        set(self, k, value)
    }

    fn get_integer(&self, vr: u32) -> i32 {
        self.table.get(self, vr)
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        let (set, k) = self.table.setter(vr)?;
        set(self, k, value)
    }

    fn get_string(&self, vr: u32) -> String {
        self.table.get(self, vr)
    }

    fn set_string(&mut self, vr: u32, value: String) -> Result<(), String> {
        let (set, k) = self.table.setter(vr)?;
        set(self, k, value)
    }

    fn get_boolean(&self, vr: u32) -> bool {
        self.table.get(self, vr)
    }

    fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), String> {
        self.input
            .set_derivative((vr - VR_MOTION) as usize, order, value)
    }

    fn initialize(&mut self, start_time: f64) -> Result<Vec<LogMessage>, String> {
        let mut physics = self.parameters.build_physics()?;
        physics.set_start_time(start_time);
        physics
            .place_rigidly(self.input.start_kinematics())
            .map_err(|e| e.to_string())?;
        self.input.clear_history();
        self.physics = Some(physics);
        self.last_motion = None;
        self.healthy = true;
        self.beyond_linear = false;
        self.implausible = [false; 3];
        let mut messages = vec![self.parameters.setup_summary()];
        messages.extend(self.parameters.setup_warnings());
        Ok(messages)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<Vec<LogMessage>, String> {
        let mut messages = Vec::new();
        self.check_plausible(t, &mut messages);
        let (p1, v1) = self.input.target(t, t + h);
        let Some(physics) = self.physics.as_mut() else {
            return Err("not initialised".into());
        };
        let k = physics.kinematics();
        let motion = HermiteMotion {
            t0: t,
            h,
            p0: [k.pose.x, k.pose.z, k.pose.theta],
            v0: [k.velocity.x, k.velocity.z, k.velocity.theta],
            p1,
            v1,
        };
        if let Err(e) = physics.advance_to(t + h, &motion) {
            self.healthy = false;
            return Err(e.to_string());
        }
        self.last_motion = Some(motion);
        let linear = self.parameters.model == TankModel::Linear;
        // The linear and shallow-water models' steps take microseconds: no line unless asked.
        if self.parameters.model == TankModel::Particles {
            messages.push(LogMessage::Info(physics.summary()));
        }
        messages.extend(physics.take_warnings().into_iter().map(LogMessage::Warning));
        let steepness = physics.read(Quantity::Steepness);
        // Once per run: a flow near the limit crosses it every sloshing period.
        if linear && steepness > STEEPNESS_LIMIT && !self.beyond_linear {
            let p = &self.parameters;
            let shallow_fill = shallow::dispersion_error(&p.scene, p.dispersion == 1).abs()
                < SHALLOW_DISPERSION_LIMIT;
            let rung = if shallow_fill {
                "solver.model = 2 (shallow water) or 0 (particles)"
            } else {
                "solver.model = 0 (particles)"
            };
            messages.push(LogMessage::Warning(format!(
                "t = {:.4} s: wave.steepness {steepness:.3} passed {STEEPNESS_LIMIT}: the flow \
                 is leaving the range of the linear model; {rung} resolves it",
                t + h
            )));
            self.beyond_linear = true;
        }
        self.input.step_taken(t);
        Ok(messages)
    }

    fn save_state(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.u8(self.healthy as u8);
        self.input.write(&mut w);
        w.u8(self.beyond_linear as u8);
        self.implausible.iter().for_each(|b| w.u8(*b as u8));
        match &self.last_motion {
            Some(m) => {
                w.u8(1);
                [m.t0, m.h].iter().for_each(|x| w.f64(*x));
                for a in [m.p0, m.v0, m.p1, m.v1] {
                    a.iter().for_each(|x| w.f64(*x));
                }
            }
            None => w.u8(0),
        }
        match &self.physics {
            Some(p) => {
                w.u8(1);
                w.bytes(&p.to_bytes());
            }
            None => w.u8(0),
        }
        w.into_bytes()
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let corrupt = |e: crate::state_bytes::StateError| format!("corrupt MpsTank state: {e}");
        let mut r = Reader::new(bytes);
        let healthy = r.u8().map_err(corrupt)? != 0;
        let input = MotionInput::read(&mut r).map_err(corrupt)?;
        let beyond_linear = r.u8().map_err(corrupt)? != 0;
        let mut implausible = [false; 3];
        for b in &mut implausible {
            *b = r.u8().map_err(corrupt)? != 0;
        }
        let last_motion = match r.u8().map_err(corrupt)? {
            0 => None,
            _ => {
                let mut v = [0.0; 14];
                for x in &mut v {
                    *x = r.f64().map_err(corrupt)?;
                }
                let three = |at: usize| [v[at], v[at + 1], v[at + 2]];
                Some(HermiteMotion {
                    t0: v[0],
                    h: v[1],
                    p0: three(2),
                    v0: three(5),
                    p1: three(8),
                    v1: three(11),
                })
            }
        };
        if r.u8().map_err(corrupt)? != 0 {
            let mut physics = match self.physics.take() {
                Some(p) => p,
                None => self.parameters.build_physics()?,
            };
            let restored = physics.restore_bytes(r.rest()).map_err(|e| e.to_string());
            self.physics = Some(physics);
            restored?;
        } else {
            self.physics = None;
        }
        self.beyond_linear = beyond_linear;
        self.implausible = implausible;
        self.last_motion = last_motion;
        self.healthy = healthy;
        self.input = input;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::Causality;

    #[test]
    fn the_table_builds_and_every_variable_reads_and_writes_its_own_value() {
        let info = model_info();
        let mut tank = MpsTank::new();
        let mut distinct = 0.5;
        for v in info
            .variables
            .iter()
            .filter(|v| v.causality != Causality::Output)
        {
            if v.declared_type.is_some() || v.var_type != crate::fmi2::variables::VarType::Real {
                continue;
            }
            distinct += 0.125;
            tank.set_real(v.value_reference, distinct).unwrap();
            assert_eq!(tank.get_real(v.value_reference), distinct, "{}", v.name);
        }
        let e = tank.set_real(330, 1.0).unwrap_err();
        assert_eq!(e, "force.x cannot be set");
        assert!(
            tank.set_integer(13, 4)
                .unwrap_err()
                .contains("solver.scheme")
        );
        tank.set_integer(13, 3).unwrap();
        assert_eq!(tank.get_integer(13), 3);
        assert!(
            tank.set_integer(15, 3)
                .unwrap_err()
                .contains("solver.model")
        );
        tank.set_integer(15, 2).unwrap();
        assert!(
            tank.set_integer(23, 1)
                .unwrap_err()
                .contains("shallow.cells")
        );
        assert!(
            tank.set_integer(14, -1)
                .unwrap_err()
                .contains("solver.threads")
        );
        assert!(
            tank.set_integer(16, 0)
                .unwrap_err()
                .contains("linear.modes")
        );
    }

    #[test]
    fn a_state_restores_the_inputs_and_the_physics_and_refuses_bad_bytes() {
        let mut tank = MpsTank::new();
        tank.set_integer(15, TankModel::Linear.index()).unwrap();
        tank.initialize(0.0).unwrap();
        for k in 0..5 {
            tank.set_real(VR_MOTION, 0.01 * k as f64).unwrap();
            tank.do_step(0.01 * k as f64, 0.01).unwrap();
        }
        let saved = tank.save_state();
        tank.set_real(VR_MOTION, 0.2).unwrap();
        tank.do_step(0.05, 0.01).unwrap();
        let moved = tank.get_real(330);
        tank.load_state(&saved).unwrap();
        assert_eq!(tank.save_state(), saved);
        tank.set_real(VR_MOTION, 0.2).unwrap();
        tank.do_step(0.05, 0.01).unwrap();
        assert_eq!(tank.get_real(330).to_bits(), moved.to_bits());
        assert!(tank.load_state(&saved[..saved.len() / 2]).is_err());
        assert!(
            tank.load_state(&[])
                .unwrap_err()
                .contains("corrupt MpsTank state")
        );
    }
}
