//! What an exported model provides to the FMI layer.

use super::variables::ModelInfo;

/// A co-simulation model behind the FMI layer. Value references reaching these methods have
/// been checked against the variable table (existence, type, causality, state).
pub trait CoSimModel: Send {
    fn get_real(&self, vr: u32) -> f64;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String>;
    fn get_integer(&self, vr: u32) -> i32;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;
    fn get_boolean(&self, vr: u32) -> bool;
    /// A String variable's value (a model without String variables keeps the default).
    fn get_string(&self, _vr: u32) -> String {
        String::new()
    }
    fn set_string(&mut self, vr: u32, _value: String) -> Result<(), String> {
        Err(format!("value reference {vr} is no String variable"))
    }
    /// The n-th time derivative (order >= 1) of a Real input at the start of the next step.
    fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> Result<(), String>;
    /// Checks the parameters and builds the simulation at `start_time`. Returns what the log
    /// should say about the setup (a setting that works but is not what its user likely wants).
    fn initialize(&mut self, start_time: f64) -> Result<Vec<LogMessage>, String>;
    /// Advances from `t` to exactly `t + h`. Returns what the log should say about it.
    fn do_step(&mut self, t: f64, h: f64) -> Result<Vec<LogMessage>, String>;
    /// Complete state as self-contained bytes.
    fn save_state(&self) -> Vec<u8>;
    /// Restores bytes from `save_state` of a model with the same parameters.
    fn load_state(&mut self, bytes: &[u8]) -> Result<(), String>;
}

/// A line for the log after initialisation or a step.
#[derive(Clone, Debug, PartialEq)]
pub enum LogMessage {
    /// Diagnostics (category logSolver, shown with debug logging on).
    Info(String),
    /// Something the master should know although the step succeeded (category logWarning,
    /// always logged).
    Warning(String),
}

/// How the ABI finds a model: by the GUID the host passes to fmi2Instantiate.
pub struct ModelEntry {
    pub info: fn() -> ModelInfo,
    pub create: fn() -> Box<dyn CoSimModel>,
}
