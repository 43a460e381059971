//! PartVTK's `-vars:+vor`: the vorticity of each selected particle,
//! ω_a = Σ_b (m_b/ρ_a) (v_a − v_b) × ∇_a W_ab, the SPH curl of the velocity
//! (J.J. Monaghan, "Smoothed particle hydrodynamics", Rep. Prog. Phys. 68 (2005) 1703, §2.3),
//! summed over every particle of the Part within 2h (whatever -onlytype selects), with
//! m_b = MassBound or MassFluid by type and the Wendland kernel whatever kernel the run used.
//! That is what the real PartVTK v5.4.266 computes (its log: "ConfigForces> Kernel:Wendland
//! Dinter:2h"): its `Vor` values of the 2D and 3D dam-break reference runs are reproduced to
//! float precision (`compat-tests/tests/post_tools.rs`). Note the volume is m_b/ρ_a, not
//! m_b/ρ_b.

use rayon::prelude::*;

use super::measure::Grid;
use super::{Classifier, Kind};
use crate::io::partdata::PartData;
use crate::solver::kernel::{Kernel, Wendland};

/// The vorticity of the particles `rows` of `part`.
pub fn vorticity(part: &PartData, cls: &Classifier, rows: &[usize]) -> Vec<[f32; 3]> {
    let hd = &part.header;
    // The solver's Wendland, with DualSPHysics' rounded constants (the exact ones put the
    // values 4e-6 off in 2D).
    let kernel = Wendland::new(hd.h, !hd.data2d);
    let all: Vec<usize> = (0..part.npok()).collect();
    let radius = 2.0 * hd.h;
    let grid = Grid::new(&part.pos, &all, radius);
    let mass = |id: u32| if cls.kind(id) == Kind::Fluid { hd.mass_fluid } else { hd.mass_bound };
    rows.par_iter()
        .map(|&a| {
            let pa = part.pos[a];
            let va = part.vel[a].map(f64::from);
            let mut w = [0.0f64; 3];
            grid.around(&pa, |b| {
                if b == a {
                    return;
                }
                let r = [pa[0] - part.pos[b][0], pa[1] - part.pos[b][1], pa[2] - part.pos[b][2]];
                let rr = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
                if rr >= radius || rr < 1e-18 {
                    return;
                }
                let f = mass(part.idp[b]) * f64::from(kernel.fac((rr * rr) as f32));
                let g = r.map(|x| f * x);
                let dv = [va[0] - f64::from(part.vel[b][0]), va[1] - f64::from(part.vel[b][1]), va[2] - f64::from(part.vel[b][2])];
                w[0] += dv[1] * g[2] - dv[2] * g[1];
                w[1] += dv[2] * g[0] - dv[0] * g[2];
                w[2] += dv[0] * g[1] - dv[1] * g[0];
            });
            let inv = 1.0 / f64::from(part.rhop[a]);
            w.map(|x| (x * inv) as f32)
        })
        .collect()
}
