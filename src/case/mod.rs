//! The case reader: a DualSPHysics `*_Def.xml` (or GenCase's output `Case.xml`) into a typed
//! [`Case`]. Nothing downstream looks at XML again.

pub mod commands;
pub mod constants;
pub mod error;
pub mod expr;
pub mod motion;
pub mod params;
pub mod reader;
pub mod special;
pub mod xml;

use std::path::{Path, PathBuf};

use glam::DVec3;

pub use commands::{Cmd, CmdKind, Geometry, MkSel, Shape};
pub use constants::{Constants, ConstantsDef};
pub use error::{CaseError, Loc, Stage, Unsupported, Warning};
pub use params::Parameters;
pub use special::Special;

use crate::particles::{BlockKind, MkBlock};
use expr::ExprValue;
use reader::Ctx;
use xml::{Document, Element};

/// `<mkconfig boundcount fluidcount>`: how many mk numbers each kind may use; fixes the
/// global mk numbering (spec §1.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MkConfig {
    pub boundcount: u16,
    pub fluidcount: u16,
}

impl MkConfig {
    pub fn mkfluidfirst(&self) -> u16 {
        1
    }
    pub fn mkboundfirst(&self) -> u16 {
        self.fluidcount + 1
    }
}

/// `<mkorientfluid mk orient>` / `<mkorientbound ...>`: the axis order of particle ids in
/// that mk's block (letters slowest to fastest, upper case descending).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MkOrient {
    pub fluid: std::collections::HashMap<u16, String>,
    pub bound: std::collections::HashMap<u16, String>,
}

/// `<casedef><initials>` applied by GenCase.
#[derive(Debug, Clone, PartialEq)]
pub enum Initial {
    Velocity { mkfluid: u16, vel: DVec3, onlypos: Option<(DVec3, DVec3)> },
    /// Hydrostatic density of one fluid mk below its highest particle.
    DensityDepth { mkfluid: u16 },
    DensityUniform { mkfluid: u16, rhop: f64, onlypos: Option<(DVec3, DVec3)> },
    /// Density linear from `r1` at `p1` to `r2` at `p2` along p1→p2, held beyond them.
    DensityGradient { mkfluid: u16, p1: DVec3, r1: f64, p2: DVec3, r2: f64 },
    /// Translates the particles of one mk.
    Move { sel: commands::MkSel, d: DVec3, at: Loc },
    /// Rotates the particles of one mk (and their velocities) by `angle` (rad) about p1→p2.
    RotateAxis { sel: commands::MkSel, angle: f64, p1: DVec3, p2: DVec3, at: Loc },
}

/// `<execution><particles>` as GenCase wrote it (present when reading a GenCase output).
#[derive(Debug, Clone, PartialEq)]
pub struct ParticlesDef {
    pub np: u64,
    pub mkboundfirst: u16,
    pub mkfluidfirst: u16,
    pub blocks: Vec<MkBlock>,
    /// One per floating block, in block order.
    pub floats: Vec<crate::particles::FloatBody>,
}

#[derive(Debug, Clone)]
pub struct Case {
    /// Case name: GenCase's output name, else the file stem without `_Def`.
    pub name: String,
    pub file: PathBuf,
    pub dir: PathBuf,
    /// The folder GenCase's output goes to, where GenCase looks for files the case names
    /// relative to its output (the `<normals>` mesh); the case's folder when not given.
    pub out_dir: PathBuf,
    pub ctes: ConstantsDef,
    pub mkconfig: MkConfig,
    pub mkconfig_orient: MkOrient,
    pub geometry: Option<Geometry>,
    pub initials: Vec<Initial>,
    pub params: Parameters,
    pub special: Special,
    pub motion: motion::Motion,
    pub floatings: Vec<motion::Floating>,
    /// `<casedef><normals>`: how GenCase computes the mDBC normals of the boundary particles.
    pub normals: Option<NormalsDef>,
    /// From a GenCase output xml only.
    pub particles: Option<ParticlesDef>,
    pub constants: Option<Constants>,
    pub warnings: Vec<Warning>,
    pub unsupported: Vec<Unsupported>,
    /// The parsed document, kept so gencase can write its output xml from it.
    pub doc: Document,
}

/// `<casedef><normals>`: GenCase's mDBC normals (`src/gencase/normals.rs`).
#[derive(Debug, Clone, PartialEq)]
pub struct NormalsDef {
    pub at: Loc,
    /// The geometry the normals are taken from: the deprecated form's `<geometryfile>` and
    /// `<distanceh>`, or v5.4's `<norgeometry>`.
    pub geometry: Option<NorGeometry>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct NorGeometry {
    /// The mesh file (`[CaseName]_hdp_Actual.vtk`, a `<shapeout>` of the same run, or a file
    /// beside the case), `[expr]`s substituted.
    pub file: String,
    /// Largest distance of a particle behind a face, in h (default 2).
    pub distanceh: f64,
    pub at: Loc,
}

/// Reads `<normals>`, refusing (for the gencase stage) what rsph does not compute.
fn read_normals(cx: &mut Ctx, el: &Element) -> Result<NormalsDef, CaseError> {
    // v5.2 writes `value=`, v5.4 `v=`.
    let val = |cx: &Ctx, e: &Element| -> Result<Option<f64>, CaseError> {
        match cx.num(e, "v")? {
            Some(v) => Ok(Some(v)),
            None => cx.num(e, "value"),
        }
    };
    let geometry_of = |cx: &mut Ctx, g: &Element| -> Result<Option<NorGeometry>, CaseError> {
        let Some(f) = g.child("geometryfile") else { return Ok(None) };
        let file = cx.text_attr(f, "file")?.filter(|t| !t.trim().is_empty()).ok_or_else(|| cx.err(f, "<geometryfile> needs file=\"...\""))?;
        let distanceh = match g.child("distanceh") {
            Some(d) => val(cx, d)?.ok_or_else(|| cx.err(d, "<distanceh> needs v=\"...\""))?,
            None => 2.0,
        };
        if let Some(m) = g.child("maxsizeh") {
            if val(cx, m)?.unwrap_or(0.0) != 0.0 {
                cx.unsupported(m, "<normals> <maxsizeh> (a limit on the normal size)", Stage::Gencase);
            }
        }
        Ok(Some(NorGeometry { file: file.trim().to_string(), distanceh, at: cx.loc(f) }))
    };
    let mut geometry = None;
    for c in el.elements() {
        if !cx.active(c)? {
            continue;
        }
        match c.name.to_ascii_lowercase().as_str() {
            // The deprecated form (v5.0-5.2): the geometry's settings straight under <normals>.
            "geometryfile" | "distanceh" => {
                if geometry.is_none() {
                    geometry = geometry_of(cx, el)?;
                }
            }
            "norgeometry" => {
                // GenCase v5.4 reads its settings from children only and stops on an attribute
                // ("Attribute 'file' is unknown").
                if let Some(a) = c.attrs.iter().find(|a| !["comment", "active"].iter().any(|k| a.name.eq_ignore_ascii_case(k))) {
                    return Err(cx.err(c, format!("attribute '{}' is unknown: <norgeometry> takes <geometryfile file=\"...\"/> and <distanceh v=\"...\"/> as children", a.name)));
                }
                geometry = Some(geometry_of(cx, c)?.ok_or_else(|| cx.err(c, "<norgeometry> needs a <geometryfile file=\"...\"/> child"))?);
            }
            "svshapes" | "svnormals" | "maxsizeh" => {}
            other => cx.unsupported(c, format!("<normals><{other}>"), Stage::Gencase),
        }
    }
    if el.child("geometryfile").is_some() {
        cx.warn(el, "this <normals> form (geometryfile directly under <normals>) is deprecated in GenCase v5.4; <norgeometry> replaces it");
    }
    Ok(NormalsDef { at: cx.loc(el), geometry })
}

/// The file a user may name without `.xml`, as DualSPHysics scripts do (`GenCase Case_Def`).
pub fn resolve_xml_path(p: &Path) -> PathBuf {
    if p.extension().map(|e| e.eq_ignore_ascii_case("xml")).unwrap_or(false) || p.exists() {
        p.to_path_buf()
    } else {
        let mut s = p.as_os_str().to_owned();
        s.push(".xml");
        PathBuf::from(s)
    }
}

/// The `<execution><particles>` blocks and `<constants>` of a GenCase output, read without the
/// rest of the file: what a particle set is compared by, even where the execution section
/// holds something the solver's reader refuses.
pub fn read_gencase_blocks(path: &Path) -> Result<(Option<ParticlesDef>, Option<Constants>), CaseError> {
    let doc = Document::load(&resolve_xml_path(path))?;
    let mut cx = Ctx::new(&doc.file.display().to_string());
    let (mut particles, mut constants) = (None, None);
    if let Some(e) = doc.root.child("execution") {
        if let Some(p) = e.child("particles") {
            particles = Some(read_particles(&mut cx, p)?);
        }
        if let Some(c) = e.child("constants") {
            constants = Some(Constants::read_execution(&cx, c)?);
        }
    }
    Ok((particles, constants))
}

impl Case {
    pub fn load(path: &Path) -> Result<Case, CaseError> {
        Self::load_dp(path, None)
    }

    /// GenCase's `-dp:`: `dp` replaces `<definition dp>`, before any expression reads `Dp`, so
    /// one file serves every resolution when its sizes are written in terms of `Dp`.
    pub fn load_dp(path: &Path, dp: Option<f64>) -> Result<Case, CaseError> {
        Self::load_as(path, dp, None)
    }

    /// [`Case::load_dp`] for GenCase's output `OUT/NAME`: GenCase's `CaseName` is the output's
    /// name, not the definition's (`GenCase Tank_Def out/Other` writes `Other_hdp_Actual.vtk`
    /// and finds it again as `[CaseName]_hdp_Actual.vtk`), and it opens the `<normals>` mesh
    /// in OUT ("Cannot open the file. File: OUT/VaneShear_hdp_Actual.vtk"). Without one, the
    /// definition's name less `_Def` and its folder, as `GenCase Case_Def Case` gives.
    pub fn load_as(path: &Path, dp: Option<f64>, out: Option<&Path>) -> Result<Case, CaseError> {
        let path = resolve_xml_path(path);
        let doc = Document::load(&path)?;
        let name = out.and_then(|o| o.file_name()).map(|n| n.to_string_lossy().into_owned());
        let mut case = Self::from_document_dp(doc, dp, name.as_deref())?;
        if let Some(dir) = out.and_then(|o| o.parent()) {
            case.out_dir = dir.to_path_buf();
        }
        Ok(case)
    }

    pub fn from_document(doc: Document) -> Result<Case, CaseError> {
        Self::from_document_dp(doc, None, None)
    }

    fn from_document_dp(doc: Document, dp_override: Option<f64>, case_name: Option<&str>) -> Result<Case, CaseError> {
        let file = doc.file.display().to_string();
        let stem = doc.file.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let name = case_name.map_or_else(|| stem.strip_suffix("_Def").unwrap_or(&stem).to_string(), str::to_string);
        let dir = doc.file.parent().map(Path::to_path_buf).unwrap_or_default();
        let mut cx = Ctx::new(&file);
        let root = &doc.root;
        if !root.name.eq_ignore_ascii_case("case") {
            return Err(cx.err(root, format!("root element is <{}>, expected <case>", root.name)));
        }
        set(&mut cx, root, "CaseName", ExprValue::Str(name.clone()))?;

        let casedef = root.child("casedef");
        let ctes = match casedef.and_then(|c| c.child("constantsdef")) {
            Some(c) => ConstantsDef::read(&mut cx, c)?,
            None => ConstantsDef::default(),
        };
        let mut mkconfig_orient = MkOrient::default();
        let mkconfig = match casedef.and_then(|c| c.child("mkconfig")) {
            Some(m) => {
                let b = cx.num_or(m, "boundcount", 240.0)?;
                let f = cx.num_or(m, "fluidcount", 9.0)?;
                if !(0.0..=65535.0).contains(&b) || !(0.0..=65535.0).contains(&f) {
                    return Err(cx.err(m, "boundcount/fluidcount out of range"));
                }
                for c in m.elements() {
                    let n = c.name.to_ascii_lowercase();
                    match n.as_str() {
                        "mkorientfluid" | "mkorientbound" => {
                            let mk = cx.req_num(c, "mk")? as u16;
                            let o = c.attr("orient").unwrap_or("").trim().to_string();
                            let map = if n == "mkorientfluid" { &mut mkconfig_orient.fluid } else { &mut mkconfig_orient.bound };
                            map.insert(mk, o);
                        }
                        _ => cx.unsupported(c, format!("<mkconfig><{}>", c.name), Stage::Gencase),
                    }
                }
                MkConfig { boundcount: b as u16, fluidcount: f as u16 }
            }
            None => MkConfig { boundcount: 240, fluidcount: 9 },
        };

        let geometry = match casedef.and_then(|c| c.child("geometry")) {
            Some(g) => Some(read_geometry(&mut cx, g, &ctes, &dir, dp_override)?),
            None => None,
        };

        let mut initials = Vec::new();
        let mut floatings = Vec::new();
        let mut normals = None;
        let mut motion = motion::Motion::default();
        if let Some(cd) = casedef {
            for c in cd.elements() {
                match c.name.to_ascii_lowercase().as_str() {
                    "constantsdef" | "mkconfig" | "geometry" => {}
                    "initials" => initials = read_initials(&mut cx, c)?,
                    "floatings" => {
                        floatings = motion::read_floatings(&mut cx, c)?;
                    }
                    "motion" => motion = motion::Motion::read(&mut cx, c)?,
                    "normals" => {
                        // Normals only feed mDBC; the particles themselves do not depend on
                        // them, and a DBC run ignores them (Scene::new decides).
                        if cx.active(c)? {
                            normals = Some(read_normals(&mut cx, c)?);
                        }
                    }
                    "properties" => cx.warn(c, "<properties> is Chrono/DEM metadata; rsph does not use it"),
                    // Inside <commands> it turns the shapes drawn after it; here GenCase v5.4
                    // takes no notice of it (a tank's normals are the same with invert="true").
                    "setnormalinvert" => cx.warn(c, "<setnormalinvert> directly under <casedef> has no effect (GenCase v5.4 ignores it there too); put it in the <commands> before the shapes it should turn"),
                    other => cx.unsupported(c, format!("<casedef><{other}>"), Stage::Gencase),
                }
            }
        }

        let exec = root.child("execution");
        let params = match exec.and_then(|e| e.child("parameters")) {
            Some(p) => Parameters::read(&mut cx, p)?,
            None => Parameters { at: Some(cx.loc(exec.unwrap_or(root))), ..Default::default() },
        };
        let mut special = Special::default();
        let mut particles = None;
        let mut constants = None;
        if let Some(e) = exec {
            for c in e.elements() {
                match c.name.to_ascii_lowercase().as_str() {
                    "parameters" => {}
                    "special" => special = Special::read(&mut cx, c)?,
                    "particles" => particles = Some(read_particles(&mut cx, c)?),
                    "constants" => constants = Some(Constants::read_execution(&cx, c)?),
                    "motion" => {
                        // GenCase writes the casedef motion here again with each objreal
                        // `ref` renumbered to its blocks' `refmotion`; the casedef one
                        // (refs are mkbounds) wins when both are present.
                        let m = motion::Motion::read(&mut cx, c)?;
                        if motion.objects.is_empty() {
                            motion = motion::Motion { by_refmotion: true, ..m };
                        }
                    }
                    "floatings" => {
                        if floatings.is_empty() {
                            floatings = motion::read_floatings(&mut cx, c)?;
                        }
                    }
                    // Written by GenCase for the solver; nothing in them is needed here.
                    "uservars" | "vtkout" => {}
                    other => cx.unsupported(c, format!("<execution><{other}>"), Stage::Solver),
                }
            }
        }
        Ok(Case {
            name,
            file: doc.file.clone(),
            out_dir: dir.clone(),
            dir,
            ctes,
            mkconfig,
            mkconfig_orient,
            geometry,
            initials,
            params,
            special,
            motion,
            floatings,
            normals,
            particles,
            constants,
            warnings: cx.warnings,
            unsupported: cx.unsupported,
            doc,
        })
    }

    /// Unsupported features that stop the given stage.
    pub fn blockers(&self, stage: Stage) -> impl Iterator<Item = &Unsupported> {
        self.unsupported.iter().filter(move |u| u.stage == stage)
    }
}

fn set(cx: &mut Ctx, el: &Element, name: &str, v: ExprValue) -> Result<(), CaseError> {
    cx.vars.set(name, v).map_err(|e| cx.err(el, format!("variable {name}: {e}")))
}

fn read_geometry(cx: &mut Ctx, g: &Element, ctes: &ConstantsDef, dir: &Path, dp_override: Option<f64>) -> Result<Geometry, CaseError> {
    let commands = g.child("commands");
    // Known before <predefinition> runs: what comes from <constantsdef>.
    for (n, v) in [("Gravity_x", ctes.gravity.x), ("Gravity_y", ctes.gravity.y), ("Gravity_z", ctes.gravity.z), ("Rhop0", ctes.rhop0)] {
        set(cx, g, n, ExprValue::Num(v))?;
    }
    if let Some(pre) = g.child("predefinition") {
        let mut r = commands::CommandReader::new(cx, dir.to_path_buf(), commands);
        r.run(pre)?;
        if !r.out.is_empty() {
            let at = &r.out[0].at;
            return Err(CaseError::bad(at.clone(), "only variable commands may stand in <predefinition>"));
        }
    }
    let def = g.child("definition").ok_or_else(|| cx.err(g, "<geometry> needs <definition dp=...>"))?;
    let dp = match dp_override {
        Some(d) => d,
        None => cx.req_num(def, "dp")?,
    };
    if !(dp > 0.0 && dp.is_finite()) {
        return Err(cx.err(def, format!("dp must be > 0, is {dp}")));
    }
    // The domain limits may use Dp (corpus 21: pointmin x="#-modelx-sk-Dp").
    set(cx, def, "Dp", ExprValue::Num(dp))?;
    let pointref = cx.child_vec3(def, "pointref")?;
    let pointmin = cx.req_child_vec3(def, "pointmin")?;
    let pointmax = cx.req_child_vec3(def, "pointmax")?;
    if pointmin.cmpgt(pointmax).any() {
        return Err(cx.err(def, "pointmin is above pointmax on some axis"));
    }
    let data2d = pointmin.y == pointmax.y;

    // The names GenCase defines before running the commands (its .out lists them).
    let vol = if data2d { dp * dp } else { dp * dp * dp };
    let provisional = Constants::resolve(ctes, dp, data2d, pointmin.y, None);
    let pre: [(&str, f64); 13] = [
        ("VResId", 0.0),
        ("Dp", dp),
        ("PosMin_x", pointmin.x),
        ("PosMin_y", pointmin.y),
        ("PosMin_z", pointmin.z),
        ("PosMax_x", pointmax.x),
        ("PosMax_y", pointmax.y),
        ("PosMax_z", pointmax.z),
        ("Data2D", if data2d { 1.0 } else { 0.0 }),
        ("Data2DPosy", pointmin.y),
        ("H", provisional.h),
        ("MassBound", ctes.massbound.given().unwrap_or(ctes.rhop0 * vol)),
        ("MassFluid", ctes.massfluid.given().unwrap_or(ctes.rhop0 * vol)),
    ];
    for (n, v) in pre {
        set(cx, def, n, ExprValue::Num(v))?;
    }
    let mut r = commands::CommandReader::new(cx, dir.to_path_buf(), commands);
    if let Some(c) = commands {
        let main = c.child("mainlist").ok_or_else(|| r.cx.err(c, "<commands> needs a <mainlist>"))?;
        r.run(main)?;
    }
    let cmds = r.out;
    Ok(Geometry { dp, pointref, pointmin, pointmax, data2d, commands: cmds })
}

fn read_initials(cx: &mut Ctx, el: &Element) -> Result<Vec<Initial>, CaseError> {
    let mut out = Vec::new();
    for c in el.elements() {
        if !cx.active(c)? {
            continue;
        }
        match c.name.to_ascii_lowercase().as_str() {
            "velocity" => {
                let onlypos = cx.onlypos(c)?;
                let vel = match c.child("direction") {
                    None => cx.vec3(c)?,
                    Some(d) => {
                        if let Some(p) = c.child("velocity2").or_else(|| c.child("velocity3")) {
                            // GenCase v5.4.354 refuses these too ("Element 'velocity2' is invalid").
                            return Err(cx.err(p, format!("<{}> in <initials><velocity> is not read by GenCase v5.4 (use <special><initialize><fluidvelocity> for a profile)", p.name)));
                        }
                        let v = c.child("velocity").ok_or_else(|| cx.err(c, "<velocity> with <direction> needs <velocity v=\"...\">"))?;
                        cx.vec3(d)?.normalize_or_zero() * cx.req_num(v, "v")?
                    }
                };
                out.push(Initial::Velocity { mkfluid: cx.req_num(c, "mkfluid")? as u16, vel, onlypos });
            }
            "densityuniform" => {
                let onlypos = cx.onlypos(c)?;
                out.push(Initial::DensityUniform { mkfluid: cx.req_num(c, "mkfluid")? as u16, rhop: cx.req_num(c, "rhop")?, onlypos });
            }
            "densitygradient" => {
                let end = |n: &str| -> Result<(DVec3, f64), CaseError> {
                    let e = c.child(n).ok_or_else(|| cx.err(c, format!("<densitygradient> needs <{n} x y z rhop>")))?;
                    Ok((cx.vec3(e)?, cx.req_num(e, "rhop")?))
                };
                let ((p1, r1), (p2, r2)) = (end("pos1")?, end("pos2")?);
                out.push(Initial::DensityGradient { mkfluid: cx.req_num(c, "mkfluid")? as u16, p1, r1, p2, r2 });
            }
            "move" | "rotateaxis" => {
                let sel = match (c.attr("mkfluid"), c.attr("mkbound")) {
                    (Some(_), None) => commands::MkSel::Fluid(cx.req_num(c, "mkfluid")? as u16),
                    (None, Some(_)) => commands::MkSel::Bound(cx.req_num(c, "mkbound")? as u16),
                    _ => return Err(cx.err(c, format!("<{}> needs one of mkfluid or mkbound", c.name))),
                };
                if c.name.eq_ignore_ascii_case("move") {
                    out.push(Initial::Move { sel, d: cx.vec3(c)?, at: cx.loc(c) });
                } else {
                    let a = cx.req_num(c, "angle")?;
                    let units = c.attr("anglesunits").unwrap_or("degrees").trim().to_ascii_lowercase();
                    let angle = match units.as_str() {
                        "degrees" => a.to_radians(),
                        "radians" => a,
                        u => return Err(cx.err(c, format!("anglesunits=\"{u}\": degrees or radians"))),
                    };
                    out.push(Initial::RotateAxis { sel, angle, p1: cx.req_child_vec3(c, "axisp1")?, p2: cx.req_child_vec3(c, "axisp2")?, at: cx.loc(c) });
                }
            }
            "densitydepth" => {
                for k in c.elements() {
                    cx.unsupported(k, format!("<densitydepth><{}>", k.name), Stage::Gencase);
                }
                out.push(Initial::DensityDepth { mkfluid: cx.req_num(c, "mkfluid")? as u16 });
            }
            // GenCase v5.4 gives the same positions on every run of one seed (11_Floating/CaseFloatingSphereVal2D,
            // run twice: identical .bi4; its offsets reach 1.3e-5 m in x and z, none in y), so
            // they are GenCase's generator's numbers, which rsph does not have.
            "moverandom" => cx.unsupported(c, "<initials><moverandom> (GenCase's offsets are reproducible for a seed but come from its own random generator, which rsph does not reproduce)", Stage::Gencase),
            other => cx.unsupported(c, format!("<initials><{other}>"), Stage::Gencase),
        }
    }
    Ok(out)
}

fn read_particles(cx: &mut Ctx, el: &Element) -> Result<ParticlesDef, CaseError> {
    let mut blocks = Vec::new();
    let mut floats = Vec::new();
    for c in el.elements() {
        let kind = match c.name.to_ascii_lowercase().as_str() {
            "fixed" => BlockKind::Fixed,
            "moving" => BlockKind::Moving,
            "floating" => BlockKind::Floating,
            "fluid" => BlockKind::Fluid,
            // Chrono/DEM material links written beside the blocks: metadata only.
            "properties" => continue,
            other => return Err(cx.err(c, format!("unknown particle block <{other}>"))),
        };
        let mktype_attr = if kind == BlockKind::Fluid { "mkfluid" } else { "mkbound" };
        blocks.push(MkBlock {
            kind,
            mktype: cx.req_num(c, mktype_attr)? as u16,
            mk: cx.req_num(c, "mk")? as u16,
            begin: cx.req_num(c, "begin")? as u64,
            count: cx.req_num(c, "count")? as u64,
            refmotion: cx.num(c, "refmotion")?.map(|v| v as u32),
        });
        if kind == BlockKind::Floating {
            let b = blocks.last().expect("just pushed");
            floats.push(read_float_block(cx, c, b)?);
        }
    }
    Ok(ParticlesDef {
        np: cx.req_num(el, "np")? as u64,
        mkboundfirst: cx.req_num(el, "mkboundfirst")? as u16,
        mkfluidfirst: cx.req_num(el, "mkfluidfirst")? as u16,
        blocks,
        floats,
    })
}

/// A `<floating>` block of GenCase's output as DualSPHysics reads it
/// (JCasePartBlock_Floating::ReadXml): `<inertia x y z/>` is the diagonal, else three
/// `<values v11.. />` rows; `translation`/`rotation` and `velini`/`omegaini` are older names.
fn read_float_block(cx: &mut Ctx, el: &Element, b: &MkBlock) -> Result<crate::particles::FloatBody, CaseError> {
    let req = |cx: &Ctx, name: &str| cx.child_value(el, name)?.ok_or_else(|| cx.err(el, format!("<floating> needs <{name} value=...>")));
    let inertia = match el.child("inertia") {
        None => return Err(cx.err(el, "<floating> needs <inertia>")),
        Some(i) if i.attr("x").is_some() && i.attr("y").is_some() && i.attr("z").is_some() => {
            let d = cx.vec3(i)?;
            [[d.x, 0.0, 0.0], [0.0, d.y, 0.0], [0.0, 0.0, d.z]]
        }
        Some(i) => motion::matrix_rows(cx, i)?,
    };
    let dof = |cx: &Ctx, new: &str, old: &str| -> Result<[bool; 3], CaseError> {
        let v = cx.child_vec3(el, if el.child(old).is_some() { old } else { new })?.unwrap_or(glam::DVec3::ONE);
        Ok([v.x != 0.0, v.y != 0.0, v.z != 0.0])
    };
    let vel = |cx: &Ctx, new: &str, old: &str| -> Result<[f64; 3], CaseError> {
        Ok(cx.child_vec3(el, if el.child(new).is_some() { new } else { old })?.unwrap_or_default().to_array())
    };
    motion::refuse_imposed(cx, el);
    Ok(crate::particles::FloatBody {
        mkbound: b.mktype,
        begin: b.begin,
        count: b.count,
        massbody: req(cx, "massbody")?,
        masspart: req(cx, "masspart")?,
        center: cx.req_child_vec3(el, "center")?.to_array(),
        inertia,
        translation_free: dof(cx, "translationDOF", "translation")?,
        rotation_free: dof(cx, "rotationDOF", "rotation")?,
        linvel_ini: vel(cx, "linearvelini", "velini")?,
        angvel_ini: vel(cx, "angularvelini", "omegaini")?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const REAL: &str = include_str!("../../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");

    fn load_str(s: &str) -> Result<Case, CaseError> {
        Case::from_document(Document::parse(s, Path::new("t_Def.xml"))?)
    }

    #[test]
    fn real_case_reads() {
        let c = load_str(REAL).unwrap();
        assert_eq!(c.name, "t");
        let g = c.geometry.as_ref().unwrap();
        assert!(g.data2d);
        assert_eq!(g.commands.len(), 5);
        assert_eq!(c.params.time_max, 2.0);
        assert_eq!(c.special.gauges.len(), 2);
        c.params.check_required().unwrap();
    }

    #[test]
    fn bad_values_name_line_and_path() {
        let bad = REAL.replace("<drawbox>\n                        <boxfill>solid</boxfill>", "<drawbox>\n                        <boxfill>solidd</boxfill>");
        let e = load_str(&bad).unwrap_err();
        let s = e.to_string();
        assert!(s.contains("t_Def.xml:") && s.contains("mainlist/drawbox[1]") && s.contains("solidd"), "{s}");
        let bad = REAL.replace("dp=\"0.01\"", "dp=\"#Dp0*2\"");
        let s = load_str(&bad).unwrap_err().to_string();
        assert!(s.contains("Dp0") && s.contains("definition"), "{s}");
        let bad = REAL.replace("key=\"Visco\"", "key=\"Viscous\"");
        let c = load_str(&bad).unwrap();
        assert!(c.warnings.iter().any(|w| w.msg.contains("Viscous")), "unknown key is a warning");
        assert!(c.params.check_required().unwrap_err().to_string().contains("Visco"));
    }

    #[test]
    fn deprecated_domain_keys_are_read_as_dualsphysics_does() {
        use params::DomainBound;
        // 07_UserWavemaker2D: IncZ = 0.5 (DualSPHysics v5.4: MapRealPos z max 2.28849 for its
        // particles, what `default + 50%` gives).
        let old = "<simulationdomain comment=\"Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)\">\n                <posmin x=\"default\" y=\"default\" z=\"default\" comment=\"e.g.: x=0.5, y=default-1, z=default-10%\" />\n                <posmax x=\"default\" y=\"default\" z=\"default + 50%\" />\n            </simulationdomain>";
        assert!(REAL.contains(old));
        let s = REAL.replace(old, "<parameter key=\"IncZ\" value=\"0.5\" /><parameter key=\"DomainFixedXmin\" value=\"-0.25\" />");
        let c = load_str(&s).unwrap();
        let d = c.params.domain.expect("domain from the old keys");
        assert_eq!(d.posmax[2], DomainBound::DefaultPlusPercent(50.0));
        assert_eq!(d.posmin[0], DomainBound::Fixed(-0.25));
        assert_eq!((d.posmin[2], d.posmax[0]), (DomainBound::Default, DomainBound::Default));
        // With a non-default <simulationdomain> too, DualSPHysics refuses the case.
        let both = REAL.replace("<parameter key=\"TimeMax\"", "<parameter key=\"IncZ\" value=\"0.5\" /><parameter key=\"TimeMax\"");
        let e = load_str(&both).unwrap_err().to_string();
        assert!(e.contains("simulationdomain") && e.contains("deprecated"), "{e}");
        // IncZ = 0 means unset.
        let zero = REAL.replace(old, "<parameter key=\"IncZ\" value=\"0\" />");
        assert!(load_str(&zero).unwrap().params.domain.is_none());
    }

    #[test]
    fn newvar_attributes_are_variables_but_rem_and_print() {
        // GenCase v5.4 (checked under wine): `_rem` and `_print` are skipped, every other
        // attribute is an expression, so a comment text is an unknown variable there.
        let with = |attr: &str| REAL.replace("<setmkbound mk=\"0\" />", &format!("<newvar W=\"#2*Dp\" {attr} /><setmkbound mk=\"0\" />"));
        for ok in ["_rem=\"Wall thickness\"", "_print=\"1\"", "_zz=\"2\""] {
            load_str(&with(ok)).unwrap_or_else(|e| panic!("{ok}: {e}"));
        }
        for bad in ["comment=\"Wall thickness\"", "_comment=\"Wall thickness\"", "units_comment=\"m\""] {
            let e = load_str(&with(bad)).expect_err(bad).to_string();
            assert!(e.contains("t_Def.xml:") && e.contains("newvar") && e.contains("comment"), "{bad}: {e}");
        }
    }

    #[test]
    fn motion_summary_lists_each_chain() {
        let c = load_str(include_str!("../../xml-cases/CaseMotion2D/CaseMotion2D_Def.xml")).unwrap();
        let s = c.motion.summary();
        assert_eq!(s.len(), 3, "{s:?}");
        assert_eq!(s[0], "objreal ref=10: begin mov 1 from 0.1 s; 1 mvrectace 0.4 s -> 2; 2 mvrect 0.3 s -> 4; 4 mvrectace 0.4 s -> 3; 3 wait 0.2 s -> 5; 5 mvrectsinu 1 s");
        assert_eq!(s[1], "objreal ref=11: begin mov 1 from 0.253 s; 1 mvrotsinu 10 s");
    }

    #[test]
    fn unknown_commands_are_refused_with_their_path() {
        let s = REAL.replace("<setmkbound mk=\"0\" />", "<setmkbound mk=\"0\" /><drawwave depth=\"1\"/>");
        let c = load_str(&s).unwrap();
        let u = c.blockers(Stage::Gencase).next().expect("drawwave is not implemented");
        assert!(u.feature.contains("drawwave") && u.at.path.ends_with("mainlist/drawwave"), "{u}");
    }

    #[test]
    fn mesh_autofill_advanced_and_depth_are_read() {
        // 46_AdvDrawFileTetrapod's fifth tetrapod.
        let s = REAL.replace(
            "<setmkbound mk=\"0\" />",
            "<setmkbound mk=\"0\" /><drawfilevtk file=\"m.vtk\" autofill=\"true\" advanced=\"true\"><depth depthmin=\"#Dp*1\" depthmax=\"#Dp*3\" /></drawfilevtk>",
        );
        let c = load_str(&s).unwrap();
        assert!(c.blockers(Stage::Gencase).next().is_none());
        let g = c.geometry.as_ref().unwrap();
        let mesh = g.commands.iter().find_map(|k| match &k.kind {
            commands::CmdKind::Draw(Shape::FileMesh { autofill, advanced, depth, .. }) => Some((*autofill, *advanced, *depth)),
            _ => None,
        });
        let (af, adv, d) = mesh.expect("the mesh command");
        assert!(af && adv);
        assert!((d.min.unwrap() - 0.01).abs() < 1e-15 && (d.max.unwrap() - 0.03).abs() < 1e-15, "{d:?}");
        // `reverse` is still refused.
        let s = REAL.replace("<setmkbound mk=\"0\" />", "<setmkbound mk=\"0\" /><drawfilestl file=\"m.stl\" reverse=\"true\" />");
        assert!(load_str(&s).unwrap().blockers(Stage::Gencase).next().is_some_and(|u| u.feature.contains("reverse")));
    }

    proptest::proptest! {
        #[test]
        fn truncated_and_mangled_cases_never_panic(cut in 0usize..6000, pos in 0usize..6000, byte in 0u8..128) {
            let mut c = cut.min(REAL.len());
            while !REAL.is_char_boundary(c) { c -= 1; }
            if let Ok(case) = load_str(&REAL[..c]) {
                let _ = crate::gencase::generate(&case);
            }
            let mut b = REAL.as_bytes().to_vec();
            let p = pos.min(b.len() - 1);
            b[p] = byte;
            if let Ok(s) = String::from_utf8(b) {
                if let Ok(case) = load_str(&s) {
                    let _ = crate::gencase::generate(&case);
                }
            }
        }
    }
}
