//! `<execution><parameters>`: every key DualSPHysics' `JSph::LoadConfigParameters` reads
//! (spec §1.6, and §2.1 for the non-Newtonian keys), with the solver's defaults.

use super::error::{CaseError, Loc, Stage};
use super::reader::Ctx;
use super::xml::Element;

/// Per-axis periodicity, from the `XPeriodicIncY`-style keys: the presence of a key switches
/// the axis on; its value shifts the other coordinate on crossing.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Periodic {
    pub x: bool,
    pub y: bool,
    pub z: bool,
    /// Offsets applied when crossing the x, y and z boundaries (vector per axis).
    pub xinc: [f64; 3],
    pub yinc: [f64; 3],
    pub zinc: [f64; 3],
}

/// One bound of `<simulationdomain>`: `default`, a number, `default ± v`, `default ± p%`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DomainBound {
    Default,
    Fixed(f64),
    DefaultPlus(f64),
    DefaultPlusPercent(f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationDomain {
    pub posmin: [DomainBound; 3],
    pub posmax: [DomainBound; 3],
}

impl SimulationDomain {
    /// Every limit `default`: the particles' box (plus DualSPHysics' border).
    pub const DEFAULT: SimulationDomain = SimulationDomain { posmin: [DomainBound::Default; 3], posmax: [DomainBound::Default; 3] };
}

/// One domain limit set by a deprecated key (IncZ, DomainFixedXmin..): side, axis, value.
struct LegacyLimit {
    max: bool,
    axis: usize,
    bound: DomainBound,
}

/// The parameters, typed. Names follow the XML keys.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    pub save_pos_double: bool,
    pub boundary: u32,
    pub slip_mode: u32,
    pub no_penetration: bool,
    pub step_algorithm: u32,
    pub verlet_steps: u32,
    pub kernel: u32,
    pub visco_treatment: u32,
    pub visco: f64,
    pub visco_bound_factor: f64,
    pub density_dt: u32,
    pub density_dt_value: f64,
    pub shifting: u32,
    pub shift_coef: f64,
    pub shift_tfs: f64,
    pub rigid_algorithm: u32,
    pub ft_pause: f64,
    pub coef_dt_min: f64,
    pub dt_ini: f64,
    pub dt_min: f64,
    pub dt_fixed: f64,
    /// `DtFixedFile`: a table of dt (ms) against time (s), and where the key was given.
    pub dt_fixed_file: Option<(String, Loc)>,
    /// `ViscoTime`: a table of Visco against time (s), and where the key was given.
    pub visco_time: Option<(String, Loc)>,
    pub dt_all_particles: bool,
    pub time_max: f64,
    pub time_out: f64,
    pub time_out_extra: f64,
    pub rhop_out_min: f64,
    pub rhop_out_max: f64,
    pub min_fluid_stop: f64,
    /// `WrnPartsOut`: warn when many particles are excluded (DualSPHysics' default 1).
    pub wrn_parts_out: bool,
    pub periodic: Periodic,
    pub domain: Option<SimulationDomain>,
    // Non-Newtonian branch (v5.0-NNewtonian).
    pub rheology_treatment: u32,
    pub velocity_gradient_type: u32,
    pub relaxation_dt: f64,
    /// rsph extension `HbpLaw`: 1 = DualSPHysics 5.0-NNewtonian's effective viscosity
    /// (default), 2 = the published Papanastasiou form with γ̇ = sqrt(2 D:D).
    pub hbp_law: u32,
    /// Every key given in the file, in order, with its raw value (for `rsph info`).
    pub given: Vec<(String, String)>,
    /// Where `<parameters>` is, for the error on a missing required key.
    pub at: Option<Loc>,
}

impl Default for Parameters {
    fn default() -> Self {
        Parameters {
            save_pos_double: false,
            boundary: 1,
            slip_mode: 1,
            no_penetration: false,
            step_algorithm: 1,
            verlet_steps: 40,
            kernel: 2,
            visco_treatment: 1,
            visco: f64::NAN,
            visco_bound_factor: 1.0,
            density_dt: 0,
            density_dt_value: 0.1,
            shifting: 0,
            shift_coef: -2.0,
            shift_tfs: 0.0,
            rigid_algorithm: 1,
            ft_pause: 0.0,
            coef_dt_min: 0.05,
            dt_ini: 0.0,
            dt_min: 0.0,
            dt_fixed: 0.0,
            dt_fixed_file: None,
            visco_time: None,
            dt_all_particles: false,
            time_max: f64::NAN,
            time_out: f64::NAN,
            time_out_extra: -1.0,
            rhop_out_min: 700.0,
            rhop_out_max: 1300.0,
            min_fluid_stop: 0.0,
            wrn_parts_out: true,
            periodic: Periodic::default(),
            domain: None,
            rheology_treatment: 1,
            velocity_gradient_type: 1,
            relaxation_dt: 0.2,
            hbp_law: 1,
            given: Vec::new(),
            at: None,
        }
    }
}

/// Keys that are read but only matter to features rsph reports separately, or are
/// deprecated and harmless.
const PASSIVE_KEYS: &[&str] = &[
    "saveextraparts", "ftignoreradius", "shiftadvcoef", "shiftadvale",
    "shiftadvncpress", "posdouble", "nstep", "tempdiscretization",
];

impl Parameters {
    /// The solver needs Visco, TimeMax and TimeOut; GenCase does not, so this is checked
    /// where a run starts (and shown by `rsph info`), not when the file is read.
    pub fn check_required(&self) -> Result<(), CaseError> {
        for (key, v) in [("Visco", self.visco), ("TimeMax", self.time_max), ("TimeOut", self.time_out)] {
            if v.is_nan() {
                return Err(CaseError::bad(self.at.clone().unwrap_or_default(), format!("required parameter {key} is missing")));
            }
        }
        Ok(())
    }

    pub fn read(cx: &mut Ctx, el: &Element) -> Result<Parameters, CaseError> {
        let mut p = Parameters::default();
        let mut legacy: Option<(SimulationDomain, &Element)> = None;
        let mut sim: Option<&Element> = None;
        for c in el.elements() {
            match c.name.to_ascii_lowercase().as_str() {
                "parameter" => {
                    if let Some(l) = p.read_one(cx, c)? {
                        let dom = &mut legacy.get_or_insert((SimulationDomain::DEFAULT, c)).0;
                        let side = if l.max { &mut dom.posmax } else { &mut dom.posmin };
                        side[l.axis] = l.bound;
                    }
                }
                "simulationdomain" => {
                    p.domain = Some(read_domain(cx, c)?);
                    sim = Some(c);
                }
                _ => cx.warn(c, format!("unknown element <{}> in <parameters> ignored", c.name)),
            }
        }
        if let Some((dom, at)) = legacy {
            // JSph::LoadConfigParameters: the old keys and <simulationdomain> exclude each other.
            if let Some(s) = sim.filter(|_| p.domain.is_some_and(|d| d != SimulationDomain::DEFAULT)) {
                return Err(cx.err(s, format!("<simulationdomain> together with the deprecated domain parameter at line {} is not allowed (DualSPHysics refuses it too)", at.pos.line)));
            }
            cx.warn(at, "IncZ and DomainFixed* are deprecated; rsph reads them as DualSPHysics v5.4 does (use <simulationdomain>)");
            p.domain = Some(dom);
        }
        p.at = Some(cx.loc(el));
        Ok(p)
    }

    /// A deprecated domain key comes back as the limit it sets, applied once every key is read.
    fn read_one(&mut self, cx: &mut Ctx, c: &Element) -> Result<Option<LegacyLimit>, CaseError> {
        if !cx.active(c)? {
            return Ok(None);
        }
        let key = c.attr("key").ok_or_else(|| cx.err(c, "<parameter> without key"))?.trim().to_string();
        // `key="#DtIni"` is how case files switch a parameter off.
        if key.starts_with('#') {
            return Ok(None);
        }
        let raw = c.attr("value").unwrap_or("").trim().to_string();
        let num = |cx: &Ctx| cx.parse_num(c, "value", &raw);
        let int = |cx: &Ctx| -> Result<u32, CaseError> {
            let v = num(cx)?;
            if v < 0.0 || v.fract() != 0.0 {
                return Err(cx.err(c, format!("parameter {key}: {raw} is not a whole number >= 0")));
            }
            Ok(v as u32)
        };
        let flag = |cx: &Ctx| -> Result<bool, CaseError> { Ok(num(cx)? != 0.0) };
        let lk = key.to_ascii_lowercase();
        self.given.push((key.clone(), raw.clone()));
        match lk.as_str() {
            "saveposdouble" => self.save_pos_double = flag(cx)?,
            "boundary" => {
                self.boundary = int(cx)?;
                if self.boundary != 1 && self.boundary != 2 {
                    return Err(cx.err(c, format!("Boundary={raw}: must be 1 (DBC) or 2 (mDBC)")));
                }
            }
            "slipmode" => self.slip_mode = int(cx)?,
            "nopenetration" => self.no_penetration = raw.eq_ignore_ascii_case("true") || flag(cx)?,
            "stepalgorithm" => self.step_algorithm = check(cx, c, &key, int(cx)?, 1..=2)?,
            "verletsteps" => self.verlet_steps = int(cx)?,
            "kernel" => self.kernel = check(cx, c, &key, int(cx)?, 1..=2)?,
            "viscotreatment" => {
                let v = int(cx)?;
                if (1..=3).contains(&v) {
                    self.visco_treatment = v;
                } else {
                    // Forks add their own treatments (the INL fork's 4, for one).
                    cx.unsupported(c, format!("ViscoTreatment={v} (DualSPHysics knows 1..3)"), Stage::Solver);
                }
            }
            "visco" => self.visco = num(cx)?,
            "viscotime" => {
                if !raw.is_empty() {
                    self.visco_time = Some((raw.clone(), cx.loc(c)));
                }
            }
            "viscoboundfactor" => self.visco_bound_factor = num(cx)?,
            "densitydt" => self.density_dt = check(cx, c, &key, int(cx)?, 0..=3)?,
            "densitydtvalue" => self.density_dt_value = num(cx)?,
            "deltasph" => {
                // Deprecated alias: DDT type 1 (Molteni) with this value.
                let v = num(cx)?;
                if v != 0.0 {
                    self.density_dt = 1;
                    self.density_dt_value = v;
                }
                cx.warn(c, "DeltaSPH is deprecated; read as DensityDT=1 with that value");
            }
            "shifting" => {
                self.shifting = check(cx, c, &key, int(cx)?, 0..=4)?;
                if self.shifting == 4 {
                    cx.unsupported(c, "advanced shifting (Shifting=4)", Stage::Solver);
                }
            }
            "shiftcoef" => self.shift_coef = num(cx)?,
            "shifttfs" => self.shift_tfs = num(cx)?,
            "rigidalgorithm" => self.rigid_algorithm = int(cx)?,
            "ftpause" => self.ft_pause = num(cx)?,
            "coefdtmin" => self.coef_dt_min = num(cx)?,
            "dtini" => self.dt_ini = num(cx)?,
            "dtmin" => self.dt_min = num(cx)?,
            "dtfixed" => {
                // DualSPHysics 4 took a file name here; v5 has DtFixedFile for that.
                self.dt_fixed = num(cx).map_err(|e| match e {
                    CaseError::Bad { at, msg } => CaseError::Bad { at, msg: format!("{msg}; a table of dt against time goes in the parameter DtFixedFile") },
                    e => e,
                })?;
            }
            "dtfixedfile" => {
                if !raw.eq_ignore_ascii_case("none") && !raw.is_empty() {
                    self.dt_fixed_file = Some((raw.clone(), cx.loc(c)));
                }
            }
            "dtallparticles" => self.dt_all_particles = flag(cx)?,
            "timemax" => self.time_max = num(cx)?,
            "timeout" => self.time_out = num(cx)?,
            "timeoutextra" => self.time_out_extra = num(cx)?,
            "rhopoutmin" => self.rhop_out_min = num(cx)?,
            "rhopoutmax" => self.rhop_out_max = num(cx)?,
            "minfluidstop" => self.min_fluid_stop = num(cx)?,
            "wrnpartsout" => self.wrn_parts_out = flag(cx)?,
            // DualSPHysics v5.4 reads it no more and says so (JSph::LoadConfigParameters);
            // before v5.3.287 it stopped the run once more than PartsOutMax·Nfluid were out.
            "partsoutmax" => cx.warn(c, "The XML option 'PartsOutMax' is deprecated. Use 'MinFluidStop' option."),
            "rheologytreatment" => self.rheology_treatment = check(cx, c, &key, int(cx)?, 1..=2)?,
            "velocitygradienttype" => self.velocity_gradient_type = check(cx, c, &key, int(cx)?, 1..=2)?,
            "relaxationdt" => self.relaxation_dt = num(cx)?,
            "hbplaw" => self.hbp_law = check(cx, c, &key, int(cx)?, 1..=2)?,
            k if periodic_key(k).is_some() => {
                let v = num(cx)?;
                let (axes, other) = periodic_key(k).unwrap_or_default();
                for a in axes.chars() {
                    let (on, inc) = match a {
                        'x' => (&mut self.periodic.x, &mut self.periodic.xinc),
                        'y' => (&mut self.periodic.y, &mut self.periodic.yinc),
                        _ => (&mut self.periodic.z, &mut self.periodic.zinc),
                    };
                    *on = true;
                    if let Some(o) = other {
                        inc[o] = v;
                    }
                }
            }
            // DualSPHysics v5.4 still reads these (JSph::LoadConfigParameters): IncZ grows the
            // domain above the particles by that fraction of their height (read as a float;
            // 0 means unset), DomainFixedXmin.. fix one limit.
            "incz" => {
                let v = num(cx)? as f32;
                if v != 0.0 {
                    let pct = f64::from(v) * 100.0;
                    return Ok(Some(LegacyLimit { max: true, axis: 2, bound: DomainBound::DefaultPlusPercent(pct) }));
                }
            }
            "domainfixedxmin" | "domainfixedxmax" | "domainfixedymin" | "domainfixedymax" | "domainfixedzmin" | "domainfixedzmax" => {
                let v = num(cx)?;
                let k = (key.as_bytes()[11].to_ascii_lowercase() - b'x') as usize;
                let max = key.to_ascii_lowercase().ends_with("max");
                return Ok(Some(LegacyLimit { max, axis: k, bound: DomainBound::Fixed(v) }));
            }
            // DualSPHysics 4.0 LiquidGas: 1 single-phase, 2 liquid–gas with per-material
            // <properties>, which rsph does not model.
            "flowtype" => {
                if int(cx)? == 2 {
                    cx.unsupported(c, "liquid-gas multiphase flow (FlowType=2, DualSPHysics 4.0 LiquidGas)", Stage::Solver);
                }
            }
            "domainfixed" | "domainparticles" | "domainparticlesmin" | "domainparticlesmax" | "domainparticlesprcmin" | "domainparticlesprcmax" => {
                cx.unsupported(c, format!("deprecated domain parameter {key} (use <simulationdomain>)"), Stage::Solver);
            }
            // v5.0-5.2 mDBC settings: v5.4 no longer reads them (its determinant limit is
            // fixed, and its correction runs in single precision throughout).
            "mdbcthreshold" | "mdbcfastsingle" => cx.warn(c, format!("parameter {key} is not read by DualSPHysics v5.4, nor by rsph: ignored")),
            k if PASSIVE_KEYS.contains(&k) => {}
            _ => cx.warn(c, format!("unknown parameter key {key} ignored")),
        }
        Ok(None)
    }
}

fn check(cx: &Ctx, c: &Element, key: &str, v: u32, r: std::ops::RangeInclusive<u32>) -> Result<u32, CaseError> {
    if r.contains(&v) {
        Ok(v)
    } else {
        Err(cx.err(c, format!("parameter {key}={v} is outside {}..{}", r.start(), r.end())))
    }
}

/// `XPeriodicIncY` → ("x", Some(1)); `XYPeriodic` → ("xy", None).
fn periodic_key(k: &str) -> Option<(&'static str, Option<usize>)> {
    Some(match k {
        "xperiodicincy" => ("x", Some(1)),
        "xperiodicincz" => ("x", Some(2)),
        "yperiodicincx" => ("y", Some(0)),
        "yperiodicincz" => ("y", Some(2)),
        "zperiodicincx" => ("z", Some(0)),
        "zperiodicincy" => ("z", Some(1)),
        "xyperiodic" => ("xy", None),
        "xzperiodic" => ("xz", None),
        "yzperiodic" => ("yz", None),
        _ => return None,
    })
}

fn read_domain(cx: &Ctx, el: &Element) -> Result<SimulationDomain, CaseError> {
    let side = |name: &str, is_max: bool| -> Result<[DomainBound; 3], CaseError> {
        let mut out = [DomainBound::Default; 3];
        if let Some(c) = el.child(name) {
            for (i, ax) in ["x", "y", "z"].iter().enumerate() {
                if let Some(v) = c.attr(ax) {
                    out[i] = parse_bound(cx, c, v, is_max)?;
                }
            }
        }
        Ok(out)
    };
    Ok(SimulationDomain { posmin: side("posmin", false)?, posmax: side("posmax", true)? })
}

/// Parses `default`, `default + 0.5`, `default - 10%` or a number. The domain may only grow:
/// `-` on posmin, `+` on posmax (spec §1.6).
fn parse_bound(cx: &Ctx, el: &Element, raw: &str, is_max: bool) -> Result<DomainBound, CaseError> {
    let s: String = raw.chars().filter(|c| !c.is_whitespace()).collect::<String>().to_ascii_lowercase();
    let Some(rest) = s.strip_prefix("default") else {
        return Ok(DomainBound::Fixed(cx.parse_num(el, "domain limit", raw)?));
    };
    if rest.is_empty() {
        return Ok(DomainBound::Default);
    }
    // The first character, whatever its width (a BOM or any non-ASCII sign is refused below).
    let (sign, body) = rest.split_at(rest.chars().next().map_or(0, char::len_utf8));
    let grows = (sign == "+" && is_max) || (sign == "-" && !is_max);
    if !(sign == "+" || sign == "-") || !grows {
        return Err(cx.err(el, format!("domain limit \"{raw}\": use default-v for posmin and default+v for posmax")));
    }
    let (body, pct) = match body.strip_suffix('%') {
        Some(b) => (b, true),
        None => (body, false),
    };
    let v = cx.parse_num(el, "domain limit", body)?;
    Ok(if pct { DomainBound::DefaultPlusPercent(v) } else { DomainBound::DefaultPlus(v) })
}

impl SimulationDomain {
    /// Applies the bounds to the particle box (min, max). `border` is the default margin.
    pub fn apply(&self, pmin: [f64; 3], pmax: [f64; 3], border: f64) -> ([f64; 3], [f64; 3]) {
        let mut lo = [0.0; 3];
        let mut hi = [0.0; 3];
        for i in 0..3 {
            let (dlo, dhi) = (pmin[i] - border, pmax[i] + border);
            // Percentages are of the bordered box (DualSPHysics' JSph::ResizeMapLimits).
            let ext = dhi - dlo;
            lo[i] = match self.posmin[i] {
                DomainBound::Default => dlo,
                DomainBound::Fixed(v) => v,
                DomainBound::DefaultPlus(v) => dlo - v,
                DomainBound::DefaultPlusPercent(p) => dlo - p / 100.0 * ext,
            };
            hi[i] = match self.posmax[i] {
                DomainBound::Default => dhi,
                DomainBound::Fixed(v) => v,
                DomainBound::DefaultPlus(v) => dhi + v,
                DomainBound::DefaultPlusPercent(p) => dhi + p / 100.0 * ext,
            };
        }
        (lo, hi)
    }
}

