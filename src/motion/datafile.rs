//! Data files: the motion tables (mvrectfile, mvrotfile, mvrotadvfile, mvpathfile) and the
//! time series of the parameters ViscoTime and DtFixedFile, text tables read the way
//! DualSPHysics' JReadDatafile reads them, and interpolated as JMotionMovActive::DfGetNewPos/
//! DfGetNewAng (and JDsViscoInput / JDsFixedDt, which interpolate the same way) do.
//!
//! JReadDatafile: lines starting with `#` are remarks; the separator is whichever of
//! whitespace (spaces and tabs, runs collapsed), `;` or `,` occurs most in the first 20
//! data lines, whitespace winning ties; values are read with atof, so `1.5,` in a
//! whitespace-separated file is 1.5. Where DualSPHysics would silently read a 0 (a field
//! without a number, such as an unmarked header line) or misalign columns (a row with too
//! many or too few values), rsph reports the file and line instead.

use std::ops::{Add, Mul, Sub};
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use glam::DVec3;

/// JMotionDataMov::LoadFilePos prefixes the case folder to a bare file name; rsph resolves
/// any relative name there (DualSPHysics takes `sub/file` relative to its working
/// directory, normally the case folder too).
pub fn resolve(dir: &Path, file: &str) -> PathBuf {
    let p = Path::new(file);
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        dir.join(p)
    }
}

/// The rows of a data file as numbers, with their 1-based line numbers.
fn read_rows(path: &Path) -> Result<Vec<(usize, Vec<f64>)>> {
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read data file {}", path.display()))?;
    let lines: Vec<(usize, &str)> = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .collect();
    let (mut ws, mut semi, mut comma) = (0usize, 0usize, 0usize);
    for (_, l) in lines.iter().take(20) {
        for c in l.chars() {
            match c {
                ' ' | '\t' => ws += 1,
                ';' => semi += 1,
                ',' => comma += 1,
                _ => {}
            }
        }
    }
    let sep: Option<char> = if ws >= semi && ws >= comma {
        None
    } else if semi >= comma {
        Some(';')
    } else {
        Some(',')
    };
    let mut rows = Vec::with_capacity(lines.len());
    for (n, l) in lines {
        let tokens: Vec<&str> = match sep {
            None => l.split_whitespace().collect(),
            Some(c) => {
                let mut t: Vec<&str> = l.split(c).collect();
                // A trailing separator leaves nothing to read (JReadDatafile moves to the next line).
                while t.last().is_some_and(|s| s.trim().is_empty()) {
                    t.pop();
                }
                t
            }
        };
        let mut vals = Vec::with_capacity(tokens.len());
        for tok in tokens {
            match atof(tok) {
                Some(v) => vals.push(v),
                None => bail!("{}:{n}: \"{}\" is not a number (mark remark lines with #)", path.display(), tok.trim()),
            }
        }
        rows.push((n, vals));
    }
    Ok(rows)
}

/// atof's reading: leading blanks, then the longest number prefix; `None` if there is none.
fn atof(s: &str) -> Option<f64> {
    let s = s.trim_start();
    let b = s.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let digits = |i: &mut usize| {
        let s0 = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - s0
    };
    let mut nd = digits(&mut i);
    if i < b.len() && b[i] == b'.' {
        i += 1;
        nd += digits(&mut i);
    }
    if nd == 0 {
        return None;
    }
    let mantissa_end = i;
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if digits(&mut j) > 0 {
            i = j;
        }
    }
    let end = if i > mantissa_end { i } else { mantissa_end };
    s[..end].parse().ok()
}

fn check_times(path: &Path, rows: &[(usize, Vec<f64>)], times: &[f64]) -> Result<()> {
    if times.len() < 2 {
        bail!("{}: a data table needs at least two times", path.display());
    }
    for k in 1..times.len() {
        if times[k] < times[k - 1] {
            bail!("{}:{}: time {} is before the previous one ({})", path.display(), rows[k].0, times[k], times[k - 1]);
        }
    }
    Ok(())
}

/// JMotionDataMov::LoadFilePos: `fields` values per row; time and x/y/z from the given
/// columns (a column of -1 leaves that coordinate 0).
pub fn read_positions(path: &Path, fields: i32, fieldtime: i32, fieldxyz: [i32; 3]) -> Result<(Vec<f64>, Vec<DVec3>)> {
    let (times, mut v) = read_triples(path, fields, fieldtime, &[fieldxyz])?;
    Ok((times, v.remove(0)))
}

/// `fields` values per row; the time and, per entry of `groups`, a triple from the given
/// columns (a column of -1 gives 0), as JMotionDataMov::LoadFilePos,
/// JMotionDataRotEuler::LoadFile3Ang (one group: the angles) and JMotionDataPath::
/// LoadPathFile (two: position, angles) read them. Returns one column of triples per group.
pub fn read_triples(path: &Path, fields: i32, fieldtime: i32, groups: &[[i32; 3]]) -> Result<(Vec<f64>, Vec<Vec<DVec3>>)> {
    let rows = read_rows(path)?;
    let mut times = Vec::with_capacity(rows.len());
    let mut out = vec![Vec::with_capacity(rows.len()); groups.len()];
    for (n, r) in &rows {
        if r.len() != fields as usize {
            bail!("{}:{n}: {} values, but fields={fields}", path.display(), r.len());
        }
        times.push(r[fieldtime as usize]);
        let c = |f: i32| if f >= 0 { r[f as usize] } else { 0.0 };
        for (g, o) in groups.iter().zip(&mut out) {
            o.push(DVec3::new(c(g[0]), c(g[1]), c(g[2])));
        }
    }
    check_times(path, &rows, &times)?;
    Ok((times, out))
}

/// Rows of `time value` (JMotionDataRotAxis::LoadFileAng: angles; JDsViscoInput,
/// JDsFixedDt: viscosity, dt in ms); `what` names the value in messages.
pub fn read_series(path: &Path, what: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    let rows = read_rows(path)?;
    let mut times = Vec::with_capacity(rows.len());
    let mut vals = Vec::with_capacity(rows.len());
    for (n, r) in &rows {
        if r.len() != 2 {
            bail!("{}:{n}: {} values, but this file has rows of time and {what}", path.display(), r.len());
        }
        times.push(r[0]);
        vals.push(r[1]);
    }
    check_times(path, &rows, &times)?;
    Ok((times, vals))
}

/// Linear interpolation at `t`, held at the first/last value outside the table
/// (DfGetNewPos: between the last time before t and the first time at or after it).
pub fn interp<T>(times: &[f64], vals: &[T], t: f64) -> T
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<f64, Output = T>,
{
    let i = times.partition_point(|&x| x < t);
    if i >= times.len() {
        return vals[times.len() - 1];
    }
    if i == 0 {
        return vals[0];
    }
    let f = (t - times[i - 1]) / (times[i] - times[i - 1]);
    vals[i - 1] + (vals[i] - vals[i - 1]) * f
}
