//! SVG plots of a case's outcome (plotters, SVG backend only): every series as a line through
//! its points with a marker at each and ± 1 se error bars where the points have an se; every
//! curve as a line without markers, or as dots where the curve is a scatter or a set of
//! positions (the `dots` of a [`crate::harness::Curve`]). The legend sits in its own panel to
//! the right of the data area, so it never covers data.

use crate::harness::{Bar, BarChart, HarnessError, Outcome, Series};
use plotters::coord::combinators::{BindKeyPoints, IntoLogRange};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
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

/// Marker shapes, cycled with the colours (circle, square, triangle, diamond, cross).
const SHAPES: usize = 5;

/// Legend text size (px), line height (px), and the characters of a legend line before it wraps.
const LEGEND_FONT: u32 = 14;
const LEGEND_LINE: i32 = 17;
const LEGEND_CHARS: usize = 32;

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
fn drawn(outcome: &Outcome) -> impl Iterator<Item = &Series> {
    let only = &outcome.plot.series;
    outcome.series.iter().filter(move |s| only.is_empty() || only.contains(&s.name))
}

/// Whether `(x, y)` can be placed on the axes (finite, and positive on a log axis).
fn placeable(x: f64, y: f64, log_x: bool, log_y: bool) -> bool {
    x.is_finite() && y.is_finite() && (!log_x || x > 0.0) && (!log_y || y > 0.0)
}

/// The data's extent, error bars included (on a log axis only positive values count, and a bar
/// that reaches zero or below counts by its mean).
fn bounds(outcome: &Outcome, log_x: bool, log_y: bool) -> Option<((f64, f64), (f64, f64))> {
    let mut xs = vec![];
    let mut ys = vec![];
    let mut add = |x: f64, y: f64| {
        if placeable(x, y, log_x, log_y) {
            xs.push(x);
            ys.push(y);
        }
    };
    for s in drawn(outcome) {
        for p in &s.points {
            let e = p.se.filter(|e| e.is_finite()).unwrap_or(0.0);
            add(p.x, p.mean);
            add(p.x, p.mean + e);
            add(p.x, p.mean - e);
        }
    }
    for c in &outcome.curves {
        for (x, y) in c.x.iter().zip(&c.y) {
            add(*x, *y);
        }
    }
    let span = |v: &[f64]| {
        let (lo, hi) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        (lo <= hi).then_some((lo, hi))
    };
    Some((span(&xs)?, span(&ys)?))
}

/// Tick positions on a log axis over `[lo, hi]` (lo > 0): 1, 2, 5 × 10^k over up to three
/// decades, 10^k over up to eight, every n-th decade beyond; 1 … 9 × 10^k where that leaves
/// fewer than three ticks.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let decades = (hi / lo).log10();
    let pick = |mantissas: &[f64], every: i32| {
        let mut t = vec![];
        let mut k = lo.log10().floor() as i32;
        while 10f64.powi(k) <= hi {
            if k.rem_euclid(every) == 0 {
                for m in mantissas {
                    let v = m * 10f64.powi(k);
                    if v >= lo && v <= hi {
                        t.push(v);
                    }
                }
            }
            k += 1;
        }
        t
    };
    let t = if decades <= 3.0 {
        pick(&[1.0, 2.0, 5.0], 1)
    } else if decades <= 8.0 {
        pick(&[1.0], 1)
    } else {
        pick(&[1.0], (decades / 8.0).ceil() as i32)
    };
    if t.len() >= 3 {
        t
    } else {
        pick(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0], 1)
    }
}

/// What one legend line stands for.
#[derive(Clone, Copy)]
enum Glyph {
    /// A series: a line with a marker of this shape.
    Series(usize),
    /// A curve drawn as a line.
    Line,
    /// A curve drawn as dots.
    Dots,
}

/// A legend entry: its text (wrapped into lines), colour and glyph.
struct LegendEntry {
    lines: Vec<String>,
    colour: RGBColor,
    glyph: Glyph,
}

/// `text` in lines of at most [`LEGEND_CHARS`] characters, broken at spaces; at most two lines,
/// the second cut with `…`.
fn wrap(text: &str) -> Vec<String> {
    let mut lines: Vec<String> = vec![];
    let mut cur = String::new();
    for word in text.split(' ') {
        let len = cur.chars().count() + word.chars().count() + usize::from(!cur.is_empty());
        if !cur.is_empty() && len > LEGEND_CHARS {
            lines.push(std::mem::take(&mut cur));
        }
        if !cur.is_empty() {
            cur.push(' ');
        }
        cur.push_str(word);
    }
    lines.push(cur);
    if lines.len() > 2 {
        let rest = lines[1..].join(" ");
        lines.truncate(1);
        lines.push(rest);
    }
    for l in &mut lines {
        if l.chars().count() > LEGEND_CHARS + 6 {
            *l = l.chars().take(LEGEND_CHARS + 5).collect::<String>() + "…";
        }
    }
    lines
}

fn legend_entries(outcome: &Outcome) -> Vec<LegendEntry> {
    let mut out: Vec<LegendEntry> = drawn(outcome)
        .enumerate()
        .map(|(k, s)| LegendEntry { lines: wrap(&s.name), colour: colour(k), glyph: Glyph::Series(shape(k)) })
        .collect();
    let n = out.len();
    for (k, c) in outcome.curves.iter().enumerate() {
        let glyph = if c.dots { Glyph::Dots } else { Glyph::Line };
        out.push(LegendEntry { lines: wrap(&c.name), colour: colour(n + k), glyph });
    }
    out
}

fn colour(k: usize) -> RGBColor {
    COLOURS[k % COLOURS.len()]
}

/// The marker shape of series `k`: cycled with the colours, shifted once per round of
/// colours so that no colour–shape pair repeats within fifty series.
fn shape(k: usize) -> usize {
    (k + k / COLOURS.len()) % SHAPES
}

/// Draws `outcome` into the SVG file `path`; `false` if there is nothing to draw.
pub fn draw(path: &Path, title: &str, outcome: &Outcome) -> Result<bool, HarnessError> {
    let (want_log_x, want_log_y) = (outcome.plot.log_x, outcome.plot.log_y);
    let Some(((mut x0, mut x1), (mut y0, mut y1))) = bounds(outcome, want_log_x, want_log_y) else {
        return Ok(false);
    };
    if outcome.plot.square {
        // One scale on both axes: widen the narrower range about its centre.
        let half = 0.5 * (x1 - x0).max(y1 - y0);
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        (x0, x1, y0, y1) = (cx - half, cx + half, cy - half, cy + half);
    }
    let io = |e: String| HarnessError::Io { path: path.into(), reason: e };
    let log_x = want_log_x && x0 > 0.0;
    let log_y = want_log_y && y0 > 0.0;
    let legend = legend_entries(outcome);
    let plot = if outcome.plot.square { (600, 600) } else { (720, 480) };
    let widest = legend.iter().flat_map(|e| &e.lines).map(|l| l.chars().count()).max().unwrap_or(0);
    let legend_w = if legend.is_empty() { 0 } else { 48 + (widest as f64 * 0.5 * LEGEND_FONT as f64).ceil() as u32 };
    let legend_h = 40 + legend.iter().map(|e| e.lines.len() as i32 * LEGEND_LINE + 4).sum::<i32>().max(0) as u32;
    let size = (plot.0 + legend_w, plot.1.max(legend_h));
    let lin = |lo: f64, hi: f64, f: f64| {
        let span = hi - lo;
        let pad = if span <= 1e-12 * hi.abs().max(1.0) { 0.1 * hi.abs().max(1e-12) } else { f * span };
        (lo - pad)..(hi + pad)
    };
    let logr = |lo: f64, hi: f64| {
        let (lo, hi) = (lo / 1.25, hi * 1.25);
        (lo..hi).log_scale().with_key_points(log_ticks(lo, hi))
    };
    let floor_y = if log_y { y0 / 1.25 } else { f64::NEG_INFINITY };
    let frame = Frame { size, plot, title, outcome, legend: &legend, log_x, log_y, floor_y };
    let mut svg = String::new();
    let res = match (log_x, log_y) {
        (true, true) => render(&mut svg, &frame, logr(x0, x1), logr(y0, y1)),
        (true, false) => render(&mut svg, &frame, logr(x0, x1), lin(y0, y1, 0.06)),
        (false, true) => render(&mut svg, &frame, lin(x0, x1, 0.04), logr(y0, y1)),
        (false, false) => render(&mut svg, &frame, lin(x0, x1, 0.04), lin(y0, y1, 0.06)),
    };
    res.map_err(io)?;
    // Rendered to memory, then written atomically: an interrupted report leaves no half figure.
    crate::harness::cache::write_atomic(path, &svg)?;
    Ok(true)
}

/// Everything [`render`] needs besides the axes' ranges.
struct Frame<'a> {
    size: (u32, u32),
    plot: (u32, u32),
    title: &'a str,
    outcome: &'a Outcome,
    legend: &'a [LegendEntry],
    log_x: bool,
    log_y: bool,
    /// The lowest value a bar may reach (the bottom of a log axis).
    floor_y: f64,
}

/// Binds `$m` to a function from a position to a marker of `$shape` (backend-pixel offsets
/// around the position), then evaluates `$body`: one expansion per shape, since each shape is
/// its own element type.
macro_rules! with_marker {
    ($shape:expr, $style:expr, |$m:ident| $body:expr) => {{
        let st: ShapeStyle = $style;
        match $shape % SHAPES {
            0 => {
                let $m = |p| EmptyElement::at(p) + Circle::new((0, 0), 4, st);
                $body
            }
            1 => {
                let $m = |p| EmptyElement::at(p) + Rectangle::new([(-3, -3), (4, 4)], st);
                $body
            }
            2 => {
                let $m = |p| EmptyElement::at(p) + TriangleMarker::new((0, 0), 5, st);
                $body
            }
            3 => {
                let $m = |p| EmptyElement::at(p) + Polygon::new(vec![(0, -5), (5, 0), (0, 5), (-5, 0)], st);
                $body
            }
            _ => {
                let $m = |p| EmptyElement::at(p) + Cross::new((0, 0), 4, st.stroke_width(2));
                $body
            }
        }
    }};
}

fn render<X, Y>(svg: &mut String, f: &Frame, xr: X, yr: Y) -> Result<(), String>
where
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let (log_x, log_y, outcome) = (f.log_x, f.log_y, f.outcome);
    let e = |x: &dyn std::fmt::Debug| format!("{x:?}");
    let root = SVGBackend::with_string(svg, f.size).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let (plot_area, legend_area) = root.split_horizontally(f.plot.0);
    let (plot_area, _) = plot_area.split_vertically(f.plot.1);
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(f.title, ("sans-serif", 17))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(72)
        .build_cartesian_2d(xr, yr)
        .map_err(|x| e(&x))?;
    chart
        .configure_mesh()
        .x_desc(outcome.plot.x_label.as_str())
        .y_desc(outcome.plot.y_label.as_str())
        .x_label_formatter(&|v| if log_x { tick_log(*v) } else { tick(*v) })
        .y_label_formatter(&|v| if log_y { tick_log(*v) } else { tick(*v) })
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .bold_line_style(BLACK.mix(0.08))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|x| e(&x))?;
    let n_drawn = drawn(outcome).count();
    // Curves first, under the data.
    for (k, cv) in outcome.curves.iter().enumerate() {
        let c = colour(k + n_drawn);
        let xy: Vec<(f64, f64)> =
            cv.x.iter().copied().zip(cv.y.iter().copied()).filter(|&(x, y)| placeable(x, y, log_x, log_y)).collect();
        if cv.dots {
            chart.draw_series(xy.iter().map(|&p| Circle::new(p, 2, c.filled()))).map_err(|x| e(&x))?;
        } else {
            chart.draw_series(LineSeries::new(xy, c.stroke_width(2))).map_err(|x| e(&x))?;
        }
    }
    for (k, s) in drawn(outcome).enumerate() {
        let c = colour(k);
        let pts: Vec<(f64, f64)> =
            s.points.iter().map(|p| (p.x, p.mean)).filter(|&(x, y)| placeable(x, y, log_x, log_y)).collect();
        chart.draw_series(LineSeries::new(pts.iter().copied(), c.mix(0.8).stroke_width(1))).map_err(|x| e(&x))?;
        // ± 1 se bars with caps (plotters' ErrorBar needs a feature we do not enable).
        let bars: Vec<(f64, f64, f64)> = s
            .points
            .iter()
            .filter(|p| placeable(p.x, p.mean, log_x, log_y))
            .filter_map(|p| p.se.filter(|se| *se > 0.0 && se.is_finite()).map(|se| (p.x, p.mean, se)))
            .map(|(x, m, se)| (x, (m - se).max(f.floor_y), m + se))
            .collect();
        let bar = c.stroke_width(1);
        chart
            .draw_series(bars.iter().map(|&(x, lo, hi)| PathElement::new(vec![(x, lo), (x, hi)], bar)))
            .map_err(|x| e(&x))?;
        for end in [1, 2] {
            chart
                .draw_series(bars.iter().map(|&(x, lo, hi)| {
                    EmptyElement::at((x, if end == 1 { lo } else { hi })) + PathElement::new(vec![(-3, 0), (3, 0)], bar)
                }))
                .map_err(|x| e(&x))?;
        }
        with_marker!(shape(k), c.filled(), |m| chart.draw_series(pts.iter().map(|&p| m(p))).map(|_| ()))
            .map_err(|x| e(&x))?;
    }
    draw_legend(&legend_area, f.legend).map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    Ok(())
}

/// The bars of `chart` in drawing order: sorted by |value|, largest at the top (a tornado
/// chart), non-finite values left out.
fn tornado_order(chart: &BarChart) -> Vec<&Bar> {
    let mut bars: Vec<&Bar> = chart.bars.iter().filter(|b| b.value.is_finite()).collect();
    bars.sort_by(|a, b| a.value.abs().total_cmp(&b.value.abs()));
    bars
}

/// Draws `chart` as a tornado chart into the SVG file `path`: one horizontal bar per effect,
/// sorted by size (largest at the top), with ± 2 se whiskers (the verdict's interval) and the
/// chart's marks as dashed vertical lines; `false` if there is nothing to draw.
pub fn draw_bars(path: &Path, title: &str, chart: &BarChart) -> Result<bool, HarnessError> {
    let bars = tornado_order(chart);
    if bars.is_empty() {
        return Ok(false);
    }
    let io = |e: String| HarnessError::Io { path: path.into(), reason: e };
    let span = |b: &Bar| {
        let w = 2.0 * b.se.filter(|s| s.is_finite()).unwrap_or(0.0);
        (b.value - w, b.value + w)
    };
    let (mut lo, mut hi) = bars.iter().map(|b| span(b)).fold((0.0f64, 0.0f64), |(a, c), (l, h)| (a.min(l), c.max(h)));
    for (_, m) in &chart.marks {
        if m.is_finite() {
            (lo, hi) = (lo.min(*m), hi.max(*m));
        }
    }
    let pad = 0.06 * (hi - lo).max(1e-12);
    let widest = bars.iter().map(|b| b.label.chars().count()).max().unwrap_or(0);
    let label_w = (widest as f64 * 7.5).ceil() as u32 + 16;
    let size = (720 + label_w, 90 + 26 * bars.len() as u32 + 20 * chart.marks.len() as u32);
    let mut svg = String::new();
    let res = (|| -> Result<(), String> {
        let e = |x: &dyn std::fmt::Debug| format!("{x:?}");
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(&x))?;
        let n = bars.len() as f64;
        let mut c = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 17))
            .margin(12)
            .x_label_area_size(44 + 20 * chart.marks.len() as u32)
            .y_label_area_size(label_w)
            .build_cartesian_2d((lo - pad)..(hi + pad), -0.5..(n - 0.5))
            .map_err(|x| e(&x))?;
        let labels: Vec<String> = bars.iter().map(|b| b.label.clone()).collect();
        c.configure_mesh()
            .x_desc(format!("{} (bars ± 2 se)", chart.quantity))
            .x_label_formatter(&|v| tick(*v))
            .y_labels(bars.len())
            .y_label_formatter(&|v| {
                let k = v.round();
                if (v - k).abs() < 1e-6 && k >= 0.0 {
                    labels.get(k as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .disable_y_mesh()
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .bold_line_style(BLACK.mix(0.08))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(|x| e(&x))?;
        c.draw_series(std::iter::once(PathElement::new(vec![(0.0, -0.5), (0.0, n - 0.5)], BLACK.stroke_width(1))))
            .map_err(|x| e(&x))?;
        for (k, b) in bars.iter().enumerate() {
            let y = k as f64;
            let colour = if b.value >= 0.0 { COLOURS[0] } else { COLOURS[1] };
            c.draw_series(std::iter::once(Rectangle::new(
                [(0.0f64.min(b.value), y - 0.32), (0.0f64.max(b.value), y + 0.32)],
                colour.mix(0.7).filled(),
            )))
            .map_err(|x| e(&x))?;
            let (l, h) = span(b);
            if h > l {
                let st = BLACK.stroke_width(1);
                for seg in
                    [vec![(l, y), (h, y)], vec![(l, y - 0.15), (l, y + 0.15)], vec![(h, y - 0.15), (h, y + 0.15)]]
                {
                    c.draw_series(std::iter::once(PathElement::new(seg, st))).map_err(|x| e(&x))?;
                }
            }
        }
        for (k, (label, m)) in chart.marks.iter().enumerate().filter(|(_, (_, m))| m.is_finite()) {
            let colour = COLOURS[2 + k % (COLOURS.len() - 2)];
            let dash: Vec<(f64, f64)> = vec![(*m, -0.5), (*m, n - 0.5)];
            c.draw_series(DashedLineSeries::new(dash, 6, 4, colour.stroke_width(2))).map_err(|x| e(&x))?;
            let style = TextStyle::from(("sans-serif", 13).into_font()).color(&colour);
            let at = (label_w as i32 + 20, size.1 as i32 - 14 - 20 * (chart.marks.len() - 1 - k) as i32);
            root.draw(&Text::new(format!("- - {label}: {}", tick(*m)), at, style)).map_err(|x| e(&x))?;
        }
        root.present().map_err(|x| e(&x))?;
        Ok(())
    })();
    res.map_err(io)?;
    crate::harness::cache::write_atomic(path, &svg)?;
    Ok(true)
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let text = TextStyle::from(("sans-serif", LEGEND_FONT).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    let mut y = 44;
    for en in entries {
        let c = en.colour;
        let (x0, x1) = (6, 30);
        match en.glyph {
            Glyph::Series(shape) => {
                area.draw(&PathElement::new(vec![(x0, y), (x1, y)], c.mix(0.8).stroke_width(1)))?;
                with_marker!(shape, c.filled(), |m| area.draw(&m(((x0 + x1) / 2, y))))?;
            }
            Glyph::Line => area.draw(&PathElement::new(vec![(x0, y), (x1, y)], c.stroke_width(2)))?,
            Glyph::Dots => {
                for x in [x0 + 4, (x0 + x1) / 2, x1 - 4] {
                    area.draw(&Circle::new((x, y), 2, c.filled()))?;
                }
            }
        }
        for (i, line) in en.lines.iter().enumerate() {
            area.draw(&Text::new(line.clone(), (x1 + 8, y + i as i32 * LEGEND_LINE), text.clone()))?;
        }
        y += en.lines.len() as i32 * LEGEND_LINE + 4;
    }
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

    #[test]
    fn log_ticks_thin_out_over_many_decades() {
        assert_eq!(log_ticks(0.9, 11.0), vec![1.0, 2.0, 5.0, 10.0]);
        assert_eq!(log_ticks(1e-7, 1e-3).len(), 5, "one a decade over up to eight");
        assert!((5..=9).contains(&log_ticks(1e-14, 1e-3).len()), "every other decade beyond");
        assert!(log_ticks(1e-20, 1.0).len() <= 9);
        assert_eq!(log_ticks(1.1, 1.9).len(), 0, "no 1 … 9 inside");
        assert_eq!(log_ticks(1.5, 4.5), vec![2.0, 3.0, 4.0]);
    }

    #[test]
    fn legend_lines_wrap_at_spaces() {
        assert_eq!(wrap("beta rough"), vec!["beta rough"]);
        let w = wrap("Eq 4.3 (Walton) with the fitted parameters, e = 0.70, μ0 = 0.16, β0 = -0.33");
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(w.iter().all(|l| l.chars().count() <= LEGEND_CHARS + 6), "{w:?}");
    }

    #[test]
    fn a_plot_has_lines_error_bars_and_its_legend_beside_the_data() {
        use crate::harness::{Curve, Point};
        let mut o = Outcome::default();
        let pt = |x: f64, mean: f64| Point { x, n: 4, mean, sd: Some(0.2), se: Some(0.1) };
        o.series =
            vec![Series { name: "e rough".into(), quantity: "e".into(), points: vec![pt(1.0, 0.5), pt(2.0, 0.7)] }];
        o.curves = vec![Curve::line("theory", vec![0.0, 3.0], vec![0.4, 0.8])];
        let dir = std::env::temp_dir().join(format!("restitution-plot-{}", std::process::id()));
        let path = dir.join("t.svg");
        assert!(draw(&path, "t", &o).unwrap());
        let svg = std::fs::read_to_string(&path).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        assert!(svg.contains("<polyline"), "series and curves are lines");
        // The legend's text starts right of the 720 px data panel.
        let x_of = |label: &str| {
            let at =
                svg.find(&format!(">\n{label}\n<")).or_else(|| svg.find(&format!(">{label}<"))).expect("legend text");
            let tag = &svg[svg[..at].rfind("<text").unwrap()..at];
            let x = tag.split("x=\"").nth(1).unwrap().split('"').next().unwrap();
            x.parse::<f64>().unwrap()
        };
        assert!(x_of("e rough") > 720.0 && x_of("theory") > 720.0);
    }

    #[test]
    fn a_tornado_chart_puts_the_largest_effect_on_top_with_its_whiskers() {
        use crate::harness::{Bar, BarChart};
        let bar = |label: &str, value: f64| Bar { label: label.into(), value, se: Some(0.05) };
        let chart = BarChart {
            name: "x".into(),
            quantity: "Δ β".into(),
            bars: vec![bar("small", 0.1), bar("large", -0.8), bar("none", f64::NAN), bar("middle", 0.4)],
            marks: vec![("gap".into(), 0.9)],
        };
        let order: Vec<&str> = tornado_order(&chart).iter().map(|b| b.label.as_str()).collect();
        // Drawn bottom to top: the largest |value| last, so at the top; a NaN is left out.
        assert_eq!(order, ["small", "middle", "large"]);
        let dir = std::env::temp_dir().join(format!("restitution-bars-{}", std::process::id()));
        let path = dir.join("b.svg");
        assert!(draw_bars(&path, "t", &chart).unwrap());
        let svg = std::fs::read_to_string(&path).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        for label in ["small", "middle", "large", "gap: 0.9"] {
            assert!(svg.contains(label), "{label} in the chart");
        }
        assert!(svg.matches("<rect").count() >= 4, "three bars and the background");
        let empty = BarChart { name: "y".into(), quantity: "q".into(), bars: vec![bar("n", f64::NAN)], marks: vec![] };
        assert!(!draw_bars(&dir.join("e.svg"), "t", &empty).unwrap(), "nothing to draw");
    }
}
