//! # Fig. 2.6 — the average shift of e at finite temperature, model B (Ch. 2.2.2)
//!
//! **Claim.** At T = 10⁻⁸ M c² the average of the coefficient of restitution over 120
//! Gibbs samples is "almost independent of temperature": ⟨e⟩_T − e_{T=0} is small at every
//! impact speed, while the spread of e (Fig. 2.7, `fig2_07`) becomes large at small v_i; "in
//! some trials ... COR becomes larger than 1, though the average is less than 1".
//!
//! **Simulated.** Model B with N = 437 modes (n ≤ 30, `ModelB::n437()`: ν = 1/3,
//! a_0 = 500/R, V_1 = M c² a_0 R/2, Forest–Ruth at Δt = 5·10⁻³ R/c, Ch. 2.1.2–2.1.3), normal
//! impacts at v_i (`modal::impact`'s protocol, e = −v'/v of Eq. 1.1). At each speed: one
//! impact at T = 0 (no internal motion, Ch. 2.2.1) and `samples` impacts at T = 10⁻⁸ M c²,
//! sample k starting from the Gibbs state of the free disk drawn by
//! `modal::thermal::gibbs_sample` with seed `initial::sample_seed(cfg.seed, k)` (the same k
//! at every speed: the speeds share their thermal states). The temperature convention is
//! the default `ThermalConvention::Gibbs`: exp(−H_int/T), Var(√M ω Q) = Var(P/√M) = T,
//! T/2 per quadratic term. The printed wording of Ch. 2.1.3 ("√M ω Q/√2 and P/√(2M) obey
//! the normal random number with the variance T") read literally is the Gibbs state at 2T
//! (`ThermalConvention::Printed`, discrepancy in `modal::DISCREPANCIES`); it would multiply
//! the spread by √2 and is not run. The centre of mass is not thermalised: v_i is the
//! control parameter. The thermal velocity of the text is v_th = √(T/M) = 10⁻⁴ c.
//!
//! **Reduced.** Per speed: the shift ⟨e⟩_T − e_0 (mean over samples of e_k − e_0, with the
//! standard error s/√n of that mean), the spread √⟨(e − ⟨e⟩)²⟩ with the 1/n normalisation
//! as printed in Fig. 2.7, and the number of samples with e > 1. Operational tests of
//! "almost independent of T" (reference data says why each is the reading):
//! * `shift_over_sd_max`: max over v of |⟨e⟩_T − e_0| / sd — the shift against the spread
//!   the same text calls large;
//! * `shift_z_max`: max over v of |⟨e⟩_T − e_0| / se — the shift against its own standard
//!   error (consistent with zero?);
//! * `shift_over_e_range`: max |shift| over the range of e_0 over the speeds — small on the
//!   scale of Fig. 2.2's variation;
//! * `shift_z_max_fast`: the z test at v_i ≥ 0.05 c ("for large impact velocity ... we do
//!   not observe any definite temperature effect in model B");
//! * `mean_e_slowest`: ⟨e⟩ ≤ 1 at the slowest speed, as printed ("... though the average is
//!   less than 1"), judged by the verdict rule (⟨e⟩ ± 2 se against 1).
//!
//! The first-order perturbative estimate of `fig2_07` (each sample's energy transfer is
//! the T = 0 transfer plus a term odd in the Gibbs amplitudes) predicts no shift at first
//! order in v_th, only at order T.
//!
//! The fastest T = 0 impact is repeated at Δt/2 (`dt_sensitivity`, the change of e in units
//! of v_th/v).
//!
//! **Fidelities.** quick: 16 samples at v_i = 0.002, 0.01, 0.05, 0.2 c (69 impacts).
//! full: 120 samples (the text's number) at v_i = 0.001, 0.002, 0.005, 0.01, 0.02, 0.05,
//! 0.1, 0.2 c — Fig. 2.2's range below the plastic threshold 0.2 c; the figure's own speeds
//! are not in the text. `fig2_07` defines exactly the same runs (its own cache).
//!
//! **Reference data:** `reference-data/fig2_06.json`.

use crate::harness::{
    Curve, Fidelity, HarnessError, Job, Outcome, PlotSpec, Point, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::modal::{ImpactRun, ModelB};
use std::collections::BTreeMap;

/// The temperature of Figs. 2.6 and 2.7, M c².
pub(crate) const TEMPERATURE: f64 = 1e-8;

/// The case.
pub struct Case;

/// Speeds (c) and thermal samples per speed.
pub(crate) struct Plan {
    pub speeds: Vec<f64>,
    pub samples: u64,
}

pub(crate) fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => Plan { speeds: vec![0.002, 0.01, 0.05, 0.2], samples: cfg.samples_or(16) as u64 },
        Fidelity::Full => {
            Plan { speeds: vec![0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2], samples: cfg.samples_or(120) as u64 }
        }
    }
}

/// The runs of Figs. 2.6 and 2.7: per speed one T = 0 impact (`v…_T0`) and the thermal
/// samples (`v…_s<k>`), k = 0 … samples − 1.
pub(crate) fn thermal_runs(cfg: &RunConfig) -> Vec<RunSpec> {
    let p = plan(cfg);
    let mut runs = Vec::new();
    for &v in &p.speeds {
        let cold = ImpactRun { trace_every: 0, ..ImpactRun::at(v) };
        let coords = BTreeMap::from([("v".into(), v), ("T".into(), 0.0), ("sample".into(), -1.0)]);
        runs.push(RunSpec { label: format!("v{v}_T0"), coords, job: Job::modal_impact(ModelB::n437(), cold.clone()) });
        for k in 0..p.samples {
            let run = ImpactRun { temperature: TEMPERATURE, seed: cfg.seed, sample: k, ..cold.clone() };
            let coords = BTreeMap::from([("v".into(), v), ("T".into(), TEMPERATURE), ("sample".into(), k as f64)]);
            runs.push(RunSpec { label: format!("v{v}_s{k}"), coords, job: Job::modal_impact(ModelB::n437(), run) });
        }
    }
    runs
}

/// One speed's results.
pub(crate) struct Ensemble {
    /// Impact speed, c.
    pub v: f64,
    /// e at T = 0 (None if that run failed).
    pub e0: Option<f64>,
    /// e of the thermal samples that succeeded, in sample order.
    pub e: Vec<f64>,
    /// Thermal samples that failed.
    pub failed: usize,
}

impl Ensemble {
    /// ⟨e⟩ and the spread √⟨(e − ⟨e⟩)²⟩ with 1/n, as printed (Fig. 2.7).
    pub fn mean_sd(&self) -> Option<(f64, f64)> {
        let n = self.e.len() as f64;
        if self.e.len() < 2 {
            return None;
        }
        let mean = self.e.iter().sum::<f64>() / n;
        let var = self.e.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n;
        Some((mean, var.sqrt()))
    }
}

/// Groups the runs by speed (in plan order).
pub(crate) fn ensembles(cfg: &RunConfig, runs: &[RunResult]) -> Vec<Ensemble> {
    plan(cfg)
        .speeds
        .iter()
        .map(|&v| {
            let at: Vec<&RunResult> =
                runs.iter().filter(|r| r.spec.coord("v") == v && !r.spec.label.starts_with("dtcheck_")).collect();
            let e0 = at.iter().find(|r| r.spec.coord("T") == 0.0).and_then(|r| r.get("e"));
            let hot: Vec<&&RunResult> = at.iter().filter(|r| r.spec.coord("T") > 0.0).collect();
            let e: Vec<f64> = hot.iter().filter_map(|r| r.get("e")).collect();
            Ensemble { v, e0, failed: hot.len() - e.len(), e }
        })
        .collect()
}

/// Values and notes both figures report: e_0 and ⟨e⟩ series, energy error, failures, e > 1.
pub(crate) fn common(ens: &[Ensemble], runs: &[RunResult], out: &mut Outcome) {
    let e0: Vec<(f64, f64)> = ens.iter().filter_map(|s| s.e0.map(|e| (s.v, e))).collect();
    out.series.push(Series::from_samples("e T=0", "e", &e0));
    let hot: Vec<(f64, f64)> = ens.iter().flat_map(|s| s.e.iter().map(move |&e| (s.v, e))).collect();
    out.series.push(Series::from_samples("e T=1e-8", "e", &hot));
    let worst = runs.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
    out.values.insert("energy_error".into(), worst);
    let failed = runs.iter().filter(|r| r.result.is_err()).count();
    if failed > 0 {
        out.notes.push(format!("{failed} of {} runs failed; see the failures list", runs.len()));
    }
    // "In some trials ... COR becomes larger than 1": count at the slowest speed.
    if let Some(s) = ens.first() {
        let above = s.e.iter().filter(|&&e| e > 1.0).count();
        out.values.insert("samples_above_1_slowest".into(), above as f64);
        // "... though the average is less than 1": ⟨e⟩ − 2 se, the lower end of the mean's
        // ~95 % interval (e_0 is within 10⁻⁵ of 1 there, so ⟨e⟩ itself can land on either side).
        if let Some(p) = Point::reduce(s.v, &s.e) {
            out.values.insert("mean_e_slowest".into(), p.mean);
        }
    }
    for s in ens {
        let above = s.e.iter().filter(|&&e| e > 1.0).count();
        let max = s.e.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if let Some((m, sd)) = s.mean_sd() {
            out.notes.push(format!(
                "v = {} c: e_0 = {}, ⟨e⟩ = {m:.5}, sd = {sd:.2e}, {above} of {} samples with e > 1 (max {max:.5}){}.",
                s.v,
                s.e0.map_or("failed".into(), |e| format!("{e:.5}")),
                s.e.len(),
                if s.failed > 0 { format!(", {} samples failed", s.failed) } else { String::new() }
            ));
        }
    }
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig2_06"
    }

    fn title(&self) -> &'static str {
        "Average shift of e at finite temperature, model B"
    }

    fn claim(&self) -> &'static str {
        "At T = 1e-8 M c² the mean of e over Gibbs samples is almost independent of temperature, though single samples exceed e = 1 at small v_i."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut runs = thermal_runs(cfg);
        // The fastest T = 0 impact again at Δt/2: how much the dissertation's step moves e.
        let v = plan(cfg).speeds.iter().copied().fold(0.0, f64::max);
        let model = ModelB { dt: 0.5 * ModelB::n437().dt, ..ModelB::n437() };
        let coords = BTreeMap::from([("v".into(), v), ("T".into(), 0.0), ("dt".into(), model.dt)]);
        let run = ImpactRun { trace_every: 0, ..ImpactRun::at(v) };
        runs.push(RunSpec { label: format!("dtcheck_v{v}_T0"), coords, job: Job::modal_impact(model, run) });
        runs
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let ens = ensembles(cfg, runs);
        // Δt check: |e(Δt) − e(Δt/2)| at the fastest speed, in units of the thermal scale v_th/v.
        let dt_check = runs
            .iter()
            .find(|r| r.spec.label.starts_with("dtcheck_"))
            .and_then(|r| Some((r.spec.coord("v"), r.get("e")?, ens.last()?.e0?)));
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "impact speed v_i (c)".into(),
                y_label: "⟨e⟩_T − e_{T=0}".into(),
                log_x: true,
                series: vec!["shift".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        if let Some((v, half, full)) = dt_check {
            out.values.insert("dt_sensitivity".into(), (full - half).abs() / (TEMPERATURE.sqrt() / v));
            out.notes.push(format!(
                "Δt check at v = {v} c, T = 0: e = {full:.8} at Δt = 5e-3 R/c, {half:.8} at 2.5e-3 R/c (|Δe| = {:.1e}).",
                (full - half).abs()
            ));
        }
        // Shift series: the mean of e_k − e_0 over samples, its sd and standard error.
        let shifts: Vec<(f64, f64)> = ens
            .iter()
            .filter_map(|s| s.e0.map(|e0| (s, e0)))
            .flat_map(|(s, e0)| s.e.iter().map(move |&e| (s.v, e - e0)))
            .collect();
        let shift = Series::from_samples("shift", "⟨e⟩_T − e_0", &shifts);
        let (mut over_sd, mut z) = (0.0f64, 0.0f64);
        let mut fast_z = 0.0f64;
        for p in &shift.points {
            if let (Some(sd), Some(se)) = (p.sd, p.se) {
                // The spread with 1/n as printed, for the ratio to the shift.
                let pop = sd * (((p.n - 1) as f64) / p.n as f64).sqrt();
                over_sd = over_sd.max(p.mean.abs() / pop);
                z = z.max(p.mean.abs() / se);
                if p.x >= 0.05 {
                    fast_z = fast_z.max(p.mean.abs() / se);
                }
            }
        }
        out.values.insert("shift_over_sd_max".into(), over_sd);
        out.values.insert("shift_z_max".into(), z);
        out.values.insert("shift_z_max_fast".into(), fast_z);
        let e0: Vec<f64> = ens.iter().filter_map(|s| s.e0).collect();
        let (lo, hi) = e0.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &e| (a.min(e), b.max(e)));
        let max_shift = shift.points.iter().map(|p| p.mean.abs()).fold(0.0, f64::max);
        if hi > lo {
            out.values.insert("shift_over_e_range".into(), max_shift / (hi - lo));
        }
        // The zero line and ±sd, for the eye: the shift is to be read against the spread.
        let xs: Vec<f64> = shift.points.iter().map(|p| p.x).collect();
        out.curves.push(Curve::line("zero", xs.clone(), vec![0.0; xs.len()]));
        let sd: Vec<f64> = shift.points.iter().map(|p: &Point| p.sd.unwrap_or(f64::NAN)).collect();
        out.curves.push(Curve::line("+ sd of e (Fig. 2.7)", xs.clone(), sd.clone()));
        out.curves.push(Curve::line("− sd of e (Fig. 2.7)", xs, sd.iter().map(|s| -s).collect()));
        out.series.push(shift);
        common(&ens, runs, &mut out);
        Ok(out)
    }
}
