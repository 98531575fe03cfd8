//! # Fig. 2.2 — COR against impact speed, models A and B at T = 0 (Ch. 2.2.1)
//!
//! **Claim.** The coefficient of restitution e of an elastic disk on a potential wall falls
//! smoothly with the impact speed v_i in both models; model B's 437 and 1189 modes agree
//! (converged); for v_i > 0.1 c model A is almost identical to model B; at low speeds the two
//! differ "significantly", for a reason the dissertation could not find. No plastic
//! deformation occurs for v_i ≤ 0.2 c, and letting only the boundary points of model A feel
//! the wall makes no visible difference at small v_i.
//!
//! **Simulated.**
//! * Model A (Eq. 2.1): the triangular disk R = 20 d0 (1459 points, `scene::presets::model_a`),
//!   κ = m c²/d0², every point feels V0 e^{−a0 y} with a0 = 25/d0 = 500/R, V0 = m c² a0 d0/2;
//!   orientations θ = π n/72, n = 1, 2, … (Fig. 2.2 averages n = 1 … 12). e = v_out/v_in of the
//!   centre of mass once the wall force is zero again (`measure`).
//! * Model B (Eq. 2.2–2.7, corrected as in `modal::DISCREPANCIES`): N = 437 (n ≤ 30) and
//!   N = 1189 (n ≤ 50) modes, V1 = M c² a0 R/2, a0 = 500/R, Forest–Ruth Δt = 5·10⁻³ R/c
//!   (`ModelB::n437`, `ModelB::n1189`), started and stopped where the wall energy is below
//!   10⁻¹² of the kinetic energy (`modal::impact`).
//! * Checks: the Δt/method check of Ch. 2.1.3 (Forest–Ruth Δt = 5·10⁻³ against RK4
//!   Δt = 1.6·10⁻³ √(m/κ) on one run); the boundary-only wall (`WallPoints::Boundary`,
//!   Ch. 2.1.3 (i)); the changed nearest neighbours at the largest speed, in every orientation (`Job::impact_with_positions`).
//! * Diagnostics of the A–B differences: model A at R = 10 d0 (and 40 d0 at full fidelity)
//!   with a0 R = 500 kept, at v = 0.01 c and 0.1 c (series `size: …`), and at a0 R = 500, 1000,
//!   2000 (a0 d0 = 25 … 100, the dissertation's two values) at 0.1 c (series `a0: …`).
//! * Convergence of model B (Ch. 2.1.2, "corrections ∝ 1/√N and ∝ 1/(a0 R)"): e at v = 0.1 c
//!   for N = 50 … 1189 (n_max = 10 … 50; `modal::table`), and for a0 R = 250 … 2000 at
//!   N = 437 (V1 = M c² a0 R/2, quadrature points `ModelB::default_points`, Δt scaled by
//!   √(500/(a0 R)) above a0 R = 500 as `modal::cor_vs_a0` does). Each point is one
//!   `Job::ModalImpact`.
//!
//! **Fits.** Least-squares lines e = e_∞ + b x with x = 1/√N (points N ≥ 200, the asymptotic
//! regime) and x = 1/(a0 R) (all four points); `e_inf_modes`, `e_inf_a0` with the standard
//! error of the intercept from the residual scatter; the fitted lines are the series
//! `… linear fit`.
//!
//! **Fidelities.** quick: model A with Forest–Ruth at Δt = 5·10⁻³ √(m/κ) (the symplectic
//! step the dissertation checked) on v = 0.005, 0.01, 0.03, 0.1, 0.2 c × 2 orientations; the
//! Δt check at R = 10 d0 (same steps in units of √(m/κ)); model B at both N on the same
//! speeds. full: model A with RK4 at Δt = 1.6·10⁻³ √(m/κ) and 12 orientations on
//! v = 0.002 … 0.2 c (Fig. 2.2's axis range is not in the text: 0.2 c is the plastic threshold
//! of Fig. 2.9 at T = 0, and below 0.002 c one model-A run costs > 1 min of RK4), model B on
//! 0.001 … 0.2 c, the Δt check at R = 20 d0, the size diagnostic at R = 10, 20, 40 d0 × 2
//! orientations.
//!
//! **Findings** (quick, and the full grid with 2 orientations and RK4 where both ran; the
//! 12-orientation full tier below).
//! * Model B: e falls from 1.00000 (0.001 c) to 0.889 (0.2 c, N = 1189); 437 and 1189 modes
//!   differ by ≤ 0.0018; the 1/√N line (N ≥ 200) puts N = 1189 0.0022 below N → ∞ at 0.1 c,
//!   the 1/(a0 R) line puts a0 R = 500 0.005 above a0 → ∞. On the full grid e_1189 rises by
//!   2·10⁻⁴ from 0.01 c to 0.02 c (N = 437: flat to 6·10⁻⁵), far below what a figure shows but
//!   a rise (entry `e_B_falls_with_v` deviates at full fidelity only).
//! * Above 0.1 c model A (R = 20 d0) is *more* elastic than model B: +0.020 at 0.1 c, +0.037
//!   at 0.2 c (entry `A_matches_B_above_0_1c`, known deviation, with what was tried).
//!   A 40 d0 disk stays above B at 0.05 c and 0.1 c (+0.008, +0.016) but drops to e = 0.758
//!   at 0.2 c (θ = π/72, `restitution scene`): the larger lattice passes some threshold below
//!   0.2 c that the 20 d0 disk does not (neighbour changes not counted there).
//! * Below 0.05 c model A's e is set by which lattice points touch the wall: at 0.01 c the
//!   orientations n = 1 … 12 span 0.9867–0.9997 (Forest–Ruth, `restitution scene`), and the
//!   mean of two orientations is not monotone in v. The 12-orientation mean is monotone,
//!   0.9955 ± 0.0009, 0.9931 ± 0.0014, 0.9896 ± 0.0017, 0.9876 ± 0.0006 at 0.005, 0.01, 0.02,
//!   0.05 c, and equals model B's (0.9970, 0.9918, 0.9920, 0.9798) within 0.0025 up to 0.02 c:
//!   at 20 d0 we find no low-speed gap; from 0.05 c on model A is above model B.
//! * The low-speed gap of Fig. 2.2 appears for a coarser disk: R = 10 d0 gives e_B − e_A =
//!   0.060 at 0.01 c but 0.003 at 0.1 c (2 orientations), Fig. 2.2's description; the gap at
//!   0.01 c shrinks to 0.005 at 20 d0 and 0.001 at 40 d0. At 0.01 c the wall force acts on an
//!   arc of half-width ≈ √(2R/a0) ≈ 0.06 R, 2–3 boundary points of a 20 d0 disk and 1–2 of a
//!   10 d0 disk: a lattice-discreteness effect, strongest where the contact is a point or two.
//!   (At R = 10 d0, θ = π/72, e even rises with v, from 0.880 at 0.003 c to 0.972 at 0.02 c.)
//!   Why the dissertation's 20 d0 disk behaved like our 10 d0 one is not found.
//! * No neighbour changes at 0.2 c; the boundary-only wall changes e by < 10⁻¹¹ (the second
//!   row of points sits ≈ 0.87 d0 higher, where e^{−a0 y} is e^{−22} smaller).
//!
//! The single-orientation and 12-orientation numbers quoted from `restitution scene` are
//! `restitution preset model-a` edited to the run's R/d0 (`radius_over_d0`), θ = π n/72,
//! v, a0 (V0 = a0 d0/2, start height 1 + 40/a0 + d0/4, `t_max` = gap/v + 60), Forest–Ruth at
//! Δt = 5·10⁻³ d0/c; the same scenes `presets::model_a` builds for this case.
//!
//! **Cost.** quick: 34 runs, ≈ 40 s of CPU (measured `user` time; wall ≈ 70 s with other jobs
//! on the machine). full: 139 runs, 2083 s of summed run time, 23 min elapsed on two cores
//! (`restitution run fig2_02 --full --threads 2`, commit 737d2c0d; the 96 RK4 main runs take 6–90 s
//! each). The earlier estimate from a 2-orientation grid on a loaded machine (commit 74fcfb65) was 9500 s.
//!
//! **Full findings (commit 737d2c0d, 12 RK4 orientations).** Model A's mean e is 0.9933, 0.9955,
//! 0.9931, 0.9896, 0.9876, 0.9705, 0.9481 at 0.002 … 0.15 c (monotone but for the lowest step,
//! +0.0022 at 1.2 se) and 0.723 (sd 0.199) at 0.2 c: there 8 of the 12 orientations deform
//! plastically (144–818 neighbour pairs changed, e = 0.42–0.85; n = 1, 2, 9, 10 stay elastic at
//! e ≈ 0.92), so `no_plastic_deformation_up_to_0_2c` is a known deviation at full (before commit
//! 737d2c0d only orientation 1 was compared). The low-speed gap stays below 0.01 at every speed.
//!
//! **Reference data:** `reference-data/fig2_02.json`.

use crate::harness::Fidelity;
use crate::harness::{
    FitParam, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::integrate::Method;
use crate::modal::{ImpactRun, ModelB};
use crate::scene::presets;
use crate::scene::spec::{InteractionSpec, WallPoints};
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Wall stiffness a0 in 1/R for both models (Ch. 2.2.1: a0 = 25/d0 = 500/R).
const A0: f64 = 500.0;
/// Model A's size, R/d0 (1459 points).
const R_A: f64 = 20.0;
/// The symplectic step of Ch. 2.1.3, 5·10⁻³ √(m/κ), relative to the RK4 step of `presets::model_a_dt`.
const SYMPLECTIC_OVER_RK4_STEP: f64 = 5.0 / 1.6;
/// Speed at which the convergence series of model B are run (c).
const V_SERIES: f64 = 0.1;
/// Mode sets (n_max, N) of the 1/√N series; (30, 437) and (50, 1189) are the dissertation's.
const MODE_SETS: [(u32, usize); 6] = [(10, 50), (15, 110), (20, 200), (30, 437), (40, 760), (50, 1189)];
/// The 1/√N line is fitted over N ≥ this (the asymptotic regime of Ch. 2.1.2's statement).
const MODES_FIT_FROM: usize = 200;
/// Wall stiffnesses a0 R of the 1/(a0 R) series (at N = 437).
const A0_SET: [f64; 4] = [250.0, 500.0, 1000.0, 2000.0];
/// Speeds of the size diagnostic (c): one where the models agree, one where they do not.
const V_SIZES: [f64; 2] = [0.01, 0.1];
/// Wall stiffnesses a0 R of model A's a0 diagnostic (R = 20 d0, v = V_SERIES, θ = π/72, Forest–Ruth).
const A0_SET_A: [f64; 3] = [500.0, 1000.0, 2000.0];
/// Speeds at or above which "model A ≈ model B" is tested (Ch. 2.2.1: "larger than 0.1c").
const V_HIGH: f64 = 0.1;
/// Speeds at or below which the low-speed gap is reported.
const V_LOW: f64 = 0.05;
/// Speeds at or below which the gap is tested: a decade below the 0.1 c where the models agree.
const V_GAP: f64 = 0.01;

/// The case.
pub struct Case;

/// One model-A run.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ARun {
    r: f64,
    v: f64,
    n: u32,
    rk4: bool,
    boundary: bool,
    /// Wall stiffness a0 in 1/R.
    a0: f64,
}

impl ARun {
    fn label(&self) -> String {
        let (r, v, n) = (self.r, self.v, self.n);
        let m = if self.rk4 { "rk4" } else { "fr" };
        let w = if self.boundary { "_bnd" } else { "" };
        let a = if self.a0 == A0 { String::new() } else { format!("_a{}", self.a0) };
        format!("A_R{r}_v{v}_th{n}_{m}{w}{a}")
    }
}

struct Plan {
    speeds_a: Vec<f64>,
    speeds_b: Vec<f64>,
    orientations: u32,
    /// The main model-A runs use RK4 (full) or Forest–Ruth (quick).
    rk4: bool,
    /// (R/d0, v) of the Forest–Ruth/RK4 pair (orientation n = 1).
    dt_check: (f64, f64),
    /// Speeds of the boundary-only runs (orientation 1, main method).
    boundary_speeds: Vec<f64>,
    /// Sizes of the size diagnostic at V_SIZES (Forest–Ruth), and its orientations.
    sizes: Vec<f64>,
    size_orientations: u32,
}

fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => {
            let speeds = vec![0.005, 0.01, 0.03, 0.1, 0.2];
            Plan {
                speeds_a: speeds.clone(),
                speeds_b: speeds,
                orientations: cfg.samples_or(2) as u32,
                rk4: false,
                dt_check: (10.0, 0.2),
                boundary_speeds: vec![0.01],
                sizes: vec![10.0, 20.0],
                size_orientations: 1,
            }
        }
        Fidelity::Full => Plan {
            speeds_a: vec![0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2],
            speeds_b: vec![0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2],
            orientations: cfg.samples_or(12) as u32,
            rk4: true,
            dt_check: (20.0, 0.2),
            boundary_speeds: vec![0.005, 0.01, 0.02],
            sizes: vec![10.0, 20.0, 40.0],
            size_orientations: 2,
        },
    }
}

impl Plan {
    fn a_runs(&self) -> Vec<ARun> {
        let mut runs = vec![];
        for &v in &self.speeds_a {
            for n in 1..=self.orientations {
                runs.push(ARun { r: R_A, v, n, rk4: self.rk4, boundary: false, a0: A0 });
            }
        }
        let (r, v) = self.dt_check;
        for rk4 in [false, true] {
            runs.push(ARun { r, v, n: 1, rk4, boundary: false, a0: A0 });
        }
        for &v in &self.boundary_speeds {
            runs.push(ARun { r: R_A, v, n: 1, rk4: self.rk4, boundary: true, a0: A0 });
        }
        for v in V_SIZES {
            for &r in &self.sizes {
                for n in 1..=self.size_orientations {
                    runs.push(ARun { r, v, n, rk4: false, boundary: false, a0: A0 });
                }
            }
        }
        for a0 in A0_SET_A {
            runs.push(ARun { r: R_A, v: V_SERIES, n: 1, rk4: false, boundary: false, a0 });
        }
        let mut seen = std::collections::BTreeSet::new();
        runs.retain(|a| seen.insert(a.label()));
        runs
    }

    /// The runs whose final positions are compared with the initial ones: the largest
    /// speed ≤ 0.2 c, every orientation, main method. (Before commit 737d2c0d only orientation 1
    /// was compared; the full tier's 12 orientations showed e from 0.42 to 0.93 at 0.2 c.)
    fn plastic_runs(&self) -> Vec<ARun> {
        let v = self.speeds_a.iter().copied().filter(|&v| v <= 0.2).fold(0.0, f64::max);
        (1..=self.orientations).map(|n| ARun { r: R_A, v, n, rk4: self.rk4, boundary: false, a0: A0 }).collect()
    }

    /// Model-B runs: (label, model, v).
    fn b_runs(&self) -> Vec<(String, ModelB, f64)> {
        let mut runs = vec![];
        for &v in &self.speeds_b {
            runs.push((b_label(437, A0, v), ModelB::n437(), v));
            runs.push((b_label(1189, A0, v), ModelB::n1189(), v));
        }
        for (nmax, n) in MODE_SETS {
            runs.push((b_label(n, A0, V_SERIES), ModelB::with_modes(nmax, n), V_SERIES));
        }
        for a0 in A0_SET {
            runs.push((b_label(437, a0, V_SERIES), model_b_a0(a0), V_SERIES));
        }
        let mut seen = std::collections::BTreeSet::new();
        runs.retain(|r| seen.insert(r.0.clone()));
        runs
    }
}

fn b_label(n: usize, a0: f64, v: f64) -> String {
    format!("B_N{n}_a{a0}_v{v}")
}

/// N = 437 at wall stiffness `a0` (1/R): V1 = M c² a0 R/2 (Ch. 2.1.2), quadrature points
/// scaled with √a0 (`ModelB::default_points`), Δt = 5·10⁻³ · min(1, √(500/a0)) R/c (the wall
/// contact's frequency grows like √a0 at fixed force; as `modal::cor_vs_a0`).
fn model_b_a0(a0: f64) -> ModelB {
    let mut m = ModelB::n437();
    let base = m.clone();
    m.a0 = a0;
    m.n_points = m.default_points().max(base.n_points);
    m.dt = base.dt * (base.a0 / a0).sqrt().min(1.0);
    m
}

fn a_spec(a: &ARun, plastic: bool, seed: u64) -> RunSpec {
    let theta = PI * f64::from(a.n) / 72.0;
    let (method, dt) = if a.rk4 {
        (Method::Rk4, presets::model_a_dt(a.r))
    } else {
        (Method::ForestRuth, presets::model_a_dt(a.r) * SYMPLECTIC_OVER_RK4_STEP)
    };
    let mut scene = presets::model_a(a.v, theta, a.a0, a.r, method, dt);
    scene.seed = seed;
    if a.boundary {
        for i in &mut scene.interactions {
            if let InteractionSpec::PotentialWall { points, .. } = i {
                *points = WallPoints::Boundary;
            }
        }
    }
    let coords = BTreeMap::from([
        ("model".into(), 0.0),
        ("R_over_d0".into(), a.r),
        ("v".into(), a.v),
        ("n".into(), f64::from(a.n)),
        ("rk4".into(), f64::from(u8::from(a.rk4))),
        ("boundary".into(), f64::from(u8::from(a.boundary))),
        ("a0".into(), a.a0),
    ]);
    let job = if plastic { Job::impact_with_positions(scene) } else { Job::impact(scene) };
    RunSpec { label: a.label(), coords, job }
}

/// e of the model-A run `a`, if it ran.
fn e_a(runs: &[RunResult], a: &ARun) -> Option<f64> {
    let label = a.label();
    runs.iter().find(|r| r.spec.label == label).and_then(|r| r.get("e"))
}

/// A model-B observable.
fn b_get(runs: &[RunResult], n: usize, a0: f64, v: f64, what: &str) -> Option<f64> {
    let label = b_label(n, a0, v);
    runs.iter().find(|r| r.spec.label == label).and_then(|r| r.get(what))
}

/// Least-squares line y = a + b x: (a, b, stderr of a, rms residual).
fn line(x: &[f64], y: &[f64]) -> Option<(f64, f64, f64, f64)> {
    let n = x.len();
    if n < 2 {
        return None;
    }
    let nf = n as f64;
    let (mx, my) = (x.iter().sum::<f64>() / nf, y.iter().sum::<f64>() / nf);
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let b = sxy / sxx;
    let a = my - b * mx;
    let rss: f64 = x.iter().zip(y).map(|(p, q)| (q - a - b * p).powi(2)).sum();
    let se = if n > 2 { (rss / (nf - 2.0) * (1.0 / nf + mx * mx / sxx)).sqrt() } else { f64::NAN };
    Some((a, b, se, (rss / nf).sqrt()))
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig2_02"
    }

    /// The independent unit is the orientation θ = π n/72 of the lattice (coordinate `n`).
    fn resample_unit(&self) -> Option<&'static str> {
        Some("n")
    }

    fn title(&self) -> &'static str {
        "COR vs impact speed, models A and B at T = 0"
    }

    fn claim(&self) -> &'static str {
        "e falls smoothly with v_i in both models; model B is converged in N (437 vs 1189); model A ≈ model B for \
         v_i > 0.1c and differs significantly at low v_i; no plastic deformation for v_i ≤ 0.2c."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let p = plan(cfg);
        let plastic = p.plastic_runs();
        let mut runs: Vec<RunSpec> = p.a_runs().iter().map(|a| a_spec(a, plastic.contains(a), cfg.seed)).collect();
        for (label, model, v) in p.b_runs() {
            let coords = BTreeMap::from([
                ("model".into(), 1.0),
                ("N".into(), model.n_modes as f64),
                ("a0".into(), model.a0),
                ("v".into(), v),
            ]);
            let run = ImpactRun { trace_every: 0, ..ImpactRun::at(v) };
            runs.push(RunSpec { label, coords, job: Job::modal_impact(model, run) });
        }
        runs
    }

    /// Full tier not cached: module doc, **Cost**: the 12-orientation full grid took 2083 s of
    /// run time (commit 737d2c0d, an idle machine).
    fn full_cost_estimate_s(&self) -> Option<f64> {
        Some(2100.0)
    }
    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let p = plan(cfg);
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "impact speed v_i (c)".into(),
                y_label: "coefficient of restitution e".into(),
                log_x: true,
                series: vec!["e model A".into(), "e model B N=437".into(), "e model B N=1189".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let main = |v: f64, n: u32| ARun { r: R_A, v, n, rk4: p.rk4, boundary: false, a0: A0 };
        let fr = |r: f64, v: f64, n: u32, a0: f64| ARun { r, v, n, rk4: false, boundary: false, a0 };
        // Fig. 2.2's three lines: model A averaged over orientations, model B at both N.
        let samples_a: Vec<(f64, f64)> = p
            .speeds_a
            .iter()
            .flat_map(|&v| (1..=p.orientations).filter_map(move |n| Some((v, n))))
            .filter_map(|(v, n)| e_a(runs, &main(v, n)).map(|e| (v, e)))
            .collect();
        let series_a = Series::from_samples("e model A", "e", &samples_a);
        // The orientation spread: at low speed only a few lattice points touch the wall, and e
        // depends on which.
        for &v in &p.speeds_a {
            let es: Vec<f64> = samples_a.iter().filter(|s| s.0 == v).map(|s| s.1).collect();
            if es.len() > 1 {
                let (lo, hi) = es.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &e| (a.min(e), b.max(e)));
                out.notes
                    .push(format!("Model A at v = {v}c: e from {lo:.4} to {hi:.4} over {} orientations.", es.len()));
            }
        }
        let b_series = |n: usize| {
            let s: Vec<(f64, f64)> =
                p.speeds_b.iter().filter_map(|&v| b_get(runs, n, A0, v, "e").map(|e| (v, e))).collect();
            Series::from_samples(format!("e model B N={n}"), "e", &s)
        };
        let (b437, b1189) = (b_series(437), b_series(1189));
        let at = |s: &Series, v: f64| s.points.iter().find(|q| q.x == v).map(|q| q.mean);

        // Claim 2: A vs B above 0.1 c; claim 6: the gap below 0.05 c.
        let worst = |b: &Series, pick: &dyn Fn(f64) -> bool| {
            series_a
                .points
                .iter()
                .filter(|q| pick(q.x))
                .filter_map(|q| at(b, q.x).map(|eb| (q.x, q.mean - eb)))
                .max_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
        };
        for (b, name) in [(&b1189, "B1189"), (&b437, "B437")] {
            if let Some((v, d)) = worst(b, &|v| v >= V_HIGH) {
                out.values.insert(format!("max_abs_diff_A_{name}_high_v"), d.abs());
                out.notes.push(format!("v ≥ {V_HIGH}c: largest |e_A − e_{name}| = {:.4} at v = {v}c.", d.abs()));
            }
        }
        let mut gap = vec![];
        for &v in p.speeds_a.iter().filter(|&&v| v <= V_LOW) {
            if let Some(eb) = at(&b1189, v) {
                for n in 1..=p.orientations {
                    if let Some(ea) = e_a(runs, &main(v, n)) {
                        gap.push((v, eb - ea));
                    }
                }
            }
        }
        let gap_low: Vec<(f64, f64)> = gap.iter().copied().filter(|g| g.0 <= V_GAP).collect();
        let gap_low = Series::from_samples(format!("gap e_B1189 − e_A (v ≤ {V_GAP}c)"), "e_B − e_A", &gap_low);
        let gap = Series::from_samples(format!("gap e_B1189 − e_A (v ≤ {V_LOW}c)"), "e_B − e_A", &gap);
        for q in &gap.points {
            out.notes.push(format!(
                "Low-speed gap at v = {}c: e_B1189 − e_A = {:.4}{} over {} orientations (e_B1189 = {:.5}).",
                q.x,
                q.mean,
                q.sd.map_or(String::new(), |s| format!(" (sd {s:.4})")),
                q.n,
                at(&b1189, q.x).unwrap_or(f64::NAN)
            ));
        }
        // Claim 3: N = 437 against 1189 at every speed.
        let conv = b437
            .points
            .iter()
            .filter_map(|q| at(&b1189, q.x).map(|e| (q.mean - e).abs()))
            .fold(None, |m: Option<f64>, d| Some(m.map_or(d, |m| m.max(d))));
        if let Some(d) = conv {
            out.values.insert("max_abs_diff_B437_B1189".into(), d);
        }
        if let Some(q) = b1189.points.first() {
            out.values.insert("e_B1189_lowest_v".into(), q.mean);
        }
        if let Some(q) = series_a.points.first() {
            out.values.insert("e_A_lowest_v".into(), q.mean);
        }

        // Claim 4: changed neighbours at the largest speed ≤ 0.2 c, the most over orientations.
        let mut changed: Vec<(u32, f64, f64)> = vec![];
        let plastic_runs = p.plastic_runs();
        let v_max = plastic_runs.first().map_or(f64::NAN, |a| a.v);
        for pr in plastic_runs {
            if let Some(r) = runs.iter().find(|r| r.spec.label == pr.label()) {
                if let (Some(b), Some(f)) = (r.get("neighbours_broken"), r.get("neighbours_formed")) {
                    changed.push((pr.n, b, f));
                }
            }
        }
        if let Some(worst) = changed.iter().map(|(_, b, f)| b + f).reduce(f64::max) {
            out.values.insert("neighbours_changed_at_v_max".into(), worst);
            let plastic: Vec<String> = changed
                .iter()
                .filter(|(_, b, f)| b + f > 0.0)
                .map(|(n, b, f)| format!("n = {n}: {b} broken, {f} formed"))
                .collect();
            out.notes.push(format!(
                "v = {v_max}c, θ = π n/72 for n = 1 … {}: nearest-neighbour bonds changed (cut 1.3 d0) in {} of {} orientations{}{}.",
                changed.len(),
                plastic.len(),
                changed.len(),
                if plastic.is_empty() { "" } else { ": " },
                plastic.join("; ")
            ));
        }

        // Claim 5: boundary-only wall.
        let mut bnd = vec![];
        let mut bdiff: Option<f64> = None;
        for &v in &p.boundary_speeds {
            let b = ARun { boundary: true, ..main(v, 1) };
            if let (Some(eb), Some(ea)) = (e_a(runs, &b), e_a(runs, &main(v, 1))) {
                bnd.push((v, eb));
                bdiff = Some(bdiff.unwrap_or(0.0).max((eb - ea).abs()));
            }
        }
        if let Some(d) = bdiff {
            out.values.insert("boundary_only_abs_diff".into(), d);
        }
        let bnd = Series::from_samples("boundary-only wall: e model A (θ = π/72)", "e", &bnd);

        // The Δt / method check of Ch. 2.1.3.
        let (r, v) = p.dt_check;
        let pair = [false, true].map(|rk4| e_a(runs, &ARun { rk4, ..fr(r, v, 1, A0) }));
        if let [Some(fr), Some(rk)] = pair {
            out.values.insert("dt_sensitivity".into(), (fr - rk).abs());
        }

        // Size diagnostic (a0 R = 500 at every size) and model A's a0 diagnostic.
        let mut diag = vec![];
        for v in V_SIZES {
            let size: Vec<(f64, f64)> = p
                .sizes
                .iter()
                .flat_map(|&r| (1..=p.size_orientations).map(move |n| (r, n)))
                .filter_map(|(r, n)| e_a(runs, &fr(r, v, n, A0)).map(|e| (r, e)))
                .collect();
            let size =
                Series::from_samples(format!("size: e model A vs R/d0 at v = {v}c (a0 R = 500, FR)"), "e", &size);
            let eb = at(&b1189, v).or_else(|| b_get(runs, 1189, A0, v, "e")).unwrap_or(f64::NAN);
            for q in &size.points {
                out.notes.push(format!(
                    "Size diagnostic, v = {v}c: R = {} d0 (a0 d0 = {}): e_A = {:.4} ({} orientation(s)), \
                     e_B1189 − e_A = {:.4}.",
                    q.x,
                    A0 / q.x,
                    q.mean,
                    q.n,
                    eb - q.mean
                ));
            }
            diag.push(size);
        }
        let a0_a: Vec<(f64, f64)> =
            A0_SET_A.iter().filter_map(|&a| e_a(runs, &fr(R_A, V_SERIES, 1, a)).map(|e| (1.0 / a, e))).collect();
        let a0_a =
            Series::from_samples(format!("a0: e model A vs 1/(a0 R) at v = {V_SERIES}c (θ = π/72, FR)"), "e", &a0_a);
        out.notes.push(format!(
            "Model A's a0 dependence at v = {V_SERIES}c: {} (model B N=437: {}).",
            a0_a.points
                .iter()
                .rev()
                .map(|q| format!("a0 R = {}: {:.4}", (1.0 / q.x).round(), q.mean))
                .collect::<Vec<_>>()
                .join(", "),
            A0_SET
                .iter()
                .filter_map(|&a| b_get(runs, 437, a, V_SERIES, "e").map(|e| format!("{a}: {e:.4}")))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        diag.push(a0_a);

        // Energy: the largest integration error relative to the energy the impact loses.
        let mut ratio = 0.0f64;
        for r in runs {
            if let (Some(err), Some(e)) = (r.get("energy_error"), r.get("e")) {
                ratio = ratio.max(err / (1.0 - e * e).abs().max(1e-300));
            }
        }
        out.values.insert("energy_error_over_loss".into(), ratio);

        // Convergence series of model B at V_SERIES (Ch. 2.1.2).
        let modes: Vec<(f64, f64, f64)> = MODE_SETS
            .iter()
            .filter_map(|&(_, n)| b_get(runs, n, A0, V_SERIES, "e").map(|e| (n as f64, 1.0 / (n as f64).sqrt(), e)))
            .collect();
        let a0s: Vec<(f64, f64, f64)> =
            A0_SET.iter().filter_map(|&a| b_get(runs, 437, a, V_SERIES, "e").map(|e| (a, 1.0 / a, e))).collect();
        let fit_modes: Vec<&(f64, f64, f64)> = modes.iter().filter(|m| m.0 >= MODES_FIT_FROM as f64).collect();
        let mut extra = vec![];
        for (key, what, pts, all) in
            [("modes", "1/√N", fit_modes, &modes), ("a0", "1/(a0 R)", a0s.iter().collect::<Vec<_>>(), &a0s)]
        {
            let name = format!("convergence: e model B vs {what} at v = {V_SERIES}c");
            let s: Vec<(f64, f64)> = all.iter().map(|m| (m.1, m.2)).collect();
            extra.push(Series::from_samples(&name, "e", &s));
            let (x, y): (Vec<f64>, Vec<f64>) = pts.iter().map(|m| (m.1, m.2)).unzip();
            let Some((a, b, se, rms)) = line(&x, &y) else {
                out.notes.push(format!("{key} series: too few points for a line"));
                continue;
            };
            out.fits.insert(format!("e_inf_{key}"), FitParam { value: a, stderr: se });
            out.values.insert(format!("slope_{key}"), b);
            let spread =
                y.iter().fold(f64::NEG_INFINITY, |m, &q| m.max(q)) - y.iter().fold(f64::INFINITY, |m, &q| m.min(q));
            out.values.insert(format!("{key}_fit_rms_over_spread"), rms / spread);
            let mut xs = vec![0.0];
            xs.extend(all.iter().map(|m| m.1));
            xs.sort_by(f64::total_cmp);
            let fitted: Vec<(f64, f64)> = xs.iter().map(|&q| (q, a + b * q)).collect();
            extra.push(Series::from_samples(format!("{name}: linear fit"), "e", &fitted));
            out.notes.push(format!(
                "{what} extrapolation at v = {V_SERIES}c over {} points: e_∞ = {a:.5} ± {se:.5}, slope {b:.4}, \
                 rms residual {rms:.1e} ({:.1} % of the spread); points {}.",
                x.len(),
                100.0 * rms / spread,
                all.iter().map(|m| format!("{}: {:.5}", m.0, m.2)).collect::<Vec<_>>().join(", ")
            ));
        }
        if let (Some(f), Some(e)) = (out.fits.get("e_inf_modes").copied(), b_get(runs, 1189, A0, V_SERIES, "e")) {
            out.values.insert("e_inf_modes_minus_e_1189".into(), f.value - e);
        }

        let failed: Vec<&str> = runs.iter().filter(|r| r.result.is_err()).map(|r| r.spec.label.as_str()).collect();
        if !failed.is_empty() {
            out.notes.push(format!("{} of {} runs failed: {}", failed.len(), runs.len(), failed.join(", ")));
        }
        out.series = vec![series_a, b437, b1189, gap, gap_low, bnd];
        out.series.extend(diag);
        out.series.extend(extra);
        Ok(out)
    }
}
