//! Plane channel flows driven by a body force g along x between no-slip walls at z = zw0 and
//! z = zw1: the analytic references of the Poiseuille checks, for any wall position (the
//! shared tables put the walls at z = 0 and 1; a DBC wall sits elsewhere), and the binned
//! velocity profile of a run.

use rsph::solver::Solver;

/// One fluid layer, from the previous layer's top (or the lower wall) up to `z_top`: plastic
/// (or Newtonian) kinematic viscosity `nu` and specific yield stress `tau_y` (0: Newtonian);
/// with `m` > 0 the regularised (Papanastasiou) law τ/ρ = τ_y(1 − e^(−mγ̇)) + ν·γ̇ instead of
/// the ideal Bingham one.
#[derive(Debug, Clone, Copy)]
pub struct Layer {
    pub z_top: f64,
    pub nu: f64,
    pub tau_y: f64,
    pub m: f64,
}

impl Layer {
    pub fn bingham(z_top: f64, nu: f64, tau_y: f64) -> Layer {
        Layer { z_top, nu, tau_y, m: 0.0 }
    }
    /// The shear rate at specific shear stress |τ| (≥ 0).
    fn rate(&self, tau: f64) -> f64 {
        if self.m == 0.0 {
            return (tau - self.tau_y).max(0.0) / self.nu;
        }
        // τ_y(1 − e^(−mγ̇)) + νγ̇ increases with γ̇; the root lies in [0, τ/ν].
        let (mut lo, mut hi) = (0.0, tau / self.nu);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.tau_y * -(-self.m * mid).exp_m1() + self.nu * mid > tau {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

/// u(z) of the steady layered channel at the points `zs`. The shear stress is linear,
/// τ/ρ = g·(zc − z); zc (the zero-stress plane) is found by bisection so that u = 0 at both
/// walls; the velocity is integrated from the lower wall, du/dz = sign(τ)·γ̇(|τ|) (ideal
/// Bingham: max(|τ| − τ_y, 0)/ν, a plug where |τ| ≤ τ_y).
pub fn steady_layers(layers: &[Layer], g: f64, zw0: f64, zw1: f64, zs: &[f64]) -> Vec<f64> {
    let n = if layers.iter().any(|l| l.m > 0.0) { 2_000 } else { 20_000 };
    steady_layers_n(layers, g, zw0, zw1, zs, n)
}

#[allow(non_snake_case)]
fn steady_layers_n(layers: &[Layer], g: f64, zw0: f64, zw1: f64, zs: &[f64], N: usize) -> Vec<f64> {
    let dz = (zw1 - zw0) / N as f64;
    let layer_at = |z: f64| layers.iter().find(|l| z <= l.z_top).copied().unwrap_or(*layers.last().expect("a layer"));
    let slope = |z: f64, zc: f64| {
        let tau = g * (zc - z);
        tau.signum() * layer_at(z).rate(tau.abs())
    };
    // u(z) on the fine grid (midpoint rule) for a trial zc.
    let integrate = |zc: f64| -> Vec<f64> {
        let mut u = vec![0.0; N + 1];
        for i in 0..N {
            let zm = zw0 + (i as f64 + 0.5) * dz;
            u[i + 1] = u[i] + slope(zm, zc) * dz;
        }
        u
    };
    // u(zw1) increases with zc: a higher zero-stress plane adds forward shear.
    let (mut lo, mut hi) = (zw0, zw1);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if integrate(mid)[N] > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let u = integrate(0.5 * (lo + hi));
    zs.iter()
        .map(|&z| {
            let x = ((z - zw0) / dz).clamp(0.0, N as f64);
            let i = (x.floor() as usize).min(N - 1);
            u[i] + (u[i + 1] - u[i]) * (x - i as f64)
        })
        .collect()
}

/// The Newtonian start-up flow from rest: u(z,t) = g/(2ν)·s(H−s) − Σ_k odd 4gH²/(νπ³k³)
/// sin(kπs/H) e^(−k²π²νt/H²), s = z − zw0, H = zw1 − zw0.
pub fn newtonian_transient(z: f64, t: f64, g: f64, nu: f64, zw0: f64, zw1: f64) -> f64 {
    let h = zw1 - zw0;
    let s = z - zw0;
    let pi = std::f64::consts::PI;
    let mut u = g / (2.0 * nu) * s * (h - s);
    for n in 0..200 {
        let k = (2 * n + 1) as f64;
        u -= 4.0 * g * h * h / (nu * pi.powi(3) * k.powi(3)) * (k * pi * s / h).sin() * (-k * k * pi * pi * nu * t / (h * h)).exp();
    }
    u
}

/// Mean u_x of the fluid particles per dp-wide z bin centred on the rows z = k·dp, for the
/// fluid ids in `ids` (an id range), keyed by k.
pub fn binned_profile(s: &Solver, dp: f64, ids: std::ops::Range<u32>) -> Vec<(f64, f64)> {
    let mut sum = std::collections::BTreeMap::<i64, (f64, usize)>::new();
    for i in 0..s.fluid.len() {
        if !ids.contains(&s.fluid.idp[i]) {
            continue;
        }
        let k = (s.fluid.pos[i][2] / dp).round() as i64;
        let e = sum.entry(k).or_insert((0.0, 0));
        e.0 += s.fluid.vel[i][0] as f64;
        e.1 += 1;
    }
    sum.into_iter().map(|(k, (u, n))| (k as f64 * dp, u / n as f64)).collect()
}

/// Relative L2 difference √(Σ(u−u_ref)²/Σu_ref²).
pub fn rel_l2(u: &[f64], r: &[f64]) -> f64 {
    let e: f64 = u.iter().zip(r).map(|(a, b)| (a - b).powi(2)).sum();
    let n: f64 = r.iter().map(|b| b * b).sum();
    (e / n).sqrt()
}

/// Reads a comma-separated analytic table of `../shared/refdata/analytic`: (header, rows).
pub fn read_table(path: &std::path::Path) -> anyhow::Result<(Vec<String>, Vec<Vec<f64>>)> {
    let text = std::fs::read_to_string(path)?;
    let mut lines = text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let head: Vec<String> = lines.next().ok_or_else(|| anyhow::anyhow!("empty table"))?.split(',').map(|s| s.trim().to_string()).collect();
    let rows = lines.map(|l| l.split(',').map(|v| v.trim().parse::<f64>()).collect::<Result<Vec<_>, _>>()).collect::<Result<Vec<_>, _>>()?;
    Ok((head, rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The layered solver against the closed forms of the shared tables' headers.
    #[test]
    fn steady_layers_match_closed_forms() {
        let zs: Vec<f64> = (0..=40).map(|i| i as f64 * 0.025).collect();
        let (g, nu) = (0.1, 0.1);
        for ty in [0.0, 0.02, 0.04] {
            let u = steady_layers(&[Layer::bingham(1.0, nu, ty)], g, 0.0, 1.0, &zs);
            let y0 = ty / g;
            for (&z, &v) in zs.iter().zip(&u) {
                let y = (z - 0.5).abs();
                let want = if y >= y0 { g / (2.0 * nu) * ((0.25 - y * y) - 2.0 * y0 * (0.5 - y)) } else { g / (2.0 * nu) * (0.5 - y0).powi(2) };
                assert!((v - want).abs() < 1e-6, "tau_y {ty} z {z}: {v} vs {want}");
            }
        }
        // A large regularisation exponent tends to the ideal law; a small one creeps in the plug.
        let ideal = steady_layers(&[Layer::bingham(1.0, nu, 0.02)], g, 0.0, 1.0, &[0.5])[0];
        let reg = |m: f64| steady_layers(&[Layer { m, ..Layer::bingham(1.0, nu, 0.02) }], g, 0.0, 1.0, &[0.5])[0];
        println!("plug 0.02: ideal {ideal:.5}, m=100 {:.5}, m=1e4 {:.5}", reg(100.0), reg(1e4));
        assert!((reg(1e4) - ideal).abs() < 2e-3 * ideal && reg(100.0) > 1.03 * ideal);
        // Steady limit of the transient.
        for &z in &zs {
            assert!((newtonian_transient(z, 1e3, g, nu, 0.0, 1.0) - g / (2.0 * nu) * z * (1.0 - z)).abs() < 1e-9);
        }
    }
}
