#!/usr/bin/env bash
# README command 1: install what is missing, build (Release), run the main job,
# silo compare (every model on one silo), on configs/default.ini (or the config
# given as $1; further arguments go to silo), writing into out/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/deps.sh"
"$root/tools/build.sh" release >/dev/null
config=${1:-$root/configs/default.ini}
shift || true
"$root/build/release/bin/silo" compare --config "$config" --out "$root/out" "$@"
