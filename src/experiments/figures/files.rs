//! The files of one `quadturn figures` run: filled in a fresh directory beside the output
//! (`output::OutputDir`) and renamed into place at the end, so that an interrupted run leaves the
//! earlier one whole; each CSV (and the index, as an HTML comment) starts with the run's
//! identity line, so that files of two runs are told apart:
//!
//! ```text
//! # quadturn-figures version=0.1.0 grid=40 files=17 digest=0f3a5c...
//! ```
//!
//! `digest` is the FNV-1a hash of every data file of the run (names and contents, in name
//! order, without their identity lines): the same on every file of one run, and another for a
//! run with other numbers. The index (`README.md`) is not hashed: it records how long the run
//! took, and two runs with the same numbers write the same CSVs byte for byte.

use crate::experiments::sweep_file::digest;
use crate::output::OutputDir;
use std::cell::RefCell;
use std::path::Path;

/// The first word of a figure file's identity line.
pub const MAGIC: &str = "quadturn-figures";

/// The run's files as they are made: SVGs written into the fresh directory at once, data files
/// kept until `finish` knows the run's digest.
pub struct RunFiles {
    dir: OutputDir,
    grid: usize,
    data: RefCell<Vec<(String, String)>>,
}

impl RunFiles {
    /// The fresh directory beside `out`; fails at once if `out` cannot be written.
    pub fn create(out: &Path, grid: usize) -> Result<RunFiles, String> {
        let dir = OutputDir::create(out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
        Ok(RunFiles { dir, grid, data: RefCell::new(Vec::new()) })
    }

    /// Where a figure (SVG) is drawn.
    pub fn path(&self, name: &str) -> std::path::PathBuf {
        self.dir.path().join(name)
    }

    /// A data file (CSV) or the index (`README.md`), written with the identity line at the end.
    pub fn add(&self, name: &str, text: &str) -> Result<(), String> {
        self.data.borrow_mut().push((name.to_string(), text.to_string()));
        Ok(())
    }

    /// The identity line of this run's data.
    fn identity(&self) -> String {
        let mut data = self.data.borrow().clone();
        data.sort();
        let parts: Vec<&str> = data.iter().filter(|(n, _)| !is_index(n)).flat_map(|(n, t)| [n.as_str(), t.as_str()]).collect();
        format!("{MAGIC} version={} grid={} files={} digest={}", env!("CARGO_PKG_VERSION"), self.grid, data.len(), digest(parts))
    }

    /// Write the data files with the identity line and put the directory in place.
    pub fn finish(self) -> Result<(), String> {
        let id = self.identity();
        for (name, text) in self.data.borrow().iter() {
            let line = if is_index(name) { format!("<!-- {id} -->\n") } else { format!("# {id}\n") };
            std::fs::write(self.dir.path().join(name), line + text).map_err(|e| format!("cannot write {name}: {e}"))?;
        }
        let target = self.dir.target().to_path_buf();
        self.dir.commit().map_err(|e| format!("cannot put the figures in place at {}: {e}", target.display()))
    }
}

/// The run's index, which holds its timings beside the figures' captions.
fn is_index(name: &str) -> bool {
    name.ends_with(".md")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn identity_of(files: &[(&str, &str)]) -> String {
        let dir = std::env::temp_dir().join(format!("quadturn-files-{}", std::process::id()));
        let run = RunFiles::create(&dir, 4).unwrap();
        for (name, text) in files {
            run.add(name, text).unwrap();
        }
        run.identity()
    }

    #[test]
    fn the_digest_is_of_the_data_and_not_of_the_run_time_in_the_index() {
        let a = identity_of(&[("fig6.csv", "1,2\n"), ("README.md", "## Run\n\n12.3 s in all\n")]);
        assert_eq!(a, identity_of(&[("fig6.csv", "1,2\n"), ("README.md", "## Run\n\n45.6 s in all\n")]));
        assert_ne!(a, identity_of(&[("fig6.csv", "1,3\n"), ("README.md", "## Run\n\n12.3 s in all\n")]));
        assert!(a.contains(" files=2 "), "{a}");
    }
}
