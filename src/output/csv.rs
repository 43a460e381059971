//! `Run.csv` and `RunPARTs.csv` with DualSPHysics' exact headers (spec §4.2; checked against
//! the real files in refdata/dsph-runs).

use super::format::{g, kint};

/// `-csvsep:1`: DualSPHysics' JSaveCsv2 writes `;` and, in comma mode, swaps `;` and `,` in
/// every text it adds (spec §4.7).
pub fn with_separator(text: &str, comma: bool) -> std::borrow::Cow<'_, str> {
    if !comma {
        return text.into();
    }
    text.chars().map(|c| match c {
        ';' => ',',
        ',' => ';',
        c => c,
    }).collect::<String>().into()
}

/// A CSV file of the run folder written in pieces: rows are queued, then appended in one write
/// and a flush (so a crash leaves whole lines), the header first and the file truncated on the
/// first write of the run. The gauge CSVs and SaveDt's files are written this way.
#[derive(Debug, Clone)]
pub struct CsvAppender {
    head: String,
    pub rows: Vec<String>,
    /// Rows written so far.
    pub rows_written: u64,
}

impl CsvAppender {
    pub fn new(head: impl Into<String>) -> CsvAppender {
        CsvAppender { head: head.into(), rows: Vec::new(), rows_written: 0 }
    }

    /// Appends the queued rows to `path`, with the run's field separator.
    pub fn flush(&mut self, path: &std::path::Path, comma: bool) -> anyhow::Result<()> {
        use anyhow::Context as _;
        use std::io::Write as _;
        if self.rows.is_empty() {
            return Ok(());
        }
        let started = self.rows_written > 0;
        let mut text = String::new();
        if !started {
            text.push_str(&self.head);
            text.push('\n');
        }
        for r in &self.rows {
            text.push_str(r);
            text.push('\n');
        }
        let mut f = if started { std::fs::OpenOptions::new().append(true).open(path) } else { std::fs::File::create(path) }
            .with_context(|| format!("opening {}", path.display()))?;
        let before = f.metadata().map(|m| m.len()).unwrap_or(0);
        // One write of whole lines, flushed to the disk before the Part that follows it counts
        // as written: after a kill or a power cut the file ends at a Part's last line. A write
        // that fails part way (a full disk) is cut back to the lines before it.
        if let Err(e) = f.write_all(with_separator(&text, comma).as_bytes()).and_then(|_| f.sync_data()) {
            let _ = f.set_len(before).and_then(|_| f.sync_data());
            return Err(e).with_context(|| format!("writing {}", path.display()));
        }
        self.rows_written += self.rows.len() as u64;
        self.rows.clear();
        Ok(())
    }
}

pub const RUN_CSV_HEADER: &str = "#RunName;Rcode-VersionInfo;DateTime;Np;TSimul;TSeg;TTotal;MemCpu;MemGpu;MemGpuCells;Steps;GPIPS;PhysicalTime;PartFiles;PartsOut;MaxParticles;MaxCells;Hardware;RunMode;Configuration;Nbound;Nfixed;Dp;H;PartsOutRho;PartsOutVel;VA-Init;NL-Limits;NL-MakeSort;NL-SortData;NL-OutCheck;CF-PreForces;CF-PreMDBC;CF-Forces;SU-Shifting;SU-ComputeStep;SU-Floating;SU-Motion;SU-Periodic;SU-ResizeNp;SU-SavePart;SU-Chrono;SU-Moorings;SU-InOut;SU-Gauges;SU-FlexStruc";

pub const PARTS_CSV_HEADER: &str = "Part;TimeStep [s];Steps;DTsMin;PartRuntime [s];NpSave;NpSim;NpNew;NpOut;NctSim;NpAlloc [X];NctAlloc [X];SimRuntime [s];NpbSim;NpfSim;NpNormal;NpOutPos;NpOutRho;NpOutMov;DtMin [s];DtMax [s];MemCPU [MiB];MemGPU [MiB];MemGPU_Cells [MiB];NpAlloc;NctAlloc";

pub const PARTS_CSV_FOOTER: &str = "
# Part:  Number of output file with particles data.
# TimeStep [s]:  Physical time of simulation.
# Steps:  Number of calculation steps since the previous PART.
# DTsMin:  Number of times the Dt is updated with the minimum allowed value (can be 2 times per step when Symplectic is used).
# PartRuntime [s]:  Runtime of last PART simulation.
# NpSave:  Number of selected particles to save.
# NpSim:  Number of particles used in simulation (normal + periodic particles).
# NpNew:  Number of new fluid particles created by inlet conditions since the previous PART.
# NpOut:  Number of excluded fluid particles since the previous PART.
# NctSim:  Number of cells used in simulation for particle search.
# NpAlloc [X]:  Over-allocation memory for particles NpAlloc/NpSim.
# NctAlloc [X]:  Over-allocation memory for cells NctAlloc/NctSim.
# SimRuntime [s]:  Total runtime of simulation (initialisation tasks not included).
# NpbSim:  Number of fixed and moving particles (includes periodic particles).
# NpfSim:  Number of fluid and floating particles (includes periodic particles).
# NpNormal:  Total number of particles without periodic particles.
# NpOutPos:  Number of excluded particles due to invalid position.
# NpOutRho:  Number of excluded particles due to invalid density.
# NpOutMov:  Number of excluded particles due to invalid movement.
# DtMin [s]:  Minimum value of Dt since the previous PART.
# DtMax [s]:  Maximum value of Dt since the previous PART.
# MemCPU [MiB]:  Current CPU memory allocated (only includes the most memory intensive objects).
# MemGPU [MiB]:  Current GPU memory allocated (only includes the most memory intensive objects).
# MemGPU_Cells [MiB]:  Current GPU memory allocated for cells according to NctAlloc.
# NpAlloc:  Number of supported particles with memory allocated.
# NctAlloc:  Number of supported cells with memory allocated.
";

/// One row of RunPARTs.csv.
#[derive(Debug, Clone, Default)]
pub struct PartRow {
    pub part: u32,
    pub time: f64,
    pub steps: u64,
    pub dts_min: u64,
    pub part_runtime: f64,
    pub np: u64,
    pub nout: u64,
    pub nct: u64,
    pub nct_alloc: u64,
    pub sim_runtime: f64,
    pub npb: u64,
    pub npf: u64,
    pub out_pos: u64,
    pub out_rho: u64,
    pub out_mov: u64,
    pub dt_min: f64,
    pub dt_max: f64,
    pub mem_cpu: u64,
}

impl PartRow {
    pub fn line(&self) -> String {
        let mib = self.mem_cpu as f64 / (1024.0 * 1024.0);
        let nct_x = if self.nct > 0 { self.nct_alloc as f64 / self.nct as f64 } else { 0.0 };
        format!(
            "{};{};{};{};{:.6};{};{};0;{};{};1.000000;{:.6};{:.6};{};{};{};{};{};{};{};{};{:.6};0.000000;0.000000;{};{}",
            self.part,
            g(self.time, 16),
            self.steps,
            self.dts_min,
            self.part_runtime,
            kint(self.np),
            kint(self.np),
            self.nout,
            kint(self.nct),
            nct_x,
            self.sim_runtime,
            kint(self.npb),
            kint(self.npf),
            kint(self.np),
            self.out_pos,
            self.out_rho,
            self.out_mov,
            g(self.dt_min, 16),
            g(self.dt_max, 16),
            mib,
            kint(self.np),
            kint(self.nct_alloc),
        )
    }
}

/// The one data row of Run.csv.
#[derive(Debug, Clone, Default)]
pub struct RunRow {
    pub run_name: String,
    pub version: String,
    pub date: String,
    pub np: u64,
    pub t_simul: f64,
    pub t_total: f64,
    pub mem_cpu: u64,
    pub steps: u64,
    /// Giga particle interactions per second (only with -svpips).
    pub gpips: Option<f64>,
    pub physical_time: f64,
    pub part_files: u64,
    pub parts_out: u64,
    pub max_particles: u64,
    pub max_cells: u64,
    pub run_mode: String,
    pub configuration: String,
    pub nbound: u64,
    pub nfixed: u64,
    pub dp: f64,
    pub h: f64,
    pub out_rho: u64,
    pub out_mov: u64,
    /// NL-MakeSort (cells), CF-PreForces, CF-Forces, SU-ComputeStep, SU-SavePart.
    pub timers: [f64; 5],
}

impl RunRow {
    pub fn csv(&self) -> String {
        let tseg = if self.physical_time > 0.0 { self.t_simul / self.physical_time } else { 0.0 };
        let [cells, pre, forces, step, save] = self.timers;
        let timers = [0.0, 0.0, cells, 0.0, 0.0, pre, 0.0, forces, 0.0, step, 0.0, 0.0, 0.0, 0.0, save, 0.0, 0.0, 0.0, 0.0, 0.0];
        let t: Vec<String> = timers.iter().map(|&x| g(x, 6)).collect();
        format!(
            "{RUN_CSV_HEADER}\n{};{};{};{};{:.6};{:.6};{:.6};{};0;0;{};{};{:.6};{};{};{};{};CPU;{};{};{};{};{:.6};{:.6};{};{};{}\n",
            self.run_name,
            self.version,
            self.date,
            kint(self.np),
            self.t_simul,
            tseg,
            self.t_total,
            kint(self.mem_cpu),
            kint(self.steps),
            self.gpips.map(|v| g(v, 6)).unwrap_or_default(),
            self.physical_time,
            self.part_files,
            self.parts_out,
            kint(self.max_particles),
            kint(self.max_cells),
            self.run_mode,
            self.configuration,
            kint(self.nbound),
            kint(self.nfixed),
            self.dp,
            self.h,
            self.out_rho,
            self.out_mov,
            t.join(";")
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comma_mode_swaps_the_separators() {
        assert_eq!(with_separator("a;b,c", true), "a,b;c");
        assert_eq!(with_separator("a;b,c", false), "a;b,c");
    }

    fn real(name: &str) -> Option<String> {
        let p = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/refdata/dsph-runs/dambreak2d_val_dp001/run")).join(name);
        std::fs::read_to_string(&p).ok().or_else(|| {
            eprintln!("skipping: {} is absent", p.display());
            None
        })
    }

    #[test]
    fn headers_equal_the_real_files() {
        if let Some(s) = real("Run.csv") {
            assert_eq!(s.lines().next().unwrap_or(""), RUN_CSV_HEADER);
        }
        if let Some(s) = real("RunPARTs.csv") {
            assert_eq!(s.lines().next().unwrap_or(""), PARTS_CSV_HEADER);
            let footer_start = s.find("\n\n# Part:").map(|i| i + 1).unwrap_or(0);
            assert_eq!(&s[footer_start..], PARTS_CSV_FOOTER, "RunPARTs.csv footer");
            // Row 1 formatted by us from the real numbers, field by field.
            let real_row = s.lines().nth(2).unwrap_or("");
            let r = PartRow {
                part: 1,
                time: 0.01001556962139224,
                steps: 314,
                part_runtime: 5.741405,
                np: 21001,
                nct: 2664,
                nct_alloc: 22720,
                sim_runtime: 5.741406,
                npb: 1001,
                npf: 20000,
                dt_min: 3.184961309074749e-05,
                dt_max: 3.200766358153149e-05,
                mem_cpu: (3.449244f64 * 1048576.0).round() as u64,
                ..Default::default()
            };
            let ours = r.line();
            let (a, b): (Vec<&str>, Vec<&str>) = (ours.split(';').collect(), real_row.split(';').collect());
            assert_eq!(a.len(), b.len(), "{ours}\n{real_row}");
            for (k, (x, y)) in a.iter().zip(&b).enumerate() {
                // Over-allocation columns differ by design (rsph allocates exactly).
                if [10, 24].contains(&k) {
                    continue;
                }
                assert_eq!(x, y, "column {k}: ours {x} real {y}");
            }
        }
    }
}
