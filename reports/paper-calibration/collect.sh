#!/bin/sh
# Copies one finished calibration run into reports/paper-calibration/TAG: its design, summary,
# series (CSV from the results file), timeline (timeline.py) and the run's wall/CPU time.
# usage: collect.sh TAG RUN_DIR DESIGN.json     (RUN_DIR holds run.h5, summary.json, time.txt)
set -eu
tag=$1 run=$2 design=$3
here=$(cd "$(dirname "$0")" && pwd)
out=$here/$tag
mkdir -p "$out"
cp "$design" "$out/design.json"
cp "$run/summary.json" "$out/summary.json"
cp "$run/time.txt" "$out/time.txt"   # /usr/bin/time -f "%e %U %S": wall, user, system seconds
/usr/bin/python3 - "$run/run.h5" "$out/series.csv" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    s = f["series"]
    cols = ["time_s", "injected", "settled", "exited", "bank_height_m", "pore_volume_ratio"]
    with open(sys.argv[2], "w") as out:
        out.write(",".join(cols) + "\n")
        for row in zip(*(s[c][()] for c in cols)):
            out.write(",".join(repr(v.item()) for v in row) + "\n")
PY
/usr/bin/python3 "$here/timeline.py" "$run/run.h5" --csv "$out/snapshots.csv" > "$out/timeline.md"
echo "$out"
