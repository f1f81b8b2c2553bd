//! Output helpers shared by the experiments, the steering report and the front doors: files and
//! directories written whole or not at all (opened before the work, symbolic links followed,
//! streams written in place), progress on stderr, and the words a message echoes back (a value
//! shortened, a did-you-mean). They know nothing of the model.

use std::io::{IsTerminal as _, Write};
use std::path::{Path, PathBuf};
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

/// Reserved up front for a file of unknown size, and the most ever reserved (bytes).
const RESERVE_MAX: u64 = 64 << 20;

/// Symbolic links followed at most, as the kernel does (ELOOP beyond).
const MAX_LINKS: usize = 40;

/// The path a write to `path` lands on: `path` with every symbolic link of its last component
/// followed (a dangling link gives the path it points to, to be created). The directories on the
/// way are left as they are: the rename happens inside the last one.
pub fn resolve_links(path: &Path) -> std::io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if target.is_relative() => dir.join(target),
                    _ => target,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(std::io::Error::other(format!("more than {MAX_LINKS} symbolic links from {}", path.display())))
}

/// What kind of thing a path names, for writing to it.
enum Existing {
    /// Nothing yet, or a regular file: written beside its target (links followed) and renamed
    /// onto it, keeping its permissions.
    Replaceable(PathBuf, Option<std::fs::Permissions>),
    /// A FIFO, a character device (`/dev/null`), or a descriptor's alias (`/dev/stdout`,
    /// `/dev/fd/3`, `/proc/self/fd/1`): written in place (appended to), never replaced.
    Stream,
}

/// A path through `/dev` or `/proc` names a device or an open descriptor (`/dev/stdout` is the
/// process's stdout, whatever file that is): never one to replace.
fn is_alias(path: &Path) -> bool {
    path.is_absolute() && (path.starts_with("/dev") || path.starts_with("/proc"))
}

fn existing(path: &Path) -> std::io::Result<Existing> {
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        // New, or a dangling link: the file its links lead to is created.
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Existing::Replaceable(resolve_links(path)?, None)),
        Err(e) => return Err(e),
    };
    let kind = meta.file_type();
    if kind.is_dir() {
        return Err(std::io::Error::other("it is a directory"));
    }
    if kind.is_file() && !is_alias(path) {
        return Ok(Existing::Replaceable(std::fs::canonicalize(path)?, Some(meta.permissions())));
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_block_device() {
            return Err(std::io::Error::other("it is a block device: quadturn does not write over disks"));
        }
        if kind.is_socket() {
            return Err(std::io::Error::other("it is a socket"));
        }
    }
    Ok(Existing::Stream)
}

/// An output file opened before the work that fills it, so that a bad path (a missing directory,
/// a read-only filesystem, a full disk) fails at once rather than after hours; written whole or
/// not at all by [`OutputFile::commit`].
///
/// A symbolic link is followed and its target written. A regular file (or a new one) is written
/// to a temporary file beside it, `size_hint` bytes of it reserved at once, then renamed onto it
/// with the old file's permissions; an abandoned `OutputFile` removes its temporary file. A FIFO,
/// a character device or a descriptor (`/dev/stdout`, also when it is a file) is opened now and
/// appended to at the commit.
pub struct OutputFile {
    target: PathBuf,
    file: Option<std::fs::File>,
    /// The temporary file, for a regular target.
    tmp: Option<PathBuf>,
}

impl OutputFile {
    /// Open the output for `path`, reserving `size_hint` bytes (a guess is fine; at most 64 MB).
    pub fn create(path: &Path, size_hint: u64) -> std::io::Result<OutputFile> {
        match existing(path)? {
            Existing::Stream => {
                let file = std::fs::OpenOptions::new().append(true).open(path)?;
                Ok(OutputFile { target: path.to_path_buf(), file: Some(file), tmp: None })
            }
            Existing::Replaceable(target, permissions) => {
                let dir = target.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
                if !dir.is_dir() {
                    return Err(std::io::Error::new(std::io::ErrorKind::NotFound, format!("no directory {}", dir.display())));
                }
                let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
                let (file, tmp) = temporary(dir, &name)?;
                let mut out = OutputFile { target, file: Some(file), tmp: Some(tmp) };
                out.reserve(size_hint.min(RESERVE_MAX))?;
                if let (Some(p), Some(f)) = (permissions, &out.file) {
                    f.set_permissions(p)?;
                }
                Ok(out)
            }
        }
    }

    /// The path written: the given one with its symbolic links followed.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Write zeros now, so that a full disk says so before the work rather than after.
    fn reserve(&mut self, bytes: u64) -> std::io::Result<()> {
        let Some(file) = self.file.as_mut() else { return Ok(()) };
        let zeros = vec![0u8; 1 << 16];
        let mut left = bytes;
        while left > 0 {
            let n = left.min(zeros.len() as u64) as usize;
            file.write_all(&zeros[..n])?;
            left -= n as u64;
        }
        file.sync_data()
    }

    /// Write `text` as the whole file: in place for a stream, else over the reserved bytes,
    /// synced, then renamed onto the target.
    pub fn commit(mut self, text: &str) -> std::io::Result<()> {
        use std::io::{Seek, SeekFrom};
        let Some(mut file) = self.file.take() else { return Err(std::io::Error::other("already written")) };
        let Some(tmp) = self.tmp.take() else {
            file.write_all(text.as_bytes())?;
            return file.flush();
        };
        let written = file
            .seek(SeekFrom::Start(0))
            .and_then(|_| file.write_all(text.as_bytes()))
            .and_then(|_| file.set_len(text.len() as u64))
            .and_then(|_| file.sync_all());
        drop(file);
        let result = written.and_then(|_| std::fs::rename(&tmp, &self.target));
        if result.is_err() {
            let _ = std::fs::remove_file(&tmp);
        }
        result
    }
}

impl Drop for OutputFile {
    fn drop(&mut self) {
        if let Some(tmp) = self.tmp.take() {
            self.file = None;
            let _ = std::fs::remove_file(tmp);
        }
    }
}

/// A new file `.NAME.tmp-PID-K` in `dir`, created exclusively.
fn temporary(dir: &Path, name: &str) -> std::io::Result<(std::fs::File, PathBuf)> {
    for k in 0.. {
        let tmp = dir.join(format!(".{name}.tmp-{}-{k}", std::process::id()));
        match std::fs::OpenOptions::new().write(true).create_new(true).open(&tmp) {
            Ok(f) => return Ok((f, tmp)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && k < 1000 => continue,
            Err(e) => return Err(e),
        }
    }
    unreachable!("the loop returns")
}

/// Write `text` to `path` whole (see [`OutputFile`]): for a file whose content is ready.
pub fn write_atomic(path: &Path, text: &str) -> std::io::Result<()> {
    OutputFile::create(path, 0)?.commit(text)
}

/// Longest value a message echoes whole (characters).
pub const ECHO_MAX: usize = 40;

/// `text` as a message echoes it: whole when short, else its start and end around an ellipsis,
/// with its length, so that a 5000-character argument does not flood the terminal.
pub fn shortened(text: &str) -> String {
    let n = text.chars().count();
    if n <= ECHO_MAX {
        return text.to_string();
    }
    let head: String = text.chars().take(24).collect();
    let tail: String = text.chars().skip(n - 8).collect();
    format!("{head}...{tail} ({n} characters)")
}

/// Edit distance (Levenshtein) of two short words, by characters.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let next = (row[j + 1] + 1).min(row[j] + 1).min(diagonal + usize::from(ca != cb));
            diagonal = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

/// The candidate `word` was most likely meant to be: the closest by edit distance, within a
/// third of its length (at least 1, at most 3), or the only candidate it begins; None if none
/// is close.
pub fn did_you_mean<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let lower = word.to_lowercase();
    let limit = (lower.chars().count() / 3).clamp(1, 3);
    let best = candidates.iter().map(|c| (distance(&lower, &c.to_lowercase()), *c)).min_by_key(|(d, _)| *d);
    if let Some((d, c)) = best.filter(|(d, _)| *d <= limit) {
        return (d > 0 || c != word).then_some(c);
    }
    let mut prefixed = candidates.iter().filter(|c| !lower.is_empty() && c.to_lowercase().starts_with(&lower));
    match (prefixed.next(), prefixed.next()) {
        (Some(c), None) => Some(c),
        _ => None,
    }
}

/// An output directory filled in a fresh directory beside it, `.NAME.tmp-PID`, and renamed into
/// place by [`OutputDir::commit`], so that an interrupted run leaves the earlier one whole and
/// never a mix of both. At the commit, entries of the earlier directory the new run did not
/// write (a note of the user's) are moved into the new one; the earlier run's own files are
/// replaced. An abandoned `OutputDir` removes its fresh directory.
pub struct OutputDir {
    target: PathBuf,
    stage: Option<PathBuf>,
}

impl OutputDir {
    /// Check that `path` can become the directory (its parent exists; it is a directory if it
    /// exists) and create the fresh one beside it.
    pub fn create(path: &Path) -> std::io::Result<OutputDir> {
        let target = resolve_links(path)?;
        if target.exists() && !target.is_dir() {
            return Err(std::io::Error::other("it exists and is not a directory"));
        }
        let parent = target.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        std::fs::create_dir_all(parent)?;
        let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
        for k in 0..1000 {
            let stage = parent.join(format!(".{name}.tmp-{}-{k}", std::process::id()));
            match std::fs::create_dir(&stage) {
                Ok(()) => return Ok(OutputDir { target, stage: Some(stage) }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(e),
            }
        }
        Err(std::io::Error::other("cannot find a free temporary name"))
    }

    /// Where the files go until the commit.
    pub fn path(&self) -> &Path {
        self.stage.as_deref().unwrap_or(&self.target)
    }

    /// The directory the commit puts in place.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Put the fresh directory in place of the target (the earlier one, if any, is removed after
    /// its foreign entries have moved over).
    pub fn commit(mut self) -> std::io::Result<()> {
        let Some(stage) = self.stage.take() else { return Err(std::io::Error::other("already committed")) };
        let result = swap_in(&stage, &self.target);
        if result.is_err() {
            let _ = std::fs::remove_dir_all(&stage);
        }
        result
    }
}

fn swap_in(stage: &Path, target: &Path) -> std::io::Result<()> {
    if !target.exists() {
        return std::fs::rename(stage, target);
    }
    for entry in std::fs::read_dir(target)? {
        let entry = entry?;
        let fresh = stage.join(entry.file_name());
        if std::fs::symlink_metadata(&fresh).is_err() {
            std::fs::rename(entry.path(), fresh)?;
        }
    }
    let old = stage.with_file_name(format!("{}.old", stage.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()));
    std::fs::rename(target, &old)?;
    std::fs::rename(stage, target)?;
    std::fs::remove_dir_all(old)
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if let Some(stage) = self.stage.take() {
            let _ = std::fs::remove_dir_all(stage);
        }
    }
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

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("quadturn-output-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[cfg(unix)]
    #[test]
    fn a_symbolic_link_is_followed_and_stays_a_link() {
        let d = scratch("link");
        std::fs::write(d.join("data.csv"), "old").unwrap();
        std::os::unix::fs::symlink("data.csv", d.join("latest.csv")).unwrap();
        // A chain of two links, and a dangling one whose target is created.
        std::os::unix::fs::symlink(d.join("latest.csv"), d.join("chain.csv")).unwrap();
        std::os::unix::fs::symlink("new.csv", d.join("dangling.csv")).unwrap();
        write_atomic(&d.join("chain.csv"), "new").unwrap();
        write_atomic(&d.join("dangling.csv"), "created").unwrap();
        assert!(std::fs::symlink_metadata(d.join("latest.csv")).unwrap().file_type().is_symlink());
        assert!(std::fs::symlink_metadata(d.join("chain.csv")).unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read_to_string(d.join("data.csv")).unwrap(), "new");
        assert_eq!(std::fs::read_to_string(d.join("new.csv")).unwrap(), "created");
        std::fs::remove_dir_all(d).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn a_replaced_file_keeps_its_permissions_and_an_abandoned_one_leaves_nothing() {
        use std::os::unix::fs::PermissionsExt;
        let d = scratch("perm");
        let p = d.join("out.csv");
        std::fs::write(&p, "old").unwrap();
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o640)).unwrap();
        write_atomic(&p, "new").unwrap();
        assert_eq!(std::fs::metadata(&p).unwrap().permissions().mode() & 0o777, 0o640);
        let out = OutputFile::create(&d.join("never.csv"), 1 << 20).unwrap();
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 2, "the temporary file, reserved");
        drop(out);
        let names: Vec<String> = std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        assert_eq!(names, ["out.csv"]);
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn a_bad_path_fails_when_opened() {
        let d = scratch("bad");
        let e = OutputFile::create(&d.join("no/such/dir/out.csv"), 0).err().expect("no directory");
        assert!(e.to_string().contains("no directory"), "{e}");
        assert!(OutputFile::create(&d, 0).err().expect("a directory").to_string().contains("is a directory"));
        std::fs::remove_dir_all(d).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_written_in_place() {
        let d = scratch("fifo");
        let fifo = d.join("pipe");
        assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
        };
        write_atomic(&fifo, "through the pipe").unwrap();
        assert_eq!(reader.join().unwrap(), "through the pipe");
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn a_directory_is_filled_beside_and_renamed_into_place_keeping_foreign_entries() {
        let d = scratch("dir");
        let target = d.join("figures");
        std::fs::create_dir_all(&target).unwrap();
        for (name, text) in [("fig5.csv", "earlier run"), ("notes.txt", "mine")] {
            std::fs::write(target.join(name), text).unwrap();
        }
        // An interrupted run (dropped before its commit) leaves the earlier one as it was.
        let broken = OutputDir::create(&target).unwrap();
        std::fs::write(broken.path().join("fig5.csv"), "half").unwrap();
        drop(broken);
        assert_eq!(std::fs::read_to_string(target.join("fig5.csv")).unwrap(), "earlier run");
        let out = OutputDir::create(&target).unwrap();
        assert_ne!(out.path(), target.as_path());
        std::fs::write(out.path().join("fig5.csv"), "new run").unwrap();
        out.commit().unwrap();
        assert_eq!(std::fs::read_to_string(target.join("fig5.csv")).unwrap(), "new run");
        assert_eq!(std::fs::read_to_string(target.join("notes.txt")).unwrap(), "mine");
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1, "nothing but the directory is left beside it");
        std::fs::remove_dir_all(d).unwrap();
    }

    #[test]
    fn long_values_are_shortened_and_near_names_suggested() {
        assert_eq!(shortened("1e308"), "1e308");
        let long = "1".repeat(309);
        assert_eq!(shortened(&long), format!("{}...{} (309 characters)", "1".repeat(24), "1".repeat(8)));
        let options = ["--propulsion", "--bending", "--lateral-force", "--lateral-shift", "--axial-shift"];
        assert_eq!(did_you_mean("--propulsoin", &options), Some("--propulsion"));
        assert_eq!(did_you_mean("--Bending", &options), Some("--bending"));
        assert_eq!(did_you_mean("--lateral", &options), None, "two begin with it");
        assert_eq!(did_you_mean("--axial", &options), Some("--axial-shift"));
        assert_eq!(did_you_mean("--frobnicate", &options), None);
        assert_eq!(did_you_mean("swep", &["run", "sweep", "merge"]), Some("sweep"));
    }
}
