//! `<special><initialize><fluidvelocity>`: the velocity the solver gives fluid particles
//! before the first step (not on a restart), as DualSPHysics' JDsInitializeOp_FluidVel does
//! (v5.4, facts read off JDsInitialize.cpp): v = |v(z)|·direction/|direction| for the fluid of
//! the listed mks (all without a list) inside onlypos, with |v(z)| uniform, linear through
//! (z, v) and (z2, v2), or the parabola through three points — in single precision, as there.
//! And `<boundnormal_set>` (JDsInitializeOp_BoundNormalSet): the mDBC normal of the boundary
//! particles of the listed mkbounds inside onlypos, as given.

use crate::case::special::{BoundNormalInit, FluidVelocityInit, VelocityProfile};
use crate::particles::{IdRanges, ParticleSet};

#[derive(Debug, Clone)]
pub struct InitVelocity {
    /// The selected fluid blocks.
    pub ids: IdRanges,
    dir: [f32; 3],
    /// |v| = a·z² + b·z + c.
    abc: [f32; 3],
    onlypos: Option<([f64; 3], [f64; 3])>,
    pub text: String,
}

/// The inverse of a 3×3 matrix by its adjugate (fmath::InverseMatrix3x3), in f32.
fn inverse3(m: [[f32; 3]; 3]) -> [[f32; 3]; 3] {
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    let c = |r0: usize, c0: usize, r1: usize, c1: usize| m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
    let adj = [
        [c(1, 1, 2, 2), -c(0, 1, 2, 2), c(0, 1, 1, 2)],
        [-c(1, 0, 2, 2), c(0, 0, 2, 2), -c(0, 0, 1, 2)],
        [c(1, 0, 2, 1), -c(0, 0, 2, 1), c(0, 0, 1, 1)],
    ];
    adj.map(|r| r.map(|x| x / det))
}

impl InitVelocity {
    pub fn new(def: &FluidVelocityInit, ps: &ParticleSet) -> InitVelocity {
        let ids = ps.fluid_ids(|m| def.mkfluid.as_ref().is_none_or(|l| l.contains(&m)));
        let d = def.direction.as_vec3();
        let len = d.length();
        let dir = if len > 0.0 { (d / len).to_array() } else { [0.0; 3] };
        let (abc, text) = match def.profile {
            VelocityProfile::Uniform(v) => ([0.0, 0.0, v as f32], format!("Constant velocity: {v}")),
            VelocityProfile::Linear { v, v2, z, z2 } => {
                let m = (v2 as f32 - v as f32) / (z2 as f32 - z as f32);
                ([0.0, m, v as f32 - m * z as f32], format!("Linear velocity: {v}(z={z}), {v2}(z={z2})"))
            }
            VelocityProfile::Parabolic { v, z } => {
                let z = z.map(|x| x as f32);
                let inv = inverse3([[z[0] * z[0], z[0], 1.0], [z[1] * z[1], z[1], 1.0], [z[2] * z[2], z[2], 1.0]]);
                let v32 = v.map(|x| x as f32);
                let row = |r: [f32; 3]| r[0] * v32[0] + r[1] * v32[1] + r[2] * v32[2];
                ([row(inv[0]), row(inv[1]), row(inv[2])], format!("Parabolic velocity: {}(z={}), {}(z={}), {}(z={})", v[0], z[0], v[1], z[1], v[2], z[2]))
            }
        };
        let mks = def.mkfluid.as_ref().map_or("ALL".to_string(), |l| l.iter().map(u16::to_string).collect::<Vec<_>>().join(","));
        InitVelocity { ids, dir, abc, onlypos: def.onlypos.map(|(a, b)| (a.to_array(), b.to_array())), text: format!("FluidVelocity  MkFluid: {mks}  {text}") }
    }

    /// Sets the velocity of the selected particles of a fluid group (and its Verlet copy).
    pub fn apply(&self, idp: &[u32], pos: &[[f64; 3]], vel: &mut [[f32; 3]], vel_m: &mut [[f32; 3]]) {
        for i in 0..idp.len() {
            if !self.ids.contains(idp[i]) {
                continue;
            }
            if let Some((lo, hi)) = self.onlypos {
                if !(0..3).all(|k| lo[k] <= pos[i][k] && pos[i][k] <= hi[k]) {
                    continue;
                }
            }
            let z = pos[i][2] as f32;
            let [a, b, c] = self.abc;
            let v = a * z * z + b * z + c;
            vel[i] = self.dir.map(|d| d * v);
            vel_m[i] = vel[i];
        }
    }
}

/// The normals of the boundary particles `idp` at `pos` (to the wall's surface): the case
/// file's (`given`, indexed by id; zero where it has none) with the `<boundnormal_set>`s
/// applied in order, as JSph::ConfigBoundNormals takes them.
pub fn bound_normals(given: &[[f32; 3]], sets: &[InitNormal], idp: &[u32], pos: &[[f64; 3]]) -> Vec<[f32; 3]> {
    let mut nor: Vec<[f32; 3]> = idp.iter().map(|&id| given.get(id as usize).copied().unwrap_or([0.0; 3])).collect();
    for s in sets {
        s.apply(idp, pos, &mut nor);
    }
    nor
}

/// `<boundnormal_set>` resolved to the particles' ids.
#[derive(Debug, Clone)]
pub struct InitNormal {
    pub ids: IdRanges,
    normal: [f32; 3],
    onlypos: Option<([f64; 3], [f64; 3])>,
    pub text: String,
}

impl InitNormal {
    pub fn new(def: &BoundNormalInit, ps: &ParticleSet) -> InitNormal {
        let ids = ps.blocks.bound_ids(|m| def.mkbound.as_ref().is_none_or(|l| l.contains(&m)));
        let n = def.normal.as_vec3().to_array();
        let mks = def.mkbound.as_ref().map_or("ALL".to_string(), |l| l.iter().map(u16::to_string).collect::<Vec<_>>().join(","));
        InitNormal { ids, normal: n, onlypos: def.onlypos.map(|(a, b)| (a.to_array(), b.to_array())), text: format!("BoundNormalSet  MkBound: {mks}  Normal: ({},{},{})", n[0], n[1], n[2]) }
    }

    /// Sets the normal of the selected particles of a boundary group.
    pub fn apply(&self, idp: &[u32], pos: &[[f64; 3]], nor: &mut [[f32; 3]]) {
        for i in 0..idp.len() {
            let inside = self.onlypos.is_none_or(|(lo, hi)| (0..3).all(|k| lo[k] <= pos[i][k] && pos[i][k] <= hi[k]));
            if self.ids.contains(idp[i]) && inside {
                nor[i] = self.normal;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn profiles_pass_through_their_points() {
        let inv = inverse3([[4.0, 2.0, 1.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]]);
        // v = z² through (2, 4), (0, 0), (1, 1): (a, b, c) = inverse · (4, 0, 1).
        let abc: Vec<f32> = (0..3).map(|k| inv[k][0] * 4.0 + inv[k][1] * 0.0 + inv[k][2] * 1.0).collect();
        assert!((abc[0] - 1.0).abs() < 1e-6 && abc[1].abs() < 1e-6 && abc[2].abs() < 1e-6, "{abc:?}");
        let ps = ParticleSet::default();
        let def = FluidVelocityInit { mkfluid: None, direction: DVec3::new(3.0, 0.0, 4.0), profile: VelocityProfile::Linear { v: 1.0, v2: 3.0, z: 0.0, z2: 1.0 }, onlypos: None };
        let mut iv = InitVelocity::new(&def, &ps);
        iv.ids = IdRanges(vec![(0, 10)]);
        let (mut v, mut vm) = (vec![[9.0f32; 3]; 2], vec![[9.0f32; 3]; 2]);
        iv.apply(&[1, 20], &[[0.0, 0.0, 0.5], [0.0; 3]], &mut v, &mut vm);
        println!("linear 1→3 over z 0→1 at z = 0.5 along (0.6, 0, 0.8): {:?}", v[0]);
        assert!((v[0][0] - 1.2).abs() < 1e-6 && (v[0][2] - 1.6).abs() < 1e-6 && vm[0] == v[0]);
        assert_eq!(v[1], [9.0; 3], "particle 20 is not selected");
    }
}
