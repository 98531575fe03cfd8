//! # Fig. 5.2 — e against Ψ₁ = tan γ on a soft wall, |v(0)| = 0.1 c (Ch. 5.2)
//!
//! **Claim.** "COR increases with increasing Ψ₁ to exceed unity, and has a peak around
//! Ψ₁ = 6.0"; Eq. 5.5 with e_α = 0.95 and |x_c − x_a| = 0.55R, using μ(Ψ₁) measured at each
//! angle, "is qualitatively consistent with our numerical result, though the theoretical value
//! is smaller than the observed value". Ch. 5.4 adds: e does not exceed 1 when Ψ₁ is changed
//! at fixed v_n; at |v| = 0.01 c the peak moves to larger γ; a 400 + 2000-point system gives
//! similar results.
//!
//! **Simulated (pool `ch5`, shared with Figs 5.4 and 5.7).** Ch. 5.1's scene
//! (`scene::presets::oblique_ch5`): an 800-point random disk (k_a^(d) = 1, k_b = 10⁻³ k_a) on a
//! 4000-point 8R × 2R random wall at the same density with k_a^(w) = k_a^(d)/100, sides and
//! bottom fixed, δ = 0.03 R on both surfaces, a0 = 300/R, V0 = a0 m c² R/2, |v(0)| = 0.1 c,
//! v_t = |v| sin γ, v_n = |v| cos γ, velocity Verlet (`shared::ch5::METHOD`, the economy measured
//! in fig5_05); the disk starts l_th + 0.005 R above the highest wall point (`shared::ch5`).
//! It runs in two readings of the spring constants (`shared::ch5::Reading`):
//! - **Bond-length reading** (the crate's, k = k_a m c²/ℓ², E ≈ 392 m c²/R², Eq. 1.15 as
//!   printed), Δt = 10⁻³ R/c: the probe `probe_*` (Ψ₁ = 1, 3, one lattice), entry
//!   `soft_runs_completing`.
//! - **Stiff reading** (every spring ×`STIFF_FACTOR` = 9.54·10³/392 ≈ 24.3, so that E is the
//!   text's 9.54·10³ m c²/R²; Δt = 10⁻³ R/c, economy `ch5_stiff_step`; `FoldRule::Facing` for the folded wall):
//!   the sweep `stiff_*` that Figs 5.2, 5.4 and 5.7 are reduced from, and the Ch. 5.4 variants.
//!
//! **Why two readings.** In the bond-length reading every soft-wall impact tried blows up
//! (`Fault::Penetration`, 3–50 R/c into the contact) at γ = 0°, 45°, 60°, 80°, for δ = 0.03,
//! 0.02, 0.01 R, at |v| = 0.05 c and 0.03 c, for the 400 + 2000 system and at Δt = 2.5·10⁻⁴ R/c
//! (commits b59da44d, 32905a1d, 2c086848). Two causes were found (REPORT.md, `random_lattice_ka_units` and
//! `eq1_15_folded_surface`): the soft wall's sound speed is ≈ 0.09 c, so the impact is at
//! Mach ≈ 1.1 and the disk sinks 1.4–1.8 R into the 2 R wall; and the wall's surface folds into
//! zero-width fingers in the rough disk's notches, where Eq. 1.15's "nearest spring" is the
//! finger's far side and reports a penetration that never happened (`examples/ch5_penetration`).
//! The stiff reading takes the wall to Mach ≈ 0.16 and the facing rule handles the folds; the
//! literal rule still fails there (commit 3737bce8, `examples/ch5_stiffness_probe`).
//!
//! **Measured (stiff reading, `cargo run --release --example ch5_stiffness_probe -- 24.3 3 facing
//! 0.5 4.5 10`, commit 0c7af297, at Δt = 10⁻³/√24.3 R/c).** Every impact completes, ≈ 7 s each (≈ 1.2 s at
//! `STIFF_DT`), energy error ≤ 7·10⁻⁵,
//! contacts of 12–26 R/c; e = 0.66, 0.63, 0.68 at Ψ₁ = 0.5; 1.04, 1.16, 0.89 at 4.5; 0.94, 1.13,
//! 0.90 at 10. The disk's centre goes ≈ 0.45 R down at Ψ₁ = 0.5, so |x_c − x_a| from the
//! compression is ≈ 0.9 R rather than the text's 0.55 R; e at near-normal incidence is ≈ 0.66,
//! below the text's e_α = 0.95.
//!
//! **Full fidelity (commit 4c437e73, `restitution run fig5_02 fig5_04 fig5_07 --full`, 1492 runs, 2363 s
//! of summed run time, 14 min on 2 cores).** 1198 of 1200 stiff-reading impacts complete (the two
//! others stop with a disk point inside the wall at Δt = 2.03·10⁻⁴ R/c as well). The mean e rises
//! monotonically from 0.60 (Ψ₁ = 0.25) to 0.975 ± 0.016 (Ψ₁ = 10): it approaches 1 without
//! exceeding it and has no interior peak, while single impacts exceed 1 (4 % at Ψ₁ = 3, 44 % at
//! 10, largest 1.41). At |v| = 0.01 c the mean e exceeds 1 from Ψ₁ = 3 on (2.3 at 10). Fixed
//! v_n (Ψ₁ ≤ 2) keeps e ≤ 0.71; the 400 + 2000 system differs by +0.006 on average. Eq. 5.5
//! with e_α = 0.95 lies 0.45 above the data (the measured e_α is 0.26–0.67). Entries:
//! Beyond the sweep the mean e is 0.979, 0.974, 0.935 at Ψ₁ = 12.5, 15, 20 (100 lattices each):
//! a broad maximum of ≈ 0.98 over Ψ₁ ≈ 10–15, below 1. Entries:
//! `e_rise`, `stiff_runs_completing`, `e_below_one_fixed_vn`, `small_system_similar` reproduced;
//! `e_max`, `psi1_at_e_peak`, `theory_minus_data`, `peak_shift_slow` known deviations (full).
//!
//! **Theory.** Eq. 5.5 through Eqs. 5.3 (corrected, `theory::louge_tilt`), 5.4, 5.6, 5.7, 5.8
//! (corrected) with the measured mean μ at each angle, e_α = 0.95, |x_c − x_a| = 0.55 R, for
//! the dissertation's ν = 0.075 and for our lattice's ν = 0.25 (fig4_03); the curves join the
//! angles by straight lines (the dissertation used a cubic spline).
//!
//! **Operational claims.** `e_rise`: mean e at Ψ₁ = 4.5 minus mean e at Ψ₁ = 0.5 ("COR increases
//! with increasing Ψ₁"), the entry the quick tier can resolve; `stiff_runs_completing`: the
//! fraction of the stiff sweep's impacts that complete; the peak entries need the full sweep.
//!
//! **Readings of the surfaces (since 2026-12-22).** The entries on the |v| = 0.1 c sweep judge
//! the literal reading's (`shared::ch5::MAIN_SOFT` = `lit_soft`: `SurfaceReading::literal_ch5`,
//! the reading Ch. 5's words support, in the stiff reading of the spring constants; 12 Ψ₁ × 100
//! samples at full, `shared::ch5::QUICK_PSI1` × 3 at quick); the present reading's sweep above
//! (`stiff`) is the variant `present` at full fidelity (values `<name>_present`) and the baseline
//! of the Ch. 5.4 variants (`vn`, `slow`, `small`, `ext`), which are built on it. `sens_ch5`'s
//! `lit` cells share the literal runs at Ψ₁ = 1, 3, 4.5, 6, 10 × 8 samples.
//!
//! **Literal reading, measured (2026-12-22, `restitution run fig5_02 --full` on the committed
//! cache; 1200 impacts, none failed, 2.7 s of CPU each).** The mean e rises monotonically from
//! 0.619 (Ψ₁ = 0.25) to 0.915 ± 0.026 (Ψ₁ = 10): no interior peak and no e > 1 in the mean
//! (`e_max`, `psi1_at_e_peak`: declared deviations); Eq. 5.5 with e_α = 0.95 lies +0.21 above the
//! data. μ is small and falls with Ψ₁ (fig5_04).
//!
//! **Fidelities.** quick: the bond-length probe (2 failing runs, ≈ 3 s) and the literal sweep at
//! `shared::ch5::QUICK_PSI1` = 0.5, 2, 4.5, 10 × 3 samples (≈ 35 s of CPU); full: the literal and
//! the present sweeps at `FULL_PSI1` (12 angles) × 100 samples and the Ch. 5.4
//! variants in the stiff reading with [`VARIANT_SAMPLES`] lattices per angle (our choice; the
//! text gives no count): fixed v_n = 0.1 c at the angles where the slide v_t t_c (t_c ≈ 25 R/c)
//! stays on the 8R wall (Ψ₁ ≤ 2), the 400 + 2000 system, and |v| = 0.01 c; and `EXT_PSI1`
//! (Ψ₁ = 12.5, 15, 20 × 100 lattices) beyond the sweep, as a series that no entry reads.
//!
//! **Reference data:** `reference-data/fig5_02.json`.

use super::shared::ch5::{
    self as c5, Reading, E_ALPHA, MAIN_SOFT, NU_DISSERTATION, NU_OURS, POINTS, SOFT, SPEED, STIFF,
};
use crate::harness::{
    Curve, FailureBound, Fidelity, HarnessError, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec,
};

/// The slow impact speed of Ch. 5.4, c.
const SLOW: f64 = 0.01;

/// Ψ₁ of the bond-length probe of the soft wall at 0.1 c (one lattice sample each).
const PROBE_PSI1: [f64; 2] = [1.0, 3.0];

/// Lattices per angle of the Ch. 5.4 variants at full fidelity (our choice: the text gives none).
pub const VARIANT_SAMPLES: usize = 10;

/// Largest Ψ₁ of the fixed-v_n variant: v_t = 0.1 c Ψ₁ over a ≈ 25 R/c contact slides 5 R at
/// Ψ₁ = 2, which a disk starting at x = −3 R on the 8R wall (±4 R) still finishes on the wall.
const VN_MAX_PSI1: f64 = 2.0;

/// Ψ₁ beyond the sweep, full fidelity only (`ext_*`, 100 lattices each): the mean e is still rising
/// at Ψ₁ = 10. Reported as a series and a note; no entry reads it, so the entries stay on the
/// planned grid. Measured (commit 018295c6): 0.979 ± 0.019, 0.974 ± 0.023, 0.935 ± 0.031 at Ψ₁ = 12.5, 15, 20 (a
/// 20-lattice probe had put Ψ₁ = 15 at 1.03 ± 0.04: `CH5_PROBE_DT=1e-3 cargo run --release
/// --example ch5_stiffness_probe -- 24.3 20 facing 15 20`).
const EXT_PSI1: [f64; 3] = [12.5, 15.0, 20.0];

/// The Ψ₁ of the two ends of `e_rise` (both in the quick and the full sweep).
const RISE: (f64, f64) = (0.5, 4.5);

/// The case.
pub struct Case;

/// Entries computed from the stiff-reading sweep at |v| = 0.1 c.
const SWEEP_ENTRIES: [&str; 3] = ["e_max", "psi1_at_e_peak", "theory_minus_data"];

/// The fraction of the runs with `prefix` that complete ([`c5::tally`]; their failures are in
/// its note), if there are any.
fn completing(runs: &[RunResult], prefix: &str) -> Option<f64> {
    let (ok, failed, ..) = c5::tally(runs, prefix);
    (ok + failed > 0).then(|| ok as f64 / (ok + failed) as f64)
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig5_02"
    }

    fn title(&self) -> &'static str {
        "e against Psi1 on a soft wall, |v| = 0.1c, with Eq. 5.5"
    }

    fn claim(&self) -> &'static str {
        "On a soft wall e rises with Ψ₁ = tan γ above 1, peaking near Ψ₁ = 6; Eq. 5.5 (e_α = 0.95) follows it qualitatively but lies below."
    }

    fn pool(&self) -> Option<&'static str> {
        Some("ch5")
    }

    fn failure_bound(&self, runs: usize) -> FailureBound {
        FailureBound::all(runs, "the bond-length probe blows up by design (module doc); the stiff sweep's completed fraction is the entry stiff_runs_completing")
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut runs = c5::literal_plan(cfg, MAIN_SOFT, SOFT);
        runs.extend(c5::stiff_plan(cfg));
        // The bond-length reading's failure, tested at both fidelities.
        runs.extend(PROBE_PSI1.iter().map(|&p| c5::run("probe", SOFT, p, SPEED, 0, cfg)));
        if cfg.fidelity == Fidelity::Full {
            for &p in &EXT_PSI1 {
                for k in 0..super::shared::samples(cfg, 2, 100) {
                    runs.push(c5::run_in(Reading::Stiff, "ext", (SOFT, p, SPEED), POINTS, k, cfg));
                }
            }
            let n = cfg.samples_or(VARIANT_SAMPLES).min(VARIANT_SAMPLES) as u64;
            for &p in &c5::FULL_PSI1 {
                for k in 0..n {
                    if p <= VN_MAX_PSI1 {
                        // Fixed v_n = 0.1 c: |v| = v_n √(1 + Ψ₁²).
                        let at = (SOFT, p, SPEED * (1.0 + p * p).sqrt());
                        runs.push(c5::run_in(Reading::Stiff, "vn", at, POINTS, k, cfg));
                    }
                    runs.push(c5::run_in(Reading::Stiff, "small", (SOFT, p, SPEED), (400, 2000), k, cfg));
                    runs.push(c5::run_in(Reading::Stiff, "slow", (SOFT, p, SLOW), POINTS, k, cfg));
                }
            }
        }
        runs
    }

    /// Full tier when not cached (the `ch5` pool's soft-wall runs are counted here): the plan's
    /// runs at 2.09 s each, the committed full cache's mean (2026-12-22: 2992 runs, 6257 s of
    /// summed run time, the literal sweep's 2.7 s an impact among them).
    fn full_cost_estimate_s(&self) -> Option<f64> {
        Some(2.09 * self.runs(&RunConfig::new(Fidelity::Full)).len() as f64)
    }
    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let mut out = sweep_values(runs, MAIN_SOFT, "soft wall, |v| = 0.1 c, literal reading");
        out.plot = PlotSpec {
            x_label: "Ψ₁ = tan γ".into(),
            y_label: "e".into(),
            series: vec!["e".into(), "e (present)".into(), "e stiff beyond the sweep".into()],
            ..Default::default()
        };
        // The present reading, a named variant (full fidelity), and the baseline of the Ch. 5.4
        // variants below (they are built on it).
        if c5::has(runs, STIFF) {
            let present = sweep_values(runs, STIFF, "soft wall, |v| = 0.1 c, present reading");
            super::shared::merge_variant(&mut out, present, super::shared::PRESENT_NAME);
        }
        out.notes
            .push(c5::failure_note("soft wall, |v| = 0.1 c, bond-length reading (probe)", &c5::tally(runs, "probe")));
        if let Some(f) = completing(runs, "probe") {
            out.values.insert("soft_runs_completing".into(), f);
        }
        // Failures of the Ch. 5.4 variants are findings too; they are counted in their notes below.
        let main = c5::sweep(runs, STIFF);
        let peak_of = |s: &c5::Sweep| c5::peak(&s.e).map(|p| p.0);
        // Ch. 5.4: fixed v_n.
        match c5::sweep(runs, "vn") {
            Ok(v) => {
                if let Some((_, y)) = c5::peak(&v.e) {
                    out.values.insert("e_below_one_fixed_vn".into(), y);
                }
                let mut e = v.e;
                e.name = "e stiff fixed v_n".into();
                out.series.push(e);
            }
            Err(why) => {
                out.pending.insert(
                    "e_below_one_fixed_vn".into(),
                    format!("fixed v_n = 0.1 c sweep (full fidelity only, Ψ₁ ≤ {VN_MAX_PSI1}): {why}"),
                );
            }
        }
        // Ch. 5.4: |v| = 0.01 c (full fidelity only: ≈ 15–20 s an impact).
        match (c5::sweep(runs, "slow"), &main) {
            (Ok(slow), Ok(m)) => {
                if let (Some(a), Some(b)) = (peak_of(&slow), peak_of(m)) {
                    out.values.insert("peak_shift_slow".into(), a - b);
                    out.discrete.insert("peak_shift_slow".into());
                }
                let mut e = slow.e;
                e.name = "e stiff |v| = 0.01c".into();
                out.series.push(e);
            }
            (slow, m) => {
                let why = [
                    slow.err().map(|w| format!("|v| = 0.01 c sweep: {w}")),
                    m.as_ref().err().map(|w| format!("|v| = 0.1 c sweep, present reading: {w}")),
                ];
                let why: Vec<String> = why.into_iter().flatten().collect();
                out.pending.insert(
                    "peak_shift_slow".into(),
                    format!("{} (the |v| = 0.01 c sweep runs at full fidelity only)", why.join("; ")),
                );
            }
        }
        // Ch. 5.4: 400 + 2000 points.
        match (c5::sweep(runs, "small"), &main) {
            (Ok(small), Ok(m)) => {
                let diff: Vec<f64> = small
                    .angles
                    .iter()
                    .filter_map(|a| m.angles.iter().find(|b| b.0 == a.0).map(|b| a.1 - b.1))
                    .collect();
                if !diff.is_empty() {
                    out.values.insert("small_system_similar".into(), diff.iter().sum::<f64>() / diff.len() as f64);
                }
                let mut e = small.e;
                e.name = "e stiff 400+2000".into();
                out.series.push(e);
            }
            (small, m) => {
                let why = [
                    small.err().map(|w| format!("400 + 2000 sweep (full fidelity only): {w}")),
                    m.as_ref().err().map(|w| format!("800 + 4000 sweep, present reading: {w}")),
                ];
                let why: Vec<String> = why.into_iter().flatten().collect();
                out.pending.insert("small_system_similar".into(), why.join("; "));
            }
        }
        // Beyond the sweep (full fidelity only): a series and a note, no entry.
        let ext = c5::series(runs, "ext", "e", "e stiff beyond the sweep");
        if !ext.points.is_empty() {
            out.notes.push(format!(
                "Beyond the sweep (stiff reading, no entry reads it): mean e {}.",
                ext.points
                    .iter()
                    .map(|p| format!("{:.3} ± {:.3} at Ψ₁ = {} ({} runs)", p.mean, p.se.unwrap_or(f64::NAN), p.x, p.n))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
            out.series.push(ext);
        }
        for (p, what) in [
            ("ext", "beyond the sweep (`ext`)"),
            ("vn", "Ch. 5.4 variant `vn`"),
            ("small", "Ch. 5.4 variant `small`"),
            ("slow", "Ch. 5.4 variant `slow`"),
        ] {
            let t = c5::tally(runs, p);
            if t.0 + t.1 > 0 {
                out.notes.push(c5::failure_note(what, &t));
            }
        }
        Ok(out)
    }
}

/// The values of one soft-wall sweep at |v| = 0.1 c (`prefix`: [`MAIN_SOFT`] or [`STIFF`]):
/// `stiff_runs_completing`, `e_rise`, the peak, Eq. 5.5 against it, the contact size.
fn sweep_values(runs: &[RunResult], prefix: &str, what: &str) -> Outcome {
    let mut out = Outcome::default();
    out.notes.push(c5::failure_note(what, &c5::tally(runs, prefix)));
    if let Some(f) = completing(runs, prefix) {
        out.values.insert("stiff_runs_completing".into(), f);
    }
    let e_all = c5::series(runs, prefix, "e", "e");
    let at = |x: f64| e_all.points.iter().find(|p| p.x == x).map(|p| p.mean);
    match (at(RISE.0), at(RISE.1)) {
        (Some(a), Some(b)) => {
            out.values.insert("e_rise".into(), b - a);
        }
        _ => {
            out.pending.insert("e_rise".into(), format!("no successful run at Ψ₁ = {} or {}", RISE.0, RISE.1));
        }
    }
    let s = match c5::sweep(runs, prefix) {
        Ok(s) => s,
        Err(why) => {
            for k in SWEEP_ENTRIES {
                out.pending.insert(k.into(), why.clone());
            }
            out.series.extend([e_all, c5::series(runs, prefix, "mu", "mu")]);
            return out;
        }
    };
    if let Some((x, y)) = c5::peak(&s.e) {
        out.values.insert("e_max".into(), y);
        out.values.insert("psi1_at_e_peak".into(), x);
        out.discrete.insert("psi1_at_e_peak".into());
        out.notes.push(format!(
            "Largest mean e {y:.3} at Ψ₁ = {x}; mean e per Ψ₁: {}.",
            s.e.points.iter().map(|p| format!("{}: {:.3}", p.x, p.mean)).collect::<Vec<_>>().join(", ")
        ));
    }
    let data: Vec<(f64, f64, f64)> = s.angles.clone();
    for (nu, which) in [(NU_DISSERTATION, "dissertation's"), (NU_OURS, "our lattice's")] {
        let curve = c5::cor_curve(&s, nu, |_, _| Some(E_ALPHA));
        if let Some(d) = c5::mean_difference(&curve, &data) {
            let key = if nu == NU_DISSERTATION {
                "theory_minus_data".to_string()
            } else {
                format!("theory_minus_data_nu{nu}")
            };
            out.values.insert(key, d);
            out.notes.push(format!(
                "Eq. 5.5 (e_α = {E_ALPHA}, |x_c − x_a| = 0.55 R) with the {which} ν = {nu}: mean e_theory − e_data = {d:+.3}."
            ));
        }
        out.curves.push(Curve::line(format!("Eq. 5.5, e_α = {E_ALPHA}, ν = {nu}"), curve.0, curve.1));
    }
    let a = c5::half_length_series(runs, prefix, "contact half-length");
    if let Some(p) = a.points.first() {
        out.values.insert("contact_half_length_first".into(), p.mean);
    }
    out.series.extend([s.e, s.mu, s.t_contact, a]);
    out
}
