//! The resolved run configuration ("what this case needs"), decided once before the solver
//! starts: dimension, kernel, viscosity, density diffusion, shifting, step algorithm, dt
//! settings, domain, exclusion limits and output times. The solver never sees XML; it gets a
//! [`Scene`] and the initial particles.
//!
//! Sources: spec §1.6 (parameters and their defaults, `simulationdomain`), §3 (the scheme),
//! DualSPHysics' command line help for the overrides.

use std::fmt;
use std::path::Path;

use anyhow::{anyhow, bail, Context, Result};

use crate::case::{Case, Constants, Stage};
use crate::output::format::g;
use crate::solver::timetable::{FixedDt, TimeTable};
use crate::io::partdata::PartData;
use crate::particles::{BlockKind, Blocks, ParticleSet};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    D2,
    D3,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KernelKind {
    /// Cubic spline with tensile correction (Monaghan & Lattanzio 1985; Monaghan 2000).
    Cubic,
    /// Wendland C2 (Wendland 1995), DualSPHysics' default.
    Wendland,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Viscosity {
    /// Monaghan (1992) artificial viscosity; `alpha` = Visco.
    Artificial { alpha: f64 },
    /// Lo & Shao (2002) laminar viscosity; `nu` = kinematic viscosity.
    Laminar { nu: f64 },
    /// Laminar + SPS turbulence (Dalrymple & Rogers 2006).
    LaminarSps { nu: f64 },
}

impl Viscosity {
    pub fn value(&self) -> f64 {
        match *self {
            Viscosity::Artificial { alpha } => alpha,
            Viscosity::Laminar { nu } | Viscosity::LaminarSps { nu } => nu,
        }
    }
    /// `ViscoType` of Part_Head (1 artificial, 2 laminar+SPS, 3 laminar).
    pub fn code(&self) -> u32 {
        match self {
            Viscosity::Artificial { .. } => 1,
            Viscosity::LaminarSps { .. } => 2,
            Viscosity::Laminar { .. } => 3,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ddt {
    None,
    /// 1: Molteni & Colagrossi (2009).
    Molteni,
    /// 2: Fourtakas et al. (2019), inner fluid particles only.
    Fourtakas,
    /// 3: Fourtakas et al. (2019), all fluid particles.
    FourtakasFull,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepAlgorithm {
    Verlet { euler_every: u32 },
    Symplectic,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShiftMode {
    None,
    IgnoreBound,
    IgnoreFixed,
    Full,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shifting {
    pub mode: ShiftMode,
    pub coef: f64,
    pub tfs: f64,
}

/// Velocity gradient of the non-Newtonian solver (`VelocityGradientType`, spec §2.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VelGrad {
    /// 1: one finite-difference estimate per pair (Fan et al. 2010), η per pair.
    Fda,
    /// 2: the SPH gradient per particle, η per particle.
    Sph,
}

/// Viscous term of the non-Newtonian solver (`ViscoTreatment` 2 or 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NnVisco {
    /// 2: Morris et al. (1997) laminar term with the effective viscosity.
    Morris,
    /// 3: the constitutive equation, τ = 2ηD and its SPH divergence.
    ConstEq,
}

/// Which effective-viscosity law (see `solver::rheology`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HbpLaw {
    /// DualSPHysics 5.0-NNewtonian's `GetEta_Effective` with its |D| (the default).
    DualSphysics,
    /// Papanastasiou (1987) as published, with γ̇ = sqrt(2 D:D) (`HbpLaw` = 2, `--hbplaw published`).
    Published,
}

/// One phase, resolved (spec §2.1): EOS, mass, sound speed and rheology.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseConst {
    pub mkfluid: u16,
    pub rho0: f64,
    pub gamma: f64,
    pub b: f64,
    /// `csound`, or 0 when the phase gives none: DualSPHysics then uses 0 as the phase's c̄
    /// in the density diffusion term, which switches DDT off for that phase.
    pub cs: f64,
    pub mass: f64,
    pub hbp: crate::solver::rheology::HbpParams,
    /// rsph's Coulomb bed friction (`<bedfriction>`, `solver::bed_friction`).
    pub bed: Option<BedFriction>,
}

/// A phase's bed friction, resolved: tan φ_b, and the pore pressure's still-water level and
/// ρ_w·|g| (None: dry bed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BedFriction {
    pub angle_deg: f64,
    pub mu: f64,
    pub pore: Option<(f64, f64)>,
}

/// The multiphase non-Newtonian configuration (`RheologyTreatment` = 2 with `<nnphases>`).
#[derive(Debug, Clone, PartialEq)]
pub struct MultiPhase {
    /// Sorted by mkfluid, as DualSPHysics sorts them.
    pub phases: Vec<PhaseConst>,
    /// Phase index of each mk block of the particle set (None for boundary blocks).
    pub block_phase: Vec<Option<u8>>,
    pub grad: VelGrad,
    pub visco: NnVisco,
    pub law: HbpLaw,
    /// λ of the viscous time-step limit dt3 = h²/(η_max·λ).
    pub relaxation_dt: f64,
}

impl MultiPhase {
    /// The published law with the SPH gradient and Morris' term takes the plastic part of the
    /// stress as a divergence (`solver::multiphase::particle_eta` says why).
    pub fn splits_plastic_stress(&self) -> bool {
        self.law == HbpLaw::Published && self.grad == VelGrad::Sph && self.visco == NnVisco::Morris
    }
}

/// Command-line overrides (`-tmax:`, `-cfl:`, ...). `None` keeps the case's value.
#[derive(Debug, Clone, Default)]
pub struct Overrides {
    pub tmax: Option<f64>,
    pub tout: Option<f64>,
    pub cfl: Option<f64>,
    pub step: Option<StepAlgorithm>,
    pub kernel: Option<KernelKind>,
    pub visco: Option<Viscosity>,
    pub ddt: Option<u32>,
    pub ddt_value: Option<f64>,
    pub shifting: Option<ShiftMode>,
    pub rhop_out: Option<(f64, f64)>,
    pub hbp_law: Option<HbpLaw>,
    /// `-dbc`, `-mdbc`, `-mdbc_noslip`, `-mdbc_freeslip`.
    pub boundary: Option<Boundary>,
    /// The slip mode `-mdbc*` gives (with `boundary` Mdbc).
    pub slip: Option<Slip>,
}

/// The wall treatment (`Boundary`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Boundary {
    /// Dynamic boundary conditions (`dbc.rs`).
    Dbc,
    /// Modified DBC (`mdbc.rs`), in one of its slip modes ([`Slip`]).
    Mdbc,
}

/// mDBC's `SlipMode`: what the wall particles' velocity is (DualSPHysics v5.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slip {
    /// 1, "DBC vel=0": the imposed velocity; the density by the first-order extrapolation.
    Vel0,
    /// 2, "No-slip": the ghost node's velocity mirrored through the wall's.
    NoSlip,
    /// 3, "Free-slip": the ghost node's velocity.
    FreeSlip,
}

impl Slip {
    /// DualSPHysics' name (JSph::GetSlipName).
    pub fn name(self) -> &'static str {
        match self {
            Slip::Vel0 => "DBC vel=0",
            Slip::NoSlip => "No-slip",
            Slip::FreeSlip => "Free-slip",
        }
    }
}

/// Everything the solver and the writers need, resolved.
#[derive(Debug, Clone)]
pub struct Scene {
    pub case_name: String,
    pub dim: Dim,
    pub posy2d: f64,
    pub kernel: KernelKind,
    pub visco: Viscosity,
    pub visco_bound_factor: f64,
    pub ddt: Ddt,
    pub ddt_value: f64,
    pub shifting: Shifting,
    pub step: StepAlgorithm,
    pub cfl: f64,
    /// First step of Symplectic (and DtIni of the log), s.
    pub dt_ini: f64,
    pub dt_min: f64,
    /// `DtFixed` or `DtFixedFile`: the dt of every step, instead of the variable one.
    pub dt_fixed: Option<FixedDt>,
    /// `ViscoTime`: Visco follows this table (the viscosity of each step from its start time).
    pub visco_time: Option<TimeTable>,
    pub dt_all_particles: bool,
    pub dp: f64,
    pub h: f64,
    pub b: f64,
    pub cs0: f64,
    pub gamma: f64,
    pub rho0: f64,
    pub gravity: [f64; 3],
    pub mass_bound: f64,
    pub mass_fluid: f64,
    /// Particle bounding box of the initial state (CasePosMin/Max).
    pub case_min: [f64; 3],
    pub case_max: [f64; 3],
    /// Simulation domain (MapRealPosMin/Max, spec §1.6). Fluid leaving it is excluded.
    pub domain_min: [f64; 3],
    pub domain_max: [f64; 3],
    pub rhop_out: (f64, f64),
    /// Periodic axes: the shift a particle gets when it leaves through the axis' maximum
    /// face (−length along the axis, plus the `…PeriodicInc…` offsets on the others); it
    /// gets minus that shift when it leaves through the minimum face.
    pub periodic: [Option<[f64; 3]>; 3],
    pub time_max: f64,
    pub time_out: f64,
    /// `<special><timeout>`: from `time` on, output every `interval`.
    pub timeout_table: Vec<(f64, f64)>,
    pub save_pos_double: bool,
    pub min_fluid_stop: f64,
    /// `WrnPartsOut`: the warnings on many excluded particles, at each PART.
    pub wrn_parts_out: bool,
    /// Notes for Run.out: case features that are read but not modelled (gauges, ...).
    pub notes: Vec<String>,
    /// `<special><initialize><fluidvelocity>`: velocities set before the first step.
    pub init_velocity: Vec<crate::solver::initialize::InitVelocity>,
    /// mDBC: `<special><initialize><boundnormal_set>` (DBC: empty).
    pub init_normals: Vec<crate::solver::initialize::InitNormal>,
    /// `<special><accinputs>` (empty: no imposed acceleration, no per-step work).
    pub acc_inputs: Vec<crate::solver::accinput::AccInput>,
    /// `<special><savedt>` (None: no dt statistics are kept).
    pub savedt: Option<crate::case::special::SaveDt>,
    /// `<special><gauges>`, resolved (empty: no gauge work at all).
    pub gauges: Vec<crate::gauges::GaugeConfig>,
    /// Non-Newtonian phases (None: the Newtonian solver, which pays nothing for them).
    pub multiphase: Option<MultiPhase>,
    /// mDBC's slip mode (Vel0 with DBC walls, where it means nothing).
    pub slip: Slip,
    /// Imposed boundary motion (None: no moving particles, the boundary is sorted once).
    pub motion: Option<SceneMotion>,
    pub boundary: Boundary,
    /// Floating bodies (None: no floating particles, nothing of them in the loop).
    pub floating: Option<SceneFloating>,
}

/// A case's floating bodies and how they meet the rest.
#[derive(Debug, Clone)]
pub struct SceneFloating {
    pub bodies: Vec<crate::particles::FloatBody>,
    /// RigidAlgorithm 1: the bodies feel the walls and each other through the SPH sums; 0
    /// ("collision-free"): only the fluid.
    pub collide: bool,
    /// FtPause: the bodies stay frozen until this time, s.
    pub pause: f64,
}

/// What of the scene decides whether its floating bodies can be modelled.
struct FloatingUse {
    boundary: Boundary,
    shifting: ShiftMode,
    multiphase: bool,
    periodic: bool,
    massfluid: f64,
}

/// The floating bodies of a case, refused where rsph does not model them as DualSPHysics does.
fn floating(case: &Case, ps: &ParticleSet, u: &FloatingUse) -> Result<Option<SceneFloating>> {
    if ps.count(BlockKind::Floating) == 0 {
        return Ok(None);
    }
    let file = case.file.display();
    let nblocks = ps.blocks.iter().filter(|b| b.kind == BlockKind::Floating).count();
    if ps.floats.len() != nblocks {
        bail!("{file}: {nblocks} floating blocks but data for {} floating bodies", ps.floats.len());
    }
    let p = &case.params;
    let collide = match p.rigid_algorithm {
        0 => false,
        1 => true,
        2 => bail!("{file}: unsupported: RigidAlgorithm=2 (DEM contact between floating bodies and walls)"),
        3 => bail!("{file}: unsupported: RigidAlgorithm=3 (Project Chrono)"),
        v => bail!("{file}: RigidAlgorithm={v} is not 0..3"),
    };
    if u.boundary == Boundary::Mdbc {
        bail!("{file}: unsupported: floating bodies with mDBC walls (Boundary=2)");
    }
    if u.shifting != ShiftMode::None {
        bail!("{file}: unsupported: floating bodies with shifting");
    }
    if u.multiphase {
        bail!("{file}: unsupported: floating bodies with <nnphases>");
    }
    if u.periodic {
        bail!("{file}: unsupported: floating bodies with periodic boundaries");
    }
    let massp = ps.floats[0].masspart;
    if let Some(f) = ps.floats.iter().find(|f| f.masspart != massp) {
        bail!("{file}: unsupported: floating bodies with different particle masses (masspart {} of mkbound {} against {massp})", f.masspart, f.mkbound);
    }
    if massp > 1.2 * u.massfluid {
        // DELTA_HEAVYFLOATING: DualSPHysics then diffuses density towards such bodies.
        bail!("{file}: unsupported: floating particles heavier than 1.2 MassFluid (masspart {massp})");
    }
    Ok(Some(SceneFloating { bodies: ps.floats.clone(), collide, pause: p.ft_pause }))
}

/// What an mDBC run needs of its case, checked as DualSPHysics v5.4 checks it
/// (JSph::ConfigBoundNormals): no NoPenetration with the slip modes, normals in the input or from
/// `<boundnormal_set>`, at least one boundary particle with a normal; the count of those
/// without one goes to Run.out. Returns the resolved `<boundnormal_set>`s.
fn mdbc_normals(case: &Case, ps: &ParticleSet, slip: Slip, multiphase: bool, periodic: &[Option<[f64; 3]>; 3], notes: &mut Vec<String>) -> Result<Vec<crate::solver::initialize::InitNormal>> {
    let file = case.file.display();
    let p = &case.params;
    if slip != Slip::Vel0 && p.no_penetration {
        bail!("{file}: unsupported: mDBC NoPenetration=true (the penetration control of v5.4); rsph has SlipMode 2 and 3 without it");
    }
    if multiphase {
        notes.push("mDBC with <nnphases> is rsph's extension (DualSPHysics-NNewtonian has DBC walls only): the walls take the pressure of the phases at their ghost nodes; see src/solver/mdbc.rs".into());
    }
    if periodic.iter().any(Option::is_some) {
        bail!("{file}: unsupported: mDBC with periodic boundaries");
    }
    let sets: Vec<_> = case.special.init_normals.iter().map(|d| crate::solver::initialize::InitNormal::new(d, ps)).collect();
    let nb = ps.nbound() as usize;
    if ps.bound_nor.is_empty() && sets.is_empty() {
        bail!("{file}: no normal data for mDBC in the input (the .bi4 has no BoundNor and there is no <special><initialize><boundnormal_set>)");
    }
    let ids: Vec<u32> = (0..nb as u32).collect();
    let nor = crate::solver::initialize::bound_normals(&ps.bound_nor, &sets, &ids, &ps.pos[..nb]);
    let null = nor.iter().filter(|n| **n == [0.0; 3]).count();
    if null == nb {
        bail!("{file}: no valid normal vectors for using mDBC");
    }
    if null > 0 {
        notes.push(format!("mDBC: {null} of {nb} fixed or moving boundary particles have no normal (they stay DBC)"));
    }
    Ok(sets)
}

/// The case's `<motion>` and which object moves each moving block.
#[derive(Debug, Clone)]
pub struct SceneMotion {
    pub motion: crate::case::motion::Motion,
    /// Folder the motion's data files are relative to (the case's).
    pub dir: std::path::PathBuf,
    /// Per moving block: its first id, particle count and the objreal `ref` that moves it.
    pub blocks: Vec<(u32, u32, u32)>,
}

/// Pairs every moving block with its motion object (DualSPHysics: "The number of mobile
/// objects do not match the predefined motions"): objreal refs are mkbounds in `<casedef>`
/// and GenCase's refmotion indices in `<execution>`.
fn scene_motion(case: &Case, ps: &ParticleSet) -> Result<Option<SceneMotion>> {
    let moving: Vec<&crate::particles::MkBlock> = ps.blocks.iter().filter(|b| b.kind == BlockKind::Moving).collect();
    if moving.is_empty() {
        return Ok(None);
    }
    let m = &case.motion;
    let refs: Vec<u32> = m.moving_mkbounds().into_iter().map(u32::from).collect();
    let mut blocks = Vec::new();
    for b in &moving {
        let key = if m.by_refmotion { b.refmotion } else { Some(u32::from(b.mktype)) };
        let key = key.filter(|k| refs.contains(k)).ok_or_else(|| {
            anyhow!("{}: moving particles mkbound={} have no <objreal> in <motion> (refs there: {:?})", case.file.display(), b.mktype, refs)
        })?;
        blocks.push((b.begin as u32, b.count as u32, key));
    }
    for r in &refs {
        if !blocks.iter().any(|b| b.2 == *r) {
            let what = if m.by_refmotion { "refmotion" } else { "mkbound" };
            bail!("{}: <objreal ref=\"{r}\"> moves no particles (no moving block has {what} {r})", case.file.display());
        }
    }
    Ok(Some(SceneMotion { motion: m.clone(), dir: case.dir.clone(), blocks }))
}

/// Each `<accinput>` with the Idp ranges of its mkfluid blocks (JDsAccInput::Init refuses an
/// mk that has no fluid, or one given twice).
fn acc_inputs(case: &Case, ps: &ParticleSet) -> Result<Vec<crate::solver::accinput::AccInput>> {
    let mut seen = Vec::new();
    let mut out = Vec::new();
    for def in &case.special.accinputs {
        for &mk in &def.mkfluid {
            if seen.contains(&mk) {
                bail!("{}: <accinput>: an input already exists for mkfluid={mk}", case.file.display());
            }
            seen.push(mk);
            if ps.fluid_ids(|m| m == mk).is_empty() {
                bail!("{}: <accinput>: the mkfluid {mk} with imposed acceleration is not present in the simulation", case.file.display());
            }
        }
        let ids = ps.fluid_ids(|m| def.mkfluid.contains(&m));
        out.push(crate::solver::accinput::AccInput::new(def, ids, &case.dir)?);
    }
    Ok(out)
}

/// DualSPHysics' `BORDER_MAP`: the default domain is the particle box plus 0.05·h.
pub const BORDER_MAP: f64 = 0.05;

impl Scene {
    /// Resolves a case and its particles. Refuses what the solver cannot model, with the case
    /// reader's message.
    pub fn new(case: &Case, constants: &Constants, particles: &ParticleSet, ov: &Overrides) -> Result<Scene> {
        let p = &case.params;
        let boundary = ov.boundary.unwrap_or(if p.boundary == 2 { Boundary::Mdbc } else { Boundary::Dbc });
        let slip = match (boundary, ov.slip) {
            (Boundary::Dbc, _) => Slip::Vel0,
            (Boundary::Mdbc, Some(s)) => s,
            (Boundary::Mdbc, None) => match p.slip_mode {
                1 => Slip::Vel0,
                2 => Slip::NoSlip,
                3 => Slip::FreeSlip,
                v => bail!("{}: SlipMode={v}: slip mode is not valid (1: DBC vel=0, 2: no-slip, 3: free-slip)", case.file.display()),
            },
        };
        p.check_required().map_err(|e| anyhow!("{e}"))?;
        if let Some(u) = case.blockers(Stage::Solver).next() {
            return Err(anyhow!("{}", u.to_error()));
        }
        let motion = scene_motion(case, particles)?;
        if particles.count(BlockKind::Fluid) == 0 {
            bail!("{}: the case has no fluid particles", case.file.display());
        }
        let c = constants;
        let dim = if c.data2d { Dim::D2 } else { Dim::D3 };
        let kernel = ov.kernel.unwrap_or(if p.kernel == 1 { KernelKind::Cubic } else { KernelKind::Wendland });
        let visco = ov.visco.unwrap_or(match p.visco_treatment {
            2 => Viscosity::LaminarSps { nu: p.visco },
            3 => Viscosity::Laminar { nu: p.visco },
            _ => Viscosity::Artificial { alpha: p.visco },
        });
        let ddt = match ov.ddt.unwrap_or(p.density_dt) {
            0 => Ddt::None,
            1 => Ddt::Molteni,
            2 => Ddt::Fourtakas,
            3 => Ddt::FourtakasFull,
            v => bail!("DDT type {v} is not 0..3"),
        };
        if matches!(ddt, Ddt::Fourtakas | Ddt::FourtakasFull) {
            // The hydrostatic density difference is evaluated by a series (solver::ddt).
            let x = c.rhop0 * c.gravity.z.abs() / c.b * 2.0 * c.h;
            if x >= crate::solver::ddt::RHO_H_MAX_X {
                bail!("DDT Fourtakas: rho0*|gz|/B*2h = {x:.3} is not small (>= {}); the speed of sound is too low for this case", crate::solver::ddt::RHO_H_MAX_X);
            }
        }
        let shift_mode = ov.shifting.unwrap_or(match p.shifting {
            1 => ShiftMode::IgnoreBound,
            2 => ShiftMode::IgnoreFixed,
            3 => ShiftMode::Full,
            _ => ShiftMode::None,
        });
        let step = ov.step.unwrap_or(if p.step_algorithm == 2 {
            StepAlgorithm::Symplectic
        } else {
            StepAlgorithm::Verlet { euler_every: p.verlet_steps }
        });
        let h = c.h;
        let cs0 = c.cs0;
        let dt_ini = if p.dt_ini > 0.0 { p.dt_ini } else { h / cs0 };
        let table = |(file, at): &(String, crate::case::Loc), what: &str| {
            TimeTable::load(&crate::motion::datafile::resolve(&case.dir, file), what).map_err(|e| anyhow!("{at}: {e:#}"))
        };
        let dt_fixed = match (&p.dt_fixed_file, p.dt_fixed > 0.0) {
            (Some((_, at)), true) => bail!("{at}: the parameters DtFixed and DtFixedFile cannot be used at the same time"),
            (Some(f), false) => Some(FixedDt::Table(table(f, "dt (ms)")?)),
            (None, true) => Some(FixedDt::Value(p.dt_fixed)),
            (None, false) => None,
        };
        let visco_time = p.visco_time.as_ref().map(|f| table(f, "Visco")).transpose()?;
        let acc_inputs = acc_inputs(case, particles)?;
        let mut dt_min = if p.dt_min > 0.0 { p.dt_min } else { p.coef_dt_min * h / cs0 };
        let (case_min, case_max) = particles.bbox().ok_or_else(|| anyhow!("the case has no particles"))?;
        // DualSPHysics keeps KernelH in single precision; the border is computed from it.
        let border = BORDER_MAP * (h as f32 as f64);
        let (mut dmin, mut dmax) = match &p.domain {
            Some(d) => d.apply(case_min, case_max, border),
            None => (case_min.map(|v| v - border), case_max.map(|v| v + border)),
        };
        if dim == Dim::D2 {
            // The y entries of <simulationdomain> are ignored in 2D.
            dmin[1] = case_min[1] - border;
            dmax[1] = case_max[1] + border;
        }
        let per = p.periodic;
        let axes = [per.x, per.y, per.z];
        if dim == Dim::D2 && per.y {
            bail!("{}: periodicity in y is not allowed in a 2D case", case.file.display());
        }
        // On a periodic axis the domain is the particle box plus dp/2 on each side, so the
        // lattice continues across the face with spacing dp (DualSPHysics: MapRealPos
        // (-0.0125)-(2.0125) for particles 0..2 at dp 0.025, PeriodicXinc=(-2.025,0,0));
        // <simulationdomain> does not resize it.
        let mut periodic = [None; 3];
        for k in 0..3 {
            if axes[k] {
                dmin[k] = case_min[k] - 0.5 * c.dp;
                dmax[k] = case_max[k] + 0.5 * c.dp;
                let mut shift = [per.xinc, per.yinc, per.zinc][k];
                shift[k] = -(dmax[k] - dmin[k]);
                if dim == Dim::D2 {
                    shift[1] = 0.0;
                }
                periodic[k] = Some(shift);
            }
        }
        for k in 0..3 {
            if dmin[k] > case_min[k] || dmax[k] < case_max[k] {
                bail!(
                    "the simulation domain ({:?})-({:?}) does not contain all particles ({:?})-({:?})",
                    dmin, dmax, case_min, case_max
                );
            }
        }
        let rhop_out = ov.rhop_out.unwrap_or((p.rhop_out_min, p.rhop_out_max));
        let time_max = ov.tmax.unwrap_or(p.time_max);
        let time_out = ov.tout.unwrap_or(p.time_out);
        if !(time_out > 0.0) {
            bail!("TimeOut must be > 0, is {time_out}");
        }
        if !(time_max >= 0.0) {
            bail!("TimeMax must be >= 0, is {time_max}");
        }
        let cfl = ov.cfl.unwrap_or(c.cflnumber);
        if !(cfl > 0.0) {
            bail!("CFL number must be > 0, is {cfl}");
        }
        let mut notes = Vec::new();
        let multiphase = multiphase(case, c, particles, ov, &mut notes)?;
        if multiphase.is_some() {
            // DualSPHysics' ConfigConstantsMP: CoefDtMin·1e-5 replaces DtMin, given or not.
            dt_min = p.coef_dt_min * 1e-5 * h / cs0;
            if ddt != Ddt::None && multiphase.as_ref().is_some_and(|m| m.phases.iter().any(|ph| ph.cs == 0.0)) {
                notes.push("DDT is off for the phases without <csound> (DualSPHysics uses c=0 for them)".into());
            }
            if let Some((_, at)) = &p.visco_time {
                bail!("{at}: unsupported: ViscoTime in a case with <nnphases> (each phase has its own visco) at {}", at.path);
            }
        }
        let init_normals = match boundary {
            Boundary::Dbc => {
                if let Some(n) = &case.normals {
                    notes.push(format!("<casedef><normals> ({}) is not used: the walls are DBC", n.at));
                }
                Vec::new()
            }
            Boundary::Mdbc => {
                if slip != Slip::Vel0 && motion.is_some() && multiphase.is_some() {
                    bail!("{}: unsupported: mDBC SlipMode {} with moving boundaries and <nnphases> (the multiphase loops take slip-mode walls as fixed)", case.file.display(), slip.name());
                }
                mdbc_normals(case, particles, slip, multiphase.is_some(), &periodic, &mut notes)?
            }
        };
        let floating = floating(case, particles, &FloatingUse { boundary, shifting: shift_mode, multiphase: multiphase.is_some(), periodic: periodic.iter().any(Option::is_some), massfluid: c.massfluid })?;
        if multiphase.as_ref().is_some_and(|m| m.phases.iter().any(|ph| ph.bed.is_some())) && (motion.is_some() || floating.is_some()) {
            bail!("{}: unsupported: <bedfriction> with moving or floating boundaries (the bed friction takes the walls as fixed)", case.file.display());
        }
        if !case.special.outputparts.is_empty() {
            notes.push("<special><outputparts> filters are ignored: every particle is saved".into());
        }
        if dim == Dim::D3 || ddt == Ddt::None {
        } else if c.gravity.x != 0.0 || c.gravity.y != 0.0 {
            notes.push("DDT Fourtakas uses only gravity z for its hydrostatic part".into());
        }
        Ok(Scene {
            case_name: case.name.clone(),
            dim,
            posy2d: c.data2d_posy,
            kernel,
            visco,
            visco_bound_factor: p.visco_bound_factor,
            ddt,
            ddt_value: ov.ddt_value.unwrap_or(p.density_dt_value),
            shifting: Shifting { mode: shift_mode, coef: p.shift_coef, tfs: p.shift_tfs },
            step,
            cfl,
            dt_ini,
            dt_min,
            dt_fixed,
            visco_time,
            savedt: case.special.savedt.clone(),
            acc_inputs,
            init_normals,
            init_velocity: case.special.init_velocity.iter().map(|d| crate::solver::initialize::InitVelocity::new(d, particles)).collect(),
            dt_all_particles: p.dt_all_particles,
            dp: c.dp,
            h,
            b: c.b,
            cs0,
            gamma: c.gamma,
            rho0: c.rhop0,
            gravity: [c.gravity.x, c.gravity.y, c.gravity.z],
            mass_bound: c.massbound,
            mass_fluid: c.massfluid,
            case_min,
            case_max,
            domain_min: dmin,
            domain_max: dmax,
            rhop_out,
            periodic,
            time_max,
            time_out,
            timeout_table: case.special.timeout.clone(),
            save_pos_double: p.save_pos_double,
            min_fluid_stop: p.min_fluid_stop,
            wrn_parts_out: p.wrn_parts_out,
            notes,
            gauges: crate::gauges::configure(
                &case.special.gauges,
                &crate::gauges::Consts::new(dim == Dim::D3, c.dp, h, c.massfluid, c.massbound, c.b, c.rhop0, c.gamma, dmin, dmax),
                time_max,
                time_out,
                particles,
            )?,
            multiphase,
            motion,
            boundary,
            slip,
            floating,
        })
    }

    /// The next output time after `t` (TimeOut, or the `<special><timeout>` table).
    pub fn next_output_time(&self, t: f64) -> f64 {
        // Segments: [start_i, start_{i+1}) with interval d_i; before the first entry, TimeOut.
        let mut segs: Vec<(f64, f64)> = vec![(0.0, self.time_out)];
        for &(s, d) in &self.timeout_table {
            if d > 0.0 {
                if s <= 0.0 {
                    segs[0] = (0.0, d);
                } else {
                    segs.push((s, d));
                }
            }
        }
        for (i, &(s, d)) in segs.iter().enumerate() {
            let end = segs.get(i + 1).map(|x| x.0).unwrap_or(f64::INFINITY);
            if t < end {
                let k = ((t - s) / d).floor() + 1.0;
                let mut next = s + k * d;
                // Guard against rounding putting `next` at or below t.
                if next <= t {
                    next += d;
                }
                return next.min(end);
            }
        }
        t + self.time_out
    }

    /// The configuration line of Run.csv and the summary of Run.out, DualSPHysics' style:
    /// `Case - 2D - DBC - Verlet - (40) - Wendland - Visco_Artificial(0.02b1) - DDT2(0.1) - RhopOut(700-1300)`.
    pub fn config_string(&self) -> String {
        let bc = match self.boundary {
            Boundary::Mdbc if self.slip == Slip::Vel0 => "mDBC(DBC vel=0)".to_string(),
            Boundary::Mdbc => format!("mDBC({} - Corrector)", self.slip.name()),
            Boundary::Dbc => "DBC".to_string(),
        };
        let mut s = format!("{} - {} - {bc}", self.case_name, if self.dim == Dim::D2 { "2D" } else { "3D" });
        match self.step {
            StepAlgorithm::Verlet { euler_every } => s += &format!(" - Verlet - ({euler_every})"),
            StepAlgorithm::Symplectic => s += " - Symplectic",
        }
        s += match self.kernel {
            KernelKind::Cubic => " - CubicSpline",
            KernelKind::Wendland => " - Wendland",
        };
        let v = self.visco.value();
        let bf = self.visco_bound_factor;
        if let Some(m) = &self.multiphase {
            s += &format!(" - NN-MultiPhase({}, {:?})", if m.grad == VelGrad::Fda { "FDA" } else { "SPH" }, m.visco);
        } else {
            s += &match self.visco {
            Viscosity::Artificial { .. } => format!(" - Visco_Artificial({v}b{bf})"),
            Viscosity::Laminar { .. } => format!(" - Visco_Laminar({v}b{bf})"),
            Viscosity::LaminarSps { .. } => format!(" - Visco_LaminarSPS({v}b{bf})"),
            };
        }
        let code = match self.ddt {
            Ddt::None => 0,
            Ddt::Molteni => 1,
            Ddt::Fourtakas => 2,
            Ddt::FourtakasFull => 3,
        };
        if code > 0 {
            s += &format!(" - DDT{code}({})", self.ddt_value);
        }
        if self.shifting.mode != ShiftMode::None {
            s += &format!(" - Shifting({:?})", self.shifting.mode);
        }
        s += &format!(" - RhopOut({}-{})", self.rhop_out.0, self.rhop_out.1);
        s
    }

    pub fn nfluid_of(particles: &ParticleSet) -> u64 {
        particles.count(BlockKind::Fluid)
    }
}

/// `<bedfriction>` resolved; the pore pressure needs gravity along −z (its level is a z).
fn bed_friction(b: &crate::case::special::BedFrictionDef, lightest: f64, gravity: glam::DVec3) -> Result<BedFriction> {
    let pore = match b.swl {
        None => None,
        Some(swl) => {
            if gravity.x != 0.0 || gravity.y != 0.0 || gravity.z >= 0.0 {
                bail!("swl needs gravity along -z (gravity is {gravity})");
            }
            Some((swl, b.porerhop.unwrap_or(lightest) * -gravity.z))
        }
    };
    Ok(BedFriction { angle_deg: b.angle_deg, mu: b.angle_deg.to_radians().tan(), pore })
}

/// Resolves `<nnphases>` as DualSPHysics 5.0-NNewtonian does (`InitMultiPhase`,
/// `ConfigConstantsMP`): phases sorted by mkfluid, B_k from the phase's csound or the case's
/// cs0, masses ρ_k·dp^dim, each fluid mk block bound to its phase.
fn multiphase(case: &Case, c: &Constants, ps: &ParticleSet, ov: &Overrides, notes: &mut Vec<String>) -> Result<Option<MultiPhase>> {
    let p = &case.params;
    let file = case.file.display();
    if p.rheology_treatment != 2 {
        if !case.special.phases.is_empty() {
            notes.push("<nnphases> ignored: RheologyTreatment=1 (single-phase classic), as in DualSPHysics".into());
        }
        return Ok(None);
    }
    if case.special.phases.is_empty() {
        bail!("{file}: RheologyTreatment=2 needs <special><nnphases>");
    }
    let visco = match p.visco_treatment {
        2 => NnVisco::Morris,
        3 => NnVisco::ConstEq,
        _ => bail!("{file}: unsupported: artificial viscosity (ViscoTreatment=1) with <nnphases>: rsph models the phases' rheology with ViscoTreatment 2 or 3"),
    };
    if ov.visco.is_some() {
        bail!("a viscosity override (-viscolamsps, ...) cannot be combined with <nnphases>");
    }
    let mut src: Vec<&crate::case::special::Phase> = case.special.phases.iter().collect();
    src.sort_by_key(|ph| ph.mkfluid);
    let dpk = if c.data2d { c.dp * c.dp } else { c.dp * c.dp * c.dp };
    let lightest = src.iter().map(|p| p.rhop).fold(f64::INFINITY, f64::min);
    let mut phases = Vec::new();
    for ph in src {
        if ph.phasetype != 0 {
            bail!("{file}: unsupported: phasetype={} in <phase mkfluid=\"{}\"> (only 0, non-Newtonian, exists)", ph.phasetype, ph.mkfluid);
        }
        let gamma = ph.gamma.filter(|&g| g != 0.0).unwrap_or(c.gamma);
        let cs = ph.csound.unwrap_or(0.0);
        let csb = if cs != 0.0 { cs } else { c.cs0 };
        let hbp = crate::solver::rheology::HbpParams::from_phase(ph)?;
        let bed = ph.bed_friction.as_ref().map(|b| bed_friction(b, lightest, c.gravity)).transpose().map_err(|e| anyhow!("{file}: <phase mkfluid=\"{}\"><bedfriction>: {e}", ph.mkfluid))?;
        phases.push(PhaseConst { mkfluid: ph.mkfluid, rho0: ph.rhop, gamma, b: csb * csb * ph.rhop / gamma, cs, mass: ph.rhop * dpk, hbp, bed });
    }
    if phases.len() > u8::MAX as usize {
        bail!("{file}: {} phases; at most 255 are supported", phases.len());
    }
    let mut block_phase = Vec::new();
    for b in &ps.blocks {
        if b.kind != BlockKind::Fluid {
            block_phase.push(None);
            continue;
        }
        let k = phases.iter().position(|ph| ph.mkfluid == b.mktype).ok_or_else(|| {
            anyhow!("{file}: fluid mkfluid={} (mk {}) has no <phase> in <nnphases>: DualSPHysics stops with \"Fluid particle without phase information\"", b.mktype, b.mk)
        })?;
        block_phase.push(Some(k as u8));
    }
    let grad = if p.velocity_gradient_type == 2 { VelGrad::Sph } else { VelGrad::Fda };
    let law = ov.hbp_law.unwrap_or(if p.hbp_law == 2 { HbpLaw::Published } else { HbpLaw::DualSphysics });
    Ok(Some(MultiPhase { phases, block_phase, grad, visco, law, relaxation_dt: p.relaxation_dt }))
}

impl fmt::Display for Scene {
    /// What is modelled, one item per line (Run.out).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "CaseName=\"{}\"", self.case_name)?;
        writeln!(f, "Dimension={}", if self.dim == Dim::D2 { "2D" } else { "3D" })?;
        match self.boundary {
            Boundary::Dbc => writeln!(f, "Boundary=\"DBC\" (Crespo et al. 2007)")?,
            Boundary::Mdbc => writeln!(
                f,
                "Boundary=\"mDBC\" (English et al. 2022)\n  SlipMode=\"{}\"\n  mDBC-Corrector={}\n  No Penetration=False",
                self.slip.name(),
                if self.slip == Slip::Vel0 { "False" } else { "True" }
            )?,
        }
        for n in &self.init_normals {
            writeln!(f, "Initialize: {}", n.text)?;
        }
        if let Some(fl) = &self.floating {
            writeln!(f, "RigidAlgorithm=\"{}\"", if fl.collide { "SPH" } else { "Collision-Free" })?;
            writeln!(f, "FloatingCount={}\n  FtPause={}", fl.bodies.len(), fl.pause)?;
            for b in &fl.bodies {
                let lock = |free: [bool; 3]| free.iter().zip(["x", "y", "z"]).filter(|e| !*e.0).map(|e| e.1).collect::<String>();
                writeln!(
                    f,
                    "  Floating mkbound {}: ids {}-{}, massbody {} kg, masspart {} kg, centre ({}, {}, {}), inertia diagonal ({}, {}, {}) kg m2{}{}",
                    b.mkbound, b.begin, b.begin + b.count.max(1) - 1, b.massbody, b.masspart, b.center[0], b.center[1], b.center[2], b.inertia[0][0], b.inertia[1][1], b.inertia[2][2],
                    if b.translation_free == [true; 3] { String::new() } else { format!(", no translation in {}", lock(b.translation_free)) },
                    if b.rotation_free == [true; 3] { String::new() } else { format!(", no rotation about {}", lock(b.rotation_free)) },
                )?;
            }
        }
        match self.step {
            StepAlgorithm::Verlet { euler_every } => writeln!(f, "StepAlgorithm=\"Verlet\"\n  VerletSteps={euler_every}")?,
            StepAlgorithm::Symplectic => writeln!(f, "StepAlgorithm=\"Symplectic\"")?,
        }
        writeln!(f, "Kernel=\"{}\"", if self.kernel == KernelKind::Wendland { "Wendland" } else { "CubicSpline" })?;
        let (vn, vv) = match self.visco {
            Viscosity::Artificial { alpha } => ("Artificial", alpha),
            Viscosity::Laminar { nu } => ("Laminar", nu),
            Viscosity::LaminarSps { nu } => ("Laminar+SPS", nu),
        };
        if let Some(m) = &self.multiphase {
            writeln!(f, "Rheology=\"NN-MultiPhase\" (DualSPHysics 5.0-NNewtonian)")?;
            writeln!(f, "  VelocityGradient=\"{}\"", if m.grad == VelGrad::Fda { "FDA approach" } else { "SPH approach" })?;
            let visco = match m.visco {
                NnVisco::Morris if m.splits_plastic_stress() => "Laminar (Morris) with the power-law part, divergence of the plastic stress",
                NnVisco::Morris => "Laminar (Morris) with effective viscosity",
                NnVisco::ConstEq => "Constitutive equation",
            };
            writeln!(f, "  ViscoTreatment=\"{visco}\"")?;
            writeln!(f, "  HbpLaw=\"{}\"", if m.law == HbpLaw::DualSphysics { "DualSPHysics 5.0-NNewtonian" } else { "published Papanastasiou, shear rate sqrt(2D:D)" })?;
            writeln!(f, "  RelaxationDt={}", m.relaxation_dt)?;
            for (k, ph) in m.phases.iter().enumerate() {
                let h = &ph.hbp;
                writeln!(
                    f,
                    "  Phase {k} (mkfluid {}): rho0={} gamma={} CteB={} cs={} mass={} visco={} tau_yield={} HBP_m={} HBP_n={} tau_max={}",
                    ph.mkfluid, ph.rho0, ph.gamma, ph.b, ph.cs, ph.mass, h.k, h.tau_y, h.m, h.n, h.tau_max
                )?;
                if let Some(b) = &ph.bed {
                    let pore = b.pore.map_or("dry bed".to_string(), |(swl, pg)| format!("pore pressure {pg} Pa/m below z = {swl}"));
                    writeln!(f, "    BedFriction (rsph): Coulomb, angle {} deg (tan {}), {pore}", b.angle_deg, b.mu)?;
                }
            }
        } else {
            writeln!(f, "Viscosity=\"{vn}\"\n  Visco={vv}\n  ViscoBoundFactor={}", self.visco_bound_factor)?;
            if let Some(t) = &self.visco_time {
                writeln!(f, "  ViscoTime=\"{}\"", t.file.display())?;
            }
        }
        let dn = match self.ddt {
            Ddt::None => "None",
            Ddt::Molteni => "Molteni and Colagrossi 2009",
            Ddt::Fourtakas => "Fourtakas et al 2019 (inner)",
            Ddt::FourtakasFull => "Fourtakas et al 2019 (full)",
        };
        writeln!(f, "DensityDiffusion=\"{dn}\"")?;
        if self.ddt != Ddt::None {
            writeln!(f, "  DensityDiffusionValue={}", self.ddt_value)?;
        }
        match self.shifting.mode {
            ShiftMode::None => writeln!(f, "Shifting=\"None\"")?,
            m => writeln!(f, "Shifting=\"{m:?}\"\n  ShiftCoef={}\n  ShiftTFS={}", self.shifting.coef, self.shifting.tfs)?,
        }
        writeln!(f, "Dp={}\nKernelH={:.6}\nKernelSize={:.8}", self.dp, self.h, 2.0 * self.h)?;
        writeln!(f, "CteB={}\nGamma={}\nRhopZero={}\nCs0={}", self.b, self.gamma, self.rho0, self.cs0)?;
        writeln!(f, "CFLnumber={}\nDtIni={}\nDtMin={}", self.cfl, self.dt_ini, self.dt_min)?;
        match &self.dt_fixed {
            Some(FixedDt::Value(d)) => writeln!(f, "FixedDt={}", g(*d, 6))?,
            Some(FixedDt::Table(t)) => writeln!(f, "FixedDtFile=\"{}\"", t.file.display())?,
            None => {}
        }
        writeln!(f, "DtAllParticles={}", if self.dt_all_particles { "True" } else { "False" })?;
        writeln!(f, "MassFluid={}\nMassBound={}", self.mass_fluid, self.mass_bound)?;
        writeln!(f, "TimeMax={}\nTimePart={}", self.time_max, self.time_out)?;
        for (t, d) in &self.timeout_table {
            writeln!(f, "  TimeOut from {t} s: every {d} s")?;
        }
        writeln!(f, "Gravity=({},{},{})", self.gravity[0], self.gravity[1], self.gravity[2])?;
        writeln!(f, "RhopOutMin={}\nRhopOutMax={}", self.rhop_out.0, self.rhop_out.1)?;
        writeln!(f, "WrnPartsOut={}\nMinFluidStop={}", if self.wrn_parts_out { "True" } else { "False" }, self.min_fluid_stop)?;
        writeln!(
            f,
            "MapRealPos=({},{},{})-({},{},{})",
            self.domain_min[0], self.domain_min[1], self.domain_min[2], self.domain_max[0], self.domain_max[1], self.domain_max[2]
        )?;
        let axes: Vec<&str> = ["X", "Y", "Z"].iter().zip(&self.periodic).filter(|(_, p)| p.is_some()).map(|(a, _)| *a).collect();
        if axes.is_empty() {
            writeln!(f, "PeriodicActive=\"None\"")?;
        } else {
            writeln!(f, "PeriodicActive=\"Axis-{}\"", axes.join(""))?;
            for (a, p) in ["X", "Y", "Z"].iter().zip(&self.periodic) {
                if let Some(v) = p {
                    writeln!(f, "Periodic{a}inc=({},{},{})", v[0], v[1], v[2])?;
                }
            }
        }
        if let Some(m) = &self.motion {
            let n: u32 = m.blocks.iter().map(|b| b.1).sum();
            writeln!(f, "Motion: {} moving objects, {n} moving particles (imposed <motion>)", m.blocks.len())?;
        }
        for n in &self.notes {
            writeln!(f, "Note: {n}")?;
        }
        if !self.gauges.is_empty() {
            write!(f, "{}", crate::gauges::describe(&self.gauges))?;
        }
        Ok(())
    }
}

/// The initial state of a run: a case, its resolved constants and its particles.
pub struct Input {
    pub case: Case,
    pub constants: Constants,
    pub particles: ParticleSet,
    /// GenCase log lines when the case was generated here.
    pub gencase_log: Vec<String>,
}

/// Loads `CASE_Def.xml` (generating the particles) or a GenCase output `CASE(.xml)` with its
/// `CASE.bi4`.
pub fn load_input(path: &Path) -> Result<Input> {
    load_input_dp(path, None)
}

/// [`load_input`] with GenCase's `-dp:` (see [`Case::load_dp`]); refused for a GenCase output,
/// whose particles are already laid out.
pub fn load_input_dp(path: &Path, dp: Option<f64>) -> Result<Input> {
    load_input_limited(path, dp, crate::resources::DEFAULT_MAX_PARTICLES)
}

/// [`load_input_dp`] refusing a case of more than `max_particles` (0: no limit), or one whose
/// run would not fit the machine's memory ([`crate::resources`]), before its particles are
/// allocated.
pub fn load_input_limited(path: &Path, dp: Option<f64>, max_particles: u64) -> Result<Input> {
    let mut case = Case::load_dp(path, dp).map_err(|e| anyhow!("{e}"))?;
    let budget = crate::resources::Budget::run(max_particles, &case);
    // A `_Def.xml` that also carries GenCase's <execution><particles> (a GenCase output saved
    // under the input's name, as some published cases are) is generated again when its .bi4
    // is not there, as GenCase would.
    let bi4 = case.file.with_extension("bi4");
    if case.particles.is_some() && (bi4.exists() || case.geometry.is_none()) {
        if dp.is_some() {
            bail!("{}: -dp: needs a case definition (`_Def.xml`); this is a GenCase output with its particles", case.file.display());
        }
        let constants = case
            .constants
            .clone()
            .ok_or_else(|| anyhow!("{}: GenCase output without <execution><constants>", case.file.display()))?;
        if let Some(def) = &case.particles {
            budget.check_particles(def.np).map_err(|m| anyhow!("{}: {m}", case.file.display()))?;
        }
        let pd = PartData::read(&bi4).context("reading the initial particles (the GenCase .bi4 beside the case .xml)")?;
        let particles = particles_from_partdata(&case, &pd)?;
        Ok(Input { case, constants, particles, gencase_log: Vec::new() })
    } else {
        let g = crate::gencase::generate_with(&case, &budget).map_err(|e| anyhow!("{e}"))?;
        let log = g.log;
        case.warnings.extend(g.warnings);
        Ok(Input { case, constants: g.constants, particles: g.particles, gencase_log: log })
    }
}

/// Builds the particle set of a GenCase `.bi4` using the xml's `<particles>` blocks (ids
/// give the block).
pub fn particles_from_partdata(case: &Case, pd: &PartData) -> Result<ParticleSet> {
    let def = case.particles.as_ref().ok_or_else(|| anyhow!("{}: no <execution><particles>", case.file.display()))?;
    let mut ps = particles_with_blocks(def.blocks.clone(), pd).with_context(|| format!("the <particles> blocks of {}", case.file.display()))?;
    ps.floats = def.floats.clone();
    Ok(ps)
}

/// The particles of a Part or case `.bi4` with the mk blocks their ids belong to, in id order
/// like gencase's output (a Part of a run holds the particles not excluded before it).
pub fn particles_with_blocks(blocks: impl Into<Blocks>, pd: &PartData) -> Result<ParticleSet> {
    let n = pd.npok();
    if pd.pos.len() != n || pd.vel.len() != n || pd.rhop.len() != n {
        bail!("Idp, Pos, Vel and Rhop have different lengths");
    }
    let mut ps = ParticleSet {
        pos: Vec::with_capacity(n),
        vel: Vec::with_capacity(n),
        rhop: Vec::with_capacity(n),
        idp: Vec::with_capacity(n),
        block: Vec::with_capacity(n),
        blocks: blocks.into(),
        bound_nor: Vec::new(),
        floats: Vec::new(),
    };
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_by_key(|&i| pd.idp[i as usize]);
    for i in order {
        let i = i as usize;
        let id = pd.idp[i];
        let b = ps.block_of(id).ok_or_else(|| anyhow!("particle id {id} is in no mk block"))?;
        ps.pos.push(pd.pos[i]);
        ps.vel.push(pd.vel[i]);
        ps.rhop.push(pd.rhop[i]);
        ps.idp.push(pd.idp[i]);
        ps.block.push(b as u16);
    }
    // GenCase writes the normals of the boundary particles (ids 0..nbound, which lead a case
    // file) as `BoundNor`, one per boundary particle in file order.
    if let Some(v) = pd.bound_nor().map_err(anyhow::Error::msg)? {
        let nb = ps.nbound() as usize;
        if v.len() != nb {
            bail!("BoundNor has {} normals for {nb} boundary particles", v.len());
        }
        ps.bound_nor = vec![[0.0; 3]; nb];
        for (i, nor) in v.iter().enumerate() {
            let id = pd.idp[i] as usize;
            if id >= nb {
                bail!("BoundNor: particle {i} of the file (id {id}) is not a boundary particle; the file is not in GenCase's order");
            }
            ps.bound_nor[id] = *nor;
        }
    }
    Ok(ps)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_def_file_with_particles_but_no_bi4_is_generated() {
        // xml-cases/CaseMotion2D's GenCase output, saved as a _Def.xml without its .bi4.
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("compat-tests/data/motion2d/CaseMotion2D.xml");
        let dir = std::env::temp_dir().join(format!("rsph-def-with-particles-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let def = dir.join("Saved_Def.xml");
        std::fs::copy(&src, &def).unwrap();
        let input = load_input(&def).expect("generated from its <casedef>");
        assert!(input.case.particles.is_some(), "the file does carry <execution><particles>");
        assert_eq!((input.particles.len(), input.particles.nbound()), (2001, 406));
        assert!(!input.gencase_log.is_empty(), "it went through gencase");
        // With the .bi4 beside it, the file is a GenCase output and is read, not generated.
        std::fs::copy(src.with_extension("bi4"), def.with_extension("bi4")).unwrap();
        let read = load_input(&def).unwrap();
        assert!(read.gencase_log.is_empty());
        assert_eq!(read.particles.pos, input.particles.pos);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
