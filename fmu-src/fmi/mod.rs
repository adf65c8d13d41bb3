//! The FMI 2.0 co-simulation layer: generic over the variable table that `build.rs` generates from the
//! model description, and blind to the physics behind [`bindings`].

pub mod api;
pub mod bindings;
pub mod instance;
pub mod logging;
pub mod registry;
pub mod state;
pub mod types;
pub mod variables;
