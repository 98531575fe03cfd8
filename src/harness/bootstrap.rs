//! The standard error of a whole reduction, by a deterministic bootstrap over the case's
//! independent unit.
//!
//! A case's samples at different x are not independent of each other: the same lattice (or
//! orientation, or thermal seed) serves every angle of a sweep. So the unit that is resampled
//! is the *sample index* — the run coordinate the case names in
//! [`super::Reproduction::resample_unit`] — jointly across every x: replicate b draws, with
//! replacement, as many sample indices as there are, and every run at sample u is replaced by
//! the run at the same other coordinates and sample π(u). The case's own reduction then runs on
//! the replicate unchanged (labels, specs and order stay; only the results move), so a max, an
//! argmax, a fitted parameter, an rms of residuals or a spread gets its standard error from the
//! same code that computes it (Efron & Tibshirani, *An Introduction to the Bootstrap*, 1993,
//! ch. 6: the bootstrap estimate of standard error).
//!
//! The draws come from SplitMix64 (Steele, Lea & Flood, OOPSLA 2014) seeded with the case id
//! and the replicate number, so they are the same on every machine, for every thread count.

use super::{RunResult, RunSpec};
use std::collections::BTreeMap;

/// Bootstrap replicates per case: the se of a standard error estimated from B replicates is
/// ≈ se/√(2B), 5 % at 200.
pub const REPLICATES: usize = 200;

/// SplitMix64: a tiny, fixed, well-mixed generator (the draws must never change with a crate
/// version).
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// Seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in 0..n (n ≥ 1; Lemire's multiply-shift, bias < n/2⁶⁴).
    pub fn below(&mut self, n: usize) -> usize {
        ((u128::from(self.next_u64()) * n as u128) >> 64) as usize
    }
}

/// FNV-1a 64 of `text`: the case's bootstrap seed.
pub fn seed_of(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// What identifies a run apart from its unit: the coordinates other than `unit` and the label
/// with the unit's value taken out (its last occurrence, as `_s12`, `_th3` and `sample12` end a
/// label), so that two series that differ only by label prefix (`rough_…`, `smooth_…`) are
/// never mixed.
fn others(spec: &RunSpec, unit: &str, u: f64) -> (Vec<(String, u64)>, String) {
    let coords =
        spec.coords.iter().filter(|(k, _)| k.as_str() != unit).map(|(k, v)| (k.clone(), v.to_bits())).collect();
    let token = if u.fract() == 0.0 && u.abs() < 1e15 { format!("{}", u as i64) } else { format!("{u}") };
    let stem = match spec.label.rfind(&token) {
        Some(i) => format!("{}\u{0}{}", &spec.label[..i], &spec.label[i + token.len()..]),
        None => spec.label.clone(),
    };
    (coords, stem)
}

/// The runs of one case arranged for resampling over `unit`.
pub struct Resampler<'a> {
    runs: &'a [RunResult],
    /// The distinct values of `unit`, sorted.
    units: Vec<f64>,
    /// Per run: its unit's index in `units` (None: the run has no such coordinate and is never
    /// moved) and its group (the other coordinates).
    slot: Vec<Option<(usize, usize)>>,
    /// (group, unit index) → run index.
    at: BTreeMap<(usize, usize), usize>,
    /// Two runs with the same group and unit (the case's coordinates and labels do not tell its
    /// samples apart): nothing is resampled.
    ambiguous: Option<String>,
    /// Per unit index: the groups that have a run at it.
    groups_of: Vec<Vec<usize>>,
}

impl<'a> Resampler<'a> {
    /// Arranges `runs` by the coordinate `unit`.
    pub fn new(runs: &'a [RunResult], unit: &str) -> Self {
        let mut units: Vec<f64> =
            runs.iter().filter_map(|r| r.spec.coords.get(unit).copied()).filter(|u| u.is_finite()).collect();
        units.sort_by(f64::total_cmp);
        units.dedup();
        let mut groups: BTreeMap<(Vec<(String, u64)>, String), usize> = BTreeMap::new();
        let mut at = BTreeMap::new();
        let mut ambiguous = None;
        let slot = runs
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let u = r.spec.coords.get(unit).copied().filter(|u| u.is_finite())?;
                let ui = units.binary_search_by(|x| x.total_cmp(&u)).ok()?;
                let n = groups.len();
                let g = *groups.entry(others(&r.spec, unit, u)).or_insert(n);
                if let Some(j) = at.insert((g, ui), i) {
                    ambiguous.get_or_insert(format!("runs `{}` and `{}`", runs[j].spec.label, r.spec.label));
                }
                Some((g, ui))
            })
            .collect();
        let mut groups_of = vec![Vec::new(); units.len()];
        for &(g, u) in at.keys() {
            groups_of[u].push(g);
        }
        Self { runs, units, slot, at, ambiguous, groups_of }
    }

    /// How many independent units there are (0 when the runs are ambiguous, see
    /// [`Resampler::ambiguous`]).
    pub fn units(&self) -> usize {
        if self.ambiguous.is_some() {
            0
        } else {
            self.units.len()
        }
    }

    /// Two runs that share their group and unit, if any: the case's samples cannot be told
    /// apart and nothing is resampled.
    pub fn ambiguous(&self) -> Option<&str> {
        self.ambiguous.as_deref()
    }

    /// Replicate `b` of the bootstrap seeded with `seed`: the runs in their order, with every
    /// run at unit u carrying the result of the run at the same other coordinates and unit π(u)
    /// (π drawn with replacement). Where some group that has u lacks π(u) (a sample index used
    /// at some x only, a check run at one orientation), u is not moved in this replicate, in
    /// any group, so that runs compared at one unit stay paired.
    pub fn replicate(&self, seed: u64, b: usize) -> Vec<RunResult> {
        let mut buf = self.runs.to_vec();
        self.fill(seed, b, &mut buf);
        buf
    }

    /// [`Resampler::replicate`] into `buf`, a copy of the runs (from an earlier call or
    /// `runs.to_vec()`): only the results move, so the specs (scenes) are cloned once per
    /// buffer, not once per replicate.
    pub fn fill(&self, seed: u64, b: usize, buf: &mut [RunResult]) {
        let mut rng = SplitMix64::new(seed ^ (b as u64).wrapping_mul(0xD1B5_4A32_D192_ED03));
        let mut pi: Vec<usize> = (0..self.units.len()).map(|_| rng.below(self.units.len())).collect();
        // A unit is moved only where every group that has it also has its draw: runs that are
        // compared with each other at one unit (a step-convergence check beside the main sweep,
        // at one orientation only) then move together or not at all.
        for (u, p) in pi.iter_mut().enumerate() {
            if self.groups_of[u].iter().any(|&g| !self.at.contains_key(&(g, *p))) {
                *p = u;
            }
        }
        for (i, (out, slot)) in buf.iter_mut().zip(&self.slot).enumerate() {
            let j = slot.and_then(|(g, u)| self.at.get(&(g, pi[u])).copied()).unwrap_or(i);
            let source = &self.runs[j];
            out.result.clone_from(&source.result);
            out.arrays.clone_from(&source.arrays);
            out.wall_s = source.wall_s;
            out.cached = source.cached;
        }
    }

    /// The runs being resampled.
    pub fn runs(&self) -> &[RunResult] {
        self.runs
    }
}

/// Sample standard deviation of `v` (n − 1, [`super::Point::reduce`]); `None` below two values.
pub fn sd(v: &[f64]) -> Option<f64> {
    super::Point::reduce(0.0, v).and_then(|p| p.sd)
}

/// The central 95 % percentile interval [q(2.5 %), q(97.5 %)] of `v` (nearest-rank); `None`
/// if empty.
pub fn percentile_95(v: &[f64]) -> Option<[f64; 2]> {
    if v.is_empty() {
        return None;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let q = |p: f64| s[((p * s.len() as f64).ceil() as usize).clamp(1, s.len()) - 1];
    Some([q(0.025), q(0.975)])
}

/// √max(0, rms² − ⟨se²⟩): the rms of residuals (or a spread) with the part that the points'
/// own standard errors explain removed. With `rms` over n points and `se` their standard
/// errors, ⟨se²⟩ = Σ se²/n. A residual of pure noise reads 0.
pub fn noise_corrected(rms: f64, se: &[f64]) -> f64 {
    if se.is_empty() {
        return rms;
    }
    excess_variance(rms, se).max(0.0).sqrt()
}

/// rms² − ⟨se²⟩, the variance that the points' own standard errors do not explain; it may be
/// negative (a spread of pure noise), which [`noise_corrected`] floors at 0.
pub fn excess_variance(rms: f64, se: &[f64]) -> f64 {
    let mean_var = if se.is_empty() { 0.0 } else { se.iter().map(|s| s * s).sum::<f64>() / se.len() as f64 };
    rms * rms - mean_var
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::harness::{Job, RunSpec};

    fn run(x: f64, s: f64, e: f64) -> RunResult {
        RunResult {
            spec: RunSpec {
                label: format!("x{x}_s{s}"),
                coords: BTreeMap::from([("x".into(), x), ("sample".into(), s)]),
                job: Job::impact(crate::scene::presets::model_a(
                    0.1,
                    0.0,
                    25.0,
                    4.0,
                    crate::integrate::Method::VelocityVerlet,
                    1e-2,
                )),
            }
            .into(),
            result: Ok(BTreeMap::from([("e".into(), e)]).into()),
            arrays: Default::default(),
            wall_s: 0.0,
            cached: false,
        }
    }

    #[test]
    fn replicates_move_samples_jointly_across_x_and_are_deterministic() {
        let runs: Vec<RunResult> =
            (0..2).flat_map(|x| (0..5).map(move |s| run(x as f64, s as f64, 10.0 * x as f64 + s as f64))).collect();
        let rs = Resampler::new(&runs, "sample");
        assert_eq!(rs.units(), 5);
        let a = rs.replicate(7, 3);
        assert_eq!(a, rs.replicate(7, 3));
        for (i, r) in a.iter().enumerate() {
            assert_eq!(r.spec, runs[i].spec);
            // The same drawn sample at x = 0 and x = 1: e(x=1) − e(x=0) = 10 for each position.
            if i < 5 {
                assert_eq!(a[i + 5].get("e").unwrap() - r.get("e").unwrap(), 10.0);
            }
        }
        assert!((0..20).any(|b| rs.replicate(7, b) != runs));
    }

    #[test]
    fn a_unit_that_some_group_lacks_stays_paired() {
        // x = 0 at samples 0..5, x = 1 (a check) at sample 0 only: sample 0's runs move together.
        let mut runs: Vec<RunResult> = (0..5).map(|s| run(0.0, s as f64, s as f64)).collect();
        runs.push(run(1.0, 0.0, 100.0));
        let rs = Resampler::new(&runs, "sample");
        for b in 0..50 {
            let r = rs.replicate(3, b);
            assert_eq!(r[5].get("e").unwrap() - r[0].get("e").unwrap(), 100.0, "replicate {b}");
        }
    }

    #[test]
    fn splitmix_is_uniform_enough() {
        let mut r = SplitMix64::new(1);
        let mut c = [0usize; 4];
        for _ in 0..40_000 {
            c[r.below(4)] += 1;
        }
        assert!(c.iter().all(|&k| (9_500..10_500).contains(&k)), "{c:?}");
    }

    #[test]
    fn intervals_and_noise_correction() {
        let v: Vec<f64> = (1..=200).map(f64::from).collect();
        assert_eq!(percentile_95(&v), Some([5.0, 195.0]));
        assert_eq!(noise_corrected(0.1, &[0.1, 0.1]), 0.0);
        assert!((noise_corrected(0.5, &[0.3, 0.3]) - 0.4).abs() < 1e-12);
        assert_eq!(sd(&[1.0]), None);
    }
}
