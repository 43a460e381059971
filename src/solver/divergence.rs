//! Divergence diagnostics: a run that goes unstable stops at once, names the particle and the
//! likely cause, and leaves a readable last state, instead of running on with garbage (or
//! with nearly every particle excluded) and ending as if all were well.
//!
//! What counts as diverged, and why these bounds:
//!
//! - **NaN or infinity** in a fluid particle's position, velocity or density after an update,
//!   or in the accelerations or density rates of an interaction (the dt inputs).
//! - **A density at or below zero**: no equation of state holds there. A density outside
//!   [RhopOutMin, RhopOutMax] but above zero stays an ordinary exclusion, as in DualSPHysics.
//! - **A speed above [`SPEED_FACTOR`] × the speed of sound** (the largest of the case's cs0
//!   and the phases' sound speeds). Weak compressibility rests on |v| ≪ cs0 (GenCase picks cs0
//!   about ten times the largest expected speed), and dt2 = h/max(cs0, 10·VelMax) already
//!   shrinks the step as |v| nears cs0/10; a particle at twice the speed of sound has left the
//!   model, whatever the case.
//! - **dt held at DtMin for [`DTMIN_STEPS`] consecutive steps**: the step the forces need is
//!   below DtMin and stays there. DualSPHysics only warns ("N DTs adjusted to DtMin", at 1,
//!   10, 100, ... evaluations; rsph writes the same warnings) and runs on.
//! - **Mass exclusion**: more than [`OUT_FRACTION`] of the initial fluid particles (and at
//!   least [`OUT_MIN`]) excluded by density or by movement within [`OUT_WINDOW`] steps. Each
//!   of those exclusions is ordinary on its own and stays as DualSPHysics does it; so many in
//!   so few steps happen only when the step is unstable (a stable 2D dam break excludes
//!   none that way; DualSPHysics' own run excludes 413 particles in 1.5 s, all by position,
//!   which this rule does not count). This is rsph's rule: DualSPHysics runs on, printing
//!   "More than N% of current fluid particles were excluded in one PART" (rsph prints it too).
//!
//! The per-particle checks are folded into the update's exclusion test
//! ([`super::exclusion::Limits::motive`]: a few comparisons per particle in a loop that
//! already reads every value); the others look at the step's dt and excluded particles only.
//! When a per-particle check fires, the solver puts the fluid back to the state at the start
//! of the failing step (the integrators keep it in their `_m` arrays), so the Part written is
//! the last good state.

use std::collections::VecDeque;
use std::fmt;

use super::exclusion::OutParticle;
use rayon::prelude::*;

use super::cells::Grid;
use super::{DtEval, Group, Solver};
use crate::io::partdata::{MOTIVE_DENSITY, MOTIVE_MOVEMENT};
use crate::output::format::{g, kint};
use crate::particles::Blocks;
use crate::scene::{Ddt, Scene};

/// The speed bound is this many times the case's speed of sound.
pub const SPEED_FACTOR: f64 = 2.0;
/// dt raised to DtMin for this many consecutive steps stops the run.
pub const DTMIN_STEPS: u32 = 100;
/// Window (steps) and share of the initial fluid for the mass-exclusion rule.
pub const OUT_WINDOW: usize = 100;
pub const OUT_FRACTION: f64 = 0.01;
pub const OUT_MIN: u64 = 10;

/// The speed above which a fluid particle stops the run: [`SPEED_FACTOR`] × the largest speed
/// of sound of the scene (cs0, or a phase's own).
pub fn speed_bound(scene: &Scene) -> f64 {
    let phases = scene.multiphase.iter().flat_map(|m| &m.phases).map(|ph| (ph.b * ph.gamma / ph.rho0).sqrt());
    SPEED_FACTOR * phases.fold(scene.cs0, f64::max)
}

/// What stopped the run.
#[derive(Debug, Clone, PartialEq)]
pub enum Trigger {
    /// NaN or infinity in a fluid particle's position, velocity or density.
    NotFinite,
    /// A fluid density at or below zero.
    NonPositiveDensity,
    /// A fluid speed above the bound (m/s).
    TooFast { bound: f64 },
    /// NaN or infinity in the interaction's results (the dt inputs).
    NonFiniteForces { inputs: String },
    /// dt raised to DtMin for `steps` consecutive steps.
    DtAtMin { steps: u32, dt_min: f64 },
    /// `count` fluid particles excluded by density or movement within `steps` steps.
    MassExclusion { count: u64, steps: u64, density: u64, movement: u64, limit: u64 },
}

/// Which state the solver holds after reporting a divergence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kept {
    /// The state at the start of the failing step: its update was undone.
    BeforeStep,
    /// The state after the step that tripped the check (every value in it is finite).
    AfterStep,
}

/// The particle a diagnostic names.
#[derive(Debug, Clone, PartialEq)]
pub struct Culprit {
    pub idp: u32,
    /// Its values when the check fired (after the failing update, or when it was excluded).
    pub pos: [f64; 3],
    pub vel: [f32; 3],
    pub rho: f32,
    /// Its values in the state kept, when that is another one (BeforeStep).
    pub before: Option<([f64; 3], [f32; 3], f32)>,
    /// Global mk, from the case's blocks (filled by [`diagnose`]).
    pub mk: Option<u16>,
    /// Particles within 2h of it in the state kept: fluid, boundary (filled by [`diagnose`]).
    pub neighbours: Option<(usize, usize)>,
}

impl Culprit {
    pub fn new(idp: u32, pos: [f64; 3], vel: [f32; 3], rho: f32) -> Culprit {
        Culprit { idp, pos, vel, rho, before: None, mk: None, neighbours: None }
    }
    /// Where it is in the state kept.
    fn kept_pos(&self) -> [f64; 3] {
        self.before.map_or(self.pos, |b| b.0)
    }
}

/// A diverged run: what tripped, where, and what the solver kept.
#[derive(Debug, Clone)]
pub struct Divergence {
    pub trigger: Trigger,
    /// The step that failed (BeforeStep: the one that was undone) or tripped the check.
    pub step: u64,
    /// Simulated time of the state kept, s.
    pub time: f64,
    /// dt of that step, when it was evaluated.
    pub dt: Option<f64>,
    /// The dt evaluation of that step, when there was one.
    pub eval: Option<DtEval>,
    pub kept: Kept,
    pub culprit: Option<Culprit>,
    /// Fluid particles of the failing update per marker: not finite, density ≤ 0, too fast.
    pub counts: [usize; 3],
    /// Likely causes, most likely first (filled by [`diagnose`]).
    pub causes: Vec<String>,
    /// What was written for the user to look at (filled by the runner).
    pub written: Option<String>,
}

impl Divergence {
    pub fn new(trigger: Trigger, step: u64, time: f64, kept: Kept) -> Divergence {
        Divergence { trigger, step, time, dt: None, eval: None, kept, culprit: None, counts: [0; 3], causes: Vec::new(), written: None }
    }

    /// One line: what happened.
    pub fn headline(&self) -> String {
        let what = match &self.trigger {
            Trigger::NotFinite => "a fluid particle's position, velocity or density became NaN or infinite".to_string(),
            Trigger::NonPositiveDensity => "a fluid particle's density fell to zero or below".to_string(),
            Trigger::TooFast { bound } => format!("a fluid particle moved faster than {} m/s ({SPEED_FACTOR} x the speed of sound)", g(*bound, 6)),
            Trigger::NonFiniteForces { inputs } => format!("the interaction gave NaN or infinite values ({inputs})"),
            Trigger::DtAtMin { steps, dt_min } => format!("dt was raised to DtMin = {} s in {steps} consecutive steps", g(*dt_min, 6)),
            Trigger::MassExclusion { count, steps, density, movement, limit } => format!(
                "{} fluid particles were excluded by density ({}) or movement ({}) in the last {steps} step{} (more than {}, {}% of the initial fluid, in {OUT_WINDOW} steps)",
                kint(*count),
                kint(*density),
                kint(*movement),
                if *steps == 1 { "" } else { "s" },
                kint(*limit),
                OUT_FRACTION * 100.0
            ),
        };
        let dt = self.dt.map(|d| format!(", dt = {} s", g(d, 6))).unwrap_or_default();
        let at = match self.kept {
            Kept::BeforeStep => format!("step {} (starting at t = {:.6} s{dt})", kint(self.step), self.time),
            Kept::AfterStep => format!("step {} (t = {:.6} s{dt})", kint(self.step), self.time),
        };
        format!("The simulation diverged at {at}: {what}.")
    }

    /// The whole diagnostic, one line per item.
    pub fn lines(&self) -> Vec<String> {
        let mut v = vec![format!("*** Divergence: {}", self.headline())];
        let [nf, nr, nv] = self.counts;
        if nf + nr + nv > 1 {
            v.push(format!("    fluid particles in that update: {nf} not finite, {nr} with density <= 0, {nv} above the speed bound"));
        }
        if let Some(c) = &self.culprit {
            let mk = c.mk.map(|m| format!(" (mk {m})")).unwrap_or_default();
            let speed = (c.vel.iter().map(|x| f64::from(*x).powi(2)).sum::<f64>()).sqrt();
            let fmt = |p: [f64; 3], v: [f32; 3], r: f32| {
                format!("position ({}, {}, {}) m, velocity ({}, {}, {}) m/s, density {} kg/m^3", g(p[0], 7), g(p[1], 7), g(p[2], 7), g(v[0].into(), 7), g(v[1].into(), 7), g(v[2].into(), 7), g(r.into(), 7))
            };
            let when = match (&self.trigger, self.kept) {
                (Trigger::MassExclusion { .. }, _) => "when excluded",
                (_, Kept::BeforeStep) => "after the failing update",
                _ => "now",
            };
            v.push(format!("    particle Idp {}{mk}, {when}: {} (|v| = {} m/s)", c.idp, fmt(c.pos, c.vel, c.rho), g(speed, 6)));
            if let Some((p, vel, r)) = c.before {
                v.push(format!("      at the start of that step: {}", fmt(p, vel, r)));
            }
            if let Some((nf, nb)) = c.neighbours {
                v.push(format!("      particles within 2h of it: {} ({nf} fluid, {nb} boundary)", nf + nb));
            }
        }
        if let Some(e) = &self.eval {
            let d = &e.dt;
            v.push(format!(
                "    dt evaluation of that step: dt1 (force) {} s, dt2 (sound speed, viscosity) {} s{}, AceMax {} m/s^2, VelMax {} m/s",
                g(d.dt1, 6),
                g(d.dt2, 6),
                if d.dt3 < f64::MAX * 0.1 { format!(", dt3 (phases' viscosity) {} s", g(d.dt3, 6)) } else { String::new() },
                g(e.ace_max, 6),
                g(e.vel_max, 6)
            ));
        }
        if self.causes.is_empty() {
            v.push("    likely cause: none of the simple rules matched (see the particle in the last Part)".into());
        }
        for (k, c) in self.causes.iter().enumerate() {
            v.push(format!("    {} {c}", if k == 0 { "likely cause:" } else { "also:        " }));
        }
        if let Some(w) = &self.written {
            v.push(format!("    {w}"));
        }
        v
    }
}

impl fmt::Display for Divergence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.lines().join("\n"))
    }
}

impl std::error::Error for Divergence {}

/// The checks that look across steps (dt held at DtMin, mass exclusion), and the dt history
/// the diagnosis draws on. O(1) per step plus the step's excluded particles.
#[derive(Debug)]
pub struct Health {
    enabled: bool,
    out_limit: u64,
    /// Exclusions by density and by movement of the last steps (at most OUT_WINDOW), and
    /// their sums.
    window: VecDeque<[u32; 2]>,
    window_sum: [u64; 2],
    /// Consecutive steps whose dt was raised to DtMin.
    at_min: u32,
    /// The first completed step's dt evaluation (the stable step of the initial state).
    pub first_eval: Option<DtEval>,
}

impl Health {
    /// `nfluid0`: the case's fluid particles; `enabled` false leaves only the record-keeping.
    pub fn new(nfluid0: u64, enabled: bool) -> Health {
        let out_limit = ((nfluid0 as f64 * OUT_FRACTION) as u64).max(OUT_MIN);
        Health { enabled, out_limit, window: VecDeque::with_capacity(OUT_WINDOW + 1), window_sum: [0; 2], at_min: 0, first_eval: None }
    }

    /// After a completed step, with the particles it excluded.
    pub fn after_step(&mut self, s: &Solver, out: &[OutParticle]) -> Option<Divergence> {
        if self.first_eval.is_none() {
            self.first_eval = Some(s.last.eval);
        }
        if !self.enabled {
            return None;
        }
        let mut n = [0u32; 2];
        for o in out {
            match o.motive {
                MOTIVE_DENSITY => n[0] += 1,
                MOTIVE_MOVEMENT => n[1] += 1,
                _ => {}
            }
        }
        self.window.push_back(n);
        for k in 0..2 {
            self.window_sum[k] += u64::from(n[k]);
        }
        if self.window.len() > OUT_WINDOW {
            let old = self.window.pop_front().unwrap_or_default();
            for k in 0..2 {
                self.window_sum[k] -= u64::from(old[k]);
            }
        }
        self.at_min = if s.last.eval.dt.raised_to_min { self.at_min + 1 } else { 0 };
        let [density, movement] = self.window_sum;
        let mut d = if density + movement > self.out_limit {
            let mut d = Divergence::new(
                Trigger::MassExclusion { count: density + movement, steps: self.window.len() as u64, density, movement, limit: self.out_limit },
                s.nstep,
                s.time,
                Kept::AfterStep,
            );
            // The fastest of this step's: the most advanced case of what is going on.
            let speed = |o: &&OutParticle| o.vel.iter().map(|v| v * v).sum::<f32>();
            d.culprit = out
                .iter()
                .filter(|o| o.motive == MOTIVE_DENSITY || o.motive == MOTIVE_MOVEMENT)
                .max_by(|a, b| speed(a).total_cmp(&speed(b)))
                .map(|o| Culprit::new(o.idp, o.pos, o.vel, o.rho));
            d
        } else if self.at_min >= DTMIN_STEPS {
            let mut d = Divergence::new(Trigger::DtAtMin { steps: self.at_min, dt_min: s.scene.dt_min }, s.nstep, s.time, Kept::AfterStep);
            // The particle behind the limit that fell: the largest acceleration or speed.
            let e = &s.last.eval.dt;
            let f = &s.fluid;
            let key = |i: usize| if e.dt1 <= e.dt2 { f.ace[i].iter().map(|a| a * a).sum::<f32>() } else { f.vel[i].iter().map(|v| v * v).sum::<f32>() };
            d.culprit = (0..f.len()).max_by(|&a, &b| key(a).total_cmp(&key(b))).map(|i| Culprit::new(f.idp[i], f.pos[i], f.vel[i], f.rho[i]));
            d
        } else {
            return None;
        };
        d.dt = Some(s.last.dt);
        d.eval = Some(s.last.eval);
        Some(d)
    }
}

/// Fills in what the solver could not know (the culprit's mk, its neighbours in the state kept)
/// and the likely causes, from simple rules on the scene, the dt history and the initial
/// particles. Done once, when the run stops: brute-force passes are fine here.
pub fn diagnose(d: &mut Divergence, s: &Solver, health: &Health, blocks: &Blocks) {
    let sc = &s.scene;
    let support = 2.0 * sc.h;
    if let Some(c) = d.culprit.as_mut() {
        c.mk = blocks.block_of(c.idp).map(|b| blocks[b].mk);
        let p = c.kept_pos();
        let near = |pos: &[[f64; 3]], idp: &[u32]| {
            pos.iter().zip(idp).filter(|(q, &i)| i != c.idp && (0..3).map(|k| (q[k] - p[k]).powi(2)).sum::<f64>() < support * support).count()
        };
        if p.iter().all(|x| x.is_finite()) {
            c.neighbours = Some((near(&s.fluid.pos, &s.fluid.idp), near(&s.bound.pos, &s.bound.idp)));
        }
    }
    let mut causes = Vec::new();
    // The dt the scheme considers stable for the initial state (the first step's variable dt)
    // against the one used.
    let reference = health.first_eval.or(d.eval);
    if let (Some(fixed), Some(e)) = (sc.dt_fixed.as_ref(), reference) {
        let used = fixed.at(d.time);
        let (var, which) = limiting(&e);
        if used > var {
            let what = if which.starts_with("dt3") { "the phases' viscous limit, which DtFixed overrides" } else { "the stable step" };
            causes.push(format!(
                "DtFixed above {what}: the fixed dt {} s is {:.0}x the variable dt of the first step ({} s, set by {which}); lower DtFixed below it, or remove DtFixed and let CFL set the step",
                g(used, 6),
                used / var,
                g(var, 6)
            ));
        }
    }
    if sc.dt_fixed.is_none() && sc.cfl > 0.3 {
        causes.push(format!(
            "CFL too large: CFLnumber = {} makes each step {}x the force and sound-speed limits sqrt(h/AceMax) and h/cs0; DualSPHysics' cases use 0.1 to 0.2 (default 0.2), and already at 0.6 the 2D dam break loses thousands of particles by density in 0.1 s",
            g(sc.cfl, 6),
            g(sc.cfl, 6)
        ));
    }
    if s.totals.dt_modif > 0 {
        let now = d.eval.map(|e| {
            let (var, which) = limiting(&e);
            format!(" (at the stop the variable dt was {} s, set by {which})", g(var, 6))
        });
        causes.push(format!(
            "dt below DtMin: it was raised to DtMin = {} s in {} evaluations{}; either DtMin is above the stable step, or accelerations and speeds grew until the stable step fell below it",
            g(sc.dt_min, 6),
            kint(s.totals.dt_modif),
            now.unwrap_or_default()
        ));
    }
    if let Some((dist, a, b)) = s.start.closest {
        if dist < 0.5 * sc.dp {
            let name = |id: u32| match blocks.block_of(id).map(|b| &blocks[b]) {
                Some(blk) => format!("Idp {id} ({} mk {})", blk.kind.xml_name(), blk.mk),
                None => format!("Idp {id}"),
            };
            causes.push(format!(
                "particles too close at the start: {} and {} are {} m apart ({:.2} dp); overlapping fills or shapes give such pairs",
                name(a),
                name(b),
                g(dist, 6),
                dist / sc.dp
            ));
        }
    }
    let (lo, hi) = (sc.rhop_out.0 as f32, sc.rhop_out.1 as f32);
    let outside = s.start.rho_outside;
    if outside > 0 {
        causes.push(format!(
            "RhopOut too narrow: {} fluid particles start with a density outside [RhopOutMin, RhopOutMax] = [{}, {}] kg/m^3 and are excluded in the first step",
            kint(outside as u64),
            g(lo.into(), 7),
            g(hi.into(), 7)
        ));
    }
    if sc.ddt == Ddt::None {
        causes.push("density diffusion is off (DensityDT=0): density noise is not damped; DualSPHysics' cases use DensityDT=2 (Fourtakas) with DensityDTvalue 0.1".into());
    }
    d.causes = causes;
}

/// The smallest of a dt evaluation's limits (each already times CFL) and its name.
fn limiting(e: &DtEval) -> (f64, &'static str) {
    let d = &e.dt;
    [(d.dt1, "dt1, the force limit CFL·sqrt(h/AceMax)"), (d.dt2, "dt2, the sound-speed and viscous limit CFL·h/(cs0+h·ViscDtMax)"), (d.dt3, "dt3, the phases' viscous limit CFL·h²/(η·RelaxationDt)")]
        .into_iter()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap_or((d.dt, "dt"))
}

/// What the diagnosis needs of the state a run started from, taken when the solver is built:
/// the case's particles are not kept for the run (they would be a quarter of its memory).
#[derive(Debug, Clone, Default)]
pub struct Start {
    /// The closest two particles, fluid or boundary, within dp of each other: distance, Idps.
    pub closest: Option<(f64, u32, u32)>,
    /// Fluid particles whose density is outside [RhopOutMin, RhopOutMax].
    pub rho_outside: usize,
}

impl Start {
    /// From the groups as the solver's first sort left them (cells of `grid`, begin tables).
    pub(crate) fn of(grid: &Grid, fluid: &Group, bound: &Group, dp: f64, rho_range: (f32, f32)) -> Start {
        let (lo, hi) = rho_range;
        Start { closest: closest_pair(grid, [fluid, bound], dp), rho_outside: fluid.rho.iter().filter(|&&r| !(r >= lo && r <= hi)).count() }
    }
}

/// The closest two particles of the groups within `within` of each other (distance, Idps),
/// through the cell tables of `grid`: one neighbour search, as a step does.
pub(crate) fn closest_pair(grid: &Grid, groups: [&Group; 2], within: f64) -> Option<(f64, u32, u32)> {
    if !(within > 0.0) {
        return None;
    }
    let o = grid.origin;
    let best = |a: Option<(f64, u32, u32)>, b: Option<(f64, u32, u32)>| match (a, b) {
        (Some(x), Some(y)) => Some(if y.0 < x.0 || (y.0 == x.0 && (y.1, y.2) < (x.1, x.2)) { y } else { x }),
        (x, None) => x,
        (None, y) => y,
    };
    (0..2)
        .map(|gi| {
            let g = groups[gi];
            (0..g.len())
                .into_par_iter()
                .with_min_len(4096)
                .map(|i| {
                    let p = g.pos[i];
                    let rel = [(p[0] - o[0]) as f32, (p[1] - o[1]) as f32, (p[2] - o[2]) as f32];
                    let spans = grid.spans(rel, within as f32);
                    let mut near: Option<(f64, u32, u32)> = None;
                    // Each pair once: the other group only from the fluid side.
                    for oi in gi..2 {
                        let other = groups[oi];
                        if other.is_empty() {
                            continue;
                        }
                        for (lo, hi) in spans.ranges(&other.begin) {
                            for j in lo..hi {
                                if oi == gi && j <= i {
                                    continue;
                                }
                                let q = other.pos[j];
                                let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
                                let (a, b) = (g.idp[i].min(other.idp[j]), g.idp[i].max(other.idp[j]));
                                near = best(near, Some((d, a, b)));
                            }
                        }
                    }
                    near
                })
                .reduce(|| None, best)
        })
        .fold(None, best)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::{sort_group, Scratch};

    #[test]
    fn closest_pair_on_a_lattice_with_one_intruder() {
        let dp = 0.01;
        let grid = Grid::search([-0.05, 0.0, -0.05], [0.3, 0.0, 0.2], 0.013, false);
        let group = |pos: Vec<[f64; 3]>, first: u32| {
            let mut g = Group { idp: (first..first + pos.len() as u32).collect(), pos, ..Group::default() };
            g.resize_aux();
            sort_group(&grid, &mut g, &mut Scratch::default(), &mut Vec::new());
            g
        };
        let lattice: Vec<[f64; 3]> = (0..20).flat_map(|i| (0..10).map(move |k| [i as f64 * dp, 0.0, k as f64 * dp])).collect();
        let wall: Vec<[f64; 3]> = (0..20).map(|i| [i as f64 * dp, 0.0, -dp]).collect();
        let (f, b) = (group(lattice.clone(), 0), group(wall.clone(), 1000));
        let (d, _, _) = closest_pair(&grid, [&f, &b], dp).expect("pairs");
        assert!((d - dp).abs() < 1e-12, "lattice spacing {d}");
        // An intruder in the fluid, then one in the wall closer still: each is found, with the
        // other particle of its pair, across the groups too.
        let mut pos = lattice.clone();
        pos.push([0.053, 0.0, 0.041]);
        let f = group(pos, 0);
        let (d, a, b2) = closest_pair(&grid, [&f, &b], dp).expect("pairs");
        println!("intruder: {d} m between {a} and {b2}");
        assert_eq!((a, b2), (54, 200));
        assert!((d - (0.003f64.powi(2) + 0.001f64.powi(2)).sqrt()).abs() < 1e-12);
        let mut w = wall.clone();
        w.push([0.1, 0.0, -0.0005]);
        let (d, a, b2) = closest_pair(&grid, [&f, &group(w, 1000)], dp).expect("pairs");
        assert_eq!((a, b2), (100, 1020), "{d}");
        assert!((d - 0.0005).abs() < 1e-12);
        assert!(closest_pair(&grid, [&group(lattice[..1].to_vec(), 0), &Group::default()], dp).is_none());
    }
}
