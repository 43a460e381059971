//! Whole-solver checks on small cases: a 2D still-water tank (hydrostatic pressure, no
//! spurious motion, no particle lost, files read back by independent readers) and bit
//! reproducibility whatever the thread count.

use std::path::PathBuf;

use rsph::io::partdata::{PartData, PartHead, PartInfo};
use rsph::runner::{run, RunOptions};
use rsph::scene::{load_input, Input, Overrides, Scene};
use rsph::solver::eos::Tait;
use rsph::solver::Solver;

fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rsph-solver-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}

/// CaseDambreakVal2D's parameters (Verlet, Wendland, artificial 0.02, DDT 2, DBC) in a
/// tank `width` × `depth` filled with water at rest, spacing `dp`.
fn tank_case(tag: &str, width: f64, depth: f64, dp: f64) -> Input {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml");
    let text = std::fs::read_to_string(&src).expect("dam-break case");
    let text = text
        .replace("<definition dp=\"0.01\"", &format!("<definition dp=\"{dp}\""))
        .replace("<size x=\"1\" y=\"2\" z=\"2\" />", &format!("<size x=\"{width}\" y=\"2\" z=\"{depth}\" />"))
        .replace("<size x=\"4\" y=\"2\" z=\"3\" />", &format!("<size x=\"{width}\" y=\"2\" z=\"{}\" />", depth + 0.2));
    let dir = scratch(&format!("case-{tag}"));
    let def = dir.join(format!("Tank{tag}_Def.xml"));
    std::fs::write(&def, text).expect("write case");
    load_input(&def).expect("tank case loads")
}

/// Mean pressure against ρ0·g·depth in depth bands; max speed; particle count.
/// `vmax_frac`: allowed max speed at the end as a fraction of sqrt(gH).
/// Returns the fluid speed statistics (time, largest, 99th percentile, RMS) of every Part.
fn check_still_water(tag: &str, width: f64, depth: f64, dp: f64, tmax: f64, vmax_frac: f64) -> Vec<[f64; 4]> {
    let input = tank_case(tag, width, depth, dp);
    let np0 = input.particles.len();
    let nfluid = input.particles.count(rsph::particles::BlockKind::Fluid);
    let ov = Overrides { tmax: Some(tmax), tout: Some(tmax / 100.0), ..Default::default() };
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &ov).expect("scene");
    let (rho0, g, b, gamma) = (scene.rho0, -scene.gravity[2], scene.b, scene.gamma);
    let out = scratch(&format!("run-{tag}"));
    let mut opt = RunOptions::new(out.clone());
    opt.save.vtk = true;
    opt.save.svres = true;
    let s = run(scene, input.particles.clone(), opt.clone()).expect("run");
    println!("{tag}: {np0} particles ({nfluid} fluid), {} steps to t={:.4} s in {:.1} s ({:.3} us/particle-step)", s.steps, s.time, s.wall, s.us_per_particle_step());
    assert_eq!(s.out_total, 0, "particles were excluded");
    let last = out.join(format!("data/Part_{:04}.bi4", s.parts - 1));
    let pd = PartData::read(&last).expect("our Part file reads back");
    assert_eq!(pd.npok(), np0, "particles lost");
    let nb = input.particles.nbound() as u32;
    // The surface: top fluid particle + dp/2 (GenCase's hydrostatic initial density uses it).
    let ztop0 = input.particles.pos.iter().zip(&input.particles.idp).filter(|(_, &id)| id >= nb).map(|(p, _)| p[2]).fold(f64::MIN, f64::max);
    let surface = ztop0 + 0.5 * dp;
    let tait = Tait::new(b, rho0, gamma);
    let h = input.constants.h;
    // DBC walls start at rho0, so the column first settles onto the bottom and then rings in
    // its acoustic mode (period 4H/cs0, a few hundredths of a second), as DualSPHysics does;
    // the pressure is therefore averaged over the Parts of the second half of the run (one
    // every tmax/100, many per period). Bands of 0.05 m from 3h below the surface (the kernel
    // is truncated there) to 2h above the bottom wall.
    let mut bands = Vec::new();
    let mut z1 = surface - 3.0 * h;
    while z1 - 0.05 > 2.0 * h {
        bands.push((z1 - 0.05, z1));
        z1 -= 0.05;
    }
    let (mut sum_p, mut sum_d, mut cnt) = (vec![0.0f64; bands.len()], vec![0.0f64; bands.len()], vec![0usize; bands.len()]);
    let mut nparts = 0;
    let mut stats = Vec::new();
    for k in 0..s.parts {
        let pk = PartData::read(out.join(format!("data/Part_{k:04}.bi4"))).expect("Part reads back");
        let (vmax, p99, rms) = compat_tests::speed_stats(&pk, nb);
        stats.push([pk.time, vmax, p99, rms]);
        if pk.time < 0.5 * tmax {
            continue;
        }
        nparts += 1;
        for (i, p) in pk.pos.iter().enumerate() {
            if pk.idp[i] < nb {
                continue;
            }
            if let Some(bi) = bands.iter().position(|&(z0, z1)| p[2] >= z0 && p[2] < z1) {
                sum_p[bi] += tait.press(pk.rhop[i]) as f64;
                sum_d[bi] += surface - p[2];
                cnt[bi] += 1;
            }
        }
    }
    let mut worst: f64 = 0.0;
    println!("  pressure averaged over {nparts} Parts from t = {:.3} s", 0.5 * tmax);
    println!("  band (depth m)      mean P (Pa)   rho g depth   rel. diff");
    for (bi, &(z0, z1)) in bands.iter().enumerate() {
        let p_mean = sum_p[bi] / cnt[bi] as f64;
        let want = rho0 * g * sum_d[bi] / cnt[bi] as f64;
        let rel = (p_mean - want) / want;
        println!("  {:.3}-{:.3}        {:10.2}    {:10.2}   {:+.4}", surface - z1, surface - z0, p_mean, want, rel);
        worst = worst.max(rel.abs());
    }
    // The last Part's largest fluid speed, from the statistics taken above.
    let vmax = stats.last().expect("Parts")[1];
    let vref = (g * depth).sqrt();
    println!("  worst band pressure error {:.4}; max speed {:.5} m/s = {:.4} % of sqrt(gH) = {:.4} m/s", worst, vmax, 100.0 * vmax / vref, vref);
    assert!(worst <= 0.02, "pressure off hydrostatic by {worst}");
    assert!(vmax < vmax_frac * vref, "max speed {vmax} m/s > {vmax_frac} sqrt(gH)");

    // The other files of the run folder read back.
    let head = PartHead::read(out.join("data/Part_Head.ibi4")).expect("Part_Head reads");
    assert_eq!(head.case_np as usize, np0);
    let info = PartInfo::read(out.join("data/PartInfo.ibi4")).expect("PartInfo reads");
    assert_eq!(info.parts.len(), s.parts as usize);
    let vtk = out.join(format!("vtks/PartVtk_{:04}.vtk", s.parts - 1));
    let v = vtkio::Vtk::import(&vtk).expect("vtkio reads our VTK");
    let vtkio::model::DataSet::PolyData { pieces, .. } = v.data else { panic!("not POLYDATA") };
    let Some(vtkio::model::Piece::Inline(p)) = pieces.into_iter().next() else { panic!("no piece") };
    let pts = p.points.into_vec::<f32>().expect("float points");
    assert_eq!(pts.len(), 3 * np0);
    let names: Vec<String> = p
        .data
        .point
        .iter()
        .flat_map(|a| match a {
            vtkio::model::Attribute::DataArray(d) => vec![d.name.clone()],
            vtkio::model::Attribute::Field { data_array, .. } => data_array.iter().map(|f| f.name.clone()).collect(),
        })
        .collect();
    println!("  VTK arrays: {names:?}");
    assert_eq!(names, ["Idp", "Vel", "Rhop", "Press", "Type"]);
    let csv = std::fs::read_to_string(out.join("RunPARTs.csv")).expect("RunPARTs.csv");
    assert_eq!(csv.lines().filter(|l| l.chars().next().is_some_and(|c| c.is_ascii_digit())).count(), s.parts as usize);
    let _ = std::fs::remove_dir_all(&out);
    stats
}

#[test]
fn still_water_tank_2d_short() {
    // At t = 1 s the DBC start-up ringing still moves the fastest particle at ~1.3 % of
    // sqrt(gH) (measured); the 0.5 % bound is checked by the 10 s run.
    check_still_water("short", 0.6, 0.3, 0.01, 1.0, 0.02);
}

#[test]
#[ignore]
fn still_water_tank_2d_10s() {
    check_still_water("long", 0.6, 0.3, 0.01, 10.0, 0.005);
}

/// The tank at 3x the resolution for 10 s. Pressure and particle count as above. The speed
/// bound of 0.5% of sqrt(gH) is not met at this resolution, by rsph nor by the real
/// DualSPHysics v5.4: from about 3 s the square lattice of the start rearranges in glide
/// events (rows slipping past each other, near the walls and at depth) that move single
/// particles at 0.5–1.4% of sqrt(gH). So the speeds are checked against the real DualSPHysics
/// v5.4 run of the same particles (`data/still_water_3x_dsph54.csv`, PROVENANCE.md there):
/// within 3% to 1 s, while the runs stay in step (measured 0.8% and 1.4%), then the same
/// statistics (largest speed and mean RMS after 5 s within a factor 1.5).
#[test]
#[ignore = "the 3x tank to 10 s (about 30 minutes on 2 threads)"]
fn still_water_tank_2d_3x_resolution() {
    // The 2% bound the 1 s version of this test held is kept for the end of the 10 s run.
    let ours = check_still_water("fine", 0.6, 0.3, 0.01 / 3.0, 10.0, 0.02);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/still_water_3x_dsph54.csv");
    let text = std::fs::read_to_string(&path).expect("DualSPHysics reference");
    let dsph: Vec<[f64; 4]> = text.lines().skip(1).map(|l| {
        let v: Vec<f64> = l.split(';').map(|x| x.parse().expect("number")).collect();
        [v[0], v[1], v[2], v[3]]
    }).collect();
    let vref = (9.81f64 * 0.3).sqrt();
    let (mut early, mut n) = ([0.0f64; 2], 0);
    let (mut late_ours, mut late_dsph) = ([0.0f64; 2], [0.0f64; 2]);
    for (o, d) in ours.iter().zip(&dsph) {
        assert!((o[0] - d[0]).abs() < 1e-3, "Part times differ: {} vs {}", o[0], d[0]);
        if o[0] > 0.05 && o[0] <= 1.0 {
            early = [early[0].max((o[1] - d[1]).abs() / d[1]), early[1].max((o[3] - d[3]).abs() / d[3])];
        }
        if o[0] >= 5.0 {
            late_ours = [late_ours[0].max(o[1]), late_ours[1] + o[3]];
            late_dsph = [late_dsph[0].max(d[1]), late_dsph[1] + d[3]];
            n += 1;
        }
    }
    let last = (ours.last().expect("Parts"), dsph.last().expect("Parts"));
    println!("to t = 1 s, largest relative difference to DualSPHysics: largest speed {:.2}%, speed RMS {:.2}%", 100.0 * early[0], 100.0 * early[1]);
    println!(
        "t >= 5 s ({n} Parts): largest speed rsph {:.4} m/s ({:.2}% of sqrt(gH)), DualSPHysics {:.4} m/s ({:.2}%); mean RMS rsph {:.5}, DualSPHysics {:.5} m/s",
        late_ours[0], 100.0 * late_ours[0] / vref, late_dsph[0], 100.0 * late_dsph[0] / vref, late_ours[1] / n as f64, late_dsph[1] / n as f64
    );
    println!("at t = {:.1} s: largest speed rsph {:.2}%, DualSPHysics {:.2}% of sqrt(gH) (bound 0.5%)", last.0[0], 100.0 * last.0[1] / vref, 100.0 * last.1[1] / vref);
    assert_eq!(ours.len(), dsph.len(), "Part count");
    assert!(early[0] < 0.03 && early[1] < 0.03, "speeds differ from DualSPHysics by {early:?} while in step");
    let ratio = |a: f64, b: f64| (a / b).max(b / a);
    assert!(ratio(late_ours[0], late_dsph[0]) < 1.5 && ratio(late_ours[1], late_dsph[1]) < 1.5, "late speed statistics differ from DualSPHysics");
}

/// Runs `steps` steps of a small dam break on `threads` threads; returns the state bits.
fn state_bits(threads: usize, steps: u32, symplectic: bool) -> Vec<u64> {
    let input = tank_case(&format!("det{threads}{symplectic}"), 0.6, 0.3, 0.01);
    let mut ov = Overrides { tmax: Some(1e9), ..Default::default() };
    if symplectic {
        ov.step = Some(rsph::scene::StepAlgorithm::Symplectic);
    }
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &ov).expect("scene");
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
    pool.install(|| {
        let mut s = Solver::new(scene, input.particles.clone()).expect("solver");
        for _ in 0..steps {
            s.step().expect("step");
        }
        let snap = s.snapshot(true);
        let mut bits: Vec<u64> = Vec::new();
        for i in 0..snap.idp.len() {
            bits.push(snap.idp[i] as u64);
            bits.extend(snap.pos.f64(i).iter().map(|v| v.to_bits()));
            bits.extend(snap.vel[i].iter().map(|v| v.to_bits() as u64));
            bits.push(snap.rho[i].to_bits() as u64);
        }
        bits.push(s.time.to_bits());
        bits
    })
}

#[test]
fn results_are_bit_identical_for_1_and_2_threads() {
    for symplectic in [false, true] {
        let a = state_bits(1, 60, symplectic);
        let b = state_bits(2, 60, symplectic);
        let c = state_bits(3, 60, symplectic);
        let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count() + a.iter().zip(&c).filter(|(x, y)| x != y).count();
        println!("symplectic={symplectic}: {} state words compared over 1/2/3 threads, {differ} differ", a.len());
        assert_eq!(a.len(), b.len());
        assert_eq!(differ, 0);
    }
}
