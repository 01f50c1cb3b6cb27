#!/usr/bin/env python3
"""One CSV row per run of run.sh: the summary's counts and C, the speeds at the last snapshot,
and how the contact dashpots were taken (the summary's fidelity; explicit before the knob).
usage: summarize.py RUN_DIR > results.csv   (Debian's python3 with python3-h5py)"""
import glob, json, math, os, sys
import h5py

print('steps_per_adhesive_contact,seed,dem_dt_s,settled,exited,in_flight,pore_volume_ratio,'
      'equilibrium_height_m,median_speed_m_s,p90_speed_m_s,wall_s,contact_damping')


def name_parts(d):
    # n5-s1 or implicit-n2.5-s1
    *lead, n, seed = os.path.basename(d).split('-')
    return (lead[0] if lead else 'explicit'), float(n[1:]), int(seed[1:])


runs = sorted(glob.glob(os.path.join(sys.argv[1], '*n*-s*')),
              key=name_parts)
for d in runs:
    _, n, seed = name_parts(d)
    s = json.load(open(os.path.join(d, 'summary.json')))
    with h5py.File(os.path.join(d, 'run.h5'), 'r') as f:
        last = f['snapshots'][max(f['snapshots'].keys(), key=int)]['particles']
        sp = sorted(math.sqrt(a * a + b * b + c * c) for a, b, c in last['velocity'][()])
    p = s['particles']
    print(','.join(str(v) for v in (
        '%g' % n, seed, s['fidelity']['dem_dt_used_s'], p['settled'], p['exited'], p['in_flight'],
        s['pore_volume_ratio'], s['bank']['equilibrium_height_m'], sp[len(sp) // 2],
        sp[9 * len(sp) // 10], s['wall_time_s'],
        s['fidelity'].get('contact_damping', 'explicit'))))
