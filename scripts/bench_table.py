#!/usr/bin/python3
"""The benchmark results of `make bench` as one Markdown table file (DIR/table.md), for
docs/performance.md and the performance issue's notes.

Reads DIR/dem_bench.json (Google Benchmark, with repetitions: the medians are used, the spread is
the least and largest repetition), DIR/baseline_before.json and baseline_after.json (the lean
kernel, scripts/bench_baseline.sh), DIR/revolution.json (scripts/bench_revolution.sh) and
DIR/steady.json (scripts/bench_steady.sh). A missing file leaves its part out with a line that
says so.
"""
import json
import os
import statistics
import sys


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return None


def step_runs(bench):
    """name -> {'median': entry, 'times': [real_time of each repetition]}."""
    runs = {}
    for b in bench.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        r = runs.setdefault(name, {"median": None, "times": []})
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                r["median"] = b
        else:
            r["times"].append(b["real_time"])
            if r["median"] is None:
                r["median"] = b
    return runs


def baseline_runs(before, after, threads):
    values = []
    for part in (before, after):
        if part:
            values += part.get("threads_%d" % threads, [])
    return values


def label(name):
    # BM_ReferenceStep/2/min_time:3.000/real_time -> ReferenceStep, 2
    parts = name.split("/")
    return parts[0].removeprefix("BM_"), parts[1] if len(parts) > 1 and parts[1][0].isdigit() else ""


def head(*columns):
    # A Markdown table's header line and the separator line under it.
    return ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]


def row(*cells):
    return "| " + " | ".join(str(c) for c in cells) + " |"


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: bench_table.py DIR")
    out_dir = sys.argv[1]
    bench = load(os.path.join(out_dir, "dem_bench.json"))
    before = load(os.path.join(out_dir, "baseline_before.json"))
    after = load(os.path.join(out_dir, "baseline_after.json"))
    revolution = load(os.path.join(out_dir, "revolution.json"))
    steady = load(os.path.join(out_dir, "steady.json"))
    lines = []
    runs_of = {t: baseline_runs(before, after, t) for t in (1, 2)}
    base = {t: statistics.median(v) if v else None for t, v in runs_of.items()}
    if base[1] is None or base[2] is None:
        lines.append("No baseline kernel in this run: ratios left out.\n")
    else:
        lines.append("Baseline kernel, median of the %d runs before and after the step benchmarks: %.1f us/step on "
                     "1 thread (%.0f-%.0f), %.1f on 2 (%.0f-%.0f).\n"
                     % (len(runs_of[1]), base[1], min(runs_of[1]), max(runs_of[1]), base[2], min(runs_of[2]), max(runs_of[2])))
    if bench is None:
        lines.append("No dem_bench.json: step benchmarks left out.\n")
    else:
        runs = step_runs(bench)
        lines += head("benchmark", "arg", "us/step (median)", "repetitions min-max", "dt us", "s per revolution", "/ baseline")
        stage_rows = []
        for name, r in runs.items():
            m = r["median"]
            what, arg = label(name)
            if what == "CoreToCoreRoundTrip":
                lines.append("| %s | | %.0f ns per round trip | | | | |" % (what, m["real_time"]))
                continue
            if what == "OmpBarrierTwoThreads":
                lines.append("| %s | | %.2f us per barrier | | | | |" % (what, m["real_time"] / 1000.0))
                continue
            us = m["real_time"]
            spread = "%.0f-%.0f" % (min(r["times"]), max(r["times"])) if r["times"] else ""
            dt = m.get("dt_us")
            spr = m.get("steps_per_revolution")
            per_rev = "%.0f" % (us * 1e-6 * spr) if spr else ""
            ratio = ""
            if what in ("ReferenceStep", "AllFeaturesStep", "DeformableSheavesStep") and arg in ("1", "2") and base[int(arg)]:
                ratio = "%.2f" % (us / base[int(arg)])
            lines.append("| %s | %s | %.0f | %s | %s | %s | %s |" % (what, arg, us, spread, "%.3f" % dt if dt else "", per_rev, ratio))
            stages = {k.removeprefix("us_"): v for k, v in m.items() if k.startswith("us_")}
            if stages:
                stage_rows.append((what, arg, stages))
        scaling = [(label(n)[0], r["median"]) for n, r in runs.items() if label(n)[0] in ("StepPerBlock", "StepPerRingNode")]
        if scaling:
            lines.append("")
            lines.append("Cost against size, 1 thread: linear when each doubling adds the same cost per added block "
                         "(ring nodes held) or per added ring node (blocks held).\n")
            lines += head("benchmark", "blocks", "ring nodes", "us/step", "us per added block or node")
            previous = {}
            for what, m in scaling:
                size = "blocks" if what == "StepPerBlock" else "ring_nodes"
                p = previous.get(what)
                added = "%.4f" % ((m["real_time"] - p["real_time"]) / (m[size] - p[size])) if p and m[size] > p[size] else ""
                lines.append("| %s | %d | %d | %.0f | %s |" % (what, m["blocks"], m["ring_nodes"], m["real_time"], added))
                previous[what] = m
        if stage_rows:
            names = list(stage_rows[0][2].keys())
            lines.append("")
            lines.append("Stages, us per step (median run; the master thread's laps, so with 2 threads a stage also "
                         "holds its wait at the barrier that ends it):\n")
            lines += head("benchmark", "threads", *names)
            for what, arg, stages in stage_rows:
                lines.append("| %s | %s | " % (what, arg) + " | ".join("%.0f" % stages.get(n, 0) for n in names) + " |")
    if revolution is None:
        lines.append("\nNo revolution.json: the whole-run timing left out.")
    else:
        lines.append("\nOne revolution (%.4f s simulated), whole run:\n" % revolution["revolution_sim_seconds"])
        lines += head("run", "threads", "wall s", "us/step", "baseline us/step (same minute)", "ratio")
        for run, prefix in (("reference", ""), ("all features", "all_features_")):
            for t in (1, 2):
                e = revolution.get("%sthreads_%d" % (prefix, t))
                if e:
                    lines.append("| %s | %d | %.1f | %.0f | %s | %s |" % (
                        run, t, e["wall_seconds"], e["us_per_step"],
                        "%.0f" % e["baseline_kernel_us_per_step"] if "baseline_kernel_us_per_step" in e else "",
                        "%.2f" % e["ratio_to_baseline"] if "ratio_to_baseline" in e else ""))
    if steady is None:
        lines.append("\nNo steady.json: the revolutions to a steady state left out.")
    else:
        lines.append("\nTo a steady state on 2 threads (a revolution is %.4f s simulated):\n" % steady["revolution_sim_seconds"])
        lines += head("run", "status", "steady after, s", "revolutions", "drift at the stop", "simulated s", "wall s")
        for r in steady["runs"]:
            reached = r["steady_since_seconds"] is not None
            lines.append(row(r["name"], r["status"], "%.3f" % r["steady_since_seconds"] if reached else "-",
                             "%.2f" % r["revolutions_to_steady"] if reached else "-", "%.4f" % r["drift_at_stop"],
                             "%.3f" % r["sim_seconds"], "%.1f" % r["wall_seconds"]))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out_dir, "table.md"), "w") as f:
        f.write(text)
    print(text)
    print("written: %s" % os.path.join(out_dir, "table.md"))


if __name__ == "__main__":
    main()
