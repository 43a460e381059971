//! `rsph bench`: solver speed on the dam-break cases for a fixed number of steps, with the
//! numbers DualSPHysics v5.4 CPU gives on the project's 2-core machine for comparison
//! (µs per particle-step, from the refdata runs and the clean timings), and on the
//! two-layer non-Newtonian Poiseuille channel against the same channel run Newtonian
//! (`--case nn`: what the HBP rheology costs per particle-step).

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{anyhow, bail, Context, Result};

use crate::case::Case;
use crate::scene::{Overrides, Scene};
use crate::solver::Solver;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Which cases: 2d, 3d, 3d-fine, nn (the HBP channel and its Newtonian twin) or all.
    #[arg(long, default_value = "all")]
    pub case: String,
    /// Steps to time (after a few warm-up steps).
    #[arg(long, default_value_t = 200)]
    pub steps: u64,
    /// Threads (0 = all cores).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Folder holding CaseDambreakVal2D/ and CaseDambreak3D/ (default: the repository's xml-cases).
    #[arg(long)]
    pub cases_dir: Option<PathBuf>,
}

/// One benchmark result.
#[derive(Debug, Clone)]
pub struct BenchResult {
    pub name: String,
    pub np: usize,
    pub steps: u64,
    pub seconds: f64,
    pub real: u64,
    pub checked: u64,
    /// DualSPHysics v5.4 CPU, 2 threads, same machine: µs per particle-step (0: no clean figure).
    pub dsph_us: f64,
}

impl BenchResult {
    pub fn us_per_particle_step(&self) -> f64 {
        self.seconds * 1e6 / (self.np as f64 * self.steps as f64)
    }
    pub fn line(&self) -> String {
        let ps = self.np as f64 * self.steps as f64;
        let dsph = if self.dsph_us > 0.0 {
            format!("DualSPHysics {:.2}, ratio {:.2}", self.dsph_us, self.us_per_particle_step() / self.dsph_us)
        } else {
            "no clean DualSPHysics figure".to_string()
        };
        format!(
            "{:<28} np {:>7}  {:>5} steps  {:>8.3} s  {:.3e} particle-steps/s  {:.3} us/particle-step ({dsph})  real {:.3e}/s checked {:.3e}/s ({:.1} / {:.1} per particle)",
            self.name,
            self.np,
            self.steps,
            self.seconds,
            ps / self.seconds,
            self.us_per_particle_step(),
            self.real as f64 / self.seconds,
            self.checked as f64 / self.seconds,
            self.real as f64 / ps,
            self.checked as f64 / ps,
        )
    }
}

/// A change made to a case's text before it is benchmarked.
#[derive(Debug, Clone, Copy)]
pub enum Edit {
    None,
    /// `<definition dp>` replaced.
    Dp(f64),
    /// Literal replacements.
    Replace(&'static [(&'static str, &'static str)]),
}

/// The two-layer HBP channel run by the Newtonian solver (laminar ν = 0.1, the phases' visco).
const NEWTONIAN_TWIN: &[(&str, &str)] = &[
    ("key=\"RheologyTreatment\" value=\"2\"", "key=\"RheologyTreatment\" value=\"1\""),
    ("key=\"ViscoTreatment\" value=\"2\"", "key=\"ViscoTreatment\" value=\"3\""),
    ("key=\"Visco\" value=\"0.05\"", "key=\"Visco\" value=\"0.1\""),
];
const SPH_GRADIENT: &[(&str, &str)] = &[("key=\"VelocityGradientType\" value=\"1\"", "key=\"VelocityGradientType\" value=\"2\"")];

/// Loads a `_Def.xml`, edited as asked, and times `steps` steps.
pub fn bench_case(def: &Path, edit: Edit, name: &str, steps: u64, dsph_us: f64) -> Result<BenchResult> {
    let case = match edit {
        Edit::None => Case::load(def)?,
        _ => {
            let mut text = std::fs::read_to_string(def).with_context(|| format!("reading {}", def.display()))?;
            match edit {
                Edit::Dp(dp) => {
                    let re_at = text.find("<definition dp=\"").ok_or_else(|| anyhow!("{}: no <definition dp=", def.display()))?;
                    let start = re_at + "<definition dp=\"".len();
                    let end = start + text[start..].find('"').ok_or_else(|| anyhow!("bad dp attribute"))?;
                    text = format!("{}{}{}", &text[..start], dp, &text[end..]);
                }
                Edit::Replace(list) => {
                    for (a, b) in list {
                        if !text.contains(a) {
                            bail!("{}: {a} not found", def.display());
                        }
                        text = text.replace(a, b);
                    }
                }
                Edit::None => {}
            }
            let edited = text;
            let stem = def.file_name().and_then(|s| s.to_str()).unwrap_or("Case_Def.xml").replace("_Def.xml", "");
            let tmp = def.with_file_name(format!("{stem}Bench{}_Def.xml", name.replace([' ', '.'], "")));
            let dir = std::env::temp_dir().join(format!("rsph-bench-{}", std::process::id()));
            std::fs::create_dir_all(&dir)?;
            let tmp = dir.join(tmp.file_name().unwrap_or_default());
            std::fs::write(&tmp, edited)?;
            let c = Case::load(&tmp);
            let _ = std::fs::remove_file(&tmp);
            c?
        }
    };
    let g = crate::gencase::generate(&case)?;
    let ov = Overrides { tmax: Some(1e9), ..Default::default() };
    let scene = Scene::new(&case, &g.constants, &g.particles, &ov)?;
    let mut s = Solver::new(scene, &g.particles)?;
    for _ in 0..5 {
        s.step()?;
    }
    let (r0, c0) = (s.totals.real, s.totals.checked);
    let t0 = Instant::now();
    let np = s.np();
    for _ in 0..steps {
        s.step()?;
    }
    let seconds = t0.elapsed().as_secs_f64();
    Ok(BenchResult { name: name.into(), np, steps, seconds, real: s.totals.real - r0, checked: s.totals.checked - c0, dsph_us })
}

pub fn cases_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("xml-cases")
}

pub fn run(a: Args) -> Result<i32> {
    let dir = a.cases_dir.clone().unwrap_or_else(cases_dir);
    let d2 = dir.join("CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
    let d3 = dir.join("CaseDambreak3D/CaseDambreak3D_Def.xml");
    let nn = dir.join("CasePoiseuilleNN/CasePoiseuilleNN_Def.xml");
    let dam: Vec<(&str, &Path, Edit, f64)> =
        vec![("dambreak2d dp0.01", &d2, Edit::None, 0.42), ("dambreak3d dp0.02", &d3, Edit::Dp(0.02), 1.9), ("dambreak3d dp0.0125", &d3, Edit::Dp(0.0125), 2.3)];
    // The DualSPHysics 5.0-NNewtonian run of this channel in refdata ran on a shared machine:
    // its 7.5 us per particle-step is no speed figure.
    let nns: Vec<(&str, &Path, Edit, f64)> = vec![
        ("poiseuille2d newtonian", &nn, Edit::Replace(NEWTONIAN_TWIN), 0.0),
        ("poiseuille2d hbp fda", &nn, Edit::None, 0.0),
        ("poiseuille2d hbp sph", &nn, Edit::Replace(SPH_GRADIENT), 0.0),
    ];
    let list: Vec<(&str, &Path, Edit, f64)> = match a.case.as_str() {
        "2d" => vec![dam[0]],
        "3d" => vec![dam[1]],
        "3d-fine" => vec![dam[2]],
        "nn" => nns,
        "all" => dam.into_iter().chain(nns).collect(),
        other => bail!("--case {other}: use 2d, 3d, 3d-fine, nn or all"),
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(a.threads).build()?;
    println!("rsph bench: {} threads, {} steps per case", pool.current_num_threads(), a.steps);
    let mut newtonian = None;
    for (name, def, edit, us) in list {
        let r = pool.install(|| bench_case(def, edit, name, a.steps, us))?;
        println!("{}", r.line());
        if name.contains("newtonian") {
            newtonian = Some(r.us_per_particle_step());
        } else if let (true, Some(n)) = (name.contains("hbp"), newtonian) {
            println!("{:<28} {:.2}x the Newtonian channel per particle-step", "", r.us_per_particle_step() / n);
        }
    }
    Ok(0)
}
