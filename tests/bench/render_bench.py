#!/usr/bin/env python3
"""Rendering benchmark: re-renders a result directory several times, prints a Markdown table.

Usage: tests/bench/render_bench.py [--cli build/towr-cli] [--runs 3] [--dir RESULT_DIR]
       [--problem problems/gap_biped.yaml] [--size 960x540] [--fps 30]

Without --dir, the problem (default gap_biped, a 4.4 s motion) is solved once into
results/bench_render/ (with --no-render). Then `towr-cli render DIR --size --fps` runs --runs
times (frames, motion.mp4, motion.gif and plots), each after a `render --draw-only` run that
measures the drawing alone. The table gives, as medians over the runs: frames, frames/s of the
drawing alone and within the full render (where the encoders run at the same time), the
whole-command wall time, and the CPU time of the command (all its threads and child
processes: ffmpeg, gnuplot). The load average is printed: on a shared machine wall times
are inflated by other processes. Never use these numbers in a unit test.
"""
import argparse
import os
import re
import resource
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LINE = re.compile(r"render:\s+(\d+) frames (\d+)x(\d+) at ([\d.]+) fps: draw ([\d.]+) s "
                  r"\(([\d.]+) frames/s\), write ([\d.]+) s, video ([\d.]+) s")


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "towr-cli"))
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--dir", help="an existing result directory to re-render")
    ap.add_argument("--problem", default=os.path.join(ROOT, "problems", "gap_biped.yaml"))
    ap.add_argument("--size", default="960x540")
    ap.add_argument("--fps", default="30")
    ap.add_argument("--extra", action="append", default=[], help="passed on to render")
    args = ap.parse_args()

    d = args.dir
    if not d:
        d = os.path.join(ROOT, "results", "bench_render")
        print(f"solving {args.problem} into {d} ...", file=sys.stderr)
        subprocess.run([args.cli, "solve", args.problem, "-o", d, "-q", "--no-render"])
        if not os.path.isfile(os.path.join(d, "trajectory.csv")):
            sys.exit("the solve wrote no trajectory.csv")

    def render(extra):
        cpu0, t0 = children_cpu(), time.monotonic()
        p = subprocess.run([args.cli, "render", d, "--size", args.size, "--fps", args.fps] +
                           extra + args.extra, capture_output=True, text=True)
        wall, cpu = time.monotonic() - t0, children_cpu() - cpu0
        m = LINE.search(p.stdout)
        if p.returncode != 0 or not m:
            sys.exit(f"render failed (exit {p.returncode}):\n{p.stdout}\n{p.stderr}")
        if p.stderr.strip():
            print(p.stderr.strip(), file=sys.stderr)
        return {"frames": int(m.group(1)), "draw_s": float(m.group(5)),
                "fps": float(m.group(6)), "write_s": float(m.group(7)),
                "video_s": float(m.group(8)), "wall_s": wall, "cpu_s": cpu}

    rows, draw_rows = [], []
    for k in range(args.runs):
        draw_rows.append(render(["--draw-only"]))  # the drawing alone, nothing else running
        rows.append(render([]))                    # the whole render
        print(f"run {k + 1}/{args.runs}: {rows[-1]['wall_s']:.2f} s", file=sys.stderr)

    med = lambda rs, key: statistics.median(r[key] for r in rs)
    load = os.getloadavg()
    print(f"render benchmark: {d}, {args.size} at {args.fps} fps, {args.runs} runs (median); "
          f"load average {load[0]:.1f} {load[1]:.1f} {load[2]:.1f} on {os.cpu_count()} CPUs\n")
    print("| frames | drawing alone [frames/s] | draw in full render [frames/s] | "
          "write [s] | video tail [s] | whole render [s] | CPU [s] |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    print(f"| {int(med(rows, 'frames'))} | {med(draw_rows, 'fps'):.0f} | {med(rows, 'fps'):.0f} | "
          f"{med(rows, 'write_s'):.2f} | {med(rows, 'video_s'):.2f} | {med(rows, 'wall_s'):.2f} | "
          f"{med(rows, 'cpu_s'):.2f} |")
    print("\ndrawing alone: `render --draw-only` (OpenGL drawing + read-back, towr-cli's own timer, "
          "labels excluded, nothing written). Full render: frames/NNNNNN.png + motion.mp4 + "
          "motion.gif (ffmpeg fed while drawing) + plots/*.png (gnuplot, in parallel); write = "
          "labels and waiting for the PNG writer/encoders; video tail = after the last frame "
          "until the encoders finish; CPU = user + system time of the command and its children.")

if __name__ == "__main__":
    main()
