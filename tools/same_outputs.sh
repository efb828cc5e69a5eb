#!/usr/bin/env bash
# Runs two builds of `silo` on every shipped config, command by command, and
# reports whether they wrote the same bytes: every CSV and VTK file to the
# byte, every JSON file after what changes from run to run is dropped (its
# timings, keys ending in _s or per_s, and peak_rss_MiB). For a refactor that must not change
# a result. Exit 1 if any output differs or a command's exit status does.
# usage: tools/same_outputs.sh BEFORE_SILO AFTER_SILO [COMMAND...] [-- SILO_ARGS...]
#   COMMANDs default to: janssen ca ensemble deposit
#   e.g. tools/same_outputs.sh /tmp/old/bin/silo build/release/bin/silo ca ensemble -- --threads 2
# SILO_CONFIGS="a b" limits the run to configs/a.ini and configs/b.ini.
set -uo pipefail
[ $# -ge 2 ] || { echo "usage: $0 BEFORE AFTER [COMMAND...] [-- ARGS...]" >&2; exit 2; }
before=$1 after=$2
shift 2
commands=() extra=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do commands+=("$1"); shift; done
[ "${1:-}" = -- ] && { shift; extra=("$@"); }
((${#commands[@]})) || commands=(janssen ca ensemble deposit)
for b in "$before" "$after"; do [ -x "$b" ] || { echo "$0: not an executable: $b" >&2; exit 2; }; done
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
configs=("$root"/configs/*.ini)
if [ -n "${SILO_CONFIGS:-}" ]; then
  configs=()
  for n in $SILO_CONFIGS; do configs+=("$root/configs/$n.ini"); done
fi
for cfg in "${configs[@]}"; do
  name=$(basename "$cfg" .ini)
  for cmd in "${commands[@]}"; do
    for side in before after; do
      bin=$before; [ "$side" = after ] && bin=$after
      "$bin" "$cmd" --config "$cfg" --out "$tmp/$side/$name.$cmd" "${extra[@]}" > /dev/null 2> "$tmp/$side.err"
      echo $? > "$tmp/$side.rc"
    done
    rc_b=$(cat "$tmp/before.rc") rc_a=$(cat "$tmp/after.rc")
    if [ "$rc_b" != "$rc_a" ]; then
      echo "DIFFER $name $cmd: exit $rc_b before, $rc_a after"; status=1; continue
    fi
    files=$(cd "$tmp/before/$name.$cmd" 2> /dev/null && ls)
    if [ -z "$files" ]; then echo "same   $name $cmd: exit $rc_a, no output"; continue; fi
    diffs=()
    for f in $files; do
      a="$tmp/before/$name.$cmd/$f" b="$tmp/after/$name.$cmd/$f"
      if [ "${f##*.}" = json ]; then
        /usr/bin/python3 - "$a" "$b" <<'PY' || diffs+=("$f")
import json, sys
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if not (k.endswith("_s") or k == "peak_rss_MiB")}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
a, b = (strip(json.load(open(p))) for p in sys.argv[1:3])
sys.exit(0 if a == b else 1)
PY
      else
        cmp -s "$a" "$b" || diffs+=("$f")
      fi
    done
    if ((${#diffs[@]})); then
      echo "DIFFER $name $cmd: ${diffs[*]}"; status=1
    else
      echo "same   $name $cmd: exit $rc_a, $(echo $files | wc -w) files"
    fi
  done
done
exit $status
