#!/usr/bin/env bash
# The MPI ensemble's speed on this machine: one config's ensemble on
# 1 rank x 1 thread, 1 rank x 2 threads (OpenMP) and 2 ranks x 1 thread
# (mpirun), each checked to write the same ensemble_layers.csv, with the
# wall time and the speed-up against 1 x 1. Needs build/mpi (tools/mpi.sh).
# usage: tools/mpi_speedup.sh CONFIG RUNS [silo args...]
#   e.g. tools/mpi_speedup.sh configs/compare_square.ini 64
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 CONFIG RUNS [ARGS...]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
cfg=$1 runs=$2
shift 2
silo=$root/build/mpi/bin/silo
[ -x "$silo" ] || { echo "$0: no $silo (run tools/mpi.sh first)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {  # name, launcher..., then the threads
  local name=$1 threads=$2
  shift 2
  local t0=$(date +%s%N)
  "$@" "$silo" ensemble --config "$cfg" --set ensemble.runs="$runs" --threads "$threads" -q --out "$tmp/$name" "${extra[@]}"
  local t1=$(date +%s%N)
  echo "$name $(((t1 - t0) / 1000000))"
}
extra=("$@")
{
  run 1x1 1
  run 1x2 2
  run 2x1 1 mpirun -np 2
} > "$tmp/times"
for n in 1x2 2x1; do
  cmp -s "$tmp/1x1/ensemble_layers.csv" "$tmp/$n/ensemble_layers.csv" || { echo "$0: $n wrote other bytes" >&2; exit 1; }
done
/usr/bin/python3 - "$tmp/times" "$runs" <<'PY'
import sys
t = dict(l.split() for l in open(sys.argv[1]))
t = {k: float(v) / 1000 for k, v in t.items()}  # ms -> s
base = t["1x1"]
print(f"{sys.argv[2]} runs; ensemble_layers.csv identical in all three")
for k, label in (("1x1", "1 rank x 1 thread"), ("1x2", "1 rank x 2 threads"), ("2x1", "2 ranks x 1 thread")):
    print(f"  {label:20} {t[k]:8.2f} s   speed-up {base / t[k]:.2f}x")
PY
