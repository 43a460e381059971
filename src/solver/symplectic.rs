//! Symplectic position-Verlet predictor–corrector (spec §3.6, StepAlgorithm 2), as in
//! DualSPHysics `ComputeSymplecticPre` / `ComputeSymplecticCorr`. The density corrector is
//! ρ^{n+1} = ρ^n·(2−ε)/(2+ε), ε = −((dρ/dt)^{n+½}/ρ^{n+½})·dt.
//!
//! B.J. Leimkuhler, S. Reich, R.D. Skeel, "Integration methods for molecular dynamics", in
//! Mathematical Approaches to Biomolecular Structure and Dynamics, IMA 82 (1996) 161–185;
//! as used in SPH by Monaghan (2005) and DualSPHysics (Crespo et al. 2015).

use rayon::prelude::*;

use super::dbc::clamp_rho;
use super::exclusion::Limits;
use super::{Group, ROWS};

/// Predictor: keeps x^n, v^n, ρ^n in the `_m` arrays and moves the group to n+½. No shifting.
pub fn predictor_fluid(g: &mut Group, dt: f64, gravity: [f64; 3], lim: &Limits, d3: bool) {
    let dt05 = 0.5 * dt;
    g.rows(ROWS).into_par_iter().for_each(|mut g| for i in 0..g.len() {
        g.pos_m[i] = g.pos[i];
        g.vel_m[i] = g.vel[i];
        g.rho_m[i] = g.rho[i];
        let a = g.ace[i];
        let v = g.vel[i];
        let rnew = (g.rho[i] as f64 + dt05 * g.ar[i] as f64) as f32;
        let acc = [a[0] as f64 + gravity[0], a[1] as f64 + gravity[1], a[2] as f64 + gravity[2]];
        let vnew = [
            (v[0] as f64 + acc[0] * dt05) as f32,
            if d3 { (v[1] as f64 + acc[1] * dt05) as f32 } else { 0.0 },
            (v[2] as f64 + acc[2] * dt05) as f32,
        ];
        let dx = [v[0] as f64 * dt05, if d3 { v[1] as f64 * dt05 } else { 0.0 }, v[2] as f64 * dt05];
        let p0 = g.pos[i];
        g.commit(i, [p0[0] + dx[0], p0[1] + dx[1], p0[2] + dx[2]], vnew, rnew, dx, lim);
    });
}

/// The walls' density at n+½ (DBC continuity); slip-mode mDBC walls hold theirs.
pub fn predictor_bound(g: &mut Group, dt: f64, rho0: f32) {
    let dt05 = 0.5 * dt;
    for i in 0..g.len() {
        g.rho_m[i] = g.rho[i];
        if !held(g, i) {
            g.rho[i] = clamp_rho((g.rho[i] as f64 + dt05 * g.ar[i] as f64) as f32, rho0);
        }
    }
}

/// A slip-mode mDBC wall particle: its density is the correction's, not integrated.
fn held(g: &Group, i: usize) -> bool {
    g.mode.get(i).is_some_and(|&m| m != super::mdbc::MODE_DBC)
}

/// Corrector from the kept n state with the forces at n+½ (and the shifting displacement).
pub fn corrector_fluid(g: &mut Group, dt: f64, gravity: [f64; 3], shift: Option<&[[f32; 4]]>, lim: &Limits, d3: bool) {
    let dt05 = 0.5 * dt;
    g.rows(ROWS).into_par_iter().for_each(|mut g| for i in 0..g.len() {
        let eps = -(g.ar[i] as f64 / g.rho[i] as f64) * dt;
        let rnew = (g.rho_m[i] as f64 * (2.0 - eps) / (2.0 + eps)) as f32;
        let a = g.ace[i];
        let acc = [a[0] as f64 + gravity[0], a[1] as f64 + gravity[1], a[2] as f64 + gravity[2]];
        let vp = g.vel_m[i];
        let vnew = [
            (vp[0] as f64 + acc[0] * dt) as f32,
            if d3 { (vp[1] as f64 + acc[1] * dt) as f32 } else { 0.0 },
            (vp[2] as f64 + acc[2] * dt) as f32,
        ];
        let mut dx = [
            (vp[0] as f64 + vnew[0] as f64) * dt05,
            if d3 { (vp[1] as f64 + vnew[1] as f64) * dt05 } else { 0.0 },
            (vp[2] as f64 + vnew[2] as f64) * dt05,
        ];
        if let Some(s) = shift {
            for k in 0..3 {
                if k != 1 || d3 {
                    dx[k] += s[g.start + i][k] as f64;
                }
            }
        }
        let p0 = g.pos_m[i];
        g.commit(i, [p0[0] + dx[0], p0[1] + dx[1], p0[2] + dx[2]], vnew, rnew, dx, lim);
    });
}

/// The walls' density at n+1; slip-mode mDBC walls go back to the predictor's correction
/// (the corrector's served its interaction only, as in DualSPHysics v5.4).
pub fn corrector_bound(g: &mut Group, dt: f64, rho0: f32) {
    for i in 0..g.len() {
        if held(g, i) {
            g.rho[i] = g.rho_m[i];
            continue;
        }
        let eps = -(g.ar[i] as f64 / g.rho[i] as f64) * dt;
        let rnew = (g.rho_m[i] as f64 * (2.0 - eps) / (2.0 + eps)) as f32;
        g.rho[i] = clamp_rho(rnew, rho0);
    }
}
