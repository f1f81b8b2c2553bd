//! Output helpers shared by the experiments, the steering report and the command line: files
//! written whole or not at all, and progress on stderr. They know nothing of the model.

use std::io::Write as _;
use std::path::Path;
use std::sync::Mutex;
use std::time::Instant;

/// A progress line on stderr, at most five times a second, with the time left.
pub struct Progress {
    label: String,
    start: Instant,
    last: Mutex<Instant>,
}

impl Progress {
    pub fn new(label: &str) -> Progress {
        let now = Instant::now();
        Progress { label: label.to_string(), start: now, last: Mutex::new(now) }
    }

    pub fn update(&self, done: usize, total: usize) {
        let Ok(mut last) = self.last.lock() else { return };
        if done < total && last.elapsed().as_secs_f64() < 0.2 {
            return;
        }
        *last = Instant::now();
        let elapsed = self.start.elapsed().as_secs_f64();
        let left = if done > 0 { elapsed * (total - done) as f64 / done as f64 } else { f64::NAN };
        let width = 30;
        let filled = (width * done).checked_div(total).unwrap_or(width).min(width);
        let bar: String = "#".repeat(filled) + &"-".repeat(width - filled);
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r{} [{bar}] {done}/{total} cells, {elapsed:.1} s, {} left ",
            self.label,
            if left.is_finite() { format!("about {left:.1} s") } else { "?".into() }
        );
        if done >= total {
            let _ = writeln!(err);
        }
    }
}

/// Write `text` to `path` whole: a temporary file beside it, then a rename.
pub fn write_atomic(path: &Path, text: &str) -> std::io::Result<()> {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let result = std::fs::write(&tmp, text).and_then(|_| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
