//! The policy runtime: runs agents exported by `auv-fmu-gym export` in closed loop with the `auv_fmu` FMU,
//! through its FMI 2.0 C API (no Python), on the scenarios of a suite, and reports metrics and statistics.
//!
//! - [`locate`]: where the FMU and the suites file are when none is named (a checkout, else the bundle);
//! - [`session`]: the FMU session below them all: the extracted archive, status checks, initialization;
//! - [`suite`]: the suites file and the one expansion of a scenario into FMU parameter values;
//! - [`uncertainty`]: a condition's vehicle, sensor and actuator distributions, drawn by that expansion;
//! - [`controller`]: the controller grammar (`pid`, `LABEL=A.json[+B.json]`), with [`gains`] and [`avoidance`],
//!   the parameter files a controller may fly with, [`adaptive`], the adaptive PID, [`field`], the potential-field
//!   avoidance, and [`detour`], the rule with a memory, both flown through the autopilots' setpoints;
//! - [`closed_loop`]: one scenario flown by one controller on one FMU instance;
//! - [`metrics`]: the figures of a run, with the paper's rewards;
//! - [`runner`]: many scenarios on worker threads, one instance each;
//! - [`stats`]: bootstrap intervals, paired differences against a baseline;
//! - [`report`]: the `auv-fmu-eval` JSON document, CSV and console table.

pub mod adaptive;
pub mod avoidance;
pub mod closed_loop;
pub mod controller;
pub mod detour;
pub mod field;
pub mod gains;
pub mod locate;
pub mod metrics;
/// The network code, shared with the agent FMUs (crates/auv-policy).
pub use auv_policy as policy;
pub mod report;
pub mod rng;
pub mod runner;
pub mod session;
pub mod stats;
pub mod suite;
pub mod uncertainty;
