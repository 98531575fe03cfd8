//! Every reproduction at quick fidelity (`reproductions/`, `reference-data/`): each band and
//! predicate of its reference data must hold, except documented known deviations, which
//! must still deviate (if one starts to reproduce, remove its `known_deviation`), and
//! quantities the case declares pending (a missing dependency), which are reported.
//! Fitted parameters and entry values are snapshotted (`tests/snapshots/`), rounded to what
//! each band resolves; the reference is in the snapshot header. The snapshot is a change
//! detector; the band check is the scientific pass/fail.
//!
//! The guard test fails when a reference JSON has no case, a case has no JSON, or a case
//! has no `case!` line here.

use restitution::harness::reference::{self, ReferenceData};
use restitution::harness::stats::{round_resolved, round_sig};
use restitution::harness::{execute, Cache, Fidelity, RunConfig, Verdict};
use restitution::reproductions;
use serde_json::{json, Map, Value};

/// Declares one test per case and the list the guard test checks.
macro_rules! cases {
    ($($id:ident),* $(,)?) => {
        const TESTED: &[&str] = &[$(stringify!($id)),*];
        $(#[test] fn $id() { check(stringify!($id)); })*
    };
}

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

/// Snapshot value: fits and entry values, rounded to a tenth of the band (or of a one-sided
/// bound; or the fit's standard error where no band names the fit).
fn rounded(r: &restitution::harness::CaseResult) -> Value {
    let band_res = |b: [Option<f64>; 2]| match b {
        [Some(lo), Some(hi)] if hi > lo => Some((hi - lo) / 10.0),
        _ => None,
    };
    let mut fits = Map::new();
    for (name, f) in &r.fits {
        let res = r
            .entries
            .iter()
            .find(|e| e.check == format!("band on `{name}`"))
            .and_then(|e| band_res(e.band))
            .unwrap_or(f.stderr);
        fits.insert(name.clone(), json!({ "value": round_resolved(f.value, res), "stderr": round_sig(f.stderr, 1) }));
    }
    let mut entries = Map::new();
    for e in &r.entries {
        let value = e.value.map(|v| match (band_res(e.band), e.band) {
            (Some(res), _) => round_resolved(v, res),
            // A zero-width band (an exact count) is compared exactly.
            (None, [Some(lo), Some(hi)]) if lo == hi => v,
            // A one-sided bound (`all_below(1e-6)`): a tenth of the bound, so that round-off-level
            // values (a Newton–damped difference of 1e-10) do not enter the snapshot.
            (None, [None, Some(b)] | [Some(b), None]) if b != 0.0 => round_resolved(v, b.abs() / 10.0),
            (None, _) => round_sig(v, 3),
        });
        entries.insert(e.name.clone(), json!({ "value": value, "verdict": e.verdict }));
    }
    json!({ "fits": fits, "entries": entries })
}

fn check(id: &str) {
    let case = reproductions::find(id).unwrap();
    let refdata = ReferenceData::load(&reference::default_dir(), id).unwrap();
    let cfg = RunConfig::new(Fidelity::Quick);
    let r = execute(case, &refdata, &cfg, &Cache::none(), &|_| {}).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{id}: {} runs, {:.1} s run time, {:.1} s elapsed", r.total_runs, r.wall_s, r.elapsed_s);
    let mut problems: Vec<String> = r.failures.iter().map(|(l, w)| format!("run {l} failed: {w}")).collect();
    for e in &r.entries {
        let shown = format!("{} = {:?} in {:?} ({}): {}", e.name, e.value, e.band, e.check, e.verdict);
        match (&e.known_deviation, e.verdict) {
            (Some(_), Verdict::Deviates) => eprintln!("known deviation, still deviating: {shown}"),
            (Some(_), _) => {
                problems.push(format!("known deviation no longer deviates, remove `known_deviation`: {shown}"))
            }
            (None, Verdict::Reproduced) => {}
            (None, Verdict::NotRun) if e.pending => eprintln!("pending: {shown}: {}", e.detail),
            (None, _) => problems.push(format!("{shown} {}", e.detail)),
        }
    }
    assert!(problems.is_empty(), "{id} at quick fidelity:\n  {}", problems.join("\n  "));
    let mut settings = insta::Settings::clone_current();
    settings.set_description(format!("{id}: {} — {}", refdata.source, refdata.title));
    let bands: Map<String, Value> = refdata
        .entries
        .iter()
        .map(|(k, e)| {
            let v = match (&e.band, &e.predicate) {
                (Some(b), _) => json!({ "value": e.value, "band": b, "source": format!("{}, {}", e.source.chapter, e.source.locator) }),
                (None, Some(p)) => json!({ "predicate": p, "series": e.series, "source": format!("{}, {}", e.source.chapter, e.source.locator) }),
                _ => Value::Null,
            };
            (k.clone(), v)
        })
        .collect();
    settings.set_info(&Value::Object(bands));
    settings.set_omit_expression(true);
    settings.bind(|| insta::assert_json_snapshot!(id, rounded(&r)));
}
