//! Splitting a tier's runs into shards (a cluster's job array) and folding the shards' stores
//! back together.
//!
//! **Partition.** [`work`] lists every run the cases plan at a configuration, once each (a run
//! a pool's cases share is one item), with its cost: the wall time the store at `costs` records
//! for it, else the case's own estimate (`Reproduction::full_cost_estimate_s` over its runs),
//! else the mean recorded cost of the case's other runs, else 1 s. [`partition`] deals the items
//! to `n` shards longest first, each to the shard with the least cost so far (ties to the lower
//! index; items of equal cost in (namespace, label) order): a pure function of the plans, `n`
//! and the recorded costs, so every task of a job array computes the same partition.
//!
//! **Merge.** [`merge`] folds the store files of shard directories into a store: a run it does
//! not hold (or holds under another key) is added; a run it holds under the same key must be
//! the same bit for bit, wall-clock fields excepted (`wall_s`, and observables or arrays whose
//! names end in `_s`), or the merge stops with an error naming the run. Merging twice changes
//! nothing.

use super::cache::{write_atomic, RunRecord};
use super::store::{self, StoreFile};
use super::{run_namespace, Cache, Fidelity, HarnessError, Reproduction, RunSpec};
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One run of a tier, with what it is expected to cost.
#[derive(Clone, Debug)]
pub struct Work {
    /// Cache namespace (`fig2_05`, `pool/ch4`).
    pub ns: String,
    /// The run.
    pub spec: RunSpec,
    /// Expected CPU seconds (one thread).
    pub cost_s: f64,
    /// Whether `cost_s` is a recorded wall time (else an estimate).
    pub measured: bool,
}

/// Every run of the plans `plans` (each case with its plan, as [`super::Plan::of`] builds it),
/// once each, with its cost from the store at `costs` (module docs).
pub fn work(plans: &[(&dyn Reproduction, &super::Plan)], costs: &Cache) -> Vec<Work> {
    use rayon::prelude::*;
    let mut seen = HashSet::new();
    let mut out = Vec::new();
    for (case, plan) in plans {
        let (cfg, ns) = (&plan.cfg, run_namespace(*case));
        // A run a pool's earlier case already listed is neither listed nor looked up again.
        let fresh: Vec<&RunSpec> = plan.specs.iter().filter(|s| seen.insert((ns.clone(), s.label.clone()))).collect();
        let recorded: Vec<Option<f64>> =
            fresh.par_iter().map(|s| costs.lookup(&ns, cfg, s).map(|r| r.wall_s)).collect();
        let known: Vec<f64> = recorded.iter().flatten().copied().collect();
        let estimate = (cfg.fidelity == Fidelity::Full)
            .then(|| case.full_cost_estimate_s())
            .flatten()
            .filter(|s| *s > 0.0 && !plan.specs.is_empty())
            .map(|s| s / plan.specs.len() as f64)
            .or_else(|| (!known.is_empty()).then(|| known.iter().sum::<f64>() / known.len() as f64))
            .unwrap_or(1.0);
        for (spec, rec) in fresh.into_iter().zip(recorded) {
            out.push(Work {
                ns: ns.clone(),
                cost_s: rec.unwrap_or(estimate),
                measured: rec.is_some(),
                spec: spec.clone(),
            });
        }
    }
    out
}

/// The items of `work` dealt to `n` shards (module docs): `n` lists of indices into `work`.
pub fn partition(work: &[Work], n: usize) -> Vec<Vec<usize>> {
    let n = n.max(1);
    let mut order: Vec<usize> = (0..work.len()).collect();
    order.sort_by(|&a, &b| {
        let (x, y) = (&work[a], &work[b]);
        y.cost_s.total_cmp(&x.cost_s).then_with(|| (&x.ns, &x.spec.label).cmp(&(&y.ns, &y.spec.label)))
    });
    let mut load = vec![0.0f64; n];
    let mut shards = vec![Vec::new(); n];
    for i in order {
        let k = (0..n).min_by(|&a, &b| load[a].total_cmp(&load[b]).then(a.cmp(&b))).expect("n ≥ 1");
        load[k] += work[i].cost_s;
        shards[k].push(i);
    }
    shards
}

/// The makespan of `work` on `cores` cores running one run each at a time: the largest load of
/// [`partition`] into `cores` shards, s (a prediction from the recorded run times).
pub fn makespan(work: &[Work], cores: usize) -> f64 {
    loads(work, &partition(work, cores)).into_iter().fold(0.0, f64::max)
}

/// The expected CPU seconds of each shard of `shards` over `work`.
pub fn loads(work: &[Work], shards: &[Vec<usize>]) -> Vec<f64> {
    shards.iter().map(|s| s.iter().map(|&i| work[i].cost_s).sum()).collect()
}

/// A parsed `--shard I/N` (1 ≤ I ≤ N).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ShardId {
    /// This shard, from 1.
    pub index: usize,
    /// Shards in all.
    pub count: usize,
}

impl std::str::FromStr for ShardId {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("`{s}` is not I/N with 1 ≤ I ≤ N ≤ 100000 (e.g. 3/16)");
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) =
            (i.trim().parse::<usize>().map_err(|_| bad())?, n.trim().parse::<usize>().map_err(|_| bad())?);
        if index == 0 || index > count || count > 100_000 {
            return Err(bad());
        }
        Ok(ShardId { index, count })
    }
}

/// Whether two records of one run agree, wall-clock fields excepted (module docs).
pub fn same_run(a: &RunRecord, b: &RunRecord) -> bool {
    let clean = |r: &RunRecord| {
        let mut r = r.clone();
        r.wall_s = 0.0;
        if let Some(o) = &mut r.observables {
            o.retain(|k, _| !k.ends_with("_s"));
        }
        r.arrays.retain(|k, _| !k.ends_with("_s"));
        serde_json::to_string(&r).expect("records serialise")
    };
    clean(a) == clean(b)
}

/// What [`merge`] did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Merged {
    /// Runs added to the store (new, or under a new key).
    pub added: usize,
    /// Runs the store already held, identical.
    pub identical: usize,
    /// Store files written.
    pub files: usize,
}

/// Folds the store files under each of `dirs` into the store at `into` (module docs).
///
/// # Errors
/// A run held under the same key with different bits (naming the file and the run), or an I/O
/// error.
pub fn merge(dirs: &[PathBuf], into: &Path) -> Result<Merged, HarnessError> {
    let mut out = Merged::default();
    // Target file -> its records, loaded once, then written once.
    let mut targets: BTreeMap<PathBuf, BTreeMap<(u64, String), Arc<RunRecord>>> = BTreeMap::new();
    let mut changed: HashSet<PathBuf> = HashSet::new();
    for dir in dirs {
        for file in store::files(dir) {
            let rel = file.strip_prefix(dir).expect("under dir").to_path_buf();
            let target = into.join(&rel);
            let held = targets.entry(target.clone()).or_insert_with(|| {
                std::fs::read(&target).map(|b| store::parse(&b).runs.into_iter().collect()).unwrap_or_default()
            });
            let bytes =
                std::fs::read(&file).map_err(|e| HarnessError::Io { path: file.clone(), reason: e.to_string() })?;
            let mut runs: Vec<Arc<RunRecord>> = store::parse(&bytes).runs.into_values().collect();
            runs.sort_by(|a, b| (a.seed, &a.label).cmp(&(b.seed, &b.label)));
            for rec in runs {
                let k = (rec.seed, rec.label.clone());
                match held.get(&k) {
                    Some(h) if h.key == rec.key => {
                        if !same_run(h, &rec) {
                            return Err(HarnessError::Io {
                                path: file.clone(),
                                reason: format!(
                                    "run `{}` (seed {}) differs from the one in {} under the same key: not merged",
                                    rec.label,
                                    rec.seed,
                                    target.display()
                                ),
                            });
                        }
                        out.identical += 1;
                    }
                    _ => {
                        held.insert(k, rec);
                        changed.insert(target.clone());
                        out.added += 1;
                    }
                }
            }
        }
    }
    for (target, runs) in targets {
        if !changed.contains(&target) {
            continue;
        }
        let text: String = runs.values().map(|r| store::line_of(r) + "\n").collect();
        write_atomic(&target, &text)?;
        StoreFile::at(&target).reload();
        out.files += 1;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(label: &str, cost: f64) -> Work {
        Work {
            ns: "c".into(),
            spec: RunSpec {
                label: label.into(),
                coords: Default::default(),
                job: crate::harness::Job::impact(crate::scene::presets::model_a(
                    0.1,
                    0.0,
                    500.0,
                    5.0,
                    crate::integrate::Method::ForestRuth,
                    2e-3,
                )),
            },
            cost_s: cost,
            measured: true,
        }
    }

    #[test]
    fn longest_first_balances_and_is_deterministic() {
        let work: Vec<Work> =
            [5.0, 4.0, 3.0, 3.0, 2.0, 2.0, 1.0].iter().enumerate().map(|(i, &c)| w(&format!("r{i}"), c)).collect();
        let p = partition(&work, 2);
        assert_eq!(loads(&work, &p), vec![10.0, 10.0]);
        assert_eq!(p, partition(&work, 2));
        let all: HashSet<usize> = p.iter().flatten().copied().collect();
        assert_eq!(all.len(), work.len(), "every run in exactly one shard");
        assert_eq!(partition(&work, 1)[0].len(), work.len());
    }

    #[test]
    fn shard_ids_parse() {
        assert_eq!("3/16".parse::<ShardId>(), Ok(ShardId { index: 3, count: 16 }));
        for bad in ["0/4", "5/4", "x/4", "4", "1/0"] {
            assert!(bad.parse::<ShardId>().is_err(), "{bad}");
        }
    }
}
