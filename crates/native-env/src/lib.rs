//! A batched native vector environment over the auv_fmu FMU, for Python (`auv_fmu_native`, built by maturin with
//! the `python` feature; `make native`).
//!
//! [`batch::Batch`] holds N instances of the shipped FMU, loaded through `fmi-import` (the FMI C API stays the only
//! way into the vehicle), and steps them all per call, optionally over threads, writing observations, rewards,
//! terminations and truncations into the caller's buffers. The environments' definitions stay in Python
//! (`auv_fmu_gym.envs`): the episode draws and resets go through the FMPy environments' own code, and the rewards
//! here ([`reward`]) are theirs term by term, bitwise.

pub mod batch;
pub mod pool;
pub mod reward;

#[cfg(feature = "python")]
mod python;
