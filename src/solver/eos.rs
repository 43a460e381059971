//! Tait equation of state (Monaghan 1994; Batchelor 1967), spec §3.3:
//! P = B·((ρ/ρ0)^γ − 1), B = cs0²·ρ0/γ.
//!
//! J.J. Monaghan, "Simulating free surface flows with SPH", J. Comput. Phys. 110 (1994) 399–406.

#[derive(Debug, Clone, Copy)]
pub struct Tait {
    pub b: f32,
    ratio: Ratio,
    pub gamma: f32,
    rho0: f32,
}

/// How ρ/ρ0 is formed. The two DualSPHysics solvers differ in the last bit, and the
/// difference is not cosmetic: ρ0 = 2640 gives 2640·f32(1/2640) = 1 − 6e-8, so a phase at
/// rest density gets a pressure of −8 Pa·(B/1.4e8) instead of 0, its symmetric lattice sums
/// stop cancelling exactly, |D| leaves DualSPHysics' ALMOSTZERO floor and the viscous
/// time-step limit of a stiff HBP slide doubles (the HBP law's m·τ_y at the floor against
/// its m·τ_y/2 limit just above it).
#[derive(Debug, Clone, Copy)]
enum Ratio {
    /// DualSPHysics v5.4 (`fsph::ComputePress` under -ffast-math): ρ·(1/ρ0).
    Reciprocal(f32),
    /// DualSPHysics 5.0-NNewtonian (`ComputePress_NN`: ρ0 is the particle's phase's, read
    /// in the loop): a true division.
    Divide(f32),
}

impl Tait {
    pub fn new(b: f64, rho0: f64, gamma: f64) -> Tait {
        Tait { b: b as f32, ratio: Ratio::Reciprocal((1.0 / rho0) as f32), gamma: gamma as f32, rho0: rho0 as f32 }
    }
    /// The EOS of a multiphase (`<nnphases>`) scene, for its phases and its boundary.
    pub fn multiphase(b: f64, rho0: f64, gamma: f64) -> Tait {
        Tait { b: b as f32, ratio: Ratio::Divide(rho0 as f32), gamma: gamma as f32, rho0: rho0 as f32 }
    }
    /// The density of pressure `p`, the inverse of [`Tait::press`] (in f64): ρ0 (p/B + 1)^(1/γ),
    /// with p/B + 1 kept above 0.1 (ρ ≥ 0.72 ρ0 at γ = 7), where tension would leave no density.
    pub fn density(&self, p: f32) -> f32 {
        (self.rho0 as f64 * (p as f64 / self.b as f64 + 1.0).max(0.1).powf(1.0 / self.gamma as f64)) as f32
    }
    #[inline(always)]
    pub fn press(&self, rho: f32) -> f32 {
        let r = match self.ratio {
            Ratio::Reciprocal(inv) => rho * inv,
            Ratio::Divide(rho0) => rho / rho0,
        };
        // γ = 7 is by far the common case: three multiplications instead of powf.
        let p = if self.gamma == 7.0 {
            let r2 = r * r;
            let r3 = r2 * r;
            r3 * r3 * r
        } else {
            r.powf(self.gamma)
        };
        self.b * (p - 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn tait_matches_powf() {
        let t = Tait::new(1115537.125, 1000.0, 7.0);
        for rho in [990.0f32, 1000.0, 1003.3, 1100.0] {
            let want = 1115537.125f64 * ((rho as f64 / 1000.0).powf(7.0) - 1.0);
            let got = t.press(rho) as f64;
            println!("rho {rho}: P {got} (f64 powf {want})");
            // f32 (ρ/ρ0)^γ − 1 loses digits to cancellation, as in DualSPHysics: allow 1e-6·B.
            assert!((got - want).abs() <= 1e-6 * 1115537.125);
        }
        assert_eq!(t.press(1000.0), 0.0);
    }

    /// A phase at its rest density has no pressure in DualSPHysics-NNewtonian; the v5.4
    /// reciprocal form leaves one for ρ0 = 2640.
    /// `density` inverts `press` (mDBC with phases sets a wall's density from a pressure).
    #[test]
    fn density_inverts_press() {
        for t in [Tait::new(1115537.125, 1000.0, 7.0), Tait::multiphase(600.0f64.powi(2) * 2640.0 / 7.0, 2640.0, 7.0)] {
            for p in [-2.0e5f32, 0.0, 3924.0, 1.0e6] {
                let back = t.press(t.density(p));
                println!("p {p} Pa -> rho {} -> p {back} Pa", t.density(p));
                assert!((back - p).abs() <= 1e-5 * t.b, "{p} -> {back}");
            }
        }
        let t = Tait::new(1115537.125, 1000.0, 7.0);
        assert!((t.density(-10.0 * t.b) as f64 - 1000.0 * 0.1f64.powf(1.0 / 7.0)).abs() < 1e-3, "tension is floored");
    }

    #[test]
    fn multiphase_rest_density_gives_zero_pressure() {
        for rho0 in [1000.0f64, 1650.0, 2600.0, 2640.0, 1197.85] {
            let b = 600.0f64.powi(2) * rho0 / 7.0;
            let p = Tait::multiphase(b, rho0, 7.0).press(rho0 as f32);
            println!("rho0 {rho0}: P {p} (v5.4 form {})", Tait::new(b, rho0, 7.0).press(rho0 as f32));
            assert_eq!(p, 0.0);
        }
        assert_ne!(Tait::new(600.0f64.powi(2) * 2640.0 / 7.0, 2640.0, 7.0).press(2640.0), 0.0);
    }
}
