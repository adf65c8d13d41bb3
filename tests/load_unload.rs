//! Loading, using and unloading the shipped library 1000 times keeps resident memory flat, and every
//! `dlclose` really unmaps it. Each cycle loads a fresh copy under a new path, as `simulate_fmu` does when it
//! extracts the FMU into a new folder per call: a library that cannot unload (a `thread_local!` with a
//! destructor pins it) would then leave one more copy mapped per cycle.

mod packaged;

use fmi_import::{status, Instance, Library};
use std::path::Path;

const CYCLES: usize = 1000;
const WARM_UP: usize = 20;
/// Allowed growth of the resident set over the cycles after the warm-up; one pinned copy of the library
/// alone is several hundred KiB, so a leak of one copy every few cycles crosses this.
const MAX_GROWTH_KIB: u64 = 1024;

fn vm_rss_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("VmRSS in /proc/self/status")
}

fn mapped(path: &Path) -> bool {
    let maps = std::fs::read_to_string("/proc/self/maps").expect("/proc/self/maps");
    let path = path.to_str().expect("UTF-8 path");
    maps.lines().any(|l| l.ends_with(path))
}

/// Load, instantiate, initialize, 10 steps, free, unload.
fn cycle(library: &Path, guid: &str) {
    let lib = Library::load(library).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        mapped(library),
        "{} is not mapped after dlopen",
        library.display()
    );
    {
        let mut inst = Instance::new(&lib, "cycle", guid, false).expect("instantiate");
        assert_eq!(inst.initialize(0.0, None, |_| status::OK), status::OK);
        for k in 0..10 {
            assert_eq!(inst.do_step(k as f64 * 0.1, 0.1), status::OK, "step {k}");
        }
    }
    drop(lib);
    assert!(
        !mapped(library),
        "{} is still mapped after dlclose: something pins the library",
        library.display()
    );
}

#[test]
fn a_thousand_load_use_unload_cycles_keep_resident_memory_flat() {
    let packaged = packaged::extract("load-unload");
    let fmu = &packaged.0;
    let guid = fmu.model_description.guid.clone();
    let copies = fmu.dir.join("copies");
    std::fs::create_dir_all(&copies).unwrap();
    let run = |k: usize| {
        let copy = copies.join(format!("auv_fmu-{k}.so"));
        std::fs::copy(&fmu.library_path, &copy).unwrap();
        cycle(&copy, &guid);
        std::fs::remove_file(&copy).unwrap();
    };

    let started = std::time::Instant::now();
    let initial = vm_rss_kib();
    (0..WARM_UP).for_each(run);
    let warm = vm_rss_kib();
    (WARM_UP..CYCLES).for_each(run);
    let end = vm_rss_kib();
    eprintln!(
        "VmRSS: {initial} KiB at start, {warm} KiB after {WARM_UP} cycles, {end} KiB after {CYCLES} \
         ({:+} KiB over the last {}); {:.1} s",
        end as i64 - warm as i64,
        CYCLES - WARM_UP,
        started.elapsed().as_secs_f64()
    );
    assert!(
        end <= warm + MAX_GROWTH_KIB,
        "resident memory grew from {warm} KiB to {end} KiB over {} load/unload cycles",
        CYCLES - WARM_UP
    );
}
