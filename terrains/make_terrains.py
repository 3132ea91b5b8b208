#!/usr/bin/env python3
"""Generates the height-map terrains of terrains/ (issue 3) and their terrain YAML files.

Usage: terrains/make_terrains.py [--out DIR]     (default: the folder of this script)

Python 3 standard library only (no numpy, no PIL): the maps are deterministic (fixed seeds) and
the committed files are exactly what this script writes. Every map is a regular grid with
sample (i, j) at (x0 + i res, y0 + j res); CSV maps have one line per row j (first line y = y0),
the PNG map is 16-bit grayscale with pixel (i, j) counted from the top-left corner
(docs/heightmap.md). All maps cover x in [-1, 3.6], y in [-1.2, 1.2] at 2 cm and are flat and at
z = 0 around the start (x < 0.45, where the robots stand at the beginning of the tasks).

Maps (see docs/heightmap.md for pictures in words and the tasks in problems/):
  rough.png   rough ground: a few hundred random smooth bumps and hollows (2-5 cm, 0.15-0.45 m
              wide) on a gentle long-wave undulation; like a meadow or a trodden dirt path.
  stones.csv  a stone ford: round stones ~0.4 m across with flat tops and 10 cm wide rounded
              rims, laid out irregularly in two lanes along the path, standing 6 cm (+-1 cm)
              above their bed, with gaps of ~4-16 cm between neighbours; flat landings at both
              ends. (Deeper beds, where a foot cannot reach the bottom, do not solve yet:
              docs/heightmap.md.)
  ledge.csv   a ledge: the ground rises by 12 cm over a rounded 0.25 m wide edge whose line
              wanders by +-4 cm along y, with 1 cm of roughness on both levels.
  hills.csv   a 25 cm hill across the path (Gaussian profile, crest wavy along y, flanks up
              to ~20 degrees) on a 4 % cross slope with low swells.
"""
import argparse
import math
import os
import random
import struct
import zlib

X0, Y0, RES = -1.0, -1.2, 0.02
NX, NY = 231, 121  # x in [-1, 3.6], y in [-1.2, 1.2]
START_FLAT = 0.45  # [m] ground exactly 0 for x < START_FLAT - blend, blended in over `blend`


def smoothstep(t):
    """C2 ramp from 0 (t <= 0) to 1 (t >= 1) (quintic)."""
    t = min(1.0, max(0.0, t))
    return t * t * t * (t * (6 * t - 15) + 10)


def start_blend(x, width=0.3):
    """0 on the start area, 1 from START_FLAT + width on."""
    return smoothstep((x - START_FLAT) / width)


def grid(f):
    return [[f(X0 + i * RES, Y0 + j * RES) for i in range(NX)] for j in range(NY)]


# ------------------------------------------------------------------------------------------
# Maps.

def rough():
    rng = random.Random(20261213)
    bumps = []
    for _ in range(320):
        cx = rng.uniform(X0, X0 + (NX - 1) * RES)
        cy = rng.uniform(Y0, Y0 + (NY - 1) * RES)
        sigma = rng.uniform(0.08, 0.22)  # [m] half width ~ 2 sigma
        amp = rng.choice([-1, 1]) * rng.uniform(0.01, 0.025)
        bumps.append((cx, cy, sigma, amp))
    phase = rng.uniform(0, 2 * math.pi)

    def h(x, y):
        z = 0.03 * math.sin(2 * math.pi * x / 2.3 + phase) * math.cos(2 * math.pi * y / 3.1)
        for cx, cy, s, a in bumps:
            d2 = (x - cx) ** 2 + (y - cy) ** 2
            if d2 < 16 * s * s:
                z += a * math.exp(-d2 / (2 * s * s))
        return z * start_blend(x)

    return grid(h)


def stones():
    rng = random.Random(7)
    bed = -0.06    # [m] height of the bed between the stones (tops at 0 +- 1 cm)
    radius = 0.2   # [m] flat top plus rim (x 0.9..1.1 per stone)
    rim = 0.10     # [m] width of the rounded rim
    # Two lanes (left and right feet of a quadruped walking along x at y = 0) of irregular
    # stones; the lanes are offset by half a spacing.
    centres = []
    for lane, y_lane in enumerate((0.2, -0.2)):
        x = 0.70 + 0.2 * lane
        while x < 2.65:
            centres.append((x + rng.uniform(-0.03, 0.03), y_lane + rng.uniform(-0.04, 0.04),
                            radius * rng.uniform(0.9, 1.1), rng.uniform(-0.01, 0.01)))
            x += rng.uniform(0.45, 0.55)  # [m] centre spacing: gaps of ~4-16 cm
    land_start, land_end = 0.55, 2.85  # bed between these x (smooth drop over `rim`)

    def h(x, y):
        # Landings at both ends, the bed in between.
        down = smoothstep((x - land_start) / rim) * (1 - smoothstep((x - land_end) / rim))
        z = bed * down
        for cx, cy, r, top in centres:
            d = math.hypot(x - cx, y - cy)
            if d < r:
                w = smoothstep((r - d) / rim)  # 1 on the flat top, 0 at the stone's foot
                z = max(z, bed + (top - bed) * w)
        return z

    return grid(h)


def ledge():
    rng = random.Random(11)
    step = 0.12         # [m]
    edge_x = 1.15       # [m] mean x of the middle of the edge
    edge_width = 0.25   # [m] rounded part of the edge
    waves = [(rng.uniform(0.01, 0.02), rng.uniform(0.6, 1.6), rng.uniform(0, 2 * math.pi))
             for _ in range(3)]
    bumps = [(rng.uniform(-1, 3.6), rng.uniform(-1.2, 1.2), rng.uniform(0.1, 0.2),
              rng.uniform(-0.006, 0.006)) for _ in range(150)]

    def h(x, y):
        line = edge_x + sum(a * math.sin(2 * math.pi * y / L + p) for a, L, p in waves)
        z = step * smoothstep((x - line) / edge_width + 0.5)
        for cx, cy, s, a in bumps:
            d2 = (x - cx) ** 2 + (y - cy) ** 2
            if d2 < 16 * s * s:
                z += a * math.exp(-d2 / (2 * s * s))
        return z * start_blend(x)

    return grid(h)


def hills():
    rng = random.Random(5)
    # A 25 cm hill across the path (crest at x = 1.6, Gaussian profile, steepest ~20 degrees),
    # tilted sideways by a 4 % cross slope that fades in after the start, plus small swells.
    swells = [(rng.uniform(-1, 3.6), rng.uniform(-1.2, 1.2), rng.uniform(0.25, 0.5),
               rng.uniform(-0.03, 0.03)) for _ in range(40)]

    def h(x, y):
        crest = 1.6 + 0.15 * math.sin(2 * math.pi * y / 2.4)
        z = 0.25 * math.exp(-((x - crest) ** 2) / (2 * 0.4 ** 2)) + 0.04 * y
        for cx, cy, s, a in swells:
            d2 = (x - cx) ** 2 + (y - cy) ** 2
            if d2 < 16 * s * s:
                z += a * math.exp(-d2 / (2 * s * s))
        return z * start_blend(x, 0.5)

    return grid(h)


# ------------------------------------------------------------------------------------------
# Writers.

def write_csv(path, rows, comment):
    with open(path, "w", newline="\n") as f:
        for line in comment.splitlines():
            f.write("# " + line + "\n")
        for row in rows:
            f.write(",".join("%.5f" % (0.0 if abs(z) < 5e-6 else z) for z in row) + "\n")


def write_png16(path, rows, z_offset, z_scale):
    """16-bit grayscale PNG, value = round((z - z_offset) / z_scale)."""
    height, width = len(rows), len(rows[0])
    raw = bytearray()
    for row in rows:
        raw.append(0)  # filter type None
        for z in row:
            v = int(round((z - z_offset) / z_scale))
            if not 0 <= v <= 65535:
                raise ValueError("height %g outside the PNG range" % z)
            raw += struct.pack(">H", v)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 16, 0, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(bytes(raw), 9)))
        f.write(chunk(b"IEND", b""))


def write_terrain_yaml(path, comment, file, z_scale=None, z_offset=None, friction=0.5):
    with open(path, "w", newline="\n") as f:
        for line in comment.splitlines():
            f.write("# " + line + "\n")
        f.write("# Generated by terrains/make_terrains.py; `file` is relative to this file.\n")
        f.write("type: heightmap\n")
        f.write("file: %s\n" % file)
        f.write("origin: [%g, %g]          # [m] world xy of sample (0, 0)\n" % (X0, Y0))
        f.write("resolution: %g            # [m]\n" % RES)
        if z_scale is not None:
            f.write("z_scale: %.12g   # [m per PNG unit]\n" % z_scale)
            f.write("z_offset: %.12g           # [m] height of PNG value 0\n" % z_offset)
        f.write("friction: %g\n" % friction)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    size = "%d x %d samples, %g m, origin (%g, %g)" % (NX, NY, RES, X0, Y0)

    rows = rough()
    lo, hi = -0.15, 0.15  # [m] PNG height range
    z_scale = (hi - lo) / 65535.0
    write_png16(os.path.join(args.out, "rough.png"), rows, lo, z_scale)
    write_terrain_yaml(os.path.join(args.out, "rough.yaml"),
                       "Rough ground: smooth random bumps and hollows of 1-2.5 cm on a 3 cm\n"
                       "long-wave undulation (16-bit PNG, " + size + ").",
                       "rough.png", z_scale, lo)

    csv_maps = [
        ("stones", "Stepping stones", stones,
         "Stepping stones with rounded rims, 6 cm above their bed, in two lanes"),
        ("ledge", "Ledge", ledge, "A 12 cm ledge with a rounded, wavy edge and 1 cm roughness"),
        ("hills", "Hills", hills,
         "A 25 cm hill across the path with a 4 % cross slope and low swells"),
    ]
    for name, title, make, description in csv_maps:
        write_csv(os.path.join(args.out, name + ".csv"), make(),
                  title + " (terrains/make_terrains.py): " + size + ".\n"
                  "Row j is y = y0 + j res, column i is x = x0 + i res; heights [m].")
        write_terrain_yaml(os.path.join(args.out, name + ".yaml"),
                           description + "\n(CSV, " + size + ").", name + ".csv")

if __name__ == "__main__":
    main()
