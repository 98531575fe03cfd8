//! Run pools: cases that plot the same simulations (Figs 4.5–4.7) share their runs, on disk
//! and within one process.

use restitution::harness::{
    cached_costs, execute, same_at_both_fidelities, Cache, Fidelity, HarnessError, Job, Outcome, Plan, ReferenceData,
    Reproduction, RunConfig, RunResult, RunSpec,
};
use restitution::integrate::Method;
use restitution::scene::presets::model_a;
use std::collections::BTreeMap;
use std::path::Path;

struct Pooled(&'static str);

impl Reproduction for Pooled {
    fn id(&self) -> &'static str {
        self.0
    }
    fn title(&self) -> &'static str {
        "pool test"
    }
    fn claim(&self) -> &'static str {
        "two cases, one set of runs"
    }
    fn runs(&self, _cfg: &RunConfig) -> Vec<RunSpec> {
        // A 5 d0 disk (91 points): a few milliseconds per impact.
        [0.05, 0.1]
            .iter()
            .map(|&v| RunSpec {
                label: format!("v{v}"),
                coords: BTreeMap::from([("v".to_string(), v)]),
                job: Job::impact(model_a(v, 0.0, 500.0, 5.0, Method::ForestRuth, 2e-3)),
            })
            .collect()
    }
    fn reduce(&self, _cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        let mut out = Outcome::default();
        for r in runs {
            let e = r.result.as_ref().map_err(|e| HarnessError::Reduce { id: self.0.into(), reason: e.clone() })?["e"];
            out.values.insert(r.spec.label.clone(), e);
        }
        Ok(out)
    }
    fn pool(&self) -> Option<&'static str> {
        Some("pool_test")
    }
}

/// A case whose full tier has more runs than its quick tier.
struct ByFidelity;

impl Reproduction for ByFidelity {
    fn id(&self) -> &'static str {
        "fig9_04"
    }
    fn title(&self) -> &'static str {
        "fidelity test"
    }
    fn claim(&self) -> &'static str {
        "more runs at full"
    }
    fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
        let n = if cfg.fidelity == Fidelity::Full { 2 } else { 1 };
        Pooled("fig9_04").runs(cfg).into_iter().take(n).collect()
    }
    fn reduce(&self, _cfg: &RunConfig, _runs: &[RunResult]) -> Result<Outcome, HarnessError> {
        Ok(Outcome::default())
    }
}

fn reference(id: &str) -> ReferenceData {
    let text = format!(
        r#"{{"id": "{id}", "title": "pool test", "source": "none", "entries": {{"e": {{
            "quantity": "v0.1", "value": 0.9, "band": [0.0, 2.0], "why": "any bounce",
            "source": {{"chapter": "none", "locator": "none", "quote": "none"}} }} }} }}"#
    );
    ReferenceData::parse(Path::new(&format!("{id}.json")), &text).expect("a valid reference")
}

/// An empty cache in a fresh temporary directory named after `what`, and the quick configuration.
fn fresh(what: &str) -> (std::path::PathBuf, Cache, RunConfig) {
    let dir = std::env::temp_dir().join(format!("restitution-{what}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    (dir.clone(), Cache::at(&dir), RunConfig::new(Fidelity::Quick))
}

#[test]
fn two_cases_of_one_pool_compute_each_run_once_and_store_it_under_the_pool() {
    let (dir, cache, cfg) = fresh("pool");
    let a = execute(&Pooled("fig9_01"), &reference("fig9_01"), &cfg, &cache, &|_| {}).unwrap();
    let b = execute(&Pooled("fig9_02"), &reference("fig9_02"), &cfg, &cache, &|_| {}).unwrap();
    assert_eq!(a.cached_runs, 0, "the first case computes");
    assert_eq!(b.cached_runs, 2, "the second is handed the first one's runs");
    assert_eq!(a.outcome.values, b.outcome.values);
    assert!(dir.join("pool/pool_test/quick.jsonl").is_file(), "stored under the pool");
    assert!(!dir.join("fig9_01").exists(), "not under the case id");
    // A fresh process (no memo) finds them on disk: simulate with a cache at the same root
    // read through the non-shared path.
    let spec = Pooled("fig9_03").runs(&cfg).remove(0);
    assert!(cache.lookup("pool/pool_test", &cfg, &spec).is_some());
    // The budget counts the pool's runs once, for the first case that uses them.
    let (p1, p2) = (Plan::of(&Pooled("fig9_01"), &cfg), Plan::of(&Pooled("fig9_02"), &cfg));
    let costs = cached_costs(&[(&Pooled("fig9_01"), &p1), (&Pooled("fig9_02"), &p2)], &cache);
    assert!(costs[0].seconds > 0.0 && costs[0].missing == 0 && costs[0].runs == 2, "{costs:?}");
    assert_eq!(costs[1].seconds, 0.0, "already counted: {costs:?}");
    let pf = Plan::of(&Pooled("fig9_01"), &RunConfig::new(Fidelity::Full));
    let full = cached_costs(&[(&Pooled("fig9_01"), &pf)], &cache);
    assert_eq!((full[0].missing, full[0].seconds), (2, 0.0), "nothing cached at full: {full:?}");
    assert!(same_at_both_fidelities(&Pooled("fig9_01"), 1), "its runs ignore the fidelity");
    assert!(!same_at_both_fidelities(&ByFidelity, 1), "its full tier has one run more");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_edited_stored_run_is_detected_and_computed_again() {
    use restitution::harness::store;
    let (dir, cache, cfg) = fresh("edit");
    // Not pooled: the runs go to `<id>/quick.jsonl` and are looked up from the store.
    struct Own;
    impl Reproduction for Own {
        fn id(&self) -> &'static str {
            "fig9_05"
        }
        fn title(&self) -> &'static str {
            "edit test"
        }
        fn claim(&self) -> &'static str {
            "an edited line is not used"
        }
        fn runs(&self, cfg: &RunConfig) -> Vec<RunSpec> {
            Pooled("fig9_05").runs(cfg)
        }
        fn reduce(&self, cfg: &RunConfig, runs: &[RunResult]) -> Result<Outcome, HarnessError> {
            Pooled("fig9_05").reduce(cfg, runs)
        }
    }
    let first = execute(&Own, &reference("fig9_05"), &cfg, &cache, &|_| {}).unwrap();
    assert_eq!(first.cached_runs, 0);
    let path = dir.join("fig9_05/quick.jsonl");
    let text = std::fs::read_to_string(&path).unwrap();
    let e = first.outcome.values["v0.1"];
    let edited = text.replace(&format!("\"e\":{e}"), "\"e\":99.0");
    assert_ne!(edited, text, "the value is in the line");
    std::fs::write(&path, &edited).unwrap();
    store::StoreFile::at(&path).reload();
    let second = execute(&Own, &reference("fig9_05"), &cfg, &cache, &|_| {}).unwrap();
    assert_eq!(second.cached_runs, 1, "the edited run is computed again, the other is taken");
    assert_eq!(second.outcome.values["v0.1"], e, "and its value is the computed one, not the edit");
    let loaded = store::parse(&std::fs::read(&path).unwrap());
    assert_eq!(loaded.damaged.len(), 1, "the edited line is still there, flagged, until compaction");
    assert!(loaded.damaged[0].2.contains("checksum"), "{:?}", loaded.damaged);
    let _ = std::fs::remove_dir_all(&dir);
}
