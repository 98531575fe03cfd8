//! # Fig. 5.4 — μ against Ψ₁ on a soft wall, with the Eq. 5.10 fit (Ch. 5.3)
//!
//! **Claim.** "Figure 5.4 shows μ has a peak around Ψ₁ = 3.0"; Eq. 5.10 with the fitting
//! parameters ζ = 0.397 and η_tρ = 0.163 c/R "reproduces our numerical result".
//!
//! **Simulated.** The soft-wall sweeps of Fig. 5.2 in the stiff reading (pool `ch5`,
//! `shared::ch5::literal_plan` and `stiff_plan`; scene, readings and status in `fig5_02`'s module docs): μ = |J·t|/|J·n| with J the wall's impulse on the disk
//! (observable `mu`).
//!
//! **Fit.** `fit::theory_fits::friction_eq5_10`: ζ and η_tρ of Eq. 5.10,
//! μ = |ζ tan γ − η_tρ tan γ π (R/c) √ln(4c/(|v(0)| cos γ))|/(e + 1), with e the measured mean
//! at each angle ("e is the cross point in Fig. 5.2"), weighted by the standard errors of the
//! mean μ. Note (`theory_fits` docs): with the dissertation's values the bracket never changes
//! sign for |v| = 0.1 c, so Eq. 5.10 with ζ = 0.397, η_tρ = 0.163 c/R has no peak; the curve with
//! those values is drawn too.
//!
//! **Status.** In the crate's bond-length reading every soft-wall impact at |v| = 0.1 c blows up
//! (`fig5_02`); the sweep therefore runs in the stiff reading (every spring ×24.3, E = 9.54·10³,
//! `FoldRule::Facing`), where every impact tried completes. The quick tier runs 4 angles × 3
//! lattices (`shared::ch5::QUICK_PSI1`): enough to place a peak and fit Eq. 5.10, too few samples
//! to resolve them (their entries declare `quick_inconclusive`). `psi1_at_mu_peak` is an argmax
//! over the grid (`Outcome::discrete`): its interval is the bootstrap's central 95 %. Measured with `examples/ch5_stiffness_probe` (4 lattices): mean μ = 0.17, 0.24,
//! 0.40, 0.34, 0.33, 0.33, 0.33 at Ψ₁ = 0.5, 1, 2, 3, 4.5, 6, 8, a peak near 2 rather than 3.
//! Full fidelity (commit 4c437e73, 12 angles × 100 lattices): μ rises from 0.09 to 0.358 at Ψ₁ = 2 and 3
//! and stays at 0.34–0.35 up to Ψ₁ = 10: `psi1_at_mu_peak` = 2 (reproduced, at the band's edge;
//! a plateau more than a peak); the Eq. 5.10 fit gives ζ = 2.0, η_tρ = 0.254 c/R with χ²/dof = 61
//! (known deviations: the fitted curve peaks near Ψ₁ = 4.5 and falls where the data level off).
//!
//! **Fidelities.** As `fig5_02` (the same runs): quick the literal sweep at 4 Ψ₁ × 3 samples.
//!
//! **Readings of the surfaces (since 2026-12-22).** The entries judge the literal reading's
//! soft-wall sweep (`shared::ch5::MAIN_SOFT`, fig5_02's); the present reading's sweep described
//! above is the variant `present` (full fidelity, values `<name>_present`). Measured (2026-12-22,
//! `restitution run fig5_04 --full` on the committed cache, 1200 impacts): the mean μ falls
//! monotonically from 0.064 at Ψ₁ = 0.25 to 0.013 at Ψ₁ = 10, no peak (`psi1_at_mu_peak` = 0.25, a
//! declared deviation); Eq. 5.10 fits ζ = 0.197 ± 0.014, η_tρ = 0.026 ± 0.002 c/R (χ²/dof = 64).
//! The literal wall, the convex hull's top with a few long facets, grips the disk little, as in
//! Ch. 4 (fig4_06: μ0 = 0.004).
//!
//! **Reference data:** `reference-data/fig5_04.json`.

use super::shared::ch5::{self as c5, SPEED};
use crate::fit::theory_fits::friction_eq5_10;
use crate::harness::{Curve, FitParam, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec};
use crate::theory::louge_tilt;

/// The case.
pub struct Case;

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig5_04"
    }

    fn title(&self) -> &'static str {
        "mu against Psi1 on a soft wall, with the Eq. 5.10 fit"
    }

    fn claim(&self) -> &'static str {
        "On a soft wall μ = |J·t|/|J·n| peaks near Ψ₁ = 3.0; Eq. 5.10 fits it with ζ = 0.397, η_tρ = 0.163 c/R."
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
        let mut out = mu_values(runs, c5::MAIN_SOFT);
        out.plot = PlotSpec {
            x_label: "Ψ₁ = tan γ".into(),
            y_label: "μ".into(),
            series: vec!["mu".into(), "mu (present)".into()],
            ..Default::default()
        };
        // The present reading, a named variant (full fidelity).
        if c5::has(runs, c5::STIFF) {
            super::shared::merge_variant(&mut out, mu_values(runs, c5::STIFF), super::shared::PRESENT_NAME);
        }
        Ok(out)
    }
}

/// The μ peak and the Eq. 5.10 fit of one soft-wall sweep (`prefix`: `shared::ch5::MAIN_SOFT`
/// or `STIFF`).
fn mu_values(runs: &[RunResult], prefix: &str) -> Outcome {
    let mut out = Outcome::default();
    let s = match c5::sweep(runs, prefix) {
        Ok(s) => s,
        Err(why) => {
            for k in ["psi1_at_mu_peak", "zeta", "eta_t_rho"] {
                out.pending.insert(k.into(), why.clone());
            }
            out.series.push(c5::series(runs, prefix, "mu", "mu"));
            return out;
        }
    };
    if let Some((x, m)) = c5::peak(&s.mu) {
        out.values.insert("psi1_at_mu_peak".into(), x);
        out.values.insert("mu_max".into(), m);
        out.discrete.insert("psi1_at_mu_peak".into());
        out.notes.push(format!(
            "Largest mean μ {m:.3} at Ψ₁ = {x}; mean μ per Ψ₁: {}.",
            s.mu.points.iter().map(|p| format!("{}: {:.3}", p.x, p.mean)).collect::<Vec<_>>().join(", ")
        ));
    }
    let pts: Vec<(f64, f64, f64, f64)> = s
        .angles
        .iter()
        .filter(|a| a.0 > 0.0)
        .filter_map(|&(x, e, mu)| {
            let se = s.mu.points.iter().find(|p| p.x == x)?.se?;
            Some((x, mu, se, e))
        })
        .collect();
    let (psi, mu, se, e): (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) =
        pts.iter().fold((vec![], vec![], vec![], vec![]), |mut v, p| {
            v.0.push(p.0);
            v.1.push(p.1);
            v.2.push(p.2);
            v.3.push(p.3);
            v
        });
    let curve = |zeta: f64, eta: f64| -> Vec<f64> {
        psi.iter()
            .zip(&e)
            .map(|(&p, &ei)| louge_tilt::friction_eq5_10(p, SPEED, zeta, eta, ei).unwrap_or(f64::NAN))
            .collect()
    };
    match friction_eq5_10(&psi, &mu, Some(&se), &e, SPEED, None) {
        Ok(f) => {
            let (z, h) = (&f.params[0], &f.params[1]);
            out.fits.insert("zeta".into(), FitParam { value: z.value, stderr: z.stderr });
            out.fits.insert("eta_t_rho".into(), FitParam { value: h.value, stderr: h.stderr });
            out.notes.push(format!(
                "Eq. 5.10 fit: ζ = {:.3} ± {:.3}, η_tρ = {:.4} ± {:.4} c/R, χ²/dof = {}.",
                z.value,
                z.stderr,
                h.value,
                h.stderr,
                f.reduced_chi2.map_or("-".into(), |c| format!("{c:.2}"))
            ));
            out.curves.push(Curve::line("Eq. 5.10 (fit)", psi.clone(), curve(z.value, h.value)));
        }
        Err(err) => {
            out.pending.insert("zeta".into(), format!("Eq. 5.10 fit failed: {err}"));
            out.pending.insert("eta_t_rho".into(), format!("Eq. 5.10 fit failed: {err}"));
        }
    }
    out.curves.push(Curve::line("Eq. 5.10, ζ = 0.397, η_tρ = 0.163 c/R", psi.clone(), curve(0.397, 0.163)));
    out.series.extend([s.mu, s.e]);
    out
}
