//! Modified dynamic boundary conditions, the original mode (mDBC, `Boundary=2`, `SlipMode=1`,
//! DualSPHysics v5.4's "DBC vel=0"): each wall particle with a normal gets its density from
//! the fluid at its ghost node, the point mirrored through the wall's surface (the particle's
//! position plus its normal, which runs to the ghost node: twice the distance to the surface).
//! There the density and its gradient are interpolated with the first-order corrected SPH sum
//! (the 3×3 moment matrix in 2D, 4×4 in 3D) and extrapolated back to the particle; where the
//! matrix is nearly singular (|det| < 10⁻³) the Shepard-normalised density is used, and with no
//! fluid at all the reference density. The wall velocity stays the imposed one and, between
//! corrections, the density still follows the DBC continuity equation (`dbc.rs`).
//!
//! A. English, J.M. Domínguez, R. Vacondio, A.J.C. Crespo, P.K. Stansby, S.J. Lind, L. Chiapponi,
//! M. Gómez-Gesteira, "Modified dynamic boundary conditions (mDBC) for general-purpose smoothed
//! particle hydrodynamics (SPH): application to tank sloshing, dam break and fish pass
//! problems", Computational Particle Mechanics 9 (2022) 1–15.
//!
//! The no-slip and free-slip modes (`SlipMode` 2 and 3, v5.4's "mDBC2", [`correct_slip`])
//! take the ghost node's first-order density only (no gradient extrapolation: the wall
//! particle's pressure is the ghost's plus the hydrostatic step ρ0 (g − a_wall)·n̂ across the
//! distance to it, "pressure cloning"), fall back to the Shepard density where the matrix is
//! singular, ill-conditioned (scaled ∞-norm condition number above 50) or the kernel sum is
//! below 0.1, give the wall particle the Shepard velocity of the ghost node mirrored through
//! the wall's velocity (no-slip) or as it is (free-slip), and switch a wall particle off (mass
//! 0 in the fluid's sums, ρ0) where its ghost node is not submerged (−Σ V r·∇W ≤ 0). The fluid
//! then sees those walls with their imposed velocity in the continuity equation and with the
//! tangential part of their new velocity in the viscous terms (`forces.rs`), and the walls'
//! density is held, not integrated, between corrections.
//!
//! The correction runs where DualSPHysics runs it: before the interaction of every Verlet step
//! and of every Symplectic predictor, and in the slip modes also of the corrector
//! (`JSphCpuSingle::MdbcBoundCorrection`, MdbcCorrector).
//! Distances are taken in f64 and rounded to f32, the density sums are f32 and the matrix is
//! summed, inverted and applied in f64, as there.

use rayon::prelude::*;

use super::cells::Grid;
use super::eos::Tait;
use super::kernel::Kernel;
use super::multiphase::PhaseHot;
use super::Group;

/// What the ghost node is interpolated from.
#[derive(Clone, Copy)]
pub enum Source<'a> {
    /// One fluid (DualSPHysics): its density, every particle of mass `mass`.
    Single { mass: f32 },
    /// rsph's extension to `<nnphases>`: the pressure, which is continuous across the phases'
    /// interfaces where the density jumps (a slide 2.6 times as dense as the water), each
    /// particle with its phase's mass (`phases[phase[j]]`, `press` its EOS pressure); the
    /// wall particle's density is then the one its own EOS (`wall`) gives that pressure.
    Phases { phases: &'a [PhaseHot], phase: &'a [u8], press: &'a [f32], wall: Tait },
}

impl Source<'_> {
    /// (V_j φ_j, V_j, m_j) of fluid particle j of density `rho_j`.
    #[inline(always)]
    fn terms(&self, j: usize, rho_j: f32) -> (f32, f32, f32) {
        match *self {
            Source::Single { mass } => (mass, mass / rho_j, mass),
            Source::Phases { phases, phase, press, .. } => {
                let m = phases[phase[j] as usize].mass;
                let vol = m / rho_j;
                (vol * press[j], vol, m)
            }
        }
    }
}

/// |det A| below which the first-order correction is not trusted.
const DET_LIMIT: f64 = 1e-3;

/// Visits the fluid particles of `fl` within the support (`ks2` its square) of the ghost node
/// of a wall particle at `p` with normal `n`: `f(j, ghost − r_j, r²)`. Distances in f64,
/// rounded to f32, as DualSPHysics takes them.
#[inline(always)]
fn around_ghost<const D3: bool>(grid: &Grid, ks2: f32, fl: &Group, p: [f64; 3], n: [f32; 3], mut f: impl FnMut(usize, [f32; 3], f32)) {
    let o = grid.origin;
    let g = [p[0] + n[0] as f64, p[1] + n[1] as f64, p[2] + n[2] as f64];
    let at = [(g[0] - o[0]) as f32, (g[1] - o[1]) as f32, (g[2] - o[2]) as f32];
    for (lo, hi) in grid.spans(at, ks2.sqrt()).ranges(&fl.begin) {
        for j in lo..hi {
            let q = fl.pos[j];
            let d = [(g[0] - q[0]) as f32, if D3 { (g[1] - q[1]) as f32 } else { 0.0 }, (g[2] - q[2]) as f32];
            let rr2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            if rr2 <= ks2 {
                f(j, d, rr2);
            }
        }
    }
}

/// Sets the density of every wall particle of `bd` that has a normal (`bd.nor`, non-zero) from
/// the fluid `fl` around its ghost node (its density, or with phases its pressure: `src`).
/// `ks2` is the squared support, `rho0` the density given where no fluid is near.
pub fn correct<const D3: bool, K: Kernel>(kernel: &K, ks2: f32, src: Source, rho0: f32, grid: &Grid, fl: &Group, bd: &mut Group) {
    let Group { pos, nor, rho, .. } = bd;
    rho.par_iter_mut().zip(pos.par_iter()).zip(nor.par_iter()).with_min_len(256).for_each(|((r, p), n)| {
        if *n == [0.0; 3] {
            return;
        }
        let mut m = Moments::<D3>::default();
        around_ghost::<D3>(grid, ks2, fl, *p, *n, |j, d, rr2| {
            let (q, vol, _) = src.terms(j, fl.rho[j]);
            m.add_field(kernel.w(rr2.sqrt()), kernel.fac(rr2), d, q, vol, 1.0);
        });
        let got = m.extrapolate([-n[0], -n[1], -n[2]]);
        *r = match src {
            Source::Single { .. } => got.unwrap_or(rho0),
            Source::Phases { wall, .. } => wall.density(got.unwrap_or(0.0)),
        };
    });
}

/// What the slip modes leave on a wall particle ([`correct_slip`]).
pub const MODE_DBC: u8 = 0;
/// Corrected: density and velocity from its ghost node.
pub const MODE_SLIP: u8 = 1;
/// Its ghost node is dry: mass 0 for the fluid, density ρ0.
pub const MODE_OFF: u8 = 2;

/// The constants of [`correct_slip`].
#[derive(Debug, Clone, Copy)]
pub struct SlipConsts {
    pub mass_bound: f32,
    pub rho0: f32,
    /// cs0², in f64 as DualSPHysics keeps Cs0.
    pub cs02: f64,
    /// f32(dp²), the scale of the condition number.
    pub dp2: f32,
    pub gravity: [f32; 3],
    pub no_slip: bool,
}

/// The slip modes' correction of every wall particle of `bd` with a normal: its density,
/// its mode (`bd.mode`) and, in its hot copy, the mass the fluid sums it with and the
/// tangential velocity of its viscous terms. `bd.vel` stays the imposed velocity; `bd.mace`
/// (empty: fixed walls) is the walls' acceleration.
/// (JSphCpu::InteractionMdbc2CorrectionT2 of DualSPHysics v5.4.)
pub fn correct_slip<const D3: bool, K: Kernel>(kernel: &K, ks2: f32, c: &SlipConsts, src: Source, grid: &Grid, fl: &Group, bd: &mut Group) {
    let n = bd.len();
    bd.mode.resize(n, MODE_DBC);
    let h = &mut bd.hot;
    for v in [&mut h.wmass, &mut h.tvx, &mut h.tvy, &mut h.tvz] {
        v.resize(n, 0.0);
    }
    let Group { pos, nor, rho, vel, mode, hot, mace, .. } = bd;
    let mace = &mace[..];
    let wall = hot.wmass.par_iter_mut().zip(hot.tvx.par_iter_mut()).zip(hot.tvy.par_iter_mut()).zip(hot.tvz.par_iter_mut());
    rho.par_iter_mut().zip(mode.par_iter_mut()).zip(wall).enumerate().with_min_len(256).for_each(|(i, ((r, md), (((wm, tx), ty), tz)))| {
        let (p, nv, vw) = (pos[i], nor[i], vel[i]);
        let mut set = |mass: f32, t: [f32; 3]| {
            *wm = mass;
            (*tx, *ty, *tz) = (t[0], t[1], t[2]);
        };
        if nv == [0.0; 3] {
            *md = MODE_DBC;
            set(c.mass_bound, vw);
            return;
        }
        let mut s = SlipSums::<D3>::default();
        around_ghost::<D3>(grid, ks2, fl, p, nv, |j, d, rr2| {
            let (q, vol, m) = src.terms(j, fl.rho[j]);
            s.add(kernel.w(rr2.sqrt()), kernel.fac(rr2), d, q, vol, m, fl.vel[j]);
        });
        let unit = {
            let l = (nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]).sqrt();
            [nv[0] / l, nv[1] / l, nv[2] / l]
        };
        let tangent = |v: [f32; 3]| {
            let dn = v[0] * unit[0] + v[1] * unit[1] + v[2] * unit[2];
            [v[0] - dn * unit[0], v[1] - dn * unit[1], v[2] - dn * unit[2]]
        };
        if s.submerged <= 0.0 {
            *md = MODE_OFF;
            *r = c.rho0;
            set(0.0, tangent(vw));
            return;
        }
        *md = MODE_SLIP;
        let a11 = s.a.a[0][0];
        // Pressure cloning (Mdbc2PressClone): the ghost's pressure plus the hydrostatic step
        // ρ (g − a)·n̂ to the particle along the unit normal, a the wall's acceleration.
        let normpos = -(nv[0] * unit[0] + nv[1] * unit[1] + nv[2] * unit[2]);
        let a = mace.get(i).copied().unwrap_or([0.0; 3]);
        let force = [c.gravity[0] - a[0], c.gravity[1] - a[1], c.gravity[2] - a[2]];
        let gn = force[0] * unit[0] + force[1] * unit[1] + force[2] * unit[2];
        *r = match src {
            Source::Single { .. } => {
                let rho_ghost = s.ghost_value(c.rho0, c.dp2);
                let p_ghost = (c.cs02 * (rho_ghost - c.rho0) as f64) as f32;
                let press = p_ghost + c.rho0 * gn * normpos;
                c.rho0 + (press as f64 / c.cs02) as f32
            }
            Source::Phases { wall, .. } => {
                // The local density of the hydrostatic step is the fluid's there (Shepard).
                let rho_local = (s.mw as f64 / a11) as f32;
                wall.density(s.ghost_value(0.0, c.dp2) + rho_local * gn * normpos)
            }
        };
        let vg = [(s.vel[0] / a11) as f32, if D3 { (s.vel[1] / a11) as f32 } else { 0.0 }, (s.vel[2] / a11) as f32];
        let v2 = if c.no_slip { [2.0 * vw[0] - vg[0], 2.0 * vw[1] - vg[1], 2.0 * vw[2] - vg[2]] } else { vg };
        set(c.mass_bound, tangent(v2));
    });
}

/// The slip modes' sums at one ghost node: the moments (with the offsets' sign of
/// DualSPHysics' mDBC2 matrix, r_b − r_ghost), Σ V W, the Shepard velocity sum and the
/// submersion test −Σ V r·∇W.
#[derive(Default)]
struct SlipSums<const D3: bool> {
    a: Moments<D3>,
    sumwab: f32,
    submerged: f32,
    vel: [f64; 3],
    /// Σ m W (the Shepard density's numerator; the field's sum when that is the density).
    mw: f32,
}

impl<const D3: bool> SlipSums<D3> {
    /// Fluid particle j's terms: `q` = V_j φ_j, `vol` = V_j, `mass` = m_j, `v` its velocity.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn add(&mut self, w: f32, fac: f32, d: [f32; 3], q: f32, vol: f32, mass: f32, v: [f32; 3]) {
        self.mw += mass * w;
        let f = [fac * d[0], fac * d[1], fac * d[2]];
        self.submerged -= vol * (d[0] * f[0] + d[1] * f[1] + d[2] * f[2]);
        let vwab = w * vol;
        self.sumwab += vwab;
        for k in 0..3 {
            self.vel[k] += (vwab * v[k]) as f64;
        }
        self.a.add_field(w, fac, d, q, vol, -1.0);
    }

    /// The field at the ghost node, first order (no gradient term), or its Shepard value where
    /// the matrix is singular or ill-conditioned (scaled ∞-norm condition number above 50), or,
    /// no lower than `floor`, where the kernel sum is below 0.1.
    fn ghost_value(&self, floor: f32, dp2: f32) -> f32 {
        let shepard = (self.a.rho as f64 / self.a.a[0][0]) as f32;
        if self.sumwab < 0.1 {
            return shepard.max(floor);
        }
        let n = Moments::<D3>::N;
        let det = determinant(&self.a.a, n);
        if det.abs() < DET_LIMIT {
            return shepard;
        }
        let inv = inverse(&self.a.a, n, det);
        if dp2 * inf_norm(&self.a.a, n) * inf_norm(&inv, n) > 50.0 {
            return shepard;
        }
        let (f, gr) = (self.a.rho as f64, self.a.grad.map(|g| g as f64));
        (if D3 { inv[0][0] * f + inv[0][1] * gr[0] + inv[0][2] * gr[1] + inv[0][3] * gr[2] } else { inv[0][0] * f + inv[0][1] * gr[0] + inv[0][2] * gr[2] }) as f32
    }
}

/// Row-sum (∞) norm of the leading n×n block, each row summed in f64 and rounded to f32.
fn inf_norm(a: &[[f64; 4]; 4], n: usize) -> f32 {
    (0..n).map(|i| (0..n).map(|j| a[i][j].abs()).sum::<f64>() as f32).fold(0.0f32, f32::max)
}

/// The sums at one ghost node: ρ = Σ m W, ∇ρ = Σ m ∇W and the moment matrix of the
/// volume-weighted kernel and its gradient against the offsets (x, z in 2D; x, y, z in 3D).
#[derive(Default)]
struct Moments<const D3: bool> {
    rho: f32,
    grad: [f32; 3],
    a: [[f64; 4]; 4],
}

impl<const D3: bool> Moments<D3> {
    /// The sums of a field φ: `q` = V_j φ_j (the mass, for the density), `vol` = V_j; the
    /// offset columns of the matrix taken with `sign` (−1: the slip modes', r_j − r_ghost).
    #[inline(always)]
    fn add_field(&mut self, w: f32, fac: f32, d: [f32; 3], q: f32, vol: f32, sign: f64) {
        let f = [fac * d[0], fac * d[1], fac * d[2]];
        self.rho += q * w;
        for k in 0..3 {
            self.grad[k] += q * f[k];
        }
        // Rows: W, then each gradient component; columns: 1, then each offset component.
        let rows = if D3 { [w * vol, f[0] * vol, f[1] * vol, f[2] * vol] } else { [w * vol, f[0] * vol, f[2] * vol, 0.0] };
        let cols = if D3 { [1.0, d[0], d[1], d[2]] } else { [1.0, d[0], d[2], 0.0] };
        let n = Self::N;
        for (i, &rv) in rows.iter().enumerate().take(n) {
            for (jc, &cv) in cols.iter().enumerate().take(n) {
                // Σ dr·vW is summed as the f32 product, as DualSPHysics does.
                self.a[i][jc] += if jc == 0 { rv as f64 } else { sign * (cv * rv) as f64 };
            }
        }
    }

    const N: usize = if D3 { 4 } else { 3 };

    /// The density at the wall particle, `back` being the vector from the ghost node to it;
    /// `None` when no fluid was near.
    fn extrapolate(&self, back: [f32; 3]) -> Option<f32> {
        let n = Self::N;
        let det = determinant(&self.a, n);
        if det.abs() >= DET_LIMIT {
            let inv = inverse(&self.a, n, det);
            let rhs: [f64; 4] = if D3 {
                [self.rho as f64, self.grad[0] as f64, self.grad[1] as f64, self.grad[2] as f64]
            } else {
                [self.rho as f64, self.grad[0] as f64, self.grad[2] as f64, 0.0]
            };
            let row = |i: usize| -> f64 { (0..n).map(|k| inv[i][k] * rhs[k]).sum() };
            let rho_ghost = row(0) as f32;
            let back = if D3 { [back[0], back[1], back[2]] } else { [back[0], back[2], 0.0] };
            let mut r = rho_ghost;
            for k in 0..n - 1 {
                r += -(row(k + 1) as f32) * back[k];
            }
            Some(r)
        } else if self.a[0][0] > 0.0 {
            Some((self.rho as f64 / self.a[0][0]) as f32)
        } else {
            None
        }
    }
}

/// Determinant of the leading n×n block (n = 3 or 4), by cofactors along the first row.
fn determinant(a: &[[f64; 4]; 4], n: usize) -> f64 {
    if n == 3 {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    } else {
        (0..4).map(|j| a[0][j] * cofactor(a, 0, j)).sum()
    }
}

/// Cofactor (i, j) of a 4×4 matrix.
fn cofactor(a: &[[f64; 4]; 4], i: usize, j: usize) -> f64 {
    let mut m = [[0.0; 4]; 4];
    let (mut r, mut rr) = (0, 0);
    while r < 4 {
        if r != i {
            let (mut c, mut cc) = (0, 0);
            while c < 4 {
                if c != j {
                    m[rr][cc] = a[r][c];
                    cc += 1;
                }
                c += 1;
            }
            rr += 1;
        }
        r += 1;
    }
    let s = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
    s * determinant(&m, 3)
}

/// Inverse of the leading n×n block by the adjugate.
fn inverse(a: &[[f64; 4]; 4], n: usize, det: f64) -> [[f64; 4]; 4] {
    let mut inv = [[0.0; 4]; 4];
    if n == 3 {
        let c = |i: usize, j: usize| -> f64 {
            let (r0, r1) = ([1, 0, 0][i], [2, 2, 1][i]);
            let (c0, c1) = ([1, 0, 0][j], [2, 2, 1][j]);
            let s = if (i + j) % 2 == 0 { 1.0 } else { -1.0 };
            s * (a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0])
        };
        for i in 0..3 {
            for j in 0..3 {
                inv[i][j] = c(j, i) / det;
            }
        }
    } else {
        for i in 0..4 {
            for j in 0..4 {
                inv[i][j] = cofactor(a, j, i) / det;
            }
        }
    }
    inv
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_times_matrix_is_identity() {
        let a = [[4.0, 1.0, 0.5, 0.2], [1.0, 3.0, 0.3, 0.1], [0.5, 0.3, 2.0, 0.7], [0.2, 0.1, 0.7, 5.0]];
        for n in [3, 4] {
            let det = determinant(&a, n);
            let inv = inverse(&a, n, det);
            for i in 0..n {
                for j in 0..n {
                    let p: f64 = (0..n).map(|k| a[i][k] * inv[k][j]).sum();
                    assert!((p - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12, "n={n} ({i},{j}) {p}");
                }
            }
        }
        assert!((determinant(&a, 3) - (4.0 * (6.0 - 0.09) - 1.0 * (2.0 - 0.15) + 0.5 * (0.3 - 1.5))).abs() < 1e-12);
    }

    /// A linear density field ρ = 1000 + 50 z sampled on a lattice is extrapolated exactly by
    /// the first-order correction, wherever the ghost node sits inside the fluid; the
    /// zeroth-order fallback is biased (this is what the correction is for).
    #[test]
    fn linear_density_is_extrapolated_exactly() {
        use super::super::kernel::Wendland;
        let (dp, h) = (0.01f64, 0.01f64 * 1.2 * 2f64.sqrt());
        let k = Wendland::new(h, false);
        let ks2 = ((2.0 * h) as f32).powi(2);
        let rho_at = |z: f64| 1000.0 + 50.0 * z;
        let ghost = [0.0f64, 0.0, 0.0];
        // Fluid above z = -dp/2 (the wall surface at the ghost's mirror point is lower), the
        // particle masses set so each carries the local density at volume dp².
        let mut m = Moments::<false>::default();
        let mut shepard = (0.0f64, 0.0f64);
        for ix in -6..=6 {
            for iz in -6..=6 {
                let q = [ix as f64 * dp, 0.0, iz as f64 * dp];
                if q[2] < -0.5 * dp {
                    continue;
                }
                let d = [(ghost[0] - q[0]) as f32, 0.0, (ghost[2] - q[2]) as f32];
                let rr2 = d[0] * d[0] + d[2] * d[2];
                if rr2 <= ks2 {
                    let rj = rho_at(q[2]) as f32;
                    let mass = (rj as f64 * dp * dp) as f32;
                    // One mass per particle here: add_field() takes it per call.
                    m.add_field(k.w(rr2.sqrt()), k.fac(rr2), d, mass, mass / rj, 1.0);
                    shepard.0 += (mass * k.w(rr2.sqrt())) as f64;
                    shepard.1 += (k.w(rr2.sqrt()) * mass / rj) as f64;
                }
            }
        }
        // Back to a wall particle 1.5 dp below the ghost node.
        let back = [0.0f32, 0.0, -(1.5 * dp) as f32];
        let got = m.extrapolate(back).unwrap() as f64;
        let want = rho_at(-1.5 * dp);
        let zeroth = shepard.0 / shepard.1;
        println!("extrapolated {got:.4}, exact {want:.4}, Shepard at the ghost {zeroth:.4}");
        assert!((got - want).abs() < 2e-3, "first-order extrapolation {got} against {want}");
        assert!((zeroth - want).abs() > 0.5, "the Shepard value would not need the correction");
        assert_eq!(Moments::<false>::default().extrapolate(back), None);
    }
}
