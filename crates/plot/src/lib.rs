//! # smact-plot: 2D figures for smact
//!
//! Line and scatter charts rendered to SVG or PNG with plotters and a bundled
//! font (DejaVu Sans, in `assets/fonts`), so no system font or C library is
//! needed. This crate draws; it does not know any physics and does no file
//! I/O: it returns the bytes and the caller writes them.
//!
//! ```
//! use smact_plot::{Figure, Panel, Series, ImageFormat};
//! let panel = Panel::new("Heating", "time_s", "temperature_C")
//!     .with(Series::line("1.1 A", vec![(0.0, 25.0), (0.05, 240.0)]));
//! let svg = Figure::single(panel).render(ImageFormat::Svg).unwrap();
//! assert!(String::from_utf8(svg).unwrap().contains("Heating"));
//! ```

use std::sync::Once;

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::FontStyle;

static FONT: Once = Once::new();
const FONT_BYTES: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
const FONT_NAME: &str = "sans-serif";

fn ensure_font() {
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
}

/// One named curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend label; empty for no legend entry.
    pub label: String,
    /// Points `(x, y)` in the panel's units; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// How to draw it.
    pub style: Style,
    /// Fixed colour (RGB); `None` takes the next colour of the palette.
    pub color: Option<(u8, u8, u8)>,
}

impl Series {
    /// A solid line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            style: Style::Line,
            color: None,
        }
    }
    /// A dashed line.
    pub fn dashed(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            style: Style::Dashed,
            color: None,
        }
    }
    /// The same series in a fixed colour.
    pub fn color(mut self, r: u8, g: u8, b: u8) -> Self {
        self.color = Some((r, g, b));
        self
    }
    /// Markers only.
    pub fn points(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            style: Style::Points,
            color: None,
        }
    }
}

/// One chart: axes with labels (which name their units) and series.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// Panel caption.
    pub title: String,
    /// X-axis label, with unit (`stroke_mm`).
    pub x_label: String,
    /// Y-axis label, with unit (`force_N`).
    pub y_label: String,
    /// Curves.
    pub series: Vec<Series>,
    /// Fixed x range; `None` fits the data.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; `None` fits the data.
    pub y_range: Option<(f64, f64)>,
    /// Logarithmic y axis (non-positive values are not drawn).
    pub log_y: bool,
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
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            x_range: None,
            y_range: None,
            log_y: false,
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
    /// A logarithmic y axis.
    pub fn log_y(mut self) -> Self {
        self.log_y = true;
        self
    }

    fn min_positive_y(&self) -> Option<f64> {
        self.series
            .iter()
            .flat_map(|s| s.points.iter())
            .map(|p| p.1)
            .filter(|y| y.is_finite() && *y > 0.0)
            .min_by(|a, b| a.total_cmp(b))
    }

    /// Fixes the y range.
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    fn data_range(&self) -> Option<((f64, f64), (f64, f64))> {
        let pts = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        let mut it = pts.peekable();
        it.peek()?;
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &(x, y) in it {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let pad = |lo: f64, hi: f64, frac: f64| {
            let span = hi - lo;
            if span <= 0.0 {
                let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
                (lo - d, hi + d)
            } else {
                (lo - span * frac, hi + span * frac)
            }
        };
        let xr = self.x_range.unwrap_or_else(|| pad(x0, x1, 0.0));
        let yr = self.y_range.unwrap_or_else(|| pad(y0, y1, 0.05));
        Some((xr, yr))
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

/// A figure: one or more panels side by side, with an overall title.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Overall title (may be empty).
    pub title: String,
    /// Panels, laid out left to right.
    pub panels: Vec<Panel>,
    /// Size in pixels of one panel (width, height).
    pub panel_size: (u32, u32),
    /// Panels per row; 0 puts them all in one row.
    pub columns: usize,
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

impl Figure {
    /// A figure of one panel titled like the panel.
    pub fn single(panel: Panel) -> Self {
        Figure {
            title: String::new(),
            panels: vec![panel],
            panel_size: (800, 560),
            columns: 0,
        }
    }

    /// A figure of several panels side by side.
    pub fn row(title: impl Into<String>, panels: Vec<Panel>) -> Self {
        Figure {
            title: title.into(),
            panels,
            panel_size: (640, 520),
            columns: 0,
        }
    }

    /// A figure of panels in a grid of `columns` per row.
    pub fn grid(title: impl Into<String>, panels: Vec<Panel>, columns: usize) -> Self {
        Figure {
            title: title.into(),
            panels,
            panel_size: (640, 480),
            columns: columns.max(1),
        }
    }

    fn layout(&self) -> (u32, u32) {
        let n = self.panels.len().max(1);
        let cols = if self.columns == 0 {
            n
        } else {
            self.columns.min(n)
        };
        (n.div_ceil(cols) as u32, cols as u32)
    }

    /// Renders the figure; SVG text as UTF-8 bytes, or PNG bytes.
    pub fn render(&self, format: ImageFormat) -> Result<Vec<u8>, PlotError> {
        ensure_font();
        let (rows, cols) = self.layout();
        let title_h = if self.title.is_empty() { 0 } else { 40 };
        let size = (self.panel_size.0 * cols, self.panel_size.1 * rows + title_h);
        match format {
            ImageFormat::Svg => {
                let mut text = String::new();
                {
                    let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
                    self.draw(&root, title_h)?;
                    root.present()
                        .map_err(|e| PlotError::Backend(e.to_string()))?;
                }
                Ok(text.into_bytes())
            }
            ImageFormat::Png => {
                let mut rgb = vec![0u8; (size.0 * size.1 * 3) as usize];
                {
                    let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
                    self.draw(&root, title_h)?;
                    root.present()
                        .map_err(|e| PlotError::Backend(e.to_string()))?;
                }
                let img = image::RgbImage::from_raw(size.0, size.1, rgb)
                    .ok_or_else(|| PlotError::Backend("image buffer size mismatch".into()))?;
                let mut out = std::io::Cursor::new(Vec::new());
                img.write_to(&mut out, image::ImageOutputFormat::Png)
                    .map_err(|e| PlotError::Backend(e.to_string()))?;
                Ok(out.into_inner())
            }
        }
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, plotters::coord::Shift>,
        title_h: u32,
    ) -> Result<(), PlotError> {
        let be = |e: DrawingAreaErrorKind<DB::ErrorType>| PlotError::Backend(e.to_string());
        root.fill(&WHITE).map_err(be)?;
        let body = if title_h > 0 {
            let (top, rest) = root.split_vertically(title_h);
            top.titled(&self.title, (FONT_NAME, 24)).map_err(be)?;
            rest
        } else {
            root.clone()
        };
        let (rows, cols) = self.layout();
        let areas = body.split_evenly((rows as usize, cols as usize));
        for (panel, area) in self.panels.iter().zip(areas.iter()) {
            let ((x0, x1), (y0, y1)) = panel
                .data_range()
                .ok_or_else(|| PlotError::Empty(panel.title.clone()))?;
            let mut builder = ChartBuilder::on(area);
            builder
                .caption(&panel.title, (FONT_NAME, 20))
                .margin(12)
                .x_label_area_size(44)
                .y_label_area_size(64);
            if panel.log_y {
                let lo = panel
                    .min_positive_y()
                    .ok_or_else(|| PlotError::Empty(panel.title.clone()))?;
                let (y0, y1) = panel.y_range.unwrap_or((lo / 1.5, y1.max(lo) * 1.5));
                let mut chart = builder
                    .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
                    .map_err(be)?;
                fill_chart(&mut chart, panel)?;
            } else {
                let mut chart = builder.build_cartesian_2d(x0..x1, y0..y1).map_err(be)?;
                fill_chart(&mut chart, panel)?;
            }
        }
        Ok(())
    }
}

/// The points thinned to at most four per column of `columns` equal x
/// buckets (first, lowest, highest, last, in their original order), which
/// draws the same picture as the full series at that resolution.
fn envelope(pts: &[(f64, f64)], columns: usize) -> Vec<(f64, f64)> {
    let (x0, x1) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.0), b.max(p.0))
        });
    if x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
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

/// Draws a panel's mesh, series and legend into a chart of any y axis.
fn fill_chart<'a, DB, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, Y>>,
    panel: &Panel,
) -> Result<(), PlotError>
where
    DB: DrawingBackend + 'a,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let be = |e: DrawingAreaErrorKind<DB::ErrorType>| PlotError::Backend(e.to_string());
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .label_style((FONT_NAME, 14))
        .axis_desc_style((FONT_NAME, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(be)?;
    let mut any_label = false;
    for (i, s) in panel.series.iter().enumerate() {
        let n = panel.series.len();
        // A family of more curves than the palette has colours runs
        // from blue to red in order, so neighbours stay distinguishable.
        let auto = if n > PALETTE.len() {
            let (r, g, b) = HSLColor(0.66 * (1.0 - i as f64 / (n - 1) as f64), 0.75, 0.45).rgb();
            RGBColor(r, g, b)
        } else {
            PALETTE[i % PALETTE.len()]
        };
        let color = s.color.map(|(r, g, b)| RGBColor(r, g, b)).unwrap_or(auto);
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect();
        // A dense, jagged series (a switching current) drawn as a thick
        // polyline grows miter spikes at its reversals: thin it to an envelope
        // of four points per pixel column and draw it one pixel wide.
        let width_px = chart.plotting_area().dim_in_pixel().0.max(1) as usize;
        let dense = pts.len() > 2 * width_px && s.style != Style::Points;
        let pts = if dense { envelope(&pts, width_px) } else { pts };
        let stroke = if dense { 1 } else { 2 };
        let anno = match s.style {
            Style::Line => chart
                .draw_series(LineSeries::new(pts, color.stroke_width(stroke)))
                .map_err(be)?,
            Style::Dashed => chart
                .draw_series(DashedLineSeries::new(pts, 8, 5, color.stroke_width(stroke)))
                .map_err(be)?,
            Style::Points => chart
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 3, color.filled())))
                .map_err(be)?,
        };
        if !s.label.is_empty() {
            any_label = true;
            anno.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
            });
        }
    }
    if any_label {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT_NAME, 13))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(be)?;
    }
    Ok(())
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
        assert!(svg.contains("x_mm") && svg.contains("y_N"));
    }

    #[test]
    fn png_has_png_signature_and_is_not_blank() {
        let png = sample().render(ImageFormat::Png).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let img = image::load_from_memory(&png).unwrap().to_rgb8();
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
                .contains("force_N")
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
    fn format_from_extension() {
        assert_eq!(ImageFormat::from_path("a/b.SVG"), Some(ImageFormat::Svg));
        assert_eq!(ImageFormat::from_path("b.png"), Some(ImageFormat::Png));
        assert_eq!(ImageFormat::from_path("b.pdf"), None);
    }
}
