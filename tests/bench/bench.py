#!/usr/bin/env python3
"""Benchmark: solves problems several times and prints a Markdown table.

Usage: tests/bench/bench.py [--cli build/towr-cli] [--runs 5] [--out DIR] [--save FILE.md]
                            [--set key=value ...] [PROBLEM.yaml ...]
(default: every problems/*.yaml). Each run writes a result directory under --out; the table
uses summary.json (iterations, sizes, Jacobian non-zeros, solve time, evaluation time, verify).
Median/min/max over the runs. Solve time is Ipopt's wall time as reported by towr-cli (all
planner stages); "per solve" splits the iterations and the median seconds over the solver runs
of the plan (summary.json `solves`: stage 0, stage 1, stage 2, check rounds, in order; the
sizes are those of the plan's final problem, which need not be the last run's: a check round
that does not converge is dropped); "eval [%]" is the share of it spent in towr-cli's own
function and Jacobian callbacks (summary.json eval_time_s), "Ipopt [%]" the rest (Ipopt's linear algebra, MUMPS,
L-BFGS). Runs are sequential; never use this in a unit test. --save writes the table with the
command, commit and date to FILE.md (keep the output of each run you report).
"""
import argparse
import datetime
import glob
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def solve_once(cli, path, out, sets=()):
    """Runs `towr-cli solve` quietly without rendering; returns (exit code, summary.json or None).
    A summary.json left in `out` by an earlier run is removed first, so that a run that writes
    none (bad input) is not reported with the old one."""
    try:
        os.remove(os.path.join(out, "summary.json"))
    except FileNotFoundError:
        pass
    cmd = [cli, "solve", path, "-o", out, "-q", "--no-render"]
    for s in sets:
        cmd += ["--set", s]
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    try:
        with open(os.path.join(out, "summary.json")) as f:
            return rc, json.load(f)
    except OSError:
        return rc, None


def passed(summary):
    """Whether a run's summary.json (or None) is a converged plan that passed the check."""
    return bool(summary and summary["converged"] and summary["verify"]
                and summary["verify"]["passed"])


def iteration_span(summaries):
    """The runs' iteration count, or 'lo-hi' where they differ."""
    its = sorted({s["iterations"] for s in summaries})
    return str(its[0]) if len(its) == 1 else f"{its[0]}-{its[-1]}"


def per_solve(summaries):
    """The solver runs of a plan (summary.json `solves`: stage 0, stage 1, ..., check rounds)
    as 'iterations per run (median seconds per run)', e.g. '60 + 9 + 31 (7.61 + 1.71 + 3.22)';
    '' for summaries written before `solves` existed. The seconds are medians over the runs
    whose solves have the same labels and iterations as the first run's; if that is not all
    of them, '[k of n runs]' says how many."""
    first = summaries[0].get("solves") if summaries else None
    if not first:
        return ""
    key = [(r["stage"], r["iterations"]) for r in first]
    same = [s["solves"] for s in summaries
            if [(r["stage"], r["iterations"]) for r in s.get("solves", [])] == key]
    its = " + ".join(str(r["iterations"]) for r in first)

    def median_time(k):
        times = [run[k]["solve_time_s"] for run in same if run[k]["solve_time_s"] is not None]
        return f"{statistics.median(times):.2f}" if times else "-"

    secs = " + ".join(median_time(k) for k in range(len(first)))
    note = f" [{len(same)} of {len(summaries)} runs]" if len(same) < len(summaries) else ""
    return f"{its} ({secs}){note}"


def save_table(path, title, lines):
    """Writes the table to `path` under a header naming the date, commit, cores and command."""
    try:
        commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True).stdout.strip()
    except OSError:
        commit = "?"
    script = "tests/bench/" + os.path.basename(sys.argv[0])
    with open(path, "w") as f:
        f.write(f"# {title} {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC "
                f"(commit {commit or '?'}, {os.cpu_count()} cores)\n\n")
        f.write("Command: `" + " ".join([script] + sys.argv[1:]) + "`\n\n")
        f.write("\n".join(lines) + "\n")
    print(f"saved to {path}", file=sys.stderr)


def parser(doc, out):
    """The benchmark scripts' common options: --cli, --out (default results/<out>), --save."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "towr-cli"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", out))
    ap.add_argument("--save", help="also write the table (with command, commit, date) to this file")
    return ap


def main():
    ap = parser(__doc__, "bench")
    ap.add_argument("problems", nargs="*")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--set", action="append", default=[], help="passed on as --set")
    args = ap.parse_args()
    problems = args.problems or sorted(glob.glob(os.path.join(ROOT, "problems", "*.yaml")))

    rows = []
    for path in problems:
        name = os.path.splitext(os.path.basename(path))[0]
        runs = []
        for k in range(args.runs):
            rc, summary = solve_once(args.cli, path, os.path.join(args.out, name, str(k)), args.set)
            runs.append((rc, summary))
            print(f"{name} run {k + 1}/{args.runs}: exit {rc}", file=sys.stderr)
        ok = [s for _, s in runs if s]
        if not ok:
            rows.append([name, "error"] + [""] * 12)
            continue
        t = [s["solve_time_s"] for s in ok]
        it = ok[0]["iterations"]
        conv = all(s["converged"] for s in ok)
        ver = all(s["verify"] and s["verify"]["passed"] for s in ok)
        nnz = ok[0].get("n_jacobian_nonzeros")
        shares = [s["eval_time_s"] / s["solve_time_s"] for s in ok
                  if s.get("eval_time_s") is not None and s["solve_time_s"]]
        share = statistics.median(shares) * 100 if shares else None
        rows.append([
            name,
            "yes" if conv else "no",
            "pass" if ver else "FAIL",
            iteration_span(ok),
            per_solve(ok),
            str(ok[0]["n_variables"]),
            str(ok[0]["n_constraints"]),
            str(nnz) if nnz is not None else "",
            f"{statistics.median(t):.3f}",
            f"{min(t):.3f} / {max(t):.3f}",
            f"{statistics.median(t) / max(it, 1) * 1000:.1f}",
            f"{share:.1f}" if share is not None else "",
            f"{100 - share:.1f}" if share is not None else "",
            str(len(ok)),
        ])
    head = ["problem", "converged", "verify", "iterations", "per solve: iterations (s)",
            "variables", "constraints",
            "Jacobian nnz", "median solve [s]", "min / max [s]", "ms / iteration", "eval [%]",
            "Ipopt [%]", "runs"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    print("\n".join(lines))
    if args.save:
        save_table(args.save, "Benchmark", lines)


if __name__ == "__main__":
    main()
