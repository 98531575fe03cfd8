//! Property test: a valid preset scene with one field mutated — dropped, retyped, scaled, or
//! replaced by a number JSON cannot hold (NaN, ±∞ written as `NaN`, `1e400`, `-1e400`) —
//! never panics or aborts. It ends in an error that names a field of the scene (its JSON
//! path; a syntax error of the text is named `scene` and carries the line and column), or in
//! a scene that validates, builds and steps. The work per case is bounded, not timed:
//! parse, validate, build only below 10⁵ estimated points, at most 1 000 steps; 256 cases.

use proptest::prelude::*;
use restitution::error::SimError;
use restitution::integrate::Method;
use restitution::scene::{presets, SceneSpec};
use serde_json::Value;
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

/// Outcomes so far: not applicable, parse error, validation error, too big to build, build
/// error, stepped (a typed blow-up or 1 000 steps).
static OUTCOMES: [AtomicUsize; 6] = [const { AtomicUsize::new(0) }; 6];

fn outcome(k: usize) {
    OUTCOMES[k].fetch_add(1, Relaxed);
}

/// The base scenes: model A (R/d0 = 5) on the potential wall, the oblique random disk on the
/// elastic wall (100 + 100 points).
fn bases() -> Vec<Value> {
    let a = presets::model_a(0.1, 0.0, 500.0, 5.0, Method::Rk4, presets::model_a_dt(5.0));
    let o = presets::oblique_ch4(30f64.to_radians(), 0.1, 100, 100, 0.03, 1);
    vec![serde_json::to_value(a).unwrap(), serde_json::to_value(o).unwrap()]
}

/// Every node's path, as serde_path_to_error writes it (`bodies[0].velocity[1]`).
fn paths(v: &Value, at: &str, out: &mut Vec<String>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let p = if at.is_empty() { k.clone() } else { format!("{at}.{k}") };
                out.push(p.clone());
                paths(x, &p, out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                let p = format!("{at}[{i}]");
                out.push(p.clone());
                paths(x, &p, out);
            }
        }
        _ => {}
    }
}

/// The steps of a path: keys and indices.
fn steps(path: &str) -> Vec<Result<String, usize>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (key, rest) = part.split_once('[').map_or((part, ""), |(k, r)| (k, r));
        if !key.is_empty() {
            out.push(Ok(key.to_string()));
        }
        for idx in rest.split('[').filter(|s| !s.is_empty()) {
            out.push(Err(idx.trim_end_matches(']').parse().unwrap()));
        }
    }
    out
}

/// The node at `path`, if the scene has one.
fn resolve<'a>(v: &'a Value, path: &str) -> Option<&'a Value> {
    steps(path).iter().try_fold(v, |v, s| match s {
        Ok(k) => v.get(k.as_str()),
        Err(i) => v.get(*i),
    })
}

fn resolve_mut<'a>(v: &'a mut Value, path: &str) -> Option<&'a mut Value> {
    steps(path).iter().try_fold(v, |v, s| match s {
        Ok(k) => v.get_mut(k.as_str()),
        Err(i) => v.get_mut(*i),
    })
}

#[derive(Clone, Debug)]
enum Mutation {
    Drop,
    Retype,
    Scale(f64),
    /// A literal JSON cannot hold as a number: `NaN`, `1e400`, `-1e400`.
    Literal(&'static str),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        Just(Mutation::Drop),
        Just(Mutation::Retype),
        prop::sample::select(vec![-1.0, 0.0, 1e-300, 1e-6, 0.5, 2.0, 1e3, 1e6, 1e300]).prop_map(Mutation::Scale),
        prop::sample::select(vec!["NaN", "1e400", "-1e400"]).prop_map(Mutation::Literal),
    ]
}

/// Applies `m` at `path`; returns the JSON text, or None if `m` does not apply to that node.
fn mutate(base: &Value, path: &str, m: &Mutation) -> Option<String> {
    let mut v = base.clone();
    match m {
        Mutation::Drop => {
            let (parent, last) = match path.rsplit_once('.') {
                Some((p, l)) if !l.contains('[') => (Some(p), l),
                None if !path.contains('[') => (None, path),
                _ => return None,
            };
            let obj = match parent {
                Some(p) => resolve_mut(&mut v, p)?,
                None => &mut v,
            };
            obj.as_object_mut()?.remove(last)?;
        }
        Mutation::Retype => {
            let node = resolve_mut(&mut v, path)?;
            *node = match node {
                Value::Number(_) => Value::String("1".into()),
                Value::String(_) => serde_json::json!(1.0),
                Value::Bool(_) => Value::String("yes".into()),
                Value::Array(_) => serde_json::json!({}),
                Value::Object(_) => serde_json::json!(true),
                Value::Null => serde_json::json!([1]),
            };
        }
        Mutation::Scale(f) => {
            let node = resolve_mut(&mut v, path)?;
            let x = node.as_f64()? * f;
            *node = serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number);
        }
        Mutation::Literal(lit) => {
            let node = resolve_mut(&mut v, path)?;
            node.as_f64()?;
            *node = Value::String("\u{1}MUTATED\u{1}".into());
            return Some(serde_json::to_string(&v).unwrap().replace("\"\\u0001MUTATED\\u0001\"", lit));
        }
    }
    Some(serde_json::to_string(&v).unwrap())
}

/// An error's name is a field of the scene: a path that resolves in the base (a dropped or
/// retyped node still resolves there), or a prefix of the mutated path.
fn names_a_field(base: &Value, name: &str, mutated: &str) -> bool {
    resolve(base, name).is_some() || mutated.starts_with(name)
}

fn check(base: &Value, path: &str, m: &Mutation) -> Result<(), TestCaseError> {
    let Some(text) = mutate(base, path, m) else {
        outcome(0);
        return Ok(());
    };
    let spec = match SceneSpec::from_json(&text) {
        Ok(s) => s,
        Err(e) => {
            let ok = if e.name == "scene" {
                e.reason.contains("line")
            } else {
                let key = path.rsplit('.').next().unwrap_or(path);
                names_a_field(base, &e.name, path) || e.reason.contains(key)
            };
            prop_assert!(ok, "{m:?} at {path}: parse error does not name a field: {e}");
            outcome(1);
            return Ok(());
        }
    };
    if let Err(e) = spec.validate_run() {
        prop_assert!(names_a_field(base, &e.name, path), "{m:?} at {path}: {e}");
        outcome(2);
        return Ok(());
    }
    let points: f64 = spec.bodies.iter().map(|b| b.lattice.estimated_points().unwrap()).sum();
    if points > 1e5 {
        outcome(3);
        return Ok(());
    }
    let mut sim = match spec.build() {
        Ok(s) => s,
        Err(SimError::Param(e)) => {
            prop_assert!(names_a_field(base, &e.name, path), "{m:?} at {path}: {e}");
            outcome(4);
            return Ok(());
        }
        Err(e) => return Err(TestCaseError::fail(format!("{m:?} at {path}: build failed untyped: {e}"))),
    };
    for _ in 0..1000 {
        if sim.advance().is_err() {
            break; // a typed blow-up
        }
    }
    outcome(5);
    Ok(())
}

#[test]
fn a_mutated_preset_errs_naming_a_field_or_runs() {
    let bases = bases();
    let all: Vec<Vec<String>> = bases
        .iter()
        .map(|b| {
            let mut p = Vec::new();
            paths(b, "", &mut p);
            p
        })
        .collect();
    // A fixed seed: CI sees the same 256 mutations every run (set PROPTEST_RNG_SEED to explore others).
    let seed = std::env::var("PROPTEST_RNG_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(20041);
    let config = ProptestConfig {
        cases: 256,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed),
        ..ProptestConfig::default()
    };
    let mut runner = proptest::test_runner::TestRunner::new(config);
    let strategy = (0usize..2, mutation(), any::<prop::sample::Index>());
    let result = runner.run(&strategy, |(which, m, pick)| {
        // A path the mutation applies to (scaling needs a number, dropping an object field).
        let fits: Vec<&String> = all[which].iter().filter(|p| mutate(&bases[which], p, &m).is_some()).collect();
        check(&bases[which], pick.get(&fits).as_str(), &m)
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let n: Vec<usize> = OUTCOMES.iter().map(|a| a.load(Relaxed)).collect();
    eprintln!(
        "256 mutations: {} parse errors, {} validation errors, {} not built (too big), {} build errors, {} stepped",
        n[1], n[2], n[3], n[4], n[5]
    );
    // Every stage is reached, so the property is tested beyond the parser.
    assert_eq!(n[0], 0);
    assert!(n[1] >= 20 && n[2] >= 5 && n[5] >= 20, "{n:?}");
}
