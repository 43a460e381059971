//! `<special><savedt>`: `DtInfo.csv` (per interval: how many steps, and mean, min and max of
//! the dt and of its limits) and, with `alldt`, `DtAllInfo.csv` (every step's dt). What goes
//! in them, read off DualSPHysics v5.4's JDsSaveDt.cpp and JSphCpu::DtVariable (facts only):
//!
//! - each step's final dt evaluation (Symplectic: the corrector's) is recorded with the time
//!   at the start of the step, when start <= t <= finish (finish 0: no end);
//! - a row holds the steps of one interval `floor((t − start)/interval)` (interval: TimeOut by
//!   default); it also ends at every Part, so an interval that straddles a Part gives two rows;
//! - the columns: Time (the first step's), Values (steps), then mean/min/max of the final dt,
//!   dt1 and dt2 (CFL·sqrt(h/AceMax), CFL·h/(max(cs0, 10·VelMax) + h·ViscDtMax)) and dt3
//!   (DualSPHysics' flexible structures; rsph's multiphase viscous limit; DBL_MAX·CFL where
//!   there is none); with `fullinfo` those of AceMax, ViscDtMax, FlexStrucDtMax (0: rsph has
//!   no flexible structures) and VelMax. The mean is updated as mean = (mean·n + x)/(n + 1);
//! - numbers as `%20.12E`, `;`-separated, rows appended at each Part.
//!
//! One difference: with `fullinfo` DualSPHysics v5.4 writes the VelMax values under the
//! FlexStrucDtMax header and the FlexStrucDtMax values under VelMax's; rsph writes each under
//! its own header.

use std::path::{Path, PathBuf};

use anyhow::Result;

use super::csv::CsvAppender;
use super::format::fmt_e;
use crate::case::special::SaveDt;
use crate::solver::DtEval;

const HEAD: &str = "Time [s];Values;Dtf_mean [s];Dtf_min [s];Dtf_max [s];Dt1_mean [s];Dt1_min [s];Dt1_max [s];Dt2_mean [s];Dt2_min [s];Dt2_max [s];Dt3_mean [s];Dt3_min [s];Dt3_max [s]";
const HEAD_FULL: &str = ";AceMax_mean [m/s^2];AceMax_min [m/s^2];AceMax_max [m/s^2];ViscDtMax_mean;ViscDtMax_min;ViscDtMax_max;FlexStrucDtMax_mean;FlexStrucDtMax_min;FlexStrucDtMax_max;VelMax_mean [m/s];VelMax_min [m/s];VelMax_max [m/s]";
pub const FILE: &str = "DtInfo.csv";
pub const FILE_ALL: &str = "DtAllInfo.csv";

/// Mean, min and max of the values recorded in one row (dtf, dt1, dt2, dt3, AceMax,
/// ViscDtMax, FlexStrucDtMax, VelMax).
#[derive(Debug, Clone, Copy)]
struct Row {
    tini: f64,
    num: u32,
    stats: [[f64; 3]; 8],
}

impl Row {
    fn add(row: &mut Option<Row>, t: f64, v: [f64; 8]) {
        match row {
            None => *row = Some(Row { tini: t, num: 1, stats: v.map(|x| [x; 3]) }),
            Some(r) => {
                let n = f64::from(r.num);
                for (s, x) in r.stats.iter_mut().zip(v) {
                    s[0] = (s[0] * n + x) / (n + 1.0);
                    s[1] = s[1].min(x);
                    s[2] = s[2].max(x);
                }
                r.num += 1;
            }
        }
    }

    fn line(&self, full: bool) -> String {
        let mut l = format!("{};{}", fmt_e(self.tini, 20, 12), self.num);
        for s in &self.stats[..if full { 8 } else { 4 }] {
            for x in s {
                l.push(';');
                l.push_str(&fmt_e(*x, 20, 12));
            }
        }
        l
    }
}

#[derive(Debug)]
pub struct DtRecorder {
    start: f64,
    finish: f64,
    interval: f64,
    full: bool,
    comma: bool,
    last_interval: u64,
    open: Option<Row>,
    info: (PathBuf, CsvAppender),
    all: Option<(PathBuf, CsvAppender)>,
}

impl DtRecorder {
    /// `time_out`: the interval when the case gives none.
    pub fn new(cfg: &SaveDt, time_out: f64, outdir: &Path, comma: bool) -> DtRecorder {
        let head = if cfg.full_info { format!("{HEAD}{HEAD_FULL}") } else { HEAD.to_string() };
        DtRecorder {
            start: cfg.start,
            finish: cfg.finish.unwrap_or(f64::MAX),
            interval: cfg.interval.unwrap_or(time_out),
            full: cfg.full_info,
            comma,
            last_interval: 0,
            open: None,
            info: (outdir.join(FILE), CsvAppender::new(head)),
            all: cfg.all_dt.then(|| (outdir.join(FILE_ALL), CsvAppender::new("Time [s];Dtf [s]"))),
        }
    }

    /// Records the step that started at `t` (JDsSaveDt::AddValues).
    pub fn add(&mut self, t: f64, e: &DtEval) {
        if !(self.start <= t && t <= self.finish) {
            return;
        }
        let interval = ((t - self.start) / self.interval) as u64;
        if interval != self.last_interval {
            self.close_row();
        }
        self.last_interval = interval;
        let d = &e.dt;
        Row::add(&mut self.open, t, [d.dt, d.dt1, d.dt2, d.dt3, e.ace_max, e.visc_dt_max, 0.0, e.vel_max]);
        if let Some((_, a)) = &mut self.all {
            a.rows.push(format!("{};{}", fmt_e(t, 20, 12), fmt_e(d.dt, 20, 12)));
        }
    }

    fn close_row(&mut self) {
        if let Some(r) = self.open.take() {
            self.info.1.rows.push(r.line(self.full));
        }
    }

    /// At every Part and at the end: the open row is closed and everything is written.
    pub fn save_part(&mut self) -> Result<()> {
        self.close_row();
        self.info.1.flush(&self.info.0, self.comma)?;
        if let Some((path, a)) = &mut self.all {
            a.flush(path, self.comma)?;
        }
        Ok(())
    }

    /// The files written so far (for Run.out).
    pub fn files(&self) -> Vec<&'static str> {
        let written = |a: &CsvAppender| a.rows_written > 0;
        [(FILE, written(&self.info.1)), (FILE_ALL, self.all.as_ref().is_some_and(|a| written(&a.1)))].into_iter().filter(|f| f.1).map(|f| f.0).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::timestep::Dt;

    fn eval(dt: f64, vel: f64) -> DtEval {
        DtEval { dt: Dt { dt, raised_to_min: false, dt1: 2.0 * dt, dt2: dt, dt3: f64::MAX * 0.2, fixed_excess: 0.0 }, ace_max: 1.0, visc_dt_max: 0.5, vel_max: vel }
    }

    #[test]
    fn rows_per_interval_and_per_part() {
        let dir = std::env::temp_dir().join(format!("rsph-dtinfo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let cfg = SaveDt { start: 0.01, finish: Some(0.05), interval: Some(0.02), full_info: true, all_dt: true };
        let mut r = DtRecorder::new(&cfg, 0.1, &dir, false);
        // Before start, two steps in interval 0, one in 1, a Part, one more in 1, after finish.
        for (t, dt, v) in [(0.0, 1e-3, 0.0), (0.012, 1e-3, 1.0), (0.02, 3e-3, 3.0), (0.031, 2e-3, 2.0)] {
            r.add(t, &eval(dt, v));
        }
        r.save_part().unwrap();
        r.add(0.04, &eval(4e-3, 4.0));
        r.add(0.06, &eval(5e-3, 5.0));
        r.save_part().unwrap();
        let text = std::fs::read_to_string(dir.join(FILE)).unwrap();
        println!("{text}");
        let rows: Vec<Vec<&str>> = text.lines().skip(1).map(|l| l.split(';').map(str::trim).collect()).collect();
        assert_eq!(rows.len(), 3, "interval 0, interval 1 up to the Part, interval 1 after it");
        assert_eq!(text.lines().next().unwrap().split(';').count(), rows[0].len());
        assert_eq!(rows[0][..5], ["1.200000000000E-02", "2", "2.000000000000E-03", "1.000000000000E-03", "3.000000000000E-03"]);
        assert_eq!(rows[1][..3], ["3.100000000000E-02", "1", "2.000000000000E-03"]);
        assert_eq!(rows[2][..3], ["4.000000000000E-02", "1", "4.000000000000E-03"]);
        // dt1 = 2 dt; dt3 absent; VelMax (the last three columns) mean of 1 and 3.
        assert_eq!(rows[0][5], "4.000000000000E-03");
        assert_eq!(rows[0][11], "3.595386269725E+307");
        assert_eq!(rows[0][rows[0].len() - 3..], ["2.000000000000E+00", "1.000000000000E+00", "3.000000000000E+00"]);
        let all = std::fs::read_to_string(dir.join(FILE_ALL)).unwrap();
        assert_eq!(all.lines().count(), 1 + 4);
        assert_eq!(r.files(), [FILE, FILE_ALL]);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
