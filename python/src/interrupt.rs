//! Long calls that Ctrl-C stops. The work runs on a thread of its own without the GIL; the
//! calling thread waits for it in slices of `POLL` and, between them, runs Python's signal
//! handlers (`check_signals`). When one raises (KeyboardInterrupt), the stop flag the work polls
//! once per control tick is set, the work ends within milliseconds, and the exception is raised:
//! never a result half computed, never a panic across the boundary.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

/// How long the work runs between two looks at Python's signals.
const POLL: Duration = Duration::from_millis(50);

/// Sets the flag when the work ends, also by a panic.
struct Done<'a>(&'a (Mutex<bool>, Condvar));

impl Drop for Done<'_> {
    fn drop(&mut self) {
        let (lock, cv) = self.0;
        if let Ok(mut done) = lock.lock() {
            *done = true;
        }
        cv.notify_all();
    }
}

/// Run `work(stop)` on its own thread, stopping it (through `stop`) and raising if a signal
/// handler raises meanwhile; a panic in the work becomes a `RuntimeError`.
pub fn interruptible<T: Send>(py: Python<'_>, work: impl FnOnce(&AtomicBool) -> T + Send) -> PyResult<T> {
    let stop = AtomicBool::new(false);
    let finished = (Mutex::new(false), Condvar::new());
    std::thread::scope(|scope| {
        let handle = scope.spawn(|| {
            let _done = Done(&finished);
            work(&stop)
        });
        loop {
            let done = py.detach(|| {
                let (lock, cv) = &finished;
                let Ok(guard) = lock.lock() else { return true };
                cv.wait_timeout_while(guard, POLL, |done| !*done).map_or(true, |(done, _)| *done)
            });
            if done {
                break;
            }
            if let Err(e) = py.check_signals() {
                stop.store(true, Ordering::Relaxed);
                let _ = py.detach(|| handle.join());
                return Err(e);
            }
        }
        py.detach(|| handle.join()).map_err(|_| PyRuntimeError::new_err("quadturn: the computation failed unexpectedly (a bug: please report it)"))
    })
}

/// `stop` as the model's check.
pub fn check(stop: &AtomicBool) -> impl Fn() -> bool + Sync + '_ {
    move || stop.load(Ordering::Relaxed)
}
