//! Verdicts: each reference entry ends `reproduced`, `deviates` (outside its band) or
//! `not-run` (its quantity or series was not produced, e.g. a fit that is not available),
//! always with the value and the band. Bands are never widened; a known deviation keeps
//! its verdict `deviates` and carries its reason.

use super::predicate::{select, Stat};
use super::reference::{Check, ReferenceData};
use super::Outcome;
use serde::{Deserialize, Serialize};

/// The verdict on one entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Verdict {
    /// Inside its band / the claim holds.
    Reproduced,
    /// Outside its band / the claim fails.
    Deviates,
    /// Not evaluated (the quantity or series is missing).
    NotRun,
}

impl Verdict {
    /// `reproduced`, `deviates`, `not-run`.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Reproduced => "reproduced",
            Verdict::Deviates => "deviates",
            Verdict::NotRun => "not-run",
        }
    }
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One entry's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EntryResult {
    /// Entry name.
    pub name: String,
    /// `band` or the predicate as written.
    pub check: String,
    /// The dissertation's value (band entries).
    pub reference: Option<f64>,
    /// The reproduced value or statistic.
    pub value: Option<f64>,
    /// The band; `None` is an open side.
    pub band: [Option<f64>; 2],
    /// The verdict.
    pub verdict: Verdict,
    /// The reference's known-deviation reason, if any.
    pub known_deviation: Option<String>,
    /// Why not run, or what the predicate measured.
    pub detail: String,
    /// Not run because the case declared the quantity pending ([`Outcome::pending`]).
    #[serde(default)]
    pub pending: bool,
}

/// Evaluates every entry of `reference` on `outcome` (in the entries' name order).
pub fn evaluate(reference: &ReferenceData, outcome: &Outcome) -> Vec<EntryResult> {
    reference
        .entries
        .iter()
        .map(|(name, entry)| {
            let check = entry.check(name).expect("reference data is validated when loaded");
            let mut r = EntryResult {
                name: name.clone(),
                check: String::new(),
                reference: None,
                value: None,
                band: [None, None],
                verdict: Verdict::NotRun,
                known_deviation: entry.known_deviation.clone(),
                detail: String::new(),
                pending: false,
            };
            match check {
                Check::Band { quantity, value, band } => {
                    r.check = format!("band on `{quantity}`");
                    r.reference = Some(value);
                    r.band = [Some(band[0]), Some(band[1])];
                    match outcome.quantity(&quantity) {
                        Some(v) => {
                            r.value = Some(v);
                            let inside = v.is_finite() && band[0] <= v && v <= band[1];
                            r.verdict = if inside { Verdict::Reproduced } else { Verdict::Deviates };
                            if let Some(f) = outcome.fits.get(&quantity) {
                                r.detail = format!("fit ± {:.3e}", f.stderr);
                            }
                        }
                        None => {
                            r.pending = outcome.pending.contains_key(&quantity);
                            r.detail = match outcome.pending.get(&quantity) {
                                Some(why) => format!("pending: {why}"),
                                None => format!("the outcome has no quantity `{quantity}`"),
                            }
                        }
                    }
                }
                Check::Claim { predicate, series } => {
                    r.check = predicate.to_string();
                    // A claim the case cannot evaluate yet is declared pending under its entry name.
                    if let Some(why) = outcome.pending.get(name) {
                        r.pending = true;
                        r.detail = format!("pending: {why}");
                        return r;
                    }
                    let sel = select(&outcome.series, series.as_deref());
                    match predicate.eval(&sel) {
                        Ok(Stat { value, band, holds }) => {
                            r.value = Some(value);
                            r.band = band;
                            r.verdict = if holds { Verdict::Reproduced } else { Verdict::Deviates };
                            r.detail = format!("over {} series", sel.len());
                        }
                        Err(why) => r.detail = why,
                    }
                }
            }
            r
        })
        .collect()
}

/// Formats a number for tables: integers below 10⁹ exactly (point counts), otherwise 4
/// significant figures; `−` for none.
pub fn fmt_num(v: Option<f64>) -> String {
    match v {
        None => "−".into(),
        Some(v) if v == 0.0 => "0".into(),
        Some(v) if v.fract() == 0.0 && v.abs() < 1e9 => format!("{v:.0}"),
        Some(v) if v.abs() >= 1e-3 && v.abs() < 1e5 => format!("{}", super::round_sig(v, 4)),
        Some(v) => format!("{v:.3e}"),
    }
}

/// Formats a band `[lo, hi]` with open sides as `−∞`/`∞`.
pub fn fmt_band(b: [Option<f64>; 2]) -> String {
    let lo = b[0].map_or("−∞".into(), |v| fmt_num(Some(v)));
    let hi = b[1].map_or("∞".into(), |v| fmt_num(Some(v)));
    format!("[{lo}, {hi}]")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_claim_declared_pending_is_not_run_with_the_reason() {
        let text = r#"{"id": "fig9_01", "title": "t", "source": "s", "entries": {"flattens": {
            "claim": "the curve flattens", "predicate": "monotone_increasing",
            "source": {"chapter": "c", "locator": "l", "quote": "q"}, "why": "w"}}}"#;
        let reference = ReferenceData::parse(std::path::Path::new("fig9_01.json"), text).unwrap();
        let mut outcome = Outcome::default();
        outcome.pending.insert("flattens".into(), "needs 6400 points".into());
        let r = &evaluate(&reference, &outcome)[0];
        assert_eq!(r.verdict, Verdict::NotRun);
        assert!(r.pending && r.detail.contains("needs 6400 points"), "{r:?}");
        // Without the declaration the same claim is evaluated (and fails for want of series).
        let r = &evaluate(&reference, &Outcome::default())[0];
        assert!(!r.pending, "{r:?}");
    }

    #[test]
    fn number_format() {
        assert_eq!(fmt_num(Some(1.23456)), "1.235");
        assert_eq!(fmt_num(Some(-0.0)), "0");
        assert_eq!(fmt_num(Some(0.001)), "0.001");
        assert_eq!(fmt_num(Some(5815.0)), "5815");
        assert_eq!(fmt_num(Some(13057.0)), "13057");
        assert_eq!(fmt_num(Some(123.456)), "123.5");
        assert_eq!(fmt_num(Some(2.5e-6)), "2.500e-6");
        assert_eq!(fmt_band([None, Some(0.0)]), "[−∞, 0]");
    }
}
