//! # Fig. 3.2 — COR against impact speed for elastic walls of finite thickness (Ch. 3.3)
//!
//! **Claim.** A triangular-lattice disk hitting a square-lattice elastic wall whose two sides
//! are fixed rebounds less from thinner walls: at equal v (0.02c–0.18c) e is smaller for
//! larger D_d/T_w (0.4 … 1.0), and the structureless wall of model A gives the largest e.
//! Sondergaard et al.'s rescaling by Zener's impact parameter did *not* collapse the
//! dissertation's data (Ch. 3.4).
//!
//! **Simulated** (`scene::presets::elastic_wall_ch3`). Model A's disk (R = 20 d0, 1459 points,
//! κ = m c²/d0², orientation θ = 0) on a square-lattice wall, width 4 disk diameters (8 R),
//! thickness T_w = 2R/(D_d/T_w), left and right columns fixed, bottom free (Ch. 3.2 fixes only
//! "two sides": a plate clamped on two edges, as in Sondergaard et al.'s experiment). Wall
//! springs from App. C: NN k₁ and NNN k₂ with the wall's Young's modulus normal to its surface
//! (Eq. C.14 along y) equal to the disk's E = 2κ/√3
//! (`theory::square_lattice::wall_springs_matching_triangular_disk`). **The free second
//! condition is ν = 1/3**: then k₁ = 2k₂, the one square lattice that is isotropic (the
//! anisotropic terms of C.14 and C.17 vanish), so the wall has the disk's E *and* ν = 1/3 in
//! every direction: the wall is the disk's material, and Zener's material factors are 1.
//! A scan ν = 0.1 … 0.45 at one point (D_d/T_w = 1, 0.1c; series `e vs wall nu`) shows what the
//! free condition is worth: e = 0.074 … 0.333 (quick), so Ch. 3's wall is not determined by
//! "E_wall = E_disk" alone (`nu_sensitivity`: ν = 0.2 against 1/3). Wall density = the disk's
//! (point mass ρ a²; a mass m per point at a = d0 would make the wall 13 % lighter, checked
//! once, `density_sensitivity`). Contact: Eq. 1.15–1.16
//! between the disk's boundary points and the wall's top springs, a0 = 100/d0 = 2000/R,
//! V0 = m c² a0 d0/2 (model A's; it only shifts the contact distance), l_th = d0. The rigid
//! wall is `presets::model_a` with the same a0 (every point feels V0 e^{−a0 y}, Eq. 2.1). e is
//! Eq. 1.1 on the disk's centre of mass once the contact force is zero again.
//!
//! **Time step.** The printed Δt = 10⁻² R/c blows up (a disk point passes through a wall
//! surface spring at step 64 at 0.1c, at step 72 at 0.18c with Δt = 5·10⁻³; also at 3·10⁻³):
//! per step the disk moves v Δt = 1.8·10⁻³ R, 3.6 decay lengths 1/a0 of the contact force. We
//! read the step as 10⁻² √(m/κ) = 5·10⁻⁴ R/c (Ch. 2.1.3 gives model A's steps in √(m/κ)),
//! stable and converged: at 0.18c, D_d/T_w = 1, e = 0.25562, 0.25539, 0.25485 at Δt = 2·10⁻³,
//! 10⁻³, 2.5·10⁻⁴ R/c. Quick fidelity uses 2·10⁻³ (checked against 5·10⁻⁴ in `dt_sensitivity`).
//!
//! **Wall spacing and cost.** The dissertation's 6400-point wall is ≈ 160 × 40 at T_w = 2R:
//! spacing a ≈ d0 = 0.05 R, kept at full fidelity (6601 points at D_d/T_w = 1, 16261 at 0.4:
//! a = d0 exactly with n − 1 spacings across 8 R and across T_w gives 161 × 41, not 160 × 40).
//! Quick fidelity uses a coarser wall, a = 2 d0 = 0.1 R (1701 … 4131 points) to stay within
//! its CPU budget; `spacing_sensitivity` compares it with a = d0 at one point (|Δe| = 0.009 at
//! 0.1c, D_d/T_w = 1). Measured costs (one thread): a = d0, Δt = 2·10⁻³: 2.7 s (D_d/T_w = 1,
//! 0.02c) to 6 s (0.4, 0.02c); at the full step 5·10⁻⁴ 4.9 s (1, 0.18c) to 22–26 s (0.4,
//! 0.02c). Quick: 20 elastic + 5 rigid runs + 12 checks, 33 s of CPU. Full: 7 ratios × 9
//! speeds at a = d0, Δt = 5·10⁻⁴ (≈ 63 × 10 s) + 9 rigid runs + checks (≈ 2.5 min): ≈ 13 min
//! of CPU (not run as a whole; see the reduced run below).
//!
//! **Reach-back and re-contact checks.** The same impact on a wall twice as wide (8 disk
//! diameters; `width_sensitivity`, the largest |Δe| over D_d/T_w = 0.4 and 1 at 0.02c, the
//! longest contact) measures whether waves reflected at the clamped sides return before
//! separation; one run continued 30 R/c after separation (`recontact_change`) tests whether
//! the vibrating plate catches the disk again. Orientation θ = π/12 once (`theta_sensitivity`).
//!
//! **Operational tests.** (a) `ordering_violations`: over all speeds and neighbouring
//! thicknesses, how often e(larger D_d/T_w) ≥ e(smaller D_d/T_w); (b) `rigid_wall_violations`:
//! how often model A's e is not above every elastic wall's; (c) `energy_error`; (d) the
//! Sondergaard rescaling, see below; (e) `wall_energy_share_min`: of the energy the disk loses,
//! ½M v²(1 − e²), the share not in the disk's own vibration after separation (so in the wall),
//! smallest over the elastic-wall runs (Ch. 3.4 blames "the macroscopic vibration of the wall").
//!
//! **Sondergaard et al.'s rescaling.** Zener's impact parameter for a sphere of radius R_s on an
//! infinite plate of thickness h (C. Zener, Phys. Rev. 59, 669 (1941); used by R. Sondergaard,
//! K. Chaney, C. E. Brennen, J. Appl. Mech. 57, 694 (1990), the dissertation's Ref. 15) is
//! λ = (π^{3/2}/√3) (R_s/h)² (v/c_p)^{1/5} (ρ_s/ρ_p)^{3/5} [E_p(θ_s + θ_p)]^{2/5}·const, with
//! θ = (1 − ν²)/(πE): the text of the paper was not available to us (the `search` tool found
//! only later works that use λ, e.g. the Roma Tre study of Zener–Tsai contact times, MDPI Appl.
//! Sci. 16, 89 (2026)), so the prefactor and the material factor are from memory. They do not
//! matter here: our disk and wall are one material, so every material factor is 1 and
//! λ ∝ (D_d/T_w)² v^{1/5}; a rescaling is a collapse test whatever its constant. We take
//! λ = (π^{3/2}/√3)(R/T_w)² (v/c)^{1/5}. The spread about a common curve is the rms residual
//! of one quadratic in ln x fitted to every elastic-wall point: `spread_before` with x = v
//! (thickness ignored), `sondergaard_spread` with x = λ, `spread_within` the pooled rms of a
//! quadratic in ln v per thickness (the floor: how smooth one curve is). A quadratic in ln x is
//! unchanged by x → x^k, so the only freedom of a one-parameter power rescaling is s in
//! x = v (D_d/T_w)^s (Zener: s = 2/(1/5) = 10); `best_exponent_s` and `best_spread` are the
//! best s on a grid (0 … 20, step 0.05) and its spread, a diagnostic.
//!
//! **Measured** (quick, 2026-12-13). e falls with v on every wall: 0.718 → 0.522 at
//! D_d/T_w = 0.4, 0.371 → 0.266 at 1.0 (0.02c → 0.18c); the rigid wall gives 0.93–0.98. Both
//! orderings hold at every speed with margins ≥ 0.045 (neighbouring thicknesses) and ≥ 0.25
//! (rigid wall over the thickest elastic wall). Energy error ≤ 2.1·10⁻⁴; Δt 2·10⁻³ vs 5·10⁻⁴:
//! 0.1 %; θ = π/12: 0.9 %; wall density √3/2 of the disk's (one mass m per d0² cell):
//! e = 0.243 against 0.288 (0.1c, D_d/T_w = 1; −15 %, `density_sensitivity`); wall spacing
//! 2 d0 vs d0: 3.2 % (0.288 vs 0.279 at 0.1c, D_d/T_w = 1); ν = 0.2 vs 1/3: 30 %.
//! Waves reflected at the clamped sides: the longest
//! contact-to-separation time (13.9 R/c at 0.02c) exceeds the longitudinal round trip to a side
//! (7.5 R/c), so reflections do come back before separation at the lowest speeds, but doubling
//! the width changes e by ≤ 0.4 %: the finite clamped plate acts as a wide one. Continuing 30 R/c
//! after separation changes nothing (no second contact). The wall carries ≥ 95.6 % of the
//! energy the disk loses (the same bookkeeping closes to 6·10⁻⁶ on the rigid wall). Rescaling: rms about one common curve
//! 0.116 in v, 0.035 in Zener's λ (a factor 3.3 better, still 50 times the 0.0007 of a single
//! thickness's curve); the best power s is 5.7 (rms 0.031), not Zener's 10. Our data do not
//! collapse either, as the dissertation found. A reading, not tested: Zener's exponents come
//! from the 3D Hertz law and the frequency-independent point mobility of a Kirchhoff plate; a 2D
//! disk on a strip has neither (Eq. 1.7's logarithm, a frequency-dependent line-load mobility),
//! so a collapse in λ is not expected in 2D.
//!
//! **Reduced full-like run** (the dissertation's spacing a = d0, Δt = 5·10⁻⁴, D_d/T_w = 0.4, 0.6,
//! 0.8, 1 × v = 0.02, 0.1, 0.18c, `examples/ch3_scene` + `restitution scene`): e = 0.7247,
//! 0.5917, 0.5233 (0.4); 0.6282, 0.5264, 0.4771 (0.6); 0.4935, 0.4077, 0.3804 (0.8); 0.3653,
//! 0.2792, 0.2555 (1.0); energy error ≤ 10⁻⁴; wall times 5–26 s. Ordering as at quick fidelity;
//! rms about a common curve 0.120 in v, 0.040 in λ, best s = 5.45 (0.033).
//!
//! **Reference data:** `reference-data/fig3_02.json`.

use crate::harness::{
    Fidelity, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec, Series,
};
use crate::integrate::Method;
use crate::scene::presets;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Contact stiffness a0 = 100/d0 (Ch. 3.2), 1/R.
const A0: f64 = 100.0 * presets::CH3_RADIUS_OVER_D0;
/// Wall width in disk diameters (Ch. 3.2).
const WIDTH: f64 = 4.0;
/// Wall Poisson ratio: k₁ = 2k₂, the isotropic square lattice (module docs).
const NU_WALL: f64 = 1.0 / 3.0;
/// The dissertation's wall spacing (6400 points, 160 × 40 at T_w = 2R), R.
const SPACING_FULL: f64 = 1.0 / presets::CH3_RADIUS_OVER_D0;
/// The quick wall's spacing, R.
const SPACING_QUICK: f64 = 2.0 * SPACING_FULL;
/// Δt = 10⁻² √(m/κ) = 5·10⁻⁴ R/c (module docs), and the quick step.
const DT_FULL: f64 = 5e-4;
const DT_QUICK: f64 = 2e-3;
/// The reference step of the Δt check at full fidelity.
const DT_REF_FULL: f64 = 2.5e-4;
/// Wall Poisson ratios of the ν scan at D_d/T_w = 1, v = 0.1c (besides [`NU_WALL`]).
const NU_SCAN: [f64; 5] = [0.1, 0.2, 0.25, 0.4, 0.45];
/// Points of the disk (R = 20 d0), each of mass m: M in m.
const DISK_POINTS: f64 = 1459.0;
/// How long the re-contact check keeps running after separation, R/c.
const AFTER: f64 = 30.0;

/// The case.
pub struct Case;

struct Plan {
    ratios: Vec<f64>,
    speeds: Vec<f64>,
    spacing: f64,
    dt: f64,
    dt_ref: f64,
}

fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => Plan {
            ratios: vec![0.4, 0.6, 0.8, 1.0],
            speeds: vec![0.02, 0.06, 0.10, 0.14, 0.18],
            spacing: SPACING_QUICK,
            dt: DT_QUICK,
            dt_ref: DT_FULL,
        },
        Fidelity::Full => Plan {
            ratios: vec![0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0],
            speeds: (1..=9).map(|i| 0.02 * f64::from(i)).map(|v| (v * 100.0).round() / 100.0).collect(),
            spacing: SPACING_FULL,
            dt: DT_FULL,
            dt_ref: DT_REF_FULL,
        },
    }
}

/// One elastic-wall run.
#[derive(Clone, Debug)]
struct Wall {
    label: String,
    /// D_d/T_w.
    r: f64,
    /// Impact speed, c.
    v: f64,
    /// Disk orientation, rad.
    theta: f64,
    /// Wall width, disk diameters.
    width: f64,
    /// Wall lattice spacing, R.
    a: f64,
    /// Wall Poisson ratio.
    nu: f64,
    /// Time step, R/c.
    dt: f64,
    /// Time run past separation, R/c.
    after: f64,
    /// Wall density over the disk's.
    density: f64,
}

impl Wall {
    /// The main grid's run at (D_d/T_w, v) for a plan.
    fn main(p: &Plan, r: f64, v: f64) -> Self {
        let (theta, width, a, nu, dt, after, density) = (0.0, WIDTH, p.spacing, NU_WALL, p.dt, 0.0, 1.0);
        Wall { label: format!("wall_r{r}_v{v}"), r, v, theta, width, a, nu, dt, after, density }
    }

    /// A check: the main run at (D_d/T_w, v), renamed.
    fn check(p: &Plan, label: &str, r: f64, v: f64) -> Self {
        Wall { label: label.into(), ..Wall::main(p, r, v) }
    }

    fn spec(&self) -> RunSpec {
        let mut scene = presets::elastic_wall_ch3(self.v, self.r, self.theta, self.width, self.a, self.nu);
        scene.dt = self.dt;
        scene.stop.after = self.after;
        scene.bodies[1].point_mass *= self.density;
        let coords = BTreeMap::from([
            ("dd_over_tw".into(), self.r),
            ("v".into(), self.v),
            ("theta".into(), self.theta),
            ("width".into(), self.width),
            ("spacing".into(), self.a),
            ("nu".into(), self.nu),
            ("dt".into(), self.dt),
            ("density".into(), self.density),
        ]);
        RunSpec { label: self.label.clone(), coords, job: Job::impact(scene) }
    }
}

fn rigid(v: f64, dt: f64) -> RunSpec {
    let scene = presets::model_a(v, 0.0, A0, presets::CH3_RADIUS_OVER_D0, Method::ForestRuth, dt);
    let coords = BTreeMap::from([("v".into(), v), ("dt".into(), dt)]);
    RunSpec { label: format!("rigid_v{v}"), coords, job: Job::impact(scene) }
}

/// Wall density over the disk's with one mass m per point at spacing d0 (the other reading
/// of Ch. 3.2's "6400 mass points"): m/d0² against ρ = m/(√3 d0²/2).
const ONE_MASS_PER_D0_CELL: f64 = 0.866_025_403_784_438_6;

/// The checks, for a plan.
fn checks(p: &Plan, quick: bool) -> Vec<Wall> {
    let mut c = vec![
        Wall { width: 2.0 * WIDTH, ..Wall::check(p, "check_width_r0.4", 0.4, 0.02) },
        Wall { width: 2.0 * WIDTH, ..Wall::check(p, "check_width_r1", 1.0, 0.02) },
        Wall { after: AFTER, ..Wall::check(p, "check_after", 1.0, 0.02) },
        Wall { theta: PI / 12.0, ..Wall::check(p, "check_theta", 1.0, 0.10) },
        Wall { dt: p.dt_ref, ..Wall::check(p, "check_dt", 1.0, 0.18) },
        Wall { density: ONE_MASS_PER_D0_CELL, ..Wall::check(p, "check_density", 1.0, 0.10) },
    ];
    for nu in NU_SCAN {
        c.push(Wall { nu, ..Wall::check(p, &format!("check_nu{nu}"), 1.0, 0.10) });
    }
    if quick {
        c.push(Wall { a: SPACING_FULL, ..Wall::check(p, "check_spacing", 1.0, 0.10) });
    }
    c
}

/// Zener's impact parameter for one material (module docs): λ = (π^{3/2}/√3)(R/T_w)² (v/c)^{1/5}
/// with R/T_w = (D_d/T_w)/2.
fn zener_lambda(dd_over_tw: f64, v: f64) -> f64 {
    PI.powf(1.5) / 3f64.sqrt() * (0.5 * dd_over_tw).powi(2) * v.powf(0.2)
}

/// Least-squares quadratic y = c0 + c1 x + c2 x² (normal equations; x centred for conditioning):
/// the residuals.
fn quadratic_residuals(x: &[f64], y: &[f64]) -> Option<Vec<f64>> {
    let n = x.len();
    if n < 4 {
        return None;
    }
    let xm = x.iter().sum::<f64>() / n as f64;
    let u: Vec<f64> = x.iter().map(|v| v - xm).collect();
    let s = |k: i32| u.iter().map(|v| v.powi(k)).sum::<f64>();
    let t = |k: i32| u.iter().zip(y).map(|(v, w)| v.powi(k) * w).sum::<f64>();
    let m = [[n as f64, s(1), s(2)], [s(1), s(2), s(3)], [s(2), s(3), s(4)]];
    let b = [t(0), t(1), t(2)];
    let det3 = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det3(&m);
    if d.abs() < 1e-300 {
        return None;
    }
    // Cramer's rule.
    let c: Vec<f64> = (0..3)
        .map(|j| {
            let mut mj = m;
            for i in 0..3 {
                mj[i][j] = b[i];
            }
            det3(&mj) / d
        })
        .collect();
    Some(u.iter().zip(y).map(|(v, w)| w - (c[0] + c[1] * v + c[2] * v * v)).collect())
}

fn rms(r: &[f64]) -> f64 {
    (r.iter().map(|v| v * v).sum::<f64>() / r.len() as f64).sqrt()
}

/// rms residual of all points about one quadratic in ln x.
fn spread(points: &[(f64, f64)]) -> Option<f64> {
    let (x, y): (Vec<f64>, Vec<f64>) = points.iter().map(|&(x, y)| (x.ln(), y)).unzip();
    quadratic_residuals(&x, &y).map(|r| rms(&r))
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig3_02"
    }

    fn title(&self) -> &'static str {
        "COR against impact speed for elastic walls of finite thickness"
    }

    fn claim(&self) -> &'static str {
        "At equal impact speed e is smaller for larger D_d/T_w (0.4 to 1.0); the structureless wall (model A) gives \
         the largest e; Sondergaard et al.'s rescaling does not collapse the data."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let p = plan(cfg);
        let mut runs = Vec::new();
        for &r in &p.ratios {
            for &v in &p.speeds {
                runs.push(Wall::main(&p, r, v).spec());
            }
        }
        for &v in &p.speeds {
            runs.push(rigid(v, p.dt));
        }
        runs.extend(checks(&p, cfg.fidelity == Fidelity::Quick).iter().map(Wall::spec));
        runs
    }

    /// Full tier when not cached: 63 elastic runs at 5–26 s plus ≈ 2.5 min of checks (module doc).
    fn full_cost_estimate_s(&self) -> Option<f64> {
        Some(780.0)
    }
    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let p = plan(cfg);
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let by_label = |l: &str| runs.iter().find(|r| r.spec.label == l);
        let e_of = |l: &str| by_label(l).and_then(|r| r.get("e"));
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "impact speed v (c)".into(),
                y_label: "coefficient of restitution e".into(),
                series: p
                    .ratios
                    .iter()
                    .map(|r| format!("e D_d/T_w={r}"))
                    .chain(std::iter::once("e model A (rigid wall)".to_string()))
                    .collect(),
                ..Default::default()
            },
            ..Default::default()
        };
        let mut values = BTreeMap::new();
        // e(v) per thickness, and the rigid wall.
        let mut grid: Vec<Vec<Option<f64>>> = Vec::new();
        for &r in &p.ratios {
            let row: Vec<Option<f64>> = p.speeds.iter().map(|&v| e_of(&format!("wall_r{r}_v{v}"))).collect();
            let samples: Vec<(f64, f64)> = p.speeds.iter().zip(&row).filter_map(|(&v, e)| e.map(|e| (v, e))).collect();
            out.series.push(Series::from_samples(format!("e D_d/T_w={r}"), "e", &samples));
            grid.push(row);
        }
        let rigid_e: Vec<Option<f64>> = p.speeds.iter().map(|&v| e_of(&format!("rigid_v{v}"))).collect();
        let samples: Vec<(f64, f64)> = p.speeds.iter().zip(&rigid_e).filter_map(|(&v, e)| e.map(|e| (v, e))).collect();
        out.series.push(Series::from_samples("e model A (rigid wall)", "e", &samples));
        let failed: Vec<&str> = runs.iter().filter(|r| r.result.is_err()).map(|r| r.spec.label.as_str()).collect();
        if !failed.is_empty() {
            return Err(fail(format!("runs failed: {}", failed.join(", "))));
        }
        let at = |i: usize, j: usize| grid[i][j].expect("every run succeeded");
        // (a) ordering at equal v between neighbouring thicknesses; (b) the rigid wall above all.
        let (mut violations, mut min_gap) = (0usize, f64::INFINITY);
        let (mut rigid_violations, mut rigid_gap) = (0usize, f64::INFINITY);
        for (j, rigid_j) in rigid_e.iter().enumerate() {
            for i in 1..p.ratios.len() {
                let gap = at(i - 1, j) - at(i, j);
                min_gap = min_gap.min(gap);
                if gap <= 0.0 {
                    violations += 1;
                }
            }
            let top = (0..p.ratios.len()).map(|i| at(i, j)).fold(f64::NEG_INFINITY, f64::max);
            let g = rigid_j.expect("every run succeeded") - top;
            rigid_gap = rigid_gap.min(g);
            if g <= 0.0 {
                rigid_violations += 1;
            }
        }
        values.insert("ordering_violations".into(), violations as f64);
        values.insert("ordering_min_gap".into(), min_gap);
        values.insert("rigid_wall_violations".into(), rigid_violations as f64);
        values.insert("rigid_wall_min_gap".into(), rigid_gap);
        // (c) energy conservation over every run.
        let worst = runs.iter().filter_map(|r| r.get("energy_error")).fold(0.0, f64::max);
        values.insert("energy_error".into(), worst);
        // Where the lost energy goes: ½ M v² (1 − e²) leaves the disk's translation (M = 1459 m); what
        // is not in the disk's own vibration after separation is in the wall ("the macroscopic
        // vibration of the wall", Ch. 3.4).
        let share = |r: &RunResult| {
            let (e, v, internal) = (r.get("e")?, r.spec.coord("v"), r.get("internal_energy_after")?);
            let lost = 0.5 * DISK_POINTS * v * v * (1.0 - e * e);
            Some((lost - internal) / lost)
        };
        let shares: Vec<f64> = runs.iter().filter(|r| r.spec.label.starts_with("wall_")).filter_map(share).collect();
        let wall_share_min = shares.iter().copied().fold(f64::INFINITY, f64::min);
        if !shares.is_empty() {
            values.insert("wall_energy_share_min".into(), wall_share_min);
        }
        // On the rigid wall all of it must be in the disk: a check of the bookkeeping.
        let rigid_share_max = runs
            .iter()
            .filter(|r| r.spec.label.starts_with("rigid_"))
            .filter_map(share)
            .map(f64::abs)
            .fold(0.0, f64::max);
        values.insert("rigid_wall_energy_share_max".into(), rigid_share_max);
        out.notes.push(format!(
            "Of the energy the disk loses, the wall carries at least {:.1} % (over all elastic-wall runs); the rest \
             is the disk's own vibration. On the rigid wall the disk's vibration accounts for the loss to {:.1e}.",
            100.0 * wall_share_min,
            rigid_share_max
        ));
        // (d) the rescaling.
        let mut pts_v = Vec::new();
        let mut pts_l = Vec::new();
        for (i, &r) in p.ratios.iter().enumerate() {
            for (j, &v) in p.speeds.iter().enumerate() {
                pts_v.push((v, at(i, j)));
                pts_l.push((zener_lambda(r, v), at(i, j)));
            }
        }
        let within: Vec<f64> = p
            .ratios
            .iter()
            .enumerate()
            .filter_map(|(i, _)| {
                let (x, y): (Vec<f64>, Vec<f64>) =
                    p.speeds.iter().enumerate().map(|(j, &v)| (v.ln(), at(i, j))).unzip();
                quadratic_residuals(&x, &y)
            })
            .flatten()
            .collect();
        // The rescaled data, for the tables (not drawn: another abscissa).
        for (i, &r) in p.ratios.iter().enumerate() {
            let samples: Vec<(f64, f64)> =
                p.speeds.iter().enumerate().map(|(j, &v)| (zener_lambda(r, v), at(i, j))).collect();
            out.series.push(Series::from_samples(format!("e vs Zener lambda D_d/T_w={r}"), "e", &samples));
        }
        let (before, after) = (spread(&pts_v), spread(&pts_l));
        let floor = (!within.is_empty()).then(|| rms(&within));
        // Best one-parameter rescaling x = v (D_d/T_w)^s.
        let best = (0..=400)
            .map(|k| 0.05 * f64::from(k))
            .filter_map(|s| {
                let pts: Vec<(f64, f64)> = p
                    .ratios
                    .iter()
                    .enumerate()
                    .flat_map(|(i, &r)| p.speeds.iter().enumerate().map(move |(j, &v)| (i, j, r, v)))
                    .map(|(i, j, r, v)| (v * r.powf(s), at(i, j)))
                    .collect();
                spread(&pts).map(|sp| (s, sp))
            })
            .min_by(|a, b| a.1.total_cmp(&b.1));
        if let (Some(b), Some(a), Some(w)) = (before, after, floor) {
            values.insert("spread_before".into(), b);
            values.insert("sondergaard_spread".into(), a);
            values.insert("spread_within".into(), w);
            values.insert("sondergaard_spread_ratio".into(), a / b);
            out.notes.push(format!(
                "Sondergaard/Zener rescaling λ ∝ (D_d/T_w)² v^(1/5): rms of e about one quadratic in ln x is {b:.4} with \
                 x = v (thickness ignored), {a:.4} with x = λ (ratio {:.2}); one quadratic in ln v per thickness leaves \
                 {w:.4} (the floor).",
                a / b
            ));
        }
        if let Some((s, sp)) = best {
            values.insert("best_exponent_s".into(), s);
            values.insert("best_spread".into(), sp);
            out.notes.push(format!(
                "Best one-parameter rescaling x = v (D_d/T_w)^s on s = 0 … 20: s = {s:.2} with rms {sp:.4} (Zener's λ is \
                 s = 10)."
            ));
        }
        // The checks.
        let rel = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) => Some((a - b).abs() / b),
            _ => None,
        };
        let main = |r: f64, v: f64| e_of(&format!("wall_r{r}_v{v}"));
        let checks_found = [
            ("width_sensitivity", {
                let a = rel(e_of("check_width_r0.4"), main(0.4, 0.02));
                let b = rel(e_of("check_width_r1"), main(1.0, 0.02));
                a.zip(b).map(|(a, b)| a.max(b))
            }),
            ("recontact_change", rel(e_of("check_after"), main(1.0, 0.02))),
            ("nu_sensitivity", rel(e_of("check_nu0.2"), main(1.0, 0.1))),
            ("theta_sensitivity", rel(e_of("check_theta"), main(1.0, 0.1))),
            ("density_sensitivity", rel(e_of("check_density"), main(1.0, 0.1))),
            ("dt_sensitivity", rel(main(1.0, 0.18), e_of("check_dt"))),
            ("spacing_sensitivity", rel(main(1.0, 0.1), e_of("check_spacing"))),
        ];
        for (k, v) in checks_found {
            if let Some(v) = v {
                values.insert(k.into(), v);
            }
        }
        out.notes.push(format!(
            "Checks (relative change of e): wall width 8 instead of 4 diameters at 0.02c {}; running {AFTER} R/c past \
             separation {}; ν = 0.2 instead of 1/3 {}; θ = π/12 {}; wall density √3/2 of the disk's {}; Δt = {} vs {} R/c {}; spacing d0 vs \
             {:.2} R {}.",
            fmt(values.get("width_sensitivity")),
            fmt(values.get("recontact_change")),
            fmt(values.get("nu_sensitivity")),
            fmt(values.get("theta_sensitivity")),
            fmt(values.get("density_sensitivity")),
            p.dt,
            p.dt_ref,
            fmt(values.get("dt_sensitivity")),
            p.spacing,
            fmt(values.get("spacing_sensitivity")),
        ));
        // The free condition of App. C: e against the wall's ν at one point (not drawn).
        let mut nu_samples: Vec<(f64, f64)> =
            NU_SCAN.iter().filter_map(|nu| Some((*nu, e_of(&format!("check_nu{nu}"))?))).collect();
        if let Some(e) = main(1.0, 0.1) {
            nu_samples.push((NU_WALL, e));
        }
        nu_samples.sort_by(|a, b| a.0.total_cmp(&b.0));
        out.series.push(Series::from_samples("e vs wall nu (D_d/T_w=1, v=0.1c)", "e", &nu_samples));
        out.notes.push(format!(
            "The wall's ν (the condition App. C leaves free once E_y = E_disk) matters: at D_d/T_w = 1, 0.1c, e = {} for \
             ν = {}.",
            nu_samples.iter().map(|p| format!("{:.3}", p.1)).collect::<Vec<_>>().join(", "),
            nu_samples.iter().map(|p| format!("{:.3}", p.0)).collect::<Vec<_>>().join(", ")
        ));
        // Contact and separation times against the return of waves from the clamped sides.
        let t_sep_max = runs
            .iter()
            .filter(|r| r.spec.label.starts_with("wall_"))
            .filter_map(|r| Some(r.get("t_separation")? - r.get("t_start")?))
            .fold(0.0, f64::max);
        values.insert("longest_contact_to_separation".into(), t_sep_max);
        out.notes.push(format!(
            "Longest time from first contact to separation: {t_sep_max:.2} R/c. A longitudinal wave (c_L = √(C11/ρ) = \
             √(9/8) c for k₁ = 2k₂) needs 2 × 4R / c_L = {:.1} R/c to reach a clamped side and come back.",
            8.0 / (9.0f64 / 8.0).sqrt()
        ));
        out.notes.push(format!(
            "Ordering margin: the smallest e(D_d/T_w) − e(next larger D_d/T_w) at equal v is {min_gap:.4}; model A \
             exceeds the most elastic wall by at least {rigid_gap:.4}."
        ));
        out.values = values;
        Ok(out)
    }
}

fn fmt(v: Option<&f64>) -> String {
    v.map_or("not run".into(), |v| format!("{v:.2e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::harness::Observables;

    /// The full plan reduces (it is never run in the tests): synthetic e falling with D_d/T_w and v.
    #[test]
    fn full_plan_has_unique_labels_and_reduces() {
        let cfg = RunConfig::new(Fidelity::Full);
        let specs = Case.runs(&cfg);
        assert_eq!(specs.len(), 7 * 9 + 9 + 11);
        let mut labels: Vec<&str> = specs.iter().map(|s| s.label.as_str()).collect();
        labels.sort_unstable();
        labels.dedup();
        assert_eq!(labels.len(), specs.len());
        let runs: Vec<RunResult> = specs
            .into_iter()
            .map(|spec| {
                let (r, v) = (spec.coords.get("dd_over_tw").copied().unwrap_or(0.0), spec.coord("v"));
                let e = if spec.label.starts_with("rigid") { 0.95 } else { 0.8 - 0.5 * r - v };
                let obs: Observables = [("e", e), ("energy_error", 1e-5), ("t_start", 1.0), ("t_separation", 9.0)]
                    .into_iter()
                    .map(|(k, x)| (k.to_string(), x))
                    .collect();
                RunResult {
                    spec: spec.into(),
                    result: Ok(obs.into()),
                    arrays: Default::default(),
                    wall_s: 0.0,
                    cached: false,
                }
            })
            .collect();
        let out = Case.reduce(&cfg, &runs).unwrap();
        assert_eq!(out.values["ordering_violations"], 0.0);
        assert_eq!(out.values["rigid_wall_violations"], 0.0);
        assert!(out.values.contains_key("sondergaard_spread") && out.values.contains_key("width_sensitivity"));
        assert!(!out.values.contains_key("spacing_sensitivity"), "quick-only check");
    }
}
