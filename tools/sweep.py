#!/usr/bin/env python3
"""Sensitivity sweep of one DualSPHysics landslide case with rsph: one table for many runs.

    python3 tools/sweep.py CASE_Def.xml [--phase K] [--tau-y PA,..] [--mu-h PA_S,..] [--m S,..]
        [--n N,..] [--dp M,..] [--tmax S] [--out DIR] [--jobs J] [--rsph BIN] [--gauge NAME]
        [--runup X0,Z0,X1,Z1] [--slidemk MK] [--watermk MK] [--belowz Z] [--rsph-arg ARG ..]
        [--dry-run] [--self-test]

Example (Lituya2D, 3 x 2 = 6 runs, two at a time):

    python3 tools/sweep.py xml-cases/Lituya2D/Lituya2D_Def.xml --phase 1 \\
        --tau-y 1.32e6,1.375e6,1.6e6 --mu-h 792,7920 --m 10 --n 1 --dp 4 --out out/sweep --jobs 2

The runs are the full cartesian product of the lists, in the order tau-y, mu-h, m, n, dp (the last
list varies fastest); a list left out keeps the case's value (dp: the `<definition dp>`). The
number of runs is printed first.

Parameters. --tau-y (Pa) and --mu-h (Pa s) are physical values: the `<phase mkfluid="K">` of
`<nnphases>` (K from --phase) gets `tau_yield` = tau_y/rho and `visco` = mu_H/rho, rho being that
phase's `<rhop value>`; --m and --n go to `HBP_m` and `HBP_n` as they are. dp goes to
`rsph run` as `-dp:VALUE`, --tmax as `-tmax:VALUE`. Nothing else of the case is changed (the
XML is edited with ElementTree, its comments kept; the edited elements' `comment` attributes say
what was set).

Layout. Run k goes into OUT/run_<k>_<label>/ (the label names the values of the lists with more
than one value), its case beside it as OUT/run_<k>_<label>/<CaseName>_Def.xml. A case that refers
to files of its own folder (an STL, a motion table...) is written beside the original instead,
as <CaseName>_sweep-<OUT's name>-<k>_Def.xml, so its relative paths still resolve. A run folder of the same
name left by an earlier sweep is removed first (rsph run does not clear its folder, and stale
Part files would be measured).

Running. At most --jobs runs at a time (default: the number of cores), each with -ompthreads:1
when more than one run at a time is possible, and --quiet; rsph's output goes to RUN/sweep_run.log.
A failed run (non-zero exit) is reported in its row and the others go on. Ctrl-C (or SIGTERM)
starts no new run and passes SIGINT to the running ones (rsph then writes a PART of its state and
stops); a second Ctrl-C kills them. The table of what finished is still written.

Measurements, per run:
  - GaugesSWL_<gauge>.csv (--gauge, default the case's first <swl> gauge): the largest swlz and
    its time;
  - `rsph landslide -dirin RUN -slidemk:.. -watermk:.. -runup:.. -belowz:.. -savecsv RUN/post/LS`
    (output in RUN/post/landslide.txt): the largest RunupZ of LS_Runup.csv, FrontX and Length of
    the last Part of LS_SlideFront.csv (the slide's final run-out and length), FractionBelow of
    the last Part of LS_SlideBelow.csv; `nan` values (no particle counted) are skipped;
  - Run.out: steps and initial particles; the wall time of `rsph run` measured here.
The --runup, --slidemk, --watermk and --belowz defaults are Lituya2D's (the opposite slope from
its toe to its top; mk 2 = mkfluid 1, the slide; mk 1 = mkfluid 0, the water; below z = -100 m
is slide mass that reached the basin floor); --slidemk defaults to the --phase's mk (K + 1).

Output: OUT/sweep.csv (`;`), OUT/sweep.md (the same as a Markdown table, also printed), and two
charts drawn with `rsph plot`: OUT/gauges.png (every run's gauge history) and OUT/runup.png
(every run's run-up history).

--dry-run prints the variants and their command lines and writes their XMLs, running nothing.

--self-test runs a 2-value tau-y sweep of the case (the two --tau-y values given, else the case's
tau_y and 1.2 times it; at the --dp given, with the --tmax given, which is required) and fails
(exit 1) unless: the table read back from sweep.csv has two rows, both exit codes 0 and every
number finite; each written XML has tau_yield = tau_y/rho and visco = mu_H/rho in the phase and
differs from the original in nothing else; rsph's Run.out shows the tau_yield it was given; the
Markdown table has two rows; both charts are PNG files. It prints every check. With no --out it
works in a temporary folder, removed when every check passed.

Python 3.11 standard library only.
"""

import argparse
import concurrent.futures as cf
import itertools
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# (key, command-line list name, column header, label prefix)
PARAMS = [
    ("tau_y", "tau_y", "tau_y [Pa]", "ty"),
    ("mu_h", "mu_h", "mu_H [Pa s]", "mu"),
    ("m", "m", "m [s]", "m"),
    ("n", "n", "n [-]", "n"),
    ("dp", "dp", "dp [m]", "dp"),
]
RESULTS = [
    ("gauge_max", "gauge max z [m]"),
    ("gauge_t", "gauge max t [s]"),
    ("runup_max", "run-up max [m]"),
    ("front_x", "final front x [m]"),
    ("length", "final slide length [m]"),
    ("below", "fraction below [-]"),
    ("steps", "steps"),
    ("particles", "particles"),
    ("wall", "wall time [s]"),
    ("exit", "exit code"),
    ("note", "note"),
]
HEADER = ["run", "label"] + [p[2] for p in PARAMS] + [r[1] for r in RESULTS]


class SweepError(Exception):
    pass


# ----------------------------------------------------------------------------------------------
# Small parsers


def float_list(text):
    """`1.32e6,1.375e6` -> [1320000.0, 1375000.0]."""
    try:
        vals = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma list of numbers: {text!r}")
    if not vals or not all(math.isfinite(v) for v in vals):
        raise argparse.ArgumentTypeError(f"not a comma list of finite numbers: {text!r}")
    return vals


def num(text):
    """A finite float, or None (`nan`, `inf`, empty, unparsable). Thousands commas allowed."""
    try:
        v = float(text.strip().replace(",", ""))
    except (ValueError, AttributeError):
        return None
    return v if math.isfinite(v) else None


def fmt(v, digits=6):
    if v is None:
        return ""
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def label_num(v):
    return f"{v:g}".replace("+", "")


def xml_num(v):
    """A value for the XML: exact enough for f64 readers, short when it can be."""
    s = f"{v:.12g}"
    return s


def read_table(path):
    """A `;`-separated CSV with a header row: (header, rows). `#` and blank lines skipped."""
    lines = [ln for ln in Path(path).read_text().splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise SweepError(f"{path}: empty")
    header = [h.strip() for h in lines[0].split(";")]
    rows = [[c.strip() for c in ln.split(";")] for ln in lines[1:]]
    return header, rows


def column(header, name, path):
    """Index of the column whose name (the header without its ` [unit]`) is `name`."""
    for i, h in enumerate(header):
        if h.lower() == name.lower() or h.split(" [")[0].strip().lower() == name.lower():
            return i
    raise SweepError(f"{path}: no column {name!r} in {header}")


def finite_values(path, *names):
    """[(value of names[0], value of names[1], ...)] over the rows where every one is finite."""
    header, rows = read_table(path)
    idx = [column(header, n, path) for n in names]
    out = []
    for r in rows:
        vals = [num(r[i]) if i < len(r) else None for i in idx]
        if all(v is not None for v in vals):
            out.append(tuple(vals))
    return out


RUNOUT_STEPS = re.compile(r"^\s*Steps of simulation\.*:\s*([\d,]+)", re.M)
RUNOUT_PARTICLES = re.compile(r"^\s*Particles of simulation \(initial\):\s*([\d,]+)", re.M)


def runout_counts(text):
    """(steps, initial particles) from a Run.out text; None where absent."""
    s = RUNOUT_STEPS.search(text)
    p = RUNOUT_PARTICLES.search(text)
    return (int(s.group(1).replace(",", "")) if s else None, int(p.group(1).replace(",", "")) if p else None)


# ----------------------------------------------------------------------------------------------
# The case and its variants


def parse_xml(path):
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    return ET.parse(path, parser=parser)


def find_phase(root, k, path):
    phases = root.findall(".//special/nnphases/phase")
    for ph in phases:
        if ph.get("mkfluid", "").strip() == str(k):
            return ph
    have = [ph.get("mkfluid") for ph in phases]
    raise SweepError(f"{path}: no <nnphases><phase mkfluid=\"{k}\"> (phases: {have or 'none'})")


def phase_value(ph, tag):
    e = ph.find(tag)
    return None if e is None else num(e.get("value", ""))


def case_info(path, phase):
    """The case's values the sweep needs: rho, the physical parameters, dp, its first swl gauge."""
    root = parse_xml(path).getroot()
    ph = find_phase(root, phase, path)
    rho = phase_value(ph, "rhop")
    if not rho or rho <= 0:
        raise SweepError(f"{path}: phase mkfluid {phase} has no positive <rhop value>")
    ty, visco = phase_value(ph, "tau_yield"), phase_value(ph, "visco")
    d = root.find(".//geometry/definition")
    swl = root.find(".//special/gauges/swl")
    return {
        "rho": rho,
        "tau_y": None if ty is None else ty * rho,
        "mu_h": None if visco is None else visco * rho,
        "m": phase_value(ph, "HBP_m"),
        "n": phase_value(ph, "HBP_n"),
        "dp": None if d is None else num(d.get("dp", "")),
        "gauge": None if swl is None else swl.get("name"),
    }


def referenced_files(path):
    """Files of the case's own folder that the case names (any attribute or text that is a
    relative path to an existing file; `<shapeout file>` is an output, not counted)."""
    base = Path(path).resolve().parent
    root = parse_xml(path).getroot()
    found = set()
    for e in root.iter():
        if not isinstance(e.tag, str) or e.tag == "shapeout":
            continue
        cands = list(e.attrib.values()) + ([e.text] if e.text else [])
        for c in cands:
            c = c.strip()
            if not c or len(c) > 500 or "\n" in c or os.path.isabs(c):
                continue
            try:
                if (base / c).is_file():
                    found.add(c)
            except OSError:
                pass
    return sorted(found)


def set_phase(ph, tag, value, comment):
    e = ph.find(tag)
    if e is None:
        e = ET.SubElement(ph, tag)
    e.set("value", xml_num(value))
    if comment:
        e.set("comment", comment)


def write_variant(src, dst, phase, params, rho, note):
    """The case with the phase's tau_yield / visco / HBP_m / HBP_n set from `params` (physical
    tau_y and mu_h; a None keeps the case's value)."""
    tree = parse_xml(src)
    root = tree.getroot()
    ph = find_phase(root, phase, src)
    if params["tau_y"] is not None:
        set_phase(ph, "tau_yield", params["tau_y"] / rho,
                  f"tools/sweep.py: tau_y/rho = {params['tau_y']:g} Pa / {rho:g} kg/m3 (Pa m3/kg)")
    if params["mu_h"] is not None:
        set_phase(ph, "visco", params["mu_h"] / rho,
                  f"tools/sweep.py: mu_H/rho = {params['mu_h']:g} Pa s / {rho:g} kg/m3 (m2/s)")
    if params["m"] is not None:
        set_phase(ph, "HBP_m", params["m"], None)
    if params["n"] is not None:
        set_phase(ph, "HBP_n", params["n"], None)
    c = ET.Comment(f" {note} ")
    c.tail = root.text
    root.insert(0, c)
    Path(dst).parent.mkdir(parents=True, exist_ok=True)
    # The original's prolog (declaration, comments before the root: ElementTree drops those)
    # verbatim, then the edited root.
    Path(dst).write_text(prolog(src) + ET.tostring(root, encoding="unicode") + "\n", encoding="utf-8")


PROLOG_ITEM = re.compile(r"\s+|<\?.*?\?>|<!--.*?-->|<!DOCTYPE[^>]*>", re.S)


def prolog(path):
    """The text of an XML file before its root element."""
    text = Path(path).read_text(encoding="utf-8")
    i = 0
    while True:
        m = PROLOG_ITEM.match(text, i)
        if not m:
            return text[:i]
        i = m.end()


class Variant:
    def __init__(self, k, label, params, rundir, xml):
        self.k, self.label, self.params, self.rundir, self.xml = k, label, params, rundir, xml


def make_variants(args, info):
    lists = {key: getattr(args, attr) or [None] for key, attr, _, _ in PARAMS}
    varying = [p for p in PARAMS if len(lists[p[0]]) > 1]
    combos = list(itertools.product(*(lists[p[0]] for p in PARAMS)))
    width = len(str(len(combos)))
    case_name = Path(args.case).name
    case_name = case_name[:-8] if case_name.endswith("_Def.xml") else Path(case_name).stem
    refs = referenced_files(args.case)
    out = []
    for k, combo in enumerate(combos, 1):
        params = dict(zip([p[0] for p in PARAMS], combo))
        label = "_".join(f"{p[3]}{label_num(params[p[0]])}" for p in varying) or "base"
        rundir = args.out / f"run_{k:0{width}d}_{label}"
        if refs:
            xml = Path(args.case).resolve().parent / f"{case_name}_sweep-{args.out.name}-{k}_Def.xml"
        else:
            xml = rundir / f"{case_name}_Def.xml"
        out.append(Variant(k, label, params, rundir, xml))
    return out, refs


def shown(v, info):
    """The parameters of a variant as run: the case's value where the sweep keeps it."""
    return {key: (v.params[key] if v.params[key] is not None else info[key]) for key, _, _, _ in PARAMS}


# ----------------------------------------------------------------------------------------------
# Running


class Runner:
    def __init__(self, args, info):
        self.args, self.info = args, info
        self.stop = threading.Event()
        self.lock = threading.Lock()
        self.procs = set()

    def call(self, cmd, log):
        """Runs cmd (its own session, so a terminal's Ctrl-C reaches only us) -> exit code."""
        with self.lock:
            if self.stop.is_set():
                return None
            with open(log, "w") as f:
                p = subprocess.Popen([str(c) for c in cmd], stdout=f, stderr=subprocess.STDOUT,
                                     stdin=subprocess.DEVNULL, start_new_session=True)
            self.procs.add(p)
        try:
            return p.wait()
        finally:
            with self.lock:
                self.procs.discard(p)

    def signal_all(self, sig):
        with self.lock:
            for p in list(self.procs):
                try:
                    p.send_signal(sig)
                except ProcessLookupError:
                    pass

    def run_cmd(self, v, parallel):
        a = self.args
        cmd = [a.rsph, "run", v.xml, v.rundir]
        if v.params["dp"] is not None:
            cmd.append(f"-dp:{v.params['dp']:g}")
        if a.tmax is not None:
            cmd.append(f"-tmax:{a.tmax:g}")
        if parallel:
            cmd.append("-ompthreads:1")
        cmd.append("--quiet")
        return cmd + list(a.rsph_arg)

    def landslide_cmd(self, v):
        a = self.args
        return [a.rsph, "landslide", "-dirin", v.rundir, f"-slidemk:{a.slidemk}", f"-watermk:{a.watermk}",
                f"-runup:{a.runup}", f"-belowz:{a.belowz:g}", "-savecsv", v.rundir / "post" / "LS"]

    def run(self, v, parallel):
        r = {key: None for key, _ in RESULTS}
        notes = []
        t0 = time.monotonic()
        rc = self.call(self.run_cmd(v, parallel), v.rundir / "sweep_run.log")
        if rc is None:
            r["note"] = "not run (interrupted)"
            return r
        r["wall"] = time.monotonic() - t0
        r["exit"] = rc
        if self.stop.is_set():
            notes.append("run interrupted (rsph stops at a PART on SIGINT)")
        if rc != 0:
            notes.append(f"run failed (exit {rc}, see sweep_run.log)" if rc > 0 else f"run killed by signal {-rc}")
        runout = v.rundir / "Run.out"
        if runout.is_file():
            r["steps"], r["particles"] = runout_counts(runout.read_text(errors="replace"))
        else:
            notes.append("no Run.out")
        if self.args.gauge:
            g = v.rundir / f"GaugesSWL_{self.args.gauge}.csv"
            try:
                vals = finite_values(g, "time", "swlz")
                if vals:
                    t, z = max(vals, key=lambda tz: tz[1])
                    r["gauge_max"], r["gauge_t"] = z, t
                else:
                    notes.append(f"{g.name}: no finite swlz")
            except (OSError, SweepError) as e:
                notes.append(f"gauge: {e}" if not isinstance(e, OSError) else f"no {g.name}")
        if not (v.rundir / "data").is_dir() or not any((v.rundir / "data").glob("Part_*.bi4")):
            notes.append("no Part files")
        else:
            (v.rundir / "post").mkdir(exist_ok=True)
            lrc = self.call(self.landslide_cmd(v), v.rundir / "post" / "landslide.txt")
            if lrc is None:
                notes.append("landslide not run (interrupted)")
            elif lrc != 0:
                notes.append(f"landslide exit {lrc} (see post/landslide.txt)")
            else:
                post = v.rundir / "post"
                try:
                    vals = finite_values(post / "LS_Runup.csv", "RunupZ")
                    r["runup_max"] = max(x[0] for x in vals) if vals else None
                    vals = finite_values(post / "LS_SlideFront.csv", "FrontX")
                    r["front_x"] = vals[-1][0] if vals else None
                    vals = finite_values(post / "LS_SlideFront.csv", "Length")
                    r["length"] = vals[-1][0] if vals else None
                    vals = finite_values(post / "LS_SlideBelow.csv", "FractionBelow")
                    r["below"] = vals[-1][0] if vals else None
                except (OSError, SweepError) as e:
                    notes.append(f"landslide CSV: {e}")
        r["note"] = "; ".join(notes)
        return r


def run_all(args, info, variants):
    """Runs every variant, at most args.jobs at a time -> ({k: result}, interrupted)."""
    runner = Runner(args, info)
    jobs = max(1, min(args.jobs, len(variants)))
    parallel = jobs > 1
    results = {}
    interrupted = False

    def on_term(signum, frame):
        raise KeyboardInterrupt

    old_term = signal.signal(signal.SIGTERM, on_term)
    ex = cf.ThreadPoolExecutor(max_workers=jobs)
    try:
        futs = {ex.submit(runner.run, v, parallel): v for v in variants}
        pending = set(futs)
        killed = False
        deadline = None
        shown_count = 0
        while pending:
            try:
                done, pending = cf.wait(pending, timeout=0.5)
                for f in done:
                    v = futs[f]
                    try:
                        results[v.k] = f.result()
                    except Exception as e:  # a bug here must not lose the other runs
                        results[v.k] = {key: None for key, _ in RESULTS}
                        results[v.k]["note"] = f"sweep.py error: {e!r}"
                    r = results[v.k]
                    if r.get("exit") is not None or not interrupted:
                        shown_count += 1
                        wall = f"{r['wall']:.1f} s" if r.get("wall") is not None else "-"
                        print(f"[{shown_count}/{len(variants)}] {v.rundir.name}: exit {r.get('exit')}, {wall}"
                              + (f" ({r['note']})" if r.get("note") else ""), flush=True)
                if interrupted and not killed and deadline is not None and time.monotonic() > deadline:
                    print("sweep: runs still going 60 s after SIGINT: killing them", file=sys.stderr, flush=True)
                    runner.signal_all(signal.SIGKILL)
                    killed = True
            except KeyboardInterrupt:
                if not interrupted:
                    interrupted = True
                    runner.stop.set()
                    deadline = time.monotonic() + 60
                    print("\nsweep: interrupted: no new runs; SIGINT to the running ones (they write a PART and stop); "
                          "Ctrl-C again kills them", file=sys.stderr, flush=True)
                    runner.signal_all(signal.SIGINT)
                else:
                    runner.signal_all(signal.SIGKILL)
                    killed = True
    except BaseException:
        runner.stop.set()
        runner.signal_all(signal.SIGKILL)
        raise
    finally:
        runner.stop.set()
        ex.shutdown(wait=True, cancel_futures=True)
        signal.signal(signal.SIGTERM, old_term)
    for v in variants:
        if v.k not in results:
            r = {key: None for key, _ in RESULTS}
            r["note"] = "not run (interrupted)"
            results[v.k] = r
    return results, interrupted


# ----------------------------------------------------------------------------------------------
# Tables and charts


def table_rows(variants, info, results):
    rows = []
    for v in variants:
        p = shown(v, info)
        r = results[v.k]
        rows.append([str(v.k), v.label] + [p[key] for key, _, _, _ in PARAMS] + [r[key] for key, _ in RESULTS])
    return rows


def write_tables(out, rows):
    csv_lines = [";".join(HEADER)] + [";".join(fmt(c, 9).replace(";", ",") for c in row) for row in rows]
    (out / "sweep.csv").write_text("\n".join(csv_lines) + "\n")
    md = ["| " + " | ".join(HEADER) + " |", "|" + "|".join("---" for _ in HEADER) + "|"]
    npar = 2 + len(PARAMS)  # the parameters in full, the measurements to 5 digits
    for row in rows:
        md.append("| " + " | ".join(fmt(c, 9 if i < npar else 5).replace("|", "/") for i, c in enumerate(row)) + " |")
    text = "\n".join(md) + "\n"
    (out / "sweep.md").write_text(text)
    return text


def plot(args, variants, results, rel, xcol, ycol, png, title, ylabel):
    series, labels = [], []
    for v in variants:
        f = v.rundir / rel
        if f.is_file() and results[v.k].get("exit") is not None:
            series.append(f"{f}:{xcol}:{ycol}")
            labels.append(v.label)
    if not series:
        print(f"plot {png.name}: no run has {rel}", file=sys.stderr)
        return False
    cmd = [str(args.rsph), "plot", *series]
    for lb in labels:
        cmd += ["--label", lb]
    cmd += ["--title", title, "--xlabel", "time (s)", "--ylabel", ylabel, "-o", str(png)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        print(f"plot {png.name} failed (exit {p.returncode}): {p.stderr.strip()}", file=sys.stderr)
        return False
    return True


def is_png(path):
    """True when path is a PNG with a non-empty IHDR (width and height > 0)."""
    try:
        b = Path(path).read_bytes()[:24]
    except OSError:
        return False
    return (len(b) == 24 and b[:8] == b"\x89PNG\r\n\x1a\n" and b[12:16] == b"IHDR"
            and int.from_bytes(b[16:20], "big") > 0 and int.from_bytes(b[20:24], "big") > 0)


# ----------------------------------------------------------------------------------------------
# The sweep


def prepare(args):
    args.case = Path(args.case)
    if not args.case.is_file():
        raise SweepError(f"{args.case}: no such case")
    info = case_info(args.case, args.phase)
    if args.gauge is None:
        args.gauge = info["gauge"]
    if args.slidemk is None:
        args.slidemk = str(args.phase + 1)
    if not args.dry_run:
        rs = shutil.which(str(args.rsph)) if os.sep not in str(args.rsph) else str(args.rsph)
        if not rs or not os.access(rs, os.X_OK):
            raise SweepError(f"rsph binary {args.rsph} not found (build it: cargo build --release, or give --rsph)")
        args.rsph = Path(rs).resolve()
    args.out = Path(args.out).resolve()
    variants, refs = make_variants(args, info)
    return info, variants, refs


def sweep(args):
    """-> (info, variants, results, markdown, interrupted); results None for a dry run."""
    info, variants, refs = prepare(args)
    n = len(variants)
    varied = [f"{p[1]} x{len(getattr(args, p[1]))}" for p in PARAMS if getattr(args, p[1]) and len(getattr(args, p[1])) > 1]
    print(f"{n} run{'s' if n != 1 else ''} ({' * '.join(varied) if varied else 'one set of values'}) of {args.case} "
          f"into {args.out}, at most {max(1, min(args.jobs, n))} at a time", flush=True)
    print(f"phase mkfluid {args.phase}: rho {info['rho']:g} kg/m3; case values tau_y {fmt(info['tau_y'])} Pa, "
          f"mu_H {fmt(info['mu_h'])} Pa s, m {fmt(info['m'])}, n {fmt(info['n'])}, dp {fmt(info['dp'])}", flush=True)
    if refs:
        print(f"the case refers to files of its folder ({', '.join(refs)}): the variants are written beside it", flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    ours = {v.rundir.name for v in variants}
    others = sorted(d.name for d in args.out.glob("run_*") if d.is_dir() and d.name not in ours)
    if others:
        print(f"note: {args.out} also holds run folders of another sweep, not in this table: {', '.join(others)}", flush=True)
    parallel = max(1, min(args.jobs, n)) > 1
    runner = Runner(args, info)
    for v in variants:
        if v.rundir.exists():
            shutil.rmtree(v.rundir)
        v.rundir.mkdir(parents=True)
        write_variant(args.case, v.xml, args.phase, v.params, info["rho"],
                      f"Variant {v.k} of {args.case.name} written by tools/sweep.py: "
                      + ", ".join(f"{key} {fmt(val)}" for key, val in shown(v, info).items()))
        if args.dry_run:
            p = shown(v, info)
            kin = (f"tau_yield {fmt(p['tau_y'] / info['rho']) if p['tau_y'] is not None else '-'}, "
                   f"visco {fmt(p['mu_h'] / info['rho']) if p['mu_h'] is not None else '-'}")
            print(f"  {v.rundir.name}: " + ", ".join(f"{key} {fmt(val)}" for key, val in p.items()) + f" ({kin})")
            print(f"    {' '.join(str(c) for c in runner.run_cmd(v, parallel))}")
    if args.dry_run:
        print(f"dry run: {n} XMLs written, nothing run")
        return info, variants, None, None, False
    results, interrupted = run_all(args, info, variants)
    md = write_tables(args.out, table_rows(variants, info, results))
    name = args.case.name.removesuffix("_Def.xml")
    wrote = [args.out / "sweep.csv", args.out / "sweep.md"]
    for png in ("gauges.png", "runup.png"):
        (args.out / png).unlink(missing_ok=True)  # no chart of an earlier sweep left behind
    if plot(args, variants, results, f"GaugesSWL_{args.gauge}.csv", "time", "swlz", args.out / "gauges.png",
            f"{name}: water surface at gauge {args.gauge}", "surface elevation (m)"):
        wrote.append(args.out / "gauges.png")
    if plot(args, variants, results, "post/LS_Runup.csv", "Time", "RunupZ", args.out / "runup.png",
            f"{name}: run-up on the slope {args.runup}", "run-up (m)"):
        wrote.append(args.out / "runup.png")
    print()
    print(md, end="")
    print("\nwrote " + ", ".join(str(w) for w in wrote))
    return info, variants, results, md, interrupted


# ----------------------------------------------------------------------------------------------
# Self-test


def same_except_phase(a, b, phase):
    """None when the two cases are the same element for element (tag, attributes, text) except
    the value/comment of tau_yield, visco, HBP_m, HBP_n in the phase and the sweep's comment;
    else a description of the first difference."""
    ra, rb = parse_xml(a).getroot(), parse_xml(b).getroot()
    ea = [e for e in ra.iter()]
    eb = [e for e in rb.iter() if not (e.tag is ET.Comment and (e.text or "").startswith(" Variant "))]
    edited = set()
    for root in (ra, rb):
        ph = find_phase(root, phase, a)
        for tag in ("tau_yield", "visco", "HBP_m", "HBP_n"):
            e = ph.find(tag)
            if e is not None:
                edited.add(id(e))
    if len(ea) != len(eb):
        return f"{len(ea)} elements against {len(eb)}"
    for x, y in zip(ea, eb):
        if x.tag != y.tag or (x.text or "").strip() != (y.text or "").strip():
            return f"<{x.tag}> against <{y.tag}>"
        if id(x) in edited or id(y) in edited:
            ka = {k: v for k, v in x.attrib.items() if k not in ("value", "comment")}
            kb = {k: v for k, v in y.attrib.items() if k not in ("value", "comment")}
        else:
            ka, kb = x.attrib, y.attrib
        if ka != kb:
            return f"<{x.tag}> attributes {ka} against {kb}"
    return None


def self_test(args):
    checks = []

    def check(ok, what):
        checks.append(bool(ok))
        print(f"  {'ok  ' if ok else 'FAIL'} {what}", flush=True)
        return ok

    if args.tmax is None:
        raise SweepError("--self-test needs --tmax (a short one: 2 s at dp 32 takes seconds)")
    info0 = case_info(args.case, args.phase)
    if args.tau_y and len(args.tau_y) >= 2:
        args.tau_y = args.tau_y[:2]
    else:
        t0 = info0["tau_y"] or 1000.0
        args.tau_y = [float(f"{0.8 * t0:.3g}"), float(f"{1.25 * t0:.3g}")]
    for attr in ("mu_h", "m", "n", "dp"):
        if getattr(args, attr):
            setattr(args, attr, getattr(args, attr)[:1])
    made_tmp = args.out is None
    if made_tmp:
        args.out = Path(tempfile.mkdtemp(prefix="rsph-sweep-selftest-"))
    args.dry_run = False

    print("self-test: parsers")
    check(runout_counts("Steps of simulation..............: 13,905\nParticles of simulation (initial): 4,820\n") == (13905, 4820),
          "Run.out counts with thousands commas: 13,905 steps, 4,820 particles")
    tmp_csv = Path(tempfile.mkdtemp(prefix="rsph-sweep-csv-")) / "t.csv"
    tmp_csv.write_text("Part;Time [s];RunupZ [m];RunupX [m];Count\n0;0;1.5;3;4\n1;0.5;nan;nan;0\n2;1;0.5;2;3\n")
    vals = finite_values(tmp_csv, "RunupZ")
    check(vals == [(1.5,), (0.5,)], f"nan rows skipped, columns found by name without unit: {vals}")
    shutil.rmtree(tmp_csv.parent, ignore_errors=True)

    print(f"self-test: sweep tau_y {args.tau_y} Pa of {args.case} at dp {args.dp or 'of the case'}, tmax {args.tmax:g}")
    info, variants, results, md, interrupted = sweep(args)
    print("self-test: checks")
    check(not interrupted, "not interrupted")
    header, rows = read_table(args.out / "sweep.csv")
    check(header == HEADER, "sweep.csv header")
    check(len(rows) == 2, f"sweep.csv has 2 rows ({len(rows)})")
    numeric = [h for h in HEADER if h not in ("run", "label", "note")]
    for row in rows:
        d = dict(zip(header, row))
        check(d.get("exit code") == "0", f"run {d.get('run')}: exit code 0 ({d.get('exit code')!r}; note {d.get('note')!r})")
        bad = [h for h in numeric if num(d.get(h, "")) is None]
        check(not bad, f"run {d.get('run')}: every number finite" + (f" (not: {bad})" if bad else ""))
        check((num(d.get("steps", "")) or 0) > 0 and (num(d.get("particles", "")) or 0) > 0,
              f"run {d.get('run')}: {d.get('steps')} steps, {d.get('particles')} particles")
    taus = [num(dict(zip(header, r)).get("tau_y [Pa]", "")) for r in rows]
    check(len(rows) == 2 and taus == [float(f"{t:.9g}") for t in args.tau_y],
          f"the rows' tau_y are the two values asked for ({taus})")
    rho = info["rho"]
    for v in variants:
        root = parse_xml(v.xml).getroot()
        ph = find_phase(root, args.phase, v.xml)
        p = shown(v, info)
        for tag, want in (("tau_yield", p["tau_y"] / rho), ("visco", p["mu_h"] / rho), ("HBP_m", p["m"]), ("HBP_n", p["n"])):
            got = phase_value(ph, tag)
            check(got is not None and abs(got - want) <= 1e-9 * max(abs(want), 1e-300),
                  f"{v.xml.relative_to(args.out) if v.xml.is_relative_to(args.out) else v.xml}: {tag} = {got!r} (want {want:.12g}"
                  + (f" = {p['tau_y']:g}/{rho:g}" if tag == "tau_yield" else f" = {p['mu_h']:g}/{rho:g}" if tag == "visco" else "") + ")")
        was = phase_value(find_phase(parse_xml(args.case).getroot(), args.phase, args.case), "tau_yield")
        got = phase_value(ph, "tau_yield")
        if abs(p["tau_y"] / rho - (was or 0.0)) > 1e-9 * abs(p["tau_y"] / rho):
            check(got != was, f"run {v.k}: tau_yield {got!r} is not the case's {was!r}")
        diff = same_except_phase(args.case, v.xml, args.phase)
        check(diff is None, f"{v.xml.name} of run {v.k}: nothing else changed" + (f" ({diff})" if diff else ""))
        text = (v.rundir / "Run.out").read_text(errors="replace") if (v.rundir / "Run.out").is_file() else ""
        m = re.search(rf"Phase {args.phase} \(mkfluid {args.phase}\):.*?\btau_yield=(\S+)", text)
        got = num(m.group(1)) if m else None
        want = p["tau_y"] / rho
        check(got is not None and abs(got - want) <= 1e-6 * abs(want),
              f"run {v.k}: rsph's Run.out shows the phase's tau_yield={m.group(1) if m else None} (want {want:.7g})")
        if v.params["dp"] is not None:
            m = re.search(r"^Dp=(\S+)", text, re.M)
            check(m is not None and num(m.group(1)) == v.params["dp"],
                  f"run {v.k}: rsph's Run.out shows Dp={m.group(1) if m else None} (want {v.params['dp']:g})")
    if len(variants) == 2:
        check(variants[0].xml.read_text() != variants[1].xml.read_text(), "the two XMLs differ")
    md_rows = [ln for ln in (args.out / "sweep.md").read_text().splitlines() if ln.startswith("|")]
    check(len(md_rows) == 4, f"sweep.md: header, rule and 2 rows ({len(md_rows)} table lines)")
    for png in ("gauges.png", "runup.png"):
        check(is_png(args.out / png), f"{png} is a PNG")
    ok = all(checks)
    print(f"self-test: {sum(checks)}/{len(checks)} checks passed" + ("" if ok else f"; files kept in {args.out}"))
    if ok and made_tmp:
        shutil.rmtree(args.out, ignore_errors=True)
    return 0 if ok else 1


# ----------------------------------------------------------------------------------------------


def main(argv=None):
    ap = argparse.ArgumentParser(prog="sweep.py", description=__doc__.split("\n\n")[0], allow_abbrev=False,
                                 epilog="Details: the docstring at the top of tools/sweep.py.")
    ap.add_argument("case", help="the case, CASE_Def.xml")
    ap.add_argument("--phase", type=int, default=1, help="mkfluid of the <nnphases><phase> to edit (default 1)")
    ap.add_argument("--tau-y", dest="tau_y", type=float_list, help="yield stresses tau_y, Pa (comma list)")
    ap.add_argument("--mu-h", dest="mu_h", type=float_list, help="consistency / viscosity mu_H, Pa s (comma list)")
    ap.add_argument("--m", type=float_list, help="Papanastasiou exponents HBP_m, s (comma list)")
    ap.add_argument("--n", type=float_list, help="flow indices HBP_n (comma list)")
    ap.add_argument("--dp", type=float_list, help="particle spacings, m, given as -dp: to rsph run (comma list)")
    ap.add_argument("--tmax", type=float, help="-tmax: of every run, s (default: the case's TimeMax)")
    ap.add_argument("--out", help="output folder (default out/sweep; --self-test: a temporary folder)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs at a time (default: the number of cores)")
    ap.add_argument("--rsph", default=None, help="the rsph binary (default target/release/rsph of this repository, else rsph on PATH)")
    ap.add_argument("--gauge", help="name of the <swl> gauge (default: the case's first)")
    ap.add_argument("--runup", default="1172,-122,2294,1000", help="slope line x0,z0,x1,z1 for the run-up (default Lituya2D's)")
    ap.add_argument("--slidemk", help="global mk of the slide (default: --phase + 1)")
    ap.add_argument("--watermk", default="1", help="global mk of the water (default 1)")
    ap.add_argument("--belowz", type=float, default=-100.0, help="height for the slide fraction below (default -100)")
    ap.add_argument("--rsph-arg", action="append", default=[], help="one more argument for every rsph run (repeatable)")
    ap.add_argument("--dry-run", action="store_true", help="print the variants and write their XMLs; run nothing")
    ap.add_argument("--self-test", action="store_true", help="a 2-value tau-y sweep that checks the table and XMLs")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    if args.rsph is None:
        local = REPO / "target" / "release" / "rsph"
        args.rsph = str(local) if local.is_file() else "rsph"
    try:
        if args.self_test:
            return self_test(args)
        if args.out is None:
            args.out = "out/sweep"
        _, _, results, _, interrupted = sweep(args)
        if interrupted:
            return 130
        if results is not None and any(r.get("exit") != 0 for r in results.values()):
            return 1
        return 0
    except SweepError as e:
        print(f"sweep.py: {e}", file=sys.stderr)
        return 2
    except ET.ParseError as e:
        print(f"sweep.py: {args.case}: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sweep.py: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
