//! `<special><accinputs>`: an acceleration imposed on the fluid of some mks, as in a tank
//! that is shaken or spun without moving its walls (DualSPHysics' JDsAccInput, v5.4; facts
//! read off JDsAccInput.cpp and JLinearValue.cpp):
//!
//! - a table of time, linear acceleration a and angular acceleration α (inline or a file)
//!   is interpolated linearly, held before the first and after the last row;
//! - the angular velocity ω (and a linear velocity u) come from the table by the rectangle
//!   rule on its rows: u_k = u_{k−1} + a_k (t_k − t_{k−1}), u_0 = 0, then interpolated;
//! - within [start, end], before the particle interactions of each step (time = the step's
//!   start), each selected particle's acceleration starts from a (minus gravity when
//!   globalgravity is 0) plus, when α ≠ 0, α × d + ω × (ω × d) + a Coriolis term, with d the
//!   position relative to acccentre. The Coriolis term is DualSPHysics' as coded:
//!   (2ω_y v_z − 2ω_z (v_y − u_y), 2ω_z v_x − 2ω_x (v_z − u_z), 2ω_x v_y − 2ω_y (v_x − u_x)).
//!
//! The method: S.M. Longshaw, B.D. Rogers, "Automotive fuel cell sloshing under temporally
//! and spatially varying high acceleration using GPU-based Smoothed Particle Hydrodynamics
//! (SPH)", Adv. Eng. Softw. 83 (2015) 31–44 (the reference DualSPHysics prints for it).
//! A case without `<accinputs>` has none of these and pays nothing for them.

use std::path::{Path, PathBuf};

use anyhow::{bail, Result};

use crate::case::special::{AccInput as AccInputDef, AccTable};
use crate::motion::datafile;
use crate::particles::IdRanges;

#[derive(Debug, Clone)]
pub struct AccInput {
    /// The fluid blocks it acts on.
    pub ids: IdRanges,
    pub mkfluid: Vec<u16>,
    pub start: f64,
    pub end: f64,
    pub centre: [f64; 3],
    pub global_gravity: bool,
    pub file: Option<PathBuf>,
    times: Vec<f64>,
    /// Per row: linear then angular acceleration.
    acc: Vec<[f64; 6]>,
    /// Per row: linear then angular velocity, integrated from `acc`.
    vel: Vec<[f64; 6]>,
}

/// JLinearValue::GetValue3d3d at `t`.
fn interp(times: &[f64], v: &[[f64; 6]], t: f64) -> [f64; 6] {
    let n = times.len();
    let next = times.partition_point(|&x| x < t).clamp(1, n - 1);
    let pre = next - 1;
    let span = times[next] - times[pre];
    let f = if span != 0.0 { ((t - times[pre]) / span).clamp(0.0, 1.0) } else { 0.0 };
    if f == 0.0 {
        v[pre]
    } else if f >= 1.0 {
        v[next]
    } else {
        std::array::from_fn(|k| (v[next][k] - v[pre][k]) * f + v[pre][k])
    }
}

impl AccInput {
    /// `ids`: the Idp ranges of the fluid blocks of the input's mks; `dir`: the case's folder.
    pub fn new(def: &AccInputDef, ids: IdRanges, dir: &Path) -> Result<AccInput> {
        let (rows, file): (Vec<[f64; 7]>, Option<PathBuf>) = match &def.table {
            AccTable::Inline(r) => (r.clone(), None),
            AccTable::File(f, at) => {
                let path = datafile::resolve(dir, f);
                let (times, g) = datafile::read_triples(&path, 7, 0, &[[1, 2, 3], [4, 5, 6]]).map_err(|e| anyhow::anyhow!("{at}: {e:#}"))?;
                let r = times.iter().enumerate().map(|(i, &t)| [t, g[0][i].x, g[0][i].y, g[0][i].z, g[1][i].x, g[1][i].y, g[1][i].z]).collect();
                (r, Some(path))
            }
        };
        if rows.len() < 2 {
            bail!("an <accinput> table needs at least two rows");
        }
        let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let acc: Vec<[f64; 6]> = rows.iter().map(|r| std::array::from_fn(|k| r[k + 1])).collect();
        let mut vel = vec![[0.0; 6]; rows.len()];
        for k in 1..rows.len() {
            let dt = times[k] - times[k - 1];
            vel[k] = std::array::from_fn(|c| vel[k - 1][c] + acc[k][c] * dt);
        }
        Ok(AccInput { ids, mkfluid: def.mkfluid.clone(), start: def.start, end: def.end, centre: def.centre.to_array(), global_gravity: def.global_gravity, file, times, acc, vel })
    }

    /// Adds the input's acceleration at time `t` to `ace` of the selected particles.
    pub fn apply(&self, t: f64, gravity: [f64; 3], idp: &[u32], pos: &[[f64; 3]], vel: &[[f32; 3]], ace: &mut [[f32; 3]]) {
        if !(self.start <= t && t <= self.end) {
            return;
        }
        let a = interp(&self.times, &self.acc, t);
        let w = interp(&self.times, &self.vel, t);
        let (al, aa) = ([a[0], a[1], a[2]], [a[3], a[4], a[5]]);
        let (ul, om) = ([w[0], w[1], w[2]], [w[3], w[4], w[5]]);
        let angular = aa.iter().any(|&x| x != 0.0);
        let c = self.centre;
        for i in 0..idp.len() {
            if !self.ids.contains(idp[i]) {
                continue;
            }
            let mut x = al;
            if !self.global_gravity {
                for k in 0..3 {
                    x[k] -= gravity[k];
                }
            }
            if angular {
                let d = [pos[i][0] - c[0], pos[i][1] - c[1], pos[i][2] - c[2]];
                let v = vel[i].map(f64::from);
                x[0] += aa[1] * d[2] - aa[2] * d[1];
                x[1] += aa[2] * d[0] - aa[0] * d[2];
                x[2] += aa[0] * d[1] - aa[1] * d[0];
                let inner = [om[1] * d[2] - om[2] * d[1], om[2] * d[0] - om[0] * d[2], om[0] * d[1] - om[1] * d[0]];
                x[0] += om[1] * inner[2] - om[2] * inner[1];
                x[1] += om[2] * inner[0] - om[0] * inner[2];
                x[2] += om[0] * inner[1] - om[1] * inner[0];
                x[0] += 2.0 * om[1] * v[2] - 2.0 * om[2] * (v[1] - ul[1]);
                x[1] += 2.0 * om[2] * v[0] - 2.0 * om[0] * (v[2] - ul[2]);
                x[2] += 2.0 * om[0] * v[1] - 2.0 * om[1] * (v[0] - ul[0]);
            }
            // DualSPHysics starts the particle's sum from this value in single precision.
            for k in 0..3 {
                ace[i][k] += x[k] as f32;
            }
        }
    }

    /// Run.out lines, as DualSPHysics' JDsAccInputMk::GetConfig prints them.
    pub fn describe(&self, idx: usize) -> Vec<String> {
        let mks = self.mkfluid.iter().map(u16::to_string).collect::<Vec<_>>().join(",");
        let mut l = vec![format!("Input_{idx} (mkfluid:{mks})")];
        if let Some(f) = &self.file {
            l.push(format!("  Data file.....: {}", f.display()));
        }
        // DualSPHysics' DoublexStr: "MAX" for no end, otherwise %f.
        let end = if self.end == f64::MAX { "MAX".to_string() } else { format!("{:.6}", self.end) };
        l.push(format!("  Time interval.: {} - {end} [s]", crate::output::format::g(self.start, 6)));
        l.push(format!("  Global gravity: {}", if self.global_gravity { "True" } else { "False" }));
        l.push(format!("  Acc center....: ({},{},{}) [m]", self.centre[0], self.centre[1], self.centre[2]));
        l
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(rows: Vec<[f64; 7]>, gg: bool) -> AccInput {
        let def = AccInputDef { mkfluid: vec![0], start: 0.0, end: f64::MAX, centre: glam::DVec3::ZERO, global_gravity: gg, table: AccTable::Inline(rows) };
        AccInput::new(&def, IdRanges(vec![(10, 20)]), Path::new(".")).unwrap()
    }

    #[test]
    fn linear_acceleration_and_gravity() {
        let a = input(vec![[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 2.0, 0.0, 4.0, 0.0, 0.0, 0.0], [3.0, 2.0, 0.0, 4.0, 0.0, 0.0, 0.0]], false);
        let mut ace = [[0.0f32; 3]; 2];
        a.apply(0.5, [0.0, 0.0, -9.81], &[5, 12], &[[0.0; 3]; 2], &[[0.0; 3]; 2], &mut ace);
        println!("t=0.5: {:?}", ace);
        // Halfway up the ramp; gravity taken off; particle 5 is not selected.
        assert_eq!(ace[0], [0.0; 3]);
        assert_eq!(ace[1], [1.0, 0.0, (2.0 + 9.81) as f32]);
    }

    #[test]
    fn rigid_rotation_gives_the_centripetal_acceleration() {
        // α = 2 rad/s² about z from t = 0 to 1, then none: ω = 2 rad/s from then on.
        let a = input(vec![[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [9.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]], true);
        // Angular terms only while α ≠ 0: at t = 0.5, α = 1, ω = 1 (interpolated from 0 and 2).
        let mut ace = [[0.0f32; 3]];
        a.apply(0.5, [0.0; 3], &[15], &[[1.0, 0.0, 0.0]], &[[0.0, 0.0, 0.0]], &mut ace);
        println!("t=0.5 at (1,0,0): {:?}", ace[0]);
        // α × d = (0, 1, 0); ω × (ω × d) = (−1, 0, 0).
        assert!((ace[0][0] + 1.0).abs() < 1e-6 && (ace[0][1] - 1.0).abs() < 1e-6 && ace[0][2] == 0.0);
        let mut ace = [[0.0f32; 3]];
        a.apply(5.0, [0.0; 3], &[15], &[[1.0, 0.0, 0.0]], &[[0.0, 0.0, 0.0]], &mut ace);
        assert_eq!(ace[0], [0.0; 3], "no angular terms where α = 0 (DualSPHysics' rule)");
    }
}
