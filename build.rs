//! Build script: a hash of the simulator's source for the result-cache key, and the
//! toolchain version for the report's provenance footer.
//!
//! The hash covers every `.rs` file under `src/` except the parts that cannot change a
//! simulated run: `src/theory`, `src/fit`, `src/report` and the harness apart from
//! `src/harness/jobs.rs` (a run is cached before any theory, fit or verdict is applied, and
//! reductions are recomputed from the cached observables on every `run`/`report`),
//! `src/main.rs`, `src/bench.rs`, and `src/scene/presets.rs` (a preset only builds a
//! `SceneSpec`, and the whole spec is part of a run's job, hence of its key). Comment lines
//! (trimmed start `//`, so also doc comments) and blank lines are left out, so documenting
//! the simulator does not invalidate the committed full-fidelity runs; so are unit-test modules
//! (a line `#[cfg(test)]` followed by a top-level `mod …{`, up to its closing `}` in column 0,
//! which rustfmt puts there), so that editing a test does not either. FNV-1a 64 over the sorted
//! relative paths and the remaining lines: a change detector, not a security hash.

use std::path::{Path, PathBuf};

const EXCLUDED: [&str; 6] =
    ["src/theory", "src/fit", "src/report", "src/main.rs", "src/bench.rs", "src/scene/presets.rs"];
/// Files of excluded-by-default directories that do produce run results.
const HARNESS_KEPT: [&str; 1] = ["src/harness/jobs.rs"];

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else { return };
    for entry in rd.flatten() {
        let p = entry.path();
        let rel = p.to_string_lossy().replace('\\', "/");
        if EXCLUDED.iter().any(|e| rel == *e || rel.starts_with(&format!("{e}/"))) {
            continue;
        }
        if rel.starts_with("src/harness/") && !HARNESS_KEPT.contains(&rel.as_str()) {
            continue;
        }
        if p.is_dir() {
            collect(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

fn fnv(hash: &mut u64, bytes: &[u8]) {
    for b in bytes {
        *hash ^= u64::from(*b);
        *hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
}

/// The lines of `text` without its top-level unit-test modules: from a line `#[cfg(test)]` whose
/// next line starts a top-level module (`mod name {`, unindented) to the next line that is exactly
/// `}` (rustfmt's closing brace of a top-level item). Anything else is kept.
fn without_test_modules(text: &str) -> impl Iterator<Item = &str> {
    let lines: Vec<&str> = text.lines().collect();
    let mut kept = Vec::with_capacity(lines.len());
    let mut i = 0;
    while i < lines.len() {
        let starts_test_mod = lines[i].trim_end() == "#[cfg(test)]"
            && lines.get(i + 1).is_some_and(|l| l.starts_with("mod ") && l.trim_end().ends_with('{'));
        // Without a closing brace in column 0 (not rustfmt's layout) everything is kept.
        if let Some(end) = starts_test_mod.then(|| lines[i + 2..].iter().position(|l| *l == "}")).flatten() {
            i += 2 + end + 1;
            continue;
        }
        kept.push(lines[i]);
        i += 1;
    }
    kept.into_iter()
}

fn main() {
    println!("cargo:rerun-if-changed=src");
    println!("cargo:rerun-if-changed=build.rs");
    let mut files = Vec::new();
    collect(Path::new("src"), &mut files);
    files.sort();
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for f in &files {
        fnv(&mut h, f.to_string_lossy().replace('\\', "/").as_bytes());
        fnv(&mut h, &[0]);
        let text = std::fs::read_to_string(f).unwrap_or_default();
        for line in without_test_modules(&text).map(str::trim).filter(|l| !l.is_empty() && !l.starts_with("//")) {
            fnv(&mut h, line.as_bytes());
            fnv(&mut h, b"\n");
        }
        fnv(&mut h, &[0]);
    }
    println!("cargo:rustc-env=RESTITUTION_SIM_HASH={h:016x}");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let version = std::process::Command::new(rustc)
        .arg("--version")
        .output()
        .ok()
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|| "unknown rustc".into());
    println!("cargo:rustc-env=RESTITUTION_RUSTC_VERSION={version}");
}
