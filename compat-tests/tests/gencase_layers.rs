//! `drawextrude` layers against the real GenCase v5.4 on probes of our own
//! (compat-tests/data/gencase_probes, README there): an open V-shaped profile at dp 0.1 with
//! layers 0 to -2 dp (EX1, fractional ones included) and 0 to 2 dp (EX2). The layers are
//! joined at the bends as GenCase joins them (its corner points outside the tank's corners are
//! there); along the slanted sides, which lie off the lattice, a few points still differ, and
//! rsph says so with a warning.

use std::collections::BTreeSet;
use std::path::PathBuf;

use rsph::case::Case;
use rsph::gencase::generate;
use rsph::io::partdata::PartData;

fn key(p: [f64; 3]) -> (i64, i64, i64) {
    ((p[0] * 1e6).round() as i64, (p[1] * 1e6).round() as i64, (p[2] * 1e6).round() as i64)
}

#[test]
fn extrude_layers_follow_gencase() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/gencase_probes");
    // (probe, boundary particles GenCase draws, most of them rsph may miss or add)
    for (name, nbound, allowed) in [("EX1", 174usize, 1usize), ("EX2", 151, 6)] {
        let g = generate(&Case::load(&dir.join(format!("{name}_Def.xml"))).unwrap()).unwrap();
        let theirs = PartData::read(dir.join(format!("{name}.bi4"))).unwrap();
        let nb = g.particles.blocks.iter().filter(|b| b.kind.xml_name() != "fluid").map(|b| b.count).sum::<u64>() as usize;
        let ours: BTreeSet<_> = g.particles.pos[..nb].iter().map(|&p| key(p)).collect();
        let want: BTreeSet<_> = (0..theirs.npok()).filter(|&i| (theirs.idp[i] as usize) < nbound).map(|i| key(theirs.pos[i])).collect();
        assert_eq!(want.len(), nbound, "{name}: GenCase's boundary count");
        let differ = ours.symmetric_difference(&want).count();
        println!("{name}: rsph {} boundary points, GenCase {nbound}; {differ} differ; warnings: {:?}", ours.len(), g.warnings.iter().map(|w| &w.msg).collect::<Vec<_>>());
        assert!(differ <= allowed, "{name}: {differ} boundary points differ from GenCase's (at most {allowed})");
        for corner in [(-0.2, -0.2), (-0.1, -0.1), (3.2, -0.2)] {
            let k = key([corner.0, 0.0, corner.1]);
            assert_eq!(ours.contains(&k), want.contains(&k), "{name}: corner point {corner:?}");
        }
        assert!(g.warnings.iter().any(|w| w.msg.contains("drawextrude")), "{name}: the slanted layers are warned of");
    }
}
