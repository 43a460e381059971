//! Coulomb friction of a slide on its bed: rsph's extension of the multiphase HBP solver,
//! not in DualSPHysics (`<phase><bedfriction angle="φ_b" swl="z"/>`).
//!
//! Depth-averaged landslide models resist a slide at its base with a frictional stress
//! τ_b = σ'_n tan φ_b against its motion (Coulomb; Voellmy's law adds a turbulent term):
//! O. Hungr, "A model for the runout analysis of rapid flow slides, debris flows, and
//! avalanches", Can. Geotech. J. 32 (1995) 610–623; M. Pastor et al., "A depth-integrated,
//! coupled SPH model for flow-like landslides and related phenomena", Int. J. Numer. Anal.
//! Meth. Geomech. 33 (2009) 143–172. A rigid block with that law on a slope θ accelerates at
//! g (sin θ − tan φ_b cos θ). In DualSPHysics-NNewtonian the wall holds a slide by viscosity
//! instead: a wall neighbour takes the particle's own η and the no-slip velocity 2v_a, a grip
//! that grows with η and so with τ_y/|D|, not with the load on the bed.
//!
//! Here, for a particle a of a phase with bed friction:
//! - the walls leave its viscous term and its velocity gradient (their grip is the
//!   friction's now);
//! - its wall neighbours' pressure terms, a_w = −Σ_walls m_b (p_a + p_b)/(ρ_a ρ_b) ∇W_ab, are
//!   the bed's push on it: the fluid–fluid terms cancel in pairs, so summed over the slide the
//!   pushes are exactly the force its bed bears (its weight's normal part at rest). Not a's
//!   pressure times an area: next to a DBC wall the load is carried by the walls' pressure,
//!   and a's own is a fraction of it;
//! - u_a = −Σ_walls m_b/(ρ_a ρ_b) ∇W_ab points away from the walls: the bed's normal n̂;
//! - below a still-water level the pore pressure p_w = ρ_w |g| (swl − z) is taken from both
//!   pressures, a_n = (a_w − 2 p_w u_a)·n̂ (effective stress: a submerged slide presses on its
//!   bed with its buoyant weight only, not with the water above it);
//! - the friction a_f = −tan φ_b a_n v_t/|v_t| acts against a's velocity along the bed (walls
//!   at rest), never more than stops it within the step (|a_f| ≤ |v_t|/dt), so a slide on a
//!   bed flatter than φ_b comes to rest instead of being pushed back uphill; none where the
//!   walls pull (a_n ≤ 0).
//!
//! Costs nothing to a scene without it: the loops test the particle's phase once per wall
//! batch.

/// One phase's bed friction in the loops' units (`on` false: none, the walls hold the phase by
/// viscosity as in DualSPHysics; φ_b = 0 is a frictionless bed).
#[derive(Debug, Clone, Copy, Default)]
pub struct BedHot {
    pub on: bool,
    /// tan φ_b.
    pub mu: f32,
    /// Still-water level (z), and ρ_w·|g| of the pore fluid (0: no pore pressure).
    pub swl: f32,
    pub pore: f32,
}

/// u_a = Σ_walls −m_b/(ρ_a ρ_b) ∇W_ab of a particle (pass 1).
#[derive(Debug, Clone, Copy, Default)]
pub struct WallSums {
    pub unit: [f32; 3],
    /// Σ_walls −m_b (p_a + p_b)/(ρ_a ρ_b) ∇W_ab: the walls' pressure force per unit mass.
    pub push: [f32; 3],
}

impl WallSums {
    /// Adds one wall pair: `c` = −m_b·(∇W_ab/r)/(ρ_a ρ_b) (> 0), `r` = x_a − x_b.
    #[inline(always)]
    pub fn add(&mut self, c: f32, r: [f32; 3], psum: f32) {
        for q in 0..3 {
            self.unit[q] += c * r[q];
            self.push[q] += c * psum * r[q];
        }
    }
}

impl BedHot {
    #[inline(always)]
    pub fn on(&self) -> bool {
        self.on
    }

    /// The friction acceleration of a particle at height `z` with velocity `v`, in a step of
    /// `dt`.
    pub fn accel(&self, s: &WallSums, v: [f32; 3], z: f32, dt: f32) -> [f32; 3] {
        let un = (s.unit[0] * s.unit[0] + s.unit[1] * s.unit[1] + s.unit[2] * s.unit[2]).sqrt();
        if !self.on || self.mu == 0.0 || un == 0.0 {
            return [0.0; 3];
        }
        let n = s.unit.map(|u| u / un);
        let pw = self.pore * (self.swl - z).max(0.0);
        let an: f32 = (0..3).map(|q| (s.push[q] - 2.0 * pw * s.unit[q]) * n[q]).sum();
        if an <= 0.0 {
            return [0.0; 3];
        }
        let vn: f32 = (0..3).map(|q| v[q] * n[q]).sum();
        let vt: [f32; 3] = std::array::from_fn(|q| v[q] - vn * n[q]);
        let vtm = (vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]).sqrt();
        if vtm == 0.0 {
            return [0.0; 3];
        }
        let k = (self.mu * an / vtm).min(1.0 / dt);
        vt.map(|c| -k * c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bed along x below the particle (normal +z), |u| = 1, pushing with p_a + p_b = 10.
    fn bed() -> WallSums {
        let mut s = WallSums::default();
        s.add(1.0, [0.0, 0.0, 1.0], 10.0);
        s
    }

    const HALF: BedHot = BedHot { on: true, mu: 0.5, swl: 0.0, pore: 0.0 };

    #[test]
    fn opposes_the_sliding_velocity_with_mu_times_the_push() {
        let a = HALF.accel(&bed(), [3.0, 0.0, -1.0], 5.0, 1e-3);
        println!("a_f = {a:?}");
        assert!((a[0] + 5.0).abs() < 1e-5 && a[1] == 0.0 && a[2].abs() < 1e-6, "{a:?}");
    }

    #[test]
    fn stops_a_slow_particle_within_the_step_and_does_not_reverse_it() {
        let a = HALF.accel(&bed(), [1e-4, 0.0, 0.0], 5.0, 1e-3);
        assert!((a[0] + 0.1).abs() < 1e-6, "{a:?}");
    }

    #[test]
    fn pore_pressure_below_the_swl_takes_the_push_away() {
        // ρ_w|g| = 1, swl 0: at z = −5 the pore pressure is 5 on each side, the whole push.
        let b = BedHot { pore: 1.0, ..HALF };
        assert_eq!(b.accel(&bed(), [3.0, 0.0, 0.0], -5.0, 1e-3), [0.0; 3]);
        let half = b.accel(&bed(), [3.0, 0.0, 0.0], -2.5, 1e-3);
        assert!((half[0] + 2.5).abs() < 1e-5, "{half:?}");
        // Above the water the whole push.
        assert!((b.accel(&bed(), [3.0, 0.0, 0.0], 1.0, 1e-3)[0] + 5.0).abs() < 1e-5);
    }

    #[test]
    fn a_wall_pulling_and_a_frictionless_bed_give_nothing() {
        let mut s = WallSums::default();
        s.add(1.0, [0.0, 0.0, 1.0], -10.0);
        assert_eq!(HALF.accel(&s, [3.0, 0.0, 0.0], 0.0, 1e-3), [0.0; 3]);
        assert_eq!(BedHot { mu: 0.0, ..HALF }.accel(&bed(), [3.0, 0.0, 0.0], 0.0, 1e-3), [0.0; 3]);
    }
}
