//! # Fig. 4.5 — normal restitution e against cot γ, random-lattice disk (Ch. 4.3)
//!
//! **Claim.** At fixed normal speed 0.1c, e is ≈ 0.8 on 2.5 ≤ cot γ ≤ 6 ("the approximate
//! mean value of e in the range 2.5 ≤ cot γ ≤ 6") and "for small cot γ, e decreases as cot γ
//! decreases" (Ch. 4.3, explained in Ch. 4.4 by the larger initial kinetic energy at grazing
//! incidence).
//!
//! **Simulated.** The shared Ch. 4 plan (`shared::ch4`, pool `ch4`): the rough 1600-point
//! random disk on the rough 1600-point random wall at v_n = 0.1c, tan γ = 0.1 … 6, with the
//! contact centred on the wall. e = −v_n'/v_n of the disk's centre of mass (Eq 1.1). The entries
//! judge the literal reading's series (`shared::ch4::MAIN`, `SurfaceReading::literal_ch4`: the
//! reading the text's words support, written down before it was run, `shared::ch4` "Readings of
//! the text"); the present reading (`shared::ch4::PRESENT`, the scene every Ch. 4 run used before
//! 2026-12-21) is the variant `present` at full fidelity, its values `<name>_present`.
//!
//! **Measured.** `e_plateau`: mean e over every sample at 2.5 ≤ cot γ ≤ 6. `e_drop_small_cot`:
//! `e_plateau` minus the mean e at the two smallest cot γ (1/6 and 1/4: 80.5°, 76°), also
//! as the one-point series `e drop small cot`. The
//! series `e cot<=2.5` (the angles at cot γ ≤ 2.5) for the monotone decrease.
//! `contact_x_max`: the largest |x| of the disk's centre at first or last contact (the wall
//! ends at ±4 R, fixed); `energy_error`: the largest relative energy error of any run, and
//! `e_error_from_energy`: the largest bound it puts on e, ε (1 + tan²γ)/(2e) (the total
//! energy is 1 + tan²γ times the normal one, and e² is a ratio of normal energies).
//!
//! `e_plateau_se` is the standard error over the lattice samples of each sample's mean e on
//! that range: one lattice gives high or low e at every angle (sample means 0.59–0.90 with
//! polar sampling), so the impacts at different angles are not independent.
//!
//! **Diagnostic (full fidelity only).** The present reading samples the disk's points uniformly
//! by area; Ch. 1.3's recipe is r and θ uniform (`Sampling::Polar`: crowded centre, sparse rim;
//! the literal reading's). At full fidelity the present reading's sweep is also run with polar sampling (`e_plateau_polar`, series
//! `e polar sampling`). A reduced full sweep (`--full --samples 12`: 14 angles × 12 samples
//! each way) gave e on 2.5 ≤ cot γ ≤ 6 = 0.729 ± 0.020 with polar sampling against
//! 0.688 ± 0.016 by area, and no plateau of β either way.
//!
//! **Speed probe (commit 74fcfb65).** Is our material merely "slower" than the dissertation's (a units
//! reading, see `fig4_03`)? `cargo run --release --example ch4_speed_scan -- 0.07,0.1 12
//! 0.15,0.2,0.25,0.3,0.4` (the pool's scene and seeds, 12 samples, 120 impacts, ≈ 2.5 min of
//! CPU): e at cot γ = 6.7, 5, 4, 3.3, 2.5 is 0.83, 0.82, 0.81, 0.81, 0.79 at v_n = 0.07c
//! (se 0.015–0.021) against 0.71, 0.70, 0.70, 0.68, 0.67 at 0.1c: the dissertation's plateau
//! 0.8 is met at v_n ≈ 0.07c (0.90 at 0.05c, 3 samples). β on the same impacts: 0.18, 0.11,
//! 0.20, 0.00, −0.13 at 0.07c (se 0.12–0.26) against 0.03, −0.22, −0.10, −0.13, −0.18 at
//! 0.1c. Lowering the speed raises β by ≈ 0.2 but leaves it far below β0 = 0.56: a speed
//! (units) factor of ≈ 1.4 would explain e, not β.
//!
//! **Fidelities.** quick: the literal series at 10 angles × 6 samples (60 impacts, ≈ 1.25 s of
//! CPU each with velocity Verlet, `shared::ch4`'s economy: ≈ 75 s, shared with Figs 4.6 and 4.7
//! and `sens_ch4`); full: the literal series at 14 angles × 100 samples (1400 impacts), the
//! present reading's the same (variant `present`, ≈ 0.6 s each) and again with polar sampling.
//!
//! **Literal reading (2026-12-22, `restitution run fig4_05 --full` on the committed cache).**
//! 1400 impacts, none failed, 1.69 s of CPU each: e on 2.5 ≤ cot γ ≤ 6 = 0.682 ± 0.011 and
//! 0.68–0.72 at every angle: e does not fall towards grazing incidence (0.718 and 0.704 at
//! cot γ = 1/6 and 1/4; `e_drop_small_cot` = −0.029 ± 0.005, a declared deviation). The literal
//! wall is the convex hull's top, a few long facets (`RectSurface::Hull`), on which the disk
//! barely grips (fig4_06: μ0 = 0.004); in the present reading (μ0 = 0.157) e falls to 0.44 at
//! cot γ = 1/6. Largest energy error 1.8·10⁻⁴ (present 6.9·10⁻³). `sens_ch4` attributes the gap
//! to 0.8: the chain-topped wall with vertex ends +0.118 ± 0.010, the wall's own unit
//! +0.069 ± 0.013 (both: 0.830).
//!
//! **Reference data:** `reference-data/fig4_05.json`.

use super::shared::ch4::{self as ch4, MAIN, PRESENT};
use crate::harness::{Fidelity, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series};
use crate::lattice::Sampling;
use crate::scene::spec::LatticeSpec;

/// The case.
pub struct Case;

/// Label prefix of the polar-sampling diagnostic (the present reading with `Sampling::Polar`).
const POLAR: &str = "polar";

/// The values, series and notes of one series of the plan (`prefix`: [`MAIN`] or [`PRESENT`]),
/// from its runs alone.
fn reduce_series(runs: &[RunResult], prefix: &str) -> Result<Outcome, String> {
    let runs = &ch4::only(runs, prefix)[..];
    let mut out = Outcome::default();
    let e = ch4::series(runs, prefix, "e", "e", "e");
    let plateau = ch4::e_plateau(runs, prefix).ok_or("no run at 2.5 ≤ cot γ ≤ 6")?;
    out.values.insert("e_plateau".into(), plateau.mean);
    out.values.insert("e_plateau_se".into(), plateau.se.unwrap_or(f64::NAN));
    let small: Vec<f64> = e.points.iter().take(2).map(|p| p.mean).collect();
    if small.len() == 2 {
        let e_small = 0.5 * (small[0] + small[1]);
        out.values.insert("e_small_cot".into(), e_small);
        out.values.insert("e_drop_small_cot".into(), plateau.mean - e_small);
        out.series.push(Series {
            name: "e drop small cot".into(),
            quantity: "e(2.5 ≤ cot γ ≤ 6) − e(two smallest cot γ)".into(),
            points: crate::harness::Point::reduce(0.0, &[plateau.mean - e_small]).into_iter().collect(),
        });
    }
    let low = Series {
        name: "e cot<=2.5".into(),
        quantity: "e".into(),
        points: e.points.iter().filter(|p| p.x <= ch4::E_RANGE.0).copied().collect(),
    };
    out.values.insert("contact_x_max".into(), ch4::contact_x_max(runs));
    let worst = runs.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
    out.values.insert("energy_error".into(), worst);
    // What the energy error can do to e: e² = E_n'/E_n, E_n = E (1 + tan²γ)⁻¹, so a
    // relative error ε of the total E moves e by at most ε (1 + tan²γ)/(2e).
    let de = runs
        .iter()
        .filter_map(|r| Some(r.get("energy_error")? * (1.0 + r.spec.coord("tan").powi(2)) / (2.0 * r.get("e")?)))
        .fold(0.0, f64::max);
    out.values.insert("e_error_from_energy".into(), de);
    out.notes.push(format!(
        "e on 2.5 ≤ cot γ ≤ 6: {:.3} ± {:.3} (se over {} lattice samples); e at cot γ = {:?}: {:?}",
        plateau.mean,
        plateau.se.unwrap_or(f64::NAN),
        plateau.n,
        e.points.iter().map(|p| (p.x * 1e3).round() / 1e3).collect::<Vec<_>>(),
        e.points.iter().map(|p| (p.mean * 1e3).round() / 1e3).collect::<Vec<_>>()
    ));
    let failed = ch4::failures(runs);
    if !failed.is_empty() {
        out.notes.push(format!("{} of {} runs failed: {}", failed.len(), runs.len(), failed.join("; ")));
    }
    let (wall, n) = ch4::cost(runs, prefix);
    out.notes.push(format!("{n} impacts, {wall:.1} s of CPU ({:.2} s each).", wall / n.max(1) as f64));
    out.series.push(e);
    out.series.push(low);
    Ok(out)
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig4_05"
    }

    fn title(&self) -> &'static str {
        "Normal restitution against cot γ, random-lattice disk"
    }

    fn claim(&self) -> &'static str {
        "At v_n = 0.1c, e ≈ 0.8 on 2.5 ≤ cot γ ≤ 6 and e decreases as cot γ decreases at small cot γ."
    }

    fn pool(&self) -> Option<&'static str> {
        Some(ch4::POOL)
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut runs = ch4::main_plan(cfg);
        if cfg.fidelity == Fidelity::Quick {
            return runs;
        }
        runs.extend(ch4::present_plan(cfg));
        for &t in &ch4::tans(Fidelity::Full) {
            for s in 0..ch4::samples(cfg) {
                let mut scene = ch4::scene(t, ch4::POINTS, ch4::DELTA, ch4::seed(cfg, s));
                if let LatticeSpec::RandomDisk { sampling, .. } = &mut scene.bodies[0].lattice {
                    *sampling = Sampling::Polar;
                }
                runs.push(ch4::run(POLAR, t, s, scene));
            }
        }
        runs
    }

    /// Full tier not cached: every full run (the `ch4` pool's, counted here as its first case,
    /// and the polar sweep) at the measured CPU time of an impact: `shared::ch4::LITERAL_IMPACT_CPU_S`
    /// for the literal series, `shared::ch4::IMPACT_CPU_S` for the others.
    fn full_cost_estimate_s(&self) -> Option<f64> {
        let runs = self.runs(&RunConfig::new(Fidelity::Full));
        let literal = runs.iter().filter(|r| r.label.starts_with(&format!("{MAIN}_t"))).count();
        Some(ch4::LITERAL_IMPACT_CPU_S * literal as f64 + ch4::IMPACT_CPU_S * (runs.len() - literal) as f64)
    }
    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let mut out = reduce_series(runs, MAIN).map_err(fail)?;
        out.plot = PlotSpec {
            x_label: "cot γ".into(),
            y_label: "normal restitution e".into(),
            series: vec!["e".into(), "e (present)".into(), "e polar sampling".into()],
            ..Default::default()
        };
        // The present reading, a named variant (full fidelity).
        if ch4::has(runs, PRESENT) {
            let present = reduce_series(runs, PRESENT).map_err(fail)?;
            super::shared::merge_variant(&mut out, present, super::shared::PRESENT_NAME);
        }
        // Diagnostic: the present reading with the dissertation's literal sampling (Ch. 1.3, r
        // uniform in [0, R]).
        let polar = ch4::series(runs, POLAR, "e", "e polar sampling", "e");
        if let Some(p) = ch4::e_plateau(runs, POLAR) {
            out.values.insert("e_plateau_polar".into(), p.mean);
            out.values.insert("e_plateau_polar_se".into(), p.se.unwrap_or(f64::NAN));
            let b: Vec<f64> = ch4::samples_of(runs, POLAR, "beta").into_iter().map(|(_, b)| b).collect();
            let bp = crate::harness::Point::reduce(0.0, &b);
            out.notes.push(format!(
                "Polar sampling in the present reading (Ch. 1.3's recipe, r uniform in [0, R]; the present reading \
                 samples by area): e on 2.5 ≤ cot γ ≤ 6 = {:.3} ± {:.3} ({} impacts); mean β over those angles {:.3} ± {:.3}.",
                p.mean,
                p.se.unwrap_or(f64::NAN),
                p.n,
                bp.map_or(f64::NAN, |q| q.mean),
                bp.and_then(|q| q.se).unwrap_or(f64::NAN)
            ));
            out.series.push(polar);
        }
        Ok(out)
    }
}
