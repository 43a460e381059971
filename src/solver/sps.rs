//! Laminar + SPS (sub-particle scale) turbulence viscosity, DualSPHysics' ViscoTreatment 2
//! (spec §3.2 "SPS turbulence", constants §1.1).
//!
//! R.A. Dalrymple, B.D. Rogers, "Numerical modeling of water waves with the SPH method",
//! Coastal Engineering 53 (2006) 141–147: a Smagorinsky eddy viscosity with Blin's isotropic
//! term, in the form DualSPHysics uses (JSphCpu::InteractionForcesFluid and ComputeSpsTau):
//!
//! 1. During the interaction each fluid particle accumulates G = −Σ_b (m_b/ρ_b)·v_ab ⊗ ∇W,
//!    stored symmetric: the diagonal is ∂u_i/∂x_i, the off-diagonals are the sums
//!    ∂u_i/∂x_j + ∂u_j/∂x_i (six numbers: xx, xy, xz, yy, yz, zz).
//! 2. After it, |S|² = Σ(off-diagonals)² + 2·Σ(diagonals)², ν_t = SpsSmag·|S|, and the stored
//!    τ/ρ² (called τ here) is, diagonal, (2ν_t·G_ii − ν_t·div u − SpsBlin·|S|²)/ρ_a and,
//!    off-diagonal, ν_t·G_ij/ρ_a (the 2/3 of the isotropic part is inside SpsSmag).
//! 3. The next interaction adds dv_a/dt += Σ_b m_b·(τ_a + τ_b)·∇W, τ_b only when b is fluid,
//!    on top of the laminar (Lo & Shao) term of [`super::viscosity::Laminar`].
//!
//! τ is therefore always one interaction old (zero at the start), as in DualSPHysics.

use super::viscosity::{Laminar, ViscoTerm};

/// Symmetric tensor: xx, xy, xz, yy, yz, zz.
pub type Sym = [f32; 6];
pub const XX: usize = 0;
pub const XY: usize = 1;
pub const XZ: usize = 2;
pub const YY: usize = 3;
pub const YZ: usize = 4;
pub const ZZ: usize = 5;

/// (SpsSmag, SpsBlin) of spec §1.1: dp_sps = dp/√3 in 3D, dp/√2 in 2D;
/// SpsSmag = (2/3)(0.12·dp_sps)², SpsBlin = (2/3)·0.0066·dp_sps².
pub fn constants(dp: f64, d3: bool) -> (f64, f64) {
    let dp_sps = if d3 { dp / 3f64.sqrt() } else { dp / 2f64.sqrt() };
    let smag = (2.0 / 3.0) * (0.12 * dp_sps).powi(2);
    let blin = (2.0 / 3.0) * 0.0066 * dp_sps * dp_sps;
    (smag, blin)
}

/// Laminar + SPS: the per-pair laminar term plus (via [`ViscoTerm::SPS`]) the per-pair SPS
/// terms of [`pair`] and the per-particle τ of [`tau`].
#[derive(Debug, Clone, Copy)]
pub struct LaminarSps {
    pub eta2: f32,
    pub smag: f32,
    pub blin: f32,
}

impl ViscoTerm for LaminarSps {
    const NAME: &'static str = "LaminarSPS";
    const SPS: bool = true;
    #[inline(always)]
    fn pair(&self, visco: f32, mass: f32, rho_a: f32, rho_b: f32, dot: f32, irr: f32, drfr: f32, fr: [f32; 3], dv: [f32; 3], ace: &mut [f32; 3]) {
        Laminar { eta2: self.eta2 }.pair(visco, mass, rho_a, rho_b, dot, irr, drfr, fr, dv, ace);
    }
}

/// SPS part of one pair: the stress acceleration m_b·(τ_a + τ_b)·∇W (`tau_b` = None for a
/// boundary neighbour) and the velocity-gradient sum G −= (m_b/ρ_b)·v_ab ⊗ ∇W.
/// `fr` = ∇W, `dv` = v_ab, `irho_b` = 1/ρ_b. In 2D (`D3` false) y is never touched.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn pair<const D3: bool>(mass: f32, irho_b: f32, fr: [f32; 3], dv: [f32; 3], tau_a: &Sym, tau_b: Option<&Sym>, grad: &mut Sym, ace: &mut [f32; 3]) {
    let mut t = *tau_a;
    if let Some(tb) = tau_b {
        for k in 0..6 {
            t[k] += tb[k];
        }
    }
    if D3 {
        ace[0] += mass * (t[XX] * fr[0] + t[XY] * fr[1] + t[XZ] * fr[2]);
        ace[1] += mass * (t[XY] * fr[0] + t[YY] * fr[1] + t[YZ] * fr[2]);
        ace[2] += mass * (t[XZ] * fr[0] + t[YZ] * fr[1] + t[ZZ] * fr[2]);
    } else {
        ace[0] += mass * (t[XX] * fr[0] + t[XZ] * fr[2]);
        ace[2] += mass * (t[XZ] * fr[0] + t[ZZ] * fr[2]);
    }
    let vol = -mass * irho_b;
    let (du, dw) = (dv[0] * vol, dv[2] * vol);
    grad[XX] += du * fr[0];
    grad[XZ] += du * fr[2] + dw * fr[0];
    grad[ZZ] += dw * fr[2];
    if D3 {
        let dvy = dv[1] * vol;
        grad[XY] += du * fr[1] + dvy * fr[0];
        grad[YY] += dvy * fr[1];
        grad[YZ] += dvy * fr[2] + dw * fr[1];
    }
}

/// τ (= τ/ρ², what the pair sum uses) of one particle from its gradient sum `g` and density.
#[inline]
pub fn tau(g: &Sym, rho: f32, smag: f32, blin: f32) -> Sym {
    let pow1 = g[XX] * g[XX] + g[YY] * g[YY] + g[ZZ] * g[ZZ];
    let s2 = g[XY] * g[XY] + g[XZ] * g[XZ] + g[YZ] * g[YZ] + pow1 + pow1;
    let nu_t = smag * s2.sqrt();
    let div_u = g[XX] + g[YY] + g[ZZ];
    let sum = -(nu_t * div_u + blin * s2);
    let two = nu_t + nu_t;
    let ir = 1.0 / rho;
    [
        ir * (two * g[XX] + sum),
        ir * (nu_t * g[XY]),
        ir * (nu_t * g[XZ]),
        ir * (two * g[YY] + sum),
        ir * (nu_t * g[YZ]),
        ir * (two * g[ZZ] + sum),
    ]
}

/// τ of every fluid particle from the gradient sums of the interaction just done.
pub fn compute_tau(grad: &[Sym], rho: &[f32], smag: f32, blin: f32, out: &mut Vec<Sym>) {
    use rayon::prelude::*;
    out.resize(grad.len(), [0.0; 6]);
    out.par_iter_mut().zip(grad.par_iter().zip(rho.par_iter())).for_each(|(o, (g, &r))| *o = tau(g, r, smag, blin));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_follow_spec() {
        let (s3, b3) = constants(0.01, true);
        let dp3 = 0.01 / 3f64.sqrt();
        assert!((s3 - 2.0 / 3.0 * (0.12 * dp3) * (0.12 * dp3)).abs() < 1e-18);
        assert!((b3 - 2.0 / 3.0 * 0.0066 * dp3 * dp3).abs() < 1e-18);
        let (s2, _) = constants(0.01, false);
        assert!((s2 - 2.0 / 3.0 * 0.0144 * 0.0001 / 2.0).abs() < 1e-15);
    }

    /// Simple shear u = γ̇·z: only ∂u/∂z = γ̇ is non-zero, so the stored off-diagonal
    /// G_xz = ∂u/∂z + ∂w/∂x = γ̇ and |S|² = G_xz² = γ̇², i.e. |S| = γ̇ (= sqrt(2·S_ij·S_ij) with
    /// S_xz = S_zx = γ̇/2). ν_t = SpsSmag·γ̇; τ_xz/ρ² = ν_t·γ̇/ρ > 0 (stress drags the slower
    /// layer along); the diagonal carries only −SpsBlin·γ̇²/ρ (div u = 0).
    #[test]
    fn tau_simple_shear() {
        let (smag, blin) = constants(0.01, true);
        let (smag, blin) = (smag as f32, blin as f32);
        let gd = 3.0f32;
        let rho = 1000.0f32;
        let g = [0.0, 0.0, gd, 0.0, 0.0, 0.0];
        let t = tau(&g, rho, smag, blin);
        let nu_t = smag * gd;
        assert!(((t[XZ] - nu_t * gd / rho) / t[XZ]).abs() < 1e-6, "τ_xz {}", t[XZ]);
        assert!(t[XZ] > 0.0);
        for k in [XX, YY, ZZ] {
            assert!(((t[k] + blin * gd * gd / rho) / t[k]).abs() < 1e-6);
        }
        assert_eq!(t[XY], 0.0);
        assert_eq!(t[YZ], 0.0);
        // Reversed shear: τ_xz changes sign, |S| does not.
        let t2 = tau(&[0.0, 0.0, -gd, 0.0, 0.0, 0.0], rho, smag, blin);
        assert!((t2[XZ] + t[XZ]).abs() < 1e-12 && t2[XX] == t[XX]);
    }

    /// The gradient sum over a lattice with u = γ̇·z recovers G_xz ≈ γ̇ (and nothing else).
    #[test]
    fn gradient_of_simple_shear_on_lattice() {
        use crate::solver::kernel::{Kernel, Wendland};
        let dp = 0.01f32;
        let h = 1.2 * (2.0f64).sqrt() * dp as f64;
        let k = Wendland::new(h, false);
        let m = 1000.0 * dp * dp;
        let rho = 1000.0f32;
        let gd = 2.0f32;
        let mut g = [0.0f32; 6];
        let mut ace = [0.0f32; 3];
        let zero = [0.0; 6];
        for i in -6i32..=6 {
            for j in -6i32..=6 {
                let (dx, dz) = (-(i as f32) * dp, -(j as f32) * dp); // r_a − r_b, a at the origin
                let rr2 = dx * dx + dz * dz;
                if rr2 < 1e-18 || rr2 > (4.0 * h * h) as f32 {
                    continue;
                }
                let fac = k.fac(rr2);
                let dv = [0.0 - gd * (j as f32 * dp), 0.0, 0.0];
                pair::<false>(m, 1.0 / rho, [fac * dx, 0.0, fac * dz], dv, &zero, Some(&zero), &mut g, &mut ace);
            }
        }
        assert!((g[XZ] - gd).abs() < 0.02 * gd, "G_xz {}", g[XZ]);
        assert!(g[XX].abs() < 1e-4 && g[ZZ].abs() < 1e-4 && g[XY] == 0.0 && g[YY] == 0.0 && g[YZ] == 0.0);
        assert_eq!(ace, [0.0; 3]);
    }

    /// The 2D still-water tank of compat-tests/tests/still_water.rs (CaseDambreakVal2D's
    /// parameters, 0.6 m × 0.3 m of water, dp = 0.01) with ViscoTreatment 2 (the case's Visco
    /// 0.02 read as ν): the SPS stresses must not stir it. Max fluid speed after 0.5 s below 2%
    /// of sqrt(gH). (With ν = 1e-6 the settling oscillation of the DBC tank is undamped and
    /// reaches ~0.085 m/s at 0.5 s, identically with plain laminar viscosity.)
    #[test]
    fn still_water_tank_2d_sps_stays_at_rest() {
        use crate::scene::{load_input, Overrides, Scene, Viscosity};
        use crate::solver::Solver;
        let (width, depth, dp) = (0.6, 0.3, 0.01);
        let src = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
        let text = std::fs::read_to_string(&src).expect("dam-break case");
        let text = text
            .replace("<definition dp=\"0.01\"", &format!("<definition dp=\"{dp}\""))
            .replace("<size x=\"1\" y=\"2\" z=\"2\" />", &format!("<size x=\"{width}\" y=\"2\" z=\"{depth}\" />"))
            .replace("<size x=\"4\" y=\"2\" z=\"3\" />", &format!("<size x=\"{width}\" y=\"2\" z=\"{}\" />", depth + 0.2))
            .replace("key=\"ViscoTreatment\" value=\"1\"", "key=\"ViscoTreatment\" value=\"2\"");
        assert!(text.contains("key=\"ViscoTreatment\" value=\"2\""));
        let dir = std::env::temp_dir().join(format!("rsph-sps-tank-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let def = dir.join("TankSps_Def.xml");
        std::fs::write(&def, text).unwrap();
        let input = load_input(&def).expect("tank case loads");
        let scene = Scene::new(&input.case, &input.constants, &input.particles, &Overrides::default()).expect("scene accepts ViscoTreatment 2");
        assert!(matches!(scene.visco, Viscosity::LaminarSps { .. }), "{:?}", scene.visco);
        let g = -scene.gravity[2];
        let mut s = Solver::new(scene, input.particles.clone()).expect("solver");
        let nf = s.fluid.len();
        assert_eq!(s.fluid.tau.len(), nf);
        while s.time < 0.5 {
            s.step().expect("step");
        }
        assert_eq!(s.fluid.len(), nf, "fluid particles were excluded");
        assert!(s.fluid.tau.iter().flatten().all(|v| v.is_finite()));
        assert!(s.fluid.tau.iter().flatten().any(|&v| v != 0.0), "τ was never computed");
        let vmax = s.fluid.vel.iter().map(|v| ((v[0] * v[0] + v[2] * v[2]) as f64).sqrt()).fold(0.0, f64::max);
        let lim = 0.02 * (g * depth).sqrt();
        println!("SPS tank: {} steps to t={:.3}, max speed {vmax:.4} m/s (limit {lim:.4})", s.nstep, s.time);
        assert!(vmax < lim, "max speed {vmax} ≥ {lim}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
