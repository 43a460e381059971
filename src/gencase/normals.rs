//! GenCase's mDBC normals from a geometry (`<casedef><normals>`: `<norgeometry>`, or the
//! deprecated `<geometryfile>` + `<distanceh>` directly under `<normals>`): each boundary
//! particle's normal is the vector from it to the nearest point of the wall's surface, a mesh
//! of polygons that the case usually draws half a dp inside the outer boundary layer and
//! writes with `<shapeout>` (`[CaseName]_hdp_Actual.vtk`).
//!
//! Read off the real GenCase v5.4.354 on a 2D tank (three-layer walls, the surface an open
//! U of three quads; `compat-tests/tests/mdbc.rs`):
//! - a face serves the particles behind it, on the side opposite its normal (the right-hand
//!   normal of its vertex order), whose distance from the face's plane is at most
//!   D = `distanceh`·h and whose projection on that plane falls within D of the face (a
//!   corner particle 2.5 h from the corner point but 1.77 h from both planes gets its normal;
//!   with the polyline reversed only the 36 particles behind the reversed faces do, 399 of
//!   435 none; under a block on the floor, particles 2.47 h past the end of a floor face get
//!   none);
//! - the normal runs to the nearest point of the face, its edges and corners included (the
//!   corner particles' normals run to the corner point);
//! - every face's candidate counts ("computing 453 normals" for 435 particles: the 18 corner
//!   particles are behind two faces); the particle keeps the shortest, and where two faces
//!   are equally near at different points (inside a block, on the diagonal from its top
//!   corner) their vectors add up, so the normal runs to the corner; faces that share the
//!   nearest point (outside the tank's corner) give it once;
//! - a face reaches round an edge it shares with another face (the tank's corners) but not
//!   past a free one (corpus 25's open boxes: particles just past a blade's open end get
//!   nothing from it); a projection on the edge counts as inside;
//! - a face the particle lies squarely behind (its projection within the face, off the
//!   edges) wins over any face it only reaches at an edge, however near (the ends of 25's
//!   vane).
//!
//! Checked on the tank, the tank reversed and a block on its floor (every normal within 3e-8 m
//! of GenCase's) and on corpus 25's 3D vane, 22 shapes of boxes and cylinders (all 18,280
//! normals within 1e-9 m, `--test gencase_corpus`).
//!
//! English et al. (2022), Computational Particle Mechanics 9, describe the boundary surface
//! and ghost nodes these normals define.

use glam::DVec3;

/// Relative difference of two distances below which a particle is as near one face as the other.
const TIE: f64 = 1e-5;

/// A face of the surface: its vertices, unit normal and which of its edges (edge k runs
/// from vertex k to k+1) another face shares.
struct Face {
    v: Vec<DVec3>,
    n: DVec3,
    shared: Vec<bool>,
}

/// An edge by its two ends, either way round, to find the edges two faces share.
fn edge_key(a: DVec3, b: DVec3, tol: f64) -> ([i64; 3], [i64; 3]) {
    let q = |p: DVec3| (p / tol).round().as_i64vec3().to_array();
    let (ka, kb) = (q(a), q(b));
    if ka <= kb { (ka, kb) } else { (kb, ka) }
}

impl Face {
    /// Newell's normal, which is exact for planar polygons and defined for any vertex order.
    fn new(v: &[DVec3]) -> Option<Face> {
        let mut n = DVec3::ZERO;
        for (k, a) in v.iter().enumerate() {
            let b = v[(k + 1) % v.len()];
            n += DVec3::new((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
        }
        let len = n.length();
        (v.len() >= 3 && len > 0.0).then(|| Face { v: v.to_vec(), n: n / len, shared: vec![false; v.len()] })
    }

    /// The nearest point of the (convex, planar) face to `p`, how far outside the face the
    /// projection of `p` on its plane falls (0 inside) and whether it falls within the face,
    /// off its edges; or None when the projection falls outside an edge no other face shares
    /// (on it counts as inside): GenCase reaches round a corner of the surface but not past
    /// its free border.
    fn nearest(&self, p: DVec3, tol: f64) -> Option<(DVec3, f64, bool)> {
        let q = p - (p - self.v[0]).dot(self.n) * self.n;
        let m = self.v.len();
        let (mut inside, mut within) = (true, true);
        for k in 0..m {
            let (a, b) = (self.v[k], self.v[(k + 1) % m]);
            let side = (b - a).cross(q - a).dot(self.n) / (b - a).length();
            if side < -tol && !self.shared[k] {
                return None;
            }
            inside &= side >= 0.0;
            within &= side > tol;
        }
        if inside {
            return Some((q, 0.0, within));
        }
        let e = (0..m)
            .map(|k| {
                let (a, b) = (self.v[k], self.v[(k + 1) % m]);
                let ab = b - a;
                let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
                a + t * ab
            })
            .min_by(|x, y| x.distance_squared(p).total_cmp(&y.distance_squared(p)))
            .expect("a face has vertices");
        // The edge point nearest p is also the one nearest its projection q.
        Some((e, e.distance(q), false))
    }
}

/// What [`from_surface`] did, for GenCase's log lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tally {
    pub faces: usize,
    /// Particle-face candidates evaluated (GenCase's "computing N normals").
    pub evaluated: usize,
    /// Particles left without a normal.
    pub zero: usize,
}

/// The normals (particle → surface) of the particles at `pos` from the polygons `polys`, for
/// particles up to `dist` behind a face; zero for the others.
pub fn from_surface(polys: &[Vec<DVec3>], pos: &[[f64; 3]], dist: f64) -> (Vec<[f32; 3]>, Tally) {
    let mut faces: Vec<Face> = polys.iter().filter_map(|v| Face::new(v)).collect();
    // Edges and "on an edge" are judged to a millionth of the distance.
    let tol = 1e-6 * dist.max(1e-12);
    let mut uses: std::collections::HashMap<([i64; 3], [i64; 3]), u32> = std::collections::HashMap::new();
    let keys: Vec<Vec<_>> = faces.iter().map(|f| (0..f.v.len()).map(|k| edge_key(f.v[k], f.v[(k + 1) % f.v.len()], tol)).collect()).collect();
    keys.iter().flatten().for_each(|k| *uses.entry(*k).or_default() += 1);
    for (f, ks) in faces.iter_mut().zip(&keys) {
        f.shared = ks.iter().map(|k| uses[k] > 1).collect();
    }
    let pts: Vec<DVec3> = pos.iter().map(|p| DVec3::from_array(*p)).collect();
    // Buckets of particles on a grid of cell `dist`, so a face only visits the particles
    // near its box.
    let cell = dist.max(1e-12);
    let (lo, hi) = pts.iter().fold((DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)), |(a, b), p| (a.min(*p), b.max(*p)));
    let dims = if pts.is_empty() { [1, 1, 1] } else { ((hi - lo) / cell).floor().as_ivec3().to_array().map(|d| d.max(0) as usize + 1) };
    let key = |p: DVec3| -> [usize; 3] {
        let c = ((p - lo) / cell).floor();
        [0, 1, 2].map(|k| (c[k].max(0.0) as usize).min(dims[k] - 1))
    };
    let mut buckets: std::collections::HashMap<[usize; 3], Vec<u32>> = std::collections::HashMap::new();
    for (i, p) in pts.iter().enumerate() {
        buckets.entry(key(*p)).or_default().push(i as u32);
    }
    // Per particle: the shortest distance and the distinct vectors that are that short.
    let mut best: Vec<Option<(bool, f64, Vec<DVec3>)>> = vec![None; pts.len()];
    let mut evaluated = 0;
    for f in &faces {
        let (fl, fh) = f.v.iter().fold((DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)), |(a, b), p| (a.min(*p), b.max(*p)));
        let (a, b) = (key(fl - dist), key(fh + dist));
        for x in a[0]..=b[0] {
            for y in a[1]..=b[1] {
                for z in a[2]..=b[2] {
                    let Some(ids) = buckets.get(&[x, y, z]) else { continue };
                    for &i in ids {
                        let p = pts[i as usize];
                        let s = (p - f.v[0]).dot(f.n);
                        if !(s < 0.0 && -s <= dist) {
                            continue;
                        }
                        let Some((e, lateral, within)) = f.nearest(p, tol) else { continue };
                        if lateral > dist {
                            continue;
                        }
                        evaluated += 1;
                        let d = e - p;
                        let len = d.length();
                        let slot = &mut best[i as usize];
                        match slot {
                            // A face the particle lies squarely behind wins over one it only
                            // reaches at an edge, however near (the ends of corpus 25's vane).
                            Some((w, _, _)) if *w && !within => {}
                            Some((w, _, _)) if within && !*w => *slot = Some((within, len, vec![d])),
                            // Faces the particle is equally near at different points (inside
                            // a block, on the diagonal from its corner) add up, so the normal
                            // runs to the corner; faces that share the nearest point (outside
                            // a corner) give it once.
                            Some((_, l, ds)) if (len - *l).abs() <= TIE * *l => {
                                if ds.iter().all(|o| o.distance(d) > TIE * len) {
                                    ds.push(d);
                                }
                            }
                            Some((_, l, _)) if len >= *l => {}
                            _ => *slot = Some((within, len, vec![d])),
                        }
                    }
                }
            }
        }
    }
    let zero = best.iter().filter(|b| b.is_none()).count();
    let nor = best
        .iter()
        .map(|b| {
            b.as_ref().map_or([0.0; 3], |(_, _, ds)| {
                let d: DVec3 = ds.iter().sum();
                [d.x as f32, d.y as f32, d.z as f32]
            })
        })
        .collect();
    (nor, Tally { faces: faces.len(), evaluated, zero })
}

#[cfg(test)]
mod tests {
    use super::*;

    const U: [(f64, f64); 4] = [(0.005, 0.5), (0.005, 0.005), (0.595, 0.005), (0.595, 0.5)];

    /// The U of quads of the compat test's tank (x = 0.005 and 0.595, z = 0.005, extruded in
    /// y) in the vertex order GenCase's `<drawextrude>` gives them.
    fn u_surface(reversed: bool) -> Vec<Vec<DVec3>> {
        let mut line = U.to_vec();
        if reversed {
            line.reverse();
        }
        extrude(&line)
    }

    fn extrude(line: &[(f64, f64)]) -> Vec<Vec<DVec3>> {
        line.windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                vec![DVec3::new(a.0, -0.1, a.1), DVec3::new(b.0, -0.1, b.1), DVec3::new(b.0, 0.1, b.1), DVec3::new(a.0, 0.1, a.1)]
            })
            .collect()
    }

    /// The tank's three-layer walls at dp 0.01.
    fn walls() -> Vec<[f64; 3]> {
        let mut p = Vec::new();
        for i in -2..=62 {
            for k in -2..=0 {
                p.push([i as f64 * 0.01, 0.0, k as f64 * 0.01]);
            }
        }
        for k in 1..=40 {
            for i in [-2, -1, 0, 60, 61, 62] {
                p.push([i as f64 * 0.01, 0.0, k as f64 * 0.01]);
            }
        }
        p
    }

    #[test]
    fn tank_normals_as_gencase_gives_them() {
        let h = 0.0141421;
        let pos = walls();
        let (nor, t) = from_surface(&u_surface(false), &pos, 2.0 * h);
        println!("{t:?}");
        // GenCase: "Evaluating 435 particles with 3 shapes", "computing 453 normals", none zero.
        assert_eq!((pos.len(), t.faces, t.evaluated, t.zero), (435, 3, 453, 0));
        let at = |x: f64, z: f64| nor[pos.iter().position(|p| (p[0] - x).abs() < 1e-9 && (p[2] - z).abs() < 1e-9).unwrap()];
        let close = |a: [f32; 3], b: [f32; 3]| (0..3).all(|k| (a[k] - b[k]).abs() < 1e-7);
        assert!(close(at(-0.02, -0.02), [0.025, 0.0, 0.025]), "a corner particle runs to the corner point");
        assert!(close(at(0.3, -0.01), [0.0, 0.0, 0.015]));
        assert!(close(at(0.62, 0.2), [-0.025, 0.0, 0.0]));
        // Reversed, the faces turn their backs to the fluid: GenCase gives 36 normals.
        let (nor, t) = from_surface(&u_surface(true), &pos, 2.0 * h);
        assert_eq!((t.evaluated, t.zero), (36, 399));
        assert!(close(nor[pos.iter().position(|p| p[0] == -0.02 && (p[2] - 0.03).abs() < 1e-9).unwrap()], [0.025, 0.0, -0.025]));
    }

    /// The rules corpus 25's vane shows (GenCase's BoundNor there, 1,994 normals, all met):
    /// past a free edge (no other face shares it) a face gives no normal, on it it does, and a
    /// face the particle lies squarely behind wins over a nearer one it only reaches at an edge.
    #[test]
    fn free_edges_and_square_faces_as_gencase_has_them() {
        let quad = |z: f64, x0: f64, x1: f64| vec![DVec3::new(x0, -0.1, z), DVec3::new(x1, -0.1, z), DVec3::new(x1, 0.1, z), DVec3::new(x0, 0.1, z)];
        // One floor face from x = 0 to 1, its normal up; particles under it.
        let floor = vec![quad(0.0, 0.0, 1.0)];
        let (nor, _) = from_surface(&floor, &[[1.001, 0.0, -0.01], [1.0, 0.0, -0.01], [0.5, 0.0, -0.01]], 0.03);
        assert_eq!(nor[0], [0.0; 3], "past the free edge: none");
        assert!((nor[1][2] - 0.01).abs() < 1e-7 && (nor[2][2] - 0.01).abs() < 1e-7, "on the edge and inside: up");
        // A second face 0.025 above it, squarely over it; the floor is nearer (0.01) but
        // reached only at its edge.
        let roof = quad(0.015, 0.0, 2.0);
        let (nor, _) = from_surface(&[floor[0].clone(), roof], &[[1.0, 0.0, -0.01]], 0.03);
        assert!((nor[0][2] - 0.025).abs() < 1e-7, "the square face wins: {:?}", nor[0]);
    }

    /// A solid block on the tank's floor (x = 0.25 ... 0.35, z = 0.01 ... 0.10), the surface
    /// running over it half a dp out. GenCase v5.4.354 on this case: "Evaluating 545
    /// particles with 7 shapes", "computing 549 normals", 50 zero; every normal rsph gives
    /// here was compared with its BoundNor (largest difference 3e-8 m).
    #[test]
    fn block_normals_as_gencase_gives_them() {
        let h = 0.0141421;
        let mut pos = walls();
        for i in 25..=35 {
            for k in 1..=10 {
                pos.push([i as f64 * 0.01, 0.0, k as f64 * 0.01]);
            }
        }
        let line = [U[0], U[1], (0.245, 0.005), (0.245, 0.105), (0.355, 0.105), (0.355, 0.005), U[2], U[3]];
        let (nor, t) = from_surface(&extrude(&line), &pos, 2.0 * h);
        assert_eq!((pos.len(), t.faces, t.evaluated, t.zero), (545, 7, 549, 50));
        let at = |x: f64, z: f64| nor[pos.iter().position(|p| (p[0] - x).abs() < 1e-9 && (p[2] - z).abs() < 1e-9).unwrap()];
        let close = |a: [f32; 3], b: [f32; 3]| (0..3).all(|k| (a[k] - b[k]).abs() < 1e-7);
        // Inside the block on the diagonal from its top corner both faces are 0.015 m away:
        // the two vectors add up.
        assert!(close(at(0.26, 0.09), [-0.015, 0.0, 0.015]));
        // Under the block, past the end of the floor faces: none.
        assert_eq!(at(0.30, -0.01), [0.0; 3]);
        // Outside the tank's corner both faces share the corner point: it counts once.
        assert!(close(at(-0.02, -0.02), [0.025, 0.0, 0.025]));
    }
}
