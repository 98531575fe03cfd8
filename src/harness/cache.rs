//! The result cache: every run's result is kept, so an interrupted sweep resumes from the runs
//! already done, and `restitution report` reruns only what changed.
//!
//! Layout (under the cache root, `results/` by default; committed, because it holds the
//! runs behind the committed REPORT.md):
//!
//! ```text
//! results/<id>/<fidelity>.jsonl                  the runs, one checksummed line each (`store`)
//! results/<id>/<fidelity>/case.json              the last execution of the case (verdicts, fits, series)
//! ```
//!
//! `<id>` is the case id, or `pool/<name>` for the runs a pool of cases shares. A stored run is
//! used only if its `key` matches: FNV-1a 64 of the simulator hash ([`super::SIM_HASH`],
//! everything under `src/` that can change a run: see `build.rs`), the case id, the fidelity, the
//! base seed and the run's job as JSON (scene, integrator, Δt, sizes, speeds). A stale or damaged
//! run is computed again and its new line appended (`store`, module docs). `case.json` is
//! written through a temporary file and a rename, so an interrupted write leaves no half-written
//! file, and is left untouched when nothing but its wall-clock fields would change.

use super::{Arrays, CaseResult, Fidelity, HarnessError, Observables, RunConfig, RunResult, RunSpec};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Instant;

/// What the store keeps of one run (a line of `results/<id>/<fidelity>.jsonl`, `store`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunRecord {
    /// The cache key (hex).
    pub key: String,
    /// Simulator hash at the time of the run.
    pub sim_hash: String,
    /// Case id.
    pub id: String,
    /// Fidelity.
    pub fidelity: Fidelity,
    /// Base seed.
    pub seed: u64,
    /// Run label.
    pub label: String,
    /// The run's coordinates.
    pub coords: BTreeMap<String, f64>,
    /// Observables, if the run succeeded.
    pub observables: Option<Observables>,
    /// Why it failed, if it did.
    pub error: Option<String>,
    /// The run's arrays (traces, positions), if its job records any.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub arrays: Arrays,
    /// Wall time of the run, s.
    pub wall_s: f64,
}

/// Where run results are kept (or not).
#[derive(Clone, Debug)]
pub struct Cache {
    root: Option<PathBuf>,
    /// Never run a job nor write a file: a miss is a failed run (the full-tier tests).
    read_only: bool,
}

/// The error a read-only cache gives a run it does not hold.
pub const NOT_CACHED: &str = "not in the cache (read-only cache: nothing is run)";

/// FNV-1a 64 of `parts`, separated by NUL bytes, as 16 hex digits.
pub fn fnv_hex(parts: &[&[u8]]) -> String {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for p in parts {
        for b in p.iter().chain(std::iter::once(&0u8)) {
            h ^= u64::from(*b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

/// Writes `text` to `path` atomically (temporary file beside it, then rename), creating
/// the directory.
pub fn write_atomic(path: &Path, text: &str) -> Result<(), HarnessError> {
    let io = |e: std::io::Error| HarnessError::Io { path: path.to_path_buf(), reason: e.to_string() };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&tmp, text).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(e)
    })?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(e)
    })
}

/// Checks that [`write_atomic`] can write `path` (its directory exists or can be made, it
/// is not a directory, a file can be created beside it), without touching `path` itself:
/// a command checks its output path before it spends time computing what goes there.
pub fn check_writable(path: &Path) -> Result<(), HarnessError> {
    let io = |e: std::io::Error| HarnessError::Io { path: path.to_path_buf(), reason: e.to_string() };
    if path.is_dir() {
        return Err(HarnessError::Io { path: path.to_path_buf(), reason: "is a directory".into() });
    }
    if path.file_name().is_none() {
        return Err(HarnessError::Io { path: path.to_path_buf(), reason: "has no file name".into() });
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    let probe = path.with_file_name(format!(".{}.probe.tmp", std::process::id()));
    std::fs::write(&probe, "").map_err(io)?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

impl Cache {
    /// No cache: every run is computed, nothing is written (the tests).
    pub fn none() -> Self {
        Self { root: None, read_only: false }
    }

    /// A cache rooted at `root`.
    pub fn at(root: impl Into<PathBuf>) -> Self {
        Self { root: Some(root.into()), read_only: false }
    }

    /// A cache rooted at `root` that only reads: a run it does not hold comes back as the
    /// error [`NOT_CACHED`] and nothing is run or written.
    pub fn read_only(root: impl Into<PathBuf>) -> Self {
        Self { root: Some(root.into()), read_only: true }
    }

    /// The labels of `specs` not in the cache under namespace `ns` (all of them without a root).
    pub fn missing(&self, ns: &str, cfg: &RunConfig, specs: &[RunSpec]) -> Vec<String> {
        use rayon::prelude::*;
        specs.par_iter().filter(|s| self.lookup(ns, cfg, s).is_none()).map(|s| s.label.clone()).collect()
    }

    /// The root, if any.
    pub fn root(&self) -> Option<&Path> {
        self.root.as_deref()
    }

    /// Removes the temporary files that [`write_atomic`] left behind when a process writing
    /// into this cache was killed (`.name.PID.tmp` whose PID no longer runs); returns how
    /// many. A live process's temporaries are left alone, so two runs may share a cache.
    pub fn sweep_temporaries(&self) -> usize {
        fn walk(dir: &Path, removed: &mut usize) {
            let Ok(entries) = std::fs::read_dir(dir) else { return };
            for entry in entries.flatten() {
                let p = entry.path();
                if p.is_dir() {
                    walk(&p, removed);
                    continue;
                }
                let Some(name) = p.file_name().and_then(|n| n.to_str()) else { continue };
                let Some(stem) = name.strip_prefix('.').and_then(|n| n.strip_suffix(".tmp")) else { continue };
                let Some(pid) = stem.rsplit('.').next().and_then(|x| x.parse::<u32>().ok()) else { continue };
                let alive = pid == std::process::id() || Path::new(&format!("/proc/{pid}")).exists();
                if !alive && std::fs::remove_file(&p).is_ok() {
                    *removed += 1;
                }
            }
        }
        let mut removed = 0;
        if let Some(root) = &self.root {
            if !self.read_only {
                walk(root, &mut removed);
            }
        }
        removed
    }

    /// The key of a run.
    pub fn key(id: &str, cfg: &RunConfig, spec: &RunSpec) -> String {
        Self::key_with(super::SIM_HASH, id, cfg, spec)
    }

    /// The key a run would have under the simulator hash `sim_hash`.
    pub fn key_with(sim_hash: &str, id: &str, cfg: &RunConfig, spec: &RunSpec) -> String {
        let job = serde_json::to_string(&spec.job).expect("jobs serialise");
        let seed = cfg.seed.to_string();
        fnv_hex(&[sim_hash.as_bytes(), id.as_bytes(), cfg.fidelity.name().as_bytes(), seed.as_bytes(), job.as_bytes()])
    }

    /// The store file of namespace `id` at `cfg`'s fidelity (`store::file_name`).
    fn store(&self, id: &str, cfg: &RunConfig) -> Option<std::sync::Arc<super::store::StoreFile>> {
        self.root.as_ref().map(|r| super::store::StoreFile::at(&r.join(id).join(super::store::file_name(cfg.fidelity))))
    }

    /// The cached record of a run if its key matches under [`super::SIM_HASH`] or under one
    /// of the [`super::EQUIVALENT_SIM_HASHES`] (with which it is recorded).
    pub fn lookup(&self, id: &str, cfg: &RunConfig, spec: &RunSpec) -> Option<RunRecord> {
        let rec = self.store(id, cfg)?.get(cfg.seed, &spec.label)?;
        let accepted = std::iter::once(super::SIM_HASH).chain(super::EQUIVALENT_SIM_HASHES.iter().map(|(h, _)| *h));
        let valid = accepted.into_iter().any(|h| h == rec.sim_hash && rec.key == Self::key_with(h, id, cfg, spec));
        valid.then(|| (*rec).clone())
    }

    /// Returns the run from the cache, or runs it (on the calling thread) and stores it.
    /// A failure to write the cache is reported on stderr and does not lose the result.
    pub fn run(&self, id: &str, cfg: &RunConfig, spec: RunSpec) -> RunResult {
        if let Some(rec) = self.lookup(id, cfg, &spec) {
            let result = match (rec.observables, rec.error) {
                (Some(o), None) => Ok(Arc::new(o)),
                (_, Some(e)) => Err(e),
                (None, None) => Err("cached run holds neither observables nor an error".into()),
            };
            return RunResult {
                spec: Arc::new(spec),
                result,
                arrays: Arc::new(rec.arrays),
                wall_s: rec.wall_s,
                cached: true,
            };
        }
        if self.read_only {
            return RunResult {
                spec: Arc::new(spec),
                result: Err(NOT_CACHED.into()),
                arrays: Arc::default(),
                wall_s: 0.0,
                cached: false,
            };
        }
        let start = Instant::now();
        let (result, arrays) = match spec.job.run() {
            Ok((o, a)) => (Ok(o), a),
            Err(e) => (Err(e.to_string()), Arrays::new()),
        };
        let wall_s = start.elapsed().as_secs_f64();
        if let Some(store) = self.store(id, cfg) {
            let rec = RunRecord {
                key: Self::key(id, cfg, &spec),
                sim_hash: super::SIM_HASH.into(),
                id: id.into(),
                fidelity: cfg.fidelity,
                seed: cfg.seed,
                label: spec.label.clone(),
                coords: spec.coords.clone(),
                observables: result.as_ref().ok().cloned(),
                error: result.as_ref().err().cloned(),
                arrays: arrays.clone(),
                wall_s,
            };
            if let Err(e) = store.append(rec) {
                use std::io::Write;
                let _ = writeln!(std::io::stderr(), "warning: result not cached: {e}");
            }
        }
        RunResult {
            spec: Arc::new(spec),
            result: result.map(Arc::new),
            arrays: Arc::new(arrays),
            wall_s,
            cached: false,
        }
    }

    /// As [`Cache::run`], for a pooled case (`ns` = `pool/<name>`): within this process each
    /// distinct run (same key) is looked up or computed once, by whichever case asks first;
    /// a case asking while it is being computed waits for it. So two cases of one pool
    /// running at the same time (the test binary's threads) share the work.
    pub fn run_shared(&self, ns: &str, cfg: &RunConfig, spec: RunSpec) -> RunResult {
        type Slot = Arc<OnceLock<(Result<Arc<Observables>, String>, Arc<Arrays>, f64, bool)>>;
        static MEMO: OnceLock<Mutex<HashMap<String, Slot>>> = OnceLock::new();
        let key = format!(
            "{}:{}",
            self.root.as_deref().map(|p| p.display().to_string()).unwrap_or_default(),
            Self::key(ns, cfg, &spec)
        );
        let slot: Slot = {
            let mut map = MEMO.get_or_init(Default::default).lock().unwrap_or_else(|p| p.into_inner());
            Arc::clone(map.entry(key).or_default())
        };
        let mut first = false;
        let (result, arrays, wall_s, cached) = slot
            .get_or_init(|| {
                first = true;
                let r = self.run(ns, cfg, spec.clone());
                (r.result, r.arrays, r.wall_s, r.cached)
            })
            .clone();
        // A case handed a run another case computed sees it as cached (with its cost, as a
        // run loaded from disk does).
        RunResult { spec: Arc::new(spec), result, arrays, wall_s, cached: cached || !first }
    }

    fn case_path(&self, id: &str, fidelity: Fidelity) -> Option<PathBuf> {
        self.root.as_ref().map(|r| r.join(id).join(fidelity.name()).join("case.json"))
    }

    /// Stores a case's last execution (for `list` and for the report). A stored execution that
    /// differs from `case` only in its wall-clock field (`elapsed_s`) is left as it is, so a
    /// rerun from the cache does not change a tracked file.
    pub fn store_case(&self, case: &CaseResult) -> Result<(), HarnessError> {
        let Some(p) = self.case_path(&case.id, case.fidelity) else { return Ok(()) };
        let text = serde_json::to_string_pretty(case).expect("case results serialise");
        // The text without its `"elapsed_s": …` line (the serialiser's own layout on both sides).
        let masked = |t: &str| -> String {
            t.lines().filter(|l| !l.trim_start().starts_with("\"elapsed_s\":")).collect::<Vec<_>>().join("\n")
        };
        if std::fs::read_to_string(&p).is_ok_and(|old| masked(&old) == masked(&text)) {
            return Ok(());
        }
        write_atomic(&p, &text)
    }

    /// The last stored execution of a case at a fidelity.
    pub fn load_case(&self, id: &str, fidelity: Fidelity) -> Option<CaseResult> {
        self.load_case_checked(id, fidelity).ok().flatten()
    }

    /// As [`Cache::load_case`], telling a case never stored (`Ok(None)`) from one whose
    /// `case.json` cannot be read or parsed (`Err`, with the path and the reason).
    pub fn load_case_checked(&self, id: &str, fidelity: Fidelity) -> Result<Option<CaseResult>, String> {
        let Some(path) = self.case_path(id, fidelity) else { return Ok(None) };
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(format!("{}: {e}", path.display())),
        };
        crate::error::from_json(&text, "case.json").map(Some).map_err(|e| format!("{}: {e}", path.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv_is_fnv() {
        // FNV-1a 64 of "a" is af63dc4c8601ec8c; ours appends a NUL separator.
        assert_eq!(fnv_hex(&[]), "cbf29ce484222325");
        assert_ne!(fnv_hex(&[b"ab", b"c"]), fnv_hex(&[b"a", b"bc"]));
    }

    #[test]
    fn sweep_removes_only_dead_processes_temporaries() {
        let root = std::env::temp_dir().join(format!("restitution-sweep-{}", std::process::id()));
        let dir = root.join("case").join("quick");
        std::fs::create_dir_all(&dir).unwrap();
        // 4 294 967 295 is above any PID Linux hands out (pid_max ≤ 2²²).
        let dead = dir.join(".r1.json.4294967295.tmp");
        let mine = dir.join(format!(".r2.json.{}.tmp", std::process::id()));
        let run = dir.join("r3.json");
        for p in [&dead, &mine, &run] {
            std::fs::write(p, "{").unwrap();
        }
        assert_eq!(Cache::at(&root).sweep_temporaries(), 1);
        assert!(!dead.exists() && mine.exists() && run.exists());
        let _ = std::fs::remove_dir_all(&root);
    }
}
