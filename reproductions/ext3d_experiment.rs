//! # ext3d_experiment — the 3D lattice sphere beside a measured oblique impact
//!
//! **Claim.** Ch. 2.3.2: "to compare the simulation with experiments, we have to simulate the
//! model in three dimensional situations"; Ch. 4.3 holds its 2D β0 and μ0 "close to the
//! values observed in experiments of three dimensional impacts[4, 5]" but prints none of
//! those values, and the seed has no reference list to name [4, 5]. This case puts the rough
//! random lattice sphere on a rough elastic slab beside the one stored public data set of an
//! oblique sphere impact on an elastic anvil: Kharaz, Gorham and Salman, Powder Technol.
//! 120, 281 (2001), 5-mm aluminium oxide spheres on a thick soda-lime glass anvil, which
//! Gorham and Kharaz (Powder Technol. 112, 193 (2000)) call a "fully elastic response".
//! Its points, digitised from the paper's figures, are read from `CurtinIDS/mfix`
//! `tests/dem/DEM05/AUTOTEST/POST_COEFF.dat` and `POST_OMEGA.dat` (the same points within 1 % in
//! `chaos-polymtl/lethe` `examples/dem/3d-oblique-wall-impact/oblique_wall_impact_postprocessing.py`):
//! [`KHARAZ_ET`], [`KHARAZ_OMEGA`].
//!
//! **Not compared.** Louge and Adams (Phys. Rev. E 65, 021303, 2002; the e > 1 of Ch. 5): no
//! stored source prints its sphere, plate, speeds or values (searched: the stored pages, docs,
//! code and issues for the paper, its PRE number and its set-up; Kuninaka and Hayakawa's
//! preprints quote only "COR increases as a linear function of the tangent of the incident
//! angle"), so nothing quantitative can be set beside it. The normal e(v) laws the
//! dissertation quotes (Kuwabara and Kono's 1 − e ∝ v^(1/5), Sondergaard's e ∝ v^(−1/4)) come
//! from viscous and plastic losses a lattice without dissipation does not have; ext3d_normal
//! holds the lattice's e(v) against its own vibration losses.
//!
//! **Scene** (`harness::jobs::SphereObliqueJob`, units R = ρ = 1 and the sphere network's E =
//! 1; the reading written in `reference-data/ext3d_experiment.json` before the runs):
//! * materials as the MFIX DEM05 benchmark of this experiment sets them up (`mfix.dat`:
//!   E = 380 GPa for the sphere, 70 GPa for the wall, ν = 0.23 and 0.25): the slab's E is
//!   [`SLAB_RATIO`] = 70/380 of the sphere's; ν is the random network's own, 0.217 for both
//!   (a central-spring network's ν is not a free parameter); equal densities (the benchmark's
//!   wall is rigid and no stored source gives the anvil's density);
//! * the experiment's eight impact angles ψ from the normal ([`KHARAZ_ET`]), at one speed |v|
//!   for all angles ("keeping a magnitude of 3.9 m/s", the Lethe benchmark of the experiment):
//!   v_n = |v| cos ψ, v_t = |v| sin ψ;
//! * the speed: the experiment's v/c is 4.0·10⁻⁴ (3.9 m/s over √(E/ρ) = 9.75 km/s with the
//!   benchmark's E and ρ = 4000 kg m⁻³), where Hertz gives a contact radius a ≈ 0.08 R — half
//!   the 800-point sphere's spacing 0.174 R, a contact the lattice cannot resolve. The run keeps
//!   the contact of ext3d_oblique instead (Hertz's indentation δ ∝ (v²/E*)^(2/5), so the same δ
//!   needs v ∝ √E*): |v| = [`speed`] = 0.1 c √((1 + 1/10)/(1 + 380/70)) = 0.0414 c (0.0965 of the
//!   slab's √(E_slab/ρ), Ch. 4's 0.1 of the softer body's sound speed). Tried first, at 0.1 c
//!   (pilot, 2026-12-25): δ ≈ 0.54 R in the softer slab, whose top triangles folded flat (two
//!   facets coplanar with opposite normals) and both pilot runs stopped as a penetration;
//! * the slab: `lattice::random_slab` at the sphere's density, its four vertical faces fixed and
//!   its bottom free, [`SLAB_FULL`] = 8R × 6R × 4R. The depth from a pilot at 20.08°, seed 0,
//!   h = 2, 4, 6, 8 R (one impact each, another x_start): e = 0.638, 0.832, 0.819, 0.820 and the
//!   slab's energy share 0.515, 0.278, 0.307, 0.305 — the 2R slab rings as a plate clamped at
//!   its sides, from 4R on the bottom no longer moves them; 6R leaves a margin. Its e_t (0.928,
//!   0.523, 0.709, 0.706) was read then as converging too, but the full runs show a
//!   per-impact scatter of e_t of 0.16 (standard deviation over the samples at 20.08°), so one
//!   impact per depth says nothing about e_t. The runs check h → 8R and w_z → 8R on one impact
//!   (entries `depth_sensitivity_et`, `width_sensitivity_et`), which the same scatter
//!   swamps (below);
//! * roughness δ = 3·10⁻² R on both surfaces, Eq 1.15 against the nearest slab triangle,
//!   a0 = 300/R, V0 = a0 m/2, linear springs, velocity Verlet at Δt = 2·10⁻³ R/c (quick:
//!   4·10⁻³, which moved e_t by 2·10⁻⁴ on the quick scene at 39.3°).
//!
//! **Reduction.** e_t = v_x'/v_x of the centre of mass, the experiment's "tangential
//! coefficient of restitution" (MFIX `usr3_des.f`: `RST_COEFF(2) = VEL_XZ(2)/INIT_VEL_T`), per
//! angle mean over the samples (the bootstrap resamples the sample jointly across the angles);
//! its noise-corrected rms against the experiment, the angle of its minimum, the mean normal
//! e = −v_y'/v_y. The spin is shown beside the experiment's as ω R/|v| (R = 2.5 mm,
//! |v| = 3.9 m/s for the experiment); it carries no entry of its own, because the angular
//! impulse about the centre is R times the tangential one, so ω R/|v| = (M R²/I)(1 − e_t) sin ψ
//! repeats e_t but for the inertia (the lattice's I/MR² ≈ 0.35 against a uniform sphere's 0.4).
//!
//! **Fidelities.** quick: a 400-point sphere on a 4R × 2R × 3R slab (2 292 points), 20.08° and
//! 49.55° × 2 samples, Δt = 4·10⁻³: ≈ 6 s an impact, a check of the pipeline (the depth is
//! not converged at 2R). full: the 800-point sphere on the 8R × 6R × 4R slab (36 669 points),
//! the eight angles × [`FULL_SAMPLES`] samples and three checks (Δt/2, h = 8R, w_z = 8R):
//! 5 182 s of CPU (≈ 120 s an impact, 50–200 s).
//!
//! **Result (2026-12-25, `restitution run ext3d_experiment --full`: 43 impacts, 5 182 s of
//! CPU, 4 failed).** Per-angle mean e_t, lattice against experiment: 9.63° 0.558 ± 0.162 vs
//! 0.673; 20.08° 0.609 ± 0.073 vs 0.596; 30.22° 0.701 ± 0.083 vs 0.688; 39.30° 0.726 ± 0.053 vs
//! 0.772; 49.55° 0.788 ± 0.049 vs 0.847; 59.84° 0.844 ± 0.049 vs 0.902 — from 9.6° on the
//! lattice follows the measured rise from the dip within 0.06, a little below it. At 2.03° and
//! 3.93° (0.49 ± 0.93, 0.54 ± 0.53) the tangential speed (≤ 0.0028 c) is below the kicks of
//! the rough surfaces and single impacts give e_t from −1.5 to 2.3, so the judged rms over all
//! eight angles (0 ± 0.18) and the angle of the minimum (2.03° ± 7.9°) are inconclusive. Here,
//! unlike ext3d_oblique's ten-times-stiffer slab, the contact point rolls back at small angles
//! (β from +0.63 at 9.6° to −0.49 at 60°). The spin ω R/|v| is 0.20–0.37 against the
//! experiment's 0.17–0.39 (11°–60°, from ω × 2.5 mm / 3.9 m/s). e = 0.815 ± 0.014 against the
//! experiment's ≈ 1: the slab keeps 18–33 % of the energy (deviation, reference data).
//!
//! **Reference data:** `reference-data/ext3d_experiment.json`.

use std::collections::BTreeMap;

use super::shared::ch4::contact_margin;
use crate::harness::bootstrap::noise_corrected;
use crate::harness::jobs::SphereObliqueJob;
use crate::harness::{
    Curve, Fidelity, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::integrate::Method;

/// Kharaz et al. 2001, tangential coefficient of restitution of the centre of mass against
/// the impact angle from the normal (degrees): `CurtinIDS/mfix`
/// `tests/dem/DEM05/AUTOTEST/POST_COEFF.dat` (commit aa5da900), column "Experiment".
pub const KHARAZ_ET: [(f64, f64); 8] = [
    (2.0275, 0.7938),
    (3.9282, 0.7450),
    (9.6304, 0.6728),
    (20.0845, 0.5964),
    (30.2218, 0.6883),
    (39.3031, 0.7719),
    (49.5459, 0.8469),
    (59.8416, 0.9019),
];

/// Kharaz et al. 2001, the sphere's angular velocity after the impact (rad/s) against the
/// impact angle (degrees): `CurtinIDS/mfix` `tests/dem/DEM05/AUTOTEST/POST_OMEGA.dat`.
pub const KHARAZ_OMEGA: [(f64, f64); 7] = [
    (6.0025, 135.5703),
    (10.9840, 264.5493),
    (21.1931, 577.0096),
    (31.0947, 612.6481),
    (39.0283, 595.4843),
    (50.2214, 452.9444),
    (60.2460, 381.3185),
];

/// The experiment's sphere radius, m (5-mm spheres: Kharaz et al. 2001, abstract).
pub const KHARAZ_RADIUS_M: f64 = 2.5e-3;
/// The experiment's impact speed, m/s, as the benchmarks of the experiment set it up
/// (MFIX DEM05, Lethe's "3d-oblique-wall-impact": "keeping a magnitude of 3.9 m/s").
pub const KHARAZ_SPEED_M_S: f64 = 3.9;

/// E_slab / E_sphere: the benchmark's 70 GPa (soda-lime glass) over 380 GPa (aluminium oxide).
pub const SLAB_RATIO: f64 = 70.0 / 380.0;
/// ext3d_oblique's slab-to-sphere modulus ratio and speed, whose contact size the run keeps.
const OBLIQUE_RATIO: f64 = 10.0;
const OBLIQUE_SPEED: f64 = 0.1;

/// The impact speed |v|, c: the speed at which Hertz's indentation δ ∝ (v²/E*)^(2/5) equals
/// ext3d_oblique's at 0.1 c on its ten-times-stiffer slab. With the same ν on both sides
/// 1/E* ∝ 1/E_sphere + 1/E_slab, so v = 0.1 √((1 + 1/10)/(1 + 1/[`SLAB_RATIO`])) (module docs).
pub fn speed() -> f64 {
    OBLIQUE_SPEED * ((1.0 + 1.0 / OBLIQUE_RATIO) / (1.0 + 1.0 / SLAB_RATIO)).sqrt()
}

/// Sphere points at full fidelity.
pub const N_SPHERE: usize = 800;
/// Sphere points at quick fidelity.
pub const N_SPHERE_QUICK: usize = 400;
/// Slab size at full fidelity (wx, h, wz), R.
pub const SLAB_FULL: [f64; 3] = [8.0, 6.0, 4.0];
/// Slab size at quick fidelity, R.
pub const SLAB_QUICK: [f64; 3] = [4.0, 2.0, 3.0];
/// Roughness δ, R (Ch. 4 and 5).
pub const DELTA: f64 = 0.03;
/// a0 of Eq 1.15, 1/R.
pub const A0: f64 = 300.0;
/// Samples per angle at full fidelity.
pub const FULL_SAMPLES: usize = 5;
/// The angle of the size and step checks, degrees (the experiment's minimum of e_t).
pub const CHECK_ANGLE: f64 = 20.0845;
/// A run fails beyond this relative energy error (the reference band is tighter).
const ENERGY_BOUND: f64 = 1e-2;
/// Give up at this time, R/c.
const T_MAX: f64 = 200.0;

/// The case.
pub struct Case;

struct Plan {
    n: usize,
    angles: Vec<f64>,
    samples: usize,
    slab: [f64; 3],
    dt: f64,
    /// The sphere's start height over the slab's top along y, R (l_th + l_th/4 + the top's
    /// roughness: the pilot runs' t_start × v_n, 0.32 R at 800 points, 0.40 R at 400).
    gap: f64,
    /// Contact time, R/c (the pilot runs: 28.2–29.4 at 800 points, 30.4 at 400).
    t_contact: f64,
    checks: bool,
}

fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => Plan {
            n: N_SPHERE_QUICK,
            angles: vec![20.0845, 49.5459],
            samples: 2,
            slab: SLAB_QUICK,
            dt: 4e-3,
            gap: 0.40,
            t_contact: 30.4,
            checks: false,
        },
        Fidelity::Full => Plan {
            n: N_SPHERE,
            angles: KHARAZ_ET.iter().map(|p| p.0).collect(),
            samples: FULL_SAMPLES,
            slab: SLAB_FULL,
            dt: 2e-3,
            gap: 0.32,
            t_contact: 28.5,
            checks: true,
        },
    }
}

fn run(p: &Plan, angle: f64, sample: usize, dt: f64, slab: [f64; 3], label: String) -> RunSpec {
    let [wx, h, wz] = slab;
    let psi = angle.to_radians();
    let v_n = speed() * psi.cos();
    let tan = psi.tan();
    // Centre the contact on the slab: free flight over `gap`, then half the contact.
    let x_start = -(tan * p.gap + v_n * tan * 0.5 * p.t_contact);
    let density = p.n as f64 / (4.0 * std::f64::consts::PI / 3.0);
    let job = SphereObliqueJob {
        n: p.n,
        seed: sample as u64,
        delta: DELTA,
        slab_n: (density * wx * h * wz).round() as usize,
        slab_size: slab,
        slab_modulus_ratio: SLAB_RATIO,
        v_n,
        tan_gamma: tan,
        a0: A0,
        x_start,
        method: Method::VelocityVerlet,
        dt,
        energy_bound: ENERGY_BOUND,
        t_max: T_MAX,
    };
    let coords = BTreeMap::from([
        ("angle".into(), angle),
        ("tan".into(), tan),
        ("sample".into(), sample as f64),
        ("x0".into(), x_start),
        ("dt".into(), dt),
        ("h".into(), h),
        ("wz".into(), wz),
    ]);
    RunSpec { label, coords, job: Job::SphereOblique(job) }
}

/// The rms of (mean e_t − experiment) over the angles of `et` from `from_deg` on that the
/// experiment has ([`KHARAZ_ET`]): (noise-corrected, `bootstrap::noise_corrected`; raw; how
/// many angles), or `None` if none.
fn rms_against_kharaz(et: &Series, from_deg: f64) -> Option<(f64, f64, usize)> {
    let (mut sum, mut se, mut n) = (0.0, vec![], 0usize);
    for q in et.points.iter().filter(|q| q.x >= from_deg) {
        if let Some(&(_, y)) = KHARAZ_ET.iter().find(|(a, _)| (a - q.x).abs() < 1e-9) {
            sum += (q.mean - y).powi(2);
            se.extend(q.se);
            n += 1;
        }
    }
    let raw = (n > 0).then(|| (sum / n as f64).sqrt())?;
    Some((noise_corrected(raw, &se), raw, n))
}

/// e_t = v_x'/v_x of the centre of mass.
fn e_t(r: &RunResult) -> Option<f64> {
    Some(r.get("vx_after")? / r.get("vx_before")?)
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "ext3d_experiment"
    }

    fn title(&self) -> &'static str {
        "The 3D lattice sphere against a measured oblique impact: tangential restitution against angle (Kharaz, Gorham and Salman 2001)"
    }

    fn claim(&self) -> &'static str {
        "A rough random lattice sphere on a rough elastic slab, with the experiment's modulus ratio and impact angles, gives the measured tangential restitution e_t(ψ) of aluminium oxide spheres on glass (Kharaz et al. 2001), its minimum near 20°, and the experiment's fully elastic normal rebound."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let p = plan(cfg);
        let mut runs = Vec::new();
        for &a in &p.angles {
            for s in 0..p.samples {
                runs.push(run(&p, a, s, p.dt, p.slab, format!("a{a}_s{s}")));
            }
        }
        if p.checks {
            let [wx, h, wz] = p.slab;
            runs.push(run(&p, CHECK_ANGLE, 0, p.dt / 2.0, p.slab, "check_dt".into()));
            runs.push(run(&p, CHECK_ANGLE, 0, p.dt, [wx, h * 4.0 / 3.0, wz], "check_depth".into()));
            runs.push(run(&p, CHECK_ANGLE, 0, p.dt, [wx, h, 2.0 * wz], "check_width".into()));
        }
        runs
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let p = plan(cfg);
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "impact angle ψ from the normal (degrees)".into(),
                y_label: "e_t = v_x'/v_x".into(),
                series: vec!["e_t".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let (main, checks): (Vec<&RunResult>, Vec<&RunResult>) =
            runs.iter().partition(|r| !r.spec.label.starts_with("check_"));
        let samples = |f: &dyn Fn(&RunResult) -> Option<f64>| -> Vec<(f64, f64)> {
            main.iter().filter_map(|r| f(r).map(|y| (r.spec.coord("angle"), y))).collect()
        };
        let v = speed();
        let et = Series::from_samples("e_t", "e_t = v_x'/v_x (centre of mass)", &samples(&e_t));
        out.series.push(et.clone());
        out.series.push(Series::from_samples("e", "e = −v_y'/v_y", &samples(&|r| r.get("e"))));
        out.series.push(Series::from_samples("beta", "β (contact point, Eq. 1.2)", &samples(&|r| r.get("beta"))));
        out.series.push(Series::from_samples(
            "spin",
            "|ω_z| R/|v|",
            &samples(&|r| r.get("omega_z").map(|w| w.abs() / v)),
        ));
        out.series.push(Series::from_samples("slab", "slab's energy fraction", &samples(&|r| r.get("slab_fraction"))));
        out.series.push(Series::from_samples(
            "internal",
            "sphere's internal energy fraction",
            &samples(&|r| r.get("internal_fraction")),
        ));
        let (kx, ky): (Vec<f64>, Vec<f64>) = KHARAZ_ET.iter().copied().unzip();
        out.curves.push(Curve::dots("Kharaz et al. 2001 (Al₂O₃ on glass; MFIX DEM05 digitisation)", kx, ky));

        let worst = runs.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
        out.values.insert("energy_error".into(), worst);
        if let Some(margin) = contact_margin(runs, 0.5 * p.slab[0]) {
            out.values.insert("contact_margin".into(), margin);
        }
        let base = main
            .iter()
            .find(|r| r.spec.coord("angle") == CHECK_ANGLE && r.spec.coord("sample") == 0.0)
            .and_then(|r| e_t(r));
        for (label, name) in [
            ("check_dt", "dt_sensitivity_et"),
            ("check_depth", "depth_sensitivity_et"),
            ("check_width", "width_sensitivity_et"),
        ] {
            let other = checks.iter().find(|r| r.spec.label == label).and_then(|r| e_t(r));
            if let (Some(a), Some(b)) = (base, other) {
                out.values.insert(name.into(), (a - b).abs());
            }
        }
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let es: Vec<f64> = main.iter().filter_map(|r| r.get("e")).collect();
        if let Some(e) = mean(&es) {
            out.values.insert("e_n_mean".into(), e);
        }
        for (obs, name) in [
            ("slab_fraction", "slab_fraction_mean"),
            ("internal_fraction", "internal_fraction_mean"),
            ("inertia_factor", "inertia_factor"),
            ("unit_nu", "nu"),
        ] {
            let xs: Vec<f64> = main.iter().filter_map(|r| r.get(obs)).collect();
            if let Some(m) = mean(&xs) {
                out.values.insert(name.into(), m);
            }
        }
        // Against the experiment, at the angles both have.
        if let Some((v, _, n)) = rms_against_kharaz(&et, 0.0) {
            out.values.insert("et_rms_kharaz".into(), v);
            out.values.insert("et_angles_compared".into(), n as f64);
        }
        // Shown, not judged: the same rms without the two near-normal angles, a subset chosen
        // after the full runs showed their scatter (module docs, "Result").
        if let Some((v, raw, n)) = rms_against_kharaz(&et, 9.0) {
            out.values.insert("et_rms_kharaz_from_9deg".into(), v);
            out.notes.push(format!(
                "not judged (a subset chosen after the runs): the noise-corrected rms against the experiment over the {n} angles ≥ 9.6° is {v:.3} \
                 (raw {raw:.3}); at 2° and 4° the tangential speed is below the surfaces' kicks"
            ));
        }
        // A minimum among fewer than three angles is only the lower of two points (quick).
        let finite = || et.points.iter().filter(|q| q.mean.is_finite());
        if let Some(q) = finite().min_by(|a, b| a.mean.total_cmp(&b.mean)).filter(|_| finite().count() >= 3) {
            out.values.insert("et_min_angle".into(), q.x);
            out.values.insert("et_min".into(), q.mean);
        }
        // The spin beside the experiment's, ω R/|v| with its radius and speed (module docs).
        let spin: Vec<String> = KHARAZ_OMEGA
            .iter()
            .map(|(a, w)| format!("{a:.1}° {:.3}", w * KHARAZ_RADIUS_M / KHARAZ_SPEED_M_S))
            .collect();
        out.notes.push(format!(
            "the experiment's spin ω R/|v| (R = 2.5 mm, |v| = 3.9 m/s): {}; the lattice's is the series `spin` (|ω_z| R/|v|), \
             which is (M R²/I)(1 − e_t) sin ψ of the same runs",
            spin.join(", ")
        ));
        Ok(out)
    }
}
