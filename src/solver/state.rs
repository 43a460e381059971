//! The solver's exact state between two steps: what a run needs to go on bit for bit as if it
//! had never stopped. DualSPHysics' Part holds positions in single precision, in id order,
//! without the Verlet scheme's previous velocities and densities or the step counters, so a
//! restart from a Part alone takes other steps (issue 18). This is the rest: every particle
//! array the next step reads, in the solver's own (cell-sorted) order, since the order of the
//! pair sums is part of the result. Velocities and densities are not in it: the Part holds
//! them exactly (single precision, as the solver does), so the state takes them from there.

use anyhow::{bail, Result};

use super::sps::Sym;
use super::{Group, Solver};

/// One particle group's state in the solver's order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct GroupState {
    pub idp: Vec<u32>,
    pub pos: Vec<[f64; 3]>,
    /// Verlet only (empty with Symplectic, whose memory is set at each step's start).
    pub vel_m: Vec<[f32; 3]>,
    pub rho_m: Vec<f32>,
    /// Laminar+SPS only: τ of the last interaction, read by the next.
    pub tau: Vec<Sym>,
}

/// The state of a [`Solver`] after a step.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct State {
    pub time: f64,
    pub nstep: u64,
    pub verlet_count: u32,
    pub dt_pre: f64,
    pub dt_error: f64,
    pub fluid: GroupState,
    pub bound: GroupState,
}

impl GroupState {
    fn of(g: &Group, verlet: bool) -> GroupState {
        GroupState {
            idp: g.idp.clone(),
            pos: g.pos.clone(),
            vel_m: if verlet { g.vel_m.clone() } else { Vec::new() },
            rho_m: if verlet { g.rho_m.clone() } else { Vec::new() },
            tau: g.tau.clone(),
        }
    }

    /// Puts the state into `g`, which holds the same particles (from the Part) in id order:
    /// what the state does not carry (velocity, density, phase) follows its particle.
    fn put(self, g: &mut Group, what: &str) -> Result<()> {
        let n = g.len();
        if self.idp.len() != n || self.pos.len() != n {
            bail!("{what}: {} particles in the state, {n} in the Part", self.idp.len());
        }
        for (name, len) in [("previous velocities", self.vel_m.len()), ("previous densities", self.rho_m.len())] {
            if len != 0 && len != n {
                bail!("{what}: {len} {name} for {n} particles");
            }
        }
        if !self.tau.is_empty() && self.tau.len() != g.tau.len() {
            bail!("{what}: {} SPS stresses for {} particles that have them", self.tau.len(), g.tau.len());
        }
        let top = g.idp.iter().max().map_or(0, |&m| m as usize + 1);
        let mut slot = vec![u32::MAX; top];
        for (i, &id) in g.idp.iter().enumerate() {
            slot[id as usize] = i as u32;
        }
        let mut seen = vec![false; n];
        let mut from = Vec::with_capacity(n);
        for &id in &self.idp {
            let i = slot.get(id as usize).copied().unwrap_or(u32::MAX);
            if i == u32::MAX || std::mem::replace(&mut seen[i as usize], true) {
                bail!("{what}: particle id {id} of the state is not in the Part, or twice in the state");
            }
            from.push(i as usize);
        }
        if !g.phase.is_empty() {
            g.phase = from.iter().map(|&i| g.phase[i]).collect();
        }
        g.vel = from.iter().map(|&i| g.vel[i]).collect();
        g.rho = from.iter().map(|&i| g.rho[i]).collect();
        g.idp = self.idp;
        g.pos = self.pos;
        g.vel_m = if self.vel_m.is_empty() { g.vel.clone() } else { self.vel_m };
        g.rho_m = if self.rho_m.is_empty() { g.rho.clone() } else { self.rho_m };
        if !g.pos_m.is_empty() {
            g.pos_m.copy_from_slice(&g.pos);
        }
        if !self.tau.is_empty() {
            g.tau = self.tau;
        }
        Ok(())
    }
}

impl Solver {
    /// The state after the last step (or at the start), to be written beside a Part.
    pub fn state(&self) -> State {
        let verlet = matches!(self.scene.step, super::StepAlgorithm::Verlet { .. });
        State {
            time: self.time,
            nstep: self.nstep,
            verlet_count: self.verlet_count,
            dt_pre: self.dt_pre,
            dt_error: self.dt_error,
            fluid: GroupState::of(&self.fluid, verlet),
            bound: GroupState::of(&self.bound, verlet),
        }
    }

    /// Continues from `st`, the state of a run of the same case at the Part this solver was
    /// built from ([`Solver::resume`]): the same particles in the order, and with the memory,
    /// the unbroken run had.
    pub fn restore(&mut self, st: State) -> Result<()> {
        if st.time.to_bits() != self.time.to_bits() {
            bail!("the state is at t = {} s, the Part at t = {} s", st.time, self.time);
        }
        st.fluid.put(&mut self.fluid, "fluid")?;
        st.bound.put(&mut self.bound, "boundary")?;
        self.nstep = st.nstep;
        self.verlet_count = st.verlet_count;
        self.dt_pre = st.dt_pre;
        self.dt_error = st.dt_error;
        // As after the unbroken run's last step: moving walls were just re-sorted and their
        // speed taken (a stable re-sort of sorted particles keeps their order).
        self.bound_moved = self.moving.is_some();
        self.settle_bound();
        self.divide()
    }
}
