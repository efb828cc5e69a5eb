#!/usr/bin/env bash
# The rain-filling cross-check of issue 17 ("the reference must itself be
# checked"): `silo dem --config configs/compare_square.ini` (or CONFIG, e.g.
# tools/liggghts/compare_square_fast.ini, its fast rain) against
# LIGGGHTS-PUBLIC 3.8.0 (Debian's `liggghts`) on the same scenario, deck
# tools/liggghts/in.silo_rain. Square silo, side 0.1 m, walls 0.45 m,
# d = 6 mm, rho = 1150, mu = 0.5 grain-grain, mu_w = 0.364 grain-wall,
# Hooke with tangential history (shared/peers/liggghts/README.md), dt = 1e-5 s,
# grains rained in over the whole section at one rate, then settled.
# Every scenario value comes from the config (tools/liggghts/rain_report.py
# params turns it into the deck's -var arguments, with silo's insertion period
# and slab).
#
# Two realisations per code (other seeds), one after the other, then the
# report: p_h and p_w per 2 d band from the floor for both codes, the wall
# share of the weight and the bulk packing, with the half-range of the
# realisations (rain_report.py report, from the written files only).
#
# Long: run it under `nice -n 10` on a shared machine.
# usage: tools/liggghts_rain.sh [GRAINS=config's] [OUT=out/liggghts_rain]
#   env: SILO=path/to/silo  CONFIG=configs/compare_square.ini
#        SEEDS="1 2"               silo --seed of each realisation
#        LSEEDS="15485863 49979687" LIGGGHTS insertion seeds (primes > 10000)
#        NP="1 2"                  LIGGGHTS MPI ranks of each realisation
#        FIRST=1                   number of the first realisation (runs go to
#                                  OUT/silo_<n>, OUT/liggghts_<n>; the report takes every
#                                  realisation in OUT, so FIRST=3 SEEDS="3 4" adds two)
#        THREADS=2                 silo threads
#        ONLY=silo|liggghts        run one code only
#        REPORT_ONLY=1             no runs, only the report from what OUT holds
#        RUNS="1 2"                report only these realisations (default: all in OUT)
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
GRAINS=${1:-}
OUT=${2:-out/liggghts_rain}
SILO=${SILO:-$ROOT/build/release/bin/silo}
CONFIG=${CONFIG:-$ROOT/configs/compare_square.ini}
DECK=$ROOT/tools/liggghts/in.silo_rain
REPORT=$ROOT/tools/liggghts/rain_report.py
read -r -a SEEDS <<< "${SEEDS:-1 2}"
read -r -a LSEEDS <<< "${LSEEDS:-15485863 49979687}"
read -r -a NP <<< "${NP:-1 2}"
FIRST=${FIRST:-1}
THREADS=${THREADS:-2}
ONLY=${ONLY:-}

mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

run_silo() {  # realisation index, seed
  [ -x "$SILO" ] || { echo "no silo binary at $SILO (set SILO=...)" >&2; exit 2; }
  local grains=()
  [ -n "$GRAINS" ] && grains=(--set "dem.grains=$GRAINS")
  echo "silo $1 (seed $2, $THREADS threads) ..." >&2
  # a bed that does not settle by dem.max_time still writes its files, marked invalid
  OMP_WAIT_POLICY=passive "$SILO" dem --quiet --allow-unsettled --config "$CONFIG" --out "$OUT/silo_$1" \
    --threads "$THREADS" --seed "$2" "${grains[@]}"
}

run_liggghts() {  # realisation index, seed, ranks
  if ! command -v liggghts >/dev/null; then
    echo "installing Debian's liggghts ..." >&2
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liggghts openmpi-bin >/dev/null
  fi
  local dir=$OUT/liggghts_$1 mpi=()
  mkdir -p "$dir"
  rm -f "$dir"/dump.rain_"$1".*
  [ "$3" -gt 1 ] && mpi=(mpirun --allow-run-as-root --oversubscribe -np "$3")
  echo "LIGGGHTS $1 (seed $2, $3 rank(s)) ..." >&2
  # shellcheck disable=SC2046  # the -var list is split on purpose
  (cd "$dir" && "${mpi[@]}" liggghts -in "$DECK" $(python3 "$REPORT" params "$CONFIG" $GRAINS) \
    -var SEED "$2" -var TAG "$1" -log log.rain >/dev/null)
}

if [ -z "${REPORT_ONLY:-}" ]; then
  python3 "$REPORT" scenario "$CONFIG" $GRAINS > "$OUT/scenario.json"
  for i in "${!SEEDS[@]}"; do
    n=$((FIRST + i))
    if [ "$ONLY" != liggghts ]; then run_silo "$n" "${SEEDS[$i]}"; fi
    if [ "$ONLY" != silo ]; then run_liggghts "$n" "${LSEEDS[$i]}" "${NP[$i]:-1}"; fi
  done
fi
# shellcheck disable=SC2086  # RUNS is a list
python3 "$REPORT" report "$OUT" ${RUNS:-}
