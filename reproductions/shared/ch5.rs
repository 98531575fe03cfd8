//! The run plan and reductions shared by the Ch. 5 cases (Figs 5.2, 5.4, 5.5, 5.7): one impact
//! of `scene::presets::oblique_ch5` per (wall, Ψ₁, sample), |v(0)| = 0.1 c, δ = 0.03 R.
//!
//! Two readings of the spring constants run here ([`Reading`]): the crate's bond-length reading,
//! in which the soft wall's 0.1 c impacts blow up, and the stiff reading, which scales every spring
//! constant so that the lattice's E is the dissertation's 9.54·10³ m c²/R² ([`STIFF_FACTOR`]) and
//! uses [`FoldRule::Facing`] for the folded soft wall (REPORT.md, `random_lattice_ka_units` and
//! `eq1_15_folded_surface`). Figs 5.2, 5.4, 5.5 and 5.7 are reduced from the stiff reading's
//! sweeps: since 2026-12-22 their entries judge the literal surface reading's ([`literal_plan`],
//! "Readings of the text" below), and the present surfaces' sweeps are the variant `present`.
//!
//! Samples differ by seed (lattices and roughness): sample k of base seed s has seed s·1000 + k.
//! Labels name the job exactly (`stiff_p6_s0`), so the cases of pool `ch5` share their runs.
//!
//! # Readings of the text (written 2026-12-21, before the runs that test them)
//!
//! Ch. 5 restates its scene (§5.1), so some of Ch. 4's choices (`shared/ch4.rs`, "Readings of
//! the text") read differently here; line numbers are the dissertation's text file.
//!
//! - **Sampling.** L738: "we place mass points at random in a circle and a rectangle with the
//!   same density, respectively. We place 800 mass points at random in a circle with the radius
//!   R for the disk while we place 4000 mass points at random in a rectangle for the wall."
//!   800/π ≈ 255 and 4000/16 = 250 points per R²: *literal:* uniform by area for both bodies
//!   (a density ∝ 1/r, §1.3's polar recipe, would not be "the same density"), as now.
//! - **Wall.** L738: "The width and the height of the wall are 8R and 2R … We adopt the fixed
//!   boundary condition for the both side ends and the bottom of the wall." *Literal:* as
//!   Ch. 4's item 1 (random points only, hull surface), sides and bottom fixed. *Now:* the
//!   top chain and equally spaced sides of `lattice::random_rect`.
//! - **Roughness.** L753: "we displace the surface mass points of both the disk and the wall by
//!   generating normal random numbers with its average and standard deviation, 0 and
//!   3 × 10⁻² R". *Literal:* plain Gaussian, isotropic, never redrawn, both bodies (Ch. 4's
//!   item 3). *Now:* redrawn where a draw would fold a triangle.
//! - **Ensemble.** L753: "All the data in this letter are obtained from the average of 100
//!   samples in random numbers"; L766: "the error bar is the standard deviation of 100 samples
//!   for each γ". "Random numbers" without "normal" covers the lattice's uniform numbers as
//!   well: *literal:* lattices and roughness redrawn per sample, as now; the error bar is the
//!   sample sd, not the se.
//! - **Units.** L751: "k_a^(d) = 1.0 × mc²/R², k_a^(w) = k_a^(d)/100, and k_b^(i) = k_a^(i) ×
//!   10⁻³/R², where m and c are the mass of each mass point and the one-dimensional velocity of
//!   sound": the bond-length reading, the disk's bond length for both bodies (Ch. 4's item 7);
//!   in it every soft-wall run fails (`fig5_02`), so Ch. 5's figures use the stiff reading
//!   ([`Reading`]), a deviation recorded in `random_lattice_ka_units`.
//! - **Disk boundary, contact force, end of a run:** as Ch. 4's items 2, 8 and 5; L751 restates
//!   "l_s is the distance between each surface mass point of the disk and the nearest surface
//!   spring of the wall, and n^s is the normal unit vector to the spring".
//! - **Speeds.** L757: "We fix the initial colliding speed of the disk |v(0)| as 0.1c and set
//!   the tangential and the normal components as v_t(0) = |v(0)| sin γ and v_n(0) = |v(0)| cos
//!   γ", and L766: Ψ₁ = tan γ; as now.

use crate::forces::FoldRule;
use crate::harness::{Fidelity, Job, Point, RunConfig, RunResult, RunSpec, Series};
use crate::integrate::Method;
use crate::scene::presets;
use std::collections::BTreeMap;

/// |v(0)|, c (Ch. 5.1).
pub const SPEED: f64 = 0.1;
/// Roughness δ, R (Ch. 5.1).
pub const ROUGHNESS: f64 = 0.03;
/// k_a^(w)/k_a^(d) of the soft wall (Ch. 5.1).
pub const SOFT: f64 = 0.01;
/// k_a^(w)/k_a^(d) of the hard wall (Ch. 5.4, Fig. 5.5).
pub const HARD: f64 = 10.0;
/// Points of the disk and the wall (Ch. 5.1).
pub const POINTS: (usize, usize) = (800, 4000);

/// The integrator: velocity Verlet at the preset's Δt = 10⁻³ R/c, instead of the dissertation's
/// 4th-order symplectic scheme (the economy of `shared::ch4`, measured for Ch. 5 in the module doc).
pub const METHOD: Method = Method::VelocityVerlet;

/// Ψ₁ values of the full sweep (the dissertation's are not in the text; Fig. 5.2 needs the
/// peak near 6 and the Eq. 5.10 fit the large angles).
pub const FULL_PSI1: [f64; 12] = [0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 4.5, 5.0, 6.0, 8.0, 10.0];

/// One impact at Ψ₁ = tan γ on a wall `wall` (k_a^(w)/k_a^(d)), at speed `speed`, in the
/// bond-length reading ([`Reading::BondLength`], 800 + 4000 points).
pub fn run(prefix: &str, wall: f64, psi1: f64, speed: f64, sample: u64, cfg: &RunConfig) -> RunSpec {
    run_in(Reading::BondLength, prefix, (wall, psi1, speed), POINTS, sample, cfg)
}

/// How the spring constants of Ch. 5.1 are read (REPORT.md, `random_lattice_ka_units`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reading {
    /// k = k_a m c²/ℓ² (the crate's reading, `scene::StiffnessUnit::BondLength`; E ≈ 392 m c²/R²),
    /// with Eq. 1.15 as printed (`FoldRule::Nearest`).
    BondLength,
    /// Every spring constant ×[`STIFF_FACTOR`] (E = 9.54·10³ m c²/R², the text's number,
    /// `presets::stiffened`) at Δt = [`STIFF_DT`] on soft walls (10⁻³/√F R/c on walls at least as
    /// hard as the disk), with `FoldRule::Facing` for the soft wall's
    /// folds (`presets::with_folds`).
    Stiff,
}

/// The stiff reading's factor on every spring constant: the dissertation's E over our lattice's
/// measured E in the bond-length reading, 9.54·10³ / 392 ≈ 24.3 (Ch. 4.1 and 5.1; fig4_03). The
/// contact potential (a0, V0) is not scaled.
pub const STIFF_FACTOR: f64 = super::DISSERTATION_E / super::RANDOM_LATTICE_E;

/// The stiff reading's step on a wall softer than the disk, R/c: the bond-length reading's
/// 10⁻³ R/c, not the 10⁻³/√F that `presets::stiffened` gives (which keeps ω Δt): ω Δt ≈ 0.15 for
/// the disk's springs, and paired soft-wall runs at 10⁻³/√F and 10⁻³ R/c differ in e by less than
/// the samples scatter (economy `ch5_stiff_step`, REPORT.md), 6× cheaper. Walls at least as hard
/// as the disk keep `stiffened`'s step: on fig5_05's hard wall (k_a^(w) = 10 k_a^(d), ω Δt ≈ 0.5
/// at 10⁻³ R/c) 59 of 1200 impacts stopped with an energy error above 1 %, 40 of them at Ψ₁ ≤ 1.
pub const STIFF_DT: f64 = 1e-3;

/// The Ch. 5.1 scene at Ψ₁ = tan γ with `points` (disk, wall) on a wall `wall` (k_a^(w)/k_a^(d)),
/// integrated with [`METHOD`], in `reading`, under the surface reading `surface`
/// (`presets::oblique_ch5_read`; `None`: the readings every case ran before 2026-12-21).
pub fn scene_in_read(
    reading: Reading,
    psi1: f64,
    speed: f64,
    points: (usize, usize),
    wall: f64,
    seed: u64,
    surface: Option<&presets::SurfaceReading>,
) -> crate::scene::spec::SceneSpec {
    let mut s = presets::oblique_ch5_read(psi1.atan(), speed, points.0, points.1, wall, ROUGHNESS, seed, surface);
    s.integrator = METHOD;
    match reading {
        Reading::BondLength => s,
        Reading::Stiff => {
            let mut s = presets::with_folds(presets::stiffened(s, STIFF_FACTOR), FoldRule::Facing);
            if wall < 1.0 {
                s.dt = STIFF_DT;
            }
            s
        }
    }
}

/// One impact in `reading` at (wall k_a^(w)/k_a^(d), Ψ₁, |v(0)|) `at` with `points` (disk, wall).
/// The label is `<prefix>_p<Ψ₁>_s<sample>`; the stiff reading adds the coordinate `stiffness`.
pub fn run_in(
    reading: Reading,
    prefix: &str,
    at: (f64, f64, f64),
    points: (usize, usize),
    sample: u64,
    cfg: &RunConfig,
) -> RunSpec {
    run_in_read(reading, prefix, at, points, sample, cfg, None)
}

/// [`run_in`] under the surface reading `surface` (`sens_ch5`'s cells, the literal sweeps).
pub fn run_in_read(
    reading: Reading,
    prefix: &str,
    at: (f64, f64, f64),
    points: (usize, usize),
    sample: u64,
    cfg: &RunConfig,
    surface: Option<&presets::SurfaceReading>,
) -> RunSpec {
    let (wall, psi1, speed) = at;
    let scene = scene_in_read(reading, psi1, speed, points, wall, super::lattice_seed(cfg, sample), surface);
    let mut coords = BTreeMap::from([
        ("psi1".into(), psi1),
        ("sample".into(), sample as f64),
        ("wall".into(), wall),
        ("speed".into(), speed),
    ]);
    if reading == Reading::Stiff {
        coords.insert("stiffness".into(), STIFF_FACTOR);
    }
    RunSpec { label: format!("{prefix}_p{psi1}_s{sample}"), coords, job: Job::impact(scene) }
}

/// Label prefix of the soft-wall sweep the entries of Figs 5.2, 5.4 and 5.7 judge: the literal
/// reading's (since 2026-12-22; "Readings of the text" above). `sens_ch5`'s `lit` cells on the
/// soft wall share its runs.
pub const MAIN_SOFT: &str = "lit_soft";
/// Label prefix of the hard-wall sweep the entries of Fig. 5.5 judge: the literal reading's.
pub const MAIN_HARD: &str = "lit_hard";

/// One impact of the literal reading (`presets::SurfaceReading::literal_ch5`) on a wall
/// k_a^(w)/k_a^(d) = `wall` at Ψ₁ = `psi1`, label `<prefix>_p<Ψ₁>_s<sample>` ([`MAIN_SOFT`],
/// [`MAIN_HARD`]).
pub fn literal_run(cfg: &RunConfig, prefix: &str, wall: f64, psi1: f64, sample: u64) -> RunSpec {
    let reading = presets::SurfaceReading::literal_ch5();
    run_in_read(Reading::Stiff, prefix, (wall, psi1, SPEED), POINTS, sample, cfg, Some(&reading))
}

/// The literal reading's sweep (`prefix`, wall k_a^(w)/k_a^(d) = `wall`): quick [`QUICK_PSI1`]
/// × 3 samples, full [`FULL_PSI1`] × 100 (the dissertation's count).
pub fn literal_plan(cfg: &RunConfig, prefix: &str, wall: f64) -> Vec<RunSpec> {
    let psi: &[f64] = match cfg.fidelity {
        Fidelity::Quick => &QUICK_PSI1,
        Fidelity::Full => &FULL_PSI1,
    };
    let n = super::samples(cfg, 3, 100);
    psi.iter().flat_map(|&p| (0..n).map(move |k| literal_run(cfg, prefix, wall, p, k))).collect()
}

/// Ψ₁ of the quick soft-wall sweep: enough angles for every reduction of Figs 5.2, 5.4
/// and 5.7 ([`MIN_ANGLES`], and the 4 parameters' worth of Eq. 5.10's fit): both ends of Fig.
/// 5.2's rise `e_rise` (full fidelity, 100 samples: mean e = 0.631 and 0.798 at 0.5 and 4.5 in
/// the literal reading, 0.654 and 0.913 in the present one), the present reading's μ plateau
/// start (2) and the largest angle of the full sweep (10).
pub const QUICK_PSI1: [f64; 4] = [0.5, 2.0, 4.5, 10.0];

/// Label prefix of the present reading's soft-wall sweep (stiff reading), the variant `present` of
/// Figs 5.2, 5.4 and 5.7.
pub const STIFF: &str = "stiff";

/// The present reading's soft-wall sweep (pool `ch5`) in the stiff reading, |v(0)| = 0.1 c, the
/// variant `present` of Figs 5.2, 5.4 and 5.7 and the baseline of fig5_02's Ch. 5.4 variants:
/// full fidelity only, [`FULL_PSI1`] × 100 (nothing at quick: the quick tier runs the judged
/// literal sweep, [`literal_plan`]).
pub fn stiff_plan(cfg: &RunConfig) -> Vec<RunSpec> {
    if cfg.fidelity == Fidelity::Quick {
        return vec![];
    }
    let n = super::samples(cfg, 3, 100);
    FULL_PSI1
        .iter()
        .flat_map(|&p| (0..n).map(move |k| (p, k)))
        .map(|(p, k)| run_in(Reading::Stiff, STIFF, (SOFT, p, SPEED), POINTS, k, cfg))
        .collect()
}

/// Series of observable `obs` against Ψ₁ over the runs whose label starts with `prefix`.
pub fn series(runs: &[RunResult], prefix: &str, obs: &str, name: &str) -> Series {
    let s: Vec<(f64, f64)> = runs
        .iter()
        .filter(|r| r.spec.label.starts_with(prefix))
        .filter_map(|r| r.get(obs).map(|v| (r.spec.coord("psi1"), v)))
        .collect();
    Series::from_samples(name, obs, &s)
}

/// Whether `runs` hold any run whose label starts with `prefix`.
pub fn has(runs: &[RunResult], prefix: &str) -> bool {
    runs.iter().any(|r| r.spec.label.starts_with(prefix))
}

/// How the runs with `prefix` ended: (succeeded, failed, first failure, CPU seconds).
pub fn tally(runs: &[RunResult], prefix: &str) -> (usize, usize, Option<String>, f64) {
    let mine: Vec<&RunResult> = runs.iter().filter(|r| r.spec.label.starts_with(prefix)).collect();
    let failed: Vec<&&RunResult> = mine.iter().filter(|r| r.result.is_err()).collect();
    let first =
        failed.first().map(|r| format!("{}: {}", r.spec.label, r.result.as_ref().err().cloned().unwrap_or_default()));
    (mine.len() - failed.len(), failed.len(), first, mine.iter().map(|r| r.wall_s).sum())
}

/// The Ψ₁ of the largest mean of `s` and that mean.
pub fn peak(s: &Series) -> Option<(f64, f64)> {
    s.points.iter().map(|p| (p.x, p.mean)).max_by(|a, b| a.1.total_cmp(&b.1))
}

/// Means of `s` as (x, mean) pairs.
pub fn means(s: &Series) -> Vec<(f64, f64)> {
    s.points.iter().map(|p: &Point| (p.x, p.mean)).collect()
}

/// e_α = −(v(t_f)·n_α)/(v(0)·n_α) with n_α = cos α n − sin α t (Ch. 5.2; t = x̂, n = ŷ) from a
/// run's centre-of-mass velocities before and after.
pub fn e_alpha(r: &RunResult, tan_alpha: f64) -> Option<f64> {
    let (vx0, vy0, vx1, vy1) = (r.get("vx_before")?, r.get("vy_before")?, r.get("vx_after")?, r.get("vy_after")?);
    let a = tan_alpha.atan();
    let (nx, ny) = (-a.sin(), a.cos());
    Some(-(vx1 * nx + vy1 * ny) / (vx0 * nx + vy0 * ny))
}

/// The note that says what a failed sweep cost and why it failed.
pub fn failure_note(what: &str, t: &(usize, usize, Option<String>, f64)) -> String {
    format!(
        "{what}: {} of {} runs failed ({:.1} s of CPU in all){}",
        t.1,
        t.0 + t.1,
        t.3,
        t.2.as_ref().map_or(String::new(), |f| format!("; first: {f}"))
    )
}

/// Poisson's ratio the dissertation quotes for its lattice (Ch. 5.1).
pub const NU_DISSERTATION: f64 = 0.075;
/// Poisson's ratio of our random lattice (fig4_03, measured).
pub const NU_OURS: f64 = super::RANDOM_LATTICE_NU;
/// |x_c − x_a| of Ch. 5.2, R.
pub const XC_XA: f64 = 0.55;
/// e_α of Fig. 5.2 ("the value in the normal impact").
pub const E_ALPHA: f64 = 0.95;
/// Angles with fewer successful runs than this are left out of the analysis.
pub const MIN_RUNS_PER_ANGLE: usize = 2;
/// Fewest angles the analysis needs (a peak needs a point on each side).
pub const MIN_ANGLES: usize = 3;

/// What the soft-wall sweep (or any sweep with `prefix`) reduces to.
pub struct Sweep {
    /// e against Ψ₁.
    pub e: Series,
    /// μ = |J·t|/|J·n| against Ψ₁.
    pub mu: Series,
    /// Contact time against Ψ₁.
    pub t_contact: Series,
    /// The Ψ₁ values with at least [`MIN_RUNS_PER_ANGLE`] successful runs, with mean e, mean μ.
    pub angles: Vec<(f64, f64, f64)>,
}

/// Reduces the runs with `prefix`; `Err` (the reason, for `pending`) when too few runs
/// succeeded.
pub fn sweep(runs: &[RunResult], prefix: &str) -> Result<Sweep, String> {
    let e = series(runs, prefix, "e", "e");
    let mu = series(runs, prefix, "mu", "mu");
    let t_contact = series(runs, prefix, "t_contact", "t_contact");
    let angles: Vec<(f64, f64, f64)> = e
        .points
        .iter()
        .filter(|p| p.n >= MIN_RUNS_PER_ANGLE)
        .filter_map(|p| mu.points.iter().find(|q| q.x == p.x).map(|q| (p.x, p.mean, q.mean)))
        .collect();
    if angles.len() < MIN_ANGLES {
        let t = tally(runs, prefix);
        if t.0 + t.1 == 0 {
            return Err(format!("no `{prefix}` runs at this fidelity"));
        }
        return Err(format!(
            "only {} angles have ≥ {MIN_RUNS_PER_ANGLE} successful runs (need {MIN_ANGLES}: the quick tier runs 4 angles, the full tier 12); {}",
            angles.len(),
            failure_note("the sweep", &t)
        ));
    }
    Ok(Sweep { e, mu, t_contact, angles })
}

/// tan α of Eq. 5.3–5.4 (corrected Eq. 5.3, `theory::louge_tilt`) at friction `mu`, Poisson's
/// ratio `nu` and |x_c − x_a| = [`XC_XA`].
pub fn tan_alpha(mu: f64, nu: f64) -> Option<f64> {
    use crate::theory::louge_tilt::{tan_alpha_eq5_4, theta_eq5_3};
    tan_alpha_eq5_4(theta_eq5_3(nu, mu).ok()?, XC_XA, 1.0).ok()
}

/// Eq. 5.5 (the chain Eq. 5.3 → 5.4 → 5.6, 5.8 → 5.7 → 5.5, `theory::louge_tilt::cor_of_psi1`)
/// at each angle of `s` with the measured μ there, Poisson's ratio `nu`, and e_α from
/// `e_alpha(psi1, tan α)`; angles where the chain is undefined are skipped.
pub fn cor_curve(s: &Sweep, nu: f64, e_alpha: impl Fn(f64, f64) -> Option<f64>) -> (Vec<f64>, Vec<f64>) {
    use crate::theory::louge_tilt::{cor_of_psi1, TiltParams};
    let mut x = Vec::new();
    let mut y = Vec::new();
    for &(psi, _, mu) in &s.angles {
        let Some(ta) = tan_alpha(mu, nu) else { continue };
        let Some(ea) = e_alpha(psi, ta) else { continue };
        let p = TiltParams { nu, xc_xa: XC_XA, e_alpha: ea, k: 3.0 };
        if let Ok(e) = cor_of_psi1(psi, mu, &p) {
            x.push(psi);
            y.push(e);
        }
    }
    (x, y)
}

/// Mean e_α over the runs with `prefix` at Ψ₁ = `psi1`, with tan α from that angle's mean μ.
pub fn mean_e_alpha(runs: &[RunResult], prefix: &str, psi1: f64, tan_alpha: f64) -> Option<f64> {
    let v: Vec<f64> = runs
        .iter()
        .filter(|r| r.spec.label.starts_with(prefix) && r.spec.coord("psi1") == psi1)
        .filter_map(|r| e_alpha(r, tan_alpha))
        .collect();
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// Mean of (theory − data) over the x where both exist.
pub fn mean_difference(theory: &(Vec<f64>, Vec<f64>), data: &[(f64, f64, f64)]) -> Option<f64> {
    let d: Vec<f64> =
        theory.0.iter().zip(&theory.1).filter_map(|(x, t)| data.iter().find(|a| a.0 == *x).map(|a| t - a.1)).collect();
    (!d.is_empty()).then(|| d.iter().sum::<f64>() / d.len() as f64)
}

/// Half-length of the contact at the deepest point, R, per run: the parabola of Eq. 5.2
/// (f = x²/2R) cut at the depth d = R − (lowest centre height), measured from the nominal
/// (unroughened) surfaces, disk radius R and wall top y = 0: a = √(2 R d) (0 if d ≤ 0). For a
/// symmetric contact |x_c − x_a| = a; Ch. 5.2 takes |x_c − x_a| = 0.55 R "from the maximum value of
/// the compression of the disk".
pub fn contact_half_length(r: &RunResult) -> Option<f64> {
    r.get("com_y_min").map(|y| (2.0 * (1.0 - y).max(0.0)).sqrt())
}

/// Series of [`contact_half_length`] against Ψ₁ over the runs with `prefix`.
pub fn half_length_series(runs: &[RunResult], prefix: &str, name: &str) -> Series {
    let s: Vec<(f64, f64)> = runs
        .iter()
        .filter(|r| r.spec.label.starts_with(prefix))
        .filter_map(|r| contact_half_length(r).map(|a| (r.spec.coord("psi1"), a)))
        .collect();
    Series::from_samples(name, "contact half-length (R)", &s)
}
