#!/usr/bin/python3
"""The paper's timeline markers from a finished `fracopt simulate` results file.

usage: timeline.py RUN.h5 [--csv OUT.csv]

Reads /series (every series interval) and /snapshots (particles) and prints, as Markdown:
- the series markers: the first time a bank exists (C > 0), the bank's height at the end of each
  pulse and each gap, the settled and exited fractions;
- per snapshot: grains in the slot, the slow deposit on the floor (grains slower than 1 mm/s whose
  bottom is within one diameter of the floor, or resting on such a grain: a column scan, not the
  engine's settle rule), its pillars (runs of 3 mm columns whose deposit is higher than two grain
  diameters, separated by at least one column lower than one diameter), its highest and median
  pillar top, the floor layer (grains whose bottom is within two diameters of the floor, whatever
  their speed) with its median speed, and the clusters (the snapshot's labels).
- the paper's three §3.1 markers, each met or not by a rule fixed (2026-12-24 00:30 UTC) before
  any run that formed a bank under these rules had ended: (1) the bank's onset, the first series
  time from which the bank height stays above zero for 0.2 s, within 0.9–1.5 s; (2) the rise,
  the first time the bank height reaches 90 % of its largest value, within 2.0–3.0 s, with at
  least two pillars in a snapshot between the onset and 3.0 s; (3) the balance, over the run's
  last second the bank height's range at most 10 % of its mean, the mean above zero, and the run
  at least 4.5 s long.
The deposit is told from the snapshot's own positions and speeds, so it separates "the pulse moved
the bank's grains away" (erosion: the deposit shrinks) from "the grains are still there but creep
faster than the settle rule's 0.2 mm in 0.2 s" (the deposit stays, the settled count falls).

Needs h5py and numpy (Debian: python3-h5py). Nothing here is tuned: thresholds are stated above.
"""
import argparse
import json
import sys

import h5py
import numpy as np

SLOW_M_S = 1e-3
COLUMN_M = 3e-3


def deposit_columns(pos, vel, rad, length_m, d):
    """Column tops (m above the floor) of the slow grains linked to the floor column by column."""
    ncol = int(round(length_m / COLUMN_M))
    tops = np.zeros(ncol)
    speed = np.linalg.norm(vel, axis=1)
    slow = speed < SLOW_M_S
    x, y, r = pos[slow, 0], pos[slow, 1], rad[slow]
    col = np.clip((x / COLUMN_M).astype(int), 0, ncol - 1)
    order = np.lexsort((y, col))
    count = np.zeros(ncol, dtype=int)
    for i in order:
        c = col[i]
        bottom = y[i] - r[i]
        # a grain joins its column's deposit when it rests within a diameter of the top so far
        if bottom <= tops[c] + d:
            tops[c] = max(tops[c], y[i] + r[i])
            count[c] += 1
    return tops, count


def pillars(tops, d):
    runs, inside, start = [], False, 0
    for j, h in enumerate(tops):
        if h > 2 * d and not inside:
            inside, start = True, j
        elif h <= d and inside:
            inside = False
            runs.append((start, j - 1))
    if inside:
        runs.append((start, len(tops) - 1))
    return runs


def markers(ts, H, rows):
    """The three markers of the docstring, as a Markdown table; returns how many are met."""
    dt = ts[1] - ts[0] if len(ts) > 1 else 0.05
    hold = int(round(0.2 / dt))
    onset = None
    for i in range(len(ts)):
        if H[i] > 0 and (H[i:i + hold + 1] > 0).all() and i + hold < len(ts):
            onset = ts[i]
            break
    top = H.max() if len(H) else 0.0
    t90 = ts[np.argmax(H >= 0.9 * top)] if top > 0 else None
    pillared = onset is not None and any(
        r["pillars"] >= 2 and onset <= r["t"] <= 3.0 for r in rows)
    last = ts >= ts[-1] - 1.0
    mean_last = H[last].mean() if last.any() else 0.0
    spread = (H[last].max() - H[last].min()) / mean_last if mean_last > 0 else None
    met = [onset is not None and 0.9 <= onset <= 1.5,
           t90 is not None and 2.0 <= t90 <= 3.0 and pillared,
           ts[-1] >= 4.5 and spread is not None and spread <= 0.10]
    fmt = lambda v, unit: "none" if v is None else f"{v:.2f}{unit}"
    print("\n| marker | paper | here | met |")
    print("|---|---|---|---|")
    print(f"| onset: bank height > 0 for 0.2 s | about 1.2 s (0.9–1.5) | {fmt(onset, ' s')} | "
          f"{'yes' if met[0] else 'no'} |")
    print(f"| rise: 90 % of the largest bank height, with pillars | until about 2.5 s (2.0–3.0) | "
          f"{fmt(t90, ' s')}{', pillars' if pillared else ', no pillars'} | {'yes' if met[1] else 'no'} |")
    print(f"| balance: range / mean of the height over the last 1 s | within 5 s (at most 0.10) | "
          f"{fmt(spread, '')} over {ts[-1] - 1.0:.2f}–{ts[-1]:.2f} s | {'yes' if met[2] else 'no'} |")
    print(f"\nmarkers met: {sum(met)} of 3")
    return sum(met)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--csv")
    a = ap.parse_args()
    with h5py.File(a.run, "r") as f:
        design = json.loads(f["design"].attrs["json"])
        length_m = design["slot"]["length_mm"] / 1000
        d = design["proppant"]["diameter_mm"] / 1000
        sched = design["injection"]["schedule"]
        s = {k: f["series"][k][()] for k in f["series"]}
        snaps = sorted(f["snapshots"], key=int)
        rows = []
        for k in snaps:
            g = f["snapshots"][k]
            t = float(g.attrs["time_s"])
            p = g["particles"]
            pos, vel, rad = p["position"][()], p["velocity"][()], p["radius"][()]
            cl = p["cluster"][()]
            tops, count = deposit_columns(pos, vel, rad, length_m, d)
            pl = pillars(tops, d)
            heights = [tops[a:b + 1].max() for a, b in pl]
            labels, sizes = np.unique(cl[cl >= 0], return_counts=True)
            low = (pos[:, 1] - rad) < 2 * d
            low_speed = np.linalg.norm(vel[low], axis=1)
            rows.append(dict(
                t=t, n=len(rad), slow=int((np.linalg.norm(vel, axis=1) < SLOW_M_S).sum()),
                deposit=int(count.sum()), pillars=len(pl),
                top_mm=1000 * max(heights) if heights else 0.0,
                median_mm=1000 * float(np.median(heights)) if heights else 0.0,
                span=(1000 * pl[0][0] * COLUMN_M, 1000 * (pl[-1][1] + 1) * COLUMN_M) if pl else None,
                clusters=len(labels), largest=int(sizes.max()) if len(sizes) else 0,
                floor=int(low.sum()), floor_speed=float(np.median(low_speed)) if low.any() else 0.0))

    ts, C, H = s["time_s"], s["pore_volume_ratio"], s["bank_height_m"]
    inj, sett, ex = s["injected"], s["settled"], s["exited"]
    first = ts[np.argmax(C > 0)] if (C > 0).any() else None
    print(f"# {design['name']}\n")
    print(f"first bank (C > 0 in the series): {first if first is not None else 'none'} s")
    if "pulse_s" in sched:
        period = sched["pulse_s"] + sched["gap_s"]
        print(f"pulsed: {sched['pulse_s']} s on, {sched['gap_s']} s off\n")
        print("| period | end of pulse: bank mm, C, settled | end of gap: bank mm, C, settled |")
        print("|---|---|---|")
        n = int(round(sched["duration_s"] / period + 0.49))
        for i in range(n):
            cells = []
            for te in (i * period + sched["pulse_s"], (i + 1) * period):
                j = int(np.argmin(abs(ts - te)))
                reached = te <= ts[-1] + 0.5 * (ts[1] - ts[0])  # an interrupted run ends early
                cells.append(f"{1000 * H[j]:.1f}, {C[j]:.3f}, {sett[j]}" if reached else "not reached")
            print(f"| {i + 1} | {cells[0]} | {cells[1]} |")
    markers(ts, H, rows)
    j = len(ts) - 1
    print(f"\nat {ts[j]:.2f} s: injected {inj[j]}, settled {sett[j]} ({sett[j] / max(inj[j], 1):.3f}), "
          f"exited {ex[j]} ({ex[j] / max(inj[j], 1):.3f}), bank {1000 * H[j]:.1f} mm, C {C[j]:.3f}\n")
    print("| t (s) | grains in slot | slower than 1 mm/s | floor deposit | pillars | highest / median top (mm) "
          "| deposit span (mm) | floor layer: grains, median speed (mm/s) | clusters | largest |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        span = f"{r['span'][0]:.0f}–{r['span'][1]:.0f}" if r["span"] else "—"
        print(f"| {r['t']:.2f} | {r['n']} | {r['slow']} | {r['deposit']} | {r['pillars']} | "
              f"{r['top_mm']:.1f} / {r['median_mm']:.1f} | {span} | {r['floor']}, {1000 * r['floor_speed']:.1f} | "
              f"{r['clusters']} | {r['largest']} |")
    if a.csv:
        with open(a.csv, "w") as out:
            out.write("time_s,grains,slow,deposit,pillars,top_mm,median_mm,floor_grains,floor_median_speed_m_s,"
                      "clusters,largest\n")
            for r in rows:
                out.write(f"{r['t']},{r['n']},{r['slow']},{r['deposit']},{r['pillars']},"
                          f"{r['top_mm']:.2f},{r['median_mm']:.2f},{r['floor']},{r['floor_speed']:.6f},"
                          f"{r['clusters']},{r['largest']}\n")


if __name__ == "__main__":
    sys.exit(main())
