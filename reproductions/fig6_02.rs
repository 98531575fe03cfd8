//! # Fig. 6.2 — load against macroscopic deformation, the 2D Hertz law (Ch. 6.1)
//!
//! **Claim.** The random-lattice disk (N = 1099) pressed on the potential wall by loads
//! P = 4·10⁻³ … 10⁻² m c²/R deforms as the two-dimensional Hertz law Eq. 6.1,
//! ξ ≃ (bP/(πE)) [ln(4πER/(bP)) − 1] (bracket as corrected in `theory::hertz2d`), with a
//! fitted b = 1.55 against the nominal b = 1 − ν² ("nearly equal to 1 because of ν = 0.075").
//!
//! **Simulated.** `shared::ch6`: the disk with Ch. 4.1's springs and Ch. 1.3's wall constants
//! (Ch. 6 gives neither; see there), the load spread as P/N per point (Eq. 6.2), solved
//! directly for its static equilibrium by Newton's method with faer's sparse Cholesky
//! (`Job::DiskOnWall`, springs + the wall's exponential potential + the load, residual
//! ≤ 10⁻⁶ P/N) from the rigid start (the undeformed disk lowered to where the wall's force
//! balances P, turned to the orientation where it rests without rolling). Newton holds the
//! x of the points nearest (0, ±R/2) from the centre (`Pin::AxisX`): x translation, which a
//! flat wall does not resist, and rotation, which it barely resists (a round disk on a flat
//! wall is nearly neutral to rolling; left free, Newton rolls the loaded disk to another
//! facet of its polygonal rim and ξ jumps by 5–20 %, `fig6_01`). The pins carry only a small
//! reaction torque (`pin_reaction_max`), and which two points are pinned changes ξ by
//! ~10⁻⁵ (`fig6_01`). The damped dynamics of Eq. 6.2, whose full-velocity dashpots resist
//! rigid rotation, stays at this orientation too.
//!
//! **Deformation ξ = |R − R'|** (`harness::jobs::DiskOnWall`): R' is the height of the
//! disk's centre (mean y of its points) above its contact patch, the mean height of the
//! points weighted by the wall force they feel, e^{−a0 y}; R is the same quantity of the
//! undeformed disk (measured the same way, so that the polygonal rim of the random lattice
//! does not bias ξ: a rigid disk gives ξ = 0 exactly). `xi_lowest` (patch at the lowest
//! point) is reported alongside.
//!
//! **Fit.** `fit::theory_fits::hertz2d_b` (unweighted) with R = 1 and E either ours —
//! E = 1.113 k (fig4_03), k = k_a m c²/ℓ², ℓ the disk's mean bond length — giving `b` (the
//! banded entry: the dissertation fitted with its own lattice's E), or the dissertation's
//! E = 9.54·10³ m c²/R², giving `b_with_dissertation_E`. Nominal values: 1 − ν² = 0.936
//! (ours, ν = 0.253) and 0.994 (the dissertation's ν = 0.075). `xi_exponent` is the slope of
//! ln ξ against ln P, which Eq. 6.1 puts below 1 by 1/(ln(4πER/(bP)) − 1).
//!
//! **Measured** (quick, lattice seed 1000): ℓ = 0.0622 R, our E = 288 m c²/R²; ξ = 3.14 …
//! 7.85·10⁻⁵ R, ∝ P^0.998 (Eq. 6.1 wants P^0.92 here); b = 0.562 ± 0.005 with our E (fit
//! rms 2.6 %), 18.6 with the dissertation's E; nominal 0.936 (ours) and 0.994 (theirs). The
//! 2D Hertz contact (half-width 0.007 R) is a ninth of a bond: the wall and the lattice, not
//! Hertz, set the patch (see the known deviation of `b`). Full (5 lattices, 35 solves,
//! 1.3 s): b = 0.457 ± 0.004, fit rms 2.6 %.
//!
//! **Fidelities.** quick: one lattice, the seven loads 4, 5, …, 10·10⁻³ m c²/R (≈ 0.5 s of
//! CPU). full: the same loads on 5 lattices (the text: "if we take more sample by changing
//! configuration … data may be fitted precisely"), 1.3 s.
//!
//! **Reference data:** `reference-data/fig6_02.json`.

use super::shared::ch6::{self, LOADS, NU_DIS, NU_OURS};
use crate::fit::linear;
use crate::fit::theory_fits::{hertz2d_b, hertz2d_b_model};
use crate::harness::jobs::Pin;
use crate::harness::{
    Curve, FitParam, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series,
};

/// The case.
pub struct Case;

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig6_02"
    }

    /// The independent unit is the lattice seed (coordinate `seed`).
    fn resample_unit(&self) -> Option<&'static str> {
        Some("seed")
    }

    fn title(&self) -> &'static str {
        "Load against macroscopic deformation of the random disk, Eq. 6.1"
    }

    fn claim(&self) -> &'static str {
        "ξ(P) of the 1099-point random disk pressed on the wall follows the 2D Hertz law Eq. 6.1 with b = 1.55."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut runs = vec![];
        for s in 0..ch6::lattices(cfg) {
            let seed = ch6::seed(cfg, s);
            for &p in &LOADS {
                runs.push(ch6::run(format!("P{p}_s{s}"), p, seed, Pin::AxisX, None));
            }
        }
        runs
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let ok: Vec<&RunResult> = runs.iter().filter(|r| r.result.is_ok()).collect();
        let pick = |obs: &str| -> Vec<(f64, f64)> {
            ok.iter().filter_map(|r| r.get(obs).map(|v| (r.spec.coord("load"), v))).collect()
        };
        let xi = Series::from_samples("xi", "ξ (R)", &pick("xi"));
        let xi_low = Series::from_samples("xi_lowest", "ξ, patch at the lowest point (R)", &pick("xi_lowest"));
        let ell = ok.iter().filter_map(|r| r.get("ell")).sum::<f64>() / ok.len().max(1) as f64;
        let young = ch6::young_ours(ell);
        let (p, x): (Vec<f64>, Vec<f64>) = xi.points.iter().map(|q| (q.x, q.mean)).unzip();
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "load P (m c²/R)".into(),
                y_label: "deformation ξ (R)".into(),
                series: vec!["xi".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let f = hertz2d_b(&p, &x, None, young, 1.0, None).map_err(|e| fail(format!("Eq. 6.1 fit (our E): {e}")))?;
        let b = f.params[0].value;
        out.fits.insert("b".into(), FitParam { value: b, stderr: f.params[0].stderr });
        let model = hertz2d_b_model(young, 1.0);
        let rel2: f64 = p.iter().zip(&x).map(|(pp, xx)| ((model.eval(pp, &[b]) - xx) / xx).powi(2)).sum();
        out.values.insert("fit_rms_residual".into(), (rel2 / p.len() as f64).sqrt());
        let fd = hertz2d_b(&p, &x, None, ch6::E_DIS, 1.0, None)
            .map_err(|e| fail(format!("Eq. 6.1 fit (dissertation's E): {e}")))?;
        let b_dis = fd.params[0].value;
        out.values.insert("b_with_dissertation_E".into(), b_dis);
        out.values.insert("b_nominal_ours".into(), 1.0 - NU_OURS * NU_OURS);
        out.values.insert("b_nominal_dissertation".into(), 1.0 - NU_DIS * NU_DIS);
        out.values.insert("young_ours".into(), young);
        out.values.insert("ell".into(), ell);
        let (lp, lx): (Vec<f64>, Vec<f64>) = p.iter().zip(&x).map(|(a, b)| (a.ln(), b.ln())).unzip();
        if let Ok(l) = linear(&lp, &lx, None) {
            out.values.insert("xi_exponent".into(), l.params[1].value);
        }
        let eq61_exponent = |e: f64, bb: f64| {
            let pm = (p[0] * p[p.len() - 1]).sqrt();
            1.0 - 1.0 / ((4.0 * std::f64::consts::PI * e / (bb * pm)).ln() - 1.0)
        };
        out.values.insert("xi_exponent_eq6_1".into(), eq61_exponent(young, b));
        let worst_pin = ok.iter().filter_map(|r| r.get("pin_reaction")).fold(0.0, f64::max);
        out.values.insert("pin_reaction_max".into(), worst_pin);
        let iters = ok.iter().filter_map(|r| r.get("newton_iterations")).fold(0.0, f64::max);
        out.values.insert("newton_iterations_max".into(), iters);
        let patch = ok.iter().filter_map(|r| r.get("patch_rms_x")).fold(0.0, f64::max);
        let hertz_a = (4.0 * p[p.len() - 1] / (std::f64::consts::PI * young)).sqrt();
        out.notes.push(format!(
            "Eq. 6.1 with our E = {young:.1} m c²/R² (E/k = 1.113 from fig4_03, ℓ = {ell:.4} R): b = {b:.3} ± {:.3} \
             (nominal 1 − ν² = {:.3} with our ν = 0.253); with the dissertation's E = 9.54e3: b = {b_dis:.2} \
             (nominal {:.3} with ν = 0.075). The dissertation: b = 1.55.",
            f.params[0].stderr,
            1.0 - NU_OURS * NU_OURS,
            1.0 - NU_DIS * NU_DIS
        ));
        out.notes.push(format!(
            "ξ ∝ P^{:.4} over the loads (Eq. 6.1 with the fitted b: exponent {:.4}). The contact patch is set by \
             the wall's softness, not by the disk: its force-weighted rms half-width is {patch:.4} R at the largest \
             load, while the 2D Hertz half-width √(4PR/(πE)) is {hertz_a:.4} R — with a0 = 300/R the wall's decay \
             length 1/a0 = 0.0033 R spreads the load over ~8 rim points whatever P is.",
            out.values.get("xi_exponent").copied().unwrap_or(f64::NAN),
            out.values["xi_exponent_eq6_1"]
        ));
        out.notes.push(format!(
            "Newton: ≤ {iters} iterations per load; largest pin reaction {worst_pin:.1e} m c²/R (the reaction torque \
             of holding rotation; the largest load per point is {:.1e}).",
            LOADS[LOADS.len() - 1] / ch6::POINTS as f64
        ));
        let failed = runs.len() - ok.len();
        if failed > 0 {
            out.notes.push(format!("{failed} of {} runs failed; see the failures list", runs.len()));
        }
        let (lo, hi) = (LOADS[0], LOADS[LOADS.len() - 1]);
        let ps: Vec<f64> = (0..=30).map(|i| lo + (hi - lo) * f64::from(i) / 30.0).collect();
        out.curves.push(Curve::line(
            format!("Eq. 6.1, our E, b = {b:.3} (fit)"),
            ps.clone(),
            ps.iter().map(|pp| model.eval(pp, &[b])).collect(),
        ));
        out.curves.push(Curve::line(
            format!("Eq. 6.1, our E, b = 1 − ν² = {:.3}", 1.0 - NU_OURS * NU_OURS),
            ps.clone(),
            ps.iter().map(|pp| model.eval(pp, &[1.0 - NU_OURS * NU_OURS])).collect(),
        ));
        out.series.push(xi);
        out.series.push(xi_low);
        let _ = cfg;
        Ok(out)
    }
}
