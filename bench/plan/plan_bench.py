#!/usr/bin/env python3
"""Trajectory planning benchmark (a CLI timing run; results in docs/benchmarks.md).

Runs `wbp plan` (a separate process per run, so every run pays what a user pays: model
loading, IK guess, build, solve, report, independent check) and prints Markdown tables:

1. every example of examples/plans/ with each backend (ipopt, ceres+ipopt): variables, rows,
   iterations, wall time and process CPU time (medians of --repeat runs), time per iteration,
   the independent check's worst residual;
2. the walking trot at N = 11, 21, 41, 81 knots (same duration; the stance spans scaled with
   N, exact for these N; budget --max-seconds, one run for N > 41): solve time per iteration;
3. re-planning the walking trot after moving the goal 10 % (velocity 0.4 -> 0.44 m/s, stride
   0.125 -> 0.1375 m): cold (IK guess) against warm (--warm-start from the first plan), the
   warm start once from the plan as written (primal-dual: it stores the multipliers) and once
   from a copy without its `multipliers` (primal only).

Wall times on a shared machine include waiting for a CPU; the CPU column (user + sys of the
`wbp` process) does not. Usage:
  bench/plan/plan_bench.py [--wbp build/tools/wbp/wbp] [--repeat 3] [--parts examples,knots,replan]
                           [--linear-solver ldl|mumps]
                           [--examples humanoid_walk,humanoid_run,tests/data/mini_biped/walk.yaml]
"""
import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = ["quadruped_walking_trot", "quadruped_running_trot", "quadruped_bound",
            "quadruped_rotary_gallop"]
BACKENDS = ["ipopt", "ceres+ipopt"]


# Arguments added to every `wbp plan` command (--linear-solver).
COMMON_ARGUMENTS = []


def run_plan(wbp, spec, solver, extra=()):
    """One `wbp plan` run: parsed report plus wall and CPU seconds."""
    command = [wbp, "plan", spec, "--solver", solver] + COMMON_ARGUMENTS + list(extra)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    done = subprocess.run(command, capture_output=True, text=True)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    out = done.stdout
    r = {"wall": wall, "cpu": cpu, "exit": done.returncode}
    m = re.search(r"(\d+) variables, (\d+) rows", out)
    r["variables"], r["rows"] = (int(m.group(1)), int(m.group(2))) if m else (0, 0)
    m = re.search(r"after (\d+) iterations, ([0-9.]+) s", out)
    r["iterations"] = int(m.group(1)) if m else 0
    m = re.search(r"IK guess ([0-9.]+), build ([0-9.]+), solve ([0-9.]+), report ([0-9.]+), "
                  r"check ([0-9.]+)", out)
    r["guess"], r["build"], r["solve"], r["report"], r["check"] = (
        [float(g) for g in m.groups()] if m else [0.0] * 5)
    m = re.search(r"independent check \(tolerance [^)]*\): (passed|FAILED)(?:, worst (\S+) "
                  r"(\S+) (\S+))?", out)
    r["check_ok"] = bool(m and m.group(1) == "passed")
    r["worst"] = f"{m.group(2)} {m.group(3)} {m.group(4)}" if m and m.group(2) else "-"
    m = re.search(r"stage 1: ceres (\S+) after (\d+) iterations in ([0-9.e-]+) s", out)
    r["ceres"] = f"{m.group(1)}, {m.group(2)} it, {float(m.group(3)):.2f} s" if m else ""
    return r


def median_run(wbp, spec, solver, repeat, extra=()):
    runs = [run_plan(wbp, spec, solver, extra) for _ in range(repeat)]
    med = dict(runs[0])
    for key in ("wall", "cpu", "solve", "guess", "build", "report", "check"):
        med[key] = statistics.median(r[key] for r in runs)
    med["iterations"] = statistics.median(r["iterations"] for r in runs)
    med["all_ok"] = all(r["exit"] == 0 and r["check_ok"] for r in runs)
    return med


def write_spec(base, directory, name, change):
    with open(base) as f:
        spec = yaml.safe_load(f)
    spec["model"] = os.path.join(SOURCE, "models/quadruped/quadruped.urdf")
    spec["nominal"] = os.path.join(SOURCE, "models/quadruped/nominal_state.json")
    change(spec)
    path = os.path.join(directory, name + ".yaml")
    with open(path, "w") as f:
        yaml.safe_dump(spec, f)
    return path


def part_examples(args):
    print("| example | backend | variables | rows | iterations | wall s | CPU s | solve ms/it "
          "| worst check residual | ok | Ceres stage |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for example in args.examples.split(","):
        # A name of examples/plans/ or a spec path relative to the source tree.
        spec = os.path.join(SOURCE, example if example.endswith(".yaml")
                            else os.path.join("examples/plans", example + ".yaml"))
        for backend in BACKENDS:
            r = median_run(args.wbp, spec, backend, args.repeat)
            per = 1000 * r["solve"] / max(r["iterations"], 1)
            print(f"| {example} | {backend} | {r['variables']} | {r['rows']} | "
                  f"{r['iterations']:g} | {r['wall']:.2f} | {r['cpu']:.2f} | {per:.1f} | "
                  f"{r['worst']} | {'yes' if r['all_ok'] else 'NO'} | {r['ceres'] or '-'} |")
            sys.stdout.flush()


def part_knots(args, directory):
    base = os.path.join(SOURCE, "examples/plans/quadruped_walking_trot.yaml")
    print("| N | variables | rows | iterations | wall s | CPU s | solve s | solve ms/it "
          "| ms/it/knot | ok |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n in [int(k) for k in args.knots.split(",")]:
        def change(spec, n=n):
            spec["knots"] = n
            for c in spec["contacts"]:
                c["schedule"] = [[a * (n - 1) // 20, b * (n - 1) // 20] for a, b in c["schedule"]]
        spec = write_spec(base, directory, f"trot_n{n}", change)
        repeat = args.repeat if n <= 41 else 1
        r = median_run(args.wbp, spec, "ipopt", repeat, ["--max-seconds", str(args.max_seconds)])
        per = 1000 * r["solve"] / max(r["iterations"], 1)
        print(f"| {n} | {r['variables']} | {r['rows']} | {r['iterations']:g} | {r['wall']:.2f} "
              f"| {r['cpu']:.2f} | {r['solve']:.2f} | {per:.1f} | {per / n:.2f} | "
              f"{'yes' if r['all_ok'] else 'NO'} |")
        sys.stdout.flush()


def part_replan(args, directory):
    base = os.path.join(SOURCE, "examples/plans/quadruped_walking_trot.yaml")
    first = write_spec(base, directory, "trot", lambda s: None)
    def moved(spec):
        spec["velocity"] = [0.44, 0, 0]
        spec["periodic"]["stride"] = [0.1375, 0, 0]
    second = write_spec(base, directory, "trot_moved", moved)
    print("| backend | start | iterations | wall s | CPU s | solve s | ok |")
    print("|---|---|---|---|---|---|---|")
    for backend in BACKENDS:
        plan = os.path.join(directory, f"first_{backend}.json")
        run_plan(args.wbp, first, backend, ["-o", plan])
        # The same plan without its multipliers: a primal-only warm start.
        primal = os.path.join(directory, f"first_{backend}_primal.json")
        with open(plan) as f:
            doc = json.load(f)
        doc.pop("multipliers", None)
        with open(primal, "w") as f:
            json.dump(doc, f)
        starts = (("cold (IK guess)", []),
                  ("warm, primal only", ["--warm-start", primal]),
                  ("warm, primal-dual", ["--warm-start", plan]))
        for label, extra in starts:
            r = median_run(args.wbp, second, backend, args.repeat, extra)
            print(f"| {backend} | {label} | {r['iterations']:g} | {r['wall']:.2f} | "
                  f"{r['cpu']:.2f} | {r['solve']:.2f} | {'yes' if r['all_ok'] else 'NO'} |")
            sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--wbp", default=os.path.join(SOURCE, "build/tools/wbp/wbp"))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--parts", default="examples,knots,replan")
    parser.add_argument("--examples", default=",".join(EXAMPLES),
                        help="comma-separated names of examples/plans/ (or spec paths relative "
                             "to the source tree) for the examples part; default: the four gaits")
    parser.add_argument("--knots", default="11,21,41,81", help="N of the knots part")
    parser.add_argument("--max-seconds", type=float, default=600.0,
                        help="wall-clock budget of each knots-part run (the spec's is 60 s)")
    parser.add_argument("--linear-solver", choices=["ldl", "mumps"],
                        help="IPOPT's linear solver for every run (wbp plan --linear-solver); "
                             "default: each spec's")
    args = parser.parse_args()
    if args.linear_solver:
        COMMON_ARGUMENTS.extend(["--linear-solver", args.linear_solver])
    parts = args.parts.split(",")
    with tempfile.TemporaryDirectory() as directory:
        if "examples" in parts:
            part_examples(args)
            print()
        if "knots" in parts:
            part_knots(args, directory)
            print()
        if "replan" in parts:
            part_replan(args, directory)


if __name__ == "__main__":
    main()
