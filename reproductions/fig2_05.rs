//! # Fig. 2.5 — contact time vs impact speed, model A (Ch. 2.2.1)
//!
//! **Claim.** The contact time of model A hitting the potential wall follows the
//! quasi-static estimate t_f ≃ (π R/c) √(ln(4c/v_i)) (Eq. 1.11) for R = 40, 60, 70, 80 d0,
//! "fitted" with a prefactor (the dotted line of Fig. 2.5).
//!
//! **Simulated.** The triangular disk of Ch. 2.1.1 (`scene::presets::model_a`, κ = m c²/d0²,
//! all points feel the wall V0 e^{−a0 y} of Eq. 2.1 with a0 = 500/R, V0 = m c² a0 d0/2) falls
//! normally at v_i; contact = wall force above 10⁻³ of its peak
//! (`measure::DEFAULT_CONTACT_THRESHOLD`). Each point averages orientations θ = π n/72,
//! n = 1, 2, ... (as Fig. 2.2 does; Fig. 2.5 does not say). PEFRL at Δt = 0.1 √(m/κ)
//! (below); one run is repeated with the dissertation's RK4 at 1.6·10⁻³ √(m/κ)
//! (`presets::model_a_dt`) to show that neither the method nor Δt matters (`dt_sensitivity`).
//!
//! **Economy (`model_a_pefrl`, commit 82c7a328).** The dissertation's steps (RK4 1.6·10⁻³,
//! Forest–Ruth 5·10⁻³ √(m/κ)) cost 2500 and 600 force evaluations per √(m/κ); PEFRL at 0.1 √(m/κ)
//! costs 40, 15× less than Forest–Ruth. Velocity Verlet at 0.25 √(m/κ) (`wp_resolution`) would cost
//! 4 but its energy error, 2.6·10⁻⁵ at R = 20 d0 and 4.5·10⁻⁶ at 40 d0, breaks this case's 10⁻⁶
//! band.
//!
//! Times are in R/c, so Eq. 1.11 predicts one curve for every R (t_f c/R = π √(ln(4c/v))).
//! a0 is kept at 500/R for every size: the finite-a0 correction goes as 1/(a0 R) (Ch. 2.1.2),
//! so it is the same for all R and the collapse tests the lattice alone.
//!
//! **Fit.** `fit::theory_fits::contact_time_prefactor`: one prefactor A in
//! t_f = A (πR/c)√(ln(4c/v)) over every (R, v) point (see `prefactor_fit` for σ and the
//! standard error); `fit_rms_residual` is the relative rms residual of that fit. The plot
//! shows the fitted curve and Eq. 1.11 itself (A = 1).
//!
//! **Fidelities.** quick: R = 20 d0 (4 speeds × 2 orientations) and 40 d0 (2 speeds × 1), ≈ 11 s
//! of CPU (82 s with Forest–Ruth at 5·10⁻³ √(m/κ), summed on a loaded machine; every verdict and
//! the prefactor 1.124 unchanged, t_f within 7·10⁻⁵ of RK4's);
//! full: R = 40, 60, 70, 80 d0, v_i = 0.01 … 0.2 c (Fig. 2.2's range below the plastic
//! threshold 0.2 c; Fig. 2.5's own speeds are not in the text), 12 orientations.
//!
//! **Reference data:** `reference-data/fig2_05.json`.

use crate::fit::theory_fits::{contact_time_model, contact_time_prefactor, contact_time_start};
use crate::fit::{bootstrap, fit, BootstrapOptions, Data, Fit, FitError, Resample};
use crate::harness::Fidelity;
use crate::harness::{
    Curve, FitParam, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::integrate::Method;
use crate::scene::presets;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Wall stiffness a0, 1/R (Ch. 2.2.1: a0 = 25/d0 = 500/R).
const A0: f64 = 500.0;
/// The main runs' integrator: PEFRL (4th-order symplectic, 4 stages) at [`MAIN_STEP`], instead
/// of the dissertation's Forest–Ruth at 5·10⁻³ √(m/κ) (module doc, **Economy**).
const MAIN_METHOD: Method = Method::Pefrl;
/// The main runs' step, √(m/κ).
const MAIN_STEP: f64 = 0.1;
/// The run repeated at the RK4 step: (R/d0, v, orientation n).
const DT_CHECK: (f64, f64, u32) = (20.0, 0.2, 1);

/// Poisson's ratio of the triangular lattice (Ch. 2.1.1): c* = √(E*/ρ) = c/√(1 − ν²).
const NU_TRIANGULAR: f64 = 1.0 / 3.0;
/// Bootstrap replicas for the prefactor's standard error.
const REPLICAS: usize = 1000;

/// The case.
pub struct Case;

struct Plan {
    /// (R/d0, speeds, orientations).
    sizes: Vec<(f64, Vec<f64>, u32)>,
    dt_check: (f64, f64, u32),
}

fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => Plan {
            sizes: vec![
                (20.0, vec![0.02, 0.05, 0.1, 0.2], cfg.samples_or(2) as u32),
                (40.0, vec![0.05, 0.2], cfg.samples_or(1) as u32),
            ],
            dt_check: DT_CHECK,
        },
        Fidelity::Full => {
            let speeds = vec![0.01, 0.02, 0.05, 0.1, 0.2];
            let n = cfg.samples_or(12) as u32;
            Plan {
                sizes: [40.0, 60.0, 70.0, 80.0].iter().map(|&r| (r, speeds.clone(), n)).collect(),
                dt_check: (40.0, 0.1, 1),
            }
        }
    }
}

fn run(r: f64, v: f64, n: u32, method: Method, dt: f64, seed: u64, label: String) -> RunSpec {
    let theta = PI * f64::from(n) / 72.0;
    let mut scene = presets::model_a(v, theta, A0, r, method, dt);
    scene.seed = seed;
    let coords =
        BTreeMap::from([("R_over_d0".into(), r), ("v".into(), v), ("n".into(), f64::from(n)), ("dt".into(), dt)]);
    RunSpec { label, coords, job: Job::impact(scene) }
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig2_05"
    }

    /// The independent unit is the orientation θ = π n/72 of the lattice (coordinate `n`).
    fn resample_unit(&self) -> Option<&'static str> {
        Some("n")
    }

    fn title(&self) -> &'static str {
        "Contact time vs impact speed, model A"
    }

    fn claim(&self) -> &'static str {
        "The contact time of model A follows the quasi-static t_f ≃ (πR/c)√(ln(4c/v_i)) (Eq. 1.11) for R = 40–80 d0."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let p = plan(cfg);
        let mut runs = Vec::new();
        for (r, speeds, orientations) in &p.sizes {
            let dt = MAIN_STEP / r;
            for &v in speeds {
                for n in 1..=*orientations {
                    runs.push(run(*r, v, n, MAIN_METHOD, dt, cfg.seed, format!("R{r}_v{v}_th{n}")));
                }
            }
        }
        let (r, v, n) = p.dt_check;
        runs.push(run(r, v, n, Method::Rk4, presets::model_a_dt(r), cfg.seed, format!("dtcheck_R{r}_v{v}_th{n}")));
        runs
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let p = plan(cfg);
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let (main, check): (Vec<&RunResult>, Vec<&RunResult>) =
            runs.iter().partition(|r| !r.spec.label.starts_with("dtcheck_"));
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "impact speed v_i (c)".into(),
                y_label: "contact time t_f (R/c)".into(),
                log_x: true,
                series: vec![],
                ..Default::default()
            },
            ..Default::default()
        };
        // Series: t_contact(v) per size, mean/sd/se over orientations.
        for (r, _, _) in &p.sizes {
            let samples: Vec<(f64, f64)> = main
                .iter()
                .filter(|x| x.spec.coord("R_over_d0") == *r)
                .filter_map(|x| x.get("t_contact").map(|t| (x.spec.coord("v"), t)))
                .collect();
            out.series.push(Series::from_samples(format!("t_contact R={r}"), "t_f (R/c)", &samples));
        }
        // Energy conservation over every run ("we have checked for conservation of the total energy").
        let worst = runs.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
        out.values.insert("energy_error".into(), worst);
        // The same run at the RK4 step of the dissertation: relative change of t_f.
        let (r, v, n) = p.dt_check;
        let same = main
            .iter()
            .find(|x| x.spec.coord("R_over_d0") == r && x.spec.coord("v") == v && x.spec.coord("n") == f64::from(n));
        if let (Some(a), Some(b)) =
            (same.and_then(|x| x.get("t_contact")), check.first().and_then(|x| x.get("t_contact")))
        {
            out.values.insert("dt_sensitivity".into(), ((a - b) / b).abs());
        }
        // Lattice sizes against the caption (built, not run), once per process: the bootstrap
        // reduces the same runs 200 times and the sizes depend on nothing the runs hold.
        static SIZES: std::sync::OnceLock<Result<Vec<(f64, usize)>, String>> = std::sync::OnceLock::new();
        let sizes = SIZES.get_or_init(|| {
            [40.0, 60.0, 70.0, 80.0]
                .into_iter()
                .map(|r| crate::lattice::triangular_disk(r, 1.0 / r, PI / 72.0).map(|l| (r, l.points.len())))
                .collect::<Result<_, _>>()
                .map_err(|e| e.to_string())
        });
        for &(r, n) in sizes.as_ref().map_err(|e| fail(e.clone()))? {
            out.values.insert(format!("points_R{r}"), n as f64);
        }
        let failed = runs.iter().filter(|r| r.result.is_err()).count();
        if failed > 0 {
            out.notes.push(format!("{failed} of {} runs failed; see the failures list", runs.len()));
        }
        prefactor_fit(&p, &main, &mut out);
        Ok(out)
    }
}

/// The prefactor fit t_f = A (πR/c)√(ln(4c/v)) (Eq. 1.11) over every (R, v) point, with
/// times in R/c so that all sizes share one curve.
///
/// σ: when every point has ≥ 2 orientations, the fit is weighted by the standard errors of
/// the orientation means and A's standard error is the samples bootstrap (the covariance
/// treats σ as exact and is optimistic with ≲ 10 samples per point, `fit::Data::from_samples`),
/// inflated by √(χ²/dof) when that exceeds 1: Eq. 1.11 is an approximation and the misfit,
/// not the orientation noise, then sets how well A is known. When a point has a single
/// orientation (quick fidelity at 40 d0) there is no σ for it and no samples bootstrap; the
/// fit is unweighted and its covariance is scaled by the residual variance, which is again
/// the misfit.
fn prefactor_fit(p: &Plan, main: &[&RunResult], out: &mut Outcome) {
    let mut v = Vec::new();
    let mut samples = Vec::new();
    for (r, speeds, _) in &p.sizes {
        for &vi in speeds {
            let s: Vec<f64> = main
                .iter()
                .filter(|x| x.spec.coord("R_over_d0") == *r && x.spec.coord("v") == vi)
                .filter_map(|x| x.get("t_contact"))
                .filter(|t| t.is_finite())
                .collect();
            if !s.is_empty() {
                v.push(vi);
                samples.push(s);
            }
        }
    }
    let mean: Vec<f64> = samples.iter().map(|s| s.iter().sum::<f64>() / s.len() as f64).collect();
    let fitted = if samples.iter().all(|s| s.len() >= 2) {
        weighted_prefactor(&v, &samples)
    } else {
        contact_time_prefactor(&v, &mean, None, 1.0, 1.0, None).map(|f| {
            let se = f.params[0].stderr;
            let why = "unweighted (a point has a single orientation): stderr from the residual scatter";
            (f, se, why.to_string())
        })
    };
    let (f, stderr, how) = match fitted {
        Ok(x) => x,
        Err(e) => {
            out.notes.push(format!("prefactor fit failed: {e}"));
            return;
        }
    };
    let a = f.params[0].value;
    out.fits.insert("prefactor".into(), FitParam { value: a, stderr });
    let model = contact_time_model(1.0, 1.0);
    let rel2: f64 = v.iter().zip(&mean).map(|(x, t)| ((model.eval(x, &[a]) - t) / t).powi(2)).sum();
    out.values.insert("fit_rms_residual".into(), (rel2 / v.len() as f64).sqrt());
    let worst = v
        .iter()
        .zip(&mean)
        .map(|(x, t)| (*x, (t - model.eval(x, &[a])) / model.eval(x, &[a])))
        .max_by(|x, y| x.1.abs().total_cmp(&y.1.abs()));
    let goodness = match (f.weighted, f.reduced_chi2) {
        (true, Some(c)) => {
            format!("chi2/dof = {c:.3}{}", f.p_value.map_or(String::new(), |p| format!(", p = {p:.2e}")))
        }
        (false, Some(c)) => format!("residual sd √(RSS/dof) = {:.4} R/c", c.sqrt()),
        (_, None) => "dof = 0".to_string(),
    };
    out.notes.push(format!(
        "Eq. 1.11 prefactor A = {a:.4} ± {stderr:.4} over {} (R, v) points, {how}; {goodness}.",
        v.len()
    ));
    if let Some((x, d)) = worst {
        out.notes.push(format!("Largest relative residual: {:+.1} % at v = {x} c.", 100.0 * d));
    }
    // Diagnostic, not a reference quantity: a term B/v (a contact-time excess from a wall
    // layer of fixed thickness ~B/2 crossed at speed v, which Eq. 1.11 does not have).
    let layer = crate::fit::Model::new(&["A", "B"], |x: &f64, q: &[f64]| {
        contact_time_model(1.0, 1.0).eval(x, &[q[0]]) + q[1] / x
    });
    if let Ok(fl) = fit(&layer, &Data::new(v.clone(), mean.clone()), &[a, 0.0]) {
        let (al, bl) = (fl.params[0].value, fl.params[1].value);
        let rel2: f64 = v.iter().zip(&mean).map(|(x, t)| ((layer.eval(x, &[al, bl]) - t) / t).powi(2)).sum();
        let rms = (rel2 / v.len() as f64).sqrt();
        out.values.insert("fit_rms_residual_with_layer".into(), rms);
        out.notes.push(format!(
            "Diagnostic: t_f = A·Eq. 1.11 + B/v gives A = {al:.4} ± {:.4}, B = {bl:.4} ± {:.4} R, rms residual {:.1} %.",
            fl.params[0].stderr,
            fl.params[1].stderr,
            100.0 * rms
        ));
    }
    // Eq. 1.11 written with c* = √(E*/ρ) (its own text) instead of c = √(E/ρ): the same
    // fit with the sound speed c* = c/√(1 − ν²) in units of c.
    let c_star = 1.0 / (1.0 - NU_TRIANGULAR * NU_TRIANGULAR).sqrt();
    if let Ok(fs) = contact_time_prefactor(&v, &mean, None, 1.0, c_star, None) {
        out.values.insert("prefactor_c_star".into(), fs.params[0].value);
        out.notes.push(format!(
            "With c* = √(E*/ρ) = {c_star:.4} c in Eq. 1.11 (discrepancy eq1_11_sound_speed) the prefactor is {:.4}.",
            fs.params[0].value
        ));
    }
    let (lo, hi) = v.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &x| (lo.min(x), hi.max(x)));
    let xs: Vec<f64> = (0..=40).map(|i| lo * (hi / lo).powf(f64::from(i) / 40.0)).collect();
    for (name, amp) in [(format!("Eq. 1.11 × {a:.3} (fit)"), a), ("Eq. 1.11 (A = 1)".to_string(), 1.0)] {
        let y = xs.iter().map(|x| model.eval(x, &[amp])).collect();
        out.curves.push(Curve::line(name, xs.clone(), y));
    }
}

/// Weighted fit with σ = standard errors of the orientation means; stderr from the samples
/// bootstrap, times max(1, √(χ²/dof)).
fn weighted_prefactor(v: &[f64], samples: &[Vec<f64>]) -> Result<(Fit, f64, String), FitError> {
    let data = Data::from_samples(v.to_vec(), samples.to_vec());
    let model = contact_time_model(1.0, 1.0);
    let start = contact_time_start(v, &data.y, 1.0, 1.0)?;
    let f = fit(&model, &data, &[start])?;
    let opts = BootstrapOptions { replicas: REPLICAS, resample: Resample::Samples, ..Default::default() };
    let b = bootstrap(&model, &data, &f.values(), &opts)?;
    let birge = f.reduced_chi2.map_or(1.0, |c| c.sqrt().max(1.0));
    let how = format!(
        "weighted by the standard errors of the orientation means; stderr = samples bootstrap ({REPLICAS} replicas, \
         {:.4}) × max(1, √(chi2/dof)) = × {birge:.3} (covariance stderr {:.4})",
        b.stderr[0], f.params[0].stderr
    );
    let se = b.stderr[0] * birge;
    Ok((f, se, how))
}
