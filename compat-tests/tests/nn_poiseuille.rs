//! The non-Newtonian multiphase solver on plane Poiseuille channels (g = 0.1 m/s² along x,
//! periodic in x, DBC walls, dp = 0.025), all built from DualSPHysics' own
//! `CasePoiseuilleNN_Def.xml` (05_Poiseuille of the 5.0-NNewtonian examples):
//!
//! - the two-layer Newtonian + Bingham case as shipped, against the real DualSPHysics
//!   v5.0-NNewtonian run in `refdata/dsph-runs/nn_poiseuille` (every saved time) and, at steady
//!   state, against the analytic two-layer profile;
//! - the same channel with both phases Newtonian, against the analytic start-up flow;
//! - single-phase Bingham channels (τ_y/ρ = 0.02, 0.04, m = 100) with the SPH velocity gradient,
//!   DualSPHysics' law and the published law, against the analytic Bingham profile;
//! - the channel DualSPHysics users report as 12% off (τ_y/ρ = 0.03, m = 100, no shifting).
//!
//! Where the wall is: DBC's no-slip term mirrors a fluid particle's velocity at each boundary
//! neighbour (v_ab = 2v_a), so u = 0 halfway between the first fluid row (z = dp) and the
//! first boundary row (z = 0), i.e. about z = dp/2 and 1 − dp/2, not at the boundary particles.
//! The Newtonian test fits the wall position to the start-up solution and finds 0.40–0.46 dp
//! ([`WALL_DP`]); every analytic profile here uses that measured wall.

use compat_tests::channel::{binned_profile, newtonian_transient, read_table, rel_l2, steady_layers, Layer};
use compat_tests::shared_or_skip;
use rsph::particles::BlockKind;
use rsph::scene::{load_input, HbpLaw, Overrides, Scene, ShiftMode};
use rsph::solver::Solver;

const DP: f64 = 0.025;
const G: f64 = 0.1;
const NU: f64 = 0.1;
/// Effective no-slip wall, in dp from the first boundary row into the fluid, as measured by
/// [`newtonian_channel_start_up`] (which checks that its fit stays within 0.05 dp of it).
const WALL_DP: f64 = 0.40;

fn walls(dp: f64) -> (f64, f64) {
    (WALL_DP * dp, 1.0 - WALL_DP * dp)
}

/// The case text at another particle spacing (the channel's walls and domain are given in
/// metres, so only the spacing changes).
fn at_dp(text: &str, dp: f64) -> String {
    text.replace(&format!("<definition dp=\"{DP}\""), &format!("<definition dp=\"{dp}\""))
}

/// The shipped case text (CRLF normalised), or None (skip) without ../shared.
fn case_text() -> Option<String> {
    let dir = shared_or_skip("refdata/dsph-runs/nn_poiseuille")?;
    Some(std::fs::read_to_string(dir.join("CasePoiseuilleNN_Def.xml")).expect("case").replace("\r\n", "\n"))
}

/// A channel with both phases given (τ_y/ρ, HBP_m) and VelocityGradientType `grad`.
fn variant(text: &str, tau_y: f64, m: f64, grad: u32) -> String {
    text.replace("<tau_yield value=\"0.000\"", &format!("<tau_yield value=\"{tau_y}\""))
        .replace("<tau_yield value=\"0.04\"", &format!("<tau_yield value=\"{tau_y}\""))
        .replace("<HBP_m value=\"1\"", &format!("<HBP_m value=\"{m}\""))
        .replace("<HBP_m value=\"10\"", &format!("<HBP_m value=\"{m}\""))
        .replace("key=\"VelocityGradientType\" value=\"1\"", &format!("key=\"VelocityGradientType\" value=\"{grad}\""))
}

struct Run {
    /// (time, profile of all fluid, profile per fluid mk)
    snaps: Vec<(f64, Vec<(f64, f64)>, Vec<(u16, Vec<(f64, f64)>)>)>,
    steps: u64,
    wall: f64,
}

/// Runs a case text to each of `times` (stopping at the first step at or past each).
fn run(name: &str, text: &str, ov: Overrides, times: &[f64]) -> Run {
    let dir = std::env::temp_dir().join(format!("rsph-nnp-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    let path = dir.join(format!("{name}_Def.xml"));
    std::fs::write(&path, text).expect("write case");
    let input = load_input(&path).expect("case loads");
    let ov = Overrides { tmax: times.last().copied(), ..ov };
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &ov).expect("scene");
    assert!(scene.multiphase.is_some(), "the channel runs the multiphase solver");
    let blocks: Vec<(u16, std::ops::Range<u32>)> =
        input.particles.blocks.iter().filter(|b| b.kind == BlockKind::Fluid).map(|b| (b.mk, b.begin as u32..(b.begin + b.count) as u32)).collect();
    let all = blocks.iter().map(|b| b.1.start).min().expect("fluid")..blocks.iter().map(|b| b.1.end).max().expect("fluid");
    let t0 = std::time::Instant::now();
    // Stepping inside a pool, as the runner does: called from outside one, every parallel loop
    // of a step would hand its work to another thread and wait (two context switches each).
    let pool = rayon::ThreadPoolBuilder::new().build().expect("thread pool");
    pool.install(|| {
        let mut s = Solver::new(scene, input.particles.clone()).expect("solver");
        let nf = s.fluid.len();
        let dp = input.constants.dp;
        let mut snaps = Vec::new();
        for &t in times {
            while s.time < t - 1e-9 {
                s.step().expect("step");
            }
            let per = blocks.iter().map(|(mk, r)| (*mk, binned_profile(&s, dp, r.clone()))).collect();
            snaps.push((s.time, binned_profile(&s, dp, all.clone()), per));
        }
        assert_eq!(s.fluid.len(), nf, "fluid particles lost");
        println!("{name}: {} steps to t = {:.4} s in {:.1} s wall ({})", s.nstep, s.time, t0.elapsed().as_secs_f64(), s.instance_name());
        Run { snaps, steps: s.nstep, wall: t0.elapsed().as_secs_f64() }
    })
}

/// DualSPHysics' profile rows (mk, z, u) at the saved time nearest `t`.
fn dsph_profile(t: f64) -> Option<(f64, Vec<(u16, f64, f64)>)> {
    let dir = shared_or_skip("refdata/dsph-runs/nn_poiseuille")?;
    let text = std::fs::read_to_string(dir.join("post/velocity_profile.csv")).expect("profile csv");
    let rows: Vec<(f64, u16, f64, f64)> = text
        .lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<&str> = l.split(';').collect();
            Some((v[0].parse().ok()?, v[1].parse().ok()?, v[2].parse().ok()?, v[3].parse().ok()?))
        })
        .collect();
    let tt = rows.iter().map(|r| r.0).min_by(|a, b| (a - t).abs().total_cmp(&(b - t).abs()))?;
    Some((tt, rows.iter().filter(|r| r.0 == tt).map(|r| (r.1, r.2, r.3)).collect()))
}

/// Largest |u_rsph − u_dsph| over the bins of both layers, and DualSPHysics' peak velocity.
fn compare_with_dsph(run: &Run) -> Vec<(f64, f64, f64)> {
    let mut out = Vec::new();
    for (t, _, per) in &run.snaps {
        let (tt, rows) = dsph_profile(*t).expect("reference");
        assert!((tt - t).abs() < 1e-3, "no DualSPHysics profile at t={t} (nearest {tt})");
        let peak = rows.iter().map(|r| r.2.abs()).fold(0.0, f64::max);
        let mut worst = 0.0f64;
        let mut n = 0;
        for (mk, z, u) in &rows {
            let prof = &per.iter().find(|p| p.0 == *mk).expect("mk").1;
            let ours = prof.iter().find(|p| (p.0 - z).abs() < 1e-6).map(|p| p.1).expect("bin");
            worst = worst.max((ours - u).abs());
            n += 1;
        }
        assert!(n >= 39, "only {n} bins compared at t={t}");
        println!("  t = {t:.6} s (DualSPHysics {tt:.6}): max |du| = {worst:.3e} m/s = {:.4}% of the peak {peak:.5} m/s over {n} bins", 100.0 * worst / peak);
        out.push((*t, worst, peak));
    }
    out
}

#[test]
fn two_layer_case_matches_dualsphysics_at_1s() {
    let Some(text) = case_text() else { return };
    let r = run("twolayer1", &text, Overrides::default(), &[1.000223]);
    for (t, worst, peak) in compare_with_dsph(&r) {
        assert!(worst < 0.05 * peak, "t={t}: {worst} vs peak {peak}");
    }
}

#[test]
#[ignore = "runs the two-layer case to 5 s (about 2 minutes)"]
fn two_layer_case_matches_dualsphysics_to_5s() {
    let Some(text) = case_text() else { return };
    let times = [1.000223, 2.0, 3.0, 4.0, 5.0];
    let r = run("twolayer5", &text, Overrides::default(), &times);
    for (t, worst, peak) in compare_with_dsph(&r) {
        assert!(worst < 0.05 * peak, "t={t}: {worst} vs peak {peak}");
    }
}

/// The steady two-layer profile against the analytic ideal Bingham two-layer profile: the
/// shared table (walls at 0 and 1) is reproduced by [`steady_layers`] first; then the run's
/// steady state (checked: no change over the last 4 s) is compared with it for the DBC wall and
/// the table's walls, for the record. It is no tolerance check: the case's upper layer uses
/// HBP_m = 10 with the FDA gradient (|D| = |II_D|), whose steady law is not ideal Bingham
/// (measured: 30% of the peak at the plug, L2 0.17 against the table).
#[test]
#[ignore = "runs the two-layer case to steady state, 20 s (about 8 minutes)"]
fn two_layer_steady_state_matches_analytic() {
    let Some(text) = case_text() else { return };
    let Some(dir) = shared_or_skip("refdata/analytic") else { return };
    let (_, rows) = read_table(&dir.join("poiseuille_twolayer_newtonian_bingham_g0.1.csv")).expect("table");
    let layers = |zi: f64| [Layer::bingham(zi, NU, 0.0), Layer::bingham(2.0, NU, 0.04)];
    let zs: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let mine = steady_layers(&layers(0.5), G, 0.0, 1.0, &zs);
    let dev = rows.iter().zip(&mine).map(|(r, m)| (r[1] - m).abs()).fold(0.0, f64::max);
    println!("analytic two-layer (walls 0, 1): max |table - steady_layers| = {dev:.2e} m/s");
    assert!(dev < 2e-4, "{dev}");

    let r = run("twolayer20", &text, Overrides::default(), &[16.0, 20.0]);
    let (t, prof, _) = &r.snaps[1];
    let (_, prev, _) = &r.snaps[0];
    let drift = prof.iter().zip(prev).map(|(a, b)| (a.1 - b.1).abs()).fold(0.0, f64::max);
    // The layers meet halfway between the last lower and the first upper row (z = 0.5 ± dp/2).
    let (zw0, zw1) = walls(DP);
    let z: Vec<f64> = prof.iter().map(|p| p.0).collect();
    let u: Vec<f64> = prof.iter().map(|p| p.1).collect();
    let an = steady_layers(&layers(0.5 - DP / 2.0), G, zw0, zw1, &z);
    let table = steady_layers(&layers(0.5), G, 0.0, 1.0, &z);
    let peak = an.iter().copied().fold(0.0, f64::max);
    let worst = u.iter().zip(&an).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    println!(
        "t = {t:.2} s (change over the last 4 s {drift:.2e} m/s): max |u - analytic| = {worst:.3e} m/s = {:.2}% of the peak {peak:.4} (walls at {zw0:.4}/{zw1:.4}); L2 {:.4}; against the table's walls at 0/1: L2 {:.4}",
        100.0 * worst / peak,
        rel_l2(&u, &an),
        rel_l2(&u, &table)
    );
    assert!(drift < 1e-4, "not steady at {t} s: the profile still changes by {drift} m/s");
    assert!(worst.is_finite() && worst < peak);
}

/// Both phases Newtonian (ν = 0.1): the start-up flow at 1 s and 5 s against the series
/// solution; the wall position is fitted at 5 s and must agree with [`WALL_DP`].
#[test]
#[ignore = "runs the Newtonian channel to 5 s (about 2 minutes)"]
fn newtonian_channel_start_up() {
    let Some(text) = case_text() else { return };
    let r = run("newtonian", &variant(&text, 0.0, 1.0, 1), Overrides::default(), &[1.000223, 5.0]);
    let l2_at = |i: usize, zw0: f64, zw1: f64| {
        let (t, prof, _) = &r.snaps[i];
        let u: Vec<f64> = prof.iter().map(|p| p.1).collect();
        let a: Vec<f64> = prof.iter().map(|p| newtonian_transient(p.0, *t, G, NU, zw0, zw1)).collect();
        rel_l2(&u, &a)
    };
    // Fit: the symmetric wall offset (in dp) that minimises the L2 error at 5 s.
    let fit = (0..=1000).map(|k| -0.5 + k as f64 * 0.0015).min_by(|&a, &b| l2_at(1, a * DP, 1.0 - a * DP).total_cmp(&l2_at(1, b * DP, 1.0 - b * DP))).expect("fit");
    let (zw0, zw1) = walls(DP);
    for i in 0..2 {
        println!(
            "t = {:.3} s: L2 {:.4} with the DBC wall at {WALL_DP} dp, {:.4} with walls at the boundary particles (z = 0, 1), {:.4} at the mirror plane dp/2",
            r.snaps[i].0,
            l2_at(i, zw0, zw1),
            l2_at(i, 0.0, 1.0),
            l2_at(i, 0.5 * DP, 1.0 - 0.5 * DP)
        );
    }
    println!("fitted no-slip wall at t = 5 s: {fit:.3} dp from the first boundary row into the fluid");
    assert!((fit - WALL_DP).abs() < 0.05, "fitted wall {fit} dp");
    assert!(l2_at(0, zw0, zw1) < 0.02 && l2_at(1, zw0, zw1) < 0.02);
}

/// RMS of the bins and plug (largest) velocity, relative to the reference's plug velocity,
/// against the steady profile of `layer` between the walls.
fn profile_errors(prof: &[(f64, f64)], layer: Layer, zw0: f64, zw1: f64) -> (f64, f64) {
    let z: Vec<f64> = prof.iter().map(|p| p.0).collect();
    let an = steady_layers(&[layer], G, zw0, zw1, &z);
    let plug = an.iter().copied().fold(0.0, f64::max);
    let ours = prof.iter().map(|p| p.1).fold(0.0, f64::max);
    let rms = (prof.iter().zip(&an).map(|(p, a)| (p.1 - a).powi(2)).sum::<f64>() / an.len() as f64).sqrt();
    (rms / plug, (ours - plug) / plug)
}

/// The regularised law a run solves, as a channel layer: the published law with m, or
/// DualSPHysics' form on the SPH gradient path, which is the published law with m/2.
fn solved_law(tau_y: f64, m: f64, law: HbpLaw) -> Layer {
    Layer { m: if law == HbpLaw::Published { m } else { m / 2.0 }, ..Layer::bingham(2.0, NU, tau_y) }
}

/// One Bingham channel to `tmax`: (RMS, plug) against the ideal Bingham profile and against the
/// steady solution of the regularised law solved, both for the DBC wall, and against the ideal
/// profile with walls at 0 and 1 (the shared table's).
fn bingham_run(text: &str, dp: f64, tau_y: f64, m: f64, law: HbpLaw, ov: Overrides, tmax: f64) -> [(f64, f64); 3] {
    let (zw0, zw1) = walls(dp);
    let name = format!("bingham{tau_y}m{m}{law:?}{}dp{dp}", ov.shifting.is_some());
    let r = run(&name, &at_dp(&variant(text, tau_y, m, 2), dp), Overrides { hbp_law: Some(law), ..ov }, &[tmax - 1.0, tmax]);
    let (t, prof, _) = &r.snaps[1];
    let drift = prof.iter().zip(&r.snaps[0].1).map(|(a, b)| (a.1 - b.1).abs()).fold(0.0, f64::max);
    let e = [
        profile_errors(prof, Layer::bingham(2.0, NU, tau_y), zw0, zw1),
        profile_errors(prof, solved_law(tau_y, m, law), zw0, zw1),
        profile_errors(prof, Layer::bingham(2.0, NU, tau_y), 0.0, 1.0),
    ];
    println!(
        "tau_y/rho {tau_y}, m {m}, {law:?}, SPH gradient, dp {dp}, t = {t:.2} s ({} steps, {:.0} s; change over the last 1 s {drift:.1e} m/s):\n    \
         ideal Bingham, DBC wall: RMS {:.2}% plug {:+.2}% | regularised law solved, DBC wall: RMS {:.2}% plug {:+.2}% | ideal, walls 0/1: RMS {:.2}% plug {:+.2}%",
        r.steps,
        r.wall,
        100.0 * e[0].0,
        100.0 * e[0].1,
        100.0 * e[1].0,
        100.0 * e[1].1,
        100.0 * e[2].0,
        100.0 * e[2].1
    );
    e
}

/// Single-phase Bingham channels with the SPH gradient and m = 100: each run must follow the
/// steady solution of the regularised law it solves within 5% (RMS over the dp bins and plug
/// velocity, relative to the plug velocity), the published law at τ_y/ρ = 0.04 too, whose
/// sheared layer (0.1 m) is 4 dp thick. The errors against ideal Bingham are printed: at
/// m = 100 the regularised plug creeps (0.04: the law's own steady plug is 89% faster than
/// ideal Bingham's, whatever the solver), which [`bingham_published_matches_ideal`] avoids with
/// a larger m.
#[test]
#[ignore = "four Bingham channels (about 15 minutes)"]
fn bingham_plug_flow_sph_gradient_both_laws() {
    let Some(text) = case_text() else { return };
    for (tau_y, tmax) in [(0.02, 5.0), (0.04, 3.0)] {
        for law in [HbpLaw::DualSphysics, HbpLaw::Published] {
            let e = bingham_run(&text, DP, tau_y, 100.0, law, Overrides::default(), tmax);
            assert!(e[1].0 < 0.05 && e[1].1.abs() < 0.05, "tau_y {tau_y} {law:?}: against the solved law {:?}", e[1]);
        }
    }
}

/// The published law at τ_y/ρ = 0.04, m = 100, at dp = 0.0125 (the sheared layers 8 dp thick):
/// within 5% of the steady solution of the law (RMS and plug) at this resolution as well.
#[test]
#[ignore = "a Bingham channel at dp 0.0125 (about 25 minutes on 2 threads)"]
fn bingham_published_tau004_at_half_dp() {
    let Some(text) = case_text() else { return };
    let fine = bingham_run(&text, DP / 2.0, 0.04, 100.0, HbpLaw::Published, Overrides::default(), 2.5);
    assert!(fine[1].0 < 0.05 && fine[1].1.abs() < 0.05, "dp/2 against the solved law {:?}", fine[1]);
}

/// A sharp law on a coarse lattice: the published law with m = 3000 at τ_y/ρ = 0.04 and
/// dp = 0.025 (the sheared layers 4 dp thick, η a thousandfold larger in the plug than in them)
/// within 5% of the law's own steady solution. Morris' term with the whole η was 21% RMS / −17%
/// plug off here (the plastic part taken from the smoothed γ̇; see `particle_eta`).
#[test]
#[ignore = "a Bingham channel with m = 3000 at dp 0.025 (about 6 minutes on one thread)"]
fn bingham_published_sharp_law_coarse_dp() {
    let Some(text) = case_text() else { return };
    let e = bingham_run(&narrowed(&text, 0.1), DP, 0.04, 3000.0, HbpLaw::Published, Overrides::default(), 2.5);
    assert!(e[1].0 < 0.05 && e[1].1.abs() < 0.05, "against the solved law {:?}", e[1]);
}

/// The published law with m = 300 (its own regularisation error is 1.5% in the plug at
/// τ_y/ρ = 0.02) against the ideal Bingham profile for the DBC wall.
#[test]
#[ignore = "one Bingham channel with m = 300 (about 6 minutes)"]
fn bingham_published_matches_ideal() {
    let Some(text) = case_text() else { return };
    let e = bingham_run(&text, DP, 0.02, 300.0, HbpLaw::Published, Overrides::default(), 5.0);
    assert!(e[0].0 < 0.05 && e[0].1.abs() < 0.05, "against ideal Bingham {:?}", e[0]);
}

/// DualSPHysics' own form (the case as DualSPHysics users write it, SPH gradient) with m = 600,
/// which is the published law's m = 300 in effect, against ideal Bingham at τ_y/ρ = 0.02.
#[test]
#[ignore = "one Bingham channel with m = 600 (about 3 minutes)"]
fn bingham_dualsphysics_form_matches_ideal() {
    let Some(text) = case_text() else { return };
    let e = bingham_run(&text, DP, 0.02, 600.0, HbpLaw::DualSphysics, Overrides::default(), 5.0);
    assert!(e[0].0 < 0.05 && e[0].1.abs() < 0.05, "against ideal Bingham {:?}", e[0]);
}

/// The case text with the periodic channel `len` metres long instead of 2 (the flow is uniform
/// along x, so a short period changes only the averaging; it must stay longer than the kernel).
fn narrowed(text: &str, len: f64) -> String {
    let out = text.replace("<size x=\"2\"", &format!("<size x=\"{len}\"")).replace("<pointmax x=\"2.1\"", &format!("<pointmax x=\"{}\"", len + 0.1));
    assert_eq!(out.matches(&format!("<size x=\"{len}\"")).count(), 4, "the shipped case's four boxes");
    out
}

/// τ_y/ρ = 0.04 against ideal Bingham: the published law needs m of about 2000 before its own
/// steady plug is within 5% of the ideal one (3.0% at m = 3000, 1.0% at m = 10000, from
/// [`steady_layers`]), so this channel has m = 10000. The plug viscosity m·τ_y then sets dt
/// near 1.6e-6 s, so the channel is 0.1 m long (4 particles per row). Measured: RMS 3.1% and
/// plug +3.7% against ideal Bingham (2.4% / +2.7% against the law's own steady solution).
/// With m = 3000 the law's own 3% took it past the bound: 5.6% / +6.8% at this dp, 6.4% / +7.8%
/// at dp 0.0125. DualSPHysics' form with m = 20000 (the same law on this path) leaves the plug
/// 88% slow: Morris' term with the whole η, see `particle_eta`.
#[test]
#[ignore = "a Bingham channel with m = 10000, 1.6 million steps (about 12 minutes on one thread)"]
fn bingham_published_tau004_matches_ideal() {
    let Some(text) = case_text() else { return };
    let e = bingham_run(&narrowed(&text, 0.1), DP, 0.04, 10000.0, HbpLaw::Published, Overrides::default(), 2.5);
    assert!(e[0].0 < 0.05 && e[0].1.abs() < 0.05, "against ideal Bingham {:?}", e[0]);
}

/// The channel DualSPHysics v5.0-NNewtonian is reported 12% (RMS) and 13% (plug) off on
/// (τ_y/ρ = 0.03, m = 100, no shifting, against the table's walls at 0 and 1): DualSPHysics' form
/// on the SPH gradient reproduces that; the published law with the same m halves the error.
#[test]
#[ignore = "two Bingham channels (about 8 minutes)"]
fn bingham_dualsphysics_discrepancy() {
    let Some(text) = case_text() else { return };
    let no_shift = || Overrides { shifting: Some(ShiftMode::None), ..Default::default() };
    let d = bingham_run(&text, DP, 0.03, 100.0, HbpLaw::DualSphysics, no_shift(), 5.0);
    let p = bingham_run(&text, DP, 0.03, 100.0, HbpLaw::Published, no_shift(), 5.0);
    println!(
        "against ideal Bingham with the DBC wall: DualSPHysics' form RMS {:.2}% plug {:+.2}%, published RMS {:.2}% plug {:+.2}%",
        100.0 * d[0].0,
        100.0 * d[0].1,
        100.0 * p[0].0,
        100.0 * p[0].1
    );
    assert!(p[0].0 < d[0].0 && p[0].1.abs() < d[0].1.abs(), "the published form is not better");
}

/// The Part header of a periodic multiphase run carries DualSPHysics' periodic fields.
#[test]
fn part_header_periodic_fields_match_dualsphysics() {
    let Some(dir) = shared_or_skip("refdata/dsph-runs/nn_poiseuille") else { return };
    let real = rsph::io::partdata::PartData::read(&dir.join("run/data/Part_0020.bi4")).expect("real Part");
    let input = load_input(&dir.join("CasePoiseuilleNN_Def.xml")).expect("case");
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &Overrides::default()).expect("scene");
    let id = rsph::output::parts::RunId { app_name: "rsph".into(), run_code: String::new(), date: String::new(), nortimes: true };
    let h = rsph::output::parts::header(&scene, &input.particles.blocks, &id, true);
    let r = &real.header;
    println!("PeriMode {} / {}, PeriXinc {:?} / {:?}", h.peri_mode, r.peri_mode, h.peri_xinc, r.peri_xinc);
    assert_eq!((h.peri_mode, h.peri_xinc, h.peri_yinc, h.peri_zinc), (r.peri_mode, r.peri_xinc, r.peri_yinc, r.peri_zinc));
    assert_eq!((h.map_pos_min, h.map_pos_max), (r.map_pos_min, r.map_pos_max), "MapPos");
}
