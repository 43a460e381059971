//! Herschel-Bulkley-Papanastasiou (HBP) effective viscosity, **kinematic** (m²/s), as pure
//! functions: f64 for tools and tests, [`Hbp32`] for the solver's pair loop.
//!
//! # The published law
//! Papanastasiou, T. C. (1987), "Flows of materials with yield", J. Rheol. 31(5):385–404,
//! regularises the Bingham/Herschel-Bulkley law so it has no singularity at zero shear. Per unit
//! density:
//!
//! ```text
//! μ_eff/ρ = τ_y/γ̇ · (1 − e^(−m γ̇)) + K γ̇^(n−1)
//! ```
//!
//! with γ̇ = sqrt(2 D:D) the shear rate (s⁻¹), τ_y the specific yield stress (m²/s²), m the
//! regularisation exponent (s), K the kinematic consistency index and n the flow index.
//! [`eta_published`] evaluates it.
//!
//! # DualSPHysics 5.0-NNewtonian (`JSphCpu::GetEta_Effective`, spec §2.4)
//! [`eta_dualsphysics`] reproduces the code literally. For τ_max = 0 it is
//!
//! ```text
//! η = τ_y/(2|D|) · (1 − e^(−m|D|)) + K |D|^(n−1),   |D| floored at ALMOSTZERO = 1e-18,
//! ```
//!
//! and exactly at the floor (|D| = 0 in practice) it returns m·τ_y + K. Note that the limit
//! |D| → 0⁺ of the expression above is m·τ_y/2 + K (for n = 1), so the value at the floor is
//! not the continuous limit: the code's cap `μ_pap > m·τ_y` can never fire (μ_pap ≤ m·τ_y/2),
//! and only the `|D| == ALMOSTZERO` test selects m·τ_y + K.
//!
//! How the two forms relate depends on what |D| is (spec §2.3):
//! - **SPH velocity-gradient path** (VelocityGradientType 2): |D| = sqrt(½ D:D) = γ̇/2. The
//!   yield term becomes τ_y/γ̇ · (1 − e^(−m γ̇/2)): its 1/γ̇ part matches the published law but
//!   the exponential is evaluated at γ̇/2, and so is the power law, K (γ̇/2)^(n−1). Parameters
//!   τ_y' = τ_y, m' = 2m, K' = K·2^(n−1) in DualSPHysics reproduce the published law with
//!   (τ_y, m, K) exactly (see [`published_equivalent`]).
//! - **FDA path** (VelocityGradientType 1, the default): |D| = |II_D| has units of s⁻², not
//!   s⁻¹, so neither term is dimensionally a shear rate and no parameter mapping reproduces the
//!   published law in general.
//!
//! # Bi-viscosity branch
//! τ_max ≠ 0 switches on a Bingham bi-viscosity: below |D| ≤ τ_max/(2·Bi·K) the viscosity is the
//! plateau Bi·K + K; above it, τ_max/(2|D|) + K|D|^(n−1) (no Papanastasiou factor on the
//! yield term, as coded).

use anyhow::{bail, Result};

use super::vmath;
use crate::case::special::Phase;

/// DualSPHysics' ALMOSTZERO, the floor of |D|.
pub const ALMOSTZERO: f64 = 1e-18;
/// Floor of γ̇ in [`eta_published`]: keeps K γ̇^(n−1) finite for n < 1 (it diverges at γ̇ = 0).
pub const GAMMA_DOT_FLOOR: f64 = 1e-12;

/// One phase's HBP parameters, in DualSPHysics' units (kinematic / specific).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HbpParams {
    /// Consistency index K (`visco`), m²/s.
    pub k: f64,
    /// Specific yield stress τ_y/ρ (`tau_yield`), m²/s².
    pub tau_y: f64,
    /// Papanastasiou exponent (`HBP_m`), s.
    pub m: f64,
    /// Flow index (`HBP_n`).
    pub n: f64,
    /// Specific maximum stress (`tau_max`); 0 = no bi-viscosity branch.
    pub tau_max: f64,
    /// Bi-viscosity multiplier (`Bi_multi`); used only when tau_max ≠ 0.
    pub bi_multi: f64,
}

impl HbpParams {
    /// From a case's `<phase>`. `Bi_multi` is required when `tau_max` ≠ 0 (DualSPHysics reads it
    /// only then).
    pub fn from_phase(ph: &Phase) -> Result<HbpParams> {
        let bi_multi = match (ph.tau_max != 0.0, ph.bi_multi) {
            (true, None) => bail!("phase mkfluid={}: tau_max is set but Bi_multi is missing", ph.mkfluid),
            (true, Some(b)) => b,
            (false, b) => b.unwrap_or(0.0),
        };
        Ok(HbpParams { k: ph.visco, tau_y: ph.tau_yield, m: ph.hbp_m, n: ph.hbp_n, tau_max: ph.tau_max, bi_multi })
    }
}

/// DualSPHysics 5.0-NNewtonian `GetEta_Effective` (spec §2.4), kinematic, m²/s. `d` is the
/// strain-rate magnitude |D| of the chosen gradient path (s⁻¹ for SPH, s⁻² for FDA).
pub fn eta_dualsphysics(d: f64, p: &HbpParams) -> f64 {
    let d = d.max(ALMOSTZERO);
    let at_floor = d == ALMOSTZERO;
    let has_max = p.tau_max != 0.0;
    let mut mu_y = (if has_max { p.tau_max } else { p.tau_y }) / (2.0 * d);
    let bi_reg = has_max && d <= p.tau_max / (2.0 * p.bi_multi * p.k);
    if bi_reg {
        mu_y = p.bi_multi * p.k;
    }
    let mu_pap = mu_y * (1.0 - (-p.m * d).exp());
    let cap = mu_pap > p.m * p.tau_y || at_floor;
    let term1 = if has_max {
        mu_y
    } else if cap {
        p.m * p.tau_y
    } else {
        mu_pap
    };
    let term2 = if bi_reg || cap {
        p.k
    } else {
        p.k * d.powf(p.n - 1.0)
    };
    term1 + term2
}

/// The published HBP law (Papanastasiou 1987), kinematic: τ_y/γ̇ (1 − e^(−mγ̇)) + K γ̇^(n−1).
/// γ̇ is floored at [`GAMMA_DOT_FLOOR`]; there the yield term is m·τ_y to within 1e-12
/// relative (its γ̇ → 0 limit) and the power law is K for n = 1, ≈ 0 for n > 1 and the large
/// but finite K·1e-12^(n−1) for n < 1 (whose true limit is infinite). τ_max/Bi are ignored.
pub fn eta_published(gamma_dot: f64, p: &HbpParams) -> f64 {
    let g = gamma_dot.max(GAMMA_DOT_FLOOR);
    // −expm1(−mg) = 1 − e^(−mg) without cancellation at small mg.
    let yield_term = p.tau_y * -(-p.m * g).exp_m1() / g;
    yield_term + p.k * g.powf(p.n - 1.0)
}

/// One phase's parameters in f32, for the interaction loops ([`eta_dualsphysics`] and
/// [`eta_published`] are the reference they are tested against).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hbp32 {
    pub k: f32,
    pub tau_y: f32,
    pub m: f32,
    pub n: f32,
    pub tau_max: f32,
    pub bi_multi: f32,
}

impl Hbp32 {
    pub fn new(p: &HbpParams) -> Hbp32 {
        Hbp32 { k: p.k as f32, tau_y: p.tau_y as f32, m: p.m as f32, n: p.n as f32, tau_max: p.tau_max as f32, bi_multi: p.bi_multi as f32 }
    }

    /// DualSPHysics' `GetEta_Effective` with K, τ_y, m, n of `self` (the neighbour's phase on
    /// the FDA path) and τ_max, Bi of `own` (particle a's phase), as the code mixes them.
    #[inline(always)]
    pub fn eta_dsph(&self, d: f32, own: &Hbp32) -> f32 {
        let (k, ty, m, n, tm, bi) = (self.k, self.tau_y, self.m, self.n, own.tau_max, own.bi_multi);
        if n == 1.0 {
            dsph_law::<false>(d, k, ty, m, n, tm, bi)
        } else {
            dsph_law::<true>(d, k, ty, m, n, tm, bi)
        }
    }

    /// The published law at shear rate `gd` = sqrt(2 D:D) (floored as in [`eta_published`]).
    #[inline(always)]
    pub fn eta_published(&self, gd: f32) -> f32 {
        let (plastic, power) = self.published_parts(gd);
        plastic + power
    }

    /// The published law's two terms at shear rate `gd`: the plastic τ_y(1 − e^(−mγ̇))/γ̇ and
    /// the power-law Kγ̇^(n−1).
    #[inline(always)]
    pub fn published_parts(&self, gd: f32) -> (f32, f32) {
        if self.n == 1.0 {
            published_law::<false>(gd, self.k, self.tau_y, self.m, self.n)
        } else {
            published_law::<true>(gd, self.k, self.tau_y, self.m, self.n)
        }
    }
}

/// [`eta_dualsphysics`] in f32 without branches or calls, so a loop over neighbour slots
/// with per-slot parameters vectorises; `POW` = false when n = 1 (K·|D|⁰ = K with no ln and
/// exp). τ_y = 0, n = 1, τ_max = 0 gives K exactly.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn dsph_law<const POW: bool>(d: f32, k: f32, tau_y: f32, m: f32, n: f32, tau_max: f32, bi_multi: f32) -> f32 {
    const FLOOR: f32 = ALMOSTZERO as f32;
    let d = d.max(FLOOR);
    let at_floor = d == FLOOR;
    let has_max = tau_max != 0.0;
    let bi_reg = has_max && d <= tau_max / (2.0 * bi_multi * k);
    let mu_y = if bi_reg { bi_multi * k } else { (if has_max { tau_max } else { tau_y }) / (2.0 * d) };
    let mu_pap = mu_y * (1.0 - vmath::exp(-m * d));
    let cap = mu_pap > m * tau_y || at_floor;
    let term1 = if has_max {
        mu_y
    } else if cap {
        m * tau_y
    } else {
        mu_pap
    };
    let term2 = if POW && !(bi_reg || cap) { k * vmath::powf(d, n - 1.0) } else { k };
    term1 + term2
}

/// [`eta_published`]'s two terms (plastic, power law) in f32, branch-free as [`dsph_law`].
#[inline(always)]
pub fn published_law<const POW: bool>(gd: f32, k: f32, tau_y: f32, m: f32, n: f32) -> (f32, f32) {
    let g = gd.max(GAMMA_DOT_FLOOR as f32);
    (tau_y * -vmath::expm1(-m * g) / g, if POW { k * vmath::powf(g, n - 1.0) } else { k })
}

/// Parameters that make [`eta_dualsphysics`] on the SPH gradient path (|D| = γ̇/2) equal the
/// published law with `p`: τ_y' = τ_y, m' = 2m, K' = K·2^(n−1). τ_max and Bi are copied.
pub fn published_equivalent(p: &HbpParams) -> HbpParams {
    HbpParams { k: p.k * 2f64.powf(p.n - 1.0), tau_y: p.tau_y, m: 2.0 * p.m, ..*p }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hbp(k: f64, tau_y: f64, m: f64, n: f64) -> HbpParams {
        HbpParams { k, tau_y, m, n, tau_max: 0.0, bi_multi: 0.0 }
    }
    fn sweep() -> impl Iterator<Item = f64> {
        (0..=80).map(|i| 10f64.powf(-4.0 + 0.1 * i as f64))
    }
    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn zero_rate_is_finite_and_m_tau_plus_k() {
        for n in [0.5, 1.0, 1.5] {
            let p = hbp(0.02, 3.0, 50.0, n);
            for d in [0.0, 1e-30, ALMOSTZERO] {
                let e = eta_dualsphysics(d, &p);
                assert!(e.is_finite());
                assert_eq!(e, p.m * p.tau_y + p.k, "n={n} d={d}");
            }
        }
        // Just above the floor the code's expression tends to m·τ_y/2 + K (n = 1), not m·τ_y + K.
        let p = hbp(0.02, 3.0, 50.0, 1.0);
        assert!(rel(eta_dualsphysics(1e-7, &p), p.m * p.tau_y / 2.0 + p.k) < 1e-5);
    }

    #[test]
    fn newtonian_gives_k_exactly() {
        let p = hbp(1.234e-3, 0.0, 77.0, 1.0);
        for d in sweep().chain([0.0, 1e-18, 1e6]) {
            assert_eq!(eta_dualsphysics(d, &p), p.k, "d={d}");
            assert_eq!(eta_published(d, &p), p.k, "gd={d}");
            // The solver's branch-free f32 forms, also with the power law evaluated (`POW`, as
            // when another phase of the scene has n ≠ 1).
            let (k, d) = (p.k as f32, d as f32);
            for e in [dsph_law::<false>(d, k, 0.0, 77.0, 1.0, 0.0, 0.0), dsph_law::<true>(d, k, 0.0, 77.0, 1.0, 0.0, 0.0)] {
                assert_eq!(e, k, "f32 DualSPHysics form, d={d}");
            }
            for (plastic, power) in [published_law::<false>(d, k, 0.0, 77.0, 1.0), published_law::<true>(d, k, 0.0, 77.0, 1.0)] {
                assert_eq!(plastic + power, k, "f32 published form, gd={d}");
            }
        }
    }

    #[test]
    fn shear_thinning_decreases_thickening_increases() {
        for (n, dir) in [(0.4, -1.0), (0.8, -1.0), (1.3, 1.0), (2.0, 1.0)] {
            let p = hbp(0.1, 0.0, 10.0, n);
            let v: Vec<f64> = sweep().map(|d| eta_dualsphysics(d, &p)).collect();
            let w: Vec<f64> = sweep().map(|g| eta_published(g, &p)).collect();
            for s in [&v, &w] {
                for pair in s.windows(2) {
                    assert!(dir * (pair[1] - pair[0]) > 0.0, "n={n}: {} -> {}", pair[0], pair[1]);
                }
            }
        }
    }

    #[test]
    fn published_large_m_is_bingham() {
        let p = hbp(0.05, 2.0, 1e4, 1.0);
        for g in sweep().filter(|&g| g * p.m >= 100.0) {
            let bingham = p.tau_y / g + p.k;
            assert!(rel(eta_published(g, &p), bingham) < 1e-6, "gd={g}");
        }
        // And the γ̇ → 0 limit is m·τ_y + K.
        assert!(rel(eta_published(0.0, &p), p.m * p.tau_y + p.k) < 1e-6);
    }

    #[test]
    fn bi_viscosity_plateau_below_threshold() {
        let p = HbpParams { k: 0.01, tau_y: 1.0, m: 20.0, n: 0.7, tau_max: 4.0, bi_multi: 50.0 };
        let thr = p.tau_max / (2.0 * p.bi_multi * p.k); // 4
        for d in [1e-6, 0.1, 1.0, thr * 0.999, thr] {
            assert_eq!(eta_dualsphysics(d, &p), p.bi_multi * p.k + p.k, "d={d}");
        }
        // Above it: τ_max/(2|D|) + K|D|^(n−1).
        let d = 2.0 * thr;
        assert!(rel(eta_dualsphysics(d, &p), p.tau_max / (2.0 * d) + p.k * d.powf(p.n - 1.0)) < 1e-12);
    }

    #[test]
    fn f32_forms_follow_the_f64_reference() {
        let cases = [hbp(0.1, 0.04, 10.0, 1.0), hbp(0.02, 3.0, 50.0, 0.6), hbp(0.5, 0.0, 1.0, 1.4), HbpParams { k: 0.01, tau_y: 1.0, m: 20.0, n: 0.7, tau_max: 4.0, bi_multi: 50.0 }];
        let mut worst = 0.0f64;
        for p in &cases {
            let q = Hbp32::new(p);
            for d in sweep().chain([0.0]) {
                let a = eta_dualsphysics(d, p);
                let b = q.eta_dsph(d as f32, &q) as f64;
                worst = worst.max(rel(b, a));
                assert!(rel(b, a) < 2e-5, "{p:?} d={d}: {b} vs {a}");
                let a = eta_published(d, p);
                let b = q.eta_published(d as f32) as f64;
                assert!(rel(b, a) < 2e-5, "published {p:?} gd={d}: {b} vs {a}");
            }
        }
        println!("f32 effective viscosity: worst relative difference to f64 {worst:.2e}");
    }

    /// The split the multiphase solver uses: the plastic part's stress η_p·γ̇ = τ_y(1 − e^(−mγ̇))
    /// rises to τ_y and never beyond; the power-law part is the rest of the published η.
    #[test]
    fn published_parts_bound_the_plastic_stress() {
        let p = hbp(0.1, 0.04, 3000.0, 0.7);
        let q = Hbp32::new(&p);
        let mut last = 0.0f32;
        for g in sweep() {
            let (plastic, power) = q.published_parts(g as f32);
            let stress = plastic * g as f32;
            assert!(stress >= last * (1.0 - 1e-6) && stress <= q.tau_y * (1.0 + 1e-6), "gd={g}: plastic stress {stress}");
            last = stress;
            assert!(rel((plastic + power) as f64, eta_published(g, &p)) < 2e-5 && rel(power as f64, p.k * g.powf(p.n - 1.0)) < 2e-5);
        }
        assert!(last > 0.999 * q.tau_y, "saturates at tau_y: {last}");
    }

    #[test]
    fn equivalent_parameters_reproduce_published_on_sph_path() {
        for n in [0.5, 1.0, 1.6] {
            let p = hbp(0.03, 1.5, 8.0, n);
            let q = published_equivalent(&p);
            for g in sweep() {
                // SPH path: |D| = γ̇/2.
                assert!(rel(eta_dualsphysics(g / 2.0, &q), eta_published(g, &p)) < 1e-9, "n={n} gd={g}");
            }
        }
    }
}
