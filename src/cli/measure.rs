//! `rsph measure`: MeasureTool's job (spec §4.5), e.g.
//! `rsph measure -dirin OUT/data -points pts.txt -onlytype:-all,+fluid -vars:-all,+press,+kcorr
//!  -kcusedummy:0 -kclimit:0.5 -savevtk OUT/pressure/Points -savecsv OUT/_PointsPressure`.

use std::path::PathBuf;

use anyhow::{bail, Result};

use crate::post::measure::{self, KernelKind, Options, KNOWN_VARS};
use super::select::SelectArgs;
use crate::post::parse_vars;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub sel: SelectArgs,
    /// Points file (POINTS, POINTSLIST, POINTSENDLIST).
    #[arg(long, value_name = "FILE", required_unless_present = "pointsdef")]
    pub points: Option<PathBuf>,
    /// Points on the command line: `pt=x:y:z,...`, `ptls[x=x0:dx:nx,y=..,z=..]`, `ptels[x=x0:dx:xf,..]`.
    #[arg(long, value_name = "DEF", conflicts_with = "points")]
    pub pointsdef: Option<String>,
    /// Variables: vel, vel.x, vel.y, vel.z, vel.m, rhop, press, kcorr with `+`/`-` and `all`
    /// (default vel,rhop).
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub vars: Vec<String>,
    /// Free-surface elevation per column of points; optional mass coefficient (default 0.5 3D, 0.4 2D).
    #[arg(long, num_args = 0..=1, require_equals = true, default_missing_value = "", value_name = "COEF")]
    pub elevation: Option<String>,
    /// Minimum kernel sum for the Shepard correction (default 0.5).
    #[arg(long, default_value_t = 0.5)]
    pub kclimit: f64,
    /// Value given where the kernel sum is below kclimit (default 0).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub kcdummy: f64,
    /// 1: points below kclimit get kcdummy; 0: they keep the uncorrected sum (default 1).
    #[arg(long, default_value_t = 1)]
    pub kcusedummy: u8,
    /// Interaction distance as a multiple of 2h (default 1).
    #[arg(long = "distinter_2h", default_value_t = 1.0)]
    pub distinter_2h: f64,
    /// Absolute interaction distance (overrides -distinter_2h).
    #[arg(long)]
    pub distinter: Option<f64>,
    /// Interpolation kernel: wendland (MeasureTool's) or cubic.
    #[arg(long, default_value = "wendland")]
    pub kernel: String,
    /// CSV files `<BASE>_<Var>.csv`.
    #[arg(long, value_name = "BASE")]
    pub savecsv: Option<PathBuf>,
    /// VTK of the points per Part, `<BASE>_NNNN.vtk` (`.vtp` base: XML).
    #[arg(long, value_name = "BASE")]
    pub savevtk: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<i32> {
    let mut o = Options::new("", a.points.unwrap_or_default());
    o.pointsdef = a.pointsdef;
    o.sel = a.sel.selection()?;
    for v in &a.vars {
        let cur: Vec<&str> = o.vars.iter().map(String::as_str).collect();
        o.vars = parse_vars(v, &KNOWN_VARS, &cur)?;
    }
    o.elevation = match a.elevation.as_deref() {
        None => None,
        Some("") => Some(None),
        Some(s) => {
            Some(Some(s.parse().map_err(|_| {
                anyhow::anyhow!("-elevation:{s}: not a number")
            })?))
        }
    };
    // With -elevation and no -vars, only the elevation is computed (as MeasureTool does).
    if o.elevation.is_some() && a.vars.is_empty() {
        o.vars.clear();
    }
    o.kclimit = a.kclimit;
    o.kcdummy = a.kcdummy;
    o.kcusedummy = a.kcusedummy != 0;
    o.distinter_2h = a.distinter_2h;
    o.distinter = a.distinter;
    o.kernel = match a.kernel.to_ascii_lowercase().as_str() {
        "wendland" => KernelKind::Wendland,
        "cubic" => KernelKind::Cubic,
        k => bail!("-kernel:{k}: use wendland or cubic"),
    };
    o.savecsv = a.savecsv;
    o.savevtk = a.savevtk;
    if o.savecsv.is_none() && o.savevtk.is_none() {
        bail!("nothing to write: give -savecsv and/or -savevtk");
    }
    if o.vars.is_empty() && o.elevation.is_none() {
        bail!("no variable selected (-vars) and no -elevation");
    }
    let s = measure::run(&o)?;
    println!(
        "measure: {} Part file(s), {} file(s) written",
        s.rows.len().max(s.elevations.len()),
        s.files.len()
    );
    Ok(0)
}
