//! Reference data: `reference-data/<id>.json`, one file per figure, validated strictly.
//!
//! ```json
//! { "id": "fig2_05",
//!   "title": "Contact time vs impact speed (model A)",
//!   "source": "Ch. 2.2.1, Fig. 2.5; Ch. 1.2, Eq. 1.11",
//!   "entries": {
//!     "prefactor": {
//!       "quantity": "prefactor",
//!       "value": 1.0, "band": [0.9, 1.2],
//!       "source": { "chapter": "Ch. 1.2", "locator": "Eq. 1.11", "quote": "t_f ≃ (πR/c)√(ln(4c/v))" },
//!       "uncertainty": null,
//!       "why": "why the band is this wide" },
//!     "t_f_falls_with_v": {
//!       "claim": "the contact time decreases with the impact speed",
//!       "predicate": "monotone_decreasing", "series": "t_contact *",
//!       "source": { "chapter": "Ch. 2.2.1", "locator": "Fig. 2.5", "quote": "..." },
//!       "why": "..." } } }
//! ```
//!
//! An entry is either a **band** (`value` and `band`, checking the outcome's quantity
//! `quantity`, default the entry's name) or a **claim** (`claim` and a `predicate` of
//! [`super::predicate`] over the series named by `series`: an exact name, a prefix ending
//! in `*`, or absent for all series). Every entry names its `source` (chapter, figure or
//! equation, a short quote), the dissertation's own stated `uncertainty` if it gives one,
//! and `why` the band (or the predicate's tolerance) is as wide as it is. A deviation that
//! is understood is recorded in `known_deviation` (the reason and what was tried); the
//! band stays as it is. An entry that the quick tier cannot resolve declares
//! `quick_inconclusive` (why); a band `value` that is not the text's own number names where it
//! comes from in `estimate`. An entry whose source `chapter` is `harness` is a numerical check
//! of the harness's own (an energy error, a failed-run count), not a claim of the text.
//!
//! Unknown fields, non-finite numbers, bands with lo > hi, values outside their own band,
//! unparsable predicates and an `id` that is not the file's stem are errors naming the
//! file, the field and the reason.

use super::predicate::Predicate;
use super::HarnessError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Where in the dissertation a number or claim is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Source {
    /// Chapter or section ("Ch. 2.2.1").
    pub chapter: String,
    /// Figure, table or equation ("Fig. 2.5, Eq. 1.11").
    pub locator: String,
    /// A short quote of the text the entry rests on.
    pub quote: String,
}

/// One reference entry: a band or a claim.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// The claim in words (required for predicate entries).
    #[serde(default)]
    pub claim: Option<String>,
    /// Band entries: the outcome quantity checked (default: the entry's name).
    #[serde(default)]
    pub quantity: Option<String>,
    /// Band entries: the dissertation's value.
    #[serde(default)]
    pub value: Option<f64>,
    /// Band entries: the accepted range [lo, hi].
    #[serde(default)]
    pub band: Option<[f64; 2]>,
    /// Claim entries: the predicate, e.g. `all_below(-0.8)`.
    #[serde(default)]
    pub predicate: Option<String>,
    /// Claim entries: which series (exact name, prefix ending in `*`, or all).
    #[serde(default)]
    pub series: Option<String>,
    /// Where the number or claim comes from.
    pub source: Source,
    /// The dissertation's own stated uncertainty, if it states one.
    #[serde(default)]
    pub uncertainty: Option<String>,
    /// Why the band (or the predicate's tolerance) is this wide.
    pub why: String,
    /// If set, this entry is known to deviate, and why (with what was tried).
    #[serde(default)]
    pub known_deviation: Option<String>,
    /// The one fidelity at which `known_deviation` applies, if it is not both: a study whose
    /// quick tier is a smaller system can reproduce at quick and deviate at full. At the
    /// other fidelity the entry is judged as if it had no `known_deviation`.
    #[serde(default)]
    pub known_deviation_at: Option<super::Fidelity>,
    /// Why the entry may read *inconclusive* (or *not-run*) at quick fidelity: the se that
    /// the quick tier's few samples leave, or what it does not run. Without it an
    /// inconclusive entry fails the quick test.
    #[serde(default)]
    pub quick_inconclusive: Option<String>,
    /// Band entries whose `value` is not a number the dissertation prints: where the value
    /// comes from (read off a figure, a placeholder at the band's centre, the project's own
    /// estimate). The report then shows it in the "estimate" column, not as the text's.
    #[serde(default)]
    pub estimate: Option<String>,
}

/// What an entry checks, after validation.
#[derive(Clone, Debug, PartialEq)]
pub enum Check {
    /// A quantity in a band.
    Band {
        /// Outcome quantity name.
        quantity: String,
        /// Reference value.
        value: f64,
        /// [lo, hi].
        band: [f64; 2],
    },
    /// A predicate over series.
    Claim {
        /// The parsed predicate.
        predicate: Predicate,
        /// Series selector (None = all).
        series: Option<String>,
    },
}

/// One reference-data file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceData {
    /// Case id (must equal the file stem).
    pub id: String,
    /// Figure title.
    pub title: String,
    /// Where in the dissertation the figure is.
    pub source: String,
    /// Entries by name (sorted).
    pub entries: BTreeMap<String, Entry>,
}

impl Entry {
    /// What this entry checks; `name` is the entry's key.
    pub fn check(&self, name: &str) -> Result<Check, (String, String)> {
        let f = |field: &str| format!("entries.{name}.{field}");
        match (&self.predicate, self.value, self.band) {
            (Some(p), None, None) => {
                if self.claim.as_deref().is_none_or(|c| c.trim().is_empty()) {
                    return Err((f("claim"), "a predicate entry needs the claim in words".into()));
                }
                let predicate = Predicate::parse(p).map_err(|r| (f("predicate"), r))?;
                Ok(Check::Claim { predicate, series: self.series.clone() })
            }
            (None, Some(value), Some([lo, hi])) => {
                if !value.is_finite() {
                    return Err((f("value"), format!("must be finite, got {value}")));
                }
                if !(lo.is_finite() && hi.is_finite()) {
                    return Err((f("band"), format!("bounds must be finite, got [{lo}, {hi}]")));
                }
                if lo > hi {
                    return Err((f("band"), format!("out of order: lo {lo} > hi {hi}")));
                }
                if !(lo..=hi).contains(&value) {
                    return Err((f("band"), format!("does not contain the entry's own value {value}: [{lo}, {hi}]")));
                }
                if self.series.is_some() {
                    return Err((f("series"), "only predicate entries select series".into()));
                }
                Ok(Check::Band {
                    quantity: self.quantity.clone().unwrap_or_else(|| name.into()),
                    value,
                    band: [lo, hi],
                })
            }
            (Some(_), _, _) => {
                Err((f("predicate"), "an entry has either a predicate or a value and band, not both".into()))
            }
            (None, None, _) => {
                Err((f("value"), "an entry needs a value and a band, or a claim and a predicate".into()))
            }
            (None, Some(_), None) => Err((f("band"), "a value needs a band (and a reason for its width)".into())),
        }
    }
}

impl ReferenceData {
    /// Parses and validates `text` as the reference file `file` (its stem must be the id).
    pub fn parse(file: &Path, text: &str) -> Result<Self, HarnessError> {
        let err = |field: &str, reason: String| HarnessError::Input { file: file.into(), field: field.into(), reason };
        let data: ReferenceData = serde_json::from_str(text).map_err(|e| {
            // serde names the field in its message ("unknown field `valu`", "missing field `why`").
            err(&field_of(&e.to_string()), e.to_string())
        })?;
        let stem = file.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        if data.id != stem {
            return Err(err("id", format!("`{}` is not the file's stem `{stem}`", data.id)));
        }
        if super::normalize_id(&data.id).as_deref() != Some(data.id.as_str()) {
            return Err(err(
                "id",
                format!("`{}` is not of the form fig<chapter>_<NN> or <prefix>_<name> (lower case)", data.id),
            ));
        }
        if data.entries.is_empty() {
            return Err(err("entries", "no entries".into()));
        }
        for (name, e) in &data.entries {
            e.check(name).map_err(|(field, reason)| err(&field, reason))?;
            for (field, text) in
                [("why", &e.why), ("source.quote", &e.source.quote), ("source.locator", &e.source.locator)]
            {
                if text.trim().is_empty() {
                    return Err(err(&format!("entries.{name}.{field}"), "must not be empty".into()));
                }
            }
            if e.known_deviation.as_deref().is_some_and(|r| r.trim().is_empty()) {
                return Err(err(&format!("entries.{name}.known_deviation"), "must give the reason".into()));
            }
            for (field, text) in [("quick_inconclusive", &e.quick_inconclusive), ("estimate", &e.estimate)] {
                if text.as_deref().is_some_and(|r| r.trim().is_empty()) {
                    return Err(err(&format!("entries.{name}.{field}"), "must give the reason".into()));
                }
            }
            if e.estimate.is_some() && e.predicate.is_some() {
                return Err(err(&format!("entries.{name}.estimate"), "only band entries have a value".into()));
            }
            if e.known_deviation_at.is_some() && e.known_deviation.is_none() {
                return Err(err(
                    &format!("entries.{name}.known_deviation_at"),
                    "names a fidelity for a known deviation the entry does not give".into(),
                ));
            }
        }
        Ok(data)
    }

    /// Loads `dir/<id>.json`.
    pub fn load(dir: &Path, id: &str) -> Result<Self, HarnessError> {
        let file = dir.join(format!("{id}.json"));
        let text = std::fs::read_to_string(&file)
            .map_err(|e| HarnessError::Io { path: file.clone(), reason: e.to_string() })?;
        Self::parse(&file, &text)
    }
}

/// The field a serde error message names, or `(document)`.
fn field_of(msg: &str) -> String {
    for pat in ["unknown field `", "missing field `", "duplicate field `"] {
        if let Some(rest) = msg.split(pat).nth(1) {
            if let Some(name) = rest.split('`').next() {
                return name.into();
            }
        }
    }
    "(document)".into()
}

/// The stems of every `*.json` in `dir` (sorted).
pub fn ids_in(dir: &Path) -> Result<Vec<String>, HarnessError> {
    let rd = std::fs::read_dir(dir).map_err(|e| HarnessError::Io { path: dir.into(), reason: e.to_string() })?;
    let mut ids: Vec<String> = rd
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    ids.sort();
    Ok(ids)
}

/// The default reference-data directory: `reference-data/` at the crate root.
pub fn default_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("reference-data")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<ReferenceData, HarnessError> {
        ReferenceData::parse(Path::new("reference-data/fig9_01.json"), text)
    }

    const SRC: &str = r#""source": {"chapter": "Ch. 9", "locator": "Fig. 9.1", "quote": "q"}"#;

    fn entry(body: &str) -> String {
        format!(
            r#"{{"id": "fig9_01", "title": "t", "source": "s", "entries": {{"a": {{ {body}, {SRC}, "why": "w" }} }} }}"#
        )
    }

    #[test]
    fn accepts_band_and_claim() {
        assert!(parse(&entry(r#""value": 1.0, "band": [0.9, 1.1]"#)).is_ok());
        assert!(parse(&entry(r#""claim": "falls", "predicate": "monotone_decreasing", "series": "x*""#)).is_ok());
    }

    #[test]
    fn errors_name_file_field_reason() {
        let e = parse(&entry(r#""valu": 1.0, "band": [0.9, 1.1]"#)).unwrap_err().to_string();
        assert!(e.contains("fig9_01.json") && e.contains("`valu`") && e.contains("unknown field"), "{e}");
        let e = parse(&entry(r#""value": 1.0, "band": [1.1, 0.9]"#)).unwrap_err().to_string();
        assert!(e.contains("entries.a.band") && e.contains("out of order"), "{e}");
        let e = parse(&entry(r#""value": 2.0, "band": [0.9, 1.1]"#)).unwrap_err().to_string();
        assert!(e.contains("does not contain"), "{e}");
        let e = parse(&entry(r#""value": NaN, "band": [0.9, 1.1]"#)).unwrap_err().to_string();
        assert!(e.contains("fig9_01.json"), "{e}");
        let e = parse(&entry(r#""claim": "c", "predicate": "no_such(1)""#)).unwrap_err().to_string();
        assert!(e.contains("entries.a.predicate") && e.contains("no_such"), "{e}");
        let e = parse(&entry(r#""value": 1.0"#)).unwrap_err().to_string();
        assert!(e.contains("entries.a.band"), "{e}");
        let e = ReferenceData::parse(Path::new("fig9_02.json"), &entry(r#""value": 1.0, "band": [0.9, 1.1]"#))
            .unwrap_err()
            .to_string();
        assert!(e.contains("field `id`") && e.contains("stem"), "{e}");
        let e = parse(&entry(r#""value": 1.0, "band": [0.9, 1.1], "known_deviation_at": "full""#)).unwrap_err();
        assert!(e.to_string().contains("entries.a.known_deviation_at"), "{e}");
        let e =
            parse(&entry(r#""value": 1.0, "band": [0.9, 1.1], "known_deviation": "r", "known_deviation_at": "fast""#));
        assert!(e.unwrap_err().to_string().contains("fast"));
        let ok = r#""value": 1.0, "band": [0.9, 1.1], "known_deviation": "r", "known_deviation_at": "full""#;
        assert_eq!(parse(&entry(ok)).unwrap().entries["a"].known_deviation_at, Some(super::super::Fidelity::Full));
    }
}
