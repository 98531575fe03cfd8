//! Every reproduction at quick fidelity (`reproductions/`, `reference-data/`), judged by
//! `harness::verdict::test_rule`: an entry without a declared deviation fails if it reads
//! *deviates*, and may read *inconclusive* (or *not-run*) only where it declares
//! `quick_inconclusive` with the reason; a declared deviation must still deviate (one that
//! turns inconclusive or reproduced fails until the declaration is changed). The harness's
//! `failed_runs` entry is judged the same way. Fitted parameters and entry values are
//! snapshotted (`tests/snapshots/`), rounded to what each band and se resolve; the reference
//! is in the snapshot header. The snapshot is a change detector; the verdict is the
//! scientific pass/fail. `tests/full_tier.rs` does the same at full fidelity from the
//! committed cache.
//!
//! The guard test fails when a reference JSON has no case, a case has no JSON, or a case
//! has no `case!` line here.

use restitution::harness::reference::{self, ReferenceData};
use restitution::harness::stats::{round_resolved, round_sig};
use restitution::harness::verdict::test_rule;
use restitution::harness::{execute, Cache, Fidelity, RunConfig, Verdict};
use restitution::reproductions;
use serde_json::{json, Map, Value};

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
    wp_model_a,
    wp_model_b,
    wp_oblique,
    wp_resolution
);

#[test]
fn every_case_has_reference_data_and_a_test() {
    let dir = reference::default_dir();
    let json_ids = reference::ids_in(&dir).unwrap();
    let mut case_ids: Vec<String> = reproductions::all().iter().map(|c| c.id().to_string()).collect();
    case_ids.sort();
    let mut dedup = case_ids.clone();
    dedup.dedup();
    assert_eq!(dedup, case_ids, "two cases share an id");
    for id in &json_ids {
        assert!(
            case_ids.contains(id),
            "reference-data/{id}.json has no case in reproductions/ (add it to reproductions::all)"
        );
    }
    for id in &case_ids {
        assert!(json_ids.contains(id), "case {id} has no reference-data/{id}.json");
        assert!(TESTED.contains(&id.as_str()), "case {id} has no `cases!` line in tests/reproductions.rs");
        ReferenceData::load(&dir, id).unwrap_or_else(|e| panic!("{e}"));
    }
    for id in TESTED {
        assert!(case_ids.iter().any(|c| c == id), "tests/reproductions.rs tests `{id}`, which is not a case");
    }
}

/// Snapshot value: fits and entry values, each rounded to what its band and se resolve
/// (`common::resolution`; a fit without a band entry to its stderr).
fn rounded(r: &restitution::harness::CaseResult) -> Value {
    let mut fits = Map::new();
    for (name, f) in &r.fits {
        let res = r
            .entries
            .iter()
            .find(|e| e.check == format!("band on `{name}`"))
            .and_then(common::resolution)
            .unwrap_or(f.stderr);
        fits.insert(name.clone(), json!({ "value": round_resolved(f.value, res), "stderr": round_sig(f.stderr, 1) }));
    }
    let mut entries = Map::new();
    for e in &r.entries {
        entries.insert(e.name.clone(), json!({ "value": common::rounded_value(e), "verdict": e.verdict }));
    }
    json!({ "fits": fits, "entries": entries })
}

fn check(id: &str) {
    let case = reproductions::find(id).unwrap();
    let refdata = ReferenceData::load(&reference::default_dir(), id).unwrap();
    let cfg = RunConfig::new(Fidelity::Quick);
    let r = execute(case, &refdata, &cfg, &Cache::none(), &|_| {}).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{id}: {} runs, {:.1} s run time, {:.1} s elapsed: {}", r.total_runs, r.wall_s, r.elapsed_s, r.overall());
    for (l, w) in &r.failures {
        eprintln!("failed run {l}: {w}");
    }
    let evaluated = r.entries.iter().filter(|e| e.verdict != Verdict::NotRun).count();
    let mut problems: Vec<String> = r.entries.iter().filter_map(|e| test_rule(e, Fidelity::Quick).err()).collect();
    if evaluated <= 1 {
        problems
            .push(format!("only {evaluated} entry is evaluated at quick fidelity: a case must evaluate its claims"));
    }
    assert!(problems.is_empty(), "{id} at quick fidelity:\n  {}", problems.join("\n  "));
    let mut settings = insta::Settings::clone_current();
    settings.set_description(format!("{id}: {} — {}", refdata.source, refdata.title));
    settings.set_info(&common::info(&refdata));
    settings.set_omit_expression(true);
    settings.bind(|| insta::assert_json_snapshot!(id, rounded(&r)));
}
