//! Free particles of `drawcylinder` and `drawsphere` (GenCase's free drawing mode, see
//! [`super::freedraw`]): rings of points at their exact radii, not lattice cells.
//!
//! Rules read off GenCase v5.4 on single shapes at dp 0.5 and 0.1 (compat-tests/data/
//! gencase_probes/free_round, README there); every probe below matches to 1e-14 m:
//! - a length or radius `len` is cut into `n = ceil(len/dp)` equal intervals, except that
//!   one shorter than 0.75 dp is not cut at all (a tube of length 0.3 at dp 0.5 is one ring at
//!   its first point, one of 0.4 is two rings; a lid of radius 0.3 is its centre alone);
//! - a ring of radius `r` has `ceil(2 pi r/dp)` points, the first on the reference direction
//!   `e1` (radius 4 at dp 0.5: 51 points, 50.27 dp of circumference);
//! - a cylinder's reference direction is `u x y` when the axis `u` has an x component,
//!   `x x u` when it has none but a y component, and `+x` along +z (`-x` along -z): the 31
//!   axes probed (13 points a ring, so the vertex is unique) all fit;
//! - a lid is the rings `R*j/nr`, j = 0 (its centre) to nr; the tube is one ring of radius
//!   R at each of the `n + 1` points along the axis;
//! - draw mode face: lid at the first point (unless mask bit 1), the tube rings (unless bit
//!   4), lid at the second point (unless bit 2); full: a lid at every point along the axis;
//!   solid: the inner points along the axis only, each a lid without its outer ring;
//! - `<layers vdp>`: layer v is the cylinder with radius `R + v dp` and each end moved out
//!   by `v dp` (layers 1 and -1 of a cylinder of radius 1.6, length 2 at dp 0.5);
//! - a sphere of radius r has `m` latitude steps, m the smallest even number at least
//!   `pi r/dp`; latitude j = 0..=m sits at angle `j*((180/m)*(pi/180))` from the south pole
//!   and is a ring of radius `r sin(angle)` (so the south pole, of radius 0, has no point,
//!   and the north pole has one only when that product does not pass pi: m = 30, 50, 60 have
//!   none, as GenCase's output shows for radius 4.5 at dp 0.5 and 0.93901 at dp 0.1);
//! - sphere face: the shell r = R; full: the shells `R*j/nr`, j = 1..=nr, inner first;
//!   solid: those but the outer one (no point at the centre: its shell has m = 0);
//! - the points of a shape come in that order (lids and shells inner ring first, latitudes
//!   south to north), which matters because a later free particle closer than 0.75 dp
//!   removes an earlier one ([`super::freedraw::add`]).

use glam::DVec3;

use crate::case::commands::DrawMode;

/// Intervals a length is cut into (module doc).
fn intervals(len: f64, dp: f64) -> usize {
    if len < 0.75 * dp {
        0
    } else {
        (len / dp).ceil() as usize
    }
}

/// A ring of radius `r` about `c` in the plane of `e1`, `e2`, first point on `e1`.
fn ring(c: DVec3, e1: DVec3, e2: DVec3, r: f64, dp: f64, out: &mut Vec<DVec3>) {
    let n = (2.0 * std::f64::consts::PI * r / dp).ceil();
    if !(n >= 1.0) {
        return;
    }
    let n = n as usize;
    for k in 0..n {
        let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
        out.push(c + r * (a.cos() * e1 + a.sin() * e2));
    }
}

/// A disk of radius `big_r`: its centre and rings out to the rim, inner first; `rim` says
/// whether the outermost ring is drawn.
fn disk(c: DVec3, e1: DVec3, e2: DVec3, big_r: f64, dp: f64, rim: bool, out: &mut Vec<DVec3>) {
    let nr = intervals(big_r, dp);
    if nr == 0 {
        if rim {
            out.push(c);
        }
        return;
    }
    for j in 0..=nr {
        if j == nr && !rim {
            break;
        }
        if j == 0 {
            out.push(c);
        } else {
            ring(c, e1, e2, big_r * j as f64 / nr as f64, dp, out);
        }
    }
}

/// The cylinder's reference direction for its axis `u` (module doc).
pub fn reference(u: DVec3) -> DVec3 {
    if u.x != 0.0 {
        u.cross(DVec3::Y).normalize()
    } else if u.y != 0.0 {
        DVec3::X.cross(u).normalize()
    } else {
        DVec3::new(u.z.signum(), 0.0, 0.0)
    }
}

/// Which parts a cylinder's `mask` number leaves out: (lid at p1, lid at p2, tube).
pub fn masked_parts(mask: u32) -> (bool, bool, bool) {
    (mask & 1 != 0, mask & 2 != 0, mask & 4 != 0)
}

/// The free particles of a cylinder from `p1` to `p2` (already through the matrix).
#[allow(clippy::too_many_arguments)]
pub fn cylinder(p1: DVec3, p2: DVec3, radius: f64, mask: u32, layers: &[f64], mode: DrawMode, dp: f64, out: &mut Vec<DVec3>) {
    let d = p2 - p1;
    let len = d.length();
    if !(len > 0.0) {
        return;
    }
    let u = d / len;
    let e1 = reference(u);
    let e2 = u.cross(e1);
    let (no_lid1, no_lid2, no_tube) = masked_parts(mask);
    let layers: &[f64] = if layers.is_empty() { &[0.0] } else { layers };
    for &v in layers {
        let (a, b) = (p1 - u * (v * dp), p2 + u * (v * dp));
        let r = radius + v * dp;
        let l = len + 2.0 * v * dp;
        if r < 0.0 || l < 0.0 {
            continue;
        }
        let n = intervals(l, dp);
        let rows: Vec<DVec3> = (0..=n).map(|k| if n == 0 { a } else { a + (b - a) * (k as f64 / n as f64) }).collect();
        match mode {
            DrawMode::Full => {
                for &c in &rows {
                    disk(c, e1, e2, r, dp, true, out);
                }
            }
            DrawMode::Solid => {
                for &c in rows.iter().take(n).skip(1) {
                    disk(c, e1, e2, r, dp, false, out);
                }
            }
            _ => {
                if !no_lid1 {
                    disk(rows[0], e1, e2, r, dp, true, out);
                }
                if !no_tube {
                    for &c in &rows {
                        ring(c, e1, e2, r, dp, out);
                    }
                }
                if !no_lid2 {
                    disk(rows[n], e1, e2, r, dp, true, out);
                }
            }
        }
    }
}

/// One spherical shell of radius `r`, latitudes south to north (module doc).
fn shell(c: DVec3, r: f64, dp: f64, out: &mut Vec<DVec3>) {
    let m = 2.0 * (std::f64::consts::PI * r / (2.0 * dp)).ceil();
    if !(m >= 2.0) {
        return;
    }
    let step = (180.0 / m) * (std::f64::consts::PI / 180.0);
    for j in 0..=(m as usize) {
        let a = j as f64 * step;
        let z = c.z - r * a.cos();
        ring(DVec3::new(c.x, c.y, z), DVec3::X, DVec3::Y, r * a.sin(), dp, out);
    }
}

/// The free particles of a sphere (centre already through the matrix).
pub fn sphere(c: DVec3, radius: f64, layers: &[f64], mode: DrawMode, dp: f64, out: &mut Vec<DVec3>) {
    let layers: &[f64] = if layers.is_empty() { &[0.0] } else { layers };
    for &v in layers {
        let r = radius + v * dp;
        if !(r > 0.0) {
            continue;
        }
        match mode {
            DrawMode::Full | DrawMode::Solid => {
                let nr = intervals(r, dp);
                let last = if mode == DrawMode::Full { nr } else { nr.saturating_sub(1) };
                for j in 1..=last {
                    shell(c, r * j as f64 / nr as f64, dp, out);
                }
            }
            _ => shell(c, r, dp, out),
        }
    }
}

/// How far a point is from a drawn cylinder: from its solid (modes full and solid) or from
/// its unmasked lids and tube (face), over all its layers.
#[allow(clippy::too_many_arguments)]
pub fn cylinder_distance(q: DVec3, p1: DVec3, p2: DVec3, radius: f64, mask: u32, layers: &[f64], mode: DrawMode, dp: f64) -> f64 {
    let len = (p2 - p1).length();
    if !(len > 0.0) {
        return f64::INFINITY;
    }
    let u = (p2 - p1) / len;
    let (no_lid1, no_lid2, no_tube) = masked_parts(mask);
    let layers: &[f64] = if layers.is_empty() { &[0.0] } else { layers };
    let mut best = f64::INFINITY;
    for &v in layers {
        let r = radius + v * dp;
        let l = len + 2.0 * v * dp;
        if r < 0.0 || l < 0.0 {
            continue;
        }
        let w = q - (p1 - u * (v * dp));
        let s = w.dot(u);
        let d = (w - u * s).length();
        let past = if s < 0.0 { -s } else if s > l { s - l } else { 0.0 };
        let out_r = (d - r).max(0.0);
        let dist = match mode {
            DrawMode::Full | DrawMode::Solid => past.hypot(out_r),
            _ => {
                let mut m = f64::INFINITY;
                if !no_tube {
                    m = m.min((d - r).hypot(past));
                }
                if !no_lid1 {
                    m = m.min(s.hypot(out_r));
                }
                if !no_lid2 {
                    m = m.min((s - l).hypot(out_r));
                }
                m
            }
        };
        best = best.min(dist);
    }
    best
}

/// How far a point is from a drawn sphere (its ball in modes full and solid, its shell in
/// face).
pub fn sphere_distance(q: DVec3, c: DVec3, radius: f64, mode: DrawMode) -> f64 {
    let d = (q - c).length();
    match mode {
        DrawMode::Full | DrawMode::Solid => (d - radius).max(0.0),
        _ => (d - radius).abs(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// GenCase's positions of a probe (`id x y z` lines).
    fn probe(name: &str) -> Vec<DVec3> {
        let path = format!("{}/compat-tests/data/gencase_probes/free_round/{name}.txt", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        text.lines()
            .filter(|l| !l.is_empty())
            .map(|l| {
                let v: Vec<f64> = l.split_whitespace().skip(1).map(|s| s.parse().unwrap()).collect();
                DVec3::new(v[0], v[1], v[2])
            })
            .collect()
    }

    /// Overlap removal as freedraw::add does it (a later point within 0.75 dp removes an
    /// earlier one), on one shape.
    fn dedupe(pts: &[DVec3], dp: f64) -> Vec<DVec3> {
        (0..pts.len()).filter(|&i| !pts[i + 1..].iter().any(|q| (*q - pts[i]).length() < 0.75 * dp)).map(|i| pts[i]).collect()
    }

    fn assert_same(ours: &[DVec3], theirs: &[DVec3], what: &str) {
        assert_eq!(ours.len(), theirs.len(), "{what}: count");
        let far = |a: &[DVec3], b: &[DVec3]| a.iter().map(|p| b.iter().map(|q| (*p - *q).length()).fold(f64::MAX, f64::min)).fold(0.0, f64::max);
        let d = far(ours, theirs).max(far(theirs, ours));
        assert!(d < 1e-12, "{what}: largest distance {d:e}");
    }

    fn cyl(p1: DVec3, p2: DVec3, r: f64, mask: u32, layers: &[f64], mode: DrawMode) -> Vec<DVec3> {
        let mut out = Vec::new();
        cylinder(p1, p2, r, mask, layers, mode, 0.5, &mut out);
        dedupe(&out, 0.5)
    }

    #[test]
    fn cylinders_as_gencase_draws_them() {
        let z = DVec3::new(0.0, 0.0, 1.2);
        // Radius 1.1 (2.2 dp: rings 0.7333 dp apart, so the lid's centre and first ring go).
        assert_same(&cyl(DVec3::ZERO, z, 1.1, 0, &[], DrawMode::Face), &probe("cmz"), "face");
        assert_same(&cyl(DVec3::ZERO, z, 1.1, 1, &[], DrawMode::Face), &probe("cm1"), "mask 1");
        assert_same(&cyl(DVec3::ZERO, z, 1.1, 4, &[], DrawMode::Face), &probe("cm4"), "mask 4");
        assert_same(&cyl(DVec3::ZERO, z, 1.1, 0, &[], DrawMode::Full), &probe("f3full"), "full");
        assert_same(&cyl(DVec3::ZERO, z, 1.1, 0, &[], DrawMode::Solid), &probe("f3solid"), "solid");
        let oblique = cyl(DVec3::new(0.1, 0.2, 0.3), DVec3::new(1.1, 0.7, 1.5), 1.1, 0, &[], DrawMode::Face);
        assert_same(&oblique, &probe("co"), "oblique");
        let layered = cyl(DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0), 1.6, 0, &[0.0, -1.0], DrawMode::Face);
        assert_same(&layered, &probe("ly1"), "layers 0,-1");
        // Tubes too short to cut: 0.3 (0.6 dp) is one ring at p1; 0.6 (1.2 dp, three rings
        // 0.6 dp apart) keeps only the last.
        assert_same(&cyl(DVec3::ZERO, DVec3::new(0.3, 0.0, 0.0), 0.5, 3, &[], DrawMode::Face), &probe("L0.3"), "L 0.3");
        assert_same(&cyl(DVec3::ZERO, DVec3::new(0.6, 0.0, 0.0), 0.5, 3, &[], DrawMode::Face), &probe("L0.6"), "L 0.6");
    }

    #[test]
    fn reference_direction_follows_the_axis() {
        // The vertices GenCase put first on 13-point rings (probes ax, ayz, axyz, az, amz;
        // axyz reaches past the domain, so the whole-probe checks are axz and ayz).
        assert!((reference(DVec3::X) - DVec3::Z).length() < 1e-15);
        assert!((reference(DVec3::new(0.0, 1.0, 1.0).normalize()) - DVec3::new(0.0, -1.0, 1.0).normalize()).length() < 1e-15);
        assert!((reference(DVec3::new(1.0, 2.0, 3.0).normalize()) - DVec3::new(-3.0, 0.0, 1.0).normalize()).length() < 1e-15);
        assert_eq!(reference(DVec3::Z), DVec3::X);
        assert_eq!(reference(-DVec3::Z), -DVec3::X);
        for (name, axis) in [("axz", DVec3::new(1.0, 0.0, 1.0)), ("ayz", DVec3::new(0.0, 1.0, 1.0))] {
            assert_same(&cyl(DVec3::ZERO, axis, 1.0, 3, &[], DrawMode::Face), &probe(name), name);
        }
    }

    #[test]
    fn spheres_as_gencase_draws_them() {
        for (name, mode) in [("s3face", DrawMode::Face), ("s3full", DrawMode::Full), ("s3solid", DrawMode::Solid)] {
            let mut out = Vec::new();
            sphere(DVec3::ZERO, 1.1, &[], mode, 0.5, &mut out);
            assert_same(&dedupe(&out, 0.5), &probe(name), name);
        }
        // m = 30: no north pole (radius 0.93901 at dp 0.1, 1139 points).
        let mut out = Vec::new();
        sphere(DVec3::ZERO, 0.93901, &[], DrawMode::Face, 0.1, &mut out);
        assert_same(&dedupe(&out, 0.1), &probe("sp30"), "m 30");
    }
}
