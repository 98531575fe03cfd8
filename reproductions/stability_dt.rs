//! # Stability limits — the largest stable time step of each integrator
//!
//! **Claim.** Not a figure of the dissertation: it chose its steps (RK4 at
//! Δt = 1.6·10⁻³ √(m/κ), Forest–Ruth at 5·10⁻³ √(m/κ) in Ch. 2.1.3; 10⁻³ R/c in Ch. 4–5)
//! without saying how close they are to the limit. Here, for each integrator, the largest
//! Δt at which a model-A impact completes is measured against the wall stiffness a0 and
//! the impact speed v, every run beyond the limit must stop with the typed blow-up error
//! (`SimError::BlowUp`: "run blew up at step …") rather than return a number, and the limits
//! are compared with linear stability theory (`theory::stability`).
//!
//! **Simulated.** Model A (`scene::presets::model_a`): the triangular disk of R = 10 d0
//! (367 points), θ = π/72, on the potential wall V0 e^{−a0 y} (Eq 2.1), V0 = m c² a0 d0/2,
//! with the scene's default checks (a relative energy error above 10⁻² or a non-finite
//! state stops the run). Δt on a geometric grid in √(m/κ) (= Δt in R/c × R/d0) from 10⁻²
//! to 4; the limit of one (method, a0, v) is the largest grid step below the first step
//! that fails. Stability need not be monotone in Δt: a run that completes above a failing
//! step is counted (`stable_islands`) and reported.
//!
//! **Theory.** Where the wall is the stiffest part of the scene, a point pressed into it
//! meets a local stiffness a0² V0 e^{−a0 y}. Near its turning point that potential is of
//! the order of the point's share of the impact energy, ∝ m v², so the stiffest frequency is
//! ω_w ∝ a0 v and the limit is Δt_max = C / ω_w ∝ 1/(a0 v), with C the method's linear
//! bound on the harmonic oscillator (2 for velocity Verlet, 2√2 for RK4, 1.573 for
//! Forest–Ruth, 2.989 for PEFRL; computed from the steppers in `theory::stability`). Hence
//! (i) slope −1 of ln Δt_max against ln a0 and against ln v when the wall limits, and
//! (ii) method-to-method ratios of the limits equal to the ratios of C, with one ω_w.
//! At soft walls the springs limit instead (ω ≈ 2√(κ/m) for the lattice's highest mode)
//! and Δt_max stops depending on a0.
//!
//! **Fidelities.** quick: a0 R = 100, 1000, 3000 at v = 0.1c and a0 R = 3000 at 0.03c,
//! grid ratio 10^(1/20) (12 %), ≈ 20 s of CPU. full: a0 R = 100, 250, 1000, 3000 at v = 0.1c
//! and 0.03c, grid ratio 10^(1/40) (6 %).
//!
//! **Reference data:** `reference-data/stability_dt.json`.

use crate::harness::{
    Curve, FailureBound, Fidelity, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec,
    Series,
};
use crate::integrate::Method;
use crate::scene::presets;
use crate::theory::stability::linear_stability_limit;
use std::collections::BTreeMap;

/// Disk radius in lattice constants: Δt in √(m/κ) = Δt in R/c × R/d0.
const R_OVER_D0: f64 = 10.0;
/// Orientation of the disk (Fig 2.2's first orientation).
const THETA: f64 = std::f64::consts::PI / 72.0;
/// Smallest and largest step of the grid, √(m/κ).
const DT_RANGE: (f64, f64) = (1e-2, 4.0);
/// The message every typed blow-up starts with (`error::BlowUp`'s Display).
const BLOW_UP: &str = "run blew up at step";
/// The dissertation's steps in √(m/κ) for model A (Ch. 2.1.3), with the a0 d0 = 25 they
/// were used at (a0 R = 250 for our 10 d0 disk).
const DISSERTATION_STEPS: [(Method, f64); 2] = [(Method::Rk4, 1.6e-3), (Method::ForestRuth, 5e-3)];

/// The case.
pub struct Case;

struct Plan {
    /// (a0 R, v) pairs.
    scenes: Vec<(f64, f64)>,
    /// Grid points per decade.
    per_decade: u32,
}

fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => {
            Plan { scenes: vec![(100.0, 0.1), (1000.0, 0.1), (3000.0, 0.1), (3000.0, 0.03)], per_decade: 20 }
        }
        Fidelity::Full => Plan {
            scenes: [100.0, 250.0, 1000.0, 3000.0].iter().flat_map(|&a| [(a, 0.1), (a, 0.03)]).collect(),
            per_decade: 40,
        },
    }
}

/// The Δt grid, √(m/κ): 10^(k/per_decade) within `DT_RANGE`.
fn grid(per_decade: u32) -> Vec<f64> {
    let pd = f64::from(per_decade);
    let k0 = (DT_RANGE.0.log10() * pd).round() as i32;
    let k1 = (DT_RANGE.1.log10() * pd).floor() as i32;
    (k0..=k1).map(|k| 10f64.powf(f64::from(k) / pd)).collect()
}

fn label(m: Method, a0: f64, v: f64, dt: f64) -> String {
    format!("{}_a{a0}_v{v}_dt{dt:.5}", m.name())
}

/// The limit of one (method, a0, v) from its runs in increasing Δt: the largest step below
/// the first failure, the first failing step, and the number of completed runs above it.
#[derive(Clone, Copy, Debug)]
struct Limit {
    stable: f64,
    failed: f64,
    islands: usize,
}

fn limit(runs: &[&RunResult]) -> Option<Limit> {
    let first_fail = runs.iter().position(|r| r.result.is_err())?;
    if first_fail == 0 {
        return None;
    }
    let islands = runs[first_fail..].iter().filter(|r| r.result.is_ok()).count();
    Some(Limit { stable: runs[first_fail - 1].spec.coord("dt"), failed: runs[first_fail].spec.coord("dt"), islands })
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "stability_dt"
    }

    fn title(&self) -> &'static str {
        "Largest stable time step of each integrator against the wall stiffness"
    }

    fn claim(&self) -> &'static str {
        "Beyond its largest stable step every integrator stops with the typed blow-up error; where the wall limits, \
         the limit goes as 1/(a0 v) and the methods rank as their linear stability bounds."
    }

    fn failure_bound(&self, runs: usize) -> FailureBound {
        FailureBound::all(
            runs,
            "the study steps past each integrator's stable step on purpose: a blow-up there is a measurement",
        )
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let p = plan(cfg);
        let dts = grid(p.per_decade);
        let mut out = Vec::new();
        for m in Method::ALL {
            for &(a0, v) in &p.scenes {
                for &dt in &dts {
                    let scene = presets::model_a(v, THETA, a0, R_OVER_D0, m, dt / R_OVER_D0);
                    let coords = BTreeMap::from([
                        ("method".to_string(), Method::ALL.iter().position(|x| *x == m).unwrap_or(0) as f64),
                        ("a0R".to_string(), a0),
                        ("v".to_string(), v),
                        ("dt".to_string(), dt),
                    ]);
                    out.push(RunSpec { label: label(m, a0, v, dt), coords, job: Job::impact(scene) });
                }
            }
        }
        out
    }

    fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let p = plan(cfg);
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "wall stiffness a0 R (R = 10 d0)".into(),
                y_label: "largest stable Δt (√(m/κ))".into(),
                log_x: true,
                log_y: true,
                ..Default::default()
            },
            ..Default::default()
        };
        // Every failure must be the typed blow-up.
        let untyped: Vec<&RunResult> =
            runs.iter().filter(|r| r.result.as_ref().err().is_some_and(|e| !e.starts_with(BLOW_UP))).collect();
        out.values.insert("untyped_failures".into(), untyped.len() as f64);
        for r in untyped.iter().take(3) {
            out.notes.push(format!("untyped failure in {}: {}", r.spec.label, r.result.as_ref().err().unwrap()));
        }
        let mut limits: BTreeMap<(usize, u64, u64), Limit> = BTreeMap::new();
        let mut islands = 0;
        for (mi, m) in Method::ALL.iter().enumerate() {
            for &(a0, v) in &p.scenes {
                let mut sel: Vec<&RunResult> = runs
                    .iter()
                    .filter(|r| {
                        r.spec.coord("method") == mi as f64 && r.spec.coord("a0R") == a0 && r.spec.coord("v") == v
                    })
                    .collect();
                sel.sort_by(|a, b| a.spec.coord("dt").total_cmp(&b.spec.coord("dt")));
                match limit(&sel) {
                    Some(l) => {
                        islands += l.islands;
                        limits.insert((mi, a0.to_bits(), v.to_bits()), l);
                    }
                    None => out.notes.push(format!(
                        "{m} at a0 R = {a0}, v = {v}c: no limit inside the grid {:?} (stable everywhere, or unstable at its smallest step)",
                        DT_RANGE
                    )),
                }
            }
        }
        out.values.insert("stable_islands".into(), islands as f64);
        let get = |m: Method, a0: f64, v: f64| {
            let mi = Method::ALL.iter().position(|x| *x == m).unwrap_or(0);
            limits.get(&(mi, a0.to_bits(), v.to_bits())).map(|l| l.stable)
        };
        // Series: Δt_max against a0 R per method and speed.
        let speeds: Vec<f64> = {
            let mut s: Vec<f64> = p.scenes.iter().map(|s| s.1).collect();
            s.sort_by(f64::total_cmp);
            s.dedup();
            s
        };
        for m in Method::ALL {
            for &v in speeds.iter().rev() {
                let pts: Vec<(f64, f64)> = p
                    .scenes
                    .iter()
                    .filter(|s| s.1 == v)
                    .filter_map(|&(a0, _)| get(m, a0, v).map(|d| (a0, d)))
                    .collect();
                if pts.len() > 1 || v == 0.1 {
                    out.series.push(Series::from_samples(
                        format!("dt_max {} v={v}", m.name()),
                        "Δt_max (√(m/κ))",
                        &pts,
                    ));
                }
            }
        }
        // (i) slope in a0 between the two stiffest walls at 0.1c, per method; slope in v at the stiffest.
        let (a_hi, a_lo) = (3000.0, 1000.0);
        for m in Method::ALL {
            if let (Some(h), Some(l)) = (get(m, a_hi, 0.1), get(m, a_lo, 0.1)) {
                out.values.insert(format!("slope_a0_{}", m.name()), (h / l).ln() / (a_hi / a_lo).ln());
            }
            if let (Some(f), Some(s)) = (get(m, a_hi, 0.1), get(m, a_hi, 0.03)) {
                out.values.insert(format!("slope_v_{}", m.name()), (f / s).ln() / (0.1f64 / 0.03).ln());
            }
        }
        // (ii) ratios to velocity Verlet at the stiffest wall, against the linear bounds.
        let c_vv = linear_stability_limit(Method::VelocityVerlet);
        for m in [Method::Rk4, Method::ForestRuth, Method::Pefrl] {
            let c = linear_stability_limit(m);
            out.values.insert(format!("linear_ratio_{}_vv", m.name()), c / c_vv);
            if let (Some(x), Some(vv)) = (get(m, a_hi, 0.1), get(Method::VelocityVerlet, a_hi, 0.1)) {
                out.values.insert(format!("ratio_{}_vv", m.name()), x / vv);
                out.values.insert(format!("ratio_{}_vv_over_linear", m.name()), (x / vv) / (c / c_vv));
            }
        }
        // The dissertation's model-A steps against the limit at a0 R = 100 and 1000 (its
        // a0 d0 = 25 lies between: a0 R = 250 here).
        for (m, step) in DISSERTATION_STEPS {
            let lim = [100.0, 250.0, 1000.0].iter().filter_map(|&a| get(m, a, 0.1)).fold(f64::INFINITY, f64::min);
            if lim.is_finite() {
                out.values.insert(format!("dissertation_margin_{}", m.name()), lim / step);
            }
        }
        // Draw the 1/a0 line through velocity Verlet's stiffest point.
        if let Some(d) = get(Method::VelocityVerlet, a_hi, 0.1) {
            let xs = vec![300.0, 3000.0];
            out.curves.push(Curve::line(
                "∝ 1/a0 (wall-limited)",
                xs.clone(),
                xs.iter().map(|a| d * a_hi / a).collect(),
            ));
        }
        if limits.is_empty() {
            return Err(fail("no limit found for any method".into()));
        }
        out.notes.push(format!(
            "Linear bounds ω Δt on the harmonic oscillator (theory::stability): {}.",
            Method::ALL.iter().map(|&m| format!("{m} {:.4}", linear_stability_limit(m))).collect::<Vec<_>>().join(", ")
        ));
        for ((mi, a0, v), l) in &limits {
            out.notes.push(format!(
                "{} a0 R = {} v = {}c: stable at Δt = {:.4}, fails at {:.4} √(m/κ){}",
                Method::ALL[*mi],
                f64::from_bits(*a0),
                f64::from_bits(*v),
                l.stable,
                l.failed,
                if l.islands > 0 {
                    format!(" ({} completed runs above the first failure)", l.islands)
                } else {
                    String::new()
                }
            ));
        }
        Ok(out)
    }
}
