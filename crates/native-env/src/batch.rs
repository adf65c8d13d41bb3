//! N instances of one FMU, stepped together: the vehicle is reached only through its FMI C API (crates/fmi-import),
//! as every other master reaches it.
//!
//! The caller owns the buffers (row i belongs to instance i; numpy arrays on the Python side) and hands them to each
//! call. [`Batch::step`] does what the Gymnasium environments' `step` does after the action is checked: the action
//! mapped and clamped to the FMU's inputs, fmi2SetReal, fmi2DoStep, fmi2GetReal/Boolean/Integer, the reward of
//! [`Reward`] (plus the `-smooth` variants' fin-rate term), the step count and episode return, and the episode
//! end (path complete, the return below the floor, the step cap), in the environments' order of checks.
//! The episode draws (paths, starts, currents, vehicles) stay in Python: [`Batch::reset`] takes the parameters.
//!
//! With more than one thread the instances are split into contiguous chunks, one per thread of the batch's own
//! [`Pool`]; each instance writes only its own rows.

use crate::pool::Pool;
use crate::reward::Reward;
use fmi_import::{status, Fmu, Instance, Library, LogRecord};
use std::ffi::c_int;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The variables every instance exchanges, by value reference, in the order of the caller's buffers.
#[derive(Clone, Debug, Default)]
pub struct Io {
    pub inputs: Vec<u32>,
    pub outputs: Vec<u32>,
    pub bools: Vec<u32>,
    pub ints: Vec<u32>,
}

/// How an action becomes the FMU's inputs: input `k` is `clamp(a_k, -1, 1) * scale[k] + offset[k]`, the agent
/// table's numbers (`basics.agents.AGENTS`, which the policy file carries as `action.scale` and `action.offset`).
/// The caller has refused non-finite actions; inputs past the action's (a partner's fin) are the caller's, written
/// before the step. A zero offset is not added, as in the environments' `_write`: `-0.0 + 0.0` is `+0.0`, and the
/// input stays the product, bit for bit.
#[derive(Clone, Debug, PartialEq)]
pub struct Action {
    pub scale: Vec<f64>,
    pub offset: Vec<f64>,
}

/// The widest action a batch takes (its clamped entries are kept on the stack for the reward).
pub const MAX_ACTIONS: usize = 8;

impl Action {
    pub fn width(&self) -> usize {
        self.scale.len()
    }

    /// One scale and one offset per entry, finite, at most [`MAX_ACTIONS`] entries.
    pub fn check(&self) -> Result<(), String> {
        let n = self.scale.len();
        if n == 0 || n > MAX_ACTIONS || self.offset.len() != n {
            return Err(format!(
                "the action needs 1 to {MAX_ACTIONS} scales and as many offsets, not {n} and {}",
                self.offset.len()
            ));
        }
        if let Some(v) = self
            .scale
            .iter()
            .chain(&self.offset)
            .find(|v| !v.is_finite())
        {
            return Err(format!(
                "the action's scales and offsets must be finite, not {v}"
            ));
        }
        Ok(())
    }
}

/// What an episode is: the action mapping, the reward, the ends.
#[derive(Clone, Debug)]
pub struct Episode {
    pub action: Action,
    pub reward: Reward,
    /// The `-smooth` variants' weight of `(a_k - a_(k-1))^2`, on the first action (a one-fin agent's fin).
    pub fin_rate_weight: Option<f64>,
    pub dt: f64,
    pub max_steps: u64,
    pub min_reward: f64,
    /// How many outputs (from the first) are the observation.
    pub n_obs: usize,
    /// The Boolean output that ends the episode as a success (`path_complete`).
    pub done_bool: usize,
    /// The Boolean output whose truth ends the episode (`collision.occurred`, with `collision_ends`), if any.
    pub end_bool: Option<usize>,
}

/// The buffers of one call, each of n rows.
pub struct Buffers<'a> {
    pub actions: &'a [f64],
    pub inputs: &'a mut [f64],
    pub outputs: &'a mut [f64],
    pub bools: &'a mut [c_int],
    pub ints: &'a mut [c_int],
    pub obs: &'a mut [f32],
    pub rewards: &'a mut [f64],
    pub terminated: &'a mut [bool],
    pub truncated: &'a mut [bool],
    /// Instances not to step this call (their rows untouched), or empty for none: an environment reset in this
    /// step by a vector environment whose autoreset comes in the next step (Gymnasium's NEXT_STEP mode).
    pub skip: &'a [bool],
}

struct Slot {
    inst: Instance<'static>,
    time: f64,
    /// Nothing called since fmi2Instantiate: the first reset needs no fmi2Reset.
    fresh: bool,
    /// Initialized, and nothing refused since.
    ready: bool,
    refused: Option<String>,
    closed: bool,
    steps: u64,
    total: f64,
    last_fin: f64,
    log: Vec<String>,
}

const STATUS: [&str; 6] = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"];
const LOG_KEPT: usize = 20;

impl Slot {
    fn collect(&mut self) {
        for LogRecord {
            status, message, ..
        } in self.inst.take_log()
        {
            let name = STATUS.get(status as usize).copied().unwrap_or("?");
            self.log.push(format!("[{name}] {message}"));
        }
        let excess = self.log.len().saturating_sub(LOG_KEPT);
        self.log.drain(..excess);
    }

    /// `FmuInstance._check`: an error naming the call and the last three log messages.
    fn check(&mut self, code: i32, call: &str) -> Result<(), String> {
        if code <= status::WARNING {
            return Ok(());
        }
        self.collect();
        let at = self.log.len().saturating_sub(3);
        let last = if self.log.is_empty() {
            "no log message".to_owned()
        } else {
            self.log[at..].join("; ")
        };
        let name = STATUS.get(code as usize).copied().unwrap_or("?");
        let message = format!("{call} returned fmi2{name}: {last}");
        self.fresh = false;
        self.ready = false;
        if self.refused.is_none() {
            self.refused = Some(message.clone());
        }
        Err(message)
    }

    fn not_ready(&self) -> String {
        if self.closed {
            "the instance is closed".to_owned()
        } else if let Some(why) = &self.refused {
            format!("cannot step: the FMU refused an earlier call ({why}); call reset() first")
        } else {
            "cannot step before reset(): the FMU instance is not initialized".to_owned()
        }
    }

    /// fmi2SetReal of the inputs, fmi2DoStep, the reads.
    fn advance(
        &mut self,
        io: &Io,
        h: f64,
        inputs: &[f64],
        outputs: &mut [f64],
        bools: &mut [c_int],
        ints: &mut [c_int],
    ) -> Result<(), String> {
        if !self.ready {
            return Err(self.not_ready());
        }
        if !io.inputs.is_empty() {
            let code = self.inst.set_real(&io.inputs, inputs);
            self.check(code, "fmi2SetReal(inputs)")?;
        }
        let code = self.inst.do_step(self.time, h);
        if code > status::WARNING {
            let call = format!(
                "fmi2DoStep(t={}, h={})",
                python_float(self.time),
                python_float(h)
            );
            self.check(code, &call)?;
        }
        self.time += h;
        self.read(io, outputs, bools, ints)
    }

    fn read(
        &mut self,
        io: &Io,
        outputs: &mut [f64],
        bools: &mut [c_int],
        ints: &mut [c_int],
    ) -> Result<(), String> {
        if !io.outputs.is_empty() {
            let code = self.inst.get_real(&io.outputs, outputs);
            self.check(code, "fmi2GetReal(outputs)")?;
        }
        if !io.bools.is_empty() {
            let code = self.inst.get_boolean_raw(&io.bools, bools);
            self.check(code, "fmi2GetBoolean(outputs)")?;
        }
        if !io.ints.is_empty() {
            let code = self.inst.get_integer(&io.ints, ints);
            self.check(code, "fmi2GetInteger(outputs)")?;
        }
        Ok(())
    }
}

/// Python's `repr` of a float for the messages (`0.1`, `3.0`), as FMPy's driver writes them.
fn python_float(x: f64) -> String {
    if x.is_finite() && x == x.trunc() && x.abs() < 1e16 {
        format!("{x:.1}")
    } else {
        format!("{x}")
    }
}

/// One episode's parameters for [`Batch::reset`], grouped by type as `FmuInstance.set` groups them; `order` is
/// the order of the groups' first appearance (0 Real, 1 Integer, 2 Boolean, 3 String) and `names` each group's
/// variable names for the messages.
#[derive(Default)]
pub struct Parameters {
    pub reals: (Vec<u32>, Vec<f64>),
    pub ints: (Vec<u32>, Vec<i32>),
    pub bools: (Vec<u32>, Vec<bool>),
    pub strings: (Vec<u32>, Vec<String>),
    pub order: Vec<u8>,
    pub names: [Vec<String>; 4],
}

/// N instances of one FMU and, once [`Batch::configure`]d, what their episodes are.
pub struct Batch {
    // Dropped before `lib` (the instances borrow it): see Drop.
    slots: Vec<Slot>,
    io: Io,
    episode: Option<Episode>,
    pool: Option<Pool>,
    lib: Option<Box<Library>>,
    dir: PathBuf,
}

static EXTRACTIONS: AtomicUsize = AtomicUsize::new(0);

/// A pointer that chunks of one call share; each instance touches only its own rows.
#[derive(Clone, Copy)]
struct Shared<T>(*mut T);
unsafe impl<T> Send for Shared<T> {}
unsafe impl<T> Sync for Shared<T> {}

impl<T> Shared<T> {
    /// Row `i` of width `w`.
    ///
    /// # Safety
    /// The buffer holds at least (i + 1) * w elements and no other live reference touches row i.
    #[allow(clippy::mut_from_ref)]
    unsafe fn row(&self, i: usize, w: usize) -> &mut [T] {
        std::slice::from_raw_parts_mut(self.0.add(i * w), w)
    }
}

impl Batch {
    /// Extracts `fmu` into a new folder of its own (removed with the batch) and instantiates `n` instances.
    pub fn new(fmu: &Path, n: usize, io: Io, threads: usize) -> Result<Batch, String> {
        if n == 0 {
            return Err("a batch needs at least one instance".into());
        }
        let dir = std::env::temp_dir().join(format!(
            "auv-fmu-native-{}-{}",
            std::process::id(),
            EXTRACTIONS.fetch_add(1, Ordering::Relaxed)
        ));
        let mut batch = Batch {
            slots: Vec::with_capacity(n),
            io,
            episode: None,
            pool: None,
            lib: None,
            dir: dir.clone(),
        };
        let unpacked = Fmu::extract(fmu, &dir)?;
        let lib = Box::new(Library::load(&unpacked.library_path)?);
        // SAFETY: the library is boxed (it does not move) and outlives every instance: Drop frees the slots first.
        let lib_ref: &'static Library = unsafe { &*(&*lib as *const Library) };
        batch.lib = Some(lib);
        let guid = unpacked.model_description.guid.clone();
        for i in 0..n {
            let inst = Instance::new(lib_ref, &format!("auv_fmu_{i}"), &guid, false)?;
            batch.slots.push(Slot {
                inst,
                time: 0.0,
                fresh: true,
                ready: false,
                refused: None,
                closed: false,
                steps: 0,
                total: 0.0,
                last_fin: 0.0,
                log: Vec::new(),
            });
        }
        if threads > 1 {
            batch.pool = Some(Pool::new(threads)?);
        }
        Ok(batch)
    }

    pub fn len(&self) -> usize {
        self.slots.len()
    }

    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    pub fn io(&self) -> &Io {
        &self.io
    }

    pub fn threads(&self) -> usize {
        self.pool.as_ref().map_or(1, Pool::threads)
    }

    /// What the episodes are; checked against the buffers' widths.
    pub fn configure(&mut self, episode: Episode) -> Result<(), String> {
        if episode.n_obs > self.io.outputs.len() {
            return Err(format!(
                "the observation has {} entries, but the instances read {} outputs",
                episode.n_obs,
                self.io.outputs.len()
            ));
        }
        if episode.reward.max_index() >= self.io.outputs.len() {
            return Err("the reward reads past the outputs".into());
        }
        if episode.done_bool >= self.io.bools.len()
            || episode.end_bool.is_some_and(|k| k >= self.io.bools.len())
        {
            return Err(
                "the episode's end (path_complete) is not among the Boolean outputs".into(),
            );
        }
        episode.action.check()?;
        if episode.action.width() > self.io.inputs.len() {
            return Err("the action has more entries than the instances have inputs".into());
        }
        if episode.reward.commands() > episode.action.width() {
            return Err(format!(
                "the reward reads {} commands, the action has {}",
                episode.reward.commands(),
                episode.action.width()
            ));
        }
        if !(episode.dt > 0.0 && episode.dt.is_finite()) {
            return Err(format!(
                "dt must be positive and finite, not {}",
                episode.dt
            ));
        }
        self.episode = Some(episode);
        Ok(())
    }

    fn slot(&mut self, i: usize) -> Result<&mut Slot, String> {
        let n = self.slots.len();
        let slot = self
            .slots
            .get_mut(i)
            .ok_or_else(|| format!("instance {i} out of range (the batch has {n})"))?;
        if slot.closed {
            return Err(format!("instance {i} is closed"));
        }
        Ok(slot)
    }

    /// A new episode for instance `i`: fmi2Reset (unless nothing was called since instantiation), then the
    /// initialization with `p`; the outputs read into its rows, the episode's counters zeroed. Recovers from the
    /// FMU's error state.
    #[allow(clippy::too_many_arguments)]
    pub fn reset(
        &mut self,
        i: usize,
        p: &Parameters,
        start_time: f64,
        outputs: &mut [f64],
        bools: &mut [c_int],
        ints: &mut [c_int],
    ) -> Result<(), String> {
        let io = self.io.clone();
        let slot = self.slot(i)?;
        slot.ready = false;
        if !slot.fresh {
            let code = slot.inst.reset();
            slot.check(code, "fmi2Reset")?;
        }
        slot.fresh = false;
        slot.refused = None;
        slot.inst.take_log();
        slot.log.clear();
        let code = slot.inst.setup_experiment(start_time, None);
        slot.check(code, "fmi2SetupExperiment")?;
        let code = slot.inst.enter_initialization_mode();
        slot.check(code, "fmi2EnterInitializationMode")?;
        for &kind in &p.order {
            let names = p.names[kind as usize].join(", ");
            let (code, call) = match kind {
                0 => (slot.inst.set_real(&p.reals.0, &p.reals.1), "fmi2SetReal"),
                1 => (
                    slot.inst.set_integer(&p.ints.0, &p.ints.1),
                    "fmi2SetInteger",
                ),
                2 => (
                    slot.inst.set_boolean(&p.bools.0, &p.bools.1),
                    "fmi2SetBoolean",
                ),
                _ => {
                    let values: Vec<&str> = p.strings.1.iter().map(String::as_str).collect();
                    (slot.inst.set_string(&p.strings.0, &values), "fmi2SetString")
                }
            };
            slot.check(code, &format!("{call}({names})"))?;
        }
        let code = slot.inst.exit_initialization_mode();
        slot.check(code, "fmi2ExitInitializationMode")?;
        slot.time = start_time;
        slot.read(&io, outputs, bools, ints)?;
        slot.ready = true;
        slot.steps = 0;
        slot.total = 0.0;
        slot.last_fin = 0.0;
        Ok(())
    }

    /// One instance's bare step (`FmuInstance.step`): its inputs as they are, no reward, no episode logic.
    pub fn advance(
        &mut self,
        i: usize,
        h: f64,
        inputs: &[f64],
        outputs: &mut [f64],
        bools: &mut [c_int],
        ints: &mut [c_int],
    ) -> Result<(), String> {
        let io = self.io.clone();
        self.slot(i)?.advance(&io, h, inputs, outputs, bools, ints)
    }

    /// Every instance one environment step further (see the module documentation); the errors, by instance,
    /// of those the FMU refused (their rows are then undefined).
    pub fn step(&mut self, b: Buffers<'_>) -> Result<(), Vec<(usize, String)>> {
        let n = self.slots.len();
        let Some(ep) = self.episode.as_ref() else {
            return Err(vec![(0, "the batch is not configured".into())]);
        };
        let io = &self.io;
        let (wa, wi, wo) = (ep.action.width(), io.inputs.len(), io.outputs.len());
        let (wb, wn) = (io.bools.len(), io.ints.len());
        let sizes = [
            (b.actions.len(), wa),
            (b.inputs.len(), wi),
            (b.outputs.len(), wo),
            (b.bools.len(), wb),
            (b.ints.len(), wn),
            (b.obs.len(), ep.n_obs),
            (b.rewards.len(), 1),
            (b.terminated.len(), 1),
            (b.truncated.len(), 1),
        ];
        if let Some((len, w)) = sizes.iter().find(|(len, w)| *len != n * w) {
            return Err(vec![(
                0,
                format!("a buffer of {len} entries, {n} rows of {w} expected"),
            )]);
        }
        if !b.skip.is_empty() && b.skip.len() != n {
            return Err(vec![(
                0,
                format!("a skip mask of {} entries, {n} expected", b.skip.len()),
            )]);
        }
        let skip = b.skip;
        let p = (
            Shared(b.actions.as_ptr() as *mut f64),
            Shared(b.inputs.as_mut_ptr()),
            Shared(b.outputs.as_mut_ptr()),
            Shared(b.bools.as_mut_ptr()),
            Shared(b.ints.as_mut_ptr()),
            Shared(b.obs.as_mut_ptr()),
            Shared(b.rewards.as_mut_ptr()),
            Shared(b.terminated.as_mut_ptr()),
            Shared(b.truncated.as_mut_ptr()),
        );
        let one = |i: usize, slot: &mut Slot| -> Result<(), String> {
            if skip.get(i).copied().unwrap_or(false) {
                return Ok(());
            }
            // SAFETY: every buffer has n rows of its width (checked above); instance i touches row i only.
            unsafe {
                step_one(
                    slot,
                    io,
                    ep,
                    p.0.row(i, wa),
                    p.1.row(i, wi),
                    p.2.row(i, wo),
                    p.3.row(i, wb),
                    p.4.row(i, wn),
                    p.5.row(i, ep.n_obs),
                    &mut p.6.row(i, 1)[0],
                    &mut p.7.row(i, 1)[0],
                    &mut p.8.row(i, 1)[0],
                )
            }
        };
        let errors: Vec<(usize, String)> = match &self.pool {
            None => self
                .slots
                .iter_mut()
                .enumerate()
                .filter_map(|(i, s)| one(i, s).err().map(|e| (i, e)))
                .collect(),
            Some(pool) => {
                let chunk = n.div_ceil(pool.threads());
                let mut failed: Vec<Option<String>> = vec![None; n];
                let (slots, out) = (Shared(self.slots.as_mut_ptr()), Shared(failed.as_mut_ptr()));
                pool.run(&|part| {
                    for i in part * chunk..((part + 1) * chunk).min(n) {
                        // SAFETY: the parts' index ranges are disjoint; slot i and failed[i] are this part's.
                        let (slot, result) =
                            unsafe { (&mut slots.row(i, 1)[0], &mut out.row(i, 1)[0]) };
                        *result = one(i, slot).err();
                    }
                });
                failed
                    .into_iter()
                    .enumerate()
                    .filter_map(|(i, e)| e.map(|e| (i, e)))
                    .collect()
            }
        };
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors)
        }
    }

    /// One typed get of instance `i` (parameters and occasional reads).
    fn get<T: Clone + Default>(
        &mut self,
        i: usize,
        vrs: &[u32],
        call: &str,
        get: impl FnOnce(&mut Instance<'static>, &[u32], &mut [T]) -> i32,
    ) -> Result<Vec<T>, String> {
        let slot = self.slot(i)?;
        let mut out = vec![T::default(); vrs.len()];
        let code = get(&mut slot.inst, vrs, &mut out);
        slot.check(code, call)?;
        Ok(out)
    }

    pub fn get_real(&mut self, i: usize, vrs: &[u32]) -> Result<Vec<f64>, String> {
        self.get(i, vrs, "fmi2GetReal", Instance::get_real)
    }

    pub fn get_integer(&mut self, i: usize, vrs: &[u32]) -> Result<Vec<i32>, String> {
        self.get(i, vrs, "fmi2GetInteger", Instance::get_integer)
    }

    pub fn get_boolean(&mut self, i: usize, vrs: &[u32]) -> Result<Vec<bool>, String> {
        self.get(i, vrs, "fmi2GetBoolean", Instance::get_boolean)
    }

    pub fn get_string(&mut self, i: usize, vrs: &[u32]) -> Result<Vec<String>, String> {
        let slot = self.slot(i)?;
        let (code, out) = slot.inst.get_string(vrs);
        slot.check(code, "fmi2GetString")?;
        Ok(out)
    }

    /// The FMU's last log messages of instance `i` since its last reset (at most 20), as `[status] text`.
    pub fn messages(&mut self, i: usize) -> Result<Vec<String>, String> {
        let slot = self.slot(i)?;
        slot.collect();
        Ok(slot.log.clone())
    }

    /// The simulated time of instance `i`.
    pub fn time(&self, i: usize) -> Option<f64> {
        self.slots.get(i).map(|s| s.time)
    }

    /// Step count, return and last fin command of instance `i`'s episode.
    pub fn episode_state(&self, i: usize) -> Option<(u64, f64, f64)> {
        self.slots.get(i).map(|s| (s.steps, s.total, s.last_fin))
    }

    /// Marks instance `i` closed (its calls are refused; the instance is freed with the batch).
    pub fn close(&mut self, i: usize) {
        if let Some(s) = self.slots.get_mut(i) {
            s.closed = true;
            s.ready = false;
        }
    }
}

/// One instance's environment step.
#[allow(clippy::too_many_arguments)]
#[inline]
fn step_one(
    slot: &mut Slot,
    io: &Io,
    ep: &Episode,
    action: &[f64],
    inputs: &mut [f64],
    outputs: &mut [f64],
    bools: &mut [c_int],
    ints: &mut [c_int],
    obs: &mut [f32],
    reward: &mut f64,
    terminated: &mut bool,
    truncated: &mut bool,
) -> Result<(), String> {
    if !slot.ready {
        return Err(slot.not_ready());
    }
    let width = ep.action.width();
    let mut clamped = [0.0; MAX_ACTIONS];
    for (k, ((a, scale), offset)) in action[..width]
        .iter()
        .zip(&ep.action.scale)
        .zip(&ep.action.offset)
        .enumerate()
    {
        let c = a.clamp(-1.0, 1.0);
        clamped[k] = c;
        inputs[k] = if *offset == 0.0 {
            c * scale
        } else {
            c * scale + offset
        };
    }
    let commands = &clamped[..width];
    slot.advance(io, ep.dt, inputs, outputs, bools, ints)?;
    let mut r = ep.reward.eval(outputs, commands);
    if let Some(w) = ep.fin_rate_weight {
        let change = commands[0] - slot.last_fin;
        r += w * change * change;
        slot.last_fin = commands[0];
    }
    slot.steps += 1;
    slot.total += r;
    *reward = r;
    // The environments' order: the path's end, then a collision (if it ends the episode) and the reward floor,
    // then the step cap.
    let collided = ep.end_bool.is_some_and(|k| bools[k] != 0);
    let (term, trunc) = if bools[ep.done_bool] != 0 || collided || slot.total < ep.min_reward {
        (true, false)
    } else {
        (false, slot.steps >= ep.max_steps)
    };
    *terminated = term;
    *truncated = trunc;
    for (o, v) in obs.iter_mut().zip(outputs.iter()) {
        *o = *v as f32;
    }
    Ok(())
}

impl Drop for Batch {
    fn drop(&mut self) {
        self.pool = None;
        self.slots.clear(); // every fmi2FreeInstance before the library is unloaded
        self.lib = None;
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}
