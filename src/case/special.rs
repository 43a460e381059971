//! `<execution><special>`: gauges (spec §4.6), non-Newtonian phases (§2.1), solver-side
//! initialisation, output time table and Part filters (§1.7).

use glam::DVec3;

use super::error::{CaseError, Stage};
use super::reader::Ctx;
use super::xml::Element;

/// A length given absolutely or relative to dp or h.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Length {
    Value(f64),
    CoefDp(f64),
    CoefH(f64),
}

impl Length {
    pub fn resolve(self, dp: f64, h: f64) -> f64 {
        match self {
            Length::Value(v) => v,
            Length::CoefDp(c) => c * dp,
            Length::CoefH(c) => c * h,
        }
    }
}

/// Sampling and output settings shared by all gauges; `None` means "the run's default"
/// (TimeOut for the intervals, the whole run for the windows).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GaugeTiming {
    pub savevtkpart: Option<bool>,
    pub computedt: Option<f64>,
    pub computetime: Option<(f64, f64)>,
    pub output: Option<bool>,
    pub outputdt: Option<f64>,
    pub outputtime: Option<(f64, f64)>,
}

impl GaugeTiming {
    fn read(cx: &Ctx, el: &Element) -> Result<GaugeTiming, CaseError> {
        let val = |n: &str| cx.child_value(el, n);
        let flag = |n: &str| -> Result<Option<bool>, CaseError> {
            match el.child(n) {
                Some(c) => cx.bool_attr(c, "value"),
                None => Ok(None),
            }
        };
        let window = |n: &str| -> Result<Option<(f64, f64)>, CaseError> {
            match el.child(n) {
                Some(c) => Ok(Some((cx.num_or(c, "start", 0.0)?, cx.num_or(c, "end", f64::INFINITY)?))),
                None => Ok(None),
            }
        };
        Ok(GaugeTiming {
            savevtkpart: flag("savevtkpart")?,
            computedt: val("computedt")?,
            computetime: window("computetime")?,
            output: flag("output")?,
            outputdt: val("outputdt")?,
            outputtime: window("outputtime")?,
        })
    }

    /// Fills what `self` leaves open from `base` (the `<default>` block).
    fn over(self, base: &GaugeTiming) -> GaugeTiming {
        GaugeTiming {
            savevtkpart: self.savevtkpart.or(base.savevtkpart),
            computedt: self.computedt.or(base.computedt),
            computetime: self.computetime.or(base.computetime),
            output: self.output.or(base.output),
            outputdt: self.outputdt.or(base.outputdt),
            outputtime: self.outputtime.or(base.outputtime),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum GaugeKind {
    Velocity { point: DVec3 },
    Swl { point0: DVec3, point2: DVec3, pointdp: Length, masslimit: Option<MassLimit> },
    MaxZ { point0: DVec3, height: f64, distlimit: Length },
    Force { mkbound: u16 },
}

/// `<masslimit value=".."/>` (kg) or `coef=".."` (times the fluid particle mass).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MassLimit {
    Value(f64),
    Coef(f64),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Gauge {
    pub name: String,
    pub kind: GaugeKind,
    pub timing: GaugeTiming,
}

/// One non-Newtonian phase (v5.0-NNewtonian `<phase mkfluid>`). Units as DualSPHysics:
/// `visco` and `tau_*` are kinematic / specific (divided by density).
#[derive(Debug, Clone, PartialEq)]
pub struct Phase {
    pub mkfluid: u16,
    pub rhop: f64,
    pub csound: Option<f64>,
    pub gamma: Option<f64>,
    pub visco: f64,
    pub tau_yield: f64,
    pub tau_max: f64,
    pub bi_multi: Option<f64>,
    pub hbp_m: f64,
    pub hbp_n: f64,
    pub phasetype: u32,
    /// `<bedfriction>`: rsph's Coulomb friction of this phase on the walls
    /// (`solver::bed_friction`); DualSPHysics-NNewtonian rejects the element.
    pub bed_friction: Option<BedFrictionDef>,
}

/// `<phase><bedfriction angle="φ_b" swl="z" porerhop="ρ"/>`: the bed friction angle in
/// degrees; with `swl`, the normal stress is the effective one, less a hydrostatic pore
/// pressure below that still-water level (`porerhop`: the pore fluid's density, by default
/// the lightest phase's).
#[derive(Debug, Clone, PartialEq)]
pub struct BedFrictionDef {
    pub angle_deg: f64,
    pub swl: Option<f64>,
    pub porerhop: Option<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum VelocityProfile {
    Uniform(f64),
    Linear { v: f64, v2: f64, z: f64, z2: f64 },
    Parabolic { v: [f64; 3], z: [f64; 3] },
}

/// `<initialize><fluidvelocity>`: a velocity set by the solver at start.
#[derive(Debug, Clone, PartialEq)]
pub struct FluidVelocityInit {
    /// The mkfluid values it applies to; `None`: every fluid particle.
    pub mkfluid: Option<Vec<u16>>,
    pub direction: DVec3,
    pub profile: VelocityProfile,
    pub onlypos: Option<(DVec3, DVec3)>,
}

/// `<initialize><boundnormal_set>` (DualSPHysics v5.4's JDsInitializeOp_BoundNormalSet): the
/// normal, toward the wall's surface, given to the boundary particles of the listed mkbounds
/// (all without a list) inside onlypos, when the run uses mDBC; ignored otherwise.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundNormalInit {
    pub mkbound: Option<Vec<u16>>,
    pub normal: DVec3,
    pub onlypos: Option<(DVec3, DVec3)>,
}

/// `<outputparts>` filter, kept as read; the solver refuses it until implemented.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputFilter {
    pub kind: String,
    pub operation: String,
    pub inverse: bool,
}

/// `<savedt>` (DualSPHysics' JDsSaveDt): statistics of dt and its limits per interval to
/// `DtInfo.csv`, with `alldt` every dt to `DtAllInfo.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct SaveDt {
    pub start: f64,
    /// End of the recording; `None`: to the end of the run.
    pub finish: Option<f64>,
    /// Interval of one statistics row; `None`: TimeOut.
    pub interval: Option<f64>,
    /// Also AceMax, ViscDtMax and VelMax.
    pub full_info: bool,
    pub all_dt: bool,
}

/// Where an `<accinput>`'s table is: rows of time, linear and angular acceleration.
#[derive(Debug, Clone, PartialEq)]
pub enum AccTable {
    /// `<acctimes><timevalue time linx liny linz angx angy angz/>...`.
    Inline(Vec<[f64; 7]>),
    /// `<acctimesfile value>`, relative to the case's folder, and where it was given.
    File(String, crate::case::Loc),
}

/// `<special><accinputs><accinput mkfluid>` (DualSPHysics' JDsAccInput): an acceleration
/// added to the fluid of some mks over a time window.
#[derive(Debug, Clone, PartialEq)]
pub struct AccInput {
    pub mkfluid: Vec<u16>,
    pub start: f64,
    pub end: f64,
    pub centre: DVec3,
    /// false: the global gravity is taken off these particles (the table is the whole acceleration).
    pub global_gravity: bool,
    pub table: AccTable,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Special {
    pub gauges: Vec<Gauge>,
    pub phases: Vec<Phase>,
    pub init_velocity: Vec<FluidVelocityInit>,
    pub init_normals: Vec<BoundNormalInit>,
    /// `(from time, output interval)` pairs of `<timeout>`.
    pub timeout: Vec<(f64, f64)>,
    pub outputparts: Vec<OutputFilter>,
    pub savedt: Option<SaveDt>,
    pub accinputs: Vec<AccInput>,
}

impl Special {
    pub fn read(cx: &mut Ctx, el: &Element) -> Result<Special, CaseError> {
        let mut s = Special::default();
        for c in el.elements() {
            if !cx.active(c)? {
                continue;
            }
            match c.name.to_ascii_lowercase().as_str() {
                "gauges" => s.gauges = read_gauges(cx, c)?,
                "nnphases" => s.phases = read_phases(cx, c)?,
                "initialize" => (s.init_velocity, s.init_normals) = read_initialize(cx, c)?,
                "timeout" => {
                    for t in c.children_named("tout") {
                        s.timeout.push((cx.req_num(t, "time")?, cx.req_num(t, "timeout")?));
                    }
                    s.timeout.sort_by(|a, b| a.0.total_cmp(&b.0));
                }
                "accinputs" => s.accinputs = read_accinputs(cx, c)?,
                "savedt" => {
                    let flag = |n: &str| c.child(n).map_or(Ok(None), |e| cx.bool_attr(e, "value")).map(|v| v.unwrap_or(false));
                    let interval = cx.child_value(c, "interval")?.filter(|&v| v >= 0.0);
                    if interval == Some(0.0) {
                        return Err(cx.err(c, "<savedt><interval> must be > 0 (or left out for TimeOut)"));
                    }
                    s.savedt = Some(SaveDt {
                        start: cx.child_value(c, "start")?.unwrap_or(0.0),
                        finish: cx.child_value(c, "finish")?.filter(|&v| v > 0.0),
                        interval,
                        full_info: flag("fullinfo")?,
                        all_dt: flag("alldt")?,
                    });
                }
                "outputparts" => {
                    for f in c.elements().filter(|f| f.name.to_ascii_lowercase().starts_with("filter")) {
                        s.outputparts.push(OutputFilter {
                            kind: f.name.clone(),
                            operation: f.attr("operation").unwrap_or("add").to_string(),
                            inverse: cx.bool_attr(f, "inverse")?.unwrap_or(false),
                        });
                    }
                    cx.unsupported(c, "<outputparts> (Part file filters)", Stage::Solver);
                }
                other => cx.unsupported(c, format!("<special><{other}>"), Stage::Solver),
            }
        }
        Ok(s)
    }
}

fn read_gauges(cx: &mut Ctx, el: &Element) -> Result<Vec<Gauge>, CaseError> {
    let base = match el.child("default") {
        Some(d) => GaugeTiming::read(cx, d)?,
        None => GaugeTiming::default(),
    };
    let mut out = Vec::new();
    for g in el.elements() {
        let kind_name = g.name.to_ascii_lowercase();
        if kind_name == "default" || !cx.active(g)? {
            continue;
        }
        let name = g.attr("name").unwrap_or("").trim().to_string();
        if name.is_empty() {
            return Err(cx.err(g, "a gauge needs name=\"...\""));
        }
        let kind = match kind_name.as_str() {
            "velocity" => GaugeKind::Velocity { point: cx.req_child_vec3(g, "point")? },
            "swl" => GaugeKind::Swl {
                point0: cx.req_child_vec3(g, "point0")?,
                point2: cx.req_child_vec3(g, "point2")?,
                pointdp: length(cx, g, "pointdp")?.unwrap_or(Length::CoefDp(0.5)),
                masslimit: match g.child("masslimit") {
                    Some(m) => match (cx.num(m, "value")?, cx.num(m, "coef")?) {
                        (Some(v), _) => Some(MassLimit::Value(v)),
                        (None, Some(c)) => Some(MassLimit::Coef(c)),
                        _ => None,
                    },
                    None => None,
                },
            },
            "maxz" => GaugeKind::MaxZ {
                point0: cx.req_child_vec3(g, "point0")?,
                height: cx.child_value(g, "height")?.ok_or_else(|| cx.err(g, "maxz gauge needs <height value>"))?,
                distlimit: length(cx, g, "distlimit")?.unwrap_or(Length::CoefDp(1.0)),
            },
            "force" => {
                let t = g.child("target").ok_or_else(|| cx.err(g, "force gauge needs <target mkbound>"))?;
                let mk = cx.req_num(t, "mkbound")?;
                GaugeKind::Force { mkbound: mk as u16 }
            }
            other => {
                cx.unsupported(g, format!("{other} gauge"), Stage::Solver);
                continue;
            }
        };
        out.push(Gauge { name, kind, timing: GaugeTiming::read(cx, g)?.over(&base) });
    }
    Ok(out)
}

fn length(cx: &Ctx, el: &Element, child: &str) -> Result<Option<Length>, CaseError> {
    let Some(c) = el.child(child) else { return Ok(None) };
    Ok(match (cx.num(c, "value")?, cx.num(c, "coefdp")?, cx.num(c, "coefh")?) {
        (Some(v), _, _) => Some(Length::Value(v)),
        (None, Some(v), _) => Some(Length::CoefDp(v)),
        (None, None, Some(v)) => Some(Length::CoefH(v)),
        _ => return Err(cx.err(c, format!("<{child}> needs value, coefdp or coefh"))),
    })
}

fn read_phases(cx: &mut Ctx, el: &Element) -> Result<Vec<Phase>, CaseError> {
    const KNOWN: &[&str] = &["rhop", "csound", "gamma", "visco", "tau_yield", "tau_max", "bi_multi", "hbp_n", "hbp_m", "cohesion", "phi", "phasetype", "bedfriction"];
    let mut out: Vec<Phase> = Vec::new();
    for p in el.children_named("phase") {
        for c in p.elements() {
            if !KNOWN.contains(&c.name.to_ascii_lowercase().as_str()) {
                return Err(cx.err(c, format!("unknown phase property <{}> (DualSPHysics rejects it too; rsph adds only <bedfriction>)", c.name)));
            }
        }
        let req = |n: &str| -> Result<f64, CaseError> {
            cx.child_value(p, n)?.ok_or_else(|| cx.err(p, format!("<phase> needs <{n} value>")))
        };
        let mkfluid = cx.req_num(p, "mkfluid")? as u16;
        let tau_max = cx.child_value(p, "tau_max")?.unwrap_or(0.0);
        let phase = Phase {
            mkfluid,
            rhop: req("rhop")?,
            csound: cx.child_value(p, "csound")?,
            gamma: cx.child_value(p, "gamma")?,
            visco: req("visco")?,
            tau_yield: req("tau_yield")?,
            tau_max,
            bi_multi: if tau_max != 0.0 { Some(req("Bi_multi")?) } else { cx.child_value(p, "Bi_multi")? },
            hbp_m: req("HBP_m")?,
            hbp_n: req("HBP_n")?,
            phasetype: req("phasetype")? as u32,
            bed_friction: p.child("bedfriction").map(|b| read_bed_friction(cx, b)).transpose()?,
        };
        if phase.phasetype != 0 {
            return Err(cx.err(p, format!("phasetype {} is not supported (only 0, non-Newtonian, as in DualSPHysics 5.0)", phase.phasetype)));
        }
        if out.iter().any(|q| q.mkfluid == mkfluid) {
            return Err(cx.err(p, format!("two phases for mkfluid {mkfluid}")));
        }
        out.push(phase);
    }
    out.sort_by_key(|p| p.mkfluid);
    Ok(out)
}

fn read_bed_friction(cx: &Ctx, b: &Element) -> Result<BedFrictionDef, CaseError> {
    let angle_deg = cx.req_num(b, "angle")?;
    if !(0.0..90.0).contains(&angle_deg) {
        return Err(cx.err(b, format!("<bedfriction angle=\"{angle_deg}\">: the friction angle must be in [0, 90) degrees")));
    }
    let porerhop = cx.num(b, "porerhop")?;
    if porerhop.is_some_and(|r| r <= 0.0) {
        return Err(cx.err(b, "<bedfriction porerhop> must be positive".to_string()));
    }
    Ok(BedFrictionDef { angle_deg, swl: cx.num(b, "swl")?, porerhop })
}

fn read_accinputs(cx: &mut Ctx, el: &Element) -> Result<Vec<AccInput>, CaseError> {
    let mut out = Vec::new();
    for c in el.children_named("accinput") {
        if !cx.active(c)? {
            continue;
        }
        if c.attr("mkbound").is_some() {
            // DualSPHysics applies these to floating bodies only.
            cx.unsupported(c, "<accinput mkbound> (acceleration of a floating body)", Stage::Solver);
            continue;
        }
        // The solver's business only: GenCase generates such a case (v5.0 example
        // CaseSloshingAcc_LiquidGas), DualSPHysics v5.4 refuses to run it.
        if let Some(e) = ["mkfluid", "datafile"].iter().find_map(|old| c.child(old)) {
            cx.unsupported(e, format!("<{}> inside <accinput>, the old format (DualSPHysics refuses it too): use the mkfluid attribute and <acctimesfile>", e.name), Stage::Solver);
            continue;
        }
        let raw = c.attr("mkfluid").ok_or_else(|| cx.err(c, "<accinput> needs mkfluid=\"...\""))?;
        let mkfluid = super::motion::mk_list(cx, c, raw)?;
        let time = c.child("time");
        let start = time.map_or(Ok(0.0), |t| cx.num_or(t, "start", 0.0))?;
        let end = time.map_or(Ok(f64::MAX), |t| cx.num_or(t, "end", f64::MAX))?;
        let centre = cx.req_child_vec3(c, "acccentre")?;
        let gg = c.child("globalgravity").ok_or_else(|| cx.err(c, "<accinput> needs <globalgravity value=\"0|1\">"))?;
        let global_gravity = cx.bool_attr(gg, "value")?.ok_or_else(|| cx.err(gg, "<globalgravity> needs value"))?;
        let table = match (c.child("acctimes"), c.child("acctimesfile")) {
            (Some(_), Some(f)) => return Err(cx.err(f, "only one of <acctimes> and <acctimesfile> may be given")),
            (Some(t), None) => {
                let mut rows = Vec::new();
                for r in t.children_named("timevalue") {
                    let mut v = [0.0; 7];
                    for (k, n) in ["time", "linx", "liny", "linz", "angx", "angy", "angz"].iter().enumerate() {
                        v[k] = cx.num_or(r, n, 0.0)?;
                    }
                    rows.push(v);
                }
                if rows.len() < 2 {
                    return Err(cx.err(t, "<acctimes> needs at least two <timevalue> rows"));
                }
                AccTable::Inline(rows)
            }
            (None, Some(f)) => {
                let file = cx.text_attr(f, "value")?.filter(|v| !v.trim().is_empty()).ok_or_else(|| cx.err(f, "<acctimesfile> needs value=\"file\""))?;
                AccTable::File(file.trim().to_string(), cx.loc(f))
            }
            (None, None) => return Err(cx.err(c, "<accinput> needs <acctimes> or <acctimesfile>")),
        };
        out.push(AccInput { mkfluid, start, end, centre, global_gravity, table });
    }
    Ok(out)
}

fn read_initialize(cx: &mut Ctx, el: &Element) -> Result<(Vec<FluidVelocityInit>, Vec<BoundNormalInit>), CaseError> {
    let mut out = Vec::new();
    let mut normals = Vec::new();
    for c in el.elements() {
        if !cx.active(c)? {
            continue;
        }
        match c.name.to_ascii_lowercase().as_str() {
            "fluidvelocity" => {
                let mkfluid = match c.attr("mkfluid").map(str::trim).filter(|v| !v.is_empty()) {
                    Some(raw) => Some(super::motion::mk_list(cx, c, raw)?),
                    None => None,
                };
                let direction = cx.child_vec3(c, "direction")?.unwrap_or(DVec3::X);
                let profile = if let Some(v) = c.child("velocity3") {
                    VelocityProfile::Parabolic {
                        v: [cx.req_num(v, "v")?, cx.req_num(v, "v2")?, cx.req_num(v, "v3")?],
                        z: [cx.req_num(v, "z")?, cx.req_num(v, "z2")?, cx.req_num(v, "z3")?],
                    }
                } else if let Some(v) = c.child("velocity2") {
                    VelocityProfile::Linear { v: cx.req_num(v, "v")?, v2: cx.req_num(v, "v2")?, z: cx.req_num(v, "z")?, z2: cx.req_num(v, "z2")? }
                } else if let Some(v) = c.child("velocity") {
                    VelocityProfile::Uniform(cx.req_num(v, "v")?)
                } else {
                    return Err(cx.err(c, "fluidvelocity needs <velocity>, <velocity2> or <velocity3>"));
                };
                let onlypos = cx.onlypos(c)?;
                out.push(FluidVelocityInit { mkfluid, direction, profile, onlypos });
            }
            "boundnormal_set" => {
                let mkbound = match c.attr("mkbound").map(str::trim).filter(|v| !v.is_empty()) {
                    Some(raw) => Some(super::motion::mk_list(cx, c, raw)?),
                    None => None,
                };
                let normal = cx.child_vec3(c, "normal")?.ok_or_else(|| cx.err(c, "<boundnormal_set> needs <normal x=.. y=.. z=..>"))?;
                normals.push(BoundNormalInit { mkbound, normal, onlypos: cx.onlypos(c)? });
            }
            // DualSPHysics v5.4 stops on these with this advice (JDsInitialize::ReadXml); GenCase
            // does not read <execution>, so only the run refuses.
            "boundnormal_plane" | "boundnormal_sphere" | "boundnormal_cylinder" | "boundnormal_parts" => cx.unsupported(
                c,
                format!("<initialize><{}> (DualSPHysics v5.4 refuses it too: \"use the <casedef><normals> section of the XML\")", c.name),
                Stage::Solver,
            ),
            // Other branches' options (boundnormal_curved): not DualSPHysics v5.4's, whose run
            // stops on them; GenCase does not read them.
            _ => cx.unsupported(c, format!("<initialize><{}> (not an initialisation of DualSPHysics v5.4: fluidvelocity, boundnormal_set)", c.name), Stage::Solver),
        }
    }
    Ok((out, normals))
}
