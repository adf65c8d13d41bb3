//! Flies (controller, scenario) jobs on worker threads, one FMU instance each. Jobs are independent and each
//! starts from `fmi2Reset`, so the rows do not depend on which worker flew them: they are bitwise the same for any
//! thread count (a test checks it).

use crate::closed_loop::{Row, Transfer, Worker};
use crate::controller::Controller;
use crate::suite::Scenario;
use fmi_import::{Fmu, Library};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Every controller on every scenario, the commands transferred as `transfer` says: rows ordered by controller,
/// then scenario.
pub fn fly_all(
    fmu: &Fmu,
    lib: &Library,
    controllers: &[Controller],
    scenarios: &[Scenario],
    threads: usize,
    transfer: Transfer,
) -> Result<Vec<Row>, String> {
    for c in controllers {
        c.check_fmu(&fmu.model_description.guid)?;
    }
    let jobs: Vec<(usize, usize)> = (0..controllers.len())
        .flat_map(|c| (0..scenarios.len()).map(move |s| (c, s)))
        .collect();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Row>>> = Mutex::new(vec![None; jobs.len()]);
    let failure: Mutex<Option<String>> = Mutex::new(None);
    let threads = threads.clamp(1, jobs.len().max(1));
    std::thread::scope(|scope| {
        for w in 0..threads {
            let (jobs, next, results, failure) = (&jobs, &next, &results, &failure);
            scope.spawn(move || {
                let mut worker = match Worker::new(fmu, lib, &format!("worker-{w}")) {
                    Ok(mut worker) => {
                        worker.transfer = transfer;
                        worker
                    }
                    Err(e) => {
                        failure.lock().unwrap().get_or_insert(e);
                        return;
                    }
                };
                // Each worker acts with its own copies of the policies (their scratch buffers).
                let mut own: Vec<Controller> = controllers.to_vec();
                loop {
                    let j = next.fetch_add(1, Ordering::Relaxed);
                    if j >= jobs.len() || failure.lock().unwrap().is_some() {
                        return;
                    }
                    let (c, s) = jobs[j];
                    match worker.fly(&mut own[c], &scenarios[s], None) {
                        Ok(row) => results.lock().unwrap()[j] = Some(row),
                        Err(e) => {
                            failure.lock().unwrap().get_or_insert(e);
                            return;
                        }
                    }
                }
            });
        }
    });
    if let Some(e) = failure.into_inner().unwrap() {
        return Err(e);
    }
    Ok(results
        .into_inner()
        .unwrap()
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect())
}
