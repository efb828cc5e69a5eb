#!/usr/bin/env bash
# An ensemble shared over MPI ranks writes a single process's
# ensemble_layers.csv to the byte (ca::EnsembleTeam: rank 0 merges every run
# in run order). 37 runs, so that the last round is uneven and a rank may get
# none; 2 and 3 ranks, 1 and 2 threads each; exact quantiles and the sketch
# (ensemble.exact_runs = 8). Run by ctest in a -DSILO_MPI=ON build
# (tools/mpi.sh).
# usage: tests/cli/mpi_ensemble.sh SILO MPIEXEC
set -euo pipefail
silo=$1 mpiexec=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Open MPI refuses root without these; --oversubscribe lets 3 ranks share 2 cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
cat > "$tmp/bin.ini" <<'INI'
[silo]
shape = square
side = 0.1
height = 0.3
[material]
grain_diameter = 0.006
density = 1150
friction_angle = 30
wall_friction_angle = 20
INI
status=0
for exact in 5000 8; do
  args=(ensemble --config "$tmp/bin.ini" --set ensemble.runs=37 --set ensemble.exact_runs=$exact --seed 5 -q)
  "$silo" "${args[@]}" --threads 1 --out "$tmp/serial"
  for np in 2 3; do
    for threads in 1 2; do
      "$mpiexec" -np $np "$silo" "${args[@]}" --threads $threads --out "$tmp/mpi"
      if cmp -s "$tmp/serial/ensemble_layers.csv" "$tmp/mpi/ensemble_layers.csv"; then
        echo "same bytes: exact_runs $exact, $np ranks x $threads threads"
      else
        echo "DIFFER: exact_runs $exact, $np ranks x $threads threads"; status=1
      fi
      ranks=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['mpi_ranks'])" \
        "$tmp/mpi/ensemble_summary.json")
      [ "$ranks" = $np ] || { echo "summary says mpi_ranks $ranks, not $np"; status=1; }
      rm -rf "$tmp/mpi"
    done
  done
done
# Any other command refuses to run on several ranks (exit 2, one message).
set +e
msg=$("$mpiexec" -np 2 "$silo" ca --config "$tmp/bin.ini" --out "$tmp/ca" 2>&1)
rc=$?
set -e
if [ $rc -ne 2 ] || [ "$(grep -c 'only silo ensemble' <<< "$msg")" != 1 ] || [ -e "$tmp/ca/ca_layers.csv" ]; then
  echo "silo ca on 2 ranks: exit $rc, output: $msg"; status=1
fi
exit $status
