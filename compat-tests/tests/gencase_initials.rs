//! GenCase's `<casedef><initials>` — move, rotateaxis (which turns velocities given before it),
//! velocity (vector or direction + speed, with onlypos), densityuniform, densitygradient —
//! applied in the order given, against what the real GenCase v5.4.354 wrote for the same
//! `_Def.xml` files (compat-tests/data/gencase_initials, PROVENANCE.md). CaseDambreakVal2D at
//! dp 0.04 with two different orders of the operations.

use std::path::PathBuf;

use rsph::scene::load_input;

#[test]
fn initials_match_real_gencase() {
    let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/gencase_initials");
    for case in ["InitS", "Init2S"] {
        let ours = load_input(&data.join(format!("{case}_Def.xml"))).expect("rsph generates it");
        // The GenCase output (xml + bi4), read as a run input.
        let theirs = load_input(&data.join(format!("{case}.xml"))).expect("GenCase's output reads");
        let (a, b) = (&ours.particles, &theirs.particles);
        assert_eq!(a.len(), b.len(), "{case}: particle count");
        let (mut dpos, mut dvel, mut drho) = (0.0f64, 0.0f32, 0.0f32);
        let mut moved = 0;
        for i in 0..a.len() {
            assert_eq!(a.idp[i], b.idp[i]);
            for k in 0..3 {
                dpos = dpos.max((a.pos[i][k] - b.pos[i][k]).abs());
                dvel = dvel.max((a.vel[i][k] - b.vel[i][k]).abs());
            }
            drho = drho.max((a.rhop[i] - b.rhop[i]).abs());
            if b.vel[i] != [0.0; 3] {
                moved += 1;
            }
        }
        println!("{case}: {} particles ({moved} with a velocity); largest difference to GenCase: position {dpos:.2e} m, velocity {dvel:.2e} m/s, density {drho:.2e} kg/m3", a.len());
        assert!(moved > 100, "{case}: the velocities were not set");
        assert!(dpos < 1e-6 && dvel < 1e-6 && drho < 1e-3, "{case} differs from GenCase");
    }
}
