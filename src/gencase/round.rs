//! Round shapes: `drawcylinder` and `drawsphere`.
//!
//! Rules, inferred from GenCase v5.4's output on the corpus (lattice units, dp = 1):
//! - the centre / axis ends are snapped to the lattice like every vertex, and the radius is
//!   rounded to a whole number of dp: r = 0.025 at dp 0.05 (15_ChronoDemolisher) draws a ring
//!   of 8 points per slice, which only radius 1 gives; 51_RZFlowCylinder3D (r = 3.75 dp) and
//!   25_INLVaneShear (r = 19.83 and 20.83 dp) fit radii 4, 20 and 21 and no unrounded radius;
//! - a surface is the lattice points within 0.6 dp of it: the tube is `|d - R| <= 0.6` (25:
//!   d = 20.396 out and 20.518 in for R = 21), a cover is the disk `d <= R + 0.6` in the
//!   end plane (36_DEMBowling's 2D disk of R = 25: 25.554 in, 25.612 out);
//! - `full` is everything within R + 0.6 between the end planes; a shape with masked parts is
//!   open and draws only its remaining surfaces (as prisms do);
//! - `solid` is everything within R itself, ends included: a sphere of R = 4 dp gives the
//!   257 lattice points of that ball in 3D and 49 in 2D, a cylinder of R = 4 and length 6 its 7
//!   slices of 49 (probes compat-tests/data/gencase_probes/round_solid: the real GenCase's
//!   S3solid, C3solid, S2solid, C2solid; rsph had the full shape less its surface shell, 171,
//!   185 and 37);
//! - `<layers vdp="...">`: layer v is the shape grown by v dp (radius R + v and, for a
//!   cylinder, each end moved out by v): 25's cylinder with layers 0,1 has covers on two
//!   consecutive planes at each end.
//!
//! A cylinder's mask is a number whose bits 1, 2 and 4 leave out the cover at the first
//! point, the cover at the second point and the tube (probes free_round/lm*; the corpus only
//! masks cover 1).

use glam::DVec3;

use super::lattice::Lattice;
use super::raster::{Grid, FACE_TOL};
use super::transform::MatrixState;
use crate::case::commands::DrawMode;

/// Radius of a shape in lattice units after the current matrix (its scale along a direction
/// perpendicular to `axis`), rounded to whole dp.
pub fn radius_units(lat: &Lattice, mat: &MatrixState, r: f64, axis: DVec3) -> f64 {
    let perp = if axis.length_squared() > 0.0 { axis.normalize().any_orthonormal_vector() } else { DVec3::X };
    let s = mat.current.transform_vector3(perp).length();
    let s = if s.is_finite() && s > 0.0 { s } else { 1.0 };
    (r.abs() * s / lat.dp).round()
}

fn layer_list(layers: &[f64]) -> Vec<f64> {
    if layers.is_empty() {
        vec![0.0]
    } else {
        layers.to_vec()
    }
}

#[allow(clippy::too_many_arguments)]
pub fn cylinder(
    lat: &Lattice,
    mat: &MatrixState,
    mode: DrawMode,
    p1: DVec3,
    p2: DVec3,
    r: f64,
    mask: u32,
    layers: &[f64],
    out: &mut Vec<usize>,
) {
    let g = Grid::new(lat);
    let a0 = g.snap_shape(mat, p1);
    let b0 = g.snap_shape(mat, p2);
    let e = b0 - a0;
    let len0 = e.length();
    if !len0.is_finite() || !r.is_finite() {
        return;
    }
    let u = if len0 > 0.0 { e / len0 } else { DVec3::Y };
    let r0 = radius_units(lat, mat, r, p2 - p1);
    // The mask is one number (bits 1, 2, 4: lid at p1, lid at p2, tube), which the case
    // reader keeps as the bit 1 << number (probes lm*: at dp 0.1 a face cylinder of radius
    // 0.5 and length 1 has 518 points, 457 with mask 1 or 2, 150 with mask 4, 518 with 8).
    let number = (0..32).filter(|v| mask & (1 << v) != 0).fold(0, |a, v| a | v);
    let (no1, no2, no_tube) = super::free_round::masked_parts(number);
    let (cover1, cover2, tube) = (!no1, !no2, !no_tube);
    let closed = cover1 && cover2 && tube;
    let t = FACE_TOL;
    for v in layer_list(layers) {
        let rr = r0 + v;
        if rr < 0.0 {
            continue;
        }
        let a = a0 - u * v;
        let len = len0 + 2.0 * v;
        if len < 0.0 {
            continue;
        }
        let reach = rr + t + 1.0;
        let b = a + u * len;
        let Some(cv) = g.cover(a.min(b) - DVec3::splat(reach), a.max(b) + DVec3::splat(reach)) else { continue };
        for kz in cv[2].0..=cv[2].1 {
            for ky in cv[1].0..=cv[1].1 {
                for kx in cv[0].0..=cv[0].1 {
                    let p = DVec3::new(kx as f64, ky as f64, kz as f64);
                    let w = p - a;
                    let s = w.dot(u);
                    let d = (w - u * s).length();
                    // Distance past the ends along the axis (0 between the end planes).
                    let past = if s < 0.0 { -s } else if s > len { s - len } else { 0.0 };
                    let hit = match mode {
                        DrawMode::Full if closed => past <= t + 1e-9 && d <= rr + t + 1e-9,
                        DrawMode::Solid => closed && s >= -1e-9 && s <= len + 1e-9 && d <= rr + 1e-9,
                        DrawMode::Wire => {
                            let ring = (d - rr).abs() <= t + 1e-9;
                            ring && ((cover1 && s.abs() <= t + 1e-9) || (cover2 && (s - len).abs() <= t + 1e-9))
                        }
                        _ => {
                            let tube_hit = tube && ((d - rr).powi(2) + past * past).sqrt() <= t + 1e-9;
                            let out_r = (d - rr).max(0.0);
                            let cov = |h: f64| (h * h + out_r * out_r).sqrt() <= t + 1e-9;
                            tube_hit || (cover1 && cov(s)) || (cover2 && cov(s - len))
                        }
                    };
                    if hit {
                        if let Some(i) = g.cell([kx, ky, kz]) {
                            out.push(i);
                        }
                    }
                }
            }
        }
    }
}

pub fn sphere(lat: &Lattice, mat: &MatrixState, mode: DrawMode, c: DVec3, r: f64, layers: &[f64], out: &mut Vec<usize>) {
    let g = Grid::new(lat);
    let c0 = g.snap_shape(mat, c);
    if !c0.is_finite() || !r.is_finite() {
        return;
    }
    let r0 = radius_units(lat, mat, r, DVec3::Z);
    let t = FACE_TOL;
    for v in layer_list(layers) {
        let rr = r0 + v;
        if rr < 0.0 {
            continue;
        }
        let reach = DVec3::splat(rr + t + 1.0);
        let Some(cv) = g.cover(c0 - reach, c0 + reach) else { continue };
        for kz in cv[2].0..=cv[2].1 {
            for ky in cv[1].0..=cv[1].1 {
                for kx in cv[0].0..=cv[0].1 {
                    let d = (DVec3::new(kx as f64, ky as f64, kz as f64) - c0).length();
                    let hit = match mode {
                        DrawMode::Full => d <= rr + t + 1e-9,
                        DrawMode::Solid => d <= rr + 1e-9,
                        DrawMode::Face | DrawMode::Wire => (d - rr).abs() <= t + 1e-9,
                    };
                    if hit {
                        if let Some(i) = g.cell([kx, ky, kz]) {
                            out.push(i);
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count(v: &mut Vec<usize>) -> usize {
        super::super::raster::dedup(v);
        v.len()
    }

    #[test]
    fn sphere_count_near_volume() {
        // Full sphere of radius 10 dp: everything within 10.6 dp, about 4/3 pi 10.6^3 points.
        let lat = Lattice::new(0.1, None, DVec3::splat(-2.0), DVec3::splat(2.0), false);
        let mut out = Vec::new();
        sphere(&lat, &MatrixState::default(), DrawMode::Full, DVec3::ZERO, 1.0, &[], &mut out);
        let n = count(&mut out) as f64;
        let v = 4.0 / 3.0 * std::f64::consts::PI * 10.6f64.powi(3);
        assert!((n - v).abs() < 0.02 * v, "{n} vs {v}");
    }

    #[test]
    fn thin_cylinder_ring_of_eight() {
        // 15_ChronoDemolisher: r = 0.5 dp rounds to 1; face mode with cover 1 masked draws the
        // 8-point ring on 21 slices plus the centre of the remaining cover.
        let lat = Lattice::new(0.05, None, DVec3::splat(-0.5), DVec3::new(2.0, 0.5, 0.5), false);
        let mut out = Vec::new();
        cylinder(&lat, &MatrixState::default(), DrawMode::Full, DVec3::ZERO, DVec3::X, 0.025, 1 << 1, &[], &mut out);
        assert_eq!(count(&mut out), 8 * 21 + 1);
    }

    #[test]
    fn disk_in_2d() {
        // 36_DEMBowling: a full cylinder of radius 25 dp across the 2D plane is GenCase's
        // 2061-point disk.
        let lat = Lattice::new(0.01, None, DVec3::new(0.0, 1.0, -0.02), DVec3::new(4.3, 1.0, 6.0), true);
        let mut out = Vec::new();
        cylinder(&lat, &MatrixState::default(), DrawMode::Full, DVec3::new(0.3, 0.0, 1.4), DVec3::new(0.3, 2.0, 1.4), 0.25, 0, &[], &mut out);
        assert_eq!(count(&mut out), 2061);
    }

    #[test]
    fn cylinder_layers_grow_the_ends() {
        // Two layers (0, 1) of a face cylinder along z: covers on planes 0 and -1 at the bottom.
        let lat = Lattice::new(1.0, None, DVec3::splat(-30.0), DVec3::splat(30.0), false);
        let mut out = Vec::new();
        cylinder(&lat, &MatrixState::default(), DrawMode::Face, DVec3::ZERO, DVec3::new(0.0, 0.0, 10.0), 5.0, 0, &[0.0, 1.0], &mut out);
        let zs: std::collections::BTreeSet<usize> = out.iter().map(|&i| lat.coords(i)[2]).collect();
        assert_eq!(zs.iter().next().map(|z| *z as i64 - 30), Some(-1));
        assert_eq!(zs.iter().last().map(|z| *z as i64 - 30), Some(11));
    }

    #[test]
    fn odd_input_does_not_panic() {
        let lat = Lattice::new(0.1, None, DVec3::splat(-1.0), DVec3::splat(1.0), false);
        let m = MatrixState::default();
        let mut out = Vec::new();
        cylinder(&lat, &m, DrawMode::Full, DVec3::ZERO, DVec3::ZERO, 0.0, 0, &[], &mut out);
        cylinder(&lat, &m, DrawMode::Face, DVec3::ZERO, DVec3::X, f64::NAN, 0, &[], &mut out);
        cylinder(&lat, &m, DrawMode::Face, DVec3::splat(-1e12), DVec3::splat(1e12), 1e12, 0, &[-1.0, 2.0], &mut out);
        sphere(&lat, &m, DrawMode::Face, DVec3::ZERO, 0.0, &[-3.0], &mut out);
        sphere(&lat, &m, DrawMode::Solid, DVec3::splat(f64::INFINITY), 1.0, &[], &mut out);
    }
}
