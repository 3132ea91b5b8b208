#!/usr/bin/env python3
"""Benchmark: cost of loading a height map (CSV and 16-bit PNG) of N x N samples.

Usage: tests/bench/heightmap_load.py [--cli build/towr-cli] [--size 500] [--runs 15]

Writes an N x N map (smooth random bumps) as CSV and as PNG into a temporary folder, and times
`towr-cli validate` (median wall time of --runs runs) on a problem with that terrain and on the
same problem with flat terrain. `validate` builds the terrain twice (once when loading the
problem, once when checking that it can be planned), so the cost of one load is
(t_map - t_flat) / 2. It includes reading and parsing the file and the spline coefficients.
Wall times on a shared machine are inflated by other load; never use this in a unit test.
"""
import argparse
import math
import os
import random
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def heights(n):
    rng = random.Random(1)
    waves = [(rng.uniform(0.01, 0.05), rng.uniform(0.5, 4), rng.uniform(0.5, 4),
              rng.uniform(0, 6.3)) for _ in range(8)]
    res = 0.02
    return [[sum(a * math.sin(kx * i * res + ky * j * res + p) for a, kx, ky, p in waves)
             for i in range(n)] for j in range(n)]


def write_csv(path, rows):
    with open(path, "w") as f:
        for row in rows:
            f.write(",".join("%.5f" % z for z in row) + "\n")


def write_png(path, rows, lo, scale):
    raw = bytearray()
    for row in rows:
        raw.append(0)
        for z in row:
            raw += struct.pack(">H", max(0, min(65535, int(round((z - lo) / scale)))))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(
            ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", len(rows[0]), len(rows), 16, 0, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(bytes(raw), 6)))
        f.write(chunk(b"IEND", b""))


def median_time(cmd, runs):
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE).returncode
        times.append(time.perf_counter() - t0)
        if rc != 0:
            sys.exit("failed: " + " ".join(cmd))
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "towr-cli"))
    ap.add_argument("--size", type=int, default=500)
    ap.add_argument("--runs", type=int, default=15)
    args = ap.parse_args()
    n = args.size
    with tempfile.TemporaryDirectory() as tmp:
        rows = heights(n)
        write_csv(os.path.join(tmp, "map.csv"), rows)
        write_png(os.path.join(tmp, "map.png"), rows, -0.5, 1.0 / 65535)
        problems = {}
        for name, terrain in [("flat", "flat"),
                              ("csv", "{type: heightmap, file: map.csv, origin: [-1, -5]}"),
                              ("png", "{type: heightmap, file: map.png, origin: [-1, -5], "
                                      "z_scale: %.12g, z_offset: -0.5}" % (1.0 / 65535))]:
            path = os.path.join(tmp, name + ".yaml")
            with open(path, "w") as f:
                f.write("name: load_%s\nrobot: anymal\nterrain: %s\n" % (name, terrain))
            problems[name] = path
        t = {name: median_time([args.cli, "validate", path], args.runs)
             for name, path in problems.items()}
        size_csv = os.path.getsize(os.path.join(tmp, "map.csv")) / 1e6
        size_png = os.path.getsize(os.path.join(tmp, "map.png")) / 1e6
    print("| map %d x %d | file [MB] | validate [ms] (median of %d) | one load [ms] |" %
          (n, n, args.runs))
    print("|---|---|---|---|")
    print("| flat (no file) | | %.1f | |" % (1e3 * t["flat"]))
    print("| CSV | %.2f | %.1f | %.1f |" % (size_csv, 1e3 * t["csv"],
                                           1e3 * (t["csv"] - t["flat"]) / 2))
    print("| 16-bit PNG | %.2f | %.1f | %.1f |" % (size_png, 1e3 * t["png"],
                                                  1e3 * (t["png"] - t["flat"]) / 2))


if __name__ == "__main__":
    main()
