#!/usr/bin/env python3
"""Sends an IK or trajectory spec to `wbp serve` over LCM and prints its progress and result.

Uses the `lcm` Python package (pip's `lcm`; not a Debian package) and the Python types that
the build generates from lcmtypes/ (<build>/lcmtypes/python, or <prefix>/share/wbp/python when
installed): put that folder on PYTHONPATH.

    PYTHONPATH=build/lcmtypes/python python3 examples/python/wbp_request.py \
        tests/lcm/specs/reach.yaml [--timeout 60] [--url udpm://239.255.76.67:7667?ttl=0]

Exit status: 0 solved, 2 failed, 3 refused (error or busy), 4 cancelled, 5 timeout (as
`wbp request`).
"""
import argparse
import os
import sys
import time

import lcm
from wbp import lcmt_wbp_plan_request, lcmt_wbp_progress, lcmt_wbp_result, lcmt_wbp_cancel

STATUS = {0: "solved", 1: "failed", 2: "cancelled", 3: "busy", 4: "error", 5: "timeout"}
EXIT = {0: 0, 1: 2, 2: 4, 3: 3, 4: 3, 5: 5}
PHASE = {0: "queued", 1: "warm start", 2: "solving", 3: "checking"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("spec")
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--url", default=None)
    parser.add_argument("--prefix", default="WBP_")
    args = parser.parse_args()

    with open(args.spec) as f:
        text = f.read()
    request = lcmt_wbp_plan_request()
    request.utime = int(time.time() * 1e6)
    request.request_id = "py-%d-%d" % (os.getpid(), request.utime)
    request.client_name = "wbp_request.py"
    # A trajectory spec has `knots` (wbp request decides the same way).
    is_trajectory = any(line.startswith("knots:") for line in text.splitlines())
    request.kind = (lcmt_wbp_plan_request.KIND_TRAJECTORY if is_trajectory
                    else lcmt_wbp_plan_request.KIND_IK)
    request.spec_yaml = text
    request.spec_name = os.path.basename(args.spec)
    request.spec_directory = os.path.dirname(os.path.abspath(args.spec))

    bus = lcm.LCM(args.url) if args.url else lcm.LCM()
    answer = {}

    def on_progress(channel, data):
        p = lcmt_wbp_progress.decode(data)
        if p.request_id == request.request_id:
            print("%-10s iteration %4d  cost %-11.4g worst violation %.2e  %.2f s"
                  % (PHASE.get(p.phase, "?"), p.iteration, p.cost, p.worst_violation,
                     p.elapsed_seconds), file=sys.stderr)

    def on_result(channel, data):
        r = lcmt_wbp_result.decode(data)
        if r.request_id == request.request_id:
            answer["result"] = r

    bus.subscribe(args.prefix + "PROGRESS", on_progress)
    bus.subscribe(args.prefix + "RESULT", on_result)
    bus.publish(args.prefix + "REQUEST", request.encode())
    end = time.time() + args.timeout
    while "result" not in answer and time.time() < end:
        bus.handle_timeout(100)
    if "result" not in answer:
        cancel = lcmt_wbp_cancel()
        cancel.utime = int(time.time() * 1e6)
        cancel.request_id = request.request_id
        cancel.client_name = request.client_name
        bus.publish(args.prefix + "CANCEL", cancel.encode())
        print("no answer within %g s: cancel sent" % args.timeout, file=sys.stderr)
        return 5
    r = answer["result"]
    print("%s: %s: %s" % (request.request_id, STATUS.get(r.status, "?"), r.message))
    for warning in r.warnings:
        print("warning: %s" % warning)
    if r.kind == lcmt_wbp_plan_request.KIND_IK and r.posture.num_samples > 0:
        for name, value in zip(r.posture.q_names, r.posture.q[-1]):
            print("  %-20s %10.6f" % (name, value))
    elif r.plan.num_knots > 0:
        print("  %d knots over %.3f s" % (r.plan.num_knots,
                                          r.plan.knots[-1].t - r.plan.knots[0].t))
    return EXIT.get(r.status, 3)


if __name__ == "__main__":
    sys.exit(main())
