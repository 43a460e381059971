//! Whole-case checks against real DualSPHysics data in `../shared`: helpers shared by the
//! tests in `tests/`.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

pub mod channel;

/// The shared reference folder beside the repository (`../shared`).
pub fn shared_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared")
}

/// Skips (prints and returns None) when the reference data is not there.
pub fn shared_or_skip(sub: &str) -> Option<PathBuf> {
    let p = shared_dir().join(sub);
    if p.exists() {
        Some(p)
    } else {
        eprintln!("skipping: {} is absent", p.display());
        None
    }
}

/// The workspace's release rsph binary (`$CARGO_TARGET_DIR/release/rsph`, else
/// `target/release/rsph`), for tests that drive it as a child process; None (with a message)
/// when it is absent. This crate links rsph as a library, so `CARGO_BIN_EXE_rsph` is not set;
/// `cargo test --workspace --release` builds the binary.
pub fn rsph_binary_or_skip() -> Option<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let bin = target.join("release").join(format!("rsph{}", std::env::consts::EXE_SUFFIX));
    if bin.is_file() {
        Some(bin)
    } else {
        eprintln!("skipping: {} is absent (cargo build --release builds it)", bin.display());
        None
    }
}

/// Runs the CLI exactly as a script would (DualSPHysics-style options) and returns its exit
/// code; an error fails the test with its whole context.
pub fn rsph_cli(args: &[&str]) -> i32 {
    let v: Vec<String> = std::iter::once("rsph").chain(args.iter().copied()).map(String::from).collect();
    rsph::cli::main_with(v).unwrap_or_else(|e| panic!("rsph {args:?} failed: {e:#}"))
}

/// `rsph ARGS` as a script sees it: the exit code main() would give (an error is 1) and the
/// error text (empty on success), for runs that are expected to fail.
pub fn rsph_exit(args: &[&str]) -> (i32, String) {
    let v: Vec<String> = std::iter::once("rsph").chain(args.iter().copied()).map(String::from).collect();
    match rsph::cli::main_with(v) {
        Ok(code) => (code, String::new()),
        Err(e) => (1, format!("{e:#}")),
    }
}

/// `rsph compare` of the run folder `out` against the reference run `reference` (Parts paired
/// by number, particles by Idp), with the largest difference allowed per variable: prints the
/// report and fails unless `parts` Part files were paired and every tolerance holds.
pub fn assert_matches_reference(out: &Path, reference: &Path, tols: &[(&str, f64)], parts: usize) {
    let tols: Vec<(String, f64)> = tols.iter().map(|(v, t)| (v.to_string(), *t)).collect();
    let rep = rsph::post::compare::compare(out, reference, &tols).expect("compare");
    print!("{}", rep.text());
    assert_eq!(rep.parts_compared, parts, "Part files paired with {}", reference.display());
    assert!(rep.ok(), "rsph left {} beyond the tolerances", reference.display());
}

/// The step count a run folder's `Run.out` reports ("Steps of simulation....: 4,066" → 4066).
pub fn run_steps(run_out: &Path) -> u64 {
    let t = std::fs::read_to_string(run_out).unwrap_or_else(|e| panic!("{}: {e}", run_out.display()));
    let l = t.lines().find(|l| l.starts_with("Steps of simulation")).unwrap_or_else(|| panic!("{}: no steps line", run_out.display()));
    l.rsplit(' ').next().unwrap().replace(',', "").parse().expect("step count")
}

/// The largest distance between the same particle (by Idp) in two Part files.
pub fn max_distance_by_id(a: &Path, b: &Path) -> f64 {
    let (a, b) = (rsph::io::partdata::PartData::read(a).expect("Part file"), rsph::io::partdata::PartData::read(b).expect("Part file"));
    let by_id: HashMap<u32, [f64; 3]> = b.idp.iter().copied().zip(b.pos.iter().copied()).collect();
    a.idp.iter().zip(&a.pos).map(|(i, p)| {
        let q = by_id[i];
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    }).fold(0.0, f64::max)
}

/// `(kind, mk, count)` blocks of a GenCase output xml's `<execution><particles>`.
pub fn gencase_blocks(xml: &Path) -> anyhow::Result<Vec<(String, u16, u64)>> {
    let case = rsph::case::Case::load(xml)?;
    let p = case.particles.ok_or_else(|| anyhow::anyhow!("{}: no <particles>", xml.display()))?;
    Ok(p.blocks.iter().map(|b| (b.kind.xml_name().to_string(), b.mk, b.count)).collect())
}

/// Largest distance from any point of `a` to its nearest point of `b`, using a hash grid of
/// cell `cell` (points of both sets are expected to be close to a common lattice).
pub fn max_nearest_distance(a: &[[f64; 3]], b: &[[f64; 3]], cell: f64) -> f64 {
    let key = |p: &[f64; 3]| [(p[0] / cell).floor() as i64, (p[1] / cell).floor() as i64, (p[2] / cell).floor() as i64];
    let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (i, p) in b.iter().enumerate() {
        grid.entry(key(p)).or_default().push(i);
    }
    let mut worst: f64 = 0.0;
    for p in a {
        let k = key(p);
        let mut best = f64::INFINITY;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(v) = grid.get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                        for &j in v {
                            let q = &b[j];
                            let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
                            best = best.min(d);
                        }
                    }
                }
            }
        }
        worst = worst.max(best);
    }
    worst
}

/// Relative difference at 6 significant digits: true when `a` and `b` agree to them.
pub fn same6(a: f64, b: f64) -> bool {
    if a == b {
        return true;
    }
    let scale = a.abs().max(b.abs());
    (a - b).abs() <= 5e-6 * scale
}

/// Loads a corpus case as GenCase saw it: where `xml-corpus/data/<stem>/` holds the case's
/// external files (STL, VTK...), the case and those files are copied to a scratch folder
/// first, as the gencase-corpus procedure did.
pub fn load_corpus_case(corpus: &Path, stem: &str) -> Result<rsph::case::Case, rsph::case::CaseError> {
    load_corpus_case_as(corpus, stem, None)
}

/// [`load_corpus_case`] for GenCase's output `out` (`OUT/NAME`: its `CaseName` names the
/// shape files a case may read back, its folder is where GenCase looks for them).
pub fn load_corpus_case_as(corpus: &Path, stem: &str, out: Option<&Path>) -> Result<rsph::case::Case, rsph::case::CaseError> {
    let def = corpus.join(format!("{stem}_Def.xml"));
    let data = corpus.join("data").join(stem);
    if !data.is_dir() {
        return rsph::case::Case::load_as(&def, None, out);
    }
    let tmp = std::env::temp_dir().join(format!("rsph-corpus-{}-{stem}", std::process::id()));
    let _ = std::fs::create_dir_all(&tmp);
    copy_dir(&data, &tmp);
    let target = tmp.join(format!("{stem}_Def.xml"));
    std::fs::copy(&def, &target).map_err(|e| rsph::case::CaseError::Io(format!("copying {}: {e}", def.display())))?;
    rsph::case::Case::load_as(&target, None, out)
}

fn copy_dir(from: &Path, to: &Path) {
    if let Ok(rd) = std::fs::read_dir(from) {
        for e in rd.flatten() {
            let p = e.path();
            let t = to.join(e.file_name());
            if p.is_dir() {
                let _ = std::fs::create_dir_all(&t);
                copy_dir(&p, &t);
            } else {
                let _ = std::fs::copy(&p, &t);
            }
        }
    }
}

/// Fluid speed statistics of a Part (particles with `idp >= nbound`): largest, 99th
/// percentile and RMS, in m/s.
pub fn speed_stats(pd: &rsph::io::partdata::PartData, nbound: u32) -> (f64, f64, f64) {
    let mut v: Vec<f64> = (0..pd.npok()).filter(|&i| pd.idp[i] >= nbound).map(|i| pd.vel[i].iter().map(|c| (*c as f64).powi(2)).sum::<f64>().sqrt()).collect();
    if v.is_empty() {
        return (0.0, 0.0, 0.0);
    }
    v.sort_by(|a, b| b.total_cmp(a));
    let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    (v[0], v[v.len() / 100], rms)
}

/// `rsph run` of CaseDambreakVal2D at dp 0.02 into `out` to `tmax` seconds, a Part every
/// 0.01 s, 2 threads: the small Verlet run of the kill and disk-fault tests.
pub fn dambreak2d_coarse_args(out: &Path, tmax: f64) -> Vec<String> {
    let case = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
    let mut v: Vec<String> = vec!["run".into(), case.display().to_string(), out.display().to_string()];
    v.extend(["-dp:0.02".to_string(), format!("-tmax:{tmax}"), "-tout:0.01".into(), "-ompthreads:2".into(), "--quiet".into()]);
    v
}

/// Part numbers of the run folder `dir` (`dir/data/Part_NNNN.bi4`), sorted.
pub fn part_numbers(dir: &Path) -> Vec<u32> {
    let mut v: Vec<u32> = std::fs::read_dir(dir.join("data"))
        .map(|r| r.filter_map(|e| e.ok()).filter_map(|e| e.file_name().to_str()?.strip_prefix("Part_")?.strip_suffix(".bi4")?.parse().ok()).collect())
        .unwrap_or_default();
    v.sort();
    v
}

/// What a run that was killed or failed must leave: every Part and the solver state beside it
/// read back, and every CSV holds whole lines (the rows before its first blank line have the
/// header's number of fields, and the file ends with a newline).
pub fn assert_run_folder_whole(dir: &Path) {
    for n in part_numbers(dir) {
        let p = dir.join(format!("data/Part_{n:04}.bi4"));
        rsph::io::partdata::PartData::read(&p).unwrap_or_else(|e| panic!("{}: {e:#}", p.display()));
        let s = rsph::restart::state_file::beside(&p);
        assert!(s.exists(), "{} has no solver state beside it", p.display());
        rsph::restart::state_file::read(&s).unwrap_or_else(|e| panic!("{}: {e:#}", s.display()));
    }
    for e in std::fs::read_dir(dir).expect("run folder").filter_map(|e| e.ok()) {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "csv") {
            let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            if text.is_empty() {
                continue;
            }
            assert!(text.ends_with('\n'), "{} ends inside a line", p.display());
            let mut rows = text.lines().take_while(|l| !l.trim().is_empty());
            let fields = rows.next().map_or(0, |h| h.split(';').count());
            for (i, r) in rows.enumerate() {
                assert_eq!(r.split(';').count(), fields, "{} row {}: {r:?} is not a whole row", p.display(), i + 2);
            }
        }
    }
}

/// Mean pressure of the boundary particles (`idp < nbound`) at height `z` (within 1e-4 m)
/// with `x0 < x < x1`, from their density by Tait's equation (ρ0 `rho0`, `b`, γ `gamma`), and
/// how many there are: the wall pressure of a flat bottom away from its corners.
pub fn wall_pressure(pd: &rsph::io::partdata::PartData, nbound: u32, z: f64, x0: f64, x1: f64, [rho0, b, gamma]: [f64; 3]) -> (f64, usize) {
    let p: Vec<f64> = (0..pd.npok())
        .filter(|&i| pd.idp[i] < nbound && (pd.pos[i][2] - z).abs() < 1e-4 && pd.pos[i][0] > x0 && pd.pos[i][0] < x1)
        .map(|i| b * ((pd.rhop[i] as f64 / rho0).powf(gamma) - 1.0))
        .collect();
    (p.iter().sum::<f64>() / p.len().max(1) as f64, p.len())
}
