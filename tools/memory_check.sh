#!/usr/bin/env bash
# tools/memory_check.sh: each command's memory estimate (io/footprint.hpp,
# read from its refusal under --max-memory 1) beside the peak RSS of the same
# run, less the RSS of the same command on a tiny input (the binary, its
# libraries and the config: what the estimate does not count). Prints one
# row per run; the estimate should be at or a little above the measured
# peak. usage: tools/memory_check.sh  (uses build/release/bin/silo or $SILO)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export SILO=${SILO:-$root/build/release/bin/silo} ROOT=$root
exec /usr/bin/python3 - <<'EOF'
import os, re, subprocess, sys, tempfile

silo, root = os.environ['SILO'], os.environ['ROOT']
work = tempfile.mkdtemp()
units = {'B': 1, 'KiB': 2**10, 'MiB': 2**20, 'GiB': 2**30, 'TiB': 2**40}

def rss_of(args):
    """Peak RSS in bytes of one run (its own rusage, through wait4)."""
    p = subprocess.Popen([silo] + args + ['--quiet', '--out', os.path.join(work, 'out')],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(p.pid, 0)
    err = p.stderr.read().decode()
    if os.waitstatus_to_exitcode(status) not in (0, 3):
        sys.exit(f'silo {" ".join(args)}: {err}')
    return ru.ru_maxrss * 1024

def estimate_of(args):
    r = subprocess.run([silo] + args + ['--max-memory', '1', '--out', os.path.join(work, 'no')],
                       capture_output=True, text=True)
    m = re.search(r'needs about ([0-9.e+]+) (\w+)', r.stderr)
    if not m:
        sys.exit(f'silo {" ".join(args)}: no estimate in {r.stderr!r}')
    return float(m.group(1)) * units[m.group(2)]

def config(name, text):
    path = os.path.join(work, name)
    open(path, 'w').write(text)
    return path

wheat = config('wheat.ini', '[silo]\nshape = circle\ndiameter = 6\nheight = 24\n'
               '[material]\nname = wheat\ngrain_diameter = 0.005\n')
beads = os.path.join(root, 'configs/glass_beads_hexagon.ini')
# A DEM bed dropped from a lattice and settled: the lists of a dense bed.
box = config('box.ini', '[silo]\nshape = square\nside = 0.2\nheight = 0.45\n'
             '[material]\ngrain_diameter = 0.006\ndensity = 1150\nfriction_angle = 26.565\n'
             'wall_friction_angle = 20\n[dem]\ninsert = lattice\ndt = 1e-5\nmax_time = 2\n'
             'settle_time = 0.4\naverage_time = 0.005\ndamping = 20\n')
runs = [
    ('ca', ['--config', wheat, '--set', 'ca.layers=20'], ['--config', wheat, '--set', 'ca.layers=20', '--set', 'material.grain_diameter=0.0025']),
    ('ca six', ['--config', wheat, '--set', 'ca.layers=20', '--set', 'ca.supports=6'], None),
    ('ensemble', ['--config', wheat, '--set', 'ensemble.runs=8', '--set', 'ca.layers=100', '--set', 'material.grain_diameter=0.01', '--threads', '2'],
     ['--config', beads, '--set', 'ensemble.runs=2000', '--set', 'ca.layers=3000', '--threads', '2']),
    ('deposit', ['--config', beads, '--set', 'deposit.grains=50000'], ['--config', beads, '--set', 'deposit.grains=200000']),
    # A settled bed: a bed still falling from its lattice has half the lists.
    ('dem', ['--config', box, '--set', 'dem.grains=20000', '--threads', '2', '--allow-unsettled'], None),
]
tiny = {'ca': ['--config', wheat, '--set', 'ca.layers=2', '--set', 'silo.diameter=0.1'],
        'ensemble': ['--config', beads, '--set', 'ensemble.runs=2', '--set', 'ca.layers=2', '--threads', '2'],
        'deposit': ['--config', beads, '--set', 'deposit.grains=10'],
        'dem': ['--config', box, '--set', 'dem.grains=10', '--set', 'dem.max_time=0.001', '--allow-unsettled']}
print(f'{"command":<9} {"run":<48} {"estimate":>10} {"measured":>10} {"ratio":>6}')
for name, *variants in runs:
    cmd = name.split()[0]
    base = rss_of([cmd] + tiny[cmd])
    for args in variants:
        if args is None:
            continue
        est = estimate_of([cmd] + args)
        got = rss_of([cmd] + args) - base
        label = ' '.join(a for a in args if a.startswith(('ca.', 'ensemble.', 'deposit.', 'dem.', 'material.')))
        ratio = f'{est / got:>6.2f}' if got > 0 else '     -'
        print(f'{name:<9} {label[:48]:<48} {est / 2**20:>8.1f}Mi {got / 2**20:>8.1f}Mi {ratio}')
EOF
