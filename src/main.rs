//! The `restitution` command line.

use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use restitution::error::ParamError;
use restitution::harness::cache::{check_writable, write_atomic};
use restitution::harness::reference::{self, ReferenceData};
use restitution::harness::verdict::{fmt_band, fmt_num};
use restitution::harness::{self, Cache, CaseResult, Fidelity, HarnessError, Job, Reproduction, RunConfig};
use restitution::integrate::Method;
use restitution::scene::{presets, SceneSpec};
use restitution::{report, reproductions};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Simulator and reproduction harness for Kuninaka (2004), "Theoretical and Numerical
/// Studies of Inelastic Impacts of Elastic Materials". Units: R, c, m (see the crate docs).
#[derive(Parser)]
#[command(name = "restitution", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Most samples per point `run --samples` takes.
const MAX_SAMPLES: usize = 10_000;
/// Most worker threads `--threads` takes.
const MAX_THREADS: usize = 256;
/// Most points of a `theory --grid`.
const MAX_GRID: usize = 1_000_000;
/// Most steps per repeat, and repeats, of `bench`.
const MAX_BENCH: (u64, usize) = (10_000_000, 1000);

/// A whole number ≥ 0 (clap value parser; a negative value is parsed here, not taken for a
/// flag, so the message names the option).
fn whole<T: std::str::FromStr>(s: &str) -> Result<T, String> {
    s.trim().parse().map_err(|_| format!("`{s}` is not a whole number ≥ 0"))
}

#[derive(Subcommand)]
enum CacheAction {
    /// Fold `<id>/<fidelity>/s<seed>/<label>.json` run files into `<id>/<fidelity>.jsonl`,
    /// record for record (nothing is rerun), and remove the files folded in.
    Migrate {
        /// Result cache directory.
        #[arg(long, default_value = "results")]
        cache: PathBuf,
    },
    /// Rewrite every store file canonically: one line per run (the last valid one), sorted.
    /// Run it when no other `restitution` process writes to the cache.
    Compact {
        /// Result cache directory.
        #[arg(long, default_value = "results")]
        cache: PathBuf,
    },
    /// Fold the store files of shard directories (`run --shard I/N --cache DIR`) into the
    /// store: new runs are added; a run held under the same key must be identical (wall-clock
    /// fields excepted) or the merge stops naming it. Merging twice changes nothing.
    Merge {
        /// Shard cache directories.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// The store to merge into.
        #[arg(long, default_value = "results")]
        into: PathBuf,
    },
    /// Drop every stored run that no case plans at its default configuration (both
    /// fidelities, seed 1) under an accepted simulator hash, then compact.
    Gc {
        /// Result cache directory.
        #[arg(long, default_value = "results")]
        cache: PathBuf,
        /// Count what would go; change nothing.
        #[arg(long)]
        dry_run: bool,
    },
}

#[derive(Subcommand)]
enum Command {
    /// List the reproductions: id, title, status of the last run.
    List {
        /// Result cache directory.
        #[arg(long, default_value = "results")]
        cache: PathBuf,
    },
    /// Run reproductions (ids like `fig2.5` or `fig2_05`) and print their verdict tables.
    Run(RunArgs),
    /// Regenerate REPORT.md (and figures/*.svg) from the cached runs, running what is missing.
    Report {
        #[command(flatten)]
        fidelity: FidelityArgs,
        /// Result cache directory.
        #[arg(long, default_value = "results")]
        cache: PathBuf,
        /// Where to write the report (figures go to `figures/` beside it).
        #[arg(long, default_value = "REPORT.md")]
        out: PathBuf,
        /// Worker threads, 1 to 256 (default: all cores).
        #[arg(long, allow_hyphen_values = true, value_parser = whole::<usize>)]
        threads: Option<usize>,
    },
    /// Run one custom impact scene (a JSON file, or `-` for standard input; see README) and
    /// print e, β, μ, the contact time, the energy error and the wall time as JSON. A file
    /// with `"kind": "sphere_drop"` is a 3D lattice sphere on the potential wall, one with
    /// `"kind": "sphere_oblique"` a rough random sphere on a rough elastic slab (README,
    /// "A three-dimensional scene").
    ///
    /// Limits, checked before the run: at most 2·10⁶ points, 64 interactions and 10⁸ steps
    /// (stop.t_max / dt); the impactor must be able to reach the wall and start out of its
    /// range. A progress bar (fraction of stop.t_max) is drawn on a terminal.
    Scene {
        /// Scene JSON file.
        file: PathBuf,
        /// Also write the JSON to this file (atomically).
        #[arg(long)]
        json: Option<PathBuf>,
        /// Name of the impacting body.
        #[arg(long, default_value = "disk")]
        impactor: String,
    },
    /// Print a ready-made scene as JSON, to edit and run with `restitution scene`.
    Preset {
        #[command(subcommand)]
        preset: Preset,
    },
    /// Evaluate a closed-form theory curve (`theory::catalog`) on a grid, or list the curves.
    ///
    /// Parameters are given after the name as `--name value` pairs (`--beta-x` and
    /// `--beta_x` are the same); missing ones take their defaults (see `--list`).
    /// Example: `restitution theory maw --mu 0.18 --e 0.8 --eta 1.015 --beta-x 3.02 --beta-z 1 --grid 0.1:10:50`.
    Theory(TheoryArgs),
    /// The free-disk eigenmodes of model B (roots of Eq 2.5, corrected): κ = kR and ω R/c
    /// for n = 0..nmax, l = 0..lmax.
    Modes {
        /// Poisson's ratio ν, |ν| ≤ 0.9999 (where the root scan is verified).
        #[arg(long, allow_hyphen_values = true)]
        nu: f64,
        /// Largest angular order n, at most 200.
        #[arg(long, allow_hyphen_values = true, value_parser = whole::<usize>)]
        nmax: usize,
        /// Largest radial index l (lmax + 1 roots per n), at most 10000.
        #[arg(long, allow_hyphen_values = true, value_parser = whole::<usize>)]
        lmax: usize,
        /// JSON output: {"nu", "modes": [{"n", "l", "kR", "omega_R_over_c"}]}.
        #[arg(long)]
        json: bool,
    },
    /// The lowest vibration modes of a free lattice (stiffness-matrix eigenvalues, dense up to
    /// 3 000 degrees of freedom and by sparse shift-invert subspace iteration up to 220 000;
    /// spring constant 1, point mass 1, R = 1) beside its continuum body's: model B's free disk for
    /// `triangular_disk`; for `fcc_sphere`, the continuum sphere with the crystal's cubic
    /// constants (Rayleigh–Ritz, which for isotropic constants is Lamb's sphere); for
    /// `random_sphere`, Lamb's sphere at the network's measured ν and c_s.
    LatticeModes {
        /// `fcc_sphere`, `random_sphere` (3D) or `triangular_disk` (2D).
        #[arg(long)]
        lattice: String,
        /// Points of `random_sphere` (default 800; its E and ν are measured on three random
        /// bars of 4n points at the same density).
        #[arg(long, allow_hyphen_values = true, value_parser = whole::<usize>)]
        n: Option<usize>,
        /// Seed of `random_sphere` (its bars use the next three).
        #[arg(long, default_value_t = 1, allow_hyphen_values = true, value_parser = whole::<u64>)]
        seed: u64,
        /// `random_sphere`: bond its slivers (cells of quality 6√2 V/ℓ³ below this, in (0, 1];
        /// 0.1 is the census's threshold) in the sphere and its bars (`lattice::bond_slivers`).
        #[arg(long, allow_hyphen_values = true)]
        sliver_bonds: Option<f64>,
        /// Radius in lattice spacings: R/a for `fcc_sphere` (default 3, in [1, 40]; dense
        /// eigensolve up to R/a ≈ 4, sparse up to 16: 68 569 points, ≈ 6 GB, ≈ 6 min), R/d0 for
        /// `triangular_disk` (default 10).
        #[arg(long, allow_hyphen_values = true)]
        radius: Option<f64>,
        /// Number of non-rigid modes to list.
        #[arg(long, default_value_t = 30, allow_hyphen_values = true, value_parser = whole::<usize>)]
        count: usize,
        /// JSON output: {"lattice", "dim", "points", "bonds", "nu", "E", "rho", "c_s", "zener",
        /// "r_eff", "zero_modes", "continuum", "modes": [{"omega_R_over_cs", "continuum_omega_R_over_cs"}]}.
        #[arg(long)]
        json: bool,
    },
    /// Rerun a sample of the cached runs with this simulator and compare them with the cache
    /// bit for bit (see `harness::EQUIVALENT_SIM_HASHES`); non-zero exit on any difference.
    VerifyCache {
        /// Case ids, or `all`.
        #[arg(required = true)]
        ids: Vec<String>,
        /// Fidelity of the cached runs to check.
        #[command(flatten)]
        fidelity: FidelityArgs,
        /// Result cache directory.
        #[arg(long, default_value = "results")]
        cache: PathBuf,
        /// Rerun up to this many failed and this many completed runs per case.
        #[arg(long, default_value_t = 2, allow_hyphen_values = true, value_parser = whole::<usize>)]
        sample: usize,
        /// Worker threads, 1 to 256 (default: all cores).
        #[arg(long, allow_hyphen_values = true, value_parser = whole::<usize>)]
        threads: Option<usize>,
    },
    /// The run store (`results/<id>/<fidelity>.jsonl`): migrate the earlier one-file-per-run
    /// layout, compact the files, or drop the runs no case plans.
    Cache {
        #[command(subcommand)]
        action: CacheAction,
    },
    /// The expected CPU time of each of N shards of the cases' runs and the makespan, from the
    /// run times the store records (`harness::shard`), and the predicted wall time of the whole
    /// on 2, 16, 32 and 64 cores (one run per core at a time).
    Plan {
        /// Case ids, or `all` (the default).
        #[arg(default_value = "all")]
        ids: Vec<String>,
        #[command(flatten)]
        fidelity: FidelityArgs,
        /// Shards, 1 to 100000.
        #[arg(long, default_value_t = 1, allow_hyphen_values = true, value_parser = whole::<usize>)]
        shards: usize,
        /// Result cache directory (the recorded run times).
        #[arg(long, default_value = "results")]
        cache: PathBuf,
    },
    /// Benchmark the hot loop on one core.
    Bench {
        /// Steps per timed repeat, 1 to 10⁷.
        #[arg(long, default_value_t = 2000, allow_hyphen_values = true, value_parser = whole::<u64>)]
        steps: u64,
        /// Timed repeats (the median is reported), 1 to 1000.
        #[arg(long, default_value_t = 5, allow_hyphen_values = true, value_parser = whole::<usize>)]
        repeats: usize,
        /// JSON output: {"cases": [...], "floors": [...], "c_kernel": …, "ensemble": …}.
        #[arg(long)]
        json: bool,
        /// Also run the plain C kernel built by ../shared/bench/build_kernel.sh (e.g.
        /// /tmp/kernel/spring_native), alternating with our model-A velocity Verlet step.
        #[arg(long, requires = "c_net")]
        c_kernel: Option<PathBuf>,
        /// The C kernel's network file: the 1459-point disk tri20.net of gen_networks.py.
        #[arg(long, requires = "c_kernel")]
        c_net: Option<PathBuf>,
        /// Also measure the parallel efficiency of this many independent impacts on 1 and 2
        /// threads (2 to 64; 8 takes ≈ 10 s per repeat).
        #[arg(long, allow_hyphen_values = true, value_parser = whole::<usize>)]
        ensemble: Option<usize>,
    },
}

#[derive(Args, Clone, Copy)]
#[group(multiple = false)]
struct FidelityArgs {
    /// Quick fidelity (the default): small sizes and few samples, as in `cargo test --release`.
    #[arg(long)]
    quick: bool,
    /// Full fidelity: the dissertation's own sizes and sample counts.
    #[arg(long)]
    full: bool,
}

impl FidelityArgs {
    fn get(self) -> Fidelity {
        if self.full {
            Fidelity::Full
        } else {
            Fidelity::Quick
        }
    }
}

#[derive(Args)]
struct RunArgs {
    /// Case ids (`fig2.5`, `fig2_05`), or `all`.
    #[arg(required = true)]
    ids: Vec<String>,
    #[command(flatten)]
    fidelity: FidelityArgs,
    /// Samples per point (orientations, lattices, thermal states) instead of the fidelity's
    /// own, 1 to 10000.
    #[arg(long, allow_hyphen_values = true, value_parser = whole::<usize>)]
    samples: Option<usize>,
    /// Base seed, 0 to 2⁶⁴ − 1.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true, value_parser = whole::<u64>)]
    seed: u64,
    /// Worker threads, 1 to 256 (default: all cores). Results do not depend on it.
    #[arg(long, allow_hyphen_values = true, value_parser = whole::<usize>)]
    threads: Option<usize>,
    /// Write the results as JSON to this file (an object for one id, an array for several).
    #[arg(long)]
    json: Option<PathBuf>,
    /// Result cache directory.
    #[arg(long, default_value = "results")]
    cache: PathBuf,
    /// Run everything afresh and write nothing to the cache.
    #[arg(long)]
    no_cache: bool,
    /// Exit non-zero when an entry deviates without a declared `known_deviation` or a run
    /// fails beyond its case's bound (without it a verdict is a result, exit 0).
    #[arg(long)]
    check: bool,
    /// Compute only shard I of N of the cases' runs (`harness::shard`: dealt longest first by
    /// the costs the store at `--costs` records), those neither store holds, store them under
    /// `--cache`, and reduce nothing; exit 0 when they complete, whatever their verdicts. Fold
    /// the shards together with `restitution cache merge`.
    #[arg(long, value_parser = |s: &str| s.parse::<harness::shard::ShardId>())]
    shard: Option<harness::shard::ShardId>,
    /// With `--shard`: the store whose recorded run times deal the runs (default: `--cache`).
    #[arg(long)]
    costs: Option<PathBuf>,
}

#[derive(Args)]
struct TheoryArgs {
    /// Curve name (see `--list`).
    #[arg(required_unless_present = "list")]
    name: Option<String>,
    /// List every curve: its argument and its parameters with defaults and units.
    #[arg(long)]
    list: bool,
    /// The argument grid `from:to:n`: n evenly spaced points from `from` to `to` (n = 1: `from`),
    /// 1 ≤ n ≤ 10⁶.
    #[arg(long, allow_hyphen_values = true)]
    grid: Option<String>,
    /// JSON output: {"x": [...], "y": [...], "regime": [...]} (regime only for piecewise theories);
    /// with `--list`, the catalog.
    #[arg(long)]
    json: bool,
    /// The curve's parameters as `--name value` pairs (e.g. `--mu 0.18 --beta-x 3.02`).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true, value_name = "--PARAM VALUE")]
    params: Vec<String>,
}

#[derive(Subcommand)]
enum Preset {
    /// Model A (Ch. 2.1.1): the triangular disk on the potential wall.
    ModelA {
        /// Impact speed, c.
        #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
        v: f64,
        /// Orientation θ, rad.
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        theta: f64,
        /// Wall stiffness a0, 1/R.
        #[arg(long, default_value_t = 500.0, allow_hyphen_values = true)]
        a0: f64,
        /// R / d0 (20 gives 1459 points).
        #[arg(long, default_value_t = 20.0, allow_hyphen_values = true)]
        radius_over_d0: f64,
        /// Integrator: rk4, velocity_verlet, forest_ruth, pefrl, respa<K> (r-RESPA, K fast substeps).
        #[arg(long, default_value = "rk4")]
        integrator: String,
        /// Time step, R/c (default: the dissertation's 1.6e-3 sqrt(m/κ)).
        #[arg(long, allow_hyphen_values = true)]
        dt: Option<f64>,
    },
    /// The oblique random disk–wall scene of Ch. 4.1.
    Oblique {
        /// Incidence angle γ from the normal, degrees.
        #[arg(long, default_value_t = 30.0, allow_hyphen_values = true)]
        gamma_deg: f64,
        /// Normal speed, c.
        #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
        v_n: f64,
        /// Disk points.
        #[arg(long, default_value_t = 1600, allow_hyphen_values = true, value_parser = whole::<usize>)]
        n_disk: usize,
        /// Wall points.
        #[arg(long, default_value_t = 1600, allow_hyphen_values = true, value_parser = whole::<usize>)]
        n_wall: usize,
        /// Surface roughness δ, R.
        #[arg(long, default_value_t = 0.03, allow_hyphen_values = true)]
        roughness: f64,
        /// Seed of the lattices and roughness.
        #[arg(long, default_value_t = 1, allow_hyphen_values = true, value_parser = whole::<u64>)]
        seed: u64,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match dispatch(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        // The reader of standard output went away (`| head`): end quietly, status 0.
        Err(e) if e.is::<ClosedStdout>() => ExitCode::SUCCESS,
        Err(e) => {
            let _ = writeln!(std::io::stderr(), "error: {e}");
            ExitCode::FAILURE
        }
    }
}

type Res<T> = Result<T, Box<dyn std::error::Error>>;

/// Standard output was closed by its reader (a broken pipe): not an error of the command.
#[derive(Debug)]
struct ClosedStdout;

impl std::fmt::Display for ClosedStdout {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("standard output was closed")
    }
}

impl std::error::Error for ClosedStdout {}

/// Writes `text` to standard output and flushes it. A broken pipe is [`ClosedStdout`]; any
/// other failure (a full disk) is an error that says so.
fn emit(text: &str) -> Res<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(Box::new(ClosedStdout)),
        Err(e) => Err(format!("cannot write to standard output: {e}").into()),
    }
}

/// `writeln!` into a `String` (which cannot fail).
macro_rules! line {
    ($o:expr) => { $o.push('\n') };
    ($o:expr, $($t:tt)*) => {{ let _ = writeln!($o, $($t)*); }};
}

fn positive(name: &str, v: f64) -> Result<(), ParamError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(ParamError::new(name, format!("must be positive and finite, got {}", restitution::error::num(v))))
    }
}

fn read_text(path: &Path) -> Res<String> {
    if path == Path::new("-") {
        Ok(std::io::read_to_string(std::io::stdin()).map_err(|e| format!("cannot read standard input: {e}"))?)
    } else {
        Ok(std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?)
    }
}

/// Narrows the path of a scene parse error that stops at an internally tagged object
/// (`bodies[0].lattice`, `interactions[1]`: serde buffers those, so the path of the field
/// inside is lost) to the field itself, when the message quotes the offending value
/// (`` invalid value: integer `-1` ``, `` unknown variant `bogus` ``, `` invalid type: string "x" ``)
/// and exactly one field of that object holds it. Otherwise the error is returned as it was.
fn refine_path(text: &str, e: ParamError) -> ParamError {
    let quoted = |open: char, close: char| -> Option<String> {
        let start = e.reason.find(open)? + 1;
        let len = e.reason[start..].find(close)?;
        Some(e.reason[start..start + len].to_string())
    };
    let Some(literal) = quoted('`', '`').or_else(|| quoted('"', '"')) else { return e };
    let Ok(root) = serde_json::from_str::<serde_json::Value>(text) else { return e };
    // Walk the error's path: `a.b[2].c`.
    let mut node = &root;
    for part in e.name.split('.') {
        let (key, rest) = part.split_once('[').unwrap_or((part, ""));
        if !key.is_empty() {
            let Some(next) = node.get(key) else { return e };
            node = next;
        }
        for idx in rest.split('[').filter(|x| !x.is_empty()) {
            let Some(next) = idx.trim_end_matches(']').parse::<usize>().ok().and_then(|i| node.get(i)) else {
                return e;
            };
            node = next;
        }
    }
    let Some(fields) = node.as_object().filter(|o| o.contains_key("kind")) else { return e };
    let matches: Vec<&String> = fields
        .iter()
        .filter(|(k, v)| {
            *k != "kind"
                && match v {
                    serde_json::Value::String(s) => *s == literal,
                    serde_json::Value::Number(n) => n.to_string() == literal,
                    serde_json::Value::Bool(b) => b.to_string() == literal,
                    _ => false,
                }
        })
        .map(|(k, _)| k)
        .collect();
    match matches.as_slice() {
        [one] => ParamError::new(format!("{}.{one}", e.name), e.reason),
        _ => e,
    }
}

/// The cases named by `ids` (all checked before anything runs), and their reference data.
fn resolve(ids: &[String]) -> Res<Vec<(&'static dyn Reproduction, ReferenceData)>> {
    // Every id is checked, `all` or not: `run all bogus` is an error, not `run all`.
    let named: Vec<&'static dyn Reproduction> =
        ids.iter().filter(|i| *i != "all").map(|i| reproductions::find(i)).collect::<Result<_, _>>()?;
    let cases: Vec<&'static dyn Reproduction> =
        if ids.iter().any(|i| i == "all") { reproductions::all() } else { named };
    let dir = reference::default_dir();
    Ok(cases.into_iter().map(|c| ReferenceData::load(&dir, c.id()).map(|r| (c, r))).collect::<Result<_, _>>()?)
}

fn pool(threads: Option<usize>) -> Res<rayon::ThreadPool> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        if !(1..=MAX_THREADS).contains(&n) {
            return Err(ParamError::new("--threads", format!("must be 1 to {MAX_THREADS}, got {n}")).into());
        }
        b = b.num_threads(n);
    }
    Ok(b.build()?)
}

/// Runs `cases` one after another (each in parallel inside), keeping going after a failure.
fn run_cases(
    cases: &[(&'static dyn Reproduction, ReferenceData)],
    cfg: &RunConfig,
    cache: &Cache,
    threads: Option<usize>,
) -> Res<Vec<Result<CaseResult, HarnessError>>> {
    let plans: Vec<harness::Plan> = cases.iter().map(|(c, _)| harness::Plan::of(*c, cfg)).collect();
    run_plans(cases, &plans, cache, threads)
}

/// [`run_cases`] on plans already built (one per case).
fn run_plans(
    cases: &[(&'static dyn Reproduction, ReferenceData)],
    plans: &[harness::Plan],
    cache: &Cache,
    threads: Option<usize>,
) -> Res<Vec<Result<CaseResult, HarnessError>>> {
    let pool = pool(threads)?;
    let mut out = Vec::new();
    for ((case, refdata), plan) in cases.iter().zip(plans) {
        let n = plan.specs.len() as u64;
        let bar = ProgressBar::new(n).with_style(
            ProgressStyle::with_template("{prefix} [{elapsed_precise}] {bar:30} {pos}/{len} runs  {msg}")
                .expect("valid template"),
        );
        bar.set_prefix(case.id());
        let progress = |r: &harness::RunResult| {
            bar.set_message(format!("{}{}", r.spec.label, if r.cached { " (cached)" } else { "" }));
            bar.inc(1);
        };
        let res = pool.install(|| harness::execute_plan(*case, refdata, plan, cache, &progress));
        bar.finish_and_clear();
        if let Ok(r) = &res {
            if let Err(e) = cache.store_case(r) {
                let _ = writeln!(std::io::stderr(), "warning: {e}");
            }
        }
        out.push(res);
    }
    Ok(out)
}

fn table(r: &CaseResult) -> String {
    let mut o = String::new();
    line!(
        o,
        "{} ({}): {}  [{} runs, {} cached, {:.1} s run time, {:.1} s elapsed]",
        r.id,
        r.fidelity,
        r.overall(),
        r.total_runs,
        r.cached_runs,
        r.wall_s,
        r.elapsed_s
    );
    line!(o, "  {:<22} {:<28} {:>12} {:>10} {:>24}  verdict", "entry", "check", "value", "± se", "band");
    for e in &r.entries {
        let known = if e.known_deviation.is_some() { " (known deviation)" } else { "" };
        line!(
            o,
            "  {:<22} {:<28} {:>12} {:>10} {:>24}  {}{known}{}",
            e.name,
            e.check,
            fmt_num(e.value),
            fmt_num(e.se),
            fmt_band(e.band),
            e.verdict,
            if e.detail.is_empty() || e.verdict != harness::Verdict::NotRun {
                String::new()
            } else {
                format!(": {}", e.detail)
            }
        );
    }
    for (k, f) in &r.fits {
        line!(o, "  fit {k} = {} ± {}", fmt_num(Some(f.value)), fmt_num(Some(f.stderr)));
    }
    for (label, why) in &r.failures {
        line!(o, "  FAILED run {label}: {why}");
    }
    o
}

/// Parses `from:to:n` (finite from ≤ to, from < to unless n = 1, n ≥ 1).
fn parse_grid(text: &str) -> Result<Vec<f64>, ParamError> {
    let bad = |why: String| ParamError::new("--grid", format!("`{text}`: {why} (expected from:to:n, e.g. 0.1:10:50)"));
    let parts: Vec<&str> = text.split(':').collect();
    let [from, to, n] = parts.as_slice() else {
        return Err(bad(format!("{} field(s) instead of 3", parts.len())));
    };
    let num = |what: &str, s: &str| -> Result<f64, ParamError> {
        let v: f64 = s.trim().parse().map_err(|_| bad(format!("{what} `{s}` is not a number")))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(bad(format!("{what} {v} is not finite")))
        }
    };
    let (from, to) = (num("from", from)?, num("to", to)?);
    let n: u64 = n.trim().parse().map_err(|_| bad(format!("n `{n}` is not a whole number")))?;
    if n < 1 || n > MAX_GRID as u64 {
        return Err(bad(format!("n = {n} must be at least 1 and at most {MAX_GRID}")));
    }
    let n = n as usize;
    if from > to || (from == to && n > 1) {
        return Err(bad(format!("from {from} must be below to {to}")));
    }
    Ok((0..n).map(|i| if n == 1 { from } else { from + (to - from) * i as f64 / (n - 1) as f64 }).collect())
}

/// What `restitution theory` was asked, after its trailing `--name value` pairs are parsed.
struct TheoryRequest {
    params: Vec<(String, f64)>,
    grid: Option<String>,
    json: bool,
}

/// Parses the trailing arguments of `theory <name>`: `--name value` or `--name=value` pairs
/// (`-` and `_` in names are the same), and `--grid`/`--json` if they come after a
/// parameter (clap only sees those that come before). Names are checked against `curve`.
fn parse_theory_params(
    curve: &restitution::theory::CurveInfo,
    tokens: &[String],
    grid: Option<String>,
    json: bool,
) -> Result<TheoryRequest, ParamError> {
    let mut req = TheoryRequest { params: Vec::new(), grid, json };
    let valid =
        || curve.params.iter().map(|p| format!("--{}", p.name.replace('_', "-"))).collect::<Vec<_>>().join(", ");
    let mut it = tokens.iter();
    while let Some(tok) = it.next() {
        let Some(flag) = tok.strip_prefix("--") else {
            return Err(ParamError::new(
                tok.as_str(),
                format!("unexpected argument; parameters of `{}` are given as --name value ({})", curve.name, valid()),
            ));
        };
        let (key, inline) = match flag.split_once('=') {
            Some((k, v)) => (k, Some(v.to_string())),
            None => (flag, None),
        };
        let key = key.replace('-', "_");
        if key == "json" {
            req.json = true;
            continue;
        }
        let mut value = || {
            inline.clone().or_else(|| it.next().cloned()).ok_or_else(|| ParamError::new(tok.as_str(), "needs a value"))
        };
        if key == "grid" {
            if req.grid.is_some() {
                return Err(ParamError::new("--grid", "given twice"));
            }
            req.grid = Some(value()?);
            continue;
        }
        let Some(p) = curve.params.iter().find(|p| p.name == key) else {
            return Err(ParamError::new(
                format!("--{}", key.replace('_', "-")),
                format!("unknown parameter for `{}`; valid: {}", curve.name, valid()),
            ));
        };
        let text = value()?;
        let v: f64 = text.trim().parse().map_err(|_| {
            ParamError::new(format!("--{}", key.replace('_', "-")), format!("`{text}` is not a number"))
        })?;
        req.params.push((p.name.to_string(), v));
    }
    Ok(req)
}

fn theory_command(a: TheoryArgs) -> Res<()> {
    let catalog = restitution::theory::catalog();
    if a.list {
        if a.json {
            return emit(&format!("{}\n", serde_json::to_string_pretty(&catalog)?));
        }
        let mut o = String::new();
        for c in &catalog {
            line!(o, "{}  —  {}", c.name, c.description);
            line!(o, "    argument: {} ({})", c.argument.name, c.argument.unit);
            for p in &c.params {
                line!(
                    o,
                    "    --{:<14} default {:<10} {:<10} {}",
                    p.name.replace('_', "-"),
                    p.default,
                    p.unit,
                    p.description
                );
            }
        }
        return emit(&o);
    }
    if a.params.iter().any(|t| t == "--help" || t == "-h") {
        let mut cmd = <Cli as clap::CommandFactory>::command();
        if let Some(sub) = cmd.find_subcommand_mut("theory") {
            sub.print_long_help()?;
        }
        return Ok(());
    }
    let name = a.name.expect("clap requires a name unless --list");
    let Some(curve) = catalog.iter().find(|c| c.name == name) else {
        let names: Vec<&str> = catalog.iter().map(|c| c.name).collect();
        return Err(ParamError::new("name", format!("unknown theory `{name}`; valid: {}", names.join(", "))).into());
    };
    let req = parse_theory_params(curve, &a.params, a.grid, a.json)?;
    let Some(grid) = &req.grid else {
        return Err(ParamError::new(
            "--grid",
            format!("required: the values of {} ({}) as from:to:n", curve.argument.name, curve.argument.unit),
        )
        .into());
    };
    let xs = parse_grid(grid)?;
    let out = restitution::theory::evaluate(curve.name, &req.params, &xs)?;
    if req.json {
        return emit(&format!("{}\n", serde_json::to_string(&out)?));
    }
    let mut o = String::new();
    let head = format!("{} ({})", curve.argument.name, curve.argument.unit);
    line!(o, "{head:>20} {:>22}{}", curve.name, if out.regime.is_some() { "  regime" } else { "" });
    for (i, (x, y)) in out.x.iter().zip(&out.y).enumerate() {
        let regime = out.regime.as_ref().map_or(String::new(), |r| format!("  {}", r[i]));
        line!(o, "{x:>20.6e} {y:>22.12e}{regime}");
    }
    emit(&o)
}

fn dispatch(cmd: Command) -> Res<()> {
    match cmd {
        Command::List { cache } => {
            let cache = Cache::at(cache);
            let mut o = String::new();
            line!(o, "{:<9} {:<44} status of the last run", "id", "title");
            for c in reproductions::all() {
                let mut last = "never run".to_string();
                for f in [Fidelity::Full, Fidelity::Quick] {
                    match cache.load_case_checked(c.id(), f) {
                        Ok(None) => continue,
                        Ok(Some(r)) => last = format!("{} ({}, {:.0} s)", r.overall(), r.fidelity, r.wall_s),
                        Err(e) => last = format!("unreadable ({e})"),
                    }
                    break;
                }
                line!(o, "{:<9} {:<44} {last}", c.id(), c.title());
            }
            emit(&o)?;
        }
        Command::Run(a) => {
            let cases = resolve(&a.ids)?;
            if let Some(n) = a.samples.filter(|n| !(1..=MAX_SAMPLES).contains(n)) {
                return Err(ParamError::new("--samples", format!("must be 1 to {MAX_SAMPLES}, got {n}")).into());
            }
            if let Some(p) = &a.json {
                check_writable(p).map_err(|e| ParamError::new("--json", e.to_string()))?;
            }
            let cfg = RunConfig { fidelity: a.fidelity.get(), samples: a.samples, seed: a.seed };
            let cache = if a.no_cache { Cache::none() } else { Cache::at(&a.cache) };
            // Temporaries of a killed earlier run are removed before this one writes.
            cache.sweep_temporaries();
            if let Some(shard) = a.shard {
                if a.no_cache {
                    return Err(
                        ParamError::new("--shard", "needs a cache to store its runs in (drop --no-cache)").into()
                    );
                }
                let costs = Cache::read_only(a.costs.clone().unwrap_or_else(|| a.cache.clone()));
                return run_shard(&cases, &cfg, &cache, &costs, shard, a.threads);
            }
            let results = run_cases(&cases, &cfg, &cache, a.threads)?;
            let mut failures = Vec::new();
            let mut json = Vec::new();
            let mut o = String::new();
            for (res, (case, _)) in results.iter().zip(&cases) {
                match res {
                    Ok(r) => {
                        o.push_str(&table(r));
                        json.push(r.summary_json());
                        let undeclared: Vec<&str> = r
                            .entries
                            .iter()
                            .filter(|e| e.verdict == harness::Verdict::Deviates && e.known_deviation.is_none())
                            .map(|e| e.name.as_str())
                            .collect();
                        if a.check && !undeclared.is_empty() {
                            failures.push(format!("{}: undeclared deviations: {}", r.id, undeclared.join(", ")));
                        }
                    }
                    Err(e) => {
                        line!(o, "{}: ERROR {e}", case.id());
                        failures.push(format!("{}: {e}", case.id()));
                    }
                }
            }
            if let Some(p) = a.json {
                let v = if json.len() == 1 { json.pop().expect("one") } else { serde_json::Value::Array(json) };
                write_atomic(&p, &serde_json::to_string_pretty(&v)?)?;
            }
            emit(&o)?;
            if !failures.is_empty() {
                return Err(format!(
                    "{} case(s) could not be reduced{}:\n  {}",
                    failures.len(),
                    if a.check { " or deviate undeclared (--check)" } else { "" },
                    failures.join("\n  ")
                )
                .into());
            }
        }
        Command::Report { fidelity, cache, out, threads } => {
            check_writable(&out).map_err(|e| ParamError::new("--out", e.to_string()))?;
            pool(threads)?;
            let cases = resolve(&["all".into()])?;
            let cfg = RunConfig::new(fidelity.get());
            let cache = Cache::at(&cache);
            cache.sweep_temporaries();
            // Quick report: a case whose full-fidelity runs are all in the cache (made with this
            // simulator) is reported at full fidelity; the summary's fidelity column says which.
            // Each plan is built once and handed to every consumer.
            let full = RunConfig::new(Fidelity::Full);
            let quick = RunConfig::new(Fidelity::Quick);
            let plans_at = |c: &RunConfig| -> Vec<harness::Plan> {
                cases.par_iter().map(|(case, _)| harness::Plan::of(*case, c)).collect()
            };
            let (quick_plans, full_plans) = (plans_at(&quick), plans_at(&full));
            let mut results = Vec::new();
            // Cases executed at full fidelity before (a stored full `case.json`) whose full runs are
            // no longer all in the store (a missing, stale or damaged run): reported at quick
            // fidelity, and said so on stderr and in the exit status.
            let mut dropped: Vec<String> = Vec::new();
            for (i, case) in cases.iter().enumerate() {
                let use_full = cfg.fidelity == Fidelity::Quick && harness::fully_cached(case.0, &full_plans[i], &cache);
                let was_full = || cache.load_case(case.0.id(), Fidelity::Full).is_some();
                if cfg.fidelity == Fidelity::Quick && !use_full && was_full() {
                    let fp = &full_plans[i];
                    let missing = cache.missing(&harness::run_namespace(case.0), &fp.cfg, &fp.specs);
                    if !missing.is_empty() {
                        let why = format!(
                            "{}: reported at quick fidelity, not full: {} of its {} full-fidelity runs are not in the \
                             store or not valid (first: `{}`; see the warnings above); `restitution run {} --full` \
                             computes them",
                            case.0.id(),
                            missing.len(),
                            fp.specs.len(),
                            missing[0],
                            case.0.id()
                        );
                        let _ = writeln!(std::io::stderr(), "warning: {why}");
                        dropped.push(why);
                    }
                }
                let plan = if use_full || cfg.fidelity == Fidelity::Full { &full_plans[i] } else { &quick_plans[i] };
                results.extend(run_plans(std::slice::from_ref(case), std::slice::from_ref(plan), &cache, threads)?);
                if use_full {
                    // The quick runs too (only those not cached; no reduction), so that the budget
                    // section knows the quick tier's cost.
                    let (qp, ns) = (&quick_plans[i], harness::run_namespace(case.0));
                    let missing = cache.missing(&ns, &qp.cfg, &qp.specs);
                    let todo: Vec<_> = qp.specs.iter().filter(|s| missing.contains(&s.label)).cloned().collect();
                    pool(threads)?.install(|| {
                        todo.into_par_iter().for_each(|spec| {
                            cache.run(&ns, &qp.cfg, spec);
                        })
                    });
                }
            }
            fn with<'a>(
                cases: &[(&'static dyn Reproduction, ReferenceData)],
                plans: &'a [harness::Plan],
            ) -> Vec<(&'static dyn Reproduction, &'a harness::Plan)> {
                cases.iter().zip(plans).map(|(c, p)| (c.0, p)).collect()
            }
            let full_cached = harness::cached_costs(&with(&cases, &full_plans), &cache);
            let full_work = harness::shard::work(&with(&cases, &full_plans), &cache);
            let budget = report::Budget {
                predicted: report::PREDICTED_CORES
                    .iter()
                    .map(|&n| (n, harness::shard::makespan(&full_work, n)))
                    .collect(),
                predicted_runs: (full_work.iter().filter(|w| w.measured).count(), full_work.len()),
                quick: harness::cached_costs(&with(&cases, &quick_plans), &cache),
                full: cases
                    .iter()
                    .enumerate()
                    .zip(&full_cached)
                    .map(|((i, (case, _)), f)| {
                        if harness::same_plans(&quick_plans[i], &full_plans[i]) {
                            report::FullCost::AsQuick
                        } else if f.missing == 0 {
                            report::FullCost::Measured(f.seconds)
                        } else if let Some(s) = case.full_cost_estimate_s() {
                            report::FullCost::Estimated(s)
                        } else {
                            report::FullCost::Unknown
                        }
                    })
                    .collect(),
            };
            let command = format!("restitution report --{}", cfg.fidelity);
            let written = report::write(&out, &cases, &results, &cfg, &command, &budget)?;
            emit(&format!("wrote {} and {} figure(s)\n", out.display(), written))?;
            if !dropped.is_empty() {
                return Err(format!(
                    "{} case(s) dropped from full to quick fidelity:\n  {}",
                    dropped.len(),
                    dropped.join("\n  ")
                )
                .into());
            }
        }
        Command::Scene { file, json, impactor } => {
            // The output path is checked before the run, so a bad one costs nothing.
            if let Some(p) = &json {
                check_writable(p).map_err(|e| ParamError::new("--json", e.to_string()))?;
            }
            let text = read_text(&file)?;
            // A three-dimensional sphere drop (`"kind": "sphere_drop"`, harness::jobs::SphereDropJob).
            let kind = serde_json::from_str::<serde_json::Value>(&text)
                .ok()
                .and_then(|v| v.get("kind").and_then(|k| k.as_str()).map(str::to_string));
            let job_3d = match kind.as_deref() {
                Some("sphere_drop") => {
                    /// The file form of a sphere drop: its tag and the job's fields, parsed as a
                    /// plain struct so that errors name the field's path and the file's line.
                    #[derive(serde::Deserialize)]
                    #[serde(deny_unknown_fields)]
                    struct DropFile {
                        #[allow(dead_code)]
                        kind: String,
                        sphere: restitution::harness::jobs::SphereLattice,
                        drop: restitution::scene::sphere::SphereDrop,
                    }
                    let f: DropFile = restitution::error::from_json(&text, "sphere drop")
                        .map_err(|e| format!("{}: {}", file.display(), refine_path(&text, e)))?;
                    Some(Job::SphereDrop(restitution::harness::jobs::SphereDropJob { sphere: f.sphere, drop: f.drop }))
                }
                Some("sphere_oblique") => {
                    /// The file form of an oblique sphere impact on a slab: its tag and the job.
                    #[derive(serde::Deserialize)]
                    #[serde(deny_unknown_fields)]
                    struct ObliqueFile {
                        #[allow(dead_code)]
                        kind: String,
                        oblique: restitution::harness::jobs::SphereObliqueJob,
                    }
                    let f: ObliqueFile = restitution::error::from_json(&text, "sphere oblique")
                        .map_err(|e| format!("{}: {}", file.display(), refine_path(&text, e)))?;
                    Some(Job::SphereOblique(f.oblique))
                }
                _ => None,
            };
            if let Some(job) = job_3d {
                let start = Instant::now();
                let (o, _) = job.run().map_err(|e| format!("{}: {e}", file.display()))?;
                let v = serde_json::json!({
                    "e": o.get("e"), "beta": o.get("beta"), "contact_time": o.get("t_contact"),
                    "internal_fraction": o.get("internal_fraction"), "energy_error": o.get("energy_error"),
                    "wall_s": start.elapsed().as_secs_f64(), "observables": o,
                });
                let text = serde_json::to_string_pretty(&v)?;
                let shown = emit(&format!("{text}\n"));
                if let Some(p) = json {
                    write_atomic(&p, &text).map_err(|e| ParamError::new("--json", e.to_string()))?;
                }
                return shown.map_err(Into::into);
            }
            let spec =
                SceneSpec::from_json(&text).map_err(|e| format!("{}: {}", file.display(), refine_path(&text, e)))?;
            spec.validate_run().map_err(|e| format!("{}: {e}", file.display()))?;
            if spec.body(&impactor).is_none() {
                let names: Vec<&str> = spec.bodies.iter().map(|b| b.name.as_str()).collect();
                return Err(ParamError::new(
                    "--impactor",
                    format!("no body is named `{impactor}`; the scene has {}", names.join(", ")),
                )
                .into());
            }
            let start = Instant::now();
            let job = Job::Impact { scene: Box::new(spec), impactor, record_every: 1000, positions: false };
            // Progress on standard error (drawn only on a terminal): fraction of stop.t_max.
            let bar = ProgressBar::new(1000).with_style(
                ProgressStyle::with_template(
                    "scene [{elapsed_precise}] {bar:30} t/t_max {percent}%  (ETA to t_max {eta})",
                )
                .expect("valid template"),
            );
            let result = job.run_observed(&mut |f| bar.set_position((f.clamp(0.0, 1.0) * 1000.0) as u64));
            bar.finish_and_clear();
            let (o, _) = result?;
            let v = serde_json::json!({
                "e": o.get("e"), "beta": o.get("beta"), "mu": o.get("mu"),
                "contact_time": o.get("t_contact"), "energy_error": o.get("energy_error"),
                "wall_s": start.elapsed().as_secs_f64(), "observables": o,
            });
            let text = serde_json::to_string_pretty(&v)?;
            // Standard output first: a file that cannot be written does not lose the result.
            let shown = emit(&format!("{text}\n"));
            if let Some(p) = json {
                write_atomic(&p, &text).map_err(|e| ParamError::new("--json", e.to_string()))?;
            }
            shown?;
        }
        Command::Preset { preset } => {
            let (spec, flags) = match preset {
                Preset::ModelA { v, theta, a0, radius_over_d0, integrator, dt } => {
                    positive("--v", v)?;
                    positive("--a0", a0)?;
                    let m = Method::parse(&integrator).ok_or_else(|| {
                        ParamError::new(
                            "--integrator",
                            format!("unknown integrator `{integrator}` (rk4, velocity_verlet, forest_ruth, pefrl, respa<K>)"),
                        )
                    })?;
                    let dt = dt.unwrap_or(presets::model_a_dt(radius_over_d0));
                    positive("--dt", dt)?;
                    let flags = [
                        ("bodies[0].lattice.radius_over_d0", "--radius-over-d0"),
                        ("bodies[0].lattice", "--radius-over-d0"),
                        ("bodies[0].lattice.theta", "--theta"),
                    ];
                    (presets::model_a(v, theta, a0, radius_over_d0, m, dt), flags.to_vec())
                }
                Preset::Oblique { gamma_deg, v_n, n_disk, n_wall, roughness, seed } => {
                    if !(0.0..90.0).contains(&gamma_deg) {
                        return Err(
                            ParamError::new("--gamma-deg", format!("must be in [0, 90), got {gamma_deg}")).into()
                        );
                    }
                    positive("--v-n", v_n)?;
                    let flags = [
                        ("bodies[0].lattice.n", "--n-disk"),
                        ("bodies[0].lattice", "--n-disk"),
                        ("bodies[1].lattice.n", "--n-wall"),
                        ("bodies[1].lattice", "--n-wall"),
                        ("bodies[0].lattice.roughness", "--roughness"),
                        ("bodies[1].lattice.roughness", "--roughness"),
                    ];
                    (presets::oblique_ch4(gamma_deg.to_radians(), v_n, n_disk, n_wall, roughness, seed), flags.to_vec())
                }
            };
            // What a preset prints, `scene` runs: the scene's own checks (limits, lattice fields)
            // and a full build, with the scene fields that come from a flag named by the flag.
            let named = |e: ParamError| match flags.iter().find(|(field, _)| *field == e.name) {
                Some((_, flag)) => ParamError::new(*flag, e.reason),
                None => ParamError::new(e.name.clone(), format!("{} (in the preset's scene)", e.reason)),
            };
            spec.validate_run().map_err(named)?;
            match spec.build() {
                Err(restitution::error::SimError::Param(e)) => return Err(named(e).into()),
                Err(e) => return Err(format!("the preset's scene would be rejected: {e}").into()),
                Ok(_) => {}
            }
            emit(&format!("{}\n", serde_json::to_string_pretty(&spec)?))?;
        }
        Command::Theory(a) => theory_command(a)?,
        Command::Modes { nu, nmax, lmax, json } => {
            let table = restitution::modal::mode_table(nu, nmax, lmax)
                .map_err(|e| ParamError::new(format!("--{}", e.name), e.reason))?;
            let mut o = String::new();
            if json {
                line!(o, "{}", serde_json::to_string(&table)?);
            } else {
                line!(o, "ν = {}", table.nu);
                line!(o, "{:>4} {:>4} {:>22} {:>22}", "n", "l", "kR", "omega R/c");
                for m in &table.modes {
                    line!(o, "{:>4} {:>4} {:>22.15} {:>22.15}", m.n, m.l, m.kr, m.omega_r_over_c);
                }
            }
            emit(&o)?;
        }
        Command::LatticeModes { lattice, radius, n, seed, sliver_bonds, count, json } => {
            if n.is_some() && lattice != "random_sphere" {
                return Err(ParamError::new("--n", "only random_sphere is sized by --n").into());
            }
            if sliver_bonds.is_some() && lattice != "random_sphere" {
                return Err(ParamError::new("--sliver-bonds", "only random_sphere has Delaunay slivers").into());
            }
            if let Some(q) = sliver_bonds {
                if !(q > 0.0 && q <= 1.0) {
                    return Err(ParamError::new("--sliver-bonds", format!("a cell quality in (0, 1], got {q}")).into());
                }
            }
            use restitution::statics::modes::{lattice_modes, ModesLattice};
            let which = match lattice.as_str() {
                "fcc_sphere" => ModesLattice::FccSphere { radius_over_a: radius.unwrap_or(3.0) },
                "triangular_disk" => ModesLattice::TriangularDisk { radius_over_d0: radius.unwrap_or(10.0) },
                "random_sphere" => {
                    if radius.is_some() {
                        return Err(ParamError::new("--radius", "random_sphere is sized by --n, not --radius").into());
                    }
                    ModesLattice::RandomSphere { n: n.unwrap_or(800), seed, sliver_bonds }
                }
                other => {
                    return Err(ParamError::new(
                        "--lattice",
                        format!("`{other}`: must be `fcc_sphere`, `random_sphere` or `triangular_disk`"),
                    )
                    .into())
                }
            };
            let r = lattice_modes(which, count).map_err(|e| ParamError::new(format!("--{}", e.name), e.reason))?;
            let mut o = String::new();
            if json {
                line!(o, "{}", serde_json::to_string(&r)?);
            } else {
                line!(
                    o,
                    "{}: {} points, {} bonds, {} zero modes; ν = {:.6}, E = {:.6}, ρ = {:.6}, c_s = {:.6}, Zener {:.3}; continuum ({}) at R_eff = {:.5} R",
                    r.lattice, r.points, r.bonds, r.zero_modes, r.nu, r.e, r.rho, r.c_s, r.zener, r.continuum, r.r_eff
                );
                line!(o, "{:>5} {:>14} {:>14} {:>9}", "rank", "ωR/c_s", "continuum", "rel");
                for (k, m) in r.modes.iter().enumerate() {
                    let rel = m.omega_r_over_cs / m.continuum - 1.0;
                    line!(o, "{:>5} {:>14.6} {:>14.6} {:>+9.4}", k + 1, m.omega_r_over_cs, m.continuum, rel);
                }
            }
            emit(&o)?;
        }
        Command::VerifyCache { ids, fidelity, cache, sample, threads } => {
            let cases = resolve(&ids)?;
            let cache = Cache::at(cache);
            let cfg = RunConfig::new(fidelity.get());
            let pool = pool(threads)?;
            let mut bad = 0;
            emit(&format!(
                "{:<14} {:>7} {:>7} {:>7} {:>9}  result\n",
                "case", "planned", "cached", "checked", "rerun s"
            ))?;
            for (case, _) in &cases {
                let r = pool.install(|| restitution::harness::verify::verify_case(*case, &cfg, &cache, sample));
                let verdict = if r.mismatches.is_empty() {
                    "identical".to_string()
                } else {
                    format!("{} differ", r.mismatches.len())
                };
                let mut o = String::new();
                line!(
                    o,
                    "{:<14} {:>7} {:>7} {:>7} {:>9.1}  {verdict}",
                    case.id(),
                    r.planned,
                    r.cached,
                    r.checked,
                    r.rerun_s
                );
                for (label, what) in &r.mismatches {
                    line!(o, "    {label}: {what}");
                }
                emit(&o)?;
                bad += r.mismatches.len();
            }
            if bad > 0 {
                return Err(format!("{bad} rerun(s) differ from the cache").into());
            }
        }
        Command::Cache { action } => cache_command(action)?,
        Command::Plan { ids, fidelity, shards, cache } => {
            if !(1..=100_000).contains(&shards) {
                return Err(ParamError::new("--shards", format!("must be 1 to 100000, got {shards}")).into());
            }
            let cases = resolve(&ids)?;
            let cfg = RunConfig::new(fidelity.get());
            let costs = Cache::read_only(&cache);
            let work = shard_work(&cases, &cfg, &costs);
            let measured = work.iter().filter(|w| w.measured).count();
            let total: f64 = work.iter().map(|w| w.cost_s).sum();
            let mut o = String::new();
            line!(
                o,
                "{} runs at {} fidelity, {measured} with a recorded run time; {total:.0} s of CPU in all (one thread each)",
                work.len(),
                cfg.fidelity
            );
            let p = harness::shard::partition(&work, shards);
            let loads = harness::shard::loads(&work, &p);
            line!(o, "{:>6} {:>7} {:>12}", "shard", "runs", "CPU s");
            for (k, (ix, l)) in p.iter().zip(&loads).enumerate() {
                line!(o, "{:>6} {:>7} {:>12.0}", k + 1, ix.len(), l);
            }
            line!(o, "makespan (the longest shard): {:.0} s", loads.iter().cloned().fold(0.0, f64::max));
            line!(o, "predicted wall time, one run per core at a time (a prediction from recorded run times, not a measurement):");
            for cores in report::PREDICTED_CORES {
                let m = harness::shard::makespan(&work, cores);
                line!(o, "  {cores:>3} cores: {:>8.0} s ({:.1} min)", m, m / 60.0);
            }
            emit(&o)?;
        }
        Command::Bench { steps, repeats, json, c_kernel, c_net, ensemble } => {
            if !(1..=MAX_BENCH.0).contains(&steps) {
                return Err(ParamError::new("--steps", format!("must be 1 to {}, got {steps}", MAX_BENCH.0)).into());
            }
            if !(1..=MAX_BENCH.1).contains(&repeats) {
                return Err(ParamError::new("--repeats", format!("must be 1 to {}, got {repeats}", MAX_BENCH.1)).into());
            }
            if let Some(n) = ensemble.filter(|n| !(2..=64).contains(n)) {
                return Err(ParamError::new("--ensemble", format!("must be 2 to 64 impacts, got {n}")).into());
            }
            for (flag, p) in [("--c-kernel", &c_kernel), ("--c-net", &c_net)] {
                if let Some(p) = p.as_ref().filter(|p| !p.is_file()) {
                    return Err(ParamError::new(flag, format!("{} is not a file", p.display())).into());
                }
            }
            let mut r = restitution::bench::run(steps, repeats)?;
            if let (Some(bin), Some(net)) = (&c_kernel, &c_net) {
                r.c_kernel = Some(
                    restitution::bench::c_kernel(bin, net, repeats).map_err(|e| ParamError::new("--c-kernel", e))?,
                );
            }
            if let Some(n) = ensemble {
                r.ensemble = Some(
                    restitution::bench::ensemble_efficiency(n, repeats.min(5))
                        .map_err(|e| ParamError::new("--ensemble", e))?,
                );
            }
            let mut o = String::new();
            if json {
                line!(o, "{}", serde_json::to_string(&r).expect("serialisable"));
            } else {
                line!(
                    o,
                    "{:<28} {:<16} {:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>7} {:>10} {:>10} {:>8} {:>12} {:>9}",
                    "case",
                    "integrator",
                    "points",
                    "kernel",
                    "steps",
                    "ns/spring",
                    "sse2",
                    "floor",
                    "/floor",
                    "ns/pt-step",
                    "previous",
                    "speedup",
                    "pt-steps/s",
                    "contact"
                );
                for c in &r.cases {
                    line!(
                        o,
                        "{:<28} {:<16} {:>6} {:>6} {:>6} {:>9.3} {:>9.3} {:>9.3} {:>7.3} {:>10.3} {:>10.3} {:>8.3} {:>12.4e} {:>4.1}/{:<4.1}",
                        c.name,
                        c.integrator,
                        c.points,
                        c.kernel,
                        c.steps,
                        c.ns_per_spring,
                        c.ns_per_spring_sse2,
                        c.floor_ns_per_spring,
                        c.spring_to_floor,
                        c.ns_per_point_step,
                        c.ns_per_point_step_previous,
                        c.speedup,
                        c.point_steps_per_s,
                        100.0 * c.contact_share,
                        100.0 * c.contact_share_previous
                    );
                }
                line!(o, "ns/spring: the bond pass alone (current kernel; sse2: the previous kernel); floor: exact packed sqrt + div per spring at the current width, no memory traffic");
                line!(o, "ns/pt-step: whole steps, fused passes (previous: separate passes, sse2 kernel; same bits); contact: walls + contacts, % of a step now/previous");
                for (k, f) in &r.floors {
                    line!(o, "floor {k}: {f:.3} ns per spring (4236 springs)");
                }
                if let Some(s3) = &r.sphere3 {
                    line!(
                        o,
                        "3D FCC sphere ({} points, {} springs, {} steps): {:.3} ns per spring (scalar pass), {:.3} ns per point-step (velocity Verlet on the potential wall)",
                        s3.points,
                        s3.springs,
                        s3.steps,
                        s3.ns_per_spring,
                        s3.ns_per_point_step
                    );
                }
                if let Some(c) = &r.c_kernel {
                    line!(
                        o,
                        "C kernel `{}`: {:.3} ns per point-step, {:.2}× ours (model A, velocity Verlet)",
                        c.command,
                        c.ns_per_point_step,
                        c.ratio_to_ours
                    );
                }
                if let Some(e) = &r.ensemble {
                    line!(
                        o,
                        "ensemble of {} impacts ({}): {:.2} s on 1 thread, {:.2} s on 2, parallel efficiency {:.1} %",
                        e.runs,
                        e.scene,
                        e.t1_s,
                        e.t2_s,
                        100.0 * e.efficiency
                    );
                }
            }
            emit(&o)?;
        }
    }
    Ok(())
}

/// `restitution cache …` (`harness::store`).
fn cache_command(action: CacheAction) -> Res<()> {
    use restitution::harness::store;
    match action {
        CacheAction::Migrate { cache } => {
            let m = store::migrate_legacy(&cache)?;
            let mut o = String::new();
            line!(o, "folded {} run file(s) into {} store file(s) under {}", m.runs, m.files, cache.display());
            for (p, why) in &m.unreadable {
                line!(o, "left in place, unreadable: {}: {why}", p.display());
            }
            emit(&o)?;
            if !m.unreadable.is_empty() {
                return Err(format!("{} run file(s) could not be read", m.unreadable.len()).into());
            }
        }
        CacheAction::Merge { dirs, into } => {
            for d in &dirs {
                if !d.is_dir() {
                    return Err(ParamError::new("DIRS", format!("{} is not a directory", d.display())).into());
                }
            }
            let m = harness::shard::merge(&dirs, &into)?;
            emit(&format!(
                "merged {} shard director(ies) into {}: {} run(s) added, {} already held and identical, {} store file(s) written\n",
                dirs.len(),
                into.display(),
                m.added,
                m.identical,
                m.files
            ))?;
        }
        CacheAction::Compact { cache } => {
            let mut o = String::new();
            for p in store::files(&cache) {
                let (kept, _, damaged) = store::compact(&p, |_| true)?;
                line!(o, "{}: {kept} run(s), {damaged} damaged line(s) dropped", p.display());
            }
            emit(&o)?;
        }
        CacheAction::Gc { cache, dry_run } => {
            // What every case plans, by store file: (seed, label) -> the accepted keys.
            type Wanted = std::collections::HashMap<(u64, String), Vec<String>>;
            let mut wanted: std::collections::HashMap<PathBuf, Wanted> = Default::default();
            let hashes: Vec<&str> = std::iter::once(harness::SIM_HASH)
                .chain(harness::EQUIVALENT_SIM_HASHES.iter().map(|(h, _)| *h))
                .collect();
            for case in reproductions::all() {
                let ns = harness::run_namespace(case);
                for f in [Fidelity::Quick, Fidelity::Full] {
                    let cfg = RunConfig::new(f);
                    let file = cache.join(&ns).join(store::file_name(f));
                    let w = wanted.entry(file).or_default();
                    for spec in case.runs(&cfg) {
                        let keys = hashes.iter().map(|h| Cache::key_with(h, &ns, &cfg, &spec));
                        w.entry((cfg.seed, spec.label.clone())).or_default().extend(keys);
                    }
                }
            }
            let mut o = String::new();
            let mut total = 0;
            for p in store::files(&cache) {
                let w = wanted.get(&p);
                let keep = |r: &harness::RunRecord| {
                    w.and_then(|w| w.get(&(r.seed, r.label.clone()))).is_some_and(|keys| keys.contains(&r.key))
                };
                let (kept, dropped) = if dry_run {
                    let loaded = store::parse(&std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))?);
                    let kept = loaded.runs.values().filter(|r| keep(r)).count();
                    (kept, loaded.runs.len() - kept)
                } else {
                    let (k, d, _) = store::compact(&p, keep)?;
                    (k, d)
                };
                if dropped > 0 {
                    line!(
                        o,
                        "{}: {dropped} run(s) no case plans{}, {kept} kept",
                        p.display(),
                        if dry_run { " (dry run)" } else { " dropped" }
                    );
                }
                total += dropped;
            }
            line!(o, "{total} run(s) {}", if dry_run { "would be dropped" } else { "dropped" });
            emit(&o)?;
        }
    }
    Ok(())
}

/// The runs of `cases` at `cfg` with their costs from `costs` (`harness::shard::work`).
fn shard_work(
    cases: &[(&'static dyn Reproduction, ReferenceData)],
    cfg: &RunConfig,
    costs: &Cache,
) -> Vec<harness::shard::Work> {
    let plans: Vec<harness::Plan> = cases.par_iter().map(|(c, _)| harness::Plan::of(*c, cfg)).collect();
    let list: Vec<(&dyn Reproduction, &harness::Plan)> = cases.iter().map(|(c, _)| *c).zip(&plans).collect();
    harness::shard::work(&list, costs)
}

/// `restitution run … --shard I/N`: computes the runs of shard I (`harness::shard`) that neither
/// the cache nor the costs' store holds, stores them in the cache, and prints what was done; no
/// reduction.
fn run_shard(
    cases: &[(&'static dyn Reproduction, ReferenceData)],
    cfg: &RunConfig,
    cache: &Cache,
    costs: &Cache,
    shard: harness::shard::ShardId,
    threads: Option<usize>,
) -> Res<()> {
    let work = shard_work(cases, cfg, costs);
    let parts = harness::shard::partition(&work, shard.count);
    let mine = &parts[shard.index - 1];
    let expected: f64 = mine.iter().map(|&i| work[i].cost_s).sum();
    // A run either store holds is not computed again (the costs' store is usually the committed
    // results/, which the merge folds the shard into).
    let held = |w: &harness::shard::Work| {
        cache.lookup(&w.ns, cfg, &w.spec).is_some() || costs.lookup(&w.ns, cfg, &w.spec).is_some()
    };
    let todo: Vec<&harness::shard::Work> = mine.iter().map(|&i| &work[i]).filter(|w| !held(w)).collect();
    let bar = ProgressBar::new(todo.len() as u64).with_style(
        ProgressStyle::with_template("{prefix} [{elapsed_precise}] {bar:30} {pos}/{len} runs  {msg}")
            .expect("valid template"),
    );
    bar.set_prefix(format!("shard {}/{}", shard.index, shard.count));
    let start = Instant::now();
    let failed = pool(threads)?.install(|| {
        todo.par_iter()
            .map(|w| {
                let r = cache.run(&w.ns, cfg, w.spec.clone());
                bar.set_message(w.spec.label.clone());
                bar.inc(1);
                usize::from(r.result.is_err())
            })
            .sum::<usize>()
    });
    bar.finish_and_clear();
    emit(&format!(
        "shard {}/{}: {} of {} runs ({expected:.0} s of CPU expected); {} computed ({failed} ended in an error, \
         stored as such), {} already stored; {:.1} s elapsed\n",
        shard.index,
        shard.count,
        mine.len(),
        work.len(),
        todo.len(),
        mine.len() - todo.len(),
        start.elapsed().as_secs_f64()
    ))?;
    Ok(())
}
