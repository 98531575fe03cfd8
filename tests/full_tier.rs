//! Every number and verdict REPORT.md prints at full fidelity, under test: each case of
//! `reproductions::FULL_TIER_COMMITTED` is re-reduced from the committed cache under
//! `results/` (read only: nothing is simulated or written), judged by
//! `harness::verdict::test_rule` at full fidelity (a declared deviation must still deviate,
//! an undeclared one fails; *inconclusive* is a result there), and its values (4 significant
//! figures, as the report prints them), standard errors (2), verdicts and fits are compared
//! with the committed snapshot `tests/snapshots/full_tier__full_<id>.snap`. A changed
//! reduction, fit, bootstrap or verdict therefore fails here, as does a committed REPORT.md
//! whose summary row no longer shows the case's verdict. A declared case whose cache is
//! incomplete fails, naming the runs to make (`restitution run <id> --full`).

use restitution::harness::reference::{self, ReferenceData};
use restitution::harness::stats::round_sig;
use restitution::harness::verdict::test_rule;
use restitution::harness::{execute_plan, run_namespace, Cache, Fidelity, Plan, RunConfig};
use restitution::reproductions::{self, FULL_TIER_COMMITTED};
use serde_json::{json, Map, Value};
use std::path::Path;

#[macro_use]
mod common;

cases!(
    fig2_02,
    fig2_03,
    fig2_04,
    fig2_05,
    fig2_06,
    fig2_07,
    fig2_08,
    fig2_09,
    fig2_10,
    fig3_02,
    fig4_03,
    fig4_05,
    fig4_06,
    fig4_07,
    fig5_02,
    fig5_04,
    fig5_05,
    fig5_06,
    fig5_07,
    fig6_01,
    fig6_02,
    fig6_03,
    ext3d_modes,
    ext3d_normal,
    ext3d_oblique,
    ext3d_experiment,
    sens_ch4,
    sens_ch5,
    size_ch4,
    stability_dt,
    wp_oblique,
    wp_resolution
);

#[test]
fn every_committed_case_is_tested() {
    let mut a: Vec<&str> = TESTED.to_vec();
    let mut b: Vec<&str> = FULL_TIER_COMMITTED.to_vec();
    a.sort();
    b.sort();
    assert_eq!(a, b, "tests/full_tier.rs's cases! list and reproductions::FULL_TIER_COMMITTED differ");
}

/// 4 significant figures (what the report prints), exact integers kept.
fn sig4(v: f64) -> f64 {
    if v.fract() == 0.0 && v.abs() < 1e9 {
        v
    } else {
        round_sig(v, 4)
    }
}

fn snapshot(r: &restitution::harness::CaseResult) -> Value {
    let mut entries = Map::new();
    for e in &r.entries {
        entries.insert(
            e.name.clone(),
            json!({
                "value": e.value.map(sig4),
                "se": e.se.map(|s| round_sig(s, 2)),
                "verdict": e.verdict,
                "declared": e.known_deviation.is_some(),
                "samples_to_resolve": e.samples_to_resolve.map(|n| round_sig(n, 2)),
            }),
        );
    }
    let fits: Map<String, Value> = r
        .fits
        .iter()
        .map(|(k, f)| (k.clone(), json!({ "value": sig4(f.value), "stderr": round_sig(f.stderr, 2) })))
        .collect();
    json!({
        "overall": r.overall(),
        "runs": r.total_runs,
        "failed": r.failures.len(),
        "entries": entries,
        "fits": fits,
    })
}

fn check(id: &str) {
    assert!(FULL_TIER_COMMITTED.contains(&id), "{id} is not declared in FULL_TIER_COMMITTED");
    let case = reproductions::find(id).unwrap();
    let refdata = ReferenceData::load(&reference::default_dir(), id).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("results");
    let cache = Cache::read_only(&root);
    let plan = Plan::of(case, &RunConfig::new(Fidelity::Full));
    let missing = cache.missing(&run_namespace(case), &plan.cfg, &plan.specs);
    assert!(
        missing.is_empty(),
        "{id}: {} of {} full-fidelity runs are not in the committed cache (make them with \
         `restitution run {id} --full` and commit results/): {}{}",
        missing.len(),
        plan.specs.len(),
        missing.iter().take(10).cloned().collect::<Vec<_>>().join(", "),
        if missing.len() > 10 { ", …" } else { "" }
    );
    let r = execute_plan(case, &refdata, &plan, &cache, &|_| {}).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{id} (full): {} runs, reduced in {:.1} s: {}", r.total_runs, r.elapsed_s, r.overall());
    let problems: Vec<String> = r.entries.iter().filter_map(|e| test_rule(e, Fidelity::Full).err()).collect();
    assert!(problems.is_empty(), "{id} at full fidelity:\n  {}", problems.join("\n  "));
    // The committed REPORT.md shows this verdict: a changed result needs a regenerated report.
    let report = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("REPORT.md")).unwrap();
    let row = report.lines().find(|l| l.starts_with(&format!("| [{id}](#{id}) |"))).unwrap_or_default();
    assert!(
        row.contains(&format!("| full | {} |", r.overall())),
        "REPORT.md's summary row for {id} does not show the full-tier verdict `{}` (regenerate it with \
         `restitution report --quick`): {row}",
        r.overall()
    );
    let mut settings = insta::Settings::clone_current();
    settings.set_description(format!("{id} at full fidelity: {} — {}", refdata.source, refdata.title));
    settings.set_info(&common::info(&refdata));
    settings.set_omit_expression(true);
    settings.bind(|| insta::assert_json_snapshot!(format!("full_{id}"), snapshot(&r)));
}
