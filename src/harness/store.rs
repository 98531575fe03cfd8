//! The run store: one line-oriented file per cache namespace and fidelity,
//! `results/<case or pool/name>/<fidelity>.jsonl`, each line one run.
//!
//! **Format.** Every line is a JSON object `{"sum":"<16 hex>","run":{…}}`: `run` is a
//! [`RunRecord`] serialised compactly (one line, no pretty-printing), and `sum` is FNV-1a 64
//! ([`fnv_hex`]) of exactly those bytes. A line is read only when its layout, its checksum and
//! its record parse; so a hand-edited value (`"t_contact": 99`) or a truncated line is detected,
//! named on stderr and ignored, and [`super::Cache::run`] computes that run again. The files are
//! plain JSON Lines (`jq -c .run results/fig2_05/full.jsonl` reads them), diff-friendly (a
//! new run is one added line) and few (one per case and fidelity instead of one per run).
//!
//! **Appending.** A run is appended as one `write` of its whole line to a file opened with
//! `O_APPEND`, under a per-file lock within the process; two processes appending to one file
//! (two `restitution run` sharing a cache) each write whole lines. A later line for the same
//! (seed, label) replaces an earlier one (a rerun after a simulator change). A process killed
//! mid-write leaves at most a torn last line without its newline: the next load drops it with a
//! warning, and the next append first ends it with a newline so that it stays one damaged line.
//!
//! **Compaction** ([`compact`]) rewrites a file with one line per (seed, label), the last valid
//! one, sorted by seed then label, through a temporary file and a rename; `keep` lets
//! `restitution cache gc` drop the runs no current case plans. Compaction must not run while
//! another process appends to the same file (its lines would be lost).
//!
//! **Migration** ([`migrate_legacy`]) folds the earlier layout, one pretty-printed JSON file per
//! run under `<namespace>/<fidelity>/s<seed>/<label>.json`, into the store without rerunning
//! anything: every record is carried over field for field, so every key still matches.

use super::cache::{fnv_hex, write_atomic, RunRecord};
use super::{Fidelity, HarnessError};
use std::collections::{BTreeMap, HashMap};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock, RwLock};

/// The file name of a fidelity's store (`quick.jsonl`, `full.jsonl`).
pub fn file_name(fidelity: Fidelity) -> String {
    format!("{}.jsonl", fidelity.name())
}

/// What a store file held when it was loaded.
#[derive(Clone, Debug, Default)]
pub struct Loaded {
    /// The valid records by (seed, label), the last line of each winning.
    pub runs: HashMap<(u64, String), Arc<RunRecord>>,
    /// Lines that could not be used: `(line number from 1, label if readable, why)`.
    pub damaged: Vec<(usize, Option<String>, String)>,
    /// Whether the file's last byte is not a newline (a torn last line).
    pub torn_tail: bool,
}

const PREFIX: &str = "{\"sum\":\"";
const MIDDLE: &str = "\",\"run\":";

/// The line (without its newline) that stores `rec`.
pub fn line_of(rec: &RunRecord) -> String {
    let body = serde_json::to_string(rec).expect("records serialise");
    format!("{PREFIX}{}{MIDDLE}{body}}}", fnv_hex(&[body.as_bytes()]))
}

/// Reads one line: the record, or why it cannot be used (with the label where the record
/// still parses).
pub fn parse_line(line: &str) -> Result<RunRecord, (Option<String>, String)> {
    let layout = || (None, "not a store line ({\"sum\":…,\"run\":…})".to_string());
    let rest = line.strip_prefix(PREFIX).ok_or_else(layout)?;
    if rest.len() < 16 || !rest.is_char_boundary(16) {
        return Err(layout());
    }
    let (sum, rest) = rest.split_at(16);
    let body = rest.strip_prefix(MIDDLE).and_then(|r| r.strip_suffix('}')).ok_or_else(layout)?;
    let parsed = serde_json::from_str::<RunRecord>(body);
    if fnv_hex(&[body.as_bytes()]) != sum {
        let label = parsed.ok().map(|r| r.label);
        return Err((label, "checksum mismatch: the line was changed after it was written".into()));
    }
    parsed.map_err(|e| (None, format!("record does not parse: {e}")))
}

/// Parses a whole store file's bytes.
pub fn parse(bytes: &[u8]) -> Loaded {
    let mut out = Loaded { torn_tail: bytes.last().is_some_and(|b| *b != b'\n'), ..Default::default() };
    let text = String::from_utf8_lossy(bytes);
    for (i, line) in text.split_terminator('\n').enumerate() {
        if line.is_empty() {
            continue;
        }
        match parse_line(line) {
            Ok(rec) => {
                out.runs.insert((rec.seed, rec.label.clone()), Arc::new(rec));
            }
            Err((label, why)) => out.damaged.push((i + 1, label, why)),
        }
    }
    out
}

/// One store file, loaded once per process and appended to.
#[derive(Debug)]
pub struct StoreFile {
    path: PathBuf,
    runs: RwLock<Option<HashMap<(u64, String), Arc<RunRecord>>>>,
    append: Mutex<()>,
}

impl StoreFile {
    /// The store file at `path`, shared within the process (one index, one append lock).
    pub fn at(path: &Path) -> Arc<StoreFile> {
        static FILES: OnceLock<Mutex<HashMap<PathBuf, Arc<StoreFile>>>> = OnceLock::new();
        let mut map = FILES.get_or_init(Default::default).lock().unwrap_or_else(|p| p.into_inner());
        Arc::clone(map.entry(path.to_path_buf()).or_insert_with(|| {
            Arc::new(StoreFile { path: path.to_path_buf(), runs: RwLock::new(None), append: Mutex::new(()) })
        }))
    }

    /// Loads the file into the index if not yet loaded, warning on stderr about every line it
    /// cannot use (named by file, line and run).
    fn ensure_loaded(&self) {
        if self.runs.read().unwrap_or_else(|p| p.into_inner()).is_some() {
            return;
        }
        let mut slot = self.runs.write().unwrap_or_else(|p| p.into_inner());
        if slot.is_some() {
            return;
        }
        let loaded = match std::fs::read(&self.path) {
            Ok(bytes) => parse(&bytes),
            Err(_) => Loaded::default(),
        };
        report_damage(&self.path, &loaded);
        *slot = Some(loaded.runs);
    }

    /// The record of run `label` at base seed `seed`, if the file holds a valid one.
    pub fn get(&self, seed: u64, label: &str) -> Option<Arc<RunRecord>> {
        self.ensure_loaded();
        self.runs.read().unwrap_or_else(|p| p.into_inner()).as_ref()?.get(&(seed, label.to_string())).cloned()
    }

    /// Appends `rec` as one line (see the module docs) and indexes it.
    pub fn append(&self, rec: RunRecord) -> Result<(), HarnessError> {
        self.ensure_loaded();
        let io = |e: std::io::Error| HarnessError::Io { path: self.path.clone(), reason: e.to_string() };
        let line = line_of(&rec);
        {
            let _guard = self.append.lock().unwrap_or_else(|p| p.into_inner());
            if let Some(dir) = self.path.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir).map_err(io)?;
            }
            let torn = ends_torn(&self.path);
            let mut f = std::fs::OpenOptions::new().create(true).append(true).open(&self.path).map_err(io)?;
            let mut bytes = Vec::with_capacity(line.len() + 2);
            if torn {
                bytes.push(b'\n');
            }
            bytes.extend_from_slice(line.as_bytes());
            bytes.push(b'\n');
            f.write_all(&bytes).map_err(io)?;
        }
        let mut slot = self.runs.write().unwrap_or_else(|p| p.into_inner());
        slot.get_or_insert_with(HashMap::new).insert((rec.seed, rec.label.clone()), Arc::new(rec));
        Ok(())
    }

    /// Forgets the index, so that the next access reads the file again (after a compaction).
    pub fn reload(&self) {
        *self.runs.write().unwrap_or_else(|p| p.into_inner()) = None;
    }
}

/// Whether the file at `path` exists, is not empty, and does not end with a newline.
fn ends_torn(path: &Path) -> bool {
    use std::io::{Read, Seek, SeekFrom};
    let Ok(mut f) = std::fs::File::open(path) else { return false };
    let Ok(len) = f.metadata().map(|m| m.len()) else { return false };
    if len == 0 || f.seek(SeekFrom::Start(len - 1)).is_err() {
        return false;
    }
    let mut b = [0u8; 1];
    f.read_exact(&mut b).is_ok() && b[0] != b'\n'
}

/// Writes the warnings for the lines of `path` that `loaded` could not use.
fn report_damage(path: &Path, loaded: &Loaded) {
    let mut err = std::io::stderr();
    let last = loaded.damaged.last().map(|d| d.0);
    for (line, label, why) in &loaded.damaged {
        let run = label.as_ref().map_or(String::new(), |l| format!(" (run `{l}`)"));
        let what = if loaded.torn_tail && Some(*line) == last {
            "torn last line dropped (a write was interrupted)".to_string()
        } else {
            format!("damaged line ignored: {why}")
        };
        let _ = writeln!(err, "warning: {}:{line}{run}: {what}; a run it held is computed again", path.display());
    }
}

/// Rewrites the store file at `path` canonically: one line per (seed, label), the last valid
/// one, sorted by seed then label, keeping only the records for which `keep` is true; through a
/// temporary file and a rename. Returns (lines kept, valid lines dropped by `keep`, damaged lines
/// dropped).
pub fn compact(path: &Path, keep: impl Fn(&RunRecord) -> bool) -> Result<(usize, usize, usize), HarnessError> {
    let bytes = std::fs::read(path).map_err(|e| HarnessError::Io { path: path.into(), reason: e.to_string() })?;
    let loaded = parse(&bytes);
    report_damage(path, &loaded);
    let sorted: BTreeMap<(u64, String), Arc<RunRecord>> = loaded.runs.into_iter().collect();
    let mut text = String::new();
    let (mut kept, mut dropped) = (0, 0);
    for rec in sorted.values() {
        if keep(rec) {
            text.push_str(&line_of(rec));
            text.push('\n');
            kept += 1;
        } else {
            dropped += 1;
        }
    }
    write_atomic(path, &text)?;
    StoreFile::at(path).reload();
    Ok((kept, dropped, loaded.damaged.len()))
}

/// Every store file under `root` (`**/quick.jsonl`, `**/full.jsonl`), sorted.
pub fn files(root: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else { return };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "jsonl") {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    walk(root, &mut out);
    out.sort();
    out
}

/// What [`migrate_legacy`] did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Migrated {
    /// Run files read and folded into store files.
    pub runs: usize,
    /// Store files written.
    pub files: usize,
    /// Legacy files that could not be read (path, why); left in place.
    pub unreadable: Vec<(PathBuf, String)>,
}

/// Folds the legacy layout under `root` (`<ns>/<fidelity>/s<seed>/<label>.json`, one
/// pretty-printed [`RunRecord`] per file) into `<ns>/<fidelity>.jsonl`, merging with what a
/// store file already holds (a legacy record replaces a store line for the same (seed, label)
/// only if the store has none), writes every touched store file canonically, then removes the
/// legacy files it read and the directories left empty. Nothing is rerun.
pub fn migrate_legacy(root: &Path) -> Result<Migrated, HarnessError> {
    let mut out = Migrated::default();
    // (store path) -> records; the legacy files read, to remove after the write.
    let mut by_store: BTreeMap<PathBuf, Vec<RunRecord>> = BTreeMap::new();
    let mut read: Vec<PathBuf> = Vec::new();
    fn seed_dirs(dir: &Path, out: &mut Vec<(PathBuf, Fidelity)>) {
        let Ok(entries) = std::fs::read_dir(dir) else { return };
        for e in entries.flatten() {
            let p = e.path();
            if !p.is_dir() {
                continue;
            }
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or_default().to_string();
            let parent = p.parent().and_then(|q| q.file_name()).and_then(|n| n.to_str()).unwrap_or_default();
            let fidelity = match parent {
                "quick" => Some(Fidelity::Quick),
                "full" => Some(Fidelity::Full),
                _ => None,
            };
            match (fidelity, name.strip_prefix('s').map(|s| s.parse::<u64>().is_ok())) {
                (Some(f), Some(true)) => out.push((p, f)),
                _ => seed_dirs(&p, out),
            }
        }
    }
    let mut dirs = Vec::new();
    seed_dirs(root, &mut dirs);
    dirs.sort();
    for (dir, fidelity) in &dirs {
        let ns_dir = dir.parent().and_then(Path::parent).expect("<ns>/<fidelity>/s<seed>");
        let store = ns_dir.join(file_name(*fidelity));
        let mut names: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(|e| HarnessError::Io { path: dir.clone(), reason: e.to_string() })?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "json"))
            .collect();
        names.sort();
        for p in names {
            let parsed = std::fs::read_to_string(&p)
                .map_err(|e| e.to_string())
                .and_then(|t| serde_json::from_str::<RunRecord>(&t).map_err(|e| e.to_string()));
            match parsed {
                Ok(rec) => {
                    by_store.entry(store.clone()).or_default().push(rec);
                    read.push(p);
                }
                Err(why) => out.unreadable.push((p, why)),
            }
        }
    }
    for (store, recs) in by_store {
        let existing = std::fs::read(&store).map(|b| parse(&b)).unwrap_or_default();
        let mut all: BTreeMap<(u64, String), Arc<RunRecord>> = existing.runs.into_iter().collect();
        for rec in recs {
            out.runs += 1;
            all.entry((rec.seed, rec.label.clone())).or_insert_with(|| Arc::new(rec));
        }
        let text: String = all.values().map(|r| line_of(r) + "\n").collect();
        write_atomic(&store, &text)?;
        StoreFile::at(&store).reload();
        out.files += 1;
    }
    for p in &read {
        let _ = std::fs::remove_file(p);
    }
    for (dir, _) in dirs.iter().rev() {
        // Only empty directories go: a seed directory, then its fidelity directory.
        let _ = std::fs::remove_dir(dir);
        if let Some(parent) = dir.parent() {
            let _ = std::fs::remove_dir(parent);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rec(label: &str, e: f64) -> RunRecord {
        RunRecord {
            key: "0123456789abcdef".into(),
            sim_hash: "h".into(),
            id: "case".into(),
            fidelity: Fidelity::Quick,
            seed: 1,
            label: label.into(),
            coords: BTreeMap::from([("x".into(), 0.1)]),
            observables: Some(BTreeMap::from([("e".into(), e)])),
            error: None,
            arrays: BTreeMap::new(),
            wall_s: 0.25,
        }
    }

    #[test]
    fn a_line_round_trips_and_an_edit_is_detected() {
        let r = rec("a", 0.7312345678901234);
        let line = line_of(&r);
        assert!(!line.contains('\n'));
        assert_eq!(parse_line(&line).unwrap(), r);
        assert!(serde_json::from_str::<serde_json::Value>(&line).is_ok(), "a line is JSON");
        let edited = line.replace("0.7312345678901234", "0.99");
        let (label, why) = parse_line(&edited).unwrap_err();
        assert_eq!(label.as_deref(), Some("a"));
        assert!(why.contains("checksum"), "{why}");
        let cut = &line[..line.len() - 5];
        assert!(parse_line(cut).is_err());
    }

    #[test]
    fn a_torn_tail_is_dropped_and_later_lines_win() {
        let mut text = line_of(&rec("a", 0.5)) + "\n" + &line_of(&rec("b", 0.6)) + "\n";
        text += &(line_of(&rec("a", 0.55)) + "\n");
        let torn = line_of(&rec("c", 0.8));
        text += &torn[..torn.len() / 2];
        let l = parse(text.as_bytes());
        assert!(l.torn_tail);
        assert_eq!(l.runs.len(), 2);
        assert_eq!(l.runs[&(1, "a".to_string())].observables.as_ref().unwrap()["e"], 0.55);
        assert_eq!(l.damaged.len(), 1);
        assert_eq!(l.damaged[0].0, 4);
    }

    #[test]
    fn appends_after_a_torn_tail_stay_whole_and_compaction_is_canonical() {
        let dir = std::env::temp_dir().join(format!("restitution-store-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("quick.jsonl");
        let torn = line_of(&rec("z", 0.1));
        std::fs::write(&path, line_of(&rec("b", 0.2)) + "\n" + &torn[..20]).unwrap();
        let f = StoreFile::at(&path);
        assert!(f.get(1, "z").is_none());
        f.append(rec("a", 0.3)).unwrap();
        let l = parse(&std::fs::read(&path).unwrap());
        assert_eq!(l.runs.len(), 2, "b and a whole, the torn line on its own");
        assert_eq!(l.damaged.len(), 1);
        let (kept, dropped, damaged) = compact(&path, |r| r.label != "b").unwrap();
        assert_eq!((kept, dropped, damaged), (1, 1, 1));
        assert_eq!(std::fs::read_to_string(&path).unwrap(), line_of(&rec("a", 0.3)) + "\n");
        assert!(f.get(1, "b").is_none() && f.get(1, "a").is_some(), "the index follows the compaction");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn migration_carries_every_record_over_unchanged() {
        let root = std::env::temp_dir().join(format!("restitution-migrate-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let d = root.join("pool/p/quick/s1");
        std::fs::create_dir_all(&d).unwrap();
        let (a, b) = (rec("a", 0.1), rec("b", 1.0 / 3.0));
        std::fs::write(d.join("a.json"), serde_json::to_string_pretty(&a).unwrap()).unwrap();
        std::fs::write(d.join("b.json"), serde_json::to_string_pretty(&b).unwrap()).unwrap();
        std::fs::write(root.join("pool/p/quick/case.json"), "{}").unwrap();
        let m = migrate_legacy(&root).unwrap();
        assert_eq!((m.runs, m.files), (2, 1));
        let l = parse(&std::fs::read(root.join("pool/p/quick.jsonl")).unwrap());
        assert_eq!(*l.runs[&(1, "a".to_string())], a);
        assert_eq!(*l.runs[&(1, "b".to_string())], b);
        assert!(!d.exists(), "the legacy directory is gone");
        assert!(root.join("pool/p/quick/case.json").is_file(), "case.json stays");
        let _ = std::fs::remove_dir_all(&root);
    }
}
