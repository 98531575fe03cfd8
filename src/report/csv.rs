//! The data behind each figure as tidy CSV files beside it (`figures/<id>.csv`): one row per
//! point of every series, `series,x,n,mean,sd,se`, the header first; an empty field where a
//! value is absent (the sd and se of a single sample). The curves a figure draws (theory lines,
//! traces, positions) go to `figures/<id>_curves.csv` as `curve,x,y`.
//!
//! The files follow RFC 4180 (a field holding a comma, a double quote or a line break is
//! quoted, its quotes doubled; UTF-8, `\n` line ends), so that `pandas.read_csv` and R's
//! `read.csv` read them as they are. Numbers are written in the shortest form that reads back
//! as the same `f64`; non-finite values as `NaN`, `Inf`, `-Inf`.

use crate::harness::{Curve, Series};
use std::borrow::Cow;
use std::fmt::Write as _;

/// The header of a series file.
pub const SERIES_HEADER: &str = "series,x,n,mean,sd,se";

/// The header of a curves file.
pub const CURVES_HEADER: &str = "curve,x,y";

/// A CSV field: as it is, or quoted (with its quotes doubled) when it holds a comma, a
/// double quote, a line break or leading/trailing blanks.
pub fn field(s: &str) -> Cow<'_, str> {
    let needs = s.contains([',', '"', '\n', '\r']) || s.starts_with(' ') || s.ends_with(' ');
    if needs {
        Cow::Owned(format!("\"{}\"", s.replace('"', "\"\"")))
    } else {
        Cow::Borrowed(s)
    }
}

/// A number as a CSV field: the shortest decimal that reads back as the same `f64`, with an
/// exponent (`1.5e-7`) outside 10⁻⁵ … 10¹⁶.
pub fn number(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 {
            "Inf".into()
        } else {
            "-Inf".into()
        }
    } else if v != 0.0 && !(1e-5..1e16).contains(&v.abs()) {
        // Rust's `{}` never uses an exponent: 1e-300 would be 300 digits.
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn opt(v: Option<f64>) -> String {
    v.map(number).unwrap_or_default()
}

/// Every point of `series`, one row each, under [`SERIES_HEADER`].
pub fn series_csv(series: &[Series]) -> String {
    let mut out = String::from(SERIES_HEADER);
    out.push('\n');
    for s in series {
        let name = field(&s.name);
        for p in &s.points {
            let _ = writeln!(out, "{name},{},{},{},{},{}", number(p.x), p.n, number(p.mean), opt(p.sd), opt(p.se));
        }
    }
    out
}

/// Every point of `curves`, one row each, under [`CURVES_HEADER`].
pub fn curves_csv(curves: &[Curve]) -> String {
    let mut out = String::from(CURVES_HEADER);
    out.push('\n');
    for c in curves {
        let name = field(&c.name);
        for (x, y) in c.x.iter().zip(&c.y) {
            let _ = writeln!(out, "{name},{},{}", number(*x), number(*y));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::harness::Point;

    #[test]
    fn one_row_per_point_with_empty_fields_and_quoted_names() {
        let p = |x: f64, n: usize, mean: f64, se: Option<f64>| Point { x, n, mean, sd: se.map(|s| s * 2.0), se };
        let series = vec![
            Series { name: "e model A".into(), quantity: "e".into(), points: vec![p(0.1, 4, 0.95, Some(0.01))] },
            Series {
                name: "e Ch. 4, δ ∝ \"spacing\"".into(),
                quantity: "e".into(),
                points: vec![p(400.0, 1, -0.5, None), p(1600.0, 2, 1e-7, Some(0.25))],
            },
        ];
        let text = series_csv(&series);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "series,x,n,mean,sd,se");
        assert_eq!(lines.len(), 1 + 3, "{text}");
        assert_eq!(lines[1], "e model A,0.1,4,0.95,0.02,0.01");
        // One sample: sd and se are empty fields, not "−" or "None".
        assert_eq!(lines[2], "\"e Ch. 4, δ ∝ \"\"spacing\"\"\",400,1,-0.5,,");
        assert_eq!(lines[3], "\"e Ch. 4, δ ∝ \"\"spacing\"\"\",1600,2,1e-7,0.5,0.25");
        assert!(text.ends_with('\n'));
        // Every row has six fields once the quoted name is read back.
        for l in &lines[1..] {
            let unquoted = l.rsplitn(6, ',').count();
            assert_eq!(unquoted, 6, "{l}");
        }
    }

    #[test]
    fn numbers_read_back_and_non_finite_values_are_named() {
        for v in [0.1 + 0.2, 1e-300, -123456.789, 5815.0] {
            assert_eq!(number(v).parse::<f64>().unwrap(), v);
        }
        assert_eq!(number(2.5e-300), "2.5e-300");
        assert_eq!(number(0.0), "0");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(f64::NEG_INFINITY), "-Inf");
        assert_eq!(field("plain"), "plain");
        assert_eq!(field(" padded"), "\" padded\"");
    }

    #[test]
    fn curves_are_long_form() {
        let c = vec![Curve::line("Eq 4.3, fitted", vec![0.0, 1.0], vec![-1.0, 0.5])];
        assert_eq!(curves_csv(&c), "curve,x,y\n\"Eq 4.3, fitted\",0,-1\n\"Eq 4.3, fitted\",1,0.5\n");
    }
}
