//! Layout: where every axis, tick label, legend, colour bar and inset of a
//! figure goes, in image pixels, and the display list that draws it.
//!
//! Every margin is computed from the measured text it has to hold (the
//! bundled font's advance widths, its ascent and descent), so no label is
//! clipped at an edge; the legend goes into an inside corner only where no
//! curve or marker passes, else outside the plot area.

use plotters::style::{FontDesc, FontFamily, FontStyle};

use crate::render::{Prim, Rgb};
use crate::ticks::{self, Tick};
use crate::{FONT_NAME, Figure, Legend, Panel, PlotError, Style};

/// An axis-aligned rectangle in image pixels, y growing downwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub x0: f64,
    /// Top edge.
    pub y0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge.
    pub y1: f64,
}

impl Rect {
    /// Width in pixels.
    pub fn width(&self) -> f64 {
        self.x1 - self.x0
    }
    /// Height in pixels.
    pub fn height(&self) -> f64 {
        self.y1 - self.y0
    }
    /// Whether the point lies inside or on the edge.
    pub fn contains(&self, p: (f64, f64)) -> bool {
        p.0 >= self.x0 && p.0 <= self.x1 && p.1 >= self.y0 && p.1 <= self.y1
    }
    /// Whether `other` lies wholly inside (edges may touch).
    pub fn contains_rect(&self, other: &Rect) -> bool {
        other.x0 >= self.x0 && other.x1 <= self.x1 && other.y0 >= self.y0 && other.y1 <= self.y1
    }
    /// Whether the two rectangles overlap by more than their edges.
    pub fn intersects(&self, other: &Rect) -> bool {
        self.x0 < other.x1 && other.x0 < self.x1 && self.y0 < other.y1 && other.y0 < self.y1
    }
    fn expand(&self, d: f64) -> Rect {
        Rect {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
}

/// Where a line of text hangs from its anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Anchor {
    Start,
    Middle,
    End,
}

/// One line of text as laid out.
#[derive(Clone, Debug, PartialEq)]
pub struct TextBox {
    /// The text.
    pub text: String,
    /// Font size in pixels (ascent plus descent of the bundled font).
    pub size: f64,
    /// The box the text's ink can cover.
    pub rect: Rect,
    /// Whether the text runs upwards (a y-axis title).
    pub vertical: bool,
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) anchor: Anchor,
    pub(crate) color: Rgb,
}

/// The bundled font's ascent and descent per unit of size.
const ASC: f64 = 0.80;
const DESC: f64 = 0.21;
/// Where the middle of a digit sits above its baseline, per unit of size.
const MID: f64 = 0.31;

/// The advance width of `text` at `size` in the bundled font.
pub(crate) fn text_width(text: &str, size: f64) -> f64 {
    crate::ensure_font();
    // Measured eight times larger: the font reports whole pixels.
    FontDesc::new(FontFamily::Name(FONT_NAME), size * 8.0, FontStyle::Normal)
        .box_size(text)
        .map(|(w, _)| w as f64 / 8.0)
        .unwrap_or(0.62 * size * text.chars().count() as f64)
}

fn hbox(text: &str, x: f64, base: f64, size: f64, anchor: Anchor) -> TextBox {
    let w = text_width(text, size);
    let x0 = match anchor {
        Anchor::Start => x,
        Anchor::Middle => x - w / 2.0,
        Anchor::End => x - w,
    };
    TextBox {
        text: text.to_string(),
        size,
        rect: Rect {
            x0: x0 - 1.0,
            y0: base - ASC * size,
            x1: x0 + w + 1.0,
            y1: base + DESC * size,
        },
        vertical: false,
        x,
        y: base,
        anchor,
        color: (0, 0, 0),
    }
}

/// Text running upwards with its baseline at `base_x`; the anchor is along
/// the text (`Start` at the bottom).
fn vbox(text: &str, base_x: f64, y: f64, size: f64, anchor: Anchor) -> TextBox {
    let w = text_width(text, size);
    let (y0, y1) = match anchor {
        Anchor::Start => (y - w, y),
        Anchor::Middle => (y - w / 2.0, y + w / 2.0),
        Anchor::End => (y, y + w),
    };
    TextBox {
        text: text.to_string(),
        size,
        rect: Rect {
            x0: base_x - ASC * size,
            y0: y0 - 1.0,
            x1: base_x + DESC * size,
            y1: y1 + 1.0,
        },
        vertical: true,
        x: base_x,
        y,
        anchor,
        color: (0, 0, 0),
    }
}

/// `size`, shrunk so `text` is at most `room` wide; 0 for no text.
fn fit_size(text: &str, size: f64, room: f64) -> f64 {
    if text.is_empty() {
        return 0.0;
    }
    let w = text_width(text, size);
    if w > room && room > 0.0 {
        size * room / w
    } else {
        size
    }
}

/// `text` in lines at most `room` wide: one line, slightly smaller if that
/// fits, else wrapped at spaces (and smaller still if a word is too wide).
fn wrap(text: &str, size: f64, room: f64) -> (Vec<String>, f64) {
    if text.is_empty() {
        return (Vec::new(), 0.0);
    }
    if text_width(text, size) <= room {
        return (vec![text.to_string()], size);
    }
    let s = size * 0.85;
    if text_width(text, s) <= room {
        return (vec![text.to_string()], s);
    }
    let mut lines = Vec::new();
    let mut cur = String::new();
    for word in text.split_whitespace() {
        let cand = if cur.is_empty() {
            word.to_string()
        } else {
            format!("{cur} {word}")
        };
        if cur.is_empty() || text_width(&cand, s) <= room {
            cur = cand;
        } else {
            lines.push(std::mem::replace(&mut cur, word.to_string()));
        }
    }
    lines.push(cur);
    let widest = lines.iter().map(|l| text_width(l, s)).fold(0.0, f64::max);
    let s = if widest > room && room > 0.0 {
        s * room / widest
    } else {
        s
    };
    (lines, s)
}

/// `text`, cut short with an ellipsis to at most `room` wide.
fn ellipsize(text: &str, size: f64, room: f64) -> String {
    if text_width(text, size) <= room {
        return text.to_string();
    }
    let chars: Vec<char> = text.chars().collect();
    (1..chars.len())
        .rev()
        .map(|n| chars[..n].iter().collect::<String>() + "…")
        .find(|s| text_width(s, size) <= room)
        .unwrap_or_else(|| "…".to_string())
}

/// Line spacing of wrapped text, per unit of size.
const LEADING: f64 = 1.15;

/// One axis: data range and the pixel span it maps to.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
    p0: f64,
    p1: f64,
}

impl Axis {
    fn px(&self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        let t = if self.log {
            if v <= 0.0 {
                return None;
            }
            (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        };
        Some(self.p0 + t * (self.p1 - self.p0))
    }
}

/// Where a panel's parts went, in image pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelLayout {
    /// The panel's share of the figure (for an inset, its rectangle in the
    /// host's plot area).
    pub cell: Rect,
    /// The plot area inside the axes frame, where the data is drawn.
    pub plot: Rect,
    /// The legend box, if a legend is drawn.
    pub legend: Option<Rect>,
    /// The colour bar's gradient strip, if one is drawn.
    pub colour_bar: Option<Rect>,
    /// Ticks of the x axis (positions are x pixels).
    pub x_ticks: Vec<Tick>,
    /// Ticks of the y axis (positions are y pixels).
    pub y_ticks: Vec<Tick>,
    /// Ticks of the colour bar (positions are y pixels).
    pub colour_bar_ticks: Vec<Tick>,
    /// The layouts of the panel's insets.
    pub insets: Vec<PanelLayout>,
    x: Axis,
    y: Axis,
}

impl PanelLayout {
    /// The pixel a data point maps to (which may lie outside the plot area
    /// for data outside a fixed range); `None` for a point that cannot be
    /// drawn (non-finite, or not positive on a logarithmic axis).
    pub fn to_pixel(&self, x: f64, y: f64) -> Option<(f64, f64)> {
        Some((self.x.px(x)?, self.y.px(y)?))
    }
}

/// The layout of a whole figure, in the pixels of its SVG (a PNG is the same
/// picture times its scale).
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The panels, in the figure's order.
    pub panels: Vec<PanelLayout>,
    /// Every line of text drawn, with the box its ink can cover.
    pub texts: Vec<TextBox>,
}

const PALETTE: [Rgb; 8] = [
    (31, 119, 180),
    (214, 39, 40),
    (44, 160, 44),
    (255, 127, 14),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (23, 190, 207),
];

/// Viridis at nine even steps.
const VIRIDIS: [Rgb; 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// The colour at `t` (0 to 1) of evenly spaced `stops`, interpolated.
pub(crate) fn interpolate(stops: &[Rgb], t: f64) -> Rgb {
    if stops.is_empty() {
        return (0, 0, 0);
    }
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (stops.len() - 1) as f64;
    let i = (x.floor() as usize).min(stops.len().saturating_sub(2));
    let f = x - i as f64;
    let (a, b) = (stops[i], stops[(i + 1).min(stops.len() - 1)]);
    let mix = |p: u8, q: u8| (p as f64 + (q as f64 - p as f64) * f).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The sequential colour map of values, 0 to 1: viridis, stopped short of its
/// lightest yellow so every curve shows on white.
pub(crate) fn colormap(t: f64) -> Rgb {
    interpolate(&VIRIDIS, t.clamp(0.0, 1.0) * 0.9)
}

fn fit_range(vals: &[f64], log: bool, frac: f64) -> (f64, f64) {
    let lo = vals.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if log {
        let (l0, l1) = (lo.log10(), hi.log10());
        let (l0, l1) = if l1 - l0 < 1e-9 {
            (l0 - 0.3, l1 + 0.3)
        } else {
            let p = (l1 - l0) * frac;
            (l0 - p, l1 + p)
        };
        (10f64.powf(l0), 10f64.powf(l1))
    } else {
        let span = hi - lo;
        if span <= 0.0 {
            let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
            (lo - d, hi + d)
        } else {
            (lo - span * frac, hi + span * frac)
        }
    }
}

fn fixed_range(r: (f64, f64), log: bool, data: &[f64]) -> Option<(f64, f64)> {
    let (a, b) = if r.0 <= r.1 { r } else { (r.1, r.0) };
    if !a.is_finite() || !b.is_finite() {
        return None;
    }
    if log && b <= 0.0 {
        return None;
    }
    let a = if log && a <= 0.0 {
        data.iter()
            .copied()
            .fold(b / 1000.0, f64::min)
            .max(b * 1e-12)
    } else {
        a
    };
    if a == b {
        return Some(fit_range(&[a], log, 0.0));
    }
    Some((a, b))
}

fn drawable(p: &Panel, (x, y): (f64, f64)) -> bool {
    x.is_finite() && y.is_finite() && (!p.log_x || x > 0.0) && (!p.log_y || y > 0.0)
}

type Ranges = ((f64, f64), (f64, f64));

fn panel_ranges(p: &Panel) -> Result<Ranges, PlotError> {
    let cells = p.heatmap.iter().flat_map(|h| {
        h.ys.iter()
            .flat_map(move |&y| h.xs.iter().map(move |&x| (x, y)))
            .zip(&h.values)
            .filter(|(_, v)| v.is_finite())
            .map(|(q, _)| q)
    });
    let pts: Vec<(f64, f64)> = p
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .chain(cells)
        .filter(|&q| drawable(p, q))
        .collect();
    if pts.is_empty() {
        return Err(PlotError::Empty(p.title.clone()));
    }
    let xs: Vec<f64> = pts.iter().map(|q| q.0).collect();
    let ys: Vec<f64> = pts.iter().map(|q| q.1).collect();
    let xpad = if p.series.iter().any(|s| s.style == Style::Points) {
        0.03
    } else {
        0.0
    };
    let xr = p
        .x_range
        .and_then(|r| fixed_range(r, p.log_x, &xs))
        .unwrap_or_else(|| fit_range(&xs, p.log_x, xpad));
    let yr = p
        .y_range
        .and_then(|r| fixed_range(r, p.log_y, &ys))
        .unwrap_or_else(|| fit_range(&ys, p.log_y, 0.05));
    Ok((xr, yr))
}

/// The range the panel's series values map onto its colour map.
fn value_range(p: &Panel) -> Option<(f64, f64)> {
    if let Some(cb) = &p.colour_bar {
        if cb.lo.is_finite() && cb.hi.is_finite() {
            return Some((cb.lo.min(cb.hi), cb.lo.max(cb.hi)));
        }
    }
    let vals: Vec<f64> = p
        .series
        .iter()
        .filter_map(|s| s.value)
        .filter(|v| v.is_finite())
        .collect();
    if vals.is_empty() {
        return None;
    }
    Some((
        vals.iter().copied().fold(f64::INFINITY, f64::min),
        vals.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ))
}

/// Whether the panel shows a colour bar: asked for, or more than eight
/// series carry values.
fn shows_bar(p: &Panel) -> bool {
    p.colour_bar.is_some() || p.series.iter().filter(|s| s.value.is_some()).count() > 8
}

fn series_colours(p: &Panel, range: Option<(f64, f64)>) -> Vec<Rgb> {
    let n_auto = p
        .series
        .iter()
        .filter(|s| s.color.is_none() && (s.value.is_none() || range.is_none()))
        .count();
    let mut i = 0;
    p.series
        .iter()
        .map(|s| {
            if let Some(c) = s.color {
                return c;
            }
            if let (Some(v), Some((lo, hi))) = (s.value, range) {
                let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                return colormap(t);
            }
            let c = if n_auto > PALETTE.len() {
                colormap(i as f64 / (n_auto - 1) as f64)
            } else {
                PALETTE[i % PALETTE.len()]
            };
            i += 1;
            c
        })
        .collect()
}

/// Text sizes and strokes of a panel (an inset's are smaller).
struct Sizes {
    f: f64,
    tick: f64,
    axis: f64,
    title: f64,
    legend: f64,
    pad: f64,
    tick_len: f64,
    line: f64,
    marker: f64,
    dash: (f64, f64),
}

impl Sizes {
    /// The sizes of a panel in `cell`: full size from 480 x 360 pixels up,
    /// down to 55 % in smaller cells; an inset's are 80 %.
    fn new(inset: bool, cell: &Rect) -> Self {
        let f = if inset {
            0.8
        } else {
            (cell.width() / 480.0)
                .min(cell.height() / 360.0)
                .clamp(0.55, 1.0)
        };
        // Lines and markers thin less than text (and not at all in an inset,
        // which shows the host's curves).
        let lf = if inset { 1.0 } else { f.max(0.75) };
        Sizes {
            f,
            tick: 16.0 * f,
            axis: 18.0 * f,
            title: 20.0 * f,
            legend: 15.0 * f,
            pad: if inset { 4.0 } else { 8.0 * f },
            tick_len: 5.0 * f,
            line: 1.8 * lf,
            marker: 3.2 * lf,
            dash: (7.0 * lf, 4.0 * lf),
        }
    }
}

fn axis_ticks(a: &Axis, horizontal: bool, size: f64) -> Vec<Tick> {
    let fits = |t: &[(f64, String)]| -> bool {
        if t.len() > 11 {
            return false;
        }
        let pos: Vec<f64> = t.iter().map(|(v, _)| a.px(*v).unwrap_or(0.0)).collect();
        let widths: Vec<f64> = if horizontal {
            t.iter().map(|(_, s)| text_width(s, size)).collect()
        } else {
            Vec::new()
        };
        (1..t.len()).all(|i| {
            let d = (pos[i] - pos[i - 1]).abs();
            if horizontal {
                d >= 4.5 * size && d - (widths[i] + widths[i - 1]) / 2.0 >= 1.0 * size
            } else {
                d >= 2.8 * size
            }
        })
    };
    let (major, minor) = if a.log {
        ticks::log(a.lo, a.hi, &fits)
    } else {
        (ticks::linear(a.lo, a.hi, &fits), Vec::new())
    };
    let mut out: Vec<Tick> = major
        .into_iter()
        .filter_map(|(v, label)| {
            Some(Tick {
                value: v,
                pos: a.px(v)?,
                label,
            })
        })
        .collect();
    out.extend(minor.into_iter().filter_map(|v| {
        Some(Tick {
            value: v,
            pos: a.px(v)?,
            label: String::new(),
        })
    }));
    out
}

fn max_label_width(t: &[Tick], size: f64) -> f64 {
    t.iter()
        .filter(|t| !t.label.is_empty())
        .map(|t| text_width(&t.label, size))
        .fold(0.0, f64::max)
}

/// A clipped segment: its ends, and whether each was cut.
type Clipped = ((f64, f64), (f64, f64), bool, bool);

/// Liang-Barsky: the part of segment `a`-`b` inside `r`, and whether each end
/// was cut.
fn clip_segment(a: (f64, f64), b: (f64, f64), r: &Rect) -> Option<Clipped> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                if t > t1 {
                    return None;
                }
                t0 = t0.max(t);
            } else {
                if t < t0 {
                    return None;
                }
                t1 = t1.min(t);
            }
        }
    }
    Some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
        t0 > 0.0,
        t1 < 1.0,
    ))
}

/// The polyline cut to the rectangle, as the runs that lie inside.
fn clip_polyline(pts: &[(f64, f64)], r: &Rect) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    for w in pts.windows(2) {
        match clip_segment(w[0], w[1], r) {
            Some((a, b, cut_a, cut_b)) => {
                if cur.is_empty() || cut_a {
                    if cur.len() >= 2 {
                        runs.push(std::mem::take(&mut cur));
                    }
                    cur.clear();
                    cur.push(a);
                }
                cur.push(b);
                if cut_b {
                    runs.push(std::mem::take(&mut cur));
                }
            }
            None => {
                if cur.len() >= 2 {
                    runs.push(std::mem::take(&mut cur));
                }
                cur.clear();
            }
        }
    }
    if cur.len() >= 2 {
        runs.push(cur);
    }
    runs
}

/// The points thinned to at most four per column of `columns` equal x
/// buckets (first, lowest, highest, last, in their original order), which
/// draws the same picture as the full series at that resolution.
pub(crate) fn envelope(pts: &[(f64, f64)], columns: usize) -> Vec<(f64, f64)> {
    let (x0, x1) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.0), b.max(p.0))
        });
    if x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) || columns == 0 {
        return pts.to_vec();
    }
    let bucket = |x: f64| {
        (((x - x0) / (x1 - x0)) * columns as f64)
            .floor()
            .min(columns as f64 - 1.0) as usize
    };
    let mut out = Vec::with_capacity(4 * columns);
    let mut start = 0;
    while start < pts.len() {
        let b = bucket(pts[start].0);
        let mut end = start;
        while end + 1 < pts.len() && bucket(pts[end + 1].0) == b {
            end += 1;
        }
        let run = &pts[start..=end];
        let (mut lo, mut hi) = (0, 0);
        for (i, p) in run.iter().enumerate() {
            if p.1 < run[lo].1 {
                lo = i;
            }
            if p.1 > run[hi].1 {
                hi = i;
            }
        }
        let mut keep = [0, lo.min(hi), lo.max(hi), run.len() - 1];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for k in keep {
            if k != last {
                out.push(run[k]);
                last = k;
            }
        }
        start = end + 1;
    }
    out
}

/// A series as it is drawn: pixel runs of a line, or marker centres.
struct Drawn {
    runs: Vec<Vec<(f64, f64)>>,
    marks: Vec<(f64, f64)>,
    width: f64,
    /// A band's outline clipped to the plot area (its `runs` are the
    /// outline's edges, for the legend's placement only).
    fill: Option<Vec<(f64, f64)>>,
}

/// The polygon `pts` clipped to the rectangle `r` (Sutherland-Hodgman: one
/// pass per edge of the convex clip window).
fn clip_polygon(pts: &[(f64, f64)], r: &Rect) -> Vec<(f64, f64)> {
    type Inside = fn(&Rect, (f64, f64)) -> bool;
    type Cut = fn(&Rect, (f64, f64), (f64, f64)) -> (f64, f64);
    let edges: [(Inside, Cut); 4] = [
        (
            |r, q| q.0 >= r.x0,
            |r, a, b| {
                let t = (r.x0 - a.0) / (b.0 - a.0);
                (r.x0, a.1 + t * (b.1 - a.1))
            },
        ),
        (
            |r, q| q.0 <= r.x1,
            |r, a, b| {
                let t = (r.x1 - a.0) / (b.0 - a.0);
                (r.x1, a.1 + t * (b.1 - a.1))
            },
        ),
        (
            |r, q| q.1 >= r.y0,
            |r, a, b| {
                let t = (r.y0 - a.1) / (b.1 - a.1);
                (a.0 + t * (b.0 - a.0), r.y0)
            },
        ),
        (
            |r, q| q.1 <= r.y1,
            |r, a, b| {
                let t = (r.y1 - a.1) / (b.1 - a.1);
                (a.0 + t * (b.0 - a.0), r.y1)
            },
        ),
    ];
    let mut out = pts.to_vec();
    for (inside, cut) in edges {
        let input = std::mem::take(&mut out);
        let Some(&last) = input.last() else {
            break;
        };
        let mut prev = last;
        for &cur in &input {
            match (inside(r, cur), inside(r, prev)) {
                (true, true) => out.push(cur),
                (true, false) => {
                    out.push(cut(r, prev, cur));
                    out.push(cur);
                }
                (false, true) => out.push(cut(r, prev, cur)),
                (false, false) => {}
            }
            prev = cur;
        }
    }
    out
}

/// The light tint of a band's colour (a quarter of the colour on white,
/// opaque, so that the bitmap and SVG renderers need no transparency).
fn tint(c: Rgb) -> Rgb {
    let t = |v: u8| ((v as u32 + 3 * 255) / 4) as u8;
    (t(c.0), t(c.1), t(c.2))
}

fn draw_series(p: &Panel, x: &Axis, y: &Axis, plot: &Rect, z: &Sizes) -> Vec<Drawn> {
    let columns = (plot.width().max(1.0) * 2.0) as usize;
    p.series
        .iter()
        .map(|s| {
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .filter(|&&q| drawable(p, q))
                .filter_map(|&(a, b)| Some((x.px(a)?, y.px(b)?)))
                .collect();
            if s.style == Style::Points {
                return Drawn {
                    runs: Vec::new(),
                    marks: pts.into_iter().filter(|q| plot.contains(*q)).collect(),
                    width: 0.0,
                    fill: None,
                };
            }
            if s.style == Style::Band {
                let mut outline = pts.clone();
                if let Some(&first) = pts.first() {
                    outline.push(first);
                }
                let fill = clip_polygon(&pts, plot);
                return Drawn {
                    runs: clip_polyline(&outline, plot),
                    marks: Vec::new(),
                    width: 0.0,
                    fill: (fill.len() >= 3).then_some(fill),
                };
            }
            // A dense, jagged series (a switching current) is thinned to an
            // envelope of four points per half pixel column, drawn thin.
            let visible = pts
                .iter()
                .filter(|q| q.0 >= plot.x0 && q.0 <= plot.x1)
                .count();
            let dense = visible > 2 * columns;
            let pts = if dense { envelope(&pts, columns) } else { pts };
            Drawn {
                runs: clip_polyline(&pts, plot),
                marks: Vec::new(),
                width: if dense { 1.0 } else { z.line },
                fill: None,
            }
        })
        .collect()
}

fn hits(r: &Rect, drawn: &[Drawn], marker: f64) -> bool {
    drawn.iter().any(|d| {
        let rl = r.expand(d.width / 2.0 + 2.0);
        let rm = r.expand(marker + 2.0);
        d.runs.iter().any(|run| {
            run.windows(2)
                .any(|s| clip_segment(s[0], s[1], &rl).is_some())
        }) || d.marks.iter().any(|m| rm.contains(*m))
    })
}

struct Entry {
    label: String,
    /// `None` for a line of text only ("and 3 more").
    style: Option<Style>,
    colour: Rgb,
}

/// At most `keep` entries: the first `keep - 1` and a count of the rest.
fn truncate(entries: &mut Vec<Entry>, keep: usize) {
    let keep = keep.max(1);
    if entries.len() > keep {
        let more = entries.len() - (keep - 1);
        entries.truncate(keep - 1);
        entries.push(Entry {
            label: format!("and {more} more"),
            style: None,
            colour: INK,
        });
    }
}

struct LegendGeom {
    rows: usize,
    entry_w: f64,
    row_h: f64,
    w: f64,
    h: f64,
}

fn legend_geom(entries: &[Entry], z: &Sizes, cols: usize) -> LegendGeom {
    let f = z.f;
    let maxw = entries
        .iter()
        .map(|e| text_width(&e.label, z.legend))
        .fold(0.0, f64::max);
    let entry_w = 30.0 * f + 6.0 * f + maxw;
    let cols = cols.clamp(1, entries.len().max(1));
    let rows = entries.len().div_ceil(cols);
    let row_h = z.legend * 1.3;
    LegendGeom {
        rows,
        entry_w,
        row_h,
        w: 14.0 * f + cols as f64 * entry_w + (cols - 1) as f64 * 14.0 * f,
        h: 10.0 * f + rows as f64 * row_h,
    }
}

/// The plot area and ticks of a panel once its margins hold their labels.
struct Frame {
    plot: Rect,
    x: Axis,
    y: Axis,
    xt: Vec<Tick>,
    yt: Vec<Tick>,
    bt: Vec<Tick>,
    x_title: f64,
    y_title: f64,
    bar_title: f64,
    bar_label_w: f64,
}

struct PanelSpec<'a> {
    p: &'a Panel,
    cell: Rect,
    z: Sizes,
    xr: (f64, f64),
    yr: (f64, f64),
    top: f64,
    bar: Option<(f64, f64)>,
}

impl PanelSpec<'_> {
    fn bar_width(&self, label_w: f64, title: f64) -> f64 {
        let f = self.z.f;
        if self.bar.is_none() {
            return 0.0;
        }
        12.0 * f
            + 14.0 * f
            + self.z.tick_len
            + 3.0 * f
            + label_w
            + if title > 0.0 { 8.0 * f + title } else { 0.0 }
            + 2.0
    }

    /// The frame with `right` and `bottom` pixels kept free (for a legend).
    fn frame(&self, right: f64, bottom: f64) -> Frame {
        let (cell, z, p) = (&self.cell, &self.z, self.p);
        let f = z.f;
        let mut plot = Rect {
            x0: cell.x0 + (cell.width() * 0.12).min(90.0),
            y0: self.top + 0.55 * z.tick,
            x1: cell.x1 - z.pad - right - 20.0,
            y1: cell.y1 - z.pad - bottom - 3.0 * z.tick,
        };
        let mut fr = None;
        for _ in 0..8 {
            let x = Axis {
                lo: self.xr.0,
                hi: self.xr.1,
                log: p.log_x,
                p0: plot.x0,
                p1: plot.x1,
            };
            let y = Axis {
                lo: self.yr.0,
                hi: self.yr.1,
                log: p.log_y,
                p0: plot.y1,
                p1: plot.y0,
            };
            let xt = axis_ticks(&x, true, z.tick);
            let yt = axis_ticks(&y, false, z.tick);
            let (bt, bar_label_w, bar_title) = match self.bar {
                Some((lo, hi)) => {
                    let (lo, hi) = if hi > lo {
                        (lo, hi)
                    } else {
                        (lo - 0.5, hi + 0.5)
                    };
                    let a = Axis {
                        lo,
                        hi,
                        log: false,
                        p0: plot.y1,
                        p1: plot.y0,
                    };
                    let bt = axis_ticks(&a, false, z.tick);
                    let title = p
                        .colour_bar
                        .as_ref()
                        .map(|c| c.title.as_str())
                        .unwrap_or("");
                    (
                        bt.clone(),
                        max_label_width(&bt, z.tick),
                        fit_size(title, z.axis, plot.height()),
                    )
                }
                None => (Vec::new(), 0.0, 0.0),
            };
            let y_title = fit_size(&p.y_label, z.axis, plot.height());
            let x_title = fit_size(&p.x_label, z.axis, cell.width() - 2.0 * z.pad);
            let labelled: Vec<(f64, f64)> = xt
                .iter()
                .filter(|t| !t.label.is_empty())
                .map(|t| (t.pos, text_width(&t.label, z.tick) / 2.0 + 1.0))
                .collect();
            let over_l = labelled
                .iter()
                .map(|(pos, hw)| plot.x0 - (pos - hw))
                .fold(0.0, f64::max);
            let over_r = labelled
                .iter()
                .map(|(pos, hw)| pos + hw - plot.x1)
                .fold(0.0, f64::max);
            let left = cell.x0
                + z.pad
                + if y_title > 0.0 {
                    y_title + 6.0 * f
                } else {
                    0.0
                }
                + max_label_width(&yt, z.tick)
                + 4.0 * f
                + z.tick_len
                + 1.0;
            let x0 = left.max(cell.x0 + z.pad + over_l);
            let x1 = cell.x1 - z.pad - right - over_r.max(self.bar_width(bar_label_w, bar_title));
            let y0 = self.top + 0.55 * z.tick;
            let y1 = cell.y1
                - z.pad
                - bottom
                - if x_title > 0.0 {
                    x_title + 4.0 * f
                } else {
                    0.0
                }
                - z.tick
                - 3.0 * f
                - z.tick_len;
            let new = Rect {
                x0,
                y0,
                x1: x1.max(x0 + 10.0),
                y1: y1.max(y0 + 10.0),
            };
            let settled = (new.x0 - plot.x0).abs() < 0.25
                && (new.x1 - plot.x1).abs() < 0.25
                && (new.y0 - plot.y0).abs() < 0.25
                && (new.y1 - plot.y1).abs() < 0.25;
            fr = Some(Frame {
                plot,
                x,
                y,
                xt,
                yt,
                bt,
                x_title,
                y_title,
                bar_title,
                bar_label_w,
            });
            if settled {
                break;
            }
            plot = new;
        }
        let mut fr = fr.expect("the loop runs");
        // Should the margins not have settled, no x label may stick out.
        let lim = (cell.x0 + z.pad, cell.x1 - z.pad - right);
        for t in fr.xt.iter_mut() {
            let hw = text_width(&t.label, z.tick) / 2.0 + 1.0;
            if t.pos - hw < lim.0 || t.pos + hw > lim.1 {
                t.label.clear();
            }
        }
        fr
    }
}

fn path(pts: Vec<(f64, f64)>, color: Rgb, width: f64) -> Prim {
    Prim::Path {
        pts,
        color,
        width,
        dash: None,
    }
}

const INK: Rgb = (0, 0, 0);
const GRID: Rgb = (228, 228, 228);

/// Lays out one panel in `cell` and appends its drawing to `prims`.
fn lay_panel(
    p: &Panel,
    cell: Rect,
    inset: bool,
    host_range: Option<(f64, f64)>,
    prims: &mut Vec<Prim>,
) -> Result<PanelLayout, PlotError> {
    let z = Sizes::new(inset, &cell);
    let f = z.f;
    let (xr, yr) = panel_ranges(p)?;
    let range = value_range(p).or(host_range);
    let bar = (!inset && shows_bar(p)).then(|| range.unwrap_or((0.0, 1.0)));
    let colours = series_colours(p, range);
    let mut entries: Vec<Entry> = if inset || p.legend == Legend::Hidden {
        Vec::new()
    } else {
        p.series
            .iter()
            .zip(&colours)
            .filter(|(s, _)| !(s.label.is_empty() || bar.is_some() && s.value.is_some()))
            .map(|(s, c)| Entry {
                label: ellipsize(&s.label, z.legend, 0.5 * cell.width()),
                style: Some(s.style),
                colour: *c,
            })
            .collect()
    };

    let mut top = cell.y0 + z.pad;
    let (title_lines, title_size) = wrap(&p.title, z.title, cell.width() - 2.0 * z.pad);
    if !title_lines.is_empty() {
        top += title_size * (1.0 + LEADING * (title_lines.len() - 1) as f64) + 6.0 * f;
    }
    let spec = PanelSpec {
        p,
        cell,
        z,
        xr,
        yr,
        top,
        bar,
    };
    let z = &spec.z;
    let inset_rects =
        |plot: &Rect| -> Vec<Rect> { p.insets.iter().map(|i| inset_rect(plot, i.rect)).collect() };

    // The legend: in an inside corner no data passes, else outside.
    let inside = legend_geom(&entries, z, 1);
    let mut choice: Option<(Frame, Option<Rect>)> = None;
    if !entries.is_empty() && p.legend == Legend::Auto {
        let fr = spec.frame(0.0, 0.0);
        let drawn = draw_series(p, &fr.x, &fr.y, &fr.plot, z);
        let insets = inset_rects(&fr.plot);
        let m = 6.0 * f;
        let pl = fr.plot;
        let (w, h) = (inside.w, inside.h);
        let xs = [pl.x1 - m - w, pl.x0 + m, (pl.x0 + pl.x1 - w) / 2.0];
        let ys = [pl.y0 + m, pl.y1 - m - h, (pl.y0 + pl.y1 - h) / 2.0];
        // Upper right, upper left, lower right, lower left, then the middles.
        let order = [
            (0, 0),
            (1, 0),
            (0, 1),
            (1, 1),
            (2, 0),
            (2, 1),
            (0, 2),
            (1, 2),
        ];
        let found = order.iter().map(|&(i, j)| Rect {
            x0: xs[i],
            y0: ys[j],
            x1: xs[i] + w,
            y1: ys[j] + h,
        });
        let found = found.filter(|r| pl.expand(0.5).contains_rect(r)).find(|r| {
            !hits(r, &drawn, z.marker) && !insets.iter().any(|i| i.expand(4.0).intersects(r))
        });
        if let Some(r) = found {
            choice = Some((fr, Some(r)));
        }
    }
    // Rows of a legend beside the plot area.
    let right_rows = {
        let room = cell.y1 - z.pad - spec.top - 0.55 * z.tick - 10.0 * f;
        ((room / inside.row_h).floor() as usize).max(1)
    };
    let place = if entries.is_empty() || p.legend == Legend::Hidden {
        Legend::Hidden
    } else if choice.is_some() {
        Legend::Auto
    } else if p.legend == Legend::Auto {
        if inside.w + 12.0 * f <= 0.3 * cell.width() && entries.len() <= right_rows {
            Legend::Right
        } else {
            Legend::Below
        }
    } else {
        p.legend
    };
    let (fr, legend, geom) = match place {
        Legend::Right => {
            // As many columns as needed, but at most 35 % of the width.
            let mut cols = entries.len().div_ceil(right_rows);
            while cols > 1 && legend_geom(&entries, z, cols).w + 12.0 * f > 0.35 * cell.width() {
                cols -= 1;
            }
            truncate(&mut entries, cols * right_rows);
            let g = legend_geom(&entries, z, cols);
            let fr = spec.frame(12.0 * f + g.w, 0.0);
            // Flush right: clear of the colour bar and of the last x label.
            let x0 = cell.x1 - z.pad - g.w;
            let r = Rect {
                x0,
                y0: fr.plot.y0,
                x1: x0 + g.w,
                y1: fr.plot.y0 + g.h,
            };
            (fr, Some(r), g)
        }
        Legend::Below => {
            let per = ((cell.width() - 2.0 * z.pad + 14.0 * f) / (inside.entry_w + 14.0 * f))
                .floor() as usize;
            // At most a quarter of the height.
            let rows = (((0.25 * cell.height() - 10.0 * f) / inside.row_h).floor() as usize).max(1);
            truncate(&mut entries, per.max(1) * rows);
            let g = legend_geom(&entries, z, per.max(1));
            let fr = spec.frame(0.0, g.h + 8.0 * f);
            let cx = ((fr.plot.x0 + fr.plot.x1) / 2.0)
                .min(cell.x1 - z.pad - g.w / 2.0)
                .max(cell.x0 + z.pad + g.w / 2.0);
            let r = Rect {
                x0: cx - g.w / 2.0,
                y0: cell.y1 - z.pad - g.h,
                x1: cx + g.w / 2.0,
                y1: cell.y1 - z.pad,
            };
            (fr, Some(r), g)
        }
        Legend::Auto => {
            let (fr, r) = choice.expect("an inside place was found");
            (fr, r, inside)
        }
        Legend::Hidden => (spec.frame(0.0, 0.0), None, inside),
    };
    let bottom_reserved = if place == Legend::Below {
        geom.h + 8.0 * f
    } else {
        0.0
    };
    let pl = fr.plot;

    // Grid, data, frame, ticks.
    for t in fr.xt.iter().filter(|t| !t.label.is_empty()) {
        if t.pos > pl.x0 + 0.5 && t.pos < pl.x1 - 0.5 {
            prims.push(path(vec![(t.pos, pl.y0), (t.pos, pl.y1)], GRID, 0.8));
        }
    }
    for t in fr.yt.iter().filter(|t| !t.label.is_empty()) {
        if t.pos > pl.y0 + 0.5 && t.pos < pl.y1 - 0.5 {
            prims.push(path(vec![(pl.x0, t.pos), (pl.x1, t.pos)], GRID, 0.8));
        }
    }
    if let (Some(h), Some((lo, hi))) = (&p.heatmap, range) {
        // Cell edges halfway between centres, the ends mirrored.
        let edges = |v: &[f64]| -> Vec<f64> {
            let n = v.len();
            (0..=n)
                .map(|i| match (i, n) {
                    (_, 1) => v[0] + if i == 0 { -0.5 } else { 0.5 },
                    (0, _) => v[0] - (v[1] - v[0]) / 2.0,
                    (i, n) if i == n => v[n - 1] + (v[n - 1] - v[n - 2]) / 2.0,
                    (i, _) => (v[i - 1] + v[i]) / 2.0,
                })
                .collect()
        };
        if !h.xs.is_empty() && !h.ys.is_empty() && h.values.len() == h.xs.len() * h.ys.len() {
            let (ex, ey) = (edges(&h.xs), edges(&h.ys));
            for (j, w) in ey.windows(2).enumerate() {
                for (i, u) in ex.windows(2).enumerate() {
                    let v = h.values[j * h.xs.len() + i];
                    if !v.is_finite() {
                        continue;
                    }
                    let (Some(a), Some(b), Some(c), Some(d)) =
                        (fr.x.px(u[0]), fr.x.px(u[1]), fr.y.px(w[0]), fr.y.px(w[1]))
                    else {
                        continue;
                    };
                    let r = Rect {
                        x0: a.min(b).max(pl.x0),
                        x1: a.max(b).min(pl.x1),
                        y0: c.min(d).max(pl.y0),
                        y1: c.max(d).min(pl.y1),
                    };
                    if r.x1 > r.x0 && r.y1 > r.y0 {
                        let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                        prims.push(Prim::Rect {
                            r,
                            fill: Some(colormap(t)),
                            stroke: None,
                        });
                    }
                }
            }
        }
    }
    let drawn = draw_series(p, &fr.x, &fr.y, &pl, z);
    // Bands first, beneath every line.
    for (d, c) in drawn.iter().zip(&colours) {
        if let Some(pts) = &d.fill {
            prims.push(Prim::Polygon {
                pts: pts.clone(),
                fill: tint(*c),
            });
        }
    }
    for ((s, d), c) in p.series.iter().zip(&drawn).zip(&colours) {
        if s.style == Style::Band {
            continue;
        }
        for run in &d.runs {
            prims.push(Prim::Path {
                pts: run.clone(),
                color: *c,
                width: d.width,
                dash: (s.style == Style::Dashed).then_some(z.dash),
            });
        }
        for m in &d.marks {
            prims.push(Prim::Circle {
                c: *m,
                r: z.marker,
                fill: *c,
            });
        }
    }
    prims.push(Prim::Rect {
        r: pl,
        fill: None,
        stroke: Some((INK, 1.0)),
    });
    for t in &fr.xt {
        let len = if t.label.is_empty() {
            z.tick_len * 0.6
        } else {
            z.tick_len
        };
        prims.push(path(vec![(t.pos, pl.y1), (t.pos, pl.y1 + len)], INK, 1.0));
        if !t.label.is_empty() {
            let base = pl.y1 + z.tick_len + 3.0 * f + ASC * z.tick;
            prims.push(Prim::Text(hbox(
                &t.label,
                t.pos,
                base,
                z.tick,
                Anchor::Middle,
            )));
        }
    }
    for t in &fr.yt {
        let len = if t.label.is_empty() {
            z.tick_len * 0.6
        } else {
            z.tick_len
        };
        prims.push(path(vec![(pl.x0 - len, t.pos), (pl.x0, t.pos)], INK, 1.0));
        if !t.label.is_empty() {
            let x = pl.x0 - z.tick_len - 4.0 * f;
            prims.push(Prim::Text(hbox(
                &t.label,
                x,
                t.pos + MID * z.tick,
                z.tick,
                Anchor::End,
            )));
        }
    }

    // Titles.
    let cx = (pl.x0 + pl.x1) / 2.0;
    let centred = |w: f64| {
        cx.min(cell.x1 - z.pad - w / 2.0)
            .max(cell.x0 + z.pad + w / 2.0)
    };
    if fr.x_title > 0.0 {
        let w = text_width(&p.x_label, fr.x_title);
        let base = cell.y1 - z.pad - bottom_reserved - DESC * fr.x_title;
        prims.push(Prim::Text(hbox(
            &p.x_label,
            centred(w),
            base,
            fr.x_title,
            Anchor::Middle,
        )));
    }
    if fr.y_title > 0.0 {
        let base = cell.x0 + z.pad + ASC * fr.y_title;
        prims.push(Prim::Text(vbox(
            &p.y_label,
            base,
            (pl.y0 + pl.y1) / 2.0,
            fr.y_title,
            Anchor::Middle,
        )));
    }
    for (i, line) in title_lines.iter().enumerate() {
        let w = text_width(line, title_size);
        let base = cell.y0 + z.pad + ASC * title_size + LEADING * title_size * i as f64;
        prims.push(Prim::Text(hbox(
            line,
            centred(w),
            base,
            title_size,
            Anchor::Middle,
        )));
    }

    // Insets, over the data.
    let mut insets = Vec::new();
    for i in &p.insets {
        let r = inset_rect(&pl, i.rect);
        prims.push(Prim::Rect {
            r,
            fill: Some((255, 255, 255)),
            stroke: None,
        });
        insets.push(lay_panel(&i.panel, r, true, range, prims)?);
    }

    // Legend.
    if let Some(r) = legend {
        prims.push(Prim::Rect {
            r,
            fill: Some((255, 255, 255)),
            stroke: Some(((140, 140, 140), 1.0)),
        });
        for (j, e) in entries.iter().enumerate() {
            let (col, row) = (j / geom.rows, j % geom.rows);
            let ex = r.x0 + 7.0 * f + col as f64 * (geom.entry_w + 14.0 * f);
            let row_top = r.y0 + 5.0 * f + row as f64 * geom.row_h;
            let base = row_top + (geom.row_h - z.legend) / 2.0 + ASC * z.legend;
            let mid = base - MID * z.legend;
            let sample = 30.0 * f;
            match e.style {
                None => {}
                Some(Style::Points) => prims.push(Prim::Circle {
                    c: (ex + sample / 2.0, mid),
                    r: z.marker,
                    fill: e.colour,
                }),
                Some(Style::Band) => prims.push(Prim::Rect {
                    r: Rect {
                        x0: ex,
                        x1: ex + sample,
                        y0: mid - 0.3 * z.legend,
                        y1: mid + 0.3 * z.legend,
                    },
                    fill: Some(tint(e.colour)),
                    stroke: None,
                }),
                Some(style) => prims.push(Prim::Path {
                    pts: vec![(ex, mid), (ex + sample, mid)],
                    color: e.colour,
                    width: z.line,
                    dash: (style == Style::Dashed).then_some(z.dash),
                }),
            }
            prims.push(Prim::Text(hbox(
                &e.label,
                ex + sample + 6.0 * f,
                base,
                z.legend,
                Anchor::Start,
            )));
        }
    }

    // Colour bar.
    let mut bar_rect = None;
    if bar.is_some() {
        let x0 = pl.x1 + 12.0 * f;
        let r = Rect {
            x0,
            y0: pl.y0,
            x1: x0 + 14.0 * f,
            y1: pl.y1,
        };
        let stops: Vec<Rgb> = (0..=16).map(|i| colormap(i as f64 / 16.0)).collect();
        prims.push(Prim::Gradient { r, stops });
        prims.push(Prim::Rect {
            r,
            fill: None,
            stroke: Some((INK, 1.0)),
        });
        for t in &fr.bt {
            prims.push(path(
                vec![(r.x1, t.pos), (r.x1 + z.tick_len, t.pos)],
                INK,
                1.0,
            ));
            let x = r.x1 + z.tick_len + 3.0 * f;
            prims.push(Prim::Text(hbox(
                &t.label,
                x,
                t.pos + MID * z.tick,
                z.tick,
                Anchor::Start,
            )));
        }
        if fr.bar_title > 0.0 {
            let title = &p.colour_bar.as_ref().expect("a titled bar").title;
            let base = r.x1 + z.tick_len + 3.0 * f + fr.bar_label_w + 8.0 * f + ASC * fr.bar_title;
            prims.push(Prim::Text(vbox(
                title,
                base,
                (pl.y0 + pl.y1) / 2.0,
                fr.bar_title,
                Anchor::Middle,
            )));
        }
        bar_rect = Some(r);
    }

    Ok(PanelLayout {
        cell,
        plot: pl,
        legend,
        colour_bar: bar_rect,
        x_ticks: fr.xt,
        y_ticks: fr.yt,
        colour_bar_ticks: fr.bt,
        insets,
        x: fr.x,
        y: fr.y,
    })
}

/// An inset's rectangle: `(left, top, width, height)` as fractions of the
/// host's plot area, from its top-left corner.
fn inset_rect(plot: &Rect, (l, t, w, h): (f64, f64, f64, f64)) -> Rect {
    let c = |v: f64| {
        if v.is_finite() {
            v.clamp(0.0, 1.0)
        } else {
            0.0
        }
    };
    let (l, t) = (c(l), c(t));
    let (w, h) = (c(w).min(1.0 - l), c(h).min(1.0 - t));
    Rect {
        x0: plot.x0 + l * plot.width(),
        y0: plot.y0 + t * plot.height(),
        x1: plot.x0 + (l + w) * plot.width(),
        y1: plot.y0 + (t + h) * plot.height(),
    }
}

/// Height of the figure title's strip.
pub(crate) const TITLE_H: u32 = 40;

/// The figure's layout and display list.
pub(crate) fn build(fig: &Figure) -> Result<(Layout, Vec<Prim>), PlotError> {
    crate::ensure_font();
    let (w, h) = fig.pixel_size();
    let (rows, cols) = fig.shape();
    let mut prims = Vec::new();
    let mut top = 0.0;
    if !fig.title.is_empty() {
        let s = fit_size(&fig.title, 23.0, w as f64 - 16.0);
        prims.push(Prim::Text(hbox(
            &fig.title,
            w as f64 / 2.0,
            8.0 + ASC * s,
            s,
            Anchor::Middle,
        )));
        top = TITLE_H as f64;
    }
    let cw = w as f64 / cols as f64;
    let ch = (h as f64 - top) / rows as f64;
    let mut panels = Vec::new();
    for (i, p) in fig.panels.iter().enumerate() {
        let (r, c) = ((i / cols) as f64, (i % cols) as f64);
        let cell = Rect {
            x0: c * cw,
            y0: top + r * ch,
            x1: (c + 1.0) * cw,
            y1: top + (r + 1.0) * ch,
        };
        panels.push(lay_panel(p, cell, false, None, &mut prims)?);
    }
    let texts = prims
        .iter()
        .filter_map(|p| match p {
            Prim::Text(t) => Some(t.clone()),
            _ => None,
        })
        .collect();
    Ok((
        Layout {
            width: w,
            height: h,
            panels,
            texts,
        },
        prims,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Figure, ImageFormat, Panel, Series};

    /// Shoelace area of a polygon.
    fn area(p: &[(f64, f64)]) -> f64 {
        let n = p.len();
        (0..n)
            .map(|i| {
                let (a, b) = (p[i], p[(i + 1) % n]);
                a.0 * b.1 - b.0 * a.1
            })
            .sum::<f64>()
            .abs()
            / 2.0
    }

    #[test]
    fn a_band_is_clipped_to_the_plot_area() {
        let r = Rect {
            x0: 0.0,
            x1: 10.0,
            y0: 0.0,
            y1: 10.0,
        };
        // A square from (5, 5) to (15, 15): a quarter (25) lies inside.
        let sq = [(5.0, 5.0), (15.0, 5.0), (15.0, 15.0), (5.0, 15.0)];
        let c = clip_polygon(&sq, &r);
        assert!((area(&c) - 25.0).abs() < 1e-12, "{c:?}");
        assert!(c.iter().all(|&q| r.contains(q)));
        // The triangle (0, -10), (20, 10), (0, 10) is the region x >= 0,
        // y <= 10, y >= x - 10; inside the square x - 10 <= 0 <= y, so the
        // clip is the whole square: area 100.
        let tri = [(0.0, -10.0), (20.0, 10.0), (0.0, 10.0)];
        let c = clip_polygon(&tri, &r);
        assert!((area(&c) - 100.0).abs() < 1e-9, "{c:?}: {}", area(&c));
        // Entirely outside: nothing.
        let out = [(20.0, 20.0), (30.0, 20.0), (30.0, 30.0)];
        assert!(clip_polygon(&out, &r).len() < 3);
    }

    #[test]
    fn a_band_is_drawn_beneath_the_lines_in_a_tint_and_has_a_swatch() {
        let x: Vec<f64> = (0..20).map(|k| k as f64).collect();
        let lo: Vec<(f64, f64)> = x.iter().map(|&t| (t, t - 1.0)).collect();
        let hi: Vec<(f64, f64)> = x.iter().map(|&t| (t, t + 1.0)).collect();
        let mid: Vec<(f64, f64)> = x.iter().map(|&t| (t, t)).collect();
        let p = Panel::new("t", "Time (s)", "Stroke (mm)")
            .with(Series::band("band", &lo, &hi).color(200, 0, 0))
            .with(Series::line("mid", mid).color(200, 0, 0));
        let svg = String::from_utf8(Figure::single(p).render(ImageFormat::Svg).unwrap()).unwrap();
        let poly = svg.find("<polygon").expect("a polygon");
        // The median's line, in the series colour (200, 0, 0).
        let line = svg.find("stroke=\"#c80000\"").expect("the line");
        assert!(poly < line, "the band is drawn first");
        // A quarter of (200, 0, 0) on white, rounded down: ((200 + 3*255)/4, 765/4, 765/4) = (241, 191, 191).
        assert!(svg.contains("fill=\"#f1bfbf\" stroke=\"none\""));
        assert!(svg.matches("#f1bfbf").count() >= 2, "swatch in the legend");
    }

    #[test]
    fn envelope_keeps_the_extremes_and_the_ends_of_each_column() {
        // 1000 points of a 0/1 square wave over 10 columns: each column keeps
        // its first, lowest, highest and last point, so the range is intact.
        let pts: Vec<(f64, f64)> = (0..1000)
            .map(|k| (k as f64, ((k / 7) % 2) as f64))
            .collect();
        let e = envelope(&pts, 10);
        assert!(e.len() <= 40 && e.len() >= 20);
        assert_eq!(e.first(), pts.first());
        assert_eq!(e.last(), pts.last());
        assert!(e.iter().any(|p| p.1 == 0.0) && e.iter().any(|p| p.1 == 1.0));
        assert!(e.windows(2).all(|w| w[1].0 >= w[0].0), "order kept");
    }

    #[test]
    fn polylines_are_cut_at_the_rectangle() {
        let r = Rect {
            x0: 0.0,
            y0: 0.0,
            x1: 10.0,
            y1: 10.0,
        };
        // In, out through the right edge, back in, out.
        let runs = clip_polyline(
            &[
                (5.0, 5.0),
                (15.0, 5.0),
                (15.0, 8.0),
                (5.0, 8.0),
                (5.0, 20.0),
            ],
            &r,
        );
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0], vec![(5.0, 5.0), (10.0, 5.0)]);
        assert_eq!(runs[1], vec![(10.0, 8.0), (5.0, 8.0), (5.0, 10.0)]);
        assert!(clip_polyline(&[(20.0, 20.0), (30.0, 30.0)], &r).is_empty());
    }

    #[test]
    fn colour_map_runs_dark_to_light() {
        let lum = |c: Rgb| 0.3 * c.0 as f64 + 0.59 * c.1 as f64 + 0.11 * c.2 as f64;
        let l: Vec<f64> = (0..=10).map(|i| lum(colormap(i as f64 / 10.0))).collect();
        assert!(l.windows(2).all(|w| w[1] > w[0]), "{l:?}");
        assert!(l[10] < 215.0, "the light end still shows on white");
    }
}
