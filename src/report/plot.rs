//! SVG plots of a case's outcome (plotters, SVG backend only): every series as points
//! with standard-error bars, every curve as a line.

use crate::harness::{HarnessError, Outcome};
use plotters::coord::combinators::{BindKeyPoints, IntoLogRange};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use std::path::Path;

/// Matplotlib's tab10 palette: ten distinguishable colours before any repeats.
const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
];

/// A tick label with at most 4 significant figures and never "-0".
pub fn tick(v: f64) -> String {
    if v == 0.0 || v.abs() < 1e-12 {
        return "0".into();
    }
    let s = format!("{}", crate::harness::round_sig(v, 4));
    if s.starts_with("-0") && s.trim_start_matches(['-', '0', '.']).is_empty() {
        "0".into()
    } else {
        s
    }
}

/// A tick label on a logarithmic axis: as [`tick`] from 10⁻³ to 10⁵, else in scientific
/// notation with at most 3 significant figures (`2.5e-10`), so that many decades stay legible.
pub fn tick_log(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-3..1e5).contains(&a) {
        return tick(v);
    }
    let s = format!("{:.2e}", v);
    let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    format!("{mantissa}e{exponent}")
}

/// The series the plot draws: those named in `plot.series`, or all.
fn drawn(outcome: &Outcome) -> impl Iterator<Item = &crate::harness::Series> {
    let only = &outcome.plot.series;
    outcome.series.iter().filter(move |s| only.is_empty() || only.contains(&s.name))
}

fn bounds(outcome: &Outcome) -> Option<((f64, f64), (f64, f64))> {
    let mut xs = vec![];
    let mut ys = vec![];
    for s in drawn(outcome) {
        for p in &s.points {
            xs.push(p.x);
            let e = p.se.unwrap_or(0.0);
            ys.push(p.mean - e);
            ys.push(p.mean + e);
        }
    }
    for c in &outcome.curves {
        xs.extend(&c.x);
        ys.extend(&c.y);
    }
    let fin = |v: &Vec<f64>| {
        let (lo, hi) = v
            .iter()
            .filter(|x| x.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        (lo <= hi).then_some((lo, hi))
    };
    Some((fin(&xs)?, fin(&ys)?))
}

/// Tick positions 1, 2, 5 × 10^k inside `[lo, hi]` (lo > 0), so that a log axis
/// spanning less than a decade still carries labels.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut t = vec![];
    let mut decade = 10f64.powf(lo.log10().floor());
    while decade <= hi {
        for m in [1.0, 2.0, 5.0] {
            let v = m * decade;
            if v >= lo && v <= hi {
                t.push(v);
            }
        }
        decade *= 10.0;
    }
    t
}

/// Draws `outcome` into the SVG file `path`; `false` if there is nothing to draw.
pub fn draw(path: &Path, title: &str, outcome: &Outcome) -> Result<bool, HarnessError> {
    let Some(((mut x0, mut x1), (mut y0, mut y1))) = bounds(outcome) else { return Ok(false) };
    if outcome.plot.square {
        // One scale on both axes: widen the narrower range about its centre.
        let half = 0.5 * (x1 - x0).max(y1 - y0);
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        (x0, x1, y0, y1) = (cx - half, cx + half, cy - half, cy + half);
    }
    let io = |e: String| HarnessError::Io { path: path.into(), reason: e };
    let log_x = outcome.plot.log_x && x0 > 0.0;
    let log_y = outcome.plot.log_y && y0 > 0.0;
    let mut svg = String::new();
    let size = if outcome.plot.square { (600, 600) } else { (720, 480) };
    let lin = |lo: f64, hi: f64, f: f64| {
        let pad = f * (hi - lo).max(1e-12 * hi.abs().max(1.0));
        (lo - pad)..(hi + pad)
    };
    let logr = |lo: f64, hi: f64| {
        let (lo, hi) = (lo / 1.25, hi * 1.25);
        (lo..hi).log_scale().with_key_points(log_ticks(lo, hi))
    };
    let res = match (log_x, log_y) {
        (true, true) => render(&mut svg, size, title, outcome, logr(x0, x1), logr(y0, y1)),
        (true, false) => render(&mut svg, size, title, outcome, logr(x0, x1), lin(y0, y1, 0.08)),
        (false, true) => render(&mut svg, size, title, outcome, lin(x0, x1, 0.05), logr(y0, y1)),
        (false, false) => render(&mut svg, size, title, outcome, lin(x0, x1, 0.05), lin(y0, y1, 0.08)),
    };
    res.map_err(io)?;
    // Rendered to memory, then written atomically: an interrupted report leaves no half figure.
    crate::harness::cache::write_atomic(path, &svg)?;
    Ok(true)
}

fn render<X, Y>(svg: &mut String, size: (u32, u32), title: &str, outcome: &Outcome, xr: X, yr: Y) -> Result<(), String>
where
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let (log_x, log_y) = (outcome.plot.log_x, outcome.plot.log_y);
    let root = SVGBackend::with_string(svg, size).into_drawing_area();
    let e = |x: &dyn std::fmt::Debug| format!("{x:?}");
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(xr, yr)
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .x_desc(outcome.plot.x_label.as_str())
        .y_desc(outcome.plot.y_label.as_str())
        .x_label_formatter(&|v| if log_x { tick_log(*v) } else { tick(*v) })
        .y_label_formatter(&|v| if log_y { tick_log(*v) } else { tick(*v) })
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|x| e(&x))?;
    let n_drawn = drawn(outcome).count();
    for (k, s) in drawn(outcome).enumerate() {
        let c = COLOURS[k % COLOURS.len()];
        chart
            .draw_series(s.points.iter().map(|p| Circle::new((p.x, p.mean), 4, c.filled())))
            .map_err(|x| e(&x))?
            .label(s.name.as_str())
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
        // Standard-error bars (plotters' ErrorBar needs a feature we do not enable).
        chart
            .draw_series(
                s.points
                    .iter()
                    .filter_map(|p| p.se)
                    .zip(s.points.iter().filter(|p| p.se.is_some()))
                    .map(|(se, p)| PathElement::new(vec![(p.x, p.mean - se), (p.x, p.mean + se)], c.stroke_width(2))),
            )
            .map_err(|x| e(&x))?;
    }
    for (k, cv) in outcome.curves.iter().enumerate() {
        let c = COLOURS[(k + n_drawn) % COLOURS.len()];
        let xy = cv.x.iter().copied().zip(cv.y.iter().copied());
        if cv.dots {
            chart
                .draw_series(xy.map(|p| Circle::new(p, 2, c.filled())))
                .map_err(|x| e(&x))?
                .label(cv.name.as_str())
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, c.filled()));
        } else {
            chart
                .draw_series(LineSeries::new(xy, c.stroke_width(2)))
                .map_err(|x| e(&x))?
                .label(cv.name.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_never_say_minus_zero() {
        assert_eq!(tick(-0.0), "0");
        assert_eq!(tick(-1e-17), "0");
        assert_eq!(tick(0.05), "0.05");
        assert_eq!(tick(123.456), "123.5");
    }

    #[test]
    fn log_ticks_use_exponents_outside_the_readable_decades() {
        assert_eq!(tick_log(1e-10), "1e-10");
        assert_eq!(tick_log(2.5e-7), "2.5e-7");
        assert_eq!(tick_log(0.05), "0.05");
        assert_eq!(tick_log(2e6), "2e6");
    }
}
