#!/usr/bin/env python3
# Contact statistics of a fracopt checkpoint (format 1, docs/robustness.md): touching pairs,
# wall contacts, clusters of touching grains, speeds. Standard library only.
# Usage: contact_stats.py CHECKPOINT (a copy: the run replaces its checkpoint every 10 minutes).
# The particle columns are numbered in dem::Particles::for_each_column's order as of 05d711c:
# 1-3 position, 4-6 velocity, 16 radius, 43 wall_touch (bit f: touching face f).
import struct, sys, array, math, collections
path = sys.argv[1]
b = open(path, 'rb').read()
_, _, n = struct.unpack_from('<IIQ', b, 16)
o, end, rec = 32, 32 + n, {}
while o < end:
    (ln,) = struct.unpack_from('<H', b, o); o += 2
    name = b[o:o+ln].decode(); o += ln
    t, size, count = struct.unpack_from('<BIQ', b, o); o += 13
    rec[name] = (t, size, count, o); o += size * count
def arr(name):
    t, size, count, off = rec[name]
    code = {(1, 8): 'd', (3, 8): 'Q', (3, 4): 'I', (3, 1): 'B'}[(t, size)]
    a = array.array(code); a.frombytes(b[off:off+size*count]); return a
col = lambda k: arr('dem.particles.column%d' % k)
x, y, z, vx, vy, vz, r = col(1), col(2), col(3), col(4), col(5), col(6), col(16)
wt = col(43)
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
