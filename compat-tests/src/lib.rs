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
    let p = rsph::case::read_gencase_blocks(xml)?.0.ok_or_else(|| anyhow::anyhow!("{}: no <particles>", xml.display()))?;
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

/// An order-free summary of one mk block's particles, compact enough to keep for cases whose
/// GenCase `.bi4` is too large to store: count, bounding box, first and second moments about
/// the box's lower corner, and, for mDBC cases, how many normals are given and their sums.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockPrint {
    pub mk: u16,
    pub kind: String,
    pub count: u64,
    pub min: [f64; 3],
    pub max: [f64; 3],
    pub s1: [f64; 3],
    pub s2: [f64; 3],
    /// Normals given (non-zero), the sum of the vectors and of their lengths.
    pub normals: Option<(u64, [f64; 3], f64)>,
}

/// The [`BlockPrint`]s of a particle set whose particles are given by id; `blocks` are
/// `(kind, mk, count)` in id order (ids of a block are consecutive, as GenCase numbers them);
/// `nor` the mDBC normals by id (boundary ids only) when the case has them.
pub fn block_prints(blocks: &[(String, u16, u64)], idp: &[u32], pos: &[[f64; 3]], nor: Option<&[[f32; 3]]>) -> Vec<BlockPrint> {
    let mut first = Vec::with_capacity(blocks.len());
    let mut begin = 0u64;
    for b in blocks {
        first.push(begin);
        begin += b.2;
    }
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); blocks.len()];
    for (k, &id) in idp.iter().enumerate() {
        let b = first.partition_point(|&f| f <= id as u64).saturating_sub(1);
        members[b].push(k);
    }
    blocks.iter().zip(&members).map(|((kind, mk, _), ks)| {
        let mut min = [f64::INFINITY; 3];
        let mut max = [f64::NEG_INFINITY; 3];
        for &k in ks {
            for c in 0..3 {
                min[c] = min[c].min(pos[k][c]);
                max[c] = max[c].max(pos[k][c]);
            }
        }
        let (mut s1, mut s2) = ([0.0; 3], [0.0; 3]);
        for &k in ks {
            for c in 0..3 {
                let d = pos[k][c] - min[c];
                s1[c] += d;
                s2[c] += d * d;
            }
        }
        let normals = nor.map(|nor| {
            let (mut n, mut sum, mut len) = (0u64, [0.0; 3], 0.0);
            for &k in ks {
                let Some(v) = nor.get(idp[k] as usize) else { continue };
                if v.iter().any(|&x| x != 0.0) {
                    n += 1;
                    for c in 0..3 {
                        sum[c] += v[c] as f64;
                    }
                    len += v.iter().map(|&x| (x as f64).powi(2)).sum::<f64>().sqrt();
                }
            }
            (n, sum, len)
        });
        BlockPrint { mk: *mk, kind: kind.clone(), count: ks.len() as u64, min, max, s1, s2, normals }
    }).collect()
}

impl BlockPrint {
    /// One tab-separated line; f64 values in Rust's shortest round-trip form.
    pub fn to_line(&self) -> String {
        let f = |v: &[f64]| v.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join("\t");
        let mut s = format!("{}\t{}\t{}\t{}\t{}\t{}\t{}", self.mk, self.kind, self.count, f(&self.min), f(&self.max), f(&self.s1), f(&self.s2));
        if let Some((n, sum, len)) = self.normals {
            s += &format!("\t{n}\t{}\t{len:?}", f(&sum));
        }
        s
    }

    pub fn from_line(line: &str) -> anyhow::Result<BlockPrint> {
        let c: Vec<&str> = line.split('\t').collect();
        anyhow::ensure!(c.len() == 15 || c.len() == 20, "fingerprint line with {} columns: {line}", c.len());
        let num = |i: usize| -> anyhow::Result<f64> { Ok(c[i].parse()?) };
        let v3 = |i: usize| -> anyhow::Result<[f64; 3]> { Ok([num(i)?, num(i + 1)?, num(i + 2)?]) };
        let normals = if c.len() == 20 { Some((c[15].parse()?, v3(16)?, num(19)?)) } else { None };
        Ok(BlockPrint { mk: c[0].parse()?, kind: c[1].to_string(), count: c[2].parse()?, min: v3(3)?, max: v3(6)?, s1: v3(9)?, s2: v3(12)?, normals })
    }

    /// Why `self` (rsph's) is not `want` (GenCase's) for particles on a lattice of spacing
    /// `dp`: positions may differ by round-off (1e-6 dp each, summed), normals by 1e-4 dp each.
    pub fn differs_from(&self, want: &BlockPrint, dp: f64) -> Option<String> {
        let id = format!("mk {} ({})", want.mk, want.kind);
        if self.count != want.count {
            return Some(format!("{id}: {} particles, GenCase {}", self.count, want.count));
        }
        let n = self.count.max(1) as f64;
        let tol = 1e-6 * dp;
        for c in 0..3 {
            let ext = (want.max[c] - want.min[c]).abs().max(dp);
            let checks = [
                ("min", self.min[c], want.min[c], tol),
                ("max", self.max[c], want.max[c], tol),
                ("sum", self.s1[c], want.s1[c], tol * n),
                ("sum of squares", self.s2[c], want.s2[c], 2.0 * tol * ext * n),
            ];
            for (what, a, b, t) in checks {
                if (a - b).abs() > t {
                    return Some(format!("{id}: positions' {what} along {} {a:.9e} vs GenCase {b:.9e}", ["x", "y", "z"][c]));
                }
            }
        }
        match (self.normals, want.normals) {
            (_, None) => None,
            (None, Some(_)) => Some(format!("{id}: GenCase gives mDBC normals, rsph none")),
            (Some((na, sa, la)), Some((nb, sb, lb))) => {
                let t = 1e-4 * dp * n;
                if na != nb {
                    Some(format!("{id}: {na} particles with a normal, GenCase {nb}"))
                } else if (0..3).any(|c| (sa[c] - sb[c]).abs() > t) || (la - lb).abs() > t {
                    Some(format!("{id}: normals' sum {sa:?} vs GenCase {sb:?}"))
                } else {
                    None
                }
            }
        }
    }
}

/// rsph gencase on a loaded case, or why not: the reader's error, or the feature it refuses
/// and where, as the GenCase tallies print them.
pub fn generate_or_refusal(case: Result<rsph::case::Case, rsph::case::CaseError>) -> Result<rsph::gencase::Generated, String> {
    let case = case.map_err(|e| format!("read: {e}"))?;
    rsph::gencase::generate(&case).map_err(|e| match e {
        rsph::case::CaseError::Unsupported { feature, at } => format!("unsupported: {feature} at {}", at.path),
        e => format!("{e}"),
    })
}

/// Positions as sorted integer keys (to a nanometre), for comparing point sets exactly.
pub fn sorted_keys(pos: &[[f64; 3]]) -> Vec<(i64, i64, i64)> {
    let mut v: Vec<_> = pos.iter().map(|p| ((p[0] * 1e9).round() as i64, (p[1] * 1e9).round() as i64, (p[2] * 1e9).round() as i64)).collect();
    v.sort();
    v
}
