//! Where the command line writes: symbolic links followed, streams written in place, a bad path
//! found before the work, stdout closed or full without a panic, and `figures` put in place
//! whole with its identity line.
#![cfg(all(unix, not(target_arch = "wasm32")))]

use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_quadturn");

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("quadturn-out-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A four-cell sweep, quick.
fn small(out: &Path) -> Vec<String> {
    ["sweep", "--strategy", "lateral-force", "--propulsion", "330:700:2", "--intensity", "0:100:2", "--axial-shift", "1", "--out", out.to_str().unwrap()]
        .map(String::from)
        .to_vec()
}

fn quadturn(args: &[String]) -> (i32, String, String) {
    let out = Command::new(BIN).args(args).output().expect("binary runs");
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// `quadturn ARGS` with a deadline: (exit code, stderr), or None if it was still running (a
/// sweep of minutes that should have stopped at once).
fn within(mut cmd: Command, deadline: Duration) -> Option<(i32, String)> {
    let mut child = cmd.stdout(Stdio::null()).stderr(Stdio::piped()).spawn().expect("runs");
    let start = Instant::now();
    while start.elapsed() < deadline {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            return Some((status.code().unwrap_or(-1), err));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.kill();
    let _ = child.wait();
    None
}

/// A sweep of minutes (4800 slow cells): a bad path must stop it before it starts.
fn long_sweep(out: &str) -> Vec<String> {
    ["sweep", "--strategy", "bending", "--propulsion", "34:200:40", "--intensity", "0:2:40", "--axial-shift", "0,0.5,1", "--out", out]
        .map(String::from)
        .to_vec()
}

#[test]
fn out_follows_symbolic_links_and_writes_streams_in_place() {
    let d = tmp("links");
    let (code, _, err) = quadturn(&small(&d.join("plain.csv")));
    assert_eq!(code, 0, "{err}");
    let plain = std::fs::read_to_string(d.join("plain.csv")).unwrap();
    // A link to a file: the file gets the sweep, the link stays a link.
    std::fs::write(d.join("data.csv"), "old").unwrap();
    std::os::unix::fs::symlink("data.csv", d.join("latest.csv")).unwrap();
    let (code, _, err) = quadturn(&small(&d.join("latest.csv")));
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::symlink_metadata(d.join("latest.csv")).unwrap().file_type().is_symlink());
    assert_eq!(std::fs::read_to_string(d.join("data.csv")).unwrap(), plain);
    // A link to a device: written in place, the device and the link left as they are.
    std::os::unix::fs::symlink("/dev/null", d.join("discard.csv")).unwrap();
    let (code, _, err) = quadturn(&small(&d.join("discard.csv")));
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::symlink_metadata(d.join("discard.csv")).unwrap().file_type().is_symlink());
    assert!(std::fs::metadata("/dev/null").unwrap().file_type().is_char_device());
    // A FIFO: its reader gets the file.
    let fifo = d.join("pipe.csv");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    let (code, _, err) = quadturn(&small(&fifo));
    assert_eq!(code, 0, "{err}");
    assert_eq!(reader.join().unwrap(), plain);
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    // /dev/stdout: the sweep on stdout, as `tee` would.
    let mut args = small(Path::new("/dev/stdout"));
    args.truncate(args.len() - 2);
    args.extend(["--out".into(), "/dev/stdout".into()]);
    let (code, out, err) = quadturn(&args);
    assert_eq!((code, out), (0, plain.clone()), "{err}");
    // stdout a log file (`>> run.log`): appended to, not replaced.
    let log = d.join("run.log");
    std::fs::write(&log, "earlier lines\n").unwrap();
    let stdout = std::fs::OpenOptions::new().append(true).open(&log).unwrap();
    let status = Command::new(BIN).args(&args).stdout(stdout).stderr(Stdio::null()).status().unwrap();
    assert!(status.success());
    assert_eq!(std::fs::read_to_string(&log).unwrap(), format!("earlier lines\n{plain}"));
    // A directory is refused, naming it.
    let (code, _, err) = quadturn(&small(&d));
    assert_eq!(code, 1);
    assert!(err.contains("is a directory"), "{err}");
}

#[test]
fn a_bad_output_path_fails_before_the_work() {
    let d = tmp("bad");
    for out in [d.join("no/such/dir/sweep.csv"), d.join("no-dir/x.json")] {
        let mut cmd = Command::new(BIN);
        cmd.args(long_sweep(out.to_str().unwrap()));
        let (code, err) = within(cmd, Duration::from_secs(20)).expect("refused at once, not after the sweep");
        assert_eq!(code, 1, "{err}");
        assert!(err.contains(&format!("cannot write {}", out.display())) && err.contains("no directory"), "{err}");
        assert!(!err.contains("cells stable"), "no work was done: {err}");
    }
    // --trajectory too.
    let traj = d.join("gone/traj.csv");
    let mut cmd = Command::new(BIN);
    cmd.args(["steer", "--course", "eight", "--trajectory", traj.to_str().unwrap()]);
    let (code, err) = within(cmd, Duration::from_secs(20)).expect("refused at once");
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("cannot write") && err.contains("gone"), "{err}");
}

/// Run `quadturn ARGS` in a mount namespace of its own with a tmpfs mounted at `dir` with
/// `options`; None where mount namespaces are not allowed (not root).
fn in_namespace(dir: &Path, options: &str, args: &[String]) -> Option<Command> {
    let probe = Command::new("unshare").args(["-m", "true"]).stderr(Stdio::null()).status();
    if !probe.is_ok_and(|s| s.success()) {
        eprintln!("skipped: mount namespaces are not allowed here (unshare -m needs root)");
        return None;
    }
    let mut cmd = Command::new("unshare");
    cmd.args(["-m", "sh", "-c", r#"mount -t tmpfs -o "$1" tmpfs "$2" && shift 2 && exec "$@""#, "sh", options, dir.to_str().unwrap(), BIN]).args(args);
    Some(cmd)
}

#[test]
fn a_read_only_or_full_filesystem_fails_before_the_work() {
    let d = tmp("fs");
    let out = d.join("sweep.csv");
    for (options, wanted) in [("ro,size=1m", "Read-only file system"), ("size=16k", "No space left on device")] {
        let Some(cmd) = in_namespace(&d, options, &long_sweep(out.to_str().unwrap())) else { return };
        let (code, err) = within(cmd, Duration::from_secs(20)).expect("refused at once, not after the sweep");
        assert_eq!(code, 1, "{options}: {err}");
        assert!(err.contains(wanted), "{options}: {err}");
    }
}

#[test]
fn a_closed_or_full_stdout_is_a_clean_exit() {
    // The reader is gone before the run prints: a quiet end, exit 0, no panic.
    for args in [&["run", "--propulsion", "330", "--json"][..], &["run", "--propulsion", "330"], &["--help"]] {
        let mut child = Command::new(BIN).args(args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?}: {err}");
    }
    // A full device: said so, exit 1, no panic.
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let out = Command::new(BIN).args(["run", "--propulsion", "330", "--json"]).stdout(full).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(err.trim(), "quadturn: cannot write to stdout: No space left on device (os error 28)");
    // --version, on the way.
    let (code, out, _) = quadturn(&["--version".to_string()]);
    assert_eq!((code, out), (0, format!("quadturn {}\n", env!("CARGO_PKG_VERSION"))));
}

#[test]
fn figures_replace_an_earlier_run_whole_or_not_at_all() {
    let d = tmp("figures");
    let out = d.join("figs");
    // An earlier run's directory, with a note of the user's.
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("fig5_bending.csv"), "# quadturn-figures version=0 grid=4 files=1 digest=0\nearlier\n").unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    // Interrupted: killed in the middle of the run. Nothing of it is in the directory.
    let mut child = Command::new(BIN).args(["figures", "--grid", "4", "--out", out.to_str().unwrap()]).stderr(Stdio::null()).spawn().unwrap();
    std::thread::sleep(Duration::from_secs(3));
    child.kill().unwrap();
    child.wait().unwrap();
    let names = |dir: &Path| -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    };
    assert_eq!(names(&out), ["fig5_bending.csv", "notes.txt"]);
    assert_eq!(std::fs::read_to_string(out.join("fig5_bending.csv")).unwrap().lines().nth(1), Some("earlier"));
}
