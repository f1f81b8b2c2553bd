//! What the benchmarks share: medians, and the CPU time of this process (every thread) and of
//! finished child processes, so that a figure means the work done even on a loaded machine.

#![allow(dead_code)]

use std::time::Instant;

pub fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// CPU seconds this process has used so far, all its threads.
pub fn process_cpu() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// Wall and CPU seconds of `f`, and its value.
pub fn timed<T>(f: impl FnOnce() -> T) -> (f64, f64, T) {
    let (w0, c0) = (Instant::now(), process_cpu());
    let out = f();
    (w0.elapsed().as_secs_f64(), process_cpu() - c0, out)
}

/// A finished child process: its wall time, CPU time (user + system, s), peak resident memory
/// (bytes), exit status and standard output.
pub struct ChildRun {
    pub wall: f64,
    pub cpu: f64,
    pub max_rss: u64,
    pub ok: bool,
    pub stdout: String,
}

/// Run `program args`, with its own rusage (wait4).
// The child is reaped by wait4 below, which std's `wait` cannot do with rusage.
#[allow(clippy::zombie_processes)]
pub fn run_child(program: &str, args: &[&str]) -> ChildRun {
    use std::io::Read;
    let t0 = Instant::now();
    let mut child = std::process::Command::new(program)
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {program}: {e}"));
    let mut stdout = String::new();
    if let Some(mut out) = child.stdout.take() {
        let _ = out.read_to_string(&mut stdout);
    }
    let mut status = 0;
    // SAFETY: rusage is plain data that wait4 fills in for the child it reaps.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = child.id() as libc::pid_t;
    // SAFETY: wait4 on our own child's pid, with valid pointers.
    let reaped = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    let wall = t0.elapsed().as_secs_f64();
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    ChildRun {
        wall,
        cpu: secs(usage.ru_utime) + secs(usage.ru_stime),
        max_rss: usage.ru_maxrss as u64 * 1024,
        ok: reaped == pid && libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        stdout,
    }
}
