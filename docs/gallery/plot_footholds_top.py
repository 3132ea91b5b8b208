#!/usr/bin/env python3
"""Top-down view of a zmp_footholds result, like thesis Fig. 3.5, as a PNG (needs gnuplot).

Usage: docs/gallery/plot_footholds_top.py RESULT_DIR [-o OUT.png] [--polygons K ...]

Draws the CoM path coloured by the foot swinging at that time (grey: all feet in contact), the
ZMP every 0.1 s (red dots), the initial footholds (squares), the optimized footholds (circles,
in the colour of their foot) and the support polygons of the motion segments K (default: two
consecutive steps in the middle of the walk). Reads trajectory.csv and phases.csv of the result.
A standalone stop-gap until `solve` writes plots; not used by any test.
"""
import argparse
import csv
import math
import os
import subprocess

COLOURS = {"LF": "#1f77b4", "RF": "#2ca02c", "LH": "#9467bd", "RH": "#ff7f0e"}
FALLBACK = ["#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"]
GREY = "#999999"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("-o", "--out")
    ap.add_argument("--polygons", type=int, nargs="*")
    args = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(args.result, "trajectory.csv"))))
    phases = list(csv.DictReader(open(os.path.join(args.result, "phases.csv"))))
    feet = [c[:-8] for c in rows[0] if c.endswith("_contact")]
    colour = {f: COLOURS.get(f, FALLBACK[i % len(FALLBACK)]) for i, f in enumerate(feet)}

    def swing_of(r):
        s = [f for f in feet if r[f + "_contact"] == "0"]
        return s[0] if s else None

    segments = []  # (swing foot or None, rows), consecutive rows with the same swing foot
    for r in rows:
        key = swing_of(r)
        if not segments or segments[-1][0] != key:
            if segments:
                segments[-1][1].append(r)  # join the pieces of the path
            segments.append((key, []))
        segments[-1][1].append(r)

    chosen = args.polygons
    if chosen is None:
        mid = len(segments) // 2
        chosen = [mid, mid + 1] if len(segments) > 2 else [0]

    blocks, plots = [], []

    def block(name, lines):
        blocks.append(f"${name} << EOD\n" + "\n".join(lines) + "\nEOD\n")

    for k in chosen:
        if not 0 <= k < len(segments):
            continue
        key, seg = segments[k]
        r = seg[len(seg) // 2]
        stance = [(float(r[f + "_x"]), float(r[f + "_y"])) for f in feet if r[f + "_contact"] == "1"]
        cx = sum(p[0] for p in stance) / len(stance)
        cy = sum(p[1] for p in stance) / len(stance)
        stance.sort(key=lambda p: math.atan2(p[1] - cy, p[0] - cx))
        stance.append(stance[0])
        block(f"poly{k}", ["%.6f %.6f" % p for p in stance])
        c = colour[key] if key else GREY
        plots.append(f'$poly{k} with filledcurves fc rgb "{c}" fs transparent solid 0.15 notitle')
        plots.append(f'$poly{k} with lines lc rgb "{c}" lw 1 notitle')
    for k, (key, seg) in enumerate(segments):
        block(f"com{k}", ["%s %s" % (r["base_x"], r["base_y"]) for r in seg])
        c = colour[key] if key else GREY
        title = f'"swing {key}"' if key and all(s[0] != key for s in segments[:k]) else "notitle"
        if key is None and k == 0:
            title = '"all feet in contact"'
        plots.append(f'$com{k} with lines lc rgb "{c}" lw 3 ' +
                     (f"title {title}" if title != "notitle" else "notitle"))
    zx = "zmp_x" if "zmp_x" in rows[0] else "cop_x"
    zy = "zmp_y" if "zmp_y" in rows[0] else "cop_y"
    block("zmp", ["%s %s" % (r[zx], r[zy]) for r in rows
                  if abs(float(r["t"]) * 10 - round(float(r["t"]) * 10)) < 1e-6])
    plots.append('$zmp with points pt 7 ps 0.6 lc rgb "red" title "ZMP (every 0.1 s)"')
    seen = set()
    initial, optimized = [], {}
    for p in phases:
        if p["contact"] != "1":
            continue
        xy = "%s %s" % (p["foothold_x"], p["foothold_y"])
        if p["foot"] not in seen:
            seen.add(p["foot"])
            initial.append((p["foot"], xy))
        else:
            optimized.setdefault(p["foot"], []).append(xy)
    for i, (foot, xy) in enumerate(initial):
        block(f"init{i}", [xy])
        plots.append(f'$init{i} with points pt 4 ps 2.5 lw 2 lc rgb "{colour[foot]}" ' +
                     ('title "initial footholds"' if i == 0 else "notitle"))
    for i, (foot, xys) in enumerate(optimized.items()):
        block(f"opt{i}", xys)
        plots.append(f'$opt{i} with points pt 6 ps 2.5 lw 2 lc rgb "{colour[foot]}" ' +
                     ('title "optimized footholds"' if i == 0 else "notitle"))

    out = args.out or os.path.join(args.result, "footholds_top.png")
    name = os.path.basename(os.path.normpath(args.result))
    script = "".join(blocks) + (
        f'set terminal pngcairo size 1000,800 font "sans,11"\nset output "{out}"\n'
        f'set size ratio -1\nset grid\nset key outside bottom center horizontal\n'
        f'set xlabel "x [m]"\nset ylabel "y [m]"\n'
        f'set title "{name}: CoM coloured by the swinging foot, ZMP, support polygons" noenhanced\n'
        "plot " + ", \\\n     ".join(plots) + "\n")
    subprocess.run(["gnuplot"], input=script.encode(), check=True)
    print(out)


if __name__ == "__main__":
    main()
