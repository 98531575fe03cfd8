//! # Work–precision — model B on the potential wall
//!
//! **Claim.** Not a figure of the dissertation. Model B was run with "the fourth order
//! symplectic integral method with Δt = 5.0 × 10⁻³ R/c" (Ch. 2.1.3). Here the error of e of
//! each integrator is charted against the work, and the measured convergence orders are
//! checked against the methods' orders (RK4 4, velocity Verlet 2, Forest–Ruth 4, PEFRL 4).
//! All four integrators run on model B (commit 97aaa2b5 lifted `ModelB::validate`'s restriction to
//! the symplectic compositions). How e converges in the number of modes and in a0 is fig2_02's business (its
//! tables `e vs 1/sqrt(N)` and `e vs 1/(a0 R)`).
//!
//! **Simulated.** `Job::ModalImpact` with `ModelB::with_modes(15, 110)` (N = 110 modes,
//! n ≤ 15; ν = 1/3, a0 = 500/R, V1 = M c² a0 R/2, the default quadrature) and
//! `ImpactRun::at(v)` at v = 0.1c and 0.01c, T = 0. N = 110 instead of 437 keeps the sweep
//! cheap; the integrator error depends on the stiffest frequencies present, which at these
//! speeds are the wall's (a0 v ≈ 50 c/R at 0.1c) rather than the modes' (ω_max R/c ≈ 20 for
//! n ≤ 15), so the ranking of the methods should carry over. Each method runs on a grid of
//! Δt from 10⁻³ to 10⁻¹ R/c (six per decade), up to and beyond its stability limit: runs that
//! blow up there are expected and listed in the notes. The reference is PEFRL at
//! Δt = 2·10⁻⁴ R/c.
//!
//! Work, orders and the error floor: `reproductions/shared/wp.rs`.
//!
//! **Fidelities.** quick = full (≈ 8 s of CPU).
//!
//! **Reference data:** `reference-data/wp_model_b.json`.

use super::shared::wp::{plot, reduce_sweep, Sweep};
use crate::harness::{FailureBound, HarnessError, Job, Outcome, Reproduction, RunConfig, RunResult, RunSpec};
use crate::integrate::Method;
use crate::modal::{ImpactRun, ModelB};
use std::collections::BTreeMap;

/// The methods compared: all of [`Method::ALL`].
const METHODS: [Method; 4] = Method::ALL;
/// Impact speeds, c.
const SPEEDS: [f64; 2] = [0.1, 0.01];
/// Reference step, R/c (PEFRL).
const DT_REF: f64 = 2e-4;
/// The dissertation's model-B step, R/c (Forest–Ruth, Ch. 2.1.3).
const DT_DISSERTATION: f64 = 5e-3;

/// The Δt grid, R/c: 10^(k/6) for k = −18 … −6 (10⁻³ … 10⁻¹).
fn grid() -> Vec<f64> {
    (-18..=-6).map(|k| 10f64.powf(f64::from(k) / 6.0)).collect()
}

fn model(method: Method, dt: f64) -> ModelB {
    let mut m = ModelB::with_modes(15, 110);
    m.method = method;
    m.dt = dt;
    m
}

fn spec(label: String, m: Method, v: f64, dt: f64) -> RunSpec {
    let coords = BTreeMap::from([
        ("method".to_string(), Method::ALL.iter().position(|x| *x == m).unwrap_or(0) as f64),
        ("v".to_string(), v),
        ("dt".to_string(), dt),
    ]);
    RunSpec { label, coords, job: Job::ModalImpact { model: model(m, dt), run: ImpactRun::at(v), trace_points: 0 } }
}

/// The case.
pub struct Case;

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "wp_model_b"
    }

    fn title(&self) -> &'static str {
        "Work against precision: the error of e for each integrator, model B"
    }

    fn claim(&self) -> &'static str {
        "The errors of e fall as Δt⁴ (RK4, Forest–Ruth, PEFRL) and Δt² (velocity Verlet); the dissertation's \
         Forest–Ruth step 5·10⁻³ R/c is converged."
    }

    fn failure_bound(&self, runs: usize) -> FailureBound {
        FailureBound::all(
            runs,
            "the study steps past each integrator's stable step on purpose: a blow-up there is a measurement",
        )
    }

    fn runs(&self, _cfg: &RunConfig) -> Vec<RunSpec> {
        let mut out = Vec::new();
        for &v in &SPEEDS {
            out.push(spec(format!("ref_v{v}"), Method::Pefrl, v, DT_REF));
            out.push(spec(format!("dissertation_v{v}"), Method::ForestRuth, v, DT_DISSERTATION));
            for m in METHODS {
                for dt in grid() {
                    out.push(spec(format!("{}_v{v}_dt{dt:.6}", m.name()), m, v, dt));
                }
            }
        }
        out
    }

    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let mut out = Outcome { plot: plot(&METHODS, &SPEEDS), ..Default::default() };
        let find = |label: &str| runs.iter().find(|r| r.spec.label == label);
        let mut worst: f64 = 0.0;
        for &v in &SPEEDS {
            let reference = find(&format!("ref_v{v}"))
                .and_then(|r| r.get("e"))
                .ok_or_else(|| fail(format!("the reference run at v = {v}c failed")))?;
            out.values.insert(format!("e_ref_v{v}"), reference);
            if let Some(e) = find(&format!("dissertation_v{v}")).and_then(|r| r.get("e")) {
                out.values.insert(format!("dissertation_error_v{v}"), (e - reference).abs());
                worst = worst.max((e - reference).abs());
            }
            let sweep = Sweep {
                series_tag: format!("v={v}"),
                value_tag: format!("v{v}"),
                observable: "e",
                energy: true,
                what: format!("v = {v}c (Δt in R/c)"),
                reference,
                methods: METHODS.to_vec(),
                runs: METHODS
                    .iter()
                    .flat_map(|&m| {
                        grid()
                            .into_iter()
                            .filter_map(move |dt| find(&format!("{}_v{v}_dt{dt:.6}", m.name())).map(|r| (m, dt, dt, r)))
                    })
                    .collect(),
            };
            reduce_sweep(&sweep, &mut out);
        }
        out.values.insert("dissertation_step_max_error".into(), worst);
        Ok(out)
    }
}
