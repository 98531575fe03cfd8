//! # Fig. 5.5 — e against Ψ₁ on a hard wall, k_a^(w) = 10 k_a^(d) (Ch. 5.4)
//!
//! **Claim.** "When we simulate the impact between a disk and a hard wall, when
//! k_a^(w) = 10 × k_a^(d), e takes almost constant value to exceed unity abruptly around
//! Ψ₁ = 4.5 (Fig. 5.5)." The printed caption of Fig. 5.5 says "the relation between Ψ₁ and μ";
//! the text says e: we follow the text (discrepancy recorded in the notes).
//!
//! **Simulated.** Ch. 5.1's scene with the hard wall (`scene::presets::oblique_ch5`): 800-point
//! random disk (k_a = 1, k_b = 10⁻³ k_a), 4000-point 8R × 2R wall at the same density with
//! k_a^(w) = 10, k_b^(w) = 10⁻², sides and bottom fixed, δ = 0.03 R on both surfaces, a0 = 300/R,
//! V0 = a0 m c² R/2, |v(0)| = 0.1 c with v_t = |v| sin γ, v_n = |v| cos γ, in the stiff reading of
//! Figs 5.2, 5.4 and 5.7 ([`READING`], `shared::ch5::Reading::Stiff`: every spring ×24.3 so that
//! E = 9.54·10³ m c²/R², `FoldRule::Facing`), velocity Verlet (`shared::ch5::METHOD`) at
//! 10⁻³/√24.3 R/c (at 10⁻³ R/c, the soft wall's economy, 59 of 1200 hard-wall impacts stopped
//! with an energy error above 1 %: economy `ch5_stiff_step`). The disk starts l_th + 0.005 R above
//! the highest wall point, the contact centred on the wall. e = −v_n(t_f)/v_n(0) (observable `e`);
//! μ is kept as a series (the caption's quantity).
//!
//! **Readings of the surfaces (since 2026-12-22).** The entries judge the literal reading's sweep
//! (`lit_hard`, `shared::ch5::literal_run`: `SurfaceReading::literal_ch5`, the reading Ch. 5's
//! words support, in the stiff reading of the spring constants); the present reading's (`hard`,
//! the surfaces every run used before 2026-12-21) is the variant `present` at full fidelity
//! (values `<name>_present`).
//!
//! **Literal reading, measured (2026-12-22, `restitution run fig5_05 --full`, 12 Ψ₁ × 100
//! samples, 0 of 1200 failed, 4271 s of summed run time, 3.6 s an impact).** The mean e is almost
//! constant, 0.894 at Ψ₁ = 0.25, 0.94 from Ψ₁ = 2 to 6, 0.971 ± 0.020 at Ψ₁ = 10, and never reaches
//! 1: `e_spread_below_4` = 0.047 (reproduced), `e_max` = 0.971 (inconclusive against e > 1),
//! `psi1_cross_one` = +∞ (a declared deviation). μ ≈ 0.01 at every angle. `sens_ch5` attributes
//! the present reading's e > 1 to the chain-topped wall with vertex ends (+0.90 on e_max).
//!
//! **Present reading, full fidelity (commits 9bad7907 and ad95416e, `restitution run fig5_05 --full`, 1800 runs, 4570 s of summed
//! run time).** 2 runs stop with an energy error above 1 %. The mean e is 0.92 at Ψ₁ = 0.25 and
//! 0.5, 0.95 at 1, reaches 1 at Ψ₁ = 1.56 and rises steadily to 1.95 ± 0.06 at Ψ₁ = 10 (400
//! lattices; the 100 of commit 9bad7907 gave 2.11 ± 0.14); the lattice-to-lattice sd grows from 0.1 to 1.3.
//! So e exceeds 1 (`e_max` = 1.95, reproduced: the claim is e > 1), but early and gradually:
//! `psi1_cross_one` and `e_spread_below_4` are known deviations. (`e_max`'s upper band edge, 2,
//! was reasoned at Ψ₁ ≈ 1.7; at Ψ₁ = 10 energy allows e up to √(1 + Ψ₁²) ≈ 10. The band is left
//! as written before the run.)
//! In the bond-length reading (commit 72c87ea8: k_a read as
//! k_a m c²/ℓ², Δt = 10⁻³ R/c, 63 of 1200 runs failing by penetration) the mean e rose from
//! 0.62 to 1.08, reaching 1 at Ψ₁ = 7.2; that reading is not run any more.
//!
//! **Operational claims.** `e_max` = the largest mean e over Ψ₁ (must exceed 1);
//! `psi1_cross_one` = the smallest Ψ₁ at which the mean e, linearly interpolated between
//! neighbouring Ψ₁, reaches 1 ("abruptly around Ψ₁ = 4.5"); `e_spread_below_4` = max − min of
//! the mean e over Ψ₁ < 4 ("almost constant value" before the rise).
//!
//! **Contact size.** `contact_half_length_first` (no band: Ch. 5.2's 0.55 R is for the soft
//! wall) = √(2R d) at the smallest Ψ₁, d = R − the lowest centre height (`shared::ch5::contact_half_length`).
//!
//! **Resolution.** e at grazing incidence scatters strongly between samples (sd 0.9–1.4 at
//! Ψ₁ ≥ 6 in the stiff reading, 0.5–0.8 in the bond-length reading). Every quantity is
//! reported with the harness's bootstrap se over the samples; where the quick tier's few
//! samples leave it straddling a band edge it reads *inconclusive* (its `quick_inconclusive`
//! says so). No crossing of e = 1 is a failed claim: `psi1_cross_one` is then +∞ (*deviates*).
//!
//! **Integrator (economy `ch5_velocity_verlet`, commit edff248b, measured in the bond-length
//! reading).** Velocity Verlet instead of Forest–Ruth at the same step, one force evaluation a
//! step instead of three. Over the quick tier's 36 impacts, paired by scene:
//! Δe = −0.002 ± 0.002 (mean ± se, per-impact sd 0.010), largest relative energy error 4.7·10⁻⁴
//! against Forest–Ruth's 5.8·10⁻⁴; run time 29 s against 190 s (the latter summed on a loaded
//! machine); `e_spread_below_4` 0.119 against 0.11, the pending `e_max` and `psi1_cross_one` still
//! pending.
//!
//! **Fidelities.** quick: the literal reading at Ψ₁ = 1, 2, 3 × 4 samples and 4.5, 6, 8 × 2
//! samples (≈ 5 s an impact, ≈ 90 s of CPU; its entries read what their bootstrap intervals
//! support); full: the literal reading at Ψ₁ = 0.25 … 10 (12 angles, `shared::ch5::FULL_PSI1`)
//! × 100 samples (the dissertation's count; its se at Ψ₁ = 10 is 0.030, below the present
//! reading's 0.07 target, so no more are needed), and the present reading at the same angles ×
//! 100 samples and 200, 300, 400 at Ψ₁ = 6, 8, 10 ([`full_samples`], from the measured spread)
//! = 1800 impacts; its first 1200 took 2770 s of summed run time (commit 9bad7907, two processes
//! on the 2 cores).
//!
//! **Reference data:** `reference-data/fig5_05.json`.

use super::shared::ch5::{self as c5, Reading, HARD, SPEED};
use crate::harness::{Fidelity, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec};

/// Label prefix of the judged sweep: the literal reading's (`shared::ch5::literal_run`).
const MAIN: &str = c5::MAIN_HARD;
/// Label prefix of the present reading's sweep (the variant `present`).
const PRESENT: &str = "hard";

/// The reading of the spring constants (`shared::ch5::Reading`): the stiff reading, as Figs 5.2,
/// 5.4 and 5.7 (module doc, "Readings").
const READING: Reading = Reading::Stiff;

/// The case.
pub struct Case;

/// Lattice samples at Ψ₁ = `psi1` at full fidelity: the dissertation's 100 (Ch. 5.1), raised
/// where the 100-sample run of commit 9bad7907 gave a standard error of the mean e above 0.07, half the narrowest band (e_spread_below_4, 0.15) rounded down (the
/// sample count is chosen from the measured spread to meet the band): the lattice-to-lattice
/// sd was 0.88, 1.13, 1.38 at Ψ₁ = 6, 8, 10, so (sd/0.07)² = 157, 258, 388 samples, rounded
/// up to the hundred. Below Ψ₁ = 6 the se was ≤ 0.063 with 100.
fn full_samples(psi1: f64) -> usize {
    match psi1 {
        p if p >= 10.0 => 400,
        p if p >= 8.0 => 300,
        p if p >= 6.0 => 200,
        _ => 100,
    }
}

/// (Ψ₁, samples) of the sweep. Quick: 4 samples below Ψ₁ = 4, 2 above: in the stiff reading no
/// entry resolves at quick fidelity (≈ 33 samples at Ψ₁ = 3 would, module doc), so the quick
/// tier checks that the impacts complete and reports the unresolved values.
fn psi1(cfg: &RunConfig) -> Vec<(f64, u64)> {
    match cfg.fidelity {
        Fidelity::Quick => {
            let (low, high) = (cfg.samples_or(4) as u64, cfg.samples_or(2) as u64);
            vec![(1.0, low), (2.0, low), (3.0, low), (4.5, high), (6.0, high), (8.0, high)]
        }
        Fidelity::Full => c5::FULL_PSI1.iter().map(|&p| (p, cfg.samples_or(full_samples(p)) as u64)).collect(),
    }
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig5_05"
    }

    fn title(&self) -> &'static str {
        "e against Psi1 on a hard wall (k_a^(w) = 10 k_a^(d))"
    }

    fn claim(&self) -> &'static str {
        "On a hard wall (k_a^(w) = 10 k_a^(d)) e stays almost constant, then exceeds 1 abruptly around Ψ₁ = 4.5."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        // The judged sweep: the literal reading, at the quick tier's (Ψ₁, samples) or at
        // `shared::ch5::FULL_PSI1` × 100.
        let mut runs: Vec<RunSpec> = match cfg.fidelity {
            Fidelity::Quick => psi1(cfg)
                .into_iter()
                .flat_map(|(p, n)| (0..n).map(move |k| c5::literal_run(cfg, MAIN, HARD, p, k)))
                .collect(),
            Fidelity::Full => c5::literal_plan(cfg, MAIN, HARD),
        };
        // The present reading, a named variant (full fidelity).
        if cfg.fidelity == Fidelity::Full {
            runs.extend(
                psi1(cfg)
                    .into_iter()
                    .flat_map(|(p, n)| (0..n).map(move |k| (p, k)))
                    .map(|(p, k)| c5::run_in(READING, PRESENT, (HARD, p, SPEED), c5::POINTS, k, cfg)),
            );
        }
        runs
    }

    /// Full tier when not cached: the full run's 8841 s / 3000 ≈ 2.95 s an impact (module doc).
    fn full_cost_estimate_s(&self) -> Option<f64> {
        Some(2.95 * self.runs(&RunConfig::new(Fidelity::Full)).len() as f64)
    }
    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let mut out = hard_values(runs, MAIN);
        out.plot = PlotSpec {
            x_label: "Ψ₁ = tan γ".into(),
            y_label: "e".into(),
            series: vec!["e hard wall".into(), "e hard wall (present)".into()],
            ..Default::default()
        };
        // The present reading, a named variant (full fidelity).
        if c5::has(runs, PRESENT) {
            super::shared::merge_variant(&mut out, hard_values(runs, PRESENT), super::shared::PRESENT_NAME);
        }
        out.notes.push(
            "Fig. 5.5's caption reads 'The relation between Ψ1 and μ in the case of hard wall'; the text (Ch. 5.4) \
             describes e. The case follows the text; μ is kept as the series `mu hard wall`."
                .into(),
        );
        Ok(out)
    }
}

/// The values of one hard-wall sweep (`prefix`: [`MAIN`] or [`PRESENT`]).
fn hard_values(runs: &[RunResult], prefix: &str) -> Outcome {
    let mut out = Outcome::default();
    let e = c5::series(runs, prefix, "e", "e hard wall");
    out.series.push(c5::series(runs, prefix, "mu", "mu hard wall"));
    out.series.push(c5::series(runs, prefix, "t_contact", "t_contact hard wall"));
    let t = c5::tally(runs, prefix);
    if t.1 > 0 {
        out.notes.push(c5::failure_note("hard wall", &t));
    }
    let m = c5::means(&e);
    let put = |out: &mut Outcome, name: &str, value: f64, what: String| {
        out.values.insert(name.into(), value);
        out.notes.push(format!("{name} = {value:.3}: {what}"));
    };
    if let Some((x, y)) = c5::peak(&e) {
        put(&mut out, "e_max", y, format!("largest mean e, at Ψ₁ = {x}"));
    }
    let low: Vec<(f64, f64)> = m.iter().copied().filter(|p| p.0 < 4.0).collect();
    if low.len() >= 2 {
        let hi = low.iter().fold(f64::NEG_INFINITY, |a, p| a.max(p.1));
        let lo = low.iter().fold(f64::INFINITY, |a, p| a.min(p.1));
        put(&mut out, "e_spread_below_4", hi - lo, format!("max − min of the mean e over Ψ₁ < 4: {lo:.3} … {hi:.3}"));
    }
    let cross = m.windows(2).find(|w| w[0].1 < 1.0 && w[1].1 >= 1.0).map(|w| {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        (x0 + (1.0 - y0) * (x1 - x0) / (y1 - y0), [x0, x1])
    });
    match (m.first(), cross) {
        (Some(f), _) if f.1 >= 1.0 => put(&mut out, "psi1_cross_one", f.0, "the first angle already has e ≥ 1".into()),
        (_, Some((x, xs))) => {
            put(&mut out, "psi1_cross_one", x, format!("interpolated between Ψ₁ = {} and {}", xs[0], xs[1]))
        }
        _ => {
            // The claim fails: e never reaches 1 on the angles run.
            let max = m.iter().map(|p| p.1).fold(f64::NAN, f64::max);
            put(
                &mut out,
                "psi1_cross_one",
                f64::INFINITY,
                format!("the mean e stays below 1 at every Ψ₁ run (largest mean {max:.3}): no crossing"),
            );
        }
    }
    let a = c5::half_length_series(runs, prefix, "contact half-length hard wall");
    if let Some(p) = a.points.first() {
        out.values.insert("contact_half_length_first".into(), p.mean);
    }
    out.notes.push(format!(
            "Contact half-length √(2R(R − lowest centre height)) (Eq. 5.2's parabola; Ch. 5.2 uses |x_c − x_a| = 0.55 R): {}.",
            a.points.iter().map(|p| format!("{:.2} R at Ψ₁ = {}", p.mean, p.x)).collect::<Vec<_>>().join(", ")
        ));
    out.series.push(a);
    out.series.insert(0, e);
    out
}
