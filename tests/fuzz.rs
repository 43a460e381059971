//! Mutation fuzzing of the parsers that read user files: the case XML (and the case built from
//! it), expressions, bi4 files, STL and VTK meshes, MeasureTool points files and plot CSVs.
//!
//! The fuzzer is written here rather than taken from a crate: cargo-fuzz/libFuzzer need the
//! nightly toolchain, which CI cannot fetch, and bolero's stable engine only feeds random bytes,
//! which never get past a magic string such as `#FileJBD ` or `<case>`. So each target starts
//! from real seed files and mutates them (bit flips, chunk edits, splices, boundary numbers,
//! huge little-endian counts, bi4-aware field edits, dictionary tokens) and adds generated hostile
//! inputs (nesting 10^5 deep, headers claiming 10^9 triangles or 10^12 particles).
//!
//! Every input runs under `catch_unwind` and a clock: a panic or an input slower than 2 s is a
//! failure, reported with the target, the RNG seed and the input saved under the temp folder. A
//! single allocation over 1 GiB (or 2 GiB live on the fuzzing thread) aborts the process from the
//! global allocator below; each input is written to disk before it runs, so the file named on
//! the target's "current input" line then holds it (as after a stack overflow).
//!
//! `RSPH_FUZZ_SECS` (default 5) is the budget per target, `RSPH_FUZZ_SEED` fixes the RNG seed
//! (otherwise taken from the clock and printed). Inputs that once failed live in
//! `tests/fuzz-regressions/`, named `<target>-<what>` (`<target>-err-<what>` when the parser
//! must reject them); `regressions_replay` runs each of them.
//!
//! Run: `cargo test --release --test fuzz`. The per-target summary lines are written straight
//! to stderr, so they show without `--nocapture`.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::{Cell, RefCell};
use std::io::{Seek, SeekFrom, Write};
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use rsph::case::expr::{self, Vars};
use rsph::case::xml::Document;
use rsph::case::Case;
use rsph::gencase::{stl, vtkmesh};
use rsph::io::bi4::{self, Array, ArrayData, Item, Value};
use rsph::io::partdata::{self, PartData, PartHead, PartHeader, PartInfo, PartOut};
use rsph::plot::series;
use rsph::post::points;

// ------------------------------------------------------------------------------------------------
// Allocation guard

/// A single allocation above this aborts the test process (a parser trusting a length field).
const SINGLE_LIMIT: usize = 1 << 30;
/// Bytes live on a fuzzing thread beyond what it held when the input started.
const LIVE_LIMIT: usize = 2 << 30;
/// Wall time above which one input is a failure.
const HANG: Duration = Duration::from_secs(2);

struct Guard;

#[global_allocator]
static GLOBAL: Guard = Guard;

/// Size of the allocation that tripped the guard (0 while none did); also stops a second report.
static TRIPPED: AtomicUsize = AtomicUsize::new(0);

// All const-initialised Copy cells: reading them from the allocator allocates nothing.
thread_local! {
    /// Largest single allocation on this thread since the last `reset_peak`.
    static PEAK: Cell<usize> = const { Cell::new(0) };
    /// Bytes allocated minus bytes freed on this thread.
    static LIVE: Cell<usize> = const { Cell::new(0) };
    /// `LIVE` when the current input started.
    static LIVE_BASE: Cell<usize> = const { Cell::new(0) };
    /// Target being fuzzed on this thread ("" when none): named in the abort message.
    static TARGET: Cell<&'static str> = const { Cell::new("") };
    /// Set while an input runs: the panic hook stays quiet and records the panic instead.
    static FUZZING: Cell<bool> = const { Cell::new(false) };
    static LAST_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

fn note_alloc(size: usize) {
    if size > SINGLE_LIMIT {
        trip(size, b" bytes in one allocation (limit 1 GiB)");
    }
    let _ = PEAK.try_with(|p| {
        if size > p.get() {
            p.set(size)
        }
    });
    let _ = LIVE.try_with(|l| {
        let live = l.get().wrapping_add(size);
        l.set(live);
        let base = LIVE_BASE.try_with(Cell::get).unwrap_or(0);
        if !TARGET.try_with(Cell::get).unwrap_or("").is_empty() && live.saturating_sub(base) > LIVE_LIMIT {
            trip(live - base, b" bytes live for one input (limit 2 GiB)");
        }
    });
}

fn note_free(size: usize) {
    let _ = LIVE.try_with(|l| l.set(l.get().saturating_sub(size)));
}

/// Writes a fixed message (no formatting, no allocation) to stderr and aborts.
fn trip(size: usize, what: &[u8]) -> ! {
    if TRIPPED.swap(size, Ordering::SeqCst) == 0 {
        let mut buf = [0u8; 400];
        let mut n = 0;
        let mut put = |b: &[u8]| {
            let k = b.len().min(buf.len() - n);
            buf[n..n + k].copy_from_slice(&b[..k]);
            n += k;
        };
        put(b"\nfuzz: aborting: an input asked for ");
        let mut digits = [0u8; 20];
        let (mut v, mut d) = (size, digits.len());
        loop {
            d -= 1;
            digits[d] = b'0' + (v % 10) as u8;
            v /= 10;
            if v == 0 {
                break;
            }
        }
        put(&digits[d..]);
        put(what);
        let name = TARGET.try_with(Cell::get).unwrap_or("");
        if name.is_empty() {
            put(b" (in a test that is not fuzzing)\n");
        } else {
            put(b"; target `");
            put(name.as_bytes());
            put(b"`: the input is in the file on its \"current input\" line above\n");
        }
        write_stderr_raw(&buf[..n]);
    }
    std::process::abort()
}

#[cfg(unix)]
fn write_stderr_raw(b: &[u8]) {
    use std::os::fd::FromRawFd;
    // fd 2 as a File, never closed: a plain write(2), no lock and no buffer.
    let mut f = std::mem::ManuallyDrop::new(unsafe { std::fs::File::from_raw_fd(2) });
    let _ = f.write_all(b);
}

#[cfg(not(unix))]
fn write_stderr_raw(_: &[u8]) {}

unsafe impl GlobalAlloc for Guard {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        note_alloc(l.size());
        System.alloc(l)
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        note_alloc(l.size());
        System.alloc_zeroed(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        note_free(l.size());
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        note_free(l.size());
        note_alloc(new);
        System.realloc(p, l, new)
    }
}

fn reset_peak() {
    PEAK.with(|p| p.set(0));
}

fn peak() -> usize {
    PEAK.with(Cell::get)
}

// ------------------------------------------------------------------------------------------------
// Quiet panic hook, shared by the tests running in parallel

type Hook = Arc<dyn Fn(&panic::PanicHookInfo<'_>) + Sync + Send + 'static>;

/// (tests inside a `Quiet`, the hook that was installed before the first one).
static HOOK: Mutex<(usize, Option<Hook>)> = Mutex::new((0, None));

/// While alive, panics on threads that are running a fuzz input are recorded, not printed;
/// panics elsewhere go to the original hook. The last one to drop puts the original back.
struct Quiet;

impl Quiet {
    fn new() -> Quiet {
        let mut h = HOOK.lock().unwrap_or_else(|e| e.into_inner());
        if h.0 == 0 {
            let orig: Hook = Arc::from(panic::take_hook());
            let o = orig.clone();
            panic::set_hook(Box::new(move |info| {
                if FUZZING.with(Cell::get) {
                    let at = info.location().map(|l| format!("{}:{}:{}", l.file(), l.line(), l.column())).unwrap_or_default();
                    let msg = payload_text(info.payload());
                    // A panic inside core/std (a bad slice index) names the std line: add the
                    // first frame of this repository's code.
                    let bt = std::backtrace::Backtrace::force_capture().to_string();
                    let ours = bt.lines().map(str::trim).find(|l| l.starts_with("at ") && l.contains("src/") && !l.contains("/rustc/") && !l.contains("/.cargo/"));
                    let via = ours.map(|l| format!(" (via {})", &l[3..])).unwrap_or_default();
                    LAST_PANIC.with(|p| *p.borrow_mut() = Some(format!("panicked at {at}{via}: {msg}")));
                } else {
                    o(info)
                }
            }));
            h.1 = Some(orig);
        }
        h.0 += 1;
        Quiet
    }
}

impl Drop for Quiet {
    fn drop(&mut self) {
        if std::thread::panicking() {
            // The hook cannot be changed now; the filter stays and passes other threads' panics on.
            return;
        }
        let mut h = HOOK.lock().unwrap_or_else(|e| e.into_inner());
        h.0 -= 1;
        if h.0 == 0 {
            if let Some(orig) = h.1.take() {
                let _ = panic::take_hook();
                panic::set_hook(Box::new(move |info| orig(info)));
            }
        }
    }
}

fn payload_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-text panic payload)".into()
    }
}

// ------------------------------------------------------------------------------------------------
// RNG (splitmix64)

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
    fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }
    fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
    /// A size skewed to small values, up to `max`.
    fn size(&mut self, max: usize) -> usize {
        let bits = self.below(usize::BITS as usize - max.leading_zeros() as usize + 1);
        (self.next() as usize & ((1usize << bits) - 1)).min(max)
    }
}

fn fnv(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3))
}

// ------------------------------------------------------------------------------------------------
// Targets

type RunFn = fn(&[u8], &Path) -> Result<(), String>;

struct Target {
    /// Also the prefix of its files in tests/fuzz-regressions/.
    name: &'static str,
    /// Extension of the current-input file (vtkio picks its parser by it).
    ext: &'static str,
    seeds: fn() -> Vec<(String, Vec<u8>)>,
    dict: &'static [&'static str],
    /// Hostile inputs built from scratch.
    generate: fn(&mut Rng) -> (String, Vec<u8>),
    /// A format-aware mutation, when there is one.
    special: Option<fn(&mut Rng, &mut Vec<u8>) -> &'static str>,
    /// Runs the parser on the input (`path` holds the same bytes). `Err` is a clean rejection.
    run: RunFn,
}

const TARGETS: &[Target] = &[
    Target { name: "xml", ext: "xml", seeds: seeds_xml, dict: DICT_XML, generate: gen_xml, special: None, run: run_xml },
    Target { name: "expr", ext: "txt", seeds: seeds_expr, dict: DICT_EXPR, generate: gen_expr, special: None, run: run_expr },
    Target { name: "bi4", ext: "bi4", seeds: seeds_bi4, dict: DICT_BI4, generate: gen_bi4, special: Some(mutate_bi4), run: run_bi4 },
    Target { name: "stl", ext: "stl", seeds: seeds_stl, dict: DICT_STL, generate: gen_stl, special: None, run: run_stl },
    Target { name: "vtk", ext: "vtk", seeds: seeds_vtk, dict: DICT_VTK, generate: gen_vtk, special: None, run: run_vtk },
    Target { name: "points", ext: "txt", seeds: seeds_points, dict: DICT_POINTS, generate: gen_points, special: None, run: run_points },
    Target { name: "csv", ext: "csv", seeds: seeds_csv, dict: DICT_CSV, generate: gen_csv, special: None, run: run_csv },
];

fn target(name: &str) -> &'static Target {
    TARGETS.iter().find(|t| t.name == name).unwrap_or_else(|| panic!("no fuzz target {name:?}"))
}

fn text(b: &[u8]) -> std::borrow::Cow<'_, str> {
    String::from_utf8_lossy(b)
}

/// The case file's path: a folder that does not exist, so files a case names are never found.
fn case_path() -> PathBuf {
    std::env::temp_dir().join("rsph-fuzz-no-such-dir").join("Fuzz_Def.xml")
}

fn run_xml(b: &[u8], _: &Path) -> Result<(), String> {
    let doc = Document::parse(&text(b), &case_path()).map_err(|e| e.to_string())?;
    Case::from_document(doc).map(drop).map_err(|e| e.to_string())
}

fn fuzz_vars() -> Vars {
    let mut v = Vars::new();
    for (n, x) in [("Dp", 0.02), ("a", 3.0), ("b", 4.0), ("x1", 1.0), ("x2", 2.0), ("Gravity_z", -9.81)] {
        v.set(n, x).unwrap();
    }
    v.set("CaseName", "Dambreak").unwrap();
    v
}

fn run_expr(b: &[u8], _: &Path) -> Result<(), String> {
    let s = text(b);
    let vars = fuzz_vars();
    let _ = expr::eval(&s, &vars);
    let _ = expr::eval_attr_num(&s, &Vars::new());
    let _ = expr::eval_attr_num(&s, &vars);
    let _ = expr::substitute_text(&s, &vars);
    expr::eval(&s, &Vars::new()).map(drop).map_err(|e| e.to_string())
}

fn run_bi4(b: &[u8], path: &Path) -> Result<(), String> {
    let f = bi4::read_bytes(b, None).map_err(|e| e.to_string())?;
    let r = match f.code.as_str() {
        partdata::CODE_PART => PartData::from_file(f, "<fuzz>").map(drop),
        partdata::CODE_HEAD => PartHead::read(path).map(drop),
        partdata::CODE_INFO => PartInfo::read(path).map(drop),
        partdata::CODE_OUT => PartOut::read(path).map(drop),
        _ => Ok(()),
    };
    r.map_err(|e| e.to_string())
}

fn run_stl(b: &[u8], _: &Path) -> Result<(), String> {
    stl::parse_stl(b).map(drop)
}

fn run_vtk(_: &[u8], path: &Path) -> Result<(), String> {
    vtkmesh::read_vtk_mesh(path).map(drop)
}

fn run_points(b: &[u8], _: &Path) -> Result<(), String> {
    points::parse_points(&text(b)).map(drop).map_err(|e| format!("{e:#}"))
}

fn run_csv(b: &[u8], _: &Path) -> Result<(), String> {
    let t = series::parse_table(&text(b), "fuzz.csv").map_err(|e| format!("{e:#}"))?;
    // What `rsph plot` does next with a table.
    let x = t.default_x();
    for c in t.default_ys(x) {
        let _ = t.values(c);
    }
    let _ = t.column("1");
    Ok(())
}

// ------------------------------------------------------------------------------------------------
// Seeds

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Repository files (relative paths) that exist; a missing one is skipped.
fn files(paths: &[&str]) -> Vec<(String, Vec<u8>)> {
    paths.iter().filter_map(|p| std::fs::read(repo().join(p)).ok().map(|b| (p.to_string(), b))).collect()
}

/// The first `n` lines of a repository file.
fn head(path: &str, n: usize) -> Option<(String, Vec<u8>)> {
    let t = std::fs::read_to_string(repo().join(path)).ok()?;
    let s: String = t.lines().take(n).map(|l| format!("{l}\n")).collect();
    Some((format!("{path} (first {n} lines)"), s.into_bytes()))
}

fn mem(name: &str, b: impl Into<Vec<u8>>) -> (String, Vec<u8>) {
    (name.to_string(), b.into())
}

const SMALL_CASE: &str = r##"<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="#0.01*2">
                <pointmin x="-0.05" y="0" z="-0.05" />
                <pointmax x="1.05" y="0" z="1.05" />
            </definition>
            <commands>
                <list name="wall">
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="#L" y="2" z="0.1" />
                    </drawbox>
                </list>
                <mainlist>
                    <newvar L="1" H="#L/2" name="'box'" />
                    <newvarcte k="#pow(2,3)" />
                    <setvar L="#L*1" />
                    <setshapemode>actual | dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <runlist name="wall" />
                    <move x="#k/100" y="0" z="0" />
                    <rotate ang="15" x="0" y="1" z="0" />
                    <matrixreset />
                    <setmkfluid mk="0" />
                    <drawbox if="#L>0">
                        <boxfill>solid</boxfill>
                        <point x="0.1" y="-1" z="0.1" />
                        <size x="0.4" y="2" z="#H" />
                    </drawbox>
                    <drawcylinder radius="0.1">
                        <point x="0.5" y="0" z="0.5" />
                        <point x="0.5" y="0" z="0.8" />
                    </drawcylinder>
                    <drawfilestl file="[name].stl" />
                    <fillbox x="0.2" y="0" z="0.2">
                        <modefill>void</modefill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="1" />
                    </fillbox>
                    <shapeout file="Box" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvrot id="1" duration="1" anglesx="0" ang="90">
                    <axisp1 x="0" y="0" z="0" />
                    <axisp2 x="0" y="1" z="0" />
                </mvrot>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <initialize>
                <velocity mkfluid="0"><direction x="1" y="0" z="0" /><velocity v="1" /></velocity>
            </initialize>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="TimeMax" value="#1.5" />
            <parameter key="TimeOut" value="0.01" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="#RhopOutMin" value="700" />
            <simulationdomain>
                <posmin x="default" y="default" z="default - 10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
"##;

fn seeds_xml() -> Vec<(String, Vec<u8>)> {
    let mut v = Vec::new();
    for dir in ["xml-cases", "compat-tests/data"] {
        let Ok(rd) = std::fs::read_dir(repo().join(dir)) else { continue };
        let mut subs: Vec<PathBuf> = rd.flatten().map(|e| e.path()).filter(|p| p.is_dir()).collect();
        subs.sort();
        for sub in subs {
            let Ok(rd) = std::fs::read_dir(&sub) else { continue };
            let mut xs: Vec<PathBuf> = rd.flatten().map(|e| e.path()).filter(|p| p.to_string_lossy().ends_with("_Def.xml")).collect();
            xs.sort();
            for x in xs {
                if let Ok(b) = std::fs::read(&x) {
                    v.push((x.strip_prefix(repo()).unwrap_or(&x).display().to_string(), b));
                }
            }
        }
    }
    v.push(mem("small synthetic case", SMALL_CASE));
    v.push(mem("minimal", "<case><casedef/><execution/></case>"));
    v
}

const DICT_XML: &[&str] = &[
    "<", ">", "</", "/>", "=\"", "\"", "'", "&amp;", "&lt;", "&#x10FFFF;", "&#0;", "&bogus;", "<!--", "-->", "<![CDATA[", "]]>",
    "<?xml version=\"1.0\"?>", "<!DOCTYPE x [<!ENTITY a \"b\">]>", "<case>", "</case>", "<casedef>", "<geometry>", "<commands>",
    "<mainlist>", "<list name=\"l\">", "</list>", "<runlist name=\"l\"/>", "<newvar x=\"#1\"/>", "<setvar x=\"#x+1\"/>",
    "<drawbox>", "<point x=\"0\" y=\"0\" z=\"0\"/>", "<size x=\"1\" y=\"1\" z=\"1\"/>", "<parameter key=\"TimeMax\" value=\"1\"/>",
    " if=\"#0\"", " mk=\"65535\"", " mk=\"-1\"", " dp=\"0\"", " dp=\"1e-300\"", "#", "#eval(1,2,3)", "[", "]", "$[CaseName]", "_",
    "<execution>", "<parameters>", "<special>", "<motion>", "<objreal ref=\"0\">", "<initials>", "<floatings>", "\u{0}", "\u{feff}",
];

fn seeds_expr() -> Vec<(String, Vec<u8>)> {
    [
        "1+2*(3^4)", "sin(pi/3)", "a<b?1:2", "#eval(a<b,1,2)", "(1+2)*3", "2^3^2", "-2^2", "2^-1", "--3", "7%3", "!(0+1)", "1||0&&0",
        "0@@1||1", "Dp!=0.1==(true||false)", "TRUE+False", "1e-3*1000", ".5+5.", "1.e2+2.5E-1", "4.67e+6", "a*b-a/b", "pi()", "e()",
        "min(3,1,2)", "max(a,b)", "abs(-2.5)", "fmod(-7,3)", "fmodr(-7,3)", "sqrt(2)", "exp(1)", "log(0)", "log10(1e300)", "pow(2,1024)",
        "sindg(30)+cosdg(60)+tandg(45)", "asin(2)", "atan2(1,0)", "sinh(710)", "floor(-0.5)+ceil(0.5)+round(2.5)", "int(-3.7)",
        "float(3)", "rand()", "rand(5)", "rand(1,2)", "randint(1,6)", "randinit(42)", "eval(0,nosuch,2)",
        "wavelength(-Gravity_z,2.6,1.8)", "roundpos(0.123,0,Dp)", "roundposx(1.01)", "x[1+1]", "x[0.5]", "\"abc\"+'def'",
        "\"a\"<\"b\"", "CaseName+\"_out\"", "[CaseName]_hdp_Actual.vtk", "$[Dp*100]", "text [a] and [b*2] [x[1]]", "#Dp*4",
        "#-2*Dpm+Dpm/2*cosdg(slope)", "#(0.030-0.005)/2/tandg(slope)*10", "##1", "#", "", " ", "1/0", "0/0", "-(-(-(1)))",
    ]
    .iter()
    .map(|s| mem(s, *s))
    .collect()
}

const DICT_EXPR: &[&str] = &[
    "(", ")", "[", "]", ",", "+", "-", "*", "/", "%", "^", "!", "&&", "||", "@@", "==", "!=", "<", "<=", ">", ">=", "\"", "'", "#", "$",
    "pi()", "eval(", "min(", "max(", "pow(", "wavelength(", "randint(", "rand(", "roundpos(", "atan2(", "fmod(", "Dp", "a", "x",
    "CaseName", "true", "1e308", "1e-308", "9", ".", "e", "E", "nan", "inf",
];

fn part_seed(n: usize, pos_double: bool) -> Vec<u8> {
    let p = PartData {
        header: PartHeader { case_name: "Fuzz".into(), dp: 0.1, h: 0.15, b: 1e5, rhop0: 1000.0, gamma: 7.0, case_np: n as u64, case_nfluid: n as u64, symmetry: Some(false), ..Default::default() },
        cpart: 3,
        time: 0.25,
        idp: (0..n as u32).collect(),
        pos: (0..n).map(|i| [i as f64 * 0.1, 0.0, 0.5]).collect(),
        vel: vec![[0.5, 0.0, -0.25]; n],
        rhop: vec![1000.0; n],
        extra_values: vec![("npsim".into(), Value::Uint(n as u32)), ("Note".into(), Value::Text("fuzz".into()))],
        extra: vec![
            Array::new("Mass", ArrayData::Float(vec![1.0; n])),
            Array::new("Names", ArrayData::Text((0..n).map(|i| format!("p{i}")).collect())),
            Array::new("Code", ArrayData::Ushort(vec![7; n])),
        ],
        ..Default::default()
    };
    bi4::to_bytes(partdata::CODE_PART, &[p.into_item(pos_double).unwrap()]).unwrap()
}

fn part_out_seed() -> Vec<u8> {
    let root = Item::new("JPartOutBi4").with_value("Block", Value::Uint(0)).with_value("RhopMin", Value::Double(700.0)).with_value("RhopMax", Value::Double(1300.0));
    let mut part = Item::new("PART_0001").with_value("Cpart", Value::Uint(1)).with_value("TimeStep", Value::Double(0.1)).with_value("Nout", Value::Uint(2));
    part.arrays = vec![
        Array::new("Idp", ArrayData::Uint(vec![5, 9])),
        Array::new("Pos", ArrayData::Float3(vec![[0.0; 3], [1.0; 3]])),
        Array::new("Vel", ArrayData::Float3(vec![[0.0; 3]; 2])),
        Array::new("Rhop", ArrayData::Float(vec![1000.0; 2])),
        Array::new("Motive", ArrayData::Uchar(vec![1, 2])),
    ];
    bi4::to_bytes(partdata::CODE_OUT, &[root, part]).unwrap()
}

/// Positions of `[len u32][mark]` validation strings in a bi4 byte stream.
fn marks(d: &[u8], mark: &str) -> Vec<usize> {
    let mut pat = (mark.len() as u32).to_le_bytes().to_vec();
    pat.extend_from_slice(mark.as_bytes());
    d.windows(pat.len()).enumerate().filter(|(_, w)| *w == &pat[..]).map(|(i, _)| i).collect()
}

fn u32_at(d: &[u8], o: usize) -> Option<u32> {
    Some(u32::from_le_bytes(d.get(o..o + 4)?.try_into().ok()?))
}

/// Offset just past the string at `o` (u32 length + bytes).
fn skip_str(d: &[u8], o: usize) -> Option<usize> {
    let n = u32_at(d, o)? as usize;
    (o + 4 + n <= d.len()).then_some(o + 4 + n)
}

/// Offsets of (hide, type, count) of each ArrayDef, in a 32-bit-count file.
fn array_fields(d: &[u8]) -> Vec<(usize, usize, usize)> {
    marks(d, "\nARRAY")
        .into_iter()
        .filter_map(|m| {
            let hide = skip_str(d, m + 10)?;
            (hide + 16 <= d.len()).then_some((hide, hide + 4, hide + 8))
        })
        .collect()
}

/// The same file with 64-bit array counts and data sizes (bytes 60/61 say so), as a v5.4
/// writer with `si64` would produce it.
fn to_si64(d: &[u8]) -> Vec<u8> {
    let mut out = d[..64].to_vec();
    out[60] = 10;
    out[61] = 1;
    let mut last = 64;
    for (_, _, count) in array_fields(d) {
        // The ArrayDef size is the u32 before the marker; the marker starts after the hide field's string.
        let m = marks(&d[..count], "\nARRAY").pop().unwrap();
        out.extend_from_slice(&d[last..m - 4]);
        (u32_at(d, m - 4).unwrap() + 8).to_le_bytes().iter().for_each(|&b| out.push(b));
        out.extend_from_slice(&d[m..count]);
        out.extend_from_slice(&(u32_at(d, count).unwrap() as u64).to_le_bytes());
        out.extend_from_slice(&(u32_at(d, count + 4).unwrap() as u64).to_le_bytes());
        last = count + 8;
    }
    out.extend_from_slice(&d[last..]);
    out
}

fn seeds_bi4() -> Vec<(String, Vec<u8>)> {
    let small = part_seed(4, true);
    let si64 = to_si64(&small);
    assert_eq!(bi4::read_bytes(&si64, None).unwrap().items, bi4::read_bytes(&small, None).unwrap().items, "the si64 seed reads as the 32-bit one");
    let mut v = vec![
        mem("synthetic Part, 4 particles, Posd", small),
        mem("synthetic Part, 4 particles, si64 counts", si64),
        mem("synthetic Part, 1 particle, Pos", part_seed(1, false)),
        mem("synthetic PartOut", part_out_seed()),
    ];
    v.extend(files(&[
        "compat-tests/data/motion2d/dsph54/data/Part_Head.ibi4",
        "compat-tests/data/nn_sloshing/dsph50nn/data/Part_Head.ibi4",
        "compat-tests/data/time_tables/dsph54_dt/data/PartInfo.ibi4",
        "compat-tests/data/accinput/dsph54/data/Part_0006.bi4",
    ]));
    v
}

const DICT_BI4: &[&str] = &["#FileJBD ", "JPartDataBi4", "JPartDataHead", "JPartDataBi4_Info", "JPartOutBi4", "\nITEM\n", "\nVALUES", "\nARRAY", "PART_0000", "Idp", "Idpd", "Posd", "Pos", "Vel", "Rhop", "Npok", "Cpart", "TimeStep", "MkBlocks", "Count"];

/// Edits one field of an ItemDef, ArrayDef or Values block: the lengths and counts a reader must not trust.
fn mutate_bi4(rng: &mut Rng, d: &mut Vec<u8>) -> &'static str {
    let si64 = d.len() >= 64 && (d[60] >= 10 || d[61] == 1);
    let huge: [u64; 10] = [0, 1, 0x7fff_ffff, 0x8000_0000, 0xffff_ffff, 0xffff_fffe, 1_000_000_000, 1_000_000_000_000, u64::MAX, 1 << 62];
    let mut fields: Vec<(usize, usize)> = Vec::new(); // (offset, width)
    for m in marks(d, "\nITEM\n") {
        fields.push((m.saturating_sub(4), 4)); // itemdef_size
        let Some(o) = skip_str(d, m + 10) else { continue };
        fields.push((m + 10, 4)); // name length
        fields.extend([(o, 4), (o + 4, 4)]);
        let Some(o) = skip_str(d, o + 8).and_then(|o| skip_str(d, o)) else { continue };
        fields.extend([(o, 4), (o + 4, 4), (o + 8, 4)]); // narrays, nitems, values_size
    }
    for m in marks(d, "\nVALUES") {
        fields.push((m + 11, 4)); // nvalues
        let mut o = m + 15;
        for _ in 0..8 {
            let Some(t) = skip_str(d, o) else { break };
            fields.push((o, 4));
            fields.push((t, 4)); // type code
            o = t + 4 + 8; // payload sizes vary; later fields are best-effort
        }
    }
    for m in marks(d, "\nARRAY") {
        fields.push((m.saturating_sub(4), 4)); // arraydef_size
        fields.push((m + 10, 4)); // name length
        let Some(o) = skip_str(d, m + 10) else { continue };
        let w = if si64 { 8 } else { 4 };
        fields.extend([(o, 4), (o + 4, 4), (o + 8, w), (o + 8 + w, w)]);
    }
    fields.retain(|&(o, w)| o + w <= d.len());
    if fields.is_empty() {
        return "bi4 field (none found)";
    }
    let (o, w) = *rng.pick(&fields);
    let cur = if w == 4 { u32_at(d, o).unwrap() as u64 } else { u64::from_le_bytes(d[o..o + 8].try_into().unwrap()) };
    let val = match rng.below(4) {
        0 => *rng.pick(&huge),
        1 => cur.wrapping_add(rng.below(9) as u64).wrapping_sub(4),
        2 => cur.wrapping_mul(2 + rng.below(1000) as u64),
        _ => rng.below(32) as u64, // type codes, booleans
    };
    if w == 4 {
        d[o..o + 4].copy_from_slice(&(val as u32).to_le_bytes());
    } else {
        d[o..o + 8].copy_from_slice(&val.to_le_bytes());
    }
    "bi4 field"
}

fn stl_binary(tris: &[[[f32; 3]; 3]], header: &[u8]) -> Vec<u8> {
    let mut b = header.to_vec();
    b.resize(80, b' ');
    b.extend((tris.len() as u32).to_le_bytes());
    for t in tris {
        b.extend([0u8; 12]);
        for v in t {
            for c in v {
                b.extend(c.to_le_bytes());
            }
        }
        b.extend([0u8; 2]);
    }
    b
}

const STL_ASCII: &str = "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0.5\n endloop\nendfacet\nfacet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 1 0.5\n  vertex -1e3 2.5e-3 7\n endloop\nendfacet\nendsolid t\n";

fn seeds_stl() -> Vec<(String, Vec<u8>)> {
    let tris = [[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.5]], [[0.0, 0.0, 0.0], [0.0, 1.0, 0.5], [-1e3, 2.5e-3, 7.0]]];
    vec![
        mem("ascii, 2 facets", STL_ASCII),
        mem("binary, 2 triangles", stl_binary(&tris, b"binary")),
        mem("binary whose header starts with solid", stl_binary(&tris[..1], b"solid pretending")),
    ]
}

const DICT_STL: &[&str] = &["solid", "facet normal", "outer loop", "vertex", "endloop", "endfacet", "endsolid", " 1e308", " nan", " -0", "\n"];

const VTK_ASCII: &str = "# vtk DataFile Version 3.0\nmesh\nASCII\nDATASET POLYDATA\nPOINTS 5 float\n0 0 0 1 0 0 1 1 0\n0 1 0 0.5 0.5 1\nPOLYGONS 2 9\n4 0 1 2 3\n3 0 1 4\nTRIANGLE_STRIPS 1 5\n4 0 1 3 2\nPOINT_DATA 5\nSCALARS v float 1\nLOOKUP_TABLE default\n0 1 2 3 4\n";

fn vtk_binary() -> Vec<u8> {
    let mut b = b"# vtk DataFile Version 3.0\nmesh\nBINARY\nDATASET POLYDATA\nPOINTS 4 float\n".to_vec();
    for v in [[0f32, 0., 0.], [1., 0., 0.], [1., 1., 0.], [0., 0., 1.]] {
        for c in v {
            b.extend(c.to_be_bytes());
        }
    }
    b.extend(b"\nPOLYGONS 2 8\n");
    for i in [3i32, 0, 1, 2, 3, 0, 1, 3] {
        b.extend(i.to_be_bytes());
    }
    b.extend(b"\n");
    b
}

fn seeds_vtk() -> Vec<(String, Vec<u8>)> {
    let mut v = vec![mem("ascii polygons and strips", VTK_ASCII), mem("binary polygons", vtk_binary())];
    v.extend(files(&["compat-tests/data/partvtkout/PartFluidOut_0000.vtk", "compat-tests/data/partvtkout/M_0113.vtk"]));
    v
}

const DICT_VTK: &[&str] = &["# vtk DataFile Version 3.0\n", "# vtk DataFile Version 2.0\n", "ASCII\n", "BINARY\n", "DATASET POLYDATA\n", "DATASET UNSTRUCTURED_GRID\n", "POINTS ", " float\n", " double\n", "POLYGONS ", "TRIANGLE_STRIPS ", "VERTICES ", "LINES ", "POINT_DATA ", "CELL_DATA ", "SCALARS ", "LOOKUP_TABLE default\n", "FIELD FieldData ", "OFFSETS vtktypeint64\n", "CONNECTIVITY vtktypeint64\n", "METADATA\n", "\n"];

const POINTS_DOC: &str = "POINTSLIST            # begin / step / count\n0.754 0.31 0.02\n0 0 0.02\n1 1 3\nPOINTSENDLIST         # begin / step / end\n0.5 0 0.01\n0 0 0.01\n0.5 0 0.7\nPOINTS                # explicit x y z lines\n0.1 0 0.2\n0.3 0 0.2 # a comment\n";

fn seeds_points() -> Vec<(String, Vec<u8>)> {
    let mut v = vec![mem("the format's example", POINTS_DOC), mem("points only", "POINTS\n0 0 0\n1 2 3\n-1e-3 4.5 6e2\n")];
    v.extend(files(&["compat-tests/data/measure_order/points_2x2x2.txt"]));
    if let Ok(t) = points::pointsdef_text("pt=0:0:0,pt=1:1:1,ptls[x=0:0.1:3,z=0:0.2:2],ptels[x=0:0.5:1]") {
        v.push(mem("-pointsdef as a file", t));
    }
    v
}

const DICT_POINTS: &[&str] = &["POINTS\n", "POINTSLIST\n", "POINTSENDLIST\n", "MOVE", "SCALE", "#", " ", "\n", "0 0 0\n", "1e308 ", "nan ", "-1 ", "4294967296 ", "1e-300 "];

fn seeds_csv() -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = [
        "compat-tests/data/gongjiafang_dp8/GaugesSWL_x260.csv",
        "compat-tests/data/time_tables/dsph54_dt/DtInfo.csv",
        "compat-tests/data/partvtkout/M_resume.csv",
        "compat-tests/data/measure_order/points_2x2x2_Vel.x.csv",
        "compat-tests/data/motion2d_files/flap_angles.csv",
        "compat-tests/data/time_tables/DtTable2D_dt.txt",
        "compat-tests/data/still_water_3x_dsph54.csv",
    ]
    .iter()
    .filter_map(|p| head(p, 12))
    .collect();
    v.push(mem("RunPARTs with thousands commas", "Part;TimeSim [s];TimeStep [s];Steps;Nout\n0;0.000000;0;0;0\n1;0.100000;1.2e-3;21,001;3\n# footer\n"));
    v.push(mem("comment header, spaces", "# t  x  y\n0 1 2\n0.1 1.5 2.5\n\n0.2 2 3\n"));
    v.push(mem("tabs, no header", "0\t1\t2\n1\t2\tnan\n"));
    v
}

const DICT_CSV: &[&str] = &[";", ",", "\t", " ", "#", "\n", "\r\n", "time [s]", "1,000", "-21,001", "nan", "inf", "1e309", ";;", "\u{fffd}"];

// ------------------------------------------------------------------------------------------------
// Generators of hostile inputs

fn nest(open: &str, mid: &str, close: &str, n: usize) -> Vec<u8> {
    let mut s = open.repeat(n);
    s.push_str(mid);
    s.push_str(&close.repeat(n));
    s.into_bytes()
}

/// 10^5 most of the time, else a random depth.
fn depth(rng: &mut Rng) -> usize {
    if rng.one_in(2) {
        100_000
    } else {
        1 + rng.size(200_000)
    }
}

fn gen_expr(rng: &mut Rng) -> (String, Vec<u8>) {
    let n = depth(rng);
    let (what, b) = match rng.below(12) {
        0 => ("parentheses", nest("(", "1", ")", n)),
        1 => ("unary minus and parentheses", nest("-(", "1", ")", n)),
        2 => ("power chain", nest("2^", "2", "", n)),
        3 => ("index brackets", nest("x[", "1", "]", n)),
        4 => ("calls", nest("max(", "1", ")", n)),
        5 => ("eval chain", nest("eval(1,", "2", ",3)", n)),
        6 => ("long sum", nest("1+", "1", "", n)),
        7 => ("prefix operators", nest("!-+", "1", "", n)),
        8 => ("substitution brackets", nest("[", "1", "]", n)),
        9 => ("unclosed parentheses", nest("(", "", "", n)),
        10 => ("long text", format!("\"{}\"+\"{}\"", "x".repeat(n), "y".repeat(n)).into_bytes()),
        _ => ("long number", format!("#{}e{}", "9".repeat(n.min(5000)), rng.pick(&["308", "309", "-400", "99999999999999999999"])).into_bytes()),
    };
    (format!("{what}, {n} deep"), b)
}

fn gen_xml(rng: &mut Rng) -> (String, Vec<u8>) {
    let n = depth(rng);
    let (what, b) = match rng.below(8) {
        0 => ("nested elements", nest("<a>", "", "</a>", n)),
        1 => ("nested elements in a case", {
            let mut b = b"<case><casedef><geometry><commands><mainlist>".to_vec();
            b.extend(nest("<list name=\"x\">", "", "</list>", n));
            b.extend(b"</mainlist></commands></geometry></casedef></case>");
            b
        }),
        2 => ("unclosed nested elements", nest("<a>", "", "", n)),
        3 => ("siblings on one line", format!("<case>{}</case>", "<a/>".repeat(n)).into_bytes()),
        4 => ("attributes of one element", {
            let attrs: String = (0..n.min(50_000)).map(|i| format!(" a{i}=\"1\"")).collect();
            format!("<case{attrs}/>").into_bytes()
        }),
        5 => ("entities in text", format!("<case>{}</case>", "&amp;&#x41;".repeat(n)).into_bytes()),
        // src/case/commands.rs bounds the total expansion of `runlist times` (MAX_EXPANDED).
        6 => ("self-calling lists", {
            let t = rng.pick(&["1", "2", "-1", "nan", "0", "1000", "1e12"]);
            format!("<case><casedef><geometry><definition dp=\"0.1\"><pointmin x=\"0\" y=\"0\" z=\"0\"/><pointmax x=\"1\" y=\"1\" z=\"1\"/></definition><commands><list name=\"l\"><runlist name=\"l\" times=\"{t}\"/></list><mainlist><runlist name=\"l\"/></mainlist></commands></geometry></casedef></case>").into_bytes()
        }),
        _ => ("long attribute value", format!("<case a=\"{}\"/>", "#(".repeat(n)).into_bytes()),
    };
    (format!("{what}, {n}"), b)
}

/// A 64-bit-count Part whose Idp array claims `count` particles (datasize = 4 x count) and holds none.
fn bi4_claiming(count: u64) -> Vec<u8> {
    let mut d = to_si64(&part_seed(1, true));
    let (_, _, c) = si64_array_fields(&d)[0];
    d[c..c + 8].copy_from_slice(&count.to_le_bytes());
    d[c + 8..c + 16].copy_from_slice(&count.saturating_mul(4).to_le_bytes());
    d
}

/// (hide, type, count) offsets of each ArrayDef of a 64-bit-count file.
fn si64_array_fields(d: &[u8]) -> Vec<(usize, usize, usize)> {
    marks(d, "\nARRAY").into_iter().filter_map(|m| skip_str(d, m + 10).map(|h| (h, h + 4, h + 8))).collect()
}

fn gen_bi4(rng: &mut Rng) -> (String, Vec<u8>) {
    match rng.below(5) {
        0 => {
            let c = *rng.pick(&[1_000_000_000_000u64, u64::MAX, 1 << 62, 0x1_0000_0000]);
            (format!("si64 Part claiming {c} particles"), bi4_claiming(c))
        }
        1 => {
            // 32-bit counts: every array claims u32::MAX elements.
            let mut d = part_seed(2, true);
            for (_, _, c) in array_fields(&d) {
                d[c..c + 4].copy_from_slice(&u32::MAX.to_le_bytes());
                d[c + 4..c + 8].copy_from_slice(&u32::MAX.to_le_bytes());
            }
            ("32-bit Part, every array claims u32::MAX".into(), d)
        }
        2 => {
            // Items nested 100 deep, each claiming one child.
            let mut it = Item::new("leaf");
            for i in 0..100 {
                let mut p = Item::new(format!("i{i}"));
                p.items.push(it);
                it = p;
            }
            ("items nested 100 deep".into(), bi4::to_bytes("Deep", &[it]).unwrap())
        }
        3 => {
            let mut d = part_seed(2, true);
            for m in marks(&d, "\nITEM\n") {
                if let Some(o) = skip_str(&d, m + 10).and_then(|o| skip_str(&d, o + 8)).and_then(|o| skip_str(&d, o)) {
                    d[o..o + 8].copy_from_slice(&[0xff; 8]); // narrays and nitems
                }
            }
            ("items claiming u32::MAX arrays and children".into(), d)
        }
        _ => {
            let n = rng.size(1 << 16);
            let mut d = part_seed(1, true);
            d.truncate(64 + rng.below(d.len() - 64));
            d.extend(std::iter::repeat_n(0xff, n));
            (format!("truncated Part plus {n} x 0xff"), d)
        }
    }
}

fn gen_stl(rng: &mut Rng) -> (String, Vec<u8>) {
    let n = *rng.pick(&[1_000_000_000u32, u32::MAX, 0, 1, 85_899_345]);
    let mut b = vec![0u8; 80];
    if rng.one_in(2) {
        b[..5].copy_from_slice(b"solid");
    }
    b.extend(n.to_le_bytes());
    let extra = *rng.pick(&[0usize, 1, 49, 50, 51]);
    b.extend(std::iter::repeat_n(0u8, extra));
    (format!("binary header claiming {n} triangles, {} bytes", b.len()), b)
}

fn gen_vtk(rng: &mut Rng) -> (String, Vec<u8>) {
    let big = *rng.pick(&["1000000000", "4294967295", "4294967296", "18446744073709551615", "-1", "0"]);
    let mode = *rng.pick(&["ASCII", "BINARY"]);
    let b = match rng.below(4) {
        0 => format!("# vtk DataFile Version 3.0\nx\n{mode}\nDATASET POLYDATA\nPOINTS {big} float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n"),
        1 => format!("# vtk DataFile Version 3.0\nx\n{mode}\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS {big} {big}\n3 0 1 2\n"),
        2 => format!("# vtk DataFile Version 3.0\nx\n{mode}\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n{big} 0 1 2\n"),
        _ => format!("# vtk DataFile Version 3.0\nx\n{mode}\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\nTRIANGLE_STRIPS 1 4\n3 0 1 {big}\nPOINT_DATA {big}\nSCALARS s float 1\nLOOKUP_TABLE default\n1 2 3\n"),
    };
    (format!("{mode} polydata with a count of {big}"), b.into_bytes())
}

fn gen_points(rng: &mut Rng) -> (String, Vec<u8>) {
    let v = *rng.pick(&["1e12", "4294967296", "1e308", "nan", "inf", "18446744073709551616", "100000"]);
    let b = match rng.below(3) {
        0 => format!("POINTSLIST\n0 0 0\n1 1 1\n{v} {v} 1\n"),
        1 => format!("POINTSENDLIST\n0 0 0\n1e-300 1 1\n{v} 0 0\n"),
        _ => format!("POINTSENDLIST\n-{v} 0 0\n1e-9 1e-9 1e-9\n{v} 1 1\n"),
    };
    (format!("list with {v}"), b.into_bytes())
}

fn gen_csv(rng: &mut Rng) -> (String, Vec<u8>) {
    let n = depth(rng);
    let sep = *rng.pick(&[";", ",", "\t", " "]);
    let b = match rng.below(4) {
        0 => format!("{}\n{}\n", vec!["c"; n].join(sep), vec!["1"; n].join(sep)),
        1 => format!("1{}\n", sep.repeat(n)),
        2 => "1;2\n".repeat(n),
        _ => format!("# {}\n1{sep}2\n", "#".repeat(n)),
    };
    (format!("{n} columns/rows with {sep:?}"), b.into_bytes())
}

// ------------------------------------------------------------------------------------------------
// Mutations

const BOUNDARY_NUMBERS: &[&str] = &[
    "0", "-0", "-1", "1", "4294967295", "4294967296", "-2147483649", "2147483647", "65535", "65536", "1e308", "-1e308", "1e309",
    "1e-308", "4.9e-324", "NaN", "nan", "inf", "-inf", "1e12", "1e100000", "9007199254740993", "18446744073709551615", "0.0000001", "1e-300",
];

/// Byte spans of the decimal numbers in a text.
fn number_spans(d: &[u8]) -> Vec<(usize, usize)> {
    let mut v = Vec::new();
    let mut i = 0;
    while i < d.len() && v.len() < 4096 {
        let starts = d[i].is_ascii_digit() && (i == 0 || !(d[i - 1].is_ascii_alphanumeric() || d[i - 1] == b'.' || d[i - 1] == b'_'));
        if !starts {
            i += 1;
            continue;
        }
        let s = if i > 0 && d[i - 1] == b'-' { i - 1 } else { i };
        let mut e = i;
        while e < d.len() && (d[e].is_ascii_digit() || d[e] == b'.' || ((d[e] == b'e' || d[e] == b'E') && e + 1 < d.len() && (d[e + 1].is_ascii_digit() || d[e + 1] == b'-' || d[e + 1] == b'+')) || ((d[e] == b'-' || d[e] == b'+') && e > i && (d[e - 1] == b'e' || d[e - 1] == b'E'))) {
            e += 1;
        }
        v.push((s, e));
        i = e.max(i + 1);
    }
    v
}

const MAX_INPUT: usize = 8 << 20;

fn mutate(rng: &mut Rng, d: &mut Vec<u8>, corpus: &[(String, Vec<u8>)], t: &Target) -> &'static str {
    let len = d.len();
    let what = match rng.below(12) {
        0 => {
            for _ in 0..1 + rng.below(8) {
                if !d.is_empty() {
                    let i = rng.below(d.len());
                    d[i] ^= 1 << rng.below(8);
                }
            }
            "bit flips"
        }
        1 => {
            for _ in 0..1 + rng.below(8) {
                if !d.is_empty() {
                    let i = rng.below(d.len());
                    d[i] = if rng.one_in(2) { *rng.pick(&[0, 0xff, 0x7f, 0x80, b'0', b'9', b'\n', b' ', b'<', b'"', b'#', b'(']) } else { rng.next() as u8 };
                }
            }
            "random bytes"
        }
        2 => {
            let at = rng.below(len + 1);
            let chunk: Vec<u8> = if rng.one_in(2) {
                (0..1 + rng.size(64)).map(|_| rng.next() as u8).collect()
            } else {
                let src = &rng.pick(corpus).1;
                let a = rng.below(src.len());
                src[a..(a + 1 + rng.size(512)).min(src.len())].to_vec()
            };
            d.splice(at..at, chunk);
            "insert chunk"
        }
        3 => {
            if len > 0 {
                let a = rng.below(len);
                let n = if rng.one_in(8) { rng.below(len - a) + 1 } else { (1 + rng.size(256)).min(len - a) };
                d.drain(a..a + n);
            }
            "delete chunk"
        }
        4 => {
            if len > 0 {
                let a = rng.below(len);
                let n = (1 + rng.size(512)).min(len - a);
                let chunk = d[a..a + n].to_vec();
                let reps = if rng.one_in(4) { 1 + rng.size(4096) } else { 1 };
                let at = if rng.one_in(2) { a } else { rng.below(len + 1) };
                let mut ins = Vec::with_capacity(chunk.len() * reps);
                for _ in 0..reps {
                    ins.extend_from_slice(&chunk);
                }
                ins.truncate(MAX_INPUT);
                d.splice(at..at, ins);
            }
            "duplicate chunk"
        }
        5 => {
            let other = &rng.pick(corpus).1;
            let i = rng.below(len + 1);
            let j = rng.below(other.len() + 1);
            d.truncate(i);
            d.extend_from_slice(&other[j..]);
            "splice seeds"
        }
        6 => {
            let spans = number_spans(d);
            if spans.is_empty() {
                return mutate(rng, d, corpus, t);
            }
            let (a, b) = *rng.pick(&spans);
            let n = rng.pick(BOUNDARY_NUMBERS).as_bytes().to_vec();
            d.splice(a..b, n);
            "boundary number"
        }
        7 => {
            if len >= 4 {
                let wide = len >= 8 && rng.one_in(2);
                let w = if wide { 8 } else { 4 };
                let mut o = rng.below(len - w + 1);
                if rng.one_in(2) {
                    o &= !3;
                }
                let rest = (len - o) as u64;
                let v = *rng.pick(&[0xffff_ffff, 0x8000_0000, 0x7fff_ffff, 1_000_000_000, 1_000_000_000_000, u64::MAX, 1 << 62, rest, rest + 1, rest.saturating_sub(1)]);
                if wide {
                    d[o..o + 8].copy_from_slice(&v.to_le_bytes());
                } else {
                    d[o..o + 4].copy_from_slice(&(v as u32).to_le_bytes());
                }
            }
            "huge little-endian integer"
        }
        8 | 9 => {
            let tok = rng.pick(t.dict).as_bytes();
            let at = rng.below(len + 1);
            if rng.one_in(2) || at == len {
                d.splice(at..at, tok.iter().copied());
            } else {
                let end = (at + tok.len()).min(len);
                d.splice(at..end, tok.iter().copied());
            }
            "dictionary token"
        }
        10 => {
            d.truncate(rng.below(len + 1));
            "truncate"
        }
        _ => match t.special {
            Some(f) => f(rng, d),
            None => return mutate(rng, d, corpus, t),
        },
    };
    d.truncate(MAX_INPUT);
    what
}

// ------------------------------------------------------------------------------------------------
// The harness

/// An input still running after this long will not return in useful time: the watchdog aborts.
const RUNAWAY: Duration = Duration::from_secs(30);

/// The file each input is written to before it runs, and a watchdog for runaway inputs (the
/// 2 s limit is checked when an input returns; one looping for hours would never return).
struct Current {
    path: PathBuf,
    file: std::fs::File,
    started: Arc<Mutex<Option<Instant>>>,
    stop: Arc<std::sync::atomic::AtomicBool>,
    watchdog: Option<std::thread::JoinHandle<()>>,
}

impl Current {
    fn new(t: &Target, tag: &str) -> Current {
        let path = std::env::temp_dir().join(format!("rsph-fuzz-{}-{}-{tag}-current.{}", std::process::id(), t.name, t.ext));
        let file = std::fs::File::create(&path).unwrap_or_else(|e| panic!("cannot create {}: {e}", path.display()));
        let started: Arc<Mutex<Option<Instant>>> = Arc::default();
        let stop: Arc<std::sync::atomic::AtomicBool> = Arc::default();
        let (s, st, p, name) = (started.clone(), stop.clone(), path.clone(), t.name);
        let watchdog = std::thread::spawn(move || {
            while !st.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(200));
                let t0 = *s.lock().unwrap_or_else(|e| e.into_inner());
                if t0.is_some_and(|t0| t0.elapsed() > RUNAWAY) {
                    stderr_line(&format!("fuzz {name}: an input has run for {} s; aborting. It is in {}", RUNAWAY.as_secs(), p.display()));
                    std::process::abort();
                }
            }
        });
        Current { path, file, started, stop, watchdog: Some(watchdog) }
    }
    fn write(&mut self, d: &[u8]) {
        self.file.seek(SeekFrom::Start(0)).unwrap();
        self.file.write_all(d).unwrap();
        self.file.set_len(d.len() as u64).unwrap();
        self.file.flush().unwrap();
    }
    fn running(&self, yes: bool) {
        *self.started.lock().unwrap_or_else(|e| e.into_inner()) = yes.then(Instant::now);
    }
}

impl Drop for Current {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(w) = self.watchdog.take() {
            let _ = w.join();
        }
    }
}

enum Outcome {
    Ok,
    Rejected,
    Failed(String),
}

/// Runs one input; a panic or a slow input is `Failed`.
fn run_one(t: &Target, d: &[u8], cur: &mut Current) -> (Outcome, Duration) {
    cur.write(d);
    LAST_PANIC.with(|l| l.borrow_mut().take());
    LIVE_BASE.with(|b| b.set(LIVE.with(Cell::get)));
    FUZZING.with(|f| f.set(true));
    cur.running(true);
    let t0 = Instant::now();
    let r = panic::catch_unwind(AssertUnwindSafe(|| (t.run)(d, &cur.path)));
    let dt = t0.elapsed();
    cur.running(false);
    FUZZING.with(|f| f.set(false));
    let out = match r {
        Err(p) => Outcome::Failed(LAST_PANIC.with(|l| l.borrow_mut().take()).unwrap_or_else(|| format!("panicked: {}", payload_text(&*p)))),
        Ok(_) if dt > HANG => Outcome::Failed(format!("took {:.2} s (limit {} s)", dt.as_secs_f64(), HANG.as_secs())),
        Ok(Ok(())) => Outcome::Ok,
        Ok(Err(_)) => Outcome::Rejected,
    };
    (out, dt)
}

fn stderr_line(s: &str) {
    // Straight to stderr: libtest does not capture it, so the summary shows in CI logs.
    let _ = writeln!(std::io::stderr(), "{s}");
}

fn env_secs() -> f64 {
    std::env::var("RSPH_FUZZ_SECS").ok().and_then(|s| s.trim().parse::<f64>().ok()).filter(|s| s.is_finite() && *s >= 0.0).unwrap_or(5.0)
}

fn env_seed() -> u64 {
    match std::env::var("RSPH_FUZZ_SEED") {
        Ok(s) => s.trim().parse().unwrap_or_else(|_| panic!("RSPH_FUZZ_SEED={s:?} is not a u64")),
        Err(_) => std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_nanos() as u64).unwrap_or(1),
    }
}

fn fuzz(name: &'static str) {
    let t = target(name);
    let secs = env_secs();
    let seed = env_seed();
    let mut rng = Rng(seed ^ fnv(name));
    let seeds = (t.seeds)();
    assert!(!seeds.is_empty(), "{name}: no seeds");
    let mut corpus = seeds.clone();
    let mut cur = Current::new(t, "fuzz");
    stderr_line(&format!("fuzz {name}: RSPH_FUZZ_SEED={seed}, {secs} s, {} seeds; current input: {}", seeds.len(), cur.path.display()));
    let quiet = Quiet::new();
    TARGET.with(|c| c.set(name));
    reset_peak();
    let (mut runs, mut rejected, mut slowest, mut slowest_desc) = (0u64, 0u64, Duration::ZERO, String::new());
    let mut failures: Vec<String> = Vec::new();
    let start = Instant::now();
    let budget = Duration::from_secs_f64(secs);
    // Every seed once, then mutants and generated inputs until the budget is spent.
    let mut k = 0usize;
    while k < seeds.len() || start.elapsed() < budget {
        let (desc, input) = if k < seeds.len() {
            k += 1;
            (format!("seed {:?}", seeds[k - 1].0), seeds[k - 1].1.clone())
        } else if rng.one_in(20) {
            let (d, b) = (t.generate)(&mut rng);
            (format!("generated: {d}"), b)
        } else {
            let i = rng.below(corpus.len());
            let mut b = corpus[i].1.clone();
            let mut ops = Vec::new();
            for _ in 0..1 + rng.size(7) {
                ops.push(mutate(&mut rng, &mut b, &corpus, t));
            }
            (format!("mutant of {:?} ({})", corpus[i].0, ops.join(", ")), b)
        };
        let (out, dt) = run_one(t, &input, &mut cur);
        runs += 1;
        if dt > slowest {
            slowest = dt;
            slowest_desc = format!("{}, {} bytes", desc.chars().take(120).collect::<String>(), input.len());
        }
        match out {
            Outcome::Ok => {
                // Inputs that still parse are worth mutating further (a cheap stand-in for coverage).
                if !desc.starts_with("seed") && input.len() <= 256 << 10 {
                    let entry = (format!("parsing mutant #{runs}"), input);
                    if corpus.len() < seeds.len() + 64 {
                        corpus.push(entry);
                    } else {
                        let j = seeds.len() + rng.below(64);
                        corpus[j] = entry;
                    }
                }
            }
            Outcome::Rejected => rejected += 1,
            Outcome::Failed(why) => {
                let n = failures.len();
                if n < 10 {
                    let saved = std::env::temp_dir().join(format!("rsph-fuzz-crash-{name}-{seed}-{n}.{}", t.ext));
                    let _ = std::fs::write(&saved, &input);
                    let msg = format!(
                        "fuzz {name}: FAILURE (RSPH_FUZZ_SEED={seed}, input #{runs}, {} bytes): {why}\n    input: {desc}\n    saved to {}\n    as a regression: cp {} tests/fuzz-regressions/{name}-<what>",
                        input.len(),
                        saved.display(),
                        saved.display()
                    );
                    stderr_line(&msg);
                    failures.push(msg);
                }
            }
        }
    }
    TARGET.with(|c| c.set(""));
    drop(quiet);
    let _ = std::fs::remove_file(&cur.path);
    stderr_line(&format!(
        "fuzz {name}: {runs} inputs in {:.1} s, {rejected} errors returned, {} panics/hangs, largest allocation {} bytes, slowest input {:.3} s ({slowest_desc}) (RSPH_FUZZ_SEED={seed})",
        start.elapsed().as_secs_f64(),
        failures.len(),
        peak(),
        slowest.as_secs_f64(),
    ));
    assert!(failures.is_empty(), "{} failing inputs:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn fuzz_xml_case() {
    fuzz("xml");
}

#[test]
fn fuzz_expr() {
    fuzz("expr");
}

#[test]
fn fuzz_bi4() {
    fuzz("bi4");
}

#[test]
fn fuzz_stl() {
    fuzz("stl");
}

#[test]
fn fuzz_vtk_mesh() {
    fuzz("vtk");
}

#[test]
fn fuzz_points() {
    fuzz("points");
}

#[test]
fn fuzz_plot_csv() {
    fuzz("csv");
}

/// Every file of tests/fuzz-regressions/ (`<target>-<what>`) runs through its target once;
/// one named `<target>-err-<what>` must moreover be rejected with an error.
#[test]
fn regressions_replay() {
    let dir = repo().join("tests/fuzz-regressions");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir).map(|rd| rd.flatten().map(|e| e.path()).filter(|p| p.is_file()).collect()).unwrap_or_default();
    paths.sort();
    let quiet = Quiet::new();
    let mut failures = Vec::new();
    for p in &paths {
        let fname = p.file_name().unwrap().to_string_lossy().into_owned();
        let prefix = fname.split('-').next().unwrap_or("");
        let Some(t) = TARGETS.iter().find(|t| t.name == prefix) else {
            failures.push(format!("{fname}: the prefix {prefix:?} names no target ({})", TARGETS.iter().map(|t| t.name).collect::<Vec<_>>().join(", ")));
            continue;
        };
        let input = std::fs::read(p).unwrap();
        let mut cur = Current::new(t, "replay");
        stderr_line(&format!("fuzz replay {fname}: {} bytes, current input: {}", input.len(), cur.path.display()));
        TARGET.with(|c| c.set(t.name));
        let (out, dt) = run_one(t, &input, &mut cur);
        TARGET.with(|c| c.set(""));
        let _ = std::fs::remove_file(&cur.path);
        if let Outcome::Failed(why) = out {
            failures.push(format!("{fname}: {why}"));
        } else if fname[prefix.len()..].starts_with("-err-") && !matches!(out, Outcome::Rejected) {
            failures.push(format!("{fname}: accepted, but an `-err-` input must be an error"));
        } else {
            stderr_line(&format!("fuzz replay {fname}: {} in {:.3} s", if matches!(out, Outcome::Ok) { "accepted" } else { "rejected" }, dt.as_secs_f64()));
        }
    }
    drop(quiet);
    assert!(failures.is_empty(), "regression inputs fail:\n{}", failures.join("\n"));
}

// ------------------------------------------------------------------------------------------------
// Explicit hostile inputs

/// Runs `f`, returning its result and the largest single allocation it made.
fn measured<R>(f: impl FnOnce() -> R) -> (R, usize) {
    reset_peak();
    let r = f();
    (r, peak())
}

#[test]
fn bi4_claiming_1e12_particles_is_a_size_error_and_allocates_little() {
    for count in [1_000_000_000_000u64, u64::MAX / 4] {
        let d = bi4_claiming(count);
        let (r, big) = measured(|| bi4::read_bytes(&d, None));
        let e = r.expect_err("a Part claiming 10^12 particles was read").to_string();
        assert!(e.contains("truncated") || e.contains("size") || e.contains("bytes"), "{e}");
        assert!(big < 1 << 20, "largest allocation {big} bytes");
    }
    // Count and datasize that disagree: a size mismatch before any data is touched.
    let mut d = bi4_claiming(1_000_000_000_000);
    let (_, _, c) = si64_array_fields(&d)[0];
    d[c + 8..c + 16].copy_from_slice(&12u64.to_le_bytes());
    let (r, big) = measured(|| bi4::read_bytes(&d, None));
    let e = r.expect_err("mismatched datasize accepted").to_string();
    assert!(e.contains("datasize") && e.contains("1000000000000"), "{e}");
    assert!(big < 1 << 20, "largest allocation {big} bytes");
    // 32-bit counts at their maximum.
    let mut d = part_seed(2, true);
    for (_, _, c) in array_fields(&d) {
        d[c..c + 4].copy_from_slice(&(u32::MAX / 4).to_le_bytes());
        d[c + 4..c + 8].copy_from_slice(&(u32::MAX / 4 * 4).to_le_bytes());
    }
    let (r, big) = measured(|| bi4::read_bytes(&d, None));
    let e = r.expect_err("u32::MAX counts accepted").to_string();
    assert!(e.contains("truncated") || e.contains("size"), "{e}");
    assert!(big < 1 << 20, "largest allocation {big} bytes");
}

#[test]
fn expression_nested_1e5_deep_is_a_depth_error() {
    let n = 100_000;
    for (open, mid, close) in [("(", "1", ")"), ("-(", "1", ")"), ("2^", "2", ""), ("x[", "1", "]"), ("max(", "1", ")"), ("eval(1,", "2", ",3)"), ("(", "", "")] {
        let src = String::from_utf8(nest(open, mid, close, n)).unwrap();
        let (r, big) = measured(|| expr::eval(&src, &fuzz_vars()));
        let e = r.expect_err("10^5 nesting evaluated").to_string();
        assert!(e.contains("nest") || e.contains("depth"), "{open}...: {}", &e[..e.len().min(300)]);
        assert!(big < 64 << 20, "largest allocation {big} bytes");
    }
    // The same inside a substitution and an attribute.
    let src = format!("[{}]", String::from_utf8(nest("(", "1", ")", n)).unwrap());
    let e = expr::substitute_text(&src, &fuzz_vars()).expect_err("nested substitution").to_string();
    assert!(e.contains("nest") || e.contains("depth"), "{}", &e[..e.len().min(300)]);
    let src = format!("#{}", String::from_utf8(nest("(", "1", ")", n)).unwrap());
    let e = expr::eval_attr_num(&src, &Vars::new()).expect_err("nested attribute").to_string();
    assert!(e.contains("nest") || e.contains("depth"), "{}", &e[..e.len().min(300)]);
    // Prefix operators and long chains are loops, not nesting: they evaluate.
    assert_eq!(expr::eval_num(&format!("{}1", "-".repeat(n)), &Vars::new()).unwrap(), 1.0);
    assert_eq!(expr::eval_num(&format!("{}1", "!".repeat(n)), &Vars::new()).unwrap(), 1.0);
    assert_eq!(expr::eval_num(&format!("{}1", "1+".repeat(n)), &Vars::new()).unwrap(), (n + 1) as f64);
}

#[test]
fn stl_header_claiming_1e9_triangles_in_84_bytes_is_an_error() {
    for first in [&b"binary"[..], b"solid x"] {
        let mut b = first.to_vec();
        b.resize(80, b' ');
        b.extend(1_000_000_000u32.to_le_bytes());
        assert_eq!(b.len(), 84);
        let (r, big) = measured(|| stl::parse_stl(&b));
        let e = r.expect_err("an 84-byte STL claiming 10^9 triangles was read");
        assert!(e.contains("1000000000"), "the error does not name the claimed count: {e}");
        assert!(big < 1 << 20, "largest allocation {big} bytes");
    }
    // No triangles at all is not a mesh either.
    let b = stl_binary(&[], b"empty");
    assert!(stl::parse_stl(&b).is_err(), "a binary STL with 0 triangles read as an empty mesh");
}

#[test]
fn xml_nested_1e5_deep_is_a_depth_error() {
    for (what, b) in [("closed", nest("<a>", "", "</a>", 100_000)), ("unclosed", nest("<a>", "", "", 100_000)), ("empty leaf", nest("<a>", "<b/>", "</a>", 100_000))] {
        let s = String::from_utf8(b).unwrap();
        let (r, big) = measured(|| Document::parse(&s, &case_path()).map(drop));
        let e = r.expect_err("10^5-deep XML parsed").to_string();
        assert!(e.contains("nest") || e.contains("deep"), "{what}: {e}");
        assert!(big < 64 << 20, "{what}: largest allocation {big} bytes");
    }
}

#[test]
fn points_list_claiming_1e12_points_is_an_error() {
    for src in ["POINTSLIST\n0 0 0\n1 1 1\n1e12 1 1\n", "POINTSLIST\n0 0 0\n1 1 1\n100000 100000 100000\n", "POINTSENDLIST\n0 0 0\n1e-300 1 1\n1 0 0\n", "POINTSENDLIST\n0 0 0\n1e-300 1 1\n1e300 0 0\n", "POINTSLIST\n0 0 0\n1 1 1\n1e308 1e308 1e308\n", "POINTSLIST\n0 0 0\n1 1 1\ninf 1 1\n"] {
        let (r, big) = measured(|| points::parse_points(src));
        let e = format!("{:#}", r.expect_err(src));
        assert!(e.to_lowercase().contains("points"), "{src}: {e}");
        assert!(big < 64 << 20, "{src}: largest allocation {big} bytes");
    }
}
