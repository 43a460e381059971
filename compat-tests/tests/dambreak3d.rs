//! The 3D dam break with obstacle (DualSPHysics CaseDambreak, dp 0.02, 17,446 particles)
//! against the real DualSPHysics v5.4 CPU run in `refdata/dsph-runs/dambreak3d_dp002`:
//! steps per PART, the water front and the pressure and velocity probes (MeasureTool's CSVs
//! of that run, reproduced on rsph's run with `rsph measure` and the same options as the
//! DamBreak example script).
//!
//! The default test runs to t = 0.1 s (PARTs 0–2, about 500 steps); the full 0.5 s run
//! (PARTs 0–10, ~2,600 steps, a couple of minutes) is `#[ignore]`d:
//! `cargo test -p compat-tests --release --test dambreak3d -- --ignored --nocapture`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use compat_tests::shared_or_skip;
use rsph::io::partdata::PartData;
use rsph::post::{measure, TypeFilter};
use rsph::runner::{run, RunOptions};
use rsph::scene::{load_input, Overrides, Scene};

/// MeasureTool CSV: Part → values per point.
fn read_probe_csv(path: &Path) -> BTreeMap<u32, Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .skip(4)
        .filter_map(|l| {
            let f: Vec<&str> = l.trim_end_matches('\r').split(';').filter(|s| !s.is_empty()).collect();
            let part = f.first()?.parse().ok()?;
            Some((part, f[2..].iter().filter_map(|v| v.parse().ok()).collect()))
        })
        .collect()
}

/// PART → Steps column of a RunPARTs.csv (integers carry thousands separators).
fn steps_per_part(path: &Path) -> BTreeMap<u32, u64> {
    std::fs::read_to_string(path)
        .unwrap_or_default()
        .lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split(';').collect();
            Some((f.first()?.parse().ok()?, f.get(2)?.replace(',', "").parse().ok()?))
        })
        .collect()
}

fn front_x(p: &PartData, nbound: u32) -> f64 {
    p.idp.iter().zip(&p.pos).filter(|(id, _)| **id >= nbound).map(|(_, q)| q[0]).fold(f64::NEG_INFINITY, f64::max)
}

fn check(tmax: f64) {
    let Some(refdir) = shared_or_skip("refdata/dsph-runs/dambreak3d_dp002") else { return };
    let input = load_input(&refdir.join("Dam3D_dp002_Def.xml")).expect("case loads");
    let nbound = input.particles.nbound() as u32;
    let ov = Overrides { tmax: Some(tmax), ..Default::default() };
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &ov).expect("scene");
    let out = std::env::temp_dir().join(format!("rsph-dambreak3d-{}-{tmax}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let t0 = std::time::Instant::now();
    let s = run(scene, input.particles.clone(), RunOptions::new(out.clone())).expect("run");
    println!("rsph: {} steps to t={:.5} s in {:.1} s ({:.3} us per particle-step)", s.steps, s.time, t0.elapsed().as_secs_f64(), s.us_per_particle_step());

    // Steps per PART against DualSPHysics' RunPARTs.csv.
    let want_steps = steps_per_part(&refdir.join("run/RunPARTs.csv"));
    let got_steps = steps_per_part(&out.join("RunPARTs.csv"));
    let nparts = (tmax / 0.05).round() as u32;
    for part in 1..=nparts {
        let (g, w) = (got_steps.get(&part).copied().unwrap_or(0), want_steps.get(&part).copied().unwrap_or(0));
        println!("PART {part}: steps rsph {g} DualSPHysics {w}");
        assert!((g as f64 - w as f64).abs() <= 0.05 * w as f64, "PART {part}: {g} steps vs {w} (more than 5% apart: dt differs)");
    }

    // Front (max x of the fluid) where DualSPHysics' Part files are kept.
    for part in [5u32, 10] {
        if part > nparts {
            continue;
        }
        let theirs = PartData::read(refdir.join(format!("run/data/Part_{part:04}.bi4"))).unwrap();
        let ours = PartData::read(out.join(format!("data/Part_{part:04}.bi4"))).unwrap();
        let (a, b) = (front_x(&ours, nbound), front_x(&theirs, nbound));
        println!("PART {part} (t={:.3}): front rsph {a:.4} m, DualSPHysics {b:.4} m, diff {:.4} m", ours.time, (a - b).abs());
        assert!((a - b).abs() <= 0.04, "front differs by more than 2 dp");
    }

    // Probes, as the DamBreak example script measures them.
    // (The example script passes -kcusedummy:0 for the pressure probes only.)
    for (points, vars, file, what, tol, dummy) in [
        ("CaseDambreak_PointsPressure_Correct.txt", "press", "_PointsPressure_Correct_Press.csv", "pressure [Pa]", 150.0, false),
        ("CaseDambreak_PointsVelocity.txt", "vel.x", "_PointsVelocity_Vel.x.csv", "velocity x [m/s]", 0.02, true),
    ] {
        let mut opt = measure::Options::new(out.join("data"), refdir.join(points));
        opt.sel.onlytype = TypeFilter::parse("-all,+fluid", TypeFilter::ALL).unwrap();
        opt.vars = vec![vars.to_string()];
        opt.kcusedummy = dummy;
        let base = out.join(file.trim_end_matches(".csv").rsplit_once('_').map(|(b, _)| b.to_string()).unwrap_or_default());
        opt.savecsv = Some(PathBuf::from(base));
        measure::run(&opt).expect("rsph measure");
        let want = read_probe_csv(&refdir.join("post/measuretool").join(file));
        let got = read_probe_csv(&out.join(file));
        let (mut se, mut n, mut max) = (0.0, 0usize, 0.0f64);
        for part in 1..=nparts {
            let (Some(g), Some(w)) = (got.get(&part), want.get(&part)) else { continue };
            for (a, b) in g.iter().zip(w) {
                se += (a - b) * (a - b);
                n += 1;
                max = max.max((a - b).abs());
            }
        }
        let rms = (se / n.max(1) as f64).sqrt();
        println!("{what}: {n} probe values, RMS difference {rms:.4}, max {max:.4} (tolerance RMS {tol})");
        assert!(n > 0, "no probe rows compared for {file}");
        assert!(rms <= tol, "{what}: RMS {rms} above {tol}");
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn dambreak3d_first_parts_match_dualsphysics() {
    check(0.1);
}

#[test]
#[ignore]
fn dambreak3d_half_second_matches_dualsphysics() {
    check(0.5);
}
