//! The batch's worker threads: `threads - 1` workers beside the caller, each running its part of every call, that
//! spin between calls before they sleep.
//!
//! Why not a general pool (rayon): a vector step is 50-150 us of work, called every 50-100 us of Python (the
//! policy's forward pass) during a rollout. A worker that has gone to sleep takes tens of microseconds to wake on
//! a virtual machine (its idle vCPU is halted and must be woken by the hypervisor), which measured as much as the
//! step it was to share: rayon's 2 threads were slower than 1 at 10 environments. These workers spin (for up to
//! `SPIN`) after each call, so that the next call of a rollout finds them awake; during a PPO update they sleep.

use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// How long an idle worker spins before it sleeps.
const SPIN: Duration = Duration::from_millis(2);

type Job = dyn Fn(usize) + Sync;

struct Shared {
    /// Incremented (under `lock`) for every call; a worker runs the call whose number it has not seen.
    call: AtomicU64,
    /// Parts finished in the current call (the workers' only).
    done: AtomicUsize,
    /// The current call's job, valid from the increment of `call` until `done` reaches the worker count.
    job: JobSlot,
    stop: AtomicBool,
    lock: Mutex<()>,
    wake: Condvar,
}

/// The current job (written before `call` is incremented, read after).
struct JobSlot(Mutex<Option<*const Job>>);
unsafe impl Send for JobSlot {}
unsafe impl Sync for JobSlot {}

pub struct Pool {
    shared: Arc<Shared>,
    workers: Vec<JoinHandle<()>>,
}

impl Pool {
    /// `threads` parts per call: the caller's and `threads - 1` workers'.
    pub fn new(threads: usize) -> Result<Pool, String> {
        let shared = Arc::new(Shared {
            call: AtomicU64::new(0),
            done: AtomicUsize::new(0),
            job: JobSlot(Mutex::new(None)),
            stop: AtomicBool::new(false),
            lock: Mutex::new(()),
            wake: Condvar::new(),
        });
        let mut workers = Vec::new();
        for part in 1..threads {
            let s = Arc::clone(&shared);
            let handle = std::thread::Builder::new()
                .name(format!("auv-fmu-native-{part}"))
                .spawn(move || work(&s, part))
                .map_err(|e| format!("cannot start a worker thread: {e}"))?;
            workers.push(handle);
        }
        Ok(Pool { shared, workers })
    }

    pub fn threads(&self) -> usize {
        self.workers.len() + 1
    }

    /// Runs `job(part)` for every part 0..threads, part 0 on the calling thread, and returns when all are done.
    pub fn run<'a>(&self, job: &'a (dyn Fn(usize) + Sync + 'a)) {
        let s = &*self.shared;
        // SAFETY (of the workers' use): the pointer is cleared below only after every worker has finished it.
        let erased: *const Job =
            unsafe { std::mem::transmute::<&'a (dyn Fn(usize) + Sync + 'a), &'static Job>(job) };
        *s.job.0.lock().unwrap_or_else(|p| p.into_inner()) = Some(erased);
        s.done.store(0, Ordering::Relaxed);
        {
            let _g = s.lock.lock().unwrap_or_else(|p| p.into_inner());
            s.call.fetch_add(1, Ordering::Release);
        }
        s.wake.notify_all();
        job(0);
        let workers = self.workers.len();
        while s.done.load(Ordering::Acquire) < workers {
            std::hint::spin_loop();
        }
        *s.job.0.lock().unwrap_or_else(|p| p.into_inner()) = None;
    }
}

fn work(s: &Shared, part: usize) {
    let mut seen = 0u64;
    loop {
        // Spin for the next call, then sleep until one comes.
        let start = Instant::now();
        let mut spins = 0u32;
        while s.call.load(Ordering::Acquire) == seen && !s.stop.load(Ordering::Relaxed) {
            std::hint::spin_loop();
            spins += 1;
            if spins % 256 == 0 && start.elapsed() > SPIN {
                let mut g = s.lock.lock().unwrap_or_else(|p| p.into_inner());
                while s.call.load(Ordering::Acquire) == seen && !s.stop.load(Ordering::Relaxed) {
                    g = s.wake.wait(g).unwrap_or_else(|p| p.into_inner());
                }
                break;
            }
        }
        if s.stop.load(Ordering::Relaxed) {
            return;
        }
        seen = s.call.load(Ordering::Acquire);
        let job = *s.job.0.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(job) = job {
            // SAFETY: `run` keeps the job alive until this part is counted done.
            let job = unsafe { &*job };
            // A panic in a part must not kill the worker and hang `run`: the parts catch their own (see batch).
            job(part);
        }
        s.done.fetch_add(1, Ordering::Release);
    }
}

impl Drop for Pool {
    fn drop(&mut self) {
        self.shared.stop.store(true, Ordering::Relaxed);
        {
            let _g = self.shared.lock.lock().unwrap_or_else(|p| p.into_inner());
        }
        self.shared.wake.notify_all();
        for w in self.workers.drain(..) {
            let _ = w.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicUsize;

    #[test]
    fn every_part_runs_once_per_call_across_sleeps() {
        let pool = Pool::new(3).unwrap();
        assert_eq!(pool.threads(), 3);
        let hits: Vec<AtomicUsize> = (0..3).map(|_| AtomicUsize::new(0)).collect();
        for call in 0..200 {
            if call == 100 {
                std::thread::sleep(SPIN * 3); // the workers fall asleep and must be woken
            }
            pool.run(&|part| {
                hits[part].fetch_add(1, Ordering::Relaxed);
            });
        }
        for h in &hits {
            assert_eq!(h.load(Ordering::Relaxed), 200);
        }
    }
}
