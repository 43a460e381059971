//! `<special><accinputs>` (an acceleration imposed on the fluid of some mks) against a real
//! DualSPHysics v5.4 run of the same particles (compat-tests/data/accinput, PROVENANCE.md):
//! DualSPHysics' 05_SloshingTank/CaseSloshingAcc at dp 0.01 with a second fluid mk, to 0.3 s.
//! mk 0 follows a CSV table without the global gravity (linear x and angular y acceleration
//! about a corner); mk 1 an inline table with gravity, from 0.05 to 0.2 s only.

use std::path::PathBuf;

use compat_tests::{assert_matches_reference, max_distance_by_id, rsph_cli, run_steps};

fn data() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/accinput")
}

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rsph-accinput-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}

#[test]
fn imposed_accelerations_match_dualsphysics() {
    let out = scratch("run");
    let case = data().join("AccTank2D");
    assert_eq!(rsph_cli(&["run", case.to_str().unwrap(), out.to_str().unwrap(), "-ompthreads:2"]), 0);
    let reference = data().join("dsph54");
    let (ours, theirs) = (run_steps(&out.join("Run.out")), run_steps(&reference.join("Run.out")));
    println!("steps: rsph {ours}, DualSPHysics {theirs}");
    assert_eq!(ours, theirs);
    assert_matches_reference(&out, &reference, &[("pos", 1e-4), ("vel", 1e-2), ("np", 0.0)], 1);

    // The same particles without the inputs end up centimetres away: the inputs are what is checked.
    let dir = scratch("none");
    let xml = std::fs::read_to_string(data().join("AccTank2D.xml")).unwrap();
    let (a, b) = (xml.find("<accinputs>").unwrap(), xml.find("</accinputs>").unwrap() + "</accinputs>".len());
    std::fs::write(dir.join("NoAcc.xml"), format!("{}{}", &xml[..a], &xml[b..])).unwrap();
    std::fs::copy(data().join("AccTank2D.bi4"), dir.join("NoAcc.bi4")).unwrap();
    let out2 = dir.join("out");
    assert_eq!(rsph_cli(&["run", dir.join("NoAcc").to_str().unwrap(), out2.to_str().unwrap(), "-ompthreads:2"]), 0);
    let worst = max_distance_by_id(&out2.join("data/Part_0006.bi4"), &reference.join("data/Part_0006.bi4"));
    println!("without <accinputs>: largest distance to DualSPHysics' particles at 0.3 s {worst:.3e} m");
    assert!(worst > 1e-2, "the inputs make no difference ({worst} m)");
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&dir);
}
