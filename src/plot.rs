//! Deterministic SVG line charts for the parametric studies.
//!
//! This module owns the picture side of a study: it turns a [`Chart`] (title,
//! axis labels and a list of [`Series`]) into a self-contained SVG document
//! with [`render_svg`]. The charts are committed to git and shown in the
//! README, so the output is byte-identical for identical inputs: every
//! coordinate is an integer pixel, every font size is a whole number, tick
//! labels are printed with a fixed number of decimals, and nothing depends on
//! the fonts installed on the machine or on the network.
//!
//! Drawing is done with [`plotters`] through its SVG backend, built with
//! `default-features = false` and without the `ttf` feature (which would pull
//! in `font-kit` and the system's fontconfig). Without `ttf` or `ab_glyph`,
//! plotters lays text out with a fixed per-character width estimate, and its
//! SVG backend writes each string as a plain `<text>` element with a generic
//! `font-family="sans-serif"`, so no font file is read or embedded; the
//! viewer picks the face.
//!
//! What this module decides itself, rather than leaving to plotters:
//! - tick positions ("nice" steps of 1, 2 or 5 × 10^k, computed with exact
//!   integer tick indices) and the axis range, which is widened to whole
//!   ticks and padded when the data span is zero (a single point, or all
//!   values equal);
//! - tick label formatting (decimals fixed by the tick step);
//! - the palette (Okabe–Ito, colour-blind safe) and the marker shape for
//!   each series, so series stay distinguishable in greyscale too;
//! - the legend, drawn in a column to the right of the plot so it never
//!   covers data;
//! - non-finite points, which are skipped and break the line there.

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use thiserror::Error;

/// Runs `$body` with `$make` bound to a closure that builds the marker
/// element for `$marker` centred at a given coordinate. The element types
/// differ per shape (and plotters' boxed `DynElement` cannot be drawn on a
/// backend that borrows the output string), hence a macro rather than a
/// function returning one type.
macro_rules! with_marker {
    ($marker:expr, $color:expr, |$make:ident| $body:expr) => {{
        let r = MARKER_R;
        let fill = $color.filled();
        match $marker {
            Marker::Circle => {
                let $make = |at| EmptyElement::at(at) + Circle::new((0, 0), r, fill);
                $body
            }
            Marker::Square => {
                let $make = |at| {
                    EmptyElement::at(at) + Rectangle::new([(1 - r, 1 - r), (r - 1, r - 1)], fill)
                };
                $body
            }
            Marker::TriangleUp => {
                let $make = |at| {
                    EmptyElement::at(at)
                        + Polygon::new(vec![(0, -r - 1), (r, r - 1), (-r, r - 1)], fill)
                };
                $body
            }
            Marker::Diamond => {
                let $make = |at| {
                    EmptyElement::at(at)
                        + Polygon::new(vec![(0, -r - 1), (r, 0), (0, r + 1), (-r, 0)], fill)
                };
                $body
            }
            Marker::TriangleDown => {
                let $make = |at| {
                    EmptyElement::at(at)
                        + Polygon::new(vec![(0, r + 1), (r, 1 - r), (-r, 1 - r)], fill)
                };
                $body
            }
            Marker::Cross => {
                let stroke = $color.stroke_width(2);
                let $make = |at| {
                    EmptyElement::at(at)
                        + PathElement::new(vec![(-r, -r), (r, r)], stroke)
                        + PathElement::new(vec![(-r, r), (r, -r)], stroke)
                };
                $body
            }
        }
    }};
}

/// One line of a chart: its points are joined in the order given and each
/// finite point gets a marker. A non-finite point (NaN or ±∞ in either
/// coordinate) is skipped and breaks the line there.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text for this series.
    pub label: String,
    /// `(x, y)` points, drawn in this order.
    pub points: Vec<(f64, f64)>,
}

/// A line chart: title, axis labels, series and the image size in pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Title drawn centred above the plot.
    pub title: String,
    /// Label under the x axis.
    pub x_label: String,
    /// Label beside the y axis (rotated).
    pub y_label: String,
    /// The series, drawn and listed in the legend in this order.
    pub series: Vec<Series>,
    /// Image width in pixels (at least [`MIN_WIDTH_PX`]).
    pub width_px: u32,
    /// Image height in pixels (at least [`MIN_HEIGHT_PX`]).
    pub height_px: u32,
}

/// Why a chart could not be rendered.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum PlotError {
    /// The chart has no series, or none of its points is finite.
    #[error("chart has no finite data points to plot")]
    NoFinitePoints,
    /// The requested image is too small to hold axes, labels and legend.
    #[error(
        "chart size {width_px}x{height_px} px is too small (minimum {MIN_WIDTH_PX}x{MIN_HEIGHT_PX} px)"
    )]
    TooSmall {
        /// Requested width.
        width_px: u32,
        /// Requested height.
        height_px: u32,
    },
    /// The data range of an axis cannot be represented (it overflows `f64`).
    #[error("the {axis} data range is too large to plot")]
    RangeOverflow {
        /// `"x"` or `"y"`.
        axis: &'static str,
    },
    /// The drawing backend reported an error.
    #[error("rendering the chart failed: {0}")]
    Render(String),
}

/// Smallest accepted image width in pixels.
pub const MIN_WIDTH_PX: u32 = 240;
/// Smallest accepted image height in pixels.
pub const MIN_HEIGHT_PX: u32 = 160;

/// Okabe–Ito palette (Okabe & Ito 2008), reordered so the first colours are
/// the most distinct on white; yellow comes last because it is faint on a
/// white background. Series beyond eight reuse colours with a different
/// marker (the marker cycle has six shapes, so the pair repeats only after 24).
const PALETTE: [RGBColor; 8] = [
    RGBColor(0x00, 0x72, 0xB2), // blue
    RGBColor(0xD5, 0x5E, 0x00), // vermillion
    RGBColor(0x00, 0x9E, 0x73), // bluish green
    RGBColor(0xCC, 0x79, 0xA7), // reddish purple
    RGBColor(0xE6, 0x9F, 0x00), // orange
    RGBColor(0x56, 0xB4, 0xE9), // sky blue
    RGBColor(0x00, 0x00, 0x00), // black
    RGBColor(0xF0, 0xE4, 0x42), // yellow
];

const MARKERS: [Marker; 6] = [
    Marker::Circle,
    Marker::Square,
    Marker::TriangleUp,
    Marker::Diamond,
    Marker::TriangleDown,
    Marker::Cross,
];

const GRID_COLOR: RGBColor = RGBColor(0xE0, 0xE0, 0xE0);
const AXIS_COLOR: RGBColor = RGBColor(0x33, 0x33, 0x33);
const TEXT_COLOR: RGBColor = RGBColor(0x00, 0x00, 0x00);
const LEGEND_BORDER: RGBColor = RGBColor(0xBB, 0xBB, 0xBB);

/// plotters' SVG backend writes `font-size = size / 1.24`; these sizes are
/// chosen so that the written value is a whole number (16, 12 and 11 px).
const TITLE_FONT: f64 = 19.84;
const DESC_FONT: f64 = 14.88;
const TICK_FONT: f64 = 13.64;
const LEGEND_FONT: f64 = 14.88;
/// The pixel sizes that the sizes above come out as in the SVG.
const DESC_PX: i32 = 12;
const TICK_PX: i32 = 11;
const LEGEND_PX: i32 = 12;

/// Outer margin around the whole figure, in pixels.
const MARGIN: i32 = 12;
/// Line width of a series, in pixels.
const LINE_WIDTH: u32 = 2;
/// Marker half-size, in pixels.
const MARKER_R: i32 = 4;
/// Length of the line sample in a legend entry.
const LEGEND_SWATCH: i32 = 24;
/// Vertical distance between legend entries.
const LEGEND_ROW: i32 = 18;

/// Render `chart` as a standalone SVG document.
///
/// The output depends only on `chart`: rendering the same chart twice gives
/// the same bytes.
///
/// # Errors
/// [`PlotError::NoFinitePoints`] if there is nothing to plot,
/// [`PlotError::TooSmall`] for an image below [`MIN_WIDTH_PX`] ×
/// [`MIN_HEIGHT_PX`], [`PlotError::RangeOverflow`] if a data range overflows
/// `f64`, and [`PlotError::Render`] if the backend fails.
pub fn render_svg(chart: &Chart) -> Result<String, PlotError> {
    if chart.width_px < MIN_WIDTH_PX || chart.height_px < MIN_HEIGHT_PX {
        return Err(PlotError::TooSmall {
            width_px: chart.width_px,
            height_px: chart.height_px,
        });
    }
    let (x_data, y_data) = data_bounds(&chart.series).ok_or(PlotError::NoFinitePoints)?;

    let width = i32::try_from(chart.width_px).map_err(|_| PlotError::TooSmall {
        width_px: chart.width_px,
        height_px: chart.height_px,
    })?;
    let height = i32::try_from(chart.height_px).map_err(|_| PlotError::TooSmall {
        width_px: chart.width_px,
        height_px: chart.height_px,
    })?;

    // Vertical layout: title on top, tick labels and x label below the plot.
    let title_area = if chart.title.is_empty() { 0 } else { 28 };
    let x_label_area = TICK_PX + DESC_PX + 22;
    let plot_h_estimate = height - 2 * MARGIN - title_area - x_label_area;
    let y_ticks = Ticks::new(y_data, max_intervals(plot_h_estimate, 40), "y")?;
    let y_labels: Vec<String> = y_ticks.values().iter().map(|v| y_ticks.label(*v)).collect();
    let y_label_chars = y_labels
        .iter()
        .map(|s| s.chars().count())
        .max()
        .unwrap_or(1);
    let y_label_area = text_width(y_label_chars, TICK_PX) + DESC_PX + 22;

    // Horizontal layout: legend column on the right, capped at 40 % of the width.
    let legend_chars = chart
        .series
        .iter()
        .map(|s| s.label.chars().count())
        .max()
        .unwrap_or(0);
    let legend_w =
        (16 + LEGEND_SWATCH + 8 + text_width(legend_chars, LEGEND_PX) + 10).min(width * 2 / 5);
    let legend_gap = 16;
    let plot_w_estimate = width - 2 * MARGIN - y_label_area - legend_gap - legend_w;
    let x_ticks = Ticks::new(x_data, max_intervals(plot_w_estimate, 80), "x")?;

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (chart.width_px, chart.height_px))
            .into_drawing_area();
        root.fill(&WHITE).map_err(render_err)?;

        let mut builder = ChartBuilder::on(&root);
        builder
            .margin(MARGIN)
            .margin_right(MARGIN + legend_gap + legend_w)
            .x_label_area_size(x_label_area)
            .y_label_area_size(y_label_area);
        if !chart.title.is_empty() {
            builder.caption(
                &chart.title,
                ("sans-serif", TITLE_FONT).into_font().color(&TEXT_COLOR),
            );
        }
        let mut ctx = builder
            .build_cartesian_2d(NiceAxis(x_ticks), NiceAxis(y_ticks))
            .map_err(render_err)?;

        let x_fmt = |v: &f64| x_ticks.label(*v);
        let y_fmt = |v: &f64| y_ticks.label(*v);
        ctx.configure_mesh()
            .bold_line_style(GRID_COLOR.stroke_width(1))
            .light_line_style(TRANSPARENT)
            .axis_style(AXIS_COLOR.stroke_width(1))
            .label_style(("sans-serif", TICK_FONT).into_font().color(&TEXT_COLOR))
            .axis_desc_style(("sans-serif", DESC_FONT).into_font().color(&TEXT_COLOR))
            .x_desc(chart.x_label.as_str())
            .y_desc(chart.y_label.as_str())
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .draw()
            .map_err(render_err)?;

        for (i, series) in chart.series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let marker = MARKERS[i % MARKERS.len()];
            for run in finite_runs(&series.points) {
                if run.len() >= 2 {
                    ctx.draw_series(LineSeries::new(
                        run.iter().copied(),
                        color.stroke_width(LINE_WIDTH),
                    ))
                    .map_err(render_err)?;
                }
                with_marker!(marker, color, |make| {
                    ctx.draw_series(run.iter().map(|&p| make(p)))
                        .map_err(render_err)?
                });
            }
        }

        // Legend: one row per series, in a bordered box right of the plot.
        let (plot_x, plot_y) = ctx.plotting_area().get_pixel_range();
        if !chart.series.is_empty() {
            let rows = i32::try_from(chart.series.len()).unwrap_or(i32::MAX / LEGEND_ROW);
            let box_x0 = plot_x.end + legend_gap;
            let box_y0 = plot_y.start;
            let box_x1 = box_x0 + legend_w;
            let box_y1 = box_y0.saturating_add(rows.saturating_mul(LEGEND_ROW)) + 8;
            root.draw(&Rectangle::new(
                [(box_x0, box_y0), (box_x1, box_y1)],
                WHITE.filled(),
            ))
            .map_err(render_err)?;
            root.draw(&Rectangle::new(
                [(box_x0, box_y0), (box_x1, box_y1)],
                LEGEND_BORDER.stroke_width(1),
            ))
            .map_err(render_err)?;
            let text_style = ("sans-serif", LEGEND_FONT)
                .into_font()
                .color(&TEXT_COLOR)
                .pos(Pos::new(HPos::Left, VPos::Center));
            let mut y = box_y0 + 4 + LEGEND_ROW / 2;
            for (i, series) in chart.series.iter().enumerate() {
                let color = PALETTE[i % PALETTE.len()];
                let marker = MARKERS[i % MARKERS.len()];
                let sx = box_x0 + 8;
                root.draw(&PathElement::new(
                    vec![(sx, y), (sx + LEGEND_SWATCH, y)],
                    color.stroke_width(LINE_WIDTH),
                ))
                .map_err(render_err)?;
                with_marker!(marker, color, |make| {
                    root.draw(&make((sx + LEGEND_SWATCH / 2, y)))
                        .map_err(render_err)?
                });
                root.draw(&Text::new(
                    series.label.as_str(),
                    (sx + LEGEND_SWATCH + 8, y),
                    text_style.clone(),
                ))
                .map_err(render_err)?;
                y += LEGEND_ROW;
            }
        }

        root.present().map_err(render_err)?;
    }
    Ok(svg)
}

fn render_err<E: std::fmt::Display>(err: E) -> PlotError {
    PlotError::Render(err.to_string())
}

/// Estimated width of `chars` characters at `font_px` (0.6 em each), rounded up.
fn text_width(chars: usize, font_px: i32) -> i32 {
    let chars = i32::try_from(chars).unwrap_or(i32::MAX / 8).min(1000);
    (chars * font_px * 3 + 4) / 5
}

/// How many tick intervals fit along `axis_px` pixels with at least
/// `px_per_interval` each, between 2 and 10.
fn max_intervals(axis_px: i32, px_per_interval: i32) -> i64 {
    i64::from((axis_px / px_per_interval).clamp(2, 10))
}

/// The marker shape of a series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Marker {
    Circle,
    Square,
    TriangleUp,
    Diamond,
    TriangleDown,
    Cross,
}

fn is_finite_point(&(x, y): &(f64, f64)) -> bool {
    x.is_finite() && y.is_finite()
}

/// The maximal runs of consecutive finite points, in order.
fn finite_runs(points: &[(f64, f64)]) -> impl Iterator<Item = &[(f64, f64)]> {
    points
        .split(|p| !is_finite_point(p))
        .filter(|run| !run.is_empty())
}

/// `((x_min, x_max), (y_min, y_max))` over all finite points, or `None` if
/// there is none.
fn data_bounds(series: &[Series]) -> Option<((f64, f64), (f64, f64))> {
    let mut finite = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| is_finite_point(p));
    let &(x0, y0) = finite.next()?;
    Some(
        finite.fold(((x0, x0), (y0, y0)), |((xl, xh), (yl, yh)), &(x, y)| {
            ((xl.min(x), xh.max(x)), (yl.min(y), yh.max(y)))
        }),
    )
}

/// Axis ticks at `index * mantissa * 10^exp` for `index` in `first..=last`,
/// with `mantissa` one of 1, 2, 5. Keeping the step as integers makes the
/// tick values exact (0.3, not 0.30000000000000004) and their labels stable.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ticks {
    first: i64,
    last: i64,
    mantissa: i64,
    exp: i32,
}

impl Ticks {
    /// Nice ticks covering `(lo, hi)` with at most `max_intervals` steps (at
    /// least 2). A zero (or vanishing) span is padded first.
    fn new(
        (lo, hi): (f64, f64),
        max_intervals: i64,
        axis: &'static str,
    ) -> Result<Self, PlotError> {
        let overflow = PlotError::RangeOverflow { axis };
        let (lo, hi) = pad_degenerate(lo, hi);
        let span = hi - lo;
        if !span.is_finite() || span <= 0.0 {
            return Err(overflow);
        }
        let max_intervals = max_intervals.max(2);
        let raw = span / max_intervals as f64;
        // Start one decade below the estimate so a last-ulp difference in
        // `log10` cannot change the result: steps below `raw` never fit, so
        // the smallest fitting candidate is the same either way.
        let exp0 = raw.log10().floor() as i32 - 1;
        for exp in exp0..=exp0 + 4 {
            for mantissa in [1_i64, 2, 5] {
                let step = mantissa as f64 * pow10(exp);
                if !step.is_finite() || step <= 0.0 {
                    return Err(overflow);
                }
                // A small tolerance keeps 0.3 / 0.1 = 2.9999999999999996
                // from adding a spurious extra tick.
                let first = (lo / step + 1e-9).floor();
                let last = (hi / step - 1e-9).ceil();
                if first.abs() >= 1e15 || last.abs() >= 1e15 {
                    continue;
                }
                if (last - first) as i64 <= max_intervals {
                    let ticks = Ticks {
                        first: first as i64,
                        last: (last as i64).max(first as i64 + 1),
                        mantissa,
                        exp,
                    };
                    return if ticks.lo().is_finite() && ticks.hi().is_finite() {
                        Ok(ticks)
                    } else {
                        Err(overflow)
                    };
                }
            }
        }
        Err(overflow)
    }

    fn value(&self, index: i64) -> f64 {
        let n = (index * self.mantissa) as f64;
        if self.exp >= 0 {
            n * pow10(self.exp)
        } else {
            n / pow10(-self.exp)
        }
    }

    fn lo(&self) -> f64 {
        self.value(self.first)
    }

    fn hi(&self) -> f64 {
        self.value(self.last)
    }

    fn values(&self) -> Vec<f64> {
        (self.first..=self.last).map(|i| self.value(i)).collect()
    }

    /// Decimal places needed to print every tick exactly.
    fn decimals(&self) -> usize {
        usize::try_from(-self.exp).unwrap_or(0)
    }

    /// Use scientific notation when plain decimals would be unwieldy.
    fn scientific(&self) -> bool {
        let magnitude = self.lo().abs().max(self.hi().abs());
        self.exp <= -5 || magnitude >= 1e7
    }

    /// The tick label for `v`, with a precision fixed by the step.
    fn label(&self, v: f64) -> String {
        // Avoid printing "-0".
        let v = if v == 0.0 { 0.0 } else { v };
        if self.scientific() {
            let magnitude = self.lo().abs().max(self.hi().abs());
            // Significant digits: from the largest tick down to the step.
            let top = decade(magnitude);
            let digits = usize::try_from(top - self.exp).unwrap_or(0).min(15);
            format!("{v:.digits$e}")
        } else {
            format!("{v:.*}", self.decimals())
        }
    }
}

/// A linear f64 axis over `ticks.lo()..ticks.hi()` whose grid lines and
/// labels sit exactly at the nice ticks (plotters' own `WithKeyPoints`
/// wrapper cannot be combined with a custom label formatter for `f64`).
struct NiceAxis(Ticks);

impl Ranged for NiceAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let (lo, hi) = (self.0.lo(), self.0.hi());
        let fraction = (value - lo) / (hi - lo);
        let length = f64::from(limit.1) - f64::from(limit.0);
        // `as` saturates (and maps NaN to 0), so this cannot panic.
        limit.0.saturating_add((fraction * length).round() as i32)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.0.values()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.0.lo()..self.0.hi()
    }
}

/// The `k` with `10^k <= v < 10^(k+1)` for a finite `v > 0` (0 otherwise),
/// checked against [`pow10`] so that a last-bit error in `log10` at an exact
/// power of ten cannot change the result.
fn decade(v: f64) -> i32 {
    if !(v.is_finite() && v > 0.0) {
        return 0;
    }
    let mut k = v.log10().floor() as i32;
    if pow10(k) > v {
        k -= 1;
    } else if pow10(k + 1) <= v {
        k += 1;
    }
    k
}

/// 10^exp, by repeated exact multiplication (10^k is exact up to 10^22),
/// rather than `powi`, whose last bit may differ between platforms.
fn pow10(exp: i32) -> f64 {
    let mut p = 1.0_f64;
    for _ in 0..exp.unsigned_abs() {
        p *= 10.0;
    }
    if exp < 0 { 1.0 / p } else { p }
}

/// Widen a zero or vanishing span (one point, or all values equal) to a
/// visible range around its centre: ±10 % of the value, or ±1 around zero.
fn pad_degenerate(lo: f64, hi: f64) -> (f64, f64) {
    let scale = lo.abs().max(hi.abs());
    if hi - lo > scale * 1e-9 {
        return (lo, hi);
    }
    let centre = lo / 2.0 + hi / 2.0;
    let pad = if centre == 0.0 {
        1.0
    } else {
        centre.abs() * 0.1
    };
    (centre - pad, centre + pad)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(label: &str, points: &[(f64, f64)]) -> Series {
        Series {
            label: label.to_owned(),
            points: points.to_vec(),
        }
    }

    fn chart(series: Vec<Series>) -> Chart {
        Chart {
            title: "Lift vs sail angle".to_owned(),
            x_label: "angle of attack [deg]".to_owned(),
            y_label: "lift [N]".to_owned(),
            series,
            width_px: 640,
            height_px: 400,
        }
    }

    /// Checks that every tag is closed in order; text is escaped by the
    /// backend, so a bare `<` only ever starts a tag.
    fn assert_balanced(svg: &str) {
        let mut stack: Vec<String> = Vec::new();
        let mut rest = svg;
        while let Some(start) = rest.find('<') {
            let after = &rest[start + 1..];
            let end = after.find('>').expect("unterminated tag");
            let tag = &after[..end];
            rest = &after[end + 1..];
            if tag.starts_with('?') || tag.starts_with('!') {
                continue;
            }
            if let Some(name) = tag.strip_prefix('/') {
                let open = stack.pop().expect("closing tag without opening tag");
                assert_eq!(open, name.trim(), "mismatched closing tag");
            } else if !tag.ends_with('/') {
                let name = tag.split_whitespace().next().expect("empty tag");
                stack.push(name.to_owned());
            }
        }
        assert!(stack.is_empty(), "unclosed tags: {stack:?}");
    }

    fn sample_chart() -> Chart {
        chart(vec![
            series(
                "flat sail",
                &[(0.0, 0.0), (5.0, 1.2), (10.0, 2.1), (15.0, 2.6)],
            ),
            series(
                "cambered <10%> & twisted",
                &[(0.0, 0.4), (5.0, 1.9), (10.0, 3.0)],
            ),
            series("third", &[(2.0, -0.5), (12.0, 1.0)]),
        ])
    }

    #[test]
    fn svg_is_well_formed_and_has_title_and_labels() {
        let c = sample_chart();
        let svg = render_svg(&c).expect("renders");
        assert!(svg.starts_with("<svg"), "{}", &svg[..40.min(svg.len())]);
        assert!(svg.trim_end().ends_with("</svg>"));
        assert_balanced(&svg);
        assert!(svg.contains("Lift vs sail angle"));
        assert!(svg.contains("angle of attack [deg]"));
        assert!(svg.contains("lift [N]"));
        assert!(svg.contains("flat sail"));
        assert!(svg.contains("cambered &lt;10%&gt; &amp; twisted"));
        assert!(svg.contains("third"));
        assert!(svg.contains("font-family=\"sans-serif\""));
        // Palette colours of the three series.
        for hex in ["#0072B2", "#D55E00", "#009E73"] {
            assert!(svg.contains(hex), "missing colour {hex}");
        }
    }

    #[test]
    fn numbers_in_svg_have_fixed_precision() {
        let svg = render_svg(&sample_chart()).expect("renders");
        // font sizes are whole pixels
        for size in svg.split("font-size=\"").skip(1) {
            let value = &size[..size.find('"').expect("closed attribute")];
            assert!(value.parse::<u32>().is_ok(), "font-size {value}");
        }
        // Every number inside an attribute has at most two decimals.
        for attr in svg.split("=\"").skip(1) {
            let value = &attr[..attr.find('"').expect("closed attribute")];
            for token in value.split(|c: char| !(c.is_ascii_digit() || c == '.')) {
                if let Some((_, frac)) = token.split_once('.') {
                    assert!(frac.len() <= 2, "long number {token} in {value}");
                }
            }
        }
    }

    #[test]
    fn rendering_is_deterministic() {
        let c = sample_chart();
        let a = render_svg(&c).expect("renders");
        let b = render_svg(&c.clone()).expect("renders");
        assert_eq!(a, b);
    }

    #[test]
    fn ticks_are_nice_and_span_the_data() {
        let cases = [
            (0.0, 15.0),
            (0.0, 1.0),
            (-0.37, 0.81),
            (123.4, 987.6),
            (1e-3, 7e-3),
            (-5e6, 2e6),
            (0.1, 0.3),
            (2.5, 2.5),
            (0.0, 0.0),
            (-1e-12, 1e-12),
        ];
        for &(lo, hi) in &cases {
            for max in [2, 5, 10] {
                let t = Ticks::new((lo, hi), max, "y").expect("ticks");
                assert!([1, 2, 5].contains(&t.mantissa), "{lo}..{hi}: {t:?}");
                let values = t.values();
                assert!(values.len() >= 2 && values.len() as i64 <= max + 1, "{t:?}");
                let first = values[0];
                let last = values[values.len() - 1];
                assert!(
                    first <= lo && last >= hi,
                    "{lo}..{hi} not inside {values:?}"
                );
                // Widened by less than one step on each side.
                let step = values[1] - values[0];
                if hi > lo {
                    assert!(lo - first < step * 1.000001 && last - hi < step * 1.000001);
                }
                // Evenly spaced.
                for w in values.windows(2) {
                    assert!(((w[1] - w[0]) - step).abs() <= step * 1e-9);
                }
            }
        }
        let t = Ticks::new((0.0, 15.0), 5, "x").expect("ticks");
        assert_eq!(t.values(), vec![0.0, 5.0, 10.0, 15.0]);
        let t = Ticks::new((0.1, 0.3), 10, "x").expect("ticks");
        assert_eq!(
            t.values(),
            vec![
                0.1, 0.12, 0.14, 0.16, 0.18, 0.2, 0.22, 0.24, 0.26, 0.28, 0.3
            ]
        );
        let labels: Vec<String> = t.values().iter().map(|v| t.label(*v)).collect();
        assert_eq!(labels[0], "0.10");
        assert_eq!(labels[10], "0.30");
    }

    #[test]
    fn tick_labels_appear_in_svg() {
        let c = chart(vec![series("a", &[(0.0, 0.0), (15.0, 2.6)])]);
        let svg = render_svg(&c).expect("renders");
        // x: 0..15 in steps of 5 or 2; both include 0 and 10.
        assert!(svg.contains("\n10\n"), "x tick 10 missing");
        assert!(svg.contains("\n0\n") || svg.contains("\n0.0\n"));
        // y: 0..3 or so, with labels such as 0.5 or 1.0.
        assert!(svg.contains("\n1.0\n") || svg.contains("\n1\n"));
    }

    #[test]
    fn single_point_and_flat_series_are_padded() {
        let one = chart(vec![series("one", &[(3.0, 7.0)])]);
        let svg = render_svg(&one).expect("single point renders");
        assert_balanced(&svg);
        assert!(svg.contains("<circle"));

        let flat = chart(vec![series("flat", &[(0.0, 2.0), (1.0, 2.0), (2.0, 2.0)])]);
        let svg = render_svg(&flat).expect("flat series renders");
        assert_balanced(&svg);
        let zero = chart(vec![series("zero", &[(0.0, 0.0), (1.0, 0.0)])]);
        render_svg(&zero).expect("all-zero series renders");

        let (lo, hi) = pad_degenerate(2.0, 2.0);
        assert!(lo < 2.0 && hi > 2.0);
        assert_eq!(pad_degenerate(0.0, 0.0), (-1.0, 1.0));
    }

    #[test]
    fn non_finite_points_are_skipped_and_break_the_line() {
        let c = chart(vec![series(
            "gappy",
            &[
                (0.0, 0.0),
                (1.0, 1.0),
                (2.0, f64::NAN),
                (3.0, 3.0),
                (f64::INFINITY, 1.0),
                (4.0, 4.0),
                (5.0, 5.0),
            ],
        )]);
        let svg = render_svg(&c).expect("renders");
        assert_balanced(&svg);
        // Runs [0,1], [3], [4,5]: two polylines (+ the legend swatch), five
        // data markers (+ one in the legend).
        let series_lines = svg.matches("stroke=\"#0072B2\" stroke-width=\"2\"").count();
        assert_eq!(series_lines, 3, "{svg}");
        assert_eq!(svg.matches("<circle").count(), 6);
        assert!(!svg.to_lowercase().contains("nan"));
        assert!(!svg.contains("inf"));

        let runs: Vec<usize> = finite_runs(&c.series[0].points).map(<[_]>::len).collect();
        assert_eq!(runs, vec![2, 1, 2]);
        assert_eq!(data_bounds(&c.series), Some(((0.0, 5.0), (0.0, 5.0))));
    }

    #[test]
    fn empty_charts_are_errors() {
        assert_eq!(render_svg(&chart(vec![])), Err(PlotError::NoFinitePoints));
        assert_eq!(
            render_svg(&chart(vec![series("empty", &[])])),
            Err(PlotError::NoFinitePoints)
        );
        assert_eq!(
            render_svg(&chart(vec![series(
                "nan",
                &[(f64::NAN, 1.0), (1.0, f64::NEG_INFINITY)]
            )])),
            Err(PlotError::NoFinitePoints)
        );
    }

    #[test]
    fn bad_sizes_and_ranges_are_errors() {
        let mut c = sample_chart();
        c.width_px = 10;
        assert!(matches!(render_svg(&c), Err(PlotError::TooSmall { .. })));
        let huge = chart(vec![series("huge", &[(0.0, -1e308), (1.0, 1e308)])]);
        assert_eq!(
            render_svg(&huge),
            Err(PlotError::RangeOverflow { axis: "y" })
        );
    }

    #[test]
    fn ten_series_get_distinct_styles_and_legend_entries() {
        let many: Vec<Series> = (0..10)
            .map(|i| {
                let k = f64::from(i);
                series(
                    &format!("case {i}"),
                    &[(0.0, k), (1.0, k + 0.5), (2.0, k * 1.5)],
                )
            })
            .collect();
        let styles: Vec<(RGBColor, Marker)> = (0..10)
            .map(|i| (PALETTE[i % PALETTE.len()], MARKERS[i % MARKERS.len()]))
            .collect();
        for (i, a) in styles.iter().enumerate() {
            for b in &styles[i + 1..] {
                assert!(a != b, "two series share colour and marker");
            }
        }
        let svg = render_svg(&chart(many)).expect("renders");
        assert_balanced(&svg);
        for i in 0..10 {
            assert!(svg.contains(&format!("case {i}")));
        }
    }

    #[test]
    fn scientific_labels_for_extreme_magnitudes() {
        let t = Ticks::new((0.0, 3e-6), 5, "y").expect("ticks");
        assert!(t.label(t.hi()).contains('e'));
        let t = Ticks::new((0.0, 4e9), 5, "y").expect("ticks");
        assert_eq!(t.label(0.0), "0e0");
        assert_eq!(t.label(1e9), "1e9");
        assert_eq!(decade(1e9), 9);
        assert_eq!(decade(999.0), 2);
        assert_eq!(decade(1e-3), -3);
        assert_eq!(decade(0.0), 0);
    }
}
