//! # Fig. 2.4 — centre of mass of model B pressed on the wall by a uniform field (Ch. 2.2.1)
//!
//! **Claim.** Under a uniform field g = 0.01 c²/R the centre of mass of model B (N = 437,
//! T = 10⁻⁸ M c², 20 Gibbs samples averaged) performs, after the first deformation, an
//! undamped harmonic oscillation: no static (Hertzian) equilibrium is reached.
//!
//! **Simulated.** `Job::ModalCompression` with `ModelB::n437()` and
//! `CompressionRun::fig_2_4(t_end)` (`modal::impact`): the disk starts at rest, undeformed,
//! at the gap where its wall force equals M g, and is integrated for t_end (Forest–Ruth,
//! Δt = 5·10⁻³ R/c). Each sample is a Gibbs state of the internal modes at T = 10⁻⁸ M c² in
//! the default [`ThermalConvention::Gibbs`](crate::modal::ThermalConvention) (canonical:
//! Var(√M ωQ) = Var(P/√M) = T, energy T/2 per quadratic term); the printed wording of
//! Ch. 2.1.3 read literally would be the Gibbs state at 2T (`ThermalConvention::Printed`),
//! which makes no difference here: the thermal displacements √(T/M)/ω ≲ 10⁻⁴ R are far below
//! the oscillation (≈ 0.04 R). Samples k = 0 … n−1 of the base seed. The sample mean ⟨y0⟩(t)
//! is Fig. 2.4's curve; positions are in units of the diameter 2R, times in R/c.
//!
//! **Fit.** The period is measured between upward crossings of ⟨y0⟩ through its mean (a
//! linear fit of crossing time against crossing number); the amplitude envelope as the
//! peak-to-peak of ⟨y0⟩ within each period (extrema refined by a parabola through the three
//! trace points around them), fitted by ln pp = c − γ t (`fit::linear`, unweighted, stderr
//! from the scatter): γ and its standard error decide the claim (`damping_significance` =
//! |γ|/σ_γ, `damping_over_run` = |γ| t_end). A damped sinusoid
//! a + b e^{−γt} cos(ωt + φ) fitted to ⟨y0⟩ is reported beside it; its residual is the
//! oscillation's anharmonic shape, not noise, so its stderr is only indicative. The
//! envelope's residuals from period to period are correlated (the centre of mass beats with
//! the internal modes it excites), which the scatter-based σ_γ ignores; the significance with
//! σ_γ inflated by the AR(1) factor √((1+ρ)/(1−ρ)) (ρ the lag-1 correlation) is reported
//! beside it, the band uses the plain one (the stricter).
//!
//! **Estimate of the period.** A mass M on the linearised contact at the static load M g:
//! the compliance of the disk from Eq. 1.7, dh/dF = [ln(4πE*R/F) − 2 − ν]/(πE*) at F = M g
//! (E = M c²/(πR²) in model B's units), in series with the exponential wall's 1/(a0 M g)
//! (Eq. 2.3 for a rigid boundary: F ∝ e^{−a0 d}), gives T = 2π √(M (dh/dF + 1/(a0 M g))).
//!
//! **Fidelities.** quick: 4 samples, t_end = 100 R/c (≈ 8 periods), ≈ 8 s of CPU; full: the
//! dissertation's 20 samples, t_end = 500 R/c (≈ 40 periods; Fig. 2.4's duration is not in
//! the text), plus one sample run for 2000 R/c (≈ 165 periods) whose envelope is fitted per
//! window of t_end, to tell a decay from a relaxation that stops; ≈ 240 s of CPU.
//!
//! **Measured** (full fidelity, 2026-12-13). T = 12.1206 ± 0.0001 R/c (the estimate above:
//! 11.85, 2.3 % short); half peak-to-peak 0.0182 (2R) about 0.4965 (2R); envelope
//! γ = (2.3 ± 1.0)·10⁻⁶ c/R over 500 R/c (2.4 σ; 1.6 σ with the AR(1) correction,
//! ρ = 0.38), |γ| t_end = 1.1·10⁻³. The trend is deterministic (each of the 20 samples has
//! its own γ > 0, (2.3 ± 0.7)·10⁻⁶ c/R, mean ± sd: at T = 10⁻⁸ they differ by < 1 % of the
//! amplitude), so the samples' spread cannot tell it from zero; and it is not a decay: over
//! 2000 R/c the mean peak-to-peak per 500 R/c window falls by 0.044 % and 0.086 % and then
//! stays (0.086 %), a relaxation of 10⁻³ of the amplitude after the first deformation.
//!
//! **Reference data:** `reference-data/fig2_04.json`.

use crate::fit::{fit, linear, Data, Model};
use crate::harness::{
    Curve, Fidelity, FitParam, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec,
};
use crate::modal::{CompressionRun, ModelB};
use crate::theory::hertz2d::indentation_eq1_7;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Trace points kept per sample.
const TRACE_POINTS: usize = 2000;

/// Full fidelity only: one sample run for this long (R/c), to see whether the envelope's
/// slow trend over the first t_end is a decay or a relaxation that stops.
const LONG_RUN: f64 = 2000.0;
/// Trace points of the long run (≈ 48 per period).
const LONG_TRACE_POINTS: usize = 8000;

/// The case.
pub struct Case;

/// (samples, t_end in R/c).
fn plan(cfg: &RunConfig) -> (usize, f64) {
    match cfg.fidelity {
        Fidelity::Quick => (cfg.samples_or(4), 100.0),
        Fidelity::Full => (cfg.samples_or(20), 500.0),
    }
}

/// Extremum of the parabola through y[i−1..=i+1] (equally spaced trace points), or y[i] at an end.
fn refined(y: &[f64], i: usize) -> f64 {
    if i == 0 || i + 1 >= y.len() {
        return y[i];
    }
    let (a, b, c) = (y[i - 1], y[i], y[i + 1]);
    let den = a - 2.0 * b + c;
    if den == 0.0 {
        b
    } else {
        b - 0.125 * (c - a).powi(2) / den
    }
}

/// The period-wise analysis of ⟨y0⟩(t): upward crossings of the mean and, per period, the
/// refined peak-to-peak: (crossing times, (mid-period time, peak-to-peak)).
fn periods(t: &[f64], y: &[f64]) -> (Vec<f64>, Vec<(f64, f64)>) {
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let mut up = Vec::new();
    let mut idx = Vec::new();
    for i in 0..y.len() - 1 {
        let (a, b) = (y[i] - mean, y[i + 1] - mean);
        if a < 0.0 && b >= 0.0 {
            up.push(t[i] - a * (t[i + 1] - t[i]) / (b - a));
            idx.push(i);
        }
    }
    let pp = idx
        .windows(2)
        .zip(up.windows(2))
        .map(|(w, u)| {
            let seg = w[0]..=w[1];
            let imax = seg.clone().max_by(|&p, &q| y[p].total_cmp(&y[q])).expect("non-empty");
            let imin = seg.min_by(|&p, &q| y[p].total_cmp(&y[q])).expect("non-empty");
            (0.5 * (u[0] + u[1]), refined(y, imax) - refined(y, imin))
        })
        .collect();
    (up, pp)
}

/// Lag-1 autocorrelation of a residual sequence.
fn lag1(r: &[f64]) -> f64 {
    let m = r.iter().sum::<f64>() / r.len() as f64;
    let var: f64 = r.iter().map(|x| (x - m).powi(2)).sum();
    let cov: f64 = r.windows(2).map(|w| (w[0] - m) * (w[1] - m)).sum();
    if var > 0.0 {
        cov / var
    } else {
        0.0
    }
}

/// The full-fidelity long run: the envelope's damping rate over successive windows of
/// length `window` and the mean peak-to-peak per window relative to the first.
fn long_run(long: &[&RunResult], window: f64, out: &mut Outcome) {
    let Some(r) = long.first() else { return };
    let (Some(t), Some(y0)) = (r.array("t"), r.array("y0")) else {
        out.notes.push("the long run failed; see the failures list".into());
        return;
    };
    let y: Vec<f64> = y0.iter().map(|y| y / 2.0).collect();
    let (_, pp) = periods(t, &y);
    let t_end = t.last().copied().unwrap_or(0.0);
    let mut parts = Vec::new();
    let mut first_mean = None;
    let mut w0 = 0.0;
    while w0 + window <= t_end + 1e-9 {
        let sel: Vec<(f64, f64)> = pp.iter().copied().filter(|p| p.0 >= w0 && p.0 < w0 + window).collect();
        let (tm, lpp): (Vec<f64>, Vec<f64>) = sel.iter().map(|&(t, p)| (t, p.ln())).unzip();
        let mean = sel.iter().map(|p| p.1).sum::<f64>() / sel.len().max(1) as f64;
        let base = *first_mean.get_or_insert(mean);
        if let Ok(f) = linear(&tm, &lpp, None) {
            let (g, s) = (-f.params[1].value, f.params[1].stderr);
            parts.push(format!(
                "[{w0:.0}, {:.0}): γ = {g:.1e} ± {s:.1e}, pp {:+.3} %",
                w0 + window,
                100.0 * (mean / base - 1.0)
            ));
        }
        w0 += window;
    }
    let (tm, lpp): (Vec<f64>, Vec<f64>) = pp.iter().map(|&(t, p)| (t, p.ln())).unzip();
    if let Ok(f) = linear(&tm, &lpp, None) {
        out.values.insert("damping_rate_long".into(), -f.params[1].value);
        out.values.insert("damping_rate_long_stderr".into(), f.params[1].stderr);
        out.values.insert("long_run_periods".into(), pp.len() as f64);
        out.notes.push(format!(
            "Long run (sample 0, {t_end:.0} R/c, {} periods): envelope γ = {:.2e} ± {:.2e} c/R over the whole run; per \
             window of {window:.0} R/c (mean peak-to-peak relative to the first window): {}.",
            pp.len(),
            -f.params[1].value,
            f.params[1].stderr,
            parts.join("; ")
        ));
    }
}

/// Period estimate from Eq. 1.7 linearised at F = M g, in series with the wall (module docs).
fn period_estimate(model: &ModelB, g: f64) -> Option<f64> {
    let (e, f, eps) = (1.0 / PI, g, 1e-4);
    let dh = indentation_eq1_7(f * (1.0 + eps), e, model.nu, 1.0).ok()?
        - indentation_eq1_7(f * (1.0 - eps), e, model.nu, 1.0).ok()?;
    let compliance = dh / (2.0 * eps * f) + 1.0 / (model.a0 * f);
    Some(2.0 * PI * compliance.sqrt())
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig2_04"
    }

    fn title(&self) -> &'static str {
        "Centre of mass of model B under a uniform field"
    }

    fn claim(&self) -> &'static str {
        "Under g = 0.01 c²/R the centre of mass of model B (N = 437, T = 1e-8 M c², 20 Gibbs samples) oscillates \
         harmonically and undamped after the first deformation."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let (n, t_end) = plan(cfg);
        let spec = |label: String, k: usize, t_end: f64, trace_points: usize| {
            let run = CompressionRun { seed: cfg.seed, sample: k as u64, ..CompressionRun::fig_2_4(t_end) };
            RunSpec {
                label,
                coords: BTreeMap::from([("sample".into(), k as f64), ("t_end".into(), t_end)]),
                job: Job::ModalCompression { model: ModelB::n437(), run, trace_points },
            }
        };
        let mut runs: Vec<RunSpec> = (0..n).map(|k| spec(format!("sample{k}"), k, t_end, TRACE_POINTS)).collect();
        if cfg.fidelity == Fidelity::Full {
            runs.push(spec("long_sample0".into(), 0, LONG_RUN, LONG_TRACE_POINTS));
        }
        runs
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let (_, t_end) = plan(cfg);
        let (long, runs): (Vec<&RunResult>, Vec<&RunResult>) =
            runs.iter().partition(|r| r.spec.label.starts_with("long_"));
        let ok: Vec<&RunResult> = runs.iter().copied().filter(|r| r.array("y0").is_some()).collect();
        let first = ok.first().ok_or_else(|| fail("no sample succeeded".into()))?;
        let t = first.array("t").expect("traces carry t").to_vec();
        if ok.iter().any(|r| r.array("y0").map_or(0, <[f64]>::len) != t.len()) {
            return Err(fail("samples have traces of different lengths".into()));
        }
        let n = ok.len() as f64;
        // ⟨y0⟩ in units of 2R (Fig. 2.4), and the largest sample standard deviation.
        let y: Vec<f64> = (0..t.len())
            .map(|i| ok.iter().map(|r| r.array("y0").expect("checked")[i]).sum::<f64>() / n / 2.0)
            .collect();
        let spread = (0..t.len())
            .map(|i| {
                let v = ok.iter().map(|r| (r.array("y0").expect("checked")[i] / 2.0 - y[i]).powi(2)).sum::<f64>();
                (v / (n - 1.0).max(1.0)).sqrt()
            })
            .fold(0.0, f64::max);
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "time t (R/c)".into(),
                y_label: "centre of mass y0 (2R)".into(),
                ..Default::default()
            },
            ..Default::default()
        };
        let failed = runs.len() - ok.len();
        if failed > 0 {
            out.notes.push(format!("{failed} of {} samples failed; see the failures list", runs.len()));
        }
        let (up, pp) = periods(&t, &y);
        if pp.len() < 3 {
            return Err(fail(format!("only {} full periods in {t_end} R/c", pp.len())));
        }
        // Period: crossing time against crossing number.
        let k: Vec<f64> = (0..up.len()).map(|i| i as f64).collect();
        let pf = linear(&k, &up, None).map_err(|e| fail(format!("period fit: {e}")))?;
        let period = pf.value("slope").expect("linear fit has a slope");
        out.fits.insert("period".into(), FitParam { value: period, stderr: pf.stderr("slope").expect("slope") });
        // Envelope: ln pp = c − γ t.
        let (tm, lpp): (Vec<f64>, Vec<f64>) = pp.iter().map(|&(t, p)| (t, p.ln())).unzip();
        let ef = linear(&tm, &lpp, None).map_err(|e| fail(format!("envelope fit: {e}")))?;
        let (gamma, se) = (-ef.value("slope").expect("slope"), ef.stderr("slope").expect("slope"));
        out.fits.insert("damping_rate".into(), FitParam { value: gamma, stderr: se });
        out.values.insert("damping_significance".into(), gamma.abs() / se);
        out.values.insert("damping_over_run".into(), gamma.abs() * t_end);
        // The residuals of neighbouring periods are correlated (beating with the internal modes),
        // which the scatter-based σ_γ ignores; the AR(1) factor √((1+ρ)/(1−ρ)) is reported beside it.
        let resid: Vec<f64> =
            tm.iter().zip(&lpp).map(|(t, l)| l - (ef.params[0].value + ef.params[1].value * t)).collect();
        let rho = lag1(&resid);
        let inflate = ((1.0 + rho) / (1.0 - rho)).max(1.0).sqrt();
        out.values.insert("envelope_residual_lag1".into(), rho);
        out.values.insert("damping_significance_ar1".into(), gamma.abs() / (se * inflate));
        long_run(&long, t_end, &mut out);
        // Each sample's own envelope rate: the spread over samples is thermal, the trend common.
        let per: Vec<f64> = ok
            .iter()
            .filter_map(|r| {
                let ys: Vec<f64> = r.array("y0")?.iter().map(|y| y / 2.0).collect();
                let (tm, lpp): (Vec<f64>, Vec<f64>) = periods(&t, &ys).1.iter().map(|&(t, p)| (t, p.ln())).unzip();
                linear(&tm, &lpp, None).ok().map(|f| -f.params[1].value)
            })
            .collect();
        if per.len() >= 2 {
            let m = per.iter().sum::<f64>() / per.len() as f64;
            let sd = (per.iter().map(|g| (g - m).powi(2)).sum::<f64>() / (per.len() - 1) as f64).sqrt();
            out.values.insert("damping_rate_sample_mean".into(), m);
            out.values.insert("damping_rate_sample_sd".into(), sd);
            out.notes.push(format!(
                "Per-sample envelope rates: {} of {} positive, mean {m:.2e}, sd {sd:.2e} c/R (the samples share the \
                 deterministic T = 0 motion; their spread measures the thermal noise, not the trend's uncertainty).",
                per.iter().filter(|g| **g > 0.0).count(),
                per.len()
            ));
        }
        let amp = 0.5 * pp.iter().map(|p| p.1).sum::<f64>() / pp.len() as f64;
        let mean = y.iter().sum::<f64>() / y.len() as f64;
        out.values.insert("amplitude".into(), amp);
        out.values.insert("mean_position".into(), mean);
        out.values.insert("sample_spread_rel".into(), spread / amp);
        let worst = ok.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
        out.values.insert("energy_error".into(), worst);
        let model = ModelB::n437();
        let g = CompressionRun::fig_2_4(t_end).g;
        if let Some(p) = period_estimate(&model, g) {
            out.values.insert("period_estimate".into(), p);
            out.values.insert("period_over_estimate".into(), period / p);
        }
        out.notes.push(format!(
            "{} samples, {} periods: T = {period:.4} ± {:.4} R/c; envelope γ = {gamma:.2e} ± {se:.2e} c/R \
             (|γ| t_end = {:.1e}; |γ|/σ = {:.2}, or {:.2} with σ inflated for the lag-1 correlation ρ = {rho:.2} of the \
             envelope residuals); half peak-to-peak {amp:.5} (2R) about {mean:.5} (2R); largest sample sd {:.1e} of \
             the amplitude.",
            ok.len(),
            pp.len(),
            pf.stderr("slope").unwrap_or(f64::NAN),
            gamma.abs() * t_end,
            gamma.abs() / se,
            gamma.abs() / (se * inflate),
            spread / amp
        ));
        // Damped sinusoid, as a second estimate of γ.
        let ds = Model::new(&["a", "b", "gamma", "omega", "phi"], |x: &f64, q: &[f64]| {
            q[0] + q[1] * (-q[2] * x).exp() * (q[3] * x + q[4]).cos()
        });
        let omega = 2.0 * PI / period;
        let start = [mean, amp, 0.0, omega, -0.5 * PI - omega * up[0]];
        match fit(&ds, &Data::new(t.clone(), y.clone()), &start) {
            Ok(f) => {
                let (g2, s2) = (f.params[2].value, f.params[2].stderr);
                out.values.insert("damping_rate_sinusoid".into(), g2);
                let rms = (f.rss / t.len() as f64).sqrt() / f.params[1].value.abs();
                out.notes.push(format!(
                    "Damped sinusoid: γ = {g2:.2e} ± {s2:.2e} c/R, ω = {:.5} c/R (2π/ω = {:.4} R/c), rms residual {:.1} % \
                     of the amplitude (the anharmonic shape, so the stderr is indicative).",
                    f.params[3].value,
                    2.0 * PI / f.params[3].value,
                    100.0 * rms
                ));
                let yf = t.iter().map(|x| ds.eval(x, &f.values())).collect();
                out.curves.push(Curve::line("mean of samples", t.clone(), y.clone()));
                out.curves.push(Curve::line("damped sinusoid fit", t.clone(), yf));
            }
            Err(e) => {
                out.notes.push(format!("damped-sinusoid fit failed: {e}"));
                out.curves.push(Curve::line("mean of samples", t.clone(), y.clone()));
            }
        }
        Ok(out)
    }
}
