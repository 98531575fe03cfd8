//! # Sensitivity of Ch. 5's e > 1 to the choices the text leaves open
//!
//! **Claim.** Ch. 5 finds e > 1 at large Ψ₁ = tan γ on the soft wall (Fig. 5.2: "e exceeds
//! unity", peak near Ψ₁ ≈ 6) and on the hard wall (Fig. 5.5). This study measures how far each
//! surface choice the text leaves open (`shared::ch5`, "Readings of the text") moves e on both
//! walls, from the reading Ch. 5's words support.
//!
//! **Cells.** Each cell is a [`SurfaceReading`] applied to Ch. 5.1's scene
//! (`presets::oblique_ch5_read`: 800 + 4000 points, |v(0)| = 0.1 c, δ = 0.03 R) in the stiff
//! reading of the spring constants (`shared::ch5::Reading::Stiff`: in the bond-length reading
//! every soft-wall run fails, fig5_02; the units reading is a factor of `sens_ch4`). The literal
//! reading `lit` ([`SurfaceReading::literal_ch5`]: hull wall, no ring or sliver filter, plain
//! roughness, uniform sampling, all redrawn per sample, normal ends); the 2³ factorial of
//! **A** the chain wall with vertex ends (choices 1 + 8), **B** the boundary ring and sliver
//! filter (2), **C** redrawn roughness draws (3) — `fA` … `fABC`, where `fABC` is the reading
//! Ch. 5's committed runs used (`SurfaceReading::PRESENT`: sampling and ensemble are the same in
//! both); and choices 1 (`wall_chain`, normal ends) and 8 (`vertex`) alone. Sampling (4) and the
//! ensemble (6) have no alternative the words support (both are read as the runs did), and the
//! wall's unit (7) is `sens_ch4`'s.
//!
//! **Samples.** Sample k has seed `lattice_seed(k)` in every cell (common random numbers: the same
//! points before the reading changes what is built from them); effects are paired and their se is
//! the harness's bootstrap over the samples, jointly across cells, walls and angles.
//!
//! **Quantities,** per wall (soft k_a^(w) = k_a^(d)/100, hard 10 k_a^(d)): `e_high` (each
//! sample's mean e over Ψ₁ = 4.5, 6, 10, the region where the text finds e > 1, then the mean)
//! and `e_normal` (mean e at Ψ₁ = 1), and `e_max` (the largest per-angle mean, fig5_02's
//! estimator). Effect Δ = cell − `lit` on the (wall, Ψ₁, sample) triples completed in both.
//!
//! **Fidelities.** quick: `lit` and `fA` on the soft wall at Ψ₁ = 1 and 6, 2 samples (8 impacts):
//! a check that the plan builds, runs and reduces; nothing is resolved. full: 10 cells × 2 walls ×
//! Ψ₁ = 1, 3, 4.5, 6, 10 × 8 samples (800 impacts; 2.8 s of CPU an impact on the soft wall and
//! 4.4 s on the hard wall, measured on 2026-12-22: ≈ 48 min on two cores): raise `--samples`
//! as the cache allows.
//!
//! **Reference data:** `reference-data/sens_ch5.json`.

use super::shared::ch5::{self, Reading};
use super::shared::factorial::{self, cell_name, contrasts, describe, effect, subsets, Factor};
use crate::forces::SpringEnds;
use crate::harness::{
    Bar, BarChart, FailureBound, Fidelity, HarnessError, Outcome, PlotSpec, Point, Reproduction, RunConfig, RunResult,
    RunSpec, Series,
};
use crate::lattice::{DiskOptions, RectSurface, RoughnessDraw};
use crate::scene::presets::SurfaceReading;
use std::collections::BTreeMap;

/// The case.
pub struct Case;

/// Ψ₁ of the full plan.
const PSI1_FULL: [f64; 5] = [1.0, 3.0, 4.5, 6.0, 10.0];
/// Ψ₁ of the quick plan.
const PSI1_QUICK: [f64; 2] = [1.0, 6.0];
/// The angles of `e_high`.
const HIGH: [f64; 3] = [4.5, 6.0, 10.0];
/// The walls: (name, k_a^(w)/k_a^(d)).
const WALLS: [(&str, f64); 2] = [("soft", ch5::SOFT), ("hard", ch5::HARD)];
/// The factors of the 2³ factorial: (letter, what it switches).
pub const FACTORS: [Factor; 3] = [
    ('A', "wall: populated chain, vertex ends (1+8)"),
    ('B', "disk: boundary ring + sliver filter (2)"),
    ('C', "roughness: folding draws redrawn (3)"),
];
/// Quantities, per wall.
const QUANTITIES: [&str; 3] = ["e_high", "e_normal", "e_max"];

struct Cell {
    name: String,
    what: String,
    reading: SurfaceReading,
}

fn factorial(on: &str) -> SurfaceReading {
    let mut r = SurfaceReading::literal_ch5();
    for f in on.chars() {
        match f {
            'A' => {
                r.wall_surface = RectSurface::Chain;
                r.ends = SpringEnds::Vertex;
            }
            'B' => r.disk_options = DiskOptions::default(),
            'C' => r.roughness_draw = RoughnessDraw::Redraw,
            _ => unreachable!("factor {f}"),
        }
    }
    r
}

fn cells(fidelity: Fidelity) -> Vec<Cell> {
    let fac = |on: &str| Cell { name: cell_name(on), what: describe(on, &FACTORS), reading: factorial(on) };
    let lit = SurfaceReading::literal_ch5();
    match fidelity {
        Fidelity::Quick => ["", "A"].into_iter().map(fac).collect(),
        Fidelity::Full => {
            let mut v: Vec<Cell> = subsets(&FACTORS).iter().map(|s| fac(s)).collect();
            v.push(Cell {
                name: "wall_chain".into(),
                what: "1: wall: populated chain, normal ends".into(),
                reading: SurfaceReading { wall_surface: RectSurface::Chain, ..lit },
            });
            v.push(Cell {
                name: "vertex".into(),
                what: "8: central force beyond a spring's end".into(),
                reading: SurfaceReading { ends: SpringEnds::Vertex, ..lit },
            });
            v
        }
    }
}

fn psi1(fidelity: Fidelity) -> &'static [f64] {
    match fidelity {
        Fidelity::Quick => &PSI1_QUICK,
        Fidelity::Full => &PSI1_FULL,
    }
}

fn walls(fidelity: Fidelity) -> &'static [(&'static str, f64)] {
    match fidelity {
        Fidelity::Quick => &WALLS[..1],
        Fidelity::Full => &WALLS,
    }
}

/// Samples per cell, wall and angle: quick 2, full 8.
fn samples(cfg: &RunConfig) -> u64 {
    super::shared::samples(cfg, 2, 8)
}

/// The series prefix of cell `cell` on wall `wall`: `<cell>_<wall>`.
fn prefix(cell: &str, wall: &str) -> String {
    format!("{cell}_{wall}")
}

fn is(r: &RunResult, prefix: &str) -> bool {
    r.spec.label.strip_prefix(prefix).is_some_and(|rest| rest.starts_with("_p"))
}

fn run(cfg: &RunConfig, c: &Cell, wall: (&str, f64), psi: f64, k: u64) -> RunSpec {
    ch5::run_in_read(
        Reading::Stiff,
        &prefix(&c.name, wall.0),
        (wall.1, psi, ch5::SPEED),
        ch5::POINTS,
        k,
        cfg,
        Some(&c.reading),
    )
}

/// (Ψ₁, e) of the completed runs `prefix`.
fn es(runs: &[RunResult], prefix: &str) -> Vec<(f64, f64)> {
    runs.iter().filter(|r| is(r, prefix)).filter_map(|r| r.get("e").map(|e| (r.spec.coord("psi1"), e))).collect()
}

/// The quantities of `prefix` among `runs`.
fn quantities(runs: &[RunResult], prefix: &str) -> BTreeMap<&'static str, f64> {
    let mut q = BTreeMap::new();
    let mut by_sample: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
    for r in runs.iter().filter(|r| is(r, prefix)) {
        if let (true, Some(e)) = (HIGH.contains(&r.spec.coord("psi1")), r.get("e")) {
            by_sample.entry(r.spec.coord("sample") as u64).or_default().push(e);
        }
    }
    let means: Vec<f64> = by_sample.values().map(|v| v.iter().sum::<f64>() / v.len() as f64).collect();
    if let Some(p) = Point::reduce(0.0, &means) {
        q.insert("e_high", p.mean);
    }
    let s = Series::from_samples(prefix, "e", &es(runs, prefix));
    if let Some(p) = s.points.iter().find(|p| p.x == 1.0) {
        q.insert("e_normal", p.mean);
    }
    if let Some((_, m)) = ch5::peak(&s) {
        q.insert("e_max", m);
    }
    q
}

fn paired(runs: &[RunResult], a: &str, b: &str) -> Vec<RunResult> {
    factorial::paired(runs, is, |r| (r.spec.coord("psi1").to_bits(), r.spec.coord("sample") as u64), a, b)
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "sens_ch5"
    }

    fn title(&self) -> &'static str {
        "Sensitivity of Ch. 5's e > 1 to the choices the text leaves open"
    }

    fn claim(&self) -> &'static str {
        "Under the literal reading of Ch. 5 (stiff units), e exceeds 1 at large Ψ₁ on the soft and the hard wall; each unstated surface choice's effect on e, measured."
    }

    fn pool(&self) -> Option<&'static str> {
        Some("ch5")
    }

    fn failure_bound(&self, runs: usize) -> FailureBound {
        FailureBound::all(
            runs,
            "a study of readings, some of which fail the energy check by construction (the chain wall with the \
             literal normal ends): each cell's failures are reported (`failed_<cell>_<wall>`), and an effect uses \
             only the impacts that completed in both cells",
        )
    }

    fn full_cost_estimate_s(&self) -> Option<f64> {
        // Measured on this case's first 268 full runs (2026-12-22, one thread beside another
        // job): 2.8 s an impact on the soft wall, 4.4 s on the hard wall (its step is ≈ 4.9×
        // smaller, shared::ch5::STIFF_DT, its contact ≈ 3× shorter).
        let cfg = RunConfig::new(Fidelity::Full);
        let n = (cells(Fidelity::Full).len() * PSI1_FULL.len()) as f64 * samples(&cfg) as f64;
        Some(n * (2.8 + 4.4))
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut out = Vec::new();
        for c in cells(cfg.fidelity) {
            for &w in walls(cfg.fidelity) {
                for &p in psi1(cfg.fidelity) {
                    for k in 0..samples(cfg) {
                        out.push(run(cfg, &c, w, p, k));
                    }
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
                x_label: "Ψ₁ = tan γ".into(),
                y_label: "e".into(),
                series: vec!["lit_soft".into(), "fABC_soft".into(), "lit_hard".into(), "fABC_hard".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let mut failed_total = 0;
        for &(w, _) in walls(cfg.fidelity) {
            let lit = prefix("lit", w);
            let own_lit = quantities(runs, &lit);
            for (q, v) in &own_lit {
                out.values.insert(format!("{q}_{w}_lit"), *v);
            }
            let mut deltas: Vec<(String, BTreeMap<&str, f64>)> = Vec::new();
            let mut own: BTreeMap<String, BTreeMap<&str, f64>> = BTreeMap::new();
            own.insert("lit".into(), own_lit.clone());
            for c in cells.iter().filter(|c| c.name != "lit") {
                let p = prefix(&c.name, w);
                let mine = quantities(runs, &p);
                for (q, v) in &mine {
                    out.values.insert(format!("{q}_{w}_{}", c.name), *v);
                }
                let both = paired(runs, &p, &lit);
                let (a, b) = (quantities(&both, &p), quantities(&both, &lit));
                let d: BTreeMap<&str, f64> =
                    QUANTITIES.iter().filter_map(|q| Some((*q, a.get(q)? - b.get(q)?))).collect();
                for (q, v) in &d {
                    out.values.insert(format!("d_{q}_{w}_{}", c.name), *v);
                }
                // One change at a time in the charts; cells of two or more factors in the values.
                if !(c.name.starts_with('f') && c.name.len() > 2) {
                    deltas.push((c.what.clone(), d));
                }
                own.insert(c.name.clone(), mine);
            }
            // 2³ factorial effects: (1/4) Σ c·y over the 8 cells.
            let sub = subsets(&FACTORS);
            let mut effects: Vec<(String, BTreeMap<&str, f64>)> = Vec::new();
            if sub.iter().all(|s| own.contains_key(&cell_name(s))) {
                for (key, what) in contrasts(&FACTORS) {
                    let mut e = BTreeMap::new();
                    for q in QUANTITIES {
                        if let Some(v) = effect(&key, &sub, |s| own[&cell_name(s)].get(q).copied()) {
                            out.values.insert(format!("effect_{key}_{q}_{w}"), v);
                            e.insert(q, v);
                        }
                    }
                    effects.push((what, e));
                }
            }
            for q in ["e_high", "e_max"] {
                let bars: Vec<Bar> = deltas
                    .iter()
                    .chain(&effects)
                    .filter_map(|(what, d)| d.get(q).map(|v| Bar { label: what.clone(), value: *v, se: None }))
                    .collect();
                let marks =
                    own_lit.get(q).map(|l| vec![("e = 1 minus literal".to_string(), 1.0 - l)]).unwrap_or_default();
                out.bars
                    .push(BarChart { name: format!("{q}_{w}"), quantity: format!("Δ {q}, {w} wall"), bars, marks });
            }
            for c in &cells {
                let p = prefix(&c.name, w);
                let mine: Vec<&RunResult> = runs.iter().filter(|r| is(r, &p)).collect();
                let (failed, de) = factorial::tally(&mine);
                failed_total += failed;
                out.values.insert(format!("failed_{p}"), failed as f64);
                out.values.insert(format!("max_energy_error_{p}"), de);
                let q = &own[&c.name];
                let f = |k: &str| q.get(k).map_or("−".into(), |v| format!("{v:.3}"));
                out.notes.push(format!(
                    "{p} ({}): e_high {}, e_normal {}, e_max {}; {failed} of {} impacts failed; largest energy error {de:.2e}.",
                    c.what,
                    f("e_high"),
                    f("e_normal"),
                    f("e_max"),
                    mine.len()
                ));
                out.series.push(Series::from_samples(p.clone(), "e", &es(runs, &p)));
            }
        }
        for (w, _) in WALLS.iter().filter(|w| !walls(cfg.fidelity).contains(w)) {
            out.pending.insert(format!("e_max_{w}_lit"), format!("the {} tier runs the soft wall only", cfg.fidelity));
        }
        if failed_total == runs.len() {
            return Err(fail("every run failed".into()));
        }
        Ok(out)
    }
}
