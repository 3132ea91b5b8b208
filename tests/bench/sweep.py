#!/usr/bin/env python3
"""Reliability sweep (issue 6): ANYmal (or another robot, --robot) on each terrain, goals x in
{1.5, 1.8, 2.1, 2.4} and y in {-0.2, 0, 0.2}, default settings otherwise.

Usage: tests/bench/sweep.py [--cli build/towr-cli] [--jobs 2] [--out DIR] [--save FILE.md]
                            [--terrains flat,block,...] [--x 1.5,1.8,...] [--y -0.2,0,0.2]
                            [--robot anymal|hyq|biped|monoped] [--duration T]
Writes one problem file per (terrain, x, y) into DIR/problems/ (each includes the public
problems/anymal_<terrain>.yaml task with its name and goal replaced), solves them with
`towr-cli batch -j N` and prints a Markdown table: per terrain, how many goals converged and
passed the independent check (with the median and largest solve time of those), how many the
planner refused before solving (no base height lets the feet stand at the goal; exit 2), and
which failed, then one row per goal (status, iterations, solve time) for comparing two builds.
`--robot` plans the same tasks for another robot preset (the monoped with its `hop`, the
only moving pattern it has), `--duration` with another horizon, to check the planner beyond
the robot and timing the public problems were written for. Takes minutes to an hour (a failing solve
uses its whole solver.max_cpu_time); never use this in ctest.
"""
import csv
import os
import statistics
import subprocess
import sys

import yaml  # Debian python3-yaml

from bench import ROOT, parser, save_table

TERRAIN_PROBLEMS = {"flat": "anymal_flat", "block": "anymal_block", "stairs": "anymal_stairs",
                    "gap": "anymal_gap", "slope": "anymal_slope"}


def floats(text):
    return [float(v) for v in text.split(",") if v.strip()]


def spread(times):
    """'median / max' of solve times, or '-'."""
    if not times:
        return "-"
    return f"{statistics.median(times):.1f} / {max(times):.1f}"


def main():
    ap = parser(__doc__, "sweep")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--terrains", default=",".join(TERRAIN_PROBLEMS))
    ap.add_argument("--x", default="1.5,1.8,2.1,2.4")
    ap.add_argument("--y", default="-0.2,0,0.2")
    ap.add_argument("--robot", help="robot preset instead of the problems' anymal")
    ap.add_argument("--duration", type=float, help="horizon T [s] instead of the problems'")
    args = ap.parse_args()
    if args.duration is not None and not args.duration > 0:
        sys.exit(f"error: --duration must be > 0, got {args.duration}")

    terrains = [t for t in args.terrains.split(",") if t]
    for t in terrains:
        if t not in TERRAIN_PROBLEMS:
            sys.exit(f"error: unknown terrain '{t}' (known: {', '.join(TERRAIN_PROBLEMS)})")
    xs, ys = floats(args.x), floats(args.y)
    problem_dir = os.path.join(args.out, "problems")
    os.makedirs(problem_dir, exist_ok=True)
    files = []
    for t in terrains:
        base = os.path.join(ROOT, "problems", TERRAIN_PROBLEMS[t] + ".yaml")
        task = yaml.safe_load(open(base))
        if args.robot:
            task["robot"] = args.robot
            if args.robot == "monoped":
                task["gait"]["pattern"] = "hop"
        if args.duration is not None:
            task["duration"] = args.duration
        for x in xs:
            for y in ys:
                name = f"sweep_{t}_x{x:g}_y{y:g}".replace("-", "m").replace(".", "p")
                if args.robot:
                    name = name.replace("sweep_", f"sweep_{args.robot}_", 1)
                task["name"] = name
                task["goal"] = {"base": {"pos": [x, y, "nominal"]}}
                path = os.path.join(problem_dir, name + ".yaml")
                with open(path, "w") as f:
                    yaml.safe_dump(task, f, default_flow_style=None, sort_keys=False)
                files.append((t, x, y, name, path))

    cmd = [args.cli, "batch", "-j", str(args.jobs), "-o", args.out, "-q"] + [f[4] for f in files]
    subprocess.run(cmd, check=False)
    rows = {}
    with open(os.path.join(args.out, "summary.csv")) as f:
        for r in csv.DictReader(f):
            rows[r["name"]] = r

    out = ["| terrain | goals | converged and verified | refused | median / max solve [s] of the passes | failed (x, y: status) |",
           "|---|---|---|---|---|---|"]
    total_ok = total_refused = 0
    all_times = []
    for t in terrains:
        mine = [f for f in files if f[0] == t]
        ok, refused, failed, times = 0, 0, [], []
        for (_, x, y, name, _) in mine:
            r = rows.get(name, {})
            good = r.get("converged") == "true" and r.get("verify") == "pass"
            if good:
                ok += 1
                times.append(float(r.get("solve_time_s") or 0))
            elif r.get("status") == "bad_input" and "cannot be solved" in r.get("note", ""):
                # The planner's goal check: no base height lets the feet stand at the goal.
                refused += 1
            else:
                failed.append(f"({x:g}, {y:g}): {r.get('status', 'missing')}"
                              + ("" if r.get("converged") != "true" else " verify fail"))
        total_ok += ok
        total_refused += refused
        all_times += times
        out.append(f"| {t} | {len(mine)} | {ok} | {refused} | {spread(times)} | {'; '.join(failed) or '-'} |")
    out.append(f"| all | {len(files)} | {total_ok} | {total_refused} | {spread(all_times)} | |")
    out += ["", "| goal | status | verify | iterations | solve [s] |", "|---|---|---|---|---|"]
    for (t, x, y, name, _) in files:
        r = rows.get(name, {})
        out.append(f"| {t} ({x:g}, {y:g}) | {r.get('status', 'missing')} | {r.get('verify', '-')} "
                   f"| {r.get('iterations', '-')} | {r.get('solve_time_s', '-')} |")
    print("\n".join(out))
    if args.save:
        save_table(args.save, "Reliability sweep", out)


if __name__ == "__main__":
    main()
