//! `rsph landslide`: run-up, slide front / length / thickness, slide mass below a height and
//! slide velocity through a section, per Part, e.g.
//! `rsph landslide -dirin OUT -slidemk:2 -watermk:1 -runup:2,0,4,1 -belowz:0.1 -section:1.5
//!  -savecsv OUT/post/LS` (what each is: `post/landslide/mod.rs`).

use std::path::PathBuf;

use anyhow::{anyhow, bail, Result};

use crate::post::landslide::{self, Dir, Options, Slope, Wet};
use super::select::PartsArgs;
use crate::post::MkFilter;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub parts: PartsArgs,
    /// Global mk values or ranges of the slide: `2`, `2-3`.
    #[arg(long, value_name = "LIST")]
    pub slidemk: Option<String>,
    /// Global mk values or ranges of the water.
    #[arg(long, value_name = "LIST")]
    pub watermk: Option<String>,
    /// Slope line for the run-up, toe to top: `x0,z0,x1,z1`.
    #[arg(long, value_name = "X0,Z0,X1,Z1", allow_hyphen_values = true)]
    pub runup: Option<String>,
    /// Largest distance of a run-up particle from the slope line (default 2h).
    #[arg(long, value_name = "D")]
    pub runupdist: Option<f64>,
    /// Run-up wet criterion: `near` (at least -runupmin other water particles within 2h) or `body` (in the largest connected body of water, particles linked within 2h).
    #[arg(long, value_name = "near|body", default_value = "near")]
    pub runupwet: String,
    /// Spray filter: a water particle with fewer other water particles within 2h is ignored.
    #[arg(long, value_name = "N", default_value_t = 2)]
    pub runupmin: usize,
    /// Spray filter of the slide front: a slide particle with fewer other slide particles within 2h is ignored.
    #[arg(long, value_name = "N", default_value_t = 2)]
    pub slidemin: usize,
    /// Direction the slide travels: +x (front = largest x) or -x.
    #[arg(long, value_name = "+x|-x", allow_hyphen_values = true, default_value = "+x")]
    pub slidedir: String,
    /// No front / length / thickness CSV.
    #[arg(long)]
    pub nofront: bool,
    /// Height for the slide mass fraction below it.
    #[arg(long, value_name = "Z", allow_hyphen_values = true)]
    pub belowz: Option<f64>,
    /// x of the vertical section for the slide velocity.
    #[arg(long, value_name = "X", allow_hyphen_values = true)]
    pub section: Option<f64>,
    /// Half width of the section strip (default dp).
    #[arg(long, value_name = "D")]
    pub sectiondist: Option<f64>,
    /// Mass of one slide particle (kg, or kg/m in 2D), instead of the Part's MassFluid.
    #[arg(long, value_name = "KG")]
    pub slidemass: Option<f64>,
    /// CSV prefix: `<PREFIX>_Runup.csv`, `_SlideFront.csv`, `_SlideBelow.csv`, `_SlideSection.csv`.
    #[arg(long, value_name = "PREFIX")]
    pub savecsv: Option<PathBuf>,
}

fn slope(s: &str) -> Result<Slope> {
    let v: Vec<f64> = s
        .split(',')
        .map(|t| t.trim().parse::<f64>().map_err(|_| anyhow!("-runup:{s}: {t:?} is not a number")))
        .collect::<Result<_>>()?;
    let [x0, z0, x1, z1] = v[..] else { bail!("-runup:{s}: give x0,z0,x1,z1 (toe, then top of the slope)") };
    Ok(Slope { toe: [x0, z0], top: [x1, z1] })
}

fn positive(name: &str, v: Option<f64>) -> Result<Option<f64>> {
    match v {
        Some(x) if !(x > 0.0 && x.is_finite()) => bail!("-{name}:{x}: must be a positive number"),
        v => Ok(v),
    }
}

pub fn run(a: Args) -> Result<i32> {
    let sel = a.parts.selection()?;
    let mk = |name: &str, s: Option<String>| {
        s.as_deref().map(MkFilter::parse).transpose().map_err(|e| anyhow!("-{name}: {e:#}"))
    };
    let mut o = Options::new("");
    o.sel = sel;
    o.slidemk = mk("slidemk", a.slidemk)?;
    o.watermk = mk("watermk", a.watermk)?;
    o.runup = a.runup.as_deref().map(slope).transpose()?;
    o.runupdist = positive("runupdist", a.runupdist)?;
    o.runupwet = Wet::parse(&a.runupwet).ok_or_else(|| anyhow!("-runupwet:{}: use near or body", a.runupwet))?;
    o.runupmin = a.runupmin;
    o.slidemin = a.slidemin;
    o.slidedir = Dir::parse(&a.slidedir).ok_or_else(|| anyhow!("-slidedir:{}: use +x or -x", a.slidedir))?;
    o.front = !a.nofront;
    o.belowz = a.belowz;
    o.section = a.section;
    o.sectiondist = positive("sectiondist", a.sectiondist)?;
    o.slidemass = positive("slidemass", a.slidemass)?;
    o.savecsv = a.savecsv;
    let rep = landslide::run(&o)?;
    print!("{}", rep.summary(&o));
    for f in &rep.files {
        println!("  wrote {}", f.display());
    }
    Ok(0)
}
