//! `rsph run CASE_Def.xml OUTDIR` (generate, then simulate) and `rsph run OUTDIR/CASE OUTDIR`
//! (a GenCase output, ours or the real GenCase's; `.xml` may be left off). DualSPHysics'
//! options are accepted in its own spelling (`-tmax:0.5`, `-sv:vtk`, ...).

use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use anyhow::{anyhow, bail, Context, Result};

use crate::output::StateFiles;
use crate::runner::{self, RunOptions};
use crate::scene::{HbpLaw, load_input_limited, KernelKind, Overrides, Scene, ShiftMode, StepAlgorithm, Viscosity};

#[derive(clap::Args, Debug, Default)]
pub struct Args {
    /// `CASE_Def.xml` (particles are generated first) or a GenCase output `DIR/CASE`.
    pub case: PathBuf,
    /// Output folder (Run.out, Run.csv, RunPARTs.csv, data/, vtks/).
    pub outdir: PathBuf,
    /// Folder for the Part files inside OUTDIR (default `data`).
    #[arg(long)]
    pub dirdataout: Option<String>,
    /// Write Run.csv and RunPARTs.csv (`-svres`, `-svres:0` turns it off; default on).
    #[arg(long, num_args = 0..=1, default_missing_value = "1")]
    pub svres: Option<u8>,
    /// GenCase's `-dp:` for a `_Def.xml`: the distance between particles, replacing
    /// `<definition dp>` (xml-cases/Lituya2D is written for it: `-dp:8`, `-dp:4`, `-dp:2`).
    #[arg(long)]
    pub dp: Option<f64>,
    /// TimeMax override, s.
    #[arg(long)]
    pub tmax: Option<f64>,
    /// TimeOut override, s.
    #[arg(long)]
    pub tout: Option<f64>,
    /// CFL number override.
    #[arg(long)]
    pub cfl: Option<f64>,
    /// Symplectic time stepping.
    #[arg(long)]
    pub symplectic: bool,
    /// Verlet time stepping with an Euler step every N steps (`-verlet:40`).
    #[arg(long, num_args = 0..=1, default_missing_value = "40")]
    pub verlet: Option<u32>,
    /// Cubic spline kernel.
    #[arg(long)]
    pub cubic: bool,
    /// Wendland kernel.
    #[arg(long)]
    pub wendland: bool,
    /// Artificial viscosity with this alpha.
    #[arg(long)]
    pub viscoart: Option<f64>,
    /// Laminar viscosity with this kinematic viscosity (m²/s).
    #[arg(long)]
    pub viscolam: Option<f64>,
    /// Laminar+SPS viscosity with this kinematic viscosity (m²/s).
    #[arg(long)]
    pub viscolamsps: Option<f64>,
    /// Density diffusion: 0 none, 1 Molteni, 2 Fourtakas, 3 Fourtakas full.
    #[arg(long)]
    pub ddt: Option<u32>,
    /// DDT coefficient δ.
    #[arg(long)]
    pub ddtvalue: Option<f64>,
    /// Shifting: none, nobound, nofixed, full (or 0..3).
    #[arg(long)]
    pub shifting: Option<String>,
    /// Effective-viscosity law of a case with <nnphases>: `dsph` (DualSPHysics 5.0-NNewtonian, the
    /// default) or `published` (Papanastasiou with the shear rate sqrt(2 D:D)); also the
    /// execution parameter `HbpLaw` (1, 2).
    #[arg(long, value_name = "dsph|published")]
    pub hbplaw: Option<String>,
    /// Density limits for exclusion, `min:max`.
    #[arg(long)]
    pub rhopout: Option<String>,
    /// Output formats: a comma list of binx, info, vtk, csv, none (each may be +/- prefixed).
    #[arg(long)]
    pub sv: Option<String>,
    /// Refuse a case of more particles than this (0: no limit), rsph's guard against a
    /// mistyped dp; the memory the machine has available is checked too.
    #[arg(long, default_value_t = crate::resources::DEFAULT_MAX_PARTICLES)]
    pub maxparticles: u64,
    /// Solver state beside the Parts (`data/Part_NNNN.rsph`), so a `-partbegin` restart
    /// continues bit for bit: 1 beside every Part (default), 2 beside the newest only, 0 none.
    #[arg(long, value_name = "0|1|2")]
    pub svstate: Option<u8>,
    /// CSV field separator: 0 `;` (default), 1 `,` (`-csvsep:1`).
    #[arg(long, value_name = "0|1")]
    pub csvsep: Option<u8>,
    /// DBC walls, whatever the case's `Boundary` says.
    #[arg(long)]
    pub dbc: bool,
    /// mDBC walls in their original mode (SlipMode 1), whatever the case's `Boundary` says.
    #[arg(long)]
    pub mdbc: bool,
    /// mDBC with no-slip walls (SlipMode 2); `:1` (the penetration control) is refused.
    #[arg(long = "mdbc_noslip", num_args = 0..=1, default_missing_value = "0")]
    pub mdbc_noslip: Option<String>,
    /// mDBC with free-slip walls (SlipMode 3); `:1` (the penetration control) is refused.
    #[arg(long = "mdbc_freeslip", num_args = 0..=1, default_missing_value = "0")]
    pub mdbc_freeslip: Option<String>,
    /// Number of threads (DualSPHysics' spelling).
    #[arg(long)]
    pub ompthreads: Option<usize>,
    /// Number of threads (0 = all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Restart from PART BEGIN of an earlier run (DualSPHysics' `-partbegin:BEGIN[:FIRST] DIR`):
    /// the new run's PARTs are numbered from FIRST (default BEGIN); FIRST 0 starts the clock at 0.
    #[arg(long, value_name = "BEGIN[:FIRST]", requires = "partbegindir")]
    pub partbegin: Option<String>,
    /// The folder with the Part files to restart from (a run folder is taken for its `data/`).
    #[arg(long, value_name = "DIR", requires = "partbegin")]
    pub partbegindir: Option<PathBuf>,
    /// Stop after this many steps.
    #[arg(long)]
    pub nsteps: Option<u64>,
    /// Report interactions per second (GPIPS in Run.csv).
    #[arg(long, num_args = 0..=1, default_missing_value = "1")]
    pub svpips: Option<u8>,
    /// `-nortimes:0` writes real run times and codes into the Part files (default 1: placeholders).
    #[arg(long, num_args = 0..=1, default_missing_value = "1")]
    pub nortimes: Option<u8>,
    /// Run on the CPU (the only choice; accepted for scripts).
    #[arg(long)]
    pub cpu: bool,
    /// Fixed summation order, bit-reproducible whatever the thread count (rsph always sums
    /// each particle's neighbours in cell-list order, so this is the default behaviour; the
    /// flag is recorded in Run.out).
    #[arg(long)]
    pub deterministic: bool,
    /// Do not echo Run.out to stdout.
    #[arg(long)]
    pub quiet: bool,
    /// `-divergencestop:0` lets a diverging run go on as DualSPHysics does (only NaN and
    /// infinity stop it); default 1: a density <= 0, a speed above twice the speed of sound,
    /// dt held at DtMin or mass exclusion stop the run with a diagnostic (rsph's option).
    #[arg(long, value_name = "0|1")]
    pub divergencestop: Option<u8>,
}

impl Args {
    pub fn overrides(&self) -> Result<Overrides> {
        let mut o = Overrides { tmax: self.tmax, tout: self.tout, cfl: self.cfl, ddt: self.ddt, ddt_value: self.ddtvalue, ..Default::default() };
        use crate::scene::{Boundary, Slip};
        let walls = [(self.dbc, None), (self.mdbc, Some(Slip::Vel0)), (self.mdbc_noslip.is_some(), Some(Slip::NoSlip)), (self.mdbc_freeslip.is_some(), Some(Slip::FreeSlip))];
        if walls.iter().filter(|w| w.0).count() > 1 {
            bail!("more than one of -dbc, -mdbc, -mdbc_noslip, -mdbc_freeslip is given");
        }
        if let Some((_, slip)) = walls.iter().find(|w| w.0) {
            o.boundary = Some(if slip.is_some() { Boundary::Mdbc } else { Boundary::Dbc });
            o.slip = *slip;
        }
        for (opt, v) in [("-mdbc_noslip", &self.mdbc_noslip), ("-mdbc_freeslip", &self.mdbc_freeslip)] {
            if let Some(x) = v {
                if x != "0" {
                    bail!("unsupported: {opt}:{x}: the mDBC penetration control (nopen) of DualSPHysics v5.4");
                }
            }
        }
        if self.symplectic && self.verlet.is_some() {
            bail!("-symplectic and -verlet are both given");
        }
        if self.symplectic {
            o.step = Some(StepAlgorithm::Symplectic);
        }
        if let Some(n) = self.verlet {
            o.step = Some(StepAlgorithm::Verlet { euler_every: n });
        }
        match (self.cubic, self.wendland) {
            (true, true) => bail!("-cubic and -wendland are both given"),
            (true, false) => o.kernel = Some(KernelKind::Cubic),
            (false, true) => o.kernel = Some(KernelKind::Wendland),
            _ => {}
        }
        let viscos: Vec<Viscosity> = [
            self.viscoart.map(|a| Viscosity::Artificial { alpha: a }),
            self.viscolam.map(|nu| Viscosity::Laminar { nu }),
            self.viscolamsps.map(|nu| Viscosity::LaminarSps { nu }),
        ]
        .into_iter()
        .flatten()
        .collect();
        if viscos.len() > 1 {
            bail!("give only one of -viscoart, -viscolam, -viscolamsps");
        }
        o.visco = viscos.first().copied();
        if let Some(s) = &self.shifting {
            o.shifting = Some(match s.to_ascii_lowercase().as_str() {
                "none" | "0" => ShiftMode::None,
                "nobound" | "1" => ShiftMode::IgnoreBound,
                "nofixed" | "2" => ShiftMode::IgnoreFixed,
                "full" | "3" => ShiftMode::Full,
                other => bail!("-shifting:{other}: use none, nobound, nofixed or full"),
            });
        }
        if let Some(l) = &self.hbplaw {
            o.hbp_law = Some(match l.to_ascii_lowercase().as_str() {
                "dsph" | "dualsphysics" | "1" => HbpLaw::DualSphysics,
                "published" | "papanastasiou" | "2" => HbpLaw::Published,
                other => bail!("-hbplaw:{other}: use dsph or published"),
            });
        }
        if let Some(r) = &self.rhopout {
            let (a, b) = r.split_once(':').ok_or_else(|| anyhow!("-rhopout:{r}: expected -rhopout:min:max"))?;
            let a: f64 = a.trim().parse().map_err(|_| anyhow!("-rhopout:{r}: {a} is not a number"))?;
            let b: f64 = b.trim().parse().map_err(|_| anyhow!("-rhopout:{r}: {b} is not a number"))?;
            if !(a < b) {
                bail!("-rhopout:{r}: min must be below max");
            }
            o.rhop_out = Some((a, b));
        }
        Ok(o)
    }

    pub fn options(&self) -> Result<RunOptions> {
        let mut opt = RunOptions::new(self.outdir.clone());
        if let Some(d) = &self.dirdataout {
            opt.dirdataout = d.clone();
        }
        opt.save.svres = self.svres.map(|v| v != 0).unwrap_or(true);
        opt.save.csv_comma = match self.csvsep {
            None | Some(0) => false,
            Some(1) => true,
            Some(v) => bail!("-csvsep:{v}: use 0 (;) or 1 (,)"),
        };
        opt.save.state = match self.svstate {
            None | Some(1) => StateFiles::All,
            Some(0) => StateFiles::None,
            Some(2) => StateFiles::Last,
            Some(v) => bail!("-svstate:{v}: use 0 (none), 1 (beside every Part) or 2 (beside the newest Part)"),
        };
        if let Some(sv) = &self.sv {
            let s = &mut opt.save;
            for tok in sv.split(',').map(|t| t.trim().to_ascii_lowercase()).filter(|t| !t.is_empty()) {
                let (on, name) = match tok.strip_prefix('-') {
                    Some(n) => (false, n.to_string()),
                    None => (true, tok.trim_start_matches('+').to_string()),
                };
                match name.as_str() {
                    "binx" => s.binx = on,
                    "vtk" => s.vtk = on,
                    "csv" => s.csv = on,
                    "info" => {}
                    "all" => {
                        s.binx = on;
                        s.vtk = on;
                        s.csv = on;
                    }
                    "none" => {
                        s.binx = false;
                        s.vtk = false;
                        s.csv = false;
                    }
                    other => bail!("-sv:{sv}: unknown format {other} (use binx, info, vtk, csv, none)"),
                }
            }
        }
        opt.nsteps = self.nsteps;
        opt.svpips = self.svpips.map(|v| v != 0).unwrap_or(false);
        opt.nortimes = self.nortimes.map(|v| v != 0).unwrap_or(true);
        opt.threads = self.threads.or(self.ompthreads).unwrap_or(0);
        opt.deterministic = self.deterministic;
        opt.echo = !self.quiet;
        opt.divergence_checks = match self.divergencestop {
            None | Some(1) => true,
            Some(0) => false,
            Some(v) => bail!("-divergencestop:{v}: use 0 or 1"),
        };
        // Test hook, read once here: RSPH_INJECT_NAN=STEP:IDP gives fluid particle IDP a NaN
        // velocity in step STEP, to show what a blown-up run does (see Solver::inject_nan).
        if let Ok(v) = std::env::var("RSPH_INJECT_NAN") {
            let parsed = v.split_once(':').and_then(|(a, b)| Some((a.trim().parse::<u64>().ok()?, b.trim().parse::<u32>().ok()?)));
            opt.inject_nan = Some(parsed.ok_or_else(|| anyhow!("RSPH_INJECT_NAN={v}: expected STEP:IDP"))?);
        }
        Ok(opt)
    }
}

pub fn run(a: Args) -> Result<i32> {
    let ov = a.overrides()?;
    let mut opt = a.options()?;
    let input = load_input_limited(&a.case, a.dp, a.maxparticles)?;
    if let (Some(spec), Some(dir)) = (&a.partbegin, &a.partbegindir) {
        let r = crate::restart::PartBegin::parse(spec, dir)?.load(&input.particles)?;
        // Nothing of the earlier run may be overwritten (its Run.out, PartInfo, gauge CSVs).
        let same = |p: &std::path::Path| p.canonicalize().ok();
        if let (Some(from), Some(to)) = (r.file.parent().and_then(same), same(&a.outdir.join(&opt.dirdataout))) {
            if from == to {
                bail!("-partbegin: {} is the run being restarted; give the restart its own OUTDIR", a.outdir.display());
            }
        }
        opt.restart = Some(r);
    }
    for w in &input.case.warnings {
        eprintln!("{w}");
        opt.warnings.push(w.msg.clone());
    }
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &ov)?;
    std::fs::create_dir_all(&a.outdir).with_context(|| format!("creating {}", a.outdir.display()))?;
    // A stale TERMINATE from an earlier run would stop this one at its first PART.
    let term = a.outdir.join("TERMINATE");
    if term.exists() {
        bail!("{} exists: remove it to start a run in this folder", term.display());
    }
    let stop = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // A second signal while the first is being handled ends the process at once.
        signal_hook::flag::register_conditional_shutdown(sig, 130, Arc::clone(&stop)).context("installing the signal handler")?;
        signal_hook::flag::register(sig, Arc::clone(&stop)).context("installing the signal handler")?;
    }
    opt.stop = stop;
    opt.preamble = vec![
        format!("XmlFile=\"{}\"", input.case.file.display()),
        if input.gencase_log.is_empty() { "Particles: from the GenCase output .bi4".into() } else { "Particles: generated by rsph gencase".into() },
    ];
    let s = runner::run(scene, input.particles, opt)?;
    eprintln!(
        "{}: {} steps to t={:.6} s, {} PARTs, {} excluded (position {}, density {}, movement {}), {:.2} s ({:.3} us per particle-step){}",
        input.case.name,
        s.steps,
        s.time,
        s.parts,
        s.out_total,
        s.out_by[0],
        s.out_by[1],
        s.out_by[2],
        s.wall,
        s.us_per_particle_step(),
        s.stopped_by.map(|w| format!("; stopped: {w}")).unwrap_or_default()
    );
    Ok(0)
}
