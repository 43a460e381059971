//! The corpus' 45_NNSloshingMotion_v52 (DualSPHysics' non-Newtonian sloshing example: five
//! HBP phases in a 2D tank rocked by mvrotsinu, FDA gradients, constitutive viscous term,
//! Symplectic) run from the real GenCase output in `../shared/refdata/gencase-corpus`, against
//! the real DualSPHysics v5.0-NNewtonian run of the same particles in
//! `compat-tests/data/nn_sloshing` (PROVENANCE.md): moving walls and multiphase rheology
//! together, particle by particle (Idp-matched, `rsph compare`).

use std::path::PathBuf;

fn check(tmax: f64, tols: &[(&str, f64)]) {
    let Some(gc) = compat_tests::shared_or_skip("refdata/gencase-corpus/45_NNSloshingMotion_v52") else { return };
    let case = gc.join("45_NNSloshingMotion_v52");
    let out = std::env::temp_dir().join(format!("rsph-nn-sloshing-{tmax}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let tm = format!("-tmax:{tmax}");
    assert_eq!(compat_tests::rsph_cli(&["run", case.to_str().unwrap(), out.to_str().unwrap(), &tm, "-tout:0.1", "-ompthreads:2"]), 0);
    let reference = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/nn_sloshing/dsph50nn");
    // Parts 5 (and 10) of both runs.
    compat_tests::assert_matches_reference(&out, &reference, tols, if tmax >= 1.0 { 2 } else { 1 });
    let _ = std::fs::remove_dir_all(&out);
}

/// To 0.5 s (21,659 steps in both solvers): dp = 0.005, so positions within dp/50.
#[test]
fn sloshing_hbp_phases_follow_dualsphysics_nnewtonian() {
    check(0.5, &[("pos", 1e-4), ("vel", 2e-3), ("rhop", 0.05), ("np", 0.0)]);
}

/// To 1 s (42,755 steps in both): the two runs drift apart slowly, as two summation orders
/// of one chaotic flow do; positions within dp/5.
#[test]
#[ignore = "about 2.5 minutes on 2 threads"]
fn sloshing_hbp_phases_follow_dualsphysics_nnewtonian_to_1s() {
    check(1.0, &[("pos", 1e-3), ("vel", 1e-2), ("rhop", 0.2), ("np", 0.0)]);
}
