//! PartVTK's job (spec §4.4): one particle file per `Part_NNNN.bi4` of a run, with the type, mk and
//! variable filters of the real tool.
//!
//! What was checked against the real PartVTK v5.4 files in `refdata/dsph-runs/*/post/particles/`
//! (see `compat-tests/tests/post_tools.rs`):
//! - particles are written in the order of the Part file (not sorted by Idp), filtered;
//! - arrays `Idp` (unsigned_int, the `SCALARS` block), then `Vel` (float×3), `Rhop`, `Press` (float),
//!   `Type` (unsigned_char: 0 fixed, 1 moving, 2 floating, 3 fluid) in `FIELD FieldData`;
//! - `Press = B·((ρ/ρ0)^γ − 1)` from the Part header constants, computed in double precision and
//!   rounded to float (bit-identical to the real files).
//!
//! `Mk` (the `+mk` variable, unsigned_short) is placed after `Type`, as in the real tool's CSV.
//! `Vor` (`+vor`, float×3, [`super::vorticity`]) comes between `Press` and `Type`, as there.
//!
//! rsph's multiphase runs also store per-particle rheology arrays in their Part files (DualSPHysics
//! stores none, see its issues #77, #248, #333); `-vars:+visceff,+strainrate,+stress` writes them
//! after the others ([`NN_VARS`]).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

use super::savehdf5::Series;
use super::{
    classifier_for, data_dir, fmt_e, fmt_g, make_parent, numbered, press_of,
    Classifier, Kind, MkFilter, PartSelection, TypeFilter,
};
use crate::io::partdata::{PartData, RHEOLOGY_ARRAYS};
use crate::io::vtk::{write_points, write_vtp, VtkArray, VtkData};

/// Variables PartVTK can write, in output order.
pub const KNOWN_VARS: [&str; 10] = ["idp", "vel", "rhop", "press", "vor", "type", "mk", "visceff", "strainrate", "stress"];
/// The rheology variables: (variable, Part file array, CSV header). Effective kinematic
/// viscosity η, shear rate γ̇ = sqrt(2 D:D), shear stress ρ·η·γ̇.
pub const NN_VARS: [(&str, &str, &str); 3] = [
    ("visceff", RHEOLOGY_ARRAYS[0], "ViscEff [m^2/s]"),
    ("strainrate", RHEOLOGY_ARRAYS[1], "StrainRate [1/s]"),
    ("stress", RHEOLOGY_ARRAYS[2], "Stress [Pa]"),
];
/// The preset before `-vars:` is applied (spec §4.4).
pub const DEFAULT_VARS: [&str; 5] = ["idp", "vel", "rhop", "press", "type"];

#[derive(Debug, Clone)]
pub struct Options {
    pub sel: PartSelection,
    /// Selected variables, a subset of [`KNOWN_VARS`] in that order.
    pub vars: Vec<String>,
    /// Base name of the legacy `.vtk` files (`<base>_NNNN.vtk`).
    pub savevtk: Option<PathBuf>,
    /// Base name of XML `.vtp` files (`<base>_NNNN.vtp`).
    pub savevtp: Option<PathBuf>,
    /// Base name of the CSV files (`<base>_NNNN.csv`).
    pub savecsv: Option<PathBuf>,
    /// One VTKHDF file holding every selected Part as a time step (needs the `hdf5` feature).
    pub savehdf5: Option<PathBuf>,
}

impl Options {
    pub fn new(dirin: impl Into<PathBuf>) -> Options {
        Options {
            sel: PartSelection::new(dirin),
            vars: DEFAULT_VARS.iter().map(|s| s.to_string()).collect(),
            savevtk: None,
            savevtp: None,
            savecsv: None,
            savehdf5: None,
        }
    }

    fn has(&self, v: &str) -> bool {
        self.vars.iter().any(|x| x == v)
    }
}

/// What one run of the tool did.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    /// `(part number, particles written)`.
    pub parts: Vec<(u32, usize)>,
    pub files: Vec<PathBuf>,
}

/// The selected particles of one Part file.
pub struct Selection {
    pub time: f64,
    pub points: Vec<[f32; 3]>,
    /// Positions were stored in double precision (`Posd`): CSV prints them with `%20.12E`.
    pub pos_double: bool,
    pub pos: Vec<[f64; 3]>,
    pub idp: Vec<u32>,
    pub vel: Vec<[f32; 3]>,
    pub rhop: Vec<f32>,
    pub press: Vec<f32>,
    pub kind: Vec<Kind>,
    pub mk: Vec<u32>,
    /// `+vor`: the vorticity of each selected particle (empty otherwise).
    pub vor: Vec<[f32; 3]>,
    /// The requested [`NN_VARS`] (array name, values), in that order.
    pub nn: Vec<(&'static str, Vec<f32>)>,
}

/// Filters one Part file by type and mk.
pub fn select(
    part: &PartData,
    cls: &Classifier,
    onlytype: &TypeFilter,
    onlymk: Option<&MkFilter>,
    vars: &[String],
) -> Result<Selection> {
    let h = &part.header;
    if onlymk.is_some() && !cls.has_mk() {
        bail!("-onlymk needs the mk blocks: the data folder has no Part_Head.ibi4; give -filexml CASE.xml");
    }
    let mut s = Selection {
        time: part.time,
        points: Vec::new(),
        pos_double: part
            .pos
            .iter()
            .any(|p| p.iter().any(|&c| c as f32 as f64 != c)),
        pos: Vec::new(),
        idp: Vec::new(),
        vel: Vec::new(),
        rhop: Vec::new(),
        press: Vec::new(),
        kind: Vec::new(),
        mk: Vec::new(),
        vor: Vec::new(),
        nn: Vec::new(),
    };
    let mut rows = Vec::new();
    for i in 0..part.npok() {
        let id = part.idp[i];
        let k = cls.kind(id);
        if !onlytype.accepts(k) {
            continue;
        }
        let mk = cls.mk(id);
        if let Some(f) = onlymk {
            if !mk.is_some_and(|m| f.accepts(m)) {
                continue;
            }
        }
        let p = part.pos[i];
        s.points.push(p.map(|c| c as f32));
        s.pos.push(p);
        s.idp.push(id);
        s.vel.push(part.vel[i]);
        s.rhop.push(part.rhop[i]);
        s.press.push(press_of(part.rhop[i], h.b, h.rhop0, h.gamma));
        s.kind.push(k);
        s.mk.push(mk.unwrap_or(0));
        rows.push(i);
    }
    if vars.iter().any(|v| v == "vor") {
        s.vor = super::vorticity::vorticity(part, cls, &rows);
    }
    for (var, name, _) in NN_VARS {
        if !vars.iter().any(|v| v == var) {
            continue;
        }
        let a = part.extra.iter().find(|a| a.name == name).ok_or_else(|| {
            anyhow::anyhow!("-vars:+{var}: the Part file (t={} s) has no {name} array; rsph run writes it for cases with <nnphases>", part.time)
        })?;
        let crate::io::bi4::ArrayData::Float(v) = &a.data else { bail!("array {name} is not float") };
        if v.len() != part.npok() {
            bail!("array {name} has {} values for {} particles", v.len(), part.npok());
        }
        s.nn.push((name, rows.iter().map(|&i| v[i]).collect()));
    }
    Ok(s)
}

/// The VTK arrays of a selection, in PartVTK's order.
pub fn arrays(s: &Selection, opt: &Options) -> Vec<VtkArray> {
    let mut a = Vec::new();
    if opt.has("idp") {
        a.push(VtkArray::new("Idp", VtkData::U32(s.idp.clone())));
    }
    if opt.has("vel") {
        a.push(VtkArray::new("Vel", VtkData::F32x3(s.vel.clone())));
    }
    if opt.has("rhop") {
        a.push(VtkArray::new("Rhop", VtkData::F32(s.rhop.clone())));
    }
    if opt.has("press") {
        a.push(VtkArray::new("Press", VtkData::F32(s.press.clone())));
    }
    if opt.has("vor") {
        a.push(VtkArray::new("Vor", VtkData::F32x3(s.vor.clone())));
    }
    if opt.has("type") {
        a.push(VtkArray::new(
            "Type",
            VtkData::U8(s.kind.iter().map(|k| k.code()).collect()),
        ));
    }
    if opt.has("mk") {
        a.push(VtkArray::new(
            "Mk",
            VtkData::U16(s.mk.iter().map(|&m| m as u16).collect()),
        ));
    }
    for (name, v) in &s.nn {
        a.push(VtkArray::new(*name, VtkData::F32(v.clone())));
    }
    a
}

/// PartVTK's CSV (spec "Confirmed against real files" and §4.4): a count line, a blank line, then one row
/// per particle, `;` after every field, floats `%15.7E` (double positions `%20.12E`).
pub fn csv_text(s: &Selection, opt: &Options) -> String {
    let count = |f: &dyn Fn(Kind) -> bool| s.kind.iter().filter(|&&k| f(k)).count();
    let nfixed = count(&|k| k == Kind::Fixed);
    let nmoving = count(&|k| k == Kind::Moving);
    let nfloat = count(&|k| k == Kind::Floating);
    let nfluid = count(&|k| k == Kind::Fluid);
    let n = s.idp.len();
    let mut t = String::with_capacity(160 * n + 256);
    let _ = writeln!(t, "TimeStep [s];Np;Nbound;Nfixed;Nmoving;Nfloat;Nfluid");
    let _ = writeln!(
        t,
        "{};{n};{};{nfixed};{nmoving};{nfloat};{nfluid}",
        fmt_g(s.time),
        nfixed + nmoving + nfloat
    );
    t.push('\n');
    t.push_str("Pos.x [m];Pos.y [m];Pos.z [m];");
    if opt.has("idp") {
        t.push_str("Idp;");
    }
    if opt.has("vel") {
        t.push_str("Vel.x [m/s];Vel.y [m/s];Vel.z [m/s];");
    }
    if opt.has("rhop") {
        t.push_str("Rhop [kg/m^3];");
    }
    if opt.has("press") {
        t.push_str("Press [Pa];");
    }
    if opt.has("vor") {
        t.push_str("Vor.x [1/s];Vor.y [1/s];Vor.z [1/s];");
    }
    if opt.has("type") {
        t.push_str("Type;");
    }
    if opt.has("mk") {
        t.push_str("Mk;");
    }
    for (name, _) in &s.nn {
        let head = NN_VARS.iter().find(|v| v.1 == *name).map_or(*name, |v| v.2);
        t.push_str(head);
        t.push(';');
    }
    t.push('\n');
    let f = |t: &mut String, x: f32| {
        t.push_str(&fmt_e(f64::from(x), 15, 7));
        t.push(';');
    };
    for i in 0..n {
        for c in 0..3 {
            if s.pos_double {
                t.push_str(&fmt_e(s.pos[i][c], 20, 12));
                t.push(';');
            } else {
                f(&mut t, s.points[i][c]);
            }
        }
        if opt.has("idp") {
            let _ = write!(t, "{};", s.idp[i]);
        }
        if opt.has("vel") {
            for c in 0..3 {
                f(&mut t, s.vel[i][c]);
            }
        }
        if opt.has("rhop") {
            f(&mut t, s.rhop[i]);
        }
        if opt.has("press") {
            f(&mut t, s.press[i]);
        }
        if opt.has("vor") {
            for c in 0..3 {
                f(&mut t, s.vor[i][c]);
            }
        }
        if opt.has("type") {
            let _ = write!(t, "{};", s.kind[i].code());
        }
        if opt.has("mk") {
            let _ = write!(t, "{};", s.mk[i]);
        }
        for (_, v) in &s.nn {
            f(&mut t, v[i]);
        }
        t.push('\n');
    }
    t
}

/// Runs the tool over every Part file in range.
pub fn run(opt: &Options) -> Result<Summary> {
    if opt.savevtk.is_none()
        && opt.savevtp.is_none()
        && opt.savecsv.is_none()
        && opt.savehdf5.is_none()
    {
        bail!("nothing to write: give -savevtk, -savevtp, -savecsv or -savehdf5");
    }
    // First, so that a build without the hdf5 feature fails before reading any Part.
    let mut hdf5 = opt.savehdf5.as_deref().map(Series::create).transpose()?;
    let data = data_dir(&opt.sel.dirin)?;
    let parts = opt.sel.parts(&data)?;
    let mut cls: Option<Classifier> = None;
    let mut sum = Summary::default();
    for (num, path) in parts {
        let part = PartData::read(&path).with_context(|| format!("reading {}", path.display()))?;
        if cls.is_none() {
            cls = Some(classifier_for(&data, &part, opt.sel.filexml.as_deref())?);
        }
        let s = select(
            &part,
            cls.as_ref().expect("set above"),
            &opt.sel.onlytype,
            opt.sel.onlymk.as_ref(),
            &opt.vars,
        )?;
        let arr = arrays(&s, opt);
        if let Some(base) = &opt.savevtk {
            // A base ending in .vtp asks for XML output.
            let xml = base.extension().is_some_and(|e| e == "vtp");
            let f = numbered(base, num, if xml { ".vtp" } else { ".vtk" });
            make_parent(&f)?;
            if xml {
                write_vtp(&f, &s.points, &arr)?;
            } else {
                write_points(&f, &s.points, &arr)?;
            }
            sum.files.push(f);
        }
        if let Some(base) = &opt.savevtp {
            let f = numbered(base, num, ".vtp");
            make_parent(&f)?;
            write_vtp(&f, &s.points, &arr)?;
            sum.files.push(f);
        }
        if let Some(base) = &opt.savecsv {
            let f = numbered(base, num, ".csv");
            make_parent(&f)?;
            let text = csv_text(&s, opt);
            crate::io::write_atomic(&f, |w| w.write_all(text.as_bytes()))
                .with_context(|| format!("writing {}", f.display()))?;
            sum.files.push(f);
        }
        if let Some(h) = &mut hdf5 {
            h.append(s.time, &s.pos, &arr)?;
        }
        sum.parts.push((num, s.idp.len()));
    }
    if let Some(h) = hdf5 {
        sum.files.push(h.finish()?);
    }
    Ok(sum)
}

/// The output file of Part `num` for a `-savevtk` base (used by callers that want to open it).
pub fn vtk_name(base: &Path, num: u32) -> PathBuf {
    numbered(base, num, ".vtk")
}
