#!/usr/bin/env python3
"""Issue 6's speed targets: each scenario TOWR was measured on, solved with towr-cli, against
a quarter of TOWR's Ipopt time (gap_biped: the thesis' 4.1 s for its 1 m gap, Table 5.1).

Usage: tests/bench/towr_compare.py [--cli build/towr-cli] [--runs 3] [--out DIR] [--save FILE.md]
                                   [--only PROBLEM,...]
TOWR's times are the issue's (Ipopt 3.11.9 + MUMPS, limited-memory Hessian, tol 1e-3, 40 s CPU
cap, median of 5 on a 2-core machine like this one); towr-cli's are Ipopt's wall time from
summary.json, the median of --runs. A solve that does not converge or pass the check is not
repeated: the row reports it failed, with that run's time (the budget, not a speed). Each
scenario is a public problem file with the `--set` overrides that make it TOWR's task: the
same robot, terrain, goal, horizon and steps per foot, with the step timing fixed or
optimized as TOWR's measurement had it (TOWR's ANYmal tasks end at x = 2.0, the problem
files at 2.1). Where the problem file itself optimizes the timing because the fixed one
fails the check, both are listed ("default" is the file as it is). "TOWR / towr-cli" is the
ratio of the times for a passing plan (the target is 4; gap_biped's is 1). "met" needs a
converged, verified plan within the target. Runs are sequential; takes a few minutes (each
failing solve uses its whole solver.max_cpu_time); never use this in ctest.
"""
import os
import statistics
import sys

from bench import ROOT, iteration_span, parser, passed, per_solve, save_table, solve_once

FIXED = "gait.optimize_timing=false"
OPT = "gait.optimize_timing=true"
TO_2 = "goal.base.pos=[2.0,0,nominal]"  # TOWR's ANYmal goal (the problem files go to x = 2.1)

# name, problem file, overrides, timing, TOWR [s], TOWR iterations (None: not given), target [s]
# (None: a quarter of TOWR's time).
SCENARIOS = [
    ("anymal_flat to x = 2.0", "anymal_flat", [TO_2], "fixed", 0.48, 10, None),
    ("anymal_block to x = 2.0", "anymal_block", [TO_2, FIXED], "fixed", 1.47, 40, None),
    ("anymal_block to x = 2.0", "anymal_block", [TO_2], "default", 1.47, 40, None),
    ("anymal_stairs to x = 2.0", "anymal_stairs", [TO_2, FIXED], "fixed", 0.91, 27, None),
    ("anymal_stairs to x = 2.0", "anymal_stairs", [TO_2], "default", 0.91, 27, None),
    ("anymal_gap to x = 2.0", "anymal_gap", [TO_2, FIXED], "fixed", 2.89, 79, None),
    ("anymal_gap to x = 2.0", "anymal_gap", [TO_2], "default", 2.89, 79, None),
    ("anymal_slope to x = 2.0", "anymal_slope", [TO_2], "fixed", 1.08, 42, None),
    ("monoped chimney", "hopper_chimney", [FIXED], "fixed", 0.67, 46, None),
    ("monoped chimney", "hopper_chimney", [OPT], "optimized", 2.6, None, None),
    ("monoped chimney_lr", "hopper_chimney", ["terrain=chimney_lr", FIXED], "fixed", 0.63, 37,
     None),
    ("monoped chimney_lr", "hopper_chimney", ["terrain=chimney_lr", OPT], "optimized", 2.1, None,
     None),
    ("biped chimney", "biped_chimney_lr", ["terrain=chimney", OPT], "optimized", 4.7, None, None),
    ("biped chimney_lr", "biped_chimney_lr", [OPT], "optimized", 2.9, None, None),
    ("hyq walk flat", "hyq_walk_flat", [FIXED], "fixed", 0.31, None, None),
    ("hyq walk flat", "hyq_walk_flat", [OPT], "optimized", 2.47, 28, None),
    ("gap_biped (thesis, 1 m gap)", "gap_biped", [], "default", 4.1, 21, 4.1),
]


def main():
    ap = parser(__doc__, "towr_compare")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--only", help="comma-separated problem files (e.g. anymal_flat,gap_biped)")
    args = ap.parse_args()
    if args.runs < 1:
        sys.exit(f"error: --runs must be at least 1, got {args.runs}")
    only = {n for n in args.only.split(",") if n} if args.only else None
    if only:
        unknown = only - {s[1] for s in SCENARIOS}
        if unknown:
            sys.exit(f"error: --only: no scenario uses {', '.join(sorted(unknown))}")

    head = ["scenario", "timing", "TOWR [s] (iterations)", "target [s]", "towr-cli status",
            "verify", "iterations", "per solve: iterations (s)", "median solve [s]",
            "TOWR / towr-cli", "runs", "met"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    met = total = 0
    for k, (name, problem, sets, timing, towr_s, towr_it, target) in enumerate(SCENARIOS):
        if only and problem not in only:
            continue
        target = towr_s / 4 if target is None else target
        path = os.path.join(ROOT, "problems", problem + ".yaml")
        summaries = []
        for r in range(args.runs):
            _, s = solve_once(args.cli, path, os.path.join(args.out, f"{k:02d}_{problem}", str(r)),
                              sets)
            summaries.append(s)
            print(f"{name} ({timing}) run {r + 1}: {s['status'] if s else 'no summary'}",
                  file=sys.stderr)
            if not passed(s):
                break
        last = summaries[-1]  # every earlier run passed
        plan_ok = passed(last)
        towr = f"{towr_s:g}" + (f" ({towr_it})" if towr_it is not None else "")
        if last is None:
            t, cells = None, ["no summary", "-", "-", "-", "-", "-"]
        else:
            # All runs passed: their median. Otherwise the failed (last) run's own time.
            t = statistics.median(s["solve_time_s"] for s in summaries) if plan_ok else \
                last["solve_time_s"]
            cells = [last["status"], "pass" if plan_ok else "FAIL", iteration_span(summaries),
                     per_solve(summaries if plan_ok else [last]) or "-",
                     f"{t:.2f}", f"{towr_s / t:.2f}" if plan_ok and t > 0 else "-"]
        within = plan_ok and t <= target
        total += 1
        met += within
        lines.append("| " + " | ".join([name, timing, towr, f"{target:.2f}"] + cells +
                                       [str(len(summaries)), "yes" if within else "no"]) + " |")
    lines.append(f"\n{met} of {total} scenarios within the target.")
    print("\n".join(lines))
    if args.save:
        save_table(args.save, "TOWR comparison", lines)


if __name__ == "__main__":
    main()
