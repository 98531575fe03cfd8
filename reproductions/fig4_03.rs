//! # Fig. 4.3 — Young's modulus and Poisson's ratio of the random lattice (Ch. 4.1)
//!
//! **Claim.** Stretching a band of random lattice of 348 points by F = 2.0–3.0·10² m c²/R
//! and reading the strains "when the vibration stops" gives, over 10 samples,
//! ν = (7.50 ± 0.11)·10⁻² and E = (9.54 ± 0.231)·10³ m c²/R² (also quoted in Ch. 5.1).
//!
//! **Simulated.** A band of 348 uniform random points (`lattice::random_band`: populated
//! straight sides, Delaunay), 1.653 R × 0.413 R — the 1600-point disk's density, aspect
//! 4:1 (Fig. 4.3 is a picture; the text gives no size) — with the disk's springs of Eq. 1.14,
//! ka = 1, kb = 10⁻³ in bond-length units (k = ka m c²/ℓ², the crate's reading, `src/lib.rs`).
//! The left end column is held in x only, the right one pulled in x; the strains are the
//! least-squares slopes of the displacements over the middle third (`statics::band`).
//! Each equilibrium is solved by Newton's method with sparse Cholesky (`statics`); the
//! dissertation's damped relaxation ("we add the viscous term in Eq.(1.14)") is run on the
//! last load of some samples to show both give the same strains and what Newton saves.
//! E is the slope of σ = F/W against ε_xx through the origin over the loads, ν the mean of
//! −ε_yy/ε_xx; both are then averaged over samples (mean, sd, se).
//!
//! **Loads.** With k per bond length, F = 300 m c²/R stretches our band by ≈ 135 % (it
//! would be a different, non-linear test, see `examples/band_protocols.rs`), so the
//! dissertation's numbers 200..300 are kept as F = (200..300)·10⁻⁵ k W: strains 2–3·10⁻³,
//! linear response, the same ratio of the largest to the smallest load.
//!
//! **Fidelities.** quick: 4 samples × loads 200, 300, damped relaxation of sample 0 at 300
//! (a few seconds). full: 10 samples × loads 200, 225, 250, 275, 300, damped relaxation of
//! every sample at 300.
//!
//! **Reference data:** `reference-data/fig4_03.json`.

use crate::harness::jobs::BandStretch;
use crate::harness::Series;
use crate::harness::{
    Fidelity, HarnessError, Job, Outcome, PlotSpec, Point, Reproduction, RunConfig, RunResult, RunSpec,
};
use crate::statics::band::Protocol;
use std::collections::BTreeMap;

/// Points in the band (Ch. 4.1).
const POINTS: usize = 348;
/// Number density of the 1600-point disk of radius R, 1/R².
const DISK_DENSITY: f64 = 1600.0 / std::f64::consts::PI;
/// Length over width.
const ASPECT: f64 = 4.0;

/// The case.
pub struct Case;

struct Plan {
    samples: u64,
    loads: Vec<f64>,
    damped_samples: u64,
}

fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => Plan { samples: cfg.samples_or(4) as u64, loads: vec![200.0, 300.0], damped_samples: 1 },
        Fidelity::Full => {
            let samples = cfg.samples_or(10) as u64;
            Plan { samples, loads: vec![200.0, 225.0, 250.0, 275.0, 300.0], damped_samples: samples }
        }
    }
}

fn dims() -> (f64, f64) {
    let area = POINTS as f64 / DISK_DENSITY;
    ((area * ASPECT).sqrt(), (area / ASPECT).sqrt())
}

/// Mean, sd, se of `v` as a series point at `x`.
fn point(x: f64, v: &[f64]) -> Option<Point> {
    Point::reduce(x, v)
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig4_03"
    }

    fn title(&self) -> &'static str {
        "Young's modulus and Poisson's ratio of a random-lattice band"
    }

    fn claim(&self) -> &'static str {
        "Stretching a 348-point random-lattice band gives ν = (7.50 ± 0.11)·10⁻² and E = (9.54 ± 0.231)·10³ m c²/R²."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let p = plan(cfg);
        let (length, width) = dims();
        (0..p.samples)
            .map(|s| {
                // Lattice seed: the base seed's block of 1000, one per sample.
                let seed = super::shared::lattice_seed(cfg, s);
                let job = Job::BandStretch(BandStretch {
                    n: POINTS,
                    length,
                    width,
                    seed,
                    ka: 1.0,
                    kb: 1e-3,
                    loads: p.loads.clone(),
                    protocol: Protocol::default(),
                    damped: s < p.damped_samples,
                });
                RunSpec { label: format!("band_s{s}"), coords: BTreeMap::from([("sample".into(), s as f64)]), job }
            })
            .collect()
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let p = plan(cfg);
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let ok: Vec<&RunResult> = runs.iter().filter(|r| r.result.is_ok()).collect();
        if ok.is_empty() {
            return Err(fail("every band run failed".into()));
        }
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "load F (10⁻⁵ k W; the dissertation's 200..300 m c²/R)".into(),
                y_label: "E / k and ν".into(),
                log_x: false,
                series: vec!["E/k per load".into(), "nu per load".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let all = |name: &str| -> Vec<f64> { ok.iter().filter_map(|r| r.get(name)).collect() };
        // Per load: E (m c²/R²), E/k and ν over samples.
        let mut e_pts = vec![];
        let mut ek_pts = vec![];
        let mut nu_pts = vec![];
        for (i, &load) in p.loads.iter().enumerate() {
            let e = all(&format!("young_{i}"));
            let ek: Vec<f64> = ok.iter().filter_map(|r| Some(r.get(&format!("young_{i}"))? / r.get("k")?)).collect();
            e_pts.extend(point(load, &e));
            ek_pts.extend(point(load, &ek));
            nu_pts.extend(point(load, &all(&format!("poisson_{i}"))));
        }
        // The dissertation's ν (from reference-data, not typed here) as a line over the loads;
        // its E has no E/k to draw.
        let reference =
            crate::harness::reference::ReferenceData::load(&crate::harness::reference::default_dir(), self.id());
        if let Some(nu) = reference.ok().and_then(|r| r.entries.get("poisson").and_then(|e| e.value)) {
            let lo = p.loads.iter().copied().fold(f64::MAX, f64::min);
            let hi = p.loads.iter().copied().fold(f64::MIN, f64::max);
            out.curves.push(crate::harness::Curve::line(format!("dissertation ν = {nu}"), vec![lo, hi], vec![nu, nu]));
        }
        let series = |name: &str, q: &str, points| Series { name: name.into(), quantity: q.into(), points };
        out.series.push(series("E per load", "E (m c²/R²)", e_pts));
        out.series.push(series("E/k per load", "E/k", ek_pts));
        out.series.push(series("nu per load", "ν", nu_pts));
        // Per sample (x = sample index): the sample's E and ν from all its loads.
        let per_sample = |name: &str| -> Vec<Point> {
            ok.iter().filter_map(|r| point(r.spec.coord("sample"), &[r.get(name)?])).collect()
        };
        out.series.push(series("E per sample", "E (m c²/R²)", per_sample("young")));
        out.series.push(series("nu per sample", "ν", per_sample("poisson")));
        // Over samples.
        for (name, obs) in [("young", "young"), ("poisson", "poisson"), ("young_over_k", "young_over_k")] {
            let pt = point(0.0, &all(obs)).ok_or_else(|| fail(format!("no `{obs}`")))?;
            out.values.insert(name.into(), pt.mean);
            out.values.insert(format!("{name}_sd"), pt.sd.unwrap_or(f64::NAN));
            out.values.insert(format!("{name}_se"), pt.se.unwrap_or(f64::NAN));
        }
        out.values.insert("k".into(), all("k").iter().sum::<f64>() / ok.len() as f64);
        out.values.insert("points".into(), all("points").iter().copied().fold(f64::NAN, f64::max));
        // Newton against damped dynamics, same band, same load.
        let damped: Vec<&&RunResult> = ok.iter().filter(|r| r.get("young_damped").is_some()).collect();
        let rel_e: Vec<Point> = damped
            .iter()
            .filter_map(|r| {
                point(r.spec.coord("sample"), &[(r.get("young_damped")? / r.get("young_newton_last")? - 1.0).abs()])
            })
            .collect();
        let abs_nu: Vec<Point> = damped
            .iter()
            .filter_map(|r| {
                point(r.spec.coord("sample"), &[(r.get("poisson_damped")? - r.get("poisson_newton_last")?).abs()])
            })
            .collect();
        out.series.push(series("damped vs Newton |dE/E|", "|E_damped/E_Newton − 1|", rel_e));
        out.series.push(series("damped vs Newton |dnu|", "|ν_damped − ν_Newton|", abs_nu));
        let sum = |name: &str| damped.iter().filter_map(|r| r.get(name)).sum::<f64>();
        if !damped.is_empty() {
            // Wall-clock ratio measured in the same runs (noisy on a shared machine; no band).
            out.values.insert("speedup_newton_over_damped".into(), sum("damped_s") / sum("newton_last_s"));
            out.values.insert("damped_steps".into(), sum("damped_steps") / damped.len() as f64);
            let last = p.loads.len() - 1;
            out.values.insert(
                "newton_iterations".into(),
                damped.iter().filter_map(|r| r.get(&format!("newton_iterations_{last}"))).sum::<f64>()
                    / damped.len() as f64,
            );
        }
        let failed = runs.len() - ok.len();
        if failed > 0 {
            out.notes.push(format!("{failed} of {} band runs failed; see the failures list", runs.len()));
        }
        let v = |k: &str| out.values.get(k).copied().unwrap_or(f64::NAN);
        out.notes.push(format!(
            "{} samples: E = {:.1} ± {:.1} m c²/R² (se; E/k = {:.3} ± {:.3}, k = {:.0} m c²/R²), ν = {:.4} ± {:.4}; the dissertation: E = 9540 ± 231, ν = 0.0750 ± 0.0011.",
            ok.len(), v("young"), v("young_se"), v("young_over_k"), v("young_over_k_se"), v("k"), v("poisson"), v("poisson_se")
        ));
        out.notes.push(format!(
            "Newton vs damped relaxation on {} band(s) at the largest load: same E and ν (series `damped vs Newton`); Newton took {:.0} iterations, the relaxation {:.0} velocity-Verlet steps; wall-clock ratio {:.0}× in this run (timing is noisy on a shared machine).",
            damped.len(), v("newton_iterations"), v("damped_steps"), v("speedup_newton_over_damped")
        ));
        out.notes.push(PROTOCOL_STUDY.into());
        Ok(out)
    }
}

/// What `examples/band_protocols.rs` found (10 samples each unless stated; E/k with k the
/// spring constant in force per length, mean ± se).
const PROTOCOL_STUDY: &str = "Why E and ν deviate (examples/band_protocols.rs, 10 samples each, mean ± se). \
Protocol, 348 points: x-only hold + middle-third slopes (this case) E/k = 1.119 ± 0.031, ν = 0.258 ± 0.010; \
x-only + overall length/width 1.143 ± 0.017, 0.246 ± 0.005; clamped ends + middle third 1.125 ± 0.030, 0.252 ± 0.010; \
clamped + overall 1.147 ± 0.017, 0.235 ± 0.004. Shape (x-only, middle third): aspect 1, 2, 8, 16 give ν = 0.272, 0.243, 0.258, 0.309 \
(± 0.01–0.04); clamped + overall at aspect 1, 2, 8: ν = 0.188, 0.213, 0.230 — gripping a short, wide band lowers the apparent ν \
the most, but not below 0.19. Size: 1392 and 5568 points give ν = 0.262 ± 0.005, 0.270 ± 0.003 and E/k = 1.148, 1.094 (the \
348-point E/k is ≈ 5–10 % high because σ = F/W uses W = y_max − y_min while the two side chains carry about half a row more; \
a triangular band checks this: ν = 0.3338 and E/k = 1.270 = 1.155 × 11/10 rows). Placement: jittered square grid (jitter 0.2, 0.5, 0.9) \
ν = 0.198, 0.245, 0.264, E/k = 1.32, 1.32, 1.22; raw Delaunay hull sides (no populated sides, all hull edges kept) give erratic \
E/k = 1.4 ± 6.6, ν = 1.7 ± 1.5 (sliver triangles on the free sides); with hull bonds > 2.5 s removed ν = 0.50 ± 0.10. \
No placement, edge filter, hold or gauge brings ν near 0.075: a central-force random network with equal k is near the \
Cauchy value 1/3 (affine) and non-affine relaxation moves it, with these boundaries, to 0.2–0.3. \
Units: E/k ≈ 1.1 under every protocol, so E = 9.54e3 m c²/R² needs k ≈ 8.5e3 m c²/R² in force per length: with ka = 1 \
absolute (k = 1) E ≈ 1.1; in bond-length units with the 1600-disk's ℓ = 0.053 R, k ≈ 350 and E ≈ 390; only a band whose own \
mean bond length is ℓ ≈ 0.011 R (about 25× the disk's density) would give 9.5e3, and that is not the disk's material. \
The dissertation's literal loads: F = 200, 300 m c²/R in bond-length units stretch our band by 95 %, 135 % (E/k = 1.45, 1.53, \
ν = 0.32, 0.33, non-linear); in absolute units by 220×, 300× (ν = 0.005, 0.003) — neither gives both numbers.";
