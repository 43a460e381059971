//! GenCase's draw modes on a solid box, against the real GenCase v5.4's output of probes of
//! our own (compat-tests/data/gencase_probes, README.md there): the default mode is solid and
//! `<resetdraw/>` returns to it; full, solid and face give GenCase's points in 2D; a 3D solid
//! box in solid mode, which rsph does not reproduce, is refused by name.

use std::path::PathBuf;

use rsph::io::partdata::PartData;

fn data() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/gencase_probes")
}

/// The case's particles as sorted (x, z, idp-kind) keys: positions to a nanometre, and
/// whether the particle is a boundary one.
fn points(pd: &PartData, nbound: u32) -> Vec<(i64, i64, i64, bool)> {
    let mut v: Vec<_> = (0..pd.npok()).map(|i| {
        let p = pd.pos[i];
        ((p[0] * 1e9).round() as i64, (p[1] * 1e9).round() as i64, (p[2] * 1e9).round() as i64, pd.idp[i] < nbound)
    }).collect();
    v.sort();
    v
}

#[test]
fn box_draw_modes_match_gencase() {
    let out = std::env::temp_dir().join(format!("rsph-drawmode-{}", std::process::id()));
    for (name, nbound) in [("U4", 147u32), ("U1", 95), ("U2", 52), ("RR", 95)] {
        let def = data().join(format!("{name}_Def.xml"));
        let gc = out.join(name);
        assert_eq!(compat_tests::rsph_cli(&["gencase", def.to_str().unwrap(), gc.to_str().unwrap()]), 0, "{name}");
        let ours = PartData::read(out.join(format!("{name}.bi4"))).unwrap();
        let theirs = PartData::read(data().join(format!("{name}.bi4"))).unwrap();
        let nb = theirs.idp.iter().filter(|&&i| i < nbound).count();
        println!("{name}: rsph {} particles, GenCase {} ({nb} boundary)", ours.npok(), theirs.npok());
        assert_eq!(nb, nbound as usize, "{name}: GenCase's boundary count");
        assert_eq!(points(&ours, nbound), points(&theirs, nbound), "{name}: rsph's points are GenCase's");
    }
    let (code, text) = compat_tests::rsph_exit(&["gencase", data().join("S3_Def.xml").to_str().unwrap(), out.join("S3").to_str().unwrap()]);
    println!("S3: exit {code}: {}", text.lines().last().unwrap_or(""));
    assert_ne!(code, 0, "a 3D solid box in solid mode is refused");
    assert!(text.contains("draw mode Solid in 3D") && text.contains("drawbox"), "the refusal names the command and the mode: {text}");
    let _ = std::fs::remove_dir_all(&out);
}

/// Spheres and cylinders in draw modes solid, full and face, 2D and 3D, against the real
/// GenCase (gencase_probes/round_solid: R = 4 dp; solid is the lattice points within R).
#[test]
fn round_shapes_draw_modes_match_gencase() {
    let dir = data().join("round_solid");
    for name in ["S3solid", "C3solid", "S2solid", "C2solid", "S3full", "S3face"] {
        let g = rsph::gencase::generate(&rsph::case::Case::load(&dir.join(format!("{name}_Def.xml"))).unwrap()).unwrap();
        let theirs = PartData::read(dir.join(format!("{name}.bi4"))).unwrap();
        let (ours, want) = (compat_tests::sorted_keys(&g.particles.pos), compat_tests::sorted_keys(&theirs.pos));
        println!("{name}: rsph {} points, GenCase {}", ours.len(), want.len());
        assert_eq!(ours, want, "{name}: rsph's points are GenCase's");
    }
}

/// A closed mesh with `autofill`, drawn in modes full, solid and face, 2D (AF*) and 3D (AG*),
/// against the real GenCase (gencase_probes/autofill: a hexagonal prism; GenCase gives the
/// surface and its inside in every mode, 111 points in 2D and 2,331 in 3D).
#[test]
fn mesh_autofill_ignores_draw_mode() {
    let dir = data().join("autofill");
    for (name, reference) in [("AFfull", "AFfull"), ("AFsolid", "AFsolid"), ("AFface", "AFface"), ("AGfull", "AGfull"), ("AGsolid", "AGfull"), ("AGface", "AGfull")] {
        let g = rsph::gencase::generate(&rsph::case::Case::load(&dir.join(format!("{name}_Def.xml"))).unwrap()).unwrap();
        let theirs = PartData::read(dir.join(format!("{reference}.bi4"))).unwrap();
        let log = std::fs::read_to_string(dir.join(format!("{name}.out"))).unwrap();
        assert!(log.contains(&format!("Total particles: {}", if theirs.npok() > 999 { format!("{},{:03}", theirs.npok() / 1000, theirs.npok() % 1000) } else { theirs.npok().to_string() })), "{name}: GenCase's count is {reference}'s");
        let (ours, want) = (compat_tests::sorted_keys(&g.particles.pos), compat_tests::sorted_keys(&theirs.pos));
        println!("{name}: rsph {} points, GenCase {}", ours.len(), want.len());
        assert_eq!(ours, want, "{name}: rsph's points are GenCase's");
    }
}
