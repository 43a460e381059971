//! Verlet time integration (spec §3.6, StepAlgorithm 1), as in DualSPHysics
//! `ComputeVerletVarsFluid` / `ComputeVelrhopBound`:
//! v^{n+1} = v^{n−1} + 2dt·(a^n+g), ρ^{n+1} = ρ^{n−1} + 2dt·(dρ/dt)^n,
//! x^{n+1} = x^n + dt·v^n + ½dt²·(a^n+g) (+ shifting); every `VerletSteps`-th step an Euler
//! step (v^{n+1} = v^n + dt·(a^n+g), ρ^{n+1} = ρ^n + dt·(dρ/dt)^n) re-couples the two
//! leapfrog sequences.
//!
//! L. Verlet, "Computer experiments on classical fluids. I.", Phys. Rev. 159 (1967) 98–103.

use rayon::prelude::*;

use super::dbc::clamp_rho;
use super::exclusion::Limits;
use super::{Group, ROWS};

/// Updates the fluid group in place (n−1 memory in `vel_m`/`rho_m`, which hold the state at n
/// afterwards, with `pos_m`); sets `motive`.
pub fn fluid(g: &mut Group, dt: f64, euler: bool, gravity: [f64; 3], shift: Option<&[[f32; 4]]>, lim: &Limits, d3: bool) {
    let dt205 = 0.5 * dt * dt;
    let dtv = if euler { dt } else { 2.0 * dt };
    g.rows(ROWS).into_par_iter().for_each(|mut g| for i in 0..g.len() {
        let a = g.ace[i];
        let acc = [a[0] as f64 + gravity[0], a[1] as f64 + gravity[1], a[2] as f64 + gravity[2]];
        let v = g.vel[i];
        let (vbase, rbase) = if euler { (v, g.rho[i]) } else { (g.vel_m[i], g.rho_m[i]) };
        let rnew = (rbase as f64 + dtv * g.ar[i] as f64) as f32;
        let mut dx = [v[0] as f64 * dt + acc[0] * dt205, v[1] as f64 * dt + acc[1] * dt205, v[2] as f64 * dt + acc[2] * dt205];
        if let Some(s) = shift {
            for k in 0..3 {
                dx[k] += s[g.start + i][k] as f64;
            }
        }
        if !d3 {
            dx[1] = 0.0;
        }
        let vnew = [
            (vbase[0] as f64 + acc[0] * dtv) as f32,
            if d3 { (vbase[1] as f64 + acc[1] * dtv) as f32 } else { 0.0 },
            (vbase[2] as f64 + acc[2] * dtv) as f32,
        ];
        g.vel_m[i] = v;
        g.rho_m[i] = g.rho[i];
        let p0 = g.pos[i];
        // Only for a step that fails its checks (`Solver::undo`): the position it started
        // from. (Writing the new position to `pos_m` and swapping the buffers would save a
        // store, but changes which buffers the sorts' scratch rotates through, and with it
        // the allocation figure the Parts record.)
        g.pos_m[i] = p0;
        g.commit(i, [p0[0] + dx[0], p0[1] + dx[1], p0[2] + dx[2]], vnew, rnew, dx, lim);
    });
}

/// Boundary densities: same update, clamped to ≥ ρ0; velocity stays zero (fixed walls).
pub fn bound(g: &mut Group, dt: f64, euler: bool, rho0: f32) {
    let dtv = if euler { dt } else { 2.0 * dt };
    for i in 0..g.len() {
        let rbase = if euler { g.rho[i] } else { g.rho_m[i] };
        let rnew = (rbase as f64 + dtv * g.ar[i] as f64) as f32;
        g.rho_m[i] = g.rho[i];
        g.rho[i] = clamp_rho(rnew, rho0);
    }
}
