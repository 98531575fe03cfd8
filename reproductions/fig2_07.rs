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
//! cached under this case's id too, so the cost is paid twice — the quick tier is ≈ 50
//! impacts a case.
//!
//! **Reduced.** sd(v) = √⟨(e − ⟨e⟩)²⟩ with the 1/n of the printed formula; its standard
//! error sd/√(2(n − 1)) (normal samples). Tests: sd falls strictly with v
//! (`monotone_decreasing` on the series `sd`: "becomes large" at small v read as a strict
//! decrease over the whole grid); the thermal scale v_th, through the estimate below; single
//! samples with e > 1 at the slowest speed. Diagnostics: `sd_peak_v` (the speed of the
//! largest spread) and the local log–log slopes (notes).
//!
//! **Theory curve (a linear-response estimate, not in the dissertation).** Write each mode
//! as a phasor z_m = Q_m + i Q̇_m/ω_m. If the wall force history is not changed by the
//! thermal motion (first order), the impact adds the same deterministic a_m to every
//! sample, z_m → a_m + z_m^th, and the mode's energy gain is
//! ΔE_m = M ω_m² |a_m|²/2 + M ω_m² Re(a_m* z_m^th). The Gibbs state has
//! ⟨|z_m^th|²⟩ = 2T/(M ω_m²) with a uniform phase, so the cross term has mean 0 and variance
//! M ω_m² |a_m|² T: Var ΔE = 2 T ΔE_0 with ΔE_0 = (1 − e_0²) M v²/2 the T = 0 transfer.
//! Energy conservation, e² = 1 − 2ΔE/(M v²) (Eq. 1.1), then gives
//! sd(e) ≈ (v_th/v) √(1 − e_0²)/e_0,  v_th = √(T/M),
//! and no shift of ⟨e⟩ at this order (the claim of Fig. 2.6). The neglected change of the
//! force history by the thermally rough boundary is of the same order in v_th, so the
//! prefactor is fitted: `thermal_prefactor` A in sd = A (v_th/v) √(1 − e_0²)/e_0, the
//! weighted mean over speeds of sd/estimate (weights from the sd's standard errors).
//!
//! **Fidelities.** As `fig2_06`: quick 16 samples at 0.002, 0.01, 0.05 c; full 120 samples
//! at 0.001 … 0.2 c (8 speeds).
//!
//! **Reference data:** `reference-data/fig2_07.json`.

use super::fig2_06::{common, ensembles, thermal_runs, TEMPERATURE};
use crate::fit::weighted_mean;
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
        // The linear-response estimate (module docs): sd ≈ A (v_th/v) √(1 − e_0²)/e_0.
        let mut est = Vec::new();
        for (s, p) in ens.iter().filter(|s| s.mean_sd().is_some()).zip(&sd.points) {
            if let Some(e0) = s.e0.filter(|&e| e > 0.0 && e < 1.0) {
                est.push((s.v, (v_th / s.v) * (1.0 - e0 * e0).sqrt() / e0, p.mean, p.se.unwrap_or(f64::NAN)));
            }
        }
        let ratio: Vec<f64> = est.iter().map(|q| q.2 / q.1).collect();
        let rsig: Vec<f64> = est.iter().map(|q| q.3 / q.1).collect();
        match weighted_mean(&ratio, Some(&rsig)) {
            Ok(f) => {
                let a = f.params[0].value;
                out.fits.insert("thermal_prefactor".into(), FitParam { value: a, stderr: f.params[0].stderr });
                let per: Vec<String> = est.iter().zip(&ratio).map(|(q, r)| format!("{} c: {r:.3}", q.0)).collect();
                out.notes.push(format!(
                    "sd / [(v_th/v)√(1 − e_0²)/e_0] per speed: {}; weighted mean A = {a:.3} ± {:.3}{}.",
                    per.join(", "),
                    f.params[0].stderr,
                    f.reduced_chi2.map_or(String::new(), |c| format!(", chi2/dof = {c:.2}"))
                ));
                let xs: Vec<f64> = est.iter().map(|q| q.0).collect();
                out.curves.push(Curve::line(
                    format!("{a:.2} (v_th/v)√(1−e_0²)/e_0 (fit)"),
                    xs.clone(),
                    est.iter().map(|q| a * q.1).collect(),
                ));
                out.curves.push(Curve::line("(v_th/v)√(1−e_0²)/e_0", xs, est.iter().map(|q| q.1).collect()));
            }
            Err(e) => out.notes.push(format!("prefactor fit failed: {e}")),
        }
        out.series.push(sd);
        common(&ens, runs, &mut out);
        Ok(out)
    }
}
