//! # Fig. 2.9 — critical impact speed vs temperature, model A (Ch. 2.2.2)
//!
//! **Claim.** Above a critical speed v_cr the restitution coefficient of model A at finite
//! temperature drops abruptly (plastic deformation, Ch. 2.3); v_cr decreases with T and
//! "seems to obey a linear function of T", v_cr/c = a (T/T0) + b fitted on
//! 0.02 ≤ T/T0 ≤ 0.05 (T0 = m c²), "though the data is not on the function for both slow and
//! fast impacts". The text lost the fitted a and b (they were in the figure), so the
//! reference entries are the two claims, not numbers.
//!
//! **Simulated.** Model A (`scene::presets::model_a`: 1459 points, R = 20 d0, a0 = 500/R,
//! V0 = m c² a0 d0/2, Eq. 2.1) at orientation θ = π/72, with the Maxwellian of Ch. 2.1.3:
//! positions at equilibrium, each velocity component of each point drawn from N(0, T/m)
//! with T in m c² per point (so T/T0 is the body's `temperature`), the centre-of-mass
//! velocity of the draw removed (`initial::maxwellian`, `MomentumRemoval::Linear`; the
//! small random spin of the draw is kept), then the impact velocity added. Sample k uses the
//! same normal draws at every speed and temperature (seed = base seed + 1000 k: common random
//! numbers, so that the e(v) curve of one sample is smooth in v). T/T0 = 0.02, 0.03, 0.04,
//! 0.05; Forest–Ruth at Δt = 5·10⁻³ √(m/κ) (Ch. 2.1.3's symplectic check of model A; the
//! energy error is an entry of Fig. 2.8, which runs the same sweep).
//!
//! **v_cr, operationally.** The text defines v_cr only as "the critical velocity above
//! which the COR decreases abruptly". Here: ē(v) = the sample mean of e at each grid speed;
//! e_ref = ē(0.04c), the lowest grid speed, where e ≈ 0.98–1 at every T studied; v_cr is
//! the speed at which ē(v), interpolated linearly in ln v between grid speeds, first falls
//! below 0.8 e_ref (`critical_speed`). The T = 0 curve of Fig. 2.2 falls by < 10 % up to
//! 0.2c, so a 20 % fall is not the smooth elastic decrease. Its uncertainty is the sample
//! bootstrap (resampling the thermal samples at each speed, 400 replicas) when there are
//! ≥ 2 samples. The plastic origin of the drop (folded triangles, changed neighbours) is
//! Fig. 2.10's case.
//!
//! **Fit.** `fit::theory_fits::critical_speed_linear` on 0.02–0.05: parameters a, b
//! (weighted by the bootstrap σ when there are ≥ 2 samples, else unweighted with the
//! residual scatter as σ). `linear_rms_residual` = rms residual of the line / mean v_cr.
//!
//! **Fidelities.** quick: 1 sample, v = 0.04, 0.08, 0.12, 0.16, 0.22 c (20 runs, ~1.1 s
//! of CPU each: ~22 s); full: 10 samples (Ch. 2.1.3), v = 0.04, 0.06, 0.08 … 0.14 (steps
//! of 0.01), 0.16, 0.18, 0.2, 0.22 c (13 speeds, 520 runs: ~10 min of CPU). The full runs
//! are the v ≤ 0.22c part of Fig. 2.8's full sweep (same scenes and seeds), so the two
//! cases' full v_cr agree exactly; `fig2_08` notes this line from its own full runs
//! (run once: v_cr = 0.139, 0.121, 0.095, 0.082 c, bootstrap σ ≈ 0.004 c; a = −2.03 ± 0.19,
//! b = 0.180 ± 0.006, χ²/dof = 0.77). This case's own full run was not completed (the
//! machine was shared; ~10 min of CPU).
//!
//! **Reference data:** `reference-data/fig2_09.json`.

use crate::fit::theory_fits::critical_speed_linear;
use crate::harness::stats::Point;
use crate::harness::{
    Curve, Fidelity, FitParam, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec,
    Series,
};
use crate::integrate::Method;
use crate::scene::presets;
use rand::RngExt;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// The temperatures T/T0 of Figs. 2.8 and 2.9 (the fit range of Fig. 2.9).
pub const TEMPERATURES: [f64; 4] = [0.02, 0.03, 0.04, 0.05];
/// Fig. 2.9's fit range of T/T0.
pub const FIT_RANGE: (f64, f64) = (0.02, 0.05);
/// Wall stiffness a0, 1/R (a0 = 25/d0 = 500/R, Ch. 2.2.1).
pub const A0: f64 = 500.0;
/// Disk radius in lattice constants (1459 points, Ch. 2.1.1).
pub const R_OVER_D0: f64 = 20.0;
/// Orientation of the lattice, rad (n = 1 of Fig. 2.2's θ = π n/72).
pub const THETA: f64 = PI / 72.0;
/// The reference speed of the low-speed plateau, c (the lowest grid speed).
pub const V_REF: f64 = 0.04;
/// v_cr is where ē(v) falls below this fraction of ē(V_REF).
pub const DROP_FRACTION: f64 = 0.8;
/// Bootstrap replicas for σ(v_cr).
const REPLICAS: usize = 400;

/// The case.
pub struct Case;

/// The speed grid of the thermal sweep (c). `upto` cuts it (Fig. 2.9 needs no speed far
/// above v_cr; Fig. 2.8 does).
pub fn speeds(fidelity: Fidelity, upto: f64) -> Vec<f64> {
    let all: Vec<f64> = match fidelity {
        Fidelity::Quick => vec![0.04, 0.08, 0.12, 0.16, 0.22, 0.3],
        Fidelity::Full => vec![0.04, 0.06, 0.08, 0.09, 0.10, 0.11, 0.12, 0.13, 0.14, 0.16, 0.18, 0.2, 0.22, 0.25, 0.3],
    };
    all.into_iter().filter(|&v| v <= upto + 1e-12).collect()
}

/// Thermal samples per point: 10 (Ch. 2.1.3) at full fidelity, 1 at quick.
pub fn samples(cfg: &RunConfig) -> usize {
    cfg.samples_or(match cfg.fidelity {
        Fidelity::Quick => 1,
        Fidelity::Full => 10,
    })
}

/// One thermal impact of model A at T/T0 = `t`, speed `v` (c), thermal sample `k`; records
/// positions (Fig. 2.10) when asked.
pub fn thermal_run(t: f64, v: f64, k: usize, base_seed: u64, positions: bool) -> RunSpec {
    let dt = presets::model_a_dt(R_OVER_D0) * 5.0 / 1.6;
    let mut scene = presets::model_a(v, THETA, A0, R_OVER_D0, Method::ForestRuth, dt);
    scene.bodies[0].temperature = t;
    scene.seed = base_seed + 1000 * k as u64;
    let coords = BTreeMap::from([("T".into(), t), ("v".into(), v), ("sample".into(), k as f64)]);
    let job = if positions { Job::impact_with_positions(scene) } else { Job::impact(scene) };
    RunSpec { label: format!("T{t}_v{v}_s{k}"), coords, job }
}

/// The sweep over `TEMPERATURES` × `speeds` × samples.
pub fn sweep(cfg: &RunConfig, speeds: &[f64]) -> Vec<RunSpec> {
    let n = samples(cfg);
    let mut runs = Vec::new();
    for &t in &TEMPERATURES {
        for &v in speeds {
            for k in 0..n {
                runs.push(thermal_run(t, v, k, cfg.seed, false));
            }
        }
    }
    runs
}

/// The restitution samples at temperature `t`: (v, e of each successful sample), by speed.
pub fn e_by_speed(runs: &[RunResult], t: f64) -> Vec<(f64, Vec<f64>)> {
    let mut by: BTreeMap<u64, (f64, Vec<f64>)> = BTreeMap::new();
    for r in runs.iter().filter(|r| r.spec.coord("T") == t) {
        let v = r.spec.coord("v");
        let slot = by.entry(v.to_bits()).or_insert((v, vec![]));
        if let Some(e) = r.get("e") {
            slot.1.push(e);
        }
    }
    let mut out: Vec<(f64, Vec<f64>)> = by.into_values().filter(|(_, e)| !e.is_empty()).collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// v_cr of a mean curve (v, ē) sorted by v whose first point is the reference speed: the
/// speed where ē first falls below `DROP_FRACTION` × ē(first), linear in ln v between grid
/// speeds; `None` if it never does.
pub fn critical_speed(curve: &[(f64, f64)]) -> Option<f64> {
    let (&(v0, e0), rest) = curve.split_first()?;
    if (v0 - V_REF).abs() > 1e-12 {
        return None;
    }
    let target = DROP_FRACTION * e0;
    let mut prev = (v0, e0);
    for &(v, e) in rest {
        if e < target {
            let s = (prev.1 - target) / (prev.1 - e);
            return Some((prev.0.ln() + s * (v / prev.0).ln()).exp());
        }
        prev = (v, e);
    }
    None
}

/// v_cr of the sample means and, with ≥ 2 samples at every speed, its bootstrap standard
/// deviation (samples resampled with replacement at each speed; replicas without a
/// crossing are dropped and counted).
pub fn critical_speed_with_error(by_speed: &[(f64, Vec<f64>)], seed: u64) -> (Option<f64>, Option<f64>) {
    let mean = |e: &[f64]| e.iter().sum::<f64>() / e.len() as f64;
    let curve: Vec<(f64, f64)> = by_speed.iter().map(|(v, e)| (*v, mean(e))).collect();
    let vcr = critical_speed(&curve);
    if vcr.is_none() || by_speed.iter().any(|(_, e)| e.len() < 2) {
        return (vcr, None);
    }
    let mut rng = crate::initial::rng_for(crate::initial::sample_seed(seed, 0x0f19_2009));
    let mut reps = Vec::with_capacity(REPLICAS);
    for _ in 0..REPLICAS {
        let c: Vec<(f64, f64)> = by_speed
            .iter()
            .map(|(v, e)| {
                let s: f64 = (0..e.len()).map(|_| e[rng.random_range(0..e.len())]).sum();
                (*v, s / e.len() as f64)
            })
            .collect();
        if let Some(x) = critical_speed(&c) {
            reps.push(x);
        }
    }
    if reps.len() < 2 {
        return (vcr, None);
    }
    let m = mean(&reps);
    let var = reps.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (reps.len() - 1) as f64;
    (vcr, Some(var.sqrt()))
}

/// The e(v) series of each temperature and the v_cr of each (None where e never drops).
pub fn critical_speeds(runs: &[RunResult], seed: u64, out: &mut Outcome) -> Vec<(f64, Option<f64>, Option<f64>)> {
    let mut res = Vec::new();
    for &t in &TEMPERATURES {
        let by = e_by_speed(runs, t);
        let samples: Vec<(f64, f64)> = by.iter().flat_map(|(v, e)| e.iter().map(move |&x| (*v, x))).collect();
        out.series.push(Series::from_samples(format!("e(v) T/T0={t}"), "e", &samples));
        let (vcr, sd) = critical_speed_with_error(&by, seed);
        match vcr {
            Some(v) => {
                out.values.insert(format!("v_cr T/T0={t}"), v);
            }
            None => out
                .notes
                .push(format!("T/T0 = {t}: e never falls below {DROP_FRACTION} e(v = {V_REF}c) on the grid: no v_cr")),
        }
        res.push((t, vcr, sd));
    }
    res
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig2_09"
    }

    fn title(&self) -> &'static str {
        "Critical impact speed vs temperature, model A"
    }

    fn claim(&self) -> &'static str {
        "The critical speed of model A's drop of e decreases with T, linearly (v_cr/c = a T/T0 + b) on 0.02 ≤ T/T0 ≤ 0.05."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        sweep(cfg, &speeds(cfg.fidelity, 0.22))
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "temperature T/T0 (T0 = m c²)".into(),
                y_label: "critical speed v_cr (c)".into(),
                series: vec!["v_cr".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let vcr = critical_speeds(runs, cfg.seed, &mut out);
        let points: Vec<Point> = vcr
            .iter()
            .filter_map(|&(t, v, sd)| v.map(|v| Point { x: t, n: samples(cfg), mean: v, sd, se: sd }))
            .collect();
        out.series.push(Series { name: "v_cr".into(), quantity: "v_cr (c)".into(), points: points.clone() });
        let worst = runs.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
        out.values.insert("energy_error".into(), worst);
        let failed: Vec<&str> = runs.iter().filter(|r| r.result.is_err()).map(|r| r.spec.label.as_str()).collect();
        if !failed.is_empty() {
            out.notes.push(format!("{} of {} runs failed: {}", failed.len(), runs.len(), failed.join(", ")));
        }
        let t: Vec<f64> = points.iter().map(|p| p.x).collect();
        let v: Vec<f64> = points.iter().map(|p| p.mean).collect();
        let sigma: Option<Vec<f64>> = points.iter().map(|p| p.se.filter(|s| *s > 0.0)).collect();
        match critical_speed_linear(&t, &v, sigma.as_deref(), FIT_RANGE, None) {
            Ok(f) => {
                let (a, b) = (f.params[1].value, f.params[0].value);
                out.fits.insert("a".into(), FitParam { value: a, stderr: f.params[1].stderr });
                out.fits.insert("b".into(), FitParam { value: b, stderr: f.params[0].stderr });
                let rms = (f.rss / f.n_points as f64).sqrt() / (v.iter().sum::<f64>() / v.len() as f64);
                out.values.insert("linear_rms_residual".into(), rms);
                out.notes.push(format!(
                    "v_cr/c = ({a:.3} ± {:.3}) T/T0 + ({b:.4} ± {:.4}); {}; chi2/dof = {}",
                    f.params[1].stderr,
                    f.params[0].stderr,
                    if f.weighted { "weighted by the bootstrap σ of v_cr" } else { "unweighted (one sample)" },
                    f.reduced_chi2.map_or("-".into(), |c| format!("{c:.2}")),
                ));
                let xs: Vec<f64> = (0..=20).map(|i| 0.02 + 0.03 * f64::from(i) / 20.0).collect();
                let ys = xs.iter().map(|x| a * x + b).collect();
                out.curves.push(Curve::line("v_cr/c = a T/T0 + b (fit)", xs, ys));
            }
            Err(e) => out.notes.push(format!("linear fit of v_cr(T) failed: {e}")),
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ch. 2.1.3's thermal state as the scene builds it: velocity variance T/m per
    /// component (T in m c² per point), centre-of-mass velocity exactly the impact velocity.
    #[test]
    fn thermal_state_has_variance_t_over_m_and_no_extra_com_velocity() {
        let (t, v) = (0.03, 0.22);
        let Job::Impact { scene, .. } = thermal_run(t, v, 0, 1, false).job else { panic!("an impact job") };
        let sim = scene.build().unwrap();
        let p = sim.state.split();
        let n = p.vx.len() as f64;
        let (vx, vy) = (p.vx.iter().sum::<f64>() / n, p.vy.iter().sum::<f64>() / n);
        assert!(vx.abs() < 1e-12 && (vy + v).abs() < 1e-12, "COM velocity ({vx}, {vy})");
        // Point mass m = 1: T = Σ |u|² / (2N − 2) about the COM motion.
        let sum: f64 = p.vx.iter().zip(&p.vy).map(|(a, b)| (a - vx).powi(2) + (b - vy).powi(2)).sum();
        let measured = sum / (2.0 * n - 2.0);
        let rel_sd = (2.0 / (2.0 * n - 2.0)).sqrt();
        assert!((measured / t - 1.0).abs() < 4.0 * rel_sd, "measured T {measured}, expected {t}");
    }

    #[test]
    fn critical_speed_interpolates_in_log_v() {
        // ē falls from 1.0 at 0.04 to 0.6 at 0.16: the 0.8 crossing is halfway in ln v
        // between 0.08 (0.9) and 0.16 (0.7): √(0.08·0.16).
        let c = [(0.04, 1.0), (0.08, 0.9), (0.16, 0.7)];
        let v = critical_speed(&c).unwrap();
        assert!((v - (0.08f64 * 0.16).sqrt()).abs() < 1e-12, "{v}");
        assert_eq!(critical_speed(&[(0.04, 1.0), (0.08, 0.95)]), None);
        assert_eq!(critical_speed(&[(0.05, 1.0), (0.08, 0.1)]), None);
    }
}
