//! Parameters that follow a table of values against time, as DualSPHysics v5.4 reads them:
//! `ViscoTime` (JDsViscoInput: Visco for each step, from the time at its start, in single
//! precision) and `DtFixedFile` (JDsFixedDt: the dt of each step, the table in milliseconds).
//! Both hold the first value before the table and the last after it, interpolate linearly in
//! between, and take two rows at the same time as a jump (the later row from that time on).

use std::path::{Path, PathBuf};

use anyhow::Result;

use crate::motion::datafile::read_series;

#[derive(Debug, Clone)]
pub struct TimeTable {
    pub file: PathBuf,
    times: Vec<f64>,
    values: Vec<f64>,
    times32: Vec<f32>,
    values32: Vec<f32>,
}

/// Where `t` falls: `Ok(k)`, on row k's value; `Err(k)`, between rows k−1 and k.
fn locate<T: PartialOrd + Copy>(times: &[T], t: T) -> Result<usize, usize> {
    let i = times.partition_point(|&x| x < t);
    if i == 0 {
        Ok(0)
    } else if i == times.len() {
        Ok(i - 1)
    } else if times[i] <= t {
        Ok(i)
    } else {
        Err(i)
    }
}

impl TimeTable {
    /// Reads `time value` rows (JReadDatafile's format); `what` names the value in errors.
    pub fn load(path: &Path, what: &str) -> Result<TimeTable> {
        let (times, values) = read_series(path, what)?;
        let times32 = times.iter().map(|&x| x as f32).collect();
        let values32 = values.iter().map(|&x| x as f32).collect();
        Ok(TimeTable { file: path.to_path_buf(), times, values, times32, values32 })
    }

    /// The value at `t` (JDsFixedDt::GetDt's arithmetic, in double precision).
    pub fn at(&self, t: f64) -> f64 {
        let (ts, vs) = (&self.times, &self.values);
        match locate(ts, t) {
            Ok(k) => vs[k],
            Err(k) => (t - ts[k - 1]) / (ts[k] - ts[k - 1]) * (vs[k] - vs[k - 1]) + vs[k - 1],
        }
    }

    /// The value at `t` as JDsViscoInput::GetVisco computes it: table and time in single
    /// precision, the interpolation factor in double.
    pub fn at_f32(&self, t: f64) -> f32 {
        let (ts, vs, t) = (&self.times32, &self.values32, t as f32);
        match locate(ts, t) {
            Ok(k) => vs[k],
            Err(k) => {
                let f = f64::from(t - ts[k - 1]) / f64::from(ts[k] - ts[k - 1]);
                (f * f64::from(vs[k] - vs[k - 1]) + f64::from(vs[k - 1])) as f32
            }
        }
    }
}

/// `DtFixed` (one value, s) or `DtFixedFile` (a table in ms).
#[derive(Debug, Clone)]
pub enum FixedDt {
    Value(f64),
    Table(TimeTable),
}

impl FixedDt {
    /// The dt of the step that starts at `t`, s.
    pub fn at(&self, t: f64) -> f64 {
        match self {
            FixedDt::Value(v) => *v,
            FixedDt::Table(tb) => tb.at(t) / 1000.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> TimeTable {
        let dir = std::env::temp_dir().join(format!("rsph-timetable-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("t.txt");
        std::fs::write(&p, text).unwrap();
        TimeTable::load(&p, "value").unwrap()
    }

    #[test]
    fn holds_interpolates_and_jumps() {
        // The DtFixedFile example of DualSPHysics (others/ExternalDtFile), in ms.
        let t = table("#time(s),dt(msec)\n 0.00 0.025\n 0.50 0.025\n 0.55 0.012\n 0.75 0.012\n 0.75 0.020\n 1.00 0.020\n");
        let d = FixedDt::Table(t.clone());
        assert_eq!(d.at(-1.0), 0.025 / 1000.0);
        assert_eq!(d.at(0.3), 0.025 / 1000.0);
        let mid = d.at(0.525);
        println!("dt at 0.525 s: {mid:e} (halfway between 2.5e-5 and 1.2e-5)");
        assert!((mid - 1.85e-5).abs() < 1e-15);
        // At the jump's time the first of the two rows, just after it the second.
        assert_eq!(d.at(0.75), 0.012 / 1000.0);
        assert_eq!(d.at(0.7500001), 0.020 / 1000.0);
        assert_eq!(d.at(5.0), 0.020 / 1000.0);
        assert_eq!(FixedDt::Value(1e-4).at(3.0), 1e-4);
        // Single precision (ViscoTime) follows the same rows.
        let v = table("0 0.001\n0.665 0.001\n0.68 6\n1.2 6\n1.21 0.001\n");
        assert_eq!(v.at_f32(0.1), 0.001);
        assert_eq!(v.at_f32(0.9), 6.0);
        let m = v.at_f32(0.6725);
        println!("visco at 0.6725 s: {m} (halfway, 3.0005)");
        assert!((m - 3.0005).abs() < 1e-4);
        assert_eq!(v.at_f32(2.0), 0.001);
    }

    #[test]
    fn a_table_needs_two_rows() {
        let dir = std::env::temp_dir().join(format!("rsph-timetable1-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("one.txt");
        std::fs::write(&p, "0 0.1\n").unwrap();
        let e = TimeTable::load(&p, "dt").unwrap_err().to_string();
        println!("{e}");
        assert!(e.contains("one.txt") && e.contains("two times"));
    }
}
