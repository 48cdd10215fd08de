//! A generic FMI 2.0 Co-Simulation layer. A model implements [`model::CoSimModel`] (its
//! variable table, values and step); this layer owns the C ABI, the state machine, logging,
//! FMU states and the modelDescription.xml. It knows nothing of particles.

pub mod abi;
pub mod instance;
pub mod model;
pub mod osp;
pub mod table;
pub mod types;
pub mod variables;
pub mod xml;
