#!/usr/bin/env python3
"""Top-down plot of a zmp_vertex result, like thesis Fig. 4.5 (free-standing, gnuplot).

Usage: docs/tools/zmp_topdown.py RESULT_DIR [-o PNG]     (default RESULT_DIR/plots/topdown.png)

Draws the support area of every contact phase (convex hull of the foot vertices of the feet in
contact, transparent), the CoM path r(t) (line), the CoP p_c(t) (red dots, one per output sample),
the initial footholds (squares) and the optimized footholds (circles). Reads trajectory.csv,
phases.csv and the foot polygon from problem.yaml. Foot yaw is not in the output files, so
polygonal feet are drawn unrotated. Needs python3 and gnuplot (Debian: gnuplot-nox).
"""
import argparse
import ast
import csv
import os
import re
import subprocess
import tempfile


def hull(points):
    pts = sorted(set(points))
    if len(pts) <= 2:
        return pts
    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def foot_vertices(problem_yaml):
    with open(problem_yaml) as f:
        m = re.search(r"^\s*foot_vertices:\s*(\[.*\])\s*$", f.read(), re.M)
    return [tuple(v) for v in ast.literal_eval(m.group(1))] if m else [(0.0, 0.0)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    out = a.output or os.path.join(a.result, "plots", "topdown.png")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    verts = foot_vertices(os.path.join(a.result, "problem.yaml"))
    with open(os.path.join(a.result, "trajectory.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows or "cop_x" not in rows[0]:
        raise SystemExit("no cop_x/cop_y columns: not a zmp_* result")
    feet = [c[:-8] for c in rows[0] if c.endswith("_contact")]

    tmp = tempfile.mkdtemp(prefix="topdown_")
    # Support areas: one polygon per run of samples with the same feet in contact at the same
    # places (swinging feet do not matter).
    with open(os.path.join(tmp, "areas.dat"), "w") as f:
        last = None
        for r in rows:
            key = tuple(r[ft + "_contact"] == "1" for ft in feet)
            pos = tuple((round(float(r[ft + "_x"]), 4), round(float(r[ft + "_y"]), 4)) for ft in feet)
            stance = tuple(p for p, c in zip(pos, key) if c)
            if (key, stance) == last:
                continue
            last = (key, stance)
            pts = [(p[0] + v[0], p[1] + v[1]) for p, c in zip(pos, key) if c for v in verts]
            poly = hull(pts)
            for p in poly + poly[:1]:
                f.write(f"{p[0]} {p[1]}\n")
            f.write("\n\n")
    with open(os.path.join(tmp, "path.dat"), "w") as f:
        for r in rows:
            f.write(f"{r['base_x']} {r['base_y']} {r['cop_x']} {r['cop_y']}\n")
    with open(os.path.join(a.result, "phases.csv")) as f:
        stances = [p for p in csv.DictReader(f) if p["contact"] in ("1", "true")]
    with open(os.path.join(tmp, "feet.dat"), "w") as f:
        for p in stances:
            f.write(f"{p['foothold_x']} {p['foothold_y']} {1 if p['phase'] == '0' else 0}\n")
    script = f"""
set terminal pngcairo size 1200,600
set output '{out}'
set size ratio -1
set xlabel 'x [m]'
set ylabel 'y [m]'
set key outside right
set style fill transparent solid 0.12 noborder
plot '{tmp}/areas.dat' with filledcurves closed lc rgb '#2a9d2a' title 'support areas', \\
     '{tmp}/path.dat' using 3:4 with points pt 7 ps 0.4 lc rgb 'red' title 'CoP p_c', \\
     '{tmp}/path.dat' using 1:2 with lines lw 2 lc rgb 'black' title 'CoM r', \\
     '{tmp}/feet.dat' using 1:($3 == 1 ? $2 : 1/0) with points pt 5 ps 1.5 lc rgb 'blue' title 'initial footholds', \\
     '{tmp}/feet.dat' using 1:($3 == 0 ? $2 : 1/0) with points pt 6 ps 1.5 lc rgb 'blue' title 'footholds'
"""
    subprocess.run(["gnuplot"], input=script.encode(), check=True)
    print(out)


if __name__ == "__main__":
    main()
