#!/usr/bin/env bash
# A paired benchmark run (before / after a change to a hot loop): runs two
# builds of one Google Benchmark binary alternately, ROUNDS times each, with
# one filter, and prints every run's rate (the benchmark's counter that ends
# in _per_s: grain_steps_per_s, site_updates_per_s, site_draws_per_s) and
# the medians.
# Alternating spreads a shared machine's slow spells over both builds.
# usage: tools/paired_bench.sh BEFORE_BINARY AFTER_BINARY FILTER [ROUNDS]
# e.g.   tools/paired_bench.sh /tmp/old/bench_dem build/release/tools/bench/bench_dem 'SettledBed/1/' 5
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 BEFORE AFTER FILTER [ROUNDS]" >&2; exit 2; }
before=$1 after=$2 filter=$3 rounds=${4:-5}
for b in "$before" "$after"; do [ -x "$b" ] || { echo "$0: not an executable: $b" >&2; exit 2; }; done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq "$rounds"); do
  for side in before after; do
    bin=$before; [ "$side" = after ] && bin=$after
    "$bin" --benchmark_filter="$filter" --benchmark_format=json --benchmark_min_time=2 \
      > "$tmp/$side.$r.json" 2> /dev/null
  done
done
/usr/bin/python3 - "$tmp" "$rounds" <<'PY'
import json, statistics, sys
tmp, rounds = sys.argv[1], int(sys.argv[2])
rates, units = {}, {}
for side in ("before", "after"):
    for r in range(1, rounds + 1):
        for b in json.load(open(f"{tmp}/{side}.{r}.json"))["benchmarks"]:
            key = next(k for k in sorted(b) if k.endswith("_per_s"))
            units[b["name"]] = key[: -len("_per_s")].replace("_", "-") + "/s"
            rates.setdefault(b["name"], {}).setdefault(side, []).append(b[key])
for name, s in rates.items():
    med = {k: statistics.median(v) for k, v in s.items()}
    print(name)
    for k in ("before", "after"):
        print(f"  {k:6} median {med[k]:.3e} {units[name]}  runs " + " ".join(f"{x:.3e}" for x in s[k]))
    print(f"  after / before: {med['after'] / med['before']:.3f}")
PY
