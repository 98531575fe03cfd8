//! # Fig. 5.7 — Eq. 5.5 with e_α measured at each angle (Ch. 5.4)
//!
//! **Claim.** "When we calculate e^α in Eq. (5.5) from the definition
//! e^α = −(v(t_f)·n_α)/(v(0)·n_α), the comparison between our numerical results and Eq. (5.5)
//! becomes as Fig. (5.7). Also in this case, the agreement seems to be fair."
//!
//! **Simulated.** The soft-wall sweeps of Fig. 5.2 in the stiff reading (pool `ch5`,
//! `shared::ch5::literal_plan`, judged, and `stiff_plan`, the variant `present` at full fidelity;
//! scene, readings and status in `fig5_02`).
//!
//! **Theory.** At each angle: tan α from Eqs. 5.3 (corrected) and 5.4 with the mean μ there and
//! |x_c − x_a| = 0.55 R; e_α = −(v(t_f)·n_α)/(v(0)·n_α), n_α = cos α n − sin α t, from each run's
//! centre-of-mass velocities before and after (`shared::ch5::e_alpha`), averaged over the
//! samples; then Eq. 5.5 via `theory::louge_tilt::cor_of_psi1` with that e_α; for ν = 0.075
//! (dissertation) and ν = 0.25 (our lattice, fig4_03).
//!
//! **Operational claim.** "Fair agreement": `rms_relative_difference` = rms over the angles of
//! (e_Eq5.5 − e_data)/e_data, with ν = 0.075.
//!
//! **Status.** The sweep runs in the stiff reading (`fig5_02`: the bond-length reading's soft-wall
//! impacts blow up). The quick tier runs 4 angles × 3 lattices
//! (`shared::ch5::QUICK_PSI1`), enough for the comparison. Full fidelity (commit 4c437e73): the measured e_α falls from 0.59–0.67
//! (Ψ₁ ≤ 2) to 0.26 (Ψ₁ = 10) with ν = 0.075; Eq. 5.5 with it follows the simulated e within an
//! rms relative difference of 6.6 % (4.9 % with our ν = 0.253): reproduced.
//!
//! **Fidelities.** As `fig5_02` (the same runs).
//!
//! **Literal reading (2026-12-22, `restitution run fig5_07 --full` on the committed cache).**
//! The measured e_α rises from 0.615 (Ψ₁ = 0.25) to 0.876 (Ψ₁ = 10) with ν = 0.075, and Eq. 5.5
//! with it follows the simulated e within an rms relative difference of 0.18 % (reproduced). The
//! agreement says little here: with the literal reading's small μ (0.013–0.064, fig5_04) the tilt
//! α of Eqs 5.3–5.4 is small, e_α differs from e by at most 0.04, and Eq. 5.5 with a small tilt
//! returns nearly e_α: the comparison is close to an identity. In the present reading (variant
//! `present`, μ ≈ 0.35) it is a test: 6.6 % (commit 4c437e73).
//!
//! **Reference data:** `reference-data/fig5_07.json`.

use super::shared::ch5::{self as c5, NU_DISSERTATION, NU_OURS};
use crate::harness::{Curve, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec};

/// The case.
pub struct Case;

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig5_07"
    }

    fn title(&self) -> &'static str {
        "e against Psi1 with Eq. 5.5 and e_alpha measured per angle"
    }

    fn claim(&self) -> &'static str {
        "Eq. 5.5 with e_α measured at each angle agrees fairly with the simulated e(Ψ₁) on the soft wall."
    }

    fn pool(&self) -> Option<&'static str> {
        Some("ch5")
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut runs = c5::literal_plan(cfg, c5::MAIN_SOFT, c5::SOFT);
        runs.extend(c5::stiff_plan(cfg));
        runs
    }

    /// Full tier: its runs are its pool's, whose estimate is counted for `fig5_02`.
    fn full_cost_estimate_s(&self) -> Option<f64> {
        Some(0.0)
    }
    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let mut out = alpha_values(runs, c5::MAIN_SOFT);
        out.plot = PlotSpec {
            x_label: "Ψ₁ = tan γ".into(),
            y_label: "e".into(),
            series: vec!["e".into(), "e (present)".into()],
            ..Default::default()
        };
        // The present reading, a named variant (full fidelity).
        if c5::has(runs, c5::STIFF) {
            super::shared::merge_variant(&mut out, alpha_values(runs, c5::STIFF), super::shared::PRESENT_NAME);
        }
        Ok(out)
    }
}

/// Eq. 5.5 with e_α measured per angle against one soft-wall sweep (`prefix`:
/// `shared::ch5::MAIN_SOFT` or `STIFF`).
fn alpha_values(runs: &[RunResult], prefix: &str) -> Outcome {
    let mut out = Outcome::default();
    let s = match c5::sweep(runs, prefix) {
        Ok(s) => s,
        Err(why) => {
            out.pending.insert("rms_relative_difference".into(), why);
            out.series.push(c5::series(runs, prefix, "e", "e"));
            return out;
        }
    };
    for nu in [NU_DISSERTATION, NU_OURS] {
        let curve = c5::cor_curve(&s, nu, |psi, ta| c5::mean_e_alpha(runs, prefix, psi, ta));
        let rel: Vec<f64> = curve
            .0
            .iter()
            .zip(&curve.1)
            .filter_map(|(x, t)| s.angles.iter().find(|a| a.0 == *x).map(|a| (t - a.1) / a.1))
            .collect();
        if !rel.is_empty() {
            let rms = (rel.iter().map(|r| r * r).sum::<f64>() / rel.len() as f64).sqrt();
            let key = if nu == NU_DISSERTATION {
                "rms_relative_difference".to_string()
            } else {
                format!("rms_relative_difference_nu{nu}")
            };
            out.values.insert(key, rms);
        }
        let ea: Vec<f64> = s
            .angles
            .iter()
            .filter_map(|a| c5::tan_alpha(a.2, nu).and_then(|ta| c5::mean_e_alpha(runs, prefix, a.0, ta)))
            .collect();
        out.notes.push(format!("ν = {nu}: measured e_α per angle {ea:.3?}."));
        out.curves.push(Curve::line(format!("Eq. 5.5, e_α measured, ν = {nu}"), curve.0, curve.1));
    }
    out.series.push(s.e);
    out
}
