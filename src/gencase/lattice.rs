//! The dp lattice GenCase draws on: one cell per possible particle position, holding the mk
//! that the last draw command gave it (or nothing).

use glam::DVec3;

use crate::case::MkSel;

/// The lattice GenCase draws on. Cell `k` on an axis sits at `origin + k*dp` (computed in
/// double, as GenCase's `Posd`), for `k` in `0..n`.
///
/// Rules read off real GenCase v5.4 output (gencase-corpus `.out` "Case domain" lines and
/// `.bi4` positions):
/// - the origin is `pointmin`; when `<pointref>` is given, `pointmin` is first moved down to
///   the nearest point of pointref's lattice (corpus 64: pointmin.y -0.425, dp 0.008 → 107
///   cells, not 106);
/// - `n = floor((pointmax - origin) / dp)` in double precision, with no slack: `pointmax`
///   itself is not a cell (2D dam break: -1..4.5 at 0.01 → 550 cells), and 2.8/0.008 =
///   349.99999999999994 gives 349 (corpus 64; 12 corpus `.out` files agree);
/// - in 2D the y axis has the single cell `y = pointmin.y`.
#[derive(Debug, Clone)]
pub struct Lattice {
    pub dp: f64,
    pub origin: DVec3,
    pub n: [usize; 3],
    pub data2d: bool,
}

/// Slack on "is this coordinate a lattice point": bounds written as decimals are rarely an
/// exact multiple of dp in binary.
pub const SNAP: f64 = 1e-6;

impl Lattice {
    pub fn new(dp: f64, pointref: Option<DVec3>, pointmin: DVec3, pointmax: DVec3, data2d: bool) -> Lattice {
        let mut origin = pointmin;
        if let Some(r) = pointref {
            for a in 0..3 {
                let k = (pointmin[a] - r[a]) / dp;
                let k = if (k - k.round()).abs() < SNAP { k.round() } else { k.floor() };
                origin[a] = r[a] + k * dp;
            }
        }
        let mut n = [1usize; 3];
        for a in 0..3 {
            if data2d && a == 1 {
                origin.y = pointmin.y;
                continue;
            }
            let cells = ((pointmax[a] - origin[a]) / dp).floor();
            n[a] = if cells.is_finite() && cells > 0.0 { cells as usize } else { 0 };
        }
        Lattice { dp, origin, n, data2d }
    }

    pub fn len(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Linear cell index, x fastest.
    #[inline]
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        (k * self.n[1] + j) * self.n[0] + i
    }

    #[inline]
    pub fn coords(&self, idx: usize) -> [usize; 3] {
        let i = idx % self.n[0];
        let r = idx / self.n[0];
        [i, r % self.n[1], r / self.n[1]]
    }

    /// Position of a cell (double precision, as GenCase stores `Posd`).
    #[inline]
    pub fn pos(&self, c: [usize; 3]) -> DVec3 {
        let p = |a: usize| self.origin[a] + c[a] as f64 * self.dp;
        DVec3::new(p(0), if self.data2d { self.origin.y } else { p(1) }, p(2))
    }

    /// Lattice coordinate (fractional) of a world coordinate on an axis.
    #[inline]
    pub fn coord(&self, axis: usize, v: f64) -> f64 {
        (v - self.origin[axis]) / self.dp
    }

    /// Cells a box bound pair `[lo, hi]` covers on `axis`: GenCase rounds each bound to the
    /// nearest lattice point (3D dam break at dp 0.0085: the fluid box 0..0.4 from origin
    /// -0.05 spans cells 6..=53). Clipped to the lattice; `None` when empty.
    pub fn range(&self, axis: usize, lo: f64, hi: f64) -> Option<(usize, usize)> {
        let (a, b) = (self.snap(axis, lo), self.snap(axis, hi));
        if self.data2d && axis == 1 {
            return (a <= 0.0 && 0.0 <= b).then_some((0, 0));
        }
        self.clip(axis, a, b)
    }

    /// GenCase's snapping of a coordinate to a cell: round half up, in double, with no
    /// slack (corpus 12 needs 2.05/0.02 = 102.49999999999999 to give 102; half-even or a
    /// 1e-6 slack mismatch thousands of cells in the dam breaks).
    #[inline]
    pub fn snap(&self, axis: usize, v: f64) -> f64 {
        (self.coord(axis, v) + 0.5).floor()
    }

    /// Cells with lattice coordinate in `[lo, hi]` exactly (with [`SNAP`]): for candidate
    /// scans of shapes that test each point themselves.
    pub fn range_inside(&self, axis: usize, lo: f64, hi: f64) -> Option<(usize, usize)> {
        if self.data2d && axis == 1 {
            let y = self.origin.y;
            return (lo <= y + SNAP * self.dp && hi >= y - SNAP * self.dp).then_some((0, 0));
        }
        let a = (self.coord(axis, lo) - SNAP).ceil();
        let b = (self.coord(axis, hi) + SNAP).floor();
        self.clip(axis, a, b)
    }

    fn clip(&self, axis: usize, a: f64, b: f64) -> Option<(usize, usize)> {
        let top = self.n[axis] as f64 - 1.0;
        let (a, b) = (a.max(0.0), b.min(top));
        (a <= b && top >= 0.0).then_some((a as usize, b as usize))
    }

    /// Nearest cell to a point, if inside the lattice.
    pub fn nearest(&self, p: DVec3) -> Option<[usize; 3]> {
        let mut c = [0usize; 3];
        for a in 0..3 {
            if self.data2d && a == 1 {
                continue;
            }
            let k = self.snap(a, p[a]);
            if k < 0.0 || k >= self.n[a] as f64 {
                return None;
            }
            c[a] = k as usize;
        }
        Some(c)
    }

    /// Cell ranges covering a world box (for candidate scans), clipped to the lattice.
    pub fn cover(&self, lo: DVec3, hi: DVec3) -> Option<[(usize, usize); 3]> {
        Some([self.range_inside(0, lo.x, hi.x)?, self.range_inside(1, lo.y, hi.y)?, self.range_inside(2, lo.z, hi.z)?])
    }

    /// Cell ranges of a box by GenCase's rounding rule (see [`Lattice::range`]).
    pub fn box_cells(&self, lo: DVec3, hi: DVec3) -> Option<[(usize, usize); 3]> {
        Some([self.range(0, lo.x, hi.x)?, self.range(1, lo.y, hi.y)?, self.range(2, lo.z, hi.z)?])
    }
}

/// A cell value: 0 is empty; otherwise 1 + index into the mk table.
pub type Code = u16;

/// Kind and user mk of a drawn cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum CellMk {
    Bound(u16),
    Fluid(u16),
}

/// The painted lattice.
pub struct Canvas {
    pub lat: Lattice,
    pub cells: Vec<Code>,
    pub table: Vec<CellMk>,
    /// Per `table` entry: painted by a shape in free drawing mode. Such cells stop fills and
    /// count for everything else that reads the lattice, but are not particles: the shape's
    /// particles are in `free` (see `freedraw`).
    pub free_code: Vec<bool>,
    /// Free-drawn particles (position, mk), in drawing order.
    pub free: Vec<(DVec3, CellMk)>,
}

impl Canvas {
    pub fn new(lat: Lattice) -> Canvas {
        let n = lat.len();
        Canvas { lat, cells: vec![0; n], table: Vec::new(), free_code: Vec::new(), free: Vec::new() }
    }

    /// The code that painting with `sel` writes (0 erases).
    pub fn code(&mut self, sel: MkSel) -> Code {
        self.code_of(sel, false)
    }

    /// The code a shape in free drawing mode paints with (same mk, not a particle).
    pub fn code_free(&mut self, sel: MkSel) -> Code {
        self.code_of(sel, true)
    }

    fn code_of(&mut self, sel: MkSel, free: bool) -> Code {
        let m = match sel {
            MkSel::Void => return 0,
            MkSel::Bound(mk) => CellMk::Bound(mk),
            MkSel::Fluid(mk) => CellMk::Fluid(mk),
        };
        match (0..self.table.len()).find(|&i| self.table[i] == m && self.free_code[i] == free) {
            Some(i) => i as Code + 1,
            None => {
                self.table.push(m);
                self.free_code.push(free);
                self.table.len() as Code
            }
        }
    }

    /// Whether a cell code is a particle (painted, and not by a free-drawn shape).
    pub fn is_particle(&self, code: Code) -> bool {
        code != 0 && !self.free_code[code as usize - 1]
    }

    pub fn mk_of(&self, code: Code) -> Option<CellMk> {
        (code != 0).then(|| self.table[code as usize - 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_snaps_decimal_bounds() {
        // GenCase's "Domain points" for corpus 02, 36 and 64.
        let l = Lattice::new(0.01, Some(DVec3::ZERO), DVec3::new(-1.0, 0.0, -1.0), DVec3::new(4.5, 0.0, 3.5), true);
        assert_eq!(l.n, [550, 1, 450]);
        let l = Lattice::new(0.01, Some(DVec3::ZERO), DVec3::new(0.0, 1.0, -0.02), DVec3::new(4.3, 1.0, 6.0), true);
        assert_eq!(l.n, [430, 1, 602]);
        let l = Lattice::new(0.008, Some(DVec3::ZERO), DVec3::new(0.0, -0.425, -0.05), DVec3::new(2.8, 0.425, 1.8), false);
        assert_eq!(l.n, [349, 107, 232]);
        let l = Lattice::new(0.0085, None, DVec3::splat(-0.05), DVec3::new(2.0, 1.0, 1.0), false);
        assert_eq!(l.n, [241, 123, 123]);
        assert_eq!(l.range(0, 0.0, 0.4), Some((6, 53)));
        assert_eq!(l.range(0, 3.0, 4.0), None);
        let c = l.coords(l.index(3, 0, 7));
        assert_eq!(c, [3, 0, 7]);
    }
}
