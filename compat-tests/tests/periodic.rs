//! Periodic boundaries: a Newtonian plane Poiseuille flow (periodic in x, DBC walls in z)
//! against the analytic start-up solution, a periodic channel at rest, and particles that
//! leave through x = max coming back at x = min.

use std::path::PathBuf;

use rsph::particles::BlockKind;
use rsph::scene::{load_input, Overrides, Scene};
use rsph::solver::Solver;

fn case_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../xml-cases/CasePoiseuilleNewtonian2D/CasePoiseuilleNewtonian2D_Def.xml")
}

/// Runs the Poiseuille case (optionally with its gravity replaced) to `tmax`; returns the
/// solver and the initial (id, x, z) of the fluid.
fn run(gx: Option<f64>, tmax: f64) -> (Solver, Vec<(u32, f64, f64)>) {
    let mut path = case_path();
    if let Some(g) = gx {
        let text = std::fs::read_to_string(&path).expect("case");
        let text = text.replace("<gravity x=\"0.1\"", &format!("<gravity x=\"{g}\""));
        let dir = std::env::temp_dir().join(format!("rsph-periodic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("scratch");
        path = dir.join("CasePoiseuilleRest_Def.xml");
        std::fs::write(&path, text).expect("write case");
    }
    let input = load_input(&path).expect("case loads");
    let ov = Overrides { tmax: Some(tmax), ..Default::default() };
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &ov).expect("scene");
    let ps = &input.particles;
    let init: Vec<(u32, f64, f64)> = (0..ps.len()).filter(|&i| ps.kind_of(i) == BlockKind::Fluid).map(|i| (ps.idp[i], ps.pos[i][0], ps.pos[i][2])).collect();
    // In a pool, as the runner steps (see nn_poiseuille.rs).
    let pool = rayon::ThreadPoolBuilder::new().build().expect("thread pool");
    let s = pool.install(|| {
        let mut s = Solver::new(scene, ps.clone()).expect("solver");
        while s.time < tmax {
            s.step().expect("step");
        }
        s
    });
    (s, init)
}

/// The analytic profile u(z) at t = 1 s (column u_t1.0s).
fn analytic_t1() -> Option<Vec<(f64, f64)>> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/refdata/analytic/poiseuille_newtonian_g0.1_nu0.1_H1.csv");
    let text = std::fs::read_to_string(&p).ok()?;
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let head: Vec<&str> = lines.next()?.split(',').collect();
    let col = head.iter().position(|h| *h == "u_t1.0s")?;
    Some(
        lines
            .filter_map(|l| {
                let f: Vec<f64> = l.split(',').filter_map(|v| v.trim().parse().ok()).collect();
                (f.len() > col).then(|| (f[0], f[col]))
            })
            .collect(),
    )
}

fn interp(t: &[(f64, f64)], z: f64) -> f64 {
    for w in t.windows(2) {
        if z >= w[0].0 && z <= w[1].0 {
            return w[0].1 + (w[1].1 - w[0].1) * (z - w[0].0) / (w[1].0 - w[0].0);
        }
    }
    0.0
}

#[test]
fn poiseuille_newtonian_matches_analytic_at_1s() {
    let Some(an) = analytic_t1() else {
        println!("SKIP: ../shared/refdata/analytic/poiseuille_newtonian_g0.1_nu0.1_H1.csv not found");
        return;
    };
    let t0 = std::time::Instant::now();
    let (mut s, init) = run(None, 1.0);
    let snap = s.snapshot(true);
    let nfluid = s.fluid.len();
    println!("t = {:.4} s after {} steps ({:.1} s wall), {} fluid particles of {}", s.time, s.nstep, t0.elapsed().as_secs_f64(), nfluid, init.len());
    assert_eq!(nfluid, init.len(), "fluid particles lost");
    // Mean u_x per fluid layer (layers at z = 0.025 + k·0.05).
    let mut sum = [0.0f64; 20];
    let mut cnt = [0usize; 20];
    let fluid_ids: std::collections::HashSet<u32> = init.iter().map(|e| e.0).collect();
    for i in 0..snap.idp.len() {
        if !fluid_ids.contains(&snap.idp[i]) {
            continue;
        }
        let k = ((snap.pos.f64(i)[2] - 0.0) / 0.05).floor();
        if (0.0..20.0).contains(&k) {
            sum[k as usize] += snap.vel[i][0] as f64;
            cnt[k as usize] += 1;
        }
    }
    let (mut e2, mut a2) = (0.0, 0.0);
    let mut pts = Vec::new();
    println!("   z      u_sph      u_analytic");
    for k in 0..20 {
        let z = 0.025 + 0.05 * k as f64;
        let u = if cnt[k] > 0 { sum[k] / cnt[k] as f64 } else { f64::NAN };
        let ua = interp(&an, z);
        println!("{z:.3}  {u:.6}  {ua:.6}");
        e2 += (u - ua).powi(2);
        a2 += ua * ua;
        pts.push((z, u));
    }
    let l2 = (e2 / a2).sqrt();
    // Where the profile's zeros are: least-squares parabola u = c0 + c1 z + c2 z².
    let mut m = [[0.0f64; 4]; 3];
    for &(z, u) in &pts {
        let b = [1.0, z, z * z];
        for r in 0..3 {
            for c in 0..3 {
                m[r][c] += b[r] * b[c];
            }
            m[r][3] += b[r] * u;
        }
    }
    for i in 0..3 {
        for r in 0..3 {
            if r != i {
                let f = m[r][i] / m[i][i];
                for c in 0..4 {
                    m[r][c] -= f * m[i][c];
                }
            }
        }
    }
    let (c0, c1, c2) = (m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]);
    let disc = (c1 * c1 - 4.0 * c2 * c0).max(0.0).sqrt();
    let (z_lo, z_hi) = ((-c1 + disc) / (2.0 * c2), (-c1 - disc) / (2.0 * c2));
    let (z_lo, z_hi) = (z_lo.min(z_hi), z_lo.max(z_hi));
    println!("relative L2 error vs analytic at t=1 s: {l2:.4}");
    println!("fitted no-slip walls (zeros of the parabola through the layer means): z = {z_lo:.4} and {z_hi:.4} (analytic 0 and 1; DBC layers at -0.025/0.025 and 0.975/1.025)");
    // The same parabola fit through the analytic t=1 s profile at these z puts its zeros at
    // -0.008 and 1.008 (the profile is not yet a parabola): that is the method's own bias.
    // Measured: L2 0.105, zeros -0.043 / 1.043, i.e. DBC's no-slip wall sits ~0.035 (0.7 dp)
    // beyond the midpoint between the first fluid and boundary layers, about at the first
    // boundary layer (z = -0.025); the flow is faster than the analytic one by that much.
    assert!(l2 < 0.15, "L2 error {l2}");
    assert!(z_lo.abs() < 0.06 && (z_hi - 1.0).abs() < 0.06, "walls at {z_lo} {z_hi}");

    // A particle that started near x = max (mid-channel) has moved through the face and
    // reappears near x = min.
    let (dmin, dmax) = (s.scene.domain_min[0], s.scene.domain_max[0]);
    let mut crossed = 0;
    for &(id, x0, z0) in &init {
        if x0 > 0.9 && (z0 - 0.5).abs() < 0.2 {
            let i = snap.idp.iter().position(|&q| q == id).expect("id kept");
            let x = snap.pos.f64(i)[0];
            assert!(x >= dmin && x < dmax, "id {id} at x={x} outside [{dmin}, {dmax})");
            if x < x0 - 0.5 {
                crossed += 1;
            }
        }
    }
    println!("{crossed} mid-channel particles starting at x > 0.9 crossed x = {dmax:.3} and reappeared near x = {dmin:.3}");
    assert!(crossed > 0, "no particle crossed the periodic face");
}

#[test]
fn periodic_channel_at_rest_stays_at_rest() {
    let (mut s, init) = run(Some(0.0), 0.5);
    let snap = s.snapshot(true);
    let vmax = snap.vel.iter().map(|v| (v[0] * v[0] + v[2] * v[2]).sqrt()).fold(0.0f32, f32::max);
    println!("rest channel: t={:.3} s, {} steps, {} fluid of {}, max |v| = {vmax:.3e} m/s", s.time, s.nstep, s.fluid.len(), init.len());
    assert_eq!(s.fluid.len(), init.len());
    assert!(vmax < 1e-3, "spurious motion {vmax}");
}
