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
//! (`scene::presets::oblique_ch5`): an 800-point random disk (k_a^(d) = 1, k_b = 10⁻³ k_a in the
//! crate's bond-length reading) on a 4000-point 8R × 2R random wall at the same density with
//! k_a^(w) = k_a^(d)/100 (the disk's bond length as unit for both), sides and bottom fixed,
//! δ = 0.03 R on both surfaces, a0 = 300/R, V0 = a0 m c² R/2, |v(0)| = 0.1 c, v_t = |v| sin γ,
//! v_n = |v| cos γ, velocity Verlet at Δt = 10⁻³ R/c (`shared::ch5::METHOD`, the economy measured in
//! fig5_05; the probes fail with Forest–Ruth as with it); the disk starts l_th + 0.005 R above the
//! highest wall point, the contact centred on the wall (`shared::ch5`).
//!
//! **Theory.** Eq. 5.5 through Eqs. 5.3 (corrected, `theory::louge_tilt`), 5.4, 5.6, 5.7, 5.8
//! (corrected) with the measured mean μ at each angle, e_α = 0.95, |x_c − x_a| = 0.55 R, for
//! the dissertation's ν = 0.075 and for our lattice's ν = 0.25 (fig4_03); the curves join the
//! angles by straight lines (the dissertation used a cubic spline).
//!
//! **Status.** At |v(0)| = 0.1 c every soft-wall impact tried blows up: a disk surface point
//! passes through a wall surface spring (`forces::surface`, `Fault::Penetration`) 3–50 R/c into
//! the contact, at γ = 0°, 45°, 60°, 80° and for δ = 0.03, 0.02, 0.01 R (δ = 0 too at γ = 45°), at |v| = 0.05 c and
//! 0.03 c too, for the 400 + 2000 system too, and with Δt = 2.5·10⁻⁴ R/c at the same instant as
//! with 10⁻³ R/c (so not a step-size error). Why: in the crate's bond-length reading the soft wall
//! (k_a^(w) = 0.01 m c²/ℓ², E ≈ 1.11 k, fig4_03) has a longitudinal sound speed of ≈ 0.09 c, so the
//! impact is at Mach ≈ 1.1 and the wall cannot stop the disk elastically: the runs that survive
//! (δ = 0 and δ = 0.01 R at γ = 0°) show the disk sinking through the whole 2R-thick wall to its
//! fixed bottom (lowest centre height −2.06 R and −2.00 R), e = 0.21 and 0.24, contacts of 81 and
//! 124 R/c (≈ 20 s each). With the dissertation's E = 9.54·10³ m c²/R² (Ch. 5.1) the wall's sound
//! speed would be ≈ 0.6 c and the impact at Mach ≈ 0.16; its e_α = 0.95 at normal incidence
//! belongs to that regime. At |v| = 0.015 c the runs still blow up at Ψ₁ = 1, 3, 6 (23–65 R/c into
//! the contact; Ψ₁ = 10 survives, e = 0.60). At |v| = 0.01 c (Mach ≈ 0.11 in our reading) most
//! runs survive: Ψ₁ = 0, 1, 3, 4, 6 (seed 1) give e = 0.80, 0.83, 0.79, 0.67, 0.51 (no e > 1),
//! μ = 0.04, 0.24, 0.20, 0.24, 0.30, contacts of 100–124 R/c, 14–20 s an impact; Ψ₁ = 2 blows up
//! 42 R/c into the contact, at the wall surface spring (2901, 2876) that also fails at 0.015 c
//! (seed 1: the same wall lattice), which points at a local trap of the rough wall surface rather
//! than a global energy balance: with the wall smooth and the disk rough (δ_w = 0, δ_d = 0.03 R)
//! the same Ψ₁ = 2 impact survives (e = 0.91, μ = 0.13), while at 0.1 c (γ = 45°) a smooth wall
//! with a rough disk and a rough wall with a smooth disk both fail. The contact half-length √(2R(R − y_min)) is 0.55 R at
//! γ = 0° (the dissertation's |x_c − x_a| = 0.55 R). The entries computed from the sweep are
//! therefore `pending` with the failure; the reduction computes them as soon as the runs succeed.
//!
//! **Eq. 5.3 with both ν.** The theory curves are drawn for ν = 0.075 (dissertation) and
//! ν = 0.25 (ours); with no μ measured they are not drawn at quick fidelity.
//!
//! **Probe.** At quick fidelity two soft-wall impacts (Ψ₁ = 1 and 3, one lattice sample) are run
//! so that the failure is a tested entry, `soft_runs_completing` (the fraction of soft-wall runs
//! at 0.1 c that complete; at full fidelity over the whole sweep); the case expects failed runs
//! and judges them itself.
//!
//! **Fidelities.** quick: the probe only (`shared::ch5::SKIPPED`: the main sweep's failures would
//! cost minutes; measured: Ψ₁ = 1, 3, 6, 10 × 2 samples, plus one fixed-v_n and one 400 + 2000 run at
//! Ψ₁ = 3, all fail within ≈ 1–6 s, ≈ 17 s in all); full: Ψ₁ = 0.25 … 10
//! (12 angles) × 100 samples for each of |v| = 0.1 c, fixed v_n = 0.1 c, 400 + 2000 points and
//! |v| = 0.01 c. The cost of the 0.1 c sweeps cannot be measured while they fail (≈ 3 s a failed
//! run: ≈ 1 h for the three with Forest–Ruth); the 0.01 c sweep ≈ 1200 × 17 s ≈ 5.7 h of CPU with
//! Forest–Ruth. Velocity Verlet takes a third of that (one 0.01 c impact, Ψ₁ = 3, seed 1000: 4.5 s
//! against 13.6 s; both stop at t = 105.2 R/c as disk point 63 passes the same wall spring): ≈ 2.2 h
//! for all four sweeps.
//!
//! **Reference data:** `reference-data/fig5_02.json`.

use super::shared::ch5::{self as c5, E_ALPHA, NU_DISSERTATION, NU_OURS, SOFT, SPEED};
use crate::harness::{
    Curve, Fidelity, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec,
};

/// The slow impact speed of Ch. 5.4, c.
const SLOW: f64 = 0.01;

/// Ψ₁ of the quick probe of the soft wall at 0.1 c (one lattice sample each).
const PROBE_PSI1: [f64; 2] = [1.0, 3.0];

/// The case.
pub struct Case;

/// Entries computed from the soft-wall sweep at |v| = 0.1 c.
const SWEEP_ENTRIES: [&str; 3] = ["e_max", "psi1_at_e_peak", "theory_minus_data"];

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

    fn expects_failures(&self) -> bool {
        // The soft-wall runs at 0.1 c blow up (module doc): whether they complete is an entry.
        true
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut runs = c5::soft_plan(cfg);
        if cfg.fidelity == Fidelity::Quick {
            // A probe of the soft-wall scene, so that its failure is tested, not only described.
            runs.extend(PROBE_PSI1.iter().map(|&p| c5::run("probe", SOFT, p, SPEED, 0, cfg)));
        }
        let (psi, n): (Vec<f64>, u64) = match cfg.fidelity {
            // Not run: they blow up like the main sweep (`shared::ch5::SKIPPED`).
            Fidelity::Quick => (vec![], 0),
            Fidelity::Full => (c5::FULL_PSI1.to_vec(), cfg.samples_or(100) as u64),
        };
        for &p in &psi {
            for k in 0..n {
                // Fixed v_n = 0.1 c: |v| = v_n √(1 + Ψ₁²).
                runs.push(c5::run("vn", SOFT, p, SPEED * (1.0 + p * p).sqrt(), k, cfg));
                let mut small = c5::run("small", SOFT, p, SPEED, k, cfg);
                small.job = Job::impact(c5::scene(p, SPEED, (400, 2000), SOFT, super::shared::lattice_seed(cfg, k)));
                runs.push(small);
                if cfg.fidelity == Fidelity::Full {
                    runs.push(c5::run("slow", SOFT, p, SLOW, k, cfg));
                }
            }
        }
        runs
    }

    /// Full tier not cached: the `ch5` pool is counted here: ≈ 1 h for the three 0.1c sweeps
    /// (failing runs) and ≈ 1200 × 17 s for the 0.01c sweep with Forest–Ruth, a third of that with
    /// velocity Verlet (module doc).
    fn full_cost_estimate_s(&self) -> Option<f64> {
        Some((3600.0 + 1200.0 * 17.0) / 3.0)
    }
    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "Ψ₁ = tan γ".into(),
                y_label: "e".into(),
                series: vec!["e soft".into()],
                ..Default::default()
            },
            ..Default::default()
        };
        let t = c5::tally(runs, "soft");
        out.notes.push(c5::failure_note("soft wall, |v| = 0.1 c", &t));
        // Fraction of the soft-wall impacts at 0.1 c (the sweep, or the quick probe) that complete.
        let soft: Vec<&RunResult> =
            runs.iter().filter(|r| r.spec.label.starts_with("soft_") || r.spec.label.starts_with("probe_")).collect();
        if !soft.is_empty() {
            let ok = soft.iter().filter(|r| r.result.is_ok()).count();
            out.values.insert("soft_runs_completing".into(), ok as f64 / soft.len() as f64);
            for r in soft.iter().filter(|r| r.result.is_err()).take(2) {
                out.notes.push(format!(
                    "{} failed: {}",
                    r.spec.label,
                    r.result.as_ref().err().cloned().unwrap_or_default()
                ));
            }
        }
        // Any other failure is a problem of the case, not a finding.
        for r in runs.iter().filter(|r| r.result.is_err() && !soft.iter().any(|s| s.spec.label == r.spec.label)) {
            out.notes.push(format!(
                "run {} failed: {}",
                r.spec.label,
                r.result.as_ref().err().cloned().unwrap_or_default()
            ));
        }
        let main = c5::sweep(runs, "soft");
        let peak_of = |s: &c5::Sweep| c5::peak(&s.e).map(|p| p.0);
        // Ch. 5.4: fixed v_n.
        match c5::sweep(runs, "vn") {
            Ok(v) => {
                if let Some((_, y)) = c5::peak(&v.e) {
                    out.values.insert("e_below_one_fixed_vn".into(), y);
                }
                let mut e = v.e;
                e.name = "e soft fixed v_n".into();
                out.series.push(e);
            }
            Err(why) => {
                out.pending.insert("e_below_one_fixed_vn".into(), format!("fixed v_n = 0.1 c sweep: {why}"));
            }
        }
        // Ch. 5.4: |v| = 0.01 c (full fidelity only: ≈ 15–20 s an impact).
        match (c5::sweep(runs, "slow"), &main) {
            (Ok(slow), Ok(m)) => {
                if let (Some(a), Some(b)) = (peak_of(&slow), peak_of(m)) {
                    out.values.insert("peak_shift_slow".into(), a - b);
                }
                let mut e = slow.e;
                e.name = "e soft |v| = 0.01c".into();
                out.series.push(e);
            }
            (slow, m) => {
                let why = [
                    slow.err().map(|w| format!("|v| = 0.01 c sweep: {w}")),
                    m.as_ref().err().map(|w| format!("|v| = 0.1 c sweep: {w}")),
                ];
                let why: Vec<String> = why.into_iter().flatten().collect();
                out.pending.insert(
                    "peak_shift_slow".into(),
                    format!(
                        "{}. The |v| = 0.01 c sweep runs only at full fidelity: measured ≈ 14–20 s an impact (contacts of 100–124 R/c; \
                         γ = 0°, 45°, 80.5°, seed 1: e = 0.80, 0.83, 0.51), 12 angles × 100 samples ≈ 5–6 h of CPU",
                        why.join("; ")
                    ),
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
                e.name = "e soft 400+2000".into();
                out.series.push(e);
            }
            (small, m) => {
                let why = [
                    small.err().map(|w| format!("400 + 2000 sweep: {w}")),
                    m.as_ref().err().map(|w| format!("800 + 4000 sweep: {w}")),
                ];
                let why: Vec<String> = why.into_iter().flatten().collect();
                out.pending.insert("small_system_similar".into(), why.join("; "));
            }
        }
        for p in ["vn", "small", "slow"] {
            let t = c5::tally(runs, p);
            if t.0 + t.1 > 0 {
                out.notes.push(c5::failure_note(&format!("Ch. 5.4 variant `{p}`"), &t));
            }
        }
        let s = match main {
            Ok(s) => s,
            Err(why) => {
                for k in SWEEP_ENTRIES {
                    out.pending.insert(k.into(), why.clone());
                }
                out.series.extend([c5::series(runs, "soft", "e", "e soft"), c5::series(runs, "soft", "mu", "mu soft")]);
                return Ok(out);
            }
        };
        if let Some((x, y)) = c5::peak(&s.e) {
            out.values.insert("e_max".into(), y);
            out.values.insert("psi1_at_e_peak".into(), x);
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
                out.notes.push(format!("Eq. 5.5 (e_α = {E_ALPHA}, |x_c − x_a| = 0.55 R) with the {which} ν = {nu}: mean e_theory − e_data = {d:+.3}."));
            }
            out.curves.push(Curve::line(format!("Eq. 5.5, e_α = {E_ALPHA}, ν = {nu}"), curve.0, curve.1));
        }
        let a = c5::half_length_series(runs, "soft", "contact half-length soft");
        if let Some(p) = a.points.first() {
            out.values.insert("contact_half_length_first".into(), p.mean);
        }
        out.series.extend([s.e, s.mu, s.t_contact, a]);
        Ok(out)
    }
}
