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

/// A fresh temp folder with the given files.
fn temp_files(tag: &str, files: &[(&str, &str)]) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rsph-motion-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    dir
}

/// Per-axis rotations written out from JMatrix4d::MatrixRotX/Y/Z (angles in degrees),
/// rows as in the source, so the checks do not lean on glam's own rotation builders.
fn hand_rot(axis: char, deg: f64) -> glam::DMat3 {
    let (c, s) = (deg.to_radians().cos(), deg.to_radians().sin());
    let rows = match axis {
        'X' => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        'Y' => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    };
    glam::DMat3::from_cols_array_2d(&rows).transpose()
}

#[test]
fn rotadvfile_quarter_turn_about_z_extrinsic_intrinsic_degrees_radians() {
    let dir = temp_files(
        "adv90",
        &[("deg.txt", "# time a1 a2 a3\n0 0 0 0\n1 0 0 90\n"), ("rad.csv", "#t,a3,a1,a2\n0,0,0,0\n1,1.5707963267948966,0,0\n")],
    );
    let m = motion(
        r#"<motion>
            <objreal ref="1"><begin mov="1" start="0"/>
                <mvrotadvfile id="1" duration="5"><file name="deg.txt"/><center x="1" y="0" z="0"/></mvrotadvfile>
            </objreal>
            <objreal ref="2"><begin mov="1" start="0"/>
                <mvrotadvfile id="1" duration="5"><file name="deg.txt"/><center x="1" y="0" z="0"/>
                    <intrinsic value="true"/><axes value="XYZ"/></mvrotadvfile>
            </objreal>
            <objreal ref="3"><begin mov="1" start="0"/>
                <mvrotadvfile id="1" duration="5" anglesunits="radians">
                    <file name="rad.csv" fields="4" fieldtime="0" fieldang1="2" fieldang2="3" fieldang3="1"/>
                    <center x="1" y="0" z="0"/></mvrotadvfile>
            </objreal>
        </motion>"#,
    );
    let mut sys = MotionSystem::new(&m, &dir).expect("system");
    let mut track = Track::default();
    let mut worst = [0.0f64; 3];
    run(&mut sys, &mut track, &mut Rng(4242), 1.5, 0.03, |t, tr| {
        // Counter-clockwise about +z (MatrixRotZ), the opposite sense of mvrot.
        let a = (90.0 * t.min(1.0)).to_radians();
        let want = DVec3::new(1.0 + a.cos(), a.sin(), 0.0);
        for (k, r) in [1, 2, 3].into_iter().enumerate() {
            worst[k] = worst[k].max((tr.point(r, DVec3::new(2.0, 0.0, 0.0)) - want).length());
        }
    });
    println!("largest error: extrinsic {:.3e}, intrinsic {:.3e}, radians {:.3e}", worst[0], worst[1], worst[2]);
    for r in [1, 2, 3] {
        assert_close(&format!("ref {r} at the end"), track.point(r, DVec3::new(2.0, 0.0, 0.0)), DVec3::new(1.0, 1.0, 0.0), 1e-12);
    }
    assert!(worst.iter().all(|&w| w < 1e-12), "{worst:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn rotadvfile_two_axes_intrinsic_and_extrinsic_differ() {
    // Angles (a1, a2, a3) go linearly from 0 to (90, 90, 0) and to (60, 40, 20) over 1 s.
    let dir = temp_files("adv2", &[("a.txt", "0 0 0 0\n1 90 90 0\n"), ("b.txt", "0 0 0 0\n1 60 40 20\n")]);
    let obj = |r: u32, file: &str, axes: &str, intrinsic: bool| {
        format!(
            r#"<objreal ref="{r}"><begin mov="1" start="0"/><mvrotadvfile id="1" duration="2"><file name="{file}"/>
            <center x="0.5" y="-1" z="2"/><intrinsic value="{intrinsic}"/><axes value="{axes}"/></mvrotadvfile></objreal>"#
        )
    };
    let xml = format!(
        "<motion>{}{}{}{}{}{}</motion>",
        obj(1, "a.txt", "XYZ", false),
        obj(2, "a.txt", "XYZ", true),
        obj(3, "b.txt", "XYZ", false),
        obj(4, "b.txt", "XYZ", true),
        obj(5, "b.txt", "ZXZ", false),
        obj(6, "b.txt", "ZXZ", true)
    );
    let mut sys = MotionSystem::new(&motion(&xml), &dir).expect("system");
    // JMotionPos::RotateXYZ turns points by MatrixRotate(angles, axes, !intrinsic):
    // intrinsic="false" multiplies in the order of the axes, "true" in reverse order.
    let orient = |axes: &str, intrinsic: bool, ang: [f64; 3]| {
        let ax: Vec<char> = axes.chars().collect();
        let r: Vec<glam::DMat3> = (0..3).map(|k| hand_rot(ax[k], ang[k])).collect();
        if intrinsic {
            r[2] * r[1] * r[0]
        } else {
            r[0] * r[1] * r[2]
        }
    };
    let c = DVec3::new(0.5, -1.0, 2.0);
    let p0 = DVec3::new(1.3, 0.2, -0.4);
    let cases = [(1, [90.0, 90.0, 0.0], "XYZ", false), (2, [90.0, 90.0, 0.0], "XYZ", true), (3, [60.0, 40.0, 20.0], "XYZ", false), (4, [60.0, 40.0, 20.0], "XYZ", true), (5, [60.0, 40.0, 20.0], "ZXZ", false), (6, [60.0, 40.0, 20.0], "ZXZ", true)];
    let mut track = Track::default();
    let mut worst = [0.0f64; 6];
    run(&mut sys, &mut track, &mut Rng(777), 1.2, 0.04, |t, tr| {
        let f = t.min(1.0);
        for (k, &(r, end, axes, intr)) in cases.iter().enumerate() {
            let want = c + orient(axes, intr, [end[0] * f, end[1] * f, end[2] * f]) * (p0 - c);
            worst[k] = worst[k].max((tr.point(r, p0) - want).length());
        }
    });
    println!("largest errors along the way: {worst:?}");
    assert!(worst.iter().all(|&w| w < 1e-12), "{worst:?}");
    // (90, 90, 0) about XYZ from the centre: +x goes to +y (intrinsic="false": Rx·Ry, the
    // textbook intrinsic X-Y'-Z'') or to -z (intrinsic="true": Ry·Rx, textbook extrinsic).
    assert_close("XYZ (90,90,0) intrinsic=false", track.point(1, c + DVec3::X), c + DVec3::Y, 1e-12);
    assert_close("XYZ (90,90,0) intrinsic=true", track.point(2, c + DVec3::X), c - DVec3::Z, 1e-12);
    let d = (track.point(3, p0) - track.point(4, p0)).length();
    println!("(60,40,20) XYZ: intrinsic and extrinsic end {d:.3} m apart");
    assert!(d > 0.1, "intrinsic and extrinsic should differ");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn pathfile_moves_and_turns_with_and_without_movecenter() {
    // Translation by +x in the first second, then a quarter turn about z in the next.
    let seq = "# t x y z a1 a2 a3\n0 0 0 0 0 0 0\n1 1 0 0 0 0 0\n2 1 0 0 0 0 90\n";
    // Both at once, angles in radians.
    let both = "0 0 0 0 0 0 0\n1 1 0 0 0 0 1.5707963267948966\n";
    let dir = temp_files("path", &[("seq.txt", seq), ("both.txt", both)]);
    let m = motion(
        r#"<motion>
            <objreal ref="1"><begin mov="1" start="0"/>
                <mvpathfile id="1" duration="5"><file name="seq.txt"/><center x="0" y="0" z="0"/></mvpathfile></objreal>
            <objreal ref="2"><begin mov="1" start="0"/>
                <mvpathfile id="1" duration="5"><file name="seq.txt"/><center x="0" y="0" z="0"/><movecenter value="false"/></mvpathfile></objreal>
            <objreal ref="3"><begin mov="1" start="0"/>
                <mvpathfile id="1" duration="5" anglesunits="radians"><file name="both.txt" fields="7"/><center x="0.5" y="0" z="0"/></mvpathfile></objreal>
        </motion>"#,
    );
    let mut sys = MotionSystem::new(&m, &dir).expect("system");
    let p0 = DVec3::new(2.0, 0.0, 0.0);
    let rz = |deg: f64| hand_rot('Z', deg);
    let mut track = Track::default();
    let mut worst = [0.0f64; 3];
    run(&mut sys, &mut track, &mut Rng(99), 2.5, 0.03, |t, tr| {
        let (s, th) = (t.min(1.0), 90.0 * (t - 1.0).clamp(0.0, 1.0));
        // movecenter: the centre rides along to (s, 0, 0) and the body turns about it.
        let w1 = DVec3::new(s, 0.0, 0.0) + rz(th) * DVec3::new(2.0, 0.0, 0.0);
        // fixed centre: the translated body turns about the origin.
        let w2 = rz(th) * DVec3::new(2.0 + s, 0.0, 0.0);
        let w3 = DVec3::new(0.5 + s, 0.0, 0.0) + rz(90.0 * s) * DVec3::new(1.5, 0.0, 0.0);
        for (k, w) in [w1, w2, w3].into_iter().enumerate() {
            worst[k] = worst[k].max((tr.point(k as u32 + 1, p0) - w).length());
        }
    });
    println!("largest errors: movecenter {:.3e}, fixed centre {:.3e}, simultaneous {:.3e}", worst[0], worst[1], worst[2]);
    assert_close("movecenter=true at the end", track.point(1, p0), DVec3::new(1.0, 2.0, 0.0), 1e-12);
    assert_close("movecenter=false at the end", track.point(2, p0), DVec3::new(0.0, 3.0, 0.0), 1e-12);
    assert_close("simultaneous at the end", track.point(3, p0), DVec3::new(1.5, 1.5, 0.0), 1e-12);
    assert!(worst.iter().all(|&w| w < 1e-12), "{worst:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn pathfile_centre_stays_on_the_body_through_a_loop() {
    // The movement repeats (next = itself): the body goes +1 in x per pass while turning a
    // quarter about z about its centre, which keeps following it (DualSPHysics moves the
    // movement's own centre, and that survives the restart).
    let dir = temp_files("pathloop", &[("p.txt", "0 0 0 0 0 0 0\n1 1 0 0 0 0 90\n")]);
    let m = motion(
        r#"<motion><objreal ref="1"><begin mov="1" start="0"/>
            <mvpathfile id="1" duration="1" next="1"><file name="p.txt"/><center x="0" y="0" z="0"/></mvpathfile>
        </objreal></motion>"#,
    );
    let steps = |dts: &[f64]| {
        let mut sys = MotionSystem::new(&m, &dir).expect("system");
        let mut track = Track::default();
        let mut t = 0.0;
        for &dt in dts {
            track.apply(&sys.step(t, dt));
            t += dt;
        }
        assert_eq!(t, 2.0);
        (track.point(1, DVec3::X), track.point(1, DVec3::ZERO))
    };
    // Steps that land on the switch at t = 1: after two passes the centre is at (2,0,0) and
    // the body has turned 180°.
    let (body, centre) = steps(&[0.125; 16]);
    assert_close("body point after two passes", body, DVec3::new(1.0, 0.0, 0.0), 1e-12);
    assert_close("centre point after two passes", centre, DVec3::new(2.0, 0.0, 0.0), 1e-12);
    // A step [0.875, 1.125] across the switch: RotateXYZ of the second pass replaces the
    // step matrix, so the end of the first pass (0.875 → 1: 11.25° and 0.125 m) is lost,
    // while the centre has still moved on to (1,0,0) (DualSPHysics does the same).
    let mut dts = vec![0.125; 7];
    dts.push(0.25);
    dts.extend([0.125; 7]);
    let (body, _) = steps(&dts);
    let a = 78.75f64.to_radians();
    let at_0875 = DVec3::new(0.875 + a.cos(), a.sin(), 0.0);
    let want = DVec3::new(2.0, 0.0, 0.0) + hand_rot('Z', 90.0) * (at_0875 - DVec3::new(1.0, 0.0, 0.0));
    assert_close("body point with a step across the switch", body, want, 1e-12);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn rotadvfile_replaces_earlier_motion_of_the_step() {
    // DualSPHysics' RotateXYZ assigns the step matrix: an mvrect activated before it on the
    // same object is lost while the rotation runs (JMotionPos::RotateXYZ, PosMatrix =
    // prev_matrix). The rect alone moves the object 0.5 m in the first 0.5 s.
    let dir = temp_files("replace", &[("z.txt", "0 0 0 0\n1 0 0 0\n")]);
    let m = motion(
        r#"<motion><objreal ref="1"><begin mov="1" start="0"/><begin mov="2" start="0.5"/>
            <mvrect id="1" duration="1"><vel x="1" y="0" z="0"/></mvrect>
            <mvrotadvfile id="2" duration="1"><file name="z.txt"/><center x="0" y="0" z="0"/></mvrotadvfile>
        </objreal></motion>"#,
    );
    let mut sys = MotionSystem::new(&m, &dir).expect("system");
    let mut track = Track::default();
    let mut t = 0.0;
    for _ in 0..10 {
        track.apply(&sys.step(t, 0.1));
        t += 0.1;
    }
    assert_close("rect lost once the rotation is active", track.point(1, DVec3::ZERO), DVec3::new(0.5, 0.0, 0.0), 1e-12);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn rotadvfile_and_pathfile_parse_errors() {
    let err = |body: &str| {
        let xml = format!(r#"<motion><objreal ref="1"><begin mov="1" start="0"/>{body}</objreal></motion>"#);
        let doc = Document::parse(&xml, Path::new("test.xml")).expect("xml");
        let e = Motion::read(&mut Ctx::new("test.xml"), &doc.root).expect_err("should be refused").to_string();
        println!("{e}");
        e
    };
    let c = r#"<center x="0" y="0" z="0"/>"#;
    assert!(err(&format!(r#"<mvrotadvfile id="1" duration="1">{c}</mvrotadvfile>"#)).contains("<file name"));
    assert!(err(r#"<mvrotadvfile id="1" duration="1"><file name="a"/></mvrotadvfile>"#).contains("center"));
    assert!(err(r#"<mvpathfile id="1" duration="1"><file name="a"/></mvpathfile>"#).contains("center"));
    for bad in ["xyz", "XY", "XYZX", "XAZ", ""] {
        let e = err(&format!(r#"<mvrotadvfile id="1" duration="1"><file name="a"/>{c}<axes value="{bad}"/></mvrotadvfile>"#));
        assert!(e.contains("axes value"), "{bad}: {e}");
    }
    assert!(err(&format!(r#"<mvrotadvfile id="1" duration="1"><file name="a" fieldang1="-1" fieldang2="-1" fieldang3="-1"/>{c}</mvrotadvfile>"#)).contains("angle field"));
    assert!(err(&format!(r#"<mvpathfile id="1" duration="1"><file name="a" fields="6"/>{c}</mvpathfile>"#)).contains("fieldang3=6"));
    assert!(err(&format!(r#"<mvpathfile id="1" duration="1"><file name="a" fieldtime="7"/>{c}</mvpathfile>"#)).contains("fieldtime=7"));
    assert!(err(&format!(r#"<mvpathfile id="1" duration="1"><file name="a"/>{c}<movecenter value="maybe"/></mvpathfile>"#)).contains("boolean"));
    // Accepted: repeated axes (XXY passes CheckRotateAxes) and a path without position fields.
    let ok = motion(&format!(
        r#"<motion><objreal ref="1"><begin mov="1" start="0"/><mvpathfile id="1" duration="1"><file name="a" fieldx="-1" fieldy="-1" fieldz="-1"/>{c}<axes value="XXY"/></mvpathfile></objreal></motion>"#
    ));
    assert!(matches!(&ok.objects[0].movs[0].kind, crate::case::motion::MovKind::PathFile { axes: ['X', 'X', 'Y'], movecenter: true, intrinsic: false, fields: 7, .. }));
}
