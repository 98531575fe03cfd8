//! The run plan of Chapter 4 (oblique impacts of a random-lattice disk on a random-lattice
//! wall), shared by Figs 4.5–4.7 through the run pool [`POOL`]: Fig 4.5 plots e and Figs
//! 4.6/4.7 plot β of the same impacts, so each impact is computed and cached once.
//!
//! **Scene.** `scene::presets::oblique_ch4_centred`: Ch. 4.1's 1600-point random disk
//! (k_a = 1, k_b = 10⁻³) on the 1600-point random 8R × 2R wall (k_a = 10, k_b = 10⁻³, sides
//! fixed), a0 = 300/R, δ = 0.03 R on both surfaces, velocity Verlet at Δt = 10⁻³ R/c (below), started so
//! that the middle of the contact lies at the middle of the wall. Normal speed v_n = 0.1c,
//! tangential speed v_t = v_n tan γ (Ch. 4.3: "γ is ranged from 5.7° to 80.5° while the normal
//! component of velocity is fixed as 0.1c": tan γ = 0.1 … 6, v_t = 0.01 … 0.6c, cot γ = 10 …
//! 1/6). Sample s of base seed b has scene seed 1000 b + s: the disk's and wall's lattices and
//! roughness differ by sample, and the same samples are used at every angle.
//!
//! **Two readings of the surfaces.** The main series [`MAIN`] that the entries of Figs 4.5–4.7
//! judge is the literal reading ("Readings of the text" below; since 2026-12-22): the same scene
//! with `SurfaceReading::literal_ch4` applied, on [`FIXED_LATTICES`] fixed lattices with the disk's
//! roughness redrawn per sample ([`main_plan`]). The series [`PRESENT`] ([`present_plan`]) is the
//! scene as above, the reading every Ch. 4 run used before 2026-12-21: the variant `present` of
//! the figures and the baseline of the Ch. 4.4 variants of fig4_05 and fig4_06.
//!
//! **Integrator (economy `ch4_velocity_verlet`, commit 06a89d8e).** Velocity Verlet at Δt = 10⁻³ R/c
//! ([`METHOD`], [`DT`]) instead of Ch. 4.1's 4th-order symplectic Forest–Ruth at the same step:
//! one force evaluation a step instead of three, ≈ 2.8× less CPU (`restitution bench`,
//! random_1600_disk_wall: 9.1 against 25.8 ns a point-step). Over the quick tier's 108
//! impacts, paired by scene with the Forest–Ruth runs: Δe = −0.004 ± 0.004, Δβ = −0.003 ±
//! 0.016 (mean ± se; per-impact sd 0.043 and 0.17, the per-impact sensitivity of
//! `wp_oblique`), largest relative energy error 7·10⁻⁴ against Forest–Ruth's 2.3·10⁻³ (the
//! force jump at Eq 1.16's threshold costs energy at every crossing, and Forest–Ruth's
//! negative sub-step makes more crossings); every verdict of Figs 4.5–4.7 unchanged.
//! Rejected: velocity Verlet at 3·10⁻³ R/c (≈ 8.5× cheaper; paired Δe = 0.001 ± 0.004, Δβ =
//! 0.009 ± 0.010) and at 2·10⁻³: their energy errors at grazing incidence push fig4_05's
//! `e_error_from_energy` to 0.013 and 0.018, outside its band of 0.01 (Forest–Ruth 0.002,
//! velocity Verlet at 10⁻³ 0.0023). `reproductions/shared/economies.rs` lists this.
//!
//! **Cost.** One 1600 + 1600-point impact takes ≈ 0.4 s of CPU (≈ 12 000 velocity-Verlet
//! steps). The three quick cases together (108 impacts: this plan's 60, fig4_06's 48) took
//! 46 s of summed run time (`restitution run fig4_05 fig4_06 fig4_07 --quick --threads 2`,
//! 24 s elapsed). Full fidelity: this plan 1400 impacts, fig4_05's polar sweep the same again,
//! fig4_06's six 1600-point variants 8400 impacts and its 400-point variant 1400 impacts:
//! ≈ 12 600 impacts, ≈ 1.3 h of CPU at 0.4 s, ≈ 40 min on two free cores.
//!
//! # Readings of the text (written 2026-12-21, before the runs that test them)
//!
//! The surfaces the disk and the wall present to each other rest on choices the text does
//! not make in so many words. Each is listed with every sentence that bears on it (line
//! numbers of the dissertation's text file), the reading those words support — chosen from
//! the words alone, not from which one lands closer to β0 = 0.56 — and what the runs above
//! (commit e7f4e564's full cache) do instead. The literal reading is the one the sensitivity
//! study and the reruns of Figs 4.5–4.7 start from; the present defaults stay as named
//! variants.
//!
//! 1. **The wall's surface and sides.** §1.3 (L315): "we place mass points at the position
//!    (x_i, y_i), where x_i and y_i are uniform random numbers"; §4.1 (L616): "width and the
//!    height of the wall are 8R and 2R", "We adopt the fixed boundary condition for both side
//!    ends of the wall"; §4.4 (L708): "For larger δ, the surface of the rectangle is easy to
//!    collapse". *Literal:* uniform random points only, the surface being the top of the
//!    triangulation's hull; no regular chain, sides not populated at equal spacing; the
//!    hull points of the left and right ends fixed. *Now:* an 81-point top chain at the wall's mean
//!    spacing (0.1 R) and equally spaced sides (`lattice::random_rect`).
//! 2. **The disk's boundary.** §1.3 (L309): "we place mass particles in a circle … After that,
//!    we connect all mass points with nonlinear springs using the Delaunay triangulation
//!    algorithm"; §4.4 (L706): "irregularity of the surface of the random lattice diminishes
//!    as the size of the disk increases". *Literal:* random points only, the full Delaunay
//!    triangulation (`DiskOptions::LITERAL`: no boundary ring, no sliver filter). The text's
//!    own count contradicts it (discrepancy `fig1_2_spring_count`). *Now:* a ring of
//!    round(2√(πn)) points on the circle and the sliver filter.
//! 3. **Roughness.** §1.3 (L345): "we generate normal random numbers whose average value is 0
//!    and then make the initial position of particles on surfaces of both the disk and the wall
//!    deviate with them … δ = 3 × 10⁻² R". *Literal:* every surface point displaced by plain
//!    Gaussian numbers, one per coordinate (isotropic), never redrawn; both surfaces. The
//!    direction is not stated; "the initial position … deviate" reads as the position vector,
//!    so isotropic. Whether natural lengths are taken after the displacement is not stated;
//!    we keep them after it (a stress-free rough body). *Now:* isotropic, but a draw that
//!    would fold a triangle is redrawn (`lattice::roughness`), which truncates the Gaussian.
//! 4. **Sampling.** §1.3 (L309): "(x_i, y_i) = (r_i cos θ_i, r_i sin θ_i), where r_i and θ_i
//!    are uniform random numbers in the range of 0 ≤ r_i ≤ R and 0 ≤ θ_i ≤ 2π". *Literal:*
//!    polar (`Sampling::Polar`), density ∝ 1/r. (App. B's k̂_r = R/√2 and L726's 1 + mR²/I = 3
//!    are a uniform disk's: idealised theory values, not a statement about the lattice.)
//!    *Now:* uniform by area.
//! 5. **The end of a run.** Notation (L78): "t_f time when restitution period terminates";
//!    §4 (L603): e and β from the velocities "before and after collision". Nothing on second
//!    contacts. *Literal:* the first end of contact, as now (`stop.after` = 0); second
//!    contacts are a diagnostic to count (a run continued until 10 R/c pass without contact,
//!    `stop.until_quiet`: `sens_ch4`'s `continued` cells), not part of the reading.
//! 6. **The ensemble.** §4.1 (L616): "All of the data presented in this chapter are obtained
//!    from the average of 100 samples in random numbers to make the roughness of the disk";
//!    §4.3 (L659): "we prepare 100 samples of disk as the initial condition by using 100 sets
//!    of normal random numbers". In Ch. 1–5 "normal random numbers" are the roughness's (the
//!    lattice uses "uniform random numbers"). *Literal:* one disk lattice and one wall lattice
//!    (with its roughness) kept fixed; the disk's roughness redrawn for each of the 100
//!    samples. The text shows one lattice; it gives no between-lattice spread, so the reruns
//!    use at least 5 fixed lattices and report that spread. *Now:* both lattices and both
//!    roughnesses redrawn per sample.
//! 7. **Units of the spring constants.** §4.1 (L616): "k_a = 1.0 × mc²/R² and k_b = 1.0 ×
//!    10⁻³ mc²/R⁴ for the disk … For the wall, we adopt k_a = 1.0 × 10 mc²/R²"; §5.1 (L751):
//!    "c … the one-dimensional velocity of sound". Read together — one unit m c²/R² for both
//!    bodies, and c the one-dimensional sound speed — the words support the bond-length
//!    reading with the disk's bond length for both bodies, as now (`unit_body` = disk;
//!    discrepancy `random_lattice_ka_units`). The wall in its own bond length is the
//!    alternative the sensitivity varies.
//! 8. **The contact force beyond a spring's ends.** §1.3 (L331): "l_s is the distance between
//!    each surface mass point of the disk and its nearest surface spring of the wall, and n^s
//!    is the normal unit vector to the spring". *Literal:* l_s the distance to the spring (the
//!    segment), the force always along the spring's normal, also where the nearest point is
//!    an end. *Now:* beyond an end the force is central from that vertex
//!    (`forces::surface`), which keeps it continuous; the literal force jumps in direction
//!    there, and each option's energy error is to be reported.
//! 9. **The β0 and μ0 estimators.** §4.3 (L663): "broken lines are Eq.(4.3) … The result of
//!    simulation shows that β0 is 0.56 and μ0 is 0.18"; §4.4 (L708): "β approaches the stable
//!    maximum value β0 = 0.56" (printed with δ = 3.0 × 10⁻³ R, a typo for 3.0 × 10⁻² R:
//!    discrepancy `ch4_delta_typo`); §4.4 (L722): "μ0 estimated from the slope in the range
//!    0 ≤ cot γ ≤ 2 in Fig.4.6". *Literal:* μ0 from the slope of β + 1 against cot γ on
//!    0 ≤ cot γ ≤ 2 (Eq 4.3's sliding branch, intercept −1); β0 is not pinned to a method, so
//!    both are reported: `beta0` (the Walton fit of Eq 4.3) and `beta0_plateau` (the mean
//!    over cot γ ≥ 2.5, the range where the text averages e), each with its se.
//!
//! The scene JSON reaches every choice (README, "Scene JSON");
//! `scene::presets::SurfaceReading::literal_ch4` sets the literal reading — 1
//! `random_rect.surface = hull`, 2 `DiskOptions::LITERAL`, 3 `roughness_draw = plain` on both
//! bodies, 4 `sampling = polar`, 6 a fixed scene seed with the disk's `roughness_seed` per
//! sample, 7 `unit_body` = disk (unchanged), 8 `surface_contact.ends = normal` — and
//! `SurfaceReading::PRESENT` the runs above. `examples/ch4_readings.rs` compares them on
//! paired samples.

use crate::harness::{Fidelity, Job, Point, RunConfig, RunResult, RunSpec, Series};
use crate::integrate::Method;
use crate::scene::presets;
use crate::scene::spec::{build_lattice, SceneSpec};
use std::collections::BTreeMap;

/// The run pool of Figs 4.5–4.7.
pub const POOL: &str = "ch4";
/// Normal speed, c (Ch. 4.3).
pub const V_N: f64 = 0.1;
/// Roughness δ, R (Ch. 1.3: "δ = 3 × 10⁻² R").
pub const DELTA: f64 = 0.03;
/// Points in the disk and in the wall (Ch. 4.1).
pub const POINTS: usize = 1600;
/// The cot γ range over which e is averaged for Eq 4.3 (Ch. 4.3: "e = 0.8 which is the
/// approximate mean value of e in the range 2.5 ≤ cot γ ≤ 6").
pub const E_RANGE: (f64, f64) = (2.5, 6.0);
/// Label prefix of the main series, the one the entries of Figs 4.5–4.7 judge: the literal
/// reading ([`LITERAL`], "Readings of the text" below; since 2026-12-22).
pub const MAIN: &str = LITERAL;
/// Label prefix of the present reading's series (`SurfaceReading::PRESENT`: the rough random
/// disk of 1600 points as every Ch. 4 run was built before 2026-12-21), kept as the named
/// variant `present` (`shared::PRESENT_NAME`); the Ch. 4.4 variants of fig4_05 and fig4_06 (polar sampling,
/// smooth, triangular, δ, size, square) are built on it and compared with it.
pub const PRESENT: &str = "rough";

/// tan γ of the angle grid. Quick: ten angles from 5.7° to 80.5°, five of them at cot γ ≥ 2.5
/// (the e average and the large-cot region) and four at cot γ ≤ 1 (Walton's sliding branch).
pub fn tans(fidelity: Fidelity) -> Vec<f64> {
    match fidelity {
        Fidelity::Quick => vec![0.1, 0.15, 0.2, 0.25, 0.3, 0.5, 1.0, 2.0, 4.0, 6.0],
        Fidelity::Full => vec![0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0],
    }
}

/// Samples per angle of the main series: quick 6, full 100 (Ch. 4.3: "100 samples").
pub fn samples(cfg: &RunConfig) -> u64 {
    super::samples(cfg, 6, 100)
}

/// Scene seed of sample `s` ([`super::lattice_seed`]).
pub use super::lattice_seed as seed;

/// The integrator of the plan's impacts: velocity Verlet (economy `ch4_velocity_verlet`, see the module doc).
pub const METHOD: Method = Method::VelocityVerlet;
/// CPU seconds of one 1600 + 1600-point impact with [`METHOD`] at [`DT`] (the quick tier's
/// 108 impacts, commit 06a89d8e: 46 s of summed run time); the cases' full-cost estimates use it.
pub const IMPACT_CPU_S: f64 = 0.43;
/// CPU seconds of one impact of the literal reading's series ([`main_plan`]; fig4_05's full
/// cache, 2026-12-22: 2362.9 s for 1400 impacts): its hull-topped wall and ringless disk make
/// the contact search ≈ 4× dearer than the present reading's.
pub const LITERAL_IMPACT_CPU_S: f64 = 1.69;
/// The time step of the plan's impacts, R/c (the dissertation's, Ch. 4.1: "Δt ≃ 10⁻³ R/c").
pub const DT: f64 = 1e-3;

/// The Ch. 4 scene at tan γ = `tan` with `points` points in disk and wall, roughness `delta`,
/// integrated with [`METHOD`] at [`DT`].
pub fn scene(tan: f64, points: usize, delta: f64, seed: u64) -> SceneSpec {
    let mut s = presets::oblique_ch4_centred(tan.atan(), V_N, points, points, delta, seed);
    s.integrator = METHOD;
    s.dt = DT;
    s
}

/// Fixed lattices of the fixed-lattice readings (Ch. 4 shows one; at least 5 give the
/// between-lattice spread).
pub const FIXED_LATTICES: u64 = 5;
/// Sample index whose seed is fixed lattice 0's (`lattice_seed(500 + k)`, as the probe
/// `examples/ch4_readings.rs`).
const LATTICE_BASE: u64 = 500;

/// The Ch. 4 scene of sample `s` at `tan` under `reading`: [`scene`] with the sample's seed, the
/// reading applied; a fixed-lattice reading uses lattice s mod [`FIXED_LATTICES`] (scene seed
/// `lattice_seed(500 + k)`) and draws the disk's roughness from the sample's seed.
pub fn scene_read(cfg: &RunConfig, reading: &presets::SurfaceReading, tan: f64, s: u64) -> SceneSpec {
    let mut scene = scene(tan, POINTS, DELTA, seed(cfg, s));
    let mut reading = *reading;
    if reading.fixed_lattice.is_some() {
        reading.fixed_lattice = Some(seed(cfg, LATTICE_BASE + s % FIXED_LATTICES));
    }
    reading.apply(&mut scene, seed(cfg, s));
    scene
}

/// Label prefix of the literal reading's series (`presets::SurfaceReading::literal_ch4`; the
/// `lit` cell of `sens_ch4`, whose runs it shares).
pub const LITERAL: &str = "lit";

/// The main series: the literal reading at every angle of [`tans`] × [`samples`], Figs 4.5–4.7
/// on the reading the text's words support ("Readings of the text" above).
pub fn main_plan(cfg: &RunConfig) -> Vec<RunSpec> {
    let reading = presets::SurfaceReading::literal_ch4(0);
    let mut runs = vec![];
    for &t in &tans(cfg.fidelity) {
        for s in 0..samples(cfg) {
            runs.push(run(LITERAL, t, s, scene_read(cfg, &reading, t, s)));
        }
    }
    runs
}

/// A run of `scene` labelled `{prefix}_t{tan}_s{s}`, with coordinates tan, cot, sample and
/// the start x0 (to locate the contact on the wall).
pub fn run(prefix: &str, tan: f64, s: u64, scene: SceneSpec) -> RunSpec {
    let x0 = scene.bodies[0].position[0];
    let coords = BTreeMap::from([
        ("tan".into(), tan),
        ("cot".into(), 1.0 / tan),
        ("sample".into(), s as f64),
        ("x0".into(), x0),
    ]);
    RunSpec { label: format!("{prefix}_t{tan}_s{s}"), coords, job: Job::impact(scene) }
}

/// The present reading's series ([`PRESENT`]): the rough 1600-point disk as built before
/// 2026-12-21, at every angle of [`tans`], [`samples`] each.
pub fn present_plan(cfg: &RunConfig) -> Vec<RunSpec> {
    let mut runs = vec![];
    for &t in &tans(cfg.fidelity) {
        for s in 0..samples(cfg) {
            runs.push(run(PRESENT, t, s, scene(t, POINTS, DELTA, seed(cfg, s))));
        }
    }
    runs
}

/// Whether `runs` hold any run of series `prefix` ([`is`]).
pub fn has(runs: &[RunResult], prefix: &str) -> bool {
    runs.iter().any(|r| is(r, prefix))
}

/// The runs of series `prefix` among `runs` (cloned), for a reduction of one series alone.
pub fn only(runs: &[RunResult], prefix: &str) -> Vec<RunResult> {
    runs.iter().filter(|r| is(r, prefix)).cloned().collect()
}

/// The runs of each of a set of series, selected in one pass over the runs (run order kept
/// within a series): a reduction that filters several series many times (once per bootstrap
/// replicate, 200 of them) filters each series' runs instead of all of them.
pub struct BySeries {
    map: BTreeMap<String, Vec<RunResult>>,
}

impl BySeries {
    /// The runs of each series in `prefixes` among `runs` ([`is`]).
    pub fn new(runs: &[RunResult], prefixes: &[&str]) -> Self {
        let mut map: BTreeMap<String, Vec<RunResult>> = prefixes.iter().map(|p| (p.to_string(), vec![])).collect();
        for r in runs {
            for p in prefixes {
                if is(r, p) {
                    map.get_mut(*p).expect("listed").push(r.clone());
                }
            }
        }
        Self { map }
    }

    /// The runs of series `prefix`; panics if it was not listed (a programming error: an
    /// unlisted series would silently have no runs).
    pub fn get(&self, prefix: &str) -> &[RunResult] {
        self.map.get(prefix).unwrap_or_else(|| panic!("series `{prefix}` was not selected")).as_slice()
    }
}

/// Whether a run belongs to the series `prefix` (`rough` matches `rough_t…`, not `rough2_…`).
pub fn is(r: &RunResult, prefix: &str) -> bool {
    r.spec.label.strip_prefix(prefix).is_some_and(|rest| rest.starts_with("_t"))
}

/// (cot γ, observable) of every successful run of series `prefix`.
pub fn samples_of(runs: &[RunResult], prefix: &str, obs: &str) -> Vec<(f64, f64)> {
    runs.iter().filter(|r| is(r, prefix)).filter_map(|r| r.get(obs).map(|v| (r.spec.coord("cot"), v))).collect()
}

/// The series of `obs` against cot γ for runs `prefix` (mean, sd, se over samples).
pub fn series(runs: &[RunResult], prefix: &str, obs: &str, name: &str, quantity: &str) -> Series {
    Series::from_samples(name, quantity, &samples_of(runs, prefix, obs))
}

/// e averaged over cot γ in [`E_RANGE`] for runs `prefix`: each lattice sample's mean over
/// those angles, then mean, sd and se over the samples (a lattice gives high or low e at
/// every angle, so the impacts of one sample are not independent).
pub fn e_plateau(runs: &[RunResult], prefix: &str) -> Option<Point> {
    let (lo, hi) = E_RANGE;
    let mut by_sample: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
    for r in runs.iter().filter(|r| is(r, prefix)) {
        let c = r.spec.coord("cot");
        if let (true, Some(e)) = (c >= lo && c <= hi, r.get("e")) {
            by_sample.entry(r.spec.coord("sample") as u64).or_default().push(e);
        }
    }
    let means: Vec<f64> = by_sample.values().map(|v| v.iter().sum::<f64>() / v.len() as f64).collect();
    Point::reduce(0.5 * (lo + hi), &means)
}

/// The impacting disk's I/(M R²) (about its centre of mass, unit point masses, R = 1) for
/// each distinct sample of series `prefix`, rebuilt from the run's scene exactly as
/// `SceneSpec::build` draws it (lattice seed `sample_seed(scene seed, 0)`).
pub fn disk_inertia(runs: &[RunResult], prefix: &str) -> Vec<f64> {
    let mut seen = BTreeMap::new();
    for r in runs.iter().filter(|r| is(r, prefix)) {
        let Job::Impact { scene, .. } = &r.spec.job else { continue };
        if seen.contains_key(&scene.seed) {
            continue;
        }
        let Some(i) = lattice_inertia(&scene.bodies[0].lattice, scene.seed) else { continue };
        seen.insert(scene.seed, i);
    }
    seen.into_values().collect()
}

/// I/(M R²) of the lattice `lattice` drawn with scene seed `seed`, computed once per process
/// for each (lattice, seed): it depends on nothing else, and the bootstrap's replicates reduce
/// the same runs 200 times.
fn lattice_inertia(lattice: &crate::scene::spec::LatticeSpec, seed: u64) -> Option<f64> {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    static MEMO: OnceLock<Mutex<HashMap<(String, u64), Option<f64>>>> = OnceLock::new();
    let key = (serde_json::to_string(lattice).expect("lattices serialise"), seed);
    let memo = MEMO.get_or_init(Default::default);
    if let Some(v) = memo.lock().expect("memo lock").get(&key) {
        return *v;
    }
    let mut rng = crate::initial::rng_for(crate::initial::sample_seed(seed, 0));
    let v = build_lattice(lattice, &mut rng).ok().map(|lat| {
        let n = lat.points.len() as f64;
        let (cx, cy) = lat.points.iter().fold((0.0, 0.0), |(a, b), p| (a + p[0] / n, b + p[1] / n));
        let i: f64 = lat.points.iter().map(|p| (p[0] - cx).powi(2) + (p[1] - cy).powi(2)).sum();
        i / n
    });
    memo.lock().expect("memo lock").insert(key, v);
    v
}

/// The disk centre's x at the first and last contact of a run: x_s = x0 + v_x t_start (free
/// flight), x_e = x_s + ½(v_x + v_x')(t_end − t_start).
pub fn contact_span(r: &RunResult) -> Option<(f64, f64)> {
    let (vb, va) = (r.get("vx_before")?, r.get("vx_after")?);
    let (ts, te) = (r.get("t_start")?, r.get("t_end")?);
    let xs = r.spec.coord("x0") + vb * ts;
    Some((xs, xs + 0.5 * (vb + va) * (te - ts)))
}

/// Largest |x| of the disk centre at first or last contact over all successful runs.
pub fn contact_x_max(runs: &[RunResult]) -> f64 {
    runs.iter().filter_map(contact_span).map(|(a, b)| a.abs().max(b.abs())).fold(0.0, f64::max)
}

/// The smallest distance from the body's centre at first or last contact to the wall's fixed
/// x ends at ±`half` ([`contact_x_max`]), or `None` if no run has a contact window.
pub fn contact_margin(runs: &[RunResult], half: f64) -> Option<f64> {
    runs.iter().any(|r| contact_span(r).is_some()).then(|| half - contact_x_max(runs))
}

/// Labels and reasons of the failed runs.
pub fn failures(runs: &[RunResult]) -> Vec<String> {
    runs.iter().filter_map(|r| r.result.as_ref().err().map(|e| format!("{}: {e}", r.spec.label))).collect()
}

/// Sum of the runs' own wall times, s, and their count, for series `prefix`.
pub fn cost(runs: &[RunResult], prefix: &str) -> (f64, usize) {
    let v: Vec<f64> = runs.iter().filter(|r| is(r, prefix)).map(|r| r.wall_s).collect();
    (v.iter().sum(), v.len())
}

/// What Eq 4.3 is fitted with, and the fit.
pub struct WaltonFit {
    /// e used in Eq 4.3: the mean e on [`E_RANGE`].
    pub e: f64,
    /// 1 + MR²/I of the actual disks (mean I over the samples' lattices).
    pub k: f64,
    /// I/(MR²) of the actual disks, mean over samples.
    pub inertia: f64,
    /// The fit of `fit::theory_fits::walton` (or why it failed).
    pub fit: Result<crate::fit::Fit, String>,
}

/// Eq 4.3 fitted to the per-angle mean β of the series `beta` (runs `prefix`), weighted by
/// the standard errors of the means, with e = the mean e on [`E_RANGE`] and the disks'
/// own inertia factor.
pub fn walton_fit(runs: &[RunResult], prefix: &str, beta: &Series) -> Result<WaltonFit, String> {
    let e = e_plateau(runs, prefix).ok_or("no run at 2.5 ≤ cot γ ≤ 6")?.mean;
    let inertia = disk_inertia(runs, prefix);
    let i = inertia.iter().sum::<f64>() / inertia.len().max(1) as f64;
    let k = crate::theory::walton::inertia_factor(1.0, i, 1.0).map_err(|err| err.to_string())?;
    let (cot, (b, se)): (Vec<f64>, (Vec<f64>, Vec<f64>)) =
        beta.points.iter().map(|p| (p.x, (p.mean, p.se.unwrap_or(f64::NAN)))).unzip();
    let sigma = se.iter().all(|s| s.is_finite() && *s > 0.0).then_some(se.as_slice());
    let fit = crate::fit::theory_fits::walton(&cot, &b, sigma, &vec![e; cot.len()], Some(k), None)
        .map_err(|err| err.to_string());
    Ok(WaltonFit { e, k, inertia: i, fit })
}

/// Angles of the sliding-branch slope fit (cot γ = 2, 1, 0.5, 0.25: "0 ≤ cot γ ≤ 2", Ch. 4.4).
pub const SLOPE_TANS: [f64; 4] = [0.5, 1.0, 2.0, 4.0];

/// Weighted least squares through the origin of Eq A.10, β + 1 = μ0 (1 + e) k cot γ, over
/// the points of `s` at the cot γ of [`SLOPE_TANS`]: (μ0, stderr).
pub fn slope_mu0(s: &Series, e: f64, k: f64) -> Option<(f64, f64)> {
    let pts: Vec<&Point> =
        s.points.iter().filter(|p| SLOPE_TANS.iter().any(|t| (p.x * t - 1.0).abs() < 1e-9)).collect();
    let w = |p: &Point| p.se.filter(|s| *s > 0.0).map(|s| 1.0 / (s * s));
    let ws: Option<Vec<f64>> = pts.iter().map(|p| w(p)).collect();
    let ws = ws?;
    if pts.len() < 2 {
        return None;
    }
    let x: Vec<f64> = pts.iter().map(|p| (1.0 + e) * k * p.x).collect();
    let y: Vec<f64> = pts.iter().map(|p| p.mean + 1.0).collect();
    let sxx: f64 = ws.iter().zip(&x).map(|(w, x)| w * x * x).sum();
    let sxy: f64 = ws.iter().zip(&x).zip(&y).map(|((w, x), y)| w * x * y).sum();
    let mu = sxy / sxx;
    let chi2: f64 = ws.iter().zip(&x).zip(&y).map(|((w, x), y)| w * (y - mu * x).powi(2)).sum();
    let birge = (chi2 / (pts.len() - 1) as f64).sqrt().max(1.0);
    Some((mu, birge / sxx.sqrt()))
}

/// The four quantities of the sensitivity studies for the runs of one label prefix: the
/// estimators of Figs 4.5–4.6 (module doc, choice 9).
#[derive(Clone, Debug, Default)]
pub struct Quantities {
    /// Each sample's mean e on [`E_RANGE`], then the mean ([`e_plateau`]).
    pub e_plateau: Option<f64>,
    /// The mean β over cot γ ≥ 2.5.
    pub beta0_plateau: Option<f64>,
    /// β0 of Walton's Eq 4.3 ([`walton_fit`]).
    pub beta0_fit: Option<f64>,
    /// μ0 from the sliding branch ([`slope_mu0`]).
    pub mu0_slope: Option<f64>,
    /// Why Walton's fit failed, if it did.
    pub fit_error: Option<String>,
}

impl Quantities {
    /// The quantity named `q` (`e_plateau`, `beta0_plateau`, `beta0_fit`, `mu0_slope`).
    pub fn get(&self, q: &str) -> Option<f64> {
        match q {
            "e_plateau" => self.e_plateau,
            "beta0_plateau" => self.beta0_plateau,
            "beta0_fit" => self.beta0_fit,
            "mu0_slope" => self.mu0_slope,
            _ => None,
        }
    }
}

/// The quantities of the runs `prefix` among `runs`.
pub fn quantities(runs: &[RunResult], prefix: &str) -> Quantities {
    let beta = series(runs, prefix, "beta", prefix, "β");
    let far: Vec<f64> =
        samples_of(runs, prefix, "beta").into_iter().filter(|(c, _)| *c >= E_RANGE.0 - 1e-9).map(|(_, b)| b).collect();
    let mut q = Quantities {
        e_plateau: e_plateau(runs, prefix).map(|p| p.mean),
        beta0_plateau: (!far.is_empty()).then(|| far.iter().sum::<f64>() / far.len() as f64),
        ..Default::default()
    };
    match walton_fit(runs, prefix, &beta) {
        Ok(w) => {
            q.mu0_slope = slope_mu0(&beta, w.e, w.k).map(|m| m.0);
            match w.fit {
                Ok(f) => q.beta0_fit = Some(f.params[1].value),
                Err(err) => q.fit_error = Some(err),
            }
        }
        Err(err) => q.fit_error = Some(err),
    }
    q
}

/// The runs of series `a` and `b` at the (angle, sample) pairs completed in both (paired
/// effects, `shared::factorial::paired`).
pub fn paired(runs: &[RunResult], a: &str, b: &str) -> Vec<RunResult> {
    super::factorial::paired(runs, is, |r| (r.spec.coord("tan").to_bits(), r.spec.coord("sample") as u64), a, b)
}

/// The spread of the per-angle mean β of `s` over the angles `angles` (cot γ), noise-corrected:
/// v = sd² − ⟨se²⟩, the part of the variance between the angles' means that their standard
/// errors do not explain (`harness::bootstrap::excess_variance`). Ch. 4.4's "flattened" made
/// operational (fig4_06, `beta_flattens_with_n`).
pub fn spread_excess(s: &Series, angles: &[f64]) -> Option<f64> {
    let pts: Vec<&Point> = s.points.iter().filter(|p| angles.contains(&p.x)).collect();
    let m: Vec<f64> = pts.iter().map(|p| p.mean).collect();
    let se: Vec<f64> = pts.iter().filter_map(|p| p.se).collect();
    crate::harness::bootstrap::sd(&m).map(|sd| crate::harness::bootstrap::excess_variance(sd, &se))
}

/// [`spread_excess`] as a signed root sign(v)·√|v|: a change between two spreads is taken between
/// these, which keep their noise where a spread is unresolved (both floored to 0 would make a
/// "change" of exactly 0 with no error).
pub fn spread_signed(s: &Series, angles: &[f64]) -> Option<f64> {
    spread_excess(s, angles).map(|v| v.signum() * v.abs().sqrt())
}
