//! `rsph partvtk`: PartVTK's job (spec §4.4). Options as the real tool spells them, e.g.
//! `rsph partvtk -dirin OUT/data -savevtk OUT/particles/PartFluid -onlytype:-all,+fluid -vars:+mk`.

use std::path::PathBuf;

use anyhow::Result;

use crate::post::partvtk::{self, Options, DEFAULT_VARS, KNOWN_VARS};
use super::select::SelectArgs;
use crate::post::parse_vars;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub sel: SelectArgs,
    /// Variables: idp, vel, rhop, press, vor, type, mk (and visceff, strainrate, stress of HBP runs) with `+`/`-` and `all` (default idp,vel,rhop,press,type).
    #[arg(long, allow_hyphen_values = true, value_name = "LIST")]
    pub vars: Vec<String>,
    /// Legacy binary VTK files `<BASE>_NNNN.vtk` (a base ending in `.vtp` writes XML `.vtp` instead).
    #[arg(long, value_name = "BASE")]
    pub savevtk: Option<PathBuf>,
    /// XML PolyData files `<BASE>_NNNN.vtp`.
    #[arg(long, value_name = "BASE")]
    pub savevtp: Option<PathBuf>,
    /// CSV files `<BASE>_NNNN.csv` in PartVTK's layout.
    #[arg(long, value_name = "BASE")]
    pub savecsv: Option<PathBuf>,
    /// One VTKHDF file with every selected Part as a time step; name it `.vtkhdf` (ParaView ≥ 5.12 picks
    /// its reader by that extension). Needs a build with `--features hdf5`.
    #[arg(long, value_name = "FILE")]
    pub savehdf5: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<i32> {
    let mut o = Options::new("");
    o.sel = a.sel.selection()?;
    for v in &a.vars {
        let cur: Vec<&str> = o.vars.iter().map(String::as_str).collect();
        o.vars = parse_vars(v, &KNOWN_VARS, &cur)?;
    }
    if a.vars.is_empty() {
        o.vars = DEFAULT_VARS.iter().map(|s| s.to_string()).collect();
    }
    o.savevtk = a.savevtk;
    o.savevtp = a.savevtp;
    o.savecsv = a.savecsv;
    o.savehdf5 = a.savehdf5;
    let s = partvtk::run(&o)?;
    let total: usize = s.parts.iter().map(|p| p.1).sum();
    println!(
        "partvtk: {} Part file(s), {} particle(s) written, {} file(s)",
        s.parts.len(),
        total,
        s.files.len()
    );
    Ok(0)
}
