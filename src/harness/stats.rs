//! Reductions over samples (mean, standard deviation, standard error) and significant-figure
//! rounding for snapshots.

use serde::{Deserialize, Serialize};

/// One point of a series: the samples at abscissa `x` reduced.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// Abscissa.
    pub x: f64,
    /// Number of samples.
    pub n: usize,
    /// Sample mean.
    pub mean: f64,
    /// Sample standard deviation (n − 1 in the denominator); `None` for one sample.
    pub sd: Option<f64>,
    /// Standard error of the mean, sd/√n; `None` for one sample.
    pub se: Option<f64>,
}

impl Point {
    /// Reduces `samples` (finite values only; NaN/∞ are dropped) at `x`; `None` if none remain.
    pub fn reduce(x: f64, samples: &[f64]) -> Option<Self> {
        let v: Vec<f64> = samples.iter().copied().filter(|s| s.is_finite()).collect();
        let n = v.len();
        if n == 0 {
            return None;
        }
        let mean = v.iter().sum::<f64>() / n as f64;
        let (sd, se) = if n > 1 {
            let var = v.iter().map(|s| (s - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
            (Some(var.sqrt()), Some((var / n as f64).sqrt()))
        } else {
            (None, None)
        };
        Some(Self { x, n, mean, sd, se })
    }
}

/// A named data series.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Series {
    /// Name, unique within a case (`t_contact R=20`); predicates select series by it.
    pub name: String,
    /// What is on the y axis (the observable, with unit).
    pub quantity: String,
    /// The points, by increasing x.
    pub points: Vec<Point>,
}

impl Series {
    /// Groups `(x, y)` samples by exact x and reduces each group; points sorted by x.
    pub fn from_samples(name: impl Into<String>, quantity: impl Into<String>, samples: &[(f64, f64)]) -> Self {
        let mut xs: Vec<f64> = samples.iter().map(|s| s.0).filter(|x| x.is_finite()).collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup();
        let points = xs
            .iter()
            .filter_map(|&x| {
                let ys: Vec<f64> = samples.iter().filter(|s| s.0 == x).map(|s| s.1).collect();
                Point::reduce(x, &ys)
            })
            .collect();
        Self { name: name.into(), quantity: quantity.into(), points }
    }
}

/// Rounds `x` to `sig` significant figures (`sig` ≥ 1); 0, NaN and ∞ pass through.
///
/// ```
/// use restitution::harness::round_sig;
/// assert_eq!(round_sig(1.23456, 3), 1.23);
/// assert_eq!(round_sig(-0.00123456, 2), -0.0012);
/// assert_eq!(round_sig(98765.0, 2), 99000.0);
/// ```
pub fn round_sig(x: f64, sig: u32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let sig = sig.max(1) as i32;
    let mag = x.abs().log10().floor() as i32;
    let decimals = sig - 1 - mag;
    // Format and parse back: exact decimal rounding, no 0.30000000000000004 in snapshots.
    if decimals >= 0 {
        format!("{:.*}", decimals as usize, x).parse().unwrap_or(x)
    } else {
        let p = 10f64.powi(-decimals);
        (x / p).round() * p
    }
}

/// How many significant figures of `value` a quantity known to within `resolution` (e.g. a
/// tenth of a band's width, or a standard error) supports: the last kept digit is the
/// decade of `resolution`. At least 1, at most 12.
///
/// ```
/// use restitution::harness::sig_figs_for;
/// assert_eq!(sig_figs_for(1.234, 0.01), 3);
/// assert_eq!(sig_figs_for(0.56, 0.02), 2);
/// ```
pub fn sig_figs_for(value: f64, resolution: f64) -> u32 {
    if !(value.is_finite() && value != 0.0 && resolution.is_finite() && resolution > 0.0) {
        return 3;
    }
    let d = value.abs().log10().floor() - resolution.log10().floor() + 1.0;
    d.clamp(1.0, 12.0) as u32
}

/// `value` rounded to what a quantity known to within `resolution` supports: 0 if it is
/// below half the resolution, else [`round_sig`] with [`sig_figs_for`]. Snapshots use it so
/// that they change only when a result moves by a resolvable amount.
///
/// ```
/// use restitution::harness::stats::round_resolved;
/// assert_eq!(round_resolved(1.0776, 0.035), 1.08);
/// assert_eq!(round_resolved(7.9e-11, 1e-7), 0.0);
/// ```
pub fn round_resolved(value: f64, resolution: f64) -> f64 {
    if resolution.is_finite() && resolution > 0.0 && value.abs() < 0.5 * resolution {
        0.0
    } else {
        round_sig(value, sig_figs_for(value, resolution))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduce_points() {
        let p = Point::reduce(1.0, &[1.0, 2.0, 3.0, f64::NAN]).unwrap();
        assert_eq!(p.n, 3);
        assert_eq!(p.mean, 2.0);
        assert!((p.sd.unwrap() - 1.0).abs() < 1e-15);
        assert!((p.se.unwrap() - 1.0 / 3f64.sqrt()).abs() < 1e-15);
        let one = Point::reduce(0.0, &[5.0]).unwrap();
        assert_eq!((one.sd, one.se), (None, None));
        assert!(Point::reduce(0.0, &[f64::NAN]).is_none());
    }

    #[test]
    fn series_groups_by_x() {
        let s = Series::from_samples("a", "y", &[(2.0, 1.0), (1.0, 3.0), (2.0, 3.0)]);
        assert_eq!(s.points.len(), 2);
        assert_eq!(s.points[0].x, 1.0);
        assert_eq!(s.points[1].mean, 2.0);
    }

    #[test]
    fn rounding() {
        assert_eq!(round_sig(0.1 + 0.2, 3), 0.3);
        assert_eq!(round_sig(7.2831853, 4), 7.283);
        assert_eq!(round_sig(0.0, 3), 0.0);
        assert!(round_sig(f64::NAN, 3).is_nan());
        assert_eq!(sig_figs_for(100.0, 1e-6), 9);
        assert_eq!(sig_figs_for(1.0, 100.0), 1);
    }
}
