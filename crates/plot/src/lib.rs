//! # smact-plot: 2D figures for smact
//!
//! Line and scatter charts rendered to SVG or PNG with a bundled font
//! (DejaVu Sans, in `assets/fonts`), so no system font or C library is
//! needed. This crate draws; it does not know any physics and does no file
//! I/O: it returns the bytes and the caller writes them. Axis titles given
//! in words are drawn as given; a column key with a unit suffix
//! (`"temperature_C"`) is drawn in words, "Temperature (°C)" ([`axis_title`]).
//!
//! ```
//! use smact_plot::{Figure, Panel, Series, ImageFormat};
//! let panel = Panel::new("Heating", "Time (s)", "Temperature (°C)")
//!     .with(Series::line("1.1 A", vec![(0.0, 25.0), (0.05, 240.0)]));
//! let svg = Figure::single(panel).render(ImageFormat::Svg).unwrap();
//! assert!(String::from_utf8(svg).unwrap().contains("Heating"));
//! ```
//!
//! ## Layout
//!
//! Every margin is measured from the text it holds, so tick labels, axis
//! titles and panel titles stay inside the image (an axis title too long for
//! its axis is set smaller). Tick labels read `250`, `0.5`, `2.5e-4`, never
//! `250.0`. [`Figure::layout`] returns where everything went.
//!
//! * **Legend.** By default ([`Legend::Auto`]) the legend goes into the first
//!   inside corner of the plot area that no curve or marker passes through,
//!   otherwise to the right of the plot area (or below it, when a right-hand
//!   legend would take more than 30 % of the panel's width or more than its
//!   height); it never covers data. [`Panel::legend`] forces a place. A
//!   legend too long for its place shows what fits and "and N more".
//!   Legend samples are drawn as the series are: solid, dashed, or a marker.
//! * **Colour bar.** [`Panel::colour_bar`] with [`Series::with_value`]
//!   colours series by value on a sequential colour map (viridis) and draws
//!   a colour bar with ticks instead of their legend entries; more than eight
//!   series with values get a bar without being asked.
//! * **Log axes.** [`Panel::log_x`] and [`Panel::log_y`] tick at decades
//!   (`0.01`, `0.1`, `1`, `10`, `1e5`), with minor ticks between.
//! * **Small effects.** Panels of [`Figure::row`] and [`Figure::grid`] each
//!   fit their own x and y ranges (fix one with [`Panel::y_range`]); an
//!   [`Panel::inset`] puts a small panel, with its own axes, inside a host's
//!   plot area.
//! * **Size.** [`Figure::size`] fixes the picture's size in pixels and
//!   [`Figure::scale`] multiplies the PNG's pixels (fonts and lines included)
//!   for print resolution: `scale(dpi / 96.0)` gives a `dpi`-dots-per-inch
//!   PNG of the same physical size, and the PNG records that resolution.

#![warn(missing_docs)]

use std::sync::Once;

use plotters::style::FontStyle;

mod layout;
mod render;
mod ticks;
mod words;

pub use layout::{Layout, PanelLayout, Rect, TextBox};
pub use ticks::Tick;
pub use words::{axis_title, number};

static FONT: Once = Once::new();
const FONT_BYTES: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
pub(crate) const FONT_NAME: &str = "sans-serif";

pub(crate) fn ensure_font() {
    FONT.call_once(|| {
        // The bundled font is valid TTF; failure here would be a build defect.
        plotters::style::register_font(FONT_NAME, FontStyle::Normal, FONT_BYTES)
            .unwrap_or_else(|_| panic!("bundled font failed to load"));
    });
}

/// Errors of rendering a figure.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// A figure without data, or with non-finite data only.
    #[error("figure '{0}' has no finite data to draw")]
    Empty(String),
    /// The drawing backend failed.
    #[error("drawing failed: {0}")]
    Backend(String),
    /// A PNG of more pixels than [`MAX_PNG_PIXELS`].
    #[error(
        "a PNG of {width} x {height} pixels (the figure's size times --scale) is more than {max} \
         pixels: a smaller --size or --scale, or an SVG figure"
    )]
    TooLarge {
        /// Width in pixels.
        width: u64,
        /// Height in pixels.
        height: u64,
        /// The limit, [`MAX_PNG_PIXELS`].
        max: u64,
    },
}

/// Most pixels of a PNG figure: 1e8 (10000 x 10000), a 300 MB picture in
/// memory while it is drawn (8 x a 10000 x 10000 figure asked for 19 GB).
pub const MAX_PNG_PIXELS: u64 = 100_000_000;

/// Refuses a PNG of `width` x `height` units at `scale` pixels per unit
/// beyond [`MAX_PNG_PIXELS`] (the front ends call it before any work, the
/// renderer before it draws).
///
/// ```
/// assert!(smact_plot::check_png_size(10_000, 10_000, 1.0).is_ok());
/// assert!(smact_plot::check_png_size(10_000, 10_000, 2.0).is_err());
/// ```
pub fn check_png_size(width: u32, height: u32, scale: f64) -> Result<(), PlotError> {
    let fw = (width as f64 * scale).round().max(1.0);
    let fh = (height as f64 * scale).round().max(1.0);
    if fw * fh > MAX_PNG_PIXELS as f64 || !(fw * fh).is_finite() {
        return Err(PlotError::TooLarge {
            width: fw as u64,
            height: fh as u64,
            max: MAX_PNG_PIXELS,
        });
    }
    Ok(())
}

/// Cells of a heat map (see [`Panel::heatmap`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Heatmap {
    /// Cell centres along x, increasing.
    pub xs: Vec<f64>,
    /// Cell centres along y, increasing.
    pub ys: Vec<f64>,
    /// Values, row-major (`ys` outer).
    pub values: Vec<f64>,
}

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A solid polyline.
    Line,
    /// A dashed polyline (for reference or thesis curves).
    Dashed,
    /// Markers only (for measured or sampled points).
    Points,
    /// A filled area (a percentile band): the points are a closed outline,
    /// filled in a light tint of the series colour beneath every line of
    /// the panel, and shown in the legend as a filled swatch.
    Band,
}

/// One named curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend label; empty for no legend entry.
    pub label: String,
    /// Points `(x, y)` in the panel's units; non-finite points are skipped
    /// (and on a logarithmic axis, points not above zero).
    pub points: Vec<(f64, f64)>,
    /// How to draw it.
    pub style: Style,
    /// Fixed colour (RGB); `None` takes the next colour of the palette, or
    /// the colour map's colour of [`Series::value`].
    pub color: Option<(u8, u8, u8)>,
    /// The value this series stands for (an amplitude of a sweep), which
    /// picks its colour on the panel's colour map; see [`Panel::colour_bar`].
    pub value: Option<f64>,
}

impl Series {
    fn new(label: impl Into<String>, points: Vec<(f64, f64)>, style: Style) -> Self {
        Series {
            label: label.into(),
            points,
            style,
            color: None,
            value: None,
        }
    }
    /// A solid line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series::new(label, points, Style::Line)
    }
    /// A dashed line.
    pub fn dashed(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series::new(label, points, Style::Dashed)
    }
    /// Markers only.
    pub fn points(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series::new(label, points, Style::Points)
    }
    /// The filled area between a `lower` and an `upper` curve (a band of
    /// percentiles), each given as `(x, y)` points in the same x order: the
    /// outline runs along `lower` and back along `upper`.
    ///
    /// ```
    /// use smact_plot::{Figure, ImageFormat, Panel, Series};
    /// let x: Vec<f64> = (0..50).map(|k| k as f64 / 49.0).collect();
    /// let lo: Vec<(f64, f64)> = x.iter().map(|&t| (t, t * t - 0.1)).collect();
    /// let hi: Vec<(f64, f64)> = x.iter().map(|&t| (t, t * t + 0.1)).collect();
    /// let mid: Vec<(f64, f64)> = x.iter().map(|&t| (t, t * t)).collect();
    /// let p = Panel::new("Band", "Time (s)", "Stroke (mm)")
    ///     .with(Series::band("5-95 %", &lo, &hi).color(31, 119, 180))
    ///     .with(Series::line("median", mid).color(31, 119, 180));
    /// let svg = String::from_utf8(Figure::single(p).render(ImageFormat::Svg).unwrap()).unwrap();
    /// assert!(svg.contains("<polygon"));
    /// ```
    pub fn band(label: impl Into<String>, lower: &[(f64, f64)], upper: &[(f64, f64)]) -> Self {
        let mut outline = lower.to_vec();
        outline.extend(upper.iter().rev());
        Series::new(label, outline, Style::Band)
    }
    /// The same series in a fixed colour.
    pub fn color(mut self, r: u8, g: u8, b: u8) -> Self {
        self.color = Some((r, g, b));
        self
    }
    /// The same series standing for `value`: coloured by the panel's colour
    /// map, and named by the colour bar rather than the legend when the
    /// panel shows one.
    ///
    /// ```
    /// use smact_plot::{Figure, ImageFormat, Panel, Series};
    /// let mut p = Panel::new("Sweep", "Time (s)", "Stroke (mm)").colour_bar("Amplitude (A)", 0.5, 1.5);
    /// for k in 0..13 {
    ///     let a = 0.5 + k as f64 / 12.0;
    ///     p = p.with(Series::line(format!("{a} A"), vec![(0.0, 0.0), (1.0, a)]).with_value(a));
    /// }
    /// let layout = Figure::single(p).layout().unwrap();
    /// assert!(layout.panels[0].colour_bar.is_some() && layout.panels[0].legend.is_none());
    /// ```
    pub fn with_value(mut self, value: f64) -> Self {
        self.value = Some(value);
        self
    }
}

/// Where a panel's legend goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Legend {
    /// In the first inside corner no data passes through, else outside
    /// (right, or below when the right would take too much width).
    #[default]
    Auto,
    /// Outside, to the right of the plot area (and of a colour bar).
    Right,
    /// Outside, below the x-axis title, in as many columns as fit.
    Below,
    /// No legend.
    Hidden,
}

/// A colour bar: the title and value range of a panel's colour map.
#[derive(Clone, Debug, PartialEq)]
pub struct ColourBar {
    /// Title beside the bar, with unit.
    pub title: String,
    /// Value at the bar's bottom (the colour map's dark end).
    pub lo: f64,
    /// Value at the bar's top (the colour map's light end).
    pub hi: f64,
}

/// A small panel drawn inside a host panel's plot area.
#[derive(Clone, Debug, PartialEq)]
pub struct Inset {
    /// The inset's own axes and series (its legend and colour bar are not
    /// drawn; series with values take the host's colour map).
    pub panel: Panel,
    /// `(left, top, width, height)` as fractions of the host's plot area,
    /// measured from its top-left corner; the rectangle holds the inset's
    /// tick labels and titles too.
    pub rect: (f64, f64, f64, f64),
}

/// One chart: axes with titles (which name their units) and series.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// Panel caption.
    pub title: String,
    /// X-axis title, with unit (`Stroke (mm)`).
    pub x_label: String,
    /// Y-axis title, with unit (`Force (N)`).
    pub y_label: String,
    /// Curves.
    pub series: Vec<Series>,
    /// Fixed x range; `None` fits the data.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; `None` fits the data.
    pub y_range: Option<(f64, f64)>,
    /// Logarithmic y axis (non-positive values are not drawn).
    pub log_y: bool,
    /// Logarithmic x axis (non-positive values are not drawn).
    pub log_x: bool,
    /// Where the legend goes.
    pub legend: Legend,
    /// The colour bar, if series are coloured by value.
    pub colour_bar: Option<ColourBar>,
    /// Small panels drawn inside this one's plot area.
    pub insets: Vec<Inset>,
    /// A heat map under the series (see [`Panel::heatmap`]).
    pub heatmap: Option<Heatmap>,
}

impl Panel {
    /// An empty panel.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Panel {
            title: title.into(),
            x_label: axis_title(&x_label.into()),
            y_label: axis_title(&y_label.into()),
            series: Vec::new(),
            x_range: None,
            y_range: None,
            log_y: false,
            log_x: false,
            legend: Legend::Auto,
            colour_bar: None,
            insets: Vec::new(),
            heatmap: None,
        }
    }
    /// Adds a series.
    pub fn with(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
    /// Fixes the x range.
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }
    /// Fixes the y range.
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }
    /// A logarithmic y axis.
    pub fn log_y(mut self) -> Self {
        self.log_y = true;
        self
    }
    /// A logarithmic x axis, ticked at decades.
    ///
    /// ```
    /// use smact_plot::{Figure, Panel, Series};
    /// let p = Panel::new("", "Frequency (Hz)", "Gain").log_x()
    ///     .with(Series::line("", vec![(0.01, 1.0), (100.0, 0.1)]));
    /// let l = Figure::single(p).layout().unwrap();
    /// let labels: Vec<&str> = l.panels[0].x_ticks.iter().map(|t| t.label.as_str()).filter(|s| !s.is_empty()).collect();
    /// assert_eq!(labels, ["0.01", "0.1", "1", "10", "100"]);
    /// ```
    pub fn log_x(mut self) -> Self {
        self.log_x = true;
        self
    }
    /// Puts the legend in a given place (or hides it).
    pub fn legend(mut self, place: Legend) -> Self {
        self.legend = place;
        self
    }
    /// Colours the series that carry a value ([`Series::with_value`]) from a
    /// sequential colour map, `lo` dark to `hi` light, and draws a colour bar
    /// titled `title` with ticks in place of their legend entries. Series
    /// without a value keep palette colours and legend entries.
    pub fn colour_bar(mut self, title: impl Into<String>, lo: f64, hi: f64) -> Self {
        self.colour_bar = Some(ColourBar {
            title: title.into(),
            lo,
            hi,
        });
        self
    }
    /// A heat map: `values[j * xs.len() + i]` at `(xs[i], ys[j])` (row-major,
    /// `ys` outer; both increasing), each a cell reaching halfway to its
    /// neighbours, coloured on the sequential map with a colour bar titled
    /// `title`. Non-finite values are left blank. Series drawn on top (a
    /// contour, a marked optimum) keep their legend.
    ///
    /// ```
    /// use smact_plot::{Figure, ImageFormat, Panel};
    /// let p = Panel::new("map", "notches", "disks")
    ///     .heatmap(vec![1.0, 2.0], vec![2.0, 3.0, 4.0], vec![1.0, 2.0, 2.0, 4.0, 3.0, 6.0], "Force (N)");
    /// assert!(Figure::single(p).render(ImageFormat::Svg).is_ok());
    /// ```
    pub fn heatmap(
        mut self,
        xs: Vec<f64>,
        ys: Vec<f64>,
        values: Vec<f64>,
        title: impl Into<String>,
    ) -> Self {
        let finite = values.iter().copied().filter(|v| v.is_finite());
        let lo = finite.clone().fold(f64::INFINITY, f64::min);
        let hi = finite.fold(f64::NEG_INFINITY, f64::max);
        let edges = |v: &[f64]| -> (f64, f64) {
            match v {
                [] => (0.0, 1.0),
                [a] => (a - 0.5, a + 0.5),
                _ => (
                    v[0] - (v[1] - v[0]) / 2.0,
                    v[v.len() - 1] + (v[v.len() - 1] - v[v.len() - 2]) / 2.0,
                ),
            }
        };
        let (x0, x1) = edges(&xs);
        let (y0, y1) = edges(&ys);
        self.x_range = Some((x0, x1));
        self.y_range = Some((y0, y1));
        if lo.is_finite() {
            self = self.colour_bar(title, lo, if hi > lo { hi } else { lo + 1.0 });
        }
        self.heatmap = Some(Heatmap { xs, ys, values });
        self
    }
    /// Adds an inset: `inner` drawn inside this panel's plot area in `rect`,
    /// `(left, top, width, height)` as fractions of the plot area from its
    /// top-left corner. For a small effect on its own scale (a limit cycle a
    /// fraction of a millimetre wide) give the inset a fixed range. Its
    /// series take palette colours in their own order, so list the same
    /// curves in the same order (or fix their colours) to match the host.
    ///
    /// ```
    /// use smact_plot::{Figure, Panel, Series};
    /// let whole = vec![(0.0, 0.0), (1.0, 10.0), (2.0, 10.2), (3.0, 9.9)];
    /// let zoom = Panel::new("", "Time (s)", "Stroke (mm)")
    ///     .with(Series::line("", whole.clone()))
    ///     .x_range(1.0, 3.0)
    ///     .y_range(9.8, 10.3);
    /// let p = Panel::new("Limit cycle", "Time (s)", "Stroke (mm)")
    ///     .with(Series::line("stroke", whole))
    ///     .inset(zoom, (0.45, 0.45, 0.5, 0.5));
    /// let layout = Figure::single(p).layout().unwrap();
    /// let host = &layout.panels[0];
    /// assert!(host.plot.contains_rect(&host.insets[0].cell));
    /// ```
    pub fn inset(mut self, inner: Panel, rect: (f64, f64, f64, f64)) -> Self {
        self.insets.push(Inset { panel: inner, rect });
        self
    }
}

/// Output image format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// Scalable vector graphics (text).
    Svg,
    /// Portable network graphics (raster).
    Png,
}

impl ImageFormat {
    /// The format a file name asks for by its extension (`.svg`, `.png`).
    pub fn from_path(path: &str) -> Option<Self> {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".svg") {
            Some(ImageFormat::Svg)
        } else if lower.ends_with(".png") {
            Some(ImageFormat::Png)
        } else {
            None
        }
    }
}

/// A figure: one or more panels side by side or in a grid, with an overall
/// title. Each panel fits its own axis ranges.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Overall title (may be empty).
    pub title: String,
    /// Panels, laid out left to right, then top to bottom.
    pub panels: Vec<Panel>,
    /// Size in pixels of one panel (width, height), used unless
    /// [`Figure::size`] fixes the whole picture's.
    pub panel_size: (u32, u32),
    /// Panels per row; 0 puts them all in one row.
    pub columns: usize,
    /// Fixed size in pixels of the whole picture (width, height).
    pub size: Option<(u32, u32)>,
    /// PNG pixels per layout pixel (fonts and lines scale with it).
    pub scale: f64,
}

impl Figure {
    fn with_panels(
        title: String,
        panels: Vec<Panel>,
        panel_size: (u32, u32),
        columns: usize,
    ) -> Self {
        Figure {
            title,
            panels,
            panel_size,
            columns,
            size: None,
            scale: 1.0,
        }
    }

    /// A figure of one panel titled like the panel.
    pub fn single(panel: Panel) -> Self {
        Figure::with_panels(String::new(), vec![panel], (800, 560), 0)
    }

    /// A figure of several panels side by side, each with its own ranges.
    pub fn row(title: impl Into<String>, panels: Vec<Panel>) -> Self {
        Figure::with_panels(title.into(), panels, (640, 520), 0)
    }

    /// A figure of panels in a grid of `columns` per row, each with its own
    /// ranges.
    pub fn grid(title: impl Into<String>, panels: Vec<Panel>, columns: usize) -> Self {
        Figure::with_panels(title.into(), panels, (640, 480), columns.max(1))
    }

    /// Fixes the whole picture's size in pixels (at least 160 x 120); the
    /// panels share it evenly.
    ///
    /// ```
    /// use smact_plot::{Figure, Panel, Series};
    /// let f = Figure::single(Panel::new("", "x", "y").with(Series::line("", vec![(0.0, 0.0), (1.0, 1.0)])))
    ///     .size(1200, 500);
    /// assert_eq!(f.pixel_size(), (1200, 500));
    /// ```
    pub fn size(mut self, width: u32, height: u32) -> Self {
        self.size = Some((width.max(160), height.max(120)));
        self
    }

    /// Multiplies the PNG's pixels by `factor` (0.25 to 8; fonts and lines
    /// grow with it, the layout stays): `scale(300.0 / 96.0)` renders a
    /// 300-dpi PNG of the picture's 96-dpi size, and the PNG says so in its
    /// pHYs chunk. SVG output is unaffected.
    ///
    /// ```
    /// use smact_plot::{Figure, ImageFormat, Panel, Series};
    /// let f = Figure::single(Panel::new("", "x", "y").with(Series::line("", vec![(0.0, 0.0), (1.0, 1.0)])))
    ///     .size(400, 300)
    ///     .scale(2.0);
    /// let png = f.render(ImageFormat::Png).unwrap();
    /// assert_eq!(&png[16..24], &[0, 0, 3, 32, 0, 0, 2, 88]); // 800 x 600 pixels
    /// ```
    pub fn scale(mut self, factor: f64) -> Self {
        self.scale = if factor.is_finite() {
            factor.clamp(0.25, 8.0)
        } else {
            1.0
        };
        self
    }

    /// Rows and columns of the panel grid.
    fn shape(&self) -> (usize, usize) {
        let n = self.panels.len().max(1);
        let cols = if self.columns == 0 {
            n
        } else {
            self.columns.min(n)
        };
        (n.div_ceil(cols), cols)
    }

    /// The picture's size in layout pixels (the SVG's; a PNG's is this times
    /// the scale).
    pub fn pixel_size(&self) -> (u32, u32) {
        if let Some(s) = self.size {
            return s;
        }
        let (rows, cols) = self.shape();
        let title_h = if self.title.is_empty() {
            0
        } else {
            layout::TITLE_H
        };
        (
            self.panel_size.0 * cols as u32,
            self.panel_size.1 * rows as u32 + title_h,
        )
    }

    /// Where every panel, tick, label, legend and colour bar goes, in layout
    /// pixels; what [`Figure::render`] draws.
    pub fn layout(&self) -> Result<Layout, PlotError> {
        Ok(layout::build(self)?.0)
    }

    /// Renders the figure; SVG text as UTF-8 bytes, or PNG bytes.
    pub fn render(&self, format: ImageFormat) -> Result<Vec<u8>, PlotError> {
        let (l, prims) = layout::build(self)?;
        match format {
            ImageFormat::Svg => Ok(render::svg(&prims, l.width, l.height).into_bytes()),
            ImageFormat::Png => render::png(&prims, l.width, l.height, self.scale),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Figure {
        Figure::single(
            Panel::new("t", "x_mm", "y_N")
                .with(Series::line("a", vec![(0.0, 0.0), (1.0, 1.0)]))
                .with(Series::dashed("b", vec![(0.0, 1.0), (1.0, 0.0)]))
                .with(Series::points("c", vec![(0.5, 0.5), (f64::NAN, 1.0)])),
        )
    }

    #[test]
    fn svg_names_its_axes() {
        let svg = String::from_utf8(sample().render(ImageFormat::Svg).unwrap()).unwrap();
        // Keys are drawn as titles in words with their units.
        assert!(svg.contains("X (mm)") && svg.contains("Y (N)"), "{svg}");
    }

    #[test]
    fn png_has_png_signature_and_is_not_blank() {
        let png = sample().render(ImageFormat::Png).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let img = image::load_from_memory(&png).unwrap().to_rgb8();
        assert_eq!(img.dimensions(), (800, 560));
        let non_white = img.pixels().filter(|p| p.0 != [255, 255, 255]).count();
        // Axes, labels and three curves cover well over 1 % of an 800x560 picture.
        assert!(non_white > 800 * 560 / 100, "only {non_white} drawn pixels");
    }

    #[test]
    fn empty_panel_is_an_error_not_a_panic() {
        let f = Figure::single(
            Panel::new("nothing", "x", "y").with(Series::line("nan", vec![(f64::NAN, 0.0)])),
        );
        assert!(matches!(
            f.render(ImageFormat::Svg),
            Err(PlotError::Empty(_))
        ));
    }

    #[test]
    fn log_axis_draws_positive_data_and_refuses_none() {
        let ok = Figure::single(
            Panel::new("log", "disks", "force_N")
                .log_y()
                .with(Series::line("f", vec![(2.0, 400.0), (20.0, 0.1)])),
        );
        assert!(
            String::from_utf8(ok.render(ImageFormat::Svg).unwrap())
                .unwrap()
                .contains("Force (N)")
        );
        let bad = Figure::single(
            Panel::new("log", "x", "y")
                .log_y()
                .with(Series::line("f", vec![(0.0, 0.0), (1.0, -1.0)])),
        );
        assert!(matches!(
            bad.render(ImageFormat::Svg),
            Err(PlotError::Empty(_))
        ));
    }

    #[test]
    fn format_from_extension() {
        assert_eq!(ImageFormat::from_path("a/b.SVG"), Some(ImageFormat::Svg));
        assert_eq!(ImageFormat::from_path("b.png"), Some(ImageFormat::Png));
        assert_eq!(ImageFormat::from_path("b.pdf"), None);
    }

    #[test]
    fn heatmap_draws_one_cell_per_finite_value() {
        let base = || Panel::new("m", "x_mm", "y_mm");
        let count = |p: Panel| {
            let svg =
                String::from_utf8(Figure::single(p).render(ImageFormat::Svg).unwrap()).unwrap();
            svg.matches("<rect").count()
        };
        let vals = vec![1.0, 2.0, f64::NAN, 4.0, 5.0, 6.0];
        let with = count(base().heatmap(vec![0.0, 1.0, 2.0], vec![0.0, 1.0], vals, "v"));
        let all = count(base().heatmap(vec![0.0, 1.0, 2.0], vec![0.0, 1.0], vec![1.0; 6], "v"));
        // The NaN cell is blank: exactly one rectangle fewer.
        assert_eq!(all - with, 1);
    }
}
