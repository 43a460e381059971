//! `<setshapemode>` and `<shapeout>`: GenCase's export of the drawn shapes as surface VTK
//! files, `<CASE>_<NAME>_Dp.vtk` and `<CASE>_<NAME>_Actual.vtk`.
//!
//! Nothing here changes particles. The rules were read off the 62 `FileShapes>` lines of the
//! real GenCase v5.4 `.out` files of gencase-corpus (`FileShapes> NAME  shapes:N  points:M`,
//! N polygons or segments, M points) against their `_Def.xml`:
//! - `setshapemode` tokens (joined by `|`): `actual` (or `real`) and `dp` choose the files,
//!   `bound`, `fluid`, `void` (`all` = the three, `null` = none) which shapes are recorded,
//!   by the mk selection they are drawn with (01: the fluid box is not in `Box_Dp.vtk`; 09:
//!   `Water_Actual.vtk` holds only fluid and is reported `<---- EMPTY FILE NOT SAVED`). With
//!   no `setshapemode` GenCase writes `_Actual.vtk` of the bound shapes (46). Dp is logged
//!   and written before Actual.
//! - Shapes are recorded whatever `setactive drawpoints` says (23, 25, 30, 53 draw their
//!   export shapes without particles); `drawpoint(s)` are not recorded (34: 9 shapes from a
//!   box, a prism and two points). `shapeout` empties the record unless `reset="false"` (01:
//!   "Building" holds none of "Box"'s five faces).
//! - Points are merged within one shape only (07: the piston box and the beach prism share
//!   two corners, counted twice: 16 points), and only with one of the last 1000 points the
//!   shape created: 26's segment STL (8773 distinct vertices) gives 10911 points, 27's wheel
//!   (8980) 16014 and 28's rotor (19852) 24345, exactly what that window gives.
//! - Box: one quad per face (`solid` = the six; 04's 2D boxes of zero y size are 6 quads on
//!   4 points); a layer v is the box grown by v dp, one copy per layer. Prism: bottom and top
//!   fanned into triangles (26: a 4-sided prism with two sides masked is 6 shapes), sides
//!   quads (07, 12, 18, 34, 42); pyramid: base fanned, sides triangles (43). Beach: the prism
//!   of its profile (32, 36). Extrusion: one quad per segment, the closing one when closed,
//!   no end caps (40, 53; 23's open ones). `drawquadri`: one quad, strips and fans: their
//!   triangles (23). `drawline(s)`: one segment per pair of points (16).
//! - Cylinder: 24 sides; the tube is 24 quads, each cover a fan of 24 triangles around its
//!   centre, 72 shapes on 50 points (28, 36, 40, 51), 48 on 49 with one cover masked (15,
//!   28); one copy per layer, radius and ends grown by v dp (44). Sphere: 24 meridians by 24
//!   bands, triangles at the poles: 576 shapes on 554 points whatever the radius (14, 15, 28).
//!   In Dp a round shape is drawn from its snapped centre (axis ends) and its radius rounded
//!   to whole dp, vertices not snapped (51: radius 3.75 dp, 58 points; snapping the
//!   vertices would merge four).
//! - Mesh files keep their polygons (STL triangles; 31's and 46's VTK polygons).
//! - Dp: every vertex (round shapes aside, above) moved to its nearest lattice point (round
//!   half up, as box bounds), then merged as above, and a polygon whose points all became one is dropped: 16's ragdoll STLs
//!   at dp 0.04 give 119 points instead of 127, all 214 triangles kept (16 of them now
//!   segments); 44's impeller at dp 0.004 loses exactly its 40 triangles that collapse to a
//!   point (936 → 896 shapes). In 2D the y of the vertices is snapped like x and z, not
//!   flattened (18, 42: 2D boxes keep their 8 points).
//!
//! Not reproduced: 30_ChronoFlexibleObstacle's `hdp` and `tank` (2D, free drawing mode,
//! boxes with layers) have 6 shapes and 6 points more than these rules give; the geometry
//! behind them cannot be told from the counts.

use std::collections::HashMap;
use std::path::Path;

use glam::{DMat4, DVec3};

use super::lattice::Lattice;
use super::transform::{self, MatrixState};
use crate::case::commands::{BoxFill, MeshFormat, MkSel, Shape, SolidKind};
use crate::case::{CaseError, Loc};
use crate::io::vtk::{write_surface, VtkArray, VtkData};

/// Points a new vertex of a shape is compared with: the last 1000 the shape created.
pub const MERGE_WINDOW: usize = 1000;

/// Sides of the polygons GenCase approximates cylinders and spheres with, unless
/// `setdpctes` says otherwise.
pub const ROUND_SIDES: usize = 24;

/// Sides of the exported spheres (meridians and bands) and cylinders (`setdpctes
/// ctespherenumsides / ctecylindernumsides`; GenCase v5.4, probe `setdpctes`: 8 sides give a
/// sphere of 64 shapes and 58 points, 4 give 16 and 14, a cylinder of 5 sides 15 shapes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RoundSides {
    pub sphere: usize,
    pub cylinder: usize,
}

impl Default for RoundSides {
    fn default() -> Self {
        RoundSides { sphere: ROUND_SIDES, cylinder: ROUND_SIDES }
    }
}

/// What `setshapemode` asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShapeMode {
    pub actual: bool,
    pub dp: bool,
    pub bound: bool,
    pub fluid: bool,
    pub void: bool,
}

impl Default for ShapeMode {
    /// Without `setshapemode`: the actual bound shapes (46_AdvDrawFileTetrapod).
    fn default() -> Self {
        ShapeMode { actual: true, dp: false, bound: true, fluid: false, void: false }
    }
}

impl ShapeMode {
    pub fn parse(text: &str) -> Result<ShapeMode, String> {
        let mut m = ShapeMode { actual: false, dp: false, bound: false, fluid: false, void: false };
        for tok in text.split('|').map(|t| t.trim().to_ascii_lowercase()).filter(|t| !t.is_empty()) {
            match tok.as_str() {
                "actual" | "real" => m.actual = true,
                "dp" => m.dp = true,
                "bound" => m.bound = true,
                "fluid" => m.fluid = true,
                "void" => m.void = true,
                "all" => (m.bound, m.fluid, m.void) = (true, true, true),
                "null" => {}
                t => return Err(format!("setshapemode token \"{t}\": use actual (real), dp, bound, fluid, void, all or null")),
            }
        }
        Ok(m)
    }

    /// Whether a shape drawn with this selection is recorded.
    pub fn records(&self, sel: MkSel) -> bool {
        match sel {
            MkSel::Bound(_) => self.bound,
            MkSel::Fluid(_) => self.fluid,
            MkSel::Void => self.void,
        }
    }
}

/// One recorded shape: its polygons (3 or more points) and segments (2 points), in world
/// coordinates, with the selection it was drawn with.
#[derive(Debug, Clone, PartialEq)]
pub struct Outline {
    pub sel: MkSel,
    pub polys: Vec<Vec<DVec3>>,
    /// The Dp version when it is not the vertices snapped (cylinders, spheres).
    pub dp_polys: Option<Vec<Vec<DVec3>>>,
}

/// An indexed surface ready to write.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    pub points: Vec<DVec3>,
    /// Point indices of each cell (2 = a segment).
    pub cells: Vec<Vec<u32>>,
    /// The selection each cell was drawn with.
    pub sels: Vec<MkSel>,
}

/// One `shapeout` file: `name` is what follows `<CASE>_` (`Box_Dp.vtk`, `_Actual.vtk`).
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeFile {
    pub name: String,
    pub mesh: Mesh,
}

/// The state between shapeouts: the mode and the shapes recorded since the last reset.
#[derive(Debug, Clone, Default)]
pub struct ShapeRecord {
    pub mode: ShapeMode,
    /// `setnormalinvert`: GenCase v5.4 records every shape drawn meanwhile with its vertex
    /// order reversed (all ten kinds of shape of a probe case, boxes to triangles).
    pub invert: bool,
    pub sides: RoundSides,
    /// `dpctessave`'s copy, which `dpctesload` restores (probe `setdpctes`: 4 sides saved,
    /// 8 set, a sphere of 8, load, a sphere of 4).
    pub saved_sides: RoundSides,
    pub shapes: Vec<Outline>,
}

impl ShapeRecord {
    /// Records a shape drawn with `sel` if the mode asks for it.
    pub fn draw(&mut self, lat: &Lattice, mat: &MatrixState, sel: MkSel, shape: &Shape, at: &Loc) -> Result<(), CaseError> {
        if !self.mode.records(sel) {
            return Ok(());
        }
        let mut polys = outline_with(lat, mat, shape, self.sides).map_err(|e| CaseError::bad(at.clone(), e))?;
        let mut dp_polys = dp_outline(lat, mat, shape, self.sides);
        if self.invert {
            polys.iter_mut().chain(dp_polys.iter_mut().flatten()).for_each(|v| v.reverse());
        }
        if !polys.is_empty() {
            self.shapes.push(Outline { sel, polys, dp_polys });
        }
        Ok(())
    }

    /// The files of a `shapeout file=".."` (Dp first, as GenCase writes them), each with its
    /// log line; empty selections give the log line and no file. Clears the record if `reset`.
    pub fn shapeout(&mut self, lat: &Lattice, file: &str, reset: bool) -> (Vec<ShapeFile>, Vec<String>) {
        let (mut files, mut log) = (Vec::new(), Vec::new());
        for (on, snap, suffix) in [(self.mode.dp, Some(lat), "Dp"), (self.mode.actual, None, "Actual")] {
            if !on {
                continue;
            }
            let name = format!("{file}_{suffix}.vtk");
            let mesh = mesh(&self.shapes, snap);
            if mesh.cells.is_empty() {
                log.push(format!("FileShapes> {name} <---- EMPTY FILE NOT SAVED"));
                continue;
            }
            log.push(format!("FileShapes> {name}  shapes:{}  points:{}", thousands(mesh.cells.len()), thousands(mesh.points.len())));
            files.push(ShapeFile { name, mesh });
        }
        if reset {
            self.shapes.clear();
        }
        (files, log)
    }
}

/// `12345` → `12,345`, as GenCase prints counts.
pub fn thousands(n: usize) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// Merges the points of each shape (within the last [`MERGE_WINDOW`] it created) into one
/// indexed mesh; with `snap`, vertices are first moved to the nearest lattice point and
/// polygons that collapse to one point are dropped.
pub fn mesh(shapes: &[Outline], snap: Option<&Lattice>) -> Mesh {
    let mut m = Mesh::default();
    for s in shapes {
        // Key -> (index within the shape, global index) of the latest point with that key.
        let mut seen: HashMap<[u64; 3], (usize, u32)> = HashMap::new();
        let mut created = 0usize;
        let (polys, snap_each) = match (&s.dp_polys, snap) {
            (Some(d), Some(_)) => (d, None),
            _ => (&s.polys, snap),
        };
        for poly in polys {
            let mut cell = Vec::with_capacity(poly.len());
            for &v in poly {
                let (key, pos) = match snap_each {
                    Some(lat) => {
                        let k = [lat.snap(0, v.x), lat.snap(1, v.y), lat.snap(2, v.z)];
                        let pos = DVec3::new(lat.origin.x + k[0] * lat.dp, lat.origin.y + k[1] * lat.dp, lat.origin.z + k[2] * lat.dp);
                        (k.map(|x| (x as i64) as u64), pos)
                    }
                    // +0.0 for -0.0, so that the two zeros are one point.
                    None => ([v.x + 0.0, v.y + 0.0, v.z + 0.0].map(f64::to_bits), v),
                };
                let idx = match seen.get(&key) {
                    Some(&(local, global)) if created - local <= MERGE_WINDOW => global,
                    _ => {
                        let g = m.points.len() as u32;
                        m.points.push(pos);
                        seen.insert(key, (created, g));
                        created += 1;
                        g
                    }
                };
                cell.push(idx);
            }
            if snap.is_some() && cell.iter().all(|&i| i == cell[0]) {
                continue;
            }
            m.cells.push(cell);
            m.sels.push(s.sel);
        }
    }
    m
}

/// Writes a shape file as legacy VTK (segments as LINES, the rest as POLYGONS) with the
/// cell arrays `Mk` (the mkbound or mkfluid number of the shape) and `Type` (0 bound,
/// 1 fluid, 2 void).
pub fn write(path: &Path, m: &Mesh) -> anyhow::Result<()> {
    let pts: Vec<[f32; 3]> = m.points.iter().map(|p| [p.x as f32, p.y as f32, p.z as f32]).collect();
    let mut lines = Vec::new();
    let mut polys = Vec::new();
    let (mut mk_l, mut mk_p, mut tp_l, mut tp_p) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (c, s) in m.cells.iter().zip(&m.sels) {
        let (mk, tp) = match *s {
            MkSel::Bound(k) => (k, 0u8),
            MkSel::Fluid(k) => (k, 1),
            MkSel::Void => (0, 2),
        };
        if c.len() == 2 {
            lines.push([c[0], c[1]]);
            mk_l.push(mk);
            tp_l.push(tp);
        } else {
            polys.push(c.clone());
            mk_p.push(mk);
            tp_p.push(tp);
        }
    }
    mk_l.extend(mk_p);
    tp_l.extend(tp_p);
    let arrays = [VtkArray::new("Mk", VtkData::U16(mk_l)), VtkArray::new("Type", VtkData::U8(tp_l))];
    write_surface(path, &pts, &lines, &polys, &arrays)?;
    Ok(())
}

/// The Dp polygons of a round shape: GenCase draws it from its snapped centre (axis ends)
/// and its radius rounded to whole dp, as for the particles (`round`), and does not snap
/// the vertices (51_RZFlowCylinder3D: a cylinder of radius 3.75 dp keeps its 50 points in
/// `_Dp.vtk`, where snapping them would merge four).
fn dp_outline(lat: &Lattice, mat: &MatrixState, shape: &Shape, sides: RoundSides) -> Option<Vec<Vec<DVec3>>> {
    let dp = lat.dp;
    let snap = |w: DVec3| {
        let k = [lat.snap(0, w.x), lat.snap(1, w.y), lat.snap(2, w.z)];
        DVec3::new(lat.origin.x + k[0] * dp, lat.origin.y + k[1] * dp, lat.origin.z + k[2] * dp)
    };
    match shape {
        Shape::Cylinder { p1, p2, radius, mask, layers } => {
            let (a, b) = (snap(mat.point(*p1)), snap(mat.point(*p2)));
            let r = super::round::radius_units(lat, mat, *radius, *p2 - *p1) * dp;
            let u = (b - a).normalize_or_zero();
            Some(layer_list(layers).iter().flat_map(|&v| cylinder(a - u * (v * dp), b + u * (v * dp), r + v * dp, *mask, sides.cylinder)).collect())
        }
        Shape::Sphere { centre, radius, layers } => {
            let c = snap(mat.point(*centre));
            let r = super::round::radius_units(lat, mat, *radius, DVec3::Z) * dp;
            Some(layer_list(layers).iter().flat_map(|&v| sphere(c, r + v * dp, sides.sphere)).collect())
        }
        _ => None,
    }
}

/// Corners of the box `[lo, hi]`, bit 0 = x, bit 1 = y, bit 2 = z.
fn corner(lo: DVec3, hi: DVec3, i: usize) -> DVec3 {
    DVec3::new(if i & 1 == 0 { lo.x } else { hi.x }, if i & 2 == 0 { lo.y } else { hi.y }, if i & 4 == 0 { lo.z } else { hi.z })
}

/// The faces of a box per `<boxfill>`, outward counter-clockwise.
fn box_faces(fill: BoxFill, lo: DVec3, hi: DVec3) -> Vec<Vec<DVec3>> {
    let all = fill.solid;
    let faces: [(bool, [usize; 4]); 6] = [
        (all || fill.bottom, [0, 2, 3, 1]),
        (all || fill.top, [4, 5, 7, 6]),
        (all || fill.left, [0, 4, 6, 2]),
        (all || fill.right, [1, 3, 7, 5]),
        (all || fill.front, [0, 1, 5, 4]),
        (all || fill.back, [2, 6, 7, 3]),
    ];
    faces.iter().filter(|f| f.0).map(|f| f.1.iter().map(|&i| corner(lo, hi, i)).collect()).collect()
}

fn fan(poly: &[DVec3]) -> Vec<Vec<DVec3>> {
    (2..poly.len()).map(|i| vec![poly[0], poly[i - 1], poly[i]]).collect()
}

fn layer_list(layers: &[f64]) -> Vec<f64> {
    if layers.is_empty() {
        vec![0.0]
    } else {
        layers.to_vec()
    }
}

/// Two unit vectors perpendicular to `u` and to each other.
fn frame(u: DVec3) -> (DVec3, DVec3) {
    let a = u.abs();
    let t = if a.x <= a.y && a.x <= a.z { DVec3::X } else if a.y <= a.z { DVec3::Y } else { DVec3::Z };
    let e1 = u.cross(t).normalize();
    (e1, u.cross(e1))
}

/// The polygons of a cylinder from `a` to `b` (shape coordinates), per GenCase's mask (1 =
/// cover at `a`, 2 = cover at `b`, 3 = tube, as in `round`).
fn cylinder(a: DVec3, b: DVec3, r: f64, mask: u32, n: usize) -> Vec<Vec<DVec3>> {
    let e = b - a;
    if !(e.length_squared() > 0.0) || !r.is_finite() || r < 0.0 {
        return Vec::new();
    }
    let u = e.normalize();
    let (e1, e2) = frame(u);
    let ring = |c: DVec3| -> Vec<DVec3> {
        (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                c + (e1 * t.cos() + e2 * t.sin()) * r
            })
            .collect()
    };
    let (ra, rb) = (ring(a), ring(b));
    let mut out = Vec::new();
    if mask & (1 << 3) == 0 {
        for k in 0..n {
            let j = (k + 1) % n;
            out.push(vec![ra[k], ra[j], rb[j], rb[k]]);
        }
    }
    if mask & (1 << 1) == 0 {
        for k in 0..n {
            out.push(vec![a, ra[(k + 1) % n], ra[k]]);
        }
    }
    if mask & (1 << 2) == 0 {
        for k in 0..n {
            out.push(vec![b, rb[k], rb[(k + 1) % n]]);
        }
    }
    out
}

/// A sphere of `n` meridians and `n` bands (triangles at the poles).
fn sphere(c: DVec3, r: f64, n: usize) -> Vec<Vec<DVec3>> {
    if !r.is_finite() || r < 0.0 {
        return Vec::new();
    }
    let pt = |band: usize, k: usize| -> DVec3 {
        let phi = std::f64::consts::PI * band as f64 / n as f64;
        let t = std::f64::consts::TAU * k as f64 / n as f64;
        c + DVec3::new(phi.sin() * t.cos(), phi.sin() * t.sin(), phi.cos()) * r
    };
    let (top, bottom) = (c + DVec3::Z * r, c - DVec3::Z * r);
    let mut out = Vec::new();
    for k in 0..n {
        let j = (k + 1) % n;
        out.push(vec![top, pt(1, k), pt(1, j)]);
        for band in 1..n - 1 {
            out.push(vec![pt(band, k), pt(band + 1, k), pt(band + 1, j), pt(band, j)]);
        }
        out.push(vec![bottom, pt(n - 1, j), pt(n - 1, k)]);
    }
    out
}

/// The polygons GenCase exports for a shape, in world coordinates (through the current
/// matrix; mesh files through their own transforms first), with the default round sides.
pub fn outline(lat: &Lattice, mat: &MatrixState, shape: &Shape) -> Result<Vec<Vec<DVec3>>, String> {
    outline_with(lat, mat, shape, RoundSides::default())
}

/// [`outline`] with spheres and cylinders of `sides`.
pub fn outline_with(lat: &Lattice, mat: &MatrixState, shape: &Shape, sides: RoundSides) -> Result<Vec<Vec<DVec3>>, String> {
    let dp = lat.dp;
    let local: Vec<Vec<DVec3>> = match shape {
        Shape::Box { fill, min, size, layers } => {
            let max = *min + *size;
            let mut out = Vec::new();
            for v in layer_list(layers) {
                let d = DVec3::splat(v * dp);
                let (lo, hi) = (*min - d, max + d);
                if lo.cmple(hi).all() {
                    out.extend(box_faces(*fill, lo, hi));
                }
            }
            out
        }
        Shape::Points(_) => Vec::new(),
        Shape::Lines(pts) => pts.windows(2).map(|w| w.to_vec()).collect(),
        Shape::Triangles(tris) => tris.iter().map(|t| t.to_vec()).collect(),
        Shape::Polygon(pts) => vec![pts.clone()],
        Shape::Solid { faces, mask, kind } => solid_faces(faces, *mask, *kind),
        Shape::Beach { pts, mask } => {
            let bot: Vec<DVec3> = pts.iter().map(|p| DVec3::new(p.x, -p.y.abs(), p.z)).collect();
            let top: Vec<DVec3> = pts.iter().map(|p| DVec3::new(p.x, p.y.abs(), p.z)).collect();
            solid_faces(&crate::case::commands::prism_faces(&bot, &top), *mask, SolidKind::Prism)
        }
        Shape::Extrude { pts, dir, closed, layers } => {
            let n = pts.len();
            let mut out = Vec::new();
            if n >= 2 {
                let segs: Vec<(DVec3, DVec3)> = (0..n - 1).map(|i| (pts[i], pts[i + 1])).chain(closed.then(|| (pts[n - 1], pts[0]))).collect();
                for v in layer_list(layers) {
                    for &(a, b) in &segs {
                        let off = (b - a).cross(*dir).normalize_or_zero() * (v * dp);
                        out.push(vec![a + off, b + off, b + off + *dir, a + off + *dir]);
                    }
                }
            }
            out
        }
        Shape::Cylinder { p1, p2, radius, mask, layers } => {
            let u = (*p2 - *p1).normalize_or_zero();
            layer_list(layers).iter().flat_map(|&v| cylinder(*p1 - u * (v * dp), *p2 + u * (v * dp), radius + v * dp, *mask, sides.cylinder)).collect()
        }
        Shape::Sphere { centre, radius, layers } => layer_list(layers).iter().flat_map(|&v| sphere(*centre, radius + v * dp, sides.sphere)).collect(),
        Shape::FileMesh { path, format, transforms, .. } => {
            let polys = match format {
                MeshFormat::Stl => super::stl::read_stl(path)?.iter().map(|t| t.to_vec()).collect(),
                MeshFormat::Vtk => super::vtkmesh::read_vtk_polys(path)?,
            };
            let m: DMat4 = mat.current * transform::file_matrix(transforms);
            return Ok(polys.into_iter().map(|p| p.into_iter().map(|v| m.transform_point3(v)).collect()).collect());
        }
    };
    Ok(local.into_iter().map(|p| p.into_iter().map(|v| mat.point(v)).collect()).collect())
}

/// Faces of a prism or pyramid minus the masked ones (bit i = face i, from 1); the end
/// polygons (prism faces 1 and 2, pyramid face 1) as triangle fans.
fn solid_faces(faces: &[Vec<DVec3>], mask: u32, kind: SolidKind) -> Vec<Vec<DVec3>> {
    let caps = match kind {
        SolidKind::Prism => 2,
        SolidKind::Pyramid => 1,
    };
    let mut out = Vec::new();
    for (i, f) in faces.iter().enumerate() {
        if mask & (1 << (i + 1)) != 0 {
            continue;
        }
        if i < caps {
            out.extend(fan(f));
        } else {
            out.push(f.clone());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lat() -> Lattice {
        Lattice::new(0.1, None, DVec3::splat(-1.0), DVec3::splat(3.0), false)
    }

    fn at() -> Loc {
        Loc::default()
    }

    fn counts(r: &mut ShapeRecord, file: &str) -> Vec<(String, usize, usize)> {
        r.shapeout(&lat(), file, true).0.iter().map(|f| (f.name.clone(), f.mesh.cells.len(), f.mesh.points.len())).collect()
    }

    fn open_tank() -> Shape {
        let fill = BoxFill { bottom: true, left: true, right: true, front: true, back: true, ..Default::default() };
        Shape::Box { fill, min: DVec3::ZERO, size: DVec3::new(1.6, 0.67, 0.4), layers: vec![] }
    }

    #[test]
    fn modes_parse() {
        let m = ShapeMode::parse("real | dp | bound").unwrap();
        assert!(m.actual && m.dp && m.bound && !m.fluid);
        assert_eq!(ShapeMode::parse("all").unwrap().records(MkSel::Void), true);
        assert!(ShapeMode::parse("dp | bogus").is_err());
        assert_eq!(ShapeMode::default().records(MkSel::Fluid(0)), false);
    }

    #[test]
    fn open_box_is_five_quads_on_eight_points() {
        // 01_Dambreak3D: FileShapes> Box_Dp.vtk  shapes:5  points:8 (the fluid box left out).
        let mut r = ShapeRecord { mode: ShapeMode::parse("dp | bound").unwrap(), ..Default::default() };
        let m = MatrixState::default();
        let solid = Shape::Box { fill: BoxFill { solid: true, ..Default::default() }, min: DVec3::ZERO, size: DVec3::ONE, layers: vec![] };
        r.draw(&lat(), &m, MkSel::Fluid(0), &solid, &at()).unwrap();
        r.draw(&lat(), &m, MkSel::Bound(0), &open_tank(), &at()).unwrap();
        assert_eq!(counts(&mut r, "Box"), vec![("Box_Dp.vtk".to_string(), 5, 8)]);
    }

    #[test]
    fn reset_and_empty() {
        let mut r = ShapeRecord { mode: ShapeMode::parse("actual | bound").unwrap(), ..Default::default() };
        let m = MatrixState::default();
        r.draw(&lat(), &m, MkSel::Bound(0), &open_tank(), &at()).unwrap();
        // reset="false" keeps the record, the default clears it.
        let (f, _) = r.shapeout(&lat(), "a", false);
        assert_eq!(f.len(), 1);
        r.draw(&lat(), &m, MkSel::Bound(1), &open_tank(), &at()).unwrap();
        let (f, _) = r.shapeout(&lat(), "b", true);
        assert_eq!((f[0].mesh.cells.len(), f[0].mesh.points.len()), (10, 16));
        // Nothing recorded: no file, GenCase's log line.
        let (f, log) = r.shapeout(&lat(), "c", true);
        assert!(f.is_empty());
        assert_eq!(log, vec!["FileShapes> c_Actual.vtk <---- EMPTY FILE NOT SAVED".to_string()]);
    }

    #[test]
    fn round_shapes() {
        let m = MatrixState::default();
        let l = lat();
        let n = |s: &Shape| {
            let p = outline(&l, &m, s).unwrap();
            let mesh = mesh(&[Outline { sel: MkSel::Bound(0), polys: p, dp_polys: None }], None);
            (mesh.cells.len(), mesh.points.len())
        };
        // 14_ExternalForces, 15_ChronoDemolisher: 576 shapes, 554 points.
        assert_eq!(n(&Shape::Sphere { centre: DVec3::ONE, radius: 0.1, layers: vec![] }), (576, 554));
        let cyl = |mask: u32, layers: Vec<f64>| Shape::Cylinder { p1: DVec3::ZERO, p2: DVec3::X, radius: 1.0, mask, layers };
        assert_eq!(n(&cyl(0, vec![])), (72, 50));
        assert_eq!(n(&cyl(1 << 1, vec![])), (48, 49));
        // 44_NNImpellers3D: three layers, three cylinders.
        assert_eq!(n(&cyl(0, vec![0.0, -1.0, -2.0])), (216, 150));
    }

    #[test]
    fn prisms_fan_their_ends() {
        // 26_ChronoPelamis: a 4-sided prism with mask 5|6 is 6 shapes on 8 points; 07's
        // 5-sided one with mask 1|2|6|7 is 3 quads on 8 points.
        let m = MatrixState::default();
        let l = lat();
        let bot = [DVec3::new(3.0, -1.0, 3.0), DVec3::new(1.0, -1.0, 0.0), DVec3::new(0.0, -1.0, 0.0), DVec3::new(0.0, -1.0, 3.0)];
        let top = bot.map(|p| p + DVec3::Y * 2.0);
        let faces = crate::case::commands::prism_faces(&bot, &top);
        let s = Shape::Solid { faces, mask: (1 << 5) | (1 << 6), kind: SolidKind::Prism };
        let mesh = mesh(&[Outline { sel: MkSel::Bound(0), polys: outline(&l, &m, &s).unwrap(), dp_polys: None }], None);
        assert_eq!((mesh.cells.len(), mesh.points.len()), (6, 8));
    }

    #[test]
    fn merge_window_and_dp_collapse() {
        // Points are merged only with the last MERGE_WINDOW points the shape created.
        let far: Vec<Vec<DVec3>> = (0..MERGE_WINDOW + 1).map(|i| vec![DVec3::X * i as f64, DVec3::X * i as f64 + DVec3::Y]).collect();
        let mut polys = vec![vec![DVec3::ZERO, DVec3::Z]];
        polys.extend(far);
        polys.push(vec![DVec3::ZERO, DVec3::Z]);
        let m = mesh(&[Outline { sel: MkSel::Bound(0), polys, dp_polys: None }], None);
        // 2 + 2*(MERGE_WINDOW+1) - 1 (x=0,y=1 pairs with nothing; x=0 merges with the first).
        let first = 2 + 2 * (MERGE_WINDOW + 1) - 1;
        assert_eq!(m.points.len(), first + 2);
        // Dp: a triangle inside one cell collapses and is dropped; a thin one is kept.
        let l = lat();
        let tiny = vec![DVec3::splat(0.51), DVec3::splat(0.52), DVec3::new(0.53, 0.51, 0.51)];
        let thin = vec![DVec3::ZERO, DVec3::X, DVec3::new(0.5, 0.01, 0.0)];
        let m = mesh(&[Outline { sel: MkSel::Bound(0), polys: vec![tiny, thin], dp_polys: None }], Some(&l));
        assert_eq!(m.cells.len(), 1);
        assert_eq!(m.points.len(), 4);
    }

    #[test]
    fn thousands_separators() {
        assert_eq!(thousands(5), "5");
        assert_eq!(thousands(70180), "70,180");
        assert_eq!(thousands(1234567), "1,234,567");
    }
}
