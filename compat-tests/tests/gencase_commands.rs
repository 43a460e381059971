//! GenCase commands whose rules were read from the real GenCase v5.4 on probes of our own
//! (compat-tests/data/gencase_probes/<probe>/, README.md there): rsph gencase gives each
//! probe's mk blocks and, block by block, its positions.

use std::path::{Path, PathBuf};

use compat_tests::gencase_blocks;
use rsph::case::Case;
use rsph::gencase::generate;
use rsph::io::partdata::PartData;

fn probe(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/gencase_probes").join(name)
}

/// Positions of each block (idp order: GenCase numbers the blocks one after another), sorted,
/// to a nanometre.
fn by_block(blocks: &[(String, u16, u64)], idp: &[u32], pos: &[[f64; 3]]) -> Vec<Vec<[i64; 3]>> {
    let mut start = 0u64;
    blocks.iter().map(|b| {
        let (lo, hi) = (start, start + b.2);
        start = hi;
        let mut v: Vec<[i64; 3]> = idp.iter().zip(pos).filter(|(&i, _)| (lo..hi).contains(&(i as u64))).map(|(_, p)| p.map(|c| (c * 1e9).round() as i64)).collect();
        v.sort();
        v
    }).collect()
}

/// rsph's particles for `dir/stem_Def.xml` against GenCase's `stem.xml` and `stem.bi4` there.
fn assert_probe(dir: &Path, stem: &str) {
    let case = Case::load_as(&dir.join(format!("{stem}_Def.xml")), None, Some(&std::env::temp_dir().join(format!("rsph-probe-{}", std::process::id())).join(stem))).expect("probe reads");
    let g = generate(&case).unwrap_or_else(|e| panic!("{stem}: {e}"));
    let got: Vec<(String, u16, u64)> = g.particles.blocks.iter().map(|b| (b.kind.xml_name().to_string(), b.mk, b.count)).collect();
    let want = gencase_blocks(&dir.join(format!("{stem}.xml"))).expect("GenCase xml");
    assert_eq!(got, want, "{stem}: mk blocks");
    let theirs = PartData::read(dir.join(format!("{stem}.bi4"))).expect("GenCase bi4");
    assert_eq!(by_block(&got, &g.particles.idp, &g.particles.pos), by_block(&want, &theirs.idp, &theirs.pos), "{stem}: positions per block");
    println!("{stem}: {} particles in {} blocks, as GenCase", g.particles.pos.len(), got.len());
}

#[test]
fn redrawnearbox_matches_gencase() {
    assert_probe(&probe("redrawnearbox"), "NB");
}

#[test]
fn setdpctes_sides_match_gencase() {
    let dir = probe("setdpctes");
    assert_probe(&dir, "DC");
    // The exported shapes: as many as GenCase's, and the same vertices to a micrometre (its
    // VTK stores floats; the order of shapes in the file is not compared).
    let case = Case::load_as(&dir.join("DC_Def.xml"), None, None).unwrap();
    let g = generate(&case).unwrap();
    let mesh = &g.shapes.iter().find(|f| f.name == "_Actual.vtk").expect("_Actual.vtk").mesh;
    let theirs = rsph::gencase::vtkmesh::read_vtk_polys(&dir.join("DC__Actual.vtk")).unwrap();
    assert_eq!(mesh.cells.len(), theirs.len(), "shapes");
    let ours: Vec<[f64; 3]> = mesh.points.iter().map(|p| p.to_array()).collect();
    let theirs: Vec<[f64; 3]> = theirs.iter().flatten().map(|p| p.to_array()).collect();
    let worst = compat_tests::max_nearest_distance(&ours, &theirs, 0.1).max(compat_tests::max_nearest_distance(&theirs, &ours, 0.1));
    println!("DC: {} shapes, {} points, largest vertex difference {worst:.2e} m", mesh.cells.len(), ours.len());
    assert!(worst < 1e-6, "vertices: {worst}");
}

#[test]
fn redraw_and_redrawbox_match_gencase() {
    assert_probe(&probe("redrawbox"), "RA");
    assert_probe(&probe("redrawbox"), "RB");
}
