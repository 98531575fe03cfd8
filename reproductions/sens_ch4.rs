//! # Sensitivity of Ch. 4's e, β0 and μ0 to the choices the text leaves open
//!
//! **Claim.** Under the reading of Ch. 4 its words support (`shared::ch4`, "Readings of the
//! text", written before these runs), the rough random disk on the random wall gives Ch. 4.3's
//! "e = 0.8 which is the approximate mean value of e in the range 2.5 ≤ cot γ ≤ 6", "β0 is
//! 0.56 and μ0 is 0.18". The study measures how far each unstated choice moves e, β0 and μ0
//! from that reading, so that the gap between our Figs 4.5–4.7 and the text is attributed to
//! named choices, with standard errors.
//!
//! **Cells.** Each cell is a [`SurfaceReading`] applied to the Ch. 4 scene of `shared::ch4`
//! (1600 + 1600 points, v_n = 0.1 c, δ = 0.03 R, velocity Verlet at 10⁻³ R/c). The literal
//! reading `lit` (`SurfaceReading::literal_ch4`); each choice switched alone to the value the
//! earlier runs used: `wall_chain` (1: the populated chain wall, keeping the literal
//! `normal` ends), `uniform` (4), `redrawn` (6: both lattices redrawn per sample), `vertex`
//! (8); and the full two-level factorial 2⁴ of four factors, `f` followed by the factors
//! switched on (`fA` … `fABCD`; no factor is `lit`):
//! - **A** the chain wall *with* vertex ends (choices 1 + 8 together: on the chain wall the
//!   literal `normal` ends fail the energy check in 32 of 80 probe impacts, so the chain is
//!   only measurable with them);
//! - **B** the disk's boundary ring and sliver filter (2);
//! - **C** redrawn folding roughness draws (3);
//! - **D** the wall's spring constants in its own bond length (7).
//!
//! The four were chosen before this case ran, from the paired probe of commit ba1805b6
//! (`cargo run --release --example ch4_readings -- 16 4 0.1,0.2,0.3,1,2`, 16 samples): A, C
//! and D are the three that moved a quantity by more than two se (A: sliding-branch β
//! +0.81 ± 0.06; C: β on cot γ ≥ 2.5 −0.63 ± 0.39 and on the chain wall −0.26 in the sliding
//! branch; D: e +0.116 ± 0.048), and B has the largest remaining effect on β at cot γ ≥ 2.5
//! (−0.36 ± 0.34; uniform sampling −0.12, all redrawn −0.08, vertex ends 0.000). Choice 5
//! (the end of a run) is the same in every reading; choice 9 (the estimator) is a column, not a
//! cell. `present` switches 1, 2, 3, 4, 6 and 8 together (every cell of Figs 4.5–4.7's
//! committed runs): with `lit` it brackets the whole change.
//!
//! **Choice 5, the end of a run.** `continued` is `lit` and `present_continued` is `present`
//! with every run continued until [`QUIET`] = 10 R/c (≈ 2 flexural periods of the wall) have
//! passed without any contact force (`stop.until_quiet`), so that a second touch of the spinning
//! disk on the still-vibrating wall enters e and β; their Δ are taken from `lit` and `present`
//! on the same samples. Each reports how many impacts touch again
//! (`recontact_fraction_<cell>`) and the later contacts' normal impulse as a fraction of the
//! first's (`recontact_impulse_ratio_<cell>`). The reading is unchanged: the text's "before and
//! after collision" is the first contact's (`shared::ch4`, choice 5); this measures what that
//! leaves out.
//!
//! **Samples (common random numbers).** Sample s has seed `lattice_seed(s)`; a fixed-lattice
//! cell uses lattice s mod 5 (`shared::ch4::scene_read`, scene seed `lattice_seed(500 + k)`) and draws
//! the disk's roughness from the sample's seed, and every cell uses the same samples, so the
//! effects are paired. An effect Δ = cell − `lit` is computed on the (angle, sample) pairs that
//! completed in both cells. Its standard error is the harness's bootstrap over the samples,
//! resampled jointly across cells and angles (`harness::bootstrap`), which keeps the pairing.
//!
//! **Quantities** (the estimators of Figs 4.5–4.6): `e_plateau` (each sample's mean e on
//! 2.5 ≤ cot γ ≤ 6, then the mean; `shared::ch4::e_plateau`), `beta0_plateau` (mean β over
//! cot γ ≥ 2.5, fig4_06's estimator of "the stable maximum value β0"), `beta0_fit` (β0 of
//! Walton's Eq 4.3 fitted to the per-angle means with that e and the disks' own inertia factor,
//! `shared::ch4::walton_fit`), `mu0_slope` (μ0 from the sliding branch, Eq A.10, on cot γ =
//! 0.25 … 2, `shared::ch4::slope_mu0`). Factorial effects: for a contrast c (a factor's sign, or
//! the product of two factors' signs, ±1 per cell) the effect is (1/8) Σ c·y over the 16 cells
//! (for a main effect: the mean with the factor minus the mean without).
//!
//! **Fidelities.** quick: `lit`, `fA` and `fD`, at cot γ = 0.5, 2, 5, 3 samples (27
//! impacts, ≈ 33 s of CPU on 2026-12-22's machine): a check that the plan runs and the
//! reduction is whole; its effects are not resolved. full: 23 cells × 8 angles (cot γ = 0.25,
//! 0.5, 1, 2, 3.33, 5, 6.67, 10, the grid the text's fit ranges need) × 32 samples (5888
//! impacts; 1.1–1.4 s of CPU each on 2026-12-22's machine, on which `restitution bench` ran
//! 2.8× slower than the 0.43 s anchor's). 32, not the text's 100: the per-impact β at cot γ ≥
//! 2.5 scatters by ≈ 1–5 (the normal impact's spin over v_t = 0.01–0.03 c), so even 100 samples
//! leave se(Δ beta0_plateau) ≈ 0.5; the sliding-branch μ0 and e are resolved at 32 (se ≈ 0.01
//! and 0.02 for the factorial's main effects). Raise `--samples` as the cache allows; the
//! literal cell is shared with Figs 4.5–4.7's literal reruns through the pool `ch4` (label
//! prefix `lit`).
//!
//! **Reference data:** `reference-data/sens_ch4.json`.

use super::shared::ch4::{self, paired, quantities, Quantities};
use super::shared::factorial::{self, cell_name, contrasts, describe, effect, subsets, Factor};
use crate::forces::SpringEnds;
use crate::harness::{
    Bar, BarChart, FailureBound, Fidelity, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec,
};
use crate::lattice::{DiskOptions, RectSurface, RoughnessDraw, Sampling};
use crate::scene::presets::SurfaceReading;
use std::collections::BTreeMap;

/// The case.
pub struct Case;

pub use ch4::FIXED_LATTICES;
/// tan γ at full fidelity: cot γ = 0.25, 0.5, 1, 2 (the sliding branch) and 3.33, 5, 6.67, 10
/// (the plateau).
pub const TANS_FULL: [f64; 8] = [4.0, 2.0, 1.0, 0.5, 0.3, 0.2, 0.15, 0.1];
/// tan γ at quick fidelity: cot γ = 0.5, 2, 5.
const TANS_QUICK: [f64; 3] = [2.0, 0.5, 0.2];
/// The dissertation's values (Ch. 4.3): e, β0, μ0.
const TEXT: [(&str, f64); 4] = [("e_plateau", 0.8), ("beta0_plateau", 0.56), ("beta0_fit", 0.56), ("mu0_slope", 0.18)];
/// The factors of the 2⁴ factorial, as (letter, what it switches).
pub const FACTORS: [Factor; 4] = [
    ('A', "wall: populated chain, vertex ends (1+8)"),
    ('B', "disk: boundary ring + sliver filter (2)"),
    ('C', "roughness: folding draws redrawn (3)"),
    ('D', "wall: k in its own bond length (7)"),
];

/// A cell: a label prefix, what it changes from its base cell, the reading, whether the
/// run is continued past the first separation (choice 5), and the cell its Δ is taken from.
struct Cell {
    name: String,
    what: String,
    reading: SurfaceReading,
    continued: bool,
    base: &'static str,
}

/// How long a continued run goes on without any contact force before it stops, R/c (≈ 2 flexural
/// periods of the wall, ≈ 5 R/c each: the wall is as massive as the disk and has a free bottom).
pub const QUIET: f64 = 10.0;

/// The literal reading with the factors `on` (letters of [`FACTORS`]) switched.
fn factorial(on: &str) -> SurfaceReading {
    let mut r = SurfaceReading::literal_ch4(0);
    for f in on.chars() {
        match f {
            'A' => {
                r.wall_surface = RectSurface::Chain;
                r.ends = SpringEnds::Vertex;
            }
            'B' => r.disk_options = DiskOptions::default(),
            'C' => r.roughness_draw = RoughnessDraw::Redraw,
            'D' => r.wall_own_unit = true,
            _ => unreachable!("factor {f}"),
        }
    }
    r
}

fn cells(fidelity: Fidelity) -> Vec<Cell> {
    let lit = SurfaceReading::literal_ch4(0);
    let fac = |on: &str| Cell {
        name: cell_name(on),
        what: describe(on, &FACTORS),
        reading: factorial(on),
        continued: false,
        base: "lit",
    };
    let one = |name: &str, what: &str, reading| Cell {
        name: name.into(),
        what: what.into(),
        reading,
        continued: false,
        base: "lit",
    };
    match fidelity {
        Fidelity::Quick => ["", "A", "D"].into_iter().map(fac).collect(),
        Fidelity::Full => {
            let mut v: Vec<Cell> = subsets(&FACTORS).iter().map(|s| fac(s)).collect();
            v.push(one(
                "wall_chain",
                "1: wall: populated chain, normal ends",
                SurfaceReading { wall_surface: RectSurface::Chain, ..lit },
            ));
            v.push(one(
                "uniform",
                "4: sampling uniform by area",
                SurfaceReading { sampling: Sampling::Uniform, ..lit },
            ));
            v.push(one(
                "redrawn",
                "6: both lattices redrawn per sample",
                SurfaceReading { fixed_lattice: None, ..lit },
            ));
            v.push(one(
                "vertex",
                "8: central force beyond a spring's end",
                SurfaceReading { ends: SpringEnds::Vertex, ..lit },
            ));
            v.push(one("present", "present reading (1+2+3+4+6+8)", SurfaceReading::PRESENT));
            v.push(Cell { continued: true, ..one("continued", "5: run continued until 10 R/c without contact", lit) });
            v.push(Cell {
                continued: true,
                base: "present",
                ..one("present_continued", "5 on the present reading (Δ from present)", SurfaceReading::PRESENT)
            });
            v
        }
    }
}

fn tans(fidelity: Fidelity) -> &'static [f64] {
    match fidelity {
        Fidelity::Quick => &TANS_QUICK,
        Fidelity::Full => &TANS_FULL,
    }
}

/// Samples per cell and angle: quick 3 (the fewest from which a bootstrap se means something), full 32 (see the module doc, "Fidelities").
fn samples(cfg: &RunConfig) -> u64 {
    super::shared::samples(cfg, 3, 32)
}

/// The runs of cell `c` at sample `s`, angle `tan`.
fn run(cfg: &RunConfig, c: &Cell, tan: f64, s: u64) -> RunSpec {
    let mut scene = ch4::scene_read(cfg, &c.reading, tan, s);
    if c.continued {
        scene.stop.after = QUIET;
        scene.stop.until_quiet = true;
    }
    ch4::run(&c.name, tan, s, scene)
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "sens_ch4"
    }

    fn title(&self) -> &'static str {
        "Sensitivity of Ch. 4's e, β0 and μ0 to the choices the text leaves open"
    }

    fn claim(&self) -> &'static str {
        "Under the literal reading of Ch. 4, e ≈ 0.8 on 2.5 ≤ cot γ ≤ 6, β0 = 0.56 and μ0 = 0.18; each unstated choice's effect on them, measured."
    }

    fn pool(&self) -> Option<&'static str> {
        Some(ch4::POOL)
    }

    fn failure_bound(&self, runs: usize) -> FailureBound {
        FailureBound::all(
            runs,
            "a study of readings, some of which fail the energy check by construction (the chain wall with the \
             literal normal ends, the chain's cells folded by plain roughness): each cell's failures are reported \
             (`failed_<cell>`), and an effect uses only the impacts that completed in both cells",
        )
    }

    fn full_cost_estimate_s(&self) -> Option<f64> {
        let cfg = RunConfig::new(Fidelity::Full);
        let n = cells(Fidelity::Full).len() * TANS_FULL.len() * samples(&cfg) as usize;
        Some(n as f64 * ch4::IMPACT_CPU_S)
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut out = Vec::new();
        for c in cells(cfg.fidelity) {
            for &t in tans(cfg.fidelity) {
                for s in 0..samples(cfg) {
                    out.push(run(cfg, &c, t, s));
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
                series: vec!["lit".into(), "present".into(), "fA".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        // Each cell's runs, selected once (in run order): the bootstrap reduces 200 replicates,
        // and every quantity below filters one cell's runs.
        let names: Vec<&str> = cells.iter().map(|c| c.name.as_str()).collect();
        let by = ch4::BySeries::new(runs, &names);
        let own: BTreeMap<&str, Quantities> =
            cells.iter().map(|c| (c.name.as_str(), quantities(by.get(&c.name), &c.name))).collect();
        let lit = own.get("lit").ok_or_else(|| fail("no literal cell".into()))?;
        for (q, _) in TEXT {
            if let Some(v) = lit.get(q) {
                out.values.insert(format!("{q}_lit"), v);
            }
        }
        if let (None, Some(err)) = (lit.beta0_fit, &lit.fit_error) {
            out.pending
                .insert("beta0_fit_lit".into(), format!("Walton's Eq 4.3 does not fit the literal reading's β: {err}"));
        }
        // Paired effects: Δ = cell − lit on the pairs completed in both.
        let mut delta: BTreeMap<&str, Quantities> = BTreeMap::new();
        for c in cells.iter().filter(|c| c.name != "lit") {
            let pair: Vec<RunResult> =
                runs.iter().filter(|r| ch4::is(r, &c.name) || ch4::is(r, c.base)).cloned().collect();
            let both = paired(&pair, &c.name, c.base);
            let (a, b) = (quantities(&both, &c.name), quantities(&both, c.base));
            let d = |x: Option<f64>, y: Option<f64>| Some(x? - y?);
            delta.insert(
                &c.name,
                Quantities {
                    e_plateau: d(a.e_plateau, b.e_plateau),
                    beta0_plateau: d(a.beta0_plateau, b.beta0_plateau),
                    beta0_fit: d(a.beta0_fit, b.beta0_fit),
                    mu0_slope: d(a.mu0_slope, b.mu0_slope),
                    fit_error: None,
                },
            );
            for (q, _) in TEXT {
                if let Some(v) = own[c.name.as_str()].get(q) {
                    out.values.insert(format!("{q}_{}", c.name), v);
                }
                if let Some(v) = delta[c.name.as_str()].get(q) {
                    out.values.insert(format!("d_{q}_{}", c.name), v);
                }
            }
        }
        // Factorial effects over the 16 cells (full fidelity only).
        let mut effects: Vec<(String, String, Quantities)> = Vec::new();
        let sub = subsets(&FACTORS);
        if sub.iter().all(|s| own.contains_key(cell_name(s).as_str())) {
            for (key, what) in contrasts(&FACTORS) {
                let mut q = Quantities::default();
                for (name, _) in TEXT {
                    let v = effect(&key, &sub, |s| own[cell_name(s).as_str()].get(name));
                    match name {
                        "e_plateau" => q.e_plateau = v,
                        "beta0_plateau" => q.beta0_plateau = v,
                        "beta0_fit" => q.beta0_fit = v,
                        _ => q.mu0_slope = v,
                    }
                    if let Some(v) = v {
                        out.values.insert(format!("effect_{key}_{name}"), v);
                    }
                }
                effects.push((key, what, q));
            }
        }
        // Tornado charts: one-at-a-time effects, then the factorial's.
        for (q, text) in TEXT {
            // One change at a time and the factorial's contrasts; the cells that switch two or
            // more factors are in the values (`d_<quantity>_<cell>`) and the notes.
            let mut bars: Vec<Bar> = cells
                .iter()
                .filter(|c| c.base == "lit" && c.name != "lit" && !(c.name.starts_with('f') && c.name.len() > 2))
                .filter_map(|c| {
                    delta[c.name.as_str()].get(q).map(|v| Bar { label: c.what.clone(), value: v, se: None })
                })
                .collect();
            bars.extend(
                effects.iter().filter_map(|(_, w, e)| e.get(q).map(|v| Bar { label: w.clone(), value: v, se: None })),
            );
            let marks = lit.get(q).map(|l| vec![("gap: text − literal".to_string(), text - l)]).unwrap_or_default();
            out.bars.push(BarChart { name: q.into(), quantity: format!("Δ {q}"), bars, marks });
        }
        // Series, failures and energy errors per cell.
        let mut failed_total = 0;
        for c in &cells {
            let mine: Vec<&RunResult> = by.get(&c.name).iter().collect();
            let (failed, de) = factorial::tally(&mine);
            failed_total += failed;
            out.values.insert(format!("failed_{}", c.name), failed as f64);
            out.values.insert(format!("max_energy_error_{}", c.name), de);
            let q = &own[c.name.as_str()];
            let f = |v: Option<f64>| v.map_or("−".into(), |v| format!("{v:.3}"));
            out.notes.push(format!(
                "{} ({}): e_plateau {}, beta0_plateau {}, beta0_fit {}{}, mu0_slope {}; {failed} of {} impacts failed; \
                 largest energy error {de:.2e}.",
                c.name,
                c.what,
                f(q.e_plateau),
                f(q.beta0_plateau),
                f(q.beta0_fit),
                q.fit_error.as_ref().map_or(String::new(), |e| format!(" (Walton's fit failed: {e})")),
                f(q.mu0_slope),
                mine.len()
            ));
            out.series.push(ch4::series(by.get(&c.name), &c.name, "beta", &c.name, "β"));
        }
        // Second contacts of the continued cells: how often, and how large against the first.
        for c in cells.iter().filter(|c| c.continued) {
            let done: Vec<&RunResult> = by.get(&c.name).iter().filter(|r| r.result.is_ok()).collect();
            if done.is_empty() {
                continue;
            }
            let n = done.len() as f64;
            let with = done.iter().filter(|r| r.get("recontacts").is_some_and(|k| k > 0.0)).count() as f64;
            // The second contacts' normal impulse as a fraction of the first contact's.
            let ratio: Vec<f64> = done
                .iter()
                .filter_map(|r| {
                    let (total, re) = (r.get("impulse_y")?, r.get("recontact_impulse_y")?);
                    (total - re != 0.0).then(|| re / (total - re))
                })
                .collect();
            let mean_ratio = ratio.iter().sum::<f64>() / ratio.len().max(1) as f64;
            let max_ratio = ratio.iter().copied().fold(0.0, f64::max);
            // A run whose last contact is within QUIET of its end stopped at t_max, not quiet.
            let unquiet = done
                .iter()
                .filter(|r| match (r.get("t_last_contact"), r.get("t_separation")) {
                    (Some(last), Some(_)) => r.get("steps").is_some_and(|st| st * ch4::DT < last + QUIET - 1e-6),
                    _ => false,
                })
                .count();
            out.values.insert(format!("recontact_fraction_{}", c.name), with / n);
            out.values.insert(format!("recontact_impulse_ratio_{}", c.name), mean_ratio);
            out.notes.push(format!(
                "{} (continued until {QUIET} R/c without contact): {with} of {n} completed impacts touch the wall \
                 again after the first separation; the later contacts' normal impulse is {mean_ratio:.2e} of the \
                 first contact's on average (largest {max_ratio:.2e}); {unquiet} runs reached t_max before {QUIET} \
                 quiet R/c.",
                c.name
            ));
        }
        if failed_total == runs.len() {
            return Err(fail("every run failed".into()));
        }
        // Between-lattice spread of the literal reading (its fixed lattices).
        let per_lattice = |obs: &str, far: bool| -> Vec<(u64, Vec<f64>)> {
            let mut m: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
            for r in by.get("lit") {
                let cot = r.spec.coord("cot");
                let inside =
                    if far { cot >= ch4::E_RANGE.0 - 1e-9 } else { (ch4::E_RANGE.0..=ch4::E_RANGE.1).contains(&cot) };
                if let (true, Some(v)) = (inside, r.get(obs)) {
                    m.entry(r.spec.coord("sample") as u64 % FIXED_LATTICES).or_default().push(v);
                }
            }
            m.into_iter().collect()
        };
        for (obs, far, name) in [("e", false, "e_plateau"), ("beta", true, "beta0_plateau")] {
            let lat = per_lattice(obs, far);
            let means: Vec<f64> = lat.iter().map(|(_, v)| v.iter().sum::<f64>() / v.len() as f64).collect();
            if let Some(sd) = crate::harness::bootstrap::sd(&means) {
                out.values.insert(format!("lattice_sd_{name}_lit"), sd);
                let list: Vec<String> = lat
                    .iter()
                    .zip(&means)
                    .map(|((k, v), m)| {
                        let p = crate::harness::Point::reduce(0.0, v);
                        format!("{k}: {m:.3} ± {:.3} ({} impacts)", p.and_then(|p| p.se).unwrap_or(f64::NAN), v.len())
                    })
                    .collect();
                out.notes.push(format!(
                    "Literal reading, {name} per fixed lattice (mean ± se of its impacts): {}; sd over the {} lattices {sd:.3}.",
                    list.join(", "),
                    means.len()
                ));
            }
        }
        Ok(out)
    }
}
