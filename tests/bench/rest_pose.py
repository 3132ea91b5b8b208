#!/usr/bin/env python3
"""Can ANYmal stand at rest at a goal over TOWR's gap terrain? (issue 6, session 15)

The planner's goal check (lib/problem/goal_reach.cc) asks only whether every foot can stand on
the terrain inside its range-of-motion box. This script asks in addition whether, for some
such footholds and base height, contact forces inside the friction pyramids (friction 0.5,
normal force 0-1000 N, the pyramid in the terrain's tangent frame as in the NLP) balance
gravity with zero net moment about the CoM: a rest pose. It samples footholds and base
heights at random (half of them within 2 cm inside a rim, where the only reachable ground
inside the gap is) and solves one linear feasibility problem per kinematically valid
sample.

Numbers: ANYmal and the gap as in ../shared/reference/towr-facts.md (mass 29.5 kg, nominal
feet (+-0.34, +-0.19, -0.42), box +-(0.15, 0.10, 0.10); gap on [1.0, 1.5], 1.5 m deep
parabola); goal orientation level, as in the sweep. --widen grows the boxes (0.01 = the goal
check's margin).

Usage: tests/bench/rest_pose.py [--samples 20000] [--widen 0] [--goals 1.5,0 1.8,0 ...]
Needs python3-scipy (Debian package; scipy.optimize.linprog, HiGHS). Not part of ctest.
Session 15: at x = 1.5 (y = -0.2, 0, 0.2) none of the 15,600-15,900 valid samples per goal
(--samples 600000 --widen 0.01) can rest; with the default 20,000 and exact boxes, 63 % of
the valid samples at (1.8, 0) and all at (2.1, 0) can.
"""
import argparse
import sys

try:
    import numpy as np
    from scipy.optimize import linprog
except ImportError as e:  # an optional analysis tool: the project does not install scipy
    sys.exit(f"rest_pose.py needs numpy and scipy ({e}); on Debian: apt-get install python3-scipy")

MASS, GRAVITY, FRICTION, MAX_NORMAL = 29.5, 9.80665, 0.5, 1000.0
NOMINAL = np.array([[0.34, 0.19, -0.42], [0.34, -0.19, -0.42],
                    [-0.34, 0.19, -0.42], [-0.34, -0.19, -0.42]])
BOX = np.array([0.15, 0.10, 0.10])
GAP_START, GAP_WIDTH, GAP_DEPTH = 1.0, 0.5, 1.5
RIM_BAND = 0.02  # [m]


def height(x):
    c = GAP_START + 0.5 * GAP_WIDTH
    inside = GAP_START <= x <= GAP_START + GAP_WIDTH
    return 4 * GAP_DEPTH / GAP_WIDTH**2 * (x - c) ** 2 - GAP_DEPTH if inside else 0.0


def slope(x):
    c = GAP_START + 0.5 * GAP_WIDTH
    inside = GAP_START <= x <= GAP_START + GAP_WIDTH
    return 8 * GAP_DEPTH / GAP_WIDTH**2 * (x - c) if inside else 0.0


def tangent_frame(x):
    s = slope(x)
    n = np.array([-s, 0.0, 1.0]) / np.hypot(s, 1.0)
    t1 = np.array([1.0, 0.0, s]) / np.hypot(s, 1.0)
    return n, t1, np.array([0.0, 1.0, 0.0])


def can_rest(com, feet):
    """Forces in the pyramids with total m g upwards and zero moment about com?"""
    a_eq = np.zeros((6, 12))
    b_eq = np.array([0.0, 0.0, MASS * GRAVITY, 0.0, 0.0, 0.0])
    a_ub, b_ub = [], []
    for i, p in enumerate(feet):
        r = p - com
        a_eq[0:3, 3 * i:3 * i + 3] = np.eye(3)
        a_eq[3:6, 3 * i:3 * i + 3] = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]],
                                                [-r[1], r[0], 0]])
        n, t1, t2 = tangent_frame(p[0])
        for t in (t1, t2):
            for sign in (1.0, -1.0):
                row = np.zeros(12)
                row[3 * i:3 * i + 3] = sign * t - FRICTION * n
                a_ub.append(row)
                b_ub.append(0.0)
        for sign, bound in ((-1.0, 0.0), (1.0, MAX_NORMAL)):
            row = np.zeros(12)
            row[3 * i:3 * i + 3] = sign * n
            a_ub.append(row)
            b_ub.append(bound)
    res = linprog(np.zeros(12), A_ub=np.array(a_ub), b_ub=b_ub, A_eq=a_eq, b_eq=b_eq,
                  bounds=[(None, None)] * 12, method="highs")
    return res.status == 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--samples", type=int, default=20000)
    ap.add_argument("--widen", type=float, default=0.0)
    ap.add_argument("--goals", nargs="*", default=["1.5,0", "1.5,0.2", "1.5,-0.2", "1.8,0",
                                                    "2.1,0"])
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    box = BOX + args.widen
    for goal in args.goals:
        gx, gy = (float(v) for v in goal.split(","))
        valid = resting = 0
        for _ in range(args.samples):
            base_z = rng.uniform(0.0, 0.7)
            com = np.array([gx, gy, base_z])
            feet = []
            for i in range(4):
                lo = com[:2] + NOMINAL[i, :2] - box[:2]
                hi = com[:2] + NOMINAL[i, :2] + box[:2]
                # Half of the samples within 2 cm inside a rim the box reaches (the only
                # ground near the surface inside the gap), the others anywhere in the box.
                rims = [r for r in ((GAP_START, GAP_START + RIM_BAND),
                                    (GAP_START + GAP_WIDTH - RIM_BAND, GAP_START + GAP_WIDTH))
                        if r[0] < hi[0] and r[1] > lo[0]]
                if rims and rng.uniform() < 0.5:
                    r = rims[rng.integers(len(rims))]
                    x = rng.uniform(max(lo[0], r[0]), min(hi[0], r[1]))
                else:
                    x = rng.uniform(lo[0], hi[0])
                y = rng.uniform(lo[1], hi[1])
                z = height(x)
                if abs(z - base_z - NOMINAL[i, 2]) > box[2]:
                    break
                feet.append(np.array([x, y, z]))
            if len(feet) < 4:
                continue
            valid += 1
            resting += can_rest(com, feet)
        print(f"goal ({gx}, {gy}): {valid} kinematically valid samples, {resting} can rest")


if __name__ == "__main__":
    main()
