//! # Fig. 4.7 — β against cot γ with the Maw–Barber–Fawcett theory (Ch. 4.3, App. B)
//!
//! **Claim.** With η = 1.015, e = 0.8, μ = 0.18, β_x = 3.02, β_z = 1 (Eqs 4.4–4.6) "the
//! result of random lattice model is consistent with the theory especially in small cot γ
//! region. In the intermediate region, the agreement of the data with the theory is worse
//! than that of other regions"; Ch. 4.4: "Our result is consistent with their theory
//! especially in the large and small region of cot γ".
//!
//! **Simulated.** The shared Ch. 4 plan (`shared::ch4`, pool `ch4`): the rough 1600-point
//! random disk on the rough random wall, v_n = 0.1c, tan γ = 0.1 … 6; β of the contact point
//! (Eq A.3), mean over samples per angle. The entries judge the literal reading's series
//! (`shared::ch4::MAIN`); the present reading's is the variant `present` (full fidelity, values
//! `<name>_present`).
//!
//! **Theory.** `theory::maw::MawParams::beta` (Eqs 4.4–4.6 with the corrections documented in
//! `theory::maw`), evaluated directly at each cot γ (the dissertation interpolated with a
//! cubic spline), with two parameter sets:
//! * *dissertation*: μ = 0.18, e = 0.8, η = 1.015, β_x = 3.02, β_z = 1 (Ch. 4.3);
//! * *scene*: β_x, β_z from Eq B.2 for the actual disks (radius of gyration √(I/M) of the
//!   samples' lattices, contact point (0, −R)) on an immovable wall (its sides are fixed;
//!   a free wall of equal mass would give β_x ≈ 2.09, noted), η from Eq B.5 with our
//!   lattice's ν = 0.25 (fig4_03, against the dissertation's 0.075), e = our mean e on
//!   2.5 ≤ cot γ ≤ 6, and μ from our Walton fit by Eq 4.7, μ = μ0 (1 + MR²/I) β_z/β_x.
//!
//! **Operational claims.** The angles are split by the regimes of the dissertation's
//! parameter set (App. B.3): *small* cot γ = gross slip (iii, cot γ < 1.34), *intermediate*
//! = slip–stick–slip (ii), *large* = initial stick (i, cot γ > 1/(μη²) = 5.39). Per region the
//! noise-corrected rms of (mean β − theory), √max(0, rms² − ⟨se²⟩), is `maw_rms_small`,
//! `maw_rms_intermediate`, `maw_rms_large` (and
//! `scene_rms_*` for the scene parameters, split by their own regimes). "Consistent in the
//! small region" is `maw_rms_small` in a band; "worse in the intermediate region" is
//! `maw_intermediate_excess` = rms_intermediate − max(rms_small, rms_large) > 0. At quick
//! fidelity the large region holds cot γ = 6.67 and 10, whose 6-sample means of β have standard
//! errors 0.47 and 0.69 (sample sd 1.2–1.7: spin from the normal impact divided by
//! v_t = 0.01–0.015c), several times the 0.15 band: `maw_rms_large` and
//! `maw_intermediate_excess` read *inconclusive* there, as their reference entries declare.
//!
//! **Fidelities.** As Figs 4.5/4.6 (the same runs): quick 10 angles × 6 samples, full 14 × 100.
//!
//! **Literal reading (2026-12-22, `restitution run fig4_07 --full` on the committed cache).**
//! Against the dissertation's parameter set: noise-corrected rms small 0.532 ± 0.016,
//! intermediate 1.38, large 0.87 ± 0.25; the intermediate region is still the worst
//! (`maw_intermediate_excess` = 0.51 ± 0.15), but our β stays near −1 (fig4_06), below Maw's
//! curve everywhere. With the scene's parameters (β_x = 4.00 from the literal disk's
//! I/MR² = 0.333, μ = 0.004 by Eq 4.7) the small region agrees (`scene_rms_small` = 0): Maw's
//! theory with the friction the scene has describes the near-frictionless slide. Present reading
//! (variant `present`): small 0.24, intermediate 0.64, large 0.09.
//!
//! **Reference data:** `reference-data/fig4_07.json`.

use super::shared::ch4::{self as ch4, MAIN, PRESENT};
use crate::harness::{Curve, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series};
use crate::theory::maw::{eta_eq_b5, inertia_coefficients_eq_b2, MawParams, MawRegime, RigidBody};
use crate::theory::walton::maw_mu_eq4_7;

/// Poisson's ratio of our random lattice (fig4_03).
const NU_OURS: f64 = super::shared::RANDOM_LATTICE_NU;

/// The case.
pub struct Case;

/// rms of (mean β − theory) per regime of `regimes` (i, ii, iii), `None` where a region has
/// no point.
fn rms_by_regime(s: &Series, theory: &MawParams, regimes: &MawParams) -> [Option<f64>; 3] {
    // Per regime: Σ residual², n, and the points' se² (for the noise correction √max(0, rms² − ⟨se²⟩)).
    let mut acc = [(0.0, 0usize); 3];
    let mut se: [Vec<f64>; 3] = Default::default();
    for p in &s.points {
        let (Ok(b), Ok(r)) = (theory.beta(p.x), regimes.beta(p.x)) else { continue };
        let i = match r.regime {
            MawRegime::GrossSlip => 0,
            MawRegime::SlipStickSlip => 1,
            MawRegime::InitialStick => 2,
        };
        acc[i].0 += (p.mean - b.beta).powi(2);
        acc[i].1 += 1;
        se[i].extend(p.se);
    }
    let mut k = 0;
    acc.map(|(s, n)| {
        let r = (n > 0).then(|| crate::harness::bootstrap::noise_corrected((s / n as f64).sqrt(), &se[k]));
        k += 1;
        r
    })
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig4_07"
    }

    fn title(&self) -> &'static str {
        "Tangential restitution against cot γ with the Maw–Barber–Fawcett theory"
    }

    fn claim(&self) -> &'static str {
        "β(cot γ) of the rough random disk agrees with Maw's theory (η = 1.015, e = 0.8, μ = 0.18, β_x = 3.02) best at small (and large) cot γ, worst in between."
    }

    fn pool(&self) -> Option<&'static str> {
        Some(ch4::POOL)
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut runs = ch4::main_plan(cfg);
        if cfg.fidelity == crate::harness::Fidelity::Full {
            runs.extend(ch4::present_plan(cfg));
        }
        runs
    }

    /// Full tier: its runs are its pool's, whose estimate is counted for `fig4_05`.
    fn full_cost_estimate_s(&self) -> Option<f64> {
        Some(0.0)
    }
    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let mut out = reduce_series(runs, MAIN).map_err(fail)?;
        out.plot = PlotSpec {
            x_label: "cot γ".into(),
            y_label: "tangential restitution β".into(),
            series: vec!["beta".into(), "beta (present)".into()],
            ..Default::default()
        };
        // The present reading, a named variant (full fidelity).
        if ch4::has(runs, PRESENT) {
            let present = reduce_series(runs, PRESENT).map_err(fail)?;
            super::shared::merge_variant(&mut out, present, super::shared::PRESENT_NAME);
        }
        Ok(out)
    }
}

/// The values, curves and notes of one series of the plan (`prefix`: [`MAIN`] or [`PRESENT`]).
fn reduce_series(runs: &[RunResult], prefix: &str) -> Result<Outcome, String> {
    let fail = |reason: String| reason;
    let runs = &ch4::only(runs, prefix)[..];
    let mut out = Outcome::default();
    let main = ch4::series(runs, prefix, "beta", "beta", "β");
    let diss = MawParams::dissertation();
    // The scene's parameters.
    let w = ch4::walton_fit(runs, prefix, &main).map_err(fail)?;
    let n = ch4::POINTS as f64;
    let disk = RigidBody { mass: n, radius_of_gyration: w.inertia.sqrt(), r_x: 0.0, r_z: -1.0 };
    let wall = RigidBody::rectangle(f64::INFINITY, 8.0, 2.0);
    let (bx, bz) = inertia_coefficients_eq_b2(&disk, &wall).map_err(|e| fail(e.to_string()))?;
    let (bx_free, _) =
        inertia_coefficients_eq_b2(&disk, &RigidBody::rectangle(n, 8.0, 2.0)).map_err(|e| fail(e.to_string()))?;
    let eta = eta_eq_b5(NU_OURS).map_err(|e| fail(e.to_string()))?;
    out.values.insert("beta_x_scene".into(), bx);
    out.values.insert("beta_z_scene".into(), bz);
    out.values.insert("eta_scene".into(), eta);
    out.values.insert("e_scene".into(), w.e);
    let scene = match &w.fit {
        Ok(f) => {
            let mu = maw_mu_eq4_7(f.params[0].value, w.k, bx, bz).map_err(|e| fail(e.to_string()))?;
            out.values.insert("mu_scene".into(), mu);
            MawParams::new(mu, w.e.min(1.5), eta, bx, bz).ok()
        }
        Err(err) => {
            out.notes.push(format!("Walton fit failed, no scene-parameter curve: {err}"));
            None
        }
    };
    out.notes.push(format!(
            "Scene parameters: β_x = {bx:.4}, β_z = {bz:.1} (Eq B.2, disk I/MR² = {:.4}, immovable wall; a free \
             wall of the disk's mass would give β_x = {bx_free:.4}), η = {eta:.4} (Eq B.5, ν = {NU_OURS}), e = {:.3}, μ = {} \
             (Eq 4.7 from the Walton μ0).",
            w.inertia,
            w.e,
            out.values.get("mu_scene").map_or("-".into(), |m| format!("{m:.4}"))
        ));
    // Curves.
    let xs: Vec<f64> = (0..=200).map(|i| 0.05 + 10.0 * f64::from(i) / 200.0).collect();
    let curve = |p: &MawParams| xs.iter().map(|&c| p.beta(c).map_or(f64::NAN, |o| o.beta)).collect::<Vec<_>>();
    out.curves.push(Curve::line("Maw, η = 1.015, e = 0.8, μ = 0.18, β_x = 3.02", xs.clone(), curve(&diss)));
    if let Some(p) = &scene {
        out.curves.push(Curve::line(
            format!("Maw, scene: η = {:.3}, e = {:.2}, μ = {:.3}, β_x = {:.2}", p.eta, p.e, p.mu, p.beta_x),
            xs.clone(),
            curve(p),
        ));
    }
    // Regions and residuals.
    let names = ["small", "intermediate", "large"];
    // Noise-corrected rms residuals (rms_by_regime); at quick fidelity the large-cot means are
    // noisy and their entries say so (`quick_inconclusive` in the reference data).
    let d = rms_by_regime(&main, &diss, &diss);
    for (name, v) in names.iter().zip(d) {
        if let Some(v) = v {
            out.values.insert(format!("maw_rms_{name}"), v);
        }
    }
    if let [Some(s), Some(i), Some(l)] = d {
        out.values.insert("maw_intermediate_excess".into(), i - s.max(l));
    }
    if let Some(p) = &scene {
        for (name, v) in names.iter().zip(rms_by_regime(&main, p, p)) {
            if let Some(v) = v {
                out.values.insert(format!("scene_rms_{name}"), v);
            }
        }
    }
    out.notes.push(format!(
        "Regimes of the dissertation's parameters: gross slip for cot γ < {:.3}, initial stick for cot γ > {:.3}.",
        1.0 / diss.gross_slip_tan(),
        1.0 / diss.stick_onset_tan()
    ));
    out.notes.push(format!(
        "β at cot γ = {:?}: {:?} ± {:?} (se)",
        main.points.iter().map(|q| (q.x * 1e3).round() / 1e3).collect::<Vec<_>>(),
        main.points.iter().map(|q| (q.mean * 1e3).round() / 1e3).collect::<Vec<_>>(),
        main.points.iter().map(|q| (q.se.unwrap_or(f64::NAN) * 1e3).round() / 1e3).collect::<Vec<_>>()
    ));
    out.series.push(main);
    Ok(out)
}
