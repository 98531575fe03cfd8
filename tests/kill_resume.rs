//! A `restitution run` killed with SIGKILL mid-way leaves no half-written file, and the rerun
//! resumes: it takes every run file the killed process finished from the cache, unchanged,
//! computes only the rest, and removes the killed process's temporary files.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A quick case of 39 short runs (≈ 0.3 s each on one core).
const CASE: &str = "wp_resolution";
/// Kill once this many run files exist.
const KILL_AFTER: usize = 4;

/// Every file under `dir`, with its bytes.
fn files(dir: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let p = entry.path();
        if p.is_dir() {
            files(&p, out);
        } else if let Ok(bytes) = std::fs::read(&p) {
            out.insert(p, bytes);
        }
    }
}

/// Temporary files of `write_atomic` (`.name.pid.tmp`): invisible to the cache.
fn is_temporary(p: &Path) -> bool {
    p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with('.') && n.ends_with(".tmp"))
}

fn run_files(cache: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut all = BTreeMap::new();
    files(cache, &mut all);
    all.into_iter().filter(|(p, _)| !is_temporary(p) && p.file_name().is_some_and(|n| n != "case.json")).collect()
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
fn killed_run_leaves_whole_files_and_resumes() {
    let root = std::env::temp_dir().join(format!("restitution-kill-{}", std::process::id()));
    let cache = root.join("cache");
    let mut child = command(&cache).spawn().expect("spawn restitution run");
    let start = Instant::now();
    while run_files(&cache).len() < KILL_AFTER {
        assert!(start.elapsed() < Duration::from_secs(120), "no {KILL_AFTER} run files after 120 s");
        assert!(child.try_wait().unwrap().is_none(), "the run ended before it could be killed");
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().expect("SIGKILL");
    child.wait().unwrap();

    // Every file the cache reads is whole JSON; a temporary left by the kill is the only
    // other kind of file.
    let mut all = BTreeMap::new();
    files(&cache, &mut all);
    for (p, bytes) in &all {
        if !is_temporary(p) {
            assert!(serde_json::from_slice::<serde_json::Value>(bytes).is_ok(), "{} is not whole JSON", p.display());
        }
    }
    let before = run_files(&cache);
    assert!(before.len() >= KILL_AFTER);

    let json = root.join("summary.json");
    let status = command(&cache).arg("--json").arg(&json).status().expect("rerun");
    assert!(status.success(), "the rerun failed: {status}");
    let summary: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let (total, cached) = (summary["total_runs"].as_u64().unwrap(), summary["cached_runs"].as_u64().unwrap());
    assert!(
        cached as usize >= before.len() && cached < total,
        "{cached} of {total} cached, {} files before",
        before.len()
    );
    // The finished runs were not redone: their files are byte for byte the same.
    let after = run_files(&cache);
    for (p, bytes) in &before {
        assert_eq!(after.get(p), Some(bytes), "{} was rewritten", p.display());
    }
    assert_eq!(after.len() as u64, total, "one file per run after the rerun");
    // The killed process's temporaries are swept by the rerun.
    let mut left = BTreeMap::new();
    files(&cache, &mut left);
    let temporaries: Vec<&PathBuf> = left.keys().filter(|p| is_temporary(p)).collect();
    assert!(temporaries.is_empty(), "temporaries left: {temporaries:?}");
    let _ = std::fs::remove_dir_all(&root);
}
