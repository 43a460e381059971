//! Flood fills (`fillbox`, `fillpoint`, `fillvoidpoint`) and re-typing (`redraw`,
//! `redrawbox`).

use glam::DVec3;

use super::lattice::{Canvas, CellMk, Lattice};
use super::transform::MatrixState;
use crate::case::commands::{CellClass, FillModes, MkSel};

fn class_ok(c: &Canvas, code: u16, modes: FillModes) -> bool {
    match c.mk_of(code) {
        None => modes.void,
        Some(CellMk::Fluid(m)) => modes.fluid && modes.only_fluid.map_or(true, |w| w == m),
        Some(CellMk::Bound(m)) => modes.bound && modes.only_bound.map_or(true, |w| w == m),
    }
}

/// Cells reached from `seed` through cells of the allowed classes (face neighbours only),
/// inside `bounds` ([`near_box_range`]) when given. The seed and bounds follow the current
/// transform.
pub fn flood(c: &Canvas, mat: &MatrixState, seed: DVec3, modes: FillModes, bounds: Option<(DVec3, DVec3)>, full: bool) -> Vec<usize> {
    let lat = &c.lat;
    let range = match bounds {
        Some((lo, hi)) => match near_box_range(lat, mat, lo, hi, full) {
            Some(r) => r,
            None => return Vec::new(),
        },
        None => [(0, lat.n[0] - 1), (0, lat.n[1] - 1), (0, lat.n[2] - 1)],
    };
    let Some(s) = lat.nearest(mat.point(seed)) else { return Vec::new() };
    let inside = |p: [usize; 3]| (0..3).all(|a| p[a] >= range[a].0 && p[a] <= range[a].1);
    let seed_idx = lat.index(s[0], s[1], s[2]);
    if !inside(s) || !class_ok(c, c.cells[seed_idx], modes) {
        return Vec::new();
    }
    let mut seen = vec![false; lat.len()];
    let mut stack = vec![s];
    let mut out = Vec::new();
    seen[seed_idx] = true;
    while let Some(p) = stack.pop() {
        out.push(lat.index(p[0], p[1], p[2]));
        for a in 0..3 {
            for d in [-1i64, 1] {
                let v = p[a] as i64 + d;
                if v < range[a].0 as i64 || v > range[a].1 as i64 {
                    continue;
                }
                let mut q = p;
                q[a] = v as usize;
                let qi = lat.index(q[0], q[1], q[2]);
                if !seen[qi] && class_ok(c, c.cells[qi], modes) {
                    seen[qi] = true;
                    stack.push(q);
                }
            }
        }
    }
    out
}

fn is_class(c: &Canvas, code: u16, cl: CellClass) -> bool {
    match (c.mk_of(code), cl) {
        (None, CellClass::Void) => true,
        (Some(CellMk::Fluid(m)), CellClass::Fluid(want)) | (Some(CellMk::Bound(m)), CellClass::Bound(want)) => want.map_or(true, |w| w == m),
        _ => false,
    }
}

/// `redrawnear`: cells of class `target` with a neighbour of class `border` among the 26
/// (8 in 2D) around them; only target cells in `range` (inclusive cell ranges) when given,
/// their neighbours counting wherever they are.
pub fn near_cells(c: &Canvas, target: CellClass, border: CellClass, range: Option<[(usize, usize); 3]>) -> Vec<usize> {
    let lat = &c.lat;
    let mut out = Vec::new();
    let ny = if lat.data2d { 0 } else { 1 };
    let r = range.unwrap_or([(0, lat.n[0] - 1), (0, lat.n[1] - 1), (0, lat.n[2] - 1)]);
    for k in r[2].0..=r[2].1 {
        for j in r[1].0..=r[1].1 {
            for i in r[0].0..=r[0].1 {
                let idx = lat.index(i, j, k);
                if !is_class(c, c.cells[idx], target) {
                    continue;
                }
                let mut hit = false;
                'n: for dk in -1i64..=1 {
                    for dj in -ny..=ny {
                        for di in -1i64..=1 {
                            let (a, b, d) = (i as i64 + di, j as i64 + dj, k as i64 + dk);
                            if (di, dj, dk) == (0, 0, 0) || a < 0 || b < 0 || d < 0 || a >= lat.n[0] as i64 || b >= lat.n[1] as i64 || d >= lat.n[2] as i64 {
                                continue;
                            }
                            if is_class(c, c.cells[lat.index(a as usize, b as usize, d as usize)], border) {
                                hit = true;
                                break 'n;
                            }
                        }
                    }
                }
                if hit {
                    out.push(idx);
                }
            }
        }
    }
    out
}

/// The target cells of `redrawnearbox`: the box's bounds snap to the nearest lattice point as
/// a `redrawbox`'s do, and the box follows the current transform; with `setboxlimitmode
/// full` the snapped planes belong to it, otherwise (the default) they do not. Read from the
/// real GenCase v5.4 (probe `redrawnearbox`, void cells next to a bound box at dp 1): a
/// box 8..12 paints x = 9..11, 8.5..11.5 paints 10..11, 8.4..11.4 paints 9..10; with mode
/// full 8..12 paints 8..12 and 8.4..11.4 paints 8..11; a box reaching past the domain
/// paints the domain's edge cells, and in mode full a target on the box's plane counts a
/// border cell outside the box. A `fillbox`'s box is the same (probes `fillbox`: a void fill
/// of the box 0..1 at dp 0.1 takes 9 x 9 points, 11 x 11 in mode full). `None` when no cell
/// is left.
pub fn near_box_range(lat: &Lattice, mat: &MatrixState, lo: DVec3, hi: DVec3, full: bool) -> Option<[(usize, usize); 3]> {
    let (a, b) = (mat.point(lo), mat.point(hi));
    let (lo, hi) = (a.min(b), a.max(b));
    let axis = |ax: usize| {
        if lat.data2d && ax == 1 {
            return lat.range(ax, lo[ax], hi[ax]);
        }
        let inset = if full { 0.0 } else { 1.0 };
        let (a, b) = (lat.snap(ax, lo[ax]) + inset, lat.snap(ax, hi[ax]) - inset);
        let top = lat.n[ax] as f64 - 1.0;
        let (a, b) = (a.max(0.0), b.min(top));
        (a <= b).then_some((a as usize, b as usize))
    };
    Some([axis(0)?, axis(1)?, axis(2)?])
}

/// Cells of the selection (`None`: every cell, void ones too: GenCase v5.4, probe `rd1`, a
/// bound box then `<setmkfluid/><redraw/>` gives a domain of fluid), inside the optional box.
/// A `redrawbox`'s box follows the current transform and keeps only the cells strictly
/// inside its snapped planes, whatever `setboxlimitmode` says (probes `rd3`-`rd6`: a box
/// 2..7 x 2..4 redraws x = 3..6 at z = 3, 2.4..7.4 x 2.6..4.6 x = 3..6 at z = 4, the same
/// with mode full, moved 1 in x x = 4..7).
pub fn redraw_cells(c: &mut Canvas, mat: &MatrixState, only: Option<MkSel>, bounds: Option<(DVec3, DVec3)>) -> Vec<usize> {
    let want = only.map(|s| c.code(s));
    let range = match bounds {
        Some((lo, hi)) => match near_box_range(&c.lat, mat, lo, hi, false) {
            Some(r) => Some(r),
            None => return Vec::new(),
        },
        None => None,
    };
    (0..c.cells.len())
        .filter(|&i| {
            let code = c.cells[i];
            want.map_or(true, |w| code == w && code != 0)
                && range.map_or(true, |r| {
                    let p = c.lat.coords(i);
                    (0..3).all(|a| p[a] >= r[a].0 && p[a] <= r[a].1)
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gencase::lattice::Lattice;

    #[test]
    fn fill_stops_at_walls() {
        let lat = Lattice::new(1.0, None, DVec3::ZERO, DVec3::new(10.0, 0.0, 10.0), true);
        let mut c = Canvas::new(lat);
        let wall = c.code(MkSel::Bound(0));
        // A closed square ring from 2 to 6.
        for i in 2..=6 {
            for k in 2..=6 {
                if i == 2 || i == 6 || k == 2 || k == 6 {
                    let idx = c.lat.index(i, 0, k);
                    c.cells[idx] = wall;
                }
            }
        }
        let modes = FillModes { void: true, ..Default::default() };
        let inner = flood(&c, &MatrixState::default(), DVec3::new(4.0, 0.0, 4.0), modes, None, false);
        assert_eq!(inner.len(), 9);
        let outer = flood(&c, &MatrixState::default(), DVec3::new(0.0, 0.0, 0.0), modes, None, false);
        assert_eq!(outer.len(), 100 - 25);
        // The fill box keeps the points strictly between its snapped bounds: [0, 3] holds
        // cells 1 and 2 on each axis, less the wall cell (2, 2); in mode full the bounds too:
        // [0, 2] holds 0..=2, less the same wall cell.
        let bx = |lo: f64, hi: f64| Some((DVec3::new(lo, -1.0, lo), DVec3::new(hi, 1.0, hi)));
        assert_eq!(flood(&c, &MatrixState::default(), DVec3::new(1.0, 0.0, 1.0), modes, bx(0.0, 3.0), false).len(), 3);
        assert!(flood(&c, &MatrixState::default(), DVec3::ZERO, modes, bx(0.0, 3.0), false).is_empty(), "seed on the box's bound");
        assert_eq!(flood(&c, &MatrixState::default(), DVec3::ZERO, modes, bx(0.0, 2.0), true).len(), 8);
    }

    #[test]
    fn mk_qualified_fill_enters_only_that_mk() {
        // A bound line of mk 0 (cells 0..5) continued by mk 1 (5..10): modefill bound with
        // mkbound 0 floods the first part only.
        let lat = Lattice::new(1.0, None, DVec3::ZERO, DVec3::new(9.0, 0.0, 2.0), true);
        let mut c = Canvas::new(lat);
        let (a, b) = (c.code(MkSel::Bound(0)), c.code(MkSel::Bound(1)));
        for i in 0..10 {
            let idx = c.lat.index(i, 0, 0);
            c.cells[idx] = if i < 5 { a } else { b };
        }
        let all = FillModes { bound: true, ..Default::default() };
        assert_eq!(flood(&c, &MatrixState::default(), DVec3::ZERO, all, None, false).len(), 10);
        let only0 = FillModes { only_bound: Some(0), ..all };
        assert_eq!(flood(&c, &MatrixState::default(), DVec3::ZERO, only0, None, false).len(), 5);
    }
}
