//! Moving boundaries (`<motion>`) on xml-cases/CaseMotion2D: a piston (an mvrectace →
//! mvrect → mvrectace with the previous velocity → wait → mvrectsinu chain), a flap hinged at
//! the floor (mvrotsinu starting inside a step) and a stirrer spun up about its centre
//! (mvrotace → mvrot) in a 2D tank. Checked against the closed form of each motion and
//! against the real DualSPHysics v5.4 run of the same particles (compat-tests/data/motion2d,
//! see PROVENANCE.md).

use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use rsph::io::partdata::PartData;

fn data() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/motion2d")
}

/// Where the particle that starts at `p0` (of moving block `obj`) is at time `t`, from the
/// case's motion by hand. DualSPHysics rotates by θ about p1→p2 as a right-hand rotation by −θ
/// (JMatrix4::MatrixRot), so about +y: x' = x cos θ − z sin θ, z' = x sin θ + z cos θ.
fn expected(obj: u32, p0: [f64; 3], t: f64) -> [f64; 3] {
    let rot = |c: [f64; 2], deg: f64| {
        let (s, co) = deg.to_radians().sin_cos();
        let (x, z) = (p0[0] - c[0], p0[2] - c[1]);
        [c[0] + x * co - z * s, p0[1], c[1] + x * s + z * co]
    };
    match obj {
        10 => {
            let tau = t - 0.1;
            let dx = if tau < 0.0 {
                0.0
            } else if tau < 0.4 {
                0.25 * tau * tau
            } else if tau < 0.7 {
                0.04 + 0.2 * (tau - 0.4)
            } else if tau < 1.1 {
                let s = tau - 0.7;
                0.1 + 0.2 * s - 0.5 * s * s
            } else if tau < 1.3 {
                0.1
            } else {
                0.1 + 0.03 * (2.0 * PI * 1.5 * (tau - 1.3)).sin()
            };
            [p0[0] + dx, p0[1], p0[2]]
        }
        11 => rot([1.82, 0.0], if t < 0.253 { 0.0 } else { 8.0 * (2.0 * PI * 0.8 * (t - 0.253)).sin() }),
        12 => rot([0.9, 0.2], if t < 0.5 { 180.0 * t * t } else { 45.0 + 180.0 * (t - 0.5) }),
        _ => p0,
    }
}

/// Moving blocks of the case: (first id, count, mkbound).
const MOVING: [(u32, u32, u32); 3] = [(201, 90, 10), (291, 90, 11), (381, 25, 12)];

/// Each particle's position by Idp.
fn positions_by_id(pd: &PartData) -> HashMap<u32, [f64; 3]> {
    pd.idp.iter().zip(&pd.pos).map(|(&i, &p)| (i, p)).collect()
}

fn initial_positions() -> HashMap<u32, [f64; 3]> {
    positions_by_id(&PartData::read(data().join("CaseMotion2D.bi4")).expect("case particles"))
}

/// Largest distance of a Part's moving particles from the closed form at the Part's time.
fn motion_error(pd: &PartData, p0: &HashMap<u32, [f64; 3]>) -> f64 {
    let mut worst: f64 = 0.0;
    let mut seen = 0;
    for (k, &id) in pd.idp.iter().enumerate() {
        if let Some(&(_, _, obj)) = MOVING.iter().find(|b| id >= b.0 && id < b.0 + b.1) {
            let e = expected(obj, p0[&id], pd.time);
            let p = pd.pos[k];
            worst = worst.max(((p[0] - e[0]).powi(2) + (p[2] - e[2]).powi(2)).sqrt());
            seen += 1;
        }
    }
    assert_eq!(seen, 205, "every moving particle is in the Part");
    worst
}

/// Free-surface height at `x`: the highest fluid particle within dp of x, plus dp/2.
fn surface(pd: &PartData, x: f64) -> f64 {
    let dp = 0.02;
    pd.idp.iter().zip(&pd.pos).filter(|(&id, p)| id >= 406 && (p[0] - x).abs() < dp).map(|(_, p)| p[2]).fold(f64::MIN, f64::max) + 0.5 * dp
}

fn parts(dir: &Path) -> Vec<PartData> {
    let mut v = Vec::new();
    for k in 0..=40 {
        let f = dir.join(format!("Part_{k:04}.bi4"));
        if f.exists() {
            v.push(PartData::read(&f).expect("Part reads"));
        }
    }
    v
}

#[test]
fn dualsphysics_moves_the_walls_as_the_closed_form() {
    // The reference itself: DualSPHysics' moving particles against the hand-written motion,
    // which pins down its time origin, chain and rotation conventions.
    let p0 = initial_positions();
    let ds = parts(&data().join("dsph54/data"));
    assert_eq!(ds.len(), 9);
    let worst = ds.iter().map(|pd| motion_error(pd, &p0)).fold(0.0, f64::max);
    println!("DualSPHysics v5.4 moving particles vs closed form: max {worst:.3e} m over {} Parts", ds.len());
    // Part positions are single precision (2^-24 of ~2 m is 1.2e-7 m).
    assert!(worst < 1e-6, "DualSPHysics' walls are {worst} m from the closed form");
}

#[test]
fn moving_boundaries_match_the_closed_form_and_dualsphysics() {
    let out = std::env::temp_dir().join(format!("rsph-motion2d-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let case = data().join("CaseMotion2D");
    let code = compat_tests::rsph_cli(&["run", case.to_str().unwrap(), out.to_str().unwrap(), "-tout:0.05", "-ompthreads:2"]);
    assert_eq!(code, 0);
    let p0 = initial_positions();
    let ours = parts(&out.join("data"));
    assert_eq!(ours.len(), 41, "a Part every 0.05 s to 2 s");
    let worst = ours.iter().map(|pd| motion_error(pd, &p0)).fold(0.0, f64::max);
    println!("rsph moving particles vs closed form: max {worst:.3e} m over {} Parts (13,000+ steps)", ours.len());
    assert!(worst < 1e-6, "rsph's walls are {worst} m from the closed form");

    // The water they move, against DualSPHysics: surface height at five stations at the 8
    // Parts after the start (every 0.25 s).
    let ds = parts(&data().join("dsph54/data"));
    let xs = [0.3, 0.6, 1.0, 1.4, 1.7];
    let (mut sum2, mut n, mut worst_h) = (0.0, 0, 0.0f64);
    for d in ds.iter().skip(1) {
        let o = ours.iter().min_by(|a, b| (a.time - d.time).abs().total_cmp(&(b.time - d.time).abs())).unwrap();
        assert!((o.time - d.time).abs() < 1e-3, "Part times {} vs {}", o.time, d.time);
        let row: Vec<String> = xs
            .iter()
            .map(|&x| {
                let (a, b) = (surface(o, x), surface(d, x));
                sum2 += (a - b) * (a - b);
                n += 1;
                worst_h = worst_h.max((a - b).abs());
                format!("{:+.4}", a - b)
            })
            .collect();
        println!("t={:.2} s surface rsph - DualSPHysics at x={xs:?}: {}", d.time, row.join(" "));
    }
    let (no, nd) = (ours.last().unwrap().idp.len(), ds.last().unwrap().idp.len());
    println!("particles left at 2 s: rsph {no}, DualSPHysics {nd}");
    assert_eq!(no, nd, "excluded particles differ");
    let rms = (sum2 / n as f64).sqrt();
    println!("surface height: RMS {rms:.4} m, largest {worst_h:.4} m (dp 0.02)");
    assert!(rms < 0.005, "surface RMS {rms} m against DualSPHysics (bound dp/4)");
    assert!(worst_h < 0.02, "surface differs by {worst_h} m somewhere (bound dp)");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn restart_continues_the_motion() {
    // From the Part at 0.5 s the motion must carry on where it was (the stirrer mid spin-up
    // done, the piston in its first constant-speed leg), not start again.
    let tmp = std::env::temp_dir().join(format!("rsph-motion2d-restart-{}", std::process::id()));
    let (a, b) = (tmp.join("a"), tmp.join("b"));
    let _ = std::fs::remove_dir_all(&tmp);
    let case = data().join("CaseMotion2D");
    let case = case.to_str().unwrap();
    assert_eq!(compat_tests::rsph_cli(&["run", case, a.to_str().unwrap(), "-tmax:0.5", "-tout:0.25"]), 0);
    let adata = a.join("data");
    assert_eq!(compat_tests::rsph_cli(&["run", case, b.to_str().unwrap(), "-tmax:1", "-tout:0.25", "-partbegin:2", adata.to_str().unwrap()]), 0);
    let p0 = initial_positions();
    let after = parts(&b.join("data"));
    assert!(after.len() >= 3, "Parts 2..4 of the restart");
    let worst = after.iter().map(|pd| motion_error(pd, &p0)).fold(0.0, f64::max);
    println!("restarted at 0.5 s: moving particles vs closed form to {:.3} s: max {worst:.3e} m", after.last().unwrap().time);
    assert!(worst < 1e-6, "the restarted walls are {worst} m from the closed form");
    let _ = std::fs::remove_dir_all(&tmp);
}

/// The file-driven rotations: CaseMotion2D with the flap on `mvrotadvfile` (angles from
/// flap_angles.csv: 10° sin(2π·0.7 t) about y, XYZ, intrinsic="false", started at 0.05 s) and the
/// stirrer on `mvpathfile` (stirrer_path.csv: a path in x and z plus 60 t² degrees about y, its
/// centre moving with the path), against the real DualSPHysics v5.4 run of the same particles
/// (compat-tests/data/motion2d_files).
#[test]
fn file_driven_rotations_match_dualsphysics() {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/motion2d_files");
    let out = std::env::temp_dir().join(format!("rsph-motion2d-files-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let case = d.join("CaseMotionFiles2D");
    assert_eq!(compat_tests::rsph_cli(&["run", case.to_str().unwrap(), out.to_str().unwrap(), "-tmax:1", "-tout:0.1"]), 0);
    for k in [5, 10] {
        let ours = PartData::read(out.join(format!("data/Part_{k:04}.bi4"))).expect("our Part");
        let ds = PartData::read(d.join(format!("dsph54/data/Part_{k:04}.bi4"))).expect("DualSPHysics Part");
        let at = positions_by_id(&ds);
        let mut worst: f64 = 0.0;
        let mut n = 0;
        for (&id, p) in ours.idp.iter().zip(&ours.pos) {
            // The flap (291..380) and the stirrer (381..405).
            if (291..406).contains(&id) {
                let q = at[&id];
                worst = worst.max(((p[0] - q[0]).powi(2) + (p[2] - q[2]).powi(2)).sqrt());
                n += 1;
            }
        }
        println!("Part {k} (t = {:.6} / {:.6} s): {n} file-driven wall particles, max |dpos| vs DualSPHysics {worst:.3e} m", ours.time, ds.time);
        assert_eq!(n, 115);
        assert!((ours.time - ds.time).abs() < 1e-5, "Part times {} and {}", ours.time, ds.time);
        // Single-precision Parts and Part times a few µs apart: 2e-6 m.
        assert!(worst < 2e-6, "the file-driven walls are {worst} m from DualSPHysics' at Part {k}");
    }
    let _ = std::fs::remove_dir_all(&out);
}
