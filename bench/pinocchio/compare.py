#!/usr/bin/env python3
"""Table of wbp's kinematics timings next to Pinocchio's, from the Google Benchmark JSON files of
bench_kinematics and pinocchio_bench (run with --benchmark_repetitions and
--benchmark_format=json, or several runs each: every file's medians are pooled per benchmark and
the median of those is shown). Prints a Markdown table: median CPU (or, with --time real, wall-clock) time (ns) and wbp/Pinocchio.

  compare.py --wbp wbp_1.json [wbp_2.json ...] --pinocchio pin_1.json [pin_2.json ...]
"""
import argparse
import json
import statistics
import sys

OPERATIONS = [
    ("ForwardKinematics", "forward kinematics (bodies)"),
    ("ForwardKinematicsAllFrames", "forward kinematics + every frame's pose"),
    ("CenterOfMassJacobian", "FK + CoM + CoM Jacobian"),
    ("CentroidalMomentumMatrix", "FK + A(q)"),
    ("FrameJacobian", "frame Jacobian (after kinematics)"),
    ("CentroidalMomentumDerivatives", "FK + h + dh/dq (Pinocchio: + dhdot/dq,dv,da)"),
]
MODELS = ["humanoid", "quadruped", "solo12", "hyq", "hyq78", "panda"]


def medians(paths, field):
    """benchmark run name -> list of median times (ns, `field` cpu_time or real_time), one per
    file."""
    out = {}
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        per_run = {}
        for b in data["benchmarks"]:
            if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
                continue
            name = b["run_name"] if "run_name" in b else b["name"]
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b.get("time_unit", "ns")]
            per_run.setdefault(name, []).append(b[field] * scale)
        for name, times in per_run.items():
            out.setdefault(name, []).append(statistics.median(times))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--wbp", nargs="+", required=True)
    parser.add_argument("--pinocchio", nargs="+", required=True)
    parser.add_argument("--time", choices=["cpu", "real"], default="cpu",
                        help="CPU time (default) or wall-clock time")
    args = parser.parse_args()
    field = args.time + "_time"
    ours, theirs = medians(args.wbp, field), medians(args.pinocchio, field)

    def lookup(table, operation, model):
        for name, times in table.items():
            parts = name.split("/")
            if parts[0] == operation and parts[1] == model:
                return statistics.median(times)
        return None

    print("| operation | model | wbp (ns) | Pinocchio (ns) | wbp / Pinocchio |")
    print("|---|---|---:|---:|---:|")
    worst = 0.0
    for operation, label in OPERATIONS:
        for model in MODELS:
            a, b = lookup(ours, operation, model), lookup(theirs, operation, model)
            if a is None or b is None:
                continue
            ratio = a / b
            if operation != "CentroidalMomentumDerivatives":
                worst = max(worst, ratio)
            print(f"| {label} | {model} | {a:.0f} | {b:.0f} | {ratio:.2f} |")
    print(f"\nworst like-for-like ratio: {worst:.2f}", file=sys.stderr)


if __name__ == "__main__":
    main()
