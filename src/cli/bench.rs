//! `rsph bench`: rsph's speed per particle-step on the cases users run, and DualSPHysics' on
//! the same particles in the same call when its binaries are at hand, so the ratio printed is
//! one measured now, on this machine, not a stored figure.
//!
//! Each case is generated once (rsph gencase, whose output DualSPHysics reads) and run by both
//! programs as separate processes, alternately, `--repeat` times each, with the same threads,
//! end time and PART interval and no particle output. The figure of a run is its steady state:
//! the runtime of every PART but the first (start-up, first sort, caches) over the particle-steps
//! they took, both read from the PART table of Run.out that both programs write
//! (PartTime, Steps, Time/Sec). The best of the repeats is kept for each program, and the ratio
//! of each pair is printed too, so the spread shows.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{anyhow, bail, Context, Result};

use crate::case::Case;
use crate::gencase::{generate_with, output};
use crate::resources::Budget;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Comma list of cases: 2d, 3d, 3d-1m, nn, nn-sph, nn-newtonian, lituya; `all` is every
    /// one but 3d-1m (several minutes a run for DualSPHysics).
    #[arg(long, default_value = "all")]
    pub case: String,
    /// Runs of each program per case (the best is kept).
    #[arg(long, default_value_t = 3)]
    pub repeat: usize,
    /// Threads of each program.
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
    /// Folder with DualSPHysics5.4CPU_linux64 and DualSPHysics5.0_NNewtonianCPU_linux64
    /// (default: ../shared/dualsphysics/linux beside the repository, when it is there).
    #[arg(long)]
    pub dsph: Option<PathBuf>,
    /// Time rsph only.
    #[arg(long)]
    pub no_dsph: bool,
    /// Folder holding the cases (default: the repository's xml-cases).
    #[arg(long)]
    pub cases_dir: Option<PathBuf>,
    /// Where the generated cases and the runs go (default: a temporary folder, removed after).
    #[arg(long)]
    pub work: Option<PathBuf>,
}

/// A change made to a case's text before it is generated.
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

/// Which DualSPHysics runs a case.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Dsph {
    V54,
    NNewtonian,
}

impl Dsph {
    fn binary(self) -> &'static str {
        match self {
            Dsph::V54 => "DualSPHysics5.4CPU_linux64",
            Dsph::NNewtonian => "DualSPHysics5.0_NNewtonianCPU_linux64",
        }
    }
}

struct BenchCase {
    name: &'static str,
    def: &'static str,
    edit: Edit,
    tmax: f64,
    tout: f64,
    dsph: Dsph,
}

const CASES: &[BenchCase] = &[
    BenchCase { name: "2d", def: "CaseDambreakVal2D/CaseDambreakVal2D_Def.xml", edit: Edit::None, tmax: 0.1, tout: 0.02, dsph: Dsph::V54 },
    BenchCase { name: "3d", def: "CaseDambreak3D/CaseDambreak3D_Def.xml", edit: Edit::Dp(0.02), tmax: 0.1, tout: 0.02, dsph: Dsph::V54 },
    BenchCase { name: "3d-1m", def: "CaseDambreak3D/CaseDambreak3D_Def.xml", edit: Edit::Dp(0.0048), tmax: 0.01, tout: 0.002, dsph: Dsph::V54 },
    BenchCase { name: "nn", def: "CasePoiseuilleNN/CasePoiseuilleNN_Def.xml", edit: Edit::None, tmax: 0.2, tout: 0.04, dsph: Dsph::NNewtonian },
    BenchCase { name: "nn-sph", def: "CasePoiseuilleNN/CasePoiseuilleNN_Def.xml", edit: Edit::Replace(SPH_GRADIENT), tmax: 0.2, tout: 0.04, dsph: Dsph::NNewtonian },
    BenchCase { name: "nn-newtonian", def: "CasePoiseuilleNN/CasePoiseuilleNN_Def.xml", edit: Edit::Replace(NEWTONIAN_TWIN), tmax: 0.2, tout: 0.04, dsph: Dsph::NNewtonian },
    BenchCase { name: "lituya", def: "Lituya2D/Lituya2D_Def.xml", edit: Edit::Dp(4.0), tmax: 1.0, tout: 0.2, dsph: Dsph::NNewtonian },
];

/// The steady state of one run, from its Run.out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Steady {
    pub seconds: f64,
    pub particle_steps: f64,
}

impl Steady {
    pub fn us(&self) -> f64 {
        self.seconds * 1e6 / self.particle_steps
    }
}

/// The PART table of a Run.out (rsph's, DualSPHysics v5.4's or v5.0-NNewtonian's): every PART
/// after the first, its runtime (Time/Sec times the simulated time it covers) and its
/// particle-steps (Steps times the Particles column, or `np` where there is none).
pub fn steady_state(run_out: &str, np: u64) -> Result<Steady> {
    let mut lines = run_out.lines().skip_while(|l| !(l.starts_with("PART ") && l.contains("PartTime") && l.contains("Time/Sec")));
    let head = lines.next().ok_or_else(|| anyhow!("no PART table"))?;
    let has_particles = head.contains("Particles");
    let mut rows = Vec::new();
    for l in lines {
        let t: Vec<&str> = l.split_whitespace().collect();
        let first = t.first().map(|s| s.trim_start_matches("Part_")).unwrap_or("");
        if t.len() < 6 || first.is_empty() || !first.bytes().all(|b| b.is_ascii_digit()) {
            continue;
        }
        let num = |s: &str| s.replace(',', "").parse::<f64>().map_err(|_| anyhow!("PART row {l:?}: {s:?} is not a number"));
        let (time, steps, per_sec) = (num(t[1])?, num(t[3])?, num(t[t.len() - 3])?);
        let n = if has_particles { num(t[4])? } else { np as f64 };
        rows.push((time, steps, per_sec, n));
    }
    if rows.len() < 2 {
        bail!("{} PART rows: at least 2 needed (the first is the warm-up)", rows.len());
    }
    let (mut seconds, mut particle_steps) = (0.0, 0.0);
    for w in rows.windows(2) {
        let (prev, r) = (w[0], w[1]);
        seconds += r.2 * (r.0 - prev.0);
        particle_steps += r.1 * r.3;
    }
    Ok(Steady { seconds, particle_steps })
}

fn edited_case(def: &Path, edit: Edit, tag: &str, work: &Path) -> Result<Case> {
    if let Edit::None = edit {
        return Ok(Case::load(def)?);
    }
    let mut text = std::fs::read_to_string(def).with_context(|| format!("reading {}", def.display()))?;
    match edit {
        Edit::Dp(dp) => {
            let at = text.find("<definition dp=\"").ok_or_else(|| anyhow!("{}: no <definition dp=", def.display()))? + "<definition dp=\"".len();
            let end = at + text[at..].find('"').ok_or_else(|| anyhow!("{}: bad dp attribute", def.display()))?;
            text = format!("{}{dp}{}", &text[..at], &text[end..]);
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
    let stem = def.file_name().and_then(|s| s.to_str()).unwrap_or("Case_Def.xml").replace("_Def.xml", "");
    let tmp = work.join(format!("{stem}{tag}_Def.xml"));
    std::fs::write(&tmp, text)?;
    // Files the case names (meshes, motion tables) are looked up beside the original.
    let mut c = Case::load(&tmp)?;
    c.dir = def.parent().unwrap_or(Path::new(".")).to_path_buf();
    Ok(c)
}

/// Runs `cmd` and reads the steady state of the Run.out it leaves in `out`.
fn timed(mut cmd: Command, out: &Path, np: u64, who: &str) -> Result<Steady> {
    let o = cmd.output().with_context(|| format!("starting {who}"))?;
    if !o.status.success() {
        bail!("{who} failed ({}): {}", o.status, String::from_utf8_lossy(&o.stderr).lines().last().unwrap_or(""));
    }
    let text = std::fs::read_to_string(out.join("Run.out")).with_context(|| format!("{who}: {}", out.join("Run.out").display()))?;
    steady_state(&text, np).with_context(|| format!("{who}: {}", out.join("Run.out").display()))
}

fn default_dsph() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/dualsphysics/linux")
}

pub fn run(a: Args) -> Result<i32> {
    let dir = a.cases_dir.clone().unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("xml-cases"));
    let names: Vec<&str> = a.case.split(',').map(str::trim).collect();
    let picked: Vec<&BenchCase> = if names == ["all"] {
        CASES.iter().filter(|c| c.name != "3d-1m").collect()
    } else {
        names.iter().map(|n| CASES.iter().find(|c| c.name == *n).ok_or_else(|| anyhow!("--case {n}: use {} or all", CASES.iter().map(|c| c.name).collect::<Vec<_>>().join(", ")))).collect::<Result<_>>()?
    };
    if a.repeat == 0 {
        bail!("--repeat 0: at least one run is needed");
    }
    let dsph_dir = if a.no_dsph { None } else { Some(a.dsph.clone().unwrap_or_else(default_dsph)).filter(|d| d.is_dir()) };
    let me = std::env::current_exe().context("the rsph binary")?;
    let keep = a.work.is_some();
    let work = a.work.clone().unwrap_or_else(|| std::env::temp_dir().join(format!("rsph-bench-{}", std::process::id())));
    std::fs::create_dir_all(&work).with_context(|| format!("creating {}", work.display()))?;
    println!("rsph bench: {} threads each, best of {} runs, steady state (every PART but the first)", a.threads, a.repeat);
    println!("pair loops: {}", crate::solver::isa::describe(crate::solver::isa::chosen()));
    match &dsph_dir {
        Some(d) => println!("DualSPHysics: {}", d.display()),
        None => println!("DualSPHysics: not timed ({})", if a.no_dsph { "--no-dsph" } else { "no ../shared/dualsphysics/linux; --dsph DIR" }),
    }
    println!();
    println!("| case | particles | rsph µs/particle-step | DualSPHysics µs/particle-step | speed ratio (best) | ratios of the pairs |");
    println!("|---|---|---|---|---|---|");
    for c in picked {
        let cw = work.join(c.name);
        std::fs::create_dir_all(&cw)?;
        let case = edited_case(&dir.join(c.def), c.edit, &c.name.replace('-', ""), &cw)?;
        let g = generate_with(&case, &Budget::run(0, &case))?;
        let base = cw.join(&case.name);
        output::write_all(&case, &g, &base).with_context(|| format!("writing {}", base.display()))?;
        let np = g.particles.len() as u64;
        let xml = base.with_extension("xml");
        let options = [format!("-tmax:{}", c.tmax), format!("-tout:{}", c.tout), "-sv:none".into(), format!("-ompthreads:{}", a.threads)];
        let dsph_bin = dsph_dir.as_ref().map(|d| d.join(c.dsph.binary())).filter(|b| b.is_file());
        let (mut ours, mut theirs) = (Vec::new(), Vec::new());
        for r in 0..a.repeat {
            let out = cw.join(format!("rsph{r}"));
            let mut cmd = Command::new(&me);
            cmd.arg("run").arg(&xml).arg(&out).args(&options).arg("--quiet");
            ours.push(timed(cmd, &out, np, "rsph")?);
            if let Some(bin) = &dsph_bin {
                let out = cw.join(format!("dsph{r}"));
                let mut cmd = Command::new(bin);
                cmd.arg(&base).arg(&out).args(&options);
                theirs.push(timed(cmd, &out, np, c.dsph.binary())?);
            }
        }
        let best = |v: &[Steady]| v.iter().map(Steady::us).fold(f64::INFINITY, f64::min);
        let (b_ours, b_theirs) = (best(&ours), best(&theirs));
        let (dsph_col, ratio, pairs) = if theirs.is_empty() {
            ("not timed".to_string(), "".to_string(), "".to_string())
        } else {
            let p: Vec<String> = ours.iter().zip(&theirs).map(|(o, t)| format!("{:.2}", t.us() / o.us())).collect();
            (format!("{b_theirs:.3} ({})", c.dsph.binary()), format!("{:.2}x", b_theirs / b_ours), p.join(", "))
        };
        println!("| {} | {np} | {b_ours:.3} | {dsph_col} | {ratio} | {pairs} |", c.name);
    }
    if !keep {
        let _ = std::fs::remove_dir_all(&work);
    }
    Ok(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_part_tables_of_both_programs_are_read() {
        // DualSPHysics v5.4 (with Particles and Cells columns).
        let v54 = "x\nPART   PartTime   TotalSteps   Steps    Particles    Cells        Time/Sec   Finish time        \n=====\n**Updated allocated memory\n00001   0.010000          157      157        5,501          703      50.00  22-12-2026 03:23:55\n00002   0.020000          313      156        5,000          703      40.00  22-12-2026 03:23:55\n00003   0.030000          470      157        5,000          740      60.00  22-12-2026 03:23:55\n";
        let s = steady_state(v54, 1).unwrap();
        assert!((s.seconds - 1.0).abs() < 1e-12, "{s:?}");
        assert_eq!(s.particle_steps, 156.0 * 5000.0 + 157.0 * 5000.0);
        // DualSPHysics v5.0-NNewtonian (no Particles column): np is the case's.
        let nn = "PART       PartTime      TotalSteps    Steps    Time/Sec   Finish time        \n==\nPart_0001      0.010037           157      157      54.47  22-12-2026 03:23:58\nPart_0002      0.020005           313      156      46.24  22-12-2026 03:23:57\n";
        let s = steady_state(nn, 5501).unwrap();
        assert!((s.seconds - 46.24 * (0.020005 - 0.010037)).abs() < 1e-12);
        assert_eq!(s.particle_steps, 156.0 * 5501.0);
        assert!(steady_state("no table", 1).is_err());
        assert!(steady_state(&nn.lines().take(3).collect::<Vec<_>>().join("\n"), 1).is_err(), "one PART is only the warm-up");
    }
}
