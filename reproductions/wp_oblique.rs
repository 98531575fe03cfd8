//! # Work–precision — the Ch. 4 oblique disk–wall scene
//!
//! **Claim.** Not a figure of the dissertation. Ch. 4.1 runs the random disk on the random
//! wall with "the fourth order symplectic numerical method with the time step Δt ≃ 10⁻³ R/c".
//! Here the errors of e and β of each integrator at two incidence angles are charted against
//! the work, the dissertation's step is checked against a converged reference, and the
//! convergence orders are measured against the methods' orders (2 for velocity Verlet, 4 for
//! the others).
//!
//! **Simulated.** `scene::presets::oblique_ch4_centred` (the scene of Figs 4.5–4.7: rough
//! random disk k_a = 1, k_b = 10⁻³ on the rough random 8R × 2R wall k_a = 10, sides fixed,
//! surface contact Eq 1.15–1.16 with a0 = 300/R) at v_n = 0.1c and γ = 30° and 70°
//! (cot γ = 1.73 and 0.36: sticking and sliding), sample seed 1001 (the pool's sample 0).
//! Each method runs on a grid of Δt from 10^(−3.5) to 10⁻² R/c (six per decade); the reference
//! is PEFRL at Δt = 10⁻⁴ R/c.
//!
//! **What the scene does to the orders.** The surface springs of Eq 1.15 exist only while a disk
//! point is within l_th of the wall chain, so the force jumps when a pair crosses l_th: the
//! right-hand side is discontinuous in time, and neither the orders nor a symplectic method's
//! bounded energy error can be expected once the error is set by when, to within a step, the
//! pairs switch. A probe at 400 + 400 points (PEFRL, γ = 70°) gave e = 0.843302 (Δt = 10⁻⁴),
//! 0.843299 (2·10⁻⁴), 0.843409 (5·10⁻⁴), 0.843284 (10⁻³): errors of 10⁻⁴ that do not fall with
//! Δt, and energy errors 5·10⁻⁷ even at 10⁻⁴ (at γ = 30° the same steps agree to 3·10⁻⁷).
//! The order entries keep the methods' orders as their bands: where the discontinuity wins,
//! they deviate, and that is the finding.
//!
//! **Measured (quick, 400 + 400 points, Δt = 10⁻³ … 10⁻² R/c, reference PEFRL at 2·10⁻⁴).**
//! The dissertation's step: |Δe| = 1.1·10⁻⁶ (30°), 3.5·10⁻⁴ (70°); |Δβ| = 1.7·10⁻⁵, 3.0·10⁻⁵.
//! Apparent orders (30°/70°): Forest–Ruth 1.03/−0.06, PEFRL 0.82/1.31, RK4 1.64/1.77, velocity
//! Verlet 2.17/2.05 (the quick grid of commit b3a549bf, down to 3.2·10⁻⁴ R/c with the reference at
//! 10⁻⁴: 0.32/0.09, 0.83/0.98, 1.16/0.60, 1.49/1.71): errors scatter between 10⁻⁷ and 10⁻³ instead
//! of falling as Δt^p, and the symplectic methods' energy errors fall only slowly (Forest–Ruth at
//! 70°: 2.3·10⁻⁴ at 10⁻² R/c, 1.6·10⁻⁶ at 3.2·10⁻⁴). At 400 points a0 l_th ≈ 26, so the threshold
//! jump (∝ e^{−a0 l_th}) is negligible and the valley switches dominate. **Which method:** on this
//! scene a higher order buys nothing; the cheapest to |Δe| ≤ 10⁻⁴ on the grid of b3a549bf was
//! velocity Verlet at 30° (147 force evaluations per R/c, against Forest–Ruth's 300) and
//! Forest–Ruth at 70° (440, velocity Verlet 464), and nothing reaches 10⁻⁸. For the statistics of
//! Figs 4.5–4.7 (sample spread ≈ 0.05) any stable step is converged: the Ch. 4 pool now runs
//! velocity Verlet at 10⁻³ R/c (`shared::ch4`, `reproductions/shared/economies.rs`).
//!
//! **At the dissertation's 1600 + 1600 points (probes of commit 8910169a, `restitution preset oblique`, seed
//! 1).** Single impacts are far from converged: e = 0.6510 (Forest–Ruth 10⁻³ R/c) against 0.6762
//! (PEFRL 2.5·10⁻⁴) at γ = 30°, β −0.247 against −0.322; at γ = 70° e 0.525 against 0.524, β
//! −0.707 against −0.690. (At 1600 points a0 l_th ≈ 13 and the threshold jump, ≈ 0.1 m c²/R a
//! pair, adds to the valley switches.) The ensemble is converged: over the 12 samples of the pool
//! at cot γ = 4 (`cargo run --release --example ch4_speed_scan -- 0.1 12 0.25 2.5e-4 forest_ruth`)
//! e = 0.6955 ± 0.024, β = −0.117 ± 0.21 at 2.5·10⁻⁴ R/c against 0.6972 ± 0.022, −0.102 ± 0.22 at
//! the dissertation's 10⁻³. Velocity Verlet at 3·10⁻³ R/c (stable, energy error ≈ 10⁻⁴, ≈ 6× less
//! CPU than Forest–Ruth at 10⁻³) gives over cot γ = 6.7 … 2.5 (12 samples each) e = 0.712, 0.705,
//! 0.699, 0.677, 0.679 against Forest–Ruth's 0.709, 0.702, 0.697, 0.680, 0.672, and β within its
//! standard error (≈ 0.2). Commit 06a89d8e paired the pool's 108 quick impacts: 3·10⁻³ R/c is rejected
//! (its energy errors at grazing incidence break fig4_05's `e_error_from_energy` band), velocity
//! Verlet at 10⁻³ R/c is adopted (`reproductions/shared/economies.rs`).
//!
//! Work, orders and the error floor: `reproductions/shared/wp.rs`.
//!
//! **Fidelities.** quick: 400 + 400 points, Δt = 10⁻³ … 10⁻² R/c and the reference at 2·10⁻⁴
//! (≈ 45 s of run time; the steps below 10⁻³ were 62 % of the earlier grid's 175 s, commit d78d5bd9); full: the
//! dissertation's 1600 + 1600 points, Δt = 3.2·10⁻⁴ … 10⁻² R/c, reference at 10⁻⁴ (364 s of run
//! time measured, on a loaded machine).
//!
//! **Measured (full).** Every method's |Δe| lies between 10⁻³ and 8·10⁻² at every step of the
//! grid (apparent orders −0.5 … 0.2), |Δβ| up to 0.1, while the energy errors still fall from
//! 10⁻² to 10⁻⁵: at 1600 points one impact's e and β are sensitive to any perturbation at the
//! level of the sample spread, and only ensemble means converge (see below). With l_th doubled
//! (so the threshold jump ≈ e^(−26) vanishes) Forest–Ruth at 10⁻³ and PEFRL at 2.5·10⁻⁴ still
//! differ by 0.036 in e: the sensitivity is not the threshold's.
//!
//! **Reference data:** `reference-data/wp_oblique.json`.

use super::shared::wp::{plot_tags, reduce_sweep, Sweep};
use crate::fit::linear;
use crate::harness::{FailureBound, Fidelity, HarnessError, Job, Outcome, Reproduction, RunConfig, RunResult, RunSpec};
use crate::integrate::Method;
use crate::scene::presets;
use std::collections::BTreeMap;

/// Incidence angles γ from the normal, degrees.
const GAMMAS: [f64; 2] = [30.0, 70.0];
/// Normal speed, c (Ch. 4.3).
const V_N: f64 = 0.1;
/// Reference step, R/c (PEFRL).
const DT_REF: f64 = 1e-4;
/// The reference step at quick fidelity, R/c: at 400 + 400 points PEFRL at 2·10⁻⁴ and 10⁻⁴
/// agree to 3·10⁻⁶ in e (module doc), far below the grid's errors and the 10⁻⁴ band.
const DT_REF_QUICK: f64 = 2e-4;
/// The dissertation's step, R/c (Ch. 4.1), with its 4th-order symplectic scheme.
const DISSERTATION: (Method, f64) = (Method::ForestRuth, 1e-3);
/// Scene seed: sample 0 of the `ch4` pool.
const SEED: u64 = 1001;
/// Observables charted, with their axis labels.
const OBSERVABLES: [(&str, &str); 2] = [("e", "|e − e_ref|"), ("beta", "|β − β_ref|")];

/// The Δt grid, R/c: 10^(k/6) for k = −21 … −12 (3.2·10⁻⁴ … 10⁻²) at full fidelity, k = −18 …
/// −12 (one decade, 10⁻³ … 10⁻²) at quick, where the steps below 10⁻³ cost most of the case
/// (62 % of its run time) and add nothing the full tier does not show.
fn grid(fidelity: Fidelity) -> Vec<f64> {
    let k0 = match fidelity {
        Fidelity::Quick => -18,
        Fidelity::Full => -21,
    };
    (k0..=-12).map(|k| 10f64.powf(f64::from(k) / 6.0)).collect()
}

/// The reference run's step.
fn dt_ref(fidelity: Fidelity) -> f64 {
    match fidelity {
        Fidelity::Quick => DT_REF_QUICK,
        Fidelity::Full => DT_REF,
    }
}

/// Points in the disk and in the wall.
fn points(cfg: &RunConfig) -> usize {
    match cfg.fidelity {
        Fidelity::Quick => 400,
        Fidelity::Full => 1600,
    }
}

fn spec(cfg: &RunConfig, label: String, m: Method, gamma: f64, dt: f64) -> RunSpec {
    let n = points(cfg);
    let mut scene = presets::oblique_ch4_centred(gamma.to_radians(), V_N, n, n, 0.03, SEED);
    scene.integrator = m;
    scene.dt = dt;
    let coords = BTreeMap::from([
        ("method".to_string(), Method::ALL.iter().position(|x| *x == m).unwrap_or(0) as f64),
        ("gamma".to_string(), gamma),
        ("dt".to_string(), dt),
    ]);
    RunSpec { label, coords, job: Job::impact(scene) }
}

/// Where [`reduce_sweep`] found too few points for an order fit (errors that never fall below
/// the floor, or never below 10⁻⁴), the apparent order over every successful grid step: the
/// least-squares slope of ln |Δ| against ln Δt, inserted under the same name with a note. A
/// converging method gives its order; an error that does not fall with Δt gives ≈ 0.
fn apparent_orders(s: &Sweep, out: &mut Outcome) {
    for &m in &s.methods {
        let name = format!("order_{}_{}", m.name(), s.value_tag);
        if out.values.contains_key(&name) {
            continue;
        }
        let pts: Vec<(f64, f64)> = s
            .runs
            .iter()
            .filter(|r| r.0 == m)
            .filter_map(|r| r.3.get(s.observable).map(|x| (r.1.ln(), (x - s.reference).abs().max(1e-16).ln())))
            .collect();
        if pts.len() < 3 {
            continue;
        }
        let (x, y): (Vec<f64>, Vec<f64>) = pts.into_iter().unzip();
        if let Ok(f) = linear(&x, &y, None) {
            let slope = f.value("slope").unwrap_or(f64::NAN);
            out.values.insert(name, slope);
            out.notes.push(format!(
                "{m} at {}: apparent order {slope:.2} of |Δ{}| over all {} successful steps (no asymptotic range)",
                s.what,
                s.observable,
                x.len()
            ));
        }
    }
}

/// The case.
pub struct Case;

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "wp_oblique"
    }

    fn title(&self) -> &'static str {
        "Work against precision: the errors of e and β for each integrator, the Ch. 4 oblique scene"
    }

    fn claim(&self) -> &'static str {
        "The dissertation's Forest–Ruth step 10⁻³ R/c gives converged e and β on the Ch. 4 scene; each \
         integrator's error falls as Δt to its order (2 for velocity Verlet, 4 for the others)."
    }

    fn failure_bound(&self, runs: usize) -> FailureBound {
        FailureBound::all(
            runs,
            "the study steps past each integrator's stable step on purpose: a blow-up there is a measurement",
        )
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut out = Vec::new();
        for &g in &GAMMAS {
            out.push(spec(cfg, format!("ref_g{g}"), Method::Pefrl, g, dt_ref(cfg.fidelity)));
            out.push(spec(cfg, format!("dissertation_g{g}"), DISSERTATION.0, g, DISSERTATION.1));
            for m in Method::ALL {
                for dt in grid(cfg.fidelity) {
                    out.push(spec(cfg, format!("{}_g{g}_dt{dt:.6}", m.name()), m, g, dt));
                }
            }
        }
        out
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let tags: Vec<String> = GAMMAS.iter().map(|g| format!("g={g}")).collect();
        let mut out = Outcome { plot: plot_tags(&Method::ALL, &OBSERVABLES, &tags), ..Default::default() };
        let find = |label: &str| runs.iter().find(|r| r.spec.label == label);
        for (obs, _) in OBSERVABLES {
            let mut worst: f64 = 0.0;
            for &g in &GAMMAS {
                let reference = find(&format!("ref_g{g}"))
                    .and_then(|r| r.get(obs))
                    .ok_or_else(|| fail(format!("the reference run at γ = {g}° failed")))?;
                let tag = if obs == "e" { format!("g{g}") } else { format!("{obs}_g{g}") };
                out.values.insert(format!("{obs}_ref_g{g}"), reference);
                if let Some(x) = find(&format!("dissertation_g{g}")).and_then(|r| r.get(obs)) {
                    out.values.insert(format!("dissertation_error_{tag}"), (x - reference).abs());
                    worst = worst.max((x - reference).abs());
                }
                let sweep = Sweep {
                    series_tag: format!("g={g}"),
                    value_tag: tag,
                    what: format!("γ = {g}° (Δt in R/c)"),
                    observable: obs,
                    energy: obs == "e",
                    reference,
                    methods: Method::ALL.to_vec(),
                    runs: Method::ALL
                        .iter()
                        .flat_map(|&m| {
                            grid(cfg.fidelity).into_iter().filter_map(move |dt| {
                                find(&format!("{}_g{g}_dt{dt:.6}", m.name())).map(|r| (m, dt, dt, r))
                            })
                        })
                        .collect(),
                };
                reduce_sweep(&sweep, &mut out);
                apparent_orders(&sweep, &mut out);
            }
            out.values.insert(format!("dissertation_step_max_error_{obs}"), worst);
        }
        for &g in &GAMMAS {
            if let Some(r) = find(&format!("ref_g{g}")) {
                if let Some(de) = r.get("energy_error") {
                    out.values.insert(format!("reference_energy_error_g{g}"), de);
                }
            }
        }
        Ok(out)
    }
}
