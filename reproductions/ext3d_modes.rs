//! # Three dimensions — free vibration modes of lattice spheres
//!
//! **Claim.** Model B (Ch. 2.1.2) treats the disk as the elastic continuum whose free modes the
//! lattice approaches at long wavelengths; in 3D the continuum is Lamb's free sphere. The
//! lowest free modes of a lattice sphere should approach the continuum sphere's, with the
//! lattice's own elastic constants, as a/R → 0: for the FCC sphere the sphere with the
//! crystal's cubic constants (whose anisotropy, Zener ratio 2, splits Lamb's (2l + 1)-fold
//! multiplets), for the random sphere Lamb's isotropic sphere at the network's measured ν
//! and c_s.
//!
//! **Simulated.** Dense eigenvalues of each free lattice's stiffness matrix
//! ([`crate::statics::modes::lattice_modes`], spring constant 1, point mass 1, R = 1; ω R/c_s
//! with c_s the Hill average for FCC and √(μ/ρ) from three random bars at the sphere's point
//! density for the random sphere). The FCC continuum is the Rayleigh–Ritz cubic sphere
//! ([`crate::theory::rus`], degree 10) at the radius of the lattice's volume; Lamb's sphere
//! is [`crate::theory::lamb`]. The same computation is `restitution lattice-modes`.
//!
//! **Fidelities.** quick: FCC R/a = 3, 4; random sphere n = 800 (seed 1). Full: FCC R/a =
//! 3, 4, 5, 6 (dense: 459 … 3 589 points) and 8, 10, 12, 16 (sparse shift-invert, up to
//! 68 569 points, [`crate::statics::modes::SPARSE_MAX_DOF`]); random spheres n = 800, seeds
//! 1–3 (the bars of 4n points each cost a static solve). The resample unit is the random
//! sphere's `seed`.
//!
//! **Slivers** (measured 2026-12-25, `restitution lattice-modes --lattice random_sphere --n 800
//! --count 10 --json [--sliver-bonds 0.1]` and `cargo run --release --example
//! random_sphere_modes -- 1500 6000 1 [10]`). Delaunay leaves flat tetrahedra (cell quality
//! 6√2 V/ℓ³ < 0.1, `lattice::SliverCensus`): 180 of the 1 500-point sphere's 7 690 cells (134
//! inside, 46 on the surface; lowest 0.010), and 6.1–6.7 % of each 6 000-point bar's 33 300
//! (half of them on its flat faces). Bonding them (`lattice::bond_slivers`: each sliver's
//! corner to the apex across each shared face, 182 bonds in the sphere, 2 548–2 699 per bar)
//! raises the bars' E by 22 % (18.98 → 23.18; ν 0.217 unchanged) but the sphere's 30 lowest
//! frequencies by only 1.0–1.5 % (n = 800: E 15.60 → 19.21, the lowest ω by 1.6 %): the
//! slivers soften the bars, whose faces carry most of them, and hardly the sphere, whose
//! surface caps are dropped. No sliver-localised mode appears among the 30 lowest (they come
//! in Lamb's multiplet order either way). With both treated, ω R/c_s falls by 8–9 %, so the
//! slivers do not explain the third by which the random sphere lies below Lamb (entry
//! `random_lowest_ratio`); the Delaunay bonds alone stay the default of every case.
//!
//! **Reference data:** `reference-data/ext3d_modes.json`.

use crate::fit::linear;
use crate::harness::{Fidelity, HarnessError, Job, Outcome, PlotSpec, Reproduction, RunConfig, RunResult, RunSpec};
use crate::statics::modes::ModesLattice;
use std::collections::BTreeMap;

/// Non-rigid modes computed per lattice.
const COUNT: usize = 20;
/// The modes of the lowest multiplet compared (Lamb's l = 2, split by the cubic anisotropy).
const LOWEST: usize = 5;

/// The case.
pub struct Case;

struct Plan {
    fcc: Vec<f64>,
    random_n: usize,
    seeds: u64,
}

fn plan(cfg: &RunConfig) -> Plan {
    match cfg.fidelity {
        Fidelity::Quick => Plan { fcc: vec![3.0, 4.0], random_n: 800, seeds: cfg.samples_or(1) as u64 },
        Fidelity::Full => Plan {
            fcc: vec![3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 16.0],
            random_n: 800,
            seeds: cfg.samples_or(3) as u64,
        },
    }
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

/// Multiplicity of the lowest group of `w[..n]`: the position of the largest gap.
fn lowest_group(w: &[f64], n: usize) -> Option<usize> {
    (n <= w.len() && n >= 2)
        .then(|| (1..n).max_by(|&i, &j| (w[i] - w[i - 1]).total_cmp(&(w[j] - w[j - 1]))).expect("n >= 2"))
}

impl Reproduction for Case {
    fn id(&self) -> &'static str {
        "ext3d_modes"
    }

    fn title(&self) -> &'static str {
        "Free vibration modes of 3D lattice spheres against the continuum sphere (Lamb; cubic Rayleigh–Ritz)"
    }

    fn claim(&self) -> &'static str {
        "The lowest free modes of a lattice sphere approach the continuum sphere's with the lattice's own elastic constants as a/R → 0 (FCC: the cubic sphere; random: Lamb's at the measured ν, c_s)."
    }

    fn resample_unit(&self) -> Option<&'static str> {
        Some("seed")
    }

    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let p = plan(cfg);
        let mut runs = Vec::new();
        for &r in &p.fcc {
            runs.push(RunSpec {
                label: format!("fcc_Ra{r}"),
                coords: BTreeMap::from([("R_over_a".into(), r), ("seed".into(), 0.0)]),
                job: Job::LatticeModes { lattice: ModesLattice::FccSphere { radius_over_a: r }, count: COUNT },
            });
        }
        for s in 1..=p.seeds {
            let seed = cfg.seed.wrapping_add(s - 1);
            runs.push(RunSpec {
                label: format!("random_n{}_s{seed}", p.random_n),
                coords: BTreeMap::from([("n".into(), p.random_n as f64), ("seed".into(), seed as f64)]),
                job: Job::LatticeModes {
                    lattice: ModesLattice::RandomSphere { n: p.random_n, seed, sliver_bonds: None },
                    count: COUNT,
                },
            });
        }
        runs
    }

    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let mut out = Outcome {
            plot: PlotSpec {
                x_label: "mode rank".into(),
                y_label: "ω R / c_s (lattice: dots; continuum: lines)".into(),
                ..Default::default()
            },
            ..Default::default()
        };
        let zero = runs.iter().filter_map(|r| r.get("zero_modes")).fold(6.0, f64::max);
        out.values.insert("extra_zero_modes".into(), zero - 6.0);
        // FCC: the lowest multiplet's ratio per size, and its linear extrapolation in a/R.
        let (mut inv, mut ratio) = (Vec::new(), Vec::new());
        let mut largest: Option<(f64, &RunResult)> = None;
        for r in runs.iter().filter(|r| r.spec.label.starts_with("fcc_")) {
            let (Some(w), Some(c)) = (r.array("omega"), r.array("continuum")) else { continue };
            if w.len() < LOWEST || c.len() < LOWEST {
                continue;
            }
            let ra = r.spec.coord("R_over_a");
            let q = mean(&w[..LOWEST]) / mean(&c[..LOWEST]);
            out.values.insert(format!("fcc_ratio_Ra{ra}"), q);
            inv.push(1.0 / ra);
            ratio.push(q);
            if largest.is_none_or(|(x, _)| ra > x) {
                largest = Some((ra, r));
            }
            let ranks: Vec<f64> = (1..=w.len()).map(|k| k as f64).collect();
            out.curves.push(crate::harness::Curve::dots(format!("FCC R/a = {ra}"), ranks.clone(), w.to_vec()));
            out.curves.push(crate::harness::Curve::line(format!("cubic sphere (R/a = {ra})"), ranks, c.to_vec()));
        }
        if inv.len() >= 2 {
            // Least squares ratio = q0 + q1·(a/R) (closed form; exact through two sizes).
            let (mx, my) = (mean(&inv), mean(&ratio));
            let sxx: f64 = inv.iter().map(|x| (x - mx).powi(2)).sum();
            let sxy: f64 = inv.iter().zip(&ratio).map(|(x, y)| (x - mx) * (y - my)).sum();
            let q1 = sxy / sxx;
            let q0 = my - q1 * mx;
            out.values.insert("fcc_ratio_extrapolated".into(), q0);
            out.values.insert("fcc_ratio_slope".into(), q1);
            let se = linear(&inv, &ratio, None).ok().map(|f| f.params[0].stderr);
            out.notes.push(format!(
                "FCC lowest multiplet, lattice/continuum = {q0:.4} + {q1:.4}·(a/R) over R/a = {:?}{}",
                inv.iter().map(|x| 1.0 / x).collect::<Vec<_>>(),
                se.map_or(" (two sizes: exact)".to_string(), |s| format!(" (intercept's fit se {s:.4})"))
            ));
        }
        if let Some((ra, r)) = largest {
            let (w, c) = (r.array("omega").unwrap_or(&[]), r.array("continuum").unwrap_or(&[]));
            if let (Some(gl), Some(gc)) = (lowest_group(w, LOWEST), lowest_group(c, LOWEST)) {
                out.values.insert("fcc_split_order".into(), f64::from(u8::from(gl == gc)));
                out.notes.push(format!(
                    "R/a = {ra}: the lowest group of the split l = 2 multiplet holds {gl} lattice modes and {gc} \
                     continuum modes (lattice {:.4?}, continuum {:.4?})",
                    &w[..LOWEST],
                    &c[..LOWEST]
                ));
            }
        }
        // Random spheres: the same ratio against Lamb, per seed.
        let mut per_seed = Vec::new();
        for r in runs.iter().filter(|r| r.spec.label.starts_with("random_")) {
            let (Some(w), Some(c)) = (r.array("omega"), r.array("continuum")) else { continue };
            if w.len() >= LOWEST && c.len() >= LOWEST {
                per_seed.push(mean(&w[..LOWEST]) / mean(&c[..LOWEST]));
            }
            for k in ["nu", "E", "c_s"] {
                if let Some(v) = r.get(k) {
                    out.notes.push(format!("random sphere seed {}: {k} = {v:.4}", r.spec.coord("seed")));
                }
            }
        }
        if !per_seed.is_empty() {
            out.values.insert("random_lowest_ratio".into(), mean(&per_seed));
        }
        let failed = runs.iter().filter(|r| r.result.is_err()).count();
        if failed > 0 {
            out.notes.push(format!("{failed} of {} runs failed; see the failures list", runs.len()));
        }
        Ok(out)
    }
}
