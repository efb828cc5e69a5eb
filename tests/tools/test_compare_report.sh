#!/usr/bin/env bash
# tools/compare_report.py on a `silo compare` output that this test makes itself.
#
# usage: test_compare_report.sh WORK_DIR SILO
#   WORK_DIR  a scratch directory (made if missing; this test's files go below it)
#   SILO      the silo binary: it runs `silo compare --no-dem` on a small square
#             silo (well under a second), so no sample output has to be kept in git.
# Checks: exit 0 and a non-empty page with at least 6 inline PNGs and no URL;
# a '#' warning line is shown; models absent (deposit) still give a page;
# a missing compare_summary.json or column gives exit 2 and names it.
# Needs /usr/bin/python3 with Debian's python3-matplotlib and python3-numpy.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 WORK_DIR SILO" >&2; exit 2; }
work=$1/compare_report_test
silo=$2
script=$(cd "$(dirname "$0")/../.." && pwd)/tools/compare_report.py
report() { /usr/bin/python3 "$script" "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work" && mkdir -p "$work"
cat >"$work/cmp.ini" <<'INI'
[silo]
shape = square
side = 0.1
height = 0.2
[material]
grain_diameter = 0.006
density = 1150
friction_angle = 26.565
wall_friction_angle = 20
INI
"$silo" compare --no-dem --quiet --seed 3 --config "$work/cmp.ini" --out "$work/sample" >/dev/null
# silo compare writes its own report with this script: a page the tests below must make afresh.
[ -s "$work/sample/compare_report.html" ] || fail "silo compare wrote no compare_report.html"
rm "$work/sample/compare_report.html"

# 1. The page itself.
cp -r "$work/sample" "$work/ok"
report "$work/ok" || fail "exit status $? on a complete output"
page=$work/ok/compare_report.html
[ -s "$page" ] || fail "$page missing or empty"
images=$(grep -o 'data:image/png;base64,' "$page" | wc -l)
[ "$images" -ge 6 ] || fail "$images inline PNGs, at least 6 expected"
! grep -q -e 'http://' -e 'https://' "$page" || fail "the page refers to the network"
echo "ok: page of $(wc -c <"$page") bytes, $images images"

# 2. An explicit report path; the output directory is left as it was.
report "$work/ok" "$work/other.html" && [ -s "$work/other.html" ] || fail "REPORT argument"
! ls "$work/ok"/.compare_report.* 2>/dev/null || fail "a temporary file was left behind"

# 3. An invalid run's '#' line is skipped as data and shown on the page.
cp -r "$work/sample" "$work/marked"
sed -i '1i # INVALID RESULT (see the summary'"'"'s invalid_reasons): test marker' "$work/marked/compare_layers.csv"
report "$work/marked" || fail "exit status $? with a '#' line"
grep -q 'test marker' "$work/marked/compare_report.html" || fail "the '#' warning is not shown"
echo "ok: '#' warning shown"

# 4. A model absent: deposit taken out of the summary, its directory removed.
cp -r "$work/sample" "$work/nodeposit"
rm -r "$work/nodeposit/deposit"
/usr/bin/python3 - "$work/nodeposit/compare_summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
del s["models"]["deposit"]
json.dump(s, open(sys.argv[1], "w"))
PY
report "$work/nodeposit" || fail "exit status $? without the deposit model"
echo "ok: page without the deposit model"

# 5. Missing inputs: exit 2, one line naming what is missing, no page.
expect_2() {  # DIR WORD: the run must exit 2 and its message name WORD
  local rc=0 err
  err=$(report "$1" 2>&1 >/dev/null) || rc=$?
  [ "$rc" -eq 2 ] || fail "exit status $rc, 2 expected ($1)"
  [[ "$err" == *"$2"* ]] || fail "message '$err' does not name $2"
  [ ! -e "$1/compare_report.html" ] || fail "a page was written from a broken input ($1)"
  echo "ok: exit 2: $err"
}
cp -r "$work/sample" "$work/nosummary" && rm "$work/nosummary/compare_summary.json"
expect_2 "$work/nosummary" compare_summary.json
cp -r "$work/sample" "$work/nocolumn"
sed -i '1s/p_w_ca_Pa/p_w_xx_Pa/' "$work/nocolumn/compare_layers.csv"
expect_2 "$work/nocolumn" p_w_ca_Pa

rm -rf "$work"
echo "ok: every check of compare_report passed"
