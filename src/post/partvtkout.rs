//! `rsph partvtkout`: PartVTKOut's job, the particles a run excluded (`PartOut_NNN.obi4`).
//! What the real PartVTKOut v5.4.266 writes, read off its output on DualSPHysics v5.4 runs:
//!
//! - `-savevtk BASE`: `BASE_NNNN.vtk` for every Part from `-first` (default 0) to the last Part
//!   with excluded particles (or `-last`), holding every particle excluded up to that Part
//!   (`-onlynew`: only those of that Part). Legacy binary POLYDATA with the arrays Idp, Vel,
//!   Rhop, PartOut (the Part that excluded it, unsigned short), Motive (1 position, 2 density,
//!   3 movement; unsigned char) and, with `-filexml`, Mk. A Part with none gets one dummy
//!   particle at the origin with zeros, so every file loads in ParaView;
//! - `-savecsv FILE`: one CSV of every selected particle: Pos, PartOut, Motive, Idp, Vel, Rhop
//!   (and Mk), floats as `%15.7E`, a `;` after every field;
//! - `-saveresume FILE`: per Part, `Part;TimeStep [s];Nout;Nout_Pos;Nout_Rhop;Nout_Vel;
//!   Nout_Unknown` (the time of a Part without exclusions is 0, since PartOut has no entry for it);
//! - `-onlypos` keeps the particles inside the box; `-first` only limits the Part files and
//!   resume rows, not the CSV or what the cumulative files count.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

use super::{fmt_e, make_parent, numbered, Classifier};
use crate::io::partdata::{PartOut, MOTIVE_DENSITY, MOTIVE_MOVEMENT, MOTIVE_POSITION};
use crate::io::vtk::{write_points, VtkArray, VtkData};

#[derive(Debug, Clone, Default)]
pub struct Options {
    pub dirin: PathBuf,
    pub filexml: Option<PathBuf>,
    pub first: Option<u32>,
    pub last: Option<u32>,
    pub onlynew: bool,
    /// `(min, max)` corners; a particle on the box's faces is inside.
    pub onlypos: Option<([f64; 3], [f64; 3])>,
    pub savevtk: Option<PathBuf>,
    pub savecsv: Option<PathBuf>,
    pub saveresume: Option<PathBuf>,
}

/// One excluded particle.
#[derive(Debug, Clone, Copy)]
struct Out {
    cpart: u32,
    idp: u32,
    pos: [f64; 3],
    vel: [f32; 3],
    rhop: f32,
    motive: u8,
}

#[derive(Debug, Default)]
pub struct Summary {
    /// Particles selected (excluded up to the last Part, inside -onlypos).
    pub particles: usize,
    pub last_part: u32,
    pub files: Vec<PathBuf>,
}

/// The `PartOut_NNN.obi4` files of `dir` (or of its `data/`), by number.
fn partout_files(dir: &Path) -> Result<Vec<PathBuf>> {
    for d in [dir.to_path_buf(), dir.join("data")] {
        let Ok(rd) = std::fs::read_dir(&d) else { continue };
        let mut v: Vec<PathBuf> = rd
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with("PartOut_") && n.ends_with(".obi4")))
            .collect();
        if !v.is_empty() {
            v.sort();
            return Ok(v);
        }
    }
    bail!("{}: no PartOut_NNN.obi4 file (nor in its data/ folder)", dir.display())
}

pub fn run(o: &Options) -> Result<Summary> {
    let mut all = Vec::new();
    let mut times: Vec<(u32, f64)> = Vec::new();
    for f in partout_files(&o.dirin)? {
        let po = PartOut::read(&f).with_context(|| format!("reading {}", f.display()))?;
        for b in po.parts {
            times.push((b.cpart, b.time));
            for i in 0..b.idp.len() {
                all.push(Out { cpart: b.cpart, idp: b.idp[i], pos: b.pos[i], vel: b.vel[i], rhop: b.rhop[i], motive: b.motive[i] });
            }
        }
    }
    let last_part = times.iter().map(|t| t.0).filter(|&p| o.last.is_none_or(|l| p <= l)).max().unwrap_or(0);
    let inside = |p: &[f64; 3]| o.onlypos.is_none_or(|(lo, hi)| (0..3).all(|k| p[k] >= lo[k] && p[k] <= hi[k]));
    let sel: Vec<Out> = all.into_iter().filter(|p| p.cpart <= last_part && inside(&p.pos)).collect();
    let mut cls = Classifier::default();
    if let Some(x) = &o.filexml {
        cls.set_blocks_from_xml(x)?;
    }
    let mk = |id: u32| cls.mk(id).unwrap_or(0) as u16;
    let mut s = Summary { particles: sel.len(), last_part, files: Vec::new() };
    let first = o.first.unwrap_or(0);
    if let Some(base) = &o.savevtk {
        for cpart in first..=last_part {
            let path = numbered(base, cpart, ".vtk");
            make_parent(&path)?;
            let mut v: Vec<Out> = sel.iter().filter(|p| if o.onlynew { p.cpart == cpart } else { p.cpart <= cpart }).copied().collect();
            if v.is_empty() {
                v.push(Out { cpart: 0, idp: 0, pos: [0.0; 3], vel: [0.0; 3], rhop: 0.0, motive: 0 });
            }
            let pts: Vec<[f32; 3]> = v.iter().map(|p| p.pos.map(|x| x as f32)).collect();
            let mut arrays = vec![
                VtkArray::new("Idp", VtkData::U32(v.iter().map(|p| p.idp).collect())),
                VtkArray::new("Vel", VtkData::F32x3(v.iter().map(|p| p.vel).collect())),
                VtkArray::new("Rhop", VtkData::F32(v.iter().map(|p| p.rhop).collect())),
                VtkArray::new("PartOut", VtkData::U16(v.iter().map(|p| p.cpart as u16).collect())),
                VtkArray::new("Motive", VtkData::U8(v.iter().map(|p| p.motive).collect())),
            ];
            if cls.has_mk() {
                arrays.push(VtkArray::new("Mk", VtkData::U16(v.iter().map(|p| if p.motive == 0 { 0 } else { mk(p.idp) }).collect())));
            }
            write_points(&path, &pts, &arrays)?;
            s.files.push(path);
        }
    }
    if let Some(path) = &o.savecsv {
        let mut t = String::from("Pos.x [m];Pos.y [m];Pos.z [m];PartOut;Motive;Idp;Vel.x [m/s];Vel.y [m/s];Vel.z [m/s];Rhop [kg/m^3];");
        if cls.has_mk() {
            t.push_str("Mk;");
        }
        t.push('\n');
        let e = |x: f32| fmt_e(f64::from(x), 15, 7);
        for p in &sel {
            let q = p.pos.map(|x| x as f32);
            let _ = write!(t, "{};{};{};{};{};{};{};{};{};{};", e(q[0]), e(q[1]), e(q[2]), p.cpart, p.motive, p.idp, e(p.vel[0]), e(p.vel[1]), e(p.vel[2]), e(p.rhop));
            if cls.has_mk() {
                let _ = write!(t, "{};", mk(p.idp));
            }
            t.push('\n');
        }
        write_text(path, &t)?;
        s.files.push(path.clone());
    }
    if let Some(path) = &o.saveresume {
        let mut t = String::from("Part;TimeStep [s];Nout;Nout_Pos;Nout_Rhop;Nout_Vel;Nout_Unknown\n");
        for cpart in first..=last_part {
            let time = times.iter().find(|x| x.0 == cpart).map_or(0.0, |x| x.1);
            let mut n = [0usize; 4];
            for p in sel.iter().filter(|p| p.cpart == cpart) {
                n[match p.motive {
                    MOTIVE_POSITION => 0,
                    MOTIVE_DENSITY => 1,
                    MOTIVE_MOVEMENT => 2,
                    _ => 3,
                }] += 1;
            }
            let _ = writeln!(t, "{cpart};{time:.6};{};{};{};{};{}", n.iter().sum::<usize>(), n[0], n[1], n[2], n[3]);
        }
        write_text(path, &t)?;
        s.files.push(path.clone());
    }
    Ok(s)
}

fn write_text(path: &Path, text: &str) -> Result<()> {
    make_parent(path)?;
    crate::io::write_atomic(path, |w| w.write_all(text.as_bytes())).with_context(|| format!("writing {}", path.display()))
}
