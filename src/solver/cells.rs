//! Uniform cell list over the simulation domain. The solver reports cells of size 2h
//! (DualSPHysics' `CellMode=Full`, `Grid::new`) but sorts and searches on cells of size h
//! (`Grid::search`). Particles are kept sorted by cell (a stable counting sort each step),
//! so the neighbours of a particle are a few contiguous index ranges: one per row of cells
//! along x (at most 5 rows in 2D, 25 in 3D), each trimmed to the support (`Grid::spans`).
//!
//! Dominguez, Crespo, Gomez-Gesteira, Marongiu, "Neighbour lists in smoothed particle
//! hydrodynamics", Int. J. Numer. Meth. Fluids 67 (2011) 2026–2042.

use rayon::prelude::*;

/// The grid: origin (the domain minimum), cell size and number of cells per axis.
#[derive(Debug, Clone)]
pub struct Grid {
    pub origin: [f64; 3],
    pub cell: f64,
    pub inv_cell: f64,
    pub n: [usize; 3],
    pub d3: bool,
    /// Cells to look at on each side for a neighbour at distance ≤ 2h: ceil(2h/cell), so 1
    /// for the 2h report grid and 2 for the search grid.
    pub reach: usize,
}

impl Grid {
    pub fn new(min: [f64; 3], max: [f64; 3], cell: f64, d3: bool) -> Grid {
        let mut n = [1usize; 3];
        for k in 0..3 {
            if k == 1 && !d3 {
                continue;
            }
            n[k] = (((max[k] - min[k]) / cell).ceil() as usize).max(1);
        }
        Grid { origin: min, cell, inv_cell: 1.0 / cell, n, d3, reach: 1 }
    }

    /// The grid the interaction searches: cells of size h, so that a row of cells is trimmed
    /// closely to the support (see [`Grid::spans`]).
    pub fn search(min: [f64; 3], max: [f64; 3], h: f64, d3: bool) -> Grid {
        Grid { reach: 2, ..Grid::new(min, max, h, d3) }
    }

    pub fn ncells(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }

    /// Cell coordinates of a position (clamped into the grid; callers exclude particles
    /// outside the domain before they get here).
    #[inline]
    pub fn coords(&self, p: [f64; 3]) -> [usize; 3] {
        let mut c = [0usize; 3];
        for k in 0..3 {
            if k == 1 && !self.d3 {
                continue;
            }
            let v = ((p[k] - self.origin[k]) * self.inv_cell).floor();
            c[k] = if v <= 0.0 { 0 } else { (v as usize).min(self.n[k] - 1) };
        }
        c
    }

    #[inline]
    pub fn index(&self, c: [usize; 3]) -> usize {
        c[0] + self.n[0] * (c[1] + self.n[1] * c[2])
    }

    /// Cell coordinates from a cell-relative f32 position (as the interaction stores them).
    #[inline(always)]
    pub fn coords_f32(&self, x: f32, y: f32, z: f32) -> [usize; 3] {
        let ic = self.inv_cell as f32;
        let cl = |v: f32, n: usize| -> usize {
            let c = (v * ic) as isize;
            c.clamp(0, n as isize - 1) as usize
        };
        [cl(x, self.n[0]), if self.d3 { cl(y, self.n[1]) } else { 0 }, cl(z, self.n[2])]
    }

    /// The cells that can hold a neighbour of the particle at the grid-relative f32 position
    /// `p` within the support `r`, as spans of cell indices `[a, b)` (one per row of cells
    /// along x), in a fixed order (z rows, then y rows, then x). Because particles are sorted
    /// by cell, each span is one contiguous range of a group's arrays: `begin[a]..begin[b]`.
    ///
    /// With cells of size h (half the support) there are 5 rows in 2D and 25 in 3D; a row
    /// whose distance to the particle exceeds `r` is skipped and each row is trimmed to the
    /// cells that its chord of the support sphere touches. That tests on average ~2.5× fewer
    /// pairs in 3D (1.7× in 2D) than the 3×3×3 block of 2h cells: the dominant cost of the
    /// interaction is the distance test, not the physics.
    ///
    /// `r` is widened by 1e-3·r so that the f32 rounding of positions (the sort assigns
    /// cells from f64 positions) can never drop a pair at distance ≤ r.
    #[inline(always)]
    pub fn spans(&self, p: [f32; 3], r: f32) -> Spans {
        let cs = self.cell as f32;
        let ic = self.inv_cell as f32;
        let r = r * 1.001;
        let r2 = r * r;
        let reach = self.reach as isize;
        debug_assert!(reach <= 2);
        // Truncation, not floor: every result is clamped to ≥ 0, and trunc(v) and floor(v)
        // agree after that clamp; floor would be a libm call on baseline x86-64.
        let cell_of = |v: f32, n: usize| -> isize { ((v * ic) as isize).clamp(0, n as isize - 1) };
        // Squared distance from coordinate v (in cell c) to the slab of cell c+o, for the
        // offsets -2..=2; infinite for a slab outside the grid or beyond `reach`.
        let gaps = |v: f32, c: isize, n: usize| -> [f32; 5] {
            std::array::from_fn(|k| {
                let o = k as isize - 2;
                if o.abs() > reach || c + o < 0 || c + o >= n as isize {
                    return f32::INFINITY;
                }
                let g = if o > 0 {
                    (c + o) as f32 * cs - v
                } else if o < 0 {
                    v - (c + o + 1) as f32 * cs
                } else {
                    0.0
                };
                let g = g.max(0.0);
                g * g
            })
        };
        let nx = self.n[0] as isize;
        let cx = cell_of(p[0], self.n[0]);
        let cz = cell_of(p[2], self.n[2]);
        let cy = if self.d3 { cell_of(p[1], self.n[1]) } else { 0 };
        let gz = gaps(p[2], cz, self.n[2]);
        let geo = RowGeo { px: p[0], ic, r2, lo: (cx - reach).max(0) as i32, hi: (cx + reach).min(nx - 1) as i32, nx, ny: self.n[1] as isize, cy, cz };
        // Padded to whole vectors of 8 with rows at t² = ∞.
        if self.d3 {
            let gy = gaps(p[1], cy, self.n[1]);
            geo.rows::<32>(std::array::from_fn(|k| if k < 25 { gz[k / 5] + gy[k % 5] } else { f32::INFINITY }), |k| (k / 5, k % 5))
        } else {
            geo.rows::<8>(std::array::from_fn(|k| if k < 5 { gz[k] } else { f32::INFINITY }), |k| (k, 2))
        }
    }
}

/// What [`Grid::spans`] needs to turn each row's distance to the particle into a span.
struct RowGeo {
    px: f32,
    ic: f32,
    r2: f32,
    /// The x cells within `reach` of the particle's, clamped to the grid.
    lo: i32,
    hi: i32,
    nx: isize,
    ny: isize,
    cy: isize,
    cz: isize,
}

impl RowGeo {
    /// The spans of `N` candidate rows, row k at squared distance `t2[k]` and at offsets
    /// `off(k)` = (z, y) + 2 from the particle's cell. Every row's x range at once,
    /// branch-free (a row-by-row loop with early exits waited on one square root per row, and
    /// was most of the search's time); a row is kept when it is within the support (t² ≤ r²)
    /// and its range is not empty. Rows outside the grid have t² = ∞ (∞ + g stays ∞), and a
    /// row beyond r² in z alone is beyond it with y added.
    #[inline(always)]
    fn rows<const N: usize>(&self, t2: [f32; N], off: impl Fn(usize) -> (usize, usize)) -> Spans {
        let (mut x0, mut x1) = ([0i32; N], [0i32; N]);
        for k in 0..N {
            let w = (self.r2 - t2[k]).max(0.0).sqrt();
            x0[k] = (((self.px - w) * self.ic) as i32).max(self.lo);
            x1[k] = (((self.px + w) * self.ic) as i32).min(self.hi);
        }
        let mut s = Spans { a: [0; MAX_ROWS], b: [0; MAX_ROWS], n: 0 };
        for k in 0..N {
            if t2[k] <= self.r2 && x0[k] <= x1[k] {
                let (oz, oy) = off(k);
                let row = self.nx * (self.cy + oy as isize - 2 + self.ny * (self.cz + oz as isize - 2));
                s.a[s.n] = (row + x0[k] as isize) as u32;
                s.b[s.n] = (row + x1[k] as isize + 1) as u32;
                s.n += 1;
            }
        }
        s
    }
}

/// Most rows a particle's neighbourhood can span: (2·reach+1)² with reach ≤ 2.
pub const MAX_ROWS: usize = 25;

/// Cell-index spans of the rows around one particle (see [`Grid::spans`]).
#[derive(Clone, Copy)]
pub struct Spans {
    pub a: [u32; MAX_ROWS],
    pub b: [u32; MAX_ROWS],
    pub n: usize,
}

impl Spans {
    /// The non-empty particle ranges `lo..hi` of a group with cell table `begin`. An iterator,
    /// not a callback: the callers' loop bodies must stay in their own function, which the
    /// run-time AVX2 instance compiles with AVX2 (`isa.rs`); a closure is a function of its
    /// own, compiled for the baseline target.
    #[inline(always)]
    pub fn ranges<'a>(&'a self, begin: &'a [u32]) -> impl Iterator<Item = (usize, usize)> + 'a {
        (0..self.n).map(move |k| (begin[self.a[k] as usize] as usize, begin[self.b[k] as usize] as usize)).filter(|(lo, hi)| hi > lo)
    }
}

/// Stable counting sort of particles by cell. `cell[i]` is particle i's cell; cells equal to
/// `ncells` (the "out" marker) sort to the end and are not part of any cell. Fills
/// `begin` (begin[c]..begin[c+1] are cell c's particles for c ≤ ncells, so begin[ncells] is the
/// number of particles kept) and `perm` (new index -> old index). Reuses the buffers' memory.
///
/// Returns how many of cells 0..ncells hold particles. The prefix sum runs over the cells
/// from the first to the last occupied one only, the table beyond them is a fill: a serial
/// prefix over every cell of a tall, mostly empty domain (a landslide basin with the air
/// above it) was most of the sort's time.
pub fn counting_sort(cell: &[u32], ncells: usize, begin: &mut Vec<u32>, perm: &mut Vec<u32>) -> usize {
    begin.clear();
    begin.resize(ncells + 3, 0);
    let (mut lo, mut hi, mut used) = (usize::MAX, 0, 0);
    for &c in cell {
        let c = c as usize;
        let e = &mut begin[c + 2];
        used += (*e == 0 && c < ncells) as usize;
        *e += 1;
        (lo, hi) = (lo.min(c), hi.max(c));
    }
    if lo <= hi {
        let mut run = 0u32;
        for e in &mut begin[lo + 2..=hi + 2] {
            run += *e;
            *e = run;
        }
        begin[hi + 3..].fill(run);
    }
    perm.clear();
    perm.resize(cell.len(), 0);
    // begin[c+1] is the insert cursor of cell c; afterwards it is c's end = (c+1)'s start.
    for (i, &c) in cell.iter().enumerate() {
        let slot = &mut begin[c as usize + 1];
        perm[*slot as usize] = i as u32;
        *slot += 1;
    }
    used
}

/// Scratch words (8 bytes) [`permute_via`] is given for a group of `n` particles: a whole
/// 24-byte element per particle while that is at most [`WHOLE_MAX_BYTES`], one word beyond.
pub fn scratch_words(n: usize) -> usize {
    if n * 24 <= WHOLE_MAX_BYTES {
        3 * n
    } else {
        n
    }
}

/// Largest scratch for whole elements: below it the sort's memory is a few MiB at most, and a
/// gather per element is cheaper than one per lane (each lane costs two parallel passes: on
/// the 2D dam break, 21,001 particles, lanes made the step 9 % slower).
pub const WHOLE_MAX_BYTES: usize = 8 << 20;

/// Applies `perm` (new -> old) to `v` through the scratch `buf`, in parallel. If `buf` holds
/// whole elements (see [`scratch_words`]), one gather into it and a copy back; otherwise a
/// gather per 8 bytes of the element, each written back once its lane is gathered: the
/// gather of a lane reads only that lane, so the others stay as they were until their turn.
/// There one word per particle serves every array where a whole-element buffer held 24 bytes
/// (13.5 bytes per particle less for the whole run at 872k particles, issue 17); the price is
/// a gather per lane, about 1 % of a 3D step at that size.
pub fn permute_via<T: bytemuck::Pod + Send + Sync>(v: &mut [T], perm: &[u32], buf: &mut Vec<u64>) {
    const { assert!(std::mem::size_of::<T>() % 4 == 0 || std::mem::size_of::<T>() < 4) };
    const { assert!(std::mem::align_of::<T>() <= 8) };
    let n = v.len();
    if n == 0 {
        return;
    }
    debug_assert_eq!(perm.len(), n);
    let size = std::mem::size_of::<T>();
    let whole = (n * size).div_ceil(8);
    if buf.len() < n {
        buf.resize(n, 0);
    }
    if size <= 8 || buf.len() >= whole {
        let bytes: &mut [u8] = bytemuck::cast_slice_mut(&mut buf[..whole]);
        let tmp: &mut [T] = bytemuck::cast_slice_mut(&mut bytes[..n * size]);
        let src = &*v;
        tmp.par_iter_mut().zip(perm.par_iter()).with_min_len(PAR_MIN).for_each(|(d, &o)| *d = src[o as usize]);
        v.copy_from_slice(tmp);
        return;
    }
    // Lanes of two 4-byte words (the last one alone when the element has an odd count).
    let w = size / 4;
    let words: &mut [u32] = bytemuck::cast_slice_mut(v);
    let tmp = &mut buf[..n];
    for k in (0..w).step_by(2) {
        let pair = k + 1 < w;
        {
            let src = &*words;
            tmp.par_iter_mut().zip(perm.par_iter()).with_min_len(PAR_MIN).for_each(|(d, &o)| {
                let at = o as usize * w + k;
                *d = if pair { u64::from(src[at]) | u64::from(src[at + 1]) << 32 } else { u64::from(src[at]) };
            });
        }
        words.par_chunks_exact_mut(w).zip(tmp.par_iter()).with_min_len(PAR_MIN).for_each(|(e, &d)| {
            e[k] = d as u32;
            if pair {
                e[k + 1] = (d >> 32) as u32;
            }
        });
    }
}

/// Elements per task of the sorts' parallel loops (below it a loop stays on one thread).
pub const PAR_MIN: usize = 4096;

/// O(N²) reference: for each point, the indices of points within `radius` (itself excluded
/// when at distance < 1e-18), sorted. Used by tests only.
pub fn neighbours_brute(pos: &[[f64; 3]], radius: f64) -> Vec<Vec<usize>> {
    let r2 = radius * radius;
    pos.iter()
        .map(|a| {
            (0..pos.len())
                .filter(|&j| {
                    let b = pos[j];
                    let d2 = (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2);
                    d2 <= r2 && d2 >= 1e-18
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64) / ((1u64 << 53) as f64)
    }

    /// Every element type the sort moves, above and below the parallel threshold: the lane
    /// by lane permutation gives the whole-element gather's result.
    #[test]
    fn permute_via_is_a_gather_for_every_width() {
        fn gather<T: Copy>(v: &[T], perm: &[u32]) -> Vec<T> {
            perm.iter().map(|&o| v[o as usize]).collect()
        }
        fn one<T: bytemuck::Pod + Send + Sync + PartialEq + std::fmt::Debug>(make: impl Fn(usize) -> T, perm: &[u32], buf: &mut Vec<u64>) {
            let v: Vec<T> = (0..perm.len()).map(make).collect();
            let mut w = v.clone();
            permute_via(&mut w, perm, buf);
            assert_eq!(w, gather(&v, perm), "{}", std::any::type_name::<T>());
        }
        let mut seed = 3u64;
        for n in [0usize, 1, 7, 3 * PAR_MIN + 5] {
            let mut perm: Vec<u32> = (0..n as u32).collect();
            for i in (1..n).rev() {
                perm.swap(i, (lcg(&mut seed) * (i + 1) as f64) as usize);
            }
            // An empty buffer (grown to a word per element: lane by lane) and whole elements.
            for mut buf in [Vec::new(), vec![0u64; scratch_words(n).max(3 * n)]] {
                one(|i| i as u8, &perm, &mut buf);
                one(|i| i as u32 * 7, &perm, &mut buf);
                one(|i| [i as f32, -(i as f32), 0.5 * i as f32], &perm, &mut buf);
                one(|i| [i as f64 / 3.0, i as f64, -(i as f64)], &perm, &mut buf);
                one(|i| std::array::from_fn::<f32, 6, _>(|k| i as f32 + 0.25 * k as f32), &perm, &mut buf);
                assert!(buf.len() <= (3 * n).max(1), "{} words of scratch for {n} elements", buf.len());
            }
        }
    }

    fn check(d3: bool) {
        let mut seed = 7u64;
        let n = 1500;
        let h = 0.05;
        let (min, max) = ([0.0, 0.0, 0.0], [1.0, if d3 { 0.6 } else { 0.0 }, 0.7]);
        let mut pos: Vec<[f64; 3]> = (0..n)
            .map(|_| [lcg(&mut seed) * max[0], if d3 { lcg(&mut seed) * max[1] } else { 0.0 }, lcg(&mut seed) * max[2]])
            .collect();
        // A lattice of spacing h/2 too, so that many pairs sit exactly at 2h and on cell faces.
        for i in 0..12 {
            for k in 0..12 {
                for j in 0..if d3 { 6 } else { 1 } {
                    pos.push([0.3 + 0.5 * h * i as f64, if d3 { 0.2 + 0.5 * h * j as f64 } else { 0.0 }, 0.3 + 0.5 * h * k as f64]);
                }
            }
        }
        let n = pos.len();
        let grid = Grid::search(min, max, h, d3);
        let cells: Vec<u32> = pos.iter().map(|&p| grid.index(grid.coords(p)) as u32).collect();
        let (mut begin, mut perm) = (Vec::new(), Vec::new());
        counting_sort(&cells, grid.ncells(), &mut begin, &mut perm);
        let sorted: Vec<[f64; 3]> = perm.iter().map(|&o| pos[o as usize]).collect();
        let brute = neighbours_brute(&sorted, 2.0 * h);
        let mut total = 0usize;
        let mut checked = 0usize;
        for (i, p) in sorted.iter().enumerate() {
            let mut got = Vec::new();
            let o = grid.origin;
            let pf = [(p[0] - o[0]) as f32, (p[1] - o[1]) as f32, (p[2] - o[2]) as f32];
            for (lo, hi) in grid.spans(pf, (2.0 * h) as f32).ranges(&begin) {
                for j in lo..hi {
                    checked += 1;
                    let b = sorted[j];
                    let d2 = (p[0] - b[0]).powi(2) + (p[1] - b[1]).powi(2) + (p[2] - b[2]).powi(2);
                    if d2 <= 4.0 * h * h && d2 >= 1e-18 {
                        got.push(j);
                    }
                }
            }
            got.sort();
            assert_eq!(got, brute[i], "particle {i} at {p:?}");
            total += got.len();
        }
        println!("d3={d3}: {n} points, {total} neighbour pairs equal to the O(N^2) reference; {checked} pairs checked");
    }

    #[test]
    fn cell_list_equals_brute_force_2d() {
        check(false)
    }

    #[test]
    fn cell_list_equals_brute_force_3d() {
        check(true)
    }

    #[test]
    fn sort_is_stable_and_drops_out_marker() {
        let cells = [2u32, 0, 2, 1, 3, 0];
        let (mut b, mut p) = (Vec::new(), Vec::new());
        counting_sort(&cells, 3, &mut b, &mut p);
        assert_eq!(p, vec![1, 5, 3, 0, 2, 4]);
        assert_eq!(&b[..4], &[0, 2, 3, 5]);
    }

    #[test]
    fn begin_table_of_a_band_of_cells_is_the_full_prefix() {
        // Particles in cells 40..60 of 100 (and two out), as a basin under a tall empty
        // domain: the table outside the band must still be 0 before it and the total after.
        let nc = 100;
        let mut seed = 3u64;
        let mut cells: Vec<u32> = (0..500).map(|_| 40 + (lcg(&mut seed) * 20.0) as u32).collect();
        cells.extend([nc as u32, nc as u32]);
        let (mut b, mut p) = (vec![7; 5], Vec::new());
        let used = counting_sort(&cells, nc, &mut b, &mut p);
        let mut want = vec![0u32; nc + 3];
        for c in 0..=nc + 1 {
            want[c + 1] = want[c] + cells.iter().filter(|&&x| x as usize == c).count() as u32;
        }
        want[nc + 2] = want[nc + 1];
        assert_eq!(b, want);
        assert_eq!(used, (0..nc).filter(|&c| want[c + 1] > want[c]).count());
        assert_eq!(b[nc], 500, "kept");
        assert_eq!(counting_sort(&[], nc, &mut b, &mut p), 0);
        assert!(b.iter().all(|&x| x == 0) && b.len() == nc + 3);
    }
}
