#!/usr/bin/env bash
# tools/kill_trials.sh [TRIALS] [COMMAND...]: kill -9 at random moments of
# `silo ensemble`, `deposit`, `dem` and `compare` (default all, TRIALS = 10
# each) and check what is left in --out: only whole files (every CSV's rows as
# wide as its header and ending in a newline, every JSON parsing, every VTK
# frame closed, no temporary file), and for the DEM that a --resume from the
# newest checkpoint writes the same bytes as a run never killed.
# Half the trials kill into an empty --out, half into one that holds a whole
# earlier run (a file then is the old one or the new one, never a mix).
# Prints one line per command and exits 1 if any trial left a partial file.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
silo=${SILO:-$root/build/release/bin/silo}
trials=${1:-10}
shift || true
commands=("$@")
((${#commands[@]})) || commands=(ensemble deposit dem compare)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
RANDOM=${SILO_KILL_SEED:-20}

# Small silos: a whole run takes seconds, so a trial's kill lands anywhere in it.
cat >"$work/dem.ini" <<'EOF'
[silo]
shape = square
side = 0.036
height = 0.04
[material]
grain_diameter = 0.006
density = 1150
friction_angle = 26.565
wall_friction_angle = 26.565
[dem]
grains = 45
damping = 20
dt = 1e-5
settle_time = 0.05
max_time = 0.8
average_time = 0.005
output_every = 200
checkpoint_every = 4000
vtk_every = 4000
EOF
cat >"$work/compare.ini" <<'EOF'
[silo]
shape = circle
diameter = 0.11
segments = 32
height = 0.18
[material]
grain_diameter = 0.006
density = 1150
friction_angle = 26.565
wall_friction_angle = 20
[compare]
dem_grains = 300
deposit_grains = 3000
ensemble_runs = 4
EOF
declare -A args=(
  [ensemble]="--config $root/configs/glass_beads_hexagon.ini --set ensemble.runs=64 --threads 2"
  [deposit]="--config $root/configs/glass_beads_hexagon.ini --set deposit.grains=20000"
  [dem]="--config $work/dem.ini --threads 2"
  [compare]="--config $work/compare.ini --threads 2 --allow-unsettled"
)

# Every file in $1 whole; prints what is not and returns 1.
check_whole() {
  /usr/bin/python3 - "$1" <<'EOF'
import json, os, sys
bad = []
files = sorted(os.path.join(d, f) for d, _, fs in os.walk(sys.argv[1]) for f in fs)
for path in files:
    name = os.path.relpath(path, sys.argv[1])
    data = open(path, 'rb').read()
    if '.tmp.' in name:
        bad.append(f'{name}: a temporary file')
    elif name.endswith('.csv'):
        rows = [r for r in data.decode().split('\n')[:-1] if not r.startswith('#')]
        if not data.endswith(b'\n') or not rows or any(r.count(',') != rows[0].count(',') for r in rows):
            bad.append(f'{name}: a partial CSV')
    elif name.endswith('.json'):
        try: json.loads(data)
        except ValueError: bad.append(f'{name}: a partial JSON')
    elif name.endswith('.vtp') or name.endswith('.pvd'):
        if not data.rstrip().endswith(b'</VTKFile>'): bad.append(f'{name}: a partial VTK file')
for b in bad: print('  ' + b)
sys.exit(1 if bad else 0)
EOF
}

status=0
for cmd in "${commands[@]}"; do
  [[ -n ${args[$cmd]:-} ]] || { echo "tools/kill_trials.sh: unknown command '$cmd'" >&2; exit 2; }
  # shellcheck disable=SC2086
  read -r -a a <<<"${args[$cmd]}"
  ref="$work/$cmd.ref"
  start=$(date +%s.%N)
  "$silo" "$cmd" "${a[@]}" --out "$ref" --quiet
  full=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  killed=0 finished=0 partial=0 resumed=0 same=0 early=0
  for ((t = 0; t < trials; t++)); do
    out="$work/$cmd.$t"
    ((t % 2)) && cp -r "$ref" "$out"  # an earlier whole run in --out
    delay=$(awk -v f="$full" -v r="$RANDOM" 'BEGIN { printf "%.3f", f * r / 32767 }')
    "$silo" "$cmd" "${a[@]}" --out "$out" --quiet >/dev/null 2>&1 &
    pid=$!
    sleep "$delay"
    if kill -9 "$pid" 2>/dev/null; then killed=$((killed + 1)); else finished=$((finished + 1)); fi
    wait "$pid" 2>/dev/null || true
    mkdir -p "$out"
    if ! check_whole "$out"; then
      partial=$((partial + 1))
      echo "  ($cmd trial $t, killed at $delay s of $full s)"
    fi
    if [[ $cmd == dem ]]; then
      if ls "$out"/dem_checkpoint_*.bin >/dev/null 2>&1; then
        "$silo" dem "${a[@]}" --out "$out" --quiet --resume
        resumed=$((resumed + 1))
        if cmp -s "$out/dem_layers.csv" "$ref/dem_layers.csv" && cmp -s "$out/dem_energy.csv" "$ref/dem_energy.csv" &&
          cmp -s "$out/dem_grains.pvd" "$ref/dem_grains.pvd"; then
          same=$((same + 1))
        else
          echo "  (dem trial $t: the resumed run's files differ from the straight run's)"
        fi
      else
        early=$((early + 1))
      fi
    fi
    rm -rf "$out"
  done
  line="kill $cmd: $trials trials over a $full-s run, $killed killed, $finished finished first, $partial left a partial file"
  [[ $cmd == dem ]] && line+=", $resumed resumed ($same to the same bytes), $early killed before the first checkpoint"
  echo "$line"
  ((partial == 0)) || status=1
  [[ $cmd == dem ]] && ((same != resumed)) && status=1
done
exit $status
