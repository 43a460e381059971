//! `rsph info CASE_Def.xml`: the resolved case as rsph will run it.

use std::fmt::Write as _;
use std::path::PathBuf;

use crate::case::special::GaugeKind;
use crate::case::{Case, CaseError, Stage};
use crate::gencase::{generate, output::fmt_num, Generated};
use crate::particles::BlockKind;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// A `_Def.xml` (generated to count particles) or a GenCase output `CASE.xml`.
    pub case: PathBuf,
}

/// What `info` found: the text, and whether particles could be generated.
pub struct Report {
    pub text: String,
    pub generated: Option<Generated>,
    pub gencase_error: Option<CaseError>,
}

pub fn report(case: &Case) -> Report {
    let mut s = String::new();
    // A GenCase output (its <particles> and the .bi4 beside it) is run as it is, so it is
    // described as it is: its <casedef> still gives the definition's dp, not the `-dp:` it was
    // generated at (GenCase writes that into <constants><dp> only).
    let bi4 = case.file.with_extension("bi4");
    let output = case.particles.is_some() && (bi4.exists() || case.geometry.is_none());
    let (generated, gencase_error) = if case.geometry.is_some() && !output {
        match generate(case) {
            Ok(g) => (Some(g), None),
            Err(e) => (None, Some(e)),
        }
    } else {
        (None, None)
    };
    let _ = writeln!(s, "Case: {} ({})", case.name, case.file.display());
    if let Some(geo) = &case.geometry {
        let _ = writeln!(s, "Dimension: {}", if geo.data2d { "2D (x-z plane)" } else { "3D" });
        match case.constants.as_ref().filter(|_| output) {
            Some(c) => {
                let _ = writeln!(s, "dp: {}  (a GenCase output: its particles, as generated; the definition's dp is {})", fmt_num(c.dp), fmt_num(geo.dp));
            }
            None => {
                let _ = writeln!(s, "dp: {}  pointref {:?}  domain {} .. {}", fmt_num(geo.dp), geo.pointref, geo.pointmin, geo.pointmax);
            }
        }
    }
    let ctes = generated.as_ref().map(|g| &g.constants).or(case.constants.as_ref());
    match ctes {
        Some(c) => {
            let _ = writeln!(s, "\nConstants:");
            let _ = writeln!(s, "  h = {} m   (kernel support 2h = {} m)", fmt_num(c.h), fmt_num(2.0 * c.h));
            if let Some(hswl) = c.hswl {
                let _ = writeln!(s, "  hswl = {} m   speedsystem = {} m/s", fmt_num(hswl), fmt_num(c.speedsystem.unwrap_or(0.0)));
            }
            let _ = writeln!(s, "  cs0 = {} m/s   B = {} Pa   gamma = {}   rho0 = {} kg/m^3", fmt_num(c.cs0), fmt_num(c.b), fmt_num(c.gamma), fmt_num(c.rhop0));
            let _ = writeln!(s, "  massbound = {} kg   massfluid = {} kg", fmt_num(c.massbound), fmt_num(c.massfluid));
            let _ = writeln!(s, "  gravity = ({}, {}, {})   cflnumber = {}", fmt_num(c.gravity.x), fmt_num(c.gravity.y), fmt_num(c.gravity.z), fmt_num(c.cflnumber));
            let p = &case.params;
            let dtini = if p.dt_ini > 0.0 { p.dt_ini } else { c.h / c.cs0 };
            let dtmin = if p.dt_min > 0.0 { p.dt_min } else { p.coef_dt_min * c.h / c.cs0 };
            let _ = writeln!(s, "  DtIni = {} s   DtMin = {} s", fmt_num(dtini), fmt_num(dtmin));
        }
        None => {
            let _ = writeln!(s, "\nConstants: not resolved (particles could not be generated)");
        }
    }
    let blocks = generated.as_ref().map(|g| g.particles.blocks.0.clone()).or_else(|| case.particles.as_ref().map(|p| p.blocks.clone()));
    if let Some(blocks) = blocks {
        let total: u64 = blocks.iter().map(|b| b.count).sum();
        let _ = writeln!(s, "\nParticles: {total}");
        for b in &blocks {
            let t = if b.kind == BlockKind::Fluid { "mkfluid" } else { "mkbound" };
            let _ = writeln!(s, "  {:<8} mk {:>4} ({t} {:>3}) {:>10}  ids {}..{}", b.kind.xml_name(), b.mk, b.mktype, b.count, b.begin, b.begin + b.count);
        }
        let per = crate::resources::case_bytes_per_particle(case);
        let avail = crate::resources::available_memory().map_or("unknown".to_string(), crate::resources::size);
        let _ = writeln!(s, "Memory of a run (estimate): {} ({total} particles x {per} bytes); available on this machine: {avail}", crate::resources::size(total * per));
    }
    if !case.motion.objects.is_empty() {
        let refs = if case.motion.by_refmotion { "refmotion" } else { "mkbound" };
        let _ = writeln!(s, "\nMotion (objreal ref = {refs}; movement id, type, duration, next):");
        for l in case.motion.summary() {
            let _ = writeln!(s, "  {l}");
        }
    }
    if let Some(e) = &gencase_error {
        let _ = writeln!(s, "\nGencase refused: {e}");
    }
    let _ = writeln!(s, "\nParameters (given in the file):");
    for (k, v) in &case.params.given {
        let _ = writeln!(s, "  {k} = {v}");
    }
    let p = &case.params;
    let _ = writeln!(
        s,
        "Resolved: StepAlgorithm {} ({}), Kernel {} ({}), ViscoTreatment {} Visco {} ViscoBoundFactor {}, DensityDT {} ({}), Shifting {}, TimeMax {} TimeOut {}, RhopOut {}..{}",
        p.step_algorithm,
        if p.step_algorithm == 2 { "Symplectic" } else { "Verlet" },
        p.kernel,
        if p.kernel == 1 { "cubic spline" } else { "Wendland" },
        p.visco_treatment,
        fmt_num(p.visco),
        fmt_num(p.visco_bound_factor),
        p.density_dt,
        fmt_num(p.density_dt_value),
        p.shifting,
        fmt_num(p.time_max),
        fmt_num(p.time_out),
        fmt_num(p.rhop_out_min),
        fmt_num(p.rhop_out_max)
    );
    if p.periodic.x || p.periodic.y || p.periodic.z {
        let _ = writeln!(s, "Periodic: x={} y={} z={}", p.periodic.x, p.periodic.y, p.periodic.z);
    }
    if !case.special.phases.is_empty() {
        let _ = writeln!(s, "\nPhases (RheologyTreatment {}):", p.rheology_treatment);
        for ph in &case.special.phases {
            let _ = writeln!(
                s,
                "  mkfluid {}: rhop {} visco {} tau_yield {} tau_max {} HBP_m {} HBP_n {}",
                ph.mkfluid,
                fmt_num(ph.rhop),
                fmt_num(ph.visco),
                fmt_num(ph.tau_yield),
                fmt_num(ph.tau_max),
                fmt_num(ph.hbp_m),
                fmt_num(ph.hbp_n)
            );
            if let Some(b) = &ph.bed_friction {
                let pore = b.swl.map_or("dry bed".to_string(), |z| format!("pore pressure below z = {}", fmt_num(z)));
                let _ = writeln!(s, "    bed friction (rsph's extension; DualSPHysics rejects it): angle {} deg, {pore}", fmt_num(b.angle_deg));
            }
        }
    }
    let from_output = || -> Option<(crate::case::constants::Constants, crate::particles::ParticleSet)> {
        let pd = crate::io::partdata::PartData::read(&bi4).ok()?;
        Some((case.constants.clone()?, crate::scene::particles_from_partdata(case, &pd).ok()?))
    };
    let owned = if generated.is_none() && output { from_output() } else { None };
    let state = generated.as_ref().map(|g| (&g.constants, &g.particles)).or(owned.as_ref().map(|(c, p)| (c, p)));
    if let Some((c, p)) = state {
        if let Some(v) = crate::scene::Scene::new(case, c, p, &Default::default()).ok().as_ref().and_then(crate::solver::timestep::predict_viscous) {
            let _ = writeln!(s, "{}", viscous_text(&v, case.params.relaxation_dt));
        }
    }
    if !case.special.gauges.is_empty() {
        let _ = writeln!(s, "\nGauges:");
        for g in &case.special.gauges {
            let k = match &g.kind {
                GaugeKind::Velocity { point } => format!("velocity at {point}"),
                GaugeKind::Swl { point0, point2, .. } => format!("swl {point0} -> {point2}"),
                GaugeKind::MaxZ { point0, height, .. } => format!("maxz at {point0} height {height}"),
                GaugeKind::Force { mkbound } => format!("force on mkbound {mkbound}"),
            };
            let _ = writeln!(s, "  {}: {k}  (output {})", g.name, g.timing.output.unwrap_or(false));
        }
    }
    let sp = &case.special;
    for a in &sp.accinputs {
        let table = match &a.table {
            crate::case::special::AccTable::Inline(r) => format!("{} inline rows", r.len()),
            crate::case::special::AccTable::File(f, _) => format!("file {f}"),
        };
        let _ = writeln!(s, "AccInput on mkfluid {:?}: {table}, global gravity {}, from {} s", a.mkfluid, a.global_gravity, fmt_num(a.start));
    }
    for v in &sp.init_velocity {
        let _ = writeln!(s, "Initialize: fluid velocity {:?} along {} on mkfluid {}", v.profile, v.direction, v.mkfluid.as_ref().map_or("ALL".into(), |l| format!("{l:?}")));
    }
    if let Some(d) = &sp.savedt {
        let _ = writeln!(s, "SaveDt: from {} s, every {} s, fullinfo {}, alldt {}", fmt_num(d.start), d.interval.map_or("TimeOut".into(), fmt_num), d.full_info, d.all_dt);
    }
    if let Some((f, _)) = &case.params.dt_fixed_file {
        let _ = writeln!(s, "DtFixedFile: {f} (dt in ms against time)");
    }
    if let Some((f, _)) = &case.params.visco_time {
        let _ = writeln!(s, "ViscoTime: {f} (Visco against time)");
    }
    let gen: Vec<_> = case.blockers(Stage::Gencase).collect();
    let sol: Vec<_> = case.blockers(Stage::Solver).collect();
    if !gen.is_empty() || !sol.is_empty() {
        let _ = writeln!(s, "\nNot supported by rsph yet:");
        for u in gen.iter().chain(sol.iter()) {
            let _ = writeln!(s, "  {u}");
        }
    }
    if let Err(e) = case.params.check_required() {
        let _ = writeln!(s, "\nThe solver will refuse this case: {e}");
    }
    for w in &case.warnings {
        let _ = writeln!(s, "{w}");
    }
    Report { text: s, generated, gencase_error }
}

/// The viscous time-step prediction of a multiphase case, for a user deciding whether to run it.
fn viscous_text(v: &crate::solver::timestep::ViscousPrediction, relax: f64) -> String {
    let lim = if v.dt_visc < v.dt_sound { "the viscous limit" } else { "the sound-speed limit" };
    let mut t = format!(
        "Time step: the largest effective viscosity is {:.4} m²/s (phase mkfluid {}: {}),\n  viscous limit CFL·h²/(eta·RelaxationDt) = {:.3e} s (RelaxationDt {relax}), sound-speed limit CFL·h/cs0 = {:.3e} s:\n  {lim} sets dt, about {:.0} steps to TimeMax.",
        v.eta_max, v.mkfluid, v.dominant, v.dt_visc, v.dt_sound, v.steps
    );
    if v.dt_visc < v.dt_sound {
        let _ = write!(t, "\n  To speed it up: lower the dominant term (dt scales as 1/eta) or RelaxationDt (dt scales as 1/RelaxationDt); it stops limiting below eta = {:.4} m²/s.", v.eta_max * v.dt_visc / v.dt_sound);
    }
    t
}

pub fn run(a: Args) -> anyhow::Result<i32> {
    let case = Case::load(&a.case)?;
    let r = report(&case);
    print!("{}", r.text);
    Ok(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gencase_output_is_described_as_generated_not_regenerated() {
        // CaseDambreakVal2D generated at dp 0.05 (its definition says 0.01): info on the output
        // must give the 0.05 particles, as the solver will run them.
        let dir = std::env::temp_dir().join(format!("rsph-info-{}", std::process::id()));
        let def = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
        let case = Case::load_dp(&def, Some(0.05)).unwrap();
        let g = generate(&case).unwrap();
        let out = dir.join("Dam");
        crate::gencase::output::write_all(&case, &g, &out).unwrap();
        let n: u64 = g.particles.blocks.iter().map(|b| b.count).sum();
        let r = report(&Case::load(&out.with_extension("xml")).unwrap());
        assert!(r.generated.is_none(), "an output is not generated again");
        assert!(r.text.contains("dp: 0.05  (a GenCase output"), "{}", r.text);
        assert!(r.text.contains(&format!("Particles: {n}\n")), "{n} particles expected:\n{}", r.text);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
