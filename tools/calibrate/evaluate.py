#!/usr/bin/env python3
"""Corpus evaluation: every input of a corpus file, reconstructed by sdg under
each named configuration and by CGAL's Advancing Front reconstruction
(sdg-afsr) on the same points in the same run; per run the mesh's pieces,
boundary loops, bow-tie vertices, unused points, whether its topology is the
true one, and (with --verify) whether `sdg verify --points` certifies it.

  tools/calibrate/evaluate.py --build build --out out/eval --corpus tools/calibrate/corpus.tsv \
      --config paper= --config closed="--profile closed-surface" [--afsr] [--verify] [--jobs 2]

Corpus rows (tab separated): name, source, components, boundary_loops, genus, orientable.
source: `sample:SHAPE:N:SEED` (sdg-sample) or `data:RELATIVE_PATH` (under --data-dir; the row is
skipped with a message when the file is absent). genus: per component, comma separated, '-' for a
non-orientable component. Writes OUT/results.json and prints a markdown table.
"""
import argparse, concurrent.futures, json, os, shlex, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mesh_topology  # noqa: E402


def read_corpus(path):
    rows = []
    for line in open(path):
        if not line.strip() or line.startswith("#"):
            continue
        name, source, comps, loops, genus, orientable = line.rstrip("\n").split("\t")[:6]
        rows.append({"name": name, "source": source, "truth": {
            "components": int(comps), "boundary_loops": int(loops),
            "genus": [None if g == "-" else int(g) for g in genus.split(",")],
            "orientable": orientable == "yes"}})
    return rows


def materialise(row, args):
    kind, _, rest = row["source"].partition(":")
    if kind == "sample":
        shape, n, seed = rest.split(":")
        path = os.path.join(args.out, "in", f"{row['name']}.xyz")
        if not os.path.exists(path):
            os.makedirs(os.path.dirname(path), exist_ok=True)
            subprocess.run([os.path.join(args.build, "sdg-sample"), shape, n, "--seed", seed, "-o", path],
                           check=True, stdout=subprocess.DEVNULL)
        return path
    if kind == "data":
        path = os.path.join(args.data_dir, rest)
        return path if os.path.exists(path) else None
    raise ValueError("unknown source " + row["source"])


def point_count(path):
    with open(path) as f:
        return sum(1 for line in f if line.strip() and len(line.split()) >= 3)


def run_one(job):
    row, points, config, cmd_args, args = job
    d = os.path.join(args.out, config, row["name"])
    os.makedirs(d, exist_ok=True)
    mesh = os.path.join(d, "mesh.ply" if config != "afsr" else "mesh.off")
    start = time.time()
    if config == "afsr":
        cmd = [os.path.join(args.build, "sdg-afsr"), points, mesh]
    else:
        cmd = [os.path.join(args.build, "sdg"), "reconstruct", points, "-o", mesh, "--threads", "1"] + cmd_args
        if args.trace:
            cmd += ["--trace", os.path.join(d, "trace.jsonl")]
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seconds = time.time() - start
    result = {"input": row["name"], "config": config, "seconds": round(seconds, 2)}
    if r.returncode != 0 or not os.path.exists(mesh):
        result["error"] = r.stderr.strip()[-300:]
        return result
    _, faces = mesh_topology.read_mesh(mesh)
    topo = mesh_topology.topology(point_count(points), faces)
    topo.pop("bowtie_vertices")
    result.update(topo)
    result["true_topology"] = mesh_topology.matches_truth(topo, row["truth"])
    if args.verify:
        v = subprocess.run([os.path.join(args.build, "sdg"), "verify", mesh, "--points", points, "--json",
                            os.path.join(d, "cert.json")] + args.verify_args,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        result["certified"] = v.returncode == 0
    return result


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="out/eval")
    ap.add_argument("--corpus", default=os.path.join(os.path.dirname(__file__), "corpus.tsv"))
    ap.add_argument("--data-dir", default=os.environ.get("SDG_DATA_DIR", os.path.join(os.path.dirname(__file__), "../../../shared/data")))
    ap.add_argument("--config", action="append", default=[], help="NAME=ARGS (sdg reconstruct arguments)")
    ap.add_argument("--afsr", action="store_true", help="also CGAL Advancing Front (sdg-afsr)")
    ap.add_argument("--verify", action="store_true", help="certify every mesh with sdg verify --points")
    ap.add_argument("--verify-args", default="", help="extra sdg verify arguments")
    ap.add_argument("--trace", action="store_true", help="write each run's trace")
    ap.add_argument("--only", default="", help="comma separated input names")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    args.verify_args = shlex.split(args.verify_args)
    configs = [(c.partition("=")[0], shlex.split(c.partition("=")[2])) for c in args.config] or [("default", [])]
    if args.afsr:
        configs.append(("afsr", []))
    rows = read_corpus(args.corpus)
    if args.only:
        keep = set(args.only.split(","))
        rows = [r for r in rows if r["name"] in keep]
    jobs = []
    for row in rows:
        points = materialise(row, args)
        if points is None:
            print(f"skipped {row['name']}: {row['source']} absent under {args.data_dir}", file=sys.stderr)
            continue
        for name, cmd_args in configs:
            jobs.append((row, points, name, cmd_args, args))
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(run_one, jobs))
    os.makedirs(args.out, exist_ok=True)
    json.dump(results, open(os.path.join(args.out, "results.json"), "w"), indent=1)
    print_table(rows, configs, results)


def cell(r):
    if r is None:
        return "-"
    if "error" in r:
        return "error"
    s = f"{r['pieces']}p {r['loops']}l {r['bowties']}b {r['unused']}u"
    if r["true_topology"]:
        s = "**ok** " + s
    if "certified" in r:
        s += " cert" if r["certified"] else ""
    return s


def print_table(rows, configs, results):
    by = {(r["input"], r["config"]): r for r in results}
    names = [c for c, _ in configs]
    print("| input | truth | " + " | ".join(names) + " |")
    print("|---|---|" + "---|" * len(names))
    for row in rows:
        t = row["truth"]
        truth = f"{t['components']}c {t['boundary_loops']}l g{','.join('-' if g is None else str(g) for g in t['genus'])}"
        print(f"| {row['name']} | {truth} | " + " | ".join(cell(by.get((row["name"], c))) for c in names) + " |")
    print("| **true topology** | | " + " | ".join(
        str(sum(1 for r in results if r["config"] == c and r.get("true_topology"))) + f"/{sum(1 for r in results if r['config'] == c)}"
        for c in names) + " |")
    print("| **no bow-tie** | | " + " | ".join(
        str(sum(1 for r in results if r["config"] == c and r.get("bowties") == 0)) for c in names) + " |")


if __name__ == "__main__":
    main()
