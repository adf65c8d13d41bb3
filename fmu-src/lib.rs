//! auv-fmu: the LAUV 6-DOF autonomous underwater vehicle of Havenstrom et al. (2021), with 3D waypoint
//! guidance, ocean current and PI/PID autopilots, as an FMI 2.0 co-simulation FMU.
//!
//! [`model`] is the physics and guidance in plain Rust; [`fmi`] is the thin C-ABI adapter over it.

pub mod fmi;
pub mod model;
pub mod provenance;
