//! Periodic boundaries (spec §1.6 `XPeriodicIncY` … `XYPeriodic`): a particle leaving through
//! one face of a periodic axis re-enters through the opposite face, shifted by the axis'
//! offsets on the other coordinates, and particles near a face interact with those near the
//! opposite face.
//!
//! As in DualSPHysics (`JSphCpu::PeriodicMakeList`/`PeriodicDuplicate`), the second part is
//! done with periodic copies: before each interaction, every particle within 2h of a periodic
//! face is copied, shifted by the period, into a ghost group just outside the opposite face
//! (the search grid is widened by 2h there). Ghosts are only read by the interaction, so the
//! loop itself is unchanged and a non-periodic case pays nothing (no ghosts, no test).
//! Wrapping cell indices instead would need a per-range position offset in the pair loop and
//! could not express the `…Inc…` offsets, which move the image to other cell rows.
//!
//! J.M. Dominguez et al., "DualSPHysics: from fluid dynamics to multiphysics problems",
//! Comp. Part. Mech. 9 (2022) 867–895, §2.6 (periodic open boundaries).

use super::cells::{self, Grid};
use super::forces::Hot;

/// The periodic axes of a scene and their shifts.
#[derive(Debug, Clone, Default)]
pub struct Periodicity {
    /// (axis, shift applied when leaving through the maximum face).
    pub axes: Vec<(usize, [f64; 3])>,
    pub min: [f64; 3],
    pub max: [f64; 3],
    /// Width of the band copied at each face (the support 2h, with a rounding margin).
    pub band: f64,
}

/// Copies of a group's particles near the periodic faces, sorted by search cell.
#[derive(Debug, Default, Clone)]
pub struct Ghosts {
    pub hot: Hot,
    pub begin: Vec<u32>,
    pos: Vec<[f64; 3]>,
    src: Vec<u32>,
    cell: Vec<u32>,
    perm: Vec<u32>,
}

impl Ghosts {
    /// Bytes held (capacity), for the memory report.
    pub fn bytes(&self) -> usize {
        self.hot.bytes() + 4 * (self.begin.capacity() + self.src.capacity() + self.cell.capacity() + self.perm.capacity()) + 24 * self.pos.capacity()
    }
}

impl Periodicity {
    pub fn is_active(&self) -> bool {
        !self.axes.is_empty()
    }

    /// Moves particles that left through a periodic face back in, shifted (and their
    /// integrator memory `pos_m` by the same amount, so the next update stays consistent).
    pub fn wrap(&self, pos: &mut [[f64; 3]], pos_m: &mut [[f64; 3]]) {
        // Verlet keeps no position memory: `pos_m` is empty then.
        let mut none = [0.0f64; 3];
        let with_m = !pos_m.is_empty();
        for (i, p) in pos.iter_mut().enumerate() {
            let pm = if with_m { &mut pos_m[i] } else { &mut none };
            for &(k, sh) in &self.axes {
                let sign = if p[k] >= self.max[k] {
                    1.0
                } else if p[k] < self.min[k] {
                    -1.0
                } else {
                    continue;
                };
                for c in 0..3 {
                    p[c] += sign * sh[c];
                    pm[c] += sign * sh[c];
                }
            }
        }
    }

    /// Rebuilds the ghosts of a group from its positions `pos` and hot copy `hot` (same order).
    pub fn build(&self, grid: &Grid, pos: &[[f64; 3]], hot: &Hot, g: &mut Ghosts) {
        g.pos.clear();
        g.src.clear();
        for &(k, sh) in &self.axes {
            // Sources: the real particles and the ghosts of the previous axes (corners).
            let nprev = g.pos.len();
            let add = |p: [f64; 3], s: u32, g_pos: &mut Vec<[f64; 3]>, g_src: &mut Vec<u32>| {
                if p[k] < self.min[k] + self.band {
                    g_pos.push([p[0] - sh[0], p[1] - sh[1], p[2] - sh[2]]);
                    g_src.push(s);
                }
                if p[k] >= self.max[k] - self.band {
                    g_pos.push([p[0] + sh[0], p[1] + sh[1], p[2] + sh[2]]);
                    g_src.push(s);
                }
            };
            for (i, &p) in pos.iter().enumerate() {
                add(p, i as u32, &mut g.pos, &mut g.src);
            }
            for q in 0..nprev {
                let (p, s) = (g.pos[q], g.src[q]);
                add(p, s, &mut g.pos, &mut g.src);
            }
        }
        let nc = grid.ncells();
        g.cell.clear();
        g.cell.extend(g.pos.iter().map(|&p| grid.index(grid.coords(p)) as u32));
        cells::counting_sort(&g.cell, nc, &mut g.begin, &mut g.perm);
        let o = grid.origin;
        let h = &mut g.hot;
        let tens = !hot.tens.is_empty();
        let tau = !hot.tau.is_empty();
        let phase = !hot.phase.is_empty();
        *h = Hot::default();
        for &q in &g.perm {
            let p = g.pos[q as usize];
            let s = g.src[q as usize] as usize;
            h.x.push((p[0] - o[0]) as f32);
            h.y.push((p[1] - o[1]) as f32);
            h.z.push((p[2] - o[2]) as f32);
            h.vx.push(hot.vx[s]);
            h.vy.push(hot.vy[s]);
            h.vz.push(hot.vz[s]);
            h.rho.push(hot.rho[s]);
            h.irho.push(hot.irho[s]);
            h.press.push(hot.press[s]);
            if tens {
                h.tens.push(hot.tens[s]);
            }
            if tau {
                h.tau.push(hot.tau[s]);
            }
            if phase {
                h.phase.push(hot.phase[s]);
            }
        }
    }
}

impl Ghosts {
    /// Copies η and τ, computed after the ghosts were built (multiphase SPH path), from the
    /// particles they copy.
    pub fn refresh_eta_tau(&mut self, hot: &Hot) {
        let h = &mut self.hot;
        h.eta.clear();
        h.tau.clear();
        for &q in &self.perm {
            let s = self.src[q as usize] as usize;
            if !hot.eta.is_empty() {
                h.eta.push(hot.eta[s]);
            }
            if !hot.tau.is_empty() {
                h.tau.push(hot.tau[s]);
            }
        }
    }
}
