//! MeasureTool points files (spec §4.5), as in the DualSPHysics examples
//! (`CaseDambreak_PointsVelocity.txt`):
//! ```text
//! POINTSLIST            # begin / step / count
//! 0.754 0.31 0.02
//! 0 0 0.02
//! 1 1 3
//! POINTSENDLIST         # begin / step / end (inclusive, to within 1e-6 of a step)
//! 0.5 0 0.01
//! 0 0 0.01
//! 0.5 0 0.7
//! POINTS                # explicit x y z lines until the next keyword
//! 0.1 0 0.2
//! ```
//! `#` starts a comment anywhere on a line. Lists are expanded with z varying fastest, then y, then x,
//! as the real MeasureTool v5.4.266 orders its columns (checked under wine on 2 x 2 x 2 lists).
//! The transforms `MOVE`, `ROTATEAXIS` and `SCALE` are refused (not implemented).

use std::path::Path;

use anyhow::{bail, Context, Result};

/// A group of points as written in the file: elevation mode measures one surface height per group column.
#[derive(Debug, Clone, PartialEq)]
pub struct PointGroup {
    pub points: Vec<[f64; 3]>,
}

/// MeasureTool's `-pointsdef:` (points on the command line) as the text of the equivalent
/// points file: `pt=x:y:z` (consecutive ones form one POINTS group),
/// `ptls[x=x0:dx:nx,y=...,z=...]` (POINTSLIST) and `ptels[x=x0:dx:xf,...]` (POINTSENDLIST),
/// separated by commas.
pub fn pointsdef_text(def: &str) -> Result<String> {
    let mut out = String::new();
    let mut rest = def.trim();
    let mut in_points = false;
    while !rest.is_empty() {
        rest = rest.trim_start_matches(',').trim_start();
        if rest.is_empty() {
            break;
        }
        let lower = rest.to_ascii_lowercase();
        if let Some(v) = lower.strip_prefix("pt=") {
            let end = v.find(',').unwrap_or(v.len());
            let xyz: Vec<&str> = rest[3..3 + end].split(':').collect();
            if xyz.len() != 3 {
                bail!("-pointsdef: pt={} needs x:y:z", &rest[3..3 + end]);
            }
            if !in_points {
                out.push_str("POINTS\n");
                in_points = true;
            }
            out.push_str(&format!("{} {} {}\n", xyz[0], xyz[1], xyz[2]));
            rest = &rest[3 + end..];
            continue;
        }
        let (key, n) = if lower.starts_with("ptls[") {
            ("POINTSLIST", 5)
        } else if lower.starts_with("ptels[") {
            ("POINTSENDLIST", 6)
        } else {
            bail!("-pointsdef: {rest:?} is not pt=, ptls[...] or ptels[...]");
        };
        let close = rest.find(']').ok_or_else(|| anyhow::anyhow!("-pointsdef: {rest:?} has no closing ]"))?;
        // An axis left out is one point at 0.
        let mut axes = [if key == "POINTSLIST" { ["0", "0", "1"] } else { ["0"; 3] }; 3];
        for item in rest[n..close].split(',').map(str::trim).filter(|t| !t.is_empty()) {
            let (ax, vals) = item.split_once('=').ok_or_else(|| anyhow::anyhow!("-pointsdef: {item:?} is not x=a:b:c"))?;
            let k = match ax.trim().to_ascii_lowercase().as_str() {
                "x" => 0,
                "y" => 1,
                "z" => 2,
                a => bail!("-pointsdef: unknown axis {a:?}"),
            };
            let v: Vec<&str> = vals.split(':').collect();
            if v.len() != 3 {
                bail!("-pointsdef: {item:?} needs three values a:b:c");
            }
            axes[k] = [v[0], v[1], v[2]];
        }
        // The file form: a line of begins, one of steps, one of counts (or ends).
        out.push_str(&format!("{key}\n"));
        for row in 0..3 {
            out.push_str(&format!("{} {} {}\n", axes[0][row], axes[1][row], axes[2][row]));
        }
        in_points = false;
        rest = &rest[close + 1..];
    }
    Ok(out)
}

/// Reads a points file: every point, in file order, plus the groups they came from.
pub fn read_points(path: &Path) -> Result<Vec<PointGroup>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read points file {}", path.display()))?;
    parse_points(&text).with_context(|| format!("points file {}", path.display()))
}

/// Most points a file may define (lists expanded): 10^7 points are 240 MB, and a count or a
/// step mistyped by some orders of magnitude must be an error, not an allocation of terabytes.
pub const MAX_POINTS: usize = 10_000_000;

pub fn parse_points(text: &str) -> Result<Vec<PointGroup>> {
    // Tokens per line, comments removed.
    let lines: Vec<(usize, Vec<&str>)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            (
                i + 1,
                l.split('#')
                    .next()
                    .unwrap_or("")
                    .split_whitespace()
                    .collect::<Vec<_>>(),
            )
        })
        .filter(|(_, t)| !t.is_empty())
        .collect();
    let mut groups = Vec::new();
    // Points of the lists so far (explicit ones are bounded by the text).
    let mut total = 0usize;
    let mut i = 0;
    let triple = |k: usize| -> Result<[f64; 3]> {
        let (ln, t) = lines.get(k).ok_or_else(|| {
            anyhow::anyhow!("unexpected end of file: a line of three numbers is missing")
        })?;
        if t.len() != 3 {
            bail!("line {ln}: expected three numbers, found {:?}", t.join(" "));
        }
        let mut v = [0.0; 3];
        for (c, s) in t.iter().enumerate() {
            v[c] = s
                .parse()
                .with_context(|| format!("line {ln}: {s:?} is not a number"))?;
        }
        Ok(v)
    };
    while i < lines.len() {
        let (ln, t) = &lines[i];
        let key = t[0].to_ascii_uppercase();
        match key.as_str() {
            "POINTS" => {
                i += 1;
                let mut pts = Vec::new();
                while i < lines.len() && lines[i].1[0].parse::<f64>().is_ok() {
                    pts.push(triple(i)?);
                    i += 1;
                }
                groups.push(PointGroup { points: pts });
            }
            "POINTSLIST" | "POINTSENDLIST" => {
                let begin = triple(i + 1)?;
                let step = triple(i + 2)?;
                let third = triple(i + 3)?;
                i += 4;
                let count: [usize; 3] = if key == "POINTSLIST" {
                    let mut c = [0usize; 3];
                    for k in 0..3 {
                        if third[k] < 0.0 || third[k].fract() != 0.0 {
                            bail!(
                                "line {ln}: POINTSLIST counts must be whole numbers, found {:?}",
                                third
                            );
                        }
                        c[k] = third[k] as usize;
                    }
                    c
                } else {
                    let mut c = [1usize; 3];
                    for k in 0..3 {
                        if step[k] != 0.0 {
                            let n = ((third[k] - begin[k]) / step[k] + 1e-6).floor();
                            if !(n >= 0.0) {
                                bail!("line {ln}: POINTSENDLIST end {:?} is not reached from {:?} with step {:?}", third, begin, step);
                            }
                            // Saturates: an absurd count is caught by the total below.
                            c[k] = (n.min(MAX_POINTS as f64) as usize) + 1;
                        }
                    }
                    c
                };
                // In f64: counts of 1e12 multiply beyond usize.
                let n = count.iter().map(|&c| c as f64).product::<f64>();
                if n + total as f64 > MAX_POINTS as f64 {
                    bail!("line {ln}: {key} expands to {n:e} points; a points file may define at most {MAX_POINTS} points");
                }
                total += n as usize;
                let mut pts = Vec::with_capacity(n as usize);
                for cx in 0..count[0] {
                    for cy in 0..count[1] {
                        for cz in 0..count[2] {
                            let n = [cx, cy, cz];
                            pts.push(std::array::from_fn(|k| begin[k] + step[k] * n[k] as f64));
                        }
                    }
                }
                groups.push(PointGroup { points: pts });
            }
            "MOVE" | "ROTATEAXIS" | "SCALE" => {
                bail!("line {ln}: unsupported: points transform {key}")
            }
            _ => bail!(
                "line {ln}: unknown keyword {:?} (POINTS, POINTSLIST, POINTSENDLIST)",
                t[0]
            ),
        }
    }
    if groups.iter().all(|g| g.points.is_empty()) {
        bail!("no points defined");
    }
    Ok(groups)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pointsdef_is_the_points_file() {
        let t = pointsdef_text("ptls[x=5:1:3,y=0:0:1,z=0.2:0.001:1000]").unwrap();
        assert_eq!(t, "POINTSLIST\n5 0 0.2\n1 0 0.001\n3 1 1000\n");
        let g = parse_points(&pointsdef_text("pt=1:0:2,pt=3:0:4,ptels[x=0:0.5:1,z=0:0:0]").unwrap()).unwrap();
        assert_eq!(g.len(), 2);
        assert_eq!(g[0].points, [[1.0, 0.0, 2.0], [3.0, 0.0, 4.0]]);
        assert_eq!(g[1].points.len(), 3);
        assert!(pointsdef_text("pt=1:2").is_err() && pointsdef_text("box[x=1]").is_err());
    }

    #[test]
    fn real_example_file() {
        let t = "POINTSLIST \n0.754 0.31 0.02\n0 0 0.02\n1 1 3\n\n#\"POINTSLIST\"\n#BeginX BeginY BeginZ\n#StepX StepY StepZ\n#CountX CountY CountZ";
        let g = parse_points(t).unwrap();
        assert_eq!(g.len(), 1);
        let z: Vec<f64> = g[0].points.iter().map(|p| p[2]).collect();
        assert_eq!(z, [0.02, 0.04, 0.06]);
        assert!(g[0].points.iter().all(|p| p[0] == 0.754 && p[1] == 0.31));
    }

    #[test]
    fn endlist_points_and_comments() {
        let t = "POINTSLIST #\n0.5 0 0.7\n0.5 0 0.01\n1   1 70\nPOINTSENDLIST\n0 0 0\n0.1 0 0.5\n0.3 0 1 # end\nPOINTS\n1 2 3\n4 5 6\n";
        let g = parse_points(t).unwrap();
        assert_eq!(g[0].points.len(), 70);
        assert_eq!(g[1].points.len(), 4 * 3);
        // z varies fastest (MeasureTool's order): 3 z values per x.
        assert_eq!(g[1].points[1], [0.0, 0.0, 0.5]);
        assert_eq!(g[1].points[3], [0.1, 0.0, 0.0]);
        assert_eq!(g[1].points[4][2], 0.5);
        assert_eq!(g[2].points, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        assert!(parse_points("POINTS\n1 2\n").is_err());
        assert!(parse_points("MOVE 1 2 3\n").is_err());
    }

    #[test]
    fn absurd_counts_are_errors_not_allocations() {
        for t in [
            "POINTSLIST\n0 0 0\n1 1 1\n1e12 1 1\n",
            "POINTSLIST\n0 0 0\n1 1 1\n1e308 1e308 1e308\n",
            "POINTSENDLIST\n0 0 0\n1e-300 1 1\n1 0 0\n",
            "POINTSENDLIST\n0 0 0\n1e-300 1 1\n1e300 0 0\n",
            "POINTSENDLIST\n-inf 0 0\n1 1 1\ninf 0 0\n",
            // Under the limit one by one, over it together.
            &"POINTSLIST\n0 0 0\n1 1 1\n1000 1000 6\n".repeat(2),
        ] {
            let e = format!("{:#}", parse_points(t).expect_err(t));
            assert!(e.contains("points"), "{t}: {e}");
        }
        assert_eq!(parse_points("POINTSLIST\n0 0 0\n1 1 1\n1000 100 10\n").unwrap()[0].points.len(), 1_000_000);
    }
}
