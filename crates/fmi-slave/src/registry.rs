//! The live handles of this library: the instance and saved-state addresses it has handed out and not yet freed.
//!
//! Every function checks a pointer's membership here before it dereferences it, so a stale pointer (freed by
//! `fmi2FreeInstance` or `fmi2FreeFMUstate`, its memory perhaps reused) or a foreign one is refused without
//! reading the memory behind it: a tag inside the object could only be read by dereferencing it, which is
//! undefined behaviour once the object is freed. A plain `static` (no thread-local with a destructor, which would
//! pin the library in memory), behind a mutex: masters may drive instances from several threads.

use std::collections::BTreeSet;
use std::sync::{Mutex, MutexGuard};

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Handle {
    Instance,
    State,
}

static LIVE: Mutex<BTreeSet<(Handle, usize)>> = Mutex::new(BTreeSet::new());

fn live() -> MutexGuard<'static, BTreeSet<(Handle, usize)>> {
    // A panic while the lock was held (caught at the C boundary) leaves the set itself consistent.
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

pub fn insert<T>(kind: Handle, p: *const T) {
    live().insert((kind, p as usize));
}

/// Forgets `p`; false if it was not live (then the caller must not free it).
pub fn remove<T>(kind: Handle, p: *const T) -> bool {
    let mut set = live();
    let removed = set.remove(&(kind, p as usize));
    if set.is_empty() {
        // An emptied BTreeSet keeps its root node: release it, so that a library unloaded with no live handle
        // leaves no allocation behind (valgrind's memcheck counts it lost once the library is gone).
        *set = BTreeSet::new();
    }
    removed
}

pub fn contains<T>(kind: Handle, p: *const T) -> bool {
    !p.is_null() && live().contains(&(kind, p as usize))
}

/// `f()` run with the lock held, if `p` is live: what it reads behind `p` cannot be freed meanwhile (an instance's
/// "in a call" flag is taken this way, so that `fmi2FreeInstance` on another thread cannot free it in between).
pub fn with_live<T, R>(kind: Handle, p: *const T, f: impl FnOnce() -> R) -> Option<R> {
    let set = live();
    (!p.is_null() && set.contains(&(kind, p as usize))).then(f)
}

/// Forgets `p` if it is live and `f()`, run with the lock held, agrees; true if it was forgotten.
pub fn remove_if<T>(kind: Handle, p: *const T, f: impl FnOnce() -> bool) -> bool {
    let mut set = live();
    if p.is_null() || !set.contains(&(kind, p as usize)) || !f() {
        return false;
    }
    set.remove(&(kind, p as usize));
    if set.is_empty() {
        *set = BTreeSet::new();
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn membership_by_kind_and_address() {
        let a = Box::into_raw(Box::new(1u64));
        assert!(!contains(Handle::Instance, a));
        insert(Handle::Instance, a);
        assert!(contains(Handle::Instance, a) && !contains(Handle::State, a));
        assert!(remove(Handle::Instance, a) && !remove(Handle::Instance, a));
        assert!(
            !contains(Handle::Instance, a) && !contains::<u8>(Handle::Instance, std::ptr::null())
        );
        drop(unsafe { Box::from_raw(a) });
    }
}
