//! The bad-input corpus (`tests/bad_inputs/`, see its README): every case runs the release
//! binary and must end as its manifest says — the exit status, fragments of standard error
//! (the field or flag and the reason) and of standard output — and, whatever the case: no
//! panic, no abort, no signal, no hang (60 s), and an error that begins with `error`.
//!
//! Each case runs in its own empty directory (so the default `results/` cache is never the
//! project's) with an address-space limit of 6 GB: an allocation that the size checks miss
//! aborts there instead of swapping.

use serde_json::Value;
use std::io::Read;
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

const TIMEOUT: Duration = Duration::from_secs(60);
const MEMORY_LIMIT: u64 = 6 << 30;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests").join("bad_inputs")
}

/// Runs one case; `Err` lists what went wrong.
fn run_case(case: &Value, scratch: &Path) -> Result<(), String> {
    let id = case["id"].as_str().ok_or("case without id")?;
    let tmp = scratch.join(id);
    std::fs::create_dir_all(&tmp).map_err(|e| e.to_string())?;
    let subst = |a: &str| a.replace("{dir}", &dir().to_string_lossy()).replace("{tmp}", &tmp.to_string_lossy());
    let args: Vec<String> =
        case["args"].as_array().ok_or("no args")?.iter().map(|a| subst(a.as_str().unwrap_or_default())).collect();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_restitution"));
    cmd.args(&args).current_dir(&tmp).stderr(Stdio::piped());
    cmd.stdin(match case.get("stdin").and_then(Value::as_str) {
        Some(f) => Stdio::from(std::fs::File::open(dir().join(f)).map_err(|e| format!("{f}: {e}"))?),
        None => Stdio::null(),
    });
    let mode = case.get("stdout").and_then(Value::as_str);
    match mode {
        Some("full") => cmd.stdout(std::fs::File::options().write(true).open("/dev/full").map_err(|e| e.to_string())?),
        _ => cmd.stdout(Stdio::piped()),
    };
    // SAFETY: setrlimit is async-signal-safe; nothing else runs between fork and exec.
    unsafe {
        cmd.pre_exec(|| {
            let lim = libc::rlimit { rlim_cur: MEMORY_LIMIT, rlim_max: MEMORY_LIMIT };
            if libc::setrlimit(libc::RLIMIT_AS, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let mut child = cmd.spawn().map_err(|e| format!("spawn: {e}"))?;
    let mut stdout_pipe = child.stdout.take();
    if mode == Some("closed") {
        // The reader goes away before the program writes: its first write meets a broken pipe.
        drop(stdout_pipe.take());
    }
    let mut stderr_pipe = child.stderr.take().ok_or("no stderr")?;
    let out_reader = std::thread::spawn(move || {
        let mut s = String::new();
        if let Some(mut p) = stdout_pipe {
            let _ = p.read_to_string(&mut s);
        }
        s
    });
    let err_reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = stderr_pipe.read_to_string(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().map_err(|e| e.to_string())? {
            break st;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("hang: still running after {} s", TIMEOUT.as_secs()));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let (stdout, stderr) = (out_reader.join().unwrap_or_default(), err_reader.join().unwrap_or_default());
    let _ = std::fs::remove_dir_all(&tmp);
    let mut problems = Vec::new();
    if let Some(sig) = status.signal() {
        problems.push(format!("killed by signal {sig}"));
    }
    let code = status.code();
    if matches!(code, Some(101 | 134)) {
        problems.push(format!("status {code:?} (panic or abort)"));
    }
    if stderr.contains("panicked") {
        problems.push("panicked".into());
    }
    let want = case["status"].as_i64().ok_or("no status")?;
    if code.map(i64::from) != Some(want) {
        problems.push(format!("status {code:?}, expected {want}"));
    }
    if want != 0 && !stderr.starts_with("error") {
        problems.push("standard error does not begin with `error`".into());
    }
    for (stream, text, key) in [("stderr", &stderr, "stderr"), ("stdout", &stdout, "stdout_has")] {
        for frag in case.get(key).and_then(Value::as_array).into_iter().flatten() {
            let frag = frag.as_str().unwrap_or_default();
            if !text.contains(frag) {
                problems.push(format!("{stream} lacks `{frag}`"));
            }
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(format!("{}\n      stderr: {}", problems.join("; "), stderr.lines().next().unwrap_or("")))
    }
}

#[test]
fn every_bad_input_ends_as_its_manifest_says() {
    let text = std::fs::read_to_string(dir().join("cases.json")).expect("tests/bad_inputs/cases.json");
    let cases: Vec<Value> = serde_json::from_str(&text).expect("the manifest is a JSON array");
    assert!(cases.len() >= 150, "the corpus has {} cases", cases.len());
    let scratch = std::env::temp_dir().join(format!("restitution-bad-inputs-{}", std::process::id()));
    let next = Mutex::new(0usize);
    let failures = Mutex::new(Vec::new());
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get()).min(4);
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| loop {
                let i = {
                    let mut n = next.lock().unwrap();
                    *n += 1;
                    *n - 1
                };
                let Some(case) = cases.get(i) else { break };
                if let Err(why) = run_case(case, &scratch) {
                    failures.lock().unwrap().push(format!("{}: {why}", case["id"]));
                }
            });
        }
    });
    let _ = std::fs::remove_dir_all(&scratch);
    let mut failures = failures.into_inner().unwrap();
    failures.sort();
    let by_status = |s: i64| cases.iter().filter(|c| c["status"].as_i64() == Some(s)).count();
    eprintln!(
        "{} cases: {} succeed (status 0), {} clear errors (status 1), {} command-line errors (status 2); {} failed",
        cases.len(),
        by_status(0),
        by_status(1),
        by_status(2),
        failures.len()
    );
    assert!(failures.is_empty(), "{} case(s) did not end as expected:\n  {}", failures.len(), failures.join("\n  "));
}
