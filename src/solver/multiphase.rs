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
//!
//! Only scenes with `<nnphases>` run this; the Newtonian loop (`forces.rs`) has none of it.
//! Monomorphised over dimension, kernel, gradient path and viscous treatment; the DDT and
//! shifting variants are loop-invariant branches here (predicted perfectly), which keeps the
//! number of instances at 24 instead of 288 while the effective viscosity dominates the cost.

use rayon::prelude::*;

use super::batch::{Near, BLOCK};
use super::cells::Grid;
use super::ddt::{DdtTerm, Fourtakas, Molteni};
use super::forces::{Counts, GhostGroups, Hot, CHUNK};
use super::kernel::Kernel;
use super::rheology::Hbp32;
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
    #[inline(always)]
    fn bound_switches_off(&self) -> bool {
        matches!(self, NnDdt::Molteni(_) | NnDdt::Fourtakas(_))
    }
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn pair(
        &self,
        rho_a: f32,
        rho_b: f32,
        irho_b: f32,
        drz: f32,
        irr: f32,
        dot3: f32,
        mass: f32,
    ) -> f32 {
        match self {
            NnDdt::None => 0.0,
            NnDdt::Molteni(t) => t.pair(rho_a, rho_b, irho_b, drz, irr, dot3, mass),
            NnDdt::Fourtakas(t) => t.pair(rho_a, rho_b, irho_b, drz, irr, dot3, mass),
            NnDdt::FourtakasFull(t) => t.pair(rho_a, rho_b, irho_b, drz, irr, dot3, mass),
        }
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
            tau: if pass2 && stress {
                fl.tau[i]
            } else {
                [0.0; 6]
            },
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
    real: u32,
    checked: u32,
}

/// What a pass does with one real neighbour: `BOUND` = a boundary particle, `j` its index in
/// group `g`. A trait rather than a closure so each of the four neighbour groups gets its own
/// inlined copy with `BOUND` a constant.
trait Visit {
    fn pair<const BOUND: bool>(
        &self,
        acc: &mut Acc,
        g: &Hot,
        j: usize,
        dx: f32,
        dy: f32,
        dz: f32,
        rr2: f32,
    );
}

/// The real neighbours of `me` (inside 2h, not itself) in one group, block by block.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn scan<const D3: bool, const BOUND: bool, V: Visit>(
    v: &V,
    ks2: f32,
    sp: &super::cells::Spans,
    me: &Me,
    g: &Hot,
    begin: &[u32],
    near: &mut Near,
    acc: &mut Acc,
) {
    if g.is_empty() {
        return;
    }
    sp.for_each(begin, |lo, hi| {
        acc.checked += (hi - lo) as u32;
        let mut b0 = lo;
        while b0 < hi {
            let b1 = (b0 + BLOCK).min(hi);
            let ys = if D3 { &g.y[b0..b1] } else { &g.x[b0..b1] };
            near.fill::<D3>(me.x, me.y, me.z, &g.x[b0..b1], ys, &g.z[b0..b1], ks2);
            acc.real += near.n as u32;
            for k in 0..near.n {
                let dy = if D3 { near.dy[k] } else { 0.0 };
                v.pair::<BOUND>(
                    acc,
                    g,
                    b0 + near.j[k] as usize,
                    near.dx[k],
                    dy,
                    near.dz[k],
                    near.rr2[k],
                );
            }
            b0 = b1;
        }
    });
}

/// Visits every real neighbour of `me`: fluid, boundary, then the periodic copies of both.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn neighbours<const D3: bool, V: Visit>(
    v: &V,
    ks2: f32,
    grid: &Grid,
    me: &Me,
    fl: &Hot,
    fbegin: &[u32],
    bd: &Hot,
    bbegin: &[u32],
    gh: &GhostGroups,
    near: &mut Near,
    acc: &mut Acc,
) {
    let sp = grid.spans([me.x, me.y, me.z], ks2.sqrt());
    scan::<D3, false, V>(v, ks2, &sp, me, fl, fbegin, near, acc);
    scan::<D3, true, V>(v, ks2, &sp, me, bd, bbegin, near, acc);
    scan::<D3, false, V>(v, ks2, &sp, me, &gh.fluid.hot, &gh.fluid.begin, near, acc);
    scan::<D3, true, V>(v, ks2, &sp, me, &gh.bound.hot, &gh.bound.begin, near, acc);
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
/// (with the largest η of the FDA pairs).
#[allow(clippy::too_many_arguments)]
pub fn pass1<const D3: bool, const SPH: bool, const CONSTEQ: bool, K: Kernel>(
    k: &K,
    nc: &NnConsts,
    grid: &Grid,
    fl: &Hot,
    fbegin: &[u32],
    bd: &Hot,
    bbegin: &[u32],
    gh: &GhostGroups,
    out: Pass1Out<'_>,
) -> Counts {
    let n = fl.len();
    assert!(out.ace.len() == n && out.ar.len() == n && out.shift.len() == n && fl.phase.len() == n);
    assert!(!SPH || out.grad.len() == n);
    let nchunks = n.div_ceil(CHUNK);
    let grad_c: Vec<&mut [Sym]> = if SPH {
        out.grad.chunks_mut(CHUNK).collect()
    } else {
        (0..nchunks).map(|_| <&mut [Sym]>::default()).collect()
    };
    let shift_on = nc.shift != ShiftMode::None;
    let bound_cancels = matches!(nc.shift, ShiftMode::IgnoreBound | ShiftMode::IgnoreFixed);
    out.ace
        .par_chunks_mut(CHUNK)
        .zip(out.ar.par_chunks_mut(CHUNK))
        .zip(out.shift.par_chunks_mut(CHUNK))
        .zip(grad_c.into_par_iter())
        .enumerate()
        .map(|(ci, (((ace_c, ar_c), sh_c), gr_c))| {
            let mut counts = Counts::default();
            let mut near = Near::new();
            for q in 0..ace_c.len() {
                let i = ci * CHUNK + q;
                let me = Me::load::<D3, K>(fl, i, false, CONSTEQ, CONSTEQ);
                let pha = &nc.phases[me.phase as usize];
                let mut acc = Acc::default();
                let v = Pass1Pair::<D3, SPH, CONSTEQ, K> {
                    k,
                    nc,
                    me,
                    pha,
                    shift_on,
                    bound_cancels,
                };
                neighbours::<D3, _>(
                    &v, nc.ks2, grid, &me, fl, fbegin, bd, bbegin, gh, &mut near, &mut acc,
                );
                if !D3 {
                    acc.ace[1] = 0.0;
                }
                ace_c[q] = acc.ace;
                ar_c[q] = acc.ar
                    + if nc.ddt.active() && !acc.ddt_off {
                        acc.delta * pha.khc
                    } else {
                        0.0
                    };
                if SPH {
                    gr_c[q] = acc.grad;
                }
                if shift_on {
                    sh_c[q] = if acc.sh_cancel {
                        [0.0, 0.0, 0.0, f32::MAX]
                    } else {
                        acc.sh
                    };
                }
                counts.visc_max = counts.visc_max.max(acc.visc);
                counts.eta_max = counts.eta_max.max(acc.eta_max);
                counts.real += acc.real as u64;
                counts.checked += acc.checked as u64;
            }
            counts
        })
        .reduce(Counts::default, Counts::merge)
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
pub fn particle_eta<const CONSTEQ: bool>(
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
        .map(|(ci, (e_c, t_c))| {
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
        })
        .reduce(|| 0.0, f32::max)
}

/// SPH path, pass 2: adds the viscous acceleration (Morris with η_a+η_b, the divergence of
/// τ_a+τ_b, or with `split` both) to `ace`. Reads `eta`/`tau` of the hot copies (ghosts refreshed).
#[allow(clippy::too_many_arguments)]
pub fn pass2<const D3: bool, const CONSTEQ: bool, K: Kernel>(
    k: &K,
    nc: &NnConsts,
    grid: &Grid,
    fl: &Hot,
    fbegin: &[u32],
    bd: &Hot,
    bbegin: &[u32],
    gh: &GhostGroups,
    ace: &mut [[f32; 3]],
) {
    assert!(ace.len() == fl.len());
    ace.par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(ci, ace_c)| {
            let mut near = Near::new();
            for q in 0..ace_c.len() {
                let i = ci * CHUNK + q;
                let me = Me::load::<D3, K>(fl, i, true, CONSTEQ, CONSTEQ || nc.split);
                let mut acc = Acc::default();
                let v = Pass2Pair::<D3, CONSTEQ, K> { k, nc, me };
                neighbours::<D3, _>(
                    &v, nc.ks2, grid, &me, fl, fbegin, bd, bbegin, gh, &mut near, &mut acc,
                );
                let a = &mut ace_c[q];
                a[0] += acc.ace[0];
                if D3 {
                    a[1] += acc.ace[1];
                }
                a[2] += acc.ace[2];
            }
        });
}

/// Pass 1's work on one pair.
struct Pass1Pair<'a, const D3: bool, const SPH: bool, const CONSTEQ: bool, K: Kernel> {
    k: &'a K,
    nc: &'a NnConsts,
    me: Me,
    pha: &'a PhaseHot,
    shift_on: bool,
    bound_cancels: bool,
}

impl<const D3: bool, const SPH: bool, const CONSTEQ: bool, K: Kernel> Visit
    for Pass1Pair<'_, D3, SPH, CONSTEQ, K>
{
    #[inline(always)]
    fn pair<const BOUND: bool>(
        &self,
        acc: &mut Acc,
        g: &Hot,
        j: usize,
        dx: f32,
        dy: f32,
        dz: f32,
        rr2: f32,
    ) {
        let (k, nc, me, pha, shift_on, bound_cancels) = (
            self.k,
            self.nc,
            &self.me,
            self.pha,
            self.shift_on,
            self.bound_cancels,
        );
        let bound = BOUND;
        let pb = if bound { me.phase } else { g.phase[j] };
        let phb = &nc.phases[pb as usize];
        let mass = if bound { nc.mass_bound } else { phb.mass };
        let fac = k.fac(rr2);
        let fr = [fac * dx, fac * dy, fac * dz];
        let (rho_b, irho_b) = (g.rho[j], g.irho[j]);
        let irr = 1.0 / (rr2 + nc.eta2);
        let mut prs = (me.press + g.press[j]) * (me.irho * irho_b);
        if K::TENSILE {
            prs += k.tensil_f(rr2) * (me.tens + g.tens[j]);
        }
        let p_vpm = -prs * mass;
        acc.ace[0] += p_vpm * fr[0];
        acc.ace[1] += p_vpm * fr[1];
        acc.ace[2] += p_vpm * fr[2];
        let dv = [
            me.v[0] - g.vx[j],
            if D3 { me.v[1] - g.vy[j] } else { 0.0 },
            me.v[2] - g.vz[j],
        ];
        acc.ar += mass * (dv[0] * fr[0] + dv[1] * fr[1] + dv[2] * fr[2]) * (me.rho * irho_b);
        let drfr = fac * rr2;
        if nc.ddt.active() {
            if bound {
                if nc.ddt.bound_switches_off() {
                    acc.ddt_off = true;
                }
            } else if pb == me.phase {
                acc.delta += nc.ddt.pair(me.rho, rho_b, irho_b, dz, irr, drfr, mass);
            }
        }
        if shift_on && !acc.sh_cancel {
            if bound && bound_cancels {
                acc.sh_cancel = true;
            } else if !bound && pb != me.phase && pha.mass > phb.mass {
                // A lighter phase does not pull a heavier particle; as coded, the x
                // sum so far is dropped too.
                acc.sh[0] = 0.0;
            } else {
                shifting::add_pair(&mut acc.sh, mass, irho_b, fr, drfr);
            }
        }
        let dot = dx * dv[0] + dy * dv[1] + dz * dv[2];
        acc.visc = acc.visc.max(dot * irr);
        // No slip at a boundary neighbour: the wall mirrors the velocity.
        let dvv = if bound {
            [2.0 * me.v[0], 2.0 * me.v[1], 2.0 * me.v[2]]
        } else {
            dv
        };
        if SPH {
            velgrad::sph_grad_pair(&mut acc.grad, mass * irho_b, dvv, fr);
        } else {
            let d = velgrad::fda_strain(dvv, [dx, dy, dz], rr2);
            let eta = nc.eta(&d, &phb.hbp, &pha.hbp, true);
            acc.eta_max = acc.eta_max.max(eta);
            if CONSTEQ {
                let t = tau_dot(&d, fr);
                let c = 2.0 * eta * mass * irho_b;
                acc.ace[0] += c * t[0];
                acc.ace[1] += c * t[1];
                acc.ace[2] += c * t[2];
            } else {
                let vtemp = mass * 2.0 * eta * irr * irho_b * drfr;
                acc.ace[0] += vtemp * dvv[0];
                acc.ace[1] += vtemp * dvv[1];
                acc.ace[2] += vtemp * dvv[2];
            }
        }
    }
}

/// Pass 2's work on one pair.
struct Pass2Pair<'a, const D3: bool, const CONSTEQ: bool, K: Kernel> {
    k: &'a K,
    nc: &'a NnConsts,
    me: Me,
}

impl<const D3: bool, const CONSTEQ: bool, K: Kernel> Visit for Pass2Pair<'_, D3, CONSTEQ, K> {
    #[inline(always)]
    fn pair<const BOUND: bool>(
        &self,
        acc: &mut Acc,
        g: &Hot,
        j: usize,
        dx: f32,
        dy: f32,
        dz: f32,
        rr2: f32,
    ) {
        let (k, nc, me) = (self.k, self.nc, &self.me);
        let bound = BOUND;
        let mass = if bound {
            nc.mass_bound
        } else {
            nc.phases[g.phase[j] as usize].mass
        };
        let fac = k.fac(rr2);
        let fr = [fac * dx, fac * dy, fac * dz];
        let irho_b = g.irho[j];
        if CONSTEQ || nc.split {
            let tb = if bound { me.tau } else { g.tau[j] };
            let ts: Sym = std::array::from_fn(|c| me.tau[c] + tb[c]);
            let t = tau_dot(&ts, fr);
            let c = mass * irho_b;
            acc.ace[0] += c * t[0];
            acc.ace[1] += c * t[1];
            acc.ace[2] += c * t[2];
        }
        if !CONSTEQ {
            let dvv = if bound {
                [2.0 * me.v[0], 2.0 * me.v[1], 2.0 * me.v[2]]
            } else {
                [
                    me.v[0] - g.vx[j],
                    if D3 { me.v[1] - g.vy[j] } else { 0.0 },
                    me.v[2] - g.vz[j],
                ]
            };
            let eb = if bound { me.eta } else { g.eta[j] };
            // DualSPHysics sums η_a + η_b (twice the arithmetic mean). With the published
            // law the pair takes twice the harmonic mean 4η_aη_b/(η_a+η_b) instead: across a
            // yield surface η changes by orders of magnitude within a kernel, and the
            // shear stress, continuous there, sees the layers in series.
            let esum = if nc.published {
                4.0 * me.eta * eb / (me.eta + eb)
            } else {
                me.eta + eb
            };
            let vtemp = mass * esum / (rr2 + nc.eta2) * irho_b * (fac * rr2);
            acc.ace[0] += vtemp * dvv[0];
            acc.ace[1] += vtemp * dvv[1];
            acc.ace[2] += vtemp * dvv[2];
        }
    }
}
