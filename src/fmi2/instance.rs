//! One FMU instance: the FMI 2.0 CS state machine, value access checks, logging, FMU states.

use super::model::{CoSimModel, LogMessage, ModelEntry};
use super::types::*;
use super::variables::{Causality, CausalityIndex, ModelInfo, VarType};
use std::ffi::CString;

/// FMI 2.0 CS states (spec section 4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl State {
    /// Every state, in the order of its code.
    const ALL: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];
}

/// Calls and the states that allow them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValue,
    SetParameter,
    SetInput,
    SetInputDerivatives,
    DoStep,
    GetStatus,
    GetFmuState,
    SetFmuState,
}

impl Call {
    fn allowed(self, s: State) -> bool {
        use State::*;
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => s == Instantiated,
            Call::ExitInitializationMode => s == InitializationMode,
            Call::Terminate => matches!(s, StepComplete | StepFailed),
            Call::Reset => true,
            Call::GetValue => matches!(
                s,
                InitializationMode | StepComplete | StepFailed | Terminated | Error
            ),
            Call::SetParameter => matches!(s, Instantiated | InitializationMode),
            Call::SetInput | Call::SetInputDerivatives => {
                matches!(s, Instantiated | InitializationMode | StepComplete)
            }
            Call::DoStep => s == StepComplete,
            Call::GetStatus => matches!(s, StepComplete | StepFailed | Terminated),
            Call::GetFmuState => matches!(
                s,
                Instantiated | InitializationMode | StepComplete | StepFailed | Terminated
            ),
            Call::SetFmuState => matches!(
                s,
                Instantiated | InitializationMode | StepComplete | StepFailed | Terminated
            ),
        }
    }
}

/// Log categories every model of this layer declares.
pub const LOG_ERROR: &str = "logStatusError";
pub const LOG_WARNING: &str = "logStatusWarning";
pub const LOG_SOLVER: &str = "logSolver";
pub const LOG_CALLS: &str = "logCalls";

pub fn standard_log_categories() -> Vec<(&'static str, &'static str)> {
    vec![
        (LOG_ERROR, "Invalid calls, bad arguments and failed steps"),
        (LOG_WARNING, "Questionable inputs and recoverable problems"),
        (LOG_SOLVER, "Solver diagnostics after each step"),
        (LOG_CALLS, "Every FMI call"),
    ]
}

/// A saved FMU state: instance bookkeeping plus the model's bytes.
#[derive(Clone, Debug)]
pub struct SavedState {
    state: State,
    time: f64,
    model: Vec<u8>,
}

const STATE_MAGIC: &[u8; 4] = b"FMS1";

impl SavedState {
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = STATE_MAGIC.to_vec();
        b.push(state_code(self.state));
        b.extend_from_slice(&self.time.to_le_bytes());
        b.extend_from_slice(&self.model);
        b
    }

    pub fn from_bytes(b: &[u8]) -> Result<Self, String> {
        if b.len() < 13 || &b[..4] != STATE_MAGIC {
            return Err("not a serialized FMU state of this FMU".into());
        }
        let state = state_from_code(b[4]).ok_or("corrupt FMU state (bad state code)")?;
        let time = f64::from_le_bytes(b[5..13].try_into().map_err(|_| "corrupt FMU state")?);
        Ok(Self {
            state,
            time,
            model: b[13..].to_vec(),
        })
    }
}

fn state_code(s: State) -> u8 {
    s as u8
}

fn state_from_code(c: u8) -> Option<State> {
    State::ALL.get(c as usize).copied()
}

/// One instance.
pub struct Instance {
    pub name: String,
    pub info: ModelInfo,
    index: CausalityIndex,
    entry: &'static ModelEntry,
    model: Box<dyn CoSimModel>,
    pub state: State,
    callbacks: Fmi2CallbackFunctions,
    logging_on: bool,
    enabled: Vec<bool>,
    start_time: f64,
    stop_time: Option<f64>,
    pub time: f64,
    last_step_status: Fmi2Status,
    /// The texts of the last fmi2GetString, which the host reads through pointers into them.
    strings: Vec<CString>,
}

// The host's callback pointers and environment are used only from the thread that calls into
// this instance; FMI forbids concurrent calls on one instance.
unsafe impl Send for Instance {}

impl Instance {
    pub fn new(
        name: String,
        entry: &'static ModelEntry,
        callbacks: Fmi2CallbackFunctions,
        logging_on: bool,
    ) -> Self {
        let info = (entry.info)();
        let n = info.log_categories.len();
        Self {
            name,
            index: CausalityIndex::new(&info),
            info,
            entry,
            model: (entry.create)(),
            state: State::Instantiated,
            callbacks,
            logging_on,
            enabled: vec![true; n],
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            last_step_status: Fmi2Status::Ok,
            strings: Vec::new(),
        }
    }

    /// Sends a message to the host's logger. Errors are always sent; other messages only with
    /// debug logging on and their category enabled.
    pub fn log(&self, status: Fmi2Status, category: &str, message: &str) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        // Errors and warnings reach the master whatever the debug-logging switch says.
        let is_error = matches!(
            status,
            Fmi2Status::Error | Fmi2Status::Fatal | Fmi2Status::Warning
        );
        let enabled = self
            .info
            .log_categories
            .iter()
            .position(|(c, _)| *c == category)
            .map(|k| self.enabled[k])
            .unwrap_or(true);
        if !(is_error || self.logging_on && enabled) {
            return;
        }
        let clean = |s: &str| CString::new(s.replace('\0', " ")).unwrap_or_default();
        let (name, cat, msg) = (clean(&self.name), clean(category), clean(message));
        let fmt = c"%s";
        // SAFETY: the host gave us this logger; we pass a "%s" format and one C string.
        unsafe {
            logger(
                self.callbacks.component_environment,
                name.as_ptr(),
                status as i32,
                cat.as_ptr(),
                fmt.as_ptr(),
                msg.as_ptr(),
            );
        }
    }

    /// Logs and returns fmi2Error.
    pub fn error(&self, message: &str) -> Fmi2Status {
        self.log(Fmi2Status::Error, LOG_ERROR, message);
        Fmi2Status::Error
    }

    /// Checks that `call` is allowed now; logs why not.
    pub fn check(&self, call: Call, function: &str) -> Result<(), Fmi2Status> {
        if self.logging_on {
            self.log(Fmi2Status::Ok, LOG_CALLS, function);
        }
        if call.allowed(self.state) {
            Ok(())
        } else {
            Err(self.error(&format!(
                "{function} is not allowed in state {:?}",
                self.state
            )))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Fmi2Status {
        self.logging_on = on;
        if categories.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Fmi2Status::Ok;
        }
        for c in categories {
            match self.info.log_categories.iter().position(|(n, _)| n == c) {
                Some(k) => self.enabled[k] = on,
                None => {
                    return self.error(&format!("fmi2SetDebugLogging: unknown log category '{c}'"));
                }
            }
        }
        Fmi2Status::Ok
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Fmi2Status {
        if !start.is_finite() || stop.is_some_and(|s| !s.is_finite() || s < start) {
            return self.error(&format!(
                "fmi2SetupExperiment: bad times start = {start}, stop = {stop:?}"
            ));
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Fmi2Status::Ok
    }

    pub fn enter_initialization(&mut self) -> Fmi2Status {
        self.state = State::InitializationMode;
        Fmi2Status::Ok
    }

    /// Logs what the model reported: diagnostics under logSolver, warnings always.
    fn log_all(&self, messages: Vec<LogMessage>) {
        for m in messages {
            match m {
                LogMessage::Info(l) => self.log(Fmi2Status::Ok, LOG_SOLVER, &l),
                LogMessage::Warning(l) => self.log(Fmi2Status::Warning, LOG_WARNING, &l),
            }
        }
    }

    pub fn exit_initialization(&mut self) -> Fmi2Status {
        match self.model.initialize(self.start_time) {
            Ok(messages) => {
                self.log_all(messages);
                self.time = self.start_time;
                self.state = State::StepComplete;
                Fmi2Status::Ok
            }
            Err(e) => {
                self.state = State::Error;
                self.error(&format!("fmi2ExitInitializationMode: {e}"))
            }
        }
    }

    pub fn terminate(&mut self) -> Fmi2Status {
        self.state = State::Terminated;
        Fmi2Status::Ok
    }

    pub fn reset(&mut self) -> Fmi2Status {
        self.model = (self.entry.create)();
        self.state = State::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.last_step_status = Fmi2Status::Ok;
        Fmi2Status::Ok
    }

    /// Checks a value reference for a get or set of `var_type`; returns its causality.
    fn variable(
        &self,
        var_type: VarType,
        vr: u32,
        function: &str,
    ) -> Result<Causality, Fmi2Status> {
        match self.index.causality(var_type, vr) {
            Some(c) => Ok(c),
            None => Err(self.error(&format!(
                "{function}: no {} variable with value reference {vr}",
                var_type.xml_name()
            ))),
        }
    }

    /// Checks the state and every value reference of a get, then reads each value.
    fn get<T>(
        &self,
        var_type: VarType,
        function: &str,
        vr: &[u32],
        out: &mut [T],
        read: impl Fn(&dyn CoSimModel, u32) -> T,
    ) -> Fmi2Status {
        if let Err(s) = self.check(Call::GetValue, function) {
            return s;
        }
        for (slot, &r) in out.iter_mut().zip(vr) {
            if let Err(s) = self.variable(var_type, r, function) {
                return s;
            }
            *slot = read(self.model.as_ref(), r);
        }
        Fmi2Status::Ok
    }

    pub fn get_real(&self, vr: &[u32], out: &mut [f64]) -> Fmi2Status {
        self.get(VarType::Real, "fmi2GetReal", vr, out, |m, r| m.get_real(r))
    }

    pub fn get_integer(&self, vr: &[u32], out: &mut [i32]) -> Fmi2Status {
        self.get(VarType::Integer, "fmi2GetInteger", vr, out, |m, r| {
            m.get_integer(r)
        })
    }

    pub fn get_boolean(&self, vr: &[u32], out: &mut [i32]) -> Fmi2Status {
        self.get(VarType::Boolean, "fmi2GetBoolean", vr, out, |m, r| {
            if m.get_boolean(r) {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            }
        })
    }

    /// Reads String variables; the texts stay valid until the next call of this instance
    /// that returns strings (FMI 2.0 section 2.1.7).
    pub fn get_string(&mut self, vr: &[u32], out: &mut [*const std::ffi::c_char]) -> Fmi2Status {
        let mut texts = vec![String::new(); vr.len()];
        let status = self.get(VarType::String, "fmi2GetString", vr, &mut texts, |m, r| {
            m.get_string(r)
        });
        if status != Fmi2Status::Ok {
            return status;
        }
        self.strings = texts
            .iter()
            .map(|t| CString::new(t.replace('\0', " ")).unwrap_or_default())
            .collect();
        for (slot, text) in out.iter_mut().zip(&self.strings) {
            *slot = text.as_ptr();
        }
        Fmi2Status::Ok
    }

    /// A variable's name for messages ("value reference N" if there is none of that type).
    fn name_of(&self, var_type: VarType, vr: u32) -> String {
        match self.index.position(var_type, vr) {
            Some(n) => self.info.variables[n].name.clone(),
            None => format!("value reference {vr}"),
        }
    }

    /// Whether a set of a variable with `causality` is allowed in the current state.
    fn check_set(
        &self,
        var_type: VarType,
        causality: Causality,
        function: &str,
        vr: u32,
    ) -> Result<(), Fmi2Status> {
        let call = match causality {
            Causality::Parameter => Call::SetParameter,
            Causality::Input => Call::SetInput,
            Causality::Output => {
                return Err(self.error(&format!(
                    "{function}: {} is an output and cannot be set",
                    self.name_of(var_type, vr)
                )));
            }
        };
        if call.allowed(self.state) {
            Ok(())
        } else {
            Err(self.error(&format!(
                "{function}: {} ({}) cannot be set in state {:?}",
                self.name_of(var_type, vr),
                causality.xml_name(),
                self.state
            )))
        }
    }

    /// Checks every value reference of a set (type, causality, state, a finite value), then
    /// writes each value.
    fn set<T: Clone + std::fmt::Display>(
        &mut self,
        var_type: VarType,
        function: &str,
        vr: &[u32],
        values: &[T],
        finite: impl Fn(T) -> bool,
        write: impl Fn(&mut dyn CoSimModel, u32, T) -> Result<(), String>,
    ) -> Fmi2Status {
        for (&r, v) in vr.iter().zip(values.iter().cloned()) {
            let c = match self.variable(var_type, r, function) {
                Ok(c) => c,
                Err(s) => return s,
            };
            if let Err(s) = self.check_set(var_type, c, function, r) {
                return s;
            }
            if !finite(v.clone()) {
                let name = self.name_of(var_type, r);
                return self.error(&format!("{function}: {name} got a non-finite value {v}"));
            }
            if let Err(e) = write(self.model.as_mut(), r, v) {
                return self.error(&format!("{function}: {e}"));
            }
        }
        Fmi2Status::Ok
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Fmi2Status {
        let finite = |v: f64| v.is_finite();
        self.set(
            VarType::Real,
            "fmi2SetReal",
            vr,
            values,
            finite,
            |m, r, v| m.set_real(r, v),
        )
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Fmi2Status {
        self.set(
            VarType::Integer,
            "fmi2SetInteger",
            vr,
            values,
            |_| true,
            |m, r, v| m.set_integer(r, v),
        )
    }

    pub fn set_string(&mut self, vr: &[u32], values: &[String]) -> Fmi2Status {
        self.set(
            VarType::String,
            "fmi2SetString",
            vr,
            values,
            |_| true,
            |m, r, v| m.set_string(r, v),
        )
    }

    pub fn set_input_derivatives(
        &mut self,
        vr: &[u32],
        order: &[i32],
        values: &[f64],
    ) -> Fmi2Status {
        if let Err(s) = self.check(Call::SetInputDerivatives, "fmi2SetRealInputDerivatives") {
            return s;
        }
        for k in 0..vr.len() {
            match self.info.variable(VarType::Real, vr[k]) {
                Some(v) if v.causality == Causality::Input => {}
                _ => {
                    return self.error(&format!(
                        "fmi2SetRealInputDerivatives: {} is not a Real input",
                        self.name_of(VarType::Real, vr[k])
                    ));
                }
            }
            if !values[k].is_finite() {
                return self.error(&format!(
                    "fmi2SetRealInputDerivatives: non-finite derivative for {}",
                    self.name_of(VarType::Real, vr[k])
                ));
            }
            if let Err(e) = self.model.set_input_derivative(vr[k], order[k], values[k]) {
                return self.error(&format!("fmi2SetRealInputDerivatives: {e}"));
            }
        }
        Fmi2Status::Ok
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Fmi2Status {
        if let Err(s) = self.check(Call::DoStep, "fmi2DoStep") {
            return s;
        }
        if !(h > 0.0 && h.is_finite() && t.is_finite()) {
            return self.error(&format!(
                "fmi2DoStep: communication step size must be > 0 and finite, got {h}"
            ));
        }
        let tol = 1e-9 * t.abs().max(1.0);
        if (t - self.time).abs() > tol {
            return self.error(&format!(
                "fmi2DoStep: current time is {} but the step starts at {t}",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + tol
        {
            return self.error(&format!(
                "fmi2DoStep: step to {} passes the stop time {stop}",
                t + h
            ));
        }
        match self.model.do_step(t, h) {
            Ok(messages) => {
                self.log_all(messages);
                self.time = t + h;
                self.last_step_status = Fmi2Status::Ok;
                Fmi2Status::Ok
            }
            Err(e) => {
                self.state = State::Error;
                self.last_step_status = Fmi2Status::Error;
                self.error(&format!("fmi2DoStep from t = {t} s: {e}"))
            }
        }
    }

    pub fn last_step_status(&self) -> Fmi2Status {
        self.last_step_status
    }

    pub fn save(&self) -> SavedState {
        SavedState {
            state: self.state,
            time: self.time,
            model: self.model.save_state(),
        }
    }

    pub fn restore(&mut self, s: &SavedState) -> Fmi2Status {
        match self.model.load_state(&s.model) {
            Ok(()) => {
                self.state = s.state;
                self.time = s.time;
                Fmi2Status::Ok
            }
            Err(e) => self.error(&format!("fmi2SetFMUstate: {e}")),
        }
    }
}
