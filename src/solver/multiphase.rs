//! The fluid interaction of DualSPHysics 5.0-NNewtonian's multiphase solver (spec §2.2–2.4,
//! `JSphCpu_NN_FDA.cpp`, `JSphCpu_NN_SPH.cpp`): the Newtonian pressure and continuity terms
//! with per-phase masses, density diffusion between particles of one phase only, the
//! multiphase shifting rule, and the viscous term with the HBP effective viscosity.
//!
//! - FDA path (one pass): every pair gives its own strain rate, η is evaluated per pair with
//!   the neighbour's phase, then the Morris laminar term 2η/((r²+η_ε²)ρ_b)·(r·∇W)·v_ab or the
//!   constitutive term 2ηD·∇W/ρ_b.
//! - SPH path (three passes): pass 1 also sums the SPH velocity gradient; then η_a (and
//!   τ_a = 2η_aD_a) per particle with its own phase; pass 2 adds Morris' term with η_a+η_b
//!   (J.P. Morris, P.J. Fox, Y. Zhu, "Modeling low Reynolds number incompressible flows using
//!   SPH", J. Comput. Phys. 136 (1997) 214–226) or the divergence of τ_a+τ_b; with the
//!   published law and Morris' term, Morris' term for the power-law part and the divergence
//!   for the plastic part (rsph's own; see [`particle_eta`]).
//!
//! Boundary neighbours: mass MassBound, the particle's own phase, no-slip v_ab = 2v_a in the
//! viscous term, and on the SPH path η_b = η_a, τ_b = τ_a — all as DualSPHysics codes them.
//! rsph's extension, slip-mode mDBC walls (`NnConsts::slip_walls`, [`super::mdbc`]): each
//! wall with its own mass (0 when switched off) and v_ab = v_a − v_t,b with its tangential
//! velocity in the viscous term and the velocity gradient (its imposed velocity, zero, in the
//! continuity equation), so the slide feels the wall at its surface.
//!
//! Only scenes with `<nnphases>` run this; the Newtonian loop (`forces.rs`) has none of it.
//! Both passes run on the batched neighbour loop of [`super::batch`]: a particle's real
//! neighbours in one group are gathered into slots, with what depends on the neighbour's
//! phase (mass, whether it shares a's phase, its law), and the pair terms are branch-free
//! maps over the slots that vectorise, the law included ([`super::vmath`] gives it an exp
//! and ln without calls). Monomorphised over dimension, kernel, gradient path and viscous
//! treatment; the DDT variant and the law (DualSPHysics' or the published, with or without
//! the power law) pick one of a few small slot loops per batch, which keeps the number of
//! instances of the big loop at 16 per pass.

use std::marker::PhantomData;

use rayon::prelude::*;

use super::batch::{lane_max, lane_sum, real_mask, real_only, Batch, Contrib, BATCH, BLOCK};
use super::isa::Isa;
use super::cells::{Grid, Spans};
use super::bed_friction::{BedHot, WallSums};
use super::ddt::{DdtTerm, Fourtakas, Molteni};
use super::forces::{Counts, GhostGroups, Hot, CHUNK};
use super::kernel::Kernel;
use super::packed::{self, Layout};
use super::rheology::{self, Hbp32};
use super::shifting;
use super::sps::Sym;
use super::velgrad;
use crate::scene::ShiftMode;

/// One phase in the loop's units.
#[derive(Debug, Clone, Copy)]
pub struct PhaseHot {
    pub mass: f32,
    /// DDTkh·c_k = 2h·δ·c_k (0 when the phase gives no csound: DDT is off for it).
    pub khc: f32,
    pub hbp: Hbp32,
    /// rsph's bed friction ([`super::bed_friction`]; `on` false: none).
    pub bed: BedHot,
}

/// The density diffusion variant, with khc = 1 (each particle scales its sum by its phase's khc).
#[derive(Debug, Clone, Copy)]
pub enum NnDdt {
    None,
    Molteni(Molteni),
    Fourtakas(Fourtakas<false>),
    FourtakasFull(Fourtakas<true>),
}

impl NnDdt {
    #[inline(always)]
    fn active(&self) -> bool {
        !matches!(self, NnDdt::None)
    }
}

/// Everything the multiphase loops need besides the particles.
#[derive(Debug, Clone)]
pub struct NnConsts {
    /// (2h)²
    pub ks2: f32,
    /// η_ε² = 0.01h²
    pub eta2: f32,
    pub mass_bound: f32,
    pub phases: Vec<PhaseHot>,
    pub ddt: NnDdt,
    pub shift: ShiftMode,
    /// The published law with γ̇ = sqrt(2 D:D) instead of DualSPHysics' form.
    pub published: bool,
    /// SPH path, published law, Morris' term: the viscous stress split in two (see
    /// [`particle_eta`]); pass 2 takes Morris' term with the power-law part only and the
    /// divergence of the plastic stress.
    pub split: bool,
    /// The walls are slip-mode mDBC walls (rsph's extension; fixed, as the scene requires):
    /// their hot copy carries each one's mass and the tangential velocity of its viscous terms.
    pub slip_walls: bool,
    /// A wall neighbour switches the density diffusion off (DBC walls; with mDBC walls Molteni's
    /// term is not switched off, but walls have no phase, so they take no part in it).
    pub walls_stop_ddt: bool,
    /// The dt the step integrates these forces with (bed friction stops a particle within it).
    pub bed_dt: f32,
}

impl NnConsts {
    /// η for strain rate `d`, with the rheology of `ph` (and τ_max/Bi of `own`).
    #[inline(always)]
    fn eta(&self, d: &Sym, ph: &Hbp32, own: &Hbp32, fda: bool) -> f32 {
        if self.published {
            ph.eta_published(velgrad::shear_rate(d))
        } else {
            let ii = velgrad::second_invariant(d);
            // FDA: |D| = |II_D| (sic); SPH: sqrt(II_D), clamped where rounding makes it < 0.
            ph.eta_dsph(if fda { ii.abs() } else { ii.max(0.0).sqrt() }, own)
        }
    }
}

/// The particle a whose sums are being taken.
#[derive(Clone, Copy)]
struct Me {
    x: f32,
    y: f32,
    z: f32,
    v: [f32; 3],
    rho: f32,
    irho: f32,
    press: f32,
    tens: f32,
    phase: u8,
    eta: f32,
    tau: Sym,
}

impl Me {
    #[inline(always)]
    /// `stress`: pass 2 takes a divergence of τ (ViscoTreatment 3, or the split plastic part).
    fn load<const D3: bool, K: Kernel>(fl: &Hot, i: usize, pass2: bool, consteq: bool, stress: bool) -> Me {
        Me {
            x: fl.x[i],
            y: if D3 { fl.y[i] } else { 0.0 },
            z: fl.z[i],
            v: [fl.vx[i], if D3 { fl.vy[i] } else { 0.0 }, fl.vz[i]],
            rho: fl.rho[i],
            irho: fl.irho[i],
            press: fl.press[i],
            tens: if K::TENSILE { fl.tens[i] } else { 0.0 },
            phase: fl.phase[i],
            eta: if pass2 && !consteq { fl.eta[i] } else { 0.0 },
            tau: if pass2 && stress { fl.tau[i] } else { [0.0; 6] },
        }
    }

    /// v_ab for the neighbour in slot `s` of `b`.
    #[inline(always)]
    fn dv<const D3: bool>(&self, b: &Batch, s: usize) -> [f32; 3] {
        [self.v[0] - b.vx[s], if D3 { self.v[1] - b.vy[s] } else { 0.0 }, self.v[2] - b.vz[s]]
    }

    /// The v_ab of the viscous terms: no slip at a DBC wall neighbour (`BOUND`), where the wall
    /// mirrors the velocity (2v_a); `dv` with a slip-mode mDBC wall (`slip`: its velocity is
    /// then its tangential one) and with a fluid neighbour. Pass 1 scales it by
    /// 0 where a's phase has bed friction (its flush's `wall_visc`).
    #[inline(always)]
    fn dv_visc<const BOUND: bool>(&self, dv: [f32; 3], slip: bool) -> [f32; 3] {
        if BOUND && !slip {
            self.v.map(|v| 2.0 * v)
        } else {
            dv
        }
    }
}

#[derive(Clone, Copy, Default)]
struct Acc {
    ace: [f32; 3],
    ar: f32,
    delta: f32,
    ddt_off: bool,
    visc: f32,
    eta_max: f32,
    sh: [f32; 4],
    sh_cancel: bool,
    grad: Sym,
    /// Bed friction: the wall neighbours' sums.
    wall: WallSums,
    real: u32,
    checked: u32,
}

/// Scratch of the multiphase pair loops: the neighbour batch, what depends on the
/// neighbour's phase (gathered per slot next to the batch's fields) and the per-slot results
/// summed in lanes after each batch ([`super::batch`]).
struct Work {
    b: Batch,
    /// The neighbour's mass (MassBound for a boundary neighbour; 0 in padding).
    mass: [f32; BATCH],
    /// 1 where the neighbour is of a's phase (density diffusion), else 0.
    same: [f32; BATCH],
    /// 0 where the multiphase shifting rule skips the pair, else 1.
    shm: [f32; BATCH],
    /// FDA: the law of the neighbour's phase (a's for a boundary neighbour).
    hk: [f32; BATCH],
    hty: [f32; BATCH],
    hm: [f32; BATCH],
    hn: [f32; BATCH],
    /// 2D pass 1: the neighbour's phase index as f32 (its record's, [`packed`]).
    phf: [f32; BATCH],
    /// FDA pass 1: η of the pair, and |D| or γ̇ it is taken at; pass 2: η_b.
    eta: [f32; BATCH],
    dmag: [f32; BATCH],
    /// Pass 1: the kernel factor F, 1/(r²+η_ε²) and F·r² of each slot, for the slot loops
    /// after the main one.
    fac: [f32; BATCH],
    irr: [f32; BATCH],
    drfr: [f32; BATCH],
    /// Per-slot results, and τ_b in pass 2.
    c: Contrib,
    /// SPH path, pass 1: the batches of the chunk being walked, for pass 2 to replay
    /// (`None` when nothing replays them).
    rec: Option<ChunkPairs>,
}

/// The batches pass 1 flushed for the particles of one chunk, in order: which group and how
/// many neighbours each held, and their indices.
///
/// Why: the SPH-gradient path walks every particle's neighbours twice per interaction, at
/// the same positions, once for the gradients and once for the viscous term. Replaying pass
/// 1's batches in pass 2 spares the cell walk and the distance test of every candidate
/// (about three per real neighbour), and flushing the same batches keeps pass 2's sums, and
/// so its results, bit for bit those of a second walk.
///
/// A batch's indices are kept as 16-bit offsets from its smallest one: a batch comes from the
/// few cell rows (2D) or planes (3D) around one particle, so its indices span far less than
/// 2^16 unless planes are far apart in a large 3D case; such a batch keeps each index whole, as
/// two halves. On Lituya2D at dp 1 (218,042 particles) the lists with the velocity gradients
/// take 106 bytes per particle (Run.out's memory table) where whole indices made it 160.
#[derive(Debug, Default)]
pub struct ChunkPairs {
    /// The batches' indices, batch after batch: offsets from the batch's base, or in a wide
    /// batch each index as its low and its high half.
    j: Vec<u16>,
    /// One per non-empty batch: the group (bits 16..), wide (bit 15) and the neighbour count
    /// (bits 0..15); and the base its offsets are from.
    batches: Vec<[u32; 2]>,
    /// Per particle of the chunk, its first batch and its first entry in `j`; one more entry
    /// at the end.
    starts: Vec<[u32; 2]>,
}

const WIDE: u32 = 1 << 15;
const _: () = assert!(BATCH < WIDE as usize);

impl ChunkPairs {
    fn clear(&mut self) {
        self.j.clear();
        self.batches.clear();
        self.starts.clear();
        self.starts.push([0, 0]);
    }

    #[inline(always)]
    fn push(&mut self, gid: u32, j: &[u32]) {
        // Two plain reductions: they vectorise, one fold over a pair does not.
        let lo = j.iter().copied().min().unwrap_or(0);
        let hi = j.iter().copied().max().unwrap_or(0);
        if hi - lo <= u16::MAX as u32 {
            self.batches.push([gid << 16 | j.len() as u32, lo]);
            let at = self.j.len();
            self.j.resize(at + j.len(), 0);
            for (d, &v) in self.j[at..].iter_mut().zip(j) {
                *d = (v - lo) as u16;
            }
        } else {
            self.batches.push([gid << 16 | WIDE | j.len() as u32, 0]);
            self.j.extend(j.iter().flat_map(|&v| [v as u16, (v >> 16) as u16]));
        }
    }

    fn end_particle(&mut self) {
        self.starts.push([self.batches.len() as u32, self.j.len() as u32]);
    }

    /// Particle `q`'s batches, and the first entry of its first one in `j`.
    #[inline(always)]
    fn particle(&self, q: usize) -> (std::ops::Range<usize>, usize) {
        let ([b0, pos], [b1, _]) = (self.starts[q].map(|v| v as usize), self.starts[q + 1].map(|v| v as usize));
        (b0..b1, pos)
    }

    /// Batch `b`'s group, and its indices written to `out` (as many as it holds); moves `pos`
    /// (the batch's first entry in `j`) past it.
    #[inline(always)]
    fn unpack(&self, b: usize, pos: &mut usize, out: &mut [u32]) -> (usize, usize) {
        let [rec, base] = self.batches[b];
        let n = (rec & (WIDE - 1)) as usize;
        if rec & WIDE == 0 {
            for (o, &d) in out[..n].iter_mut().zip(&self.j[*pos..*pos + n]) {
                *o = base + d as u32;
            }
            *pos += n;
        } else {
            for (o, h) in out[..n].iter_mut().zip(self.j[*pos..*pos + 2 * n].chunks_exact(2)) {
                *o = h[0] as u32 | (h[1] as u32) << 16;
            }
            *pos += 2 * n;
        }
        ((rec >> 16) as usize, n)
    }
}

/// What the multiphase interaction keeps between calls, so its buffers are allocated once.
#[derive(Debug, Default)]
pub struct Buffers {
    /// SPH path: the velocity-gradient sums of pass 1.
    pub grad: Vec<Sym>,
    /// SPH path: pass 1's batches, which pass 2 replays.
    pub pairs: PairList,
}

/// The pair lists of one interaction, chunk by chunk ([`CHUNK`] particles each).
#[derive(Debug, Default)]
pub struct PairList {
    chunks: Vec<ChunkPairs>,
}

impl PairList {
    /// Bytes held (capacity), for the memory report.
    pub fn bytes(&self) -> usize {
        self.chunks.iter().map(|c| 2 * c.j.capacity() + 8 * (c.batches.capacity() + c.starts.capacity())).sum()
    }
}

impl Work {
    /// Boxed: about 45 KB, too much for a rayon worker's stack frame.
    fn new() -> Box<Work> {
        let z = [0.0f32; BATCH];
        Box::new(Work { b: Batch::new(), mass: z, same: z, shm: z, hk: z, hty: z, hm: z, hn: z, phf: z, eta: z, dmag: z, fac: z, irr: z, drfr: z, c: Contrib::new(), rec: None })
    }

    /// Gathers the batch's fields and the neighbours' phase data (`BOUND`: a boundary group,
    /// whose particles take a's phase and MassBound; `LAW`: also the law of each neighbour's
    /// phase), in 2D from the group's packed records.
    #[inline(always)]
    fn gather<I: Isa, const D3: bool, const BOUND: bool, const LAW: bool, K: Kernel>(&mut self, nc: &NnConsts, me: &Me, g: &Hot) {
        let (n, np) = (self.b.s.n.min(BATCH), self.b.padded().min(BATCH));
        let pha = &nc.phases[me.phase as usize];
        if D3 {
            self.gather_fields::<BOUND, K>(nc, me, g, n, np);
        } else {
            let b = &mut self.b;
            b.s.j[n..np].fill(g.rec.len() as u32 - 1);
            packed::gather::<I>(&g.rec, &b.s.j, np, [&mut b.vx, &mut b.vz, &mut b.rho, &mut b.irho, &mut b.press, &mut b.tens, &mut self.mass, &mut self.phf]);
            for k in n..np {
                (b.s.dx[k], b.s.dz[k], b.s.rr2[k]) = (0.0, 0.0, nc.ks2);
            }
            let (same, shm) = (&mut self.same[..np], &mut self.shm[..np]);
            if BOUND {
                same.fill(0.0);
                let rm = real_mask(n, np);
                for k in 0..np {
                    shm[k] = real_only(1.0, rm[k]);
                }
            } else {
                // The padding record's phase is no particle's: same 0, and skipped (shm 0).
                let (pa, ma, phf, mass) = (me.phase as f32, pha.mass, &self.phf[..np], &self.mass[..np]);
                for k in 0..np {
                    let skip = phf[k] != pa && ma > mass[k];
                    (same[k], shm[k]) = ((phf[k] == pa) as u8 as f32, (!skip) as u8 as f32);
                }
            }
        }
        if LAW {
            let (phases, hk, hty, hm, hn) = (&nc.phases[..], &mut self.hk[..np], &mut self.hty[..np], &mut self.hm[..np], &mut self.hn[..np]);
            for k in 0..np {
                let ph = if BOUND || k >= n {
                    pha
                } else if D3 {
                    &phases[g.phase[self.b.s.j[k] as usize] as usize]
                } else {
                    &phases[self.phf[k] as usize]
                };
                (hk[k], hty[k], hm[k], hn[k]) = (ph.hbp.k, ph.hbp.tau_y, ph.hbp.m, ph.hbp.n);
            }
        }
    }

    /// 3D: [`Work::gather`] field by field, and the mass and the phase rules through each
    /// neighbour's phase index.
    #[inline(always)]
    fn gather_fields<const BOUND: bool, K: Kernel>(&mut self, nc: &NnConsts, me: &Me, g: &Hot, n: usize, np: usize) {
        let slip = BOUND && nc.slip_walls;
        let [vx, vy, vz] = viscous_vel(g, slip);
        self.b.gather::<true>(vx, vy, vz, &g.rho, &g.irho, &g.press, if K::TENSILE { &g.tens } else { &[] }, nc.ks2);
        let pha = &nc.phases[me.phase as usize];
        // Local slices, and the real slots apart from the padding: in one loop with a branch
        // on k < n and the Vec headers re-read after every store, this was a tenth of pass 1.
        let (phase, phases, j) = (&g.phase[..], &nc.phases[..], &self.b.s.j[..n]);
        let (masses, same, shm) = (&mut self.mass[..np], &mut self.same[..np], &mut self.shm[..np]);
        for k in 0..n {
            (masses[k], same[k], shm[k]) = if BOUND {
                (if slip { g.wmass[j[k] as usize] } else { nc.mass_bound }, 0.0, 1.0)
            } else {
                let pb = phase[j[k] as usize];
                let ph = &phases[pb as usize];
                // A lighter phase does not pull a heavier particle.
                let skip = pb != me.phase && pha.mass > ph.mass;
                (ph.mass, (pb == me.phase) as u8 as f32, (!skip) as u8 as f32)
            };
        }
        for k in n..np {
            (masses[k], same[k], shm[k]) = (0.0, 0.0, 0.0);
        }
    }
}

/// The velocity a group's particles enter the pair terms with: a slip-mode wall's tangential
/// one (`slip`), else the particle's.
#[inline(always)]
fn viscous_vel(g: &Hot, slip: bool) -> [&[f32]; 3] {
    if slip {
        [&g.tvx, &g.tvy, &g.tvz]
    } else {
        [&g.vx, &g.vy, &g.vz]
    }
}

/// What a pass does with each full batch of real neighbours in group `g` (`BOUND`: a
/// boundary group); empties the batch. A trait so each group gets its own inlined copy with
/// `BOUND` a constant.
trait Flush {
    fn flush<const BOUND: bool>(&self, w: &mut Work, acc: &mut Acc, g: &Hot);
}

/// Visits the real neighbours of `me` in one group batch by batch: the distance pre-pass
/// per block of candidates, and a flush each time the batch fills and at the end.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn group<I: Isa, const D3: bool, const BOUND: bool, F: Flush>(f: &F, ks2: f32, sp: &Spans, me: &Me, g: &Hot, gid: u32, begin: &[u32], w: &mut Work, acc: &mut Acc) {
    if g.is_empty() {
        return;
    }
    for (lo, hi) in sp.ranges(begin) {
        acc.checked += (hi - lo) as u32;
        let mut b0 = lo;
        while b0 < hi {
            let b1 = (b0 + BLOCK).min(hi);
            if w.b.full() {
                recorded_flush::<BOUND, F>(f, gid, w, acc, g);
            }
            let ys = if D3 { &g.y[b0..b1] } else { &g.x[b0..b1] };
            w.b.s.append::<I, D3>(me.x, me.y, me.z, b0, &g.x[b0..b1], ys, &g.z[b0..b1], ks2);
            b0 = b1;
        }
    }
    recorded_flush::<BOUND, F>(f, gid, w, acc, g);
}

/// `f.flush`, keeping the batch for pass 2 when pass 1 records ([`ChunkPairs`]).
#[inline(always)]
fn recorded_flush<const BOUND: bool, F: Flush>(f: &F, gid: u32, w: &mut Work, acc: &mut Acc, g: &Hot) {
    if let Some(r) = &mut w.rec {
        let n = w.b.s.n;
        if n > 0 {
            r.push(gid, &w.b.s.j[..n]);
        }
    }
    f.flush::<BOUND>(w, acc, g);
}

/// Visits every real neighbour of `me`: fluid, boundary, then the periodic copies of both.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn neighbours<I: Isa, const D3: bool, F: Flush>(f: &F, ks2: f32, grid: &Grid, me: &Me, fl: &Hot, fbegin: &[u32], bd: &Hot, bbegin: &[u32], gh: &GhostGroups, w: &mut Work, acc: &mut Acc) {
    let sp = grid.spans([me.x, me.y, me.z], ks2.sqrt());
    group::<I, D3, false, F>(f, ks2, &sp, me, fl, 0, fbegin, w, acc);
    group::<I, D3, true, F>(f, ks2, &sp, me, bd, 1, bbegin, w, acc);
    group::<I, D3, false, F>(f, ks2, &sp, me, &gh.fluid.hot, 2, &gh.fluid.begin, w, acc);
    group::<I, D3, true, F>(f, ks2, &sp, me, &gh.bound.hot, 3, &gh.bound.begin, w, acc);
}

/// Pass 1's batches of `me` (particle `q` of the chunk `cp`) again, in the same order and
/// with the same offsets and r² as the walk computed them ([`ChunkPairs`]).
#[inline(always)]
fn replay<const D3: bool, F: Flush>(f: &F, cp: &ChunkPairs, q: usize, me: &Me, groups: [&Hot; 4], w: &mut Work, acc: &mut Acc) {
    let (batches, mut pos) = cp.particle(q);
    for b in batches {
        let s = &mut w.b.s;
        let (gid, n) = cp.unpack(b, &mut pos, &mut s.j);
        let g = groups[gid];
        if D3 {
            let (gx, gy, gz) = (&g.x[..], &g.y[..], &g.z[..]);
            for k in 0..n {
                let ju = s.j[k] as usize;
                // The arithmetic of `Slots::append`.
                let (dx, dy, dz) = (me.x - gx[ju], me.y - gy[ju], me.z - gz[ju]);
                (s.dx[k], s.dy[k], s.dz[k]) = (dx, dy, dz);
                s.rr2[k] = dx * dx + dy * dy + dz * dz;
            }
        }
        // (In 2D the flush reads the positions with the rest of the record.)
        s.n = n;
        if gid & 1 == 1 {
            f.flush::<true>(w, acc, g);
        } else {
            f.flush::<false>(w, acc, g);
        }
    }
}

/// τ·fr for a symmetric τ.
#[inline(always)]
fn tau_dot(t: &Sym, fr: [f32; 3]) -> [f32; 3] {
    [
        t[0] * fr[0] + t[1] * fr[1] + t[2] * fr[2],
        t[1] * fr[0] + t[3] * fr[1] + t[4] * fr[2],
        t[2] * fr[0] + t[4] * fr[1] + t[5] * fr[2],
    ]
}

/// 2D: the four groups' records for pass 1 ([`packed`]); nothing in 3D.
pub fn pack_pass1<const D3: bool>(nc: &NnConsts, fl: &mut Hot, bd: &mut Hot, gh: &mut GhostGroups) {
    if D3 {
        return;
    }
    let masses: Vec<f32> = nc.phases.iter().map(|p| p.mass).collect();
    packed::pack_pass1(fl, None, &masses);
    packed::pack_pass1(&mut gh.fluid.hot, None, &masses);
    packed::pack_pass1(bd, Some(nc.mass_bound), &[]);
    packed::pack_pass1(&mut gh.bound.hot, Some(nc.mass_bound), &[]);
}

/// 2D: the four groups' records turned into pass 2's, once η is known (and copied to the
/// periodic ghosts).
pub fn pack_pass2<const D3: bool>(fl: &mut Hot, bd: &mut Hot, gh: &mut GhostGroups) {
    if !D3 {
        for g in [fl, bd, &mut gh.fluid.hot, &mut gh.bound.hot] {
            packed::to_pass2(g);
        }
    }
}

/// The per-particle outputs of pass 1.
pub struct Pass1Out<'a> {
    pub ace: &'a mut [[f32; 3]],
    pub ar: &'a mut [f32],
    pub shift: &'a mut [[f32; 4]],
    /// SPH path: the velocity-gradient sums (empty on the FDA path).
    pub grad: &'a mut [Sym],
}

/// Pass 1 of both paths: pressure, continuity, DDT, shifting sums and either (FDA) the
/// viscous term with η per pair or (`SPH`) the velocity-gradient sums. Returns the counts
/// (with the largest η of the FDA pairs). With `pairs`, keeps every particle's batches for
/// [`pass2`].
#[allow(clippy::too_many_arguments)]
pub fn pass1<I: Isa, const D3: bool, const SPH: bool, const CONSTEQ: bool, K: Kernel>(
    k: &K,
    nc: &NnConsts,
    grid: &Grid,
    fl: &Hot,
    fbegin: &[u32],
    bd: &Hot,
    bbegin: &[u32],
    gh: &GhostGroups,
    out: Pass1Out<'_>,
    pairs: Option<&mut PairList>,
) -> Counts {
    let n = fl.len();
    let shift_on = nc.shift != ShiftMode::None;
    assert!(out.ace.len() == n && out.ar.len() == n && out.shift.len() == if shift_on { n } else { 0 } && fl.phase.len() == n);
    assert!(!SPH || out.grad.len() == n);
    assert!(D3 || [fl, bd, &gh.fluid.hot, &gh.bound.hot].iter().all(|g| g.is_empty() || (g.rec_layout == Layout::Pass1 && g.rec.len() == g.len() + 1)), "2D pass 1 needs its packed records");
    let nchunks = n.div_ceil(CHUNK);
    let grad_c: Vec<&mut [Sym]> = if SPH { out.grad.chunks_mut(CHUNK).collect() } else { (0..nchunks).map(|_| <&mut [Sym]>::default()).collect() };
    let shift_c: Vec<&mut [[f32; 4]]> = if shift_on { out.shift.chunks_mut(CHUNK).collect() } else { (0..nchunks).map(|_| <&mut [[f32; 4]]>::default()).collect() };
    let pairs_c: Vec<Option<&mut ChunkPairs>> = match pairs {
        Some(p) => {
            p.chunks.resize_with(nchunks, ChunkPairs::default);
            p.chunks.iter_mut().map(Some).collect()
        }
        None => (0..nchunks).map(|_| None).collect(),
    };
    let bound_cancels = matches!(nc.shift, ShiftMode::IgnoreBound | ShiftMode::IgnoreFixed);
    let pow = nc.phases.iter().any(|p| p.hbp.n != 1.0);
    out.ace
        .par_chunks_mut(CHUNK)
        .zip(out.ar.par_chunks_mut(CHUNK))
        .zip(shift_c.into_par_iter())
        .zip(grad_c.into_par_iter())
        .zip(pairs_c.into_par_iter())
        .enumerate()
        .map_init(Work::new, |w, (ci, ((((ace_c, ar_c), sh_c), gr_c), mut pr_c))| I::run(#[inline(always)] || {
            let mut counts = Counts::default();
            // The chunk's list, moved into the worker's scratch while it is walked (no copy).
            w.rec = pr_c.as_deref_mut().map(|cp| {
                let mut r = std::mem::take(cp);
                r.clear();
                r
            });
            for q in 0..ace_c.len() {
                let i = ci * CHUNK + q;
                let me = Me::load::<D3, K>(fl, i, false, CONSTEQ, CONSTEQ);
                let pha = &nc.phases[me.phase as usize];
                let mut acc = Acc::default();
                let bed = pha.bed.on();
                let f = Pass1::<I, D3, SPH, CONSTEQ, K> { k, nc, me, pow, shift_on, bound_cancels, bed, isa: PhantomData };
                neighbours::<I, D3, _>(&f, nc.ks2, grid, &me, fl, fbegin, bd, bbegin, gh, w, &mut acc);
                ace_c[q] = acc.ace;
                if bed {
                    let af = pha.bed.accel(&acc.wall, me.v, me.z, nc.bed_dt);
                    for c in 0..3 {
                        ace_c[q][c] += af[c];
                    }
                }
                ar_c[q] = acc.ar + if nc.ddt.active() && !acc.ddt_off { acc.delta * pha.khc } else { 0.0 };
                if SPH {
                    gr_c[q] = acc.grad;
                }
                if shift_on {
                    sh_c[q] = if acc.sh_cancel { [0.0, 0.0, 0.0, f32::MAX] } else { acc.sh };
                }
                counts.visc_max = counts.visc_max.max(acc.visc);
                counts.eta_max = counts.eta_max.max(acc.eta_max);
                counts.real += acc.real as u64;
                counts.checked += acc.checked as u64;
                if let Some(r) = &mut w.rec {
                    r.end_particle();
                }
            }
            if let (Some(cp), Some(r)) = (pr_c, w.rec.take()) {
                *cp = r;
            }
            counts
        }))
        .reduce(Counts::default, Counts::merge)
}

/// The velocity-gradient components a pass-1 pair adds to, in 2D and in 3D: in 2D xy, yy and
/// yz are products with v_y = 0 and ∂W/∂y = 0, so they stay exactly +0.
const GRAD_COMPONENTS: [&[usize]; 2] = [&[0, 2, 5], &[0, 1, 2, 3, 4, 5]];

/// Pass 1's work on a batch.
struct Pass1<'a, I: Isa, const D3: bool, const SPH: bool, const CONSTEQ: bool, K: Kernel> {
    k: &'a K,
    nc: &'a NnConsts,
    me: Me,
    /// Some phase has n ≠ 1 (else the law needs no powf).
    pow: bool,
    shift_on: bool,
    bound_cancels: bool,
    /// a's phase has bed friction.
    bed: bool,
    isa: PhantomData<I>,
}

/// Density diffusion of every slot (0 between phases and in padding).
#[inline(always)]
fn ddt_slots<T: DdtTerm>(t: &T, rho_a: f32, w: &mut Work, np: usize) {
    // Bounded by BATCH so the bounds checks go: with them the loop vectorises but keeps its
    // last eight slots scalar, which was most of its time.
    let np = np.min(BATCH);
    for s in 0..np {
        w.c.delta[s] = t.pair(rho_a, w.b.rho[s], w.b.irho[s], w.b.s.dz[s], w.irr[s], w.drfr[s], w.mass[s]) * w.same[s];
    }
}

/// FDA: η of every slot from its |D| (or γ̇), with the law of the neighbour's phase and
/// τ_max, Bi of a's (`own`).
#[inline(always)]
fn eta_slots<const PUBLISHED: bool, const POW: bool>(w: &mut Work, own: &Hbp32, np: usize) {
    let np = np.min(BATCH); // as in ddt_slots
    for s in 0..np {
        w.eta[s] = if PUBLISHED {
            let (plastic, power) = rheology::published_law::<POW>(w.dmag[s], w.hk[s], w.hty[s], w.hm[s], w.hn[s]);
            plastic + power
        } else {
            rheology::dsph_law::<POW>(w.dmag[s], w.hk[s], w.hty[s], w.hm[s], w.hn[s], own.tau_max, own.bi_multi)
        };
    }
}

impl<I: Isa, const D3: bool, const SPH: bool, const CONSTEQ: bool, K: Kernel> Flush for Pass1<'_, I, D3, SPH, CONSTEQ, K> {
    #[inline(always)]
    fn flush<const BOUND: bool>(&self, w: &mut Work, acc: &mut Acc, g: &Hot) {
        let n = w.b.s.n;
        if n == 0 {
            return;
        }
        let (k, nc, me) = (self.k, self.nc, &self.me);
        acc.real += n as u32;
        let ddt_on = nc.ddt.active();
        if ddt_on && BOUND && nc.walls_stop_ddt {
            acc.ddt_off = true;
        }
        let sh_on = self.shift_on && !(BOUND && self.bound_cancels);
        if self.shift_on && !sh_on {
            acc.sh_cancel = true;
        }
        if SPH {
            w.gather::<I, D3, BOUND, false, K>(nc, me, g);
        } else {
            w.gather::<I, D3, BOUND, true, K>(nc, me, g);
        }
        let np = w.b.padded().min(BATCH);
        // 0 at a wall where a's phase has bed friction (the friction is the wall's grip), else
        // 1: a factor, not a branch, so the slot loops stay vectorised.
        let wall_visc = if BOUND && self.bed { 0.0f32 } else { 1.0 };
        // The terms that do not need η, branch-free over the slots (padding gives F = 0).
        let rm = real_mask(n, np);
        for s in 0..np {
            let b = &w.b;
            let (dx, dz, rr2) = (b.s.dx[s], b.s.dz[s], b.s.rr2[s]);
            let dy = if D3 { b.s.dy[s] } else { 0.0 };
            let fac = real_only(k.fac(rr2), rm[s]);
            let fr = [fac * dx, fac * dy, fac * dz];
            let (mass, irho_b) = (w.mass[s], b.irho[s]);
            let irr = 1.0 / (rr2 + nc.eta2);
            let mut prs = (me.press + b.press[s]) * (me.irho * irho_b);
            if K::TENSILE {
                prs += k.tensil_f(rr2) * (me.tens + b.tens[s]);
            }
            let p_vpm = -prs * mass;
            let dv = me.dv::<D3>(b, s);
            // A slip-mode wall's imposed velocity (zero: fixed) in the continuity equation.
            let dvc = if BOUND && nc.slip_walls { me.v } else { dv };
            w.c.ar[s] = mass * (dvc[0] * fr[0] + dvc[1] * fr[1] + dvc[2] * fr[2]) * (me.rho * irho_b);
            let drfr = fac * rr2;
            (w.fac[s], w.irr[s], w.drfr[s]) = (fac, irr, drfr);
            let dot = dx * dv[0] + dy * dv[1] + dz * dv[2];
            w.c.visc[s] = dot * irr;
            let dvv = me.dv_visc::<BOUND>(dv, nc.slip_walls).map(|c| c * wall_visc);
            if SPH {
                let mut gr = [0.0f32; 6];
                velgrad::sph_grad_pair(&mut gr, mass * irho_b, dvv, fr);
                for q in GRAD_COMPONENTS[D3 as usize] {
                    w.c.grad[*q][s] = gr[*q];
                }
            } else {
                let d = velgrad::fda_strain(dvv, [dx, dy, dz], rr2);
                // FDA: |D| = |II_D| (sic), or γ̇ for the published law.
                w.dmag[s] = if nc.published { velgrad::shear_rate(&d) } else { velgrad::second_invariant(&d).abs() };
            }
            w.c.ace[0][s] = p_vpm * fr[0];
            if D3 {
                w.c.ace[1][s] = p_vpm * fr[1];
            }
            w.c.ace[2][s] = p_vpm * fr[2];
        }
        if BOUND && self.bed {
            let b = &w.b;
            for s in 0..n.min(BATCH) {
                let dy = if D3 { b.s.dy[s] } else { 0.0 };
                let c = -w.mass[s] * me.irho * b.irho[s] * w.fac[s];
                acc.wall.add(c, [b.s.dx[s], dy, b.s.dz[s]], me.press + b.press[s]);
            }
        }
        if sh_on {
            // A loop of its own: a run-time condition inside the main loop keeps it scalar.
            for s in 0..np {
                let (fac, b) = (w.fac[s], &w.b);
                let dy = if D3 { b.s.dy[s] } else { 0.0 };
                let fr = [fac * b.s.dx[s], fac * dy, fac * b.s.dz[s]];
                let mut sh = [0.0f32; 4];
                shifting::add_pair(&mut sh, w.mass[s] * w.shm[s], b.irho[s], fr, w.drfr[s]);
                for q in 0..4 {
                    w.c.sh[q][s] = sh[q];
                }
            }
        }
        if ddt_on && !BOUND {
            match &nc.ddt {
                NnDdt::None => {}
                NnDdt::Molteni(t) => ddt_slots(t, me.rho, w, np),
                NnDdt::Fourtakas(t) => ddt_slots(t, me.rho, w, np),
                NnDdt::FourtakasFull(t) => ddt_slots(t, me.rho, w, np),
            }
        }
        if !SPH {
            let own = &nc.phases[me.phase as usize].hbp;
            match (nc.published, self.pow) {
                (true, true) => eta_slots::<true, true>(w, own, np),
                (true, false) => eta_slots::<true, false>(w, own, np),
                (false, true) => eta_slots::<false, true>(w, own, np),
                (false, false) => eta_slots::<false, false>(w, own, np),
            }
            for s in 0..np {
                let b = &w.b;
                let (dx, dz, rr2) = (b.s.dx[s], b.s.dz[s], b.s.rr2[s]);
                let dy = if D3 { b.s.dy[s] } else { 0.0 };
                let dvv = me.dv_visc::<BOUND>(me.dv::<D3>(b, s), nc.slip_walls).map(|c| c * wall_visc);
                let (eta, mass, irho_b) = (w.eta[s], w.mass[s], b.irho[s]);
                let a = if CONSTEQ {
                    let fac = w.fac[s];
                    let t = tau_dot(&velgrad::fda_strain(dvv, [dx, dy, dz], rr2), [fac * dx, fac * dy, fac * dz]);
                    let c = 2.0 * eta * mass * irho_b;
                    [c * t[0], c * t[1], c * t[2]]
                } else {
                    let vtemp = mass * 2.0 * eta * w.irr[s] * irho_b * w.drfr[s];
                    [vtemp * dvv[0], vtemp * dvv[1], vtemp * dvv[2]]
                };
                for q in [0, 1, 2] {
                    if D3 || q != 1 {
                        w.c.ace[q][s] += a[q];
                    }
                }
            }
            // The largest η of the real pairs (padding is at |D| = 0, the law's largest).
            w.eta[n..np].fill(0.0);
            acc.eta_max = acc.eta_max.max(lane_max(&w.eta, np));
        }
        acc.ace[0] += lane_sum(&w.c.ace[0], np);
        if D3 {
            acc.ace[1] += lane_sum(&w.c.ace[1], np);
        }
        acc.ace[2] += lane_sum(&w.c.ace[2], np);
        acc.ar += lane_sum(&w.c.ar, np);
        if ddt_on && !BOUND {
            acc.delta += lane_sum(&w.c.delta, np);
        }
        acc.visc = acc.visc.max(lane_max(&w.c.visc, np));
        if sh_on {
            // As coded in DualSPHysics, a skipped pair drops the x sum so far.
            // The last real slot the shifting rule skips (padding has shm 0 too).
            let last_skip = if BOUND { None } else { w.shm[..n.min(BATCH)].iter().rposition(|&v| v == 0.0) };
            if let Some(l) = last_skip {
                acc.sh[0] = 0.0;
                w.c.sh[0][..=l].fill(0.0);
            }
            for q in 0..4 {
                acc.sh[q] += lane_sum(&w.c.sh[q], np);
            }
        }
        if SPH {
            for q in GRAD_COMPONENTS[D3 as usize] {
                acc.grad[*q] += lane_sum(&w.c.grad[*q], np);
            }
        }
        w.b.s.n = 0;
    }
}

/// SPH path, between the passes: D_a from the gradient sums, η_a with the particle's own
/// phase, and τ_a = 2η_aD_a (`CONSTEQ`). Writes `eta` (and `tau`); returns max η.
///
/// `split` (the published law with Morris' term): `eta` gets the power-law part Kγ̇^(n−1)
/// and `tau` the plastic stress τ_p = 2·τ_y(1 − e^(−mγ̇))/γ̇·D, whose divergence pass 2 adds.
/// Why: where τ_y is most of the stress (near the yield surface, and everywhere in a thin
/// sheared layer) the shear rate follows from the small excess τ − τ_y, so η = τ_y/γ̇ + K
/// taken from the kernel-smoothed γ̇ but applied by Morris' term to the pair's own velocity
/// difference gives a stress off by τ_y times their mismatch. As a stress, the plastic part
/// is τ_y·D/|D| once yielded, independent of how γ̇ is smoothed. The Newtonian-like part stays
/// with Morris' term, which keeps the no-slip wall and the coupling between neighbouring
/// particles that the divergence form alone lacks (with the whole stress as a divergence,
/// ViscoTreatment 3, the plug of a Bingham channel kept accelerating in a trial run).
/// Splitting a Newtonian part (Morris) from an extra stress (divergence) is how SPH models of
/// viscoelastic fluids treat solvent and polymer, e.g. M. Ellero, R.I. Tanner, "SPH
/// simulations of transient viscoelastic flows at low Reynolds number", J. Non-Newtonian
/// Fluid Mech. 132 (2005) 61–72. The returned maximum is of the whole η (it sets the viscous
/// time step).
pub fn particle_eta<I: Isa, const CONSTEQ: bool>(
    nc: &NnConsts,
    grad: &[Sym],
    phase: &[u8],
    eta: &mut [f32],
    tau: &mut [Sym],
    split: bool,
) -> f32 {
    let stress = CONSTEQ || split;
    assert!(
        grad.len() == eta.len() && phase.len() == eta.len() && (!stress || tau.len() == eta.len())
    );
    let tau_c: Vec<&mut [Sym]> = if stress {
        tau.chunks_mut(CHUNK).collect()
    } else {
        (0..eta.len().div_ceil(CHUNK))
            .map(|_| <&mut [Sym]>::default())
            .collect()
    };
    eta.par_chunks_mut(CHUNK)
        .zip(tau_c.into_par_iter())
        .enumerate()
        .map(|(ci, (e_c, t_c))| I::run(#[inline(always)] || {
            let mut m = 0.0f32;
            for q in 0..e_c.len() {
                let i = ci * CHUNK + q;
                let d = velgrad::sph_strain(&grad[i]);
                let ph = &nc.phases[phase[i] as usize].hbp;
                if split && !CONSTEQ {
                    let (plastic, power) = ph.published_parts(velgrad::shear_rate(&d));
                    e_c[q] = power;
                    t_c[q] = d.map(|x| 2.0 * plastic * x);
                    m = m.max(plastic + power);
                    continue;
                }
                let e = nc.eta(&d, ph, ph, false);
                e_c[q] = e;
                if CONSTEQ {
                    t_c[q] = d.map(|x| 2.0 * e * x);
                }
                m = m.max(e);
            }
            m
        }))
        .reduce(|| 0.0, f32::max)
}

/// SPH path, pass 2: adds the viscous acceleration (Morris with η_a+η_b, the divergence of
/// τ_a+τ_b, or with `split` both) to `ace`, over the batches pass 1 kept in `pairs`. Reads
/// `eta`/`tau` of the hot copies (ghosts refreshed); the positions must be pass 1's.
#[allow(clippy::too_many_arguments)]
pub fn pass2<I: Isa, const D3: bool, const CONSTEQ: bool, K: Kernel>(
    k: &K,
    nc: &NnConsts,
    fl: &Hot,
    bd: &Hot,
    gh: &GhostGroups,
    pairs: &PairList,
    ace: &mut [[f32; 3]],
) {
    assert!(ace.len() == fl.len() && pairs.chunks.len() == fl.len().div_ceil(CHUNK));
    let stress = CONSTEQ || nc.split;
    let groups = [fl, bd, &gh.fluid.hot, &gh.bound.hot];
    assert!(D3 || groups.iter().all(|g| g.is_empty() || (g.rec_layout == Layout::Pass2 && g.rec.len() == g.len() + 1)), "2D pass 2 needs its packed records");
    ace.par_chunks_mut(CHUNK).zip(pairs.chunks.par_iter()).enumerate().for_each_init(Work::new, |w, (ci, (ace_c, cp))| I::run(#[inline(always)] || {
        assert!(cp.starts.len() == ace_c.len() + 1);
        for q in 0..ace_c.len() {
            let i = ci * CHUNK + q;
            let me = Me::load::<D3, K>(fl, i, true, CONSTEQ, stress);
            let mut acc = Acc::default();
            let bed = nc.phases[me.phase as usize].bed.on();
            if stress {
                let f = Pass2::<I, D3, CONSTEQ, true, K> { k, nc, me, bed, isa: PhantomData };
                replay::<D3, _>(&f, cp, q, &me, groups, w, &mut acc);
            } else {
                let f = Pass2::<I, D3, CONSTEQ, false, K> { k, nc, me, bed, isa: PhantomData };
                replay::<D3, _>(&f, cp, q, &me, groups, w, &mut acc);
            }
            let a = &mut ace_c[q];
            a[0] += acc.ace[0];
            if D3 {
                a[1] += acc.ace[1];
            }
            a[2] += acc.ace[2];
        }
    }));
}

/// Pass 2's work on a batch; `STRESS`: a divergence of τ (ViscoTreatment 3, or the split
/// plastic part).
struct Pass2<'a, I: Isa, const D3: bool, const CONSTEQ: bool, const STRESS: bool, K: Kernel> {
    k: &'a K,
    nc: &'a NnConsts,
    me: Me,
    /// a's phase has bed friction: its walls take no part in the viscous term.
    bed: bool,
    isa: PhantomData<I>,
}

impl<I: Isa, const D3: bool, const CONSTEQ: bool, const STRESS: bool, K: Kernel> Flush for Pass2<'_, I, D3, CONSTEQ, STRESS, K> {
    #[inline(always)]
    fn flush<const BOUND: bool>(&self, w: &mut Work, acc: &mut Acc, g: &Hot) {
        let n = w.b.s.n;
        if n == 0 {
            return;
        }
        if BOUND && self.bed {
            w.b.s.n = 0;
            return;
        }
        let (k, nc, me) = (self.k, self.nc, &self.me);
        let np = w.b.padded().min(BATCH);
        let n = n.min(BATCH);
        // The neighbour's mass and η (a's own η for a boundary neighbour, as DualSPHysics
        // codes it); padding gets mass 0 and a finite η. Real slots and padding in loops of
        // their own, over local slices (as in `Work::gather`).
        if D3 {
            let slip = BOUND && nc.slip_walls;
            let [vx, vy, vz] = viscous_vel(g, slip);
            w.b.gather_vel::<true>(vx, vy, vz, &g.irho, nc.ks2);
            let (phase, phases, etas, j) = (&g.phase[..], &nc.phases[..], &g.eta[..], &w.b.s.j[..n]);
            let (masses, eta_b) = (&mut w.mass[..np], &mut w.eta[..np]);
            for s in 0..n {
                (masses[s], eta_b[s]) = if BOUND {
                    (if slip { g.wmass[j[s] as usize] } else { nc.mass_bound }, me.eta)
                } else {
                    let j = j[s] as usize;
                    (phases[phase[j] as usize].mass, if CONSTEQ { 0.0 } else { etas[j] })
                };
            }
            for s in n..np {
                (masses[s], eta_b[s]) = (0.0, 1.0);
            }
        } else {
            // The replay left only the indices: positions, velocities, mass and η from the
            // records, then the offsets and r² as `Slots::append` computes them (2D:
            // dx² + 0 + dz², the +0 exact).
            let b = &mut w.b;
            b.s.j[n..np].fill(g.rec.len() as u32 - 1);
            packed::gather::<I>(&g.rec, &b.s.j, np, [&mut b.s.dx, &mut b.s.dz, &mut b.vx, &mut b.vz, &mut b.irho, &mut w.mass, &mut w.eta, &mut b.press]);
            let (dx, dz, rr2) = (&mut b.s.dx[..np], &mut b.s.dz[..np], &mut b.s.rr2[..np]);
            for s in 0..np {
                let (x, z) = (me.x - dx[s], me.z - dz[s]);
                (dx[s], dz[s], rr2[s]) = (x, z, x * x + z * z);
            }
            for s in n..np {
                (dx[s], dz[s], rr2[s]) = (0.0, 0.0, nc.ks2);
            }
            if BOUND {
                w.eta[..n].fill(me.eta);
            }
        }
        if STRESS {
            let (taus, j, tau_b) = (&g.tau[..], &w.b.s.j[..n], &mut w.c.tau);
            for s in 0..np {
                let tau = if s >= n {
                    [0.0; 6]
                } else if BOUND {
                    me.tau
                } else {
                    taus[j[s] as usize]
                };
                for c in 0..6 {
                    tau_b[c][s] = tau[c];
                }
            }
        }
        let rm = real_mask(n, np);
        for s in 0..np {
            let b = &w.b;
            let (dx, dz, rr2) = (b.s.dx[s], b.s.dz[s], b.s.rr2[s]);
            let dy = if D3 { b.s.dy[s] } else { 0.0 };
            let fac = real_only(k.fac(rr2), rm[s]);
            let fr = [fac * dx, fac * dy, fac * dz];
            let (mass, irho_b) = (w.mass[s], b.irho[s]);
            let mut a = [0.0f32; 3];
            if STRESS {
                let ts: Sym = std::array::from_fn(|c| me.tau[c] + w.c.tau[c][s]);
                let t = tau_dot(&ts, fr);
                let c = mass * irho_b;
                a = [c * t[0], c * t[1], c * t[2]];
            }
            if !CONSTEQ {
                let dvv = me.dv_visc::<BOUND>(me.dv::<D3>(b, s), nc.slip_walls);
                let eb = w.eta[s];
                // DualSPHysics sums η_a + η_b (twice the arithmetic mean). With the published
                // law the pair takes twice the harmonic mean 4η_aη_b/(η_a+η_b) instead: across a
                // yield surface η changes by orders of magnitude within a kernel, and the
                // shear stress, continuous there, sees the layers in series.
                let esum = if nc.published { 4.0 * me.eta * eb / (me.eta + eb) } else { me.eta + eb };
                let vtemp = mass * esum / (rr2 + nc.eta2) * irho_b * (fac * rr2);
                for q in 0..3 {
                    a[q] += vtemp * dvv[q];
                }
            }
            for q in [0, 1, 2] {
                if D3 || q != 1 {
                    w.c.ace[q][s] = a[q];
                }
            }
        }
        acc.ace[0] += lane_sum(&w.c.ace[0], np);
        if D3 {
            acc.ace[1] += lane_sum(&w.c.ace[1], np);
        }
        acc.ace[2] += lane_sum(&w.c.ace[2], np);
        w.b.s.n = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The compact pair list gives back each batch's group and indices as pushed: narrow
    /// batches (offsets, one at the widest span they take), wide ones (indices more than
    /// 2^16 apart) and one with a repeated index, over two particles.
    #[test]
    fn pair_list_round_trip() {
        let batches: [(u32, Vec<u32>); 4] = [(0, vec![7, 9, 10, 70_000]), (1, vec![5, 3, 65_537, 65_538]), (2, vec![100_000, 200_000]), (3, vec![4_000_000_000, 4_000_000_000])];
        let mut cp = ChunkPairs::default();
        cp.clear();
        cp.push(batches[0].0, &batches[0].1);
        cp.push(batches[1].0, &batches[1].1);
        cp.end_particle();
        cp.push(batches[2].0, &batches[2].1);
        cp.push(batches[3].0, &batches[3].1);
        cp.end_particle();
        let mut out = [0u32; BATCH];
        for q in 0..2 {
            let (mine, mut pos) = cp.particle(q);
            for (k, b) in mine.enumerate() {
                let (gid, n) = cp.unpack(b, &mut pos, &mut out);
                let (g, want) = &batches[2 * q + k];
                assert_eq!((gid, &out[..n]), (*g as usize, &want[..]), "particle {q}, batch {b}");
            }
            assert_eq!(pos, cp.starts[q + 1][1] as usize);
        }
        // The first batch spans 69,993 (wide), the second 65,535 (the widest narrow one), the
        // third 100,000 (wide), the fourth 0: 2, 1, 2 and 1 entries per index.
        assert_eq!(cp.j.len(), 8 + 4 + 4 + 2);
    }
}
