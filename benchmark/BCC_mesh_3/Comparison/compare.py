#!/usr/bin/env python3
"""Comparison driver: BCC_mesh_3 against TetGen and CGAL Mesh_3 (run by run_comparison.sh, which builds the runners).

For every mesh:
  1. TetGen without a volume bound gives the smallest count TetGen reaches (its surface is kept: switch Y).
  2. BCC_mesh_3's max_depth is the smallest of 5, 6 whose tet count is at least that count / 1.25 (or --depth);
     its tet count T is the target.
  3. TetGen's volume bound a (switch a) and Mesh_3's size factor R are searched until their counts are within 10% of T
     (a: the added tetrahedra taken as proportional to 1/a; R: secant on log(count) against log(R), starting from
     count ~ R^-3; Mesh_3 without optimisers during the search). No bound when TetGen's smallest count is enough.
  4. --runs rounds, each running BCC (soup), BCC (C3T3), TetGen and Mesh_3 once in this order; the first round also
     measures quality. Times are medians over the rounds, quoted as ratios to BCC_mesh_3's soup path.
Writes RESULTS.md, results/comparison.csv, results/comparison_runs.jsonl and results/histograms/<mesh>.svg.
"""

import argparse
import csv
import datetime
import json
import math
import os
import platform
import statistics
import subprocess
import sys

DEFAULT_MESHES = ["bunny00", "armadillo", "dino", "elephant", "fandisk", "ChineseDragon-10kv", "cow"]
MESHERS = ["bcc", "bcc_c3t3", "tetgen", "mesh_3"]
NAMES = {"bcc": "BCC_mesh_3", "bcc_c3t3": "BCC_mesh_3 (C3T3)", "tetgen": "TetGen", "mesh_3": "CGAL Mesh_3"}
TOLERANCE = 0.10   # search target
COMPARABLE = 0.25  # what the results must meet


def log(*a):
    print("compare:", *a, file=sys.stderr, flush=True)


class Runner:
    def __init__(self, bin_dir, timeout, raw):
        self.bin_dir, self.timeout, self.raw = bin_dir, timeout, raw

    def run(self, program, mesh_path, options, tag):
        cmd = [os.path.join(self.bin_dir, program), mesh_path] + options
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=self.timeout)
            lines = [l for l in p.stdout.splitlines() if l.startswith("{")]
            if lines:
                r = json.loads(lines[-1])
            elif p.returncode < 0:
                r = {"status": "failed", "message": f"crashed (signal {-p.returncode}) without a report"}
            else:
                tail = (p.stderr.strip().splitlines() or ["no output"])[-1]
                r = {"status": "failed", "message": f"exit code {p.returncode} without a report: {tail}"}
        except subprocess.TimeoutExpired:
            r = {"status": "failed", "message": f"timed out after {self.timeout} s"}
        r["command"] = " ".join(os.path.basename(c) if i == 0 else c for i, c in enumerate(cmd))
        r["tag"] = tag
        self.raw.write(json.dumps(r) + "\n")
        self.raw.flush()
        log(f"{tag}: {r.get('status')} tets={r.get('tets')} total={r.get('total_s')} s {r.get('message', '')[:120]}")
        return r


def ok(r):
    return r.get("status") == "ok"


def bcc_options(depth, path, metrics=False):
    return ["--max-depth", str(depth), "--path", path] + (["--metrics"] if metrics else [])


def tetgen_options(a, metrics=False):
    return (["--max-volume", f"{a:.6g}"] if a else []) + (["--metrics"] if metrics else [])


def mesh_3_options(r, optimise=True, metrics=False):
    return ["--size", f"{r:.6g}"] + ([] if optimise else ["--no-optimise"]) + (["--metrics"] if metrics else [])


def tune(runner, path, name, depth_arg):
    """Returns (depth, target tets, TetGen volume bound or None, Mesh_3 size factor, notes)."""
    notes = []
    floor = runner.run("tetgen_runner", path, [], f"{name} search tetgen (no volume bound)")
    floor_tets = floor.get("tets", 0) if ok(floor) else 0
    if depth_arg:
        depth = depth_arg
        bcc = runner.run("bcc_runner", path, bcc_options(depth, "soup"), f"{name} search bcc depth {depth}")
    else:
        for depth in (5, 6):
            bcc = runner.run("bcc_runner", path, bcc_options(depth, "soup"), f"{name} search bcc depth {depth}")
            if not ok(bcc) or bcc["tets"] * (1 + COMPARABLE) >= floor_tets:
                break
    target = bcc.get("tets", 0) if ok(bcc) else floor_tets
    if not target:
        return depth, 0, None, 0.015, ["BCC_mesh_3 and TetGen both failed: no target count"]
    notes.append(f"max_depth {depth}: target {target} tets" + ("" if ok(bcc) else " (BCC failed; TetGen's count)"))

    a = None
    if not ok(floor):
        notes.append("TetGen failed without a volume bound: no search")
    elif floor_tets >= target * (1 - TOLERANCE):
        notes.append(f"TetGen's smallest count {floor_tets} is already at the target or above: no volume bound")
    else:
        volume = floor.get("input_volume") or 0
        a = 3.0 * volume / target
        best = None
        for _ in range(6):
            r = runner.run("tetgen_runner", path, tetgen_options(a), f"{name} search tetgen a={a:.4g}")
            if not ok(r):
                break
            if best is None or abs(r["tets"] / target - 1) < abs(best[1] / target - 1):
                best = (a, r["tets"])
            if abs(r["tets"] / target - 1) <= TOLERANCE:
                break
            # the tetrahedra TetGen adds for the bound scale as 1/a; the ones the surface needs do not
            added = max(r["tets"] - 0.5 * floor_tets, 1.0)
            a *= added / max(target - 0.5 * floor_tets, 1.0)
        if best:
            a = best[0]
            notes.append(f"TetGen volume bound a = {a:.4g} ({best[1]} tets in the search)")

    size = 0.015
    best, previous = None, None
    for _ in range(6):
        r = runner.run("mesh_3_runner", path, mesh_3_options(size, optimise=False), f"{name} search mesh_3 R={size:.4g}")
        if not ok(r) or not r.get("tets"):
            break
        if best is None or abs(r["tets"] / target - 1) < abs(best[1] / target - 1):
            best = (size, r["tets"])
        if abs(r["tets"] / target - 1) <= TOLERANCE:
            break
        # count ~ R^k: k = -3 where the cells decide, closer to 0 where the surface does; secant in log-log
        k = -3.0
        if previous and previous[0] != size and previous[1] != r["tets"]:
            k = math.log(r["tets"] / previous[1]) / math.log(size / previous[0])
            k = min(max(k, -3.0), -0.3)
        previous = (size, r["tets"])
        size *= (target / r["tets"]) ** (1.0 / k)
    if best:
        size = best[0]
        notes.append(f"Mesh_3 size factor R = {size:.4g} ({best[1]} tets in the search, no optimisers)")
    return depth, target, a, size, notes


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def measure_mesh(runner, path, name, args):
    depth, target, a, size, notes = tune(runner, path, name, args.depth)
    rounds = {m: [] for m in MESHERS}
    for i in range(args.runs):
        first = i == 0
        rounds["bcc"].append(runner.run("bcc_runner", path, bcc_options(depth, "soup", first), f"{name} run {i} bcc"))
        rounds["bcc_c3t3"].append(runner.run("bcc_runner", path, bcc_options(depth, "c3t3"), f"{name} run {i} bcc_c3t3"))
        rounds["tetgen"].append(runner.run("tetgen_runner", path, tetgen_options(a, first), f"{name} run {i} tetgen"))
        rounds["mesh_3"].append(runner.run("mesh_3_runner", path, mesh_3_options(size, True, first), f"{name} run {i} mesh_3"))
    result = {"mesh": name, "path": path, "depth": depth, "target": target, "notes": notes, "meshers": {}}
    for m in MESHERS:
        runs = rounds[m]
        good = [r for r in runs if ok(r)]
        base = dict(runs[0])
        if good:
            base["total_s_median"] = median([r["total_s"] for r in good])
            base["cpu_s_median"] = median([r.get("cpu_s") for r in good])
            base["stages_median"] = {k: median([r["times_s"].get(k) for r in good]) for k in good[0]["times_s"]}
            base["peak_rss_mb_median"] = median([r["peak_rss_mb"] for r in good])
            base["runs_ok"] = len(good)
        base["runs"] = len(runs)
        result["meshers"][m] = base
    return result


def fmt(x, digits=3):
    if x is None:
        return "n/a"
    if isinstance(x, int):
        return f"{x:,}"
    return f"{x:.{digits}g}"


def ratio(result, m, base="bcc", key="total_s_median"):
    a = result["meshers"][m].get(key)
    b = result["meshers"][base].get(key)
    return a / b if a and b else None


def ratios(result, m, base="bcc"):
    """'wall / CPU' ratio pair as text"""
    return f"{fmt(ratio(result, m, base))} / {fmt(ratio(result, m, base, 'cpu_s_median'))}"


def machine():
    cpu = "unknown"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    mem = 0
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal"):
                mem = int(line.split()[1]) / 1024 / 1024
    def out(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True, cwd=os.path.dirname(__file__)).stdout.strip()
        except OSError:
            return ""
    versions = out(["dpkg-query", "-W", "-f=${Package} ${Version}; ", "libcgal-dev", "libtet1.5-dev"])
    return {"cpus": os.cpu_count(), "cpu": cpu, "memory_gb": round(mem, 1), "kernel": platform.release(),
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "load": os.getloadavg()[1],
            "commit": os.environ.get("BCC_COMPARISON_COMMIT") or out(["git", "rev-parse", "--short", "HEAD"]),
            "dirty": not os.environ.get("BCC_COMPARISON_COMMIT")
                     and bool(out(["git", "status", "--porcelain", "--untracked-files=no"])), "versions": versions}


def write_histograms(result, hist_tool, out_dir):
    lines = [f"{result['mesh']}: dihedral angles (1-degree bins, share of all angles)"]
    for m in ("bcc", "tetgen", "mesh_3"):
        r = result["meshers"][m]
        label = f"{NAMES[m]}: {r.get('tets', 0):,} tets" if ok(r) else f"{NAMES[m]}: failed"
        h = r.get("histogram") or [0] * 180
        count = r.get("tets", 0) if r.get("histogram") else 0
        lines.append("\t".join([label, str(r.get("min_dihedral_deg") or 0), str(r.get("max_dihedral_deg") or 0),
                                str(count), " ".join(str(n) for n in h)]))
    svg = os.path.join(out_dir, f"{result['mesh']}.svg")
    subprocess.run([hist_tool, svg], input="\n".join(lines) + "\n", text=True, check=True)
    return svg


CSV_FIELDS = ["mesh", "mesher", "status", "message", "settings", "tets", "vertices", "min_dihedral_deg",
              "max_dihedral_deg", "mean_dihedral_deg", "tets_below_5deg", "hausdorff", "hausdorff_mesh_to_input",
              "hausdorff_input_to_mesh", "volume_error", "total_s_median", "cpu_s_median", "time_ratio_to_bcc",
              "cpu_ratio_to_bcc", "stages_median_s",
              "peak_rss_mb", "runs_ok", "runs", "input_closed"]


def write_csv(results, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        w.writeheader()
        for res in results:
            for m in MESHERS:
                r = res["meshers"][m]
                row = {k: r.get(k) for k in CSV_FIELDS}
                row.update(mesh=res["mesh"], mesher=NAMES[m], time_ratio_to_bcc=ratio(res, m),
                           cpu_ratio_to_bcc=ratio(res, m, "bcc", "cpu_s_median"),
                           peak_rss_mb=r.get("peak_rss_mb_median"),
                           stages_median_s=";".join(f"{k}={v:.4g}" for k, v in (r.get("stages_median") or {}).items()))
                w.writerow(row)


def md_status(r):
    return "ok" if ok(r) else "**failed**: " + r.get("message", "").replace("|", "/")[:300]


def write_markdown(results, info, args, path, svg_rel):
    L = []
    L.append("# Comparison with TetGen and CGAL Mesh_3\n")
    L.append("Generated by `bash benchmark/BCC_mesh_3/Comparison/run_comparison.sh"
             + (" " + " ".join(args.extra_args) if args.extra_args else "") + "` (driver `compare.py`); "
             "raw runs in `results/comparison_runs.jsonl`, the table below in `results/comparison.csv`.\n")
    L.append(f"Machine: {info['cpus']} CPUs ({info['cpu']}), {info['memory_gb']} GB, Linux {info['kernel']}; "
             f"started {info['date']} (load average {info['load']:.1f} over the 5 minutes before); "
             f"commit {info['commit']}{' with uncommitted changes' if info['dirty'] else ''}; "
             f"{info['versions']} One thread everywhere; the machine is shared, so single times are noisy.\n")
    L.append("## Method\n")
    L.append("- Every runner reads the `.off` file the same way (polygon soup by the package's reader, "
             "`CGAL/BCC_mesh_3/IO/read_polygon_soup.h`, `repair_polygon_soup`, "
             "`orient_polygon_soup` unless the soup already is a polygon mesh, `Surface_mesh`: stage `read`), meshes it, and measures the result with the same "
             "code (`comparison_common.h` over `<CGAL/BCC_mesh_3/mesh_quality.h>`): dihedral angles of the tetrahedra "
             "(180 one-degree bins), tetrahedra with a dihedral angle below 5 degrees, the two-sided approximate "
             "Hausdorff distance between the mesh's boundary and the input (10^5 random samples per side plus the "
             "vertices, relative to the input's bounding-box diagonal), volume against the input's (`PMP::volume`; "
             "n/a for an open input), wall time per stage (steady clock), peak memory (`VmHWM` of `/proc/self/status` "
             "right after meshing, whole process; not `ru_maxrss`, which counts the Python parent's size). Time = read to mesh in memory, no output file written; CPU = the process's "
             "CPU time over the same span (`CLOCK_PROCESS_CPUTIME_ID`), steadier than wall time on a shared machine.")
    L.append("- **BCC_mesh_3**: `make_tetrahedron_soup` (arrays) and, separately, `make_bcc_mesh_3` (C3T3), lambda 0.2, "
             "domain inside, default options of the commit, on the same `Surface_mesh` as the others when it is "
             "closed, else on the repaired polygon soup; stages from `Statistics::timings_s`.")
    L.append("- **TetGen** 1.5 (Debian libtet): `tetrahedralize(\"pq1.414Ya<V>z\")`; `Y` keeps the input surface "
             "(without it TetGen refines bunny00's surface to 939k tetrahedra in 33 s). A thrown error code is "
             "reported with what TetGen printed; TetGen 1.5 crashes while throwing (it frees its memory twice), so "
             "it runs in a child process and the crash is reported with TetGen's last lines.")
    L.append("- **CGAL Mesh_3** 5.5: `Polyhedral_mesh_domain_with_features_3` + `detect_features()`, edge_size = "
             "facet_size = cell_size = R x bbox diagonal, facet_distance = R/10 x diagonal, facet_angle 25, "
             "cell_radius_edge_ratio 3, then `perturb_mesh_3` and `exude_mesh_3` (defaults, no time limit).")
    L.append(f"- Sizes: BCC's max_depth is the smallest of 5, 6 whose count reaches TetGen's smallest count / 1.25; "
             f"TetGen's volume bound V and Mesh_3's R are then searched until their counts are within "
             f"{int(TOLERANCE * 100)}% of BCC's (Mesh_3 without optimisers during the search: they change its count a "
             f"little; the tables flag a count more than 25% from BCC's). "
             f"{args.runs} rounds in alternation (BCC soup, BCC C3T3, TetGen, Mesh_3); times are medians; a ratio "
             f"is the mesher's median time over BCC_mesh_3's (soup path): above 1 means BCC_mesh_3 is faster.\n")

    L.append("## Headline figures\n")
    L.append("Times in seconds and ratios as wall / CPU (medians; ratio = mesher's time over BCC_mesh_3's).\n")
    L.append("| mesh | tets BCC / TetGen / Mesh_3 | min dihedral BCC / TetGen / Mesh_3 | BCC soup s | BCC C3T3 s "
             "| TetGen / BCC | Mesh_3 / BCC | TetGen / BCC C3T3 | Mesh_3 / BCC C3T3 |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for res in results:
        M = res["meshers"]
        def cell(m, key, digits=3):
            return fmt(M[m].get(key), digits) if ok(M[m]) else "failed"
        L.append(f"| {res['mesh']} | {cell('bcc', 'tets')} / {cell('tetgen', 'tets')} / {cell('mesh_3', 'tets')} "
                 f"| {cell('bcc', 'min_dihedral_deg')} / {cell('tetgen', 'min_dihedral_deg')} / "
                 f"{cell('mesh_3', 'min_dihedral_deg')} "
                 f"| {fmt(M['bcc'].get('total_s_median'))} / {fmt(M['bcc'].get('cpu_s_median'))} "
                 f"| {fmt(M['bcc_c3t3'].get('total_s_median'))} / {fmt(M['bcc_c3t3'].get('cpu_s_median'))} "
                 f"| {ratios(res, 'tetgen')} | {ratios(res, 'mesh_3')} | {ratios(res, 'tetgen', 'bcc_c3t3')} "
                 f"| {ratios(res, 'mesh_3', 'bcc_c3t3')} |")
    L.append("")
    L.append("Speed targets of issue 7 (whole meshing at least 5x faster than TetGen and 20x faster than Mesh_3 on "
             "every clean mesh, at comparable counts), judged on the CPU-time ratios:\n")
    for res in results:
        if not res["meshers"]["bcc"].get("input_closed", False) or not ok(res["meshers"]["bcc"]):
            continue
        for path_key, label in (("bcc", "soup"), ("bcc_c3t3", "C3T3")):
            t = ratio(res, "tetgen", path_key, "cpu_s_median")
            m = ratio(res, "mesh_3", path_key, "cpu_s_median")
            verdict = lambda x, goal: "n/a" if x is None else ("met" if x >= goal else "**not met**")
            times = lambda x: "n/a" if x is None else f"{fmt(x)}x"
            L.append(f"- {res['mesh']} ({label}): TetGen {times(t)} ({verdict(t, 5)}), "
                     f"Mesh_3 {times(m)} ({verdict(m, 20)})")
    L.append("")

    L.append("## All figures\n")
    L.append("| mesh | mesher | status | tets | vertices | min / max dihedral | below 5 deg | Hausdorff (rel.) "
             "| volume error | median wall / CPU s | ratio to BCC (wall / CPU) | peak MB |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for res in results:
        for m in MESHERS:
            r = res["meshers"][m]
            good = ok(r)
            dih = f"{fmt(r.get('min_dihedral_deg'))} / {fmt(r.get('max_dihedral_deg'))}" if r.get("histogram") else "-"
            comparable = ""
            if good and res["target"] and abs(r.get("tets", 0) / res["target"] - 1) > COMPARABLE:
                comparable = " (outside +-25%)"
            L.append(f"| {res['mesh']} | {NAMES[m]} | {md_status(r)} | {fmt(r.get('tets')) if good else '-'}{comparable} "
                     f"| {fmt(r.get('vertices')) if good else '-'} | {dih} | {fmt(r.get('tets_below_5deg'))} "
                     f"| {fmt(r.get('hausdorff'))} | {fmt(r.get('volume_error'))} "
                     f"| {fmt(r.get('total_s_median'))} / {fmt(r.get('cpu_s_median'))} "
                     f"| {ratios(res, m)} | {fmt(r.get('peak_rss_mb_median'))} |")
    L.append("")
    L.append("## Stages (median seconds)\n")
    for res in results:
        parts = []
        for m in MESHERS:
            st = res["meshers"][m].get("stages_median")
            if st:
                parts.append(f"{NAMES[m]}: " + ", ".join(f"{k} {v:.3g}" for k, v in st.items()))
        L.append(f"- **{res['mesh']}** — " + "; ".join(parts))
    L.append("")
    L.append("## Settings and tuning per mesh\n")
    for res in results:
        L.append(f"- **{res['mesh']}** ({res['path']}): " + "; ".join(res["notes"]))
        for m in MESHERS:
            r = res["meshers"][m]
            L.append(f"  - {NAMES[m]}: `{r.get('settings', r.get('command', ''))}`")
    L.append("")
    L.append("## Dihedral-angle histograms\n")
    L.append("Share of all dihedral angles per one-degree bin, smallest and largest angle marked "
             "(`CGAL/BCC_mesh_3/IO/write_angle_histogram_svg.h`).\n")
    for res in results:
        L.append(f"![{res['mesh']}]({svg_rel}/{res['mesh']}.svg)\n")
    with open(path, "w") as f:
        f.write("\n".join(L))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True, help="folder with bcc_runner, tetgen_runner, mesh_3_runner, histogram_svg")
    ap.add_argument("--data", required=True, help="folder with meshes/*.off")
    ap.add_argument("--out", required=True, help="benchmark/ folder: RESULTS.md and results/ are written there")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--depth", type=int, default=0, help="BCC max_depth for every mesh (default: chosen per mesh)")
    ap.add_argument("--timeout", type=int, default=900, help="seconds per run")
    ap.add_argument("--only", action="store_true", help="only the meshes given, not the default ones")
    ap.add_argument("meshes", nargs="*", help="more .off files")
    args = ap.parse_args()
    args.extra_args = sys.argv[sys.argv.index("--out") + 2:] if "--out" in sys.argv else []

    paths = [] if args.only else [os.path.join(args.data, "meshes", m + ".off") for m in DEFAULT_MESHES]
    paths += [os.path.abspath(m) for m in args.meshes]
    results_dir = os.path.join(args.out, "results")
    hist_dir = os.path.join(results_dir, "histograms")
    os.makedirs(hist_dir, exist_ok=True)
    info = machine()
    results = []
    with open(os.path.join(results_dir, "comparison_runs.jsonl"), "w") as raw:
        runner = Runner(args.bin, args.timeout, raw)
        for path in paths:
            name = os.path.splitext(os.path.basename(path))[0]
            if not os.path.exists(path):
                log(f"{path}: missing, skipped")
                continue
            results.append(measure_mesh(runner, path, name, args))
            write_histograms(results[-1], os.path.join(args.bin, "histogram_svg"), hist_dir)
            write_csv(results, os.path.join(results_dir, "comparison.csv"))
            write_markdown(results, info, args, os.path.join(args.out, "RESULTS.md"), "results/histograms")
    log(f"wrote {os.path.join(args.out, 'RESULTS.md')}")


if __name__ == "__main__":
    main()
