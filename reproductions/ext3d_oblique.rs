//! # ext3d_oblique — the oblique impact in three dimensions: β against cot γ (Ch. 4 in 3D)
//!
//! **Claim.** Ch. 4.3's 2D result, "β0 is 0.56 and μ0 is 0.18 which are close to the values
//! observed in experiments of three dimensional impacts", held against the model those
//! experiments ask for: a rough random lattice *sphere* on a rough elastic *slab*. Ch. 6: "When
//! we extend our model to three-dimensional model, the results may completely differ because
//! elastic wave after collision will propagate in three-dimensional directions". The entries
//! take the 2D numbers and bands of fig4_06 and fig4_07 as the reference, so a deviation
//! measures the difference the text anticipates.
//!
//! **Scene** (`harness::jobs::SphereObliqueJob`; units R = 1, ρ = 1, E_sphere = 1, speeds in
//! c = √(E/ρ)). The 3D reading of Ch. 4.1, written before the runs:
//! * sphere: the random ball of [`N_SPHERE`] points (quick: [`N_SPHERE_QUICK`]) (`lattice::random_ball`, default options:
//!   the Fibonacci shell carries 52 % of the points, so I/MR² ≈ 0.35 and the inertia factor
//!   k = 1 + MR²/I ≈ 2.86, measured per sphere), linear springs at their built lengths (Eq 1.13;
//!   Ch. 4.1's k_b = 10⁻³ is a 10⁻³ correction at these strains and is left out as in
//!   ext3d_normal);
//! * slab: `lattice::random_slab`, the sphere's point density (191 points per R³), its E ten
//!   times the sphere's ("k_a = 1.0 × 10 mc²/R² … for the wall": the 2D network's E ∝ k_a at
//!   any spacing, so the ratio of moduli is the ratio of k_a), its four vertical faces fixed
//!   ("fixed boundary condition for both side ends of the wall"); size at full 8R × 2R × 4R
//!   (the 2D wall's 8R × 2R, 4R across: the sphere's diameter and a radius each side); at
//!   quick 4R × 1R × 3R, with tan γ ≤ 2 so the slide stays on it;
//! * roughness δ = [`DELTA`] = 3·10⁻² R on the sphere's surface points and the slab's top
//!   points (Ch. 4's value, in R as the text gives it; it is 0.17 of the sphere's mean spacing
//!   0.174 R, against 0.68 of the 1600-point 2D disk's: the 3D surface is smoother in units of
//!   its spacing), drawn as `lattice::roughen3` documents;
//! * Eq 1.15 against the nearest slab triangle (`forces::facets`), a0 = 300/R, V0 = a0 m/2;
//! * v_n = 0.1 c as Ch. 4, tan γ on Ch. 4's grid (`shared::ch4::tans`, full; quick a subset);
//!   the sphere starts l_th + a quarter l_th above the slab's highest point, behind the slab's
//!   centre by v_t (t_start + t_c/2) with the contact's start and length measured at v_n = 0.1c
//!   ([`T_START`], [`T_CONTACT`]), so the sliding contact is centred on the slab;
//! * velocity Verlet at Δt = [`DT`] R/c (energy error 4·10⁻⁵ at tan γ = 1, examples/sphere_oblique as of b1a63a15;
//!   ≤ 2.8·10⁻⁴ over the full runs, and Δt/2 moves β by 0.0035).
//!
//! **Reduction.** As fig4_06 and fig4_07 (`shared::ch4`'s estimators): the per-angle mean of
//! β = −v_t^(c)'/v_t^(c) (contact point at −Rŷ, ω = I⁻¹L); e_plateau = mean e on
//! 2.5 ≤ cot γ ≤ 6; Walton's Eq 4.3 fitted for μ0, β0 with that e and the spheres' mean k;
//! μ0 from the sliding-branch slope; β0_plateau = mean β at cot γ ≥ 2.5; Maw's 3D form
//! (`theory::maw` with η from Eq B.5 at the network's ν, β_x = k, β_z = 1, μ = μ0 by Eq 4.7,
//! e = e_plateau) compared over its gross-slip regime. The bootstrap resamples the sample
//! (one sphere, slab and roughness per sample) jointly across the angles.
//!
//! **Fidelities.** quick: tan γ = 0.2, 0.5, 1, 2 × 3 samples (+ a half-step run), a
//! 500-point sphere on the 4R × 1R × 3R slab at its density (1 432 points): ≈ 1.7 s an impact
//! (three samples: with two, the bootstrap's resamples of one sample twice leave the per-angle
//! standard errors 0 and the slope fit undefined). full: the 800-point sphere, the 14 angles ×
//! [`FULL_SAMPLES`] samples on the 8R × 2R × 4R slab (12 223 points): 141 runs, 2 640 s of CPU
//! (≈ 11.5 s an impact).
//!
//! **Result (2026-12-25, `restitution run ext3d_oblique --full`).** β rises from −0.850 ± 0.010
//! at cot γ = 1/6 to −0.37 … −0.50 at cot γ ≥ 2.5 and never turns positive: Walton's β0 =
//! −0.77 ± 0.16, the plateau −0.43 ± 0.18, the sliding-branch μ0 = 0.071 ± 0.014, against the 2D
//! 0.56 and 0.18 (declared deviations, reference data); e = 0.88–0.90. 9 of the 141 impacts
//! stop with a sphere point through a slab top triangle that had turned over (a surface
//! sliver; declared under `failed_runs`).
//!
//! **Reference data:** `reference-data/ext3d_oblique.json`.

use std::collections::BTreeMap;

use super::shared::ch4::{contact_margin, slope_mu0, tans, E_RANGE};
use crate::harness::bootstrap::noise_corrected;
use crate::harness::jobs::SphereObliqueJob;
use crate::harness::{
    Curve, Fidelity, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::integrate::Method;
use crate::theory::maw::{eta_eq_b5, MawParams, MawRegime};

/// Sphere points at full fidelity (quick: [`N_SPHERE_QUICK`]).
pub const N_SPHERE: usize = 800;
/// Sphere points at quick fidelity.
pub const N_SPHERE_QUICK: usize = 500;
/// Roughness δ, R.
pub const DELTA: f64 = 0.03;
/// Normal speed, c (Ch. 4).
pub const V_N: f64 = 0.1;
/// a0 of Eq 1.15, 1/R (Ch. 4.1).
pub const A0: f64 = 300.0;
/// E_slab / E_sphere (Ch. 4.1's k_a ratio).
pub const SLAB_RATIO: f64 = 10.0;
/// Step, R/c.
pub const DT: f64 = 2e-3;
/// Start of the contact force after the run starts, R/c (examples/sphere_oblique as of b1a63a15, at v_n =
/// 0.1c, tan γ = 0.2 and 1: 3.0–3.3).
pub const T_START: f64 = 3.2;
/// Contact time at v_n = 0.1c, R/c (the same runs: 10.2–10.7).
pub const T_CONTACT: f64 = 10.5;
/// Samples at full fidelity.
pub const FULL_SAMPLES: usize = 10;
/// A run fails beyond this relative energy error (the reference band is tighter).
const ENERGY_BOUND: f64 = 1e-2;
/// Give up at this time, R/c.
const T_MAX: f64 = 100.0;
/// Points per R³ of a sphere of `n` points (n over the unit ball's volume).
fn density(n: usize) -> f64 {
    n as f64 / (4.0 * std::f64::consts::PI / 3.0)
}

/// The case.
pub struct Case;

struct Plan {
    n: usize,
    tans: Vec<f64>,
    samples: usize,
    slab: [f64; 3],
}

fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => {
            Plan { n: N_SPHERE_QUICK, tans: vec![0.2, 0.5, 1.0, 2.0], samples: 3, slab: [4.0, 1.0, 3.0] }
        }
        Fidelity::Full => {
            Plan { n: N_SPHERE, tans: tans(Fidelity::Full), samples: FULL_SAMPLES, slab: [8.0, 2.0, 4.0] }
        }
    }
}

fn run(p: &Plan, tan: f64, sample: usize, dt: f64, label: String) -> RunSpec {
    let [wx, h, wz] = p.slab;
    let x_start = -V_N * tan * (T_START + 0.5 * T_CONTACT);
    let job = SphereObliqueJob {
        n: p.n,
        seed: sample as u64,
        delta: DELTA,
        slab_n: (density(p.n) * wx * h * wz).round() as usize,
        slab_size: p.slab,
        slab_modulus_ratio: SLAB_RATIO,
        v_n: V_N,
        tan_gamma: tan,
        a0: A0,
        x_start,
        method: Method::VelocityVerlet,
        dt,
        energy_bound: ENERGY_BOUND,
        t_max: T_MAX,
    };
    let coords = BTreeMap::from([
        ("tan".into(), tan),
        ("cot".into(), 1.0 / tan),
        ("sample".into(), sample as f64),
        ("x0".into(), x_start),
        ("dt".into(), dt),
    ]);
    RunSpec { label, coords, job: Job::SphereOblique(job) }
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "ext3d_oblique"
    }

    fn title(&self) -> &'static str {
        "Oblique impact of a rough random lattice sphere on a rough elastic slab: β against cot γ, with Walton and Maw"
    }

    fn claim(&self) -> &'static str {
        "In 3D, β(cot γ) of a rough random sphere on a rough elastic slab follows Walton's Eq. 4.3 with the 2D β0 = 0.56 and μ0 = 0.18, and Maw's theory with the scene's parameters in the gross-slip regime."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let p = plan(cfg);
        let mut runs = Vec::new();
        for &t in &p.tans {
            for s in 0..p.samples {
                runs.push(run(&p, t, s, DT, format!("t{t}_s{s}")));
            }
        }
        runs.push(run(&p, 1.0, 0, DT / 2.0, "dtcheck_t1_s0".into()));
        runs
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let p = plan(cfg);
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "cot γ".into(),
                y_label: "β".into(),
                series: vec!["beta".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let (main, check): (Vec<&RunResult>, Vec<&RunResult>) =
            runs.iter().partition(|r| !r.spec.label.starts_with("dtcheck_"));
        let samples = |k: &str| -> Vec<(f64, f64)> {
            main.iter().filter_map(|r| r.get(k).map(|y| (r.spec.coord("cot"), y))).collect()
        };
        let beta = Series::from_samples("beta", "β", &samples("beta"));
        out.series.push(beta.clone());
        out.series.push(Series::from_samples("e", "e", &samples("e")));
        out.series.push(Series::from_samples(
            "internal",
            "sphere's internal energy fraction",
            &samples("internal_fraction"),
        ));
        out.series.push(Series::from_samples("slab", "slab's energy fraction", &samples("slab_fraction")));

        let worst = runs.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
        out.values.insert("energy_error".into(), worst);
        if let Some(margin) = contact_margin(runs, 0.5 * p.slab[0]) {
            out.values.insert("contact_margin".into(), margin);
        }
        // Step convergence on one run.
        let same = main.iter().find(|r| r.spec.coord("tan") == 1.0 && r.spec.coord("sample") == 0.0);
        if let (Some(a), Some(c)) = (same.and_then(|r| r.get("beta")), check.first().and_then(|r| r.get("beta"))) {
            out.values.insert("dt_sensitivity_beta".into(), (a - c).abs());
        }
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let plateau_e: Vec<f64> =
            samples("e").into_iter().filter(|(c, _)| *c >= E_RANGE.0 && *c <= E_RANGE.1).map(|x| x.1).collect();
        let far_beta: Vec<f64> =
            samples("beta").into_iter().filter(|(c, _)| *c >= E_RANGE.0 - 1e-9).map(|x| x.1).collect();
        let ks: Vec<f64> = main.iter().filter_map(|r| r.get("inertia_factor")).collect();
        let nus: Vec<f64> = main.iter().filter_map(|r| r.get("unit_nu")).collect();
        if let Some(b) = mean(&far_beta) {
            out.values.insert("beta0_plateau".into(), b);
        }
        let (Some(e), Some(k), Some(nu)) = (mean(&plateau_e), mean(&ks), mean(&nus)) else {
            out.notes.push("no run at 2.5 ≤ cot γ ≤ 6, or no inertia factor: no fit".into());
            return Ok(out);
        };
        for (name, v) in [("e_plateau", e), ("inertia_factor", k), ("nu", nu)] {
            out.values.insert(name.into(), v);
        }
        // Walton's Eq 4.3.
        let (cot, (b, se)): (Vec<f64>, (Vec<f64>, Vec<f64>)) =
            beta.points.iter().map(|q| (q.x, (q.mean, q.se.unwrap_or(f64::NAN)))).unzip();
        let sigma = se.iter().all(|s| s.is_finite() && *s > 0.0).then_some(se.as_slice());
        match crate::fit::theory_fits::walton(&cot, &b, sigma, &vec![e; cot.len()], Some(k), None) {
            Ok(f) => {
                for q in &f.params {
                    out.fits.insert(q.name.clone(), crate::harness::FitParam { value: q.value, stderr: q.stderr });
                }
                let (mu0, beta0) = (f.params[0].value, f.params[1].value);
                let xs: Vec<f64> = (1..=60).map(|i| f64::from(i) * 0.1).collect();
                let ys: Vec<f64> = xs
                    .iter()
                    .map(|&c| crate::theory::walton::beta_eq4_3(c, e, mu0, beta0, k).map_or(f64::NAN, |b| b.0))
                    .collect();
                out.curves.push(Curve::line(
                    format!("Walton Eq. 4.3 (μ0 = {mu0:.3}, β0 = {beta0:.3}, e = {e:.3}, k = {k:.2})"),
                    xs,
                    ys,
                ));
            }
            Err(err) => out.notes.push(format!("Walton fit failed: {err}")),
        }
        // The dissertation's 2D curve beside it (e = 0.8, μ0 = 0.18, β0 = 0.56, k = 3).
        let xs: Vec<f64> = (1..=60).map(|i| f64::from(i) * 0.1).collect();
        let ys: Vec<f64> = xs
            .iter()
            .map(|&c| crate::theory::walton::beta_eq4_3(c, 0.8, 0.18, 0.56, 3.0).map_or(f64::NAN, |b| b.0))
            .collect();
        out.curves.push(Curve::line("2D (Ch. 4.3): Eq. 4.3 with e = 0.8, μ0 = 0.18, β0 = 0.56", xs.clone(), ys));
        // μ0 from the sliding branch, and Maw's theory in 3D with the scene's parameters.
        let Some((mu0, mu0_se)) = slope_mu0(&beta, e, k) else {
            out.notes.push("too few angles at cot γ ≤ 2 for the sliding-branch slope".into());
            return Ok(out);
        };
        out.values.insert("mu0_slope".into(), mu0);
        out.notes.push(format!("sliding-branch μ0 = {mu0:.4} ± {mu0_se:.4} (the slope fit's own se)"));
        let eta = match eta_eq_b5(nu) {
            Ok(eta) => eta,
            Err(err) => {
                out.notes.push(format!("η of Eq. B.5 at ν = {nu}: {err}"));
                return Ok(out);
            }
        };
        out.values.insert("eta".into(), eta);
        // MawParams::new checks μ > 0 and e; a rejected set is noted below, not clamped.
        match MawParams::new(mu0, e, eta, k, 1.0) {
            Ok(maw) => {
                let (mut sum, mut n, mut se) = (0.0, 0usize, vec![]);
                for q in &beta.points {
                    let Ok(m) = maw.beta(q.x) else { continue };
                    if m.regime == MawRegime::GrossSlip {
                        sum += (q.mean - m.beta).powi(2);
                        se.extend(q.se);
                        n += 1;
                    }
                }
                if n > 0 {
                    out.values.insert("maw3d_rms_gross_slip".into(), noise_corrected((sum / n as f64).sqrt(), &se));
                    out.values.insert("maw3d_gross_slip_angles".into(), n as f64);
                } else {
                    out.notes.push("no angle in Maw's gross-slip regime".into());
                }
                let ys: Vec<f64> = xs.iter().map(|&c| maw.beta(c).map_or(f64::NAN, |m| m.beta)).collect();
                out.curves.push(Curve::line(
                    format!("Maw 3D (μ = {mu0:.3}, e = {e:.3}, η = {eta:.3}, β_x = {k:.2}, β_z = 1)"),
                    xs,
                    ys,
                ));
            }
            Err(err) => out.notes.push(format!("Maw's parameters rejected: {err}")),
        }
        Ok(out)
    }
}
