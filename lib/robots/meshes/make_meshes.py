#!/usr/bin/env python3
"""Writes the built-in body meshes (OBJ) of the four robot presets.

The meshes are simple shapes authored for towr-cli: a chamfered hull with the front marked by
a sensor head, sized to the preset's visual.body_size (metres, base frame, x forward, z up,
origin at the CoM). Run from this folder: python3 make_meshes.py. The OBJ files are committed;
the build embeds them (lib/robots/embed_meshes.cmake).
"""
import math


class Obj:
    def __init__(self, title):
        self.title = title
        self.v = []
        self.faces = []  # (list of vertex indices, normal)

    def add_poly(self, pts):
        """A planar convex polygon (counter-clockwise seen from outside)."""
        base = len(self.v)
        self.v.extend(pts)
        a, b, c = pts[0], pts[1], pts[2]
        u = [b[i] - a[i] for i in range(3)]
        w = [c[i] - a[i] for i in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        ln = math.sqrt(sum(x * x for x in n)) or 1.0
        self.faces.append(([base + i for i in range(len(pts))], [x / ln for x in n]))

    def text(self):
        out = ["# " + self.title, "# authored for towr-cli by lib/robots/meshes/make_meshes.py"]
        out += ["v %.5f %.5f %.5f" % tuple(p) for p in self.v]
        out += ["vn %.5f %.5f %.5f" % tuple(n) for _, n in self.faces]
        for k, (idx, _) in enumerate(self.faces):
            out.append("f " + " ".join("%d//%d" % (i + 1, k + 1) for i in idx))
        return "\n".join(out) + "\n"


def ring_yz(x, hy, hz, c):
    """Octagon in the plane x = const: half sizes hy, hz, corner chamfer c; CCW seen from +x."""
    return [(x, hy, -hz + c), (x, hy, hz - c), (x, hy - c, hz), (x, -hy + c, hz),
            (x, -hy, hz - c), (x, -hy, -hz + c), (x, -hy + c, -hz), (x, hy - c, -hz)]


def hull(obj, x0, x1, hy, hz, c, taper=0.0, dz=0.0):
    """Chamfered box from x0 to x1 (centred in y, z centre dz); the two end faces are inset by
    `taper` (a bevel all round the ends)."""
    xs = [x0, x0 + taper, x1 - taper, x1] if taper > 0 else [x0, x1]
    rings = []
    for k, x in enumerate(xs):
        end = taper > 0 and k in (0, len(xs) - 1)
        s = taper if end else 0.0
        r = ring_yz(x, hy - s, hz - s, max(c - s * 0.5, 0.002))
        rings.append([(p[0], p[1], p[2] + dz) for p in r])
    n = 8
    for a, b in zip(rings[:-1], rings[1:]):
        for i in range(n):
            j = (i + 1) % n
            # outward: ring a at smaller x; order a_i, b_i, b_j, a_j is CCW seen from outside
            obj.add_poly([a[j], b[j], b[i], a[i]])
    obj.add_poly(list(reversed(rings[0])))  # -x end
    obj.add_poly(rings[-1])                 # +x end


def box(obj, lo, hi):
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    obj.add_poly([(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)])
    obj.add_poly([(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)])
    obj.add_poly([(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)])
    obj.add_poly([(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)])
    obj.add_poly([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)])
    obj.add_poly([(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)])


def prism_z(obj, r, z0, z1, sides=12, top_inset=0.0):
    """Vertical prism with a regular polygon section of circumradius r, top bevelled inwards."""
    ring = lambda z, rr: [(rr * math.cos(2 * math.pi * k / sides), rr * math.sin(2 * math.pi * k / sides), z)
                          for k in range(sides)]
    zs = [(z0, r), (z1 - top_inset, r), (z1, r - top_inset)] if top_inset > 0 else [(z0, r), (z1, r)]
    rings = [ring(z, rr) for z, rr in zs]
    for a, b in zip(rings[:-1], rings[1:]):
        for i in range(sides):
            j = (i + 1) % sides
            obj.add_poly([a[i], a[j], b[j], b[i]])
    obj.add_poly(list(reversed(rings[0])))
    obj.add_poly(rings[-1])


def anymal():
    # body_size [0.6, 0.3, 0.15]
    o = Obj("anymal body: 0.6 x 0.3 x 0.15 m hull, sensor heads front (+x) and back")
    hull(o, -0.27, 0.27, 0.15, 0.075, 0.03, taper=0.02)
    hull(o, 0.27, 0.33, 0.09, 0.05, 0.02, taper=0.012, dz=0.0)     # front sensor head
    hull(o, -0.31, -0.27, 0.07, 0.04, 0.015, taper=0.01, dz=0.0)   # rear sensor
    box(o, (-0.12, -0.05, 0.075), (0.12, 0.05, 0.1))                # top handle/battery cover
    return o


def hyq():
    # body_size [0.75, 0.45, 0.15]
    o = Obj("hyq body: 0.75 x 0.45 x 0.15 m hull with a front head (+x)")
    hull(o, -0.375, 0.30, 0.225, 0.075, 0.04, taper=0.025)
    hull(o, 0.30, 0.375, 0.14, 0.06, 0.025, taper=0.015)           # front head
    box(o, (-0.25, -0.12, 0.075), (0.15, 0.12, 0.095))              # top plate
    return o


def biped():
    # body_size [0.3, 0.5, 0.3]: a torso with a pelvis and a head marking the front (+x)
    o = Obj("biped body: 0.3 x 0.5 x 0.3 m torso and pelvis, head with a visor (+x)")
    hull(o, -0.15, 0.15, 0.25, 0.10, 0.04, taper=0.02, dz=0.05)    # chest
    hull(o, -0.12, 0.12, 0.22, 0.05, 0.02, taper=0.015, dz=-0.10)  # pelvis
    box(o, (-0.06, -0.06, 0.15), (0.06, 0.06, 0.27))                # head
    box(o, (0.06, -0.045, 0.19), (0.075, 0.045, 0.24))              # visor (front)
    return o


def monoped():
    # body_size [0.3, 0.3, 0.2]: a round hopper body with a front marker
    o = Obj("monoped body: 0.3 m diameter, 0.2 m tall hopper body, marker at the front (+x)")
    prism_z(o, 0.15, -0.1, 0.1, sides=16, top_inset=0.025)
    box(o, (0.14, -0.04, -0.03), (0.18, 0.04, 0.05))                # front marker
    return o


for name, make in [("anymal", anymal), ("hyq", hyq), ("biped", biped), ("monoped", monoped)]:
    with open(name + ".obj", "w") as f:
        f.write(make().text())
