//! Kinematics of imposed boundary motion (`<motion>`), after DualSPHysics JMotion
//! (JMotionObj::ProcesTime): given the parsed [`Motion`], [`MotionSystem::step`] says how
//! each moving objreal moves over one time step, as a displacement or as an affine map.
//!
//! The step algorithm follows DualSPHysics v5.4 so that switching times, carried velocities
//! and phases, and the order in which pieces of motion are composed give the same result:
//!
//! * JMotion::ProcesTime: an event (`<begin>`) starts the first step whose end passes its
//!   start (`start < t+dt`); events are taken in increasing start order.
//! * JMotionMovActive: a started event is an "active movement" from `start` to
//!   `start+duration`, capped by the event's finish; several can be active on one object.
//! * JMotionObj::ProcesTime: within a step each active movement moves for the part of the
//!   step inside [start, finish]; time left over passes on to the `next` movement
//!   (JMotionMovActive::NextMov), repeatedly, so chains and loops are followed even within
//!   one step. A movement is dropped once a step ends after its finish.
//! * JMotionPos: an object's step motion starts as a zero displacement and stays one while
//!   only translations are applied; the first rotation turns it into a matrix, and every
//!   later piece is right-multiplied (applied to points before the earlier pieces).
//! * Nesting: a child's axes (and circular `ref` points) are first carried by the parent's
//!   step motion, then the child's own step motion is composed with the parent's
//!   (JMotionPos::MoveMix) so the child also moves with its parent.
//!
//! Angles are degrees inside, as in DualSPHysics (JMatrix4d::MatrixRot converts with
//! TORAD): `anglesunits="radians"` values are converted with TODEG when read (JMotion::
//! MovAddRotation and friends), except sinusoidal phases, which are kept in radians
//! (degrees are converted with TORAD, JMotion::MovAddRecSinu/MovAddRotSinu).
//!
//! mvrotadvfile and mvpathfile (JMotionObj::ProcesTime cases RotAdvFile, RotTransFile and
//! JMotionPos::RotateXYZ) turn the object from the orientation of the previous angles to
//! that of the new ones about `center`:
//!
//! * the per-axis matrices of JMatrix4d::MatrixRotX/Y/Z turn points by +angle in the
//!   right-hand sense about +X/+Y/+Z (counter-clockwise seen from the tip of the axis),
//!   the opposite sense of mvrot's MatrixRot about axisp1→axisp2;
//! * MatrixRotate(a1, a2, a3, axes, intrinsic) is R(axes[0], a1)·R(axes[1], a2)·R(axes[2], a3)
//!   when intrinsic and R(axes[2], a3)·R(axes[1], a2)·R(axes[0], a1) when not, which are
//!   the textbook intrinsic and extrinsic compositions applied to points;
//! * RotateXYZ builds MatrixRotateCen(center, new, axes, !intrinsic) ·
//!   MatrixRotateCen(center, -prev, axes, intrinsic), and MatrixRotate(-prev, axes,
//!   intrinsic) is the inverse of MatrixRotate(prev, axes, !intrinsic). So the object's
//!   orientation is MatrixRotate(angles, axes, **!intrinsic**): `<intrinsic value="false">`
//!   (the default) turns points by R(axes[0], a1)·R(axes[1], a2)·R(axes[2], a3), the
//!   textbook intrinsic rotation, and `true` by the textbook extrinsic one. rsph does the
//!   same (see [`euler`]);
//! * RotateXYZ *replaces* the step matrix instead of composing with it (`PosMatrix =
//!   prev_matrix`): whatever other active movements of the object, or earlier pieces of
//!   the same chain, did in that step before it is lost. rsph does the same
//!   ([`ModPos::replace`]);
//! * the centres are not carried by a parent's motion (they are not JMotionObj axes);
//! * mvpathfile moves its centre by the path's displacement (when `movecenter`), then
//!   rotates about it, then translates by the displacement, so the object moves with the
//!   path and turns about the moved centre. With `movecenter="false"` the centre stays
//!   put and each step's displacement is turned about it too.

use std::f64::consts::PI;
use std::path::Path;

use anyhow::{anyhow, bail, Context, Result};
use glam::{DAffine3, DMat3, DVec3};

use crate::case::motion::{Motion, MotionObject, MovKind};

pub(crate) mod datafile;

/// DualSPHysics' TORAD / TODEG (TypesDef.h).
const TORAD: f64 = PI / 180.0;
const TODEG: f64 = 180.0 / PI;

/// Motion of one object over one step [t, t+dt].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepMove {
    /// Displacement.
    Linear(DVec3),
    /// The step's affine transform of points.
    Matrix(DAffine3),
}

/// The step motion of an object being built (JMotionPos): kept as a plain displacement
/// until something rotates, so pure translations reach the solver as [`StepMove::Linear`].
#[derive(Debug, Clone, Copy, PartialEq)]
enum ModPos {
    Simple(DVec3),
    Matrix(DAffine3),
}

impl ModPos {
    const IDENTITY: ModPos = ModPos::Simple(DVec3::ZERO);

    fn translate(&mut self, d: DVec3) {
        match self {
            ModPos::Simple(s) => *s += d,
            ModPos::Matrix(m) => *m = *m * DAffine3::from_translation(d),
        }
    }

    /// Right-multiplies (JMatrix4::Mul), as JMotionPos::Rotate and MoveMix do.
    fn transform(&mut self, t: &DAffine3) {
        let m = match *self {
            ModPos::Simple(s) => DAffine3::from_translation(s),
            ModPos::Matrix(m) => m,
        };
        *self = ModPos::Matrix(m * *t);
    }

    /// JMotionPos::RotateXYZ(previous, new, ...) assigns the step matrix (`PosMatrix =
    /// prev_matrix`), dropping what was composed before it in the step.
    fn replace(&mut self, t: DAffine3) {
        *self = ModPos::Matrix(t);
    }

    /// JMotionPos::MoveMix: composes with the parent's step motion.
    fn mix(&mut self, parent: &ModPos) {
        match parent {
            ModPos::Simple(d) => self.translate(*d),
            ModPos::Matrix(m) => self.transform(m),
        }
    }

    fn point(&self, p: DVec3) -> DVec3 {
        match self {
            ModPos::Simple(s) => p + *s,
            ModPos::Matrix(m) => m.transform_point3(p),
        }
    }
}

/// JMatrix4d::MatrixRot(ang, p1, p2), `ang` in degrees. DualSPHysics' matrix chain turns
/// points by -ang in the right-hand sense about the axis p1→p2 through p1 (checked
/// numerically): a positive angle looks clockwise from p2 towards p1.
fn matrix_rot(ang: f64, p1: DVec3, p2: DVec3) -> DAffine3 {
    let axis = (p2 - p1).normalize();
    DAffine3::from_translation(p1) * DAffine3::from_axis_angle(axis, -(ang * TORAD)) * DAffine3::from_translation(-p1)
}

/// JMatrix4d::MatrixRotate(ang.x, ang.y, ang.z, axes, intrinsic), angles in degrees:
/// `intrinsic` multiplies the per-axis rotations in the order of `axes`, otherwise in the
/// reverse order. Each per-axis matrix (MatrixRotX/Y/Z) is glam's right-hand rotation.
/// A zero angle is skipped, as DualSPHysics does (`if(ang)`).
fn euler(ang: DVec3, axes: [char; 3], intrinsic: bool) -> DMat3 {
    let one = |k: usize| {
        let a = ang[k] * TORAD;
        if ang[k] == 0.0 {
            return DMat3::IDENTITY;
        }
        match axes[k] {
            'X' => DMat3::from_rotation_x(a),
            'Y' => DMat3::from_rotation_y(a),
            _ => DMat3::from_rotation_z(a),
        }
    };
    if intrinsic {
        one(0) * one(1) * one(2)
    } else {
        one(2) * one(1) * one(0)
    }
}

/// JMotionPos::RotateXYZ(prev, new, center, axes, intrinsic): MatrixRotateCen(center,
/// new, axes, !intrinsic) · MatrixRotateCen(center, -prev, axes, intrinsic), i.e. from the
/// orientation euler(prev, !intrinsic) to euler(new, !intrinsic) about `center` (see the
/// module doc for the flag's inversion).
fn rotate_xyz(prev: DVec3, new: DVec3, center: DVec3, axes: [char; 3], intrinsic: bool) -> DAffine3 {
    let r = euler(new, axes, !intrinsic) * euler(-prev, axes, intrinsic);
    DAffine3::from_translation(center) * DAffine3::from_mat3(r) * DAffine3::from_translation(-center)
}

/// A movement definition with angles in degrees and phases in radians. `axis`/`center` index
/// the object's points, which the parent's motion carries along.
#[derive(Debug, Clone)]
enum Kind {
    /// wait and mvnull: time passes, nothing moves (the object counts as not moving).
    Still,
    Rect { vel: DVec3 },
    /// `velini: None` = keep the velocity of the previous movement (JMotionMovRectAce::VelPrev).
    RectAce { ace: DVec3, velini: Option<DVec3> },
    Rot { vel: f64, axis: usize },
    RotAce { ace: f64, velini: Option<f64>, axis: usize },
    Cir { vel: f64, axis: usize, center: usize },
    CirAce { ace: f64, velini: Option<f64>, axis: usize, center: usize },
    RectSinu { freq: DVec3, ampl: DVec3, phase: Option<DVec3> },
    RotSinu { freq: f64, ampl: f64, phase: Option<f64>, axis: usize },
    CirSinu { freq: f64, ampl: f64, phase: Option<f64>, axis: usize, center: usize },
    RectFile { times: Vec<f64>, pos: Vec<DVec3> },
    RotFile { times: Vec<f64>, ang: Vec<f64>, axis: usize },
    /// Angles in degrees; `intrinsic` as written in the case.
    RotAdvFile { times: Vec<f64>, ang: Vec<DVec3>, center: DVec3, axes: [char; 3], intrinsic: bool },
    /// `center` indexes [`Obj::centers`], which the movement moves along its path.
    PathFile { times: Vec<f64>, pos: Vec<DVec3>, ang: Vec<DVec3>, center: usize, movecenter: bool, axes: [char; 3], intrinsic: bool },
}

#[derive(Debug, Clone)]
struct MovDef {
    id: u32,
    /// Negative = flash (see [`Active`]).
    time: f64,
    next: Option<usize>,
    kind: Kind,
}

/// An active movement (JMotionMovActive) and the state it carries along its chain.
#[derive(Debug, Clone)]
struct Active {
    mov: usize,
    start: f64,
    finish: f64,
    /// The event's finish; negative = none.
    event_finish: f64,
    /// Mov time < 0: applied whole (for -time seconds) in the step it starts, then dropped.
    flash: bool,
    vel: DVec3,
    velang: f64,
    phase: DVec3,
    phaseuni: f64,
    last_pos: DVec3,
    last_ang: f64,
    /// DfLastAngXYZ (mvrotadvfile, mvpathfile).
    last_angs: DVec3,
}

impl Active {
    fn new(movs: &[MovDef], mov: usize, start: f64, event_finish: f64) -> Active {
        let mut a = Active {
            mov,
            start,
            finish: 0.0,
            event_finish,
            flash: false,
            vel: DVec3::ZERO,
            velang: 0.0,
            phase: DVec3::ZERO,
            phaseuni: 0.0,
            last_pos: DVec3::ZERO,
            last_ang: 0.0,
            last_angs: DVec3::ZERO,
        };
        a.enter(movs);
        a
    }

    /// Finish time and initial state of the current movement (constructor and ConfigData of
    /// JMotionMovActive). Without `velini`/`phase` the velocity/phase the previous movement
    /// ended with is kept (NextMov); what "previous" holds depends on its type: a wait or a
    /// rotation leaves a zero linear velocity, an mvrect its constant `vel`, an mvrectace
    /// its final velocity.
    fn enter(&mut self, movs: &[MovDef]) {
        let m = &movs[self.mov];
        self.flash = m.time < 0.0;
        self.finish = if self.flash { self.start } else { self.start + m.time };
        if self.event_finish >= 0.0 && self.event_finish < self.finish {
            self.finish = self.event_finish;
        }
        let (velp, velangp, phasep, phaseunip) = (self.vel, self.velang, self.phase, self.phaseuni);
        self.vel = DVec3::ZERO;
        self.velang = 0.0;
        self.phase = DVec3::ZERO;
        self.phaseuni = 0.0;
        self.last_pos = DVec3::ZERO;
        self.last_ang = 0.0;
        self.last_angs = DVec3::ZERO;
        match &m.kind {
            Kind::Still => {}
            Kind::Rect { vel } => self.vel = *vel,
            Kind::RectAce { velini, .. } => self.vel = velini.unwrap_or(velp),
            Kind::Rot { vel, .. } | Kind::Cir { vel, .. } => self.velang = *vel,
            Kind::RotAce { velini, .. } | Kind::CirAce { velini, .. } => self.velang = velini.unwrap_or(velangp),
            Kind::RectSinu { phase, .. } => self.phase = phase.unwrap_or(phasep),
            Kind::RotSinu { phase, .. } | Kind::CirSinu { phase, .. } => self.phaseuni = phase.unwrap_or(phaseunip),
            Kind::RectFile { pos, .. } => self.last_pos = pos[0],
            Kind::RotFile { ang, .. } => self.last_ang = ang[0],
            Kind::RotAdvFile { ang, .. } => self.last_angs = ang[0],
            Kind::PathFile { pos, ang, .. } => {
                self.last_pos = pos[0];
                self.last_angs = ang[0];
            }
        }
    }

    /// JMotionMovActive::NextMov: a flash takes no time, so the next movement starts where
    /// the flash did.
    fn next_mov(&mut self, movs: &[MovDef]) {
        let m = &movs[self.mov];
        let Some(n) = m.next else { return };
        if !self.flash {
            self.start += m.time;
        }
        self.mov = n;
        self.enter(movs);
    }
}

#[derive(Debug, Clone)]
struct Obj {
    reference: Option<u32>,
    parent: Option<usize>,
    movs: Vec<MovDef>,
    /// Axis ends and circular `ref` points (as (p, p)), carried by the parent's motion
    /// (JMotionObj::Axis, moved in ProcesTime whether or not the movement is active).
    points: Vec<[DVec3; 2]>,
    /// mvpathfile centres, one per such movement. DualSPHysics moves the centre of the
    /// movement itself (JMotionMovPathFile::Center, `mv->Center += dpos`), not of the active
    /// movement, so it is kept here per movement: it survives the movement ending and being
    /// started again (a `next` loop, another `<begin>`) and is shared by two active copies.
    /// That also keeps the centre on the body, which has moved on by the same
    /// displacements; a per-activation centre would snap back while the body does not.
    centers: Vec<DVec3>,
    active: Vec<Active>,
    pos: ModPos,
    moving: bool,
}

#[derive(Debug, Clone)]
struct Event {
    obj: usize,
    mov: usize,
    start: f64,
    finish: f64,
}

/// The motion of all objects of a case, advanced step by step.
#[derive(Debug, Clone)]
pub struct MotionSystem {
    /// Pre-order: a parent comes before its children, as JMotionObj::ProcesTime recurses.
    objs: Vec<Obj>,
    /// In activation order (increasing start).
    events: Vec<Event>,
    next_event: usize,
}

impl MotionSystem {
    /// Builds from the parsed case motion; `dir` is the case folder (relative file names of
    /// data files resolve there, as JMotionDataMov::LoadFilePos does for a name
    /// without a directory).
    pub fn new(m: &Motion, dir: &Path) -> Result<MotionSystem> {
        let mut sys = MotionSystem { objs: Vec::new(), events: Vec::new(), next_event: 0 };
        for o in &m.objects {
            sys.add(o, None, dir)?;
        }
        let mut refs: Vec<u32> = sys.objs.iter().filter_map(|o| o.reference).collect();
        refs.sort_unstable();
        if let Some(w) = refs.windows(2).find(|w| w[0] == w[1]) {
            bail!("motion: objreal ref={} is defined twice", w[0]);
        }
        sys.order_events();
        Ok(sys)
    }

    /// Adds `o` and its subtree; events are listed children first, then the object's own,
    /// as JMotion::ReadXml adds them (it matters only for ties in start time).
    fn add(&mut self, o: &MotionObject, parent: Option<usize>, dir: &Path) -> Result<()> {
        let me = self.objs.len();
        let what = match o.mkbound {
            Some(r) => format!("objreal ref={r}"),
            None => "obj".to_string(),
        };
        let mut points = Vec::new();
        let mut centers = Vec::new();
        let mut movs = Vec::new();
        for mv in &o.movs {
            let kind = convert(&mv.kind, mv.radians, &mut points, &mut centers, dir).with_context(|| format!("motion: {what}, movement id={}", mv.id))?;
            movs.push(MovDef { id: mv.id, time: mv.duration, next: None, kind });
        }
        for (i, mv) in o.movs.iter().enumerate() {
            if let Some(n) = mv.next {
                let k = movs.iter().position(|d| d.id == n).ok_or_else(|| anyhow!("motion: {what}: movement id={} has next={n}, which does not exist", mv.id))?;
                movs[i].next = Some(k);
            }
        }
        check_loops(&movs).with_context(|| format!("motion: {what}"))?;
        let mut begins = Vec::new();
        for b in &o.begins {
            let k = movs.iter().position(|d| d.id == b.mov).ok_or_else(|| anyhow!("motion: {what}: <begin mov={}> names a missing movement", b.mov))?;
            begins.push(Event { obj: me, mov: k, start: b.start, finish: b.finish.unwrap_or(-1.0) });
        }
        self.objs.push(Obj { reference: o.mkbound.map(u32::from), parent, movs, points, centers, active: Vec::new(), pos: ModPos::IDENTITY, moving: false });
        for c in &o.children {
            self.add(c, Some(me), dir)?;
        }
        self.events.extend(begins);
        Ok(())
    }

    /// JMotion::Prepare orders events by decreasing start with a swapping selection sort and
    /// then consumes them from the end; reproduced so events with equal starts activate in
    /// the same order (which decides composition order on one object).
    fn order_events(&mut self) {
        let e = &mut self.events;
        for c in 0..e.len() {
            for c2 in c + 1..e.len() {
                if e[c].start < e[c2].start {
                    e.swap(c, c2);
                }
            }
        }
        e.reverse();
    }

    /// Advances the motion from time t to t+dt (calls come in order, t = previous t+dt) and
    /// returns, per objreal ref (in increasing ref order), the motion of that step; refs not
    /// moving in this step are absent. "Moving" is DualSPHysics' notion: some movement other
    /// than wait/mvnull acted in the step (an mvrect of zero velocity still moves, by zero),
    /// or the parent moves. What a stopped object's particles should do (DualSPHysics hands
    /// the solver nothing for them) is the caller's business.
    pub fn step(&mut self, t: f64, dt: f64) -> Vec<(u32, StepMove)> {
        let tfin = t + dt;
        while self.next_event < self.events.len() && self.events[self.next_event].start < tfin {
            let e = &self.events[self.next_event];
            let o = &mut self.objs[e.obj];
            let a = Active::new(&o.movs, e.mov, e.start, e.finish);
            o.active.push(a);
            self.next_event += 1;
        }
        let mut out = Vec::new();
        for i in 0..self.objs.len() {
            let parent = self.objs[i].parent.and_then(|p| self.objs[p].moving.then_some(self.objs[p].pos));
            let o = &mut self.objs[i];
            if let Some(pp) = &parent {
                for p in &mut o.points {
                    *p = [pp.point(p[0]), pp.point(p[1])];
                }
            }
            let mut modif = false;
            if !o.active.is_empty() {
                o.pos = ModPos::IDENTITY;
                for a in &mut o.active {
                    modif |= advance(a, &o.movs, &mut o.points, &mut o.centers, &mut o.pos, t, dt);
                }
                o.active.retain(|a| tfin <= a.finish);
            }
            if let Some(pp) = &parent {
                if modif {
                    o.pos.mix(pp);
                } else {
                    o.pos = *pp;
                }
                modif = true;
            }
            o.moving = modif;
            if let (true, Some(r)) = (modif, o.reference) {
                out.push((
                    r,
                    match o.pos {
                        ModPos::Simple(d) => StepMove::Linear(d),
                        ModPos::Matrix(m) => StepMove::Matrix(m),
                    },
                ));
            }
        }
        out.sort_by_key(|&(r, _)| r);
        out
    }
}

/// One active movement over the step [t, t+dt] (the body of JMotionObj::ProcesTime's loop
/// over active movements). Returns whether anything moved. The arithmetic (what is
/// subtracted from what) is kept as in DualSPHysics so rounding of switch times agrees.
fn advance(a: &mut Active, movs: &[MovDef], points: &mut [[DVec3; 2]], centers: &mut [DVec3], pos: &mut ModPos, t: f64, dt: f64) -> bool {
    let tfin = t + dt;
    let mut modif = false;
    let mut dt2 = dt;
    let mut t2 = t;
    loop {
        let m = &movs[a.mov];
        let mut dtmov = if tfin > a.finish { a.finish - t2 } else { dt2 };
        let dtover = dt2 - dtmov;
        // A movement starting inside the step only moves for the part after its start.
        if t2 < a.start {
            dtmov -= a.start - t2;
        }
        if dtmov > 0.0 || a.flash {
            modif |= apply(a, m, points, centers, pos, t, dtmov);
        }
        let mut rep = false;
        if (dtover > 0.0 || dtmov == 0.0) && m.next.is_some() {
            a.next_mov(movs);
            dt2 = dtover;
            t2 = a.start;
            rep = t2 <= a.finish || a.flash;
        }
        if !rep {
            return modif;
        }
    }
}

/// Applies `dtmov` seconds of movement `m` (or, for a flash, all of it). `t` is the step's
/// start: file motions look up the file at (t - start) + dtmov past the file's first time,
/// as JMotionObj::ProcesTime does.
fn apply(a: &mut Active, m: &MovDef, points: &mut [[DVec3; 2]], centers: &mut [DVec3], pos: &mut ModPos, t: f64, dtmov: f64) -> bool {
    let tt = if a.flash { -m.time } else { dtmov };
    // Circular motions turn the reference point and translate the object by its
    // displacement (the object itself does not turn).
    let mut circle = |ang: f64, axis: usize, center: usize, pos: &mut ModPos| {
        let [p1, p2] = points[axis];
        let r = matrix_rot(ang, p1, p2);
        let c0 = points[center][0];
        let c1 = r.transform_point3(c0);
        pos.translate(c1 - c0);
        points[center] = [c1, c1];
    };
    match &m.kind {
        Kind::Still => return false,
        Kind::Rect { vel } => pos.translate(*vel * tt),
        Kind::RectAce { ace, .. } => {
            let at = *ace * tt;
            pos.translate(a.vel * tt + 0.5 * at * tt);
            a.vel += at;
        }
        Kind::Rot { vel, axis } => {
            let [p1, p2] = points[*axis];
            pos.transform(&matrix_rot(vel * tt, p1, p2));
        }
        Kind::RotAce { ace, axis, .. } => {
            let at = ace * tt;
            let [p1, p2] = points[*axis];
            pos.transform(&matrix_rot(a.velang * tt + 0.5 * at * tt, p1, p2));
            a.velang += at;
        }
        Kind::Cir { vel, axis, center } => circle(vel * tt, *axis, *center, pos),
        Kind::CirAce { ace, axis, center, .. } => {
            let at = ace * tt;
            circle(a.velang * tt + 0.5 * at * tt, *axis, *center, pos);
            a.velang += at;
        }
        Kind::RectSinu { freq, ampl, .. } => {
            // Axes without amplitude keep their phase (JMotionObj::ProcesTime skips them).
            let mut d = DVec3::ZERO;
            for k in 0..3 {
                if ampl[k] != 0.0 {
                    let s0 = ampl[k] * a.phase[k].sin();
                    a.phase[k] += freq[k] * (2.0 * PI) * tt;
                    d[k] = ampl[k] * a.phase[k].sin() - s0;
                }
            }
            pos.translate(d);
        }
        Kind::RotSinu { freq, ampl, axis, .. } => {
            let s0 = ampl * a.phaseuni.sin();
            a.phaseuni += freq * (PI + PI) * tt;
            let [p1, p2] = points[*axis];
            pos.transform(&matrix_rot(ampl * a.phaseuni.sin() - s0, p1, p2));
        }
        Kind::CirSinu { freq, ampl, axis, center, .. } => {
            let s0 = ampl * a.phaseuni.sin();
            a.phaseuni += freq * (PI + PI) * tt;
            circle(ampl * a.phaseuni.sin() - s0, *axis, *center, pos);
        }
        Kind::RectFile { times, pos: p } => {
            let tf = file_time(a, times, t, tt);
            let new = datafile::interp(times, p, tf);
            pos.translate(new - a.last_pos);
            a.last_pos = new;
        }
        Kind::RotFile { times, ang, axis } => {
            let tf = file_time(a, times, t, tt);
            let new = datafile::interp(times, ang, tf);
            let [p1, p2] = points[*axis];
            pos.transform(&matrix_rot(new - a.last_ang, p1, p2));
            a.last_ang = new;
        }
        Kind::RotAdvFile { times, ang, center, axes, intrinsic } => {
            let tf = file_time(a, times, t, tt);
            let new = datafile::interp(times, ang, tf);
            pos.replace(rotate_xyz(a.last_angs, new, *center, *axes, *intrinsic));
            a.last_angs = new;
        }
        Kind::PathFile { times, pos: p, ang, center, movecenter, axes, intrinsic } => {
            let tf = file_time(a, times, t, tt);
            let newpos = datafile::interp(times, p, tf);
            let d = newpos - a.last_pos;
            let new = datafile::interp(times, ang, tf);
            if *movecenter {
                centers[*center] += d;
            }
            pos.replace(rotate_xyz(a.last_angs, new, centers[*center], *axes, *intrinsic));
            pos.translate(d);
            a.last_angs = new;
            a.last_pos = newpos;
        }
    }
    true
}

/// The file time a data-file movement reads at the end of `tt` seconds of it in the step
/// starting at `t`: (t − start) + tt past the file's first time (JMotionObj::ProcesTime).
fn file_time(a: &Active, times: &[f64], t: f64, tt: f64) -> f64 {
    (t - a.start).max(0.0) + times[0] + tt
}

/// Angles read from a data file in radians become degrees (JMotionDataRotAxis::LoadFileAng,
/// JMotionDataRotEuler::LoadFile3Ang, JMotionDataPath::LoadPathFile; positions stay metres).
fn file_degrees<T: std::ops::MulAssign<f64>>(radians: bool, ang: &mut [T]) {
    if radians {
        ang.iter_mut().for_each(|a| *a *= TODEG);
    }
}

/// Parsed movement → kinematic definition, converting units as JMotion::MovAdd* do and
/// loading data files.
fn convert(k: &MovKind, radians: bool, points: &mut Vec<[DVec3; 2]>, centers: &mut Vec<DVec3>, dir: &Path) -> Result<Kind> {
    let deg = |v: f64| if radians { v * TODEG } else { v };
    let phase = |v: f64| if radians { v } else { v * TORAD };
    let mut axis = |p1: DVec3, p2: DVec3| {
        points.push([p1, p2]);
        points.len() - 1
    };
    Ok(match k {
        MovKind::Wait | MovKind::Null => Kind::Still,
        MovKind::Rect { vel } => Kind::Rect { vel: *vel },
        MovKind::RectAce { ace, velini } => Kind::RectAce { ace: *ace, velini: *velini },
        MovKind::Rot { vel, p1, p2 } => Kind::Rot { vel: deg(*vel), axis: axis(*p1, *p2) },
        MovKind::RotAce { ace, velini, p1, p2 } => Kind::RotAce { ace: deg(*ace), velini: velini.map(deg), axis: axis(*p1, *p2) },
        MovKind::Cir { vel, p1, p2, center } => {
            let ax = axis(*p1, *p2);
            Kind::Cir { vel: deg(*vel), axis: ax, center: axis(*center, *center) }
        }
        MovKind::CirAce { ace, velini, p1, p2, center } => {
            let ax = axis(*p1, *p2);
            Kind::CirAce { ace: deg(*ace), velini: velini.map(deg), axis: ax, center: axis(*center, *center) }
        }
        MovKind::RectSinu { freq, ampl, phase: ph } => {
            Kind::RectSinu { freq: *freq, ampl: *ampl, phase: ph.map(|p| DVec3::new(phase(p.x), phase(p.y), phase(p.z))) }
        }
        MovKind::RotSinu { freq, ampl, phase: ph, p1, p2 } => {
            Kind::RotSinu { freq: *freq, ampl: deg(*ampl), phase: ph.map(phase), axis: axis(*p1, *p2) }
        }
        MovKind::CirSinu { freq, ampl, phase: ph, p1, p2, center } => {
            let ax = axis(*p1, *p2);
            Kind::CirSinu { freq: *freq, ampl: deg(*ampl), phase: ph.map(phase), axis: ax, center: axis(*center, *center) }
        }
        MovKind::RectFile { file, fields, fieldtime, fieldx, fieldy, fieldz } => {
            let (times, pos) = datafile::read_positions(&datafile::resolve(dir, file), *fields, *fieldtime, [*fieldx, *fieldy, *fieldz])?;
            Kind::RectFile { times, pos }
        }
        MovKind::RotFile { file, p1, p2 } => {
            let (times, mut ang) = datafile::read_series(&datafile::resolve(dir, file), "angle")?;
            file_degrees(radians, &mut ang);
            Kind::RotFile { times, ang, axis: axis(*p1, *p2) }
        }
        MovKind::RotAdvFile { file, fields, fieldtime, fieldang, center, intrinsic, axes } => {
            let (times, mut g) = datafile::read_triples(&datafile::resolve(dir, file), *fields, *fieldtime, &[*fieldang])?;
            let mut ang = g.remove(0);
            file_degrees(radians, &mut ang);
            Kind::RotAdvFile { times, ang, center: *center, axes: *axes, intrinsic: *intrinsic }
        }
        MovKind::PathFile { file, fields, fieldtime, fieldpos, fieldang, center, movecenter, intrinsic, axes } => {
            let (times, mut g) = datafile::read_triples(&datafile::resolve(dir, file), *fields, *fieldtime, &[*fieldpos, *fieldang])?;
            let (pos, mut ang) = (g.remove(0), g.remove(0));
            file_degrees(radians, &mut ang);
            centers.push(*center);
            Kind::PathFile { times, pos, ang, center: centers.len() - 1, movecenter: *movecenter, axes: *axes, intrinsic: *intrinsic }
        }
        MovKind::Other(name) => bail!("motion type <{name}> is not supported"),
    })
}

/// A `next` cycle whose movements all take no time (durations ≤ 0) would be followed
/// forever within one step (DualSPHysics hangs on it); refuse it up front.
fn check_loops(movs: &[MovDef]) -> Result<()> {
    for s in 0..movs.len() {
        let mut seen = vec![false; movs.len()];
        let mut k = s;
        let mut timeless = true;
        loop {
            if seen[k] {
                if k == s && timeless {
                    bail!("the movements from id={} loop through `next` without any positive duration", movs[s].id);
                }
                break;
            }
            seen[k] = true;
            timeless &= movs[k].time <= 0.0;
            match movs[k].next {
                Some(n) => k = n,
                None => break,
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
