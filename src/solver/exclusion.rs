//! Exclusion of fluid particles (spec §3.6, §5.5 `Motive`): out of the simulation domain
//! (1), density outside [RhopOutMin, RhopOutMax] (2), or a displacement in one step larger
//! than the neighbour search can follow (3). Non-finite values are not excluded but stop the
//! run (see `Solver::check_finite`): they mean the simulation has blown up.

use crate::io::partdata::{MOTIVE_DENSITY, MOTIVE_MOVEMENT, MOTIVE_POSITION};

/// Marker for a particle whose position or density is NaN or infinite (stops the run).
pub const NOT_FINITE: u8 = 255;

#[derive(Debug, Clone, Copy)]
pub struct Limits {
    pub min: [f64; 3],
    pub max: [f64; 3],
    pub rho_min: f32,
    pub rho_max: f32,
    /// Largest displacement per step per axis.
    pub mov: f64,
    pub d3: bool,
    /// Periodic axes: no exclusion by position across them (the particle is wrapped).
    pub periodic: [bool; 3],
}

impl Limits {
    /// Outside the domain on a non-periodic axis; half-open like DualSPHysics: a particle
    /// exactly on the maximum is out.
    #[inline]
    pub fn outside(&self, p: [f64; 3]) -> bool {
        (0..3).any(|k| !((k == 1 && !self.d3) || self.periodic[k]) && !(p[k] >= self.min[k] && p[k] < self.max[k]))
    }

    /// 0 = keep, [`NOT_FINITE`] = blown up, else the motive.
    #[inline]
    pub fn motive(&self, p: [f64; 3], dx: [f64; 3], rho: f32) -> u8 {
        if !(p[0].is_finite() && p[1].is_finite() && p[2].is_finite() && rho.is_finite()) {
            return NOT_FINITE;
        }
        if dx[0].abs() > self.mov || dx[1].abs() > self.mov || dx[2].abs() > self.mov {
            return MOTIVE_MOVEMENT;
        }
        if self.outside(p) {
            return MOTIVE_POSITION;
        }
        if !(rho >= self.rho_min && rho <= self.rho_max) {
            return MOTIVE_DENSITY;
        }
        0
    }
}

/// An excluded particle as it goes into PartOut.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutParticle {
    pub idp: u32,
    pub pos: [f64; 3],
    pub vel: [f32; 3],
    pub rho: f32,
    pub motive: u8,
}
