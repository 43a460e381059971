//! `rsph landslide`: the quantities a landslide modeller reads off a run, per Part file of any
//! DualSPHysics-layout run folder (rsph's or the real DualSPHysics'), one CSV per measurement.
//!
//! The slide is the particles whose global mk is in `-slidemk:LIST` (e.g. the fluid mk of an HBP
//! phase), the water those in `-watermk:LIST`; global mk as in Part_Head.ibi4's MkBlocks (or a
//! GenCase `CASE.xml` given with `-filexml`), the numbers `-onlymk` takes. Everything is measured
//! in the x-z plane: in a 2D case that is the case's plane, in 3D positions are projected onto
//! x-z (y is dropped, so a 3D slide is measured as the envelope of all its y slices). dp and h
//! are the Part header's.
//!
//! Spray filter: a particle with fewer than N other particles of its own set (water for the
//! run-up, slide for the front) within 2h is isolated — a drop — and left out of the run-up and
//! of the front, rear, length and thickness (N = `-runupmin:N` for water, `-slidemin:N` for the
//! slide, default 2; 0 keeps every particle). That distance is the real one, in 3D too: only
//! the measurements are projected, a spanwise line of drops is still spray. For the run-up,
//! `-runupwet:body` replaces it with the connected-body criterion: a water particle is wet
//! when it belongs to the largest body of water, particles linked when within 2h, so a sheet
//! running up the slope counts and every detached blob, of any size, does not.
//!
//! 1. Run-up (`-runup:x0,z0,x1,z1`, the slope line as a segment from its toe to its top; needs
//!    `-watermk`): the largest z of the wet water particles (those the spray filter keeps) that
//!    lie along the slope, i.e. whose perpendicular foot falls on the segment (not beyond toe or
//!    top) at a distance of at most D = `-runupdist:D` (default 2h) from the line, on either side.
//!    RunupX is that particle's x, Count the number of wet particles along the slope. Run-up is
//!    the absolute z (subtract the still-water level for the run-up height). No wet particle
//!    along the slope: `nan` and Count 0. `<prefix>_Runup.csv`:
//!    `Part;Time [s];RunupZ [m];RunupX [m];Count`.
//! 2. Slide front (on with `-slidemk`, off with `-nofront`): the kept slide particles' largest x
//!    (`-slidedir:+x`, default) or smallest (`-slidedir:-x`) is FrontX, FrontZ the highest z at
//!    that x, RearX the other extreme, Length = |FrontX − RearX|. Thickness: the kept particles
//!    binned along x in bins of 2dp from the rear; a bin's thickness is max z − min z of its
//!    particles (vertical, between particle centres: n layers at dp give (n − 1)·dp; on a slope of
//!    angle θ a bin adds up to 2dp·tan θ); ThicknessMax and ThicknessMean over the non-empty bins.
//!    `<prefix>_SlideFront.csv`:
//!    `Part;Time [s];FrontX [m];FrontZ [m];RearX [m];Length [m];ThicknessMax [m];ThicknessMean [m];Count`.
//! 3. Mass below a height (`-belowz:Z`): the mass of the slide particles with z < Z and its
//!    fraction of the slide mass in the Part (every slide particle, no spray filter; particles
//!    the solver excluded are not in the Part and count in neither). A Part file carries one
//!    fluid mass (MassFluid, the reference phase's) and one boundary mass, not the mass of each
//!    phase of a multiphase run; so the particle mass is `-slidemass:KG` when given, else the
//!    phase's ρ·dp^dim (dp² in 2D) when `-filexml` names a GenCase `CASE.xml` with `<nnphases>`,
//!    else MassFluid (MassBound for a boundary mk). With one slide phase every slide particle has
//!    one mass, so the fraction is a particle-count fraction whatever mass is used; MassBelow
//!    needs the right one (rsph prints a note when neither option is given and the Part files
//!    carry the rheology arrays of rsph's multiphase runs; DualSPHysics' NN Part files have none,
//!    so a real multiphase run gets no note). `<prefix>_SlideBelow.csv`:
//!    `Part;Time [s];FractionBelow [-];MassBelow [kg/m];Count` (2D: mass per metre of width;
//!    3D `[kg]`), Count = slide particles below Z.
//! 4. Section velocity (`-section:X`): the mean speed |v| (all three components) and mean vx of
//!    the slide particles with |x − X| <= `-sectiondist:D` (default dp), a vertical strip, and
//!    their count; then the same means over the whole slide. Plain means (one mass per slide).
//!    No particle in the strip: `nan` and Count 0. `<prefix>_SlideSection.csv`:
//!    `Part;Time [s];VelMean [m/s];VelXMean [m/s];Count;SlideVelMean [m/s];SlideVelXMean [m/s];SlideCount`.
//!
//! CSVs as MeasureTool's: `;`, a header row with units in brackets, one row per Part, numbers as
//! C `%g`; each file is written whole (through a temporary file) after the last Part.

mod below;
mod cloud;
mod front;
mod runup;
mod section;

pub use below::Below;
pub use cloud::{supported, Cloud};
pub use front::{Dir, Front};
pub use runup::{Runup, Slope};
pub use section::Section;

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

use super::measure::{csv_name, save_text};
use super::{classifier_for, data_dir, fmt_g, Classifier, Kind, MkFilter, PartSelection};
use crate::io::partdata::{PartData, RHEOLOGY_ARRAYS};

/// The run-up's wet criterion (`-runupwet:`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wet {
    /// `near`: the spray filter, at least `-runupmin:N` other water particles within 2h.
    Near,
    /// `body`: part of the largest connected body of water, particles linked within 2h.
    Body,
}

impl Wet {
    pub fn parse(s: &str) -> Option<Wet> {
        match s {
            "near" => Some(Wet::Near),
            "body" => Some(Wet::Body),
            _ => None,
        }
    }
}

#[derive(Debug, Clone)]
pub struct Options {
    /// Part files (`-first`, `-last`, `-files`, `-filexml`); its type and mk filters are unused.
    pub sel: PartSelection,
    pub slidemk: Option<MkFilter>,
    pub watermk: Option<MkFilter>,
    pub runup: Option<Slope>,
    /// Largest distance from the slope line; `None` = 2h.
    pub runupdist: Option<f64>,
    /// Which water particles are wet for the run-up.
    pub runupwet: Wet,
    /// Spray filter: fewest other water / slide particles within 2h.
    pub runupmin: usize,
    pub slidemin: usize,
    pub slidedir: Dir,
    /// Front, length and thickness (on by default with a slide).
    pub front: bool,
    pub belowz: Option<f64>,
    pub section: Option<f64>,
    /// Half width of the section strip; `None` = dp.
    pub sectiondist: Option<f64>,
    /// Mass of one slide particle, overriding the Part header's and the phases'.
    pub slidemass: Option<f64>,
    /// CSV prefix: `<prefix>_Runup.csv` etc. `None`: nothing written.
    pub savecsv: Option<PathBuf>,
}

impl Options {
    pub fn new(dirin: impl Into<PathBuf>) -> Options {
        Options {
            sel: PartSelection::new(dirin),
            slidemk: None,
            watermk: None,
            runup: None,
            runupdist: None,
            runupwet: Wet::Near,
            runupmin: 2,
            slidemin: 2,
            slidedir: Dir::PlusX,
            front: true,
            belowz: None,
            section: None,
            sectiondist: None,
            slidemass: None,
            savecsv: None,
        }
    }

    fn do_front(&self) -> bool {
        self.front && self.slidemk.is_some()
    }

    /// The option combinations that cannot work.
    fn check(&self) -> Result<()> {
        if self.runup.is_some() && self.watermk.is_none() {
            bail!("-runup needs the water: give -watermk:LIST");
        }
        if self.slidemk.is_none() {
            for (given, name) in [(self.belowz.is_some(), "-belowz"), (self.section.is_some(), "-section")] {
                if given {
                    bail!("{name} needs the slide: give -slidemk:LIST");
                }
            }
        }
        if let Some(s) = &self.runup {
            if s.toe == s.top {
                bail!("-runup: the slope's toe and top are the same point");
            }
        }
        if self.runup.is_none() && !self.do_front() && self.belowz.is_none() && self.section.is_none() {
            bail!("nothing to measure: give -runup with -watermk, and/or -slidemk (front; -belowz, -section)");
        }
        if let (Some(a), Some(b)) = (&self.slidemk, &self.watermk) {
            if let Some(r) = a.0.iter().find(|x| b.0.iter().any(|y| x.0 <= y.1 && y.0 <= x.1)) {
                bail!("-slidemk and -watermk overlap (mk {}-{}): a particle is slide or water, not both", r.0, r.1);
            }
        }
        Ok(())
    }
}

/// Per-Part results, in Part order; a measurement that was off has no rows.
#[derive(Debug, Clone, Default)]
pub struct Report {
    /// `(part number, time)` of every Part read.
    pub parts: Vec<(u32, f64)>,
    pub runup: Vec<Runup>,
    pub front: Vec<Front>,
    pub below: Vec<Below>,
    pub section: Vec<Section>,
    pub data2d: bool,
    /// Where the slide mass came from (for the summary).
    pub mass_source: String,
    pub notes: Vec<String>,
    pub files: Vec<PathBuf>,
}

/// The particle mass of each mk, per the rules of the module doc.
struct Masses {
    by_mk: HashMap<u32, f64>,
    source: String,
}

impl Masses {
    fn new(opt: &Options, first: &PartData, cls: &Classifier, notes: &mut Vec<String>) -> Result<Masses> {
        let h = &first.header;
        let mut by_mk = HashMap::new();
        let slide = opt.slidemk.as_ref();
        // Header masses first, then the phases', then -slidemass: the later rule wins.
        for &(first_id, _, mk) in &cls.mk_blocks {
            let m = if cls.kind(first_id as u32) == Kind::Fluid { h.mass_fluid } else { h.mass_bound };
            by_mk.insert(mk, m);
        }
        let mut source = "MassFluid / MassBound of the Part header".to_string();
        let mut phases = false;
        if let Some(xml) = &opt.sel.filexml {
            let case = crate::case::Case::load(xml).with_context(|| format!("reading {}", xml.display()))?;
            if let Some(p) = &case.particles {
                let dpk = if h.data2d { h.dp * h.dp } else { h.dp * h.dp * h.dp };
                for ph in &case.special.phases {
                    for b in p.blocks.iter().filter(|b| b.kind == crate::particles::BlockKind::Fluid && b.mktype == ph.mkfluid) {
                        by_mk.insert(u32::from(b.mk), ph.rhop * dpk);
                        phases = true;
                    }
                }
            }
            if phases {
                source = format!("rhop·dp^dim of the <nnphases> of {}", xml.display());
            }
        }
        if let Some(m) = opt.slidemass {
            for mk in by_mk.keys().copied().collect::<Vec<_>>() {
                if slide.is_some_and(|f| f.accepts(mk)) {
                    by_mk.insert(mk, m);
                }
            }
            source = format!("-slidemass:{}", fmt_g(m));
        } else if !phases && opt.belowz.is_some() {
            let nn = first.extra.iter().any(|a| RHEOLOGY_ARRAYS.contains(&a.name.as_str()));
            if nn {
                notes.push(format!(
                    "the Part files carry {} (a multiphase run): MassBelow uses MassFluid {}, the reference phase's; give -slidemass:KG or -filexml CASE.xml for the slide phase's (the fraction holds either way for a one-phase slide)",
                    RHEOLOGY_ARRAYS.join("/"),
                    fmt_g(h.mass_fluid)
                ));
            }
        }
        Ok(Masses { by_mk, source })
    }
}

/// Every mk a list names must have a block, or the user mistyped it.
fn check_mks(name: &str, f: &MkFilter, cls: &Classifier, data: &Path) -> Result<()> {
    let mks: Vec<u32> = cls.mk_blocks.iter().map(|b| b.2).collect();
    for &(a, b) in &f.0 {
        if !mks.iter().any(|&m| a <= m && m <= b) {
            let list: Vec<String> = mks.iter().map(u32::to_string).collect();
            let what = if a == b { format!("mk {a}") } else { format!("mk {a}-{b}") };
            bail!("{name}: no particles of {what} in {} (its mk blocks: {})", data.display(), list.join(", "));
        }
    }
    Ok(())
}

pub fn run(opt: &Options) -> Result<Report> {
    opt.check()?;
    let data = data_dir(&opt.sel.dirin)?;
    let parts = opt.sel.parts(&data)?;
    let mut rep = Report::default();
    let mut state: Option<(Classifier, Masses)> = None;
    for (num, path) in &parts {
        let part = PartData::read(path).with_context(|| format!("reading {}", path.display()))?;
        if state.is_none() {
            let cls = classifier_for(&data, &part, opt.sel.filexml.as_deref())?;
            if !cls.has_mk() {
                bail!("{}: no Part_Head.ibi4 to tell the mk of a particle; give -filexml CASE.xml (GenCase's output)", data.display());
            }
            for (name, f) in [("-slidemk", &opt.slidemk), ("-watermk", &opt.watermk)] {
                if let Some(f) = f {
                    check_mks(name, f, &cls, &data)?;
                }
            }
            let m = Masses::new(opt, &part, &cls, &mut rep.notes)?;
            rep.data2d = part.header.data2d;
            rep.mass_source = m.source.clone();
            state = Some((cls, m));
        }
        let (cls, masses) = state.as_ref().expect("set above");
        let (water, slide) = split(&part, cls, masses, opt);
        measure_part(&part, &water, &slide, opt, &mut rep);
        rep.parts.push((*num, part.time));
    }
    if let Some(prefix) = &opt.savecsv {
        write_csvs(prefix, opt, &mut rep)?;
    }
    Ok(rep)
}

/// The water and slide particles of a Part.
fn split(part: &PartData, cls: &Classifier, masses: &Masses, opt: &Options) -> (Cloud, Cloud) {
    let (mut water, mut slide) = (Cloud::default(), Cloud::default());
    for i in 0..part.npok() {
        let Some(mk) = cls.mk(part.idp[i]) else { continue };
        let to = if opt.slidemk.as_ref().is_some_and(|f| f.accepts(mk)) {
            &mut slide
        } else if opt.watermk.as_ref().is_some_and(|f| f.accepts(mk)) {
            &mut water
        } else {
            continue;
        };
        to.push(part.pos[i], part.vel[i].map(f64::from), masses.by_mk[&mk]);
    }
    (water, slide)
}

fn measure_part(part: &PartData, water: &Cloud, slide: &Cloud, opt: &Options, rep: &mut Report) {
    let h = &part.header;
    let radius = 2.0 * h.h;
    if let Some(slope) = &opt.runup {
        let wet = match opt.runupwet {
            Wet::Near => supported(water, radius, opt.runupmin),
            Wet::Body => cloud::body(water, radius),
        };
        rep.runup.push(runup::runup(water, &wet, slope, opt.runupdist.unwrap_or(2.0 * h.h)));
    }
    if opt.do_front() {
        let keep = supported(slide, radius, opt.slidemin);
        rep.front.push(front::front(slide, &keep, opt.slidedir, 2.0 * h.dp));
    }
    if let Some(z) = opt.belowz {
        rep.below.push(below::below(slide, z));
    }
    if let Some(x) = opt.section {
        rep.section.push(section::section(slide, x, opt.sectiondist.unwrap_or(h.dp)));
    }
}

/// One CSV: the header, then `Part;Time` and `cells` of each Part.
fn table(header: &str, parts: &[(u32, f64)], rows: impl Iterator<Item = Vec<String>>) -> String {
    let mut t = format!("{header}\n");
    for ((num, time), cells) in parts.iter().zip(rows) {
        let _ = write!(t, "{num};{}", fmt_g(*time));
        for c in cells {
            let _ = write!(t, ";{c}");
        }
        t.push('\n');
    }
    t
}

fn write_csvs(prefix: &Path, opt: &Options, rep: &mut Report) -> Result<()> {
    let g = |x: f64| fmt_g(x);
    let mut out: Vec<(&str, String)> = Vec::new();
    if opt.runup.is_some() {
        let rows = rep.runup.iter().map(|r| vec![g(r.z), g(r.x), r.count.to_string()]);
        out.push(("Runup", table(runup::HEADER, &rep.parts, rows)));
    }
    if opt.do_front() {
        let rows = rep.front.iter().map(|f| {
            vec![g(f.front_x), g(f.front_z), g(f.rear_x), g(f.length), g(f.thickness_max), g(f.thickness_mean), f.count.to_string()]
        });
        out.push(("SlideFront", table(front::HEADER, &rep.parts, rows)));
    }
    if opt.belowz.is_some() {
        let rows = rep.below.iter().map(|b| vec![g(b.fraction), g(b.mass), b.count.to_string()]);
        out.push(("SlideBelow", table(&below::header(rep.data2d), &rep.parts, rows)));
    }
    if opt.section.is_some() {
        let rows = rep.section.iter().map(|s| {
            vec![g(s.vel), g(s.velx), s.count.to_string(), g(s.slide_vel), g(s.slide_velx), s.slide_count.to_string()]
        });
        out.push(("SlideSection", table(section::HEADER, &rep.parts, rows)));
    }
    for (name, text) in out {
        save_text(&csv_name(prefix, name), &text, &mut rep.files)?;
    }
    Ok(())
}

impl Report {
    /// The few numbers a modeller looks at first: peak run-up, the final slide geometry and
    /// mass fraction, the peak section velocity.
    pub fn summary(&self, opt: &Options) -> String {
        let mut s = String::new();
        let g = |x: f64| fmt_g(x);
        let (first, last) = (self.parts.first(), self.parts.last());
        if let (Some(a), Some(b)) = (first, last) {
            let _ = writeln!(s, "landslide: {} Part file(s), Parts {}..{}, t = {} .. {} s", self.parts.len(), a.0, b.0, g(a.1), g(b.1));
        }
        // The row of the largest finite value of `key`, with its Part and time.
        fn peak<T>(rows: &[T], parts: &[(u32, f64)], key: impl Fn(&T) -> f64) -> Option<(usize, f64, (u32, f64))> {
            rows.iter()
                .enumerate()
                .map(|(i, r)| (i, key(r)))
                .filter(|(_, v)| v.is_finite())
                .fold(None, |best: Option<(usize, f64)>, (i, v)| match best {
                    Some((_, bv)) if bv >= v => best,
                    _ => Some((i, v)),
                })
                .map(|(i, v)| (i, v, parts[i]))
        }
        if opt.runup.is_some() {
            match peak(&self.runup, &self.parts, |r| r.z) {
                Some((i, z, (n, t))) => {
                    let _ = writeln!(s, "  run-up: max z = {} m at x = {} m, t = {} s (Part {n})", g(z), g(self.runup[i].x), g(t));
                }
                None => {
                    let _ = writeln!(s, "  run-up: no wet water particle along the slope in any Part");
                }
            }
        }
        if let (true, Some(f), Some((n, t))) = (opt.do_front(), self.front.last(), last) {
            let _ = writeln!(
                s,
                "  slide at Part {n} (t = {} s): front x = {} m, rear x = {} m, length = {} m, thickness max {} m, mean {} m",
                g(*t), g(f.front_x), g(f.rear_x), g(f.length), g(f.thickness_max), g(f.thickness_mean)
            );
        }
        if let (Some(z), Some(b), Some((n, _))) = (opt.belowz, self.below.last(), last) {
            let unit = if self.data2d { "kg/m" } else { "kg" };
            let _ = writeln!(s, "  below z = {} m at Part {n}: fraction {}, mass {} {unit} ({} particles; mass from {})", g(z), g(b.fraction), g(b.mass), b.count, self.mass_source);
        }
        if let Some(x) = opt.section {
            match peak(&self.section, &self.parts, |r| r.vel) {
                Some((i, v, (n, t))) => {
                    let _ = writeln!(s, "  section x = {} m: peak mean speed {} m/s (vx {} m/s) at t = {} s (Part {n})", g(x), g(v), g(self.section[i].velx), g(t));
                }
                None => {
                    let _ = writeln!(s, "  section x = {} m: no slide particle crossed it", g(x));
                }
            }
        }
        for n in &self.notes {
            let _ = writeln!(s, "  note: {n}");
        }
        s
    }
}

#[cfg(test)]
mod tests;
