//! `drawbox`: solid boxes and box faces (`<boxfill>`), with `<layers>`.
//!
//! An axis-aligned box covers the lattice points inside its closed bounds; a face is the
//! first (or last) lattice plane inside the box on that axis. Under a rotation, the box is
//! drawn as six snapped quadrilaterals with the triangle rule (see `rotated_box`).

use glam::DVec3;

use super::lattice::Lattice;
use super::solid;
use super::transform::MatrixState;
use crate::case::commands::{BoxFill, DrawMode};

#[allow(clippy::too_many_arguments)]
pub fn draw_box(
    lat: &Lattice,
    mat: &MatrixState,
    mode: DrawMode,
    fill: BoxFill,
    min: DVec3,
    max: DVec3,
    layers: &[f64],
    out: &mut Vec<usize>,
) {
    if layers.is_empty() {
        one_box(lat, mat, mode, fill, min, max, out);
    } else {
        // Each layer redraws the box grown (positive) or shrunk (negative) by v*dp.
        for &v in layers {
            let d = DVec3::splat(v * lat.dp);
            let (lo, hi) = (min - d, max + d);
            if lo.cmple(hi).all() {
                one_box(lat, mat, mode, fill, lo, hi, out);
            }
        }
    }
}

fn one_box(lat: &Lattice, mat: &MatrixState, mode: DrawMode, fill: BoxFill, min: DVec3, max: DVec3, out: &mut Vec<usize>) {
    if mat.is_axis_aligned() {
        let a = mat.point(min);
        let b = mat.point(max);
        aligned_box(lat, mode, fill, a.min(b), a.max(b), out);
    } else {
        rotated_box(lat, mat, fill, min, max, out);
    }
}

/// A solid box (`<boxfill>solid`) in the draw mode: `full` every lattice point of its bounds,
/// `solid` those off its outer planes, `face` those on them (the real GenCase v5.4: a
/// 1 x 0.3 box at dp 0.05 in 2D is 21 x 7 points full, 19 x 5 solid, the 52 of its outline
/// face; its bounds snapped to the lattice first, as a box 0.01-0.99 gives the same points).
/// In 2D y has no outer planes.
fn aligned_box(lat: &Lattice, mode: DrawMode, fill: BoxFill, min: DVec3, max: DVec3, out: &mut Vec<usize>) {
    let Some(r) = lat.box_cells(min, max) else { return };
    let mut push_range = |rx: (usize, usize), ry: (usize, usize), rz: (usize, usize)| {
        for k in rz.0..=rz.1 {
            for j in ry.0..=ry.1 {
                for i in rx.0..=rx.1 {
                    out.push(lat.index(i, j, k));
                }
            }
        }
    };
    if fill.solid {
        let outer = |ax: usize| !(ax == 1 && lat.data2d);
        match mode {
            DrawMode::Solid => {
                let inner = |ax: usize| if outer(ax) { (r[ax].0 + 1, r[ax].1.saturating_sub(1)) } else { r[ax] };
                let (ix, iy, iz) = (inner(0), inner(1), inner(2));
                if ix.0 <= ix.1 && iy.0 <= iy.1 && iz.0 <= iz.1 {
                    push_range(ix, iy, iz);
                }
            }
            DrawMode::Face => {
                for k in r[2].0..=r[2].1 {
                    for j in r[1].0..=r[1].1 {
                        for i in r[0].0..=r[0].1 {
                            let on = |ax: usize, c: usize| outer(ax) && (c == r[ax].0 || c == r[ax].1);
                            if on(0, i) || on(1, j) || on(2, k) {
                                out.push(lat.index(i, j, k));
                            }
                        }
                    }
                }
            }
            // Wire is refused before drawing (`rasterise`).
            DrawMode::Full | DrawMode::Wire => push_range(r[0], r[1], r[2]),
        }
        return;
    }
    // A face is drawn only where its plane is inside the lattice: a box reaching past the
    // domain keeps its other faces but not the clipped one (corpus 16's `all^top` tank).
    let plane = |ax: usize, v: f64| -> Option<(usize, usize)> {
        let k = lat.snap(ax, v);
        (k >= 0.0 && k < lat.n[ax] as f64).then_some((k as usize, k as usize))
    };
    // In 2D, faces normal to y are not drawn (they would cover the whole rectangle).
    let y_faces = !lat.data2d;
    let faces: [(bool, usize, f64); 6] = [
        (fill.bottom, 2, min.z),
        (fill.top, 2, max.z),
        (fill.left, 0, min.x),
        (fill.right, 0, max.x),
        (fill.front && y_faces, 1, min.y),
        (fill.back && y_faces, 1, max.y),
    ];
    for (on, ax, v) in faces {
        if !on {
            continue;
        }
        if let Some(p) = plane(ax, v) {
            let mut rr = r;
            rr[ax] = p;
            // In 3D a face that collapses to a line of cells (one of its in-plane ranges a
            // single cell, the other longer) is not drawn; a face collapsed to one cell is.
            // 43_Motion05's `central` box (0.5 x 0.5 x 6.2 dp, `all`, face mode) is a column
            // x = y = 50, z = 0..6, of which GenCase keeps only (50, 50, 0) — its bottom
            // face, the top cell being drawn over by the pyramid — not z = 1 or 5, which the
            // side faces (lines) would give. 2D faces are lines by nature and are drawn.
            if !lat.data2d {
                let spans: Vec<usize> = (0..3).filter(|&a| a != ax).map(|a| rr[a].1 - rr[a].0).collect();
                if spans.iter().filter(|&&s| s == 0).count() == 1 {
                    continue;
                }
            }
            push_range(rr[0], rr[1], rr[2]);
        }
    }
}

/// A box under a rotation is drawn like a solid of six quadrilateral faces (bottom, top,
/// left, right, front, back): corners through the matrix, snapped to the lattice, then the
/// triangle rule of [`super::raster::triangle_surface`] (0.6 dp from the plane and the edges).
/// A `solid` box is the closed solid (faces and interior); otherwise only the listed faces are
/// drawn, as open surfaces. Evidence: 43_Motion05's twelve 1 x 3 x 0.5 dp "hour" boxes
/// (face mode, `all`, rotated in 30 degree steps about the clock's axis) are GenCase's 160
/// points with this rule, where a local-frame test within half a dp of each face gives 124.
fn rotated_box(lat: &Lattice, mat: &MatrixState, fill: BoxFill, min: DVec3, max: DVec3, out: &mut Vec<usize>) {
    let corner = |c: [usize; 3]| DVec3::new([min.x, max.x][c[0]], [min.y, max.y][c[1]], [min.z, max.z][c[2]]);
    let quad = |q: [[usize; 3]; 4]| q.iter().map(|&c| corner(c)).collect::<Vec<DVec3>>();
    let faces = vec![
        quad([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]),
        quad([[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]),
        quad([[0, 0, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1]]),
        quad([[1, 0, 0], [1, 1, 0], [1, 1, 1], [1, 0, 1]]),
        quad([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]]),
        quad([[0, 1, 0], [1, 1, 0], [1, 1, 1], [0, 1, 1]]),
    ];
    if fill.solid {
        solid::faces_solid(lat, mat, DrawMode::Full, &faces, 0, out);
        return;
    }
    // In 2D the faces normal to y are not drawn, as for axis-aligned boxes.
    let y_faces = !lat.data2d;
    let shown = [fill.bottom, fill.top, fill.left, fill.right, fill.front && y_faces, fill.back && y_faces];
    // Face i (from 1) is hidden by bit i of the mask.
    let mask = shown.iter().enumerate().filter(|(_, on)| !**on).fold(0u32, |m, (i, _)| m | 1 << (i + 1));
    solid::faces_solid(lat, mat, DrawMode::Face, &faces, mask, out);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lat2d() -> Lattice {
        Lattice::new(0.01, Some(DVec3::ZERO), DVec3::new(-1.0, 0.0, -1.0), DVec3::new(4.5, 0.0, 3.5), true)
    }

    #[test]
    fn open_tank_counts() {
        // CaseDambreakVal2D's tank: 401 bottom + 2 x 300 walls = 1001 particles (GenCase).
        let lat = lat2d();
        let fill = BoxFill { bottom: true, left: true, right: true, front: true, back: true, ..Default::default() };
        let mut out = Vec::new();
        draw_box(&lat, &MatrixState::default(), DrawMode::Full, fill, DVec3::new(0.0, -1.0, 0.0), DVec3::new(4.0, 1.0, 3.0), &[], &mut out);
        out.sort();
        out.dedup();
        assert_eq!(out.len(), 1001);
    }

    #[test]
    fn thin_column_keeps_its_end_faces_only() {
        // 43_Motion05's `central` box: 0.5 x 0.5 dp across, so x and y snap to one cell; its
        // side faces are lines and are not drawn, the bottom and top cells are.
        let lat = Lattice::new(0.01, None, DVec3::ZERO, DVec3::ONE, false);
        let fill = BoxFill { bottom: true, top: true, left: true, right: true, front: true, back: true, ..Default::default() };
        let mut out = Vec::new();
        draw_box(&lat, &MatrixState::default(), DrawMode::Full, fill, DVec3::new(0.4975, 0.4975, 0.0), DVec3::new(0.5025, 0.5025, 0.062), &[], &mut out);
        out.sort();
        out.dedup();
        assert_eq!(out, vec![lat.index(50, 50, 0), lat.index(50, 50, 6)]);
        // A plate (one degenerate axis) is unchanged: its bottom and top faces cover it.
        let mut out = Vec::new();
        draw_box(&lat, &MatrixState::default(), DrawMode::Full, fill, DVec3::new(0.1, 0.1, 0.5), DVec3::new(0.2, 0.3, 0.5), &[], &mut out);
        out.sort();
        out.dedup();
        assert_eq!(out.len(), 11 * 21);
    }

    #[test]
    fn rotated_clock_boxes_are_gencases_160() {
        // 43_Motion05's twelve "hour" boxes (face mode, `all`) under rotateline steps of 30
        // degrees: 160 distinct points in GenCase (mk 11; none is drawn over later).
        let lat = Lattice::new(0.01, None, DVec3::ZERO, DVec3::ONE, false);
        let mut m = MatrixState::default();
        let all = BoxFill { bottom: true, top: true, left: true, right: true, front: true, back: true, ..Default::default() };
        let mut out = Vec::new();
        for _ in 0..12 {
            let min = DVec3::new(0.495, 0.96, 0.02);
            draw_box(&lat, &m, DrawMode::Full, all, min, min + DVec3::new(0.01, 0.03, 0.005), &[], &mut out);
            m.apply(&crate::case::commands::Transform::RotateLine { ang: 30.0, p1: DVec3::new(0.5, 0.5, 0.0), p2: DVec3::new(0.5, 0.5, 1.0) })
                .unwrap();
        }
        out.sort();
        out.dedup();
        assert_eq!(out.len(), 160);
        // The 180-degree box sits at x cells 50..=51 (its half-cell corners rounded up by the
        // matrix noise, as in GenCase's bi4), not 49..=50.
        assert!(out.contains(&lat.index(51, 2, 2)) && !out.contains(&lat.index(49, 2, 2)));
    }

    #[test]
    fn rotated_box_matches_aligned_for_quarter_turn() {
        let lat = Lattice::new(0.1, None, DVec3::splat(-2.0), DVec3::splat(2.0), false);
        let mut m = MatrixState::default();
        m.apply(&crate::case::commands::Transform::Rotate { ang: 90.0, axis: DVec3::Z }).unwrap();
        let fill = BoxFill { solid: true, ..Default::default() };
        let (mut a, mut b) = (Vec::new(), Vec::new());
        draw_box(&lat, &m, DrawMode::Full, fill, DVec3::ZERO, DVec3::new(1.0, 0.5, 0.3), &[], &mut a);
        // GenCase's quarter turn about +z takes (x, y) to (y, -x).
        draw_box(&lat, &MatrixState::default(), DrawMode::Full, fill, DVec3::new(0.0, -1.0, 0.0), DVec3::new(0.5, 0.0, 0.3), &[], &mut b);
        a.sort();
        a.dedup();
        b.sort();
        b.dedup();
        assert_eq!(a, b);
    }
}
