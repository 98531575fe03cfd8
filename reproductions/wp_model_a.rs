//! # Work–precision — model A on the potential wall
//!
//! **Claim.** Not a figure of the dissertation. Ch. 2.1.3 says that model A run with RK4 at
//! Δt = 1.6·10⁻³ √(m/κ) and with the 4th-order symplectic scheme at 5·10⁻³ √(m/κ) shows "no
//! differences in results"; here the error of e and the energy error of each integrator are
//! charted against the work, so that a user can pick the cheapest method for the accuracy
//! they need, and the measured convergence orders are checked against the methods' orders
//! (2 for velocity Verlet, 4 for RK4, Forest–Ruth and PEFRL).
//!
//! **Simulated.** `scene::presets::model_a`: the triangular disk of R = 10 d0 (367 points),
//! θ = π/72, on the potential wall (Eq 2.1) with a0 d0 = 25 (a0 R = 250: the dissertation's
//! a0 = 25/d0), at v = 0.1c and 0.01c, from the edge of the wall's range until separation.
//! Each method runs on a grid of Δt from 10⁻² to 1 √(m/κ) (six per decade), up to and
//! beyond its stability limit at this a0 (see `stability_dt`): runs that blow up are
//! expected there and listed in the notes. The reference is PEFRL at Δt = 2·10⁻³ √(m/κ);
//! its own error is estimated from PEFRL's smallest grid step as err(Δt₀)·(2·10⁻³/Δt₀)⁴ and reported.
//!
//! Work, orders and the error floor: `reproductions/shared/wp.rs`.
//!
//! **Fidelities.** quick = full (the runs take ≈ 25 s of CPU together).
//!
//! **Reference data:** `reference-data/wp_model_a.json`.

use super::shared::wp::{plot, reduce_sweep, Sweep};
use crate::harness::{FailureBound, HarnessError, Job, Outcome, Reproduction, RunConfig, RunResult, RunSpec};
use crate::integrate::Method;
use crate::scene::presets;
use std::collections::BTreeMap;

/// Disk radius in lattice constants: Δt in √(m/κ) = Δt in R/c × R/d0.
const R_OVER_D0: f64 = 10.0;
/// Orientation (Fig 2.2's first).
const THETA: f64 = std::f64::consts::PI / 72.0;
/// a0 R for a0 d0 = 25.
const A0: f64 = 250.0;
/// Impact speeds, c.
const SPEEDS: [f64; 2] = [0.1, 0.01];
/// Reference step, √(m/κ) (PEFRL).
const DT_REF: f64 = 2e-3;
/// The dissertation's steps, √(m/κ) (Ch. 2.1.3).
const DISSERTATION: [(Method, f64); 2] = [(Method::Rk4, 1.6e-3), (Method::ForestRuth, 5e-3)];

/// The Δt grid at speed `v`, √(m/κ): 10^(k/6) for k = −12 … 0 (10⁻² … 1), and down to
/// k = −15 (3.2·10⁻³) at 0.1c, where RK4 reaches its asymptotic order only below 10⁻².
fn grid(v: f64) -> Vec<f64> {
    let k0 = if v >= 0.1 { -15 } else { -12 };
    (k0..=0).map(|k| 10f64.powf(f64::from(k) / 6.0)).collect()
}

fn method_index(m: Method) -> f64 {
    Method::ALL.iter().position(|x| *x == m).unwrap_or(0) as f64
}

/// The case.
pub struct Case;

fn spec(label: String, m: Method, v: f64, dt: f64, reference: bool) -> RunSpec {
    let scene = presets::model_a(v, THETA, A0, R_OVER_D0, m, dt / R_OVER_D0);
    let coords = BTreeMap::from([
        ("method".to_string(), method_index(m)),
        ("v".to_string(), v),
        ("dt".to_string(), dt),
        ("reference".to_string(), if reference { 1.0 } else { 0.0 }),
    ]);
    RunSpec { label, coords, job: Job::impact(scene) }
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "wp_model_a"
    }

    fn title(&self) -> &'static str {
        "Work against precision: the error of e for each integrator, model A"
    }

    fn claim(&self) -> &'static str {
        "Each integrator's error of e falls as Δt to its order (2 for velocity Verlet, 4 for the others); the \
         dissertation's RK4 and Forest–Ruth steps give the same e."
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
            out.push(spec(format!("ref_v{v}"), Method::Pefrl, v, DT_REF, true));
            for (m, dt) in DISSERTATION {
                out.push(spec(format!("dissertation_{}_v{v}", m.name()), m, v, dt, false));
            }
            for m in Method::ALL {
                for dt in grid(v) {
                    out.push(spec(format!("{}_v{v}_dt{dt:.5}", m.name()), m, v, dt, false));
                }
            }
        }
        out
    }

    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let mut out = Outcome { plot: plot(&Method::ALL, &SPEEDS), ..Default::default() };
        let find = |label: &str| runs.iter().find(|r| r.spec.label == label);
        let mut worst_dissertation: f64 = 0.0;
        for &v in &SPEEDS {
            let reference = find(&format!("ref_v{v}"))
                .and_then(|r| r.get("e"))
                .ok_or_else(|| fail(format!("the reference run at v = {v}c failed")))?;
            out.values.insert(format!("e_ref_v{v}"), reference);
            for (m, _) in DISSERTATION {
                if let Some(e) = find(&format!("dissertation_{}_v{v}", m.name())).and_then(|r| r.get("e")) {
                    let d = (e - reference).abs();
                    out.values.insert(format!("dissertation_error_{}_v{v}", m.name()), d);
                    worst_dissertation = worst_dissertation.max(d);
                }
            }
            let sweep = Sweep {
                series_tag: format!("v={v}"),
                value_tag: format!("v{v}"),
                observable: "e",
                energy: true,
                what: format!("v = {v}c (Δt in √(m/κ))"),
                reference,
                methods: Method::ALL.to_vec(),
                runs: Method::ALL
                    .iter()
                    .flat_map(|&m| {
                        grid(v).into_iter().filter_map(move |dt| {
                            find(&format!("{}_v{v}_dt{dt:.5}", m.name())).map(|r| (m, dt, dt / R_OVER_D0, r))
                        })
                    })
                    .collect(),
            };
            reduce_sweep(&sweep, &mut out);
            // The reference's own error, from PEFRL's smallest grid step and the 4th order.
            let dt0 = grid(v)[0];
            if let Some(e) = find(&format!("pefrl_v{v}_dt{dt0:.5}")).and_then(|r| r.get("e")) {
                out.values.insert(format!("reference_error_v{v}"), (e - reference).abs() * (DT_REF / dt0).powi(4));
            }
        }
        out.values.insert("dissertation_steps_max_error".into(), worst_dissertation);
        Ok(out)
    }
}
