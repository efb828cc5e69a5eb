#!/usr/bin/env bash
# README command 1: install what is missing, build (Release), run the main job,
# silo compare (every model on one silo), on configs/default.ini (or the config
# given as $1; further arguments go to silo), writing into out/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/deps.sh"
"$root/tools/build.sh" release >/dev/null
# Without arguments every model, the DEM of a ~17,000-grain similar silo
# included (about 2.5 minutes on 2 cores); with a config, as given (add
# --no-dem for seconds).
if (($# == 0)); then
  set -- "$root/configs/default.ini"
fi
config=$1
shift
"$root/build/release/bin/silo" compare --config "$config" --out "$root/out" "$@"
