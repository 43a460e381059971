//! The Newtonian WCSPH solver (DualSPHysics' standard scheme, spec §3): cell list →
//! interaction → dt → integrate → exclusions. One physics term per file; this file holds the
//! particle groups and the step sequence.
//!
//! Layout: fluid and boundary particles live in two groups, each sorted by cell. Without
//! moving boundaries the boundary group is sorted once; with them it is re-sorted after each
//! motion. The fluid group is re-sorted every step (a stable O(N) counting sort), which also
//! drops excluded particles. Positions are f64 (the state); the interaction reads an f32 copy
//! relative to the grid origin, so the f32 rounding error of a pair distance is below 2⁻²⁴ of
//! the domain size and never accumulates.

pub mod accinput;
pub mod batch;
pub mod bed_friction;
pub mod cells;
pub mod dbc;
pub mod ddt;
pub mod divergence;
pub mod eos;
pub mod exclusion;
pub mod floats;
pub mod forces;
pub mod initialize;
pub mod isa;
pub mod kernel;
pub mod mdbc;
pub mod moving;
pub mod multiphase;
pub mod packed;
pub mod periodic;
pub mod rheology;
pub mod shifting;
pub mod sps;
pub mod state;
pub mod symplectic;
pub mod timestep;
pub mod timetable;
pub mod velgrad;
pub mod verlet;
pub mod viscosity;
pub mod vmath;

use std::time::Instant;

use anyhow::{bail, Result};
use rayon::prelude::*;

use crate::io::partdata::PartPos;
use crate::particles::{BlockKind, ParticleSet};
use crate::scene::{Boundary, Ddt, Dim, HbpLaw, KernelKind, NnVisco, Scene, ShiftMode, Slip, StepAlgorithm, VelGrad, Viscosity};
use cells::Grid;
use ddt::{DdtTerm, Fourtakas, Molteni, MolteniMdbc, NoDdt};
use eos::Tait;
use divergence::{Culprit, Divergence, Kept, Trigger};
use exclusion::{Limits, OutParticle, DIVERGED, NON_POSITIVE_DENSITY, NOT_FINITE, TOO_FAST};
use forces::{Counts, GhostGroups, Hot, PairConsts, Terms};
use periodic::Periodicity;
use isa::{Base, Isa};
use kernel::{Cubic, Kernel, Wendland};
use multiphase::{NnConsts, NnDdt, Pass1Out, PhaseHot};
use shifting::{NoShift, Shift, ShiftTerm};
use sps::{LaminarSps, Sym};
use timestep::{dt_variable, Dt, DtParams};
use viscosity::{Artificial, Laminar, ViscoTerm};

/// One particle group in cell order: state, integrator memory, hot copy and derivatives.
#[derive(Debug, Default, Clone)]
pub struct Group {
    pub idp: Vec<u32>,
    pub pos: Vec<[f64; 3]>,
    pub vel: Vec<[f32; 3]>,
    pub rho: Vec<f32>,
    /// Verlet: state at n−1. Symplectic: state at n during a step.
    pub pos_m: Vec<[f64; 3]>,
    pub vel_m: Vec<[f32; 3]>,
    pub rho_m: Vec<f32>,
    /// Exclusion motive set by the last update (0 = keep).
    pub motive: Vec<u8>,
    /// Cell begin table: begin[c]..begin[c+1] are the particles of cell c.
    pub begin: Vec<u32>,
    pub hot: Hot,
    pub ace: Vec<[f32; 3]>,
    pub ar: Vec<f32>,
    pub shift: Vec<[f32; 4]>,
    /// Laminar+SPS only (fluid group; empty otherwise): τ/ρ² from the last interaction,
    /// carried with its particle through the sorts, and the gradient sums of the last one.
    pub tau: Vec<Sym>,
    pub grad: Vec<Sym>,
    /// Multiphase only (fluid group; empty otherwise): phase index per particle.
    pub phase: Vec<u8>,
    /// mDBC only (boundary group; empty otherwise): the vector from each particle to its
    /// ghost node, twice its normal to the wall's surface (zero: no normal, plain DBC).
    pub nor: Vec<[f32; 3]>,
    /// mDBC no-slip/free-slip only (boundary group): what the last correction made of each
    /// particle (`mdbc::MODE_*`); its density is held, not integrated, unless MODE_DBC.
    pub mode: Vec<u8>,
    /// mDBC no-slip/free-slip with moving walls (boundary group; empty otherwise): each
    /// particle's acceleration over the last motion step, (v^{n+1} − v^n)/dt, for the
    /// pressure cloning (DualSPHysics' MotionAce).
    pub mace: Vec<[f32; 3]>,
    /// Cells holding particles of the group, from its last sort.
    pub cells_used: usize,
}

impl Group {
    pub fn len(&self) -> usize {
        self.pos.len()
    }
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }
    /// The particles of `ps` of the kinds `want` accepts; with `block_phase` (multiphase) each
    /// gets its block's phase index.
    fn from_set(ps: &ParticleSet, want: impl Fn(BlockKind) -> bool, block_phase: Option<&[Option<u8>]>) -> Group {
        let n = (0..ps.len()).filter(|&i| want(ps.kind_of(i))).count();
        let mut g = Group {
            idp: Vec::with_capacity(n),
            pos: Vec::with_capacity(n),
            vel: Vec::with_capacity(n),
            rho: Vec::with_capacity(n),
            phase: Vec::with_capacity(if block_phase.is_some() { n } else { 0 }),
            ..Group::default()
        };
        for i in 0..ps.len() {
            if want(ps.kind_of(i)) {
                g.idp.push(ps.idp[i]);
                g.pos.push(ps.pos[i]);
                g.vel.push(ps.vel[i]);
                g.rho.push(ps.rhop[i]);
                if let Some(bp) = block_phase {
                    g.phase.push(bp[ps.block[i] as usize].unwrap_or(0));
                }
            }
        }
        g.resize_aux();
        g.vel_m.copy_from_slice(&g.vel);
        g.rho_m.copy_from_slice(&g.rho);
        g.pos_m.copy_from_slice(&g.pos);
        g
    }
    /// The integrators' arrays cut into runs of `chunk` particles, for a parallel update.
    pub(crate) fn rows(&mut self, chunk: usize) -> Vec<Rows<'_>> {
        let mut out = Vec::with_capacity(self.len().div_ceil(chunk));
        let (mut pos, mut vel, mut rho) = (&mut self.pos[..], &mut self.vel[..], &mut self.rho[..]);
        let (mut pos_m, mut vel_m, mut rho_m) = (&mut self.pos_m[..], &mut self.vel_m[..], &mut self.rho_m[..]);
        let (mut motive, mut ace, mut ar) = (&mut self.motive[..], &self.ace[..], &self.ar[..]);
        let mut start = 0;
        fn cut<'a, T>(v: &mut &'a mut [T], k: usize) -> &'a mut [T] {
            let k = k.min(v.len());
            let (a, b) = std::mem::take(v).split_at_mut(k);
            *v = b;
            a
        }
        fn cut_ref<'a, T>(v: &mut &'a [T], k: usize) -> &'a [T] {
            let (a, b) = v.split_at(k.min(v.len()));
            *v = b;
            a
        }
        while !pos.is_empty() {
            let k = chunk.min(pos.len());
            out.push(Rows {
                start,
                pos: cut(&mut pos, k),
                vel: cut(&mut vel, k),
                rho: cut(&mut rho, k),
                pos_m: cut(&mut pos_m, k),
                vel_m: cut(&mut vel_m, k),
                rho_m: cut(&mut rho_m, k),
                motive: cut(&mut motive, k),
                ace: cut_ref(&mut ace, k),
                ar: cut_ref(&mut ar, k),
            });
            start += k;
        }
        out
    }

    fn resize_aux(&mut self) {
        let n = self.len();
        self.pos_m.resize(n, [0.0; 3]);
        self.vel_m.resize(n, [0.0; 3]);
        self.rho_m.resize(n, 0.0);
        self.motive.resize(n, 0);
        self.ace.resize(n, [0.0; 3]);
        self.ar.resize(n, 0.0);
    }
}

/// Particles `start..start + len` of a group: what an integrator reads and writes.
pub(crate) struct Rows<'a> {
    pub start: usize,
    pub pos: &'a mut [[f64; 3]],
    pub vel: &'a mut [[f32; 3]],
    pub rho: &'a mut [f32],
    pub pos_m: &'a mut [[f64; 3]],
    pub vel_m: &'a mut [[f32; 3]],
    pub rho_m: &'a mut [f32],
    pub motive: &'a mut [u8],
    pub ace: &'a [[f32; 3]],
    pub ar: &'a [f32],
}

impl Rows<'_> {
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// Stores particle `i`'s new state, reached by the displacement `dx`, and flags it when
    /// that state puts it out of the run (domain, density, movement) or shows it diverged:
    /// the last act of every integrator's fluid update.
    #[inline]
    pub fn commit(&mut self, i: usize, pos: [f64; 3], vel: [f32; 3], rho: f32, dx: [f64; 3], lim: &Limits) {
        self.pos[i] = pos;
        self.vel[i] = vel;
        self.rho[i] = rho;
        self.motive[i] = lim.motive(pos, vel, dx, rho);
    }
}

/// Particles per task of the integrators' parallel loops: a few microseconds of work each.
pub(crate) const ROWS: usize = 4096;

/// Scratch buffers reused by every sort (no allocation per step once warm).
#[derive(Debug, Default)]
struct Scratch {
    cell: Vec<u32>,
    perm: Vec<u32>,
    /// Every array's scratch for the permutation (`cells::permute_via`, `cells::scratch_words`).
    buf: Vec<u64>,
}

/// The multiphase solver's per-scene state: its constants, the instance chosen for the scene,
/// the per-phase EOS and the SPH path's buffers (gradient sums, pass 1's neighbour batches).
struct Nn {
    consts: NnConsts,
    interact: NnInteractFn,
    taits: Vec<Tait>,
    buffers: multiphase::Buffers,
}

/// Wall-clock time spent per phase, s (Run.out / Run.csv timers).
#[derive(Debug, Default, Clone, Copy)]
pub struct Timers {
    pub cells: f64,
    pub pre_forces: f64,
    pub forces: f64,
    pub compute_step: f64,
}

/// Statistics of the last step.
#[derive(Debug, Default, Clone, Copy)]
pub struct StepInfo {
    pub dt: f64,
    /// How many dt evaluations were raised to DtMin (0..2).
    pub dt_modif: u32,
    pub counts: Counts,
    /// The step's final dt evaluation (Symplectic: the corrector's) and its inputs.
    pub eval: DtEval,
}

/// A dt evaluation and what it was computed from (DualSPHysics' SaveDt records these).
#[derive(Debug, Default, Clone, Copy)]
pub struct DtEval {
    pub dt: Dt,
    pub ace_max: f64,
    pub visc_dt_max: f64,
    pub vel_max: f64,
}

/// Statistics since the start of the run.
#[derive(Debug, Default, Clone, Copy)]
pub struct Totals {
    pub steps: u64,
    pub real: u64,
    pub checked: u64,
    /// Σ over steps of the number of particles simulated (for µs per particle-step).
    pub particle_steps: u64,
    pub dt_modif: u64,
}

/// The constants every term needs, computed once.
#[derive(Debug, Clone, Copy)]
pub struct TermConsts {
    pub h: f64,
    pub cs0: f64,
    pub eta2: f64,
    pub ddt_khc: f64,
    pub ddt_gz: f64,
    pub rho0: f64,
    pub gamma: f64,
    /// SpsSmag, SpsBlin (spec §1.1; used by laminar+SPS only).
    pub sps_smag: f64,
    pub sps_blin: f64,
}

/// Builds a term value from the scene's constants.
pub trait Make {
    fn make(c: &TermConsts) -> Self;
}
impl Make for Artificial {
    fn make(c: &TermConsts) -> Self {
        Artificial { h: c.h as f32, cs0: c.cs0 as f32, eta2: c.eta2 as f32 }
    }
}
impl Make for Laminar {
    fn make(c: &TermConsts) -> Self {
        Laminar { eta2: c.eta2 as f32 }
    }
}
impl Make for LaminarSps {
    fn make(c: &TermConsts) -> Self {
        LaminarSps { eta2: c.eta2 as f32, smag: c.sps_smag as f32, blin: c.sps_blin as f32 }
    }
}
impl Make for NoDdt {
    fn make(_: &TermConsts) -> Self {
        NoDdt
    }
}
impl Make for Molteni {
    fn make(c: &TermConsts) -> Self {
        Molteni { khc: c.ddt_khc as f32, eta2: c.eta2 as f32 }
    }
}
impl Make for MolteniMdbc {
    fn make(c: &TermConsts) -> Self {
        MolteniMdbc(Molteni::make(c))
    }
}
impl<const F: bool> Make for Fourtakas<F> {
    fn make(c: &TermConsts) -> Self {
        Fourtakas { khc: c.ddt_khc as f32, eta2: c.eta2 as f32, gz: c.ddt_gz as f32, rho0: c.rho0 as f32, inv_gamma: (1.0 / c.gamma) as f32 }
    }
}
impl Make for NoShift {
    fn make(_: &TermConsts) -> Self {
        NoShift
    }
}
impl<const C: bool> Make for Shift<C> {
    fn make(_: &TermConsts) -> Self {
        Shift
    }
}

/// One interaction of the whole system (fluid forces + boundary continuity): the instance
/// chosen for the scene.
type InteractFn = fn(&TermConsts, &PairConsts, &Grid, &mut Group, &mut Group, Option<&mut floats::Floats>, &GhostGroups) -> Counts;

fn interact<I: Isa, const D3: bool, K: Kernel, V: ViscoTerm + Make, D: DdtTerm + Make, S: ShiftTerm + Make>(
    tc: &TermConsts,
    pc: &PairConsts,
    grid: &Grid,
    fl: &mut Group,
    bd: &mut Group,
    ft: Option<&mut floats::Floats>,
    gh: &GhostGroups,
) -> Counts {
    let t = Terms { kernel: K::new(tc.h, D3), visco: V::make(tc), ddt: D::make(tc), shift: S::make(tc) };
    let (ft, collide) = match ft {
        Some(f) => (Some(&mut f.group), f.collide),
        None => (None, false),
    };
    let ftn = ft.as_ref().map(|g| (&g.hot, &g.begin[..]));
    let cf = forces::forces_of::<I, D3, K, V, D, S>(&t, pc, grid, &fl.hot, &fl.hot, &fl.begin, &bd.hot, &bd.begin, ftn, gh, &mut fl.ace, &mut fl.ar, &mut fl.shift, &mut fl.grad);
    let cb = if bd.is_empty() {
        Counts::default()
    } else {
        dbc::bound_continuity::<I, D3, K>(&t.kernel, pc, grid, &bd.hot, &fl.hot, &fl.begin, &gh.fluid, if collide { ftn } else { None }, &mut bd.ar)
    };
    let mut c = Counts::merge(cf, cb);
    if let Some(g) = ft {
        // The bodies' particles: the fluid's sums without DDT, shifting or SPS stress of their
        // own (JSphCpu::InteractionForcesFluid with ftp1); RigidAlgorithm 0 leaves out the
        // walls and the other bodies.
        let tf = Terms { kernel: t.kernel, visco: t.visco, ddt: NoDdt, shift: NoShift };
        let empty = Hot::default();
        let (bh, bb) = if collide { (&bd.hot, &bd.begin[..]) } else { (&empty, &[][..]) };
        let Group { hot, begin, ace, ar, grad, .. } = g;
        let own = collide.then_some((&*hot, &begin[..]));
        let cft = forces::forces_of::<I, D3, K, V, NoDdt, NoShift>(&tf, pc, grid, hot, &fl.hot, &fl.begin, bh, bb, own, gh, ace, ar, &mut [], grad);
        c = Counts::merge(c, cft);
    }
    if V::SPS {
        // τ for the next interaction, from this one's gradients and densities.
        sps::compute_tau(&fl.grad, &fl.hot.rho, tc.sps_smag as f32, tc.sps_blin as f32, &mut fl.tau);
    }
    c
}

/// One multiphase interaction of the whole system: the instance chosen for the scene.
type NnInteractFn = fn(&NnConsts, f64, &PairConsts, &Grid, &mut Group, &mut Group, &mut GhostGroups, &mut multiphase::Buffers) -> Counts;

fn nn_interact<I: Isa, const D3: bool, const SPH: bool, const CONSTEQ: bool, K: Kernel>(
    nc: &NnConsts,
    h: f64,
    pc: &PairConsts,
    grid: &Grid,
    fl: &mut Group,
    bd: &mut Group,
    gh: &mut GhostGroups,
    buffers: &mut multiphase::Buffers,
) -> Counts {
    let k = K::new(h, D3);
    let multiphase::Buffers { grad, pairs } = buffers;
    let n = fl.len();
    if SPH {
        grad.clear();
        grad.resize(n, [0.0; 6]);
    }
    multiphase::pack_pass1::<D3>(nc, &mut fl.hot, &mut bd.hot, gh);
    let out = Pass1Out { ace: &mut fl.ace, ar: &mut fl.ar, shift: &mut fl.shift, grad: if SPH { &mut grad[..] } else { &mut [] } };
    let mut c = multiphase::pass1::<I, D3, SPH, CONSTEQ, K>(&k, nc, grid, &fl.hot, &fl.begin, &bd.hot, &bd.begin, gh, out, if SPH { Some(&mut *pairs) } else { None });
    if SPH {
        let hot = &mut fl.hot;
        hot.eta.resize(n, 0.0);
        hot.tau.resize(if CONSTEQ || nc.split { n } else { 0 }, [0.0; 6]);
        let m = multiphase::particle_eta::<I, CONSTEQ>(nc, grad, &hot.phase, &mut hot.eta, &mut hot.tau, nc.split);
        c.eta_max = c.eta_max.max(m);
        if !gh.fluid.hot.is_empty() {
            gh.fluid.refresh_eta_tau(&fl.hot);
        }
        multiphase::pack_pass2::<D3>(&mut fl.hot, &mut bd.hot, gh);
        multiphase::pass2::<I, D3, CONSTEQ, K>(&k, nc, &fl.hot, &bd.hot, gh, pairs, &mut fl.ace);
    }
    // The wall's continuity is the Newtonian one; DualSPHysics uses MassFluid there for
    // every phase (InteractionForcesBound_NN_*).
    let cb = if bd.is_empty() { Counts::default() } else { dbc::bound_continuity::<I, D3, K>(&k, pc, grid, &bd.hot, &fl.hot, &fl.begin, &gh.fluid, None, &mut bd.ar) };
    Counts::merge(c, cb)
}

fn nn_pick_k<I: Isa, const D3: bool, const SPH: bool, const CONSTEQ: bool>(s: &Scene) -> NnInteractFn {
    match s.kernel {
        KernelKind::Wendland => nn_interact::<I, D3, SPH, CONSTEQ, Wendland>,
        KernelKind::Cubic => nn_interact::<I, D3, SPH, CONSTEQ, Cubic>,
    }
}
fn nn_pick_c<I: Isa, const D3: bool, const SPH: bool>(s: &Scene, v: NnVisco) -> NnInteractFn {
    match v {
        NnVisco::Morris => nn_pick_k::<I, D3, SPH, false>(s),
        NnVisco::ConstEq => nn_pick_k::<I, D3, SPH, true>(s),
    }
}
fn nn_pick_g<I: Isa, const D3: bool>(s: &Scene, g: VelGrad, v: NnVisco) -> NnInteractFn {
    match g {
        VelGrad::Fda => nn_pick_c::<I, D3, false>(s, v),
        VelGrad::Sph => nn_pick_c::<I, D3, true>(s, v),
    }
}
/// Decides, once, which monomorphised multiphase interaction this scene runs.
fn nn_pick(s: &Scene, g: VelGrad, v: NnVisco) -> NnInteractFn {
    fn dim<I: Isa>(s: &Scene, g: VelGrad, v: NnVisco) -> NnInteractFn {
        match s.dim {
            Dim::D2 => nn_pick_g::<I, false>(s, g, v),
            Dim::D3 => nn_pick_g::<I, true>(s, g, v),
        }
    }
    match isa::chosen() {
        #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2"), not(target_feature = "sse4.2")))]
        isa::Choice::Avx2 => dim::<isa::Avx2>(s, g, v),
        _ => dim::<Base>(s, g, v),
    }
}

/// Velocity-gradient diagnostics of the multiphase run (one SPH gradient per particle), for
/// the Part files: η, the shear rate γ̇ = sqrt(2 D:D) and the shear stress ρ·η·γ̇. Leaves
/// pass 1's records in the groups (the next interaction packs its own).
fn nn_fields<const D3: bool, K: Kernel>(nc: &NnConsts, h: f64, grid: &Grid, fl: &mut Group, bd: &mut Group, gh: &mut GhostGroups) -> [Vec<f32>; 3] {
    multiphase::pack_pass1::<D3>(nc, &mut fl.hot, &mut bd.hot, gh);
    let k = K::new(h, D3);
    let n = fl.len();
    let (mut ace, mut ar, mut sh, mut grad) = (vec![[0.0f32; 3]; n], vec![0.0f32; n], vec![[0.0f32; 4]; if nc.shift == ShiftMode::None { 0 } else { n }], vec![[0.0f32; 6]; n]);
    let out = Pass1Out { ace: &mut ace, ar: &mut ar, shift: &mut sh, grad: &mut grad };
    multiphase::pass1::<Base, D3, true, false, K>(&k, nc, grid, &fl.hot, &fl.begin, &bd.hot, &bd.begin, gh, out, None);
    let mut eta = vec![0.0f32; n];
    multiphase::particle_eta::<Base, false>(nc, &grad, &fl.hot.phase, &mut eta, &mut [], false);
    let gd: Vec<f32> = grad.iter().map(|g| velgrad::shear_rate(&velgrad::sph_strain(g))).collect();
    let stress: Vec<f32> = (0..n).map(|i| fl.rho[i] * eta[i] * gd[i]).collect();
    [eta, gd, stress]
}

fn pick_s<I: Isa, const D3: bool, K: Kernel, V: ViscoTerm + Make, D: DdtTerm + Make>(s: &Scene) -> InteractFn {
    match s.shifting.mode {
        ShiftMode::None => interact::<I, D3, K, V, D, NoShift>,
        ShiftMode::IgnoreBound | ShiftMode::IgnoreFixed => interact::<I, D3, K, V, D, Shift<true>>,
        ShiftMode::Full => interact::<I, D3, K, V, D, Shift<false>>,
    }
}
fn pick_d<I: Isa, const D3: bool, K: Kernel, V: ViscoTerm + Make>(s: &Scene) -> InteractFn {
    match s.ddt {
        Ddt::None => pick_s::<I, D3, K, V, NoDdt>(s),
        Ddt::Molteni if s.boundary == Boundary::Mdbc => pick_s::<I, D3, K, V, MolteniMdbc>(s),
        Ddt::Molteni => pick_s::<I, D3, K, V, Molteni>(s),
        Ddt::Fourtakas => pick_s::<I, D3, K, V, Fourtakas<false>>(s),
        Ddt::FourtakasFull => pick_s::<I, D3, K, V, Fourtakas<true>>(s),
    }
}
fn pick_v<I: Isa, const D3: bool, K: Kernel>(s: &Scene) -> InteractFn {
    match s.visco {
        Viscosity::Artificial { .. } => pick_d::<I, D3, K, Artificial>(s),
        Viscosity::Laminar { .. } => pick_d::<I, D3, K, Laminar>(s),
        Viscosity::LaminarSps { .. } => pick_d::<I, D3, K, LaminarSps>(s),
    }
}
fn pick_k<I: Isa, const D3: bool>(s: &Scene) -> InteractFn {
    match s.kernel {
        KernelKind::Wendland => pick_v::<I, D3, Wendland>(s),
        KernelKind::Cubic => pick_v::<I, D3, Cubic>(s),
    }
}
/// Decides, once, which monomorphised interaction this scene runs.
fn pick(s: &Scene) -> InteractFn {
    fn dim<I: Isa>(s: &Scene) -> InteractFn {
        match s.dim {
            Dim::D2 => pick_k::<I, false>(s),
            Dim::D3 => pick_k::<I, true>(s),
        }
    }
    match isa::chosen() {
        #[cfg(all(target_arch = "x86_64", not(target_feature = "avx2"), not(target_feature = "sse4.2")))]
        isa::Choice::Avx2 => dim::<isa::Avx2>(s),
        _ => dim::<Base>(s),
    }
}

pub struct Solver {
    pub scene: Scene,
    /// Cells of 2h over the domain, as DualSPHysics reports them (Run.out, Part_Head).
    pub grid: Grid,
    /// Cells of h: the particles are sorted on it and the interaction searches it. Widened
    /// by the support beyond periodic faces, where the periodic copies sit.
    search: Grid,
    periodicity: Periodicity,
    ghosts: GhostGroups,
    pub fluid: Group,
    pub bound: Group,
    /// Scenes with floating bodies only: their particles and the bodies.
    pub floats: Option<floats::Floats>,
    interact: InteractFn,
    /// Multiphase scenes only.
    nn: Option<Nn>,
    /// Scenes with moving boundaries only; `bound_moved` asks the next divide to re-sort them.
    moving: Option<moving::Moving>,
    bound_moved: bool,
    /// Largest boundary speed when DtAllParticles is set (0 otherwise).
    bound_vel_max: f64,
    tc: TermConsts,
    pc: PairConsts,
    tait: Tait,
    dtp: DtParams,
    limits: Limits,
    /// Simulated time, s.
    pub time: f64,
    pub nstep: u64,
    verlet_count: u32,
    /// Symplectic: the dt of the next step (DtIni at the start).
    pub dt_pre: f64,
    /// DtFixed / DtFixedFile: the largest excess of the fixed dt over the variable one since
    /// the runner last reset it at a Part (JDsFixedDt's DtError, PartInfo's `dterror`).
    pub dt_error: f64,
    pub last: StepInfo,
    pub totals: Totals,
    pub timers: Timers,
    /// Excluded since the last `take_out`.
    pub out_pending: Vec<OutParticle>,
    /// Number of search cells (size h) holding fluid or boundary particles after the last sort.
    pub cells_used: usize,
    pub vel_max: f64,
    scratch: Scratch,
    /// Test hook ([`Solver::inject_nan`]): at this step, this fluid particle's new velocity is NaN.
    inject_nan: Option<(u64, u32)>,
    /// The facts of the first state that a divergence diagnosis reads.
    pub start: divergence::Start,
}

/// What a failed step has to undo to give back the state at its start (`Solver::undo`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Undo {
    /// Nothing was updated yet.
    Nothing,
    /// The fluid was updated (its state at the start is in the `_m` arrays).
    Fluid,
    /// The fluid and the boundary densities were (Symplectic after its predictor).
    FluidAndBoundRho,
}

impl Solver {
    pub fn new(scene: Scene, ps: ParticleSet) -> Result<Solver> {
        Self::build(scene, ps, true)
    }

    /// A solver continuing a run at `time` from the particles of one of its Parts (`-partbegin`):
    /// densities are the Part's, also with phases (DualSPHysics resets them to the phase ρ0 there
    /// too, which would throw away the state being restarted), and a Symplectic run takes the
    /// Part's next dt.
    pub fn resume(scene: Scene, ps: ParticleSet, time: f64, symplectic_dt_pre: Option<f64>) -> Result<Solver> {
        if scene.floating.is_some() {
            // The bodies' centres, velocities and turned inertia are not in a Part.
            bail!("unsupported: a -partbegin restart of a run with floating bodies");
        }
        if scene.boundary == Boundary::Mdbc && scene.motion.is_some() {
            // The case's normals are those of the walls at t = 0; DualSPHysics restarts from
            // the turned ones it saves in PartExtra files, which rsph does not write yet.
            bail!("unsupported: a -partbegin restart of an mDBC run with moving boundaries");
        }
        let mut s = Self::build(scene, ps, false)?;
        s.time = time;
        if let Some(m) = &mut s.moving {
            m.skip_to(time);
        }
        if let Some(f) = &s.scene.dt_fixed {
            s.dt_pre = f.at(time);
            s.dt_error = s.dt_pre - s.scene.dt_ini;
        }
        if let Some(dt) = symplectic_dt_pre {
            s.dt_pre = dt;
        }
        Ok(s)
    }

    fn build(scene: Scene, ps: ParticleSet, fresh: bool) -> Result<Solver> {
        let d3 = scene.dim == Dim::D3;
        let h = scene.h;
        let grid = Grid::new(scene.domain_min, scene.domain_max, 2.0 * h, d3);
        let periodicity = Periodicity {
            axes: (0..3).filter_map(|k| scene.periodic[k].map(|s| (k, s))).collect(),
            min: scene.domain_min,
            max: scene.domain_max,
            band: 2.0 * h * 1.001,
        };
        let (mut smin, mut smax) = (scene.domain_min, scene.domain_max);
        for &(k, _) in &periodicity.axes {
            smin[k] -= 2.0 * h * 1.01;
            smax[k] += 2.0 * h * 1.01;
        }
        let search = Grid::search(smin, smax, h, d3);
        let tc = TermConsts {
            h,
            cs0: scene.cs0,
            eta2: 0.01 * h * h,
            ddt_khc: 2.0 * h * scene.ddt_value * scene.cs0,
            ddt_gz: scene.rho0 * scene.gravity[2].abs() / scene.b,
            rho0: scene.rho0,
            gamma: scene.gamma,
            sps_smag: sps::constants(scene.dp, d3).0,
            sps_blin: sps::constants(scene.dp, d3).1,
        };
        let visco = scene.visco.value();
        let pc = PairConsts {
            ks2: kernel::support2(h),
            eta2: tc.eta2 as f32,
            mass_fluid: scene.mass_fluid as f32,
            mass_bound: scene.mass_bound as f32,
            mass_float: scene.floating.as_ref().and_then(|f| f.bodies.first()).map_or(scene.mass_fluid, |b| b.masspart) as f32,
            visco_fluid: visco as f32,
            visco_bound: (visco * scene.visco_bound_factor) as f32,
        };
        let relax = scene.multiphase.as_ref().map_or(0.0, |m| m.relaxation_dt);
        let dtp = DtParams { h, cs0: scene.cs0, cfl: scene.cfl, dt_min: scene.dt_min, relax };
        let limits = Limits {
            min: scene.domain_min,
            max: scene.domain_max,
            rho_min: scene.rhop_out.0 as f32,
            rho_max: scene.rhop_out.1 as f32,
            // A particle may not jump more than 0.9·dp in one step (DualSPHysics excludes it
            // as "excessive movement"); real flows stay orders of magnitude below.
            mov: 0.9 * scene.dp,
            d3,
            periodic: [0, 1, 2].map(|k| scene.periodic[k].is_some()),
            speed_max: divergence::speed_bound(&scene) as f32,
            rho_floor: 0.0,
        };
        let mp = scene.multiphase.as_ref();
        let mut fluid = Group::from_set(&ps, |k| k == BlockKind::Fluid, mp.map(|m| &m.block_phase[..]));
        // <special><initialize>: JSph::RunInitialize skips it on a restart.
        if fresh {
            for iv in &scene.init_velocity {
                iv.apply(&fluid.idp, &fluid.pos, &mut fluid.vel, &mut fluid.vel_m);
            }
        }
        let nn = mp.map(|m| {
            // DualSPHysics' LoadMultiphaseData: every fluid particle starts at its phase's ρ0.
            if fresh {
                for (r, &k) in fluid.rho.iter_mut().zip(&fluid.phase) {
                    *r = m.phases[k as usize].rho0 as f32;
                }
                fluid.rho_m.copy_from_slice(&fluid.rho);
            }
            let khc = 2.0 * h * scene.ddt_value;
            let unit = TermConsts { ddt_khc: 1.0, ..tc };
            let consts = NnConsts {
                ks2: kernel::support2(h),
                eta2: tc.eta2 as f32,
                mass_bound: scene.mass_bound as f32,
                phases: m
                    .phases
                    .iter()
                    .map(|ph| PhaseHot {
                        mass: ph.mass as f32,
                        khc: (khc * ph.cs) as f32,
                        hbp: rheology::Hbp32::new(&ph.hbp),
                        bed: ph.bed.map_or(Default::default(), |b| {
                            let (swl, pore) = b.pore.unwrap_or((0.0, 0.0));
                            bed_friction::BedHot { on: true, mu: b.mu as f32, swl: swl as f32, pore: pore as f32 }
                        }),
                    })
                    .collect(),
                ddt: match scene.ddt {
                    Ddt::None => NnDdt::None,
                    Ddt::Molteni => NnDdt::Molteni(Molteni::make(&unit)),
                    Ddt::Fourtakas => NnDdt::Fourtakas(Fourtakas::make(&unit)),
                    Ddt::FourtakasFull => NnDdt::FourtakasFull(Fourtakas::make(&unit)),
                },
                shift: scene.shifting.mode,
                published: m.law == HbpLaw::Published,
                split: m.splits_plastic_stress(),
                slip_walls: scene.boundary == Boundary::Mdbc && scene.slip != Slip::Vel0,
                walls_stop_ddt: match scene.ddt {
                    Ddt::Molteni => scene.boundary == Boundary::Dbc,
                    Ddt::Fourtakas => true,
                    Ddt::None | Ddt::FourtakasFull => false,
                },
                bed_dt: 0.0,
            };
            Nn { consts, interact: nn_pick(&scene, m.grad, m.visco), taits: m.phases.iter().map(|ph| Tait::multiphase(ph.b, ph.rho0, ph.gamma)).collect(), buffers: Default::default() }
        });
        if nn.is_none() {
            if let Viscosity::LaminarSps { .. } = scene.visco {
                // τ = 0 at the start.
                fluid.tau = vec![[0.0; 6]; fluid.len()];
                fluid.grad = vec![[0.0; 6]; fluid.len()];
            }
        }
        // Verlet keeps no x^n (`verlet::start_positions`): only Symplectic needs the positions' memory.
        if !matches!(scene.step, StepAlgorithm::Symplectic) {
            fluid.pos_m = Vec::new();
        }
        // The shifting sums exist only in a scene that shifts (the interaction takes an empty
        // slice otherwise).
        if scene.shifting.mode != ShiftMode::None {
            fluid.shift = vec![[0.0; 4]; fluid.len()];
        }
        let mut bound = Group::from_set(&ps, |k| k == BlockKind::Fixed || k == BlockKind::Moving, None);
        let floats = match &scene.floating {
            Some(sf) => {
                let mut g = Group::from_set(&ps, |k| k == BlockKind::Floating, None);
                if matches!(scene.visco, Viscosity::LaminarSps { .. }) {
                    // Their own stress is zero (JSphCpu: tau is zero for a non-fluid p1).
                    g.tau = vec![[0.0; 6]; g.len()];
                    g.grad = vec![[0.0; 6]; g.len()];
                }
                Some(floats::Floats::new(sf, g, d3, scene.gravity)?)
            }
            None => None,
        };
        if scene.boundary == Boundary::Mdbc {
            // JSph::ConfigBoundNormals: the normals given run to the wall's surface; the
            // ghost node is twice as far. Scene::new has checked that some are non-zero.
            bound.nor = initialize::bound_normals(&ps.bound_nor, &scene.init_normals, &bound.idp, &bound.pos).into_iter().map(|n| n.map(|v| v * 2.0)).collect();
        }
        // The case's copy goes before the sorts and hot copies are made: with it the start
        // was the run's peak (46 bytes per particle over the solver's arrays).
        drop(ps);
        for g in [&fluid, &bound] {
            for (i, p) in g.pos.iter().enumerate() {
                if limits.motive(*p, [0.0; 3], [0.0; 3], scene.rho0 as f32) != 0 {
                    bail!("particle id {} at ({}, {}, {}) is outside the simulation domain", g.idp[i], p[0], p[1], p[2]);
                }
            }
        }
        let moving = scene.motion.as_ref().map(|m| moving::Moving::new(m, d3)).transpose()?;
        let mut s = Solver {
            interact: pick(&scene),
            nn,
            moving,
            bound_moved: false,
            bound_vel_max: 0.0,
            tait: if scene.multiphase.is_some() { Tait::multiphase(scene.b, scene.rho0, scene.gamma) } else { Tait::new(scene.b, scene.rho0, scene.gamma) },
            dt_pre: scene.dt_fixed.as_ref().map_or(scene.dt_ini, |f| f.at(0.0)),
            // JSph::InitRun's first GetDt, against DtIni.
            dt_error: scene.dt_fixed.as_ref().map_or(f64::MIN, |f| f.at(0.0) - scene.dt_ini),
            scene,
            grid,
            search,
            periodicity,
            ghosts: GhostGroups::default(),
            fluid,
            bound,
            floats,
            tc,
            pc,
            dtp,
            limits,
            time: 0.0,
            nstep: 0,
            verlet_count: 0,
            last: StepInfo::default(),
            totals: Totals::default(),
            timers: Timers::default(),
            out_pending: Vec::new(),
            cells_used: 0,
            vel_max: 0.0,
            scratch: Scratch::default(),
            inject_nan: None,
            start: divergence::Start::default(),
        };
        s.settle_bound();
        s.divide()?;
        s.start = divergence::Start::of(&s.search, &s.fluid, &s.bound, s.scene.dp, (s.limits.rho_min, s.limits.rho_max));
        Ok(s)
    }

    /// Sorts the walls by cell and builds their hot copy, once: they are sorted again only when
    /// they move.
    fn settle_bound(&mut self) {
        sort_group(&self.search, &mut self.bound, &mut self.scratch, &mut Vec::new());
        self.bound.resize_aux();
        // Walls keep only their density's memory: their motion is imposed, so they have no
        // position or velocity memory and no acceleration.
        (self.bound.pos_m, self.bound.vel_m, self.bound.ace) = (Vec::new(), Vec::new(), Vec::new());
        self.bound.hot = Hot::default();
        build_hot(&self.search, &self.tait, &[], &mut self.bound, self.scene.kernel == KernelKind::Cubic, false);
    }

    /// Number of particles simulated now.
    pub fn np(&self) -> usize {
        self.fluid.len() + self.bound.len() + self.floats.as_ref().map_or(0, |f| f.group.len())
    }

    /// The positions of the boundary or floating particles `ids` (one pass over those groups);
    /// an id not there gets f64::MAX.
    pub fn bound_positions(&self, ids: &[u32]) -> Vec<[f64; 3]> {
        let mut out = vec![[f64::MAX; 3]; ids.len()];
        let ft = self.floats.as_ref().map(|f| &f.group);
        for g in std::iter::once(&self.bound).chain(ft) {
            for (i, id) in g.idp.iter().enumerate() {
                if let Some(k) = ids.iter().position(|x| x == id) {
                    out[k] = g.pos[i];
                }
            }
        }
        out
    }

    /// Fluid and floating particles: DualSPHysics' Npf (its fluid list holds both).
    pub fn npf(&self) -> usize {
        self.fluid.len() + self.floats.as_ref().map_or(0, |f| f.group.len())
    }

    /// What the scene's interaction instance is, for Run.out.
    pub fn instance_name(&self) -> String {
        let d = if self.scene.dim == Dim::D3 { "3D" } else { "2D" };
        if let Some(m) = &self.scene.multiphase {
            return format!("{d} {:?} multiphase {:?} {:?} {:?} DDT {:?} shifting {:?}", self.scene.kernel, m.grad, m.visco, m.law, self.scene.ddt, self.scene.shifting.mode);
        }
        format!("{d} {:?} {:?} DDT {:?} shifting {:?}", self.scene.kernel, self.scene.visco, self.scene.ddt, self.scene.shifting.mode)
    }

    /// Re-sorts the fluid by cell, drops excluded particles into `out_pending`, rebuilds the
    /// hot copy (positions, pressure) of both groups.
    fn divide(&mut self) -> Result<()> {
        let t0 = Instant::now();
        if self.periodicity.is_active() {
            self.periodicity.wrap(&mut self.fluid.pos, &mut self.fluid.pos_m);
        }
        let mut out = std::mem::take(&mut self.out_pending);
        sort_group(&self.search, &mut self.fluid, &mut self.scratch, &mut out);
        self.out_pending = out;
        if self.bound_moved {
            sort_group(&self.search, &mut self.bound, &mut self.scratch, &mut Vec::new());
        }
        let t1 = Instant::now();
        let taits = self.nn.as_ref().map_or(&[][..], |n| &n.taits[..]);
        self.vel_max = build_hot(&self.search, &self.tait, taits, &mut self.fluid, self.scene.kernel == KernelKind::Cubic, true);
        if self.bound_moved {
            self.bound_vel_max = build_hot(&self.search, &self.tait, &[], &mut self.bound, self.scene.kernel == KernelKind::Cubic, self.scene.dt_all_particles);
            self.bound_moved = false;
        } else {
            build_hot_rho(&self.tait, &[], &mut self.bound, self.scene.kernel == KernelKind::Cubic);
        }
        if let Some(f) = &mut self.floats {
            sort_group(&self.search, &mut f.group, &mut self.scratch, &mut Vec::new());
            f.refresh_slot();
            // The bodies' particles count in VelMax like the fluid (DualSPHysics' fluid list).
            let v = build_hot(&self.search, &self.tait, &[], &mut f.group, self.scene.kernel == KernelKind::Cubic, true);
            self.vel_max = self.vel_max.max(v);
        }
        // DtAllParticles: the moving walls' speed enters dt2 too (fixed ones are at rest).
        self.vel_max = self.vel_max.max(self.bound_vel_max);
        if self.periodicity.is_active() {
            self.periodicity.build(&self.search, &self.fluid.pos, &self.fluid.hot, &mut self.ghosts.fluid);
            self.periodicity.build(&self.search, &self.bound.pos, &self.bound.hot, &mut self.ghosts.bound);
        }
        self.cells_used = self.fluid.cells_used + self.bound.cells_used + self.floats.as_ref().map_or(0, |f| f.group.cells_used);
        self.timers.cells += (t1 - t0).as_secs_f64();
        self.timers.pre_forces += t1.elapsed().as_secs_f64();
        Ok(())
    }

    fn interaction(&mut self) -> Counts {
        let t0 = Instant::now();
        let c = match &mut self.nn {
            Some(nn) => (nn.interact)(&nn.consts, self.tc.h, &self.pc, &self.search, &mut self.fluid, &mut self.bound, &mut self.ghosts, &mut nn.buffers),
            None => (self.interact)(&self.tc, &self.pc, &self.search, &mut self.fluid, &mut self.bound, self.floats.as_mut(), &self.ghosts),
        };
        let f = &mut self.fluid;
        for a in &self.scene.acc_inputs {
            a.apply(self.time, self.scene.gravity, &f.idp, &f.pos, &f.vel, &mut f.ace);
        }
        self.timers.forces += t0.elapsed().as_secs_f64();
        self.totals.real += c.real;
        self.totals.checked += c.checked;
        c
    }

    /// Over the fluid and the floating particles (DualSPHysics' ComputeAceMax over Npb..Np).
    fn ace_max(&self) -> f64 {
        let ft = self.floats.as_ref().map_or(&[][..], |f| &f.group.ace[..]);
        let m = self.fluid.ace.iter().chain(ft).map(|a| a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).fold(0.0f32, f32::max);
        (m as f64).sqrt()
    }

    /// Test hook: at step `step` (1-based, as `nstep` counts them) the fluid particle `idp`
    /// gets a NaN velocity from its update, as a blown-up interaction would give it, so the
    /// divergence path can be exercised on any case. Nothing happens if that particle is not
    /// in the fluid then.
    pub fn inject_nan(&mut self, step: u64, idp: u32) {
        self.inject_nan = Some((step, idp));
    }

    /// Divergence checks on the particles (`divergence.rs`): on by default. Off, a density at
    /// or below zero and a speed above the bound are left to the ordinary exclusions, as
    /// DualSPHysics does; NaN and infinity still stop the run.
    pub fn set_divergence_checks(&mut self, on: bool) {
        self.limits.speed_max = if on { divergence::speed_bound(&self.scene) as f32 } else { f32::INFINITY };
        self.limits.rho_floor = if on { 0.0 } else { f32::NEG_INFINITY };
    }

    /// The speed above which a fluid particle stops the run (infinite when the checks are off).
    pub fn speed_bound(&self) -> f64 {
        f64::from(self.limits.speed_max)
    }

    /// Whether the test hook's NaN goes into this step's update ([`Solver::inject_nan`]).
    fn nan_hook_due(&self) -> bool {
        self.inject_nan.is_some_and(|(step, _)| step == self.nstep + 1)
    }

    /// After a fluid update: a particle the update left diverged (`Limits::motive`'s markers)
    /// stops the run. The per-step cost is one pass over the motive bytes.
    fn check_update(&mut self, undo: Undo, dt: f64, eval: &DtEval) -> Result<()> {
        if self.nan_hook_due() {
            let idp = self.inject_nan.take().map_or(u32::MAX, |h| h.1);
            if let Some(i) = self.fluid.idp.iter().position(|&x| x == idp) {
                self.fluid.vel[i][0] = f32::NAN;
                self.fluid.motive[i] = NOT_FINITE;
            }
        }
        if self.fluid.motive.iter().fold(0u8, |a, &m| a.max(m)) < DIVERGED {
            return Ok(());
        }
        let f = &self.fluid;
        let mut counts = [0usize; 3];
        // The most severe marker; among those, a particle already bad at the start of the step
        // (where the trouble came from), then the smallest Idp.
        let mut pick: Option<(usize, bool, u32, usize)> = None;
        for i in 0..f.len() {
            let kind = match f.motive[i] {
                NOT_FINITE => 0,
                NON_POSITIVE_DENSITY => 1,
                TOO_FAST => 2,
                _ => continue,
            };
            counts[kind] += 1;
            let v = f.vel_m[i];
            let was_ok = f.pos_m[i].iter().all(|x| x.is_finite()) && v.iter().all(|x| x.is_finite()) && f.rho_m[i].is_finite();
            let key = (kind, was_ok, f.idp[i], i);
            if pick.is_none_or(|p| (key.0, key.1, key.2) < (p.0, p.1, p.2)) {
                pick = Some(key);
            }
        }
        let (kind, _, _, i) = pick.expect("a marker was found");
        let trigger = match kind {
            0 => Trigger::NotFinite,
            1 => Trigger::NonPositiveDensity,
            _ => Trigger::TooFast { bound: f64::from(self.limits.speed_max) },
        };
        let mut d = Divergence::new(trigger, self.nstep + 1, self.time, Kept::BeforeStep);
        let mut c = Culprit::new(f.idp[i], f.pos[i], f.vel[i], f.rho[i]);
        c.before = Some((f.pos_m[i], f.vel_m[i], f.rho_m[i]));
        d.culprit = Some(c);
        d.counts = counts;
        d.dt = Some(dt);
        d.eval = Some(*eval);
        self.undo(undo)?;
        Err(d.into())
    }

    /// NaN or infinite dt inputs: the particle with a non-finite acceleration or density rate
    /// (smallest Idp) is named; the state at the start of the step is restored.
    fn diverged_forces(&mut self, inputs: String, undo: Undo) -> Result<Divergence> {
        let f = &self.fluid;
        let bad = (0..f.len()).filter(|&i| !(f.ace[i].iter().all(|a| a.is_finite()) && f.ar[i].is_finite())).min_by_key(|&i| f.idp[i]);
        let mut d = Divergence::new(Trigger::NonFiniteForces { inputs }, self.nstep + 1, self.time, Kept::BeforeStep);
        d.culprit = bad.map(|i| {
            let mut c = Culprit::new(f.idp[i], f.pos[i], f.vel[i], f.rho[i]);
            if undo != Undo::Nothing {
                c.before = Some((f.pos_m[i], f.vel_m[i], f.rho_m[i]));
            }
            c
        });
        self.undo(undo)?;
        Ok(d)
    }

    /// Puts back the state at the start of the step that failed (the integrators keep it in
    /// the `_m` arrays; a fixed or moving boundary has not moved yet when the fluid update is
    /// checked) and rebuilds the cell order and hot copy from it, so a Part of it can be
    /// written. Particles a Symplectic predictor excluded in that step stay excluded.
    fn undo(&mut self, undo: Undo) -> Result<()> {
        if undo == Undo::Nothing {
            return Ok(());
        }
        let f = &mut self.fluid;
        f.pos.copy_from_slice(&f.pos_m);
        f.vel.copy_from_slice(&f.vel_m);
        f.rho.copy_from_slice(&f.rho_m);
        f.motive.iter_mut().for_each(|m| *m = 0);
        if undo == Undo::FluidAndBoundRho {
            let b = &mut self.bound;
            b.rho.copy_from_slice(&b.rho_m);
            // The bodies' predictor moved their particles (the bodies keep their step start).
            if let Some(f) = &mut self.floats {
                let g = &mut f.group;
                g.pos.copy_from_slice(&g.pos_m);
                g.vel.copy_from_slice(&g.vel_m);
                g.rho.copy_from_slice(&g.rho_m);
            }
        }
        self.divide()
    }

    /// The step's dt; NaN or infinite inputs stop the run as diverged, undoing `undo`.
    fn dt(&mut self, c: &Counts, modif: &mut u32, undo: Undo) -> Result<DtEval> {
        let fixed = self.scene.dt_fixed.as_ref().map(|f| f.at(self.time));
        let (ace_max, visc_dt_max) = (self.ace_max(), c.visc_max as f64);
        let d = match dt_variable(&self.dtp, fixed, ace_max, self.vel_max, visc_dt_max, c.eta_max as f64) {
            Ok(d) => d,
            Err(e) => return Err(self.diverged_forces(e, undo)?.into()),
        };
        if d.raised_to_min {
            *modif += 1;
        }
        if fixed.is_some() {
            self.dt_error = self.dt_error.max(d.fixed_excess);
        }
        Ok(DtEval { dt: d, ace_max, visc_dt_max, vel_max: self.vel_max })
    }

    /// ViscoTime: the viscosity of the step that starts now (JSphCpuSingle::Run sets it
    /// before each step; the boundary's is ViscoBoundFactor times it there too).
    fn follow_visco_time(&mut self) {
        if let Some(t) = &self.scene.visco_time {
            let v = t.at_f32(self.time);
            self.pc.visco_fluid = v;
            self.pc.visco_bound = v * self.scene.visco_bound_factor as f32;
        }
    }

    /// mDBC: the walls' density from the fluid at their ghost nodes, and their pressure from
    /// it, before the interaction (of the Verlet step, of the Symplectic predictor).
    /// `corrector`: before the Symplectic corrector's interaction, where only the slip modes
    /// correct (DualSPHysics' MdbcCorrector).
    fn mdbc_correction(&mut self, corrector: bool) {
        if self.scene.boundary != Boundary::Mdbc || (corrector && self.scene.slip == Slip::Vel0) {
            return;
        }
        let t0 = Instant::now();
        let s = &self.scene;
        let (h, d3) = (self.tc.h, s.dim == Dim::D3);
        let (ks2, rho0) = (self.pc.ks2, s.rho0 as f32);
        let src = match &self.nn {
            None => mdbc::Source::Single { mass: self.pc.mass_fluid },
            Some(nn) => mdbc::Source::Phases { phases: &nn.consts.phases, phase: &self.fluid.phase, press: &self.fluid.hot.press, wall: self.tait },
        };
        let (grid, fl, bd) = (&self.search, &self.fluid, &mut self.bound);
        if s.slip != Slip::Vel0 {
            let c = mdbc::SlipConsts {
                mass_bound: self.pc.mass_bound,
                rho0,
                cs02: s.cs0 * s.cs0,
                dp2: (s.dp * s.dp) as f32,
                gravity: s.gravity.map(|g| g as f32),
                no_slip: s.slip == Slip::NoSlip,
            };
            match (s.kernel, d3) {
                (KernelKind::Wendland, false) => mdbc::correct_slip::<false, _>(&Wendland::new(h, false), ks2, &c, src, grid, fl, bd),
                (KernelKind::Wendland, true) => mdbc::correct_slip::<true, _>(&Wendland::new(h, true), ks2, &c, src, grid, fl, bd),
                (KernelKind::Cubic, false) => mdbc::correct_slip::<false, _>(&Cubic::new(h, false), ks2, &c, src, grid, fl, bd),
                (KernelKind::Cubic, true) => mdbc::correct_slip::<true, _>(&Cubic::new(h, true), ks2, &c, src, grid, fl, bd),
            }
        } else {
            match (s.kernel, d3) {
                (KernelKind::Wendland, false) => mdbc::correct::<false, _>(&Wendland::new(h, false), ks2, src, rho0, grid, fl, bd),
                (KernelKind::Wendland, true) => mdbc::correct::<true, _>(&Wendland::new(h, true), ks2, src, rho0, grid, fl, bd),
                (KernelKind::Cubic, false) => mdbc::correct::<false, _>(&Cubic::new(h, false), ks2, src, rho0, grid, fl, bd),
                (KernelKind::Cubic, true) => mdbc::correct::<true, _>(&Cubic::new(h, true), ks2, src, rho0, grid, fl, bd),
            }
        }
        build_hot_rho(&self.tait, &[], &mut self.bound, self.scene.kernel == KernelKind::Cubic);
        self.timers.pre_forces += t0.elapsed().as_secs_f64();
    }

    fn shift_displacements(&mut self, dt: f64) -> bool {
        if self.scene.shifting.mode == ShiftMode::None {
            return false;
        }
        let s = &self.scene;
        shifting::displacements(&mut self.fluid.shift, &self.fluid.vel, dt, s.shifting.coef, s.h, s.shifting.tfs, s.dp, s.dim == Dim::D3);
        true
    }

    /// Moves the moving boundaries over the step [time, time+dt] that was just integrated.
    fn run_motion(&mut self, dt: f64) -> Result<()> {
        if let Some(m) = &mut self.moving {
            let slip = self.scene.boundary == Boundary::Mdbc && self.scene.slip != Slip::Vel0;
            let v0 = if slip { self.bound.vel.clone() } else { Vec::new() };
            m.apply(self.time, dt, &mut self.bound, &self.limits)?;
            if slip {
                // JSphCpu::CopyMotionVelAce: in f64 from the f32 velocities, then rounded.
                let b = &mut self.bound;
                b.mace = b.vel.iter().zip(&v0).map(|(v, o)| std::array::from_fn(|k| ((v[k] as f64 - o[k] as f64) / dt) as f32)).collect();
            }
            self.bound_moved = true;
        }
        Ok(())
    }

    /// One time step. Returns its dt.
    pub fn step(&mut self) -> Result<f64> {
        let np = self.np() as u64;
        let g = self.scene.gravity;
        let d3 = self.scene.dim == Dim::D3;
        let rho0 = self.scene.rho0 as f32;
        let mut modif = 0;
        self.follow_visco_time();
        if let Some(nn) = &mut self.nn {
            // Symplectic integrates with dt_pre; Verlet with the dt its forces give, the last one's.
            let symplectic = matches!(self.scene.step, StepAlgorithm::Symplectic);
            nn.consts.bed_dt = if symplectic || self.nstep == 0 { self.dt_pre } else { self.last.dt } as f32;
        }
        let (dt, counts, eval) = match self.scene.step {
            StepAlgorithm::Verlet { euler_every } => {
                self.mdbc_correction(false);
                let c = self.interaction();
                let eval = self.dt(&c, &mut modif, Undo::Nothing)?;
                let dt = eval.dt.dt;
                let shifted = self.shift_displacements(dt);
                let t0 = Instant::now();
                self.verlet_count += 1;
                let euler = self.verlet_count >= euler_every;
                if euler {
                    self.verlet_count = 0;
                }
                // The shift buffer is taken out for the update so no copy is made.
                let sh = std::mem::take(&mut self.fluid.shift);
                let shift = shifted.then_some(&sh[..]);
                verlet::fluid(&mut self.fluid, dt, euler, g, shift, &self.limits, d3);
                if self.nan_hook_due() || self.fluid.motive.iter().any(|&m| m >= DIVERGED) {
                    self.fluid.pos_m = verlet::start_positions(&self.fluid, dt, g, shift, d3);
                }
                self.fluid.shift = sh;
                self.check_update(Undo::Fluid, dt, &eval)?;
                verlet::bound(&mut self.bound, dt, euler, rho0);
                if let Some(f) = &mut self.floats {
                    f.verlet(self.time, dt, euler, rho0, &self.limits)?;
                }
                self.run_motion(dt)?;
                self.timers.compute_step += t0.elapsed().as_secs_f64();
                self.divide()?;
                (dt, c, eval)
            }
            StepAlgorithm::Symplectic => {
                let dt = self.dt_pre;
                self.mdbc_correction(false);
                let c1 = self.interaction();
                let eval_p = self.dt(&c1, &mut modif, Undo::Nothing)?;
                let dt_p = eval_p.dt.dt;
                let t0 = Instant::now();
                symplectic::predictor_fluid(&mut self.fluid, dt, g, &self.limits, d3);
                self.check_update(Undo::Fluid, dt, &eval_p)?;
                symplectic::predictor_bound(&mut self.bound, dt, rho0);
                if let Some(f) = &mut self.floats {
                    f.predictor(self.time, dt, rho0, &self.limits)?;
                }
                self.timers.compute_step += t0.elapsed().as_secs_f64();
                self.divide()?;
                self.mdbc_correction(true);
                let c2 = self.interaction();
                let eval = self.dt(&c2, &mut modif, Undo::FluidAndBoundRho)?;
                let dt_c = eval.dt.dt;
                let shifted = self.shift_displacements(dt);
                let t0 = Instant::now();
                let sh = std::mem::take(&mut self.fluid.shift);
                symplectic::corrector_fluid(&mut self.fluid, dt, g, shifted.then_some(&sh[..]), &self.limits, d3);
                self.fluid.shift = sh;
                self.check_update(Undo::FluidAndBoundRho, dt, &eval)?;
                symplectic::corrector_bound(&mut self.bound, dt, rho0);
                if let Some(f) = &mut self.floats {
                    f.corrector(self.time, dt, rho0, &self.limits)?;
                }
                self.run_motion(dt)?;
                self.timers.compute_step += t0.elapsed().as_secs_f64();
                self.divide()?;
                self.dt_pre = dt_p.min(dt_c);
                (dt, Counts::merge(c1, c2), eval)
            }
        };
        self.time += dt;
        self.nstep += 1;
        self.totals.steps += 1;
        self.totals.particle_steps += np;
        self.totals.dt_modif += modif as u64;
        self.last = StepInfo { dt, dt_modif: modif, counts, eval };
        Ok(dt)
    }

    /// The cells around the fluid and floating particles (one cell of margin, clamped to the
    /// grid) as DualSPHysics reports them: (DomainMin, DomainMax, number of cells).
    pub fn fluid_domain(&self) -> ([f64; 3], [f64; 3], usize) {
        let gr = &self.grid;
        let mut lo = [usize::MAX; 3];
        let mut hi = [0usize; 3];
        let ft = self.floats.as_ref().map_or(&[][..], |f| &f.group.pos[..]);
        for p in self.fluid.pos.iter().chain(ft) {
            let c = gr.coords(*p);
            for k in 0..3 {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        if self.fluid.is_empty() {
            return (gr.origin, gr.origin, 0);
        }
        let mut dmin = [0.0; 3];
        let mut dmax = [0.0; 3];
        let mut nct = 1;
        for k in 0..3 {
            let a = lo[k].saturating_sub(1);
            let b = (hi[k] + 1).min(gr.n[k] - 1);
            dmin[k] = gr.origin[k] + a as f64 * gr.cell;
            dmax[k] = gr.origin[k] + (b + 1) as f64 * gr.cell;
            nct *= b - a + 1;
        }
        (dmin, dmax, nct)
    }

    /// Bytes held by the particle and cell arrays (their capacity), by what they hold, all
    /// groups together: the memory report of Run.out.
    pub fn memory(&self) -> Vec<(&'static str, usize)> {
        fn cap<T>(v: &Vec<T>) -> usize {
            v.capacity() * std::mem::size_of::<T>()
        }
        let both = |f: &dyn Fn(&Group) -> usize| f(&self.fluid) + f(&self.bound) + self.floats.as_ref().map_or(0, |ft| f(&ft.group));
        let sc = &self.scratch;
        let mut m = vec![
            ("ids, exclusion marks", both(&|g| cap(&g.idp) + cap(&g.motive))),
            ("positions (f64)", both(&|g| cap(&g.pos))),
            ("velocities, densities", both(&|g| cap(&g.vel) + cap(&g.rho))),
            ("integrator memory", both(&|g| cap(&g.pos_m) + cap(&g.vel_m) + cap(&g.rho_m))),
            ("accelerations, drho/dt", both(&|g| cap(&g.ace) + cap(&g.ar))),
            ("shifting sums", both(&|g| cap(&g.shift))),
            ("SPS stresses, phases, mDBC normals", both(&|g| cap(&g.tau) + cap(&g.grad) + cap(&g.phase) + cap(&g.nor))),
            ("hot f32 copy", both(&|g| g.hot.bytes())),
            ("cell tables", both(&|g| cap(&g.begin)) + cap(&sc.cell) + cap(&sc.perm)),
            ("sort scratch", cap(&sc.buf)),
            ("periodic copies", self.ghosts.fluid.bytes() + self.ghosts.bound.bytes()),
        ];
        if let Some(n) = &self.nn {
            m.push(("velocity gradients, neighbour lists", cap(&n.buffers.grad) + n.buffers.pairs.bytes()));
        }
        m
    }

    /// The sum of [`Solver::memory`].
    pub fn memory_bytes(&self) -> usize {
        self.memory().iter().map(|e| e.1).sum()
    }

    /// Runs `f` (the output of a Part) with the buffers that every step rebuilds handed back to
    /// the allocator: the sort's scratch, the multiphase pair lists and, where the Part's
    /// rheology fields do not read it, the fluid's hot copy. The Part's and the state's copies
    /// of the particles (36 to 44 bytes per particle while they last) then take their place
    /// instead of adding to the run's peak memory. The hot copy is rebuilt from the same
    /// arrays afterwards, so the next step sees what it would have seen.
    pub fn with_output_room<R>(&mut self, f: impl FnOnce(&mut Solver) -> R) -> R {
        self.scratch.buf = Vec::new();
        let hot = self.nn.is_none();
        if let Some(nn) = &mut self.nn {
            nn.buffers.pairs = multiphase::PairList::default();
        }
        if hot {
            self.fluid.hot.release_copies();
        }
        let r = f(self);
        if hot {
            // Single phase (`hot` only then): the scene's one EOS.
            build_hot(&self.search, &self.tait, &[], &mut self.fluid, self.scene.kernel == KernelKind::Cubic, false);
        }
        r
    }

    /// Excluded particles since the last call.
    pub fn take_out(&mut self) -> Vec<OutParticle> {
        std::mem::take(&mut self.out_pending)
    }

    /// The current particles in id order (for output): ids, positions (in double precision
    /// when `pos_double`, else built in single precision: a Part's copy at 32, not 44, bytes
    /// per particle), velocities, densities.
    pub fn snapshot(&mut self, pos_double: bool) -> Snapshot {
        let n = self.np();
        // Where each id is (index·4 + group: 0 fluid, 1 boundary, 2 floating), by id: 4 bytes
        // per id of the case and one pass, where a sorted list of (id, group, index) took 16
        // and a sort.
        let ft_idp = self.floats.as_ref().map_or(&[][..], |f| &f.group.idp[..]);
        let ids = self.bound.idp.iter().chain(&self.fluid.idp).chain(ft_idp).max().map_or(0, |&m| m as usize + 1);
        let mut slot = vec![u32::MAX; ids];
        for (gi, idp) in [&self.fluid.idp[..], &self.bound.idp[..], ft_idp].into_iter().enumerate() {
            for (i, &id) in idp.iter().enumerate() {
                slot[id as usize] = (i as u32) << 2 | gi as u32;
            }
        }
        let fields = self.nn.as_ref().map(|nn| {
            let d3 = self.scene.dim == Dim::D3;
            let f = match (d3, self.scene.kernel) {
                (false, KernelKind::Wendland) => nn_fields::<false, Wendland>,
                (false, KernelKind::Cubic) => nn_fields::<false, Cubic>,
                (true, KernelKind::Wendland) => nn_fields::<true, Wendland>,
                (true, KernelKind::Cubic) => nn_fields::<true, Cubic>,
            };
            f(&nn.consts, self.tc.h, &self.search, &mut self.fluid, &mut self.bound, &mut self.ghosts)
        });
        let mut s = Snapshot { idp: Vec::with_capacity(n), pos: PartPos::with_capacity(n, pos_double), vel: Vec::with_capacity(n), rho: Vec::with_capacity(n), nn: None };
        if fields.is_some() {
            s.nn = Some(NnSnapshot { visc_eff: Vec::with_capacity(n), shear_rate: Vec::with_capacity(n), stress: Vec::with_capacity(n) });
        }
        for (id, &e) in slot.iter().enumerate().filter(|e| *e.1 != u32::MAX) {
            let (gi, i) = (e & 3, (e >> 2) as usize);
            let b = gi != 0;
            let id = id as u32;
            let g = match gi {
                0 => &self.fluid,
                1 => &self.bound,
                _ => &self.floats.as_ref().expect("a floating slot").group,
            };
            s.idp.push(id);
            s.pos.push(g.pos[i]);
            s.vel.push(g.vel[i]);
            s.rho.push(g.rho[i]);
            if let (Some(f), Some(nn)) = (&fields, s.nn.as_mut()) {
                let v = |a: &Vec<f32>| if b { 0.0 } else { a[i] };
                nn.visc_eff.push(v(&f[0]));
                nn.shear_rate.push(v(&f[1]));
                nn.stress.push(v(&f[2]));
            }
        }
        s
    }
}

/// Per-particle rheology diagnostics of a multiphase run (0 for boundary particles).
#[derive(Debug, Default, Clone)]
pub struct NnSnapshot {
    /// Effective kinematic viscosity η, m²/s (the scene's law with the SPH |D|).
    pub visc_eff: Vec<f32>,
    /// Shear rate γ̇ = sqrt(2 D:D), 1/s.
    pub shear_rate: Vec<f32>,
    /// Shear stress magnitude ρ·η·γ̇, Pa.
    pub stress: Vec<f32>,
}

impl NnSnapshot {
    /// The arrays under their Part-file names ([`crate::io::partdata::RHEOLOGY_ARRAYS`]).
    pub fn columns(&self) -> [(&'static str, &[f32]); 3] {
        let [a, b, c] = crate::io::partdata::RHEOLOGY_ARRAYS;
        [(a, &self.visc_eff), (b, &self.shear_rate), (c, &self.stress)]
    }
    /// [`NnSnapshot::columns`], taking the arrays (a Part file's item owns them).
    pub fn into_columns(self) -> [(&'static str, Vec<f32>); 3] {
        let [a, b, c] = crate::io::partdata::RHEOLOGY_ARRAYS;
        [(a, self.visc_eff), (b, self.shear_rate), (c, self.stress)]
    }
}

/// Particles in id order.
#[derive(Debug, Clone)]
pub struct Snapshot {
    pub idp: Vec<u32>,
    pub pos: PartPos,
    pub vel: Vec<[f32; 3]>,
    pub rho: Vec<f32>,
    /// Multiphase runs only.
    pub nn: Option<NnSnapshot>,
}


/// Sorts a group by cell (stable), moving particles with a non-zero motive to `out`.
fn sort_group(grid: &Grid, g: &mut Group, s: &mut Scratch, out: &mut Vec<OutParticle>) {
    let nc = grid.ncells();
    s.cell.clear();
    s.cell.par_extend(g.pos.par_iter().zip(&g.motive).with_min_len(cells::PAR_MIN).map(|(&p, &m)| if m != 0 { nc as u32 } else { grid.index(grid.coords(p)) as u32 }));
    g.cells_used = cells::counting_sort(&s.cell, nc, &mut g.begin, &mut s.perm);
    let keep = g.begin[nc] as usize;
    let words = cells::scratch_words(g.len());
    if s.buf.len() < words {
        s.buf.resize(words, 0);
    }
    let buf = &mut s.buf;
    cells::permute_via(&mut g.pos, &s.perm, buf);
    cells::permute_via(&mut g.pos_m, &s.perm, buf);
    cells::permute_via(&mut g.idp, &s.perm, buf);
    cells::permute_via(&mut g.vel, &s.perm, buf);
    cells::permute_via(&mut g.rho, &s.perm, buf);
    cells::permute_via(&mut g.vel_m, &s.perm, buf);
    cells::permute_via(&mut g.rho_m, &s.perm, buf);
    cells::permute_via(&mut g.motive, &s.perm, buf);
    let sps = !g.tau.is_empty();
    if sps {
        cells::permute_via(&mut g.tau, &s.perm, buf);
    }
    let phased = !g.phase.is_empty();
    if phased {
        cells::permute_via(&mut g.phase, &s.perm, buf);
    }
    if !g.nor.is_empty() {
        // Walls are never excluded: the normals need no truncation below.
        cells::permute_via(&mut g.nor, &s.perm, buf);
    }
    if !g.mace.is_empty() {
        cells::permute_via(&mut g.mace, &s.perm, buf);
    }
    for i in keep..g.len() {
        out.push(OutParticle { idp: g.idp[i], pos: g.pos[i], vel: g.vel[i], rho: g.rho[i], motive: g.motive[i] });
    }
    g.idp.truncate(keep);
    g.pos.truncate(keep);
    g.vel.truncate(keep);
    g.rho.truncate(keep);
    g.pos_m.truncate(keep);
    g.vel_m.truncate(keep);
    g.rho_m.truncate(keep);
    g.motive.truncate(keep);
    g.motive.iter_mut().for_each(|m| *m = 0);
    if phased {
        g.phase.truncate(keep);
    }
    if !g.ace.is_empty() {
        g.ace.resize(keep, [0.0; 3]);
    }
    g.ar.resize(keep, 0.0);
    if !g.shift.is_empty() {
        g.shift.resize(keep, [0.0; 4]);
    }
    if sps {
        g.tau.truncate(keep);
        g.grad.resize(keep, [0.0; 6]);
    }
}

/// Fills the hot copy of a group; returns max |v| when `vel_max` is asked for. `phase_taits`
/// (multiphase fluid) gives each phase its EOS; otherwise `tait` is used.
fn build_hot(grid: &Grid, tait: &Tait, phase_taits: &[Tait], g: &mut Group, tensile: bool, vel_max: bool) -> f64 {
    let n = g.len();
    let o = grid.origin;
    let h = &mut g.hot;
    h.x.clear();
    h.y.clear();
    h.z.clear();
    h.vx.clear();
    h.vy.clear();
    h.vz.clear();
    h.x.par_extend(g.pos.par_iter().with_min_len(cells::PAR_MIN).map(|p| (p[0] - o[0]) as f32));
    h.y.par_extend(g.pos.par_iter().with_min_len(cells::PAR_MIN).map(|p| (p[1] - o[1]) as f32));
    h.z.par_extend(g.pos.par_iter().with_min_len(cells::PAR_MIN).map(|p| (p[2] - o[2]) as f32));
    h.vx.par_extend(g.vel.par_iter().with_min_len(cells::PAR_MIN).map(|v| v[0]));
    h.vy.par_extend(g.vel.par_iter().with_min_len(cells::PAR_MIN).map(|v| v[1]));
    h.vz.par_extend(g.vel.par_iter().with_min_len(cells::PAR_MIN).map(|v| v[2]));
    h.tau.clear();
    h.tau.extend_from_slice(&g.tau);
    h.phase.clear();
    h.phase.extend_from_slice(&g.phase);
    debug_assert_eq!(h.x.len(), n);
    build_hot_rho(tait, phase_taits, g, tensile);
    if vel_max {
        // f32::max is order-free (NaN ignored), so the parallel reduction is exact.
        let m = g.vel.par_iter().with_min_len(cells::PAR_MIN).map(|v| v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).reduce(|| 0.0f32, f32::max);
        (m as f64).sqrt()
    } else {
        0.0
    }
}

/// Density, EOS pressure and tensile term of the hot copy.
fn build_hot_rho(tait: &Tait, phase_taits: &[Tait], g: &mut Group, tensile: bool) {
    let h = &mut g.hot;
    h.rho.clear();
    h.rho.extend_from_slice(&g.rho);
    h.irho.clear();
    h.irho.par_extend(g.rho.par_iter().with_min_len(cells::PAR_MIN).map(|&r| 1.0 / r));
    h.press.clear();
    if phase_taits.is_empty() {
        h.press.par_extend(g.rho.par_iter().with_min_len(cells::PAR_MIN).map(|&r| tait.press(r)));
    } else {
        // Multiphase (spec §2.2): each fluid particle's phase EOS.
        h.press.par_extend(g.rho.par_iter().zip(&g.phase).with_min_len(cells::PAR_MIN).map(|(&r, &k)| phase_taits[k as usize].press(r)));
    }
    h.tens.clear();
    if tensile {
        h.tens.par_extend(h.press.par_iter().zip(&g.rho).with_min_len(cells::PAR_MIN).map(|(&p, &r)| kernel::tensil_r(p, r)));
    }
}
