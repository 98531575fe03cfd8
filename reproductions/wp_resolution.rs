//! # Resolution — e and β against the size of the model, and what it costs
//!
//! **Claim.** Not a figure of the dissertation. e and β are measured against the number of
//! lattice points (400 to 25 000) and the wall time, and model B against its modes and quadrature
//! points, so that each scene is modelled no bigger than its band needs. Operational claims:
//! model A's e at 0.1c changes by less than 0.01 (the band of Fig. 2.2's comparisons) from the
//! dissertation's R = 20 d0 to 40 d0; the Ch. 4 ensemble's e and β at γ = 30° change by less than
//! the bands of Figs 4.5 and 4.6 (0.05 and 0.1) from 400 to 1600 points and from 1600 to 6400;
//! model B's quadrature is converged at its default point count.
//!
//! **Simulated.**
//! * Model A (`scene::presets::model_a`): the triangular disk at R/d0 = 10, 20, 40, 60, 80 (367 …
//!   23 233 points; Fig. 2.5's sizes), θ = π/72, a0 R = 500, v = 0.1c, velocity Verlet at
//!   Δt = 0.25 √(m/κ) = 0.25 d0/c (the economy of `wp_model_a`: |Δe| ≲ 10⁻⁴ near 0.5 √(m/κ)), each
//!   also at Δt/2: `model_a_step_error_max` is the largest |e(Δt) − e(Δt/2)|.
//! * The Ch. 4 scene (`shared::ch4::scene`, velocity Verlet): γ = 30°, disk and wall of N = 400,
//!   1600 (quick and full, 12 lattice samples each), 6400 (12 samples) and 25 600 (4 samples)
//!   at full, at Δt = 10⁻³ R/c up to 1600 points, 2.5·10⁻⁴ at 6400 and 10⁻⁴ at 25 600 (the force
//!   jump at Eq 1.16's threshold costs energy at first order in Δt, and more surface pairs cross
//!   it as N grows: at 6400 points 10⁻³ and 5·10⁻⁴ R/c break the 1 % energy bound, `fig4_06`).
//!   The changes are of the sample means; single impacts are not converged in Δt (`wp_oblique`).
//!   δ = 0.03 R is fixed in R, so it grows against the spacing as N grows (a third of the spacing at
//!   400 points, two thirds at 1600, 1.4 at 6400): at full, 400 and 6400 points are also run with
//!   δ = 0.03 R √(1600/N) (series `… δ ∝ spacing`, values `ch4_scaled_*`), the dissertation's
//!   surface at another resolution.
//! * Model B (`modal`, Forest–Ruth at 5·10⁻³ R/c, v = 0.1c): N = 50, 110, 200, 437 modes (quick) and
//!   760, 1189 (full), and N = 437 at twice the default quadrature points.
//!
//! **Measured (quick, commits 9da47ce3 and 7c184790).**
//! * Model A, e at 0.1c for R/d0 = 10, 20, 40, 60, 80 (367 … 23 233 points): 0.9463, 0.9706,
//!   0.9661, 0.9651, 0.9644; |e(Δt) − e(Δt/2)| ≤ 5.8·10⁻⁴; 0.58 s of CPU for the 23 233-point
//!   impact (velocity Verlet at 0.25 √(m/κ); the dissertation's Forest–Ruth at 5·10⁻³ √(m/κ)
//!   would take ≈ 150× as long). From 40 to 80 d0 e changes by −0.0017 and its 1/R extrapolation
//!   is 0.963, still 0.012 above model B's 0.9506 (N = 1189): the A–B gap of fig2_02 is not a size
//!   effect of model A.
//! * Ch. 4 at γ = 30° (12 samples): e = 0.711 ± 0.034 (400 points), 0.674 ± 0.015 (1600),
//!   0.495 ± 0.028 (6400, full; 11 of 12 complete); β = −0.60 ± 0.10, −0.28 ± 0.11, +0.17 ± 0.05.
//!   With δ scaled to the spacing (full): e = 0.652 ± 0.031 (400), 0.332 ± 0.047 (6400), β =
//!   −0.20 ± 0.13, −0.43 ± 0.06. From 400 to 1600 points the change is the roughness's (δ/spacing);
//!   from 1600 to 6400 e falls with either roughness: the model's contact (a0, V0, l_th per point
//!   pair, m per point) does not scale to a continuum limit (the known deviations say how). 25 600
//!   points: none of 4 completes. CPU an impact: 0.13, 0.87, 9.4 s (velocity Verlet; 6400 at
//!   2.5·10⁻⁴ R/c).
//! * Model B: e = 0.9419, 0.9452, 0.9475, 0.9491 for N = 50, 110, 200, 437; doubling the
//!   quadrature points changes e by 8·10⁻¹⁶ (the midpoint rule converges spectrally, `modal`).
//!
//! **Charts.** e against the number of points (modes for model B), log x; the wall time of each
//! run is in the series `wall time …` (tables).
//!
//! **Fidelities.** quick: model A at all five sizes (≈ 2 s), Ch. 4 at 400 and 1600 points × 12
//! samples (≈ 12 s), model B up to 437 modes (≈ 1 s). Full adds the Ch. 4 sizes 6400 and 25 600,
//! the scaled-roughness runs, and model B's 760 and 1189 modes (229 s of run time without the
//! scaled runs).
//!
//! **Reference data:** `reference-data/wp_resolution.json`.

use super::shared::ch4;
use crate::harness::{
    FailureBound, Fidelity, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::integrate::Method;
use crate::modal::{ImpactRun, ModelB};
use crate::scene::presets;
use std::collections::BTreeMap;

/// Model A: impact speed, c.
const V_A: f64 = 0.1;
/// Model A: orientation.
const THETA: f64 = std::f64::consts::PI / 72.0;
/// Model A: a0 R.
const A0: f64 = 500.0;
/// Model A: sizes R/d0.
const SIZES_A: [f64; 5] = [10.0, 20.0, 40.0, 60.0, 80.0];
/// Model A: the step, √(m/κ).
const DT_A: f64 = 0.25;
/// Ch. 4: incidence, degrees.
const GAMMA: f64 = 30.0;
/// Model B: impact speed, c.
const V_B: f64 = 0.1;

/// The case.
pub struct Case;

/// (points, Δt in R/c, samples) of the Ch. 4 sizes at δ = 0.03 R. Quick runs the full tier's 12
/// samples at 400 and 1600 points (≈ 12 s): with 4, the standard error of the change in e
/// (0.038) was as wide as its band.
fn ch4_sizes(cfg: &RunConfig) -> Vec<(usize, f64, u64)> {
    let n = cfg.samples_or(12) as u64;
    match cfg.fidelity {
        Fidelity::Quick => vec![(400, 1e-3, n), (1600, 1e-3, n)],
        Fidelity::Full => vec![(400, 1e-3, n), (1600, 1e-3, n), (6400, 2.5e-4, n), (25_600, 1e-4, n.min(4))],
    }
}

/// (points, Δt in R/c) of the Ch. 4 sizes with the roughness scaled with the spacing,
/// δ = 0.03 R √(1600/N) (the same δ/spacing as the dissertation's 1600-point disk), full only.
const SCALED: [(usize, f64); 2] = [(400, 1e-3), (6400, 2.5e-4)];

/// δ scaled to `n` points.
fn scaled_delta(n: usize) -> f64 {
    ch4::DELTA * (ch4::POINTS as f64 / n as f64).sqrt()
}

/// (n_max, N) of the model-B mode sets.
fn mode_sets(fidelity: Fidelity) -> Vec<(u32, usize)> {
    let mut v = vec![(10, 50), (15, 110), (20, 200), (30, 437)];
    if fidelity == Fidelity::Full {
        v.extend([(40, 760), (50, 1189)]);
    }
    v
}

fn coords(pairs: &[(&str, f64)]) -> BTreeMap<String, f64> {
    pairs.iter().map(|(k, v)| (k.to_string(), *v)).collect()
}

fn model_a_run(r: f64, half: bool) -> RunSpec {
    let dt = DT_A / r * if half { 0.5 } else { 1.0 };
    let scene = presets::model_a(V_A, THETA, A0, r, Method::VelocityVerlet, dt);
    let label = format!("A_R{r}{}", if half { "_half" } else { "" });
    RunSpec { label, coords: coords(&[("R_over_d0", r), ("dt", dt)]), job: Job::impact(scene) }
}

/// Model B with `nmax`, `n` modes at `points_factor` × the default quadrature points: the
/// mode series is labelled `B_N…`, the quadrature check `Bquad_N…`.
fn model_b_run(nmax: u32, n: usize, points_factor: usize) -> RunSpec {
    let mut m = ModelB::with_modes(nmax, n);
    m.n_points *= points_factor;
    let prefix = if points_factor == 1 { "B" } else { "Bquad" };
    let label = format!("{prefix}_N{n}_P{}", m.n_points);
    let run = ImpactRun { trace_every: 0, ..ImpactRun::at(V_B) };
    RunSpec {
        label,
        coords: coords(&[("modes", n as f64), ("points", m.n_points as f64)]),
        job: Job::modal_impact(m, run),
    }
}

/// Sample `s` of the Ch. 4 scene at γ = [`GAMMA`] with `n` points, roughness `delta`, step `dt`,
/// labelled `{prefix}_N{n}_…`.
fn ch4_run(prefix: &str, n: usize, dt: f64, delta: f64, s: u64, cfg: &RunConfig) -> RunSpec {
    let tan = GAMMA.to_radians().tan();
    let mut scene = ch4::scene(tan, n, delta, ch4::seed(cfg, s));
    scene.dt = dt;
    let mut run = ch4::run(&format!("{prefix}_N{n}"), tan, s, scene);
    run.coords.insert("points".into(), n as f64);
    run
}

/// (coordinate `x`, value) of the successful runs whose label starts with `prefix`.
fn pairs(runs: &[RunResult], prefix: &str, x: &str, value: impl Fn(&RunResult) -> Option<f64>) -> Vec<(f64, f64)> {
    runs.iter()
        .filter(|r| r.spec.label.starts_with(prefix))
        .filter_map(|r| value(r).map(|v| (r.spec.coord(x), v)))
        .collect()
}

/// The observable `name` of a run.
fn obs(name: &str) -> impl Fn(&RunResult) -> Option<f64> + '_ {
    move |r| r.get(name)
}

/// The CPU time of a successful run.
fn cpu(r: &RunResult) -> Option<f64> {
    r.result.is_ok().then_some(r.wall_s)
}

/// The mean of `s` at x, if present.
fn mean_at(s: &Series, x: f64) -> Option<f64> {
    s.points.iter().find(|p| p.x == x).map(|p| p.mean)
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "wp_resolution"
    }

    fn title(&self) -> &'static str {
        "Resolution: e and β against the size of the model, and what it costs"
    }

    fn claim(&self) -> &'static str {
        "Model A at 0.1c is converged to 0.01 in e at the dissertation's 20 d0; the Ch. 4 ensemble's e and β \
         change less than their figures' bands from 400 to 1600 and from 1600 to 6400 points; model B's default \
         quadrature is converged."
    }

    fn failure_bound(&self, runs: usize) -> FailureBound {
        FailureBound::all(runs, "the 25 600-point Ch. 4 runs at full fidelity may break the energy bound: the study measures where resolution fails, and reports each such run")
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut out = Vec::new();
        for r in SIZES_A {
            out.push(model_a_run(r, false));
            out.push(model_a_run(r, true));
        }
        for (n, dt, samples) in ch4_sizes(cfg) {
            out.extend((0..samples).map(|s| ch4_run("ch4", n, dt, ch4::DELTA, s, cfg)));
        }
        if cfg.fidelity == Fidelity::Full {
            for (n, dt) in SCALED {
                out.extend((0..cfg.samples_or(12) as u64).map(|s| ch4_run("ch4d", n, dt, scaled_delta(n), s, cfg)));
            }
        }
        for (nmax, n) in mode_sets(cfg.fidelity) {
            out.push(model_b_run(nmax, n, 1));
        }
        out.push(model_b_run(30, 437, 2));
        out
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "lattice points (modes for model B)".into(),
                y_label: "e, β".into(),
                log_x: true,
                series: vec![
                    "e model A (0.1c)".into(),
                    "e Ch. 4 (γ = 30°)".into(),
                    "β Ch. 4 (γ = 30°)".into(),
                    "e Ch. 4, δ ∝ spacing".into(),
                    "β Ch. 4, δ ∝ spacing".into(),
                    "e model B (0.1c)".into(),
                ],
                ..Default::default()
            },
            ..Default::default()
        };
        let find = |label: &str| runs.iter().find(|r| r.spec.label == label);

        // Model A: e against points, the step check, and the size changes.
        let (mut a, mut a_wall, mut step_err) = (vec![], vec![], 0.0f64);
        let mut e_a = BTreeMap::new();
        for r in SIZES_A {
            let (Some(full), Some(half)) = (find(&format!("A_R{r}")), find(&format!("A_R{r}_half"))) else { continue };
            if let (Some(e), Some(e2), Some(n)) = (full.get("e"), half.get("e"), full.get("points")) {
                a.push((n, e));
                a_wall.push((n, full.wall_s));
                step_err = step_err.max((e - e2).abs());
                e_a.insert(r as u64, e);
            }
        }
        if e_a.len() < SIZES_A.len() {
            return Err(fail(format!("only {} of {} model-A sizes completed", e_a.len(), SIZES_A.len())));
        }
        out.values.insert("model_a_step_error_max".into(), step_err);
        for (lo, hi) in [(10, 20), (20, 40), (40, 80)] {
            out.values.insert(format!("model_a_e_change_{lo}_to_{hi}"), e_a[&hi] - e_a[&lo]);
        }
        out.series.push(Series::from_samples("e model A (0.1c)", "e", &a));
        out.series.push(Series::from_samples("wall time model A", "s", &a_wall));

        // Ch. 4: sample means of e and β against points.
        let e4 = Series::from_samples("e Ch. 4 (γ = 30°)", "e", &pairs(runs, "ch4_N", "points", obs("e")));
        let b4 = Series::from_samples("β Ch. 4 (γ = 30°)", "beta", &pairs(runs, "ch4_N", "points", obs("beta")));
        let w4 = Series::from_samples("wall time Ch. 4", "s", &pairs(runs, "ch4_N", "points", cpu));
        let energy = pairs(runs, "ch4_N", "points", obs("energy_error"));
        if let Some(m) = energy.iter().map(|p| p.1.abs()).reduce(f64::max) {
            out.values.insert("ch4_energy_error_max".into(), m);
        }
        for (lo, hi) in [(400.0, 1600.0), (1600.0, 6400.0), (6400.0, 25_600.0)] {
            let tag = format!("{}_to_{}", lo as u64, hi as u64);
            match (mean_at(&e4, lo), mean_at(&e4, hi), mean_at(&b4, lo), mean_at(&b4, hi)) {
                (Some(e0), Some(e1), Some(b0), Some(b1)) => {
                    out.values.insert(format!("ch4_e_change_{tag}"), e1 - e0);
                    out.values.insert(format!("ch4_beta_change_{tag}"), b1 - b0);
                }
                _ => {
                    let why = if cfg.fidelity == Fidelity::Quick && hi > 1600.0 {
                        format!("{} points are run at full fidelity only (≈ 7 s an impact at 6400)", hi as u64)
                    } else {
                        format!("no completed runs at {} or {} points", lo as u64, hi as u64)
                    };
                    out.pending.insert(format!("ch4_e_change_{tag}"), why.clone());
                    out.pending.insert(format!("ch4_beta_change_{tag}"), why);
                }
            }
        }
        // The same with δ scaled to the spacing (full only), against the 1600-point runs.
        let e4d = Series::from_samples("e Ch. 4, δ ∝ spacing", "e", &pairs(runs, "ch4d_N", "points", obs("e")));
        let b4d = Series::from_samples("β Ch. 4, δ ∝ spacing", "beta", &pairs(runs, "ch4d_N", "points", obs("beta")));
        for (n, _) in SCALED {
            let x = n as f64;
            if let (Some(e0), Some(e1), Some(b0), Some(b1)) =
                (mean_at(&e4, 1600.0), mean_at(&e4d, x), mean_at(&b4, 1600.0), mean_at(&b4d, x))
            {
                out.values.insert(format!("ch4_scaled_e_change_1600_to_{n}"), e1 - e0);
                out.values.insert(format!("ch4_scaled_beta_change_1600_to_{n}"), b1 - b0);
            }
        }
        out.series.extend([e4, b4, w4, e4d, b4d]);

        // Model B: modes and quadrature.
        let b = pairs(runs, "B_N", "modes", obs("e"));
        let b_wall = pairs(runs, "B_N", "modes", cpu);
        let e437 = |prefix: &str| runs.iter().find(|r| r.spec.label.starts_with(prefix)).and_then(|r| r.get("e"));
        if let (Some(e1), Some(e2)) = (e437("B_N437_"), e437("Bquad_N437_")) {
            out.values.insert("model_b_quadrature_change".into(), (e2 - e1).abs());
        }
        out.series.push(Series::from_samples("e model B (0.1c)", "e", &b));
        out.series.push(Series::from_samples("wall time model B", "s", &b_wall));
        for r in runs.iter().filter(|r| r.result.is_err()) {
            out.notes.push(format!(
                "run {} failed: {}",
                r.spec.label,
                r.result.as_ref().err().cloned().unwrap_or_default()
            ));
        }
        Ok(out)
    }
}
