#!/usr/bin/env bash
# The MPI sweep benchmark (docs/mpi.md): a sweep of 8 small evaluations (bench/mpi/small-sweep.json,
# 4 velocities x 2 seeds, one OpenMP thread each) run with mpirun at np 1 and np 2, wall times and
# the speed-up printed, and the per-evaluation C of both runs checked equal.
# usage: bench/mpi/run-sweep-bench.sh [FRACOPT]   (default build/release-mpi/src/cli/fracopt)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
exe=${1:-$root/build/release-mpi/src/cli/fracopt}
[[ -x $exe ]] || { echo "no $exe: cmake --preset release-mpi && cmake --build --preset release-mpi" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
design=$root/bench/mpi/small-sweep.json
declare -A wall
# Other work on the machine takes cores from the ranks: the load before the runs says how much.
load_before=$(uptime | sed 's/.*load/load/')
for np in 1 2; do
  t0=$(date +%s.%N)
  mpirun -np "$np" --oversubscribe --bind-to none "$exe" sweep "$design" --threads 1 --quiet \
    --out "$work/np$np.h5" >"$work/np$np.log" 2>&1 || { cat "$work/np$np.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  wall[$np]=$(echo "$t1 - $t0" | bc -l)
done
# The sweep.csv of each run, less the wall-time column: identical when the runs agree.
for np in 1 2; do
  "$exe" sweep "$design" --threads 1 --quiet --resume --out "$work/np$np.h5" --report "$work/rep$np" >/dev/null
  cut -d, -f1-7 "$work/rep$np/sweep.csv" >"$work/c$np.csv"
done
same=$(cmp -s "$work/c1.csv" "$work/c2.csv" && echo yes || echo NO)
# Evaluations in flight on average: the sum of the evaluations' own wall times over the run's
# wall time. It shows whether the ranks ran at once even when other work takes the cores.
declare -A busy
for np in 1 2; do
  busy[$np]=$(awk -F, -v w="${wall[$np]}" 'NR > 1 { s += $8 } END { printf "%.2f", s / w }' "$work/rep$np/sweep.csv")
done
printf "cores %s; before: %s; after: %s\n" "$(nproc --all)" "$load_before" "$(uptime | sed 's/.*load/load/')"
printf '%-4s %-10s %-10s %-12s\n' np wall_s speed_up in_flight
printf '%-4s %-10.2f %-10.2f %-12s\n' 1 "${wall[1]}" 1 "${busy[1]}"
printf '%-4s %-10.2f %-10.2f %-12s\n' 2 "${wall[2]}" "$(echo "${wall[1]} / ${wall[2]}" | bc -l)" "${busy[2]}"
echo "per-evaluation results identical at np 1 and np 2: $same"
