//! `rsph partvtkout`: PartVTKOut's job, the excluded particles of a run (`post::partvtkout`),
//! with the real tool's options: `rsph partvtkout -dirdata OUT/data -savevtk OUT/PartFluidOut
//! -SaveResume OUT/_ResumeFluidOut`.

use std::path::PathBuf;

use anyhow::{bail, Result};

use crate::post::partvtkout::{self, Options};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Folder with `PartOut_NNN.obi4` (a run's `data/`, or the run folder holding it).
    #[arg(long = "dirdata", visible_alias = "dirin", value_name = "DIR")]
    pub dirdata: PathBuf,
    /// GenCase output `CASE.xml`: adds each particle's Mk.
    #[arg(long, value_name = "CASE.xml")]
    pub filexml: Option<PathBuf>,
    /// First Part number to write.
    #[arg(long)]
    pub first: Option<u32>,
    /// Last Part number to take excluded particles from.
    #[arg(long)]
    pub last: Option<u32>,
    /// Each file holds only the particles excluded in its own Part.
    #[arg(long)]
    pub onlynew: bool,
    /// Only particles inside `xmin:ymin:zmin:xmax:ymax:zmax`.
    #[arg(long, allow_hyphen_values = true, value_name = "BOX")]
    pub onlypos: Option<String>,
    /// Legacy binary VTK files `<BASE>_NNNN.vtk`, one per Part.
    #[arg(long, value_name = "BASE")]
    pub savevtk: Option<PathBuf>,
    /// One CSV file with every excluded particle.
    #[arg(long, value_name = "FILE")]
    pub savecsv: Option<PathBuf>,
    /// One CSV file with the number excluded per Part and motive.
    #[arg(long, value_name = "FILE")]
    pub saveresume: Option<PathBuf>,
}

/// `.csv` is added where the name has no extension, as the real tool does.
fn csv_name(p: PathBuf) -> PathBuf {
    if p.extension().is_some() {
        p
    } else {
        p.with_extension("csv")
    }
}

pub fn run(a: Args) -> Result<i32> {
    let onlypos = match &a.onlypos {
        None => None,
        Some(s) => {
            let v: Vec<f64> = s.split(':').map(|x| x.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|e| anyhow::anyhow!("-onlypos:{s}: {e}"))?;
            let [x0, y0, z0, x1, y1, z1] = v[..] else { bail!("-onlypos:{s}: needs xmin:ymin:zmin:xmax:ymax:zmax") };
            Some(([x0, y0, z0], [x1, y1, z1]))
        }
    };
    if a.savevtk.is_none() && a.savecsv.is_none() && a.saveresume.is_none() {
        bail!("nothing to write: give -savevtk, -savecsv or -saveresume");
    }
    let o = Options {
        dirin: a.dirdata,
        filexml: a.filexml,
        first: a.first,
        last: a.last,
        onlynew: a.onlynew,
        onlypos,
        savevtk: a.savevtk,
        savecsv: a.savecsv.map(csv_name),
        saveresume: a.saveresume.map(csv_name),
    };
    let s = partvtkout::run(&o)?;
    println!("partvtkout: {} excluded particle(s) up to Part {}, {} file(s)", s.particles, s.last_part, s.files.len());
    Ok(0)
}
