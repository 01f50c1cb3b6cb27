#!/bin/bash
# One queue worker for the calibration runs (one per core). Waits for PID (if given) to exit,
# then runs the tags of $RUNS/queue.txt one by one, taking each line under a lock so that two
# workers can share the file. A line is TAG or TAG@SEED: it runs $RUNS/TAG.json into
# $RUNS/TAG-sSEED/ (seed 1 by default) and logs start and end to $RUNS/queue.log.
# usage: RUNS=/work/runs/pp5 BIN=/work/bin/fracopt-5d92b8f queue.sh [PID]
RUNS=${RUNS:-/work/runs/pp5}
BIN=${BIN:-fracopt}
cd "$RUNS" || exit 2
[ -n "$1" ] && while kill -0 "$1" 2>/dev/null; do sleep 20; done
while true; do
  tag=$(flock queue.lock sh -c 'head -n1 queue.txt; sed -i 1d queue.txt')
  [ -z "$tag" ] && exit 0
  seed=1; case $tag in *@*) seed=${tag#*@}; tag=${tag%@*};; esac
  dir=$tag-s$seed; mkdir -p "$dir"
  echo "$(date -u +%FT%TZ) start $tag seed $seed" >> queue.log
  /usr/bin/time -f "%e %U %S" -o "$dir/time.txt" "$BIN" simulate "$tag.json" --threads 1 \
    --seed "$seed" --quiet --out "$dir/run.h5" --summary "$dir/summary.json" \
    > "$dir/stdout.txt" 2> "$dir/stderr.txt"
  echo "$(date -u +%FT%TZ) end $tag seed $seed rc $?" >> queue.log
done
