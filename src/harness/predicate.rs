//! The predicate language of qualitative claims: `name` or `name(arg, ...)` with numeric
//! arguments, evaluated over the means of the selected series.
//!
//! Every predicate reduces the series to one statistic and a band, so a claim's verdict
//! reads like a band's ("max rise 0.003 in [−, 0]"). The registry ([`REGISTRY`]):
//!
//! | predicate | statistic | holds if |
//! |---|---|---|
//! | `all_below(x)` | largest mean | ≤ x |
//! | `all_above(x)` | smallest mean | ≥ x |
//! | `all_within(lo, hi)` | the mean farthest from the band's centre | in [lo, hi] |
//! | `monotone_decreasing` / `monotone_decreasing(tol)` | largest rise between neighbouring x, per series | ≤ tol (0) |
//! | `monotone_increasing` / `monotone_increasing(tol)` | largest fall between neighbouring x, per series | ≤ tol (0) |
//! | `max_near(x, tol)` | largest mean | in [x − tol, x + tol] |
//! | `min_near(x, tol)` | smallest mean | in [x − tol, x + tol] |
//! | `mean_near(x, tol)` | mean of the means | in [x − tol, x + tol] |
//! | `collapse(rel)` | largest (max − min)/|mean| across series at a shared x | ≤ rel |
//!
//! Every edge is inclusive. Each statistic also carries a standard error from the points'
//! own standard errors ([`Stat::se`]: the se of the point it picks, √(se₁² + se₂²) for a step,
//! √Σse²/n for a mean of means); the verdict ([`super::verdict`]) prefers the bootstrap se of
//! the whole statistic where the case has independent samples, and judges the interval
//! statistic ± 2 se against the band, so a "monotone decrease" whose worst step is within its
//! noise is *inconclusive*.

use super::Series;

/// A parsed predicate.
#[derive(Clone, Debug, PartialEq)]
pub struct Predicate {
    /// Registry name.
    pub name: String,
    /// Arguments.
    pub args: Vec<f64>,
}

/// The result of evaluating a predicate: a statistic, the band it must fall in, and
/// whether it does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stat {
    /// The statistic.
    pub value: f64,
    /// Its band; `None` is an open side.
    pub band: [Option<f64>; 2],
    /// Whether the statistic itself lies in its band (edges inclusive).
    pub holds: bool,
    /// Its standard error from the points' standard errors; `None` where a point it rests on
    /// has one sample.
    pub se: Option<f64>,
}

impl Stat {
    fn within((value, se): (f64, Option<f64>), lo: Option<f64>, hi: Option<f64>) -> Self {
        let holds = value.is_finite() && lo.is_none_or(|l| value >= l) && hi.is_none_or(|h| value <= h);
        Self { value, band: [lo, hi], holds, se }
    }
}

type Eval = fn(&[&Series], &[f64]) -> Result<Stat, String>;

/// One registered predicate.
pub struct Def {
    /// Name.
    pub name: &'static str,
    /// Minimum and maximum number of arguments.
    pub arity: (usize, usize),
    /// Argument names, for messages.
    pub signature: &'static str,
    /// The evaluator.
    pub eval: Eval,
}

fn means<'a>(series: &'a [&'a Series]) -> impl Iterator<Item = f64> + 'a {
    points(series).map(|p| p.mean)
}

fn points<'a>(series: &'a [&'a Series]) -> impl Iterator<Item = &'a super::Point> + 'a {
    series.iter().flat_map(|s| s.points.iter())
}

/// The point with the largest (`sign` = 1) or smallest (−1) mean: (mean, se).
fn extreme(series: &[&Series], sign: f64) -> Result<(f64, Option<f64>), String> {
    nonempty(series)?;
    let p = points(series).max_by(|a, b| (sign * a.mean).total_cmp(&(sign * b.mean))).expect("non-empty");
    Ok((p.mean, p.se))
}

fn nonempty(series: &[&Series]) -> Result<(), String> {
    if means(series).next().is_none() {
        Err("no data points in the selected series".into())
    } else {
        Ok(())
    }
}

fn max_mean(s: &[&Series]) -> Result<(f64, Option<f64>), String> {
    extreme(s, 1.0)
}

fn min_mean(s: &[&Series]) -> Result<(f64, Option<f64>), String> {
    extreme(s, -1.0)
}

/// √(a² + b²) of two standard errors, `None` if either is.
fn quad(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    Some(a?.hypot(b?))
}

fn worst_step(series: &[&Series], sign: f64) -> Result<(f64, Option<f64>), String> {
    let mut worst = (f64::NEG_INFINITY, None);
    for s in series {
        for w in s.points.windows(2) {
            let step = sign * (w[1].mean - w[0].mean);
            if step > worst.0 {
                worst = (step, quad(w[0].se, w[1].se));
            }
        }
    }
    if worst.0 == f64::NEG_INFINITY {
        Err("monotonicity needs a series with at least two points".into())
    } else {
        Ok(worst)
    }
}

fn collapse(series: &[&Series]) -> Result<(f64, Option<f64>), String> {
    let mut xs: Vec<f64> = series.iter().flat_map(|s| s.points.iter().map(|p| p.x)).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut worst = (f64::NEG_INFINITY, None);
    for x in xs {
        let ys: Vec<&super::Point> = series.iter().filter_map(|s| s.points.iter().find(|p| p.x == x)).collect();
        if ys.len() < 2 {
            continue;
        }
        let lo = ys.iter().min_by(|a, b| a.mean.total_cmp(&b.mean)).expect("two points");
        let hi = ys.iter().max_by(|a, b| a.mean.total_cmp(&b.mean)).expect("two points");
        let mean = ys.iter().map(|p| p.mean).sum::<f64>() / ys.len() as f64;
        let rel = (hi.mean - lo.mean) / mean.abs();
        if rel > worst.0 {
            worst = (rel, quad(hi.se, lo.se).map(|s| s / mean.abs()));
        }
    }
    if worst.0 == f64::NEG_INFINITY {
        Err("collapse needs at least two series sharing an x".into())
    } else {
        Ok(worst)
    }
}

/// Every predicate.
pub const REGISTRY: &[Def] = &[
    Def {
        name: "all_below",
        arity: (1, 1),
        signature: "all_below(x)",
        eval: |s, a| Ok(Stat::within(max_mean(s)?, None, Some(a[0]))),
    },
    Def {
        name: "all_above",
        arity: (1, 1),
        signature: "all_above(x)",
        eval: |s, a| Ok(Stat::within(min_mean(s)?, Some(a[0]), None)),
    },
    Def {
        name: "all_within",
        arity: (2, 2),
        signature: "all_within(lo, hi)",
        eval: |s, a| {
            let (lo, hi) = (min_mean(s)?, max_mean(s)?);
            let c = 0.5 * (a[0] + a[1]);
            let far = if (hi.0 - c).abs() >= (lo.0 - c).abs() { hi } else { lo };
            Ok(Stat::within(far, Some(a[0]), Some(a[1])))
        },
    },
    Def {
        name: "monotone_decreasing",
        arity: (0, 1),
        signature: "monotone_decreasing(tol = 0)",
        eval: |s, a| Ok(Stat::within(worst_step(s, 1.0)?, None, Some(a.first().copied().unwrap_or(0.0)))),
    },
    Def {
        name: "monotone_increasing",
        arity: (0, 1),
        signature: "monotone_increasing(tol = 0)",
        eval: |s, a| Ok(Stat::within(worst_step(s, -1.0)?, None, Some(a.first().copied().unwrap_or(0.0)))),
    },
    Def {
        name: "max_near",
        arity: (2, 2),
        signature: "max_near(x, tol)",
        eval: |s, a| Ok(Stat::within(max_mean(s)?, Some(a[0] - a[1]), Some(a[0] + a[1]))),
    },
    Def {
        name: "min_near",
        arity: (2, 2),
        signature: "min_near(x, tol)",
        eval: |s, a| Ok(Stat::within(min_mean(s)?, Some(a[0] - a[1]), Some(a[0] + a[1]))),
    },
    Def {
        name: "mean_near",
        arity: (2, 2),
        signature: "mean_near(x, tol)",
        eval: |s, a| {
            nonempty(s)?;
            let m: Vec<f64> = means(s).collect();
            let mean = m.iter().sum::<f64>() / m.len() as f64;
            let var: Option<f64> = points(s).map(|p| p.se.map(|e| e * e)).sum();
            let se = var.map(|v| v.sqrt() / m.len() as f64);
            Ok(Stat::within((mean, se), Some(a[0] - a[1]), Some(a[0] + a[1])))
        },
    },
    Def {
        name: "collapse",
        arity: (1, 1),
        signature: "collapse(rel)",
        eval: |s, a| Ok(Stat::within(collapse(s)?, None, Some(a[0]))),
    },
];

impl Predicate {
    /// Parses `name` or `name(a, b, ...)` and checks it against the registry.
    pub fn parse(text: &str) -> Result<Self, String> {
        let t = text.trim();
        let (name, args) = match t.split_once('(') {
            None => (t, vec![]),
            Some((name, rest)) => {
                let inner = rest.strip_suffix(')').ok_or_else(|| format!("`{t}`: missing closing parenthesis"))?;
                let args = inner
                    .split(',')
                    .map(str::trim)
                    .filter(|a| !a.is_empty())
                    .map(|a| match a.parse::<f64>() {
                        Ok(v) if v.is_finite() => Ok(v),
                        _ => Err(format!("`{t}`: argument `{a}` is not a finite number")),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                (name.trim(), args)
            }
        };
        let def = REGISTRY.iter().find(|d| d.name == name).ok_or_else(|| {
            let known: Vec<_> = REGISTRY.iter().map(|d| d.name).collect();
            format!("unknown predicate `{name}` (known: {})", known.join(", "))
        })?;
        if args.len() < def.arity.0 || args.len() > def.arity.1 {
            return Err(format!("`{t}`: expected {}, got {} argument(s)", def.signature, args.len()));
        }
        if name == "all_within" && args[0] > args[1] {
            return Err(format!("`{t}`: lo > hi"));
        }
        if (name.ends_with("_near") || name == "collapse" || name.starts_with("monotone"))
            && args.last().is_some_and(|&a| a < 0.0)
        {
            return Err(format!("`{t}`: the tolerance must be non-negative"));
        }
        Ok(Self { name: name.into(), args })
    }

    /// Evaluates over `series` (already selected).
    pub fn eval(&self, series: &[&Series]) -> Result<Stat, String> {
        if series.is_empty() {
            return Err("no series selected".into());
        }
        let def = REGISTRY.iter().find(|d| d.name == self.name).expect("parsed predicates are registered");
        (def.eval)(series, &self.args)
    }
}

impl std::fmt::Display for Predicate {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.args.is_empty() {
            write!(f, "{}", self.name)
        } else {
            let a: Vec<String> = self.args.iter().map(|a| a.to_string()).collect();
            write!(f, "{}({})", self.name, a.join(", "))
        }
    }
}

/// The series of `all` selected by `selector`: an exact name, a prefix ending in `*`, or
/// every series for `None`.
pub fn select<'a>(all: &'a [Series], selector: Option<&str>) -> Vec<&'a Series> {
    match selector {
        None => all.iter().collect(),
        Some(sel) => match sel.strip_suffix('*') {
            Some(prefix) => all.iter().filter(|s| s.name.starts_with(prefix)).collect(),
            None => all.iter().filter(|s| s.name == sel).collect(),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(name: &str, pts: &[(f64, f64)]) -> Series {
        Series::from_samples(name, "y", pts)
    }

    #[test]
    fn parses_and_rejects() {
        assert_eq!(Predicate::parse("all_below(-0.8)").unwrap().args, vec![-0.8]);
        assert_eq!(Predicate::parse(" monotone_decreasing ").unwrap().args, Vec::<f64>::new());
        assert!(Predicate::parse("max_near(1)").unwrap_err().contains("expected max_near(x, tol)"));
        assert!(Predicate::parse("frobnicate").unwrap_err().contains("unknown predicate"));
        assert!(Predicate::parse("all_below(x)").unwrap_err().contains("not a finite number"));
        assert!(Predicate::parse("all_below(1").unwrap_err().contains("parenthesis"));
        assert!(Predicate::parse("all_within(2, 1)").unwrap_err().contains("lo > hi"));
    }

    #[test]
    fn evaluates() {
        let a = series("t R=20", &[(0.01, 3.0), (0.1, 2.0), (0.2, 1.9)]);
        let b = series("t R=40", &[(0.01, 3.1), (0.1, 2.1)]);
        let all = vec![a.clone(), b.clone()];
        let sel = select(&all, Some("t R=*"));
        assert_eq!(sel.len(), 2);
        let p = |t: &str| Predicate::parse(t).unwrap().eval(&sel).unwrap();
        assert!(p("monotone_decreasing").holds);
        assert!(!p("monotone_increasing").holds);
        assert!(p("all_below(3.2)").holds && !p("all_below(3.0)").holds);
        assert!(p("max_near(3.1, 0.01)").holds);
        let c = p("collapse(0.06)");
        assert!(c.holds && (c.value - 0.1 / 2.05).abs() < 1e-12, "{c:?}");
        // One sample per point: no se.
        assert_eq!(c.se, None);
        assert!(Predicate::parse("collapse(0.1)").unwrap().eval(&[&a]).is_err());
        assert_eq!(select(&all, Some("t R=20")).len(), 1);
    }

    #[test]
    fn statistics_carry_the_points_standard_errors() {
        // Two samples per x: se = |a − b|/2.
        let s =
            Series::from_samples("y", "y", &[(1.0, 1.0), (1.0, 1.2), (2.0, 0.9), (2.0, 0.9), (3.0, 0.5), (3.0, 0.7)]);
        let sel = vec![&s];
        let p = |t: &str| Predicate::parse(t).unwrap().eval(&sel).unwrap();
        let m = p("all_below(2)");
        assert!((m.value - 1.1).abs() < 1e-12 && (m.se.unwrap() - 0.1).abs() < 1e-12, "{m:?}");
        // Decreasing everywhere: the largest step is 0.9 − 1.1 = −0.2, se √(0.1² + 0²).
        let d = p("monotone_decreasing");
        assert!((d.value + 0.2).abs() < 1e-12 && (d.se.unwrap() - 0.1).abs() < 1e-12, "{d:?}");
        let n = p("mean_near(0.9, 0.1)");
        assert!((n.se.unwrap() - (0.02f64).sqrt() / 3.0).abs() < 1e-12, "{n:?}");
    }
}
