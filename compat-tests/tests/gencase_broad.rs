//! rsph gencase against the real GenCase v5.4 on the broad set: every `*_Def.xml` of
//! DualSPHysics' own example packages (the 5.0 and 5.2 trees and the 5.4 repository), with
//! GenCase's output kept compactly in `compat-tests/data/gencase_broad` (README there): mk
//! blocks, counts, constants, a per-block fingerprint of positions and normals, and the
//! positions themselves where small. Prints the tally: identical, differing (warned or
//! silent, with the first differing mk), refused (with the feature).
//!
//! `RSPH_BROAD_PRINTS=DIR` writes the fingerprints instead, from the GenCase outputs in
//! `DIR/<case>/out` (how the data was made; see the README).

use std::path::{Path, PathBuf};

use compat_tests::*;
use rsph::case::Case;
use rsph::io::partdata::PartData;

/// Cases that must keep matching exactly: a regression below this fails. Raise it as rules
/// are added.
const MIN_MATCHING: usize = 238;
/// Cases whose particles differ from GenCase's with no rsph warning: the issue asks for none;
/// this ceiling may only go down.
const MAX_SILENT: usize = 8;

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data/gencase_broad")
}

struct Row {
    name: String,
    status: String,
}

fn summary() -> Vec<Row> {
    let text = std::fs::read_to_string(data().join("SUMMARY.tsv")).expect("gencase_broad/SUMMARY.tsv");
    text.lines().skip(1).filter_map(|l| {
        let c: Vec<&str> = l.split('\t').collect();
        (c.len() >= 3).then(|| Row { name: c[0].to_string(), status: c[2].to_string() })
    }).collect()
}

/// The case's `_Def.xml` (one per folder) and its stem.
fn def_of(dir: &Path) -> Option<(PathBuf, String)> {
    std::fs::read_dir(dir).ok()?.flatten().map(|e| e.path()).find_map(|p| {
        let n = p.file_name()?.to_str()?.to_string();
        n.strip_suffix("_Def.xml").map(|s| (p.clone(), s.to_string()))
    })
}

enum Outcome {
    Match,
    Differs { why: String, warned: bool },
    Refused(String),
}

fn check(name: &str) -> Outcome {
    let dir = data().join(name);
    let Some((def, stem)) = def_of(&dir) else { return Outcome::Refused("no _Def.xml kept".into()) };
    let refdir = dir.join("gencase");
    let xml = refdir.join(format!("{stem}.xml"));
    // rsph writes where GenCase did (OUT/<stem>, the name shape files are read back by).
    let out = std::env::temp_dir().join(format!("rsph-gencase-broad-{}", std::process::id())).join(name).join(&stem);
    let g = match generate_or_refusal(Case::load_as(&def, None, Some(&out))) {
        Ok(g) => g,
        Err(why) => return Outcome::Refused(why),
    };
    let warned = !g.warnings.is_empty();
    let differs = |why: String| Outcome::Differs { why, warned };
    let want = match gencase_blocks(&xml) {
        Ok(b) => b,
        Err(e) => return differs(format!("cannot read GenCase xml: {e}")),
    };
    let got: Vec<(String, u16, u64)> = g.particles.blocks.iter().map(|b| (b.kind.xml_name().to_string(), b.mk, b.count)).collect();
    if got != want {
        let first = got.iter().zip(&want).position(|(a, b)| a != b).unwrap_or(got.len().min(want.len()));
        let show = |v: &[(String, u16, u64)]| v.get(first).map(|(k, m, c)| format!("mk{m}:{k}:{c}")).unwrap_or_else(|| "none".into());
        return differs(format!("block {first}: rsph {} vs GenCase {} ({} vs {} blocks)", show(&got), show(&want), got.len(), want.len()));
    }
    if let Some(rc) = rsph::case::read_gencase_blocks(&xml).ok().and_then(|c| c.1) {
        let c = &g.constants;
        for (n, a, b) in [("h", c.h, rc.h), ("B", c.b, rc.b), ("massbound", c.massbound, rc.massbound), ("massfluid", c.massfluid, rc.massfluid)] {
            if !same6(a, b) {
                return differs(format!("{n} {a} vs GenCase {b}"));
            }
        }
    }
    let dp = g.constants.dp;
    let prints = match std::fs::read_to_string(refdir.join("fingerprint.tsv")) {
        Ok(t) => t.lines().map(BlockPrint::from_line).collect::<anyhow::Result<Vec<_>>>().expect("fingerprint.tsv"),
        Err(e) => return differs(format!("no fingerprint.tsv: {e}")),
    };
    let nor = (!g.particles.bound_nor.is_empty()).then_some(&g.particles.bound_nor[..]);
    let ours = block_prints(&got, &g.particles.idp, &g.particles.pos, nor);
    for (a, b) in ours.iter().zip(&prints) {
        if let Some(w) = a.differs_from(b, dp) {
            return differs(w);
        }
    }
    let bi4 = refdir.join(format!("{stem}.bi4"));
    if bi4.exists() {
        let p = PartData::read(&bi4).expect("GenCase bi4");
        let d = max_nearest_distance(&g.particles.pos, &p.pos, dp).max(max_nearest_distance(&p.pos, &g.particles.pos, dp));
        if d > 1e-9 * dp.max(1.0) {
            return differs(format!("positions: largest nearest-match distance {d:.3e} m (dp {dp})"));
        }
    }
    Outcome::Match
}

#[test]
fn gencase_matches_real_gencase_on_broad_set() {
    if std::env::var_os("RSPH_BROAD_PRINTS").is_some() {
        return;
    }
    // RSPH_BROAD_ONLY=TEXT: only the cases whose name contains TEXT (while working on a rule).
    let only = std::env::var("RSPH_BROAD_ONLY").ok();
    let rows: Vec<Row> = summary().into_iter().filter(|r| only.as_ref().is_none_or(|o| r.name.contains(o.as_str()))).collect();
    let (mut ok, mut warned, mut silent, mut refused) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut not_finished = 0;
    for r in &rows {
        if r.status != "ok" {
            not_finished += 1;
            continue;
        }
        match check(&r.name) {
            Outcome::Match => ok.push(r.name.clone()),
            Outcome::Differs { why, warned: true } => warned.push(format!("{}: {why}", r.name)),
            Outcome::Differs { why, warned: false } => silent.push(format!("{}: {why}", r.name)),
            Outcome::Refused(w) => refused.push(format!("{}: {w}", r.name)),
        }
    }
    let total = ok.len() + warned.len() + silent.len() + refused.len();
    println!(
        "gencase broad set: {} of {total} cases GenCase finished are identical ({:.0}%), {} differ with a warning, {} differ silently, {} refused ({not_finished} more GenCase did not finish)",
        ok.len(),
        100.0 * ok.len() as f64 / total.max(1) as f64,
        warned.len(),
        silent.len(),
        refused.len()
    );
    for s in &silent {
        println!("SILENT   {s}");
    }
    for w in &warned {
        println!("WARNED   {w}");
    }
    for r in &refused {
        println!("REFUSED  {r}");
    }
    if only.is_some() {
        return;
    }
    assert!(ok.len() >= MIN_MATCHING, "only {} cases identical (floor {MIN_MATCHING})", ok.len());
    assert!(silent.len() <= MAX_SILENT, "{} cases differ from GenCase silently (ceiling {MAX_SILENT})", silent.len());
}

/// Writes `gencase/fingerprint.tsv` for each case from GenCase's own output under
/// `$RSPH_BROAD_PRINTS/<case>/out`, and keeps that .bi4 when it is small.
#[test]
fn write_broad_fingerprints() {
    let Some(src) = std::env::var_os("RSPH_BROAD_PRINTS").map(PathBuf::from) else { return };
    for r in summary().iter().filter(|r| r.status == "ok") {
        let Some((_, stem)) = def_of(&data().join(&r.name)) else { continue };
        let out = src.join(&r.name).join("out");
        let refdir = data().join(&r.name).join("gencase");
        let blocks = gencase_blocks(&refdir.join(format!("{stem}.xml"))).expect("GenCase xml");
        let bi4 = out.join(format!("{stem}.bi4"));
        let p = PartData::read(&bi4).unwrap_or_else(|e| panic!("{}: {e}", bi4.display()));
        // BoundNor is in file order; the fingerprint takes normals by id.
        let nor = p.bound_nor().expect("BoundNor").map(|n| {
            let mut by_id = vec![[0f32; 3]; n.len()];
            for (k, v) in n.iter().enumerate() {
                by_id[p.idp[k] as usize] = *v;
            }
            by_id
        });
        let lines: Vec<String> = block_prints(&blocks, &p.idp, &p.pos, nor.as_deref()).iter().map(BlockPrint::to_line).collect();
        std::fs::write(refdir.join("fingerprint.tsv"), lines.join("\n") + "\n").unwrap();
        if std::fs::metadata(&bi4).map(|m| m.len()).unwrap_or(u64::MAX) <= 256 * 1024 {
            std::fs::copy(&bi4, refdir.join(format!("{stem}.bi4"))).unwrap();
        }
    }
}
