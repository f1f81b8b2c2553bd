//! Sweep files: the CSV or JSON that `quadturn sweep` writes (and the page exports), which say
//! which sweep and which shard they hold, so that `quadturn merge` can refuse a set of shards
//! that would lose, duplicate or mix cells.
//!
//! CSV: an identity comment line, the header (`sweep::CSV_HEADER`), one row per cell:
//!
//! ```text
//! # quadturn-sweep version=0.1.0 spec=5e6fed0154bdd88b shard=2/8 cells=1600 rows=200
//! cell,propulsion,bending,...
//! ```
//!
//! JSON: `{"sweep": {"version", "spec", "shard": "K/N", "cells", "rows"}, "cells": [CellResult...]}`.
//!
//! `spec` is a fingerprint of the sweep's definition (kind, grids, body, readings, step): the
//! FNV-1a 64-bit hash of its JSON. `cells` counts the whole sweep, `rows` this file.

use crate::experiments::sweep::{csv_row, in_shard, CellResult, SweepSpec, CSV_HEADER};
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// The first word of a sweep CSV's identity line.
pub const MAGIC: &str = "quadturn-sweep";

/// Which sweep and which part of it a file holds.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Identity {
    /// The quadturn version that ran it.
    pub version: String,
    /// Fingerprint of the sweep's definition (16 hex digits).
    pub spec: String,
    /// "K/N": every N-th cell from the K-th; "1/1" is the whole sweep.
    pub shard: String,
    /// Cells of the whole sweep.
    pub cells: usize,
    /// Rows (cells) in this file.
    pub rows: usize,
}

/// FNV-1a, 64 bits: stable across platforms and versions of Rust, unlike `DefaultHasher`.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

/// The fingerprint of a sweep's definition.
pub fn fingerprint(spec: &SweepSpec) -> String {
    let json = serde_json::to_string(spec).unwrap_or_default();
    format!("{:016x}", fnv1a(json.as_bytes()))
}

impl Identity {
    /// The identity of `rows` results of `spec`, shard `shard` (None: the whole sweep).
    pub fn new(spec: &SweepSpec, shard: Option<(usize, usize)>, rows: usize) -> Identity {
        let (k, n) = shard.unwrap_or((1, 1));
        Identity {
            version: env!("CARGO_PKG_VERSION").to_string(),
            spec: fingerprint(spec),
            shard: format!("{k}/{n}"),
            cells: spec.cells().len(),
            rows,
        }
    }

    /// (K, N) of the shard; None if malformed.
    pub fn shard(&self) -> Option<(usize, usize)> {
        let (k, n) = self.shard.split_once('/')?;
        let (k, n): (usize, usize) = (k.parse().ok()?, n.parse().ok()?);
        (k >= 1 && k <= n).then_some((k, n))
    }

    fn csv_line(&self) -> String {
        format!("# {MAGIC} version={} spec={} shard={} cells={} rows={}", self.version, self.spec, self.shard, self.cells, self.rows)
    }

    fn parse_csv_line(line: &str) -> Option<Identity> {
        let rest = line.strip_prefix("# ")?.strip_prefix(MAGIC)?;
        let mut fields = std::collections::BTreeMap::new();
        for kv in rest.split_whitespace() {
            let (k, v) = kv.split_once('=')?;
            fields.insert(k, v);
        }
        let id = Identity {
            version: fields.remove("version")?.to_string(),
            spec: fields.remove("spec")?.to_string(),
            shard: fields.remove("shard")?.to_string(),
            cells: fields.remove("cells")?.parse().ok()?,
            rows: fields.remove("rows")?.parse().ok()?,
        };
        fields.is_empty().then_some(id)
    }
}

/// The results of a JSON sweep file (`render` with `json`), all of it: a file that holds only a
/// shard, or cells of another version, is refused with a message naming it.
pub fn read_json_results(name: &str, text: &str) -> Result<(Identity, Vec<CellResult>), String> {
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct File {
        sweep: Identity,
        cells: Vec<CellResult>,
    }
    let f: File = serde_json::from_str(text).map_err(|e| format!("{name}: not a sweep JSON file of this version ({e})"))?;
    if f.sweep.shard != "1/1" || f.cells.len() != f.sweep.cells {
        return Err(format!(
            "{name}: holds shard {} ({} of {} cells), not the whole sweep: merge its shards first",
            f.sweep.shard,
            f.cells.len(),
            f.sweep.cells
        ));
    }
    Ok((f.sweep, f.cells))
}

/// A sweep file's text: CSV, or JSON when `json`.
pub fn render(spec: &SweepSpec, shard: Option<(usize, usize)>, results: &[CellResult], json: bool) -> String {
    let id = Identity::new(spec, shard, results.len());
    if json {
        // Through serde_json::Value, as `merge` writes it, so both give the same bytes.
        let cells: Vec<serde_json::Value> = results.iter().map(|r| serde_json::to_value(r).unwrap_or_default()).collect();
        return json_text(&id, cells);
    }
    csv_file(&id, results.iter().map(csv_row))
}

fn json_text(id: &Identity, cells: Vec<serde_json::Value>) -> String {
    let file = serde_json::json!({ "sweep": id, "cells": cells });
    serde_json::to_string_pretty(&file).unwrap_or_default() + "\n"
}

/// A CSV sweep file from its identity and rows (in cell order).
pub fn csv_file(id: &Identity, rows: impl Iterator<Item = String>) -> String {
    let mut s = String::with_capacity(200 * (id.rows + 2));
    let _ = writeln!(s, "{}", id.csv_line());
    let _ = writeln!(s, "{CSV_HEADER}");
    for r in rows {
        let _ = writeln!(s, "{r}");
    }
    s
}

/// One shard file as read: its identity and its cells (index, CSV row or JSON value).
struct Shard<'a> {
    name: &'a str,
    id: Identity,
    rows: Vec<(usize, Row)>,
}

enum Row {
    Csv(String),
    Json(serde_json::Value),
}

fn read_csv<'a>(name: &'a str, text: &str) -> Result<Shard<'a>, String> {
    let mut lines = text.split('\n');
    let first = lines.next().unwrap_or_default();
    let id = Identity::parse_csv_line(first).ok_or_else(|| {
        format!("{name}: not a sweep file of this version (its first line is not a '# {MAGIC} ...' identity line); write it again with `quadturn sweep`")
    })?;
    if lines.next() != Some(CSV_HEADER) {
        return Err(format!("{name}: its header differs from this version's sweep columns"));
    }
    if !text.ends_with('\n') {
        return Err(format!("{name}: truncated (the last row has no line end)"));
    }
    let columns = CSV_HEADER.split(',').count();
    let mut rows = Vec::new();
    for (k, line) in lines.filter(|l| !l.is_empty()).enumerate() {
        if line.split(',').count() != columns {
            return Err(format!("{name}: row {} has {} fields, not {columns}: truncated or not a sweep row", k + 1, line.split(',').count()));
        }
        let index = line.split(',').next().and_then(|c| c.parse::<usize>().ok()).ok_or_else(|| format!("{name}: row {} has no cell index", k + 1))?;
        rows.push((index, Row::Csv(line.to_string())));
    }
    Ok(Shard { name, id, rows })
}

fn read_json<'a>(name: &'a str, text: &str) -> Result<Shard<'a>, String> {
    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    struct File {
        sweep: Identity,
        cells: Vec<serde_json::Value>,
    }
    let f: File = serde_json::from_str(text).map_err(|e| format!("{name}: not a sweep JSON file of this version ({e})"))?;
    let mut rows = Vec::new();
    for (k, v) in f.cells.into_iter().enumerate() {
        let index = v["cell"]["index"].as_u64().ok_or_else(|| format!("{name}: cell {} has no cell.index", k + 1))? as usize;
        rows.push((index, Row::Json(v)));
    }
    Ok(Shard { name, id: f.sweep, rows })
}

/// Put shards back together: `files` as (name, text), all CSV or all JSON (`json`). Refuses, with
/// a message naming the file and what is wrong, a file that is not a sweep file of this version,
/// a truncated one, shards of different sweeps or versions, a shard given twice, a missing one,
/// and any cell missing or repeated. The result is byte for byte the unsharded file.
pub fn merge(files: &[(String, String)], json: bool) -> Result<String, String> {
    let kind = if json { "JSON" } else { "CSV" };
    let mut shards = Vec::new();
    for (name, text) in files {
        let looks_json = text.trim_start().starts_with('{') || text.trim_start().starts_with('[');
        if looks_json != json {
            return Err(format!(
                "{name}: a {} file among {kind} files: merge shards of one format into a file of that format",
                if looks_json { "JSON" } else { "CSV" }
            ));
        }
        shards.push(if json { read_json(name, text)? } else { read_csv(name, text)? });
    }
    let Some(first) = shards.first() else { return Err("no shard files".into()) };
    let (spec, version, cells) = (first.id.spec.clone(), first.id.version.clone(), first.id.cells);
    let Some((_, n)) = first.id.shard() else { return Err(format!("{}: invalid shard = '{}'", first.name, first.id.shard)) };
    let mut seen: Vec<Option<&str>> = vec![None; n];
    for s in &shards {
        if s.id.version != version {
            return Err(format!("{}: written by quadturn {}, {} by {version}: merge shards of one version", s.name, s.id.version, first.name));
        }
        if s.id.spec != spec || s.id.cells != cells {
            return Err(format!(
                "{}: a shard of another sweep (spec {}, {} cells) than {} (spec {spec}, {cells} cells)",
                s.name, s.id.spec, s.id.cells, first.name
            ));
        }
        let (k, m) = s.id.shard().ok_or_else(|| format!("{}: invalid shard = '{}'", s.name, s.id.shard))?;
        if m != n {
            return Err(format!("{}: shard {k}/{m} among shards of {n} ({})", s.name, first.name));
        }
        if let Some(other) = seen[k - 1].replace(s.name) {
            return Err(format!("{}: shard {k}/{n} given twice ({other} and {})", s.name, s.name));
        }
        if s.rows.len() != s.id.rows {
            return Err(format!("{}: truncated: {} rows where its identity line says {}", s.name, s.rows.len(), s.id.rows));
        }
        let expected = (0..cells).filter(|&i| in_shard(i, Some((k, n)))).count();
        if s.rows.len() != expected {
            return Err(format!("{}: {} rows where shard {k}/{n} of {cells} cells has {expected}", s.name, s.rows.len()));
        }
        if let Some((i, _)) = s.rows.iter().find(|(i, _)| *i >= cells || !in_shard(*i, Some((k, n)))) {
            return Err(format!("{}: cell {i} does not belong to shard {k}/{n}", s.name));
        }
    }
    let missing: Vec<String> = seen.iter().enumerate().filter(|(_, s)| s.is_none()).map(|(k, _)| format!("{}/{n}", k + 1)).collect();
    if !missing.is_empty() {
        return Err(format!("missing shard{} {} of the sweep {spec} ({} given)", if missing.len() > 1 { "s" } else { "" }, missing.join(", "), shards.len()));
    }
    let mut rows: Vec<(usize, Row)> = shards.into_iter().flat_map(|s| s.rows).collect();
    rows.sort_by_key(|r| r.0);
    if let Some(w) = rows.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(format!("cell {} appears twice", w[0].0));
    }
    let id = Identity { version, spec, shard: "1/1".into(), cells, rows: rows.len() };
    if json {
        let cells: Vec<serde_json::Value> = rows.into_iter().filter_map(|(_, r)| if let Row::Json(v) = r { Some(v) } else { None }).collect();
        return Ok(json_text(&id, cells));
    }
    Ok(csv_file(&id, rows.into_iter().filter_map(|(_, r)| if let Row::Csv(s) = r { Some(s) } else { None })))
}
