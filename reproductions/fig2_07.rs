//! # Fig. 2.7 — the spread of e at finite temperature, model B (Ch. 2.2.2)
//!
//! **Claim.** At T = 10⁻⁸ M c², "for small impact velocity, i.e. if the effect of v_th is
//! not negligible, the fluctuation of COR at finite T becomes large": the standard
//! deviation √⟨(e − ⟨e⟩)²⟩ over 120 Gibbs samples grows as v_i falls, with v_th = √(T/M) =
//! 10⁻⁴ c setting the scale, and "in some trials ... COR becomes larger than 1".
//!
//! **Simulated.** Exactly the runs of `fig2_06` (`fig2_06::thermal_runs`: model B,
//! N = 437, per speed one T = 0 impact and the Gibbs samples k = 0 … n − 1 with seeds
//! `initial::sample_seed(cfg.seed, k)`, default `ThermalConvention::Gibbs`); they are
//! cached under this case's id too, so the cost is paid twice — the quick tier is 68
//! impacts a case.
//!
//! **Reduced.** sd(v) = √⟨(e − ⟨e⟩)²⟩ with the 1/n of the printed formula; its standard
//! error sd/√(2(n − 1)) (normal samples). Tests: sd falls strictly with v
//! (`monotone_decreasing` on the series `sd`: "becomes large" at small v read as a strict
//! decrease over the whole grid); the thermal scale v_th, through the estimate below; single
//! samples with e > 1 at the slowest speed. Diagnostics: `sd_peak_v` (the speed of the
//! largest spread) and the local log–log slopes (notes).
//!
//! **Theory curve (a perturbative estimate, not in the dissertation).** Write each mode
//! as a phasor z_m = Q_m + i Q̇_m/ω_m; the Gibbs state has ⟨|z_m|²⟩ = 2T/(M ω_m²) with a
//! uniform phase. The impact adds a_m (the T = 0 excitation) plus δa_m, the change of the
//! response by the thermal motion (δa ∝ z). The mode's energy gain is
//! ΔE_m = (M ω_m²/2)(|a_m + δa_m|² + 2 Re(z_m*(a_m + δa_m))).
//! * First order in z: M ω_m² Re(z_m* a_m) + M ω_m² Re(a_m* δa_m), both ∝ a_m. The first
//!   has mean 0 and variance M ω_m² |a_m|² T, so Var ΔE = 2 T ΔE_0 with
//!   ΔE_0 = (1 − e_0²) M v²/2 the T = 0 transfer (the second, the changed force history, is
//!   of the same order and is absorbed in a prefactor). Energy conservation,
//!   e² = 1 − 2ΔE/(M v²) (Eq. 1.1), gives sd(e) ≈ A (v_th/v) √(1 − e_0²)/e_0, v_th = √(T/M),
//!   A = 1 for the first term alone, and no shift of ⟨e⟩ at this order (Fig. 2.6's claim).
//! * Second order: M ω_m² Re(z_m* δa_m) does not vanish with a_m; it is of order T, so
//!   sd(e) ≈ C (v_th/v)². It dominates where the disk is almost elastic at T = 0 (e_0 → 1).
//!
//! The two are odd and even in z, hence uncorrelated:
//! sd² = A² (v_th/v)² (1 − e_0²)/e_0² + C² (v_th/v)⁴, fitted (linear in A², C²) to sd² with
//! σ = 2 sd se(sd), standard errors × max(1, √(chi2/dof)) (the constant C is an
//! approximation). `thermal_prefactor` = A, `second_order_c2` = C².
//!
//! **Fidelities.** As `fig2_06`: quick 16 samples at 0.002, 0.01, 0.05, 0.2 c; full 120 samples
//! at 0.001 … 0.2 c (8 speeds).
//!
//! **Reference data:** `reference-data/fig2_07.json`.

use super::fig2_06::{common, ensembles, thermal_runs, TEMPERATURE};
use crate::fit::{fit, Data, Model};
use crate::harness::{
    Curve, FitParam, HarnessError, Outcome, PlotSpec, Point, Reproduction, RunConfig, RunResult, RunSpec, Series,
};

/// The case.
pub struct Case;

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig2_07"
    }

    fn title(&self) -> &'static str {
        "Standard deviation of e at finite temperature, model B"
    }

    fn claim(&self) -> &'static str {
        "At T = 1e-8 M c² the standard deviation of e over Gibbs samples grows as the impact speed falls towards the thermal velocity."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        thermal_runs(cfg)
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let ens = ensembles(cfg, runs);
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "impact speed v_i (c)".into(),
                y_label: "√⟨(e − ⟨e⟩)²⟩".into(),
                log_x: true,
                log_y: true,
                series: vec!["sd".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let v_th = TEMPERATURE.sqrt();
        // sd with 1/n (as printed), its standard error for normal samples.
        let mut points = Vec::new();
        for s in &ens {
            if let Some((_, sd)) = s.mean_sd() {
                let n = s.e.len();
                points.push(Point { x: s.v, n, mean: sd, sd: None, se: Some(sd / (2.0 * (n - 1) as f64).sqrt()) });
            }
        }
        let sd = Series { name: "sd".into(), quantity: "√⟨(e − ⟨e⟩)²⟩".into(), points };
        // Where the spread peaks, and its local log–log slopes between neighbouring speeds.
        if let Some(peak) = sd.points.iter().max_by(|a, b| a.mean.total_cmp(&b.mean)) {
            out.values.insert("sd_peak_v".into(), peak.x);
        }
        let slopes: Vec<String> = sd
            .points
            .windows(2)
            .map(|w| {
                let s = (w[1].mean / w[0].mean).ln() / (w[1].x / w[0].x).ln();
                format!("{}–{} c: {s:+.2}", w[0].x, w[1].x)
            })
            .collect();
        out.notes.push(format!("Local slopes d ln sd / d ln v: {}.", slopes.join(", ")));
        // The estimate of the module docs: sd² = A² L² + C² (v_th/v)⁴ with the first-order
        // term L = (v_th/v)√(1 − e_0²)/e_0 and the second-order one (v_th/v)²; the two are
        // odd and even in the Gibbs amplitudes, hence uncorrelated, so their variances add.
        let mut est = Vec::new();
        for (s, p) in ens.iter().filter(|s| s.mean_sd().is_some()).zip(&sd.points) {
            if let Some(e0) = s.e0.filter(|&e| e > 0.0 && e <= 1.0) {
                let l = (v_th / s.v) * (1.0 - e0 * e0).max(0.0).sqrt() / e0;
                est.push((s.v, l, p.mean, p.se.unwrap_or(f64::NAN)));
            }
        }
        let table: Vec<(f64, f64)> = est.iter().map(|q| (q.0, q.1)).collect();
        let first = move |v: f64| table.iter().find(|t| t.0 == v).map_or(f64::NAN, |t| t.1);
        // Linear in (A², C²) when fitted to sd², σ(sd²) = 2 sd se(sd); C² may come out
        // negative when the data do not resolve the second-order term (quick tier).
        let var = |v: f64, a2: f64, c2: f64| a2 * first(v).powi(2) + c2 * (v_th / v).powi(4);
        let model = Model::new(&["A2", "C2"], |v: &f64, q: &[f64]| var(*v, q[0], q[1]));
        let data = Data::new(est.iter().map(|q| q.0).collect(), est.iter().map(|q| q.2 * q.2).collect())
            .with_sigma(est.iter().map(|q| 2.0 * q.2 * q.3).collect());
        let per: Vec<String> = est.iter().map(|q| format!("{} c: {:.3}", q.0, q.2 / q.1)).collect();
        out.notes.push(format!("sd / [(v_th/v)√(1 − e_0²)/e_0] per speed: {}.", per.join(", ")));
        match fit(&model, &data, &[1.0, 0.0]) {
            Ok(f) => {
                let (a2, c2) = (f.params[0].value, f.params[1].value);
                let a = a2.max(0.0).sqrt();
                // σ(sd²) are the samples' own errors; where the two-term form misfits
                // (chi2/dof > 1) the misfit sets how well A is known: inflate by √(chi2/dof).
                let birge = f.reduced_chi2.map_or(1.0, |x| x.sqrt().max(1.0));
                let a_se = birge * f.params[0].stderr / (2.0 * a);
                out.fits.insert("thermal_prefactor".into(), FitParam { value: a, stderr: a_se });
                out.fits.insert("second_order_c2".into(), FitParam { value: c2, stderr: birge * f.params[1].stderr });
                out.notes.push(format!(
                    "Fit sd² = A² (v_th/v)² (1 − e_0²)/e_0² + C² (v_th/v)⁴ over {} speeds, weighted by 2 sd se(sd), \
                     stderrs × max(1, √(chi2/dof)) = × {birge:.2}: A = {a:.3} ± {a_se:.3}, C² = {c2:.2e} ± {:.2e} (C = \
                     {:.3}){}.",
                    est.len(),
                    birge * f.params[1].stderr,
                    c2.max(0.0).sqrt(),
                    f.reduced_chi2.map_or(String::new(), |x| format!(
                        ", chi2/dof = {x:.2}{}",
                        f.p_value.map_or(String::new(), |p| format!(" (p = {p:.1e})"))
                    ))
                ));
                let c = c2.max(0.0).sqrt();
                let xs: Vec<f64> = est.iter().map(|q| q.0).collect();
                let ys = |g: &dyn Fn(f64) -> f64| xs.iter().map(|&v| g(v)).collect::<Vec<f64>>();
                // The two terms are drawn where they are within a decade of the smallest sd
                // (the log axis would otherwise span the negligible tail of each).
                let floor = 0.1 * est.iter().map(|q| q.2).fold(f64::INFINITY, f64::min);
                let part = |name: String, g: &dyn Fn(f64) -> f64| {
                    let (x, y): (Vec<f64>, Vec<f64>) = xs.iter().map(|&v| (v, g(v))).filter(|p| p.1 >= floor).unzip();
                    Curve::line(name, x, y)
                };
                out.curves.push(Curve::line("fit, both terms", xs.clone(), ys(&|v| var(v, a2, c2).max(0.0).sqrt())));
                out.curves.push(part(format!("{a:.2} (v_th/v)√(1−e_0²)/e_0"), &|v| a * first(v)));
                if c > 0.0 {
                    out.curves.push(part(format!("{c:.3} (v_th/v)²"), &|v| c * (v_th / v).powi(2)));
                }
            }
            Err(e) => out.notes.push(format!("thermal fit failed: {e}")),
        }
        out.series.push(sd);
        common(&ens, runs, &mut out);
        Ok(out)
    }
}
