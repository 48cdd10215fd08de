//! The MPS physics core: the tank's description (`crate::tank`) and a spacing -> particles ->
//! steps -> measurements. No FMI in here.

pub mod energy;
pub mod error;
pub mod kernel;
pub mod measure;
pub mod neighbours;
pub mod operators;
pub mod pair_collision;
pub mod parallel;
pub mod particles;
pub mod physics;
pub mod pressure;
pub mod prism;
pub mod scene;
pub mod scheme;
pub mod section;
pub mod sensor;
pub mod solver;
pub mod state;
pub mod step;

pub use error::SolverError;
pub use kinematics::{TankKinematics, TankMotion, TankPose};
pub use measure::Measurements;
pub use scene::{SceneConfig, SceneError};
pub use scheme::{PressureScheme, SchemeOptions};
pub use solver::{AdvanceReport, Solver, Solver3d, SolverSettings, StepProfile};

pub use crate::tank::{Vec2, kinematics};

/// Number of space dimensions of the model.
pub const DIM: usize = 2;
