//! Imposed boundary motion applied to the moving particles (spec §1.4, §3.4), as DualSPHysics'
//! `JSphCpu::RunMotion` does it: after each step, every particle of a moving object takes its
//! object's motion over [t, t+dt] and the velocity that motion implies over the step — the
//! displacement over dt for a translation (`MoveLinBound`), each particle's own displacement
//! over dt for a rotation (`MoveMatBound`). So the interaction of the next step sees the walls
//! at x(t+dt) moving with their mean velocity of the last step. In 2D, y is left unchanged.
//!
//! An object that does not move in a step (a `wait`, or after its motion ends) has velocity 0:
//! DualSPHysics zeroes every boundary velocity in the update (ComputeVelrhoBound,
//! ComputeSymplecticCorr) and RunMotion then sets only the moving ones.

use anyhow::{bail, Result};
use glam::DVec3;

use super::exclusion::Limits;
use super::Group;
use crate::motion::{MotionSystem, StepMove};
use crate::scene::SceneMotion;

pub struct Moving {
    sys: MotionSystem,
    /// Moving blocks: first id, count, objreal ref.
    blocks: Vec<(u32, u32, u32)>,
    d3: bool,
}

impl Moving {
    pub fn new(sm: &SceneMotion, d3: bool) -> Result<Moving> {
        Ok(Moving { sys: MotionSystem::new(&sm.motion, &sm.dir)?, blocks: sm.blocks.clone(), d3 })
    }

    /// Brings the motion's own state (active movements, phases, velocities) to `time` without
    /// moving particles: a restart's particles are already where the motion put them
    /// (DualSPHysics' JMotion::ResetTime replays the motion from 0 the same way).
    pub fn skip_to(&mut self, time: f64) {
        if time > 0.0 {
            self.sys.step(0.0, time);
        }
    }

    fn object_of(&self, id: u32) -> Option<u32> {
        self.blocks.iter().find(|b| id >= b.0 && id - b.0 < b.1).map(|b| b.2)
    }

    /// Moves the particles of `bd` by the motion of [t, t+dt]; a moving particle that leaves
    /// the domain stops the run (DualSPHysics aborts when boundary particles are excluded).
    pub fn apply(&mut self, t: f64, dt: f64, bd: &mut Group, lim: &Limits) -> Result<()> {
        let moves = self.sys.step(t, dt);
        for i in 0..bd.len() {
            let id = bd.idp[i];
            let Some(obj) = self.object_of(id) else { continue };
            let p = DVec3::from_array(bd.pos[i]);
            let mut d = match moves.iter().find(|m| m.0 == obj) {
                None => DVec3::ZERO,
                Some((_, StepMove::Linear(d))) => *d,
                Some((_, StepMove::Matrix(m))) => {
                    // mDBC: the ghost node turns with the wall (JSphCpu::MoveMatBound).
                    if let Some(n) = bd.nor.get_mut(i) {
                        let g = m.transform_point3(p + DVec3::from_array(n.map(f64::from))) - m.transform_point3(p);
                        *n = [g.x as f32, if self.d3 { g.y as f32 } else { 0.0 }, g.z as f32];
                    }
                    m.transform_point3(p) - p
                }
            };
            if !self.d3 {
                d.y = 0.0;
            }
            let q = (p + d).to_array();
            let v = d / dt;
            bd.pos[i] = q;
            bd.vel[i] = [v.x as f32, v.y as f32, v.z as f32];
            if lim.outside(q) {
                bail!(
                    "moving boundary particle id {id} (objreal ref {obj}) left the simulation domain at t={:.6} s: position ({}, {}, {}); enlarge <simulationdomain>",
                    t + dt,
                    q[0],
                    q[1],
                    q[2]
                );
            }
        }
        Ok(())
    }
}
