//! GenCase's free drawing mode (`<setfrdrawmode auto="true"/>`): shapes become "free
//! particles" at positions of their own, spaced about dp along each edge from the exact
//! (unsnapped) corners, instead of lattice cells.
//!
//! Rules read off the two corpus cases that keep GenCase's `.bi4` (positions compared bit for
//! bit, in Python, before this port):
//! - an edge from `a` to `b` gets `n + 1` points `a + i*((b - a)/n)`, the step computed per
//!   component once;
//! - a box edge (or a solid box axis) has `n = ceil(len/dp)` intervals: 30's beam trunks,
//!   0.6..0.604 (0.004 becomes 4.0000000000000036 dp), have 6 columns 0.0008 apart, the gate
//!   0.2..0.205 has 7 columns 0.005/6 apart, the fluid 0..0.2 has 201 on pointref's lattice;
//! - an extrusion segment has `n = round(len/dp)` intervals (48: a layer's second segment of
//!   335.046 dp has 335, not 336);
//! - box layers redraw the box grown by `v*dp` on every side (30's tank, layers 1, 2, 3:
//!   8448 particles, all within 1e-12 m of GenCase's; the side walls differ in the last bits);
//! - extrusion layers offset the polyline by `v*dp` along `d x e` (d the segment direction,
//!   e the extrusion direction: `-1` goes below 48's beach), mitred at the inner vertices
//!   (the two offset lines meet): 48's 1659 tank particles are GenCase's bit for bit;
//! - a later free particle closer than 0.75 dp to an earlier one removes it, whatever the
//!   mk, even when the later one is removed in turn (30: the fluid's x = 0.2 column goes to
//!   the gate drawn after it, trunk k's top row to trunk k+1; 48: the shared vertices of
//!   segments and layers appear once; free_round probes: rings 0.7333 dp apart keep only the
//!   last, 0.75 dp apart all stay, and of two tubes 0.2 dp apart the later one stays);
//! - the shape is also drawn on the lattice as usual, so that later fills stop at it (48's
//!   void fill of water stops at the free-drawn beach: 6353 fluid particles, GenCase's), and
//!   those lattice cells are not particles themselves (see [`super::lattice::Canvas::free`]);
//! - lattice particles closer than 0.75 dp to a free particle are dropped (collect.rs; 48:
//!   removed water cells are at most 0.7454 dp from the beach, kept ones at least 0.7524).
//!
//! Not reproduced: the order of free particles inside a block. GenCase "sorts free-particles
//! according to axis orientation" with ties broken in no order found (48's layers at one x
//! come as z = -0.03, 0, -0.06 in places); rsph sorts by nearest lattice cell, x slowest,
//! then by position.
//!
//! Boxes in 3D, and rotated ones, follow the same per-edge rule in the box's own frame, unchecked:
//! corpus 23, the one case with such boxes, differs from GenCase in other shapes first (its
//! GenCase output is in the broad set, `compat-tests/data/gencase_broad/corpus_23_INLHopperFlow`,
//! where rsph warns).
//! Cylinders and spheres are [`super::free_round`]'s (probed on single shapes; translations
//! only, no sphere layers, nothing reaching past the last lattice points). Their lattice
//! cells are those within 0.75 dp of the shape in modes full and solid, within 0.6 dp of its
//! surfaces in face ([`round_cells`]).
//! The rest is refused naming the shape: closed or non-y extrusions, 3D extrusions and
//! every other shape.

use std::collections::HashMap;

use glam::DVec3;

use super::free_round;
use super::lattice::{Canvas, CellMk, Lattice};
use super::transform::MatrixState;
use crate::case::commands::{BoxFill, DrawMode, Shape};
use crate::case::{CaseError, Loc, MkSel};

fn refuse(at: &Loc, what: &str) -> CaseError {
    CaseError::Unsupported {
        at: at.clone(),
        feature: format!("{what} in free drawing mode (setfrdrawmode auto=\"true\" places particles off the dp lattice)"),
    }
}

fn shape_name(shape: &Shape) -> &'static str {
    match shape {
        Shape::Box { .. } => "drawbox",
        Shape::Points(_) => "drawpoints",
        Shape::Lines(_) => "drawline",
        Shape::Triangles(_) => "a triangle shape (drawtriangle, strips, fans)",
        Shape::Polygon(_) => "drawquadri or drawpolygon",
        Shape::Solid { .. } => "a prism or pyramid",
        Shape::Beach { .. } => "drawbeach",
        Shape::Extrude { .. } => "drawextrude",
        Shape::Cylinder { .. } => "drawcylinder",
        Shape::Sphere { .. } => "drawsphere",
        Shape::FileMesh { .. } => "a mesh file (drawfilestl, drawfilevtk)",
    }
}

/// Intervals of a box edge: `ceil(len/dp)`.
fn box_intervals(len: f64, dp: f64) -> usize {
    (len / dp).ceil().max(0.0) as usize
}

/// Intervals of an extrusion segment: `round(len/dp)`, half up.
fn line_intervals(len: f64, dp: f64) -> usize {
    (len / dp + 0.5).floor().max(0.0) as usize
}

/// `n + 1` points from `a` to `b` (2D, in x-z).
fn edge(a: [f64; 2], b: [f64; 2], n: usize, out: &mut Vec<[f64; 2]>) {
    if n == 0 {
        out.push(a);
        return;
    }
    let s = [(b[0] - a[0]) / n as f64, (b[1] - a[1]) / n as f64];
    for i in 0..=n {
        out.push([a[0] + i as f64 * s[0], a[1] + i as f64 * s[1]]);
    }
}

/// The free particles of a shape, or the refusal naming it.
pub fn draw(lat: &Lattice, mat: &MatrixState, mode: DrawMode, shape: &Shape, at: &Loc) -> Result<Vec<DVec3>, CaseError> {
    let name = shape_name(shape);
    if let Shape::Cylinder { .. } | Shape::Sphere { .. } = shape {
        return round(lat, mat, mode, shape, at);
    }
    if let Shape::Box { fill, min, size, layers } = shape {
        let max = *min + *size;
        let grown: Vec<(DVec3, DVec3)> = if layers.is_empty() {
            vec![(*min, max)]
        } else {
            layers.iter().map(|&v| DVec3::splat(v * lat.dp)).map(|d| (*min - d, max + d)).filter(|(lo, hi)| lo.cmple(*hi).all()).collect()
        };
        if lat.data2d && mat.is_axis_aligned() {
            let mut xz = Vec::new();
            for (lo, hi) in grown {
                box2d(lat, mat, *fill, lo, hi, &mut xz);
            }
            let y = lat.origin.y;
            return Ok(xz.into_iter().map(|[x, z]| DVec3::new(x, y, z)).collect());
        }
        let mut out = Vec::new();
        for (lo, hi) in grown {
            box_local(lat, mat, *fill, lo, hi, &mut out);
        }
        return Ok(out);
    }
    if !lat.data2d {
        return Err(refuse(at, &format!("{name} (3D)")));
    }
    let mut xz = Vec::new();
    match shape {
        Shape::Extrude { pts, dir, closed, layers } => {
            let e = mat.point(*dir) - mat.point(DVec3::ZERO);
            if *closed || e.x != 0.0 || e.z != 0.0 || e.y <= 0.0 || pts.len() < 2 {
                return Err(refuse(at, "drawextrude other than an open profile extruded along +y"));
            }
            let p: Vec<[f64; 2]> = pts.iter().map(|&q| mat.point(q)).map(|q| [q.x, q.z]).collect();
            let layers: &[f64] = if layers.is_empty() { &[0.0] } else { layers };
            for &v in layers {
                let poly = offset_polyline(&p, v * lat.dp);
                for w in poly.windows(2) {
                    let len = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
                    edge(w[0], w[1], line_intervals(len, lat.dp), &mut xz);
                }
            }
        }
        _ => return Err(refuse(at, name)),
    }
    let y = lat.origin.y;
    Ok(xz.into_iter().map(|[x, z]| DVec3::new(x, y, z)).collect())
}

/// A cylinder or a sphere ([`free_round`]), with what it does not reproduce refused.
fn round(lat: &Lattice, mat: &MatrixState, mode: DrawMode, shape: &Shape, at: &Loc) -> Result<Vec<DVec3>, CaseError> {
    let name = shape_name(shape);
    let m = mat.current;
    let linear = [m.x_axis.truncate(), m.y_axis.truncate(), m.z_axis.truncate()];
    if linear != [DVec3::X, DVec3::Y, DVec3::Z] {
        // Whether GenCase picks the ring's reference direction before or after the matrix
        // was not probed.
        return Err(refuse(at, &format!("{name} under a rotation or scale (only translations were probed)")));
    }
    if mode == DrawMode::Wire {
        return Err(refuse(at, &format!("{name} in draw mode wire")));
    }
    let dp = lat.dp;
    let mut pts = Vec::new();
    match shape {
        Shape::Cylinder { p1, p2, radius, mask, layers } => {
            // rsph keeps mask faces as bits 1 << face; GenCase reads a cylinder's mask as
            // one number whose bits 1, 2, 4 drop the lid at p1, the lid at p2, the tube.
            if mask.count_ones() > 1 {
                return Err(refuse(at, "drawcylinder with a mask of several faces"));
            }
            let number = if *mask == 0 { 0 } else { mask.trailing_zeros() };
            let (a, b) = (mat.point(*p1), mat.point(*p2));
            if lat.data2d && (a.x != b.x || a.z != b.z) {
                return Err(refuse(at, "a 2D drawcylinder whose axis is not along y"));
            }
            free_round::cylinder(a, b, *radius, number, layers, mode, dp, &mut pts);
        }
        Shape::Sphere { centre, radius, layers } => {
            if lat.data2d {
                return Err(refuse(at, "drawsphere in 2D"));
            }
            if !layers.is_empty() {
                return Err(refuse(at, "drawsphere with <layers> (not probed)"));
            }
            free_round::sphere(mat.point(*centre), *radius, layers, mode, dp, &mut pts);
        }
        _ => unreachable!("round() is called for cylinders and spheres"),
    }
    if lat.data2d {
        // GenCase keeps the points on the 2D plane only (a 2D cylinder from y = 0.1 to 1.1
        // at dp 0.5 has none, one from -0.5 to 0.5 its tube ring at y = 0).
        let y = lat.origin.y;
        if pts.iter().any(|p| (p.y - y).abs() > 1e-9 * dp && (p.y - y).abs() < 1e-3 * dp) {
            return Err(refuse(at, &format!("{name} with points a rounding error off the 2D plane (GenCase's test there is not known)")));
        }
        pts.retain(|p| (p.y - y).abs() <= 1e-9 * dp);
        for p in &mut pts {
            p.y = y;
        }
    }
    // GenCase drops some free particles past the last lattice points (a ring reaching to
    // within 0.4 dp of pointmax lost points there, not monotonically in the height): that
    // rule is not known, so points beyond the lattice are refused.
    let last = |a: usize| lat.origin[a] + (lat.n[a].max(1) - 1) as f64 * dp;
    let axes: &[usize] = if lat.data2d { &[0, 2] } else { &[0, 1, 2] };
    if pts.iter().any(|p| axes.iter().any(|&a| p[a] < lat.origin[a] - 1e-9 * dp || p[a] > last(a) + 1e-9 * dp)) {
        return Err(refuse(at, &format!("{name} reaching past the domain's last lattice points (GenCase drops some free particles there by a rule not found)")));
    }
    Ok(pts)
}

/// The lattice cells a free cylinder or sphere takes (None for other shapes): in modes full
/// and solid those closer than 0.75 dp to the shape, in face those within 0.6 dp of its
/// surfaces. They stop fills and are not particles, so GenCase's lattice particles there go.
/// Read from probe free_round/fl1 (a 2D fluid box under a free full disk of radius 19.5 dp
/// at dp 0.1 loses every cell within 20.2485 dp of the centre, 22 of them 0.75-0.90 dp from
/// the nearest free particle, and keeps all from 20.396 dp out) and from broad case
/// CaseImpellersNN (face, layers 0,-1,-2: the void fills inside keep the cells 0.673 dp
/// inside the innermost tube, 38488 + 38462 + 30678 fluid particles as GenCase's).
pub fn round_cells(lat: &Lattice, mat: &MatrixState, mode: DrawMode, shape: &Shape) -> Option<Vec<usize>> {
    let dp = lat.dp;
    // The distance to the shape, and a box holding every point within reach of it.
    let (dist, lo, hi): (Box<dyn Fn(DVec3) -> f64>, DVec3, DVec3) = match shape {
        Shape::Cylinder { p1, p2, radius, mask, layers } => {
            let number = if *mask == 0 { 0 } else { mask.trailing_zeros() };
            let (a, b, r, layers) = (mat.point(*p1), mat.point(*p2), *radius, layers.clone());
            let grow = layers.iter().fold(0.0f64, |m, &v| m.max(v)) * dp;
            let pad = DVec3::splat(r.abs() + grow + 2.0 * dp);
            (Box::new(move |q| free_round::cylinder_distance(q, a, b, r, number, &layers, mode, dp)), a.min(b) - pad, a.max(b) + pad)
        }
        Shape::Sphere { centre, radius, .. } => {
            let (c, r) = (mat.point(*centre), *radius);
            let pad = DVec3::splat(r.abs() + 2.0 * dp);
            (Box::new(move |q| free_round::sphere_distance(q, c, r, mode)), c - pad, c + pad)
        }
        _ => return None,
    };
    let reach = if mode == DrawMode::Face { (super::raster::FACE_TOL + 1e-9) * dp } else { 0.75 * dp };
    let range = |a: usize| {
        let k0 = ((lo[a] - lat.origin[a]) / dp).floor().max(0.0) as usize;
        let k1 = (((hi[a] - lat.origin[a]) / dp).ceil().max(-1.0) + 1.0) as usize;
        k0..k1.min(lat.n[a])
    };
    let mut out = Vec::new();
    for k in range(2) {
        for j in range(1) {
            for i in range(0) {
                if dist(lat.pos([i, j, k])) < reach {
                    out.push(lat.index(i, j, k));
                }
            }
        }
    }
    Some(out)
}

/// A 2D box (solid or its bottom, top, left and right edges) through the matrix.
fn box2d(lat: &Lattice, mat: &MatrixState, fill: BoxFill, min: DVec3, max: DVec3, out: &mut Vec<[f64; 2]>) {
    let (a, b) = (mat.point(min), mat.point(max));
    let (lo, hi) = (a.min(b), a.max(b));
    let dp = lat.dp;
    if fill.solid {
        let (nx, nz) = (box_intervals(hi.x - lo.x, dp), box_intervals(hi.z - lo.z, dp));
        let sx = if nx == 0 { 0.0 } else { (hi.x - lo.x) / nx as f64 };
        let sz = if nz == 0 { 0.0 } else { (hi.z - lo.z) / nz as f64 };
        for i in 0..=nx {
            for k in 0..=nz {
                out.push([lo.x + i as f64 * sx, lo.z + k as f64 * sz]);
            }
        }
        return;
    }
    let (nx, nz) = (box_intervals(hi.x - lo.x, dp), box_intervals(hi.z - lo.z, dp));
    if fill.bottom {
        edge([lo.x, lo.z], [hi.x, lo.z], nx, out);
    }
    if fill.top {
        edge([lo.x, hi.z], [hi.x, hi.z], nx, out);
    }
    if fill.left {
        edge([lo.x, lo.z], [lo.x, hi.z], nz, out);
    }
    if fill.right {
        edge([hi.x, lo.z], [hi.x, hi.z], nz, out);
    }
}

/// A box in its own (untransformed) frame, spaced as [`box2d`] along each of its edges and
/// then carried through the matrix: solid, or the points on the chosen faces. This is the 2D
/// rule applied per axis; it serves 3D boxes and rotated ones, for which the corpus keeps no
/// GenCase positions (23's hopper slides are rotated 32°), so those follow the rule rather
/// than a bit-for-bit check.
fn box_local(lat: &Lattice, mat: &MatrixState, fill: BoxFill, a: DVec3, b: DVec3, out: &mut Vec<DVec3>) {
    let (lo, hi) = (a.min(b), a.max(b));
    let flat = if lat.data2d { [false, true, false] } else { [false; 3] };
    let n: [usize; 3] = std::array::from_fn(|a| if flat[a] { 0 } else { box_intervals(hi[a] - lo[a], lat.dp) });
    let step: [f64; 3] = std::array::from_fn(|a| if n[a] == 0 { 0.0 } else { (hi[a] - lo[a]) / n[a] as f64 });
    let faces = [(fill.left, fill.right), (fill.front, fill.back), (fill.bottom, fill.top)];
    for i in 0..=n[0] {
        for j in 0..=n[1] {
            for k in 0..=n[2] {
                let ijk = [i, j, k];
                let on_face = (0..3).any(|a| !flat[a] && ((faces[a].0 && ijk[a] == 0) || (faces[a].1 && ijk[a] == n[a])));
                if fill.solid || on_face {
                    let local = DVec3::new(lo.x + i as f64 * step[0], lo.y + j as f64 * step[1], lo.z + k as f64 * step[2]);
                    let mut p = mat.point(local);
                    if lat.data2d {
                        p.y = lat.origin.y;
                    }
                    out.push(p);
                }
            }
        }
    }
}

/// The polyline moved by `off` along each segment's normal `(-dz, dx)/len` (that is
/// `d x y`), consecutive offset segments meeting where their lines cross.
fn offset_polyline(p: &[[f64; 2]], off: f64) -> Vec<[f64; 2]> {
    let segs: Vec<([f64; 2], [f64; 2])> = p
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let (dx, dz) = (b[0] - a[0], b[1] - a[1]);
            let l = dx.hypot(dz);
            let n = if l > 0.0 { [-dz / l, dx / l] } else { [0.0, 0.0] };
            ([a[0] + off * n[0], a[1] + off * n[1]], [b[0] + off * n[0], b[1] + off * n[1]])
        })
        .collect();
    let mut out = vec![segs[0].0];
    for w in segs.windows(2) {
        let ((a, b), (c, e)) = (w[0], w[1]);
        let r = [b[0] - a[0], b[1] - a[1]];
        let q = [e[0] - c[0], e[1] - c[1]];
        let den = r[0] * q[1] - r[1] * q[0];
        if den == 0.0 {
            out.push(b);
        } else {
            let u = ((c[0] - a[0]) * q[1] - (c[1] - a[1]) * q[0]) / den;
            out.push([a[0] + u * r[0], a[1] + u * r[1]]);
        }
    }
    out.push(segs[segs.len() - 1].1);
    out
}

/// Adds a shape's free particles with mk `sel`: a particle replaces any earlier one (of any
/// mk, or of the same shape) at its position.
pub fn add(canvas: &mut Canvas, sel: MkSel, pts: &[DVec3], at: &Loc) -> Result<(), CaseError> {
    let mk = match sel {
        MkSel::Bound(m) => CellMk::Bound(m),
        MkSel::Fluid(m) => CellMk::Fluid(m),
        MkSel::Void => return Err(refuse(at, "a void shape")),
    };
    // GenCase's "Removing overlaped free-particles": a particle closer than 0.75 dp to a
    // later one goes, even when that one goes too (free_round probes: rings 0.7333 dp apart
    // lose all but the last, 0.75 dp apart all stay; the corpus's coincident points are the
    // case of distance 0; its distinct ones are at least 0.8 dp apart).
    let tol = 0.75 * canvas.lat.dp;
    let key = |p: DVec3| [(p.x / tol).round() as i64, (p.y / tol).round() as i64, (p.z / tol).round() as i64];
    let mut at_key: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (i, f) in canvas.free.iter().enumerate() {
        at_key.entry(key(f.0)).or_default().push(i);
    }
    let mut dead = vec![false; canvas.free.len() + pts.len()];
    let n0 = canvas.free.len();
    for (j, &p) in pts.iter().enumerate() {
        let k = key(p);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(v) = at_key.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                        for &i in v {
                            let q = if i < n0 { canvas.free[i].0 } else { pts[i - n0] };
                            if (q - p).length() < tol {
                                dead[i] = true;
                            }
                        }
                    }
                }
            }
        }
        at_key.entry(k).or_default().push(n0 + j);
    }
    let old = std::mem::take(&mut canvas.free);
    canvas.free = old.into_iter().enumerate().filter(|(i, _)| !dead[*i]).map(|(_, f)| f).collect();
    canvas.free.extend(pts.iter().enumerate().filter(|(i, _)| !dead[n0 + i]).map(|(_, &p)| (p, mk)));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_edges_take_ceil_intervals() {
        // 30's beam trunk: 0.6..0.604 is 4.0000000000000036 dp, so 5 intervals of 0.0008.
        assert_eq!(box_intervals((0.6 + 0.004) - 0.6, 0.001), 5);
        assert_eq!(box_intervals(0.2, 0.001), 200);
        // 48's offset segment of 335.046 dp has 335 intervals.
        assert_eq!(line_intervals(335.046 * 0.03, 0.03), 335);
    }

    #[test]
    fn offset_polyline_is_mitred() {
        // 48's beach, layer -1: the corner moves to x = 6.001496268633627 (GenCase's bi4).
        let p = [[-0.5, 0.0], [6.0, 0.0], [16.0, 1.0]];
        let o = offset_polyline(&p, -0.03);
        assert_eq!(o[0], [-0.5, -0.03]);
        assert_eq!(o[1], [6.001496268633627, -0.03]);
        assert!((o[2][0] - 16.00298511157063).abs() < 1e-12 && (o[2][1] - 0.9701488842937003).abs() < 1e-12);
    }

    #[test]
    fn later_particles_replace_coincident_ones() {
        let lat = Lattice::new(0.001, Some(DVec3::ZERO), DVec3::new(-0.01, 0.0, -0.01), DVec3::new(0.1, 0.0, 0.1), true);
        let mut c = Canvas::new(lat);
        let at = Loc::default();
        add(&mut c, MkSel::Fluid(0), &[DVec3::new(0.0, 0.0, 0.0), DVec3::new(0.002, 0.0, 0.0)], &at).unwrap();
        add(&mut c, MkSel::Bound(1), &[DVec3::new(0.002, 0.0, 0.0)], &at).unwrap();
        assert_eq!(c.free.len(), 2);
        assert_eq!(c.free[1], (DVec3::new(0.002, 0.0, 0.0), CellMk::Bound(1)));
    }

    #[test]
    fn rotated_3d_box_keeps_its_edge_spacing() {
        // 23's hopper slide: a 2dp x W x L solid box rotated 32 degrees about y.
        let dp = 0.002;
        let lat = Lattice::new(dp, None, DVec3::splat(-1.0), DVec3::splat(1.0), false);
        let mut mat = MatrixState::default();
        mat.apply(&crate::case::commands::Transform::Rotate { ang: -32.0, axis: DVec3::Y }).unwrap();
        let solid = BoxFill { solid: true, ..Default::default() };
        let shape = Shape::Box { fill: solid, min: DVec3::new(0.0, -0.05, 0.0), size: DVec3::new(2.0 * dp, 0.1, 0.7), layers: vec![] };
        let pts = draw(&lat, &mat, DrawMode::Full, &shape, &Loc::default()).unwrap();
        assert_eq!(pts.len(), 3 * 51 * 351);
        // Neighbours along the box's long edge stay dp apart (0.7 is exactly 350 dp).
        assert!(((pts[1] - pts[0]).length() - dp).abs() < 1e-12, "{}", (pts[1] - pts[0]).length());
        let top = pts.iter().map(|p| p.z).fold(f64::MIN, f64::max);
        assert!((top - 0.7 * 32f64.to_radians().cos()).abs() < 1e-12);
        // Faces only: front|back of a 3 x 3 x 3-point box is two 3 x 3 sheets.
        let faces = BoxFill { front: true, back: true, ..Default::default() };
        let shape = Shape::Box { fill: faces, min: DVec3::ZERO, size: DVec3::splat(2.0 * dp), layers: vec![] };
        let pts = draw(&lat, &MatrixState::default(), DrawMode::Full, &shape, &Loc::default()).unwrap();
        assert_eq!(pts.len(), 18);
        assert!(pts.iter().all(|p| p.y == 0.0 || (p.y - 2.0 * dp).abs() < 1e-15));
    }
}
