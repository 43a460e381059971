//! `rsph plot SERIES... -o OUT.png|OUT.svg`: gauge series, profiles and reference data overlaid in
//! one chart; `rsph plot RUN_DIR [RUN_DIR2 ...] -o OUT_DIR/`: one chart per gauge CSV.

use std::path::PathBuf;

use anyhow::{bail, Result};

use crate::plot::chart::{self, Format, Style};
use crate::plot::{build_chart, parse_range, parse_size, parse_spec, plot_run_dirs, Options};

#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  rsph plot out/dambreak2d/GaugesSWL_Swl_x02.csv:time:swlz \\
            ../shared/refdata/dsph-runs/dambreak2d_val_dp001/post/GaugesSWL_Swl_x02.csv:time:swlz \\
            --label rsph --label 'DualSPHysics v5.4' -o swl_x02.png
  rsph plot velocity_profile.csv:Coord_z:VelX@time=5 analytic.csv:z_m:u_m_per_s --swap --style points -o profile.svg
  rsph plot out/dambreak2d ../shared/refdata/dsph-runs/dambreak2d_val_dp001 --label rsph --label DualSPHysics -o plots/")]
pub struct Args {
    /// Series: FILE, FILE:YCOL[,YCOL..] or FILE:XCOL:YCOL[,YCOL..], then optional @COL=VALUE
    /// filters (keep the rows whose COL is nearest VALUE). Columns by 1-based index or by name:
    /// whole header, name without units (`swlz`), or a unique substring. By default X is the time
    /// column (else the first) and Y every other column that varies (files after the first plot
    /// the first one's columns). `;`, tab, `,` or space separated; `#` lines are comments.
    /// Or run folders: one chart per Gauges*.csv, folders overlaid, written into the -o folder.
    #[arg(required = true, value_name = "SERIES|RUN_DIR")]
    pub inputs: Vec<String>,
    /// Output file, .png or .svg by its extension (a folder for run folders).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Chart title (default: the file name for one file, none for several).
    #[arg(long)]
    pub title: Option<String>,
    /// Horizontal axis text (default: the X column's header).
    #[arg(long)]
    pub xlabel: Option<String>,
    /// Vertical axis text (default: the Y columns' headers).
    #[arg(long)]
    pub ylabel: Option<String>,
    /// Legend text, one per series in order (each Y column of each file; one per folder for run
    /// folders).
    #[arg(long)]
    pub label: Vec<String>,
    /// line, points or both; one per file (per folder) in order, default line.
    #[arg(long)]
    pub style: Vec<Style>,
    /// Put the X column on the vertical axis (profiles: velocity across, height up).
    #[arg(long)]
    pub swap: bool,
    /// Horizontal axis limits MIN:MAX; an end left empty comes from the data.
    #[arg(long, allow_hyphen_values = true, value_name = "MIN:MAX")]
    pub xrange: Option<String>,
    /// Vertical axis limits MIN:MAX.
    #[arg(long, allow_hyphen_values = true, value_name = "MIN:MAX")]
    pub yrange: Option<String>,
    /// Picture size in pixels.
    #[arg(long, default_value = "900x560", value_name = "WxH")]
    pub size: String,
    /// png or svg, for run folders.
    #[arg(long, default_value = "png")]
    pub format: String,
}

pub fn run(a: Args) -> Result<i32> {
    let opt = Options {
        title: a.title,
        xlabel: a.xlabel,
        ylabel: a.ylabel,
        labels: a.label,
        styles: a.style,
        swap: a.swap,
        xrange: a.xrange.as_deref().map(parse_range).transpose()?.unwrap_or((None, None)),
        yrange: a.yrange.as_deref().map(parse_range).transpose()?.unwrap_or((None, None)),
        size: parse_size(&a.size)?,
    };
    let dirs: Vec<PathBuf> = a.inputs.iter().map(PathBuf::from).filter(|p| p.is_dir()).collect();
    if !dirs.is_empty() {
        if dirs.len() != a.inputs.len() {
            bail!("give either run folders or CSV series, not both");
        }
        let format = match a.format.as_str() {
            "png" => Format::Png,
            "svg" => Format::Svg,
            f => bail!("--format {f:?}: png or svg"),
        };
        for p in plot_run_dirs(&dirs, &a.output, format, &opt)? {
            println!("{}", p.display());
        }
        return Ok(0);
    }
    let specs = a.inputs.iter().map(|s| parse_spec(s)).collect::<Result<Vec<_>>>()?;
    Format::of(&a.output)?;
    let c = build_chart(&specs, &opt)?;
    chart::save(&c, &a.output)?;
    println!("{}", a.output.display());
    Ok(0)
}

#[cfg(test)]
mod tests {
    #[test]
    fn command_line_writes_png() {
        let d = std::env::temp_dir().join(format!("rsph-plot-cli-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        let f = d.join("GaugesVel_v.csv");
        std::fs::write(&f, "time [s];velx [m/s];velz [m/s]\n0;0;0\n0.5;1;-0.5\n1;0.5;-1\n").unwrap();
        let out = d.join("v.png");
        let args: Vec<String> = ["rsph", "plot", &format!("{}:time:velx,velz", f.display()), "-o", &out.display().to_string()]
            .iter()
            .map(|s| s.to_string())
            .chain(["--xrange", "-0.1:1.1", "--size", "400x300", "--style", "both", "--title", "v"].map(String::from))
            .collect();
        assert_eq!(crate::cli::main_with(args).unwrap(), 0);
        let r = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&out).unwrap())).read_info().unwrap();
        assert_eq!((r.info().width, r.info().height), (400, 300));
        let _ = std::fs::remove_dir_all(&d);
    }
}
