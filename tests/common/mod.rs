#![allow(dead_code)]
//! What the quick and the full-tier reproduction tests share: the snapshot header (the
//! reference), and the rule that rounds a snapshotted value to what it resolves.

/// Declares one test per case id, each calling the including file's `check(id)`, and the
/// list `TESTED` its guard test compares with the cases that should be there.
#[macro_export]
macro_rules! cases {
    ($($id:ident),* $(,)?) => {
        const TESTED: &[&str] = &[$(stringify!($id)),*];
        $(#[test] fn $id() { check(stringify!($id)); })*
    };
}

use restitution::harness::reference::ReferenceData;
use restitution::harness::stats::round_resolved;
use restitution::harness::EntryResult;
use serde_json::{json, Map, Value};

/// The resolution a snapshot keeps of an entry's value: the smallest of a tenth of the band's
/// width (or of a one-sided bound's magnitude), the value's standard error, and — where the band
/// is a placeholder far wider than the value (`[1, 1e6]`) — a hundredth of the value itself, so
/// that a lower-bound claim does not always snapshot as 0. `None`: compare exactly (a zero-width
/// band, an exact count).
pub fn resolution(e: &EntryResult) -> Option<f64> {
    let v = e.value?;
    let width = match e.band {
        [Some(lo), Some(hi)] if hi > lo => hi - lo,
        [Some(lo), Some(hi)] if lo == hi => return None,
        [None, Some(b)] | [Some(b), None] if b != 0.0 => b.abs(),
        _ => 0.0,
    };
    let mut res = f64::INFINITY;
    if width > 0.0 {
        res = res.min(width / 10.0);
    }
    if let Some(se) = e.se.filter(|s| *s > 0.0 && s.is_finite()) {
        res = res.min(se);
    }
    if (width == 0.0 || width > 10.0 * v.abs()) && v != 0.0 && res > 0.01 * v.abs() {
        // A placeholder edge: the value's own scale (but never finer than 10⁻⁴ of a one-sided
        // bound, so that round-off-level values of an `all_below(1e-6)` stay out of the snapshot).
        res = (0.01 * v.abs()).max(width * 1e-4);
    }
    res.is_finite().then_some(res)
}

/// `v` rounded to `resolution(e)`.
pub fn rounded_value(e: &EntryResult) -> Option<f64> {
    e.value.map(|v| match resolution(e) {
        Some(r) => round_resolved(v, r),
        None => v,
    })
}

/// The snapshot header: each entry's reference value, band or predicate, and source.
pub fn info(refdata: &ReferenceData) -> Value {
    let bands: Map<String, Value> = refdata
        .entries
        .iter()
        .map(|(k, e)| {
            let src = format!("{}, {}", e.source.chapter, e.source.locator);
            let v = match (&e.band, &e.predicate) {
                (Some(b), _) => json!({ "value": e.value, "band": b, "source": src }),
                (None, Some(p)) => json!({ "predicate": p, "series": e.series, "source": src }),
                _ => Value::Null,
            };
            (k.clone(), v)
        })
        .collect();
    Value::Object(bands)
}
