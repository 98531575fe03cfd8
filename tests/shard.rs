//! The tier split into shards (`restitution run … --shard I/N`) and folded back
//! (`restitution cache merge`) gives the same store and the same verdicts as one unsharded run,
//! wall-clock fields aside; merging twice changes nothing, and a run that differs under the same
//! key stops the merge, named.

use restitution::harness::shard::same_run;
use restitution::harness::store;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Two cheap quick cases with their own namespaces (≈ 1.5 s of CPU together).
const CASES: [&str; 2] = ["fig6_02", "fig4_03"];

fn restitution(args: &[&str], cache: &Path) -> std::process::Output {
    let out = Command::new(env!("CARGO_BIN_EXE_restitution"))
        .args(args)
        .arg("--cache")
        .arg(cache)
        .output()
        .expect("run restitution");
    assert!(out.status.success(), "{args:?}: {}", String::from_utf8_lossy(&out.stderr));
    out
}

/// `restitution cache merge DIRS --into INTO`.
fn merge(dirs: &[&Path], into: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_restitution"))
        .args(["cache", "merge"])
        .args(dirs)
        .arg("--into")
        .arg(into)
        .output()
        .expect("run restitution cache merge")
}

/// Every valid record under `dir`, by (store file relative to `dir`, seed, label).
fn records(dir: &Path) -> BTreeMap<(PathBuf, u64, String), restitution::harness::RunRecord> {
    let mut out = BTreeMap::new();
    for f in store::files(dir) {
        let rel = f.strip_prefix(dir).unwrap().to_path_buf();
        for ((seed, label), r) in store::parse(&std::fs::read(&f).unwrap()).runs {
            out.insert((rel.clone(), seed, label), (*r).clone());
        }
    }
    out
}

/// The `run --json` summary with its wall-clock fields removed.
fn verdicts(cache: &Path, json: &Path) -> serde_json::Value {
    let mut args = vec!["run"];
    args.extend(CASES);
    args.extend(["--quick", "--threads", "1", "--json", json.to_str().unwrap()]);
    restitution(&args, cache);
    let mut v: serde_json::Value = serde_json::from_slice(&std::fs::read(json).unwrap()).unwrap();
    for case in v.as_array_mut().unwrap() {
        let o = case.as_object_mut().unwrap();
        o.retain(|k, _| !k.ends_with("_s") && k != "cached_runs");
    }
    v
}

#[test]
fn two_shards_merged_equal_one_run() {
    let root = std::env::temp_dir().join(format!("restitution-shard-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let (a, b, merged, single) = (root.join("a"), root.join("b"), root.join("merged"), root.join("single"));
    for (i, dir) in [(1, &a), (2, &b)] {
        let shard = format!("{i}/2");
        let mut args = vec!["run"];
        args.extend(CASES);
        args.extend(["--quick", "--threads", "1", "--shard", &shard]);
        restitution(&args, dir);
    }
    let (ra, rb) = (records(&a), records(&b));
    assert!(!ra.is_empty() && !rb.is_empty(), "both shards hold runs");
    assert!(ra.keys().all(|k| !rb.contains_key(k)), "no run in both shards");
    let m = merge(&[&a, &b], &merged);
    assert!(m.status.success(), "{}", String::from_utf8_lossy(&m.stderr));
    // One unsharded run.
    let mut args = vec!["run"];
    args.extend(CASES);
    args.extend(["--quick", "--threads", "1"]);
    restitution(&args, &single);
    let (rm, rs) = (records(&merged), records(&single));
    assert_eq!(rm.keys().collect::<Vec<_>>(), rs.keys().collect::<Vec<_>>(), "the same runs");
    for (k, r) in &rm {
        assert!(same_run(r, &rs[k]), "{k:?} differs between the merged shards and the single run");
    }
    // The same verdicts from both stores (everything cached now).
    assert_eq!(verdicts(&merged, &root.join("m.json")), verdicts(&single, &root.join("s.json")));
    // Merging again changes nothing.
    let before = std::fs::read(store::files(&merged)[0].clone()).unwrap();
    let again = merge(&[&a, &b], &merged);
    assert!(again.status.success());
    assert!(
        String::from_utf8_lossy(&again.stdout).contains("0 run(s) added"),
        "{}",
        String::from_utf8_lossy(&again.stdout)
    );
    assert_eq!(std::fs::read(store::files(&merged)[0].clone()).unwrap(), before);
    // A shard whose run differs under the same key is refused, naming the run.
    let f = store::files(&a)[0].clone();
    let loaded = store::parse(&std::fs::read(&f).unwrap());
    let mut rec = (*loaded.runs.values().next().unwrap().clone()).clone();
    let label = rec.label.clone();
    if let Some(o) = &mut rec.observables {
        let first = o.keys().find(|k| !k.ends_with("_s")).cloned().expect("an observable");
        *o.get_mut(&first).unwrap() += 1.0;
    } else {
        rec.error = Some("changed".into());
    }
    std::fs::write(&f, store::line_of(&rec) + "\n").unwrap();
    let bad = merge(&[&a], &merged);
    assert!(!bad.status.success(), "a conflicting run must stop the merge");
    assert!(String::from_utf8_lossy(&bad.stderr).contains(&label), "{}", String::from_utf8_lossy(&bad.stderr));
    let _ = std::fs::remove_dir_all(&root);
}
