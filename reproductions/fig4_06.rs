//! # Fig. 4.6 — tangential restitution β against cot γ, with Walton's model (Ch. 4.3, 4.4)
//!
//! **Claim.** The rough random-lattice disk follows Walton's Eq 4.3 with "β0 is 0.56 and μ0
//! is 0.18"; "Stars are the results of random lattice disk without roughness on the surface,
//! in which β is close to −1"; the triangular-lattice disk with a random outer layer
//! (Fig 4.4a) has "β takes negative values in all range of the angle of incidence" and "the
//! result strongly depends on the initial orientation of the disk". Ch. 4.4: "μ0 takes 0.14
//! when δ is 2.15 × 10⁻² R while μ0 takes 0.18 when δ is 3.0 × 10⁻² R"; square-lattice disks
//! give "β0 are 0.49 and 0.51 when ν = 0.1 and ν = 0.3"; "As the number of mass points
//! becomes larger, there is a tendency for a graph to be flattened in the region of large
//! cot γ".
//!
//! **Simulated.** The shared Ch. 4 plan (`shared::ch4`, pool `ch4`: rough 1600-point disk and
//! wall, v_n = 0.1c, tan γ = 0.1 … 6), whose literal reading (`shared::ch4::MAIN`) the entries on
//! β0 and μ0 judge and whose present reading (`shared::ch4::PRESENT`, the variant `present`, values
//! `<name>_present`) is the baseline of this case's own runs, all built on the present reading: the same scene without
//! roughness on either surface (`smooth`); the Fig 4.4a disk (`LatticeSpec::MixedDisk`,
//! triangular interior, random exterior layer of 3 mean spacings, 1600 points, δ = 0.03 R)
//! at orientations θ = 0 and 30° (`tri0`, `tri30`: the triangular lattice repeats every 60°);
//! δ = 2.15·10⁻² R on both surfaces (`d0215`); 400 points in disk and wall (`n400`); the
//! Fig 4.4b disk (`MixedDisk`, square interior with next-nearest springs, random exterior
//! layer, δ = 0.03 R) with k1 = E/(1 + ν), k2 = νE/(1 − ν²) (`theory::square_lattice::
//! springs_for_axis`, Eq 4.2 along the lattice axis: ν = k2/(k1 + k2)) for ν = 0.1 and 0.3
//! (`sq01`, `sq03`), E = 1 in the disk's bond-length unit.
//! β = −v_t^(c)'/v_t^(c) of the contact point, v_t^(c) = v_x + ωR with ω = L/I (Eq A.3,
//! `measure::restitution`).
//!
//! **Fits.** `fit::theory_fits::walton` (Eq 4.3, Nelder–Mead) of the per-angle mean β of the
//! main series, weighted by their standard errors, with e = the mean e on 2.5 ≤ cot γ ≤ 6
//! (as Ch. 4.3 uses e = 0.8) and the inertia factor k = 1 + MR²/I of the actual disks (mean
//! over the samples' lattices, R = 1): fits `mu0`, `beta0`, value `cot_gamma0` (Eq 4.3's
//! crossover). Ch. 4.4 says μ0 "estimated from the slope in the range 0 ≤ cot γ ≤ 2": the
//! sliding branch Eq A.10, β + 1 = μ0 (1 + e) k cot γ, is also fitted by weighted least
//! squares through the origin (μ0 = Σwxy/Σwx², x = (1 + e)k cot γ, y = β + 1, w = 1/se²;
//! stderr (Σwx²)^−½ × max(1, √(χ²/dof))) on cot γ = 0.25, 0.5, 1, 2 for the main series
//! (`mu0_slope`) and for δ = 2.15·10⁻² R (`mu0_slope_d0215`), with the same e and k.
//! Square disks: the text's β0 "are 0.49 and 0.51" is read as the plateau of Eq 4.3, here
//! the mean β pooled over cot γ = 2, 3.33, 5 (past the dissertation's crossover cot γ0 = 1.6;
//! `beta0_square_nu0_1`, `beta0_square_nu0_3`, and `beta_plateau` for the random disk at the
//! same angles). Size: the spread (sd) of the per-angle mean β over the angles at cot γ ≥ 2.5, per point
//! count (series `beta flatness vs N`).
//!
//! **Speed probe (commit 74fcfb65).** At v_n = 0.07c e meets the dissertation's 0.8 but β stays far below
//! β0 = 0.56: a speed (units) factor explains e, not β (measurements and command in `fig4_05`).
//!
//! **Fidelities.** quick: the literal and the present main series at 10 angles × 6 samples each
//! (shared, ≈ 75 s and ≈ 26 s of CPU); smooth 3 angles
//! (cot γ = 0.5, 2, 3.33, 4 samples: at cot γ = 5 the smooth
//! disk's 3–4-sample mean has se ≈ 0.2); tri0/tri30 3 × 2 each (cot γ = 0.5, 2, 3.33: at cot γ ≥ 5 a 2-sample
//! mean has se ≈ 0.4, too coarse for a sign); d0215 4 × 3; sq01/sq03
//! 3 × 2 each (the pooled plateau mean then has se ≈ 0.2, coarser than its band: indicative
//! only): ≈ 20 s more; n400 only at full (its claim is pending at quick, `PENDING_SIZE_QUICK`).
//! full: every
//! series (n400 included) at the 14 angles of `shared::ch4::tans` × 100 samples (≈ 10 min of CPU per 1600-point
//! series with velocity Verlet, `shared::ch4`'s economy; less for 400 points).
//! n6400 (6400 + 6400 points) at full only, at the 14 angles × 100 samples (the size comparison
//! reads cot γ ≥ 2.5; the rest gives a Walton fit at 6400 points), at Δt = 2.5·10⁻⁴ R/c ([`LARGE_DT`]): at 10⁻³ and 5·10⁻⁴ R/c
//! the runs stop with an energy error above 1 % (see [`LARGE_DT`]); ≈ 9.4 s of CPU an impact
//! (`wp_resolution`, γ = 30°); the six-angle run (commit 7d4ef153) measured 5.4 s an impact at
//! cot γ ≥ 2.5, 3037 s for the series (≈ 27 min on two cores).
//!
//! **Size (full, commits 7d4ef153 and b1928614).** The spread (sd over cot γ = 2.5 … 10 of the mean β) is 0.083,
//! 0.058, 0.073 at 400, 1600, 6400 points: changes −0.025 ± 0.055 and +0.016 ± 0.039 (bootstrap
//! se over lattices), so no flattening is resolved (`beta_flattens_6400` is a known deviation,
//! `beta_flattens_with_n` is inside its band by less than its error). At 6400 points the level
//! moves: mean β +0.20 … +0.42 (1600: −0.15 … −0.03) and e 0.54 (1600: 0.70). Over the whole
//! grid (1400 impacts, 6859 s) Walton's fit gives β0 = 0.191 ± 0.012, μ0 = 0.250 ± 0.002
//! (e = 0.544, chi2/dof 25) and the sliding-branch slope μ0 = 0.181 ± 0.034 (1600 points:
//! β0 = −0.33, slope 0.12): β0 rises with the point count. But 220 of the 1400 impacts stop with a
//! disk point through a wall spring, 5–9 % at cot γ ≥ 2.5 and rising to 44 % at tan γ = 6, so the
//! sliding branch at 6400 points rests on the impacts that survive. Those failures are Eq 1.15's folded-surface fault
//! (`FoldRule`): six of them (lattices 4, 11, 32, 51, 64, 89), rebuilt with `restitution preset
//! oblique --n-disk 6400 --n-wall 6400 --seed 10xx` with x0, Δt, integrator edited, fail at the
//! same step under the printed rule and all complete under `FoldRule::Facing` (e = 0.43–0.61).
//! The series keeps the printed rule, as the 1600-point series does.
//!
//! **Literal reading (2026-12-22, `restitution run fig4_06 --full` on the committed cache).**
//! 1400 impacts, none failed. β stays near −1: −0.99 at cot γ = 1/6, −0.97 at 1, −0.95 at 2,
//! −0.91 at 4, −0.74 at 10 (se 0.005–0.29). Walton's fit: β0 = −0.74 ± 0.23, μ0 = 0.004
//! (e = 0.682, k = 4.00: the literal disk's polar sampling gives I/MR² = 0.333); the sliding-branch
//! slope μ0 = 0.005 ± 0.004; `beta0_plateau` = −0.86 ± 0.15. The literal wall is the convex
//! hull's top, a few long facets (`RectSurface::Hull`): the rough disk slides on it almost as the
//! smooth disk does (β ≈ −1). `sens_ch4` attributes the rise of β0 and μ0 to the chain-topped wall
//! with vertex ends (+0.72 ± 0.14 on beta0_plateau, +0.112 ± 0.005 on μ0). The Ch. 4.4 variants
//! (smooth, triangular, δ, size, square) stay on the present reading, whose series they are
//! compared with; their literal-reading versions are not run.
//!
//! **Reference data:** `reference-data/fig4_06.json`.

use super::shared::ch4::{self as ch4, MAIN, PRESENT};
use crate::fit::theory_fits::walton_crossover_cot;
use crate::forces::SpringLaw;
use crate::harness::{
    Curve, Fidelity, FitParam, HarnessError, Outcome, PlotSpec, Point, Reproduction, RunConfig, RunResult, RunSpec,
    Series,
};
use crate::lattice::Interior;
use crate::scene::spec::LatticeSpec;
use crate::theory::square_lattice::springs_for_axis;
use crate::theory::walton::beta_eq4_3;

/// The case.
pub struct Case;

/// Why the size comparison is not made at quick fidelity.
const PENDING_SIZE_QUICK: &str = "not resolvable at quick fidelity: the 6-sample means of β at cot γ = 6.67 and \
10 have standard errors 0.47 and 0.69 (sample sd ≈ 1.2–1.7, spin from the normal impact divided by v_t = \
0.01–0.015c), larger than any flattening to detect; a trial with 400 points (5 angles × 6 samples, 0.3 s of \
CPU per impact) gave spreads 0.07 (400) against 0.58 (1600), set by those errors. Run at full fidelity \
(100 samples: 1400 impacts of 400 points, ≈ 7 min of CPU).";

/// Why the 6400-point comparison is not made at quick fidelity.
const PENDING_6400_QUICK: &str = "6400 + 6400 points are run at full fidelity only (6 angles × 100 samples at \
Δt = 2.5·10⁻⁴ R/c, ≈ 5.4 s of CPU an impact, ≈ 50 min): a quick tier's few samples would not resolve the spread \
(`PENDING_SIZE_QUICK`'s reason).";

/// Points of the large system (Ch. 4.4's size paragraph; the sizes run are 400, 1600 and 6400).
const LARGE_POINTS: usize = 6400;
/// Time step of the large system, R/c. At 6400 + 6400 points Δt = 10⁻³ R/c stops with an
/// energy error of 1.1 % at t = 4 R/c and 5·10⁻⁴ R/c with 1.0 % at t = 7 R/c (tan γ = 0.2,
/// seed 1, commit c674a86e). The contact force is cut off at l_th = the disk's mean bond length
/// (Eq 1.16), which halves at 6400 points, so the force jumps by a0V0 e^(−a0 l_th) ≈
/// 45000 e^(−300 l_th) m c²/R per point at the cut-off (≈ 60 at 6400 points against ≈ 0.1 at
/// 1600); a step across a jump errs in energy by ≈ jump × v Δt, first order in Δt. At
/// 2.5·10⁻⁴ R/c the run completes (γ = 30°: energy error 0.42 %), as in `wp_resolution`.
const LARGE_DT: f64 = 2.5e-4;
/// Measured CPU seconds of one 6400 + 6400-point impact at [`LARGE_DT`] (the n6400
/// series of commit 7d4ef153: 3037 s for 563 completed impacts, velocity Verlet), for the full-cost estimate.
const LARGE_IMPACT_CPU_S: f64 = 5.4;

/// The dissertation's Walton parameters (Ch. 4.3): e, μ0, β0, and k = 3 (Ch. 4.4, Eq 4.7).
const DISSERTATION: (f64, f64, f64, f64) = (0.8, 0.18, 0.56, 3.0);
/// Roughness of the Ch. 4.4 variant, R.
const DELTA_SMALL: f64 = 2.15e-2;
/// Points of the small system.
const SMALL_POINTS: usize = 400;
/// Angles of the plateau mean of β (cot γ = 5, 3.33, 2: past the dissertation's crossover
/// cot γ0 = 1.6 of Eq 4.3 with β0 = 0.56, μ0 = 0.18, e = 0.8, k = 3).
const PLATEAU_TANS: [f64; 3] = [0.2, 0.3, 0.5];

struct Variant {
    prefix: &'static str,
    tans: Vec<f64>,
    samples: u64,
}

fn variants(cfg: &RunConfig) -> Vec<Variant> {
    let v = |prefix, tans: Vec<f64>, samples| Variant { prefix, tans, samples };
    match cfg.fidelity {
        Fidelity::Quick => vec![
            v("smooth", vec![0.3, 0.5, 2.0], 4),
            v("tri0", vec![0.3, 0.5, 2.0], 2),
            v("tri30", vec![0.3, 0.5, 2.0], 2),
            v("d0215", ch4::SLOPE_TANS.to_vec(), 3),
            v("sq01", PLATEAU_TANS.to_vec(), 2),
            v("sq03", PLATEAU_TANS.to_vec(), 2),
        ],
        Fidelity::Full => {
            let t = ch4::tans(Fidelity::Full);
            let n = ch4::samples(cfg);
            let mut out: Vec<Variant> = ["smooth", "tri0", "tri30", "d0215", "n400", "sq01", "sq03"]
                .into_iter()
                .map(|p| v(p, t.clone(), n))
                .collect();
            out.push(v("n6400", t.clone(), n));
            out
        }
    }
}

fn variant_scene(prefix: &str, tan: f64, seed: u64) -> crate::scene::spec::SceneSpec {
    match prefix {
        "smooth" => ch4::scene(tan, ch4::POINTS, 0.0, seed),
        "tri0" | "tri30" => {
            let mut s = ch4::scene(tan, ch4::POINTS, ch4::DELTA, seed);
            let theta = if prefix == "tri0" { 0.0 } else { std::f64::consts::PI / 6.0 };
            s.bodies[0].lattice = LatticeSpec::MixedDisk {
                interior: Interior::Triangular,
                n: ch4::POINTS,
                exterior_width: None,
                theta,
                roughness: ch4::DELTA,
            };
            s
        }
        "d0215" => ch4::scene(tan, ch4::POINTS, DELTA_SMALL, seed),
        "n400" => ch4::scene(tan, SMALL_POINTS, ch4::DELTA, seed),
        "n6400" => {
            let mut s = ch4::scene(tan, LARGE_POINTS, ch4::DELTA, seed);
            s.dt = LARGE_DT;
            s
        }
        "sq01" | "sq03" => {
            let nu = if prefix == "sq01" { 0.1 } else { 0.3 };
            let mut s = ch4::scene(tan, ch4::POINTS, ch4::DELTA, seed);
            // Eq 4.2 along the lattice axis (n_x n_y = 0): ν = k2/(k1 + k2); E = 1 in the
            // disk's own bond-length unit (the random disk has E/k = 1.11, fig4_03).
            let (k1, k2) = springs_for_axis(1.0, nu).expect("0 < ν < 0.5");
            let disk = &mut s.bodies[0];
            disk.lattice = LatticeSpec::MixedDisk {
                interior: Interior::Square,
                n: ch4::POINTS,
                exterior_width: None,
                theta: 0.0,
                roughness: ch4::DELTA,
            };
            disk.springs.nearest = SpringLaw { ka: k1, kb: 1e-3, eta: 0.0 };
            disk.springs.next_nearest = Some(SpringLaw { ka: k2, kb: 1e-3, eta: 0.0 });
            s
        }
        _ => unreachable!("unknown variant {prefix}"),
    }
}

fn single(name: &str, quantity: &str, x: f64, y: f64) -> Series {
    Series { name: name.into(), quantity: quantity.into(), points: Point::reduce(x, &[y]).into_iter().collect() }
}

/// Every series the reduction reads by name (the literal main series, the present reading and
/// the Ch. 4.4 variants).
const SERIES: [&str; 10] = [MAIN, PRESENT, "smooth", "tri0", "tri30", "d0215", "n400", "n6400", "sq01", "sq03"];

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig4_06"
    }

    fn title(&self) -> &'static str {
        "Tangential restitution against cot γ with Walton's model"
    }

    fn claim(&self) -> &'static str {
        "β(cot γ) of the rough random disk follows Walton's Eq 4.3 with β0 = 0.56, μ0 = 0.18; β ≈ −1 without roughness; β < 0 for the triangular-lattice disk."
    }

    fn pool(&self) -> Option<&'static str> {
        Some(ch4::POOL)
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        // The literal main series, and the present one the Ch. 4.4 variants are compared with.
        let mut runs = ch4::main_plan(cfg);
        runs.extend(ch4::present_plan(cfg));
        for v in variants(cfg) {
            for &t in &v.tans {
                for s in 0..v.samples {
                    runs.push(ch4::run(v.prefix, t, s, variant_scene(v.prefix, t, ch4::seed(cfg, s))));
                }
            }
        }
        runs
    }

    /// Full tier not cached: its own series beyond the pool (seven 1600- and 400-point
    /// variants, 9800 impacts, and the 6400-point series, 1400) at
    /// the measured CPU time of a 1600-point impact, `shared::ch4::IMPACT_CPU_S` (an
    /// overestimate for the 400-point variant), and the 6400-point series at
    /// [`LARGE_IMPACT_CPU_S`].
    fn full_cost_estimate_s(&self) -> Option<f64> {
        let cfg = RunConfig::new(Fidelity::Full);
        let per_impact = |prefix: &str| if prefix == "n6400" { LARGE_IMPACT_CPU_S } else { ch4::IMPACT_CPU_S };
        Some(variants(&cfg).iter().map(|v| per_impact(v.prefix) * (v.tans.len() as u64 * v.samples) as f64).sum())
    }
    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let by = ch4::BySeries::new(runs, &SERIES);
        let mut out = main_values(by.get(MAIN), MAIN).map_err(fail)?;
        out.plot = PlotSpec {
            x_label: "cot γ".into(),
            y_label: "tangential restitution β".into(),
            series: vec![
                "beta".into(),
                "beta (present)".into(),
                "beta smooth".into(),
                "beta triangular th0".into(),
                "beta triangular th30".into(),
                "beta d=0.0215".into(),
                "beta N=400".into(),
                "beta N=6400".into(),
                "beta square nu=0.1".into(),
                "beta square nu=0.3".into(),
            ],
            ..Default::default()
        };
        // The present reading, a named variant, and the baseline of the Ch. 4.4 variants below
        // (they are built on it: `shared::ch4::PRESENT`).
        let present = main_values(by.get(PRESENT), PRESENT).map_err(fail)?;
        let (e, k) = (present.values["e_used"], present.values["inertia_factor"]);
        super::shared::merge_variant(&mut out, present, super::shared::PRESENT_NAME);
        let beta = |prefix: &str, name: &str| ch4::series(by.get(prefix), prefix, "beta", name, "β");
        let base = beta(PRESENT, "beta (present)");
        // μ0 from the sliding-branch slope (Ch. 4.4) at δ = 2.15e-2 R, against the present
        // reading's at δ = 0.03 R (same e and k).
        let d0215 = beta("d0215", "beta d=0.0215");
        let slope = ch4::slope_mu0(&base, e, k);
        let slope_small = ch4::slope_mu0(&d0215, e, k);
        if let Some((m, s)) = slope_small {
            out.values.insert("mu0_slope_d0215".into(), m);
            out.values.insert("mu0_slope_d0215_se".into(), s);
        }
        if let (Some((a, sa)), Some((b, sb))) = (slope, slope_small) {
            out.series.push(single("mu0 rough minus d0215", "μ0(δ = 0.03) − μ0(δ = 0.0215)", 0.0, a - b));
            out.notes.push(format!(
                "Sliding-branch slope (cot γ = 0.25–2), present reading: μ0 = {a:.4} ± {sa:.4} at δ = 0.03 R, {b:.4} ± {sb:.4} at δ = 0.0215 R."
            ));
        }
        // Without roughness, triangular-lattice disks.
        let smooth = beta("smooth", "beta smooth");
        let tri0 = beta("tri0", "beta triangular th0");
        let tri30 = beta("tri30", "beta triangular th30");
        let z = tri0
            .points
            .iter()
            .filter_map(|p| {
                let q = tri30.points.iter().find(|q| q.x == p.x)?;
                let s = (p.se?.powi(2) + q.se?.powi(2)).sqrt();
                Some((p.mean - q.mean).abs() / s)
            })
            .fold(f64::NAN, f64::max);
        if z.is_finite() {
            out.series.push(single("triangular orientation z", "max |β(0°) − β(30°)|/se", 0.0, z));
        }
        // Size: spread (sd) of the per-angle mean β at cot γ ≥ 2.5, each pair of sizes over the
        // angles both series have.
        let small = beta("n400", "beta N=400");
        let large = beta("n6400", "beta N=6400");
        let large_cot =
            |s: &Series| -> Vec<f64> { s.points.iter().map(|p| p.x).filter(|x| *x >= ch4::E_RANGE.0).collect() };
        // The noise-corrected spread (`shared::ch4::spread_excess`): reported as √max(0, v); a
        // change between sizes is taken between the signed roots (`shared::ch4::spread_signed`).
        let spread_v = ch4::spread_excess;
        let spread = ch4::spread_signed;
        let mut flat = vec![];
        for (n, s) in [(SMALL_POINTS, &small), (ch4::POINTS, &base), (LARGE_POINTS, &large)] {
            if let Some(sd) = spread_v(s, &large_cot(s)).map(|v| v.max(0.0).sqrt()) {
                flat.extend(Point::reduce(n as f64, &[sd]));
                out.values.insert(format!("beta_spread_large_cot_n{n}"), sd);
            }
        }
        for (lo, hi, pending) in [
            ((SMALL_POINTS, &small, "n400"), (ch4::POINTS, &base, PRESENT), PENDING_SIZE_QUICK),
            ((ch4::POINTS, &base, PRESENT), (LARGE_POINTS, &large, "n6400"), PENDING_6400_QUICK),
        ] {
            let key = format!("beta_spread_change_{}_to_{}", lo.0, hi.0);
            let hi_angles = large_cot(hi.1);
            let angles: Vec<f64> = large_cot(lo.1).into_iter().filter(|x| hi_angles.contains(x)).collect();
            match (spread(lo.1, &angles), spread(hi.1, &angles)) {
                (Some(a), Some(b)) => {
                    out.notes.push(format!(
                        "β spread over cot γ ≥ 2.5 (noise-corrected, signed root), {} → {} points: {a:.3} → {b:.3}, \
                         change {:+.3} (its se is the harness's bootstrap over lattices, in the verdict table).",
                        lo.0,
                        hi.0,
                        b - a,
                    ));
                    out.values.insert(key, b - a);
                }
                _ => {
                    out.pending.insert(key, pending.into());
                }
            };
        }
        // The 6400-point series over the whole angle grid: Walton's fit and the sliding-branch
        // slope, as for the main series (values and a note; no entry: the text has none).
        if large.points.iter().any(|p| p.x < 1.0) {
            match ch4::walton_fit(by.get("n6400"), "n6400", &large) {
                Ok(w) => {
                    out.values.insert("e_used_n6400".into(), w.e);
                    if let Ok(f) = &w.fit {
                        let (mu0, beta0) = (&f.params[0], &f.params[1]);
                        out.values.insert("mu0_n6400".into(), mu0.value);
                        out.values.insert("beta0_n6400".into(), beta0.value);
                        out.notes.push(format!(
                            "Walton fit at 6400 points (e = {:.3}, k = {:.4}): μ0 = {:.4} ± {:.4}, β0 = {:.3} ± {:.3}, chi2/dof = {}.",
                            w.e,
                            w.k,
                            mu0.value,
                            mu0.stderr,
                            beta0.value,
                            beta0.stderr,
                            f.reduced_chi2.map_or("-".into(), |c| format!("{c:.2}"))
                        ));
                    }
                    if let Some((m, s)) = ch4::slope_mu0(&large, w.e, w.k) {
                        out.values.insert("mu0_slope_n6400".into(), m);
                        out.notes.push(format!("Sliding-branch slope at 6400 points: μ0 = {m:.4} ± {s:.4}."));
                    }
                }
                Err(err) => out.notes.push(format!("Walton fit at 6400 points failed: {err}")),
            }
        }
        out.series.push(Series {
            name: "beta flatness vs N".into(),
            quantity: "sd over cot γ ≥ 2.5 of the mean β".into(),
            points: flat,
        });
        // Every run's contact, all series together: the wall's fixed ends bound them all.
        out.values.insert("contact_x_max".into(), ch4::contact_x_max(runs));
        for (p, s) in [
            ("smooth", &smooth),
            ("tri0", &tri0),
            ("tri30", &tri30),
            ("d0215", &d0215),
            ("n400", &small),
            ("n6400", &large),
        ] {
            out.notes.push(format!("{p}: {}", beta_note(s, by.get(p), p)));
        }
        let failed = ch4::failures(runs);
        if !failed.is_empty() {
            out.notes.push(format!(
                "{} of {} runs failed (every series): {}",
                failed.len(),
                runs.len(),
                failed.join("; ")
            ));
        }
        // β0 as the plateau mean (pooled samples at cot γ = 2, 3.33, 5) for the square disks
        // (the main series' is `beta_plateau`, in `main_values`).
        for (prefix, name) in [("sq01", "beta0_square_nu0_1"), ("sq03", "beta0_square_nu0_3")] {
            if let Some(p) = plateau(by.get(prefix), prefix) {
                out.values.insert(name.into(), p.mean);
                out.values.insert(format!("{name}_se"), p.se.unwrap_or(f64::NAN));
                out.notes.push(format!(
                    "{name}: mean β at cot γ = 2, 3.33, 5 = {:.3} ± {:.3} (se, {} impacts)",
                    p.mean,
                    p.se.unwrap_or(f64::NAN),
                    p.n
                ));
            }
        }
        let sq01 = beta("sq01", "beta square nu=0.1");
        let sq03 = beta("sq03", "beta square nu=0.3");
        out.series.extend([smooth, tri0, tri30, d0215, small, large, sq01, sq03]);
        Ok(out)
    }
}

/// "β at cot γ = […]: […] (n impacts, s each)" for the series `s` of the runs `prefix`.
fn beta_note(s: &Series, runs: &[RunResult], prefix: &str) -> String {
    let (wall, n) = ch4::cost(runs, prefix);
    format!(
        "β at cot γ = {:?}: {:?} ({n} impacts, {:.2} s each)",
        s.points.iter().map(|q| (q.x * 1e3).round() / 1e3).collect::<Vec<_>>(),
        s.points.iter().map(|q| (q.mean * 1e3).round() / 1e3).collect::<Vec<_>>(),
        wall / n.max(1) as f64
    )
}

/// β pooled over the samples at cot γ = 2, 3.33, 5 ([`PLATEAU_TANS`]) of series `prefix`.
fn plateau(runs: &[RunResult], prefix: &str) -> Option<Point> {
    let v: Vec<f64> = ch4::samples_of(runs, prefix, "beta")
        .into_iter()
        .filter(|(c, _)| PLATEAU_TANS.iter().any(|t| (c * t - 1.0).abs() < 1e-9))
        .map(|(_, b)| b)
        .collect();
    Point::reduce(0.0, &v)
}

/// The values of one series of the plan (`prefix`: [`MAIN`] or [`PRESENT`]), from its runs
/// alone: Walton's fit (Eq 4.3), the sliding-branch μ0, the plateau means of β, its series.
fn main_values(runs: &[RunResult], prefix: &str) -> Result<Outcome, String> {
    let runs = &ch4::only(runs, prefix)[..];
    let mut out = Outcome::default();
    let main = ch4::series(runs, prefix, "beta", "beta", "β");
    let w = ch4::walton_fit(runs, prefix, &main)?;
    let (e, k) = (w.e, w.k);
    out.values.insert("e_used".into(), e);
    out.values.insert("inertia_factor".into(), k);
    match &w.fit {
        Ok(f) => {
            for p in &f.params {
                out.fits.insert(p.name.clone(), FitParam { value: p.value, stderr: p.stderr });
            }
            if let Ok(c0) = walton_crossover_cot(f, e, k) {
                out.values.insert("cot_gamma0".into(), c0.value);
            }
            let (mu0, beta0) = (f.params[0].value, f.params[1].value);
            out.notes.push(format!(
                "Walton fit (e = {e:.3}, k = 1 + MR²/I = {k:.4}, I/MR² = {:.4}): μ0 = {mu0:.4} ± {:.4}, β0 = {beta0:.3} ± {:.3}, chi2/dof = {}.",
                w.inertia,
                f.params[0].stderr,
                f.params[1].stderr,
                f.reduced_chi2.map_or("-".into(), |c| format!("{c:.2}"))
            ));
            let xs: Vec<f64> = (0..=100).map(|i| 0.05 + 10.0 * f64::from(i) / 100.0).collect();
            let y = xs.iter().map(|&c| beta_eq4_3(c, e, mu0, beta0, k).map_or(f64::NAN, |r| r.0)).collect();
            out.curves.push(Curve::line("Eq 4.3, fitted", xs.clone(), y));
            let (de, dmu, db, dk) = DISSERTATION;
            let y = xs.iter().map(|&c| beta_eq4_3(c, de, dmu, db, dk).map_or(f64::NAN, |r| r.0)).collect();
            out.curves.push(Curve::line("Eq 4.3, β0 = 0.56, μ0 = 0.18, e = 0.8", xs, y));
        }
        Err(err) => out.notes.push(format!("Walton fit failed: {err}")),
    }
    // μ0 from the sliding-branch slope (Ch. 4.4).
    if let Some((m, s)) = ch4::slope_mu0(&main, e, k) {
        out.values.insert("mu0_slope".into(), m);
        out.values.insert("mu0_slope_se".into(), s);
        out.notes.push(format!("Sliding-branch slope (cot γ = 0.25–2): μ0 = {m:.4} ± {s:.4}."));
    }
    if let Some(p) = plateau(runs, prefix) {
        out.values.insert("beta_plateau".into(), p.mean);
        out.values.insert("beta_plateau_se".into(), p.se.unwrap_or(f64::NAN));
        out.notes.push(format!(
            "beta_plateau: mean β at cot γ = 2, 3.33, 5 = {:.3} ± {:.3} (se, {} impacts)",
            p.mean,
            p.se.unwrap_or(f64::NAN),
            p.n
        ));
    }
    // β0 as the text's "stable maximum value" (Ch. 4.4): the mean β over cot γ ≥ 2.5, the range
    // where Ch. 4.3 averages e; beside the Walton fit's β0, not instead of it (shared/ch4.rs,
    // readings, item 9).
    let far: Vec<f64> = ch4::samples_of(runs, prefix, "beta")
        .into_iter()
        .filter(|(c, _)| *c >= ch4::E_RANGE.0 - 1e-9)
        .map(|(_, b)| b)
        .collect();
    if let Some(p) = Point::reduce(0.0, &far) {
        out.values.insert("beta0_plateau".into(), p.mean);
        // No se here: the impacts of one lattice sample are correlated across angles, and the
        // verdict's bootstrap over the samples gives the se (≈ 2× the impacts' at full).
        out.notes.push(format!(
            "beta0_plateau: mean β at cot γ ≥ {} = {:.3} over {} impacts (se: the verdict table's bootstrap over the samples)",
            ch4::E_RANGE.0,
            p.mean,
            p.n
        ));
    }
    let failed = ch4::failures(runs);
    if !failed.is_empty() {
        out.notes.push(format!("{} of {} runs failed: {}", failed.len(), runs.len(), failed.join("; ")));
    }
    out.notes.push(beta_note(&main, runs, prefix));
    out.series.push(main);
    Ok(out)
}
