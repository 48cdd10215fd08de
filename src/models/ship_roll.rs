//! ShipRoll: a one-degree-of-freedom roll model of a vessel or test rig,
//! (I + a) theta'' + b theta' + c theta = M_wave(t) + M_tank, M_wave = M0 sin(2 pi t / T_w).
//! The tank moment is held over each communication step (MpsTank gives its step mean), and the
//! equation is integrated by classical Runge-Kutta with sub-steps of at most 1 ms.

use crate::fmi2::instance::standard_log_categories;
use crate::fmi2::model::{CoSimModel, LogMessage};
use crate::fmi2::table::{Declared, Table};
use crate::fmi2::variables::{ModelInfo, OspPort, OspPortKind, Unit};

pub const GUID: &str = "{0b6f7a52-9c1e-4d8f-b3a4-2e5d6c7f8a91}";

/// Value reference of `tank.moment`.
const VR_TANK_MOMENT: u32 = 100;

/// Largest integration sub-step \[s\].
const MAX_DT: f64 = 1e-3;

/// A declaration of this model.
type D = Declared<ShipRoll>;

/// A getter and setter of a Real field.
macro_rules! field {
    ($field:ident) => {
        (
            |m: &ShipRoll, _| m.$field,
            |m: &mut ShipRoll, _, v| {
                m.$field = v;
                Ok(())
            },
        )
    };
}

fn declarations() -> Vec<D> {
    vec![
        D::parameter(
            "ship.inertia",
            1,
            "kg.m2",
            "Roll inertia I",
            field!(inertia),
        ),
        D::parameter(
            "ship.added_inertia",
            2,
            "kg.m2",
            "Added roll inertia a",
            field!(added_inertia),
        ),
        D::parameter(
            "ship.damping",
            3,
            "N.m.s/rad",
            "Linear roll damping b",
            field!(damping),
        ),
        D::parameter(
            "ship.restoring",
            4,
            "N.m/rad",
            "Roll restoring stiffness c",
            field!(restoring),
        ),
        D::parameter(
            "wave.moment_amplitude",
            5,
            "N.m",
            "Amplitude M0 of the harmonic wave moment",
            field!(wave_moment),
        ),
        D::parameter(
            "wave.period",
            6,
            "s",
            "Period of the wave moment",
            field!(wave_period),
        ),
        D::parameter(
            "roll.theta0",
            7,
            "rad",
            "Initial roll angle",
            field!(theta0),
        ),
        D::input(
            "tank.moment",
            VR_TANK_MOMENT,
            "N.m",
            "Moment of the tank on the vessel, positive as theta",
            field!(tank_moment),
        ),
        D::output("roll.theta", 200, "rad", "Roll angle", |m, _| m.theta),
        D::output("roll.omega", 201, "rad/s", "Roll rate", |m, _| m.omega),
        D::output("roll.alpha", 202, "rad/s2", "Roll acceleration", |m, _| {
            m.alpha
        }),
    ]
}

/// The model description of ShipRoll (defaults: a test rig with a 1.3 s natural period).
pub fn model_info() -> ModelInfo {
    let d = ShipRoll::default();
    let v = Table::new(declarations()).variables(&d);
    let unit = Unit::new;
    ModelInfo {
        model_name: "ShipRoll",
        model_identifier: "ShipRoll",
        guid: GUID,
        description: "One-degree-of-freedom roll of a vessel or test rig under a harmonic wave moment and a tank moment",
        version: env!("CARGO_PKG_VERSION"),
        units: vec![
            unit("rad", 0, 0, 0, 1),
            unit("rad/s", 0, 0, -1, 1),
            unit("rad/s2", 0, 0, -2, 1),
            unit("s", 0, 0, 1, 0),
            unit("kg.m2", 1, 2, 0, 0),
            unit("N.m", 1, 2, -2, 0),
            unit("N.m/rad", 1, 2, -2, -1),
            unit("N.m.s/rad", 1, 2, -1, -1),
        ],
        enumerations: vec![],
        log_categories: standard_log_categories(),
        default_step: 0.01,
        default_stop: 20.0,
        // The hull's side of the coupling: roll angle out, the tank's moment in.
        osp_ports: vec![OspPort {
            kind: OspPortKind::AngularMechanicalQuasi,
            name: "ship.roll",
            effort: vec!["tank.moment"],
            displacement: vec!["roll.theta"],
        }],
        variables: v,
    }
}

pub fn create() -> Box<dyn CoSimModel> {
    Box::new(ShipRollModel {
        table: Table::new(declarations()),
        ship: ShipRoll::default(),
    })
}

/// The exported model: the ship and its variables.
struct ShipRollModel {
    table: Table<ShipRoll>,
    ship: ShipRoll,
}

#[derive(Clone, Debug)]
pub struct ShipRoll {
    inertia: f64,
    added_inertia: f64,
    damping: f64,
    restoring: f64,
    wave_moment: f64,
    wave_period: f64,
    theta0: f64,
    tank_moment: f64,
    theta: f64,
    omega: f64,
    alpha: f64,
    time: f64,
}

impl Default for ShipRoll {
    /// A rig of total inertia 20 kg m2 with restoring 467 N m/rad: natural period 1.3 s, 5 %
    /// critical damping, driven by a 2 N m wave moment at 1.3 s.
    fn default() -> Self {
        let (inertia, added_inertia) = (18.0, 2.0);
        let total = inertia + added_inertia;
        let omega_n = 2.0 * std::f64::consts::PI / 1.3;
        let restoring = total * omega_n * omega_n;
        Self {
            inertia,
            added_inertia,
            damping: 2.0 * 0.05 * total * omega_n,
            restoring,
            wave_moment: 2.0,
            wave_period: 1.3,
            theta0: 0.0,
            tank_moment: 0.0,
            theta: 0.0,
            omega: 0.0,
            alpha: 0.0,
            time: 0.0,
        }
    }
}

impl ShipRoll {
    fn acceleration(&self, t: f64, theta: f64, omega: f64) -> f64 {
        let wave = self.wave_moment * (2.0 * std::f64::consts::PI * t / self.wave_period).sin();
        (wave + self.tank_moment - self.damping * omega - self.restoring * theta)
            / (self.inertia + self.added_inertia)
    }
}

impl CoSimModel for ShipRollModel {
    fn get_real(&self, vr: u32) -> f64 {
        self.table.get(&self.ship, vr)
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let (set, k) = self.table.setter(vr)?;
        set(&mut self.ship, k, value)
    }

    fn get_integer(&self, _vr: u32) -> i32 {
        0
    }

    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), String> {
        self.table.setter::<i32>(vr).map(|_| ())
    }

    fn get_boolean(&self, _vr: u32) -> bool {
        false
    }

    fn set_input_derivative(&mut self, _vr: u32, _order: i32, _value: f64) -> Result<(), String> {
        // The tank moment is a step mean: it is held, its derivatives are not used.
        Ok(())
    }

    fn initialize(&mut self, start_time: f64) -> Result<Vec<LogMessage>, String> {
        self.ship.initialize(start_time)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<Vec<LogMessage>, String> {
        self.ship.do_step(t, h)
    }

    fn save_state(&self) -> Vec<u8> {
        self.ship.save_state()
    }

    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        self.ship.load_state(bytes)
    }
}

impl ShipRoll {
    pub fn initialize(&mut self, start_time: f64) -> Result<Vec<LogMessage>, String> {
        let check = |name: &str, v: f64, ok: bool| {
            if ok {
                Ok(())
            } else {
                Err(format!("{name} = {v} is out of range"))
            }
        };
        check(
            "ship.inertia + ship.added_inertia (must be > 0)",
            self.inertia + self.added_inertia,
            self.inertia + self.added_inertia > 0.0,
        )?;
        check(
            "ship.damping (must be >= 0)",
            self.damping,
            self.damping >= 0.0,
        )?;
        check(
            "ship.restoring (must be >= 0)",
            self.restoring,
            self.restoring >= 0.0,
        )?;
        check(
            "wave.period (must be > 0)",
            self.wave_period,
            self.wave_period > 0.0,
        )?;
        self.time = start_time;
        self.theta = self.theta0;
        self.omega = 0.0;
        self.alpha = self.acceleration(start_time, self.theta, 0.0);
        Ok(Vec::new())
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Vec<LogMessage>, String> {
        let n = (h / MAX_DT).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        let (mut th, mut om) = (self.theta, self.omega);
        for k in 0..n {
            let tk = t + k as f64 * dt;
            let a1 = self.acceleration(tk, th, om);
            let (t2, o2) = (th + 0.5 * dt * om, om + 0.5 * dt * a1);
            let a2 = self.acceleration(tk + 0.5 * dt, t2, o2);
            let (t3, o3) = (th + 0.5 * dt * o2, om + 0.5 * dt * a2);
            let a3 = self.acceleration(tk + 0.5 * dt, t3, o3);
            let (t4, o4) = (th + dt * o3, om + dt * a3);
            let a4 = self.acceleration(tk + dt, t4, o4);
            th += dt / 6.0 * (om + 2.0 * o2 + 2.0 * o3 + o4);
            om += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        }
        if !(th.is_finite() && om.is_finite()) {
            return Err(format!("roll state became non-finite at t = {}", t + h));
        }
        self.theta = th;
        self.omega = om;
        self.time = t + h;
        self.alpha = self.acceleration(self.time, th, om);
        Ok(Vec::new())
    }

    pub fn save_state(&self) -> Vec<u8> {
        [
            self.tank_moment,
            self.theta,
            self.omega,
            self.alpha,
            self.time,
        ]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect()
    }

    pub fn load_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        if bytes.len() != 40 {
            return Err(format!("ShipRoll state has 40 bytes, got {}", bytes.len()));
        }
        let v: Vec<f64> = bytes
            .chunks(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8])))
            .collect();
        self.tank_moment = v[0];
        self.theta = v[1];
        self.omega = v[2];
        self.alpha = v[3];
        self.time = v[4];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_decay_matches_the_damped_oscillator() {
        let mut m = ShipRoll {
            wave_moment: 0.0,
            theta0: 0.1,
            ..Default::default()
        };
        m.initialize(0.0).unwrap();
        let total = m.inertia + m.added_inertia;
        let (wn, zeta) = (
            (m.restoring / total).sqrt(),
            m.damping / (2.0 * (m.restoring * total).sqrt()),
        );
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        for k in 0..200 {
            m.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        let t = 2.0;
        let exact =
            0.1 * (-zeta * wn * t).exp() * ((wd * t).cos() + zeta * wn / wd * (wd * t).sin());
        assert!((m.theta - exact).abs() < 1e-9, "{} vs {exact}", m.theta);
    }

    #[test]
    fn steady_response_to_a_static_tank_moment() {
        let mut m = ShipRoll {
            wave_moment: 0.0,
            damping: 200.0,
            ..Default::default()
        };
        m.initialize(0.0).unwrap();
        m.tank_moment = 10.0;
        for k in 0..2000 {
            m.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        assert!((m.theta - 10.0 / m.restoring).abs() < 1e-6);
    }
}
