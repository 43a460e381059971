//! STL reader (ASCII and binary) for `drawfilestl`. Written by hand rather than with a crate:
//! the format is a dozen lines, and the available crates either panic on malformed input or
//! pull in a mesh library we do not need.

use std::path::Path;

use glam::DVec3;

pub type Tri = [DVec3; 3];

pub fn read_stl(path: &Path) -> Result<Vec<Tri>, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read STL file {}: {e}", path.display()))?;
    parse_stl(&bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Binary when the size matches the triangle count in the header (ASCII files may also start
/// with "solid", so the size is the reliable test).
///
/// A file that is neither (no ASCII facets, or not text) names the triangle count its binary
/// header claims, and an empty binary mesh is an error as an ASCII one is.
pub fn parse_stl(b: &[u8]) -> Result<Vec<Tri>, String> {
    let mut claim = None;
    if b.len() >= 84 {
        let n = u32::from_le_bytes([b[80], b[81], b[82], b[83]]) as usize;
        if n.checked_mul(50).and_then(|x| x.checked_add(84)) == Some(b.len()) {
            if n == 0 {
                return Err("binary STL with 0 triangles".into());
            }
            return Ok(parse_binary(&b[84..], n));
        }
        claim = Some(n);
    }
    let not_binary = |what: &str| match claim {
        Some(n) => format!("{what}, and not a binary STL either: its header claims {n} triangles ({} bytes) but the file has {} bytes", 84 + 50 * n as u64, b.len()),
        None => format!("{what}, and too short ({} bytes) for a binary STL", b.len()),
    };
    let text = std::str::from_utf8(b).map_err(|_| not_binary("not ASCII text"))?;
    parse_ascii(text).map_err(|e| if e == NO_FACETS { not_binary(NO_FACETS) } else { e })
}

const NO_FACETS: &str = "no facets found";

fn parse_binary(b: &[u8], n: usize) -> Vec<Tri> {
    let f = |o: usize| f32::from_le_bytes([b[o], b[o + 1], b[o + 2], b[o + 3]]) as f64;
    (0..n)
        .map(|t| {
            let o = t * 50 + 12;
            let v = |k: usize| DVec3::new(f(o + 12 * k), f(o + 12 * k + 4), f(o + 12 * k + 8));
            [v(0), v(1), v(2)]
        })
        .collect()
}

fn parse_ascii(text: &str) -> Result<Vec<Tri>, String> {
    let mut tris = Vec::new();
    let mut cur: Vec<DVec3> = Vec::with_capacity(3);
    for (ln, line) in text.lines().enumerate() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("vertex") => {
                let mut v = [0.0; 3];
                for c in &mut v {
                    *c = it
                        .next()
                        .and_then(|s| s.parse::<f64>().ok())
                        .ok_or_else(|| format!("line {}: bad vertex", ln + 1))?;
                }
                cur.push(DVec3::from_array(v));
            }
            Some("endloop") => {
                if cur.len() != 3 {
                    return Err(format!("line {}: a facet with {} vertices (STL facets have 3)", ln + 1, cur.len()));
                }
                tris.push([cur[0], cur[1], cur[2]]);
                cur.clear();
            }
            _ => {}
        }
    }
    if tris.is_empty() {
        return Err(NO_FACETS.into());
    }
    Ok(tris)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_and_binary_agree() {
        let ascii = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0.5\nendloop\nendfacet\nendsolid t\n";
        let a = parse_stl(ascii.as_bytes()).unwrap();
        let mut bin = vec![0u8; 80];
        bin.extend(1u32.to_le_bytes());
        bin.extend([0u8; 12]);
        for v in [[0f32, 0., 0.], [1., 0., 0.], [0., 1., 0.5]] {
            for c in v {
                bin.extend(c.to_le_bytes());
            }
        }
        bin.extend([0u8; 2]);
        let b = parse_stl(&bin).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn wrong_or_empty_binary_is_an_error_naming_the_claim() {
        let mut b = vec![b' '; 80];
        b.extend(1_000_000_000u32.to_le_bytes());
        let e = parse_stl(&b).unwrap_err();
        assert!(e.contains("claims 1000000000 triangles") && e.contains("84 bytes"), "{e}");
        let mut b = vec![0u8; 80];
        b.extend(0u32.to_le_bytes());
        assert_eq!(parse_stl(&b).unwrap_err(), "binary STL with 0 triangles");
        assert!(parse_stl(b"solid x\nendsolid x\n").unwrap_err().contains("too short"));
    }

    proptest::proptest! {
        #[test]
        fn random_bytes_never_panic(b in proptest::collection::vec(proptest::num::u8::ANY, 0..400)) {
            let _ = parse_stl(&b);
        }
        #[test]
        fn truncated_ascii_never_panics(cut in 0usize..150) {
            let ascii = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0.5\nendloop\nendfacet\nendsolid t\n";
            let _ = parse_stl(&ascii.as_bytes()[..cut.min(ascii.len())]);
        }
    }
}
