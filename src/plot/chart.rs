//! Line/point charts of a few (x, y) series to PNG or SVG with plotters.
//!
//! Text is drawn with the DejaVu Sans cut in `assets/fonts/` (embedded in the binary and
//! registered with plotters' `ab_glyph` renderer), so no system font or fontconfig is needed.
//! PNG files are encoded with the `png` crate from plotters' RGB buffer.

use std::path::Path;
use std::sync::Once;

use anyhow::{anyhow, bail, Context, Result};
use plotters::coord::Shift;
use plotters::prelude::*;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_err() {
            panic!("the embedded font assets/fonts/DejaVuSans.ttf does not load");
        }
    });
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Style {
    #[default]
    Line,
    Points,
    Both,
}

impl std::str::FromStr for Style {
    type Err = anyhow::Error;
    fn from_str(s: &str) -> Result<Self> {
        Ok(match s {
            "line" | "lines" => Style::Line,
            "points" | "markers" => Style::Points,
            "both" | "linespoints" => Style::Both,
            _ => bail!("style {s:?}: expected line, points or both"),
        })
    }
}

#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    /// (x, y) in drawing order; a non-finite value breaks the line.
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

#[derive(Debug, Clone)]
pub struct Chart {
    pub title: String,
    pub xlabel: String,
    pub ylabel: String,
    pub series: Vec<Series>,
    /// Axis limits; `None` ends come from the data.
    pub xrange: (Option<f64>, Option<f64>),
    pub yrange: (Option<f64>, Option<f64>),
    pub size: (u32, u32),
}

/// Colour-blind-safe palette (Okabe & Ito), black last.
const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(240, 228, 66),
    RGBColor(0, 0, 0),
];

/// Output format by the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Png,
    Svg,
}

impl Format {
    pub fn of(path: &Path) -> Result<Format> {
        match path.extension().and_then(|e| e.to_str()).map(|e| e.to_ascii_lowercase()).as_deref() {
            Some("png") => Ok(Format::Png),
            Some("svg") => Ok(Format::Svg),
            _ => bail!("{}: the output must end in .png or .svg", path.display()),
        }
    }
}

fn span(vals: impl Iterator<Item = f64>, fixed: (Option<f64>, Option<f64>)) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    } else if hi - lo <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        let d = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        (lo, hi) = (lo - d, hi + d);
    } else {
        let pad = 0.03 * (hi - lo);
        (lo, hi) = (lo - pad, hi + pad);
    }
    let (lo, hi) = (fixed.0.unwrap_or(lo), fixed.1.unwrap_or(hi));
    if hi > lo {
        (lo, hi)
    } else {
        (lo, lo + 1.0)
    }
}

fn draw_on<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, c: &Chart) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("drawing the chart: {e:?}");
    root.fill(&WHITE).map_err(e)?;
    let xs = span(c.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)), c.xrange);
    let ys = span(c.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)), c.yrange);
    let mut b = ChartBuilder::on(root);
    b.margin(18).x_label_area_size(50).y_label_area_size(80);
    if !c.title.is_empty() {
        b.caption(&c.title, ("sans-serif", 22));
    }
    let mut chart = b.build_cartesian_2d(xs.0..xs.1, ys.0..ys.1).map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(&c.xlabel)
        .y_desc(&c.ylabel)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .max_light_lines(0)
        .bold_line_style(RGBColor(225, 225, 225))
        .draw()
        .map_err(e)?;
    for (i, s) in c.series.iter().enumerate() {
        let colour = PALETTE[i % PALETTE.len()];
        let line = ShapeStyle { color: colour.to_rgba(), filled: false, stroke_width: 2 };
        let clip = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
        if s.style != Style::Points {
            // One path per run of finite points.
            for run in s.points.split(|p| !clip(p)).filter(|r| !r.is_empty()) {
                chart.draw_series(LineSeries::new(run.iter().copied(), line)).map_err(e)?;
            }
        }
        if s.style != Style::Line {
            chart
                .draw_series(s.points.iter().filter(|p| clip(p)).map(|&p| Circle::new(p, 3, colour.filled())))
                .map_err(e)?;
        }
        // The legend entry: an empty series carrying the label and the sample.
        let ann = chart.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>()).map_err(e)?;
        ann.label(&s.label);
        match s.style {
            Style::Points => {
                ann.legend(move |(x, y)| Circle::new((x + 10, y), 3, colour.filled()));
            }
            _ => {
                ann.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], line));
            }
        }
    }
    if c.series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// Draws the chart into a PNG file's bytes.
pub fn png_bytes(c: &Chart) -> Result<Vec<u8>> {
    register_font();
    let (w, h) = c.size;
    let mut rgb = vec![255u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw_on(&root, c)?;
    }
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, w, h);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Best);
    enc.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    enc.write_header()?.write_image_data(&rgb)?;
    Ok(out)
}

/// Draws the chart as SVG text.
pub fn svg_text(c: &Chart) -> Result<String> {
    register_font();
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, c.size).into_drawing_area();
        draw_on(&root, c)?;
    }
    Ok(s)
}

/// Writes the chart to `path`, PNG or SVG by its extension.
pub fn save(c: &Chart, path: &Path) -> Result<()> {
    let bytes = match Format::of(path)? {
        Format::Png => png_bytes(c)?,
        Format::Svg => svg_text(c)?.into_bytes(),
    };
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).with_context(|| format!("creating {}", d.display()))?;
    }
    std::fs::write(path, bytes).with_context(|| format!("writing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart() -> Chart {
        let sine: Vec<(f64, f64)> = (0..200).map(|i| (i as f64 * 0.01, (i as f64 * 0.05).sin())).collect();
        let cos: Vec<(f64, f64)> = (0..40).map(|i| (i as f64 * 0.05, (i as f64 * 0.25).cos())).collect();
        Chart {
            title: "Gauge swlz: rsph vs DualSPHysics".into(),
            xlabel: "time [s]".into(),
            ylabel: "swlz [m]".into(),
            series: vec![
                Series { label: "rsph".into(), points: sine, style: Style::Line },
                Series { label: "experiment".into(), points: cos, style: Style::Points },
            ],
            xrange: (None, None),
            yrange: (None, None),
            size: (640, 400),
        }
    }

    fn decode(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
        let dec = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut r = dec.read_info().unwrap();
        let mut buf = vec![0; r.output_buffer_size()];
        let info = r.next_frame(&mut buf).unwrap();
        assert_eq!(info.color_type, png::ColorType::Rgb);
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    /// Count of pixels in a box that have the given colour (within a little antialiasing).
    fn count(px: &[u8], w: u32, (x0, y0, x1, y1): (u32, u32, u32, u32), rgb: RGBColor) -> usize {
        let mut n = 0;
        for y in y0..y1 {
            for x in x0..x1 {
                let i = 3 * (y * w + x) as usize;
                let d = (px[i] as i32 - rgb.0 as i32).abs() + (px[i + 1] as i32 - rgb.1 as i32).abs() + (px[i + 2] as i32 - rgb.2 as i32).abs();
                n += (d < 30) as usize;
            }
        }
        n
    }

    #[test]
    fn png_and_svg_files() {
        let dir = std::env::temp_dir().join(format!("rsph-plot-chart-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let c = chart();
        let (p, s) = (dir.join("sub/c.png"), dir.join("c.svg"));
        save(&c, &p).unwrap();
        save(&c, &s).unwrap();
        assert!(save(&c, &dir.join("c.pdf")).is_err());

        let (w, h, px) = decode(&std::fs::read(&p).unwrap());
        assert_eq!((w, h), (640, 400));
        // The plot area (inside the axes) holds both series' colours; the corner stays white.
        let area = (100, 60, 620, 340);
        assert!(count(&px, w, area, PALETTE[0]) > 200, "line pixels");
        assert!(count(&px, w, area, PALETTE[1]) > 100, "marker pixels");
        assert_eq!(count(&px, w, (0, 0, 10, 10), WHITE), 100);
        // Text is rasterised: dark pixels in the title band and left of the axis (tick labels).
        let dark = |b| count(&px, w, b, BLACK);
        assert!(dark((150, 0, 490, 40)) > 50, "title pixels");
        assert!(dark((0, 60, 95, 340)) > 50, "y tick labels and description");

        let svg = std::fs::read_to_string(&s).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..60.min(svg.len())]);
        // plotters writes each text on a line of its own
        for t in ["Gauge swlz: rsph vs DualSPHysics", "swlz [m]", "time [s]", "rsph", "experiment"] {
            assert!(svg.contains(&format!("\n{t}\n</text>")), "text {t:?} missing");
        }
        // the line series: its polyline and its legend sample; the points: 40 circles and one in the legend
        assert_eq!(svg.matches("<polyline fill=\"none\" opacity=\"1\" stroke=\"#0072B2\"").count(), 2);
        assert_eq!(svg.matches("<circle").count(), 41);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn broken_lines_and_flat_data() {
        let mut c = chart();
        c.series = vec![Series {
            label: String::new(),
            points: vec![(0.0, 1.0), (1.0, 1.0), (2.0, f64::NAN), (3.0, 1.0), (4.0, 1.0)],
            style: Style::Line,
        }];
        let svg = svg_text(&c).unwrap();
        assert_eq!(svg.matches("stroke=\"#0072B2\"").count(), 2, "the NaN splits the line");
        assert!(!svg.contains("<circle"));
        let (lo, hi) = span([2.0, 2.0].into_iter(), (None, None));
        assert!((lo - 1.9).abs() < 1e-12 && (hi - 2.1).abs() < 1e-12, "flat data widened: {lo} {hi}");
        assert_eq!(span(std::iter::empty(), (Some(-1.0), None)), (-1.0, 1.0));
    }
}
