#!/usr/bin/env bash
# Times the whole Case B run (trajectory + 2 s at 1 ms, tuned gains) through
# the Rust master and both FMUs (master/benches/case_b.rs, release), then the
# same run through the fmpy master if scripts/cosim_fmpy.py is present.
# Usage: scripts/bench.sh [RUNS]   (needs build/fmus/*.fmu: scripts/setup.sh)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
runs=${1:-3}
echo "== Rust master (cargo bench -p cogiro-cosim --bench case_b -- $runs)"
cargo bench -q -p cogiro-cosim --bench case_b -- "$runs"
if [ -f scripts/cosim_fmpy.py ] && [ -x .venv/bin/python ]; then
  echo "== fmpy master (scripts/cosim_fmpy.py case-b --preset tuned, whole run)"
  out=$(mktemp -d)
  start=$(date +%s.%N)
  .venv/bin/python scripts/cosim_fmpy.py case-b --preset tuned -q --record-every 100 --csv "$out/case-b-tuned.csv" >/dev/null 2>&1
  end=$(date +%s.%N)
  python3 - "$start" "$end" "$out/case-b-tuned.csv" <<'PY'
import sys
start, end, csv = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
with open(csv) as f:
    next(f)
    last = None
    for line in f:
        last = line
sim = float(last.split(",", 1)[0])
wall = end - start
print(f"fmpy: {sim:.3f} s simulated in {wall:.3f} s wall (process included): {sim / wall:.1f}x real time")
PY
  rm -rf "$out"
else
  echo "== fmpy master: scripts/cosim_fmpy.py or .venv missing, only the Rust master was timed"
fi
