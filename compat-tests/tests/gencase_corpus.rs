//! rsph gencase against what the real GenCase v5.4 wrote for the XML corpus
//! (`../shared/refdata/gencase-corpus`): per-mk blocks, h, B, masses, and positions where
//! GenCase's `.bi4` is kept. Prints the tally and every case that differs, with why.

use std::path::Path;

use compat_tests::*;
use rsph::case::Case;
use rsph::io::partdata::PartData;

/// Cases that must keep matching: a regression below this many exact matches fails.
/// Raise it as shapes are added (the issue asks 30 of 35 or better). 30 since GenCase's automatic
/// depth rule (collect.rs Depth) gave one more case its B, 31 with free-drawn cylinders (44); before that 29, since
/// the mDBC normals are compared too: 30_ChronoFlexibleObstacle's particles match but its
/// normals come from its `hdp` surface, which has 6 shapes fewer than GenCase's (the known
/// shapeout mismatch, `src/gencase/shapes.rs`), so 463 of its 10,751 normals differ.
const MIN_MATCHING: usize = 31;

enum Outcome {
    Match,
    Differs(String),
    Refused(String),
}

/// The silent-emptiness warnings of rsph gencase (a draw or fill that makes nothing, an mk
/// drawn over entirely) on a case the real GenCase generated: each is a false alarm.
fn false_alarms(stem: &str, g: &rsph::gencase::Generated, gencase_out: &str) -> Vec<String> {
    // GenCase warns of boundary particles without a normal too.
    let gencase_warns_normals = gencase_out.contains("There are boundary particles without normal data");
    g.warnings.iter().filter(|w| !(gencase_warns_normals && w.msg.contains("have no normal"))).map(|w| format!("{stem}: {w}")).collect()
}

fn check(stem: &str, corpus: &Path, refdir: &Path, alarms: &mut Vec<String>) -> Outcome {
    let Some(xml) = std::fs::read_dir(refdir).ok().and_then(|rd| {
        rd.filter_map(|e| e.ok().map(|e| e.path())).find(|p| p.extension().is_some_and(|x| x == "xml"))
    }) else {
        return Outcome::Differs("no GenCase xml".into());
    };
    // Generated as GenCase's output (its name, in a scratch folder), as `rsph gencase DEF
    // OUT/NAME` does.
    let out = std::env::temp_dir().join(format!("rsph-gencase-corpus-{}", std::process::id())).join(xml.file_stem().unwrap_or_default());
    let g = match generate_or_refusal(load_corpus_case_as(corpus, stem, Some(&out))) {
        Ok(g) => g,
        Err(why) => return Outcome::Refused(why),
    };
    alarms.extend(false_alarms(stem, &g, &std::fs::read_to_string(xml.with_extension("out")).unwrap_or_default()));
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
                if let Some(w) = normals_differ(&g.particles, &p) {
                    why.push(w);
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

/// The mDBC normals (`BoundNor`) of GenCase's case .bi4 against rsph's, by id; None when
/// they agree within 1e-4 dp or GenCase wrote none.
fn normals_differ(ours: &rsph::particles::ParticleSet, theirs: &PartData) -> Option<String> {
    let nor = match theirs.bound_nor() {
        Ok(n) => n?,
        Err(e) => return Some(format!("GenCase's {e}")),
    };
    if ours.bound_nor.len() != nor.len() {
        return Some(format!("BoundNor: rsph {} normals, GenCase {}", ours.bound_nor.len(), nor.len()));
    }
    let tol = 1e-4 * theirs.header.dp;
    let (mut bad, mut worst, mut given) = (0, 0f64, 0);
    for (k, n) in nor.iter().enumerate() {
        let m = ours.bound_nor[theirs.idp[k] as usize];
        let d = (0..3).map(|c| (n[c] as f64 - m[c] as f64).powi(2)).sum::<f64>().sqrt();
        given += usize::from(n.iter().any(|&v| v != 0.0));
        worst = worst.max(d);
        bad += usize::from(d > tol);
    }
    println!("    BoundNor: {given} of {} normals given by GenCase; {bad} differ by more than {tol:.1e} m (largest {worst:.2e} m)", nor.len());
    (bad > 0).then(|| format!("BoundNor: {bad} of {} normals differ (largest {worst:.3e} m)", nor.len()))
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
