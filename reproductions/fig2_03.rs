//! # Fig. 2.3 — total wall force against deformation, model B (Ch. 2.2.1)
//!
//! **Claim.** In model B (1189 modes, T = 0) F_tot(h) shows a hysteresis loop at
//! v_i = 0.01c (compression and rebound are not symmetric); at v_i = 0.001c the loop almost
//! disappears, F_tot is almost a linear function of h, and the turning point (largest F_tot)
//! lies off the 2D Hertz curve Eq. 1.7 (the solid line).
//!
//! **Simulated.** `Job::ModalImpact` with `ModelB::n1189()` (ν = 1/3, a0 = 500/R,
//! V1 = M c² a0 R/2, Forest–Ruth Δt = 5·10⁻³ R/c) and `ImpactRun::at(v)`, v = 0.01c and
//! 0.001c, traces of ~1000 points (t, h, h_disk, F_tot). One more impact at 0.001c with
//! N = 437 (n ≤ 30) shows how much of the turning point's distance from Eq. 1.7 is mode
//! truncation (Ch. 2.1.2: corrections ∝ 1/√N).
//!
//! **Which deformation.** Eq. 1.7 is the approach of the centre to the contact plane for a
//! flat, rigid wall. The trace has two candidates (`modal::TracePoint`): h = R − y0, the
//! centre's approach to y = 0, which contains the soft wall's own penetration
//! (~ln(V1 a0/F)/a0 ≈ 0.03 R), and h_disk = R − (y0 − min_j y_j), the disk's own
//! compression, measured from its lowest boundary point. With a0 = 500/R the centre never
//! comes below R at these speeds (h < 0: −0.011 R at 0.01c, −0.035 R at 0.001c), so Eq. 1.7
//! cannot even be evaluated at h; h_disk is the quantity Eq. 1.7 describes, and the two
//! coincide in the mirror-image limit a0 → ∞ (Ch. 2.1.1). The figure is drawn and the
//! Hertz comparison made in h_disk, with h_disk(t = 0) subtracted: for Q = 0 it is the
//! quadrature's 1 − cos(π/2P) ≈ 3·10⁻⁵ R, not a deformation (2.5 % of the peak at 0.001c).
//! The loop area is taken in h: ∮ F_tot dh is the work the wall does on the centre of mass,
//! so by energy conservation it equals the energy left in the internal modes,
//! (1 − e²) M v²/2 (Eq. 2.3; checked below); the loop in h_disk is reported beside it.
//!
//! **Operational tests** (reference data, one entry each):
//! (a) `loop_area_rel_v0.01` = ∮F dh / ∫_load F dh (the loop's area over the work of
//!     compression) and `branch_separation_v0.01`, the largest gap in h_disk between the
//!     loading and unloading branches at equal F (5 … 98 % of F_max), over h_disk,max;
//!     `loop_energy_mismatch_v0.01` compares the loop with (1 − e²) M v²/2;
//! (b) `loop_ratio` (relative loop areas, 0.001c over 0.01c) and `branch_separation_v0.001`;
//! (c) on the loading branch at 0.001c (F > 1 % of F_max): `linear_rms_v0.001`, the rms
//!     residual over F_max of F = k h_disk (one parameter, through the origin), against
//!     `hertz_shape_rms_v0.001`, the same for F = s F_Eq1.7(h_disk) (one parameter);
//! (d) `turning_point_excess_v0.001` = F_max / F_Eq1.7(h_disk at F_max) − 1.
//!
//! **Fidelities.** quick: the dissertation's 1189 modes at both speeds, plus the N = 437
//! check, ≈ 12 s of CPU (1189 modes: 2 s at 0.01c, 8 s at 0.001c, most of it the slow
//! crossing of the wall's soft layer). full: the same, plus 0.001c at stiffer walls
//! a0 R = 1000 and 2000 (P ∝ √a0, Δt ∝ 1/√a0 as in `modal::cor_vs_a0`): at 0.001c the disk's
//! compression (≈ 10⁻³ R) is below the wall's decay length 1/a0 = 2·10⁻³ R, so the wall's
//! softness, not only the disk, may set the turning point; the excess is extrapolated
//! linearly in 1/(a0 R) (Ch. 2.1.2).
//!
//! **Measured** (full fidelity, 2026-12-13). At a0 = 500/R, as in the dissertation, every
//! claim holds: 1 − e² = 0.0164 at 0.01c (loop area = (1 − e²) M v²/2 to 5·10⁻⁸), branch
//! gap 7 % of h_disk,max; at 0.001c 1 − e² = 7·10⁻¹⁰, F = k h_disk within 0.2 % of F_max
//! while the best-scaled Eq. 1.7 misses by 2.2 %, and F_max exceeds Eq. 1.7 by 39 %
//! (47 % at N = 437). At 0.01c the turning point is on Eq. 1.7 (+0.9 %). But the 0.001c
//! picture is largely the wall's: at a0 R = 1000 and 2000 the excess falls to 22 % and 13 %
//! (line in 1/(a0 R) to a0 → ∞: 5 %), and the loop comes back (1 − e² = 10⁻⁵ and 10⁻³,
//! branch gap 1.4 % at 2000): the soft wall makes the slow impact adiabatic.
//!
//! **Reference data:** `reference-data/fig2_03.json`.

use crate::harness::{
    Curve, Fidelity, FitParam, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec,
};
use crate::modal::{ImpactRun, ModelB};
use crate::theory::hertz2d::force_eq1_7;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Trace points per impact.
const TRACE_POINTS: usize = 1000;
/// Force levels of the branch comparison, as fractions of F_max.
const LEVELS: (f64, f64, usize) = (0.05, 0.98, 200);
/// Loading-branch points used by the fits: F above this fraction of F_max.
const FIT_FLOOR: f64 = 0.01;

/// The case.
pub struct Case;

/// (label, speed v (c), modes N).
const RUNS: [(&str, f64, usize); 3] =
    [("v0.01_N1189", 0.01, 1189), ("v0.001_N1189", 0.001, 1189), ("v0.001_N437", 0.001, 437)];

/// Wall stiffnesses a0 (1/R) of the full-fidelity check of the turning point at 0.001c
/// (Ch. 2.1.2: finite-a0 corrections ∝ 1/(a0 R)).
const STIFFER_WALLS: [f64; 2] = [1000.0, 2000.0];

fn run(label: &str, v: f64, n: usize, model: ModelB) -> RunSpec {
    let coords = BTreeMap::from([("v".into(), v), ("N".into(), n as f64), ("a0".into(), model.a0)]);
    RunSpec {
        label: label.into(),
        coords,
        job: Job::ModalImpact { model, run: ImpactRun::at(v), trace_points: TRACE_POINTS },
    }
}

/// One impact's trace and what is measured on it.
struct Loop {
    v: f64,
    e: f64,
    h: Vec<f64>,
    hd: Vec<f64>,
    f: Vec<f64>,
    /// Index of F_max (the turning point).
    top: usize,
}

impl Loop {
    fn of(r: &RunResult) -> Option<Self> {
        let (h, hd, f) = (r.array("h")?, r.array("h_disk")?, r.array("f_tot")?);
        let hd0 = *hd.first()?;
        let top = f.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?.0;
        Some(Loop {
            v: r.spec.coord("v"),
            e: r.get("e")?,
            h: h.to_vec(),
            hd: hd.iter().map(|x| x - hd0).collect(),
            f: f.to_vec(),
            top,
        })
    }

    fn f_max(&self) -> f64 {
        self.f[self.top]
    }

    fn hd_max(&self) -> f64 {
        self.hd[self.top]
    }

    /// ∫ F dx over trace points a..=b (trapezoid).
    fn work(&self, x: &[f64], a: usize, b: usize) -> f64 {
        (a..b).map(|i| 0.5 * (self.f[i] + self.f[i + 1]) * (x[i + 1] - x[i])).sum()
    }

    /// Loop area over the compression work, in h (the centre of mass).
    fn loop_rel(&self) -> f64 {
        let n = self.f.len() - 1;
        self.work(&self.h, 0, n) / self.work(&self.h, 0, self.top)
    }

    /// Largest |h_disk,unload(F) − h_disk,load(F)| over the force levels, relative to h_disk,max.
    fn branch_separation(&self) -> f64 {
        // First crossing of `level` walking a branch from its low-force end.
        let cross = |idx: &mut dyn Iterator<Item = usize>, level: f64| -> Option<f64> {
            let mut prev: Option<usize> = None;
            for i in idx {
                if self.f[i] >= level {
                    return Some(match prev {
                        Some(p) => {
                            self.hd[p] + (level - self.f[p]) * (self.hd[i] - self.hd[p]) / (self.f[i] - self.f[p])
                        }
                        None => self.hd[i],
                    });
                }
                prev = Some(i);
            }
            None
        };
        let n = self.f.len();
        let (lo, hi, k) = LEVELS;
        (0..k)
            .filter_map(|j| {
                let level = self.f_max() * (lo + (hi - lo) * j as f64 / (k - 1) as f64);
                let load = cross(&mut (0..=self.top), level)?;
                let unload = cross(&mut (self.top..n).rev(), level)?;
                Some((unload - load).abs())
            })
            .fold(0.0, f64::max)
            / self.hd_max()
    }

    /// Loading-branch points (F > `FIT_FLOOR` F_max): (h_disk, F).
    fn loading(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        (0..=self.top).filter(|&i| self.f[i] > FIT_FLOOR * self.f_max()).map(|i| (self.hd[i], self.f[i]))
    }
}

/// Eq. 1.7 inverted, F(h) in M c²/R, in model B's units: E = ρc² = M c²/(πR²), R = 1.
fn hertz(h: f64, nu: f64) -> Option<f64> {
    force_eq1_7(h, 1.0 / PI, nu, 1.0).ok()
}

/// One-parameter least squares y = s g(x) (closed form s = Σ g y / Σ g²): (s, its standard
/// error from the residual scatter, rms residual).
fn scale_fit(points: &[(f64, f64)]) -> (f64, f64, f64) {
    let (sgy, sgg) = points.iter().fold((0.0, 0.0), |(a, b), (g, y)| (a + g * y, b + g * g));
    let s = sgy / sgg;
    let rss: f64 = points.iter().map(|(g, y)| (y - s * g).powi(2)).sum();
    let n = points.len() as f64;
    (s, (rss / (n - 1.0) / sgg).sqrt(), (rss / n).sqrt())
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "fig2_03"
    }

    fn title(&self) -> &'static str {
        "Total wall force against deformation, model B"
    }

    fn claim(&self) -> &'static str {
        "F_tot(h) of model B has a hysteresis loop at 0.01c; at 0.001c the loop almost disappears, F_tot is almost \
         linear in h and the turning point lies off the 2D Hertz curve (Eq. 1.7)."
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let mut runs: Vec<RunSpec> = RUNS
            .iter()
            .map(|&(label, v, n)| {
                let model = if n == 1189 { ModelB::n1189() } else { ModelB::n437() };
                run(label, v, n, model)
            })
            .collect();
        if cfg.fidelity == Fidelity::Full {
            for a0 in STIFFER_WALLS {
                let base = ModelB::n1189();
                let mut model = ModelB { a0, ..base.clone() };
                // As `modal::cor_vs_a0`: P grows like √a0, Δt shrinks like 1/√a0, V1 = M c² a0 R/2.
                model.n_points = model.default_points();
                model.dt = base.dt * (base.a0 / a0).sqrt();
                runs.push(run(&format!("v0.001_N1189_a0{a0}"), 0.001, 1189, model));
            }
        }
        runs
    }

    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let fail = |reason: String| HarnessError::Reduce { id: self.id().into(), reason };
        let nu = ModelB::n1189().nu;
        let loops: Vec<Loop> = runs
            .iter()
            .map(|r| Loop::of(r).ok_or_else(|| fail(format!("run {} has no trace", r.spec.label))))
            .collect::<Result<_, _>>()?;
        let (fast, slow, slow437) = (&loops[0], &loops[1], &loops[2]);
        let walls: Vec<(f64, &Loop)> = runs[3..].iter().map(|r| r.spec.coord("a0")).zip(&loops[3..]).collect();
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "disk compression h_disk / h_disk(F_max)".into(),
                y_label: "F_tot / F_max".into(),
                ..Default::default()
            },
            ..Default::default()
        };
        let mut values = BTreeMap::new();
        let mut put = |k: &str, v: f64| {
            values.insert(k.to_string(), v);
        };
        // (a), (b): the loop. ∮F dh = (1 − e²) M v²/2 with M = 1 (energy conservation, Eq. 2.3).
        for (tag, l) in [("v0.01", fast), ("v0.001", slow)] {
            let n = l.f.len() - 1;
            let area = l.work(&l.h, 0, n);
            let from_e = 0.5 * (1.0 - l.e * l.e) * l.v * l.v;
            put(&format!("loop_area_rel_{tag}"), l.loop_rel());
            put(&format!("loop_area_rel_h_disk_{tag}"), l.work(&l.hd, 0, n) / l.work(&l.hd, 0, l.top));
            put(&format!("loop_energy_mismatch_{tag}"), ((area - from_e) / from_e).abs());
            put(&format!("branch_separation_{tag}"), l.branch_separation());
            put(&format!("one_minus_e2_{tag}"), 1.0 - l.e * l.e);
            put(&format!("h_at_turning_point_{tag}"), l.h[l.top]);
            put(&format!("h_disk_max_{tag}"), l.hd_max());
            put(&format!("f_max_{tag}"), l.f_max());
        }
        put("loop_ratio", slow.loop_rel() / fast.loop_rel());
        // (d): the turning point against Eq. 1.7 at the same compression.
        let excess = |l: &Loop| hertz(l.hd_max(), nu).map(|fh| l.f_max() / fh - 1.0);
        for (tag, l) in [("v0.01", fast), ("v0.001", slow), ("v0.001_N437", slow437)] {
            match excess(l) {
                Some(x) => put(&format!("turning_point_excess_{tag}"), x),
                None => out.notes.push(format!("Eq. 1.7 has no force at h_disk = {:.3e} R ({tag})", l.hd_max())),
            }
        }
        // Two-point extrapolation of the excess in 1/√N (Ch. 2.1.2), a diagnostic.
        if let (Some(a), Some(b)) = (excess(slow), excess(slow437)) {
            let (xa, xb) = (1.0 / 1189f64.sqrt(), 1.0 / 437f64.sqrt());
            let x0 = a - (b - a) / (xb - xa) * xa;
            put("turning_point_excess_v0.001_N_inf", x0);
            out.notes.push(format!(
                "Turning point at 0.001c: F_max/F_Eq1.7 − 1 = {a:.3} (N = 1189), {b:.3} (N = 437); extrapolated \
                 linearly in 1/√N (two points) {x0:.3}: mode truncation explains part of the distance (its dependence \
                 on the wall stiffness a0 is measured at full fidelity)."
            ));
        }
        // Full fidelity: the same at stiffer walls, and a line in 1/(a0 R) through a0 = 500, 1000,
        // 2000 (Ch. 2.1.2), a diagnostic.
        if !walls.is_empty() {
            let mut xs = vec![1.0 / ModelB::n1189().a0];
            let mut ys = vec![excess(slow)];
            for (a0, l) in &walls {
                let x = excess(l);
                if let Some(x) = x {
                    put(&format!("turning_point_excess_v0.001_a0{a0}"), x);
                    put(&format!("h_disk_max_v0.001_a0{a0}"), l.hd_max());
                }
                let pts: Vec<(f64, f64)> = l.loading().collect();
                let hz: Vec<(f64, f64)> = pts.iter().filter_map(|&(x, y)| hertz(x, nu).map(|g| (g, y))).collect();
                let (lin, hzr) = (scale_fit(&pts).2 / l.f_max(), scale_fit(&hz).2 / l.f_max());
                put(&format!("linear_rms_v0.001_a0{a0}"), lin);
                put(&format!("hertz_shape_rms_v0.001_a0{a0}"), hzr);
                put(&format!("loop_area_rel_v0.001_a0{a0}"), l.loop_rel());
                out.notes.push(format!(
                    "0.001c at a0 R = {a0}: 1 − e² = {:.2e}, h_disk,max = {:.2e} R, F_max = {:.3e} M c²/R, loading branch \
                     rms from a line {:.2} %, from the best-scaled Eq. 1.7 {:.2} %, branch separation {:.1e}.",
                    1.0 - l.e * l.e,
                    l.hd_max(),
                    l.f_max(),
                    100.0 * lin,
                    100.0 * hzr,
                    l.branch_separation()
                ));
                xs.push(1.0 / a0);
                ys.push(x);
            }
            let ys: Option<Vec<f64>> = ys.into_iter().collect();
            if let Some(ys) = ys {
                if let Ok(f) = crate::fit::linear(&xs, &ys, None) {
                    let x0 = f.value("intercept").expect("intercept");
                    put("turning_point_excess_v0.001_a0_inf", x0);
                    out.notes.push(format!(
                        "Turning point at 0.001c against the wall stiffness: F_max/F_Eq1.7 − 1 = {} at a0 R = 500, \
                         1000, 2000; linear in 1/(a0 R), a0 → ∞ gives {x0:.3} ± {:.3}.",
                        ys.iter().map(|y| format!("{y:.3}")).collect::<Vec<_>>().join(", "),
                        f.stderr("intercept").unwrap_or(f64::NAN)
                    ));
                }
            }
        }
        // (c): linearity of the loading branch at 0.001c, a line through the origin against the
        // best-scaled Eq. 1.7 curve (one parameter each).
        let pts: Vec<(f64, f64)> = slow.loading().collect();
        let (k, k_se, lin_rms) = scale_fit(&pts);
        let hz_pts: Vec<(f64, f64)> = pts.iter().filter_map(|&(x, y)| hertz(x, nu).map(|g| (g, y))).collect();
        let (s, _, hz_rms) = scale_fit(&hz_pts);
        put("linear_rms_v0.001", lin_rms / slow.f_max());
        put("hertz_shape_rms_v0.001", hz_rms / slow.f_max());
        put("hertz_scale_v0.001", s);
        out.fits.insert("stiffness_v0.001".into(), FitParam { value: k, stderr: k_se });
        let pts_fast: Vec<(f64, f64)> = fast.loading().collect();
        put("linear_rms_v0.01", scale_fit(&pts_fast).2 / fast.f_max());
        out.notes.push(format!(
            "0.001c loading branch ({} points, F > {FIT_FLOOR} F_max): F = k h_disk with k = {k:.4} M c²/R² (rms {:.2} % \
             of F_max); best-scaled Eq. 1.7, s = {s:.3} (rms {:.2} %). Eq. 1.7's secant stiffness there is πE*/ln(4R/h) \
             ≈ {:.3}.",
            pts.len(),
            100.0 * lin_rms / slow.f_max(),
            100.0 * hz_rms / slow.f_max(),
            hertz(slow.hd_max(), nu).map_or(f64::NAN, |f| f / slow.hd_max())
        ));
        out.notes.push(format!(
            "Centre approach h = R − y0 at the turning point: {:.4} R (0.01c), {:.4} R (0.001c): negative, the soft wall \
             holds the centre above R, so Eq. 1.7 is compared in h_disk (module docs). Loop area in h: 1 − e² = {:.3e} \
             (0.01c), {:.1e} (0.001c) of M v²/2.",
            fast.h[fast.top],
            slow.h[slow.top],
            1.0 - fast.e * fast.e,
            1.0 - slow.e * slow.e
        ));
        // The plot: both loops in trace order, normalised by their own turning point, and Eq. 1.7
        // in the same units for each speed.
        for (name, l) in [("model B, v = 0.01c", fast), ("model B, v = 0.001c", slow)] {
            let (hm, fm) = (l.hd_max(), l.f_max());
            let x = l.hd.iter().map(|x| x / hm).collect();
            let y = l.f.iter().map(|f| f / fm).collect();
            out.curves.push(Curve::line(name, x, y));
            // Eq. 1.7 drawn past the turning point (to 1.5 h_disk,max), which keeps the turning
            // points clear of the legend in the upper right.
            let xs: Vec<f64> = (1..=75).map(|i| 1.5 * f64::from(i) / 75.0).collect();
            let (xh, yh): (Vec<f64>, Vec<f64>) =
                xs.iter().filter_map(|&x| hertz(x * hm, nu).map(|f| (x, f / fm))).unzip();
            out.curves.push(Curve::line(format!("Eq. 1.7, v = {}c", l.v), xh, yh));
        }
        out.values = values;
        Ok(out)
    }
}
