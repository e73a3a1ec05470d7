//! The display list of a laid-out figure and its two writers: SVG text
//! (written here, with real dashes and a gradient colour bar) and PNG
//! (rasterised by plotters' bitmap backend at twice the size and averaged
//! down, which smooths lines and text).

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontFamily, FontStyle, FontTransform};

use crate::layout::{Anchor, Rect, TextBox};
use crate::{FONT_NAME, PlotError};

/// An RGB colour.
pub(crate) type Rgb = (u8, u8, u8);

/// The em size of the bundled font per unit of "size" (ascent + descent):
/// DejaVu Sans has 2048 units per em and 1901 + 483 units of ascent and
/// descent.
pub(crate) const EM_PER_SIZE: f64 = 2048.0 / 2384.0;

/// One drawing primitive in image pixels (y down).
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Prim {
    /// A rectangle, filled and/or stroked.
    Rect {
        r: Rect,
        fill: Option<Rgb>,
        stroke: Option<(Rgb, f64)>,
    },
    /// A polyline, optionally dashed `(on, off)`.
    Path {
        pts: Vec<(f64, f64)>,
        color: Rgb,
        width: f64,
        dash: Option<(f64, f64)>,
    },
    /// A filled circle (a marker).
    Circle { c: (f64, f64), r: f64, fill: Rgb },
    /// A filled polygon (a band), no outline.
    Polygon { pts: Vec<(f64, f64)>, fill: Rgb },
    /// A line of text.
    Text(TextBox),
    /// A vertical colour gradient, `stops[0]` at the bottom.
    Gradient { r: Rect, stops: Vec<Rgb> },
}

fn num(v: f64) -> String {
    let s = format!("{v:.2}");
    let t = s.trim_end_matches('0').trim_end_matches('.');
    if t == "-0" { "0".into() } else { t.into() }
}

fn hex(c: Rgb) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// The display list as an SVG document of `w` x `h` pixels.
pub(crate) fn svg(prims: &[Prim], w: u32, h: u32) -> String {
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n"
    );
    s += &format!("<rect x=\"0\" y=\"0\" width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n");
    let mut gradients = 0;
    for p in prims {
        match p {
            Prim::Rect { r, fill, stroke } => {
                s += &format!(
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"",
                    num(r.x0),
                    num(r.y0),
                    num(r.width()),
                    num(r.height()),
                    fill.map(hex).unwrap_or_else(|| "none".into())
                );
                if let Some((c, sw)) = stroke {
                    s += &format!(" stroke=\"{}\" stroke-width=\"{}\"", hex(*c), num(*sw));
                }
                s += "/>\n";
            }
            Prim::Path {
                pts,
                color,
                width,
                dash,
            } => {
                let points: Vec<String> = pts
                    .iter()
                    .map(|(x, y)| format!("{},{}", num(*x), num(*y)))
                    .collect();
                s += &format!(
                    "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\" stroke-linecap=\"butt\"",
                    points.join(" "),
                    hex(*color),
                    num(*width)
                );
                if let Some((on, off)) = dash {
                    s += &format!(" stroke-dasharray=\"{} {}\"", num(*on), num(*off));
                }
                s += "/>\n";
            }
            Prim::Polygon { pts, fill } => {
                let points: Vec<String> = pts
                    .iter()
                    .map(|(x, y)| format!("{},{}", num(*x), num(*y)))
                    .collect();
                s += &format!(
                    "<polygon points=\"{}\" fill=\"{}\" stroke=\"none\"/>\n",
                    points.join(" "),
                    hex(*fill)
                );
            }
            Prim::Circle { c, r, fill } => {
                s += &format!(
                    "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>\n",
                    num(c.0),
                    num(c.1),
                    num(*r),
                    hex(*fill)
                );
            }
            Prim::Text(t) => {
                let anchor = match t.anchor {
                    Anchor::Start => "start",
                    Anchor::Middle => "middle",
                    Anchor::End => "end",
                };
                s += &format!(
                    "<text x=\"{}\" y=\"{}\" font-family=\"DejaVu Sans, Verdana, sans-serif\" font-size=\"{}\" text-anchor=\"{anchor}\" fill=\"{}\"",
                    num(t.x),
                    num(t.y),
                    num(t.size * EM_PER_SIZE),
                    hex(t.color)
                );
                if t.vertical {
                    s += &format!(" transform=\"rotate(-90 {} {})\"", num(t.x), num(t.y));
                }
                s += &format!(">{}</text>\n", escape(&t.text));
            }
            Prim::Gradient { r, stops } => {
                gradients += 1;
                let id = format!("smact-plot-gradient-{gradients}");
                s += &format!(
                    "<defs><linearGradient id=\"{id}\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">"
                );
                let n = stops.len().max(2) - 1;
                for (i, c) in stops.iter().enumerate() {
                    s += &format!(
                        "<stop offset=\"{}\" stop-color=\"{}\"/>",
                        num(i as f64 / n as f64),
                        hex(*c)
                    );
                }
                s += "</linearGradient></defs>\n";
                s += &format!(
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"url(#{id})\"/>\n",
                    num(r.x0),
                    num(r.y0),
                    num(r.width()),
                    num(r.height())
                );
            }
        }
    }
    s += "</svg>\n";
    s
}

/// Splits a polyline into its dashes of `on` pixels with gaps of `off`.
pub(crate) fn dashes(pts: &[(f64, f64)], on: f64, off: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    if pts.len() < 2 || on <= 0.0 || off < 0.0 {
        return out;
    }
    let mut drawing = true;
    let mut left = on;
    let mut cur = vec![pts[0]];
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let mut t = 0.0;
        while len - t > left {
            t += left;
            let p = (a.0 + (b.0 - a.0) * t / len, a.1 + (b.1 - a.1) * t / len);
            if drawing {
                cur.push(p);
                out.push(std::mem::take(&mut cur));
                left = off;
            } else {
                cur = vec![p];
                left = on;
            }
            drawing = !drawing;
        }
        left -= len - t;
        if drawing {
            cur.push(b);
        }
    }
    if drawing && cur.len() >= 2 {
        out.push(cur);
    }
    out
}

/// The display list rasterised to PNG bytes at `scale` pixels per unit
/// (`w` x `h` units), with a pHYs chunk of 96 x `scale` dots per inch.
pub(crate) fn png(prims: &[Prim], w: u32, h: u32, scale: f64) -> Result<Vec<u8>, PlotError> {
    crate::check_png_size(w, h, scale)?;
    let fw = ((w as f64 * scale).round() as u32).max(1);
    let fh = ((h as f64 * scale).round() as u32).max(1);
    // Supersample twice unless the picture is huge.
    let ss: u32 = if (fw as u64) * (fh as u64) <= 9_000_000 {
        2
    } else {
        1
    };
    let (bw, bh) = (fw * ss, fh * ss);
    let k = scale * ss as f64;
    let mut buf = vec![255u8; (bw as usize) * (bh as usize) * 3];
    {
        let mut be = BitMapBackend::with_buffer(&mut buf, (bw, bh));
        for p in prims {
            draw_prim(&mut be, p, k).map_err(|e| PlotError::Backend(e.to_string()))?;
        }
        be.present()
            .map_err(|e| PlotError::Backend(e.to_string()))?;
    }
    let rgb = if ss == 1 {
        buf
    } else {
        let mut out = vec![0u8; (fw as usize) * (fh as usize) * 3];
        let row = bw as usize * 3;
        for y in 0..fh as usize {
            for x in 0..fw as usize {
                for c in 0..3 {
                    let i = 2 * y * row + 2 * x * 3 + c;
                    let sum = buf[i] as u32
                        + buf[i + 3] as u32
                        + buf[i + row] as u32
                        + buf[i + row + 3] as u32;
                    out[(y * fw as usize + x) * 3 + c] = ((sum + 2) / 4) as u8;
                }
            }
        }
        out
    };
    let img = image::RgbImage::from_raw(fw, fh, rgb)
        .ok_or_else(|| PlotError::Backend("image buffer size mismatch".into()))?;
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageOutputFormat::Png)
        .map_err(|e| PlotError::Backend(e.to_string()))?;
    Ok(with_dpi(out.into_inner(), 96.0 * scale))
}

fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

/// The PNG with a pHYs chunk (physical pixel size) after its header.
fn with_dpi(png: Vec<u8>, dpi: f64) -> Vec<u8> {
    const IHDR_END: usize = 8 + 4 + 4 + 13 + 4;
    if png.len() < IHDR_END || &png[12..16] != b"IHDR" {
        return png;
    }
    let ppm = (dpi / 0.0254).round() as u32;
    let mut chunk = Vec::with_capacity(21);
    chunk.extend_from_slice(&9u32.to_be_bytes());
    chunk.extend_from_slice(b"pHYs");
    chunk.extend_from_slice(&ppm.to_be_bytes());
    chunk.extend_from_slice(&ppm.to_be_bytes());
    chunk.push(1);
    let crc = crc32(&chunk[4..]);
    chunk.extend_from_slice(&crc.to_be_bytes());
    let mut out = Vec::with_capacity(png.len() + chunk.len());
    out.extend_from_slice(&png[..IHDR_END]);
    out.extend_from_slice(&chunk);
    out.extend_from_slice(&png[IHDR_END..]);
    out
}

type BeResult = Result<(), String>;

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

fn ipt(p: (f64, f64), k: f64) -> (i32, i32) {
    ((p.0 * k).round() as i32, (p.1 * k).round() as i32)
}

fn thick_line(
    be: &mut BitMapBackend<'_>,
    pts: &[(f64, f64)],
    color: Rgb,
    width: f64,
    k: f64,
) -> BeResult {
    let style = RGBColor(color.0, color.1, color.2).filled();
    let w = width * k;
    if w < 1.5 {
        for s in pts.windows(2) {
            be.draw_line(ipt(s[0], k), ipt(s[1], k), &style)
                .map_err(err)?;
        }
        return Ok(());
    }
    let half = w / 2.0;
    for (i, s) in pts.windows(2).enumerate() {
        let (a, b) = ((s[0].0 * k, s[0].1 * k), (s[1].0 * k, s[1].1 * k));
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        if len < 1e-9 {
            continue;
        }
        if (b.0 - a.0).abs() < 0.5 || (b.1 - a.1).abs() < 0.5 {
            // Upright or level (most of a switching signal): a plain box.
            let (x0, x1) = (a.0.min(b.0) - half, a.0.max(b.0) + half);
            let (y0, y1) = (a.1.min(b.1) - half, a.1.max(b.1) + half);
            be.draw_rect(
                (x0.round() as i32, y0.round() as i32),
                (
                    (x1.round() as i32).max(x0.round() as i32 + 1),
                    (y1.round() as i32).max(y0.round() as i32 + 1),
                ),
                &style,
                true,
            )
            .map_err(err)?;
            continue;
        }
        let (nx, ny) = (-(b.1 - a.1) / len * half, (b.0 - a.0) / len * half);
        let quad = [
            (a.0 + nx, a.1 + ny),
            (b.0 + nx, b.1 + ny),
            (b.0 - nx, b.1 - ny),
            (a.0 - nx, a.1 - ny),
        ];
        be.fill_polygon(
            quad.iter()
                .map(|p| (p.0.round() as i32, p.1.round() as i32)),
            &style,
        )
        .map_err(err)?;
        // A round join where the line turns by more than about 15 degrees
        // (on a smooth curve the quads meet closely enough, and a disc
        // would show as a bead).
        let turns = i > 0 && {
            let (p, q) = (pts[i - 1], pts[i]);
            let (ux, uy) = (q.0 - p.0, q.1 - p.1);
            let (vx, vy) = (s[1].0 - s[0].0, s[1].1 - s[0].1);
            let norm = (ux * ux + uy * uy).sqrt() * (vx * vx + vy * vy).sqrt();
            norm > 0.0 && (ux * vx + uy * vy) / norm < 0.966
        };
        if turns {
            be.draw_circle(
                (a.0.round() as i32, a.1.round() as i32),
                (half - 0.5).max(0.0).round() as u32,
                &style,
                true,
            )
            .map_err(err)?;
        }
    }
    Ok(())
}

fn draw_prim(be: &mut BitMapBackend<'_>, p: &Prim, k: f64) -> BeResult {
    match p {
        Prim::Rect { r, fill, stroke } => {
            if let Some(c) = fill {
                let style = RGBColor(c.0, c.1, c.2).filled();
                be.draw_rect(ipt((r.x0, r.y0), k), ipt((r.x1, r.y1), k), &style, true)
                    .map_err(err)?;
            }
            if let Some((c, sw)) = stroke {
                let style = RGBColor(c.0, c.1, c.2).filled();
                let hw = (sw * k / 2.0).max(0.5);
                let (x0, y0, x1, y1) = (r.x0 * k, r.y0 * k, r.x1 * k, r.y1 * k);
                let edges = [
                    (x0 - hw, y0 - hw, x1 + hw, y0 + hw),
                    (x0 - hw, y1 - hw, x1 + hw, y1 + hw),
                    (x0 - hw, y0 - hw, x0 + hw, y1 + hw),
                    (x1 - hw, y0 - hw, x1 + hw, y1 + hw),
                ];
                for (a, b, c, d) in edges {
                    // The bitmap fills [x0, x1) x [y0, y1): keep a pixel at least.
                    let (a, b) = (a.round() as i32, b.round() as i32);
                    let (c, d) = ((c.round() as i32).max(a + 1), (d.round() as i32).max(b + 1));
                    be.draw_rect((a, b), (c, d), &style, true).map_err(err)?;
                }
            }
        }
        Prim::Path {
            pts,
            color,
            width,
            dash,
        } => match dash {
            Some((on, off)) => {
                for d in dashes(pts, *on, *off) {
                    thick_line(be, &d, *color, *width, k)?;
                }
            }
            None => thick_line(be, pts, *color, *width, k)?,
        },
        Prim::Polygon { pts, fill } => {
            let style = RGBColor(fill.0, fill.1, fill.2).filled();
            be.fill_polygon(pts.iter().map(|&q| ipt(q, k)), &style)
                .map_err(err)?;
        }
        Prim::Circle { c, r, fill } => {
            let style = RGBColor(fill.0, fill.1, fill.2).filled();
            be.draw_circle(ipt(*c, k), (r * k).round() as u32, &style, true)
                .map_err(err)?;
        }
        Prim::Text(t) => {
            let size = t.size * k;
            let mut font = FontDesc::new(FontFamily::Name(FONT_NAME), size, FontStyle::Normal);
            if t.vertical {
                font = font.transform(FontTransform::Rotate270);
            }
            let h = match t.anchor {
                Anchor::Start => HPos::Left,
                Anchor::Middle => HPos::Center,
                Anchor::End => HPos::Right,
            };
            let colour = RGBColor(t.color.0, t.color.1, t.color.2);
            let style = TextStyle::from(font)
                .color(&colour)
                .pos(Pos::new(h, VPos::Top));
            // The bundled-font rasteriser puts the baseline half a size
            // below the anchor point (to the right of it when rotated).
            let pos = if t.vertical {
                (
                    (t.x * k - size / 2.0).round() as i32,
                    (t.y * k).round() as i32,
                )
            } else {
                (
                    (t.x * k).round() as i32,
                    (t.y * k - size / 2.0).round() as i32,
                )
            };
            be.draw_text(&t.text, &style, pos).map_err(err)?;
        }
        Prim::Gradient { r, stops } => {
            let (y0, y1) = ((r.y0 * k).round() as i32, (r.y1 * k).round() as i32);
            let (x0, x1) = ((r.x0 * k).round() as i32, (r.x1 * k).round() as i32);
            let n = (y1 - y0).max(1);
            for y in y0..y1 {
                let t = 1.0 - (y - y0) as f64 / n as f64;
                let c = crate::layout::interpolate(stops, t);
                be.draw_rect(
                    (x0, y),
                    (x1, y + 1),
                    &RGBColor(c.0, c.1, c.2).filled(),
                    true,
                )
                .map_err(err)?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dashes_alternate_with_the_given_lengths() {
        let d = dashes(&[(0.0, 0.0), (10.0, 0.0), (10.0, 12.0)], 4.0, 3.0);
        // 22 px of path: dashes at 0-4, 7-11 (around the corner), 14-18, 21-22.
        assert_eq!(d.len(), 4);
        assert_eq!(d[0], vec![(0.0, 0.0), (4.0, 0.0)]);
        assert_eq!(d[1], vec![(7.0, 0.0), (10.0, 0.0), (10.0, 1.0)]);
        assert_eq!(d[2], vec![(10.0, 4.0), (10.0, 8.0)]);
    }

    #[test]
    fn crc_of_a_known_string() {
        assert_eq!(crc32(b"123456789"), 0xcbf4_3926);
    }
}
