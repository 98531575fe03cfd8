//! # Which surface carries Ch. 4's change with the point count
//!
//! **Claim.** Ch. 4.4 (size paragraph): "As the number of mass points becomes larger, there is a
//! tendency for a graph to be flattened in the region of large cot γ. … When the model is
//! composed of many mass points, irregularity of the surface of the random lattice diminishes
//! as the size of the disk increases. As a result, β0 can take a stable value in the large
//! cot γ." The text attributes the flattening to the disk's surface. fig4_06 found, from 1600
//! to 6400 points in disk *and* wall together, no flattening resolved but a rise of β (Walton
//! β0 −0.33 → +0.19, mean β at cot γ ≥ 2.5 −0.15 … −0.03 → +0.20 … +0.42), a fall of e (0.70 →
//! 0.54) and a sliding-branch μ0 of 0.12 → 0.18; and `sens_ch4` found the wall's surface to
//! carry μ0 at 1600 points. This study changes one surface at a time.
//!
//! **Cells.** The 2² factorial of the disk's and the wall's point counts, 1600 or 6400
//! (`shared::factorial` with factors **D** the disk, **W** the wall): `sz` (1600 + 1600),
//! `szD` (6400-point disk on the 1600-point wall), `szW` (1600-point disk on the 6400-point
//! wall), `szDW` (6400 + 6400). Everything else is fig4_06's scene (`shared::ch4::scene`: its
//! reading, `SurfaceReading::PRESENT`, the one in which the change was measured), with one
//! change that the comparison needs: **l_th is held fixed**. Eq 1.16 sets the threshold to "the
//! mean natural length of the disk's springs", which halves from 1600 to 6400 points, so
//! changing the disk would change the contact law's range as well as its surface. Every cell of
//! sample s uses l_th = the mean natural bond length of sample s's 1600-point disk (the value
//! the `sz` cell's default would take; [`l_th_1600`]), so `sz` is fig4_06's main scene with
//! l_th written out, and within a sample only the surfaces differ.
//!
//! **Time step.** Velocity Verlet at Δt = 10⁻³ R/c in every cell (the plan's economy,
//! `shared::ch4::DT`). fig4_06's 6400 + 6400 series needs 2.5·10⁻⁴ R/c because its l_th halves
//! and the force's jump at the cut-off, a0V0 e^(−a0 l_th), grows ≈ 600× (`fig4_06::LARGE_DT`);
//! with l_th fixed at the 1600-point value the jump is the 1600-point scene's. The 6400-point
//! bodies' highest frequency is ≈ 2× the 1600-point ones' (bond length halved at the same
//! sound speed), ω Δt ≈ 0.1 — inside velocity Verlet's stability limit of 2 by 20×. The energy
//! error of each cell is a value of the case (`max_energy_error_<cell>`) and every run is
//! stopped by the energy check at 1 %.
//!
//! **Samples.** Common random numbers: sample s has scene seed `lattice_seed(s)` in every cell
//! (the same seeds as fig4_06's main series), so the effects are paired; an effect uses the
//! (angle, sample) pairs completed in all four cells, and its se is the harness's bootstrap over
//! samples.
//!
//! **Quantities,** per cell (`shared::ch4::quantities`): `e_plateau`, `beta0_plateau`,
//! `beta0_fit`, `mu0_slope`, and `spread` (the noise-corrected spread of the per-angle mean β
//! over cot γ ≥ 2.5, signed root, `shared::ch4::spread_signed`: fig4_06's "flattened"). Effects
//! (Σ c·y / 2): `effect_D_<q>` (the disk's point count), `effect_W_<q>` (the wall's),
//! `effect_DW_<q>` (their interaction). The text's attribution is the entry
//! `effect_D_spread` ≤ 0 (the disk's refinement flattens the large-cot β).
//!
//! **Fidelities.** quick: `sz` and `szD` at cot γ = 3.33 and 10, 2 samples (8 impacts, of which
//! 4 with the 6400-point disk), where `effect_D_<q>` is szD − sz on the 1600-point wall: a check
//! that the plan builds, runs and reduces; nothing is resolved. full: the 4 cells × `sens_ch4`'s 8 angles (cot γ = 0.25 … 10) × 16 samples (512
//! impacts; 1.08, 2.35, 2.69 and 3.51 s of CPU for `sz`, `szD`, `szW`, `szDW`, measured on
//! 2026-12-22, ≈ 20 min on two cores). Raise `--samples` as the cache allows.
//!
//! **Reference data:** `reference-data/size_ch4.json`.

use super::shared::ch4::{self, paired, quantities, spread_signed, Quantities};
use super::shared::factorial::{self, contrasts, effect, subsets, Factor};
use crate::harness::{
    Bar, BarChart, FailureBound, Fidelity, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult,
    RunSpec,
};
use crate::scene::presets;
use crate::scene::spec::{build_lattice, InteractionSpec, SceneSpec};
use std::collections::BTreeMap;

/// The case.
pub struct Case;

/// The factors of the 2² factorial: (letter, what it switches).
pub const FACTORS: [Factor; 2] = [('D', "disk: 6400 points (1600)"), ('W', "wall: 6400 points (1600)")];
/// The larger point count.
const LARGE: usize = 6400;
/// tan γ at quick fidelity: cot γ = 3.33 and 10 (two plateau angles: a spread needs two).
const TANS_QUICK: [f64; 2] = [0.3, 0.1];
/// CPU seconds of one impact per cell at full fidelity: the mean wall time of each cell's 128
/// cached full runs (2026-12-22, one thread beside a second job).
const CPU_S: [(&str, f64); 4] = [("sz", 1.08), ("szD", 2.35), ("szW", 2.69), ("szDW", 3.51)];
/// The quantities reported per cell (`shared::ch4::Quantities` and the spread).
const QUANTITIES: [&str; 5] = ["e_plateau", "beta0_plateau", "beta0_fit", "mu0_slope", "spread"];

/// The label prefix of the cell with factors `on`.
fn cell(on: &str) -> String {
    format!("sz{on}")
}

fn tans(fidelity: Fidelity) -> &'static [f64] {
    match fidelity {
        Fidelity::Quick => &TANS_QUICK,
        Fidelity::Full => &super::sens_ch4::TANS_FULL,
    }
}

fn cells(fidelity: Fidelity) -> Vec<String> {
    match fidelity {
        Fidelity::Quick => vec!["".into(), "D".into()],
        Fidelity::Full => subsets(&FACTORS),
    }
}

/// Samples per cell and angle: quick 2, full 16.
fn samples(cfg: &RunConfig) -> u64 {
    super::shared::samples(cfg, 2, 16)
}

/// The mean natural bond length of the 1600-point disk of scene seed `seed`: the l_th that
/// Eq 1.16 gives fig4_06's main scene (`spec.rs` takes the built disk's `spacing`), R.
pub fn l_th_1600(seed: u64) -> Option<f64> {
    let scene = ch4::scene(1.0, ch4::POINTS, ch4::DELTA, seed);
    let mut rng = crate::initial::rng_for(crate::initial::sample_seed(seed, 0));
    build_lattice(&scene.bodies[0].lattice, &mut rng).ok().map(|l| l.spacing)
}

/// The scene of cell `on` at `tan`, seed `seed`, threshold `l_th`.
fn scene(on: &str, tan: f64, seed: u64, l_th: f64) -> SceneSpec {
    let n = |f: char| if on.contains(f) { LARGE } else { ch4::POINTS };
    let mut s = presets::oblique_ch4_centred(tan.atan(), ch4::V_N, n('D'), n('W'), ch4::DELTA, seed);
    s.integrator = ch4::METHOD;
    s.dt = ch4::DT;
    for i in &mut s.interactions {
        if let InteractionSpec::SurfaceContact { l_th: l, .. } = i {
            *l = Some(l_th);
        }
    }
    s
}

/// The spread of the per-angle mean β over cot γ ≥ 2.5 of the runs `prefix`.
fn spread(runs: &[RunResult], prefix: &str) -> Option<f64> {
    let s = ch4::series(runs, prefix, "beta", prefix, "β");
    let far: Vec<f64> = s.points.iter().map(|p| p.x).filter(|x| *x >= ch4::E_RANGE.0 - 1e-9).collect();
    spread_signed(&s, &far)
}

/// Every quantity of the runs `prefix`.
fn all_quantities(runs: &[RunResult], prefix: &str) -> (Quantities, BTreeMap<&'static str, f64>) {
    let q = quantities(runs, prefix);
    let mut m = BTreeMap::new();
    for name in QUANTITIES {
        let v = if name == "spread" { spread(runs, prefix) } else { q.get(name) };
        if let Some(v) = v {
            m.insert(name, v);
        }
    }
    (q, m)
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "size_ch4"
    }

    fn title(&self) -> &'static str {
        "Which surface carries Ch. 4's change with the point count: disk and wall sizes crossed, l_th fixed"
    }

    fn claim(&self) -> &'static str {
        "Ch. 4.4: the large-cot β flattens as the disk's surface irregularity diminishes with its point count; the disk's and the wall's point counts, crossed at fixed l_th, separate the two surfaces' parts."
    }

    fn pool(&self) -> Option<&'static str> {
        Some(ch4::POOL)
    }

    fn failure_bound(&self, runs: usize) -> FailureBound {
        FailureBound::all(
            runs,
            "a study of sizes in which the 6400-point bodies fail the energy or penetration checks on some lattices \
             (fig4_06's n6400 series: 220 of 1400); each cell's failures are reported (`failed_<cell>`) and an \
             effect uses only the (angle, sample) pairs completed in all four cells",
        )
    }

    fn full_cost_estimate_s(&self) -> Option<f64> {
        let cfg = RunConfig::new(Fidelity::Full);
        let per = (tans(Fidelity::Full).len() as u64 * samples(&cfg)) as f64;
        Some(CPU_S.iter().map(|(_, s)| s * per).sum())
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut out = Vec::new();
        let l_th: Vec<Option<f64>> = (0..samples(cfg)).map(|s| l_th_1600(ch4::seed(cfg, s))).collect();
        for on in cells(cfg.fidelity) {
            for &t in tans(cfg.fidelity) {
                for (s, l) in l_th.iter().enumerate() {
                    let seed = ch4::seed(cfg, s as u64);
                    // A 1600-point disk that cannot be built gives no l_th: every cell of the
                    // sample then fails alike, on the scene's check of l_th.
                    let l = l.unwrap_or(f64::NAN);
                    out.push(ch4::run(&cell(&on), t, s as u64, scene(&on, t, seed, l)));
                }
            }
        }
        out
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let cells = cells(cfg.fidelity);
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "cot γ".into(),
                y_label: "β".into(),
                series: cells.iter().map(|c| cell(c)).collect(),
                ..Default::default()
            },
            ..Default::default()
        };
        // Every cell on the (angle, sample) pairs completed in all of them.
        let names: Vec<String> = cells.iter().map(|c| cell(c)).collect();
        let mut common: Vec<RunResult> = runs.iter().filter(|r| names.iter().any(|n| ch4::is(r, n))).cloned().collect();
        for n in &names[1..] {
            let both = paired(&common, &names[0], n);
            let keep: std::collections::BTreeSet<(u64, u64)> =
                both.iter().map(|r| (r.spec.coord("tan").to_bits(), r.spec.coord("sample") as u64)).collect();
            common.retain(|r| keep.contains(&(r.spec.coord("tan").to_bits(), r.spec.coord("sample") as u64)));
        }
        let own: BTreeMap<String, (Quantities, BTreeMap<&str, f64>)> =
            cells.iter().map(|c| (c.clone(), all_quantities(&common, &cell(c)))).collect();
        for (c, (q, m)) in &own {
            for (name, v) in m {
                out.values.insert(format!("{name}_{}", cell(c)), *v);
            }
            if let (None, Some(err)) = (q.beta0_fit, &q.fit_error) {
                out.notes.push(format!("{}: Walton's Eq 4.3 does not fit: {err}", cell(c)));
            }
        }
        // Factorial effects (full fidelity: all four cells).
        let sub = subsets(&FACTORS);
        let mut bars: BTreeMap<&str, Vec<Bar>> = BTreeMap::new();
        if sub.iter().all(|s| own.contains_key(s)) {
            for (key, what) in contrasts(&FACTORS) {
                for name in QUANTITIES {
                    if let Some(v) = effect(&key, &sub, |s| own[s].1.get(name).copied()) {
                        out.values.insert(format!("effect_{key}_{name}"), v);
                        bars.entry(name).or_default().push(Bar { label: what.clone(), value: v, se: None });
                    }
                }
            }
        } else if own.contains_key("") && own.contains_key("D") {
            // Quick: the disk's effect on the 1600-point wall alone (the 2² contrast at W = 1600).
            for name in QUANTITIES {
                if let (Some(a), Some(b)) = (own["D"].1.get(name), own[""].1.get(name)) {
                    out.values.insert(format!("effect_D_{name}"), a - b);
                }
            }
            out.notes
                .push("Quick: effect_D_* is szD − sz on the 1600-point wall (the wall's cells run at full).".into());
        }
        for (name, b) in bars {
            out.bars.push(BarChart {
                name: name.into(),
                quantity: format!("effect on {name}"),
                bars: b,
                marks: vec![],
            });
        }
        // Series, failures and energy errors per cell (over all its runs).
        let mut failed_total = 0;
        for c in &cells {
            let name = cell(c);
            let mine: Vec<&RunResult> = runs.iter().filter(|r| ch4::is(r, &name)).collect();
            let (failed, de) = factorial::tally(&mine);
            failed_total += failed;
            out.values.insert(format!("failed_{name}"), failed as f64);
            out.values.insert(format!("max_energy_error_{name}"), de);
            let m = &own[c].1;
            let f = |q: &str| m.get(q).map_or("−".into(), |v| format!("{v:.3}"));
            out.notes.push(format!(
                "{name} ({}-point disk, {}-point wall): e_plateau {}, beta0_plateau {}, beta0_fit {}, mu0_slope {}, \
                 spread {}; {failed} of {} impacts failed; largest energy error {de:.2e}.",
                if c.contains('D') { LARGE } else { ch4::POINTS },
                if c.contains('W') { LARGE } else { ch4::POINTS },
                f("e_plateau"),
                f("beta0_plateau"),
                f("beta0_fit"),
                f("mu0_slope"),
                f("spread"),
                mine.len()
            ));
            out.series.push(ch4::series(&common, &name, "beta", &name, "β"));
        }
        if failed_total == runs.len() {
            return Err(fail("every run failed".into()));
        }
        if let Some(l) = runs.iter().find_map(|r| match &r.spec.job {
            Job::Impact { scene, .. } => scene.interactions.iter().find_map(|i| match i {
                InteractionSpec::SurfaceContact { l_th, .. } => *l_th,
                _ => None,
            }),
            _ => None,
        }) {
            out.notes.push(format!("l_th of sample 0 (its 1600-point disk's mean bond length): {l:.5} R."));
        }
        Ok(out)
    }
}
