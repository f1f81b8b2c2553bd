//! Output helpers shared by the experiments, the steering report and the command line: files
//! written whole or not at all, and progress on stderr. They know nothing of the model.

use std::io::{IsTerminal as _, Write};
use std::path::Path;
use std::sync::Mutex;
use std::time::Instant;

/// Progress on stderr with the time left. On a terminal, one line redrawn at most five times a
/// second; otherwise (a log file, a cluster job's output) plain lines, one every
/// `LOG_INTERVAL` seconds and one at the end, so a log holds a few lines a minute, not a
/// carriage-return stream.
pub struct Progress {
    label: String,
    start: Instant,
    last: Mutex<Instant>,
    terminal: bool,
}

/// Seconds between progress lines when stderr is not a terminal.
pub const LOG_INTERVAL: f64 = 20.0;
/// Seconds between redraws of the progress bar on a terminal.
const BAR_INTERVAL: f64 = 0.2;

impl Progress {
    pub fn new(label: &str) -> Progress {
        Progress::with_terminal(label, std::io::stderr().is_terminal())
    }

    /// As `new`, deciding the form by `terminal` rather than by stderr.
    pub fn with_terminal(label: &str, terminal: bool) -> Progress {
        let now = Instant::now();
        Progress { label: label.to_string(), start: now, last: Mutex::new(now), terminal }
    }

    pub fn update(&self, done: usize, total: usize) {
        let _ = self.write_update(&mut std::io::stderr().lock(), done, total);
    }

    /// Write the update for `done` of `total` to `out`, if one is due.
    pub fn write_update(&self, out: &mut dyn Write, done: usize, total: usize) -> std::io::Result<()> {
        let Ok(mut last) = self.last.lock() else { return Ok(()) };
        let interval = if self.terminal { BAR_INTERVAL } else { LOG_INTERVAL };
        if done < total && last.elapsed().as_secs_f64() < interval {
            return Ok(());
        }
        *last = Instant::now();
        let elapsed = self.start.elapsed().as_secs_f64();
        let left = if done > 0 { elapsed * (total - done) as f64 / done as f64 } else { f64::NAN };
        let left = if left.is_finite() { format!("about {left:.1} s") } else { "?".into() };
        if !self.terminal {
            return writeln!(out, "{}: {done}/{total} cells, {elapsed:.1} s, {left} left", self.label);
        }
        let width = 30;
        let filled = (width * done).checked_div(total).unwrap_or(width).min(width);
        let bar: String = "#".repeat(filled) + &"-".repeat(width - filled);
        write!(out, "\r{} [{bar}] {done}/{total} cells, {elapsed:.1} s, {left} left ", self.label)?;
        if done >= total {
            writeln!(out)?;
        }
        Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_off_a_terminal_is_plain_lines_at_most_every_log_interval() {
        let p = Progress::with_terminal("sweep", false);
        let mut out = Vec::new();
        for done in 0..=1000 {
            p.write_update(&mut out, done, 1000).unwrap();
        }
        let text = String::from_utf8(out).unwrap();
        // Only the final line: the loop takes far less than LOG_INTERVAL.
        assert_eq!(text.lines().count(), 1, "{text}");
        assert!(text.starts_with("sweep: 1000/1000 cells, ") && !text.contains('\r'), "{text}");
        let bar = Progress::with_terminal("sweep", true);
        let mut out = Vec::new();
        bar.write_update(&mut out, 10, 10).unwrap();
        assert!(String::from_utf8(out).unwrap().starts_with("\rsweep [###"));
    }
}
