#!/usr/bin/env python3
# Contact statistics of a fracopt checkpoint (format 1, docs/robustness.md): touching pairs,
# wall contacts, clusters of touching grains, speeds. Standard library only.
# Usage: contact_stats.py CHECKPOINT [DEM_STEP_S] (a copy: the run replaces its checkpoint every 10 minutes).
# The reader and the column names: reports/lib/fracopt_checkpoint.py.
import collections
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'lib'))
import fracopt_checkpoint  # noqa: E402

ck = fracopt_checkpoint.Checkpoint(sys.argv[1])
arr = ck.array
x, y, z, vx, vy, vz, r, wt = (ck.column(c) for c in (
    'x', 'y', 'z', 'vx', 'vy', 'vz', 'radius', 'wall_touch'))
N = len(x)
ni, nj, live = arr('dem.nb_i'), arr('dem.nb_j'), arr('dem.nb_live')
parent = list(range(N))
def find(a):
    while parent[a] != a:
        parent[a] = parent[parent[a]]; a = parent[a]
    return a
touch = 0
deg = [0] * N
for k in range(len(ni)):
    i, j = ni[k], nj[k]
    d = math.sqrt((x[i]-x[j])**2 + (y[i]-y[j])**2 + (z[i]-z[j])**2)
    if d < r[i] + r[j]:
        touch += 1; deg[i] += 1; deg[j] += 1
        a, c = find(i), find(j)
        if a != c: parent[a] = c
size = collections.Counter(find(i) for i in range(N))
sz = [size[find(i)] for i in range(N)]
walls = [bin(w).count('1') for w in wt]
speed = [math.sqrt(vx[i]**2 + vy[i]**2 + vz[i]**2) for i in range(N)]
print('time', arr('time_s')[0], 'grains', N, 'list entries', len(ni), 'touching pairs', touch)
print('pair contacts per grain %.3f, wall contacts per grain %.3f' % (touch / N, sum(walls) / N))
print('grains touching a wall %.3f' % (sum(1 for w in walls if w) / N))
for lo in (1, 2, 10, 100, 1000):
    print('share of grains in clusters of >= %d: %.3f' % (lo, sum(1 for s in sz if s >= lo) / N))
print('clusters of >= 2:', sum(1 for c, s in size.items() if s >= 2), 'largest', max(size.values()))
nb = [c for c, s in size.items() if s >= 2]
touching_wall = set(find(i) for i in range(N) if walls[i] and sz[i] >= 2)
print('clusters (>=2) touching a wall: %.3f' % (len(touching_wall) / max(1, len(nb))))
print('grains in clusters that touch a wall: %.3f' % (sum(1 for i in range(N) if sz[i] >= 2 and find(i) in touching_wall) / N))
print('free grains (no contact, no wall): %.3f' % (sum(1 for i in range(N) if deg[i] == 0 and walls[i] == 0) / N))
sp = sorted(speed); print('speed median %.4f m/s, 10%% %.4f, 90%% %.4f' % (sp[N//2], sp[N//10], sp[9*N//10]))
print('grains slower than 1 mm/s: %.3f' % (sum(1 for s in speed if s < 1e-3) / N))

# Issue 15 lever 4c's ceiling: every cluster of touching grains moved as one rigid body with its
# own step. Clusters are connected components of touching pairs, so a body's only contacts are
# its members' wall contacts (c of them, each as stiff as a lone grain's): its contact period
# grows as sqrt(n / c) over a lone grain's, and a body touching nothing is bounded by the fluid
# step. Each body costs its n members per step of its own. Optimistic on purpose (no cost for
# the body's internal contacts, its rotation's shorter period, forming or releasing bodies):
# a target above this ceiling is out of the lever's reach.
dt0 = float(sys.argv[2]) if len(sys.argv) > 2 else None
if dt0:
    fluid_cap = 1e-4 / dt0
    wall_contacts = collections.Counter()
    for i in range(N):
        wall_contacts[find(i)] += walls[i]
    def ceiling(cap):
        cost = sum(n / min(cap, fluid_cap, math.sqrt(n / wall_contacts[b]) if wall_contacts[b]
                           else math.inf) for b, n in size.items())
        return N / cost
    print('rigid-body ceiling at DEM step %.3g s (fluid step 1e-4 s): %.2fx fewer member-steps'
          % (dt0, ceiling(fluid_cap)))
    for cap in (10.0, 3.0):
        print('  with every step gain capped at %gx: %.2fx' % (cap, ceiling(cap)))
