//! `<geometry><commands>`: the GenCase drawing program, read into typed commands.
//!
//! GenCase runs commands in order and variables change as it goes (`newvar`, `setvar`,
//! `runlist` of a list that uses them), so this reader walks the program in execution order,
//! evaluating every expression with the variables of that moment, and expands `runlist`
//! inline. The result is a flat list of plain-valued commands that gencase replays.

use std::path::PathBuf;

use glam::DVec3;

use super::error::{CaseError, Loc, Stage};
use super::expr::ExprValue;
use super::reader::Ctx;
use super::xml::Element;

/// Which kind of particle the following shapes create.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MkSel {
    Fluid(u16),
    Bound(u16),
    Void,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DrawMode {
    /// Surface and interior.
    Full,
    /// Interior only.
    Solid,
    /// Faces only.
    Face,
    /// Edges only.
    Wire,
}

/// Faces of a box, as `<boxfill>` tokens.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BoxFill {
    pub solid: bool,
    pub bottom: bool,
    pub top: bool,
    pub left: bool,
    pub right: bool,
    pub front: bool,
    pub back: bool,
}

impl BoxFill {
    pub fn any_face(&self) -> bool {
        self.bottom || self.top || self.left || self.right || self.front || self.back
    }
}

/// A class of cells, optionally one mk of it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellClass {
    Void,
    Fluid(Option<u16>),
    Bound(Option<u16>),
}

/// Which cells a flood fill may replace (`<modefill>` tokens).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FillModes {
    pub void: bool,
    pub fluid: bool,
    pub bound: bool,
    /// `mkfluid`/`mkbound` of the fill command: the fluid (bound) cells it may enter are only
    /// those of that mk (GenCase_CaseTemplate.xml pairs `mkbound="0"` with `modefill bound`).
    pub only_fluid: Option<u16>,
    pub only_bound: Option<u16>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Transform {
    Move(DVec3),
    Scale(DVec3),
    /// Rotation by `ang` degrees about `axis` through the origin.
    Rotate { ang: f64, axis: DVec3 },
    /// Rotation by `ang` degrees about the line through `p1` and `p2`.
    RotateLine { ang: f64, p1: DVec3, p2: DVec3 },
    Reset,
    Save,
    Load,
}

/// Transforms attached to a file shape (`drawmove`, `drawrotate`, `drawscale`), applied to
/// the file's vertices in the order given, before the current matrix.
#[derive(Debug, Clone, PartialEq)]
pub enum FileTransform {
    Move(DVec3),
    /// Rotations about x, then y, then z, in degrees.
    Rotate(DVec3),
    Scale(DVec3),
}

#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Box { fill: BoxFill, min: DVec3, size: DVec3, layers: Vec<f64> },
    Points(Vec<DVec3>),
    /// A polyline through the points.
    Lines(Vec<DVec3>),
    /// Planar or non-planar triangles (drawtriangle, strips, fans, drawtriangles/drawfigure).
    Triangles(Vec<[DVec3; 3]>),
    /// One polygon (drawquadri, drawpolygon): drawn as the fan of its first point, exported
    /// by `shapeout` as one polygon (23_INLHopperFlow's quadri counts as one shape).
    Polygon(Vec<DVec3>),
    /// A closed solid given by its faces (prism, pyramid), drawn per draw mode. Face `i`
    /// (from 1) is left out when bit `i` of `mask` is set.
    Solid { faces: Vec<Vec<DVec3>>, mask: u32, kind: SolidKind },
    /// Profile points (in an x-z plane) extruded along y between the y of the points.
    Beach { pts: Vec<DVec3>, mask: u32 },
    Extrude { pts: Vec<DVec3>, dir: DVec3, closed: bool, layers: Vec<f64> },
    Cylinder { p1: DVec3, p2: DVec3, radius: f64, mask: u32, layers: Vec<f64> },
    Sphere { centre: DVec3, radius: f64, layers: Vec<f64> },
    /// A triangle mesh from a file (`drawfilestl`, `drawfilevtk`). `autofill` fills the
    /// closed mesh; `advanced` selects points by their signed distance to the mesh, within
    /// `depth` (`<depth depthmin depthmax>`, metres, inside positive).
    FileMesh { path: PathBuf, format: MeshFormat, transforms: Vec<FileTransform>, autofill: bool, advanced: bool, depth: MeshDepth },
}

/// `<depth depthmin="..." depthmax="...">` of an advanced mesh (metres; unset when absent).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MeshDepth {
    pub min: Option<f64>,
    pub max: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    Stl,
    /// Legacy VTK POLYDATA (ASCII or binary).
    Vtk,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolidKind {
    Prism,
    Pyramid,
}

#[derive(Debug, Clone, PartialEq)]
pub enum CmdKind {
    SetMk(MkSel),
    /// `setmknextbound` / `setmknextfluid next="true"`: select the next mk of that kind.
    MkNext { bound: bool },
    /// `resetdraw`: back to the initial drawing state (matrix, draw mode, active drawing).
    ResetDraw,
    /// `setfrdrawmode auto=..`: GenCase's free drawing mode, which places particles off the
    /// lattice. Shapes drawn while it is on are refused.
    SetFreeDraw(bool),
    SetDrawMode(DrawMode),
    /// `<setactive drawpoints=.. drawshapes=..>`: whether shapes create particles, and
    /// whether they are recorded for `shapeout`.
    SetActive { drawpoints: Option<bool>, drawshapes: Option<bool> },
    Transform(Transform),
    Draw(Shape),
    /// Flood fill from `seed` through cells of the classes in `modes`, within `bounds`
    /// (fillbox) or the whole domain (fillpoint), with the current mk.
    Fill { seed: DVec3, modes: FillModes, bounds: Option<(DVec3, DVec3)> },
    /// Re-assigns every particle of the given selection (or all) to the current mk, inside
    /// an optional box.
    Redraw { only: Option<MkSel>, bounds: Option<(DVec3, DVec3)> },
    /// Cells of class `target` touching a cell of class `border` take the current mk,
    /// `times` times over (each pass grows the new layer). `bounds` (`redrawnearbox`): only
    /// target cells in that box (see `gencase::fill::near_box_range`) change.
    RedrawNear { target: CellClass, border: CellClass, times: u32, bounds: Option<(DVec3, DVec3)> },
    /// `setboxlimitmode`: whether a fill box includes its upper bounds (`full`) or not.
    SetBoxLimitFull(bool),
    /// `<setshapemode>actual | dp | bound</setshapemode>`: the tokens, unparsed (see
    /// `gencase::shapes::ShapeMode`).
    SetShapeMode(String),
    /// `<shapeout file=".." reset="..">`: writes the shapes recorded since the last reset;
    /// `reset` (default true) clears the record afterwards.
    ShapeOut { file: String, reset: bool },
    /// `<setnormalinvert invert="..">`: shapes drawn from here on are recorded with their
    /// vertex order reversed, so their normals (and the mDBC normals taken from them) point
    /// the other way.
    SetNormalInvert(bool),
    /// `setdpctes`, `dpctessave`, `dpctesload`: the drawing constants rsph reads (see
    /// [`DpCtes`]).
    DpCtes(DpCtes),
    Print(String),
}

/// The drawing constants of `setdpctes` that rsph follows: the sides of the polygons a
/// `shapeout` approximates spheres and cylinders with. They change no particle (GenCase v5.4,
/// probe `setdpctes`: a sphere and a cylinder in modes full and solid at dp 0.05 give the
/// same 10,804 particles with 4, 5, 24 or 32 sides). `Save`/`Load` keep and restore one copy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DpCtes {
    Set { sphere_sides: Option<usize>, cylinder_sides: Option<usize> },
    Save,
    Load,
}

#[derive(Debug, Clone)]
pub struct Cmd {
    pub kind: CmdKind,
    pub at: Loc,
}

/// The geometry definition: lattice and the command program.
#[derive(Debug, Clone)]
pub struct Geometry {
    pub dp: f64,
    /// `None` when the file gives no `<pointref>`: the lattice is then anchored at pointmin.
    pub pointref: Option<DVec3>,
    pub pointmin: DVec3,
    pub pointmax: DVec3,
    pub data2d: bool,
    pub commands: Vec<Cmd>,
}

/// Commands whose only effect is on debug output or on features outside particle
/// generation; they are accepted and noted, not refused.
const NO_PARTICLE_EFFECT: &[&str] = &["cellsout", "pointsmkout", "debugout"];

/// Limit on nested `runlist` calls, so a list that runs itself fails cleanly.
const MAX_LIST_DEPTH: usize = 32;
/// Commands (and list runs) that `runlist ... times` may expand to: far above any real case
/// (a few thousand), far below what fills memory or never ends (`times="1e12"`, or lists
/// nested with times 100, 1000, 1000).
const MAX_EXPANDED: u64 = 1_000_000;

pub struct CommandReader<'a> {
    pub cx: &'a mut Ctx,
    pub case_dir: PathBuf,
    pub lists: Vec<&'a Element>,
    pub out: Vec<Cmd>,
    depth: usize,
    /// Commands and list runs so far, against [`MAX_EXPANDED`].
    expanded: u64,
}

impl<'a> CommandReader<'a> {
    pub fn new(cx: &'a mut Ctx, case_dir: PathBuf, commands: Option<&'a Element>) -> Self {
        let lists = commands.map(|c| c.children_named("list").collect()).unwrap_or_default();
        CommandReader { cx, case_dir, lists, out: Vec::new(), depth: 0, expanded: 0 }
    }

    fn push(&mut self, el: &Element, kind: CmdKind) {
        self.out.push(Cmd { kind, at: self.cx.loc(el) });
    }

    /// Runs the commands of one list element (mainlist, list, predefinition).
    pub fn run(&mut self, list: &Element) -> Result<(), CaseError> {
        for c in list.elements() {
            self.count(c)?;
            self.command(c)?;
        }
        Ok(())
    }

    fn count(&mut self, c: &Element) -> Result<(), CaseError> {
        self.expanded += 1;
        if self.expanded > MAX_EXPANDED {
            return Err(self.cx.err(c, format!("the command lists expand to more than {MAX_EXPANDED} commands (runlist times?)")));
        }
        Ok(())
    }

    fn command(&mut self, c: &Element) -> Result<(), CaseError> {
        let name = c.name.to_ascii_lowercase();
        let cx = &mut *self.cx;
        match name.as_str() {
            "setmkfluid" => {
                let mk = mk_attr(cx, c, "mk")?;
                self.push(c, CmdKind::SetMk(MkSel::Fluid(mk)));
            }
            "setmkbound" => {
                let mk = mk_attr(cx, c, "mk")?;
                self.push(c, CmdKind::SetMk(MkSel::Bound(mk)));
            }
            "setmkvoid" => self.push(c, CmdKind::SetMk(MkSel::Void)),
            "setmknextbound" | "setmknextfluid" => {
                if cx.bool_attr(c, "next")?.unwrap_or(true) {
                    self.push(c, CmdKind::MkNext { bound: name == "setmknextbound" });
                }
            }
            "resetdraw" => self.push(c, CmdKind::ResetDraw),
            "setfrdrawmode" => {
                let on = cx.bool_attr(c, "auto")?.unwrap_or(false);
                self.push(c, CmdKind::SetFreeDraw(on));
            }
            "setdrawmode" => {
                let mode = match c.attr("mode").unwrap_or("").trim().to_ascii_lowercase().as_str() {
                    "full" => DrawMode::Full,
                    "solid" => DrawMode::Solid,
                    "face" => DrawMode::Face,
                    "wire" => DrawMode::Wire,
                    m => return Err(cx.err(c, format!("setdrawmode mode=\"{m}\": use full, solid, face or wire"))),
                };
                self.push(c, CmdKind::SetDrawMode(mode));
            }
            "setactive" => {
                let drawpoints = cx.bool_attr(c, "drawpoints")?;
                let drawshapes = cx.bool_attr(c, "drawshapes")?;
                self.push(c, CmdKind::SetActive { drawpoints, drawshapes });
            }
            "setshapemode" => {
                let t = c.text_trim().to_string();
                self.push(c, CmdKind::SetShapeMode(t));
            }
            "setnormalinvert" => {
                let invert = cx.bool_attr(c, "invert")?.unwrap_or(false);
                self.push(c, CmdKind::SetNormalInvert(invert));
            }
            "move" => {
                let v = cx.vec3(c)?;
                self.push(c, CmdKind::Transform(Transform::Move(v)));
            }
            "scale" => {
                let v = cx.vec3(c)?;
                self.push(c, CmdKind::Transform(Transform::Scale(v)));
            }
            "rotate" => {
                let ang = cx.req_num(c, "ang")?;
                let axis = cx.vec3(c)?;
                if axis.length_squared() == 0.0 {
                    return Err(cx.err(c, "rotate needs a non-zero axis x y z"));
                }
                self.push(c, CmdKind::Transform(Transform::Rotate { ang, axis }));
            }
            "rotateline" => {
                let ang = cx.req_num(c, "ang")?;
                let p = points(cx, c)?;
                if p.len() != 2 || p[0] == p[1] {
                    return Err(cx.err(c, "rotateline needs two distinct <point>s"));
                }
                self.push(c, CmdKind::Transform(Transform::RotateLine { ang, p1: p[0], p2: p[1] }));
            }
            "matrixreset" => self.push(c, CmdKind::Transform(Transform::Reset)),
            "matrixsave" => self.push(c, CmdKind::Transform(Transform::Save)),
            "matrixload" => self.push(c, CmdKind::Transform(Transform::Load)),
            "drawbox" => {
                let shape = read_box(cx, c)?;
                self.push(c, CmdKind::Draw(shape));
            }
            "drawpoint" => {
                let p = cx.vec3(c)?;
                self.push(c, CmdKind::Draw(Shape::Points(vec![p])));
            }
            "drawpoints" => {
                let p = points(cx, c)?;
                self.push(c, CmdKind::Draw(Shape::Points(p)));
            }
            "drawline" | "drawlines" => {
                let p = points(cx, c)?;
                if p.len() < 2 {
                    return Err(cx.err(c, format!("<{name}> needs at least two <point>s")));
                }
                self.push(c, CmdKind::Draw(Shape::Lines(p)));
            }
            "drawtriangle" | "drawquadri" | "drawtrianglesstrip" | "drawtrianglesfan" | "drawpolygon" => {
                let p = points(cx, c)?;
                let need = match name.as_str() {
                    "drawtriangle" => 3,
                    "drawquadri" => 4,
                    _ => 3,
                };
                if p.len() < need || (name == "drawtriangle" && p.len() != 3) || (name == "drawquadri" && p.len() != 4) {
                    return Err(cx.err(c, format!("<{name}> has {} points", p.len())));
                }
                if name == "drawquadri" || name == "drawpolygon" {
                    self.push(c, CmdKind::Draw(Shape::Polygon(p)));
                    return Ok(());
                }
                let tris = match name.as_str() {
                    "drawtrianglesstrip" => (2..p.len()).map(|i| [p[i - 2], p[i - 1], p[i]]).collect(),
                    // Fans fan out from the first point.
                    _ => (2..p.len()).map(|i| [p[0], p[i - 1], p[i]]).collect(),
                };
                self.push(c, CmdKind::Draw(Shape::Triangles(tris)));
            }
            "drawtriangles" | "drawfigure" => {
                let tris = read_figure(cx, c)?;
                self.push(c, CmdKind::Draw(Shape::Triangles(tris)));
            }
            "drawprism" => {
                let p = points(cx, c)?;
                if p.len() < 6 || p.len() % 2 != 0 {
                    return Err(cx.err(c, format!("<drawprism> needs an even number (>= 6) of points, has {}", p.len())));
                }
                let mask = mask_attr(cx, c)?;
                let (bot, top) = p.split_at(p.len() / 2);
                self.push(c, CmdKind::Draw(Shape::Solid { faces: prism_faces(bot, top), mask, kind: SolidKind::Prism }));
            }
            "drawpyramid" => {
                let p = points(cx, c)?;
                if p.len() < 4 {
                    return Err(cx.err(c, format!("<drawpyramid> needs an apex and >= 3 base points, has {}", p.len())));
                }
                let mask = mask_attr(cx, c)?;
                self.push(c, CmdKind::Draw(Shape::Solid { faces: pyramid_faces(p[0], &p[1..]), mask, kind: SolidKind::Pyramid }));
            }
            "drawbeach" => {
                let pts = points(cx, c)?;
                if pts.len() < 2 {
                    return Err(cx.err(c, "<drawbeach> needs at least two <point>s"));
                }
                let mask = mask_attr(cx, c)?;
                self.push(c, CmdKind::Draw(Shape::Beach { pts, mask }));
            }
            "drawextrude" => {
                let pts = points(cx, c)?;
                let dir = cx.req_child_vec3(c, "extrude")?;
                let closed = cx.bool_attr(c, "closed")?.unwrap_or(false);
                let layers = layers(cx, c)?;
                self.push(c, CmdKind::Draw(Shape::Extrude { pts, dir, closed, layers }));
            }
            "drawcylinder" => {
                let p = points(cx, c)?;
                if p.len() != 2 {
                    return Err(cx.err(c, "<drawcylinder> needs two <point>s (the axis ends)"));
                }
                let radius = cx.req_num(c, "radius")?;
                let mask = mask_attr(cx, c)?;
                let layers = layers(cx, c)?;
                self.push(c, CmdKind::Draw(Shape::Cylinder { p1: p[0], p2: p[1], radius, mask, layers }));
            }
            "drawsphere" => {
                let centre = cx.req_child_vec3(c, "point")?;
                let radius = cx.req_num(c, "radius")?;
                let layers = layers(cx, c)?;
                self.push(c, CmdKind::Draw(Shape::Sphere { centre, radius, layers }));
            }
            "drawfilestl" | "drawfilevtk" => {
                let shape = self.read_file_shape(c)?;
                self.push(c, CmdKind::Draw(shape));
            }
            "fillbox" | "fillpoint" | "fillvoidpoint" => {
                let seed = cx.vec3(c)?;
                let modes = if name == "fillvoidpoint" {
                    FillModes { void: true, ..Default::default() }
                } else {
                    let (m, border) = fill_modes(cx, c)?;
                    if border {
                        cx.unsupported(c, "modefill border", Stage::Gencase);
                    }
                    m
                };
                let bounds = if name == "fillbox" { Some(box_bounds(cx, c)?) } else { None };
                let modes = FillModes {
                    only_fluid: if c.has_attr("mkfluid") { Some(mk_attr(cx, c, "mkfluid")?) } else { None },
                    only_bound: if c.has_attr("mkbound") { Some(mk_attr(cx, c, "mkbound")?) } else { None },
                    ..modes
                };
                self.push(c, CmdKind::Fill { seed, modes, bounds });
            }
            "redraw" | "redrawbox" => {
                let only = match (c.attr("mkfluid"), c.attr("mkbound")) {
                    (Some(_), _) => Some(MkSel::Fluid(mk_attr(cx, c, "mkfluid")?)),
                    (None, Some(_)) => Some(MkSel::Bound(mk_attr(cx, c, "mkbound")?)),
                    _ => None,
                };
                let bounds = if name == "redrawbox" { Some(box_bounds(cx, c)?) } else { None };
                if bounds.is_some() && only.is_none() {
                    // A probe (bound box, then a void-and-bound redrawbox with a fluid mk)
                    // redrew its void cells and kept its bound ones: not understood.
                    cx.unsupported(c, "<redrawbox> without mkfluid or mkbound", Stage::Gencase);
                }
                self.push(c, CmdKind::Redraw { only, bounds });
            }
            "redrawnear" | "redrawnearbox" => {
                let class = |tp: &str, mk: &str| -> Result<CellClass, CaseError> {
                    let m = cx.num(c, mk)?.map(|v| v as u16);
                    match c.attr(tp).unwrap_or("").trim().to_ascii_lowercase().as_str() {
                        "void" => Ok(CellClass::Void),
                        "fluid" => Ok(CellClass::Fluid(m)),
                        "bound" => Ok(CellClass::Bound(m)),
                        t => Err(cx.err(c, format!("redrawnear {tp}=\"{t}\": use void, fluid or bound"))),
                    }
                };
                let target = class("targettp", "targetmk")?;
                let border = class("bordertp", "bordermk")?;
                let times = cx.num_or(c, "times", 1.0)?.max(0.0) as u32;
                if let Some(d) = c.child("dirfilter") {
                    cx.unsupported(d, format!("<{}><dirfilter>", c.name), Stage::Gencase);
                }
                let bounds = if name == "redrawnearbox" { Some(box_bounds(cx, c)?) } else { None };
                self.push(c, CmdKind::RedrawNear { target, border, times, bounds });
            }
            "setboxlimitmode" => {
                let full = match c.attr("mode").unwrap_or("").trim().to_ascii_lowercase().as_str() {
                    "full" => true,
                    "inner" => false,
                    m => return Err(cx.err(c, format!("setboxlimitmode mode=\"{m}\": use inner or full"))),
                };
                self.push(c, CmdKind::SetBoxLimitFull(full));
            }
            "shapeout" => {
                let file = cx.text_attr(c, "file")?.unwrap_or_default();
                // GenCase clears the record after every shapeout unless told not to
                // (01_Dambreak3D: "Building" holds none of "Box"'s faces).
                let reset = cx.bool_attr(c, "reset")?.unwrap_or(true);
                for a in ["format", "savenormal"] {
                    if c.has_attr(a) {
                        cx.warn(c, format!("<shapeout {a}=..> is not read: rsph writes legacy VTK without normals"));
                    }
                }
                self.push(c, CmdKind::ShapeOut { file, reset });
            }
            "setdpctes" => {
                let set = dp_ctes(cx, c)?;
                self.push(c, CmdKind::DpCtes(set));
            }
            "dpctessave" => self.push(c, CmdKind::DpCtes(DpCtes::Save)),
            "dpctesload" => self.push(c, CmdKind::DpCtes(DpCtes::Load)),
            "printf" => {
                let t = cx.text_attr(c, "text")?.unwrap_or_default();
                self.push(c, CmdKind::Print(t));
            }
            "abort" => {
                let cond = match c.attr("if") {
                    Some(e) => super::expr::eval_bool(e, &cx.vars).map_err(|x| cx.err(c, format!("abort if=\"{e}\": {x}")))?,
                    None => true,
                };
                if cond {
                    let t = cx.text_attr(c, "text")?.unwrap_or_else(|| "abort".into());
                    return Err(cx.err(c, format!("the case aborts: {t}")));
                }
            }
            "newvar" | "newvarcte" | "setvar" => self.vars(c, false)?,
            "newvarstr" | "newvarstrcte" | "setvarstr" => self.vars(c, true)?,
            "delvar" => {
                for v in c.attr("vars").unwrap_or("").split(',').map(str::trim).filter(|s| !s.is_empty()) {
                    self.cx.vars.remove(v);
                }
            }
            // Exported variables become visible to the solver's xml; nothing to do here.
            "exportvar" => {}
            "runlist" => {
                let lname = c.attr("name").unwrap_or("").to_string();
                let times = cx.num_or(c, "times", 1.0)?;
                let list = self
                    .lists
                    .iter()
                    .copied()
                    .find(|l| l.attr("name") == Some(lname.as_str()))
                    .ok_or_else(|| self.cx.err(c, format!("runlist: no <list name=\"{lname}\">")))?;
                if self.depth >= MAX_LIST_DEPTH {
                    return Err(self.cx.err(c, format!("runlist nested deeper than {MAX_LIST_DEPTH} (a list that runs itself?)")));
                }
                self.depth += 1;
                for _ in 0..(times.max(0.0) as usize) {
                    self.count(c)?;
                    self.run(list)?;
                }
                self.depth -= 1;
            }
            n if NO_PARTICLE_EFFECT.contains(&n) => {
                cx.warn(c, format!("<{}> has no effect on particles; rsph does not write its output", c.name));
            }
            // GenCase v5.4's grid heights were probed (issue: bathymetry) and not read: over
            // points 1 m apart on the plane z = x + 0.1y a grid of dp 0.5 gives 0.4879 at
            // (0.5, 0.5), not the plane's 0.55, and 0 at (0.5, 0), the value of one point;
            // heights are floats; a grid with neither <expands> nor <periodicx/y> crashes it.
            "drawbathymetry" => cx.unsupported(c, "command <drawbathymetry> (rsph does not reproduce how GenCase interpolates its grid's heights from the xyz points)", Stage::Gencase),
            _ => cx.unsupported(c, format!("command <{}>", c.name), Stage::Gencase),
        }
        Ok(())
    }

    /// `newvar a="expr" b="expr"`: every attribute but `_rem` and `_print` defines a variable.
    /// GenCase v5.4 evaluates all the others, `_`-prefixed and `comment` ones too (a
    /// `comment="some text"` there stops it with "The variable 'sometext' does not exist"), so
    /// such a case is refused here as there, not read with the comment dropped.
    fn vars(&mut self, c: &Element, strings: bool) -> Result<(), CaseError> {
        let konst = c.name.to_ascii_lowercase().ends_with("cte");
        let setting = c.name.to_ascii_lowercase().starts_with("set");
        for a in c.attrs.iter().filter(|a| a.name != "_rem" && a.name != "_print") {
            let value = if strings {
                ExprValue::Str(self.cx.text_attr(c, &a.name)?.unwrap_or_default())
            } else {
                let raw = a.value.trim();
                let raw = raw.strip_prefix('#').unwrap_or(raw);
                super::expr::eval(raw, &self.cx.vars)
                    .map_err(|e| self.cx.err(c, format!("variable {}=\"{}\": {e}", a.name, a.value)))?
            };
            let r = if konst {
                self.cx.vars.set_const(&a.name, value)
            } else if setting {
                self.cx.vars.set(&a.name, value)
            } else {
                self.cx.vars.set(&a.name, value)
            };
            r.map_err(|e| self.cx.err(c, format!("variable {}: {e}", a.name)))?;
        }
        Ok(())
    }

    fn read_file_shape(&mut self, c: &Element) -> Result<Shape, CaseError> {
        let cx = &mut *self.cx;
        let file = cx.text_attr(c, "file")?.ok_or_else(|| cx.err(c, format!("<{}> needs file=\"...\"", c.name)))?;
        let format = if c.name.eq_ignore_ascii_case("drawfilevtk") { MeshFormat::Vtk } else { MeshFormat::Stl };
        let path = self.case_dir.join(&file);
        let autofill = cx.bool_attr(c, "autofill")?.unwrap_or(false);
        let advanced = cx.bool_attr(c, "advanced")?.unwrap_or(false);
        if cx.bool_attr(c, "reverse")?.unwrap_or(false) {
            cx.unsupported(c, format!("{} reverse=\"true\"", c.name), Stage::Gencase);
        }
        let mut depth = MeshDepth::default();
        let mut transforms = Vec::new();
        for t in c.elements() {
            match t.name.to_ascii_lowercase().as_str() {
                "depth" => {
                    depth = MeshDepth { min: cx.num(t, "depthmin")?, max: cx.num(t, "depthmax")? };
                    if !advanced {
                        cx.unsupported(t, format!("<depth> in <{}> without advanced=\"true\"", c.name), Stage::Gencase);
                    }
                }
                "drawmove" => transforms.push(FileTransform::Move(cx.vec3(t)?)),
                "drawscale" => transforms.push(FileTransform::Scale(cx.vec3(t)?)),
                "drawrotate" => transforms.push(FileTransform::Rotate(DVec3::new(
                    cx.num_or(t, "angx", 0.0)?,
                    cx.num_or(t, "angy", 0.0)?,
                    cx.num_or(t, "angz", 0.0)?,
                ))),
                other => cx.unsupported(t, format!("<{other}> in <{}>", c.name), Stage::Gencase),
            }
        }
        Ok(Shape::FileMesh { path, format, transforms, autofill, advanced, depth })
    }
}

/// `<setdpctes ...>`. The sides of spheres and cylinders are read; `cterevolutionnumsides`
/// only shapes `drawrevolution`, which rsph refuses, so it is accepted and has no effect; the
/// constants that tune how shapes are drawn on the lattice (`cteline`, `ctesphere`, ...) are
/// refused by name, as are sides that are not a multiple of 4 (see below).
fn dp_ctes(cx: &mut Ctx, c: &Element) -> Result<DpCtes, CaseError> {
    let mut sides = |name: &str| -> Result<Option<usize>, CaseError> {
        let Some(v) = cx.num(c, name)? else { return Ok(None) };
        // GenCase starts its rings a quarter turn from rsph's (a 4-sided sphere's first
        // vertex is at -y, rsph's at +x): the same vertices only when the sides are a
        // multiple of 4.
        if !(4.0..=100_000.0).contains(&v) || v.fract() != 0.0 || v % 4.0 != 0.0 {
            cx.unsupported(c, format!("<setdpctes {name}=\"{v}\"> (rsph reads a whole multiple of 4 sides: GenCase's rings start a quarter turn from rsph's)"), Stage::Gencase);
            return Ok(None);
        }
        Ok(Some(v as usize))
    };
    let set = DpCtes::Set { sphere_sides: sides("ctespherenumsides")?, cylinder_sides: sides("ctecylindernumsides")? };
    for a in c.attrs.iter().map(|a| a.name.as_str()) {
        match a {
            "ctespherenumsides" | "ctecylindernumsides" | "cterevolutionnumsides" | "comment" | "_rem" => {}
            other => cx.unsupported(c, format!("<setdpctes {other}=..> (a constant of GenCase's drawing on the lattice)"), Stage::Gencase),
        }
    }
    Ok(set)
}

fn mk_attr(cx: &Ctx, c: &Element, name: &str) -> Result<u16, CaseError> {
    let v = cx.req_num(c, name)?;
    if !(0.0..=65535.0).contains(&v) || v.fract() != 0.0 {
        return Err(cx.err(c, format!("{name}=\"{v}\" must be a whole number in 0..65535")));
    }
    Ok(v as u16)
}

/// `mask="1 | 2 | 6"` → bit set of the numbered faces.
fn mask_attr(cx: &Ctx, c: &Element) -> Result<u32, CaseError> {
    let mut m = 0u32;
    for tok in c.attr("mask").unwrap_or("").split('|').map(str::trim).filter(|s| !s.is_empty()) {
        let v: u32 = tok.parse().map_err(|_| cx.err(c, format!("mask token \"{tok}\" is not a number")))?;
        if v > 31 {
            return Err(cx.err(c, format!("mask face {v} is out of range")));
        }
        if v > 0 {
            m |= 1 << v;
        }
    }
    Ok(m)
}

pub fn points(cx: &Ctx, c: &Element) -> Result<Vec<DVec3>, CaseError> {
    c.children_named("point").map(|p| cx.vec3(p)).collect()
}

/// `<layers vdp="0,-1*,3">`: offsets in units of dp. `a*` starts a range that runs to the
/// next value in steps of 1 (GenCase's template); `vdp=""` means no layers.
fn layers(cx: &Ctx, c: &Element) -> Result<Vec<f64>, CaseError> {
    let Some(l) = c.child("layers") else { return Ok(Vec::new()) };
    let raw = l.attr("vdp").unwrap_or("");
    let mut vals: Vec<(f64, bool)> = Vec::new();
    for tok in raw.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let (t, star) = match tok.strip_suffix('*') {
            Some(t) => (t, true),
            None => (tok, false),
        };
        vals.push((cx.parse_num(l, "vdp", t)?, star));
    }
    let mut out = Vec::new();
    for (i, &(v, star)) in vals.iter().enumerate() {
        out.push(v);
        if star {
            if let Some(&(next, _)) = vals.get(i + 1) {
                let step = if next > v { 1.0 } else { -1.0 };
                let mut x = v + step;
                while (next - x) * step > 1e-9 && out.len() < 10_000 {
                    out.push(x);
                    x += step;
                }
            }
        }
    }
    Ok(out)
}

fn read_box(cx: &Ctx, c: &Element) -> Result<Shape, CaseError> {
    let mut fill = BoxFill::default();
    let text = c.child("boxfill").map(|b| b.text_trim().to_string()).unwrap_or_else(|| "solid".into());
    // Tokens joined by `|` add faces; `^` removes the faces that follow it (`all^top`).
    for tok in text.split('|').map(|t| t.trim().to_ascii_lowercase()).filter(|t| !t.is_empty()) {
        for (k, part) in tok.split('^').map(str::trim).enumerate() {
            let on = k == 0;
            let faces: &mut [&mut bool] = &mut match part {
                "solid" => vec![&mut fill.solid],
                "all" => vec![&mut fill.bottom, &mut fill.top, &mut fill.left, &mut fill.right, &mut fill.front, &mut fill.back],
                "bottom" => vec![&mut fill.bottom],
                "top" => vec![&mut fill.top],
                "left" => vec![&mut fill.left],
                "right" => vec![&mut fill.right],
                "front" => vec![&mut fill.front],
                "back" => vec![&mut fill.back],
                t => return Err(cx.err(c, format!("boxfill token \"{t}\": use solid, all, bottom, top, left, right, front, back, joined by | and ^"))),
            };
            for f in faces.iter_mut() {
                **f = on;
            }
        }
    }
    let (min, max) = box_bounds(cx, c)?;
    Ok(Shape::Box { fill, min, size: max - min, layers: layers(cx, c)? })
}

/// `<point>` plus `<size>` or `<endpoint>`.
fn box_bounds(cx: &Ctx, c: &Element) -> Result<(DVec3, DVec3), CaseError> {
    let p = cx.req_child_vec3(c, "point")?;
    let q = match (cx.child_vec3(c, "size")?, cx.child_vec3(c, "endpoint")?) {
        (Some(s), _) => p + s,
        (None, Some(e)) => e,
        (None, None) => return Err(cx.err(c, format!("<{}> needs <size> or <endpoint>", c.name))),
    };
    Ok((p.min(q), p.max(q)))
}

/// The modes, and whether `border` was asked for (refused by the caller: its meaning is not known).
fn fill_modes(cx: &Ctx, c: &Element) -> Result<(FillModes, bool), CaseError> {
    let mut m = FillModes::default();
    let mut border = false;
    let text = c.child("modefill").map(|b| b.text_trim().to_string()).unwrap_or_else(|| "void".into());
    for tok in text.split('|').map(|t| t.trim().to_ascii_lowercase()).filter(|t| !t.is_empty()) {
        match tok.as_str() {
            "void" => m.void = true,
            "fluid" => m.fluid = true,
            "bound" => m.bound = true,
            "border" => border = true,
            t => return Err(cx.err(c, format!("modefill token \"{t}\": use void, fluid, bound or border"))),
        }
    }
    Ok((m, border))
}

fn read_figure(cx: &Ctx, c: &Element) -> Result<Vec<[DVec3; 3]>, CaseError> {
    let pts = match c.child("points") {
        Some(p) => points(cx, p)?,
        None => points(cx, c)?,
    };
    let mut tris = Vec::new();
    if let Some(t) = c.child("triangles") {
        for tr in t.children_named("triangle") {
            let mut idx = [0usize; 3];
            for (k, a) in ["x", "y", "z"].iter().enumerate() {
                let v = cx.req_num(tr, a)?;
                if v < 0.0 || v as usize >= pts.len() || v.fract() != 0.0 {
                    return Err(cx.err(tr, format!("triangle index {a}={v} is not a point index (0..{})", pts.len())));
                }
                idx[k] = v as usize;
            }
            tris.push([pts[idx[0]], pts[idx[1]], pts[idx[2]]]);
        }
    }
    Ok(tris)
}

/// Faces of a prism, numbered from 1: bottom, top, then the sides (side i joins base
/// points i and i+1).
pub fn prism_faces(bot: &[DVec3], top: &[DVec3]) -> Vec<Vec<DVec3>> {
    let n = bot.len();
    let mut f = vec![bot.to_vec(), top.to_vec()];
    for i in 0..n {
        let j = (i + 1) % n;
        f.push(vec![bot[i], bot[j], top[j], top[i]]);
    }
    f
}

/// Faces of a pyramid, numbered from 1: the base, then the sides.
pub fn pyramid_faces(apex: DVec3, base: &[DVec3]) -> Vec<Vec<DVec3>> {
    let n = base.len();
    let mut f = vec![base.to_vec()];
    for i in 0..n {
        f.push(vec![apex, base[i], base[(i + 1) % n]]);
    }
    f
}

/// Fan triangulation of a convex polygon.
pub fn fan(poly: &[DVec3]) -> impl Iterator<Item = [DVec3; 3]> + '_ {
    (2..poly.len()).map(move |i| [poly[0], poly[i - 1], poly[i]])
}
