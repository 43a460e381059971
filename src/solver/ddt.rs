//! Density diffusion terms added to dρ_a/dt (spec §3.5). DDTkh = 2h·δ, c = cs0.
//!
//! - 1, Molteni & Colagrossi: D. Molteni, A. Colagrossi, "A simple procedure to improve the
//!   pressure evaluation in hydrodynamic context using the SPH", Comput. Phys. Commun. 180
//!   (2009) 861–872.
//! - 2/3, Fourtakas et al.: G. Fourtakas, J.M. Dominguez, R. Vacondio, B.D. Rogers, "Local
//!   uniform stencil (LUST) boundary condition for arbitrary 3-D boundaries in parallel
//!   smoothed particle hydrodynamics (SPH) models", Comput. Fluids 190 (2019) 346–361. The
//!   hydrostatic density difference is removed before diffusing.
//!
//! With DBC, types 1 and 2 switch DDT off for a fluid particle with any boundary neighbour
//! inside the kernel support (the wall's density is not a fluid density, diffusing towards it
//! would drain the near-wall fluid); type 3 just skips the boundary neighbours.

pub trait DdtTerm: Copy + Send + Sync + 'static {
    const ACTIVE: bool;
    /// A boundary neighbour cancels DDT for the particle (types 1 and 2).
    const BOUND_SWITCHES_OFF: bool;
    /// A floating neighbour cancels DDT for the particle (Molteni's, with floating particles
    /// of at most 1.2 MassFluid, as DualSPHysics' DELTA_HEAVYFLOATING has it; Fourtakas' skips
    /// floating neighbours instead).
    const FLOAT_SWITCHES_OFF: bool;
    /// A boundary neighbour adds its own term (Molteni's with mDBC walls, whose density is
    /// the fluid's at the ghost node: DualSPHysics switches it off only for `BC_DBC`).
    const BOUND_ADDS: bool = false;
    /// Contribution of fluid neighbour b to dρ_a/dt. `drz` = z_a − z_b, `irr` = 1/(r²+η²),
    /// `dot3` = r_ab·∇W, `irho_b` = 1/ρ_b.
    fn pair(&self, rho_a: f32, rho_b: f32, irho_b: f32, drz: f32, irr: f32, dot3: f32, mass: f32) -> f32;
}

#[derive(Debug, Clone, Copy)]
pub struct NoDdt;

impl DdtTerm for NoDdt {
    const ACTIVE: bool = false;
    const BOUND_SWITCHES_OFF: bool = false;
    const FLOAT_SWITCHES_OFF: bool = false;
    #[inline(always)]
    fn pair(&self, _: f32, _: f32, _: f32, _: f32, _: f32, _: f32, _: f32) -> f32 {
        0.0
    }
}

#[derive(Debug, Clone, Copy)]
pub struct Molteni {
    /// DDTkh·cs0
    pub khc: f32,
    pub eta2: f32,
}

impl DdtTerm for Molteni {
    const ACTIVE: bool = true;
    const BOUND_SWITCHES_OFF: bool = true;
    const FLOAT_SWITCHES_OFF: bool = true;
    #[inline(always)]
    fn pair(&self, rho_a: f32, _rho_b: f32, irho_b: f32, _drz: f32, irr: f32, dot3: f32, mass: f32) -> f32 {
        let visc_densi = self.khc * (rho_a * irho_b - 1.0) * irr;
        visc_densi * dot3 * mass
    }
}

/// Molteni's term next to mDBC walls: the walls take part with their ghost-node density and
/// MassBound instead of switching the term off (JSphCpu::InteractionForcesFluid, `deltap1`
/// only cancelled for `TBoundary==BC_DBC`).
#[derive(Debug, Clone, Copy)]
pub struct MolteniMdbc(pub Molteni);

impl DdtTerm for MolteniMdbc {
    const ACTIVE: bool = true;
    const BOUND_SWITCHES_OFF: bool = false;
    const FLOAT_SWITCHES_OFF: bool = true;
    const BOUND_ADDS: bool = true;
    #[inline(always)]
    fn pair(&self, rho_a: f32, rho_b: f32, irho_b: f32, drz: f32, irr: f32, dot3: f32, mass: f32) -> f32 {
        self.0.pair(rho_a, rho_b, irho_b, drz, irr, dot3, mass)
    }
}

/// Fourtakas et al. 2019; `FULL` = type 3 (boundary neighbours do not switch it off).
#[derive(Debug, Clone, Copy)]
pub struct Fourtakas<const FULL: bool> {
    pub khc: f32,
    pub eta2: f32,
    /// ρ0·|g_z|/B
    pub gz: f32,
    pub rho0: f32,
    pub inv_gamma: f32,
}

impl<const FULL: bool> Fourtakas<FULL> {
    /// ρ^H_ab = ρ0·(1 + gz·Δz)^(1/γ) − ρ0, by its binomial series to the x⁴ term
    /// (x = gz·Δz). |x| ≤ 2h·γ·|g|/cs0² is tiny in any weakly compressible case (about 0.14·h/H
    /// with DualSPHysics' coefsound 10 and depth H); the scene refuses |x| ≥ 0.05; there the
    /// truncation error (the x⁵ term) is below 1e-8·ρ0. A series, not powf, so the pair loop
    /// vectorises (no branch, no libm call).
    #[inline(always)]
    pub fn rho_h(&self, drz: f32) -> f32 {
        let x = self.gz * drz;
        let a = self.inv_gamma;
        let t1 = a * x;
        let t2 = t1 * (a - 1.0) * x * 0.5;
        let t3 = t2 * (a - 2.0) * x * (1.0 / 3.0);
        let t4 = t3 * (a - 3.0) * x * 0.25;
        self.rho0 * (t1 + t2 + t3 + t4)
    }
}

/// Largest |gz·Δz| the series of [`Fourtakas::rho_h`] is used for.
pub const RHO_H_MAX_X: f64 = 0.05;

impl<const FULL: bool> DdtTerm for Fourtakas<FULL> {
    const ACTIVE: bool = true;
    const BOUND_SWITCHES_OFF: bool = !FULL;
    const FLOAT_SWITCHES_OFF: bool = false;
    #[inline(always)]
    fn pair(&self, rho_a: f32, rho_b: f32, irho_b: f32, drz: f32, irr: f32, dot3: f32, mass: f32) -> f32 {
        let drhop = self.rho_h(drz);
        let visc_densi = self.khc * ((rho_b - rho_a) - drhop) * irr;
        -(visc_densi * dot3 * mass * irho_b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn hydrostatic_series_matches_powf() {
        let f = Fourtakas::<false> { khc: 1.0, eta2: 0.0, gz: 1000.0 * 9.81 / 1115537.0, rho0: 1000.0, inv_gamma: 1.0 / 7.0 };
        let mut worst = 0.0f64;
        for i in -10..=10 {
            // Up to the largest |x| the scene accepts.
            let drz = (RHO_H_MAX_X / f.gz as f64) as f32 * i as f32 / 10.0;
            let x = f.gz as f64 * drz as f64;
            let want = 1000.0 * ((1.0 + x).powf(1.0 / 7.0) - 1.0);
            worst = worst.max((f.rho_h(drz) as f64 - want).abs());
        }
        println!("worst |rho_h series - powf| up to |x| = {RHO_H_MAX_X} = {worst:.3e} kg/m^3 (rho0 1000)");
        assert!(worst < 1e-4, "{worst}");
    }
}
