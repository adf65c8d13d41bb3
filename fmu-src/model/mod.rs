//! The vehicle, guidance, current and autopilots: plain Rust that knows nothing of FMI.

pub mod actuators;
pub mod autopilot;
pub mod avoidance;
pub mod colav;
pub mod coriolis;
pub mod current;
pub mod damping;
pub mod dynamics;
pub mod fingerprint;
pub mod gnc;
pub mod guidance;
pub mod integrator;
pub mod lauv;
pub mod mass;
pub mod observation;
pub mod obstacles;
pub mod path;
pub mod restoring;
pub mod sensors;
pub mod simulator;
pub mod sonar;

#[cfg(test)]
mod colav_tests;

#[cfg(test)]
mod tests;

#[cfg(test)]
mod uncertainty_tests;
