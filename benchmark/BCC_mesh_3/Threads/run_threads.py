#!/usr/bin/env python3
"""Per-stage speed-up of the parallel stages: runs the command-line tool on one mesh with 1 and N threads, in
alternation, and prints the median time of every stage and the ratio (1 thread over N threads). It also checks that
the written meshes are byte-identical, the determinism the library promises.

  python3 benchmark/BCC_mesh_3/Threads/run_threads.py [--tool build/examples/BCC_mesh_3/bcc_mesh_3]
      [--mesh build/data/meshes/bunny00.off] [--max-depth 7] [--threads 2] [--runs 3] [--markdown]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
repo = os.path.abspath(os.path.join(here, "..", "..", ".."))


def run(tool, mesh, depth, threads, scratch):
    out = os.path.join(scratch, f"t{threads}.mesh")
    report = os.path.join(scratch, f"t{threads}.json")
    subprocess.run([tool, mesh, "-o", out, "--max-depth", str(depth), "--threads", str(threads), "--report", report,
                    "--quiet"], check=True)
    with open(report) as f:
        r = json.load(f)
    with open(out, "rb") as f:
        return r, f.read()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", default=os.path.join(repo, "build/examples/BCC_mesh_3/bcc_mesh_3"))
    ap.add_argument("--mesh", default=os.path.join(repo, "build/data/meshes/bunny00.off"))
    ap.add_argument("--max-depth", type=int, default=7)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    times = {1: [], a.threads: []}
    reference = None
    tets = None
    with tempfile.TemporaryDirectory() as scratch:
        for _ in range(a.runs):
            for t in (1, a.threads):
                r, data = run(a.tool, a.mesh, a.max_depth, t, scratch)
                times[t].append(r["timings_s"])
                tets = r["tets"]
                if reference is None:
                    reference = data
                elif data != reference:
                    sys.exit(f"run_threads.py: the mesh written with {t} threads differs from the first run")
    stages = list(times[1][0].keys())
    med = {t: {s: statistics.median(run[s] for run in times[t]) for s in stages} for t in times}
    print(f"{os.path.basename(a.mesh)}, max depth {a.max_depth}, {tets} tets, medians of {a.runs} runs; "
          f"output byte-identical in all {2 * a.runs} runs")
    if a.markdown:
        print(f"\n| stage | 1 thread (s) | {a.threads} threads (s) | speed-up |\n|---|---|---|---|")
    for s in stages + ["total"]:
        one = sum(med[1].values()) if s == "total" else med[1][s]
        many = sum(med[a.threads].values()) if s == "total" else med[a.threads][s]
        ratio = one / many if many > 0 else float("nan")
        if a.markdown:
            print(f"| {s} | {one:.3f} | {many:.3f} | {ratio:.2f} |")
        else:
            print(f"  {s:<12} {one:8.3f} {many:8.3f}  x{ratio:.2f}")


if __name__ == "__main__":
    main()
