//! The economies the cases use or have measured: a scene is modelled no bigger than its bands need.
//! REPORT.md prints this list; each entry names the measurement behind its figures.

use crate::harness::economy::{Economy, EconomyStatus::*};

/// Every measured economy.
pub const ECONOMIES: &[Economy] = &[
    Economy {
        id: "ch4_velocity_verlet",
        cases: &["fig4_05", "fig4_06", "fig4_07"],
        instead: "velocity Verlet at Δt = 10⁻³ R/c (`shared::ch4::{METHOD, DT}`)",
        of: "Forest–Ruth (4th-order symplectic) at Δt = 10⁻³ R/c, Ch. 4.1's integrator and step",
        saves: "≈ 2.8× CPU (`restitution bench`, random_1600_disk_wall: 9.1 against 25.8 ns a point-step); the \
                quick tier's 108 Ch. 4 impacts take 46 s of summed run time",
        change: "paired by scene over the quick tier's 108 impacts: Δe = −0.004 ± 0.004, Δβ = −0.003 ± 0.016 \
                 (mean ± se); largest energy error 7·10⁻⁴ against Forest–Ruth's 2.3·10⁻³; every verdict of \
                 fig4_05–07 unchanged (bands ±0.05 in e, ±0.1 in β0, ±0.03 in μ0). Single impacts differ by \
                 sd 0.043 in e and 0.17 in β: one impact is not converged in Δt by any method (wp_oblique)",
        evidence: "`restitution run fig4_05 fig4_06 fig4_07 --quick` before and after, runs paired by label \
                   (commit 06a89d8e)",
        status: Adopted,
    },
    Economy {
        id: "ch4_velocity_verlet_3e-3",
        cases: &["fig4_05", "fig4_06", "fig4_07"],
        instead: "velocity Verlet at Δt = 3·10⁻³ R/c (and 2·10⁻³)",
        of: "Forest–Ruth at Δt = 10⁻³ R/c",
        saves: "≈ 8.5× CPU at 3·10⁻³ (the 108 quick impacts: 17 s of summed run time), ≈ 4× at 2·10⁻³",
        change: "paired over the 108 impacts at 3·10⁻³: Δe = 0.001 ± 0.004, Δβ = 0.009 ± 0.010, but the energy \
                 errors at grazing incidence put fig4_05's `e_error_from_energy` at 0.013 (0.018 at 2·10⁻³), \
                 outside its band of 0.01 (Forest–Ruth: 0.002); at 2·10⁻³ μ0 also fell to 0.133, outside \
                 [0.15, 0.21] (quick's 6 samples: the fit moves by ≈ 0.02 under any change of step)",
        evidence: "`restitution run fig4_05 fig4_06 fig4_07 --quick` with `shared::ch4::DT` = 3·10⁻³, 2·10⁻³ \
                   (commit 06a89d8e); 12-seed pairs at cot γ = 4, 2: `CH4_SCAN_SAMPLES=1 cargo run --release \
                   --example ch4_speed_scan -- 0.1 12 0.25,0.5 3e-3 vv`",
        status: Rejected,
    },
    Economy {
        id: "ch5_velocity_verlet",
        cases: &["fig5_02", "fig5_04", "fig5_05", "fig5_07"],
        instead: "velocity Verlet at Δt = 10⁻³ R/c (`shared::ch5::METHOD`)",
        of: "Forest–Ruth at Δt = 10⁻³ R/c, Ch. 5.1's scheme",
        saves: "≈ 3× CPU: fig5_05's 36 quick impacts 29 s of run time (Forest–Ruth: 190 s on a loaded machine); one \
                soft-wall impact at 0.01c 4.5 s against 13.6 s",
        change: "paired by scene over fig5_05's 36 quick impacts: Δe = −0.002 ± 0.002 (per-impact sd 0.010), \
                 largest energy error 4.7·10⁻⁴ against 5.8·10⁻⁴; `e_spread_below_4` 0.119 against 0.11 (band \
                 0.15). The soft-wall failures are the same: the 0.01c probe (Ψ₁ = 3, seed 1000) stops with both \
                 methods at t = 105.2 R/c, disk point 63 through the same wall spring",
        evidence: "`restitution run fig5_05 --quick` before and after, runs paired by label; `restitution scene` \
                   on `cargo run --release --example ch5_scene -- 71.57 0.01 800 4000 0.01 0.03 1000` with \
                   each integrator (commit edff248b)",
        status: Adopted,
    },
    Economy {
        id: "ch5_stiff_step",
        cases: &["fig5_02", "fig5_04", "fig5_07"],
        instead: "Δt = 10⁻³ R/c in Ch. 5's stiff reading on the soft wall (`shared::ch5::STIFF_DT`, velocity \
                  Verlet; ω Δt ≈ 0.15 for the disk's stiffest springs)",
        of: "Δt = 10⁻³/√24.3 = 2.03·10⁻⁴ R/c, the step that keeps the bond-length reading's ω Δt \
             (`presets::stiffened`)",
        saves: "≈ 6.4× CPU: the 103 paired soft-wall impacts took 119 s against 758 s of summed run time (0.1 c); \
                57 s against 377 s for 32 impacts at 0.01 c",
        change: "paired by label over `restitution run fig5_02 --full --samples 20`'s first 201 runs \
                 (commit 4c437e73): soft wall at 0.1 c, Δe = −0.0008 ± 0.0027, Δμ = +0.0007 ± 0.0019 (n = 103, \
                 per-pair sd 0.027 against a lattice-to-lattice sd of 0.10); fixed v_n Δe = −0.002 ± 0.004 \
                 (n = 33); 400 + 2000 points +0.003 ± 0.003 (n = 32); 0.01 c −0.0001 ± 0.0000 (n = 32); \
                 largest energy error 1.4·10⁻³ against 1.3·10⁻⁴; the one failed run (400 + 2000, Ψ₁ = 0.5, \
                 sample 5) fails at both steps. Not for the hard wall (k_a^(w) = 10 k_a^(d), ×24.3, ω Δt ≈ 0.5): \
                 15 probe impacts at Ψ₁ = 1 … 8 gave e equal to 4 digits, but fig5_05's full tier at 10⁻³ R/c had \
                 59 of 1200 impacts stop with an energy error above 1 %, 40 of them at Ψ₁ ≤ 1, so fig5_05 keeps \
                 10⁻³/√24.3 R/c",
        evidence: "`restitution run fig5_02 --full --samples 20` at each step, runs paired by label; \
                   `CH5_PROBE_WALL=10 CH5_PROBE_DT=… cargo run --release --example ch5_stiffness_probe -- 24.3 3 \
                   facing 1 3 4.5 6 8` at 2.03·10⁻⁴ and 10⁻³; `restitution run fig5_05 --full` at 10⁻³ \
                   (commits 4c437e73, 9bad7907)",
        status: Adopted,
    },
    Economy {
        id: "ch4_respa",
        cases: &["fig4_05", "fig4_06", "fig4_07"],
        instead: "impulse r-RESPA (`integrate::Method::Respa { inner: 3 }`): springs on Δt = 3·10⁻³ R/c, walls \
                  and the disk–wall contact (Eq 1.15) on 3 substeps of 10⁻³ R/c",
        of: "velocity Verlet at Δt = 10⁻³ R/c for every force (`shared::ch4::{METHOD, DT}`)",
        saves: "≈ 1.7× CPU on an idle machine: 24 impacts (`ch4_speed_scan -- 0.1 12 0.4,2 3e-3 respa3`) took \
                5.9 s of CPU against 9.3–10.4 s for velocity Verlet at 10⁻³ R/c and 3.4 s for velocity Verlet at \
                3·10⁻³: the walls and the contact are ≈ 35 % of a step's work, so their three evaluations a step \
                eat most of the saving (the quick tier's summed run times, 39.5 s against 46.0 s, were taken on a \
                loaded machine)",
        change: "paired by label over the 108 quick impacts: Δe = +0.007 ± 0.004, Δβ = −0.001 ± 0.013, largest \
                 energy error 1.4·10⁻³ against 7·10⁻⁴; fig4_05's `e_error_from_energy` 0.0112, outside its band \
                 of 0.01 (velocity Verlet at 3·10⁻³ for every force: 0.013): the energy error at 3·10⁻³ comes from \
                 the springs, not from the contact",
        evidence:
            "`restitution run fig4_05 fig4_06 fig4_07 --quick` with `shared::ch4::METHOD` = `Respa { inner: 3 }`, \
                   `DT` = 3·10⁻³, runs paired by label with the committed cache; `cargo run --release --example \
                   ch4_speed_scan -- 0.1 12 0.4,2 <dt> <vv|respa3>` timed with /usr/bin/time (commit 94dc8a01); the \
                   integrator's tests in tests/integrators.rs (`respa_*`)",
        status: Rejected,
    },
    Economy {
        id: "ch4_400_points",
        cases: &["fig4_05", "fig4_06", "fig4_07"],
        instead: "400 points in disk and wall",
        of: "the dissertation's 1600 + 1600 points (Ch. 4.1)",
        saves: "4× CPU (0.11 s against 0.44 s an impact)",
        change: "at γ = 30°, 4 lattice samples: e −0.109 ± 0.038, β +0.64 ± 0.25, outside the bands of fig4_05 \
                 (±0.05) and fig4_06 (±0.1): the coarser surface is another surface (δ is a third of its spacing, not \
                 two thirds)",
        evidence: "wp_resolution's entries `ch4_e_change_400_to_1600`, `ch4_beta_change_400_to_1600`",
        status: Rejected,
    },
    Economy {
        id: "model_a_large_step",
        cases: &["wp_resolution"],
        instead: "velocity Verlet at 0.25 √(m/κ) for model A up to R = 80 d0 (23 233 points)",
        of: "Forest–Ruth at 5·10⁻³ √(m/κ) (Ch. 2.1.3)",
        saves: "≈ 150× (a 23 233-point impact at 0.1c takes 0.58 s)",
        change: "|e(Δt) − e(Δt/2)| ≤ 5.8·10⁻⁴ over the five sizes (entry `model_a_step_error_max`, band 10⁻³)",
        evidence: "`restitution run wp_resolution --quick`",
        status: Adopted,
    },
    Economy {
        id: "static_disk_on_wall",
        cases: &["fig6_01", "fig6_02"],
        instead: "the static equilibrium by Newton's method (faer sparse Cholesky, `Job::DiskOnWall`)",
        of: "damped dynamics until the disk is at rest",
        saves: "≈ 120× CPU at 100 R/c of damped dynamics (4.7 s against 0.04 s), and the damped run never comes \
                to rest: ξ swings ±1–2 % up to 2000 R/c",
        change: "the damped run's late time-mean ξ is within 0.012 (quick: outside the band 0.01 of entry \
                 `damped_late_mean_error`, a known deviation, since the damped run is not at rest) and 4·10⁻⁴ \
                 (full) of Newton's, relative",
        evidence: "fig6_01 (`restitution run fig6_01 --quick`), its value `cost_ratio` and its plot of error \
                   against CPU time",
        status: Adopted,
    },
    Economy {
        id: "static_band",
        cases: &["fig4_03"],
        instead: "E and ν of the stretched band from its static equilibrium (`statics::solve`)",
        of: "stretching the band dynamically and waiting for it to settle",
        saves: "3 Newton iterations against ≈ 2.2·10⁵ damped steps (entries `newton_iterations`, `damped_steps`)",
        change: "|ΔE/E| and |Δν| below 10⁻⁶ (entries `newton_matches_damped_young`, `…_poisson`, band 10⁻⁶)",
        evidence: "fig4_03 (`restitution run fig4_03 --quick`): the damped relaxation is still run on one sample \
                   (quick) or every sample (full) as the check",
        status: Adopted,
    },
    Economy {
        id: "model_a_pefrl",
        cases: &["fig2_05"],
        instead: "PEFRL at Δt = 0.1 √(m/κ)",
        of: "Forest–Ruth at 5·10⁻³ √(m/κ) (Ch. 2.1.3's symplectic check of model A)",
        saves: "15× the force evaluations (40 against 600 per √(m/κ)); fig2_05's quick tier 11 s of CPU against 82 s",
        change: "every verdict unchanged; prefactor 1.124, fit rms 0.03757 against 0.03756; t_f within 7·10⁻⁵ \
                 (relative) of the dissertation's RK4 at 1.6·10⁻³ √(m/κ) (entry `dt_sensitivity`, band 10⁻³); energy \
                 error 3·10⁻⁸ (band 10⁻⁶). At full 2 of 241 runs (R = 80 d0, 0.2c, where the disk deforms \
                 plastically) exceed the energy band (1.9·10⁻⁵, 1.2·10⁻⁶): a known deviation of this economy",
        evidence: "`restitution run fig2_05 --quick` before and after; `--full` (1531 s of run time, commit 2adb58da)",
        status: Adopted,
    },
    Economy {
        id: "model_a_velocity_verlet",
        cases: &["fig2_02", "fig2_05"],
        instead: "velocity Verlet near its stability limit (Δt ≈ 0.25–0.7 √(m/κ))",
        of: "RK4 at Δt = 1.6·10⁻³ √(m/κ) and Forest–Ruth at 5·10⁻³ √(m/κ) (Ch. 2.1.3)",
        saves: "≈ 270× the force evaluations of Forest–Ruth at 5·10⁻³ √(m/κ) for |Δe| ≤ 10⁻⁴ (22 evaluations per \
                R/c at 0.1c against 6000)",
        change: "|Δe| ≤ 10⁻⁴ against a converged reference (wp_model_a), ≤ 5.8·10⁻⁴ at 0.25 √(m/κ) for R = 10 … 80 d0 \
                 (wp_resolution); but its energy error (2.6·10⁻⁵ at R = 20 d0, 4.5·10⁻⁶ at 40 d0, 0.25 √(m/κ)) \
                 breaks fig2_05's 10⁻⁶ band, so fig2_05 uses PEFRL instead",
        evidence: "`restitution run wp_model_a --quick`, `restitution run wp_resolution --quick`. Not adopted in \
                   fig2_02: its 12-orientation full tier would need its neighbour-change and energy entries rerun",
        status: Measured,
    },
    Economy {
        id: "boundary_only_wall",
        cases: &["fig2_02"],
        instead: "the potential wall acting on the disk's boundary points only (`WallPoints::Boundary`)",
        of: "the wall acting on every point (Ch. 2.1.3 (i))",
        saves: "4 % of one model-A impact's CPU (8.03 s against 8.37 s, R = 20 d0, 0.01c): the wall's force is \
                cheap beside the springs'",
        change: "|Δe| = 5·10⁻¹³ (entry `boundary_only_wall_no_visible_difference`, band ≤ 5·10⁻³)",
        evidence: "fig2_02's runs `A_R20_v0.01_th1_fr` and `…_bnd` (results/fig2_02/quick)",
        status: Measured,
    },
    Economy {
        id: "wall_cut",
        cases: &["fig4_05", "fig4_06", "fig4_07", "fig5_02", "fig5_04", "fig5_05", "fig5_07"],
        instead: "the elastic wall cut to the region that waves reach during the contact (sound speed × contact \
                  time), fixed beyond",
        of: "the dissertation's whole 8R × 2R wall (Ch. 4.1, Ch. 5.1)",
        saves: "nothing: in every oblique scene the reachable region is larger than the wall. Reach = c_w t_c with \
                the measured contact times (observable `t_contact`, medians over 100 lattices) and the wall's sound \
                speed c_w ≈ (ℓ_w/ℓ_d) √(k_a^(w)/k_a^(d)) c_d (a 2D spring network's E ∝ k and ρ ∝ m/ℓ², so its \
                sound speed ∝ ℓ √(k/m); c_d ≈ c for the bond-length reading's disk, fig4_03's E/k = 1.11, and \
                √24.3 c in Ch. 5's stiff reading): Ch. 4, 1600 wall points on 16 R² against 1600 disk points on \
                π R² give ℓ_w/ℓ_d ≈ 2.3, so c_w ≈ 7 c, and t_c ≈ 11.4 R/c (cot γ = 10 and 2.5): reach ≈ 80 R; \
                Ch. 5 (equal density) soft wall, c_w ≈ 0.49 c, t_c ≈ 20–26 R/c (Ψ₁ = 0.25 … \
                10), reach ≈ 10–13 R; Ch. 5 hard wall, c_w ≈ 16 c, t_c ≈ 2.6–3.7 R/c, reach ≈ 40–60 R; against the \
                wall's half-width 4 R and depth 2 R. fig3_02's walls are the subject of their figure (their \
                thickness is the parameter)",
        change: "not run: a cut inside the reachable region would remove waves that return to the contact before \
                 it ends",
        evidence: "`t_contact` of the committed full runs (results/pool/ch4/full, results/pool/ch5/full \
                   `stiff_*`, results/fig5_05/full; commit 53a0ba7b); the springs of `scene::presets::oblique_ch4` and \
                   `oblique_ch5`",
        status: Measured,
    },
    Economy {
        id: "start_at_the_edge",
        cases: &["fig5_02", "fig5_04", "fig5_05", "fig5_07"],
        instead: "the disk started l_th + 0.005 R above the wall's highest surface point, at the edge of Eq 1.16's \
                  range (`presets::oblique_ch5`), and every impact stopped at separation (`StopRule::at_separation`)",
        of: "a start at a fixed height (Ch. 4's disk starts 0.27 R above the wall, `presets::oblique_ch4`) and a \
             fixed end time",
        saves: "Ch. 5: at Ψ₁ = 10, v_n = 0.01 c the free flight is 0.5 R/c instead of the ≈ 27 R/c a fixed 0.27 R \
                margin would take, against contacts of 20–26 R/c (computed from the preset's geometry, not timed). \
                Ch. 4 keeps its fixed start: 12–15 % of each run's steps come before the contact force starts \
                (`t_start` / (steps Δt) over the committed full runs: 0.126, 0.123, 0.121, 0.152 at tan γ = 0.1, \
                0.4, 1, 6), so the edge start would save ≤ 15 % but change every Ch. 4 job and so rerun the 12 600 \
                cached full impacts (≈ 1.5 h of CPU). After the contact force ends, 1–7 % (Ch. 4) and 4–15 % \
                (Ch. 5) of the steps remain before the separation test stops the run",
        change: "none in exact arithmetic: beyond l_th Eq 1.16's force is zero, so the free flight is exact under \
                 every integrator; after separation the disk flies freely. Not measured numerically (the Ch. 5 \
                 runs were only ever made this way)",
        evidence: "the doc of `scene::presets::oblique_ch5`; observables `t_start`, `t_end`, `steps` of \
                   results/pool/ch4/full and results/pool/ch5/full (commit 53a0ba7b)",
        status: Adopted,
    },
    Economy {
        id: "ch4_rigid_wall",
        cases: &["fig4_05", "fig4_06", "fig4_07"],
        instead: "a rigid, flat potential wall V0 e^{−a0 (y − y_wall)} (Eq 2.1, the same a0 = 300/R and V0) acting on \
                  the disk's boundary points",
        of: "Ch. 4.1's elastic random wall (1600 points, k_a = 10, rough surface δ = 0.03 R, the Eq 1.15–1.16 \
             contact)",
        saves: "≈ 2× CPU: 6 impacts took 1.1 s against 2.2 s (the wall is half the points)",
        change: "paired by lattice, 6 samples at cot γ = 5, 2, 0.5: Δe = −0.172 ± 0.027, −0.156 ± 0.041, −0.114 ± \
                 0.011 (fig4_05's band ±0.05); Δβ = −0.85 ± 0.28, −0.92 ± 0.18, −0.30 ± 0.06 (fig4_06's ±0.1): on the \
                 flat frictionless wall β ≈ −1 (−1.11 … −1.01) and e = 0.517 ± 0.023 at every angle, since nothing \
                 couples the tangential motion to the normal one. The wall's rough surface carries the friction of \
                 Figs 4.6–4.7, and the rigid wall gives the lower e (a stiffer contact; cause not separated)",
        evidence: "`cargo run --release --example ch4_rigid_wall -- 6 0.2,0.5,2` (commit 53a0ba7b)",
        status: Rejected,
    },
    Economy {
        id: "fig5_05_samples_from_spread",
        cases: &["fig5_05"],
        instead: "lattice samples per angle chosen from the measured spread: 100, and 200, 300, 400 at Ψ₁ = 6, 8, \
                  10 (`fig5_05::full_samples`, (sd/SE_MAX)² rounded up to the hundred)",
        of: "one sample count at every angle large enough for the widest angle (400 × 12 angles)",
        saves: "1800 impacts instead of 4800 (≈ 2.6×; 4570 s of summed run time instead of ≈ 12 000 s at 2.5 s an \
                impact)",
        change: "every mean e the entries read has se ≤ 0.07 (SE_MAX) except Ψ₁ = 5's 0.072, which no entry reads \
                 alone; with 100 samples everywhere `e_max` was pending (se 0.138 at Ψ₁ = 10)",
        evidence: "`restitution run fig5_05 --full` (commit ad95416e); the sd of the 100-sample run of commit \
                   9bad7907, quoted in `full_samples`' doc",
        status: Adopted,
    },
];

#[cfg(test)]
mod tests {
    #[test]
    fn the_list_is_valid() {
        crate::harness::economy::validate(super::ECONOMIES).unwrap();
    }

    #[test]
    fn cases_exist() {
        for e in super::ECONOMIES {
            for c in e.cases {
                assert!(crate::reproductions::find(c).is_ok(), "economy {}: no case {c}", e.id);
            }
        }
    }
}
