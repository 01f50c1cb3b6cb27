#!/bin/bash
# The resting bed at four DEM steps with the dashpot explicit, and at three with it implicit,
# three seeds each (README.md). Resumes: a finished run is kept.
# usage: run.sh FRACOPT RUN_DIR [NAME ...]   (names: n4 n5 n6 n8 implicit-n5 implicit-n2.5
#                                             implicit-n1.5; default all)
set -eu
bin=$1 out=$2 here=$(cd "$(dirname "$0")" && pwd)
shift 2
names=${*:-n4 n5 n6 n8 implicit-n5 implicit-n2.5 implicit-n1.5}
mkdir -p "$out"
for s in 1 2 3; do for n in $names; do
  d=$out/$n-s$s; [ -f "$d/summary.json" ] && continue; mkdir -p "$d"
  /usr/bin/time -f "%e %U %S" -o "$d/time.txt" "$bin" simulate "$here/bed-$n.json" --threads 1 \
    --seed $s --quiet --out "$d/run.h5" --summary "$d/summary.json" > "$d/stdout.txt" 2> "$d/stderr.txt"
done; done
