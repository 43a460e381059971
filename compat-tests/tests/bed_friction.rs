//! rsph's Coulomb bed friction (`<phase><bedfriction>`, src/solver/bed_friction.rs) against
//! the rigid block on a slope: a slab on a 50° bed (data/bed_friction/BlockOnSlope_Def.xml,
//! the bed drawn level and gravity tilted, so bed and slab sit on the lattice) slides at
//! g (sin 50° − tan φ_b cos 50°). The slab's mean acceleration is fitted over 1–2 s, after the
//! first bounce of a slab released at rest density (DualSPHysics-NNewtonian starts every
//! phase at ρ0, so it falls onto its bed and rings for a few tenths of a second).

use std::path::PathBuf;

use rsph::io::partdata::PartData;

const G: f64 = 9.81;
const SLOPE_DEG: f64 = 50.0;

/// Runs the slab with friction angle `angle` (degrees) to 2 s and returns the least-squares
/// acceleration of its mean velocity along the bed over the Parts in 1–2 s.
fn slab_acceleration(angle: f64) -> f64 {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/bed_friction/BlockOnSlope_Def.xml");
    let out = std::env::temp_dir().join(format!("rsph-bedfriction-{angle}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(&out).unwrap();
    let case = out.join("BlockOnSlope_Def.xml");
    std::fs::write(&case, std::fs::read_to_string(&src).unwrap().replace("ANGLE", &angle.to_string())).unwrap();
    let run = out.join("run");
    assert_eq!(compat_tests::rsph_cli(&["run", case.to_str().unwrap(), run.to_str().unwrap(), "-tout:0.25", "-ompthreads:2", "--quiet"]), 0);
    let part0 = PartData::read(run.join("data/Part_0000.bi4")).unwrap();
    // The bed is z <= 0, the slab above it.
    let nbound = part0.pos.iter().filter(|p| p[2] <= 0.0).count() as u32;
    let mut pts = Vec::new();
    for k in compat_tests::part_numbers(&run) {
        let pd = PartData::read(run.join(format!("data/Part_{k:04}.bi4"))).unwrap();
        let vx: Vec<f64> = (0..pd.npok()).filter(|&i| pd.idp[i] >= nbound).map(|i| pd.vel[i][0] as f64).collect();
        let t = k as f64 * 0.25;
        if (1.0 - 1e-9..=2.0 + 1e-9).contains(&t) {
            pts.push((t, vx.iter().sum::<f64>() / vx.len() as f64));
        }
    }
    assert_eq!(pts.len(), 5, "Parts at 1, 1.25, ..., 2 s");
    let n = pts.len() as f64;
    let (mt, mv) = (pts.iter().map(|p| p.0).sum::<f64>() / n, pts.iter().map(|p| p.1).sum::<f64>() / n);
    let a = pts.iter().map(|p| (p.0 - mt) * (p.1 - mv)).sum::<f64>() / pts.iter().map(|p| (p.0 - mt).powi(2)).sum::<f64>();
    let _ = std::fs::remove_dir_all(&out);
    a
}

fn block(angle: f64) -> f64 {
    let (s, c) = (SLOPE_DEG.to_radians().sin(), SLOPE_DEG.to_radians().cos());
    G * (s - angle.to_radians().tan() * c)
}

/// φ_b = 0: a frictionless bed (the walls' viscous grip is gone too): g sin 50° = 7.515 m/s².
#[test]
fn a_frictionless_bed_lets_the_slab_fall_freely_along_it() {
    let a = slab_acceleration(0.0);
    println!("phi_b 0: slab acceleration {a:.4} m/s2, g sin 50 = {:.4} ({:+.2} %)", block(0.0), 100.0 * (a / block(0.0) - 1.0));
    assert!((a / block(0.0) - 1.0).abs() < 0.02, "{a} m/s2");
}

/// φ_b = 40°: 2.22 m/s² for a rigid block; the slab creeps a little on top of that (the
/// Papanastasiou-regularised plug is a very viscous fluid), so 15 % is allowed.
#[test]
fn a_40_degree_bed_brakes_the_slab_as_coulomb_brakes_a_block() {
    let a = slab_acceleration(40.0);
    println!("phi_b 40: slab acceleration {a:.4} m/s2, rigid block {:.4} ({:+.1} %)", block(40.0), 100.0 * (a / block(40.0) - 1.0));
    assert!((a / block(40.0) - 1.0).abs() < 0.15, "{a} m/s2");
}

/// φ_b = 55° > 50°: the block stays (it would decelerate at 1.49 m/s² if moving); the slab's
/// mean velocity must not grow (its top creeps at a steady speed).
#[test]
fn a_bed_steeper_than_the_friction_holds_the_slab() {
    let a = slab_acceleration(55.0);
    println!("phi_b 55: slab acceleration {a:.4} m/s2 (a rigid block at rest: 0; free: {:.3})", block(0.0));
    assert!(a < 0.3, "{a} m/s2");
}

/// A friction angle outside [0, 90) is refused, naming the file, the line and the element.
#[test]
fn a_bad_friction_angle_names_file_line_and_element() {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/bed_friction/BlockOnSlope_Def.xml");
    let out = std::env::temp_dir().join(format!("rsph-bedfriction-bad-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    std::fs::create_dir_all(&out).unwrap();
    let case = out.join("Bad_Def.xml");
    let text = std::fs::read_to_string(&src).unwrap();
    let line = text.lines().position(|l| l.contains("<bedfriction angle")).unwrap() + 1;
    std::fs::write(&case, text.replace("ANGLE", "95")).unwrap();
    let (code, msg) = compat_tests::rsph_exit(&["run", case.to_str().unwrap(), out.join("run").to_str().unwrap(), "--quiet"]);
    println!("exit {code}: {msg}");
    assert_ne!(code, 0);
    assert!(msg.contains(&format!("Bad_Def.xml:{line}:")) && msg.contains("bedfriction") && msg.contains("[0, 90)"), "{msg}");
    let _ = std::fs::remove_dir_all(&out);
}
