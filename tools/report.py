#!/usr/bin/env python3
"""Speed against error: rsph (and DualSPHysics, where its binaries are at hand) on three cases
with independent references, each at three or more resolutions, in one table and charts.

    python3 tools/report.py [--out DIR] [--cases dambreak,channel,lituya] [--threads T]
        [--dsph | --no-dsph] [--reuse] [--full] [--scaling] [--dps [CASE:]LIST] [--add CASE:CODE:DP:DIR]
        [--rsph BIN] [--dry-run]

Cases and references (every case is a file of xml-cases/, changed only as said here):
  dambreak  CaseDambreakVal2D (2D dam break, column 1 x 2 m) to 0.65 s at dp 0.04, 0.02, 0.01
            (--full adds 0.005). Error: RMS of the water front (largest x of the fluid)
            against Koshizuka & Oka's experiment (1996) over its points with t <= 0.65 s; also
            against the real DualSPHysics v5.4 run at dp 0.01 in ../shared/refdata/dsph-runs
            (its post/front.csv, every 0.01 s).
  channel   CasePoiseuilleNN (the HBP multiphase solver's Poiseuille channel, g = 0.1 m/s^2,
            nu = 0.1 m^2/s, periodic, DBC walls) with both phases an HBP Bingham fluid,
            tau_y/rho = 0.02 Pa m^3/kg, m = 100 s, SPH velocity gradients, to 5 s (steady to
            0.1%) at dp 0.05, 0.04, 0.025. Error: relative L2 of the mean x velocity per dp-wide
            height bin against the analytic ideal Bingham profile between the no-slip walls of
            DBC, 0.40 dp inside the first boundary rows (measured by compat-tests'
            nn_poiseuille).
  lituya    Lituya2D (the HBP landslide section) over its 40 s at dp 16, 8, 4 (--full adds 2).
            Errors: the wave peak at x = 885 m against the experiment's 152 m (Fritz 2001) and
            the run-up against its 524 m, relative.

Every run: `rsph gencase` makes the particles once per case and resolution; rsph and
DualSPHysics (v5.4 CPU for the Newtonian dam break, v5.0-NNewtonian for the HBP cases) run
from those same files, with the same -tmax and -tout, --threads threads each (default 2).
The time reported is the solver's wall time from start to exit (the particles already made);
'us/p-step' is DualSPHysics' own "Simulation Runtime" per particle and step, from each Run.out.
The observed order between two resolutions is ln(e1/e2)/ln(dp1/dp2).

--scaling adds how the cost grows with size: the 3D CaseDambreak at about 20 thousand to 1
million particles, 0.01 s each (a few tens of steps), time per particle-step and peak memory
per particle (the process' peak resident set), rsph against DualSPHysics v5.4 CPU.

Output: OUT/report.md (printed too), OUT/report.csv (';'), OUT/<case>.png (log10 error
against log10 wall time, rsph and DualSPHysics) and, with --scaling, OUT/scaling.csv/.png.
OUT defaults to out/report. --reuse keeps a run whose folder already holds this report's
record of the same command (report_run.json) instead of running it again; --dry-run prints the
commands only. --add CASE:CODE:DP:DIR puts a run made elsewhere (`tools/lituya.sh 2`, say)
in the table (its time is its Run.out's Total Runtime). DualSPHysics runs need ../shared/dualsphysics (--no-dsph skips them); the
dam break's references need ../shared/refdata (else its errors are left empty, said in the
table).
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SHARED = ROOT.parent / "shared"
RSPH = ROOT / "target" / "release" / "rsph"
DSPH = {
    "v5.4": SHARED / "dualsphysics" / "linux" / "DualSPHysics5.4CPU_linux64",
    "nn": SHARED / "dualsphysics" / "linux" / "DualSPHysics5.0_NNewtonianCPU_linux64",
}
EXP_KO = SHARED / "refdata" / "dualsphysics_main" / "EXP_X-DamTipPosition_Koshizuka_Oka1996.txt"
DSPH_FRONT = SHARED / "refdata" / "dsph-runs" / "dambreak2d_val_dp001" / "post" / "front.csv"

# The analytic ideal Bingham channel (--cases channel).
G, NU, TAU_Y, HBP_M, WALL_DP = 0.1, 0.1, 0.02, 100.0, 0.40


def case(name):
    return {
        "dambreak": dict(xml=ROOT / "xml-cases/CaseDambreakVal2D/CaseDambreakVal2D_Def.xml", dsph="v5.4",
                         dps=[0.04, 0.02, 0.01], full=[0.005], tmax=0.65, tout=0.01, edit=None),
        "channel": dict(xml=ROOT / "xml-cases/CasePoiseuilleNN/CasePoiseuilleNN_Def.xml", dsph="nn",
                        dps=[0.05, 0.04, 0.025], full=[], tmax=5.0, tout=1.0, edit=bingham_channel),
        "lituya": dict(xml=ROOT / "xml-cases/Lituya2D/Lituya2D_Def.xml", dsph="nn",
                       dps=[16, 8, 4], full=[2], tmax=40.0, tout=0.5, edit=None),
    }[name]


def bingham_channel(text):
    """CasePoiseuilleNN with both phases tau_y/rho = TAU_Y, HBP_m = HBP_M and SPH gradients."""
    for a, b in [('<tau_yield value="0.000"', f'<tau_yield value="{TAU_Y}"'), ('<tau_yield value="0.04"', f'<tau_yield value="{TAU_Y}"'),
                 ('<HBP_m value="1"', f'<HBP_m value="{HBP_M:g}"'), ('<HBP_m value="10"', f'<HBP_m value="{HBP_M:g}"'),
                 ('key="VelocityGradientType" value="1"', 'key="VelocityGradientType" value="2"')]:
        if a not in text:
            sys.exit(f"report: CasePoiseuilleNN_Def.xml no longer holds {a!r}; update tools/report.py")
        text = text.replace(a, b)
    return text


def bingham_profile(z, zw0, zw1):
    """Steady plane Poiseuille of an ideal Bingham fluid between no-slip walls zw0 < zw1,
    driven by the body force G: shear stress/rho = G*(zc - z), a plug where it is below TAU_Y."""
    half, zc = 0.5 * (zw1 - zw0), 0.5 * (zw0 + zw1)
    zp = min(TAU_Y / G, half)
    y = min(abs(z - zc), half)
    y = max(y, zp)
    # u(y) = G/(2 nu) (half^2 - y^2) - TAU_Y/nu (half - y), y >= zp (the plug takes u(zp))
    return G / (2 * NU) * (half * half - y * y) - TAU_Y / NU * (half - y)


def run_out_value(text, key):
    m = re.search(re.escape(key) + r"\.*: *([0-9.,eE+-]+)", text)
    return float(m.group(1).replace(",", "")) if m else math.nan


def execute(cmd, folder, args, log):
    """Runs `cmd` (unless --reuse finds the same command recorded in `folder`); returns the
    record: wall time, peak RSS, exit code."""
    rec_path = folder / "report_run.json"
    if args.reuse and rec_path.exists():
        rec = json.loads(rec_path.read_text())
        if rec.get("cmd") == [str(c) for c in cmd] and rec.get("rc") == 0:
            return rec
    if args.dry_run:
        print(" ".join(str(c) for c in cmd))
        return {"cmd": [str(c) for c in cmd], "rc": None, "wall": math.nan, "peak_kb": math.nan}
    folder.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    with open(folder / log, "w") as f:
        p = subprocess.Popen([str(c) for c in cmd], stdout=f, stderr=subprocess.STDOUT, cwd=ROOT)
        _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    rc = os.waitstatus_to_exitcode(status)
    rec = {"cmd": [str(c) for c in cmd], "rc": rc, "wall": wall, "peak_kb": ru.ru_maxrss}
    if rc == 0:
        rec_path.write_text(json.dumps(rec))
    else:
        print(f"report: {' '.join(rec['cmd'])} failed (exit {rc}); see {folder / log}", file=sys.stderr)
    return rec


def gencase(c, dp, base, args):
    """The case's particles at `dp` (rsph gencase), shared by both solvers. Returns GC/NAME."""
    folder = base / f"gc_dp{dp:g}"
    xml = c["xml"]
    if c["edit"]:
        folder.mkdir(parents=True, exist_ok=True)
        xml = folder / c["xml"].name
        xml.write_text(c["edit"](c["xml"].read_text()))
    stem = c["xml"].name.removesuffix("_Def.xml")
    execute([RSPH, "gencase", xml, folder / stem, f"-dp:{dp:g}"], folder, args, "gencase.log")
    return folder / stem


def solve(name, code, c, gc, dp, base, args):
    given = args.add.get((name, code, dp))
    out = given or base / f"{code}_dp{dp:g}"
    common = [f"-tmax:{c['tmax']:g}", f"-tout:{c['tout']:g}", f"-ompthreads:{args.threads}"]
    if given:
        # A run made elsewhere (--add): its own Run.out gives the time, the process' peak is unknown.
        text = (out / "Run.out").read_text(errors="replace")
        rec = {"rc": 0 if "Finished execution (code=0)" in text else 1, "wall": run_out_value(text, "Total Runtime"), "peak_kb": math.nan}
    else:
        if code == "rsph":
            cmd = [RSPH, "run", gc, out, *common, "--quiet"]
        else:
            cmd = [DSPH[c["dsph"]], gc, out, "-dirdataout", "data", "-svres", *common]
        rec = execute(cmd, out, args, "solver.log")
    text = (out / "Run.out").read_text(errors="replace") if (out / "Run.out").exists() else ""
    steps, parts, sim = (run_out_value(text, k) for k in ("Steps of simulation", "Particles of simulation (initial)", "Simulation Runtime"))
    return dict(out=out, rc=rec["rc"], wall=rec["wall"], peak_kb=rec["peak_kb"], steps=steps, particles=parts,
                us=1e6 * sim / (steps * parts) if steps and parts else math.nan)


def read_csv(path, sep=";"):
    rows = [l.split(sep) for l in Path(path).read_text(errors="replace").splitlines() if l.strip()]
    return rows[0], rows[1:]


def interp(xs, ys, x):
    if not xs or x < xs[0] or x > xs[-1]:
        return math.nan
    for k in range(1, len(xs)):
        if xs[k] >= x:
            a = (x - xs[k - 1]) / (xs[k] - xs[k - 1]) if xs[k] > xs[k - 1] else 0.0
            return ys[k - 1] + a * (ys[k] - ys[k - 1])
    return ys[-1]


def rms(pairs):
    pairs = [(a, b) for a, b in pairs if not (math.isnan(a) or math.isnan(b))]
    return math.sqrt(sum((a - b) ** 2 for a, b in pairs) / len(pairs)) if pairs else math.nan


def landslide(out, extra, args):
    post = out / "post"
    cmd = [RSPH, "landslide", "-dirin", out, *extra, "-savecsv", post / "R"]
    if args.dry_run:
        print(" ".join(str(c) for c in cmd))
        return post / "R"
    post.mkdir(exist_ok=True)
    with open(post / "landslide.txt", "w") as f:
        subprocess.run([str(c) for c in cmd], stdout=f, stderr=subprocess.STDOUT, check=True)
    return post / "R"


def errors_dambreak(out, args):
    """(RMS against the experiment, RMS against DualSPHysics' dp 0.01 run), m."""
    r = landslide(out, ["-slidemk:1", "-slidemin:0"], args)
    if args.dry_run:
        return math.nan, math.nan
    h, rows = read_csv(f"{r}_SlideFront.csv")
    t = [float(x[h.index("Time [s]")]) for x in rows]
    fx = [float(x[h.index("FrontX [m]")]) for x in rows]
    e_exp = e_ref = math.nan
    if EXP_KO.exists():
        pts = [l.split() for l in EXP_KO.read_text(errors="replace").splitlines()[2:] if l.strip()]
        pts = [(float(a), float(b)) for a, b in pts if float(a) <= 0.65]
        e_exp = rms((interp(t, fx, a), b) for a, b in pts)
    if DSPH_FRONT.exists():
        hh, rr = read_csv(DSPH_FRONT)
        ref = [(float(x[1]), float(x[4])) for x in rr if float(x[1]) <= 0.65]
        e_ref = rms((interp(t, fx, a), b) for a, b in ref)
    return e_exp, e_ref


def errors_channel(out, dp, args):
    """(relative L2 against the analytic Bingham profile, its plug speed error)."""
    csvb = out / "post" / "channel"
    cmd = [RSPH, "partvtk", "-dirin", out, "-onlytype:-all,+fluid", "-vars:-all,+vel", "-savecsv", csvb]
    if args.dry_run:
        print(" ".join(str(c) for c in cmd))
        return math.nan, math.nan
    (out / "post").mkdir(exist_ok=True)
    subprocess.run([str(c) for c in cmd], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, check=True)
    last = sorted((out / "post").glob("channel_*.csv"))[-1]
    lines = [l for l in last.read_text().splitlines() if l.strip()]
    k = next(i for i, l in enumerate(lines) if l.startswith("Pos.x"))
    head = lines[k].split(";")
    iz, iv = head.index("Pos.z [m]"), head.index("Vel.x [m/s]")
    bins = {}
    for l in lines[k + 1:]:
        f = l.split(";")
        b = int(float(f[iz]) / dp)
        bins.setdefault(b, []).append(float(f[iv]))
    zw0, zw1 = WALL_DP * dp, 1.0 - WALL_DP * dp
    z = [(b + 0.5) * dp for b in sorted(bins)]
    u = [sum(bins[b]) / len(bins[b]) for b in sorted(bins)]
    a = [bingham_profile(x, zw0, zw1) for x in z]
    l2 = math.sqrt(sum((p - q) ** 2 for p, q in zip(u, a)) / sum(q * q for q in a))
    return l2, (max(u) - max(a)) / max(a)


def errors_lituya(out, args):
    """(wave peak error against 152 m, run-up error against 524 m), relative; and both values."""
    r = landslide(out, ["-slidemk:2", "-watermk:1", "-runup:1172,-122,2294,1000"], args)
    if args.dry_run:
        return math.nan, math.nan, math.nan, math.nan
    h, rows = read_csv(out / "GaugesSWL_x885.csv")
    peak = max(float(x[3]) for x in rows)
    h, rows = read_csv(f"{r}_Runup.csv")
    vals = [float(x[2]) for x in rows if x[2].strip().lower() != "nan"]
    runup = max(vals) if vals else math.nan
    return (peak - 152) / 152, (runup - 524) / 524, peak, runup


def order(e1, e2, dp1, dp2):
    try:
        return math.log(abs(e1) / abs(e2)) / math.log(dp1 / dp2)
    except (ValueError, ZeroDivisionError):
        return math.nan


def fmt(x, spec):
    return "" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def pct(x, spec):
    s = fmt(100 * x, "+" + spec)
    return s + " %" if s else ""


def plot(out, series, title, xlabel, ylabel, png):
    """One chart with `rsph plot`, from per-code CSVs of (x, y)."""
    files = []
    for label, pts in series:
        if not pts:
            continue
        f = out / f"{png.stem}_{re.sub('[^A-Za-z0-9]+', '_', label)}.csv"
        f.write_text("x;y\n" + "".join(f"{x};{y}\n" for x, y in pts))
        files.append((f, label))
    if not files:
        return
    cmd = [str(RSPH), "plot", *[f"{f}:x:y" for f, _ in files]]
    for _, label in files:
        cmd += ["--label", label]
    cmd += ["--style", "both"] * len(files)
    cmd += ["--title", title, "--xlabel", xlabel, "--ylabel", ylabel, "-o", str(png)]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, check=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="out/report")
    ap.add_argument("--cases", default="dambreak,channel,lituya")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--dsph", dest="dsph", action="store_true", default=None)
    ap.add_argument("--no-dsph", dest="dsph", action="store_false")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--scaling", action="store_true")
    ap.add_argument("--rsph", help="the rsph binary to run (default: target/release/rsph, built first)")
    ap.add_argument("--dps", action="append", default=[], metavar="[CASE:]LIST",
                    help="resolutions to run instead of the case's list: `lituya:16,8` (or LIST for every case)")
    ap.add_argument("--add", action="append", default=[], metavar="CASE:CODE:DP:DIR",
                    help="a finished run folder (of this case, code rsph or dsph, at DP, with the same tmax) to use instead of running it")
    ap.add_argument("--dry-run", action="store_true")
    args = ap.parse_args()
    adds = {}
    for a in args.add:
        k = a.split(":", 3)
        if len(k) != 4 or k[1] not in ("rsph", "dsph") or not (Path(k[3]) / "Run.out").exists():
            sys.exit(f"report: --add {a}: expected CASE:rsph|dsph:DP:DIR with DIR/Run.out")
        adds[(k[0], k[1], float(k[2]))] = Path(k[3]).resolve()
    args.add = adds
    out = (ROOT / args.out) if not Path(args.out).is_absolute() else Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    global RSPH
    if args.rsph:
        RSPH = Path(args.rsph).resolve()
    elif not args.dry_run:
        subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    have_dsph = all(p.exists() for p in DSPH.values())
    use_dsph = have_dsph if args.dsph is None else args.dsph
    if use_dsph and not have_dsph:
        sys.exit(f"report: --dsph given but {DSPH['v5.4'].parent} lacks the DualSPHysics binaries")
    codes = ["rsph"] + (["dsph"] if use_dsph else [])
    rows = []
    md = ["# Speed against error", "",
          f"{subprocess.run([str(RSPH), '--version'], capture_output=True, text=True).stdout.strip() if not args.dry_run else ''}; "
          f"{args.threads} threads each; {time.strftime('%Y-%m-%d')}; {os.cpu_count()} cores. "
          "Time: the solver's wall time (particles made beforehand by `rsph gencase`, the same files for both codes).", ""]
    for name in [c.strip() for c in args.cases.split(",") if c.strip()]:
        c = case(name)
        given = [d.split(":", 1)[-1] for d in args.dps if ":" not in d or d.split(":", 1)[0] == name]
        own = [float(x) for x in given[-1].split(",")] if given else c["dps"] + (c["full"] if args.full else [])
        dps = own + sorted({dp for (n, _, dp) in args.add if n == name} - set(own), reverse=True)
        base = out / name
        md += [f"## {name}", ""]
        if name == "dambreak":
            md += ["| code | dp (m) | particles | steps | wall (s) | us/p-step | front RMS vs experiment (m) | order | front RMS vs DualSPHysics dp 0.01 (m) |",
                   "|---|---|---|---|---|---|---|---|---|"]
        elif name == "channel":
            md += ["| code | dp (m) | particles | steps | wall (s) | us/p-step | rel. L2 vs analytic | order | plug speed error |",
                   "|---|---|---|---|---|---|---|---|---|"]
        else:
            md += ["| code | dp (m) | particles | steps | wall (s) | us/p-step | wave peak (m) | error vs 152 m | order | run-up (m) | error vs 524 m |",
                   "|---|---|---|---|---|---|---|---|---|---|---|"]
        series = []
        gcs = {dp: gencase(c, dp, base, args) for dp in own}
        for code in codes:
            prev = None
            pts = []
            for dp in dps:
                if dp not in own and (name, code, dp) not in args.add:
                    continue
                r = solve(name, code, c, gcs.get(dp), dp, base, args)
                if r["rc"] != 0 and not args.dry_run:
                    md.append(f"| {code} | {dp:g} | | | | | run failed (exit {r['rc']}) | | |")
                    continue
                if name == "dambreak":
                    e, e2 = errors_dambreak(r["out"], args)
                    extra = [fmt(e, ".4f"), "", fmt(e2, ".4f")]
                elif name == "channel":
                    e, e2 = errors_channel(r["out"], dp, args)
                    extra = [fmt(e, ".4f"), "", pct(e2, ".2f")]
                else:
                    e, e2, peak, runup = errors_lituya(r["out"], args)
                    extra = [fmt(peak, ".1f"), pct(e, ".1f"), "", fmt(runup, ".0f"), pct(e2, ".1f")]
                p = order(prev[1], e, prev[0], dp) if prev else math.nan
                extra[1 if name != "lituya" else 2] = fmt(p, ".2f")
                prev = (dp, e)
                rows.append([name, code, dp, r["particles"], r["steps"], r["wall"], r["us"], e, e2, p])
                md.append("| " + " | ".join([code, f"{dp:g}", fmt(r["particles"], ",.0f"), fmt(r["steps"], ",.0f"), fmt(r["wall"], ".1f"), fmt(r["us"], ".3f"), *extra]) + " |")
                if not math.isnan(e) and e != 0 and r["wall"] > 0:
                    pts.append((math.log10(r["wall"]), math.log10(abs(e))))
            series.append(("rsph" if code == "rsph" else {"v5.4": "DualSPHysics v5.4", "nn": "DualSPHysics v5.0-NNewtonian"}[c["dsph"]], pts))
        md.append("")
        if not args.dry_run:
            plot(out, series, f"{name}: error against time", "log10 wall time (s)", "log10 |error|", out / f"{name}.png")
            md += [f"![{name}]({name}.png)", ""]
    if args.scaling:
        md += scaling(out, codes, args)
    (out / "report.csv").write_text("case;code;dp;particles;steps;wall_s;us_per_particle_step;error;error2;order\n"
                                    + "".join(";".join(str(x) for x in r) + "\n" for r in rows))
    (out / "report.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


def scaling(out, codes, args):
    """The 3D dam break from about 2e4 to 1e6 particles: us per particle-step and peak bytes per particle."""
    xml = ROOT / "xml-cases/CaseDambreak3D/CaseDambreak3D_Def.xml"
    base = out / "scaling"
    c = dict(xml=xml, dsph="v5.4", tmax=0.01, tout=0.01, edit=None)
    md = ["## Cost against size: 3D dam break, 0.01 s", "",
          "| code | dp (m) | particles | steps | us/p-step | peak memory (MiB) | bytes/particle |", "|---|---|---|---|---|---|---|"]
    lines = ["code;dp;particles;steps;us_per_particle_step;peak_mib;bytes_per_particle"]
    series = {code: [] for code in codes}
    mem = {code: [] for code in codes}
    for dp in [0.03, 0.02, 0.0125, 0.009, 0.0078, 0.0048]:
        gc = gencase(c, dp, base, args)
        for code in codes:
            r = solve("scaling", code, c, gc, dp, base, args)
            bpp = r["peak_kb"] * 1024 / r["particles"] if r["particles"] else math.nan
            md.append("| " + " | ".join([code, f"{dp:g}", fmt(r["particles"], ",.0f"), fmt(r["steps"], ",.0f"), fmt(r["us"], ".3f"), fmt(r["peak_kb"] / 1024, ".1f"), fmt(bpp, ".0f")]) + " |")
            lines.append(";".join(str(x) for x in [code, dp, r["particles"], r["steps"], r["us"], r["peak_kb"] / 1024, bpp]))
            if r["particles"] and not math.isnan(r["us"]):
                series[code].append((math.log10(r["particles"]), r["us"]))
                mem[code].append((math.log10(r["particles"]), bpp))
    (out / "scaling.csv").write_text("\n".join(lines) + "\n")
    if not args.dry_run:
        names = {"rsph": "rsph", "dsph": "DualSPHysics v5.4"}
        plot(out, [(names[k], v) for k, v in series.items()], "3D dam break: time per particle-step", "log10 particles", "us per particle-step", out / "scaling.png")
        plot(out, [(names[k], v) for k, v in mem.items()], "3D dam break: peak memory per particle", "log10 particles", "bytes per particle", out / "scaling_memory.png")
        md += ["![scaling](scaling.png) ![memory](scaling_memory.png)", ""]
    return md + [""]


if __name__ == "__main__":
    main()
