//! # Fig. 2.8 — e against v/v_cr at several temperatures, model A (Ch. 2.2.2, 2.3)
//!
//! **Claim.** At finite T model A's restitution coefficient drops abruptly above a critical
//! speed v_cr; "COR can be on a universal curve when the impact velocity is scaled by the
//! critical velocity" (log–log, T/T0 = 0.02 … 0.05, T0 = m c²), and above v_cr "COR
//! decreases more rapidly like e ∼ v_i^{−1.2} than that for the conventional plastic
//! deformation e ∼ v_i^{−1/3} in Eq. (2.8)" (Ch. 2.3.2; Eq. 2.8 is
//! `theory::plastic::cor_eq2_8`, exponent `PLASTIC_EXPONENT_2D`).
//!
//! **Simulated.** The thermal sweep of Fig. 2.9 (`fig2_09::sweep`: model A, 1459 points,
//! a0 = 500/R, θ = π/72, Maxwellian velocities at equilibrium positions with T in m c² per
//! point and the centre-of-mass velocity removed, Forest–Ruth at Δt = 5·10⁻³ √(m/κ)), here
//! up to 0.3c. v_cr(T) is Fig. 2.9's operational one (`fig2_09::critical_speed`): where the
//! mean e(v), interpolated in ln v, first falls below 0.8 of its value at 0.04c.
//!
//! **Measured.** Series e against v/v_cr per T. `slope_above_vcr`: the log–log slope p of
//! e = A (v/v_cr)^p fitted by `fit::theory_fits::power_law_slope` to the pooled mean e of
//! every temperature at v ≥ v_cr (unweighted: the stderr is the scatter about one power
//! law, collapse misfit included). `collapse_spread`: at v/v_cr = 1.25, 1.5, 1.75 each
//! curve's ē is interpolated (linear in ln e against ln(v/v_cr)) and the largest
//! (max − min)/mean over the temperatures is taken (v/v_cr = 1 is excluded: all curves
//! pass through 0.8 e_ref there by construction). `energy_error`: the largest relative
//! energy error of any run (the "check energy conservation" of Ch. 2.1.3, here at the
//! highest T and speed).
//!
//! **Fidelities.** quick: 1 sample, v = 0.04, 0.08, 0.12, 0.16, 0.22, 0.3 c (24 runs,
//! ~1.1 s of CPU each: ~26 s); full: 10 samples (Ch. 2.1.3), 15 speeds 0.04 … 0.3c
//! (600 runs: ~11 min of CPU, ~6 min on 2 free cores; 37 min wall when it was run, on 2
//! cores shared with three other sweeps).
//!
//! **Reference data:** `reference-data/fig2_08.json`.

use super::fig2_09::{critical_speeds, speeds, sweep, TEMPERATURES};
use crate::fit::theory_fits::power_law_slope;
use crate::harness::{
    Curve, FitParam, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::theory::plastic::{power_law, PLASTIC_EXPONENT_2D};

/// The dissertation's exponent above v_cr (Ch. 2.3.2).
const DISSERTATION_EXPONENT: f64 = -1.2;
/// Where the curves are compared for the collapse, in v/v_cr.
const COLLAPSE_AT: [f64; 3] = [1.25, 1.5, 1.75];

/// The case.
pub struct Case;

/// ln ē at `x` on the curve (x, ē) sorted by x, linear in ln x; `None` outside it.
fn log_interp(curve: &[(f64, f64)], x: f64) -> Option<f64> {
    curve.windows(2).find(|w| w[0].0 <= x && x <= w[1].0).map(|w| {
        let s = (x / w[0].0).ln() / (w[1].0 / w[0].0).ln();
        (w[0].1.ln() + s * (w[1].1 / w[0].1).ln()).exp()
    })
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig2_08"
    }

    fn title(&self) -> &'static str {
        "Restitution against v/v_cr at finite temperature, model A"
    }

    fn claim(&self) -> &'static str {
        "Scaled by v_cr(T), model A's e(v) at T/T0 = 0.02–0.05 falls on one curve; above v_cr e ∼ v^−1.2, steeper than Eq. 2.8's v^−1/3."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        sweep(cfg, &speeds(cfg.fidelity, 0.3))
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let mut raw = Outcome::default();
        let vcr = critical_speeds(runs, cfg.seed, &mut raw);
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "v_i / v_cr".into(),
                y_label: "restitution coefficient e".into(),
                log_x: true,
                log_y: true,
                ..Default::default()
            },
            values: raw.values,
            notes: raw.notes,
            ..Default::default()
        };
        // Scaled series and the pooled points above v_cr.
        let (mut px, mut py) = (vec![], vec![]);
        let mut curves: Vec<Vec<(f64, f64)>> = vec![];
        for (&t, (s, &(_, v_cr, _))) in TEMPERATURES.iter().zip(raw.series.iter().zip(&vcr)) {
            let Some(v_cr) = v_cr else { continue };
            let samples: Vec<(f64, f64)> = runs
                .iter()
                .filter(|r| r.spec.coord("T") == t)
                .filter_map(|r| r.get("e").map(|e| (r.spec.coord("v") / v_cr, e)))
                .collect();
            out.series.push(Series::from_samples(format!("e T/T0={t}"), "e", &samples));
            let c: Vec<(f64, f64)> = s.points.iter().map(|p| (p.x / v_cr, p.mean)).collect();
            for &(x, e) in c.iter().filter(|(x, e)| *x >= 1.0 && *e > 0.0) {
                px.push(x);
                py.push(e);
            }
            curves.push(c);
        }
        // Fig. 2.9's line from the same v_cr (fig2_09 runs the same sweep up to 0.22c).
        let pts: Vec<(f64, f64, Option<f64>)> = vcr.iter().filter_map(|&(t, v, sd)| v.map(|v| (t, v, sd))).collect();
        let (t, v): (Vec<f64>, Vec<f64>) = pts.iter().map(|p| (p.0, p.1)).unzip();
        let sigma: Option<Vec<f64>> = pts.iter().map(|p| p.2.filter(|s| *s > 0.0)).collect();
        if let Ok(f) =
            crate::fit::theory_fits::critical_speed_linear(&t, &v, sigma.as_deref(), super::fig2_09::FIT_RANGE, None)
        {
            out.notes.push(format!(
                "v_cr (c) at T/T0 = {t:?}: {v:.4?} (bootstrap sd {:?}); Fig. 2.9's line: v_cr/c = ({:.3} ± {:.3}) T/T0 + ({:.4} ± {:.4}), chi2/dof {}",
                pts.iter().map(|p| p.2.map(|s| (s * 1e4).round() / 1e4)).collect::<Vec<_>>(),
                f.params[1].value,
                f.params[1].stderr,
                f.params[0].value,
                f.params[0].stderr,
                f.reduced_chi2.map_or("-".into(), |c| format!("{c:.2}"))
            ));
        }
        let worst = runs.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
        out.values.insert("energy_error".into(), worst);
        let failed: Vec<&str> = runs.iter().filter(|r| r.result.is_err()).map(|r| r.spec.label.as_str()).collect();
        if !failed.is_empty() {
            out.notes.push(format!("{} of {} runs failed: {}", failed.len(), runs.len(), failed.join(", ")));
        }
        // Collapse: spread of ē across temperatures at fixed v/v_cr.
        let mut spread = f64::NEG_INFINITY;
        for &x in &COLLAPSE_AT {
            let es: Option<Vec<f64>> = curves.iter().map(|c| log_interp(c, x)).collect();
            match es {
                Some(es) if es.len() >= 2 => {
                    let (lo, hi) = es.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &e| (a.min(e), b.max(e)));
                    let mean = es.iter().sum::<f64>() / es.len() as f64;
                    spread = spread.max((hi - lo) / mean);
                    out.notes.push(format!("at v/v_cr = {x}: e = {es:.3?} over T/T0 = {TEMPERATURES:?}"));
                }
                _ => out.notes.push(format!("v/v_cr = {x} is not inside every curve: not compared")),
            }
        }
        // With one thermal sample per point (quick) the spread also carries the ~30 %
        // sample-to-sample scatter of e above v_cr; at full fidelity (10) that is ~10 %.
        if spread.is_finite() {
            out.values.insert("collapse_spread".into(), spread);
        }
        // The slope above v_cr, with Eq. 2.8's and the dissertation's exponents for comparison.
        match power_law_slope(&px, &py, None, None, None) {
            Ok(f) => {
                let (a, p) = (f.params[0].value, f.params[1].value);
                out.fits.insert("slope_above_vcr".into(), FitParam { value: p, stderr: f.params[1].stderr });
                out.notes.push(format!(
                    "pooled fit above v_cr: e = {a:.3} (v/v_cr)^({p:.3} ± {:.3}) over {} points (T/T0 = {TEMPERATURES:?})",
                    f.params[1].stderr,
                    px.len()
                ));
                let hi = px.iter().copied().fold(1.0, f64::max);
                let xs: Vec<f64> = (0..=20).map(|i| hi.powf(f64::from(i) / 20.0)).collect();
                for (name, k) in [
                    (format!("fit: e ∝ (v/v_cr)^{p:.2}"), p),
                    ("e ∝ v^−1.2 (Ch. 2.3.2)".to_string(), DISSERTATION_EXPONENT),
                    ("e ∝ v^−1/3 (Eq. 2.8)".to_string(), PLASTIC_EXPONENT_2D),
                ] {
                    let y = xs.iter().map(|&x| power_law(x, a, k)).collect();
                    out.curves.push(Curve::line(name, xs.clone(), y));
                }
            }
            Err(e) => out.notes.push(format!("slope fit above v_cr failed: {e}")),
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_interp_is_exact_on_power_laws() {
        let c = [(1.0, 1.0), (2.0, 0.5), (4.0, 0.25)];
        assert!((log_interp(&c, 2f64.sqrt()).unwrap() - 2f64.sqrt().recip()).abs() < 1e-12);
        assert!((log_interp(&c, 3.0).unwrap() - 1.0 / 3.0).abs() < 1e-12);
        assert_eq!(log_interp(&c, 5.0), None);
    }
}
