#!/usr/bin/env python3
"""sdg reconstruct against CGAL's Advancing Front Surface Reconstruction (docs/performance.md).

In one run, on the same inputs, times `sdg reconstruct` (the full exact
pipeline, Steps 1-7) and `sdg-afsr` (CGAL's advancing_front_surface_reconstruction
with default parameters, tools/afsr/afsr_main.cpp). Both programs read the
points with the same exact reader and write a mesh, so the wall times compare
like with like. Every measurement runs under /usr/bin/time -v (wall time, peak
resident memory); each is repeated --runs times and the median is reported.

Inputs: uniform random sphere samples (sdg-sample sphere N --seed 1) of the
given sizes, a varying-density sphere sample (density 1:10 from pole to pole,
deterministic formula below), and the real scans in SDG_DATA_DIR/xyz (skipped
with a message when the folder is absent).

A second table, on one sphere (--scaling-size, default the largest size up to
10^5): sdg with --threads 1 and with --threads N (N = the machine's cores,
at least 2), the speed-up, and sdg with --threads N --trace, the trace
overhead against the run without it, the trace's size; each with its peak
memory. The same --runs, the three variants alternating.

Prints the tables and writes them into docs/performance.md between the markers
<!-- bench:begin --> and <!-- bench:end --> (--doc '' to skip).

Usage: tools/bench/afsr_compare.py [--build build] [--sizes 1000 10000 100000 1000000]
       [--runs 3] [--large-runs N] [--threads T] [--timeout S] [--data ../shared/data] [--doc docs/performance.md]
       [--scaling-size N (0: no second table)]
"""
import argparse
import datetime
import json
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def varying_density_sphere(n, path):
    """n points on the unit sphere, density growing linearly 1 -> 10 from z=1 to z=-1.

    With s = (1-z)/2 and density f(s) = 1 + 9 s, the share of points above s is
    (s + 4.5 s^2) / 5.5; point i takes u = (i + 1/2)/n of it and the golden-angle
    longitude of the Fibonacci sphere. Six decimals, plain arithmetic only."""
    k = 9.0
    golden = math.pi * (3.0 - math.sqrt(5.0))
    with open(path, "w") as out:
        for i in range(n):
            u = (i + 0.5) / n
            s = (-1.0 + math.sqrt(1.0 + 2.0 * k * u * (1.0 + k / 2.0))) / k
            z = 1.0 - 2.0 * s
            r = math.sqrt(max(0.0, 1.0 - z * z))
            out.write("%.6f %.6f %.6f\n" % (r * math.cos(golden * i), r * math.sin(golden * i), z))


def time_v(cmd, timeout):
    """Runs cmd under /usr/bin/time -v; returns (wall seconds, peak RSS KiB, stdout) or None on timeout."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as t:
        try:
            p = subprocess.run(["/usr/bin/time", "-v", "-o", t.name] + cmd, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return None
        if p.returncode != 0:
            sys.exit("afsr_compare: %s failed (%d): %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))
        text = open(t.name).read()
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", text).group(1)
    seconds = 0.0
    for part in wall.split(":"):
        seconds = seconds * 60 + float(part)
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1))
    return seconds, rss, p.stdout


def measure(name, points, path, args, work):
    row = {"name": name, "points": points, "sdg": [], "afsr": [], "steps": [], "faces": None, "afsr_faces": None}
    runs = args.large_runs if points >= 1000000 and args.large_runs else args.runs
    for r in range(runs):
        report = os.path.join(work, "report.json")
        res = time_v([os.path.join(args.build, "sdg"), "reconstruct", path, "-o", os.path.join(work, "sdg.ply"),
                      "--report", report] + (["--threads", str(args.threads)] if args.threads else []),
                     args.timeout)
        if res is None:
            row["sdg_timeout"] = True
            break
        rep = json.load(open(report))
        row["sdg"].append(res[:2])
        row["steps"].append([s["seconds"] for s in rep["stages"]])
        row["faces"] = rep["mesh"]["faces"]
        print("  %s run %d: sdg %.2f s %.0f MiB" % (name, r + 1, res[0], res[1] / 1024), flush=True)
    for r in range(runs):
        res = time_v([os.path.join(args.build, "sdg-afsr"), path, os.path.join(work, "afsr.off")], args.timeout)
        if res is None:
            row["afsr_timeout"] = True
            break
        row["afsr"].append(res[:2])
        row["afsr_faces"] = int(res[2].split()[0])
        print("  %s run %d: afsr %.2f s %.0f MiB" % (name, r + 1, res[0], res[1] / 1024), flush=True)
    return row


def measure_scaling(points, path, args, work):
    """sdg alone on one input: --threads 1, --threads N, and --threads N --trace; alternating runs."""
    many = max(2, os.cpu_count() or 1)
    variants = [("1 thread", ["--threads", "1"]), ("%d threads" % many, ["--threads", str(many)]),
                ("trace", ["--threads", str(many), "--trace", os.path.join(work, "trace.jsonl")])]
    row = {"points": points, "threads": many, "runs": {name: [] for name, _ in variants}, "trace_bytes": None}
    for r in range(args.runs):
        for name, extra in variants:
            res = time_v([os.path.join(args.build, "sdg"), "reconstruct", path, "-o", os.path.join(work, "sdg.ply")]
                         + extra, args.timeout)
            if res is None:
                row["timeout"] = name
                return row
            row["runs"][name].append(res[:2])
            if name == "trace":
                row["trace_bytes"] = os.path.getsize(os.path.join(work, "trace.jsonl"))
                os.remove(os.path.join(work, "trace.jsonl"))
            print("  scaling run %d, %s: sdg %.2f s %.0f MiB" % (r + 1, name, res[0], res[1] / 1024), flush=True)
    return row


def scaling_table(row, args):
    names = list(row["runs"])
    wall = {n: med([w for w, _ in row["runs"][n]]) for n in names}
    peak = {n: med([m / 1024 for _, m in row["runs"][n]]) for n in names}
    one, many, trace = names
    speedup = wall[one] / wall[many] if wall[one] and wall[many] else None
    overhead = wall[trace] / wall[many] if wall[trace] and wall[many] else None
    lines = ["| sphere points | runs | %s (s) | %s (s) | speed-up 1 → %d | peak MiB 1 / %d threads "
             "| with `--trace` (s) | trace overhead | trace (MiB) | peak MiB with `--trace` |" % (
                 one, many, row["threads"], row["threads"]),
             "|---|---|---|---|---|---|---|---|---|---|"]
    lines.append("| %d | %d | %s | %s | %s | %s / %s | %s | %s | %s | %s |" % (
        row["points"], len(row["runs"][one]), fmt(wall[one]), fmt(wall[many]),
        fmt(speedup) + " ×" if speedup else "—", fmt(peak[one], 0), fmt(peak[many], 0), fmt(wall[trace]),
        fmt(overhead) + " ×" if overhead else "—",
        fmt(row["trace_bytes"] / 2 ** 20, 0) if row["trace_bytes"] is not None else "—", fmt(peak[trace], 0)))
    if row.get("timeout"):
        lines.append("\n(%s: timeout after %d s)" % (row["timeout"], args.timeout))
    return "\n".join(lines)


def med(values):
    return statistics.median(values) if values else None


def fmt(x, digits=2):
    return "—" if x is None else ("%.*f" % (digits, x))


def table(rows, args):
    lines = []
    lines.append("| input | points | runs | sdg wall (s) | sdg peak (MiB) | steps 1–7 (s) | AFSR wall (s) | AFSR peak (MiB) "
                 "| sdg / AFSR | growth exponent sdg (AFSR) | faces sdg / AFSR |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    prev = None
    for row in rows:
        sw = med([w for w, _ in row["sdg"]])
        sm = med([m / 1024 for _, m in row["sdg"]])
        aw = med([w for w, _ in row["afsr"]])
        am = med([m / 1024 for _, m in row["afsr"]])
        steps = ["%.2f" % med([s[k] for s in row["steps"]]) for k in range(7)] if row["steps"] else []
        if row.get("sdg_timeout"):
            sw_text = "> %d (timeout)" % args.timeout
        else:
            sw_text = fmt(sw)
        ratio = fmt(sw / aw, 1) if sw and aw else "—"
        growth = "—"
        if prev and row["name"].startswith("sphere") and prev[0]:
            n0, s0, a0 = prev
            e_s = math.log(sw / s0) / math.log(row["points"] / n0) if sw and s0 else None
            e_a = math.log(aw / a0) / math.log(row["points"] / n0) if aw and a0 else None
            growth = "%s (%s)" % (fmt(e_s), fmt(e_a))
        if row["name"].startswith("sphere"):
            prev = (row["points"], sw, aw)
        lines.append("| %s | %d | %d | %s | %s | %s | %s | %s | %s | %s | %s / %s |" % (
            row["name"], row["points"], max(len(row["sdg"]), len(row["afsr"])), sw_text, fmt(sm, 0),
            " ".join(steps) if steps else "—", fmt(aw), fmt(am, 0), ratio, growth,
            row["faces"] if row["faces"] is not None else "—",
            row["afsr_faces"] if row["afsr_faces"] is not None else "—"))
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--sizes", type=int, nargs="*", default=[1000, 10000, 100000, 1000000])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--large-runs", type=int, default=0, help="runs for inputs of 10^6 points and more (default: --runs)")
    ap.add_argument("--threads", type=int, default=0, help="sdg --threads (default: sdg's own default)")
    ap.add_argument("--timeout", type=int, default=3600, help="seconds per run before it counts as not finished")
    ap.add_argument("--varying", type=int, default=10000, help="points of the varying-density sample (0: none)")
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    ap.add_argument("--max-scan-points", type=int, default=0, help="skip real scans larger than this (0: none skipped)")
    ap.add_argument("--doc", default=os.path.join(ROOT, "docs", "performance.md"))
    ap.add_argument("--scaling-size", type=int, default=None,
                    help="sphere size of the threads and --trace table (default: the largest size <= 100000; 0: none)")
    args = ap.parse_args()
    if args.scaling_size is None:
        small = [n for n in args.sizes if n <= 100000]
        args.scaling_size = max(small) if small else 0

    with tempfile.TemporaryDirectory() as work:
        inputs = []
        for n in args.sizes:
            path = os.path.join(work, "sphere%d.xyz" % n)
            subprocess.run([os.path.join(args.build, "sdg-sample"), "sphere", str(n), "--seed", "1", "-o", path],
                           check=True, stdout=subprocess.DEVNULL)
            inputs.append(("sphere", n, path))
        if args.varying:
            path = os.path.join(work, "varying%d.xyz" % args.varying)
            varying_density_sphere(args.varying, path)
            inputs.append(("varying-density sphere", args.varying, path))
        scans = os.path.join(args.data, "xyz")
        if os.path.isdir(scans):
            for f in sorted(os.listdir(scans)):
                path = os.path.join(scans, f)
                n = sum(1 for line in open(path) if line.strip())
                if args.max_scan_points and n > args.max_scan_points:
                    print("afsr_compare: %s (%d points) skipped (--max-scan-points)" % (f, n))
                    continue
                inputs.append(("scan " + f, n, path))
        else:
            print("afsr_compare: %s absent, real scans skipped" % scans)
        rows = []
        for name, n, path in inputs:
            print("%s (%d points)" % (name, n), flush=True)
            rows.append(measure(name, n, path, args, work))
        scaling = None
        if args.scaling_size:
            path = os.path.join(work, "sphere%d.xyz" % args.scaling_size)
            if not os.path.exists(path):
                subprocess.run([os.path.join(args.build, "sdg-sample"), "sphere", str(args.scaling_size), "--seed", "1",
                                "-o", path], check=True, stdout=subprocess.DEVNULL)
            print("threads and --trace (sphere, %d points)" % args.scaling_size, flush=True)
            scaling = measure_scaling(args.scaling_size, path, args, work)

    load = os.getloadavg()
    header = ("Measured %s UTC on %d cores, load average at the end %.1f / %.1f / %.1f (1/5/15 min); "
              "`%s`; median of the runs, wall time and peak resident memory from `/usr/bin/time -v`; "
              "steps 1–7 from `sdg reconstruct --report` (median per step). Growth exponent: "
              "log(t₂/t₁)/log(n₂/n₁) against the previous sphere size." % (
                  datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), os.cpu_count(), load[0], load[1], load[2],
                  " ".join(["tools/bench/afsr_compare.py"] + sys.argv[1:])))
    text = header + "\n\n" + table(rows, args)
    if scaling:
        text += ("\n\nThreads and `--trace` on the %d-point sphere (median of the runs; the three variants "
                 "alternate; the trace overhead is the `--trace` run against the run with as many threads "
                 "without it):\n\n" % args.scaling_size) + scaling_table(scaling, args)
    print()
    print(text)
    if args.doc:
        doc = open(args.doc).read()
        begin, end = "<!-- bench:begin -->", "<!-- bench:end -->"
        if begin in doc and end in doc:
            doc = doc[:doc.index(begin) + len(begin)] + "\n" + text + "\n" + doc[doc.index(end):]
        else:
            doc += "\n" + begin + "\n" + text + "\n" + end + "\n"
        open(args.doc, "w").write(doc)
        print("\nwritten to %s" % args.doc)


if __name__ == "__main__":
    main()
