#!/bin/bash
# The resting bed at four DEM steps, three seeds each (README.md). Resumes: a finished run is kept.
# usage: run.sh FRACOPT RUN_DIR
set -eu
bin=$1 out=$2 here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
for s in 1 2 3; do for n in 4 5 6 8; do
  d=$out/n$n-s$s; [ -f "$d/summary.json" ] && continue; mkdir -p "$d"
  /usr/bin/time -f "%e %U %S" -o "$d/time.txt" "$bin" simulate "$here/bed-n$n.json" --threads 1 \
    --seed $s --quiet --out "$d/run.h5" --summary "$d/summary.json" > "$d/stdout.txt" 2> "$d/stderr.txt"
done; done
