//! `quadturn merge` reads values, not only structure: every row parsed against the schema, on
//! the grid its identity line describes, with the digest of its rows; a BOM and CRLF line ends
//! are accepted; each refusal names the file and what is wrong.
#![cfg(not(target_arch = "wasm32"))]

use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_quadturn");

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("quadturn-merge-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn quadturn(args: &[&str]) -> (i32, String) {
    let out = Command::new(BIN).args(args).output().expect("binary runs");
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// The four-cell sweep of these tests (two fall, two walk: 100 dyn falls without axial shift),
/// whole or as shard K/2, in `name` (.csv or .json).
fn sweep(name: &str, shard: Option<&str>) -> (PathBuf, String) {
    let p = tmp(name);
    let mut args = vec!["sweep", "--strategy", "lateral-force", "--propulsion", "100,700", "--intensity", "0:100:2", "--axial-shift", "0", "--out"];
    args.push(p.to_str().unwrap());
    if let Some(s) = shard {
        args.extend(["--shard", s]);
    }
    let (code, err) = quadturn(&args);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&p).unwrap();
    (p, text)
}

fn merge(out: &Path, inputs: &[&Path]) -> (i32, String) {
    let mut args = vec!["merge", "--out", out.to_str().unwrap()];
    args.extend(inputs.iter().map(|p| p.to_str().unwrap()));
    quadturn(&args)
}

/// Shard 2/2 with `edit` applied to its text, merged with shard 1/2: refused with `wanted`.
fn refused(ext: &str, edit: &dyn Fn(&str) -> String, wanted: &str) {
    let (one, _) = sweep(&format!("s1.{ext}"), Some("1/2"));
    let (_, two) = sweep(&format!("s2.{ext}"), Some("2/2"));
    let bad = tmp(&format!("bad.{ext}"));
    let edited = edit(&two);
    assert_ne!(edited, two, "the edit changes the file");
    std::fs::write(&bad, &edited).unwrap();
    let out = tmp(&format!("refused.{ext}"));
    let _ = std::fs::remove_file(&out);
    let (code, err) = merge(&out, &[&one, &bad]);
    assert_eq!(code, 2, "{wanted}: {err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains(&format!("{}: ", bad.display())) && err.contains(wanted), "{err} lacks {wanted}");
    assert!(!out.exists(), "a refused merge writes nothing");
}

/// `text` with field `column` of data row `row` (0-based, after the header) replaced by `value`.
fn set_field(text: &str, row: usize, column: &str, value: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let j = lines[1].split(',').position(|c| c == column).unwrap();
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    let mut fields: Vec<String> = lines[2 + row].split(',').map(String::from).collect();
    fields[j] = value.to_string();
    out[2 + row] = fields.join(",");
    out.join("\n") + "\n"
}

/// The same edit with the digest of the identity line made to match it: only the value checks
/// can see what is wrong.
fn with_digest(text: &str) -> String {
    let rows: Vec<&str> = text.lines().skip(2).collect();
    let h = rows
        .iter()
        .fold(0xcbf2_9ce4_8422_2325u64, |h, r| r.bytes().chain(std::iter::once(b'\n')).fold(h, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)));
    let first = text.lines().next().unwrap();
    let at = first.find(" digest=").unwrap() + " digest=".len();
    let line = format!("{}{h:016x}{}", &first[..at], &first[at + 16..]);
    text.replacen(first, &line, 1)
}

#[test]
fn a_csv_value_that_does_not_read_is_refused_naming_the_line_column_and_value() {
    // Shard 2/2 holds cells 1 and 3: 100 dyn at 100 dyn of lateral force (fell) and 700 dyn at
    // 100 (walks).
    refused("csv", &|t| set_field(t, 1, "curvature", "abc"), "line 4: invalid curvature = 'abc': valid range is a number or empty");
    refused("csv", &|t| with_digest(&set_field(t, 1, "curvature", "NaN")), "line 4: invalid curvature = NaN: valid range is a finite number");
    refused("csv", &|t| set_field(t, 1, "stable", "yes"), "line 4: invalid stable = 'yes': valid range is true or false");
    refused("csv", &|t| set_field(t, 1, "strides_LF", "3.5"), "invalid strides_LF = '3.5': valid range is a whole number");
    refused("csv", &|t| set_field(t, 0, "failure", "tripped"), "invalid failure = 'tripped': valid range is empty or a failure name");
    // A flipped verdict contradicts its failure; an edited number, the digest.
    refused("csv", &|t| with_digest(&set_field(t, 1, "stable", "false")), "line 4: stable = false with failure = ''");
    refused("csv", &|t| set_field(t, 1, "speed", "21"), "its rows are not the ones it was written with (digest ");
    // A cell off the grid: another propulsion than the sweep's cell 3.
    refused(
        "csv",
        &|t| with_digest(&set_field(t, 1, "propulsion", "650")),
        "cell 3 has propulsion = 650, off the sweep's grid, whose cell 3 has propulsion = 700",
    );
    // The grid in words must be the sweep's fingerprint.
    refused("csv", &|t| t.replacen("propulsion=100,700", "propulsion=100,650", 1), "is not the sweep of its fingerprint");
}

#[test]
fn a_json_value_or_field_that_is_not_the_schemas_is_refused() {
    refused("json", &|t| t.replacen("\"stable\": true", "\"stable\": \"abc\"", 1), "cells[1]: invalid type: string \"abc\", expected a boolean");
    refused("json", &|t| t.replacen("\"speed\": ", "\"colour\": \"red\",\n      \"speed\": ", 1), "an unknown field 'colour' in cells[0]");
    refused("json", &|t| t.replacen("\"rows\": 2,", "\"rows\": 2, \"note\": 1,", 1), "unknown field `note`");
}

#[test]
fn crlf_and_a_bom_are_read_and_each_misleading_message_says_what_is_wrong() {
    let (_, whole) = sweep("whole.csv", None);
    let (one, _) = sweep("c1.csv", Some("1/2"));
    let (_, two) = sweep("c2.csv", Some("2/2"));
    // Saved by a Windows editor: a BOM and CRLF line ends. Merged as written, the result is the
    // unsharded file, byte for byte.
    let windows = tmp("windows.csv");
    std::fs::write(&windows, format!("\u{feff}{}", two.replace('\n', "\r\n"))).unwrap();
    let out = tmp("merged.csv");
    let (code, err) = merge(&out, &[&windows, &one]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), whole);
    // An empty .json among JSON shards is empty, not "a CSV file".
    let (j1, _) = sweep("j1.json", Some("1/2"));
    let empty = tmp("empty.json");
    std::fs::write(&empty, "").unwrap();
    let (code, err) = merge(&tmp("m.json"), &[&j1, &empty]);
    assert_eq!(code, 2);
    assert!(err.contains(&format!("{}: empty (0 bytes): not a sweep file", empty.display())), "{err}");
    // A header that differs says where.
    let renamed = tmp("renamed.csv");
    std::fs::write(&renamed, two.replacen(",curvature,", ",curv,", 1)).unwrap();
    let (code, err) = merge(&out, &[&one, &renamed]);
    assert_eq!(code, 2);
    assert!(err.contains("its header differs from this version's sweep columns (34 columns where there are 34; 'curv' where 'curvature' belongs)"), "{err}");
}

/// Merges `inputs` into a fresh `out`: whether it was refused (exit 2, nothing written) or
/// merged, read off the exit code and the output file, not the wording of a message.
fn merged(out: &Path, inputs: &[&Path]) -> Option<String> {
    let _ = std::fs::remove_file(out);
    let (code, err) = merge(out, inputs);
    match code {
        0 => Some(std::fs::read_to_string(out).expect("a merge that succeeds writes its file")),
        2 => {
            assert!(!out.exists(), "a refused merge writes nothing: {err}");
            None
        }
        _ => panic!("exit {code}: {err}"),
    }
}

/// Mutation `merge-version` (merge ignoring the identity line's version). A shard another
/// version of quadturn wrote, its digest still right (the digest covers the rows), is refused, in
/// both formats; the same shard with this version merges into the whole sweep.
#[test]
fn a_shard_of_another_version_is_refused_and_the_same_shard_of_this_version_merges() {
    let this = env!("CARGO_PKG_VERSION");
    for ext in ["csv", "json"] {
        let (_, whole) = sweep(&format!("v-whole.{ext}"), None);
        let (one, _) = sweep(&format!("v1.{ext}"), Some("1/2"));
        let (two, text) = sweep(&format!("v2.{ext}"), Some("2/2"));
        let out = tmp(&format!("v-merged.{ext}"));
        assert_eq!(merged(&out, &[&one, &two]).as_deref(), Some(whole.as_str()), "{ext}: this version's shards");
        let (from, to) = if ext == "csv" {
            (format!(" version={this} "), " version=0.0.1 ".to_string())
        } else {
            (format!("\"version\": \"{this}\""), "\"version\": \"0.0.1\"".to_string())
        };
        let older = text.replacen(&from, &to, 1);
        assert_ne!(older, text, "{ext}: the version is in the identity");
        let old = tmp(&format!("v-old.{ext}"));
        std::fs::write(&old, &older).unwrap();
        assert_eq!(merged(&out, &[&one, &old]), None, "{ext}: a shard written by quadturn 0.0.1");
        assert_eq!(merged(&out, &[&old, &one]), None, "{ext}: first or not");
    }
}

/// A shard given twice is refused by what merge does (exit 2, no output), with or without the
/// shard that is missing, in both formats (the wording is tests/sweep_cli.rs's and test_labs.py's).
#[test]
fn a_shard_given_twice_is_refused_whatever_else_is_given() {
    for ext in ["csv", "json"] {
        let (one, _) = sweep(&format!("d1.{ext}"), Some("1/2"));
        let (two, text) = sweep(&format!("d2.{ext}"), Some("2/2"));
        let copy = tmp(&format!("d2-copy.{ext}"));
        std::fs::write(&copy, &text).unwrap();
        let out = tmp(&format!("d-merged.{ext}"));
        assert!(merged(&out, &[&one, &two]).is_some(), "{ext}");
        assert_eq!(merged(&out, &[&one, &two, &copy]), None, "{ext}: 2/2 twice");
        assert_eq!(merged(&out, &[&two, &copy]), None, "{ext}: 2/2 twice, 1/2 missing");
    }
}
