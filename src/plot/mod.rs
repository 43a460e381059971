//! `rsph plot`: gauge series, profiles and reference data overlaid in one chart, to PNG or SVG.
//!
//! - [`series`] reads a CSV table (DualSPHysics gauges, MeasureTool, RunPARTs, analytic and
//!   experiment files) into named numeric columns;
//! - [`chart`] draws (x, y) series with plotters and an embedded font;
//! - this module turns series specifications (`FILE:XCOL:YCOL,YCOL@COL=VALUE`) and run folders
//!   into charts.

pub mod chart;
pub mod series;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

use chart::{Chart, Format, Series, Style};
use series::{read_table, Table};

/// One `FILE[:XCOL]:YCOLS[@COL=VALUE...]` argument.
#[derive(Debug, Clone, PartialEq)]
pub struct SeriesSpec {
    pub path: PathBuf,
    /// `None`: the table's time column, else its first.
    pub x: Option<String>,
    /// Empty: every column that varies ([`Table::default_ys`]).
    pub ys: Vec<String>,
    /// Keep the rows whose COL is nearest to VALUE.
    pub filters: Vec<(String, f64)>,
}

/// Parses `FILE`, `FILE:YCOL[,YCOL..]` or `FILE:XCOL:YCOL[,YCOL..]`, each optionally followed by
/// `@COL=VALUE` filters. A path that exists as given is taken whole (even with `:` or `@` in it).
pub fn parse_spec(s: &str) -> Result<SeriesSpec> {
    let whole = |p: &str| SeriesSpec { path: PathBuf::from(p), x: None, ys: Vec::new(), filters: Vec::new() };
    if Path::new(s).is_file() {
        return Ok(whole(s));
    }
    let mut parts = s.split('@');
    let head = parts.next().unwrap_or("");
    let mut filters = Vec::new();
    for f in parts {
        let Some((c, v)) = f.split_once('=') else {
            bail!("{s}: filter {f:?} is not COL=VALUE");
        };
        let v: f64 = v.trim().parse().with_context(|| format!("{s}: filter {f:?}: {v:?} is not a number"))?;
        filters.push((c.trim().to_string(), v));
    }
    let cols = |c: &str| -> Vec<String> { c.split(',').map(str::trim).filter(|c| !c.is_empty()).map(String::from).collect() };
    let mut spec = if Path::new(head).is_file() {
        whole(head)
    } else if let Some((a, ys)) = head.rsplit_once(':').filter(|(a, _)| Path::new(a).is_file()) {
        SeriesSpec { ys: cols(ys), ..whole(a) }
    } else if let Some((a, x, ys)) = head
        .rsplit_once(':')
        .and_then(|(a, ys)| a.rsplit_once(':').map(|(a, x)| (a, x, ys)))
        .filter(|(a, _, _)| Path::new(a).is_file())
    {
        let x = x.trim();
        SeriesSpec { x: (!x.is_empty()).then(|| x.to_string()), ys: cols(ys), ..whole(a) }
    } else {
        bail!("{s}: no such file (a series is FILE, FILE:YCOL[,YCOL..] or FILE:XCOL:YCOL[,YCOL..], then @COL=VALUE filters)");
    };
    spec.filters = filters;
    Ok(spec)
}

/// Everything of a chart that is not its data.
#[derive(Debug, Clone)]
pub struct Options {
    pub title: Option<String>,
    pub xlabel: Option<String>,
    pub ylabel: Option<String>,
    /// One per series (each Y column of each file, in order); missing ones are made up.
    pub labels: Vec<String>,
    /// One per file; missing ones are lines.
    pub styles: Vec<Style>,
    /// Plot the X column vertically (profiles: velocity across, height up).
    pub swap: bool,
    pub xrange: (Option<f64>, Option<f64>),
    pub yrange: (Option<f64>, Option<f64>),
    pub size: (u32, u32),
}

impl Default for Options {
    fn default() -> Self {
        Options {
            title: None,
            xlabel: None,
            ylabel: None,
            labels: Vec::new(),
            styles: Vec::new(),
            swap: false,
            xrange: (None, None),
            yrange: (None, None),
            size: (900, 560),
        }
    }
}

/// `MIN:MAX`, either end may be empty: `0:1.5`, `:2`, `-1:`.
pub fn parse_range(s: &str) -> Result<(Option<f64>, Option<f64>)> {
    let Some((a, b)) = s.split_once(':') else {
        bail!("range {s:?}: expected MIN:MAX (an end may be left empty)");
    };
    let end = |v: &str| -> Result<Option<f64>> {
        let v = v.trim();
        if v.is_empty() {
            Ok(None)
        } else {
            Ok(Some(v.parse().with_context(|| format!("range {s:?}: {v:?} is not a number"))?))
        }
    };
    Ok((end(a)?, end(b)?))
}

/// `WIDTHxHEIGHT` in pixels.
pub fn parse_size(s: &str) -> Result<(u32, u32)> {
    let (w, h) = s.split_once(['x', 'X']).with_context(|| format!("size {s:?}: expected WIDTHxHEIGHT"))?;
    let (w, h): (u32, u32) = (w.trim().parse()?, h.trim().parse()?);
    if !(100..=10000).contains(&w) || !(100..=10000).contains(&h) {
        bail!("size {s:?}: width and height must be 100..=10000 pixels");
    }
    Ok((w, h))
}

/// The distinct names (the same name without units, any case, counts once: the longest is kept,
/// `Time [s]` over `time`), joined; empty if there are more than `max`.
fn unique_join(names: impl Iterator<Item = String>, max: usize) -> String {
    let mut u: Vec<String> = Vec::new();
    let key = |n: &str| series::bare_name(n).to_lowercase();
    for n in names {
        match u.iter_mut().find(|m| key(m) == key(&n)) {
            Some(m) if n.len() > m.len() => *m = n,
            Some(_) => {}
            None => u.push(n),
        }
    }
    if u.len() > max {
        String::new()
    } else {
        u.join(", ")
    }
}

/// Reads the files of `specs` and lays their series out as one chart.
pub fn build_chart(specs: &[SeriesSpec], opt: &Options) -> Result<Chart> {
    Ok(build(specs, opt)?.0)
}

/// [`build_chart`], also telling for each series its file (index in `specs`) and column name.
fn build(specs: &[SeriesSpec], opt: &Options) -> Result<(Chart, Vec<(usize, String)>)> {
    if specs.is_empty() {
        bail!("nothing to plot");
    }
    let names: Vec<String> = specs
        .iter()
        .map(|s| s.path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default())
        .collect();
    let distinct = (1..names.len()).all(|i| !names[..i].contains(&names[i]));
    let mut series = Vec::new();
    let (mut xnames, mut ynames) = (Vec::new(), Vec::new());
    let mut first_default: Option<Vec<String>> = None;
    let mut origin = Vec::new();
    for (fi, spec) in specs.iter().enumerate() {
        let mut t: Table = read_table(&spec.path)?;
        let mut tag = String::new();
        for (c, v) in &spec.filters {
            let ci = t.column(c)?;
            t = t.filter_nearest(ci, *v)?;
            tag += &format!(" @{}={}", series::bare_name(&t.names[ci]), t.rows[0][ci]);
        }
        let x = match &spec.x {
            Some(x) => t.column(x)?,
            None => t.default_x(),
        };
        let ys: Vec<usize> = if spec.ys.is_empty() {
            // Files compared with the first plot the columns of the same names where they have them.
            let same = first_default.as_ref().and_then(|n| {
                n.iter().map(|n| t.names.iter().position(|m| m == n)).collect::<Option<Vec<usize>>>()
            });
            let ys = same.filter(|v| !v.is_empty() && !v.contains(&x)).unwrap_or_else(|| t.default_ys(x));
            if first_default.is_none() {
                first_default = Some(ys.iter().map(|&c| t.names[c].clone()).collect());
            }
            ys
        } else {
            spec.ys.iter().map(|y| t.column(y)).collect::<Result<_>>()?
        };
        if ys.is_empty() {
            bail!("{}: no column to plot against {:?}", spec.path.display(), t.names[x]);
        }
        let xv = t.values(x)?;
        let src = if distinct { names[fi].clone() } else { spec.path.display().to_string() };
        for &y in &ys {
            let yv = t.values(y)?;
            let points = xv
                .iter()
                .zip(&yv)
                .map(|(&a, &b)| if opt.swap { (b, a) } else { (a, b) })
                .collect();
            let k = series.len();
            let label = match opt.labels.get(k) {
                Some(l) => l.clone(),
                None if specs.len() == 1 => format!("{}{tag}", t.names[y]),
                None => format!("{src}: {}{tag}", t.names[y]),
            };
            series.push(Series { label, points, style: opt.styles.get(fi).copied().unwrap_or_default() });
            ynames.push(t.names[y].clone());
            origin.push((fi, t.names[y].clone()));
        }
        xnames.push(t.names[x].clone());
    }
    if opt.labels.len() > series.len() {
        bail!("{} --label given for {} series", opt.labels.len(), series.len());
    }
    if opt.styles.len() > specs.len() {
        bail!("{} --style given for {} files", opt.styles.len(), specs.len());
    }
    let (mut xl, mut yl) = (unique_join(xnames.into_iter(), 2), unique_join(ynames.into_iter(), 3));
    if opt.swap {
        std::mem::swap(&mut xl, &mut yl);
    }
    let title = match &opt.title {
        Some(t) => t.clone(),
        None if specs.len() == 1 => names[0].clone(),
        None => String::new(),
    };
    let c = Chart {
        title,
        xlabel: opt.xlabel.clone().unwrap_or(xl),
        ylabel: opt.ylabel.clone().unwrap_or(yl),
        series,
        xrange: opt.xrange,
        yrange: opt.yrange,
        size: opt.size,
    };
    Ok((c, origin))
}

/// One chart per gauge CSV name found in the run folders (`Gauges*.csv`, in each folder or one
/// level down): the folders that have it are overlaid, labelled with `opt.labels` (one per
/// folder) or the folder as given. Returns the files written, `OUT_DIR/<csv stem>.<format>`.
pub fn plot_run_dirs(dirs: &[PathBuf], out_dir: &Path, format: Format, opt: &Options) -> Result<Vec<PathBuf>> {
    let mut order: Vec<String> = Vec::new();
    let mut found: HashMap<String, Vec<(usize, PathBuf)>> = HashMap::new();
    for (di, d) in dirs.iter().enumerate() {
        for p in series::gauge_files(d)? {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let v = found.entry(name.clone()).or_default();
            if v.iter().any(|(i, _)| *i == di) {
                continue; // the run folder's own copy comes first (sorted), post/ copies are skipped
            }
            if v.is_empty() {
                order.push(name.clone());
            }
            v.push((di, p));
        }
    }
    if order.is_empty() {
        bail!("no Gauges*.csv in {}", dirs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", "));
    }
    if opt.labels.len() > dirs.len() {
        bail!("{} --label given for {} run folders", opt.labels.len(), dirs.len());
    }
    let mut written = Vec::new();
    for name in order {
        let files = &found[&name];
        let specs: Vec<SeriesSpec> = files
            .iter()
            .map(|(_, p)| SeriesSpec { path: p.clone(), x: None, ys: Vec::new(), filters: Vec::new() })
            .collect();
        let mut o = opt.clone();
        o.title = Some(opt.title.clone().unwrap_or_else(|| name.clone()));
        o.styles = files.iter().map(|(di, _)| opt.styles.get(*di).copied().unwrap_or_default()).collect();
        o.labels = Vec::new();
        let (mut c, origin) = build(&specs, &o)?;
        // Label by folder: `folder` alone if the file gives one series, else `folder: column`.
        for (s, (fi, col)) in c.series.iter_mut().zip(&origin) {
            let di = files[*fi].0;
            let dl = opt.labels.get(di).cloned().unwrap_or_else(|| dirs[di].display().to_string());
            let n = origin.iter().filter(|(f, _)| f == fi).count();
            s.label = if n == 1 { dl } else { format!("{dl}: {col}") };
        }
        let stem = Path::new(&name).file_stem().unwrap().to_string_lossy().into_owned();
        let out = out_dir.join(format!("{stem}.{}", if format == Format::Png { "png" } else { "svg" }));
        chart::save(&c, &out)?;
        written.push(out);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("rsph-plot-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    const SWL: &str = "time [s];swlx [m];swly [m];swlz [m];pos0x [m]\n0;0.2;0;2.0;0.2\n0.5;0.2;0;1.5;0.2\n1.0;0.2;0;1.0;0.2\n";

    #[test]
    fn specs_and_ranges() {
        let d = tmp("spec");
        let f = d.join("GaugesSWL_a.csv");
        std::fs::write(&f, SWL).unwrap();
        let fs = f.display().to_string();
        assert_eq!(parse_spec(&fs).unwrap().ys, Vec::<String>::new());
        let s = parse_spec(&format!("{fs}:swlz,swlx")).unwrap();
        assert_eq!((s.x, s.ys), (None, vec!["swlz".to_string(), "swlx".into()]));
        let s = parse_spec(&format!("{fs}:1:swlz@time=0.5")).unwrap();
        assert_eq!((s.x.as_deref(), s.filters), (Some("1"), vec![("time".to_string(), 0.5)]));
        assert!(parse_spec(&format!("{fs}x:swlz")).unwrap_err().to_string().contains("no such file"));
        assert!(parse_spec(&format!("{fs}:swlz@time")).is_err());
        assert_eq!(parse_range("0:1.5").unwrap(), (Some(0.0), Some(1.5)));
        assert_eq!(parse_range("-1:").unwrap(), (Some(-1.0), None));
        assert!(parse_range("1").is_err());
        assert_eq!(parse_size("800x500").unwrap(), (800, 500));
        assert!(parse_size("8x5").is_err());
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn overlay_defaults_labels_and_swap() {
        let d = tmp("overlay");
        let (a, b) = (d.join("a/GaugesSWL_g.csv"), d.join("b/GaugesSWL_g.csv"));
        std::fs::create_dir_all(a.parent().unwrap()).unwrap();
        std::fs::create_dir_all(b.parent().unwrap()).unwrap();
        std::fs::write(&a, SWL).unwrap();
        // b's swlx varies, but the overlay keeps a's choice (swlz) for the comparison
        std::fs::write(&b, "time [s];swlx [m];swly [m];swlz [m]\n0;0.1;0;2.0\n1.0;0.3;0;1.1\n").unwrap();
        let specs = [parse_spec(&a.display().to_string()).unwrap(), parse_spec(&b.display().to_string()).unwrap()];
        let c = build_chart(&specs, &Options::default()).unwrap();
        assert_eq!(c.series.len(), 2);
        assert!(c.series[0].label.ends_with("a/GaugesSWL_g.csv: swlz [m]"), "{}", c.series[0].label);
        assert_eq!(c.series[1].points, [(0.0, 2.0), (1.0, 1.1)]);
        assert_eq!((c.xlabel.as_str(), c.ylabel.as_str(), c.title.as_str()), ("time [s]", "swlz [m]", ""));

        let o = Options { swap: true, labels: vec!["rsph".into()], title: Some("T".into()), ..Options::default() };
        let c = build_chart(&[parse_spec(&format!("{}:swlz:time", a.display())).unwrap()], &o).unwrap();
        assert_eq!(c.series[0].points, [(0.0, 2.0), (0.5, 1.5), (1.0, 1.0)], "time across, swlz up");
        assert_eq!((c.series[0].label.as_str(), c.xlabel.as_str(), c.ylabel.as_str()), ("rsph", "time [s]", "swlz [m]"));
        let o = Options { labels: vec!["x".into(), "y".into()], ..Options::default() };
        assert!(build_chart(&specs[..1], &o).unwrap_err().to_string().contains("--label"));
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn run_folders_one_chart_per_gauge() {
        let d = tmp("dirs");
        let (r1, r2) = (d.join("ours"), d.join("theirs"));
        std::fs::create_dir_all(r1.join("data")).unwrap();
        std::fs::create_dir_all(r2.join("post")).unwrap();
        std::fs::write(r1.join("GaugesSWL_g.csv"), SWL).unwrap();
        std::fs::write(r1.join("GaugesVel_v.csv"), "time [s];velx [m/s];vely [m/s];velz [m/s]\n0;0;0;0\n1;1;0;-1\n").unwrap();
        std::fs::write(r1.join("data/GaugesSWL_ignored.csv"), SWL).unwrap();
        std::fs::write(r2.join("post/GaugesSWL_g.csv"), SWL).unwrap();
        let o = Options { labels: vec!["rsph".into(), "DualSPHysics".into()], ..Options::default() };
        let out = plot_run_dirs(&[r1, r2], &d.join("plots"), Format::Svg, &o).unwrap();
        assert_eq!(out, [d.join("plots/GaugesSWL_g.svg"), d.join("plots/GaugesVel_v.svg")]);
        let svg = std::fs::read_to_string(&out[0]).unwrap();
        for t in ["rsph", "DualSPHysics", "GaugesSWL_g.csv", "swlz [m]"] {
            assert!(svg.contains(&format!("\n{t}\n</text>")), "text {t:?} missing");
        }
        let svg = std::fs::read_to_string(&out[1]).unwrap();
        assert!(svg.contains("\nrsph: velx [m/s]\n") && svg.contains("\nrsph: velz [m/s]\n") && !svg.contains("vely"));
        let _ = std::fs::remove_dir_all(&d);
    }
}
