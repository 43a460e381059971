//! SPH kernels with DualSPHysics' constants (spec §3.1). `fac` is F = (1/r)·dW/dr, so that
//! ∇_aW_ab = F·r_ab; support radius 2h.
//!
//! - Wendland C2: H. Wendland, "Piecewise polynomial, positive definite and compactly
//!   supported radial functions of minimal degree", Adv. Comput. Math. 4 (1995) 389–396.
//! - Cubic spline: J.J. Monaghan, J.C. Lattanzio, "A refined particle method for
//!   astrophysical problems", A&A 149 (1985) 135–143; tensile correction from J.J. Monaghan,
//!   "SPH without a tensile instability", J. Comput. Phys. 159 (2000) 290–311.

/// The squared support radius (2h)² that decides whether a pair interacts, rounded as
/// DualSPHysics rounds it (`JSph::ConfigConstants1`: KernelSize = float(2·(float)h), then
/// KernelSize2 = KernelSize² in single precision). Pairs exactly 2h apart are common: with
/// coefh = 1 in 2D, 2h is the lattice's (2, 2) diagonal. DualSPHysics leaves them out
/// (f32(2h)² rounds below the exact f32 of r²), and although W(2h) = 0, such a pair would
/// still switch off Molteni's DDT next to a DBC wall and enter ViscDtMax; rounding 4h²
/// once in f64 instead kept them in and moved the Lituya section's water density by 2.5e-4
/// in one step.
pub fn support2(h: f64) -> f32 {
    let ks = 2.0 * (h as f32);
    ks * ks
}

/// A kernel as the interaction loop sees it. Implementations are small `Copy` values so the
/// loop is monomorphised per kernel and the constants stay in registers.
pub trait Kernel: Copy + Send + Sync + 'static {
    /// Whether the tensile correction term is added to the pressure term (cubic only).
    const TENSILE: bool;
    const NAME: &'static str;
    fn new(h: f64, d3: bool) -> Self;
    /// W(r), r ≤ 2h.
    fn w(&self, r: f32) -> f32;
    /// F(r) = (1/r)·dW/dr, r ≤ 2h. `rr2` = r².
    fn fac(&self, rr2: f32) -> f32;
    /// Tensile correction factor f = (W(r)/W(Δp))⁴ (only called when TENSILE).
    fn tensil_f(&self, _rr2: f32) -> f32 {
        0.0
    }
}

#[derive(Debug, Clone, Copy)]
pub struct Wendland {
    pub awen: f32,
    pub bwen: f32,
    pub inv_h: f32,
}

impl Kernel for Wendland {
    const TENSILE: bool = false;
    const NAME: &'static str = "Wendland";
    fn new(h: f64, d3: bool) -> Self {
        // α_D = 7/(4πh²) in 2D (DualSPHysics writes 0.557/h²), 21/(16πh³) in 3D (0.41778/h³).
        // β = −5α_D/h², but DualSPHysics writes its own rounded constants (2.7852, 2.08891),
        // kept here so forces match it to the last digit.
        let h2 = h * h;
        let (awen, bwen) = if d3 { (0.41778 / (h2 * h), -2.08891 / (h2 * h2 * h)) } else { (0.557 / h2, -2.7852 / (h2 * h2)) };
        Wendland { awen: awen as f32, bwen: bwen as f32, inv_h: (1.0 / h) as f32 }
    }
    #[inline(always)]
    fn w(&self, r: f32) -> f32 {
        let q = r * self.inv_h;
        let w1 = 1.0 - 0.5 * q;
        let w2 = w1 * w1;
        self.awen * (2.0 * q + 1.0) * (w2 * w2)
    }
    #[inline(always)]
    fn fac(&self, rr2: f32) -> f32 {
        let q = rr2.sqrt() * self.inv_h;
        let w1 = 1.0 - 0.5 * q;
        self.bwen * w1 * w1 * w1
    }
}

#[derive(Debug, Clone, Copy)]
pub struct Cubic {
    pub a2: f32,
    pub a24: f32,
    pub c1: f32,
    pub d1: f32,
    pub c2: f32,
    pub od_wdeltap: f32,
    pub inv_h: f32,
}

impl Kernel for Cubic {
    const TENSILE: bool = true;
    const NAME: &'static str = "CubicSpline";
    fn new(h: f64, d3: bool) -> Self {
        let pi = std::f64::consts::PI;
        let (a1, a2, aa) = if d3 {
            let a1 = 1.0 / pi;
            (a1, a1 / (h * h * h), a1 / (h * h * h * h))
        } else {
            let a1 = 10.0 / (7.0 * pi);
            (a1, a1 / (h * h), a1 / (h * h * h))
        };
        let _ = a1;
        // W at Δp, with DualSPHysics' fixed q = 1/1.5 (spec §3.1).
        let dq = 1.0 / 1.5;
        let wdeltap = a2 * (1.0 - 1.5 * dq * dq + 0.75 * dq * dq * dq);
        Cubic {
            a2: a2 as f32,
            a24: (0.25 * a2) as f32,
            c1: (-3.0 * aa) as f32,
            d1: (9.0 * aa / 4.0) as f32,
            c2: (-0.75 * aa) as f32,
            od_wdeltap: (1.0 / wdeltap) as f32,
            inv_h: (1.0 / h) as f32,
        }
    }
    #[inline(always)]
    fn w(&self, r: f32) -> f32 {
        let q = r * self.inv_h;
        let w = 2.0 - q;
        let outer = self.a24 * w * w * w;
        let inner = self.a2 * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        pick(q > 1.0, outer, inner)
    }
    #[inline(always)]
    fn fac(&self, rr2: f32) -> f32 {
        let r = rr2.sqrt();
        let q = r * self.inv_h;
        let w = 2.0 - q;
        let outer = self.c2 * w * w;
        let inner = self.c1 * q + self.d1 * q * q;
        pick(q > 1.0, outer, inner) / r
    }
    #[inline(always)]
    fn tensil_f(&self, rr2: f32) -> f32 {
        let f = self.w(rr2.sqrt()) * self.od_wdeltap;
        let f2 = f * f;
        f2 * f2
    }
}

/// `a` if `c`, else `b` (both finite), by arithmetic: a·1 + b·0 is a exactly (up to the sign
/// of a zero). An `if` or a bit-mask select here LLVM turned into a jump around the pieces,
/// which kept the cubic kernel's slot loops scalar on AVX2 (the 3D dam break at 2.05 against
/// 0.69 µs per particle-step with Wendland, issue 17); multiplication by the comparison's 0
/// or 1 it may not fold back without fast-math.
#[inline(always)]
fn pick(c: bool, a: f32, b: f32) -> f32 {
    let m = c as u32 as f32;
    a * m + b * (1.0 - m)
}

/// The tensile term of one particle: R = 0.01·P/ρ² if P > 0, −0.2·P/ρ² otherwise.
#[inline(always)]
pub fn tensil_r(press: f32, rho: f32) -> f32 {
    (press / (rho * rho)) * if press > 0.0 { 0.01 } else { -0.2 }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫W dV over the support, by the midpoint rule in r (radial shells).
    fn integral<K: Kernel>(k: &K, h: f64, d3: bool) -> f64 {
        let n = 200_000;
        let dr = 2.0 * h / n as f64;
        (0..n)
            .map(|i| {
                let r = (i as f64 + 0.5) * dr;
                let shell = if d3 { 4.0 * std::f64::consts::PI * r * r } else { 2.0 * std::f64::consts::PI * r };
                k.w(r as f32) as f64 * shell * dr
            })
            .sum()
    }

    #[test]
    fn kernels_are_normalised() {
        let h = 0.0141421;
        for d3 in [false, true] {
            let iw = integral(&Wendland::new(h, d3), h, d3);
            let ic = integral(&Cubic::new(h, d3), h, d3);
            println!("d3={d3}: integral W: Wendland {iw:.6}, cubic {ic:.6}");
            // DualSPHysics' rounded constants (0.557, 0.41778) are 1e-4 off 7/(4π), 21/(16π).
            assert!((iw - 1.0).abs() < 2e-4, "Wendland integral {iw}");
            assert!((ic - 1.0).abs() < 1e-5, "cubic integral {ic}");
        }
    }

    /// Worst relative difference between F·r and a central difference of W.
    fn worst_gradient_error<K: Kernel>(k: &K, h: f64) -> f64 {
        let mut worst: f64 = 0.0;
        let floor = (k.fac((0.01 * h * h) as f32) as f64 * h).abs() * 1e-2;
        for i in 1..200 {
            let r = 2.0 * h * i as f64 / 200.0;
            let e = 1e-3 * h;
            let dw = (k.w((r + e) as f32) as f64 - k.w((r - e) as f32) as f64) / (2.0 * e);
            let fr = k.fac((r * r) as f32) as f64 * r;
            worst = worst.max((dw - fr).abs() / fr.abs().max(floor));
        }
        worst
    }

    #[test]
    fn gradient_is_derivative_of_w() {
        let h = 0.02;
        for d3 in [false, true] {
            let ew = worst_gradient_error(&Wendland::new(h, d3), h);
            let ec = worst_gradient_error(&Cubic::new(h, d3), h);
            println!("d3={d3}: worst relative |dW/dr - F r|: Wendland {ew:.2e}, cubic {ec:.2e}");
            assert!(ew < 1e-2 && ec < 1e-2, "gradient mismatch {ew} {ec}");
        }
    }

    #[test]
    fn constants_match_dualsphysics_log() {
        // Run.out of dambreak2d: Wendland.awen=2785, bwenh=-6.962999e+07 at h=0.014142136.
        let k = Wendland::new(0.014142136089503765, false);
        println!("awen {} bwen {}", k.awen, k.bwen);
        assert!((k.awen - 2785.0).abs() < 0.5);
        assert!((k.bwen / -6.962999e7 - 1.0).abs() < 1e-5);
    }
}

#[cfg(test)]
mod support_tests {
    use super::support2;

    /// The 2D lattice diagonal (2, 2)·dp is exactly 2h when coefh = 1 (h = √2·dp, GenCase
    /// writes it rounded to 9 decimals): DualSPHysics' f32 support leaves that pair out.
    #[test]
    fn lattice_diagonal_at_two_h_is_outside_as_in_dualsphysics() {
        for (dp, h) in [(8.0f32, 11.313708499f64), (2.0, 2.828427125), (0.025, 0.035355339)] {
            let d = 2.0 * dp;
            let rr2 = d * d + d * d;
            let ks2 = support2(h);
            assert_eq!(ks2, (2.0 * h as f32) * (2.0 * h as f32));
            println!("dp {dp}: r² {rr2:e}, support² {ks2:e}, f32(4h²) {:e}", (4.0 * h * h) as f32);
        }
        assert!(!(512.0f32 <= support2(11.313708499)), "the dp = 8 pair at 2h must not interact");
        assert!(512.0f32 <= (4.0 * 11.313708499f64 * 11.313708499) as f32, "the old rounding kept it");
    }
}
