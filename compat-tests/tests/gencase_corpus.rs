//! rsph gencase against what the real GenCase v5.4 wrote for the XML corpus
//! (`../shared/refdata/gencase-corpus`): per-mk blocks, h, B, masses, and positions where
//! GenCase's `.bi4` is kept. Prints the tally and every case that differs, with why.

use std::path::Path;

use compat_tests::*;
use rsph::case::{Case, CaseError};
use rsph::gencase::generate;
use rsph::io::partdata::PartData;

/// Cases that must keep matching: a regression below this many exact matches fails.
/// Raise it as shapes are added (the goal is 80% of the generated cases).
const MIN_MATCHING: usize = 30;

enum Outcome {
    Match,
    Differs(String),
    Refused(String),
}

/// The silent-emptiness warnings of rsph gencase (a draw or fill that makes nothing, an mk
/// drawn over entirely) on a case the real GenCase generated: each is a false alarm.
fn false_alarms(stem: &str, g: &rsph::gencase::Generated) -> Vec<String> {
    g.warnings.iter().map(|w| format!("{stem}: {w}")).collect()
}

fn check(stem: &str, corpus: &Path, refdir: &Path, alarms: &mut Vec<String>) -> Outcome {
    let case = load_corpus_case(corpus, stem);
    let case = match case {
        Ok(c) => c,
        Err(e) => return Outcome::Refused(format!("read: {e}")),
    };
    let g = match generate(&case) {
        Ok(g) => g,
        Err(CaseError::Unsupported { feature, at }) => return Outcome::Refused(format!("unsupported: {feature} at {}", at.path)),
        Err(e) => return Outcome::Refused(format!("{e}")),
    };
    let Some(xml) = std::fs::read_dir(refdir).ok().and_then(|rd| {
        rd.filter_map(|e| e.ok().map(|e| e.path())).find(|p| p.extension().is_some_and(|x| x == "xml"))
    }) else {
        return Outcome::Differs("no GenCase xml".into());
    };
    alarms.extend(false_alarms(stem, &g));
    let want = match gencase_blocks(&xml) {
        Ok(b) => b,
        Err(e) => return Outcome::Differs(format!("cannot read GenCase xml: {e}")),
    };
    let got: Vec<(String, u16, u64)> = g.particles.blocks.iter().map(|b| (b.kind.xml_name().to_string(), b.mk, b.count)).collect();
    let mut why = Vec::new();
    if got != want {
        let fmt = |v: &[(String, u16, u64)]| v.iter().map(|(k, m, c)| format!("mk{m}:{k}:{c}")).collect::<Vec<_>>().join(",");
        why.push(format!("blocks rsph [{}] vs GenCase [{}]", fmt(&got), fmt(&want)));
    }
    let refcase = Case::load(&xml).ok().and_then(|c| c.constants);
    if let Some(rc) = refcase {
        let c = &g.constants;
        for (n, a, b) in [("h", c.h, rc.h), ("B", c.b, rc.b), ("massbound", c.massbound, rc.massbound), ("massfluid", c.massfluid, rc.massfluid)] {
            if !same6(a, b) {
                why.push(format!("{n} {a} vs {b}"));
            }
        }
    }
    let bi4 = xml.with_extension("bi4");
    if why.is_empty() && bi4.exists() {
        match PartData::read(&bi4) {
            Ok(p) => {
                let d1 = max_nearest_distance(&g.particles.pos, &p.pos, g.constants.dp);
                let d2 = max_nearest_distance(&p.pos, &g.particles.pos, g.constants.dp);
                let d = d1.max(d2);
                if d > 1e-9 * g.constants.dp.max(1.0) {
                    why.push(format!("positions differ: largest nearest-match distance {d:.3e} m (dp {})", g.constants.dp));
                }
            }
            Err(e) => why.push(format!("cannot read GenCase bi4: {e}")),
        }
    }
    if why.is_empty() {
        Outcome::Match
    } else {
        Outcome::Differs(why.join("; "))
    }
}

#[test]
fn gencase_matches_real_gencase_on_corpus() {
    let (Some(gc), Some(corpus)) = (shared_or_skip("refdata/gencase-corpus"), shared_or_skip("xml-corpus")) else { return };
    let summary = std::fs::read_to_string(gc.join("SUMMARY.tsv")).expect("SUMMARY.tsv");
    let (mut ok, mut differs, mut refused, mut alarms) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for line in summary.lines().skip(1) {
        let cols: Vec<&str> = line.split('\t').collect();
        if cols.len() < 2 || !cols[1].starts_with("ok") {
            continue;
        }
        let stem = cols[0].trim_end_matches("_Def.xml");
        let t = std::time::Instant::now();
        match check(stem, &corpus, &gc.join(stem), &mut alarms) {
            Outcome::Match => ok.push(stem.to_string()),
            Outcome::Differs(w) => differs.push(format!("{stem}: {w}")),
            Outcome::Refused(w) => refused.push(format!("{stem}: {w}")),
        }
        eprintln!("  {stem}: {:.2} s", t.elapsed().as_secs_f64());
    }
    let total = ok.len() + differs.len() + refused.len();
    println!("gencase corpus: {} of {total} cases match GenCase exactly ({:.0}%), {} differ, {} refused", ok.len(), 100.0 * ok.len() as f64 / total.max(1) as f64, differs.len(), refused.len());
    println!("matching: {}", ok.join(", "));
    for d in &differs {
        println!("DIFFERS  {d}");
    }
    for r in &refused {
        println!("REFUSED  {r}");
    }
    println!("silent-emptiness warnings on the {total} cases GenCase generated: {}", alarms.len());
    assert!(ok.len() >= MIN_MATCHING, "only {} cases match (floor {MIN_MATCHING})", ok.len());
    assert!(alarms.is_empty(), "warnings on cases the real GenCase generates particles for:\n{}", alarms.join("\n"));
}

/// The lattice size GenCase prints ("Domain points: A x B x C") for every corpus case it
/// started on, including those it did not finish.
#[test]
fn lattice_matches_gencase_domain_points() {
    let (Some(gc), Some(corpus)) = (shared_or_skip("refdata/gencase-corpus"), shared_or_skip("xml-corpus")) else { return };
    let (mut same, mut differ) = (0, Vec::new());
    for e in std::fs::read_dir(&gc).unwrap().flatten() {
        let stem = e.file_name().to_string_lossy().to_string();
        let Some(out) = std::fs::read_dir(e.path()).ok().and_then(|rd| rd.flatten().map(|x| x.path()).find(|p| p.extension().is_some_and(|x| x == "out"))) else { continue };
        let text = std::fs::read_to_string(&out).unwrap_or_default();
        let Some(line) = text.lines().find(|l| l.starts_with("Domain points:")) else { continue };
        let dims: Vec<usize> = line["Domain points:".len()..].split('=').next().unwrap_or("").split('x').filter_map(|s| s.trim().replace(',', "").parse().ok()).collect();
        let Ok(case) = Case::load(&corpus.join(format!("{stem}_Def.xml"))) else { continue };
        let Some(g) = case.geometry else { continue };
        let lat = rsph::gencase::lattice::Lattice::new(g.dp, g.pointref, g.pointmin, g.pointmax, g.data2d);
        if dims == lat.n {
            same += 1;
        } else {
            differ.push(format!("{stem}: rsph {:?} GenCase {dims:?}", lat.n));
        }
    }
    println!("lattice size: {same} cases as GenCase, {} differ {differ:?}", differ.len());
    assert!(same >= 30 && differ.is_empty(), "{differ:?}");
}
