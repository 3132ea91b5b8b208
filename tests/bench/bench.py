#!/usr/bin/env python3
"""Benchmark: solves problems several times and prints a Markdown table.

Usage: tests/bench/bench.py [--cli build/towr-cli] [--runs 5] [--out DIR] [PROBLEM.yaml ...]
(default: every problems/*.yaml). Each run writes a result directory under --out; the table
uses summary.json (iterations, sizes, solve time, verify). Median/min/max over the runs.
Solve time is Ipopt's wall time as reported by towr-cli; never use this in a unit test.
"""
import argparse
import glob
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("problems", nargs="*")
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "towr-cli"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "bench"))
    ap.add_argument("--set", action="append", default=[], help="passed on as --set")
    args = ap.parse_args()
    problems = args.problems or sorted(glob.glob(os.path.join(ROOT, "problems", "*.yaml")))

    rows = []
    for path in problems:
        name = os.path.splitext(os.path.basename(path))[0]
        runs = []
        for k in range(args.runs):
            out = os.path.join(args.out, name, str(k))
            cmd = [args.cli, "solve", path, "-o", out, "-q", "--no-render"]
            for s in args.set:
                cmd += ["--set", s]
            rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
            try:
                with open(os.path.join(out, "summary.json")) as f:
                    s = json.load(f)
            except OSError:
                s = None
            runs.append((rc, s))
            print(f"{name} run {k + 1}/{args.runs}: exit {rc}", file=sys.stderr)
        ok = [s for _, s in runs if s]
        if not ok:
            rows.append([name, "error", "", "", "", "", "", "", ""])
            continue
        t = [s["solve_time_s"] for s in ok]
        it = ok[0]["iterations"]
        conv = all(s["converged"] for s in ok)
        ver = all(s["verify"]["passed"] for s in ok)
        rows.append([
            name,
            "yes" if conv else "no",
            "pass" if ver else "FAIL",
            str(it),
            str(ok[0]["n_variables"]),
            str(ok[0]["n_constraints"]),
            f"{statistics.median(t):.3f}",
            f"{min(t):.3f} / {max(t):.3f}",
            f"{statistics.median(t) / max(it, 1) * 1000:.1f}",
        ])
    head = ["problem", "converged", "verify", "iterations", "variables", "constraints",
            "median solve [s]", "min / max [s]", "ms / iteration"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
