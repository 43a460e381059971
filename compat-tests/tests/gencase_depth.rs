//! GenCase's automatic depth (`<hswl auto="true">`, which sets the speed of sound and so B),
//! against the real GenCase v5.4 on probes of our own (compat-tests/data/gencase_probes/depth,
//! README there): fluid boxes side by side, stacked, split by void or boundary rows, with a
//! boundary row on top or below, and under a tilted gravity. GenCase prints the depth it used as "Maximum depth: D".

use std::path::PathBuf;

use rsph::case::Case;
use rsph::gencase::generate;

#[test]
fn automatic_depth_matches_gencase() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/gencase_probes/depth");
    let mut n = 0;
    for e in std::fs::read_dir(&dir).unwrap().flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        let Some(stem) = name.strip_suffix("_Def.xml") else { continue };
        let log = std::fs::read_to_string(dir.join(format!("{stem}.out"))).unwrap();
        let want: f64 = log.lines().find_map(|l| l.strip_prefix("Maximum depth: ")).and_then(|v| v.split_whitespace().next()).unwrap().parse().unwrap();
        let g = generate(&Case::load(&e.path()).unwrap()).unwrap();
        let got = g.constants.hswl.unwrap();
        println!("{stem}: rsph depth {got}, GenCase {want}");
        // GenCase prints 6 significant digits.
        assert!((got - want).abs() <= 5e-6 * want.abs(), "{stem}: rsph depth {got} m, GenCase {want} m");
        n += 1;
    }
    assert!(n >= 31, "{n} probes");
}
