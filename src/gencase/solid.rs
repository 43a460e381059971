//! Closed solids given by planar faces (`drawprism`, `drawpyramid`) and triangle sets
//! (`drawtriangle`... surfaces, `drawfilestl` meshes).
//!
//! Rules, inferred from GenCase v5.4's output on the corpus:
//! - vertices are snapped to the lattice (see [`super::raster`]);
//! - a face is the lattice points within 0.6 dp of its plane whose projection lies inside it;
//! - `full` draws the faces and the interior; a solid with masked faces is open and has no
//!   interior, so only its remaining faces are drawn (07_UserWavemaker2D's tank: 160 points,
//!   the three unmasked sides only);
//! - `face` draws the faces, `solid` the interior without the faces, `wire` the edges.

use glam::DVec3;

use super::line;
use super::raster::{self, Grid, FACE_TOL};
use super::transform::MatrixState;
use super::lattice::Lattice;
use crate::case::commands::{DrawMode, MeshDepth, Shape};

pub type Tri = [DVec3; 3];

/// Fan triangulation of a face polygon (lattice units).
fn fan(poly: &[DVec3]) -> impl Iterator<Item = Tri> + '_ {
    (2..poly.len()).map(move |i| [poly[0], poly[i - 1], poly[i]])
}

/// A solid from numbered faces (face `i`, from 1, hidden when bit `i` of `mask` is set).
pub fn faces_solid(lat: &Lattice, mat: &MatrixState, mode: DrawMode, faces: &[Vec<DVec3>], mask: u32, out: &mut Vec<usize>) {
    let g = Grid::new(lat);
    let snapped: Vec<Vec<DVec3>> = faces.iter().map(|f| f.iter().map(|p| g.snap_shape(mat, *p)).collect()).collect();
    let shown = |i: usize| i >= 31 || mask & (1u32 << (i + 1)) == 0;
    let closed = (0..snapped.len()).all(shown);
    let mut surf = Vec::new();
    match mode {
        DrawMode::Wire => {
            for (i, f) in snapped.iter().enumerate() {
                if shown(i) && f.len() >= 2 {
                    let mut ring = f.clone();
                    ring.push(f[0]);
                    line::polyline_units(&g, &ring, out);
                }
            }
            return;
        }
        DrawMode::Face | DrawMode::Full | DrawMode::Solid => {
            for (i, f) in snapped.iter().enumerate() {
                if shown(i) {
                    for t in fan(f) {
                        raster::triangle_surface(&g, t, FACE_TOL, FACE_TOL, &mut surf);
                    }
                }
            }
        }
    }
    let all: Vec<Tri> = snapped.iter().flat_map(|f| fan(f).collect::<Vec<_>>()).collect();
    finish(&g, mode, closed, &all, surf, out);
}

/// Faces and/or interior per draw mode. `surf` holds the surface cells already found.
fn finish(g: &Grid, mode: DrawMode, closed: bool, tris: &[Tri], mut surf: Vec<usize>, out: &mut Vec<usize>) {
    match mode {
        DrawMode::Face | DrawMode::Wire => out.extend(surf),
        DrawMode::Full => {
            if closed {
                raster::scan_fill(g, tris, &mut surf);
            }
            out.extend(surf);
        }
        DrawMode::Solid => {
            if closed {
                let mut inner = Vec::new();
                raster::scan_fill(g, tris, &mut inner);
                raster::dedup(&mut surf);
                inner.retain(|c| surf.binary_search(c).is_err());
                out.extend(inner);
            }
        }
    }
}

/// Triangles as open surfaces (drawtriangle, drawquadri, strips, fans, polygons,
/// drawtriangles): their faces only, whatever the draw mode but `wire` (edges).
pub fn surfaces(lat: &Lattice, mat: &MatrixState, mode: DrawMode, tris: &[Tri], out: &mut Vec<usize>) {
    let g = Grid::new(lat);
    for t in tris {
        let s = t.map(|p| g.snap_shape(mat, p));
        if mode == DrawMode::Wire {
            line::polyline_units(&g, &[s[0], s[1], s[2], s[0]], out);
        } else {
            raster::triangle_surface(&g, s, FACE_TOL, FACE_TOL, out);
        }
    }
}

/// A triangle mesh (STL, VTK) already in world coordinates before the current matrix.
///
/// - Without `autofill` or `advanced` GenCase draws only the triangles, whatever the draw
///   mode: in 16_ChronoZipLine (mode full) the ragdoll's closed head and body meshes are
///   hollow shells.
/// - `autofill` (not advanced) adds the cells the surface encloses, in any draw mode but wire: GenCase logs a fillbox
///   domain for it (46's `.out`: "FileDbgDomains> ..._dbg-fillbox.vtk"), and a flood of the
///   outside from the mesh's bounding box, 6-connected, with the rest filled, gives
///   46_AdvDrawFileTetrapod's mk 10 (2903 points) exactly. See [`enclosed`].
/// - `advanced` is [`advanced_mesh`].
#[allow(clippy::too_many_arguments)]
pub fn mesh(lat: &Lattice, mat: &MatrixState, mode: DrawMode, tris: &[Tri], autofill: bool, advanced: bool, depth: MeshDepth, out: &mut Vec<usize>) {
    if advanced {
        advanced_mesh(lat, mat, tris, autofill, depth, out);
        return;
    }
    if !autofill || mode == DrawMode::Wire {
        surfaces(lat, mat, mode, tris, out);
        return;
    }
    let mut surf = Vec::new();
    surfaces(lat, mat, DrawMode::Face, tris, &mut surf);
    raster::dedup(&mut surf);
    // (Crossing parity of the snapped triangles gives the same 2903 points in 46; the flood
    // is kept for GenCase's log.)
    // The surface and what it encloses, whatever the draw mode (probes AF/AG in
    // compat-tests/data/gencase_probes/autofill: a closed hexagonal prism gives GenCase's 111
    // points in 2D and 2,331 in 3D in modes full, solid and face alike).
    let inner = enclosed(lat, &surf);
    out.extend(surf);
    out.extend(inner);
}

/// Cells enclosed by `surf` (sorted, distinct cell indices): those of the surface's bounding
/// box, grown by one cell, that a 6-connected flood from the box's border through non-surface
/// cells does not reach. Cells of the grown box outside the lattice count as open.
pub fn enclosed(lat: &Lattice, surf: &[usize]) -> Vec<usize> {
    if surf.is_empty() {
        return Vec::new();
    }
    let (mut lo, mut hi) = ([i64::MAX; 3], [i64::MIN; 3]);
    for &c in surf {
        let k = lat.coords(c);
        for a in 0..3 {
            lo[a] = lo[a].min(k[a] as i64 - 1);
            hi[a] = hi[a].max(k[a] as i64 + 1);
        }
    }
    // In 2D the flood stays in the lattice's one y plane: grown to the planes either side it
    // went round every outline through them and filled nothing (v50/v52 chrono
    // CaseCurrentWheel: the wheel's 356 outline points without the 1,915 GenCase fills inside).
    if lat.data2d {
        lo[1] += 1;
        hi[1] -= 1;
    }
    let n = [(hi[0] - lo[0] + 1) as usize, (hi[1] - lo[1] + 1) as usize, (hi[2] - lo[2] + 1) as usize];
    let local = |k: [i64; 3]| ((k[2] - lo[2]) as usize * n[1] + (k[1] - lo[1]) as usize) * n[0] + (k[0] - lo[0]) as usize;
    // 0 open, 1 surface, 2 reached from outside.
    let mut st = vec![0u8; n[0] * n[1] * n[2]];
    for &c in surf {
        let k = lat.coords(c);
        st[local([k[0] as i64, k[1] as i64, k[2] as i64])] = 1;
    }
    let mut queue: Vec<[i64; 3]> = Vec::new();
    for z in lo[2]..=hi[2] {
        for y in lo[1]..=hi[1] {
            for x in lo[0]..=hi[0] {
                // In 2D the one y plane is the whole box: only x and z borders are open.
                let border = x == lo[0] || x == hi[0] || z == lo[2] || z == hi[2] || (!lat.data2d && (y == lo[1] || y == hi[1]));
                let i = local([x, y, z]);
                if border && st[i] == 0 {
                    st[i] = 2;
                    queue.push([x, y, z]);
                }
            }
        }
    }
    while let Some(k) = queue.pop() {
        for a in 0..3 {
            for d in [-1i64, 1] {
                let mut m = k;
                m[a] += d;
                if m[a] < lo[a] || m[a] > hi[a] {
                    continue;
                }
                let i = local(m);
                if st[i] == 0 {
                    st[i] = 2;
                    queue.push(m);
                }
            }
        }
    }
    let g = Grid::new(lat);
    let mut out = Vec::new();
    for z in lo[2]..=hi[2] {
        for y in lo[1]..=hi[1] {
            for x in lo[0]..=hi[0] {
                if st[local([x, y, z])] == 0 {
                    if let Some(c) = g.cell([x, y, z]) {
                        out.push(c);
                    }
                }
            }
        }
    }
    out
}

/// `advanced="true"`: the lattice points selected by their signed distance `d` to the exact
/// (unsnapped) mesh, in dp, positive inside. Rule from 46_AdvDrawFileTetrapod, whose four
/// advanced tetrapods GenCase's bi4 partitions exactly this way:
/// - lower bound: `d > depthmin` when `<depth depthmin>` is given (mk 13, depthmin 2 dp:
///   506 points; mk 14, depthmin 1 dp: 0.999 out, 1.001 in), else `d >= 0`;
/// - upper bound: `d <= depthmax` when given (mk 14, depthmax 3 dp: 2.988 in, 3.004 out:
///   930 points), else none with `autofill` (mk 12: 1999 points) and 2 dp without it (mk 11:
///   1493 points, largest chosen 2.000, smallest not chosen 2.003).
///
/// Inside is decided by crossing parity along x rows (GenCase logs "xdir=True" for these
/// draws). The work is bounded by the mesh's bounding box.
pub fn advanced_mesh(lat: &Lattice, mat: &MatrixState, tris: &[Tri], autofill: bool, depth: MeshDepth, out: &mut Vec<usize>) {
    let g = Grid::new(lat);
    let u: Vec<Tri> = tris.iter().map(|t| t.map(|p| g.units(mat.point(p)))).filter(|t| t.iter().all(|p| p.is_finite())).collect();
    if u.is_empty() {
        return;
    }
    let dmin = depth.min.map(|v| v / lat.dp);
    let dmax = depth.max.map(|v| v / lat.dp).or(if autofill { None } else { Some(2.0) });
    if dmin.is_some_and(|v| !v.is_finite()) || dmax.is_some_and(|v| !v.is_finite()) {
        return;
    }
    // Distances are only needed within `band` of the surface; beyond it a point is either
    // deep inside (passes any lower bound, fails any upper one) or outside.
    let band = dmin.unwrap_or(0.0).max(dmax.unwrap_or(0.0)).max(0.0) + 1.0;
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for t in &u {
        for p in t {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
    }
    let Some(r) = g.cover(lo - DVec3::splat(band), hi + DVec3::splat(band)) else { return };
    let n = [(r[0].1 - r[0].0 + 1) as usize, (r[1].1 - r[1].0 + 1) as usize, (r[2].1 - r[2].0 + 1) as usize];
    let local = |k: [i64; 3]| ((k[2] - r[2].0) as usize * n[1] + (k[1] - r[1].0) as usize) * n[0] + (k[0] - r[0].0) as usize;
    let mut dist = vec![f64::INFINITY; n[0] * n[1] * n[2]];
    for t in &u {
        let tl = t[0].min(t[1]).min(t[2]) - DVec3::splat(band);
        let th = t[0].max(t[1]).max(t[2]) + DVec3::splat(band);
        let Some(c) = g.cover(tl, th) else { continue };
        for z in c[2].0..=c[2].1 {
            for y in c[1].0..=c[1].1 {
                for x in c[0].0..=c[0].1 {
                    let p = DVec3::new(x as f64, y as f64, z as f64);
                    let d = point_tri_dist2(p, t[0], t[1], t[2]).sqrt();
                    let i = local([x, y, z]);
                    if d < dist[i] {
                        dist[i] = d;
                    }
                }
            }
        }
    }
    let mut inside = Vec::new();
    raster::scan_fill(&g, &u, &mut inside);
    let mut is_in = vec![false; dist.len()];
    for c in inside {
        let k = lat.coords(c);
        let k = [k[0] as i64, k[1] as i64, k[2] as i64];
        if (0..3).all(|a| k[a] >= r[a].0 && k[a] <= r[a].1) {
            is_in[local(k)] = true;
        }
    }
    for z in r[2].0..=r[2].1 {
        for y in r[1].0..=r[1].1 {
            for x in r[0].0..=r[0].1 {
                let i = local([x, y, z]);
                let d = if is_in[i] { dist[i] } else if dist[i].is_finite() { -dist[i] } else { f64::NEG_INFINITY };
                let low_ok = match dmin {
                    Some(m) => d > m,
                    None => d >= 0.0,
                };
                let high_ok = dmax.map_or(true, |m| d <= m);
                if low_ok && high_ok {
                    if let Some(c) = g.cell([x, y, z]) {
                        out.push(c);
                    }
                }
            }
        }
    }
}

/// Squared distance from `p` to the triangle `a b c` (closest point by regions, after
/// Ericson's Real-Time Collision Detection, 5.1.5); a degenerate triangle gives the distance
/// to its edges.
pub fn point_tri_dist2(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let ab = b - a;
    let ac = c - a;
    if ab.cross(ac).length_squared() == 0.0 {
        return raster::seg_dist2(p, a, b).min(raster::seg_dist2(p, b, c)).min(raster::seg_dist2(p, c, a));
    }
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return ap.length_squared();
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return bp.length_squared();
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (p - (a + ab * v)).length_squared();
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return cp.length_squared();
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (p - (a + ac * w)).length_squared();
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (p - (b + (c - b) * w)).length_squared();
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    (p - (a + ab * v + ac * w)).length_squared()
}

/// `drawextrude`: the polyline `pts` swept along `dir`. Each segment gives a side face; a
/// `closed` profile also gets its closing side and the two end polygons, and is then a solid
/// (drawn per draw mode). Layer v redraws the sides moved v dp along their normals, joined
/// at the bends ([`offset_sides`]).
#[allow(clippy::too_many_arguments)]
pub fn extrude(lat: &Lattice, mat: &MatrixState, mode: DrawMode, pts: &[DVec3], dir: DVec3, closed: bool, layers: &[f64], out: &mut Vec<usize>) {
    if pts.len() < 2 || !dir.is_finite() || dir.length_squared() == 0.0 {
        return;
    }
    let n = pts.len();
    let segs: Vec<(DVec3, DVec3)> = (0..n - 1).map(|i| (pts[i], pts[i + 1])).chain(closed.then(|| (pts[n - 1], pts[0]))).collect();
    let layer_list: Vec<f64> = if layers.is_empty() { vec![0.0] } else { layers.to_vec() };
    for v in layer_list {
        let off = v * lat.dp;
        let mut faces: Vec<Vec<DVec3>> = Vec::new();
        for (a, b) in offset_sides(&segs, dir, off, closed) {
            faces.push(vec![a, b, b + dir, a + dir]);
        }
        if closed && v == 0.0 {
            faces.push(pts.to_vec());
            faces.push(pts.iter().map(|p| *p + dir).collect());
        }
        let solid_ok = closed && v == 0.0;
        let m = if solid_ok { mode } else if mode == DrawMode::Wire { DrawMode::Wire } else { DrawMode::Face };
        faces_solid(lat, mat, m, &faces, 0, out);
    }
}

/// Why the layers of a `drawextrude` may differ from GenCase's: a layer other than 0 on a
/// slanted segment lies off the dp lattice, and which lattice points GenCase takes along an
/// off-lattice slanted side is not fully known. On probe EX1 (compat-tests/data/gencase_probes,
/// layers 0 to -2 dp under a V-shaped open profile) 1 of GenCase's 174 boundary points is not
/// rsph's; on EX2 (layers 0 to 2 dp above it) 5 of 151. None when every layer is 0 or every
/// segment runs along a lattice axis.
pub fn layer_warning(mat: &MatrixState, shape: &Shape) -> Option<String> {
    let Shape::Extrude { pts, layers, .. } = shape else { return None };
    let v = layers.iter().find(|&&v| v != 0.0)?;
    let slanted = pts.windows(2).any(|w| {
        let d = mat.point(w[1]) - mat.point(w[0]);
        [d.x, d.y, d.z].iter().filter(|&&c| c.abs() > 1e-12 * d.length()).count() > 1
    });
    slanted.then(|| format!("layer {v} of this drawextrude runs off the dp lattice along its slanted segments; GenCase's choice of lattice points along such sides is not fully reproduced (a few points per bend may differ)"))
}

/// The sides of an extrusion layer: each segment moved `off` along its normal `d x dir`,
/// and consecutive moved segments extended or cut to where their lines cross, so that the
/// layer is closed at the profile's bends (at the ends of an open profile, the moved end
/// points). GenCase draws layers this way: on v52 mdbc CaseStillWedgeLR (layers 0 to -2 dp
/// outside a V-shaped open profile) the outer layers' corner points at the tank's bends are
/// in its output, which separately moved segments leave out.
fn offset_sides(segs: &[(DVec3, DVec3)], dir: DVec3, off: f64, closed: bool) -> Vec<(DVec3, DVec3)> {
    let moved: Vec<(DVec3, DVec3)> = segs.iter().map(|&(a, b)| {
        let n = (b - a).cross(dir).normalize_or_zero() * off;
        (a + n, b + n)
    }).collect();
    if off == 0.0 {
        return moved;
    }
    // Where the line of `s` meets the line of `t` (closest point on s's line), if they cross.
    let meet = |s: (DVec3, DVec3), t: (DVec3, DVec3)| -> Option<DVec3> {
        let (r, q, w) = (s.1 - s.0, t.1 - t.0, t.0 - s.0);
        let (rr, rq, qq) = (r.dot(r), r.dot(q), q.dot(q));
        let den = rr * qq - rq * rq;
        if den.abs() <= 1e-12 * rr * qq {
            return None;
        }
        let u = (w.dot(r) * qq - w.dot(q) * rq) / den;
        Some(s.0 + r * u)
    };
    let n = moved.len();
    let mut out = moved.clone();
    for i in 0..n {
        let j = i + 1;
        if j == n && !closed {
            break;
        }
        let j = j % n;
        if let Some(p) = meet(moved[i], moved[j]) {
            out[i].1 = p;
            out[j].0 = p;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::commands::{prism_faces, pyramid_faces};

    fn count(v: &mut Vec<usize>) -> usize {
        raster::dedup(v);
        v.len()
    }

    fn p(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    #[test]
    fn motion05_pyramid_and_prism() {
        // 43_Motion05 (face mode, dp 0.01): GenCase draws 208 and 404 points.
        let lat = Lattice::new(0.01, None, DVec3::ZERO, DVec3::ONE, false);
        let m = MatrixState::default();
        let mut out = Vec::new();
        let base = [p(0.47, 0.47, 0.035), p(0.53, 0.47, 0.035), p(0.5, 0.75, 0.035)];
        faces_solid(&lat, &m, DrawMode::Face, &pyramid_faces(p(0.5, 0.5, 0.06), &base), 0, &mut out);
        assert_eq!(count(&mut out), 208);
        let mut out = Vec::new();
        let bot = [p(0.47, 0.47, 0.02), p(0.53, 0.47, 0.02), p(0.5, 0.94, 0.02)];
        let top = bot.map(|q| q + DVec3::Z * 0.01);
        faces_solid(&lat, &m, DrawMode::Face, &prism_faces(&bot, &top), 0, &mut out);
        assert_eq!(count(&mut out), 404);
    }

    #[test]
    fn slope_in_2d() {
        // 34_FlapBeachIrreg's beach prism with faces 1, 2, 6 and 7 masked: the slope and the
        // flat bottom only, no interior.
        let lat = Lattice::new(0.02, Some(DVec3::ZERO), p(-1.0, 0.0, -1.0), p(25.0, 0.0, 2.0), true);
        let bot = [p(19.0, -1.0, 1.0), p(9.0, -1.0, 0.0), p(-0.5, -1.0, 0.0), p(-0.5, -1.0, 0.0)];
        let top = bot.map(|q| q + DVec3::Y * 2.0);
        let mask = (1 << 1) | (1 << 2) | (1 << 6) | (1 << 7);
        let mut out = Vec::new();
        faces_solid(&lat, &MatrixState::default(), DrawMode::Full, &prism_faces(&bot, &top), mask, &mut out);
        // GenCase's block for this prism (mk 10) has 1126 points.
        let n = count(&mut out);
        assert_eq!(n, 1126);
    }

    #[test]
    fn closed_prism_full_is_solid() {
        // A unit cube as a prism at dp 0.1: 11^3 points.
        let lat = Lattice::new(0.1, Some(DVec3::ZERO), DVec3::splat(-1.0), DVec3::splat(2.0), false);
        let bot = [p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(1.0, 1.0, 0.0), p(0.0, 1.0, 0.0)];
        let top = bot.map(|q| q + DVec3::Z);
        let mut out = Vec::new();
        faces_solid(&lat, &MatrixState::default(), DrawMode::Full, &prism_faces(&bot, &top), 0, &mut out);
        assert_eq!(count(&mut out), 11 * 11 * 11);
        let mut out = Vec::new();
        faces_solid(&lat, &MatrixState::default(), DrawMode::Solid, &prism_faces(&bot, &top), 0, &mut out);
        assert_eq!(count(&mut out), 9 * 9 * 9);
    }

    /// The 12 triangles of the cube [lo, hi]^3, outward normals.
    fn cube(lo: f64, hi: f64) -> Vec<Tri> {
        let c = |i: u32| p(if i & 1 == 0 { lo } else { hi }, if i & 2 == 0 { lo } else { hi }, if i & 4 == 0 { lo } else { hi });
        let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        quads.iter().flat_map(|q| [[c(q[0]), c(q[1]), c(q[2])], [c(q[0]), c(q[2]), c(q[3])]]).collect()
    }

    #[test]
    fn mesh_autofill_fills_the_enclosed_cells() {
        // A closed cube mesh of side 10 dp: a shell without autofill, 11^3 points with it.
        let lat = Lattice::new(1.0, None, DVec3::splat(-5.0), DVec3::splat(25.0), false);
        let tris = cube(0.0, 10.0);
        let m = MatrixState::default();
        let mut shell = Vec::new();
        mesh(&lat, &m, DrawMode::Full, &tris, false, false, MeshDepth::default(), &mut shell);
        assert_eq!(count(&mut shell), 11 * 11 * 11 - 9 * 9 * 9);
        let mut full = Vec::new();
        mesh(&lat, &m, DrawMode::Full, &tris, true, false, MeshDepth::default(), &mut full);
        assert_eq!(count(&mut full), 11 * 11 * 11);
        assert!(enclosed(&lat, &[]).is_empty());
    }

    #[test]
    fn advanced_mesh_depth_bands() {
        // Signed distance inside a cube from 0.5 to 10.5 dp (no lattice point on the surface):
        // the lattice points 1..=10 are inside, at depth min(k - 0.5, 10.5 - k) per axis.
        let lat = Lattice::new(1.0, None, DVec3::splat(-5.0), DVec3::splat(25.0), false);
        let tris = cube(0.5, 10.5);
        let m = MatrixState::default();
        let run = |autofill: bool, depth: MeshDepth| {
            let mut v = Vec::new();
            advanced_mesh(&lat, &m, &tris, autofill, depth, &mut v);
            count(&mut v)
        };
        // autofill, no depth: every inside point (d >= 0).
        assert_eq!(run(true, MeshDepth::default()), 1000);
        // no autofill: 0 <= d <= 2, the points within 2 dp of a face (depth 0.5 and 1.5).
        assert_eq!(run(false, MeshDepth::default()), 1000 - 6 * 6 * 6);
        // depthmin 2 dp: d > 2 (depth 2.5 and more).
        assert_eq!(run(true, MeshDepth { min: Some(2.0), max: None }), 6 * 6 * 6);
        // 1 < d <= 3: depths 1.5 and 2.5.
        assert_eq!(run(true, MeshDepth { min: Some(1.0), max: Some(3.0) }), 8 * 8 * 8 - 4 * 4 * 4);
        // Non-finite bounds draw nothing rather than panic.
        assert_eq!(run(true, MeshDepth { min: Some(f64::NAN), max: None }), 0);
    }

    #[test]
    fn point_triangle_distance_regions() {
        let (a, b, c) = (p(0.0, 0.0, 0.0), p(4.0, 0.0, 0.0), p(0.0, 4.0, 0.0));
        assert_eq!(point_tri_dist2(p(1.0, 1.0, 3.0), a, b, c), 9.0);
        assert_eq!(point_tri_dist2(p(-3.0, -4.0, 0.0), a, b, c), 25.0);
        assert_eq!(point_tri_dist2(p(2.0, -1.0, 0.0), a, b, c), 1.0);
        assert!((point_tri_dist2(p(3.0, 3.0, 0.0), a, b, c) - 2.0).abs() < 1e-12);
        assert_eq!(point_tri_dist2(p(5.0, 0.0, 0.0), a, b, b), 1.0);
    }

    #[test]
    fn extrude_closed_square_is_a_box() {
        let lat = Lattice::new(0.1, Some(DVec3::ZERO), DVec3::splat(-1.0), DVec3::splat(2.0), false);
        let sq = [p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(1.0, 0.0, 1.0), p(0.0, 0.0, 1.0)];
        let mut out = Vec::new();
        extrude(&lat, &MatrixState::default(), DrawMode::Full, &sq, DVec3::Y, true, &[], &mut out);
        assert_eq!(count(&mut out), 11 * 11 * 11);
        let mut out = Vec::new();
        extrude(&lat, &MatrixState::default(), DrawMode::Full, &sq, DVec3::ZERO, false, &[0.0, 1.0], &mut out);
        assert!(out.is_empty());
    }
}

/// `drawbeach`: the profile (x-z points, y the half-width) extruded from -y to +y, drawn as
/// the prism of that polygon (faces 1 and 2 the y ends, side i+2 from point i to i+1, the
/// last side closing the profile). The corpus masks 1|2 and the closing side, which leaves
/// the profile itself, and both such cases (32_InletWaves2D, 36_DEMBowling) fit this.
pub fn beach(lat: &Lattice, mat: &MatrixState, mode: DrawMode, pts: &[DVec3], mask: u32, out: &mut Vec<usize>) {
    let bot: Vec<DVec3> = pts.iter().map(|p| DVec3::new(p.x, -p.y.abs(), p.z)).collect();
    let top: Vec<DVec3> = pts.iter().map(|p| DVec3::new(p.x, p.y.abs(), p.z)).collect();
    let faces = crate::case::commands::prism_faces(&bot, &top);
    faces_solid(lat, mat, mode, &faces, mask, out);
}
