//! A CSV table as named numeric columns, for `rsph plot`.
//!
//! Reads what DualSPHysics and its users write: gauge CSVs (`time [s];swlx [m];...`), MeasureTool
//! CSVs (point-position lines ` ;PosX [m]:;0.8;...` before the `Part;Time [s];Press_0 [Pa]` header),
//! `RunPARTs.csv` (integers with thousands commas `21,001`, a `#` footer), comma-separated analytic
//! profiles with `#` comment lines, and experiment files separated by tabs or spaces, with or without
//! a header (a `#` comment line with one name per column serves as header).
//!
//! Rules:
//! - lines starting with `#` are comments; blank lines are skipped;
//! - the separator is read off the last non-comment line (a data row): `;`, else tab, else `,`,
//!   else runs of spaces;
//! - a data row is a line whose first field is a number; the header is the last non-comment line
//!   before the first data row (earlier ones, such as MeasureTool's positions or a citation, are
//!   skipped), else the last comment line before it if that splits into as many names as the rows
//!   have fields, else the columns are named `column 1`, `column 2`, ...;
//! - every data row has as many fields as the first (a trailing separator is ignored); a row with
//!   another count, or a non-comment line without a number first after the data started, is an error
//!   naming `file:line`; a field that is not a number becomes an error naming `file:line` when its
//!   column is used.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

#[derive(Debug, Clone)]
pub struct Table {
    /// Where the table came from (used in messages).
    pub origin: String,
    pub names: Vec<String>,
    /// `rows[r][c]`; a field that is not a number is NaN and noted in `bad`.
    pub rows: Vec<Vec<f64>>,
    /// 1-based line number of each row.
    pub lines: Vec<usize>,
    /// First non-numeric field of each column: (line, text).
    bad: Vec<Option<(usize, String)>>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Sep {
    Char(char),
    Spaces,
}

fn split(line: &str, sep: Sep) -> Vec<&str> {
    let mut f: Vec<&str> = match sep {
        Sep::Char(c) => line.split(c).map(str::trim).collect(),
        Sep::Spaces => line.split_whitespace().collect(),
    };
    while f.len() > 1 && f.last().is_some_and(|s| s.is_empty()) {
        f.pop();
    }
    f
}

/// A number as DualSPHysics writes it: plain, exponent, or an integer with thousands commas
/// (`21,001` in RunPARTs.csv; only where `,` is not the separator).
fn number(s: &str, sep: Sep) -> Option<f64> {
    if let Ok(v) = s.parse::<f64>() {
        return Some(v);
    }
    if sep == Sep::Char(',') || !s.contains(',') {
        return None;
    }
    let digits = s.strip_prefix('-').unwrap_or(s);
    let groups: Vec<&str> = digits.split(',').collect();
    let ok = !groups[0].is_empty()
        && groups[0].len() <= 3
        && !groups[0].starts_with('0')
        && groups[0].bytes().all(|b| b.is_ascii_digit())
        && groups[1..].iter().all(|g| g.len() == 3 && g.bytes().all(|b| b.is_ascii_digit()));
    if !ok {
        return None;
    }
    s.replace(',', "").parse().ok()
}

fn is_comment(line: &str) -> bool {
    line.trim_start().starts_with('#')
}

/// Reads a table from a file (bytes that are not UTF-8 are replaced, as in old experiment files).
pub fn read_table(path: &Path) -> Result<Table> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    parse_table(&String::from_utf8_lossy(&bytes), &path.display().to_string())
}

/// Parses the text of a table; `origin` names it in errors (`origin:line: ...`).
pub fn parse_table(text: &str, origin: &str) -> Result<Table> {
    let lines: Vec<&str> = text.lines().collect();
    let Some(last) = lines.iter().rev().find(|l| !l.trim().is_empty() && !is_comment(l)) else {
        bail!("{origin}: no data (only blank or # comment lines)");
    };
    let sep = if last.contains(';') {
        Sep::Char(';')
    } else if last.contains('\t') {
        Sep::Char('\t')
    } else if last.contains(',') {
        Sep::Char(',')
    } else {
        Sep::Spaces
    };
    let mut header: Option<Vec<String>> = None;
    let mut comment_header: Option<Vec<String>> = None;
    let mut t = Table {
        origin: origin.to_string(),
        names: Vec::new(),
        rows: Vec::new(),
        lines: Vec::new(),
        bad: Vec::new(),
    };
    let mut width = 0;
    for (i, raw) in lines.iter().enumerate() {
        let ln = i + 1;
        if raw.trim().is_empty() {
            continue;
        }
        if is_comment(raw) {
            if t.rows.is_empty() {
                let body = raw.trim_start().trim_start_matches('#');
                comment_header = Some(split(body, sep).iter().map(|s| s.to_string()).collect());
            }
            continue;
        }
        let f = split(raw, sep);
        let first = f.first().and_then(|s| number(s, sep));
        if t.rows.is_empty() {
            if first.is_none() {
                header = Some(f.iter().map(|s| s.to_string()).collect());
                comment_header = None;
                continue;
            }
            width = f.len();
            t.bad = vec![None; width];
        } else if first.is_none() {
            bail!("{origin}:{ln}: expected a data row (a number first), found {:?}", raw.trim());
        }
        if f.len() != width {
            bail!("{origin}:{ln}: {} fields, the data rows before have {width} ({:?})", f.len(), raw.trim());
        }
        let row = f
            .iter()
            .enumerate()
            .map(|(c, s)| {
                number(s, sep).unwrap_or_else(|| {
                    if t.bad[c].is_none() {
                        t.bad[c] = Some((ln, s.to_string()));
                    }
                    f64::NAN
                })
            })
            .collect();
        t.rows.push(row);
        t.lines.push(ln);
    }
    if t.rows.is_empty() {
        bail!("{origin}: no data rows (a data row starts with a number)");
    }
    let names = match (header, comment_header) {
        (Some(h), _) => h,
        (None, Some(h)) if h.len() == width && sep != Sep::Spaces => h,
        _ => Vec::new(),
    };
    t.names = (0..width)
        .map(|c| match names.get(c) {
            Some(n) if !n.is_empty() => n.clone(),
            _ => format!("column {}", c + 1),
        })
        .collect();
    Ok(t)
}

/// A header name without its units: `swlz [m]` → `swlz`, `Time (s)` → `Time`.
pub fn bare_name(name: &str) -> &str {
    let cut = name.find([' ', '[', '(']).unwrap_or(name.len());
    let b = name[..cut].trim();
    if b.is_empty() {
        name.trim()
    } else {
        b
    }
}

impl Table {
    /// A column by 1-based index (`3`) or by name, case-insensitive: the whole header name
    /// (`swlz [m]`), the name without units (`swlz`), else a unique substring (`Coord_z` by `z`).
    pub fn column(&self, sel: &str) -> Result<usize> {
        let sel = sel.trim();
        if let Ok(i) = sel.parse::<usize>() {
            if i >= 1 && i <= self.names.len() {
                return Ok(i - 1);
            }
            bail!("{}: column {i} out of range 1..={} ({})", self.origin, self.names.len(), self.names.join(", "));
        }
        let lo = sel.to_lowercase();
        let find = |f: &dyn Fn(&str) -> bool| -> Vec<usize> {
            (0..self.names.len()).filter(|&c| f(&self.names[c].to_lowercase())).collect()
        };
        for hits in [
            find(&|n| n == lo),
            find(&|n| bare_name(n) == lo),
            find(&|n| n.contains(&lo)),
        ] {
            match hits.len() {
                0 => continue,
                1 => return Ok(hits[0]),
                _ => bail!(
                    "{}: {sel:?} matches several columns: {}",
                    self.origin,
                    hits.iter().map(|&c| self.names[c].as_str()).collect::<Vec<_>>().join(", ")
                ),
            }
        }
        bail!("{}: no column {sel:?} (columns: {})", self.origin, self.names.join(", "))
    }

    /// The values of a column; an error naming `file:line` if one of them is not a number.
    pub fn values(&self, c: usize) -> Result<Vec<f64>> {
        if let Some((ln, s)) = &self.bad[c] {
            bail!("{}:{ln}: column {:?}: {s:?} is not a number", self.origin, self.names[c]);
        }
        Ok(self.rows.iter().map(|r| r[c]).collect())
    }

    /// The column plotted against when none is named: the first whose name starts with `time`,
    /// else the first.
    pub fn default_x(&self) -> usize {
        self.names
            .iter()
            .position(|n| n.trim().to_lowercase().starts_with("time"))
            .unwrap_or(0)
    }

    /// The columns plotted when none is named: every numeric column other than `x` and a `Part`
    /// counter that takes more than one value (a gauge's fixed position is left out); all of
    /// them if none varies.
    pub fn default_ys(&self, x: usize) -> Vec<usize> {
        let cand: Vec<usize> = (0..self.names.len())
            .filter(|&c| c != x && self.bad[c].is_none() && !bare_name(&self.names[c]).eq_ignore_ascii_case("part"))
            .collect();
        let varying: Vec<usize> = cand
            .iter()
            .copied()
            .filter(|&c| {
                let v0 = self.rows[0][c];
                self.rows.iter().any(|r| r[c] != v0)
            })
            .collect();
        if varying.is_empty() {
            cand
        } else {
            varying
        }
    }

    /// The rows whose column `c` holds the value nearest to `v` (`@time=5` picks the rows of the
    /// output time 5.000062).
    pub fn filter_nearest(&self, c: usize, v: f64) -> Result<Table> {
        let vals = self.values(c)?;
        let best = vals
            .iter()
            .copied()
            .filter(|x| x.is_finite())
            .min_by(|a, b| (a - v).abs().total_cmp(&(b - v).abs()))
            .with_context(|| format!("{}: column {:?} has no finite value", self.origin, self.names[c]))?;
        let keep: Vec<usize> = (0..vals.len()).filter(|&r| vals[r] == best).collect();
        Ok(Table {
            origin: self.origin.clone(),
            names: self.names.clone(),
            rows: keep.iter().map(|&r| self.rows[r].clone()).collect(),
            lines: keep.iter().map(|&r| self.lines[r]).collect(),
            bad: self.bad.clone(),
        })
    }
}

/// Gauge CSVs (`Gauges*.csv`) in a run folder and in its subfolders one level down (DualSPHysics
/// writes them in the run folder; post-processing folders such as `post/` hold copies), sorted.
pub fn gauge_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let visit = |d: &Path, out: &mut Vec<PathBuf>| -> Result<Vec<PathBuf>> {
        let mut sub = Vec::new();
        for e in std::fs::read_dir(d).with_context(|| format!("reading folder {}", d.display()))? {
            let p = e?.path();
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            if p.is_dir() {
                sub.push(p);
            } else if name.starts_with("Gauges") && name.ends_with(".csv") {
                out.push(p);
            }
        }
        Ok(sub)
    };
    for s in visit(dir, &mut out)? {
        if s.file_name().is_some_and(|n| n != "data") {
            visit(&s, &mut out)?;
        }
    }
    out.sort();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dualsphysics_gauge_csv() {
        let t = parse_table("time [s];swlx [m];swly [m];swlz [m]\n0.000000;0.2;0;2.00691\n0.010016;0.2;0;2.00688\n", "g.csv")
            .unwrap();
        assert_eq!(t.names, ["time [s]", "swlx [m]", "swly [m]", "swlz [m]"]);
        assert_eq!(t.rows.len(), 2);
        assert_eq!(t.values(3).unwrap(), [2.00691, 2.00688]);
        assert_eq!(t.lines, [2, 3]);
        assert_eq!(t.column("swlz").unwrap(), 3);
        assert_eq!(t.column("SWLZ [m]").unwrap(), 3);
        assert_eq!(t.column("time").unwrap(), 0);
        assert_eq!(t.column("2").unwrap(), 1);
        assert!(t.column("5").is_err());
        assert!(t.column("swl").unwrap_err().to_string().contains("several"));
        assert!(t.column("press").unwrap_err().to_string().contains("no column"));
        assert_eq!(t.default_x(), 0);
        assert_eq!(t.default_ys(0), [3], "swlx and swly do not vary");
    }

    #[test]
    fn measuretool_csv_with_position_lines() {
        let s = " ;PosX [m]:;0.8779;0.8779\n ;PosZ [m]:;0.02;0.04\nPart;Time [s];Press_0 [Pa];Press_1 [Pa]\n0;0;0;0\n1;0.05;10.5;-3e2\n";
        let t = parse_table(s, "p.csv").unwrap();
        assert_eq!(t.names, ["Part", "Time [s]", "Press_0 [Pa]", "Press_1 [Pa]"]);
        assert_eq!(t.default_x(), 1);
        assert_eq!(t.default_ys(1), [2, 3], "Part is not plotted");
        assert_eq!(t.values(3).unwrap(), [0.0, -300.0]);
    }

    #[test]
    fn comma_tab_space_and_comment_headers() {
        let a = parse_table("# formula u = g/(2nu) z(H-z), H=1\nz_m,u_t0.25s,u_steady\n0.0,0,0\n0.025,0.01,0.012\n", "a.csv").unwrap();
        assert_eq!(a.names, ["z_m", "u_t0.25s", "u_steady"]);
        assert_eq!(a.values(2).unwrap(), [0.0, 0.012]);
        // a citation line, then a tab-separated header (bytes not UTF-8 are tolerated upstream)
        let b = parse_table("S. Koshizuka and Y. Oka, 1996.\ntime\tXmax(tip_dam)\n0.092\t1.128\n0.19\t1.244\n", "e.txt").unwrap();
        assert_eq!(b.names, ["time", "Xmax(tip_dam)"]);
        assert_eq!(b.column("xmax").unwrap(), 1);
        // tab-separated with the names in a comment line
        let c = parse_table("# Time (s)\tH1 (m)\tH2 (m)\n0.0\t0.1\t0.2\n0.001\t0.1\t0.3\n", "w.dat").unwrap();
        assert_eq!(c.names, ["Time (s)", "H1 (m)", "H2 (m)"]);
        assert_eq!(c.column("h2").unwrap(), 2);
        // spaces, no header: the comment does not split into one name per column
        let d = parse_table("# columns: T = t*sqrt(2g/a) [-]   Z = x/a [-]\n0.0     1.000\n0.381   1.111\n# --- B\n0.5 2\n", "m.txt")
            .unwrap();
        assert_eq!(d.names, ["column 1", "column 2"]);
        assert_eq!(d.values(1).unwrap(), [1.0, 1.111, 2.0]);
    }

    #[test]
    fn runparts_thousands_and_footer() {
        let s = "Part;TimeStep [s];NpSave;MemCPU [MiB]\n0;0;21,001;3.36\n1;0.01;-1,234,567;3.45;\n# NpSave: saved particles\n";
        let t = parse_table(s, "RunPARTs.csv").unwrap();
        assert_eq!(t.values(2).unwrap(), [21001.0, -1234567.0]);
        assert_eq!(t.rows[1].len(), 4, "trailing separator ignored");
        assert!(number("0,500", Sep::Char(';')).is_none(), "not a thousands group");
        assert!(number("1,25", Sep::Char(';')).is_none());
    }

    #[test]
    fn bad_input_names_file_and_line() {
        let e = parse_table("time;a\n0;1\n0.1;2;3\n", "x.csv").unwrap_err().to_string();
        assert!(e.starts_with("x.csv:3:"), "{e}");
        let e = parse_table("time;a\n0;1\nfoo;2\n", "x.csv").unwrap_err().to_string();
        assert!(e.starts_with("x.csv:3:"), "{e}");
        let t = parse_table("time;a;b\n0;1;1\n0.1;oops;2\n", "x.csv").unwrap();
        let e = t.values(1).unwrap_err().to_string();
        assert!(e.starts_with("x.csv:3:") && e.contains("oops"), "{e}");
        assert_eq!(t.values(2).unwrap(), [1.0, 2.0]);
        assert_eq!(t.default_ys(0), [2], "a column with text is not a default");
        assert!(parse_table("# only\n\n", "e.csv").unwrap_err().to_string().contains("e.csv"));
        assert!(parse_table("a;b\nc;d\n", "h.csv").unwrap_err().to_string().contains("no data rows"));
    }

    #[test]
    fn nearest_value_filter() {
        let t = parse_table("Time [s];z;u\n1.0002;0.1;1\n1.0002;0.2;2\n5.00006;0.1;3\n5.00006;0.2;4\n", "v.csv").unwrap();
        let f = t.filter_nearest(0, 5.0).unwrap();
        assert_eq!(f.values(2).unwrap(), [3.0, 4.0]);
        assert_eq!(f.lines, [4, 5]);
    }
}
