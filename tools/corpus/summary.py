#!/usr/bin/python3
"""The summary table of a corpus run (tools/corpus/Snakefile, docs/corpus.md):
one row per input with its points, the edges of SDG(1) and SDG(6), the faces,
the checker's verdict and, when sdg conform ran, its verdict and the first
differing stage and element. Run in the workflow's output folder.

Usage: summary.py --tsv OUT.tsv --markdown OUT.md NAME..."""
import argparse
import json
import os

COLUMNS = ["input", "points", "sdg1_edges", "sdg6_edges", "faces", "certificate", "conform", "first_difference"]


def row(name):
    manifest = json.load(open(os.path.join("bundles", name, "manifest.json")))
    certificate = json.load(open(os.path.join("certificates", name + ".json")))
    edges = {s["stage"]: s["edges"] for s in manifest["stages"]}
    r = {
        "input": name,
        "points": manifest["input"]["points_read"],
        "sdg1_edges": edges.get(1, ""),
        "sdg6_edges": edges.get(6, ""),
        "faces": manifest["mesh"]["faces"],
        "certificate": "valid" if certificate["valid"] else "invalid",
        "conform": "",
        "first_difference": "",
    }
    path = os.path.join("conform", name + ".json")
    if os.path.exists(path):
        report = json.load(open(path))
        entry = report["inputs"][0]
        r["conform"] = entry["verdict"]
        for s in entry.get("stages", []):
            if s["verdict"] != "identical":
                first = s.get("first", {})
                element = ("edge %d-%d" % tuple(first["edge"]) if "edge" in first
                           else "face %d %d %d" % tuple(first["face"]) if "face" in first else s["verdict"])
                r["first_difference"] = "%s: %s" % (s["stage"], element)
                break
        if entry["verdict"] not in ("identical", "different"):
            r["first_difference"] = entry.get("reason", "")
    return r


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--tsv", required=True)
    parser.add_argument("--markdown", required=True)
    parser.add_argument("names", nargs="+")
    args = parser.parse_args()
    rows = [row(n) for n in args.names]
    with open(args.tsv, "w") as f:
        f.write("\t".join(COLUMNS) + "\n")
        for r in rows:
            f.write("\t".join(str(r[c]) for c in COLUMNS) + "\n")
    with open(args.markdown, "w") as f:
        valid = sum(r["certificate"] == "valid" for r in rows)
        f.write("# Corpus run\n\n%d input(s), %d certified" % (len(rows), valid))
        if any(r["conform"] for r in rows):
            f.write(", %d identical to the other implementation" % sum(r["conform"] == "identical" for r in rows))
        f.write(".\n\n| " + " | ".join(COLUMNS) + " |\n|" + "---|" * len(COLUMNS) + "\n")
        for r in rows:
            f.write("| " + " | ".join(str(r[c]).replace("|", "\\|") for c in COLUMNS) + " |\n")


if __name__ == "__main__":
    main()
