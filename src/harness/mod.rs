//! The reproduction harness: one [`Reproduction`] per figure of the dissertation, run at
//! two fidelities, reduced to data series, compared with `reference-data/<id>.json`.
//!
//! The pieces, in the order a case goes through them (argmin's split of problem, solver
//! and executor):
//!
//! * a case ([`Reproduction`]) declares its id, its claim, the runs ([`RunSpec`]) it needs
//!   at a [`Fidelity`], and how their [`Observables`] reduce to an [`Outcome`] (series with
//!   mean, standard deviation and standard error; fitted parameters; theory curves);
//! * the executor ([`execute`]) runs the runs in parallel (results in input order, so
//!   identical whatever the thread count), one [`cache`] file per run, so an interrupted
//!   sweep resumes where it stopped;
//! * [`reference`] loads and strictly validates the reference data, [`predicate`] is the
//!   small language of qualitative claims, [`verdict`] turns an outcome, its bootstrap
//!   replicates ([`bootstrap`]) and its reference into `reproduced` / `inconclusive` /
//!   `deviates` / `not-run` per entry;
//! * [`discrepancy`] lists where the dissertation's numbers do not fit together and how
//!   we read them; the report prints them.

pub mod bootstrap;
pub mod cache;
pub mod discrepancy;
pub mod economy;
pub mod jobs;
pub mod predicate;
pub mod reference;
pub mod shard;
pub mod stats;
pub mod store;
pub mod verdict;
pub mod verify;

pub use cache::{Cache, RunRecord};
pub use discrepancy::Discrepancy;
pub use jobs::Job;
pub use reference::{Entry, ReferenceData, Source};
pub use stats::{round_sig, sig_figs_for, Point, Series};
pub use verdict::{EntryResult, Verdict};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// A hash of the simulator's source (everything under `src/` that can change a run), set
/// by `build.rs`; part of every cache key.
pub const SIM_HASH: &str = env!("RESTITUTION_SIM_HASH");

/// Earlier simulator hashes whose every run the current simulator reproduces bit for bit,
/// each with the change that separates it from its successor and how that was checked. A
/// cached run keyed with one of them is used as if it had been keyed with [`SIM_HASH`].
///
/// An entry belongs here only when the change cannot alter any job that the older simulator
/// could be given, or alters only jobs outside the committed cache (new input checks that
/// every committed job is shown to pass): a new option whose default keeps the old code path (and whose default is
/// left out of the job's JSON, so the old jobs serialise unchanged), or a refactor of that
/// path that performs the same floating-point operations in the same order. Anything else
/// must change the hash and rerun. `restitution verify-cache` reruns a sample of the cached
/// runs and compares them with the cache bit for bit; run it after adding an entry.
pub const EQUIVALENT_SIM_HASHES: &[(&str, &str)] = &[
    (
        "37f86177bcf47e63",
        "3737bce8 (2026-12-13): forces::surface::FoldRule added (default `nearest` = Eq 1.15 as before, \
     left out of the scene JSON); the nearest-spring classification moved into \
     SurfaceContact::pair_with with the same operations. Checked by the property test \
     facing_equals_nearest_where_nearest_holds and by `restitution verify-cache` over every \
     case with cached runs.",
    ),
    (
        "a4ea7282d67798ca",
        "the simulator of 3737bce8 before the review commit 46bfba8e: that review edited only the unit-test \
     module of src/forces/surface.rs (hash 201c09f416d8126b), and build.rs since then leaves \
     unit-test modules out of the hash; no other line under the hashed files changed \
     (`git diff 32121bbf -- src/` outside `mod tests`). Checked by `restitution verify-cache`.",
    ),
    (
        "201c09f416d8126b",
        "the review commit 46bfba8e (2026-12-13): the hash with its unit-test edits in \
     src/forces/surface.rs; the same non-test code as a4ea7282d67798ca.",
    ),
    (
        "2a9ab3ba47c146ea",
        "before r-RESPA (9bad7907, 2026-12-14): integrate::Method::Respa and the Dynamics slow/fast split \
     were added (a new variant and default trait methods; velocity Verlet, Forest–Ruth, PEFRL \
     and RK4 step as before); forces::Model's acceleration scaling moved into a helper with \
     the same operations. Checked by `restitution verify-cache`.",
    ),
    (
        "d0df7cb5fffb46d3",
        "r-RESPA before its input check (94dc8a01): SceneSpec::validate now rejects \
     `integrator.respa.inner` = 0; no valid scene runs differently.",
    ),
    (
        "1b2cf6be7c59f99a",
        "the review commit 7af308db (2026-12-14): forces::Model::accumulate and the r-RESPA fast forces share one \
     helper for the walls and contacts, with the same additions in the same order. Checked by \
     `restitution verify-cache`.",
    ),
    (
        "30201cae8632f06a",
        "before the bad-input checks (2026-12-21): SceneSpec::validate adds limits (points, \
     interactions; validate_run: steps), lattice fields, stop.after < t_max, energy_bound > 0; \
     run_impact first rejects an impactor that can never reach the wall or starts with a \
     potential wall holding over 1e-4 of its kinetic energy; the relative energy error has a floor of 1e-12 c² per unit mass; \
     a NaN state at t_max is a blow-up rather than no separation; SpringLaw, DiskOptions and \
     Method reject unknown fields; model B's root scan starts lower only outside \
     -0.97 < ν < 0.94 and refines its step only above ν = 1/2. Every committed scene passes \
     the new checks (test own_scenes), their energies are far above the floor, and \
     `restitution verify-cache` reproduced a sample of every case's runs bit for bit.",
    ),
    (
        "27d4da0151317518",
        "before the options for Ch. 4–5's unstated choices (2026-12-21): random_disk gains \
     roughness_draw and roughness_seed, random_rect roughness_draw and surface, surface_contact \
     ends; each default (redraw, none, chain, vertex) keeps the old code path and is left out \
     of the scene JSON, so every job serialises as before (test reading_options). Checked by \
     `restitution verify-cache` over every case.",
    ),
    (
        "ec6df91435ceeebc",
        "before the review of 2026-12-21: random_rect and random_rect_hull share random_rect_with \
     (the same checks, point draws and roughening in the same order), and a non-finite final \
     energy builds its BlowUp through Sim::blow. Checked by `restitution verify-cache` over \
     every case.",
    ),
    (
        "17cc7b02f18d6c5d",
        "before the aspect-ratio check of 2026-12-22: random_rect counts its sides' points in floating      point and rejects a width/height that needs more side points than `n` before converting      (at width = 1e-300 R the integer count wrapped and the allocation overflowed); for every      rectangle the old code built, the counts and every later operation are the same. Checked      by `restitution verify-cache` over every case.",
    ),
    (
        "19e92e3b0bd57008",
        "before `stop.until_quiet` (2026-12-22): a new stop-rule option (default false, left out of the \
     scene JSON) that continues a run until `stop.after` R/c pass without contact and counts the \
     later contacts (ImpactRecord::recontact, observables only when the option is set); with \
     the default the loop takes the same branches and performs the same floating-point \
     operations (test recontact). Checked by `restitution verify-cache` over every case.",
    ),
    (
        "289ffc53c951c0f5",
        "before the fused steps and the AVX spring pass (2026-12-22): velocity Verlet, Forest–Ruth, \
     PEFRL and RK4 fold the force buffer's zeroing and the inverse-mass scaling into their kick \
     and drift passes (Dynamics::inverse_masses/add_forces), and the spring pass runs four \
     springs per packed AVX square root and division with the first end's force kept in a \
     register; every operation is the previous one, in its order, so the bits are the same \
     (tests fused and packed_pass_is_bit_identical_to_the_scalar_reference). Checked by \
     `restitution verify-cache` over every case.",
    ),
    (
        "5ef95f54823a4ce7",
        "before the dimension-generic core (2026-12-25): Lattice<D>, Springs<D>, Model<D>, the potential \
     wall and body forces in D dimensions, with D = 2 the default and every 2D scene building the same \
     types as before (the packed SSE2/AVX spring pass stays 2D; the generic scalar pass, the energy \
     and the kinetic energy perform the previous operations in their order for D = 2, test \
     three_dimensional_springs_are_minus_the_energy_gradient_and_conserve_momentum); new 3D modules \
     (lattice::fcc, lattice::random3, statics::modes, statics::bar, scene::sphere, \
     measure::contact::contact_envelope, Job::SphereDrop) that no 2D job calls. Checked by \
     `restitution verify-cache` over every case.",
    ),
    (
        "0e860393d80e7fb2",
        "before Job::LatticeModes (2026-12-25): a new job kind for the free modes of a lattice \
     (statics::modes::ModesLattice gains serde derives); every other job runs the same code. \
     Checked by `restitution verify-cache` over every case.",
    ),
    (
        "d2d4be9fa62b7774",
        "before `cargo fmt` of 2026-12-25: statics::modes and the sphere code reformatted (lines \
     split and joined), no token changed. Checked by `restitution verify-cache` over every case.",
    ),
    (
        "98e6cec2e50f2f32",
        "before the 3D oblique impact of 2026-12-25: forces::facets and Model::facet_contacts \
     (empty in every earlier scene), Fault::FacetPenetration, lattice::slab3, random_bar3 through \
     random_box (face share 0.5, no gap: the same draws), RigidMotion::of through of_points and \
     drop_sphere's loop moved into run_until_separation (the same operations), Job::SphereOblique. \
     Checked by `restitution verify-cache all --quick --sample 1` and `--full --sample 1`: every \
     case identical.",
    ),
    (
        "939eba60340a930b",
        "before the sliver bonds of 2026-12-25: lattice::bond_slivers (used by no case), \
     ModesLattice::RandomSphere's sliver_bonds (None, left out of the JSON: every key unchanged). \
     Checked by `restitution verify-cache all --quick --sample 1` and `--full --sample 1`: every \
     case identical.",
    ),
    (
        "acce6e4fa2f154a2",
        "before the facet contact's scratch of 2026-12-25: FacetContact keeps its binning cursor \
     between calls instead of allocating it per call, and keeps the nearest triangle's offset \
     p − q instead of recomputing it (the same operations). Checked by `restitution verify-cache \
     all --quick --sample 1` and `--full --sample 1`: every case identical.",
    ),
];

/// The rustc that built this binary (for the provenance footer).
pub const RUSTC_VERSION: &str = env!("RESTITUTION_RUSTC_VERSION");

/// How faithfully a case is run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// Small and fast: what `cargo test --release` runs (≲ 30–60 s a case on 2 cores).
    Quick,
    /// The dissertation's own sizes and sample counts.
    Full,
}

impl Fidelity {
    /// `quick` or `full`.
    pub fn name(self) -> &'static str {
        match self {
            Fidelity::Quick => "quick",
            Fidelity::Full => "full",
        }
    }
}

impl std::fmt::Display for Fidelity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What a case is asked to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunConfig {
    /// Fidelity.
    pub fidelity: Fidelity,
    /// Override of the number of samples per point (orientations, lattices, thermal states),
    /// where the case has samples; `None` = the fidelity's own count.
    pub samples: Option<usize>,
    /// Base seed; each run derives its own from it (cases document how).
    pub seed: u64,
}

impl RunConfig {
    /// The fidelity's defaults with base seed 1.
    pub fn new(fidelity: Fidelity) -> Self {
        Self { fidelity, samples: None, seed: 1 }
    }

    /// `samples` if overridden, else `default`.
    pub fn samples_or(&self, default: usize) -> usize {
        self.samples.unwrap_or(default).max(1)
    }
}

/// Named scalar results of one run (e.g. `e`, `t_contact`, `energy_error`), in the crate's
/// units. Missing names mean "undefined for this run" (β of a normal impact).
pub type Observables = BTreeMap<String, f64>;

/// Named arrays of one run (a force–deformation trace, final positions), for the cases
/// that draw more than scalars. Kept small: a job subsamples its traces (≲ 2000 entries).
pub type Arrays = BTreeMap<String, Vec<f64>>;

/// One independent run of a case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunSpec {
    /// Unique within the case and stable across fidelities (`R20_v0.05_th1`): the cache
    /// file name.
    pub label: String,
    /// The coordinates the reduction groups by (`R_over_d0`, `v`, `theta`, `sample`).
    pub coords: BTreeMap<String, f64>,
    /// What to run.
    pub job: Job,
}

impl RunSpec {
    /// Coordinate `name` (NaN if the case did not set it).
    pub fn coord(&self, name: &str) -> f64 {
        self.coords.get(name).copied().unwrap_or(f64::NAN)
    }
}

/// A run's result as the reduction sees it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// The run (shared: reductions that select runs clone them without copying scenes).
    pub spec: Arc<RunSpec>,
    /// Its observables, or why it failed (a blow-up is an answer, not a number). Shared, so
    /// that the bootstrap's replicates move runs without copying them.
    pub result: Result<Arc<Observables>, String>,
    /// Its arrays (empty when it failed or the job records none), shared likewise.
    #[serde(default)]
    pub arrays: Arc<Arrays>,
    /// Wall time of the run itself (one thread), s; 0 for nothing measured.
    pub wall_s: f64,
    /// Whether it came from the cache.
    pub cached: bool,
}

impl RunResult {
    /// Observable `name`, if the run succeeded and defined it.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.result.as_ref().ok().and_then(|o| o.get(name).copied())
    }

    /// Array `name`, if the run succeeded and recorded it.
    pub fn array(&self, name: &str) -> Option<&[f64]> {
        self.arrays.get(name).map(Vec::as_slice)
    }
}

/// A fitted parameter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitParam {
    /// Best value.
    pub value: f64,
    /// One-sigma standard error.
    pub stderr: f64,
}

/// A curve to draw with the data (a fitted theory), as sampled points.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Curve {
    /// Legend text.
    pub name: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// Draw as unconnected dots (positions, a scatter of samples) instead of a line.
    #[serde(default)]
    pub dots: bool,
}

impl Curve {
    /// A line through `(x, y)` in the given order (a loop stays a loop).
    pub fn line(name: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Curve { name: name.into(), x, y, dots: false }
    }

    /// Unconnected dots at `(x, y)`.
    pub fn dots(name: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Curve { name: name.into(), x, y, dots: true }
    }
}

/// What a case's reduction returns.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// Reduced series (mean, sd, se over samples at each x).
    pub series: Vec<Series>,
    /// Fitted parameters, by name.
    pub fits: BTreeMap<String, FitParam>,
    /// Other scalar quantities a reference band can check, by name.
    pub values: BTreeMap<String, f64>,
    /// Curves to draw (theory with fitted parameters).
    pub curves: Vec<Curve>,
    /// Axis labels and scales for the plot.
    pub plot: PlotSpec,
    /// Notes for the report (what was done, what could not be done).
    pub notes: Vec<String>,
    /// Quantities the case cannot compute yet, and why (a missing dependency). Their
    /// entries are `not-run` with this reason, in the report and in the tests; no other
    /// entry may be `not-run` in a test. Keys are the quantity of a band entry, or the entry's
    /// own name for a predicate claim.
    pub pending: BTreeMap<String, String>,
    /// Quantities that take discrete values (an argmax over a grid): their verdict interval is
    /// the central 95 % of the bootstrap distribution, not value ± 2 se.
    #[serde(default)]
    pub discrete: std::collections::BTreeSet<String>,
    /// Bar charts of effects (tornado charts), drawn and tabulated by the report; each bar's
    /// `se` is filled by the harness's bootstrap over the case's unit ([`bootstrap`]).
    #[serde(default)]
    pub bars: Vec<BarChart>,
}

/// A chart of labelled effects with standard errors: a tornado chart, the bars sorted by size.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BarChart {
    /// Short name: the figure is `figures/<case>_<name>.svg`.
    pub name: String,
    /// What the bars measure, with unit (the axis label).
    pub quantity: String,
    /// The bars, in the case's order.
    pub bars: Vec<Bar>,
    /// Reference values drawn as vertical lines (the gap to the dissertation's value), by label.
    #[serde(default)]
    pub marks: Vec<(String, f64)>,
}

/// One bar of a [`BarChart`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Bar {
    /// What was changed.
    pub label: String,
    /// The effect.
    pub value: f64,
    /// Its standard error (the bootstrap's, filled by the harness), if known.
    #[serde(default)]
    pub se: Option<f64>,
}

impl Outcome {
    /// Fills each bar's `se` with the sd of that bar over the bootstrap replicates `reps`
    /// (the same chart and label, finite values; at least [`verdict::MIN_REPLICATES`] of them).
    pub fn bars_se_from(&mut self, reps: &[Option<Outcome>]) {
        for chart in &mut self.bars {
            for bar in &mut chart.bars {
                let v: Vec<f64> = reps
                    .iter()
                    .flatten()
                    .filter_map(|o| o.bars.iter().find(|c| c.name == chart.name))
                    .filter_map(|c| c.bars.iter().find(|b| b.label == bar.label).map(|b| b.value))
                    .filter(|v| v.is_finite())
                    .collect();
                if v.len() >= verdict::MIN_REPLICATES {
                    bar.se = bootstrap::sd(&v);
                }
            }
        }
    }
}

/// How the report draws a case.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlotSpec {
    /// x-axis label (with unit).
    pub x_label: String,
    /// y-axis label (with unit).
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis (Fig 2.8's log–log plot).
    #[serde(default)]
    pub log_y: bool,
    /// Equal scales on both axes, in a square frame (a configuration of points).
    #[serde(default)]
    pub square: bool,
    /// Names of the series to draw (all when empty): series on other scales or axes stay
    /// in the tables.
    #[serde(default)]
    pub series: Vec<String>,
}

/// A quantity named by a band entry: a value, or the value of a fit.
impl Outcome {
    /// The value named `name`: first among `values`, then among `fits`.
    pub fn quantity(&self, name: &str) -> Option<f64> {
        self.values.get(name).copied().or_else(|| self.fits.get(name).map(|f| f.value))
    }
}

/// An error of the harness (bad reference data, unknown case, cache I/O).
#[derive(Debug, thiserror::Error)]
pub enum HarnessError {
    /// A reference-data file (or other input file) is malformed.
    #[error("{file}: field `{field}`: {reason}")]
    Input {
        /// The file.
        file: PathBuf,
        /// The field (JSON path).
        field: String,
        /// What is wrong.
        reason: String,
    },
    /// No case has this id.
    #[error("unknown reproduction `{0}` (see `restitution list`)")]
    UnknownCase(String),
    /// Reading or writing a file failed.
    #[error("{path}: {reason}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        reason: String,
    },
    /// A case's reduction could not proceed.
    #[error("{id}: {reason}")]
    Reduce {
        /// The case.
        id: String,
        /// Why.
        reason: String,
    },
}

/// One figure of the dissertation, reproduced. See the module docs for the life of a case
/// and `reproductions/` for the cases.
pub trait Reproduction: Sync {
    /// The id, e.g. `fig2_05`: file stem of the case, its reference JSON and its snapshot.
    fn id(&self) -> &'static str;
    /// A short title ("Contact time vs impact speed, model A").
    fn title(&self) -> &'static str;
    /// The dissertation's claim, in one sentence.
    fn claim(&self) -> &'static str;
    /// The runs at this configuration. Labels must be unique.
    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec>;
    /// Reduces the runs (in the order of [`Reproduction::runs`]) to an outcome.
    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError>;
    /// The run pool this case shares with others (`ch4_oblique`), or `None` (the default)
    /// for runs of its own.
    ///
    /// Cases whose figures come from the same simulations (Figs 4.5–4.7 plot e and β of one
    /// set of impacts) name one pool: a run is then cached under `results/pool/<pool>/` and
    /// keyed on the pool instead of the case id, and within one process it is computed once
    /// and handed to every case that asks for it ([`Cache::run`]). Inside a pool a label
    /// must always name the same job; a different job under a known label is rerun.
    fn pool(&self) -> Option<&'static str> {
        None
    }
    /// How many runs may fail, and why ([`FailureBound`]); the harness checks it as the entry
    /// [`FAILED_RUNS`] of every case (a reference entry of that name, with source `harness`,
    /// overrides the bound). Default: none may fail.
    fn failure_bound(&self, runs: usize) -> FailureBound {
        let _ = runs;
        FailureBound::none()
    }
    /// The run coordinate that numbers the case's independent samples (lattice, orientation or
    /// thermal seed), resampled jointly across every x by the bootstrap ([`bootstrap`]).
    /// Default `sample`; a case whose runs lack the coordinate (or have one value of it) is
    /// deterministic: its entries have se 0, stated.
    fn resample_unit(&self) -> Option<&'static str> {
        Some("sample")
    }
    /// Estimated run time of the full tier, s (summed per-run wall times on one thread, as
    /// [`CaseResult::wall_s`] counts them), for cases whose full runs are too long to keep in
    /// the cache: measured per-run time × number of runs, derived in the module doc. REPORT.md's
    /// budget uses it where no full run is cached. `None` (default): not estimated.
    fn full_cost_estimate_s(&self) -> Option<f64> {
        None
    }
}

/// The name of the harness's failed-run entry, present in every case.
pub const FAILED_RUNS: &str = "failed_runs";

/// How many of a case's runs may fail, and why.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FailureBound {
    /// Most failed runs accepted.
    pub max: usize,
    /// Why.
    pub why: String,
}

impl FailureBound {
    /// None may fail: a failed run is a fault of the simulator or of the scene.
    pub fn none() -> Self {
        Self {
            max: 0,
            why: "a failed run (a blow-up, a penetration, an energy error over its bound) is a fault of the \
                  model or the scene; the text reports none"
                .into(),
        }
    }

    /// All `runs` may fail, because `why` (a study that steps beyond each method's limit).
    pub fn all(runs: usize, why: &str) -> Self {
        Self { max: runs, why: why.into() }
    }
}

/// A case's run plan at one configuration, built once and handed to every consumer (the cache
/// lookup, the budget, the executor, the progress bar).
#[derive(Clone, Debug)]
pub struct Plan {
    /// The configuration.
    pub cfg: RunConfig,
    /// The runs, in the case's order.
    pub specs: Vec<RunSpec>,
}

impl Plan {
    /// `case`'s runs at `cfg`.
    pub fn of(case: &dyn Reproduction, cfg: &RunConfig) -> Self {
        Self { cfg: *cfg, specs: case.runs(cfg) }
    }
}

/// Whether the case's runs are the same at both fidelities (quick = full).
pub fn same_at_both_fidelities(case: &dyn Reproduction, seed: u64) -> bool {
    let at = |f| Plan::of(case, &RunConfig { seed, ..RunConfig::new(f) });
    same_plans(&at(Fidelity::Quick), &at(Fidelity::Full))
}

/// Whether two plans of one case (its quick and full ones) list the same runs.
pub fn same_plans(a: &Plan, b: &Plan) -> bool {
    a.specs == b.specs
}

/// The cache namespace of a case's runs: `pool/<pool>` for a pooled case, else its id.
pub fn run_namespace(case: &dyn Reproduction) -> String {
    match case.pool() {
        Some(p) => format!("pool/{p}"),
        None => case.id().to_string(),
    }
}

/// Normalises an id: `fig4.6`, `fig4_6`, `Fig4_06` all give `fig4_06`; `None` if it does
/// not look like `fig<chapter>.<number>`. Cases that are not figures of the dissertation
/// (the work–precision and stability studies) have ids of the form
/// `<prefix>_<name>` in lower-case letters, digits and underscores, starting with a letter
/// (`wp_model_a`, `stability_dt`); they are returned lower-cased.
pub fn normalize_id(id: &str) -> Option<String> {
    let s = id.trim().to_ascii_lowercase();
    if let Some(rest) = s.strip_prefix("fig") {
        let (ch, num) = rest.split_once(['.', '_'])?;
        let ch: u32 = ch.parse().ok()?;
        let num: u32 = num.parse().ok()?;
        return Some(format!("fig{ch}_{num:02}"));
    }
    let (prefix, name) = s.split_once('_')?;
    let word = |w: &str| !w.is_empty() && w.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
    (prefix.starts_with(|c: char| c.is_ascii_lowercase()) && word(prefix) && word(name)).then_some(s)
}

/// Everything one execution of a case produced.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CaseResult {
    /// Case id.
    pub id: String,
    /// Fidelity.
    pub fidelity: Fidelity,
    /// The configuration.
    pub config: RunConfig,
    /// Verdict per reference entry.
    pub entries: Vec<EntryResult>,
    /// Fitted parameters.
    pub fits: BTreeMap<String, FitParam>,
    /// The reduced series.
    pub series: Vec<Series>,
    /// The full outcome (curves, notes, plot spec).
    pub outcome: Outcome,
    /// Runs that failed: label and reason (every one, also where failures are expected).
    pub failures: Vec<(String, String)>,
    /// How many may fail and why.
    #[serde(default = "FailureBound::none")]
    pub failure_bound: FailureBound,
    /// Sum of the runs' own wall times (each on one thread), s: the cost of the case.
    pub wall_s: f64,
    /// Wall time of this execution (cached runs cost nothing), s.
    pub elapsed_s: f64,
    /// Runs taken from the cache.
    pub cached_runs: usize,
    /// Runs in total.
    pub total_runs: usize,
    /// Simulator hash the runs were made with.
    pub sim_hash: String,
}

impl CaseResult {
    /// How many entries read `v`, and how many of those are declared known deviations.
    pub fn count(&self, v: Verdict) -> (usize, usize) {
        let of: Vec<&EntryResult> = self.entries.iter().filter(|e| e.verdict == v).collect();
        (of.len(), of.iter().filter(|e| e.known_deviation.is_some()).count())
    }

    /// The case's overall verdict, counting all verdicts: `reproduced` when every entry is;
    /// `deviates` when an undeclared entry deviates, or when no entry but the harness's
    /// [`FAILED_RUNS`] is reproduced and one deviates; `inconclusive` when every entry is; otherwise `partly reproduced`. Then the
    /// counts: `partly reproduced: 7 reproduced, 2 inconclusive, 3 deviate (declared)`.
    pub fn overall(&self) -> String {
        let (ok, _) = self.count(Verdict::Reproduced);
        let (inc, inc_declared) = self.count(Verdict::Inconclusive);
        let (dev, dev_declared) = self.count(Verdict::Deviates);
        let (not_run, _) = self.count(Verdict::NotRun);
        let n = self.entries.len();
        // The harness's failed-run check is not a claim of the text: a case whose only
        // reproduced entry is that count has reproduced nothing.
        let claims_ok =
            self.entries.iter().filter(|e| e.verdict == Verdict::Reproduced && e.name != FAILED_RUNS).count();
        let label = if ok == n {
            "reproduced"
        } else if dev > dev_declared || (claims_ok == 0 && dev > 0) {
            "deviates"
        } else if inc == n {
            "inconclusive"
        } else {
            "partly reproduced"
        };
        let mut parts = vec![format!("{ok} reproduced")];
        if inc > 0 {
            parts.push(if inc_declared > 0 {
                format!("{inc} inconclusive ({inc_declared} declared deviations)")
            } else {
                format!("{inc} inconclusive")
            });
        }
        if dev > 0 {
            let undeclared = dev - dev_declared;
            parts.push(match (dev_declared, undeclared) {
                (_, 0) => format!("{dev} deviate (declared)"),
                (0, _) => format!("{dev} deviate (undeclared)"),
                (d, u) => format!("{dev} deviate ({d} declared, {u} undeclared)"),
            });
        }
        if not_run > 0 {
            parts.push(format!("{not_run} not run"));
        }
        format!("{label}: {}", parts.join(", "))
    }

    /// The overall label alone (`reproduced`, `partly reproduced`, `inconclusive`, `deviates`).
    pub fn label(&self) -> String {
        self.overall().split(':').next().unwrap_or_default().to_string()
    }

    /// The `--json` shape: `{"id", "fidelity", "entries": [{"name", "value", "band", "verdict"}],
    /// "fits": {name: {"value", "stderr"}}, "series": [...], "wall_s"}`.
    pub fn summary_json(&self) -> serde_json::Value {
        serde_json::json!({
            "id": self.id,
            "fidelity": self.fidelity,
            "overall": self.overall(),
            "entries": self.entries.iter().map(|e| serde_json::json!({
                "name": e.name, "value": e.value, "se": e.se, "se_from": e.se_from, "interval": e.interval,
                "band": e.band, "verdict": e.verdict, "known_deviation": e.known_deviation,
                "samples_to_resolve": e.samples_to_resolve, "detail": e.detail,
            })).collect::<Vec<_>>(),
            "fits": self.fits,
            "series": self.series,
            "failures": self.failures,
            "failure_bound": self.failure_bound,
            "total_runs": self.total_runs,
            "cached_runs": self.cached_runs,
            "wall_s": self.wall_s,
        })
    }
}

/// Whether every run of `case` at `cfg` is in `cache` with a matching key (made by this
/// simulator from the same job): executing it then costs only the reduction.
pub fn fully_cached(case: &dyn Reproduction, plan: &Plan, cache: &Cache) -> bool {
    cache.root().is_some() && cache.missing(&run_namespace(case), &plan.cfg, &plan.specs).is_empty()
}

/// The cached run time of one case at one fidelity (see [`cached_costs`]).
#[derive(Clone, Debug, PartialEq)]
pub struct CachedCost {
    /// Case id.
    pub id: String,
    /// Summed wall times of the case's cached runs not already counted for an earlier case
    /// of the same pool, s (each run on one thread).
    pub seconds: f64,
    /// Runs of the case.
    pub runs: usize,
    /// Of them, runs not in the cache (made with this simulator).
    pub missing: usize,
}

/// What the cached runs of `cases` cost at `cfg`: per case, the summed per-run wall times.
/// A pooled run is counted once, for the first case (in the order given) that uses it, so the
/// costs add up to the tier's total.
pub fn cached_costs(cases: &[(&dyn Reproduction, &Plan)], cache: &Cache) -> Vec<CachedCost> {
    let mut seen = std::collections::BTreeSet::new();
    cases
        .iter()
        .map(|(case, plan)| {
            let ns = run_namespace(*case);
            let (cfg, specs) = (&plan.cfg, &plan.specs);
            let (mut seconds, mut missing) = (0.0, 0);
            for spec in specs {
                match cache.lookup(&ns, cfg, spec) {
                    Some(rec) => {
                        if seen.insert((ns.clone(), spec.label.clone())) {
                            seconds += rec.wall_s;
                        }
                    }
                    None => missing += 1,
                }
            }
            CachedCost { id: case.id().to_string(), seconds, runs: specs.len(), missing }
        })
        .collect()
}

/// Runs a case: its runs in parallel through `cache` (on the current rayon pool), then
/// the reduction, its bootstrap replicates, then the comparison with `reference`. `progress`
/// is called once per finished run (from worker threads).
///
/// A failed run does not stop the others; the reduction sees it as an error.
pub fn execute(
    case: &dyn Reproduction,
    reference: &ReferenceData,
    cfg: &RunConfig,
    cache: &Cache,
    progress: &(dyn Fn(&RunResult) + Sync),
) -> Result<CaseResult, HarnessError> {
    execute_plan(case, reference, &Plan::of(case, cfg), cache, progress)
}

/// [`execute`] on a plan already built ([`Plan::of`]).
pub fn execute_plan(
    case: &dyn Reproduction,
    reference: &ReferenceData,
    plan: &Plan,
    cache: &Cache,
    progress: &(dyn Fn(&RunResult) + Sync),
) -> Result<CaseResult, HarnessError> {
    let start = Instant::now();
    let cfg = &plan.cfg;
    let mut seen = std::collections::BTreeSet::new();
    for s in &plan.specs {
        if !seen.insert(s.label.as_str()) {
            return Err(HarnessError::Reduce {
                id: case.id().into(),
                reason: format!("duplicate run label `{}`", s.label),
            });
        }
    }
    let ns = run_namespace(case);
    let shared = case.pool().is_some();
    let results: Vec<RunResult> = plan
        .specs
        .clone()
        .into_par_iter()
        .map(|spec| {
            let r = if shared { cache.run_shared(&ns, cfg, spec) } else { cache.run(&ns, cfg, spec) };
            progress(&r);
            r
        })
        .collect();
    let failures: Vec<(String, String)> =
        results.iter().filter_map(|r| r.result.as_ref().err().map(|e| (r.spec.label.clone(), e.clone()))).collect();
    let with_failures = |mut o: Outcome| {
        o.values.insert(FAILED_RUNS.into(), results.iter().filter(|r| r.result.is_err()).count() as f64);
        o
    };
    let mut outcome = with_failures(case.reduce(cfg, &results)?);
    // The bootstrap over the case's independent unit (module `bootstrap`).
    let unit = case.resample_unit();
    let resampler = unit.map(|u| bootstrap::Resampler::new(&results, u));
    let replicates: Vec<Option<Outcome>> = match &resampler {
        Some(rs) if rs.units() >= 2 => {
            let seed = bootstrap::seed_of(case.id()) ^ cfg.seed;
            (0..bootstrap::REPLICATES)
                .into_par_iter()
                .map_init(
                    || rs.runs().to_vec(),
                    |buf, b| {
                        rs.fill(seed, b, buf);
                        case.reduce(cfg, buf).ok()
                    },
                )
                .collect()
        }
        _ => Vec::new(),
    };
    outcome.bars_se_from(&replicates);
    if let Some(why) = resampler.as_ref().and_then(|r| r.ambiguous()) {
        outcome.notes.push(format!(
            "No bootstrap: {why} share every coordinate but `{}`, so the samples cannot be told apart; \
             standard errors come from the points.",
            unit.unwrap_or_default()
        ));
    }
    let reps = resampler.as_ref().filter(|_| !replicates.is_empty()).map(|rs| verdict::Replicates {
        outcomes: &replicates,
        unit: unit.unwrap_or_default(),
        units: rs.units(),
    });
    let failure_bound = case.failure_bound(results.len());
    let reference = with_failure_entry(reference, &failure_bound);
    let mut entries = verdict::evaluate(&reference, &outcome, reps.as_ref());
    for e in &mut entries {
        let at = reference.entries.get(&e.name).and_then(|r| r.known_deviation_at);
        if at.is_some_and(|f| f != cfg.fidelity) {
            e.known_deviation = None;
        }
        if cfg.fidelity != Fidelity::Quick {
            e.quick_inconclusive = None;
        }
    }
    Ok(CaseResult {
        id: case.id().into(),
        fidelity: cfg.fidelity,
        config: *cfg,
        entries,
        fits: outcome.fits.clone(),
        series: outcome.series.clone(),
        failures,
        failure_bound,
        wall_s: results.iter().map(|r| r.wall_s).sum(),
        elapsed_s: start.elapsed().as_secs_f64(),
        cached_runs: results.iter().filter(|r| r.cached).count(),
        total_runs: results.len(),
        sim_hash: SIM_HASH.into(),
        outcome,
    })
}

/// `reference` with the harness's failed-run entry ([`FAILED_RUNS`]) added from `bound`,
/// unless the reference gives one of its own.
fn with_failure_entry(reference: &ReferenceData, bound: &FailureBound) -> ReferenceData {
    let mut r = reference.clone();
    r.entries.entry(FAILED_RUNS.into()).or_insert_with(|| Entry {
        claim: None,
        quantity: Some(FAILED_RUNS.into()),
        value: Some(0.0),
        band: Some([0.0, bound.max as f64]),
        predicate: None,
        series: None,
        source: Source {
            chapter: "harness".into(),
            locator: "failed runs".into(),
            quote: "how many of the case's runs may fail".into(),
        },
        uncertainty: None,
        why: bound.why.clone(),
        known_deviation: None,
        known_deviation_at: None,
        quick_inconclusive: None,
        estimate: Some("the harness's bound, not a number of the text".into()),
    });
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case_with(verdicts: &[(Verdict, bool)]) -> CaseResult {
        let entries = verdicts
            .iter()
            .enumerate()
            .map(|(i, &(verdict, declared))| EntryResult {
                name: format!("e{i}"),
                check: String::new(),
                reference: None,
                value: Some(1.0),
                se: Some(0.0),
                se_from: "deterministic".into(),
                interval: Some([1.0, 1.0]),
                band: [None, None],
                verdict,
                known_deviation: declared.then(|| "why".into()),
                quick_inconclusive: None,
                estimate: None,
                samples_to_resolve: None,
                detail: String::new(),
                pending: false,
            })
            .collect();
        CaseResult {
            id: "fig9_01".into(),
            fidelity: Fidelity::Full,
            config: RunConfig::new(Fidelity::Full),
            entries,
            fits: Default::default(),
            series: vec![],
            outcome: Outcome::default(),
            failures: vec![],
            failure_bound: FailureBound::none(),
            wall_s: 0.0,
            elapsed_s: 0.0,
            cached_runs: 0,
            total_runs: 0,
            sim_hash: String::new(),
        }
    }

    #[test]
    fn a_stored_case_is_rewritten_only_when_more_than_its_elapsed_time_changes() {
        let root = std::env::temp_dir().join(format!("restitution-store-case-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let cache = Cache::at(&root);
        let path = root.join("fig9_01/full/case.json");
        let mut c = case_with(&[(Verdict::Reproduced, false)]);
        c.elapsed_s = 1.5;
        cache.store_case(&c).unwrap();
        let first = std::fs::read_to_string(&path).unwrap();
        c.elapsed_s = 2.5;
        cache.store_case(&c).unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), first, "only elapsed_s changed: left as it is");
        c.cached_runs = 7;
        cache.store_case(&c).unwrap();
        let third = std::fs::read_to_string(&path).unwrap();
        assert_ne!(third, first, "another field changed: rewritten");
        assert!(third.contains("\"elapsed_s\": 2.5"), "with the new elapsed time");
        let _ = std::fs::remove_dir_all(&root);
    }

    #[test]
    fn case_labels_count_every_verdict() {
        use Verdict::*;
        let c = case_with(&[(Reproduced, false), (Reproduced, false), (Inconclusive, false), (Deviates, true)]);
        assert_eq!(c.overall(), "partly reproduced: 2 reproduced, 1 inconclusive, 1 deviate (declared)");
        assert_eq!(c.label(), "partly reproduced");
        // No entry reproduced and one deviating, even declared: deviates.
        let c = case_with(&[(Deviates, true), (Inconclusive, false)]);
        assert_eq!(c.label(), "deviates");
        assert_eq!(case_with(&[(Inconclusive, false), (Inconclusive, false)]).label(), "inconclusive");
        assert_eq!(case_with(&[(Reproduced, false)]).overall(), "reproduced: 1 reproduced");
        let mut c = case_with(&[(Reproduced, false), (Deviates, true)]);
        c.entries[0].name = FAILED_RUNS.into();
        assert_eq!(c.label(), "deviates", "the failed-run count alone is not a reproduced claim");
        let c = case_with(&[(Reproduced, false), (Deviates, false)]);
        assert_eq!(c.overall(), "deviates: 1 reproduced, 1 deviate (undeclared)");
    }

    #[test]
    fn ids_normalise() {
        assert_eq!(normalize_id("fig4.6").as_deref(), Some("fig4_06"));
        assert_eq!(normalize_id("fig4_06").as_deref(), Some("fig4_06"));
        assert_eq!(normalize_id("Fig2.5").as_deref(), Some("fig2_05"));
        assert_eq!(normalize_id("fig2_12").as_deref(), Some("fig2_12"));
        assert_eq!(normalize_id("table1"), None);
        assert_eq!(normalize_id("fig2"), None);
        assert_eq!(normalize_id("fig2_x"), None);
        assert_eq!(normalize_id("WP_Model_A").as_deref(), Some("wp_model_a"));
        assert_eq!(normalize_id("wp_"), None);
        assert_eq!(normalize_id("_wp"), None);
        assert_eq!(normalize_id("wp-model"), None);
        assert_eq!(normalize_id("1wp_a"), None);
    }
}
