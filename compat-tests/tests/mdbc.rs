//! mDBC walls (Boundary 2, SlipMode 1) on a 2D tank of still water, against the real
//! DualSPHysics v5.4 run of the same particles and normals (compat-tests/data/mdbc_still2d,
//! see PROVENANCE.md), and against hydrostatics: the wall pressure mDBC is there to fix.

use std::path::{Path, PathBuf};

use rsph::io::partdata::PartData;

fn data() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/mdbc_still2d")
}

/// 435 wall particles, then 1,770 fluid.
const NBOUND: u32 = 435;
/// The initial surface: the top fluid particle (z = 0.30) plus dp/2.
const SURFACE: f64 = 0.305;

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rsph-mdbc-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn part(dir: &Path, k: u32) -> PartData {
    PartData::read(dir.join(format!("Part_{k:04}.bi4"))).unwrap_or_else(|e| panic!("{}: Part {k}: {e:#}", dir.display()))
}

/// Mean pressure of the bottom wall's top layer (z = 0), away from the corners.
fn bottom_pressure(pd: &PartData) -> f64 {
    let h = &pd.header;
    let (p, n) = compat_tests::wall_pressure(pd, NBOUND, 0.0, 0.1, 0.5, [h.rhop0, h.b, h.gamma]);
    assert_eq!(n, 40, "bottom-layer particles x = 0.10 ... 0.49");
    p
}

/// DualSPHysics' wall pressure series (dsph54_wall_pressure.csv): (time, p).
fn dsph_wall_pressure() -> Vec<(f64, f64)> {
    let (_, rows) = compat_tests::channel::read_table(&data().join("dsph54_wall_pressure.csv")).expect("DualSPHysics wall pressure");
    rows.iter().map(|r| (r[0], r[1])).collect()
}

/// Mean of `f` over the Parts of the run folder `run` from `t0` on (a Part every 0.1 s).
fn mean_from(run: &Path, t0: f64, f: impl Fn(&PartData) -> f64) -> f64 {
    let dir = run.join("data");
    let v: Vec<f64> = compat_tests::part_numbers(run).into_iter().map(|k| part(&dir, k)).filter(|p| p.time >= t0 - 1e-9).map(|p| f(&p)).collect();
    assert!(!v.is_empty(), "no Part after {t0} s in {}", dir.display());
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn gencase_writes_the_mdbc_case_dualsphysics_ran() {
    // The case files DualSPHysics ran are rsph gencase's output of TankMdbc_Def.xml: the same
    // particles again, and a BoundNor array (zero: the normals come from <boundnormal_set>),
    // without which DualSPHysics v5.4 refuses an mDBC run.
    let out = scratch("gencase");
    let def = data().join("TankMdbc_Def.xml");
    assert_eq!(compat_tests::rsph_cli(&["gencase", def.to_str().unwrap(), out.join("TankMdbc").to_str().unwrap()]), 0);
    let (a, b) = (PartData::read(out.join("TankMdbc.bi4")).unwrap(), PartData::read(data().join("TankMdbc.bi4")).unwrap());
    assert_eq!((&a.idp, &a.pos, &a.rhop), (&b.idp, &b.pos, &b.rhop));
    let nor = a.bound_nor().unwrap().expect("BoundNor in the case .bi4");
    assert_eq!(nor, vec![[0.0f32; 3]; NBOUND as usize]);
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn mdbc_still_water_follows_dualsphysics() {
    let out = scratch("still");
    let case = data().join("TankMdbc");
    assert_eq!(compat_tests::rsph_cli(&["run", case.to_str().unwrap(), out.to_str().unwrap(), "-ompthreads:2"]), 0);
    let run_out = std::fs::read_to_string(out.join("Run.out")).unwrap();
    assert!(run_out.contains("Boundary=\"mDBC\""), "the case's Boundary=2 is mDBC");
    // The normals DualSPHysics writes at the start, for ParaView: the same files byte for byte.
    for f in ["CfgInit_Normals.vtk", "CfgInit_NormalsGhost.vtk"] {
        let (a, b) = (std::fs::read(out.join(f)).expect(f), std::fs::read(data().join("dsph54").join(f)).unwrap());
        assert!(a == b, "{f} differs from DualSPHysics' ({} bytes against {})", a.len(), b.len());
    }
    let (ours, theirs) = (compat_tests::run_steps(&out.join("Run.out")), compat_tests::run_steps(&data().join("dsph54/Run.out")));
    println!("steps to 2 s: rsph {ours}, DualSPHysics {theirs}");
    assert_eq!(ours, theirs, "the two runs take the same steps");
    // Same particles, same steps: positions stay together until the rounding differences of
    // their sums (another cell order) grow; both runs then follow the same glide of the lattice.
    let (od, dd) = (out.join("data"), data().join("dsph54/data"));
    // With DBC walls the two part the same way on this tank (6e-4 m at 1.8 s).
    for (k, tol) in [(5, 1e-5), (10, 1e-5), (15, 1e-4), (20, 3e-3)] {
        let d = compat_tests::max_distance_by_id(&od.join(format!("Part_{k:04}.bi4")), &dd.join(format!("Part_{k:04}.bi4")));
        println!("Part {k} (t = {:.1} s): largest distance rsph - DualSPHysics {d:.3e} m (bound {tol:e})", k as f64 * 0.1);
        assert!(d < tol, "Part {k}: a particle is {d} m from DualSPHysics'");
    }
    // The wall pressure, against DualSPHysics' at the same Parts and against rho0 g H.
    let ds = dsph_wall_pressure();
    let rgh = 1000.0 * 9.81 * SURFACE;
    for k in [5u32, 10, 15, 20] {
        let p = bottom_pressure(&part(&od, k));
        let q = ds.iter().find(|r| (r.0 - k as f64 * 0.1).abs() < 1e-3).expect("DualSPHysics Part time").1;
        println!("t = {:.1} s: bottom wall pressure rsph {p:.1} Pa, DualSPHysics {q:.1} Pa, rho0 g H {rgh:.1} Pa", k as f64 * 0.1);
        assert!((p - q).abs() < 1e-3 * rgh, "wall pressure {p} against DualSPHysics' {q}");
    }
    let _ = std::fs::remove_dir_all(&out);
}

/// 10 s of still water on mDBC and on DBC walls (about 5 minutes on 2 cores: run with
/// `cargo test --release -p compat-tests --test mdbc -- --ignored`).
#[test]
#[ignore]
fn mdbc_wall_pressure_is_hydrostatic() {
    let case = data().join("TankMdbc");
    let rgh = 1000.0 * 9.81 * SURFACE;
    // The column rings in its acoustic mode after the start; the second half is averaged.
    let ds = dsph_wall_pressure();
    let late: Vec<f64> = ds.iter().filter(|r| r.0 >= 5.0 - 1e-9).map(|r| r.1).collect();
    let p_ds = late.iter().sum::<f64>() / late.len() as f64;
    let mut got = Vec::new();
    for (tag, flag) in [("mdbc10", "-mdbc"), ("dbc10", "-dbc")] {
        let out = scratch(tag);
        assert_eq!(compat_tests::rsph_cli(&["run", case.to_str().unwrap(), out.to_str().unwrap(), flag, "-tmax:10", "-ompthreads:2"]), 0);
        got.push(mean_from(&out, 5.0, bottom_pressure));
        let _ = std::fs::remove_dir_all(&out);
    }
    let err = |p: f64| (p - rgh) / rgh * 100.0;
    println!("bottom wall pressure, mean over 5-10 s, against rho0 g H = {rgh:.1} Pa:");
    println!("  rsph mDBC         {:.1} Pa ({:+.2} %)", got[0], err(got[0]));
    println!("  DualSPHysics mDBC {p_ds:.1} Pa ({:+.2} %)", err(p_ds));
    println!("  rsph DBC          {:.1} Pa ({:+.2} %)", got[1], err(got[1]));
    assert!(err(got[0]).abs() < 1.0 || err(got[0]).abs() <= err(p_ds).abs() + 0.1, "rsph's mDBC wall is {:.2} % off hydrostatic", err(got[0]));
    assert!((got[0] - p_ds).abs() < 0.01 * rgh, "rsph's mDBC wall pressure {} against DualSPHysics' {p_ds}", got[0]);
}

/// Mean pressure of the paddle's wet face (ids 435..595 of the paddle cases): its layer
/// nearest the water, between z = 0.02 and 0.15 m.
fn paddle_pressure(pd: &PartData) -> f64 {
    let h = &pd.header;
    let ids = |i: &usize| (435..595).contains(&pd.idp[*i]);
    let xmin = (0..pd.npok()).filter(ids).map(|i| pd.pos[i][0]).fold(f64::MAX, f64::min);
    let p: Vec<f64> = (0..pd.npok())
        .filter(ids)
        .filter(|&i| pd.pos[i][0] < xmin + 0.005 && pd.pos[i][2] > 0.02 && pd.pos[i][2] < 0.15)
        .map(|i| h.b * ((pd.rhop[i] as f64 / h.rhop0).powf(h.gamma) - 1.0))
        .collect();
    assert_eq!(p.len(), 12, "paddle face particles");
    p.iter().sum::<f64>() / p.len() as f64
}

/// The slip modes of DualSPHysics v5.4 (and mDBC with Molteni's DDT) on a 2D dam break and
/// on a tank with an oscillating paddle (moving mDBC walls), against the real DualSPHysics
/// v5.4 on the same particles (compat-tests/data/mdbc_dam2d, PROVENANCE.md): the same steps to
/// Part 4 (0.2 s; the paddle's 0.4 s), every particle within 1e-5 m at Part 2 and 1e-3 m at
/// Part 4, and the bottom wall's mean pressure within 2 % of DualSPHysics'.
#[test]
fn mdbc_slip_modes_follow_dualsphysics() {
    let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/mdbc_dam2d");
    // Steps to Part k from a Run.out's PART table (TotalSteps of the row "0000k").
    let steps_at = |run_out: &Path, k: u32| -> u64 {
        let text = std::fs::read_to_string(run_out).unwrap_or_else(|e| panic!("{}: {e}", run_out.display()));
        let row = text.lines().find(|l| l.split_whitespace().next() == Some(&format!("{k:05}"))).unwrap_or_else(|| panic!("{}: no PART {k}", run_out.display()));
        row.split_whitespace().nth(2).unwrap().replace(',', "").parse().unwrap()
    };
    // (case, slip mode, time of Part 4, the bottom's wet stretch and its particle count)
    let dam = |name, slip| (name, slip, "0.2", 0.55, 50);
    let paddle = |name, slip| (name, slip, "0.4", 0.35, 31);
    for (name, slip, t4, x1, nwall) in [
        dam("DamMdbc_s1_d1_v1", "DBC vel=0"),
        dam("DamMdbc_s2_d2_v3", "No-slip"),
        dam("DamMdbc_s3_d1_v1", "Free-slip"),
        dam("DamMdbc_s3_d2_v3", "Free-slip"),
        dam("DamMdbcV_s2", "No-slip"),
        paddle("PadMdbc_s1", "DBC vel=0"),
        paddle("PadMdbc_s2", "No-slip"),
        paddle("PadMdbc_s3", "Free-slip"),
    ] {
        let out = scratch(name);
        let gc = out.join("gc").join(name);
        let def = data.join(format!("{name}_Def.xml"));
        assert_eq!(compat_tests::rsph_cli(&["gencase", def.to_str().unwrap(), gc.to_str().unwrap()]), 0);
        let run = out.join("run");
        assert_eq!(compat_tests::rsph_cli(&["run", gc.to_str().unwrap(), run.to_str().unwrap(), &format!("-tmax:{t4}"), "-ompthreads:2"]), 0);
        let run_out = std::fs::read_to_string(run.join("Run.out")).unwrap();
        assert!(run_out.contains(&format!("SlipMode=\"{slip}\"")), "{name}: Run.out names SlipMode {slip}");
        let theirs = data.join("dsph54").join(name);
        let (a, b) = (steps_at(&run.join("Run.out"), 4), steps_at(&theirs.join("Run.out"), 4));
        let d1 = compat_tests::max_distance_by_id(&run.join("data/Part_0002.bi4"), &theirs.join("Part_0002.bi4"));
        let d2 = compat_tests::max_distance_by_id(&run.join("data/Part_0004.bi4"), &theirs.join("Part_0004.bi4"));
        let (pa, pb) = (part(&run.join("data"), 4), PartData::read(theirs.join("Part_0004.bi4")).unwrap());
        let eos = |pd: &PartData| [pd.header.rhop0, pd.header.b, pd.header.gamma];
        let (wa, na) = compat_tests::wall_pressure(&pa, NBOUND, 0.0, 0.05, x1, eos(&pa));
        let (wb, nb) = compat_tests::wall_pressure(&pb, NBOUND, 0.0, 0.05, x1, eos(&pb));
        println!("{name} ({slip}): steps to Part 4 ({t4} s) rsph {a}, DualSPHysics {b}; largest distance {d1:.2e} m at Part 2, {d2:.2e} m at Part 4; bottom wall pressure at Part 4 {wa:.1} Pa against {wb:.1} Pa ({:+.3} %)", (wa - wb) / wb * 100.0);
        assert_eq!(a, b, "{name}: steps to {t4} s");
        assert!(d1 < 1e-5 && d2 < 1e-3, "{name}: particles {d1} m (Part 2) and {d2} m (Part 4) from DualSPHysics'");
        assert_eq!((na, nb), (nwall, nwall), "{name}: bottom-layer particles x = 0.05 ... {x1}");
        assert!(((wa - wb) / wb).abs() < 0.02, "{name}: wall pressure {wa} against {wb}");
        if name.starts_with("Pad") {
            // The moving paddle's wet face, where the slip modes' pressure cloning takes the
            // wall's acceleration.
            let (qa, qb) = (paddle_pressure(&pa), paddle_pressure(&pb));
            println!("  paddle face pressure at Part 4: rsph {qa:.1} Pa, DualSPHysics {qb:.1} Pa ({:+.3} %)", (qa - qb) / qb * 100.0);
            assert!(((qa - qb) / qb).abs() < 0.02, "{name}: paddle pressure {qa} against {qb}");
        }
        let _ = std::fs::remove_dir_all(&out);
    }
}

/// rsph's extension of mDBC to `<nnphases>` (DualSPHysics-NNewtonian has DBC walls only): an
/// HBP sediment layer (2000 kg/m³, 0.1 m) under 0.2 m of water at rest for 1 s on the tank's
/// walls, in every slip mode and with DBC. The walls take the phases' pressure at their ghost
/// nodes, so the bottom wall's pressure should be the two layers' weight,
/// ρ_s g h_s + ρ_w g h_w (here from the top wall layer at z = 0), which DBC overshoots. Each
/// mDBC mode within 5 % of it over 0.5-1 s and nearer than DBC; mass conserved (no exclusion).
#[test]
fn mdbc_two_phase_wall_pressure_is_hydrostatic() {
    let def = data().join("TankNN_Def.xml");
    let out = scratch("nn");
    let gc = out.join("gc/TankNN");
    assert_eq!(compat_tests::rsph_cli(&["gencase", def.to_str().unwrap(), gc.to_str().unwrap()]), 0);
    let want = 2000.0 * 9.81 * 0.105 + 1000.0 * 9.81 * 0.2;
    let mut err = Vec::new();
    for flag in ["-dbc", "-mdbc", "-mdbc_noslip", "-mdbc_freeslip"] {
        let run = out.join(flag.trim_start_matches('-'));
        assert_eq!(compat_tests::rsph_cli(&["run", gc.to_str().unwrap(), run.to_str().unwrap(), flag, "-ompthreads:2"]), 0, "{flag}");
        let p = mean_from(&run, 0.5, |pd| {
            let h = &pd.header;
            assert_eq!(pd.npok(), 2205, "{flag}: no particle excluded at {} s", pd.time);
            let (p, n) = compat_tests::wall_pressure(pd, NBOUND, 0.0, 0.1, 0.5, [h.rhop0, h.b, h.gamma]);
            assert_eq!(n, 40, "bottom-layer particles x = 0.10 ... 0.49");
            p
        });
        let e = (p - want) / want * 100.0;
        println!("{flag:15} bottom wall pressure over 0.5-1 s {p:.1} Pa against rho_s g h_s + rho_w g h_w = {want:.1} Pa ({e:+.2} %)");
        err.push(e);
    }
    for (k, e) in err.iter().enumerate().skip(1) {
        assert!(e.abs() < 5.0 && e.abs() < err[0].abs(), "mDBC mode {k}: wall pressure {e:+.2} % off (DBC {:+.2} %)", err[0]);
    }
    let _ = std::fs::remove_dir_all(&out);
}
