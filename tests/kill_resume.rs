//! A `restitution run` killed with SIGKILL mid-way leaves whole store lines (at most a torn last
//! line, which the rerun drops), and the rerun resumes: it takes every run the killed process
//! finished from the store, unchanged, computes only the rest, and leaves no temporary file.

use restitution::harness::store;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A quick case of 39 short runs (≈ 0.3 s each on one core).
const CASE: &str = "wp_resolution";
/// Kill once this many runs are stored.
const KILL_AFTER: usize = 4;

/// Every file under `dir`.
fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let p = entry.path();
        if p.is_dir() {
            files(&p, out);
        } else {
            out.push(p);
        }
    }
}

/// Temporary files of `write_atomic` (`.name.pid.tmp`).
fn is_temporary(p: &Path) -> bool {
    p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with('.') && n.ends_with(".tmp"))
}

/// The case's store file.
fn store_file(cache: &Path) -> PathBuf {
    cache.join(CASE).join("quick.jsonl")
}

/// The stored lines by run label (the line's text), and the parse of the whole file.
fn stored(cache: &Path) -> (BTreeMap<String, String>, store::Loaded) {
    let bytes = std::fs::read(store_file(cache)).unwrap_or_default();
    let loaded = store::parse(&bytes);
    let lines = loaded.runs.values().map(|r| (r.label.clone(), store::line_of(r))).collect();
    (lines, loaded)
}

fn command(cache: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_restitution"));
    c.args(["run", CASE, "--quick", "--threads", "1", "--cache"])
        .arg(cache)
        .stdout(Stdio::null())
        .stderr(Stdio::null());
    c
}

#[test]
fn killed_run_leaves_whole_lines_and_resumes() {
    let root = std::env::temp_dir().join(format!("restitution-kill-{}", std::process::id()));
    let cache = root.join("cache");
    let mut child = command(&cache).spawn().expect("spawn restitution run");
    let start = Instant::now();
    while stored(&cache).0.len() < KILL_AFTER {
        assert!(start.elapsed() < Duration::from_secs(120), "no {KILL_AFTER} stored runs after 120 s");
        assert!(child.try_wait().unwrap().is_none(), "the run ended before it could be killed");
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().expect("SIGKILL");
    child.wait().unwrap();

    // Every line is whole but at most a torn last one.
    let (before, loaded) = stored(&cache);
    assert!(before.len() >= KILL_AFTER);
    match loaded.damaged.as_slice() {
        [] => {}
        [(_, _, _)] => assert!(loaded.torn_tail, "a damaged line that is not a torn tail: {:?}", loaded.damaged),
        more => panic!("more than one damaged line: {more:?}"),
    }

    let json = root.join("summary.json");
    let status = command(&cache).arg("--json").arg(&json).status().expect("rerun");
    assert!(status.success(), "the rerun failed: {status}");
    let summary: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let (total, cached) = (summary["total_runs"].as_u64().unwrap(), summary["cached_runs"].as_u64().unwrap());
    assert!(
        cached as usize >= before.len() && cached < total,
        "{cached} of {total} cached, {} stored before",
        before.len()
    );
    // The finished runs were not redone: their lines are the same.
    let (after, loaded) = stored(&cache);
    for (label, line) in &before {
        assert_eq!(after.get(label), Some(line), "{label} was rewritten");
    }
    assert_eq!(after.len() as u64, total, "one valid line per run after the rerun");
    assert!(loaded.damaged.len() <= 1 && !loaded.torn_tail, "the torn line was ended: {:?}", loaded.damaged);
    let mut left = Vec::new();
    files(&cache, &mut left);
    let temporaries: Vec<&PathBuf> = left.iter().filter(|p| is_temporary(p)).collect();
    assert!(temporaries.is_empty(), "temporaries left: {temporaries:?}");
    let _ = std::fs::remove_dir_all(&root);
}
