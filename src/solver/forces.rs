//! The fluid interaction loop (spec §3.2, §3.3, §3.5, §3.9): for each fluid particle, the
//! sums over its fluid and boundary neighbours of the momentum equation (pressure + viscous
//! terms), the continuity equation, the density diffusion term and the shifting gradients.
//!
//! Monomorphised over dimension, kernel, viscosity, DDT and shifting, so a case pays only for
//! the terms it uses (2D never touches y). Parallel over particles with rayon; each particle
//! sums its own neighbours in the cell-list order (in fixed lanes, [`super::batch`]), so there
//! are no write races and the result does not depend on the thread count (bit-for-bit).

use rayon::prelude::*;

use super::isa::Isa;
use super::batch::{lane_max, lane_sum, real_mask, real_only, Batch, Contrib, BATCH, BLOCK};
use super::cells::{Grid, Spans};
use super::ddt::DdtTerm;
use super::kernel::Kernel;
use super::periodic::Ghosts;
use super::packed::{Layout, Rec};
use super::shifting::{self, ShiftTerm};
use super::sps::{self, Sym};
use super::viscosity::ViscoTerm;

/// DualSPHysics' ALMOSTZERO: pairs closer than this (squared distance) are skipped, which is
/// also how a particle skips itself.
pub const ALMOSTZERO: f32 = 1e-18;

/// Particles per rayon task.
pub const CHUNK: usize = 256;

/// Hot copy of one particle group (fluid or boundary) in cell order: f32 positions relative
/// to the grid origin, velocities, density, pressure and (cubic kernel) the tensile term.
#[derive(Debug, Default, Clone)]
pub struct Hot {
    pub x: Vec<f32>,
    pub y: Vec<f32>,
    pub z: Vec<f32>,
    pub vx: Vec<f32>,
    pub vy: Vec<f32>,
    pub vz: Vec<f32>,
    pub rho: Vec<f32>,
    /// 1/ρ, so the pair loop multiplies instead of dividing.
    pub irho: Vec<f32>,
    pub press: Vec<f32>,
    pub tens: Vec<f32>,
    /// Laminar+SPS (fluid group): τ/ρ² of the previous interaction; multiphase SPH path with
    /// the constitutive equation: τ = 2ηD of this interaction; empty otherwise.
    pub tau: Vec<Sym>,
    /// Multiphase only (fluid group): phase index, and on the SPH path η of this interaction.
    pub phase: Vec<u8>,
    pub eta: Vec<f32>,
    /// 2D multiphase only: the packed neighbour records of the pass running, and which
    /// pass's they are ([`super::packed`]).
    pub rec: Vec<Rec>,
    pub rec_layout: Layout,
    /// mDBC no-slip/free-slip walls only (boundary group; empty otherwise): the mass the fluid
    /// sums each wall particle with (0 where it is switched off) and the tangential velocity
    /// of its viscous terms ([`super::mdbc::correct_slip`]).
    pub wmass: Vec<f32>,
    pub tvx: Vec<f32>,
    pub tvy: Vec<f32>,
    pub tvz: Vec<f32>,
}

impl Hot {
    /// Bytes held (capacity), for the memory report.
    pub fn bytes(&self) -> usize {
        let f = [&self.x, &self.y, &self.z, &self.vx, &self.vy, &self.vz, &self.rho, &self.irho, &self.press, &self.tens, &self.eta, &self.wmass, &self.tvx, &self.tvy, &self.tvz];
        4 * f.iter().map(|v| v.capacity()).sum::<usize>() + 24 * self.tau.capacity() + self.phase.capacity() + std::mem::size_of::<Rec>() * self.rec.capacity()
    }
    /// Frees what [`super::build_hot`] fills from the group's own arrays (not the stresses,
    /// phases and η, which the step's passes write).
    pub fn release_copies(&mut self) {
        for v in [&mut self.x, &mut self.y, &mut self.z, &mut self.vx, &mut self.vy, &mut self.vz, &mut self.rho, &mut self.irho, &mut self.press, &mut self.tens] {
            *v = Vec::new();
        }
    }
    pub fn len(&self) -> usize {
        self.x.len()
    }
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }
}

/// The periodic copies of the fluid and boundary groups (both empty without periodicity).
#[derive(Debug, Default, Clone)]
pub struct GhostGroups {
    pub fluid: Ghosts,
    pub bound: Ghosts,
}

/// Per-pair constants.
#[derive(Debug, Clone, Copy)]
pub struct PairConsts {
    /// (2h)²
    pub ks2: f32,
    /// η² = 0.01h²
    pub eta2: f32,
    pub mass_fluid: f32,
    pub mass_bound: f32,
    /// The floating bodies' particle mass (GenCase's masspart; MassFluid when there are none).
    pub mass_float: f32,
    pub visco_fluid: f32,
    /// Visco·ViscoBoundFactor
    pub visco_bound: f32,
}

/// Reductions of one interaction pass.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct Counts {
    /// max over pairs of v_ab·r_ab/(r²+η²)
    pub visc_max: f32,
    /// Multiphase: the largest effective viscosity (m²/s) of the pass (ViscEtaDtMax).
    pub eta_max: f32,
    /// Pairs inside 2h (real interactions) and pairs whose distance was tested.
    pub real: u64,
    pub checked: u64,
}

impl Counts {
    pub fn merge(a: Counts, b: Counts) -> Counts {
        Counts { visc_max: a.visc_max.max(b.visc_max), eta_max: a.eta_max.max(b.eta_max), real: a.real + b.real, checked: a.checked + b.checked }
    }
}

/// The models of one scene, as values (their constants) and types (the loop's shape).
#[derive(Debug, Clone, Copy)]
pub struct Terms<K, V, D, S> {
    pub kernel: K,
    pub visco: V,
    pub ddt: D,
    pub shift: S,
}

/// Running sums of one fluid particle.
#[derive(Clone, Copy)]
struct Acc {
    ace: [f32; 3],
    ar: f32,
    delta: f32,
    ddt_off: bool,
    visc: f32,
    sh: [f32; 4],
    sh_cancel: bool,
    grad: Sym,
    real: u32,
    checked: u32,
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
    tau: Sym,
}

/// Scratch of the pair loop: the neighbour batch and its per-slot results.
struct Work {
    b: Batch,
    c: Contrib,
}

impl Work {
    /// Boxed: about 40 KB, too much for a rayon worker's stack frame.
    fn new() -> Box<Work> {
        Box::new(Work { b: Batch::new(), c: Contrib::new() })
    }
}

/// Neighbour groups: what a neighbour is decides its mass, viscosity and which terms it
/// takes part in (DualSPHysics' fluid list holds the fluid and the floating particles, its
/// bound list the fixed and moving ones).
pub const FLUID: u8 = 0;
pub const BOUND: u8 = 1;
/// A floating body's particles: a fluid-list neighbour with the body's particle mass, but no
/// SPS stress and no density diffusion (Molteni's is switched off by it, as by DBC walls;
/// Fourtakas' skips it), as JSphCpu::InteractionForcesFluid treats `ftp2`.
pub const FLOAT: u8 = 2;

/// Sums of particle `me` over its neighbours in group `g` (of kind `NB`) in
/// the cell spans `sp`: the distance pre-pass per block of candidates into the batch, and the
/// physics each time the batch fills and at the end.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn group<I: Isa, const D3: bool, const NB: u8, K: Kernel, V: ViscoTerm, D: DdtTerm, S: ShiftTerm>(
    t: &Terms<K, V, D, S>,
    pc: &PairConsts,
    me: &Me,
    g: &Hot,
    sp: &Spans,
    begin: &[u32],
    w: &mut Work,
    acc: &mut Acc,
) {
    // Slip-mode mDBC walls carry their own masses and viscous velocities.
    let slip = NB == BOUND && !g.wmass.is_empty();
    let flush = |w: &mut Work, acc: &mut Acc| {
        if slip {
            physics::<D3, NB, true, K, V, D, S>(t, pc, me, g, &mut w.b, &mut w.c, acc);
        } else {
            physics::<D3, NB, false, K, V, D, S>(t, pc, me, g, &mut w.b, &mut w.c, acc);
        }
    };
    for (lo, hi) in sp.ranges(begin) {
        acc.checked += (hi - lo) as u32;
        let mut b0 = lo;
        while b0 < hi {
            let b1 = (b0 + BLOCK).min(hi);
            if w.b.full() {
                flush(w, acc);
            }
            let ys = if D3 { &g.y[b0..b1] } else { &g.x[b0..b1] };
            w.b.s.append::<I, D3>(me.x, me.y, me.z, b0, &g.x[b0..b1], ys, &g.z[b0..b1], pc.ks2);
            b0 = b1;
        }
    }
    flush(w, acc);
}

/// The pair terms of every neighbour in the batch, then its sums into `acc`; empties the
/// batch. The loop over slots has no branch and no gather (padding slots contribute 0 through
/// F = 0), so it vectorises. `SLIP`: the neighbours are slip-mode mDBC walls, each with its
/// own mass and, in the viscous terms, its tangential velocity.
#[inline(always)]
fn physics<const D3: bool, const NB: u8, const SLIP: bool, K: Kernel, V: ViscoTerm, D: DdtTerm, S: ShiftTerm>(
    t: &Terms<K, V, D, S>,
    pc: &PairConsts,
    me: &Me,
    g: &Hot,
    b: &mut Batch,
    c: &mut Contrib,
    acc: &mut Acc,
) {
    let n = b.s.n;
    if n == 0 {
        return;
    }
    acc.real += n as u32;
    let (bound, fluid) = (NB == BOUND, NB == FLUID);
    if D::ACTIVE && ((bound && D::BOUND_SWITCHES_OFF) || (NB == FLOAT && D::FLOAT_SWITCHES_OFF)) {
        acc.ddt_off = true;
    }
    let sh_on = S::ACTIVE && !(!fluid && S::BOUND_CANCELS);
    if S::ACTIVE && !sh_on {
        acc.sh_cancel = true;
    }
    let vys = if D3 { &g.vy[..] } else { &g.vx[..] };
    b.gather::<D3>(&g.vx, vys, &g.vz, &g.rho, &g.irho, &g.press, if K::TENSILE { &g.tens } else { &[] }, pc.ks2);
    let np = b.padded().min(BATCH);
    let sps_b = V::SPS && fluid;
    if sps_b {
        for k in 0..np {
            let tb = if k < n { g.tau[b.s.j[k] as usize] } else { [0.0; 6] };
            for q in 0..6 {
                c.tau[q][k] = tb[q];
            }
        }
    }
    if SLIP {
        for k in 0..np {
            let (m, tv) = if k < n {
                let j = b.s.j[k] as usize;
                (g.wmass[j], [g.tvx[j], if D3 { g.tvy[j] } else { 0.0 }, g.tvz[j]])
            } else {
                (0.0, [0.0; 3])
            };
            c.wall[0][k] = m;
            for q in 0..3 {
                c.wall[q + 1][k] = tv[q];
            }
        }
    }
    let bb = &*b;
    let (mass_group, visco) = match NB {
        BOUND => (pc.mass_bound, pc.visco_bound),
        FLOAT => (pc.mass_float, pc.visco_fluid),
        _ => (pc.mass_fluid, pc.visco_fluid),
    };
    let rm = real_mask(n, np);
    for k in 0..np {
        let (dx, dz, rr2) = (bb.s.dx[k], bb.s.dz[k], bb.s.rr2[k]);
        let dy = if D3 { bb.s.dy[k] } else { 0.0 };
        let fac = real_only(t.kernel.fac(rr2), rm[k]);
        let fr = [fac * dx, fac * dy, fac * dz];
        let (rho_b, irho_b) = (bb.rho[k], bb.irho[k]);
        let mass = if SLIP { c.wall[0][k] } else { mass_group };
        let irr = 1.0 / (rr2 + pc.eta2);
        // Pressure term, symmetric form (P_a+P_b)/(ρ_aρ_b), plus the cubic's tensile term.
        let mut prs = (me.press + bb.press[k]) * (me.irho * irho_b);
        if K::TENSILE {
            prs += t.kernel.tensil_f(rr2) * (me.tens + bb.tens[k]);
        }
        let p_vpm = -prs * mass;
        let mut a = [p_vpm * fr[0], p_vpm * fr[1], p_vpm * fr[2]];
        let dv = [me.v[0] - bb.vx[k], if D3 { me.v[1] - bb.vy[k] } else { 0.0 }, me.v[2] - bb.vz[k]];
        // Continuity.
        c.ar[k] = mass * (dv[0] * fr[0] + dv[1] * fr[1] + dv[2] * fr[2]) * (me.rho * irho_b);
        let drfr = fac * rr2;
        if D::ACTIVE && (fluid || (bound && D::BOUND_ADDS)) {
            c.delta[k] = t.ddt.pair(me.rho, rho_b, irho_b, dz, irr, drfr, mass);
        }
        if sh_on {
            let mut sh = [0.0f32; 4];
            shifting::add_pair(&mut sh, mass, irho_b, fr, drfr);
            for q in 0..4 {
                c.sh[q][k] = sh[q];
            }
        }
        // The viscous terms see a slip-mode wall with its tangential velocity.
        let dv = if SLIP { [me.v[0] - c.wall[1][k], if D3 { me.v[1] - c.wall[2][k] } else { 0.0 }, me.v[2] - c.wall[3][k]] } else { dv };
        let dot = dx * dv[0] + dy * dv[1] + dz * dv[2];
        c.visc[k] = dot * irr;
        t.visco.pair(visco, mass, me.rho, rho_b, dot, irr, drfr, fr, dv, &mut a);
        if V::SPS {
            let tau_b = if !fluid { None } else { Some([c.tau[0][k], c.tau[1][k], c.tau[2][k], c.tau[3][k], c.tau[4][k], c.tau[5][k]]) };
            let mut gr = [0.0f32; 6];
            sps::pair::<D3>(mass, irho_b, fr, dv, &me.tau, tau_b.as_ref(), &mut gr, &mut a);
            for q in 0..6 {
                c.grad[q][k] = gr[q];
            }
        }
        c.ace[0][k] = a[0];
        c.ace[1][k] = a[1];
        c.ace[2][k] = a[2];
    }
    acc.ace[0] += lane_sum(&c.ace[0], np);
    if D3 {
        acc.ace[1] += lane_sum(&c.ace[1], np);
    }
    acc.ace[2] += lane_sum(&c.ace[2], np);
    acc.ar += lane_sum(&c.ar, np);
    if D::ACTIVE && (fluid || (bound && D::BOUND_ADDS)) {
        acc.delta += lane_sum(&c.delta, np);
    }
    acc.visc = acc.visc.max(lane_max(&c.visc, np));
    if sh_on {
        for q in 0..4 {
            acc.sh[q] += lane_sum(&c.sh[q], np);
        }
    }
    if V::SPS {
        for q in 0..6 {
            acc.grad[q] += lane_sum(&c.grad[q], np);
        }
    }
    b.s.n = 0;
}

/// Interaction of every fluid particle with its fluid and boundary neighbours. Writes the
/// acceleration (gravity excluded), dρ/dt (DDT included) and the shifting sums (xyz = ∇C,
/// w = ∇·r, or w = f32::MAX when a boundary neighbour cancels the shift) and, for
/// laminar+SPS (`V::SPS`; `grad` is empty otherwise), the velocity-gradient sums.
/// `me_hot` is the fluid itself, or a floating body's particles, which DualSPHysics sums in
/// the same loop; `ft` the floating particles as neighbours (None: the case has none).
#[allow(clippy::too_many_arguments)]
pub fn forces_of<I: Isa, const D3: bool, K: Kernel, V: ViscoTerm, D: DdtTerm, S: ShiftTerm>(
    t: &Terms<K, V, D, S>,
    pc: &PairConsts,
    grid: &Grid,
    me_hot: &Hot,
    fl: &Hot,
    fbegin: &[u32],
    bd: &Hot,
    bbegin: &[u32],
    ft: Option<(&Hot, &[u32])>,
    ghosts: &GhostGroups,
    ace: &mut [[f32; 3]],
    ar: &mut [f32],
    shift: &mut [[f32; 4]],
    grad: &mut [Sym],
) -> Counts {
    let n = me_hot.len();
    assert!(ace.len() == n && ar.len() == n && shift.len() == if S::ACTIVE { n } else { 0 });
    assert!(!V::SPS || (grad.len() == n && me_hot.tau.len() == n && fl.tau.len() == fl.len() && ghosts.fluid.hot.tau.len() == ghosts.fluid.hot.len()));
    // One gradient chunk per particle chunk; empty ones without SPS (nothing is written).
    let nchunks = n.div_ceil(CHUNK);
    let grad_c: Vec<&mut [Sym]> = if V::SPS { grad.chunks_mut(CHUNK).collect() } else { (0..nchunks).map(|_| <&mut [Sym]>::default()).collect() };
    let shift_c: Vec<&mut [[f32; 4]]> = if S::ACTIVE { shift.chunks_mut(CHUNK).collect() } else { (0..nchunks).map(|_| <&mut [[f32; 4]]>::default()).collect() };
    let support = pc.ks2.sqrt();
    ace.par_chunks_mut(CHUNK)
        .zip(ar.par_chunks_mut(CHUNK))
        .zip(shift_c.into_par_iter())
        .zip(grad_c.into_par_iter())
        .enumerate()
        // One scratch per rayon job, not per chunk: zeroing 40 KB per 256 particles was a few
        // percent of the step. Every slot a batch reads is written first, so reuse is exact.
        .map_init(Work::new, |w, (ci, (((ace_c, ar_c), sh_c), gr_c))| I::run(#[inline(always)] || {
            let mut counts = Counts::default();
            for k in 0..ace_c.len() {
                let i = ci * CHUNK + k;
                let m = me_hot;
                let me = Me {
                    x: m.x[i],
                    y: if D3 { m.y[i] } else { 0.0 },
                    z: m.z[i],
                    v: [m.vx[i], if D3 { m.vy[i] } else { 0.0 }, m.vz[i]],
                    rho: m.rho[i],
                    irho: m.irho[i],
                    press: m.press[i],
                    tens: if K::TENSILE { m.tens[i] } else { 0.0 },
                    tau: if V::SPS { m.tau[i] } else { [0.0; 6] },
                };
                let mut acc = Acc {
                    ace: [0.0; 3],
                    ar: 0.0,
                    delta: 0.0,
                    ddt_off: false,
                    visc: 0.0,
                    sh: [0.0; 4],
                    sh_cancel: false,
                    grad: [0.0; 6],
                    real: 0,
                    checked: 0,
                };
                let sp = grid.spans([me.x, me.y, me.z], support);
                group::<I, D3, FLUID, K, V, D, S>(t, pc, &me, fl, &sp, fbegin, w, &mut acc);
                if !bd.is_empty() {
                    group::<I, D3, BOUND, K, V, D, S>(t, pc, &me, bd, &sp, bbegin, w, &mut acc);
                }
                if let Some((fh, fb)) = ft {
                    group::<I, D3, FLOAT, K, V, D, S>(t, pc, &me, fh, &sp, fb, w, &mut acc);
                }
                // Periodic copies, after the real particles (empty without periodicity).
                let (fg, bg) = (&ghosts.fluid, &ghosts.bound);
                if !fg.hot.is_empty() {
                    group::<I, D3, FLUID, K, V, D, S>(t, pc, &me, &fg.hot, &sp, &fg.begin, w, &mut acc);
                }
                if !bg.hot.is_empty() {
                    group::<I, D3, BOUND, K, V, D, S>(t, pc, &me, &bg.hot, &sp, &bg.begin, w, &mut acc);
                }
                ace_c[k] = acc.ace;
                ar_c[k] = acc.ar + if D::ACTIVE && !acc.ddt_off { acc.delta } else { 0.0 };
                if V::SPS {
                    gr_c[k] = acc.grad;
                }
                if S::ACTIVE {
                    sh_c[k] = if acc.sh_cancel { [0.0, 0.0, 0.0, f32::MAX] } else { acc.sh };
                }
                counts.visc_max = counts.visc_max.max(acc.visc);
                counts.real += acc.real as u64;
                counts.checked += acc.checked as u64;
            }
            counts
        }))
        .reduce(Counts::default, Counts::merge)
}
