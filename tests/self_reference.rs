//! The project speaks of itself: no tracked file outside `results/` refers to how the work was
//! organised (numbered work periods, work-order numbers, an instruction document) instead of
//! to what that stands for (a commit, a date, a command, a measured number).
//!
//! A line fails when, compared without regard to case, it contains
//! * the word for a work period followed by a space and an ASCII digit, at a word boundary;
//! * the word for a work order followed by a space and an ASCII digit, at a word boundary;
//! * the possessive name of the developers' instruction document (straight or typographic
//!   apostrophe);
//! * the definite article and the word for a written instruction, as whole words.
//!
//! The needles are assembled from pieces (`concat!`) so that this file does not match itself.
//! Files come from `git ls-files`; without git (no `.git`, or git not installed) the tree is
//! walked instead, skipping `target/`, `results/` and `.git/`. Binary files (a NUL byte) are
//! skipped.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Work period, followed by an ASCII digit.
const PERIOD: &str = concat!("sess", "ion ");
/// Work order, followed by an ASCII digit.
const ORDER: &str = concat!("iss", "ue ");
/// The instruction document, straight and typographic apostrophe.
const GUIDES: [&str; 2] = [concat!("developers", "' ", "guide"), concat!("developers", "\u{2019} ", "guide")];
/// The written instruction, as whole words.
const INSTRUCTION: &str = concat!("the ", "br", "ief");

fn is_word(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Whether `needle` occurs in `hay` starting at a word boundary (if `boundary_before`) with the
/// character after it passing `after` (`None` when the match runs to the end of `hay`).
fn find(hay: &str, needle: &str, boundary_before: bool, after: impl Fn(Option<char>) -> bool) -> bool {
    hay.match_indices(needle).any(|(i, _)| {
        let before_ok = !boundary_before || hay[..i].chars().next_back().is_none_or(|c| !is_word(c));
        before_ok && after(hay[i + needle.len()..].chars().next())
    })
}

/// The first pattern `line` matches, named for the failure message.
fn self_reference(line: &str) -> Option<&'static str> {
    let l = line.to_lowercase();
    let digit = |c: Option<char>| c.is_some_and(|c| c.is_ascii_digit());
    if find(&l, PERIOD, true, digit) {
        return Some("a numbered work period");
    }
    if find(&l, ORDER, true, digit) {
        return Some("a work-order number");
    }
    if GUIDES.iter().any(|g| l.contains(g)) {
        return Some("the developers' instruction document");
    }
    if find(&l, INSTRUCTION, true, |c| c.is_none_or(|c| !is_word(c))) {
        return Some("the written instruction");
    }
    None
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn skipped(rel: &str) -> bool {
    ["results/", "target/", ".git/"].iter().any(|p| rel.starts_with(p)) || rel == ".git"
}

/// Tracked files (relative paths), or `None` when git cannot list them.
fn tracked(root: &Path) -> Option<Vec<String>> {
    if !root.join(".git").exists() {
        return None;
    }
    let out = Command::new("git").arg("ls-files").arg("-z").current_dir(root).output().ok()?;
    if !out.status.success() {
        return None;
    }
    let list = String::from_utf8_lossy(&out.stdout);
    Some(list.split('\0').filter(|p| !p.is_empty()).map(str::to_string).collect())
}

/// Every file under `dir` (relative to `root`), outside the skipped directories.
fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
    let Ok(rd) = std::fs::read_dir(dir) else { return };
    for entry in rd.flatten() {
        let p = entry.path();
        let Ok(rel) = p.strip_prefix(root) else { continue };
        let rel = rel.to_string_lossy().replace('\\', "/");
        let Ok(kind) = entry.file_type() else { continue };
        if kind.is_dir() {
            if !skipped(&format!("{rel}/")) {
                walk(root, &p, out);
            }
        } else if kind.is_file() && !skipped(&rel) {
            out.push(rel);
        }
    }
}

#[test]
fn no_file_refers_to_how_the_work_was_organised() {
    let root = root();
    let mut files = tracked(&root).unwrap_or_else(|| {
        let mut v = Vec::new();
        walk(&root, &root, &mut v);
        v
    });
    files.retain(|f| !skipped(f));
    files.sort();
    assert!(!files.is_empty(), "no files found under {}", root.display());
    let mut hits = Vec::new();
    for rel in &files {
        // A tracked file may be missing from the work tree (deleted, not yet committed).
        let Ok(bytes) = std::fs::read(root.join(rel)) else { continue };
        if bytes.contains(&0) {
            continue;
        }
        let text = String::from_utf8_lossy(&bytes);
        for (n, line) in text.lines().enumerate() {
            if let Some(what) = self_reference(line) {
                let shown: String = line.trim().chars().take(160).collect();
                hits.push(format!("{rel}:{}: {what}: {shown}", n + 1));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "{} line(s) refer to how the work was organised; name the commit, date, command or \
         measured number instead:\n  {}",
        hits.len(),
        hits.join("\n  ")
    );
}

#[test]
fn the_matcher_finds_what_it_should_and_nothing_else() {
    let period = PERIOD.trim_end();
    let order = ORDER.trim_end();
    let upper = |s: &str| s[..1].to_uppercase() + &s[1..];
    let yes = [
        format!("measured in {period} 6, same machine"),
        format!("({} 8: the lower edge", upper(period)),
        format!("{period} 9's n6400 series"),
        format!("{order} 9 asks"),
        format!("{}'s goal", upper(&format!("{order} 9"))),
        format!("{} 9", order.to_uppercase()),
        format!("source: {}", GUIDES[0]),
        format!("the {}", GUIDES[1].to_uppercase()),
        format!("as {} says", INSTRUCTION),
        format!("{}'s reading", upper(INSTRUCTION)),
        format!("({})", INSTRUCTION),
    ];
    for l in &yes {
        assert!(self_reference(l).is_some(), "should match: {l}");
    }
    let no = [
        format!("{period}s 3 to 5"),
        format!("{period} state"),
        format!("a{period} 6"),
        format!("t{order} 9"),
        format!("{order}d 9"),
        format!("the {order}"),
        format!("{}ing", INSTRUCTION),
        format!("{}ly", INSTRUCTION),
        format!("ba{}", INSTRUCTION),
        concat!("the develop", "ers guide").to_string(),
        "commit ad95416e, 2026-12-14".to_string(),
        "Ch. 2.1.3, text".to_string(),
    ];
    for l in &no {
        assert!(self_reference(l).is_none(), "should not match: {l}");
    }
}
