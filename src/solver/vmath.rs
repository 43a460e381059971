//! exp, expm1 and ln in f32 without branches or calls, so loops over neighbour slots that
//! evaluate the effective viscosity vectorise (a call to libm's expf keeps a loop scalar).
//! The polynomials are Cephes' (S.L. Moshier, "Methods and Programs for Mathematical
//! Functions", Prentice Hall 1989; `expf.c`, `logf.c`): a few ulp, checked against f64 below.
//!
//! Why not a crate: the maths crates on crates.io either call libm per element (std, libm),
//! trade accuracy for speed (micromath, fastapprox: 1e-3 to 1e-5 relative, too coarse for a
//! viscosity the tests compare at 2e-5), or need explicit SIMD types (sleef bindings, wide),
//! which would make the slot loops hand-vectorised for one instruction set.

const LOG2E: f32 = std::f32::consts::LOG2_E;
/// ln 2 split in a part exact in f32 and the rest (Cody–Waite reduction).
const LN2_HI: f32 = 0.693_359_4;
const LN2_LO: f32 = -2.121_944_4e-4;

/// e^x for x in about [−87, 88] (clamped there: e^−87 ≈ 1.6e−38, still normal).
#[inline(always)]
pub fn exp(x: f32) -> f32 {
    // 1.5·2^23: adding it rounds x·log2(e) to an integer n held in the low mantissa bits, so
    // n and 2^n come from bit operations (no float-to-int conversion, which keeps loops
    // scalar).
    const SHIFT: f32 = 12_582_912.0;
    let x = x.clamp(-87.0, 88.0);
    let t = x * LOG2E + SHIFT;
    let n = t - SHIFT;
    let r = (x - n * LN2_HI) - n * LN2_LO;
    let p = ((((1.987_569_1e-4 * r + 1.398_199_9e-3) * r + 8.333_452e-3) * r + 4.166_579_6e-2) * r + 1.666_666_5e-1) * r + 5.000_000_1e-1;
    let e = p * (r * r) + r + 1.0;
    // 2^n from its bits; n ∈ [−126, 127] after the clamp.
    e * f32::from_bits((t.to_bits().wrapping_sub(SHIFT.to_bits()).wrapping_add(127)) << 23)
}

/// e^x − 1, accurate near 0 (a series there, e^x − 1 beyond |x| = 0.5 where it loses
/// no more than a bit).
#[inline(always)]
pub fn expm1(x: f32) -> f32 {
    // Taylor to x^9/9!: the remainder is below 3e-9 relative for |x| ≤ 0.5.
    let s = x * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x * (1.0 / 120.0 + x * (1.0 / 720.0 + x * (1.0 / 5040.0 + x * (1.0 / 40320.0 + x * (1.0 / 362_880.0)))))))));
    if x.abs() <= 0.5 {
        s
    } else {
        exp(x) - 1.0
    }
}

/// ln x for normal x > 0.
#[inline(always)]
pub fn ln(x: f32) -> f32 {
    const SQRT_HALF: f32 = std::f32::consts::FRAC_1_SQRT_2;
    let bits = x.to_bits();
    // x = f·2^e with f in [0.5, 1).
    let mut e = ((bits >> 23) & 0xff) as i32 - 126;
    let f = f32::from_bits((bits & 0x807f_ffff) | 0x3f00_0000);
    let low = f < SQRT_HALF;
    e -= low as i32;
    let t = if low { f + f - 1.0 } else { f - 1.0 };
    let z = t * t;
    let p = ((((((((7.037_683_6e-2 * t - 1.151_461e-1) * t + 1.167_699_9e-1) * t - 1.242_014_1e-1) * t + 1.424_932_3e-1) * t - 1.666_805_8e-1) * t + 2.000_071_5e-1) * t - 2.499_999_4e-1) * t + 3.333_333_1e-1) * t * z;
    let ef = e as f32;
    let y = p + ef * LN2_LO - 0.5 * z;
    t + y + ef * LN2_HI
}

/// x^y for x > 0 (normal), as e^(y ln x).
#[inline(always)]
pub fn powf(x: f32, y: f32) -> f32 {
    exp(y * ln(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f32, b: f64) -> f64 {
        (a as f64 - b).abs() / (b.abs() * f32::EPSILON as f64)
    }

    #[test]
    fn agree_with_f64_to_a_few_ulp() {
        let (mut we, mut wm, mut wl, mut wp) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for i in 0..=20_000 {
            let x = -80.0 + 160.0 * i as f64 / 20_000.0;
            we = we.max(ulps(exp(x as f32), (x as f32 as f64).exp()));
            let s = -3.0 + 6.0 * i as f64 / 20_000.0;
            let s = s as f32 as f64;
            if s != 0.0 {
                wm = wm.max(ulps(expm1(s as f32), s.exp_m1()));
            }
            let v = 10f64.powf(-18.0 + 30.0 * i as f64 / 20_000.0) as f32 as f64;
            let l = v.ln();
            if (v - 1.0).abs() > 1e-3 {
                wl = wl.max(ulps(ln(v as f32), l));
            }
            for y in [-0.6f32, 0.4, 1.0] {
                wp = wp.max(ulps(powf(v as f32, y), v.powf(y as f64)));
            }
        }
        println!("worst error in ulp: exp {we:.2}, expm1 {wm:.2}, ln {wl:.2}, powf {wp:.2}");
        assert!(we < 3.0 && wm < 3.0 && wl < 3.0, "exp {we} expm1 {wm} ln {wl}");
        // e^(y ln x) multiplies ln's error by |y ln x| (≤ 25 here).
        assert!(wp < 40.0, "powf {wp}");
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(powf(3.7, 0.0), 1.0);
        assert_eq!(expm1(0.0), 0.0);
        assert!(exp(-1e10) > 0.0 && exp(-1e10) < 1e-37 && expm1(-1e10) == -1.0);
    }
}
