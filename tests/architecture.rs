//! The folder tree is the architecture (docs/ARCHITECTURE.md): this test reads the sources and
//! fails when a lower layer imports a higher one, or when sibling modules import each other in
//! a circle.
#![cfg(not(target_arch = "wasm32"))]

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Top-level modules of the crate, and the ones each may import.
const LAYERS: &[(&str, &[&str])] = &[
    ("output", &[]),
    ("model", &[]),
    ("experiments", &["model", "output"]),
    ("steering", &["model", "output"]),
    ("cli", &["model", "experiments", "steering", "output"]),
    ("wasm", &["model", "experiments", "steering"]),
];

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The module path of a source file: src/model/dynamics/mod.rs -> [model, dynamics].
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).unwrap().with_extension("");
    let mut parts: Vec<String> = rel.iter().map(|s| s.to_string_lossy().into_owned()).collect();
    if parts.last().is_some_and(|l| l == "mod" || l == "lib") {
        parts.pop();
    }
    parts
}

/// Every `crate::a::b...` path in the code (comments skipped), as its segments.
fn crate_paths(text: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    for line in text.lines().map(str::trim_start).filter(|l| !l.starts_with("//")) {
        let mut rest = line;
        while let Some(i) = rest.find("crate::") {
            let tail = &rest[i + "crate::".len()..];
            let segs: Vec<String> = tail
                .split("::")
                .map(|s| s.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect::<String>())
                .take_while(|s| !s.is_empty())
                .collect();
            out.push(segs);
            rest = tail;
        }
    }
    out
}

/// Sibling modules named by `super::x` in a file.
fn super_names(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in text.lines().map(str::trim_start).filter(|l| !l.starts_with("//")) {
        let mut rest = line;
        while let Some(i) = rest.find("super::") {
            let tail = &rest[i + "super::".len()..];
            let name: String = tail.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            if !name.is_empty() {
                out.push(name);
            }
            rest = tail;
        }
    }
    out
}

#[test]
fn lower_layers_never_import_higher_ones_and_siblings_have_no_circles() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let layers: BTreeMap<&str, &[&str]> = LAYERS.iter().copied().collect();
    // Module -> the modules it imports (as full module paths that exist).
    let modules: BTreeSet<Vec<String>> = files.iter().map(|f| module_of(&src, f)).collect();
    let mut edges: BTreeMap<Vec<String>, BTreeSet<Vec<String>>> = BTreeMap::new();
    let mut bad = Vec::new();
    for file in &files {
        let me = module_of(&src, file);
        if me.is_empty() || me[0] == "bin" {
            continue; // lib.rs re-exports; the binary is the CLI's front door
        }
        let text = std::fs::read_to_string(file).unwrap();
        let layer = me[0].as_str();
        let allowed = layers.get(layer).unwrap_or_else(|| panic!("{}: a top-level module missing from LAYERS", file.display()));
        for path in crate_paths(&text) {
            let Some(top) = path.first() else { continue };
            if top != layer && !allowed.contains(&top.as_str()) {
                bad.push(format!("{}: imports crate::{} ({layer} may import {allowed:?})", file.display(), path.join("::")));
            }
            // The longest prefix that is a module is what this file depends on.
            if let Some(target) = (1..=path.len()).rev().map(|n| path[..n].to_vec()).find(|p| modules.contains(p)) {
                edges.entry(me.clone()).or_default().insert(target);
            }
        }
        let parent = if file.ends_with("mod.rs") { me.clone() } else { me[..me.len() - 1].to_vec() };
        let parent = if file.ends_with("mod.rs") { parent[..parent.len().saturating_sub(1)].to_vec() } else { parent };
        for name in super_names(&text) {
            let mut target = parent.clone();
            target.push(name);
            if modules.contains(&target) {
                edges.entry(me.clone()).or_default().insert(target);
            }
        }
    }
    assert!(bad.is_empty(), "layering broken:\n{}", bad.join("\n"));
    // Circles among siblings: a module and its own descendants or ancestors are one unit
    // (a parent declares its children; a child implements its parent's types).
    let related = |a: &[String], b: &[String]| a.starts_with(b) || b.starts_with(a);
    let sibling_edges: BTreeMap<&Vec<String>, Vec<&Vec<String>>> = edges.iter().map(|(a, bs)| (a, bs.iter().filter(|b| !related(a, b)).collect())).collect();
    fn visit<'a>(
        n: &'a Vec<String>,
        g: &BTreeMap<&'a Vec<String>, Vec<&'a Vec<String>>>,
        stack: &mut Vec<&'a Vec<String>>,
        done: &mut BTreeSet<&'a Vec<String>>,
    ) -> Option<String> {
        if let Some(i) = stack.iter().position(|m| *m == n) {
            let cycle: Vec<String> = stack[i..].iter().chain([&n]).map(|m| m.join("::")).collect();
            return Some(cycle.join(" -> "));
        }
        if !done.insert(n) {
            return None;
        }
        stack.push(n);
        for m in g.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, g, stack, done) {
                return Some(c);
            }
        }
        stack.pop();
        None
    }
    let mut done = BTreeSet::new();
    for n in sibling_edges.keys() {
        if let Some(cycle) = visit(n, &sibling_edges, &mut Vec::new(), &mut done) {
            panic!("import circle: {cycle}");
        }
    }
    // The check sees what it should: the CLI's sweep command imports the sweep engine.
    let cli_sweep = vec!["cli".to_string(), "sweep".to_string()];
    assert!(edges[&cli_sweep].contains(&vec!["experiments".to_string(), "sweep".to_string()]));
}
