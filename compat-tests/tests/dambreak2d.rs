//! Whole-run check of the solver against a real DualSPHysics v5.4 CPU run of
//! CaseDambreakVal2D (dp 0.01, `refdata/dsph-runs/dambreak2d_val_dp001`): the water front and
//! the column height at the left wall, per PART (every 0.01 s), against `post/front.csv`.
//! Definitions as in that folder's PROVENANCE.md: FrontX = max x of all fluid particles;
//! ColumnHeightZ = max z of the fluid particles with x < 0.05 m. Positions are the float32
//! `Pos` of the Part files, read back through `PartData::read`.
//!
//! Long (~1 s of simulated time, ~31,000 steps on 21,001 particles): `#[ignore]`d; run with
//! `cargo test -p compat-tests --release --test dambreak2d -- --ignored --nocapture`. The
//! default run continues DualSPHysics' own run from its Part at 0.25 s for 0.05 s instead.

use std::time::Instant;

use compat_tests::shared_or_skip;
use rsph::io::partdata::PartData;
use rsph::runner::{run, RunOptions};
use rsph::scene::{load_input, Overrides, Scene};

struct Row {
    part: u32,
    time: f64,
    front: f64,
    column: f64,
}

fn read_front_csv(path: &std::path::Path) -> Vec<Row> {
    let text = std::fs::read_to_string(path).expect("front.csv");
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split(';').collect();
            Some(Row { part: f.first()?.parse().ok()?, time: f.get(1)?.parse().ok()?, front: f.get(4)?.parse().ok()?, column: f.get(5)?.parse().ok()? })
        })
        .collect()
}

/// FrontX and ColumnHeightZ of a Part (the definitions above).
fn front_and_column(pd: &PartData, fluid_first: u32) -> (f64, f64) {
    let (mut front, mut column) = (f64::MIN, f64::MIN);
    for (q, &id) in pd.pos.iter().zip(&pd.idp) {
        if id >= fluid_first {
            front = front.max(q[0]);
            if q[0] < 0.05 {
                column = column.max(q[2]);
            }
        }
    }
    (front, column)
}

/// rsph continues the real DualSPHysics run from its own Part_0025 (t = 0.25 s, the front
/// running along the floor): `-partbegin:25` on DualSPHysics' data folder and the real
/// GenCase output. Started from the same state, the two solvers must stay together step for
/// step: the same PART times and front and column within dp/10 for the next 0.05 s.
#[test]
fn continues_the_dualsphysics_run_from_its_part() {
    let Some(refdir) = shared_or_skip("refdata/dsph-runs/dambreak2d_val_dp001") else { return };
    let want = read_front_csv(&refdir.join("post/front.csv"));
    let out = std::env::temp_dir().join(format!("rsph-dambreak2d-restart-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let arg = |p: &std::path::Path| p.to_str().expect("path").to_string();
    let (case, data, o) = (arg(&refdir.join("gencase/CaseDambreakVal2D")), arg(&refdir.join("run/data")), arg(&out));
    assert_eq!(compat_tests::rsph_cli(&["run", &case, &o, "-partbegin:25", &data, "-tmax:0.3", "-tout:0.01", "--quiet"]), 0);
    let fluid_first = load_input(&refdir.join("gencase/CaseDambreakVal2D")).expect("GenCase output").particles.nbound() as u32;
    let mut n = 0;
    for r in want.iter().filter(|r| (25..=30).contains(&r.part)) {
        let pd = PartData::read(out.join(format!("data/Part_{:04}.bi4", r.part))).expect("Part");
        let (front, column) = front_and_column(&pd, fluid_first);
        let (df, dc) = (front - r.front, column - r.column);
        println!("Part {:04}: t {:.6} / {:.6} s, front {front:.5} / {:.5} ({df:+.1e}), column {column:.5} / {:.5} ({dc:+.1e})", r.part, pd.time, r.time, r.front, r.column);
        assert!((pd.time - r.time).abs() < 1e-4, "Part {} at t = {} s, DualSPHysics {}", r.part, pd.time, r.time);
        assert!(df.abs() <= 1e-3 && dc.abs() <= 1e-3, "Part {}: front {df:+e} m, column {dc:+e} m from DualSPHysics", r.part);
        n += 1;
    }
    assert_eq!(n, 6, "Parts 25..30 compared");
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
#[ignore]
fn dambreak2d_front_and_column_match_dualsphysics() {
    let Some(refdir) = shared_or_skip("refdata/dsph-runs/dambreak2d_val_dp001") else { return };
    let want = read_front_csv(&refdir.join("post/front.csv"));
    let def = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
    let input = load_input(&def).expect("case loads");
    let ov = Overrides { tmax: Some(1.0), ..Default::default() };
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &ov).expect("scene");
    let out = std::env::temp_dir().join(format!("rsph-dambreak2d-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let mut opt = RunOptions::new(out.clone());
    opt.save.svres = true;
    let t0 = Instant::now();
    let s = run(scene, input.particles.clone(), opt.clone()).expect("run");
    let wall = t0.elapsed().as_secs_f64();
    println!("run: {} steps to t={:.6} s, {} excluded, wall {:.1} s, {:.3} us per particle-step", s.steps, s.time, s.out_total, wall, s.us_per_particle_step());
    let fluid_first = input.particles.nbound() as u32;
    let (mut se_front, mut n_front, mut se_col, mut n_col, mut max_front, mut max_col) = (0.0, 0, 0.0, 0, 0.0f64, 0.0f64);
    println!("part  time       front(rsph) front(DSPH)  diff     column(rsph) column(DSPH) diff");
    let mut ours: Vec<(f64, f64)> = Vec::new();
    for r in &want {
        let p = out.join(format!("data/Part_{:04}.bi4", r.part));
        if !p.exists() {
            continue;
        }
        let pd = PartData::read(&p).expect("Part file reads back");
        let (front, column) = front_and_column(&pd, fluid_first);
        ours.push((pd.time, front));
        assert!((pd.time - r.time).abs() < 2e-4, "Part {} at t={} vs DualSPHysics t={}", r.part, pd.time, r.time);
        let (df, dc) = (front - r.front, column - r.column);
        if r.part % 5 == 0 {
            println!("{:04}  {:.6}  {:.5}     {:.5}      {:+.4}  {:.5}      {:.5}      {:+.4}", r.part, pd.time, front, r.front, df, column, r.column, dc);
        }
        if r.time <= 0.65 + 1e-9 {
            se_front += df * df;
            n_front += 1;
            max_front = max_front.max(df.abs());
        }
        if r.time <= 1.0 + 1e-9 {
            se_col += dc * dc;
            n_col += 1;
            max_col = max_col.max(dc.abs());
        }
    }
    let rms_front = (se_front / n_front.max(1) as f64).sqrt();
    let rms_col = (se_col / n_col.max(1) as f64).sqrt();
    println!("front x, t <= 0.65 s: RMS difference {rms_front:.4} m, max {max_front:.4} m over {n_front} PARTs");
    println!("column height, t <= 1.0 s: RMS difference {rms_col:.4} m, max {max_col:.4} m over {n_col} PARTs");
    // Against the experiment (Koshizuka & Oka 1996, the dam tip while it runs along the
    // bottom): both fronts interpolated at the experiment's times.
    // (The file's citation line is Latin-1, hence the lossy read.)
    let exp_file = refdir.join("../../dualsphysics_main/EXP_X-DamTipPosition_Koshizuka_Oka1996.txt");
    let exp_text = String::from_utf8_lossy(&std::fs::read(&exp_file).expect("experiment file")).into_owned();
    let exp: Vec<(f64, f64)> = exp_text
        .lines()
        .filter_map(|l| {
            let mut f = l.split_whitespace();
            Some((f.next()?.parse().ok()?, f.next()?.parse().ok()?))
        })
        .collect();
    let interp = |v: &[(f64, f64)], t: f64| -> Option<f64> {
        let i = v.windows(2).position(|w| w[0].0 <= t && t <= w[1].0)?;
        let (a, b) = (v[i], v[i + 1]);
        Some(a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0))
    };
    let dsph: Vec<(f64, f64)> = want.iter().map(|r| (r.time, r.front)).collect();
    let (mut se_r, mut se_d, mut ne) = (0.0, 0.0, 0);
    for &(t, x) in exp.iter().filter(|(t, _)| *t <= 0.65) {
        if let (Some(a), Some(b)) = (interp(&ours, t), interp(&dsph, t)) {
            se_r += (a - x) * (a - x);
            se_d += (b - x) * (b - x);
            ne += 1;
        }
    }
    assert!(ne >= 5, "only {ne} experiment points compared");
    let (rr, rd) = ((se_r / ne as f64).sqrt(), (se_d / ne as f64).sqrt());
    println!("front vs experiment (Koshizuka & Oka 1996, {ne} points, t <= 0.65 s): rsph RMS {rr:.3} m, DualSPHysics RMS {rd:.3} m");
    assert!(rr <= rd + 0.03, "rsph is further from the experiment than DualSPHysics by more than 0.03 m");
    assert!(n_front >= 60 && n_col >= 95, "too few PARTs compared ({n_front}, {n_col})");
    assert!(rms_front <= 0.03, "front RMS {rms_front} m > 0.03 m");
    assert!(rms_col <= 0.03, "column height RMS {rms_col} m > 0.03 m");
    let _ = std::fs::remove_dir_all(&out);
}
