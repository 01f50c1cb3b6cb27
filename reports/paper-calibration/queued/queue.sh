#!/bin/bash
# One worker: waits for PID (if given) to exit, then runs the tags of queue.txt one by one,
# taking each line under a lock (two workers share the file). A tag is TAG.json -> TAG-s1/.
cd /work/runs/pp5
[ -n "$1" ] && while kill -0 "$1" 2>/dev/null; do sleep 20; done
bin=/work/bin/fracopt-5d92b8f
while true; do
  tag=$(flock queue.lock sh -c 'head -n1 queue.txt; sed -i 1d queue.txt')
  [ -z "$tag" ] && exit 0
  seed=1; case $tag in *@*) seed=${tag#*@}; tag=${tag%@*};; esac
  dir=$tag-s$seed; mkdir -p $dir
  echo "$(date -u +%FT%TZ) start $tag seed $seed" >> queue.log
  /usr/bin/time -f "%e %U %S" -o $dir/time.txt $bin simulate $tag.json --threads 1 --seed $seed --quiet \
    --out $dir/run.h5 --summary $dir/summary.json > $dir/stdout.txt 2> $dir/stderr.txt
  echo "$(date -u +%FT%TZ) end $tag seed $seed rc $?" >> queue.log
done
