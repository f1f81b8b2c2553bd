//! Sweep files: the CSV or JSON that `quadturn sweep` writes (and the page exports), which say
//! which sweep and which shard they hold and what their rows are, so that `quadturn merge` can
//! refuse a set of shards that would lose, duplicate, mix or alter cells.
//!
//! CSV: an identity comment line, the header (`sweep::CSV_HEADER`), one row per cell:
//!
//! ```text
//! # quadturn-sweep version=0.1.0 spec=5e6fed0154bdd88b shard=2/8 cells=1600 rows=200 digest=8f4fc6930412ec30 kind=lateral-force propulsion=34:1350:40 intensity=0:500:40 axial-shift=1
//! cell,propulsion,bending,...
//! ```
//!
//! JSON: `{"sweep": {"version", "spec", "shard": "K/N", "cells", "rows", "digest", "grid"},
//! "cells": [CellResult...]}`.
//!
//! `spec` is a fingerprint of the sweep's definition (kind, grids, body, readings, step): the
//! FNV-1a 64-bit hash of its JSON. The grid (`kind=... propulsion=... intensity=... [s=...]
//! axial-shift=... [base=...]`) is that definition in words: each axis as `A:B:N` or its values
//! `A,B,...`, and the parameters that differ from the table's defaults (`base=mass:300,...`);
//! it must give the fingerprint back, so a reader rebuilds every cell from it. `cells` counts
//! the whole sweep, `rows` this file, and `digest` is the FNV-1a hash of its rows as CSV, one
//! per line (the same for the CSV and the JSON of the same cells).
//!
//! Reading (`read`, `merge`) parses every row against the schema, with the csv crate and serde:
//! numbers finite, booleans and failure names as written, the cell on the grid at its index,
//! `stable` consistent with `failure`, the digest as recorded. A BOM and CRLF line ends (as
//! editors on Windows write them) are accepted.

use crate::experiments::sweep::{self, csv_row, in_shard, linspace, Cell, CellResult, Kind, Strategy, SweepSpec, CSV_HEADER};
use crate::model::dynamics::FailureReason;
use crate::model::params::{spec_by_name, Controls, ParamError, Params, Variant, TABLE};
use crate::model::protocol::Strides;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// The first word of a sweep CSV's identity line.
pub const MAGIC: &str = "quadturn-sweep";

/// The forms of a grid axis, for error messages.
pub const GRID_FORM: &str = "A:B:N (N values from A to B inclusive, N from 2 to 1000, or 1 when A = B), or the values A,B,...";

/// Most values on one axis.
pub const MAX_VALUES: usize = 1000;

/// Which sweep and which part of it a file holds, and a digest of its rows.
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
    /// FNV-1a hash of the rows as CSV lines (16 hex digits); None for a file still to compute.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub digest: Option<String>,
    /// The sweep's definition in words (`grid_text`), which gives `spec` back.
    pub grid: String,
}

/// FNV-1a, 64 bits: stable across platforms and versions of Rust, unlike `DefaultHasher`.
fn fnv1a(h: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(h, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

const FNV_START: u64 = 0xcbf2_9ce4_8422_2325;

/// The fingerprint of a sweep's definition.
pub fn fingerprint(spec: &SweepSpec) -> String {
    let json = serde_json::to_string(spec).unwrap_or_default();
    format!("{:016x}", fnv1a(FNV_START, json.as_bytes()))
}

/// The digest of CSV rows (each without its line end), in order.
pub fn digest<'a>(rows: impl IntoIterator<Item = &'a str>) -> String {
    let h = rows.into_iter().fold(FNV_START, |h, r| fnv1a(fnv1a(h, r.as_bytes()), b"\n"));
    format!("{h:016x}")
}

/// An axis in words: `A:B:N` when that gives these very values back (three or more), else the
/// values.
pub fn axis_text(values: &[f64]) -> String {
    if let (Some(&a), Some(&b)) = (values.first(), values.last()) {
        if values.len() > 2 && linspace(a, b, values.len()) == values {
            return format!("{a}:{b}:{}", values.len());
        }
        if values.len() == 1 {
            return format!("{a}");
        }
    }
    values.iter().map(|v| format!("{v}")).collect::<Vec<_>>().join(",")
}

/// A grid axis from its text: `A:B:N`, one number, or the values `A,B,...` (1 to 1000 finite
/// numbers); an error names `name` and quotes the text.
pub fn parse_axis(name: &str, text: &str) -> Result<Vec<f64>, ParamError> {
    let bad = || ParamError::text(name, text, GRID_FORM.into());
    if text.contains(':') {
        return sweep::parse_range(name, text).map_err(|_| bad());
    }
    let values: Vec<f64> = text.split(',').map(|x| x.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|_| bad())?;
    if values.is_empty() || values.len() > MAX_VALUES || values.iter().any(|v| !v.is_finite()) {
        return Err(bad());
    }
    Ok(values)
}

/// A grid value outside the range of the parameter it sets: which axis (`propulsion`,
/// `intensity`, `axial-shift`), the error of the value, and the strategy an intensity sets.
pub struct AxisError {
    pub axis: &'static str,
    pub error: ParamError,
    pub strategy: Option<Strategy>,
}

/// The first grid value outside its parameter's range for the sweep's body, by axis, so that a
/// front door names the axis as its caller gave it (`--intensity 0:600:8`) rather than the
/// control of one cell. Pairs are checked by `SweepSpec::validate` (t and s in [0, 1]).
pub fn axis_error(spec: &SweepSpec) -> Option<AxisError> {
    let body = &spec.base.body;
    let check = |axis: &'static str, values: &[f64], param: &str, strategy: Option<Strategy>| {
        let row = spec_by_name(param)?;
        values.iter().find_map(|&v| row.check_for(v, body).err()).map(|error| AxisError { axis, error, strategy })
    };
    check("propulsion", &spec.propulsion, "propulsion", None).or_else(|| check("axial-shift", &spec.axial_shift, "axial-shift", None)).or_else(|| {
        match spec.kind {
            Kind::Single(st) => check("intensity", &spec.intensity, st.name(), Some(st)),
            _ => None,
        }
    })
}

/// The names a `base=` entry may have: the table's parameters and the readings (kebab case).
fn reading_names() -> Vec<String> {
    match serde_json::to_value(Variant::default()) {
        Ok(serde_json::Value::Object(m)) => m.keys().map(|k| k.replace('_', "-")).collect(),
        _ => Vec::new(),
    }
}

/// The parameters of `base` that differ from the defaults, `name:value,...` (empty if none).
fn base_text(base: &Params) -> String {
    let default = Params::default();
    let mut parts: Vec<String> = TABLE.iter().filter(|s| base.get(s.id) != default.get(s.id)).map(|s| format!("{}:{}", s.name, base.get(s.id))).collect();
    if let (Ok(serde_json::Value::Object(given)), Ok(serde_json::Value::Object(std))) =
        (serde_json::to_value(base.variant), serde_json::to_value(default.variant))
    {
        for (k, v) in &given {
            if std.get(k) != Some(v) {
                // Readings are names (snake case in serde) or, as the bending frame, a share.
                let value = v.as_str().map_or_else(|| v.as_f64().map_or_else(|| v.to_string(), |x| x.to_string()), |s| s.replace('_', "-"));
                parts.push(format!("{}:{value}", k.replace('_', "-")));
            }
        }
    }
    parts.join(",")
}

fn parse_base(text: &str) -> Result<Params, String> {
    let mut p = Params::default();
    let mut readings = serde_json::Map::new();
    for entry in text.split(',').filter(|e| !e.is_empty()) {
        let (name, value) = entry.split_once(':').ok_or_else(|| format!("base entry '{entry}' is not NAME:VALUE"))?;
        if let Some(s) = spec_by_name(name).filter(|s| s.name == name) {
            p.set(s.id, value.parse().map_err(|_| format!("base entry '{entry}' is not a number"))?);
        } else if reading_names().iter().any(|r| r == name) {
            let v = match value.parse::<f64>().ok().and_then(serde_json::Number::from_f64) {
                Some(n) => serde_json::Value::Number(n),
                None => serde_json::Value::String(value.replace('-', "_")),
            };
            readings.insert(name.replace('-', "_"), v);
        } else {
            return Err(format!("base entry '{entry}' names no parameter"));
        }
    }
    p.variant = serde_json::from_value(serde_json::Value::Object(readings)).map_err(|e| format!("base readings: {e}"))?;
    Ok(p)
}

/// A sweep's definition in words: `kind=... propulsion=... intensity=... [s=...]
/// axial-shift=... [base=...] [strides=W,R,S,M]` (the protocol's phases in strides, when they
/// are not the default).
pub fn grid_text(spec: &SweepSpec) -> String {
    let mut parts =
        vec![format!("kind={}", spec.kind.label()), format!("propulsion={}", axis_text(&spec.propulsion)), format!("intensity={}", axis_text(&spec.intensity))];
    if !spec.s.is_empty() {
        parts.push(format!("s={}", axis_text(&spec.s)));
    }
    parts.push(format!("axial-shift={}", axis_text(&spec.axial_shift)));
    let base = base_text(&spec.base);
    if !base.is_empty() {
        parts.push(format!("base={base}"));
    }
    let st = &spec.strides;
    if !st.is_default() {
        parts.push(format!("strides={},{},{},{}", st.warmup, st.ramp, st.settle, st.measure));
    }
    parts.join(" ")
}

/// The sweep `grid_text` describes.
pub fn parse_grid(text: &str) -> Result<SweepSpec, String> {
    let mut fields = std::collections::BTreeMap::new();
    for kv in text.split_whitespace() {
        let (k, v) = kv.split_once('=').ok_or_else(|| format!("'{kv}' is not KEY=VALUE"))?;
        if !["kind", "propulsion", "intensity", "s", "axial-shift", "base", "strides"].contains(&k) || fields.insert(k, v).is_some() {
            return Err(format!("unexpected '{k}'"));
        }
    }
    let axis = |k: &str| -> Result<Vec<f64>, String> {
        match fields.get(k) {
            Some(v) => parse_axis(k, v).map_err(|e| e.to_string()),
            None => Err(format!("no {k}")),
        }
    };
    let kind = Kind::parse(fields.get("kind").ok_or("no kind")?).map_err(|e| e.to_string())?;
    let strides = match fields.get("strides") {
        None => Strides::default(),
        Some(text) => {
            let v: Vec<f64> = text.split(',').map(str::parse).collect::<Result<_, _>>().map_err(|_| format!("strides '{text}' are not numbers"))?;
            let [warmup, ramp, settle, measure] = v[..] else { return Err(format!("strides '{text}' are not four numbers")) };
            Strides { warmup, ramp, settle, measure }
        }
    };
    Ok(SweepSpec {
        kind,
        propulsion: axis("propulsion")?,
        intensity: axis("intensity")?,
        s: if fields.contains_key("s") { axis("s")? } else { Vec::new() },
        axial_shift: axis("axial-shift")?,
        base: parse_base(fields.get("base").copied().unwrap_or_default())?,
        strides,
    })
}

impl Identity {
    /// The identity of `rows` (CSV rows in cell order) of `spec`, shard `shard` (None: the whole
    /// sweep).
    pub fn new<'a>(spec: &SweepSpec, shard: Option<(usize, usize)>, rows: impl IntoIterator<Item = &'a str>) -> Identity {
        let rows: Vec<&str> = rows.into_iter().collect();
        Identity { rows: rows.len(), digest: Some(digest(rows)), ..Identity::planned(spec, shard) }
    }

    /// What the file of the whole of `spec` (or of one shard) will say before a cell is computed:
    /// its rows counted as the cells it holds, no digest yet.
    pub fn planned(spec: &SweepSpec, shard: Option<(usize, usize)>) -> Identity {
        let (k, n) = shard.unwrap_or((1, 1));
        let cells = spec.cells().len();
        Identity {
            version: env!("CARGO_PKG_VERSION").to_string(),
            spec: fingerprint(spec),
            shard: format!("{k}/{n}"),
            cells,
            rows: (0..cells).filter(|&i| in_shard(i, shard)).count(),
            digest: None,
            grid: grid_text(spec),
        }
    }

    /// (K, N) of the shard; None if malformed.
    pub fn shard(&self) -> Option<(usize, usize)> {
        let (k, n) = self.shard.split_once('/')?;
        let (k, n): (usize, usize) = (k.parse().ok()?, n.parse().ok()?);
        (k >= 1 && k <= n).then_some((k, n))
    }

    /// The sweep this identity describes, rebuilt from its grid and checked against its
    /// fingerprint.
    pub fn sweep(&self) -> Result<SweepSpec, String> {
        let spec = parse_grid(&self.grid).map_err(|e| format!("its grid '{}' does not read: {e}", self.grid))?;
        if fingerprint(&spec) != self.spec {
            return Err(format!("its grid '{}' is not the sweep of its fingerprint spec={}", self.grid, self.spec));
        }
        Ok(spec)
    }

    fn csv_line(&self) -> String {
        let digest = self.digest.as_deref().unwrap_or("none");
        format!(
            "# {MAGIC} version={} spec={} shard={} cells={} rows={} digest={digest} {}",
            self.version, self.spec, self.shard, self.cells, self.rows, self.grid
        )
    }

    fn parse_csv_line(line: &str) -> Option<Identity> {
        let rest = line.strip_prefix("# ")?.strip_prefix(MAGIC)?.strip_prefix(' ')?;
        let mut fields = std::collections::BTreeMap::new();
        let mut grid = Vec::new();
        for kv in rest.split(' ') {
            let (k, v) = kv.split_once('=')?;
            if ["version", "spec", "shard", "cells", "rows", "digest"].contains(&k) {
                fields.insert(k, v).is_none().then_some(())?;
            } else {
                grid.push(kv);
            }
        }
        Some(Identity {
            version: fields.remove("version")?.to_string(),
            spec: fields.remove("spec")?.to_string(),
            shard: fields.remove("shard")?.to_string(),
            cells: fields.remove("cells")?.parse().ok()?,
            rows: fields.remove("rows")?.parse().ok()?,
            digest: Some(fields.remove("digest")?.to_string()),
            grid: grid.join(" "),
        })
    }
}

/// A sweep file's text: CSV, or JSON when `json`.
pub fn render(spec: &SweepSpec, shard: Option<(usize, usize)>, results: &[CellResult], json: bool) -> String {
    let rows: Vec<String> = results.iter().map(csv_row).collect();
    let id = Identity::new(spec, shard, rows.iter().map(String::as_str));
    if json {
        return json_text(&id, results);
    }
    csv_text(&id, &rows)
}

fn json_text(id: &Identity, results: &[CellResult]) -> String {
    // Through serde_json::Value, as a file is read back, so that both give the same bytes.
    let cells: Vec<serde_json::Value> = results.iter().map(|r| serde_json::to_value(r).unwrap_or_default()).collect();
    let file = serde_json::json!({ "sweep": id, "cells": cells });
    serde_json::to_string_pretty(&file).unwrap_or_default() + "\n"
}

/// A CSV sweep file of `spec` (shard `shard`) from its rows, in cell order.
pub fn csv_file(spec: &SweepSpec, shard: Option<(usize, usize)>, rows: &[String]) -> String {
    csv_text(&Identity::new(spec, shard, rows.iter().map(String::as_str)), rows)
}

fn csv_text(id: &Identity, rows: &[String]) -> String {
    let mut s = String::with_capacity(200 * (rows.len() + 2));
    let _ = writeln!(s, "{}", id.csv_line());
    let _ = writeln!(s, "{CSV_HEADER}");
    for r in rows {
        let _ = writeln!(s, "{r}");
    }
    s
}

/// A field's text as a message quotes it: at most 40 characters (a file may hold anything).
fn clip(text: &str) -> String {
    match text.char_indices().nth(40) {
        Some((i, _)) => format!("{}...", &text[..i]),
        None => text.to_string(),
    }
}

/// One CSV row as serde reads it, by the header's names: the schema of `sweep::csv_row`.
#[derive(Deserialize)]
#[allow(non_snake_case)]
struct Row {
    cell: usize,
    propulsion: f64,
    bending: f64,
    lateral_force: f64,
    lateral_shift: f64,
    axial_shift: f64,
    intensity: f64,
    s: Option<f64>,
    stable: bool,
    /// Read as text and then as a name, so that an unknown one is named in the message.
    failure: Option<String>,
    failure_time: Option<f64>,
    speed: Option<f64>,
    straight_speed: Option<f64>,
    curvature: Option<f64>,
    curvature_spread: Option<f64>,
    stride_frequency: Option<f64>,
    duty_LF: Option<f64>,
    duty_RF: Option<f64>,
    duty_LH: Option<f64>,
    duty_RH: Option<f64>,
    duty_ratio_fore: Option<f64>,
    duty_ratio_hind: Option<f64>,
    stride_frequency_LF: Option<f64>,
    stride_frequency_RF: Option<f64>,
    stride_frequency_LH: Option<f64>,
    stride_frequency_RH: Option<f64>,
    strides_LF: usize,
    strides_RF: usize,
    strides_LH: usize,
    strides_RH: usize,
    gait_locked: bool,
    straight_curvature: Option<f64>,
    straight_baseline: bool,
    steady: bool,
}

/// The names of the failures, as the CSV writes them.
const FAILURE_FORM: &str = "empty or a failure name (support_lost, total_load_lost, com_too_low, degenerate_support, non_finite)";

impl Row {
    fn result(self) -> Result<CellResult, String> {
        let failure = match &self.failure {
            None => None,
            Some(name) => Some(
                serde_json::from_value::<FailureReason>(serde_json::Value::String(name.clone()))
                    .map_err(|_| format!("invalid failure = '{}': valid range is {FAILURE_FORM}", clip(name)))?,
            ),
        };
        let controls = Controls {
            propulsion: self.propulsion,
            bending: self.bending,
            lateral_force: self.lateral_force,
            lateral_shift: self.lateral_shift,
            axial_shift: self.axial_shift,
        };
        Ok(CellResult {
            cell: Cell { index: self.cell, controls, intensity: self.intensity, s: self.s },
            stable: self.stable,
            failure,
            failure_time: self.failure_time,
            speed: self.speed,
            straight_speed: self.straight_speed,
            straight_curvature: self.straight_curvature,
            straight_baseline: self.straight_baseline,
            curvature: self.curvature,
            curvature_spread: self.curvature_spread,
            stride_frequency: self.stride_frequency,
            stride_frequencies: [self.stride_frequency_LF, self.stride_frequency_RF, self.stride_frequency_LH, self.stride_frequency_RH],
            strides: [self.strides_LF, self.strides_RF, self.strides_LH, self.strides_RH],
            gait_locked: self.gait_locked,
            steady: self.steady,
            duty_factors: [self.duty_LF, self.duty_RF, self.duty_LH, self.duty_RH],
            duty_ratio_fore: self.duty_ratio_fore,
            duty_ratio_hind: self.duty_ratio_hind,
        })
    }
}

/// What a column of the CSV holds, for readers that type them (Python's numpy columns).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnKind {
    /// A whole number, never empty (`cell`, `strides_*`).
    Integer,
    /// A number, empty when not measured.
    Number,
    /// `true` or `false`.
    Boolean,
    /// A name, empty when there is none (`failure`).
    Text,
}

/// The kind of each column of `CSV_HEADER`, in order (`Row`'s types).
pub fn column_kind(name: &str) -> ColumnKind {
    match name {
        "cell" | "strides_LF" | "strides_RF" | "strides_LH" | "strides_RH" => ColumnKind::Integer,
        "stable" | "gait_locked" | "straight_baseline" | "steady" => ColumnKind::Boolean,
        "failure" => ColumnKind::Text,
        _ => ColumnKind::Number,
    }
}

/// Every number of a result by its CSV column name, for the finiteness check.
fn numbers(r: &CellResult) -> Vec<(&'static str, Option<f64>)> {
    let c = &r.cell.controls;
    let mut v = vec![
        ("propulsion", Some(c.propulsion)),
        ("bending", Some(c.bending)),
        ("lateral_force", Some(c.lateral_force)),
        ("lateral_shift", Some(c.lateral_shift)),
        ("axial_shift", Some(c.axial_shift)),
        ("intensity", Some(r.cell.intensity)),
        ("s", r.cell.s),
        ("failure_time", r.failure_time),
        ("speed", r.speed),
        ("straight_speed", r.straight_speed),
        ("curvature", r.curvature),
        ("curvature_spread", r.curvature_spread),
        ("stride_frequency", r.stride_frequency),
        ("duty_ratio_fore", r.duty_ratio_fore),
        ("duty_ratio_hind", r.duty_ratio_hind),
        ("straight_curvature", r.straight_curvature),
    ];
    v.extend(["duty_LF", "duty_RF", "duty_LH", "duty_RH"].into_iter().zip(r.duty_factors));
    v.extend(["stride_frequency_LF", "stride_frequency_RF", "stride_frequency_LH", "stride_frequency_RH"].into_iter().zip(r.stride_frequencies));
    v
}

/// The checks every row passes whatever its format: finite numbers, a verdict consistent with
/// its failure, and the cell the sweep has at its index.
fn check_result(r: &CellResult, cells: &[Cell]) -> Result<(), String> {
    if let Some((name, x)) = numbers(r).into_iter().find_map(|(n, x)| x.filter(|x| !x.is_finite()).map(|x| (n, x))) {
        return Err(format!("invalid {name} = {x}: valid range is a finite number"));
    }
    if r.stable != r.failure.is_none() || r.failure.is_some() != r.failure_time.is_some() {
        let failure = r.failure.map_or("", sweep::failure_name);
        return Err(format!(
            "stable = {} with failure = '{failure}' and failure_time = '{}': a stable cell has neither, a fallen one both",
            r.stable,
            r.failure_time.map_or(String::new(), |t| t.to_string())
        ));
    }
    if r.steady && !(r.stable && r.gait_locked && r.straight_baseline && r.curvature.is_some()) {
        return Err("steady = true for a cell that is not stable, gait-locked and measured from a straight baseline".into());
    }
    let Some(expected) = cells.get(r.cell.index) else {
        return Err(format!("cell {} is not in the sweep (cells 0 to {})", r.cell.index, cells.len().saturating_sub(1)));
    };
    if &r.cell != expected {
        let (g, e) = (&r.cell, expected);
        let fields = [
            ("propulsion", g.controls.propulsion, e.controls.propulsion),
            ("bending", g.controls.bending, e.controls.bending),
            ("lateral_force", g.controls.lateral_force, e.controls.lateral_force),
            ("lateral_shift", g.controls.lateral_shift, e.controls.lateral_shift),
            ("axial_shift", g.controls.axial_shift, e.controls.axial_shift),
            ("intensity", g.intensity, e.intensity),
            ("s", g.s.unwrap_or(f64::NAN), e.s.unwrap_or(f64::NAN)),
        ];
        let (name, got, want) = fields.into_iter().find(|(_, a, b)| a.to_bits() != b.to_bits()).unwrap_or(("s", f64::NAN, f64::NAN));
        return Err(format!("cell {} has {name} = {got}, off the sweep's grid, whose cell {} has {name} = {want}", g.index, e.index));
    }
    Ok(())
}

/// A sweep file as read and checked: its identity, the sweep it names, its results in file
/// order.
pub struct SweepFile {
    pub identity: Identity,
    pub spec: SweepSpec,
    pub results: Vec<CellResult>,
}

/// The text of a file with a byte-order mark and CRLF line ends (which pandas reads) taken off.
fn plain(text: &str) -> std::borrow::Cow<'_, str> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    if text.contains("\r\n") {
        std::borrow::Cow::Owned(text.replace("\r\n", "\n"))
    } else {
        std::borrow::Cow::Borrowed(text)
    }
}

fn identity_checked(name: &str, id: Identity) -> Result<(Identity, SweepSpec), String> {
    if id.version != env!("CARGO_PKG_VERSION") {
        return Err(format!("{name}: written by quadturn {}, this is {}: read it with that version", id.version, env!("CARGO_PKG_VERSION")));
    }
    if id.shard().is_none() {
        return Err(format!("{name}: invalid shard = '{}': valid range is K/N with 1 <= K <= N", id.shard));
    }
    let spec = id.sweep().map_err(|e| format!("{name}: {e}"))?;
    if spec.cells().len() != id.cells {
        return Err(format!("{name}: cells={} where its grid has {}", id.cells, spec.cells().len()));
    }
    Ok((id, spec))
}

fn read_csv(name: &str, text: &str) -> Result<SweepFile, String> {
    let (first, body) = text.split_once('\n').unwrap_or((text, ""));
    let id = Identity::parse_csv_line(first).ok_or_else(|| {
        format!("{name}: not a sweep file of this version (its first line is not a '# {MAGIC} ...' identity line); write it again with `quadturn sweep`")
    })?;
    let (id, spec) = identity_checked(name, id)?;
    let (header, rows) = body.split_once('\n').unwrap_or((body, ""));
    if header != CSV_HEADER {
        let got = header.split(',').count();
        return Err(format!(
            "{name}: its header differs from this version's sweep columns ({got} columns where there are {}{})",
            CSV_HEADER.split(',').count(),
            header.split(',').zip(CSV_HEADER.split(',')).find(|(a, b)| a != b).map_or(String::new(), |(a, b)| format!("; '{a}' where '{b}' belongs"))
        ));
    }
    if !rows.is_empty() && !rows.ends_with('\n') {
        return Err(format!("{name}: truncated (the last row has no line end)"));
    }
    let columns: Vec<&str> = CSV_HEADER.split(',').collect();
    let headers = csv::StringRecord::from(columns.clone());
    let mut reader = csv::ReaderBuilder::new().has_headers(false).flexible(true).from_reader(rows.as_bytes());
    let cells = spec.cells();
    let mut results = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let line = k + 3;
        let record = record.map_err(|e| format!("{name}: line {line}: {e}"))?;
        if record.len() != columns.len() {
            return Err(format!("{name}: line {line} has {} fields, not {}: truncated or not a sweep row", record.len(), columns.len()));
        }
        let row: Row = record.deserialize(Some(&headers)).map_err(|e| {
            let field = match e.kind() {
                csv::ErrorKind::Deserialize { err, .. } => err.field().map(|f| f as usize),
                _ => None,
            };
            let column = field.and_then(|f| columns.get(f)).copied().unwrap_or("?");
            let value = field.and_then(|f| record.get(f)).unwrap_or_default();
            let form = match column_kind(column) {
                ColumnKind::Integer => "a whole number",
                ColumnKind::Number => "a number or empty",
                ColumnKind::Boolean => "true or false",
                ColumnKind::Text => FAILURE_FORM,
            };
            format!("{name}: line {line}: invalid {column} = '{}': valid range is {form}", clip(value))
        })?;
        let r = row.result().map_err(|e| format!("{name}: line {line}: {e}"))?;
        check_result(&r, &cells).map_err(|e| format!("{name}: line {line}: {e}"))?;
        results.push(r);
    }
    Ok(SweepFile { identity: id, spec, results })
}

/// The first place two JSON values differ, as a path (`cells[3].cell.s`), for messages.
fn difference(path: &str, got: &serde_json::Value, want: &serde_json::Value) -> String {
    use serde_json::Value::Object;
    match (got, want) {
        (Object(g), Object(w)) => {
            if let Some(k) = g.keys().find(|k| !w.contains_key(*k)) {
                return format!("an unknown field '{k}' in {path}");
            }
            if let Some(k) = w.keys().find(|k| !g.contains_key(*k)) {
                return format!("no field '{k}' in {path}");
            }
            g.iter().find(|(k, v)| Some(*v) != w.get(*k)).map_or(path.to_string(), |(k, v)| difference(&format!("{path}.{k}"), v, &w[k]))
        }
        _ => format!("{path} = {got} where quadturn writes {want}"),
    }
}

fn read_json(name: &str, text: &str) -> Result<SweepFile, String> {
    let bad = |e: String| format!("{name}: not a sweep JSON file of this version ({e})");
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
    let serde_json::Value::Object(mut file) = value else { return Err(bad("not an object".into())) };
    if let Some(k) = file.keys().find(|k| *k != "sweep" && *k != "cells") {
        return Err(bad(format!("an unknown field '{k}'")));
    }
    let id: Identity = serde_json::from_value(file.remove("sweep").ok_or_else(|| bad("no field 'sweep'".into()))?).map_err(|e| bad(format!("sweep: {e}")))?;
    let (id, spec) = identity_checked(name, id)?;
    let Some(serde_json::Value::Array(values)) = file.remove("cells") else { return Err(bad("no array 'cells'".into())) };
    let cells = spec.cells();
    let mut results = Vec::with_capacity(values.len());
    for (k, v) in values.into_iter().enumerate() {
        let r: CellResult = serde_json::from_value(v.clone()).map_err(|e| format!("{name}: cells[{k}]: {e}"))?;
        let written = serde_json::to_value(&r).unwrap_or_default();
        if written != v {
            return Err(format!("{name}: {}", difference(&format!("cells[{k}]"), &v, &written)));
        }
        check_result(&r, &cells).map_err(|e| format!("{name}: cells[{k}]: {e}"))?;
        results.push(r);
    }
    Ok(SweepFile { identity: id, spec, results })
}

/// Read a sweep file (CSV, or JSON if it starts with `{`), checking every row, its count and its
/// digest against the identity; any shard.
pub fn read(name: &str, text: &str) -> Result<SweepFile, String> {
    let text = plain(text);
    if text.trim().is_empty() {
        return Err(format!("{name}: empty ({} bytes): not a sweep file", text.len()));
    }
    let f = if looks_json(&text) { read_json(name, &text)? } else { read_csv(name, &text)? };
    if f.results.len() != f.identity.rows {
        return Err(format!("{name}: truncated: {} rows where its identity line says {}", f.results.len(), f.identity.rows));
    }
    let rows: Vec<String> = f.results.iter().map(csv_row).collect();
    let got = digest(rows.iter().map(String::as_str));
    if f.identity.digest.as_deref() != Some(got.as_str()) {
        return Err(format!(
            "{name}: its rows are not the ones it was written with (digest {got} where its identity says {}): edited or corrupted; run its shard again",
            f.identity.digest.as_deref().unwrap_or("none")
        ));
    }
    Ok(f)
}

fn looks_json(text: &str) -> bool {
    text.trim_start().starts_with('{') || text.trim_start().starts_with('[')
}

/// The results of a whole sweep file (`render` with `json`): a file that holds only a shard is
/// refused with a message naming it.
pub fn read_json_results(name: &str, text: &str) -> Result<(Identity, Vec<CellResult>), String> {
    let f = read(name, text)?;
    if f.identity.shard != "1/1" || f.results.len() != f.identity.cells {
        return Err(format!(
            "{name}: holds shard {} ({} of {} cells), not the whole sweep: merge its shards first",
            f.identity.shard,
            f.results.len(),
            f.identity.cells
        ));
    }
    Ok((f.identity, f.results))
}

/// Put shards back together: `files` as (name, text), all CSV or all JSON (`json`). Refuses, with
/// a message naming the file and what is wrong, a file that is not a sweep file of this version,
/// a truncated one, a row that does not read or is off the sweep's grid, an edited one (its
/// digest), shards of different sweeps or versions, a shard given twice, a missing one, and any
/// cell missing or repeated. The result is byte for byte the unsharded file.
pub fn merge(files: &[(String, String)], json: bool) -> Result<String, String> {
    let kind = if json { "JSON" } else { "CSV" };
    let mut shards = Vec::new();
    for (name, text) in files {
        let body = plain(text);
        if !body.trim().is_empty() && looks_json(&body) != json {
            return Err(format!(
                "{name}: a {} file among {kind} files: merge shards of one format into a file of that format",
                if json { "CSV" } else { "JSON" }
            ));
        }
        shards.push((name.as_str(), read(name, text)?));
    }
    let Some((first_name, first)) = shards.first() else { return Err("no shard files".into()) };
    let (spec_id, cells) = (first.identity.spec.clone(), first.identity.cells);
    let Some((_, n)) = first.identity.shard() else { return Err(format!("{first_name}: invalid shard = '{}'", first.identity.shard)) };
    let mut seen: Vec<Option<&str>> = vec![None; n];
    for (name, s) in &shards {
        if s.identity.spec != spec_id || s.identity.cells != cells {
            return Err(format!(
                "{name}: a shard of another sweep (spec {}, {} cells) than {first_name} (spec {spec_id}, {cells} cells)",
                s.identity.spec, s.identity.cells
            ));
        }
        let Some((k, m)) = s.identity.shard() else { return Err(format!("{name}: invalid shard = '{}'", s.identity.shard)) };
        if m != n {
            return Err(format!("{name}: shard {k}/{m} among shards of {n} ({first_name})"));
        }
        if let Some(other) = seen[k - 1].replace(name) {
            return Err(format!("{name}: shard {k}/{n} given twice ({other} and {name})"));
        }
        let expected = (0..cells).filter(|&i| in_shard(i, Some((k, n)))).count();
        if s.results.len() != expected {
            return Err(format!("{name}: {} rows where shard {k}/{n} of {cells} cells has {expected}", s.results.len()));
        }
        if let Some(r) = s.results.iter().find(|r| !in_shard(r.cell.index, Some((k, n)))) {
            return Err(format!("{name}: cell {} does not belong to shard {k}/{n}", r.cell.index));
        }
    }
    let missing: Vec<String> = seen.iter().enumerate().filter(|(_, s)| s.is_none()).map(|(k, _)| format!("{}/{n}", k + 1)).collect();
    if !missing.is_empty() {
        return Err(format!(
            "missing shard{} {} of the sweep {spec_id} ({} given)",
            if missing.len() > 1 { "s" } else { "" },
            missing.join(", "),
            shards.len()
        ));
    }
    let spec = first.spec.clone();
    let mut results: Vec<CellResult> = shards.into_iter().flat_map(|(_, s)| s.results).collect();
    results.sort_by_key(|r| r.cell.index);
    if let Some(w) = results.windows(2).find(|w| w[0].cell.index == w[1].cell.index) {
        return Err(format!("cell {} appears twice", w[0].cell.index));
    }
    Ok(render(&spec, None, &results, json))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> SweepSpec {
        SweepSpec {
            kind: Kind::Pair(Strategy::Bending, Strategy::LateralForce),
            propulsion: vec![300.0, 600.0],
            intensity: vec![0.0, 0.5, 1.0],
            s: vec![0.25, 0.75],
            axial_shift: vec![0.4, 1.0],
            base: Params::default(),
            strides: Strides::default(),
        }
    }

    #[test]
    fn the_grid_in_words_gives_the_sweep_and_its_fingerprint_back() {
        let mut base = Params::default();
        base.body.mass = 300.0;
        base.numerics.dt = 0.001;
        base.variant.bending_frame = crate::model::params::bending_frame::SEGMENT;
        let odd = SweepSpec { propulsion: vec![10.0, 50.0, 100.0], base, ..spec() };
        let long = SweepSpec { strides: Strides { settle: 40.0, ..Strides::default() }, ..spec() };
        assert!(grid_text(&long).ends_with(" strides=8,6,40,8"), "{}", grid_text(&long));
        for s in [spec(), odd, long] {
            let text = grid_text(&s);
            assert_eq!(parse_grid(&text).unwrap(), s, "{text}");
            assert_eq!(fingerprint(&parse_grid(&text).unwrap()), fingerprint(&s));
        }
        let odd = SweepSpec { propulsion: vec![10.0, 50.0, 100.0], base, ..spec() };
        assert_eq!(
            grid_text(&odd),
            "kind=bending+lateral-force propulsion=10,50,100 intensity=0:1:3 s=0.25,0.75 axial-shift=0.4,1 base=mass:300,dt:0.001,bending-frame:1"
        );
    }

    #[test]
    fn axes_read_as_ranges_single_values_or_lists() {
        assert_eq!(parse_axis("p", "10:30:3").unwrap(), vec![10.0, 20.0, 30.0]);
        assert_eq!(parse_axis("p", "10,50,100").unwrap(), vec![10.0, 50.0, 100.0]);
        assert_eq!(parse_axis("p", "5").unwrap(), vec![5.0]);
        for bad in ["", "1,,2", "1,nan", "100:200:1", "a"] {
            assert_eq!(parse_axis("propulsion", bad).unwrap_err().to_string(), format!("invalid propulsion = '{bad}': valid range is {GRID_FORM}"));
        }
        for v in [vec![1.0], vec![0.0, 0.5, 1.0], vec![10.0, 50.0, 100.0], vec![0.1, 0.2, 0.30000000000000004]] {
            assert_eq!(parse_axis("x", &axis_text(&v)).unwrap(), v);
        }
    }

    #[test]
    fn the_schema_types_every_column() {
        let kinds: Vec<ColumnKind> = CSV_HEADER.split(',').map(column_kind).collect();
        assert_eq!(kinds.iter().filter(|k| **k == ColumnKind::Integer).count(), 5);
        assert_eq!(kinds.iter().filter(|k| **k == ColumnKind::Boolean).count(), 4);
        assert_eq!(kinds.iter().filter(|k| **k == ColumnKind::Text).count(), 1);
        // Every Number column is a number the finiteness check sees.
        let r = Row::sample().result().unwrap();
        let named: Vec<&str> = numbers(&r).iter().map(|(n, _)| *n).collect();
        for (c, k) in CSV_HEADER.split(',').zip(&kinds) {
            assert_eq!(*k == ColumnKind::Number, named.contains(&c), "{c}");
        }
    }

    impl Row {
        fn sample() -> Row {
            let line = "0,300,0,0,0,0.4,0,,true,,,1,2,3,4,5,0.1,0.2,0.3,0.4,1,1,5,5,5,5,3,3,3,3,true,0,true,true";
            let mut reader = csv::ReaderBuilder::new().has_headers(false).from_reader(line.as_bytes());
            let record = reader.records().next().unwrap().unwrap();
            record.deserialize(Some(&csv::StringRecord::from(CSV_HEADER.split(',').collect::<Vec<_>>()))).unwrap()
        }
    }
}
