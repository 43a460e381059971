//! Each test drives a small `<motion>` through the case parser and MotionSystem with
//! irregular steps, and compares the accumulated motion with the closed form.

use std::collections::BTreeMap;
use std::path::Path;

use glam::{DAffine3, DVec3};

use super::{MotionSystem, StepMove};
use crate::case::motion::Motion;
use crate::case::reader::Ctx;
use crate::case::xml::Document;

fn motion(xml: &str) -> Motion {
    let doc = Document::parse(xml, Path::new("test.xml")).expect("xml");
    let mut cx = Ctx::new("test.xml");
    Motion::read(&mut cx, &doc.root).expect("motion")
}

fn system(xml: &str) -> MotionSystem {
    MotionSystem::new(&motion(xml), Path::new(".")).expect("motion system")
}

/// xorshift, so the step sizes are irregular but reproducible.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The accumulated transform of every ref that moved.
#[derive(Default)]
struct Track {
    total: BTreeMap<u32, DAffine3>,
    linear_only: BTreeMap<u32, bool>,
}

impl Track {
    fn apply(&mut self, moves: &[(u32, StepMove)]) {
        for &(r, m) in moves {
            let step = match m {
                StepMove::Linear(d) => DAffine3::from_translation(d),
                StepMove::Matrix(m) => m,
            };
            let t = self.total.entry(r).or_insert(DAffine3::IDENTITY);
            *t = step * *t;
            let lin = self.linear_only.entry(r).or_insert(true);
            *lin &= matches!(m, StepMove::Linear(_));
        }
    }
    fn point(&self, r: u32, p: DVec3) -> DVec3 {
        self.total.get(&r).map_or(p, |t| t.transform_point3(p))
    }
}

/// Runs random steps of (0, max_dt] from 0 to about `tend`; returns the final time.
fn run(sys: &mut MotionSystem, track: &mut Track, rng: &mut Rng, tend: f64, max_dt: f64, mut check: impl FnMut(f64, &Track)) -> f64 {
    let mut t = 0.0;
    while t < tend {
        let dt = (max_dt * (0.05 + 0.95 * rng.next())).min(tend - t).max(1e-9);
        let moves = sys.step(t, dt);
        track.apply(&moves);
        t += dt;
        check(t, track);
    }
    t
}

fn assert_close(what: &str, got: DVec3, want: DVec3, tol: f64) {
    let err = (got - want).length();
    println!("{what}: got {got:?} want {want:?} err {err:.3e}");
    assert!(err <= tol, "{what}: got {got:?}, want {want:?}, error {err:e} > {tol:e}");
}

#[test]
fn rect_wait_rectace_chain_with_velocity_carry_and_loop() {
    // mvrect 0.5 s → wait 0.25 s → mvrectace 0.5 s (velini 1) → mvrectace 0.5 s without
    // velini, which starts at the 2 m/s the previous one ended with → back to the mvrect.
    let mut sys = system(
        r#"<motion><objreal ref="7">
            <begin mov="1" start="0"/>
            <mvrect id="1" duration="0.5" next="2"><vel x="1" y="0" z="0"/></mvrect>
            <wait id="2" duration="0.25" next="3"/>
            <mvrectace id="3" duration="0.5" next="4"><ace x="0" y="2" z="0"/><velini x="0" y="1" z="0"/></mvrectace>
            <mvrectace id="4" duration="0.5" next="1"><ace x="0" y="-2" z="0"/></mvrectace>
        </objreal></motion>"#,
    );
    assert_eq!(sys.refs(), vec![7]);
    let closed = |t: f64| {
        let n = (t / 1.75).floor();
        let r = t - n * 1.75;
        let mut p = DVec3::new(0.5, 1.5, 0.0) * n;
        p.x += r.min(0.5);
        if r > 1.25 {
            let s = r - 1.25;
            p.y += 0.75 + 2.0 * s - s * s;
        } else if r > 0.75 {
            let s = r - 0.75;
            p.y += s + s * s;
        }
        p
    };
    let mut track = Track::default();
    let mut worst: f64 = 0.0;
    let t = run(&mut sys, &mut track, &mut Rng(0x9e3779b97f4a7c15), 12.3, 0.037, |t, tr| {
        worst = worst.max((tr.point(7, DVec3::ZERO) - closed(t)).length());
    });
    println!("largest error along the way {worst:.3e}");
    assert!(worst < 1e-11, "largest error along the way {worst:e}");
    assert_close("end position", track.point(7, DVec3::ZERO), closed(t), 1e-12);
    assert!(track.linear_only[&7], "pure translations must stay Linear");
}

#[test]
fn wait_step_is_absent() {
    let mut sys = system(
        r#"<motion><objreal ref="1"><begin mov="1" start="0"/>
            <wait id="1" duration="1" next="2"/>
            <mvrect id="2" duration="1"><vel x="1" y="0" z="0"/></mvrect>
        </objreal></motion>"#,
    );
    assert_eq!(sys.step(0.0, 0.5), vec![]);
    assert_eq!(sys.step(0.5, 0.5), vec![]);
    assert_eq!(sys.step(1.0, 0.5), vec![(1, StepMove::Linear(DVec3::new(0.5, 0.0, 0.0)))]);
    assert_eq!(sys.step(1.5, 0.5), vec![(1, StepMove::Linear(DVec3::new(0.5, 0.0, 0.0)))]);
    assert_eq!(sys.step(2.0, 0.5), vec![]);
}

#[test]
fn rotation_quarter_turn_is_clockwise_about_axis() {
    // 90 deg/s for 1 s in 20 steps: DualSPHysics turns by -θ (right-hand) about p1→p2.
    let mut sys = system(
        r#"<motion><objreal ref="0"><begin mov="1" start="0"/>
            <mvrot id="1" duration="1000"><vel ang="90"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="0" z="1"/></mvrot>
        </objreal></motion>"#,
    );
    let mut track = Track::default();
    for k in 0..20 {
        let m = sys.step(k as f64 * 0.05, 0.05);
        assert!(matches!(m[..], [(0, StepMove::Matrix(_))]), "{m:?}");
        track.apply(&m);
    }
    assert_close("(1,0,0) after 90°", track.point(0, DVec3::X), DVec3::new(0.0, -1.0, 0.0), 1e-12);
    assert_close("axis point stays", track.point(0, DVec3::new(0.0, 0.0, 3.0)), DVec3::new(0.0, 0.0, 3.0), 1e-12);
}

#[test]
fn motion05_clock_hand() {
    // 43_Motion05: 20 deg/s about the vertical through (0.5, 0.5); radians units give the same.
    for (vel, units) in [("20", "degrees"), ("0.3490658503988659", "radians")] {
        let mut sys = system(&format!(
            r#"<motion><objreal ref="3"><begin mov="1" start="0"/>
                <mvrot id="1" duration="1000" anglesunits="{units}"><vel ang="{vel}"/>
                <axisp1 x="0.5" y="0.5" z="0"/><axisp2 x="0.5" y="0.5" z="1"/></mvrot>
            </objreal></motion>"#
        ));
        let mut track = Track::default();
        let t = run(&mut sys, &mut track, &mut Rng(12345), 4.0, 0.01, |_, _| {});
        let a = -(20.0 * t).to_radians();
        let want = DVec3::new(0.5 + 0.5 * a.cos(), 0.5 + 0.5 * a.sin(), 0.2);
        assert_close(&format!("hand tip ({units}) at t={t}"), track.point(3, DVec3::new(1.0, 0.5, 0.2)), want, 1e-11);
    }
}

#[test]
fn rectsinu_displacement() {
    // x in radians units with zero phase (07_UserWavemaker2D), z with a phase; y has no
    // amplitude and must not move.
    for (units, ph) in [("degrees", "30"), ("radians", "0.5235987755982988")] {
        let mut sys = system(&format!(
            r#"<motion><objreal ref="10"><begin mov="1" start="0" finish="100"/>
                <mvrectsinu id="1" duration="1000" anglesunits="{units}">
                <freq x="0.5" y="3" z="2"/><ampl x="0.25" y="0" z="0.1"/><phase x="0" y="1" z="{ph}"/></mvrectsinu>
            </objreal></motion>"#
        ));
        let mut track = Track::default();
        let closed = |t: f64| {
            let (tau, p) = (std::f64::consts::TAU, std::f64::consts::PI / 6.0);
            DVec3::new(0.25 * (tau * 0.5 * t).sin(), 0.0, 0.1 * ((tau * 2.0 * t + p).sin() - p.sin()))
        };
        let mut worst: f64 = 0.0;
        run(&mut sys, &mut track, &mut Rng(777), 5.0, 0.003, |t, tr| worst = worst.max((tr.point(10, DVec3::ZERO) - closed(t)).length()));
        println!("{units}: largest error {worst:.3e}");
        assert!(worst < 1e-12, "{units}: largest error {worst:e}");
    }
}

#[test]
fn begin_and_finish_inside_steps() {
    // start and finish are f32 in DualSPHysics, so the moving time is 0.7f32 - 0.3f32.
    let mut sys = system(
        r#"<motion><objreal ref="2"><begin mov="1" start="0.3" finish="0.7"/>
            <mvrect id="1" duration="10"><vel x="1" y="0" z="0"/></mvrect>
        </objreal></motion>"#,
    );
    let (s, f) = (0.3f32 as f64, 0.7f32 as f64);
    let lin = |x: f64| vec![(2, StepMove::Linear(DVec3::new(x, 0.0, 0.0)))];
    let steps: Vec<_> = (0..5).map(|k| sys.step(k as f64 * 0.25, 0.25)).collect();
    println!("{steps:?}");
    assert_eq!(steps[0], vec![]);
    assert_eq!(steps[1], lin(0.5 - s));
    assert_eq!(steps[2], lin(f - 0.5));
    assert_eq!(steps[3], vec![]);
    assert_eq!(steps[4], vec![]);
}

#[test]
fn start_inside_a_step_and_switch_inside_a_step() {
    // Starts at 0.1 inside [0, 0.25]; switches to a 3 m/s movement at 0.6 inside [0.5, 0.75].
    let mut sys = system(
        r#"<motion><objreal ref="2"><begin mov="1" start="0.1"/>
            <mvrect id="1" duration="0.5" next="2"><vel x="1" y="0" z="0"/></mvrect>
            <mvrect id="2" duration="100"><vel x="3" y="0" z="0"/></mvrect>
        </objreal></motion>"#,
    );
    let s = 0.1f32 as f64;
    let d: Vec<f64> = (0..3)
        .map(|k| match sys.step(k as f64 * 0.25, 0.25)[..] {
            [(2, StepMove::Linear(v))] => v.x,
            ref o => panic!("{o:?}"),
        })
        .collect();
    println!("{d:?}");
    let want = [0.25 - s, 0.25, (s + 0.5 - 0.5) + 3.0 * (0.75 - (s + 0.5))];
    for k in 0..3 {
        assert!((d[k] - want[k]).abs() < 1e-15, "step {k}: {} vs {}", d[k], want[k]);
    }
}

#[test]
fn endless_loop_and_negative_duration_flash() {
    // A movement that is its own `next` runs for ever.
    let mut sys = system(
        r#"<motion><objreal ref="1"><begin mov="1" start="0"/>
            <mvrect id="1" duration="0.5" next="1"><vel x="0" y="1" z="0"/></mvrect>
        </objreal></motion>"#,
    );
    let mut track = Track::default();
    let t = run(&mut sys, &mut track, &mut Rng(99), 200.0, 0.3, |_, _| {});
    assert_close("self-looping mvrect", track.point(1, DVec3::ZERO), DVec3::new(0.0, t, 0.0), 1e-10);

    // duration < 0 is DualSPHysics' flash: vel·|duration| in one go, in the step it starts.
    let mut sys = system(
        r#"<motion><objreal ref="1"><begin mov="1" start="0.1"/>
            <mvrect id="1" duration="-2"><vel x="0" y="0" z="1.5"/></mvrect>
        </objreal></motion>"#,
    );
    let steps: Vec<_> = (0..4).map(|k| sys.step(k as f64 * 0.25, 0.25)).collect();
    println!("{steps:?}");
    assert_eq!(steps[0], vec![(1, StepMove::Linear(DVec3::new(0.0, 0.0, 3.0)))]);
    assert!(steps[1..].iter().all(Vec::is_empty));
}

#[test]
fn timeless_loop_is_refused() {
    let m = motion(
        r#"<motion><objreal ref="1"><begin mov="1" start="0"/>
            <mvrect id="1" duration="-1" next="2"><vel x="1" y="0" z="0"/></mvrect>
            <wait id="2" duration="0" next="1"/>
        </objreal></motion>"#,
    );
    let e = MotionSystem::new(&m, Path::new(".")).unwrap_err();
    println!("{e:#}");
    assert!(format!("{e:#}").contains("without any positive duration"));
}

#[test]
fn child_turns_about_an_axis_its_parent_carries() {
    // Parent translates at (1, 0.5, 0) m/s; the child turns at 90 deg/s about the vertical
    // through the origin, an axis the parent carries along; the grouping <obj> above both
    // moves up at 0.25 m/s and has no particles.
    let mut sys = system(
        r#"<motion><obj><begin mov="1" start="0"/>
            <mvrect id="1" duration="100"><vel x="0" y="0" z="0.25"/></mvrect>
            <objreal ref="1"><begin mov="1" start="0"/>
                <mvrect id="1" duration="100"><vel x="1" y="0.5" z="0"/></mvrect>
                <objreal ref="2"><begin mov="5" start="0"/>
                    <mvrot id="5" duration="100"><vel ang="90"/><axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="0" z="1"/></mvrot>
                </objreal>
            </objreal>
        </obj></motion>"#,
    );
    assert_eq!(sys.refs(), vec![1, 2]);
    let mut track = Track::default();
    let mut worst: f64 = 0.0;
    let closed = |t: f64, p0: DVec3| {
        let a = -(90.0 * t).to_radians();
        let c = DVec3::new(t, 0.5 * t, 0.25 * t);
        c + DVec3::new(p0.x * a.cos() - p0.y * a.sin(), p0.x * a.sin() + p0.y * a.cos(), p0.z)
    };
    let p0 = DVec3::new(1.0, 0.0, 0.3);
    let t = run(&mut sys, &mut track, &mut Rng(4242), 3.0, 0.02, |t, tr| worst = worst.max((tr.point(2, p0) - closed(t, p0)).length()));
    println!("largest child error {worst:.3e}");
    assert!(worst < 1e-11);
    assert_close("child point", track.point(2, p0), closed(t, p0), 1e-11);
    assert_close("parent", track.point(1, DVec3::ZERO), DVec3::new(t, 0.5 * t, 0.25 * t), 1e-12);
    assert!(track.linear_only[&1] && !track.linear_only[&2]);
}

#[test]
fn circular_motion_translates_with_the_reference_point() {
    let mut sys = system(
        r#"<motion><objreal ref="4"><begin mov="1" start="0"/>
            <mvcir id="1" duration="100"><vel ang="90"/><ref x="2" y="0" z="0"/>
            <axisp1 x="1" y="0" z="0"/><axisp2 x="1" y="0" z="1"/></mvcir>
        </objreal></motion>"#,
    );
    let mut track = Track::default();
    let t = run(&mut sys, &mut track, &mut Rng(5), 2.5, 0.01, |_, _| {});
    let a = -(90.0 * t).to_radians();
    let want = DVec3::new(1.0 + a.cos(), a.sin(), 0.0) - DVec3::new(2.0, 0.0, 0.0);
    assert_close("circular translation", track.point(4, DVec3::ZERO), want, 1e-11);
    assert!(track.linear_only[&4], "a circular motion is a translation");
}

#[test]
fn rectfile_and_rotfile_interpolate_linearly() {
    let dir = std::env::temp_dir().join(format!("rsph-motion-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("mov.csv"), "# time;x;unused;z\n0;0;9;0\n1;2;9;0\n2;2;9;1\n").unwrap();
    std::fs::write(dir.join("ang.txt"), "# time angle\n0 0\n1 90\n3 90\n").unwrap();
    let m = motion(
        r#"<motion>
            <objreal ref="1"><begin mov="1" start="0.5"/>
                <mvrectfile id="1" duration="10"><file name="mov.csv" fields="4" fieldtime="0" fieldx="1" fieldz="3"/></mvrectfile>
            </objreal>
            <objreal ref="2"><begin mov="1" start="0"/>
                <mvrotfile id="1" duration="10" anglesunits="degrees"><file name="ang.txt"/>
                <axisp1 x="0" y="0" z="0"/><axisp2 x="0" y="0" z="1"/></mvrotfile>
            </objreal>
        </motion>"#,
    );
    let mut sys = MotionSystem::new(&m, &dir).expect("system");
    let file_pos = |s: f64| {
        if s <= 1.0 {
            DVec3::new(2.0 * s, 0.0, 0.0)
        } else {
            DVec3::new(2.0, 0.0, (s - 1.0).min(1.0))
        }
    };
    let mut track = Track::default();
    let mut worst: f64 = 0.0;
    let mut worst_rot: f64 = 0.0;
    run(&mut sys, &mut track, &mut Rng(31337), 4.0, 0.05, |t, tr| {
        worst = worst.max((tr.point(1, DVec3::ZERO) - file_pos((t - 0.5).max(0.0))).length());
        let a = -(90.0 * t.min(1.0)).to_radians();
        worst_rot = worst_rot.max((tr.point(2, DVec3::X) - DVec3::new(a.cos(), a.sin(), 0.0)).length());
    });
    println!("rectfile largest error {worst:.3e}, rotfile {worst_rot:.3e}");
    assert!(worst < 1e-12 && worst_rot < 1e-12);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn data_file_errors_name_the_line() {
    let dir = std::env::temp_dir().join(format!("rsph-motion-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("bad.csv"), "time;x\n0;0\n1;1\n").unwrap();
    let m = motion(
        r#"<motion><objreal ref="1"><begin mov="1" start="0"/>
            <mvrectfile id="1" duration="10"><file name="bad.csv" fields="2" fieldtime="0" fieldx="1"/></mvrectfile>
        </objreal></motion>"#,
    );
    let e = format!("{:#}", MotionSystem::new(&m, &dir).unwrap_err());
    println!("{e}");
    assert!(e.contains("bad.csv:1:") && e.contains("\"time\""), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}
