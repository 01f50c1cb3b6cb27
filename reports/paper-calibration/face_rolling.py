#!/usr/bin/env python3
"""Do the grains touching a wall roll or slide? Reads a copy of a run's checkpoint.

For every wall (floor, the two fracture faces) and the grains touching it (wall_touch bit):
how many, their median speed, and the slip of the contact point, |v + w x r_c| with r_c the
vector from the centre to the contact, against the centre's speed |v|. A grain rolling without
slip has slip/speed 0; one sliding without turning has 1. "Rolling" below: slip under a tenth
of the speed, among grains faster than 1 mm/s. "Spanning": in a cluster of touching grains
(centre distance below the radii's sum, from the neighbour list) that touches both faces, which
cannot roll on both at once.
Usage: face_rolling.py CHECKPOINT_COPY
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'lib'))
import fracopt_checkpoint  # noqa: E402

ck = fracopt_checkpoint.Checkpoint(sys.argv[1])
x, vx, vy, vz, wx, wy, wz, r, touch = (ck.column(c) for c in (
    'x', 'vx', 'vy', 'vz', 'wx', 'wy', 'wz', 'radius', 'wall_touch'))
y, z = ck.column('y'), ck.column('z')
ni, nj = ck.array('dem.nb_i'), ck.array('dem.nb_j')
parent = list(range(len(x)))


def find(a):
    while parent[a] != a:
        parent[a] = parent[parent[a]]
        a = parent[a]
    return a


for i, j in zip(ni, nj):
    if (x[i] - x[j]) ** 2 + (y[i] - y[j]) ** 2 + (z[i] - z[j]) ** 2 < (r[i] + r[j]) ** 2:
        a, b = find(i), find(j)
        if a != b:
            parent[a] = b
faces_of = {}
for i in range(len(x)):
    faces_of[find(i)] = faces_of.get(find(i), 0) | (touch[i] & 0b110000)
spanning = [faces_of[find(i)] == 0b110000 for i in range(len(x))]
# The contact point relative to the centre: floor below (y-min), faces at z-min and z-max.
walls = (('floor', 2, (0, -1, 0)), ('z-min face', 4, (0, 0, -1)), ('z-max face', 5, (0, 0, 1)))
print('| t (s) | wall | grains touching | median speed (m/s) | moving > 1 mm/s | '
      'median slip/speed | rolling (slip < 0.1 speed) | spanning |')
print('|---|---|---|---|---|---|---|---|')
for name, bit, (nx, ny, nz) in walls:
    speeds, ratios, span = [], [], 0
    for i in range(len(x)):
        if not (touch[i] >> bit) & 1:
            continue
        rx, ry, rz = nx * r[i], ny * r[i], nz * r[i]
        cx = vx[i] + wy[i] * rz - wz[i] * ry
        cy = vy[i] + wz[i] * rx - wx[i] * rz
        cz = vz[i] + wx[i] * ry - wy[i] * rx
        v = math.sqrt(vx[i] ** 2 + vy[i] ** 2 + vz[i] ** 2)
        speeds.append(v)
        span += spanning[i]
        if v > 1e-3:
            ratios.append(math.sqrt(cx * cx + cy * cy + cz * cz) / v)
    speeds.sort()
    ratios.sort()
    med = lambda a: a[len(a) // 2] if a else float('nan')
    rolling = sum(1 for q in ratios if q < 0.1) / len(ratios) if ratios else float('nan')
    print('| %.2f | %s | %d | %.4f | %d | %.3f | %.2f | %.2f |' % (
        ck.time(), name, len(speeds), med(speeds), len(ratios), med(ratios), rolling,
        span / len(speeds) if speeds else float('nan')))
