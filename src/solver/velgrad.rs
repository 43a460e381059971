//! Velocity gradients and strain-rate magnitudes of the non-Newtonian solver (spec §2.3), as
//! DualSPHysics 5.0-NNewtonian computes them (`JSphCpu_Tensors.cpp`).
//!
//! - FDA (VelocityGradientType 1): each pair gives its own estimate ∂v_i/∂x_j ≈ (v_ab)_i
//!   (r_ab)_j / r², after H. Fan, Z. Tang, "A new SPH formulation for non-Newtonian flows"
//!   (Fan et al. 2010); the magnitude |D| is |II_D| (s⁻², a quirk of the code kept for
//!   compatibility).
//! - SPH (VelocityGradientType 2): ∇v_a = −Σ_b (m_b/ρ_b) v_ab ⊗ ∇W_ab, stored symmetric
//!   (off-diagonal entries ∂u/∂y + ∂v/∂x); |D| = sqrt(II_D) = sqrt(½ D:D) = γ̇/2.
//!
//! D is deviatoric with the 3D trace (D_ii = G_ii − tr G/3 on all three diagonal entries, in
//! 2D too), and II_D = −(D_xxD_yy + D_yyD_zz + D_xxD_zz) + D_xy² + D_yz² + D_xz².

use super::sps::Sym;

/// Strain rate D (xx, xy, xz, yy, yz, zz) of the FDA estimate for one pair: dv = v_ab (2v_a
/// for a boundary neighbour), dr = r_ab, rr2 = r².
#[inline(always)]
pub fn fda_strain(dv: [f32; 3], dr: [f32; 3], rr2: f32) -> Sym {
    let i = 1.0 / rr2;
    let g = |a: usize, b: usize| dv[a] * dr[b] * i;
    let div = (g(0, 0) + g(1, 1) + g(2, 2)) * (1.0 / 3.0);
    [g(0, 0) - div, 0.5 * (g(0, 1) + g(1, 0)), 0.5 * (g(0, 2) + g(2, 0)), g(1, 1) - div, 0.5 * (g(1, 2) + g(2, 1)), g(2, 2) - div]
}

/// The second invariant as the code computes it (≥ 0 for a deviatoric D, up to rounding).
#[inline(always)]
pub fn second_invariant(d: &Sym) -> f32 {
    -(d[0] * d[3] + d[3] * d[5] + d[0] * d[5]) + d[1] * d[1] + d[4] * d[4] + d[2] * d[2]
}

/// D:D.
#[inline(always)]
pub fn ddot(d: &Sym) -> f32 {
    d[0] * d[0] + d[3] * d[3] + d[5] * d[5] + 2.0 * (d[1] * d[1] + d[2] * d[2] + d[4] * d[4])
}

/// The shear rate γ̇ = sqrt(2 D:D) of the published law.
#[inline(always)]
pub fn shear_rate(d: &Sym) -> f32 {
    (2.0 * ddot(d)).sqrt()
}

/// Adds neighbour b's term to the SPH gradient sum: vol = m_b/ρ_b, dv = v_ab, fr = ∇W_ab.
#[inline(always)]
pub fn sph_grad_pair(g: &mut Sym, vol: f32, dv: [f32; 3], fr: [f32; 3]) {
    let v = -vol;
    let (a, b, c) = (dv[0] * v, dv[1] * v, dv[2] * v);
    g[0] += a * fr[0];
    g[1] += a * fr[1] + b * fr[0];
    g[2] += a * fr[2] + c * fr[0];
    g[3] += b * fr[1];
    g[4] += b * fr[2] + c * fr[1];
    g[5] += c * fr[2];
}

/// Strain rate D from an SPH gradient sum (symmetric storage).
#[inline(always)]
pub fn sph_strain(g: &Sym) -> Sym {
    let div = (g[0] + g[3] + g[5]) * (1.0 / 3.0);
    [g[0] - div, 0.5 * g[1], 0.5 * g[2], g[3] - div, 0.5 * g[4], g[5] - div]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Simple shear u = γ̇·z: D_xz = γ̇/2, so D:D = γ̇²/2, sqrt(2 D:D) = γ̇ and the code's
    /// sqrt(II_D) = γ̇/2 (spec §2.3).
    #[test]
    fn simple_shear_magnitudes() {
        let gd = 3.0f32;
        // One pair along z: v_ab = γ̇·dz x̂, r_ab = dz ẑ.
        let dz = 0.01f32;
        let d = fda_strain([gd * dz, 0.0, 0.0], [0.0, 0.0, dz], dz * dz);
        assert!((d[2] - gd / 2.0).abs() < 1e-6 && d[0] == 0.0 && d[5] == 0.0);
        assert!((shear_rate(&d) - gd).abs() < 1e-5);
        assert!((second_invariant(&d).sqrt() - gd / 2.0).abs() < 1e-5);
        // The SPH form with the exact gradient G_xz + G_zx = γ̇.
        let d2 = sph_strain(&[0.0, 0.0, gd, 0.0, 0.0, 0.0]);
        assert!(d.iter().zip(&d2).all(|(a, b)| (a - b).abs() < 1e-6), "{d:?} vs {d2:?}");
    }

    /// An SPH gradient sum over a lattice reproduces a linear field's gradient.
    #[test]
    fn sph_gradient_of_linear_field_on_a_lattice() {
        use crate::solver::kernel::{Kernel, Wendland};
        let dp = 0.01f32;
        let h = 1.2 * (2.0f32).sqrt() * dp;
        let k = Wendland::new(h as f64, false);
        let (gx, gz) = (0.7f32, -1.3f32); // u = gx·x + gz·z, w = 0
        let mut g = [0.0; 6];
        for i in -6i32..=6 {
            for j in -6i32..=6 {
                let (x, z) = (i as f32 * dp, j as f32 * dp);
                let rr2 = x * x + z * z;
                if rr2 < 1e-12 || rr2 > 4.0 * h * h {
                    continue;
                }
                let fac = k.fac(rr2);
                // r_ab = a − b = −(x, z); v_ab = −u(b).
                let dr = [-x, 0.0, -z];
                let dv = [-(gx * x + gz * z), 0.0, 0.0];
                sph_grad_pair(&mut g, dp * dp, dv, [fac * dr[0], 0.0, fac * dr[2]]);
            }
        }
        println!("SPH gradient: du/dx {:.4} (exact {gx}), du/dz + dw/dx {:.4} (exact {gz})", g[0], g[2]);
        assert!((g[0] - gx).abs() < 0.02 * gx.abs() && (g[2] - gz).abs() < 0.02 * gz.abs());
    }
}
