//! `<special><initialize><fluidvelocity>` (the solver's initial fluid velocity: a parabolic
//! profile along (1,0,1) inside an onlypos box) against a real DualSPHysics v5.4 run of the same
//! particles (compat-tests/data/initialize, PROVENANCE.md): CaseDambreakVal2D at dp 0.02 to 0.05 s.

use std::path::PathBuf;

use compat_tests::{assert_matches_reference, rsph_cli};
use rsph::io::partdata::PartData;

#[test]
fn initial_fluid_velocity_matches_dualsphysics() {
    let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/initialize");
    let out = std::env::temp_dir().join(format!("rsph-initialize-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    assert_eq!(rsph_cli(&["run", data.join("Ini2D_Def.xml").to_str().unwrap(), out.to_str().unwrap(), "-ompthreads:2"]), 0);
    let p0 = PartData::read(out.join("data/Part_0000.bi4")).unwrap();
    let moving = p0.vel.iter().filter(|v| v[0] != 0.0).count();
    println!("Part 0: {moving} particles start moving (DualSPHysics' Run.out: 1150 selected)");
    assert!(moving > 1000);
    // Part 0 holds the initial velocities; Part 5 (t = 0.05 s) what became of them.
    assert_matches_reference(&out, &data.join("dsph54"), &[("pos", 1e-5), ("vel", 1e-4), ("np", 0.0)], 2);
    let _ = std::fs::remove_dir_all(&out);
}
