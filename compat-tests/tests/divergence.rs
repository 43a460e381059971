//! A run that goes unstable stops at once with a diagnostic and a readable last Part, and an
//! error (exit code 1), instead of running on with nearly every particle excluded; a stable
//! run, with or without ordinary exclusions, ends normally and says what was excluded.
//! All on CaseDambreakVal2D (dp 0.01, 20,000 fluid particles), a few hundred steps at most.

use std::path::{Path, PathBuf};

use rsph::io::partdata::PartData;
use rsph::runner::{run, RunOptions};
use rsph::scene::{load_input, Overrides, Scene};
use rsph::solver::divergence::{Divergence, Kept, Trigger};

fn case() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml")
}

fn outdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rsph-diverge-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("outdir");
    d
}

/// The dam break with one `<parameter>` value changed, as a user would edit it.
fn case_with(dir: &Path, key: &str, value: &str) -> PathBuf {
    let xml = std::fs::read_to_string(case()).expect("case");
    let from = format!("key=\"{key}\" value=\"0\"");
    assert!(xml.contains(&from), "{key} is not in the case");
    let f = dir.join("CaseDambreakVal2D_Def.xml");
    std::fs::write(&f, xml.replace(&from, &format!("key=\"{key}\" value=\"{value}\""))).expect("case copy");
    f
}

/// `rsph run ARGS` as a script runs it: its exit code and error text.
fn rsph_run(args: &[&str]) -> (i32, String) {
    let v: Vec<&str> = std::iter::once("run").chain(args.iter().copied()).collect();
    compat_tests::rsph_exit(&v)
}

fn run_out(dir: &Path) -> String {
    std::fs::read_to_string(dir.join("Run.out")).expect("Run.out")
}

/// The last Part of a run folder, read back with the Part reader.
fn last_part(dir: &Path) -> (PathBuf, PartData) {
    let mut parts: Vec<PathBuf> = std::fs::read_dir(dir.join("data"))
        .expect("data")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with("Part_0") && n.ends_with(".bi4")))
        .collect();
    parts.sort();
    let p = parts.pop().expect("a Part");
    let d = PartData::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    (p, d)
}

fn all_finite(d: &PartData) -> bool {
    let n = d.npok();
    (0..n).all(|i| d.pos[i].iter().all(|x| x.is_finite()) && d.vel[i].iter().all(|x| x.is_finite()) && d.rhop[i].is_finite())
}

/// The "Excluded particles" lines of Run.out: total, then by position, density, movement.
fn excluded(log: &str) -> [u64; 4] {
    let num = |prefix: &str| -> u64 {
        let l = log.lines().find(|l| l.starts_with(prefix)).unwrap_or_else(|| panic!("no line {prefix:?} in Run.out"));
        l.rsplit(": ").next().unwrap().replace(',', "").trim().parse().expect("count")
    };
    [num("Excluded particles...."), num("  due to position"), num("  due to density"), num("  due to movement")]
}

/// The case: a new user sets DtFixed to 0.002 s (62 times the stable step). Before,
/// the run ended with exit code 0 and 19,990 of 20,000 fluid particles excluded by 0.1 s; now
/// it stops in its second step, names the particle and DtFixed, and keeps the state before.
#[test]
fn dtfixed_far_above_the_stable_step_stops_with_a_diagnostic() {
    let dir = outdir("dtfixed");
    let xml = case_with(&dir, "DtFixed", "0.002");
    let out = dir.join("out");
    let (code, err) = rsph_run(&[xml.to_str().unwrap(), out.to_str().unwrap(), "-tmax:0.1", "--quiet"]);
    println!("exit code {code}\n{err}");
    assert_eq!(code, 1, "the unstable run ended normally");
    assert!(err.contains("*** Divergence") && err.contains("DtFixed above the stable step"), "{err}");
    let log = run_out(&out);
    for want in ["*** Divergence", "particle Idp", "particles within 2h of it", "likely cause: DtFixed above the stable step", "last good state written", "[Simulation aborted: the run diverged", "Finished execution (code=1)."] {
        assert!(log.contains(want), "Run.out lacks {want:?}");
    }
    let [total, ..] = excluded(&log);
    assert!(total < 200, "{total} particles excluded before the stop");
    let (p, d) = last_part(&out);
    println!("{}: t = {} s, {} particles", p.display(), d.time, d.npok());
    assert!(all_finite(&d), "the last Part holds NaN or infinity");
    assert_eq!(d.npok(), 21_001, "particles in the last good state");
    assert!((d.time - 0.002).abs() < 1e-12, "the last good state is the start of step 2, not t = {}", d.time);

    // Symplectic: the same, from its predictor, with the state before the step put back.
    let out = dir.join("out-symplectic");
    let (code, err) = rsph_run(&[xml.to_str().unwrap(), out.to_str().unwrap(), "-symplectic", "-tmax:0.1", "--quiet"]);
    println!("symplectic: exit code {code}\n{err}");
    assert_eq!(code, 1, "the unstable Symplectic run ended normally");
    assert!(err.contains("starting at t = 0.002000 s") && err.contains("DtFixed above the stable step"), "{err}");
    let (_, d) = last_part(&out);
    assert!(all_finite(&d) && d.npok() == 21_001 && (d.time - 0.002).abs() < 1e-12, "Symplectic last Part at t = {}", d.time);
}

/// DtMin set just above the stable step (3.3e-5 s against 3.2e-5): every dt is raised to it,
/// DualSPHysics' warnings come at 1, 10 and 100, and at 100 steps in a row the run stops.
#[test]
fn dt_held_at_dtmin_stops_after_100_steps() {
    let dir = outdir("dtmin");
    let xml = case_with(&dir, "DtMin", "3.3e-5");
    let out = dir.join("out");
    let (code, err) = rsph_run(&[xml.to_str().unwrap(), out.to_str().unwrap(), "-tmax:0.1", "--quiet"]);
    println!("exit code {code}\n{err}");
    assert_eq!(code, 1);
    assert!(err.contains("step 100 ") && err.contains("dt was raised to DtMin = 3.3e-05 s in 100 consecutive steps") && err.contains("likely cause: dt below DtMin"), "{err}");
    let log = run_out(&out);
    for n in [1, 10, 100] {
        assert!(log.contains(&format!("*** WARNING: {n} DTs adjusted to DtMin (t:")), "no warning at {n}");
    }
    let (_, d) = last_part(&out);
    assert!(all_finite(&d) && (d.time - 100.0 * 3.3e-5).abs() < 1e-9, "last Part at t = {}", d.time);
}

/// CFL 5 on the command line: dt stays variable, but the first steps throw hundreds of
/// particles out by movement; the mass-exclusion rule stops it and names the CFL.
#[test]
fn cfl_far_above_the_stable_limit_stops_with_a_diagnostic() {
    let out = outdir("cfl5");
    let (code, err) = rsph_run(&[case().to_str().unwrap(), out.to_str().unwrap(), "-cfl:5", "-tmax:0.1", "--quiet"]);
    println!("exit code {code}\n{err}");
    assert_eq!(code, 1, "the unstable run ended normally");
    let log = run_out(&out);
    assert!(log.contains("likely cause: CFL too large: CFLnumber = 5"), "Run.out does not name the CFL");
    assert!(log.contains("excluded by density") && log.contains("Finished execution (code=1)."), "Run.out");
    let (_, d) = last_part(&out);
    assert!(all_finite(&d), "the last Part holds NaN or infinity");
    let [total, pos, rho, mov] = excluded(&log);
    assert_eq!(total, pos + rho + mov);
    assert!(total > 200 && total < 2000, "{total} excluded: the stop should come when 1% (200) is passed");
    assert_eq!(d.npok() as u64, 21_001 - total, "the last Part is the state at the stop");
}

/// A NaN in one particle's velocity (the runner's test hook, as a blown-up interaction would
/// leave it): the run stops in that step, names that particle, and the Part written is the
/// state before the step, in which that particle is still finite.
#[test]
fn nan_in_a_particle_stops_the_run_with_the_state_before() {
    let out = outdir("nan");
    let input = load_input(&case()).expect("case");
    let scene = Scene::new(&input.case, &input.constants, &input.particles, &Overrides { tmax: Some(0.1), ..Default::default() }).expect("scene");
    let mut opt = RunOptions::new(out.clone());
    opt.inject_nan = Some((30, 15_000));
    let e = run(scene, input.particles.clone(), opt.clone()).expect_err("a NaN went unnoticed");
    println!("{e:#}");
    let d = e.downcast_ref::<Divergence>().expect("a divergence");
    assert_eq!(d.trigger, Trigger::NotFinite);
    assert_eq!((d.step, d.kept), (30, Kept::BeforeStep));
    let c = d.culprit.as_ref().expect("a particle named");
    assert_eq!((c.idp, c.mk), (15_000, Some(1)));
    assert!(c.vel[0].is_nan() && c.neighbours.is_some_and(|(f, _)| f > 5), "{c:?}");
    let log = run_out(&out);
    assert!(log.contains("became NaN or infinite") && log.contains("Finished execution (code=1)."), "Run.out");
    let (_, pd) = last_part(&out);
    assert!(all_finite(&pd), "the last Part holds NaN or infinity");
    assert!((pd.time - d.time).abs() < 1e-12, "Part at {} s, the failing step started at {} s", pd.time, d.time);
    let i = pd.idp.iter().position(|&x| x == 15_000).expect("particle 15000 in the last Part");
    let before = c.before.expect("its state before the step");
    assert_eq!(pd.vel[i], before.1, "the Part does not hold the state before the step");
}

/// A stable run ends with exit code 0, no divergence, and the exclusion summary; so does one
/// with ordinary exclusions below the limit (RhopOutMax just under the bottom rows' initial
/// density: 153 excluded by density in 157 steps, under the 200 of the rule).
#[test]
fn stable_runs_end_normally_with_the_exclusion_summary() {
    let out = outdir("stable");
    let (code, err) = rsph_run(&[case().to_str().unwrap(), out.to_str().unwrap(), "-tmax:0.005", "-tout:0.001", "--quiet"]);
    assert_eq!((code, err.as_str()), (0, ""));
    let log = run_out(&out);
    assert!(!log.contains("Divergence:") && log.contains("Finished execution (code=0)."), "Run.out");
    assert_eq!(excluded(&log), [0; 4]);
    assert!(log.contains("DivergenceChecks=\"NaN/Inf, density <= 0, speed > 176.734 m/s (2 x cs)"), "Run.out does not state the checks");

    let out = outdir("ordinary-out");
    let (code, err) = rsph_run(&[case().to_str().unwrap(), out.to_str().unwrap(), "-rhopout:700:1002.475", "-tmax:0.005", "-tout:0.001", "--quiet"]);
    assert_eq!((code, err.as_str()), (0, ""));
    let log = run_out(&out);
    let ex = excluded(&log);
    println!("excluded (total, position, density, movement): {ex:?}");
    assert!(!log.contains("Divergence:"), "Run.out");
    assert!(ex[0] > 100 && ex[0] < 200 && ex[2] == ex[0], "{ex:?}");
    let (_, d) = last_part(&out);
    assert!((d.time - 0.005).abs() < 1e-4 && all_finite(&d));
}

/// The same exclusions four rows deep (400 particles at once, 451 in all) are a mass exclusion; with
/// `-divergencestop:0` the run goes on as DualSPHysics would, to exit code 0.
#[test]
fn mass_exclusion_stops_unless_the_checks_are_off() {
    let out = outdir("mass");
    let (code, err) = rsph_run(&[case().to_str().unwrap(), out.to_str().unwrap(), "-rhopout:700:1002.44", "-tmax:0.003", "-tout:0.001", "--quiet"]);
    println!("{err}");
    assert_eq!(code, 1);
    assert!(err.contains("fluid particles were excluded by density") && err.contains("likely cause: RhopOut too narrow: 400 fluid particles"), "{err}");
    let out = outdir("mass-off");
    let (code, err) = rsph_run(&[case().to_str().unwrap(), out.to_str().unwrap(), "-rhopout:700:1002.44", "-tmax:0.003", "-tout:0.001", "-divergencestop:0", "--quiet"]);
    assert_eq!((code, err.as_str()), (0, ""));
    let log = run_out(&out);
    let ex = excluded(&log);
    println!("checks off: excluded {ex:?}");
    assert!(ex[2] >= 400 && log.contains("More than 1% of current fluid particles were excluded in one PART"), "{ex:?}");
    assert!(log.contains("DivergenceChecks=\"NaN/Inf only"));
}

/// MinFluidStop as in DualSPHysics: with the divergence checks off, the DtFixed 0.002 s run
/// loses its fluid by exclusion and stops once fewer than unsigned(0.5·20,000) fluid particles
/// are left, with DualSPHysics' warning, a last PART of that state and exit code 0.
#[test]
fn min_fluid_stop_ends_the_run_as_in_dualsphysics() {
    let dir = outdir("minfluid");
    let xml = case_with(&dir, "DtFixed", "0.002");
    let text = std::fs::read_to_string(&xml).expect("case copy");
    let at = text.find("<parameter key=\"RhopOutMin\"").expect("RhopOutMin");
    std::fs::write(&xml, format!("{}<parameter key=\"MinFluidStop\" value=\"0.5\" />\n{}", &text[..at], &text[at..])).expect("case copy");
    let out = dir.join("out");
    let (code, err) = rsph_run(&[xml.to_str().unwrap(), out.to_str().unwrap(), "-tmax:0.1", "-divergencestop:0", "--quiet"]);
    assert_eq!((code, err.as_str()), (0, ""));
    let log = run_out(&out);
    assert!(log.contains("NpfMinimum=10,000") && log.contains("*** WARNING: The minimum number of fluid particles (10,000) was reached."), "Run.out");
    assert!(log.contains("Stopped early: the minimum number of fluid particles (10,000) was reached") && log.contains("Finished execution (code=0)."));
    let (_, d) = last_part(&out);
    let nfluid = d.idp.iter().filter(|&&i| i >= 1001).count();
    println!("stopped at t = {} s with {nfluid} fluid particles", d.time);
    assert!(nfluid < 10_000 && d.time < 0.1, "{nfluid} fluid particles at t = {}", d.time);
}
