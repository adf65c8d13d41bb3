//! The Python module `auv_fmu_native`: [`Batch`] as a class whose buffers are numpy arrays the caller allocates
//! and binds once (`bind`), so that a step passes only the actions. Errors of the FMU raise `FmuRefused` (a
//! RuntimeError) with the call and the FMU's last messages; misuse raises ValueError. No call panics across the
//! boundary: every Rust error becomes a Python exception.

use crate::batch::{Action, Batch as Core, Buffers, Episode, Io, Parameters};
use crate::reward::{Colav, Reward, Term};
use numpy::{
    PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::ffi::c_int;
use std::path::PathBuf;

create_exception!(
    auv_fmu_native,
    FmuRefused,
    PyRuntimeError,
    "An FMI call of one instance that did not return fmi2OK or fmi2Warning."
);

fn value_error(e: String) -> PyErr {
    PyValueError::new_err(e)
}

/// The caller's buffers, row i for instance i.
struct Bound {
    inputs: Py<PyArray2<f64>>,
    outputs: Py<PyArray2<f64>>,
    bools: Py<PyArray2<c_int>>,
    ints: Py<PyArray2<c_int>>,
    obs: Py<PyArray2<f32>>,
    rewards: Py<PyArray1<f64>>,
    terminated: Py<PyArray1<bool>>,
    truncated: Py<PyArray1<bool>>,
}

/// N instances of the FMU stepped per call (see the crate's documentation).
#[pyclass(module = "auv_fmu_native", unsendable)]
pub struct Batch {
    core: Core,
    buffers: Option<Bound>,
    reward: Option<Reward>,
}

fn check2<T: numpy::Element>(
    a: &pyo3::Bound<'_, PyArray2<T>>,
    rows: usize,
    cols: usize,
    what: &str,
) -> PyResult<()> {
    if a.shape() != [rows, cols] || !a.is_c_contiguous() {
        return Err(value_error(format!(
            "{what}: a C-contiguous ({rows}, {cols}) array expected, not shape {:?}",
            a.shape()
        )));
    }
    Ok(())
}

fn check1<T: numpy::Element>(
    a: &pyo3::Bound<'_, PyArray1<T>>,
    rows: usize,
    what: &str,
) -> PyResult<()> {
    if a.shape() != [rows] || !a.is_c_contiguous() {
        return Err(value_error(format!(
            "{what}: a C-contiguous ({rows},) array expected, not shape {:?}",
            a.shape()
        )));
    }
    Ok(())
}

/// A mutable slice of a bound array (checked contiguous and of its shape at `bind`).
///
/// # Safety
/// No other reference to the array's data may be live while the slice is used; the Python side keeps the
/// arrays private to one `NativeInstances` and calls the batch from one thread.
unsafe fn slice<'py, T: numpy::Element, D: numpy::ndarray::Dimension>(
    a: &pyo3::Bound<'py, numpy::PyArray<T, D>>,
) -> &'py mut [T] {
    let n = a.len();
    std::slice::from_raw_parts_mut(a.data(), n)
}

impl Batch {
    fn rows(&self, i: usize) -> PyResult<usize> {
        if i >= self.core.len() {
            return Err(value_error(format!(
                "instance {i} out of range (the batch has {})",
                self.core.len()
            )));
        }
        Ok(i)
    }

    fn bound(&self) -> PyResult<&Bound> {
        self.buffers
            .as_ref()
            .ok_or_else(|| value_error("bind the buffers first".into()))
    }
}

#[pymethods]
impl Batch {
    /// Extract `fmu`, load its library, instantiate `n` instances exchanging these value references.
    #[new]
    #[pyo3(signature = (fmu, n, inputs, outputs, bools, ints, threads = 1))]
    fn new(
        fmu: PathBuf,
        n: usize,
        inputs: Vec<u32>,
        outputs: Vec<u32>,
        bools: Vec<u32>,
        ints: Vec<u32>,
        threads: usize,
    ) -> PyResult<Batch> {
        if threads == 0 {
            return Err(value_error("threads must be at least 1".into()));
        }
        let io = Io {
            inputs,
            outputs,
            bools,
            ints,
        };
        let core = Core::new(&fmu, n, io, threads).map_err(FmuRefused::new_err)?;
        Ok(Batch {
            core,
            buffers: None,
            reward: None,
        })
    }

    fn __len__(&self) -> usize {
        self.core.len()
    }

    #[getter]
    fn threads(&self) -> usize {
        self.core.threads()
    }

    /// The arrays every later call reads and writes: inputs, outputs (n, k) float64; bools, ints (n, k) int32;
    /// obs (n, n_obs) float32; rewards (n,) float64; terminated, truncated (n,) bool.
    #[allow(clippy::too_many_arguments)]
    fn bind(
        &mut self,
        inputs: pyo3::Bound<'_, PyArray2<f64>>,
        outputs: pyo3::Bound<'_, PyArray2<f64>>,
        bools: pyo3::Bound<'_, PyArray2<c_int>>,
        ints: pyo3::Bound<'_, PyArray2<c_int>>,
        obs: pyo3::Bound<'_, PyArray2<f32>>,
        rewards: pyo3::Bound<'_, PyArray1<f64>>,
        terminated: pyo3::Bound<'_, PyArray1<bool>>,
        truncated: pyo3::Bound<'_, PyArray1<bool>>,
    ) -> PyResult<()> {
        let n = self.core.len();
        let io = self.core.io();
        check2(&inputs, n, io.inputs.len(), "inputs")?;
        check2(&outputs, n, io.outputs.len(), "outputs")?;
        check2(&bools, n, io.bools.len(), "bools")?;
        check2(&ints, n, io.ints.len(), "ints")?;
        check1(&rewards, n, "rewards")?;
        check1(&terminated, n, "terminated")?;
        check1(&truncated, n, "truncated")?;
        if obs.shape()[0] != n || !obs.is_c_contiguous() {
            return Err(value_error(format!(
                "obs: a C-contiguous array of {n} rows expected"
            )));
        }
        self.buffers = Some(Bound {
            inputs: inputs.unbind(),
            outputs: outputs.unbind(),
            bools: bools.unbind(),
            ints: ints.unbind(),
            obs: obs.unbind(),
            rewards: rewards.unbind(),
            terminated: terminated.unbind(),
            truncated: truncated.unbind(),
        });
        Ok(())
    }

    /// The end-to-end reward: `terms` [(index, weight)] in order, `metres` (scale - 1, (e, weight), (h, weight)).
    #[pyo3(signature = (terms, metres = None))]
    fn reward_end_to_end(&mut self, terms: Vec<Term>, metres: Option<(f64, Term, Term)>) {
        self.reward = Some(Reward::EndToEnd { terms, metres });
    }

    /// `rewards._gaussian(obs[angle], obs[track] * scale, command)` plus an optional wide term (weight, width).
    #[pyo3(signature = (angle, track, scale, weights, width, wide = None))]
    fn reward_gaussian(
        &mut self,
        angle: usize,
        track: usize,
        scale: f64,
        weights: [f64; 3],
        width: f64,
        wide: Option<(f64, f64)>,
    ) {
        self.reward = Some(Reward::Gaussian {
            angle,
            track,
            scale,
            weights,
            width,
            wide,
        });
    }

    /// `rewards.vertical_track` plus an optional Gaussian term (weight, width).
    #[pyo3(signature = (angle, track, scale, weights, gauss = None))]
    fn reward_quadratic(
        &mut self,
        angle: usize,
        track: usize,
        scale: f64,
        weights: [f64; 3],
        gauss: Option<(f64, f64)>,
    ) {
        self.reward = Some(Reward::Quadratic {
            angle,
            track,
            scale,
            weights,
            gauss,
        });
    }

    /// `rewards.path_colav`: the indices of chi~, upsilon~, phi, p and the first reading, the readings' weights
    /// and their sum, `[path, avoid, fin]` weights, the closeness scale and epsilon.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (chi, upsilon, phi, p, sonar, ray_weights, weight_sum, weights, scale, epsilon, track = None))]
    fn reward_colav(
        &mut self,
        chi: usize,
        upsilon: usize,
        phi: usize,
        p: usize,
        sonar: usize,
        ray_weights: Vec<f64>,
        weight_sum: f64,
        weights: [f64; 3],
        scale: f64,
        epsilon: f64,
        track: Option<(usize, usize, f64, f64)>,
    ) {
        self.reward = Some(Reward::Colav(Box::new(Colav {
            chi,
            upsilon,
            phi,
            p,
            sonar,
            ray_weights,
            weight_sum,
            weights,
            scale,
            epsilon,
            track,
        })));
    }

    /// The episode: action `k` drives input `k` as `clip(a_k, -1, 1) * scale[k] + offset[k]` (the agent table's
    /// numbers); `end_bool`, a Boolean output that ends the episode.
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (scale, offset, dt, max_steps, min_reward, n_obs, done_bool = 0, fin_rate_weight = None, end_bool = None))]
    fn configure(
        &mut self,
        scale: Vec<f64>,
        offset: Vec<f64>,
        dt: f64,
        max_steps: u64,
        min_reward: f64,
        n_obs: usize,
        done_bool: usize,
        fin_rate_weight: Option<f64>,
        end_bool: Option<usize>,
    ) -> PyResult<()> {
        let action = Action { scale, offset };
        let reward = self
            .reward
            .clone()
            .ok_or_else(|| value_error("set the reward first (reward_*)".into()))?;
        self.core
            .configure(Episode {
                action,
                reward,
                fin_rate_weight,
                dt,
                max_steps,
                min_reward,
                n_obs,
                done_bool,
                end_bool,
            })
            .map_err(value_error)
    }

    /// Every instance one environment step with `actions` (n, action width), float64, finite (the caller checks),
    /// but those where `skip` (n booleans) is true: their rows stay as they are.
    #[pyo3(signature = (actions, skip = None))]
    fn step(
        &mut self,
        py: Python<'_>,
        actions: PyReadonlyArray2<'_, f64>,
        skip: Option<PyReadonlyArray1<'_, bool>>,
    ) -> PyResult<()> {
        let b = self.bound()?;
        let (inputs, outputs, bools, ints) = (
            b.inputs.bind(py),
            b.outputs.bind(py),
            b.bools.bind(py),
            b.ints.bind(py),
        );
        let (obs, rewards, terminated, truncated) = (
            b.obs.bind(py),
            b.rewards.bind(py),
            b.terminated.bind(py),
            b.truncated.bind(py),
        );
        let actions = actions
            .as_slice()
            .map_err(|_| value_error("actions: a C-contiguous array expected".into()))?;
        let skip = match &skip {
            Some(mask) => mask
                .as_slice()
                .map_err(|_| value_error("skip: a C-contiguous array expected".into()))?,
            None => &[],
        };
        // SAFETY: the bound arrays were checked at bind; the GIL is held until allow_threads, which only the
        // batch's own threads run under, each on its own rows.
        let buffers = unsafe {
            Buffers {
                actions,
                inputs: slice(inputs),
                outputs: slice(outputs),
                bools: slice(bools),
                ints: slice(ints),
                obs: slice(obs),
                rewards: slice(rewards),
                terminated: slice(terminated),
                truncated: slice(truncated),
                skip,
            }
        };
        let core = &mut self.core;
        let result = if core.threads() > 1 {
            py.allow_threads(|| core.step(buffers))
        } else {
            core.step(buffers)
        };
        result.map_err(|errors| {
            let text: Vec<String> = errors
                .iter()
                .map(|(i, e)| format!("instance {i}: {e}"))
                .collect();
            FmuRefused::new_err(text.join("; "))
        })
    }

    /// A new episode of instance `i` with these parameters (grouped by type, see `batch::Parameters`).
    #[allow(clippy::too_many_arguments)]
    #[pyo3(signature = (i, reals, ints, bools, strings, order, names, start_time = 0.0))]
    fn reset(
        &mut self,
        py: Python<'_>,
        i: usize,
        reals: (Vec<u32>, Vec<f64>),
        ints: (Vec<u32>, Vec<i32>),
        bools: (Vec<u32>, Vec<bool>),
        strings: (Vec<u32>, Vec<String>),
        order: Vec<u8>,
        names: [Vec<String>; 4],
        start_time: f64,
    ) -> PyResult<()> {
        let i = self.rows(i)?;
        if reals.0.len() != reals.1.len()
            || ints.0.len() != ints.1.len()
            || bools.0.len() != bools.1.len()
            || strings.0.len() != strings.1.len()
            || order.iter().any(|k| *k > 3)
        {
            return Err(value_error(
                "parameters: value references and values differ in length".into(),
            ));
        }
        let p = Parameters {
            reals,
            ints,
            bools,
            strings,
            order,
            names,
        };
        let b = self.bound()?;
        let io = self.core.io();
        let (wo, wb, wn) = (io.outputs.len(), io.bools.len(), io.ints.len());
        // SAFETY: as in step; row i only.
        let (outputs, bools, ints) = unsafe {
            (
                &mut slice(b.outputs.bind(py))[i * wo..(i + 1) * wo],
                &mut slice(b.bools.bind(py))[i * wb..(i + 1) * wb],
                &mut slice(b.ints.bind(py))[i * wn..(i + 1) * wn],
            )
        };
        self.core
            .reset(i, &p, start_time, outputs, bools, ints)
            .map_err(FmuRefused::new_err)
    }

    /// Instance `i`'s bare step by `h` (FmuInstance.step): its input row as it is, the outputs read.
    fn advance(&mut self, py: Python<'_>, i: usize, h: f64) -> PyResult<()> {
        let i = self.rows(i)?;
        let b = self.bound()?;
        let io = self.core.io();
        let (wi, wo, wb, wn) = (
            io.inputs.len(),
            io.outputs.len(),
            io.bools.len(),
            io.ints.len(),
        );
        // SAFETY: as in step; row i only.
        let (inputs, outputs, bools, ints) = unsafe {
            (
                &slice(b.inputs.bind(py))[i * wi..(i + 1) * wi],
                &mut slice(b.outputs.bind(py))[i * wo..(i + 1) * wo],
                &mut slice(b.bools.bind(py))[i * wb..(i + 1) * wb],
                &mut slice(b.ints.bind(py))[i * wn..(i + 1) * wn],
            )
        };
        self.core
            .advance(i, h, inputs, outputs, bools, ints)
            .map_err(FmuRefused::new_err)
    }

    fn get_real(&mut self, i: usize, vrs: Vec<u32>) -> PyResult<Vec<f64>> {
        self.core.get_real(i, &vrs).map_err(FmuRefused::new_err)
    }

    fn get_integer(&mut self, i: usize, vrs: Vec<u32>) -> PyResult<Vec<i32>> {
        self.core.get_integer(i, &vrs).map_err(FmuRefused::new_err)
    }

    fn get_boolean(&mut self, i: usize, vrs: Vec<u32>) -> PyResult<Vec<bool>> {
        self.core.get_boolean(i, &vrs).map_err(FmuRefused::new_err)
    }

    fn get_string(&mut self, i: usize, vrs: Vec<u32>) -> PyResult<Vec<String>> {
        self.core.get_string(i, &vrs).map_err(FmuRefused::new_err)
    }

    /// The FMU's last log messages of instance `i` since its reset, as `[status] text`.
    fn messages(&mut self, i: usize) -> PyResult<Vec<String>> {
        self.core.messages(i).map_err(value_error)
    }

    /// Instance `i`'s simulated time.
    fn time(&self, i: usize) -> PyResult<f64> {
        self.core
            .time(self.rows(i)?)
            .ok_or_else(|| value_error("no such instance".into()))
    }

    /// (steps, return, last fin command) of instance `i`'s episode.
    fn episode_state(&self, i: usize) -> PyResult<(u64, f64, f64)> {
        self.core
            .episode_state(self.rows(i)?)
            .ok_or_else(|| value_error("no such instance".into()))
    }

    /// Refuse instance `i`'s later calls (all instances are freed with the batch).
    fn close(&mut self, i: usize) {
        self.core.close(i);
    }
}

#[pymodule]
fn auv_fmu_native(m: &pyo3::Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Batch>()?;
    m.add("FmuRefused", m.py().get_type::<FmuRefused>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
