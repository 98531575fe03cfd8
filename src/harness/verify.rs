//! Checking the result cache against the current simulator: `restitution verify-cache`.
//!
//! A cached run is used when its key matches under the current simulator hash or under one of
//! [`super::EQUIVALENT_SIM_HASHES`], earlier simulators declared to give the same runs. This
//! module tests that declaration: it reruns a sample of a case's cached runs with the current
//! simulator and compares every observable and array with the cache, bit for bit (NaN equals
//! NaN), and the error text of runs that failed. Names ending in `_s` are wall-clock seconds
//! (`newton_s`, `damped_s`: the static solvers' timings), which no rerun reproduces; they are
//! left out of the comparison.

use super::{run_namespace, Arrays, Cache, Observables, Reproduction, RunConfig, RunSpec};
use rayon::prelude::*;

/// What [`verify_case`] found for one case at one configuration.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VerifyReport {
    /// Runs the case plans.
    pub planned: usize,
    /// Of those, runs found in the cache with a valid key.
    pub cached: usize,
    /// Runs rerun and compared.
    pub checked: usize,
    /// `(label, what differs)` for each rerun that did not reproduce the cache.
    pub mismatches: Vec<(String, String)>,
    /// CPU seconds spent rerunning.
    pub rerun_s: f64,
}

/// The first difference between two maps of numbers (bitwise; NaN equals NaN), if any.
fn differ<V>(
    what: &str,
    a: &std::collections::BTreeMap<String, V>,
    b: &std::collections::BTreeMap<String, V>,
    bits: impl Fn(&V) -> Vec<u64>,
) -> Option<String> {
    if a.len() != b.len() || a.keys().ne(b.keys()) {
        return Some(format!("{what}: different names"));
    }
    let canon = |v: u64| if f64::from_bits(v).is_nan() { u64::MAX } else { v };
    a.iter().zip(b).filter(|((k, _), _)| !k.ends_with("_s")).find_map(|((k, x), (_, y))| {
        let (x, y) = (bits(x), bits(y));
        (x.len() != y.len() || x.iter().zip(&y).any(|(p, q)| canon(*p) != canon(*q)))
            .then(|| format!("{what} `{k}` differs"))
    })
}

/// Which cached runs to rerun (positions in `indices`' first components): up to `per_case` of
/// those that ended in an error and up to `per_case` of the others, evenly spread over the
/// plan (deterministic).
fn choose(indices: &[(usize, bool)], per_case: usize) -> Vec<usize> {
    let mut out = Vec::new();
    for failed in [true, false] {
        let group: Vec<usize> = indices.iter().filter(|(_, f)| *f == failed).map(|(i, _)| *i).collect();
        let k = per_case.min(group.len());
        out.extend((0..k).map(|j| group[j * group.len() / k]));
    }
    out.sort_unstable();
    out
}

/// Reruns up to `per_case` failed and `per_case` completed cached runs of `case` at `cfg`
/// and compares them with the cache (see the module docs). Runs in parallel on the current
/// rayon pool; the cache is not written.
pub fn verify_case(case: &dyn Reproduction, cfg: &RunConfig, cache: &Cache, per_case: usize) -> VerifyReport {
    let ns = run_namespace(case);
    let specs: Vec<RunSpec> = case.runs(cfg);
    let found: Vec<(usize, super::RunRecord)> =
        specs.iter().enumerate().filter_map(|(i, s)| cache.lookup(&ns, cfg, s).map(|r| (i, r))).collect();
    let flags: Vec<(usize, bool)> = found.iter().enumerate().map(|(k, (_, r))| (k, r.error.is_some())).collect();
    let chosen = choose(&flags, per_case);
    let start = std::time::Instant::now();
    let mismatches: Vec<(String, String)> = chosen
        .par_iter()
        .filter_map(|&k| {
            let (i, rec) = &found[k];
            let spec = &specs[*i];
            let now: Result<(Observables, Arrays), String> = spec.job.run().map_err(|e| e.to_string());
            let diff = match (&now, &rec.observables, &rec.error) {
                (Ok((o, a)), Some(co), None) => {
                    differ("observable", o, co, |v: &f64| vec![v.to_bits()]).or_else(|| {
                        differ("array", a, &rec.arrays, |v: &Vec<f64>| v.iter().map(|x| x.to_bits()).collect())
                    })
                }
                (Err(e), _, Some(ce)) => (e != ce).then(|| format!("error now `{e}`, cached `{ce}`")),
                (Ok(_), _, Some(ce)) => Some(format!("completes now; cached error `{ce}`")),
                (Err(e), _, None) => Some(format!("fails now (`{e}`); cached as complete")),
                (Ok(_), None, None) => Some("cached record holds neither observables nor an error".into()),
            };
            diff.map(|d| (spec.label.clone(), d))
        })
        .collect();
    VerifyReport {
        planned: specs.len(),
        cached: found.len(),
        checked: chosen.len(),
        mismatches,
        rerun_s: start.elapsed().as_secs_f64(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn choose_spreads_and_takes_failures() {
        let flags: Vec<(usize, bool)> = (0..10).map(|i| (i, i == 7)).collect();
        assert_eq!(choose(&flags, 2), vec![0, 4, 7]);
        assert_eq!(choose(&flags, 0), Vec::<usize>::new());
        assert_eq!(choose(&flags[..1], 3), vec![0]);
    }

    #[test]
    fn differ_is_bitwise_with_nan_equal() {
        let a: Observables = [("e".to_string(), f64::NAN), ("b".to_string(), 0.5)].into();
        let mut b = a.clone();
        assert_eq!(differ("o", &a, &b, |v: &f64| vec![v.to_bits()]), None);
        b.insert("b".into(), 0.5 + f64::EPSILON);
        assert_eq!(differ("o", &a, &b, |v: &f64| vec![v.to_bits()]), Some("o `b` differs".into()));
        let mut c = a.clone();
        c.insert("newton_s".into(), 1.0);
        let mut d = c.clone();
        d.insert("newton_s".into(), 2.0);
        assert_eq!(differ("o", &c, &d, |v: &f64| vec![v.to_bits()]), None, "timings are not compared");
        b.remove("b");
        assert!(differ("o", &a, &b, |v: &f64| vec![v.to_bits()]).is_some());
    }
}
