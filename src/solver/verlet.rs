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

/// The step's constants.
#[derive(Clone, Copy)]
struct Step {
    dt: f64,
    dt205: f64,
    /// 2dt, or dt on an Euler step.
    dtv: f64,
    euler: bool,
    gravity: [f64; 3],
    d3: bool,
}

impl Step {
    fn new(dt: f64, euler: bool, gravity: [f64; 3], d3: bool) -> Step {
        Step { dt, dt205: 0.5 * dt * dt, dtv: if euler { dt } else { 2.0 * dt }, euler, gravity, d3 }
    }

    /// The displacement of a particle moving at `v` with acceleration `a` (gravity excluded).
    #[inline(always)]
    fn displacement(&self, v: [f32; 3], a: [f32; 3], shift: Option<[f32; 4]>) -> [f64; 3] {
        let (dt, dt205, g) = (self.dt, self.dt205, self.gravity);
        let acc = [a[0] as f64 + g[0], a[1] as f64 + g[1], a[2] as f64 + g[2]];
        let mut dx = [v[0] as f64 * dt + acc[0] * dt205, v[1] as f64 * dt + acc[1] * dt205, v[2] as f64 * dt + acc[2] * dt205];
        if let Some(s) = shift {
            for k in 0..3 {
                dx[k] += s[k] as f64;
            }
        }
        if !self.d3 {
            dx[1] = 0.0;
        }
        dx
    }

    /// A particle's state after the step: position, velocity, density and the displacement.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn advance(&self, pos: [f64; 3], v: [f32; 3], rho: f32, vel_m: [f32; 3], rho_m: f32, a: [f32; 3], ar: f32, shift: Option<[f32; 4]>) -> ([f64; 3], [f32; 3], f32, [f64; 3]) {
        let (dtv, g) = (self.dtv, self.gravity);
        let acc = [a[0] as f64 + g[0], a[1] as f64 + g[1], a[2] as f64 + g[2]];
        let (vbase, rbase) = if self.euler { (v, rho) } else { (vel_m, rho_m) };
        let rnew = (rbase as f64 + dtv * ar as f64) as f32;
        let dx = self.displacement(v, a, shift);
        let vnew = [
            (vbase[0] as f64 + acc[0] * dtv) as f32,
            if self.d3 { (vbase[1] as f64 + acc[1] * dtv) as f32 } else { 0.0 },
            (vbase[2] as f64 + acc[2] * dtv) as f32,
        ];
        ([pos[0] + dx[0], pos[1] + dx[1], pos[2] + dx[2]], vnew, rnew, dx)
    }
}

/// The positions the last [`fluid`] update started from, x^{n+1} − dx with dx computed again
/// from v^n (in `vel_m` after the update), the accelerations and the shift: Verlet needs no
/// memory of x^n, so the solver keeps none (24 bytes per particle), and a step that diverged
/// gets them back this way for the diagnosis and the Part of the last good state. They are
/// within an ulp of the f64 positions the step started from (a Part stores f32).
pub fn start_positions(g: &Group, dt: f64, gravity: [f64; 3], shift: Option<&[[f32; 4]]>, d3: bool) -> Vec<[f64; 3]> {
    let st = Step::new(dt, false, gravity, d3);
    (0..g.len())
        .into_par_iter()
        .with_min_len(ROWS)
        .map(|i| {
            let (p, dx) = (g.pos[i], st.displacement(g.vel_m[i], g.ace[i], shift.map(|s| s[i])));
            [p[0] - dx[0], p[1] - dx[1], p[2] - dx[2]]
        })
        .collect()
}

/// Updates the fluid group in place (n−1 memory in `vel_m`/`rho_m`, which hold the state at n
/// afterwards); sets `motive`.
pub fn fluid(g: &mut Group, dt: f64, euler: bool, gravity: [f64; 3], shift: Option<&[[f32; 4]]>, lim: &Limits, d3: bool) {
    let st = Step::new(dt, euler, gravity, d3);
    g.rows(ROWS).into_par_iter().for_each(|mut g| for i in 0..g.len() {
        let v = g.vel[i];
        let (pos, vel, rho, dx) = st.advance(g.pos[i], v, g.rho[i], g.vel_m[i], g.rho_m[i], g.ace[i], g.ar[i], shift.map(|s| s[g.start + i]));
        g.vel_m[i] = v;
        g.rho_m[i] = g.rho[i];
        g.commit(i, pos, vel, rho, dx, lim);
    });
}

/// Boundary densities: same update, clamped to ≥ ρ0; velocity stays zero (fixed walls).
pub fn bound(g: &mut Group, dt: f64, euler: bool, rho0: f32) {
    let dtv = if euler { dt } else { 2.0 * dt };
    for i in 0..g.len() {
        let rbase = if euler { g.rho[i] } else { g.rho_m[i] };
        // Slip-mode mDBC walls hold their density (ComputeVelrhoBound: the older state).
        let held = g.mode.get(i).is_some_and(|&m| m != super::mdbc::MODE_DBC);
        let rnew = if held { rbase } else { clamp_rho((rbase as f64 + dtv * g.ar[i] as f64) as f32, rho0) };
        g.rho_m[i] = g.rho[i];
        g.rho[i] = rnew;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The positions a diverged step gets back are those it started from, to an ulp, with and
    /// without shifting, on Verlet and Euler steps; and the update itself is the textbook one.
    #[test]
    fn start_positions_give_back_the_step_start() {
        let n = 300;
        let mut g = Group {
            idp: (0..n as u32).collect(),
            pos: (0..n).map(|i| [0.1 + 0.003 * i as f64, 0.0, 0.2 + 0.001 * (i % 17) as f64]).collect(),
            vel: (0..n).map(|i| [0.5 - 0.01 * (i % 7) as f32, 0.0, -0.3 + 0.02 * (i % 5) as f32]).collect(),
            rho: vec![1000.0; n],
            ..Group::default()
        };
        g.resize_aux();
        g.vel_m.copy_from_slice(&g.vel);
        g.rho_m.copy_from_slice(&g.rho);
        for (i, a) in g.ace.iter_mut().enumerate() {
            *a = [3.0 * (i % 3) as f32, 0.0, -40.0 + (i % 11) as f32];
        }
        let shift: Vec<[f32; 4]> = (0..n).map(|i| [1e-5 * (i % 4) as f32, 0.0, -2e-5, 0.0]).collect();
        let lim = Limits { min: [-10.0; 3], max: [10.0; 3], rho_min: 700.0, rho_max: 1300.0, mov: 1.0, d3: false, periodic: [false; 3], speed_max: 1e3, rho_floor: 0.0 };
        let (dt, grav) = (1e-4, [0.0, 0.0, -9.81]);
        for (euler, sh) in [(false, None), (true, Some(&shift[..])), (false, Some(&shift[..]))] {
            let start = g.pos.clone();
            let v0 = g.vel.clone();
            fluid(&mut g, dt, euler, grav, sh, &lim, false);
            let back = start_positions(&g, dt, grav, sh, false);
            let worst = (0..n).map(|i| (0..3).map(|k| (back[i][k] - start[i][k]).abs()).fold(0.0, f64::max)).fold(0.0, f64::max);
            println!("euler {euler}, shift {}: largest difference {worst:e} m", sh.is_some());
            assert!(worst <= 2.0 * f64::EPSILON, "{worst}");
            let i = 5;
            let a = [g.ace[i][0] as f64, -9.81 + g.ace[i][2] as f64];
            let expect = start[i][0] + v0[i][0] as f64 * dt + 0.5 * a[0] * dt * dt + sh.map_or(0.0, |s| s[i][0] as f64);
            assert!((g.pos[i][0] - expect).abs() < 1e-15, "{} against {expect}", g.pos[i][0]);
            assert_eq!(g.vel_m[i], v0[i], "v^n kept for the next step");
        }
    }
}
